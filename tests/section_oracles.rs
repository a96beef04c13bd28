//! The attached-flow section model against the exact classical solutions
//! (airloads-2d.md §9): Theodorsen (frequency domain and time domain), Wagner, Isaacs, and the
//! static / quasi-steady limits. Run with `--nocapture` to see the measured errors.

use rotor_airloads::airfoil::AirfoilTable;
use rotor_airloads::section::oscillating::{first_harmonic, run, Motion};
use rotor_airloads::section::shed_wake::matrices;
use rotor_airloads::section::{AttachedParams, Section, ShedWake};
use std::f64::consts::PI;

// ---------- exact Theodorsen function from Bessel series (independent of the model) ----------

/// J_n(x) and Y_n(x) for n = 0, 1 by their power series (accurate to ~1e-13 for x ≤ 3).
fn bessel(x: f64) -> (f64, f64, f64, f64) {
    const GAMMA: f64 = 0.577_215_664_901_532_9;
    let h = x / 2.0;
    let (mut j0, mut j1) = (0.0, 0.0);
    let mut y0s = 0.0; // Σ_{m≥1} (−1)^{m+1} H_m (x²/4)^m/(m!)²
    let mut y1s = 0.0; // Σ_{m≥0} (−1)^m (H_m + H_{m+1}) (x/2)^{2m+1}/(m!(m+1)!)
    let mut fact_m = 1.0;
    let mut harm = 0.0;
    for m in 0..40 {
        if m > 0 {
            fact_m *= m as f64;
        }
        let sign = if m % 2 == 0 { 1.0 } else { -1.0 };
        let p = h.powi(2 * m);
        let hm1 = harm + 1.0 / (m as f64 + 1.0);
        j0 += sign * p / (fact_m * fact_m);
        j1 += sign * p * h / (fact_m * fact_m * (m as f64 + 1.0));
        if m > 0 {
            y0s += -sign * harm * p / (fact_m * fact_m);
        }
        y1s += sign * (harm + hm1) * p * h / (fact_m * fact_m * (m as f64 + 1.0));
        harm = hm1;
    }
    let l = (h).ln() + GAMMA;
    let y0 = 2.0 / PI * (l * j0 + y0s);
    let y1 = 2.0 / PI * l * j1 - 2.0 / (PI * x) - y1s / PI;
    (j0, j1, y0, y1)
}

#[derive(Clone, Copy, Debug)]
struct C(f64, f64);
impl C {
    fn mul(self, o: C) -> C {
        C(self.0 * o.0 - self.1 * o.1, self.0 * o.1 + self.1 * o.0)
    }
    fn div(self, o: C) -> C {
        let d = o.0 * o.0 + o.1 * o.1;
        C(
            (self.0 * o.0 + self.1 * o.1) / d,
            (self.1 * o.0 - self.0 * o.1) / d,
        )
    }
    fn add(self, o: C) -> C {
        C(self.0 + o.0, self.1 + o.1)
    }
    fn abs(self) -> f64 {
        self.0.hypot(self.1)
    }
    fn scale(self, s: f64) -> C {
        C(self.0 * s, self.1 * s)
    }
}

/// Theodorsen's C(k) = H1(2)/(H1(2) + i H0(2)), H(2)_n = J_n − i Y_n.
fn theodorsen(k: f64) -> C {
    let (j0, j1, y0, y1) = bessel(k);
    let h0 = C(j0, -y0);
    let h1 = C(j1, -y1);
    h1.div(h1.add(C(0.0, 1.0).mul(h0)))
}

