//! The identification tool and the shipped NACA 0012 stall defaults against measured loops.

use rotor_airloads::airfoil::AirfoilTable;
use rotor_airloads::identify::{combined, get_param, read_loops, stroke_errors, Case, Problem};
use rotor_airloads::section::oscillating::{run, Motion, Row};
use rotor_airloads::section::{Section, StallParams};
use std::path::{Path, PathBuf};
use std::process::Command;

fn data(p: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("data").join(p)
}

fn read_rows(path: &Path) -> Vec<Row> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let h: Vec<&str> = lines.next().unwrap().split(',').collect();
    let c = |n: &str| h.iter().position(|x| *x == n).unwrap();
    lines
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
            Row {
                t_over_t: v[c("t_over_T")],
                tau: v[c("tau")],
                alpha: v[c("alpha_deg")].to_radians(),
                u_ratio: v[c("u_ratio")],
                cl: v[c("CL")],
                cm: v[c("CM")],
                cd: v[c("CD")],
                cl_static: v[c("CL_static")],
                cm_static: v[c("CM_static")],
                alpha_eff: v[c("alpha_eff_deg")].to_radians(),
                l0: 0.0,
            }
        })
        .collect()
}

/// The acceptance command: `section ... --stall on` with the shipped defaults
/// reproduces McAlister frame 10022 with per-stroke normalised RMS ≤ 0.06 (CL) and ≤ 0.08 (CM).
#[test]
fn shipped_defaults_reproduce_mcalister_10022() {
    let out = std::env::temp_dir().join(format!("mc10022_{}.csv", std::process::id()));
    let o = Command::new(env!("CARGO_BIN_EXE_section"))
        .args([
            "--alpha-mean-deg",
            "12",
            "--alpha-amp-deg",
            "9.9",
            "--k",
            "0.098",
            "--mach",
            "0.301",
            "--stall",
            "on",
            "--out",
        ])
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let rows = read_rows(&out);
    let cl = data("mcalister-10022/frame10022_cl.csv");
    let cm = data("mcalister-10022/frame10022_cm.csv");
    let meas = read_loops(&[&cl, &cm], &["cl".into(), "cm".into()]).unwrap();
    let (u, d) = stroke_errors(&rows, 720, &meas, "cl");
    let e_cl = combined(u, d);
    let (u2, d2) = stroke_errors(&rows, 720, &meas, "cm");
    let e_cm = combined(u2, d2);
    println!("McAlister 10022, shipped defaults: CL {e_cl:.4} (up {u:.4}, down {d:.4}), CM {e_cm:.4} (up {u2:.4}, down {d2:.4})");
    // The single-loop targets of 10022 (its own fit reached CL 0.031, CM 0.033); the shipped
    // ten-frame set, fitted on 10022 and nine more frames, gives CL 0.038, CM 0.045 here.
    assert!(e_cl <= 0.06, "CL {e_cl}");
    assert!(e_cm <= 0.08, "CM {e_cm}");
    std::fs::remove_file(&out).ok();
}

/// Writes the last cycle of a model run as a loop file (every 4th row: 90 points).
fn synthetic_loop(sec: &Section, motion: &Motion, path: &Path) {
    let spc = 360;
    let rows = run(sec, motion, 5, spc);
    let mut text = String::from("# synthetic loop from the model\nalpha_deg,cl,cm\n");
    for r in rows[4 * spc..].iter().step_by(4) {
        text += &format!("{},{},{}\n", r.alpha.to_degrees(), r.cl, r.cm);
    }
    std::fs::write(path, text).unwrap();
}

