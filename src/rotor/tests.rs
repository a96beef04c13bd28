//! Unit tests of the rotor (oracles: momentum theory, the section theory, invariants).

use super::*;
use crate::airfoil::AirfoilTable;
use crate::rotor::NasaLangleyTest;
use crate::section::stall::N_STALL;
use inflow::InflowModel;
use std::f64::consts::PI;

pub(crate) fn default_rotor() -> Rotor {
    let t = AirfoilTable::from_str("naca0012.csv", include_str!("../../resources/naca0012.csv"))
        .unwrap();
    Rotor::new(RotorParams::nasa_langley(4, 10), t)
}

/// The NASA model rotor at 4 × 20 with the section stall parameters (secondary pulse, leading-edge
/// vortex; radial convection by default), with Peters–He inflow or the rotor default's.
fn section_stall_rotor(peters_he: bool) -> Rotor {
    let t = AirfoilTable::from_str("naca0012.csv", include_str!("../../resources/naca0012.csv"))
        .unwrap();
    let mut p = RotorParams::nasa_langley(4, 20);
    if peters_he {
        p.inflow = InflowModel::PetersHe(inflow::PetersHe::new(4));
    }
    p.stall =
        Some(serde_json::from_str(include_str!("../../resources/naca0012_stall.json")).unwrap());
    Rotor::new(p, t)
}

/// Hover, uniform momentum inflow: the steady state is λ = √(C_T/2) (momentum theory) —
/// exactly, since the dynamic uniform model's equilibrium is that balance.
#[test]
fn hover_initial_state_is_momentum_theory() {
    let rotor = default_rotor();
    let inp = RotorInputs::default();
    let mut ws = rotor.workspace();
    let s = rotor.initial_state(&inp, 0.0, &mut ws);
    let mut out = RotorOutputs::default();
    rotor.outputs(&inp, &s, &mut ws, &mut out);
    let ideal = (out.ct / 2.0).sqrt();
    assert!(
        (out.inflow_mean / ideal - 1.0).abs() < 1e-9,
        "{} {}",
        out.inflow_mean,
        ideal
    );
    // Hover is axisymmetric: no hub moments.
    assert!(out.totals.hub_roll.abs() < 1e-9 * out.totals.thrust);
}

/// Stepping from the steady state stays there (hover, all blades identical).
#[test]
fn hover_is_an_equilibrium_of_the_dynamics() {
    let rotor = default_rotor();
    let inp = RotorInputs::default();
    let mut ws = rotor.workspace();
    let mut s = rotor.initial_state(&inp, 0.0, &mut ws);
    let v0 = s.x[1];
    rotor.advance(&inp, &mut s, 0.1, &mut ws).unwrap();
    assert!((s.x[1] / v0 - 1.0).abs() < 1e-9);
    assert!((s.time - 0.1).abs() < 1e-15);
}

