//! The column passes of the rotor's stall advance (`stall_layer`) that are not filter
//! transitions: the first pass, which writes the lift/moment pairs' transition requests
//! ([`primary_requests`]), and the vortex convection's rates and affine update
//! ([`convection_rates`], [`convection_affine`]). Each is a branch-free loop over columns,
//! compiled for AVX2 and for baseline x86-64 and chosen at run time (`multiversion`, as the
//! batched transitions of `stall_batch`), with the same bits on every target (the same IEEE
//! operations, no fused multiply-add; tested). Their divisions, scalar inside the stall
//! advance, were its largest cost by wall time (perf by source line, issue 13).

use super::stall_step::STALL_STEP_LIMIT;
use crate::section::stall::{Deficiency, StallParams};

/// The filter turns ω·Δσ (rad) over which the mid-step extrapolation of the deficiency fades
/// out: full below the first, none above the second (the internal step's bound, so that a
/// section the bound holds at its limit takes the deficiency held over the step). Attached flow
/// turns by ω·Δσ ≈ 0.3–0.8 at the default step and keeps its second-order extrapolation.
pub(super) const EXTRAPOLATION_FADE: (f64, f64) = (1.0, STALL_STEP_LIMIT);

/// The columns the first pass of the stall advance reads ([`primary_requests`]), all of the
/// sections' length: the evaluation's static deficiencies, speeds, α_eff and slow-downs, whether
/// the section is in the stall layer, and its events' last α_eff and reverse-flow flag gathered
/// into columns.
pub(super) struct RequestInputs<'a> {
    pub(super) def_l: &'a [f64],
    pub(super) def_m: &'a [f64],
    pub(super) speed: &'a [f64],
    pub(super) alpha_eff: &'a [f64],
    pub(super) last_alpha: &'a [f64],
    pub(super) slow_down: &'a [f64],
    pub(super) active: &'a [bool],
    pub(super) reverse: &'a [bool],
}

impl RequestInputs<'_> {
    /// The sections `r` of every column.
    pub(super) fn at(&self, r: std::ops::Range<usize>) -> RequestInputs<'_> {
        RequestInputs {
            def_l: &self.def_l[r.clone()],
            def_m: &self.def_m[r.clone()],
            speed: &self.speed[r.clone()],
            alpha_eff: &self.alpha_eff[r.clone()],
            last_alpha: &self.last_alpha[r.clone()],
            slow_down: &self.slow_down[r.clone()],
            active: &self.active[r.clone()],
            reverse: &self.reverse[r],
        }
    }
}

/// What the first pass writes: the deficiency history (the previous step's in, this step's out),
/// the mid-step deficiency, the rate of α_eff per semichord, the lift/moment pair's request
/// (r, a, h) and whether the pair moves.
pub(super) struct RequestOutputs<'a> {
    pub(super) prev: &'a mut [Deficiency],
    pub(super) mid: &'a mut [Deficiency],
    pub(super) rate: &'a mut [f64],
    pub(super) r: &'a mut [f64],
    pub(super) a: &'a mut [f64],
    pub(super) h: &'a mut [f64],
    pub(super) moves: &'a mut [bool],
    /// The pair's forcing terms at the mid-step deficiency
    /// ([`StallParams::equilibrium_offsets`]).
    pub(super) offset_l: &'a mut [f64],
    pub(super) offset_m: &'a mut [f64],
}

impl RequestOutputs<'_> {
    /// The sections `r` of every column.
    pub(super) fn at(&mut self, r: std::ops::Range<usize>) -> RequestOutputs<'_> {
        RequestOutputs {
            prev: &mut self.prev[r.clone()],
            mid: &mut self.mid[r.clone()],
            rate: &mut self.rate[r.clone()],
            r: &mut self.r[r.clone()],
            a: &mut self.a[r.clone()],
            h: &mut self.h[r.clone()],
            moves: &mut self.moves[r.clone()],
            offset_l: &mut self.offset_l[r.clone()],
            offset_m: &mut self.offset_m[r],
        }
    }
}

