//! Primary lift and moment stall (airloads-2d.md §5.1–5.2): ONERA / Ahaus–Peters second-order
//! filters of the static deficiencies, in the explicit first-order form that needs no
//! derivative of the deficiency, in reference reduced time τ with speed ratio u:
//!
//!   Δ_L = C_L,lin(α_eff) − C_L,static(α_eff),   C_L,lin = 2π f_L (α_eff − α_0)
//!   r = (r_0 + r_2 Δ_L²)²,  a = a_0 + a_2 Δ_L²,  E_L = e_2 Δ_L³/3
//!   Γ_L' = ψ_L + u E_L
//!   ψ_L' = (u'/u) Γ_L' − a u Γ_L' − r u² Γ_L + r u² Δ_L − u' E_L
//!
//! and the same pair for the moment with Δ_M = C_M0 − C_M,static(α_eff), the rates r, a of the
//! lift deficiency (Petot's practice) and E_M = e_M2 Δ_L² Δ_M (§5.2, frozen-coefficient form).
//! The loads are C_L = C_L,att − Γ_L and C_M = C_M,att − Γ_M. In the quasi-static limit Γ → Δ,
//! so the loads return to the static table at any angle, including beyond stall.
//!
//! Status: the structure is [P] (ONERA/Petot), the coupling details [R]; the default numbers
//! are the literature values of §8, which must be identified on measured loops.

use serde::{Deserialize, Serialize};

/// Stall-model parameters (the moment rates follow the lift rates).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct StallParams {
    pub lift_stall: bool,
    pub moment_stall: bool,
    pub r0: f64,
    pub r2: f64,
    pub a0: f64,
    pub a2: f64,
    pub e2: f64,
    pub e_m2: f64,
}

impl Default for StallParams {
    /// The typical ONERA/EDLIN values quoted in airloads-2d.md §8 (not calibrated).
    fn default() -> Self {
        StallParams {
            lift_stall: true,
            moment_stall: true,
            r0: 0.2,
            r2: 0.1,
            a0: 0.25,
            a2: 0.1,
            e2: -0.6,
            e_m2: -0.6,
        }
    }
}

/// Number of continuous stall states: [Γ_L, ψ_L, Γ_M, ψ_M].
pub const N_STALL: usize = 4;

/// Static deficiencies (Δ_L, Δ_M) at the look-up angle.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Deficiency {
    pub lift: f64,
    pub moment: f64,
}

impl StallParams {
    /// The filter coefficients (r, a) for a lift deficiency Δ_L.
    #[inline]
    fn rates(&self, dl: f64) -> (f64, f64) {
        let d2 = dl * dl;
        let w = self.r0 + self.r2 * d2;
        (w * w, self.a0 + self.a2 * d2)
    }

    /// The quasi-static state for deficiencies `d`: Γ = Δ, Γ' = 0 ⇒ ψ = −u E.
    pub fn quasi_static_state(&self, d: Deficiency, u: f64, x: &mut [f64]) {
        let el = self.e2 * d.lift.powi(3) / 3.0;
        let em = self.e_m2 * d.lift * d.lift * d.moment;
        x[0] = if self.lift_stall { d.lift } else { 0.0 };
        x[1] = if self.lift_stall { -u * el } else { 0.0 };
        x[2] = if self.moment_stall { d.moment } else { 0.0 };
        x[3] = if self.moment_stall { -u * em } else { 0.0 };
    }

    /// d/dτ of [Γ_L, ψ_L, Γ_M, ψ_M] for deficiencies `d`, speed ratio u and u'.
    #[inline]
    pub fn rhs(&self, x: &[f64], d: Deficiency, u: f64, u_rate: f64, dx: &mut [f64]) {
        let (r, a) = self.rates(d.lift);
        let pair = |gamma: f64, psi: f64, delta: f64, e: f64| {
            let g1 = psi + u * e;
            let p1 =
                (u_rate / u) * g1 - a * u * g1 - r * u * u * gamma + r * u * u * delta - u_rate * e;
            (g1, p1)
        };
        let el = self.e2 * d.lift.powi(3) / 3.0;
        let em = self.e_m2 * d.lift * d.lift * d.moment;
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
    }

    /// Largest filter rate √r·u + a·u (per unit τ), for explicit step limits.
    pub fn rate_bound(&self, d: Deficiency, u: f64) -> f64 {
        let (r, a) = self.rates(d.lift);
        (r.sqrt() + a) * u.abs()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// §9.3: a step in Δ_L with constant coefficients (e = 0, u = 1) gives the textbook
    /// second-order step response with ω = √r, ζ = a/(2√r).
    #[test]
    fn step_response_is_second_order() {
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
        let (w, z) = (p.r0, p.a0 / (2.0 * p.r0));
        let wd = w * (1.0 - z * z).sqrt();
        let mut x = [0.0; 4];
        let mut dx = [0.0; 4];
        let h = 1e-3;
        let mut t = 0.0;
        while t < 30.0 - 1e-9 {
            // RK4
            let mut k = [[0.0; 4]; 4];
            let mut xt = x;
            for s in 0..4 {
                p.rhs(&xt, d, 1.0, 0.0, &mut dx);
                k[s] = dx;
                let f = if s < 2 { 0.5 } else { 1.0 };
                for i in 0..4 {
                    xt[i] = x[i] + f * h * k[s][i];
                }
            }
            for i in 0..4 {
                x[i] += h / 6.0 * (k[0][i] + 2.0 * k[1][i] + 2.0 * k[2][i] + k[3][i]);
            }
            t += h;
            if (t.round() - t).abs() < 1e-6 && (t.round() as i32) % 5 == 0 {
                let exact = 0.5
                    * (1.0 - (-z * w * t).exp() * ((wd * t).cos() + z * w / wd * (wd * t).sin()));
                assert!((x[0] - exact).abs() < 1e-9, "t={t}: {} vs {exact}", x[0]);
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
        let mut x = [0.0; 4];
        p.quasi_static_state(d, 1.3, &mut x);
        let mut dx = [1.0; 4];
        p.rhs(&x, d, 1.3, 0.0, &mut dx);
        assert!(dx.iter().all(|v| v.abs() < 1e-14), "{dx:?}");
    }
}
