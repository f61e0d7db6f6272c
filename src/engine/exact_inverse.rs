//! The exact inverse by stable inversion (docs/model.md §14,
//! `flex.inverse = "exact"`, with the hub on the root slope): the motor
//! torques under which the chord follows its path exactly.
//!
//! With the joints prescribed, the θ2 row of the equations of motion (13.8)
//! gives the motor torque, and put into the beam's rows it removes τ2 and
//! the hub:
//!
//! ```text
//! (14.1) τ2 = τ2_rigid + M2cᵀ c'' + κ (m·c) + θ2'' c·c + 2 θ2' c·c',
//!        κ = l1 (θ1'² cos D − θ1'' sin D) − g sin θ2
//! (14.2) Mz c'' + C c' + K c = Q0(t) + β'(0) [κ m·c + θ2'' c·c + 2 θ2' c·c'] + θ2'² c,
//!        Mz = Mcc − β'(0) M2cᵀ
//! ```
//!
//! with `Q0` the forcing (13.6) with `τ2_rigid` as motor torque. These zero
//! dynamics are unstable (a real pair ±70.8 s⁻¹ for the paper's arm), so
//! they are integrated by stable, non-causal inversion (14.3): in the
//! eigenbasis of `A = [[0, s I], [−Mz⁻¹K/s, −Mz⁻¹C]]` (`x = (c, c'/s)`,
//! `x' = A x + b`), the modes with `Re λ > 0` run backward in time from
//! their equilibrium at the end of the window, the others forward from
//! theirs at its start, each step exact for `b` cubic between samples (the
//! Lagrange cubic through the four samples around the step). The small
//! bracket of (14.2) is taken by a fixed point from `c = 0`. The joints rest
//! outside [0, T]; the torques act over [−T_pre, T + T_post].

use super::eigen::{self, EigenError};
use super::flexible::{ArmSample, FlexTerms};
use super::root_model::{zero_dynamics_mass, RootBasis};
use super::root_pass::RootPass;
use super::SolveError;
use nalgebra::{Complex, DMatrix, DVector};

/// What the window may leave out (docs/model.md §14): the slowest unstable
/// mode's part of the torques before −T_pre, relative to its value at the
/// motion's start, at most this. The window then costs the forward check's
/// chord less than the sampling does (about 1e-6 rad).
pub const WINDOW_TOLERANCE: f64 = 1e-6;

/// The window is chosen so that the slowest unstable mode decays by
/// [`WINDOW_TOLERANCE`] across it: `T_pre = WINDOW_DECAYS / λ`, with
/// `WINDOW_DECAYS = ln(1/WINDOW_TOLERANCE)`.
pub const WINDOW_DECAYS: f64 = 13.815_510_557_964_274;
/// Fixed-point iterations allowed for the bracket of (14.2).
const MAX_ITERATIONS: usize = 60;
/// Successive iterations whose change grows (above [`ROUNDING`]) after
/// which the fixed point is taken to diverge: a contraction shrinks its
/// change at every round, and the paper's cases settle in 9.
const GROWING: usize = 3;
/// The fixed point has converged when the coefficients change by less
/// than this, relative to their largest magnitude,
const CONVERGED: f64 = 1e-13;
/// or once the changes stop shrinking (they have reached the rounding of
/// the sums) below this.
const ROUNDING: f64 = 1e-10;

type C64 = Complex<f64>;

/// The linear part of the zero dynamics (14.2) in the eigenbasis of A.
#[derive(Debug, Clone)]
pub(crate) struct ZeroDynamics {
    /// Number of basis coefficients k.
    k: usize,
    /// `Mz⁻¹`.
    mz_inv: DMatrix<f64>,
    /// K, the beam's stiffness.
    stiffness: DMatrix<f64>,
    /// C, the beam's damping.
    damping: DMatrix<f64>,
    /// The eigenvalues λ of A, 1/s.
    pub lambda: Vec<C64>,
    /// The eigenvectors of A, column j for `lambda[j]`.
    vectors: DMatrix<C64>,
    /// `V⁻¹ [0; I/s]`: the modal forcing of a beam load g is
    /// `V⁻¹ [0; Mz⁻¹ g / s]`, this times `Mz⁻¹ g`.
    load_to_modes: DMatrix<C64>,
    /// The rate scale s of the state `x = (c, c'/s)`, 1/s: it balances A
    /// (`s = sqrt|Mz⁻¹K|`), whose entries would otherwise span ω², so that
    /// its eigenvectors come out accurate for stiff links too.
    rate_scale: f64,
}

