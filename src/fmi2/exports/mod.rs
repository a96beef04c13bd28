//! The 34 functions of the FMI 2.0 Co-Simulation C API (fmi-conventions.md §2). Each is one call
//! into `guard`, which looks the component up among the live instances (`INSTANCES`: an
//! unknown, freed or NULL component is refused without being dereferenced), then goes through
//! the shared boundary guard ([`boundary::guarded`]: the state check, `catch_unwind` and the move
//! to the Error state); the pointer-to-slice conversions are the only other `unsafe` code.
//!
//! This file holds the registry, the guard and the life-cycle functions; the others are one
//! file per group: `values.rs` (Get/Set), `fmu_state.rs` (get, set, free, serialise),
//! `step.rs` (DoStep and the status functions), `unsupported.rs` (capabilities not declared).

#![allow(non_upper_case_globals, non_snake_case)]
// Every export receives the importer's raw pointers under the FMI 2.0 calling contract and must
// keep the standard's safe-looking C signature; each dereference sits in an `unsafe` block with
// its SAFETY comment (and NULL checks), so the lint's advice (mark the function `unsafe`) does not
// apply to a C ABI.
#![allow(clippy::not_unsafe_ptr_arg_deref)]

mod fmu_state;
mod signature_check;
mod step;
mod unsupported;
mod values;

pub use fmu_state::*;
pub use step::*;
pub use unsupported::*;
pub use values::*;

use super::boundary::{self, resource_dir, string};
use super::ffi::*;
use super::instance::{FmiState, Instance, Logger};
use super::live_instances::LiveRegistry;
use super::model_description::guid;
use super::variables::Config;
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
        .with(c, |live| boundary::guarded(&mut live.0, func, allowed, f))
        .unwrap_or(fmi2Error)
}

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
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
