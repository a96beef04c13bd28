//! `identify`: fits the stall parameters of the section model to one or several measured
//! oscillating-airfoil loops (per-stroke RMS error normalised by the measured range, mean over
//! the loops; Nelder–Mead within physical bounds: on one loop by default only the constants one
//! loop determines, from the shipped NACA 0012 set carried to the loop's table; on several, the
//! whole model, staged and multi-started) and writes a parameter file that `section --params` and the FMU read. The flags are a contract
//! (README).

use clap::Parser;
use rotor_airloads::airfoil::AirfoilTable;
use rotor_airloads::identify::transfer;
use rotor_airloads::identify::{
    at_bounds, attached_decay_rate, combined, cross, cross_validate, get_param, make_case,
    read_case_file, Fit, Problem, FITTABLE, TOLERANCE,
};
use rotor_airloads::section::StallParams;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Stall-parameter identification from measured loops.
#[derive(Parser, Debug)]
#[command(name = "identify", version, about)]
struct Cli {
    /// Static airfoil table (CSV or C81; several CSV files, one per Mach, separated by commas).
    #[arg(long)]
    airfoil: Option<String>,
    /// Measured loop: `#` comments, a header with alpha_deg and the named columns, loop order.
    /// Repeat for columns measured in separate files (e.g. CL and CM of one frame).
    #[arg(long = "loop")]
    loop_files: Vec<PathBuf>,
    /// Column(s) to fit: CL, CM, CN (normal force) or CD; repeat for several.
    #[arg(long = "column")]
    columns: Vec<String>,
    /// Mean angle of attack (deg).
    #[arg(long, allow_negative_numbers = true)]
    alpha_mean_deg: Option<f64>,
    /// Pitch amplitude (deg).
    #[arg(long, allow_negative_numbers = true)]
    alpha_amp_deg: Option<f64>,
    /// Reduced frequency k = ω b / U.
    #[arg(long, allow_negative_numbers = true)]
    k: Option<f64>,
    /// Mach number (the table is read there).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    mach: f64,
    /// Pitch axis x/c.
    #[arg(long, default_value_t = 0.25, allow_negative_numbers = true)]
    pivot: f64,
    /// Case file (JSON list; repeatable): further loops fitted with the same parameters, each
    /// {"label", "airfoil", "loops": [..], "columns": [..], "alpha_mean_deg", "alpha_amp_deg",
    /// "k", "mach", "pivot", "weight"}; paths relative to the case file.
    #[arg(long = "cases")]
    case_files: Vec<PathBuf>,
    /// Output parameter file (JSON).
    #[arg(long, required_unless_present = "evaluate_only")]
    out: Option<PathBuf>,
    /// Parameters to fit (comma-separated). Default with one loop: the constants one loop
    /// determines (r0, e2, lev_gain; a0 follows r0; at M ≤ 0.2 also the stall onset
    /// k_mach_stall where it lowers the cost by 5 %), the others from the reference set (--start,
    /// default the shipped NACA 0012 set) carried to the loop's table; with several loops (or
    /// --whole-model): the whole model, staged (primary, then the leading-edge vortex, then
    /// the secondary pulse, then all together), multi-started.
    #[arg(long)]
    fit: Option<String>,
    /// Start (and fixed) values: a parameter file; default: the literature values (the
    /// shipped NACA 0012 set for the default single-loop fit, whose reference set it is).
    #[arg(long)]
    start: Option<PathBuf>,
    /// Default single-loop fit: the table the reference set (--start) was identified on
    /// (read at the set's mach_hook_ref); default: the shipped NACA 0012 table.
    #[arg(long)]
    reference_airfoil: Option<String>,
    /// With one loop and no --fit: the staged fit of the whole model (the default of a
    /// multi-loop fit) instead of the single-loop fit from the reference set.
    #[arg(long)]
    whole_model: bool,
    /// Simulated cycles per evaluation (the last one is compared).
    #[arg(long, default_value_t = 4)]
    cycles: usize,
    /// Steps per cycle.
    #[arg(long, default_value_t = 360)]
    steps_per_cycle: usize,
    /// With --fit: Nelder–Mead iterations per restart, and restarts.
    #[arg(long, default_value_t = 400)]
    iters: u64,
    #[arg(long, default_value_t = 2)]
    restarts: usize,
    /// Default fits (single-loop or staged): scale of their iterations.
    #[arg(long, default_value_t = 1.0)]
    effort: f64,
    /// Only evaluate the --start parameters on the loops (a prediction); write nothing.
    #[arg(long)]
    evaluate_only: bool,
    /// Leave-one-out cross-validation: after the fit, the same fit on every loop but one,
    /// predicting the one left out, for every loop; prints the per-loop table (in-sample and
    /// left-out errors). Needs at least two loops.
    #[arg(long)]
    cross_validate: bool,
    /// With --cross-validate: also write the table (Markdown; CSV if the name ends in .csv).
    #[arg(long)]
    cv_out: Option<PathBuf>,
    /// Threads evaluating the loops in parallel (0: one per core).
    #[arg(long, default_value_t = 0)]
    threads: usize,
    /// Nelder–Mead stopping tolerance (standard deviation of the simplex's costs); a coarser
    /// one (e.g. 1e-4) for quick exploration.
    #[arg(long, default_value_t = TOLERANCE, allow_negative_numbers = true)]
    tolerance: f64,
    /// Regularise toward this parameter set (e.g. resources/naca0012_stall.json for a loop of a
    /// new airfoil): the cost gains --prior-weight times the mean squared distance of the fitted
    /// constants from it, in units of their bounds; without --fit, every constant the prior's
    /// model uses is fitted from the prior (or from --start).
    #[arg(long)]
    prior: Option<PathBuf>,
    /// Weight of the prior (see --prior).
    #[arg(long, default_value_t = PRIOR_WEIGHT, allow_negative_numbers = true)]
    prior_weight: f64,
}

