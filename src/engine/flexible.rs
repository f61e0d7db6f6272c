//! One Asada pass (docs/model.md §7–§8): a root-moment history M_b(t) drives
//! the beam's elastic coordinates e_n, the deflection W is rebuilt on the
//! basis of [`BeamModel`], and the flexible terms of the joint equations are
//! read off six integrals of W.

use super::beam::{BeamModel, Residual};
use super::moment_rates::{rates, ContactRuns};
use super::oscillator::Oscillator;
use super::trajectory::JointState;
use super::trig::ArmTrig;
use crate::params::Initial;
use nalgebra::Vector2;

/// The joint states and angle functions at one sample that the beam and the
/// flexible torque terms need.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct ArmSample {
    /// Joint 1: θ1 (rad), θ1' (rad/s), θ1'' (rad/s²).
    pub q1: JointState,
    /// Joint 2 (the chord): θ2, θ2', θ2''.
    pub q2: JointState,
    /// The sines and cosines of θ1, θ2 and D = θ2 − θ1.
    pub trig: ArmTrig,
}

impl ArmSample {
    /// The beam's distributed load over density (7.1), m/s²:
    /// `f/ρ2 = −[g cos θ2 + l1 (θ1'' cos D + θ1'² sin D)]`, for link 1 of
    /// length `l1` (m) under gravity `gravity` (m/s²).
    pub(crate) fn load_over_density(&self, l1: f64, gravity: f64) -> f64 {
        let (q1, t) = (&self.q1, &self.trig);
        -(gravity * t.cos2 + l1 * (q1.ddtheta * t.cos_d + q1.dtheta * q1.dtheta * t.sin_d))
    }
}

/// What the beam equation is driven by at one sample (docs/model.md (7.1),
/// (7.3)).
#[derive(Debug, Clone, Copy, PartialEq)]
struct BeamDrive {
    /// Distributed load over density, `f/ρ2 = −[g cos θ2 + l1(θ1'' cos D +
    /// θ1'² sin D)]`, m/s² (7.1).
    load: f64,
    /// θ2'', rad/s².
    ddtheta2: f64,
    /// Root moment M_b, N·m.
    root_moment: f64,
}

/// The six integrals of W over the beam that the joint equations need
/// (docs/model.md (8.4), on the basis (8.5)).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct BeamIntegrals {
    /// ∫ρ2 W dx, kg·m.
    pub w: f64,
    /// ∫ρ2 W_t dx, kg·m/s.
    pub w_t: f64,
    /// ∫ρ2 W_tt dx, kg·m/s².
    pub w_tt: f64,
    /// ∫ρ2 x W_tt dx, kg·m²/s².
    pub x_w_tt: f64,
    /// ∫ρ2 W² dx, kg·m.
    pub w_w: f64,
    /// ∫ρ2 W W_t dx, kg·m/s.
    pub w_w_t: f64,
}

/// The flexible terms added to the rigid generalised forces, N·m:
/// `E1_flex = E1 + e1`, `E2_flex = E2 + e2` (docs/model.md (8.1), (8.2)).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct FlexTerms {
    /// Added to E1, N·m.
    pub e1: f64,
    /// Added to E2, N·m.
    pub e2: f64,
}

/// The constants of one pass.
pub(crate) struct Pass<'a> {
    /// The beam's modes and basis.
    pub beam: &'a BeamModel,
    /// One exact step map per mode.
    pub oscillators: &'a [Oscillator],
    /// Modal damping ratio ζ.
    pub zeta: f64,
    /// The beam's initial state.
    pub initial: Initial,
    /// For `Initial::Gravity`: the load over density (m/s²) and the root
    /// moment (N·m) with the joints at rest in the start pose.
    pub at_rest: (f64, f64),
    /// Sample step, s.
    pub h_s: f64,
    /// Link 1 length, m.
    pub l1: f64,
    /// g, m/s².
    pub gravity: f64,
    /// The same beam with fewer modes, whose correction the pass gathers
    /// alongside its own (docs/model.md §9, convergence in N); None for no
    /// such check.
    pub fewer: Option<Fewer>,
}

/// The beam truncated to its first `modes` modes: the modal oscillators are
/// independent of N, so a run with fewer modes has the same e_n for n ≤
/// `modes`, and only the boundary shapes (orthogonalised to fewer modes)
/// differ.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Fewer {
    /// How many modes, ≤ N.
    pub modes: usize,
    /// The shifting method's boundary shapes on `modes` modes (None for
    /// assumed modes).
    pub residual: Option<Residual>,
}

