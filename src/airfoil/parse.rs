//! Readers for the CSV and C81 airfoil-table forms. Every error names the file and the line.

use super::{AirfoilTable, Curve};
use std::f64::consts::PI;
use std::fmt;

/// A malformed or unreadable table: file, 1-based line (0 = the whole file) and what is wrong.
#[derive(Debug, Clone, PartialEq)]
pub struct TableError {
    pub file: String,
    pub line: usize,
    pub message: String,
}

impl fmt::Display for TableError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.line > 0 {
            write!(f, "{}:{}: {}", self.file, self.line, self.message)
        } else {
            write!(f, "{}: {}", self.file, self.message)
        }
    }
}

impl std::error::Error for TableError {}

/// Tolerance on the ±180° end points (deg): tables written to 0.01° still count as spanning.
const SPAN_TOL_DEG: f64 = 1e-6;

fn err(file: &str, line: usize, message: impl Into<String>) -> TableError {
    TableError {
        file: file.to_string(),
        line,
        message: message.into(),
    }
}

/// Collects (α, value, line) points of one coefficient into a checked curve.
fn build_curve(file: &str, what: &str, pts: &[(f64, f64, usize)]) -> Result<Curve, TableError> {
    if pts.len() < 2 {
        let line = pts.first().map(|p| p.2).unwrap_or(0);
        return Err(err(
            file,
            line,
            format!(
                "{what}: too few rows ({}; at least 2 are needed)",
                pts.len()
            ),
        ));
    }
    for w in pts.windows(2) {
        if w[1].0 <= w[0].0 {
            return Err(err(
                file,
                w[1].2,
                format!(
                    "{what}: angles must increase strictly ({} deg follows {} deg)",
                    w[1].0, w[0].0
                ),
            ));
        }
    }
    let (first, last) = (pts[0], pts[pts.len() - 1]);
    if first.0 > -180.0 + SPAN_TOL_DEG || last.0 < 180.0 - SPAN_TOL_DEG {
        let line = if first.0 > -180.0 + SPAN_TOL_DEG {
            first.2
        } else {
            last.2
        };
        return Err(err(
            file,
            line,
            format!(
                "{what}: the table must span -180..180 deg (it spans {}..{} deg)",
                first.0, last.0
            ),
        ));
    }
    let alpha = pts
        .iter()
        .map(|p| (p.0.clamp(-180.0, 180.0)).to_radians().clamp(-PI, PI))
        .collect();
    let value = pts.iter().map(|p| p.1).collect();
    Ok(Curve::new(alpha, value))
}

fn parse_number(file: &str, line: usize, col: &str, s: &str) -> Result<f64, TableError> {
    let v: f64 = s.trim().parse().map_err(|_| {
        err(
            file,
            line,
            format!("column '{col}': '{}' is not a number", s.trim()),
        )
    })?;
    if !v.is_finite() {
        return Err(err(
            file,
            line,
            format!("column '{col}': value '{}' is not finite", s.trim()),
        ));
    }
    Ok(v)
}

