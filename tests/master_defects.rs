//! Regressions for the defects other masters found (issue 11): libcosim's init-mode
//! read-then-reset (stale section outputs), fmusim's FMUstate mistake (a segfault in
//! fmi2FreeFMUstate), cofmpy's Set of every start value with fmi2SetReal (value-reference
//! collisions across types), and a bad `airfoil_file`/`stall_params_file` reported only at
//! initialisation (libcosim then aborts the process). Through the C API.

mod common;
use common::capi::{resource_uri, Fmu};
use rotor_airloads::fmi2::exports::*;
use rotor_airloads::fmi2::ffi::*;
use rotor_airloads::fmi2::model_description::guid;
use rotor_airloads::fmi2::variables::{Config, VarType};
use std::ffi::CString;

/// Every per-section Real output (CL, CM, f_normal, …) by name, in table order.
fn section_outputs(f: &Fmu) -> Vec<(String, f64)> {
    f.table
        .vars
        .iter()
        .filter(|v| v.ty == VarType::Real && v.name.contains('[') && v.name.contains(','))
        .map(|v| (v.name.clone(), f.get(&v.name)))
        .collect()
}

/// Item 1: enter init, read outputs, set a variable to the value it already has, exit, read:
/// the section outputs must be those of the initial state, bitwise equal to an instance that
/// never read in initialization mode. Before the fix CL[1,10] in hover was 0.37197 instead of
/// 0.37750 (the last trial of the initial-state solver).
#[test]
fn init_read_then_same_value_set_gives_current_section_outputs() {
    for v_inf in [0.0, 40.0] {
        let fresh = Fmu::new("fresh");
        assert_eq!(fresh.setup(Some(1.0)), fmi2OK);
        assert_eq!(fresh.enter(), fmi2OK);
        assert_eq!(fresh.set("V_inf", v_inf), fmi2OK);
        assert_eq!(fresh.exit(), fmi2OK);
        let want = section_outputs(&fresh);

        let f = Fmu::new("libcosim-like");
        assert_eq!(f.setup(Some(1.0)), fmi2OK);
        assert_eq!(f.enter(), fmi2OK);
        assert_eq!(f.set("V_inf", v_inf), fmi2OK);
        let in_init = section_outputs(&f);
        let coll = f.get("collective");
        assert_eq!(f.set("collective", coll), fmi2OK);
        let s = CString::new("naca0012.csv").unwrap();
        let vr = f.vr("airfoil_file");
        assert_eq!(fmi2SetString(f.c, &vr, 1, &s.as_ptr()), fmi2OK);
        assert_eq!(f.exit(), fmi2OK);
        let got = section_outputs(&f);
        assert_eq!(in_init, want, "V_inf {v_inf}: init-mode read");
        let differ: Vec<_> = got
            .iter()
            .zip(&want)
            .filter(|(a, b)| a.1.to_bits() != b.1.to_bits())
            .map(|(a, b)| format!("{} {} vs {}", a.0, a.1, b.1))
            .collect();
        assert!(
            differ.is_empty(),
            "V_inf {v_inf}: {} stale: {:?}",
            differ.len(),
            &differ[..differ.len().min(5)]
        );
        assert_eq!(f.get("thrust").to_bits(), fresh.get("thrust").to_bits());
    }
}

fn initialised() -> Fmu {
    let f = Fmu::new("states");
    f.init(&[]);
    assert_eq!(f.step(0.0, 1e-3), fmi2OK);
    f
}

/// Item 2: fmusim 0.0.39 passes the state itself where fmi2FreeFMUstate expects a pointer to
/// it. The registry recognises the handle, frees it once, warns; the handle is then unknown.
#[test]
fn free_fmu_state_with_the_handle_instead_of_a_pointer_is_caught() {
    let f = initialised();
    let s = f.get_state();
    f.clear_log();
    assert_eq!(fmi2FreeFMUstate(f.c, s as *mut fmi2FMUstate), fmi2Warning);
    assert!(
        f.messages()
            .iter()
            .any(|m| m.0 == fmi2Warning && m.1.contains("instead of a pointer")),
        "{:?}",
        f.messages()
    );
    // Freed: every later use of the handle is a logged error, not a use-after-free.
    let f2 = initialised();
    let s2 = f2.get_state();
    assert_eq!(f.set_state(s), fmi2Error);
    assert!(
        f.last_error().contains("not issued by this instance"),
        "{}",
        f.last_error()
    );
    f2.free_state(s2);
}