/// Why the exact inverse could not be computed.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ExactError {
    /// The fixed point of the bracket did not converge within
    /// its 60 iterations, or came to a coefficient that is not
    /// finite.
    #[error(
        "the fixed point of the bracket of (14.2) does not converge: the deflection is not small"
    )]
    NoConvergence,
    /// The basis, `Mz` or the eigenvalues of the zero dynamics could not be
    /// computed.
    #[error("{0}")]
    Eigen(#[from] EigenError),
    /// The eigenvectors of the zero dynamics are not independent (a repeated
    /// eigenvalue), or inverse iteration did not reach them.
    #[error("the eigenvectors of its zero dynamics are not independent")]
    DependentEigenvectors,
}

impl ZeroDynamics {
    /// The zero dynamics of `basis` with hub inertia `ih2`, tip inertia
    /// `tip_inertia` (kg·m²) and modal damping ratio `zeta`.
    pub(crate) fn new(
        basis: &RootBasis,
        ih2: f64,
        tip_inertia: f64,
        zeta: f64,
    ) -> Result<Self, ExactError> {
        let k = basis.omega.len();
        let m2c = basis.hub_coupling(ih2, tip_inertia);
        let mz = zero_dynamics_mass(&basis.mass, &basis.slope_root, &m2c);
        eigen::finite(&mz, "zero dynamics' mass")?;
        let mz_inv = mz.try_inverse().ok_or(EigenError::Singular {
            what: "zero dynamics' mass",
        })?;
        let damping = basis.damping(zeta);
        // A in the state (c, c'/s): [[0, s I], [−Mz⁻¹K/s, −Mz⁻¹C]]
        let stiff = -&mz_inv * &basis.stiffness;
        let rate_scale = stiff.norm().sqrt().max(1.0);
        let mut a = DMatrix::zeros(2 * k, 2 * k);
        a.view_mut((0, k), (k, k)).fill_with_identity();
        a.view_mut((0, k), (k, k)).scale_mut(rate_scale);
        a.view_mut((k, 0), (k, k)).copy_from(&(stiff / rate_scale));
        a.view_mut((k, k), (k, k)).copy_from(&(-&mz_inv * &damping));
        let lambda = eigen::complex_eigenvalues(&a, "zero dynamics")?;
        let vectors = eigenvectors(&a, &lambda).ok_or(ExactError::DependentEigenvectors)?;
        let inverse = vectors
            .clone()
            .try_inverse()
            .ok_or(ExactError::DependentEigenvectors)?;
        let load_to_modes = inverse.columns(k, k).map(|x| x / rate_scale);
        Ok(ZeroDynamics {
            k,
            mz_inv,
            stiffness: basis.stiffness.clone(),
            damping,
            lambda,
            vectors,
            load_to_modes,
            rate_scale,
        })
    }

    /// The smallest positive real part of an eigenvalue, 1/s: the slowest
    /// unstable mode (None if none is unstable).
    pub(crate) fn slowest_unstable(&self) -> Option<f64> {
        self.lambda
            .iter()
            .filter(|l| unstable(**l))
            .map(|l| l.re)
            .min_by(f64::total_cmp)
    }
}

/// True for an eigenvalue that must run backward in time.
fn unstable(l: C64) -> bool {
    l.re > 1e-9 * l.norm()
}

