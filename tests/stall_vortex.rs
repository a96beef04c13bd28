//! The leading-edge-vortex pulse of the stall layer (docs/model.md §3, a reconstruction): off
//! by default (parameter files without it keep their meaning), a vortex lift Γ_v that
//! acts at a centre of pressure travelling aft (ΔC_M = −x_cp ΔC_L, x_cp ∈ [0, lev_cp]), that
//! grows with the pitch rate at the stall crossing and vanishes in the quasi-static limit.

use rotor_airloads::airfoil::AirfoilTable;
use rotor_airloads::section::oscillating::{run, Motion, Row};
use rotor_airloads::section::{Section, StallParams};

/// The primary constants of the shipped file, vortex and secondary pulse off.
fn shipped() -> StallParams {
    let p: StallParams =
        serde_json::from_str(include_str!("../resources/naca0012_stall.json")).unwrap();
    StallParams {
        lev: false,
        pulse_gain: 0.0,
        pulse_height: 0.0,
        ..p
    }
}

fn rows(p: StallParams, k: f64, spc: usize) -> Vec<Row> {
    let t =
        AirfoilTable::from_str("naca0012.csv", include_str!("../resources/naca0012.csv")).unwrap();
    let mut s = Section::from_table(t, 0.3, 0.25, 8);
    s.stall = Some(p);
    let m = Motion::pitch(12f64.to_radians(), 9.9f64.to_radians(), k);
    let r = run(&s, &m, 4, spc);
    r[3 * spc..].to_vec()
}

fn with_vortex(gain: f64) -> StallParams {
    StallParams {
        lev: true,
        lev_gain: gain,
        lev_delay: 2.0,
        lev_length: 8.0,
        lev_omega: 1.0,
        lev_cp: 0.4,
        ..shipped()
    }
}

/// A parameter file without the vortex fields reads with the vortex off, and with the switch
/// off the vortex constants change nothing (bitwise).
#[test]
fn off_by_default_and_behind_its_switch() {
    // The rotor default predates the vortex: no vortex fields in the file.
    let legacy = include_str!("../resources/naca0012_rotor_stall.json");
    assert!(!legacy.contains("lev"));
    let old: StallParams = serde_json::from_str(legacy).unwrap();
    assert!(!old.lev && old.lev_gain == 0.0);
    let old = shipped();
    let base = rows(old.clone(), 0.098, 360);
    let switched_off = rows(
        StallParams {
            lev: false,
            ..with_vortex(30.0)
        },
        0.098,
        360,
    );
    assert_eq!(base, switched_off);
}

/// The vortex changes nothing but adds a lift Γ_v acting at x_cp aft of the quarter chord:
/// at every instant ΔC_M = −x_cp ΔC_L with 0 ≤ x_cp ≤ lev_cp (the C_P,v travel), reaching
/// lev_cp once the vortex has passed; the lift gain is positive (a vortex lift overshoot).
#[test]
fn vortex_moment_is_its_lift_at_the_travelling_centre_of_pressure() {
    let base = rows(shipped(), 0.098, 720);
    let p = with_vortex(30.0);
    let lev = rows(p.clone(), 0.098, 720);
    let mut max_gain: f64 = 0.0;
    let mut cp_at_max_moment = 0.0;
    let mut max_dm: f64 = 0.0;
    for (a, b) in base.iter().zip(&lev) {
        let dl = b.cl - a.cl;
        let dm = b.cm - a.cm;
        max_gain = max_gain.max(dl);
        // |ΔC_M| ≤ lev_cp |ΔC_L| always, of opposite sign (a lift aft of c/4 is nose-down).
        assert!(dm.abs() <= p.lev_cp * dl.abs() + 1e-12, "{dm} {dl}");
        if dl.abs() > 1e-6 {
            let x_cp = -dm / dl;
            assert!(x_cp >= -1e-9, "x_cp {x_cp} at {}", a.alpha.to_degrees());
            if dm.abs() > max_dm {
                max_dm = dm.abs();
                cp_at_max_moment = x_cp;
            }
        }
    }
    println!(
        "vortex lift gain max {max_gain:.3}, moment max {max_dm:.3} at x_cp {cp_at_max_moment:.3}"
    );
    // q* ≈ A1 k cos(ωt) at the crossing ≈ 0.0167: F_v = 30 q* ≈ 0.5; the filter (ζ 0.7) reaches
    // most of it within the 8-semichord window.
    assert!(max_gain > 0.25 && max_gain < 0.6, "{max_gain}");
    assert!(max_dm > 0.5 * p.lev_cp * max_gain * 0.5, "{max_dm}");
}

/// The vortex strength follows the pitch rate at the crossing, F_v = lev_gain q*: the largest
/// load change it makes is proportional to k (q* ≈ A1 k at the crossing near the mean angle),
/// so it vanishes in the quasi-static limit (k = 0.002: F_v ≈ 30 · 0.173 · 0.002 = 0.010).
/// Checked with the forcing at full strength from the crossing on (`lev_onset_deg` 0), where
/// the law is exact; gathered over the shipped 0.25° of excess it vanishes faster still at low
/// k (the excess grows by 0.25° in about 12 semichords at k 0.002, longer than the vortex's
/// 10-semichord window, so only part of F_v is gathered: measured 0.0061 against 0.0105).
#[test]
fn vortex_grows_with_pitch_rate_and_vanishes_quasi_statically() {
    let dip_with = |onset_deg: f64, k: f64, spc: usize| {
        let a = rows(shipped(), k, spc);
        let vortex = StallParams {
            lev_onset_deg: onset_deg,
            ..with_vortex(30.0)
        };
        let b = rows(vortex, k, spc);
        a.iter()
            .zip(&b)
            .map(|(x, y)| (y.cm - x.cm).abs().max((y.cl - x.cl).abs()))
            .fold(0.0f64, f64::max)
    };
    let dip = |k: f64, spc: usize| dip_with(0.0, k, spc);
    let slow = dip(0.002, 1440);
    let mid = dip(0.05, 720);
    let fast = dip(0.1, 720);
    let slow_gathered = dip_with(0.25, 0.002, 1440);
    println!(
        "largest vortex load change: k 0.002 {slow:.4} (gathered {slow_gathered:.4}), \
         0.05 {mid:.4}, 0.1 {fast:.4}"
    );
    assert!(slow_gathered < slow, "{slow_gathered} vs {slow}");
    // Proportional to k within 15 % (the window is the same number of semichords at every k,
    // so the filter reaches the same share of F_v).
    for (k, v) in [(0.002, slow), (0.05, mid)] {
        let want = fast * k / 0.1;
        assert!((v / want - 1.0).abs() < 0.15, "k {k}: {v} vs {want}");
    }
}
