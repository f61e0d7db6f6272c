//! The physics of docs/model.md, as a pure function of [`Params`]: no I/O,
//! no globals, no allocation inside the per-sample loops (buffers are sized
//! once per solve and can be reused through [`Workspace`]).
//!
//! The pipeline follows the model's order: trajectories (§3), tip kinematics
//! (§4), contact (§5), rigid inverse dynamics (§6), the flexible link (§7),
//! flexible torques and Asada passes (§8), the deflection's peak (§10) and
//! the summary (§9).

pub mod arm_modes;
pub(crate) mod beam;
pub(crate) mod contact;
pub(crate) mod deflection;
pub mod eigen;
pub mod error;
pub mod exact_inverse;
pub(crate) mod flexible;
pub(crate) mod forward;
pub(crate) mod generalised_alpha;
pub(crate) mod kinematics;
pub(crate) mod oscillator;
pub mod outputs;
pub(crate) mod quadrature;
pub(crate) mod rigid;
pub(crate) mod root_model;
pub(crate) mod root_pass;
pub mod summary;
pub(crate) mod trajectory;
pub(crate) mod trig;

use crate::params::{Checked, HubModel, Params, Profile, MAX_BASIS};
use beam::BeamModel;
use contact::SurfaceModel;
use deflection::DeflectionGrid;
pub use error::SolveError;
use flexible::{ArmSample, FlexTerms, Pass};
use oscillator::Oscillator;
pub use outputs::{Output, OUTPUTS};
use rigid::RigidModel;
use std::f64::consts::TAU;
pub use summary::{
    beyond_motion, separations, separations_over, time_span, ExactWindow, FewerModes, ModeCheck,
    Peak, Summary, Verdict, WindowChoice, CONVERGENCE_FLOOR, CONVERGENCE_SHARE, VALIDITY_LIMIT,
};
use trajectory::{JointState, Motion};

/// The time series of a run, one entry per sample, SI units (docs/model.md
/// §10; [`OUTPUTS`] describes each).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Series {
    /// Time, s.
    pub t: Vec<f64>,
    /// Absolute angle of link 1, rad.
    pub theta1: Vec<f64>,
    /// Absolute angle of link 2's chord, rad.
    pub theta2: Vec<f64>,
    /// θ1', rad/s.
    pub dtheta1: Vec<f64>,
    /// θ2', rad/s.
    pub dtheta2: Vec<f64>,
    /// θ1'', rad/s².
    pub ddtheta1: Vec<f64>,
    /// θ2'', rad/s².
    pub ddtheta2: Vec<f64>,
    /// Tip x, m.
    pub tip_x: Vec<f64>,
    /// Tip y, m.
    pub tip_y: Vec<f64>,
    /// Gap in use, m (positive: in contact).
    pub gap: Vec<f64>,
    /// In contact (gap > 0).
    pub contact: Vec<bool>,
    /// Normal contact force, N.
    pub force_n: Vec<f64>,
    /// Contact force on the tip, x, N.
    pub force_x: Vec<f64>,
    /// Contact force on the tip, y, N.
    pub force_y: Vec<f64>,
    /// Rigid hub torque 1, N·m.
    pub tau1_rigid: Vec<f64>,
    /// Rigid hub torque 2, N·m.
    pub tau2_rigid: Vec<f64>,
    /// Flexible hub torque 1, N·m.
    pub tau1_flex: Vec<f64>,
    /// Flexible hub torque 2, N·m.
    pub tau2_flex: Vec<f64>,
    /// W(l2/2), m.
    pub w_mid: Vec<f64>,
    /// Signed deflection of largest magnitude along the beam, m.
    pub w_max: Vec<f64>,
    /// Wrist force `tip_mass (p̈ + g ŷ) − F`, x, N.
    pub wrist_x: Vec<f64>,
    /// Wrist force, y, N.
    pub wrist_y: Vec<f64>,
}

impl Series {
    /// Number of samples.
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// True when there are no samples.
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// Joint 1's state at sample `i`.
    pub(crate) fn joint1(&self, i: usize) -> JointState {
        JointState {
            theta: self.theta1[i],
            dtheta: self.dtheta1[i],
            ddtheta: self.ddtheta1[i],
        }
    }

    /// Joint 2's (the chord's) state at sample `i`.
    pub(crate) fn joint2(&self, i: usize) -> JointState {
        JointState {
            theta: self.theta2[i],
            dtheta: self.dtheta2[i],
            ddtheta: self.ddtheta2[i],
        }
    }