/// The section model's attached-flow increments in the rotor: hover with θ_1s, so that
/// θ̇ = Ω θ_1s cos ψ and θ̈ = −Ω² θ_1s sin ψ, U̇ = φ̇ = 0. About the quarter chord (a = −½)
/// airloads-2d.md §2.1 with the flat plate's apparent mass (docs/model.md §5: the normal force's
/// rate w̄_n' = cos α α' + ½ α'', its lift share cos α) gives ΔC_L = 2π f_L α' + π w̄_n' cos α and
/// ΔC_M from L̄_1 and L̄_0 = 2π f_L α' + π w̄_n', checked here against the closed form with
/// α' = b θ̇/U, α'' = (b/U)² θ̈ and libm's cos α (the kernel's agrees with it to 1e-15).
#[test]
fn unsteady_increments_follow_the_section_theory() {
    let mut rotor = default_rotor();
    let inp = RotorInputs {
        cyclic_sin: 0.05,
        ..RotorInputs::default()
    };
    let mut ws = rotor.workspace();
    let mut st = rotor.initial_state(&inp, 0.0, &mut ws);
    st.x[0] = 0.3;
    let mut on = RotorOutputs::default();
    rotor.outputs(&inp, &st, &mut ws, &mut on);
    rotor.params.unsteady_sections = false;
    let mut off = RotorOutputs::default();
    rotor.outputs(&inp, &st, &mut ws, &mut off);
    let b = 0.5 * rotor.params.geometry.chord;
    for (i, (a, q)) in on.sections.iter().zip(off.sections.iter()).enumerate() {
        let psi = st.x[0] + 2.0 * PI * (i / 10) as f64 / 4.0;
        let u = a.kin.speed;
        let rate = b / u * inp.omega * inp.cyclic_sin * psi.cos();
        let acc = (b / u).powi(2) * (-inp.omega * inp.omega * inp.cyclic_sin * psi.sin());
        let f_l = rotor.airfoil.derived(a.kin.mach).lift_slope / (2.0 * PI);
        let cos_alpha = a.kin.alpha.cos();
        let normal_rate = cos_alpha * rate + 0.5 * acc;
        let want_cl = 2.0 * PI * f_l * rate + PI * normal_rate * cos_alpha;
        // C_M,c/4 = (−L̄_1 − ½L̄_0)/2 with L̄_1 = −π(f_L α' − ½α') + (π/8)α''.
        let l0 = 2.0 * PI * f_l * rate + PI * normal_rate;
        let l1 = -PI * (f_l * rate - 0.5 * rate) + PI / 8.0 * acc;
        let want_cm = (-l1 - 0.5 * l0) / 2.0;
        assert!((a.coeffs.cl - q.coeffs.cl - want_cl).abs() < 1e-12, "{i}");
        assert!((a.coeffs.cm - q.coeffs.cm - want_cm).abs() < 1e-12, "{i}");
        assert!(want_cl.abs() > 1e-4);
    }
}

#[test]
fn low_speed_blend_is_smooth_and_bounded() {
    let ob = 7.3;
    assert_eq!(low_speed_blend(0.0, ob), 0.0);
    assert_eq!(low_speed_blend(2.0 * ob, ob), 0.0);
    assert_eq!(low_speed_blend(4.0 * ob, ob), 1.0);
    assert_eq!(low_speed_blend(100.0, ob), 1.0);
    assert!((low_speed_blend(3.0 * ob, ob) - 0.5).abs() < 1e-15);
}

fn stall_rotor() -> Rotor {
    let mut r = default_rotor();
    r.params.stall =
        Some(serde_json::from_str(include_str!("../../resources/naca0012_stall.json")).unwrap());
    r
}

/// Hover is steady, so the stall filters sit at their quasi-static values and the loads
/// are those of the quasi-static (table) rotor.
#[test]
fn stall_layer_is_quasi_static_in_hover() {
    let inp = RotorInputs {
        collective: 14f64.to_radians(),
        ..RotorInputs::default()
    };
    let (a, b) = (default_rotor(), stall_rotor());
    let (mut wa, mut wb) = (a.workspace(), b.workspace());
    let (mut sa, mut sb) = (
        a.initial_state(&inp, 0.0, &mut wa),
        b.initial_state(&inp, 0.0, &mut wb),
    );
    a.advance(&inp, &mut sa, 0.02, &mut wa).unwrap();
    b.advance(&inp, &mut sb, 0.02, &mut wb).unwrap();
    let (mut oa, mut ob) = (RotorOutputs::default(), RotorOutputs::default());
    a.outputs(&inp, &sa, &mut wa, &mut oa);
    b.outputs(&inp, &sb, &mut wb, &mut ob);
    assert!(
        (ob.totals.thrust / oa.totals.thrust - 1.0).abs() < 1e-6,
        "{} {}",
        ob.totals.thrust,
        oa.totals.thrust
    );
}

