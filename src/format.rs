//! Numbers as text: the crate's number formatters, on the lowest floor (it
//! imports nothing of the crate), so that every floor above (params, the
//! analysis, the outputs, the workbench) writes a number by the same rule.
//!
//! **The rule** ([`is_plain`]): a number is written as a plain decimal when
//! it is zero or `1e-4 < |x| < 1e6` ([`PLAIN_MIN`], [`PLAIN_MAX`]), and in
//! scientific notation otherwise (`2.50e-5`, `1e-4`, `1.23457e7`, `1e300`),
//! so that no formatter ever prints a run of hundreds of digits (`{}` of
//! `1e300` has 301, of `1e-300` has 300 zeros). The bounds keep every value of
//! the shipped presets plain (tip_inertia 0.0005, stiffness 1000) and write
//! the round limits of the ranges as people write them (`1e-4`, `1e6`,
//! `1e10`, but `0.001`, `10000`). Every formatter below
//! asks this one rule; they differ only in how many digits they keep:
//! - [`sig3`]: a quantity for people, three significant digits (reports,
//!   tables, the workbench's readouts); at most 10 characters;
//! - [`short`]: a grid value, six significant digits at most (sweep axes);
//!   at most 13 characters;
//! - [`shortest`]: the shortest text that reads back to the same f64, a whole
//!   number without `.0` (`120`, `0.65`, `1e-7`): a value in a legend or a
//!   message; at most 24 characters;
//! - [`fixed`]: `decimals` decimals, as a column of a summary aligns them
//!   (`100.000`), `decimals` decimals of a mantissa outside the plain range
//!   (`1.000e9`);
//! - [`real`]: [`shortest`] with `.0` on a whole number (`1.0`, `1000.0`,
//!   `1e300`, `1.5e-7`): a valid TOML float that reads back exactly (TOML, the
//!   value a field holds); at most 24 characters.

/// The magnitude at and below which a number is written in scientific
/// notation (above it, plainly).
pub const PLAIN_MIN: f64 = 1e-4;
/// The magnitude from which a number is written in scientific notation.
pub const PLAIN_MAX: f64 = 1e6;

/// True when `x` is written as a plain decimal: zero, `1e-4 < |x| < 1e6`, or
/// not finite (`inf`, `NaN` have no digits to run on).
pub fn is_plain(x: f64) -> bool {
    let a = x.abs();
    x == 0.0 || !x.is_finite() || (a > PLAIN_MIN && a < PLAIN_MAX)
}

/// A number to three significant digits, without exponent for everyday sizes.
pub fn sig3(x: f64) -> String {
    // -0.0 (e.g. a force component times cos 90°) reads as 0
    let x = if x == 0.0 { 0.0 } else { x };
    let a = x.abs();
    // 999999.6 rounds to 1000000: scientific, as 1e6 is
    if !is_plain(x) || x.round().abs() >= PLAIN_MAX {
        format!("{x:.2e}")
    } else if a >= 100.0 {
        format!("{x:.0}")
    } else if a >= 10.0 {
        format!("{x:.1}")
    } else if a >= 1.0 {
        format!("{x:.2}")
    } else if a >= 1e-3 || a == 0.0 {
        format!("{x:.3}")
    } else {
        format!("{x:.6}")
    }
}

/// A number to `decimals` decimals (`{:.N}`) where the rule writes it plainly,
/// else with a mantissa of `decimals` decimals (`1.000e9`, `-2.500e-7`).
pub fn fixed(x: f64, decimals: usize) -> String {
    if is_plain(x) {
        format!("{x:.decimals$}")
    } else {
        format!("{x:.decimals$e}")
    }
}

/// A grid value for people: six significant digits at most (1.48667, 90,
/// 1.23457e7).
pub fn short(x: f64) -> String {
    let v: f64 = format!("{x:.5e}").parse().unwrap_or(x);
    // near f64::MAX the rounding can overflow: keep the value then
    shortest(if v.is_finite() { v } else { x })
}

