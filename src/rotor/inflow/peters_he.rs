//! Peters–He finite-state dynamic inflow (rotor-inflow.md §3): radial shape functions φ_j^r,
//! apparent mass K_n^m, influence coefficients Γ, skewed-wake matrices L^c, L^s, and the state
//! equations in the Ω-free dimensional form of §3.4:
//!
//!   \[M\] dv/dt = ½ τ_d − (ΩR/R)·\[V\]\[L\]⁻¹ v     (v = ΩR α, m/s; V, L nondimensional)
//!
//! State ordering (normative, §3.1): cosine block by harmonic r = 0..M and j ascending, then the
//! sine block r = 1..M.

pub use super::dense_solve::{solve_in_place, solve_two_in_place};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Double factorial with (−1)!! = 0!! = 1.
pub fn double_factorial(n: i64) -> f64 {
    let mut p = 1.0;
    let mut k = n;
    while k > 1 {
        p *= k as f64;
        k -= 2;
    }
    p
}

/// H_n^m = (n+m−1)!!(n−m−1)!! / ((n+m)!!(n−m)!!).
pub fn h_nm(n: i64, m: i64) -> f64 {
    double_factorial(n + m - 1) * double_factorial(n - m - 1)
        / (double_factorial(n + m) * double_factorial(n - m))
}

/// Radial shape function φ_j^r(r̄) (§3.2).
pub fn shape(r: i64, j: i64, rbar: f64) -> f64 {
    let mut s = 0.0;
    let mut q = r;
    while q < j {
        let sign = if ((q - r) / 2) % 2 == 0 { 1.0 } else { -1.0 };
        s += rbar.powi(q as i32) * sign * double_factorial(j + q)
            / (double_factorial(q - r) * double_factorial(q + r) * double_factorial(j - q - 1));
        q += 2;
    }
    ((2 * j + 1) as f64 * h_nm(j, r)).sqrt() * s
}

/// Influence coefficient Γ_jn^{rm} (row state (r, j), column state (m, n)), §3.3.
pub fn gamma(r: i64, j: i64, m: i64, n: i64) -> f64 {
    let hh = (h_nm(n, m) * h_nm(j, r)).sqrt();
    if (r + m) % 2 == 0 {
        let e = (n + j - 2 * r) / 2;
        let sign = if e.rem_euclid(2) == 0 { 1.0 } else { -1.0 };
        let d = (n - j) * (n - j) - 1;
        sign * 2.0 * (((2 * n + 1) * (2 * j + 1)) as f64).sqrt()
            / (hh * ((n + j) * (n + j + 2) * d) as f64)
    } else if (j - n).abs() == 1 {
        0.5 * PI * ((r - m).signum() as f64) / (hh * (((2 * n + 1) * (2 * j + 1)) as f64).sqrt())
    } else {
        0.0
    }
}

/// The state set of a highest radial power Q_p (the "table method", §3.1).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StateSet {
    pub qp: i64,
    /// (r, j) of the cosine and sine states, in the normative order.
    pub cos: Vec<(i64, i64)>,
    pub sin: Vec<(i64, i64)>,
}

impl StateSet {
    pub fn new(qp: i64) -> StateSet {
        let mut cos = Vec::new();
        let mut sin = Vec::new();
        for r in 0..=qp {
            let mut j = r + 1;
            while j <= qp + 1 {
                cos.push((r, j));
                if r >= 1 {
                    sin.push((r, j));
                }
                j += 2;
            }
        }
        StateSet { qp, cos, sin }
    }

