//! The stall layer of the section model (airloads-2d.md §5–6), in reference reduced time τ with
//! speed ratio u. Each feature has its own switch.
//!
//! **Primary lift and moment stall** (§5.1–5.2; structure \[P\], coupling \[R\]): ONERA /
//! Ahaus–Peters second-order filters of the static deficiencies, in the explicit first-order form
//! that needs no derivative of the deficiency:
//!
//!   Δ_L = C_L,lin(α_look) − C_L,static(α_look),  C_L,lin = 2π f_L (α_look − α_0)
//!   r = (r_0 + r_2 Δ_L²)²/f_d²,  a = (a_0 + a_2 Δ_L²)/f_d,  E_L = e_2 Δ_L³/3
//!   Γ_L' = ψ_L + u E_L
//!   ψ_L' = (u'/u) Γ_L' − a u Γ_L' − r u² Γ_L + r u² Δ_L − u' E_L
//!
//! (implemented in the equivalent distance-derivative form of [`StallParams::rhs`], which is
//! regular at u = 0)
//!
//! and the same pair for the moment with Δ_M = C_M0 − C_M,static(α_look), the rates of the lift
//! deficiency (Petot's practice) and E_M = e_M2 Δ_L² Δ_M. In the quasi-static limit Γ → Δ, so
//! the loads return to the static table at any angle, including beyond stall.
//!
//! **Secondary lift stall** (§5.3, \[R\]): at the upward crossing α_eff = α_ss with α' > 0 the pitch
//! rate q* is recorded; if q* ≥ q_crit a pulse F_s = v [w h_s + K(q* − q_crit)] acts from
//! τ_i = τ_cross + τ_delay to τ_e = min(τ_i + Δτ, first α_eff < α_end), driving
//! Γ_s'' = u²ω_s²(F_s − Γ_s) − 2ζ_s ω_s u Γ_s' + (u'/u)Γ_s'; the loads get −Γ_s and −κ_Ms Γ_s.
//! A negative h_s is a lift *gain* (the secondary vortex). The onset weights w and v rise linearly
//! from 0 at q_crit to 1 at q_crit + Δq_onset (`pulse_onset_band`), and from 0 to 1 as the
//! largest excess of α_eff over α_ss since the crossing grows to Δα_onset (`pulse_onset_deg`),
//! so the loads are continuous in the inputs at both thresholds (the rate and whether α_eff
//! reaches α_ss). Re-armed after α_eff < α_ss − Δα_rearm.
//!
//! **Static hysteresis** (§5.4, \[R\]): at the stall crossing, H = 1 if q* < q_up, with the weight
//! g(q*) = 1 below q_low, linear to 0 at q_up; on the downstroke (α' < 0) the look-up angle is
//! α_eff + H g Δα_hys, which delays reattachment. H is reset below α_ss − Δα_hys or at the next
//! upward crossing.
//!
//! **Sweep hooks** (§6, \[R\]): α_ss(Λ) = α_ss(0)[1 + k_Λs(1/cos Λ − 1)] by stretching the static
//! table in α (C_static(α · α_ss(0)/α_ss(Λ))), and the stall filters slowed by
//! f_d = 1 + k_Λd(1/cos Λ − 1). Fixed here: §6 says the time constants are *divided* by that
//! factor yet calls the result "a longer effective delay"; dividing the filter *rates* is what
//! gives the longer delay, so that is what is implemented.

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

/// Continuous stall states: [Γ_L, φ_L, Γ_M, φ_M, Γ_s, χ_s] (see [`StallParams::rhs`]).
pub const N_STALL: usize = 6;

/// The names of the [`N_STALL`] stall states, in their order (for messages).
pub const STALL_STATE_NAMES: [&str; N_STALL] = ["Γ_L", "φ_L", "Γ_M", "φ_M", "Γ_s", "χ_s"];

/// Leading-edge-vortex states (section model only): [Γ_v, χ_v, ξ_v, F_v] — the vortex lift,
/// its distance derivative, the vortex clock (semichords since the vortex started over the
/// chord; negative during the delay) and the forcing recorded at the stall crossing.
pub const N_LEV: usize = 4;

/// Static deficiencies (Δ_L, Δ_M) at the look-up angle.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Deficiency {
    pub lift: f64,
    pub moment: f64,
}

/// The discrete (event) state of the stall layer.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct StallEvents {
    /// The upward stall crossing can trigger (re-armed below α_ss − Δα_rearm).
    pub armed: bool,
    /// α_eff was above α_ss at the last check.
    pub above: bool,
    /// Pitch rate recorded at the last crossing.
    pub q_star: f64,
    /// Secondary pulse window [start, end) in τ and its height (end ≤ start: none).
    pub pulse_start: f64,
    pub pulse_end: f64,
    pub pulse_force: f64,
    /// The pulse's force at full onset, w(q*) h_s + K(q* − q_crit), and the largest excess
    /// of α_eff over α_ss since its crossing (rad): `pulse_force` is the full force times the
    /// excess's share of `pulse_onset_deg`.
    pub pulse_full: f64,
    pub pulse_excess: f64,
    /// Hysteresis latch H and weight g(q*).
    pub hyst_on: bool,
    pub hyst_weight: f64,
    /// Number of secondary pulses triggered (diagnostics).
    pub pulses: u32,
    /// The section was in reverse flow at the last check.
    pub reverse: bool,
    /// Last reduced rate of α_eff (per semichord travelled), for the rotor's sections.
    pub last_rate: f64,
    /// α_eff at the last check (rad), for the rotor's rate estimate.
    pub last_alpha: f64,
    /// Semichords travelled by a rotor section: its clock for the pulse window.
    pub pulse_clock: f64,
}

impl Default for StallEvents {
    fn default() -> Self {
        StallEvents {
            armed: true,
            above: false,
            q_star: 0.0,
            pulse_start: 0.0,
            pulse_end: 0.0,
            pulse_force: 0.0,
            pulse_full: 0.0,
            pulse_excess: 0.0,
            hyst_on: false,
            hyst_weight: 0.0,
            pulses: 0,
            reverse: false,
            last_rate: 0.0,
            last_alpha: 0.0,
            pulse_clock: 0.0,
        }
    }
}