/// The eigenvectors of `a` for its eigenvalues `lambda`, by inverse
/// iteration on `a − μ I` with μ next to each eigenvalue, three solves each
/// (a fixed count); None if they are not independent (a repeated
/// eigenvalue) or not finite.
fn eigenvectors(a: &DMatrix<f64>, lambda: &[C64]) -> Option<DMatrix<C64>> {
    let n = a.nrows();
    let ac = a.map(|x| C64::new(x, 0.0));
    let mut v = DMatrix::<C64>::zeros(n, n);
    for (j, &l) in lambda.iter().enumerate() {
        let shift = l + C64::new(1e-10 * l.norm().max(1.0), 1e-10 * l.norm().max(1.0));
        let lu = (&ac - DMatrix::<C64>::identity(n, n) * shift).lu();
        // a start with a share of every direction
        let mut x = DVector::<C64>::from_fn(n, |i, _| C64::new(1.0, 0.1 * (i + 1) as f64));
        for _ in 0..3 {
            x = lu.solve(&x)?;
            let norm = x.norm();
            if !(norm.is_finite() && norm > 0.0) {
                return None;
            }
            x /= C64::new(norm, 0.0);
        }
        v.set_column(j, &x);
    }
    // a check: A V = V Λ, to rounding of A
    let lambdas = DMatrix::from_diagonal(&DVector::from_column_slice(lambda));
    let residual = (&ac * &v - &v * lambdas).norm();
    (residual <= 1e-8 * a.norm()).then_some(v)
}

/// `φ_k(x) = Σ_n xⁿ/(n + k)!` for k = 1..=4 (`φ_0 = e^x`,
/// `φ_(k+1) = (φ_k − 1/k!)/x`): by series near 0, by the recursion
/// elsewhere (stable there, as it divides by |x| ≥ ½).
fn phis(x: C64) -> [C64; 4] {
    let one = C64::new(1.0, 0.0);
    if x.norm() < 0.5 {
        let mut out = [C64::new(0.0, 0.0); 4];
        for (k, phi) in out.iter_mut().enumerate() {
            // Σ xⁿ/(n + k + 1)!
            let mut term = one / factorial(k + 1);
            for n in 0..24 {
                *phi += term;
                term = term * x / (n + k + 2) as f64;
            }
        }
        out
    } else {
        let mut phi = x.exp();
        let mut out = [phi; 4];
        for (k, slot) in out.iter_mut().enumerate() {
            phi = (phi - one / factorial(k)) / x;
            *slot = phi;
        }
        out
    }
}

fn factorial(k: usize) -> f64 {
    (1..=k).map(|i| i as f64).product()
}

/// One mode's exact step over h (14.3) for a forcing cubic on the
/// interval, `β(σ) = Σ_m a_m σ^m` with `σ = s/h` (the Lagrange cubic
/// through four samples):
///
/// ```text
/// forward:  z(t+h) = e^{λh} z(t) + h Σ_m a_m ∫₀¹ e^{λh(1−u)} u^m du,   ∫ = m! φ_(m+1)(λh)
/// backward: z(t) = e^{−λh} z(t+h) − h Σ_m a_m ∫₀¹ e^{−λh u} u^m du
/// ```
///
/// and, with `y = −λh`, `∫₀¹ e^{y u} u^m du = Σ_j C(m, j) (−1)^j j! φ_(j+1)(y)`
/// (the substitution u → 1 − u), so that nothing overflows in either
/// direction.
#[derive(Debug, Clone, Copy)]
struct ModeStep {
    decay: C64,
    /// The weights of a_0 … a_3 (times h).
    weights: [C64; 4],
}

impl ModeStep {
    fn new(l: C64, h: f64) -> Self {
        let fact = [1.0, 1.0, 2.0, 6.0];
        if unstable(l) {
            let y = -l * h;
            let phi = phis(y);
            let binomial = [
                [1.0, 0.0, 0.0, 0.0],
                [1.0, 1.0, 0.0, 0.0],
                [1.0, 2.0, 1.0, 0.0],
                [1.0, 3.0, 3.0, 1.0],
            ];
            let mut weights = [C64::new(0.0, 0.0); 4];
            for (m, w) in weights.iter_mut().enumerate() {
                for j in 0..=m {
                    let sign = if j % 2 == 0 { 1.0 } else { -1.0 };
                    *w += phi[j] * (binomial[m][j] * sign * fact[j] * h);
                }
            }
            ModeStep {
                decay: y.exp(),
                weights,
            }
        } else {
            let x = l * h;
            let phi = phis(x);
            ModeStep {
                decay: x.exp(),
                weights: [0, 1, 2, 3].map(|m| phi[m] * (fact[m] * h)),
            }
        }
    }

