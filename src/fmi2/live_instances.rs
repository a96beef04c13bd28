//! The instances this library has created and not yet freed, for the C boundary.
//!
//! A component handle (`fmi2Component`) is an opaque number that this registry issued, never the
//! address of the instance: every export looks the handle up here first and only then touches
//! the instance, so a master's misuse — a second `fmi2FreeInstance`, a call after the free, a
//! pointer this library never returned — is recognised and refused instead of dereferencing
//! memory that is not (or no longer) an instance. Handles are never reused (a 64-bit counter),
//! so a stale handle cannot alias an instance created later at the same address.
//!
//! Thread-safe: the map sits behind a read-write lock that is held only for the look-up; the
//! instance itself is behind its own mutex, taken with `try_lock`, so two threads calling into
//! one instance at once (which FMI 2.0 §2.1.5 forbids) get a refusal instead of a data race,
//! and a free that races a call on the same instance waits for nothing and frees nothing early
//! (the call holds a reference count). Calls on different instances never wait for each other.
//! One look-up per call: a read lock, a B-tree search among the live handles, a reference count
//! and a mutex (`cargo bench --bench realtime` measures it, docs/reliability.md).
//!
//! Generic over the instance type, so that each C ABI (FMI 2.0, FMI 3.0) keeps its own registry
//! of its own instances.

use std::collections::BTreeMap;
use std::os::raw::c_void;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex, RwLock, TryLockError};

/// Why a handle was refused.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Refusal {
    /// NULL, never issued by this registry, or already freed.
    Unknown,
    /// Another call on the same instance is in progress (in another thread, or re-entered from
    /// the importer's logger).
    Busy,
}

impl Refusal {
    pub fn describe(self) -> &'static str {
        match self {
            Refusal::Unknown => "not an instance of this FMU (NULL, never instantiated, or already freed)",
            Refusal::Busy => "another call on this instance is still in progress (FMI forbids concurrent calls on one instance)",
        }
    }
}

/// Step between issued handles: they look like aligned addresses to a debugger and a master that
/// prints them, and the low bits of a handle are never set.
const HANDLE_STRIDE: usize = 16;

pub struct LiveRegistry<T> {
    live: RwLock<BTreeMap<usize, Arc<Mutex<T>>>>,
    next: AtomicUsize,
}

impl<T> Default for LiveRegistry<T> {
    fn default() -> Self {
        Self::new()
    }
}

impl<T> LiveRegistry<T> {
    pub const fn new() -> Self {
        Self::starting_at(1)
    }

    /// A registry whose first handle is number `first`: another C API's registry (FMI 3.0)
    /// starts far above this one's, so that a handle of one is never live in the other.
    pub const fn starting_at(first: usize) -> Self {
        LiveRegistry {
            live: RwLock::new(BTreeMap::new()),
            next: AtomicUsize::new(first),
        }
    }

    /// Registers `t` and returns its new handle (never NULL, never one issued before).
    pub fn insert(&self, t: T) -> *mut c_void {
        let id = self.next.fetch_add(1, Ordering::Relaxed);
        let key = id.wrapping_mul(HANDLE_STRIDE);
        let entry = Arc::new(Mutex::new(t));
        self.live
            .write()
            .unwrap_or_else(|e| e.into_inner())
            .insert(key, entry);
        key as *mut c_void
    }

    fn find(&self, handle: *mut c_void) -> Option<Arc<Mutex<T>>> {
        let key = handle as usize;
        if key == 0 {
            return None;
        }
        self.live
            .read()
            .unwrap_or_else(|e| e.into_inner())
            .get(&key)
            .cloned()
    }

    /// Runs `f` on the live instance behind `handle`; the handle is only ever used as a key.
    pub fn with<R>(&self, handle: *mut c_void, f: impl FnOnce(&mut T) -> R) -> Result<R, Refusal> {
        let entry = self.find(handle).ok_or(Refusal::Unknown)?;
        let mut guard = match entry.try_lock() {
            Ok(g) => g,
            // A panic is caught inside the call (the guard of the exports), so a poisoned mutex
            // only means an earlier call unwound through it; the instance was put in its Error
            // state there.
            Err(TryLockError::Poisoned(p)) => p.into_inner(),
            Err(TryLockError::WouldBlock) => return Err(Refusal::Busy),
        };
        Ok(f(&mut guard))
    }

