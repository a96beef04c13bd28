//! A blade definition with a swept tip or an offset quarter chord, through the Rust API: the
//! section's sweep is the geometric sweep plus the flow's yaw angle; with the stall layer's sweep
//! hook on, the static stall angle of a swept segment is raised as airloads-2d.md §6 prescribes;
//! a quarter chord x aft of the pitch axis moves m_pitch by −x f_normal and the hub moments by
//! the lift's offset moment arm; one d below it (droop) moves m_pitch by −d f_inplane.

use rotor_airloads::airfoil::AirfoilTable;
use rotor_airloads::rotor::inflow::{InflowModel, PetersHe};
use rotor_airloads::rotor::{BladeDefinition, Rotor, RotorInputs, RotorOutputs, RotorParams};
use rotor_airloads::section::StallParams;

fn table() -> AirfoilTable {
    AirfoilTable::from_str("naca0012.csv", include_str!("../resources/naca0012.csv")).unwrap()
}

fn stall(k_sweep_stall: f64) -> StallParams {
    let mut p: StallParams =
        serde_json::from_str(include_str!("../resources/naca0012_rotor_stall.json")).unwrap();
    p.k_sweep_stall = k_sweep_stall;
    p
}

/// The NASA rotor's planform (R 0.860552 m, c 0.06604 m, −8° twist) as a blade file, with the
/// given (r/R, sweep_offset) stations.
fn blade(offsets: &[(f64, f64)]) -> BladeDefinition {
    let mut text = String::from("r_R,chord,twist_deg,airfoil,stall_params,sweep_offset\n");
    for (r, x) in offsets {
        let tw = -8.0 * (r - 0.75);
        text += &format!("{r},0.06604,{tw},naca0012.csv,s.json,{x}\n");
    }
    BladeDefinition::parse("test.csv", &text).unwrap()
}

fn rotor(b: Option<BladeDefinition>, k_sweep_stall: f64) -> Rotor {
    let mut p = RotorParams::nasa_langley(4, 20);
    p.inflow = InflowModel::PetersHe(PetersHe::new(4));
    p.stall = Some(stall(k_sweep_stall));
    p.blade = b;
    Rotor::with_tables(p, vec![table()]).unwrap()
}

fn outputs(r: &Rotor, inp: &RotorInputs) -> RotorOutputs {
    let mut ws = r.workspace();
    let s = r.initial_state(inp, 0.0, &mut ws);
    let mut out = RotorOutputs::default();
    r.outputs(inp, &s, &mut ws, &mut out);
    out
}

/// A 20° swept tip from 0.88 R: x = (r − 0.88 R) tan 20° (segments centred at 0.90, 0.94 and
/// 0.98 R of the 20 lie on it).
fn swept_tip() -> BladeDefinition {
    let r = 0.860552;
    let x_tip = 0.12 * r * 20f64.to_radians().tan();
    blade(&[(0.2, 0.0), (0.88, 0.0), (1.0, x_tip)])
}

/// Forward flight (μ ≈ 0.2, shaft 5° forward): at every section of every blade the sweep output
/// equals the geometric sweep Λ_g plus the flow's yaw angle atan2(U_R, U_T) of the rigid blade,
/// U_R = V cos α_s cos ψ, U_T = Ω r + V cos α_s sin ψ (computed here from the inputs), wherever
/// U_T > 0 — to round-off of the rotation (1e-12 rad).
#[test]
fn the_section_sweep_is_the_geometric_sweep_plus_the_flows_yaw() {
    let r = rotor(Some(swept_tip()), 0.0);
    let inp = RotorInputs {
        v_inf: 38.0,
        shaft_angle: (-5f64).to_radians(),
        collective: 7f64.to_radians(),
        cyclic_sin: (-3f64).to_radians(),
        ..RotorInputs::default()
    };
    let out = outputs(&r, &inp);
    let (nq, nk) = (4, 20);
    let lambda_g = 20f64.to_radians();
    let mut swept_seen = 0;
    for q in 0..nq {
        let psi = out.azimuth + 2.0 * std::f64::consts::PI * q as f64 / nq as f64;
        for j in 0..nk {
            let rad = r.segments.r[j];
            let vx = inp.v_inf * inp.shaft_angle.cos();
            let (ur, ut) = (vx * psi.cos(), inp.omega * rad + vx * psi.sin());
            assert!(ut > 0.0);
            let geo = if r.segments.rbar[j] > 0.88 {
                swept_seen += 1;
                lambda_g
            } else {
                0.0
            };
            let got = out.sections.get(q * nk + j).kin.sweep();
            let want = ur.atan2(ut) + geo;
            assert!(
                (got - want).abs() < 1e-12,
                "blade {q} segment {j}: sweep {got} vs {want}"
            );
        }
    }
    assert_eq!(swept_seen, 4 * 3);
}

