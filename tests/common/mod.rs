//! Helpers shared by the integration tests.
#![allow(dead_code)]

use flexarm::params::Params;
use flexarm::presets;
use std::path::Path;
use std::process::{Command, Output};

/// Run the built binary with `args` in `dir`, to its end.
pub fn flexarm(args: &[&str], dir: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_flexarm"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("the binary runs")
}

/// Whether the process was ended by `signal` (as flexarm ends after it
/// has said what a signal interrupted: by the signal itself).
pub fn ended_by(status: &std::process::ExitStatus, signal: i32) -> bool {
    use std::os::unix::process::ExitStatusExt;
    status.signal() == Some(signal)
}

/// What a run printed on stderr, as text.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// What a run printed on stdout, as text.
pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// The names in `dir`, sorted.
pub fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .expect("list")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

/// An embedded preset with `key=value` overrides applied.
pub fn preset(id: &str, overrides: &[&str]) -> Params {
    let mut p = presets::load_embedded(id).expect("embedded preset loads");
    for a in overrides {
        p.apply_assignment(a).expect("override is valid");
    }
    p
}

/// The solution of `p`, through the one check; a refusal or a failure
/// fails the test with its message.
pub fn solve(p: &Params) -> flexarm::engine::Solution {
    let checked = p.check().unwrap_or_else(|e| panic!("refused: {e}"));
    flexarm::engine::solve(&checked).unwrap_or_else(|e| panic!("failed: {e}"))
}

/// Largest absolute value of a slice.
pub fn max_abs(v: impl IntoIterator<Item = f64>) -> f64 {
    v.into_iter().fold(0.0, |m, x| m.max(x.abs()))
}

/// Largest absolute difference of two slices.
pub fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    max_abs(a.iter().zip(b).map(|(x, y)| x - y))
}

/// The overrides that make a preset an exact-inverse case (docs/model.md
/// §14): the hub on the root slope, quintic profiles, `flex.inverse = exact`.
pub const EXACT: [&str; 4] = [
    "flex.hub=root",
    "flex.inverse=exact",
    "trajectory.joint1.profile=quintic",
    "trajectory.joint2.profile=quintic",
];

/// `--set` arguments for `overrides`.
pub fn set_args<'a>(overrides: &[&'a str]) -> Vec<&'a str> {
    overrides.iter().flat_map(|o| ["--set", *o]).collect()
}
