//! Case files of `identify`: the loops of an identification (a whole calibration set in one
//! file), each with its airfoil table, measured columns and motion.

use super::{alpha_span, read_loops, section_for, Case};
use crate::airfoil::AirfoilTable;
use crate::section::oscillating::Motion;
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// One entry of a case file (JSON): a loop and its motion.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CaseSpec {
    #[serde(default)]
    pub label: Option<String>,
    pub airfoil: String,
    pub loops: Vec<String>,
    pub columns: Vec<String>,
    pub alpha_mean_deg: f64,
    pub alpha_amp_deg: f64,
    pub k: f64,
    #[serde(default)]
    pub mach: f64,
    #[serde(default = "quarter")]
    pub pivot: f64,
    #[serde(default = "one")]
    pub weight: f64,
}

fn quarter() -> f64 {
    0.25
}

fn one() -> f64 {
    1.0
}

/// Builds one case, checking the motion and the columns (`what` names the case in messages).
#[allow(clippy::too_many_arguments)]
pub fn make_case(
    what: &str,
    label: String,
    airfoil: &[PathBuf],
    loops: &[PathBuf],
    columns: &[String],
    (a0, a1, k, mach, pivot, weight): (f64, f64, f64, f64, f64, f64),
) -> Result<Case, String> {
    for (n, v) in [
        ("alpha-mean-deg", a0),
        ("alpha-amp-deg", a1),
        ("k", k),
        ("mach", mach),
        ("pivot", pivot),
        ("weight", weight),
    ] {
        if !v.is_finite() {
            return Err(format!("{what}: {n} must be finite"));
        }
    }
    if k <= 0.0 || k > 10.0 {
        return Err(format!("{what}: k must be in (0, 10], got {k}"));
    }
    if !(0.0..0.95).contains(&mach) {
        return Err(format!("{what}: mach must be in [0, 0.95), got {mach}"));
    }
    if weight <= 0.0 {
        return Err(format!("{what}: weight must be > 0, got {weight}"));
    }
    if loops.is_empty() || columns.is_empty() {
        return Err(format!(
            "{what}: needs at least one loop file and one column"
        ));
    }
    let cols: Vec<String> = columns.iter().map(|s| s.to_ascii_lowercase()).collect();
    for col in &cols {
        if !["cl", "cm", "cn", "cd"].contains(&col.as_str()) {
            return Err(format!("{what}: column {col}: expected CL, CM, CN or CD"));
        }
    }
    let refs: Vec<&Path> = airfoil.iter().map(|p| p.as_path()).collect();
    let table = AirfoilTable::from_mach_files(&refs).map_err(|e| e.to_string())?;
    let lrefs: Vec<&Path> = loops.iter().map(|p| p.as_path()).collect();
    let meas = read_loops(&lrefs, &cols)?;
    let (mean, amp) = alpha_span(&meas);
    if (mean - a0).abs() > 0.25 * a1.abs().max(1.0) + 1.0 {
        eprintln!("identify: warning: {what}: the measured alpha spans {mean:.2} +- {amp:.2} deg, the motion says {a0} +- {a1}");
    }
    Ok(Case {
        label,
        section: section_for(table, mach, pivot),
        motion: Motion::pitch(a0.to_radians(), a1.to_radians(), k),
        meas,
        weight,
    })
}

/// Reads a case file: a JSON list of [`CaseSpec`], paths relative to the file; errors name the
/// file and the case.
pub fn read_case_file(path: &Path) -> Result<Vec<Case>, String> {
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| format!("{file}: {e}"))?;
    let specs: Vec<CaseSpec> = serde_json::from_str(&text).map_err(|e| format!("{file}: {e}"))?;
    let dir = path.parent().unwrap_or(Path::new("."));
    let rel = |p: &str| -> PathBuf {
        let q = PathBuf::from(p);
        if q.is_absolute() {
            q
        } else {
            dir.join(q)
        }
    };
    specs
        .into_iter()
        .enumerate()
        .map(|(i, c)| {
            let label = c.label.clone().unwrap_or_else(|| format!("case{}", i + 1));
            let airfoil: Vec<PathBuf> = c.airfoil.split(',').map(rel).collect();
            let loops: Vec<PathBuf> = c.loops.iter().map(|l| rel(l)).collect();
            make_case(
                &format!("{file}: {label}"),
                label,
                &airfoil,
                &loops,
                &c.columns,
                (
                    c.alpha_mean_deg,
                    c.alpha_amp_deg,
                    c.k,
                    c.mach,
                    c.pivot,
                    c.weight,
                ),
            )
        })
        .collect()
}