    fn resize(&mut self, n: usize) {
        for v in [
            &mut self.t,
            &mut self.theta1,
            &mut self.theta2,
            &mut self.dtheta1,
            &mut self.dtheta2,
            &mut self.ddtheta1,
            &mut self.ddtheta2,
            &mut self.tip_x,
            &mut self.tip_y,
            &mut self.gap,
            &mut self.force_n,
            &mut self.force_x,
            &mut self.force_y,
            &mut self.tau1_rigid,
            &mut self.tau2_rigid,
            &mut self.tau1_flex,
            &mut self.tau2_flex,
            &mut self.w_mid,
            &mut self.w_max,
            &mut self.wrist_x,
            &mut self.wrist_y,
        ] {
            // every column is overwritten by the solve: only the length matters
            v.resize(n, 0.0);
        }
        self.contact.resize(n, false);
    }
}

/// A run's results: the series, the summary, and what is needed to draw the
/// deflected beam at any sample.
#[derive(Debug, Clone, Default)]
pub struct Solution {
    /// Time series of docs/model.md §10 (and the wrist force).
    pub series: Series,
    /// Intervals, peaks, validity, Asada passes.
    pub summary: Summary,
    /// The beam model used (None when the flexible link is off or the hub
    /// turns with the root slope).
    pub(crate) beam: Option<BeamModel>,
    /// The basis of the hub-on-root model (docs/model.md §13), when in use.
    pub(crate) root: Option<root_model::RootBasis>,
    /// The elastic coordinates e_n of the returned pass, N per sample (row
    /// per sample).
    elastic: Vec<f64>,
    /// The root moment M_b of the returned pass, N·m per sample.
    root_moment: Vec<f64>,
}

impl Solution {
    /// The first output column and time (s) where the run is not finite, if
    /// any: parameters in range can still be beyond what f64 arithmetic
    /// carries, and such a run is refused ([`SolveError::NotFinite`]), not
    /// shown.
    fn first_non_finite(&self) -> Option<(&'static str, f64)> {
        let s = &self.series;
        OUTPUTS.iter().find_map(|o| {
            let i = (0..s.len()).find(|&i| !(o.read)(s, i).is_finite())?;
            Some((o.key, s.t.get(i).copied().unwrap_or(f64::NAN)))
        })
    }

    /// Write into `c` (of the basis' length) the basis coefficients of W at
    /// sample `i`: with the hub on the root slope, the row of `elastic`
    /// (docs/model.md (13.4)); else (docs/model.md (7.10)) the elastic
    /// coordinates, then for the shifting method θ2 − θ2(0) and M_b. Zeros
    /// past the last sample or with the flexible link off.
    fn coefficients_into(&self, i: usize, c: &mut [f64]) {
        c.fill(0.0);
        if self.root.is_some() {
            let k = c.len();
            if let Some(row) = self.elastic.get(i * k..(i + 1) * k) {
                c.copy_from_slice(row);
            }
            return;
        }
        let Some(beam) = &self.beam else { return };
        let n = beam.modes.len();
        let theta2 = &self.series.theta2;
        if let (Some(e), Some(th), Some(&th0), Some(&mb)) = (
            self.elastic.get(i * n..(i + 1) * n),
            theta2.get(i),
            theta2.first(),
            self.root_moment.get(i),
        ) {
            c[..n].copy_from_slice(e);
            if beam.residual.is_some() {
                c[n] = th - th0;
                c[n + 1] = mb;
            }
        }
    }

    /// Deflection W(x) (m) of link 2 at sample `i` and `x` m from the elbow; 0
    /// when the flexible link is off.
    pub fn deflection_at(&self, i: usize, x: f64) -> f64 {
        use deflection::Basis;
        let basis: &dyn Basis = match (&self.root, &self.beam) {
            (Some(r), _) => r,
            (None, Some(b)) => b,
            (None, None) => return 0.0,
        };
        // at most MAX_MODES sines or modes and two further shapes: no
        // allocation (a longer basis is refused when it is built)
        let mut c = [0.0; MAX_BASIS];
        let c = &mut c[..basis.basis_len()];
        self.coefficients_into(i, c);
        basis.deflection(c, x).w
    }

    /// §10 w_mid and w_max of every sample from its basis coefficients, on
    /// the grid of the basis in use.
    fn fill_deflections<B: deflection::Basis + Clone>(&mut self, grid: &DeflectionGrid<B>) {
        let (mut w_mid, mut w_max) = (
            std::mem::take(&mut self.series.w_mid),
            std::mem::take(&mut self.series.w_max),
        );
        grid.fill(|i, c| self.coefficients_into(i, c), &mut w_mid, &mut w_max);
        (self.series.w_mid, self.series.w_max) = (w_mid, w_max);
    }
}

/// Reusable buffers of the solver: pass one to [`solve_with`] to recompute
/// without reallocating.
#[derive(Debug, Default, Clone)]
pub struct Workspace {
    /// The angle functions of each sample, for the flexible pass.
    angles: Vec<Angles>,
}

