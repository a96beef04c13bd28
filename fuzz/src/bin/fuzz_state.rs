//! FMU-state bytes, structure-aware mutations of current-version states or raw bytes: refused
//! with fmi2Error, or restored and stepped with every Real finite
//! ([`rotor_airloads_fuzz::harness::state_case`]).
fn main() {
    afl::fuzz!(|data: &[u8]| {
        rotor_airloads_fuzz::harness::state_case(data);
    });
}