impl StallParams {
    /// Sweep factors (stall-angle stretch α_ss(Λ)/α_ss(0), filter slow-down f_d).
    #[inline]
    pub fn sweep_factors(&self, sweep: f64) -> (f64, f64) {
        if !self.sweep_hooks || sweep == 0.0 {
            return (1.0, 1.0);
        }
        self.sweep_factors_sec(1.0 / sweep.cos().abs())
    }

    /// [`Self::sweep_factors`] from 1/cos Λ (the rotor has it from the velocities, in one
    /// division, without trigonometry), with cos Λ floored at 10⁻³.
    #[inline]
    pub fn sweep_factors_sec(&self, sec_sweep: f64) -> (f64, f64) {
        if !self.sweep_hooks {
            return (1.0, 1.0);
        }
        let s = sec_sweep.min(1e3) - 1.0;
        (1.0 + self.k_sweep_stall * s, 1.0 + self.k_sweep_delay * s)
    }

    /// Mach-hook factors (stall-angle stretch, filter slow-down) at the local Mach number:
    /// 1 + k s with s = mach_hook_ref − M, M held inside [mach_hook_low, mach_hook_ref] (no
    /// branch; exactly (1, 1) with the hooks at 0, so older parameter files give the same bits).
    #[inline(always)]
    pub fn mach_factors(&self, mach: f64) -> (f64, f64) {
        let s = self.mach_hook_ref - mach.abs().max(self.mach_hook_low).min(self.mach_hook_ref);
        (1.0 + self.k_mach_stall * s, 1.0 + self.k_mach_delay * s)
    }

    /// The sweep factors of [`Self::sweep_factors`] times the Mach factors of
    /// [`Self::mach_factors`] at the local Mach number.
    #[inline]
    pub fn hook_factors(&self, sweep: f64, mach: f64) -> (f64, f64) {
        let (st, d) = self.sweep_factors(sweep);
        let (ms, md) = self.mach_factors(mach);
        (st * ms, d * md)
    }

    /// The coefficients (r, a) of the lift and moment filters for a lift deficiency Δ_L and
    /// slow-down f_d (of [`Self::rhs`] and [`Self::advance_exact`]'s transition; a caller that
    /// builds the transition itself, like the rotor's batched advance, takes them from here).
    #[inline]
    pub fn filter_rates(&self, dl: f64, f_d: f64) -> (f64, f64) {
        let d2 = dl * dl;
        let w = (self.r0 + self.r2 * d2) / f_d;
        (w * w, (self.a0 + self.a2 * d2) / f_d)
    }

    /// The lift deficiency at which the deficiency-dependent coefficients are evaluated: Δ_L
    /// held inside ±`deficiency_limit` (Δ_L itself without a limit: the same bits).
    #[inline(always)]
    pub fn coefficient_deficiency(&self, dl: f64) -> f64 {
        let lim = self.deficiency_limit.unwrap_or(f64::INFINITY);
        dl.max(-lim).min(lim)
    }

    /// The pitch rate at which the event strengths are evaluated: q* held at most
    /// `rate_limit` (q* itself without a limit: the same bits).
    #[inline(always)]
    pub fn strength_rate(&self, q_star: f64) -> f64 {
        q_star.min(self.rate_limit.unwrap_or(f64::INFINITY))
    }

    /// The primary filters' outputs (Γ_L, Γ_M) as the loads take them: within
    /// `overshoot_limit_lift` / `overshoot_limit_moment` of the deficiencies `d` (unchanged
    /// without limits: the same bits).
    #[inline(always)]
    pub fn held_outputs(&self, gamma_l: f64, gamma_m: f64, d: Deficiency) -> (f64, f64) {
        // Γ itself inside the limit (Δ − (Δ − Γ) is not Γ in floating point), else Δ ∓ limit.
        let held = |gamma: f64, delta: f64, limit: Option<f64>| match limit {
            Some(l) => {
                let lag = delta - gamma;
                if lag > l {
                    delta - l
                } else if lag < -l {
                    delta + l
                } else {
                    gamma
                }
            }
            None => gamma,
        };
        (
            held(gamma_l, d.lift, self.overshoot_limit_lift),
            held(gamma_m, d.moment, self.overshoot_limit_moment),
        )
    }

    /// The look-up angle shift of the static hysteresis (rad).
    #[inline]
    pub fn hysteresis_shift(&self, ev: &StallEvents, alpha_rate: f64) -> f64 {
        if self.hysteresis && ev.hyst_on && alpha_rate < 0.0 {
            ev.hyst_weight * self.hysteresis_deg.to_radians()
        } else {
            0.0
        }
    }

    /// The share of its full height h_s a pulse started at the pitch rate q* gets: 0 at q_crit,
    /// rising linearly to 1 at q_crit + `pulse_onset_band` (1 above q_crit for a band of 0).
    #[inline]
    pub fn pulse_onset(&self, q_star: f64) -> f64 {
        if self.pulse_onset_band > 0.0 {
            ((q_star - self.q_crit) / self.pulse_onset_band).clamp(0.0, 1.0)
        } else {
            1.0
        }
    }

    /// The share of its full force a pulse whose α_eff has exceeded α_ss by at most
    /// `excess` (rad) gets: linear from 0 to 1 at `pulse_onset_deg` (1 for 0).
    #[inline]
    pub fn pulse_excess_share(&self, excess: f64) -> f64 {
        let band = self.pulse_onset_deg.to_radians();
        if band > 0.0 {
            (excess / band).clamp(0.0, 1.0)
        } else {
            1.0
        }
    }

    /// Secondary-pulse forcing F_s at τ.
    #[inline]
    pub fn pulse(&self, ev: &StallEvents, tau: f64) -> f64 {
        if self.secondary_stall && tau >= ev.pulse_start && tau < ev.pulse_end {
            ev.pulse_force
        } else {
            0.0
        }
    }

