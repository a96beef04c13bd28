//! Stall-parameter identification (the `identify` tool): fit the stall constants of the
//! section model to a measured oscillating-airfoil loop by minimising the per-stroke RMS error,
//! each stroke normalised by the measured range, with argmin's Nelder–Mead simplex inside
//! physical bounds (a sine map keeps every trial point inside its box).

use crate::airfoil::{wrap_angle, AirfoilTable};
use crate::section::oscillating::{run, Motion, Row};
use crate::section::{Section, StallParams};
use argmin::core::{CostFunction, Error, Executor, State};
use argmin::solver::neldermead::NelderMead;

pub mod cases;
pub mod cross;
pub mod measured;
mod schedule;
pub mod staged;
pub mod transfer;
pub use cases::{make_case, read_case_file, CaseSpec};
pub use cross::{cross_validate, Fold};
pub use measured::{model_value, read_loops, stroke_errors, MeasuredLoop};
pub use staged::{PRIMARY, PULSE, STAGE_GAIN, VORTEX};
pub use transfer::{carry_to_table, SINGLE_LOOP_FREE};

/// A parameter that can be fitted, with its physical bounds.
///
/// The attached-flow filter constants are bounded through the filter's eigenvalues at Δ_L = 0
/// (ω_0 = r_0, damping ratio ζ_0 = a_0/(2 r_0)), not independently: with r_0 ≥ 0.2 (Petot's
/// literature value) and ζ_0 ∈ [0.5, 1.2] ([`ZETA0_BOUNDS`]; `a0` is bounded to
/// [2 ζ_min r_0, 2 ζ_max r_0]) the slowest attached-flow decay rate is at least
/// min(ζ_min r_0, r_0 (ζ_max − √(ζ_max² − 1))) = min(0.100, 0.107) = 0.1 per semichord (the
/// underdamped corner ζ_0 = 0.5 at r_0 = 0.2 is the slowest), so the loads return to the static table within
/// ten semichords of reattachment (e-fold) for any set inside the bounds. The earlier box
/// (r_0 ≥ 0.02, a_0 free) let a fit park the moment filter at r_0 = 0.02, a_0 = 0.1, whose
/// slow eigenvalue r_0²/a_0 ≈ 0.004 per semichord stores the stall forcing E_M through the
/// whole attached part of the cycle (docs/model.md, "Well-posedness").
pub const FITTABLE: &[(&str, f64, f64)] = &[
    ("r0", 0.2, 1.5),
    ("r2", 0.0, 2.0),
    // Nominal only: the effective bounds are 2 ZETA0_BOUNDS · r0 (see above).
    ("a0", 0.2, 3.6),
    ("a2", 0.0, 3.0),
    ("e2", -3.0, 3.0),
    ("e_m2", -3.0, 3.0),
    ("pulse_height", -2.0, 1.0),
    // F_s = h_s + K (q* − q_crit): the default fit uses h_s = q_crit = 0 and K, a pulse in
    // proportion to the pitch rate like the vortex (F_s from −2 to +1 at q* = 0.02).
    ("pulse_gain", -100.0, 50.0),
    // Bounded as airloads-2d.md §8.1 advises, so a fit cannot move the primary peak.
    ("pulse_omega", 0.3, 2.0),
    ("pulse_length", 1.0, 8.0),
    // Up to 20 semichords: the secondary vortex of Glasgow 05014061 lifts about 22 semichords
    // after the α_ss crossing (the pulse filter adds its own lag of 1/(ζ_s ω_s) ≥ 2).
    ("pulse_delay", 0.0, 20.0),
    ("kappa_ms", -1.0, 1.0),
    ("q_crit", 0.0, 0.05),
    ("hysteresis_deg", 0.0, 4.0),
    // Leading-edge vortex (docs/model.md, a reconstruction): lift per unit pitch rate q*
    // (q* ≈ 0.01–0.02 per semichord in the measured loops: up to ≈ 1.2 of vortex lift), the
    // delay and passage time of the vortex (Beddoes–Leishman's T_vl ≈ 11 semichords for NACA
    // 0012), the filter frequency (ζ_v 0.7 fixed: the decay rate ≥ 0.21 per semichord) and the
    // centre-of-pressure travel (B-L: 0.4 of the chord; at most the trailing edge, 0.75).
    ("lev_gain", 0.0, 100.0),
    ("lev_delay", 0.0, 20.0),
    ("lev_length", 3.0, 15.0),
    ("lev_omega", 0.3, 2.0),
    ("lev_cp", 0.1, 0.75),
    // Mach hooks (docs/model.md §3): at most a 2.2× stall-onset angle and a 2× slower filter
    // at 0.2 below the reference Mach number (the measured NACA 0012 lift peak at k 0.1 moves
    // from 20° at M 0.29 to 24° at M 0.11; the table's stall angle is 13° at M 0.2 and 0.3).
    ("k_mach_stall", 0.0, 6.0),
    ("k_mach_delay", 0.0, 5.0),
];

