//! One editable parameter and what it accepts: [`Field`] with its [`Kind`]
//! and range, the [`Value`]s it passes around, and how a field checks, parses
//! and steps a value.

use super::{ParamError, Params};
use crate::format::real as fmt_real;
use std::fmt;

/// One end of a real range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Bound {
    /// No limit (but the value must be finite).
    None,
    /// Inclusive limit.
    Closed(f64),
    /// Exclusive limit.
    Open(f64),
}

/// What kind of value a field takes, with its range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Kind {
    /// A finite real number between two bounds.
    Real {
        /// Lower bound.
        lo: Bound,
        /// Upper bound.
        hi: Bound,
    },
    /// Like `Real`, or absent (`auto`: derived from other fields).
    OptionalReal {
        /// Lower bound.
        lo: Bound,
        /// Upper bound.
        hi: Bound,
    },
    /// A TOML integer in `min..=max`.
    Int {
        /// Smallest allowed.
        min: i64,
        /// Largest allowed.
        max: i64,
    },
    /// `true` or `false`.
    Bool,
    /// One of a fixed list of words.
    Choice(&'static [&'static str]),
    /// Free text (preset name and description).
    Text,
}

/// A field's value, as the table passes it around.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// A real number.
    Real(f64),
    /// An integer.
    Int(i64),
    /// A boolean.
    Bool(bool),
    /// One of a `Choice` field's words, or a `Text` field's text.
    Text(String),
    /// An `OptionalReal` left to be derived.
    Auto,
}

impl fmt::Display for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Value::Real(x) => write!(f, "{}", fmt_real(*x)),
            Value::Int(i) => write!(f, "{i}"),
            Value::Bool(b) => write!(f, "{b}"),
            Value::Text(s) => write!(f, "{s}"),
            Value::Auto => write!(f, "auto"),
        }
    }
}

/// The UI panel a field belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Panel {
    /// Preset name and description (not shown as a panel).
    Meta,
    /// Link properties.
    Link,
    /// Trajectory profiles and time grid.
    Trajectory,
    /// Surface position, inclination and contact law.
    Surface,
    /// Flexible model settings.
    Flexible,
}

/// One editable parameter: its TOML key, how it is shown and what it accepts.
pub struct Field {
    /// Dotted TOML key, e.g. `surface.alpha_deg`.
    pub key: &'static str,
    /// Short human label.
    pub label: &'static str,
    /// Unit shown beside the value ("" for none).
    pub unit: &'static str,
    /// Kind and range.
    pub kind: Kind,
    /// Increment of one arrow-key step (reals and integers).
    pub step: f64,
    /// True for values the paper does not give (shown as assumptions).
    pub assumed: bool,
    /// Panel in the workbench.
    pub panel: Panel,
    /// One-line explanation.
    pub help: &'static str,
    /// Reads the field's value from `Params`.
    pub(super) get: fn(&Params) -> Value,
    /// Stores a checked value into `Params`.
    pub(super) put: fn(&mut Params, Value),
    /// For an `OptionalReal`: the value in use when it is `auto`.
    pub(super) auto: Option<fn(&Params) -> f64>,
    /// For a field that another setting can make unused: when, and what is
    /// used instead.
    pub(super) unused: Option<Unused>,
}

/// When a field has no effect on a run, and what is used in its place
/// (`flex.method` with `flex.hub = root`). The value is kept, and used again
/// once the other setting changes back.
#[derive(Debug, Clone, Copy)]
pub struct Unused {
    /// True when the field has no effect on a run of these parameters.
    pub(super) when: fn(&Params) -> bool,
    /// Why, in words, e.g. `not used with flex.hub = root: ...`.
    pub reason: &'static str,
    /// What a panel shows in place of the value, e.g. `§13 (root)`.
    pub shown: &'static str,
}

impl fmt::Debug for Field {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Field").field("key", &self.key).finish()
    }
}

fn bound_ok(x: f64, lo: Bound, hi: Bound) -> bool {
    let lo_ok = match lo {
        Bound::None => true,
        Bound::Closed(l) => x >= l,
        Bound::Open(l) => x > l,
    };
    let hi_ok = match hi {
        Bound::None => true,
        Bound::Closed(h) => x <= h,
        Bound::Open(h) => x < h,
    };
    x.is_finite() && lo_ok && hi_ok
}

