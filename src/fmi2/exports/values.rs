//! fmi2Get… and fmi2Set… of the four types: the arrays converted into slices, then the
//! instance's Get or Set, which checks every reference and validates a Set batch before
//! applying any of it.

#![allow(non_snake_case)]
#![allow(clippy::not_unsafe_ptr_arg_deref)]

use super::{guard, GET, SET};
use crate::fmi2::boundary::{null_array, slice, slice_mut, strings};
use crate::fmi2::ffi::*;

/// One Get or Set: `$values` is `*mut T` with `slice_mut` (Get) or `*const T` with `slice` (Set).
macro_rules! access {
    ($fname:ident, $values:ty, $as_slice:ident, $method:ident, $allowed:expr) => {
        #[no_mangle]
        pub extern "C" fn $fname(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: $values,
        ) -> fmi2Status {
            guard(c, stringify!($fname), $allowed, |i| {
                // SAFETY: the importer passes arrays of `nvr` elements (FMI 2.0 §2.1.7).
                match unsafe { (slice(vr, nvr), $as_slice(value, nvr)) } {
                    (Some(v), Some(x)) => i.$method(v, x),
                    _ => null_array(i, stringify!($fname)),
                }
            })
        }
    };
}

access!(fmi2GetReal, *mut fmi2Real, slice_mut, get_real, GET);
access!(
    fmi2GetInteger,
    *mut fmi2Integer,
    slice_mut,
    get_integer,
    GET
);
access!(
    fmi2GetBoolean,
    *mut fmi2Boolean,
    slice_mut,
    get_boolean,
    GET
);
access!(fmi2GetString, *mut fmi2String, slice_mut, get_string, GET);
access!(fmi2SetReal, *const fmi2Real, slice, set_real, SET);
access!(fmi2SetInteger, *const fmi2Integer, slice, set_integer, SET);
access!(fmi2SetBoolean, *const fmi2Boolean, slice, set_boolean, SET);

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
            (Some(v), Some(x)) => i.set_string(v, &unsafe { strings(x) }),
            _ => null_array(i, "fmi2SetString"),
        }
    })
}
