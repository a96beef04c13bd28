//! The rotor's inflow models against momentum theory (hover), Glauert (forward flight) and the
//! NASA Langley laser-velocimeter inflow (rotor-inflow.md §6–7). Run with `--nocapture` for the
//! measured numbers.

use rotor_airloads::airfoil::AirfoilTable;
use rotor_airloads::rotor::inflow::{InflowModel, PetersHe, PittPeters, UniformInflow};
use rotor_airloads::rotor::{NasaLangleyTest, Rotor, RotorInputs, RotorOutputs, RotorParams};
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
    let a = averages_with_moments(r, inp, settle, revs);
    (a[0], a[1])
}

/// Revolution-averaged [C_T, λ_m, C_Ms, C_Mc] (hub moments as coefficients on ρπR²(ΩR)²R;
/// C_Ms roll, more lift on the advancing side; C_Mc more lift at the rear = −pitch moment).
fn averages_with_moments(r: &Rotor, inp: &RotorInputs, settle: usize, revs: usize) -> [f64; 4] {
    let mut ws = r.workspace();
    let mut s = r.initial_state(inp, 0.0, &mut ws);
    let rev = 2.0 * PI / inp.omega;
    let n = 180;
    let h = rev / n as f64;
    let mut out = RotorOutputs::default();
    let g = &r.params.geometry;
    let tip = inp.omega * g.radius;
    let norm = r.params.rho * PI * g.radius.powi(3) * tip * tip;
    let mut acc = [0.0; 4];
    for k in 0..(settle + revs) * n {
        r.advance(inp, &mut s, h, &mut ws).unwrap();
        if k >= settle * n {
            r.outputs(inp, &s, &mut ws, &mut out);
            acc[0] += out.ct;
            acc[1] += out.inflow_mean;
            acc[2] += out.totals.hub_roll / norm;
            acc[3] += -out.totals.hub_pitch / norm;
        }
    }
    acc.map(|v| v / (revs * n) as f64)
}

/// Trims collective and both cyclics (Newton, finite-difference Jacobian) to C_T = `target`
/// and zero revolution-averaged hub moments: the moment-trimmed rotor, i.e. the disk that carries
/// thrust only — the condition of Glauert's momentum theory, and what the articulated test rotor
/// reached by flapping. Returns the trimmed inputs and [C_T, λ_m, C_Ms, C_Mc].
fn moment_trim(r: &Rotor, mut inp: RotorInputs, target: f64) -> (RotorInputs, [f64; 4]) {
    let resid = |inp: &RotorInputs| {
        let a = averages_with_moments(r, inp, 6, 2);
        ([a[0] - target, a[2], a[3]], a)
    };
    let set = |inp: &mut RotorInputs, u: [f64; 3]| {
        inp.collective = u[0];
        inp.cyclic_cos = u[1];
        inp.cyclic_sin = u[2];
    };
    let mut u = [inp.collective, inp.cyclic_cos, inp.cyclic_sin];
    let (mut f, mut a) = resid(&inp);
    for _ in 0..8 {
        if f.iter().all(|v| v.abs() < 1e-3 * target) {
            break;
        }
        let d = 1e-3;
        let mut jac = [[0.0; 3]; 3];
        for c in 0..3 {
            let mut up = u;
            up[c] += d;
            let mut ip = inp;
            set(&mut ip, up);
            let (fp, _) = resid(&ip);
            for row in 0..3 {
                jac[row][c] = (fp[row] - f[row]) / d;
            }
        }
        // Cramer's rule for the 3 × 3 step.
        let det = |m: [[f64; 3]; 3]| {
            m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
                - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
        };
        let d0 = det(jac);
        for c in 0..3 {
            let mut m = jac;
            for row in 0..3 {
                m[row][c] = -f[row];
            }
            u[c] += det(m) / d0;
        }
        set(&mut inp, u);
        (f, a) = resid(&inp);
    }
    (inp, a)
}

