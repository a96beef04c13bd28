//! atan2 for the section inflow angle, the one transcendental function every section needs on
//! every evaluation. The Cephes `atan` (S. L. Moshier, public domain): range reduction to
//! |x| ≤ 0.66 and a (4, 5) rational approximation, peak relative error about 1.8e-16 — as
//! accurate as the libm call (tested against it) and several times cheaper.

// The constants as Cephes prints them (more digits than an f64 holds; they round to the same).
#![allow(clippy::excessive_precision)]

use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

const P: [f64; 5] = [
    -8.750_608_600_031_904_122_785E-1,
    -1.615_753_718_733_365_076_637E1,
    -7.500_855_792_314_704_667_340E1,
    -1.228_866_684_490_136_173_410E2,
    -6.485_021_904_942_025_371_773E1,
];
const Q: [f64; 5] = [
    2.485_846_490_142_306_297_962E1,
    1.650_270_098_316_988_542_046E2,
    4.328_810_604_912_902_668_951E2,
    4.853_903_996_359_136_964_868E2,
    1.945_506_571_482_613_964_425E2,
];
const MOREBITS: f64 = 6.123_233_995_736_765_886_130E-17;
const T3P8: f64 = 2.414_213_562_373_095_048_80;

/// atan(x) for x ≥ 0: the Cephes range reduction (three intervals) with each case chosen by a
/// select, not a branch, so that it also serves the lanes of a vectorised loop.
#[inline(always)]
fn atan_pos(x: f64) -> f64 {
    let big = x > T3P8;
    let small = x <= 0.66;
    let (y0, more) = if big {
        (FRAC_PI_2, MOREBITS)
    } else if small {
        (0.0, 0.0)
    } else {
        (FRAC_PI_4, 0.5 * MOREBITS)
    };
    // One division for the three reductions −1/x, x (= x/1, exact) and (x − 1)/(x + 1): the
    // numerator and denominator are selected first (the kernel's lanes are divider-bound).
    let (num, den) = if big {
        (-1.0, x)
    } else if small {
        (x, 1.0)
    } else {
        (x - 1.0, x + 1.0)
    };
    let x = num / den;
    let z = x * x;
    let p = (((P[0] * z + P[1]) * z + P[2]) * z + P[3]) * z + P[4];
    let q = ((((z + Q[0]) * z + Q[1]) * z + Q[2]) * z + Q[3]) * z + Q[4];
    y0 + (x * z * p / q + x + more)
}

/// atan2(y, x) in (−π, π], as `f64::atan2` for finite arguments (signed zeros: atan2(±0, x ≥ 0)
/// = ±0, atan2(±0, x < 0) = ±π).
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    if !(x.is_finite() && y.is_finite()) {
        return y.atan2(x);
    }
    if x == 0.0 {
        return if y == 0.0 {
            y.atan2(x)
        } else {
            FRAC_PI_2.copysign(y)
        };
    }
    atan2_lane(y, x)
}

/// [`atan2`] without its special cases, for the lanes of a vectorised loop (no branches): bit
/// for bit `atan2` wherever [`atan2_lane_exact`] holds (finite arguments, x ≠ 0); the caller
/// recomputes the other lanes with [`atan2`].
#[inline(always)]
pub fn atan2_lane(y: f64, x: f64) -> f64 {
    let a = atan_pos((y / x).abs());
    let a = if x > 0.0 { a } else { PI - a };
    a.copysign(y)
}

/// Whether [`atan2_lane`] equals [`atan2`] at (y, x): both finite and x ≠ 0.
#[inline(always)]
pub fn atan2_lane_exact(y: f64, x: f64) -> bool {
    x.is_finite() && y.is_finite() && x != 0.0
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Against libm over all quadrants and magnitudes: within 2 ulp of π.
    #[test]
    fn matches_libm() {
        let mut worst: f64 = 0.0;
        for k in 0..200_000 {
            let t = k as f64;
            let y =
                ((t * 0.618_034).fract() - 0.5) * 10f64.powf(4.0 * (t * 0.414_214).fract() - 2.0);
            let x =
                ((t * 0.732_051).fract() - 0.5) * 10f64.powf(4.0 * (t * 0.236_068).fract() - 2.0);
            worst = worst.max((atan2(y, x) - y.atan2(x)).abs());
        }
        assert!(worst <= 2.0 * f64::EPSILON * PI, "{worst}");
        for (y, x) in [
            (0.0, 1.0),
            (-0.0, 1.0),
            (0.0, -1.0),
            (-0.0, -1.0),
            (1.0, 0.0),
            (-1.0, 0.0),
        ] {
            assert_eq!(atan2(y, x).to_bits(), f64::atan2(y, x).to_bits(), "{y} {x}");
        }
        assert!(atan2(f64::NAN, 1.0).is_nan());
    }

    /// The lane form is what `atan2` evaluates past its special cases, so `matches_libm` covers
    /// it over all quadrants; here the points where its selects switch between the three
    /// reduction intervals (|y/x| = 0.66 and tan 3π/8) and the floats either side of them, in
    /// all four quadrants, against libm within the same 2 ulp of π, and the special cases it
    /// leaves to `atan2` are the ones that predicate names.
    #[test]
    fn lane_form_at_the_interval_boundaries() {
        let mut checked = 0;
        for t in [0.66, T3P8] {
            for r in [t.next_down(), t, t.next_up()] {
                for (sy, sx) in [(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)] {
                    let (y, x) = (sy * r * 3.0, sx * 3.0);
                    assert!(atan2_lane_exact(y, x));
                    let err = (atan2_lane(y, x) - y.atan2(x)).abs();
                    assert!(err <= 2.0 * f64::EPSILON * PI, "{y} {x}: {err}");
                    checked += 1;
                }
            }
        }
        assert_eq!(checked, 24);
        for (y, x) in [
            (1.0, 0.0),
            (0.0, 0.0),
            (f64::NAN, 1.0),
            (1.0, f64::INFINITY),
        ] {
            assert!(!atan2_lane_exact(y, x));
        }
    }
}
