//! The hot-path form of an [`AirfoilTable`]: all curves of all Mach tables resampled onto one
//! common α grid — the union of every curve's breakpoints — so that one bucket look-up serves
//! CL, CD and CM at both bracketing Mach numbers. Because every original curve is linear between
//! its own breakpoints and the union grid only refines them, the interpolation is exactly that of
//! the table (to round-off; tested against [`AirfoilTable::coeffs`]).

use super::{bucket_index, locate, locate_from_hint, AirfoilTable, Coeffs, Derived};

/// Uniform buckets over [−π, π] (0.25° each).
const BUCKETS: usize = 1440;

/// Bracketing Mach tables (i, j) and weight w.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MachSlot {
    i: usize,
    j: usize,
    w: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct GridTable {
    alpha: Vec<f64>,
    bucket: Vec<u32>,
    mach: Vec<f64>,
    /// Per α interval k of the grid and Mach table m (index k·n_mach + m, so that the two Mach
    /// tables of a look-up sit side by side): [cl, cd, cm] at the interval's start and their
    /// differences to its end — the interpolation's operands as it computes them (p + t (q − p)
    /// with q − p here, the same IEEE operation), so one look-up reads two adjacent 48-byte cells.
    cells: Vec<[f64; 6]>,
    derived: Vec<Derived>,
}

impl GridTable {
    pub fn new(t: &AirfoilTable) -> GridTable {
        let mut alpha: Vec<f64> = t
            .tables
            .iter()
            .flat_map(|m| {
                m.cl.alphas()
                    .iter()
                    .chain(m.cd.alphas())
                    .chain(m.cm.alphas())
                    .copied()
            })
            .collect();
        alpha.sort_by(f64::total_cmp);
        alpha.dedup_by(|a, b| (*a - *b).abs() <= 1e-12);
        let at = |m: &super::MachTable, a: f64| [m.cl.eval(a), m.cd.eval(a), m.cm.eval(a)];
        let mut cells = Vec::with_capacity(t.tables.len() * alpha.len());
        for w in alpha.windows(2) {
            for m in &t.tables {
                let (p, q) = (at(m, w[0]), at(m, w[1]));
                cells.push([p[0], p[1], p[2], q[0] - p[0], q[1] - p[1], q[2] - p[2]]);
            }
        }
        let bucket = bucket_index(&alpha, BUCKETS);
        GridTable {
            alpha,
            bucket,
            mach: t.tables.iter().map(|m| m.mach).collect(),
            cells,
            derived: t.tables.iter().map(|m| m.derived).collect(),
        }
    }

    /// The bracketing tables of a Mach number, for several look-ups at that Mach number.
    #[inline]
    pub fn slot(&self, mach: f64) -> MachSlot {
        let (i, j, w) = self.bracket(mach);
        MachSlot { i, j, w }
    }

    /// [`Self::slot`] with a guess of the bracketing pair (i, i + 1), updated to the pair
    /// found: where the guess brackets the Mach number strictly, M_i < M < M_{i+1}, that is the
    /// pair the search finds (it walks to the first i with M_{i+1} ≥ M), the same bits.
    #[inline(always)]
    pub fn slot_hinted(&self, mach: f64, hint: &mut u32) -> MachSlot {
        let t = &self.mach;
        let i = *hint as usize;
        if let (Some(&m0), Some(&m1)) = (t.get(i), t.get(i + 1)) {
            if m0 < mach && mach < m1 {
                return MachSlot {
                    i,
                    j: i + 1,
                    w: self.weight(i, mach),
                };
            }
        }
        let s = self.slot(mach);
        *hint = s.i as u32;
        s
    }

    #[inline]
    pub fn coeffs_at(&self, alpha: f64, s: MachSlot) -> Coeffs {
        self.coeffs_bracketed(alpha, s.i, s.j, s.w)
    }

    /// [`Self::coeffs_at`] with a guess of the α interval, updated to the one found: the same
    /// bits, without the bucket search where α is still inside the guessed interval (the rotor
    /// keeps one per section: between two evaluations a section's angle mostly stays inside
    /// its interval of the common grid).
    #[inline(always)]
    pub fn coeffs_at_hinted(&self, alpha: f64, s: MachSlot, hint: &mut u32) -> Coeffs {
        let (k, t) = locate_from_hint(&self.alpha, &self.bucket, BUCKETS, alpha, hint);
        self.interpolate(k, t, s.i, s.j, s.w)
    }

