//! The 34 functions of the FMI 2.0 Co-Simulation C API (fmi-conventions.md §2). Each is one call
//! into `guard`, which looks the component up among the live instances (`INSTANCES`: an
//! unknown, freed or NULL component is refused without being dereferenced), then does the state
//! check, `catch_unwind` and the move to the Error state; the pointer-to-slice conversions are
//! the only other `unsafe` code.

#![allow(non_upper_case_globals, non_snake_case)]
// Every export receives the importer's raw pointers under the FMI 2.0 calling contract and must
// keep the standard's safe-looking C signature; each dereference sits in an `unsafe` block with
// its SAFETY comment (and NULL checks), so the lint's advice (mark the function `unsafe`) does not
// apply to a C ABI.
#![allow(clippy::not_unsafe_ptr_arg_deref)]

use super::ffi::*;
use super::instance::{FmiState, Instance, Logger, Snapshot};
use super::live_instances::LiveRegistry;
use super::model_description::guid;
use super::variables::Config;
use std::ffi::CStr;
use std::os::raw::{c_char, c_void};
use std::panic::{catch_unwind, AssertUnwindSafe};

use FmiState::*;

const ANY: &[FmiState] = &[
    Instantiated,
    InitializationMode,
    StepComplete,
    Terminated,
    Error,
];
const GET: &[FmiState] = &[InitializationMode, StepComplete, Terminated, Error];
const SET: &[FmiState] = &[Instantiated, InitializationMode, StepComplete];
const STATUS: &[FmiState] = &[StepComplete, Terminated, Error];

fn panic_text(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// An instance as the registry holds it.
pub struct LiveInstance(Instance);

// SAFETY: the only parts of an Instance that are not Send are the importer's logger callback and
// its componentEnvironment pointer. FMI 2.0 lets a master call an instance from any thread as
// long as the calls do not overlap (§2.1.5: "the environment is responsible for serialising
// calls"), and the registry's per-instance mutex makes overlapping calls impossible; the
// environment pointer is only ever handed back to the importer's own logger.
unsafe impl Send for LiveInstance {}

/// Every instance that fmi2Instantiate made and fmi2FreeInstance has not freed; the component
/// handles are its keys.
pub static INSTANCES: LiveRegistry<LiveInstance> = LiveRegistry::new();

/// Runs `f` on the instance behind `c` if `c` is a live instance and the call is legal in its
/// state; panics become a logged error and the Error state. An unknown component (NULL, freed,
/// foreign) or one that another thread is using gives fmi2Error without touching any memory
/// behind `c` (there is no logger to tell: the instance's is gone or in use).
fn guard(
    c: fmi2Component,
    func: &str,
    allowed: &[FmiState],
    f: impl FnOnce(&mut Instance) -> fmi2Status,
) -> fmi2Status {
    INSTANCES
        .with(c, |live| {
            let inst = &mut live.0;
            if !allowed.contains(&inst.state) {
                let s = inst.state.name();
                return inst.fail(func, &format!("illegal call in state {s}"));
            }
            match catch_unwind(AssertUnwindSafe(|| f(&mut *inst))) {
                Ok(s) => s,
                Err(p) => {
                    let msg = panic_text(&*p);
                    inst.logger.log(fmi2Fatal, "logStatusFatal", &format!("{func}: internal error (panic: {msg}); the instance is in the Error state, use fmi2Reset or fmi2SetFMUstate"));
                    inst.state = Error;
                    fmi2Error
                }
            }
        })
        .unwrap_or(fmi2Error)
}

/// Converts a (pointer, count) pair from the importer into a slice; NULL with n > 0 is an error.
///
/// # Safety
/// `p` must point to `n` valid elements for the duration of the call (the importer's obligation).
unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: see the function contract.
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

/// # Safety
/// As [`slice`], for a writable array.
unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: see the function contract.
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

/// # Safety
/// `s` is NULL or a NUL-terminated string valid for the duration of the call.
unsafe fn string(s: fmi2String) -> Option<String> {
    if s.is_null() {
        return None;
    }
    // SAFETY: see the function contract.
    unsafe { CStr::from_ptr(s) }
        .to_str()
        .ok()
        .map(str::to_string)
}

fn null_array(inst: &mut Instance, func: &str) -> fmi2Status {
    inst.fail(
        func,
        "NULL array pointer with a non-zero number of elements",
    )
}

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// Parses `fmuResourceLocation` (a file URI) into a directory; the error is kept and reported
/// only if a resource is actually needed.
fn resource_dir(loc: Option<String>) -> Result<std::path::PathBuf, String> {
    let loc = loc.ok_or("fmuResourceLocation is NULL")?;
    let url = url::Url::parse(&loc)
        .map_err(|e| format!("fmuResourceLocation '{loc}' is not a URI: {e}"))?;
    if url.scheme() != "file" {
        return Err(format!("fmuResourceLocation '{loc}' is not a file URI"));
    }
    url.to_file_path()
        .map_err(|_| format!("fmuResourceLocation '{loc}' is not a local path"))
}

#[no_mangle]
pub extern "C" fn fmi2Instantiate(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    fmu_resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let r = catch_unwind(|| {
        // SAFETY: `functions` is NULL or points to the importer's callback struct, valid during
        // this call; we copy the two fields we keep.
        let (cb, env) = match unsafe { functions.as_ref() } {
            Some(f) => (f.logger, f.componentEnvironment),
            None => (None, std::ptr::null_mut()),
        };
        // SAFETY: the string arguments are NULL or NUL-terminated, valid during the call.
        let (name, guid_in, loc) = unsafe {
            (
                string(instance_name),
                string(fmu_guid),
                string(fmu_resource_location),
            )
        };
        let name_s = name.clone().unwrap_or_default();
        let logger = Logger::new(cb, env, &name_s, logging_on != fmi2False);
        let refuse = |msg: &str| {
            logger.log(
                fmi2Error,
                "logStatusError",
                &format!("fmi2Instantiate: {msg}"),
            );
            std::ptr::null_mut::<c_void>()
        };
        if name_s.trim().is_empty() {
            return refuse("the instance name is NULL or empty");
        }
        if fmu_type != fmi2CoSimulation {
            return refuse(&format!(
                "fmuType {fmu_type} is not supported: this FMU is Co-Simulation only"
            ));
        }
        let want = guid(Config::built_in());
        match guid_in {
            Some(g) if g == want => {}
            Some(g) => {
                return refuse(&format!(
                    "GUID '{g}' does not match this binary's GUID '{want}'"
                ))
            }
            None => return refuse("the GUID is NULL"),
        }
        let inst = Instance::new(&name_s, logger, resource_dir(loc));
        inst.info("fmi2Instantiate: instance created");
        INSTANCES.insert(LiveInstance(inst))
    });
    r.unwrap_or(std::ptr::null_mut())
}

#[no_mangle]
pub extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    // A component that is not live (NULL, a second free, a foreign pointer) or that another
    // thread is still using is left alone: fmi2FreeInstance returns nothing to report it with.
    let _ = catch_unwind(AssertUnwindSafe(|| {
        if let Ok(live) = INSTANCES.remove(c) {
            drop(live);
        }
    }));
}