/// Parses the CSV form: `#` comments, a header naming `alpha_deg`, `CL`, `CD`, `CM` (any
/// case, any order) and optionally `mach`; a blank cell = not tabulated at that angle.
pub fn parse_csv(file: &str, text: &str) -> Result<AirfoilTable, TableError> {
    let mut header: Option<(usize, Vec<String>)> = None;
    // Per Mach number (in order of appearance): per coefficient, its points.
    type Pts = Vec<(f64, f64, usize)>;
    let mut machs: Vec<(f64, [Pts; 3])> = Vec::new();
    let mut name = String::new();
    for (k, raw) in text.lines().enumerate() {
        let ln = k + 1;
        let line = raw.trim();
        if line.is_empty() {
            continue;
        }
        if let Some(c) = line.strip_prefix('#') {
            if name.is_empty() {
                name = c.trim().chars().take(120).collect();
            }
            continue;
        }
        let cells: Vec<&str> = line.split(',').collect();
        let Some((_, cols)) = &header else {
            let cols: Vec<String> = cells
                .iter()
                .map(|c| c.trim().to_ascii_lowercase())
                .collect();
            for need in ["alpha_deg", "cl", "cd", "cm"] {
                if !cols.iter().any(|c| c == need) {
                    return Err(err(
                        file,
                        ln,
                        format!(
                            "header lacks the column '{need}' (found: {})",
                            cols.join(",")
                        ),
                    ));
                }
            }
            header = Some((ln, cols));
            continue;
        };
        if cells.len() != cols.len() {
            return Err(err(
                file,
                ln,
                format!("{} cells where the header has {}", cells.len(), cols.len()),
            ));
        }
        let idx = |n: &str| cols.iter().position(|c| c == n);
        let alpha = parse_number(file, ln, "alpha_deg", cells[idx("alpha_deg").unwrap()])?;
        let mach = match idx("mach") {
            Some(i) => {
                let m = parse_number(file, ln, "mach", cells[i])?;
                if !(0.0..5.0).contains(&m) {
                    return Err(err(
                        file,
                        ln,
                        format!("column 'mach': {m} is out of range 0..5"),
                    ));
                }
                m
            }
            None => 0.0,
        };
        let slot = match machs.iter().position(|(m, _)| *m == mach) {
            Some(s) => s,
            None => {
                machs.push((mach, [Vec::new(), Vec::new(), Vec::new()]));
                machs.len() - 1
            }
        };
        for (c, n) in ["cl", "cd", "cm"].iter().enumerate() {
            let cell = cells[idx(n).unwrap()];
            if cell.trim().is_empty() {
                continue;
            }
            let v = parse_number(file, ln, n, cell)?;
            machs[slot].1[c].push((alpha, v, ln));
        }
    }
    if header.is_none() {
        return Err(err(file, 0, "no header line 'alpha_deg,CL,CD,CM' found"));
    }
    if machs.is_empty() {
        return Err(err(file, 0, "no data rows"));
    }
    let mut rows = Vec::new();
    for (mach, pts) in &machs {
        let label = |c: &str| {
            if machs.len() > 1 {
                format!("{c} at mach {mach}")
            } else {
                c.to_string()
            }
        };
        rows.push((
            *mach,
            build_curve(file, &label("CL"), &pts[0])?,
            build_curve(file, &label("CD"), &pts[1])?,
            build_curve(file, &label("CM"), &pts[2])?,
        ));
    }
    Ok(AirfoilTable::from_curves(&name, rows))
}

/// Splits a C81 data line into 7-character fixed-width fields (the C81 convention).
fn fields7(line: &str) -> Vec<&str> {
    let mut out = Vec::new();
    let mut s = line.trim_end();
    while !s.is_empty() {
        let cut = s.char_indices().nth(7).map(|(i, _)| i).unwrap_or(s.len());
        out.push(&s[..cut]);
        s = &s[cut..];
    }
    out
}