/// Item 2: handles this instance did not issue (another instance's, a pointer to a handle, an
/// arbitrary heap block) get fmi2Error from Set, Free, SerializedSize and Serialize, and the
/// foreign memory is left untouched.
#[test]
fn foreign_fmu_state_handles_are_refused_without_touching_them() {
    let a = initialised();
    let b = initialised();
    let sb = b.get_state();
    let mut cell = sb;
    let pointer_to_handle = &mut cell as *mut fmi2FMUstate as fmi2FMUstate;
    let mut block = Box::new([0xA5u8; 256]);
    let heap = block.as_mut_ptr() as fmi2FMUstate;
    for (what, h) in [
        ("other instance", sb),
        ("pointer to handle", pointer_to_handle),
        ("heap block", heap),
    ] {
        for call in 0..4 {
            let mut n = 0usize;
            let mut buf = vec![0u8; 64];
            let mut hh = h;
            let st = match call {
                0 => fmi2SetFMUstate(a.c, h),
                1 => fmi2SerializedFMUstateSize(a.c, h, &mut n),
                2 => fmi2SerializeFMUstate(a.c, h, buf.as_mut_ptr() as *mut fmi2Byte, buf.len()),
                _ => fmi2FreeFMUstate(a.c, &mut hh),
            };
            assert_eq!(st, fmi2Error, "{what}, call {call}");
            assert!(
                a.last_error().contains("not issued by this instance"),
                "{what}: {}",
                a.last_error()
            );
            assert_eq!(hh, h, "{what}: the importer's cell is left alone");
            // Error state: recover with a state of a's own.
            assert_eq!(fmi2Reset(a.c), fmi2OK);
            a.init(&[]);
        }
    }
    assert!(
        block.iter().all(|&x| x == 0xA5),
        "foreign memory was written"
    );
    assert_eq!(cell, sb);
    // b's state is intact and usable by b.
    assert_eq!(b.set_state(sb), fmi2OK);
    assert!(!b.serialize(sb).is_empty());
    b.free_state(sb);
}

/// Item 2: GetFMUstate with an existing handle overwrites it in place; with a non-NULL value
/// that is not ours it allocates a new handle (warning) instead of writing through it.
#[test]
fn get_fmu_state_overwrites_only_its_own_handles() {
    let f = initialised();
    let mut s = f.get_state();
    let before = s;
    assert_eq!(f.step(1e-3, 1e-3), fmi2OK);
    assert_eq!(fmi2GetFMUstate(f.c, &mut s), fmi2OK);
    assert_eq!(s, before, "own handle reused in place");
    let mut block = Box::new([0x5Au8; 64]);
    let mut foreign = block.as_mut_ptr() as fmi2FMUstate;
    assert_eq!(fmi2GetFMUstate(f.c, &mut foreign), fmi2OK);
    assert_ne!(foreign, block.as_mut_ptr() as fmi2FMUstate);
    assert!(block.iter().all(|&x| x == 0x5A));
    assert_eq!(f.set_state(foreign), fmi2OK);
    f.free_state(foreign);
    f.free_state(s);
}

/// Item 3: value references are unique across types, so cofmpy's fmi2SetReal of the Integer
/// `inflow_model` is an error naming the variable, and no Real variable changes.
#[test]
fn set_real_on_an_integer_value_reference_is_an_error() {
    let f = Fmu::new("vr");
    assert_eq!(f.setup(None), fmi2OK);
    assert_eq!(f.enter(), fmi2OK);
    let before = f.all_reals();
    for name in [
        "inflow_model",
        "inflow_states",
        "hinged_flap",
        "airfoil_file",
    ] {
        let vr = f.vr(name);
        let v = 0.0;
        assert_eq!(fmi2SetReal(f.c, &vr, 1, &v), fmi2Error, "{name}");
        let e = f.last_error();
        assert!(
            e.contains("is not of type Real") && e.contains(name),
            "{name}: {e}"
        );
        assert_eq!(fmi2Reset(f.c), fmi2OK);
        assert_eq!(f.setup(None), fmi2OK);
        assert_eq!(f.enter(), fmi2OK);
    }
    assert_eq!(
        f.all_reals()
            .iter()
            .map(|x| x.to_bits())
            .collect::<Vec<_>>(),
        before.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
    );
}