/// Forward flight at μ ≈ 0.35 with a high collective (16°): the retreating side exceeds the static
/// CL max (dynamic overshoot), which the quasi-static rotor cannot do, and everything stays
/// finite.
#[test]
fn stall_layer_gives_dynamic_overshoot_on_the_retreating_side() {
    let inp = RotorInputs {
        collective: 16f64.to_radians(),
        ..RotorInputs::nasa_langley_test(NasaLangleyTest::Mu035)
    };
    let overshoot = |r: &Rotor| {
        let mut ws = r.workspace();
        let mut s = r.initial_state(&inp, 0.0, &mut ws);
        let mut out = RotorOutputs::default();
        let (mut over, mut psi_at) = (f64::MIN, 0.0);
        for k in 0..300 {
            r.advance(&inp, &mut s, 2e-4, &mut ws).unwrap();
            r.outputs(&inp, &s, &mut ws, &mut out);
            if k > 150 {
                for (i, sec) in out.sections.iter().enumerate() {
                    let clmax = r.airfoil.derived(sec.kin.mach).cl_max;
                    if sec.coeffs.cl - clmax > over {
                        over = sec.coeffs.cl - clmax;
                        psi_at = (s.x[0] + 2.0 * PI * (i / 10) as f64 / 4.0).rem_euclid(2.0 * PI);
                    }
                    assert!(sec.coeffs.cl.is_finite() && sec.coeffs.cm.is_finite());
                }
            }
        }
        (over, psi_at)
    };
    let (over, psi_at) = overshoot(&stall_rotor());
    let (over_qs, _) = overshoot(&default_rotor());
    println!("quasi-static rotor: largest CL above the static CL max {over_qs:.3}");
    println!(
        "largest CL above the static CL max: {over:.3} at psi = {:.0} deg",
        psi_at.to_degrees()
    );
    assert!(over > over_qs + 0.03, "{over} vs {over_qs}");
    assert!(
        psi_at > PI,
        "overshoot on the retreating side, got psi = {}",
        psi_at.to_degrees()
    );
}

/// Peters–He, hover: the initial state (steady solution of the azimuth-averaged loads) is an
/// equilibrium of the mean and axisymmetric states, and λ_m/√(C_T/2) is within the 0.4–1.2 %
/// that the finite radial expansion leaves (rotor-inflow.md §7).
#[test]
fn peters_he_hover_initial_state_is_steady() {
    let mut p = RotorParams::nasa_langley(4, 10);
    p.inflow = InflowModel::PetersHe(inflow::PetersHe::new(4));
    let t = AirfoilTable::from_str("naca0012.csv", include_str!("../../resources/naca0012.csv"))
        .unwrap();
    let rotor = Rotor::new(p, t);
    let inp = RotorInputs::default();
    let mut ws = rotor.workspace();
    let s = rotor.initial_state(&inp, 0.0, &mut ws);
    let mut dx = vec![0.0; rotor.layout.len];
    let mut scratch = ws.inflow.clone();
    let _ = stepping::rhs(
        &rotor,
        &inp,
        &s.x,
        s.stall_view(),
        &ElasticInputs::default(),
        &mut dx,
        &mut ws.sections,
        &mut ws.lanes,
        &mut scratch,
        true,
    );
    let mut out = RotorOutputs::default();
    rotor.outputs(&inp, &s, &mut ws, &mut out);
    let ratio = out.inflow_mean / (out.ct / 2.0).sqrt();
    assert!((ratio - 1.0).abs() < 0.02, "{ratio}");
    // States (0,1), (0,3), (0,5): steady; the m = Q = 4 harmonic is forced by the blade sum
    // (blade-locked 4/rev inflow) and starts its own transient.
    assert!(dx[1..4].iter().all(|d| d.abs() < 1e-3), "{dx:?}");
}

