//! Files you can trust: the outputs are written atomically, never through a
//! planted link, say truly what happened when a signal comes, leave no
//! litter, never overwrite the input, and are checked before the work; a
//! report directory is all old or all new.

mod common;
use common::{ended_by, flexarm, names, stderr};

use std::os::unix::fs::PermissionsExt;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const BIN: &str = env!("CARGO_BIN_EXE_flexarm");

/// Send `signal` to `pid`.
fn kill(pid: u32, signal: i32) {
    let _ = Command::new("kill")
        .arg(format!("-{signal}"))
        .arg(pid.to_string())
        .status();
}

/// Wait until a temporary file of ours appears in `dir` (or `limit` passes).
fn wait_for_temporary(dir: &Path, limit: Duration) -> Option<PathBuf> {
    let started = Instant::now();
    while started.elapsed() < limit {
        if let Some(e) = std::fs::read_dir(dir)
            .ok()?
            .flatten()
            .find(|e| e.file_name().to_string_lossy().starts_with(".flexarm-tmp-"))
        {
            return Some(e.path());
        }
        std::thread::sleep(Duration::from_micros(200));
    }
    None
}

/// Whether `text` is a whole CSV of fig4d with `rows` samples.
fn whole_csv(text: &str, rows: usize) -> bool {
    text.starts_with("t,") && text.ends_with('\n') && text.lines().count() == rows + 1
}

#[test]
fn links_planted_at_every_old_temporary_name_are_never_followed() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(d.join("victim.txt"), "precious\n").unwrap();
    // the old scheme's names: .NAME.tmp-PID for every PID the system can give
    let pid_max: u32 = std::fs::read_to_string("/proc/sys/kernel/pid_max")
        .ok()
        .and_then(|t| t.trim().parse().ok())
        .unwrap_or(32768)
        .min(1 << 16);
    for name in ["out.csv", "out.svg"] {
        for pid in 1..=pid_max {
            std::os::unix::fs::symlink(d.join("victim.txt"), d.join(format!(".{name}.tmp-{pid}")))
                .unwrap();
        }
    }
    let o = flexarm(&["run", "fig4d", "--csv", "out.csv"], d);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = flexarm(&["plot", "fig4d", "--svg", "out.svg"], d);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        std::fs::read_to_string(d.join("victim.txt")).unwrap(),
        "precious\n"
    );
    for name in ["out.csv", "out.svg"] {
        let m = std::fs::symlink_metadata(d.join(name)).unwrap();
        assert!(m.file_type().is_file(), "{name} is a regular file");
    }
    assert!(std::fs::read_to_string(d.join("out.csv"))
        .unwrap()
        .starts_with("t,"));
    // a link where the final name is: refused, in one line, nothing written
    std::os::unix::fs::symlink(d.join("victim.txt"), d.join("final.csv")).unwrap();
    std::os::unix::fs::symlink(d.join("victim.txt"), d.join("final.svg")).unwrap();
    std::os::unix::fs::symlink(d.join("elsewhere"), d.join("rep")).unwrap();
    for args in [
        &["run", "fig4d", "--csv", "final.csv"][..],
        &["plot", "fig4d", "--svg", "final.svg"],
        &[
            "sweep",
            "fig4d",
            "--vary",
            "surface.rx=1.3:1.4:2",
            "--csv",
            "final.csv",
        ],
        &[
            "simulate",
            "fig4d",
            "--torques",
            "rigid",
            "--csv",
            "final.csv",
        ],
        &["report", "--out", "rep"],
    ] {
        let started = Instant::now();
        let o = flexarm(args, d);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        let err = stderr(&o);
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains("is a symbolic link (to "), "{args:?}: {err}");
        assert!(
            err.contains("does not write through links"),
            "{args:?}: {err}"
        );
        assert!(
            started.elapsed() < Duration::from_secs(2),
            "{args:?}: refused before the work"
        );
    }
    assert_eq!(
        std::fs::read_to_string(d.join("victim.txt")).unwrap(),
        "precious\n"
    );
    assert!(!d.join("elsewhere").exists());
    assert!(std::fs::symlink_metadata(d.join("final.csv"))
        .unwrap()
        .file_type()
        .is_symlink());
    // no temporary file of ours is left
    assert!(!names(d).iter().any(|n| n.starts_with(".flexarm-tmp-")));
}

