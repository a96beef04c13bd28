//! The internal step's bound from the stall layer (rotor-inflow.md §4.3; docs/model.md
//! "Stability of the coupled step"): each internal step advances the primary stall filters
//! exactly with the deficiency held (or extrapolated) over the step, and the blade, inflow and
//! flap states explicitly. Both are stable alone; coupled, they are not once a filter turns
//! over in one step. The filter's frequency ω = (r_0 + r_2 Δ_L²)/f_d per semichord grows with
//! the square of the deficiency, so in deep stall (Δ_L ≈ 4 at α ≈ 45°: ω ≈ 4.6) a 2.5° step
//! is ω·Δσ ≈ 3 rad at the tip: the transition's eigenvalues are near −e^{−ζπ} ≈ −0.85, and
//! an alternating deficiency reaches Γ_L amplified 30 times (60 with the mid-step
//! extrapolation, which multiplies an alternating forcing by 1 + 2ρ). Through the section's
//! lift, the inflow and the flap it comes back as the next deficiency: the loads chatter from
//! step to step, then grow without bound. Bounded to ω·Δσ ≤ [`STALL_STEP_LIMIT`] the same
//! amplification is 1–4 (measured loop: tools/rotor_sweep/diagnostics/README.md §2).

use super::kinematics::RotorInputs;
use super::model::Rotor;
use super::state::RotorState;
use crate::section::stall::{Deficiency, StallEvents, StallParams, N_STALL};
use std::f64::consts::PI;

/// The largest filter turn ω·Δσ (rad) of a section's primary stall filters over one internal
/// step. At 1.5 an alternating deficiency reaches Γ_L amplified 1.4–3.9 times (Δ_L 1–7, the
/// rotor's default constants), against 11–33 at π; in attached flow ω ≈ r_0 ≈ 0.28, so the
/// bound does not act there at the default azimuth step (tip Δσ ≈ 1.1 on the NASA rotor, 2.7 on
/// a UH-60A-size one at μ 0.23).
pub const STALL_STEP_LIMIT: f64 = 1.5;

/// Running maxima of [`Rotor::stall_filter_rate`]'s loop over a blade's segments.
const MAX_LANES: usize = 4;