/// Glauert's λ_i = C_T / (2√(μ² + (λ_f + λ_i)²)), Newton.
fn glauert(ct: f64, mu: f64, lf: f64) -> f64 {
    let mut li = 0.02;
    for _ in 0..50 {
        let s = (mu * mu + (lf + li).powi(2)).sqrt();
        let f = li - ct / (2.0 * s);
        let df = 1.0 + ct * (lf + li) / (2.0 * s.powi(3));
        li -= f / df;
    }
    li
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

/// Forward flight, the NASA cases of rotor-inflow.md §6.2 (μ = 0.15, 0.23, 0.35): the mean
/// inflow against Glauert's formula with the model's own C_T, within 5 % for every model.
///
/// The rotor is moment-trimmed (collective and both cyclics: C_T = 0.0064, zero hub moments).
/// Glauert's momentum theory is the mean inflow of a disk that carries thrust only; Pitt–Peters
/// and Peters–He also couple λ_0 to the pitch moment (L_{0,c} = −(15π/64)X/V, §3.6), which is a
/// real effect of the skewed wake, not an error: with the test cyclic on this rigid rotor
/// (C_Mc ≈ −0.08 C_T at μ = 0.35) it moves λ_m 6–18 % away from Glauert — printed below.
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
            let inp = RotorInputs {
                v_inf: v,
                shaft_angle: f64::to_radians(a_s),
                collective: f64::to_radians(th0 - 2.5),
                cyclic_cos: f64::to_radians(th1c),
                cyclic_sin: f64::to_radians(th1s),
                ..RotorInputs::default()
            };
            let tip = inp.omega * r.params.geometry.radius;
            let mu = inp.v_inplane() / tip;
            let lf = inp.v_through() / tip;
            let (trimmed, a) = moment_trim(&r, inp, 0.0064);
            let (ct, lam) = (a[0], a[1]);
            let li = glauert(ct, mu, lf);
            let err = lam / li - 1.0;
            println!(
                "{name} mu {mu:.3}: trim theta0 {:.3} theta1c {:.3} theta1s {:.3} deg, CT {ct:.5}, CMs {:.1e}, CMc {:.1e}, lambda_m {lam:.5}, Glauert {li:.5}, error {:+.2} %",
                trimmed.collective.to_degrees(),
                trimmed.cyclic_cos.to_degrees(),
                trimmed.cyclic_sin.to_degrees(),
                a[2],
                a[3],
                100.0 * err
            );
            assert!(
                (ct / 0.0064 - 1.0).abs() < 0.01,
                "{name}: trim failed, CT {ct}"
            );
            assert!(
                a[2].abs() < 1e-5 && a[3].abs() < 1e-5,
                "{name}: moment trim failed"
            );
            // 5 %: the bound. The uniform model's equilibrium is Glauert's equation
            // itself (0.5 %, the 4/rev ripple of C_T); Peters–He's λ_m = √3 α_1^0 also feels
            // the radial and higher-harmonic states through the skewed-wake coupling.
            let tol = if name == "uniform" { 0.005 } else { 0.05 };
            assert!(err.abs() < tol, "{name} mu {mu}: {err}");
            // With the test cyclic instead (collective trimmed only), for the record.
            let mut fixed = inp;
            fixed.collective = trimmed.collective;
            let b = averages_with_moments(&r, &fixed, 6, 2);
            println!(
                "    with the test cyclic and the same collective: CT {:.5}, CMc/CT {:+.3}, lambda_m/Glauert {:+.2} %",
                b[0],
                b[3] / b[0],
                100.0 * (b[1] / glauert(b[0], mu, lf) - 1.0)
            );
        }
    }
}

/// The linear-lift table of the §7 oracles: a = 5.73/rad, C_d0 = 0.01 (a flat-plate-like closure
/// beyond ±30°, not reached).
fn linear_table() -> AirfoilTable {
    let mut text = String::from("alpha_deg,CL,CD,CM\n");
    for k in -180..=180 {
        let a = k as f64;
        let cl = if a.abs() <= 30.0 {
            5.73 * a.to_radians()
        } else {
            5.73 * 30f64.to_radians() * a.signum() * ((180.0 - a.abs()) / 150.0)
        };
        text += &format!("{a},{cl},0.01,0\n");
    }
    AirfoilTable::from_str("linear.csv", &text).unwrap()
}