    /// The forcing terms (E_L, E_M) of the lift and moment filters for deficiencies `d`:
    /// E_L = e₂ Δ̂_L³/3, E_M = e_M2 Δ̂_L² Δ_M (at rest φ = −E), Δ̂_L the deficiency of
    /// [`Self::coefficient_deficiency`].
    #[inline(always)]
    pub fn equilibrium_offsets(&self, d: Deficiency) -> (f64, f64) {
        let dl = self.coefficient_deficiency(d.lift);
        (self.e2 * dl.powi(3) / 3.0, self.e_m2 * dl * dl * d.moment)
    }

    /// The quasi-static state for deficiencies `d`: Γ = Δ, dΓ/dσ = 0 ⇒ φ = −E; no pulse.
    pub fn quasi_static_state(&self, d: Deficiency, _u: f64, x: &mut [f64]) {
        let (el, em) = self.equilibrium_offsets(d);
        (x[0], x[2], x[4]) = self.quasi_static_outputs(d);
        x[1] = if self.lift_stall { -el } else { 0.0 };
        x[3] = if self.moment_stall { -em } else { 0.0 };
        x[5] = 0.0;
    }

    /// The filter outputs (Γ_L, Γ_M, Γ_s) of [`Self::quasi_static_state`].
    #[inline(always)]
    pub fn quasi_static_outputs(&self, d: Deficiency) -> (f64, f64, f64) {
        (
            if self.lift_stall { d.lift } else { 0.0 },
            if self.moment_stall { d.moment } else { 0.0 },
            0.0,
        )
    }

    /// d/dτ of the six stall states [Γ_L, φ_L, Γ_M, φ_M, Γ_s, χ_s] for deficiencies `d`, pulse
    /// forcing `f_s`, speed ratio u and filter slow-down f_d.
    ///
    /// The second state of each pair is a derivative in the distance coordinate σ (dσ = u dτ):
    /// φ = dΓ/dσ − E, χ_s = dΓ_s/dσ. Then Γ' = u(φ + E), φ' = u[−a(φ + E) − r(Γ − Δ)] and
    /// Γ_s' = u χ_s, χ_s' = u[ω_s²(F_s − Γ_s) − 2ζ_s ω_s χ_s]. This is §5.1's system exactly for
    /// u > 0 (its ψ = Γ' − uE is u φ), but it carries no (u'/u) term, so it stays regular when
    /// the free stream passes through zero — §5.1's form, with ψ as a state, is singular there
    /// (found by the low-speed test; the fix is ours, recorded in docs/model.md).
    #[inline]
    #[allow(clippy::too_many_arguments)]
    pub fn rhs(
        &self,
        x: &[f64],
        d: Deficiency,
        f_s: f64,
        u: f64,
        _u_rate: f64,
        f_d: f64,
        dx: &mut [f64],
    ) {
        let (r, a) = self.filter_rates(d.lift, f_d);
        let pair = |gamma: f64, phi: f64, delta: f64, e: f64| {
            let gs = phi + e;
            (u * gs, u * (-a * gs - r * (gamma - delta)))
        };
        let (el, em) = self.equilibrium_offsets(d);
        let (g, p) = if self.lift_stall {
            pair(x[0], x[1], d.lift, el)
        } else {
            (0.0, 0.0)
        };
        dx[0] = g;
        dx[1] = p;
        let (g, p) = if self.moment_stall {
            pair(x[2], x[3], d.moment, em)
        } else {
            (0.0, 0.0)
        };
        dx[2] = g;
        dx[3] = p;
        if self.secondary_stall {
            let w = self.pulse_omega / f_d;
            dx[4] = u * x[5];
            dx[5] = u * (w * w * (f_s - x[4]) - 2.0 * self.pulse_zeta * w * x[5]);
        } else {
            dx[4] = 0.0;
            dx[5] = 0.0;
        }
    }

    /// [`Self::losses`] with the secondary-stall lift replaced by a convected vortex lift g
    /// (the rotor's radial coupling, rotor-inflow.md §4.3).
    #[inline]
    pub fn losses_with_vortex(&self, x: &[f64], g: f64) -> (f64, f64) {
        self.losses_from(x[0], x[2], g)
    }

    /// Lift and moment stall losses (Γ_L + Γ_s, Γ_M + κ_Ms Γ_s) from the state.
    #[inline]
    pub fn losses(&self, x: &[f64]) -> (f64, f64) {
        self.losses_from(x[0], x[2], x[4])
    }

    /// [`Self::losses`] with the primary filters' outputs held within the overshoot limits of
    /// the deficiencies `d` ([`Self::held_outputs`]), as the loads take them.
    #[inline]
    pub fn losses_at(&self, x: &[f64], d: Deficiency) -> (f64, f64) {
        let (gl, gm) = self.held_outputs(x[0], x[2], d);
        self.losses_from(gl, gm, x[4])
    }

    /// [`Self::losses`] from the filter outputs Γ_L, Γ_M and the secondary-stall lift Γ_s.
    #[inline(always)]
    pub fn losses_from(&self, gamma_l: f64, gamma_m: f64, gamma_s: f64) -> (f64, f64) {
        let gs = if self.secondary_stall { gamma_s } else { 0.0 };
        (gamma_l + gs, gamma_m + self.kappa_ms * gs)
    }

    /// Secondary-pulse forcing averaged over the step [τ, τ + Δσ): the exact mean of the
    /// window function, so that a pulse that starts or ends inside a step acts for its share of
    /// the step (the pulse timing is then not quantised to the step).
    #[inline]
    pub fn pulse_mean(&self, ev: &StallEvents, tau: f64, dsigma: f64) -> f64 {
        if !self.secondary_stall || ev.pulse_end <= ev.pulse_start {
            return 0.0;
        }
        if dsigma <= 0.0 {
            return self.pulse(ev, tau);
        }
        let lo = tau.max(ev.pulse_start);
        let hi = (tau + dsigma).min(ev.pulse_end);
        if hi > lo {
            ev.pulse_force * (hi - lo) / dsigma
        } else {
            0.0
        }
    }

