//! The FMU-state functions of FMI 2.0 (get, set, free, serialise, deserialise): the pointers
//! checked and converted, the work done by the boundary functions the FMI 3.0 API shares.

#![allow(non_snake_case)]
#![allow(clippy::not_unsafe_ptr_arg_deref)]

use super::{guard, ANY};
use crate::fmi2::boundary::{
    deserialize_into, free_state, get_state, serialize_into, serialized_size, set_state, slice,
    slice_mut,
};
use crate::fmi2::ffi::*;

#[no_mangle]
pub extern "C" fn fmi2GetFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2GetFMUstate";
    // SAFETY: `state` is NULL or the importer's writable fmi2FMUstate* (checked in get_state).
    guard(c, F, ANY, |i| unsafe { get_state(i, F, state) })
}

#[no_mangle]
pub extern "C" fn fmi2SetFMUstate(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2SetFMUstate";
    guard(c, F, ANY, |i| set_state(i, F, state))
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
    guard(c, F, ANY, |i| unsafe { free_state(i, F, state) })
}

#[no_mangle]
pub extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    const F: &str = "fmi2SerializedFMUstateSize";
    // SAFETY: `size` is NULL or the importer's writable out-pointer.
    guard(c, F, ANY, |i| {
        serialized_size(i, F, state, unsafe { size.as_mut() })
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
        // SAFETY: `bytes` is NULL or points to `size` writable bytes (the importer's obligation).
        let buf = unsafe { slice_mut(bytes as *mut u8, size) };
        serialize_into(i, F, state, buf)
    })
}

#[no_mangle]
pub extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    const F: &str = "fmi2DeSerializeFMUstate";
    guard(c, F, ANY, |i| {
        // SAFETY: `bytes` points to `size` readable bytes; `state` is NULL or the importer's
        // writable fmi2FMUstate* (checked in deserialize_into).
        unsafe { deserialize_into(i, F, slice(bytes as *const u8, size), state) }
    })
}