/// Sines and cosines of the joint angles at one sample.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct Angles {
    sin1: f64,
    cos1: f64,
    sin2: f64,
    cos2: f64,
}

impl Angles {
    /// sin D and cos D of D = θ2 − θ1.
    fn d(&self) -> (f64, f64) {
        (
            self.sin2 * self.cos1 - self.cos2 * self.sin1,
            self.cos2 * self.cos1 + self.sin2 * self.sin1,
        )
    }
}

/// Solve the inverse dynamics of checked parameters ([`Params::check`]).
pub fn solve(p: &Checked) -> Result<Solution, SolveError> {
    let mut ws = Workspace::default();
    let mut sol = Solution::default();
    solve_with(p, &mut ws, &mut sol)?;
    Ok(sol)
}

/// The solution of `p` through the one check, for the unit tests: a
/// refusal or a failure fails the test with its message.
#[cfg(test)]
pub(crate) fn solved(p: &Params) -> Solution {
    let checked = p.check().unwrap_or_else(|e| panic!("refused: {e}"));
    solve(&checked).unwrap_or_else(|e| panic!("failed: {e}"))
}

/// As [`solve`], reusing the buffers of `ws` and `sol` (whose contents are
/// not a solution when it fails).
pub fn solve_with(p: &Checked, ws: &mut Workspace, sol: &mut Solution) -> Result<(), SolveError> {
    solve_inner(p, ws, sol, true, p.cost().window_samples_left())?;
    match sol.first_non_finite() {
        Some((column, t)) => Err(SolveError::not_finite(p, column, t)),
        None => Ok(()),
    }
}