/// Negative thrust in hover (collective −8°): momentum theory gives an upwash of the same
/// magnitude, λ = −√(|C_T|/2) — the reason the momentum floor acts on |V_T| and not as the
/// one-sided clamp λ ≥ λ_floor of rotor-inflow.md §3.5 (documented deviation).
#[test]
fn negative_thrust_hover_is_momentum_theory() {
    let rotor = default_rotor();
    let inp = RotorInputs {
        collective: (-8f64).to_radians(),
        ..RotorInputs::default()
    };
    let mut ws = rotor.workspace();
    let s = rotor.initial_state(&inp, 0.0, &mut ws);
    let mut out = RotorOutputs::default();
    rotor.outputs(&inp, &s, &mut ws, &mut out);
    assert!(out.ct < 0.0);
    assert!(
        (out.inflow_mean / -(out.ct.abs() / 2.0).sqrt() - 1.0).abs() < 1e-9,
        "{} {}",
        out.inflow_mean,
        out.ct
    );
}

/// Radial coupling `Convect`: a stall vortex produced in one segment (Γ_s = 1 there, 0
/// elsewhere) is carried along the radial flow and decays — downstream segments see it,
/// upstream ones do not, and reversing U_R reverses the direction. The steady profile decays
/// downstream by the upwind ratio 1/(1 + Δr/L) per segment, the first-order approximation
/// of the continuous solution's exp(−Δr/L), L = |U_R| T_v (asserted to the upwind error
/// (Δr/L)²/2 of one segment).
#[test]
fn radial_coupling_convects_the_stall_vortex_downstream() {
    let r = stall_rotor();
    assert_eq!(r.params.radial_coupling, RadialCoupling::Convect);
    let p = r.params.stall.clone().unwrap();
    let inp = RotorInputs::default();
    let mut ws = r.workspace();
    let mut st = r.initial_state(&inp, 0.0, &mut ws);
    assert_eq!(st.vortex.len(), 40);
    let (u, b) = (150.0, 0.5 * r.params.geometry.chord);
    let dr = r.segments.dr[0];
    let decay = p.pulse_omega * u / b;
    for sign in [1.0, -1.0] {
        // U_R chosen so that Δr/L = 0.2 (L = U_R T_v, T_v = 1/decay).
        let ur = sign * decay * dr / 0.2;
        let c = &mut ws.lanes.record;
        c.stall_active.fill(true);
        c.speed.fill(u);
        c.ur.fill(ur);
        c.slow_down.fill(1.0);
        st.stall.fill(0.0);
        st.vortex.fill(0.0);
        st.stall[4 * N_STALL + 4] = 1.0; // blade 1, segment 5
        for _ in 0..2000 {
            let start = st.vortex.clone();
            r.convect_vortex(&p, &start, &mut st, 1e-5, &mut ws);
        }
        let g = &st.vortex[0..10];
        println!("U_R {ur:+.0} m/s: g = {g:.4?}");
        let (down, up): (Vec<usize>, Vec<usize>) = if sign > 0.0 {
            ((5..10).collect(), (0..4).collect())
        } else {
            ((0..4).rev().collect(), (5..10).collect())
        };
        assert!(up.iter().all(|&k| g[k] == 0.0), "nothing upstream");
        // In the source segment the balance of relaxation and outflow:
        // g = (Δr/L)/(1 + Δr/L) = 1/6.
        assert!((g[4] - 1.0 / 6.0).abs() < 1e-9);
        let mut prev = g[4];
        for &k in &down {
            let ratio = g[k] / prev;
            assert!((ratio - 1.0 / 1.2).abs() < 1e-9, "{ratio}");
            assert!((ratio - (-0.2f64).exp()).abs() < 0.2f64.powi(2) / 2.0);
            prev = g[k];
        }
        // The other blades carry nothing.
        assert!(st.vortex[10..].iter().all(|&x| x == 0.0));
    }
}

/// Without the convect option the rotor carries no vortex field and each section's own
/// secondary-stall lift is its loss (the strip model).
#[test]
fn no_vortex_field_without_convection() {
    let mut r = stall_rotor();
    r.params.radial_coupling = RadialCoupling::SweepOnly;
    let inp = RotorInputs::default();
    let mut ws = r.workspace();
    let st = r.initial_state(&inp, 0.0, &mut ws);
    assert!(st.vortex.is_empty());
}

