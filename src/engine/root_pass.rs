//! Asada's one pass with the hub on the root slope (docs/model.md §13): the
//! rigid τ2 drives the coupled hub and beam, `M c'' + C c' + K c = Q(t)`,
//! solved in its own modes, each with §7's exact oscillator; the flexible
//! joint terms are §8's plus the hub's and the tip inertia's shares.
//!
//! ```text
//! Q = (f/ρ2) ∫ρ2 β − θ2'' ∫ρ2 x β + β'(0) (τ2 − ih2 θ2'') − tip_inertia β'(l2) θ2''
//! E2_flex(root) = E2_flex(8.2) + ih2 W_xtt(0) + tip_inertia W_xtt(l2)
//! ```

use super::flexible::{flex_terms, initial_state, ArmSample, BeamIntegrals, FlexTerms};
use super::oscillator::Oscillator;
use super::root_model::RootBasis;
use crate::params::Initial;
use nalgebra::{DVector, Vector2};

/// The constants of a root-model pass.
pub(crate) struct RootPass<'a> {
    /// The basis and its coupled modes.
    pub basis: &'a RootBasis,
    /// One exact step map per coupled mode.
    pub oscillators: &'a [Oscillator],
    /// Modal damping ratio ζ (on the coupled modes).
    pub zeta: f64,
    /// The beam's initial state.
    pub initial: Initial,
    /// For `Initial::Gravity`: the load over density (m/s²) and the motor
    /// torque τ2 (N·m) with the joints at rest in the start pose.
    pub at_rest: (f64, f64),
    /// Link 1 length, m.
    pub l1: f64,
    /// g, m/s².
    pub gravity: f64,
    /// Hub inertia of joint 2, kg·m².
    pub ih2: f64,
    /// Tip rotary inertia, kg·m².
    pub tip_inertia: f64,
}

impl<'a> RootPass<'a> {
    /// The pass of `p`'s arm on `basis`, with one oscillator per coupled
    /// mode and the state at rest `at_rest` (load over density, m/s², and
    /// τ2, N·m) for `Initial::Gravity`.
    pub(crate) fn new(
        p: &crate::params::Params,
        basis: &'a RootBasis,
        oscillators: &'a [Oscillator],
        at_rest: (f64, f64),
    ) -> Self {
        let arm = &p.arm;
        RootPass {
            basis,
            oscillators,
            zeta: p.flex.damping_ratio,
            initial: p.flex.initial,
            at_rest,
            l1: arm.l1,
            gravity: arm.gravity,
            ih2: arm.ih2_used(),
            tip_inertia: arm.tip_inertia,
        }
    }