/// Default weight of the prior. The prior term at weight w costs as much as a per-stroke error
/// of √w spread over the loop when every fitted constant moves by its whole range (0.1 of the
/// range: √w/10).
const PRIOR_WEIGHT: f64 = 0.1;

fn read_params(p: &Path) -> Result<StallParams, String> {
    let t = std::fs::read_to_string(p).map_err(|e| format!("{}: {e}", p.display()))?;
    serde_json::from_str::<StallParams>(&t).map_err(|e| format!("{}: {e}", p.display()))
}

fn main() -> ExitCode {
    let cli: Cli = match rotor_airloads::cli::parse_or_exit("identify") {
        Ok(c) => c,
        Err(code) => return code,
    };
    match run(&cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("identify: {e}");
            ExitCode::from(2)
        }
    }
}

fn print_errors(problem: &Problem, p: &StallParams) {
    for (label, cost, errs) in problem.evaluate_cases(p) {
        println!("  {label}: cost {cost:.4}");
        for (col, u, d) in &errs {
            println!(
                "    {col}: per-stroke normalised RMS up {u:.4}, down {d:.4}, combined {:.4}",
                combined(*u, *d)
            );
        }
    }
    for (label, col, lo, hi, mlo, mhi) in problem.extremes(p) {
        println!("  {label}: {col} model range [{lo:.3}, {hi:.3}], measured [{mlo:.3}, {mhi:.3}]");
    }
}

