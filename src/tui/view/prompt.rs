//! Small dialogs: the path prompt of save and export, and yes/no questions.

use super::panels::wrap;
use super::{centered, fit};
use crate::tui::app::{App, Confirm, Prompt, PromptKind};
use crate::tui::theme::Theme;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Borders, Clear, Paragraph, Widget};
use std::path::Path;

/// `dir` as it is shown: under the home directory as `~/…`.
fn home_short(dir: &Path) -> String {
    let home = std::env::var_os("HOME").filter(|h| !h.is_empty());
    match home.as_deref().and_then(|h| dir.strip_prefix(h).ok()) {
        Some(rest) if rest.as_os_str().is_empty() => "~".to_string(),
        Some(rest) => format!("~/{}", rest.display()),
        None => dir.display().to_string(),
    }
}

fn dialog(title: String, lines: Vec<Line<'_>>, area: Rect, theme: &Theme, buf: &mut Buffer) {
    let w = area.width.saturating_sub(10).clamp(40, 76);
    let r = centered(area, w, lines.len() as u16 + 2);
    Clear.render(r, buf);
    Paragraph::new(lines)
        .block(
            Block::default()
                .borders(Borders::ALL)
                .border_style(theme.border(true))
                .title(Span::styled(title, theme.title(true))),
        )
        .render(r, buf);
}

/// Draw a path prompt.
pub fn render_prompt(p: &Prompt, cwd: &Path, area: Rect, theme: &Theme, buf: &mut Buffer) {
    let (title, what) = match p.kind {
        PromptKind::Save => (
            " Save preset ",
            "Save the parameters as a preset TOML file:",
        ),
        PromptKind::Figure => (
            " Export figure ",
            "Write the view on screen as an SVG figure to:",
        ),
        PromptKind::Export => (
            " Export CSV ",
            "Write the run's time series (docs/model.md §10) to:",
        ),
    };
    let inner_w = area.width.saturating_sub(10).clamp(40, 76) as usize - 2;
    let n = p.text.chars().count();
    let shown: String = p
        .text
        .chars()
        .skip((n + 2).saturating_sub(inner_w))
        .collect();
    let mut lines = vec![
        Line::raw(what),
        Line::styled(format!("{shown}▏"), theme.input()),
    ];
    if let Some(e) = &p.error {
        for l in wrap(&format!("✗ {e}"), inner_w) {
            lines.push(Line::styled(l, theme.error()));
        }
    }
    let ext = match p.kind {
        PromptKind::Save => ".toml",
        PromptKind::Figure => ".svg",
        PromptKind::Export => ".csv",
    };
    let help = format!(
        "Enter writes · Esc cancels · Ctrl-U clears; a relative path is taken from {} (where flexarm was started), ~/ is your home; {ext} is added to a name without one",
        home_short(cwd)
    );
    for l in wrap(&help, inner_w) {
        lines.push(Line::styled(l, theme.dim()));
    }
    dialog(title.to_string(), lines, area, theme, buf);
}

/// Draw a yes/no question.
pub fn render_confirm(app: &App, c: &Confirm, area: Rect, theme: &Theme, buf: &mut Buffer) {
    let inner_w = area.width.saturating_sub(10).clamp(40, 76) as usize - 2;
    let (title, question) = match c {
        Confirm::Quit => (
            " Quit? ",
            format!("{} has unsaved edits.", app.preset_label()),
        ),
        Confirm::Overwrite { path, .. } => (
            " Overwrite? ",
            if Some(path) == app_origin_file(app) {
                format!(
                    "{} exists: it is the preset loaded. Overwrite it with the values edited?",
                    path.display()
                )
            } else {
                format!("{} exists. Overwrite it?", path.display())
            },
        ),
        Confirm::Discard(e) => (
            " Load preset? ",
            format!(
                "Load {} and lose the unsaved edits to {}?",
                e.label,
                app.preset_label()
            ),
        ),
    };
    let mut lines: Vec<Line> = wrap(&question, inner_w)
        .into_iter()
        .map(Line::raw)
        .collect();
    lines.push(Line::raw(""));
    let keys = if matches!(c, Confirm::Quit) {
        // what each answer does with the edits (a second Ctrl-C keeps
        // them, as an interrupt from outside does)
        vec![
            Span::styled("s", theme.key()),
            Span::raw(" save, then quit   "),
            Span::styled("d", theme.key()),
            Span::raw(" discard and quit   "),
            Span::styled("Esc", theme.key()),
            Span::raw(" stay"),
        ]
    } else {
        vec![
            Span::styled("y", theme.key()),
            Span::raw(" yes   "),
            Span::styled("n", theme.key()),
            Span::raw(" / "),
            Span::styled("Esc", theme.key()),
            Span::raw(" no"),
        ]
    };
    lines.push(Line::from(keys));
    if matches!(c, Confirm::Quit) {
        lines.push(Line::from(vec![
            Span::styled("Ctrl-C", theme.key()),
            Span::raw(" quit, the edits kept: the next start offers them (R)"),
        ]));
    }
    dialog(fit(title, inner_w), lines, area, theme, buf);
}

/// The file the preset loaded came from, if it came from one.
fn app_origin_file(app: &App) -> Option<&std::path::PathBuf> {
    match &app.doc.origin {
        crate::presets::Origin::File(p) => Some(p),
        crate::presets::Origin::Embedded(_) => None,
    }
}