    #[inline]
    pub fn derived_at(&self, s: MachSlot) -> Derived {
        self.derived_bracketed(s.i, s.j, s.w)
    }

    /// Bracketing tables and weight for Mach `m` (constant outside the tabulated range), as
    /// [`AirfoilTable`] does.
    #[inline]
    fn bracket(&self, mach: f64) -> (usize, usize, f64) {
        let t = &self.mach;
        let n = t.len();
        if n == 1 || mach <= t[0] {
            return (0, 0, 0.0);
        }
        if mach >= t[n - 1] {
            return (n - 1, n - 1, 0.0);
        }
        let mut i = 0;
        while t[i + 1] < mach {
            i += 1;
        }
        (i, i + 1, self.weight(i, mach))
    }

    /// The weight of Mach number `mach` between tables i and i + 1.
    #[inline(always)]
    fn weight(&self, i: usize, mach: f64) -> f64 {
        let t = &self.mach;
        (mach - t[i]) / (t[i + 1] - t[i])
    }

    /// CL, CD, CM at α (rad, any value) and Mach number, and the derived quantities at that
    /// Mach number — one α search and one Mach bracket for all of them.
    #[inline]
    pub fn lookup(&self, alpha: f64, mach: f64) -> (Coeffs, Derived) {
        let (i, j, w) = self.bracket(mach);
        let c = self.coeffs_bracketed(alpha, i, j, w);
        (c, self.derived_bracketed(i, j, w))
    }

    /// CL, CD, CM at α (rad, any value) and Mach number.
    #[inline]
    pub fn coeffs(&self, alpha: f64, mach: f64) -> Coeffs {
        let (i, j, w) = self.bracket(mach);
        self.coeffs_bracketed(alpha, i, j, w)
    }

    /// Derived quantities interpolated in Mach.
    #[inline]
    pub fn derived(&self, mach: f64) -> Derived {
        let (i, j, w) = self.bracket(mach);
        self.derived_bracketed(i, j, w)
    }

    // Always inlined: the rotor kernel calls it from two branches (stall layer, quasi-static
    // table) and the compiler otherwise keeps it out of line (13 % of the kernel's time in a
    // call with the Mach slot passed through memory, by perf).
    #[inline(always)]
    fn coeffs_bracketed(&self, alpha: f64, mi: usize, mj: usize, w: f64) -> Coeffs {
        let (k, t) = locate(&self.alpha, &self.bucket, BUCKETS, alpha);
        self.interpolate(k, t, mi, mj, w)
    }

    /// The coefficients at weight t in α interval k of the grid, between the Mach tables mi, mj
    /// at weight w.
    #[inline(always)]
    fn interpolate(&self, k: usize, t: f64, mi: usize, mj: usize, w: f64) -> Coeffs {
        let nm = self.mach.len();
        let row = |m: usize| {
            let c = &self.cells[k * nm + m];
            [c[0] + t * c[3], c[1] + t * c[4], c[2] + t * c[5]]
        };
        let x = row(mi);
        if mi == mj {
            return Coeffs {
                cl: x[0],
                cd: x[1],
                cm: x[2],
            };
        }
        let y = row(mj);
        Coeffs {
            cl: x[0] + w * (y[0] - x[0]),
            cd: x[1] + w * (y[1] - x[1]),
            cm: x[2] + w * (y[2] - x[2]),
        }
    }

