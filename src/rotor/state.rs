//! The rotor's state of record ([`RotorState`]: time, the flat state vector, the stall filters
//! and events, the vortex field and the integrator history) and what one evaluation yields
//! ([`SectionOutputs`], a column per quantity over the sections, [`SectionResult`] one section's
//! row of them, [`RotorOutputs`] for the rotor), and the step error.

use super::kinematics::{RotorInputs, SectionKinematics};
use super::loads::{RotorTotals, SectionLoad};
use crate::airfoil::Coeffs;
use crate::section::stall::{Deficiency, StallEvents};
use serde::{Deserialize, Serialize};

/// The whole continuous state of the rotor model.
#[derive(Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct RotorState {
    /// Simulation time (s).
    pub time: f64,
    /// Flat state vector, see [`StateLayout`](crate::rotor::StateLayout).
    pub x: Vec<f64>,
    /// Stall-filter states, 6 per section (q·K + j), advanced exactly after each RK4 step
    /// (empty without the stall layer).
    #[serde(default)]
    pub stall: Vec<f64>,
    /// Stall events per section.
    #[serde(default)]
    pub events: Vec<StallEvents>,
    /// Multistep history of the integrator (empty at the start and after a change of inputs).
    #[serde(default)]
    pub history: History,
    /// Radial coupling `Convect`: the convected stall-vortex lift g per section (empty when off).
    #[serde(default)]
    pub vortex: Vec<f64>,
    /// Leading-edge-vortex states [Γ_v, χ_v, ξ_v, F_v] per section (section::stall::N_LEV;
    /// empty unless the stall parameters switch `lev` on).
    #[serde(default)]
    pub lev: Vec<f64>,
}

/// The stall-layer states a section evaluation reads (borrowed from a [`RotorState`]): the
/// filters, the events, the convected vortex lift and the leading-edge-vortex states. Empty
/// slices mean "none" (no stall layer, no radial convection, no leading-edge vortex).
#[derive(Debug, Clone, Copy)]
pub struct StallView<'a> {
    pub stall: &'a [f64],
    pub events: &'a [StallEvents],
    pub vortex: &'a [f64],
    pub lev: &'a [f64],
}

impl StallView<'_> {
    /// No stall states: the sections use the quasi-static table (the initial-state solver).
    pub const NONE: StallView<'static> = StallView {
        stall: &[],
        events: &[],
        vortex: &[],
        lev: &[],
    };
}

impl RotorState {
    pub fn stall_view(&self) -> StallView<'_> {
        StallView {
            stall: &self.stall,
            events: &self.events,
            vortex: &self.vortex,
            lev: &self.lev,
        }
    }
}

/// What the second-order one-evaluation integrator remembers from the previous internal step:
/// the derivative of `x`, the step size, the inputs it was evaluated with and each section's
/// stall deficiencies (for the mid-step extrapolation of the filter forcing).
#[derive(Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct History {
    pub valid: bool,
    pub dt: f64,
    pub inputs: Option<RotorInputs>,
    pub rate: Vec<f64>,
    pub deficiency: Vec<Deficiency>,
}

// Clone by hand so that `clone_from` reuses the buffers (the derived one reallocates): the FMU
// copies the state once per communication step.
impl Clone for History {
    fn clone(&self) -> Self {
        History {
            valid: self.valid,
            dt: self.dt,
            inputs: self.inputs,
            rate: self.rate.clone(),
            deficiency: self.deficiency.clone(),
        }
    }

    fn clone_from(&mut self, o: &Self) {
        self.valid = o.valid;
        self.dt = o.dt;
        self.inputs = o.inputs;
        self.rate.clone_from(&o.rate);
        self.deficiency.clone_from(&o.deficiency);
    }
}

impl Clone for RotorState {
    fn clone(&self) -> Self {
        RotorState {
            time: self.time,
            x: self.x.clone(),
            stall: self.stall.clone(),
            events: self.events.clone(),
            history: self.history.clone(),
            vortex: self.vortex.clone(),
            lev: self.lev.clone(),
        }
    }

    fn clone_from(&mut self, o: &Self) {
        self.time = o.time;
        self.x.clone_from(&o.x);
        self.stall.clone_from(&o.stall);
        self.events.clone_from(&o.events);
        self.history.clone_from(&o.history);
        self.vortex.clone_from(&o.vortex);
        self.lev.clone_from(&o.lev);
    }
}

/// Everything evaluated at one section.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct SectionResult {
    pub kin: SectionKinematics,
    pub coeffs: Coeffs,
    pub load: SectionLoad,
    /// Effective angle (rad) and static deficiencies of the stall layer (forward flow only).
    pub alpha_eff: f64,
    pub deficiency: Deficiency,
    /// Forward flow with the stall layer active (U_T > 0, |α| ≤ 90°).
    pub stall_active: bool,
    /// With the stall layer: the static stall angle at this Mach number and sweep (rad), and
    /// the sweep slow-down factor of the filter rates.
    pub alpha_ss: f64,
    pub slow_down: f64,
}

/// Declares [`SectionOutputs`]: one column per quantity of a [`SectionResult`], named after the
/// field it holds, with the path of that field (so `resize` and `get` name every column once).
macro_rules! section_columns {
    ($($col:ident: $ty:ty = $($path:ident).+;)+) => {
        /// The results of one evaluation at every section, a column per quantity (index q·K + j,
        /// as the sections). The kernel writes its lanes into them a column at a time (copies
        /// that vectorise; the 168-byte [`SectionResult`] of every section was written field by
        /// field); [`SectionOutputs::get`] assembles one section's [`SectionResult`].
        #[derive(Debug, Clone, PartialEq, Default)]
        pub struct SectionOutputs {
            $(pub $col: Vec<$ty>,)+
        }

        impl SectionOutputs {
            /// Columns of `n` sections (new sections are zero, as a new workspace's).
            pub fn resize(&mut self, n: usize) {
                $(self.$col.resize(n, <$ty>::default());)+
            }

            /// Section `i`'s results.
            pub fn get(&self, i: usize) -> SectionResult {
                let mut r = SectionResult::default();
                $(r.$($path).+ = self.$col[i];)+
                r
            }
        }
    };
}

