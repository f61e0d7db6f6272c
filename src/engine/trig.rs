//! Sines and cosines along a smooth motion, cheaper than a library call per
//! sample (a speed device: see the README's speed table).

/// The sines and cosines of the arm's angles at one instant: of θ1, of θ2
/// (the chord) and of `D = θ2 − θ1` (docs/model.md §4, §6), as the rigid
/// and flexible terms and the forward model use them.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct ArmTrig {
    /// sin θ1.
    pub sin1: f64,
    /// cos θ1.
    pub cos1: f64,
    /// sin θ2.
    pub sin2: f64,
    /// cos θ2.
    pub cos2: f64,
    /// sin D.
    pub sin_d: f64,
    /// cos D.
    pub cos_d: f64,
}

impl ArmTrig {
    /// From the sines and cosines of θ1 and θ2, with those of D = θ2 − θ1
    /// by the angle-difference formulas (as the solve turns them along the
    /// motion, [`sin_cos_along`]).
    pub(crate) fn from_sin_cos((sin1, cos1): (f64, f64), (sin2, cos2): (f64, f64)) -> Self {
        ArmTrig {
            sin1,
            cos1,
            sin2,
            cos2,
            sin_d: sin2 * cos1 - cos2 * sin1,
            cos_d: cos2 * cos1 + sin2 * sin1,
        }
    }

    /// By the library, for the angles `theta1`, `theta2` (rad).
    pub(crate) fn of(theta1: f64, theta2: f64) -> Self {
        let (sin1, cos1) = theta1.sin_cos();
        let (sin2, cos2) = theta2.sin_cos();
        let (sin_d, cos_d) = (theta2 - theta1).sin_cos();
        ArmTrig {
            sin1,
            cos1,
            sin2,
            cos2,
            sin_d,
            cos_d,
        }
    }
}

/// Samples between library evaluations in [`sin_cos_along`].
const RESYNC: usize = 32;

/// Steps up to this size (rad) are turned; larger ones are evaluated.
const SHORT: f64 = 0.05;

/// `(sin x_i, cos x_i)` of a slowly varying sequence `x` (the samples of a
/// smooth motion), one pair per element: the library's value at every 32nd
/// sample, and in between the previous pair turned through the step
/// `d = x_i − x_(i−1)` by the angle-addition formulas, with sin d and cos d
/// from their short series. The differences of neighbouring doubles are
/// exact, so only the turning's rounding adds up: below 1e-14 over the 31
/// steps. A step over 0.05 rad is evaluated in full instead.
#[cfg(test)]
pub(crate) fn sin_cos_along<I: IntoIterator<Item = f64>>(x: I) -> SinCosAlong<I::IntoIter> {
    SinCosAlong {
        x: x.into_iter(),
        turning: Turning::default(),
    }
}

/// The iterator of [`sin_cos_along`].
#[cfg(test)]
pub(crate) struct SinCosAlong<I> {
    x: I,
    turning: Turning,
}

#[cfg(test)]
impl<I: Iterator<Item = f64>> Iterator for SinCosAlong<I> {
    type Item = (f64, f64);

    fn next(&mut self) -> Option<(f64, f64)> {
        let x = self.x.next()?;
        Some(self.turning.turn(x))
    }
}

/// [`sin_cos_along`] one element at a time: what is carried from one
/// element to the next.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Turning {
    /// The previous angle and its (sin, cos).
    last: Option<(f64, (f64, f64))>,
    /// Samples turned since the last library value.
    since_library: usize,
}

impl Turning {
    /// `(sin x, cos x)` of the next element `x` of the sequence.
    #[inline(always)]
    pub(crate) fn turn(&mut self, x: f64) -> (f64, f64) {
        let pair = match self.last {
            Some((before, (sin, cos)))
                if self.since_library + 1 < RESYNC && (x - before).abs() <= SHORT =>
            {
                self.since_library += 1;
                let (sin_d, cos_d) = short_sin_cos(x - before);
                (sin * cos_d + cos * sin_d, cos * cos_d - sin * sin_d)
            }
            _ => {
                self.since_library = 0;
                x.sin_cos()
            }
        };
        self.last = Some((x, pair));
        pair
    }
}

/// `(sin d, cos d)` for |d| <= 0.05 (errors below 1e-17): the series to d⁷
/// and d⁸.
fn short_sin_cos(d: f64) -> (f64, f64) {
    let d2 = d * d;
    let d4 = d2 * d2;
    let sin = d + (d2 * d) * ((d2 * (1.0 / 120.0) - 1.0 / 6.0) - d4 * (1.0 / 5040.0));
    let cos = (1.0 - 0.5 * d2) + d4 * ((1.0 / 24.0 - d2 * (1.0 / 720.0)) + d4 * (1.0 / 40320.0));
    (sin, cos)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn turning_along_a_motion_stays_within_1e_14_of_the_library() {
        // a motion like the joints' (a cycloid of 1.2 rad over 2001 samples),
        // the cycloid's phase 2πs itself, a fast one with steps just under
        // the limit, and one with steps over it
        let smooth: Vec<f64> = (0..2001)
            .map(|i| {
                let s = f64::from(i) / 2000.0;
                0.3 + 1.2 * (s - (std::f64::consts::TAU * s).sin() / std::f64::consts::TAU)
            })
            .collect();
        let phase: Vec<f64> = (0..2001)
            .map(|i| std::f64::consts::TAU * f64::from(i) / 2000.0)
            .collect();
        let fast: Vec<f64> = (0..500).map(|i| -40.0 + 0.049 * f64::from(i)).collect();
        let jumps: Vec<f64> = (0..300).map(|i| f64::from(i * i) * 0.01).collect();
        for x in [smooth, phase, fast, jumps] {
            let out: Vec<(f64, f64)> = sin_cos_along(x.iter().copied()).collect();
            assert_eq!(out.len(), x.len());
            for (i, (&v, &(sin, cos))) in x.iter().zip(&out).enumerate() {
                let (es, ec) = v.sin_cos();
                assert!(
                    (sin - es).abs() < 1e-14 && (cos - ec).abs() < 1e-14,
                    "x[{i}] = {v}: ({sin}, {cos}) vs ({es}, {ec})"
                );
                if i % RESYNC == 0 {
                    assert_eq!((sin, cos), (es, ec), "x[{i}] is the library's");
                }
                let step = if i > 0 { v - x[i - 1] } else { 0.0 };
                if step.abs() > SHORT {
                    assert_eq!((sin, cos), (es, ec), "x[{i}] after a long step");
                }
            }
        }
        assert_eq!(sin_cos_along(std::iter::empty()).count(), 0);
    }

    #[test]
    fn the_short_series_is_exact_to_rounding() {
        for k in -100..=100 {
            let d = f64::from(k) * 0.0005;
            let (s, c) = short_sin_cos(d);
            assert!(
                (s - d.sin()).abs() <= 2.3e-16 * d.abs() && (c - d.cos()).abs() <= 2.3e-16,
                "d = {d}"
            );
        }
    }
}
