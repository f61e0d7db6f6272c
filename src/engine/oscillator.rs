//! The exact discrete map of a damped modal oscillator (docs/model.md (7.5)):
//! `e'' + 2ζω e' + ω² e = F(t)` advanced over one step `h` with F linear
//! between samples, the recursive form of the Duhamel integral (Nigam &
//! Jennings 1969). Unconditionally stable and exact for the interpolated
//! forcing, for any damping ratio ζ ≥ 0.

use nalgebra::{Matrix2, Vector2};

/// One mode's step map: `[e, e']_(i+1) = Φ [e, e']_i + γ0 F_i + γ1 F_(i+1)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Oscillator {
    /// Free response over one step (the state transition matrix).
    phi: Matrix2<f64>,
    /// Response to the forcing at the step's start.
    gamma0: Vector2<f64>,
    /// Response to the forcing at the step's end.
    gamma1: Vector2<f64>,
}

impl Oscillator {
    /// The map for natural frequency `omega` (rad/s, > 0), damping ratio
    /// `zeta` (≥ 0) and step `h_s` (s).
    pub(crate) fn new(omega: f64, zeta: f64, h_s: f64) -> Self {
        let h = h_s;
        let sigma = zeta * omega;
        let beta2 = omega * omega * (1.0 - zeta * zeta);
        // e^{-σh}·cos βh and e^{-σh}·sin(βh)/β, or their hyperbolic forms
        // when overdamped, written so that nothing overflows
        let (ec, es) = if (beta2 * h * h).abs() < 1e-10 {
            let e = (-sigma * h).exp();
            let z = beta2 * h * h;
            (e * (1.0 - z / 2.0), e * h * (1.0 - z / 6.0))
        } else if beta2 > 0.0 {
            let beta = beta2.sqrt();
            let e = (-sigma * h).exp();
            let (s, c) = (beta * h).sin_cos();
            (e * c, e * s / beta)
        } else {
            let r = (-beta2).sqrt();
            let lam1 = -omega / (zeta + (zeta * zeta - 1.0).sqrt()); // −σ + r, without cancellation
            let lam2 = -sigma - r;
            let (e1, e2) = ((lam1 * h).exp(), (lam2 * h).exp());
            ((e1 + e2) / 2.0, (e1 - e2) / (2.0 * r))
        };
        let phi = Matrix2::new(ec + sigma * es, es, -omega * omega * es, ec - sigma * es);
        // For forcing F0 + (F1 − F0) t/h the particular solution is
        // e_p(t) = e_p0 + v_p t, with v_p = (F1 − F0)/(ω² h) and
        // e_p0 = F0/ω² − 2ζ/ω³ · (F1 − F0)/h. The step maps the homogeneous
        // part (e − e_p0, e' − v_p) by Φ and adds e_p(h), v_p.
        let w2 = omega * omega;
        let ramp = 2.0 * zeta / (omega * w2);
        let particular_start = |f0: f64, f1: f64| -> Vector2<f64> {
            Vector2::new(f0 / w2 - ramp * (f1 - f0) / h, (f1 - f0) / (w2 * h))
        };
        let step_of = |f0: f64, f1: f64| {
            let start = particular_start(f0, f1);
            let end = Vector2::new(start[0] + start[1] * h, start[1]);
            end - phi * start
        };
        Oscillator {
            phi,
            gamma0: step_of(1.0, 0.0),
            gamma1: step_of(0.0, 1.0),
        }
    }