#[no_mangle]
pub extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    _n_categories: usize,
    _categories: *const fmi2String,
) -> fmi2Status {
    guard(c, "fmi2SetDebugLogging", ANY, |i| {
        i.logger.on = logging_on != fmi2False;
        fmi2OK
    })
}

#[no_mangle]
pub extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    _tolerance_defined: fmi2Boolean,
    _tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    guard(c, "fmi2SetupExperiment", &[Instantiated], |i| {
        i.setup_experiment(
            start_time,
            (stop_time_defined != fmi2False).then_some(stop_time),
        )
    })
}

#[no_mangle]
pub extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    guard(
        c,
        "fmi2EnterInitializationMode",
        &[Instantiated],
        Instance::enter_initialization_mode,
    )
}

#[no_mangle]
pub extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    guard(
        c,
        "fmi2ExitInitializationMode",
        &[InitializationMode],
        Instance::exit_initialization_mode,
    )
}

#[no_mangle]
pub extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    guard(c, "fmi2Terminate", &[StepComplete], Instance::terminate)
}

#[no_mangle]
pub extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    guard(c, "fmi2Reset", ANY, Instance::reset)
}

macro_rules! getter {
    ($fname:ident, $ty:ty, $method:ident) => {
        #[no_mangle]
        pub extern "C" fn $fname(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *mut $ty,
        ) -> fmi2Status {
            guard(c, stringify!($fname), GET, |i| {
                // SAFETY: the importer passes arrays of `nvr` elements (FMI 2.0 §2.1.7).
                match unsafe { (slice(vr, nvr), slice_mut(value, nvr)) } {
                    (Some(v), Some(out)) => i.$method(v, out),
                    _ => null_array(i, stringify!($fname)),
                }
            })
        }
    };
}

