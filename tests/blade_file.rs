//! The blade definition file through the FMU's C API: the NASA rotor as a blade file flies the
//! parameter path bit for bit; each segment's quasi-steady attached C_L is its own station's
//! table; every bad blade file fails at fmi2SetString with a message naming the file, line and
//! column, and leaves the instance as it was; the calculated parameters report the geometry.

use rotor_airloads::airfoil::AirfoilTable;
use rotor_airloads::fmi2::exports::*;
use rotor_airloads::fmi2::ffi::*;
use rotor_airloads::fmi2::model_description::guid;
use rotor_airloads::fmi2::variables::Config;
use std::ffi::CString;
use std::path::Path;

mod common;
use common::capi::Fmu;

/// A fresh directory under the system's temporary folder, removed on drop.
struct TempDir(std::path::PathBuf);

impl TempDir {
    fn new() -> TempDir {
        use std::sync::atomic::{AtomicU32, Ordering};
        static N: AtomicU32 = AtomicU32::new(0);
        let p = std::env::temp_dir().join(format!(
            "rotor_blade_{}_{}",
            std::process::id(),
            N.fetch_add(1, Ordering::Relaxed)
        ));
        std::fs::create_dir_all(&p).unwrap();
        TempDir(p)
    }
    fn path(&self) -> &Path {
        &self.0
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn set_string(f: &Fmu, name: &str, value: &str) -> u32 {
    let vr = f.vr(name);
    let cs = CString::new(value).unwrap();
    fmi2SetString(f.c, &vr, 1, &cs.as_ptr())
}

/// Every Real of the FMU (parameters, calculated parameters, outputs) at each of `steps`
/// communication steps of `h`, after initialising with `values` (and blade_file if given).
fn run(blade: Option<&str>, values: &[(&str, f64)], steps: usize, h: f64) -> Vec<Vec<f64>> {
    let f = Fmu::new("run");
    assert_eq!(f.setup(None), fmi2OK);
    assert_eq!(f.enter(), fmi2OK);
    if let Some(b) = blade {
        assert_eq!(
            set_string(&f, "blade_file", b),
            fmi2OK,
            "{:?}",
            f.messages()
        );
    }
    for (n, v) in values {
        assert_eq!(f.set(n, *v), fmi2OK, "{n}");
    }
    assert_eq!(f.exit(), fmi2OK, "{:?}", f.messages());
    let mut out = vec![f.all_reals()];
    for k in 0..steps {
        assert_eq!(f.step(k as f64 * h, h), fmi2OK, "{:?}", f.messages());
        out.push(f.all_reals());
    }
    out
}

fn bits(v: &[Vec<f64>]) -> Vec<Vec<u64>> {
    v.iter()
        .map(|r| r.iter().map(|x| x.to_bits()).collect())
        .collect()
}

/// The NASA rotor's blade file (resources/blades/nasa_langley.csv) against the scalar
/// parameters, in hover and at the μ = 0.35 test point with the full stall layer (the FMU's
/// defaults), three revolutions in 4° steps: every Real, every step, the same bits.
#[test]
fn nasa_blade_file_equals_the_parameter_path_bit_for_bit() {
    let omega = 221.27;
    let h = 4f64.to_radians() / omega;
    let steps = 3 * 90;
    let hover = [("collective", 8f64.to_radians())];
    let mu035 = [
        ("V_inf", 66.75),
        ("shaft_angle", (-5.70f64).to_radians()),
        ("collective", 9.20f64.to_radians()),
        ("cyclic_cos", 0.30f64.to_radians()),
        ("cyclic_sin", (-6.80f64).to_radians()),
    ];
    for (case, values) in [("hover", &hover[..]), ("mu 0.35", &mu035[..])] {
        let a = run(None, values, steps, h);
        let b = run(Some("blades/nasa_langley.csv"), values, steps, h);
        assert!(
            bits(&a) == bits(&b),
            "{case}: the blade file's run differs from the parameter path"
        );
        // And it is a flying rotor (thrust of the order of the NASA test's C_T 0.0064).
        let f = Fmu::new("ct");
        let ct = f.table.by_name("CT").unwrap().vr as usize;
        let i = f.real_vrs().iter().position(|&v| v as usize == ct).unwrap();
        assert!(a[steps][i] > 0.003, "{case}: C_T {}", a[steps][i]);
    }
}

/// A blade of two very different tables (NACA 0012 inboard, the cambered LS(1)-0417 outboard),
/// quasi-steady attached flow (no unsteady terms, no stall layer, hover at a small collective):
/// each segment's C_L is its own station's table at the segment's α and Mach number, read here
/// with the table's own interpolation (AirfoilTable::coeffs), to round-off.
#[test]
fn each_segment_follows_its_own_stations_table() {
    let dir = TempDir::new();
    let res = Path::new(env!("CARGO_MANIFEST_DIR")).join("resources");
    for t in [
        "naca0012.csv",
        "ls417_osu_re1e6.csv",
        "naca0012_rotor_stall.json",
    ] {
        std::fs::copy(res.join(t), dir.path().join(t)).unwrap();
    }
    std::fs::write(
        dir.path().join("two.csv"),
        "# two tables\nr_R,chord,twist_deg,airfoil,stall_params\n\
         0.2,0.06604,0,naca0012.csv,naca0012_rotor_stall.json\n\
         0.55,0.06604,0,naca0012.csv,naca0012_rotor_stall.json\n\
         0.65,0.06604,0,ls417_osu_re1e6.csv,naca0012_rotor_stall.json\n\
         1.0,0.06604,0,ls417_osu_re1e6.csv,naca0012_rotor_stall.json\n",
    )
    .unwrap();
    let uri = url::Url::from_directory_path(dir.path())
        .unwrap()
        .to_string();
    let f = Fmu::with("two", &guid(Config::built_in()), Some(&uri)).unwrap();
    assert_eq!(f.setup(None), fmi2OK);
    assert_eq!(f.enter(), fmi2OK);
    assert_eq!(
        set_string(&f, "blade_file", "two.csv"),
        fmi2OK,
        "{:?}",
        f.messages()
    );
    for (name, v) in [("unsteady_sections", false), ("dynamic_stall", false)] {
        let vr = f.vr(name);
        assert_eq!(fmi2SetBoolean(f.c, &vr, 1, &(v as i32)), fmi2OK);
    }
    assert_eq!(f.set("collective", 4f64.to_radians()), fmi2OK);
    assert_eq!(f.exit(), fmi2OK, "{:?}", f.messages());
    let table = |n: &str| AirfoilTable::from_file(&dir.path().join(n)).unwrap();
    let (naca, ls) = (table("naca0012.csv"), table("ls417_osu_re1e6.csv"));
    let n_seg = Config::built_in().n_segments;
    let mut seen = [0, 0];
    let mut worst: f64 = 0.0;
    for j in 1..=n_seg {
        let r_r = f.get(&format!("r[{j}]")) / f.get("radius");
        let (alpha, mach, cl) = (
            f.get(&format!("alpha[1,{j}]")),
            f.get(&format!("mach[1,{j}]")),
            f.get(&format!("CL[1,{j}]")),
        );
        // Nearest station: 0.2 and 0.55 are NACA 0012, 0.65 and 1.0 LS(1)-0417 (0.6 is the
        // boundary).
        let own = if r_r <= 0.6 { &naca } else { &ls };
        let other = if r_r <= 0.6 { &ls } else { &naca };
        seen[(r_r > 0.6) as usize] += 1;
        let want = own.coeffs(alpha, mach).cl;
        worst = worst.max((cl - want).abs());
        // Round-off of the common-grid resampling (a few ULP of C_L ≈ 0.5).
        assert!(
            (cl - want).abs() < 1e-12,
            "segment {j}: C_L {cl} vs its table's {want}"
        );
        // The two tables differ by far more here (camber: ΔC_L ≈ 0.4 at the same α).
        assert!(
            (cl - other.coeffs(alpha, mach).cl).abs() > 0.1,
            "segment {j}"
        );
    }
    assert!(seen[0] >= 2 && seen[1] >= 2, "{seen:?}");
    println!("largest |C_L - own table| {worst:e}");
}

/// The blade file's geometry reaches the calculated parameters: chord[j] and twist[j] at the
/// segment centres, interpolated linearly from the stations by hand here.
#[test]
fn calculated_parameters_report_the_blade() {
    let f = Fmu::new("geom");
    assert_eq!(f.setup(None), fmi2OK);
    assert_eq!(f.enter(), fmi2OK);
    assert_eq!(f.set("radius", 8.18), fmi2OK);
    assert_eq!(
        set_string(&f, "blade_file", "blades/uh60a_like.csv"),
        fmi2OK
    );
    assert_eq!(f.set("Omega", 27.0), fmi2OK);
    assert_eq!(f.exit(), fmi2OK, "{:?}", f.messages());
    // (r/R, chord, twist) of the file's stations.
    let st = [
        (0.19, 0.527, 10.5),
        (0.30, 0.527, 8.3),
        (0.47, 0.527, 5.1),
        (0.49, 0.527, 4.7),
        (0.60, 0.527, 2.7),
        (0.75, 0.527, 0.0),
        (0.84, 0.527, -1.5),
        (0.865, 0.527, -1.9),
        (0.929, 0.527, -2.8),
        (1.0, 0.42, -3.0),
    ];
    let n = Config::built_in().n_segments;
    for j in 1..=n {
        let x = 0.19 + (j as f64 - 0.5) * 0.81 / n as f64;
        let r = f.get(&format!("r[{j}]"));
        assert!((r - 8.18 * x).abs() < 1e-12, "r[{j}] {r}");
        let i = (0..st.len() - 1).rfind(|&i| st[i].0 <= x).unwrap();
        let t = (x - st[i].0) / (st[i + 1].0 - st[i].0);
        let chord = st[i].1 + t * (st[i + 1].1 - st[i].1);
        let twist = (st[i].2 + t * (st[i + 1].2 - st[i].2)).to_radians();
        assert!(
            (f.get(&format!("chord[{j}]")) - chord).abs() < 1e-12,
            "chord[{j}]"
        );
        assert!(
            (f.get(&format!("twist[{j}]")) - twist).abs() < 1e-12,
            "twist[{j}]"
        );
    }
    // The last segment lies on the swept tip: 20° aft (0.2114 m over 0.071 R).
    let sweep = f.get(&format!("sweep_angle[{n}]"));
    assert!((sweep - (0.2114f64 / (0.071 * 8.18)).atan()).abs() < 1e-12);
    assert!(
        (sweep.to_degrees() - 20.0).abs() < 0.05,
        "{}",
        sweep.to_degrees()
    );
}

/// Every bad blade file of the contract gives fmi2Error at fmi2SetString with a message naming
/// the file, the line and the column, and the instance keeps its blade_file and every value (an
/// offset too steep only at the radius set so far warns there, naming its line and column, and
/// fails at fmi2ExitInitializationMode).
#[test]
fn bad_blade_files_fail_at_set_string_and_change_nothing() {
    let dir = TempDir::new();
    let res = Path::new(env!("CARGO_MANIFEST_DIR")).join("resources");
    for t in ["naca0012.csv", "naca0012_rotor_stall.json"] {
        std::fs::copy(res.join(t), dir.path().join(t)).unwrap();
    }
    std::fs::write(dir.path().join("broken.csv"), "alpha_deg,CL\n0,zero\n").unwrap();
    let head = "# a comment\nr_R,chord,twist_deg,airfoil,stall_params,sweep_offset\n";
    let row = |r: &str, c: &str, a: &str, s: &str, x: &str| format!("{r},{c},0,{a},{s},{x}\n");
    // A NACA 0012 row with the given radius, chord and sweep offset.
    let naca =
        |r: &str, c: &str, x: &str| row(r, c, "naca0012.csv", "naca0012_rotor_stall.json", x);
    let ok = |r: &str| naca(r, "0.066", "0");
    let good = format!("{head}{}{}", ok("0.2"), ok("1.0"));
    std::fs::write(dir.path().join("good.csv"), &good).unwrap();
    let cases: Vec<(&str, String, &str)> = vec![
        (
            "unsorted",
            format!("{head}{}{}{}", ok("0.5"), ok("0.3"), ok("1.0")),
            "line 4, column 'r_R'",
        ),
        (
            "chord",
            format!("{head}{}{}", ok("0.2"), naca("1.0", "0", "0")),
            "line 4, column 'chord'",
        ),
        (
            "negative",
            format!("{head}{}{}", ok("0.2"), naca("1.0", "-0.1", "0")),
            "line 4, column 'chord'",
        ),
        (
            "beyond tip",
            format!("{head}{}{}", ok("0.2"), ok("1.2")),
            "line 4, column 'r_R'",
        ),
        (
            "root",
            format!("{head}{}{}", ok("0"), ok("1.0")),
            "line 3, column 'r_R'",
        ),
        (
            "short of tip",
            format!("{head}{}{}", ok("0.2"), ok("0.9")),
            "line 4, column 'r_R'",
        ),
        (
            "missing table",
            format!(
                "{head}{}{}",
                ok("0.2"),
                row(
                    "1.0",
                    "0.066",
                    "nowhere.csv",
                    "naca0012_rotor_stall.json",
                    "0"
                )
            ),
            "line 4, column 'airfoil'",
        ),
        (
            "broken table",
            format!(
                "{head}{}{}",
                row(
                    "0.2",
                    "0.066",
                    "broken.csv",
                    "naca0012_rotor_stall.json",
                    "0"
                ),
                ok("1.0")
            ),
            "line 3, column 'airfoil'",
        ),
        (
            "missing stall",
            format!(
                "{head}{}{}",
                ok("0.2"),
                row("1.0", "0.066", "naca0012.csv", "none.json", "0")
            ),
            "line 4, column 'stall_params'",
        ),
        (
            "offset",
            format!(
                "{head}{}{}{}",
                ok("0.2"),
                ok("0.9"),
                naca("1.0", "0.066", "0.5")
            ),
            "line 5, column 'sweep_offset'",
        ),
        (
            // 6 m over 0.1 R: steeper than 45° at every radius up to the largest, 50 m.
            "absurd offset",
            format!(
                "{head}{}{}{}",
                ok("0.2"),
                ok("0.9"),
                naca("1.0", "0.066", "6.0")
            ),
            "line 5, column 'sweep_offset'",
        ),
        (
            "number",
            format!("{head}{}{}", ok("0.2"), naca("1.0", "wide", "0")),
            "line 4, column 'chord'",
        ),
        (
            "unknown column",
            format!("r_R,chord,twist,airfoil,stall_params\n{}", ok("1.0")),
            "line 1, column 'twist'",
        ),
    ];
    let uri = url::Url::from_directory_path(dir.path())
        .unwrap()
        .to_string();
    for (what, text, needle) in cases {
        let name = format!("{}.csv", what.replace(' ', "_"));
        std::fs::write(dir.path().join(&name), text).unwrap();
        let f = Fmu::with(what, &guid(Config::built_in()), Some(&uri)).unwrap();
        assert_eq!(f.setup(None), fmi2OK);
        assert_eq!(f.enter(), fmi2OK);
        assert_eq!(
            set_string(&f, "blade_file", "good.csv"),
            fmi2OK,
            "{:?}",
            f.messages()
        );
        let before = f.all_reals();
        // An offset too steep at the radius set now but not at every radius gets a warning
        // naming its line and column where it is set, and the error at initialisation (the
        // radius may still be raised); one too steep at every radius fails at once.
        let at_init = what == "offset";
        let st = set_string(&f, "blade_file", &name);
        if at_init {
            assert_eq!(st, fmi2Warning, "{what}");
            let w = f.messages().last().cloned().unwrap_or_default();
            assert!(
                w.0 == fmi2Warning && w.1.contains(&name) && w.1.contains(needle),
                "{what}: {w:?}"
            );
            assert_eq!(f.exit(), fmi2Error, "{what}");
        } else {
            assert_eq!(st, fmi2Error, "{what}");
        }
        let e = f.last_error();
        assert!(e.contains(&name) && e.contains(needle), "{what}: {e}");
        if at_init {
            continue;
        }
        // Unchanged: the good blade file is still set, every Real as it was.
        assert_eq!(bits(&[f.all_reals()]), bits(&[before]), "{what}");
        let vr = f.vr("blade_file");
        let mut p: fmi2String = std::ptr::null();
        assert_eq!(fmi2GetString(f.c, &vr, 1, &mut p), fmi2OK);
        let got = unsafe { std::ffi::CStr::from_ptr(p) }.to_string_lossy();
        assert_eq!(got, "good.csv", "{what}");
    }
}