/// Multi-case identification recovers known parameters (within 5 %) from two loops made by the
/// model itself (NACA 0012, M 0.3, CL and CM; deep stall at k 0.1 and a lighter, slower loop
/// at k 0.07), with the leading-edge vortex on: four constants — filter rate, lift forcing,
/// vortex strength and centre-of-pressure travel — from a perturbed start, one parameter set
/// for both loops (cost = mean of the two).
#[test]
fn multi_case_identification_recovers_known_parameters() {
    let table =
        AirfoilTable::from_str("naca0012.csv", include_str!("../resources/naca0012.csv")).unwrap();
    let mut truth: StallParams =
        serde_json::from_str(include_str!("../resources/naca0012_stall.json")).unwrap();
    truth.lev = true;
    truth.lev_gain = 20.0;
    truth.lev_delay = 3.0;
    truth.lev_length = 6.0;
    truth.lev_omega = 1.0;
    truth.lev_cp = 0.4;
    truth.pulse_height = 0.0;
    let dir = std::env::temp_dir().join(format!("synth_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut cases = Vec::new();
    for (i, (a0, a1, k)) in [(15.0f64, 10.0f64, 0.1), (12.0, 8.0, 0.07)]
        .into_iter()
        .enumerate()
    {
        let motion = Motion::pitch(a0.to_radians(), a1.to_radians(), k);
        let mut sec = Section::from_table(table.clone(), 0.3, 0.25, 8);
        sec.stall = Some(truth.clone());
        let f = dir.join(format!("loop{i}.csv"));
        synthetic_loop(&sec, &motion, &f);
        let meas = read_loops(&[&f], &["cl".into(), "cm".into()]).unwrap();
        sec.stall = None;
        cases.push(Case {
            label: format!("synthetic {i}"),
            section: sec,
            motion,
            meas,
            weight: 1.0,
        });
    }
    let mut start = truth.clone();
    start.r0 *= 1.2;
    start.e2 *= 0.7;
    start.lev_gain *= 1.3;
    start.lev_cp *= 0.8;
    let names: Vec<String> = ["r0", "e2", "lev_gain", "lev_cp"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    let problem = Problem {
        cases,
        start,
        names: names.clone(),
        cycles: 5,
        steps_per_cycle: 360,
        prior: None,
        threads: 0,
        tolerance: rotor_airloads::identify::TOLERANCE,
        tied_damping: None,
    };
    let fit = problem.fit(200, 1).unwrap();
    println!(
        "cost {:.2e} after {} evaluations",
        fit.cost, fit.evaluations
    );
    for n in &names {
        let (got, want) = (get_param(&fit.params, n), get_param(&truth, n));
        println!("{n}: fitted {got:.5}, true {want:.5}");
        assert!((got / want - 1.0).abs() < 0.05, "{n}: {got} vs {want}");
    }
    // Each case is reported on its own, and the cost is their mean.
    let per = problem.evaluate_cases(&fit.params);
    assert_eq!(per.len(), 2);
    assert!((fit.cost - 0.5 * (per[0].1 + per[1].1)).abs() < 1e-12);
    std::fs::remove_dir_all(&dir).ok();
}

/// A case file gives the same per-case errors as the flags, and the two together are the mean.
#[test]
fn case_file_equals_the_flags() {
    let dir = std::env::temp_dir().join(format!("cases_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let cases = dir.join("cases.json");
    std::fs::write(
        &cases,
        serde_json::json!([{
            "label": "mc10022",
            "airfoil": root.join("resources/naca0012.csv"),
            "loops": [data("mcalister-10022/frame10022_cl.csv"), data("mcalister-10022/frame10022_cm.csv")],
            "columns": ["CL", "CM"],
            "alpha_mean_deg": 12.0, "alpha_amp_deg": 9.9, "k": 0.098, "mach": 0.301,
        }])
        .to_string(),
    )
    .unwrap();
    let start = root.join("resources/naca0012_stall.json");
    let cost = |args: &[&std::ffi::OsStr]| -> f64 {
        let o = Command::new(env!("CARGO_BIN_EXE_identify"))
            .args(args)
            .arg("--start")
            .arg(&start)
            .arg("--evaluate-only")
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let text = String::from_utf8_lossy(&o.stdout).to_string();
        let line = text.lines().next().unwrap();
        line.rsplit(' ').next().unwrap().parse().unwrap()
    };
    let cl = data("mcalister-10022/frame10022_cl.csv");
    let cm = data("mcalister-10022/frame10022_cm.csv");
    let table = root.join("resources/naca0012.csv");
    let flags: Vec<&std::ffi::OsStr> = vec![
        "--airfoil".as_ref(),
        table.as_os_str(),
        "--loop".as_ref(),
        cl.as_os_str(),
        "--loop".as_ref(),
        cm.as_os_str(),
        "--column".as_ref(),
        "CL".as_ref(),
        "--column".as_ref(),
        "CM".as_ref(),
        "--alpha-mean-deg".as_ref(),
        "12".as_ref(),
        "--alpha-amp-deg".as_ref(),
        "9.9".as_ref(),
        "--k".as_ref(),
        "0.098".as_ref(),
        "--mach".as_ref(),
        "0.301".as_ref(),
    ];
    let by_flags = cost(&flags);
    let by_file = cost(&["--cases".as_ref(), cases.as_os_str()]);
    assert_eq!(by_flags, by_file);
    let mut both = flags.clone();
    both.extend(["--cases".as_ref(), cases.as_os_str()]);
    assert_eq!(cost(&both), by_flags);
    // A loop given by flags must be complete.
    let o = Command::new(env!("CARGO_BIN_EXE_identify"))
        .args(&flags[..4])
        .arg("--evaluate-only")
        .output()
        .unwrap();
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("lacks --column"));
    std::fs::remove_dir_all(&dir).ok();
}

/// Rebuilds the one-loop problem of a stored fit from the command in its provenance (the
/// contract flags; paths relative to the repository root).
fn problem_from_provenance(file: &str) -> (Problem, StallParams, serde_json::Value) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let p: StallParams =
        serde_json::from_str(&std::fs::read_to_string(root.join(file)).unwrap()).unwrap();
    let prov = p.provenance.clone().unwrap();
    let cmd = prov["command"].as_str().unwrap().to_string();
    let args: Vec<&str> = cmd.split_whitespace().collect();
    let all = |flag: &str| -> Vec<String> {
        args.windows(2)
            .filter(|w| w[0] == flag)
            .map(|w| w[1].to_string())
            .collect()
    };
    let num = |flag: &str, default: f64| -> f64 {
        all(flag).first().map_or(default, |v| v.parse().unwrap())
    };
    let tables: Vec<PathBuf> = all("--airfoil")[0]
        .split(',')
        .map(|t| root.join(t))
        .collect();
    let trefs: Vec<&Path> = tables.iter().map(|t| t.as_path()).collect();
    let table = AirfoilTable::from_mach_files(&trefs).unwrap();
    let loops: Vec<PathBuf> = all("--loop").iter().map(|l| root.join(l)).collect();
    let lrefs: Vec<&Path> = loops.iter().map(|l| l.as_path()).collect();
    let cols: Vec<String> = all("--column").iter().map(|c| c.to_lowercase()).collect();
    let meas = read_loops(&lrefs, &cols).unwrap();
    let problem = Problem::single(
        Section::from_table(table, num("--mach", 0.0), num("--pivot", 0.25), 8),
        Motion::pitch(
            num("--alpha-mean-deg", f64::NAN).to_radians(),
            num("--alpha-amp-deg", f64::NAN).to_radians(),
            num("--k", f64::NAN),
        ),
        meas,
        p.clone(),
        vec![],
        num("--cycles", 4.0) as usize,
        num("--steps-per-cycle", 360.0) as usize,
    );
    (problem, p, prov)
}

/// Every stored single-loop fit reproduces the errors its provenance records (the same
/// deterministic evaluation: to 1e-9; the shipped ten-frame set is checked in
/// tests/identify_generalise.rs), and the unregularised fits reach the levels reported in docs/model.md §4
/// (the targets: every one is met since the static stall angle is the first lift
/// break and the vortex builds up smoothly; the 23012A loops, which have no target, at their
/// measured level so that a regression shows).
#[test]
fn stored_fits_reproduce_their_errors() {
    let files = [
        ("docs/fits/glasgow_05014061.json", [0.07, 0.08]),
        ("docs/fits/osu_s809_C10l100AM20.json", [0.10, 0.07]),
        ("docs/fits/osu_ls417_C10m100AM14.json", [0.065, 0.07]),
        ("docs/fits/glasgow_23012_02010351.json", [0.05, 0.085]),
        // Light stall: the CM range is 0.11, and the slow filter the previous fit used (r0 0.05)
        // is outside the well-posedness bounds.
        ("docs/fits/glasgow_23012_02010151.json", [0.05, 0.30]),
    ];
    for (file, limits) in files {
        let (problem, p, prov) = problem_from_provenance(file);
        let (_, errs) = problem.evaluate(&p);
        let stored = prov["cases"][0]["errors"].as_array().unwrap();
        for ((col, u, d), (s, limit)) in errs.iter().zip(stored.iter().zip(limits)) {
            let e = combined(*u, *d);
            println!("{file}: {col} {e:.4}");
            assert_eq!(s["column"].as_str().unwrap(), col);
            assert!(
                (e - s["combined"].as_f64().unwrap()).abs() < 1e-9,
                "{file} {col}"
            );
            assert!(e <= limit, "{file} {col}: {e} > {limit}");
        }
    }
}

/// Predictions on loops not used in the fit: NACA 23012A 02010151 (light stall, k 0.125) with
/// the parameters fitted on 02010351 (deep stall, k 0.174), normal force within 0.07.
#[test]
fn naca23012_prediction_of_the_light_stall_loop() {
    let (target, _, _) = problem_from_provenance("docs/fits/glasgow_23012_02010151.json");
    let (_, fitted, _) = problem_from_provenance("docs/fits/glasgow_23012_02010351.json");
    let (_, errs) = target.evaluate(&fitted);
    for (col, u, d) in &errs {
        println!(
            "02010151 predicted from 02010351: {col} {:.4}",
            combined(*u, *d)
        );
    }
    assert!(combined(errs[0].1, errs[0].2) <= 0.07, "{errs:?}");
}

/// Glasgow 05014061: the fitted model has a second lift rise after the primary peak, near the
/// top of the stroke where the measurement has it (+0.64 at 29.3°): a local CL minimum above
/// 26° followed by a rise of at least 0.1 (the stored fit: 1.414 at 27.95° to 1.556 at 29.25°).
#[test]
fn glasgow_fit_has_a_second_lift_rise() {
    let (problem, p, _) = problem_from_provenance("docs/fits/glasgow_05014061.json");
    let mut s = problem.cases[0].section.clone();
    s.stall = Some(p);
    let spc = problem.steps_per_cycle;
    let rows = run(&s, &problem.cases[0].motion, problem.cycles, spc);
    let last = &rows[rows.len() - 1 - spc..];
    let peak = (0..last.len())
        .max_by(|&i, &j| last[i].cl.total_cmp(&last[j].cl))
        .unwrap();
    // After the primary peak, while α > 26° (the top of the stroke, either side): the largest
    // rise of CL over an earlier point of that window.
    let window: Vec<usize> = (peak..last.len())
        .skip_while(|&k| last[k].alpha.to_degrees() <= 26.0)
        .take_while(|&k| last[k].alpha.to_degrees() > 26.0)
        .collect();
    let (mut i_min, mut rise, mut low) = (window[0], 0.0f64, window[0]);
    for &k in &window {
        if last[k].cl < last[low].cl {
            low = k;
        }
        if last[k].cl - last[low].cl > rise {
            rise = last[k].cl - last[low].cl;
            i_min = low;
        }
    }
    println!(
        "primary peak {:.3} at {:.2} deg; minimum {:.3} at {:.2} deg; second rise {rise:.3}",
        last[peak].cl,
        last[peak].alpha.to_degrees(),
        last[i_min].cl,
        last[i_min].alpha.to_degrees()
    );
    assert!(rise >= 0.1, "{rise}");
}

/// The joint fit of both NACA 23012A loops (`identify --cases`, docs/fits/multi_naca23012.json)
/// reproduces the per-loop errors its provenance records on each loop (to 1e-9), and on each
/// loop it beats the prediction from the other loop's own fit in normal force (docs/model.md
/// §4: 02010351 0.061 against 0.104, 02010151 0.055 against 0.064).
#[test]
fn joint_naca23012_fit_reproduces_its_per_loop_errors() {
    let (_, joint, prov) = problem_from_provenance("docs/fits/multi_naca23012.json");
    let cases = prov["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 2);
    for (i, (own, other)) in [
        (
            "docs/fits/glasgow_23012_02010351.json",
            "docs/fits/glasgow_23012_02010151.json",
        ),
        (
            "docs/fits/glasgow_23012_02010151.json",
            "docs/fits/glasgow_23012_02010351.json",
        ),
    ]
    .into_iter()
    .enumerate()
    {
        let (problem, _, _) = problem_from_provenance(own);
        let (_, errs) = problem.evaluate(&joint);
        let stored = cases[i]["errors"].as_array().unwrap();
        for ((col, u, d), s) in errs.iter().zip(stored) {
            let e = combined(*u, *d);
            println!("joint fit on {own}: {col} {e:.4}");
            assert_eq!(s["column"].as_str().unwrap(), col);
            assert!(
                (e - s["combined"].as_f64().unwrap()).abs() < 1e-9,
                "{own} {col}"
            );
        }
        let (_, predictor, _) = problem_from_provenance(other);
        let (_, pred) = problem.evaluate(&predictor);
        assert!(
            combined(errs[0].1, errs[0].2) < combined(pred[0].1, pred[0].2),
            "{own}: {errs:?} vs {pred:?}"
        );
    }
}
