//! `flexarm sweep` as a user runs it: the rows, the best case and the
//! feasible region against a brute-force scan written here, the progress bar
//! only on a terminal, and bad input that gives one line and exit code 2.

mod common;
use common::flexarm;

use flexarm::engine;
use flexarm::presets;
use std::process::Command;

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// A COUNT for `--vary surface.rx=1.2:1.6:COUNT` that makes a sweep of fig4a
/// with `overrides` last about `seconds` on this machine's cores, in this
/// build (debug or release: the test and the binary share the profile),
/// from the time of one solve here.
fn count_lasting(seconds: f64, overrides: &[&str]) -> usize {
    let mut p = presets::load_embedded("fig4a").unwrap();
    for o in overrides {
        p.apply_assignment(o).unwrap();
    }
    let once = (0..3)
        .map(|_| {
            let t = std::time::Instant::now();
            std::hint::black_box(common::solve(&p));
            t.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min);
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get()) as f64;
    ((seconds * cores / once).ceil() as usize).clamp(8, flexarm::sweep::MAX_COUNT)
}

/// Parse a CSV field: empty is None.
fn field(s: &str) -> Option<f64> {
    (!s.is_empty()).then(|| s.parse().expect("a number"))
}

#[test]
fn the_rows_are_one_per_case_in_grid_order_with_the_issues_columns() {
    let dir = tempfile::tempdir().unwrap();
    let o = flexarm(
        &[
            "sweep",
            "fig4a",
            "--vary",
            "surface.rx=1.3:1.5:5",
            "--vary",
            "surface.alpha_deg=90:120:4",
            "--set",
            "trajectory.samples=401",
            "--csv",
            "-",
        ],
        dir.path(),
    );
    assert!(o.status.success(), "{}", text(&o.stderr));
    let csv = text(&o.stdout);
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 1 + 5 * 4);
    assert_eq!(
        lines[0],
        "surface.rx,surface.alpha_deg,peak_force_n,peak_tau1_rigid,peak_tau2_rigid,\
peak_tau1_flex,peak_tau2_flex,first_separation_t,separated_time,min_gap,max_w_over_l2,flex_valid"
    );
    let rows: Vec<Vec<&str>> = lines[1..].iter().map(|l| l.split(',').collect()).collect();
    assert!(rows.iter().all(|r| r.len() == 12));
    // the first key varies slowest, the second fastest, both monotone
    let rx: Vec<f64> = rows.iter().map(|r| r[0].parse().unwrap()).collect();
    let alpha: Vec<f64> = rows.iter().map(|r| r[1].parse().unwrap()).collect();
    assert!(rx.windows(2).all(|w| w[1] >= w[0]));
    assert_eq!(rx[0], 1.3);
    assert_eq!(rx[4 * 4], 1.5);
    for block in alpha.chunks(4) {
        assert_eq!(block, [90.0, 100.0, 110.0, 120.0]);
    }
    // a case with a separation has its start and a positive separated time;
    // one without has an empty start and none
    for r in &rows {
        let (start, off) = (field(r[7]), field(r[8]).unwrap());
        assert_eq!(start.is_some(), off > 0.0, "{r:?}");
        assert!(r[11] == "0" || r[11] == "1");
    }
    // the conclusion goes to stderr when the rows are on stdout
    let err = text(&o.stderr);
    assert!(err.contains("best case"), "{err}");
    assert!(err.contains("feasible region"), "{err}");
}

/// Keeps contact throughout, by the sampled gap: positive at every sample.
fn keeps_contact(sol: &engine::Solution) -> bool {
    sol.series.gap.iter().all(|&g| g > 0.0)
}

#[test]
fn the_best_case_and_the_feasible_region_match_a_brute_force_scan() {
    let dir = tempfile::tempdir().unwrap();
    let (rxs, alphas) = ([1.35, 1.4, 1.45, 1.5], [100.0, 105.0, 110.0, 115.0, 120.0]);
    let o = flexarm(
        &[
            "sweep",
            "fig4a",
            "--vary",
            "surface.rx=1.35:1.5:4",
            "--vary",
            "surface.alpha_deg=100:120:5",
            "--set",
            "trajectory.samples=801",
            "--objective",
            "tau2",
            "--json",
        ],
        dir.path(),
    );
    assert!(o.status.success(), "{}", text(&o.stderr));
    let json: serde_json::Value = serde_json::from_slice(&o.stdout).expect("one JSON object");
    assert_eq!(json["cases"].as_array().map(Vec::len), Some(20));
    // the brute force: every case solved here, contact judged on the samples,
    // the lowest peak |τ2_flex| taken by a plain scan
    let mut best: Option<(f64, f64, f64)> = None;
    let mut region = Vec::new();
    for &rx in &rxs {
        let mut keep = Vec::new();
        for &alpha in &alphas {
            let mut p = presets::load_embedded("fig4a").unwrap();
            p.surface.rx = rx;
            p.surface.alpha_deg = alpha;
            p.trajectory.samples = 801;
            let sol = common::solve(&p);
            if keeps_contact(&sol) {
                keep.push(alpha);
                let peak = sol
                    .series
                    .tau2_flex
                    .iter()
                    .fold(0.0f64, |m, v| m.max(v.abs()));
                if best.is_none_or(|(_, _, b)| peak < b) {
                    best = Some((rx, alpha, peak));
                }
            }
        }
        region.push(keep);
    }
    let (rx, alpha, peak) = best.expect("some case keeps contact");
    assert_eq!(json["best"]["values"], serde_json::json!([rx, alpha]));
    let got = json["best"]["objective"].as_f64().unwrap();
    assert!((got - peak).abs() <= 1e-12 * peak, "{got} vs {peak}");
    // the region: for each rx, the alphas that keep contact, as stretches of
    // neighbouring grid values
    for (row, keep) in json["feasible_region"]
        .as_array()
        .unwrap()
        .iter()
        .zip(&region)
    {
        let stretches = row["stretches"].as_array().unwrap();
        let covered: Vec<f64> = alphas
            .iter()
            .copied()
            .filter(|a| {
                stretches.iter().any(|s| {
                    let (lo, hi) = (s[0].as_f64().unwrap(), s[1].as_f64().unwrap());
                    (lo..=hi).contains(a)
                })
            })
            .collect();
        assert_eq!(&covered, keep, "rx = {}", row["at"]);
    }
    // the brute force must see both kinds of case for this test to mean anything
    assert!(region.iter().any(|k| k.len() < alphas.len()));
    assert!(region.iter().any(|k| !k.is_empty()));
}

