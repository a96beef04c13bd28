//! Primary lift and moment stall (airloads-2d.md §5.1–5.2) with the literature default
//! constants: the physical trends of NACA 0012 deep stall (dissertation Fig. 1.5 / 3.1 cases,
//! α = 15 + 10 sin ωt, M = 0.1) and the quasi-static limit.

use rotor_airloads::airfoil::AirfoilTable;
use rotor_airloads::section::oscillating::{run, Motion, Row};
use rotor_airloads::section::{Section, StallParams};

fn section() -> Section {
    let t =
        AirfoilTable::from_str("naca0012.csv", include_str!("../resources/naca0012.csv")).unwrap();
    let mut s = Section::from_table(t, 0.1, 0.25, 8);
    s.stall = Some(StallParams::default());
    s
}

fn last_cycle(k: f64, spc: usize) -> Vec<Row> {
    let m = Motion::pitch(15f64.to_radians(), 10f64.to_radians(), k);
    let rows = run(&section(), &m, 4, spc);
    rows[3 * spc..].to_vec()
}

/// k = 0.001: the loads return to the static table (CL max within 1 %), beyond stall too.
#[test]
fn quasi_static_limit_is_the_table() {
    let rows = last_cycle(0.001, 1440);
    let cl_max = rows.iter().map(|r| r.cl).fold(f64::MIN, f64::max);
    let st_max = rows.iter().map(|r| r.cl_static).fold(f64::MIN, f64::max);
    println!("k = 0.001: CL max {cl_max:.4}, static {st_max:.4}");
    assert!((cl_max / st_max - 1.0).abs() < 0.01);
    // Pointwise: the quasi-static lag of the filters (≈ a/r semichords) times the steepest
    // post-stall slope of the table bounds the difference; 3 % of CL max.
    for r in &rows {
        assert!(
            (r.cl - r.cl_static).abs() < 0.03 * st_max,
            "{} vs {} at {}",
            r.cl,
            r.cl_static,
            r.alpha.to_degrees()
        );
    }
}

/// Lift overshoot and stall delay grow with k (0.02, 0.05, 0.15); moment stall gives a
/// nose-down CM peak well below the static minimum at the higher rates.
#[test]
fn overshoot_and_delay_grow_with_reduced_frequency() {
    let mut prev = (0.0, 0.0);
    for k in [0.02, 0.05, 0.15] {
        let rows = last_cycle(k, 720);
        let (i, cl_max) = rows
            .iter()
            .enumerate()
            .map(|(i, r)| (i, r.cl))
            .fold((0, f64::MIN), |a, b| if b.1 > a.1 { b } else { a });
        let alpha_at_max = rows[i].alpha.to_degrees();
        let cm_min = rows.iter().map(|r| r.cm).fold(f64::MAX, f64::min);
        let st_cm_min = rows.iter().map(|r| r.cm_static).fold(f64::MAX, f64::min);
        println!("k = {k}: CL max {cl_max:.3} at {alpha_at_max:.2} deg, CM min {cm_min:.3} (static {st_cm_min:.3})");
        assert!(cl_max > prev.0 && alpha_at_max > prev.1, "k={k}");
        prev = (cl_max, alpha_at_max);
        if k >= 0.05 {
            assert!(cm_min < st_cm_min - 0.03, "k={k}: {cm_min} vs {st_cm_min}");
        }
    }
}

/// The CL–α loop is traversed clockwise (α to the right, CL up: more lift on the upstroke than
/// on the downstroke), i.e. ∮ CL dα = ∫ (CL_up − CL_down) dα > 0.
#[test]
fn lift_loop_is_clockwise() {
    for k in [0.05, 0.15] {
        let rows = last_cycle(k, 720);
        let mut area = 0.0;
        for w in rows.windows(2) {
            area += 0.5 * (w[0].cl + w[1].cl) * (w[1].alpha - w[0].alpha);
        }
        assert!(area > 0.0, "k={k}: {area}");
    }
}

/// Stall off and stall filters switched off give the same attached-flow loads.
#[test]
fn switches_turn_the_filters_off() {
    let t =
        AirfoilTable::from_str("naca0012.csv", include_str!("../resources/naca0012.csv")).unwrap();
    let mut a = Section::from_table(t, 0.1, 0.25, 8);
    let b_rows = {
        let mut b = a.clone();
        b.stall = Some(StallParams {
            lift_stall: false,
            moment_stall: false,
            ..StallParams::default()
        });
        run(&b, &Motion::pitch(0.2, 0.1, 0.1), 2, 180)
    };
    a.stall = None;
    let a_rows = run(&a, &Motion::pitch(0.2, 0.1, 0.1), 2, 180);
    for (x, y) in a_rows.iter().zip(&b_rows) {
        assert!((x.cl - y.cl).abs() < 1e-12 && (x.cm - y.cm).abs() < 1e-12);
    }
}
