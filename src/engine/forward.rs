//! The arm's equations of motion with both joints free (docs/model.md
//! (13.8)–(13.10)): the hub on the root slope, the beam on the basis of
//! §13, driven by given motor torques. This is the forward model of
//! `flexarm simulate`: Lagrange's equations of the energies of §6 and
//! (13.1)–(13.2), in the coordinates `q = (θ1, θ2, c)` (joint 1's angle,
//! the chord's angle, the basis coefficients of W):
//!
//! ```text
//! M(q) q'' = f(q, q', τ1, τ2)                                         (13.8)
//!
//! M11 = J1t                M12 = hc cos D − l1 sin D (m·c)     M1c = l1 cos D m
//! M22 = J2t + c·c          M2c = mx + ih2 β'(0) + tip_inertia β'(l2)
//! Mcc = (13.4)
//!
//! f1 = τ1 − τ2 + J1·F + hc sin D θ2'² − g1 cos θ1
//!      + l1 [θ2'² cos D (m·c) + 2 θ2' sin D (m·c')]
//! f2 = τ2 + J2·F − hc sin D θ1'² − g2 cos θ2
//!      − 2 θ2' c·c' − l1 θ1'² cos D (m·c) + g sin θ2 (m·c)               (13.9)
//! fc = β'(0) τ2 − K c − C c' − (g cos θ2 + l1 θ1'² sin D) m + θ2'² c
//! ```
//!
//! with `m = ∫ρ2 β`, `mx = ∫ρ2 x β`, the rigid coefficients of (6.1)–(6.2)
//! and the basis ρ-orthonormal (`∫ρ2 β βᵀ = I`, so `∫ρ2 W² = c·c`). The
//! rows θ1 and θ2 are (8.1), (8.2) and (13.7) with the accelerations
//! moved to the left; the rows c are (13.6) with the joints free, plus
//! the centrifugal term `ρ2 W θ2'²` that §7 drops for the inverse (it is
//! the partner of the `W² θ2''` term of (8.2) and without it the energy is
//! not conserved). The motor torque τ2 works through the hub's angle
//! `θ2 + W_x(0) − θ1`, hence its direction `(−1, 1, β'(0))`. The damping
//! `C = Mcc V diag(2 ζ ω_k) Vᵀ Mcc` puts the modal damping ratio on the
//! coupled modes of (13.6), as the inverse does.

use super::contact::{ContactState, SurfaceModel};
use super::eigen::EigenError;
use super::kinematics::{dot, tip_from_trig, Tip};
use super::rigid::RigidModel;
use super::root_model::RootBasis;
use super::trajectory::JointState;
use super::trig::ArmTrig;
use crate::params::Params;
use nalgebra::{DMatrix, DMatrixView, DVector, DVectorView};

/// The index of θ1 (rad) in the coordinates `q = (θ1, θ2, c)`, and of its
/// row and column in `M` and `f` (13.8).
pub(crate) const THETA1: usize = 0;
/// The index of θ2 (rad), the chord's angle, in `q`.
pub(crate) const THETA2: usize = 1;
/// The index of the first basis coefficient c (m per unit shape) in `q`:
/// the beam's coefficients are `q[ELASTIC..]`.
pub(crate) const ELASTIC: usize = 2;

/// The forward model's generalised coordinates `q = (θ1, θ2, c)` (rad, rad,
/// basis coefficients), or their rates or accelerations, read by name.
pub(crate) trait Coordinates {
    /// The view of the basis coefficients.
    type Elastic<'a>
    where
        Self: 'a;
    /// θ1, joint 1's angle (rad, or its rate).
    fn theta1(&self) -> f64;
    /// θ2, the chord's angle (rad, or its rate).
    fn theta2(&self) -> f64;
    /// c, the beam's basis coefficients (or their rates).
    fn elastic(&self) -> Self::Elastic<'_>;
}

