//! The exact discrete map of a damped modal oscillator (docs/model.md (7.5), (7.5s)):
//! `e'' + 2ζω e' + ω² e = F(t)` advanced over one step `h` with F linear
//! between samples, the recursive form of the Duhamel integral (Nigam &
//! Jennings 1969). Unconditionally stable and exact for the interpolated
//! forcing, for any damping ratio ζ ≥ 0.

use nalgebra::{Matrix2, Matrix4, Vector2};

/// The most halvings of the step [`Oscillator::by_series`] makes: enough for
/// any finite ωh(1 + 2ζ) to come to 4 at most (f64 ends below 2^1024).
const MAX_HALVINGS: i32 = 1023;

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
    /// `zeta` (≥ 0) and step `h_s` (s), finite (the parameters' ranges
    /// bound ωh(1 + 2ζ) by about 1e22, docs/model.md "Ranges").
    ///
    /// The closed form (7.5) serves a long step of a mode damped at most
    /// critically; the series every other: a short step, where the closed
    /// form cancels, and an overdamped mode, whose hyperbolic terms cancel
    /// in the closed form as ζ grows (to 1/(2ζ²) of their size).
    pub(crate) fn new(omega: f64, zeta: f64, h_s: f64) -> Self {
        if omega * h_s < 1.0 || zeta > 1.0 {
            Self::by_series(omega, zeta, h_s)
        } else {
            Self::closed_form(omega, zeta, h_s)
        }
    }

    /// The map in closed form: the free response, plus the particular
    /// solution of the linear forcing. Its forcing columns are differences
    /// of terms of size 1/(ω²) that cancel to size h²: accurate for ωh of
    /// order 1 and more, not for a short step.
    fn closed_form(omega: f64, zeta: f64, h_s: f64) -> Self {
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

    /// The map as the exponential of the oscillator with its forcing as two
    /// more states, `z = (e, e'/ω, F/ω², F'/ω³)`, `z' = ω A z` with
    /// `A = [[0, 1, 0, 0], [−1, −2ζ, 1, 0], [0, 0, 0, 1], [0, 0, 0, 0]]`
    /// (F' constant over the step; docs/model.md (7.5s)): exp(ωh A) by its
    /// Taylor series after halving the step until ωh(1 + 2ζ) ≤ 1/2, then
    /// squaring back. Every
    /// term is computed directly, so nothing cancels for a short step; the
    /// squarings carry the free response and the forcing's columns apart
    /// (the map is block triangular), each to rounding of its own size.
    /// At most [`MAX_HALVINGS`] halvings.
    fn by_series(omega: f64, zeta: f64, h_s: f64) -> Self {
        let a = Matrix4::new(
            0.0,
            1.0,
            0.0,
            0.0, //
            -1.0,
            -2.0 * zeta,
            1.0,
            0.0, //
            0.0,
            0.0,
            0.0,
            1.0, //
            0.0,
            0.0,
            0.0,
            0.0,
        );
        // ωh (1 + 2ζ) bounds the norm of ωh A; a finite size needs at most
        // 1023 halvings to come to 4 or less: a bound of the loop below
        let size = omega * h_s * (1.0 + 2.0 * zeta);
        let halvings = (size / 0.5).log2().ceil().clamp(0.0, MAX_HALVINGS as f64) as i32;
        let x = a * (omega * h_s / 2f64.powi(halvings));
        // D = exp(x) − I: Σ x^k / k! for k = 1 to 20 (the first left out is
        // below (1/2)^21 / 21!), squared back as (I + D)² − I = D (2I + D),
        // so that a step whose map is near I keeps its small part exact
        let (mut term, mut d) = (Matrix4::<f64>::identity(), Matrix4::<f64>::zeros());
        for k in 1..=20 {
            term = term * x / k as f64;
            d += term;
        }
        let two = Matrix4::<f64>::identity() * 2.0;
        for _ in 0..halvings {
            d = d * (two + d);
        }
        let exp = Matrix4::<f64>::identity() + d;
        // back to (e, e', F, F'): e'/ω, F/ω², F'/ω³ scale rows and columns
        let scale = [1.0, omega, omega * omega, omega * omega * omega];
        let at = |r: usize, c: usize| exp[(r, c)] * scale[r] / scale[c];
        // F' = (F1 − F0)/h: F0 enters through column 2 less column 3 / h.
        // Column 2 is −D's column 0 (e = F/ω², e' = 0 is a steady state:
        // exp (1, 0, 1, 0)ᵀ = (1, 0, 1, 0)ᵀ), taken so that a constant
        // force is held exactly, as by the closed form
        let (c2, c3) = (
            Vector2::new(-d[(0, 0)], -d[(1, 0)] * omega) / (omega * omega),
            Vector2::new(at(0, 3), at(1, 3)) / h_s,
        );
        Oscillator {
            phi: Matrix2::new(at(0, 0), at(0, 1), at(1, 0), at(1, 1)),
            gamma0: c2 - c3,
            gamma1: c3,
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

    /// Duhamel's integral by brute force: the free response plus
    /// ∫ h(t − τ) F(τ) dτ with F linear between samples, each step
    /// subdivided and integrated by Simpson's rule. O(samples²).
    fn duhamel(omega: f64, zeta: f64, dt: f64, x0: f64, v0: f64, f: &[f64]) -> Vec<f64> {
        let wd = omega * (1.0 - zeta * zeta).sqrt();
        let impulse = |t: f64| (-zeta * omega * t).exp() * (wd * t).sin() / wd;
        let free = |t: f64| {
            let e = (-zeta * omega * t).exp();
            x0 * e * ((wd * t).cos() + zeta * omega / wd * (wd * t).sin()) + v0 * impulse(t)
        };
        let forcing = |tau: f64| {
            let k = ((tau / dt).floor() as usize).min(f.len() - 2);
            let s = tau / dt - k as f64;
            f[k] * (1.0 - s) + f[k + 1] * s
        };
        let sub = 256; // Simpson panels per step (even)
        (0..f.len())
            .map(|i| {
                let t = i as f64 * dt;
                let mut integral = 0.0;
                for k in 0..i {
                    let (a, hh) = (k as f64 * dt, dt / sub as f64);
                    let g = |tau: f64| impulse(t - tau) * forcing(tau);
                    let mut acc = g(a) + g(a + dt);
                    for j in 1..sub {
                        acc += g(a + j as f64 * hh) * if j % 2 == 1 { 4.0 } else { 2.0 };
                    }
                    integral += acc * hh / 3.0;
                }
                free(t) + integral
            })
            .collect()
    }

    /// The exact step by another route: for a short step the Taylor series
    /// in time of the solution itself (its derivatives from the equation),
    /// else the two roots λ of s² + 2ζωs + ω² in complex arithmetic with
    /// `∫ e^{λ(h−τ)} F(τ) dτ` from φ1 = (eˣ − 1)/x, φ2 = (eˣ − 1 − x)/x².
    fn reference(omega: f64, zeta: f64, h: f64, x0: f64, v0: f64, f0: f64, f1: f64) -> [f64; 2] {
        use nalgebra::Complex;
        if omega * h * (1.0 + 2.0 * zeta) < 0.05 {
            let mut d = vec![x0, v0];
            let f = |k: usize| match k {
                0 => f0,
                1 => (f1 - f0) / h,
                _ => 0.0,
            };
            for k in 0..40 {
                d.push(f(k) - 2.0 * zeta * omega * d[k + 1] - omega * omega * d[k]);
            }
            let (mut e, mut v, mut pow) = (0.0, 0.0, 1.0);
            for k in 0..40 {
                e += d[k] * pow;
                v += d[k + 1] * pow;
                pow *= h / (k + 1) as f64;
            }
            return [e, v];
        }
        let c = |re: f64, im: f64| Complex::new(re, im);
        let (l1, l2) = if zeta > 1.0 {
            let l2 = -omega * (zeta + (zeta * zeta - 1.0).sqrt());
            (c(omega * omega / l2, 0.0), c(l2, 0.0))
        } else {
            let b = omega * (1.0 - zeta * zeta).sqrt();
            (c(-zeta * omega, b), c(-zeta * omega, -b))
        };
        let phi = |x: Complex<f64>| -> [Complex<f64>; 2] {
            if x.norm() < 0.1 {
                let (mut p1, mut p2, mut t) = (c(0.0, 0.0), c(0.0, 0.0), c(1.0, 0.0));
                for n in 0..30 {
                    p1 += t / (1..=n + 1).map(|i| i as f64).product::<f64>();
                    p2 += t / (1..=n + 2).map(|i| i as f64).product::<f64>();
                    t *= x;
                }
                [p1, p2]
            } else {
                let e = x.exp();
                [(e - 1.0) / x, (e - 1.0 - x) / (x * x)]
            }
        };
        let (e1, e2) = ((l1 * h).exp(), (l2 * h).exp());
        let dl = l1 - l2;
        let free_e = ((l1 * e2 - l2 * e1) * x0 + (e1 - e2) * v0) / dl;
        let free_v = (l1 * l2 * (e2 - e1) * x0 + (l1 * e1 - l2 * e2) * v0) / dl;
        let forced = |l: Complex<f64>| {
            let [p1, p2] = phi(l * h);
            (p1 - p2) * f0 * h + p2 * f1 * h
        };
        let (g1, g2) = (forced(l1), forced(l2));
        let e = free_e + (g1 - g2) / dl;
        let v = free_v + (l1 * g1 - l2 * g2) / dl;
        [e.re, v.re]
    }

    #[test]
    fn every_step_the_ranges_allow_is_exact_to_rounding() {
        // ω from 1e-7 to 3e16 rad/s and h from 1e-8 to 250 s (the ranges'
        // ends), ζ from 0 to 100; each column of the map against the
        // reference, on the scale of its size (s = min(h, 1/ω))
        for omega in [1e-7, 1.0, 55.5, 1e4, 3e7, 3e16] {
            for h in [1e-8, 1e-5, 1e-3, 0.1, 250.0] {
                for zeta in [0.0, 0.02, 0.5, 0.98, 1.02, 3.0, 10.0, 100.0] {
                    let o = Oscillator::new(omega, zeta, h);
                    let st = h.min(1.0 / omega);
                    let inputs = [
                        ([1.0, 0.0, 0.0, 0.0], [1.0, omega * omega * st]),
                        ([0.0, 1.0, 0.0, 0.0], [st, 1.0]),
                        ([0.0, 0.0, 1.0, 0.0], [st * st, st]),
                        ([0.0, 0.0, 0.0, 1.0], [st * st, st]),
                    ];
                    for ([x0, v0, f0, f1], scale) in inputs {
                        let got = o.step(Vector2::new(x0, v0), f0, f1);
                        let want = reference(omega, zeta, h, x0, v0, f0, f1);
                        for r in 0..2 {
                            let err = (got[r] - want[r]).abs() / scale[r];
                            assert!(
                                err < 1e-8,
                                "ω {omega:e} h {h:e} ζ {zeta} input {:?} row {r}: {} vs {} ({err:e})",
                                [x0, v0, f0, f1],
                                got[r],
                                want[r]
                            );
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn a_heavily_damped_mode_creeps_to_the_quasi_static_response() {
        // ζ = 100: under a constant force the response rises monotonically
        // to F/ω² at the slow rate ω/(2ζ), never past it
        let (w, zeta, h, f) = (55.5, 100.0, 1e-3, 2.0);
        let o = Oscillator::new(w, zeta, h);
        let (mut s, mut last) = (Vector2::new(0.0, 0.0), 0.0);
        for _ in 0..200_000 {
            s = o.step(s, f, f);
            assert!(
                s[0] >= last && s[0] <= f / (w * w) * (1.0 + 1e-12),
                "{}",
                s[0]
            );
            last = s[0];
        }
        // 200 s is 55 time constants 2ζ/ω = 3.6 s
        assert!((s[0] - f / (w * w)).abs() < 1e-12 * f / (w * w), "{}", s[0]);
    }

    #[test]
    fn recursion_equals_the_duhamel_integral() {
        // a step of ωh = 0.37 (the closed form) and one of 0.037 (the series)
        for dt in [0.01, 0.001] {
            let (omega, zeta) = (37.0, 0.02);
            let f: Vec<f64> = (0..120)
                .map(|i| {
                    let t = i as f64 * dt * 10.0 / (dt * 1000.0);
                    (3.0 * t).sin() + if i > 50 { 2.0 } else { 0.0 }
                })
                .collect();
            let reference = duhamel(omega, zeta, dt, 1e-3, -0.02, &f);
            let scale = reference.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            let o = Oscillator::new(omega, zeta, dt);
            let mut s = Vector2::new(1e-3, -0.02);
            for i in 1..f.len() {
                s = o.step(s, f[i - 1], f[i]);
                let err = (s[0] - reference[i]).abs();
                assert!(err < 1e-9 * scale, "dt {dt} sample {i}: {err:e} of {scale}");
            }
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
    fn the_series_and_the_closed_form_agree_where_both_are_accurate() {
        for zeta in [0.0, 0.02, 0.7, 1.0, 3.0, 100.0] {
            for wh in [0.3, 0.6, 0.99] {
                let (omega, h) = (50.0, wh / 50.0);
                let (a, b) = (
                    Oscillator::by_series(omega, zeta, h),
                    Oscillator::closed_form(omega, zeta, h),
                );
                let close = |x: f64, y: f64, scale: f64| (x - y).abs() <= 1e-12 * scale;
                for r in 0..2 {
                    for c in 0..2 {
                        let scale = a.phi.abs().max().max(1.0);
                        assert!(
                            close(a.phi[(r, c)], b.phi[(r, c)], scale),
                            "zeta {zeta} wh {wh} phi"
                        );
                    }
                    let scale = a.gamma0.abs().max() + a.gamma1.abs().max();
                    assert!(
                        close(a.gamma0[r], b.gamma0[r], scale),
                        "zeta {zeta} wh {wh} gamma0"
                    );
                    assert!(
                        close(a.gamma1[r], b.gamma1[r], scale),
                        "zeta {zeta} wh {wh} gamma1"
                    );
                }
            }
        }
    }

    #[test]
    fn a_short_step_carries_a_ramp_exactly() {
        // a million samples over 2 s on the paper's first mode, light and
        // heavy damping: F = t has the particular solution
        // e = t/ω² − 2ζ/ω³, e' = 1/ω², which every step must carry
        for zeta in [0.02, 100.0] {
            let (w, h) = (55.5, 2e-6);
            let o = Oscillator::new(w, zeta, h);
            let ramp = 2.0 * zeta / w.powi(3);
            let mut s = Vector2::new(-ramp, 1.0 / (w * w));
            for i in 1..2000 {
                let (t0, t1) = ((i - 1) as f64 * h, i as f64 * h);
                s = o.step(s, t0, t1);
                let want = t1 / (w * w) - ramp;
                assert!(
                    (s[0] - want).abs() <= 1e-12 * ramp.max(1.0 / (w * w)),
                    "zeta {zeta}: {} vs {want}",
                    s[0]
                );
            }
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
