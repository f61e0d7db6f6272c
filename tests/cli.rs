//! The headless command line as a user runs it: outputs, and bad input that
//! gives one clear line, exit code 2 and no output file.

mod common;
use common::{flexarm, stderr, stdout};

#[test]
fn run_prints_a_readable_summary() {
    let dir = tempfile::tempdir().unwrap();
    let o = flexarm(&["run", "fig4d"], dir.path());
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    for needle in [
        "Fig. 4d",
        "intervals       0.0000–0.5569 s, 1.5238–2.0000 s",
        "peak force         100.000 N",
        "tau1 rigid",
        "N·m",
        "flexible model outside validity: max|W|/l2 = 0.704 (limit 0.05)",
    ] {
        assert!(text.contains(needle), "missing {needle:?} in\n{text}");
    }
}

#[test]
fn csv_to_stdout_is_the_csv_alone() {
    let dir = tempfile::tempdir().unwrap();
    let o = flexarm(&["run", "fig4d", "--csv", "-"], dir.path());
    assert!(o.status.success());
    let text = stdout(&o);
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(
        lines[0],
        "t,theta1,theta2,dtheta1,dtheta2,ddtheta1,ddtheta2,tip_x,tip_y,gap,contact,force_n,force_x,force_y,tau1_rigid,tau2_rigid,tau1_flex,tau2_flex,w_mid,w_max"
    );
    assert_eq!(lines.len(), 2002);
    let last: Vec<f64> = lines[2001].split(',').map(|v| v.parse().unwrap()).collect();
    assert_eq!(last.len(), 20);
    assert_eq!(last[0], 2.0);
    // full precision: theta2(T) = 1 rad, theta1(T) = 0.32 pi exactly as f64 allows
    assert_eq!(last[2], 1.0);
    assert!((last[1] - 0.32 * std::f64::consts::PI).abs() < 1e-15);
    assert_eq!(last[10], 1.0, "in contact at the end");
}

#[test]
fn csv_file_and_json_summary() {
    let dir = tempfile::tempdir().unwrap();
    let o = flexarm(&["run", "fig3a", "--csv", "out.csv", "--json"], dir.path());
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(stdout(&o).trim()).unwrap();
    for key in [
        "contact_intervals",
        "min_gap",
        "min_gap_t",
        "peak_force_n",
        "peak_force_n_t",
        "peak_tau1_rigid",
        "peak_tau2_rigid",
        "peak_tau1_flex",
        "peak_tau2_flex",
        "max_w_over_l2",
        "flex_valid",
        "last_iteration_change",
        "passes_diverged",
    ] {
        assert!(v.get(key).is_some(), "no {key}");
    }
    assert_eq!(v["last_iteration_change"], serde_json::Value::Null);
    assert_eq!(v["flex_valid"], false);
    assert_eq!(v["contact_intervals"].as_array().unwrap().len(), 1);
    let csv = std::fs::read_to_string(dir.path().join("out.csv")).unwrap();
    assert_eq!(csv.lines().count(), 2002);
    // no temporary file left behind
    let names: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names.len(), 1, "{names:?}");
}

#[test]
fn iterations_report_divergence_in_json() {
    let dir = tempfile::tempdir().unwrap();
    let o = flexarm(
        &["run", "fig3a", "--set", "flex.iterations=5", "--json"],
        dir.path(),
    );
    let v: serde_json::Value = serde_json::from_str(stdout(&o).trim()).unwrap();
    assert_eq!(v["passes_diverged"], true);
    assert!(v["last_iteration_change"].as_f64().unwrap() > 0.0);
}

