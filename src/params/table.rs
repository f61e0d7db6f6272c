//! The one table of editable parameters, [`FIELDS`], in TOML order, and the
//! TOML tables they are grouped in. The CLI's `--set`, the TOML reader and
//! writer and the workbench's panels all work from this table.

use super::field::{word, Bound, Field, Kind, Panel, Unused, Value};
use super::{GapKind, HubModel, Initial, Inverse, Method, Params, Profile, Words, MAX_MODES};

/// A real range `lo ..= hi` (both ends allowed).
const fn within(lo: f64, hi: f64) -> Kind {
    Kind::Real {
        lo: Bound::Closed(lo),
        hi: Bound::Closed(hi),
    }
}
/// As [`within`], or `auto`.
const fn within_or_auto(lo: f64, hi: f64) -> Kind {
    Kind::OptionalReal {
        lo: Bound::Closed(lo),
        hi: Bound::Closed(hi),
    }
}

// The ranges, each with its reason (docs/model.md, "Ranges"). They are what
// a two-link arm can physically be, and they keep every intermediate of the
// solve (frequencies, matrices, step maps) well inside f64.

/// A link length, m: a millimetre (a micromanipulator) to 100 m (beyond the
/// longest space-station arms, 17 m).
const LENGTH: Kind = within(1e-3, 100.0);
/// Mass per length, kg/m: a gram per metre (a thin wire) to 10 t/m (a solid
/// steel section of 1.3 m²).
const MASS_PER_LENGTH: Kind = within(1e-3, 1e4);
/// Bending stiffness, N·m²: a 0.1 mm × 10 mm steel strip (2e-4) to a steel
/// box girder (1e10).
const BENDING: Kind = within(1e-4, 1e10);
/// Hub inertia over the beam's: none to a thousand times it (a hub that
/// heavy no longer turns with the beam).
const HUB_RATIO: Kind = within(0.0, 1e3);
/// An explicit hub inertia, kg·m²: up to three times the heaviest link's
/// own inertia about its joint (10 t/m over 100 m: 3.3e9).
const HUB_INERTIA: Kind = within_or_auto(0.0, 1e10);
/// The tip's payload, kg: none to 1000 t (the heaviest a space arm moves is
/// 116 t).
const TIP_MASS: Kind = within(0.0, 1e6);
/// The payload's rotary inertia, kg·m²: 1000 t at 10 m.
const TIP_INERTIA: Kind = within(0.0, 1e8);
/// Gravity, m/s²: none (in orbit) to 100, ten g (Jupiter's is 24.8).
const GRAVITY: Kind = within(0.0, 100.0);
/// The motion's duration, s: from 10 ms (below, a motion of the arm is an
/// impact, outside an inverse-dynamics model) to 1000 s.
const DURATION: Kind = within(0.01, 1000.0);
/// A start angle, rad: about 160 turns either way; sin and cos lose digits
/// as the angle grows (1e-13 rad at 1000 rad).
const ANGLE: Kind = within(-1000.0, 1000.0);
/// A joint's travel over the motion, rad: 16 turns either way.
const TRAVEL: Kind = within(-100.0, 100.0);
/// Where the surface line crosses the x axis, m: within five times the
/// longest reach (2 × 100 m).
const POSITION: Kind = within(-1000.0, 1000.0);
/// Contact stiffness, N/m: 1e-3 (a surface that barely pushes) to 1e10
/// (steel on steel).
const CONTACT_STIFFNESS: Kind = within(1e-3, 1e10);
/// Contact damping, N·s/m: none to 1e9, past the critical damping
/// `2 sqrt(Ks m)` of the stiffest surface under the heaviest payload (2e8).
const CONTACT_DAMPING: Kind = within(0.0, 1e9);
/// A modal damping ratio: none to 100, far past critical (1); beyond, every
/// mode is quasi-static and the ratio changes nothing.
const DAMPING_RATIO: Kind = within(0.0, 100.0);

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

