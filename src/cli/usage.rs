//! What clap refuses, as one line in flexarm's form (the option, the value,
//! then what is allowed; a mistyped command with the one it most likely
//! meant), and its help and version printed to stdout.

use super::stdout::{emit, open};
use super::{Cli, Failure, EXIT_BAD_INPUT};
use crate::params::shown;
use clap::error::{ContextKind, ContextValue, ErrorKind};
use clap::CommandFactory;

/// What a command line that clap did not turn into a [`Cli`] comes to:
/// `Ok(())` (exit 0) once the help or version asked for is printed to
/// stdout, else the failure: a usage error in one line (exit 2), or a
/// failed write of the help (exit 1). `args` is the command line, the
/// program's name first.
pub fn refused(err: &clap::Error, args: &[String]) -> Result<(), Failure> {
    match err.kind() {
        ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => {
            use std::io::IsTerminal;
            let styled = std::io::stdout().is_terminal()
                && std::env::var_os("NO_COLOR").is_none_or(|v| v.is_empty())
                && std::env::var_os("TERM").is_none_or(|t| t != "dumb");
            let text = if styled {
                err.render().ansi().to_string()
            } else {
                err.render().to_string()
            };
            open()?;
            emit(&text)
        }
        _ => Err(Failure {
            code: EXIT_BAD_INPUT,
            message: {
                let command = command(args);
                let help = match &command {
                    Some(c) => format!("see `flexarm {c} --help`"),
                    None => "see `flexarm --help`".to_string(),
                };
                format!(
                    "{} ({help})",
                    message(err, command.as_deref(), first_word(args))
                )
            },
        }),
    }
}

/// Why a command after an option is refused.
const FIRST: &str = "a command comes first, before any option or preset";

/// `flexarm --theme dark modes`: clap takes the command for the workbench's
/// preset; refused as a misplaced command unless a file has its name.
pub(super) fn misplaced_command(preset: &str) -> Result<(), Failure> {
    match Cli::command().find_subcommand(preset) {
        Some(c) if !std::path::Path::new(preset).exists() => Err(Failure {
            code: EXIT_BAD_INPUT,
            message: format!("{preset}: {FIRST} (see `flexarm {} --help`)", c.get_name()),
        }),
        _ => Ok(()),
    }
}

/// The refusal itself, without the pointer to `--help`; `command` is the
/// subcommand the command line names.
fn message(err: &clap::Error, command: Option<&str>, first: Option<&str>) -> String {
    let mistyped_first = first.and_then(|f| mistyped_command(f).map(|c| mistyped(f, &c)));
    let text = |kind| match err.get(kind) {
        Some(ContextValue::String(s)) => Some(s.clone()),
        Some(ContextValue::Strings(v)) if !v.is_empty() => Some(v.join(", ")),
        _ => None,
    };
    let list = |kind| match err.get(kind) {
        Some(ContextValue::Strings(v)) => v.clone(),
        Some(ContextValue::String(s)) => vec![s.clone()],
        _ => Vec::new(),
    };
    // clap names an option with its value's name: `--set <KEY=VALUE>`
    let option = text(ContextKind::InvalidArg).map(|a| {
        let name = a.split_whitespace().next().unwrap_or_default().to_string();
        let value = a
            .split_whitespace()
            .nth(1)
            .map(|v| v.trim_matches(['<', '>']));
        (name, value.map(str::to_string))
    });
    let suggestion = [
        ContextKind::SuggestedArg,
        ContextKind::SuggestedSubcommand,
        ContextKind::SuggestedValue,
    ]
    .into_iter()
    .find_map(text)
    .map(|s| format!(", did you mean `{}`?", shown(&s)))
    .unwrap_or_default();
    let value = text(ContextKind::InvalidValue);
    match (err.kind(), option, value) {
        (ErrorKind::UnknownArgument, Some((arg, _)), _) => {
            let what = if arg.starts_with('-') {
                "unknown option"
            } else {
                "unexpected argument"
            };
            format!("{}: {what}{suggestion}", shown(&arg))
        }
        (ErrorKind::InvalidSubcommand, _, _) => {
            let name = text(ContextKind::InvalidSubcommand).unwrap_or_default();
            format!("{}: no such command{suggestion}", shown(&name))
        }
        (ErrorKind::InvalidValue, Some((arg, placeholder)), Some(value)) => {
            let allowed = list(ContextKind::ValidValue);
            let allowed = match allowed.split_last() {
                Some((last, [])) => format!("allowed {last}"),
                Some((last, rest)) => format!("allowed {} or {last}", rest.join(", ")),
                None => format!("expected {}", placeholder.unwrap_or_default()),
            };
            if value.is_empty() {
                format!("{arg}: no value given, {allowed}")
            } else {
                format!("{arg} {}: {allowed}{suggestion}", shown(&value))
            }
        }
        (ErrorKind::ValueValidation, Some((arg, _)), Some(value)) => {
            let why = std::error::Error::source(err)
                .map(|e| e.to_string())
                .unwrap_or_else(|| "not allowed".to_string());
            format!("{arg} {}: {why}", shown(&value))
        }
        (ErrorKind::TooManyValues, Some((arg, _)), Some(value)) => {
            format!("{arg} {}: {arg} takes no value", shown(&value))
        }
        (ErrorKind::MissingRequiredArgument, _, _) => {
            let missing: Vec<String> = list(ContextKind::InvalidArg)
                .iter()
                .map(|a| a.replace(['<', '>'], ""))
                .collect();
            let preset = if missing.iter().any(|m| m == "PRESET") {
                " (a preset file or embedded name, see `flexarm presets`)"
            } else {
                ""
            };
            format!("missing {}{preset}", missing.join(" and "))
        }
        (ErrorKind::ArgumentConflict, option, _) => {
            let prior: Vec<String> = list(ContextKind::PriorArg)
                .iter()
                .map(|a| name(a))
                .collect();
            let prior = prior.join(" and ");
            let first = FIRST;
            match (option, text(ContextKind::InvalidSubcommand)) {
                // clap's "cannot be used multiple times"
                (Some((arg, _)), _) if prior == name(&arg) => {
                    format!("{arg} is given more than once: give it once")
                }
                (Some((arg, _)), _) if !prior.is_empty() => {
                    format!("{arg} cannot be used with {prior}")
                }
                // `flexarm fig4d run`: the workbench's preset, then a command
                (None, Some(word)) if Cli::command().find_subcommand(&word).is_some() => {
                    format!("{word}: {first} (here after {prior})")
                }
                // `flexarm --set k=v run fig4d`: the command taken for a preset
                (None, Some(_)) if command.is_some() => {
                    format!("{}: {first}", command.unwrap_or_default())
                }
                // `flexarm rnu fig4d`: a mistyped command taken for a preset
                (None, Some(word)) => match mistyped_first {
                    Some(line) if command.is_none() => line,
                    _ => format!("{}: unexpected argument after {prior}", shown(&word)),
                },
                _ => first_line(err),
            }
        }
        _ => first_line(err),
    }
}

