//! The default single-loop fit (docs/model.md §4, "Single-loop fits that extrapolate"): the
//! shipped NACA 0012 set carried to the loop's table, with only r0, e2 and lev_gain fitted, and
//! half-way down the set's Mach schedule and below (M ≤ 0.2) the stall onset (k_mach_stall) where
//! the loop needs it.

use rotor_airloads::airfoil::{AirfoilTable, Curve};
use rotor_airloads::identify::transfer::{reference, SINGLE_LOOP_FREE, SINGLE_LOOP_ONSET};
use rotor_airloads::identify::{carry_to_table, get_param, read_loops, Fit, Problem, FITTABLE};
use rotor_airloads::section::oscillating::{run, Motion};
use rotor_airloads::section::{Section, StallParams};

/// The shipped table with every lift coefficient multiplied by `c` (slope and CL_max alike).
fn scaled_table(c: f64) -> AirfoilTable {
    let (_, t) = reference();
    let rows = t
        .tables
        .iter()
        .map(|m| {
            let cl = Curve::new(
                m.cl.alphas().to_vec(),
                m.cl.values().iter().map(|v| c * v).collect(),
            );
            (m.mach, cl, m.cd.clone(), m.cm.clone())
        })
        .collect();
    AirfoilTable::from_curves("scaled", rows)
}

/// CL with the stall layer minus CL of the attached model, over the last of 4 cycles.
fn stall_lift(table: AirfoilTable, p: &StallParams, motion: &Motion) -> Vec<f64> {
    let mut s = Section::from_table(table, 0.3, 0.25, 8);
    let attached = run(&s, motion, 4, 240);
    s.stall = Some(p.clone());
    let stalled = run(&s, motion, 4, 240);
    stalled[3 * 240..]
        .iter()
        .zip(&attached[3 * 240..])
        .map(|(a, b)| a.cl - b.cl)
        .collect()
}

/// B-L similarity, the rule of `carry_to_table`: on an airfoil whose lift is c times the
/// reference's at every angle, the carried set's stall lift (the losses of the filters and
/// the pulse, the vortex lift) is c times the reference set's on the reference table. The
/// carried Δ_L² terms keep the filter rates equal at the same relative deficiency and the
/// gains scale with the lift slope, so the identity holds up to rounding (1e-9 of the
/// stall lift, which reaches 0.5 on this deep-stall loop); with the uncarried set it fails by
/// far more (checked: the scaled deficiency changes the rates).
#[test]
fn carried_set_scales_the_stall_lift_with_the_table() {
    let (shipped, t) = reference();
    let motion = Motion::pitch(15f64.to_radians(), 10f64.to_radians(), 0.1);
    let c = 1.3;
    let scaled = scaled_table(c);
    let carried = carry_to_table(&shipped, &t.derived(0.3), &scaled.derived(0.3));
    assert!((carried.e2 - shipped.e2 / (c * c)).abs() < 1e-12);
    assert!((carried.lev_gain - shipped.lev_gain * c).abs() < 1e-9);
    let base = stall_lift(t, &shipped, &motion);
    let peak = base.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    assert!(peak > 0.3, "a loop in deep stall: {peak}");
    let with_carried = stall_lift(scaled_table(c), &carried, &motion);
    let uncarried = stall_lift(scaled_table(c), &shipped, &motion);
    let dev = |v: &[f64]| {
        v.iter()
            .zip(&base)
            .fold(0.0f64, |a, (x, b)| a.max((x - c * b).abs()))
    };
    println!(
        "stall lift peak {peak:.4}; carried set off c×reference by {:.2e}, uncarried by {:.2e}",
        dev(&with_carried),
        dev(&uncarried)
    );
    assert!(dev(&with_carried) < 1e-9 * peak, "{}", dev(&with_carried));
    assert!(dev(&uncarried) > 1e-3 * peak, "{}", dev(&uncarried));
}

