//! Blade motion in the rotor: the optional hinged flap against classical flapping theory, the
//! structural inputs (elastic twist, section velocities) against the same motion entered as rigid
//! motion, and the dissertation's high-thrust pitch law with secondary-stall events.
//! Run with `--nocapture` for the measured numbers.

mod common;

use common::capi::Fmu;
use rotor_airloads::airfoil::AirfoilTable;
use rotor_airloads::fmi2::ffi::{fmi2OK, fmi2Warning};
use rotor_airloads::rotor::inflow::{InflowModel, PetersHe, UniformInflow};
use rotor_airloads::rotor::{
    ElasticInputs, FlapParams, NasaLangleyTest, Rotor, RotorInputs, RotorOutputs, RotorParams,
    RotorState,
};
use std::f64::consts::PI;

fn table() -> AirfoilTable {
    AirfoilTable::from_str("naca0012.csv", include_str!("../resources/naca0012.csv")).unwrap()
}

fn stall_params() -> rotor_airloads::section::StallParams {
    serde_json::from_str(include_str!("../resources/naca0012_stall.json")).unwrap()
}

const INERTIA: f64 = 0.0318; // Lock number ≈ 8 on the default rotor

/// β of every blade, sampled `n` times over one revolution after `settle` revolutions, and the
/// revolution-averaged C_T.
fn flap_history(
    r: &Rotor,
    inp: &RotorInputs,
    settle: usize,
    n: usize,
) -> (Vec<(f64, Vec<f64>)>, f64) {
    let mut ws = r.workspace();
    let mut s = r.initial_state(inp, 0.0, &mut ws);
    let rev = 2.0 * PI / inp.omega;
    let mut out = RotorOutputs::default();
    for _ in 0..settle * n {
        r.advance(inp, &mut s, rev / n as f64, &mut ws).unwrap();
    }
    let mut hist = Vec::new();
    let mut ct = 0.0;
    for _ in 0..n {
        r.advance(inp, &mut s, rev / n as f64, &mut ws).unwrap();
        r.outputs(inp, &s, &mut ws, &mut out);
        hist.push((out.azimuth, out.flap.clone()));
        ct += out.ct / n as f64;
    }
    (hist, ct)
}

/// First-harmonic Fourier coefficients (β_0, β_1c, β_1s) of blade 1 over one revolution.
fn harmonics(hist: &[(f64, Vec<f64>)]) -> (f64, f64, f64) {
    let n = hist.len() as f64;
    let (mut b0, mut bc, mut bs) = (0.0, 0.0, 0.0);
    for (psi, beta) in hist {
        b0 += beta[0] / n;
        bc += 2.0 * beta[0] * psi.cos() / n;
        bs += 2.0 * beta[0] * psi.sin() / n;
    }
    (b0, bc, bs)
}

/// Hover, articulated blade (ν_β = 1): cyclic pitch and flapping are equivalent — the blade
/// flaps until every section sees the angle it would see without cyclic, so
/// β_1c = −θ_1s and β_1s = θ_1c (tip-path plane tilted by the cyclic, the classical result of
/// flapping theory for any Lock number), the thrust is that of the rotor without cyclic and the
/// lift carries no 1/rev moment. Exact in the small-angle theory; the inflow angle
/// atan(λ/r̄ + β*) is not linear in β* and the section speed changes at second order, which
/// leaves ~1 % on the loaded outboard sections: 2 % asserted on the harmonics, 0.5 % on C_T.
/// Quasi-steady sections without stall (the pitch-rate terms of the attached-flow theory see
/// θ̇ but not the flap, which enters as a plunge — not part of this classical result).
#[test]
fn hinged_flap_cancels_cyclic_in_hover() {
    let mut p = RotorParams::nasa_langley(4, 20);
    p.inflow = InflowModel::Uniform(UniformInflow::default());
    p.unsteady_sections = false;
    p.flap = Some(FlapParams {
        inertia: INERTIA,
        spring: 0.0,
    });
    let r = Rotor::new(p.clone(), table());
    let (th1c, th1s) = (1f64.to_radians(), 2f64.to_radians());
    let inp = RotorInputs {
        cyclic_cos: th1c,
        cyclic_sin: th1s,
        ..RotorInputs::default()
    };
    let (hist, ct) = flap_history(&r, &inp, 12, 180);
    let (b0, bc, bs) = harmonics(&hist);
    let (_, ct_plain) = flap_history(&r, &RotorInputs::default(), 4, 180);
    println!(
        "hover flap: beta_0 {:.4} deg, beta_1c {:.4} deg (theory {:.4}), beta_1s {:.4} deg (theory {:.4}); CT {ct:.6} vs no cyclic {ct_plain:.6}",
        b0.to_degrees(),
        bc.to_degrees(),
        (-th1s).to_degrees(),
        bs.to_degrees(),
        th1c.to_degrees()
    );
    assert!((bc / -th1s - 1.0).abs() < 0.02, "{bc}");
    assert!((bs / th1c - 1.0).abs() < 0.02, "{bs}");
    assert!((ct / ct_plain - 1.0).abs() < 5e-3);
    // Coning: the flap moment of the thrust over the centrifugal stiffness, positive (up).
    assert!(b0 > 0.0 && b0 < 10f64.to_radians());
}

