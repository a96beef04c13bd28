//! The exact filter transitions of a whole stall-layer step as one batch ([`StallBatch`]): the
//! rotor's stall advance (`stall_layer`, `Rotor::advance_stall`) first walks the sections and
//! writes the transition requests (r, a, h) — the lift/moment pair of every section (used where
//! the section is in the stall layer), the pulse filters that are not at rest (compacted) —
//! then computes all transitions exp(M h), M = [[0, 1], [−r, −a]], in one loop over the
//! columns, and then applies them. The loop is branch-free (exp and sin/cos or sinh/cosh of
//! `lane_math`, the damping case and h = 0 chosen per lane by selects), so LLVM vectorises it;
//! it is compiled for AVX2 and for baseline x86-64 (SSE2), the best chosen at run time
//! (`multiversion`; AVX-512 was measured slower, see `transitions`), with the same bits on
//! every target (no fused multiply-add). A lane outside the range the lane functions cover
//! (|μh| or |wh| beyond `EXP_LIMIT`, |wh| beyond `TRIG_LIMIT`, or not finite) is recomputed
//! with the libm [`Transition::new`] afterwards; the Cayley–Hamilton algebra is
//! [`Transition::assemble`] in both. The vortex convection's exps (`convect_vortex`) go
//! through [`exp_batch`] the same way.
//!
//! All columns are allocated for every section once ([`StallBatch::for_sections`]); a step
//! only overwrites them (no allocation per step).

use super::lane_math::{self, EXP_LIMIT, TRIG_LIMIT};
use crate::section::stall::{Deficiency, Transition, CRITICAL_BAND};

/// The transition requests of one filter kind as columns: the coefficients r, a and the step
/// h (semichords) of each request, and after [`Requests::solve`] the entries of exp(M h),
/// M = [[0, 1], [−r, −a]], row-major [m00, m01, m10, m11].
#[derive(Debug, Clone, Default)]
pub(super) struct Requests {
    pub(super) r: Vec<f64>,
    pub(super) a: Vec<f64>,
    pub(super) h: Vec<f64>,
    m: [Vec<f64>; 4],
}

impl Requests {
    fn with_len(n: usize) -> Requests {
        let col = || vec![0.0; n];
        Requests {
            r: col(),
            a: col(),
            h: col(),
            m: [col(), col(), col(), col()],
        }
    }

    /// Computes the transitions of the first `n` requests: the vector pass, then libm for the
    /// rare lanes outside its range (the vector pass says whether there is one).
    pub(super) fn solve(&mut self, n: usize) {
        let [m0, m1, m2, m3] = &mut self.m;
        let outside = transitions(
            &self.r[..n],
            &self.a[..n],
            &self.h[..n],
            &mut m0[..n],
            &mut m1[..n],
            &mut m2[..n],
            &mut m3[..n],
        );
        if outside {
            for i in 0..n {
                let (r, a, h) = (self.r[i], self.a[i], self.h[i]);
                if !in_lane_range(r, a, h) {
                    let t = Transition::new(r, a, h).0;
                    for (col, v) in self.m.iter_mut().zip(t) {
                        col[i] = v;
                    }
                }
            }
        }
    }

    /// The entries [m00, m01, m10, m11] of the first `n` transitions as columns (after
    /// [`Self::solve`]).
    #[inline(always)]
    pub(super) fn entries(&self, n: usize) -> [&[f64]; 4] {
        let [m0, m1, m2, m3] = &self.m;
        [&m0[..n], &m1[..n], &m2[..n], &m3[..n]]
    }

    /// The transition of request `i` (after [`Self::solve`]).
    #[inline(always)]
    pub(super) fn transition(&self, i: usize) -> Transition {
        Transition([self.m[0][i], self.m[1][i], self.m[2][i], self.m[3][i]])
    }
}