/// A resources folder with the shipped files plus broken ones.
fn broken_resources() -> (tempdir::Dir, String) {
    let d = tempdir::Dir::new();
    let src = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("resources");
    for e in std::fs::read_dir(&src).unwrap() {
        let e = e.unwrap();
        if e.path().is_file() {
            std::fs::copy(e.path(), d.path.join(e.file_name())).unwrap();
        }
    }
    std::fs::write(
        d.path.join("broken.csv"),
        "alpha_deg,CL,CD,CM\n0,0.1,0.01,0\nten,1,0.02,0\n",
    )
    .unwrap();
    std::fs::write(d.path.join("broken.json"), "{ \"r0\": 0.1, ").unwrap();
    let uri = url::Url::from_directory_path(&d.path).unwrap().to_string();
    (d, uri)
}

mod tempdir {
    pub struct Dir {
        pub path: std::path::PathBuf,
    }
    impl Dir {
        pub fn new() -> Dir {
            use std::sync::atomic::{AtomicU32, Ordering};
            static N: AtomicU32 = AtomicU32::new(0);
            let path = std::env::temp_dir().join(format!(
                "rotor-airloads-res-{}-{}",
                std::process::id(),
                N.fetch_add(1, Ordering::Relaxed)
            ));
            std::fs::create_dir_all(&path).unwrap();
            Dir { path }
        }
    }
    impl Drop for Dir {
        fn drop(&mut self) {
            let _ = std::fs::remove_dir_all(&self.path);
        }
    }
}

/// Item 5: a missing, malformed or escaping airfoil or stall file fails at the fmi2SetString
/// that names it, with the reason; a good file is accepted and the instance initialises.
#[test]
fn bad_resource_files_fail_at_set_string() {
    let (_dir, uri) = broken_resources();
    let g = guid(Config::built_in());
    for (var, file, why) in [
        ("airfoil_file", "missing.csv", "missing.csv"),
        ("airfoil_file", "broken.csv", "broken.csv:3"),
        (
            "airfoil_file",
            "../naca0012.csv",
            "inside the resources folder",
        ),
        ("stall_params_file", "missing.json", "missing.json"),
        ("stall_params_file", "broken.json", "line 1"),
        ("stall_params_file", "naca0012.csv", "stall parameters"),
    ] {
        let f = Fmu::with("files", &g, Some(&uri)).unwrap();
        assert_eq!(f.setup(None), fmi2OK);
        let vr = f.vr(var);
        let s = CString::new(file).unwrap();
        assert_eq!(
            fmi2SetString(f.c, &vr, 1, &s.as_ptr()),
            fmi2Error,
            "{var} = {file}"
        );
        let e = f.last_error();
        assert!(
            e.contains("fmi2SetString") && e.contains(var) && e.contains(why),
            "{var} = {file}: {e}"
        );
    }
    for (var, file) in [
        ("airfoil_file", "naca0012.csv"),
        ("stall_params_file", "naca0012_rotor_stall.json"),
        ("stall_params_file", "naca0012_stall.json"),
    ] {
        let f = Fmu::with("files", &g, Some(&uri)).unwrap();
        assert_eq!(f.setup(None), fmi2OK);
        assert_eq!(f.enter(), fmi2OK);
        let vr = f.vr(var);
        let s = CString::new(file).unwrap();
        assert_eq!(
            fmi2SetString(f.c, &vr, 1, &s.as_ptr()),
            fmi2OK,
            "{:?}",
            f.messages()
        );
        assert_eq!(f.exit(), fmi2OK, "{:?}", f.messages());
        assert!(f.get("thrust") > 0.0);
    }
    // The default file is still checked at initialisation: a resources folder without it.
    let empty = tempdir::Dir::new();
    let uri = url::Url::from_directory_path(&empty.path)
        .unwrap()
        .to_string();
    let f = Fmu::with("nofile", &g, Some(&uri)).unwrap();
    assert_eq!(f.setup(None), fmi2OK);
    assert_eq!(f.enter(), fmi2OK);
    assert_eq!(f.exit(), fmi2Error);
    assert!(
        f.last_error().contains("naca0012.csv"),
        "{}",
        f.last_error()
    );
    let _ = resource_uri();
}
