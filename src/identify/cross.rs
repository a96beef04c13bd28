//! Leave-one-out cross-validation of an identification: for every loop, the same fit on all
//! the other loops, and that set's prediction of the loop left out. The left-out errors, not
//! the in-sample cost, measure how a parameter set carries to loops it was not fitted on.

use super::{combined, Fit, Problem};
use crate::section::StallParams;
use argmin::core::Error;

/// One fold: the loop left out, its errors with the set fitted on every loop (in-sample) and
/// with the set fitted without it (left out), per column (combined per-stroke error), and the
/// fold's parameters and wall time.
#[derive(Debug, Clone)]
pub struct Fold {
    pub label: String,
    pub in_sample: Vec<(String, f64)>,
    pub left_out: Vec<(String, f64)>,
    pub params: StallParams,
    pub seconds: f64,
}

/// An identification to cross-validate: fits a problem, reporting progress.
pub type FitFn<'a> = dyn FnMut(&Problem, &mut dyn FnMut(&str)) -> Result<Fit, Error> + 'a;

/// The folds of `problem` (at least two loops): `fit` is the identification to cross-validate
/// (called on each fold's problem, the loop left out removed), `full` the set fitted on every
/// loop (for the in-sample column).
pub fn cross_validate(
    problem: &Problem,
    full: &StallParams,
    fit: &mut FitFn<'_>,
    progress: &mut dyn FnMut(&str),
) -> Result<Vec<Fold>, Error> {
    let n = problem.cases.len();
    let all = problem.evaluate_cases(full);
    let mut folds = Vec::with_capacity(n);
    for (i, in_sample) in all.iter().enumerate() {
        let label = problem.cases[i].label.clone();
        let mut rest = problem.clone();
        let left = rest.cases.remove(i);
        let timer = std::time::Instant::now();
        let mut rep = |m: &str| progress(&format!("fold {}/{n} (without {label}): {m}", i + 1));
        let f = fit(&rest, &mut rep)?;
        let one = Problem {
            cases: vec![left],
            ..problem.clone()
        };
        let (_, _, errs) = one.evaluate_cases(&f.params).remove(0);
        let seconds = timer.elapsed().as_secs_f64();
        let per_col = |e: &[(String, f64, f64)]| -> Vec<(String, f64)> {
            e.iter()
                .map(|(c, u, d)| (c.clone(), combined(*u, *d)))
                .collect()
        };
        progress(&format!(
            "fold {}/{n}: {label} left out: {} ({seconds:.1} s)",
            i + 1,
            per_col(&errs)
                .iter()
                .map(|(c, v)| format!("{c} {v:.4}"))
                .collect::<Vec<_>>()
                .join(", ")
        ));
        folds.push(Fold {
            label,
            in_sample: per_col(&in_sample.2),
            left_out: per_col(&errs),
            params: f.params,
            seconds,
        });
    }
    Ok(folds)
}

/// The columns of the folds, in the order they first appear.
fn columns(folds: &[Fold]) -> Vec<String> {
    let mut cols: Vec<String> = Vec::new();
    for f in folds {
        for (c, _) in f.in_sample.iter().chain(&f.left_out) {
            if !cols.contains(c) {
                cols.push(c.clone());
            }
        }
    }
    cols
}

/// The cross-validation table (Markdown): per loop and column the in-sample and the left-out
/// error, and their means over the loops that have the column.
pub fn table(folds: &[Fold]) -> String {
    let cols = columns(folds);
    let get = |v: &[(String, f64)], c: &str| v.iter().find(|x| x.0 == c).map(|x| x.1);
    let mut s = String::from("| loop |");
    for c in &cols {
        let u = c.to_ascii_uppercase();
        s += &format!(" {u} in-sample | {u} left out |");
    }
    s += "\n| --- |";
    s += &" --- | --- |".repeat(cols.len());
    s += "\n";
    let cell = |v: Option<f64>| v.map_or(String::from(" |"), |x| format!(" {x:.4} |"));
    for f in folds {
        s += &format!("| {} |", f.label);
        for c in &cols {
            s += &cell(get(&f.in_sample, c));
            s += &cell(get(&f.left_out, c));
        }
        s += "\n";
    }
    s += "| mean |";
    for c in &cols {
        for side in [0, 1] {
            let v: Vec<f64> = folds
                .iter()
                .filter_map(|f| get(if side == 0 { &f.in_sample } else { &f.left_out }, c))
                .collect();
            let m = (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64);
            s += &m.map_or(String::from(" |"), |x| format!(" **{x:.4}** |"));
        }
    }
    s + "\n"
}

/// The folds as CSV: `loop,column,in_sample,left_out`, one row per loop and column.
pub fn csv(folds: &[Fold]) -> String {
    let mut s = String::from("loop,column,in_sample,left_out\n");
    for f in folds {
        for (c, v) in &f.in_sample {
            let l = f
                .left_out
                .iter()
                .find(|x| &x.0 == c)
                .map_or(f64::NAN, |x| x.1);
            s += &format!("{},{c},{v:.6},{l:.6}\n", f.label);
        }
    }
    s
}
