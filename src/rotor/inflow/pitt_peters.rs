//! Pitt–Peters 3-state dynamic inflow (rotor-inflow.md §3.6), states (λ_0, λ_s, λ_c) with
//! λ_i = λ_0 + r̄(λ_s sin ψ + λ_c cos ψ), in the Ω-free dimensional form (v = ΩR λ):
//!
//!   \[M\] dv/dt = F_d − (ΩR/R) \[L̂\]⁻¹ v,  F_d = (T, M_s, M_c)/(ρπR³, ρπR⁴, ρπR⁴)
//!
//! M = diag(M_11, 16/(45π), 16/(45π)); L̂ is L of §3.6 with the mass flows:
//! L = [[1/(2V_T), 0, −(15π/64)X/V], [0, 2(1+X²)/V, 0], [(15π/64)X/V_T, 0, 2(1−X²)/V]]
//! (columns scaled by the mass flow of the load they multiply).

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PittPeters {
    pub m11: f64,
}

impl PittPeters {
    /// The 3×3 L (row-major, order λ_0, λ_s, λ_c ← C_T, C_Ms, C_Mc) for nondimensional V_T, V, X.
    pub fn l_matrix(vt: f64, v: f64, x: f64) -> [[f64; 3]; 3] {
        let c = 15.0 * PI / 64.0 * x;
        [
            [1.0 / (2.0 * vt), 0.0, -c / v],
            [0.0, 2.0 * (1.0 + x * x) / v, 0.0],
            [c / vt, 0.0, 2.0 * (1.0 - x * x) / v],
        ]
    }

    pub fn masses(&self) -> [f64; 3] {
        [self.m11, 16.0 / (45.0 * PI), 16.0 / (45.0 * PI)]
    }

    /// dv/dt for states v (m/s), forcing F_d (m/s², see above), dimensional V_T, V (m/s), X.
    #[allow(clippy::too_many_arguments)] // the model's quantities, each named (as Peters–He's)
    pub fn rhs(
        &self,
        v: &[f64],
        f: &[f64; 3],
        vt_d: f64,
        v_d: f64,
        x: f64,
        radius: f64,
        dv: &mut [f64],
    ) {
        // L̂⁻¹ v with L̂ = L(V_T,d, V_d) in dimensional mass flows: solve L̂ y = v.
        let l = Self::l_matrix(vt_d, v_d, x);
        let mut a = [
            l[0][0], l[0][1], l[0][2], l[1][0], l[1][1], l[1][2], l[2][0], l[2][1], l[2][2],
        ];
        let mut y = [v[0], v[1], v[2]];
        super::dense_solve::solve_in_place(&mut a, &mut y, 3);
        let m = self.masses();
        for i in 0..3 {
            dv[i] = (f[i] - y[i] / radius) / m[i];
        }
    }

    /// Steady states v = R L̂ F_d.
    pub fn steady(&self, f: &[f64; 3], vt_d: f64, v_d: f64, x: f64, radius: f64, out: &mut [f64]) {
        let l = Self::l_matrix(vt_d, v_d, x);
        for i in 0..3 {
            out[i] = radius * (l[i][0] * f[0] + l[i][1] * f[1] + l[i][2] * f[2]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// §7.5: the Pitt–Peters rows at χ = 60° and 80°: λ_0←C_T = 1/2, λ_0←C_Mc = −(15π/64)X,
    /// λ_c←C_T = +(15π/64)X, moment diagonals 2(1 ± X²) (unit mass flows); pure-thrust gradient
    /// λ_c/λ_0 = (15π/32) X.
    #[test]
    fn matches_oracle_rows() {
        for (chi, row) in [
            (60f64, [0.5, -0.425109, 0.425109, 2.666667, 1.333333]),
            (80f64, [0.5, -0.617838, 0.617838, 3.408176, 0.591824]),
        ] {
            let x = (chi / 2.0).to_radians().tan();
            let l = PittPeters::l_matrix(1.0, 1.0, x);
            let got = [l[0][0], l[0][2], l[2][0], l[1][1], l[2][2]];
            for (g, w) in got.iter().zip(row) {
                assert!((g - w).abs() < 1e-6, "chi={chi}: {got:?}");
            }
            assert!((l[2][0] / l[0][0] - 15.0 * PI / 32.0 * x).abs() < 1e-12);
        }
    }

    /// Hover with V_T frozen: the λ_0 time constant is M_11/(2V_T) in rotor revolutions·(1/2π):
    /// t̄ = 64/(75π V_T) for M_11 = 128/(75π) (§7.4).
    #[test]
    fn hover_time_constant() {
        let pp = PittPeters {
            m11: 128.0 / (75.0 * PI),
        };
        let (r, om, vt) = (1.0, 1.0, 0.05);
        let v = [1e-3, 0.0, 0.0];
        let mut dv = [0.0; 3];
        pp.rhs(&v, &[0.0; 3], vt * om * r, vt * om * r, 0.0, r, &mut dv);
        let tau_bar = -v[0] / dv[0] * om;
        assert!(
            (tau_bar - 64.0 / (75.0 * PI * vt)).abs() < 1e-9,
            "{tau_bar}"
        );
    }
}