    /// Updates the event state after an accepted step ending at τ with effective angle α_eff,
    /// pitch rate α' (per τ) and static stall angle α_ss (rad). Crossings are located to the
    /// step (first order in the step size).
    pub fn update_events(
        &self,
        ev: &mut StallEvents,
        tau: f64,
        alpha_eff: f64,
        alpha_rate: f64,
        alpha_ss: f64,
    ) {
        self.update_events_at(ev, tau, tau, alpha_eff, alpha_rate, alpha_ss)
    }

    /// [`Self::update_events`] with the time τ_c at which α_eff crossed α_ss, when the caller has
    /// located it inside the step (the pulse window then starts from the crossing itself).
    #[inline]
    pub fn update_events_at(
        &self,
        ev: &mut StallEvents,
        tau: f64,
        tau_cross: f64,
        alpha_eff: f64,
        alpha_rate: f64,
        alpha_ss: f64,
    ) {
        let above = alpha_eff >= alpha_ss;
        if above && !ev.above && alpha_rate > 0.0 && ev.armed {
            // Upward stall crossing (§5.3 step 1).
            ev.q_star = alpha_rate;
            ev.armed = false;
            if self.secondary_stall && alpha_rate >= self.q_crit {
                ev.pulse_start = tau_cross + self.pulse_delay;
                ev.pulse_end = ev.pulse_start + self.pulse_length;
                ev.pulse_full = self.pulse_onset(alpha_rate) * self.pulse_height
                    + self.pulse_gain * (self.strength_rate(alpha_rate) - self.q_crit);
                ev.pulse_excess = alpha_eff - alpha_ss;
                ev.pulse_force = ev.pulse_full * self.pulse_excess_share(ev.pulse_excess);
                ev.pulses += 1;
            }
            // Static hysteresis latch (§5.4).
            let q = alpha_rate;
            ev.hyst_on = self.hysteresis && q < self.q_up;
            ev.hyst_weight = if q <= self.q_low {
                1.0
            } else if q < self.q_up {
                (self.q_up - q) / (self.q_up - self.q_low)
            } else {
                0.0
            };
        } else if self.secondary_stall
            && tau < ev.pulse_end
            && ev.pulse_end > ev.pulse_start
            && alpha_eff - alpha_ss > ev.pulse_excess
        {
            // A pulse pending or running grows with the excess of α_eff over α_ss.
            ev.pulse_excess = alpha_eff - alpha_ss;
            ev.pulse_force = ev.pulse_full * self.pulse_excess_share(ev.pulse_excess);
        }
        if let Some(end) = self.alpha_end_deg {
            if tau >= ev.pulse_start && tau < ev.pulse_end && alpha_eff < end.to_radians() {
                ev.pulse_end = tau;
            }
        }
        if alpha_eff < alpha_ss - self.rearm_deg.to_radians() {
            ev.armed = true;
        }
        if ev.hyst_on && alpha_eff < alpha_ss - self.hysteresis_deg.to_radians().abs() {
            ev.hyst_on = false;
        }
        ev.above = above;
    }

    /// Advances the six stall states over a distance dσ = U dt / b with the deficiencies, the
    /// pulse forcing and the coefficients frozen over the step, exactly (each filter pair is a
    /// linear 2×2 system with constant coefficients): stable and accurate for any step, so stiff
    /// filters at high speed do not force small steps on a rotor.
    pub fn advance_exact(&self, x: &mut [f64], d: Deficiency, f_s: f64, dsigma: f64, f_d: f64) {
        let (r, a) = self.filter_rates(d.lift, f_d);
        // Lift and moment filters share (r, a): one transition matrix for both.
        self.apply_primary(x, d, &Transition::new(r, a, dsigma));
        if self.pulse_moves(x, f_s) {
            let (r, a) = self.pulse_rates(f_d);
            self.apply_pulse(x, f_s, &Transition::new(r, a, dsigma));
        }
    }

    /// The coefficients (r, a) = (ω_s², 2ζ_s ω_s) of the secondary-pulse filter with slow-down
    /// f_d, ω_s = pulse_omega / f_d.
    #[inline]
    pub fn pulse_rates(&self, f_d: f64) -> (f64, f64) {
        let w = self.pulse_omega / f_d;
        (w * w, 2.0 * self.pulse_zeta * w)
    }

    /// Whether the pulse filter moves over a step with the mean forcing f_s: it is on and not
    /// at rest at f_s (at rest with no pulse it stays at rest exactly, so the work is skipped).
    #[inline]
    pub fn pulse_moves(&self, x: &[f64], f_s: f64) -> bool {
        self.secondary_stall && (x[4] != f_s || x[5] != 0.0)
    }

    /// The lift and moment filters over a step with the transition `m` of their shared (r, a):
    /// each pair's deviation from its equilibrium (Γ = Δ, φ = −E) moves by `m`.
    #[inline]
    pub fn apply_primary(&self, x: &mut [f64], d: Deficiency, m: &Transition) {
        self.apply_primary_offsets(x, d, self.equilibrium_offsets(d), m);
    }

    /// [`Self::apply_primary`] with the forcing terms [`Self::equilibrium_offsets`] of `d`
    /// computed by the caller (the rotor computes them for all sections in a loop that
    /// vectorises).
    #[inline(always)]
    pub fn apply_primary_offsets(
        &self,
        x: &mut [f64],
        d: Deficiency,
        (el, em): (f64, f64),
        m: &Transition,
    ) {
        if self.lift_stall {
            let (g, s) = m.apply(x[0] - d.lift, x[1] + el);
            x[0] = g + d.lift;
            x[1] = s - el;
        }
        if self.moment_stall {
            let (g, s) = m.apply(x[2] - d.moment, x[3] + em);
            x[2] = g + d.moment;
            x[3] = s - em;
        }
    }

