//! The command line's grammar: the options and subcommands clap parses.

use clap::{Args, Parser, Subcommand};
use std::path::PathBuf;

/// flexarm: what it takes to drive a two-link arm with a flexible second link
/// whose tip presses on a compliant surface (Ata & Ghazy's inverse dynamics).
#[derive(Debug, Parser)]
#[command(
    name = "flexarm",
    version,
    about,
    long_about = "flexarm computes the inverse dynamics of a planar two-link arm whose second \
link is a flexible beam while its tip presses on a compliant surface: contact force, rigid and \
flexible hub torques, beam deflection. Without a subcommand it opens the terminal workbench on \
the default preset (fig3a).\n\nPRESET is a TOML file path or the name of an embedded preset \
(see `flexarm presets`).",
    args_conflicts_with_subcommands = true,
    after_help = "Examples:\n  flexarm                                  open the workbench on fig3a\n  \
flexarm fig4d                            open the workbench on fig4d (the same as flexarm tui fig4d)\n  \
flexarm run fig4d                        print fig4d's summary\n  \
flexarm run fig4d --set surface.alpha_deg=100 --json\n  \
flexarm run my-case.toml --csv out.csv   write the time series\n  \
flexarm run fig4d --csv - | head         CSV to stdout\n  \
flexarm plot fig4d --svg fig4d.svg       SVG figure: force, torques, deflection\n  \
flexarm plot fig5d --series force,w --svg -   chosen panels, SVG to stdout\n  \
flexarm plot fig4d --compare surface.alpha_deg=90,100,110,120 --svg alpha.svg\n  \
flexarm keys                             every parameter key, unit and range"
)]
pub struct Cli {
    /// What to do (default: open the workbench).
    #[command(subcommand)]
    pub command: Option<Command>,
    /// Preset file or embedded name to open in the workbench (default: fig3a).
    pub preset: Option<String>,
    /// The parameters overridden (`--set`).
    #[command(flatten)]
    pub set: Overrides,
    /// The colours (`--theme`).
    #[command(flatten)]
    pub theme: Theme,
}

impl Cli {
    /// The command line's grammar, its help ending with the workbench's
    /// keys as the key table has them ([`crate::tui::keys::help_text`]):
    /// the same list as the help overlay's, made at run time.
    pub fn command_with_keys() -> clap::Command {
        let cmd = <Cli as clap::CommandFactory>::command();
        let examples = cmd
            .get_after_help()
            .map(|h| h.to_string())
            .unwrap_or_default();
        cmd.after_help(format!("{examples}\n\n{}", crate::tui::keys::help_text()))
    }