/// Damping-ratio bounds of the attached-flow filter, ζ_0 = a_0/(2 r_0) (see [`FITTABLE`]).
pub const ZETA0_BOUNDS: (f64, f64) = (0.5, 1.2);

/// Bounds of parameter `name` given the other values in `p` (a0 depends on r0).
pub fn bounds_in(p: &StallParams, name: &str) -> (f64, f64) {
    if name == "a0" {
        return (2.0 * ZETA0_BOUNDS.0 * p.r0, 2.0 * ZETA0_BOUNDS.1 * p.r0);
    }
    FITTABLE
        .iter()
        .find(|f| f.0 == name)
        .map(|f| (f.1, f.2))
        .unwrap_or((f64::MIN, f64::MAX))
}

/// The parameters of `names` that sit at (within 0.1 % of the range of) a bound, with the bound.
pub fn at_bounds(p: &StallParams, names: &[String]) -> Vec<(String, f64, f64)> {
    let mut out = Vec::new();
    for n in names {
        let (lo, hi) = bounds_in(p, n);
        let v = get_param(p, n);
        let tol = 1e-3 * (hi - lo);
        if (v - lo).abs() <= tol {
            out.push((n.clone(), v, lo));
        } else if (v - hi).abs() <= tol {
            out.push((n.clone(), v, hi));
        }
    }
    out
}

/// The fittable parameters of `p` outside the identification bounds, as messages: such a set
/// is not covered by the well-posedness guarantee (tests/stall_well_posed.rs).
pub fn outside_bounds(p: &StallParams) -> Vec<String> {
    let mut out = Vec::new();
    if !(p.mach_hook_low >= 0.0 && p.mach_hook_low <= p.mach_hook_ref && p.mach_hook_ref < 1.0) {
        out.push(format!(
            "the Mach schedule's range [mach_hook_low, mach_hook_ref] = [{}, {}] must satisfy 0 <= mach_hook_low <= mach_hook_ref < 1",
            p.mach_hook_low, p.mach_hook_ref
        ));
    }
    for (n, _, _) in FITTABLE {
        let (lo, hi) = bounds_in(p, n);
        let v = get_param(p, n);
        if v < lo - 1e-9 * (hi - lo).abs() || v > hi + 1e-9 * (hi - lo).abs() {
            out.push(format!(
                "{n} = {v} is outside the identification bounds [{lo}, {hi}] (attached-flow decay rate {:.4} per semichord; the well-posedness guarantee holds inside the bounds)",
                attached_decay_rate(p)
            ));
        }
    }
    out
}

/// Slowest decay rate (per semichord) of the stall filters in attached flow (Δ_L = 0): the
/// least |Re λ| of λ² + a_0 λ + r_0² = 0. The loads return to the static table after
/// reattachment as e^{−rate·σ}.
pub fn attached_decay_rate(p: &StallParams) -> f64 {
    let (r, a) = (p.r0 * p.r0, p.a0);
    let disc = 0.25 * a * a - r;
    if disc > 0.0 {
        0.5 * a - disc.sqrt()
    } else {
        0.5 * a
    }
}

