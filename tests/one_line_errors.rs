//! Every error is one line on stderr, `flexarm: error: …`: clap's usage
//! errors as flexarm's own (exit 2, the option, the value, what is allowed),
//! and a failed write to stdout (exit 1); a closed pipe ends quietly.

mod common;
use common::{flexarm, stderr};

use std::io::BufRead;
use std::process::{Command, Output, Stdio};

const BIN: &str = env!("CARGO_BIN_EXE_flexarm");

/// The one line on stderr of a refused command line, checked: exit
/// `code`, nothing on stdout.
fn one_line(o: &Output, code: i32, what: &str) -> String {
    let err = stderr(o);
    assert_eq!(o.status.code(), Some(code), "{what}: {err}");
    assert_eq!(err.lines().count(), 1, "{what}: {err}");
    assert!(err.ends_with('\n'), "{what}: {err:?}");
    assert!(err.starts_with("flexarm: error: "), "{what}: {err}");
    assert!(o.stdout.is_empty(), "{what}: stdout {:?}", o.stdout);
    err.trim_end().to_string()
}

/// The usage errors clap finds, and the numbers taken as text: each the
/// whole line.
#[test]
fn usage_errors_are_one_line_naming_the_option_and_value() {
    let dir = tempfile::tempdir().unwrap();
    let cases: &[(&[&str], &str)] = &[
        (
            &["run"],
            "missing PRESET (a preset file or embedded name, see `flexarm presets`) (see `flexarm run --help`)",
        ),
        (
            &["run", "fig4d", "--jsn"],
            "--jsn: unknown option, did you mean `--json`? (see `flexarm run --help`)",
        ),
        (
            &["run", "fig4d", "--set"],
            "--set: no value given, expected KEY=VALUE (see `flexarm run --help`)",
        ),
        (
            &["report"],
            "missing --out DIR (see `flexarm report --help`)",
        ),
        (
            &["modes", "--count", "3.0"],
            "--count 3.0: allowed a whole number from 1 to 8",
        ),
        (
            &["modes", "--count", "-1"],
            "--count -1: allowed a whole number from 1 to 8",
        ),
        (
            &["simulate", "--pd", "-1"],
            "--pd -1: allowed a number from 0.1 to 1000 rad/s",
        ),
        (
            &["--theme", "purple"],
            "--theme purple: allowed dark or light (see `flexarm --help`)",
        ),
        (
            &["tui", "--theme", "drak"],
            "--theme drak: allowed dark or light, did you mean `dark`? (see `flexarm tui --help`)",
        ),
        (
            &["run", "fig4d", "--json=yes"],
            "--json yes: --json takes no value (see `flexarm run --help`)",
        ),
        (
            &["--set", "arm.l1=1", "run", "fig4d"],
            "run: a command comes first, before any option or preset (see `flexarm run --help`)",
        ),
        (
            &["--theme", "dark", "modes"],
            "modes: a command comes first, before any option or preset (see `flexarm modes --help`)",
        ),
        (
            &["fig4d", "run"],
            "run: a command comes first, before any option or preset (here after PRESET) (see `flexarm --help`)",
        ),
    ];
    for (args, line) in cases {
        let o = flexarm(args, dir.path());
        let got = one_line(&o, 2, &format!("{args:?}"));
        assert_eq!(got, format!("flexarm: error: {line}"), "{args:?}");
    }
}

/// User text echoed in a usage error is escaped and cut.
#[test]
fn hostile_text_is_escaped_and_cut() {
    let dir = tempfile::tempdir().unwrap();
    let long = format!("--x\u{1b}[31m{}", "y".repeat(500));
    let o = flexarm(&["run", "fig4d", &long], dir.path());
    let line = one_line(&o, 2, "hostile option");
    assert!(!line.contains('\u{1b}'), "{line}");
    assert!(line.contains("\\u{1b}[31m"), "{line}");
    assert!(line.len() < 200, "{line}");
    let o = flexarm(&["--theme", "dark\u{7}"], dir.path());
    let line = one_line(&o, 2, "hostile value");
    assert!(
        line.contains("--theme dark\\u{7}: allowed dark or light"),
        "{line}"
    );
}

