//! The status bar: what is loaded (with a mark when edited), the validity
//! verdict, the last solve's compute time (or the name of the view shown
//! when it is not the single case), the time cursor, then the last
//! error or message, or the hint row ([`super::hints`]).

use super::fit;
use crate::format::short;
use crate::report::validity_line;
use crate::tui::app::{App, Mode, Notice, View};
use crate::tui::theme::Theme;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::Modifier;
use ratatui::text::{Line, Span};
use ratatui::widgets::Widget;
use std::time::Duration;

/// The compute time as shown, e.g. `0.42 ms`.
pub fn solve_time_text(d: Duration) -> String {
    let ms = d.as_secs_f64() * 1e3;
    if ms < 10.0 {
        format!("{ms:.2} ms")
    } else if ms < 1000.0 {
        format!("{ms:.0} ms")
    } else {
        format!("{:.1} s", ms / 1e3)
    }
}

/// The fewest characters a long preset name is cut to (with …) to make
/// room for the rest of the status bar.
const LABEL_MIN: usize = 20;

/// The fewest characters it is cut to when the bar is still too long: then
/// the verdict's end gives way, never the time cursor.
const LABEL_FLOOR: usize = 10;

/// The name of the view shown, long and short, unless it is the single
/// case.
fn view_names(app: &App) -> Option<[String; 2]> {
    let names = match app.ui.view {
        View::Single => return None,
        View::Alphas => [
            format!("4 alphas at rx {} m", short(app.doc.params.surface.rx)),
            "4 alphas".to_string(),
        ],
        View::Grid => ["paper grid".to_string(), "grid".to_string()],
        View::Loaded => ["edited vs loaded".to_string(), "vs loaded".to_string()],
        View::HeatMap => {
            let done = match &app.jobs.view {
                Some(p) => format!(" {}/{}", p.done, p.work.len()),
                None => String::new(),
            };
            [format!("heat map{done}"), format!("map{done}")]
        }
        View::Forward => ["forward check".to_string(), "forward".to_string()],
    };
    Some(names)
}

