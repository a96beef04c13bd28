//! A master that breaks the rules of FMI 2.0 must not crash the host: a second
//! fmi2FreeInstance, any call on a freed instance, a pointer this FMU never returned, overlapping
//! calls from two threads, a step that would take hours, a start time where the time cannot
//! advance. Each returns fmi2Error (with a log line where the instance's logger is still known);
//! in this process a double free or a use after free would abort the test binary.

#![allow(non_upper_case_globals)]

mod common;
use common::capi::{Fmu, FORWARD_FLIGHT};
use rotor_airloads::fmi2::exports::*;
use rotor_airloads::fmi2::ffi::*;
use rotor_airloads::fmi2::instance::{MAX_INTERNAL_STEPS, MAX_TIME};
use std::ffi::c_void;

/// Every export that takes a component, called on `c`: the statuses of those that return one.
fn call_everything(c: fmi2Component) -> Vec<(&'static str, fmi2Status)> {
    let vr = 0u32;
    let mut x = 0.0f64;
    let mut i = 0i32;
    let mut s: fmi2String = std::ptr::null();
    let mut st: fmi2FMUstate = std::ptr::null_mut();
    let mut n = 0usize;
    let mut status = 0u32;
    let bytes = [0 as fmi2Byte; 8];
    let mut out = [0 as fmi2Byte; 8];
    vec![
        (
            "fmi2SetDebugLogging",
            fmi2SetDebugLogging(c, 1, 0, std::ptr::null()),
        ),
        (
            "fmi2SetupExperiment",
            fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
        ),
        (
            "fmi2EnterInitializationMode",
            fmi2EnterInitializationMode(c),
        ),
        ("fmi2ExitInitializationMode", fmi2ExitInitializationMode(c)),
        ("fmi2Terminate", fmi2Terminate(c)),
        ("fmi2Reset", fmi2Reset(c)),
        ("fmi2GetReal", fmi2GetReal(c, &vr, 1, &mut x)),
        ("fmi2GetInteger", fmi2GetInteger(c, &vr, 1, &mut i)),
        ("fmi2GetBoolean", fmi2GetBoolean(c, &vr, 1, &mut i)),
        ("fmi2GetString", fmi2GetString(c, &vr, 1, &mut s)),
        ("fmi2SetReal", fmi2SetReal(c, &vr, 1, &x)),
        ("fmi2SetInteger", fmi2SetInteger(c, &vr, 1, &i)),
        ("fmi2SetBoolean", fmi2SetBoolean(c, &vr, 1, &i)),
        ("fmi2SetString", fmi2SetString(c, &vr, 1, &s)),
        ("fmi2GetFMUstate", fmi2GetFMUstate(c, &mut st)),
        ("fmi2SetFMUstate", fmi2SetFMUstate(c, st)),
        ("fmi2FreeFMUstate", fmi2FreeFMUstate(c, &mut st)),
        (
            "fmi2SerializedFMUstateSize",
            fmi2SerializedFMUstateSize(c, st, &mut n),
        ),
        (
            "fmi2SerializeFMUstate",
            fmi2SerializeFMUstate(c, st, out.as_mut_ptr(), 8),
        ),
        (
            "fmi2DeSerializeFMUstate",
            fmi2DeSerializeFMUstate(c, bytes.as_ptr(), 8, &mut st),
        ),
        (
            "fmi2GetDirectionalDerivative",
            fmi2GetDirectionalDerivative(c, &vr, 1, &vr, 1, &x, &mut x),
        ),
        (
            "fmi2SetRealInputDerivatives",
            fmi2SetRealInputDerivatives(c, &vr, 1, &i, &x),
        ),
        (
            "fmi2GetRealOutputDerivatives",
            fmi2GetRealOutputDerivatives(c, &vr, 1, &i, &mut x),
        ),
        ("fmi2DoStep", fmi2DoStep(c, 0.0, 1e-3, 1)),
        ("fmi2CancelStep", fmi2CancelStep(c)),
        (
            "fmi2GetStatus",
            fmi2GetStatus(c, fmi2DoStepStatus, &mut status),
        ),
        (
            "fmi2GetRealStatus",
            fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut x),
        ),
        ("fmi2GetIntegerStatus", fmi2GetIntegerStatus(c, 0, &mut i)),
        (
            "fmi2GetBooleanStatus",
            fmi2GetBooleanStatus(c, fmi2Terminated, &mut i),
        ),
        ("fmi2GetStringStatus", fmi2GetStringStatus(c, 0, &mut s)),
    ]
}

