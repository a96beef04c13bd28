//! The FMI 3.0 Co-Simulation C API. Each function is one call into the shared guard
//! (`crate::fmi2::boundary::guarded`: NULL instance, state check, `catch_unwind`, the move to the
//! Error state) and from there into [`Fmi3Instance`], which translates to the core. The status
//! codes of FMI 3.0 are FMI 2.0's numbers, so the core's statuses pass through unchanged.

#![allow(non_upper_case_globals, non_snake_case)]
// As in the FMI 2.0 exports: raw pointers under the standard's calling contract, each
// dereference in an `unsafe` block with its SAFETY comment.
#![allow(clippy::not_unsafe_ptr_arg_deref, clippy::too_many_arguments)]

use super::ffi::*;
use super::instance::{rename, Fmi3Instance};
use super::model_description::instantiation_token;
use crate::fmi2::boundary::{
    self, deserialize_into, free_state, get_state, serialize_into, serialized_size, set_state,
    slice, slice_mut, string, strings,
};
use crate::fmi2::instance::{FmiState, Instance, LogSink, Logger, StepEnd};
use crate::fmi2::live_instances::LiveRegistry;
use crate::fmi2::variables::Config;
use std::os::raw::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};
use FmiState::*;

pub(crate) const ANY: &[FmiState] = &[
    Instantiated,
    InitializationMode,
    StepComplete,
    Terminated,
    Error,
];
pub(crate) const GET: &[FmiState] = &[InitializationMode, StepComplete, Terminated, Error];
pub(crate) const SET: &[FmiState] = &[Instantiated, InitializationMode, StepComplete];

/// An FMI 3.0 instance as the registry holds it.
pub struct Live3(Fmi3Instance);

// SAFETY: the instance holds the importer's raw callback pointers; the registry hands it to one
// call at a time (its mutex), as FMI 3.0 requires of the importer anyway.
unsafe impl Send for Live3 {}

/// The live FMI 3.0 instances: every export looks its instance up here first (a freed or
/// foreign pointer, or one of an FMI 2.0 instance, is refused, never dereferenced). Its
/// handles start far above the FMI 2.0 registry's.
pub static INSTANCES3: LiveRegistry<Live3> = LiveRegistry::starting_at(1 << 40);

pub(crate) fn guard(
    c: fmi3Instance,
    func: &str,
    allowed: &[FmiState],
    f: impl FnOnce(&mut Fmi3Instance) -> fmi3Status,
) -> fmi3Status {
    INSTANCES3
        .with(c, |live| boundary::guarded(&mut live.0, func, allowed, f))
        .unwrap_or(fmi3Error)
}

pub(crate) fn null_array(i: &mut Fmi3Instance, func: &str) -> fmi3Status {
    boundary::null_array(&mut i.core, func)
}

pub(crate) fn unsupported(i: &mut Fmi3Instance, func: &str, why: &str) -> fmi3Status {
    i.core.fail(func, &format!("not supported ({why})"))
}

#[no_mangle]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

/// A logger that calls FMI 3.0's `logMessage` with the plain text.
fn logger(
    cb: fmi3LogMessageCallback,
    env: fmi3InstanceEnvironment,
    name: &str,
    on: bool,
) -> Logger {
    let sink = LogSink::Text(Box::new(move |status, category, text| {
        if let Some(cb) = cb {
            // SAFETY: `cb` is the importer's fmi3LogMessageCallback, called with its own
            // environment and two NUL-terminated strings that live for the call.
            unsafe { cb(env, status, category.as_ptr(), text.as_ptr()) }
        }
    }));
    Logger::with_sink(sink, name, on, Some(rename))
}

/// FMI 3.0 passes `resourcePath` as a plain absolute path (with a trailing separator).
fn resource_path(p: Option<String>) -> Result<std::path::PathBuf, String> {
    match p {
        None => Err("resourcePath is NULL".into()),
        Some(s) if s.is_empty() => Err("resourcePath is empty".into()),
        Some(s) => Ok(std::path::PathBuf::from(s)),
    }
}