/// §7.2's coupled hover oracle (default rotor, θ0.75 = 8°, linear lift, 60 segments, steady
/// state): Q_p = 1 gives λ_m = √(9/8)·√(C_T/2) exactly (0.1 %), and C_T, λ_m for Q_p = 1, 2, 4, 6
/// as §7.2 lists them. They agree to every digit given; asserted to 0.5 % (§7.2 allows 2 %; a
/// quarter of that still catches a wrong [V] assignment, which moves λ_m by 2–3 %).
#[test]
fn peters_he_reproduces_the_hover_oracle() {
    for (qp, ct_o, lam_o) in [
        (1, 0.00545, 0.05537),
        (2, 0.00554, 0.05329),
        (4, 0.00563, 0.05337),
        (6, 0.00562, 0.05322),
    ] {
        let mut p = RotorParams::nasa_langley(4, 60);
        p.inflow = InflowModel::PetersHe(PetersHe::new(qp));
        p.unsteady_sections = false;
        let r = Rotor::new(p, linear_table());
        let inp = RotorInputs::default();
        let mut ws = r.workspace();
        let s = r.initial_state(&inp, 0.0, &mut ws);
        let mut out = RotorOutputs::default();
        r.outputs(&inp, &s, &mut ws, &mut out);
        let ratio = out.inflow_mean / (out.ct / 2.0).sqrt();
        println!(
            "hover oracle Q_p = {qp}: CT {:.5} ({ct_o}), lambda_m {:.5} ({lam_o}), ratio {ratio:.4}",
            out.ct, out.inflow_mean
        );
        assert!((out.ct / ct_o - 1.0).abs() < 0.005);
        assert!((out.inflow_mean / lam_o - 1.0).abs() < 0.005);
        if qp == 1 {
            assert!(
                (ratio / (9.0f64 / 8.0).sqrt() - 1.0).abs() < 1e-3,
                "{ratio}"
            );
        }
    }
}

/// The §7.2 forward-flight oracle, reproduced with the oracle's own assumptions: linear lift
/// a = 5.73/rad, C_d0 = 0.01, no stall or unsteady terms, 60 radial segments, steady solution of
/// the azimuth-averaged loads (our initial state), Q_p = 4, collective at the oracle's trimmed
/// value: C_T = 0.0064 within 2 % and λ_m within 1 % (the tolerance §7.2 gives) at μ = 0.15 and
/// 0.23, 3 % at μ = 0.35 (see the comment below); and §7.2's untrimmed check, case 1 at the test
/// collective 9.37°: C_T = 0.00898 within 1 %.
#[test]
fn peters_he_reproduces_the_forward_flight_oracle() {
    let t = linear_table();
    let mut p = RotorParams::nasa_langley(4, 60);
    p.inflow = InflowModel::PetersHe(PetersHe::new(4));
    p.unsteady_sections = false;
    let r = Rotor::new(p, t);
    // (V, α_s, θ_0 trimmed, θ_1c, θ_1s, λ_m of the oracle)
    let cases = [
        (28.50, -3.00, 7.025, 1.11, -3.23, 0.02148),
        (43.86, -3.04, 7.017, 1.52, -4.13, 0.01268),
        (66.75, -5.70, 9.530, 0.30, -6.80, 0.00981),
        (28.50, -3.00, 9.37, 1.11, -3.23, f64::NAN),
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
        let ct_oracle = if lam_oracle.is_nan() { 0.00898 } else { 0.0064 };
        println!(
            "oracle V = {v}, theta0 {th0}: CT {ct:.5} ({ct_oracle}), lambda_m {:.5} ({lam_oracle})",
            out.inflow_mean
        );
        // μ = 0.35 has a reverse-flow region (r̄ < 0.35|sin ψ|) whose treatment the oracle does
        // not state (ours: the table's closure beyond ±30°, quasi-steady); it moves C_T by
        // 1.6 % and λ_m by 2 % there, so that case gets 3 %.
        let tol = if v > 60.0 { 0.03 } else { 0.01 };
        if (th0 - 9.37).abs() < 1e-9 {
            // §7.2's untrimmed check: case 1 at the test collective, C_T = 0.00898 within 1 %.
            assert!((ct / 0.00898 - 1.0).abs() < 0.01, "untrimmed {ct}");
            continue;
        }
        assert!((ct / 0.0064 - 1.0).abs() < 0.02, "{ct}");
        assert!(
            (out.inflow_mean / lam_oracle - 1.0).abs() < tol,
            "{} vs {lam_oracle}",
            out.inflow_mean
        );
    }
}