#[test]
fn presets_check_and_help() {
    let dir = tempfile::tempdir().unwrap();
    let o = flexarm(&["presets"], dir.path());
    let text = stdout(&o);
    assert!(o.status.success());
    for id in [
        "fig3a",
        "fig5d",
        "free-motion",
        "gentle-contact",
        "quintic-profile",
    ] {
        assert!(text.contains(id), "{id}");
    }
    assert_eq!(text.lines().count(), 15);
    let o = flexarm(&["check", "fig4d"], dir.path());
    assert!(o.status.success());
    assert!(stdout(&o).contains("fig4d: ok"));
    let o = flexarm(&["--help"], dir.path());
    let help = stdout(&o);
    for word in ["run", "check", "presets", "keys", "tui", "Examples"] {
        assert!(help.contains(word), "--help lacks {word}");
    }
    let o = flexarm(&["run", "--help"], dir.path());
    let help = stdout(&o);
    for word in ["--set", "--csv", "--json", "PRESET"] {
        assert!(help.contains(word), "run --help lacks {word}");
    }
}

#[test]
fn keys_says_the_method_is_not_used_with_the_hub_on_the_root_slope() {
    let dir = tempfile::tempdir().unwrap();
    let o = flexarm(&["keys"], dir.path());
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    let line = |key: &str| {
        text.lines()
            .find(|l| l.split_whitespace().next() == Some(key))
            .unwrap_or_else(|| panic!("no {key} in\n{text}"))
            .to_string()
    };
    let method = line("flex.method");
    assert!(
        method.contains("not used with flex.hub = root") && method.contains("§13"),
        "{method}"
    );
    assert!(line("flex.hub").contains("one of chord, root"));
}

/// Each bad input: exit 2, one line on stderr with the message, nothing on
/// stdout, and the existing output file neither created nor truncated.
#[test]
fn bad_input_exits_2_with_one_clear_line_and_no_output_file() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(d.join("broken.toml"), "[arm]\nl1 = = 1\n").unwrap();
    std::fs::write(d.join("typo.toml"), "[surface]\nalpha = 100\n").unwrap();
    std::fs::write(d.join("range.toml"), "[flex]\nmodes = 0\n").unwrap();
    std::fs::write(d.join("keep.csv"), "precious\n").unwrap();
    let cases: [(&[&str], &str); 9] = [
        (
            &["run", "missing.toml"],
            "no preset named `missing.toml` and no such file",
        ),
        (&["run", "nosuchpreset"], "no preset named `nosuchpreset`"),
        (
            &["run", "broken.toml"],
            "broken.toml: TOML syntax error at line 2, column",
        ),
        (
            &["run", "typo.toml"],
            "typo.toml: unknown key `surface.alpha`, did you mean `surface.alpha_deg`?",
        ),
        (
            &["run", "range.toml"],
            "range.toml: flex.modes = 0 is out of range: allowed an integer from 1 to 32",
        ),
        (
            &["run", "fig4d", "--set", "surface.colour=3"],
            "--set surface.colour=3: unknown key `surface.colour`",
        ),
        (
            &["run", "fig4d", "--set", "surface.rx=far"],
            "--set surface.rx=far: surface.rx = far: expected -1000 <= rx <= 1000 m",
        ),
        (
            &["run", "fig4d", "--set", "surface.alpha_deg=0"],
            "surface.alpha_deg = 0 is out of range: allowed 0 < alpha_deg < 180 deg",
        ),
        (
            &["run", "fig4d", "--set", "alpha_deg"],
            "`alpha_deg`: expected key=value",
        ),
    ];
    for (args, msg) in cases {
        for csv in ["new.csv", "keep.csv"] {
            let mut full: Vec<&str> = args.to_vec();
            full.extend(["--csv", csv]);
            let o = flexarm(&full, d);
            assert_eq!(o.status.code(), Some(2), "{full:?}");
            let err = stderr(&o);
            assert_eq!(err.lines().count(), 1, "{full:?}: {err}");
            assert!(err.starts_with("flexarm: error: "), "{err}");
            assert!(err.contains(msg), "{full:?}: {err}");
            assert!(stdout(&o).is_empty());
            assert!(!d.join("new.csv").exists(), "{full:?} created a file");
            assert_eq!(
                std::fs::read_to_string(d.join("keep.csv")).unwrap(),
                "precious\n"
            );
        }
    }
    // beyond what a link can be (and f64 carries): refused by its range
    let o = flexarm(
        &[
            "run",
            "fig4d",
            "--set",
            "arm.ei2=1e-200",
            "--csv",
            "new.csv",
        ],
        d,
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("arm.ei2 = 1e-200 is out of range: allowed 1e-4 <= ei2 <= 1e10 N·m²"),
        "{}",
        stderr(&o)
    );
    assert!(!d.join("new.csv").exists());
    // a link is never written through, nor replaced by the CSV
    std::fs::create_dir(d.join("adir")).unwrap();
    std::os::unix::fs::symlink(d.join("keep.csv"), d.join("link.csv")).unwrap();
    let o = flexarm(&["run", "fig4d", "--csv", "link.csv"], d);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("is a symbolic link"), "{}", stderr(&o));
    assert!(std::fs::symlink_metadata(d.join("link.csv"))
        .unwrap()
        .file_type()
        .is_symlink());
    assert_eq!(
        std::fs::read_to_string(d.join("keep.csv")).unwrap(),
        "precious\n"
    );
    // the workbench without a terminal says what to do instead
    let o = flexarm(&["tui", "fig4d"], d);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("needs a terminal"), "{}", stderr(&o));
    assert!(stdout(&o).is_empty(), "no escape codes written");
    // clap's own usage errors are exit 2 too
    let o = flexarm(&["run"], d);
    assert_eq!(o.status.code(), Some(2));
    let o = flexarm(&["run", "fig4d", "--csv", "-", "--json"], d);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("both write to stdout"));
    let o = flexarm(&["run", "fig4d", "--csv", "no/such/dir/out.csv"], d);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("does not exist"));
}

