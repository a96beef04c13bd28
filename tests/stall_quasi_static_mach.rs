//! The quasi-static limit of the shipped NACA 0012 set at low and at reference Mach number
//! (docs/model.md §3 "Mach hooks"): the Mach schedule stretches only the stall onset of the
//! events (where the vortex and the pulse start) and slows the filters; it does not stretch
//! the static table, and the vortex and pulse strengths go with the pitch rate. So as k → 0
//! the loads follow the static table — the oracle — at M 0.11 (the bottom of the schedule,
//! filters 1.8 times slower) as at M 0.3 (the schedule off), and the lift breaks where the
//! table's does.

use rotor_airloads::airfoil::AirfoilTable;
use rotor_airloads::section::oscillating::{run, Motion, Row};
use rotor_airloads::section::{Section, StallParams};

fn shipped() -> StallParams {
    serde_json::from_str(include_str!("../resources/naca0012_stall.json")).unwrap()
}

/// The second of two cycles of 15° ± 10° at reduced frequency `k` and Mach number `mach`
/// (the run starts on the static table, so the first cycle is enough to settle).
fn slow_cycle(k: f64, mach: f64) -> Vec<Row> {
    let t =
        AirfoilTable::from_str("naca0012.csv", include_str!("../resources/naca0012.csv")).unwrap();
    let mut s = Section::from_table(t, mach, 0.25, 8);
    s.stall = Some(shipped());
    let spc = 1440;
    let m = Motion::pitch(15f64.to_radians(), 10f64.to_radians(), k);
    run(&s, &m, 2, spc)[spc..].to_vec()
}

/// Largest |C_L − C_L,static| over a cycle.
fn lift_lag(rows: &[Row]) -> f64 {
    rows.iter()
        .map(|r| (r.cl - r.cl_static).abs())
        .fold(0.0, f64::max)
}

/// At k = 0.001 and 0.002, M 0.11 and 0.3:
///
/// - the lift differs from the table by less than its first-order lags times the largest
///   pitch rate kΔα: the primary filter's steady-ramp lag of (a/r) semichords (a_0 f_d/r_0² at
///   small deficiency: 11.4 at M 0.11, 6.2 at M 0.3) on the steepest slope of the deficiency
///   along the cycle, |d(2π f_L α − C_L,static)/dα| from the table rows, plus the shed wake's
///   lag of the circulatory lift, 2π times Theodorsen's low-frequency lag ln(2/k) − γ (7.0
///   semichords at k 0.001; the finite-state wake lags less). The steep part of the table
///   spans about 100 semichords at this rate, ten filter lags, so the steady-ramp lag holds;
///   measured, the difference is 0.95 of the sum at M 0.11 and 0.92 at M 0.3 (the vortex
///   adds at most lev_gain · kΔα = 0.003);
/// - halving k halves that difference (first order in k: the ratio within 2 ± 0.4);
/// - the upstroke lift peak is at the table's (within 0.5°, one table interval): the stall
///   onset stretch of the events does not move the quasi-static stall.
#[test]
fn slow_loops_follow_the_static_table_at_low_and_reference_mach() {
    let p = shipped();
    for mach in [0.11, 0.3] {
        let (_, f_d) = p.mach_factors(mach);
        let lag_semichords = p.a0 * f_d / (p.r0 * p.r0);
        let slow = slow_cycle(0.001, mach);
        let faster = slow_cycle(0.002, mach);
        let steepest = slow
            .windows(2)
            .filter(|w| (w[1].alpha - w[0].alpha).abs() > 1e-9)
            .map(|w| {
                let d_table = (w[1].cl_static - w[0].cl_static) / (w[1].alpha - w[0].alpha);
                (2.0 * std::f64::consts::PI - d_table).abs()
            })
            .fold(0.0, f64::max);
        let (k, rate): (f64, f64) = (0.001, 0.001 * 10f64.to_radians());
        let wake_lag = (2.0 / k).ln() - 0.5772156649;
        let bound = (lag_semichords * steepest + 2.0 * std::f64::consts::PI * wake_lag) * rate;
        let (e1, e2) = (lift_lag(&slow), lift_lag(&faster));
        let upstroke_peak = |rows: &[Row], table: bool| {
            let half = &rows[..rows.len() / 2 + 1];
            let v = |r: &Row| if table { r.cl_static } else { r.cl };
            let i = (0..half.len())
                .max_by(|&a, &b| v(&half[a]).total_cmp(&v(&half[b])))
                .unwrap();
            half[i].alpha.to_degrees()
        };
        let (peak, table_peak) = (upstroke_peak(&slow, false), upstroke_peak(&slow, true));
        println!(
            "M {mach}: lag {lag_semichords:.1} semichords, |dCL - table| {e1:.4} at k 0.001 \
             (bound {bound:.4}), {e2:.4} at k 0.002; upstroke peak {peak:.2}° (table {table_peak:.2}°)"
        );
        assert!(e1 < bound, "M {mach}: {e1} against {bound}");
        assert!((e2 / e1 - 2.0).abs() < 0.4, "M {mach}: {e2} / {e1}");
        assert!(
            (peak - table_peak).abs() < 0.5,
            "M {mach}: {peak} vs {table_peak}"
        );
    }
}
