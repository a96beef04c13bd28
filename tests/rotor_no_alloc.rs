//! No allocation per internal step (the project's hot-path rule): after a warm-up that sizes
//! the workspace's buffers, `Rotor::advance` and `Rotor::outputs` with the FMU defaults in
//! stall (μ 0.35, 16°: reverse flow, the secondary pulse, the vortex convection, the batched
//! filter transitions) and with inputs changing at every communication point make no heap
//! allocation at all. Counted by `allocation-counter` (a counting global allocator in this
//! test binary only).

mod common;

use rotor_airloads::rotor::{NasaLangleyTest, Rotor, RotorInputs, RotorOutputs};
use std::f64::consts::PI;

#[test]
fn advancing_the_rotor_does_not_allocate() {
    let r = Rotor::new(common::fmu_default_params(20), common::naca0012());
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
        // Two revolutions: every section passes reverse flow, stall and the pulse.
        let info = allocation_counter::measure(|| run(10, 180, &mut ws, &mut st, &mut out));
        let n = info.count_total;
        assert_eq!(n, 0, "moving inputs {moving}: {n} allocations in 180 steps");
    }
}
