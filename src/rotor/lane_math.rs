//! exp, sin/cos and sinh/cosh written for loops over arrays: straight-line f64 arithmetic,
//! integer operations on the bit patterns and selects, no branch and no call, so that LLVM
//! vectorises a loop that calls them (the rotor's batched stall transitions,
//! `rotor::stall_batch`). Each function is exact to a few ulp on a stated argument range and
//! says nothing outside it: the caller checks the range and takes the libm function there.
//!
//! * exp (Cody–Waite): x = n ln 2 + s, n = round(x / ln 2), |s| ≤ ½ ln 2, with ln 2 in two
//!   parts (fdlibm's ln2_hi has 32 significant bits, so n ln2_hi is exact for |n| < 2²¹);
//!   e^s by its Taylor series to s¹³ (truncation s¹⁴/14! < 6e-18 relative at |s| = ½ ln 2),
//!   summed by Estrin's scheme with 1 + s added last (Sleef's order);
//!   2ⁿ built in the exponent field.
//! * sin/cos (Cephes `sin.c`, S. L. Moshier, public domain): x = n π/2 + z, |z| ≤ π/4, with π/2
//!   in three parts (2 × Cephes DP1..DP3; n · part exact for |n| < 2³⁰), Cephes' minimax
//!   polynomials for sin z and cos z (relative error 1.1e-17 and 1.1e-18 on [0, π/4]), and the
//!   quadrant n mod 4 choosing and signing them.
//! * sinh/cosh from one exp, cosh = (eˣ + e⁻ˣ)/2 and sinh = (eˣ − e⁻ˣ)/2 for |x| ≥ 1, sinh by
//!   its Taylor series to x¹⁷ below 1 (where the difference would cancel; truncation
//!   1/19! < 1e-17 relative at |x| = 1).
//!
//! No fused multiply-add: Rust does not contract a·b + c, so every target of a multiversioned
//! caller (AVX-512, AVX2, baseline SSE2) computes the same bits.

// Constants as their sources print them (more digits than an f64 holds; they round to the same).
#![allow(clippy::excessive_precision)]

/// |x| ≤ EXP_LIMIT: 2ⁿ stays a normal number (|n| ≤ 1010) and e^±x neither overflows nor is
/// subnormal.
pub const EXP_LIMIT: f64 = 700.0;
/// |x| ≤ TRIG_LIMIT: n = round(2x/π) < 2³⁰, so n times each part of π/2 is exact.
pub const TRIG_LIMIT: f64 = 1.0e5;

/// 1.5 · 2⁵²: for |t| < 2⁵¹, t + ROUNDER lies in [2⁵², 2⁵³), where the spacing is 1, so the sum
/// is t rounded to an integer (ties to even) and its low mantissa bits hold that integer.
const ROUNDER: f64 = 6_755_399_441_055_744.0;

/// round(t) as f64 and as an integer, for |t| < 2⁵¹.
#[inline(always)]
fn round_int(t: f64) -> (f64, i64) {
    let big = t + ROUNDER;
    let n = big - ROUNDER;
    let k = (big.to_bits() as i64).wrapping_sub(ROUNDER.to_bits() as i64);
    (n, k)
}

/// x with its sign flipped where `flip`.
#[inline(always)]
fn negate_if(x: f64, flip: bool) -> f64 {
    f64::from_bits(x.to_bits() ^ ((flip as u64) << 63))
}

const LN2_HI: f64 = 6.931_471_803_691_238_164_90e-1;
const LN2_LO: f64 = 1.908_214_929_270_587_700_02e-10;

/// 1/k!, k = 0..=17 (the factorials are exact in f64; each quotient is correctly rounded).
const INV_FACT: [f64; 18] = [
    1.0,
    1.0,
    1.0 / 2.0,
    1.0 / 6.0,
    1.0 / 24.0,
    1.0 / 120.0,
    1.0 / 720.0,
    1.0 / 5_040.0,
    1.0 / 40_320.0,
    1.0 / 362_880.0,
    1.0 / 3_628_800.0,
    1.0 / 39_916_800.0,
    1.0 / 479_001_600.0,
    1.0 / 6_227_020_800.0,
    1.0 / 87_178_291_200.0,
    1.0 / 1_307_674_368_000.0,
    1.0 / 20_922_789_888_000.0,
    1.0 / 355_687_428_096_000.0,
];

