//! Test helpers shared by the integration tests.

use std::path::PathBuf;
use std::process::Command;
use std::sync::OnceLock;

/// The packaged default FMU: `ROTOR_AIRLOADS_FMU` if set (the test script packages first), else
/// `target/fmu/RotorAirloads.fmu`, freshly packaged with fmu-pack so that it is never stale.
#[allow(dead_code)]
pub fn fmu_path() -> PathBuf {
    static PATH: OnceLock<PathBuf> = OnceLock::new();
    PATH.get_or_init(|| {
        if let Ok(p) = std::env::var("ROTOR_AIRLOADS_FMU") {
            return PathBuf::from(p);
        }
        let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
        let p = root.join("target/fmu/RotorAirloads.fmu");
        {
            let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
            let st = Command::new(cargo)
                .current_dir(&root)
                .args(["run", "--release", "-p", "fmu-pack"])
                .status()
                .expect("run fmu-pack");
            assert!(st.success(), "fmu-pack failed");
        }
        p
    })
    .clone()
}
pub mod capi;
