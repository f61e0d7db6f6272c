//! The parameters of a run (docs/model.md §2, §12): the enums, the tables
//! `[arm]`, `[trajectory]`, `[surface]`, `[flex]`, the paper's defaults and
//! the quantities derived from them.

use super::words::words;

words! {
    /// A joint trajectory profile (docs/model.md §3).
    pub enum Profile {
        /// `travel · (s − sin(2πs)/(2π))`, the paper's eq. 18.
        Cycloidal = "cycloidal",
        /// `travel · (3s² − 2s³)`, the paper's eq. 19.
        Cubic = "cubic",
        /// `travel · (10s³ − 15s⁴ + 6s⁵)`, beyond the paper.
        Quintic = "quintic",
        /// `travel · (35s⁴ − 84s⁵ + 70s⁶ − 20s⁷)`, beyond the paper: rest
        /// to rest with no jump of acceleration or jerk.
        Septic = "septic",
    }
}

words! {
    /// Which gap measures penetration into the surface (docs/model.md §5).
    pub enum GapKind {
        /// Horizontal distance, the paper's eq. 20.
        Horizontal = "horizontal",
        /// Perpendicular distance, `d_h · sin(alpha)`.
        Normal = "normal",
    }
}

words! {
    /// How the flexible link's deflection is expanded (docs/model.md §7).
    pub enum Method {
        /// The paper's shifting method (eqs. 15–17, corrected).
        Shifting = "shifting",
        /// Plain pinned–pinned assumed modes, an independent check.
        AssumedModes = "assumed-modes",
    }
}

words! {
    /// Where the elbow hub and the tip inertia turn (docs/model.md §13).
    pub enum HubModel {
        /// With the chord θ2: the paper's model.
        Chord = "chord",
        /// With the beam's end slopes: the hub on θ2 + W_x(0), the tip
        /// inertia on θ2 + W_x(l2).
        Root = "root",
    }
}

words! {
    /// The beam's initial state (docs/model.md §7).
    pub enum Initial {
        /// At rest in static equilibrium under the loads at t = 0.
        Static = "static",
        /// Straight and at rest.
        Rest = "rest",
        /// At rest in static equilibrium under gravity and contact alone,
        /// the joints held at rest in the start pose (docs/model.md §13):
        /// the state an arm at rest is really in.
        Gravity = "gravity",
    }
}

words! {
    /// Which inverse gives the flexible torques (docs/model.md §14).
    pub enum Inverse {
        /// Asada's one pass (§8, §13): the paper's method.
        OnePass = "one-pass",
        /// The exact inverse by stable inversion of the zero dynamics
        /// (needs `hub = root` and profiles without an acceleration jump).
        Exact = "exact",
    }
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
    /// Expansion method (for `hub = "chord"`).
    pub method: Method,
    /// Where the elbow hub turns: with the chord (the paper) or with the
    /// root slope (docs/model.md §13).
    pub hub: HubModel,
    /// Number of modes N.
    pub modes: usize,
    /// Modal damping ratio zeta (assumed: the paper gives no value).
    pub damping_ratio: f64,
    /// Asada passes (docs/model.md §8).
    pub iterations: usize,
    /// Initial state of the beam.
    pub initial: Initial,
    /// One pass or the exact inverse (docs/model.md §14).
    pub inverse: Inverse,
    /// With the exact inverse, the time the torques may act before the
    /// motion and after it, s (None: chosen from the slowest unstable
    /// eigenvalue of the zero dynamics, ln(10⁶)/λ).
    pub preactuation_s: Option<f64>,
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

/// The most beam modes N a run may use (`flex.modes`' range): the engine's
/// fixed-size buffers are sized from it, and every basis is refused above it
/// rather than cut short.
pub const MAX_MODES: usize = 32;

/// The most functions a deflection basis holds: [`MAX_MODES`] sines or modes
/// plus the two further shapes (the shifting method's `a~`, `b~`, the root
/// model's static shapes).
pub const MAX_BASIS: usize = MAX_MODES + 2;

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
                hub: HubModel::Chord,
                inverse: Inverse::OnePass,
                preactuation_s: None,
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
