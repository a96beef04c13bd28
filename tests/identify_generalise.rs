//! Identification over many loops: the parallel evaluation, the leave-one-out cross-validation,
//! the prior of single-loop fits, the Mach hooks, and the shipped NACA 0012 set against its ten
//! McAlister calibration frames.

use rotor_airloads::airfoil::AirfoilTable;
use rotor_airloads::identify::{
    cross, cross_validate, get_param, read_case_file, read_loops, Case, Problem, TOLERANCE,
};
use rotor_airloads::section::oscillating::{run, Motion};
use rotor_airloads::section::{Section, StallParams};
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn table() -> AirfoilTable {
    AirfoilTable::from_str("naca0012.csv", include_str!("../resources/naca0012.csv")).unwrap()
}

fn shipped() -> StallParams {
    serde_json::from_str(include_str!("../resources/naca0012_stall.json")).unwrap()
}

fn problem(cases: Vec<Case>, start: StallParams, names: &[&str]) -> Problem {
    Problem {
        cases,
        start,
        names: names.iter().map(|s| s.to_string()).collect(),
        cycles: 3,
        steps_per_cycle: 240,
        prior: None,
        threads: 0,
        tolerance: TOLERANCE,
        tied_damping: None,
    }
}

/// A loop made by the model itself with `truth` (the last of 4 cycles, every 3rd of 240 rows).
fn synthetic_case(truth: &StallParams, a0: f64, a1: f64, k: f64, mach: f64, dir: &Path) -> Case {
    let motion = Motion::pitch(a0.to_radians(), a1.to_radians(), k);
    let mut sec = Section::from_table(table(), mach, 0.25, 8);
    sec.stall = Some(truth.clone());
    let rows = run(&sec, &motion, 4, 240);
    let mut text = String::from("alpha_deg,cl,cm\n");
    for r in rows[3 * 240..].iter().step_by(3) {
        text += &format!("{},{},{}\n", r.alpha.to_degrees(), r.cl, r.cm);
    }
    let f = dir.join(format!("m{mach}_k{k}.csv"));
    std::fs::write(&f, text).unwrap();
    sec.stall = None;
    Case {
        label: format!("M {mach}"),
        section: sec,
        motion,
        meas: read_loops(&[&f], &["cl".into(), "cm".into()]).unwrap(),
        weight: 1.0,
    }
}

/// The loops of one parameter set evaluated on several threads give bit for bit the errors of
/// the serial evaluation, in the order of the cases (each loop is its own simulation).
#[test]
fn parallel_evaluation_is_the_serial_one_bitwise() {
    let all =
        read_case_file(&root().join("data/mcalister-1982-frames/naca0012_frames.json")).unwrap();
    let cases: Vec<Case> = all
        .into_iter()
        .filter(|c| ["10022", "9218", "8214"].contains(&c.label.as_str()))
        .collect();
    assert_eq!(cases.len(), 3);
    let mut p = problem(cases, shipped(), &[]);
    p.threads = 1;
    let serial = p.evaluate_cases(&shipped());
    p.threads = 3;
    let parallel = p.evaluate_cases(&shipped());
    assert_eq!(serial.len(), 3);
    for (s, q) in serial.iter().zip(&parallel) {
        assert_eq!(s.0, q.0);
        assert_eq!(s.1.to_bits(), q.1.to_bits(), "{}", s.0);
        for (a, b) in s.2.iter().zip(&q.2) {
            assert_eq!(
                (a.1.to_bits(), a.2.to_bits()),
                (b.1.to_bits(), b.2.to_bits())
            );
        }
    }
}