/// Scratch columns of the batched stall advance (see the module documentation), all of the
/// length of the rotor's sections, allocated once.
#[derive(Debug, Clone, Default)]
pub struct StallBatch {
    /// Per section: the lift/moment pair's request (a section whose pair does not move this
    /// step keeps stale values, computed and not used), whether it moves, and the mid-step
    /// deficiency it moves towards.
    pub(super) primary: Requests,
    pub(super) moves: Vec<bool>,
    pub(super) mid: Vec<Deficiency>,
    /// The pair's forcing terms (E_L, E_M) at the mid-step deficiency.
    pub(super) offset_l: Vec<f64>,
    pub(super) offset_m: Vec<f64>,
    /// Per section: the reduced rate of α_eff over the last step (per semichord travelled).
    pub(super) rate: Vec<f64>,
    /// Per section: the events' last α_eff and reverse-flow flag, gathered as columns.
    pub(super) last_alpha: Vec<f64>,
    pub(super) reverse: Vec<bool>,
    /// Per section: α_eff at the step's start with the inputs before an input change (the
    /// evaluation the shifted history takes), and whether it holds that of this step's start.
    pub(super) alpha_before_change: Vec<f64>,
    pub(super) before_change_valid: bool,
    /// The pulse filters that move this step, compacted: their sections, mean forcings and
    /// requests (the first entries, as many as move).
    pub(super) pulse: Requests,
    pub(super) pulse_section: Vec<usize>,
    pub(super) pulse_force: Vec<f64>,
    /// Per section: the vortex convection's decay and carry rates, the exponents
    /// −(decay + carry)·dt and their exponentials.
    pub(super) decay: Vec<f64>,
    pub(super) carry: Vec<f64>,
    pub(super) exp_arg: Vec<f64>,
    pub(super) exp_val: Vec<f64>,
    /// The secondary-stall lift Γ_s of each section (the convection's source), as a column.
    pub(super) gamma_s: Vec<f64>,
    /// The convection's update g ← C + D g_up per section.
    pub(super) affine_c: Vec<f64>,
    pub(super) affine_d: Vec<f64>,
}

impl StallBatch {
    /// Columns for `n` sections.
    pub(super) fn for_sections(n: usize) -> StallBatch {
        StallBatch {
            primary: Requests::with_len(n),
            moves: vec![false; n],
            mid: vec![Deficiency::default(); n],
            offset_l: vec![0.0; n],
            offset_m: vec![0.0; n],
            rate: vec![0.0; n],
            last_alpha: vec![0.0; n],
            reverse: vec![false; n],
            alpha_before_change: vec![0.0; n],
            before_change_valid: false,
            pulse: Requests::with_len(n),
            pulse_section: vec![0; n],
            pulse_force: vec![0.0; n],
            decay: vec![0.0; n],
            carry: vec![0.0; n],
            exp_arg: vec![0.0; n],
            exp_val: vec![0.0; n],
            gamma_s: vec![0.0; n],
            affine_c: vec![0.0; n],
            affine_d: vec![0.0; n],
        }
    }
}

/// Whether [`transition_lane`] covers (r, a, h): exp(μh) and, in the damping case at hand,
/// the hyperbolic or trigonometric argument w h inside the lane functions' ranges (false for
/// any NaN). Branch-free: the vector pass evaluates it for every lane.
#[inline(always)]
fn in_lane_range(r: f64, a: f64, h: f64) -> bool {
    let mu = -0.5 * a;
    let disc = mu * mu - r;
    let x = (disc.abs().sqrt() * h).abs();
    let limit = if disc > CRITICAL_BAND {
        EXP_LIMIT
    } else {
        TRIG_LIMIT
    };
    ((mu * h).abs() <= EXP_LIMIT) & (x <= limit)
}

