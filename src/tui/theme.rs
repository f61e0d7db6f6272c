//! Styles of the workbench: the 16 ANSI colours only (they work over a plain
//! SSH session), or no colour at all when `NO_COLOR` is set, in which case
//! emphasis is carried by modifiers (bold, reversed, underlined) and the
//! chart series are told apart by their markers.
//!
//! No text is drawn in palette colour 8 (`DarkGray`, "bright black"): it is
//! the background itself on Solarized dark and faint on a projector. The
//! secondary text (units, hints, borders) is colour 7 (`Gray`) on a dark
//! background and the terminal's own foreground on a light one.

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

    /// The theme of the other background (dark ↔ light), what a key that
    /// switches the theme at run time shows; without colours, itself
    /// (`NO_COLOR` is not overridden by a key).
    pub fn other(&self) -> Theme {
        Theme {
            color: self.color,
            light: self.color && !self.light,
        }
    }

    /// The colour mode this theme is of (`Theme::new(t.mode()) == t`).
    pub fn mode(&self) -> ColorMode {
        match (self.color, self.light) {
            (false, _) => ColorMode::None,
            (true, false) => ColorMode::Ansi16,
            (true, true) => ColorMode::Light,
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

    /// Secondary text (units, hints, unfocused borders): grey (colour 7)
    /// on a dark background, the terminal's own foreground on a light one
    /// (grey washes out on white); never colour 8, which vanishes on
    /// Solarized dark and when projected.
    pub fn dim(&self) -> Style {
        if self.color && !self.light {
            Style::new().fg(Color::Gray)
        } else {
            Style::new()
        }
    }

    /// The colour of [`Theme::dim`] for canvas shapes (the arm dimmed
    /// under the forward check's paths).
    pub fn dim_color(&self) -> Color {
        self.dim().fg.unwrap_or(Color::Reset)
    }

    /// The colour of the tip's path in the arm drawing: green, apart from
    /// the links, the tip, the surface and the force.
    pub fn path_color(&self) -> Color {
        self.color(Color::Green)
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

    /// w_mid (light cyan on a dark background: light blue, colour 12, is
    /// faint on black).
    pub fn w_mid(&self) -> Style {
        self.fg(self.pick(Color::LightCyan, Color::Blue))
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
        self.fg(self.pick(Color::Magenta, Color::Black))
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

/// The colour mode a key that switches the theme at run time goes to from
/// `mode`: dark ↔ light; no colours stays so (`NO_COLOR`).
pub fn toggled(mode: ColorMode) -> ColorMode {
    Theme::new(mode).other().mode()
}

/// What the terminal can show, chosen from `TERM` and the locale
/// (`LC_ALL`, `LC_CTYPE`, `LANG`): UTF-8 (Braille, box drawing, `•`, `τ`)
/// or ASCII only, and how many colours (0, 8 or 16). The screen is drawn
/// for a full terminal, then brought down to these by
/// [`crate::tui::view::downgrade`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Capabilities {
    /// UTF-8 text: Braille plots, box-drawing borders, Greek letters.
    pub unicode: bool,
    /// Colours the terminal shows: 0 (none), 8 or 16.
    pub colors: u8,
}

impl Default for Capabilities {
    fn default() -> Self {
        Capabilities::FULL
    }
}

/// The capabilities [`Capabilities::install`] set for this process
/// (unicode bit 8, colours in the low bits; 0: not set, FULL).
static INSTALLED: std::sync::atomic::AtomicU16 = std::sync::atomic::AtomicU16::new(0);

impl Capabilities {
    /// A UTF-8 terminal with the 16 ANSI colours (xterm, tmux, most
    /// terminal emulators): what the screens are drawn for.
    pub const FULL: Capabilities = Capabilities {
        unicode: true,
        colors: 16,
    };

    /// The capabilities told by the environment, `var` reading a variable
    /// (`|k| std::env::var(k).ok()`): no `TERM`, or `dumb`, or a DEC
    /// terminal (`vt100`, `vt102`, `vt220`): ASCII and no colour; `linux`
    /// (the console: no Braille glyphs), ASCII and 8 colours; else UTF-8
    /// unless a locale is set that is not UTF-8, and 16 colours (8 for a `TERM` that is none of
    /// the usual emulators).
    pub fn from_env(var: impl Fn(&str) -> Option<String>) -> Capabilities {
        let term = var("TERM").unwrap_or_default().to_ascii_lowercase();
        let locale = ["LC_ALL", "LC_CTYPE", "LANG"]
            .iter()
            .filter_map(|k| var(k).filter(|v| !v.is_empty()))
            .next()
            .unwrap_or_default()
            .to_ascii_lowercase();
        // no locale at all (a bare container, an SSH session that sends
        // none) says nothing of the terminal: UTF-8, as nearly all are
        let utf8 = locale.is_empty() || locale.contains("utf-8") || locale.contains("utf8");
        let bare = term.is_empty()
            || term == "dumb"
            || ["vt100", "vt102", "vt220", "vt52"].contains(&term.as_str());
        if bare {
            return Capabilities {
                unicode: false,
                colors: 0,
            };
        }
        if term == "linux" {
            return Capabilities {
                unicode: false,
                colors: 8,
            };
        }
        let known = [
            "xterm",
            "screen",
            "tmux",
            "rxvt",
            "alacritty",
            "kitty",
            "foot",
            "wezterm",
            "konsole",
            "gnome",
            "vte",
            "st",
            "putty",
            "iterm",
            "contour",
        ]
        .iter()
        .any(|k| term.starts_with(k))
            || var("COLORTERM").is_some_and(|v| !v.is_empty());
        Capabilities {
            unicode: utf8,
            colors: if known { 16 } else { 8 },
        }
    }

    /// Set these as the process's capabilities: every later draw of the
    /// screen ([`crate::tui::view::render`]) is brought down to them.
    pub fn install(self) {
        let bits = 0x100 * u16::from(self.unicode) + u16::from(self.colors) + 0x1000;
        INSTALLED.store(bits, std::sync::atomic::Ordering::Relaxed);
    }

    /// The capabilities installed, [`Capabilities::FULL`] where none were.
    pub fn current() -> Capabilities {
        let bits = INSTALLED.load(std::sync::atomic::Ordering::Relaxed);
        if bits == 0 {
            return Capabilities::FULL;
        }
        Capabilities {
            unicode: bits & 0x100 != 0,
            colors: (bits & 0xff) as u8,
        }
    }

    /// True when the screens are drawn as they are, unchanged.
    pub fn is_full(&self) -> bool {
        self.unicode && self.colors >= 16
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every style the theme hands out, for a text-colour check.
    fn all_styles(t: &Theme) -> Vec<Style> {
        let mut v = vec![
            t.text(),
            t.dim(),
            t.border(true),
            t.border(false),
            t.title(true),
            t.title(false),
            t.selected(true),
            t.selected(false),
            t.assumed(),
            t.input(),
            t.error(),
            t.warn(),
            t.ok(),
            t.info(),
            t.key(),
            t.band(),
            t.beyond_motion(),
            t.cursor(),
            Style::new().fg(t.dim_color()),
            Style::new().fg(t.path_color()),
        ];
        for k in ["force_n", "tau1_rigid", "tau1_flex", "w_max", "w_mid", "x"] {
            v.push(t.series(k));
        }
        v.push(t.exact());
        v.extend((0..4).map(|k| t.case(k)));
        v
    }

    #[test]
    fn no_style_uses_colour_8_on_either_theme() {
        for mode in [ColorMode::Ansi16, ColorMode::Light, ColorMode::None] {
            let t = Theme::new(mode);
            for s in all_styles(&t) {
                for c in [s.fg, s.bg].into_iter().flatten() {
                    assert!(
                        !matches!(c, Color::DarkGray | Color::Indexed(8)),
                        "{mode:?}: {s:?}"
                    );
                }
            }
        }
    }

    #[test]
    fn capabilities_from_term_and_locale() {
        let env = |term: Option<&'static str>, lang: Option<&'static str>| {
            move |k: &str| match k {
                "TERM" => term.map(str::to_string),
                "LANG" => lang.map(str::to_string),
                _ => None,
            }
        };
        let utf8 = Some("en_US.UTF-8");
        assert_eq!(
            Capabilities::from_env(env(Some("xterm-256color"), utf8)),
            Capabilities::FULL
        );
        assert_eq!(
            Capabilities::from_env(env(Some("tmux-256color"), utf8)),
            Capabilities::FULL
        );
        let bare = Capabilities {
            unicode: false,
            colors: 0,
        };
        assert_eq!(Capabilities::from_env(env(Some("vt100"), utf8)), bare);
        assert_eq!(Capabilities::from_env(env(None, utf8)), bare);
        assert_eq!(Capabilities::from_env(env(Some("dumb"), None)), bare);
        let xterm_c = Capabilities::from_env(env(Some("xterm"), Some("C")));
        assert_eq!((xterm_c.unicode, xterm_c.colors), (false, 16));
        assert_eq!(Capabilities::from_env(env(Some("linux"), utf8)).colors, 8);
        assert_eq!(Capabilities::current(), Capabilities::FULL);
    }

    #[test]
    fn other_switches_dark_and_light_and_keeps_no_colour() {
        assert_eq!(toggled(ColorMode::Ansi16), ColorMode::Light);
        assert_eq!(toggled(ColorMode::Light), ColorMode::Ansi16);
        assert_eq!(toggled(ColorMode::None), ColorMode::None);
        for mode in [ColorMode::Ansi16, ColorMode::Light, ColorMode::None] {
            assert_eq!(Theme::new(mode).mode(), mode);
            assert_eq!(Theme::new(mode).other().other(), Theme::new(mode));
        }
    }
}
