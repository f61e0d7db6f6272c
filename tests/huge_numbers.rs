//! Extreme values, as a user can type them, are never printed in full: no
//! line of any output holds a run of more than 20 digits (`{}` of 1e300 has
//! 301, of 1e-300 300 zeros; src/format.rs writes them 1e300, 1e-300). And a
//! preset that is a symbolic link loop says so.

mod common;
use common::{flexarm, stderr, stdout};

use std::path::Path;
use std::process::Output;

/// The longest run of ASCII digits in `text`.
fn longest_digit_run(text: &str) -> usize {
    text.split(|c: char| !c.is_ascii_digit())
        .map(str::len)
        .max()
        .unwrap_or(0)
}

/// Every line of `text` (named `what` in a failure) without a run of more
/// than 20 digits.
fn assert_no_long_runs(what: &str, text: &str) {
    for line in text.lines() {
        let run = longest_digit_run(line);
        let shown: String = line.chars().take(200).collect();
        assert!(run <= 20, "{what}: a run of {run} digits in\n{shown}");
    }
}

/// Run `args` in `dir`, check both streams, and give the output back.
fn check(args: &[&str], dir: &Path) -> Output {
    let o = flexarm(args, dir);
    let what = args.join(" ");
    assert_no_long_runs(&what, &String::from_utf8_lossy(&o.stdout));
    assert_no_long_runs(&what, &String::from_utf8_lossy(&o.stderr));
    o
}

/// Every key whose range starts at 0 (or reaches across it) at 1e-300.
const TINY: [&str; 11] = [
    "surface.damping=1e-300",
    "flex.damping_ratio=1e-300",
    "arm.tip_mass=1e-300",
    "arm.tip_inertia=1e-300",
    "arm.gravity=1e-300",
    "arm.ih1=1e-300",
    "arm.ih2=1e-300",
    "arm.hub_inertia_ratio=1e-300",
    "surface.rx=1e-300",
    "trajectory.joint1.start=1e-300",
    "trajectory.joint2.travel=1e-300",
];

/// The largest values the ranges allow.
const HUGE: [&str; 9] = [
    "surface.stiffness=1e10",
    "arm.ei2=1e10",
    "arm.tip_mass=1e6",
    "arm.ih1=1e10",
    "arm.ih2=1e10",
    "arm.tip_inertia=1e8",
    "surface.damping=1e9",
    "arm.rho1=10000",
    "arm.rho2=10000",
];

