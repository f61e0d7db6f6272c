//! Drawing: a pure function of [`App`], one file per part of the screen.
//! Nothing here changes state; the same `App` always draws the same cells.

pub(crate) mod chart_key;
pub mod charts;
pub(crate) mod compare;
pub(crate) mod forward;
pub(crate) mod heatmap;
pub mod help;
pub(crate) mod hints;
pub mod layout;
pub mod panels;
pub(crate) mod paper_grid;
pub mod picker;
pub mod prompt;
pub mod readout;
pub mod schematic;
pub mod status;

use super::app::{App, Confirm, Mode, View};
use super::theme::{Capabilities, Theme};
use crate::format::real as fmt_real;
use crate::params::Value;
use ratatui::buffer::Buffer;
use ratatui::layout::{Alignment, Rect};
use ratatui::text::Line;
use ratatui::widgets::{Paragraph, Widget, Wrap};

impl Widget for &App {
    fn render(self, area: Rect, buf: &mut Buffer) {
        render(self, area, buf);
    }
}

/// Draw the whole screen of `app` into `buf`, for the terminal's
/// capabilities as installed ([`Capabilities::install`]).
pub fn render(app: &App, area: Rect, buf: &mut Buffer) {
    render_for(app, area, buf, Capabilities::current());
}

/// Draw the whole screen of `app` into `buf` for a terminal of `caps`: as
/// for a full one, then brought down to what it shows ([`downgrade`]).
pub fn render_for(app: &App, area: Rect, buf: &mut Buffer, caps: Capabilities) {
    render_recorded(app, area, buf, caps);
}

/// As [`render_for`]; where the mouse can point in the frame drawn.
pub fn render_recorded(
    app: &App,
    area: Rect,
    buf: &mut Buffer,
    caps: Capabilities,
) -> layout::Hits {
    let hits = draw(app, area, buf);
    if !caps.is_full() {
        downgrade(buf, area, caps);
    }
    hits
}

/// Bring the cells of `area` down to `caps`: without UTF-8 every symbol
/// to ASCII (Braille dots to `.`, `:`, `*`; box drawing to `-`, `=`, `|`,
/// `+`; the band `▄` to `_`; `•` to `*`; Greek letters to Latin ones), with
/// 8 colours the bright ones to their base, with none no colour.
pub fn downgrade(buf: &mut Buffer, area: Rect, caps: Capabilities) {
    use ratatui::style::Color;
    let area = area.intersection(buf.area);
    for y in area.top()..area.bottom() {
        for x in area.left()..area.right() {
            let cell = &mut buf[(x, y)];
            if !caps.unicode && !cell.symbol().is_ascii() {
                let c = cell.symbol().chars().next().unwrap_or(' ');
                cell.set_char(ascii_of(c));
            }
            let down = |c: Color| match (caps.colors, c) {
                (0, _) => Color::Reset,
                (16.., c) => c,
                (_, Color::LightRed) => Color::Red,
                (_, Color::LightGreen) => Color::Green,
                (_, Color::LightYellow) => Color::Yellow,
                (_, Color::LightBlue) => Color::Blue,
                (_, Color::LightMagenta) => Color::Magenta,
                (_, Color::LightCyan) => Color::Cyan,
                (_, Color::White) => Color::Gray,
                (_, Color::DarkGray) => Color::Reset,
                (_, c) => c,
            };
            cell.fg = down(cell.fg);
            cell.bg = down(cell.bg);
        }
    }
}

/// An ASCII stand-in for `c`.
fn ascii_of(c: char) -> char {
    match c {
        '\u{2800}' => ' ',
        '\u{2801}'..='\u{28FF}' => match (c as u32 - 0x2800).count_ones() {
            1 | 2 => '.',
            3 | 4 => ':',
            _ => '*',
        },
        '─' | '┄' | '┈' | '╌' | '╴' | '╶' => '-',
        '━' | '═' | '┅' | '╍' => '=',
        '│' | '┃' | '║' | '┆' | '┇' | '╎' | '▏' => '|',
        '\u{2500}'..='\u{257F}' => '+',
        '▄' | '▁' | '▂' | '▃' => '_',
        '▀' | '▔' => '"',
        '█' | '▓' => '#',
        '▒' => ':',
        '░' => '.',
        '•' | '●' => '*',
        '·' => '.',
        '…' => '~',
        '×' => 'x',
        '→' | '▸' | '▶' | '›' => '>',
        '←' | '◂' | '‹' => '<',
        '↑' => '^',
        '↓' => 'v',
        '⚠' => '!',
        '✗' => 'X',
        '✓' => 'v',
        '⏸' => '=',
        '–' | '—' | '−' => '-',
        '°' => 'o',
        '²' => '2',
        '³' => '3',
        '≤' => '<',
        '≥' => '>',
        '≈' => '~',
        '±' => '+',
        'τ' => 't',
        'θ' => 'q',
        'ω' => 'w',
        'α' => 'a',
        'ζ' => 'z',
        'ρ' => 'r',
        'µ' | 'μ' => 'u',
        '§' => 'S',
        _ => '?',
    }
}

