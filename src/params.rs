//! Parameters of a run (MODEL.md §2, §12): defaults, validation, TOML and the
//! one table of editable fields that the CLI's `--set`, the TOML loader and the
//! TUI panels all use.
//!
//! Every value enters [`Params`] through [`Params::set`], which checks the
//! field's range first: a rejected value leaves `Params` unchanged and the error
//! names the key, the value and the allowed range.

use std::fmt;

/// A joint trajectory profile (MODEL.md §3).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Profile {
    /// `travel · (s − sin(2πs)/(2π))`, the paper's eq. 18.
    Cycloidal,
    /// `travel · (3s² − 2s³)`, the paper's eq. 19.
    Cubic,
    /// `travel · (10s³ − 15s⁴ + 6s⁵)`, beyond the paper.
    Quintic,
}

/// Which gap measures penetration into the surface (MODEL.md §5).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GapKind {
    /// Horizontal distance, the paper's eq. 20.
    Horizontal,
    /// Perpendicular distance, `d_h · sin(alpha)`.
    Normal,
}

/// How the flexible link's deflection is expanded (MODEL.md §7).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// The paper's shifting method (eqs. 15–17, corrected).
    Shifting,
    /// Plain pinned–pinned assumed modes, an independent check.
    AssumedModes,
}

/// The beam's initial state (MODEL.md §7).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    /// At rest in static equilibrium under the loads at t = 0.
    Static,
    /// Straight and at rest.
    Rest,
}

/// Link properties (table `[arm]`). Lengths in m, mass per length in kg/m,
/// `ei2` in N·m², inertias in kg·m², masses in kg, gravity in m/s².
#[derive(Debug, Clone, PartialEq)]
pub struct Arm {
    /// Length of link 1, m.
    pub l1: f64,
    /// Length of link 2, m.
    pub l2: f64,
    /// Mass per length of link 1, kg/m.
    pub rho1: f64,
    /// Mass per length of link 2, kg/m.
    pub rho2: f64,
    /// Bending stiffness of link 2, N·m².
    pub ei2: f64,
    /// Hub inertia as a multiple of each beam's inertia about its own joint.
    pub hub_inertia_ratio: f64,
    /// Explicit hub inertia of joint 1, kg·m² (overrides the ratio).
    pub ih1: Option<f64>,
    /// Explicit hub inertia of joint 2, kg·m² (overrides the ratio).
    pub ih2: Option<f64>,
    /// Tip mass, kg (assumed: not in the paper).
    pub tip_mass: f64,
    /// Tip rotary inertia, kg·m² (assumed: not in the paper).
    pub tip_inertia: f64,
    /// Gravitational acceleration, m/s², along −y.
    pub gravity: f64,
}

/// One joint's rest-to-rest motion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Joint {
    /// Profile shape.
    pub profile: Profile,
    /// Start angle, rad.
    pub start: f64,
    /// Travel (end − start), rad.
    pub travel: f64,
}

/// Time grid and joint profiles (table `[trajectory]`).
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    /// Duration T of the motion, s.
    pub duration: f64,
    /// Number of time samples, both ends included.
    pub samples: usize,
    /// Joint 1 (absolute angle of link 1).
    pub joint1: Joint,
    /// Joint 2 (absolute angle of link 2's chord).
    pub joint2: Joint,
}

/// The compliant surface (table `[surface]`).
#[derive(Debug, Clone, PartialEq)]
pub struct Surface {
    /// Where the surface line crosses the x axis, m.
    pub rx: f64,
    /// Inclination of the line from +x, degrees.
    pub alpha_deg: f64,
    /// Normal stiffness, N/m.
    pub stiffness: f64,
    /// Normal (Kelvin–Voigt) damping, N·s/m.
    pub damping: f64,
    /// Which gap is used.
    pub gap: GapKind,
}