#[test]
fn a_new_file_gets_the_umask_permissions_and_an_old_one_keeps_its_own() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let o = Command::new("sh")
        .arg("-c")
        .arg("umask 027; exec \"$0\" run fig4d --csv new.csv")
        .arg(BIN)
        .current_dir(d)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let mode = |n: &str| std::fs::metadata(d.join(n)).unwrap().permissions().mode() & 0o777;
    assert_eq!(mode("new.csv"), 0o640, "0666 less the umask 027");
    std::fs::write(d.join("old.csv"), "old\n").unwrap();
    std::fs::set_permissions(d.join("old.csv"), std::fs::Permissions::from_mode(0o604)).unwrap();
    let o = flexarm(&["run", "fig4d", "--csv", "old.csv"], d);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(mode("old.csv"), 0o604);
    assert!(std::fs::read_to_string(d.join("old.csv"))
        .unwrap()
        .starts_with("t,"));
}

/// The race of a SIGTERM with the write: whatever the moment, the message
/// says what is true and the file is the old one or the whole new one.
#[test]
fn a_signal_at_any_moment_of_a_write_is_told_as_it_is() {
    const TRIES: usize = 200;
    const SAMPLES: usize = 5000;
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let args = [
        "run".to_string(),
        "fig4d".to_string(),
        "--set".to_string(),
        format!("trajectory.samples={SAMPLES}"),
        "--csv".to_string(),
        "out.csv".to_string(),
    ];
    // how long an uninterrupted run takes
    let started = Instant::now();
    let o = Command::new(BIN)
        .args(&args)
        .current_dir(d)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let whole = started.elapsed();
    let (mut kept, mut written, mut before) = (0, 0, 0);
    for i in 0..TRIES {
        std::fs::write(d.join("out.csv"), "old\n").unwrap();
        let child = Command::new(BIN)
            .args(&args)
            .current_dir(d)
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        // moments spread over the whole run and a little past it
        std::thread::sleep(whole.mul_f64(1.2 * i as f64 / TRIES as f64));
        kill(child.id(), 15);
        let o = child.wait_with_output().unwrap();
        let err = stderr(&o);
        let text = std::fs::read_to_string(d.join("out.csv")).unwrap();
        use std::os::unix::process::ExitStatusExt;
        if err.contains("the old one is kept, unchanged") {
            assert!(ended_by(&o.status, 15), "{:?} {err}", o.status);
            assert_eq!(text, "old\n", "try {i}: {err}");
            kept += 1;
        } else if err.contains("written, then interrupted by SIGTERM") || o.status.success() {
            assert!(whole_csv(&text, SAMPLES), "try {i}: {err}");
            written += 1;
        } else {
            // ended by the signal's default action: before the write
            // started, or after it was done
            assert_eq!(o.status.signal(), Some(15), "try {i}: {:?} {err}", o.status);
            assert!(err.is_empty(), "try {i}: {err}");
            assert!(text == "old\n" || whole_csv(&text, SAMPLES), "try {i}");
            before += 1;
        }
        assert_eq!(err.lines().count().min(1), err.lines().count(), "{err}");
        assert_eq!(names(d), ["out.csv"], "try {i}: no litter");
    }
    eprintln!(
        "{TRIES} tries: {kept} kept the old file, {written} wrote it, {before} ended by default"
    );
    assert!(kept > 0, "some signals came during the write");
}

#[test]
fn every_terminating_signal_during_a_write_keeps_the_old_file_and_no_litter() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    for (signal, name) in [
        (3, "SIGQUIT"),
        (10, "SIGUSR1"),
        (14, "SIGALRM"),
        (1, "SIGHUP"),
    ] {
        // the signal is sent once the temporary is seen; a write that ends
        // before it lands is whole (the race test above counts those) and
        // is tried again, up to ten times
        let mut attempt = 0;
        let (o, err) = loop {
            attempt += 1;
            std::fs::write(d.join("out.csv"), "old\n").unwrap();
            let child = Command::new(BIN)
                .args([
                    "run",
                    "fig4d",
                    "--set",
                    "trajectory.samples=100000",
                    "--csv",
                    "out.csv",
                ])
                .current_dir(d)
                .stdout(Stdio::null())
                .stderr(Stdio::piped())
                .spawn()
                .unwrap();
            let tmp = wait_for_temporary(d, Duration::from_secs(20));
            assert!(tmp.is_some(), "{name}: the write started");
            kill(child.id(), signal);
            let o = child.wait_with_output().unwrap();
            let err = stderr(&o);
            if o.status.success() && attempt < 10 {
                let text = std::fs::read_to_string(d.join("out.csv")).unwrap();
                assert_eq!(text.lines().count(), 100_001, "{name}: written whole");
                assert_eq!(names(d), ["out.csv"], "{name}: no litter");
                continue;
            }
            break (o, err);
        };
        assert!(ended_by(&o.status, signal), "{name}: {:?} {err}", o.status);
        assert_eq!(
            err.trim_end(),
            format!("flexarm: error: --csv out.csv: interrupted by {name}; the old one is kept, unchanged")
        );
        assert_eq!(std::fs::read_to_string(d.join("out.csv")).unwrap(), "old\n");
        assert_eq!(names(d), ["out.csv"], "{name}: no litter");
    }
}

