//! The rotor kernel through the Rust API, without the FMU layer: microseconds per internal step
//! of `Rotor::advance` (+ `Rotor::outputs` every communication step of rev/90, as the FMU does),
//! for the UH-60A-size and NASA model rotors of `benches/realtime.rs` at 4 × 20 with the FMU
//! defaults (Peters–He 15, full stall model, radial coupling `Convect`), and a per-phase split
//! measured by switching the phases off one at a time (stall layer → quasi-static table;
//! Peters–He → uniform inflow; attached-flow unsteady terms off). A driver for `perf record` too:
//! `cargo bench --bench kernel -- <n> [moving]` runs the UH-60A case for n communication steps
//! (`ROTOR_KERNEL_SEGMENTS=K` for K segments a blade; `ROTOR_KERNEL_PATH=fmu` for the steps as
//! the FMU makes them).

use rotor_airloads::airfoil::AirfoilTable;
use rotor_airloads::rotor::inflow::{InflowModel, PetersHe, UniformInflow};
use rotor_airloads::rotor::{
    GeometryParams, NasaLangleyTest, Rotor, RotorInputs, RotorOutputs, RotorParams,
};
use std::f64::consts::PI;
use std::time::Instant;

fn table() -> AirfoilTable {
    AirfoilTable::from_str("naca0012.csv", include_str!("../resources/naca0012.csv")).unwrap()
}

fn fmu_defaults(geometry: GeometryParams) -> RotorParams {
    let mut p = RotorParams::nasa_langley(geometry.n_blades, geometry.n_segments);
    p.geometry = geometry;
    p.inflow = InflowModel::PetersHe(PetersHe::new(4));
    p.stall = Some(serde_json::from_str(include_str!("../resources/naca0012_stall.json")).unwrap());
    p
}

fn uh60a() -> (RotorParams, RotorInputs) {
    let g = GeometryParams {
        n_blades: 4,
        n_segments: 20,
        radius: 8.18,
        chord: 0.527,
        root_cutout: 0.2,
        twist: (-16f64).to_radians(),
        ..GeometryParams::nasa_langley(4, 20)
    };
    let inp = RotorInputs {
        omega: 27.0,
        v_inf: 0.23 * 27.0 * 8.18,
        shaft_angle: (-5f64).to_radians(),
        collective: 9f64.to_radians(),
        cyclic_cos: 0.0,
        cyclic_sin: (-6f64).to_radians(),
    };
    (fmu_defaults(g), inp)
}

fn nasa() -> (RotorParams, RotorInputs) {
    let inp = RotorInputs::nasa_langley_test(NasaLangleyTest::Mu023);
    (fmu_defaults(GeometryParams::nasa_langley(4, 20)), inp)
}

/// Wall seconds per internal step over `revs` revolutions (after one revolution of warm-up);
/// `moving`: the collective changes at every communication point.
fn time_per_step(p: &RotorParams, inp: &RotorInputs, revs: f64, moving: bool) -> f64 {
    let r = Rotor::new(p.clone(), table());
    let mut ws = r.workspace();
    let mut st = r.initial_state(inp, 0.0, &mut ws);
    let mut out = RotorOutputs::default();
    let rev = 2.0 * PI / inp.omega;
    let h = rev / 90.0;
    let per_comm = ((inp.omega * h / p.max_azimuth_step).ceil() as usize).max(1);
    let run = |n: usize, st: &mut _, ws: &mut _, out: &mut _| {
        for k in 0..n {
            let mut i = *inp;
            if moving {
                i.collective += 0.01 * (0.3 * k as f64).sin();
            }
            r.advance(&i, st, h, ws).unwrap();
            r.outputs(&i, st, ws, out);
        }
    };
    run(90, &mut st, &mut ws, &mut out);
    let n = (revs * 90.0).round() as usize;
    let t0 = Instant::now();
    run(n, &mut st, &mut ws, &mut out);
    let wall = t0.elapsed().as_secs_f64();
    std::hint::black_box(&out);
    wall / (n * per_comm) as f64
}

/// The fastest of `n` measurements (on a shared machine other work only ever adds time).
fn fastest(mut f: impl FnMut() -> f64, n: usize) -> f64 {
    (0..n).map(|_| f()).fold(f64::INFINITY, f64::min)
}