/// Draw the whole screen of `app` into `buf`, for a full terminal.
fn draw(app: &App, area: Rect, buf: &mut Buffer) -> layout::Hits {
    let theme = Theme::new(app.ui.color);
    let screen = layout::screen(area, app);
    let mut hits = layout::Hits::default();
    if screen.too_small {
        too_small(app, area, buf, &theme);
        return hits;
    }
    // the focused panel's border last: where panels share a border line,
    // it is drawn as the focused one's
    let focused = app.ui.panel % super::app::PANELS.len();
    let (others, focus): (Vec<_>, Vec<_>) =
        screen.panels.iter().partition(|pa| pa.index != focused);
    for pa in others.iter().chain(&focus) {
        panels::frame(app, pa, &theme, buf);
    }
    // the fields are clicked as drawn, except in the entry of one
    let editing = matches!(app.ui.mode, Mode::Editing(_));
    for pa in &screen.panels {
        let rows = panels::render(app, pa, &theme, buf);
        hits.panel(pa.rect, pa.index, if editing { Vec::new() } else { rows });
    }
    for (id, rect) in &screen.charts {
        if let Some(plot) = charts::render(app, *id, *rect, &theme, buf) {
            hits.chart(*rect, plot, app.time_span());
        }
    }
    if let Some(r) = screen.schematic {
        schematic::render(app, r, &theme, buf);
    }
    if let Some(r) = screen.readout {
        readout::render(app, r, &theme, buf);
    }
    if let Some(r) = screen.view {
        match app.ui.view {
            View::HeatMap => heatmap::render(app, r, &theme, buf),
            View::Grid => paper_grid::render(app, r, &theme, buf),
            View::Alphas | View::Loaded => compare::render(app, r, screen.view_below, &theme, buf),
            View::Forward => forward::render(app, r, &theme, buf),
            View::Single => {}
        }
    }
    status::render(app, screen.status, &theme, buf);
    if app.ui.mode == Mode::Normal {
        whole_message(app, screen.status, &theme, buf);
    }
    match &app.ui.mode {
        Mode::Help(scroll) => help::render(*scroll, area, &theme, buf),
        Mode::Picker(p) => picker::render(p, area, &theme, buf),
        Mode::Prompt(p) => prompt::render_prompt(p, &app.ui.cwd, area, &theme, buf),
        Mode::Confirm(c) => prompt::render_confirm(app, c, area, &theme, buf),
        Mode::Normal | Mode::Editing(_) => {}
    }
    hits
}

/// A message longer than the status row (which shows it cut) is also shown
/// whole, wrapped in a box just above the status bar, until the next key
/// (Esc only clears it): it never needs a key to be read.
fn whole_message(app: &App, status: Rect, theme: &Theme, buf: &mut Buffer) {
    use crate::tui::app::Notice;
    use ratatui::widgets::{Block, Borders, Clear};
    let (text, style) = match &app.ui.notice {
        Some(Notice::Error(e)) => (format!("error: {e}"), theme.error()),
        Some(Notice::Info(m)) => (m.clone(), theme.info()),
        None => return,
    };
    let w = usize::from(status.width);
    if text.chars().count() + 2 <= w {
        return;
    }
    let inner_w = w.saturating_sub(4).max(10);
    let lines: Vec<Line> = panels::wrap(&text, inner_w)
        .into_iter()
        .take(6)
        .map(|l| Line::styled(l, style))
        .collect();
    let h = lines.len() as u16 + 2;
    let r = Rect::new(
        status.x + 1,
        status.y.saturating_sub(h),
        status.width.saturating_sub(2),
        h,
    );
    Clear.render(r, buf);
    Paragraph::new(lines)
        .block(
            Block::default()
                .borders(Borders::ALL)
                .border_style(style)
                .title_bottom(Line::styled(" Esc clears ", theme.dim()).right_aligned()),
        )
        .render(r, buf);
}