/// In vacuum (ρ → 0) the flap equation is β̈ + ν_β² Ω² β = 0 with ν_β² = 1 + K_β/(I_b Ω²): a
/// released blade oscillates at ν_β Ω. With K_β = I_b Ω² (ν_β = √2), over one revolution, the
/// Adams–Bashforth-2 phase error is (5/12)(ν_β Ω Δt)² ν_β Ω t = 9.0e-3 of the amplitude at 2°
/// steps (1.2e-2 asserted), and it must fall by 4 when the step is halved (second order).
#[test]
fn flap_frequency_in_vacuum() {
    let mut p = RotorParams::nasa_langley(4, 10);
    p.rho = 1e-12;
    let omega = 221.27;
    p.flap = Some(FlapParams {
        inertia: INERTIA,
        spring: INERTIA * omega * omega,
    });
    let r = Rotor::new(p, table());
    let inp = RotorInputs::default();
    let nu = 2f64.sqrt();
    let beta0 = 0.05;
    let error = |n: usize| {
        let mut ws = r.workspace();
        let mut s: RotorState = r.initial_state(&inp, 0.0, &mut ws);
        for q in 0..4 {
            s.x[r.layout.flap + 2 * q] = beta0;
            s.x[r.layout.flap + 2 * q + 1] = 0.0;
        }
        let dt = 2.0 * PI / omega / n as f64;
        let mut worst: f64 = 0.0;
        for k in 1..=n {
            r.advance(&inp, &mut s, dt, &mut ws).unwrap();
            let want = beta0 * (nu * omega * k as f64 * dt).cos();
            worst = worst.max((s.x[r.layout.flap] - want).abs());
        }
        worst / beta0
    };
    let (e1, e2) = (error(180), error(360));
    println!(
        "vacuum flap, nu = sqrt 2: worst |beta - beta0 cos(nu Omega t)|/beta0 over one revolution {e1:.2e} (2 deg steps), {e2:.2e} (1 deg), ratio {:.2}",
        e1 / e2
    );
    assert!(e1 < 1.2e-2);
    assert!((3.5..4.5).contains(&(e1 / e2)), "second order: {}", e1 / e2);
}