/// A loop made by the model with the shipped set but r0, e2 and lev_gain moved (a0 at the
/// shipped damping ratio) is fitted by the default single-loop fit from the shipped set: the
/// three are recovered (to 1 % of their bounds' ranges: the loop is exact, the optimiser's
/// tolerance leaves less), and every other constant is bit for bit the shipped set's carried
/// value (on its own table at M 0.3 the carry changes nothing) — the fit does not move what
/// one loop cannot determine.
#[test]
fn single_loop_default_recovers_its_constants_and_keeps_the_rest() {
    let (shipped, _) = reference();
    let zeta = shipped.a0 / (2.0 * shipped.r0);
    let mut truth = shipped.clone();
    truth.r0 = shipped.r0 * 1.25;
    truth.a0 = 2.0 * zeta * truth.r0;
    truth.e2 = shipped.e2 + 0.4;
    truth.lev_gain = shipped.lev_gain * 1.3;
    let (problem, fit, carried, fitted) = fit_synthetic(&truth, 0.3, "ref", 1.0);
    assert_eq!(problem.single_loop_names(), SINGLE_LOOP_FREE);
    // At the reference Mach number the Mach schedule does not act: no onset stage.
    assert_eq!(fitted, SINGLE_LOOP_FREE);
    assert_recovered(&fit.params, &truth, SINGLE_LOOP_FREE);
    assert!((fit.params.a0 - 2.0 * zeta * fit.params.r0).abs() < 1e-12);
    assert_unfitted_kept(&fit.params, &carried, SINGLE_LOOP_FREE);
    for n in unfitted(SINGLE_LOOP_FREE) {
        assert_eq!(
            get_param(&carried, n).to_bits(),
            get_param(&shipped, n).to_bits(),
            "{n} carried to its own table"
        );
    }
}

/// The fittable constants a fit of `free` does not fit (a0 follows r0 and is checked apart):
/// the ones that must keep the carried value's bits.
fn unfitted<'a>(free: &'a [&str]) -> impl Iterator<Item = &'static str> + 'a {
    FITTABLE
        .iter()
        .map(|f| f.0)
        .filter(move |n| !free.contains(n) && *n != "a0")
}

/// The default single-loop fit, from the shipped set, of the loop [`synthetic_loop`] makes with
/// `truth` at Mach number `mach`: the problem, the fit, the carried start set and the names
/// fitted.
fn fit_synthetic(
    truth: &StallParams,
    mach: f64,
    tag: &str,
    effort: f64,
) -> (Problem, Fit, StallParams, Vec<String>) {
    let (shipped, table) = reference();
    let problem = synthetic_loop(truth, mach, tag);
    let (fit, carried, fitted) = problem
        .fit_single_loop(&shipped, &table, effort, &mut |_| {})
        .unwrap();
    println!(
        "cost {:.2e} after {} evaluations",
        fit.cost, fit.evaluations
    );
    (problem, fit, carried, fitted)
}

/// Every name in `free` fitted to within 1 % of its bounds' range of `truth` (the loops are
/// exact, the optimiser's tolerance leaves less).
fn assert_recovered(fitted: &StallParams, truth: &StallParams, free: &[&str]) {
    for n in free {
        let (_, lo, hi) = FITTABLE.iter().find(|f| f.0 == *n).unwrap();
        let (got, want) = (get_param(fitted, n), get_param(truth, n));
        println!("{n}: fitted {got:.5}, truth {want:.5}");
        assert!(
            (got - want).abs() < 0.01 * (hi - lo),
            "{n}: {got} vs {want}"
        );
    }
}

/// Every constant a fit of `free` does not fit keeps the carried start's bits.
fn assert_unfitted_kept(fitted: &StallParams, carried: &StallParams, free: &[&str]) {
    for n in unfitted(free) {
        assert_eq!(
            get_param(fitted, n).to_bits(),
            get_param(carried, n).to_bits(),
            "{n} moved"
        );
    }
}