getter!(fmi2GetReal, fmi2Real, get_real);
getter!(fmi2GetInteger, fmi2Integer, get_integer);
getter!(fmi2GetBoolean, fmi2Boolean, get_boolean);
getter!(fmi2GetString, fmi2String, get_string);

macro_rules! setter {
    ($fname:ident, $ty:ty, $method:ident) => {
        #[no_mangle]
        pub extern "C" fn $fname(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *const $ty,
        ) -> fmi2Status {
            guard(c, stringify!($fname), SET, |i| {
                // SAFETY: the importer passes arrays of `nvr` elements (FMI 2.0 §2.1.7).
                match unsafe { (slice(vr, nvr), slice(value, nvr)) } {
                    (Some(v), Some(x)) => i.$method(v, x),
                    _ => null_array(i, stringify!($fname)),
                }
            })
        }
    };
}

setter!(fmi2SetReal, fmi2Real, set_real);
setter!(fmi2SetInteger, fmi2Integer, set_integer);
setter!(fmi2SetBoolean, fmi2Boolean, set_boolean);

#[no_mangle]
pub extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    guard(c, "fmi2SetString", SET, |i| {
        // SAFETY: the importer passes arrays of `nvr` elements, each NULL or a NUL-terminated
        // string valid during the call; we copy them.
        match unsafe { (slice(vr, nvr), slice(value, nvr)) } {
            (Some(v), Some(x)) => {
                let strings: Vec<Option<String>> =
                    x.iter().map(|&p| unsafe { string(p) }).collect();
                i.set_string(v, &strings)
            }
            _ => null_array(i, "fmi2SetString"),
        }
    })
}

/// Writes a state into the importer's out-pointer `state`: overwrites the state `*state` in place
/// if it is one of ours (FMI 2.0 §2.1.8 allows it), otherwise issues a new handle. Whatever else
/// `*state` holds is never dereferenced.
///
/// # Safety
/// `state` is a valid, writable `fmi2FMUstate*` (checked non-NULL by the caller).
unsafe fn store_state(i: &mut Instance, func: &str, state: *mut fmi2FMUstate, snap: Snapshot) {
    // SAFETY: see the function contract; we read and write only the pointer cell itself.
    let old = unsafe { *state };
    let Err(snap) = i.saved_states.replace(old, snap) else {
        return;
    };
    if !old.is_null() {
        i.logger.log(
            fmi2Warning,
            "logStatusWarning",
            &format!("{func}: *FMUstate {old:p} is not a state of this instance; a new state was allocated and the old value left alone"),
        );
    }
    let h = i.saved_states.issue(snap);
    // SAFETY: as above.
    unsafe { *state = h };
}

/// The state behind `handle`, or a logged error naming the handle.
fn lookup_state(
    i: &mut Instance,
    func: &str,
    handle: fmi2FMUstate,
) -> Result<Snapshot, fmi2Status> {
    match i.saved_states.get(handle) {
        Some(s) => Ok(s.clone()),
        None if handle.is_null() => Err(i.fail(func, "NULL FMUstate")),
        None => Err(i.fail(
            func,
            &format!("FMUstate {handle:p} was not issued by this instance (or was already freed); nothing was read"),
        )),
    }
}

#[no_mangle]
pub extern "C" fn fmi2GetFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    guard(c, "fmi2GetFMUstate", ANY, |i| {
        if state.is_null() {
            return i.fail("fmi2GetFMUstate", "NULL FMUstate pointer");
        }
        let snap = i.snapshot();
        // SAFETY: `state` is the importer's non-NULL out-pointer.
        unsafe { store_state(i, "fmi2GetFMUstate", state, snap) };
        fmi2OK
    })
}

#[no_mangle]
pub extern "C" fn fmi2SetFMUstate(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    guard(c, "fmi2SetFMUstate", ANY, |i| {
        match lookup_state(i, "fmi2SetFMUstate", state) {
            Ok(s) => i.restore(&s),
            Err(e) => e,
        }
    })
}

/// Frees `*state`. Two importer mistakes are caught without touching foreign memory: a handle
/// this instance did not issue (logged fmi2Error, nothing freed), and the handle itself passed
/// instead of a pointer to it (fmusim 0.0.39's `FMIUtil.c`): the registry recognises the
/// address, frees that state and logs a warning (fmi2Warning), since what was meant is certain.
#[no_mangle]
pub extern "C" fn fmi2FreeFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2FreeFMUstate";
    // SAFETY: `state` is NULL or the importer's fmi2FMUstate* (the FMI 2.0 contract);
    // `free_state` reads it only once it is known not to be one of our handles.
    guard(c, F, ANY, |i| unsafe {
        super::boundary::free_state(i, F, state)
    })
}

