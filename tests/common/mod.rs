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

/// The packaged default FMI 3.0 FMU: `ROTOR_AIRLOADS_FMU3` if set (the test script packages
/// first), else `target/fmu/RotorAirloads-fmi3.fmu`, freshly packaged with
/// `fmu-pack --fmi-version 3`.
#[allow(dead_code)]
pub fn fmu3_path() -> PathBuf {
    static PATH: OnceLock<PathBuf> = OnceLock::new();
    PATH.get_or_init(|| {
        if let Ok(p) = std::env::var("ROTOR_AIRLOADS_FMU3") {
            return PathBuf::from(p);
        }
        let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
        let st = Command::new(cargo)
            .current_dir(&root)
            .args([
                "run",
                "--release",
                "-p",
                "fmu-pack",
                "--",
                "--fmi-version",
                "3",
            ])
            .status()
            .expect("run fmu-pack");
        assert!(st.success(), "fmu-pack failed");
        root.join("target/fmu/RotorAirloads-fmi3.fmu")
    })
    .clone()
}

pub mod capi;

/// The shipped NACA 0012 table (the FMU's default airfoil).
#[allow(dead_code)]
pub fn naca0012() -> rotor_airloads::airfoil::AirfoilTable {
    rotor_airloads::airfoil::AirfoilTable::from_str(
        "naca0012.csv",
        include_str!("../../resources/naca0012.csv"),
    )
    .unwrap()
}

/// The FMU defaults on the NASA model rotor with K segments per blade: Peters–He 15 states, the
/// FMU's stall parameters (`naca0012_stall.json`, the section defaults: the whole stall model),
/// radial coupling `Convect`.
#[allow(dead_code)]
pub fn fmu_default_params(segments: usize) -> rotor_airloads::rotor::RotorParams {
    use rotor_airloads::rotor::inflow::{InflowModel, PetersHe};
    let mut p = rotor_airloads::rotor::RotorParams::nasa_langley(4, segments);
    p.inflow = InflowModel::PetersHe(PetersHe::new(4));
    p.stall =
        Some(serde_json::from_str(include_str!("../../resources/naca0012_stall.json")).unwrap());
    p
}