/// An argument as clap names it (`--set <KEY=VALUE>`, `[PRESET]`), as the
/// user writes it: `--set`, `PRESET`.
fn name(arg: &str) -> String {
    let first = arg.split_whitespace().next().unwrap_or_default();
    first.trim_matches(['<', '>', '[', ']']).to_string()
}

/// Clap's own message: the first line of its rendering, without `error: `.
fn first_line(err: &clap::Error) -> String {
    let rendered = err.render().to_string();
    let line = rendered.lines().next().unwrap_or_default();
    line.strip_prefix("error: ").unwrap_or(line).to_string()
}

/// The subcommand the command line names: its first word that is not an
/// option or an option's value, if that is a subcommand.
fn command(args: &[String]) -> Option<String> {
    first_word(args).and_then(|w| {
        Cli::command()
            .find_subcommand(w)
            .map(|s| s.get_name().to_string())
            .filter(|s| s != "help")
    })
}

/// The first word of the command line that is not an option or an
/// option's value: the command, or the workbench's preset.
fn first_word(args: &[String]) -> Option<&str> {
    let cli = Cli::command();
    // the options before a subcommand that take a value
    let valued: Vec<String> = cli
        .get_arguments()
        .filter(|a| a.get_action().takes_values())
        .filter_map(|a| a.get_long().map(|l| format!("--{l}")))
        .collect();
    let mut words = args.iter().skip(1);
    while let Some(w) = words.next() {
        if w == "--" {
            return None;
        }
        if valued.contains(w) {
            words.next();
            continue;
        }
        if w.starts_with('-') {
            continue;
        }
        return Some(w);
    }
    None
}

/// The command a word that is neither a command, a file nor an embedded
/// preset most likely meant (`rnu`, `key`, `preset`), through the one
/// suggestion helper ([`crate::params::closest`]); none when an embedded
/// preset is as likely (`Fig4d`), whose refusal suggests that.
fn mistyped_command(word: &str) -> Option<String> {
    let cli = Cli::command();
    if cli.find_subcommand(word).is_some()
        || std::path::Path::new(word).exists()
        || crate::presets::embedded(word).is_some()
        || crate::presets::closest_preset(word).is_some()
    {
        return None;
    }
    let names: Vec<&str> = cli
        .get_subcommands()
        .map(|c| c.get_name())
        .filter(|n| *n != "help")
        .collect();
    let max = if word.chars().count() > 6 { 2 } else { 1 };
    crate::params::closest(word, names, max).map(str::to_string)
}

/// The refusal of `word` as a mistyped command: `key: no such command or
/// preset, did you mean `keys`?`.
fn mistyped(word: &str, command: &str) -> String {
    format!(
        "{}: no such command or preset, did you mean `{command}`?",
        shown(word)
    )
}

/// `flexarm key`: the workbench's preset is a near miss of a command, and
/// no file or embedded preset; refused with the command it most likely
/// meant.
pub(super) fn mistyped_preset(preset: &str) -> Result<(), Failure> {
    match mistyped_command(preset) {
        Some(c) => Err(Failure {
            code: EXIT_BAD_INPUT,
            message: format!("{} (see `flexarm --help`)", mistyped(preset, &c)),
        }),
        None => Ok(()),
    }
}
