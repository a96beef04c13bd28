//! The staged whole-model fit (the default of a multi-loop fit and of `--whole-model`) and the
//! fit toward a prior set.

use super::{Fit, Problem, MOMENT_ONLY};
use crate::section::StallParams;
use argmin::core::Error;

/// The stages of the default fit (see [`Problem::fit_staged`]).
pub const PRIMARY: &[&str] = &["r0", "r2", "a0", "a2", "e2", "e_m2"];
pub const VORTEX: &[&str] = &["lev_gain", "lev_delay", "lev_length", "lev_omega", "lev_cp"];
pub const PULSE: &[&str] = &[
    "pulse_gain",
    "pulse_delay",
    "pulse_length",
    "pulse_omega",
    "kappa_ms",
];

/// Relative cost reduction an optional stage (vortex, pulse) must bring to be kept: each adds
/// five constants, and a term the data barely need is one that extrapolates badly (measured:
/// a secondary pulse that lowered the NACA 23012A 02010351 cost by 10 % doubled the error of
/// the prediction of 02010151).
pub const STAGE_GAIN: f64 = 0.05;

impl Problem {
    /// The default fit, the whole model, staged and multi-started inside the bounds:
    ///
    /// 1. primary lift and moment constants ([`PRIMARY`]) from three starts (the given start,
    ///    a slow and a fast filter), the best polished;
    /// 2. the leading-edge vortex ([`VORTEX`]) with the primary constants, from two vortex
    ///    starts (a strong short and a weak long vortex); kept if it lowers the cost by
    ///    [`STAGE_GAIN`];
    /// 3. the secondary pulse ([`PULSE`]: F_s = K q*, in proportion to the pitch rate) from a
    ///    lift gain and a lift loss start; kept if it lowers the cost by [`STAGE_GAIN`];
    /// 4. everything kept, polished together.
    ///
    /// `effort` scales every stage's iterations (1 = the default, about 3000 evaluations).
    /// Progress lines go to `progress`.
    pub fn fit_staged(&self, effort: f64, progress: &mut dyn FnMut(&str)) -> Result<Fit, Error> {
        let moment = self.fits_moment();
        let keep = |list: &[&str]| -> Vec<String> {
            list.iter()
                .filter(|n| moment || !MOMENT_ONLY.contains(n))
                .map(|n| n.to_string())
                .collect()
        };
        let iters = |n: f64| ((n * effort).round() as u64).max(10);
        let mut evals = 0;
        let stage = |names: Vec<String>| Problem {
            names,
            ..self.clone()
        };
        // Stage 1: primary.
        let primary = stage(keep(PRIMARY));
        let mut base = self.start.clone();
        base.lev = false;
        base.secondary_stall = self.start.secondary_stall;
        let starts = [
            base.clone(),
            StallParams {
                r0: 0.25,
                r2: 0.1,
                a0: 0.3,
                a2: 0.1,
                e2: -0.6,
                e_m2: -0.6,
                ..base.clone()
            },
            StallParams {
                r0: 0.5,
                r2: 0.3,
                a0: 0.8,
                a2: 0.5,
                e2: 1.0,
                e_m2: 1.0,
                ..base.clone()
            },
        ];
        let mut best: Option<Fit> = None;
        for (i, s) in starts.iter().enumerate() {
            let mut rep = |m: &str| progress(&format!("stage 1 primary, start {}: {m}", i + 1));
            let f = primary.fit_from(s, iters(150.0), 0, &mut rep)?;
            evals += f.evaluations;
            if best.as_ref().map_or(true, |b| f.cost < b.cost) {
                best = Some(f);
            }
        }
        let mut rep = |m: &str| progress(&format!("stage 1 primary, polish: {m}"));
        let f = primary.fit_from(&best.as_ref().unwrap().params, iters(250.0), 0, &mut rep)?;
        evals += f.evaluations;
        let mut best = if f.cost <= best.as_ref().unwrap().cost {
            f
        } else {
            best.unwrap()
        };
        progress(&format!("stage 1 primary: cost {:.4}", best.cost));
        let mut names = keep(PRIMARY);
        // Stage 2: leading-edge vortex.
        let mut with_vortex = names.clone();
        with_vortex.extend(keep(VORTEX));
        let vortex_starts: Vec<StallParams> =
            [(25.0, 2.0, 6.0, 1.0, 0.4), (10.0, 5.0, 11.0, 0.5, 0.3)]
                .into_iter()
                .map(|(g, d, l, w, cp)| StallParams {
                    lev: true,
                    lev_gain: g,
                    lev_delay: d,
                    lev_length: l,
                    lev_omega: w,
                    lev_cp: cp,
                    ..best.params.clone()
                })
                .collect();
        if optional_stage(
            &stage(with_vortex.clone()),
            &vortex_starts,
            iters(300.0),
            0,
            &mut best,
            ("stage 2 vortex", "vortex"),
            &mut evals,
            progress,
            |p| p.lev = false,
        )? {
            names = with_vortex;
        }
        // Stage 3: secondary pulse.
        let mut with_pulse = names.clone();
        with_pulse.extend(keep(PULSE));
        let pulse_starts: Vec<StallParams> = [(-20.0, 4.0), (15.0, 4.0), (-40.0, 14.0)]
            .into_iter()
            .map(|(gain, delay)| StallParams {
                secondary_stall: true,
                pulse_height: 0.0,
                pulse_gain: gain,
                pulse_delay: delay,
                pulse_length: 6.0,
                pulse_omega: 0.5,
                kappa_ms: 0.0,
                q_crit: 0.0,
                ..best.params.clone()
            })
            .collect();
        if optional_stage(
            &stage(with_pulse.clone()),
            &pulse_starts,
            iters(250.0),
            0,
            &mut best,
            ("stage 3 pulse", "pulse"),
            &mut evals,
            progress,
            |p| {
                p.pulse_height = 0.0;
                p.pulse_gain = 0.0;
            },
        )? {
            names = with_pulse;
        }
        // Stage 4: polish everything kept.
        let all = stage(names);
        let mut rep = |m: &str| progress(&format!("stage 4 polish: {m}"));
        let f = all.fit_from(&best.params, iters(400.0), 0, &mut rep)?;
        evals += f.evaluations;
        if f.cost < best.cost {
            best = f;
        }
        progress(&format!("stage 4 polish: cost {:.4}", best.cost));
        best.evaluations = evals;
        Ok(best)
    }

