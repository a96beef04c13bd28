//! Log text that a master can read: numbers in their shortest exact form, in scientific notation
//! outside [10⁻⁴, 10⁹) (1e308 is "1e308", not 309 digits), and long messages cut in the middle
//! (a 100 kB string set by a master is not echoed in full; the reason at the end stays).

use std::fmt;

/// A number as log text: `{}` of Rust (shortest round-trip) within [10⁻⁴, 10⁹) and zero, `{:e}`
/// outside; NaN and ±inf as Rust writes them.
#[derive(Debug, Clone, Copy)]
pub struct Num(pub f64);

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let a = self.0.abs();
        if !self.0.is_finite() || a == 0.0 || (1e-4..1e9).contains(&a) {
            write!(f, "{}", self.0)
        } else {
            write!(f, "{:e}", self.0)
        }
    }
}

/// The longest log message passed to the importer, in characters.
pub const MAX_MESSAGE: usize = 1000;

/// `msg` cut to at most [`MAX_MESSAGE`] characters: its start and end, with the number of
/// characters left out between them.
pub fn cut(msg: &str) -> std::borrow::Cow<'_, str> {
    let n = msg.chars().count();
    if n <= MAX_MESSAGE {
        return msg.into();
    }
    let (head, tail) = (MAX_MESSAGE * 6 / 10, MAX_MESSAGE * 3 / 10);
    let start: String = msg.chars().take(head).collect();
    let end: String = msg.chars().skip(n - tail).collect();
    format!(
        "{start} [... {} characters left out ...] {end}",
        n - head - tail
    )
    .into()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_compact_and_exact() {
        for (x, want) in [
            (1e308, "1e308"),
            (-1e308, "-1e308"),
            (1e-300, "1e-300"),
            (5e-324, "5e-324"),
            (0.001, "0.001"),
            (1e-5, "1e-5"),
            (123.25, "123.25"),
            (0.0, "0"),
            (2.5e9, "2.5e9"),
            (f64::INFINITY, "inf"),
            (f64::NAN, "NaN"),
        ] {
            let s = Num(x).to_string();
            assert_eq!(s, want);
            if x.is_finite() {
                assert_eq!(s.parse::<f64>().unwrap(), x, "round trip");
            }
        }
    }

    #[test]
    fn long_messages_are_cut_in_the_middle() {
        let long = format!("fmi2SetString: '{}': no such file", "x".repeat(100_000));
        let c = cut(&long);
        assert!(c.chars().count() < MAX_MESSAGE + 60, "{}", c.len());
        assert!(c.starts_with("fmi2SetString: 'xxx"));
        assert!(c.ends_with("': no such file"));
        assert!(c.contains("characters left out"));
        assert_eq!(cut("short"), "short");
    }
}