/// A freed instance: every call returns fmi2Error, a second (and third) fmi2FreeInstance is
/// ignored, and another live instance is unaffected. Without the registry the second free
/// aborted the process (double free) and fmi2DoStep panicked across the boundary.
#[test]
fn calls_on_a_freed_instance_and_a_double_free_are_refused() {
    let other = Fmu::new("other");
    other.init(FORWARD_FLIGHT);
    let f = Fmu::new("victim");
    f.init(FORWARD_FLIGHT);
    assert_eq!(f.step(0.0, 1e-3), fmi2OK);
    let c = f.c;
    fmi2FreeInstance(c);
    fmi2FreeInstance(c);
    for (name, st) in call_everything(c) {
        assert_eq!(st, fmi2Error, "{name} on a freed instance");
    }
    fmi2FreeInstance(c);
    // The other instance steps on as if nothing had happened.
    assert_eq!(other.step(0.0, 1e-3), fmi2OK);
    assert!(other.get("thrust").is_finite());
    // `f`'s Drop frees `c` once more: ignored.
}

/// Pointers this FMU never returned — NULL, the address of a local, of a heap block, of an
/// FMU state, an odd small number — are refused without being read or written.
#[test]
fn foreign_component_pointers_are_refused_without_being_dereferenced() {
    let f = Fmu::new("live");
    f.init(FORWARD_FLIGHT);
    let state = f.get_state();
    let mut local = [0u8; 4096];
    let heap = vec![0xA5u8; 4096];
    let live = f.c as usize;
    for (what, p) in [
        ("NULL", std::ptr::null_mut()),
        ("a local", local.as_mut_ptr() as *mut c_void),
        ("a heap block", heap.as_ptr() as *mut c_void),
        ("an FMU state", state),
        ("a live handle + 1", (live + 1) as *mut c_void),
        ("a small number", 8 as *mut c_void),
    ] {
        for (name, st) in call_everything(p) {
            assert_eq!(st, fmi2Error, "{name} on {what}");
        }
        fmi2FreeInstance(p);
    }
    assert!(local.iter().all(|&b| b == 0) && heap.iter().all(|&b| b == 0xA5));
    // The live instance is untouched by all of it.
    assert_eq!(f.step(0.0, 1e-3), fmi2OK);
    f.free_state(state);
}

/// Two threads calling into one instance at once (forbidden by FMI 2.0 §2.1.5): each call
/// either runs alone or is refused with fmi2Error without touching the instance (so a refused
/// step leaves the time where it was and the instance out of the Error state); no read sees a
/// half-done step, and the instance stays usable.
#[test]
fn a_call_that_overlaps_another_on_the_same_instance_is_refused() {
    let f = Fmu::new("shared");
    f.init(FORWARD_FLIGHT);
    let c = f.c as usize;
    let busy = std::thread::spawn(move || {
        let c = c as fmi2Component;
        let (mut ok, mut refused) = (0, 0);
        for _ in 0..200 {
            let mut t = f64::NAN;
            if fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut t) != fmi2OK {
                continue;
            }
            match fmi2DoStep(c, t, 2e-2, 1) {
                fmi2OK => ok += 1,
                fmi2Error => refused += 1,
                s => panic!("status {s}"),
            }
        }
        (ok, refused)
    });
    let mut x = 0.0;
    let vr = f.vr("thrust");
    for _ in 0..20_000 {
        match fmi2GetReal(f.c, &vr, 1, &mut x) {
            fmi2OK => assert!(x.is_finite()),
            fmi2Error => {}
            s => panic!("status {s}"),
        }
    }
    let (stepped, refused) = busy.join().unwrap();
    assert!(stepped > 0, "the stepping thread made no step");
    // Every step that ran was accepted: a refusal never left the instance in the Error state
    // (a step after one would fail with "illegal call in state Error" and so would the rest).
    let t = f.time();
    assert!(
        (t - stepped as f64 * 2e-2).abs() < 1e-9,
        "t {t}, {stepped} steps, {refused} refused"
    );
    assert_eq!(f.step(t, 1e-3), fmi2OK, "{}", f.last_error());
}