impl Field {
    /// The short name of the key (its last segment), e.g. `alpha_deg`.
    pub fn short(&self) -> &'static str {
        self.key.rsplit('.').next().unwrap_or(self.key)
    }

    /// The current value of this field in `p`.
    pub fn get(&self, p: &Params) -> Value {
        (self.get)(p)
    }

    /// Why this field has no effect on a run of `p`, if another setting
    /// makes it unused there.
    pub fn unused(&self, p: &Params) -> Option<&Unused> {
        self.unused_rule().filter(|u| (u.when)(p))
    }

    /// The setting that can make this field unused, if any (for the list
    /// of keys).
    pub fn unused_rule(&self) -> Option<&Unused> {
        self.unused.as_ref()
    }

    /// The allowed values, in words, e.g. `0 < alpha_deg < 180 deg`.
    pub fn allowed(&self) -> String {
        let unit = if self.unit.is_empty() {
            String::new()
        } else {
            format!(" {}", self.unit)
        };
        let name = self.short();
        match self.kind {
            Kind::Real { lo, hi } => real_range(name, lo, hi, &unit),
            Kind::OptionalReal { lo, hi } => {
                format!("{} or auto", real_range(name, lo, hi, &unit))
            }
            Kind::Int { min, max } => format!("an integer from {min} to {max}"),
            Kind::Bool => "true or false".to_string(),
            Kind::Choice(options) => format!("one of {}", options.join(", ")),
            Kind::Text => "any text".to_string(),
        }
    }

    /// Check a candidate value against the kind and range.
    pub fn check(&self, v: &Value) -> Result<(), ParamError> {
        let out_of_range = || ParamError::OutOfRange {
            key: self.key.to_string(),
            value: v.to_string(),
            allowed: self.allowed(),
        };
        let wrong = || ParamError::WrongType {
            key: self.key.to_string(),
            value: v.to_string(),
            expected: self.allowed(),
        };
        match (self.kind, v) {
            (Kind::Real { lo, hi }, Value::Real(x))
            | (Kind::OptionalReal { lo, hi }, Value::Real(x)) => {
                if bound_ok(*x, lo, hi) {
                    Ok(())
                } else {
                    Err(out_of_range())
                }
            }
            (Kind::OptionalReal { .. }, Value::Auto) => Ok(()),
            (Kind::Int { min, max }, Value::Int(i)) => {
                if (min..=max).contains(i) {
                    Ok(())
                } else {
                    Err(out_of_range())
                }
            }
            (Kind::Bool, Value::Bool(_)) => Ok(()),
            (Kind::Choice(options), Value::Text(s)) => {
                if options.contains(&s.as_str()) {
                    Ok(())
                } else {
                    Err(wrong())
                }
            }
            // a title printed to a terminal must not carry escape sequences
            (Kind::Text, Value::Text(t)) if t.chars().any(char::is_control) => {
                Err(ParamError::WrongType {
                    key: self.key.to_string(),
                    value: format!("{t:?}"),
                    expected: "text without control characters".to_string(),
                })
            }
            (Kind::Text, Value::Text(_)) => Ok(()),
            _ => Err(wrong()),
        }
    }

    /// Parse typed text (CLI `--set`, TUI entry) into a value of this field,
    /// range-checked.
    pub fn parse(&self, input: &str) -> Result<Value, ParamError> {
        let s = input.trim();
        let wrong = || ParamError::WrongType {
            key: self.key.to_string(),
            value: if s.is_empty() {
                "(empty)".to_string()
            } else {
                s.to_string()
            },
            expected: self.allowed(),
        };
        let v = match self.kind {
            Kind::Real { .. } => Value::Real(parse_real(s).ok_or_else(wrong)?),
            Kind::OptionalReal { .. } => {
                if s.eq_ignore_ascii_case("auto") || s.is_empty() {
                    Value::Auto
                } else {
                    Value::Real(parse_real(s).ok_or_else(wrong)?)
                }
            }
            Kind::Int { .. } => Value::Int(s.parse::<i64>().map_err(|_| wrong())?),
            Kind::Bool => match s.to_ascii_lowercase().as_str() {
                "true" | "on" | "yes" | "1" => Value::Bool(true),
                "false" | "off" | "no" | "0" => Value::Bool(false),
                _ => return Err(wrong()),
            },
            Kind::Choice(options) => {
                let lower = s.to_ascii_lowercase();
                match options.iter().find(|o| **o == lower) {
                    Some(o) => word(o),
                    None => return Err(wrong()),
                }
            }
            Kind::Text => Value::Text(input.to_string()),
        };
        self.check(&v).map_err(|e| as_given(e, s))?;
        Ok(v)
    }

    /// The value `steps` steps from the current one, kept in range: a step
    /// past a closed limit stops at it; one past an open limit keeps the
    /// last value inside; a step below an optional field's lower limit goes
    /// back to `auto`. The flag is true when the range cut the step short.
    pub fn step_within(&self, p: &Params, steps: i32) -> (Value, bool) {
        self.step_within_auto(p, steps, None)
    }

    /// As [`Field::step_within`], a step from `auto` starting at `auto`
    /// when given (in the field's unit) in place of the field's own rule:
    /// for the value `auto` stands for where only the engine computes it
    /// (`flex.preactuation_s`: the workbench asks the engine, which params
    /// does not call). Without either, a step from `auto` starts at 0.
    pub fn step_within_auto(&self, p: &Params, steps: i32, auto: Option<f64>) -> (Value, bool) {
        let current = self.get(p);
        let real = |lo: Bound, hi: Bound, x: f64, to: f64, optional: bool| -> (Value, bool) {
            if bound_ok(to, lo, hi) {
                return (Value::Real(to), false);
            }
            let limit = if to < x { lo } else { hi };
            match limit {
                _ if optional && to < x => (Value::Auto, true),
                Bound::Closed(b) => (Value::Real(b), true),
                _ => (Value::Real(x), true),
            }
        };
        match (self.kind, current) {
            (Kind::Real { lo, hi }, Value::Real(x)) => real(
                lo,
                hi,
                x,
                round_sig(x + f64::from(steps) * self.step),
                false,
            ),
            (Kind::OptionalReal { lo, hi }, Value::Real(x)) => {
                real(lo, hi, x, round_sig(x + f64::from(steps) * self.step), true)
            }
            (Kind::OptionalReal { lo, hi }, Value::Auto) => {
                let base = auto.or_else(|| self.auto.map(|f| f(p))).unwrap_or(0.0);
                let to = round_sig(base + f64::from(steps) * self.step);
                match real(lo, hi, base, to, false) {
                    (Value::Real(v), cut) if v != base || !cut => (Value::Real(v), cut),
                    _ => (Value::Auto, true),
                }
            }
            (Kind::Int { min, max }, Value::Int(i)) => {
                let to = i.saturating_add(i64::from(steps) * self.step as i64);
                (Value::Int(to.clamp(min, max)), !(min..=max).contains(&to))
            }
            (_, Value::Bool(b)) => (Value::Bool(if steps % 2 == 0 { b } else { !b }), false),
            (Kind::Choice(options), Value::Text(s)) => {
                let n = options.len() as i64;
                let i = options.iter().position(|o| *o == s).unwrap_or(0) as i64;
                let j = (i + i64::from(steps)).rem_euclid(n) as usize;
                (word(options[j]), false)
            }
            (_, v) => (v, false),
        }
    }
}

