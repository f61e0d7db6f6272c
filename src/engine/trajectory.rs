//! Rest-to-rest joint profiles with exact derivatives (docs/model.md §3).

use crate::params::{Joint, Profile};
use std::f64::consts::TAU;

/// Angle (rad), angular velocity (rad/s) and acceleration (rad/s²) of a joint.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct JointState {
    /// Angle, rad.
    pub theta: f64,
    /// Angular velocity, rad/s.
    pub dtheta: f64,
    /// Angular acceleration, rad/s².
    pub ddtheta: f64,
}

/// A joint's motion prepared for evaluation at many times, the divisions by
/// the duration done once: the one evaluator of the profiles ([`evaluate`]
/// is [`Motion::at`]).
#[derive(Debug, Clone, Copy)]
pub struct Motion {
    profile: Profile,
    start: f64,
    travel: f64,
    duration_s: f64,
    /// travel / duration, rad/s.
    rate: f64,
    /// travel / duration², rad/s².
    rate2: f64,
}

impl Motion {
    /// `joint` moving over `duration_s` seconds (> 0).
    pub fn new(joint: &Joint, duration_s: f64) -> Self {
        Motion {
            profile: joint.profile,
            start: joint.start,
            travel: joint.travel,
            duration_s,
            rate: joint.travel / duration_s,
            rate2: joint.travel / (duration_s * duration_s),
        }
    }

    /// The state at `t_s`, given
    /// `(sin 2πs, cos 2πs)` of `s = t_s/T` (the cycloid's, computed once for
    /// both joints; unused by the other profiles).
    #[inline]
    pub fn at_phase(&self, t_s: f64, cycloid_sin_cos: (f64, f64)) -> JointState {
        if !(0.0..=self.duration_s).contains(&t_s) || self.travel == 0.0 {
            return self.at_rest(t_s);
        }
        let s = (t_s / self.duration_s).min(1.0);
        let shape = profile_shape(self.profile, s, || cycloid_sin_cos);
        JointState {
            theta: self.start + self.travel * shape.value,
            dtheta: self.rate * shape.d1,
            ddtheta: self.rate2 * shape.d2,
        }
    }
}

impl Motion {
    /// The state at `t_s`, the cycloid's phase computed here.
    pub fn at(&self, t_s: f64) -> JointState {
        let s = (t_s / self.duration_s).clamp(0.0, 1.0);
        self.at_phase(t_s, (TAU * s).sin_cos())
    }

    /// At rest at the end point of `t_s`: the start before the motion (and
    /// throughout a motion of no travel), the end after it.
    fn at_rest(&self, t_s: f64) -> JointState {
        let end = if t_s > self.duration_s {
            self.travel
        } else {
            0.0
        };
        JointState {
            theta: self.start + end,
            dtheta: 0.0,
            ddtheta: 0.0,
        }
    }
}

/// A normalised profile at `s = t/T` and its first two derivatives in s
/// (dimensionless): the angle is `start + travel · value`, its rate
/// `travel/T · d1`, its acceleration `travel/T² · d2`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct ProfileShape {
    /// The profile, 0 at s = 0 and 1 at s = 1.
    value: f64,
    /// Its first derivative in s.
    d1: f64,
    /// Its second derivative in s.
    d2: f64,
}

/// The normalised profile of docs/model.md §3 (its table) at `s` in [0, 1],
/// the one place the profiles are written; `cycloid_sin_cos()` gives
/// `(sin 2πs, cos 2πs)` and is called for the cycloid alone.
#[inline(always)]
fn profile_shape(
    profile: Profile,
    s: f64,
    cycloid_sin_cos: impl FnOnce() -> (f64, f64),
) -> ProfileShape {
    match profile {
        // cycloidal: s − sin(2πs)/2π
        Profile::Cycloidal => {
            let (sn, cs) = cycloid_sin_cos();
            ProfileShape {
                value: s - sn / TAU,
                d1: 1.0 - cs,
                d2: TAU * sn,
            }
        }
        // cubic: 3s² − 2s³
        Profile::Cubic => ProfileShape {
            value: s * s * (3.0 - 2.0 * s),
            d1: 6.0 * s * (1.0 - s),
            d2: 6.0 - 12.0 * s,
        },
        // quintic: 10s³ − 15s⁴ + 6s⁵
        Profile::Quintic => {
            let s2 = s * s;
            ProfileShape {
                value: s2 * s * (10.0 - 15.0 * s + 6.0 * s2),
                d1: 30.0 * s2 * (1.0 - 2.0 * s + s2),
                d2: s * (60.0 - 180.0 * s + 120.0 * s2),
            }
        }
    }
}

/// The joint's state at time `t_s` of a motion lasting `duration_s`.
/// Outside `[0, duration]` the joint rests at its end points.
pub fn evaluate(joint: &Joint, duration_s: f64, t_s: f64) -> JointState {
    Motion::new(joint, duration_s).at(t_s)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn joint(profile: Profile) -> Joint {
        Joint {
            profile,
            start: 0.2,
            travel: 1.3,
        }
    }

    #[test]
    fn ends_and_derivatives_match_finite_differences() {
        for profile in [Profile::Cycloidal, Profile::Cubic, Profile::Quintic] {
            let j = joint(profile);
            let t_end = 2.0;
            let a = evaluate(&j, t_end, 0.0);
            let b = evaluate(&j, t_end, t_end);
            assert!((a.theta - 0.2).abs() < 1e-15);
            assert!((b.theta - 1.5).abs() < 1e-14);
            assert!(a.dtheta.abs() < 1e-15 && b.dtheta.abs() < 1e-14);
            let h = 1e-5;
            for &t in &[0.3, 0.9, 1.41] {
                let m = evaluate(&j, t_end, t - h);
                let c = evaluate(&j, t_end, t);
                let p = evaluate(&j, t_end, t + h);
                assert!(((p.theta - m.theta) / (2.0 * h) - c.dtheta).abs() < 1e-8);
                assert!(((p.dtheta - m.dtheta) / (2.0 * h) - c.ddtheta).abs() < 1e-7);
            }
        }
    }

    #[test]
    fn at_rest_outside_the_motion() {
        for profile in [Profile::Cycloidal, Profile::Cubic, Profile::Quintic] {
            let j = joint(profile);
            let before = evaluate(&j, 2.0, -0.5);
            let after = evaluate(&j, 2.0, 2.5);
            assert_eq!(
                (before.theta, before.dtheta, before.ddtheta),
                (0.2, 0.0, 0.0)
            );
            assert_eq!(
                (after.theta, after.dtheta, after.ddtheta),
                (0.2 + 1.3, 0.0, 0.0)
            );
        }
    }

    #[test]
    fn paper_cycloid_is_eq_18() {
        // 0.16 (pi t - sin pi t) with T = 2, travel = 0.32 pi
        let j = Joint {
            profile: Profile::Cycloidal,
            start: 0.0,
            travel: 0.32 * std::f64::consts::PI,
        };
        let t = 0.7;
        let pi = std::f64::consts::PI;
        let expect = 0.16 * (pi * t - (pi * t).sin());
        assert!((evaluate(&j, 2.0, t).theta - expect).abs() < 1e-15);
    }
}