/// A near miss of a command or of an embedded preset's name is one line
/// with what it most likely meant; a word near neither has no suggestion.
#[test]
fn near_misses_of_commands_and_presets_say_what_they_meant() {
    let dir = tempfile::tempdir().unwrap();
    let list = "(embedded presets: fig3a, fig3b, fig3c, fig3d, fig4a, fig4b, fig4c, fig4d, fig5a, fig5b, fig5c, fig5d, free-motion, gentle-contact, quintic-profile)";
    let cases: &[(&[&str], String)] = &[
        (
            &["rnu", "fig4d"],
            "rnu: no such command or preset, did you mean `run`? (see `flexarm --help`)".into(),
        ),
        (
            &["--theme", "dark", "runn", "fig4d", "--json"],
            "runn: no such command or preset, did you mean `run`? (see `flexarm --help`)".into(),
        ),
        (
            &["key"],
            "key: no such command or preset, did you mean `keys`? (see `flexarm --help`)".into(),
        ),
        (
            &["preset"],
            "preset: no such command or preset, did you mean `presets`? (see `flexarm --help`)"
                .into(),
        ),
        (
            &["simulat"],
            "simulat: no such command or preset, did you mean `simulate`? (see `flexarm --help`)"
                .into(),
        ),
        (
            &["Fig4d"],
            format!("no preset named `Fig4d` and no such file, did you mean `fig4d`? {list}"),
        ),
        (
            &["run", "Fig4d"],
            format!("no preset named `Fig4d` and no such file, did you mean `fig4d`? {list}"),
        ),
        (
            &["plot", "fig4dd", "--svg", "-"],
            format!("no preset named `fig4dd` and no such file, did you mean `fig4d`? {list}"),
        ),
        (
            &["run", "gentle-contcat"],
            format!(
                "no preset named `gentle-contcat` and no such file, did you mean `gentle-contact`? {list}"
            ),
        ),
        // near nothing: no suggestion
        (
            &["abc"],
            format!("no preset named `abc` and no such file {list}"),
        ),
        // an explicit `tui`: the word is a preset, not a command
        (
            &["tui", "key"],
            format!("no preset named `key` and no such file {list}"),
        ),
        (
            &["fig4a", "fig4b"],
            "fig4b: unexpected argument after PRESET (see `flexarm --help`)".into(),
        ),
    ];
    for (args, want) in cases {
        let o = flexarm(args, dir.path());
        let line = one_line(&o, 2, &format!("{args:?}"));
        assert_eq!(line, format!("flexarm: error: {want}"), "{args:?}");
    }
    // a file of the command's near-miss name is the workbench's preset
    std::fs::write(dir.path().join("key"), "not = [toml").unwrap();
    let o = flexarm(&["key"], dir.path());
    let line = one_line(&o, 2, "a file named key");
    assert!(
        line.starts_with("flexarm: error: key: TOML syntax error"),
        "{line}"
    );
}

/// Bad command lines across every subcommand: one line, exit 2.
#[test]
fn every_bad_command_line_is_one_line_and_exit_2() {
    let dir = tempfile::tempdir().unwrap();
    let cases: &[&[&str]] = &[
        &["--jsn"],
        &["--theme"],
        &["--theme", "purple"],
        &["--set"],
        &["--set", "a=1", "run", "fig4d"],
        &["fig4d", "--set", "a=1", "modes"],
        &["nosuchpreset"],
        &["--theme", "dark", "keys", "--all"],
        &["help", "runn"],
        &["help", "run", "x"],
        &["tui", "fig4d", "extra"],
        &["tui", "--theme", "x"],
        &["tui", "fig4d"],
        &["run"],
        &["run", "nosuch"],
        &["run", "fig4d", "extra"],
        &["run", "fig4d", "-x"],
        &["run", "fig4d", "--csv"],
        &["run", "fig4d", "--csv", "-", "--json"],
        &["run", "fig4d", "--set", "surface.colour=3"],
        &["run", "fig4d", "--set", "surface.rx=far"],
        &["run", "fig4d", "--set", "arm.l2=-1"],
        &["run", "fig4d", "--set", "alpha_deg"],
        &["check"],
        &["check", "fig4d", "--set", "flex.modes=0"],
        &["check", "fig4d", "--json"],
        &["presets", "x"],
        &["keys", "--all"],
        &["report"],
        &["report", "--out"],
        &["report", "--out", "r", "--set", "arm.zz=1"],
        &["plot"],
        &["plot", "fig4d"],
        &["plot", "fig4d", "--svg"],
        &["plot", "fig4d", "--svg", "-", "--series", "force,forse"],
        &["plot", "fig4d", "--svg", "-", "--series"],
        &[
            "plot",
            "fig4d",
            "--svg",
            "-",
            "--compare",
            "surface.alpha_deg=90",
        ],
        &[
            "plot",
            "fig4d",
            "--svg",
            "-",
            "--compare",
            "flex.hub=chord,root",
        ],
        &["modes", "--count"],
        &["modes", "--count", "3.0"],
        &["modes", "--count", "-1"],
        &["modes", "--count", "9"],
        &["modes", "--compare=yes"],
        &["simulate", "--pd"],
        &["simulate", "--pd", "-1"],
        &["simulate", "--pd", "-inf"],
        &["simulate", "--pd", "fast"],
        &["simulate", "--torques", "all"],
        &["simulate", "--csv", "-", "--json"],
        &["sweep"],
        &["sweep", "--vary"],
        &["sweep", "--vary", "surface.alpha_deg=90:120"],
        &["sweep", "--vary", "surface.zz=1:2:3"],
        &[
            "sweep",
            "--vary",
            "surface.alpha_deg=90:120:3",
            "--objective",
            "speed",
        ],
        &[
            "sweep",
            "--vary",
            "surface.alpha_deg=90:120:3",
            "--csv",
            "-",
            "--json",
        ],
        &["sweep", "--objective"],
    ];
    for args in cases {
        let o = flexarm(args, dir.path());
        one_line(&o, 2, &format!("{args:?}"));
    }
    assert!(!dir.path().join("r").exists(), "report made its directory");
    // not UTF-8: clap's own first line
    let o = Command::new(BIN)
        .arg("run")
        .arg(<std::ffi::OsStr as std::os::unix::ffi::OsStrExt>::from_bytes(b"\xff"))
        .output()
        .unwrap();
    let line = one_line(&o, 2, "invalid UTF-8");
    assert!(line.contains("invalid UTF-8"), "{line}");
}