/// Finite-state C_N(k) = 1 − ½ bᵀ (ikA + I)⁻¹ c ik (airloads-2d.md §9.1), solved in complex
/// arithmetic by Gaussian elimination.
fn finite_state_c(n: usize, k: f64) -> C {
    let (a, b, c) = matrices(n);
    // Real 2n×2n form of (ikA + I) x = c·ik.
    let mut m = vec![vec![0.0; 2 * n + 1]; 2 * n];
    for i in 0..n {
        for j in 0..n {
            let re = if i == j { 1.0 } else { 0.0 };
            let im = k * a[(i, j)];
            m[i][j] = re;
            m[i][n + j] = -im;
            m[n + i][j] = im;
            m[n + i][n + j] = re;
        }
        m[i][2 * n] = 0.0;
        m[n + i][2 * n] = k * c[i];
    }
    let sz = 2 * n;
    for col in 0..sz {
        let piv = (col..sz)
            .max_by(|&x, &y| m[x][col].abs().total_cmp(&m[y][col].abs()))
            .unwrap();
        m.swap(col, piv);
        for r in 0..sz {
            if r != col {
                let f = m[r][col] / m[col][col];
                let pivot_row = m[col].clone();
                for (x, p) in m[r][col..=sz].iter_mut().zip(&pivot_row[col..=sz]) {
                    *x -= f * p;
                }
            }
        }
    }
    let x: Vec<f64> = (0..sz).map(|i| m[i][sz] / m[i][i]).collect();
    let mut s = C(0.0, 0.0);
    for i in 0..n {
        s = s.add(C(x[i], x[n + i]).scale(0.5 * b[i]));
    }
    C(1.0 - s.0, -s.1)
}

fn flat_plate(n_states: usize, pivot: f64) -> Section {
    let table =
        AirfoilTable::from_str("naca0012.csv", include_str!("../resources/naca0012.csv")).unwrap();
    Section {
        attached: AttachedParams::flat_plate(pivot),
        wake: ShedWake::new(n_states),
        table,
        mach_ref: 0.0,
        stall: None,
    }
}

#[test]
fn theodorsen_function_from_bessel_series_matches_the_spec_table() {
    // airloads-2d.md §9.1 exact column (scipy hankel2): the oracle's own check.
    for (k, f, g) in [
        (0.05, 0.90901, -0.13064),
        (0.1, 0.83192, -0.17230),
        (0.2, 0.72758, -0.18862),
        (0.5, 0.59794, -0.15071),
        (1.0, 0.53943, -0.10027),
        (2.0, 0.51295, -0.05769),
        (0.01, 0.98242, -0.04565),
    ] {
        let c = theodorsen(k);
        assert!(
            (c.0 - f).abs() < 6e-6 && (c.1 - g).abs() < 6e-6,
            "k={k}: {c:?}"
        );
    }
}

#[test]
fn finite_state_frequency_response_matches_spec_and_theodorsen() {
    // §9.1: the implementation's matrices reproduce the C_N columns (to the 5 decimals given),
    // and |C_N − C| < 0.035 / 0.016 / 0.010 over 0.05 ≤ k ≤ 2 for N = 4 / 6 / 8.
    let table = [
        (
            0.05,
            [
                (0.94018, -0.14512),
                (0.90557, -0.14559),
                (0.89938, -0.13077),
            ],
        ),
        (
            0.1,
            [
                (0.83697, -0.20206),
                (0.81914, -0.16863),
                (0.83282, -0.16308),
            ],
        ),
        (
            0.2,
            [
                (0.71003, -0.19368),
                (0.73286, -0.17769),
                (0.73412, -0.18949),
            ],
        ),
        (
            0.5,
            [
                (0.60379, -0.13876),
                (0.60251, -0.15513),
                (0.59790, -0.14997),
            ],
        ),
        (
            1.0,
            [
                (0.54896, -0.09836),
                (0.53931, -0.10089),
                (0.54251, -0.09943),
            ],
        ),
    ];
    for (k, cols) in table {
        for (ni, n) in [4, 6, 8].iter().enumerate() {
            let c = finite_state_c(*n, k);
            assert!(
                (c.0 - cols[ni].0).abs() < 6e-6 && (c.1 - cols[ni].1).abs() < 6e-6,
                "N={n} k={k}: {c:?}"
            );
        }
    }
    for (n, bound) in [(4, 0.035), (6, 0.016), (8, 0.010)] {
        let mut worst: f64 = 0.0;
        for i in 0..=400 {
            let k = 0.05 * (2.0f64 / 0.05).powf(i as f64 / 400.0);
            let d = finite_state_c(n, k).add(theodorsen(k).scale(-1.0)).abs();
            worst = worst.max(d);
        }
        println!("max |C_N - C| over 0.05 <= k <= 2, N = {n}: {worst:.5}");
        assert!(worst < bound, "N={n}: {worst}");
    }
}

