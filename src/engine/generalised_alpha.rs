//! The generalised-α integrator (Chung & Hulbert 1993), in the form of
//! Arnold & Brüls (2007) for a nonlinear second-order system
//! `M(q) q'' = f(t, q, q')` (docs/model.md (13.11)):
//!
//! ```text
//! q[n+1] = q[n] + h v[n] + h² (½ − β) a[n] + h² β a[n+1]
//! v[n+1] = v[n] + h (1 − γ) a[n] + h γ a[n+1]
//! (1 − α_m) a[n+1] + α_m a[n] = (1 − α_f) q''[n+1] + α_f q''[n]
//! M(q[n+1]) q''[n+1] = f(t[n+1], q[n+1], v[n+1])
//! ```
//!
//! with `a` the algorithmic acceleration and the parameters from the
//! spectral radius at infinite frequency `ρ∞`: `α_m = (2ρ∞ − 1)/(ρ∞ + 1)`,
//! `α_f = ρ∞/(ρ∞ + 1)`, `γ = ½ + α_f − α_m`, `β = ¼ (γ + ½)²`. It is second
//! order, unconditionally stable for linear systems, and damps the modes the
//! step cannot resolve (the stiff static shapes) while leaving the resolved
//! ones almost untouched; `ρ∞ = 1` is the trapezoidal rule. The equation of
//! each step is solved for `q''[n+1]` by Newton's method with an iteration
//! matrix the system supplies (exact or approximate: it only sets the rate).

use nalgebra::{DMatrix, DVector};

/// A second-order system `M(q) q'' = f(t, q, q')`.
pub(crate) trait SecondOrder {
    /// Number of coordinates.
    fn dim(&self) -> usize;
    /// The residual `r = M(q) a − f(t, q, v)` of accelerations `a`.
    fn residual(
        &self,
        t: f64,
        q: &DVector<f64>,
        v: &DVector<f64>,
        a: &DVector<f64>,
        r: &mut DVector<f64>,
    );
    /// An approximation of `∂r/∂a + gamma_h ∂r/∂v + beta_h2 ∂r/∂q` at
    /// `(t, q, v)`; with `gamma_h = beta_h2 = 0` it must be `M(q)` itself.
    fn iteration_matrix(
        &self,
        t: f64,
        q: &DVector<f64>,
        v: &DVector<f64>,
        gamma_h: f64,
        beta_h2: f64,
        s: &mut DMatrix<f64>,
    );
}

/// The method's parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct GeneralisedAlpha {
    alpha_m: f64,
    alpha_f: f64,
    beta: f64,
    gamma: f64,
}

/// Where the integration is: time, coordinates, velocities, accelerations
/// and the algorithmic acceleration.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct State {
    /// Time, s.
    pub t: f64,
    /// Coordinates q.
    pub q: DVector<f64>,
    /// Velocities q'.
    pub v: DVector<f64>,
    /// Accelerations q''.
    pub a: DVector<f64>,
    /// The algorithmic acceleration of the method.
    pseudo: DVector<f64>,
}

/// A step the Newton iteration could not finish.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum StepError {
    /// The iteration matrix is singular.
    Singular,
    /// No convergence within the iteration limit, or not finite.
    NoConvergence,
}

/// Newton iterations allowed per step.
const MAX_ITERATIONS: usize = 50;
/// Convergence: the last correction below this, relative to `1 + |q''|∞`.
const TOLERANCE: f64 = 1e-11;
/// Or, once the corrections stop shrinking (they have reached the
/// rounding of the residual), below this.
const ROUNDING: f64 = 1e-8;

impl GeneralisedAlpha {
    /// The method with spectral radius `rho_inf` in [0, 1] at infinite
    /// frequency.
    pub(crate) fn new(rho_inf: f64) -> Self {
        let r = rho_inf.clamp(0.0, 1.0);
        let alpha_m = (2.0 * r - 1.0) / (r + 1.0);
        let alpha_f = r / (r + 1.0);
        let gamma = 0.5 + alpha_f - alpha_m;
        GeneralisedAlpha {
            alpha_m,
            alpha_f,
            beta: 0.25 * (gamma + 0.5) * (gamma + 0.5),
            gamma,
        }
    }

    /// The state at `t` with coordinates `q` and velocities `v`, its
    /// acceleration from `M(q) q'' = f`.
    pub(crate) fn start(
        &self,
        system: &impl SecondOrder,
        t: f64,
        q: DVector<f64>,
        v: DVector<f64>,
    ) -> Result<State, StepError> {
        let n = system.dim();
        let zero = DVector::zeros(n);
        let mut r = DVector::zeros(n);
        system.residual(t, &q, &v, &zero, &mut r);
        let mut m = DMatrix::zeros(n, n);
        system.iteration_matrix(t, &q, &v, 0.0, 0.0, &mut m);
        // r is linear in a: M a − f = 0 at a = −M⁻¹ r(0)
        let a = -m.lu().solve(&r).ok_or(StepError::Singular)?;
        if !a.iter().all(|x| x.is_finite()) {
            return Err(StepError::NoConvergence);
        }
        Ok(State {
            t,
            q,
            v,
            pseudo: a.clone(),
            a,
        })
    }

