//! The command line: `flexarm [tui] [PRESET]`, `run`, `plot`, `check`, `presets`, `keys`.
//! Every user error is one line on stderr and exit code 2.

use crate::atomic;
use crate::engine;
use crate::export;
use crate::figure;
use crate::params::{self, Checked, Params};
use crate::presets::{self, Origin};
use crate::report;
use clap::{Parser, Subcommand};
use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
use std::io::Write;
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;

/// Exit code for bad input (files, TOML, keys, values, arguments).
pub const EXIT_BAD_INPUT: i32 = 2;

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
flexarm keys                             every parameter key, unit and range\n\n\
Workbench keys: ? help · q quit · Tab panel · j/k field · h/l step (H/L ten) · Enter type a value · \
u undo · r reset · [ ] time cursor · Space play · z zoom · p presets · s save · e export CSV · x SVG figure · \
v forward check · Ctrl-L redraw"
)]
pub struct Cli {
    /// What to do (default: open the workbench).
    #[command(subcommand)]
    pub command: Option<Command>,
    /// Preset file or embedded name to open in the workbench (default: fig3a).
    pub preset: Option<String>,
    /// Override a parameter before opening the workbench (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Colours for a dark or a light terminal background (default: dark, or
    /// light where COLORFGBG says so; NO_COLOR turns colours off).
    #[arg(long, value_parser = ["dark", "light"])]
    pub theme: Option<String>,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Open the interactive terminal workbench (the default).
    Tui {
        /// Preset file or embedded name to open (default: fig3a).
        preset: Option<String>,
        /// Override a parameter before opening, e.g. --set surface.alpha_deg=100 (repeatable).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
        /// Colours for a dark or a light terminal background (default: dark,
        /// or light where COLORFGBG says so; NO_COLOR turns colours off).
        #[arg(long, value_parser = ["dark", "light"])]
        theme: Option<String>,
    },
    /// Solve a preset headless and print its summary, JSON or CSV.
    Run {
        /// Preset file path or embedded preset name.
        preset: String,
        /// Override a parameter, e.g. --set surface.alpha_deg=100 (repeatable; see `flexarm keys`).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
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
        /// Override a parameter of every case (repeatable).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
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
        /// Override a parameter of every case (repeatable).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
    },
    /// Solve a preset (or several that differ in one parameter) and draw an
    /// SVG figure: one panel per series, on a shared time axis, with the
    /// separation intervals shaded.
    Plot {
        /// Preset file path or embedded preset name.
        preset: String,
        /// Override a parameter, e.g. --set surface.alpha_deg=100 (repeatable; see `flexarm keys`).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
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
        /// Override a parameter (repeatable).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
        /// How many frequencies of each configuration (1 to 8).
        #[arg(long, default_value_t = 3, value_name = "N")]
        count: usize,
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
        /// Override a parameter (repeatable).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
        /// Which torques drive the arm: rigid, flex (Asada's one-pass
        /// flexible torques of the hub model in use), exact (the exact
        /// inverse, docs/model.md §14: flex.hub = root, quintic or cycloidal
        /// profiles) or both (all that apply).
        #[arg(long, default_value = "both", value_name = "rigid|flex|exact|both")]
        torques: String,
        /// Add a joint-level PD of natural frequency OMEGA rad/s (critically
        /// damped) to the torques (else open loop).
        #[arg(long, value_name = "OMEGA")]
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
        /// Override a parameter (repeatable).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
    },
    /// List the embedded presets with their descriptions.
    Presets,
    /// List every parameter key with its unit, range and default, then the
    /// output series with their units.
    Keys,
}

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
    let (mut p, origin) = presets::load(spec).map_err(bad)?;
    for a in set {
        p.apply_assignment(a)
            .map_err(|e| bad(format!("--set {}: {e}", params::shown(a))))?;
    }
    let checked = p.check().map_err(bad)?;
    Ok((checked, origin))
}