/// `sh -c 'exec flexarm ARGS >&-'`: the binary with its stdout closed.
fn stdout_closed(args: &str) -> Output {
    Command::new("sh")
        .arg("-c")
        .arg(format!("exec \"$0\" {args} >&-"))
        .arg(BIN)
        .output()
        .unwrap()
}

/// `flexarm ARGS` with stdout on /dev/full.
fn stdout_full(args: &[&str]) -> Output {
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .unwrap();
    Command::new(BIN)
        .args(args)
        .stdout(full)
        .stderr(Stdio::piped())
        .output()
        .unwrap()
}

#[test]
fn a_failed_write_to_stdout_is_one_line_and_exit_1() {
    const FULL: &str = "flexarm: error: writing to stdout: No space left on device (os error 28)";
    const CLOSED: &str = "flexarm: error: writing to stdout: stdout is closed (or is /dev/null opened read-write, which is how a closed one looks)";
    for (args, line) in [
        (&["--help"][..], FULL),
        (&["--version"], FULL),
        (&["run", "fig4d"], FULL),
        (&["run", "fig4d", "--csv", "-"], FULL),
        (&["keys"], FULL),
    ] {
        let o = stdout_full(args);
        assert_eq!(one_line(&o, 1, &format!("{args:?} > /dev/full")), line);
    }
    for args in ["--help", "run fig4d", "run fig4d --csv -", "check fig4d"] {
        let o = stdout_closed(args);
        assert_eq!(one_line(&o, 1, &format!("{args} >&-")), CLOSED);
    }
    // stdout on /dev/null is written, not closed
    let o = Command::new("sh")
        .arg("-c")
        .arg("exec \"$0\" check fig4d >/dev/null")
        .arg(BIN)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(o.stderr.is_empty());
}

/// `flexarm ARGS | head -1`: the first line read, then the pipe closed.
fn head_1(args: &[&str]) -> (String, Output) {
    let mut child = Command::new(BIN)
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = String::new();
    {
        let out = child.stdout.take().unwrap();
        std::io::BufReader::new(out).read_line(&mut first).unwrap();
    }
    (first, child.wait_with_output().unwrap())
}

#[test]
fn a_closed_pipe_ends_quietly() {
    for args in [&["--help"][..], &["run", "fig4d", "--csv", "-"]] {
        let (first, o) = head_1(args);
        assert!(!first.is_empty(), "{args:?}");
        assert_eq!(o.status.code(), Some(0), "{args:?}: {}", stderr(&o));
        assert!(o.stderr.is_empty(), "{args:?}: {}", stderr(&o));
    }
}

/// The sweep's rows to a full stdout: the error alone, not the title and
/// conclusion that follow the rows.
#[test]
fn a_sweep_to_a_full_stdout_says_only_why() {
    let o = stdout_full(&[
        "sweep",
        "fig4a",
        "--vary",
        "surface.alpha_deg=90:120:31",
        "--csv",
        "-",
    ]);
    assert_eq!(
        stderr(&o),
        "flexarm: error: writing to stdout: No space left on device (os error 28)\n"
    );
    assert_eq!(o.status.code(), Some(1));
}