    #[inline]
    fn derived_bracketed(&self, i: usize, j: usize, w: f64) -> Derived {
        let a = self.derived[i];
        if i == j {
            return a;
        }
        a.lerp(&self.derived[j], w)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The shipped NACA 0012 table and its grid.
    fn naca0012() -> (AirfoilTable, GridTable) {
        let t =
            AirfoilTable::from_str("naca0012.csv", include_str!("../../resources/naca0012.csv"))
                .unwrap();
        let g = GridTable::new(&t);
        (t, g)
    }

    /// The common grid reproduces the table's own interpolation to round-off, over the whole
    /// circle and across and beyond the Mach range.
    #[test]
    fn grid_equals_the_table() {
        let (t, g) = naca0012();
        let mut worst: f64 = 0.0;
        for k in 0..20_000 {
            let a = -3.3 + 6.6 * (k as f64 * 0.618_034).fract();
            let m = -0.1 + 1.2 * (k as f64 * 0.414_214).fract();
            let (x, d) = g.lookup(a, m);
            let y = t.coeffs(a, m);
            worst = worst
                .max((x.cl - y.cl).abs())
                .max((x.cd - y.cd).abs())
                .max((x.cm - y.cm).abs());
            assert_eq!(d, t.derived(m));
        }
        assert!(worst < 1e-12, "{worst}");
    }

    /// A guessed interval changes nothing: the hinted look-up gives the plain look-up's bits for
    /// angles anywhere on (and off) the circle, on the breakpoints themselves and beside them,
    /// NaN, and guesses that are right, neighbouring, far off or out of range; and it leaves
    /// the interval it found as the next guess.
    #[test]
    fn a_hint_gives_the_same_bits() {
        let (_, g) = naca0012();
        let n = g.alpha.len() as u32;
        let mut angles: Vec<f64> = (0..4000)
            .map(|k| -7.0 + 14.0 * (k as f64 * 0.618_034).fract())
            .collect();
        // The breakpoints, the bucket starts and the few ulp around both (where the bucket's
        // rounding picks the neighbouring interval: the margin of `locate_from_hint`).
        let pi = std::f64::consts::PI;
        let starts = (0..=BUCKETS).map(|c| -pi + c as f64 * (2.0 * pi / BUCKETS as f64));
        for a in g.alpha.clone().into_iter().chain(starts) {
            let (mut up, mut down) = (a, a);
            for _ in 0..8 {
                (up, down) = (up.next_up(), down.next_down());
                angles.extend([up, down]);
            }
            angles.extend([a, a + 2.0 * pi, a - 1e-13, a - 1e-12, a - 2e-12]);
        }
        angles.push(f64::NAN);
        let bits = |c: Coeffs| [c.cl.to_bits(), c.cd.to_bits(), c.cm.to_bits()];
        let mut hits = 0;
        for (k, &a) in angles.iter().enumerate() {
            let s = g.slot(0.2 + 0.6 * (k as f64 * 0.414_214).fract());
            let want = g.coeffs_at(a, s);
            let (found, _) = locate(&g.alpha, &g.bucket, BUCKETS, a);
            for guess in [
                found as u32,
                found as u32 + 1,
                found.saturating_sub(1) as u32,
                found as u32 + 2,
                found.saturating_sub(2) as u32,
                0,
                n - 2,
                n - 1,
                n,
                u32::MAX,
            ] {
                let mut hint = guess;
                let got = g.coeffs_at_hinted(a, s, &mut hint);
                assert!(
                    bits(got) == bits(want) || (a.is_nan() && got.cl.is_nan()),
                    "alpha {a:e}, guess {guess}, found {found}, grid {:?}",
                    &g.alpha[found.saturating_sub(1)..found + 3]
                );
                hits += (hint == guess) as usize;
                if !a.is_nan() {
                    assert_eq!(hint as usize, found, "alpha {a:e}, guess {guess}");
                }
            }
        }
        assert!(hits > angles.len(), "the fast path taken: {hits}");
    }

    /// The hinted Mach bracket is the search's, bit for bit: Mach numbers across and beyond
    /// the tables, on each table's Mach number and next to it, NaN, every guess.
    #[test]
    fn a_mach_hint_gives_the_same_slot() {
        let (_, g) = naca0012();
        let mut machs: Vec<f64> = (0..2000)
            .map(|k| -0.1 + 1.3 * (k as f64 * 0.618_034).fract())
            .collect();
        for &m in &g.mach {
            machs.extend([m, m.next_up(), m.next_down()]);
        }
        machs.push(f64::NAN);
        let key = |s: MachSlot| (s.i, s.j, s.w.to_bits());
        let n = g.mach.len() as u32;
        for &m in &machs {
            let want = g.slot(m);
            for guess in 0..n + 2 {
                let mut hint = guess;
                let got = g.slot_hinted(m, &mut hint);
                assert_eq!(key(got), key(want), "Mach {m:e}, guess {guess}");
                assert!(
                    hint == guess || hint as usize == want.i,
                    "Mach {m:e}, guess {guess}"
                );
            }
        }
    }
}
