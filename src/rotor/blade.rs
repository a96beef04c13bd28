//! The blade definition file (a contract): CSV, `#` comment lines, a header, one row per station
//! from root to tip. Columns `r_R` (r/R), `chord` (m), `twist_deg` (built-in twist, nose-up),
//! `airfoil` and `stall_params` (file names), optionally `sweep_offset` (m, quarter chord aft of
//! the pitch axis) and `droop_offset` (m, down). Columns may come in any order; unknown columns
//! are refused (a misspelt optional column would otherwise be silently zero).
//!
//! The blade file wins over the scalar geometry parameters `chord`, `twist` and `root_cutout`
//! (the aerodynamic blade runs from the first station to the tip); `radius` scales r/R.

use serde::{Deserialize, Serialize};

/// The column names of the contract.
pub const BLADE_COLUMNS: [&str; 7] = [
    "r_R",
    "chord",
    "twist_deg",
    "airfoil",
    "stall_params",
    "sweep_offset",
    "droop_offset",
];

/// The largest local slope |dx/dr| of a sweep or droop offset the kinematics accept: 1, a 45°
/// sweep (beyond it the independence principle's cos Λ and the normal-plane angle are far from
/// any swept tip built, and the offset no longer a small perturbation of the straight blade).
pub const MAX_OFFSET_SLOPE: f64 = 1.0;

/// One station of a blade file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BladeStation {
    pub r_r: f64,
    /// Chord (m).
    pub chord: f64,
    /// Built-in twist (deg, nose-up).
    pub twist_deg: f64,
    /// Index into [`BladeDefinition::airfoils`] and [`BladeDefinition::stall_sets`].
    pub airfoil: usize,
    pub stall_params: usize,
    /// Quarter chord aft of the pitch axis (m), and below it (m).
    pub sweep_offset: f64,
    pub droop_offset: f64,
}

/// A parsed blade file: its stations and the distinct tables they name (first appearance order).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BladeDefinition {
    /// The file name the messages name.
    pub name: String,
    pub stations: Vec<BladeStation>,
    pub airfoils: Vec<String>,
    pub stall_sets: Vec<String>,
    /// The file line of each station (for messages about the geometry built from them).
    #[serde(default)]
    pub lines: Vec<usize>,
}

/// How the segments divide the blade from the root to the tip.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum SegmentSpacing {
    /// Equal widths (the default).
    #[default]
    Uniform,
    /// Equal annulus areas: edges at r̄_i² = r̄_0² + i/K (1 − r̄_0²).
    EqualArea,
    /// Cosine toward the tip: edges at r̄_0 + (1 − r̄_0) sin(π i / 2K).
    Cosine,
}

impl SegmentSpacing {
    /// From the FMU's integer (0 uniform, 1 equal annulus area, 2 cosine).
    pub fn from_index(i: i32) -> Option<Self> {
        match i {
            0 => Some(Self::Uniform),
            1 => Some(Self::EqualArea),
            2 => Some(Self::Cosine),
            _ => None,
        }
    }
}

fn parse_number(file: &str, line: usize, col: &str, cell: &str) -> Result<f64, String> {
    let x: f64 = cell.trim().parse().map_err(|_| {
        format!(
            "{file}: line {line}, column '{col}': '{}' is not a number",
            cell.trim()
        )
    })?;
    if !x.is_finite() {
        return Err(format!(
            "{file}: line {line}, column '{col}': {x} is not finite"
        ));
    }
    Ok(x)
}

fn intern(names: &mut Vec<String>, name: &str) -> usize {
    match names.iter().position(|n| n == name) {
        Some(i) => i,
        None => {
            names.push(name.to_string());
            names.len() - 1
        }
    }
}