#[no_mangle]
pub extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    const F: &str = "fmi2SerializedFMUstateSize";
    guard(c, F, ANY, |i| {
        let s = match lookup_state(i, F, state) {
            Ok(s) => s,
            Err(e) => return e,
        };
        // SAFETY: `size` is NULL or the importer's writable out-pointer.
        match unsafe { size.as_mut() } {
            Some(out) => {
                *out = i.serialize_snapshot(&s).len();
                fmi2OK
            }
            None => i.fail(F, "NULL size pointer"),
        }
    })
}

#[no_mangle]
pub extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    const F: &str = "fmi2SerializeFMUstate";
    guard(c, F, ANY, |i| {
        let s = match lookup_state(i, F, state) {
            Ok(s) => s,
            Err(e) => return e,
        };
        // SAFETY: `bytes` is NULL or points to `size` writable bytes (the importer's obligation).
        let Some(buf) = (unsafe { slice_mut(bytes as *mut u8, size) }) else {
            return i.fail(F, "NULL byte buffer");
        };
        let data = i.serialize_snapshot(&s);
        if buf.len() != data.len() {
            return i.fail(
                F,
                &format!(
                    "buffer of {} bytes; fmi2SerializedFMUstateSize gives {}",
                    buf.len(),
                    data.len()
                ),
            );
        }
        buf.copy_from_slice(&data);
        fmi2OK
    })
}

#[no_mangle]
pub extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    guard(c, "fmi2DeSerializeFMUstate", ANY, |i| {
        // SAFETY: `bytes` points to `size` readable bytes; `state` is checked non-NULL.
        let buf = unsafe { slice(bytes as *const u8, size) };
        let Some(buf) = buf else {
            return i.fail("fmi2DeSerializeFMUstate", "NULL byte buffer");
        };
        if state.is_null() {
            return i.fail("fmi2DeSerializeFMUstate", "NULL FMUstate pointer");
        }
        match i.deserialize_snapshot(buf) {
            Ok(s) => {
                // SAFETY: `state` is the importer's non-NULL out-pointer.
                unsafe { store_state(i, "fmi2DeSerializeFMUstate", state, s) };
                fmi2OK
            }
            Err(e) => i.fail("fmi2DeSerializeFMUstate", &e),
        }
    })
}

#[no_mangle]
pub extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _v_unknown: *const fmi2ValueReference,
    _n_unknown: usize,
    _v_known: *const fmi2ValueReference,
    _n_known: usize,
    _dv_known: *const fmi2Real,
    _dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    guard(c, "fmi2GetDirectionalDerivative", GET, |i| {
        i.fail(
            "fmi2GetDirectionalDerivative",
            "not supported (providesDirectionalDerivative=false)",
        )
    })
}

#[no_mangle]
pub extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    guard(c, "fmi2SetRealInputDerivatives", SET, |i| {
        i.fail(
            "fmi2SetRealInputDerivatives",
            "not supported (canInterpolateInputs=false)",
        )
    })
}

#[no_mangle]
pub extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    guard(c, "fmi2GetRealOutputDerivatives", STATUS, |i| {
        i.fail(
            "fmi2GetRealOutputDerivatives",
            "not supported (maxOutputDerivativeOrder=0)",
        )
    })
}

#[no_mangle]
pub extern "C" fn fmi2DoStep(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    _no_set_fmu_state_prior: fmi2Boolean,
) -> fmi2Status {
    guard(c, "fmi2DoStep", &[StepComplete], |i| {
        i.do_step(current_communication_point, communication_step_size)
    })
}

#[no_mangle]
pub extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    guard(c, "fmi2CancelStep", &[StepComplete], |i| {
        i.fail(
            "fmi2CancelStep",
            "not supported: fmi2DoStep is synchronous and never returns fmi2Pending",
        )
    })
}

#[no_mangle]
pub extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    guard(c, "fmi2GetStatus", STATUS, |i| {
        // SAFETY: `value` is checked non-NULL before the write.
        match (kind, unsafe { value.as_mut() }) {
            (_, None) => i.fail("fmi2GetStatus", "NULL value pointer"),
            (fmi2DoStepStatus, Some(v)) => {
                *v = fmi2OK;
                fmi2OK
            }
            _ => fmi2Discard,
        }
    })
}