/// A choice or text value holding `w`.
pub(super) fn word(w: &str) -> Value {
    Value::Text(w.to_string())
}

/// Report an out-of-range value as the user wrote it (`-1`, not `-1.0`).
pub(super) fn as_given(e: ParamError, given: &str) -> ParamError {
    match e {
        ParamError::OutOfRange { key, allowed, .. } => ParamError::OutOfRange {
            key,
            value: given.to_string(),
            allowed,
        },
        ParamError::WrongType { key, expected, .. } => ParamError::WrongType {
            key,
            value: given.to_string(),
            expected,
        },
        other => other,
    }
}

fn real_range(name: &str, lo: Bound, hi: Bound, unit: &str) -> String {
    match (lo, hi) {
        (Bound::None, Bound::None) => format!("any finite number{unit}"),
        (lo, Bound::None) => format!("{name} {}{unit}", lo_text(lo)),
        (Bound::None, hi) => format!("{name} {}{unit}", hi_text(hi)),
        (lo, hi) => {
            let (lo_op, lo_v) = match lo {
                Bound::Closed(v) => ("<=", v),
                Bound::Open(v) => ("<", v),
                Bound::None => ("<", f64::NEG_INFINITY),
            };
            let (hi_op, hi_v) = match hi {
                Bound::Closed(v) => ("<=", v),
                Bound::Open(v) => ("<", v),
                Bound::None => ("<", f64::INFINITY),
            };
            format!(
                "{} {lo_op} {name} {hi_op} {}{unit}",
                limit_text(lo_v),
                limit_text(hi_v)
            )
        }
    }
}
fn lo_text(b: Bound) -> String {
    match b {
        Bound::Closed(v) => format!(">= {}", limit_text(v)),
        Bound::Open(v) => format!("> {}", limit_text(v)),
        Bound::None => String::new(),
    }
}
fn hi_text(b: Bound) -> String {
    match b {
        Bound::Closed(v) => format!("<= {}", limit_text(v)),
        Bound::Open(v) => format!("< {}", limit_text(v)),
        Bound::None => String::new(),
    }
}

