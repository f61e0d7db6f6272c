//! `flexarm [tui] [PRESET]`: open the workbench.

use super::{bad, load_case, Failure};
use std::io::Write;

pub(super) fn open(spec: &str, set: &[String], theme: Option<&str>) -> Result<(), Failure> {
    let case = load_case(spec, set)?;
    let p = &case.checked;
    use std::io::IsTerminal;
    if !std::io::stdin().is_terminal() || !std::io::stdout().is_terminal() {
        return Err(bad(
            "the workbench needs a terminal on stdin and stdout; for scripts use `flexarm run PRESET`",
        ));
    }
    if std::env::var_os("TERM").is_some_and(|t| t == "dumb") {
        return Err(bad(
            "TERM=dumb: this terminal cannot draw the workbench (no cursor movement or colours); use `flexarm run PRESET` for a text summary",
        ));
    }
    let (samples, modes) = (p.trajectory.samples, p.flex.modes * p.flex.iterations);
    if samples * (1 + modes) > 4_000_000 {
        // the first run is solved before the screen opens
        let _ = writeln!(
            std::io::stderr(),
            "flexarm: computing the first run ({samples} samples, {modes} mode passes)…"
        );
    }
    // `--set` values are edits of the preset: `*`, `r` and `s` count them
    let mut app = crate::tui::app::App::from_case(case);
    if let Some(message) = app.start_error() {
        return Err(bad(message));
    }
    app.ui.color = crate::tui::app::ColorMode::choose(theme);
    // edits kept when an earlier session was interrupted: offer them
    if let Some(dir) = crate::presets::recovery::state_dir() {
        app.offer_kept_edits(&dir);
    }
    crate::tui::run(app).map_err(|e| match e.downcast_ref::<crate::tui::Interrupted>() {
        // the shell's convention: 128 + the signal's number
        Some(i) => Failure {
            code: 128 + i.signal,
            message: i.to_string(),
        },
        None => Failure {
            code: 1,
            message: format!("{e:#}"),
        },
    })
}
