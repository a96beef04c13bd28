//! Small dense linear systems (the Peters–He L blocks, Pitt–Peters' 3 × 3): Gaussian
//! elimination with partial pivoting in place, for any size and, for the sizes of the default
//! Peters–He state set (9 cosine and 6 sine states), with the size known at compile time. No
//! allocation; both give the same bits.

/// Solves A y = b in place (Gaussian elimination with partial pivoting; A row-major n×n is
/// overwritten). Small systems (≤ 25), no allocation. The row operations run on row slices
/// (no bounds check per element, so they vectorise); the arithmetic and its order are those of
/// the textbook loops.
#[inline(always)]
pub fn solve_in_place(a: &mut [f64], b: &mut [f64], n: usize) {
    // The blocks of the default set (Q_p = 4: 9 cosine, 6 sine states) with their size known
    // at compile time (unrolled loops, no remainder loops); the same operations in the same order.
    match n {
        9 => solve_fixed::<9>(a, b),
        6 => solve_fixed::<6>(a, b),
        _ => solve_any(a, b, n),
    }
}

/// Solves the two independent systems A y = b and C z = d in place (sizes n and m, m = 0 for
/// none), as [`solve_in_place`] each: the blocks of the default Peters–He set (9 cosine, 6 sine
/// states) side by side (`solve_pair`, the same bits), any others one after the other.
#[inline(always)]
pub fn solve_two_in_place(
    a: &mut [f64],
    b: &mut [f64],
    n: usize,
    c: &mut [f64],
    d: &mut [f64],
    m: usize,
) {
    if (n, m) == (9, 6) {
        solve_pair::<9, 6>(a, b, c, d);
    } else {
        solve_in_place(a, b, n);
        if m > 0 {
            solve_in_place(c, d, m);
        }
    }
}

/// [`solve_in_place`] for any size.
#[inline(always)]
fn solve_any(a: &mut [f64], b: &mut [f64], n: usize) {
    let a = &mut a[..n * n];
    let b = &mut b[..n];
    for c in 0..n {
        let mut p = c;
        for r in c + 1..n {
            if a[r * n + c].abs() > a[p * n + c].abs() {
                p = r;
            }
        }
        if p != c {
            let (upper, lower) = a.split_at_mut(p * n);
            upper[c * n..(c + 1) * n].swap_with_slice(&mut lower[..n]);
            b.swap(c, p);
        }
        let (upper, lower) = a.split_at_mut((c + 1) * n);
        let pivot_row = &upper[c * n..];
        let piv = pivot_row[c];
        for (row, br) in lower.chunks_exact_mut(n).zip(c + 1..n) {
            let f = row[c] / piv;
            if f != 0.0 {
                for (x, y) in row[c..].iter_mut().zip(&pivot_row[c..]) {
                    *x -= f * y;
                }
                b[br] -= f * b[c];
            }
        }
    }
    for c in (0..n).rev() {
        let row = &a[c * n..(c + 1) * n];
        let mut s = b[c];
        for (x, y) in row[c + 1..].iter().zip(&b[c + 1..]) {
            s -= x * y;
        }
        b[c] = s / row[c];
    }
}

/// [`solve_in_place`] for a system of size `N` known at compile time: the matrix copied into an
/// array of rows, then the same pivoting, elimination and back substitution, operation for
/// operation (so the same bits).
#[inline(always)]
fn solve_fixed<const N: usize>(a: &mut [f64], b: &mut [f64]) {
    let (mut m, mut y) = load::<N>(a, b);
    for c in 0..N {
        eliminate_column(&mut m, &mut y, c);
    }
    for c in (0..N).rev() {
        substitute_row(&m, &mut y, c);
    }
    b[..N].copy_from_slice(&y);
}

/// Two independent systems, of sizes `N` ≥ `P` known at compile time, solved side by side: each
/// column of the one eliminated next to the same column of the other, and the same for the
/// rows of the back substitution. Each system gets exactly the operations of `solve_fixed`
/// (the same bits); interleaved, the two dependency chains (pivot search, divisions, row
/// updates, each column waiting for the last) overlap instead of running one after the other.
/// The Peters–He cosine (9) and sine (6) blocks of the default state set.
#[inline(always)]
fn solve_pair<const N: usize, const P: usize>(
    a: &mut [f64],
    b: &mut [f64],
    c: &mut [f64],
    d: &mut [f64],
) {
    let (mut m1, mut y1) = load::<N>(a, b);
    let (mut m2, mut y2) = load::<P>(c, d);
    for k in 0..N {
        eliminate_column(&mut m1, &mut y1, k);
        if k < P {
            eliminate_column(&mut m2, &mut y2, k);
        }
    }
    for k in (0..N).rev() {
        substitute_row(&m1, &mut y1, k);
        if k < P {
            substitute_row(&m2, &mut y2, k);
        }
    }
    b[..N].copy_from_slice(&y1);
    d[..P].copy_from_slice(&y2);
}