/// Exact Theodorsen lift for α = e^{ikτ} about the quarter chord, or h/b = e^{ikτ} (down):
/// C_L = π(h̄'' + α' − a α'') + 2π C(k)[h̄' + α + (½ − a) α'].
fn theodorsen_lift(k: f64, pitch: bool) -> C {
    let c = theodorsen(k);
    if pitch {
        let a = -0.5;
        let am = C(a * k * k, k).scale(PI); // π(α' − a α'') = π(ik + a k²)
        let circ = c.mul(C(1.0, (0.5 - a) * k)).scale(2.0 * PI);
        am.add(circ)
    } else {
        C(-PI * k * k, 0.0).add(c.mul(C(0.0, k)).scale(2.0 * PI))
    }
}

#[test]
fn theodorsen_exact_lift_matches_the_spec_table() {
    // §9.4 exact column.
    for (k, pitch, re, im) in [
        (0.05, true, 5.7486, -0.3782),
        (0.1, true, 5.3197, -0.2457),
        (0.2, true, 4.7457, 0.3575),
        (0.5, true, 3.8377, 2.5023),
        (0.1, false, 0.0768, 0.5227),
        (0.5, false, -0.3119, 1.8785),
    ] {
        let c = theodorsen_lift(k, pitch);
        assert!(
            (c.0 - re).abs() < 6e-5 && (c.1 - im).abs() < 6e-5,
            "k={k} pitch={pitch}: {c:?}"
        );
    }
}

/// Time-domain first harmonic of C_L for small pitch (about c/4) and plunge oscillations, N = 8:
/// within 1.5 % of the exact Theodorsen lift including apparent mass. The finite-state
/// approximation alone is |C_N − C| ≤ 0.0097 (≈1.1 % near k = 0.04); the rest of the budget
/// covers RK4 and the Fourier projection (both < 1e-5 here).
#[test]
fn theodorsen_time_domain_first_harmonic() {
    let amp = 1e-3;
    let spc = 720;
    for n in [4usize, 6, 8] {
        let mut worst: f64 = 0.0;
        for &k in &[0.05, 0.1, 0.2, 0.5, 1.0] {
            for pitch in [true, false] {
                let sec = flat_plate(n, 0.25);
                let mut m = Motion::pitch(0.0, 0.0, k);
                if pitch {
                    m.alpha_amp = amp;
                } else {
                    m.plunge_amp = amp;
                }
                // 30 cycles: the slowest wake mode (0.036 per s at N = 8) has decayed by e^{−7} at k = 1.
                let cycles = (30.0 * k.max(0.2)).ceil() as usize + 40;
                let rows = run(&sec, &m, cycles, spc);
                let (re, im) = first_harmonic(&rows, spc, k, |r| r.cl);
                // Motion is amp·sin kτ = Re(−i·amp·e^{ikτ}): divide by −i·amp.
                let got = C(re, im).div(C(0.0, -amp));
                let want = theodorsen_lift(k, pitch);
                let err = got.add(want.scale(-1.0)).abs() / want.abs();
                worst = worst.max(err);
                if n == 8 {
                    assert!(
                        err < 0.015,
                        "N=8 k={k} pitch={pitch}: got {got:?} want {want:?} err {err}"
                    );
                }
            }
        }
        println!(
            "Theodorsen first harmonic, N = {n}: worst relative error {:.3} %",
            100.0 * worst
        );
    }
}

