//! `section`: one airfoil section through a prescribed oscillating motion (pitch, plunge,
//! free-stream oscillation, sweep), writing a CSV of the loads. The flags and the CSV columns
//! are a contract (README).
//!
//! α(t) = A0 + A1 sin ωt about x/c = X; h(t)/b = H sin ωt (down); U(t) = U0 (1 + LV sin(ωt + PHI));
//! k = ω b / U0; M = Mach number of U0 (0 = incompressible).

use clap::{Parser, ValueEnum};
use rotor_airloads::airfoil::AirfoilTable;
use rotor_airloads::section::oscillating::{run, Motion};
use rotor_airloads::section::{Section, StallParams};
use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum OnOff {
    On,
    Off,
}

/// Oscillating-airfoil driver of the rotor-airloads section model.
#[derive(Parser, Debug)]
#[command(name = "section", version, about)]
struct Cli {
    /// Mean angle of attack A0 (deg).
    #[arg(long, allow_negative_numbers = true)]
    alpha_mean_deg: f64,
    /// Pitch amplitude A1 (deg).
    #[arg(long, allow_negative_numbers = true)]
    alpha_amp_deg: f64,
    /// Reduced frequency k = ω b / U0 (> 0).
    #[arg(long, allow_negative_numbers = true)]
    k: f64,
    /// Mach number of U0 (0 = incompressible: the table is read at its lowest Mach number).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    mach: f64,
    /// Pitch axis x/c from the leading edge.
    #[arg(long, default_value_t = 0.25, allow_negative_numbers = true)]
    pivot: f64,
    /// Plunge amplitude H = h/b (h positive down).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    plunge_amp: f64,
    /// Free-stream oscillation amplitude LV: U = U0 (1 + LV sin(ωt + PHI)).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    u_amp: f64,
    /// Phase PHI of the free-stream oscillation (deg).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    u_phase_deg: f64,
    /// Sweep (yaw) angle (deg), independence principle.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    sweep_deg: f64,
    /// Number of cycles.
    #[arg(long, default_value_t = 5)]
    cycles: usize,
    /// Output rows per cycle.
    #[arg(long, default_value_t = 720)]
    steps_per_cycle: usize,
    /// Shed-wake states N of the Peters–Karunamoorthy–Cao model (0 = quasi-steady wake).
    #[arg(long, default_value_t = 8)]
    states: usize,
    /// Static airfoil table (CSV or C81); several CSV files, one per Mach number, separated by
    /// commas. Default: the shipped NACA 0012 table.
    #[arg(long)]
    airfoil: Option<String>,
    /// Stall-parameter file (JSON fields of StallParams; missing fields keep the literature
    /// values). Default with --stall on: resources/naca0012_stall.json.
    #[arg(long)]
    params: Option<PathBuf>,
    /// Dynamic stall model on or off (off: attached flow).
    #[arg(long, value_enum, default_value_t = OnOff::Off)]
    stall: OnOff,
    /// Output CSV file.
    #[arg(long)]
    out: PathBuf,
}

fn resources_dir() -> PathBuf {
    std::env::var_os("ROTOR_AIRLOADS_RESOURCES")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/resources")))
}

fn default_airfoil() -> PathBuf {
    resources_dir().join("naca0012.csv")
}

/// The shipped NACA 0012 stall parameters (identified on McAlister frame 10022).
fn default_params() -> PathBuf {
    resources_dir().join("naca0012_stall.json")
}