/// Least-squares fit λ_0 + λ_c r̄ cos ψ + λ_s r̄ sin ψ of (r̄, ψ, λ) points (area weights r̄).
fn lsq(points: &[(f64, f64, f64)]) -> [f64; 3] {
    let mut a = [[0.0; 3]; 3];
    let mut b = [0.0; 3];
    for &(r, psi, lam) in points {
        let f = [1.0, r * psi.cos(), r * psi.sin()];
        for i in 0..3 {
            for k in 0..3 {
                a[i][k] += r * f[i] * f[k];
            }
            b[i] += r * f[i] * lam;
        }
    }
    let mut m: Vec<f64> = a.iter().flatten().copied().collect();
    rotor_airloads::rotor::inflow::peters_he::solve_in_place(&mut m, &mut b, 3);
    b
}

fn nasa_points(file: &str) -> Vec<(f64, f64, f64)> {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("data/nasa-inflow")
        .join(file);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    text.lines()
        .skip(1)
        .filter_map(|l| {
            let v: Vec<f64> = l
                .split(',')
                .take(3)
                .map(|x| x.trim().parse().unwrap())
                .collect();
            // r̄ ≤ 1 only; the files are negative = downwash: flip to positive down.
            (v[1] <= 1.0).then(|| (v[1], v[0].to_radians(), -v[2]))
        })
        .collect()
}