/// As [`solve_with`] (without the finiteness check); with the hub on the
/// root slope, `statics` false leaves the two static shapes out of the
/// basis (the sines alone, for checks). The exact inverse's window adds at
/// most `window_cap` samples on either side (what the cost budget leaves).
fn solve_inner(
    p: &Params,
    ws: &mut Workspace,
    sol: &mut Solution,
    statics: bool,
    window_cap: usize,
) -> Result<(), SolveError> {
    let motion = p.trajectory.samples.max(2);
    let duration = p.trajectory.duration;
    let h = duration / (motion - 1) as f64;
    let arm = &p.arm;
    // §14 the exact inverse acts over [−T_pre, T + T_post]: n_pre samples
    // before the motion and as many after it
    let exact = exact_window(p, h, statics, window_cap)?;
    let n_pre = exact.as_ref().map_or(0, |w| w.n_pre);
    let n = motion + 2 * n_pre;
    let s = &mut sol.series;
    s.resize(n);
    ws.angles.clear();

    // §3 the joint states, at t_i = i h (T exactly at its sample)
    for (i, t) in s.t.iter_mut().enumerate() {
        *t = if i == n_pre + motion - 1 {
            duration
        } else {
            (i as f64 - n_pre as f64) * h
        };
    }
    let (joint1, joint2) = (&p.trajectory.joint1, &p.trajectory.joint2);
    // the cycloid's sin 2πs and cos 2πs (s = t/T), the same for both joints,
    // turned along the samples (zero phase, cheaply, for the other profiles)
    let cycloidal = [joint1, joint2]
        .iter()
        .any(|j| j.profile == Profile::Cycloidal);
    let phase =
        s.t.iter()
            .map(|&t| if cycloidal { TAU * t / duration } else { 0.0 });
    let (joint1, joint2) = (Motion::new(joint1, duration), Motion::new(joint2, duration));
    for (i, (&t, cycloid)) in s.t.iter().zip(trig::sin_cos_along(phase)).enumerate() {
        let (q1, q2) = (joint1.at_phase(t, cycloid), joint2.at_phase(t, cycloid));
        (s.theta1[i], s.dtheta1[i], s.ddtheta1[i]) = (q1.theta, q1.dtheta, q1.ddtheta);
        (s.theta2[i], s.dtheta2[i], s.ddtheta2[i]) = (q2.theta, q2.dtheta, q2.ddtheta);
    }
    // the sines and cosines of the joint angles, turned along the motion
    ws.angles.extend(
        trig::sin_cos_along(s.theta1.iter().copied())
            .zip(trig::sin_cos_along(s.theta2.iter().copied()))
            .map(|((sin1, cos1), (sin2, cos2))| Angles {
                sin1,
                cos1,
                sin2,
                cos2,
            }),
    );
    // §4–§6 tip, contact and rigid torques
    let surface = SurfaceModel::new(&p.surface);
    let rigid = RigidModel::new(arm);
    // the tip, its contact and the rigid hub torques (τ1, τ2) of a state
    let rigid_state = |q1: &JointState, q2: &JointState, a: &Angles| {
        let tip =
            kinematics::tip_from_trig(arm.l1, arm.l2, q1, q2, (a.sin1, a.cos1), (a.sin2, a.cos2));
        let contact = surface.evaluate(tip.p, tip.v);
        let e = rigid.generalized(q1, q2, a.d(), a.cos1, a.cos2);
        let torques = rigid::hub_torques(e, &tip, contact.force);
        (tip, contact, torques)
    };
    for (i, angles) in ws.angles.iter().enumerate() {
        let (q1, q2) = (s.joint1(i), s.joint2(i));
        let (tip, contact, (tau1, tau2)) = rigid_state(&q1, &q2, angles);
        (s.tip_x[i], s.tip_y[i]) = (tip.p[0], tip.p[1]);
        s.gap[i] = contact.gap;
        s.contact[i] = contact.in_contact;
        s.force_n[i] = contact.force_n;
        (s.force_x[i], s.force_y[i]) = (contact.force[0], contact.force[1]);
        (s.tau1_rigid[i], s.tau2_rigid[i]) = (tau1, tau2);
        // §5 the wrist force (5.6)
        s.wrist_x[i] = arm.tip_mass * tip.a[0] - contact.force[0];
        s.wrist_y[i] = arm.tip_mass * (tip.a[1] + arm.gravity) - contact.force[1];
    }

    // the joints held at rest in the start pose (flex.initial = gravity):
    // the beam's load and the holding torque of joint 2, gravity and
    // contact alone
    let at_rest = match ws.angles.first() {
        Some(a) => {
            let rest = |q: JointState| JointState {
                theta: q.theta,
                dtheta: 0.0,
                ddtheta: 0.0,
            };
            let (r1, r2) = (rest(s.joint1(0)), rest(s.joint2(0)));
            let (_, _, (_, tau2)) = rigid_state(&r1, &r2, a);
            // (7.1) with the joints at rest: f/ρ2 = −g cos θ2
            (-arm.gravity * a.cos2, tau2)
        }
        None => (0.0, 0.0),
    };
    let mut summary = Summary {
        passes_run: 0,
        ..Summary::default()
    };
    if let Some(window) = exact {
        summary.exact = Some(exact_solve(p, h, &ws.angles, sol, window, at_rest)?);
        summary.passes_run = 1;
    } else if p.flex.enabled && p.flex.hub == HubModel::Root {
        let basis =
            root_model::RootBasis::with_statics(arm, p.flex.modes, arm.ih2_used(), statics)?;
        summary.mode_check = Some(root_solve(p, h, &ws.angles, sol, basis, at_rest));
        summary.passes_run = 1;
    } else if p.flex.enabled {
        sol.root = None;
        let beam = BeamModel::new(arm, p.flex.modes, p.flex.method);
        let oscillators: Vec<Oscillator> = beam
            .modes
            .iter()
            .map(|m| Oscillator::new(m.omega, p.flex.damping_ratio, h))
            .collect();
        // the same beam two modes fewer, for the convergence check (9.2)
        let fewer_modes = p.flex.modes.saturating_sub(2);
        let fewer_beam = BeamModel::new(arm, fewer_modes, p.flex.method);
        let pass = Pass {
            beam: &beam,
            oscillators: &oscillators,
            zeta: p.flex.damping_ratio,
            initial: p.flex.initial,
            at_rest,
            h_s: h,
            l1: arm.l1,
            gravity: arm.gravity,
            fewer: Some(flexible::Fewer {
                modes: fewer_modes,
                residual: fewer_beam.residual,
            }),
        };
        let passes = asada(&pass, p.flex.iterations, &ws.angles, sol);
        // a later pass's root moment is the one before's τ2_flex, which
        // depends on N: the passes are run again on the fewer modes
        let fewer_correction = match passes.fewer_correction {
            Some(c) if passes.returned == 1 => c,
            _ => {
                let fewer = Pass {
                    beam: &fewer_beam,
                    oscillators: &oscillators[..fewer_modes],
                    fewer: None,
                    ..pass
                };
                let mut other = Solution {
                    series: sol.series.clone(),
                    ..Solution::default()
                };
                asada(&fewer, p.flex.iterations, &ws.angles, &mut other);
                max_correction(&other.series)
            }
        };
        summary.mode_check = Some(ModeCheck {
            kind: FewerModes::Sines,
            modes: p.flex.modes,
            fewer: fewer_modes,
            correction: fewer_correction,
        });
        summary.iteration_changes = passes.changes;
        summary.passes_diverged = passes.diverged;
        summary.passes_run = passes.run;
        let grid = DeflectionGrid::new(&beam);
        sol.beam = Some(beam);
        sol.fill_deflections(&grid);
    } else {
        s.w_mid.fill(0.0);
        s.w_max.fill(0.0);
        s.tau1_flex.copy_from_slice(&s.tau1_rigid);
        s.tau2_flex.copy_from_slice(&s.tau2_rigid);
        sol.beam = None;
        sol.root = None;
        sol.elastic.clear();
        sol.root_moment.clear();
    }
    fill_summary(&mut summary, &sol.series, arm.l2);
    fill_verdict(&mut summary, p.flex.enabled);
    sol.summary = summary;
    Ok(())
}