#[no_mangle]
pub extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    guard(c, "fmi2GetRealStatus", STATUS, |i| {
        // SAFETY: `value` is checked non-NULL before the write.
        match (kind, unsafe { value.as_mut() }) {
            (_, None) => i.fail("fmi2GetRealStatus", "NULL value pointer"),
            (fmi2LastSuccessfulTime, Some(v)) => {
                *v = i.last_successful_time();
                fmi2OK
            }
            _ => fmi2Discard,
        }
    })
}

#[no_mangle]
pub extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    _kind: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    guard(c, "fmi2GetIntegerStatus", STATUS, |_| fmi2Discard)
}

#[no_mangle]
pub extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    guard(c, "fmi2GetBooleanStatus", STATUS, |i| {
        // SAFETY: `value` is checked non-NULL before the write.
        match (kind, unsafe { value.as_mut() }) {
            (_, None) => i.fail("fmi2GetBooleanStatus", "NULL value pointer"),
            (fmi2Terminated, Some(v)) => {
                *v = fmi2False;
                fmi2OK
            }
            _ => fmi2Discard,
        }
    })
}

#[no_mangle]
pub extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    _kind: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    guard(c, "fmi2GetStringStatus", STATUS, |_| fmi2Discard)
}

#[cfg(test)]
mod signature_check {
    //! Every export must coerce to the official typedef of the FMI 2.0 headers (fmi-sys, a
    //! dev-dependency): a signature mismatch fails to compile.
    use super::*;
    use fmi_sys::fmi2 as s;

    #[test]
    fn exports_match_the_official_typedefs() {
        let _: s::fmi2GetTypesPlatformTYPE = Some(fmi2GetTypesPlatform);
        let _: s::fmi2GetVersionTYPE = Some(fmi2GetVersion);
        let _: s::fmi2SetDebugLoggingTYPE = Some(fmi2SetDebugLogging);
        let _: s::fmi2FreeInstanceTYPE = Some(fmi2FreeInstance);
        let _: s::fmi2SetupExperimentTYPE = Some(fmi2SetupExperiment);
        let _: s::fmi2EnterInitializationModeTYPE = Some(fmi2EnterInitializationMode);
        let _: s::fmi2ExitInitializationModeTYPE = Some(fmi2ExitInitializationMode);
        let _: s::fmi2TerminateTYPE = Some(fmi2Terminate);
        let _: s::fmi2ResetTYPE = Some(fmi2Reset);
        let _: s::fmi2GetRealTYPE = Some(fmi2GetReal);
        let _: s::fmi2GetIntegerTYPE = Some(fmi2GetInteger);
        let _: s::fmi2GetBooleanTYPE = Some(fmi2GetBoolean);
        let _: s::fmi2GetStringTYPE = Some(fmi2GetString);
        let _: s::fmi2SetRealTYPE = Some(fmi2SetReal);
        let _: s::fmi2SetIntegerTYPE = Some(fmi2SetInteger);
        let _: s::fmi2SetBooleanTYPE = Some(fmi2SetBoolean);
        let _: s::fmi2SetStringTYPE = Some(fmi2SetString);
        let _: s::fmi2GetFMUstateTYPE = Some(fmi2GetFMUstate);
        let _: s::fmi2SetFMUstateTYPE = Some(fmi2SetFMUstate);
        let _: s::fmi2FreeFMUstateTYPE = Some(fmi2FreeFMUstate);
        let _: s::fmi2SerializedFMUstateSizeTYPE = Some(fmi2SerializedFMUstateSize);
        let _: s::fmi2SerializeFMUstateTYPE = Some(fmi2SerializeFMUstate);
        let _: s::fmi2DeSerializeFMUstateTYPE = Some(fmi2DeSerializeFMUstate);
        let _: s::fmi2GetDirectionalDerivativeTYPE = Some(fmi2GetDirectionalDerivative);
        let _: s::fmi2SetRealInputDerivativesTYPE = Some(fmi2SetRealInputDerivatives);
        let _: s::fmi2GetRealOutputDerivativesTYPE = Some(fmi2GetRealOutputDerivatives);
        let _: s::fmi2DoStepTYPE = Some(fmi2DoStep);
        let _: s::fmi2CancelStepTYPE = Some(fmi2CancelStep);
        let _: s::fmi2GetStatusTYPE = Some(fmi2GetStatus);
        let _: s::fmi2GetRealStatusTYPE = Some(fmi2GetRealStatus);
        let _: s::fmi2GetIntegerStatusTYPE = Some(fmi2GetIntegerStatus);
        let _: s::fmi2GetBooleanStatusTYPE = Some(fmi2GetBooleanStatus);
        let _: s::fmi2GetStringStatusTYPE = Some(fmi2GetStringStatus);
    }
}
