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

fn shipped() -> StallParams {
    serde_json::from_str(include_str!("../resources/naca0012_stall.json")).unwrap()
}

fn run_with(p: StallParams, m: &Motion, spc: usize) -> Vec<Row> {
    let t =
        AirfoilTable::from_str("naca0012.csv", include_str!("../resources/naca0012.csv")).unwrap();
    let mut s = Section::from_table(t, 0.3, 0.25, 8);
    s.stall = Some(p);
    run(&s, m, 3, spc)
}

/// The secondary pulse fires at a high pitch rate (α' at the stall crossing ≈ 0.026 > q_crit)
/// and changes the loads; below the critical rate (α' ≤ 0.0017) it never fires and the loads
/// are bitwise those without the pulse.
#[test]
fn secondary_peak_only_above_the_critical_rate() {
    let mut with = shipped();
    with.pulse_height = -0.4;
    with.q_crit = 0.01;
    let mut without = with.clone();
    without.secondary_stall = false;
    let fast = Motion::pitch(15f64.to_radians(), 10f64.to_radians(), 0.15);
    let a = run_with(with.clone(), &fast, 360);
    let b = run_with(without.clone(), &fast, 360);
    let gain = a
        .iter()
        .zip(&b)
        .map(|(x, y)| x.cl - y.cl)
        .fold(f64::MIN, f64::max);
    println!("secondary pulse, k = 0.15: largest lift gain {gain:.3}");
    assert!(gain > 0.1, "{gain}");
    let slow = Motion::pitch(15f64.to_radians(), 10f64.to_radians(), 0.01);
    let a = run_with(with, &slow, 360);
    let b = run_with(without, &slow, 360);
    assert!(a
        .iter()
        .zip(&b)
        .all(|(x, y)| x.cl.to_bits() == y.cl.to_bits()));
}

/// The hysteresis shift acts only below the upper critical rate, and only on the downstroke.
#[test]
fn hysteresis_only_below_the_upper_critical_rate() {
    let mut with = shipped();
    with.hysteresis_deg = 2.0;
    with.q_low = 0.002;
    with.q_up = 0.01;
    let mut without = with.clone();
    without.hysteresis = false;
    // Fast: q* ≈ 0.026 > q_up: no effect at all.
    let fast = Motion::pitch(15f64.to_radians(), 10f64.to_radians(), 0.15);
    let a = run_with(with.clone(), &fast, 360);
    let b = run_with(without.clone(), &fast, 360);
    assert!(a
        .iter()
        .zip(&b)
        .all(|(x, y)| x.cl.to_bits() == y.cl.to_bits()));
    // Slow: q* ≈ 0.0009 < q_low: full shift on the downstroke, lower lift during reattachment.
    let slow = Motion::pitch(15f64.to_radians(), 10f64.to_radians(), 0.005);
    let a = run_with(with, &slow, 720);
    let b = run_with(without, &slow, 720);
    let last = 2 * 720;
    let mut max_down: f64 = 0.0;
    for i in last..a.len() {
        let rising = a[i].alpha >= a[i - 1].alpha;
        let d = a[i].cl - b[i].cl;
        if rising && a[i].alpha < 12f64.to_radians() {
            // Upstroke below stall: identical.
            assert!(
                d.abs() < 1e-9,
                "upstroke differs at {}",
                a[i].alpha.to_degrees()
            );
        }
        if !rising {
            max_down = max_down.max(-d);
        }
    }
    println!("static hysteresis, k = 0.005: largest downstroke lift reduction {max_down:.3}");
    assert!(max_down > 0.05);
}

/// Λ = 30°: the attached lift slope referred to the total velocity falls by cos Λ, and dynamic
/// stall is delayed (in the normal plane the reduced frequency is k/cos Λ).
#[test]
fn sweep_lowers_the_slope_and_delays_stall() {
    let t =
        AirfoilTable::from_str("naca0012.csv", include_str!("../resources/naca0012.csv")).unwrap();
    let lam = 30f64.to_radians();
    let mut s = Section::from_table(t, 0.3, 0.25, 8);
    s.stall = Some(shipped());
    // Slope: 2 ± 1° at k = 0.005, linear range.
    let mut m = Motion::pitch(2f64.to_radians(), 1f64.to_radians(), 0.005);
    let r0 = run(&s, &m, 2, 360);
    m.sweep = lam;
    let r1 = run(&s, &m, 2, 360);
    let slope = |r: &[Row]| {
        let (a, b) = (&r[360 + 90], &r[360 + 270]);
        (a.cl - b.cl) / (a.alpha - b.alpha)
    };
    let ratio = slope(&r1) / slope(&r0);
    println!(
        "sweep 30 deg: lift-slope ratio {ratio:.4} (cos = {:.4})",
        lam.cos()
    );
    assert!((ratio - lam.cos()).abs() < 0.01 * lam.cos());
    // Stall delay: the normal-plane angle at the lift peak is higher with sweep.
    let mut m = Motion::pitch(15f64.to_radians(), 10f64.to_radians(), 0.05);
    let peak = |r: &[Row], sweep: f64| {
        let i = (720..r.len())
            .max_by(|&i, &j| r[i].cl.total_cmp(&r[j].cl))
            .unwrap();
        rotor_airloads::section::sweep::normal_plane_angle(r[i].alpha, 0.0, 0.0, sweep.cos())
            .0
            .to_degrees()
    };
    let p0 = peak(&run(&s, &m, 3, 360), 0.0);
    m.sweep = lam;
    let p1 = peak(&run(&s, &m, 3, 360), lam);
    println!("sweep 30 deg: normal-plane angle of the lift peak {p1:.2} deg (unswept {p0:.2} deg)");
    assert!(p1 > p0 + 0.5);
}

/// Stable and finite for α over ±180°, for reverse flow, and for U passing close to zero.
#[test]
fn stable_over_the_whole_circle_reverse_flow_and_low_speed() {
    let t =
        AirfoilTable::from_str("naca0012.csv", include_str!("../resources/naca0012.csv")).unwrap();
    let mut s = Section::from_table(t, 0.3, 0.25, 8);
    s.stall = Some(shipped());
    let mut cases = vec![
        Motion::pitch(0.0, 179f64.to_radians(), 0.02),
        Motion::pitch(180f64.to_radians(), 10f64.to_radians(), 0.05),
    ];
    let mut low = Motion::pitch(10f64.to_radians(), 5f64.to_radians(), 0.1);
    low.u_amp = 0.999;
    cases.push(low);
    for m in cases {
        let rows = run(&s, &m, 2, 360);
        assert!(
            rows.iter()
                .all(|r| r.cl.is_finite() && r.cm.is_finite() && r.cd.is_finite()),
            "{m:?}"
        );
        // The lift on the reference dynamic pressure (CL·u²) stays physical; CL itself, on the
        // local dynamic pressure, is only bounded (low-speed blend) as U passes through zero.
        let worst = rows
            .iter()
            .map(|r| (r.cl * r.u_ratio * r.u_ratio).abs())
            .fold(0.0, f64::max);
        println!(
            "{:?}: max |CL u^2| = {worst:.3}",
            (m.alpha_mean.to_degrees(), m.alpha_amp.to_degrees(), m.u_amp)
        );
        assert!(worst < 5.0, "{m:?}: {worst}");
    }
}