#[no_mangle]
pub extern "C" fn fmi3InstantiateCoSimulation(
    instance_name: fmi3String,
    instantiation_token_in: fmi3String,
    resource_path_in: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    event_mode_used: fmi3Boolean,
    early_return_allowed: fmi3Boolean,
    _required_intermediate_variables: *const fmi3ValueReference,
    n_required_intermediate_variables: usize,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    intermediate_update: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    let r = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: the string arguments are NULL or NUL-terminated, valid during the call.
        let (name, token, res) = unsafe {
            (
                string(instance_name),
                string(instantiation_token_in),
                string(resource_path_in),
            )
        };
        let name = name.unwrap_or_default();
        let log = logger(log_message, instance_environment, &name, logging_on);
        let refuse = |msg: &str| {
            log.log(
                fmi3Error,
                "logStatusError",
                &format!("fmi3InstantiateCoSimulation: {msg}"),
            );
            std::ptr::null_mut()
        };
        if name.trim().is_empty() {
            return refuse("the instance name is NULL or empty");
        }
        if event_mode_used {
            return refuse(
                "eventModeUsed = true, but this FMU has no event mode (hasEventMode=false)",
            );
        }
        if n_required_intermediate_variables > 0 {
            return refuse(&format!(
                "{n_required_intermediate_variables} requiredIntermediateVariables, but no variable of this FMU has intermediateUpdate=\"true\""
            ));
        }
        let want = instantiation_token(Config::built_in());
        match token {
            Some(t) if t == want => {}
            Some(t) => {
                return refuse(&format!(
                    "instantiationToken '{t}' does not match this binary's token '{want}'"
                ))
            }
            None => return refuse("the instantiationToken is NULL"),
        }
        let core = Instance::new(&name, log, resource_path(res));
        core.info("fmi3InstantiateCoSimulation: instance created");
        let mut inst = Fmi3Instance::new(core);
        inst.intermediate_update = intermediate_update;
        inst.environment = instance_environment;
        inst.early_return_allowed = early_return_allowed;
        INSTANCES3.insert(Live3(inst))
    }));
    r.unwrap_or(std::ptr::null_mut())
}

/// Logs through `log_message` that only Co-Simulation is offered; returns NULL.
fn refuse_interface(
    func: &str,
    name: fmi3String,
    env: fmi3InstanceEnvironment,
    cb: fmi3LogMessageCallback,
) -> fmi3Instance {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `name` is NULL or NUL-terminated, valid during the call.
        let name = unsafe { string(name) }.unwrap_or_default();
        logger(cb, env, &name, false).log(
            fmi3Error,
            "logStatusError",
            &format!("{func}: this FMU is Co-Simulation only"),
        );
    }));
    std::ptr::null_mut()
}

#[no_mangle]
pub extern "C" fn fmi3InstantiateModelExchange(
    instance_name: fmi3String,
    _token: fmi3String,
    _resource_path: fmi3String,
    _visible: fmi3Boolean,
    _logging_on: fmi3Boolean,
    env: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    refuse_interface(
        "fmi3InstantiateModelExchange",
        instance_name,
        env,
        log_message,
    )
}

#[no_mangle]
pub extern "C" fn fmi3InstantiateScheduledExecution(
    instance_name: fmi3String,
    _token: fmi3String,
    _resource_path: fmi3String,
    _visible: fmi3Boolean,
    _logging_on: fmi3Boolean,
    env: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    _clock_update: fmi3ClockUpdateCallback,
    _lock: fmi3LockPreemptionCallback,
    _unlock: fmi3UnlockPreemptionCallback,
) -> fmi3Instance {
    refuse_interface(
        "fmi3InstantiateScheduledExecution",
        instance_name,
        env,
        log_message,
    )
}

#[no_mangle]
pub extern "C" fn fmi3FreeInstance(c: fmi3Instance) {
    // A pointer that is not live (NULL, a second free, a foreign one) is left alone.
    let _ = catch_unwind(AssertUnwindSafe(|| {
        if let Ok(live) = INSTANCES3.remove(c) {
            drop(live);
        }
    }));
}

