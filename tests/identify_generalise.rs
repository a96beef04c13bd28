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
/// at M 0.12 is missed by 15 % of its range: the schedule is what carries the constants in Mach
/// (measured: 0.0003 left out against 0.148 without the hook; CM 0.0002 against 0.180).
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