impl BladeDefinition {
    /// Parses the text of blade file `name`. Every error names the file, the line (counted from
    /// 1) and the column.
    pub fn parse(name: &str, text: &str) -> Result<BladeDefinition, String> {
        let mut lines = text
            .lines()
            .enumerate()
            .map(|(i, l)| (i + 1, l.trim()))
            .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
        let (hline, header) = lines.next().ok_or_else(|| {
            format!(
                "{name}: no header line (columns {})",
                BLADE_COLUMNS.join(", ")
            )
        })?;
        let cols: Vec<&str> = header.split(',').map(str::trim).collect();
        for c in &cols {
            if !BLADE_COLUMNS.contains(c) {
                return Err(format!(
                    "{name}: line {hline}, column '{c}': unknown column (known: {})",
                    BLADE_COLUMNS.join(", ")
                ));
            }
            if cols.iter().filter(|d| *d == c).count() > 1 {
                return Err(format!("{name}: line {hline}, column '{c}': given twice"));
            }
        }
        let at = |c: &str| cols.iter().position(|d| *d == c);
        for c in &BLADE_COLUMNS[..5] {
            if at(c).is_none() {
                return Err(format!(
                    "{name}: line {hline}, column '{c}': missing from the header"
                ));
            }
        }
        let mut b = BladeDefinition {
            name: name.to_string(),
            stations: Vec::new(),
            airfoils: Vec::new(),
            stall_sets: Vec::new(),
            lines: Vec::new(),
        };
        let mut rows: Vec<(usize, BladeStation)> = Vec::new();
        for (n, l) in lines {
            let cells: Vec<&str> = l.split(',').map(str::trim).collect();
            if cells.len() != cols.len() {
                return Err(format!(
                    "{name}: line {n}: {} cells for the {} columns of the header",
                    cells.len(),
                    cols.len()
                ));
            }
            let num = |c: &str| match at(c) {
                Some(i) => parse_number(name, n, c, cells[i]),
                None => Ok(0.0),
            };
            let text_cell = |c: &str| -> Result<String, String> {
                let s = cells[at(c).unwrap_or(0)];
                if s.is_empty() {
                    return Err(format!("{name}: line {n}, column '{c}': empty file name"));
                }
                Ok(s.to_string())
            };
            let st = BladeStation {
                r_r: num("r_R")?,
                chord: num("chord")?,
                twist_deg: num("twist_deg")?,
                airfoil: intern(&mut b.airfoils, &text_cell("airfoil")?),
                stall_params: intern(&mut b.stall_sets, &text_cell("stall_params")?),
                sweep_offset: num("sweep_offset")?,
                droop_offset: num("droop_offset")?,
            };
            if st.chord <= 0.0 {
                return Err(format!(
                    "{name}: line {n}, column 'chord': {} m is not positive",
                    st.chord
                ));
            }
            if !(st.r_r > 0.0 && st.r_r <= 1.0) {
                return Err(format!(
                    "{name}: line {n}, column 'r_R': {} is outside the blade (0, 1]",
                    st.r_r
                ));
            }
            if let Some((pn, p)) = rows.last() {
                if st.r_r <= p.r_r {
                    return Err(format!(
                        "{name}: line {n}, column 'r_R': {} does not follow {} of line {pn} (stations must be sorted from root to tip, without repeats)",
                        st.r_r, p.r_r
                    ));
                }
            }
            rows.push((n, st));
        }
        if rows.len() < 2 {
            return Err(format!(
                "{name}: {} station(s): a blade needs at least a root and a tip station",
                rows.len()
            ));
        }
        let (tn, tip) = rows.last().map(|(n, s)| (*n, s.r_r)).unwrap_or_default();
        if tip != 1.0 {
            return Err(format!(
                "{name}: line {tn}, column 'r_R': the last station is {tip}, not the tip r/R = 1"
            ));
        }
        b.stations = rows.iter().map(|(_, s)| s.clone()).collect();
        b.lines = rows.iter().map(|(n, _)| *n).collect();
        Ok(b)
    }

    /// The steepest offset of the blade, as the least rotor radius (m) at which its slope
    /// |Δx| / (R Δ(r/R)) stays within [`MAX_OFFSET_SLOPE`] (the offsets are in metres, the
    /// stations in r/R): `Some((radius, i, column, Δx))` for the interval from station i − 1 to
    /// station i, None for a blade without offsets. The message of a blade that is too steep at
    /// radius R names `lines[i]` and the column.
    pub fn least_radius(&self) -> Option<(f64, usize, &'static str, f64)> {
        let st = &self.stations;
        let mut worst: Option<(f64, usize, &'static str, f64)> = None;
        for i in 1..st.len() {
            let span = st[i].r_r - st[i - 1].r_r;
            for (col, d) in [
                ("sweep_offset", st[i].sweep_offset - st[i - 1].sweep_offset),
                ("droop_offset", st[i].droop_offset - st[i - 1].droop_offset),
            ] {
                let radius = d.abs() / span / MAX_OFFSET_SLOPE;
                if d != 0.0 && worst.map_or(true, |w| radius > w.0) {
                    worst = Some((radius, i, col, d));
                }
            }
        }
        worst
    }
}
