//! The attached-flow unsteady section terms as the kernel evaluates them per lane: the low-speed
//! blend that fades them out near the reverse-flow boundary, sin α and cos α of the flat-plate
//! apparent mass without a transcendental call per section, and the pitch-rate and
//! apparent-mass increments of the section model with the held inputs' rates.

use super::lane_math;
use super::lanes::Lanes;
use crate::section;

/// Low-speed blend of the unsteady section terms: the attached-flow theory needs a moderate
/// section reduced frequency k = Ω b / U. Near the reverse-flow boundary U → 0 and the pitch-rate
/// term b θ̇ / U would grow without bound, so the terms fade out (C¹ smoothstep) between
/// k = 0.5 and k = 0.25, i.e. U from 2Ωb to 4Ωb; below it the section is quasi-steady.
#[inline]
pub fn low_speed_blend(speed: f64, omega_b: f64) -> f64 {
    let x = ((speed - 2.0 * omega_b) / (2.0 * omega_b)).clamp(0.0, 1.0);
    x * x * (3.0 - 2.0 * x)
}

/// Attached-flow unsteady increments (ΔC_L, ΔC_M) of the section model at one segment
/// (section::rotor_unsteady_increments): pitch rate and apparent mass, with the rates of the held
/// inputs — U̇_T = Ω V_x cos ψ, θ̈ = −Ω²(θ_1c cos ψ + θ_1s sin ψ). The segment has no shed-wake
/// states of its own: the rotor inflow model carries the wake (rotor-inflow.md §4.1,
/// `shed_wake = rotor`). Reverse flow (U_T ≤ 0) stays quasi-steady (the caller's blend is 0).
/// `sin_cos_alpha` = (sin α, cos α) of the section's angle of attack.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(super) fn unsteady_increments(
    semichord: f64,
    speed: f64,
    inv_speed: f64,
    ut: f64,
    up: f64,
    sin_cos_alpha: (f64, f64),
    theta_dot: f64,
    ut_dot: f64,
    theta_ddot: f64,
    f_l: f64,
) -> (f64, f64) {
    // U̇ = U_T U̇_T / U and φ̇ = −U_P U̇_T / U² (U̇_P = 0 with the inputs held), by 1/U.
    let speed_rate = ut * ut_dot * inv_speed;
    let phi_dot = -up * ut_dot * (inv_speed * inv_speed);
    let p = section::AttachedParams {
        pivot_a: -0.5,
        f_l,
        alpha0: 0.0,
        cm0: 0.0,
    };
    section::rotor_unsteady_increments(
        &p,
        semichord,
        speed,
        inv_speed,
        speed_rate,
        sin_cos_alpha,
        theta_dot,
        theta_ddot,
        phi_dot,
    )
}

/// sin α and cos α of a run of `m` sections (α = θ − φ) without a transcendental call per
/// section: sin φ = U_P/U and cos φ = U_T/U from the velocities (of the normal plane on a swept
/// segment, as φ), sin θ and cos θ from the blade pitch's `pitch_sc` (once per blade,
/// [`pitch_sin_cos`]) and each segment's twist's `twist_sc` (once per rotor) by the angle-sum
/// formulas, then sin α = sin θ cos φ − cos θ sin φ and cos α = cos θ cos φ + sin θ sin φ:
/// α's to rounding (`tests::alpha_trig_is_libm_to_rounding`). With structural inputs (`elastic`),
/// whose twist is a section's own, the lane sin/cos of α itself (α is wrapped into [−π, π]).
/// Below the minimum speed the values are not α's and not used (the increments are zero
/// there).
#[inline(always)]
// The lanes' columns and the segments' column indexed in lockstep.
#[allow(clippy::needless_range_loop)]
pub(super) fn alpha_trig_lanes(
    (sp, cp): (f64, f64),
    twist_sc: &[(f64, f64)],
    elastic: bool,
    m: usize,
    l: &mut Lanes,
) {
    if elastic {
        for j in 0..m {
            (l.sin_alpha[j], l.cos_alpha[j]) = lane_math::sin_cos(l.alpha[j]);
        }
        return;
    }
    let twist = &twist_sc[..m];
    for j in 0..m {
        let (stw, ctw) = twist[j];
        let (st, ct) = (sp * ctw + cp * stw, cp * ctw - sp * stw);
        let (cphi, sphi) = (l.ut[j] * l.inv_speed[j], l.up[j] * l.inv_speed[j]);
        l.sin_alpha[j] = st * cphi - ct * sphi;
        l.cos_alpha[j] = ct * cphi + st * sphi;
    }
}

