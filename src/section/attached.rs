//! Attached-flow generalised airloads of a rigid airfoil (airloads-2d.md §1–2), non-dimensional:
//! loads on ρU_ref²b, time in τ = U_ref t/b, ( )' = d/dτ, u = U/U_ref.
//!
//! Upwash (§1): w̄_0 = (h/b)' + u α − a α',  w̄_1 = α'  (h positive down, pivot x = a b).
//! Loads (§2.1), with the lift-slope factor f_L on the circulatory group only:
//!   Q   = w̄_0 + ½ w̄_1 − λ̄_0
//!   L̄_0 = 2π f_L u Q + π w̄_0'
//!   L̄_1 = −π u [f_L Q − ½ w̄_1] + (π/8) w̄_1'
//!   C_L = L̄_0/u²,  C_M,c/4 = (−L̄_1 − ½ L̄_0)/(2u²) + C_M0

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Low-speed blend u_0 of the section coefficients (fraction of the reference speed).
pub const LOW_SPEED: f64 = 0.1;

/// u² with the low-speed blend: u² + u_0²(1 − S(|u|/3u_0)), S the C¹ smoothstep on [0, 1];
/// exactly u² for |u| ≥ 3u_0, never below u_0²·(some positive floor) near u = 0.
#[inline]
pub fn low_speed_weight(u: f64) -> f64 {
    let x = (u.abs() / (3.0 * LOW_SPEED)).min(1.0);
    x * x * (3.0 - 2.0 * x)
}

/// See [`low_speed_weight`]: the weight S(|u|/3u_0) is 1 above 3u_0 and 0 at u = 0.
#[inline]
pub fn blended_u2(u: f64) -> f64 {
    let x = (u.abs() / (3.0 * LOW_SPEED)).min(1.0);
    let s = x * x * (3.0 - 2.0 * x);
    u * u + LOW_SPEED * LOW_SPEED * (1.0 - s)
}

/// Kinematic inputs of one section at reduced time τ.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct SectionInputs {
    /// Pitch α (rad) and its τ-derivatives α', α''.
    pub alpha: f64,
    pub alpha_rate: f64,
    pub alpha_acc: f64,
    /// Plunge (h/b)' and (h/b)'' (h positive down).
    pub plunge_rate: f64,
    pub plunge_acc: f64,
    /// Speed ratio u = U/U_ref and u'.
    pub u: f64,
    pub u_rate: f64,
    /// Sweep angle Λ (rad) for the stall model's sweep hooks; the kinematics above are already
    /// in the plane normal to the leading edge.
    pub sweep: f64,
}

/// Constant section properties of the attached-flow theory.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AttachedParams {
    /// Pitch-axis position a (x_pivot = a b from mid-chord; −½ = quarter chord).
    pub pivot_a: f64,
    /// Lift-curve-slope factor f_L = C_lα/2π.
    pub f_l: f64,
    /// Zero-lift angle α_0 (rad): the circulatory upwash is measured from it.
    pub alpha0: f64,
    /// Zero-lift moment C_M0.
    pub cm0: f64,
}

impl AttachedParams {
    /// Thin flat plate pitching about the point at x/c = `pivot` from the leading edge.
    pub fn flat_plate(pivot: f64) -> Self {
        AttachedParams {
            pivot_a: pivot_to_a(pivot),
            f_l: 1.0,
            alpha0: 0.0,
            cm0: 0.0,
        }
    }
}

/// x/c from the leading edge → a (semichords from mid-chord, aft positive).
pub fn pivot_to_a(x_over_c: f64) -> f64 {
    2.0 * x_over_c - 1.0
}

/// The Chebyshev upwash terms of a rigid airfoil: (w̄_0, w̄_1, w̄_0', w̄_1').
#[inline]
pub fn upwash(p: &AttachedParams, i: &SectionInputs) -> (f64, f64, f64, f64) {
    let a = p.pivot_a;
    let w0 = i.plunge_rate + i.u * (i.alpha - p.alpha0) - a * i.alpha_rate;
    let w1 = i.alpha_rate;
    let w0d = i.plunge_acc + i.u_rate * (i.alpha - p.alpha0) + i.u * i.alpha_rate - a * i.alpha_acc;
    (w0, w1, w0d, i.alpha_acc)
}

