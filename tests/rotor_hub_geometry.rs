//! Hub geometry through the Rust API: the hinged blade about an offset hinge (its rotating flap
//! frequency in vacuum against ν_β² = 1 + (3/2) e/(1 − e) + K_β/(I_β Ω²) for a uniform blade,
//! Johnson, *Helicopter Theory*, flap motion with hinge offset; the moment the hinge passes to
//! the hub against the blade's moment balance about the shaft), and precone (the hinged blade's coning shifted by
//! K_β β_p/(I_β ν_β² Ω²); the rigid preconed blade flies as a hinged blade held at β_p).
//! Run with `--nocapture` for the measured numbers.

use rotor_airloads::airfoil::AirfoilTable;
use rotor_airloads::rotor::{
    FlapParams, NasaLangleyTest, Rotor, RotorInputs, RotorOutputs, RotorParams, RotorState,
};
use std::f64::consts::PI;

fn table() -> AirfoilTable {
    AirfoilTable::from_str("naca0012.csv", include_str!("../resources/naca0012.csv")).unwrap()
}

const INERTIA: f64 = 0.0318; // Lock number ≈ 8 on the default rotor
const OMEGA: f64 = 221.27;

fn hinged(e: f64, spring: f64, precone: f64) -> RotorParams {
    let mut p = RotorParams::nasa_langley(4, 10);
    p.geometry.hinge_offset = e;
    p.geometry.precone = precone;
    p.flap = Some(FlapParams {
        inertia: INERTIA,
        spring,
    });
    p
}

/// The rotating flap frequency ν_β (per rev) of blade 1 released from β = 0.02 in (near)
/// vacuum, from the zero crossings of β(t) over 8 revolutions (linear interpolation between
/// samples 1° of azimuth apart).
fn free_flap_frequency(p: RotorParams) -> f64 {
    let r = Rotor::new(p, table());
    let inp = RotorInputs::default();
    let mut ws = r.workspace();
    let mut s: RotorState = r.initial_state(&inp, 0.0, &mut ws);
    for q in 0..4 {
        s.x[r.layout.flap + 2 * q] = 0.02;
        s.x[r.layout.flap + 2 * q + 1] = 0.0;
    }
    let dt = 2.0 * PI / OMEGA / 360.0;
    let mut crossings = Vec::new();
    let mut prev = s.x[r.layout.flap];
    for k in 1..=8 * 360 {
        r.advance(&inp, &mut s, dt, &mut ws).unwrap();
        let b = s.x[r.layout.flap];
        if prev.signum() != b.signum() {
            crossings.push((k as f64 - 1.0 + prev / (prev - b)) * dt);
        }
        prev = b;
    }
    assert!(crossings.len() > 10, "{} crossings", crossings.len());
    let half_periods = (crossings.len() - 1) as f64;
    let period = 2.0 * (crossings[crossings.len() - 1] - crossings[0]) / half_periods;
    2.0 * PI / period / OMEGA
}

/// In vacuum (ρ = 10⁻¹² kg/m³: Lock number 7·10⁻¹², no aerodynamic damping or stiffness worth
/// the name) the hinged blade is I_β β̈ + (I_β Ω² (1 + e S_β/I_β) + K_β) β = 0, and for the
/// uniform blade e S_β/I_β = (3/2) e/(1 − e): at e = 0.05, 0.10, 0.15, with and without a spring
/// K_β = 0.3 I_β Ω², the measured ν_β² within 0.5 % (the brief's tolerance). The errors of the
/// measurement are far below: Adams–Bashforth 2 at 1° steps shifts the frequency by
/// (5/12)(ν_β Ω Δt)² ≈ 2·10⁻⁴ and the linear interpolation of the crossings by less.
#[test]
fn offset_hinge_flap_frequency_in_vacuum() {
    for spring in [0.0, 0.3 * INERTIA * OMEGA * OMEGA] {
        for e in [0.05, 0.10, 0.15] {
            let mut p = hinged(e, spring, 0.0);
            p.rho = 1e-12;
            p.max_azimuth_step = 1f64.to_radians();
            let nu = free_flap_frequency(p);
            let theory = 1.0 + 1.5 * e / (1.0 - e) + spring / (INERTIA * OMEGA * OMEGA);
            println!(
                "e {e:.2}, K/(I Omega^2) {:.1}: nu^2 measured {:.5}, theory {theory:.5} ({:+.3} %)",
                spring / (INERTIA * OMEGA * OMEGA),
                nu * nu,
                100.0 * (nu * nu / theory - 1.0)
            );
            assert!((nu * nu / theory - 1.0).abs() < 5e-3, "e {e}: {}", nu * nu);
            // The offset stiffens: ν_β² rises by (3/2) e/(1 − e) over the centre hinge's.
            assert!(nu * nu > 1.0 + spring / (INERTIA * OMEGA * OMEGA) + 0.07);
        }
    }
}

