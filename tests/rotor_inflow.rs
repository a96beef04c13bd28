//! The rotor's inflow models against momentum theory (hover), Glauert (forward flight) and the
//! NASA Langley laser-velocimeter inflow (rotor-inflow.md §6–7). Run with `--nocapture` for the
//! measured numbers.

use rotor_airloads::airfoil::AirfoilTable;
use rotor_airloads::rotor::inflow::{InflowModel, PetersHe, PittPeters, UniformInflow};
use rotor_airloads::rotor::{Rotor, RotorInputs, RotorOutputs, RotorParams};
use std::f64::consts::PI;

fn rotor(model: InflowModel) -> Rotor {
    let t =
        AirfoilTable::from_str("naca0012.csv", include_str!("../resources/naca0012.csv")).unwrap();
    let mut p = RotorParams::nasa_langley(4, 10);
    p.inflow = model;
    Rotor::new(p, t)
}

fn models() -> Vec<(&'static str, InflowModel)> {
    vec![
        ("uniform", InflowModel::Uniform(UniformInflow::default())),
        (
            "Pitt-Peters",
            InflowModel::PittPeters(PittPeters {
                m11: 128.0 / (75.0 * PI),
            }),
        ),
        ("Peters-He 10", InflowModel::PetersHe(PetersHe::new(3))),
        ("Peters-He 15", InflowModel::PetersHe(PetersHe::new(4))),
    ]
}

/// Revolution-averaged CT and λ_m over `revs` revolutions after `settle` revolutions.
fn averages(r: &Rotor, inp: &RotorInputs, settle: usize, revs: usize) -> (f64, f64) {
    let mut ws = r.workspace();
    let mut s = r.initial_state(inp, 0.0, &mut ws);
    let rev = 2.0 * PI / inp.omega;
    let n = 180;
    let h = rev / n as f64;
    let mut out = RotorOutputs::default();
    let (mut ct, mut lam) = (0.0, 0.0);
    for k in 0..(settle + revs) * n {
        r.advance(inp, &mut s, h, &mut ws).unwrap();
        if k >= settle * n {
            r.outputs(inp, &s, &mut ws, &mut out);
            ct += out.ct;
            lam += out.inflow_mean;
        }
    }
    let m = (revs * n) as f64;
    (ct / m, lam / m)
}

/// Hover: λ_m = √(C_T/2) within 0.5 % for the uniform and Pitt–Peters models (their mean
/// equation is momentum theory) and within 2 % for Peters–He (the finite radial expansion
/// leaves 0.4–1.2 %, rotor-inflow.md §7).
#[test]
fn hover_mean_inflow_is_momentum_theory() {
    let inp = RotorInputs::default();
    for (name, m) in models() {
        let r = rotor(m);
        let (ct, lam) = averages(&r, &inp, 4, 2);
        let ratio = lam / (ct / 2.0).sqrt();
        println!("hover {name}: CT {ct:.5}, lambda_m {lam:.5}, lambda_m/sqrt(CT/2) = {ratio:.4}");
        let tol = if name.starts_with("Peters-He") {
            0.02
        } else {
            0.005
        };
        assert!((ratio - 1.0).abs() < tol, "{name}: {ratio}");
    }
}

/// Forward flight, the NASA cases of rotor-inflow.md §6.2 (μ = 0.15, 0.23, 0.35 with the test
/// cyclic and collective): the mean inflow against Glauert's formula with the model's own C_T,
/// asserted for the uniform model, measured and printed for the others.
#[test]
fn forward_flight_mean_inflow_against_glauert() {
    let cases = [
        (28.50, -3.00, 9.37, 1.11, -3.23),
        (43.86, -3.04, 8.16, 1.52, -4.13),
        (66.75, -5.70, 9.20, 0.30, -6.80),
    ];
    for (name, m) in models() {
        let r = rotor(m);
        for (v, a_s, th0, th1c, th1s) in cases {
            let mut inp = RotorInputs {
                v_inf: v,
                shaft_angle: f64::to_radians(a_s),
                collective: f64::to_radians(th0),
                cyclic_cos: f64::to_radians(th1c),
                cyclic_sin: f64::to_radians(th1s),
                ..RotorInputs::default()
            };
            // Collective trimmed (secant) to the test C_T = 0.0064, as in §7.2: the mapped test
            // cyclic then leaves small hub moments.
            let target = 0.0064;
            let (mut t0, mut t1) = (inp.collective - 0.03, inp.collective);
            inp.collective = t0;
            let mut f0 = averages(&r, &inp, 6, 2).0 - target;
            let mut res = (0.0, 0.0);
            for _ in 0..8 {
                inp.collective = t1;
                res = averages(&r, &inp, 6, 2);
                let f1 = res.0 - target;
                if f1.abs() < 1e-6 {
                    break;
                }
                let t2 = t1 - f1 * (t1 - t0) / (f1 - f0);
                (t0, f0, t1) = (t1, f1, t2);
            }
            let (ct, lam) = res;
            let _ = th0;
            let tip = inp.omega * r.params.geometry.radius;
            let mu = inp.v_inplane() / tip;
            let lf = inp.v_through() / tip;
            // Glauert: λ_i = C_T / (2√(μ² + (λ_f + λ_i)²)), Newton.
            let mut li = 0.02;
            for _ in 0..50 {
                let s = (mu * mu + (lf + li).powi(2)).sqrt();
                let f = li - ct / (2.0 * s);
                let df = 1.0 + ct * (lf + li) / (2.0 * s.powi(3));
                li -= f / df;
            }
            let err = lam / li - 1.0;
            println!(
                "{name} mu {mu:.3}: theta0 {:.3} deg, CT {ct:.5}, lambda_m {lam:.5}, Glauert {li:.5}, error {:+.2} %",
                inp.collective.to_degrees(),
                100.0 * err
            );
            // The uniform model's equilibrium is Glauert's equation itself (to the 4/rev ripple
            // of C_T). Pitt–Peters and Peters–He couple λ_m to the hub moments that the rigid
            // rotor with the test cyclic carries; their differences are reported here and
            // still under study (open issue on the 3-D rotor: Peters–He is 7 % above the
            // §7.2 oracle λ_m at μ = 0.15), so only the uniform model is asserted.
            if name == "uniform" {
                assert!(err.abs() < 0.005, "{name} mu {mu}: {err}");
            }
        }
    }
}