/// Run a parsed command line. `Ok(())` is exit 0.
pub fn dispatch(cli: Cli) -> Result<(), Failure> {
    match cli.command {
        None => open_workbench(
            cli.preset.as_deref().unwrap_or(presets::DEFAULT_PRESET),
            &cli.set,
            cli.theme.as_deref(),
        ),
        Some(Command::Tui { preset, set, theme }) => open_workbench(
            preset.as_deref().unwrap_or(presets::DEFAULT_PRESET),
            &set,
            theme.as_deref(),
        ),
        Some(Command::Run {
            preset,
            set,
            csv,
            json,
        }) => run(&preset, &set, csv.as_deref(), json),
        Some(Command::Sweep {
            preset,
            vary,
            set,
            objective,
            csv,
            json,
        }) => sweep(
            preset.as_deref().unwrap_or(presets::DEFAULT_PRESET),
            &vary,
            &set,
            &objective,
            csv.as_deref(),
            json,
        ),
        Some(Command::Report { out, set }) => write_report(&out, &set),
        Some(Command::Plot {
            preset,
            set,
            svg,
            series,
            compare,
        }) => plot(&preset, &set, svg.as_deref(), &series, compare.as_deref()),
        Some(Command::Modes {
            preset,
            set,
            count,
            compare,
        }) => modes(
            preset.as_deref().unwrap_or(presets::DEFAULT_PRESET),
            &set,
            count,
            compare,
        ),
        Some(Command::Simulate {
            preset,
            set,
            torques,
            pd,
            csv,
            json,
        }) => simulate(
            preset.as_deref().unwrap_or(presets::DEFAULT_PRESET),
            &set,
            &torques,
            pd.as_deref(),
            csv.as_deref(),
            json,
        ),
        Some(Command::Check { preset, set }) => {
            let (p, origin) = load_with_overrides(&preset, &set)?;
            let title = match (p.name.is_empty(), p.description.is_empty()) {
                (true, true) => String::new(),
                (false, true) => format!(" ({})", p.name),
                (true, false) => format!(" ({})", p.description),
                (false, false) => format!(" ({}: {})", p.name, p.description),
            };
            emit(&format!("{origin}: ok{title}\n"))
        }
        Some(Command::Presets) => list_presets(),
        Some(Command::Keys) => list_keys(),
    }
}