/// The shortest text that reads back to the same f64, plain or scientific by
/// [`is_plain`], a whole number without `.0` (`120`, `0.65`, `1e300`).
pub fn shortest(x: f64) -> String {
    // `{}` and `{:e}` both print the shortest digits that round-trip
    if is_plain(x) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// A real number in its shortest exact decimal form (round-trips through f64):
/// [`shortest`] with `.0` on a whole number ("0.65", "1.0", "1e-5", "1e300"),
/// valid TOML floats, readable by people.
pub fn real(x: f64) -> String {
    let mut s = shortest(x);
    if s.bytes().all(|b| b.is_ascii_digit() || b == b'-') {
        s.push_str(".0");
    }
    s
}

/// A value in a data file (CSV): the shortest text that reads back to the
/// same f64 (`0.65`, `1.0`, `1e-300`), with -0.0 written as 0.0 (a force
/// component times cos 90° is -0.0, which no reader wants to see).
pub fn datum(x: f64) -> String {
    let x = if x == 0.0 { 0.0 } else { x };
    format!("{x:?}")
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_datum_round_trips_and_has_no_negative_zero() {
        assert_eq!(super::datum(-0.0), "0.0");
        assert_eq!(super::datum(0.65), "0.65");
        assert_eq!(super::datum(-1e-300), "-1e-300");
        let x = 0.1 + 0.2;
        assert_eq!(super::datum(x).parse::<f64>().ok(), Some(x));
    }

    use super::*;
    use proptest::prelude::*;

    #[test]
    fn three_significant_digits() {
        assert_eq!(sig3(-0.0), "0.000");
        assert_eq!(sig3(7.4861), "7.49");
        assert_eq!(sig3(600.52), "601");
        assert_eq!(sig3(0.0362), "0.036");
        assert_eq!(sig3(2.5e-5), "2.50e-5");
        assert_eq!(sig3(-12.34), "-12.3");
        assert_eq!(sig3(0.000543), "0.000543");
        assert_eq!(sig3(1e300), "1.00e300");
        assert_eq!(sig3(-1e-300), "-1.00e-300");
        assert_eq!(sig3(1e6), "1.00e6");
        assert_eq!(sig3(999_999.0), "999999");
        assert_eq!(sig3(999_999.6), "1.00e6");
    }

    #[test]
    fn the_rule_and_its_bounds() {
        assert!(is_plain(0.0) && is_plain(-0.0));
        assert!(is_plain(1.0001e-4) && is_plain(-0.0005));
        assert!(!is_plain(1e-4) && !is_plain(-1e-4) && !is_plain(9.99e-5));
        assert!(is_plain(999_999.99) && !is_plain(1e6) && !is_plain(-1e6));
        assert!(is_plain(f64::INFINITY) && is_plain(f64::NAN));
    }

    #[test]
    fn fixed_decimals() {
        assert_eq!(fixed(100.0, 3), "100.000");
        assert_eq!(fixed(-0.10111, 4), "-0.1011");
        assert_eq!(fixed(1e9, 3), "1.000e9");
        assert_eq!(fixed(-2.5e-7, 3), "-2.500e-7");
        assert_eq!(fixed(0.0, 3), "0.000");
    }

    #[test]
    fn grid_values() {
        assert_eq!(short(1.486_666_7), "1.48667");
        assert_eq!(short(90.0), "90");
        assert_eq!(short(0.1 + 0.2), "0.3");
        assert_eq!(short(12_345_678.0), "1.23457e7");
        assert_eq!(short(1e300), "1e300");
        assert_eq!(short(5e-301), "5e-301");
        assert_eq!(short(0.0005), "0.0005");
    }

    #[test]
    fn exact_values() {
        assert_eq!(real(0.65), "0.65");
        assert_eq!(real(1.0), "1.0");
        assert_eq!(real(1000.0), "1000.0");
        assert_eq!(real(0.0005), "0.0005");
        assert_eq!(real(1e300), "1e300");
        assert_eq!(real(1.5e-7), "1.5e-7");
        assert_eq!(real(1e6), "1e6");
        assert_eq!(real(-0.0), "-0.0");
        assert_eq!(real(0.1 + 0.2), "0.30000000000000004");
        assert_eq!(shortest(120.0), "120");
        assert_eq!(shortest(1e-300), "1e-300");
        assert_eq!(shortest(1e10), "1e10");
        assert_eq!(shortest(1e-4), "1e-4");
        assert_eq!(shortest(0.001), "0.001");
        assert_eq!(shortest(10000.0), "10000");
    }

    /// `real` is a TOML float: a value in a table reads back as the same f64.
    #[test]
    fn real_is_a_toml_float() {
        for x in [1e300, 1.5e-7, 0.65, 1.0, -2.5e12, 5e-324, f64::MAX, 1e6] {
            let text = format!("v = {}\n", real(x));
            let table: toml::Table = text.parse().expect("valid TOML");
            assert_eq!(table["v"].as_float(), Some(x), "{text}");
        }
    }

    proptest! {
        #[test]
        fn real_round_trips_every_finite_f64(bits in any::<u64>()) {
            let x = f64::from_bits(bits);
            prop_assume!(x.is_finite());
            let s = real(x);
            prop_assert_eq!(s.parse::<f64>().unwrap().to_bits(), x.to_bits(), "{}", s);
            prop_assert!(s.len() <= 25, "{}", s);
            prop_assert!(s.contains('.') || s.contains('e'), "{}", s);
            let s = shortest(x);
            prop_assert_eq!(s.parse::<f64>().unwrap().to_bits(), x.to_bits(), "{}", s);
            prop_assert!(s.len() <= 25, "{}", s);
        }

        #[test]
        fn people_formats_are_short(bits in any::<u64>()) {
            let x = f64::from_bits(bits);
            prop_assume!(x.is_finite());
            prop_assert!(sig3(x).len() <= 12, "{}", sig3(x));
            prop_assert!(short(x).len() <= 13, "{}", short(x));
            prop_assert!(fixed(x, 4).len() <= 17, "{}", fixed(x, 4));
        }

        #[test]
        fn people_formats_are_short_near_the_bounds(x in -2e6f64..2e6, k in -310i32..310) {
            for y in [x, x * 10f64.powi(k), x * 1e-10] {
                if y.is_finite() {
                    prop_assert!(sig3(y).len() <= 12, "{}", sig3(y));
                    prop_assert!(short(y).len() <= 13, "{}", short(y));
                    prop_assert_eq!(real(y).parse::<f64>().unwrap().to_bits(), y.to_bits());
                }
            }
        }
    }
}