/// The flexible pass with the hub on the root slope (docs/model.md §13):
/// one pass driven by the rigid τ2, w_mid and w_max on its basis.
fn root_solve(
    p: &Params,
    h: f64,
    angles: &[Angles],
    sol: &mut Solution,
    basis: root_model::RootBasis,
    at_rest: (f64, f64),
) -> ModeCheck {
    let oscillators: Vec<Oscillator> = basis
        .omega
        .iter()
        .map(|&w| Oscillator::new(w, p.flex.damping_ratio, h))
        .collect();
    let pass = root_pass::RootPass::new(p, &basis, &oscillators, at_rest);
    let mut check = ModeCheck {
        kind: FewerModes::Coupled,
        modes: basis.omega.len(),
        fewer: pass.fewer_modes(),
        correction: 0.0,
    };
    // the rigid τ2 drives the hub (docs/model.md §13)
    add_flex_terms(&mut sol.series, |s, emit| {
        check.correction = pass.run(
            arm_samples(s, angles),
            &s.tau2_rigid,
            &mut sol.elastic,
            emit,
        )
    });
    sol.root_moment.clear();
    sol.root_moment.extend_from_slice(&sol.series.tau2_rigid);
    let grid = DeflectionGrid::new(&basis);
    sol.beam = None;
    sol.root = Some(basis);
    sol.fill_deflections(&grid);
    check
}

/// The exact inverse's basis, zero dynamics and window (docs/model.md §14).
struct Window {
    basis: root_model::RootBasis,
    /// Why not, when Mz is singular, A's eigenvalues do not converge or its
    /// eigenvectors are not independent.
    zero: Result<exact_inverse::ZeroDynamics, exact_inverse::ExactError>,
    /// Samples before the motion (and after it).
    n_pre: usize,
    /// The slowest unstable eigenvalue, 1/s.
    slowest: f64,
    /// How the window was chosen.
    chosen: WindowChoice,
}

/// The window of the exact inverse for `p` with sample step `h`, when
/// `flex.inverse = "exact"` (with the hub on the root slope): T_pre is
/// `flex.preactuation_s`, or [`exact_inverse::WINDOW_DECAYS`] over the
/// slowest unstable eigenvalue, rounded up to whole samples.
fn exact_window(
    p: &Params,
    h: f64,
    statics: bool,
    cap: usize,
) -> Result<Option<Window>, eigen::EigenError> {
    let exact = p.flex.enabled
        && p.flex.hub == HubModel::Root
        && p.flex.inverse == crate::params::Inverse::Exact;
    if !exact {
        return Ok(None);
    }
    let arm = &p.arm;
    let basis = root_model::RootBasis::with_statics(arm, p.flex.modes, arm.ih2_used(), statics)?;
    let zero = exact_inverse::ZeroDynamics::new(
        &basis,
        arm.ih2_used(),
        arm.tip_inertia,
        p.flex.damping_ratio,
    );
    let slowest = zero
        .as_ref()
        .ok()
        .and_then(|z| z.slowest_unstable())
        .unwrap_or(0.0);
    let auto = if slowest > 0.0 {
        exact_inverse::WINDOW_DECAYS / slowest
    } else {
        0.0
    };
    let (t_pre, mut chosen) = match p.flex.preactuation_s {
        Some(t) => (t, WindowChoice::Given),
        None if auto > summary::MAX_WINDOW_S => (summary::MAX_WINDOW_S, WindowChoice::Capped),
        None => (auto, WindowChoice::Auto),
    };
    // at most a million samples either side
    let wanted = (t_pre / h).ceil().max(0.0);
    if wanted > cap as f64 {
        chosen = WindowChoice::Budget;
    }
    let n_pre = (wanted as usize).min(cap);
    Ok(Some(Window {
        basis,
        zero,
        n_pre,
        slowest,
        chosen,
    }))
}