#[test]
fn what_sigkill_leaves_is_recognised_and_removed_by_the_next_write() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let mut child = Command::new(BIN)
        .args([
            "run",
            "fig4d",
            "--set",
            "trajectory.samples=200000",
            "--csv",
            "out.csv",
        ])
        .current_dir(d)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let tmp = wait_for_temporary(d, Duration::from_secs(20)).expect("the write started");
    kill(child.id(), 9);
    child.wait().unwrap();
    let left = tmp.file_name().unwrap().to_string_lossy().into_owned();
    assert!(
        left.starts_with(&format!(".flexarm-tmp-{}-", child.id())) && left.ends_with("-out.csv"),
        "{left}"
    );
    assert!(tmp.exists(), "SIGKILL cannot be handled: the file stays");
    // found a little later (a temporary less than a second old may be one
    // whose writer has not locked it yet)
    let age = |p: &Path| {
        std::fs::File::options()
            .write(true)
            .open(p)
            .and_then(|f| f.set_modified(std::time::SystemTime::now() - Duration::from_secs(60)))
            .unwrap();
    };
    age(&tmp);
    // one whose writer still holds it (this test, standing for a live
    // process, in this PID namespace or any other) is not touched
    let live = d.join(".flexarm-tmp-1-abcdefghij-out.csv");
    std::fs::write(&live, "busy").unwrap();
    age(&live);
    let lock = std::fs::File::open(&live).unwrap();
    rustix::fs::flock(&lock, rustix::fs::FlockOperation::LockExclusive).unwrap();
    let o = flexarm(&["run", "fig4d", "--csv", "other.csv"], d);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(!tmp.exists(), "the stale file is removed by the next write");
    assert!(live.exists());
    assert_eq!(names(d).len(), 2, "{:?}", names(d));
}

#[test]
fn an_output_that_is_the_input_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let o = flexarm(&["run", "fig4d", "--csv", "-"], d);
    assert!(o.status.success());
    std::fs::copy(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("presets/fig4d.toml"),
        d.join("my.toml"),
    )
    .unwrap();
    let original = std::fs::read_to_string(d.join("my.toml")).unwrap();
    std::os::unix::fs::symlink(d.join("my.toml"), d.join("link.toml")).unwrap();
    std::fs::hard_link(d.join("my.toml"), d.join("hard.toml")).unwrap();
    for args in [
        &["run", "my.toml", "--csv", "my.toml"][..],
        &["run", "link.toml", "--csv", "my.toml"],
        &["run", "my.toml", "--csv", "hard.toml"],
        &["run", "./my.toml", "--csv", "my.toml"],
        &["plot", "my.toml", "--svg", "my.toml"],
        &[
            "sweep",
            "my.toml",
            "--vary",
            "surface.rx=1.3:1.4:2",
            "--csv",
            "my.toml",
        ],
        &[
            "simulate",
            "my.toml",
            "--torques",
            "rigid",
            "--csv",
            "my.toml",
        ],
    ] {
        let o = flexarm(args, d);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let err = stderr(&o);
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(": is the input "), "{args:?}: {err}");
        assert!(err.contains("choose another file"), "{args:?}: {err}");
    }
    assert_eq!(
        std::fs::read_to_string(d.join("my.toml")).unwrap(),
        original
    );
}

