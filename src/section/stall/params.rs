//! The stall-model parameters (docs/model.md §3): the switches, the constants of each feature and
//! the limits of the identified range, with the literature defaults of airloads-2d.md §8.

use serde::{Deserialize, Serialize};

/// Stall-model parameters. Missing fields in a parameter file keep these defaults.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct StallParams {
    pub lift_stall: bool,
    pub moment_stall: bool,
    pub secondary_stall: bool,
    pub hysteresis: bool,
    pub sweep_hooks: bool,
    // Primary filters (§5.1–5.2).
    pub r0: f64,
    pub r2: f64,
    pub a0: f64,
    pub a2: f64,
    pub e2: f64,
    pub e_m2: f64,
    // Secondary pulse (§5.3).
    pub pulse_height: f64,
    pub pulse_gain: f64,
    pub pulse_length: f64,
    pub pulse_delay: f64,
    pub pulse_omega: f64,
    pub pulse_zeta: f64,
    pub q_crit: f64,
    /// Band of pitch rate above q_crit over which the pulse's height h_s grows from nothing
    /// to its full value (linearly in q* − q_crit; the gain term K(q* − q_crit) is already 0
    /// there): the loads are then continuous in the rate at the threshold, where a pulse that
    /// starts at full height makes them jump (0: that step).
    pub pulse_onset_band: f64,
    /// Excess of α_eff over α_ss (degrees) over which the pulse grows from nothing to its
    /// full force: the force follows the largest excess since the crossing, so that a peak of
    /// α_eff that only just reaches α_ss starts only a small pulse (0: full at the crossing).
    pub pulse_onset_deg: f64,
    pub kappa_ms: f64,
    pub alpha_end_deg: Option<f64>,
    pub rearm_deg: f64,
    // Static hysteresis (§5.4).
    pub hysteresis_deg: f64,
    pub q_low: f64,
    pub q_up: f64,
    // Sweep hooks (§6).
    pub k_sweep_stall: f64,
    pub k_sweep_delay: f64,
    // Mach hooks (docs/model.md §3, a reconstruction): the stall angle and the stall delay
    // scheduled on the local Mach number below `mach_hook_ref`, linearly down to
    // `mach_hook_low` and held outside [mach_hook_low, mach_hook_ref] (like a table at its
    // ends): α_ss(M) = α_ss,table(M) [1 + k_mach_stall s], filter rates / [1 + k_mach_delay s],
    // s = mach_hook_ref − M clamped to that range. Neutral (0) by default.
    /// Stretch of the static stall angle per unit Mach below `mach_hook_ref`.
    pub k_mach_stall: f64,
    /// Slow-down of the stall filters per unit Mach below `mach_hook_ref`.
    pub k_mach_delay: f64,
    /// Upper end of the Mach schedule (the Mach number the constants are referred to).
    pub mach_hook_ref: f64,
    /// Lower end of the Mach schedule (the lowest Mach number it was identified at).
    pub mach_hook_low: f64,
    // Leading-edge vortex at primary stall onset (a reconstruction, docs/model.md; off by
    // default so that older parameter files keep their meaning).
    /// Switch of the leading-edge-vortex lift and moment pulse.
    pub lev: bool,
    /// Vortex lift per unit pitch rate at the stall crossing, F_v = lev_gain · q*.
    pub lev_gain: f64,
    /// Excess of α_eff over α_ss (degrees) over which the vortex's forcing grows from nothing
    /// to lev_gain · q*: it follows the largest excess since the crossing, so that a peak of
    /// α_eff that only just reaches α_ss starts only a weak vortex and the loads are continuous
    /// where the crossing first appears (0: full at the crossing, the default so that older
    /// parameter files keep their meaning; the loads then jump where a crossing appears).
    pub lev_onset_deg: f64,
    /// Semichords from the stall crossing to the vortex's start over the chord, over which
    /// its forcing builds up smoothly (the vortex gathers vorticity from the crossing on).
    pub lev_delay: f64,
    /// Semichords the vortex takes to cross the chord (Beddoes–Leishman's T_vl).
    pub lev_length: f64,
    /// Natural frequency (per semichord) and damping ratio of the vortex-lift filter.
    pub lev_omega: f64,
    pub lev_zeta: f64,
    /// Centre-of-pressure travel of the vortex lift, aft of the quarter chord, as a fraction
    /// of the chord at the end of its passage (Beddoes–Leishman's 0.2(1 − cos) has 0.4).
    pub lev_cp: f64,
    /// Largest |Δ_L| at which the deficiency-dependent coefficients of the primary filters
    /// (r₂Δ_L², a₂Δ_L², e₂Δ_L³, e_M2 Δ_L²) are evaluated: beyond it they keep their values at
    /// ±limit (the filters still track the full deficiency, so the quasi-static loads stay the
    /// static table). The range the constants were identified on (docs/model.md §3
    /// "Deficiency range"); None: unlimited (older parameter files keep their meaning).
    pub deficiency_limit: Option<f64>,
    /// Largest dynamic overshoot of the primary lift filter in the loads, |Δ_L − Γ_L| (C_L
    /// above or below the static table at the look-up angle that the delayed separation can
    /// hold): the loads take Γ_L within this of Δ_L (docs/model.md §3 "Deficiency range").
    /// None: unlimited.
    pub overshoot_limit_lift: Option<f64>,
    /// The same for the moment filter, |Δ_M − Γ_M|. None: unlimited.
    pub overshoot_limit_moment: Option<f64>,
    /// Largest pitch rate q* (per semichord) at which the event strengths are evaluated: the
    /// vortex's F_v = lev_gain · q* and the pulse's K(q* − q_crit) keep their values at this
    /// rate beyond it (the range of the identified loops). None: unlimited.
    pub rate_limit: Option<f64>,
    /// How the values were obtained (identification record); not used by the model.
    pub provenance: Option<serde_json::Value>,
}

impl Default for StallParams {
    /// The literature starting values of airloads-2d.md §8 (not calibrated); the \[R\] features
    /// are neutral (pulse height 0, hysteresis 0, sweep hooks 0).
    fn default() -> Self {
        StallParams {
            lift_stall: true,
            moment_stall: true,
            secondary_stall: true,
            hysteresis: true,
            sweep_hooks: true,
            r0: 0.2,
            r2: 0.1,
            a0: 0.25,
            a2: 0.1,
            e2: -0.6,
            e_m2: -0.6,
            pulse_height: 0.0,
            pulse_gain: 0.0,
            pulse_length: 6.0,
            pulse_delay: 0.0,
            pulse_omega: 0.3,
            pulse_zeta: 0.7,
            q_crit: 0.01,
            pulse_onset_band: 0.005,
            pulse_onset_deg: 0.5,
            kappa_ms: 0.0,
            alpha_end_deg: None,
            rearm_deg: 2.0,
            hysteresis_deg: 0.0,
            q_low: 0.002,
            q_up: 0.01,
            k_sweep_stall: 0.0,
            k_sweep_delay: 0.0,
            k_mach_stall: 0.0,
            k_mach_delay: 0.0,
            mach_hook_ref: 0.3,
            mach_hook_low: 0.1,
            lev: false,
            lev_gain: 0.0,
            lev_onset_deg: 0.0,
            lev_delay: 0.0,
            lev_length: 11.0,
            lev_omega: 0.5,
            lev_zeta: 0.7,
            lev_cp: 0.4,
            deficiency_limit: None,
            overshoot_limit_lift: None,
            overshoot_limit_moment: None,
            rate_limit: None,
            provenance: None,
        }
    }
}