/// The prior term is the weight times the mean squared distance from the prior in units of
/// each parameter's bounds: r0 moved by a tenth of its range [0.2, 1.5] and e2 by a fifth of
/// [−3, 3] give w (0.1² + 0.2²)/2; at the prior it is 0, and a fit under a heavy prior stays
/// at the prior however the loop pulls.
#[test]
fn prior_pulls_toward_the_prior_set() {
    let prior = shipped();
    let dir = std::env::temp_dir().join(format!("prior_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // The loop's truth is far from the prior in r0 and e2.
    let mut truth = prior.clone();
    truth.r0 = (prior.r0 + 0.3).min(1.4);
    truth.e2 = prior.e2 + 0.8;
    let case = synthetic_case(&truth, 15.0, 10.0, 0.1, 0.3, &dir);
    let mut p = problem(vec![case], prior.clone(), &["r0", "e2"]);
    p.prior = Some((prior.clone(), 2.0));
    assert_eq!(p.penalty(&prior), 0.0);
    let mut moved = prior.clone();
    moved.r0 += 0.13;
    moved.e2 += 1.2;
    let want = 2.0 * (0.1f64.powi(2) + 0.2f64.powi(2)) / 2.0;
    assert!(
        (p.penalty(&moved) - want).abs() < 1e-12,
        "{}",
        p.penalty(&moved)
    );
    // Heavy prior: the fit stays at the prior (to 1 % of the ranges); none: it leaves it.
    p.prior = Some((prior.clone(), 1e4));
    let held = p.fit_from(&prior, 40, 0, &mut |_| {}).unwrap().params;
    p.prior = None;
    let free = p.fit_from(&prior, 40, 0, &mut |_| {}).unwrap().params;
    for (n, range) in [("r0", 1.3), ("e2", 6.0)] {
        let (h, f, q) = (
            get_param(&held, n),
            get_param(&free, n),
            get_param(&prior, n),
        );
        println!("{n}: prior {q:.4}, heavy prior {h:.4}, no prior {f:.4}");
        assert!((h - q).abs() < 0.01 * range, "{n}: {h} vs {q}");
    }
    assert!((get_param(&free, "e2") - prior.e2).abs() > 0.1);
    std::fs::remove_dir_all(&dir).ok();
}

/// Leave-one-out over three loops made by the model itself at M 0.12, 0.2 and 0.3 with a Mach
/// schedule of the stall angle (k_mach_stall 1.5): every fold, fitted on two Mach numbers from a
/// start without the schedule, recovers it and predicts the loop left out — at a Mach number it
/// never saw, the lowest extrapolated — to within 1 % of the loop's range (the truth is in the
/// model's family, so only the optimiser's tolerance is left). Without the hook (k 0) the loop
/// at M 0.12 is missed by 11 % of its range: the schedule is what carries the constants in Mach
/// (measured: CL 0.0003 left out against 0.107 without the hook; CM 0.0003 against 0.135).
#[test]
fn cross_validation_recovers_a_mach_schedule() {
    let dir = std::env::temp_dir().join(format!("cv_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut truth = shipped();
    truth.k_mach_stall = 1.5;
    truth.k_mach_delay = 0.0;
    let cases: Vec<Case> = [0.12, 0.2, 0.3]
        .into_iter()
        .map(|m| synthetic_case(&truth, 15.0, 10.0, 0.1, m, &dir))
        .collect();
    let mut start = truth.clone();
    start.k_mach_stall = 0.3;
    let p = problem(cases, start.clone(), &["k_mach_stall"]);
    let without = p.evaluate_cases(&StallParams {
        k_mach_stall: 0.0,
        ..truth.clone()
    });
    let full = p.fit_from(&start, 60, 0, &mut |_| {}).unwrap();
    let mut fit = |q: &Problem, _: &mut dyn FnMut(&str)| q.fit_from(&start, 60, 0, &mut |_| {});
    let folds = cross_validate(&p, &full.params, &mut fit, &mut |_| {}).unwrap();
    println!("{}", cross::table(&folds));
    assert_eq!(folds.len(), 3);
    for (f, w) in folds.iter().zip(&without) {
        let k = f.params.k_mach_stall;
        assert!((k - 1.5).abs() < 0.05, "{}: k_mach_stall {k}", f.label);
        for ((c, e), (_, u, d)) in f.left_out.iter().zip(&w.2) {
            let no_hook = rotor_airloads::identify::combined(*u, *d);
            println!(
                "{} {c}: left out {e:.5}, without the hook {no_hook:.4}",
                f.label
            );
            assert!(*e < 0.01, "{} {c}: {e}", f.label);
        }
    }
    // The lowest Mach number is where the schedule matters most.
    let low = &without[0].2[0];
    assert!(rotor_airloads::identify::combined(low.1, low.2) > 0.02);
    std::fs::remove_dir_all(&dir).ok();
}

/// The shipped NACA 0012 set against its ten McAlister calibration frames (the case file):
/// every frame's errors are those its provenance records (the same deterministic evaluation,
/// to 1e-9), and the mean over the nine frames of the k and Mach sweeps meets the calibration
/// targets, CL ≤ 0.10 and CM ≤ 0.13 — below the best OpenFAST UnsteadyAero variant per frame
/// (0.127 / 0.169, constants from the same C81 polar at each frame's Mach number) and the
/// earlier FMU default (0.143 / 0.162).
/// The calibration targets of the shipped set on the nine frames (mean per-stroke normalised
/// RMS): the shipped fit gives 0.093 / 0.126 at its 3 cycles of 240 steps.
const CAL_CL: f64 = 0.10;
const CAL_CM: f64 = 0.13;

#[test]
fn shipped_set_meets_the_calibration_targets() {
    let set = shipped();
    let prov = set.provenance.clone().expect("provenance");
    let cases =
        read_case_file(&root().join("data/mcalister-1982-frames/naca0012_frames.json")).unwrap();
    let cmd = prov["command"].as_str().unwrap().to_string();
    let arg = |flag: &str, default: usize| -> usize {
        let a: Vec<&str> = cmd.split_whitespace().collect();
        a.windows(2)
            .find(|w| w[0] == flag)
            .map_or(default, |w| w[1].parse().unwrap())
    };
    let mut p = problem(cases, set.clone(), &[]);
    p.cycles = arg("--cycles", 4);
    p.steps_per_cycle = arg("--steps-per-cycle", 360);
    let per = p.evaluate_cases(&set);
    let stored = prov["cases"].as_array().unwrap();
    assert_eq!(per.len(), 10);
    let (mut cl, mut cm) = (0.0, 0.0);
    for ((label, _, errs), s) in per.iter().zip(stored) {
        assert_eq!(s["label"].as_str().unwrap(), label);
        for ((col, u, d), e) in errs.iter().zip(s["errors"].as_array().unwrap()) {
            let c = rotor_airloads::identify::combined(*u, *d);
            println!("{label} {col}: {c:.4}");
            assert!(
                (c - e["combined"].as_f64().unwrap()).abs() < 1e-9,
                "{label} {col}"
            );
            if label != "10022" {
                if col == "cl" {
                    cl += c / 9.0;
                } else {
                    cm += c / 9.0;
                }
            }
        }
    }
    println!("mean over the nine frames: CL {cl:.4}, CM {cm:.4}");
    assert!(cl <= CAL_CL && cm <= CAL_CM, "CL {cl}, CM {cm}");
}

/// Bad input to the new flags is a clear error (exit 2, one line naming the flag), not a panic:
/// cross-validation of a single loop, a negative prior weight, a tolerance outside (0, 1).
#[test]
fn new_flags_reject_bad_input() {
    let r = root();
    let one = [
        "--airfoil",
        "resources/naca0012.csv",
        "--loop",
        "data/mcalister-10022/frame10022_cl.csv",
        "--column",
        "CL",
        "--alpha-mean-deg",
        "12",
        "--alpha-amp-deg",
        "9.9",
        "--k",
        "0.098",
        "--mach",
        "0.301",
        "--out",
        "/nonexistent/never_written.json",
    ];
    for (extra, want) in [
        (
            vec!["--cross-validate"],
            "--cross-validate needs at least two loops",
        ),
        (
            vec!["--prior-weight", "-1"],
            "--prior-weight must be finite and >= 0",
        ),
        (vec!["--tolerance", "0"], "--tolerance must be in (0, 1)"),
    ] {
        let o = std::process::Command::new(env!("CARGO_BIN_EXE_identify"))
            .current_dir(&r)
            .args(one)
            .args(&extra)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{extra:?}: {err}");
        assert!(err.contains(want), "{extra:?}: {err}");
    }
}

/// The thread schedule's cost estimate is the integrator's sub-step count on the shed wake's
/// rate plus one: by hand, Δτ = 2π/(k·360) and ceil(Δτ · 8.652/0.5) (the N = 8 wake's largest
/// |eigenvalue|, airloads-2d.md §3) is 31 at k 0.010 (Δτ 1.745: 30.2), 13 at k 0.024 (12.6)
/// and 4 at k 0.098 (3.08). The slowest loop costs the most: it is the one the threads start with.
#[test]
fn schedule_estimate_is_the_sub_step_count() {
    let all =
        read_case_file(&root().join("data/mcalister-1982-frames/naca0012_frames.json")).unwrap();
    let steps = |label: &str| {
        all.iter()
            .find(|c| c.label == label)
            .unwrap()
            .integration_steps(360)
    };
    assert_eq!(steps("9210"), 32);
    assert_eq!(steps("9213"), 14);
    assert_eq!(steps("10022"), 5);
}