/// A communication step that would need more than MAX_INTERNAL_STEPS internal steps is refused
/// at once with the estimate and the largest step that is accepted (before: fmi2DoStep of 10⁶ s
/// ran for hours); the instance recovers with fmi2SetFMUstate and takes a step of the size the
/// message names.
#[test]
fn a_step_of_hours_of_computing_is_refused_up_front() {
    let f = Fmu::new("long");
    // No stop time: nothing else limits the step.
    assert_eq!(f.setup(None), fmi2OK);
    assert_eq!(f.enter(), fmi2OK);
    for (n, v) in FORWARD_FLIGHT {
        assert_eq!(f.set(n, *v), fmi2OK);
    }
    assert_eq!(f.exit(), fmi2OK);
    let good = f.get_state();
    let omega = f.get("Omega");
    let max_step = f.get("max_azimuth_step");
    for h in [1e6, 1e3] {
        let t0 = std::time::Instant::now();
        assert_eq!(f.step(0.0, h), fmi2Error);
        // Refused before any stepping: far below the ~1 s that 10⁵ internal steps take.
        assert!(t0.elapsed().as_secs_f64() < 0.5, "{:?}", t0.elapsed());
        let e = f.last_error();
        // The azimuth limit alone: Ω h / max_azimuth_step internal steps.
        let estimate = (omega * h / max_step).ceil();
        assert!(estimate > MAX_INTERNAL_STEPS as f64);
        assert!(
            e.contains("needs about") && e.contains(&format!("at most {MAX_INTERNAL_STEPS}")),
            "{e}"
        );
        assert!(
            e.contains(&rotor_airloads::fmi2::log_format::Num(h).to_string()),
            "{e}"
        );
        assert_eq!(f.set_state(good), fmi2OK);
    }
    // A step well within the limit is accepted.
    assert_eq!(f.step(0.0, 0.1), fmi2OK, "{}", f.last_error());
    f.free_state(good);
}

/// startTime where the time cannot advance in floating point (1e308: no step below 1e292 s
/// changes it) is refused, and so are a step that would not move the time and one past
/// MAX_TIME; the messages write the numbers compactly.
#[test]
fn times_that_cannot_advance_are_refused() {
    let f = Fmu::new("far");
    assert_eq!(fmi2SetupExperiment(f.c, 0, 0.0, 1e308, 0, 0.0), fmi2Error);
    let e = f.last_error();
    assert!(e.contains("startTime 1e308") && e.len() < 300, "{e}");
    assert_eq!(fmi2Reset(f.c), fmi2OK);
    // The largest accepted start: a step of 1 ms still advances the time by itself.
    assert_eq!(
        fmi2SetupExperiment(f.c, 0, 0.0, MAX_TIME - 1.0, 0, 0.0),
        fmi2OK
    );
    assert_eq!(f.enter(), fmi2OK);
    assert_eq!(f.exit(), fmi2OK);
    let t = f.time();
    let st = f.get_state();
    assert_eq!(f.step(t, 1e-3), fmi2OK, "{}", f.last_error());
    assert!(f.time() > t);
    assert_eq!(f.set_state(st), fmi2OK);
    // 1e-12 s at 1e9 s does not move the time (ulp 1.2e-7 s): refused, not a silent no-op.
    assert_eq!(f.step(t, 1e-12), fmi2Error);
    assert!(
        f.last_error().contains("cannot advance"),
        "{}",
        f.last_error()
    );
    assert_eq!(f.set_state(st), fmi2OK);
    // Past MAX_TIME.
    assert_eq!(f.step(t, 2.0), fmi2Error);
    assert_eq!(f.set_state(st), fmi2OK);
    // fmi2DoStep(1e308, 1e-3): not the FMU time, refused with compact numbers.
    assert_eq!(f.step(1e308, 1e-3), fmi2Error);
    let e = f.last_error();
    assert!(e.contains("1e308") && e.len() < 300, "{e}");
    f.free_state(st);
}

/// Log lines stay readable: a 100 kB string set by the master is not echoed in full, numbers
/// are compact, and there is no double space where a variable has no unit.
#[test]
fn log_lines_are_short_and_compact() {
    let f = Fmu::new("log");
    assert_eq!(f.setup(Some(10.0)), fmi2OK);
    assert_eq!(f.enter(), fmi2OK);
    let long = std::ffi::CString::new("y".repeat(100_000)).unwrap();
    let vr = f.vr("airfoil_file");
    assert_eq!(fmi2SetString(f.c, &vr, 1, &long.as_ptr()), fmi2Error);
    let e = f.last_error();
    assert!(e.len() < 1200, "{} characters", e.len());
    assert!(e.contains("characters left out"), "{e}");
    assert_eq!(fmi2Reset(f.c), fmi2OK);
    // 1e-300 for a unitless parameter with a declared range: compact, one space each.
    assert_eq!(f.setup(Some(10.0)), fmi2OK);
    assert_eq!(f.enter(), fmi2OK);
    assert_eq!(f.set("inflow_m11", 1e-300), fmi2Error);
    let e = f.last_error();
    assert!(e.contains("value 1e-300 for 'inflow_m11'"), "{e}");
    assert!(!e.contains("  "), "double space: {e}");
}