impl Rotor {
    /// The largest rate ω_i U_i / b (rad/s) at which a section's primary stall filters turn
    /// over the communication step that starts at `state`: ω_i = (r_0 + r_2 Δ_L,i²) from the
    /// deficiency of the last evaluation (the history's; the filter output Γ_L, which equals it
    /// at the quasi-static start, before the first step), over the sections in the stall layer
    /// (not in reverse flow or the low-speed zone at the last step), U_i the section's speed
    /// bounded by |Ω r + V_x sin ψ| + |V_z| with sin ψ at its largest over the azimuth range the
    /// step sweeps (a step of more than a blade spacing takes each segment's fastest filter
    /// on any blade at the advancing side's speed). The slow-down f_d ≥ 1 is left out (a bound).
    pub(super) fn stall_filter_rate(&self, inp: &RotorInputs, state: &RotorState, h: f64) -> f64 {
        let Some(p) = &self.params.stall else {
            return 0.0;
        };
        let g = &self.params.geometry;
        let (nq, nk) = (g.n_blades, g.n_segments);
        let n = nq * nk;
        if state.events.len() < n || state.stall.len() < n * N_STALL {
            return 0.0;
        }
        let hist = &state.history.deficiency;
        let deficiency = |i: usize| {
            if hist.len() == n {
                hist[i].lift
            } else {
                state.stall[i * N_STALL]
            }
        };
        // Each section's own stall set (a blade file may give several) and semichord.
        let omega = |i: usize| {
            let s = self.stall_at(i, p);
            let d = deficiency(i);
            (s.r0 + s.r2 * d * d).abs()
        };
        let b = |i: usize| self.semichord[i];
        let (vx, vz) = (inp.v_inplane(), inp.v_through().abs());
        let sweep = (inp.omega * h).abs();
        let psi0 = state.x[self.layout.azimuth];
        let spacing = 2.0 * PI / nq as f64;
        let mut worst: f64 = 0.0;
        if sweep >= spacing {
            for k in 0..nk {
                let w = (0..nq)
                    .map(|q| q * nk + k)
                    .filter(|&i| !state.events[i].reverse)
                    .map(omega)
                    .fold(0.0, f64::max);
                let u = inp.omega.abs() * self.segments.r[k] + vx.abs() + vz;
                worst = worst.max(w * u / b(k));
            }
        } else {
            for q in 0..nq {
                let psi = psi0 + spacing * q as f64;
                // The advancing side's sin ψ over [ψ, ψ + Ωh] (and its retreating side's,
                // for V_x < 0 or Ω < 0).
                let (s_hi, s_lo) = sin_range(psi, psi + inp.omega * h);
                let at = q * nk..(q + 1) * nk;
                let blade = if self.section_stall.is_empty() && hist.len() == n {
                    // One stall set and the history's deficiencies (every step but the
                    // first): the blade's columns as slices, a branch-free loop.
                    blade_rate_max(
                        p,
                        (inp.omega, vx, vz, s_hi, s_lo),
                        &self.segments.r[..nk],
                        &self.semichord[at.clone()],
                        &hist[at.clone()],
                        &state.events[at],
                    )
                } else {
                    at.filter(|&i| !state.events[i].reverse)
                        .map(|i| {
                            let ut = inp.omega * self.segments.r[i - q * nk];
                            let u = (ut + vx * s_hi).abs().max((ut + vx * s_lo).abs()) + vz;
                            omega(i) * u / b(i)
                        })
                        .fold(0.0, f64::max)
                };
                worst = worst.max(blade);
            }
        }
        if worst.is_finite() {
            worst
        } else {
            0.0
        }
    }
}

/// The largest rate ω U / b over one blade's sections not in reverse flow (0 if none), with one
/// stall set `p`, the deficiencies `hist` and, in `flow`, (Ω, V_x, |V_z|, and the largest and
/// smallest sin ψ over the step): [`Rotor::stall_filter_rate`]'s fold over the blade in
/// independent running maxima, each a select that ignores a NaN as `f64::max` does. A maximum
/// does not depend on its order, so this is the fold's value, without its branch and call per
/// section (some 50 instructions a section, callgrind).
#[inline]
fn blade_rate_max(
    p: &StallParams,
    (omega, vx, vz, s_hi, s_lo): (f64, f64, f64, f64, f64),
    r: &[f64],
    b: &[f64],
    hist: &[Deficiency],
    events: &[StallEvents],
) -> f64 {
    let nk = r.len();
    let (b, hist, events) = (&b[..nk], &hist[..nk], &events[..nk]);
    let rate = |k: usize| {
        let d = hist[k].lift;
        let w = (p.r0 + p.r2 * d * d).abs();
        let ut = omega * r[k];
        let u = (ut + vx * s_hi).abs().max((ut + vx * s_lo).abs()) + vz;
        let v = w * u / b[k];
        if events[k].reverse {
            0.0
        } else {
            v
        }
    };
    let mut acc = [0.0f64; MAX_LANES];
    let mut k = 0;
    while k + MAX_LANES <= nk {
        for (j, a) in acc.iter_mut().enumerate() {
            let v = rate(k + j);
            *a = if v > *a { v } else { *a };
        }
        k += MAX_LANES;
    }
    for k in k..nk {
        let v = rate(k);
        acc[0] = if v > acc[0] { v } else { acc[0] };
    }
    acc.iter().fold(0.0, |m, &a| m.max(a))
}