/// exp(M h) of one request without a branch: both damping forms computed (the hyperbolic one
/// only if `HYPERBOLIC`: a batch without an over-damped lane skips it), the case chosen by
/// selects as in [`Transition::new`] (whose band [`CRITICAL_BAND`] it shares). The arguments
/// are clamped into the lane functions' ranges so that a lane outside them computes harmless
/// values (it is replaced by the libm transition afterwards).
#[inline(always)]
fn transition_lane<const HYPERBOLIC: bool>(r: f64, a: f64, h: f64) -> [f64; 4] {
    let mu = -0.5 * a;
    let disc = mu * mu - r;
    let w = disc.abs().sqrt();
    let x = w * h;
    let (sn, cs) = lane_math::sin_cos(x.clamp(-TRIG_LIMIT, TRIG_LIMIT));
    let e = lane_math::exp((mu * h).clamp(-EXP_LIMIT, EXP_LIMIT));
    let over = disc > CRITICAL_BAND;
    let critical = !over & (disc >= -CRITICAL_BAND);
    let (c, num) = if HYPERBOLIC {
        let (sh, ch) = lane_math::sinh_cosh(x.clamp(-EXP_LIMIT, EXP_LIMIT));
        if over {
            (ch, sh)
        } else {
            (cs, sn)
        }
    } else {
        (cs, sn)
    };
    let (c, q) = if critical { (1.0, h) } else { (c, num / w) };
    let m = Transition::assemble(r, a, e, c, q).0;
    if h == 0.0 {
        Transition::IDENTITY.0
    } else {
        m
    }
}

/// [`transition_lane`] over the columns (lengths of `r`); returns whether a lane lies outside
/// the lane functions' range ([`in_lane_range`]).
///
/// AVX2 and baseline only: an AVX-512 version (512-bit vectors, LLVM's choice with those
/// features) made the whole internal step slower on an Intel Sapphire Rapids machine, UH-60A
/// 4 × 20 at 4°, best of 12–15 alternating runs: 11.74 µs per step before the batch, 11.40 µs
/// with AVX-512, 10.67 µs with AVX2 (10.70 / 11.54 / 11.74 in a second run; with the
/// collective changing every communication point 18.30 AVX2, 19.56 AVX-512, 19.58 before). The
/// loop itself is 3 % of the step, so the cost is presumably the core's, not the loop's (short
/// bursts of 512-bit arithmetic between scalar code lowering the clock; not isolated).
#[multiversion::multiversion(targets("x86_64+avx2+fma"))]
fn transitions(
    r: &[f64],
    a: &[f64],
    h: &[f64],
    m0: &mut [f64],
    m1: &mut [f64],
    m2: &mut [f64],
    m3: &mut [f64],
) -> bool {
    transitions_lanes(r, a, h, m0, m1, m2, m3)
}

/// The body of [`transitions`], inlined into each of its versions (and, in the tests, into a
/// baseline-x86-64 caller, to check that every version gives the same bits).
#[inline(always)]
fn transitions_lanes(
    r: &[f64],
    a: &[f64],
    h: &[f64],
    m0: &mut [f64],
    m1: &mut [f64],
    m2: &mut [f64],
    m3: &mut [f64],
) -> bool {
    let n = r.len();
    let (a, h) = (&a[..n], &h[..n]);
    let (m0, m1, m2, m3) = (&mut m0[..n], &mut m1[..n], &mut m2[..n], &mut m3[..n]);
    let mut over = 0u64;
    for i in 0..n {
        let mu = -0.5 * a[i];
        over |= (mu * mu - r[i] > CRITICAL_BAND) as u64;
    }
    let mut outside = 0u64;
    // The same loop twice (with and without the hyperbolic form): a branch on `over` inside
    // would be one per lane.
    macro_rules! lanes {
        ($hyperbolic:expr) => {
            for i in 0..n {
                let m = transition_lane::<$hyperbolic>(r[i], a[i], h[i]);
                outside |= !in_lane_range(r[i], a[i], h[i]) as u64;
                m0[i] = m[0];
                m1[i] = m[1];
                m2[i] = m[2];
                m3[i] = m[3];
            }
        };
    }
    if over != 0 {
        lanes!(true);
    } else {
        lanes!(false);
    }
    outside != 0
}

/// Whether the lane exp covers v (false for NaN).
#[inline(always)]
fn exp_in_range(v: f64) -> bool {
    v.abs() <= EXP_LIMIT
}

