//! The FMU states an instance has handed out (fmi2GetFMUstate, fmi2DeSerializeFMUstate).
//!
//! A state handle (`fmi2FMUstate`) is the address of a boxed [`Snapshot`](crate::fmi2::instance::Snapshot) that the instance owns
//! here. Every call that receives a handle looks it up in this registry instead of dereferencing
//! it, so a handle the instance never issued — a stale one, one of another instance, or the state
//! passed where FMI 2.0 expects a pointer to it (Reference-FMUs' `fmusim` 0.0.39 does that in
//! fmi2FreeFMUstate) — is recognised and refused, and foreign memory is never read or freed.
//! States still registered when the instance is freed are freed with it (FMI 2.0 §2.1.8: a
//! state belongs to the instance that made it).

use super::ffi::fmi2FMUstate;
use std::collections::HashMap;

/// Generic over the saved type (the instance's `Snapshot`) so that this file sits below the
/// instance in the layers.
pub struct StateRegistry<Snapshot> {
    states: HashMap<usize, Box<Snapshot>>,
}

impl<Snapshot> Default for StateRegistry<Snapshot> {
    fn default() -> Self {
        StateRegistry {
            states: HashMap::new(),
        }
    }
}

impl<Snapshot> StateRegistry<Snapshot> {
    fn key(handle: fmi2FMUstate) -> usize {
        handle as usize
    }

    /// Stores `snap` and returns its new handle.
    pub fn issue(&mut self, snap: Snapshot) -> fmi2FMUstate {
        let b = Box::new(snap);
        let handle = &*b as *const Snapshot as fmi2FMUstate;
        self.states.insert(Self::key(handle), b);
        handle
    }

    /// Whether `handle` is a live state of this instance (NULL never is).
    pub fn contains(&self, handle: fmi2FMUstate) -> bool {
        self.states.contains_key(&Self::key(handle))
    }

    pub fn get(&self, handle: fmi2FMUstate) -> Option<&Snapshot> {
        self.states.get(&Self::key(handle)).map(|b| &**b)
    }

    /// Overwrites the live state `handle` in place (its address, and so the handle, stay);
    /// gives `snap` back if this instance did not issue `handle`.
    pub fn replace(&mut self, handle: fmi2FMUstate, snap: Snapshot) -> Result<(), Snapshot> {
        match self.states.get_mut(&Self::key(handle)) {
            Some(b) => {
                **b = snap;
                Ok(())
            }
            None => Err(snap),
        }
    }

    /// Frees the live state `handle`; false if this instance did not issue it.
    pub fn free(&mut self, handle: fmi2FMUstate) -> bool {
        self.states.remove(&Self::key(handle)).is_some()
    }

    pub fn len(&self) -> usize {
        self.states.len()
    }

    pub fn is_empty(&self) -> bool {
        self.states.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::fmi2::instance::Snapshot;

    fn snap() -> Snapshot {
        use crate::fmi2::instance::{Instance, Logger};
        let logger = Logger::new(None, std::ptr::null_mut(), "registry", false);
        Instance::new("registry", logger, Err("no resources in this test".into())).snapshot()
    }

    #[test]
    fn only_issued_handles_are_known() {
        let mut r = StateRegistry::<Snapshot>::default();
        let h = r.issue(snap());
        assert!(r.contains(h) && r.get(h).is_some());
        assert!(!r.contains(std::ptr::null_mut()));
        // A pointer to the handle (what a master passes to fmi2FreeFMUstate) is not a handle.
        let mut cell = h;
        let p = &mut cell as *mut fmi2FMUstate as fmi2FMUstate;
        assert!(!r.contains(p) && !r.free(p));
        let s2 = snap();
        assert!(r.replace(h, s2).is_ok());
        assert!(r.free(h));
        assert!(!r.contains(h) && !r.free(h), "a freed handle is unknown");
        assert!(r.is_empty());
    }
}