/// The section kernel is compiled per instruction set and the version chosen at run time
/// (kernel.rs): the baseline x86-64 build (the kernel inlined here, into a function without
/// target features) and the dispatched one (AVX2 where the CPU has it) must give
/// the same bits — every lane does the same IEEE operations, and Rust never contracts to FMA.
/// Checked where every path of the kernel runs: retreating-side stall with the high-thrust
/// pitch law, the leading-edge vortex and the convected vortex on, sections outside the stall
/// layer, structural inputs, and blades of one run of lanes (20) and of two (45 > LANES).
#[test]
fn kernel_versions_agree_bitwise() {
    use super::lanes::Lanes;
    let t = AirfoilTable::from_str("naca0012.csv", include_str!("../../resources/naca0012.csv"))
        .unwrap();
    for segments in [20, 45] {
        let mut p = RotorParams::nasa_langley(4, segments);
        p.inflow = InflowModel::PetersHe(inflow::PetersHe::new(4));
        let stall: crate::section::StallParams =
            serde_json::from_str(include_str!("../../resources/naca0012_stall.json")).unwrap();
        assert!(stall.lev, "the section default switches the vortex on");
        p.stall = Some(stall);
        let rotor = Rotor::new(p, t.clone());
        let inp = RotorInputs::high_thrust_pitch_law();
        let mut ws = rotor.workspace();
        let n = 4 * segments;
        let mut e = ElasticInputs::zeros(n);
        for i in 0..n {
            let s = (0.37 * i as f64).sin();
            e.twist[i] = 0.01 * s;
            e.twist_rate[i] = 0.3 * s;
            e.v_normal[i] = 0.5 * s;
            e.v_inplane[i] = -0.2 * s;
        }
        ws.set_elastic(&e);
        let mut st = rotor.initial_state(&inp, 0.0, &mut ws);
        let rev = 2.0 * PI / inp.omega;
        for _ in 0..135 {
            rotor.advance(&inp, &mut st, rev / 90.0, &mut ws).unwrap();
        }
        let mut a = ws.sections.clone();
        let mut b = ws.sections.clone();
        let (mut la, mut lb) = (Box::<Lanes>::default(), Box::<Lanes>::default());
        let ta = kernel::eval_sections(
            &rotor,
            &inp,
            &st.x,
            st.stall_view(),
            &ws.elastic,
            &mut a,
            &mut la,
        );
        let tb = rotor.eval_sections_lanes(
            &inp,
            &st.x,
            st.stall_view(),
            &ws.elastic,
            &mut b,
            &mut lb,
            true,
        );
        // Debug prints each f64 in its shortest round-trip form: equal strings, equal bits.
        assert_eq!(format!("{ta:?}"), format!("{tb:?}"), "{segments} segments");
        for (i, (x, y)) in a.iter().zip(b.iter()).enumerate() {
            assert_eq!(
                format!("{x:?}"),
                format!("{y:?}"),
                "{segments} segments, section {i}"
            );
        }
        // The case does reach every path.
        assert!(
            a.iter().any(|s| s.stall_active),
            "no section in the stall layer"
        );
        assert!(
            a.iter().any(|s| !s.stall_active),
            "every section in the stall layer"
        );
        assert!(st.events.iter().any(|e| e.pulses > 0), "no secondary pulse");
        assert!(st.lev.iter().any(|&v| v != 0.0), "no leading-edge vortex");
    }
}

