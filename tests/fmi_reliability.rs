//! FMU reliability through the C API: exact state save/restore and serialisation, the strict
//! state machine and input validation (each bad input: fmi2Error, one log line naming the
//! variable, values unchanged, recoverable through fmi2SetFMUstate), many instances in threads.

mod common;

use common::capi::{Abi, Fmu, FORWARD_FLIGHT};
use rotor_airloads::fmi2::exports::*;
use rotor_airloads::fmi2::ffi::*;

const H: f64 = 2e-4;

fn run(f: &Fmu, t0: f64, n: usize) -> Vec<Vec<f64>> {
    (0..n)
        .map(|k| {
            assert_eq!(f.step(t0 + k as f64 * H, H), fmi2OK, "{:?}", f.messages());
            f.all_reals()
        })
        .collect()
}

fn bits(v: &[Vec<f64>]) -> Vec<Vec<u64>> {
    v.iter()
        .map(|r| r.iter().map(|x| x.to_bits()).collect())
        .collect()
}

#[test]
fn restore_and_repeat_is_bitwise_identical() {
    let f = Fmu::new("a");
    f.init(FORWARD_FLIGHT);
    run(&f, 0.0, 50);
    let s = f.get_state();
    let first = run(&f, 50.0 * H, 40);
    assert_eq!(f.set_state(s), fmi2OK);
    let again = run(&f, 50.0 * H, 40);
    assert_eq!(bits(&first), bits(&again));
    f.free_state(s);
}

#[test]
fn serialised_state_continues_bitwise_in_a_new_instance() {
    let a = Fmu::new("a");
    a.init(FORWARD_FLIGHT);
    run(&a, 0.0, 30);
    let s = a.get_state();
    let bytes = a.serialize(s);
    let ref_run = run(&a, 30.0 * H, 40);
    let b = Fmu::new("b");
    let s2 = b.deserialize(&bytes).expect("deserialize");
    assert_eq!(b.set_state(s2), fmi2OK, "{:?}", b.messages());
    // Serialising the restored state gives the same bytes.
    let s3 = b.get_state();
    assert_eq!(b.serialize(s3), bytes);
    let b_run = run(&b, 30.0 * H, 40);
    assert_eq!(bits(&ref_run), bits(&b_run));
    a.free_state(s);
    b.free_state(s2);
    b.free_state(s3);
}

#[test]
fn bad_serialised_bytes_are_refused_with_a_message() {
    let a = Fmu::new("a");
    a.init(FORWARD_FLIGHT);
    let s = a.get_state();
    let good = a.serialize(s);
    let mut cases: Vec<(&str, Vec<u8>, &str)> = vec![
        ("empty", vec![], "too short"),
        (
            "garbage",
            b"not an FMU state at all, just some bytes".to_vec(),
            "magic",
        ),
        ("truncated", good[..good.len() - 9].to_vec(), "truncated"),
    ];
    let mut flipped = good.clone();
    let mid = flipped.len() / 2;
    flipped[mid] ^= 0x40;
    cases.push(("flipped bit", flipped, "checksum"));
    let mut version = good.clone();
    version[8] = 99;
    cases.push(("wrong version", version, "version 99"));
    for (what, b, needle) in cases {
        let f = Fmu::new("b");
        f.init(FORWARD_FLIGHT);
        let before = f.all_reals();
        assert_eq!(f.deserialize(&b).err(), Some(fmi2Error), "{what}");
        let e = f.last_error();
        assert!(
            e.contains("fmi2DeSerializeFMUstate") && e.contains(needle),
            "{what}: {e}"
        );
        assert_eq!(
            f.messages().iter().filter(|m| m.0 >= fmi2Error).count(),
            1,
            "{what}"
        );
        assert_eq!(
            bits(&[before]),
            bits(&[f.all_reals()]),
            "{what}: values changed"
        );
    }
    a.free_state(s);
}

