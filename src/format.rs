//! Numbers as text: the crate's number formatters, on the lowest floor (it
//! imports nothing of the crate), so that every floor above (params, the
//! analysis, the outputs, the workbench) writes a number by the same rule.
//! Three rules, different on purpose:
//! - [`sig3`]: a quantity for people, three significant digits (reports,
//!   tables, the workbench's readouts);
//! - [`short`]: a grid value, six significant digits at most (sweep axes);
//! - [`real`]: the shortest text that reads back to the same f64 (TOML, the
//!   value a field holds).

/// A number to three significant digits, without exponent for everyday sizes.
pub fn sig3(x: f64) -> String {
    // -0.0 (e.g. a force component times cos 90°) reads as 0
    let x = if x == 0.0 { 0.0 } else { x };
    let a = x.abs();
    if a != 0.0 && !(1e-3..1e6).contains(&a) {
        format!("{x:.2e}")
    } else if a >= 100.0 {
        format!("{x:.0}")
    } else if a >= 10.0 {
        format!("{x:.1}")
    } else if a >= 1.0 {
        format!("{x:.2}")
    } else {
        format!("{x:.3}")
    }
}

/// A grid value for people: six significant digits at most (1.48667, 90).
pub fn short(x: f64) -> String {
    let v: f64 = format!("{x:.5e}").parse().unwrap_or(x);
    format!("{v}")
}

/// A real number in its shortest exact decimal form (round-trips through f64).
/// `{:?}` prints the shortest text that reads back to the same f64 ("0.65",
/// "1.0", "1e-5"): valid TOML floats, readable by people.
pub fn real(x: f64) -> String {
    format!("{x:?}")
}

#[cfg(test)]
mod tests {
    use super::sig3;

    #[test]
    fn three_significant_digits() {
        assert_eq!(sig3(-0.0), "0.000");
        assert_eq!(sig3(7.4861), "7.49");
        assert_eq!(sig3(600.52), "601");
        assert_eq!(sig3(0.0362), "0.036");
        assert_eq!(sig3(2.5e-5), "2.50e-5");
        assert_eq!(sig3(-12.34), "-12.3");
    }
}