    pub fn len(&self) -> usize {
        self.cos.len() + self.sin.len()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Q_p for a total number of states (Q_p+1)(Q_p+2)/2, or None.
    pub fn qp_for_states(n: usize) -> Option<i64> {
        (1..=8).find(|&q| ((q + 1) * (q + 2) / 2) as usize == n)
    }
}

/// Skewed-wake matrices L^c, L^s (row-major) at wake-skew parameter X (§3.3).
pub fn l_matrices(set: &StateSet, x: f64) -> (Vec<f64>, Vec<f64>) {
    let nc = set.cos.len();
    let ns = set.sin.len();
    let mut lc = vec![0.0; nc * nc];
    for (a, &(r, j)) in set.cos.iter().enumerate() {
        for (b, &(m, n)) in set.cos.iter().enumerate() {
            let f = if r == 0 {
                x.powi(m as i32)
            } else {
                let l = r.min(m);
                let sign = if l % 2 == 0 { 1.0 } else { -1.0 };
                x.powi((m - r).abs() as i32) + sign * x.powi((m + r) as i32)
            };
            lc[a * nc + b] = f * gamma(r, j, m, n);
        }
    }
    let mut ls = vec![0.0; ns * ns];
    for (a, &(r, j)) in set.sin.iter().enumerate() {
        for (b, &(m, n)) in set.sin.iter().enumerate() {
            let l = r.min(m);
            let sign = if l % 2 == 0 { 1.0 } else { -1.0 };
            let f = x.powi((m - r).abs() as i32) - sign * x.powi((m + r) as i32);
            ls[a * ns + b] = f * gamma(r, j, m, n);
        }
    }
    (lc, ls)
}

/// The Peters–He model for a state set, with its constant matrices precomputed.
///
/// The matrices are a function of the state set alone: equality compares the set (the rotor's
/// evaluation cache compares the parameters twice per step, and the 130 matrix entries were
/// most of that), and deserialisation rebuilds them from the set (a stored copy is not trusted;
/// the stored form is unchanged).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(try_from = "PetersHeRecord")]
pub struct PetersHe {
    pub set: StateSet,
    /// Apparent mass K_j^r per state (cos then sin).
    pub k: Vec<f64>,
    /// Γ of the cosine and sine blocks (row-major), precomputed: only the X factors change.
    gamma_c: Vec<f64>,
    gamma_s: Vec<f64>,
    /// The X factor of each entry of L^c and L^s (row-major, as Γ), by exponent and sign.
    #[serde(skip)]
    x_terms_c: Vec<XTerm>,
    #[serde(skip)]
    x_terms_s: Vec<XTerm>,
}

/// The X factor of one entry of L (§3.3): X^a, or X^a + s X^b (s = ±1), so that
/// [`PetersHe::l_into`] reads each entry's powers without working out exponents and signs.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct XTerm {
    a: u8,
    b: u8,
    two: bool,
    s: f64,
}

impl XTerm {
    /// Row (r, ·), column (m, ·) of the cosine block: X^m for r = 0, else
    /// X^|m−r| + (−1)^min(r,m) X^(m+r).
    fn cos(r: i64, m: i64) -> XTerm {
        if r == 0 {
            XTerm {
                a: m as u8,
                ..XTerm::default()
            }
        } else {
            XTerm {
                a: (m - r).unsigned_abs() as u8,
                b: (m + r) as u8,
                two: true,
                s: if r.min(m) % 2 == 0 { 1.0 } else { -1.0 },
            }
        }
    }

    /// The sine block: X^|m−r| − (−1)^min(r,m) X^(m+r) (the subtraction as the addition of the
    /// negated term: the same bits).
    fn sin(r: i64, m: i64) -> XTerm {
        XTerm {
            s: -XTerm::cos(r.max(1), m).s,
            ..XTerm::cos(r.max(1), m)
        }
    }

    #[inline(always)]
    fn eval(&self, xp: &[f64; 20]) -> f64 {
        let first = xp[self.a as usize];
        if self.two {
            first + self.s * xp[self.b as usize]
        } else {
            first
        }
    }
}

impl PartialEq for PetersHe {
    fn eq(&self, other: &Self) -> bool {
        self.set == other.set
    }
}

/// The stored form of [`PetersHe`] (as serialised): rebuilt from its state set on the way in.
#[derive(Deserialize)]
struct PetersHeRecord {
    set: StateSet,
    #[allow(dead_code)]
    k: Vec<f64>,
    #[allow(dead_code)]
    gamma_c: Vec<f64>,
    #[allow(dead_code)]
    gamma_s: Vec<f64>,
}

impl TryFrom<PetersHeRecord> for PetersHe {
    type Error = String;

    fn try_from(r: PetersHeRecord) -> Result<Self, String> {
        // The sets the model supports (StateSet::qp_for_states).
        if !(1..=8).contains(&r.set.qp) {
            return Err(format!(
                "Peters-He: highest radial power {} outside 1..=8",
                r.set.qp
            ));
        }
        let ph = PetersHe::new(r.set.qp);
        if ph.set != r.set {
            return Err(format!(
                "Peters-He: the state set is not that of Q_p = {} (the table method)",
                r.set.qp
            ));
        }
        Ok(ph)
    }
}