#[test]
fn when_no_case_keeps_contact_it_says_so() {
    let dir = tempfile::tempdir().unwrap();
    // the surface out of reach: the tip never touches it
    let o = flexarm(
        &[
            "sweep",
            "fig4a",
            "--vary",
            "surface.rx=1.1:1.2:2",
            "--set",
            "trajectory.samples=201",
        ],
        dir.path(),
    );
    assert!(o.status.success(), "{}", text(&o.stderr));
    let out = text(&o.stdout);
    assert!(
        out.contains("best case: none; no case of the 2 keeps contact throughout"),
        "{out}"
    );
    assert!(out.contains("feasible region"), "{out}");
    assert!(out.contains("  none\n"), "{out}");
}

#[test]
fn no_progress_bar_when_stderr_is_not_a_terminal() {
    let dir = tempfile::tempdir().unwrap();
    // about two seconds of work, past the half second the bar waits for
    let n = count_lasting(2.0, &[]);
    let vary = format!("surface.rx=1.2:1.6:{n}");
    let o = flexarm(
        &["sweep", "fig4a", "--vary", &vary, "--csv", "out.csv"],
        dir.path(),
    );
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert_eq!(text(&o.stderr), "");
    let csv = std::fs::read_to_string(dir.path().join("out.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + n);
    let out = text(&o.stdout);
    assert!(out.contains(&format!("{n} cases in")), "{out}");
    assert!(out.contains("CSV written to out.csv"), "{out}");
}

#[test]
fn bad_sweeps_are_one_line_and_exit_2_with_no_file() {
    let dir = tempfile::tempdir().unwrap();
    let cases: [(&[&str], &str); 8] = [
        (
            &["sweep", "fig4a"],
            "a sweep needs --vary KEY=START:STOP:COUNT",
        ),
        (
            &["sweep", "fig4a", "--vary", "surface.rx=1:2"],
            "--vary surface.rx=1:2: expected KEY=START:STOP:COUNT",
        ),
        (
            &["sweep", "fig4a", "--vary", "surface.nope=1:2:3"],
            "--vary surface.nope: no such parameter",
        ),
        (
            &["sweep", "fig4a", "--vary", "surface.alpha_deg=90:190:2"],
            "surface.alpha_deg = 190.0 is out of range: allowed 0 < alpha_deg < 180 deg",
        ),
        (
            &[
                "sweep",
                "fig4a",
                "--vary",
                "surface.rx=1:2:3",
                "--objective",
                "x\u{7}",
            ],
            "--objective x\\u{7}: not a summary figure",
        ),
        (
            &[
                "sweep",
                "fig4a",
                "--vary",
                "surface.rx=1:2:3",
                "--json",
                "--csv",
                "-",
            ],
            "--json and --csv - would both write to stdout",
        ),
        (
            &[
                "sweep",
                "fig4a",
                "--vary",
                "surface.rx=1:2:3",
                "--vary",
                "surface.rx=1:2:3",
            ],
            "--vary surface.rx is given twice",
        ),
        (
            &[
                "sweep",
                "fig4a",
                "--vary",
                "surface.rx=1:2:3",
                "--csv",
                "missing/out.csv",
            ],
            "--csv missing/out.csv: directory missing does not exist",
        ),
    ];
    for (args, needle) in cases {
        let o = flexarm(args, dir.path());
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let err = text(&o.stderr);
        assert!(err.contains(needle), "{args:?}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(o.stdout.is_empty(), "{args:?}");
    }
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
}

#[test]
fn a_long_sweep_shows_its_progress_on_a_terminal_and_clears_it() {
    use expectrl::session::OsSession as Session;
    let dir = tempfile::tempdir().unwrap();
    let bin = env!("CARGO_BIN_EXE_flexarm");
    // about three seconds of work: well over the half second the bar waits for
    let n = count_lasting(3.0, &[]);
    let vary = format!("surface.rx=1.2:1.6:{n}");
    let mut cmd = Command::new(bin);
    cmd.args(["sweep", "fig4a", "--vary", &vary, "--csv", "out.csv"])
        .current_dir(dir.path())
        .env("TERM", "xterm-256color");
    let mut session = Session::spawn(cmd).expect("spawn in a pty");
    let mut raw = Vec::new();
    let mut buf = [0u8; 8192];
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(300);
    while std::time::Instant::now() < deadline {
        match session.try_read(&mut buf) {
            Ok(0) => break,
            Ok(n) => raw.extend_from_slice(&buf[..n]),
            Err(e) if e.kind() == std::io::ErrorKind::WouldBlock => {
                std::thread::sleep(std::time::Duration::from_millis(20))
            }
            Err(_) => break,
        }
    }
    let out = text(&raw);
    assert!(
        out.contains(&format!("/{n} cases")),
        "no progress bar in {out:?}"
    );
    assert!(out.contains(&format!("{n} cases in")), "{out:?}");
    let csv = std::fs::read_to_string(dir.path().join("out.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + n);
}