/// The §7.2 forward-flight oracle, reproduced with the oracle's own assumptions: linear lift
/// a = 5.73/rad, C_d0 = 0.01, no stall or unsteady terms, 60 radial segments, steady solution of
/// the azimuth-averaged loads (our initial state), Q_p = 4, collective at the oracle's trimmed
/// value: C_T = 0.0064 within 2 % and λ_m within 1 % (the tolerance §7.2 gives) at μ = 0.15 and
/// 0.23, 3 % at μ = 0.35 (see the comment below).
#[test]
fn peters_he_reproduces_the_forward_flight_oracle() {
    let mut text = String::from("alpha_deg,CL,CD,CM\n");
    for k in -180..=180 {
        let a = k as f64;
        // linear in the range the rotor uses, a flat-plate-like closure outside (not reached)
        let cl = if a.abs() <= 30.0 {
            5.73 * a.to_radians()
        } else {
            5.73 * 30f64.to_radians() * a.signum() * ((180.0 - a.abs()) / 150.0)
        };
        text += &format!("{a},{cl},0.01,0\n");
    }
    let t = AirfoilTable::from_str("linear.csv", &text).unwrap();
    let mut p = RotorParams::nasa_langley(4, 60);
    p.inflow = InflowModel::PetersHe(PetersHe::new(4));
    p.unsteady_sections = false;
    let r = Rotor::new(p, t);
    // (V, α_s, θ_0 trimmed, θ_1c, θ_1s, λ_m of the oracle)
    let cases = [
        (28.50, -3.00, 7.025, 1.11, -3.23, 0.02148),
        (43.86, -3.04, 7.017, 1.52, -4.13, 0.01268),
        (66.75, -5.70, 9.530, 0.30, -6.80, 0.00981),
    ];
    for (v, a_s, th0, th1c, th1s, lam_oracle) in cases {
        let inp = RotorInputs {
            v_inf: v,
            shaft_angle: f64::to_radians(a_s),
            collective: f64::to_radians(th0),
            cyclic_cos: f64::to_radians(th1c),
            cyclic_sin: f64::to_radians(th1s),
            ..RotorInputs::default()
        };
        let mut ws = r.workspace();
        let s = r.initial_state(&inp, 0.0, &mut ws);
        let mut out = RotorOutputs::default();
        let mut ct = 0.0;
        let n = 72;
        for k in 0..n {
            let mut sk = s.clone();
            sk.x[0] = 2.0 * PI / 4.0 * k as f64 / n as f64;
            r.outputs(&inp, &sk, &mut ws, &mut out);
            ct += out.ct / n as f64;
        }
        println!(
            "oracle V = {v}: CT {ct:.5} (0.0064), lambda_m {:.5} ({lam_oracle})",
            out.inflow_mean
        );
        // μ = 0.35 has a reverse-flow region (r̄ < 0.35|sin ψ|) whose treatment the oracle does
        // not state (ours: the table's closure beyond ±30°, quasi-steady); it moves C_T by
        // 1.6 % and λ_m by 2 % there, so that case gets 3 %.
        let tol = if v > 60.0 { 0.03 } else { 0.01 };
        assert!((ct / 0.0064 - 1.0).abs() < 0.02, "{ct}");
        assert!(
            (out.inflow_mean / lam_oracle - 1.0).abs() < tol,
            "{} vs {lam_oracle}",
            out.inflow_mean
        );
    }
}