#[test]
fn targets_are_checked_before_the_work() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    // 10 000 cases would take many seconds; each refusal takes none
    let sweep = |csv: &str| {
        vec![
            "sweep".to_string(),
            "fig4a".to_string(),
            "--vary".to_string(),
            "surface.rx=1.2:1.6:100".to_string(),
            "--vary".to_string(),
            "surface.alpha_deg=90:120:100".to_string(),
            "--csv".to_string(),
            csv.to_string(),
        ]
    };
    std::fs::create_dir(d.join("adir")).unwrap();
    std::fs::write(d.join("afile"), "").unwrap();
    for (csv, why) in [
        (
            "/dev/full",
            "--csv /dev/full: is a character device, not a regular file",
        ),
        ("adir", "--csv adir: is a directory"),
        (
            "missing/out.csv",
            "--csv missing/out.csv: directory missing does not exist",
        ),
        (
            "afile/out.csv",
            "--csv afile/out.csv: afile is not a directory",
        ),
    ] {
        let args = sweep(csv);
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let started = Instant::now();
        let o = flexarm(&args, d);
        assert_eq!(o.status.code(), Some(2), "{csv}");
        assert_eq!(stderr(&o).trim_end(), format!("flexarm: error: {why}"));
        assert!(
            started.elapsed() < Duration::from_secs(2),
            "{csv}: before the work"
        );
        assert!(o.stdout.is_empty());
    }
    // a read-only file system (a user and mount namespace where the
    // system allows one)
    let o = Command::new("unshare")
        .args(["-rm", "sh", "-c"])
        .arg("mkdir -p ro && mount -t tmpfs -o ro tmpfs ro && exec \"$0\" \"$@\"")
        .arg(BIN)
        .args(sweep("ro/out.csv"))
        .current_dir(d)
        .output();
    match o {
        Ok(o) if !stderr(&o).contains("unshare:") && !stderr(&o).contains("mount:") => {
            assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
            assert_eq!(
                stderr(&o).trim_end(),
                "flexarm: error: --csv ro/out.csv: directory ro is not writable"
            );
        }
        _ => eprintln!("no user namespaces here: the read-only case is not tried"),
    }
}

/// A report of few samples: the same files as any other, in a fraction of
/// the time.
const FEW: &str = "trajectory.samples=101";

/// `flexarm report --out rep` in `d` at [`FEW`] samples, with `set`.
fn report_few(d: &Path, set: &str) -> std::process::Output {
    flexarm(&["report", "--out", "rep", "--set", set, "--set", FEW], d)
}

/// The report's files and their contents.
fn report_files(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut v: Vec<(String, Vec<u8>)> = names(dir)
        .into_iter()
        .map(|n| {
            let bytes = std::fs::read(dir.join(&n)).unwrap();
            (n, bytes)
        })
        .collect();
    v.sort();
    v
}

#[test]
fn a_report_is_all_old_or_all_new() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    // few samples: the same files, quickly
    let o = report_few(d, "arm.tip_mass=0.2");
    assert!(o.status.success(), "{}", stderr(&o));
    let old = report_files(&d.join("rep"));
    assert_eq!(old.len(), 17, "{:?}", names(&d.join("rep")));
    // SIGTERM while the new set is written: the old set, whole
    let child = Command::new(BIN)
        .args(["report", "--out", "rep", "--set", FEW])
        .current_dir(d)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let staging = wait_for_temporary(d, Duration::from_secs(60)).expect("the set is staged");
    kill(child.id(), 15);
    let o = child.wait_with_output().unwrap();
    let err = stderr(&o);
    assert!(ended_by(&o.status, 15), "{:?} {err}", o.status);
    let now = report_files(&d.join("rep"));
    if err.contains("the old one is kept, unchanged") {
        assert_eq!(now, old);
    } else {
        assert!(
            err.contains("written, then interrupted by SIGTERM"),
            "{err}"
        );
        assert_eq!(now.len(), 17);
        assert_ne!(now, old);
    }
    assert!(!staging.exists());
    assert_eq!(names(d), ["rep"], "no litter");
    // a directory that holds the user's own files is refused before the work
    std::fs::write(d.join("rep/notes.md"), "mine").unwrap();
    let started = Instant::now();
    let o = flexarm(&["report", "--out", "rep"], d);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(
        stderr(&o).trim_end(),
        "flexarm: error: --out rep: holds notes.md, which is not a file of this set: give a new or empty directory"
    );
    assert!(started.elapsed() < Duration::from_secs(1));
    assert_eq!(
        std::fs::read_to_string(d.join("rep/notes.md")).unwrap(),
        "mine"
    );
}