impl Coordinates for DVector<f64> {
    type Elastic<'a> = DVectorView<'a, f64>;
    fn theta1(&self) -> f64 {
        self[THETA1]
    }
    fn theta2(&self) -> f64 {
        self[THETA2]
    }
    fn elastic(&self) -> DVectorView<'_, f64> {
        self.rows(ELASTIC, self.len() - ELASTIC)
    }
}

impl Coordinates for [f64] {
    type Elastic<'a> = &'a [f64];
    fn theta1(&self) -> f64 {
        self[THETA1]
    }
    fn theta2(&self) -> f64 {
        self[THETA2]
    }
    fn elastic(&self) -> &[f64] {
        &self[ELASTIC..]
    }
}

/// The arm of `p` with both joints free, on the basis of §13.
#[derive(Debug, Clone)]
pub(crate) struct ForwardModel {
    /// The beam's basis (N sines and the two static shapes).
    pub basis: RootBasis,
    rigid: RigidModel,
    surface: SurfaceModel,
    l1: f64,
    l2: f64,
    gravity: f64,
    /// `M2c = mx + ih2 β'(0) + tip_inertia β'(l2)`.
    coupling2: DVector<f64>,
    /// The beam's damping matrix C.
    damping: DMatrix<f64>,
}

/// The motor torques at one instant, N·m.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct Torques {
    /// τ1 at the base, N·m.
    pub tau1: f64,
    /// τ2 at the elbow, between link 1 and the hub, N·m.
    pub tau2: f64,
}

/// The sines and cosines of the angles of coordinates `q`.
fn pose_of(q: &DVector<f64>) -> ArmTrig {
    ArmTrig::of(q.theta1(), q.theta2())
}

/// What the arm's mass matrix (13.8) is made of besides the pose: the
/// rigid coefficients and the beam's vectors and matrix on its `k` shapes.
pub(crate) struct MassParts<'a> {
    /// `J1t`, `J2t` and `hc` of (6.1), kg·m².
    pub rigid: &'a RigidModel,
    /// Link 1's length, m.
    pub l1: f64,
    /// `m = ∫ρ2 β`, kg per unit coefficient.
    pub mass_vector: DVectorView<'a, f64>,
    /// `M2c`, kg·m per unit coefficient: `mx + ih2 β'(0) + tip_inertia
    /// β'(l2)` ([`RootBasis::hub_coupling`]) with the hub on the root slope,
    /// `mx` alone with it on the chord.
    pub coupling2: DVectorView<'a, f64>,
    /// `Mcc` (13.4), kg per unit coefficient squared.
    pub mcc: DMatrixView<'a, f64>,
}

/// The arm's mass matrix `M(q)` of (13.8) into `m` (`(2 + k)²`, every entry
/// written), in the coordinates `(θ1, θ2, c)`, for `(sin D, cos D)` of
/// `D = θ2 − θ1` and the basis coefficients `c`; at `c = 0` it is the
/// linearised matrix of (13.5):
///
/// ```text
/// M11 = J1t     M12 = hc cos D − l1 sin D (m·c)     M1c = l1 cos D m
/// M22 = J2t + c·c     M2c     Mcc
/// ```
pub(crate) fn arm_mass_matrix(
    parts: &MassParts,
    (sin_d, cos_d): (f64, f64),
    c: DVectorView<f64>,
    m: &mut DMatrix<f64>,
) {
    let k = c.len();
    let (rg, l1, mass) = (parts.rigid, parts.l1, &parts.mass_vector);
    m[(THETA1, THETA1)] = rg.j1t;
    m[(THETA1, THETA2)] = rg.hc * cos_d - l1 * sin_d * mass.dot(&c);
    m[(THETA2, THETA2)] = rg.j2t + c.dot(&c);
    for i in 0..k {
        m[(THETA1, ELASTIC + i)] = l1 * cos_d * mass[i];
        m[(THETA2, ELASTIC + i)] = parts.coupling2[i];
        for j in 0..k {
            m[(ELASTIC + i, ELASTIC + j)] = parts.mcc[(i, j)];
        }
    }
    for i in 0..ELASTIC + k {
        for j in 0..i {
            m[(i, j)] = m[(j, i)];
        }
    }
}

