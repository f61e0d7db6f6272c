//! Helpers shared by the integration tests.
#![allow(dead_code)]

use flexarm::params::Params;
use flexarm::presets;

/// An embedded preset with `key=value` overrides applied.
pub fn preset(id: &str, overrides: &[&str]) -> Params {
    let mut p = presets::load_embedded(id).expect("embedded preset loads");
    for a in overrides {
        p.apply_assignment(a).expect("override is valid");
    }
    p
}

/// Largest absolute value of a slice.
pub fn max_abs(v: impl IntoIterator<Item = f64>) -> f64 {
    v.into_iter().fold(0.0, |m, x| m.max(x.abs()))
}

/// Largest absolute difference of two slices.
pub fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    max_abs(a.iter().zip(b).map(|(x, y)| x - y))
}
