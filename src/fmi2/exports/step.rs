//! fmi2DoStep and the status functions (fmi2GetStatus, fmi2GetRealStatus, …): the step is
//! synchronous, so the status is that of the last step and the last successful time the FMU time.

#![allow(non_snake_case)]
#![allow(clippy::not_unsafe_ptr_arg_deref)]

use super::{guard, STATUS};
use crate::fmi2::ffi::*;
use crate::fmi2::instance::FmiState::StepComplete;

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
