//! Section-model benchmark: µs per output step of `section --stall on` (the McAlister 10022
//! motion, 5 cycles × 720 steps, 8 wake states) with the shipped NACA 0012 parameters, and with
//! the same parameters without the leading-edge vortex (the cost of the vortex states).
//! `cargo bench --bench section_stall`. Median of 15 runs after 3 warm-up runs.
use rotor_airloads::airfoil::AirfoilTable;
use rotor_airloads::section::oscillating::{run, Motion};
use rotor_airloads::section::{Section, StallParams};
use std::time::Instant;

fn main() {
    let table =
        AirfoilTable::from_str("naca0012.csv", include_str!("../resources/naca0012.csv")).unwrap();
    let shipped: StallParams =
        serde_json::from_str(include_str!("../resources/naca0012_stall.json")).unwrap();
    let motion = Motion::pitch(12f64.to_radians(), 9.9f64.to_radians(), 0.098);
    let (cycles, spc) = (5, 720);
    println!(
        "section --stall on, McAlister 10022 motion, {cycles} cycles x {spc} steps, 8 wake states"
    );
    for (what, p) in [
        ("shipped parameters", shipped.clone()),
        (
            "shipped, vortex off",
            StallParams {
                lev: false,
                ..shipped.clone()
            },
        ),
        ("attached flow (stall off)", shipped),
    ] {
        let mut s = Section::from_table(table.clone(), 0.301, 0.25, 8);
        if !what.starts_with("attached") {
            s.stall = Some(p);
        }
        let mut times = Vec::new();
        for i in 0..18 {
            let t = Instant::now();
            let rows = run(&s, &motion, cycles, spc);
            std::hint::black_box(&rows);
            if i >= 3 {
                times.push(t.elapsed().as_secs_f64());
            }
        }
        times.sort_by(f64::total_cmp);
        let per = times[times.len() / 2] / (cycles * spc) as f64 * 1e6;
        println!("  {what:28} {per:6.2} us/step");
    }
}