/// ENOSPC part way through a report, on a small file system of its own.
#[test]
fn a_full_disk_leaves_the_old_report_as_it_was() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    // the old report (0.9 MB at 101 samples) fits in 1.4 MB; the new one
    // beside it does not
    let script = r#"
        mkdir -p m && mount -t tmpfs -o size=1400k tmpfs m || exit 99
        "$0" report --out m/rep --set arm.tip_mass=0.2 --set "$1" > /dev/null || exit 98
        cd m && sha256sum rep/* > ../before && cd ..
        "$0" report --out m/rep --set "$1" > /dev/null 2> err; echo "exit $?" >> err
        cd m && sha256sum rep/* > ../after && ls -a > ../listing
    "#;
    let o = Command::new("unshare")
        .args(["-rm", "sh", "-c", script])
        .arg(BIN)
        .arg(FEW)
        .current_dir(d)
        .output()
        .unwrap();
    if o.status.code() == Some(99) || stderr(&o).contains("unshare:") {
        eprintln!("no user namespaces here: the full disk is not tried");
        return;
    }
    assert!(o.status.success(), "{}", stderr(&o));
    let read = |n: &str| std::fs::read_to_string(d.join(n)).unwrap();
    let err = read("err");
    assert_eq!(err.lines().count(), 2, "{err}");
    assert!(
        err.starts_with("flexarm: error: --out m/rep: No space left on device"),
        "{err}"
    );
    assert!(err.ends_with("exit 1\n"), "{err}");
    assert_eq!(read("before").lines().count(), 17);
    assert_eq!(read("before"), read("after"), "the old report, as it was");
    assert_eq!(read("listing"), ".\n..\nrep\n", "nothing left beside it");
}

/// Terminating signals are caught only while a write runs: outside one
/// they end the process as by default. (Run in a child process of this
/// test binary, which the signal ends.)
#[test]
fn signals_act_as_by_default_outside_a_write() {
    if std::env::var_os("FLEXARM_SCOPE_CHILD").is_some() {
        let scope = flexarm::atomic::Scope::start().unwrap();
        let _ = Command::new("kill")
            .args(["-15", &std::process::id().to_string()])
            .status();
        std::thread::sleep(Duration::from_millis(100));
        assert_eq!(scope.end(), Some(15), "caught within the scope");
        let _ = Command::new("kill")
            .args(["-15", &std::process::id().to_string()])
            .status();
        std::thread::sleep(Duration::from_secs(5));
        // not reached: the default action ends the process
        std::process::exit(0);
    }
    let o = Command::new(std::env::current_exe().unwrap())
        .args([
            "--exact",
            "signals_act_as_by_default_outside_a_write",
            "--nocapture",
        ])
        .env("FLEXARM_SCOPE_CHILD", "1")
        .output()
        .unwrap();
    use std::os::unix::process::ExitStatusExt;
    assert_eq!(o.status.signal(), Some(15), "{}", stderr(&o));
}

#[test]
fn a_private_file_stays_private_while_it_is_rewritten() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(d.join("secret.csv"), "secret\n").unwrap();
    std::fs::set_permissions(d.join("secret.csv"), std::fs::Permissions::from_mode(0o600)).unwrap();
    let child = Command::new(BIN)
        .args(["run", "fig4d", "--set", "trajectory.samples=100000"])
        .args(["--csv", "secret.csv"])
        .current_dir(d)
        .stdout(Stdio::null())
        .spawn()
        .unwrap();
    let tmp = wait_for_temporary(d, Duration::from_secs(20)).expect("the write started");
    // the temporary is the old file's mode from the start: no other user
    // can open it while the content goes in
    let mode = std::fs::metadata(&tmp).unwrap().permissions().mode() & 0o777;
    let o = child.wait_with_output().unwrap();
    assert!(o.status.success());
    assert_eq!(mode, 0o600);
}

#[test]
fn a_signal_the_caller_ignores_stays_ignored() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let child = Command::new("sh")
        .arg("-c")
        .arg("trap '' HUP; exec \"$0\" run fig4d --set trajectory.samples=100000 --csv out.csv")
        .arg(BIN)
        .current_dir(d)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    wait_for_temporary(d, Duration::from_secs(20)).expect("the write started");
    kill(child.id(), 1);
    let o = child.wait_with_output().unwrap();
    assert!(o.status.success(), "{:?} {}", o.status, stderr(&o));
    let text = std::fs::read_to_string(d.join("out.csv")).unwrap();
    assert!(whole_csv(&text, 100000));
}

#[test]
fn paths_that_end_in_no_name_are_refused_before_the_work() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(d.join("afile"), "").unwrap();
    std::fs::create_dir(d.join("real")).unwrap();
    std::os::unix::fs::symlink(d.join("real"), d.join("lnk")).unwrap();
    for (args, why) in [
        (
            &["run", "fig4d", "--csv", "new.csv/"][..],
            "--csv new.csv/: does not end in a name",
        ),
        (
            &["run", "fig4d", "--csv", "afile/."],
            "--csv afile/.: does not end in a name",
        ),
        (
            &["run", "fig4d", "--csv", "."],
            "--csv .: does not end in a name",
        ),
        (
            &["plot", "fig4d", "--svg", "/"],
            "--svg /: does not end in a name",
        ),
        (
            &["report", "--out", "real/."],
            "--out real/.: does not end in a name",
        ),
        (
            &["report", "--out", ".."],
            "--out ..: does not end in a name",
        ),
        (
            &["report", "--out", "lnk/"],
            "--out lnk: is a symbolic link",
        ),
    ] {
        let started = Instant::now();
        let o = flexarm(args, d);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert_eq!(stderr(&o).lines().count(), 1, "{args:?}");
        assert!(stderr(&o).contains(why), "{args:?}: {}", stderr(&o));
        assert!(started.elapsed() < Duration::from_secs(1), "{args:?}");
    }
    assert_eq!(names(&d.join("real")).len(), 0);
    // a directory written with a trailing slash is the directory
    let o = flexarm(&["report", "--out", "rep/", "--set", FEW], d);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(names(&d.join("rep")).len(), 17);
    // and the directories above a report are made
    let o = flexarm(&["report", "--out", "new/sub/rep", "--set", FEW], d);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(names(&d.join("new/sub/rep")).len(), 17);
}

#[test]
fn a_stdout_on_dev_null_read_write_does_not_stop_a_file_being_written() {
    // Python's subprocess.DEVNULL and daemon(3) give /dev/null read-write,
    // as Rust's runtime gives a closed stdout
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let null = || {
        std::fs::File::options()
            .read(true)
            .write(true)
            .open("/dev/null")
            .unwrap()
    };
    for args in [
        &["run", "fig4d", "--csv", "out.csv"][..],
        &["plot", "fig4d", "--svg", "out.svg"],
        &["report", "--out", "rep", "--set", FEW],
    ] {
        let o = Command::new(BIN)
            .args(args)
            .current_dir(d)
            .stdout(null())
            .output()
            .unwrap();
        assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    }
    assert_eq!(names(d), ["out.csv", "out.svg", "rep"]);
}

#[test]
fn two_reports_at_once_into_a_new_directory_both_end_whole() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let start = || {
        Command::new(BIN)
            .args(["report", "--out", "rep", "--set", FEW])
            .current_dir(d)
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap()
    };
    for _ in 0..3 {
        let _ = std::fs::remove_dir_all(d.join("rep"));
        let (a, b) = (start(), start());
        for o in [a.wait_with_output().unwrap(), b.wait_with_output().unwrap()] {
            assert!(o.status.success(), "{}", stderr(&o));
        }
        assert_eq!(names(&d.join("rep")).len(), 17);
        assert_eq!(names(d), ["rep"], "nothing beside it");
    }
}

#[test]
fn a_report_keeps_its_directory_s_mode_and_group_and_its_files_modes() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let o = flexarm(&["report", "--out", "rep", "--set", FEW], d);
    assert!(o.status.success(), "{}", stderr(&o));
    let rep = d.join("rep");
    std::fs::set_permissions(&rep, std::fs::Permissions::from_mode(0o2770)).unwrap();
    std::fs::set_permissions(rep.join("fig3.svg"), std::fs::Permissions::from_mode(0o600)).unwrap();
    use std::os::unix::fs::MetadataExt;
    let fig4 = std::fs::metadata(rep.join("fig4.svg")).unwrap().mode() & 0o777;
    // a group of its own, where this user may give one (root may)
    let group = rustix::fs::chown(&rep, None, Some(rustix::process::Gid::from_raw(65534))).is_ok();
    let o = report_few(d, "arm.tip_mass=0.2");
    assert!(o.status.success(), "{}", stderr(&o));
    let m = std::fs::metadata(&rep).unwrap();
    assert_eq!(m.mode() & 0o7777, 0o2770);
    if group {
        assert_eq!(m.gid(), 65534);
    }
    let mode = |n: &str| std::fs::metadata(rep.join(n)).unwrap().mode() & 0o777;
    assert_eq!(mode("fig3.svg"), 0o600);
    assert_eq!(mode("fig4.svg"), fig4);
}
