//! Why a parameter value or a preset text was refused.

/// Text the user gave, as an error message shows it: on one line (control
/// characters escaped, `\n` for a newline, `\u{1b}` for ESC) and at most
/// [`SHOWN_MAX`] characters (then `…`).
pub fn shown(text: &str) -> String {
    let mut out = String::new();
    for (i, c) in text.chars().enumerate() {
        if i == SHOWN_MAX {
            out.push('…');
            break;
        }
        if c.is_control() {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
    }
    out
}

/// The most characters of user text an error message echoes.
pub const SHOWN_MAX: usize = 80;

/// Why a parameter value or a preset text was refused. Each message is one line
/// naming what the user can fix.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ParamError {
    /// A value outside its allowed range.
    #[error("{} = {} is out of range: allowed {allowed}", shown(.key), shown(.value))]
    OutOfRange {
        /// The TOML key.
        key: String,
        /// The value as given.
        value: String,
        /// The allowed range, in words.
        allowed: String,
    },
    /// A key that no field has.
    #[error("unknown key `{}`{hint}", shown(.key))]
    UnknownKey {
        /// The key as given.
        key: String,
        /// ", did you mean `…`?" or empty.
        hint: String,
    },
    /// A value of the wrong kind (a float for an integer, a word for a number…).
    #[error("{} = {}: expected {expected}", shown(.key), shown(.value))]
    WrongType {
        /// The TOML key.
        key: String,
        /// The value as given.
        value: String,
        /// What the field takes.
        expected: String,
    },
    /// Malformed TOML, with its position.
    #[error("TOML syntax error at line {line}, column {column}: {message}")]
    Syntax {
        /// 1-based line.
        line: usize,
        /// 1-based column.
        column: usize,
        /// The parser's message (one line).
        message: String,
    },
    /// Values that are each in range but do not work together.
    #[error("{0}")]
    Combination(String),
    /// A run whose estimated cost is above the budget (see
    /// [`crate::params::cost`]): the cost and the setting to change.
    #[error("{0}")]
    TooCostly(String),
    /// A `--set` argument without `=`.
    #[error("`{}`: expected key=value, e.g. surface.alpha_deg=100", shown(.0))]
    NotAssignment(String),
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn echoed_text_is_one_line_escaped_and_capped() {
        assert_eq!(shown("a\nb"), "a\\nb");
        assert_eq!(shown("k\u{1b}[31m"), "k\\u{1b}[31m");
        let long = "x".repeat(1000);
        let s = shown(&long);
        assert_eq!(s.chars().count(), SHOWN_MAX + 1);
        assert!(s.ends_with('…'));
        let e = ParamError::UnknownKey {
            key: "bad\nkey".to_string(),
            hint: String::new(),
        };
        assert_eq!(e.to_string().lines().count(), 1);
    }
}