/// The first pass of the stall advance (`Rotor::advance_stall`), branch-free over all sections:
/// the mid-step deficiency Δ + ρ (Δ − Δ_prev) with ρ = ratio where the section's filters turn
/// by ω·Δσ ≤ [`EXTRAPOLATION_FADE`].0 over the step, faded linearly to ρ = 0 (the deficiency held)
/// at [`EXTRAPOLATION_FADE`].1 and beyond (the extrapolation doubles an alternating forcing,
/// which a filter that fast amplifies: `stall_step`), the distance step Δσ = U dt / b, the rate
/// (α_eff − α_eff,last)/Δσ (0 for Δσ ≤ 0) and the pair's coefficients
/// ([`StallParams::filter_rates`]). A section that does not move its filters this step (out of
/// the stall layer, or restarting from reverse flow) gets the identity's request (h = 0, and
/// r = a = 0 so that no NaN of a non-stall-layer evaluation reaches the batch). Its four
/// divisions a section were a fifth of the advance's wall time as scalar code (perf by source
/// line): compiled for AVX2 and baseline x86-64 like `stall_batch::transitions` (the same bits: the same
/// IEEE operations, no fused multiply-add).
#[multiversion::multiversion(targets("x86_64+avx2+fma"))]
pub(super) fn primary_requests(
    p: &StallParams,
    b: &[f64],
    dt: f64,
    ratio: f64,
    i: &RequestInputs,
    o: &mut RequestOutputs,
) {
    primary_requests_lanes(p, b, dt, ratio, i, o)
}

/// The body of [`primary_requests`] (inlined into each version, and into the tests' baseline
/// caller).
#[inline(always)]
fn primary_requests_lanes(
    p: &StallParams,
    b: &[f64],
    dt: f64,
    ratio: f64,
    i: &RequestInputs,
    o: &mut RequestOutputs,
) {
    let n = i.def_l.len();
    let (def_m, speed, alpha_eff, last_alpha, slow_down, active, reverse) = (
        &i.def_m[..n],
        &i.speed[..n],
        &i.alpha_eff[..n],
        &i.last_alpha[..n],
        &i.slow_down[..n],
        &i.active[..n],
        &i.reverse[..n],
    );
    let b = &b[..n];
    let (prev, mid, rate, r, a, h, moves) = (
        &mut o.prev[..n],
        &mut o.mid[..n],
        &mut o.rate[..n],
        &mut o.r[..n],
        &mut o.a[..n],
        &mut o.h[..n],
        &mut o.moves[..n],
    );
    let (offset_l, offset_m) = (&mut o.offset_l[..n], &mut o.offset_m[..n]);
    for k in 0..n {
        let d = Deficiency {
            lift: i.def_l[k],
            moment: def_m[k],
        };
        let before = std::mem::replace(&mut prev[k], d);
        let dsigma = speed[k] * dt / b[k];
        // The filter's turn over the step, ω Δσ, and the extrapolation's weight: exactly 1
        // (the same bits as without the fade) up to the fade's start.
        let turn = (p.r0 + p.r2 * d.lift * d.lift) / slow_down[k] * dsigma;
        let (start, end) = EXTRAPOLATION_FADE;
        let weight = ((end - turn) / (end - start)).clamp(0.0, 1.0);
        let rho = ratio * weight;
        let m = Deficiency {
            lift: d.lift + rho * (d.lift - before.lift),
            moment: d.moment + rho * (d.moment - before.moment),
        };
        let q = (alpha_eff[k] - last_alpha[k]) / dsigma;
        let (rr, aa) = p.filter_rates(m.lift, slow_down[k]);
        let on = active[k] & !reverse[k];
        moves[k] = on;
        mid[k] = m;
        (offset_l[k], offset_m[k]) = p.equilibrium_offsets(m);
        rate[k] = if dsigma > 0.0 { q } else { 0.0 };
        (r[k], a[k], h[k]) = if on {
            (rr, aa, dsigma)
        } else {
            (0.0, 0.0, 0.0)
        };
    }
}