    /// Unregisters `handle` and hands its instance back to be dropped; `Unknown` for a handle
    /// that is not live (a second free), `Busy` while a call on it is in progress (the instance
    /// then stays registered: the master's free is refused, not deferred).
    pub fn remove(&self, handle: *mut c_void) -> Result<T, Refusal> {
        let key = handle as usize;
        let mut live = self.live.write().unwrap_or_else(|e| e.into_inner());
        let entry = live.remove(&key).ok_or(Refusal::Unknown)?;
        match Arc::try_unwrap(entry) {
            Ok(m) => Ok(m.into_inner().unwrap_or_else(|e| e.into_inner())),
            Err(entry) => {
                live.insert(key, entry);
                Err(Refusal::Busy)
            }
        }
    }

    /// Whether `handle` is a live instance.
    pub fn contains(&self, handle: *mut c_void) -> bool {
        self.find(handle).is_some()
    }

    /// Number of live instances.
    pub fn len(&self) -> usize {
        self.live.read().unwrap_or_else(|e| e.into_inner()).len()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_live_handles_reach_their_instance() {
        let r = LiveRegistry::<u32>::new();
        let a = r.insert(7);
        let b = r.insert(8);
        assert_ne!(a, b);
        assert_eq!(r.with(a, |x| *x), Ok(7));
        assert_eq!(r.with(b, |x| *x), Ok(8));
        // NULL, a foreign pointer, a misaligned neighbour of a handle: unknown.
        let mut local = 0u64;
        for p in [
            std::ptr::null_mut(),
            &mut local as *mut u64 as *mut c_void,
            (a as usize + 1) as *mut c_void,
        ] {
            assert_eq!(r.with(p, |x| *x), Err(Refusal::Unknown));
        }
        assert_eq!(r.remove(a), Ok(7));
        assert_eq!(
            r.remove(a),
            Err(Refusal::Unknown),
            "a second free is refused"
        );
        assert_eq!(r.with(a, |x| *x), Err(Refusal::Unknown), "use after free");
        // Handles are not reused: a new instance never gets the freed handle.
        let c = r.insert(9);
        assert_ne!(c, a);
        assert_eq!(r.with(a, |x| *x), Err(Refusal::Unknown));
        assert_eq!(r.len(), 2);
    }

    /// A call re-entering the same instance (a logger that calls back, or a second thread) is
    /// refused, and so is freeing it during a call; other instances stay usable meanwhile.
    #[test]
    fn a_busy_instance_is_refused_not_shared() {
        let r = LiveRegistry::<u32>::new();
        let a = r.insert(1);
        let b = r.insert(2);
        let inner = r.with(a, |_| {
            (
                r.with(a, |x| *x),
                r.remove(a).map(|_| ()),
                r.with(b, |x| *x),
            )
        });
        assert_eq!(inner, Ok((Err(Refusal::Busy), Err(Refusal::Busy), Ok(2))));
        assert!(
            r.contains(a),
            "the refused free left the instance registered"
        );
        assert_eq!(r.remove(a), Ok(1));
    }

    #[test]
    fn concurrent_instances_in_threads() {
        let r = std::sync::Arc::new(LiveRegistry::<u64>::new());
        let threads: Vec<_> = (0..8)
            .map(|k| {
                let r = r.clone();
                std::thread::spawn(move || {
                    for n in 0..200u64 {
                        let h = r.insert(k * 1000 + n);
                        assert_eq!(r.with(h, |x| *x), Ok(k * 1000 + n));
                        assert_eq!(r.remove(h), Ok(k * 1000 + n));
                        assert_eq!(r.remove(h), Err(Refusal::Unknown));
                    }
                })
            })
            .collect();
        for t in threads {
            t.join().unwrap();
        }
        assert!(r.is_empty());
    }
}