pub fn get_param(p: &StallParams, name: &str) -> f64 {
    match name {
        "r0" => p.r0,
        "r2" => p.r2,
        "a0" => p.a0,
        "a2" => p.a2,
        "e2" => p.e2,
        "e_m2" => p.e_m2,
        "pulse_height" => p.pulse_height,
        "pulse_gain" => p.pulse_gain,
        "pulse_omega" => p.pulse_omega,
        "pulse_length" => p.pulse_length,
        "pulse_delay" => p.pulse_delay,
        "kappa_ms" => p.kappa_ms,
        "hysteresis_deg" => p.hysteresis_deg,
        "q_crit" => p.q_crit,
        "lev_gain" => p.lev_gain,
        "lev_delay" => p.lev_delay,
        "lev_length" => p.lev_length,
        "lev_omega" => p.lev_omega,
        "lev_cp" => p.lev_cp,
        "k_mach_stall" => p.k_mach_stall,
        "k_mach_delay" => p.k_mach_delay,
        _ => f64::NAN,
    }
}

pub fn set_param(p: &mut StallParams, name: &str, v: f64) {
    match name {
        "r0" => p.r0 = v,
        "r2" => p.r2 = v,
        "a0" => p.a0 = v,
        "a2" => p.a2 = v,
        "e2" => p.e2 = v,
        "e_m2" => p.e_m2 = v,
        "pulse_height" => p.pulse_height = v,
        "pulse_gain" => p.pulse_gain = v,
        "pulse_omega" => p.pulse_omega = v,
        "pulse_length" => p.pulse_length = v,
        "pulse_delay" => p.pulse_delay = v,
        "kappa_ms" => p.kappa_ms = v,
        "hysteresis_deg" => p.hysteresis_deg = v,
        "q_crit" => p.q_crit = v,
        "lev_gain" => p.lev_gain = v,
        "lev_delay" => p.lev_delay = v,
        "lev_length" => p.lev_length = v,
        "lev_omega" => p.lev_omega = v,
        "lev_cp" => p.lev_cp = v,
        "k_mach_stall" => p.k_mach_stall = v,
        "k_mach_delay" => p.k_mach_delay = v,
        _ => {}
    }
}

/// One measured loop of an identification: its section (table, Mach number, pitch axis), its
/// motion, its measured columns and its weight in the mean cost.
#[derive(Clone)]
pub struct Case {
    pub label: String,
    pub section: Section,
    pub motion: Motion,
    pub meas: MeasuredLoop,
    pub weight: f64,
}

/// The identification problem: one parameter set for every case, cost = weighted mean of the
/// per-case costs (each the mean over its columns of the per-stroke error).
#[derive(Clone)]
pub struct Problem {
    pub cases: Vec<Case>,
    pub start: StallParams,
    pub names: Vec<String>,
    pub cycles: usize,
    pub steps_per_cycle: usize,
    /// Regularisation toward a prior set: (prior, weight). The fitted cost is the data cost plus
    /// weight · the mean over the fitted names of ((v − v_prior)/(hi − lo))², the distance from
    /// the prior in units of each parameter's physical range (see [`Problem::penalty`]).
    pub prior: Option<(StallParams, f64)>,
    /// Threads that evaluate the loops of one parameter set in parallel (0: one per available
    /// core, at most one per loop).
    pub threads: usize,
    /// Nelder–Mead's stopping tolerance on the standard deviation of the simplex's costs.
    pub tolerance: f64,
    /// With `a0` not among the fitted names: a0 = 2 ζ_0 r0 at this damping ratio, so that a
    /// fitted r0 keeps the attached-flow damping (the default single-loop fit,
    /// [`transfer::SINGLE_LOOP_FREE`]); None: a0 as given.
    pub tied_damping: Option<f64>,
}

/// Nelder–Mead's default stopping tolerance (simplex cost standard deviation).
pub const TOLERANCE: f64 = 1e-7;

