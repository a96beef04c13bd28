//! Dynamic uniform inflow: the mean-inflow row of Pitt–Peters (rotor-inflow.md §3.6) with its
//! momentum mass-flow parameter V_T, in the Ω-free dimensional form of §3.4:
//!
//!   M_11 dv/dt = T/(ρπR³) − 2 V_T v / R,    V_T = √(V_x² + (V_z + v)²)  (m/s)
//!
//! which is M_11 λ* + 2 V_T λ = C_T with v = ΩR λ for constant Ω. The steady solution is
//! Glauert's λ = C_T /(2 V_T), in hover √(C_T/2).

use serde::{Deserialize, Serialize};

/// M_11 of Pitt & Peters (1981): 128/(75π).
pub const M11_PITT_PETERS: f64 = 128.0 / (75.0 * std::f64::consts::PI);

/// Floors of the momentum closure (rotor-inflow.md §3.5), as fractions of the tip speed.
pub const LAMBDA_FLOOR: f64 = 1e-3;
pub const V_MIN: f64 = 1e-4;

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct UniformInflow {
    /// Apparent mass of the mean-inflow equation.
    pub m11: f64,
}

impl Default for UniformInflow {
    fn default() -> Self {
        UniformInflow {
            m11: M11_PITT_PETERS,
        }
    }
}

/// Momentum mass flow V_T (m/s) with the floor of §3.5 on its magnitude (see
/// [`super::mass_flow`]). Returns (V_T, clamped?).
#[inline]
pub fn mass_flow_total(v_inplane: f64, v_through: f64, v_mean: f64, tip_speed: f64) -> (f64, bool) {
    let m = super::mass_flow(v_inplane, v_through, v_mean, tip_speed);
    (m.vt, m.clamped)
}

impl UniformInflow {
    /// dv/dt for thrust `thrust` (N). Returns (dv/dt, clamped?).
    #[inline]
    #[allow(clippy::too_many_arguments)] // the momentum balance's quantities, each named
    pub fn rhs(
        &self,
        thrust: f64,
        rho: f64,
        radius: f64,
        v_inplane: f64,
        v_through: f64,
        v: f64,
        tip_speed: f64,
    ) -> (f64, bool) {
        let (vt, clamped) = mass_flow_total(v_inplane, v_through, v, tip_speed);
        let forcing = thrust / (rho * std::f64::consts::PI * radius.powi(3));
        ((forcing - 2.0 * vt * v / radius) / self.m11, clamped)
    }

    /// Largest decay rate of the linearised equation (1/s), for the step-size bound.
    pub fn rate(&self, radius: f64, v_inplane: f64, v_through: f64, v: f64, tip_speed: f64) -> f64 {
        let (vt, _) = mass_flow_total(v_inplane, v_through, v, tip_speed);
        2.0 * 2.0 * vt / (radius * self.m11)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Hover, prescribed thrust: the steady state is momentum theory, v = √(T/(2ρA)).
    #[test]
    fn steady_state_is_momentum_theory() {
        let m = UniformInflow::default();
        let (t, rho, r) = (500.0, 1.225, 0.86);
        let v_ideal = (t / (2.0 * rho * std::f64::consts::PI * r * r)).sqrt();
        let (dv, _) = m.rhs(t, rho, r, 0.0, 0.0, v_ideal, 190.0);
        assert!(dv.abs() < 1e-9, "{dv}");
    }

    /// With V_T frozen the step response is first order with time constant
    /// t̄ = M_11/(2 V_T) (rotor-inflow.md §7.4, 64/(75π V_T) for Pitt–Peters' M_11).
    #[test]
    fn linear_time_constant() {
        let m = UniformInflow::default();
        let tau_bar = m.m11 / (2.0 * 0.05);
        assert!((tau_bar - 64.0 / (75.0 * std::f64::consts::PI * 0.05)).abs() < 1e-10);
    }
}
