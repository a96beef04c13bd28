//! The hot-path form of an [`AirfoilTable`]: all curves of all Mach tables resampled onto one
//! common α grid — the union of every curve's breakpoints — so that one bucket look-up serves
//! CL, CD and CM at both bracketing Mach numbers. Because every original curve is linear between
//! its own breakpoints and the union grid only refines them, the interpolation is exactly that of
//! the table (to round-off; tested against [`AirfoilTable::coeffs`]).

use super::{bucket_index, locate, AirfoilTable, Coeffs, Derived};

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
    /// [cl, cd, cm] at (Mach m, grid point i), index m·n_alpha + i.
    values: Vec<[f64; 3]>,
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
        let n = alpha.len();
        let mut values = Vec::with_capacity(t.tables.len() * n);
        for m in &t.tables {
            for &a in &alpha {
                values.push([m.cl.eval(a), m.cd.eval(a), m.cm.eval(a)]);
            }
        }
        let bucket = bucket_index(&alpha, BUCKETS);
        GridTable {
            alpha,
            bucket,
            mach: t.tables.iter().map(|m| m.mach).collect(),
            values,
            derived: t.tables.iter().map(|m| m.derived).collect(),
        }
    }

    /// The bracketing tables of a Mach number, for several look-ups at that Mach number.
    #[inline]
    pub fn slot(&self, mach: f64) -> MachSlot {
        let (i, j, w) = self.bracket(mach);
        MachSlot { i, j, w }
    }

    #[inline]
    pub fn coeffs_at(&self, alpha: f64, s: MachSlot) -> Coeffs {
        self.coeffs_bracketed(alpha, s.i, s.j, s.w)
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
        (i, i + 1, (mach - t[i]) / (t[i + 1] - t[i]))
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
    // call with the Mach slot passed through memory; issue 13 profile).
    #[inline(always)]
    fn coeffs_bracketed(&self, alpha: f64, mi: usize, mj: usize, w: f64) -> Coeffs {
        let (k, t) = locate(&self.alpha, &self.bucket, BUCKETS, alpha);
        let n = self.alpha.len();
        let row = |m: usize| {
            let (p, q) = (self.values[m * n + k], self.values[m * n + k + 1]);
            [
                p[0] + t * (q[0] - p[0]),
                p[1] + t * (q[1] - p[1]),
                p[2] + t * (q[2] - p[2]),
            ]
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

    /// The common grid reproduces the table's own interpolation to round-off, over the whole
    /// circle and across and beyond the Mach range.
    #[test]
    fn grid_equals_the_table() {
        let t =
            AirfoilTable::from_str("naca0012.csv", include_str!("../../resources/naca0012.csv"))
                .unwrap();
        let g = GridTable::new(&t);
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
}