/// What a pass carries from one sample to the next.
#[derive(Debug, Clone)]
pub(crate) struct Carried {
    /// (e_n, e_n') of each mode at the sample stepped last.
    state: Vec<Vector2<f64>>,
    /// The modal forcing F_n of the sample stepped last.
    forcing_before: Vec<f64>,
    /// θ2 at the first sample, rad: the shifting method measures θ2 from
    /// its start (docs/model.md §7).
    theta2_start: f64,
    /// The largest correction of the companion with fewer modes, N·m.
    fewer_correction: f64,
}

impl Carried {
    /// The elastic coordinates e_n of the sample stepped last.
    pub(crate) fn elastic(&self) -> impl Iterator<Item = f64> + '_ {
        self.state.iter().map(|s| s[0])
    }
}

impl Pass<'_> {
    /// Nothing stepped yet.
    pub(crate) fn start(&self) -> Carried {
        let n_modes = self.beam.modes.len();
        Carried {
            state: vec![Vector2::zeros(); n_modes],
            forcing_before: vec![0.0; n_modes],
            theta2_start: 0.0,
            fewer_correction: 0.0,
        }
    }

    /// Step the pass to sample `i` (the one after the sample stepped last;
    /// 0 first) of the arm's state `sample`, with root moment `root_moment`
    /// (N·m) and its rates `(M_b', M_b'')` (N·m/s, N·m/s²; (7.11), asked
    /// for with the shifting method only). Returns the sample's flexible
    /// terms; its elastic coordinates are [`Carried::elastic`].
    #[inline]
    pub(crate) fn step(
        &self,
        carried: &mut Carried,
        i: usize,
        sample: &ArmSample,
        root_moment: f64,
        rates: impl FnOnce() -> (f64, f64),
    ) -> FlexTerms {
        if i == 0 {
            carried.theta2_start = sample.q2.theta;
        }
        let drive = BeamDrive {
            load: sample.load_over_density(self.l1, self.gravity),
            ddtheta2: sample.q2.ddtheta,
            root_moment,
        };
        // the modes the companion with fewer modes keeps (none past N)
        let kept = self.fewer.map_or(usize::MAX, |f| f.modes);
        let mut integrals = BeamIntegrals::default();
        // the companion's integrals: those of its first `kept` modes
        let mut partial = BeamIntegrals::default();
        let (state, forcing_before) = (&mut carried.state, &mut carried.forcing_before);
        for (n, mode) in self.beam.modes.iter().enumerate() {
            // (7.3) F_n = (f/ρ2) P_n − X_n θ2'' + φ_n'(0) M_b
            let force =
                drive.load * mode.p - mode.x * drive.ddtheta2 + mode.dphi0 * drive.root_moment;
            state[n] = if i == 0 {
                initial_state(self.initial, mode.omega, force, || {
                    let (load, moment) = self.at_rest;
                    load * mode.p + mode.dphi0 * moment
                })
            } else {
                self.oscillators[n].step(state[n], forcing_before[n], force)
            };
            forcing_before[n] = force;
            let (e, de) = (state[n][0], state[n][1]);
            // the oscillator equation itself gives e_n''
            let dde = force - 2.0 * self.zeta * mode.omega * de - mode.omega * mode.omega * e;
            // (8.5) on the modes: mass vector P, moment vector X, Gram I
            integrals.w += mode.p * e;
            integrals.w_t += mode.p * de;
            integrals.w_tt += mode.p * dde;
            integrals.x_w_tt += mode.x * dde;
            integrals.w_w += e * e;
            integrals.w_w_t += e * de;
            if n + 1 == kept {
                partial = integrals;
            }
        }
        if let Some(r) = &self.beam.residual {
            // (7.10), (8.6) the boundary shapes ã, b̃ with coefficients θ̃2 and M_b
            // (7.11) M_b' and M_b'' within the sample's run of one contact state
            let (mb_t, mb_tt) = rates();
            let c = [
                Vector2::new(sample.q2.theta - carried.theta2_start, drive.root_moment),
                Vector2::new(sample.q2.dtheta, mb_t),
                Vector2::new(sample.q2.ddtheta, mb_tt),
            ];
            add_boundary_shapes(&mut integrals, r, &c);
            if let Some(r) = self.fewer.as_ref().and_then(|f| f.residual.as_ref()) {
                add_boundary_shapes(&mut partial, r, &c);
            }
        }
        if self.fewer.is_some() {
            let t = flex_terms(self.l1, self.gravity, sample, &partial);
            carried.fewer_correction = carried
                .fewer_correction
                .max((t.e1 + t.e2).abs())
                .max(t.e2.abs());
        }
        flex_terms(self.l1, self.gravity, sample, &integrals)
    }

    /// With [`Pass::fewer`], the largest flexible correction `max(|e1 +
    /// e2|, |e2|)` (N·m) of the beam with fewer modes under the same root
    /// moment over the samples stepped.
    pub(crate) fn fewer_correction(&self, carried: &Carried) -> Option<f64> {
        self.fewer.map(|_| carried.fewer_correction)
    }

    /// Run the pass over the samples of `arm` with root moment `root_moment`
    /// (N·m per sample) and the normal contact force of each sample
    /// `force_n` (N; its runs with and without force are those of (7.11)).
    /// Writes the elastic coordinates (N per sample, row
    /// per sample) into `elastic` and hands each sample's flexible terms to
    /// `emit`. Returns, with [`Pass::fewer`], the largest flexible
    /// correction `max(|e1 + e2|, |e2|)` (N·m) of the beam with fewer modes
    /// under the same root moment.
    pub(crate) fn run(
        &self,
        arm: impl Iterator<Item = ArmSample>,
        root_moment: &[f64],
        force_n: &[f64],
        elastic: &mut Vec<f64>,
        mut emit: impl FnMut(usize, FlexTerms),
    ) -> Option<f64> {
        elastic.clear();
        elastic.reserve(root_moment.len() * self.beam.modes.len());
        let mut carried = self.start();
        let mut runs = ContactRuns::new(force_n, root_moment.len());
        for (i, sample) in arm.enumerate().take(root_moment.len()) {
            let rates = || {
                let run = runs.run_of(i);
                let piece = root_moment.get(run.clone()).unwrap_or(&[]);
                rates(piece, i - run.start, self.h_s)
            };
            let terms = self.step(&mut carried, i, &sample, root_moment[i], rates);
            elastic.extend(carried.elastic());
            emit(i, terms);
        }
        self.fewer_correction(&carried)
    }
}