/// out[i] = e^{x[i]} (equal lengths): the lane exp, and libm for an argument outside
/// ±[`EXP_LIMIT`] or not finite.
pub(super) fn exp_batch(x: &[f64], out: &mut [f64]) {
    if exp_lanes(x, out) {
        for (o, &v) in out.iter_mut().zip(x) {
            if !exp_in_range(v) {
                *o = v.exp();
            }
        }
    }
}

// AVX2 and baseline only, as `transitions` (whose comment has the measurement).
#[multiversion::multiversion(targets("x86_64+avx2+fma"))]
fn exp_lanes(x: &[f64], out: &mut [f64]) -> bool {
    exp_lanes_body(x, out)
}

/// The body of [`exp_lanes`] (inlined into each version, and into the tests' baseline caller).
#[inline(always)]
fn exp_lanes_body(x: &[f64], out: &mut [f64]) -> bool {
    let out = &mut out[..x.len()];
    let mut outside = 0u64;
    for (o, &v) in out.iter_mut().zip(x) {
        *o = lane_math::exp(v.clamp(-EXP_LIMIT, EXP_LIMIT));
        outside |= !exp_in_range(v) as u64;
    }
    outside != 0
}

#[cfg(test)]
mod tests {
    use super::*;

    fn solved(cases: &[(f64, f64, f64)]) -> Requests {
        let mut b = Requests::with_len(cases.len());
        for (i, &(r, a, h)) in cases.iter().enumerate() {
            (b.r[i], b.a[i], b.h[i]) = (r, a, h);
        }
        b.solve(cases.len());
        b
    }

    /// Largest |batched − libm| over the entries, relative to the largest entry (an entry that
    /// is a small difference of large terms, like e^{μh}(c − qμ) near a zero of the response,
    /// carries the terms' absolute error).
    fn batch_error(cases: &[(f64, f64, f64)]) -> f64 {
        let b = solved(cases);
        cases
            .iter()
            .enumerate()
            .map(|(i, &(r, a, h))| {
                let want = Transition::new(r, a, h).0;
                let got = b.transition(i).0;
                let scale = want.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                (0..4)
                    .map(|k| (got[k] - want[k]).abs() / scale)
                    .fold(0.0, f64::max)
            })
            .fold(0.0, f64::max)
    }