/// `outputs` hands its section results over instead of copying them: reading the outputs every
/// step, twice at the same state, or never gives the same states bit for bit, and two reads at
/// one state the same outputs (the second read evaluates again: its results went to the first).
/// On the high-thrust pitch law with the section stall parameters (leading-edge vortex) and the
/// convected vortex, so that the stall layer — which reads the kernel's columns, not the lent
/// results — moves filters, events, pulses and vortices.
#[test]
fn outputs_hand_over_the_results_without_changing_the_run() {
    let r = section_stall_rotor(true);
    assert_eq!(r.params.radial_coupling, RadialCoupling::Convect);
    let inp = RotorInputs::high_thrust_pitch_law();
    let h = 2.0 * PI / inp.omega / 90.0;
    let run = |reads: usize| {
        let mut ws = r.workspace();
        let mut s = r.initial_state(&inp, 0.0, &mut ws);
        let (mut a, mut b) = (RotorOutputs::default(), RotorOutputs::default());
        for k in 0..270 {
            r.advance(&inp, &mut s, h, &mut ws).unwrap();
            if reads >= 1 {
                r.outputs(&inp, &s, &mut ws, &mut a);
            }
            if reads == 2 {
                r.outputs(&inp, &s, &mut ws, &mut b);
                assert_eq!(format!("{a:?}"), format!("{b:?}"), "step {k}");
            }
        }
        r.outputs(&inp, &s, &mut ws, &mut a);
        assert!(s.events.iter().any(|e| e.pulses > 0), "no secondary pulse");
        assert!(s.lev.iter().any(|&v| v != 0.0), "no leading-edge vortex");
        assert!(
            a.sections.iter().any(|s| !s.stall_active),
            "no section out of the layer"
        );
        (format!("{s:?}"), format!("{a:?}"))
    };
    let never = run(0);
    assert!(
        run(1) == never,
        "reading the outputs every step changed the run"
    );
    assert!(
        run(2) == never,
        "reading the outputs twice a step changed the run"
    );
    // A step evaluates without the section results: the outputs at the state it started from
    // (its cached evaluation) evaluate again, and equal those read before the step (in a second
    // workspace driven the same way, so that the sections out of the stall layer report the
    // same last stall-layer values).
    let (mut w1, mut w2) = (r.workspace(), r.workspace());
    let mut s1 = r.initial_state(&inp, 0.0, &mut w1);
    let mut s2 = r.initial_state(&inp, 0.0, &mut w2);
    for _ in 0..120 {
        r.advance(&inp, &mut s1, h, &mut w1).unwrap();
        r.advance(&inp, &mut s2, h, &mut w2).unwrap();
    }
    let (mut a, mut b) = (RotorOutputs::default(), RotorOutputs::default());
    r.outputs(&inp, &s2, &mut w2, &mut b);
    let before = s1.clone();
    r.advance(&inp, &mut s1, h, &mut w1).unwrap();
    r.outputs(&inp, &before, &mut w1, &mut a);
    assert!(a.sections.iter().any(|s| s.stall_active));
    assert!(a.sections.iter().any(|s| !s.stall_active));
    assert_eq!(format!("{a:?}"), format!("{b:?}"));
}

/// A step that vouches for its start state (`advance_into_vouched`, the FMU's step after
/// reading the outputs there) is the step that compares it, bit for bit: with the outputs read
/// every step, with the collective changed at some communication points (the shifted-history
/// restart evaluates with the old inputs from the cache) and with the stall layer, secondary
/// pulses, the leading-edge vortex and the convected vortex all moving.
#[test]
fn a_vouched_step_is_the_compared_step() {
    let r = section_stall_rotor(true);
    let inp0 = RotorInputs::high_thrust_pitch_law();
    let h = 2.0 * PI / inp0.omega / 90.0;
    let (mut w1, mut w2, mut w3) = (r.workspace(), r.workspace(), r.workspace());
    w3.keep_only_vouched_evaluations();
    let mut s1 = r.initial_state(&inp0, 0.0, &mut w1);
    let mut s2 = r.initial_state(&inp0, 0.0, &mut w2);
    let mut s3 = r.initial_state(&inp0, 0.0, &mut w3);
    let mut o = [(); 3].map(|_| RotorOutputs::default());
    r.outputs(&inp0, &s1, &mut w1, &mut o[0]);
    r.outputs(&inp0, &s2, &mut w2, &mut o[1]);
    r.outputs(&inp0, &s3, &mut w3, &mut o[2]);
    let mut inp = inp0;
    // The vouched steps as the FMU makes them: into a scratch state, then swapped in.
    let mut next = RotorState::default();
    for k in 0..270 {
        if k % 3 == 0 {
            inp.collective = inp0.collective + 0.01 * (0.3 * k as f64).sin();
        }
        r.advance(&inp, &mut s1, h, &mut w1).unwrap();
        for (s, w) in [(&mut s2, &mut w2), (&mut s3, &mut w3)] {
            r.advance_into_vouched(&inp, s, &mut next, h, w).unwrap();
            std::mem::swap(s, &mut next);
        }
        r.outputs(&inp, &s1, &mut w1, &mut o[0]);
        r.outputs(&inp, &s2, &mut w2, &mut o[1]);
        r.outputs(&inp, &s3, &mut w3, &mut o[2]);
        for (s, out, name) in [
            (&s2, &o[1], "vouched"),
            (&s3, &o[2], "vouched, light cache"),
        ] {
            assert_eq!(
                format!("{s1:?}"),
                format!("{s:?}"),
                "{name}: state, step {k}"
            );
            assert_eq!(
                format!("{:?}", o[0]),
                format!("{out:?}"),
                "{name}: outputs, step {k}"
            );
        }
    }
    assert!(s2.events.iter().any(|e| e.pulses > 0), "no secondary pulse");
    assert!(s2.lev.iter().any(|&v| v != 0.0), "no leading-edge vortex");
}