/// Every bad input of issue 6 item 3, through both C APIs (FMI 2.0 and FMI 3.0) from this one
/// list: an Error status, exactly one error line naming the culprit, the values unchanged
/// (read in the Error state), and after restoring the FMU state the run continues bitwise as
/// if the bad call never happened.
#[test]
fn bad_inputs_return_error_leave_values_unchanged_and_are_recoverable() {
    type Case = (&'static str, fn(&Fmu) -> u32, &'static str);
    let cases: Vec<Case> = vec![
        (
            "NaN input",
            |f| f.set("collective", f64::NAN),
            "'collective'",
        ),
        (
            "infinite input",
            |f| f.set("V_inf", f64::INFINITY),
            "'V_inf'",
        ),
        (
            "input above max",
            |f| f.set("V_inf", 500.0),
            "outside its declared range",
        ),
        ("input below min", |f| f.set("Omega", 0.0), "'Omega'"),
        (
            "unknown value reference",
            |f| f.set_reals(&[99_999], &[1.0]),
            "unknown value reference 99999",
        ),
        (
            "wrong type",
            // The VR of the Real 'radius' in an Integer Set (no Integer has that VR).
            |f| f.set_int_on_real("radius"),
            "is not of type",
        ),
        ("output set", |f| f.set("thrust", 1.0), "'thrust'"),
        (
            "fixed parameter after init",
            |f| f.set("radius", 1.0),
            "fixed parameter",
        ),
        (
            "calculated parameter",
            |f| f.set("r[1]", 1.0),
            "calculated parameter",
        ),
        ("NULL array", |f| f.set_null_array(), "NULL array"),
        ("h = 0", |f| f.step(f.time(), 0.0), "communicationStepSize"),
        (
            "h < 0",
            |f| f.step(f.time(), -1e-3),
            "communicationStepSize",
        ),
        (
            "wrong communication point",
            |f| f.step(f.time() + 0.5, 1e-3),
            "does not match",
        ),
        (
            "past the stop time",
            |f| f.step(f.time(), 20.0),
            "stop time",
        ),
        (
            "n_blades other than built in",
            |f| f.set_int("n_blades", 3),
            "n_blades",
        ),
        (
            "enter init twice",
            |f| f.enter(),
            "illegal call in state Step",
        ),
        (
            "directional derivative",
            |f| f.directional_derivative(),
            "not supported",
        ),
    ];
    // FMI 3.0 only: the number of values must be what the references name (arrays).
    let fmi3_cases: Vec<Case> = vec![
        (
            "nValues short of an array",
            |f| {
                let cl = f.table3.by_name("CL").unwrap().vr;
                f.set_reals(&[cl], &[0.0; 39])
            },
            "nValues = 39",
        ),
        (
            "an element's reference inside an array",
            |f| f.set_reals(&[f.vr("collective"), f.vr("CL[1,2]")], &[0.1, 0.0]),
            "unknown value reference",
        ),
        (
            "time set",
            |f| f.set_reals(&[f.table3.time_vr], &[1.0]),
            "independent variable",
        ),
    ];
    // The reference continuation of the clean run (the same bits through either API).
    let clean = Fmu::new("clean");
    clean.init(FORWARD_FLIGHT);
    run(&clean, 0.0, 10);
    let want = run(&clean, 10.0 * H, 10);
    let both = cases.iter().flat_map(|c| Abi::ALL.map(|abi| (abi, c)));
    for (abi, (what, call, needle)) in both.chain(fmi3_cases.iter().map(|c| (Abi::Fmi3, c))) {
        let what = format!("{what} ({abi:?})");
        let f = Fmu::new_abi("t", abi);
        f.init(FORWARD_FLIGHT);
        run(&f, 0.0, 10);
        let s = f.get_state();
        let before = f.all_reals();
        f.clear_log();
        assert_eq!(call(&f), fmi2Error, "{what}: {:?}", f.messages());
        let errors: Vec<_> = f
            .messages()
            .into_iter()
            .filter(|m| m.0 >= fmi2Error)
            .collect();
        assert_eq!(errors.len(), 1, "{what}: {errors:?}");
        assert!(errors[0].1.contains(needle), "{what}: {}", errors[0].1);
        assert_eq!(
            bits(&[before]),
            bits(&[f.all_reals()]),
            "{what}: values changed"
        );
        // In the Error state only debug reads, Reset, SetFMUstate, FreeInstance are allowed.
        assert_eq!(f.step(10.0 * H, H), fmi2Error, "{what}: stepping in Error");
        assert_eq!(f.set_state(s), fmi2OK, "{what}");
        let got = run(&f, 10.0 * H, 10);
        assert_eq!(bits(&want), bits(&got), "{what}: not recoverable bitwise");
        f.free_state(s);
    }
}