/// What is open and waiting for a key, in one line, for the too-small
/// screen (None in the main screen).
fn waiting(app: &App) -> Option<String> {
    Some(match &app.ui.mode {
        Mode::Normal => return None,
        Mode::Confirm(Confirm::Quit) => {
            "A question is waiting: unsaved edits. s saves, then quits · d discards and quits · Esc stays".to_string()
        }
        Mode::Confirm(Confirm::Overwrite { path, .. }) => format!(
            "A question is waiting: overwrite {}? y overwrites · n or Esc does not",
            path.display()
        ),
        Mode::Confirm(Confirm::Discard(e)) => format!(
            "A question is waiting: load {} and lose the unsaved edits? y loads · n or Esc does not",
            e.label
        ),
        Mode::Prompt(_) => "A file name is being typed: Enter writes · Esc cancels".to_string(),
        Mode::Editing(_) => "A value is being typed: Enter accepts · Esc cancels".to_string(),
        Mode::Picker(_) => "The preset picker is open: Esc closes it".to_string(),
        Mode::Help(_) => "The help is open: Esc, ? or q closes it".to_string(),
    })
}

fn too_small(app: &App, area: Rect, buf: &mut Buffer, theme: &Theme) {
    let keys = match waiting(app) {
        Some(w) => Line::styled(w, theme.warn()),
        None => Line::styled("q quits", theme.dim()),
    };
    let text = vec![
        Line::styled("flexarm", theme.title(true)),
        Line::raw(""),
        Line::raw(format!(
            "The terminal is {}×{}: enlarge the terminal to at least {}×{}.",
            area.width,
            area.height,
            layout::MIN_WIDTH,
            layout::MIN_HEIGHT
        )),
        Line::raw(""),
        keys,
    ];
    let h = (text.len() as u16 + 4).min(area.height);
    let y = area.y + area.height.saturating_sub(h) / 2;
    Paragraph::new(text)
        .alignment(Alignment::Center)
        .wrap(Wrap { trim: true })
        .render(Rect::new(area.x, y, area.width, h), buf);
}

/// A rectangle of `w` × `h` centred in `area` (shrunk to fit).
pub fn centered(area: Rect, w: u16, h: u16) -> Rect {
    let w = w.min(area.width);
    let h = h.min(area.height);
    Rect::new(
        area.x + (area.width - w) / 2,
        area.y + (area.height - h) / 2,
        w,
        h,
    )
}

/// A field value as shown in a panel: reals to six significant digits
/// (the exact value is what Enter offers to edit).
pub fn show_value(v: &Value) -> String {
    match v {
        Value::Real(x) => compact_real(*x),
        other => other.to_string(),
    }
}

/// A real number in at most about eight characters: [`crate::format::real`]
/// when it is that short, else six significant digits (three below 1e-3),
/// plain or scientific by the crate's one rule ([`crate::format::is_plain`]).
pub fn compact_real(x: f64) -> String {
    let exact = fmt_real(x);
    if exact.len() <= 8 {
        return exact;
    }
    let a = x.abs();
    if crate::format::is_plain(x) {
        let int_digits = (a.log10().floor() as i32 + 1).max(1);
        let decimals = if a < 1e-3 {
            6
        } else {
            (6 - int_digits).max(0) as usize
        };
        let s = format!("{x:.decimals$}");
        let s = if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        };
        s
    } else {
        format!("{x:.3e}")
    }
}

/// A value on a scale or in a range, to three significant digits without
/// trailing zeros (`0`, `180`, `-92.2`, `0.05`).
pub fn scale_value(x: f64) -> String {
    let s = crate::format::sig3(x);
    if s.contains('.') && !s.contains('e') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// Cut `s` to at most `w` characters, marking the cut with `…`.
pub fn fit(s: &str, w: usize) -> String {
    if s.chars().count() <= w {
        s.to_string()
    } else if w == 0 {
        String::new()
    } else {
        let mut out: String = s.chars().take(w - 1).collect();
        out.push('…');
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn compact_reals() {
        assert_eq!(compact_real(1.0053096491487339), "1.00531");
        assert_eq!(compact_real(0.65), "0.65");
        assert_eq!(compact_real(5.0e-4), "0.0005");
        assert_eq!(compact_real(1000.0), "1000.0");
        assert_eq!(compact_real(0.00012345678), "0.000123");
        assert_eq!(compact_real(0.000012345678), "1.235e-5");
        assert_eq!(compact_real(12345678.9), "1.235e7");
        assert_eq!(compact_real(1e300), "1e300");
        assert_eq!(compact_real(1e-300), "1e-300");
    }

    #[test]
    fn scale_values_drop_trailing_zeros() {
        assert_eq!(scale_value(0.0), "0");
        assert_eq!(scale_value(180.2), "180");
        assert_eq!(scale_value(-92.2), "-92.2");
        assert_eq!(scale_value(0.050), "0.05");
        assert_eq!(scale_value(1.5e-5), "1.50e-5");
    }

    #[test]
    fn fit_marks_cuts() {
        assert_eq!(fit("abcdef", 4), "abc…");
        assert_eq!(fit("abc", 4), "abc");
    }
}
