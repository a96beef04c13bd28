//! Forward-flight figures of the rotor with given stall-parameter files, for the before/after
//! table of docs/model.md §5: the NASA Langley model rotor (4 blades, 20 segments, Peters–He 15
//! states, radial coupling `Convect`: the FMU defaults) at the μ 0.15, 0.23 and 0.35 test points
//! (measured controls) and the high-thrust pitch law (μ 0.15, θ_0 16.01°). Six revolutions in
//! 4° steps; means over the last revolution of C_T, power and the hub moments, and the extremes
//! of the section C_L and C_M over it. Usage:
//!
//! ```text
//! cargo run --release --example rotor_stall_table -- resources/naca0012_stall.json [more.json]
//! ```

use rotor_airloads::airfoil::AirfoilTable;
use rotor_airloads::rotor::inflow::{InflowModel, PetersHe};
use rotor_airloads::rotor::{NasaLangleyTest, Rotor, RotorInputs, RotorOutputs, RotorParams};
use rotor_airloads::section::StallParams;
use std::f64::consts::PI;

fn main() {
    let files: Vec<String> = std::env::args().skip(1).collect();
    if files.is_empty() {
        eprintln!("usage: rotor_stall_table PARAMS.json [PARAMS.json ...]");
        std::process::exit(2);
    }
    let root = env!("CARGO_MANIFEST_DIR");
    let table = AirfoilTable::from_file(std::path::Path::new(&format!(
        "{root}/resources/naca0012.csv"
    )))
    .expect("the shipped table");
    let cases = [
        (
            "μ 0.15",
            RotorInputs::nasa_langley_test(NasaLangleyTest::Mu015),
        ),
        (
            "μ 0.23",
            RotorInputs::nasa_langley_test(NasaLangleyTest::Mu023),
        ),
        (
            "μ 0.35",
            RotorInputs::nasa_langley_test(NasaLangleyTest::Mu035),
        ),
        ("high-thrust law", RotorInputs::high_thrust_pitch_law()),
    ];
    println!("| case | stall parameters | C_T | power (kW) | hub roll (N m) | hub pitch (N m) | C_L max | C_L min | C_M max | C_M min |");
    println!("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |");
    for (name, inp) in &cases {
        for f in &files {
            let text = std::fs::read_to_string(f).unwrap_or_else(|e| panic!("{f}: {e}"));
            let stall: StallParams =
                serde_json::from_str(&text).unwrap_or_else(|e| panic!("{f}: {e}"));
            let mut p = RotorParams::nasa_langley(4, 20);
            p.inflow = InflowModel::PetersHe(PetersHe::new(4));
            p.stall = Some(stall);
            let rotor = Rotor::new(p, table.clone());
            let mut ws = rotor.workspace();
            let mut st = rotor.initial_state(inp, 0.0, &mut ws);
            let mut out = RotorOutputs::default();
            let per_rev = 90;
            let h = 2.0 * PI / inp.omega / per_rev as f64;
            let (mut ct, mut pw, mut roll, mut pitch) = (0.0, 0.0, 0.0, 0.0);
            let (mut clmax, mut clmin, mut cmmax, mut cmmin) =
                (f64::MIN, f64::MAX, f64::MIN, f64::MAX);
            let revs = 6;
            for k in 0..revs * per_rev {
                rotor.advance(inp, &mut st, h, &mut ws).expect("step");
                rotor.outputs(inp, &st, &mut ws, &mut out);
                if k >= (revs - 1) * per_rev {
                    ct += out.ct;
                    pw += out.power;
                    roll += out.hub_roll;
                    pitch += out.hub_pitch;
                    for (&cl, &cm) in out.sections.cl.iter().zip(&out.sections.cm) {
                        clmax = clmax.max(cl);
                        clmin = clmin.min(cl);
                        cmmax = cmmax.max(cm);
                        cmmin = cmmin.min(cm);
                    }
                }
            }
            let n = per_rev as f64;
            println!(
                "| {name} | `{}` | {:.5} | {:.2} | {:.1} | {:.1} | {clmax:.3} | {clmin:.3} | {cmmax:.3} | {cmmin:.3} |",
                std::path::Path::new(f).file_name().unwrap().to_string_lossy(),
                ct / n,
                pw / n / 1e3,
                roll / n,
                pitch / n
            );
        }
    }
}
