//! Static airfoil tables: CL, CD and CM against angle of attack over −180…180° and,
//! where the data give several, Mach number.
//!
//! Two file forms are read (see `parse`):
//! * the CSV form of `data/`: `#` comment lines, a header with `alpha_deg,CL,CD,CM`
//!   (and optionally `mach`), one row per angle; a blank cell means "not tabulated at that angle";
//! * the standard C81 fixed-width format (one sub-table per coefficient, Mach numbers in columns).
//!
//! The lift slope, zero-lift angle and static stall angles are derived from the table
//! ([`Derived`]), never typed in. Interpolation is linear in α (periodic over ±180°) and linear in
//! Mach, held constant outside the tabulated Mach range (documented in `docs/model.md`).
//! A look-up does no search: every curve carries a uniform bucket index built at load time
//! ([`Curve::eval`] is O(1) and exact).

mod grid;
mod parse;

pub use grid::{GridTable, MachSlot};

pub use parse::{parse_c81, parse_csv, TableError};

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use std::path::Path;

/// Number of uniform buckets over [−π, π] in the look-up index (0.5° each).
const BUCKETS: usize = 720;

/// One tabulated coefficient against α (rad), strictly increasing, spanning [−π, π].
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct Curve {
    alpha: Vec<f64>,
    value: Vec<f64>,
    /// bucket[c] = index of the last breakpoint at or below the start of bucket c.
    bucket: Vec<u32>,
}

impl Curve {
    /// Builds a curve; `alpha` (rad) must be strictly increasing and span [−π, π] (checked by
    /// the parser, which can name the line).
    pub fn new(alpha: Vec<f64>, value: Vec<f64>) -> Curve {
        assert!(alpha.len() >= 2 && alpha.len() == value.len());
        let bucket = bucket_index(&alpha, BUCKETS);
        Curve {
            alpha,
            value,
            bucket,
        }
    }

    pub fn alphas(&self) -> &[f64] {
        &self.alpha
    }

    pub fn values(&self) -> &[f64] {
        &self.value
    }

    /// Linear interpolation at α (rad, any value: wrapped into [−π, π]).
    #[inline]
    pub fn eval(&self, alpha: f64) -> f64 {
        let (i, t) = locate(&self.alpha, &self.bucket, BUCKETS, alpha);
        self.value[i] + t * (self.value[i + 1] - self.value[i])
    }
}

/// Uniform bucket index over [−π, π] for a strictly increasing breakpoint grid spanning it:
/// entry c is the last breakpoint at or below the start of bucket c (`buckets` + 1 entries).
pub(crate) fn bucket_index(alpha: &[f64], buckets: usize) -> Vec<u32> {
    let width = 2.0 * PI / buckets as f64;
    let mut bucket = Vec::with_capacity(buckets + 1);
    let mut i = 0usize;
    for c in 0..=buckets {
        let start = -PI + c as f64 * width;
        while i + 2 < alpha.len() && alpha[i + 1] <= start {
            i += 1;
        }
        bucket.push(i as u32);
    }
    bucket
}

/// The grid interval i and the weight t ∈ [0, 1] of α (any value, wrapped into [−π, π]): O(1)
/// through the bucket index, then at most a few steps forward.
#[inline]
pub(crate) fn locate(alpha: &[f64], bucket: &[u32], buckets: usize, a: f64) -> (usize, f64) {
    locate_wrapped(alpha, bucket, buckets, wrap_angle(a))
}