fn check(c: &Cli) -> Result<(), String> {
    let finite = |name: &str, v: f64| {
        if v.is_finite() {
            Ok(())
        } else {
            Err(format!("--{name} must be a finite number, got {v}"))
        }
    };
    for (n, v) in [
        ("alpha-mean-deg", c.alpha_mean_deg),
        ("alpha-amp-deg", c.alpha_amp_deg),
        ("k", c.k),
        ("mach", c.mach),
        ("pivot", c.pivot),
        ("plunge-amp", c.plunge_amp),
        ("u-amp", c.u_amp),
        ("u-phase-deg", c.u_phase_deg),
        ("sweep-deg", c.sweep_deg),
    ] {
        finite(n, v)?;
    }
    if c.k <= 0.0 || c.k > 10.0 {
        return Err(format!("--k must be in (0, 10], got {}", c.k));
    }
    if !(0.0..0.95).contains(&c.mach) {
        return Err(format!("--mach must be in [0, 0.95), got {}", c.mach));
    }
    if c.alpha_mean_deg.abs() + c.alpha_amp_deg.abs() > 180.0 {
        return Err("--alpha-mean-deg and --alpha-amp-deg must keep |alpha| <= 180 deg".into());
    }
    if !(-1.0..=2.0).contains(&c.pivot) {
        return Err(format!(
            "--pivot must be in [-1, 2] chords from the leading edge, got {}",
            c.pivot
        ));
    }
    if !(0.0..1.0).contains(&c.u_amp) {
        return Err(format!(
            "--u-amp must be in [0, 1) so that U stays positive, got {}",
            c.u_amp
        ));
    }
    if c.sweep_deg.abs() >= 85.0 {
        return Err(format!(
            "--sweep-deg must be within +-85 deg, got {}",
            c.sweep_deg
        ));
    }
    if c.cycles == 0 || c.cycles > 10_000 {
        return Err(format!("--cycles must be in 1..10000, got {}", c.cycles));
    }
    if !(8..=100_000).contains(&c.steps_per_cycle) {
        return Err(format!(
            "--steps-per-cycle must be in 8..100000, got {}",
            c.steps_per_cycle
        ));
    }
    if c.states > 10 {
        return Err(format!(
            "--states must be 0..10 (the PKC coefficients are ill-conditioned beyond), got {}",
            c.states
        ));
    }
    if c.params.is_some() && c.stall == OnOff::Off {
        return Err("--params applies to the dynamic stall model: use it with --stall on".into());
    }
    Ok(())
}

fn main() -> ExitCode {
    let cli: Cli = match rotor_airloads::cli::parse_or_exit("section") {
        Ok(c) => c,
        Err(code) => return code,
    };
    match main_inner(&cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("section: {e}");
            ExitCode::from(2)
        }
    }
}

fn main_inner(c: &Cli) -> Result<(), String> {
    check(c)?;
    let paths: Vec<PathBuf> = match &c.airfoil {
        Some(list) => list.split(',').map(PathBuf::from).collect(),
        None => vec![default_airfoil()],
    };
    let refs: Vec<&std::path::Path> = paths.iter().map(|p| p.as_path()).collect();
    let table = AirfoilTable::from_mach_files(&refs).map_err(|e| e.to_string())?;
    let sweep = c.sweep_deg.to_radians();
    // The section works in the plane normal to the leading edge (independence principle).
    let mut sec = Section::from_table(table, c.mach * sweep.cos(), c.pivot, c.states);
    if c.stall == OnOff::On {
        let p = c.params.clone().unwrap_or_else(default_params);
        let text = std::fs::read_to_string(&p).map_err(|e| format!("{}: {e}", p.display()))?;
        let params: StallParams =
            serde_json::from_str(&text).map_err(|e| format!("{}: {e}", p.display()))?;
        for w in rotor_airloads::identify::outside_bounds(&params) {
            eprintln!("section: warning: {}: {w}", p.display());
        }
        sec.stall = Some(params);
    }
    let motion = Motion {
        alpha_mean: c.alpha_mean_deg.to_radians(),
        alpha_amp: c.alpha_amp_deg.to_radians(),
        k: c.k,
        plunge_amp: c.plunge_amp,
        u_amp: c.u_amp,
        u_phase: c.u_phase_deg.to_radians(),
        sweep,
    };
    let rows = run(&sec, &motion, c.cycles, c.steps_per_cycle);
    if let Some(bad) = rows
        .iter()
        .find(|r| !(r.cl.is_finite() && r.cm.is_finite() && r.cd.is_finite()))
    {
        return Err(format!(
            "the solution became non-finite at t/T = {}",
            bad.t_over_t
        ));
    }
    let f = std::fs::File::create(&c.out)
        .map_err(|e| format!("cannot write {}: {e}", c.out.display()))?;
    let mut w = std::io::BufWriter::new(f);
    let io = |e: std::io::Error| format!("cannot write {}: {e}", c.out.display());
    writeln!(
        w,
        "t_over_T,tau,alpha_deg,u_ratio,CL,CM,CD,CL_static,CM_static,alpha_eff_deg"
    )
    .map_err(io)?;
    for r in &rows {
        writeln!(
            w,
            "{},{},{},{},{},{},{},{},{},{}",
            r.t_over_t,
            r.tau,
            r.alpha.to_degrees(),
            r.u_ratio,
            r.cl,
            r.cm,
            r.cd,
            r.cl_static,
            r.cm_static,
            r.alpha_eff.to_degrees()
        )
        .map_err(io)?;
    }
    w.flush().map_err(io)?;
    println!("section: wrote {} rows to {}", rows.len(), c.out.display());
    Ok(())
}
