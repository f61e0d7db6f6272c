//! Sines and cosines cheaper than a library call where the angle is small or
//! changes little from one sample to the next.

/// `(sin a, cos a)` for |a| <= 0.4 by Taylor polynomials (error < 1e-16):
/// cheaper than a library call, used for short steps from a grid point.
pub fn small_sin_cos(a: f64) -> (f64, f64) {
    // Horner in a², coefficients 1/(2k+1)! and 1/(2k)! (multiplications only)
    const S: [f64; 7] = [
        1.0,
        -1.0 / 6.0,
        1.0 / 120.0,
        -1.0 / 5040.0,
        1.0 / 362_880.0,
        -1.0 / 39_916_800.0,
        1.0 / 6_227_020_800.0,
    ];
    const C: [f64; 7] = [
        1.0,
        -0.5,
        1.0 / 24.0,
        -1.0 / 720.0,
        1.0 / 40_320.0,
        -1.0 / 3_628_800.0,
        1.0 / 479_001_600.0,
    ];
    let a2 = a * a;
    let (mut s, mut c) = (S[6], C[6]);
    for k in (0..6).rev() {
        s = s * a2 + S[k];
        c = c * a2 + C[k];
    }
    (a * s, c)
}

/// Steps between exact (library) evaluations in [`AngleTrig`]: rounding from
/// the rotations stays below 1e-14 over this many.
const ANCHOR: u32 = 32;

/// sin and cos of an angle that changes a little from call to call: each
/// value is the previous one rotated by the change (a short polynomial), and
/// every [`ANCHOR`] calls, or after a change of more than 0.25 rad, an exact
/// evaluation restarts the chain.
#[derive(Debug, Clone, Copy)]
pub struct AngleTrig {
    theta: f64,
    sin: f64,
    cos: f64,
    steps: u32,
}

impl Default for AngleTrig {
    fn default() -> Self {
        AngleTrig {
            theta: f64::NAN,
            sin: 0.0,
            cos: 1.0,
            steps: ANCHOR,
        }
    }
}

impl AngleTrig {
    /// `(sin θ, cos θ)`.
    pub fn at(&mut self, theta: f64) -> (f64, f64) {
        let d = theta - self.theta;
        // a NaN change (the first call) fails the range test too
        let small = d.abs() <= 0.25;
        if self.steps >= ANCHOR || !small {
            (self.sin, self.cos) = theta.sin_cos();
            self.steps = 0;
        } else {
            let (sd, cd) = small_sin_cos(d);
            (self.sin, self.cos) = (self.sin * cd + self.cos * sd, self.cos * cd - self.sin * sd);
            self.steps += 1;
        }
        self.theta = theta;
        (self.sin, self.cos)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_angle_sin_cos_is_exact_to_rounding() {
        for k in -400..=400 {
            let a = k as f64 * 0.001;
            let (s, c) = small_sin_cos(a);
            assert!((s - a.sin()).abs() <= 2.5e-16 * a.abs());
            assert!((c - a.cos()).abs() < 2e-16);
        }
    }

    #[test]
    fn tracked_angles_match_the_library() {
        let mut tr = AngleTrig::default();
        let mut worst: f64 = 0.0;
        for i in 0..5000 {
            let t = i as f64 * 1e-3;
            // a trajectory with jumps and reversals
            let theta = 3.0 * (1.7 * t).sin() + if i % 997 == 0 { 1.0 } else { 0.0 } + 0.01 * t * t;
            let (s, c) = tr.at(theta);
            worst = worst
                .max((s - theta.sin()).abs())
                .max((c - theta.cos()).abs());
        }
        assert!(worst < 1e-14, "{worst}");
        // the first call and a repeated angle are exact
        let mut tr = AngleTrig::default();
        assert_eq!(tr.at(0.3), 0.3f64.sin_cos());
        assert_eq!(tr.at(0.0), (0.0, 1.0));
    }
}