/// The structural inputs enter exactly as rigid motion does: (a) a uniform elastic twist δ
/// gives the loads of the collective raised by δ; (b) a section velocity v_normal equal to the
/// flap's r β̇ + V_x β cos ψ on a rigid rotor gives the loads of the flapping rotor in the same
/// state. Forward flight with the full stall model; round-off only (1e-9).
#[test]
fn structural_inputs_enter_as_rigid_motion() {
    let inp = RotorInputs {
        collective: 8f64.to_radians(),
        ..RotorInputs::nasa_langley_test(NasaLangleyTest::Mu023)
    };
    let mut p = RotorParams::nasa_langley(4, 10);
    p.inflow = InflowModel::PetersHe(PetersHe::new(4));
    p.stall = Some(stall_params());
    let rigid = Rotor::new(p.clone(), table());
    let n_sec = 40;
    // (a) elastic twist δ = collective + δ.
    let delta = 0.7f64.to_radians();
    let mut raised = inp;
    raised.collective += delta;
    let mut wa = rigid.workspace();
    let mut wb = rigid.workspace();
    let mut e = ElasticInputs::zeros(n_sec);
    e.twist.fill(delta);
    wa.set_elastic(&e);
    let mut sa = rigid.initial_state(&inp, 0.0, &mut wa);
    let mut sb = rigid.initial_state(&raised, 0.0, &mut wb);
    let h = 2e-4;
    for _ in 0..60 {
        rigid.advance(&inp, &mut sa, h, &mut wa).unwrap();
        rigid.advance(&raised, &mut sb, h, &mut wb).unwrap();
    }
    let (mut oa, mut ob) = (RotorOutputs::default(), RotorOutputs::default());
    rigid.outputs(&inp, &sa, &mut wa, &mut oa);
    rigid.outputs(&raised, &sb, &mut wb, &mut ob);
    let worst = oa
        .sections
        .iter()
        .zip(ob.sections.iter())
        .map(|(a, b)| (a.load.f_normal - b.load.f_normal).abs())
        .fold(0.0, f64::max);
    println!(
        "elastic twist vs collective: thrust {:.6} vs {:.6} N, worst section load difference {worst:.2e} N/m",
        oa.totals.thrust, ob.totals.thrust
    );
    assert!((oa.totals.thrust / ob.totals.thrust - 1.0).abs() < 1e-9);
    assert!(worst < 1e-9 * ob.totals.thrust);
    // (b) flap motion as v_normal on the rigid rotor.
    p.flap = Some(FlapParams {
        inertia: INERTIA,
        spring: 0.0,
    });
    let flapping = Rotor::new(p, table());
    let mut wf = flapping.workspace();
    let mut sf = flapping.initial_state(&inp, 0.0, &mut wf);
    for _ in 0..60 {
        flapping.advance(&inp, &mut sf, h, &mut wf).unwrap();
    }
    let mut of = RotorOutputs::default();
    flapping.outputs(&inp, &sf, &mut wf, &mut of);
    let l = flapping.layout;
    let mut sr = sf.clone();
    sr.x.truncate(l.flap);
    sr.history = Default::default();
    let mut e = ElasticInputs::zeros(n_sec);
    let segs = &flapping.segments;
    for q in 0..4 {
        let (b, bd) = (sf.x[l.flap + 2 * q], sf.x[l.flap + 2 * q + 1]);
        let psi = sf.x[0] + 2.0 * PI * q as f64 / 4.0;
        for j in 0..10 {
            e.v_normal[q * 10 + j] = segs.r[j] * bd + inp.v_inplane() * b * psi.cos();
        }
    }
    let mut wr = rigid.workspace();
    wr.set_elastic(&e);
    let mut or = RotorOutputs::default();
    rigid.outputs(&inp, &sr, &mut wr, &mut or);
    let worst = of
        .sections
        .iter()
        .zip(or.sections.iter())
        .map(|(a, b)| (a.coeffs.cl - b.coeffs.cl).abs())
        .fold(0.0, f64::max);
    println!("flap motion as v_normal: worst CL difference {worst:.2e}");
    assert!(worst < 1e-9, "{worst}");
    assert!(
        sf.x[l.flap..].iter().any(|b| b.abs() > 1e-3),
        "the blades flap"
    );
}

