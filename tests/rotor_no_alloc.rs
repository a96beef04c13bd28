//! No allocation per internal step (the project's hot-path rule): after a warm-up that sizes
//! the workspace's buffers, `Rotor::advance` and `Rotor::outputs` with the FMU defaults in
//! stall (μ 0.35, 16°: reverse flow, the secondary pulse, the vortex convection, the batched
//! filter transitions) and with inputs changing at every communication point make no heap
//! allocation at all; neither does a co-simulation step through the FMU's C API (fmi2SetReal of
//! the collective, fmi2DoStep, fmi2GetReal of the thrust and every section's CL). Counted by
//! `allocation-counter` (a counting global allocator in this test binary only).

mod common;

use common::capi::{Fmu, FORWARD_FLIGHT};
use rotor_airloads::fmi2::exports::{fmi2GetReal, fmi2SetReal};
use rotor_airloads::fmi2::ffi::fmi2OK;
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

#[test]
fn a_cosimulation_step_through_the_fmu_does_not_allocate() {
    let fmu = Fmu::new("no_alloc");
    fmu.init(FORWARD_FLIGHT);
    let collective = [fmu.vr("collective")];
    let mut outs = vec![fmu.vr("thrust")];
    outs.extend(
        fmu.table
            .vars
            .iter()
            .filter(|v| v.name.starts_with("CL["))
            .map(|v| v.vr),
    );
    assert!(outs.len() > 40, "{} outputs", outs.len());
    let mut values = vec![0.0; outs.len()];
    let h = 2.0 * PI / fmu.get("Omega") / 90.0;
    let run = |from: usize, n: usize, values: &mut [f64]| {
        for k in from..from + n {
            let c = 0.2 + 0.01 * (0.3 * k as f64).sin();
            assert_eq!(fmi2SetReal(fmu.c, collective.as_ptr(), 1, &c), fmi2OK);
            assert_eq!(fmu.step(k as f64 * h, h), fmi2OK);
            let status = fmi2GetReal(fmu.c, outs.as_ptr(), outs.len(), values.as_mut_ptr());
            assert_eq!(status, fmi2OK);
        }
    };
    run(0, 10, &mut values);
    let info = allocation_counter::measure(|| run(10, 180, &mut values));
    let n = info.count_total;
    assert_eq!(n, 0, "{n} allocations in 180 co-simulation steps");
    assert!(values[0] > 0.0, "thrust {}", values[0]);
}
