//! `identify`: fits the stall parameters of the section model to a measured oscillating-airfoil
//! loop (per-stroke RMS error normalised by the measured range, Nelder–Mead within physical
//! bounds) and writes a parameter file that `section --params` and the FMU read. The flags are a
//! contract (README).

use clap::Parser;
use rotor_airloads::airfoil::AirfoilTable;
use rotor_airloads::identify::{
    alpha_span, at_bounds, attached_decay_rate, combined, get_param, read_loops, section_for,
    Problem, FITTABLE,
};
use rotor_airloads::section::oscillating::Motion;
use rotor_airloads::section::StallParams;
use std::path::PathBuf;
use std::process::ExitCode;

/// Stall-parameter identification from a measured loop.
#[derive(Parser, Debug)]
#[command(name = "identify", version, about)]
struct Cli {
    /// Static airfoil table (CSV or C81; several CSV files, one per Mach, separated by commas).
    #[arg(long)]
    airfoil: String,
    /// Measured loop: `#` comments, a header with alpha_deg and the named columns, loop order.
    /// Repeat for columns measured in separate files (e.g. CL and CM of one frame).
    #[arg(long = "loop", required = true)]
    loop_files: Vec<PathBuf>,
    /// Column(s) to fit: CL, CM, CN (normal force) or CD; repeat for several.
    #[arg(long = "column", required = true)]
    columns: Vec<String>,
    /// Mean angle of attack (deg).
    #[arg(long, allow_negative_numbers = true)]
    alpha_mean_deg: f64,
    /// Pitch amplitude (deg).
    #[arg(long, allow_negative_numbers = true)]
    alpha_amp_deg: f64,
    /// Reduced frequency k = ω b / U.
    #[arg(long, allow_negative_numbers = true)]
    k: f64,
    /// Mach number (the table is read there).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    mach: f64,
    /// Pitch axis x/c.
    #[arg(long, default_value_t = 0.25, allow_negative_numbers = true)]
    pivot: f64,
    /// Output parameter file (JSON).
    #[arg(long, required_unless_present = "evaluate_only")]
    out: Option<PathBuf>,
    /// Parameters to fit (comma-separated; default: r0,r2,a0,a2,e2 and e_m2 with a CM column).
    #[arg(long)]
    fit: Option<String>,
    /// Start (and fixed) values: a parameter file; default: the literature values.
    #[arg(long)]
    start: Option<PathBuf>,
    /// Simulated cycles per evaluation (the last one is compared).
    #[arg(long, default_value_t = 4)]
    cycles: usize,
    /// Steps per cycle.
    #[arg(long, default_value_t = 360)]
    steps_per_cycle: usize,
    /// Nelder–Mead iterations per restart, and restarts.
    #[arg(long, default_value_t = 400)]
    iters: u64,
    #[arg(long, default_value_t = 2)]
    restarts: usize,
    /// Only evaluate the --start parameters on this loop (a prediction); write nothing.
    #[arg(long)]
    evaluate_only: bool,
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

fn run(c: &Cli) -> Result<(), String> {
    for (n, v) in [
        ("alpha-mean-deg", c.alpha_mean_deg),
        ("alpha-amp-deg", c.alpha_amp_deg),
        ("k", c.k),
        ("mach", c.mach),
        ("pivot", c.pivot),
    ] {
        if !v.is_finite() {
            return Err(format!("--{n} must be finite"));
        }
    }
    if c.k <= 0.0 || c.k > 10.0 {
        return Err(format!("--k must be in (0, 10], got {}", c.k));
    }
    if !(0.0..0.95).contains(&c.mach) {
        return Err(format!("--mach must be in [0, 0.95), got {}", c.mach));
    }
    if c.cycles < 2 || c.steps_per_cycle < 36 {
        return Err("--cycles must be >= 2 and --steps-per-cycle >= 36".into());
    }
    let cols: Vec<String> = c.columns.iter().map(|s| s.to_ascii_lowercase()).collect();
    for col in &cols {
        if !["cl", "cm", "cn", "cd"].contains(&col.as_str()) {
            return Err(format!("--column {col}: expected CL, CM, CN or CD"));
        }
    }
    let paths: Vec<PathBuf> = c.airfoil.split(',').map(PathBuf::from).collect();
    let refs: Vec<&std::path::Path> = paths.iter().map(|p| p.as_path()).collect();
    let table = AirfoilTable::from_mach_files(&refs).map_err(|e| e.to_string())?;
    let lrefs: Vec<&std::path::Path> = c.loop_files.iter().map(|p| p.as_path()).collect();
    let meas = read_loops(&lrefs, &cols)?;
    let (mean, amp) = alpha_span(&meas);
    if (mean - c.alpha_mean_deg).abs() > 0.25 * c.alpha_amp_deg.abs().max(1.0) + 1.0 {
        eprintln!("identify: warning: the measured alpha spans {mean:.2} +- {amp:.2} deg, the motion says {} +- {}", c.alpha_mean_deg, c.alpha_amp_deg);
    }
    let start = match &c.start {
        Some(p) => {
            let t = std::fs::read_to_string(p).map_err(|e| format!("{}: {e}", p.display()))?;
            serde_json::from_str::<StallParams>(&t).map_err(|e| format!("{}: {e}", p.display()))?
        }
        None => StallParams::default(),
    };
    let names: Vec<String> = match &c.fit {
        Some(list) => list.split(',').map(|s| s.trim().to_string()).collect(),
        None => {
            let mut v: Vec<String> = ["r0", "r2", "a0", "a2", "e2"]
                .iter()
                .map(|s| s.to_string())
                .collect();
            if cols.iter().any(|c| c == "cm") {
                v.push("e_m2".into());
            }
            v
        }
    };
    for n in &names {
        if !FITTABLE.iter().any(|f| f.0 == n) {
            return Err(format!(
                "--fit {n}: not a fittable parameter ({})",
                FITTABLE.iter().map(|f| f.0).collect::<Vec<_>>().join(", ")
            ));
        }
    }
    let motion = Motion::pitch(
        c.alpha_mean_deg.to_radians(),
        c.alpha_amp_deg.to_radians(),
        c.k,
    );
    let problem = Problem {
        section: section_for(table, c.mach, c.pivot),
        motion,
        meas,
        start: start.clone(),
        names: names.clone(),
        cycles: c.cycles,
        steps_per_cycle: c.steps_per_cycle,
    };
    let (cost0, errs0) = problem.evaluate(&start);
    if c.evaluate_only {
        println!("identify: evaluation of the start parameters, cost {cost0:.4}");
        for (col, u, d) in &errs0 {
            println!(
                "  {col}: per-stroke normalised RMS up {u:.4}, down {d:.4}, combined {:.4}",
                combined(*u, *d)
            );
        }
        for (col, lo, hi, mlo, mhi) in problem.extremes(&start) {
            println!("  {col}: model range [{lo:.3}, {hi:.3}], measured [{mlo:.3}, {mhi:.3}]");
        }
        return Ok(());
    }
    let fit = problem
        .fit(c.iters, c.restarts)
        .map_err(|e| format!("optimiser: {e}"))?;
    println!(
        "identify: start cost {cost0:.4}, fitted cost {:.4} ({} evaluations)",
        fit.cost, fit.evaluations
    );
    for (col, u, d) in &fit.errors {
        println!(
            "  {col}: per-stroke normalised RMS up {u:.4}, down {d:.4}, combined {:.4}",
            combined(*u, *d)
        );
    }
    for n in &names {
        println!("  {n} = {:.6}", get_param(&fit.params, n));
    }
    for (col, lo, hi, mlo, mhi) in problem.extremes(&fit.params) {
        println!("  {col}: model range [{lo:.3}, {hi:.3}], measured [{mlo:.3}, {mhi:.3}]");
    }
    for (n, v, b) in at_bounds(&fit.params, &names) {
        eprintln!("identify: warning: {n} = {v:.6} ended at its bound {b:.6} (the data want more than the model's physical range allows)");
    }
    println!(
        "  attached-flow decay rate of the filters {:.4} per semichord",
        attached_decay_rate(&fit.params)
    );
    let mut out = fit.params.clone();
    out.provenance = Some(serde_json::json!({
        "tool": format!("identify {}", env!("CARGO_PKG_VERSION")),
        "command": std::env::args().skip(1).collect::<Vec<_>>().join(" "),
        "airfoil": c.airfoil,
        "loop": c.loop_files.iter().map(|p| p.display().to_string()).collect::<Vec<_>>(),
        "columns": cols,
        "motion": {"alpha_mean_deg": c.alpha_mean_deg, "alpha_amp_deg": c.alpha_amp_deg, "k": c.k, "mach": c.mach, "pivot": c.pivot},
        "fitted": names,
        "error": "per-stroke RMS / measured range, quadratic mean of up- and downstroke",
        "errors": fit.errors.iter().map(|(c, u, d)| serde_json::json!({"column": c, "up": u, "down": d, "combined": combined(*u, *d)})).collect::<Vec<_>>(),
        "start_cost": cost0,
        "cost": fit.cost,
    }));
    let text = serde_json::to_string_pretty(&out).expect("params serialise");
    let out_path = c.out.as_ref().expect("required unless --evaluate-only");
    std::fs::write(out_path, text + "\n")
        .map_err(|e| format!("cannot write {}: {e}", out_path.display()))?;
    println!("identify: wrote {}", out_path.display());
    Ok(())
}