fn run(c: &Cli) -> Result<(), String> {
    if c.cycles < 2 || c.steps_per_cycle < 36 {
        return Err("--cycles must be >= 2 and --steps-per-cycle >= 36".into());
    }
    if !(c.effort > 0.0 && c.effort <= 100.0) {
        return Err(format!("--effort must be in (0, 100], got {}", c.effort));
    }
    let mut cases = Vec::new();
    let flags_given = c.airfoil.is_some()
        || !c.loop_files.is_empty()
        || !c.columns.is_empty()
        || c.alpha_mean_deg.is_some()
        || c.alpha_amp_deg.is_some()
        || c.k.is_some();
    if flags_given {
        let missing: Vec<&str> = [
            ("--airfoil", c.airfoil.is_none()),
            ("--loop", c.loop_files.is_empty()),
            ("--column", c.columns.is_empty()),
            ("--alpha-mean-deg", c.alpha_mean_deg.is_none()),
            ("--alpha-amp-deg", c.alpha_amp_deg.is_none()),
            ("--k", c.k.is_none()),
        ]
        .into_iter()
        .filter(|m| m.1)
        .map(|m| m.0)
        .collect();
        if !missing.is_empty() {
            return Err(format!(
                "the loop given by flags lacks {}",
                missing.join(", ")
            ));
        }
        let airfoil: Vec<PathBuf> = c
            .airfoil
            .as_ref()
            .unwrap()
            .split(',')
            .map(PathBuf::from)
            .collect();
        cases.push(make_case(
            "the loop given by flags",
            "loop".into(),
            &airfoil,
            &c.loop_files,
            &c.columns,
            (
                c.alpha_mean_deg.unwrap(),
                c.alpha_amp_deg.unwrap(),
                c.k.unwrap(),
                c.mach,
                c.pivot,
                1.0,
            ),
        )?);
    }
    for f in &c.case_files {
        cases.extend(read_case_file(f)?);
    }
    if cases.is_empty() {
        return Err("no loop: give --airfoil, --loop, --column and the motion, or --cases".into());
    }
    if !(c.tolerance > 0.0 && c.tolerance < 1.0) {
        return Err(format!(
            "--tolerance must be in (0, 1), got {}",
            c.tolerance
        ));
    }
    if !(c.prior_weight.is_finite() && c.prior_weight >= 0.0) {
        return Err(format!(
            "--prior-weight must be finite and >= 0, got {}",
            c.prior_weight
        ));
    }
    if c.cross_validate && cases.len() < 2 {
        return Err("--cross-validate needs at least two loops (--cases)".into());
    }
    if c.cross_validate && c.evaluate_only {
        return Err("--cross-validate fits: it cannot go with --evaluate-only".into());
    }
    let prior_path = c.prior.clone();
    let prior = match &prior_path {
        Some(p) => Some((read_params(p)?, c.prior_weight)),
        None => None,
    };
    let names: Option<Vec<String>> = c
        .fit
        .as_ref()
        .map(|list| list.split(',').map(|s| s.trim().to_string()).collect());
    // The default of one loop: the constants it determines, from the reference set.
    let single_loop = names.is_none()
        && prior.is_none()
        && cases.len() == 1
        && !c.whole_model
        && !c.evaluate_only;
    let (reference, reference_table) = transfer::reference();
    let reference_table = match &c.reference_airfoil {
        Some(list) => {
            let paths: Vec<PathBuf> = list.split(',').map(PathBuf::from).collect();
            let refs: Vec<&Path> = paths.iter().map(|p| p.as_path()).collect();
            AirfoilTable::from_mach_files(&refs)
                .map_err(|e| format!("--reference-airfoil {list}: {e}"))?
        }
        None => reference_table,
    };
    if c.reference_airfoil.is_some() && !single_loop {
        return Err("--reference-airfoil is for the default single-loop fit (one loop, no --fit, --prior or --whole-model)".into());
    }
    let start = match (&c.start, &prior) {
        (Some(p), _) => read_params(p)?,
        (None, Some((p, _))) => p.clone(),
        _ if single_loop => reference,
        _ => StallParams::default(),
    };
    for n in names.iter().flatten() {
        if !FITTABLE.iter().any(|f| f.0 == n) {
            return Err(format!(
                "--fit {n}: not a fittable parameter ({})",
                FITTABLE.iter().map(|f| f.0).collect::<Vec<_>>().join(", ")
            ));
        }
    }
    let problem = Problem {
        cases,
        start: start.clone(),
        names: names.clone().unwrap_or_default(),
        cycles: c.cycles,
        steps_per_cycle: c.steps_per_cycle,
        prior,
        threads: c.threads,
        tolerance: c.tolerance,
        tied_damping: None,
    };
    let (cost0, _) = problem.evaluate(&start);
    if c.evaluate_only {
        println!("identify: evaluation of the start parameters, cost {cost0:.4}");
        print_errors(&problem, &start);
        return Ok(());
    }
    let mut progress = |m: &str| eprintln!("identify: {m}");
    let timer = std::time::Instant::now();
    // The names the default single-loop fit fitted (its onset stage may add one).
    let single_loop_fitted = std::cell::RefCell::new(Vec::<String>::new());
    let mut do_fit = |p: &Problem, progress: &mut dyn FnMut(&str)| -> Result<Fit, _> {
        match &names {
            Some(_) => p.fit_from(&start, c.iters, c.restarts, progress),
            None if single_loop => p
                .fit_single_loop(&start, &reference_table, c.effort, progress)
                .map(|(fit, _, fitted)| {
                    *single_loop_fitted.borrow_mut() = fitted;
                    fit
                }),
            None if p.prior.is_some() => p.fit_toward_prior(c.effort, progress),
            None => p.fit_staged(c.effort, progress),
        }
    };
    let fit = do_fit(&problem, &mut progress).map_err(|e| format!("optimiser: {e}"))?;
    let fit_seconds = timer.elapsed().as_secs_f64();
    let fitted = match &names {
        Some(n) => n.clone(),
        None if single_loop => single_loop_fitted.borrow().clone(),
        None => problem.staged_names(&fit.params),
    };
    println!(
        "identify: start cost {cost0:.4}, fitted cost {:.4} ({} evaluations, {:.1} s)",
        fit.cost, fit.evaluations, fit_seconds
    );
    if problem.prior.is_some() {
        let named = Problem {
            names: fitted.clone(),
            ..problem.clone()
        };
        println!(
            "  prior term {:.5} (weight {})",
            named.penalty(&fit.params),
            c.prior_weight
        );
    }
    print_errors(&problem, &fit.params);
    for n in &fitted {
        println!("  {n} = {:.6}", get_param(&fit.params, n));
    }
    let bounded = at_bounds(&fit.params, &fitted);
    for (n, v, b) in &bounded {
        eprintln!("identify: warning: {n} = {v:.6} ended at its bound {b:.6} (the data want more than the model's physical range allows)");
    }
    println!(
        "  attached-flow decay rate of the filters {:.4} per semichord",
        attached_decay_rate(&fit.params)
    );
    let per_case = problem.evaluate_cases(&fit.params);
    let provenance = |folds: &[rotor_airloads::identify::Fold]| {
        serde_json::json!({
            "tool": format!("identify {}", env!("CARGO_PKG_VERSION")),
            "command": std::env::args().skip(1).collect::<Vec<_>>().join(" "),
            "cases": problem.cases.iter().zip(&per_case).map(|(k, (label, cost, errs))| serde_json::json!({
                "label": label,
                "motion": {"alpha_mean_deg": k.motion.alpha_mean.to_degrees(), "alpha_amp_deg": k.motion.alpha_amp.to_degrees(), "k": k.motion.k, "mach": k.section.mach_ref, "pivot_a": k.section.attached.pivot_a},
                "weight": k.weight,
                "cost": cost,
                "errors": errs.iter().map(|(c, u, d)| serde_json::json!({"column": c, "up": u, "down": d, "combined": combined(*u, *d)})).collect::<Vec<_>>(),
            })).collect::<Vec<_>>(),
            "fitted": fitted,
            "at_bounds": bounded.iter().map(|(n, v, b)| serde_json::json!({"parameter": n, "value": v, "bound": b})).collect::<Vec<_>>(),
            "error": "per-stroke RMS / measured range, quadratic mean of up- and downstroke; cost = mean over columns, weighted mean over cases",
            "start_cost": cost0,
            "cost": fit.cost,
            "fit_seconds": fit_seconds,
            "single_loop_reference": single_loop.then(|| serde_json::json!({
                "set": c.start.as_ref().map_or("resources/naca0012_stall.json (built in)".to_string(), |p| p.display().to_string()),
                "table": c.reference_airfoil.clone().unwrap_or("resources/naca0012.csv (built in)".into()),
                "rule": "docs/model.md §4: the reference set carried to the loop's table (Δ_L² terms / (CL_max ratio)², vortex and pulse gains × lift-slope ratio); only the fitted constants move (a0 at the reference damping ratio)",
            })),
            "prior": prior_path.as_ref().map(|p| serde_json::json!({"file": p.display().to_string(), "weight": c.prior_weight})),
            "cross_validation": folds.iter().map(|f| serde_json::json!({
                "left_out": f.label,
                "in_sample": f.in_sample.iter().map(|(c, v)| serde_json::json!({"column": c, "combined": v})).collect::<Vec<_>>(),
                "predicted": f.left_out.iter().map(|(c, v)| serde_json::json!({"column": c, "combined": v})).collect::<Vec<_>>(),
                "seconds": f.seconds,
            })).collect::<Vec<_>>(),
        })
    };
    let write = |prov: serde_json::Value| -> Result<(), String> {
        let mut out = fit.params.clone();
        out.provenance = Some(prov);
        let text = serde_json::to_string_pretty(&out).expect("params serialise");
        let out_path = c.out.as_ref().expect("required unless --evaluate-only");
        std::fs::write(out_path, text + "\n")
            .map_err(|e| format!("cannot write {}: {e}", out_path.display()))
    };
    // Written before the (long) cross-validation too, so that an interrupted one keeps the fit;
    // written again with the folds when it ends.
    if c.cross_validate {
        write(provenance(&[]))?;
    }
    let folds = if c.cross_validate {
        let t = std::time::Instant::now();
        let folds = cross_validate(&problem, &fit.params, &mut do_fit, &mut progress)
            .map_err(|e| format!("optimiser: {e}"))?;
        let table = cross::table(&folds);
        println!(
            "identify: leave-one-out cross-validation ({} folds, {:.1} s; per-stroke normalised RMS, combined):\n{table}",
            folds.len(),
            t.elapsed().as_secs_f64()
        );
        if let Some(path) = &c.cv_out {
            let text = if path.extension().is_some_and(|e| e == "csv") {
                cross::csv(&folds)
            } else {
                table
            };
            std::fs::write(path, text)
                .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
            println!("identify: wrote {}", path.display());
        }
        folds
    } else {
        Vec::new()
    };
    write(provenance(&folds))?;
    println!(
        "identify: wrote {}",
        c.out.as_ref().expect("required").display()
    );
    Ok(())
}