/// The flexible-link model (table `[flex]`).
#[derive(Debug, Clone, PartialEq)]
pub struct Flex {
    /// Include the flexible correction.
    pub enabled: bool,
    /// Expansion method.
    pub method: Method,
    /// Number of modes N.
    pub modes: usize,
    /// Modal damping ratio zeta (assumed: the paper gives no value).
    pub damping_ratio: f64,
    /// Asada passes (MODEL.md §8).
    pub iterations: usize,
    /// Initial state of the beam.
    pub initial: Initial,
}

/// Every parameter of a run. `Params::default()` is the paper's Fig. 3a case.
#[derive(Debug, Clone, PartialEq)]
pub struct Params {
    /// A preset's title.
    pub name: String,
    /// A preset's one-line description.
    pub description: String,
    /// Link properties.
    pub arm: Arm,
    /// Time grid and joint profiles.
    pub trajectory: Trajectory,
    /// The compliant surface.
    pub surface: Surface,
    /// The flexible-link model.
    pub flex: Flex,
}

/// The paper's joint-1 travel, 0.32π rad (eq. 18).
pub const PAPER_TRAVEL1_RAD: f64 = 0.32 * std::f64::consts::PI;

impl Default for Params {
    fn default() -> Self {
        Params {
            name: "Fig. 3a".to_string(),
            description: "Paper case: rx = 1.3 m, alpha = 90 deg".to_string(),
            arm: Arm {
                l1: 0.65,
                l2: 0.65,
                rho1: 0.3248,
                rho2: 0.3248,
                ei2: 1.831,
                hub_inertia_ratio: 10.0,
                ih1: None,
                ih2: None,
                tip_mass: 0.1,
                tip_inertia: 5.0e-4,
                gravity: 9.81,
            },
            trajectory: Trajectory {
                duration: 2.0,
                samples: 2001,
                joint1: Joint {
                    profile: Profile::Cycloidal,
                    start: 0.0,
                    travel: PAPER_TRAVEL1_RAD,
                },
                joint2: Joint {
                    profile: Profile::Cubic,
                    start: 0.0,
                    travel: 1.0,
                },
            },
            surface: Surface {
                rx: 1.3,
                alpha_deg: 90.0,
                stiffness: 1000.0,
                damping: 0.0,
                gap: GapKind::Horizontal,
            },
            flex: Flex {
                enabled: true,
                method: Method::Shifting,
                modes: 3,
                damping_ratio: 0.02,
                iterations: 1,
                initial: Initial::Static,
            },
        }
    }
}

impl Arm {
    /// Beam inertia of link 1 about joint 1, `rho1 l1³/3`, kg·m².
    pub fn ib1(&self) -> f64 {
        self.rho1 * self.l1.powi(3) / 3.0
    }
    /// Beam inertia of link 2 about joint 2, `rho2 l2³/3`, kg·m².
    pub fn ib2(&self) -> f64 {
        self.rho2 * self.l2.powi(3) / 3.0
    }
    /// Hub inertia of joint 1 in use, kg·m²: `ih1` if given, else ratio × ib1.
    pub fn ih1_used(&self) -> f64 {
        self.ih1.unwrap_or(self.hub_inertia_ratio * self.ib1())
    }
    /// Hub inertia of joint 2 in use, kg·m²: `ih2` if given, else ratio × ib2.
    pub fn ih2_used(&self) -> f64 {
        self.ih2.unwrap_or(self.hub_inertia_ratio * self.ib2())
    }
}

// ---------------------------------------------------------------------------
// Errors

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

// ---------------------------------------------------------------------------
// The field table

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
    get: fn(&Params) -> Value,
    put: fn(&mut Params, Value),
    /// For an `OptionalReal`: the value in use when it is `auto`.
    auto: Option<fn(&Params) -> f64>,
}

impl fmt::Debug for Field {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Field").field("key", &self.key).finish()
    }
}