impl ForwardModel {
    /// The model of `p`'s arm and surface with `p.flex.modes` sines; an
    /// error if the beam's modes cannot be computed.
    pub(crate) fn new(p: &Params) -> Result<Self, EigenError> {
        let arm = &p.arm;
        let basis = RootBasis::new(arm, p.flex.modes, arm.ih2_used())?;
        let coupling2 = basis.hub_coupling(arm.ih2_used(), arm.tip_inertia);
        let damping = basis.damping(p.flex.damping_ratio);
        Ok(ForwardModel {
            rigid: RigidModel::new(arm),
            surface: SurfaceModel::new(&p.surface),
            l1: arm.l1,
            l2: arm.l2,
            gravity: arm.gravity,
            coupling2,
            damping,
            basis,
        })
    }

    /// Number of coordinates, 2 + N + 2.
    pub(crate) fn dim(&self) -> usize {
        ELASTIC + self.basis.omega.len()
    }

    /// The tip (from the chord: W(l2) = 0) of coordinates `q` and velocities `v`.
    pub(crate) fn tip(&self, q: &DVector<f64>, v: &DVector<f64>) -> Tip {
        let pose = pose_of(q);
        self.tip_of(&pose, q, v)
    }

    fn tip_of(&self, pose: &ArmTrig, q: &DVector<f64>, v: &DVector<f64>) -> Tip {
        let joint = |theta: f64, dtheta: f64| JointState {
            theta,
            dtheta,
            ddtheta: 0.0,
        };
        tip_from_trig(
            self.l1,
            self.l2,
            &joint(q.theta1(), v.theta1()),
            &joint(q.theta2(), v.theta2()),
            (pose.sin1, pose.cos1),
            (pose.sin2, pose.cos2),
        )
    }

    /// The contact of the tip at `q`, `v`.
    pub(crate) fn contact(&self, q: &DVector<f64>, v: &DVector<f64>) -> ContactState {
        let tip = self.tip(q, v);
        self.surface.evaluate(tip.p, tip.v)
    }

    /// The hub's angle relative to link 1, `θ2 + W_x(0) − θ1` (rad), and its
    /// rate: what joint 2's motor turns.
    pub(crate) fn hub_angle(&self, q: &DVector<f64>, v: &DVector<f64>) -> (f64, f64) {
        let slope = |x: &DVector<f64>| self.basis.slope_root.dot(&x.elastic());
        (
            q.theta2() + slope(q) - q.theta1(),
            v.theta2() + slope(v) - v.theta1(),
        )
    }

    /// `M(q)` of (13.8) into `m`.
    pub(crate) fn mass_matrix(&self, q: &DVector<f64>, m: &mut DMatrix<f64>) {
        let pose = pose_of(q);
        let parts = MassParts {
            rigid: &self.rigid,
            l1: self.l1,
            mass_vector: self.basis.mass_vector.as_view(),
            coupling2: self.coupling2.as_view(),
            mcc: self.basis.mass.as_view(),
        };
        arm_mass_matrix(&parts, (pose.sin_d, pose.cos_d), q.elastic(), m);
    }

