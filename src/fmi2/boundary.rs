//! What both C APIs (FMI 2.0 in `exports/`, FMI 3.0 in `crate::fmi3`) do at the boundary, in
//! one place: the guard every exported function goes through (NULL instance, state check,
//! `catch_unwind`, the move to the Error state), the pointer-to-slice and string conversions,
//! the resource location, and handing out and looking up FMU state handles.

use super::ffi::*;
use super::instance::{FmiState, Instance, Snapshot};
use std::ffi::CStr;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// The object behind a C instance pointer: the core instance, or an API's wrapper around it.
pub trait HasCore {
    fn core(&mut self) -> &mut Instance;
    /// A reason why `func` is illegal now beyond the core's state (an API's own mode).
    fn refuses(&self, _func: &str) -> Option<String> {
        None
    }
    /// The name of the core state in this API's terms.
    fn state_name(&self, s: FmiState) -> &'static str {
        s.name()
    }
}

impl HasCore for Instance {
    fn core(&mut self) -> &mut Instance {
        self
    }
}

fn panic_text(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// Runs `f` on `obj` (the live instance the API's registry found for its handle) if the call is
/// legal in its state; panics become a logged error and the Error state. The status codes of
/// FMI 2.0 and 3.0 are the same numbers (OK 0, Warning 1, Discard 2, Error 3, Fatal 4).
pub fn guarded<T: HasCore>(
    obj: &mut T,
    func: &str,
    allowed: &[FmiState],
    f: impl FnOnce(&mut T) -> fmi2Status,
) -> fmi2Status {
    let refused = obj.refuses(func);
    let state = obj.core().state;
    if refused.is_some() || !allowed.contains(&state) {
        let why =
            refused.unwrap_or_else(|| format!("illegal call in state {}", obj.state_name(state)));
        return obj.core().fail(func, &why);
    }
    match catch_unwind(AssertUnwindSafe(|| f(&mut *obj))) {
        Ok(s) => s,
        Err(p) => {
            let msg = panic_text(&*p);
            let inst = obj.core();
            inst.logger.log(fmi2Fatal, "logStatusFatal", &format!("{func}: internal error (panic: {msg}); the instance is in the Error state, use fmi2Reset or fmi2SetFMUstate"));
            inst.state = FmiState::Error;
            fmi2Error
        }
    }
}

/// Converts a (pointer, count) pair from the importer into a slice; NULL with n > 0 is an error.
///
/// # Safety
/// `p` must point to `n` valid elements for the duration of the call (the importer's obligation).
pub unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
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
/// As [`slice()`], for a writable array.
pub unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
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
pub unsafe fn string(s: *const std::os::raw::c_char) -> Option<String> {
    if s.is_null() {
        return None;
    }
    // SAFETY: see the function contract.
    unsafe { CStr::from_ptr(s) }
        .to_str()
        .ok()
        .map(str::to_string)
}

pub fn null_array(inst: &mut Instance, func: &str) -> fmi2Status {
    inst.fail(
        func,
        "NULL array pointer with a non-zero number of elements",
    )
}

/// Parses FMI 2.0's `fmuResourceLocation` (a file URI) into a directory; the error is kept and
/// reported only if a resource is actually needed.
pub fn resource_dir(loc: Option<String>) -> Result<std::path::PathBuf, String> {
    let loc = loc.ok_or("fmuResourceLocation is NULL")?;
    let url = url::Url::parse(&loc)
        .map_err(|e| format!("fmuResourceLocation '{loc}' is not a URI: {e}"))?;
    if url.scheme() != "file" {
        return Err(format!("fmuResourceLocation '{loc}' is not a file URI"));
    }
    url.to_file_path()
        .map_err(|_| format!("fmuResourceLocation '{loc}' is not a local path"))
}

/// Writes a state into the importer's out-pointer `state`: overwrites the state `*state` in place
/// if it is one of ours (FMI 2.0 §2.1.8 and FMI 3.0 §2.2.8 allow it), otherwise issues a new
/// handle. Whatever else `*state` holds is never dereferenced.
///
/// # Safety
/// `state` is a valid, writable state-handle pointer (checked non-NULL by the caller).
pub unsafe fn store_state(i: &mut Instance, func: &str, state: *mut fmi2FMUstate, snap: Snapshot) {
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
pub fn lookup_state(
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

/// Frees `*state`. Two importer mistakes are caught without touching foreign memory: a handle
/// this instance did not issue (logged error, nothing freed), and the handle itself passed
/// instead of a pointer to it (fmusim 0.0.39's `FMIUtil.c`): the registry recognises the
/// address, frees that state and logs a warning, since what was meant is certain.
///
/// # Safety
/// `state` is NULL or the importer's state-handle pointer.
pub unsafe fn free_state(i: &mut Instance, func: &str, state: *mut fmi2FMUstate) -> fmi2Status {
    if state.is_null() {
        return fmi2OK;
    }
    let as_handle = state as fmi2FMUstate;
    if i.saved_states.free(as_handle) {
        i.logger.log(
            fmi2Warning,
            "logStatusWarning",
            &format!("{func}: called with the FMUstate {as_handle:p} itself instead of a pointer to it (FMI 2.0 expects fmi2FMUstate*); that state was freed"),
        );
        return fmi2Warning;
    }
    // SAFETY: `state` is not one of our handles, so it is the importer's handle pointer
    // (non-NULL): we read the cell and, on success, clear it.
    let h = unsafe { *state };
    if h.is_null() {
        return fmi2OK;
    }
    if i.saved_states.free(h) {
        // SAFETY: as above.
        unsafe { *state = std::ptr::null_mut() };
        fmi2OK
    } else {
        i.fail(
            func,
            &format!("FMUstate {h:p} was not issued by this instance (or was already freed); nothing was freed"),
        )
    }
}

/// fmi2GetFMUstate / fmi3GetFMUState: the instance's snapshot into the importer's
/// out-pointer `state` ([`store_state`]).
///
/// # Safety
/// `state` is NULL or the importer's writable state-handle pointer.
pub unsafe fn get_state(i: &mut Instance, func: &str, state: *mut fmi2FMUstate) -> fmi2Status {
    if state.is_null() {
        return i.fail(func, "NULL FMUstate pointer");
    }
    let snap = i.snapshot();
    // SAFETY: `state` is the importer's non-NULL out-pointer (the function contract).
    unsafe { store_state(i, func, state, snap) };
    fmi2OK
}

/// fmi2SetFMUstate / fmi3SetFMUState: restores the state behind `handle`.
pub fn set_state(i: &mut Instance, func: &str, handle: fmi2FMUstate) -> fmi2Status {
    match lookup_state(i, func, handle) {
        Ok(s) => i.restore(&s),
        Err(e) => e,
    }
}

/// The number of serialised bytes of the state `handle` into `size` (NULL: an error).
pub fn serialized_size(
    i: &mut Instance,
    func: &str,
    handle: fmi2FMUstate,
    size: Option<&mut usize>,
) -> fmi2Status {
    let s = match lookup_state(i, func, handle) {
        Ok(s) => s,
        Err(e) => return e,
    };
    match size {
        Some(out) => {
            *out = i.serialize_snapshot(&s).len();
            fmi2OK
        }
        None => i.fail(func, "NULL size pointer"),
    }
}

/// A state from serialised `bytes` into the importer's out-pointer `state`
/// ([`store_state`]); bad bytes change nothing and give an error naming what is wrong.
///
/// # Safety
/// `state` is NULL or the importer's writable state-handle pointer.
pub unsafe fn deserialize_into(
    i: &mut Instance,
    func: &str,
    bytes: Option<&[u8]>,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    let Some(buf) = bytes else {
        return i.fail(func, "NULL byte buffer");
    };
    if state.is_null() {
        return i.fail(func, "NULL FMUstate pointer");
    }
    match i.deserialize_snapshot(buf) {
        Ok(s) => {
            // SAFETY: `state` is the importer's non-NULL out-pointer (the function contract).
            unsafe { store_state(i, func, state, s) };
            fmi2OK
        }
        Err(e) => i.fail(func, &e),
    }
}

/// The importer's array of C strings as owned strings (None where NULL or not UTF-8).
///
/// # Safety
/// Each pointer is NULL or a NUL-terminated string valid for the duration of the call.
pub unsafe fn strings(ptrs: &[*const std::os::raw::c_char]) -> Vec<Option<String>> {
    // SAFETY: see the function contract.
    ptrs.iter().map(|&p| unsafe { string(p) }).collect()
}

/// The serialised bytes of the state `handle` into `buf` (its length must be the size).
pub fn serialize_into(
    i: &mut Instance,
    func: &str,
    handle: fmi2FMUstate,
    buf: Option<&mut [u8]>,
) -> fmi2Status {
    let s = match lookup_state(i, func, handle) {
        Ok(s) => s,
        Err(e) => return e,
    };
    let Some(buf) = buf else {
        return i.fail(func, "NULL byte buffer");
    };
    let data = i.serialize_snapshot(&s);
    if buf.len() != data.len() {
        return i.fail(
            func,
            &format!(
                "buffer of {} bytes; fmi2SerializedFMUstateSize gives {}",
                buf.len(),
                data.len()
            ),
        );
    }
    buf.copy_from_slice(&data);
    fmi2OK
}
