//! Rotor inflow models (rotor-inflow.md §3). States are dimensional (m/s, the Ω-free form of
//! §3.4), positive down through the disk.

pub mod uniform;

pub use uniform::UniformInflow;
pub mod dense_solve;
pub mod peters_he;
pub mod pitt_peters;

pub use peters_he::PetersHe;
pub use pitt_peters::PittPeters;

use serde::{Deserialize, Serialize};

/// The inflow model of a rotor (FMU parameter `inflow_model`: 0 uniform, 1 Pitt–Peters,
/// 2 Peters–He). Static dispatch through the enum: no trait objects on the hot path.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum InflowModel {
    Uniform(UniformInflow),
    PittPeters(PittPeters),
    PetersHe(PetersHe),
}

impl InflowModel {
    pub fn n_states(&self) -> usize {
        match self {
            InflowModel::Uniform(_) => 1,
            InflowModel::PittPeters(_) => 3,
            InflowModel::PetersHe(p) => p.n_states(),
        }
    }

    /// The mean (momentum) induced velocity v_m (m/s) of the states: v, λ_0 ΩR, or √3 v_1^0.
    #[inline]
    pub fn mean(&self, s: &[f64]) -> f64 {
        match self {
            InflowModel::PetersHe(_) => 3f64.sqrt() * s[0],
            _ => s[0],
        }
    }

    /// States that give a uniform induced velocity v (m/s).
    pub fn uniform_states(&self, v: f64, s: &mut [f64]) {
        s.fill(0.0);
        s[0] = match self {
            InflowModel::PetersHe(_) => v / 3f64.sqrt(),
            _ => v,
        };
    }
}

/// Momentum mass-flow parameters (dimensional, m/s) and wake skew X, with the floors of
/// rotor-inflow.md §3.5 applied to the magnitude (see docs/model.md).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassFlow {
    /// V_T = √(V_x² + λ²) (on α_1^0 / λ_0).
    pub vt: f64,
    /// V = (V_x² + λ(λ + λ_m))/V_T (every other state).
    pub v: f64,
    /// X = tan(χ/2) = V_x/(V_T + λ), clamped to 0.99.
    pub x: f64,
    pub clamped: bool,
}

pub fn mass_flow(v_inplane: f64, v_through: f64, v_mean: f64, tip_speed: f64) -> MassFlow {
    let lam = v_through + v_mean;
    let floor = uniform::LAMBDA_FLOOR * tip_speed;
    let raw = v_inplane.hypot(lam);
    let clamped = raw < floor;
    let vt = raw.max(floor).max(uniform::V_MIN * tip_speed);
    let v = ((v_inplane * v_inplane + lam * (lam + v_mean)) / vt).max(uniform::V_MIN * tip_speed);
    let x = if v_inplane.abs() < 1e-8 * tip_speed.max(1.0) {
        0.0
    } else if vt + lam <= 0.0 {
        0.99
    } else {
        (v_inplane.abs() / (vt + lam)).min(0.99)
    };
    MassFlow { vt, v, x, clamped }
}