/// The exact inverse (docs/model.md §14) over the window: the rigid τ2 and
/// the joints' motion drive the zero dynamics (14.1), solved by stable
/// inversion; the flexible torques are read off (8.1), (8.2), (13.7).
fn exact_solve(
    p: &Params,
    h: f64,
    angles: &[Angles],
    sol: &mut Solution,
    window: Window,
    at_rest: (f64, f64),
) -> Result<ExactWindow, SolveError> {
    // the root model's joint terms (13.7); its oscillators are not used
    let root = root_pass::RootPass::new(p, &window.basis, &[], at_rest);
    let samples: Vec<ArmSample> = arm_samples(&sol.series, angles).collect();
    let zero = window
        .zero
        .as_ref()
        .map_err(|e| SolveError::ExactInverse(e.clone()))?;
    let mut done = Ok(0);
    add_flex_terms(&mut sol.series, |s, emit| {
        let pass = exact_inverse::ExactPass {
            root: &root,
            zero,
            h_s: h,
        };
        done = pass.run(&samples, &s.tau2_rigid, &mut sol.elastic, &mut *emit);
    });
    let iterations = done.map_err(SolveError::ExactInverse)?;
    sol.root_moment.clear();
    sol.root_moment.extend_from_slice(&sol.series.tau2_flex);
    let grid = DeflectionGrid::new(&window.basis);
    sol.beam = None;
    sol.root = Some(window.basis);
    sol.fill_deflections(&grid);
    // when the torques leave their values at rest
    let s = &sol.series;
    let departs = [&s.tau1_flex, &s.tau2_flex]
        .iter()
        .filter_map(|tau| {
            let rest = *tau.first()?;
            let largest = tau.iter().fold(0.0f64, |m, v| m.max((v - rest).abs()));
            let i = tau
                .iter()
                .position(|v| (v - rest).abs() > summary::DEPARTURE * largest)?;
            Some(s.t[i])
        })
        .fold(f64::INFINITY, f64::min);
    Ok(ExactWindow {
        preactuation_s: window.n_pre as f64 * h,
        slowest_unstable: window.slowest,
        chosen: window.chosen,
        departs_s: departs.is_finite().then_some(departs),
        iterations,
    })
}

/// What Asada's passes came to.
struct Passes {
    changes: Vec<f64>,
    diverged: bool,
    run: usize,
    /// Which pass is returned: the last one run, or the first.
    returned: usize,
    /// The correction with fewer modes (N·m) of the pass returned under
    /// the same root moment, with [`Pass::fewer`].
    fewer_correction: Option<f64>,
}

/// Asada's passes (docs/model.md §8): pass k takes τ2_flex of pass k − 1 as
/// its root moment (the rigid τ2 first). Leaves in `sol` the pass that is
/// returned: the last one if the changes shrink throughout, else the first.
fn asada(pass: &Pass, iterations: usize, angles: &[Angles], sol: &mut Solution) -> Passes {
    sol.root_moment.clear();
    sol.root_moment.extend_from_slice(&sol.series.tau2_rigid);
    let mut changes = Vec::new();
    let mut diverged = false;
    let mut run = 0;
    let mut fewer_correction = None;
    for k in 1..=iterations.max(1) {
        fewer_correction = flexible_pass(pass, angles, sol);
        run = k;
        let s = &sol.series;
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        if !(finite(&s.tau1_flex) && finite(&s.tau2_flex) && finite(&sol.elastic)) {
            // a pass beyond the first blew up: the passes diverge (a first
            // pass that is not finite is refused as a whole by the caller)
            diverged = k > 1;
            break;
        }
        if k > 1 {
            // the root moment of this pass is τ2_flex of the one before
            let c = s
                .tau2_flex
                .iter()
                .zip(&sol.root_moment)
                .map(|(now, before)| (now - before).abs())
                .fold(0.0, f64::max);
            let grew = changes.last().is_some_and(|&last| c > last);
            changes.push(c);
            if grew {
                diverged = true;
                break;
            }
        }
        if k == iterations {
            break;
        }
        sol.root_moment.copy_from_slice(&sol.series.tau2_flex);
    }
    let mut returned = run;
    if diverged && run > 1 {
        sol.root_moment.copy_from_slice(&sol.series.tau2_rigid);
        fewer_correction = flexible_pass(pass, angles, sol);
        returned = 1;
    }
    Passes {
        changes,
        diverged,
        run,
        returned,
        fewer_correction,
    }
}

/// One pass with `sol.root_moment` as M_b: fills `sol.elastic` and the
/// flexible torques. Returns the correction with fewer modes (N·m), with
/// [`Pass::fewer`].
fn flexible_pass(pass: &Pass, angles: &[Angles], sol: &mut Solution) -> Option<f64> {
    let mut fewer = None;
    add_flex_terms(&mut sol.series, |s, emit| {
        fewer = pass.run(
            arm_samples(s, angles),
            &sol.root_moment,
            &s.force_n,
            &mut sol.elastic,
            emit,
        )
    });
    fewer
}