#[no_mangle]
pub extern "C" fn fmi3SetDebugLogging(
    c: fmi3Instance,
    logging_on: fmi3Boolean,
    _n_categories: usize,
    _categories: *const fmi3String,
) -> fmi3Status {
    guard(c, "fmi3SetDebugLogging", ANY, |i| {
        i.core.logger.on = logging_on;
        fmi3OK
    })
}

#[no_mangle]
pub extern "C" fn fmi3EnterInitializationMode(
    c: fmi3Instance,
    _tolerance_defined: fmi3Boolean,
    _tolerance: fmi3Float64,
    start_time: fmi3Float64,
    stop_time_defined: fmi3Boolean,
    stop_time: fmi3Float64,
) -> fmi3Status {
    guard(c, "fmi3EnterInitializationMode", &[Instantiated], |i| {
        let s = i
            .core
            .setup_experiment(start_time, stop_time_defined.then_some(stop_time));
        if s != fmi3OK {
            return s;
        }
        i.core.enter_initialization_mode()
    })
}

#[no_mangle]
pub extern "C" fn fmi3ExitInitializationMode(c: fmi3Instance) -> fmi3Status {
    guard(
        c,
        "fmi3ExitInitializationMode",
        &[InitializationMode],
        |i| i.core.exit_initialization_mode(),
    )
}

#[no_mangle]
pub extern "C" fn fmi3EnterConfigurationMode(c: fmi3Instance) -> fmi3Status {
    guard(c, "fmi3EnterConfigurationMode", &[Instantiated], |i| {
        i.configuring = true;
        fmi3OK
    })
}

#[no_mangle]
pub extern "C" fn fmi3ExitConfigurationMode(c: fmi3Instance) -> fmi3Status {
    const F: &str = "fmi3ExitConfigurationMode";
    guard(c, F, &[Instantiated], |i| {
        if !i.configuring {
            return i.core.fail(F, "illegal call in state Instantiated");
        }
        i.configuring = false;
        fmi3OK
    })
}

#[no_mangle]
pub extern "C" fn fmi3EnterEventMode(c: fmi3Instance) -> fmi3Status {
    guard(c, "fmi3EnterEventMode", ANY, |i| {
        unsupported(i, "fmi3EnterEventMode", "hasEventMode=false")
    })
}

#[no_mangle]
pub extern "C" fn fmi3EnterStepMode(c: fmi3Instance) -> fmi3Status {
    guard(c, "fmi3EnterStepMode", ANY, |i| {
        unsupported(
            i,
            "fmi3EnterStepMode",
            "hasEventMode=false: the FMU is in Step Mode after fmi3ExitInitializationMode",
        )
    })
}

#[no_mangle]
pub extern "C" fn fmi3Terminate(c: fmi3Instance) -> fmi3Status {
    guard(c, "fmi3Terminate", &[StepComplete], |i| i.core.terminate())
}

#[no_mangle]
pub extern "C" fn fmi3Reset(c: fmi3Instance) -> fmi3Status {
    guard(c, "fmi3Reset", ANY, |i| {
        i.configuring = false;
        i.core.reset()
    })
}

/// One Get or Set: `$values` is `*mut T` with `slice_mut` (Get) or `*const T` with `slice` (Set).
macro_rules! access {
    ($fname:ident, $values:ty, $as_slice:ident, $method:ident, $allowed:expr) => {
        #[no_mangle]
        pub extern "C" fn $fname(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: $values,
            n_values: usize,
        ) -> fmi3Status {
            guard(c, stringify!($fname), $allowed, |i| {
                // SAFETY: the importer passes `nvr` references and `n_values` values (FMI 3.0
                // §2.2.6.2); the counts are checked against each other in `expand`.
                match unsafe { (slice(vr, nvr), $as_slice(values, n_values)) } {
                    (Some(v), Some(x)) => i.$method(v, x),
                    _ => null_array(i, stringify!($fname)),
                }
            })
        }
    };
}