fn with<'a>(head: &[&'a str], sets: &[&'a str]) -> Vec<&'a str> {
    let mut args = head.to_vec();
    args.extend(common::set_args(sets));
    args
}

#[test]
fn the_issues_reproducers_print_short_numbers() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let o = check(
        &[
            "plot",
            "fig4d",
            "--compare",
            "surface.stiffness=1e300,1e301",
            "--svg",
            "x.svg",
        ],
        d,
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("surface.stiffness = 1e300 is out of range"));
    let o = check(
        &[
            "sweep",
            "fig4d",
            "--vary",
            "surface.stiffness=1e299:1e300:3",
        ],
        d,
    );
    assert_eq!(o.status.code(), Some(2));
    // in range, a sweep over tiny values: the axis, the cells, the grid step
    let o = check(
        &[
            "sweep",
            "fig4d",
            "--vary",
            "surface.damping=1e-300:1e-299:3",
        ],
        d,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    assert!(text.contains("5.5e-300"), "{text}");
    assert!(text.contains("(grid step 4.5e-300)"), "{text}");
    let o = check(
        &[
            "sweep",
            "fig4d",
            "--vary",
            "surface.damping=1e-300:1e-299:3",
            "--json",
        ],
        d,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let o = check(
        &["sweep", "fig4d", "--vary", "surface.stiffness=1e9:1e10:3"],
        d,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let o = check(&with(&["run", "fig4d"], &["flex.damping_ratio=1e-300"]), d);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stdout(&o).contains("3 modes, zeta 1e-300\n"),
        "{}",
        stdout(&o)
    );
    let o = check(&with(&["run", "fig4d"], &["flex.damping_ratio=1e40"]), d);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn extreme_values_in_range_print_short_numbers() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    for sets in [&TINY[..], &HUGE[..]] {
        for head in [
            &["run", "fig4d"][..],
            &["run", "fig4d", "--json"],
            &["check", "fig4d"],
            &["modes", "fig4d"],
            &["modes", "fig4d", "--compare"],
            &["plot", "fig4d", "--svg", "-"],
        ] {
            let o = check(&with(head, sets), d);
            assert!(o.status.success(), "{head:?}: {}", stderr(&o));
        }
        // the forward check on a coarse grid (it integrates every sample)
        let mut coarse = sets.to_vec();
        coarse.push("trajectory.samples=201");
        let o = check(&with(&["simulate", "fig4d"], &coarse), d);
        assert!(o.status.code().is_some(), "{}", stderr(&o));
    }
    let o = check(
        &[
            "plot",
            "fig4d",
            "--compare",
            "surface.damping=1e-300,2e-300",
            "--svg",
            "-",
        ],
        d,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stdout(&o).contains("damping = 1e-300"),
        "a legend of 1e-300"
    );
    let o = check(&["keys"], d);
    assert!(o.status.success());
}

#[test]
fn a_preset_file_with_huge_values_is_refused_in_short_numbers() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(d.join("big.toml"), "[surface]\nstiffness = 1e300\n").unwrap();
    std::fs::write(d.join("samples.toml"), "[trajectory]\nsamples = 1e300\n").unwrap();
    std::fs::write(d.join("tiny.toml"), "[surface]\ndamping = 1e-300\n").unwrap();
    for cmd in ["run", "check"] {
        let o = check(&[cmd, "big.toml"], d);
        assert_eq!(o.status.code(), Some(2));
        assert!(
            stderr(&o).contains("big.toml: surface.stiffness = 1e300 is out of range"),
            "{}",
            stderr(&o)
        );
        let o = check(&[cmd, "samples.toml"], d);
        assert_eq!(o.status.code(), Some(2));
        let o = check(&[cmd, "tiny.toml"], d);
        assert!(o.status.success(), "{}", stderr(&o));
    }
}

#[cfg(unix)]
#[test]
fn a_symbolic_link_loop_says_so() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::os::unix::fs::symlink("loop.toml", d.join("loop.toml")).unwrap();
    std::os::unix::fs::symlink("b.toml", d.join("a.toml")).unwrap();
    std::os::unix::fs::symlink("a.toml", d.join("b.toml")).unwrap();
    std::os::unix::fs::symlink("gone.toml", d.join("dangling.toml")).unwrap();
    for (file, said) in [
        (
            "loop.toml",
            "a symbolic link loop (too many levels of links)",
        ),
        ("a.toml", "a symbolic link loop (too many levels of links)"),
        (
            "dangling.toml",
            "a symbolic link to a missing file (gone.toml)",
        ),
    ] {
        for cmd in ["run", "check"] {
            let o = flexarm(&[cmd, file], d);
            assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
            assert_eq!(stderr(&o), format!("flexarm: error: {file}: {said}\n"));
        }
    }
}

/// The workbench's panels, readouts and status line with every key at
/// 1e-300 and at its largest value, each panel focused in turn.
#[test]
fn the_workbench_shows_short_numbers() {
    use flexarm::tui::app::{App, Msg};
    use flexarm::tui::dispatch;
    use ratatui::backend::TestBackend;
    use ratatui::Terminal;
    use std::time::Duration;
    for sets in [&TINY[..], &HUGE[..]] {
        let mut a = App::with_preset("fig4d").expect("embedded preset");
        a.modify_params(|p| {
            for s in sets {
                p.apply_assignment(s).expect("in range");
            }
        })
        .expect("checked");
        dispatch(&mut a, Msg::Tick(Duration::ZERO));
        a.ui.cursor_t = 1.0;
        for (w, h) in [(120, 40), (80, 24)] {
            for panel in 0..5 {
                dispatch(&mut a, Msg::Resize(w, h));
                let mut t = Terminal::new(TestBackend::new(w, h)).expect("test terminal");
                t.draw(|f| f.render_widget(&a, f.area())).expect("draw");
                let text = format!("{}", t.backend());
                assert_no_long_runs(&format!("{sets:?} {w}x{h} panel {panel}"), &text);
                dispatch(&mut a, Msg::NextPanel);
            }
        }
    }
}