/// Errors of one case: label, cost, per-column (column, up, down).
pub type CaseErrors = (String, f64, Vec<(String, f64, f64)>);

/// Fit result: parameters, per-column (up, down) errors and the combined cost.
#[derive(Debug, Clone)]
pub struct Fit {
    pub params: StallParams,
    pub errors: Vec<(String, f64, f64)>,
    pub cost: f64,
    pub evaluations: u64,
}

/// Combined per-stroke error: the quadratic mean of the two strokes.
pub fn combined(up: f64, down: f64) -> f64 {
    ((up * up + down * down) / 2.0).sqrt()
}

/// Parameters that only act on the pitching moment (dropped when no case fits CM).
pub(crate) const MOMENT_ONLY: &[&str] = &["e_m2", "lev_cp", "kappa_ms"];

impl Problem {
    /// A one-loop problem (the `identify` contract flags).
    #[allow(clippy::too_many_arguments)]
    pub fn single(
        section: Section,
        motion: Motion,
        meas: MeasuredLoop,
        start: StallParams,
        names: Vec<String>,
        cycles: usize,
        steps_per_cycle: usize,
    ) -> Problem {
        Problem {
            cases: vec![Case {
                label: "loop".into(),
                section,
                motion,
                meas,
                weight: 1.0,
            }],
            start,
            names,
            cycles,
            steps_per_cycle,
            prior: None,
            threads: 0,
            tolerance: TOLERANCE,
            tied_damping: None,
        }
    }

    /// The regularisation term of the fitted cost for `p`: weight · the mean over the fitted
    /// names of ((v − v_prior)/(hi − lo))² (0 without a prior).
    pub fn penalty(&self, p: &StallParams) -> f64 {
        let Some((prior, w)) = &self.prior else {
            return 0.0;
        };
        if self.names.is_empty() || *w == 0.0 {
            return 0.0;
        }
        let s: f64 = self
            .names
            .iter()
            .map(|n| {
                let (lo, hi) = bounds_in(p, n);
                let d = (get_param(p, n) - get_param(prior, n)) / (hi - lo).max(1e-300);
                d * d
            })
            .sum();
        w * s / self.names.len() as f64
    }

    /// The threads to evaluate `n` loops with.
    fn thread_count(&self, n: usize) -> usize {
        let t = if self.threads == 0 {
            std::thread::available_parallelism().map_or(1, |v| v.get())
        } else {
            self.threads
        };
        t.clamp(1, n.max(1))
    }

    /// Unconstrained y → bounded parameter (sine map). a0's bounds follow r0, so a0 is
    /// mapped after every other parameter.
    pub fn to_params(&self, y: &[f64]) -> StallParams {
        let mut p = self.start.clone();
        // Fitting a vortex constant switches the vortex on.
        if self.names.iter().any(|n| n.starts_with("lev_")) {
            p.lev = true;
        }
        for pass in 0..2 {
            for (n, v) in self.names.iter().zip(y) {
                if (n == "a0") != (pass == 1) {
                    continue;
                }
                let (lo, hi) = bounds_in(&p, n);
                set_param(&mut p, n, lo + (hi - lo) * 0.5 * (1.0 + v.sin()));
            }
        }
        if let Some(zeta) = self.tied_damping {
            if !self.names.iter().any(|n| n == "a0") {
                p.a0 = 2.0 * zeta * p.r0;
            }
        }
        p
    }

    pub fn from_params(&self, p: &StallParams) -> Vec<f64> {
        self.names
            .iter()
            .map(|n| {
                let (lo, hi) = bounds_in(p, n);
                let x = ((get_param(p, n) - lo) / (hi - lo)).clamp(1e-6, 1.0 - 1e-6);
                (2.0 * x - 1.0).asin()
            })
            .collect()
    }

    /// Whether any case fits a moment column.
    pub fn fits_moment(&self) -> bool {
        self.cases
            .iter()
            .any(|c| c.meas.columns.iter().any(|m| m.0 == "cm"))
    }

