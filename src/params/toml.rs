//! Presets as TOML text: reading ([`Params::from_toml_str`]) with positions
//! for syntax errors and suggestions for unknown keys, writing
//! ([`Params::to_toml_string`]) with the assumed values marked, and the
//! conversion of one TOML value into a field's [`Value`].

use super::field::as_given;
use super::lookup::suggestion;
use super::{field, lookup, Field, Kind, ParamError, Params, Value, FIELDS, SECTIONS};
use crate::format::real as fmt_real;

impl Params {
    /// Parse a preset: missing keys take the defaults, unknown keys and values
    /// out of range are errors, syntax errors carry line and column.
    pub fn from_toml_str(text: &str) -> Result<Params, ParamError> {
        let table: ::toml::Table = ::toml::from_str(text).map_err(|e| syntax_error(text, &e))?;
        let mut p = Params {
            name: String::new(),
            description: String::new(),
            ..Params::default()
        };
        apply_table(&mut p, "", &table)?;
        p.check_combination()?;
        Ok(p)
    }

    /// The preset TOML of these parameters: every key, grouped by table, with
    /// the assumed values marked. `from_toml_str` reads it back exactly.
    /// Reals are written in their shortest exact form ([`fmt_real`]); the
    /// comments of the assumed values start in one column, at least one space
    /// after the longest `key = value` they follow (column 29 for the usual
    /// values).
    pub fn to_toml_string(&self) -> String {
        // (text, comment): a comment follows the text, aligned
        let mut lines: Vec<(String, Option<String>)> = Vec::new();
        for section in SECTIONS {
            if !section.is_empty() {
                lines.push((String::new(), None));
                lines.push((format!("[{section}]"), None));
            }
            for f in FIELDS {
                let (sec, name) = match f.key.rsplit_once('.') {
                    Some((s, n)) => (s, n),
                    None => ("", f.key),
                };
                if sec != section {
                    continue;
                }
                let value = f.get(self);
                let rendered = match &value {
                    Value::Auto => {
                        lines.push((format!("# {name} = auto: {}", f.help), None));
                        continue;
                    }
                    Value::Real(x) => fmt_real(*x),
                    Value::Int(i) => i.to_string(),
                    Value::Bool(b) => b.to_string(),
                    Value::Text(s) => ::toml::Value::String(s.clone()).to_string(),
                };
                let line = format!("{name} = {rendered}");
                let comment = f.assumed.then(|| format!("# assumed: {}", f.help));
                lines.push((line, comment));
            }
        }
        let column = lines
            .iter()
            .filter(|(_, c)| c.is_some())
            .map(|(l, _)| l.chars().count() + 1)
            .fold(COMMENT_COLUMN, usize::max);
        let mut out = String::new();
        for (line, comment) in lines {
            match comment {
                Some(c) => out.push_str(&format!("{line:<column$}{c}\n")),
                None => {
                    out.push_str(&line);
                    out.push('\n');
                }
            }
        }
        out
    }
}

/// The column (0-based) where the comments of a written preset start, unless
/// a longer line pushes them further.
const COMMENT_COLUMN: usize = 28;

fn apply_table(p: &mut Params, prefix: &str, table: &::toml::Table) -> Result<(), ParamError> {
    for (k, v) in table {
        let key = if prefix.is_empty() {
            k.clone()
        } else {
            format!("{prefix}.{k}")
        };
        match v {
            ::toml::Value::Table(sub) if field(&key).is_none() => {
                let known_section = FIELDS.iter().any(|f| f.key.starts_with(&format!("{key}.")));
                if !known_section {
                    return Err(ParamError::UnknownKey {
                        hint: suggestion(&key),
                        key,
                    });
                }
                apply_table(p, &key, sub)?;
            }
            _ if field(&key).is_none() && SECTIONS.contains(&key.as_str()) => {
                return Err(ParamError::WrongType {
                    value: v.to_string(),
                    expected: format!("a table: write [{key}] and its keys below it"),
                    key,
                });
            }
            _ => {
                let f = lookup(&key)?;
                let value = f.value_from_toml(v)?;
                (f.put)(p, value);
            }
        }
    }
    Ok(())
}

fn syntax_error(text: &str, e: &::toml::de::Error) -> ParamError {
    let (line, column) = match e.span() {
        Some(span) => line_col(text, span.start),
        None => (1, 1),
    };
    let message = e
        .message()
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .collect::<Vec<_>>()
        .join("; ");
    ParamError::Syntax {
        line,
        column,
        message,
    }
}

fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..offset.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, column)
}