const POS: Kind = Kind::Real {
    lo: Bound::Open(0.0),
    hi: Bound::None,
};
const NONNEG: Kind = Kind::Real {
    lo: Bound::Closed(0.0),
    hi: Bound::None,
};
const ANY: Kind = Kind::Real {
    lo: Bound::None,
    hi: Bound::None,
};
const PROFILES: &[&str] = &["cycloidal", "cubic", "quintic"];
const GAPS: &[&str] = &["horizontal", "normal"];
const METHODS: &[&str] = &["shifting", "assumed-modes"];
const INITIALS: &[&str] = &["static", "rest"];

fn real(v: Value) -> f64 {
    match v {
        Value::Real(x) => x,
        Value::Int(i) => i as f64,
        _ => 0.0,
    }
}
fn opt_real(v: Value) -> Option<f64> {
    match v {
        Value::Auto => None,
        other => Some(real(other)),
    }
}
fn int(v: Value) -> usize {
    match v {
        Value::Int(i) => usize::try_from(i).unwrap_or(0),
        _ => 0,
    }
}
fn boolean(v: Value) -> bool {
    matches!(v, Value::Bool(true))
}
fn text(v: Value) -> String {
    match v {
        Value::Text(s) => s,
        other => other.to_string(),
    }
}
fn opt(x: Option<f64>) -> Value {
    x.map_or(Value::Auto, Value::Real)
}

fn profile_from(v: Value) -> Profile {
    match text(v).as_str() {
        "cubic" => Profile::Cubic,
        "quintic" => Profile::Quintic,
        _ => Profile::Cycloidal,
    }
}
/// The TOML word for a profile.
pub fn profile_word(p: Profile) -> &'static str {
    match p {
        Profile::Cycloidal => "cycloidal",
        Profile::Cubic => "cubic",
        Profile::Quintic => "quintic",
    }
}
/// The TOML word for a gap kind.
pub fn gap_word(g: GapKind) -> &'static str {
    match g {
        GapKind::Horizontal => "horizontal",
        GapKind::Normal => "normal",
    }
}
/// The TOML word for a method.
pub fn method_word(m: Method) -> &'static str {
    match m {
        Method::Shifting => "shifting",
        Method::AssumedModes => "assumed-modes",
    }
}
/// The TOML word for an initial state.
pub fn initial_word(i: Initial) -> &'static str {
    match i {
        Initial::Static => "static",
        Initial::Rest => "rest",
    }
}
fn word(w: &str) -> Value {
    Value::Text(w.to_string())
}

macro_rules! field {
    ($key:literal, $label:literal, $unit:literal, $kind:expr, $step:expr, $assumed:expr, $panel:ident, $help:literal,
     |$p:ident| $get:expr, |$q:ident, $v:ident| $put:expr, auto = |$a:ident| $auto:expr) => {
        Field {
            auto: Some(|$a: &Params| $auto),
            ..field!(
                $key,
                $label,
                $unit,
                $kind,
                $step,
                $assumed,
                $panel,
                $help,
                |$p| $get,
                |$q, $v| $put
            )
        }
    };
    ($key:literal, $label:literal, $unit:literal, $kind:expr, $step:expr, $assumed:expr, $panel:ident, $help:literal,
     |$p:ident| $get:expr, |$q:ident, $v:ident| $put:expr) => {
        Field {
            auto: None,
            key: $key,
            label: $label,
            unit: $unit,
            kind: $kind,
            step: $step,
            assumed: $assumed,
            panel: Panel::$panel,
            help: $help,
            get: |$p: &Params| $get,
            put: |$q: &mut Params, $v: Value| $put,
        }
    };
}