impl PetersHe {
    pub fn new(qp: i64) -> PetersHe {
        let set = StateSet::new(qp);
        let k = set
            .cos
            .iter()
            .chain(set.sin.iter())
            .map(|&(r, j)| 2.0 / PI * h_nm(j, r))
            .collect();
        let gamma_c = set
            .cos
            .iter()
            .flat_map(|&(r, j)| set.cos.iter().map(move |&(m, n)| gamma(r, j, m, n)))
            .collect();
        let gamma_s = set
            .sin
            .iter()
            .flat_map(|&(r, j)| set.sin.iter().map(move |&(m, n)| gamma(r, j, m, n)))
            .collect();
        let x_terms_c = set
            .cos
            .iter()
            .flat_map(|&(r, _)| set.cos.iter().map(move |&(m, _)| XTerm::cos(r, m)))
            .collect();
        let x_terms_s = set
            .sin
            .iter()
            .flat_map(|&(r, _)| set.sin.iter().map(move |&(m, _)| XTerm::sin(r, m)))
            .collect();
        PetersHe {
            set,
            k,
            gamma_c,
            gamma_s,
            x_terms_c,
            x_terms_s,
        }
    }

    /// L^c, L^s at skew X into `lc`, `ls` (§3.3), from the precomputed Γ; no allocation once
    /// the buffers have their size.
    #[inline(always)]
    pub fn l_into(&self, x: f64, lc: &mut Vec<f64>, ls: &mut Vec<f64>) {
        let (nc, ns) = (self.set.cos.len(), self.set.sin.len());
        let mut xp = [1.0f64; 20];
        for i in 1..20 {
            xp[i] = xp[i - 1] * x;
        }
        // Written by index into buffers of the final size (no push and capacity check per entry),
        // each entry from its precomputed exponents and sign (no branch on the state numbers).
        lc.resize(nc * nc, 0.0);
        for ((l, t), g) in lc.iter_mut().zip(&self.x_terms_c).zip(&self.gamma_c) {
            *l = t.eval(&xp) * g;
        }
        ls.resize(ns * ns, 0.0);
        for ((l, t), g) in ls.iter_mut().zip(&self.x_terms_s).zip(&self.gamma_s) {
            *l = t.eval(&xp) * g;
        }
    }

    pub fn n_states(&self) -> usize {
        self.set.len()
    }

    /// (r, j, is_sine) of state i.
    pub fn state(&self, i: usize) -> (i64, i64, bool) {
        let nc = self.set.cos.len();
        if i < nc {
            (self.set.cos[i].0, self.set.cos[i].1, false)
        } else {
            (self.set.sin[i - nc].0, self.set.sin[i - nc].1, true)
        }
    }