/// Get in Configuration Mode too (the structural parameters), where the core is Instantiated.
const GET_UINT64: &[FmiState] = &[
    Instantiated,
    InitializationMode,
    StepComplete,
    Terminated,
    Error,
];

access!(
    fmi3GetFloat64,
    *mut fmi3Float64,
    slice_mut,
    get_float64,
    GET
);
access!(fmi3GetInt32, *mut fmi3Int32, slice_mut, get_int32, GET);
access!(
    fmi3GetUInt64,
    *mut fmi3UInt64,
    slice_mut,
    get_uint64,
    GET_UINT64
);
access!(
    fmi3GetBoolean,
    *mut fmi3Boolean,
    slice_mut,
    get_boolean,
    GET
);
access!(fmi3GetString, *mut fmi3String, slice_mut, get_string, GET);
access!(fmi3SetFloat64, *const fmi3Float64, slice, set_float64, SET);
access!(fmi3SetInt32, *const fmi3Int32, slice, set_int32, SET);
access!(fmi3SetUInt64, *const fmi3UInt64, slice, set_uint64, SET);
access!(fmi3SetBoolean, *const fmi3Boolean, slice, set_boolean, SET);

#[no_mangle]
pub extern "C" fn fmi3SetString(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3String,
    n_values: usize,
) -> fmi3Status {
    guard(c, "fmi3SetString", SET, |i| {
        // SAFETY: `n_values` pointers, each NULL or a NUL-terminated string valid during the
        // call; we copy them.
        match unsafe { (slice(vr, nvr), slice(values, n_values)) } {
            (Some(v), Some(x)) => i.set_string(v, &unsafe { strings(x) }),
            _ => null_array(i, "fmi3SetString"),
        }
    })
}

/// A Get or Set of a type this FMU has no variables of (the values are never touched).
fn absent(
    c: fmi3Instance,
    func: &str,
    allowed: &[FmiState],
    ty: &str,
    vr: *const fmi3ValueReference,
    nvr: usize,
) -> fmi3Status {
    guard(c, func, allowed, |i| {
        // SAFETY: `nvr` references (FMI 3.0 §2.2.6.2).
        match unsafe { slice(vr, nvr) } {
            Some(v) => i.no_such_type(func, ty, v),
            None => null_array(i, func),
        }
    })
}

/// Get and Set of the types this FMU has no variables of.
macro_rules! absent_type {
    ($get:ident, $set:ident, $ty:ty, $name:literal) => {
        #[no_mangle]
        pub extern "C" fn $get(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            _values: *mut $ty,
            _n_values: usize,
        ) -> fmi3Status {
            absent(c, stringify!($get), GET, $name, vr, nvr)
        }

        #[no_mangle]
        pub extern "C" fn $set(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            _values: *const $ty,
            _n_values: usize,
        ) -> fmi3Status {
            absent(c, stringify!($set), SET, $name, vr, nvr)
        }
    };
}

absent_type!(fmi3GetFloat32, fmi3SetFloat32, fmi3Float32, "Float32");
absent_type!(fmi3GetInt8, fmi3SetInt8, fmi3Int8, "Int8");
absent_type!(fmi3GetUInt8, fmi3SetUInt8, fmi3UInt8, "UInt8");
absent_type!(fmi3GetInt16, fmi3SetInt16, fmi3Int16, "Int16");
absent_type!(fmi3GetUInt16, fmi3SetUInt16, fmi3UInt16, "UInt16");
absent_type!(fmi3GetUInt32, fmi3SetUInt32, fmi3UInt32, "UInt32");
absent_type!(fmi3GetInt64, fmi3SetInt64, fmi3Int64, "Int64");

#[no_mangle]
pub extern "C" fn fmi3GetFMUState(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    const F: &str = "fmi3GetFMUState";
    // SAFETY: `state` is NULL or the importer's writable fmi3FMUState* (checked in get_state).
    guard(c, F, ANY, |i| unsafe { get_state(&mut i.core, F, state) })
}