/// Hover, hinged blade with a spring relaxed at the precone β_p = 3°: the aerodynamics of the
/// hovering rotor do not see a steady coning (U_P gains (r − e R) β̇ and V_x β cos ψ, both 0),
/// so the flap equation's equilibrium moves by exactly K_β β_p /(I_β Ω² (1 + (3/2) e/(1 − e))
/// + K_β) (Johnson, *Helicopter Theory*: precone acts through the spring alone). After
/// 6 revolutions from the initial state, to 10⁻⁶ of the shift (the transient of the inflow is
/// the same with and without precone). Without a spring precone changes nothing, bit for bit.
#[test]
fn precone_shifts_the_hinged_coning_as_theory_says() {
    let inp = RotorInputs::default();
    let coning = |p: RotorParams| {
        let r = Rotor::new(p, table());
        let mut ws = r.workspace();
        let mut s = r.initial_state(&inp, 0.0, &mut ws);
        let rev = 2.0 * PI / inp.omega;
        for _ in 0..6 * 90 {
            r.advance(&inp, &mut s, rev / 90.0, &mut ws).unwrap();
        }
        let mut out = RotorOutputs::default();
        r.outputs(&inp, &s, &mut ws, &mut out);
        (out.flap[0], out.ct)
    };
    let (e, bp) = (0.1, 3f64.to_radians());
    let k = 0.3 * INERTIA * inp.omega * inp.omega;
    let (flat, ct_flat) = coning(hinged(e, k, 0.0));
    let (coned, ct_coned) = coning(hinged(e, k, bp));
    let stiffness = INERTIA * inp.omega * inp.omega * (1.0 + 1.5 * e / (1.0 - e)) + k;
    let want = k * bp / stiffness;
    println!(
        "hover coning {:.4} deg flat hub, {:.4} deg with 3 deg precone: shift {:.6} deg, theory {:.6} deg",
        flat.to_degrees(),
        coned.to_degrees(),
        (coned - flat).to_degrees(),
        want.to_degrees()
    );
    assert!(flat > 0.0);
    assert!(((coned - flat) / want - 1.0).abs() < 1e-6);
    assert!((ct_coned / ct_flat - 1.0).abs() < 1e-9);
    let (free_flat, _) = coning(hinged(e, 0.0, 0.0));
    let (free_coned, _) = coning(hinged(e, 0.0, bp));
    assert_eq!(free_flat.to_bits(), free_coned.to_bits());
}

/// The rigid preconed blade is a hinged blade held at β = β_p: at the same inflow and stall
/// states the sections of the rigid rotor with precone 4° equal, bit for bit, those of the
/// hinged rotor (hinge offset 0.1) whose flap states are (β_p, 0), in forward flight (μ 0.35,
/// where V_x β_p cos ψ changes U_P); the flap output of the rigid blade is its precone, and the
/// precone changes the loads (the check is not empty).
#[test]
fn a_rigid_preconed_blade_flies_as_a_hinged_blade_held_at_the_precone() {
    let inp = RotorInputs::nasa_langley_test(NasaLangleyTest::Mu035);
    let bp = 4f64.to_radians();
    let mut rigid_p = RotorParams::nasa_langley(4, 10);
    rigid_p.geometry.precone = bp;
    let rigid = Rotor::new(rigid_p.clone(), table());
    let flat = Rotor::new(RotorParams::nasa_langley(4, 10), table());
    let hinge = Rotor::new(hinged(0.1, 0.0, bp), table());
    let mut ws = rigid.workspace();
    let s = rigid.initial_state(&inp, 0.0, &mut ws);
    let mut out_rigid = RotorOutputs::default();
    rigid.outputs(&inp, &s, &mut ws, &mut out_rigid);
    let mut sh = s.clone();
    for _ in 0..4 {
        sh.x.extend_from_slice(&[bp, 0.0]);
    }
    assert_eq!(sh.x.len(), hinge.layout.len);
    let mut wh = hinge.workspace();
    let mut out_hinged = RotorOutputs::default();
    hinge.outputs(&inp, &sh, &mut wh, &mut out_hinged);
    let mut wf = flat.workspace();
    let mut out_flat = RotorOutputs::default();
    flat.outputs(&inp, &s, &mut wf, &mut out_flat);
    for i in 0..out_rigid.sections.len() {
        let (a, b) = (out_rigid.sections.get(i), out_hinged.sections.get(i));
        assert_eq!(a.kin.up.to_bits(), b.kin.up.to_bits(), "{i}");
        assert_eq!(a.load.f_normal.to_bits(), b.load.f_normal.to_bits(), "{i}");
    }
    assert_eq!(out_rigid.flap, vec![bp; 4]);
    assert!(out_flat.flap.is_empty());
    let change = out_rigid.totals.thrust / out_flat.totals.thrust - 1.0;
    println!("mu 0.35: 4 deg precone changes the rigid rotor's thrust by {change:+.4e}");
    assert!(change.abs() > 1e-4, "{change}");
}