/// The one table of parameters, in TOML order. Adding a parameter is one entry
/// here plus the physics that uses it.
pub static FIELDS: &[Field] = &[
    field!(
        "name",
        "Name",
        "",
        Kind::Text,
        0.0,
        false,
        Meta,
        "preset title",
        |p| Value::Text(p.name.clone()),
        |p, v| p.name = text(v)
    ),
    field!(
        "description",
        "Description",
        "",
        Kind::Text,
        0.0,
        false,
        Meta,
        "one-line description",
        |p| Value::Text(p.description.clone()),
        |p, v| p.description = text(v)
    ),
    field!(
        "arm.l1",
        "Length l1",
        "m",
        POS,
        0.01,
        false,
        Link,
        "length of the rigid link 1",
        |p| Value::Real(p.arm.l1),
        |p, v| p.arm.l1 = real(v)
    ),
    field!(
        "arm.l2",
        "Length l2",
        "m",
        POS,
        0.01,
        false,
        Link,
        "length of the flexible link 2",
        |p| Value::Real(p.arm.l2),
        |p, v| p.arm.l2 = real(v)
    ),
    field!(
        "arm.rho1",
        "Mass/length rho1",
        "kg/m",
        POS,
        0.01,
        false,
        Link,
        "mass per length of link 1",
        |p| Value::Real(p.arm.rho1),
        |p, v| p.arm.rho1 = real(v)
    ),
    field!(
        "arm.rho2",
        "Mass/length rho2",
        "kg/m",
        POS,
        0.01,
        false,
        Link,
        "mass per length of link 2",
        |p| Value::Real(p.arm.rho2),
        |p, v| p.arm.rho2 = real(v)
    ),
    field!(
        "arm.ei2",
        "Bending EI2",
        "N·m²",
        POS,
        0.1,
        false,
        Link,
        "bending stiffness of link 2",
        |p| Value::Real(p.arm.ei2),
        |p, v| p.arm.ei2 = real(v)
    ),
    field!(
        "arm.hub_inertia_ratio",
        "Hub/beam inertia",
        "",
        NONNEG,
        0.5,
        false,
        Link,
        "hub inertia as a multiple of each beam's inertia about its joint",
        |p| Value::Real(p.arm.hub_inertia_ratio),
        |p, v| p.arm.hub_inertia_ratio = real(v)
    ),
    field!(
        "arm.ih1",
        "Hub inertia ih1",
        "kg·m²",
        Kind::OptionalReal {
            lo: Bound::Closed(0.0),
            hi: Bound::None
        },
        0.005,
        false,
        Link,
        "explicit hub 1 inertia; auto = ratio × rho1 l1³/3",
        |p| opt(p.arm.ih1),
        |p, v| p.arm.ih1 = opt_real(v),
        auto = |p| p.arm.ih1_used()
    ),
    field!(
        "arm.ih2",
        "Hub inertia ih2",
        "kg·m²",
        Kind::OptionalReal {
            lo: Bound::Closed(0.0),
            hi: Bound::None
        },
        0.005,
        false,
        Link,
        "explicit hub 2 inertia; auto = ratio × rho2 l2³/3",
        |p| opt(p.arm.ih2),
        |p, v| p.arm.ih2 = opt_real(v),
        auto = |p| p.arm.ih2_used()
    ),
    field!(
        "arm.tip_mass",
        "Tip mass",
        "kg",
        NONNEG,
        0.01,
        true,
        Link,
        "mass at the tip of link 2 (assumed: not in the paper)",
        |p| Value::Real(p.arm.tip_mass),
        |p, v| p.arm.tip_mass = real(v)
    ),
    field!(
        "arm.tip_inertia",
        "Tip inertia",
        "kg·m²",
        NONNEG,
        1.0e-4,
        true,
        Link,
        "rotary inertia of the tip mass (assumed: not in the paper)",
        |p| Value::Real(p.arm.tip_inertia),
        |p, v| p.arm.tip_inertia = real(v)
    ),
    field!(
        "arm.gravity",
        "Gravity g",
        "m/s²",
        NONNEG,
        0.1,
        false,
        Link,
        "gravitational acceleration along -y",
        |p| Value::Real(p.arm.gravity),
        |p, v| p.arm.gravity = real(v)
    ),
    field!(
        "trajectory.duration",
        "Duration T",
        "s",
        POS,
        0.1,
        false,
        Trajectory,
        "duration of the rest-to-rest motion",
        |p| Value::Real(p.trajectory.duration),
        |p, v| p.trajectory.duration = real(v)
    ),
    field!(
        "trajectory.samples",
        "Samples",
        "",
        Kind::Int {
            min: 5,
            max: 1_000_000
        },
        250.0,
        false,
        Trajectory,
        "time samples, both ends included",
        |p| Value::Int(p.trajectory.samples as i64),
        |p, v| p.trajectory.samples = int(v)
    ),
    field!(
        "trajectory.joint1.profile",
        "Joint 1 profile",
        "",
        Kind::Choice(PROFILES),
        1.0,
        false,
        Trajectory,
        "joint 1 profile: cycloidal (paper), cubic, quintic",
        |p| word(profile_word(p.trajectory.joint1.profile)),
        |p, v| p.trajectory.joint1.profile = profile_from(v)
    ),
    field!(
        "trajectory.joint1.start",
        "Joint 1 start",
        "rad",
        ANY,
        0.05,
        false,
        Trajectory,
        "absolute angle of link 1 at t = 0",
        |p| Value::Real(p.trajectory.joint1.start),
        |p, v| p.trajectory.joint1.start = real(v)
    ),
    field!(
        "trajectory.joint1.travel",
        "Joint 1 travel",
        "rad",
        ANY,
        0.05,
        false,
        Trajectory,
        "joint 1 travel over the duration (paper: 0.32 pi)",
        |p| Value::Real(p.trajectory.joint1.travel),
        |p, v| p.trajectory.joint1.travel = real(v)
    ),
    field!(
        "trajectory.joint2.profile",
        "Joint 2 profile",
        "",
        Kind::Choice(PROFILES),
        1.0,
        false,
        Trajectory,
        "joint 2 profile: cubic (paper), cycloidal, quintic",
        |p| word(profile_word(p.trajectory.joint2.profile)),
        |p, v| p.trajectory.joint2.profile = profile_from(v)
    ),
    field!(
        "trajectory.joint2.start",
        "Joint 2 start",
        "rad",
        ANY,
        0.05,
        false,
        Trajectory,
        "absolute angle of link 2's chord at t = 0",
        |p| Value::Real(p.trajectory.joint2.start),
        |p, v| p.trajectory.joint2.start = real(v)
    ),
    field!(
        "trajectory.joint2.travel",
        "Joint 2 travel",
        "rad",
        ANY,
        0.05,
        false,
        Trajectory,
        "joint 2 travel over the duration (paper: 1 rad)",
        |p| Value::Real(p.trajectory.joint2.travel),
        |p, v| p.trajectory.joint2.travel = real(v)
    ),
    field!(
        "surface.rx",
        "Position rx",
        "m",
        ANY,
        0.01,
        false,
        Surface,
        "where the surface line crosses the x axis",
        |p| Value::Real(p.surface.rx),
        |p, v| p.surface.rx = real(v)
    ),
    field!(
        "surface.alpha_deg",
        "Inclination alpha",
        "deg",
        Kind::Real {
            lo: Bound::Open(0.0),
            hi: Bound::Open(180.0)
        },
        1.0,
        false,
        Surface,
        "inclination of the surface line from +x",
        |p| Value::Real(p.surface.alpha_deg),
        |p, v| p.surface.alpha_deg = real(v)
    ),
    field!(
        "surface.stiffness",
        "Stiffness Ks",
        "N/m",
        POS,
        10.0,
        false,
        Surface,
        "normal contact stiffness",
        |p| Value::Real(p.surface.stiffness),
        |p, v| p.surface.stiffness = real(v)
    ),
    field!(
        "surface.damping",
        "Damping",
        "N·s/m",
        NONNEG,
        1.0,
        false,
        Surface,
        "normal contact damping (beyond the paper)",
        |p| Value::Real(p.surface.damping),
        |p, v| p.surface.damping = real(v)
    ),
    field!(
        "surface.gap",
        "Gap",
        "",
        Kind::Choice(GAPS),
        1.0,
        false,
        Surface,
        "horizontal (paper eq. 20) or normal distance",
        |p| word(gap_word(p.surface.gap)),
        |p, v| p.surface.gap = if text(v) == "normal" {
            GapKind::Normal
        } else {
            GapKind::Horizontal
        }
    ),
    field!(
        "flex.enabled",
        "Flexible link",
        "",
        Kind::Bool,
        1.0,
        false,
        Flexible,
        "include the flexible correction",
        |p| Value::Bool(p.flex.enabled),
        |p, v| p.flex.enabled = boolean(v)
    ),
    field!(
        "flex.method",
        "Method",
        "",
        Kind::Choice(METHODS),
        1.0,
        false,
        Flexible,
        "shifting (paper) or assumed-modes",
        |p| word(method_word(p.flex.method)),
        |p, v| p.flex.method = if text(v) == "assumed-modes" {
            Method::AssumedModes
        } else {
            Method::Shifting
        }
    ),
    field!(
        "flex.modes",
        "Modes N",
        "",
        Kind::Int { min: 1, max: 32 },
        1.0,
        true,
        Flexible,
        "number of beam modes (not stated in the paper)",
        |p| Value::Int(p.flex.modes as i64),
        |p, v| p.flex.modes = int(v)
    ),
    field!(
        "flex.damping_ratio",
        "Damping ratio zeta",
        "",
        NONNEG,
        0.005,
        true,
        Flexible,
        "modal damping ratio (the paper gives no value; above ~3 prefer assumed-modes)",
        |p| Value::Real(p.flex.damping_ratio),
        |p, v| p.flex.damping_ratio = real(v)
    ),
    field!(
        "flex.iterations",
        "Asada passes",
        "",
        Kind::Int { min: 1, max: 50 },
        1.0,
        false,
        Flexible,
        "passes of Asada's scheme (paper: 1)",
        |p| Value::Int(p.flex.iterations as i64),
        |p, v| p.flex.iterations = int(v)
    ),
    field!(
        "flex.initial",
        "Initial state",
        "",
        Kind::Choice(INITIALS),
        1.0,
        false,
        Flexible,
        "static equilibrium or straight at rest at t = 0",
        |p| word(initial_word(p.flex.initial)),
        |p, v| p.flex.initial = if text(v) == "rest" {
            Initial::Rest
        } else {
            Initial::Static
        }
    ),
];