fn open_workbench(spec: &str, set: &[String], theme: Option<&str>) -> Result<(), Failure> {
    let (p, origin) = load_with_overrides(spec, set)?;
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
    let mut app = crate::tui::app::App::new(p, origin);
    if let Some(message) = app.start_error() {
        return Err(bad(message));
    }
    app.color = crate::tui::app::ColorMode::choose(theme);
    // edits kept when an earlier session was interrupted: offer them
    let dir = crate::presets::recovery::state_dir();
    if let Some(path) = dir.as_deref().and_then(crate::presets::recovery::latest) {
        app.notice = Some(crate::tui::app::Notice::Info(format!(
            "unsaved edits were kept when flexarm was interrupted: R loads {}",
            path.display()
        )));
        app.recovered = Some(path);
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

fn run(spec: &str, set: &[String], csv: Option<&str>, json: bool) -> Result<(), Failure> {
    if json && csv == Some("-") {
        return Err(bad(
            "--json and --csv - would both write to stdout: give --csv a file name",
        ));
    }
    let csv_path = csv_file(csv)?;
    let (p, origin) = load_with_overrides(spec, set)?;
    let sol = solved(&p)?;
    let summary = || {
        if json {
            format!("{}\n", report::json(&p, &sol))
        } else {
            let note = csv_path
                .as_ref()
                .map(|path| format!("\nCSV written to {}\n", path.display()))
                .unwrap_or_default();
            format!("{}{note}", report::text(&p, &origin.to_string(), &sol))
        }
    };
    print_results(
        csv,
        csv_path.as_deref(),
        |w| export::csv::write(w, &sol),
        summary,
    )
}

/// The solution of `p`, or its failure in one line.
fn solved(p: &Checked) -> Result<engine::Solution, Failure> {
    engine::solve(p).map_err(bad)
}

/// What `run` and `simulate` print: with `--csv -` the CSV alone on
/// stdout; else the CSV into its file (if any), then the `summary` (text or
/// JSON). A closed stdout (a pipe into `head`) is not an error.
fn print_results(
    csv: Option<&str>,
    csv_path: Option<&std::path::Path>,
    write_csv: impl Fn(&mut dyn Write) -> std::io::Result<()>,
    summary: impl FnOnce() -> String,
) -> Result<(), Failure> {
    let stdout = std::io::stdout();
    let mut out = stdout.lock();
    let io_fail = |e: std::io::Error| Failure {
        code: 1,
        message: format!("writing output: {e}"),
    };
    let printed = if csv == Some("-") {
        write_csv(&mut out)
    } else {
        if let Some(path) = csv_path {
            write_file("--csv", path, |w| write_csv(w))?;
        }
        out.write_all(summary().as_bytes())
    };
    match printed {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(io_fail(e)),
        _ => Ok(()),
    }
}

/// The path an option (`--csv`, `--svg`) names, checked before any work:
/// not a directory, in a directory that exists.
fn output_path(option: &str, path: &str) -> Result<PathBuf, Failure> {
    let path = PathBuf::from(path);
    if path.is_dir() {
        return Err(bad(format!("{option} {}: is a directory", path.display())));
    }
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        if !dir.is_dir() {
            let what = if dir.exists() {
                "is not a directory"
            } else {
                "does not exist"
            };
            return Err(bad(format!(
                "{option} {}: {} {what}",
                path.display(),
                dir.display()
            )));
        }
    }
    Ok(path)
}

/// Write the file an option names, atomically ([`atomic::write_atomic`]).
/// A signal while the file is written stops the write, whose temporary file
/// is then removed, instead of killing the process with the temporary file
/// left behind.
fn write_file(
    option: &str,
    path: &std::path::Path,
    fill: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<(), Failure> {
    let signal = Arc::new(AtomicUsize::new(0));
    for s in [SIGTERM, SIGHUP, SIGINT] {
        signal_hook::flag::register_usize(s, Arc::clone(&signal), s as usize).map_err(|e| {
            Failure {
                code: 1,
                message: format!("{option} {}: {e}", path.display()),
            }
        })?;
    }
    let written = atomic::write_atomic(path, |w| {
        fill(&mut Interruptible {
            inner: w,
            signal: &signal,
        })
    });
    let s = signal.load(Ordering::Relaxed);
    if s != 0 {
        return Err(Failure {
            code: 128 + s as i32,
            message: format!(
                "{option} {}: interrupted by a signal; nothing written",
                path.display()
            ),
        });
    }
    written.map_err(|e| bad(format!("{option} {}: {e}", path.display())))
}

/// The cases of `--compare KEY=V1,V2,...`: `base` with KEY set to each value
/// in turn, and KEY's field.
fn compare_cases(
    base: &Params,
    spec: &str,
) -> Result<(&'static params::Field, Vec<Checked>), Failure> {
    let whole = params::shown(spec);
    let fail = |why: String| bad(format!("--compare {whole}: {why}"));
    let (key, values) = spec.split_once('=').ok_or_else(|| {
        fail("expected KEY=V1,V2,..., e.g. surface.alpha_deg=90,100,110,120".to_string())
    })?;
    let field = params::lookup(key.trim()).map_err(|e| fail(e.to_string()))?;
    if !figure::is_numeric(field) {
        return Err(fail(format!(
            "{} is not a number (allowed {}); --compare varies a numeric parameter",
            field.key,
            field.allowed()
        )));
    }
    let mut cases: Vec<Checked> = Vec::new();
    for value in values.split(',') {
        if value.trim().is_empty() {
            return Err(fail(format!(
                "an empty value; give {} values separated by commas (allowed {})",
                field.key,
                field.allowed()
            )));
        }
        let mut p = base.clone();
        p.set_text(field.key, value)
            .map_err(|e| fail(e.to_string()))?;
        let p = p.check().map_err(|e| fail(e.to_string()))?;
        if cases.iter().any(|c| field.get(c) == field.get(&p)) {
            return Err(fail(format!(
                "{} = {} is given twice",
                field.key,
                params::shown(value.trim())
            )));
        }
        cases.push(p);
    }
    if !(2..=figure::MAX_CASES).contains(&cases.len()) {
        return Err(fail(format!(
            "{} value{}; give from 2 to {} values",
            cases.len(),
            if cases.len() == 1 { "" } else { "s" },
            figure::MAX_CASES
        )));
    }
    Ok((field, cases))
}

fn plot(
    spec: &str,
    set: &[String],
    svg: Option<&str>,
    series: &str,
    compare: Option<&str>,
) -> Result<(), Failure> {
    let svg = svg.ok_or_else(|| {
        bad("--svg FILE is required: the file to write the figure to, or - for stdout")
    })?;
    let path = match svg {
        "-" => None,
        path => Some(output_path("--svg", path)?),
    };
    let plots = figure::parse_series(series)
        .map_err(|e| bad(format!("--series {}: {e}", params::shown(series))))?;
    let (p, origin) = load_with_overrides(spec, set)?;
    let (compared, cases) = match compare {
        None => (None, vec![p]),
        Some(c) => {
            let (field, cases) = compare_cases(&p, c)?;
            (Some(field), cases)
        }
    };
    let mut solutions = Vec::with_capacity(cases.len());
    for case in &cases {
        let sol = engine::solve(case).map_err(|e| {
            bad(match compared {
                Some(f) => format!("--compare {}: {e}", figure::field_text(f, case)),
                None => e.to_string(),
            })
        })?;
        solutions.push(sol);
    }
    let origin = origin.to_string();
    let figure_cases: Vec<figure::Case> = cases
        .iter()
        .zip(&solutions)
        .map(|(params, solution)| figure::Case {
            origin: &origin,
            params,
            solution,
        })
        .collect();
    let fig = figure::build(
        &figure_cases,
        &plots,
        compared,
        figure::svg::PLOT_WIDTH as usize,
    );
    let text = figure::svg::render(&fig).map_err(|e| Failure {
        code: 1,
        message: e.to_string(),
    })?;
    match &path {
        None => match std::io::stdout().lock().write_all(text.as_bytes()) {
            Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(Failure {
                code: 1,
                message: format!("writing output: {e}"),
            }),
            _ => Ok(()),
        },
        Some(path) => {
            write_file("--svg", path, |w| w.write_all(text.as_bytes()))?;
            let (w, h) = figure::svg::size(&fig);
            emit(&format!(
                "figure written to {} ({} panel{}, {w}×{h} px)\n",
                path.display(),
                fig.panels.len(),
                if fig.panels.len() == 1 { "" } else { "s" }
            ))
        }
    }
}

/// The file `--csv` names (None for none or `-`), checked before any work
/// as [`output_path`] does.
fn csv_file(csv: Option<&str>) -> Result<Option<PathBuf>, Failure> {
    match csv {
        Some("-") | None => Ok(None),
        Some(path) => output_path("--csv", path).map(Some),
    }
}

/// `flexarm sweep`: see [`Command::Sweep`].
fn sweep(
    spec: &str,
    vary: &[String],
    set: &[String],
    objective: &str,
    csv: Option<&str>,
    json: bool,
) -> Result<(), Failure> {
    use crate::sweep::{output, Axis, Objective, Sweep};
    if json && csv == Some("-") {
        return Err(bad(
            "--json and --csv - would both write to stdout: give --csv a file name",
        ));
    }
    if vary.is_empty() {
        return Err(bad(
            "a sweep needs --vary KEY=START:STOP:COUNT (once or twice), e.g. --vary surface.rx=1.2:1.6:41",
        ));
    }
    let csv_path = csv_file(csv)?;
    let objective = Objective::parse(objective).map_err(bad)?;
    let (p, origin) = load_with_overrides(spec, set)?;
    let axes = vary
        .iter()
        .map(|v| Axis::parse(v))
        .collect::<Result<Vec<_>, _>>()
        .map_err(bad)?;
    let grid = Sweep::new(p.into_params(), axes).map_err(bad)?;
    let started = std::time::Instant::now();
    let cases = {
        let progress = Progress::new(grid.len());
        let cases = grid.run(&|| progress.step());
        progress.finish();
        cases
    };
    let elapsed = started.elapsed().as_secs_f64();
    let axes: Vec<String> = grid
        .axes
        .iter()
        .map(|a| {
            let (lo, hi) = (a.values[0], a.values[a.values.len() - 1]);
            format!(
                "{} {}…{}{} ({} values)",
                a.key,
                crate::format::short(lo),
                crate::format::short(hi),
                if a.unit.is_empty() {
                    String::new()
                } else {
                    format!(" {}", a.unit)
                },
                a.values.len()
            )
        })
        .collect();
    let title = format!(
        "sweep of {origin}: {}: {} cases in {elapsed:.2} s on {} threads\n",
        axes.join(" × "),
        cases.len(),
        rayon::current_num_threads()
    );
    let conclusion = output::conclusion(&grid, &cases, &objective);
    let stdout = std::io::stdout();
    let mut out = stdout.lock();
    let io_fail = |e: std::io::Error| Failure {
        code: 1,
        message: format!("writing output: {e}"),
    };
    let written = if csv == Some("-") {
        let _ = write!(std::io::stderr(), "{title}{conclusion}");
        output::write_csv(&mut out, &grid, &cases)
    } else {
        if let Some(path) = &csv_path {
            atomic::write_atomic(path, |w| output::write_csv(w, &grid, &cases))
                .map_err(|e| bad(format!("--csv {}: {e}", path.display())))?;
        }
        if json {
            writeln!(out, "{}", output::json(&grid, &cases, &objective))
        } else {
            let rows = match &csv_path {
                Some(path) => format!("CSV written to {}\n", path.display()),
                None => output::table(&grid, &cases),
            };
            write!(out, "{title}{rows}{conclusion}")
        }
    };
    match written {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(io_fail(e)),
        _ => Ok(()),
    }
}

/// `flexarm report`: see [`Command::Report`].
fn write_report(out: &std::path::Path, set: &[String]) -> Result<(), Failure> {
    use crate::study;
    if out.exists() && !out.is_dir() {
        return Err(bad(format!(
            "--out {}: exists and is not a directory",
            out.display()
        )));
    }
    // the study first: a bad --set leaves no directory behind
    let started = std::time::Instant::now();
    let done = study::run(set).map_err(bad)?;
    std::fs::create_dir_all(out).map_err(|e| bad(format!("--out {}: {e}", out.display())))?;
    let (figures, files) = report::study::figures(&done).map_err(|e| Failure {
        code: 1,
        message: e.to_string(),
    })?;
    for (name, text) in &files {
        write_file("--out", &out.join(name), |w| w.write_all(text.as_bytes()))?;
    }
    let report = out.join("report.md");
    atomic::write_atomic(&report, |w| {
        w.write_all(report::study::markdown(&done, &figures).as_bytes())
    })
    .map_err(|e| bad(format!("{}: {e}", report.display())))?;
    emit(&format!(
        "report written to {} in {:.1} s\n{}\n",
        report.display(),
        started.elapsed().as_secs_f64(),
        report::study::answer(&done)
    ))
}

/// The allowed natural frequencies of `--pd`, rad/s.
const PD_OMEGA_RANGE: std::ops::RangeInclusive<f64> = 0.1..=1000.0;

/// `flexarm simulate`: see [`Command::Simulate`].
fn simulate(
    spec: &str,
    set: &[String],
    torques: &str,
    pd: Option<&str>,
    csv: Option<&str>,
    json: bool,
) -> Result<(), Failure> {
    use crate::simulate::{self as sim, TorqueSet};
    let sets = match torques {
        "rigid" => vec![TorqueSet::Rigid],
        "flex" => vec![TorqueSet::Flexible],
        "exact" => vec![TorqueSet::Exact],
        "both" => vec![TorqueSet::Rigid, TorqueSet::Flexible, TorqueSet::Exact],
        other => {
            return Err(bad(format!(
                "--torques {}: allowed rigid, flex, exact or both",
                params::shown(other)
            )))
        }
    };
    let pd_omega = match pd {
        None => None,
        Some(text) => {
            let range = format!(
                "allowed a number from {} to {} rad/s",
                PD_OMEGA_RANGE.start(),
                PD_OMEGA_RANGE.end()
            );
            match text.trim().parse::<f64>() {
                Ok(w) if PD_OMEGA_RANGE.contains(&w) => Some(w),
                _ => return Err(bad(format!("--pd {}: {range}", params::shown(text)))),
            }
        }
    };
    if json && csv == Some("-") {
        return Err(bad(
            "--json and --csv - would both write to stdout: give --csv a file name",
        ));
    }
    let csv_path = csv_file(csv)?;
    let (p, origin) = load_with_overrides(spec, set)?;
    // `both`: the exact torques too wherever they apply
    let sets: Vec<TorqueSet> = if torques == "both" && !sim::exact_applies(&p) {
        sets.into_iter()
            .filter(|s| *s != TorqueSet::Exact)
            .collect()
    } else {
        sets
    };
    let sol = solved(&p)?;
    let done = sim::simulate(&p, &sol, &sets, pd_omega).map_err(bad)?;
    let origin = origin.to_string();
    let summary = || {
        if json {
            format!("{}\n", sim::output::json(&origin, &done))
        } else {
            let note = csv_path
                .as_ref()
                .map(|path| format!("CSV written to {}\n", path.display()))
                .unwrap_or_default();
            format!("{}{note}", sim::output::text(&origin, &done))
        }
    };
    print_results(
        csv,
        csv_path.as_deref(),
        |w| sim::output::write_csv(w, &done),
        summary,
    )
}

/// `flexarm modes`: see [`Command::Modes`].
fn modes(spec: &str, set: &[String], count: usize, compare: bool) -> Result<(), Failure> {
    use crate::engine::arm_modes::{frequencies, sines_for, zero_dynamics, Configuration};
    use crate::params::{HubModel, Words};
    if !(1..=8).contains(&count) {
        return Err(bad(format!(
            "--count {count}: allowed a whole number from 1 to 8"
        )));
    }
    let (p, origin) = load_with_overrides(spec, set)?;
    let n = sines_for(count, p.flex.modes);
    let models: Vec<HubModel> = if compare {
        vec![HubModel::Chord, HubModel::Root]
    } else {
        vec![p.flex.hub]
    };
    let about = |hub: HubModel| {
        match hub {
        HubModel::Chord => "chord: the paper's model (hub and tip inertia turn with the chord, sines alone)",
        HubModel::Root => "root:  the hub on the beam's root slope, the tip inertia on the tip slope, sines and two static shapes (docs/model.md §13)",
    }
    };
    let mut text = format!(
        "{origin}: natural frequencies at the start pose (linearised, no gravity), {n} sines\n"
    );
    for hub in &models {
        text.push_str(about(*hub));
        text.push('\n');
    }
    let cells = |hub: HubModel, c: Configuration| {
        let w: Vec<f64> = frequencies(&p, hub, c, n)
            .map_err(|e| {
                bad(format!(
                    "{origin}: the arm's frequencies cannot be computed: {e}"
                ))
            })?
            .into_iter()
            .take(count)
            .collect();
        let rad: String = w
            .iter()
            .map(|v| format!("{:>9}", crate::format::sig3(*v)))
            .collect();
        let hz: String = w
            .iter()
            .map(|v| format!("{:>9}", crate::format::sig3(v / std::f64::consts::TAU)))
            .collect();
        Ok::<_, Failure>((rad, hz))
    };
    // one block of columns per model: rad/s, then Hz
    let width = 9 * count;
    text.push_str(&format!("\n{:<36}", "configuration"));
    for hub in &models {
        let name = hub.word();
        text.push_str(&format!(
            " {:<width$}  {:<width$}",
            format!("{name}: rad/s"),
            "Hz"
        ));
    }
    text = text.trim_end().to_string();
    text.push('\n');
    for c in Configuration::ALL {
        text.push_str(&format!("{:<36}", c.describe()));
        for hub in &models {
            let (rad, hz) = cells(*hub, c)?;
            text.push_str(&format!(" {rad:<width$}  {hz:<width$}"));
        }
        text = text.trim_end().to_string();
        text.push('\n');
    }
    // the zero dynamics: eigenvalues, not frequencies
    text.push_str(
        "\nzero dynamics of chord tracking (link 1 held, the motor torque holding the chord still), eigenvalues s in 1/s:\n",
    );
    for hub in &models {
        let s: Vec<String> = zero_dynamics(&p, *hub, n)
            .map_err(|e| {
                bad(format!(
                    "{origin}: the zero dynamics cannot be computed: {e}"
                ))
            })?
            .into_iter()
            .take(count)
            .map(|z| {
                if z.im == 0.0 {
                    format!("±{} (real: unstable)", crate::format::sig3(z.re))
                } else if z.re == 0.0 {
                    format!("±{}i", crate::format::sig3(z.im))
                } else {
                    format!(
                        "±({} ± {}i)",
                        crate::format::sig3(z.re),
                        crate::format::sig3(z.im)
                    )
                }
            })
            .collect();
        text.push_str(&format!(
            "  {:<6} {}\n",
            format!("{}:", hub.word()),
            s.join(", ")
        ));
    }
    emit(&text)
}

/// A progress bar on stderr for a long sweep: shown only when stderr is a
/// terminal, and only once the sweep has run for half a second.
struct Progress {
    bar: indicatif::ProgressBar,
    started: std::time::Instant,
    terminal: bool,
    shown: std::sync::atomic::AtomicBool,
}

impl Progress {
    fn new(cases: usize) -> Self {
        use std::io::IsTerminal;
        let bar = indicatif::ProgressBar::with_draw_target(
            Some(cases as u64),
            indicatif::ProgressDrawTarget::hidden(),
        );
        if let Ok(style) = indicatif::ProgressStyle::with_template(
            "{bar:40} {pos}/{len} cases, {elapsed} elapsed, about {eta} left",
        ) {
            bar.set_style(style);
        }
        Progress {
            bar,
            started: std::time::Instant::now(),
            terminal: std::io::stderr().is_terminal(),
            shown: std::sync::atomic::AtomicBool::new(false),
        }
    }

    /// One more case done.
    fn step(&self) {
        self.bar.inc(1);
        if self.terminal
            && self.started.elapsed().as_secs_f64() > 0.5
            && !self.shown.swap(true, Ordering::Relaxed)
        {
            self.bar
                .set_draw_target(indicatif::ProgressDrawTarget::stderr());
        }
    }

    fn finish(&self) {
        self.bar.finish_and_clear();
    }
}

/// A writer that fails once a signal has been noted in `signal`.
struct Interruptible<'a> {
    inner: &'a mut dyn Write,
    signal: &'a AtomicUsize,
}

impl Write for Interruptible<'_> {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        if self.signal.load(Ordering::Relaxed) != 0 {
            // not ErrorKind::Interrupted: write_all would retry that
            return Err(std::io::Error::other("interrupted by a signal"));
        }
        self.inner.write(buf)
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.inner.flush()
    }
}