/// eˣ for |x| ≤ [`EXP_LIMIT`].
#[inline(always)]
pub fn exp(x: f64) -> f64 {
    let (n, k) = round_int(x * std::f64::consts::LOG2_E);
    let s = (x - n * LN2_HI) - n * LN2_LO;
    // e^s = 1 + s + s² U(s), U(s) = Σ_{k=0}^{11} s^k/(k + 2)!, U by Estrin's scheme (four
    // dependent multiply-adds instead of Horner's eleven: the loops over a rotor's sections are
    // short, so latency, not throughput, bounds them); the two largest terms added last.
    let u = |k: usize| INV_FACT[k + 2];
    let s2 = s * s;
    let s4 = s2 * s2;
    let s8 = s4 * s4;
    let pair = |k: usize| u(k) + u(k + 1) * s;
    let quad = |k: usize| pair(k) + pair(k + 2) * s2;
    let big_u = (quad(0) + quad(4) * s4) + quad(8) * s8;
    let p = (s2 * big_u + s) + 1.0;
    let scale = f64::from_bits((k.wrapping_add(1023) as u64) << 52);
    p * scale
}

// π/2 = PIO2_1 + PIO2_2 + PIO2_3 to 4e-32 (twice Cephes' DP1, DP2, DP3 for π/4; 23, 21 and 49
// significant bits).
const PIO2_1: f64 = 2.0 * 7.853_981_256_484_985_351_56e-1;
const PIO2_2: f64 = 2.0 * 3.774_894_707_930_798_176_68e-8;
const PIO2_3: f64 = 2.0 * 2.695_151_429_079_059_526_45e-15;

// Cephes sin.c: sin z = z + z³ S(z²), cos z = 1 − z²/2 + z⁴ C(z²) on |z| ≤ π/4.
const SIN: [f64; 6] = [
    1.589_623_015_765_465_680_60e-10,
    -2.505_074_776_285_780_728_66e-8,
    2.755_731_362_138_572_452_13e-6,
    -1.984_126_982_958_953_859_96e-4,
    8.333_333_333_322_118_588_78e-3,
    -1.666_666_666_666_663_072_95e-1,
];
const COS: [f64; 6] = [
    -1.135_853_652_138_768_173_00e-11,
    2.087_570_084_197_473_167_78e-9,
    -2.755_731_417_929_673_881_12e-7,
    2.480_158_728_885_170_453_48e-5,
    -1.388_888_888_887_305_641_16e-3,
    4.166_666_666_666_659_292_18e-2,
];

#[inline(always)]
fn horner(c: &[f64; 6], x: f64) -> f64 {
    let mut p = c[0];
    for &ck in &c[1..] {
        p = p * x + ck;
    }
    p
}

/// (sin x, cos x) for |x| ≤ [`TRIG_LIMIT`].
#[inline(always)]
pub fn sin_cos(x: f64) -> (f64, f64) {
    let (n, k) = round_int(x * std::f64::consts::FRAC_2_PI);
    let z = ((x - n * PIO2_1) - n * PIO2_2) - n * PIO2_3;
    let zz = z * z;
    let s = z + z * zz * horner(&SIN, zz);
    let c = 1.0 - 0.5 * zz + zz * zz * horner(&COS, zz);
    // x = n π/2 + z: sin x = s, c, −s, −c and cos x = c, −s, −c, s for n mod 4 = 0, 1, 2, 3.
    let odd = k & 1 != 0;
    let (sn, cs) = if odd { (c, s) } else { (s, c) };
    (
        negate_if(sn, k & 2 != 0),
        negate_if(cs, k.wrapping_add(1) & 2 != 0),
    )
}

