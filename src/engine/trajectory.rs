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
        // septic: 35s⁴ − 84s⁵ + 70s⁶ − 20s⁷, whose rate 140 s³(1 − s)³ and
        // acceleration 420 s²(1 − s)²(1 − 2s) start and end with zero jerk
        Profile::Septic => {
            let (s2, u) = (s * s, 1.0 - s);
            ProfileShape {
                value: s2 * s2 * (35.0 - 84.0 * s + 70.0 * s2 - 20.0 * s2 * s),
                d1: 140.0 * s2 * s * u * u * u,
                d2: 420.0 * s2 * u * u * (1.0 - 2.0 * s),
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
        for profile in [
            Profile::Cycloidal,
            Profile::Cubic,
            Profile::Quintic,
            Profile::Septic,
        ] {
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
        for profile in [
            Profile::Cycloidal,
            Profile::Cubic,
            Profile::Quintic,
            Profile::Septic,
        ] {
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
    fn the_septic_has_its_closed_form_and_no_jump_of_acceleration_or_jerk() {
        let j = Joint {
            profile: Profile::Septic,
            start: 0.0,
            travel: 1.0,
        };
        let t_end = 2.0;
        let at = |t: f64| evaluate(&j, t_end, t);
        // the polynomial written out, against the factored derivatives
        for &t in &[0.1, 0.5, 0.77, 1.0, 1.63] {
            let s = t / t_end;
            let value = 35.0 * s.powi(4) - 84.0 * s.powi(5) + 70.0 * s.powi(6) - 20.0 * s.powi(7);
            assert!((at(t).theta - value).abs() < 1e-14, "{t}");
        }
        assert_eq!(at(1.0).theta, 0.5, "symmetric about the middle");
        // the jerk by a finite difference of the acceleration: it tends to
        // zero at both ends (like 840 s travel/T³), where the quintic's
        // jumps to 60 travel/T³; at the middle it is −52.5 travel/T³
        let h = 1e-5;
        let jerk = |j: &Joint, t: f64| {
            (evaluate(j, t_end, t + h).ddtheta - evaluate(j, t_end, t - h).ddtheta) / (2.0 * h)
        };
        let quintic = Joint {
            profile: Profile::Quintic,
            ..j
        };
        let near = 1e-3;
        let t3 = t_end.powi(3);
        for t in [near, t_end - near] {
            assert!(jerk(&j, t).abs() < 0.01 * 60.0 / t3, "{}", jerk(&j, t));
            assert!((jerk(&quintic, t).abs() - 60.0 / t3).abs() < 0.01 * 60.0 / t3);
        }
        assert!(at(0.0).ddtheta == 0.0 && at(t_end).ddtheta.abs() < 1e-12);
        assert!((jerk(&j, 0.5 * t_end) + 52.5 / t3).abs() < 1e-6);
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