    /// Advance `state = (e, e')` one step under forcing going linearly from
    /// `f0` to `f1`.
    #[inline]
    pub(crate) fn step(&self, state: Vector2<f64>, f0: f64, f1: f64) -> Vector2<f64> {
        self.phi * state + self.gamma0 * f0 + self.gamma1 * f1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The Duhamel integral done the slow way: the free response of the
    /// initial state plus the convolution of the piecewise-linear forcing
    /// with the impulse response, by a fine trapezoidal rule.
    fn duhamel(omega: f64, zeta: f64, dt: f64, x0: f64, v0: f64, f: &[f64]) -> Vec<f64> {
        let wd = omega * (1.0 - zeta * zeta).sqrt();
        let impulse = |t: f64| (-zeta * omega * t).exp() * (wd * t).sin() / wd;
        let free = |t: f64| {
            let e = (-zeta * omega * t).exp();
            e * (x0 * (wd * t).cos() + (v0 + zeta * omega * x0) / wd * (wd * t).sin())
        };
        let force = |t: f64| {
            let i = ((t / dt).floor() as usize).min(f.len() - 2);
            let s = t / dt - i as f64;
            f[i] * (1.0 - s) + f[i + 1] * s
        };
        (0..f.len())
            .map(|i| {
                let t = i as f64 * dt;
                let m = 400 * i.max(1);
                let d = t / m as f64;
                let conv: f64 = (0..=m)
                    .map(|j| {
                        let tau = j as f64 * d;
                        let w = if j == 0 || j == m { 0.5 } else { 1.0 };
                        w * impulse(t - tau) * force(tau)
                    })
                    .sum::<f64>()
                    * d;
                free(t) + conv
            })
            .collect()
    }

    #[test]
    fn recursion_equals_the_duhamel_integral() {
        let (omega, zeta, dt) = (7.0, 0.05, 0.05);
        let f: Vec<f64> = (0..40)
            .map(|i| (i as f64 * 0.3).sin() + 0.1 * i as f64)
            .collect();
        let exact = duhamel(omega, zeta, dt, 0.02, -0.1, &f);
        let o = Oscillator::new(omega, zeta, dt);
        let mut s = Vector2::new(0.02, -0.1);
        for i in 1..f.len() {
            s = o.step(s, f[i - 1], f[i]);
            assert!((s[0] - exact[i]).abs() < 1e-6, "sample {i}");
        }
    }

    #[test]
    fn a_static_start_under_constant_force_stays_put() {
        for zeta in [0.0, 0.02, 0.7, 1.0, 1.0 + 1e-9, 3.0, 100.0] {
            let (w, h) = (10.0, 0.01);
            let s = Oscillator::new(w, zeta, h).step(Vector2::new(0.5 / (w * w), 0.0), 0.5, 0.5);
            assert!(
                (s[0] - 0.5 / (w * w)).abs() < 1e-15 && s[1].abs() < 1e-14,
                "zeta {zeta}"
            );
        }
    }

    #[test]
    fn undamped_free_vibration_is_a_cosine() {
        let o = Oscillator::new(3.0, 0.0, 0.1);
        let mut s = Vector2::new(1.0, 0.0);
        for _ in 0..100 {
            s = o.step(s, 0.0, 0.0);
        }
        assert!((s[0] - 30f64.cos()).abs() < 1e-12 && (s[1] + 3.0 * 30f64.sin()).abs() < 1e-11);
    }

    #[test]
    fn a_ramp_is_followed_exactly_once_transients_are_matched() {
        // F = t: the particular solution e = t/ω² − 2ζ/ω³, e' = 1/ω², which
        // the map must carry exactly for any ζ, including overdamped
        for zeta in [0.0, 0.3, 1.0, 5.0] {
            let (w, h) = (4.0, 0.02);
            let o = Oscillator::new(w, zeta, h);
            let ramp = 2.0 * zeta / w.powi(3);
            let mut s = Vector2::new(-ramp, 1.0 / (w * w));
            for i in 1..200 {
                let (t0, t1) = ((i - 1) as f64 * h, i as f64 * h);
                s = o.step(s, t0, t1);
                let err = (s[0] - (t1 / (w * w) - ramp)).abs();
                assert!(err < 1e-12, "zeta {zeta}: {err:e} at step {i}");
            }
        }
    }
}