/// (sinh x, cosh x) for |x| ≤ [`EXP_LIMIT`].
#[inline(always)]
pub fn sinh_cosh(x: f64) -> (f64, f64) {
    let ax = x.abs();
    let e = exp(ax);
    let inv = 1.0 / e;
    let cosh = 0.5 * (e + inv);
    let large = 0.5 * (e - inv);
    let x2 = x * x;
    let mut p = INV_FACT[17];
    for j in (1..8).rev() {
        p = p * x2 + INV_FACT[2 * j + 1];
    }
    let small = x + x * x2 * p;
    let sinh = if ax < 1.0 { small } else { large.copysign(x) };
    (sinh, cosh)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Distance in units in the last place of the reference (its spacing at |want|).
    fn ulps(got: f64, want: f64) -> f64 {
        if got == want {
            return 0.0;
        }
        let spacing = f64::from_bits(want.abs().to_bits() + 1) - want.abs();
        (got - want).abs() / spacing
    }

    /// Arguments spread over [−limit, limit]: uniform steps plus a geometric sweep of small
    /// magnitudes (where a relative error shows first).
    fn arguments(limit: f64) -> impl Iterator<Item = f64> {
        let n = 200_000;
        let uniform = (0..=n).map(move |k| limit * (2.0 * k as f64 / n as f64 - 1.0));
        let small = (0..2_000).flat_map(move |k| {
            let x = limit * 10f64.powf(-20.0 * k as f64 / 2_000.0);
            [x, -x]
        });
        uniform.chain(small)
    }

    fn worst(f: impl Fn(f64) -> (f64, f64), args: impl Iterator<Item = f64>) -> f64 {
        args.map(|x| {
            let (got, want) = f(x);
            ulps(got, want)
        })
        .fold(0.0, f64::max)
    }

    /// exp against libm over its whole range: both are within about 1 ulp of e^x (the Taylor
    /// truncation is 0.05 ulp; the rest is rounding in the reduction, about ten operations of
    /// Horner's rule and the scaling), so 2 ulp between them.
    #[test]
    fn exp_matches_libm() {
        let w = worst(|x| (exp(x), x.exp()), arguments(EXP_LIMIT));
        println!("exp: largest difference from libm {w} ulp");
        assert!(w <= 2.0, "exp: {w} ulp");
        assert_eq!(exp(0.0), 1.0);
    }

    /// sin and cos against libm within 2 ulp of the reference's spacing (the polynomials are
    /// 0.1 ulp; rounding of the reduced argument and the polynomial evaluation a little over
    /// 1 ulp), over the whole range — the reduction with π/2 in three parts keeps the reduced
    /// argument exact to ~1e-27 up to TRIG_LIMIT.
    #[test]
    fn sin_cos_match_libm() {
        let ws = worst(|x| (sin_cos(x).0, x.sin()), arguments(TRIG_LIMIT));
        let wc = worst(|x| (sin_cos(x).1, x.cos()), arguments(TRIG_LIMIT));
        // Over the range the filter transitions reach (w h ≤ 100), where each value of sin/cos
        // is used, the same bound.
        let ws_near = worst(|x| (sin_cos(x).0, x.sin()), arguments(100.0));
        let wc_near = worst(|x| (sin_cos(x).1, x.cos()), arguments(100.0));
        println!("sin {ws} ulp, cos {wc} ulp (|x| <= 100: {ws_near}, {wc_near})");
        assert!(ws <= 2.0 && wc <= 2.0, "sin {ws} ulp, cos {wc} ulp");
        assert!(ws_near <= 2.0 && wc_near <= 2.0, "{ws_near} {wc_near}");
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
    }

    /// sinh and cosh against libm: 2 ulp (exp's error plus one subtraction or addition of e⁻ˣ,
    /// which does not cancel above 1; the series below 1 is 0.1 ulp of rounding).
    #[test]
    fn sinh_cosh_match_libm() {
        let ws = worst(|x| (sinh_cosh(x).0, x.sinh()), arguments(EXP_LIMIT));
        let wc = worst(|x| (sinh_cosh(x).1, x.cosh()), arguments(EXP_LIMIT));
        let ws_near = worst(|x| (sinh_cosh(x).0, x.sinh()), arguments(2.0));
        println!("sinh {ws} ulp (|x| <= 2: {ws_near}), cosh {wc} ulp");
        assert!(
            ws <= 2.0 && wc <= 2.0 && ws_near <= 2.0,
            "{ws} {wc} {ws_near}"
        );
        assert_eq!(sinh_cosh(0.0), (0.0, 1.0));
    }
}