#[test]
fn state_machine_refuses_wrong_calls() {
    let f = Fmu::new("sm");
    // DoStep before initialisation.
    assert_eq!(f.step(0.0, 1e-3), fmi2Error);
    assert!(
        f.last_error()
            .contains("illegal call in state Instantiated"),
        "{}",
        f.last_error()
    );
    // Reset returns to Instantiated with the start values.
    assert_eq!(fmi2Reset(f.c), fmi2OK);
    f.init(&[("collective", 0.1)]);
    assert_eq!(f.step(0.0, 1e-3), fmi2OK);
    assert_eq!(fmi2Terminate(f.c), fmi2OK);
    // A call after terminate.
    assert_eq!(f.step(1e-3, 1e-3), fmi2Error);
    assert!(f.last_error().contains("Terminated"));
    assert_eq!(fmi2Reset(f.c), fmi2OK);
    f.clear_log();
    assert_eq!(f.setup(Some(1.0)), fmi2OK);
    assert_eq!(f.enter(), fmi2OK);
    let c = f.get("collective");
    assert_eq!(c, 8f64.to_radians(), "reset restores the start value");
    assert_eq!(f.exit(), fmi2OK);
    // Variable step sizes are accepted and land exactly.
    let mut t = 0.0;
    for h in [1e-4, 2e-2, 3.7e-3, 1e-5] {
        assert_eq!(f.step(t, h), fmi2OK);
        t += h;
    }
    assert_eq!(f.time(), t);
}

#[test]
fn instantiate_refuses_bad_arguments() {
    let uri = common::capi::resource_uri();
    let g = rotor_airloads::fmi2::model_description::guid(
        rotor_airloads::fmi2::variables::Config::built_in(),
    );
    let e = Fmu::with("x", "{00000000-0000-0000-0000-000000000000}", Some(&uri))
        .err()
        .expect("wrong GUID");
    assert!(e.lock().unwrap()[0].1.contains("does not match"));
    let e = Fmu::with("   ", &g, Some(&uri)).err().expect("blank name");
    assert!(e.lock().unwrap()[0].1.contains("instance name"));
    // A missing resource location is only an error when the table is needed.
    let f = Fmu::with("x", &g, None).unwrap_or_else(|_| panic!("instantiate without resources"));
    assert_eq!(f.setup(None), fmi2OK);
    assert_eq!(f.enter(), fmi2OK);
    assert_eq!(f.exit(), fmi2Error);
    assert!(
        f.last_error().contains("fmuResourceLocation"),
        "{}",
        f.last_error()
    );
}