/// Hover, stall layer with the sweep hook k_Λs = 0.5: on the swept segments α_ss =
/// α_0 + (α_ss(0) − α_0)(1 + k_Λs (1/cos Λ − 1)) with Λ = 20° (hover: no flow yaw) and the
/// table's α_0, α_ss(0) at the segment's Mach number (airloads-2d.md §6); the straight segments
/// keep the table's α_ss(0); with k_Λs = 0 (the independence principle) the swept ones do too.
#[test]
fn sweep_delays_static_stall_on_the_swept_segments() {
    let t = table();
    let inp = RotorInputs::default();
    for k in [0.5, 0.0] {
        let r = rotor(Some(swept_tip()), k);
        let out = outputs(&r, &inp);
        for j in 0..20 {
            let s = out.sections.get(j);
            assert!(s.stall_active, "segment {j}");
            let d = t.derived(s.kin.mach);
            let stretch = if r.segments.rbar[j] > 0.88 {
                1.0 + k * (1.0 / 20f64.to_radians().cos() - 1.0)
            } else {
                1.0
            };
            let want = d.alpha0 + (d.alpha_stall - d.alpha0) * stretch;
            assert!(
                (s.alpha_ss - want).abs() < 1e-12,
                "k {k} segment {j}: alpha_ss {} vs {}",
                s.alpha_ss.to_degrees(),
                want.to_degrees()
            );
            if stretch > 1.0 {
                assert!(s.alpha_ss.to_degrees() > d.alpha_stall.to_degrees() + 0.2);
            }
        }
    }
}

/// A quarter chord x = 0.01 m aft of the pitch axis along the whole blade (no sweep angle):
/// the flow and the forces are those of the straight blade bit for bit, m_pitch (about the pitch
/// axis, nose-up positive) is m_pitch − x f_normal, and the hub moments gain the lift's offset
/// arm, ΔM_x = −Σ x f cos ψ dr, ΔM_y = −Σ x f sin ψ dr (forward flight, the loads vary with ψ).
#[test]
fn an_aft_quarter_chord_moves_m_pitch_by_minus_x_times_the_lift() {
    let x = 0.01;
    let inp = RotorInputs::nasa_langley_test(rotor_airloads::rotor::NasaLangleyTest::Mu023);
    let straight = outputs(&rotor(Some(blade(&[(0.2, 0.0), (1.0, 0.0)])), 0.0), &inp);
    let r = rotor(Some(blade(&[(0.2, x), (1.0, x)])), 0.0);
    let offset = outputs(&r, &inp);
    let (nq, nk) = (4, 20);
    let (mut dmx, mut dmy) = (0.0, 0.0);
    for q in 0..nq {
        let psi = straight.azimuth + 2.0 * std::f64::consts::PI * q as f64 / nq as f64;
        for j in 0..nk {
            let (a, b) = (
                straight.sections.get(q * nk + j),
                offset.sections.get(q * nk + j),
            );
            assert_eq!(a.load.f_normal.to_bits(), b.load.f_normal.to_bits());
            assert_eq!(a.load.f_inplane.to_bits(), b.load.f_inplane.to_bits());
            let want = a.load.m_pitch - x * a.load.f_normal;
            assert!((b.load.m_pitch - want).abs() < 1e-12 * a.load.f_normal.abs().max(1.0));
            dmx -= x * a.load.f_normal * psi.cos() * r.segments.dr[j];
            dmy -= x * a.load.f_normal * psi.sin() * r.segments.dr[j];
        }
    }
    assert_eq!(
        straight.totals.thrust.to_bits(),
        offset.totals.thrust.to_bits()
    );
    let tol = 1e-12 * straight.totals.thrust * 0.86;
    assert!((offset.totals.hub_roll - straight.totals.hub_roll - dmx).abs() < tol);
    assert!((offset.totals.hub_pitch - straight.totals.hub_pitch - dmy).abs() < tol);
    assert!(dmx.abs() > 1e-3, "the check needs an offset moment: {dmx}");
}