/// Parses the standard C81 format: a title line (A30 then six I2 counts: ML, NL, MD, ND, MM, NM —
/// the number of Mach numbers and angles of the CL, CD and CM sub-tables), then each sub-table: a
/// line of Mach numbers (7 blanks, then F7 fields, 9 per line), then one row per angle (F7 angle,
/// then one F7 value per Mach, continued on following lines after 9 values).
pub fn parse_c81(file: &str, text: &str) -> Result<AirfoilTable, TableError> {
    let lines: Vec<&str> = text.lines().collect();
    let mut k = 0usize;
    while k < lines.len() && lines[k].trim().is_empty() {
        k += 1;
    }
    if k >= lines.len() {
        return Err(err(
            file,
            0,
            "empty file (neither a CSV header nor a C81 title line)",
        ));
    }
    let title = lines[k];
    let tl = k + 1;
    if !title.is_ascii() {
        // Fixed-width C81 columns are bytes; a multi-byte character would shift them (and
        // slicing inside it would panic — found by the fuzzer).
        return Err(err(
            file,
            tl,
            "not a CSV table (no 'alpha_deg' header), and the C81 title line is not ASCII",
        ));
    }
    if title.len() < 42 {
        return Err(err(
            file,
            tl,
            "not a CSV table (no 'alpha_deg' header) and not a C81 title line (A30 + 6I2)",
        ));
    }
    let name = title[..30].trim().to_string();
    // End-of-file errors point at the last line (found by the fuzzer: they named line N + 1).
    let last = lines.len();
    let counts: Result<Vec<usize>, _> = (0..6)
        .map(|i| title[30 + 2 * i..32 + 2 * i].trim().parse::<usize>())
        .collect();
    let counts = counts.map_err(|_| {
        err(
            file,
            tl,
            "C81 title: the six I2 counts after column 30 are not integers",
        )
    })?;
    k += 1;
    // Per coefficient (CL, CD, CM): its Mach numbers and, per Mach number, the points
    // (α, value, source line).
    type Points = Vec<(f64, f64, usize)>;
    let mut subs: Vec<(Vec<f64>, Vec<Points>)> = Vec::new();
    for (s, what) in ["CL", "CD", "CM"].iter().enumerate() {
        let (nm, na) = (counts[2 * s], counts[2 * s + 1]);
        if nm == 0 || na < 2 {
            return Err(err(
                file,
                tl,
                format!("C81 {what}: {nm} Mach numbers and {na} angles"),
            ));
        }
        // Mach line(s).
        let mut mach = Vec::new();
        let mut first = true;
        while mach.len() < nm {
            let ln = k + 1;
            let line = lines.get(k).ok_or_else(|| {
                err(
                    file,
                    last,
                    format!("C81 {what}: file ends in the Mach line"),
                )
            })?;
            let f = fields7(line);
            let start = if first { 1 } else { 0 };
            first = false;
            for c in f.iter().skip(start) {
                if mach.len() < nm {
                    mach.push(parse_number(file, ln, &format!("{what} mach"), c)?);
                }
            }
            k += 1;
        }
        let mut pts = vec![Vec::new(); nm];
        for _ in 0..na {
            let ln = k + 1;
            let line = lines.get(k).ok_or_else(|| {
                err(
                    file,
                    last,
                    format!("C81 {what}: file ends inside the table"),
                )
            })?;
            let f = fields7(line);
            if f.is_empty() {
                return Err(err(file, ln, format!("C81 {what}: empty row")));
            }
            let alpha = parse_number(file, ln, &format!("{what} alpha"), f[0])?;
            let mut vals = Vec::new();
            for c in f.iter().skip(1) {
                vals.push(parse_number(file, ln, what, c)?);
            }
            k += 1;
            while vals.len() < nm {
                let ln2 = k + 1;
                let cont = lines.get(k).ok_or_else(|| {
                    err(
                        file,
                        last,
                        format!("C81 {what}: file ends inside a continued row"),
                    )
                })?;
                let f = fields7(cont);
                // Continuation lines start with a blank 7-character angle field.
                for c in f.iter().skip(1) {
                    vals.push(parse_number(file, ln2, what, c)?);
                }
                if f.len() <= 1 {
                    return Err(err(
                        file,
                        ln2,
                        format!("C81 {what}: empty continuation row"),
                    ));
                }
                k += 1;
            }
            if vals.len() != nm {
                return Err(err(
                    file,
                    ln,
                    format!(
                        "C81 {what}: {} values where {nm} Mach numbers are declared",
                        vals.len()
                    ),
                ));
            }
            for (m, v) in vals.into_iter().enumerate() {
                pts[m].push((alpha, v, ln));
            }
        }
        subs.push((mach, pts));
    }
    // Mach numbers common to all three sub-tables; the others are ignored (documented).
    let mut rows = Vec::new();
    for (m, cl_pts) in subs[0].0.iter().zip(&subs[0].1) {
        let find = |s: usize| subs[s].0.iter().position(|x| (x - m).abs() < 1e-9);
        if let (Some(d), Some(c)) = (find(1), find(2)) {
            rows.push((
                *m,
                build_curve(file, &format!("CL at mach {m}"), cl_pts)?,
                build_curve(file, &format!("CD at mach {m}"), &subs[1].1[d])?,
                build_curve(file, &format!("CM at mach {m}"), &subs[2].1[c])?,
            ));
        }
    }
    if rows.is_empty() {
        return Err(err(
            file,
            tl,
            "C81: no Mach number is tabulated for all of CL, CD and CM",
        ));
    }
    Ok(AirfoilTable::from_curves(&name, rows))
}

#[cfg(test)]
mod tests {
    use super::*;

    const GOOD: &str =
        "# test\nalpha_deg,CL,CD,CM\n-180,0,0.02,0\n0,0,0.01,\n10,1.0,,0\n180,0,0.02,0\n";

    #[test]
    fn reads_blank_cells_as_untabulated() {
        let t = parse_csv("t.csv", GOOD).unwrap();
        assert_eq!(t.tables.len(), 1);
        assert_eq!(t.tables[0].cl.alphas().len(), 4);
        assert_eq!(t.tables[0].cd.alphas().len(), 3);
        assert_eq!(t.tables[0].cm.alphas().len(), 3);
        assert!((t.coeffs(5f64.to_radians(), 0.0).cl - 0.5).abs() < 1e-12);
    }

    fn bad(text: &str) -> TableError {
        parse_csv("bad.csv", text).unwrap_err()
    }

