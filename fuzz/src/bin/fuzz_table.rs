//! Airfoil-table parser: any bytes must give a table or an error with file and line, no panic.
fn main() {
    afl::fuzz!(|data: &[u8]| {
        let text = String::from_utf8_lossy(data);
        match rotor_airloads::airfoil::AirfoilTable::from_str("f.csv", &text) {
            Ok(t) => {
                for k in 0..16 {
                    let c = t.coeffs(-3.2 + 0.4 * k as f64, 0.3);
                    assert!(c.cl.is_finite() && c.cd.is_finite() && c.cm.is_finite());
                }
            }
            Err(e) => assert!(e.line <= text.lines().count() && !e.message.is_empty()),
        }
    });
}