/// Draw the status bar in `rect` (two rows).
pub fn render(app: &App, rect: Rect, theme: &Theme, buf: &mut Buffer) {
    let w = rect.width as usize;
    let sep = || Span::styled(" │ ", theme.dim());
    let p = &app.results.solved_params;
    let sm = &app.results.solution.summary;
    let mut verdict = validity_line(p, sm);
    let heavy_damping = crate::report::caution(p).is_some();
    let valid = (!p.flex.enabled || sm.flex_valid) && !heavy_damping;
    let view_names = view_names(app);
    let solve = if app.solving() {
        "computing…".to_string()
    } else {
        format!("solve {}", solve_time_text(app.results.solve_time))
    };
    let t = format!(
        "{} t {:.3} s",
        if app.ui.playing { "▶" } else { "⏸" },
        app.results
            .solution
            .series
            .t
            .get(app.cursor_index())
            .copied()
            .unwrap_or(0.0)
    );
    let mut label = app.preset_label();
    let name = &app.doc.params.name;
    // the caveat after the verdict, shorter where the bar is narrow
    let exact = app.results.solution.summary.exact.map(|w| w.preactuation_s);
    let window: Vec<String>;
    let suffixes: &[&str] = if let Some(t_pre) = exact {
        // which torques are drawn: the exact inverse's, from before t = 0
        let t = crate::format::sig3(t_pre);
        window = vec![
            format!(" · exact-inverse torques from -{t} s (§14)"),
            format!(" · exact torques from -{t} s"),
            " · exact torques".to_string(),
            String::new(),
        ];
        &[&window[0], &window[1], &window[2], &window[3]]
    } else if p.flex.enabled && p.flex.hub == crate::params::HubModel::Root {
        &[" · hub on the root slope (§13)", " · hub on root", ""]
    } else if heavy_damping {
        &[" · shifting less accurate at zeta > 3", " · zeta > 3", ""]
    } else if valid && crate::report::hub_caveat(p).is_some() {
        &[
            " · heavy hub: correction below the model's own error",
            " · heavy hub: below model error",
            "",
        ]
    } else {
        &[""]
    };
    // a long preset name (a file's) is cut, with …, before anything else
    // gives way: down to LABEL_MIN characters (a shorter one is never cut)
    let mouse_w = if app.ui.mouse_capture { 0 } else { 12 };
    let solve_w = match &view_names {
        Some([long, _]) => long.chars().count(),
        None => solve.chars().count(),
    };
    // the bar's other parts and separators (11: the spaces, `*`, `⚠` and
    // the three │ between them)
    let others = 11
        + solve_w
        + t.chars().count()
        + verdict.chars().count()
        + suffixes[0].chars().count()
        + mouse_w;
    if label.chars().count() + others > w {
        label = fit(&label, w.saturating_sub(others).max(LABEL_MIN));
    }
    // a view other than the single case is named in place of the solve
    // time (the longer name where it fits)
    let mut solve = solve;
    if let Some([long, short]) = &view_names {
        let base = label.chars().count() + 2 + t.chars().count() + 9 + verdict.chars().count();
        solve = if base + long.chars().count() <= w {
            long.clone()
        } else {
            short.clone()
        };
    }
    let fixed = label.chars().count() + 2 + solve.chars().count() + t.chars().count() + 9;
    let fits =
        |verdict: &str, suffix: &str| fixed + verdict.chars().count() + suffix.chars().count() <= w;
    let mut suffix = suffixes[0];
    if !fits(&verdict, suffix) {
        if let Some(k) = verdict.find(" (limit") {
            verdict.truncate(k);
        }
    }
    if !fits(&verdict, suffix) {
        verdict = verdict
            .replace("flexible model outside validity", "outside validity")
            .replace("flexible model valid", "valid")
            .replace("flexible link off: rigid model only", "rigid only");
    }
    for s in suffixes {
        suffix = s;
        if fits(&verdict, suffix) {
            break;
        }
    }
    verdict.push_str(suffix);
    // the time cursor always shows: what is still too long is the verdict's
    // end, cut with …
    // (the preset name first, down to LABEL_FLOOR)
    let total = fixed + verdict.chars().count() + mouse_w;
    if total > w {
        let mut excess = total - w;
        let l = label.chars().count();
        let give = excess.min(l.saturating_sub(LABEL_FLOOR));
        if give > 0 {
            label = fit(&label, l - give);
            excess -= give;
        }
        if excess > 0 {
            let keep = verdict.chars().count().saturating_sub(excess).max(1);
            verdict = fit(&verdict, keep);
        }
    }
    let show_name = fixed + verdict.chars().count() + name.chars().count() + 3 <= w;
    let mut spans = vec![Span::styled(format!(" {label}"), theme.title(true))];
    spans.push(if app.modified() {
        Span::styled("* ", theme.warn())
    } else {
        Span::raw("  ")
    });
    if show_name {
        spans.push(Span::styled(name.clone(), theme.dim()));
        spans.push(sep());
    }
    spans.push(Span::styled(
        if valid {
            verdict
        } else {
            format!("⚠ {verdict}")
        },
        if valid { theme.ok() } else { theme.warn() },
    ));
    spans.push(sep());
    spans.push(if view_names.is_some() {
        Span::styled(solve, theme.title(true))
    } else {
        Span::raw(solve)
    });
    spans.push(sep());
    spans.push(Span::raw(t));
    if !app.ui.mouse_capture {
        spans.push(sep());
        spans.push(Span::styled("mouse off", theme.dim()));
    }
    Line::from(spans)
        .style(theme.text().add_modifier(Modifier::REVERSED))
        .render(Rect::new(rect.x, rect.y, rect.width, 1), buf);
    // the bar is reversed; fill its whole row
    for x in rect.x..rect.right() {
        let cell = &mut buf[(x, rect.y)];
        cell.set_style(cell.style().add_modifier(Modifier::REVERSED));
    }

    let second = Rect::new(rect.x, rect.y + 1, rect.width, 1);
    // the last message in the main screen (shown whole above the bar when
    // it is longer than the row), else the keys of what has the keyboard:
    // an entry or a dialog shows its own error
    let line = match (&app.ui.mode, &app.ui.notice) {
        (Mode::Normal, Some(Notice::Error(e))) => Line::from(vec![
            Span::styled(" error: ", theme.error()),
            Span::styled(fit(e, w.saturating_sub(9)), theme.error()),
        ]),
        (Mode::Normal, Some(Notice::Info(m))) => {
            Line::styled(format!(" {}", fit(m, w.saturating_sub(1))), theme.info())
        }
        _ => super::hints::line(app, w, theme),
    };
    line.render(second, buf);
}