/// The largest and smallest sin ψ over the azimuth interval between `a` and `b`.
fn sin_range(a: f64, b: f64) -> (f64, f64) {
    let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
    let (sa, sb) = (lo.sin(), hi.sin());
    let contains = |peak: f64| {
        // A peak at peak + 2πm inside [lo, hi].
        let m = ((lo - peak) / (2.0 * PI)).ceil();
        peak + 2.0 * PI * m <= hi
    };
    let max = if contains(0.5 * PI) { 1.0 } else { sa.max(sb) };
    let min = if contains(-0.5 * PI) {
        -1.0
    } else {
        sa.min(sb)
    };
    (max, min)
}

#[cfg(test)]
mod tests {
    use super::{blade_rate_max, sin_range};
    use crate::section::stall::{Deficiency, StallEvents, StallParams};
    use std::f64::consts::PI;

    /// The blade's running maxima give the one running fold's value bit for bit, for blades
    /// of every length around the lanes' width, with sections in reverse flow (left out) and a
    /// NaN deficiency (ignored, as `f64::max` ignores it).
    #[test]
    fn blade_maximum_is_the_fold() {
        let p = StallParams::default();
        let f = |k: usize, s: f64| (k as f64 * s).fract();
        for nk in [1, 3, 4, 5, 8, 11, 20] {
            for nan_at in [None, Some(0), Some(nk - 1)] {
                let r: Vec<f64> = (0..nk).map(|k| 1.0 + 0.4 * k as f64).collect();
                let b: Vec<f64> = (0..nk).map(|k| 0.2 + 0.1 * f(k, 0.618)).collect();
                let hist: Vec<Deficiency> = (0..nk)
                    .map(|k| Deficiency {
                        lift: if nan_at == Some(k) {
                            f64::NAN
                        } else {
                            4.0 * (f(k, 0.414) - 0.5)
                        },
                        moment: 0.0,
                    })
                    .collect();
                let events: Vec<StallEvents> = (0..nk)
                    .map(|k| StallEvents {
                        reverse: k % 3 == 1,
                        ..StallEvents::default()
                    })
                    .collect();
                let flow = (27.0, 50.0, 3.0, 0.9, -0.2);
                let (omega, vx, vz, s_hi, s_lo) = flow;
                let fold = (0..nk)
                    .filter(|&k| !events[k].reverse)
                    .map(|k| {
                        let d = hist[k].lift;
                        let w = (p.r0 + p.r2 * d * d).abs();
                        let ut = omega * r[k];
                        let u = (ut + vx * s_hi).abs().max((ut + vx * s_lo).abs()) + vz;
                        w * u / b[k]
                    })
                    .fold(0.0, f64::max);
                let lanes = blade_rate_max(&p, flow, &r, &b, &hist, &events);
                assert_eq!(lanes.to_bits(), fold.to_bits(), "{nk} {nan_at:?}");
                assert!(lanes > 0.0 || nk == 1);
            }
        }
    }

    /// The range of sin over an interval against a dense sampling of it.
    #[test]
    fn sin_range_matches_sampling() {
        for &(a, b) in &[
            (0.1, 0.2),
            (1.0, 2.0),
            (4.0, 5.0),
            (-1.0, 7.0),
            (2.0, 1.0),
            (10.0, 10.3),
            (4.6, 4.8),
        ] {
            let (hi, lo) = sin_range(a, b);
            let n = 100_000;
            let (mut shi, mut slo) = (f64::MIN, f64::MAX);
            for j in 0..=n {
                let s = (a + (b - a) * j as f64 / n as f64).sin();
                shi = shi.max(s);
                slo = slo.min(s);
            }
            // Sampled at (b − a)/1e5: within (Δψ)²/8 of the true extremes.
            assert!(
                (hi - shi).abs() < 1e-9 && (lo - slo).abs() < 1e-9,
                "{a} {b}"
            );
        }
        assert_eq!(sin_range(0.0, 2.0 * PI), (1.0, -1.0));
    }
}
