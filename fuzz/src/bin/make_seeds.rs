//! Writes the fuzz seeds of the current state format: `make_seeds DIR` (fuzz/run.sh calls it).
fn main() {
    let dir = std::env::args().nth(1).unwrap_or_else(|| "out/seeds".into());
    let n = rotor_airloads_fuzz::harness::write_seeds(std::path::Path::new(&dir))
        .expect("writing the seeds");
    println!("{n} seeds in {dir}");
}
