//! Why a parameter value or a preset text was refused.

/// Why a parameter value or a preset text was refused. Each message is one line
/// naming what the user can fix.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ParamError {
    /// A value outside its allowed range.
    #[error("{key} = {value} is out of range: allowed {allowed}")]
    OutOfRange {
        /// The TOML key.
        key: String,
        /// The value as given.
        value: String,
        /// The allowed range, in words.
        allowed: String,
    },
    /// A key that no field has.
    #[error("unknown key `{key}`{hint}")]
    UnknownKey {
        /// The key as given.
        key: String,
        /// ", did you mean `…`?" or empty.
        hint: String,
    },
    /// A value of the wrong kind (a float for an integer, a word for a number…).
    #[error("{key} = {value}: expected {expected}")]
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
    /// A `--set` argument without `=`.
    #[error("`{0}`: expected key=value, e.g. surface.alpha_deg=100")]
    NotAssignment(String),
}
