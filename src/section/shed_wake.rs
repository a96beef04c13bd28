//! Peters–Karunamoorthy–Cao N-state 2-D induced flow (airloads-2d.md §3), in the
//! derivative-free z-form:
//!
//!   A λ̄' + u λ̄ = c W',   W = w̄_0 + ½ w̄_1,   λ̄_0 = ½ bᵀ λ̄
//!   z = λ̄ − A⁻¹c W  ⇒  z' = −u A⁻¹ (z + A⁻¹c W)
//!
//! A = D + d bᵀ + c dᵀ + ½ c bᵀ, D_{n,n−1} = 1/(2n), D_{n,n+1} = −1/(2n),
//! b_n = (−1)^{n−1}(N+n−1)!/((N−n−1)!(n!)²) for n < N, b_N = (−1)^{N−1}, c_n = 2/n, d_1 = ½.
//! Time is the reference reduced time τ = U_ref t / b; u = U/U_ref.

use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

/// Largest state count whose right-hand side works in a stack buffer (the sections use 8).
const MAX_STATES: usize = 16;

/// The constant matrices of the N-state model, precomputed once.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ShedWake {
    pub n: usize,
    /// A⁻¹, row-major N×N.
    ainv: Vec<f64>,
    /// A⁻¹c.
    ainv_c: Vec<f64>,
    /// ½ b.
    half_b: Vec<f64>,
    /// ½ bᵀ A⁻¹ c: the jump of λ̄_0 per unit step in W (0.49995 for N = 8).
    jump: f64,
    /// Largest |eigenvalue| of A⁻¹, computed once.
    radius: f64,
}

/// b_n of PKC (airloads-2d.md §3), n = 1..N, computed in f64 (exact for N ≤ 12).
pub fn b_coefficients(n_states: usize) -> Vec<f64> {
    let fact = |k: usize| (1..=k).fold(1.0f64, |a, i| a * i as f64);
    let nn = n_states;
    (1..=nn)
        .map(|n| {
            let sign = if (n - 1) % 2 == 0 { 1.0 } else { -1.0 };
            if n < nn {
                sign * fact(nn + n - 1) / (fact(nn - n - 1) * fact(n) * fact(n))
            } else {
                sign
            }
        })
        .collect()
}

/// The PKC matrix A and vectors b, c (airloads-2d.md §3).
pub fn matrices(n_states: usize) -> (DMatrix<f64>, Vec<f64>, Vec<f64>) {
    let n = n_states;
    let b = b_coefficients(n);
    let c: Vec<f64> = (1..=n).map(|k| 2.0 / k as f64).collect();
    let mut d = vec![0.0; n];
    d[0] = 0.5;
    let a = DMatrix::from_fn(n, n, |i, j| {
        let (ni, nj) = (i + 1, j + 1);
        let dmat = if nj + 1 == ni {
            1.0 / (2.0 * ni as f64)
        } else if nj == ni + 1 {
            -1.0 / (2.0 * ni as f64)
        } else {
            0.0
        };
        dmat + d[i] * b[j] + c[i] * d[j] + 0.5 * c[i] * b[j]
    });
    (a, b, c)
}

impl ShedWake {
    /// N states (N = 0 gives no wake: λ̄_0 ≡ 0, the "external induced flow" mode of the rotor).
    pub fn new(n_states: usize) -> ShedWake {
        if n_states == 0 {
            return ShedWake {
                n: 0,
                ainv: vec![],
                ainv_c: vec![],
                half_b: vec![],
                jump: 0.0,
                radius: 0.0,
            };
        }
        let (a, b, c) = matrices(n_states);
        let ainv = a
            .clone()
            .try_inverse()
            .expect("the PKC matrix A is invertible for N ≥ 1");
        let cv = nalgebra::DVector::from_vec(c);
        let ainv_c = &ainv * &cv;
        let half_b: Vec<f64> = b.iter().map(|x| 0.5 * x).collect();
        let jump = half_b.iter().zip(ainv_c.iter()).map(|(x, y)| x * y).sum();
        let mut rm = Vec::with_capacity(n_states * n_states);
        for i in 0..n_states {
            for j in 0..n_states {
                rm.push(ainv[(i, j)]);
            }
        }
        let radius = ainv
            .complex_eigenvalues()
            .iter()
            .map(|e| e.norm())
            .fold(0.0, f64::max);
        ShedWake {
            radius,
            n: n_states,
            ainv: rm,
            ainv_c: ainv_c.iter().copied().collect(),
            half_b,
            jump,
        }
    }