/// The largest flexible correction `max|τ_flex − τ_rigid|` of either joint
/// over the series, N·m.
fn max_correction(s: &Series) -> f64 {
    let joint = |flex: &[f64], rigid: &[f64]| {
        flex.iter()
            .zip(rigid)
            .fold(0.0f64, |m, (f, r)| m.max((f - r).abs()))
    };
    joint(&s.tau1_flex, &s.tau1_rigid).max(joint(&s.tau2_flex, &s.tau2_rigid))
}

/// The joint states and angle functions of each sample, for a flexible pass.
fn arm_samples<'a>(s: &'a Series, angles: &'a [Angles]) -> impl Iterator<Item = ArmSample> + 'a {
    angles.iter().enumerate().map(|(i, a)| {
        let (sin_d, cos_d) = a.d();
        ArmSample {
            q1: s.joint1(i),
            q2: s.joint2(i),
            trig: trig::ArmTrig {
                sin1: a.sin1,
                cos1: a.cos1,
                sin2: a.sin2,
                cos2: a.cos2,
                sin_d,
                cos_d,
            },
        }
    })
}

/// Run a flexible pass, `run(series, emit)`, which hands each sample's
/// terms to `emit`, and set the flexible torques from them:
/// `τ2_flex = τ2_rigid + e2`, `τ1_flex = τ1_rigid + e1 + e2` (docs/model.md
/// (8.3)).
fn add_flex_terms(s: &mut Series, run: impl FnOnce(&Series, &mut dyn FnMut(usize, FlexTerms))) {
    let mut tau1 = std::mem::take(&mut s.tau1_flex);
    let mut tau2 = std::mem::take(&mut s.tau2_flex);
    tau1.copy_from_slice(&s.tau1_rigid);
    tau2.copy_from_slice(&s.tau2_rigid);
    run(s, &mut |i, terms| {
        tau1[i] += terms.e1 + terms.e2;
        tau2[i] += terms.e2;
    });
    s.tau1_flex = tau1;
    s.tau2_flex = tau2;
}

/// The summary of docs/model.md §9 from the series.
fn fill_summary(sm: &mut Summary, s: &Series, l2: f64) {
    sm.contact_intervals = summary::contact_intervals(&s.t, &s.gap);
    // one pass over the samples gathers every peak (the first of the
    // largest), the smallest gap and the largest flexible correction
    let series = [
        &s.force_n,
        &s.tau1_rigid,
        &s.tau2_rigid,
        &s.tau1_flex,
        &s.tau2_flex,
        &s.w_max,
    ];
    let mut peaks = [Peak::default(); 6];
    let (mut min_gap, mut min_gap_t, mut correction) = (f64::INFINITY, 0.0, 0.0f64);
    for (i, &t) in s.t.iter().enumerate() {
        for (peak, y) in peaks.iter_mut().zip(series) {
            let v = y[i].abs();
            if v > peak.value {
                *peak = Peak { value: v, t };
            }
        }
        if s.gap[i] < min_gap {
            (min_gap, min_gap_t) = (s.gap[i], t);
        }
        correction = correction
            .max((s.tau1_flex[i] - s.tau1_rigid[i]).abs())
            .max((s.tau2_flex[i] - s.tau2_rigid[i]).abs());
    }
    let [force, tau1_rigid, tau2_rigid, tau1_flex, tau2_flex, w] = peaks;
    (sm.min_gap, sm.min_gap_t) = (min_gap, min_gap_t);
    sm.peak_force = force;
    (sm.peak_tau1_rigid, sm.peak_tau2_rigid) = (tau1_rigid, tau2_rigid);
    (sm.peak_tau1_flex, sm.peak_tau2_flex) = (tau1_flex, tau2_flex);
    sm.max_flex_correction = correction;
    sm.max_w_over_l2 = w.value / l2;
    sm.max_w_t = w.t;
}

/// The verdict of docs/model.md §9 from the summary's figures; with the
/// flexible link off, the rigid model only.
fn fill_verdict(sm: &mut Summary, flexible: bool) {
    let rigid = sm.peak_tau1_rigid.value.max(sm.peak_tau2_rigid.value);
    sm.verdict = if flexible {
        Verdict::judge(
            sm.max_w_over_l2,
            sm.max_flex_correction,
            rigid,
            sm.mode_check.as_ref(),
        )
    } else {
        Verdict::RigidOnly
    };
    sm.flex_valid = matches!(sm.verdict, Verdict::Valid | Verdict::RigidOnly);
}

#[cfg(test)]
mod root_tests {
    use super::*;
    use crate::params::{Initial, Method};