    /// Parse the command line as [`clap::Parser::try_parse`] does, with the
    /// help of [`Cli::command_with_keys`].
    pub fn try_parse_with_keys() -> Result<Cli, clap::Error> {
        let mut cmd = Self::command_with_keys();
        let matches = cmd.try_get_matches_from_mut(std::env::args_os())?;
        <Cli as clap::FromArgMatches>::from_arg_matches(&matches).map_err(|e| e.format(&mut cmd))
    }
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Open the interactive terminal workbench (the default).
    Tui {
        /// Preset file or embedded name to open (default: fig3a).
        preset: Option<String>,
        /// The parameters overridden (`--set`).
        #[command(flatten)]
        set: Overrides,
        /// The colours (`--theme`).
        #[command(flatten)]
        theme: Theme,
    },
    /// Solve a preset headless and print its summary, JSON or CSV.
    Run {
        /// Preset file path or embedded preset name.
        preset: String,
        /// The parameters overridden (`--set`).
        #[command(flatten)]
        set: Overrides,
        /// Write the time series (docs/model.md §10 columns) as CSV to FILE, or to stdout with `-`.
        #[arg(long, value_name = "FILE|-")]
        csv: Option<String>,
        /// Print the summary as one JSON object instead of text.
        #[arg(long)]
        json: bool,
    },
    /// Solve a grid of cases, one or two parameters varied, on every core:
    /// one row per case, then the best case and the feasible region.
    #[command(after_help = "Examples:\n  \
flexarm sweep fig4a --vary surface.rx=1.2:1.6:41 --vary surface.alpha_deg=90:120:31\n  \
flexarm sweep fig4a --vary surface.alpha_deg=90:120:31 --objective force --csv alpha.csv\n  \
flexarm sweep --vary arm.ei2=100:10000:5 --set flex.modes=5 --json\n\n\
The best case has the lowest objective among the cases that keep contact throughout. \
The feasible region gives, for each value of the first varied key, the values of the \
second (or, with one key, of that key) that keep contact throughout. With --csv - the \
rows go to stdout and the best case and feasible region to stderr.")]
    Sweep {
        /// Preset file path or embedded preset name (default: fig3a).
        preset: Option<String>,
        /// A parameter to vary over COUNT equal steps from START to STOP
        /// (once or twice; any numeric key of `flexarm keys`).
        #[arg(long = "vary", value_name = "KEY=START:STOP:COUNT")]
        vary: Vec<String>,
        /// The parameters overridden (`--set`).
        #[command(flatten)]
        set: Overrides,
        /// What the best case minimises: force, tau1, tau2 (peak |F_n|,
        /// |τ1_flex|, |τ2_flex|) or any summary column.
        #[arg(long, default_value = "tau1", value_name = "NAME")]
        objective: String,
        /// Write the rows as CSV to FILE, or to stdout with `-`.
        #[arg(long, value_name = "FILE|-")]
        csv: Option<String>,
        /// Print the rows, best case and feasible region as one JSON object.
        #[arg(long)]
        json: bool,
    },
    /// Reproduce the paper's study: its twelve cases, its four conclusions
    /// checked against the numbers, and the best surface position and
    /// inclination from a sweep, as DIR/report.md with figures.
    Report {
        /// The directory to write into (created if missing).
        #[arg(long, value_name = "DIR")]
        out: PathBuf,
        /// The parameters overridden (`--set`).
        #[command(flatten)]
        set: Overrides,
    },
    /// Solve a preset (or several that differ in one parameter) and draw an
    /// SVG figure: one panel per series, on a shared time axis, with the
    /// separation intervals shaded.
    Plot {
        /// Preset file path or embedded preset name.
        preset: String,
        /// The parameters overridden (`--set`).
        #[command(flatten)]
        set: Overrides,
        /// Write the SVG to FILE, or to stdout with `-` (required).
        #[arg(long, value_name = "FILE|-")]
        svg: Option<String>,
        /// The panels, top to bottom: force (contact force), tau1, tau2 (hub
        /// torques, rigid and flexible), w (deflection w_max and w_mid).
        #[arg(long, value_name = "LIST", default_value = "force,tau1,tau2,w")]
        series: String,
        /// Overlay 2 to 8 cases that differ in one numeric parameter, e.g.
        /// surface.alpha_deg=90,100,110,120 (flexible torques, force and w_max only).
        #[arg(long, value_name = "KEY=V1,V2,...")]
        compare: Option<String>,
    },
    /// The arm's natural frequencies at its start pose (linearised, no
    /// gravity) in five configurations, for the hub model in use (flex.hub),
    /// or with --compare the paper's chord model and the hub on the root
    /// slope side by side (docs/model.md §13).
    Modes {
        /// Preset file path or embedded preset name (default: fig3a).
        preset: Option<String>,
        /// The parameters overridden (`--set`).
        #[command(flatten)]
        set: Overrides,
        /// How many frequencies of each configuration (1 to 8).
        #[arg(
            long,
            default_value = "3",
            value_name = "N",
            allow_hyphen_values = true
        )]
        count: String,
        /// Print the chord and root models side by side (else the model in
        /// use, flex.hub).
        #[arg(long)]
        compare: bool,
    },
    /// The forward check: feed the computed torques to the arm's equations
    /// of motion (the hub on the root slope, both joints free, docs/model.md
    /// §13) and report how far the simulated tip strays from the commanded
    /// path, for each torque set.
    #[command(after_help = "Examples:\n  \
flexarm simulate gentle-contact                      rigid and flexible torques, open loop\n  \
flexarm simulate free-motion --set flex.hub=root --torques flex\n  \
flexarm simulate fig4d --pd 20 --csv fig4d-sim.csv   with a joint PD of 20 rad/s\n\n\
The arm starts at rest in the start pose with the beam in equilibrium under gravity and \
contact. The tip error is the distance of the simulated tip from the commanded one; the chord \
error is the simulated chord angle theta2 less the commanded one.")]
    Simulate {
        /// Preset file path or embedded preset name (default: fig3a).
        preset: Option<String>,
        /// The parameters overridden (`--set`).
        #[command(flatten)]
        set: Overrides,
        /// Which torques drive the arm: rigid, flex (Asada's one-pass
        /// flexible torques of the hub model in use), exact (the exact
        /// inverse, docs/model.md §14: flex.hub = root, quintic, septic or cycloidal
        /// profiles) or both (all that apply).
        #[arg(long, default_value = "both", value_name = "rigid|flex|exact|both")]
        torques: String,
        /// Add a joint-level PD of natural frequency OMEGA rad/s (critically
        /// damped) to the torques (else open loop).
        #[arg(long, value_name = "OMEGA", allow_hyphen_values = true)]
        pd: Option<String>,
        /// Write the simulated series as CSV to FILE, or to stdout with `-`.
        #[arg(long, value_name = "FILE|-")]
        csv: Option<String>,
        /// Print the figures as one JSON object instead of text.
        #[arg(long)]
        json: bool,
    },
    /// Validate a preset (and overrides) without solving it.
    Check {
        /// Preset file path or embedded preset name.
        preset: String,
        /// The parameters overridden (`--set`).
        #[command(flatten)]
        set: Overrides,
    },
    /// List the embedded presets with their descriptions.
    Presets,
    /// List every parameter key with its unit, range and default, then the
    /// output series with their units.
    Keys,
}

/// `--set KEY=VALUE`, which every command that solves a case takes.
#[derive(Debug, Args)]
pub struct Overrides {
    /// Override a parameter, e.g. --set surface.alpha_deg=100 (repeatable,
    /// applied in order; `flexarm keys` lists every key).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
}

/// `--theme`, which the workbench takes.
#[derive(Debug, Args)]
pub struct Theme {
    /// Colours for a dark or a light terminal background (default: dark, or
    /// light where COLORFGBG says so; NO_COLOR turns colours off).
    #[arg(long, value_parser = ["dark", "light"])]
    pub theme: Option<String>,
}