/// A quarter chord d = 0.01 m below the pitch axis along the whole blade (droop, no sweep):
/// the flow and the forces are those of the straight blade bit for bit (the velocities the droop
/// adds are second order, docs/blades.md "Droop"), the pitching moment about the pitch axis gains
/// the in-plane force's arm, m_pitch − d f_inplane (a drag-wise force below the axis pitches the
/// nose down), and the hub moments and torque are unchanged: the pitching moment goes to the
/// pitch links, not through the flap hinge or the shaft's lift moments.
#[test]
fn a_drooped_quarter_chord_moves_m_pitch_by_minus_d_times_the_inplane_force() {
    let d = 0.01;
    let drooped = |d: f64| {
        let mut text =
            String::from("r_R,chord,twist_deg,airfoil,stall_params,sweep_offset,droop_offset\n");
        for r in [0.2, 1.0] {
            let tw = -8.0 * (r - 0.75);
            text += &format!("{r},0.06604,{tw},naca0012.csv,s.json,0,{d}\n");
        }
        BladeDefinition::parse("test.csv", &text).unwrap()
    };
    let inp = RotorInputs::nasa_langley_test(rotor_airloads::rotor::NasaLangleyTest::Mu023);
    let straight = outputs(&rotor(Some(drooped(0.0)), 0.0), &inp);
    let offset = outputs(&rotor(Some(drooped(d)), 0.0), &inp);
    let mut moved = 0.0f64;
    for i in 0..straight.sections.len() {
        let (a, b) = (straight.sections.get(i), offset.sections.get(i));
        assert_eq!(a.load.f_normal.to_bits(), b.load.f_normal.to_bits());
        assert_eq!(a.load.f_inplane.to_bits(), b.load.f_inplane.to_bits());
        let want = a.load.m_pitch - d * a.load.f_inplane;
        // One rounding of the subtraction, relative to the larger of the two terms.
        let scale = a.load.m_pitch.abs().max((d * a.load.f_inplane).abs());
        assert!(
            (b.load.m_pitch - want).abs() <= 1e-15 * scale.max(1e-300),
            "{i}"
        );
        moved = moved.max((b.load.m_pitch - a.load.m_pitch).abs());
    }
    assert!(moved > 1e-4, "the check needs an in-plane force: {moved}");
    assert_eq!(
        straight.totals.thrust.to_bits(),
        offset.totals.thrust.to_bits()
    );
    // The offset blade's hub moments sum f (r sin ψ − 0 cos ψ) dr, the straight one's
    // f r sin ψ dr: the same terms in another association, so round-off of the sum's size.
    let tol = 1e-12 * straight.totals.thrust * 0.86;
    for (a, b) in [
        (straight.totals.torque, offset.totals.torque),
        (straight.hub_roll, offset.hub_roll),
        (straight.hub_pitch, offset.hub_pitch),
    ] {
        assert!((a - b).abs() < tol, "{a} vs {b}");
    }
}

