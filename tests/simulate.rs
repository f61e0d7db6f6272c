//! `flexarm simulate`: the forward check from the command line (issue 10).

mod common;
use common::{flexarm, stderr, stdout};

#[test]
fn both_torque_sets_are_reported_with_their_tracking_errors() {
    let dir = tempfile::tempdir().unwrap();
    let o = flexarm(
        &["simulate", "gentle-contact", "--torques", "both"],
        dir.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    for head in ["tip: rms", "at T/4", "at T/2", "at T", "chord: rms"] {
        assert!(text.contains(head), "{head} in\n{text}");
    }
    for set in ["rigid ", "flex "] {
        let row = text
            .lines()
            .find(|l| l.starts_with(set))
            .unwrap_or_else(|| panic!("no {set:?} row in\n{text}"));
        assert!(row.contains(" mm") && row.contains(" rad"), "{row}");
    }
    assert!(text.contains("open loop") && text.contains("§13"), "{text}");
    assert!(text.contains("halving it moves the tip by"), "{text}");
}

/// The numbers of a CSV file: header and rows.
fn read_csv(path: &std::path::Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    (header, rows)
}

#[test]
fn the_json_figures_are_those_of_the_csv_series() {
    let dir = tempfile::tempdir().unwrap();
    let o = flexarm(
        &["simulate", "free-motion", "--json", "--csv", "sim.csv"],
        dir.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let json: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let (header, rows) = read_csv(&dir.path().join("sim.csv"));
    let col = |name: &str| {
        let i = header
            .iter()
            .position(|h| h == name)
            .unwrap_or_else(|| panic!("no column {name} in {header:?}"));
        rows.iter().map(|r| r[i]).collect::<Vec<f64>>()
    };
    let (x, y) = (col("tip_x_m"), col("tip_y_m"));
    let runs = json["runs"].as_array().unwrap();
    assert_eq!(runs.len(), 2);
    for run in runs {
        let set = run["torques"].as_str().unwrap();
        let (xs, ys) = (
            col(&format!("tip_x_m_{set}")),
            col(&format!("tip_y_m_{set}")),
        );
        // the error recomputed here from the tip columns
        let error: Vec<f64> = (0..x.len())
            .map(|i| (xs[i] - x[i]).hypot(ys[i] - y[i]))
            .collect();
        let rms = (error.iter().map(|e| e * e).sum::<f64>() / error.len() as f64).sqrt();
        let max = error.iter().fold(0.0f64, |m, e| m.max(*e));
        let figures = &run["tip_error_m"];
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 + 1e-9 * b.abs();
        assert!(close(figures["rms"].as_f64().unwrap(), rms), "{set}");
        assert!(close(figures["max"].as_f64().unwrap(), max), "{set}");
        let last = *error.last().unwrap();
        assert!(close(figures["t_end"].as_f64().unwrap(), last), "{set}");
        let chord = col(&format!("theta2_error_rad_{set}"));
        let chord_max = chord.iter().fold(0.0f64, |m, e| m.max(e.abs()));
        assert!(close(
            run["chord_error_rad"]["max"].as_f64().unwrap(),
            chord_max
        ));
        assert!(run["step_converged"].as_bool().unwrap());
        assert!(run["halving_change_m"].as_f64().unwrap() <= 1e-3 * max);
    }
    // the one-pass flexible torques of the root model track free motion
    // better than the rigid ones (docs/model.md §13: about 0.18 rad of
    // chord error for the rigid torques)
    let o = flexarm(
        &[
            "simulate",
            "free-motion",
            "--set",
            "flex.hub=root",
            "--json",
        ],
        dir.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let json: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let chord = |i: usize| json["runs"][i]["chord_error_rad"]["max"].as_f64().unwrap();
    assert!((0.15..0.21).contains(&chord(0)), "rigid {}", chord(0));
    assert!(
        chord(1) < 0.3 * chord(0),
        "flex {} rigid {}",
        chord(1),
        chord(0)
    );
}

#[test]
fn bad_input_is_one_line_with_exit_code_2_and_no_file() {
    let dir = tempfile::tempdir().unwrap();
    for (args, says) in [
        (
            vec!["--torques", "all"],
            "--torques all: allowed rigid, flex, exact or both",
        ),
        (
            vec!["--torques", "exact"],
            "--torques exact: flex.inverse = exact needs flex.enabled = true and flex.hub = root",
        ),
        (
            vec!["--set", "flex.hub=root", "--set", "flex.inverse=exact"],
            "flex.inverse = exact refuses trajectory.joint2.profile = cubic",
        ),
        (
            vec!["--set", "flex.inverse=exact"],
            "flex.inverse = exact needs flex.enabled = true and flex.hub = root",
        ),
        (
            vec!["--pd", "0"],
            "--pd 0: allowed a number from 0.1 to 1000 rad/s",
        ),
        (vec!["--pd", "fast"], "--pd fast: allowed"),
        (vec!["--pd", "1e9"], "--pd 1e9: allowed"),
        (vec!["--json", "--csv", "-"], "--json and --csv -"),
        (vec!["--csv", "no/such/dir/x.csv"], "does not exist"),
        (vec!["--set", "flex.modes=99"], "flex.modes"),
    ] {
        let mut all = vec!["simulate", "gentle-contact"];
        all.extend(&args);
        let o = flexarm(&all, dir.path());
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(says), "{args:?}: {err}");
        assert!(stdout(&o).is_empty(), "{args:?}");
    }
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
}

#[test]
fn a_pd_is_reported_with_its_gains() {
    let dir = tempfile::tempdir().unwrap();
    let o = flexarm(
        &[
            "simulate",
            "gentle-contact",
            "--pd",
            "20",
            "--torques",
            "rigid",
        ],
        dir.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    assert!(
        text.contains("PD on the motor angles of 20.0 rad/s"),
        "{text}"
    );
    assert!(text.lines().any(|l| l.starts_with("rigid ")), "{text}");
    assert!(!text.lines().any(|l| l.starts_with("flex ")), "{text}");
}
