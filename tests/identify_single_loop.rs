//! The default single-loop fit (docs/model.md §4, "Single-loop fits that extrapolate"): the
//! shipped NACA 0012 set carried to the loop's table, with only r0, e2 and lev_gain fitted.

use rotor_airloads::airfoil::{AirfoilTable, Curve};
use rotor_airloads::identify::transfer::{reference, SINGLE_LOOP_FREE};
use rotor_airloads::identify::{carry_to_table, get_param, read_loops, Problem, FITTABLE};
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
    let (shipped, table) = reference();
    let zeta = shipped.a0 / (2.0 * shipped.r0);
    let mut truth = shipped.clone();
    truth.r0 = shipped.r0 * 1.25;
    truth.a0 = 2.0 * zeta * truth.r0;
    truth.e2 = shipped.e2 + 0.4;
    truth.lev_gain = shipped.lev_gain * 1.3;
    let motion = Motion::pitch(15f64.to_radians(), 10f64.to_radians(), 0.1);
    let mut sec = Section::from_table(table.clone(), 0.3, 0.25, 8);
    sec.stall = Some(truth.clone());
    let rows = run(&sec, &motion, 4, 240);
    let dir = std::env::temp_dir().join(format!("single_loop_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let f = dir.join("loop.csv");
    let mut text = String::from("alpha_deg,cl,cm\n");
    for r in rows[3 * 240..].iter().step_by(3) {
        text += &format!("{},{},{}\n", r.alpha.to_degrees(), r.cl, r.cm);
    }
    std::fs::write(&f, text).unwrap();
    sec.stall = None;
    let meas = read_loops(&[&f], &["cl".into(), "cm".into()]).unwrap();
    let problem = Problem::single(sec, motion, meas, shipped.clone(), vec![], 3, 240);
    let (fit, carried) = problem
        .fit_single_loop(&shipped, &table, 1.0, &mut |_| {})
        .unwrap();
    std::fs::remove_dir_all(&dir).ok();
    println!("cost {:.2e} after {} evaluations", fit.cost, fit.evaluations);
    assert_eq!(problem.single_loop_names(), SINGLE_LOOP_FREE);
    for n in SINGLE_LOOP_FREE {
        let (_, lo, hi) = FITTABLE.iter().find(|f| f.0 == *n).unwrap();
        let (got, want) = (get_param(&fit.params, n), get_param(&truth, n));
        println!("{n}: fitted {got:.5}, truth {want:.5}, start {:.5}", get_param(&shipped, n));
        assert!((got - want).abs() < 0.01 * (hi - lo), "{n}: {got} vs {want}");
    }
    assert!((fit.params.a0 - 2.0 * zeta * fit.params.r0).abs() < 1e-12);
    for (n, _, _) in FITTABLE {
        if SINGLE_LOOP_FREE.contains(n) || *n == "a0" {
            continue;
        }
        assert_eq!(
            get_param(&fit.params, n).to_bits(),
            get_param(&carried, n).to_bits(),
            "{n} moved"
        );
        assert_eq!(
            get_param(&carried, n).to_bits(),
            get_param(&shipped, n).to_bits(),
            "{n} carried to its own table"
        );
    }
}