    /// Run the pass over the samples of `arm` with the motor torque `tau2`
    /// (the rigid τ2, N·m per sample). Writes the basis coefficients c (one
    /// row of N + 2 per sample) into `coefficients` and hands each sample's
    /// flexible terms to `emit`. Returns the largest flexible correction
    /// `max(|e1 + e2|, |e2|)` (N·m) of the same pass on the lowest
    /// [`RootPass::fewer_modes`] coupled modes alone (docs/model.md §9): the
    /// coupled modes are independent oscillators, so this is the pass with
    /// its two highest modes left out.
    pub(crate) fn run(
        &self,
        arm: impl Iterator<Item = ArmSample>,
        tau2: &[f64],
        coefficients: &mut Vec<f64>,
        mut emit: impl FnMut(usize, FlexTerms),
    ) -> f64 {
        let b = self.basis;
        let k = b.omega.len();
        coefficients.clear();
        coefficients.reserve(tau2.len() * k);
        // (η_k, η_k') of each coupled mode and its forcing f = Vᵀ Q before
        let mut state = vec![Vector2::zeros(); k];
        let mut forcing_before = DVector::zeros(k);
        // the vectors of one sample, reused
        let (mut q, mut forcing) = (DVector::zeros(k), DVector::zeros(k));
        let (mut eta, mut eta_t, mut eta_tt) =
            (DVector::zeros(k), DVector::zeros(k), DVector::zeros(k));
        let (mut c, mut c_t, mut c_tt) = (DVector::zeros(k), DVector::zeros(k), DVector::zeros(k));
        // the same on the lowest coupled modes alone
        let kept = self.fewer_modes();
        let (mut f, mut f_t, mut f_tt) = (DVector::zeros(k), DVector::zeros(k), DVector::zeros(k));
        let mut fewer_correction = 0.0f64;
        for (i, s) in arm.enumerate().take(tau2.len()) {
            let load = s.load_over_density(self.l1, self.gravity);
            let dd2 = s.q2.ddtheta;
            // (13.6) the generalised forces on the basis, then on the modes
            q.copy_from(&b.mass_vector);
            q *= load;
            q.axpy(-dd2, &b.moment_vector, 1.0);
            q.axpy(tau2[i] - self.ih2 * dd2, &b.slope_root, 1.0);
            q.axpy(-self.tip_inertia * dd2, &b.slope_tip, 1.0);
            forcing.gemv_tr(1.0, &b.modes, &q, 0.0);
            for m in 0..k {
                let omega = b.omega[m];
                state[m] = if i == 0 {
                    initial_state(self.initial, omega, forcing[m], || {
                        // Q with the joints at rest: the load and τ2 alone
                        let (load, torque) = self.at_rest;
                        let q_rest = &b.mass_vector * load + &b.slope_root * torque;
                        b.modes.column(m).dot(&q_rest)
                    })
                } else {
                    self.oscillators[m].step(state[m], forcing_before[m], forcing[m])
                };
                let (e, de) = (state[m][0], state[m][1]);
                eta[m] = e;
                eta_t[m] = de;
                eta_tt[m] = forcing[m] - 2.0 * self.zeta * omega * de - omega * omega * e;
            }
            forcing_before.copy_from(&forcing);
            // c = V η and its rates
            c.gemv(1.0, &b.modes, &eta, 0.0);
            c_t.gemv(1.0, &b.modes, &eta_t, 0.0);
            c_tt.gemv(1.0, &b.modes, &eta_tt, 0.0);
            coefficients.extend(c.iter());
            emit(i, self.terms(&s, &c, &c_t, &c_tt));
            // c less the highest modes' share, V_m η_m for m ≥ kept
            f.copy_from(&c);
            f_t.copy_from(&c_t);
            f_tt.copy_from(&c_tt);
            for m in kept..k {
                let v = b.modes.column(m);
                f.axpy(-eta[m], &v, 1.0);
                f_t.axpy(-eta_t[m], &v, 1.0);
                f_tt.axpy(-eta_tt[m], &v, 1.0);
            }
            let t = self.terms(&s, &f, &f_t, &f_tt);
            fewer_correction = fewer_correction.max((t.e1 + t.e2).abs()).max(t.e2.abs());
        }
        fewer_correction
    }

    /// How many of the coupled modes, lowest first, the convergence check
    /// keeps: all but the two highest.
    pub(crate) fn fewer_modes(&self) -> usize {
        self.basis.omega.len().saturating_sub(2)
    }

    /// The flexible terms of E1 and E2 at sample `s` of the coefficients
    /// `c` and their rates: (8.1), (8.2) on the basis, plus (13.7).
    pub(crate) fn terms(
        &self,
        s: &ArmSample,
        c: &DVector<f64>,
        c_t: &DVector<f64>,
        c_tt: &DVector<f64>,
    ) -> FlexTerms {
        let b = self.basis;
        // (8.4) on the ρ-orthonormal basis: ∫ρ2 W² = |c|²
        let integrals = BeamIntegrals {
            w: b.mass_vector.dot(c),
            w_t: b.mass_vector.dot(c_t),
            w_tt: b.mass_vector.dot(c_tt),
            x_w_tt: b.moment_vector.dot(c_tt),
            w_w: c.dot(c),
            w_w_t: c.dot(c_t),
        };
        let mut terms = flex_terms(self.l1, self.gravity, s, &integrals);
        // (13.7) the hub's and the tip inertia's shares of E2
        terms.e2 += self.ih2 * b.slope_root.dot(c_tt) + self.tip_inertia * b.slope_tip.dot(c_tt);
        terms
    }
}
