//! Helpers shared by the fuzz targets: an FMU instance made through the crate's own C exports.

use rotor_airloads::fmi2::exports::*;
use rotor_airloads::fmi2::ffi::*;
use rotor_airloads::fmi2::model_description::guid;
use rotor_airloads::fmi2::variables::Config;
use std::ffi::CString;

pub fn instantiate() -> fmi2Component {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../resources");
    let uri = CString::new(url::Url::from_directory_path(dir.canonicalize().unwrap()).unwrap().to_string()).unwrap();
    let g = CString::new(guid(Config::built_in())).unwrap();
    let n = CString::new("fuzz").unwrap();
    // No callbacks: messages are dropped; statuses are what the targets check.
    fmi2Instantiate(n.as_ptr(), fmi2CoSimulation, g.as_ptr(), uri.as_ptr(), std::ptr::null(), 0, 0)
}

/// A panic caught by the FMU's guard is reported as fmi2Error with a log line; to let the
/// fuzzer see it, the targets abort on any status outside OK..Error.
pub fn check(st: fmi2Status) {
    if st > fmi2Error {
        std::process::abort();
    }
}
