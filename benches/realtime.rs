//! Real-time benchmark through the FMU C API (the packaged .fmu loaded by the `fmi` crate's
//! importer): microseconds per internal step and per rotor revolution, and the real-time factor
//! (simulated seconds per wall second), for the default NASA model rotor and a UH-60A-size rotor
//! (R = 8.18 m, c = 0.527 m, 4 blades, Ω = 27 rad/s, −16° twist, μ = 0.23) and the example
//! UH-60A-like blade file (resources/blades/uh60a_like.csv: two airfoil tables, nonlinear twist,
//! swept tip; the same flight condition), at 4 × 10 and 4 × 20
//! segments, with the FMU defaults (Peters–He 15 states, full stall model with the secondary
//! pulse, radial coupling), at the default 4° and at a 2° maximum azimuth step. Each
//! communication step (rev/90) is a co-simulation step as an importer makes it: fmi2DoStep, then
//! fmi2GetReal of the thrust, the hub moments and CL of every section. `cargo bench --bench realtime`.
//!
//! Baseline column: with `ROTOR_BENCH_BASELINE=DIR`, where DIR holds `RotorAirloads_4x10.fmu` and
//! `RotorAirloads_4x20.fmu` packaged from another commit (e.g. a `git worktree` of the commit to
//! compare with, `cargo run --release -q -p fmu-pack -- --blades 4 --segments 20 --out
//! DIR/RotorAirloads_4x20.fmu`), every case is also timed with the baseline FMU, alternating
//! baseline and current run seven times each and taking the fastest of each, so that both figures
//! come from the same run on the same (shared, noisy) machine; the speed-up column is their ratio.

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::FmiImport;
use std::path::PathBuf;
use std::process::Command;
use std::time::Instant;

fn fmu(segments: usize) -> PathBuf {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let out = root.join(format!("target/fmu/bench/RotorAirloads_4x{segments}.fmu"));
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let st = Command::new(cargo)
        .current_dir(&root)
        .args([
            "run",
            "--release",
            "-q",
            "-p",
            "fmu-pack",
            "--",
            "--blades",
            "4",
            "--segments",
            &segments.to_string(),
            "--out",
        ])
        .arg(&out)
        .status()
        .expect("fmu-pack");
    assert!(st.success());
    out
}

