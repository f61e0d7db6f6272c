//! The one gate (docs/model.md, "The check"): every command and the
//! workbench's edit path refuse the same bad settings with the same line,
//! exit 2, no output file, at once.

mod common;
use common::flexarm;
use flexarm::params::FIELDS;
use flexarm::presets::{self, Origin};
use flexarm::tui::app::{App, Editor, Mode, Msg, Notice};
use flexarm::tui::dispatch;
use std::path::Path;
use std::time::{Duration, Instant};

/// The exact inverse's settings that pass on their own.
const EXACT_OK: [&str; 4] = [
    "flex.hub=root",
    "trajectory.joint1.profile=quintic",
    "trajectory.joint2.profile=quintic",
    "flex.inverse=exact",
];

/// Bad combinations: settings that pass the check together, then the one
/// that makes it refuse, and a word the refusal must hold.
fn combinations() -> Vec<(Vec<&'static str>, &'static str, &'static str)> {
    let exact = EXACT_OK.to_vec();
    let cubic_exact = vec!["flex.hub=root", "trajectory.joint1.profile=quintic"];
    vec![
        // the exact inverse with the chord model
        (vec![], "flex.inverse=exact", "flex.hub = root"),
        // with the flexible link off
        (exact.clone(), "flex.enabled=false", "flex.enabled = true"),
        // with a moving cubic profile
        (cubic_exact, "flex.inverse=exact", "cubic"),
        (
            exact.clone(),
            "trajectory.joint2.profile=cubic",
            "joint2.profile = cubic",
        ),
        // with a damped surface: the contact force jumps
        (exact.clone(), "surface.damping=0.1", "surface.damping"),
        // beyond the cost budget: a million samples of the exact inverse,
        // or of 32 modes and 50 passes
        (exact, "trajectory.samples=1000000", "budget"),
        (
            vec!["flex.modes=32", "flex.iterations=50"],
            "trajectory.samples=1000000",
            "budget",
        ),
    ]
}

/// `--set` arguments for `settings`.
fn sets<'a>(settings: &[&'a str]) -> Vec<&'a str> {
    settings.iter().flat_map(|s| ["--set", s]).collect()
}

/// The one line of a refusal on stderr, without the program's prefix.
fn refusal(out: &std::process::Output, what: &str) -> String {
    assert_eq!(out.status.code(), Some(2), "{what}: {out:?}");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.lines().count(), 1, "{what}: {err}");
    assert!(out.stdout.is_empty(), "{what}: {out:?}");
    err.trim_end()
        .strip_prefix("flexarm: error: ")
        .unwrap_or_else(|| panic!("{what}: {err}"))
        .to_string()
}

/// The workbench on fig4d with `base`, then `last` typed into its field:
/// the status line's error, and the parameters left as they were.
fn workbench_refusal(base: &[&str], last: &str) -> String {
    let p = common::preset("fig4d", base);
    let mut app = App::new(
        p.check().expect("the base passes"),
        Origin::Embedded("fig4d".into()),
    );
    let before = app.doc.params.clone();
    let (key, value) = last.split_once('=').expect("key=value");
    let field = FIELDS.iter().position(|f| f.key == key).expect("a field");
    app.ui.mode = Mode::Editing(Editor {
        field,
        text: value.to_string(),
        error: None,
        replace: false,
    });
    dispatch(&mut app, Msg::Enter);
    assert_eq!(app.doc.params, before, "{last}: the edit is not taken");
    assert!(
        matches!(app.ui.mode, Mode::Editing(_)),
        "{last}: the editor stays open"
    );
    match &app.ui.notice {
        Some(Notice::Error(e)) => e.clone(),
        other => panic!("{last}: {other:?}"),
    }
}