    /// Wake-induced downwash λ̄_0 = ½ bᵀ (z + A⁻¹c W).
    #[inline]
    pub fn lambda0(&self, z: &[f64], w: f64) -> f64 {
        let mut s = self.jump * w;
        for (hb, zi) in self.half_b.iter().zip(z) {
            s += hb * zi;
        }
        s
    }

    /// z' = −u A⁻¹ (z + A⁻¹c W), written into `dz` (no allocation).
    #[inline]
    pub fn rhs(&self, z: &[f64], w: f64, u: f64, dz: &mut [f64]) {
        let n = self.n;
        // λ̄ = z + A⁻¹c W once (the same bits as inside every row's sum), then A⁻¹ λ̄ row by row.
        let mut lam = [0.0; MAX_STATES];
        if n > MAX_STATES {
            return self.rhs_long(z, w, u, dz);
        }
        for ((l, zj), cj) in lam[..n].iter_mut().zip(&z[..n]).zip(&self.ainv_c) {
            *l = zj + cj * w;
        }
        let lam = &lam[..n];
        for (d, row) in dz[..n].iter_mut().zip(self.ainv.chunks_exact(n)) {
            let mut s = 0.0;
            for (a, l) in row.iter().zip(lam) {
                s += a * l;
            }
            *d = -u * s;
        }
    }

    /// [`Self::rhs`] for more than [`MAX_STATES`] states (no stack buffer of that size).
    #[cold]
    fn rhs_long(&self, z: &[f64], w: f64, u: f64, dz: &mut [f64]) {
        let n = self.n;
        for (d, row) in dz[..n].iter_mut().zip(self.ainv.chunks_exact(n)) {
            let mut s = 0.0;
            for j in 0..n {
                s += row[j] * (z[j] + self.ainv_c[j] * w);
            }
            *d = -u * s;
        }
    }

    /// The λ̄_0 jump per unit step in W.
    pub fn step_jump(&self) -> f64 {
        self.jump
    }

    /// Largest |eigenvalue| of A⁻¹ (per unit s), for explicit step-size limits.
    pub fn spectral_radius(&self) -> f64 {
        self.radius
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn b_and_a_match_the_reference_values() {
        // airloads-2d.md §3 reference values.
        assert_eq!(b_coefficients(4), vec![12.0, -30.0, 20.0, -1.0]);
        assert_eq!(
            b_coefficients(6),
            vec![30.0, -210.0, 560.0, -630.0, 252.0, -1.0]
        );
        assert_eq!(
            b_coefficients(8),
            vec![56.0, -756.0, 4200.0, -11550.0, 16632.0, -12012.0, 3432.0, -1.0]
        );
        let (a, _, _) = matrices(4);
        let want = [
            [19.0, -45.5, 30.0, -1.5],
            [6.75, -15.0, 9.75, -0.5],
            [4.3333, -9.8333, 6.6667, -0.5],
            [3.25, -7.5, 5.125, -0.25],
        ];
        for i in 0..4 {
            for j in 0..4 {
                assert!(
                    (a[(i, j)] - want[i][j]).abs() < 5e-5,
                    "A[{i}][{j}] = {}",
                    a[(i, j)]
                );
            }
        }
    }

    #[test]
    fn step_jump_is_the_wagner_limit() {
        // ½ bᵀA⁻¹c = 0.48718, 0.49898, 0.49995 for N = 4, 6, 8 (§3).
        for (n, want) in [(4, 0.48718), (6, 0.49898), (8, 0.49995)] {
            assert!((ShedWake::new(n).step_jump() - want).abs() < 1e-5, "N={n}");
        }
    }

    #[test]
    fn eigenvalues_have_positive_real_parts() {
        // N = 8: largest |eigenvalue| of A⁻¹ is |2.3294 ± 8.3325i| = 8.652 (§3).
        let w = ShedWake::new(8);
        assert!((w.spectral_radius() - 2.3294f64.hypot(8.3325)).abs() < 1e-3);
        let m = DMatrix::from_row_slice(8, 8, &w.ainv);
        assert!(m.complex_eigenvalues().iter().all(|e| e.re > 0.0));
    }
}
