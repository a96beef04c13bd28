//! No allocation per internal step (the project's hot-path rule): after a warm-up that sizes
//! the workspace's buffers, `Rotor::advance` and `Rotor::outputs` with the FMU defaults in
//! stall (μ 0.35, 16°: reverse flow, the secondary pulse, the vortex convection, the batched
//! filter transitions) and with inputs changing at every communication point make no heap
//! allocation at all. Counted by a global allocator that wraps the system one (this test
//! binary only).

use rotor_airloads::airfoil::AirfoilTable;
use rotor_airloads::rotor::inflow::{InflowModel, PetersHe};
use rotor_airloads::rotor::{NasaLangleyTest, Rotor, RotorInputs, RotorOutputs, RotorParams};
use std::alloc::{GlobalAlloc, Layout, System};
use std::f64::consts::PI;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

struct Counting;

static COUNTING: AtomicBool = AtomicBool::new(false);
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

// SAFETY: forwards every call to the system allocator unchanged; only counts.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTING.load(Ordering::Relaxed) {
            ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        }
        // SAFETY: the caller's contract is passed on unchanged.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: as above.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        if COUNTING.load(Ordering::Relaxed) {
            ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        }
        // SAFETY: as above.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn advancing_the_rotor_does_not_allocate() {
    let table =
        AirfoilTable::from_str("naca0012.csv", include_str!("../resources/naca0012.csv")).unwrap();
    let mut p = RotorParams::nasa_langley(4, 20);
    p.inflow = InflowModel::PetersHe(PetersHe::new(4));
    p.stall =
        Some(serde_json::from_str(include_str!("../resources/naca0012_rotor_stall.json")).unwrap());
    let r = Rotor::new(p, table);
    let base = RotorInputs {
        collective: 16f64.to_radians(),
        ..RotorInputs::nasa_langley_test(NasaLangleyTest::Mu035)
    };
    for moving in [false, true] {
        let inputs = |k: usize| RotorInputs {
            collective: base.collective
                + if moving {
                    0.01 * (0.3 * k as f64).sin()
                } else {
                    0.0
                },
            ..base
        };
        let mut ws = r.workspace();
        let mut st = r.initial_state(&base, 0.0, &mut ws);
        let mut out = RotorOutputs::default();
        let h = 2.0 * PI / base.omega / 90.0;
        let run = |from: usize, n: usize, ws: &mut _, st: &mut _, out: &mut _| {
            for k in from..from + n {
                r.advance(&inputs(k), st, h, ws).unwrap();
                r.outputs(&inputs(k), st, ws, out);
            }
        };
        run(0, 10, &mut ws, &mut st, &mut out);
        ALLOCATIONS.store(0, Ordering::Relaxed);
        COUNTING.store(true, Ordering::Relaxed);
        // Two revolutions: every section passes reverse flow, stall and the pulse.
        run(10, 180, &mut ws, &mut st, &mut out);
        COUNTING.store(false, Ordering::Relaxed);
        let n = ALLOCATIONS.load(Ordering::Relaxed);
        assert_eq!(n, 0, "moving inputs {moving}: {n} allocations in 180 steps");
    }
}
