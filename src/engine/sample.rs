//! The per-sample stages of the solve, one sample at a time: the motion
//! (docs/model.md §3, [`MotionSampler`]) and the rigid pass of one sample
//! (§4–§6, [`RigidStage`]). The full solve writes what they give into the
//! series ([`super::solve`]); the fused summary pass ([`super::fused`])
//! keeps it in registers. Each is the one place its physics is written.

use super::contact::{ContactState, SurfaceModel};
use super::kinematics::{self, Tip};
use super::rigid::{self, RigidModel};
use super::solve::AtRest;
use super::trajectory::{JointState, Motion};
use super::trig::{ArmTrig, Turning};
use super::window;
use crate::params::{Arm, Params, Profile};
use std::f64::consts::TAU;

/// The motion of docs/model.md §3 sample by sample: the joint states at
/// `t_i = (i − n_pre) h` (T exactly at its sample; `n_pre` samples of rest
/// before the motion and as many after it) and the sines and cosines of
/// the joint angles, turned along the samples ([`Turning`]). Samples are
/// asked for in order, from 0.
#[derive(Debug, Clone)]
pub(crate) struct MotionSampler {
    /// Samples of the motion itself (from 0 to T).
    motion: usize,
    /// Samples of rest before the motion (and after it).
    n_pre: usize,
    /// The sample step, s.
    h: f64,
    /// T, s.
    duration: f64,
    /// Whether either joint is cycloidal (its sin 2πs and cos 2πs are
    /// turned along the samples; zero phase, cheaply, otherwise).
    cycloidal: bool,
    joint1: Motion,
    joint2: Motion,
    /// The cycloid's phase 2πt/T, θ1 and θ2, turned along.
    phase: Turning,
    angle1: Turning,
    angle2: Turning,
}

/// One sample of the motion: its time (s), the joint states, and the
/// angle functions.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct MotionSample {
    /// t, s.
    pub t: f64,
    /// Joint 1.
    pub q1: JointState,
    /// Joint 2 (the chord).
    pub q2: JointState,
    /// Sines and cosines of θ1, θ2 and D.
    pub trig: ArmTrig,
}

impl MotionSampler {
    /// The motion of `p` with `n_pre` samples of rest on either side.
    pub(crate) fn new(p: &Params, n_pre: usize) -> Self {
        let (joint1, joint2) = (&p.trajectory.joint1, &p.trajectory.joint2);
        let duration = p.trajectory.duration;
        MotionSampler {
            motion: p.trajectory.samples.max(2),
            n_pre,
            h: window::sample_step(p),
            duration,
            cycloidal: [joint1, joint2]
                .iter()
                .any(|j| j.profile == Profile::Cycloidal),
            joint1: Motion::new(joint1, duration),
            joint2: Motion::new(joint2, duration),
            phase: Turning::default(),
            angle1: Turning::default(),
            angle2: Turning::default(),
        }
    }

    /// Number of samples.
    pub(crate) fn len(&self) -> usize {
        self.motion + 2 * self.n_pre
    }

    /// The time of sample `i`, s.
    pub(crate) fn time(&self, i: usize) -> f64 {
        if i == self.n_pre + self.motion - 1 {
            self.duration
        } else {
            (i as f64 - self.n_pre as f64) * self.h
        }
    }

    /// Sample `i`, the one after the sample asked for last (0 first).
    #[inline(always)]
    pub(crate) fn next_sample(&mut self, i: usize) -> MotionSample {
        let t = self.time(i);
        // the cycloid's phase held at its ends outside the motion, where the
        // joints rest: the turning starts at t = 0 from sin 0 = 0 exactly,
        // however long the exact inverse's window before it
        let phase = if self.cycloidal {
            TAU * t.clamp(0.0, self.duration) / self.duration
        } else {
            0.0
        };
        let cycloid = self.phase.turn(phase);
        let (q1, q2) = (
            self.joint1.at_phase(t, cycloid),
            self.joint2.at_phase(t, cycloid),
        );
        let trig = ArmTrig::from_sin_cos(self.angle1.turn(q1.theta), self.angle2.turn(q2.theta));
        MotionSample { t, q1, q2, trig }
    }
}

/// What the rigid pass gives at one sample (docs/model.md §4–§6).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct RigidSample {
    /// The tip (§4).
    pub tip: Tip,
    /// Its contact (§5).
    pub contact: ContactState,
    /// The rigid hub torques (τ1, τ2), N·m (§6).
    pub tau: (f64, f64),
    /// The wrist force (5.6), N.
    pub wrist: [f64; 2],
}

/// The constants of the rigid pass.
#[derive(Debug, Clone)]
pub(crate) struct RigidStage<'a> {
    arm: &'a Arm,
    surface: SurfaceModel,
    rigid: RigidModel,
}

impl<'a> RigidStage<'a> {
    /// The rigid pass of `p`.
    pub(crate) fn new(p: &'a Params) -> Self {
        RigidStage {
            arm: &p.arm,
            surface: SurfaceModel::new(&p.surface),
            rigid: RigidModel::new(&p.arm),
        }
    }

    /// The tip, its contact and the rigid hub torques (τ1, τ2) of a state.
    #[inline(always)]
    fn state(&self, q1: &JointState, q2: &JointState, a: &ArmTrig) -> RigidSample {
        let arm = self.arm;
        let tip =
            kinematics::tip_from_trig(arm.l1, arm.l2, q1, q2, (a.sin1, a.cos1), (a.sin2, a.cos2));
        let contact = self.surface.evaluate(tip.p, tip.v);
        let e = self
            .rigid
            .generalized(q1, q2, (a.sin_d, a.cos_d), a.cos1, a.cos2);
        let tau = rigid::hub_torques(e, &tip, contact.force);
        RigidSample {
            tip,
            contact,
            tau,
            // §5 the wrist force (5.6)
            wrist: [
                arm.tip_mass * tip.a[0] - contact.force[0],
                arm.tip_mass * (tip.a[1] + arm.gravity) - contact.force[1],
            ],
        }
    }

    /// The rigid pass at one sample of the motion.
    #[inline(always)]
    pub(crate) fn sample(&self, m: &MotionSample) -> RigidSample {
        self.state(&m.q1, &m.q2, &m.trig)
    }

    /// The loads with the joints held at rest in the pose of `first` (for
    /// `flex.initial = gravity`): gravity and contact alone.
    pub(crate) fn at_rest(&self, first: &MotionSample) -> AtRest {
        let rest = |q: JointState| JointState {
            theta: q.theta,
            dtheta: 0.0,
            ddtheta: 0.0,
        };
        let r = self.state(&rest(first.q1), &rest(first.q2), &first.trig);
        // (7.1) with the joints at rest: f/ρ2 = −g cos θ2
        AtRest {
            load: -self.arm.gravity * first.trig.cos2,
            tau2: r.tau.1,
        }
    }
}