/// [`locate`] with a guess of the interval (the one a caller found for a nearby angle, as the
/// rotor's sections do from one evaluation to the next), updated to the interval found. Where
/// the wrapped angle lies inside the guessed interval, α_k < a < α_{k+1} − [`HINT_MARGIN`],
/// that is the interval [`locate`] finds: its walk passes every breakpoint below a, and starts
/// at or before α_k because the bucket's first breakpoint is at or below the bucket's start,
/// which is a rounded down to the bucket width — to within a few 10⁻¹⁶ rad, which is why
/// the margin: an angle just below a breakpoint that coincides with a bucket start can round
/// into the next bucket, and [`locate`] then returns the next interval with t = 0 (found by the
/// test). So the bucket and the walk are skipped with the same result, bit for bit; anywhere
/// else (on or next to a breakpoint, a stale or out-of-range guess, NaN) it is [`locate`].
#[inline(always)]
pub(crate) fn locate_from_hint(
    alpha: &[f64],
    bucket: &[u32],
    buckets: usize,
    a: f64,
    hint: &mut u32,
) -> (usize, f64) {
    let a = wrap_angle(a);
    let k = *hint as usize;
    if let (Some(&a0), Some(&a1)) = (alpha.get(k), alpha.get(k + 1)) {
        if a0 < a && a < a1 - HINT_MARGIN {
            return (k, ((a - a0) / (a1 - a0)).clamp(0.0, 1.0));
        }
    }
    let (i, t) = locate_wrapped(alpha, bucket, buckets, a);
    *hint = i as u32;
    (i, t)
}

/// How far below the next breakpoint a hinted angle must lie for [`locate_from_hint`] to skip
/// the search (rad): far above the bucket start's rounding (~10⁻¹⁵ rad), far below any
/// breakpoint spacing.
const HINT_MARGIN: f64 = 1e-12;

/// [`locate`] of an angle already in [−π, π].
#[inline(always)]
fn locate_wrapped(alpha: &[f64], bucket: &[u32], buckets: usize, a: f64) -> (usize, f64) {
    let width = 2.0 * PI / buckets as f64;
    let c = (((a + PI) / width) as usize).min(buckets);
    let mut i = bucket[c] as usize;
    let n = alpha.len();
    while i + 2 < n && alpha[i + 1] < a {
        i += 1;
    }
    let (a0, a1) = (alpha[i], alpha[i + 1]);
    (i, ((a - a0) / (a1 - a0)).clamp(0.0, 1.0))
}

/// Wraps an angle into [−π, π].
#[inline]
pub fn wrap_angle(a: f64) -> f64 {
    if (-PI..=PI).contains(&a) {
        a
    } else {
        let w = (a + PI).rem_euclid(2.0 * PI) - PI;
        if w < -PI {
            w + 2.0 * PI
        } else {
            w
        }
    }
}

/// CL, CD, CM at one Mach number.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct MachTable {
    pub mach: f64,
    pub cl: Curve,
    pub cd: Curve,
    pub cm: Curve,
    pub derived: Derived,
}

/// Quantities derived from a table (per Mach number).
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq)]
pub struct Derived {
    /// Zero-lift angle α_0 (rad).
    pub alpha0: f64,
    /// Lift-curve slope C_lα (1/rad), least squares over the tabulated points within ±6° of α_0.
    pub lift_slope: f64,
    /// Static stall angle α_ss (rad): the angle of the CL maximum above α_0 that the first lift
    /// break (a fall of more than [`STALL_BREAK`]) ends.
    pub alpha_stall: f64,
    /// CL at α_ss.
    pub cl_max: f64,
    /// Negative static stall angle (first CL minimum below α_0), rad.
    pub alpha_stall_neg: f64,
    /// CL at the negative stall angle.
    pub cl_min: f64,
    /// Zero-lift moment C_M0.
    pub cm0: f64,
}

impl Derived {
    /// Linear interpolation towards `b` by weight w (the Mach interpolation of the table).
    #[inline]
    pub fn lerp(&self, b: &Derived, w: f64) -> Derived {
        let l = |x: f64, y: f64| x + w * (y - x);
        Derived {
            alpha0: l(self.alpha0, b.alpha0),
            lift_slope: l(self.lift_slope, b.lift_slope),
            alpha_stall: l(self.alpha_stall, b.alpha_stall),
            cl_max: l(self.cl_max, b.cl_max),
            alpha_stall_neg: l(self.alpha_stall_neg, b.alpha_stall_neg),
            cl_min: l(self.cl_min, b.cl_min),
            cm0: l(self.cm0, b.cm0),
        }
    }
}