/// A cache that keeps no stall-layer arrays (`keep_only_vouched_evaluations`) never takes a
/// state whose x matches for the stored one when nobody vouched for it: with a stall filter
/// moved and x unchanged, the outputs are those of the moved state (a fresh workspace's), not
/// the cached ones.
#[test]
fn a_light_cache_evaluates_an_unvouched_state_again() {
    let r = section_stall_rotor(false);
    let inp = RotorInputs::high_thrust_pitch_law();
    let mut ws = r.workspace();
    ws.keep_only_vouched_evaluations();
    let mut s = r.initial_state(&inp, 0.0, &mut ws);
    let h = 2.0 * PI / inp.omega / 90.0;
    for _ in 0..30 {
        r.advance(&inp, &mut s, h, &mut ws).unwrap();
    }
    let (mut before, mut after, mut fresh) = (
        RotorOutputs::default(),
        RotorOutputs::default(),
        RotorOutputs::default(),
    );
    r.outputs(&inp, &s, &mut ws, &mut before);
    s.stall[0] += 0.05; // Γ_L of the first section
    r.outputs(&inp, &s, &mut ws, &mut after);
    r.outputs(&inp, &s, &mut r.workspace(), &mut fresh);
    assert_ne!(before.sections.cl[0], after.sections.cl[0]);
    assert_eq!(after.sections.cl[0], fresh.sections.cl[0]);
    assert_eq!(after.totals.thrust, fresh.totals.thrust);
}

/// A step that becomes non-finite names the state in words: its part of the model, and for the
/// stall states the filter, blade and segment (the first non-finite value is often a victim of
/// another part, so the index alone sent readers to the wrong place).
#[test]
fn a_non_finite_step_names_the_state() {
    let l = StateLayout::with_flap(15, 4);
    assert_eq!(l.describe(0), "the azimuth");
    assert_eq!(l.describe(1), "inflow state 1 of 15");
    assert_eq!(l.describe(15), "inflow state 15 of 15");
    assert_eq!(l.describe(16), "the flap angle of blade 1");
    assert_eq!(l.describe(23), "the flap rate of blade 4");
    assert_eq!(
        params::describe_stall_state(6 * 21 + 4, 20),
        "stall state Γ_s of blade 2, segment 2"
    );
    // A step from a state with a non-finite inflow state fails and says which.
    let r = section_stall_rotor(true);
    let inp = RotorInputs::high_thrust_pitch_law();
    let mut ws = r.workspace();
    let mut s = r.initial_state(&inp, 0.0, &mut ws);
    s.x[r.layout.inflow + 2] = f64::NAN;
    let e = r.advance(&inp, &mut s, 1e-4, &mut ws).unwrap_err();
    let msg = e.to_string();
    assert!(msg.contains("inflow state"), "{msg}");
}