/// The value of a choice field holding `x`.
fn chosen<T: Words>(x: T) -> Value {
    word(x.word())
}
/// The enum value a checked choice stands for (`current` if, impossibly, it
/// stands for none).
fn choice<T: Words>(v: Value, current: T) -> T {
    T::from_word(&text(v)).unwrap_or(current)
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
     |$p:ident| $get:expr, |$q:ident, $v:ident| $put:expr, unused = $unused:expr) => {
        Field {
            unused: Some($unused),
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
            unused: None,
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
        LENGTH,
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
        LENGTH,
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
        MASS_PER_LENGTH,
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
        MASS_PER_LENGTH,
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
        BENDING,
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
        HUB_RATIO,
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
        HUB_INERTIA,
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
        HUB_INERTIA,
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
        TIP_MASS,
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
        TIP_INERTIA,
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
        GRAVITY,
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
        DURATION,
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
        Kind::Choice(Profile::WORDS),
        1.0,
        false,
        Trajectory,
        "joint 1 profile (the default is the paper's)",
        |p| chosen(p.trajectory.joint1.profile),
        |p, v| p.trajectory.joint1.profile = choice(v, p.trajectory.joint1.profile)
    ),
    field!(
        "trajectory.joint1.start",
        "Joint 1 start",
        "rad",
        ANGLE,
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
        TRAVEL,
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
        Kind::Choice(Profile::WORDS),
        1.0,
        false,
        Trajectory,
        "joint 2 profile (the default is the paper's)",
        |p| chosen(p.trajectory.joint2.profile),
        |p, v| p.trajectory.joint2.profile = choice(v, p.trajectory.joint2.profile)
    ),
    field!(
        "trajectory.joint2.start",
        "Joint 2 start",
        "rad",
        ANGLE,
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
        TRAVEL,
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
        POSITION,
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
        CONTACT_STIFFNESS,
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
        CONTACT_DAMPING,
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
        Kind::Choice(GapKind::WORDS),
        1.0,
        false,
        Surface,
        "which distance measures penetration (the default is the paper's eq. 20)",
        |p| chosen(p.surface.gap),
        |p, v| p.surface.gap = choice(v, p.surface.gap)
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
        Kind::Choice(Method::WORDS),
        1.0,
        false,
        Flexible,
        "how the deflection is expanded (the default is the paper's); flex.hub = chord only",
        |p| chosen(p.flex.method),
        |p, v| p.flex.method = choice(v, p.flex.method),
        unused = Unused {
            when: |p| p.flex.hub == HubModel::Root,
            reason: "not used with flex.hub = root, which uses the method of docs/model.md §13",
            shown: "§13 (root)",
        }
    ),
    field!(
        "flex.hub",
        "Hub turns with",
        "",
        Kind::Choice(HubModel::WORDS),
        1.0,
        false,
        Flexible,
        "chord: the paper's model; root: the hub on the beam's root slope, with its own method (docs/model.md §13; flex.method unused)",
        |p| chosen(p.flex.hub),
        |p, v| p.flex.hub = choice(v, p.flex.hub)
    ),
    field!(
        "flex.inverse",
        "Inverse",
        "",
        Kind::Choice(Inverse::WORDS),
        1.0,
        false,
        Flexible,
        "one-pass: Asada's (the paper's); exact: the torques that make the chord follow exactly, by stable inversion, starting before the motion (docs/model.md §14; needs hub = root and quintic, septic or cycloidal profiles)",
        |p| chosen(p.flex.inverse),
        |p, v| p.flex.inverse = choice(v, p.flex.inverse),
        unused = Unused {
            when: |p| p.flex.hub == HubModel::Chord,
            reason: "not used with flex.hub = chord, whose flexible torques are Asada's one pass; the exact inverse needs flex.hub = root",
            shown: "one-pass (chord)",
        }
    ),
    field!(
        "flex.modes",
        "Modes N",
        "",
        Kind::Int {
            min: 1,
            max: MAX_MODES as i64,
        },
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
        DAMPING_RATIO,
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
        Kind::Choice(Initial::WORDS),
        1.0,
        false,
        Flexible,
        "the beam at t = 0: static (equilibrium under the loads at t = 0), rest (straight), gravity (equilibrium at rest)",
        |p| chosen(p.flex.initial),
        |p, v| p.flex.initial = choice(v, p.flex.initial)
    ),
    field!(
        "flex.preactuation_s",
        "Pre-actuation",
        "s",
        Kind::OptionalReal {
            lo: Bound::Closed(0.0),
            hi: Bound::Closed(10.0)
        },
        0.01,
        false,
        Flexible,
        "exact inverse: how long the torques act before and after the motion; auto = ln(10⁶)/λ = 13.8/λ (what it leaves out is 10⁻⁶ of the slowest unstable mode), λ the slowest unstable eigenvalue of the zero dynamics, at most 10 s and what the cost budget leaves",
        |p| opt(p.flex.preactuation_s),
        |p, v| p.flex.preactuation_s = opt_real(v),
        unused = Unused {
            when: |p| p.flex.inverse != Inverse::Exact || p.flex.hub == HubModel::Chord,
            reason: "used by the exact inverse only (flex.inverse = exact, flex.hub = root)",
            shown: "— (one pass)",
        }
    ),
];

/// The TOML tables, in file order.
pub(crate) const SECTIONS: [&str; 7] = [
    "",
    "arm",
    "trajectory",
    "trajectory.joint1",
    "trajectory.joint2",
    "surface",
    "flex",
];
