//! Tip kinematics of the virtual-link arm (docs/model.md §4, (4.1)–(4.4)).

use super::trajectory::JointState;

/// The tip's position (m) (4.1), velocity (m/s) (4.3), acceleration (m/s²)
/// (4.4) and the Jacobian columns `J1 = dp/dθ1`, `J2 = dp/dθ2` (m/rad) (4.2).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Tip {
    /// Position p, m.
    pub p: [f64; 2],
    /// Velocity ṗ, m/s.
    pub v: [f64; 2],
    /// Acceleration p̈, m/s².
    pub a: [f64; 2],
    /// dp/dθ1, m/rad.
    pub j1: [f64; 2],
    /// dp/dθ2, m/rad.
    pub j2: [f64; 2],
}

/// Tip state for link lengths `l1`, `l2` (m), the two absolute joint states
/// and the sines and cosines of θ1 and θ2: `p` (4.1), `J1`, `J2` (4.2),
/// `p' = J1 θ1' + J2 θ2'` (4.3) and
/// `p'' = J1 θ1'' + J2 θ2'' − l1 e(θ1) θ1'² − l2 e(θ2) θ2'²` (4.4).
pub fn tip_from_trig(
    l1: f64,
    l2: f64,
    q1: &JointState,
    q2: &JointState,
    (s1, c1): (f64, f64),
    (s2, c2): (f64, f64),
) -> Tip {
    let j1 = [-l1 * s1, l1 * c1];
    let j2 = [-l2 * s2, l2 * c2];
    let (w1, w2) = (q1.dtheta * q1.dtheta, q2.dtheta * q2.dtheta);
    Tip {
        p: [l1 * c1 + l2 * c2, l1 * s1 + l2 * s2],
        v: [
            j1[0] * q1.dtheta + j2[0] * q2.dtheta,
            j1[1] * q1.dtheta + j2[1] * q2.dtheta,
        ],
        a: [
            j1[0] * q1.ddtheta + j2[0] * q2.ddtheta - l1 * c1 * w1 - l2 * c2 * w2,
            j1[1] * q1.ddtheta + j2[1] * q2.ddtheta - l1 * s1 * w1 - l2 * s2 * w2,
        ],
        j1,
        j2,
    }
}

/// Dot product of two plane vectors.
pub fn dot(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}