/// Section coefficients from a table look-up.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Coeffs {
    pub cl: f64,
    pub cd: f64,
    pub cm: f64,
}

/// A static airfoil table, possibly with a Mach dimension (tables sorted by Mach).
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct AirfoilTable {
    pub name: String,
    pub tables: Vec<MachTable>,
}

impl AirfoilTable {
    /// Reads a table file; the form is chosen from the content (C81 when the first
    /// non-comment line is not a CSV header). Errors name the file and the line.
    pub fn from_file(path: &Path) -> Result<AirfoilTable, TableError> {
        let text = std::fs::read_to_string(path).map_err(|e| TableError {
            file: path.display().to_string(),
            line: 0,
            message: format!("cannot read the airfoil table: {e}"),
        })?;
        Self::from_str(&path.display().to_string(), &text)
    }

    /// Reads one CSV file per Mach number (the form of `data/naca0012-static/`). Each
    /// file's Mach number is its `mach` column if it has one, else the `M<number>` in its file
    /// name (e.g. `naca0012_c81_M0.30.csv`); two files with the same Mach are an error.
    pub fn from_mach_files(paths: &[&Path]) -> Result<AirfoilTable, TableError> {
        if paths.len() == 1 {
            return Self::from_file(paths[0]);
        }
        let mut tables: Vec<MachTable> = Vec::new();
        let mut name = String::new();
        for p in paths {
            let file = p.display().to_string();
            let mut t = Self::from_file(p)?;
            if t.tables.len() == 1 && t.tables[0].mach == 0.0 {
                let m = mach_from_file_name(p).ok_or_else(|| TableError {
                    file: file.clone(),
                    line: 0,
                    message: "no 'mach' column and no M<number> in the file name: cannot tell its Mach number".into(),
                })?;
                t.tables[0].mach = m;
            }
            for mt in t.tables {
                if tables.iter().any(|x| (x.mach - mt.mach).abs() < 1e-12) {
                    return Err(TableError {
                        file,
                        line: 0,
                        message: format!("Mach {} is given twice", mt.mach),
                    });
                }
                tables.push(mt);
            }
            if name.is_empty() {
                name = t.name;
            }
        }
        tables.sort_by(|a, b| a.mach.total_cmp(&b.mach));
        Ok(AirfoilTable { name, tables })
    }

    /// Parses a table from text; `file` is only used in error messages.
    pub fn from_str(file: &str, text: &str) -> Result<AirfoilTable, TableError> {
        let first = text
            .lines()
            .map(str::trim)
            .find(|l| !l.is_empty() && !l.starts_with('#'))
            .unwrap_or("");
        if first.to_ascii_lowercase().contains("alpha_deg") {
            parse_csv(file, text)
        } else {
            parse_c81(file, text)
        }
    }

    /// Builds a table from per-Mach curves (α in rad), deriving the characteristic angles.
    pub fn from_curves(name: &str, mut rows: Vec<(f64, Curve, Curve, Curve)>) -> AirfoilTable {
        rows.sort_by(|a, b| a.0.total_cmp(&b.0));
        let tables = rows
            .into_iter()
            .map(|(mach, cl, cd, cm)| {
                let derived = derive(&cl, &cm);
                MachTable {
                    mach,
                    cl,
                    cd,
                    cm,
                    derived,
                }
            })
            .collect();
        AirfoilTable {
            name: name.to_string(),
            tables,
        }
    }

    /// Bracketing tables and weight for Mach `m` (constant outside the tabulated range).
    #[inline]
    fn bracket(&self, mach: f64) -> (usize, usize, f64) {
        let t = &self.tables;
        let n = t.len();
        if n == 1 || mach <= t[0].mach {
            return (0, 0, 0.0);
        }
        if mach >= t[n - 1].mach {
            return (n - 1, n - 1, 0.0);
        }
        let mut i = 0;
        while t[i + 1].mach < mach {
            i += 1;
        }
        let w = (mach - t[i].mach) / (t[i + 1].mach - t[i].mach);
        (i, i + 1, w)
    }