/// What the vortex convection's rates read (`Rotor::convect_vortex`): the pulse filter's ω_s,
/// the semichord, the step, the segments' widths and, per section, whether it is in the stall
/// layer, its speed, slow-down and radial velocity.
pub(super) struct ConvectionInputs<'a> {
    /// ω_s of the rotor's stall set, and per section that of its own where the blade has
    /// several (empty: `pulse_omega` everywhere).
    pub(super) pulse_omega: f64,
    pub(super) pulse_omega_sections: &'a [f64],
    /// Per section, the semichord (m).
    pub(super) b: &'a [f64],
    pub(super) dt: f64,
    pub(super) dr: &'a [f64],
    pub(super) active: &'a [bool],
    pub(super) speed: &'a [f64],
    pub(super) slow_down: &'a [f64],
    pub(super) ur: &'a [f64],
}

/// The convection's rates per section: decay ω_s U/(b f_d), carry |U_R|/Δr and the exponent
/// −(decay + carry) dt; 0 out of the stall layer (where g is set to Γ_s, and the slow-down and
/// speed are not those of a stall-layer evaluation). Blade by blade over its segments (slices
/// of one blade's length, so that the loop vectorises, its two divisions a section four at a
/// time; a loop over all sections with the segment's Δr from a cycling iterator stayed
/// scalar), compiled for AVX2 and baseline x86-64 like `stall_batch::transitions` (the same bits).
#[multiversion::multiversion(targets("x86_64+avx2+fma"))]
pub(super) fn convection_rates(
    i: &ConvectionInputs,
    nq: usize,
    decay: &mut [f64],
    carry: &mut [f64],
    exp_arg: &mut [f64],
) {
    convection_rates_lanes(i, nq, decay, carry, exp_arg)
}

#[inline(always)]
fn convection_rates_lanes(
    i: &ConvectionInputs,
    nq: usize,
    decay: &mut [f64],
    carry: &mut [f64],
    exp_arg: &mut [f64],
) {
    let nk = i.dr.len();
    for q in 0..nq {
        let at = q * nk..(q + 1) * nk;
        let b = &i.b[at.clone()];
        let po = i.pulse_omega_sections.get(at.clone());
        let (active, speed, slow_down, ur) = (
            &i.active[at.clone()],
            &i.speed[at.clone()],
            &i.slow_down[at.clone()],
            &i.ur[at.clone()],
        );
        let (decay, carry, exp_arg) = (
            &mut decay[at.clone()],
            &mut carry[at.clone()],
            &mut exp_arg[at],
        );
        for k in 0..nk {
            let omega_s = po.map_or(i.pulse_omega, |p| p[k]);
            let d = omega_s * speed[k] / (b[k] * slow_down[k]);
            let r = ur[k].abs() / i.dr[k];
            (decay[k], carry[k]) = if active[k] { (d, r) } else { (0.0, 0.0) };
            exp_arg[k] = -(decay[k] + carry[k]) * i.dt;
        }
    }
}

/// The convection's affine update g ← C + D g_up per section from [decay, carry,
/// e^{−(decay+carry)dt}, Γ_s, g] (see `Rotor::convect_vortex`): C = decay·T·Γ_s + E g,
/// D = carry·T with T = (1 − E)/(decay + carry); out of the stall layer C = Γ_s, D = 0.
/// Compiled for AVX2 and baseline x86-64 like `stall_batch::transitions` (the same bits).
#[multiversion::multiversion(targets("x86_64+avx2+fma"))]
pub(super) fn convection_affine(
    cols: [&[f64]; 5],
    active: &[bool],
    affine_c: &mut [f64],
    affine_d: &mut [f64],
) {
    convection_affine_lanes(cols, active, affine_c, affine_d)
}