/// Print to stdout; a closed pipe (`| head`) is not an error.
fn emit(text: &str) -> Result<(), Failure> {
    match std::io::stdout().lock().write_all(text.as_bytes()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(Failure {
            code: 1,
            message: format!("writing output: {e}"),
        }),
        _ => Ok(()),
    }
}

fn list_presets() -> Result<(), Failure> {
    let mut text = String::new();
    for e in presets::EMBEDDED {
        let desc = Params::from_toml_str(e.toml)
            .map(|p| p.description)
            .unwrap_or_else(|err| format!("(invalid: {err})"));
        text.push_str(&format!("{:<16} {desc}\n", e.id));
    }
    emit(&text)
}

fn list_keys() -> Result<(), Failure> {
    let defaults = Params::default();
    let mut text = format!("{:<28} {:<8} {:<40} default\n", "key", "unit", "allowed");
    for f in params::FIELDS {
        let unit = if f.unit.is_empty() { "-" } else { f.unit };
        let mark = if f.assumed {
            "  (assumed, not in the paper)"
        } else {
            ""
        };
        let unused = f
            .unused_rule()
            .map_or(String::new(), |u| format!("  ({})", u.reason));
        text.push_str(&format!(
            "{:<28} {:<8} {:<40} {}{mark}{unused}\n",
            f.key,
            unit,
            f.allowed(),
            f.get(&defaults)
        ));
    }
    text.push_str(&format!(
        "\nOutput series (CSV columns marked *, docs/model.md §10)\n{:<28} {:<8} description\n",
        "key", "unit"
    ));
    for o in crate::engine::OUTPUTS {
        let key = format!("{}{}", o.key, if o.csv { " *" } else { "" });
        text.push_str(&format!("{key:<28} {:<8} {}\n", o.unit, o.description));
    }
    emit(&text)
}
