//! Airfoil-table parser: any bytes give a table with finite coefficients or an error with file
//! and line ([`rotor_airloads_fuzz::harness::table_case`]).
fn main() {
    afl::fuzz!(|data: &[u8]| {
        rotor_airloads_fuzz::harness::table_case(data);
    });
}