/// A range's limit as people read it: `0.65`, `100`, `1e-4`, `1e10`.
fn limit_text(v: f64) -> String {
    crate::format::shortest(v)
}

fn parse_real(s: &str) -> Option<f64> {
    let x: f64 = s.parse().ok()?;
    x.is_finite().then_some(x)
}

/// Round away binary noise from repeated steps (12 significant digits).
fn round_sig(x: f64) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    let digits = 12 - (x.abs().log10().floor() as i32) - 1;
    if !(0..=300).contains(&digits) {
        return x;
    }
    let scale = 10f64.powi(digits);
    let r = (x * scale).round() / scale;
    if r.is_finite() {
        r
    } else {
        x
    }
}

#[cfg(test)]
mod tests {
    use crate::params::{field, Params, Value};

    #[test]
    fn stepping_cycles_and_rounds() {
        let p = Params::default();
        let f = field("surface.alpha_deg").unwrap();
        assert_eq!(f.step_within(&p, 10).0, Value::Real(100.0));
        let g = field("trajectory.joint1.profile").unwrap();
        assert_eq!(g.step_within(&p, -1).0, Value::Text("septic".into()));
        let r = field("surface.rx").unwrap();
        assert_eq!(r.step_within(&p, 3).0, Value::Real(1.33));
    }

    #[test]
    fn the_method_is_unused_with_the_hub_on_the_root_slope_the_inverse_with_the_chord() {
        let mut p = Params::default();
        let method = field("flex.method").unwrap();
        let inverse = field("flex.inverse").unwrap();
        assert!(method.unused(&p).is_none());
        let u = inverse.unused(&p).expect("unused with the chord model");
        assert_eq!(u.shown, "one-pass (chord)");
        p.flex.hub = crate::params::HubModel::Root;
        let u = method.unused(&p).expect("unused with the root model");
        assert_eq!(u.shown, "§13 (root)");
        assert!(inverse.unused(&p).is_none());
        // the pre-actuation window is the exact inverse's alone
        let pre = field("flex.preactuation_s").unwrap();
        assert!(pre.unused(&p).is_some());
        p.flex.inverse = crate::params::Inverse::Exact;
        assert!(pre.unused(&p).is_none());
        let others = crate::params::FIELDS
            .iter()
            .filter(|f| !["flex.method", "flex.inverse", "flex.preactuation_s"].contains(&f.key));
        for f in others {
            assert!(f.unused_rule().is_none(), "{}", f.key);
        }
    }

    #[test]
    fn a_step_never_leaves_the_range() {
        let mut p = Params::default();
        // alpha_deg > 0 (open): a step below keeps the last value inside
        let alpha = super::super::field("surface.alpha_deg").expect("field");
        p.surface.alpha_deg = alpha.step * 0.48;
        let (v, cut) = alpha.step_within(&p, -1);
        assert_eq!((v, cut), (Value::Real(alpha.step * 0.48), true));
        // rho1 >= 1e-3 (closed): a step below stops at the limit
        let rho1 = super::super::field("arm.rho1").expect("field");
        p.arm.rho1 = 0.0048;
        assert_eq!(rho1.step_within(&p, -1), (Value::Real(1e-3), true));
        // gravity >= 0 (closed): a step below stops at 0
        let g = super::super::field("arm.gravity").expect("field");
        p.arm.gravity = g.step / 2.0;
        assert_eq!(g.step_within(&p, -1), (Value::Real(0.0), true));
        // ih2 (optional): stepped below 0 it goes back to auto, and from
        // auto a step up is the auto value plus one step
        let ih2 = super::super::field("arm.ih2").expect("field");
        p.arm.ih2 = Some(0.0);
        assert_eq!(ih2.step_within(&p, -1), (Value::Auto, true));
        p.arm.ih2 = None;
        assert!(matches!(ih2.step_within(&p, 1), (Value::Real(x), false) if x > 0.0));
        // modes in 1..=MAX_MODES: clamped
        let max = super::super::MAX_MODES;
        p.flex.modes = max - 1;
        let n = super::super::field("flex.modes").expect("field");
        assert_eq!(n.step_within(&p, 10), (Value::Int(max as i64), true));
        p.flex.modes = max;
        assert_eq!(n.step_within(&p, 1), (Value::Int(max as i64), true));
    }
}