/// (sin, cos) of a blade's pitch θ_0 + θ_1c cos ψ + θ_1s sin ψ: the lane sin/cos (plain
/// arithmetic, the same bits on every target) inside its range, libm beyond it.
#[inline]
pub(super) fn pitch_sin_cos(pitch: f64) -> (f64, f64) {
    if pitch.abs() <= lane_math::TRIG_LIMIT {
        lane_math::sin_cos(pitch)
    } else {
        pitch.sin_cos()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::airfoil::wrap_angle;
    use crate::rotor::fast_math;
    use crate::rotor::lanes::LANES;
    use std::f64::consts::PI;

    /// The kernel's sin α and cos α against libm's of the α the kernel computes
    /// (α = wrap(θ − φ), θ = θ_0 + θ_tw + θ_1c cos ψ + θ_1s sin ψ, φ = atan2(U_P, U_T)) over
    /// pitches and twists of ±40°, every quadrant of (U_T, U_P) and speeds from 0.01 to 300 m/s;
    /// and the structural-input path (the lane sin/cos of α). Each product and sum of the
    /// angle-sum formulas rounds once on quantities of magnitude ≤ 1, and U_T/U, U_P/U are each
    /// a few ulp from cos φ, sin φ: a few 1e-16 in all, and α itself carries the rounding of θ
    /// and of atan2 (2 ulp of π). The bound 1e-13 is ten times the wrapping's rounding of a
    /// 2π-sized sum and far below any physical effect (C_L moves by π ẇ_n δ ≈ 1e-13 at most).
    #[test]
    fn alpha_trig_is_libm_to_rounding() {
        let f = |k: usize, s: f64| (k as f64 * s).fract() - 0.5;
        let mut worst = [0.0f64; 2];
        let mut lanes = Lanes::default();
        for trial in 0..2000 {
            let m = LANES;
            let pitch = 1.4 * f(trial, 0.618_034);
            let (c, s) = (0.6f64, 0.8f64);
            let (coll, cc, cs) = (pitch, 0.1 * f(trial, 0.3), -0.1 * f(trial, 0.7));
            let blade_pitch = coll + cc * c + cs * s;
            let mut twist = [(0.0, 0.0); LANES];
            let mut theta = [0.0; LANES];
            for j in 0..m {
                let k = trial * m + j;
                let tw = 1.4 * f(k, 0.414_214);
                twist[j] = tw.sin_cos();
                theta[j] = coll + tw + cc * c + cs * s;
                let speed = 0.01 * 10f64.powf(4.5 * (f(k, 0.236_068) + 0.5));
                let ang = 2.0 * PI * f(k, 0.732_051);
                let (ut, up) = (speed * ang.cos(), speed * ang.sin());
                lanes.ut[j] = ut;
                lanes.up[j] = up;
                lanes.inv_speed[j] = 1.0 / (ut * ut + up * up).sqrt();
                lanes.alpha[j] = wrap_angle(theta[j] - fast_math::atan2(up, ut));
            }
            for elastic in [false, true] {
                alpha_trig_lanes(pitch_sin_cos(blade_pitch), &twist, elastic, m, &mut lanes);
                for j in 0..m {
                    let (s, c) = lanes.alpha[j].sin_cos();
                    let e = (lanes.sin_alpha[j] - s)
                        .abs()
                        .max((lanes.cos_alpha[j] - c).abs());
                    worst[elastic as usize] = worst[elastic as usize].max(e);
                }
            }
        }
        println!(
            "sin/cos α against libm: {:.2e} (rigid), {:.2e} (structural)",
            worst[0], worst[1]
        );
        assert!(worst[0] < 1e-13 && worst[1] < 1e-13, "{worst:?}");
        // A pitch beyond the lane function's range takes libm.
        assert_eq!(pitch_sin_cos(2e5), 2e5f64.sin_cos());
    }

    /// The flat-plate apparent mass against its limits. Small angles: the thin-airfoil form
    /// (U̇ α + U(θ̇ − φ̇) − a b θ̈, all on the lift) to second order in α, the difference of
    /// sin α from α and of cos α from 1 (|ΔC_L| ≤ π |ẇ| α²/2·(1 + 1/3) with margin). At α = 90°
    /// the apparent-mass force is normal to the chord, i.e. along the flow: no lift from it (the
    /// lift increment is the circulatory pitch-rate term alone), while the moment keeps the
    /// whole normal force; and U̇ then acts fully (sin α = 1) where α̇ does not (cos α = 0).
    #[test]
    fn flat_plate_apparent_mass_limits() {
        let (b, speed, theta_dot, ut_dot, theta_ddot, f_l) = (0.2, 80.0, 3.0, -4000.0, -900.0, 1.0);
        let inv = 1.0 / speed;
        // (U_T, U_P) at U = 80 m/s and the inflow angle φ.
        let at = |phi: f64, alpha: f64| {
            let (ut, up) = (speed * phi.cos(), speed * phi.sin());
            unsteady_increments(
                b,
                speed,
                inv,
                ut,
                up,
                alpha.sin_cos(),
                theta_dot,
                ut_dot,
                theta_ddot,
                f_l,
            )
        };
        let thin = |phi: f64, alpha: f64| {
            let (ut, up) = (speed * phi.cos(), speed * phi.sin());
            let b_u = b * inv;
            let (rate, acc) = (b_u * theta_dot, b_u * b_u * theta_ddot);
            let u_rate = b_u * (ut * ut_dot * inv) * inv;
            let phi_dot = -up * ut_dot * inv * inv;
            let w0d = u_rate * alpha + (rate - b_u * phi_dot) + 0.5 * acc;
            let q = 0.5 * rate + 0.5 * rate;
            let l0 = 2.0 * PI * f_l * q + PI * w0d;
            let l1 = -PI * (f_l * q - 0.5 * rate) + PI / 8.0 * acc;
            (l0, (-l1 - 0.5 * l0) / 2.0, w0d)
        };
        for &alpha in &[1e-3, -0.01, 0.05, -0.1] {
            let (cl, cm) = at(0.2, alpha);
            let (cl0, cm0, w0d) = thin(0.2, alpha);
            let bound = 1.5 * PI * w0d.abs().max(1e-3) * alpha * alpha;
            assert!((cl - cl0).abs() <= bound, "{alpha}: {cl} {cl0} {bound}");
            assert!((cm - cm0).abs() <= bound, "{alpha}: {cm} {cm0}");
        }
        // α = 90° (to rounding of cos(π/2)): the circulatory lift 2π f_L (−a + ½) b θ̇/U only.
        let (cl, _) = at(-1.0, 0.5 * PI);
        let circulatory = 2.0 * PI * f_l * b * theta_dot * inv;
        assert!((cl - circulatory).abs() < 1e-14, "{cl} {circulatory}");
    }
}