/// Per-station stall sets: a straight blade whose inboard stations name set A (sweep hook
/// k_Λs = 0) and outboard ones set B (k_Λs = 0.8). In forward flight the flow's yaw angle Λ =
/// atan2(U_R, U_T) is large on the retreating side, and each section's static stall angle is
/// α_0 + (α_ss(0) − α_0)(1 + k_Λs (1/cos Λ − 1)) with its own set's k_Λs (airloads-2d.md §6);
/// the sets that are the same file's parameters under two names give the one-set rotor bit for
/// bit.
#[test]
fn each_segment_uses_its_own_stations_stall_set() {
    let text = "r_R,chord,twist_deg,airfoil,stall_params\n\
                0.2,0.06604,4.4,naca0012.csv,a.json\n\
                0.6,0.06604,1.2,naca0012.csv,a.json\n\
                0.61,0.06604,1.12,naca0012.csv,b.json\n\
                1.0,0.06604,-2.0,naca0012.csv,b.json\n";
    let b = BladeDefinition::parse("sets.csv", text).unwrap();
    let make = |ka: f64, kb: f64| {
        let mut p = RotorParams::nasa_langley(4, 20);
        p.inflow = InflowModel::PetersHe(PetersHe::new(4));
        p.stall = Some(stall(ka));
        p.stall_sets = vec![stall(ka), stall(kb)];
        p.blade = Some(b.clone());
        Rotor::with_tables(p, vec![table()]).unwrap()
    };
    let inp = RotorInputs::nasa_langley_test(rotor_airloads::rotor::NasaLangleyTest::Mu035);
    let r = make(0.0, 0.8);
    let out = outputs(&r, &inp);
    let t = table();
    let (mut a_seen, mut b_seen) = (0, 0);
    for i in 0..80 {
        let s = out.sections.get(i);
        if !s.stall_active {
            continue;
        }
        let k = if r.segments.rbar[i % 20] > 0.605 {
            b_seen += 1;
            0.8
        } else {
            a_seen += 1;
            0.0
        };
        let sec = 1.0 / s.kin.sweep().cos();
        let d = t.derived(s.kin.mach);
        let want = d.alpha0 + (d.alpha_stall - d.alpha0) * (1.0 + k * (sec - 1.0));
        // 1/cos Λ from the velocities (the layer's √(U_T² + U_R²)/|U_T|) against cos of the
        // output angle: round-off.
        assert!(
            (s.alpha_ss - want).abs() < 1e-10,
            "section {i}: alpha_ss {} vs {}",
            s.alpha_ss,
            want
        );
    }
    assert!(a_seen > 10 && b_seen > 10, "{a_seen} {b_seen}");
    // Two names for the same parameters: the one-set rotor, bit for bit.
    let same = outputs(&make(0.3, 0.3), &inp);
    let mut p = RotorParams::nasa_langley(4, 20);
    p.inflow = InflowModel::PetersHe(PetersHe::new(4));
    p.stall = Some(stall(0.3));
    p.blade = Some(b.clone());
    let one = outputs(&Rotor::with_tables(p, vec![table()]).unwrap(), &inp);
    assert_eq!(same.totals.thrust.to_bits(), one.totals.thrust.to_bits());
    // And the sets matter: B's delay moves the thrust of a stalled μ 0.35 rotor after a
    // revolution.
    let step = |r: &Rotor| {
        let mut ws = r.workspace();
        let mut s = r.initial_state(&inp, 0.0, &mut ws);
        let h = 2.0 * std::f64::consts::PI / inp.omega / 90.0;
        for _ in 0..90 {
            r.advance(&inp, &mut s, h, &mut ws).unwrap();
        }
        let mut o = RotorOutputs::default();
        r.outputs(&inp, &s, &mut ws, &mut o);
        o.totals.thrust
    };
    let (t0, t1) = (step(&make(0.0, 0.0)), step(&make(0.0, 0.8)));
    assert!(t0 != t1, "{t0} {t1}");
}