    /// CL, CD, CM at α (rad, any value) and Mach number.
    #[inline]
    pub fn coeffs(&self, alpha: f64, mach: f64) -> Coeffs {
        let (i, j, w) = self.bracket(mach);
        let a = &self.tables[i];
        let ca = Coeffs {
            cl: a.cl.eval(alpha),
            cd: a.cd.eval(alpha),
            cm: a.cm.eval(alpha),
        };
        if i == j {
            return ca;
        }
        let b = &self.tables[j];
        Coeffs {
            cl: ca.cl + w * (b.cl.eval(alpha) - ca.cl),
            cd: ca.cd + w * (b.cd.eval(alpha) - ca.cd),
            cm: ca.cm + w * (b.cm.eval(alpha) - ca.cm),
        }
    }

    /// CD alone at α and Mach number: the `cd` of [`Self::coeffs`], bit for bit, without the
    /// CL and CM look-ups.
    #[inline]
    pub fn cd(&self, alpha: f64, mach: f64) -> f64 {
        let (i, j, w) = self.bracket(mach);
        let a = self.tables[i].cd.eval(alpha);
        if i == j {
            return a;
        }
        a + w * (self.tables[j].cd.eval(alpha) - a)
    }

    /// Derived quantities interpolated in Mach.
    pub fn derived(&self, mach: f64) -> Derived {
        let (i, j, w) = self.bracket(mach);
        let a = self.tables[i].derived;
        if i == j {
            return a;
        }
        a.lerp(&self.tables[j].derived, w)
    }
}

/// The Mach number in a file name: the number after the last `M` (or `m`) that is followed by
/// a digit, e.g. `naca0012_c81_M0.30.csv` → 0.30.
fn mach_from_file_name(p: &Path) -> Option<f64> {
    let stem = p.file_stem()?.to_string_lossy().into_owned();
    let b = stem.as_bytes();
    (0..b.len()).rev().find_map(|i| {
        if (b[i] == b'M' || b[i] == b'm') && b.get(i + 1).is_some_and(|c| c.is_ascii_digit()) {
            let num: String = stem[i + 1..]
                .chars()
                .take_while(|c| c.is_ascii_digit() || *c == '.')
                .collect();
            num.trim_end_matches('.')
                .parse()
                .ok()
                .filter(|m: &f64| (0.0..5.0).contains(m))
        } else {
            None
        }
    })
}

/// A fall of CL below its running maximum that counts as the static stall break (see
/// [`derive`]): well above the tabulation noise of measured polars (±0.01–0.02), well below
/// any stall (NACA 0012: 0.3 or more).
pub const STALL_BREAK: f64 = 0.04;

