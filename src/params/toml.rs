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
    pub fn to_toml_string(&self) -> String {
        let mut out = String::new();
        for section in SECTIONS {
            if !section.is_empty() {
                out.push_str(&format!("\n[{section}]\n"));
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
                        out.push_str(&format!("# {name} = auto: {}\n", f.help));
                        continue;
                    }
                    Value::Real(x) => fmt_real(*x),
                    Value::Int(i) => i.to_string(),
                    Value::Bool(b) => b.to_string(),
                    Value::Text(s) => ::toml::Value::String(s.clone()).to_string(),
                };
                let line = format!("{name} = {rendered}");
                if f.assumed {
                    out.push_str(&format!("{line:<28}# assumed: {}\n", f.help));
                } else {
                    out.push_str(&line);
                    out.push('\n');
                }
            }
        }
        out
    }
}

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
        let shown = t.to_string();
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
                    x.round(),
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
}