/// The first N × N entries of `a` (row-major) as rows and the first N of `b`.
#[inline(always)]
fn load<const N: usize>(a: &[f64], b: &[f64]) -> ([[f64; N]; N], [f64; N]) {
    let mut m = [[0.0f64; N]; N];
    for (row, src) in m.iter_mut().zip(a[..N * N].chunks_exact(N)) {
        row.copy_from_slice(src);
    }
    let mut y = [0.0f64; N];
    y.copy_from_slice(&b[..N]);
    (m, y)
}

/// Column c of the elimination: the pivot (largest |entry| at or below the diagonal, the first
/// of equals), the row exchange, and the rows below reduced by it.
#[inline(always)]
fn eliminate_column<const N: usize>(m: &mut [[f64; N]; N], y: &mut [f64; N], c: usize) {
    let mut p = c;
    for r in c + 1..N {
        if m[r][c].abs() > m[p][c].abs() {
            p = r;
        }
    }
    if p != c {
        m.swap(c, p);
        y.swap(c, p);
    }
    let pivot_row = m[c];
    let piv = pivot_row[c];
    for r in c + 1..N {
        let f = m[r][c] / piv;
        if f != 0.0 {
            for k in c..N {
                m[r][k] -= f * pivot_row[k];
            }
            y[r] -= f * y[c];
        }
    }
}

/// Row c of the back substitution (the rows below it already solved).
#[inline(always)]
fn substitute_row<const N: usize>(m: &[[f64; N]; N], y: &mut [f64; N], c: usize) {
    let mut s = y[c];
    for k in c + 1..N {
        s -= m[c][k] * y[k];
    }
    y[c] = s / m[c][c];
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotor::inflow::PetersHe;

    /// Reproducible values in [−½, ½) (a 64-bit linear congruential generator, the top 53 bits).
    fn uniform(seed: u64) -> impl FnMut() -> f64 {
        let mut seed = seed;
        move || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        }
    }

    /// The fixed-size solve is the general one operation for operation: the same bits, on
    /// systems that need row exchanges and on the L matrices themselves.
    #[test]
    fn fixed_size_solve_gives_the_general_solves_bits() {
        let mut next = uniform(7);
        let ph = PetersHe::new(4);
        for trial in 0..200 {
            for n in [9, 6] {
                let (mut a, mut b): (Vec<f64>, Vec<f64>) = if trial % 4 == 0 {
                    let (mut lc, mut ls) = (Vec::new(), Vec::new());
                    ph.l_into(1.5 * next().abs(), &mut lc, &mut ls);
                    (
                        if n == 9 { lc } else { ls },
                        (0..n).map(|_| next()).collect(),
                    )
                } else {
                    (
                        (0..n * n).map(|_| next()).collect(),
                        (0..n).map(|_| next()).collect(),
                    )
                };
                let (mut a2, mut b2) = (a.clone(), b.clone());
                solve_any(&mut a, &mut b, n);
                match n {
                    9 => solve_fixed::<9>(&mut a2, &mut b2),
                    _ => solve_fixed::<6>(&mut a2, &mut b2),
                }
                let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(&b), bits(&b2), "trial {trial}, n {n}");
            }
        }
    }

    /// The side-by-side solve of two systems gives each the bits of its own solve.
    #[test]
    fn the_pair_solve_gives_each_systems_bits() {
        let mut next = uniform(11);
        let ph = PetersHe::new(4);
        for trial in 0..200 {
            let (mut lc, mut ls) = (Vec::new(), Vec::new());
            if trial % 2 == 0 {
                ph.l_into(1.5 * next().abs(), &mut lc, &mut ls);
            } else {
                lc = (0..81).map(|_| next()).collect();
                ls = (0..36).map(|_| next()).collect();
            }
            let mut vc: Vec<f64> = (0..9).map(|_| next()).collect();
            let mut vs: Vec<f64> = (0..6).map(|_| next()).collect();
            let (mut lc2, mut ls2, mut vc2, mut vs2) =
                (lc.clone(), ls.clone(), vc.clone(), vs.clone());
            solve_any(&mut lc, &mut vc, 9);
            solve_any(&mut ls, &mut vs, 6);
            solve_two_in_place(&mut lc2, &mut vc2, 9, &mut ls2, &mut vs2, 6);
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&vc), bits(&vc2), "trial {trial}, cosine");
            assert_eq!(bits(&vs), bits(&vs2), "trial {trial}, sine");
        }
    }

    #[test]
    fn solver_solves() {
        let mut a = vec![4.0, 1.0, 2.0, 3.0, 5.0, 1.0, 1.0, 1.0, 3.0];
        let a0 = a.clone();
        let mut b = vec![1.0, 2.0, 3.0];
        let b0 = b.clone();
        solve_in_place(&mut a, &mut b, 3);
        for i in 0..3 {
            let s: f64 = (0..3).map(|k| a0[i * 3 + k] * b[k]).sum();
            assert!((s - b0[i]).abs() < 1e-12);
        }
    }
}