/// Wagner: circulatory lift after a unit step in α, φ(s) = C_L,circ/(2πα). The implementation
/// reproduces the finite-state columns of §9.2 (to the 5 decimals given) and stays within 0.01
/// of the exact indicial function for s ≤ 20 at N = 8 (the Padé fit of the b_n is itself
/// 0.0025 off at worst there).
#[test]
fn wagner_indicial_lift() {
    let exact = [
        (0.0, 0.50000),
        (0.5, 0.55566),
        (1.0, 0.60061),
        (2.0, 0.66929),
        (5.0, 0.78820),
        (10.0, 0.87504),
        (20.0, 0.93665),
        (50.0, 0.97676),
        (100.0, 0.98906),
    ];
    let fs: [(usize, [f64; 9]); 3] = [
        (
            4,
            [
                0.51282, 0.56133, 0.60529, 0.67309, 0.78616, 0.88177, 0.96273, 0.99883, 1.00000,
            ],
        ),
        (
            6,
            [
                0.50102, 0.55790, 0.60198, 0.67170, 0.79128, 0.87215, 0.93432, 0.98933, 0.99948,
            ],
        ),
        (
            8,
            [
                0.50005, 0.55810, 0.60293, 0.67093, 0.78961, 0.87655, 0.93313, 0.97848, 0.99646,
            ],
        ),
    ];
    let alpha = 0.01;
    for (n, col) in fs {
        let sec = flat_plate(n, 0.25);
        let mut z = vec![0.0; n];
        let ev = rotor_airloads::section::stall::StallEvents::default();
        // Step in α at s = 0⁺ (u = 1, pivot at c/4 irrelevant: α' = 0 after the step).
        let inp = rotor_airloads::section::SectionInputs {
            alpha,
            u: 1.0,
            ..Default::default()
        };
        let ds = 1e-3;
        let mut s = 0.0;
        let mut worst_exact: f64 = 0.0;
        let mut worst_fs: f64 = 0.0;
        for (i, &(s_target, phi_exact)) in exact.iter().enumerate() {
            while s < s_target - 1e-9 {
                // RK4 on the wake states with constant W.
                let mut k1 = vec![0.0; n];
                let mut k2 = vec![0.0; n];
                let mut k3 = vec![0.0; n];
                let mut k4 = vec![0.0; n];
                let mut t = vec![0.0; n];
                sec.rhs(&z, &inp, &ev, 0.0, &mut k1);
                for j in 0..n {
                    t[j] = z[j] + 0.5 * ds * k1[j];
                }
                sec.rhs(&t, &inp, &ev, 0.0, &mut k2);
                for j in 0..n {
                    t[j] = z[j] + 0.5 * ds * k2[j];
                }
                sec.rhs(&t, &inp, &ev, 0.0, &mut k3);
                for j in 0..n {
                    t[j] = z[j] + ds * k3[j];
                }
                sec.rhs(&t, &inp, &ev, 0.0, &mut k4);
                for j in 0..n {
                    z[j] += ds / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
                }
                s += ds;
            }
            let phi = sec.outputs(&z, &inp, &ev).cl_circ / (2.0 * PI * alpha);
            worst_fs = worst_fs.max((phi - col[i]).abs());
            if s_target <= 20.0 {
                worst_exact = worst_exact.max((phi - phi_exact).abs());
            }
        }
        println!("Wagner, N = {n}: max |phi - exact| (s <= 20) = {worst_exact:.5}, max |phi - finite-state column| = {worst_fs:.1e}");
        assert!(worst_fs < 6e-6, "N={n}: {worst_fs}");
        if n == 8 {
            assert!(worst_exact < 0.01, "{worst_exact}");
        }
    }
}