    /// The batched transitions agree with the libm `Transition::new` to a few ulp of the
    /// largest entry (each entry is a product of e^{μh}, c or q and the coefficients, each a
    /// few ulp from libm): damped oscillatory (the stall filters at the shipped constants and
    /// deficiencies 0..3, the pulse filter ζ 0.7), over-damped (ζ 1.5, 10), critical (inside the
    /// band and just outside it), small and large steps.
    /// The dispatched version (AVX2 where the CPU has it) and the baseline x86-64 build of the
    /// same loops (their bodies inlined into this test function, which has no target features)
    /// give the same bits: no fused multiply-add anywhere, the same IEEE operations per lane.
    /// Damped, oscillatory, over-damped and critical lanes, steps up to 60 semichords, and the
    /// exp over its whole range and beyond.
    #[test]
    fn every_instruction_set_gives_the_same_bits() {
        let n = 4000;
        let f = |k: usize, s: f64| ((k as f64 * s).fract() - 0.5) * 2.0;
        let r: Vec<f64> = (0..n).map(|k| 4.0 * (1.0 + f(k, 0.618_034))).collect();
        let a: Vec<f64> = (0..n).map(|k| 3.0 * (1.0 + f(k, 0.414_214))).collect();
        let h: Vec<f64> = (0..n).map(|k| 30.0 * (1.0 + f(k, 0.732_051))).collect();
        let entries = || [vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]];
        let ([d0, d1, d2, d3], [b0, b1, b2, b3]) = (&mut entries(), &mut entries());
        let od = transitions(&r, &a, &h, d0, d1, d2, d3);
        let ob = transitions_lanes(&r, &a, &h, b0, b1, b2, b3);
        assert_eq!(od, ob);
        let over = (0..n).filter(|&i| 0.25 * a[i] * a[i] > r[i]).count();
        assert!(over > 100 && over < n - 100, "both damping cases: {over}");
        for (k, (d, b)) in [(d0, b0), (d1, b1), (d2, b2), (d3, b3)].iter().enumerate() {
            for i in 0..n {
                assert_eq!(d[i].to_bits(), b[i].to_bits(), "entry {k} lane {i}");
            }
        }
        let x: Vec<f64> = (0..n).map(|k| 800.0 * f(k, 0.236_068)).collect();
        let (mut ed, mut eb) = (vec![0.0; n], vec![0.0; n]);
        assert_eq!(exp_lanes(&x, &mut ed), exp_lanes_body(&x, &mut eb));
        assert!(ed.iter().zip(&eb).all(|(p, q)| p.to_bits() == q.to_bits()));
    }

    #[test]
    fn batched_transitions_match_libm() {
        let mut cases = Vec::new();
        for &h in &[1e-6, 1e-3, 0.1, 0.5, 1.0, 2.7, 10.0, 60.0] {
            for k in 0..=30 {
                let dl = 0.1 * k as f64;
                let w = 0.284 + 0.271 * dl * dl;
                cases.push((w * w, 0.451 + 6.6e-7 * dl * dl, h));
            }
            for &(omega, zeta) in &[(0.625, 0.7), (0.3, 1.5), (2.0, 10.0), (0.5, 0.05)] {
                cases.push((omega * omega, 2.0 * zeta * omega, h));
            }
            // Critical: μ² = r exactly, and 1e-15, 1e-13 either side.
            for &d in &[0.0, 1e-15, -1e-15, 1e-13, -1e-13, 1e-9, -1e-9] {
                cases.push((0.25 - d, 1.0, h));
            }
        }
        let err = batch_error(&cases);
        // A batch without an over-damped lane takes the loop without the hyperbolic form.
        let not_over: Vec<_> = cases
            .iter()
            .copied()
            .filter(|&(r, a, _)| 0.25 * a * a - r <= CRITICAL_BAND)
            .collect();
        assert!(not_over.len() < cases.len());
        let err_not_over = batch_error(&not_over);
        println!(
            "batched transitions: largest difference from libm {err:.2e} of the entries \
             ({err_not_over:.2e} without over-damped lanes)"
        );
        assert!(
            err < 1e-15 && err_not_over < 1e-15,
            "{err:e} {err_not_over:e}"
        );
    }

    /// h = 0 gives the identity bit for bit, as `Transition::new` does.
    #[test]
    fn no_step_is_the_identity() {
        let b = solved(&[(0.08, 0.45, 0.0), (0.09, 1.0, 0.0), (0.25, 1.0, 0.0)]);
        for i in 0..3 {
            assert_eq!(b.transition(i), Transition::IDENTITY);
        }
    }

    /// Lanes outside the lane functions' ranges take the libm transition itself: a stiff decay
    /// (μh = −2500), a fast oscillation (wh = 5e6) and a NaN coefficient bit for bit.
    #[test]
    fn out_of_range_lanes_take_libm() {
        let cases = [(1e4, 100.0, 50.0), (1e10, 0.0, 50.0), (f64::NAN, 1.0, 1.0)];
        let b = solved(&cases);
        for (i, &(r, a, h)) in cases.iter().enumerate() {
            let bits = |t: Transition| t.0.map(f64::to_bits);
            assert_eq!(bits(b.transition(i)), bits(Transition::new(r, a, h)), "{i}");
        }
        assert!(b.transition(2).0[2].is_nan());
    }

    /// The batched exp equals the lane exp inside the range and libm outside.
    #[test]
    fn exp_batch_covers_every_argument() {
        let x = [-1e4, -701.0, -3.0, 0.0, 0.25, 700.0, 800.0, f64::NAN];
        let mut out = [0.0; 8];
        exp_batch(&x, &mut out);
        for (&v, &o) in x.iter().zip(&out) {
            if v.abs() <= EXP_LIMIT {
                assert_eq!(o, lane_math::exp(v));
                assert!((o - v.exp()).abs() <= 4.5e-16 * v.exp(), "{v}");
            } else {
                assert!(o.to_bits() == v.exp().to_bits() || (o.is_nan() && v.is_nan()));
            }
        }
    }
}