    /// The pulse filter over a step with the transition `m` of [`Self::pulse_rates`]: its
    /// deviation from F_s moves by `m` (the caller checks [`Self::pulse_moves`]).
    #[inline]
    pub fn apply_pulse(&self, x: &mut [f64], f_s: f64, m: &Transition) {
        let (g, s) = m.apply(x[4] - f_s, x[5]);
        x[4] = g + f_s;
        x[5] = s;
    }

    /// Largest filter rate (per unit τ), for explicit step limits.
    pub fn rate_bound(&self, d: Deficiency, u: f64) -> f64 {
        let (r, a) = self.filter_rates(d.lift, 1.0);
        let lev = if self.lev {
            self.lev_omega * (1.0 + self.lev_zeta)
        } else {
            0.0
        };
        (r.sqrt() + a)
            .max(self.pulse_omega * (1.0 + self.pulse_zeta))
            .max(lev)
            * u.abs()
    }

    /// The leading-edge-vortex states at rest (no vortex over the chord).
    pub fn lev_rest(&self, x: &mut [f64]) {
        x[0] = 0.0;
        x[1] = 0.0;
        x[2] = self.lev_length;
        x[3] = 0.0;
    }

    /// Starts a vortex at the primary stall crossing with pitch rate q* (per τ): its clock at
    /// −delay and its forcing F_v = lev_gain · q* (zero in the quasi-static limit, so the
    /// vortex cannot move the loads off the static table there).
    pub fn lev_onset(&self, x: &mut [f64], q_star: f64) {
        if self.lev {
            x[2] = -self.lev_delay;
            x[3] = self.lev_gain * self.strength_rate(q_star).max(0.0);
        }
    }

    /// The forcing window w(ξ) of the vortex: the smooth build-up s²(3 − 2s),
    /// s = (ξ + T_d)/T_d, over the delay T_d from the stall crossing (ξ = −T_d), then 1 while
    /// the vortex is over the chord (0 ≤ ξ < T_vl), then 0. The build-up replaces the earlier
    /// step at ξ = 0, whose filtered response put a corner in the lift (Glasgow 05014061 at
    /// 20°): the vortex gathers vorticity from the crossing on, and w is C¹ there and at ξ = 0.
    #[inline]
    pub fn lev_window(&self, xi: f64) -> f64 {
        if xi >= self.lev_length {
            0.0
        } else if xi >= 0.0 {
            1.0
        } else if self.lev_delay > 0.0 && xi > -self.lev_delay {
            let s = (xi + self.lev_delay) / self.lev_delay;
            s * s * (3.0 - 2.0 * s)
        } else {
            0.0
        }
    }

    /// d/dτ of the vortex states: the clock runs at u while the vortex is on the chord or
    /// building up; Γ_v'' = u²ω_v²(F_v w(ξ) − Γ_v) − 2ζ_v ω_v u Γ_v', with the window
    /// w of [`Self::lev_window`] (the vortex feeds lift while it forms and crosses the chord).
    #[inline]
    pub fn lev_rhs(&self, x: &[f64], u: f64, f_d: f64, dx: &mut [f64]) {
        if !self.lev {
            dx[..N_LEV].fill(0.0);
            return;
        }
        let xi = x[2];
        let f = x[3] * self.lev_window(xi);
        let w = self.lev_omega / f_d;
        dx[0] = u * x[1];
        dx[1] = u * (w * w * (f - x[0]) - 2.0 * self.lev_zeta * w * x[1]);
        dx[2] = if xi < self.lev_length { u } else { 0.0 };
        dx[3] = 0.0;
    }

    /// Advances the vortex states over a distance dσ exactly (for a caller with large steps,
    /// like the rotor's [`Self::advance_exact`]): the forcing is a cubic in σ during the
    /// build-up and constant after it, so the step is split where the vortex clock passes 0
    /// and T_vl and each piece is the exact 2 × 2 transition of the deviation from the
    /// polynomial particular solution g_p = f − α f' + (α² − β) f'' + (2αβ − α³) f'''
    /// (α = a/r, β = 1/r: (D² + aD + r)⁻¹ r expanded to third order, exact for a cubic).
    pub fn lev_advance_exact(&self, x: &mut [f64], dsigma: f64, f_d: f64) {
        if !self.lev {
            return;
        }
        let len = self.lev_length;
        if x[2] >= len && x[0] == 0.0 && x[1] == 0.0 {
            // At rest with no vortex over the chord: it stays at rest (the transition of a zero
            // deviation is zero), so the transcendental functions are skipped.
            return;
        }
        let w = self.lev_omega / f_d;
        let (r, a) = (w * w, 2.0 * self.lev_zeta * w);
        let mut left = dsigma;
        while left > 0.0 {
            let xi = x[2];
            let (seg, (p0, dp0), (p1, dp1)) = if xi < 0.0 {
                let seg = left.min(-xi);
                (
                    seg,
                    self.lev_particular(xi, r, a, x[3]),
                    self.lev_particular(xi + seg, r, a, x[3]),
                )
            } else if xi < len {
                (left.min(len - xi), (x[3], 0.0), (x[3], 0.0))
            } else {
                (left, (0.0, 0.0), (0.0, 0.0))
            };
            let (g, c) = exact_pair(x[0] - p0, x[1] - dp0, r, a, seg);
            x[0] = g + p1;
            x[1] = c + dp1;
            if xi < 0.0 && seg >= -xi {
                x[2] = 0.0;
            } else if xi < len {
                x[2] = if seg >= len - xi { len } else { xi + seg };
            }
            left -= seg;
        }
    }

    /// The particular solution (g_p, g_p') of g'' + a g' + r g = r F w(ξ) during the build-up
    /// (−T_d ≤ ξ < 0, where w is the cubic of [`Self::lev_window`]); see
    /// [`Self::lev_advance_exact`].
    fn lev_particular(&self, xi: f64, r: f64, a: f64, force: f64) -> (f64, f64) {
        let d = self.lev_delay;
        if d <= 0.0 {
            return (0.0, 0.0);
        }
        let s = ((xi + d) / d).clamp(0.0, 1.0);
        let f0 = force * s * s * (3.0 - 2.0 * s);
        let f1 = force * 6.0 * s * (1.0 - s) / d;
        let f2 = force * (6.0 - 12.0 * s) / (d * d);
        let f3 = force * -12.0 / (d * d * d);
        let (al, be) = (a / r, 1.0 / r);
        let c2 = al * al - be;
        let c3 = 2.0 * al * be - al * al * al;
        (f0 - al * f1 + c2 * f2 + c3 * f3, f1 - al * f2 + c2 * f3)
    }