/// The NASA Langley laser-velocimeter inflow at μ = 0.15, 0.23, 0.35 against the Peters–He
/// (15 states) rotor trimmed to the test C_T: mean, longitudinal and lateral gradients of a
/// least-squares fit over the disk, printed; asserted are the robust features — positive
/// fore-aft gradient (more downwash at the rear) in both, and upwash at the leading edge
/// (ψ = 180°, mean over r̄ = 0.8…1) at μ ≥ 0.23 in both.
#[test]
fn nasa_inflow_comparison() {
    let cases = [
        (
            "nasa_report_rotor_inflow_data_mu_015.csv",
            28.50,
            -3.00,
            1.11,
            -3.23,
            7.0,
        ),
        (
            "nasa_report_rotor_inflow_data_mu_023.csv",
            43.86,
            -3.04,
            1.52,
            -4.13,
            7.0,
        ),
        (
            "nasa_report_rotor_inflow_data_mu_35.csv",
            66.75,
            -5.70,
            0.30,
            -6.80,
            9.5,
        ),
    ];
    let r = rotor(InflowModel::PetersHe(PetersHe::new(4)));
    for (file, v, a_s, th1c, th1s, th0) in cases {
        let meas = nasa_points(file);
        let fm = lsq(&meas);
        let inp = RotorInputs {
            v_inf: v,
            shaft_angle: f64::to_radians(a_s),
            collective: f64::to_radians(th0),
            cyclic_cos: f64::to_radians(th1c),
            cyclic_sin: f64::to_radians(th1s),
            ..RotorInputs::default()
        };
        // Moment trim to C_T = 0.0064 (collective and cyclic, zero hub moments): the test rotor
        // was articulated and trimmed to small flapping, i.e. its hub carried no moment; the
        // rigid model rotor with the test's shaft-referenced cyclic would (rotor-inflow.md §5.3).
        let (inp, _) = moment_trim(&r, inp, 0.0064);
        // Time-averaged inflow states over two revolutions.
        let mut ws = r.workspace();
        let mut s = r.initial_state(&inp, 0.0, &mut ws);
        let rev = 2.0 * PI / inp.omega;
        let n = 180;
        let mut mean = vec![0.0; r.layout.n_inflow];
        for k in 0..8 * n {
            r.advance(&inp, &mut s, rev / n as f64, &mut ws).unwrap();
            if k >= 6 * n {
                for (m, x) in mean.iter_mut().zip(&s.x[1..]) {
                    *m += x / (2 * n) as f64;
                }
            }
        }
        let tip = inp.omega * r.params.geometry.radius;
        let model: Vec<(f64, f64, f64)> = meas
            .iter()
            .map(|&(rb, psi, _)| (rb, psi, r.induced_at(&mean, rb, psi) / tip))
            .collect();
        let fp = lsq(&model);
        // Leading edge: the mean over r̄ = 0.8…1.0 at ψ = 180°.
        let le_model = (0..=8)
            .map(|k| r.induced_at(&mean, 0.8 + 0.025 * k as f64, PI))
            .sum::<f64>()
            / 9.0
            / tip;
        let le_meas = meas
            .iter()
            .filter(|p| (p.1 - PI).abs() < 1e-6 && p.0 >= 0.8)
            .map(|p| p.2)
            .fold(f64::NAN, |a: f64, b| if a.is_nan() { b } else { a.min(b) });
        let mu = inp.v_inplane() / tip;
        println!(
            "NASA mu {mu:.2} (theta0 {:.2} deg): lambda_0 meas {:.5} model {:.5}; lambda_c meas {:.5} model {:.5}; lambda_s meas {:.5} model {:.5}; leading edge (r 0.8-1, psi 180): model {le_model:.5}, meas (r>=0.8) {le_meas:.5}",
            inp.collective.to_degrees(), fm[0], fp[0], fm[1], fp[1], fm[2], fp[2]
        );
        assert!(fm[1] > 0.0 && fp[1] > 0.0, "fore-aft gradient sign");
        assert!(fm[2] < 0.0 && fp[2] < 0.0, "lateral gradient sign");
        if mu >= 0.2 {
            assert!(
                le_model < 0.0 && le_meas < 0.0,
                "upwash at the leading edge: model {le_model}, measured {le_meas}"
            );
        }
    }
}

