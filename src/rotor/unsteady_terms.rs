//! The attached-flow unsteady section terms as the kernel evaluates them per lane: the low-speed
//! blend that fades them out near the reverse-flow boundary, and the pitch-rate and
//! apparent-mass increments of the section model with the held inputs' rates.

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
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(super) fn unsteady_increments(
    semichord: f64,
    speed: f64,
    inv_speed: f64,
    ut: f64,
    up: f64,
    alpha: f64,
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
        &p, semichord, speed, inv_speed, speed_rate, alpha, theta_dot, theta_ddot, phi_dot,
    )
}
