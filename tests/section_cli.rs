//! The `section` command line as contracted: flags, CSV columns, errors.

use std::process::Command;

fn section(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_section"))
        .args(args)
        .output()
        .expect("run section")
}

fn read_csv(path: &std::path::Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header: Vec<String> = lines
        .next()
        .unwrap()
        .split(',')
        .map(str::to_string)
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    (header, rows)
}

#[test]
fn contracted_columns_and_motion() {
    let dir = std::env::temp_dir().join(format!("section_cli_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("f.csv");
    let o = section(&[
        "--alpha-mean-deg",
        "12",
        "--alpha-amp-deg",
        "9.9",
        "--k",
        "0.098",
        "--mach",
        "0.301",
        "--cycles",
        "3",
        "--steps-per-cycle",
        "360",
        "--stall",
        "off",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (h, rows) = read_csv(&out);
    for c in [
        "t_over_T",
        "tau",
        "alpha_deg",
        "u_ratio",
        "CL",
        "CM",
        "CD",
        "CL_static",
        "CM_static",
    ] {
        assert!(h.iter().any(|x| x == c), "missing column {c}");
    }
    assert_eq!(rows.len(), 3 * 360 + 1);
    let col = |n: &str| h.iter().position(|x| x == n).unwrap();
    let last = rows.last().unwrap();
    assert!((last[col("t_over_T")] - 3.0).abs() < 1e-12);
    // τ at the end of 3 cycles: 3·2π/k.
    assert!((last[col("tau")] - 3.0 * 2.0 * std::f64::consts::PI / 0.098).abs() < 1e-9);
    // α = 12 + 9.9 sin(kτ): a quarter cycle in, α = 21.9°.
    assert!((rows[90][col("alpha_deg")] - 21.9).abs() < 1e-9);
    // CL_static is the shipped table at α and M 0.301 (C81 deck at M 0.3: 1.28 at 13°).
    assert!(rows.iter().all(|r| r[col("u_ratio")] == 1.0));
    std::fs::remove_dir_all(&dir).ok();
}

/// k → 0 in the linear range reproduces the static table (attached flow, NACA 0012 at M 0.3
/// is linear to 10°): within 1 % of the CL range.
#[test]
fn quasi_steady_limit_through_the_cli() {
    let out = std::env::temp_dir().join(format!("section_qs_{}.csv", std::process::id()));
    let o = section(&[
        "--alpha-mean-deg",
        "2",
        "--alpha-amp-deg",
        "6",
        "--k",
        "0.001",
        "--mach",
        "0.3",
        "--cycles",
        "2",
        "--steps-per-cycle",
        "180",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (h, rows) = read_csv(&out);
    let (cl, st) = (
        h.iter().position(|x| x == "CL").unwrap(),
        h.iter().position(|x| x == "CL_static").unwrap(),
    );
    for r in &rows[180..] {
        assert!(
            (r[cl] - r[st]).abs() < 0.01 * 1.76,
            "{} vs {}",
            r[cl],
            r[st]
        );
    }
    std::fs::remove_file(&out).ok();
}

#[test]
fn bad_input_gives_one_line_and_nonzero_exit() {
    let base = [
        "--alpha-mean-deg",
        "10",
        "--alpha-amp-deg",
        "5",
        "--out",
        "/tmp/never_written_section.csv",
    ];
    let cases: Vec<Vec<&str>> = vec![
        vec!["--k", "0.1", "--bogus", "1"],
        vec!["--k", "abc"],
        vec!["--k", "-0.1"],
        vec!["--k", "NaN"],
        vec!["--k", "0.1", "--mach", "1.2"],
        vec!["--k", "0.1", "--u-amp", "1.5"],
        vec!["--k", "0.1", "--states", "40"],
        vec!["--k", "0.1", "--cycles", "0"],
        vec!["--k", "0.1", "--stall", "maybe"],
        vec!["--k", "0.1", "--params", "/nonexistent.json"],
        vec![
            "--k",
            "0.1",
            "--stall",
            "on",
            "--params",
            "/nonexistent.json",
        ],
        vec!["--k", "0.1", "--airfoil", "/nonexistent/table.csv"],
        vec![],
    ];
    for extra in cases {
        let mut args: Vec<&str> = base.to_vec();
        args.extend(extra.iter());
        let o = section(&args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success(), "{args:?} succeeded");
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(err.starts_with("section: "), "{err}");
        assert!(!err.contains("panicked"), "{err}");
    }
}

/// A malformed airfoil table is reported with its file and line.
#[test]
fn malformed_table_names_file_and_line() {
    let p = std::env::temp_dir().join(format!("bad_table_{}.csv", std::process::id()));
    std::fs::write(
        &p,
        "alpha_deg,CL,CD,CM\n-180,0,0,0\n10,1,0,0\n5,1,0,0\n180,0,0,0\n",
    )
    .unwrap();
    let o = section(&[
        "--alpha-mean-deg",
        "10",
        "--alpha-amp-deg",
        "5",
        "--k",
        "0.1",
        "--airfoil",
        p.to_str().unwrap(),
        "--out",
        "/tmp/never_written_section.csv",
    ]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success());
    assert!(err.contains(&format!("{}:4:", p.display())), "{err}");
    std::fs::remove_file(&p).ok();
}