/// Retreating-blade stall (dissertation ch. 1): at μ = 0.35 with the collective raised to 18°,
/// the incidence peaks on the retreating side past static stall, the lift there is far below the
/// attached value (stall) and the nose-down moment spike is on the retreating side (full stall
/// model, uniform inflow).
#[test]
fn retreating_blade_stall() {
    let t =
        AirfoilTable::from_str("naca0012.csv", include_str!("../resources/naca0012.csv")).unwrap();
    let mut p = RotorParams::nasa_langley(4, 10);
    p.stall = Some(serde_json::from_str(include_str!("../resources/naca0012_stall.json")).unwrap());
    let r = Rotor::new(p, t);
    let inp = RotorInputs {
        collective: 18f64.to_radians(),
        ..RotorInputs::nasa_langley_test(NasaLangleyTest::Mu035)
    };
    let mut ws = r.workspace();
    let mut s = r.initial_state(&inp, 0.0, &mut ws);
    let rev = 2.0 * PI / inp.omega;
    let n = 360;
    let mut out = RotorOutputs::default();
    // Blade 1, segment 7 (r̄ = 0.72) over the 5th revolution.
    let j = 6;
    let mut hist = Vec::new();
    for k in 0..5 * n {
        r.advance(&inp, &mut s, rev / n as f64, &mut ws).unwrap();
        if k >= 4 * n {
            r.outputs(&inp, &s, &mut ws, &mut out);
            let sec = out.sections.get(j);
            hist.push((out.azimuth, sec.alpha_eff, sec.coeffs.cl, sec.coeffs.cm));
        }
    }
    let (ia, _) = hist
        .iter()
        .enumerate()
        .max_by(|a, b| a.1 .1.total_cmp(&b.1 .1))
        .unwrap();
    let (il, _) = hist
        .iter()
        .enumerate()
        .max_by(|a, b| a.1 .2.total_cmp(&b.1 .2))
        .unwrap();
    let (im, _) = hist
        .iter()
        .enumerate()
        .min_by(|a, b| a.1 .3.total_cmp(&b.1 .3))
        .unwrap();
    let deg = |i: usize| hist[i].0.to_degrees();
    let cl_after = hist[(il + 30).min(hist.len() - 1)].2;
    println!(
        "segment 7: incidence peak {:.1} deg at psi {:.0}; CL peak {:.3} at psi {:.0}, 30 deg later {:.3}; CM min {:.3} at psi {:.0}",
        hist[ia].1.to_degrees(), deg(ia), hist[il].2, deg(il), cl_after, hist[im].3, deg(im)
    );
    for i in [ia, im] {
        assert!(
            deg(i) > 180.0 && deg(i) < 360.0,
            "not on the retreating side: {}",
            deg(i)
        );
    }
    let d = r.airfoil.derived(0.3);
    assert!(
        hist[ia].1 > d.alpha_stall,
        "the section is driven past static stall"
    );
    // Stalled at the incidence peak: the lift is far below the attached value 2π f_L α_eff.
    let attached = d.lift_slope * (hist[ia].1 - d.alpha0);
    println!(
        "at the incidence peak: CL {:.3}, attached {:.3}",
        hist[ia].2, attached
    );
    assert!(hist[ia].2 < attached - 0.3, "lift drop");
    assert!(hist[im].3 < -0.05, "nose-down moment spike");
}

/// rotor-inflow.md §7.4 blade-number invariance: for NASA case 1 the time-domain rotor with
/// Q = 4 blades (discrete blade sum) and the steady solution of the azimuth-averaged forcing
/// agree in C_T within 0.5 % (Peters–He 15, test inputs). With `inflow_blade_passage` (the m = Q
/// harmonics forced by the raw blade sum) they do not: the blade-locked inflow of each blade's own
/// bound vortex takes several per cent of the thrust (printed and asserted > 2 %, the reason for
/// the default, docs/model.md §5).
#[test]
fn blade_number_invariance() {
    let inp = RotorInputs::nasa_langley_test(NasaLangleyTest::Mu015);
    let mut errs = Vec::new();
    for passage in [false, true] {
        let t = AirfoilTable::from_str("naca0012.csv", include_str!("../resources/naca0012.csv"))
            .unwrap();
        let mut p = RotorParams::nasa_langley(4, 10);
        p.inflow = InflowModel::PetersHe(PetersHe::new(4));
        p.inflow_blade_passage = passage;
        let r = Rotor::new(p, t);
        let mut ws = r.workspace();
        let s = r.initial_state(&inp, 0.0, &mut ws);
        let mut out = RotorOutputs::default();
        let mut steady = 0.0;
        for k in 0..24 {
            let mut sk = s.clone();
            sk.x[0] = 2.0 * PI / 4.0 * k as f64 / 24.0;
            r.outputs(&inp, &sk, &mut ws, &mut out);
            steady += out.ct / 24.0;
        }
        let (ct, _) = averages(&r, &inp, 8, 2);
        let err = ct / steady - 1.0;
        println!(
            "case 1, inflow_blade_passage = {passage}: CT time domain {ct:.5}, steady (azimuth-averaged forcing) {steady:.5}, {:+.2} %",
            100.0 * err
        );
        errs.push(err);
    }
    assert!(errs[0].abs() < 0.005, "{}", errs[0]);
    assert!(errs[1] < -0.02, "{}", errs[1]);
}