/// Derives α_0, C_lα, α_ss, CL_max and C_M0 from one Mach table.
fn derive(cl: &Curve, cm: &Curve) -> Derived {
    let (al, v) = (cl.alphas(), cl.values());
    let lim = 20f64.to_radians();
    // Zero-lift angle: the sign change of CL (rising) nearest to α = 0 within ±20°.
    let mut alpha0 = 0.0;
    let mut best = f64::INFINITY;
    for i in 0..al.len() - 1 {
        if al[i] < -lim || al[i + 1] > lim {
            continue;
        }
        if v[i] <= 0.0 && v[i + 1] >= 0.0 && v[i + 1] > v[i] {
            let a = al[i] - v[i] * (al[i + 1] - al[i]) / (v[i + 1] - v[i]);
            if a.abs() < best {
                best = a.abs();
                alpha0 = a;
            }
        }
    }
    // Lift slope: least squares through (α_0, 0) over the tabulated points within ±6° of α_0.
    let win = 6f64.to_radians() + 1e-9;
    let (mut sxx, mut sxy) = (0.0, 0.0);
    for (a, c) in al.iter().zip(v) {
        let x = a - alpha0;
        if x.abs() <= win {
            sxx += x * x;
            sxy += x * c;
        }
    }
    let lift_slope = if sxx > 0.0 {
        sxy / sxx
    } else {
        // Too coarse near α_0: secant through the neighbours.
        (cl.eval(alpha0 + win) - cl.eval(alpha0 - win)) / (2.0 * win)
    };
    // Static stall: the CL maximum above α_0 (the tabulated point) that the first lift break
    // ends, a fall of more than STALL_BREAK below the running maximum; likewise below α_0.
    // A measured polar has wiggles of a few hundredths (S809 at Re 1e6: 0.94 at 10.1°, 0.93
    // at 11.2°, then rising to 1.03 at 15.2° before the break to 0.67), which are no stall:
    // the first local maximum there put α_ss at 10.1°, below the loop's rearm angle.
    let i0 = al.iter().position(|&a| a > alpha0).unwrap_or(0);
    let mut ip = i0;
    for j in i0..al.len() {
        // `>=`: on a flat top the last point, as the first-local-maximum rule had it (NACA
        // 0012 at M 0.5: 1.000 from 12° to 14°, α_ss 14°), so no other table changes.
        if v[j] >= v[ip] {
            ip = j;
        } else if v[j] < v[ip] - STALL_BREAK {
            break;
        }
    }
    let mut im = i0.saturating_sub(1);
    for j in (0..i0).rev() {
        if v[j] <= v[im] {
            im = j;
        } else if v[j] > v[im] + STALL_BREAK {
            break;
        }
    }
    Derived {
        alpha0,
        lift_slope,
        alpha_stall: al[ip],
        cl_max: v[ip],
        alpha_stall_neg: al[im],
        cl_min: v[im],
        cm0: cm.eval(alpha0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table() -> AirfoilTable {
        let text = include_str!("../../resources/naca0012.csv");
        AirfoilTable::from_str("naca0012.csv", text).unwrap()
    }

    #[test]
    fn wrap_is_periodic() {
        for a in [-7.0, -3.2, -PI, 0.3, PI, 3.5, 10.0] {
            let w = wrap_angle(a);
            assert!((-PI..=PI).contains(&w), "{a} -> {w}");
            assert!(
                ((a - w) / (2.0 * PI)).fract().abs() < 1e-12
                    || ((a - w) / (2.0 * PI)).fract().abs() > 1.0 - 1e-12
            );
        }
    }

    #[test]
    fn bucket_lookup_equals_brute_force_interpolation() {
        // Oracle: a direct linear scan. The bucket index must give the same value everywhere,
        // including exactly at breakpoints and at ±180°.
        let t = table();
        for mt in &t.tables {
            for c in [&mt.cl, &mt.cd, &mt.cm] {
                let (x, y) = (c.alphas(), c.values());
                for k in 0..=20_000 {
                    let a = -PI + 2.0 * PI * k as f64 / 20_000.0;
                    let i = (0..x.len() - 1).find(|&i| x[i + 1] >= a).unwrap();
                    let want = y[i] + (a - x[i]) / (x[i + 1] - x[i]) * (y[i + 1] - y[i]);
                    assert!((c.eval(a) - want).abs() < 1e-12, "a={a}");
                }
                for (xa, ya) in x.iter().zip(y) {
                    assert!((c.eval(*xa) - ya).abs() < 1e-12);
                }
            }
        }
    }

    #[test]
    fn derived_naca0012_m03() {
        // The shipped C81 deck at M 0.3: CL = 0.11/deg in the linear range (0.22 per 2°),
        // CLmax 1.28 at 13° (data/naca0012-static/README.md), symmetric so α_0 = 0.
        let t = table();
        let d = t.derived(0.3);
        assert!(d.alpha0.abs() < 1e-9);
        assert!(
            (d.lift_slope - 0.11 * 180.0 / PI).abs() < 1e-9,
            "{}",
            d.lift_slope
        );
        assert!((d.alpha_stall.to_degrees() - 13.0).abs() < 1e-9);
        assert!((d.cl_max - 1.28).abs() < 1e-12);
        assert!((d.alpha_stall_neg.to_degrees() + 13.0).abs() < 1e-9);
        assert_eq!(d.cm0, 0.0);
    }

    /// The static stall angle is the first lift break, not a tabulation wiggle: the S809
    /// polar (Re 1e6, OSU) dips from 0.94 at 10.1° to 0.93 at 11.2°, rises to its maximum
    /// 1.03 at 15.2° and breaks to 0.67 at 20° (data/osu-s809/README.md): α_ss = 15.2°.
    /// Below α_0 the wiggle at −6.2° (−0.61, then −0.58) is passed too: the minimum −0.80 at −16.2°.
    #[test]
    fn static_stall_is_the_first_lift_break() {
        let t = AirfoilTable::from_str(
            "S809_AD15_static.csv",
            include_str!("../../data/osu-s809/S809_AD15_static.csv"),
        )
        .unwrap();
        let d = t.derived(0.0);
        assert!((d.alpha_stall.to_degrees() - 15.2).abs() < 1e-9, "{d:?}");
        assert!((d.cl_max - 1.03).abs() < 1e-12);
        assert!(
            (d.alpha_stall_neg.to_degrees() + 16.2).abs() < 1e-9,
            "{d:?}"
        );
    }

    #[test]
    fn mach_interpolation_is_linear_and_held_outside() {
        let t = table();
        let a = 12f64.to_radians();
        let c2 = t.coeffs(a, 0.2).cl;
        let c3 = t.coeffs(a, 0.3).cl;
        assert!((t.coeffs(a, 0.25).cl - 0.5 * (c2 + c3)).abs() < 1e-12);
        assert_eq!(t.coeffs(a, 0.0).cl, c2);
        assert_eq!(t.coeffs(a, 0.99).cl, t.coeffs(a, 0.9).cl);
    }

    /// One CSV file per Mach number, Mach from the file name, read back equal to the combined
    /// table with a mach column.
    #[test]
    fn one_file_per_mach() {
        let dir = std::env::temp_dir().join(format!("mach_files_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let t = table();
        let mut paths = Vec::new();
        for mt in &t.tables[..3] {
            let p = dir.join(format!("naca0012_M{:.2}.csv", mt.mach));
            let mut text = String::from("# test\nalpha_deg,CL,CD,CM\n");
            for (a, v) in mt.cl.alphas().iter().zip(mt.cl.values()) {
                text += &format!(
                    "{},{},{},{}\n",
                    a.to_degrees(),
                    v,
                    mt.cd.eval(*a),
                    mt.cm.eval(*a)
                );
            }
            std::fs::write(&p, text).unwrap();
            paths.push(p);
        }
        let refs: Vec<&Path> = paths.iter().map(|p| p.as_path()).collect();
        let m = AirfoilTable::from_mach_files(&refs).unwrap();
        assert_eq!(
            m.tables.iter().map(|x| x.mach).collect::<Vec<_>>(),
            vec![0.2, 0.3, 0.4]
        );
        let a = 12f64.to_radians();
        assert!((m.coeffs(a, 0.25).cl - t.coeffs(a, 0.25).cl).abs() < 1e-12);
        let dup = [refs[0], refs[0]];
        assert!(AirfoilTable::from_mach_files(&dup)
            .unwrap_err()
            .message
            .contains("twice"));
        assert_eq!(
            mach_from_file_name(Path::new("x/naca0012_c81_M0.75.csv")),
            Some(0.75)
        );
        assert_eq!(mach_from_file_name(Path::new("table.csv")), None);
        std::fs::remove_dir_all(&dir).ok();
    }
}