    /// The largest |a − b| over two series.
    fn gap(a: &[f64], b: &[f64]) -> f64 {
        a.iter().zip(b).fold(0.0, |m, (x, y)| m.max((x - y).abs()))
    }

    #[test]
    fn without_hub_and_tip_inertia_the_root_model_on_sines_is_the_assumed_modes_method() {
        // docs/model.md §13: ih2 = 0, tip inertia 0, the sine basis alone
        for id in ["gentle-contact", "fig4d", "free-motion"] {
            let mut p = crate::presets::load_embedded(id).unwrap();
            p.arm.ih2 = Some(0.0);
            p.arm.tip_inertia = 0.0;
            p.flex.method = Method::AssumedModes;
            let chord = solved(&p);
            p.flex.hub = HubModel::Root;
            let (mut ws, mut root) = (Workspace::default(), Solution::default());
            solve_inner(&p, &mut ws, &mut root, false, 0).expect("the sines alone");
            let (c, r) = (&chord.series, &root.series);
            let scale = c.tau1_flex.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            assert!(gap(&c.tau1_flex, &r.tau1_flex) <= 1e-10 * scale, "{id} τ1");
            assert!(gap(&c.tau2_flex, &r.tau2_flex) <= 1e-10 * scale, "{id} τ2");
            let w = c.w_max.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            assert!(gap(&c.w_max, &r.w_max) <= 1e-9 * w, "{id} w_max");
            assert!(gap(&c.w_mid, &r.w_mid) <= 1e-9 * w, "{id} w_mid");
        }
    }

    #[test]
    fn the_root_models_correction_falls_towards_zero_as_the_link_stiffens() {
        // the rigid limit, without the shifting method's floor
        let mut last = f64::INFINITY;
        for ei in [1.831, 1e2, 1e4, 1e6, 1e8] {
            let mut p = crate::presets::load_embedded("gentle-contact").unwrap();
            p.arm.ei2 = ei;
            p.flex.hub = HubModel::Root;
            let s = solved(&p);
            let c = s.summary.max_flex_correction;
            assert!(c < last, "EI {ei}: correction {c} after {last}");
            last = c;
        }
        assert!(last < 1e-5, "EI 1e8: {last}");
    }

    #[test]
    fn at_rest_under_gravity_the_beam_sags_as_the_cantilever_measured_from_the_chord() {
        // docs/model.md §13: link 2 horizontal, joints held, the uniform
        // load ρ2 g and the tip load tip_mass g; the cantilever's deflection
        // v(x) = q x²(6L² − 4Lx + x²)/(24 EI) + P x²(3L − x)/(6 EI), taken
        // from the chord through its ends: v(L/2) − v(L)/2 (14.86 mm)
        let mut p = crate::presets::load_embedded("free-motion").unwrap();
        p.trajectory.joint1.travel = 0.0;
        p.trajectory.joint2.travel = 0.0;
        p.flex.initial = Initial::Gravity;
        let a = &p.arm;
        let (l, ei) = (a.l2, a.ei2);
        let (q, f) = (a.rho2 * a.gravity, a.tip_mass * a.gravity);
        let v = |x: f64| {
            q * x * x * (6.0 * l * l - 4.0 * l * x + x * x) / (24.0 * ei)
                + f * x * x * (3.0 * l - x) / (6.0 * ei)
        };
        let sag = (v(l / 2.0) - v(l) / 2.0).abs();
        assert!((sag - 0.01486).abs() < 1e-5, "{sag}");
        for (hub, method) in [
            (HubModel::Root, Method::Shifting),
            (HubModel::Chord, Method::Shifting),
        ] {
            p.flex.hub = hub;
            p.flex.method = method;
            let s = solved(&p);
            let w = s.series.w_mid[0].abs();
            assert!((w - sag).abs() < 2e-3 * sag, "{hub:?}: {w} vs {sag}");
            // at rest it stays so
            let last = s.series.w_mid.last().copied().unwrap_or(0.0).abs();
            assert!(
                (last - sag).abs() < 2e-3 * sag,
                "{hub:?} at the end: {last}"
            );
        }
    }

    #[test]
    fn without_an_acceleration_jump_the_gravity_start_is_the_static_one() {
        // the quintic profile starts with zero acceleration: the loads at
        // t = 0 are those at rest
        for hub in [HubModel::Chord, HubModel::Root] {
            let mut p = crate::presets::load_embedded("quintic-profile").unwrap();
            p.flex.hub = hub;
            let stat = solved(&p);
            p.flex.initial = Initial::Gravity;
            let grav = solved(&p);
            let scale = stat.series.w_max.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            assert!(
                gap(&stat.series.w_max, &grav.series.w_max) <= 1e-9 * scale,
                "{hub:?}"
            );
        }
    }
}