#[inline(always)]
fn convection_affine_lanes(
    [decay, carry, exp_val, source, vortex]: [&[f64]; 5],
    active: &[bool],
    affine_c: &mut [f64],
    affine_d: &mut [f64],
) {
    let n = active.len();
    let (decay, carry, exp_val, source, vortex) = (
        &decay[..n],
        &carry[..n],
        &exp_val[..n],
        &source[..n],
        &vortex[..n],
    );
    let (affine_c, affine_d) = (&mut affine_c[..n], &mut affine_d[..n]);
    for i in 0..n {
        let e = exp_val[i];
        let to_eq = (1.0 - e) / (decay[i] + carry[i]);
        (affine_c[i], affine_d[i]) = if active[i] {
            (
                decay[i] * to_eq * source[i] + e * vortex[i],
                carry[i] * to_eq,
            )
        } else {
            (source[i], 0.0)
        };
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotor::stall_batch::exp_batch;

    /// The first pass of the stall advance gives the same bits in its dispatched (AVX2) and
    /// baseline versions, over sections in and out of the stall layer, restarting, at rest
    /// (Δσ = 0) and with every sign of the rate.
    #[test]
    fn the_request_pass_gives_the_same_bits_on_every_instruction_set() {
        let n = 1003;
        let f = |k: usize, s: f64| ((k as f64 * s).fract() - 0.5) * 2.0;
        let col = |s: f64, scale: f64| (0..n).map(|k| scale * f(k, s)).collect::<Vec<f64>>();
        let (def_l, def_m) = (col(0.618_034, 1.5), col(0.414_214, 0.2));
        let speed: Vec<f64> = (0..n)
            .map(|k| {
                if k % 17 == 0 {
                    0.0
                } else {
                    200.0 * (1.0 + f(k, 0.732_051))
                }
            })
            .collect();
        let (alpha_eff, last_alpha) = (col(0.236_068, 0.4), col(0.302_776, 0.4));
        let slow_down: Vec<f64> = (0..n).map(|k| 1.0 + 0.5 * f(k, 0.1716).abs()).collect();
        let active: Vec<bool> = (0..n).map(|k| k % 5 != 0).collect();
        let reverse: Vec<bool> = (0..n).map(|k| k % 7 == 0).collect();
        let inputs = RequestInputs {
            def_l: &def_l,
            def_m: &def_m,
            speed: &speed,
            alpha_eff: &alpha_eff,
            last_alpha: &last_alpha,
            slow_down: &slow_down,
            active: &active,
            reverse: &reverse,
        };
        let p = StallParams::default();
        type Out = (Vec<Deficiency>, Vec<Deficiency>, [Vec<f64>; 6], Vec<bool>);
        let semichord = vec![0.26; n];
        let run = |dispatched: bool| -> Out {
            let prev0: Vec<Deficiency> = (0..n)
                .map(|k| Deficiency {
                    lift: f(k, 0.57),
                    moment: f(k, 0.31),
                })
                .collect();
            let mut prev = prev0;
            let mut mid = vec![Deficiency::default(); n];
            let [mut rate, mut r, mut a, mut h] = [0; 4].map(|_| vec![0.0; n]);
            let mut moves = vec![false; n];
            let (mut ol, mut om) = (vec![0.0; n], vec![0.0; n]);
            let mut o = RequestOutputs {
                prev: &mut prev,
                mid: &mut mid,
                rate: &mut rate,
                r: &mut r,
                a: &mut a,
                h: &mut h,
                moves: &mut moves,
                offset_l: &mut ol,
                offset_m: &mut om,
            };
            if dispatched {
                primary_requests(&p, &semichord, 1e-3, 0.5, &inputs, &mut o);
            } else {
                primary_requests_lanes(&p, &semichord, 1e-3, 0.5, &inputs, &mut o);
            }
            (prev, mid, [rate, r, a, h, ol, om], moves)
        };
        let (d, b) = (run(true), run(false));
        let bits = |v: &[Deficiency]| {
            v.iter()
                .map(|x| (x.lift.to_bits(), x.moment.to_bits()))
                .collect::<Vec<_>>()
        };
        assert_eq!(bits(&d.0), bits(&b.0));
        assert_eq!(bits(&d.1), bits(&b.1));
        for (x, y) in d.2.iter().zip(&b.2) {
            assert!(x.iter().zip(y).all(|(p, q)| p.to_bits() == q.to_bits()));
        }
        assert_eq!(d.3, b.3);
        // Sections at rest have rate 0 and sections that do not move the identity's request.
        for k in 0..n {
            if speed[k] == 0.0 {
                assert_eq!(d.2[0][k], 0.0);
            }
            assert_eq!(d.3[k], active[k] && !reverse[k]);
            if !d.3[k] {
                assert_eq!([d.2[1][k], d.2[2][k], d.2[3][k]], [0.0; 3]);
            }
        }
    }

    /// The vortex convection's rate and affine passes give the same bits in their dispatched
    /// (AVX2) and baseline versions, over sections in and out of the stall layer and radial
    /// flow of either sign.
    #[test]
    fn the_convection_passes_give_the_same_bits_on_every_instruction_set() {
        let (nq, nk) = (4, 23);
        let n = nq * nk;
        let f = |k: usize, s: f64| ((k as f64 * s).fract() - 0.5) * 2.0;
        let col = |s: f64, off: f64, scale: f64| {
            (0..n).map(|k| off + scale * f(k, s)).collect::<Vec<f64>>()
        };
        let (speed, slow_down, ur) = (
            col(0.618, 150.0, 100.0),
            col(0.414, 1.3, 0.3),
            col(0.732, 0.0, 40.0),
        );
        let dr: Vec<f64> = (0..nk).map(|k| 0.2 + 0.01 * k as f64).collect();
        let active: Vec<bool> = (0..n).map(|k| k % 6 != 0).collect();
        let semichord = vec![0.26; n];
        let inputs = ConvectionInputs {
            pulse_omega: 0.3,
            pulse_omega_sections: &[],
            b: &semichord,
            dt: 2.6e-3,
            dr: &dr,
            active: &active,
            speed: &speed,
            slow_down: &slow_down,
            ur: &ur,
        };
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        let [mut d1, mut c1, mut e1, mut d2, mut c2, mut e2] = [0; 6].map(|_| vec![0.0; n]);
        convection_rates(&inputs, nq, &mut d1, &mut c1, &mut e1);
        convection_rates_lanes(&inputs, nq, &mut d2, &mut c2, &mut e2);
        assert_eq!(
            (bits(&d1), bits(&c1), bits(&e1)),
            (bits(&d2), bits(&c2), bits(&e2))
        );
        assert!(d1.iter().zip(&active).all(|(&d, &on)| (d > 0.0) == on));
        let mut ev = vec![0.0; n];
        exp_batch(&e1, &mut ev);
        let (source, vortex) = (col(0.271, 0.0, 0.4), col(0.183, 0.0, 0.4));
        let [mut a1, mut b1, mut a2, mut b2] = [0; 4].map(|_| vec![0.0; n]);
        let cols = [&d1[..], &c1[..], &ev[..], &source[..], &vortex[..]];
        convection_affine(cols, &active, &mut a1, &mut b1);
        convection_affine_lanes(cols, &active, &mut a2, &mut b2);
        assert_eq!((bits(&a1), bits(&b1)), (bits(&a2), bits(&b2)));
        for i in 0..n {
            if !active[i] {
                assert_eq!((a1[i], b1[i]), (source[i], 0.0));
            }
        }
    }
}