/// The state `(e, e')` (coordinate and its rate per second) at the first
/// sample of one mode of angular frequency `omega` (rad/s) whose modal
/// forcing there is `force` (docs/model.md (7.6)), for either pass:
/// `Initial::Static` the static equilibrium `force/ω²`, `Initial::Rest`
/// zero, `Initial::Gravity` the equilibrium `at_rest()/ω²` under the
/// forcing with the joints at rest in the start pose (evaluated only then).
pub(crate) fn initial_state(
    initial: Initial,
    omega: f64,
    force: f64,
    at_rest: impl FnOnce() -> f64,
) -> Vector2<f64> {
    match initial {
        Initial::Static => Vector2::new(force / (omega * omega), 0.0),
        Initial::Rest => Vector2::zeros(),
        Initial::Gravity => Vector2::new(at_rest() / (omega * omega), 0.0),
    }
}

/// Add to `w` the shares (8.6) of the boundary shapes `r`, with
/// coefficients `c = [(θ̃2, M_b), (θ2', M_b'), (θ2'', M_b'')]` (rad, N·m and
/// their rates).
fn add_boundary_shapes(w: &mut BeamIntegrals, r: &Residual, c: &[Vector2<f64>; 3]) {
    let [c, c_t, c_tt] = c;
    w.w += r.mass.dot(c);
    w.w_t += r.mass.dot(c_t);
    w.w_tt += r.mass.dot(c_tt);
    w.x_w_tt += r.moment.dot(c_tt);
    w.w_w += c.dot(&(r.gram * c));
    w.w_w_t += c.dot(&(r.gram * c_t));
}

/// The flexible terms of E1 and E2 from the beam integrals (docs/model.md
/// (8.1), (8.2)), for link 1 of length `l1` (m) under gravity `gravity`
/// (m/s²).
pub(crate) fn flex_terms(l1: f64, gravity: f64, s: &ArmSample, w: &BeamIntegrals) -> FlexTerms {
    let (d1, dd1) = (s.q1.dtheta, s.q1.ddtheta);
    let (d2, dd2) = (s.q2.dtheta, s.q2.ddtheta);
    let (sd, cd) = (s.trig.sin_d, s.trig.cos_d);
    // (8.1) l1 ∫ρ2 [(W_tt − W θ2'²) cos D − (W θ2'' + 2 W_t θ2') sin D]
    let e1 = l1 * ((w.w_tt - w.w * d2 * d2) * cd - (w.w * dd2 + 2.0 * w.w_t * d2) * sd);
    // (8.2) ∫ρ2 [W² θ2'' + 2 W W_t θ2' + x W_tt + l1 W (θ1'² cos D − θ1'' sin D) − g W sin θ2]
    let e2 = w.w_w * dd2 + 2.0 * w.w_w_t * d2 + w.x_w_tt + l1 * w.w * (d1 * d1 * cd - dd1 * sd)
        - gravity * w.w * s.trig.sin2;
    FlexTerms { e1, e2 }
}