    #[test]
    fn malformed_tables_name_file_and_line() {
        let e = bad("alpha_deg,CL,CD,CM\n-180,0,0,0\n10,1,0,0\n5,1,0,0\n180,0,0,0\n");
        assert_eq!((e.file.as_str(), e.line), ("bad.csv", 4), "{e}");
        assert!(e.message.contains("increase"), "{e}");
        let e = bad("alpha_deg,CL,CD,CM\n-180,0,0,0\n0,NaN,0,0\n180,0,0,0\n");
        assert_eq!(e.line, 3, "{e}");
        let e = bad("alpha_deg,CL,CD\n-180,0,0\n180,0,0\n");
        assert_eq!(e.line, 1);
        assert!(e.message.contains("'cm'"), "{e}");
        let e = bad("alpha_deg,CL,CD,CM\n-180,0,0,0\n");
        assert!(e.message.contains("too few rows"), "{e}");
        let e = bad("alpha_deg,CL,CD,CM\n-10,0,0,0\n10,0,0,0\n");
        assert!(e.message.contains("span"), "{e}");
        let e = bad("alpha_deg,CL,CD,CM\n-180,0,0\n");
        assert!(e.message.contains("cells"), "{e}");
        let e = bad("alpha_deg,CL,CD,CM\n-180,x,0,0\n");
        assert_eq!(e.line, 2);
        assert!(e.to_string().starts_with("bad.csv:2: "), "{e}");
    }

    #[test]
    fn mach_column_gives_several_tables() {
        let text = "alpha_deg,mach,CL,CD,CM\n-180,0.3,0,0,0\n180,0.3,0,0,0\n-180,0.2,0,0,0\n0,0.2,0,0,0\n180,0.2,0,0,0\n";
        let t = parse_csv("m.csv", text).unwrap();
        assert_eq!(t.tables.len(), 2);
        assert_eq!(t.tables[0].mach, 0.2);
    }

    /// Regression (found by the fuzzer): a non-ASCII first line used to panic when sliced at
    /// the fixed C81 title columns.
    #[test]
    fn non_ascii_title_is_an_error_not_a_panic() {
        let text = "a\u{e9}\u{e9}\u{e9}\u{e9}\u{e9}\u{e9}\u{e9}\u{e9}\u{e9}\u{e9}\u{e9}al\u{e9}\u{e9}\u{e9}\u{e9}\u{e9}\u{e9}\u{e9}\u{e9}CL,CD,CM\n-180,0,0,0\n";
        let e = AirfoilTable::from_str("f.c81", text).unwrap_err();
        assert_eq!(e.line, 1);
    }

    /// A C81 deck written field by field (7 characters each) with 2 Mach numbers, one of them
    /// continued onto a second line, must read back the same numbers.
    #[test]
    fn reads_c81() {
        let f = |x: f64| format!("{x:>7.3}");
        let mut s = format!(
            "{:<30}{:>2}{:>2}{:>2}{:>2}{:>2}{:>2}\n",
            "TEST 0012", 2, 3, 2, 3, 1, 3
        );
        for sub in 0..3 {
            let machs: &[f64] = if sub == 2 { &[0.3] } else { &[0.3, 0.5] };
            s += &format!(
                "{:7}{}\n",
                "",
                machs.iter().map(|m| f(*m)).collect::<String>()
            );
            for a in [-180.0, 0.0, 180.0] {
                let v: Vec<f64> = machs.iter().map(|m| m + a / 1000.0 + sub as f64).collect();
                // The second Mach value goes on a continuation line (blank angle field), the
                // form C81 uses past 9 Mach numbers; the reader must accept it anywhere.
                s += &format!("{a:>7.2}{}\n", f(v[0]));
                if v.len() > 1 {
                    s += &format!("{:7}{}\n", "", f(v[1]));
                }
            }
        }
        let t = AirfoilTable::from_str("t.c81", &s).unwrap_or_else(|e| panic!("{e}\n{s}"));
        assert_eq!(t.name, "TEST 0012");
        assert_eq!(t.tables.len(), 1, "only M 0.3 has all three");
        let c = t.coeffs(0.0, 0.3);
        assert!(
            (c.cl - 0.3).abs() < 1e-12 && (c.cd - 1.3).abs() < 1e-12 && (c.cm - 2.3).abs() < 1e-12
        );
        let cut = &s[..s.len() - 10];
        let e = AirfoilTable::from_str("t.c81", cut).unwrap_err();
        assert!(e.line > 0 && e.line <= cut.lines().count(), "{e}");
    }
}