/// The field with this dotted key.
pub fn field(key: &str) -> Option<&'static Field> {
    FIELDS.iter().find(|f| f.key == key)
}

/// The field with this key, or an `UnknownKey` error suggesting the closest one.
pub fn lookup(key: &str) -> Result<&'static Field, ParamError> {
    field(key).ok_or_else(|| ParamError::UnknownKey {
        key: key.to_string(),
        hint: suggestion(key),
    })
}

/// The TOML tables, in file order.
pub const SECTIONS: [&str; 7] = [
    "",
    "arm",
    "trajectory",
    "trajectory.joint1",
    "trajectory.joint2",
    "surface",
    "flex",
];

fn suggestion(key: &str) -> String {
    let candidates = || {
        FIELDS
            .iter()
            .map(|f| f.key)
            .chain(SECTIONS.iter().copied().filter(|s| !s.is_empty()))
    };
    // a key the user wrote short (`surface.alpha`, `alpha_deg`) first
    let extends = candidates()
        .filter(|_| key.len() >= 3)
        .find(|k| k.starts_with(key) || k.ends_with(&format!(".{key}")));
    let best = extends.map(|k| (0, k)).or_else(|| {
        candidates()
            .map(|k| (edit_distance(key, k), k))
            .min_by_key(|(d, _)| *d)
    });
    match best {
        Some((d, k)) if d <= 3 => {
            format!(", did you mean `{k}`?")
        }
        _ => String::new(),
    }
}

fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut cur = vec![i + 1; b.len() + 1];
        for (j, cb) in b.iter().enumerate() {
            let sub = prev[j] + usize::from(ca != *cb);
            cur[j + 1] = sub.min(prev[j + 1] + 1).min(cur[j] + 1);
        }
        prev = cur;
    }
    prev[b.len()]
}

/// A real number in its shortest exact decimal form (round-trips through f64).
/// `{:?}` prints the shortest text that reads back to the same f64 ("0.65",
/// "1.0", "1e-5"): valid TOML floats, readable by people.
pub fn fmt_real(x: f64) -> String {
    format!("{x:?}")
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

    /// Convert a TOML value into a value of this field, range-checked.
    pub fn from_toml(&self, t: &toml::Value) -> Result<Value, ParamError> {
        let shown = t.to_string();
        let wrong = |expected: String| ParamError::WrongType {
            key: self.key.to_string(),
            value: shown.clone(),
            expected,
        };
        let v = match (self.kind, t) {
            (Kind::Real { .. } | Kind::OptionalReal { .. }, toml::Value::Float(x)) => {
                Value::Real(*x)
            }
            (Kind::Real { .. } | Kind::OptionalReal { .. }, toml::Value::Integer(i)) => {
                Value::Real(*i as f64)
            }
            (Kind::OptionalReal { .. }, toml::Value::String(s)) if s == "auto" => Value::Auto,
            (Kind::Int { .. }, toml::Value::Integer(i)) => Value::Int(*i),
            (Kind::Int { .. }, toml::Value::Float(x)) => {
                return Err(wrong(format!(
                    "a TOML integer ({}), e.g. {} not {}",
                    self.allowed(),
                    x.round(),
                    fmt_real(*x)
                )))
            }
            (Kind::Bool, toml::Value::Boolean(b)) => Value::Bool(*b),
            (Kind::Choice(_) | Kind::Text, toml::Value::String(s)) => Value::Text(s.clone()),
            _ => return Err(wrong(self.allowed())),
        };
        self.check(&v).map_err(|e| as_given(e, &shown))?;
        Ok(v)
    }

    /// The value `steps` arrow-key steps away from the current one (a choice
    /// cycles, a boolean toggles). Not range-checked: pass it to [`Params::set`].
    pub fn stepped(&self, p: &Params, steps: i32) -> Value {
        match (self.kind, self.get(p)) {
            (_, Value::Real(x)) => Value::Real(round_sig(x + f64::from(steps) * self.step)),
            (Kind::OptionalReal { .. }, Value::Auto) => {
                let base = self.auto.map_or(0.0, |f| f(p));
                Value::Real(round_sig(base + f64::from(steps) * self.step))
            }
            (_, Value::Int(i)) => Value::Int(i.saturating_add(i64::from(steps) * self.step as i64)),
            (_, Value::Bool(b)) => Value::Bool(if steps % 2 == 0 { b } else { !b }),
            (Kind::Choice(options), Value::Text(s)) => {
                let n = options.len() as i64;
                let i = options.iter().position(|o| *o == s).unwrap_or(0) as i64;
                let j = (i + i64::from(steps)).rem_euclid(n) as usize;
                word(options[j])
            }
            (_, v) => v,
        }
    }
}