    /// The last cycle of one case's run with parameters `p` (None: unstable).
    fn case_rows(&self, c: &Case, p: &StallParams) -> Option<Vec<Row>> {
        let mut s = c.section.clone();
        s.stall = Some(p.clone());
        let rows = run(&s, &c.motion, self.cycles, self.steps_per_cycle);
        if rows.iter().any(|r| !r.cl.is_finite() || !r.cm.is_finite()) {
            None
        } else {
            Some(rows)
        }
    }

    /// Errors of one case with parameters `p`.
    fn case_errors(&self, c: &Case, p: &StallParams) -> CaseErrors {
        match self.case_rows(c, p) {
            None => (c.label.clone(), 1e3, vec![]),
            Some(rows) => {
                let mut errs = Vec::new();
                let mut cost = 0.0;
                for (col, _, _) in &c.meas.columns {
                    let (u, d) = stroke_errors(&rows, self.steps_per_cycle, &c.meas, col);
                    cost += combined(u, d);
                    errs.push((col.clone(), u, d));
                }
                (c.label.clone(), cost / c.meas.columns.len() as f64, errs)
            }
        }
    }

    /// Per-case errors of a parameter set, in the order of the cases. The loops are
    /// independent simulations: with several, they run on [`Problem::threads`] scoped threads
    /// (the standard library's; each thread takes the next loop not yet taken, the costliest
    /// first), so a fit over many loops uses every core. The result does not depend on the
    /// thread count or the order.
    pub fn evaluate_cases(&self, p: &StallParams) -> Vec<CaseErrors> {
        let n = self.cases.len();
        let t = self.thread_count(n);
        if t <= 1 {
            return self.cases.iter().map(|c| self.case_errors(c, p)).collect();
        }
        let order = self.longest_first();
        let next = std::sync::atomic::AtomicUsize::new(0);
        let mut out: Vec<Option<CaseErrors>> = vec![None; n];
        let done: Vec<Vec<(usize, CaseErrors)>> = std::thread::scope(|s| {
            let workers: Vec<_> = (0..t)
                .map(|_| {
                    s.spawn(|| {
                        let mut mine = Vec::new();
                        loop {
                            let k = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                            if k >= n {
                                break mine;
                            }
                            let i = order[k];
                            mine.push((i, self.case_errors(&self.cases[i], p)));
                        }
                    })
                })
                .collect();
            workers
                .into_iter()
                .map(|w| w.join().expect("a loop evaluation panicked"))
                .collect()
        });
        for (i, e) in done.into_iter().flatten() {
            out[i] = Some(e);
        }
        out.into_iter()
            .map(|e| e.expect("every loop evaluated"))
            .collect()
    }

    /// Errors of a parameter set: the weighted mean cost, and every column's (up, down) error
    /// (named `label:column` when there are several cases).
    pub fn evaluate(&self, p: &StallParams) -> (f64, Vec<(String, f64, f64)>) {
        let per = self.evaluate_cases(p);
        let wsum: f64 = self.cases.iter().map(|c| c.weight).sum::<f64>().max(1e-300);
        let cost = per
            .iter()
            .zip(&self.cases)
            .map(|(e, c)| c.weight * e.1)
            .sum::<f64>()
            / wsum;
        let many = self.cases.len() > 1;
        let errs = per
            .into_iter()
            .flat_map(|(label, _, errs)| {
                errs.into_iter().map(move |(col, u, d)| {
                    let name = if many { format!("{label}:{col}") } else { col };
                    (name, u, d)
                })
            })
            .collect();
        (cost, errs)
    }

    /// Extremes of each column over the last simulated cycle and in the measurement, per case:
    /// (label, column, model min, model max, measured min, measured max).
    pub fn extremes(&self, p: &StallParams) -> Vec<(String, String, f64, f64, f64, f64)> {
        let span = |v: &mut dyn Iterator<Item = f64>| {
            v.fold((f64::MAX, f64::MIN), |a, x| (a.0.min(x), a.1.max(x)))
        };
        let mut out = Vec::new();
        for c in &self.cases {
            let Some(rows) = self.case_rows(c, p) else {
                continue;
            };
            let last = &rows[rows.len() - 1 - self.steps_per_cycle..];
            for (col, _, vals) in &c.meas.columns {
                let (lo, hi) = span(&mut last.iter().map(|r| model_value(r, col)));
                let (mlo, mhi) = span(&mut vals.iter().copied());
                out.push((c.label.clone(), col.clone(), lo, hi, mlo, mhi));
            }
        }
        out
    }

