//! C-API call sequences: statuses within OK..Error, every Real finite after every successful
//! step ([`rotor_airloads_fuzz::harness::calls_case`]).
fn main() {
    afl::fuzz!(|data: &[u8]| {
        rotor_airloads_fuzz::harness::calls_case(data);
    });
}