/// Attached-flow loads for a wake-induced downwash λ̄_0.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct AttachedLoads {
    /// L̄_0, L̄_1 (on ρU_ref²b).
    pub l0: f64,
    pub l1: f64,
    /// Lift and quarter-chord moment coefficients on the local dynamic pressure.
    pub cl: f64,
    pub cm: f64,
    /// Circulatory lift coefficient only (2π f_L Q/u), for the indicial checks.
    pub cl_circ: f64,
    /// Effective angle α_eff = Q/u + α_0 (§2.3), rad.
    pub alpha_eff: f64,
}

#[inline]
pub fn loads(p: &AttachedParams, i: &SectionInputs, lambda0: f64) -> AttachedLoads {
    let (w0, w1, w0d, w1d) = upwash(p, i);
    loads_from_upwash(p, [w0, w1, w0d, w1d], i.u, lambda0)
}

/// §2.1 loads from the upwash terms [w̄_0, w̄_1, w̄_0', w̄_1'] directly (w̄_n = 0 for n ≥ 2).
#[inline]
pub fn loads_from_upwash(p: &AttachedParams, w: [f64; 4], u: f64, lambda0: f64) -> AttachedLoads {
    let [w0, w1, w0d, w1d] = w;
    let q = w0 + 0.5 * w1 - lambda0;
    let l0 = 2.0 * PI * p.f_l * u * q + PI * w0d;
    let l1 = -PI * u * (p.f_l * q - 0.5 * w1) + PI / 8.0 * w1d;
    // Low-speed blend (U → 0): the coefficients are referred to blended_u2(u), exactly u² for
    // |u| ≥ 3u_0 and u_0² at u = 0, so they stay finite when the free stream passes through zero;
    // the generalised loads L̄_n themselves are unblended.
    let u2 = blended_u2(u);
    let us = u2.sqrt();
    AttachedLoads {
        l0,
        l1,
        cl: l0 / u2,
        cm: (-l1 - 0.5 * l0) / (2.0 * u2) + p.cm0,
        cl_circ: 2.0 * PI * p.f_l * q / us,
        alpha_eff: q * u / u2 + p.alpha0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// §9.3: steady α: C_L = 2π f_L α, C_M,c/4 = 0 (no wake downwash at steady state).
    #[test]
    fn steady_flat_plate() {
        let p = AttachedParams::flat_plate(0.25);
        let i = SectionInputs {
            alpha: 0.1,
            u: 1.0,
            ..Default::default()
        };
        let l = loads(&p, &i, 0.0);
        assert!((l.cl - 2.0 * PI * 0.1).abs() < 1e-14);
        assert!(l.cm.abs() < 1e-14);
    }

    /// §9.3: a pure w̄_1 held constant (w̄_0 = 0, no wake downwash after the transient):
    /// C_L = π w̄_1 and C_M,c/4 = −(π/4) w̄_1.
    #[test]
    fn pure_w1_input() {
        let p = AttachedParams::flat_plate(0.5);
        let q = 0.02;
        let l = loads_from_upwash(&p, [0.0, q, 0.0, 0.0], 1.0, 0.0);
        assert!((l.cl - PI * q).abs() < 1e-15);
        assert!((l.cm + PI / 4.0 * q).abs() < 1e-15);
    }

    /// Quasi-steady pitch rate about mid-chord with α = 0 at the instant (a = 0): the
    /// circulatory lift is π α' and the apparent mass adds π w̄_0' = π u α'.
    #[test]
    fn pitch_rate_about_mid_chord() {
        let p = AttachedParams::flat_plate(0.5);
        let q = 0.02;
        let i = SectionInputs {
            alpha_rate: q,
            u: 1.0,
            ..Default::default()
        };
        let l = loads(&p, &i, 0.0);
        assert!((l.cl_circ - PI * q).abs() < 1e-15);
        assert!((l.cl - 2.0 * PI * q).abs() < 1e-15);
    }

    /// Moment about any point x_p: M_p = −b L_1 + x_p L_0; for the quarter chord this is the
    /// C_M formula used above, whatever the pivot.
    #[test]
    fn quarter_chord_moment_identity() {
        let p = AttachedParams {
            pivot_a: 0.3,
            f_l: 1.1,
            alpha0: 0.0,
            cm0: 0.0,
        };
        let i = SectionInputs {
            alpha: 0.05,
            alpha_rate: 0.01,
            alpha_acc: 0.002,
            u: 1.2,
            u_rate: 0.01,
            ..Default::default()
        };
        let l = loads(&p, &i, 0.004);
        let m_c4 = -l.l1 + (-0.5) * l.l0; // on ρU_ref²b², x_p = −b/2
        assert!((l.cm - m_c4 / (2.0 * i.u * i.u)).abs() < 1e-15);
    }
}