struct Case {
    name: &'static str,
    reals: Vec<(&'static str, f64)>,
    /// String parameters (a blade file).
    strings: Vec<(&'static str, &'static str)>,
    omega: f64,
}

/// One timed run; `moving`: the master sets the collective at every communication point (a
/// small sinusoid about the case's value, as a pilot or controller would), so each step starts
/// with changed inputs.
fn run(
    path: &PathBuf,
    case: &Case,
    max_step: f64,
    moving: bool,
    sim_time: f64,
    h: f64,
) -> (f64, f64, usize) {
    let imp: Fmi2Import = fmi::import::from_path(path).expect("import");
    let md = imp.model_description();
    let vr = |n: &str| {
        md.model_variable_by_name(n)
            .unwrap_or_else(|_| panic!("{n}"))
            .value_reference
    };
    let mut inst = imp
        .instantiate_cs("bench", false, false)
        .expect("instantiate");
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    for (n, v) in &case.reals {
        inst.set_real(&[vr(n)], &[*v]).unwrap();
    }
    inst.set_real(&[vr("max_azimuth_step")], &[max_step])
        .unwrap();
    for (n, v) in &case.strings {
        // A baseline FMU from before blade files has no such parameter: the row is then the
        // current FMU's only.
        if md.model_variable_by_name(n).is_err() {
            return (f64::NAN, f64::NAN, 1);
        }
        inst.set_string(&[vr(n)], &[std::ffi::CString::new(*v).unwrap()])
            .unwrap();
    }
    inst.exit_initialization_mode().unwrap();
    let mut outs: Vec<u32> = ["thrust", "hub_roll_moment", "hub_pitch_moment"]
        .iter()
        .map(|n| vr(n))
        .collect();
    outs.extend(
        md.model_variables
            .variables
            .iter()
            .filter(|v| v.name.starts_with("CL["))
            .map(|v| v.value_reference),
    );
    let mut values = vec![0.0; outs.len()];
    let n = (sim_time / h).round() as usize;
    let collective = case
        .reals
        .iter()
        .find(|x| x.0 == "collective")
        .map(|x| x.1)
        .unwrap_or(0.14);
    let coll_vr = [vr("collective")];
    let t0 = Instant::now();
    for k in 0..n {
        if moving {
            let c = collective + 0.01 * (0.3 * k as f64).sin();
            inst.set_real(&coll_vr, &[c]).unwrap();
        }
        inst.do_step(k as f64 * h, h, true).unwrap();
        inst.get_real(&outs, &mut values).unwrap();
    }
    let wall = t0.elapsed().as_secs_f64();
    std::hint::black_box(&values);
    let mut thrust = [0.0];
    inst.get_real(&[vr("thrust")], &mut thrust).unwrap();
    let internal = ((case.omega * h / max_step).ceil() as usize).max(1) * n;
    (wall, thrust[0], internal)
}

/// Timed runs of each case and FMU (alternating baseline and current); `ROTOR_BENCH_RUNS`
/// overrides it.
const RUNS: usize = 7;

/// The cases' steps: maximum azimuth step (deg) and whether the collective changes at every
/// communication point, with the label the table and `ROTOR_BENCH_ONLY` use ("4°", "2°", "4°*").
const STEPS: [(f64, bool); 3] = [(4.0, false), (2.0, false), (4.0, true)];

fn step_label((max_deg, moving): (f64, bool)) -> String {
    format!("{max_deg:.0}°{}", if moving { "*" } else { "" })
}

/// The run's selection (for profiling one case or a quick A/B): `ROTOR_BENCH_ONLY=TEXT` keeps
/// the rows whose case name, segment count ("80") or step ("4°", "2°", "4°*") contains TEXT
/// (several, comma-separated, must all match, e.g. `UH-60A,80,4°*`).
fn selected(name: &str, segs: usize, step: &str) -> bool {
    match std::env::var("ROTOR_BENCH_ONLY") {
        Ok(f) => f.split(',').all(|t| {
            let t = t.trim();
            name.contains(t) || (4 * segs).to_string() == t || step == t
        }),
        Err(_) => true,
    }
}

/// The fastest of the timed runs: on this shared machine other work only ever adds time, and
/// by up to 2× in a run (medians of three moved by that much between runs of the benchmark).
fn fastest(v: Vec<f64>) -> f64 {
    v.into_iter().fold(f64::INFINITY, f64::min)
}

fn main() {
    let baseline = std::env::var_os("ROTOR_BENCH_BASELINE").map(PathBuf::from);
    let cases = [
        Case {
            name: "NASA model rotor (R 0.86 m, 2113 rpm, mu 0.23)",
            reals: vec![
                ("V_inf", 43.86),
                ("shaft_angle", (-3.04f64).to_radians()),
                ("collective", 8.16f64.to_radians()),
                ("cyclic_cos", 1.52f64.to_radians()),
                ("cyclic_sin", (-4.13f64).to_radians()),
            ],
            strings: vec![],
            omega: 221.27,
        },
        Case {
            name: "UH-60A size (R 8.18 m, 27 rad/s, mu 0.23)",
            reals: vec![
                ("radius", 8.18),
                ("chord", 0.527),
                ("twist", (-16f64).to_radians()),
                ("Omega", 27.0),
                ("V_inf", 0.23 * 27.0 * 8.18),
                ("shaft_angle", (-5f64).to_radians()),
                ("collective", 9f64.to_radians()),
                ("cyclic_sin", (-6f64).to_radians()),
            ],
            strings: vec![],
            omega: 27.0,
        },
        Case {
            name: "UH-60A-like blade file (two tables, swept tip)",
            reals: vec![
                ("radius", 8.18),
                ("Omega", 27.0),
                ("V_inf", 0.23 * 27.0 * 8.18),
                ("shaft_angle", (-5f64).to_radians()),
                ("collective", 9f64.to_radians()),
                ("cyclic_sin", (-6f64).to_radians()),
            ],
            strings: vec![("blade_file", "blades/uh60a_like.csv")],
            omega: 27.0,
        },
    ];
    println!(
        "section kernel instruction set on this CPU: {}",
        rotor_airloads::rotor::kernel_instruction_set()
    );
    println!("realtime benchmark (one core, release build; FMU defaults: Peters-He 15 states, full stall model, radial coupling; DoStep + GetReal of thrust, hub moments and all CL every rev/90)");
    println!(
        "{:<48} {:>5} {:>10} {:>10} {:>12} {:>14} {:>10} {:>12} {:>10} {:>9}",
        "case",
        "segs",
        "max step",
        "sim s",
        "us/step",
        "us/revolution",
        "RTF",
        "base us/step",
        "base RTF",
        "speed-up"
    );
    println!("(* = the collective changes at every communication point)");
    let runs = std::env::var("ROTOR_BENCH_RUNS")
        .ok()
        .and_then(|v| v.parse::<usize>().ok())
        .unwrap_or(RUNS);
    for segs in [10usize, 20] {
        let any = cases.iter().any(|c| {
            STEPS
                .iter()
                .any(|&s| selected(c.name, segs, &step_label(s)))
        });
        if !any {
            continue;
        }
        let path = fmu(segs);
        let base_path = baseline
            .as_ref()
            .map(|d| d.join(format!("RotorAirloads_4x{segs}.fmu")));
        for c in &cases {
            for (max_deg, moving) in STEPS {
                if !selected(c.name, segs, &step_label((max_deg, moving))) {
                    continue;
                }
                let max_step = max_deg.to_radians();
                let rev = 2.0 * std::f64::consts::PI / c.omega;
                let sim = 20.0 * rev;
                let h = rev / 90.0;
                let _ = run(&path, c, max_step, moving, 2.0 * rev, h); // warm-up
                                                                       // Alternate baseline and current runs (RUNS each, minima).
                let mut base = None;
                let mut cur = Vec::new();
                let mut last = (0.0, 0);
                for _ in 0..runs {
                    if let Some(b) = &base_path {
                        let (w, _, _) = run(b, c, max_step, moving, sim, h);
                        base.get_or_insert_with(Vec::new).push(w);
                    }
                    let (w, thrust, steps) = run(&path, c, max_step, moving, sim, h);
                    cur.push(w);
                    last = (thrust, steps);
                }
                let (wall, (thrust, steps)) = (fastest(cur), last);
                let base_cols = match base {
                    Some(b) => {
                        let bw = fastest(b);
                        format!(
                            "{:>12.2} {:>10.1} {:>8.2}x",
                            bw / steps as f64 * 1e6,
                            sim / bw,
                            bw / wall
                        )
                    }
                    None => String::new(),
                };
                println!(
                    "{:<48} {:>5} {:>7.0}°{} {:>10.3} {:>12.2} {:>14.1} {:>10.1} {}   (thrust {:.0} N)",
                    c.name,
                    4 * segs,
                    max_deg,
                    if moving { "*" } else { " " },
                    sim,
                    wall / steps as f64 * 1e6,
                    wall / 20.0 * 1e6,
                    sim / wall,
                    base_cols,
                    thrust
                );
            }
        }
    }
}