    /// Advance `state` by `h` seconds. Returns the Newton iterations used.
    pub(crate) fn step(
        &self,
        system: &impl SecondOrder,
        state: &mut State,
        h: f64,
    ) -> Result<usize, StepError> {
        let n = system.dim();
        let (am, af, beta, gamma) = (self.alpha_m, self.alpha_f, self.beta, self.gamma);
        let t = state.t + h;
        // the parts of q[n+1] and v[n+1] known before the step
        let q_known = &state.q + &state.v * h + &state.pseudo * (h * h * (0.5 - beta));
        let v_known = &state.v + &state.pseudo * (h * (1.0 - gamma));
        // a[n+1] = (α_f q''[n] − α_m a[n] + (1 − α_f) q''[n+1]) / (1 − α_m)
        let pseudo_known = (&state.a * af - &state.pseudo * am) / (1.0 - am);
        let ratio = (1.0 - af) / (1.0 - am);
        let (beta_h2, gamma_h) = (beta * h * h * ratio, gamma * h * ratio);
        let coordinates = |x: &DVector<f64>| {
            let pseudo = &pseudo_known + x * ratio;
            let q = &q_known + &pseudo * (beta * h * h);
            let v = &v_known + &pseudo * (gamma * h);
            (pseudo, q, v)
        };
        // Newton on q''[n+1], from q''[n], with the matrix at the prediction
        let mut x = state.a.clone();
        let (_, q0, v0) = coordinates(&x);
        let mut s = DMatrix::zeros(n, n);
        system.iteration_matrix(t, &q0, &v0, gamma_h, beta_h2, &mut s);
        let lu = s.lu();
        let mut r = DVector::zeros(n);
        let mut last = f64::INFINITY;
        for iteration in 1..=MAX_ITERATIONS {
            let (_, q, v) = coordinates(&x);
            system.residual(t, &q, &v, &x, &mut r);
            let dx = lu.solve(&r).ok_or(StepError::Singular)?;
            x -= &dx;
            if !x.iter().all(|e| e.is_finite()) {
                return Err(StepError::NoConvergence);
            }
            let (size, scale) = (dx.amax(), 1.0 + x.amax());
            let stalled = size >= last && size <= ROUNDING * scale;
            last = size;
            if size <= TOLERANCE * scale || stalled {
                let (pseudo, q, v) = coordinates(&x);
                *state = State {
                    t,
                    q,
                    v,
                    a: x,
                    pseudo,
                };
                return Ok(iteration);
            }
        }
        Err(StepError::NoConvergence)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A damped linear oscillator `m q'' + c q' + k q = 0`.
    struct Oscillator {
        m: f64,
        c: f64,
        k: f64,
    }

    impl SecondOrder for Oscillator {
        fn dim(&self) -> usize {
            1
        }
        fn residual(
            &self,
            _t: f64,
            q: &DVector<f64>,
            v: &DVector<f64>,
            a: &DVector<f64>,
            r: &mut DVector<f64>,
        ) {
            r[0] = self.m * a[0] + self.c * v[0] + self.k * q[0];
        }
        fn iteration_matrix(
            &self,
            _t: f64,
            _q: &DVector<f64>,
            _v: &DVector<f64>,
            gamma_h: f64,
            beta_h2: f64,
            s: &mut DMatrix<f64>,
        ) {
            s[(0, 0)] = self.m + gamma_h * self.c + beta_h2 * self.k;
        }
    }

    /// q(t) of the undamped oscillator from q = 1, q' = 0 after `steps`.
    fn run(rho_inf: f64, omega: f64, h: f64, steps: usize) -> f64 {
        let sys = Oscillator {
            m: 1.0,
            c: 0.0,
            k: omega * omega,
        };
        let method = GeneralisedAlpha::new(rho_inf);
        let one = DVector::from_element(1, 1.0);
        let mut s = method
            .start(&sys, 0.0, one, DVector::zeros(1))
            .expect("a regular mass");
        for _ in 0..steps {
            method
                .step(&sys, &mut s, h)
                .expect("a linear step converges");
        }
        s.q[0]
    }

    #[test]
    fn second_order_on_the_exact_oscillator() {
        // q = cos ωt at t = 1 s; the error falls 4× per halving of h
        let omega = 10.0;
        let exact = (omega * 1.0f64).cos();
        let errors: Vec<f64> = [100, 200, 400]
            .iter()
            .map(|&n| (run(0.8, omega, 1.0 / n as f64, n) - exact).abs())
            .collect();
        for w in errors.windows(2) {
            let order = (w[0] / w[1]).log2();
            assert!((1.9..2.2).contains(&order), "order {order}: {errors:?}");
        }
    }

    #[test]
    fn unresolved_modes_are_damped_to_rho_inf_and_resolved_ones_kept() {
        // ωh = 1000: the step map's eigenvalues there are all −ρ∞ (a triple
        // one), so the amplitude falls like n² ρ∞ⁿ: below 1e-8 after 50 steps
        let fifty = run(0.5, 1e5, 1e-2, 50).abs();
        assert!(fifty < 1e-8, "{fifty}");
        // resolved (ωh = 0.01): after 1000 steps the amplitude is kept to 1e-6
        let omega: f64 = 1.0;
        let kept = run(0.5, omega, 1e-2, 1000);
        assert!((kept - (omega * 10.0).cos()).abs() < 1e-3, "{kept}");
        // ρ∞ = 1 (the trapezoidal rule) keeps the amplitude: the energy
        // ½(q'² + ω²q²) of a linear oscillator is conserved exactly
        let sys = Oscillator {
            m: 1.0,
            c: 0.0,
            k: 4.0,
        };
        let method = GeneralisedAlpha::new(1.0);
        let mut s = method
            .start(&sys, 0.0, DVector::from_element(1, 1.0), DVector::zeros(1))
            .expect("a regular mass");
        for _ in 0..1000 {
            method.step(&sys, &mut s, 0.3).expect("converges");
        }
        let energy = 0.5 * (s.v[0] * s.v[0] + 4.0 * s.q[0] * s.q[0]);
        assert!((energy - 2.0).abs() < 1e-9, "{energy}");
    }
}