section_columns! {
    ut: f64 = kin.ut;
    up: f64 = kin.up;
    ur: f64 = kin.ur;
    speed: f64 = kin.speed;
    phi: f64 = kin.phi;
    theta: f64 = kin.theta;
    theta_dot: f64 = kin.theta_dot;
    alpha: f64 = kin.alpha;
    mach: f64 = kin.mach;
    cl: f64 = coeffs.cl;
    cd: f64 = coeffs.cd;
    cm: f64 = coeffs.cm;
    f_normal: f64 = load.f_normal;
    f_inplane: f64 = load.f_inplane;
    m_pitch: f64 = load.m_pitch;
    alpha_eff: f64 = alpha_eff;
    def_l: f64 = deficiency.lift;
    def_m: f64 = deficiency.moment;
    stall_active: bool = stall_active;
    alpha_ss: f64 = alpha_ss;
    slow_down: f64 = slow_down;
}

impl SectionOutputs {
    /// Columns of `n` sections.
    pub fn with_len(n: usize) -> SectionOutputs {
        let mut s = SectionOutputs::default();
        s.resize(n);
        s
    }

    /// Number of sections.
    pub fn len(&self) -> usize {
        self.cl.len()
    }

    pub fn is_empty(&self) -> bool {
        self.cl.is_empty()
    }

    /// Every section's results in order.
    pub fn iter(&self) -> impl ExactSizeIterator<Item = SectionResult> + '_ {
        (0..self.len()).map(|i| self.get(i))
    }
}

/// Outputs of the rotor at one instant. Per-section arrays are indexed q·K + j (blade-major).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RotorOutputs {
    pub totals: RotorTotals,
    /// C_T = T/(ρπR²(ΩR)²).
    pub ct: f64,
    /// Power Ω·torque (W).
    pub power: f64,
    /// Mean induced inflow ratio λ_m (positive down).
    pub inflow_mean: f64,
    /// Azimuth of blade 1 (rad, in [0, 2π)).
    pub azimuth: f64,
    /// Inflow states nondimensionalised by ΩR (α_j^r, β_j^r; λ_0, λ_s, λ_c; or λ).
    pub inflow_states: Vec<f64>,
    /// Per-section results, a column per quantity.
    pub sections: SectionOutputs,
    /// Flap angle β_q per blade (rad, up; empty for rigid blades).
    pub flap: Vec<f64>,
    /// Moments transmitted to the hub (N m): roll positive for more lift on the advancing
    /// side, pitch positive nose-up (rigid blades: the lift moments of `totals`).
    pub hub_roll: f64,
    pub hub_pitch: f64,
}

/// Why a step failed; the state is left at the last good value.
#[derive(Debug, Clone, PartialEq)]
pub enum StepError {
    NonFinite { time: f64, what: String },
}

impl std::fmt::Display for StepError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StepError::NonFinite { time, what } => {
                write!(
                    f,
                    "the solution became non-finite near t = {time} s ({what})"
                )
            }
        }
    }
}

/// Whether every value of `v` is finite, in a loop that vectorises on any x86-64 (SSE2): x − x
/// is +0 for every finite x and NaN for ±∞ and NaN, and a sum with a NaN term stays NaN; eight
/// independent sums. (A fold of `is_finite` or of the exponent bits stays scalar without a
/// 64-bit integer compare: some 4 instructions a value, 1.9 k a step on the rotor's state.)
// x − x on purpose: it is what tells a finite x (+0) from ±∞ and NaN (NaN).
#[allow(clippy::eq_op)]
pub fn all_finite(v: &[f64]) -> bool {
    let mut acc = [0.0f64; 8];
    let mut chunks = v.chunks_exact(8);
    for c in &mut chunks {
        for k in 0..8 {
            acc[k] += c[k] - c[k];
        }
    }
    for (a, x) in acc.iter_mut().zip(chunks.remainder()) {
        *a += x - x;
    }
    acc.iter().all(|&a| a == 0.0)
}

#[cfg(test)]
mod tests {
    use super::all_finite;

    /// `all_finite` agrees with `is_finite` on every value: the extremes of the finite range
    /// (largest, smallest subnormal, −0) pass; ±∞ and NaN fail at every position of slices of
    /// every length around the 8-value chunks, and among huge values whose sum would overflow.
    #[test]
    fn all_finite_is_is_finite() {
        let finite = [
            f64::MAX,
            -f64::MAX,
            5e-324,
            -0.0,
            0.0,
            1.0,
            -3.5,
            f64::MIN_POSITIVE,
        ];
        for n in 0..20 {
            let v: Vec<f64> = (0..n).map(|k| finite[k % finite.len()]).collect();
            assert!(all_finite(&v), "{v:?}");
            for bad in [f64::INFINITY, f64::NEG_INFINITY, f64::NAN, -f64::NAN] {
                for at in 0..n {
                    let mut w = v.clone();
                    w[at] = bad;
                    assert!(!all_finite(&w), "{bad} at {at} of {n}");
                }
            }
        }
        assert!(all_finite(&[f64::MAX; 17]));
    }
}