fn main() {
    let args: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| a != "--bench")
        .collect();
    if let Some(n) = args.first().and_then(|a| a.parse::<usize>().ok()) {
        // Profiling driver: the UH-60A case for n communication steps of 4° (after the initial
        // state), for `perf record` / callgrind; a second argument `moving` changes the
        // collective at every communication point.
        let moving = args.get(1).is_some_and(|a| a == "moving");
        let (mut p, inp) = uh60a();
        // ROTOR_KERNEL_SEGMENTS=K: K segments a blade instead of 20 (what a step costs per
        // section and per step).
        if let Some(k) = std::env::var("ROTOR_KERNEL_SEGMENTS")
            .ok()
            .and_then(|v| v.parse().ok())
        {
            p.geometry.n_segments = k;
        }
        // ROTOR_KERNEL_PATH=fmu: each step as the FMU's fmi2DoStep makes it (the state of record
        // stepped into a scratch state with its start evaluation vouched for, the outputs
        // there checked finite, then accepted; the light evaluation cache), so that a
        // profile is of the FMU's path without its C layer.
        let fmu_path = std::env::var("ROTOR_KERNEL_PATH").is_ok_and(|v| v == "fmu");
        let r = Rotor::new(p, table());
        let mut ws = r.workspace();
        let mut st = r.initial_state(&inp, 0.0, &mut ws);
        let mut out = RotorOutputs::default();
        let h = 2.0 * PI / inp.omega / 90.0;
        let mut spare = st.clone();
        if fmu_path {
            ws.keep_only_vouched_evaluations();
        }
        let t0 = Instant::now();
        for k in 0..n {
            let mut i = inp;
            if moving {
                i.collective += 0.01 * (0.3 * k as f64).sin();
            }
            if fmu_path {
                if k > 0 {
                    r.advance_into_vouched(&i, &st, &mut spare, h, &mut ws)
                        .unwrap();
                } else {
                    r.advance_into(&i, &st, &mut spare, h, &mut ws).unwrap();
                }
                r.outputs(&i, &spare, &mut ws, &mut out);
                let s = &out.sections;
                assert!([&s.cl, &s.cm, &s.f_normal, &s.f_inplane]
                    .iter()
                    .all(|c| rotor_airloads::rotor::all_finite(c)));
                std::mem::swap(&mut st, &mut spare);
            } else {
                r.advance(&i, &mut st, h, &mut ws).unwrap();
                r.outputs(&i, &st, &mut ws, &mut out);
            }
        }
        let wall = t0.elapsed().as_secs_f64();
        println!(
            "{n} steps, {:.2} us per step, CT {:.6e}",
            wall / n as f64 * 1e6,
            out.ct
        );
        return;
    }
    println!("kernel benchmark (Rust API, one core; fastest of 5 runs of 20 revolutions)");
    println!(
        "section kernel instruction set on this CPU: {}",
        rotor_airloads::rotor::kernel_instruction_set()
    );
    println!(
        "{:<34} {:>9} {:>14} {:>12} {:>12} {:>12} {:>12}",
        "case", "max step", "us/step", "stall layer", "Peters-He", "unsteady", "rest"
    );
    for (name, (p0, inp)) in [
        ("UH-60A size 4x20", uh60a()),
        ("NASA model rotor 4x20", nasa()),
    ] {
        for (deg, moving) in [(4.0f64, false), (2.0, false), (4.0, true)] {
            let mut p = p0.clone();
            p.max_azimuth_step = deg.to_radians();
            let full = fastest(|| time_per_step(&p, &inp, 20.0, moving), 5);
            let mut q = p.clone();
            q.stall = None;
            let no_stall = fastest(|| time_per_step(&q, &inp, 20.0, moving), 5);
            let mut u = p.clone();
            u.inflow = InflowModel::Uniform(UniformInflow::default());
            let uniform = fastest(|| time_per_step(&u, &inp, 20.0, moving), 5);
            let mut a = q.clone();
            a.unsteady_sections = false;
            let quasi = fastest(|| time_per_step(&a, &inp, 20.0, moving), 5);
            println!(
                "{:<34} {:>7.0}°{} {:>14.2} {:>12.2} {:>12.2} {:>12.2} {:>12.2}",
                name,
                deg,
                if moving { "*" } else { " " },
                full * 1e6,
                (full - no_stall) * 1e6,
                (full - uniform) * 1e6,
                (no_stall - quasi) * 1e6,
                quasi * 1e6,
            );
        }
    }
    println!("(* = the collective changes at every communication point; the phase columns are the");
    println!(
        " time saved by switching that phase off: stall layer -> quasi-static table, Peters-He"
    );
    println!(
        " -> uniform inflow, attached-flow unsteady terms off (without stall); rest = kinematics,"
    );
    println!(" table look-up, loads, totals and the integrator of the quasi-steady uniform-inflow rotor)");
}
