//! The FMI 2.0 functions of capabilities this FMU does not declare (directional derivatives,
//! input interpolation, output derivatives, asynchronous steps): each is exported, as the
//! standard requires, and answers fmi2Error with a log line naming the capability flag.

#![allow(non_snake_case)]
#![allow(clippy::not_unsafe_ptr_arg_deref)]

use super::{guard, GET, SET, STATUS};
use crate::fmi2::ffi::*;
use crate::fmi2::instance::FmiState::StepComplete;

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
pub extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    guard(c, "fmi2CancelStep", &[StepComplete], |i| {
        i.fail(
            "fmi2CancelStep",
            "not supported: fmi2DoStep is synchronous and never returns fmi2Pending",
        )
    })
}
