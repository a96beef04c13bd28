//! The leading-edge vortex (the stall term `lev`) in the rotor: the rotor's stall
//! layer starts it at each section's upward stall crossing with the pitch rate there and adds its
//! lift and moment as the section model does (section::stall `lev_onset`, `lev_advance_exact`,
//! `lev_loads`). Oracles: (1) its strength is proportional to the pitch rate, so in steady hover
//! the rotor with the vortex on equals the rotor with it off, bitwise in the loads; (2) with
//! retreating-side dynamic stall (the dissertation's high-thrust pitch law) it deepens the
//! nose-down moment, and only where sections stalled with a positive pitch rate, with the centre of
//! pressure aft of the quarter chord (ΔC_M = −x_cp ΔC_L with 0 ≤ x_cp ≤ lev_cp); (3) an FMU
//! using the section defaults (`naca0012_stall.json`, vortex on) restores a saved state bitwise.

mod common;
use common::capi::Fmu;
use rotor_airloads::airfoil::AirfoilTable;
use rotor_airloads::fmi2::ffi::fmi2OK;
use rotor_airloads::rotor::inflow::{InflowModel, PetersHe};
use rotor_airloads::rotor::{Rotor, RotorInputs, RotorOutputs, RotorParams};
use rotor_airloads::section::StallParams;
use std::ffi::CString;

fn table() -> AirfoilTable {
    AirfoilTable::from_str("naca0012.csv", include_str!("../resources/naca0012.csv")).unwrap()
}

/// The section defaults identified on McAlister 10022 (leading-edge vortex on).
fn lev_params() -> StallParams {
    let p: StallParams =
        serde_json::from_str(include_str!("../resources/naca0012_stall.json")).unwrap();
    assert!(
        p.lev && p.lev_gain > 0.0,
        "the shipped section defaults have the vortex on"
    );
    p
}

fn rotor(lev: bool) -> Rotor {
    let mut p = RotorParams::nasa_langley(4, 10);
    p.inflow = InflowModel::PetersHe(PetersHe::new(4));
    let mut s = lev_params();
    s.lev = lev;
    p.stall = Some(s);
    Rotor::new(p, table())
}

/// Runs `revs` revolutions at 2° steps and returns (CL, CM) of every section at every step.
fn run(r: &Rotor, inp: &RotorInputs, revs: usize) -> Vec<Vec<(f64, f64)>> {
    let mut ws = r.workspace();
    let mut s = r.initial_state(inp, 0.0, &mut ws);
    let n = 180;
    let h = 2.0 * std::f64::consts::PI / inp.omega / n as f64;
    let mut out = RotorOutputs::default();
    (0..revs * n)
        .map(|_| {
            r.advance(inp, &mut s, h, &mut ws).unwrap();
            r.outputs(inp, &s, &mut ws, &mut out);
            out.sections
                .iter()
                .map(|x| (x.coeffs.cl, x.coeffs.cm))
                .collect()
        })
        .collect()
}

#[test]
fn vortex_is_silent_in_steady_hover() {
    // High collective: inboard sections beyond the static stall angle, quasi-statically.
    let inp = RotorInputs {
        collective: 14f64.to_radians(),
        ..RotorInputs::default()
    };
    let (on, off) = (run(&rotor(true), &inp, 1), run(&rotor(false), &inp, 1));
    for (a, b) in on.iter().flatten().zip(off.iter().flatten()) {
        assert_eq!(a.0.to_bits(), b.0.to_bits());
        assert_eq!(a.1.to_bits(), b.1.to_bits());
    }
}

#[test]
fn vortex_deepens_the_retreating_side_moment_stall() {
    // The dissertation's chapter 6 pitch law at μ 0.15 (tests/rotor_blade_motion.rs).
    let inp = RotorInputs::high_thrust_pitch_law();
    let (on, off) = (run(&rotor(true), &inp, 3), run(&rotor(false), &inp, 3));
    let p = lev_params();
    let (mut cm_on, mut cm_off, mut changed) = (f64::MAX, f64::MAX, 0usize);
    let mut first_checked = false;
    for (step_on, step_off) in on.iter().zip(&off) {
        let mut differs = false;
        for (a, b) in step_on.iter().zip(step_off) {
            cm_on = cm_on.min(a.1);
            cm_off = cm_off.min(b.1);
            let (dl, dm) = (a.0 - b.0, a.1 - b.1);
            if dl.abs() > 1e-12 {
                changed += 1;
                differs = true;
                // At the first sample where the runs differ, everything else (inflow, filters)
                // is still the same, so the difference is one vortex's lift and moment:
                // ΔC_M = −x_cp ΔC_L with 0 ≤ x_cp ≤ lev_cp. (Later the inflow differs too.)
                if !first_checked {
                    let x_cp = -dm / dl;
                    assert!(
                        (-1e-9..=p.lev_cp + 1e-9).contains(&x_cp),
                        "x_cp {x_cp} (dCL {dl}, dCM {dm})"
                    );
                }
            }
        }
        first_checked |= differs;
    }
    println!(
        "CM min with the vortex {cm_on:.4}, without {cm_off:.4}; {changed} section samples changed"
    );
    assert!(changed > 0, "no section stalled with a positive pitch rate");
    assert!(
        cm_on < cm_off - 0.01,
        "the vortex deepens the moment stall: {cm_on} vs {cm_off}"
    );
}

#[test]
fn fmu_with_the_section_defaults_restores_bitwise() {
    let f = Fmu::new("lev");
    assert_eq!(f.setup(None), fmi2OK);
    assert_eq!(f.enter(), fmi2OK);
    let vr = f.vr("stall_params_file");
    let s = CString::new("naca0012_stall.json").unwrap();
    assert_eq!(
        rotor_airloads::fmi2::exports::fmi2SetString(f.c, &vr, 1, &s.as_ptr()),
        fmi2OK,
        "{:?}",
        f.messages()
    );
    for (n, v) in [
        ("V_inf", 28.5),
        ("shaft_angle", (-3f64).to_radians()),
        ("collective", 16.01f64.to_radians()),
        ("cyclic_cos", 1.96f64.to_radians()),
        ("cyclic_sin", (-2.26f64).to_radians()),
    ] {
        assert_eq!(f.set(n, v), fmi2OK);
    }
    assert_eq!(f.exit(), fmi2OK, "{:?}", f.messages());
    let h = 2e-4;
    for k in 0..100 {
        assert_eq!(f.step(k as f64 * h, h), fmi2OK);
    }
    let st = f.get_state();
    let bytes = f.serialize(st);
    let go = |f: &Fmu| {
        for k in 100..200 {
            assert_eq!(f.step(k as f64 * h, h), fmi2OK);
        }
        f.all_reals()
    };
    let first = go(&f);
    assert_eq!(f.set_state(st), fmi2OK);
    let again = go(&f);
    let restored = f.deserialize(&bytes).unwrap();
    assert_eq!(f.set_state(restored), fmi2OK);
    let third = go(&f);
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&first), bits(&again));
    assert_eq!(bits(&first), bits(&third));
    f.free_state(st);
    f.free_state(restored);
}