    /// `Σ_m weight_m a_m` for the cubic through `b[−1], b[0], b[1], b[2]`
    /// (the interval from b[0] to b[1]).
    fn forcing(&self, b: [C64; 4]) -> C64 {
        let [bm, b0, b1, b2] = b;
        let a = [
            b0,
            -bm / 3.0 - b0 / 2.0 + b1 - b2 / 6.0,
            (bm + b1) / 2.0 - b0,
            (b2 - bm) / 6.0 + (b0 - b1) / 2.0,
        ];
        self.weights.iter().zip(a).map(|(w, a)| w * a).sum()
    }
}

/// The exact inverse over the samples of a window.
pub(crate) struct ExactPass<'a> {
    /// The root model's pass, for the basis and the joint terms (13.7).
    pub root: &'a RootPass<'a>,
    /// The zero dynamics of its basis.
    pub zero: &'a ZeroDynamics,
    /// Sample step, s.
    pub h_s: f64,
    /// When to stop part-way: looked at before each iteration.
    pub stop: &'a super::Stop,
}

impl ExactPass<'_> {
    /// The beam load of (14.2) at sample `s` for coefficients `c`, `c_t`
    /// with the rigid motor torque `tau2_rigid` (N·m), into `g` (no
    /// allocation).
    fn load_into(
        &self,
        s: &ArmSample,
        tau2_rigid: f64,
        c: &DVector<f64>,
        c_t: &DVector<f64>,
        g: &mut DVector<f64>,
    ) {
        let r = self.root;
        let b = r.basis;
        let (d1, dd1, d2, dd2) = (s.q1.dtheta, s.q1.ddtheta, s.q2.dtheta, s.q2.ddtheta);
        let load = s.load_over_density(r.l1, r.gravity);
        let t = &s.trig;
        let kappa = r.l1 * (d1 * d1 * t.cos_d - dd1 * t.sin_d) - r.gravity * t.sin2;
        let bracket = kappa * b.mass_vector.dot(c) + dd2 * c.dot(c) + 2.0 * d2 * c.dot(c_t);
        // Q0 (13.6) with τ2_rigid, the bracket through the hub, and W θ2'²
        g.copy_from(&b.mass_vector);
        *g *= load;
        g.axpy(-dd2, &b.moment_vector, 1.0);
        g.axpy(tau2_rigid - r.ih2 * dd2 + bracket, &b.slope_root, 1.0);
        g.axpy(-(r.tip_inertia * dd2), &b.slope_tip, 1.0);
        g.axpy(d2 * d2, c, 1.0);
    }

    /// Run over `samples` with the rigid τ2 of each: writes the basis
    /// coefficients (one row of k per sample) into `coefficients` and hands
    /// each sample's flexible terms to `emit`. Returns the fixed-point
    /// iterations used.
    pub(crate) fn run(
        &self,
        samples: &[ArmSample],
        tau2_rigid: &[f64],
        coefficients: &mut Vec<f64>,
        mut emit: impl FnMut(usize, FlexTerms),
    ) -> Result<usize, SolveError> {
        let z = self.zero;
        let (k, n) = (z.k, samples.len().min(tau2_rigid.len()));
        let steps: Vec<ModeStep> = z
            .lambda
            .iter()
            .map(|&l| ModeStep::new(l, self.h_s))
            .collect();
        let (re_v, im_v) = (z.vectors.map(|x| x.re), z.vectors.map(|x| x.im));
        // every buffer sized once: a column per sample (c, c'; the modal
        // forcing and state), and one sample's load, Mz⁻¹ g, c, c', c''
        let mut c = DMatrix::<f64>::zeros(k, n);
        let mut c_t = DMatrix::<f64>::zeros(k, n);
        let mut modal = DMatrix::<C64>::zeros(2 * k, n);
        let mut state = DMatrix::<C64>::zeros(2 * k, n);
        let (mut g, mut y, mut x) = (DVector::zeros(k), DVector::zeros(k), DVector::zeros(2 * k));
        let (mut ci, mut cti, mut ctti) = (DVector::zeros(k), DVector::zeros(k), DVector::zeros(k));
        let (mut iterations, mut last_change, mut growing) = (0, f64::INFINITY, 0);
        loop {
            self.stop.check()?;
            iterations += 1;
            // the modal forcing β_i = V⁻¹ [0; Mz⁻¹ g_i]
            for i in 0..n {
                ci.copy_from(&c.column(i));
                cti.copy_from(&c_t.column(i));
                self.load_into(&samples[i], tau2_rigid[i], &ci, &cti, &mut g);
                y.gemv(1.0, &z.mz_inv, &g, 0.0);
                let mut beta = modal.column_mut(i);
                beta.fill(C64::new(0.0, 0.0));
                for (q, &yq) in y.iter().enumerate() {
                    for (b, v) in beta.iter_mut().zip(z.load_to_modes.column(q).iter()) {
                        *b += v * yq;
                    }
                }
            }
            for (j, (&l, step)) in z.lambda.iter().zip(&steps).enumerate() {
                if n == 0 {
                    break;
                }
                // the forcing of mode j at four samples around the interval
                // [i, i + 1]; the window's ends are at rest, so beyond them
                // the forcing stays at its end value
                let around = |i: usize| {
                    let at = |k: isize| modal[(j, k.clamp(0, n as isize - 1) as usize)];
                    let i = i as isize;
                    [at(i - 1), at(i), at(i + 1), at(i + 2)]
                };
                if unstable(l) {
                    state[(j, n - 1)] = -modal[(j, n - 1)] / l;
                    for i in (0..n - 1).rev() {
                        state[(j, i)] = step.decay * state[(j, i + 1)] - step.forcing(around(i));
                    }
                } else {
                    state[(j, 0)] = -modal[(j, 0)] / l;
                    for i in 1..n {
                        state[(j, i)] =
                            step.decay * state[(j, i - 1)] + step.forcing(around(i - 1));
                    }
                }
            }
            // x = Re(V z) = Re V Re z − Im V Im z; a coefficient that is
            // not finite ends it
            let (mut change, mut size, mut finite) = (0.0f64, 0.0f64, true);
            for i in 0..n {
                x.fill(0.0);
                for (j, zj) in state.column(i).iter().enumerate() {
                    x.axpy(zj.re, &re_v.column(j), 1.0);
                    x.axpy(-zj.im, &im_v.column(j), 1.0);
                }
                finite &= x.iter().all(|v| v.is_finite());
                let (new_c, new_ct) = (x.rows(0, k), x.rows(k, k));
                let before = c.column(i);
                let moved = new_c.iter().zip(before.iter());
                change = moved.fold(change, |m, (a, b)| m.max((a - b).abs()));
                size = size.max(new_c.amax());
                c.column_mut(i).copy_from(&new_c);
                c_t.column_mut(i).copy_from(&new_ct);
                c_t.column_mut(i).scale_mut(z.rate_scale);
            }
            if !(finite && change.is_finite() && size.is_finite()) {
                return Err(SolveError::ExactInverse(ExactError::NoConvergence));
            }
            let scale = size.max(f64::MIN_POSITIVE);
            let stalled = change >= last_change && change <= ROUNDING * scale;
            growing = if change > last_change { growing + 1 } else { 0 };
            last_change = change;
            if change <= CONVERGED * scale || stalled {
                break;
            }
            if iterations == MAX_ITERATIONS || growing == GROWING {
                return Err(SolveError::ExactInverse(ExactError::NoConvergence));
            }
        }
        coefficients.clear();
        coefficients.reserve(n * k);
        for i in 0..n {
            ci.copy_from(&c.column(i));
            cti.copy_from(&c_t.column(i));
            // c'' from (14.2) itself: Mz⁻¹ (g − C c' − K c)
            self.load_into(&samples[i], tau2_rigid[i], &ci, &cti, &mut g);
            g.gemv(-1.0, &z.damping, &cti, 1.0);
            g.gemv(-1.0, &z.stiffness, &ci, 1.0);
            ctti.gemv(1.0, &z.mz_inv, &g, 0.0);
            coefficients.extend(ci.iter());
            emit(i, self.root.terms(&samples[i], &ci, &cti, &ctti));
        }
        Ok(iterations)
    }
}
