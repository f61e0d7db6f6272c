//! Styles of the workbench: the 16 ANSI colours only (they work over a plain
//! SSH session), or no colour at all when `NO_COLOR` is set, in which case
//! emphasis is carried by modifiers (bold, reversed, underlined) and the
//! chart series are told apart by their markers.

use super::app::ColorMode;
use ratatui::style::{Color, Modifier, Style};

/// The styles for one colour mode.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Theme {
    color: bool,
    /// Colours for a light background.
    light: bool,
}

impl Theme {
    /// The theme of a colour mode.
    pub fn new(mode: ColorMode) -> Theme {
        Theme {
            color: mode != ColorMode::None,
            light: mode == ColorMode::Light,
        }
    }

    /// `dark` on a dark background, `light` on a light one (the bright
    /// colours wash out on white); `Reset` without colours.
    pub fn shade(&self, dark: Color, light: Color) -> Color {
        self.color(self.pick(dark, light))
    }

    fn pick(&self, dark: Color, light: Color) -> Color {
        if self.light {
            light
        } else {
            dark
        }
    }

    /// True when colours are used.
    pub fn has_color(&self) -> bool {
        self.color
    }

    /// A foreground colour, or `Reset` without colours (for canvas shapes).
    pub fn color(&self, c: Color) -> Color {
        if self.color {
            c
        } else {
            Color::Reset
        }
    }

    fn fg(&self, c: Color) -> Style {
        if self.color {
            Style::new().fg(c)
        } else {
            Style::new()
        }
    }

    /// Plain text.
    pub fn text(&self) -> Style {
        Style::new()
    }

    /// Secondary text (units, hints).
    pub fn dim(&self) -> Style {
        if self.color {
            Style::new().fg(Color::DarkGray)
        } else {
            Style::new()
        }
    }

    /// A panel's border: bright when focused.
    pub fn border(&self, focused: bool) -> Style {
        match (focused, self.color) {
            (true, true) => Style::new().fg(self.pick(Color::Cyan, Color::Blue)),
            (true, false) => Style::new().add_modifier(Modifier::BOLD),
            (false, _) => self.dim(),
        }
    }

    /// A panel's title.
    pub fn title(&self, focused: bool) -> Style {
        if focused {
            self.fg(self.pick(Color::Cyan, Color::Blue))
                .add_modifier(Modifier::BOLD)
        } else {
            Style::new().add_modifier(Modifier::BOLD)
        }
    }

    /// The selected field: reversed in the focused panel, bold elsewhere.
    pub fn selected(&self, focused: bool) -> Style {
        if focused {
            Style::new().add_modifier(Modifier::REVERSED)
        } else {
            Style::new().add_modifier(Modifier::BOLD)
        }
    }

    /// A value assumed, not from the paper.
    pub fn assumed(&self) -> Style {
        if self.color {
            Style::new().fg(self.pick(Color::Yellow, Color::Magenta))
        } else {
            Style::new().add_modifier(Modifier::ITALIC)
        }
    }

    /// An entry being typed.
    pub fn input(&self) -> Style {
        Style::new().add_modifier(Modifier::UNDERLINED | Modifier::BOLD)
    }

    /// An error.
    pub fn error(&self) -> Style {
        self.fg(self.pick(Color::LightRed, Color::Red))
            .add_modifier(Modifier::BOLD)
    }

    /// A warning (validity, modified).
    pub fn warn(&self) -> Style {
        self.fg(self.pick(Color::Yellow, Color::Magenta))
            .add_modifier(Modifier::BOLD)
    }

    /// Something fine.
    pub fn ok(&self) -> Style {
        self.fg(Color::Green)
    }

    /// An information message.
    pub fn info(&self) -> Style {
        self.fg(self.pick(Color::Cyan, Color::Blue))
    }

    /// A key name in help and hints.
    pub fn key(&self) -> Style {
        self.fg(self.pick(Color::Cyan, Color::Blue))
            .add_modifier(Modifier::BOLD)
    }

    /// The contact force series.
    pub fn force(&self) -> Style {
        self.fg(self.pick(Color::LightRed, Color::Red))
    }

    /// Rigid torques.
    pub fn rigid(&self) -> Style {
        self.fg(self.pick(Color::Cyan, Color::Blue))
    }

    /// Flexible torques.
    pub fn flex(&self) -> Style {
        self.fg(self.pick(Color::Yellow, Color::Magenta))
    }

    /// The exact inverse's torques (docs/model.md §14).
    pub fn exact(&self) -> Style {
        self.fg(self.pick(Color::LightMagenta, Color::Green))
    }

    /// w_max.
    pub fn w_max(&self) -> Style {
        self.fg(self.pick(Color::LightGreen, Color::Green))
    }

    /// w_mid.
    pub fn w_mid(&self) -> Style {
        self.fg(self.pick(Color::LightBlue, Color::Blue))
    }

    /// The style of output series `key` in a chart.
    pub fn series(&self, key: &str) -> Style {
        match key {
            "force_n" => self.force(),
            "tau1_rigid" | "tau2_rigid" => self.rigid(),
            "tau1_flex" | "tau2_flex" => self.flex(),
            "w_max" => self.w_max(),
            "w_mid" => self.w_mid(),
            _ => self.text(),
        }
    }

    /// The `k`-th of the cases overlaid in a compare view (four colours,
    /// then again); without colours, bold (their markers tell them apart).
    pub fn case(&self, k: usize) -> Style {
        let palette = [
            (Color::LightRed, Color::Red),
            (Color::Cyan, Color::Blue),
            (Color::Yellow, Color::Magenta),
            (Color::LightGreen, Color::Green),
        ];
        let (dark, light) = palette[k % palette.len()];
        if self.color {
            Style::new().fg(self.pick(dark, light))
        } else {
            Style::new().add_modifier(Modifier::BOLD)
        }
    }

    /// The separation band on the time axis.
    pub fn band(&self) -> Style {
        self.fg(self.pick(Color::Magenta, Color::DarkGray))
    }

    /// The stretches before and after the motion on the time axis (the
    /// exact inverse's pre-actuation and settling): dim, like the axis,
    /// told apart by their dashed glyph.
    pub fn beyond_motion(&self) -> Style {
        self.dim()
    }

    /// The time cursor line.
    pub fn cursor(&self) -> Style {
        // the terminal's own foreground: visible on any background
        self.text()
    }
}
