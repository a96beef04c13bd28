//! The FMI 3.0 functions of features this FMU does not declare (clocks, event mode, per-element
//! dependencies, directional and adjoint derivatives, output derivatives): each is exported, as
//! the standard requires, and answers a logged error that names the capability flag.

#![allow(non_snake_case)]
#![allow(clippy::not_unsafe_ptr_arg_deref, clippy::too_many_arguments)]

use super::exports::{guard, null_array, unsupported, ANY, GET, SET};
use super::ffi::*;
use crate::fmi2::boundary::slice;

macro_rules! refuse {
    ($fname:ident ( $($arg:ident : $ty:ty),* ), $why:literal) => {
        #[no_mangle]
        pub extern "C" fn $fname(c: fmi3Instance, $($arg: $ty),*) -> fmi3Status {
            $(let _ = $arg;)*
            guard(c, stringify!($fname), ANY, |i| unsupported(i, stringify!($fname), $why))
        }
    };
}

refuse!(fmi3GetClock(_vr: *const fmi3ValueReference, _nvr: usize, _values: *mut fmi3Clock), "this FMU has no clocks");
refuse!(fmi3SetClock(_vr: *const fmi3ValueReference, _nvr: usize, _values: *const fmi3Clock), "this FMU has no clocks");
refuse!(fmi3GetIntervalDecimal(_vr: *const fmi3ValueReference, _nvr: usize, _intervals: *mut fmi3Float64, _q: *mut fmi3IntervalQualifier), "this FMU has no clocks");
refuse!(fmi3GetIntervalFraction(_vr: *const fmi3ValueReference, _nvr: usize, _counters: *mut fmi3UInt64, _res: *mut fmi3UInt64, _q: *mut fmi3IntervalQualifier), "this FMU has no clocks");
refuse!(fmi3GetShiftDecimal(_vr: *const fmi3ValueReference, _nvr: usize, _shifts: *mut fmi3Float64), "this FMU has no clocks");
refuse!(fmi3GetShiftFraction(_vr: *const fmi3ValueReference, _nvr: usize, _counters: *mut fmi3UInt64, _res: *mut fmi3UInt64), "this FMU has no clocks");
refuse!(fmi3SetIntervalDecimal(_vr: *const fmi3ValueReference, _nvr: usize, _intervals: *const fmi3Float64), "this FMU has no clocks");
refuse!(fmi3SetIntervalFraction(_vr: *const fmi3ValueReference, _nvr: usize, _counters: *const fmi3UInt64, _res: *const fmi3UInt64), "this FMU has no clocks");
refuse!(fmi3SetShiftDecimal(_vr: *const fmi3ValueReference, _nvr: usize, _shifts: *const fmi3Float64), "this FMU has no clocks");
refuse!(fmi3SetShiftFraction(_vr: *const fmi3ValueReference, _nvr: usize, _counters: *const fmi3UInt64, _res: *const fmi3UInt64), "this FMU has no clocks");
refuse!(fmi3EvaluateDiscreteStates(), "hasEventMode=false");
refuse!(fmi3UpdateDiscreteStates(_need_update: *mut fmi3Boolean, _terminate: *mut fmi3Boolean, _nominals: *mut fmi3Boolean, _values: *mut fmi3Boolean, _next_defined: *mut fmi3Boolean, _next_time: *mut fmi3Float64), "hasEventMode=false");
refuse!(fmi3GetNumberOfVariableDependencies(_vr: fmi3ValueReference, _n: *mut usize), "providesPerElementDependencies=false");
refuse!(fmi3GetVariableDependencies(_dependent: fmi3ValueReference, _ei: *mut usize, _independents: *mut fmi3ValueReference, _eii: *mut usize, _kinds: *mut fmi3DependencyKind, _n: usize), "providesPerElementDependencies=false");
refuse!(fmi3GetDirectionalDerivative(_u: *const fmi3ValueReference, _nu: usize, _k: *const fmi3ValueReference, _nk: usize, _seed: *const fmi3Float64, _ns: usize, _sens: *mut fmi3Float64, _nsens: usize), "providesDirectionalDerivatives=false");
refuse!(fmi3GetAdjointDerivative(_u: *const fmi3ValueReference, _nu: usize, _k: *const fmi3ValueReference, _nk: usize, _seed: *const fmi3Float64, _ns: usize, _sens: *mut fmi3Float64, _nsens: usize), "providesAdjointDerivatives=false");
refuse!(fmi3GetOutputDerivatives(_vr: *const fmi3ValueReference, _nvr: usize, _orders: *const fmi3Int32, _values: *mut fmi3Float64, _n: usize), "maxOutputDerivativeOrder=0");
// Model Exchange and Scheduled Execution: no instance of these interface types is ever made
// (their instantiate functions return NULL), but importers load every symbol.
refuse!(fmi3EnterContinuousTimeMode(), "Co-Simulation only");
refuse!(fmi3CompletedIntegratorStep(_no_set: fmi3Boolean, _enter_event: *mut fmi3Boolean, _terminate: *mut fmi3Boolean), "Co-Simulation only");
refuse!(fmi3SetTime(_t: fmi3Float64), "Co-Simulation only");
refuse!(fmi3SetContinuousStates(_x: *const fmi3Float64, _n: usize), "Co-Simulation only");
refuse!(fmi3GetContinuousStateDerivatives(_dx: *mut fmi3Float64, _n: usize), "Co-Simulation only");
refuse!(fmi3GetEventIndicators(_z: *mut fmi3Float64, _n: usize), "Co-Simulation only");
refuse!(fmi3GetContinuousStates(_x: *mut fmi3Float64, _n: usize), "Co-Simulation only");
refuse!(fmi3GetNominalsOfContinuousStates(_x: *mut fmi3Float64, _n: usize), "Co-Simulation only");
refuse!(fmi3GetNumberOfEventIndicators(_n: *mut usize), "Co-Simulation only");
refuse!(fmi3GetNumberOfContinuousStates(_n: *mut usize), "Co-Simulation only");
refuse!(fmi3ActivateModelPartition(_clock: fmi3ValueReference, _t: fmi3Float64), "Co-Simulation only");

// Binary: no variables of the type (a Get or Set of none is fine).
#[no_mangle]
pub extern "C" fn fmi3GetBinary(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    _sizes: *mut usize,
    _values: *mut fmi3Binary,
    _n_values: usize,
) -> fmi3Status {
    guard(c, "fmi3GetBinary", GET, |i| {
        // SAFETY: `nvr` references.
        match unsafe { slice(vr, nvr) } {
            Some(v) => i.no_such_type("fmi3GetBinary", "Binary", v),
            None => null_array(i, "fmi3GetBinary"),
        }
    })
}

#[no_mangle]
pub extern "C" fn fmi3SetBinary(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    _sizes: *const usize,
    _values: *const fmi3Binary,
    _n_values: usize,
) -> fmi3Status {
    guard(c, "fmi3SetBinary", SET, |i| {
        // SAFETY: `nvr` references.
        match unsafe { slice(vr, nvr) } {
            Some(v) => i.no_such_type("fmi3SetBinary", "Binary", v),
            None => null_array(i, "fmi3SetBinary"),
        }
    })
}