/// The single-loop problem of a loop made by the model with `truth` on the shipped table at
/// Mach number `mach` (15° ± 10°, k 0.1), and the shipped set (the reference) as its start.
fn synthetic_loop(truth: &StallParams, mach: f64, tag: &str) -> Problem {
    let (shipped, table) = reference();
    let motion = Motion::pitch(15f64.to_radians(), 10f64.to_radians(), 0.1);
    let mut sec = Section::from_table(table, mach, 0.25, 8);
    sec.stall = Some(truth.clone());
    let rows = run(&sec, &motion, 4, 240);
    let dir = std::env::temp_dir().join(format!("single_loop_{tag}_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let f = dir.join("loop.csv");
    let mut text = String::from("alpha_deg,cl,cm\n");
    for r in rows[3 * 240..].iter().step_by(3) {
        text += &format!("{},{},{}\n", r.alpha.to_degrees(), r.cl, r.cm);
    }
    std::fs::write(&f, text).unwrap();
    sec.stall = None;
    let meas = read_loops(&[&f], &["cl".into(), "cm".into()]).unwrap();
    std::fs::remove_dir_all(&dir).ok();
    Problem::single(sec, motion, meas, shipped, vec![], 3, 240)
}

/// Well below the reference Mach number the onset stage fits the stall onset: a loop made by the
/// model at M 0.15 with the shipped set but the onset stretch k_mach_stall at 0.4 of its
/// value (the vortex and the pulse start at 16.1° instead of 20.8° on the NACA 0012 table; the
/// loop, 15° ± 10°, reaches both) is fitted with k_mach_stall among the fitted names and
/// recovered to 1 % of its bounds' range (the loop is exact; the crossing is located to the
/// step, so the cost is flat only below that), with r0, e2 and lev_gain at the shipped values
/// (to 1 % likewise) and every other constant bit for bit the carried one.
#[test]
fn onset_stage_recovers_the_stall_onset_below_the_reference_mach() {
    let (shipped, _) = reference();
    let mut truth = shipped.clone();
    truth.k_mach_stall = 0.4 * shipped.k_mach_stall;
    let (_, fit, carried, fitted) = fit_synthetic(&truth, 0.15, "onset", 1.0);
    let mut want: Vec<&str> = SINGLE_LOOP_FREE.to_vec();
    want.push(SINGLE_LOOP_ONSET);
    assert_eq!(fitted, want);
    assert_recovered(&fit.params, &truth, &want);
    assert_unfitted_kept(&fit.params, &carried, &want);
}

/// Less than half-way down the Mach schedule (M 0.25 > 0.2) the onset stage does not run, even
/// for a loop whose onset differs from the carried one (k_mach_stall at 0.4 of the shipped
/// value, the onset 14.0° instead of 15.6° there): the fit frees r0, e2 and lev_gain only, and
/// k_mach_stall keeps its bits.
#[test]
fn no_onset_stage_near_the_reference_mach() {
    let (shipped, _) = reference();
    let mut truth = shipped.clone();
    truth.k_mach_stall = 0.4 * shipped.k_mach_stall;
    let (_, fit, _, fitted) = fit_synthetic(&truth, 0.25, "near_ref", 0.5);
    assert_eq!(fitted, SINGLE_LOOP_FREE);
    assert_eq!(
        fit.params.k_mach_stall.to_bits(),
        shipped.k_mach_stall.to_bits()
    );
}

fn root() -> std::path::PathBuf {
    std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The contract flags of one NACA 23012A loop (as in tools/fit_all.sh).
fn naca23012_flags(case: &str) -> Vec<String> {
    let (a0, a1, k, m) = match case {
        "02010351" => ("10.26", "10.17", "0.174", "0.117"),
        _ => ("10.37", "5.96", "0.125", "0.116"),
    };
    let d = root().join("data/glasgow-naca23012");
    [
        "--airfoil".to_string(),
        root()
            .join("tools/data/naca23012_glasgow_ramp.csv")
            .display()
            .to_string(),
        "--loop".into(),
        d.join(format!("{case}_cn.csv")).display().to_string(),
        "--loop".into(),
        d.join(format!("{case}_cm.csv")).display().to_string(),
        "--column".into(),
        "CN".into(),
        "--column".into(),
        "CM".into(),
        "--alpha-mean-deg".into(),
        a0.into(),
        "--alpha-amp-deg".into(),
        a1.into(),
        "--k".into(),
        k.into(),
        "--mach".into(),
        m.into(),
    ]
    .to_vec()
}

/// The combined errors `identify --evaluate-only` prints for `params` on a loop.
fn predicted(case: &str, params: &std::path::Path) -> Vec<f64> {
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_identify"))
        .args(naca23012_flags(case))
        .arg("--start")
        .arg(params)
        .arg("--evaluate-only")
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8_lossy(&o.stdout)
        .lines()
        .filter(|l| l.contains("combined"))
        .map(|l| l.rsplit(' ').next().unwrap().parse().unwrap())
        .collect()
}

/// The contract command without `--fit` on one NACA 23012A loop (half the default effort,
/// 3 × 240): the written set and the names its provenance records as fitted.
fn contract_single_loop_fit(label: &str) -> (StallParams, Vec<String>) {
    let dir = std::env::temp_dir().join(format!("single_loop_cli_{label}_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("p.json");
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_identify"))
        .args(naca23012_flags(label))
        .args([
            "--cycles",
            "3",
            "--steps-per-cycle",
            "240",
            "--effort",
            "0.5",
        ])
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let p: StallParams = serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    std::fs::remove_dir_all(&dir).ok();
    let fitted = p.provenance.as_ref().unwrap()["fitted"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap().to_string())
        .collect();
    (p, fitted)
}

/// The contract command without --fit on one loop is the single-loop default: the written set
/// records r0, e2 and lev_gain as fitted, and every other constant is the shipped set's
/// carried to the loop's table (the NACA 23012A ramp table: CL_max 1.312 against 1.28, lift
/// slope 7.11 against 6.30 per rad), i.e. the constants it does not fit are not moved.
#[test]
fn contract_command_on_one_loop_is_the_single_loop_default() {
    let (p, fitted) = contract_single_loop_fit("02010151");
    let fitted: Vec<&str> = fitted.iter().map(String::as_str).collect();
    assert_eq!(fitted, SINGLE_LOOP_FREE);
    let (shipped, t) = reference();
    let ramp =
        AirfoilTable::from_file(&root().join("tools/data/naca23012_glasgow_ramp.csv")).unwrap();
    let carried = carry_to_table(&shipped, &t.derived(0.3), &ramp.derived(0.116));
    assert!(carried.r2 < shipped.r2 && carried.lev_gain > shipped.lev_gain);
    for n in unfitted(SINGLE_LOOP_FREE) {
        assert_eq!(
            get_param(&p, n).to_bits(),
            get_param(&carried, n).to_bits(),
            "{n}"
        );
    }
    let zeta = shipped.a0 / (2.0 * shipped.r0);
    assert!((p.a0 - 2.0 * zeta * p.r0).abs() < 1e-12);
}

/// The contract command on the deep-stall NACA 23012A loop 02010351 keeps the onset stage: the
/// carried onset (22.7° at M 0.117) lies above the loop's largest angle (20.4°), so the carried
/// model has no moment stall where the loop has CM −0.33; the stage lowers the onset
/// (k_mach_stall below the carried 3.98) and the in-sample errors (CN 0.107 and CM 0.166
/// without it, tools/fit_all.sh; 0.071 / 0.084 with it at the default effort — here at half
/// the effort and 3 × 240, bounds 0.08 / 0.10). On the light-stall loop the stage is dropped
/// (`contract_command_on_one_loop_is_the_single_loop_default`).
#[test]
fn contract_command_fits_the_onset_of_the_deep_stall_loop() {
    let (p, fitted) = contract_single_loop_fit("02010351");
    let fitted: Vec<&str> = fitted.iter().map(String::as_str).collect();
    let mut want: Vec<&str> = SINGLE_LOOP_FREE.to_vec();
    want.push(SINGLE_LOOP_ONSET);
    assert_eq!(fitted, want);
    let (shipped, _) = reference();
    assert!(p.k_mach_stall < shipped.k_mach_stall, "{}", p.k_mach_stall);
    let errors: Vec<f64> = p.provenance.as_ref().unwrap()["cases"][0]["errors"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| e["combined"].as_f64().unwrap())
        .collect();
    println!(
        "k_mach_stall {:.3}; CN {:.4}, CM {:.4}",
        p.k_mach_stall, errors[0], errors[1]
    );
    assert!(errors[0] < 0.08 && errors[1] < 0.10, "{errors:?}");
}

/// The stored default single-loop fits of the NACA 23012A pair (tools/fit_all.sh) predict the
/// sibling loop as docs/model.md §4 reports: 02010151 from the 02010351 fit better than the
/// whole-model fit's 0.064 (CN) and 0.346 (CM) — the target —, and 02010351 from the
/// 02010151 fit better than its 0.217 on CM; on CN (0.133 against the whole model's 0.104, the
/// target this rule misses) no worse than 0.14, so that a regression shows.
#[test]
fn stored_single_loop_fits_predict_the_naca23012_siblings() {
    let fits = root().join("docs/fits");
    let light = predicted(
        "02010151",
        &fits.join("glasgow_23012_02010351_single_loop.json"),
    );
    let deep = predicted(
        "02010351",
        &fits.join("glasgow_23012_02010151_single_loop.json"),
    );
    println!("02010151 from 02010351: {light:?}; 02010351 from 02010151: {deep:?}");
    assert!(light[0] < 0.064 && light[1] < 0.346, "{light:?}");
    assert!(deep[1] < 0.217 && deep[0] < 0.14, "{deep:?}");
}

/// The single-loop flags reject what they cannot mean, with a message naming the flag:
/// `--reference-airfoil` outside the single-loop default (here with `--fit`) and a table file
/// that does not exist.
#[test]
fn single_loop_flags_reject_bad_input() {
    let run = |extra: &[&str]| {
        let o = std::process::Command::new(env!("CARGO_BIN_EXE_identify"))
            .args(naca23012_flags("02010151"))
            .args(extra)
            .args(["--out", "/nonexistent/never_written.json"])
            .output()
            .unwrap();
        assert!(!o.status.success(), "{extra:?} succeeded");
        String::from_utf8_lossy(&o.stderr).to_string()
    };
    let table = root().join("resources/naca0012.csv").display().to_string();
    let e = run(&["--reference-airfoil", &table, "--fit", "r0"]);
    assert!(
        e.contains("--reference-airfoil is for the default single-loop fit"),
        "{e}"
    );
    let e = run(&["--reference-airfoil", "/nonexistent/table.csv"]);
    assert!(
        e.contains("--reference-airfoil /nonexistent/table.csv"),
        "{e}"
    );
}