#[test]
fn missing_or_malformed_table_fails_initialisation_with_file_and_line() {
    let dir = std::env::temp_dir().join(format!("ra_res_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("bad.csv"),
        "alpha_deg,CL,CD,CM\n-180,0,0,0\n0,0,0.01,0\n0,0,0.01,0\n180,0,0,0\n",
    )
    .unwrap();
    let uri = url::Url::from_directory_path(&dir).unwrap().to_string();
    let g = rotor_airloads::fmi2::model_description::guid(
        rotor_airloads::fmi2::variables::Config::built_in(),
    );
    for (file, needle) in [
        ("missing.csv", "missing.csv"),
        ("bad.csv", "bad.csv:4:"),
        ("../escape.csv", "relative path"),
    ] {
        let f = Fmu::with("x", &g, Some(&uri)).ok().unwrap();
        assert_eq!(f.setup(None), fmi2OK);
        assert_eq!(f.enter(), fmi2OK);
        let vr = f.table.by_name("airfoil_file").unwrap().vr;
        let cs = std::ffi::CString::new(file).unwrap();
        let p = cs.as_ptr();
        let st = fmi2SetString(f.c, &vr, 1, &p);
        if st == fmi2OK {
            assert_eq!(f.exit(), fmi2Error, "{file}");
        } else {
            assert_eq!(st, fmi2Error);
        }
        assert!(
            f.last_error().contains(needle),
            "{file}: {}",
            f.last_error()
        );
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// 8 instances in parallel threads with different inputs: each equals the same instance run
/// alone, bitwise (no global mutable state).
#[test]
fn eight_instances_in_threads_match_single_runs() {
    let inputs: Vec<f64> = (0..8).map(|i| 0.08 + 0.02 * i as f64).collect();
    let alone: Vec<Vec<Vec<u64>>> = inputs
        .iter()
        .map(|&c| {
            let f = Fmu::new("alone");
            f.init(&[("collective", c), ("V_inf", 40.0)]);
            bits(&run(&f, 0.0, 60))
        })
        .collect();
    let handles: Vec<_> = inputs
        .iter()
        .map(|&c| {
            std::thread::spawn(move || {
                let f = Fmu::new("thread");
                f.init(&[("collective", c), ("V_inf", 40.0)]);
                bits(&run(&f, 0.0, 60))
            })
        })
        .collect();
    for (h, want) in handles.into_iter().zip(&alone) {
        assert_eq!(&h.join().unwrap(), want);
    }
    assert_ne!(alone[0], alone[1]);
}

/// Regression (found by the property tests): a state saved in InitializationMode (no state
/// vector yet), restored after initialisation, then an error and a debug read of an output in
/// the Error state panicked inside the FMU (caught as an internal error). Now a clean read.
#[test]
fn debug_read_after_restoring_an_uninitialised_state() {
    let f = Fmu::new("regr");
    assert_eq!(f.setup(None), fmi2OK);
    assert_eq!(f.enter(), fmi2OK);
    let s = f.get_state();
    assert_eq!(f.exit(), fmi2OK);
    assert_eq!(f.set_state(s), fmi2OK);
    assert_eq!(f.set("thrust", 0.0), fmi2Error);
    f.clear_log();
    let _ = f.get("thrust");
    assert!(
        f.messages().iter().all(|m| !m.1.contains("panic")),
        "{:?}",
        f.messages()
    );
    f.free_state(s);
}

/// Results do not depend on the step: halving `max_azimuth_step` (the default 4° → 2°, with 4°
/// communication steps, so one against two internal steps) changes the
/// revolution-averaged C_T by less than 0.1 %, and communication steps from 0.1 ms to 20 ms give
/// the same answer at common times (the FMU sub-steps; the internal step is the same). Forward
/// flight with retreating-side stall, full stall model.
#[test]
fn results_are_independent_of_the_step() {
    let rev = 2.0 * std::f64::consts::PI / 221.27;
    let mean_ct = |max_step: f64| {
        let f = Fmu::new("steps");
        assert_eq!(f.setup(None), fmi2OK);
        assert_eq!(f.enter(), fmi2OK);
        for (n, v) in FORWARD_FLIGHT {
            assert_eq!(f.set(n, *v), fmi2OK);
        }
        assert_eq!(f.set("max_azimuth_step", max_step), fmi2OK);
        assert_eq!(f.exit(), fmi2OK);
        let n = 90;
        let h = rev / n as f64;
        let mut sum = 0.0;
        for k in 0..6 * n {
            assert_eq!(f.step(k as f64 * h, h), fmi2OK);
            if k >= 4 * n {
                sum += f.get("CT");
            }
        }
        sum / (2 * n) as f64
    };
    let (a, b) = (mean_ct(4f64.to_radians()), mean_ct(2f64.to_radians()));
    println!(
        "revolution-averaged CT: 4 deg steps (the default) {a:.8}, 2 deg steps {b:.8}, change {:.4} %",
        100.0 * (a / b - 1.0)
    );
    assert!((a / b - 1.0).abs() < 1e-3);
    // Communication step independence: 0.1 ms against 20 ms, compared every 20 ms.
    let run_h = |h: f64, t_end: f64| {
        let f = Fmu::new("comm");
        f.init(FORWARD_FLIGHT);
        let n = (t_end / h).round() as usize;
        let every = (0.02 / h).round() as usize;
        let mut out = Vec::new();
        for k in 0..n {
            assert_eq!(f.step(k as f64 * h, h), fmi2OK);
            if (k + 1) % every == 0 {
                out.push((f.get("thrust"), f.get("CL[2,7]")));
            }
        }
        out
    };
    let fine = run_h(1e-4, 0.1);
    let coarse = run_h(0.02, 0.1);
    assert_eq!(fine.len(), coarse.len());
    let mut worst: f64 = 0.0;
    for (x, y) in fine.iter().zip(&coarse) {
        worst = worst.max((x.0 / y.0 - 1.0).abs()).max((x.1 - y.1).abs());
    }
    println!("communication step 0.1 ms vs 20 ms: worst difference {worst:.2e}");
    // 0.1 ms steps integrate on a 1.3° grid, 20 ms steps on the default 4° grid: the difference
    // is the second-order truncation error of the 4° step (1.5e-3 measured in CL and in relative
    // thrust, in stall; with a 2° maximum step it is 3e-4). 5e-3 bounds it.
    assert!(worst < 5e-3, "{worst}");
}

/// Save/restore and serialisation stay bitwise with every optional state in use: hinged flap
/// (flap states in the vector), the multistep history, the convected stall vortex, Pitt–Peters
/// inflow. A state carries its parameters: an instance set up with rigid blades continues as the
/// flapping rotor once given the flapping rotor's state.
#[test]
fn bitwise_state_with_flap_and_other_inflow() {
    let setup = |name: &str, flap: bool| {
        let f = Fmu::new(name);
        assert_eq!(f.setup(Some(10.0)), fmi2OK);
        assert_eq!(f.enter(), fmi2OK);
        let b = f.table.by_name("hinged_flap").unwrap().vr;
        let v: fmi2Boolean = flap as fmi2Boolean;
        assert_eq!(fmi2SetBoolean(f.c, &b, 1, &v), fmi2OK);
        let m = f.table.by_name("inflow_model").unwrap().vr;
        let one = 1;
        assert_eq!(fmi2SetInteger(f.c, &m, 1, &one), fmi2OK);
        for (n, v) in FORWARD_FLIGHT {
            assert_eq!(f.set(n, *v), fmi2OK);
        }
        assert_eq!(f.exit(), fmi2OK, "{:?}", f.messages());
        f
    };
    let a = setup("flap", true);
    run(&a, 0.0, 60);
    assert!(a.get("flap_angle[1]").abs() > 1e-4, "the blades flap");
    let s = a.get_state();
    let bytes = a.serialize(s);
    let first = run(&a, 60.0 * H, 40);
    assert_eq!(a.set_state(s), fmi2OK);
    let again = run(&a, 60.0 * H, 40);
    assert_eq!(bits(&first), bits(&again));
    let b = setup("flap2", true);
    let s2 = b.deserialize(&bytes).expect("deserialize");
    assert_eq!(b.set_state(s2), fmi2OK, "{:?}", b.messages());
    assert_eq!(bits(&first), bits(&run(&b, 60.0 * H, 40)));
    let c = setup("rigid", false);
    let s3 = c.deserialize(&bytes).expect("deserialize");
    assert_eq!(c.set_state(s3), fmi2OK, "{:?}", c.messages());
    assert_eq!(bits(&first), bits(&run(&c, 60.0 * H, 40)));
    a.free_state(s);
    b.free_state(s2);
    c.free_state(s3);
}

/// fmi2GetReal of every Real at once, after a step (the outputs current: the one-pass read)
/// gives the bits of one Get per variable; a list with a reference that is not a Real in it (an
/// Integer's, or one past the last variable) is refused as a whole, with a log line naming the
/// reference, as before the step.
#[test]
fn get_real_of_a_list_reads_each_value_and_refuses_a_bad_reference() {
    use rotor_airloads::fmi2::attributes::VarType;
    let probe = Fmu::new("probe");
    let reals = probe.real_vrs();
    let integer = probe
        .table
        .vars
        .iter()
        .find(|v| v.ty == VarType::Integer)
        .expect("an Integer parameter")
        .vr;
    let past_last = probe.table.vars.len() as u32;
    for (bad, says) in [
        (
            integer,
            format!("value reference {integer} is not of type Real"),
        ),
        (past_last, format!("unknown value reference {past_last}")),
    ] {
        for stepped in [false, true] {
            let f = Fmu::new("a");
            f.init(FORWARD_FLIGHT);
            if stepped {
                run(&f, 0.0, 3);
            }
            let all = f.all_reals();
            for (k, &vr) in reals.iter().enumerate() {
                let mut x = 0.0;
                assert_eq!(fmi2GetReal(f.c, &vr, 1, &mut x), fmi2OK);
                assert_eq!(x.to_bits(), all[k].to_bits(), "value reference {vr}");
            }
            let mut list = reals[reals.len() - 12..].to_vec();
            list.insert(6, bad);
            let mut out = vec![0.0; list.len()];
            f.clear_log();
            let st = fmi2GetReal(f.c, list.as_ptr(), list.len(), out.as_mut_ptr());
            assert_eq!(st, fmi2Error);
            let log = f.messages();
            assert!(
                log.iter()
                    .any(|(s, m)| *s == fmi2Error && m.contains(&says)),
                "stepped {stepped}: {log:?}"
            );
        }
    }
}

/// The live-instance registry guards the FMI 3.0 exports too: a call after fmi3FreeInstance, a
/// second free and an FMI 2.0 instance's handle passed to an FMI 3.0 function are refused with
/// an Error status instead of touching memory.
#[test]
fn fmi3_exports_refuse_freed_and_foreign_instances() {
    use rotor_airloads::fmi3::exports as e3;
    let f2 = Fmu::new("fmi2");
    let f3 = Fmu::new_abi("fmi3", Abi::Fmi3);
    assert_eq!(e3::fmi3Reset(f3.c), fmi2OK);
    assert_eq!(
        e3::fmi3Reset(f2.c),
        fmi2Error,
        "an FMI 2.0 handle is not an FMI 3.0 instance"
    );
    assert_eq!(
        fmi2Reset(f3.c),
        fmi2Error,
        "an FMI 3.0 handle is not an FMI 2.0 instance"
    );
    let c = f3.c;
    e3::fmi3FreeInstance(c);
    assert_eq!(e3::fmi3Reset(c), fmi2Error, "a call after the free");
    e3::fmi3FreeInstance(c); // a second free: ignored
    std::mem::forget(f3); // already freed above
}
