//! Yawed (swept) flow, independence principle baseline (airloads-2d.md §6, \[P\]): the section
//! works with the velocity normal to the leading edge, U_n = U cos Λ, and the angle in the
//! normal plane, α_n = atan(tan α / cos Λ) for a streamwise angle α; coefficients referred to
//! the total velocity are cos²Λ times the normal-plane ones. For small α this lowers the lift
//! slope referred to U by cos Λ.

/// Streamwise angle and its τ-derivatives → normal-plane angle and derivatives, exactly
/// (f(α) = atan(tan α / c), c = cos Λ; α_n' = f'α', α_n'' = f'α'' + f''α'²).
pub fn normal_plane_angle(alpha: f64, rate: f64, acc: f64, cos_sweep: f64) -> (f64, f64, f64) {
    let c = cos_sweep;
    let (s, co) = alpha.sin_cos();
    let an = s.atan2(c * co);
    let d = c * c * co * co + s * s;
    let f1 = c / d;
    let f2 = -c * (2.0 * s * co) * (1.0 - c * c) / (d * d);
    (an, f1 * rate, f1 * acc + f2 * rate * rate)
}

/// Normal-plane coefficient → coefficient on the total dynamic pressure.
#[inline]
pub fn refer_to_total(c_normal: f64, cos_sweep: f64) -> f64 {
    c_normal * cos_sweep * cos_sweep
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derivatives_match_finite_differences() {
        let c = 30f64.to_radians().cos();
        let f = |a: f64| normal_plane_angle(a, 0.0, 0.0, c).0;
        let (a, h) = (0.3, 1e-5);
        let (_, d1, _) = normal_plane_angle(a, 1.0, 0.0, c);
        let (_, _, d2) = normal_plane_angle(a, 1.0, 0.0, c);
        assert!((d1 - (f(a + h) - f(a - h)) / (2.0 * h)).abs() < 1e-8);
        assert!((d2 - (f(a + h) - 2.0 * f(a) + f(a - h)) / (h * h)).abs() < 1e-4);
        // No sweep: identity.
        assert_eq!(normal_plane_angle(0.2, 0.1, 0.01, 1.0), (0.2, 0.1, 0.01));
    }

    /// Small angles: C_L referred to U is cos²Λ · 2π α/cos Λ = 2π α cos Λ.
    #[test]
    fn lift_slope_falls_by_cos_sweep() {
        let c = 30f64.to_radians().cos();
        let a = 1e-4;
        let (an, _, _) = normal_plane_angle(a, 0.0, 0.0, c);
        let cl = refer_to_total(2.0 * std::f64::consts::PI * an, c);
        assert!((cl / (2.0 * std::f64::consts::PI * a) - c).abs() < 1e-7);
    }
}