    /// `f(q, v, τ)` of (13.9) into `f`: the generalised forces of the motors,
    /// the contact, gravity and the beam, less the velocity terms.
    pub(crate) fn forces(
        &self,
        q: &DVector<f64>,
        v: &DVector<f64>,
        torques: Torques,
        f: &mut DVector<f64>,
    ) {
        let k = self.basis.omega.len();
        let pose = pose_of(q);
        let (c, c_t) = (q.elastic(), v.elastic());
        let (w1, w2) = (v.theta1(), v.theta2());
        let (rg, l1, g) = (&self.rigid, self.l1, self.gravity);
        let b = &self.basis;
        let tip = self.tip_of(&pose, q, v);
        let force = self.surface.evaluate(tip.p, tip.v).force;
        let (m_c, m_ct, c_ct) = (b.mass_vector.dot(&c), b.mass_vector.dot(&c_t), c.dot(&c_t));
        let Torques { tau1, tau2 } = torques;
        f[THETA1] = tau1 - tau2 + dot(tip.j1, force) + rg.hc * pose.sin_d * w2 * w2
            - rg.g1 * pose.cos1
            + l1 * (w2 * w2 * pose.cos_d * m_c + 2.0 * w2 * pose.sin_d * m_ct);
        f[THETA2] = tau2 + dot(tip.j2, force)
            - rg.hc * pose.sin_d * w1 * w1
            - rg.g2 * pose.cos2
            - 2.0 * w2 * c_ct
            - l1 * w1 * w1 * pose.cos_d * m_c
            + g * pose.sin2 * m_c;
        // the beam: its load per unit ρ2, and W θ2'² per unit ρ2
        let load = -(g * pose.cos2 + l1 * w1 * w1 * pose.sin_d);
        let mut beam = f.rows_mut(ELASTIC, k);
        beam.copy_from(&(&b.slope_root * tau2 + &b.mass_vector * load + c * (w2 * w2)));
        beam -= &b.stiffness * c;
        beam -= &self.damping * c_t;
    }

    /// The parts of `∂(M q'' − f)/∂v` and `∂(M q'' − f)/∂q` that set the
    /// step (the beam's damping and stiffness), added into `s` scaled by
    /// `gamma_h` and `beta_h2`.
    pub(crate) fn add_beam_jacobian(&self, gamma_h: f64, beta_h2: f64, s: &mut DMatrix<f64>) {
        let k = self.basis.omega.len();
        let mut block = s.view_mut((ELASTIC, ELASTIC), (k, k));
        block += &self.damping * gamma_h + &self.basis.stiffness * beta_h2;
    }

    /// The direction of τ2 in the coordinates: `(−1, 1, β'(0))`.
    pub(crate) fn tau2_direction(&self) -> DVector<f64> {
        let k = self.basis.omega.len();
        let mut d = DVector::zeros(ELASTIC + k);
        d[THETA1] = -1.0;
        d[THETA2] = 1.0;
        d.rows_mut(ELASTIC, k).copy_from(&self.basis.slope_root);
        d
    }

    /// The state at rest in the pose `(θ1, θ2)`: the beam in static
    /// equilibrium under gravity and the contact with both joints held,
    /// and the torques `(τ1, τ2)` that hold them (13.10):
    ///
    /// ```text
    /// (K + g sin θ2 β'(0) mᵀ) c = −g cos θ2 m + β'(0) (g2 cos θ2 − J2·F)
    /// τ2 = g2 cos θ2 − g sin θ2 (m·c) − J2·F
    /// τ1 = τ2 + g1 cos θ1 − J1·F
    /// ```
    ///
    /// `None` if the beam's matrix is singular.
    pub(crate) fn at_rest(&self, theta1: f64, theta2: f64) -> Option<(DVector<f64>, Torques)> {
        let k = self.basis.omega.len();
        let mut q = DVector::zeros(ELASTIC + k);
        (q[THETA1], q[THETA2]) = (theta1, theta2);
        let still = DVector::zeros(ELASTIC + k);
        let pose = pose_of(&q);
        let tip = self.tip_of(&pose, &q, &still);
        let force = self.surface.evaluate(tip.p, tip.v).force;
        let (b, g, rg) = (&self.basis, self.gravity, &self.rigid);
        let hold2 = rg.g2 * pose.cos2 - dot(tip.j2, force);
        let a = &b.stiffness + &b.slope_root * b.mass_vector.transpose() * (g * pose.sin2);
        let rhs = &b.mass_vector * (-g * pose.cos2) + &b.slope_root * hold2;
        let c = a.lu().solve(&rhs)?;
        let tau2 = hold2 - g * pose.sin2 * b.mass_vector.dot(&c);
        let tau1 = tau2 + rg.g1 * pose.cos1 - dot(tip.j1, force);
        q.rows_mut(ELASTIC, k).copy_from(&c);
        Some((q, Torques { tau1, tau2 }))
    }
}