    /// The default fit toward the prior set ([`Problem::prior`], for a loop of a new airfoil):
    /// every constant the prior's model uses ([`Self::staged_names`] of the prior: its vortex
    /// and pulse if it has them), started from the prior and pulled toward it by the penalty,
    /// so that the constants one loop does not determine stay at the prior's values instead of
    /// wandering along the directions the loop does not see. `effort` scales the iterations
    /// (1 = 700 per restart, one restart).
    pub fn fit_toward_prior(
        &self,
        effort: f64,
        progress: &mut dyn FnMut(&str),
    ) -> Result<Fit, Error> {
        let Some((prior, _)) = &self.prior else {
            return self.fit_staged(effort, progress);
        };
        let me = Problem {
            names: self.staged_names(prior),
            ..self.clone()
        };
        let iters = ((700.0 * effort).round() as u64).max(10);
        me.fit_from(prior, iters, 1, progress)
    }

    /// The names a staged fit ended up fitting (for the provenance record).
    pub fn staged_names(&self, p: &StallParams) -> Vec<String> {
        let moment = self.fits_moment();
        let mut v: Vec<&str> = PRIMARY.to_vec();
        if p.lev {
            v.extend(VORTEX);
        }
        if p.secondary_stall && (p.pulse_height != 0.0 || p.pulse_gain != 0.0) {
            v.extend(PULSE);
        }
        v.into_iter()
            .filter(|n| moment || !MOMENT_ONLY.contains(n))
            .map(String::from)
            .collect()
    }
}

/// An optional stage of [`Problem::fit_staged`] and of the single-loop fit's onset stage: fits
/// `stage` from each start (Nelder–Mead with `restarts`) and keeps the best fit if it lowers
/// `best`'s cost by [`STAGE_GAIN`]; otherwise `drop` switches the stage's term off in `best`.
/// Returns whether the stage was kept; `label` = (progress prefix, term name).
#[allow(clippy::too_many_arguments)]
pub(super) fn optional_stage(
    stage: &Problem,
    starts: &[StallParams],
    iters: u64,
    restarts: usize,
    best: &mut Fit,
    (label, term): (&str, &str),
    evals: &mut u64,
    progress: &mut dyn FnMut(&str),
    drop: impl FnOnce(&mut StallParams),
) -> Result<bool, Error> {
    let mut improved: Option<Fit> = None;
    for (i, s) in starts.iter().enumerate() {
        let mut rep = |m: &str| progress(&format!("{label}, start {}: {m}", i + 1));
        let f = stage.fit_from(s, iters, restarts, &mut rep)?;
        *evals += f.evaluations;
        if f.cost < improved.as_ref().map_or(best.cost, |b| b.cost) {
            improved = Some(f);
        }
    }
    let kept = match improved {
        Some(f) if f.cost < (1.0 - STAGE_GAIN) * best.cost => {
            *best = f;
            true
        }
        _ => {
            drop(&mut best.params);
            false
        }
    };
    progress(&format!(
        "{label}: cost {:.4} ({term} {})",
        best.cost,
        if kept { "kept" } else { "dropped" }
    ));
    Ok(kept)
}