    /// dv/dt for states `v` (m/s), forcing τ_d (m/s², same order), mass flows V_T, V (m/s,
    /// dimensional) and skew X; `scratch` has room for n² + n values.
    // Always inlined: the rotor compiles its right-hand side per instruction set, and the solve
    // (inlined here) vectorises only inside it.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    pub fn rhs(
        &self,
        v: &[f64],
        tau: &[f64],
        vt_d: f64,
        v_d: f64,
        x: f64,
        radius: f64,
        dv: &mut [f64],
        scratch: &mut (Vec<f64>, Vec<f64>),
    ) {
        let nc = self.set.cos.len();
        let ns = self.set.sin.len();
        let (lc, ls) = scratch;
        self.l_into(x, lc, ls);
        // y = L⁻¹ v, the cosine and sine blocks (those of the default set side by side).
        let mut y: [f64; 64] = [0.0; 64];
        let mut ys: [f64; 64] = [0.0; 64];
        y[..nc].copy_from_slice(&v[..nc]);
        ys[..ns].copy_from_slice(&v[nc..nc + ns]);
        solve_two_in_place(lc, &mut y[..nc], nc, ls, &mut ys[..ns], ns);
        for i in 0..nc {
            // [V]: V_T on the first state α_1^0 only, V on every other (§3.5).
            let mf = if i == 0 { vt_d } else { v_d };
            dv[i] = (0.5 * tau[i] - mf / radius * y[i]) / self.k[i];
        }
        for i in 0..ns {
            dv[nc + i] = (0.5 * tau[nc + i] - v_d / radius * ys[i]) / self.k[nc + i];
        }
    }

    /// The steady states for forcing τ_d: α = ½ L V⁻¹ τ (dimensional, m/s).
    pub fn steady(&self, tau: &[f64], vt_d: f64, v_d: f64, x: f64, radius: f64, out: &mut [f64]) {
        let nc = self.set.cos.len();
        let ns = self.set.sin.len();
        let (mut lc, mut ls) = (Vec::new(), Vec::new());
        self.l_into(x, &mut lc, &mut ls);
        for i in 0..nc {
            let mut s = 0.0;
            for k in 0..nc {
                let mf = if k == 0 { vt_d } else { v_d };
                s += lc[i * nc + k] * 0.5 * tau[k] * radius / mf;
            }
            out[i] = s;
        }
        for i in 0..ns {
            let mut s = 0.0;
            for k in 0..ns {
                s += ls[i * ns + k] * 0.5 * tau[nc + k] * radius / v_d;
            }
            out[nc + i] = s;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    // 0.636620 is the spec's printed K_1^0 (= 2/π to six digits), kept as printed.
    #[allow(clippy::approx_constant)]
    fn constants_match_the_spec() {
        // §7.1 pure-matrix oracles.
        assert_eq!(h_nm(1, 0), 1.0);
        assert!((h_nm(2, 1) - 2.0 / 3.0).abs() < 1e-15);
        assert!((h_nm(3, 0) - 4.0 / 9.0).abs() < 1e-15);
        for (n, m, k) in [
            (1, 0, 0.636620),
            (3, 0, 0.282942),
            (2, 1, 0.424413),
            (3, 2, 0.339531),
        ] {
            assert!((2.0 / PI * h_nm(n, m) - k).abs() < 5e-7);
        }
        assert!((shape(0, 1, 0.37) - 3f64.sqrt()).abs() < 1e-12);
        assert!((shape(1, 2, 0.37) - 7.5f64.sqrt() * 0.37).abs() < 1e-12);
        assert!((shape(0, 3, 0.5) - 7f64.sqrt() * (1.0 - 2.5 * 0.25)).abs() < 1e-12);
        for (r, j, m, n, g) in [
            (0, 1, 0, 1, 0.75),
            (0, 1, 0, 3, 0.190941),
            (0, 3, 0, 3, 0.65625),
            (1, 2, 1, 2, 0.625),
            (1, 2, 1, 4, 0.191366),
            (2, 3, 2, 3, 0.546875),
        ] {
            assert!(
                (gamma(r, j, m, n) - g).abs() < 5e-7,
                "Γ {r}{j}{m}{n} = {}",
                gamma(r, j, m, n)
            );
        }
        // State counts (§3.1).
        for (qp, n) in [(1, 3), (2, 6), (3, 10), (4, 15), (5, 21), (6, 28)] {
            assert_eq!(StateSet::new(qp).len(), n);
        }
        assert_eq!(StateSet::new(2).cos, vec![(0, 1), (0, 3), (1, 2), (2, 3)]);
        assert_eq!(StateSet::new(2).sin, vec![(1, 2), (2, 3)]);
    }

    /// Orthonormality of P̄_j^r(ν) = ν φ_j^r(√(1−ν²)) on ν ∈ [0, 1] (same r), by quadrature.
    #[test]
    fn shape_functions_are_orthonormal() {
        let n = 20_000;
        for r in 0..3 {
            for j in [r + 1, r + 3, r + 5] {
                for jj in [r + 1, r + 3, r + 5] {
                    let mut s = 0.0;
                    for k in 0..n {
                        let nu = (k as f64 + 0.5) / n as f64;
                        let rb = (1.0 - nu * nu).sqrt();
                        s += nu * shape(r, j, rb) * nu * shape(r, jj, rb) / n as f64;
                    }
                    let want = if j == jj { 1.0 } else { 0.0 };
                    assert!((s - want).abs() < 1e-6, "r={r} j={j} jj={jj}: {s}");
                }
            }
        }
    }

    #[test]
    fn skewed_wake_matrices_match_the_spec() {
        // §3.3 reference values, Q_p = 2, X = 0.5.
        let set = StateSet::new(2);
        let (lc, ls) = l_matrices(&set, 0.5);
        let want_c = [
            [0.75, 0.19094, -0.24836, 0.04358],
            [0.19094, 0.65625, -0.24389, 0.14977],
            [0.49673, 0.48778, 0.46875, -0.16698],
            [0.08715, 0.29954, 0.16698, 0.58105],
        ];
        for i in 0..4 {
            for k in 0..4 {
                assert!(
                    (lc[i * 4 + k] - want_c[i][k]).abs() < 6e-6,
                    "Lc[{i}][{k}] = {}",
                    lc[i * 4 + k]
                );
            }
        }
        let want_s = [[0.78125, -0.27830], [0.27830, 0.51270]];
        for i in 0..2 {
            for k in 0..2 {
                assert!(
                    (ls[i * 2 + k] - want_s[i][k]).abs() < 6e-6,
                    "Ls[{i}][{k}] = {}",
                    ls[i * 2 + k]
                );
            }
        }
        // Exact linear-theory entries at χ = 40° (X = 0.363970) and 70° (X = 0.700208).
        let set1 = StateSet::new(2);
        let (lc, ls) = l_matrices(&set1, 0.363970);
        assert!((lc[2] + 0.180795).abs() < 2e-6);
        assert!((lc[2 * 4] - 0.361589).abs() < 2e-6);
        assert!((lc[2 * 4 + 2] - 0.542204).abs() < 2e-6);
        assert!((ls[0] - 0.707796).abs() < 2e-6);
        let (lc, ls) = l_matrices(&set1, 0.700208);
        assert!((lc[2] + 0.347814).abs() < 2e-6);
        assert!((lc[2 * 4 + 2] - 0.318568).abs() < 2e-6);
        assert!((ls[0] - 0.931432).abs() < 2e-6);
    }

    /// §7.5 oracle PP-1: Q_p = 1 reduced to Pitt–Peters variables gives λ_0←C_T = 9/16,
    /// λ_c←C_T = (3π/8)X·(…) — the ratio table at χ = 60° — and apparent masses 8/(3π), 16/(45π).
    #[test]
    fn stored_form_is_rebuilt_from_the_state_set() {
        let ph = PetersHe::new(4);
        let json = serde_json::to_string(&ph).unwrap();
        let back: PetersHe = serde_json::from_str(&json).unwrap();
        assert_eq!(back.k, ph.k);
        assert_eq!(back.gamma_c, ph.gamma_c);
        // Tampered matrices are not trusted: the set rebuilds them.
        let tampered = json.replacen("\"k\":[", "\"k\":[9.0,", 1);
        let back: PetersHe = serde_json::from_str(&tampered).unwrap();
        assert_eq!(back.k, ph.k);
        // A set that is not the table method's for its Q_p is refused.
        let mut wrong = ph.clone();
        wrong.set.cos.pop();
        assert!(serde_json::from_str::<PetersHe>(&serde_json::to_string(&wrong).unwrap()).is_err());
        assert_ne!(wrong, ph);
    }

    #[test]
    fn qp1_reduction_matches_oracle_pp1() {
        let ph = PetersHe::new(1);
        let set = &ph.set;
        let x = (30f64).to_radians().tan(); // χ = 60°
        let (lc, ls) = l_matrices(set, x);
        let (d, e) = (
            [3f64.sqrt(), 7.5f64.sqrt(), 7.5f64.sqrt()],
            [3f64.sqrt() / 2.0, 7.5f64.sqrt(), 7.5f64.sqrt()],
        );
        // L_3 in the order (λ_0, λ_s, λ_c) ← (C_T, C_Ms, C_Mc).
        let l3 = [[lc[0], 0.0, lc[1]], [0.0, ls[0], 0.0], [lc[2], 0.0, lc[3]]];
        let lph = |i: usize, k: usize| 0.5 * d[i] * l3[i][k] * e[k];
        assert!((lph(0, 0) - 0.5625).abs() < 1e-9);
        assert!((lph(0, 2) + 0.680175).abs() < 1e-6);
        assert!((lph(2, 0) - 0.680175).abs() < 1e-6);
        assert!((lph(1, 1) - 3.125).abs() < 1e-6);
        assert!((lph(2, 2) - 1.5625).abs() < 1e-6);
        let m = [ph.k[0], ph.k[1], ph.k[2]];
        let mph = |i: usize| 2.0 * m[[0, 2, 1][i]] / (e[i] * d[i]);
        assert!((mph(0) - 8.0 / (3.0 * PI)).abs() < 1e-12);
        assert!((mph(1) - 16.0 / (45.0 * PI)).abs() < 1e-12);
    }

    #[test]
    fn precomputed_l_equals_direct() {
        let ph = PetersHe::new(4);
        let (mut a, mut b) = (Vec::new(), Vec::new());
        ph.l_into(0.37, &mut a, &mut b);
        let (c, d) = l_matrices(&ph.set, 0.37);
        assert_eq!(a, c);
        assert_eq!(b, d);
    }
}