    /// Lift gain and moment of the vortex: (Γ_v, −x_cp Γ_v) with the centre of pressure
    /// x_cp = lev_cp · ½(1 − cos(π ξ/T_vl)) aft of the quarter chord (Beddoes–Leishman's
    /// C_P,v form), held at lev_cp once the vortex has passed the trailing edge.
    #[inline]
    pub fn lev_loads(&self, x: &[f64]) -> (f64, f64) {
        if !self.lev {
            return (0.0, 0.0);
        }
        if x[0] == 0.0 {
            // No vortex lift (at rest): nothing to place.
            return (x[0], -0.0 * x[0]);
        }
        let s = (x[2] / self.lev_length).clamp(0.0, 1.0);
        // At the ends of the passage the cosine is exactly ±1: x_cp = 0 and lev_cp, the same
        // bits without the call.
        let x_cp = if s >= 1.0 {
            self.lev_cp
        } else if s <= 0.0 {
            0.0
        } else {
            self.lev_cp * 0.5 * (1.0 - (std::f64::consts::PI * s).cos())
        };
        (x[0], -x_cp * x[0])
    }
}

/// exp(M h)·(g, s) for g' = s, s' = −r g − a s (primes per unit σ), by Cayley–Hamilton.
#[inline]
pub fn exact_pair(g: f64, s: f64, r: f64, a: f64, h: f64) -> (f64, f64) {
    Transition::new(r, a, h).apply(g, s)
}

/// Half-width of the band of the discriminant μ² − r (μ = −a/2) inside which a filter pair is
/// taken as critically damped: there the trigonometric and hyperbolic forms divide by
/// w = √|μ² − r| → 0, and their limit c = 1, q = h is exact to O(|μ² − r| h²).
pub const CRITICAL_BAND: f64 = 1e-14;

/// The transition matrix exp(M h), M = [[0, 1], [−r, −a]], as 2 × 2 entries (row-major).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Transition(pub [f64; 4]);

impl Transition {
    /// No step (h = 0).
    pub const IDENTITY: Transition = Transition([1.0, 0.0, 0.0, 1.0]);

    /// exp(M h) with the libm exp and sin/cos (or sinh/cosh) of the damping case.
    #[inline]
    pub fn new(r: f64, a: f64, h: f64) -> Transition {
        if h == 0.0 {
            return Transition::IDENTITY;
        }
        let mu = -0.5 * a;
        let disc = mu * mu - r;
        let (c, q) = if disc > CRITICAL_BAND {
            let w = disc.sqrt();
            ((w * h).cosh(), (w * h).sinh() / w)
        } else if disc < -CRITICAL_BAND {
            let w = (-disc).sqrt();
            let (sn, cs) = (w * h).sin_cos();
            (cs, sn / w)
        } else {
            (1.0, h)
        };
        Transition::assemble(r, a, (mu * h).exp(), c, q)
    }

    /// Cayley–Hamilton: exp(M h) = e^{μh} [c I + q (M − μ I)], μ = −a/2, with e = e^{μh} and
    /// (c, q) = (cos wh, sin(wh)/w) (under-damped, w = √(r − μ²)), (cosh wh, sinh(wh)/w)
    /// (over-damped, w = √(μ² − r)) or (1, h) (critical). The one place of this algebra: the
    /// rotor's batched transitions (`rotor::stall_batch`) assemble their entries here too.
    #[inline(always)]
    pub fn assemble(r: f64, a: f64, e: f64, c: f64, q: f64) -> Transition {
        let mu = -0.5 * a;
        Transition([e * (c - q * mu), e * q, -e * q * r, e * (c + q * (-a - mu))])
    }

