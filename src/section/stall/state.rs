//! What the stall layer carries between steps (docs/model.md §3): the layout of the continuous
//! stall states, the static deficiencies that drive them and the discrete event state.

use serde::{Deserialize, Serialize};

/// Continuous stall states: [Γ_L, φ_L, Γ_M, φ_M, Γ_s, χ_s] (see
/// [`StallParams::rhs`](super::StallParams::rhs)).
pub const N_STALL: usize = 6;

/// The names of the [`N_STALL`] stall states, in their order (for messages).
pub const STALL_STATE_NAMES: [&str; N_STALL] = ["Γ_L", "φ_L", "Γ_M", "φ_M", "Γ_s", "χ_s"];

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
    /// The largest excess of α_eff over α_ss since the crossing that started the leading-edge
    /// vortex (rad), which sets the vortex's share of its full forcing.
    pub lev_excess: f64,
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
            lev_excess: 0.0,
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