/// The dissertation's chapter 6 pitch law θ = 16.01° + θ_tw + 1.96° cos ψ − 2.26° sin ψ on the
/// default rotor (−8° linear twist; the collective at 0.75 R; the other conditions of NASA
/// case 1, μ = 0.15, as rotor-inflow.md §6.2 says), through the FMU with all defaults
/// (Peters–He 15, full stall model, radial coupling): a high-thrust rotor (C_T/σ ≈ 0.16) that
/// runs without a warning and shows secondary-stall (second lift peak) events, all on the
/// retreating side (ψ in 180°…360°).
#[test]
fn high_thrust_pitch_law_shows_secondary_peaks_on_the_retreating_side() {
    let f = Fmu::new("high-thrust");
    f.init(&[
        ("V_inf", 28.50),
        ("shaft_angle", (-3f64).to_radians()),
        ("collective", 16.01f64.to_radians()),
        ("cyclic_cos", 1.96f64.to_radians()),
        ("cyclic_sin", (-2.26f64).to_radians()),
    ]);
    let rev = 2.0 * PI / 221.27;
    let n = 180;
    let h = rev / n as f64;
    let mut ct = 0.0;
    for k in 0..6 * n {
        assert_eq!(f.step(k as f64 * h, h), fmi2OK, "{:?}", f.messages());
        if k >= 4 * n {
            ct += f.get("CT") / (2 * n) as f64;
        }
    }
    let warnings: Vec<_> = f
        .messages()
        .into_iter()
        .filter(|(s, _)| *s >= fmi2Warning)
        .collect();
    println!(
        "high-thrust case through the FMU: CT {ct:.5}, CT/sigma {:.3}, warnings {}",
        ct / 0.0977,
        warnings.len()
    );
    assert!(warnings.is_empty(), "{warnings:?}");
    assert!(ct / 0.0977 > 0.12, "high thrust");
    // The same case in the model, whose event counters say where the secondary pulses fire.
    let mut p = RotorParams::nasa_langley(4, 10);
    p.inflow = InflowModel::PetersHe(PetersHe::new(4));
    p.stall = Some(stall_params());
    let r = Rotor::new(p, table());
    let inp = RotorInputs::high_thrust_pitch_law();
    let mut ws = r.workspace();
    let mut s = r.initial_state(&inp, 0.0, &mut ws);
    let mut count: Vec<u32> = s.events.iter().map(|e| e.pulses).collect();
    let mut at = Vec::new();
    // The secondary lift itself: the largest |Γ_s| (pulse filter) and where it occurs.
    let (mut gs_max, mut gs_psi) = (0.0f64, 0.0f64);
    for k in 0..6 * n {
        r.advance(&inp, &mut s, h, &mut ws).unwrap();
        for i in 0..40 {
            let g = s.stall[i * 6 + 4].abs();
            if k >= 2 * n && g > gs_max {
                gs_max = g;
                gs_psi = (s.x[0] + 2.0 * PI * (i / 10) as f64 / 4.0).rem_euclid(2.0 * PI);
            }
        }
        for (i, e) in s.events.iter().enumerate() {
            if e.pulses > count[i] {
                count[i] = e.pulses;
                if k >= 2 * n {
                    let q = i / 10;
                    let psi = (s.x[0] + 2.0 * PI * q as f64 / 4.0).rem_euclid(2.0 * PI);
                    at.push((i % 10 + 1, psi.to_degrees()));
                }
            }
        }
    }
    let (lo, hi) = at
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), x| (a.min(x.1), b.max(x.1)));
    let mut segs: Vec<usize> = at.iter().map(|x| x.0).collect();
    segs.sort();
    segs.dedup();
    println!(
        "secondary-stall events in revolutions 3-6: {} at psi {lo:.0}-{hi:.0} deg, segments {segs:?}",
        at.len()
    );
    println!(
        "largest secondary lift |Gamma_s| {gs_max:.3} at psi {:.0} deg",
        gs_psi.to_degrees()
    );
    assert!(at.len() >= 4, "secondary-peak events");
    assert!(
        at.iter().all(|x| x.1 > 180.0),
        "all on the retreating side: {at:?}"
    );
    // The pulse acts (the Glasgow pulse height is 0.36 in CL). Its delay and length are in
    // semichords travelled, and the inboard retreating sections where it fires travel few
    // (U_T = (r̄ + μ sin ψ) ΩR ≈ 0.1 ΩR: one semichord is ~20° of azimuth), so the second lift
    // peak itself comes a quarter to half a revolution after the event, past the tail.
    assert!(gs_max > 0.05, "{gs_max}");
}
