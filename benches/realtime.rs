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
//! Each row is followed by the same case through the FMI 3.0 FMU of the same build (the `fmi`
//! crate's FMI 3.0 importer, fmi3DoStep and one fmi3GetFloat64 of the same values, CL as one
//! array), runs alternating with the FMI 2.0 ones; `ROTOR_BENCH_FMI3=0` leaves it out.
//!
//! Baseline column: with `ROTOR_BENCH_BASELINE=DIR`, where DIR holds `RotorAirloads_4x10.fmu` and
//! `RotorAirloads_4x20.fmu` packaged from another commit (e.g. a `git worktree` of the commit to
//! compare with, `cargo run --release -q -p fmu-pack -- --blades 4 --segments 20 --out
//! DIR/RotorAirloads_4x20.fmu`), every case is also timed with the baseline FMU, alternating
//! baseline and current run seven times each and taking the fastest of each, so that both figures
//! come from the same run on the same (shared, noisy) machine; the speed-up column is their ratio.

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::fmi3::import::Fmi3Import;
use fmi::traits::FmiImport;
use std::path::PathBuf;
use std::process::Command;
use std::time::Instant;

/// Packages the 4 × `segments` FMU of this build (`fmu-pack`, with `extra` flags first) as
/// target/fmu/bench/`stem`_4x`segments`.fmu.
fn pack(stem: &str, extra: &[&str], segments: usize) -> PathBuf {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let out = root.join(format!("target/fmu/bench/{stem}_4x{segments}.fmu"));
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let st = Command::new(cargo)
        .current_dir(&root)
        .args(["run", "--release", "-q", "-p", "fmu-pack", "--"])
        .args(extra)
        .args([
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

fn fmu(segments: usize) -> PathBuf {
    pack("RotorAirloads", &[], segments)
}

/// The FMI 3.0 FMU of the same build (`fmu-pack --fmi-version 3`).
fn fmu3(segments: usize) -> PathBuf {
    pack("RotorAirloads-fmi3", &["--fmi-version", "3"], segments)
}

/// As [`run`], through the FMI 3.0 FMU and the `fmi` crate's FMI 3.0 importer: fmi3DoStep, then
/// one fmi3GetFloat64 of thrust, the hub moments and the CL array (the same 3 + 4·K values).
fn run3(
    path: &PathBuf,
    case: &Case,
    max_step: f64,
    moving: bool,
    sim_time: f64,
    h: f64,
) -> (f64, f64, usize) {
    use fmi::fmi3::{CoSimulation as _, Common as _, Fmi3Model, GetSet as _};
    let imp: Fmi3Import = fmi::import::from_path(path).expect("import");
    let md = imp.model_description();
    let vr = |n: &str| {
        md.model_variables
            .iter_floating()
            .find(|v| v.name() == n)
            .unwrap_or_else(|| panic!("{n}"))
            .value_reference()
    };
    let mut inst = imp
        .instantiate_cs("bench", false, false, false, false, &[])
        .expect("instantiate");
    inst.enter_initialization_mode(None, 0.0, None).unwrap();
    for (n, v) in &case.reals {
        inst.set_float64(&[vr(n)], &[*v]).unwrap();
    }
    inst.set_float64(&[vr("max_azimuth_step")], &[max_step])
        .unwrap();
    inst.exit_initialization_mode().unwrap();
    let outs: Vec<u32> = ["thrust", "hub_roll_moment", "hub_pitch_moment", "CL"]
        .iter()
        .map(|n| vr(n))
        .collect();
    let n_cl = inst.get_variable_dimensions(md, &[vr("CL")]);
    let mut values = vec![0.0; 3 + n_cl];
    let n = (sim_time / h).round() as usize;
    let collective = case.collective();
    let coll_vr = [vr("collective")];
    let (mut ev, mut term, mut early, mut last) = (false, false, false, 0.0);
    let t0 = Instant::now();
    for k in 0..n {
        if moving {
            let c = collective + 0.01 * (0.3 * k as f64).sin();
            inst.set_float64(&coll_vr, &[c]).unwrap();
        }
        inst.do_step(
            k as f64 * h,
            h,
            true,
            &mut ev,
            &mut term,
            &mut early,
            &mut last,
        )
        .unwrap();
        inst.get_float64(&outs, &mut values).unwrap();
    }
    let wall = t0.elapsed().as_secs_f64();
    std::hint::black_box(&values);
    let internal = case.internal_steps(h, max_step) * n;
    (wall, values[0], internal)
}

struct Case {
    name: &'static str,
    reals: Vec<(&'static str, f64)>,
    /// String parameters (a blade file).
    strings: Vec<(&'static str, &'static str)>,
    omega: f64,
}

impl Case {
    /// The case's collective (the FMU's start value 0.14 rad if it sets none), about which a
    /// moving run varies it.
    fn collective(&self) -> f64 {
        self.reals
            .iter()
            .find(|x| x.0 == "collective")
            .map_or(0.14, |x| x.1)
    }

    /// Internal steps of one communication step `h` (the azimuth bound).
    fn internal_steps(&self, h: f64, max_step: f64) -> usize {
        ((self.omega * h / max_step).ceil() as usize).max(1)
    }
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
    let collective = case.collective();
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
    let internal = case.internal_steps(h, max_step) * n;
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
        // The FMI 3.0 row of each case (off with ROTOR_BENCH_FMI3=0).
        let path3 = (std::env::var("ROTOR_BENCH_FMI3").as_deref() != Ok("0")).then(|| fmu3(segs));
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
                let mut cur3 = Vec::new();
                let mut last = (0.0, 0);
                let mut thrust3 = 0.0;
                for _ in 0..runs {
                    if let Some(b) = &base_path {
                        let (w, _, _) = run(b, c, max_step, moving, sim, h);
                        base.get_or_insert_with(Vec::new).push(w);
                    }
                    let (w, thrust, steps) = run(&path, c, max_step, moving, sim, h);
                    cur.push(w);
                    last = (thrust, steps);
                    if let Some(p3) = &path3 {
                        let (w3, t3, _) = run3(p3, c, max_step, moving, sim, h);
                        cur3.push(w3);
                        thrust3 = t3;
                    }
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
                if !cur3.is_empty() {
                    // The FMI 3.0 row: its base columns are the FMI 2.0 run just above (the
                    // same library, alternating runs), the speed-up FMI 2.0 time / FMI 3.0 time.
                    assert_eq!(thrust3.to_bits(), thrust.to_bits(), "FMI 3.0 thrust");
                    let w3 = fastest(cur3);
                    println!(
                        "{:<48} {:>5} {:>7.0}°{} {:>10.3} {:>12.2} {:>14.1} {:>10.1} {:>12.2} {:>10.1} {:>8.2}x   (thrust {:.0} N)",
                        "  the same through FMI 3.0 (base: FMI 2.0 above)",
                        4 * segs,
                        max_deg,
                        if moving { "*" } else { " " },
                        sim,
                        w3 / steps as f64 * 1e6,
                        w3 / 20.0 * 1e6,
                        sim / w3,
                        wall / steps as f64 * 1e6,
                        sim / wall,
                        wall / w3,
                        thrust3
                    );
                }
            }
        }
    }
}