/// Isaacs: constant α, U = U0(1 + λ sin ωt). L/(ρU0²b·2πα) sampled at ωt = 0, 45, …, 315°
/// over the 12th period, against the exact solution of §9.5: within 0.5 % of the peak at
/// every phase for N = 8 (the finite-state model is ≤ 0.25 % off there).
#[test]
fn isaacs_oscillating_free_stream() {
    let cases: [(f64, f64, [f64; 8]); 4] = [
        (
            0.4,
            0.2,
            [
                0.9823, 1.5337, 1.8452, 1.6120, 1.0463, 0.5933, 0.4460, 0.5812,
            ],
        ),
        (
            0.8,
            0.2,
            [
                1.0284, 2.2429, 3.0258, 2.4241, 1.1067, 0.2782, 0.1161, 0.3378,
            ],
        ),
        (
            0.4,
            0.1,
            [
                0.9587, 1.5555, 1.8918, 1.6450, 1.0526, 0.5800, 0.4165, 0.5400,
            ],
        ),
        (
            0.8,
            0.5,
            [
                1.2309, 2.3061, 2.9053, 2.2708, 1.0066, 0.2272, 0.1377, 0.4755,
            ],
        ),
    ];
    let alpha = 0.01;
    for n in [4usize, 6, 8] {
        let mut worst: f64 = 0.0;
        for (lam, k, exact) in cases {
            let sec = flat_plate(n, 0.25);
            let mut m = Motion::pitch(alpha, 0.0, k);
            m.u_amp = lam;
            let spc = 720;
            let rows = run(&sec, &m, 12, spc);
            let last = &rows[11 * spc..];
            let peak = exact.iter().cloned().fold(0.0, f64::max);
            for (p, want) in exact.iter().enumerate() {
                let r = &last[p * spc / 8];
                let got = r.l0 / (2.0 * PI * alpha);
                let err = (got - want).abs() / peak;
                worst = worst.max(err);
                if n == 8 {
                    assert!(
                        err < 0.005,
                        "λ={lam} k={k} phase {}°: {got} vs {want}",
                        p * 45
                    );
                }
            }
        }
        println!(
            "Isaacs, N = {n}: worst error {:.3} % of the peak",
            100.0 * worst
        );
    }
}

/// §9.3: steady α after the transient gives C_L = 2π f_L α, C_M,c/4 = 0, λ̄_0 → 0; a real
/// table's section in the linear range at k → 0 gives the table.
#[test]
fn static_and_quasi_steady_limits() {
    let sec = flat_plate(8, 0.25);
    let m = Motion::pitch(0.05, 0.0, 0.01);
    let rows = run(&sec, &m, 2, 200);
    let r = rows.last().unwrap();
    assert!((r.cl / (2.0 * PI * 0.05) - 1.0).abs() < 1e-3, "{}", r.cl);
    assert!(r.cm.abs() < 1e-6);
    // NACA 0012 table at M 0.3 (linear, 0.11/deg up to 10°): k = 0.001 oscillation 4 ± 4°.
    // Quasi-steady: C_L = C_L,static to within the phase lag of C(0.001) ≈ 1 − 0.006 and the
    // pitch-rate term (½−a)α'·2π ~ 1e-4: 1 % of the range.
    let table =
        AirfoilTable::from_str("naca0012.csv", include_str!("../resources/naca0012.csv")).unwrap();
    let sec = Section::from_table(table, 0.3, 0.25, 8);
    let m = Motion::pitch(4f64.to_radians(), 4f64.to_radians(), 0.001);
    let rows = run(&sec, &m, 2, 360);
    let range = 0.88;
    for r in &rows[360..] {
        assert!(
            (r.cl - r.cl_static).abs() < 0.01 * range,
            "{} {} at {}",
            r.cl,
            r.cl_static,
            r.alpha.to_degrees()
        );
    }
}