    /// Nelder–Mead from the start parameters, `restarts` times from the last best point.
    pub fn fit(&self, max_iters: u64, restarts: usize) -> Result<Fit, Error> {
        self.fit_from(&self.start, max_iters, restarts, &mut |_| {})
    }

    /// [`Self::fit`] from `from` (the fixed values and the start point), reporting the best
    /// cost to `progress` every 50 evaluations.
    pub fn fit_from(
        &self,
        from: &StallParams,
        max_iters: u64,
        restarts: usize,
        progress: &mut dyn FnMut(&str),
    ) -> Result<Fit, Error> {
        let mut me = self.clone();
        me.start = from.clone();
        if me.names.iter().any(|n| n.starts_with("lev_")) {
            me.start.lev = true;
        }
        let mut y0 = me.from_params(&me.start);
        let mut evals = 0;
        let mut best = f64::INFINITY;
        for round in 0..=restarts {
            let mut simplex = vec![y0.clone()];
            for i in 0..y0.len() {
                let mut v = y0.clone();
                v[i] += 0.35;
                simplex.push(v);
            }
            let solver = NelderMead::new(simplex).with_sd_tolerance(me.tolerance)?;
            let objective = Objective {
                problem: &me,
                evals: std::cell::Cell::new(0),
                best: std::cell::Cell::new(best),
                report: std::cell::RefCell::new(&mut *progress),
                round,
            };
            let res = Executor::new(objective, solver)
                .configure(|s| s.max_iters(max_iters))
                .run()?;
            evals += res.state().get_func_counts().values().sum::<u64>();
            best = best.min(res.state().get_best_cost());
            y0 = res.state().get_best_param().cloned().unwrap_or(y0);
        }
        let params = me.to_params(&y0);
        let (cost, errors) = me.evaluate(&params);
        Ok(Fit {
            params,
            errors,
            cost,
            evaluations: evals,
        })
    }
}

/// The cost function handed to argmin: counts evaluations and reports the best cost.
struct Objective<'a, 'b> {
    problem: &'a Problem,
    evals: std::cell::Cell<u64>,
    best: std::cell::Cell<f64>,
    report: std::cell::RefCell<&'b mut dyn FnMut(&str)>,
    round: usize,
}

impl CostFunction for Objective<'_, '_> {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, y: &Vec<f64>) -> Result<f64, Error> {
        let p = self.problem.to_params(y);
        let c = self.problem.evaluate(&p).0 + self.problem.penalty(&p);
        let n = self.evals.get() + 1;
        self.evals.set(n);
        if c < self.best.get() {
            self.best.set(c);
        }
        if n % 50 == 0 {
            (self.report.borrow_mut())(&format!(
                "round {}, evaluation {n}, best cost {:.4}",
                self.round,
                self.best.get()
            ));
        }
        Ok(c)
    }
}

/// The section for an identification: table at Mach M, pitch axis, 8 wake states.
pub fn section_for(table: AirfoilTable, mach: f64, pivot: f64) -> Section {
    Section::from_table(table, mach, pivot, 8)
}

/// Mean and amplitude of a measured loop's α (deg), as a plausibility check of the motion.
pub fn alpha_span(meas: &MeasuredLoop) -> (f64, f64) {
    let (lo, hi) = meas.columns[0]
        .1
        .iter()
        .fold((f64::MAX, f64::MIN), |a, &v| (a.0.min(v), a.1.max(v)));
    (
        wrap_angle(0.5 * (lo + hi)).to_degrees(),
        (0.5 * (hi - lo)).to_degrees(),
    )
}