    /// exp(M h)·(g, s).
    #[inline]
    pub fn apply(&self, g: f64, s: f64) -> (f64, f64) {
        let m = &self.0;
        (m[0] * g + m[1] * s, m[2] * g + m[3] * s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The exact step agrees with fine RK4 on the same linear system, for damped, oscillatory
    /// and critically damped cases and for a step 100 times the filter time scale.
    #[test]
    fn exact_pair_matches_fine_integration() {
        for (r, a) in [(0.04, 0.25), (1.0, 0.1), (0.25, 1.0), (50.0, 2.0)] {
            let (g0, s0, h) = (0.7, -0.2, 3.0);
            let (mut g, mut s) = (g0, s0);
            let n = 300_000;
            let dt = h / n as f64;
            for _ in 0..n {
                let f = |g: f64, s: f64| (s, -r * g - a * s);
                let k1 = f(g, s);
                let k2 = f(g + 0.5 * dt * k1.0, s + 0.5 * dt * k1.1);
                let k3 = f(g + 0.5 * dt * k2.0, s + 0.5 * dt * k2.1);
                let k4 = f(g + dt * k3.0, s + dt * k3.1);
                g += dt / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
                s += dt / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
            }
            let (ge, se) = exact_pair(g0, s0, r, a, h);
            assert!(
                (ge - g).abs() < 1e-9 && (se - s).abs() < 1e-9,
                "r={r} a={a}: {ge} {g}; {se} {s}"
            );
        }
        let (g, s) = exact_pair(1.0, 0.0, 1e4, 100.0, 50.0);
        assert!(g.abs() < 1e-12 && s.abs() < 1e-12, "stiff decay");
    }

    fn rk4(p: &StallParams, x: &mut [f64; 6], d: Deficiency, f_s: f64, h: f64) {
        let mut k = [[0.0; 6]; 4];
        let mut xt = *x;
        for (s, ks) in k.iter_mut().enumerate() {
            p.rhs(&xt, d, f_s, 1.0, 0.0, 1.0, ks);
            let f = if s < 2 { 0.5 } else { 1.0 };
            for ((t, x), k) in xt.iter_mut().zip(x.iter()).zip(ks.iter()) {
                *t = x + f * h * k;
            }
        }
        for i in 0..6 {
            x[i] += h / 6.0 * (k[0][i] + 2.0 * k[1][i] + 2.0 * k[2][i] + k[3][i]);
        }
    }

    fn step_response(w: f64, z: f64, t: f64) -> f64 {
        let wd = w * (1.0 - z * z).sqrt();
        1.0 - (-z * w * t).exp() * ((wd * t).cos() + z * w / wd * (wd * t).sin())
    }

    /// §9.3: a step in Δ_L with constant coefficients (e = 0, u = 1) gives the textbook
    /// second-order step response with ω = √r, ζ = a/(2√r); the secondary filter likewise with
    /// ω_s, ζ_s for a step in F_s.
    #[test]
    fn step_responses_are_second_order() {
        let p = StallParams {
            e2: 0.0,
            e_m2: 0.0,
            r2: 0.0,
            a2: 0.0,
            ..StallParams::default()
        };
        let d = Deficiency {
            lift: 0.5,
            moment: 0.0,
        };
        let mut x = [0.0; 6];
        let h = 1e-3;
        for n in 1..=30_000 {
            rk4(&p, &mut x, d, -0.4, h);
            let t = n as f64 * h;
            if n % 5000 == 0 {
                let want = 0.5 * step_response(p.r0, p.a0 / (2.0 * p.r0), t);
                assert!((x[0] - want).abs() < 1e-9, "t={t}: {} vs {want}", x[0]);
                let want_s = -0.4 * step_response(p.pulse_omega, p.pulse_zeta, t);
                assert!((x[4] - want_s).abs() < 1e-9, "t={t}: {} vs {want_s}", x[4]);
            }
        }
    }

    /// With constant Δ the quasi-static state is an equilibrium.
    #[test]
    fn quasi_static_state_is_an_equilibrium() {
        let p = StallParams::default();
        let d = Deficiency {
            lift: 0.8,
            moment: 0.1,
        };
        let mut x = [0.0; 6];
        p.quasi_static_state(d, 1.3, &mut x);
        let mut dx = [1.0; 6];
        p.rhs(&x, d, 0.0, 1.3, 0.0, 1.0, &mut dx);
        assert!(dx.iter().all(|v| v.abs() < 1e-14), "{dx:?}");
    }

    /// The pulse fires only at or above the critical rate; the hysteresis latch only below q_up,
    /// with the linear weight in between.
    #[test]
    fn events_follow_the_critical_rates() {
        let p = StallParams {
            pulse_height: -0.5,
            hysteresis_deg: 2.0,
            ..StallParams::default()
        };
        let ss = 13f64.to_radians();
        for (q, pulse, hyst, w) in [
            (0.02, true, false, 0.0),
            (0.005, false, true, 0.625),
            (0.001, false, true, 1.0),
        ] {
            let mut ev = StallEvents::default();
            p.update_events(&mut ev, 0.0, ss - 0.01, q, ss);
            p.update_events(&mut ev, 1.0, ss + 0.01, q, ss);
            assert_eq!(ev.pulses > 0, pulse, "q={q}");
            assert_eq!(ev.hyst_on, hyst, "q={q}");
            assert!((ev.hyst_weight - w).abs() < 1e-12, "q={q}");
            assert_eq!(p.pulse(&ev, 2.0) != 0.0, pulse);
            // Shift on the downstroke only.
            assert_eq!(p.hysteresis_shift(&ev, 0.01), 0.0);
            assert!((p.hysteresis_shift(&ev, -0.01) - w * 2f64.to_radians()).abs() < 1e-15);
        }
    }

    /// The pulse's force is continuous in the pitch rate at the crossing: nothing at q_crit,
    /// in proportion to q* − q_crit across the onset band, the full h_s + K(q* − q_crit) above
    /// it; no pulse below q_crit.
    #[test]
    fn pulse_force_is_continuous_in_the_rate() {
        let p = StallParams {
            pulse_height: -0.4,
            pulse_gain: 3.0,
            q_crit: 0.01,
            pulse_onset_band: 0.004,
            ..StallParams::default()
        };
        let ss = 13f64.to_radians();
        let force = |q: f64| {
            let mut ev = StallEvents::default();
            p.update_events(&mut ev, 0.0, ss - 0.01, q, ss);
            p.update_events(&mut ev, 1.0, ss + 0.01, q, ss);
            if ev.pulses > 0 {
                ev.pulse_force
            } else {
                0.0
            }
        };
        assert_eq!(force(0.0099), 0.0);
        assert!(force(0.01).abs() < 1e-15);
        // Half-way across the band: half the height, the gain term at its excess.
        let half = force(0.012);
        assert!((half - (-0.2 + 3.0 * 0.002)).abs() < 1e-12, "{half}");
        let full = force(0.02);
        assert!((full - (-0.4 + 3.0 * 0.01)).abs() < 1e-12, "{full}");
        // No jump anywhere: a rate step of 1e-7 changes the force by at most the band's slope
        // h_s/Δq plus K, times 1e-7 (1e-5 here).
        let mut q = 0.0095;
        while q < 0.016 {
            assert!((force(q + 1e-7) - force(q)).abs() < 1.1e-5, "q* {q}");
            q += 1e-5;
        }
    }

    /// The vortex filter is the textbook second-order step response to F_v while the vortex is
    /// over the chord (ω_v, ζ_v), and its centre of pressure follows ½ lev_cp (1 − cos πξ/T_vl).
    #[test]
    fn vortex_step_response_and_centre_of_pressure() {
        let p = StallParams {
            lev: true,
            lev_gain: 40.0,
            lev_delay: 0.0,
            lev_length: 1e9,
            lev_omega: 0.8,
            lev_zeta: 0.6,
            lev_cp: 0.4,
            ..StallParams::default()
        };
        let mut x = [0.0; N_LEV];
        p.lev_rest(&mut x);
        p.lev_onset(&mut x, 0.01);
        assert_eq!(x[3], 0.4);
        let h = 1e-3;
        for n in 1..=20_000 {
            // RK4 on the vortex states (u = 1).
            let f = |x: &[f64; N_LEV]| {
                let mut d = [0.0; N_LEV];
                p.lev_rhs(x, 1.0, 1.0, &mut d);
                d
            };
            let k1 = f(&x);
            let mut t = x;
            (0..N_LEV).for_each(|i| t[i] = x[i] + 0.5 * h * k1[i]);
            let k2 = f(&t);
            (0..N_LEV).for_each(|i| t[i] = x[i] + 0.5 * h * k2[i]);
            let k3 = f(&t);
            (0..N_LEV).for_each(|i| t[i] = x[i] + h * k3[i]);
            let k4 = f(&t);
            (0..N_LEV).for_each(|i| x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
            if n % 5000 == 0 {
                let want = 0.4 * step_response(0.8, 0.6, n as f64 * h);
                assert!((x[0] - want).abs() < 1e-9, "{} vs {want}", x[0]);
            }
        }
        let q = StallParams {
            lev_length: 8.0,
            ..p.clone()
        };
        let (l, m) = q.lev_loads(&[0.5, 0.0, 4.0, 0.4]);
        assert!(
            (l - 0.5).abs() < 1e-15 && (m + 0.5 * 0.2).abs() < 1e-15,
            "{l} {m}"
        );
        let (_, m_end) = q.lev_loads(&[0.5, 0.0, 20.0, 0.4]);
        assert!((m_end + 0.5 * 0.4).abs() < 1e-15);
    }

    /// The vortex forcing builds up smoothly: the window is C¹ (value and slope continuous at
    /// the crossing ξ = −T_d and at ξ = 0), so the vortex lift's second derivative
    /// Γ_v'' = ω²(F w − Γ_v) − 2ζω Γ_v' is continuous: no corner in the lift. The earlier step
    /// window made Γ_v'' jump by ω² F at ξ = 0 (here 0.81 · 0.6 = 0.49).
    #[test]
    fn vortex_forcing_builds_up_without_a_jump() {
        let p = StallParams {
            lev: true,
            lev_gain: 30.0,
            lev_delay: 5.0,
            lev_length: 6.0,
            lev_omega: 0.9,
            lev_zeta: 0.7,
            ..StallParams::default()
        };
        let eps = 1e-7;
        for edge in [-5.0, 0.0] {
            let (below, above) = (p.lev_window(edge - eps), p.lev_window(edge + eps));
            assert!((above - below).abs() < 1e-6, "{edge}: {below} {above}");
            let slope = |x: f64| (p.lev_window(x + eps) - p.lev_window(x - eps)) / (2.0 * eps);
            assert!(slope(edge - 2e-4).abs() < 1e-3 && slope(edge + 2e-4).abs() < 1e-3);
        }
        assert_eq!(p.lev_window(-2.5), 0.5);
        // Along a vortex passage at u = 1: the largest change of Γ_v'' over one step of 1e-3.
        let mut x = [0.0; N_LEV];
        p.lev_rest(&mut x);
        p.lev_onset(&mut x, 0.02);
        let h = 1e-3;
        let mut prev: Option<f64> = None;
        let mut jump: f64 = 0.0;
        while x[2] < 5.5 {
            let mut d = [0.0; N_LEV];
            p.lev_rhs(&x, 1.0, 1.0, &mut d);
            if let Some(q) = prev {
                jump = jump.max((d[1] - q).abs());
            }
            prev = Some(d[1]);
            p.lev_advance_exact(&mut x, h, 1.0);
        }
        // Smooth: Γ_v''' is bounded (≈ ω² F · 1.5/T_d), so a step of 1e-3 changes Γ_v'' by ~1e-4.
        assert!(jump < 1e-3, "{jump}");
    }

    /// The exact vortex step over a distance that spans the delay, the passage and the decay
    /// agrees with fine RK4 of the vortex right-hand side.
    #[test]
    fn vortex_exact_step_matches_fine_integration() {
        let p = StallParams {
            lev: true,
            lev_gain: 30.0,
            lev_delay: 1.5,
            lev_length: 4.0,
            lev_omega: 0.9,
            lev_zeta: 0.7,
            ..StallParams::default()
        };
        let mut exact = [0.0; N_LEV];
        p.lev_rest(&mut exact);
        p.lev_onset(&mut exact, 0.02);
        let mut fine = exact;
        p.lev_advance_exact(&mut exact, 9.0, 1.3);
        let n = 900_000;
        let h = 9.0 / n as f64;
        for _ in 0..n {
            // RK4 at a fixed step (the forcing switches at the window edges, inside a step).
            let f = |x: &[f64; N_LEV]| {
                let mut d = [0.0; N_LEV];
                p.lev_rhs(x, 1.0, 1.3, &mut d);
                d
            };
            let k1 = f(&fine);
            let mut t = fine;
            (0..N_LEV).for_each(|i| t[i] = fine[i] + 0.5 * h * k1[i]);
            let k2 = f(&t);
            (0..N_LEV).for_each(|i| t[i] = fine[i] + 0.5 * h * k2[i]);
            let k3 = f(&t);
            (0..N_LEV).for_each(|i| t[i] = fine[i] + h * k3[i]);
            let k4 = f(&t);
            (0..N_LEV)
                .for_each(|i| fine[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
        }
        // RK4 with the clock crossing the window edges inside a sub-step: first order there,
        // O(h) = 1e-5.
        for i in 0..N_LEV {
            assert!(
                (exact[i] - fine[i]).abs() < 1e-4,
                "{i}: {exact:?} vs {fine:?}"
            );
        }
        assert_eq!(exact[2], 4.0);
        assert!(exact[0] > 0.1, "{exact:?}");
    }
}