#[no_mangle]
pub extern "C" fn fmi3SetFMUState(c: fmi3Instance, state: fmi3FMUState) -> fmi3Status {
    const F: &str = "fmi3SetFMUState";
    guard(c, F, ANY, |i| set_state(&mut i.core, F, state))
}

#[no_mangle]
pub extern "C" fn fmi3FreeFMUState(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    const F: &str = "fmi3FreeFMUState";
    // SAFETY: `state` is NULL or the importer's fmi3FMUState* (checked in free_state).
    guard(c, F, ANY, |i| unsafe { free_state(&mut i.core, F, state) })
}

#[no_mangle]
pub extern "C" fn fmi3SerializedFMUStateSize(
    c: fmi3Instance,
    state: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    const F: &str = "fmi3SerializedFMUStateSize";
    // SAFETY: `size` is NULL or the importer's writable out-pointer.
    guard(c, F, ANY, |i| {
        serialized_size(&mut i.core, F, state, unsafe { size.as_mut() })
    })
}

#[no_mangle]
pub extern "C" fn fmi3SerializeFMUState(
    c: fmi3Instance,
    state: fmi3FMUState,
    bytes: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    const F: &str = "fmi3SerializeFMUState";
    guard(c, F, ANY, |i| {
        // SAFETY: `bytes` is NULL or points to `size` writable bytes (the importer's obligation).
        let buf = unsafe { slice_mut(bytes, size) };
        serialize_into(&mut i.core, F, state, buf)
    })
}

#[no_mangle]
pub extern "C" fn fmi3DeserializeFMUState(
    c: fmi3Instance,
    bytes: *const fmi3Byte,
    size: usize,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    const F: &str = "fmi3DeserializeFMUState";
    guard(c, F, ANY, |i| {
        // SAFETY: `bytes` points to `size` readable bytes; `state` is NULL or the importer's
        // writable fmi3FMUState* (checked in deserialize_into).
        unsafe { deserialize_into(&mut i.core, F, slice(bytes, size), state) }
    })
}

#[no_mangle]
pub extern "C" fn fmi3DoStep(
    c: fmi3Instance,
    current_communication_point: fmi3Float64,
    communication_step_size: fmi3Float64,
    _no_set_fmu_state_prior: fmi3Boolean,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status {
    guard(c, "fmi3DoStep", &[StepComplete], |i| {
        let (t, h) = (current_communication_point, communication_step_size);
        // With an intermediateUpdate callback it is called at every internal step boundary
        // (intermediateStepFinished); a request for an early return is honoured there when
        // earlyReturnAllowed. No variable is intermediateUpdate="true", so the importer may
        // neither get nor set values in the callback. Without a callback, or without a request,
        // the step lands on t + h as fmi2DoStep does.
        let end = match i.intermediate_update {
            None => StepEnd {
                status: i.core.do_step(t, h),
                early_return: false,
            },
            Some(callback) => {
                let (env, can_return_early) = (i.environment, i.early_return_allowed);
                i.core.do_step_with_boundaries(t, h, |boundary| {
                    let (mut requested, mut when) = (false, boundary);
                    // SAFETY: `callback` is the importer's fmi3IntermediateUpdateCallback from
                    // fmi3InstantiateCoSimulation, called with its own environment and two
                    // out-pointers to locals that live for the call.
                    unsafe {
                        callback(
                            env,
                            boundary,
                            false,
                            false,
                            true,
                            can_return_early,
                            &mut requested,
                            &mut when,
                        )
                    };
                    (can_return_early && requested).then_some(when)
                })
            }
        };
        let last = i.core.last_successful_time();
        // SAFETY: each out-pointer is NULL or the importer's writable fmi3Boolean/fmi3Float64.
        unsafe {
            for p in [event_handling_needed, terminate_simulation] {
                if let Some(b) = p.as_mut() {
                    *b = false;
                }
            }
            if let Some(b) = early_return.as_mut() {
                *b = end.early_return;
            }
            if let Some(x) = last_successful_time.as_mut() {
                *x = last;
            }
        }
        end.status
    })
}