#[test]
fn every_command_and_the_workbench_refuse_a_bad_combination_with_the_same_line() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let d = dir.path();
    let commands: Vec<(&str, Vec<&str>, Option<&str>)> = vec![
        (
            "run",
            vec!["run", "fig4d", "--csv", "out.csv"],
            Some("out.csv"),
        ),
        (
            "plot",
            vec!["plot", "fig4d", "--svg", "out.svg"],
            Some("out.svg"),
        ),
        (
            "sweep",
            vec![
                "sweep",
                "fig4d",
                "--vary",
                "surface.rx=1.3:1.4:2",
                "--csv",
                "grid.csv",
            ],
            Some("grid.csv"),
        ),
        ("report", vec!["report", "--out", "rep"], Some("rep")),
        (
            "simulate",
            vec!["simulate", "fig4d", "--csv", "sim.csv"],
            Some("sim.csv"),
        ),
        ("modes", vec!["modes", "fig4d"], None),
        ("check", vec!["check", "fig4d"], None),
    ];
    for (base, last, word) in combinations() {
        let mut settings = base.clone();
        settings.push(last);
        let expected = workbench_refusal(&base, last);
        assert!(expected.contains(word), "{settings:?}: {expected}");
        for (name, args, output) in &commands {
            let mut args = args.clone();
            args.extend(sets(&settings));
            let start = Instant::now();
            let out = flexarm(&args, d);
            let took = start.elapsed();
            let what = format!("{name} {settings:?}");
            assert_eq!(refusal(&out, &what), expected, "{what}");
            assert!(took < Duration::from_secs(2), "{what}: {took:?}");
            if let Some(file) = output {
                assert!(!d.join(file).exists(), "{what}: {file} was written");
            }
        }
    }
}

#[test]
fn a_sweep_whose_grid_holds_a_refused_case_refuses_before_solving_and_names_it() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let mut args = vec![
        "sweep",
        "fig4d",
        "--vary",
        "surface.damping=0:0.2:3",
        "--csv",
        "grid.csv",
    ];
    args.extend(sets(&EXACT_OK));
    let start = Instant::now();
    let out = flexarm(&args, dir.path());
    let line = refusal(&out, "sweep of the damping");
    assert!(start.elapsed() < Duration::from_secs(2));
    assert!(
        line.starts_with("--vary surface.damping = 0.1 N·s/m: flex.inverse = exact refuses surface.damping = 0.1"),
        "{line}"
    );
    assert!(!dir.path().join("grid.csv").exists());
    // the issue's own: a moving cubic under the exact inverse, from the
    // grid's second value on (a travel of 0 does not move)
    let mut args = vec!["sweep", "fig3a", "--vary", "trajectory.joint2.travel=0:1:3"];
    args.extend(sets(&[
        "flex.hub=root",
        "trajectory.joint1.profile=quintic",
        "flex.inverse=exact",
        "trajectory.joint2.travel=0",
    ]));
    let line = refusal(&flexarm(&args, dir.path()), "sweep of the travel");
    assert!(
        line.starts_with("--vary trajectory.joint2.travel = 0.5 rad: flex.inverse = exact refuses trajectory.joint2.profile = cubic"),
        "{line}"
    );
}

#[test]
fn a_preset_file_the_check_refuses_is_refused_with_the_checks_own_line() {
    let dir = tempfile::tempdir().expect("a temporary directory");
    let mut p = presets::load_embedded("fig4d").expect("fig4d");
    for a in EXACT_OK {
        p.apply_assignment(a).expect("valid");
    }
    p.trajectory.samples = 1_000_000;
    let path = dir.path().join("heavy.toml");
    std::fs::write(&path, p.to_toml_string()).expect("written");
    let expected = p.check().expect_err("over the budget").to_string();
    let out = flexarm(&["run", path.to_str().expect("utf-8")], Path::new("."));
    assert_eq!(refusal(&out, "run heavy.toml"), expected);
}

#[test]
fn the_cost_refusal_docs_model_md_shows_is_the_programs() {
    let doc = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/model.md"))
        .expect("docs/model.md");
    let start = doc
        .find("`the exact inverse would take about")
        .expect("the example in docs/model.md");
    let rest = &doc[start + 1..];
    let shown = &rest[..rest.find('`').expect("its closing quote")];
    let shown: Vec<&str> = shown.split_whitespace().collect();
    let mut args = vec!["run", "gentle-contact"];
    args.extend(sets(&EXACT_OK));
    args.extend(["--set", "trajectory.samples=1000000"]);
    let line = refusal(&flexarm(&args, Path::new(".")), "the documented refusal");
    assert_eq!(line.split_whitespace().collect::<Vec<_>>(), shown);
}
