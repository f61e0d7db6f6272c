//! Rigid-body ("virtually rigid") inverse dynamics (docs/model.md §6,
//! (6.1)–(6.3)); `tests/rigid_dynamics.rs` checks it by the energy balance
//! (6.4)–(6.5) at every sample.

use super::kinematics::{dot, Tip};
use super::trajectory::JointState;
use crate::params::Arm;

/// The constant inertial and gravity coefficients of the rigid arm (6.1), (6.2).
#[derive(Debug, Clone, Copy)]
pub struct RigidModel {
    /// `ib1 + ih1 + (m2 + tip_mass) l1²`, kg·m².
    pub j1t: f64,
    /// `ib2 + ih2 + tip_inertia + tip_mass l2²`, kg·m².
    pub j2t: f64,
    /// Coupling `(s2m + tip_mass l2) l1`, kg·m².
    pub hc: f64,
    /// Gravity moment coefficient of θ1, `(s1m + (m2 + tip_mass) l1) g`, N·m.
    pub g1: f64,
    /// Gravity moment coefficient of θ2, `(s2m + tip_mass l2) g`, N·m.
    pub g2: f64,
}

/// Generalized forces `E = M θ̈ + h + G` (N·m) in the absolute angles (6.2).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Generalized {
    /// Along θ1, N·m.
    pub e1: f64,
    /// Along θ2, N·m.
    pub e2: f64,
}

impl RigidModel {
    /// Coefficients of the arm.
    pub fn new(arm: &Arm) -> Self {
        let m2 = arm.rho2 * arm.l2;
        let s1m = arm.rho1 * arm.l1 * arm.l1 / 2.0;
        let s2m = m2 * arm.l2 / 2.0;
        RigidModel {
            j1t: arm.ib1() + arm.ih1_used() + (m2 + arm.tip_mass) * arm.l1 * arm.l1,
            j2t: arm.ib2() + arm.ih2_used() + arm.tip_inertia + arm.tip_mass * arm.l2 * arm.l2,
            hc: (s2m + arm.tip_mass * arm.l2) * arm.l1,
            g1: (s1m + (m2 + arm.tip_mass) * arm.l1) * arm.gravity,
            g2: (s2m + arm.tip_mass * arm.l2) * arm.gravity,
        }
    }

    /// `E1, E2` (6.2) for joint states `q1, q2`; `(sin D, cos D)` with D = θ2 − θ1,
    /// and `c1 = cos θ1`, `c2 = cos θ2`.
    pub fn generalized(
        &self,
        q1: &JointState,
        q2: &JointState,
        (sd, cd): (f64, f64),
        c1: f64,
        c2: f64,
    ) -> Generalized {
        Generalized {
            e1: self.j1t * q1.ddtheta
                + self.hc * (cd * q2.ddtheta - sd * q2.dtheta * q2.dtheta)
                + self.g1 * c1,
            e2: self.j2t * q2.ddtheta
                + self.hc * (cd * q1.ddtheta + sd * q1.dtheta * q1.dtheta)
                + self.g2 * c2,
        }
    }
}

/// Hub torques `(tau1, tau2)` in N·m from generalized forces and the contact
/// force `f` (N) on the tip: `tau2 = E2 − J2·F`, `tau1 = E1 + E2 − (J1 + J2)·F`
/// (6.3).
pub fn hub_torques(e: Generalized, tip: &Tip, f: [f64; 2]) -> (f64, f64) {
    let w1 = dot(tip.j1, f);
    let w2 = dot(tip.j2, f);
    (e.e1 + e.e2 - w1 - w2, e.e2 - w2)
}
