//! Measured loops and the per-stroke error of a model loop against them.

use crate::section::oscillating::Row;
use std::path::Path;

/// Measured loops: per column, α (rad) and the coefficient, in loop order.
#[derive(Debug, Clone)]
pub struct MeasuredLoop {
    /// (column name lower-case, α, values)
    pub columns: Vec<(String, Vec<f64>, Vec<f64>)>,
}

/// Reads one or more loop files (`#` comments, a header with `alpha_deg` and coefficient
/// columns, one point per line in loop order; a blank cell = not measured at that point) and
/// collects each wanted column from the first file that has it. Errors name file and line.
pub fn read_loops(paths: &[&Path], want: &[String]) -> Result<MeasuredLoop, String> {
    let mut out: Vec<(String, Vec<f64>, Vec<f64>)> = Vec::new();
    for path in paths {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| format!("{file}: {e}"))?;
        let mut header: Option<Vec<String>> = None;
        let mut ia = 0;
        let mut mine: Vec<(usize, String, Vec<f64>, Vec<f64>)> = Vec::new();
        for (k, raw) in text.lines().enumerate() {
            let line = raw.trim();
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            let cells: Vec<&str> = line.split(',').map(str::trim).collect();
            match &header {
                None => {
                    let h: Vec<String> = cells.iter().map(|c| c.to_ascii_lowercase()).collect();
                    ia = h
                        .iter()
                        .position(|c| c == "alpha_deg")
                        .ok_or_else(|| format!("{file}:{}: no 'alpha_deg' column", k + 1))?;
                    for w in want {
                        let w = w.to_ascii_lowercase();
                        if out.iter().any(|c| c.0 == w) {
                            continue;
                        }
                        if let Some(i) = h.iter().position(|c| *c == w) {
                            mine.push((i, w, Vec::new(), Vec::new()));
                        }
                    }
                    header = Some(h);
                }
                Some(h) => {
                    if cells.len() != h.len() {
                        return Err(format!(
                            "{file}:{}: {} cells where the header has {}",
                            k + 1,
                            cells.len(),
                            h.len()
                        ));
                    }
                    let num = |s: &str| -> Result<f64, String> {
                        s.parse::<f64>()
                            .ok()
                            .filter(|v| v.is_finite())
                            .ok_or_else(|| {
                                format!("{file}:{}: '{s}' is not a finite number", k + 1)
                            })
                    };
                    let a = num(cells[ia])?.to_radians();
                    for (i, _, al, v) in mine.iter_mut() {
                        if !cells[*i].is_empty() {
                            al.push(a);
                            v.push(num(cells[*i])?);
                        }
                    }
                }
            }
        }
        for (_, w, al, v) in mine {
            if al.len() < 8 {
                return Err(format!(
                    "{file}: column '{w}' has too few points ({}; at least 8)",
                    al.len()
                ));
            }
            out.push((w, al, v));
        }
    }
    for w in want {
        if !out.iter().any(|c| c.0 == w.to_ascii_lowercase()) {
            return Err(format!("no loop file has the column '{w}'"));
        }
    }
    // Keep the order of `want`.
    out.sort_by_key(|c| want.iter().position(|w| w.to_ascii_lowercase() == c.0));
    Ok(MeasuredLoop { columns: out })
}

/// The coefficient a column names, from a model row: cl, cm, cd, or cn = CL cos α + CD sin α.
pub fn model_value(r: &Row, col: &str) -> f64 {
    match col {
        "cm" => r.cm,
        "cd" => r.cd,
        "cn" => r.cl * r.alpha.cos() + r.cd * r.alpha.sin(),
        _ => r.cl,
    }
}

/// Per-stroke error of one column: (upstroke, downstroke) RMS, each divided by the measured
/// range. A measured point's stroke is the sign of α's change between its neighbours; the model
/// branch of the same stroke over its last cycle is interpolated at the point's α.
pub fn stroke_errors(
    rows: &[Row],
    steps_per_cycle: usize,
    meas: &MeasuredLoop,
    col: &str,
) -> (f64, f64) {
    let last = &rows[rows.len() - 1 - steps_per_cycle..];
    let mut up: Vec<(f64, f64)> = Vec::new();
    let mut down: Vec<(f64, f64)> = Vec::new();
    for w in last.windows(2) {
        let p = (w[1].alpha, model_value(&w[1], col));
        if w[1].alpha >= w[0].alpha {
            up.push(p);
        } else {
            down.push(p);
        }
    }
    up.sort_by(|a, b| a.0.total_cmp(&b.0));
    down.sort_by(|a, b| a.0.total_cmp(&b.0));
    let interp = |br: &[(f64, f64)], a: f64| -> f64 {
        if br.is_empty() {
            return f64::NAN;
        }
        if a <= br[0].0 {
            return br[0].1;
        }
        if a >= br[br.len() - 1].0 {
            return br[br.len() - 1].1;
        }
        let i = br.partition_point(|p| p.0 < a);
        let (x0, y0) = br[i - 1];
        let (x1, y1) = br[i];
        if x1 > x0 {
            y0 + (a - x0) / (x1 - x0) * (y1 - y0)
        } else {
            y0
        }
    };
    let (_, alpha, values) = meas.columns.iter().find(|c| c.0 == col).expect("column");
    let (lo, hi) = values
        .iter()
        .fold((f64::MAX, f64::MIN), |a, &v| (a.0.min(v), a.1.max(v)));
    let range = (hi - lo).max(1e-12);
    let n = alpha.len();
    let (mut su, mut nu, mut sd, mut nd) = (0.0, 0, 0.0, 0);
    for i in 0..n {
        let prev = alpha[if i == 0 { 0 } else { i - 1 }];
        let next = alpha[if i + 1 == n { n - 1 } else { i + 1 }];
        let a = alpha[i];
        let rising = next - prev >= 0.0;
        let m = if rising {
            interp(&up, a)
        } else {
            interp(&down, a)
        };
        let e = (m - values[i]) / range;
        if rising {
            su += e * e;
            nu += 1;
        } else {
            sd += e * e;
            nd += 1;
        }
    }
    (
        (su / nu.max(1) as f64).sqrt(),
        (sd / nd.max(1) as f64).sqrt(),
    )
}
