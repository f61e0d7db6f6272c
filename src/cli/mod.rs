//! The command line: `flexarm [tui] [PRESET]`, `run`, `plot`, `check`, `presets`, `keys`.
//! Every user error is one line on stderr and exit code 2 (clap's own too,
//! [`usage`]); a failed write to stdout is one line and exit code 1.

mod args;
mod files;
mod lists;
mod modes;
mod plot;
mod report;
mod run;
mod stdout;
mod sweep;
pub mod usage;
mod workbench;

pub use args::{Cli, Command, Overrides, Theme};

use crate::params::{self, Checked};
use crate::presets::{self, Case, Origin};

/// Exit code for bad input (files, TOML, keys, values, arguments).
pub const EXIT_BAD_INPUT: i32 = 2;

/// A failure the user can fix (exit 2) or an internal one (exit 1).
#[derive(Debug)]
pub struct Failure {
    /// Process exit code.
    pub code: i32,
    /// One-line message.
    pub message: String,
}

fn bad(message: impl std::fmt::Display) -> Failure {
    Failure {
        code: EXIT_BAD_INPUT,
        message: message.to_string(),
    }
}

/// Load a preset, apply `--set` overrides in order, and pass the result
/// through the one check ([`Params::check`]), whose refusal is the same
/// line from every command.
pub fn load_with_overrides(spec: &str, set: &[String]) -> Result<(Checked, Origin), Failure> {
    load_case(spec, set).map(|c| (c.checked, c.origin))
}

/// [`load_with_overrides`], keeping the preset as loaded beside the
/// parameters solved, so that an edited case is named as edited
/// ([`Case::name`], [`Case::differences`]).
pub fn load_case(spec: &str, set: &[String]) -> Result<Case, Failure> {
    let (base, origin) = presets::load(spec).map_err(bad)?;
    let mut p = base.clone();
    for a in set {
        p.apply_assignment(a)
            .map_err(|e| bad(format!("--set {}: {e}", params::shown(a))))?;
    }
    let checked = p.check().map_err(bad)?;
    Ok(Case {
        base,
        checked,
        origin,
    })
}

/// Run a parsed command line. `Ok(())` is exit 0.
pub fn dispatch(cli: Cli) -> Result<(), Failure> {
    // the commands whose product is printed: nowhere to print it is
    // refused before any work (those that write a file print only a note)
    let to_file = |out: &Option<String>| out.as_deref().is_some_and(|o| o != "-");
    let prints = match &cli.command {
        None | Some(Command::Tui { .. }) | Some(Command::Report { .. }) => false,
        Some(Command::Run { csv, .. })
        | Some(Command::Sweep { csv, .. })
        | Some(Command::Simulate { csv, .. }) => !to_file(csv),
        Some(Command::Plot { svg, .. }) => !to_file(svg),
        _ => true,
    };
    if prints {
        stdout::open()?;
    }
    match cli.command {
        None => {
            if let Some(p) = &cli.preset {
                usage::misplaced_command(p)?;
                usage::mistyped_preset(p)?;
            }
            workbench::open(
                cli.preset.as_deref().unwrap_or(presets::DEFAULT_PRESET),
                &cli.set.set,
                cli.theme.theme.as_deref(),
            )
        }
        Some(Command::Tui { preset, set, theme }) => workbench::open(
            preset.as_deref().unwrap_or(presets::DEFAULT_PRESET),
            &set.set,
            theme.theme.as_deref(),
        ),
        Some(Command::Run {
            preset,
            set,
            csv,
            json,
        }) => run::run(&preset, &set.set, csv.as_deref(), json),
        Some(Command::Sweep {
            preset,
            vary,
            set,
            objective,
            csv,
            json,
        }) => sweep::sweep(
            preset.as_deref().unwrap_or(presets::DEFAULT_PRESET),
            &vary,
            &set.set,
            &objective,
            csv.as_deref(),
            json,
        ),
        Some(Command::Report { out, set }) => report::write(&out, &set.set),
        Some(Command::Plot {
            preset,
            set,
            svg,
            series,
            compare,
        }) => plot::plot(
            &preset,
            &set.set,
            svg.as_deref(),
            &series,
            compare.as_deref(),
        ),
        Some(Command::Modes {
            preset,
            set,
            count,
            compare,
        }) => modes::modes(
            preset.as_deref().unwrap_or(presets::DEFAULT_PRESET),
            &set.set,
            &count,
            compare,
        ),
        Some(Command::Simulate {
            preset,
            set,
            torques,
            pd,
            csv,
            json,
        }) => run::simulate(
            preset.as_deref().unwrap_or(presets::DEFAULT_PRESET),
            &set.set,
            &torques,
            pd.as_deref(),
            csv.as_deref(),
            json,
        ),
        Some(Command::Check { preset, set }) => {
            let case = load_case(&preset, &set.set)?;
            let (p, edits) = (&case.checked, case.differences());
            let name = params::edited_name(&p.name, !edits.is_empty());
            // an edited case: its edits in place of the preset's description
            let description = if edits.is_empty() {
                p.description.clone()
            } else {
                params::differences_text(&edits)
            };
            let title = match (name.is_empty(), description.is_empty()) {
                (true, true) => String::new(),
                (false, true) => format!(" ({name})"),
                (true, false) => format!(" ({description})"),
                (false, false) => format!(" ({name}: {description})"),
            };
            stdout::emit(&format!("{}: ok{title}\n", case.label()))
        }
        Some(Command::Presets) => lists::presets(),
        Some(Command::Keys) => lists::keys(),
    }
}