/// The moment an offset hinge passes to the hub, checked against the blade's moment balance
/// about the shaft's centre, which does not use the hinge: with z = (r − e R) β the height of the
/// blade outboard of the hinge and the mass uniform there, the flap moment at the centre is
/// N = ∫ r L dr − ∫ m r z̈ dr − Ω² ∫ m r z dr = ∫ r L dr − (I_β + e R S_β)(β̈ + Ω² β), with
/// ∫ m r (r − e R) dr = I_β + e R S_β, S_β = 3 I_β/(2 R (1 − e)). β̈ here is the central
/// difference of the flap-rate state over ±1° of azimuth, the hub moment Σ_q N_q (sin ψ_q,
/// −cos ψ_q). μ 0.23, e = 0.1, articulated, 1° internal steps, after 8 revolutions. The
/// difference quotient of the Adams–Bashforth trajectory differs from the flap equation's β̈ by
/// O((Ω Δt)²) ≈ 3·10⁻⁴ of the 1/rev β̈, and the terms N cancels are (1 + e S_β/I_β)/(e S_β/I_β)
/// ≈ 7 times the hub moment: 1 % of the hub moment's magnitude asserted.
#[test]
fn the_offset_hinge_passes_the_hub_moment_of_the_blades_balance() {
    let inp = RotorInputs::nasa_langley_test(NasaLangleyTest::Mu023);
    let e = 0.1;
    let mut p = hinged(e, 0.0, 0.0);
    p.max_azimuth_step = 1f64.to_radians();
    let r = Rotor::new(p, table());
    let (radius, nq, nk) = (r.params.geometry.radius, 4, 10);
    let mut ws = r.workspace();
    let mut s = r.initial_state(&inp, 0.0, &mut ws);
    let dt = 2.0 * PI / inp.omega / 360.0;
    for _ in 0..8 * 360 {
        r.advance(&inp, &mut s, dt, &mut ws).unwrap();
    }
    let mut out = RotorOutputs::default();
    // The outputs of the middle state in a workspace of their own (the stepping one keeps its
    // cache of the state it steps).
    let mut wo = r.workspace();
    let (mut worst, mut size) = (0.0f64, 0.0f64);
    for _ in 0..12 {
        let before = s.x.clone();
        r.advance(&inp, &mut s, dt, &mut ws).unwrap();
        let now = s.clone();
        r.advance(&inp, &mut s, dt, &mut ws).unwrap();
        let after = s.x.clone();
        r.outputs(&inp, &now, &mut wo, &mut out);
        let s_beta = 1.5 * INERTIA / (radius * (1.0 - e));
        let (mut roll, mut pitch) = (0.0, 0.0);
        for q in 0..nq {
            let f = r.layout.flap + 2 * q;
            let beta = now.x[f];
            let beta_ddot = (after[f + 1] - before[f + 1]) / (2.0 * dt);
            let lift_moment: f64 = (0..nk)
                .map(|j| out.sections.f_normal[q * nk + j] * r.segments.r[j] * r.segments.dr[j])
                .sum();
            let n = lift_moment
                - (INERTIA + e * radius * s_beta) * (beta_ddot + inp.omega * inp.omega * beta);
            let psi = now.x[r.layout.azimuth] + 2.0 * PI * q as f64 / nq as f64;
            roll += n * psi.sin();
            pitch -= n * psi.cos();
        }
        worst = worst
            .max((out.hub_roll - roll).abs())
            .max((out.hub_pitch - pitch).abs());
        size = size.max(out.hub_roll.hypot(out.hub_pitch));
    }
    println!(
        "offset hinge e 0.1, mu 0.23: hub moment up to {size:.3} N m, balance differs by {worst:.2e} N m"
    );
    assert!(size > 0.1, "the check needs a hub moment: {size}");
    assert!(worst < 1e-2 * size, "{worst} vs {size}");
}
