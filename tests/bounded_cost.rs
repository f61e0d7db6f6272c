//! No input can hang, exhaust memory or freeze: each reproducer of an
//! unbounded run (a damping ratio of 1e308, link lengths and stiffnesses
//! past f64, a duration too short for the exact inverse) ends within 10 s
//! with exit 0 or 2, at most one line on stderr, under 1 GB of peak memory;
//! and heavily damped modes (ζ = 100, the top of its range) give a
//! flexible correction that is small, finite and converged in N.

mod common;
use common::{preset, set_args, EXACT};

use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// The peak resident memory (kB) of the finished child `pid`, from
/// /proc while it runs (VmHWM is kept until the child is reaped).
fn peak_kb(pid: u32) -> Option<u64> {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).ok()?;
    status
        .lines()
        .find(|l| l.starts_with("VmHWM:"))?
        .split_whitespace()
        .nth(1)?
        .parse()
        .ok()
}

/// Run the binary with `args`, killing it after `limit`: its exit code,
/// stderr, time and the largest peak memory seen (kB).
fn bounded(args: &[&str], limit: Duration) -> (Option<i32>, String, Duration, u64) {
    let dir = tempfile::tempdir().expect("a directory");
    let mut child = Command::new(env!("CARGO_BIN_EXE_flexarm"))
        .args(args)
        .current_dir(dir.path())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary runs");
    let start = Instant::now();
    let mut peak = 0;
    let status = loop {
        if let Some(kb) = peak_kb(child.id()) {
            peak = peak.max(kb);
        }
        if let Some(s) = child.try_wait().expect("wait") {
            break Some(s);
        }
        if start.elapsed() > limit {
            child.kill().expect("kill");
            child.wait().expect("reap");
            break None;
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    let elapsed = start.elapsed();
    let mut err = String::new();
    if let Some(mut e) = child.stderr.take() {
        use std::io::Read;
        e.read_to_string(&mut err).expect("stderr");
    }
    (status.and_then(|s| s.code()), err, elapsed, peak)
}

#[test]
fn every_reproducer_ends_quickly_with_one_line() {
    let exact = set_args(&EXACT);
    let with_exact = |extra: &[&'static str]| -> Vec<&'static str> {
        let mut a = vec!["run", "fig4d"];
        a.extend(exact.iter().copied());
        a.extend(extra.iter().copied());
        a
    };
    let cases: Vec<Vec<&str>> = vec![
        vec![
            "run",
            "fig4d",
            "--set",
            "flex.damping_ratio=1e308",
            "--set",
            "flex.modes=1",
        ],
        vec![
            "run",
            "fig4d",
            "--set",
            "flex.damping_ratio=1e308",
            "--set",
            "flex.modes=3",
        ],
        vec![
            "run",
            "gentle-contact",
            "--set",
            "flex.modes=16",
            "--set",
            "flex.damping_ratio=1e40",
        ],
        vec![
            "run",
            "gentle-contact",
            "--set",
            "flex.hub=root",
            "--set",
            "flex.modes=32",
            "--set",
            "flex.damping_ratio=1e100",
        ],
        vec!["modes", "fig4d", "--set", "arm.l2=1e300"],
        vec!["modes", "fig4d", "--set", "arm.l2=1e-100"],
        vec!["modes", "fig4d", "--set", "arm.l2=1e-300"],
        vec!["modes", "fig4d", "--set", "arm.ei2=1e300", "--count", "8"],
        with_exact(&["--set", "arm.l2=1e300"]),
        with_exact(&["--set", "trajectory.duration=1e-3"]),
        // the exact inverse's window at a million samples: refused by the
        // cost estimate (it took 33 s / 2.6 GB at 3 modes, 81 s / 6 GB at
        // 16, and died of memory at 32)
        with_exact(&["--set", "trajectory.samples=1000000"]),
        with_exact(&[
            "--set",
            "trajectory.samples=1000000",
            "--set",
            "flex.modes=16",
        ]),
        with_exact(&[
            "--set",
            "trajectory.samples=1000000",
            "--set",
            "flex.modes=32",
        ]),
        // the shortest motion the range allows, with the exact inverse
        with_exact(&[
            "--set",
            "trajectory.duration=0.01",
            "--set",
            "trajectory.samples=201",
            "--set",
            "flex.damping_ratio=0",
        ]),
        // the ends of the ranges, which run
        vec![
            "modes",
            "fig4d",
            "--set",
            "arm.l2=100",
            "--set",
            "arm.ei2=1e-4",
            "--set",
            "arm.rho2=1e4",
            "--count",
            "8",
        ],
        vec![
            "modes",
            "fig4d",
            "--set",
            "arm.l2=0.001",
            "--set",
            "arm.ei2=1e10",
            "--set",
            "arm.rho2=1e-3",
            "--count",
            "8",
        ],
        vec![
            "run",
            "gentle-contact",
            "--set",
            "flex.modes=32",
            "--set",
            "flex.damping_ratio=100",
        ],
    ];
    for args in &cases {
        let (code, err, took, peak) = bounded(args, Duration::from_secs(10));
        assert!(
            matches!(code, Some(0 | 2)),
            "{args:?}: exit {code:?} after {took:?}: {err}"
        );
        assert!(took < Duration::from_secs(10), "{args:?}: {took:?}");
        assert!(err.lines().count() <= 1, "{args:?}: {err}");
        assert!(peak < 1 << 20, "{args:?}: peak {peak} kB");
    }
}

#[test]
fn heavily_damped_modes_give_a_small_finite_converged_correction() {
    // ζ = 100: every mode creeps, its impulse response positive, so it
    // stays within the quasi-static F/ω² of its load; the correction is a
    // small part of the rigid torque, and 32 modes add nothing to 16
    for hub in ["chord", "root"] {
        let correction = |modes: &str, zeta: &str| {
            let p = preset("gentle-contact", &[&format!("flex.hub={hub}"), modes, zeta]);
            let sol = common::solve(&p);
            let rigid = common::max_abs(sol.series.tau1_rigid.iter().copied());
            (sol.summary.max_flex_correction, rigid)
        };
        let (c16, rigid) = correction("flex.modes=16", "flex.damping_ratio=100");
        let (c32, _) = correction("flex.modes=32", "flex.damping_ratio=100");
        let (critical, _) = correction("flex.modes=16", "flex.damping_ratio=1");
        assert!(
            c16.is_finite() && c16 < 0.02 * rigid,
            "{hub}: {c16} of {rigid} N·m"
        );
        assert!(
            (c32 - c16).abs() < 0.02 * c16,
            "{hub}: 16 modes {c16}, 32 modes {c32}"
        );
        // heavier damping follows the load less, never more, than critical
        assert!(
            c16 <= 1.5 * critical,
            "{hub}: ζ = 100 {c16}, ζ = 1 {critical}"
        );
    }
}