/// Report an out-of-range value as the user wrote it (`-1`, not `-1.0`).
fn as_given(e: ParamError, given: &str) -> ParamError {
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
            format!("{lo_v} {lo_op} {name} {hi_op} {hi_v}{unit}")
        }
    }
}
fn lo_text(b: Bound) -> String {
    match b {
        Bound::Closed(v) => format!(">= {v}"),
        Bound::Open(v) => format!("> {v}"),
        Bound::None => String::new(),
    }
}
fn hi_text(b: Bound) -> String {
    match b {
        Bound::Closed(v) => format!("<= {v}"),
        Bound::Open(v) => format!("< {v}"),
        Bound::None => String::new(),
    }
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

// ---------------------------------------------------------------------------
// Params: set, validate, TOML

impl Params {
    /// Set one field by key. The value is checked first; on error `self` is
    /// unchanged.
    pub fn set(&mut self, key: &str, v: Value) -> Result<(), ParamError> {
        let f = lookup(key)?;
        f.check(&v)?;
        (f.put)(self, v);
        Ok(())
    }

    /// Set one field from typed text (`--set key=value`, a TUI entry).
    pub fn set_text(&mut self, key: &str, text: &str) -> Result<(), ParamError> {
        let f = lookup(key)?;
        let v = f.parse(text)?;
        (f.put)(self, v);
        Ok(())
    }

    /// Apply a `key=value` assignment as given on the command line.
    pub fn apply_assignment(&mut self, assignment: &str) -> Result<(), ParamError> {
        let (key, value) = assignment
            .split_once('=')
            .ok_or_else(|| ParamError::NotAssignment(assignment.to_string()))?;
        self.set_text(key.trim(), value)
    }

    /// The fields (other than name and description) whose values differ from
    /// `other`, with their values here, in table order.
    pub fn changes_from(&self, other: &Params) -> Vec<(&'static Field, Value)> {
        FIELDS
            .iter()
            .filter(|f| f.panel != Panel::Meta)
            .filter_map(|f| {
                let v = f.get(self);
                (v != f.get(other)).then_some((f, v))
            })
            .collect()
    }

    /// Check every field's range (for values built in code).
    pub fn validate(&self) -> Result<(), ParamError> {
        FIELDS.iter().try_for_each(|f| f.check(&f.get(self)))
    }

    /// Parse a preset: missing keys take the defaults, unknown keys and values
    /// out of range are errors, syntax errors carry line and column.
    pub fn from_toml_str(text: &str) -> Result<Params, ParamError> {
        let table: toml::Table = toml::from_str(text).map_err(|e| syntax_error(text, &e))?;
        let mut p = Params {
            name: String::new(),
            description: String::new(),
            ..Params::default()
        };
        apply_table(&mut p, "", &table)?;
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
                    Value::Text(s) => toml::Value::String(s.clone()).to_string(),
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

fn apply_table(p: &mut Params, prefix: &str, table: &toml::Table) -> Result<(), ParamError> {
    for (k, v) in table {
        let key = if prefix.is_empty() {
            k.clone()
        } else {
            format!("{prefix}.{k}")
        };
        match v {
            toml::Value::Table(sub) if field(&key).is_none() => {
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
                let value = f.from_toml(v)?;
                (f.put)(p, value);
            }
        }
    }
    Ok(())
}

fn syntax_error(text: &str, e: &toml::de::Error) -> ParamError {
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_is_valid_and_round_trips() {
        let p = Params::default();
        p.validate().unwrap();
        let back = Params::from_toml_str(&p.to_toml_string()).unwrap();
        assert_eq!(p, back);
    }

    #[test]
    fn out_of_range_names_key_value_and_range() {
        let mut p = Params::default();
        let e = p.set_text("surface.alpha_deg", "200").unwrap_err();
        assert_eq!(
            e.to_string(),
            "surface.alpha_deg = 200 is out of range: allowed 0 < alpha_deg < 180 deg"
        );
        assert_eq!(p, Params::default());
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

    #[test]
    fn stepping_cycles_and_rounds() {
        let p = Params::default();
        let f = field("surface.alpha_deg").unwrap();
        assert_eq!(f.stepped(&p, 10), Value::Real(100.0));
        let g = field("trajectory.joint1.profile").unwrap();
        assert_eq!(g.stepped(&p, -1), Value::Text("quintic".into()));
        let r = field("surface.rx").unwrap();
        assert_eq!(r.stepped(&p, 3), Value::Real(1.33));
    }
}