#[test]
fn modes_prints_the_model_in_use_or_both_side_by_side() {
    let dir = tempfile::tempdir().unwrap();
    let o = flexarm(&["modes", "free-motion", "--compare"], dir.path());
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    let line = |start: &str| {
        text.lines()
            .find(|l| l.starts_with(start))
            .unwrap_or_else(|| panic!("no {start:?} in\n{text}"))
            .to_string()
    };
    for c in [
        "pinned-pinned chord modes",
        "hub free, tip held on the chord",
        "hub locked, tip held on the chord",
        "hub free on a fixed elbow",
        "whole arm, both joints free",
    ] {
        line(c);
    }
    assert!(
        text.contains("chord: rad/s") && text.contains("root: rad/s"),
        "{text}"
    );
    // docs/model.md §13's figures for the paper's arm, three digits: the
    // chord model's columns first, then the root model's
    let tip = line("hub free, tip held");
    assert!(
        tip.contains("55.5") && tip.contains("5.31     79.0      206"),
        "{tip}"
    );
    let arm = line("whole arm");
    assert!(
        arm.contains("61.2") && arm.contains("13.9     85.7      208"),
        "{arm}"
    );
    // the zero dynamics of chord tracking: the root model's unstable pair
    // (docs/model.md (13.5z))
    let zero = line("  root:");
    assert!(
        zero.contains("±70.8 (real: unstable), ±178i, ±421"),
        "{zero}"
    );
    assert!(
        line("  chord:").contains("±62.9 (real: unstable)"),
        "{text}"
    );
    // without --compare: the model in use alone
    let o = flexarm(
        &["modes", "free-motion", "--set", "flex.hub=root"],
        dir.path(),
    );
    let text = stdout(&o);
    assert!(
        text.contains("root: rad/s") && !text.contains("chord: rad/s"),
        "{text}"
    );
    let o = flexarm(&["modes", "--count", "9"], dir.path());
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--count 9: allowed a whole number from 1 to 8"));
}