impl Field {
    /// Convert a TOML value into a value of this field, range-checked.
    fn value_from_toml(&self, t: &::toml::Value) -> Result<Value, ParamError> {
        // a float as the crate writes it (TOML's own text of 1e300 has 301
        // digits); nan and inf as TOML writes them
        let shown = match t {
            ::toml::Value::Float(x) if x.is_finite() => fmt_real(*x),
            other => other.to_string(),
        };
        let wrong = |expected: String| ParamError::WrongType {
            key: self.key.to_string(),
            value: shown.clone(),
            expected,
        };
        let v = match (self.kind, t) {
            (Kind::Real { .. } | Kind::OptionalReal { .. }, ::toml::Value::Float(x)) => {
                Value::Real(*x)
            }
            (Kind::Real { .. } | Kind::OptionalReal { .. }, ::toml::Value::Integer(i)) => {
                Value::Real(*i as f64)
            }
            (Kind::OptionalReal { .. }, ::toml::Value::String(s)) if s == "auto" => Value::Auto,
            (Kind::Int { .. }, ::toml::Value::Integer(i)) => Value::Int(*i),
            (Kind::Int { .. }, ::toml::Value::Float(x)) => {
                return Err(wrong(format!(
                    "a TOML integer ({}), e.g. {} not {}",
                    self.allowed(),
                    crate::format::shortest(x.round()),
                    fmt_real(*x)
                )))
            }
            (Kind::Bool, ::toml::Value::Boolean(b)) => Value::Bool(*b),
            (Kind::Choice(_) | Kind::Text, ::toml::Value::String(s)) => Value::Text(s.clone()),
            _ => return Err(wrong(self.allowed())),
        };
        self.check(&v).map_err(|e| as_given(e, &shown))?;
        Ok(v)
    }
}

#[cfg(test)]
mod tests {
    use crate::params::{ParamError, Params};

    #[test]
    fn default_is_valid_and_round_trips() {
        let p = Params::default();
        p.check().unwrap();
        let back = Params::from_toml_str(&p.to_toml_string()).unwrap();
        assert_eq!(p, back);
    }

    #[test]
    fn unknown_key_suggests() {
        let e = Params::from_toml_str("[surface]\nalpha = 3\n").unwrap_err();
        assert!(e.to_string().contains("surface.alpha"), "{e}");
        assert!(
            e.to_string().contains("did you mean `surface.alpha_deg`"),
            "{e}"
        );
    }

    #[test]
    fn syntax_error_has_position() {
        let e = Params::from_toml_str("[arm]\nl1 = = 3\n").unwrap_err();
        match e {
            ParamError::Syntax { line, .. } => assert_eq!(line, 2),
            other => panic!("{other}"),
        }
    }

    #[test]
    fn integers_must_be_integers() {
        let e = Params::from_toml_str("[flex]\nmodes = 3.0\n").unwrap_err();
        assert!(e.to_string().contains("TOML integer"), "{e}");
    }

    /// Values of 17 digits (0.1 + 0.2), tiny and huge ones are written in
    /// their shortest exact form and read back equal; every comment after a
    /// value keeps whitespace before its `#`, and the comments line up.
    #[test]
    fn long_values_keep_their_comments_apart() {
        let mut p = Params::default();
        p.arm.tip_mass = 0.1 + 0.2;
        p.arm.tip_inertia = 1.0 / 3.0 * 1e-3;
        p.flex.damping_ratio = 2.0f64.sqrt() / 7.0;
        p.surface.damping = 1e-300;
        p.surface.stiffness = 1e10 / 3.0;
        p.arm.ih1 = Some(1.0 / 7.0);
        p.check().unwrap();
        let text = p.to_toml_string();
        assert!(text.contains("tip_mass = 0.30000000000000004 "), "{text}");
        assert!(text.contains("damping = 1e-300\n"), "{text}");
        let back = Params::from_toml_str(&text).unwrap();
        assert_eq!(p, back, "{text}");
        let mut columns = Vec::new();
        for line in text.lines().filter(|l| !l.trim_start().starts_with('#')) {
            if let Some(at) = line.find('#') {
                let before = &line[..at];
                assert!(before.ends_with(char::is_whitespace), "{line:?}");
                columns.push(before.chars().count());
            }
        }
        assert!(columns.len() >= 3, "{text}");
        assert!(columns.windows(2).all(|w| w[0] == w[1]), "{text}");
    }

    /// The usual values keep the comment column 28.
    #[test]
    fn default_comments_at_column_28() {
        let text = Params::default().to_toml_string();
        assert!(
            text.contains("\ntip_mass = 0.1              # assumed: "),
            "{text}"
        );
    }
}
