//! The forward check (`flexarm simulate`, docs/model.md §13 "The forward
//! check"): the torques flexarm computed drive the arm's equations of motion
//! with both joints free (the hub on the root slope, (13.8)–(13.9)), open
//! loop or with a joint-level PD, and the simulated tip is compared with the
//! commanded one.
//!
//! - **Start**: at rest in the start pose, the beam in static equilibrium
//!   under gravity and the contact with the joints held (13.10).
//! - **Torques**: the computed series, linear between samples.
//! - **Integrator**: generalised-α with `ρ∞ =` [`RHO_INF`]. The step is
//!   halved until halving it once more moves the simulated tip by less than
//!   [`HALVING_TOLERANCE`] of the largest tip error (or 0.1 µm); the change
//!   seen at the last halving is reported.

pub mod output;

use crate::engine::forward::{Coordinates, ForwardModel, Torques};
use crate::engine::generalised_alpha::{GeneralisedAlpha, SecondOrder, StepError};
use crate::engine::{self, trajectory, Solution, SolveError};
use crate::params::{Checked, Inverse, Joint, ParamError, Params};
use nalgebra::{DMatrix, DVector};

/// Spectral radius at infinite frequency of the integrator: the stiff modes
/// the step cannot resolve are damped by this factor per step, the resolved
/// ones keep their amplitude (numerical damping of order (ωh)³).
pub const RHO_INF: f64 = 0.8;
/// The step is accepted when halving it moves the tip by less than this
/// fraction of the largest tip error.
pub const HALVING_TOLERANCE: f64 = 1e-3;
/// The floor of the halving test, m: a tip that moves by less is unchanged.
pub const HALVING_FLOOR_M: f64 = 1e-7;
/// Steps per sample interval tried first.
const FIRST_SUBSTEPS: usize = 2;
/// At most this many steps per sample interval.
const MAX_SUBSTEPS: usize = 256;

/// Which computed torques drive the arm.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TorqueSet {
    /// The rigid hub torques (§6).
    Rigid,
    /// Asada's one-pass flexible torques of the hub model in use (§8 or
    /// §13).
    Flexible,
    /// The exact inverse (docs/model.md §14; the hub on the root slope,
    /// profiles without an acceleration jump), acting from before the
    /// motion.
    Exact,
}

impl TorqueSet {
    /// Its name in the CLI, the CSV and the JSON.
    pub fn word(self) -> &'static str {
        match self {
            TorqueSet::Rigid => "rigid",
            TorqueSet::Flexible => "flex",
            TorqueSet::Exact => "exact",
        }
    }

    /// The torques (N·m) of this set in a solution that holds them: the
    /// rigid ones, or the flexible ones of its inverse.
    fn torques(self, sol: &Solution) -> (&[f64], &[f64]) {
        let s = &sol.series;
        match self {
            TorqueSet::Rigid => (&s.tau1_rigid, &s.tau2_rigid),
            TorqueSet::Flexible | TorqueSet::Exact => (&s.tau1_flex, &s.tau2_flex),
        }
    }
}

/// `p` with the flexible torques of `inverse`, through the one check (the
/// exact inverse needs the hub on the root slope and no moving cubic
/// profile, and has its own cost).
pub fn with_inverse(p: &Params, inverse: Inverse) -> Result<Checked, ParamError> {
    let mut q = p.clone();
    q.flex.inverse = inverse;
    q.check()
}

/// True when the exact inverse applies to `p`: [`with_inverse`] passes.
pub fn exact_applies(p: &Params) -> bool {
    with_inverse(p, Inverse::Exact).is_ok()
}

/// A joint-level PD added to the feedforward torques, on what each motor
/// turns (collocated): θ1, and the hub's angle `θ2 + W_x(0) − θ1` measured
/// from its value at rest in the start pose (the encoder zeroed there):
/// `τ_i += kp_i (ref_i − q_i) + kd_i (ref_i' − q_i')`, the references the
/// commanded joint angles. (A PD on the chord angle instead is not
/// collocated, and the unstable zero dynamics of tip tracking make it
/// diverge at moderate gains.)
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pd {
    /// Natural frequency of each joint's loop, rad/s.
    pub omega: f64,
    /// Proportional gains of joints 1 and 2, N·m/rad: `I_i ω²`.
    pub kp: [f64; 2],
    /// Derivative gains, N·m·s/rad: `2 I_i ω` (critically damped).
    pub kd: [f64; 2],
}

impl Pd {
    /// Gains of natural frequency `omega` (rad/s) for `p`'s arm: `I_i` is
    /// the inertia joint i sees with the other locked, from the rigid mass
    /// matrix at the start pose in joint coordinates: `I1 = J1t + 2 hc cos D
    /// + J2t`, `I2 = J2t`.
    pub fn new(p: &Params, omega: f64) -> Self {
        let r = engine::rigid::RigidModel::new(&p.arm);
        let cos_d = (p.trajectory.joint2.start - p.trajectory.joint1.start).cos();
        let inertia = [r.j1t + 2.0 * r.hc * cos_d + r.j2t, r.j2t];
        Pd {
            omega,
            kp: inertia.map(|i| i * omega * omega),
            kd: inertia.map(|i| 2.0 * i * omega),
        }
    }
}

/// The figures of one tracking error.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ErrorFigures {
    /// Root mean square over the samples of [0, T].
    pub rms: f64,
    /// Largest magnitude over the motion [0, T].
    pub max: f64,
    /// At the sample nearest T/4 (like `rms` and `max`, the absolute value).
    pub quarter: f64,
    /// At the sample nearest T/2.
    pub half: f64,
    /// At T.
    pub end: f64,
}

impl ErrorFigures {
    /// The figures of `values` at sample times `t` (s) of a motion lasting
    /// `duration_s`: the RMS and the largest over the motion [0, T] (after
    /// it the open-loop arm is held by constant torques, which is not what
    /// is checked), the values at the samples nearest T/4, T/2 and T.
    fn of(values: &[f64], t: &[f64], duration_s: f64) -> Self {
        let at = |f: f64| {
            let target = f * duration_s;
            let i = t
                .iter()
                .enumerate()
                .min_by(|a, b| (a.1 - target).abs().total_cmp(&(b.1 - target).abs()))
                .map_or(0, |(i, _)| i);
            values.get(i).map_or(0.0, |v| v.abs())
        };
        let motion: Vec<f64> = values
            .iter()
            .zip(t)
            .filter(|(_, &t)| (0.0..=duration_s).contains(&t))
            .map(|(v, _)| *v)
            .collect();
        let squares: f64 = motion.iter().map(|v| v * v).sum();
        ErrorFigures {
            rms: (squares / motion.len().max(1) as f64).sqrt(),
            max: motion.iter().fold(0.0, |m, v| m.max(v.abs())),
            quarter: at(0.25),
            half: at(0.5),
            end: at(1.0),
        }
    }
}

/// One simulated run, at the sample times of the solution.
#[derive(Debug, Clone, PartialEq)]
pub struct Run {
    /// The torques that drove it.
    pub set: TorqueSet,
    /// Simulated tip x, m.
    pub tip_x: Vec<f64>,
    /// Simulated tip y, m.
    pub tip_y: Vec<f64>,
    /// Distance of the simulated tip from the commanded one, m.
    pub tip_error: Vec<f64>,
    /// θ1 simulated − commanded, rad.
    pub theta1_error: Vec<f64>,
    /// θ2 (the chord) simulated − commanded, rad.
    pub theta2_error: Vec<f64>,
    /// Normal contact force of the simulated tip, N.
    pub force_n: Vec<f64>,
    /// Figures of `tip_error`, m (over the motion [0, T]).
    pub tip: ErrorFigures,
    /// Figures of `theta2_error`, rad.
    pub chord: ErrorFigures,
    /// Largest |θ1 error| over the motion [0, T], rad.
    pub theta1_max: f64,
    /// Integration steps per sample interval.
    pub substeps: usize,
    /// The step, s.
    pub step_s: f64,
    /// How far the last halving of the step moved the tip (largest over
    /// the samples of the motion [0, T]), m.
    pub halving_change_m: f64,
    /// True when the step met the halving test within the step limit.
    pub converged: bool,
}

/// The forward check of a solution.
#[derive(Debug, Clone, PartialEq)]
pub struct Simulation {
    /// Sample times, s: from −T_pre when the exact torques are simulated.
    pub t: Vec<f64>,
    /// Commanded tip x, m.
    pub tip_x: Vec<f64>,
    /// Commanded tip y, m.
    pub tip_y: Vec<f64>,
    /// The PD, if any.
    pub pd: Option<Pd>,
    /// Number of sines of the forward model's basis.
    pub sines: usize,
    /// The torques that hold the arm at rest in the start pose, N·m.
    pub holding: (f64, f64),
    /// One run per torque set asked for.
    pub runs: Vec<Run>,
}

/// Why a simulation could not be finished.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SimulateError {
    /// The integrator's equation had no solution at some time.
    #[error("the forward simulation failed at t = {t_s:.4} s ({why}): the arm leaves the range the model can carry")]
    Failed {
        /// Time of the failing step, s.
        t_s: f64,
        /// What failed.
        why: &'static str,
    },
    /// The exact torques were asked for where the check refuses them.
    #[error("--torques exact: {0}")]
    NoExact(ParamError),
    /// The check refused the one-pass variant of the parameters.
    #[error(transparent)]
    Refused(ParamError),
    /// The one-pass or exact torques could not be solved for.
    #[error(transparent)]
    Solve(#[from] SolveError),
    /// The forward model's modes could not be computed.
    #[error("the forward model: {0}")]
    Modes(#[from] crate::engine::eigen::EigenError),
    /// The beam's static problem at the start pose is singular.
    #[error("the beam has no static equilibrium at the start pose")]
    NoEquilibrium,
}

/// The arm of the forward model driven by sampled torques and an optional
/// PD: `M(q) q'' − f(q, q', τ(t, q, q')) = 0`.
struct DrivenArm<'a> {
    model: &'a ForwardModel,
    /// τ2's direction in the coordinates, `(−1, 1, β'(0))`.
    tau2_direction: DVector<f64>,
    tau1: &'a [f64],
    tau2: &'a [f64],
    /// The time of the first torque sample, s.
    t0: f64,
    sample_s: f64,
    duration_s: f64,
    joints: (&'a Joint, &'a Joint),
    pd: Option<Pd>,
    /// The hub's angle at rest less the chord's, `W_x(0)` of the start, rad.
    hub_offset: f64,
}

impl DrivenArm<'_> {
    /// The torques at time `t` for the state `(q, v)`.
    fn torques(&self, t: f64, q: &DVector<f64>, v: &DVector<f64>) -> Torques {
        let n = self.tau1.len();
        // constant before the first sample and after the last
        let x = ((t - self.t0) / self.sample_s).clamp(0.0, (n - 1) as f64);
        let i = (x.floor() as usize).min(n.saturating_sub(2));
        let w = x - i as f64;
        let lerp = |s: &[f64]| s[i] + w * (s[(i + 1).min(n - 1)] - s[i]);
        let mut tau = Torques {
            tau1: lerp(self.tau1),
            tau2: lerp(self.tau2),
        };
        if let Some(pd) = self.pd {
            let r1 = trajectory::evaluate(self.joints.0, self.duration_s, t);
            let r2 = trajectory::evaluate(self.joints.1, self.duration_s, t);
            tau.tau1 += pd.kp[0] * (r1.theta - q.theta1()) + pd.kd[0] * (r1.dtheta - v.theta1());
            let (hub, hub_rate) = self.model.hub_angle(q, v);
            tau.tau2 += pd.kp[1] * (r2.theta - r1.theta + self.hub_offset - hub)
                + pd.kd[1] * (r2.dtheta - r1.dtheta - hub_rate);
        }
        tau
    }
}

impl SecondOrder for DrivenArm<'_> {
    fn dim(&self) -> usize {
        self.model.dim()
    }

    fn residual(
        &self,
        t: f64,
        q: &DVector<f64>,
        v: &DVector<f64>,
        a: &DVector<f64>,
        r: &mut DVector<f64>,
    ) {
        let n = self.dim();
        let mut m = DMatrix::zeros(n, n);
        self.model.mass_matrix(q, &mut m);
        let mut f = DVector::zeros(n);
        self.model.forces(q, v, self.torques(t, q, v), &mut f);
        r.gemv(1.0, &m, a, 0.0);
        *r -= f;
    }

    fn iteration_matrix(
        &self,
        _t: f64,
        q: &DVector<f64>,
        _v: &DVector<f64>,
        gamma_h: f64,
        beta_h2: f64,
        s: &mut DMatrix<f64>,
    ) {
        self.model.mass_matrix(q, s);
        self.model.add_beam_jacobian(gamma_h, beta_h2, s);
        if let Some(pd) = self.pd {
            // −∂f/∂q and −∂f/∂v of the PD: its torques are linear in q, v
            // (the hub's angle changes along τ2's direction)
            let mut e1 = DVector::zeros(self.dim());
            e1[0] = 1.0;
            let d2 = &self.tau2_direction;
            let gain = |kp: f64, kd: f64| beta_h2 * kp + gamma_h * kd;
            s.ger(gain(pd.kp[0], pd.kd[0]), &e1, &e1, 1.0);
            s.ger(gain(pd.kp[1], pd.kd[1]), d2, d2, 1.0);
        }
    }
}

/// The tip positions and angles of one integration, at the samples.
struct Path {
    tip_x: Vec<f64>,
    tip_y: Vec<f64>,
    theta1: Vec<f64>,
    theta2: Vec<f64>,
    force_n: Vec<f64>,
}

/// Integrate `arm` from `start` at rest at `times[from]` over the sample
/// times `times` (s) with `substeps` steps per sample interval; before
/// `from` the arm is held at rest in `start`.
fn integrate(
    arm: &DrivenArm,
    start: &DVector<f64>,
    times: &[f64],
    from: usize,
    substeps: usize,
) -> Result<Path, SimulateError> {
    let samples = times.len();
    let t_start = times.get(from).copied().unwrap_or(0.0);
    let method = GeneralisedAlpha::new(RHO_INF);
    let fail = |t_s: f64| {
        move |e: StepError| SimulateError::Failed {
            t_s,
            why: match e {
                StepError::Singular => "singular iteration matrix",
                StepError::NoConvergence => "Newton's iteration did not converge",
            },
        }
    };
    let n = arm.dim();
    let mut state = method
        .start(arm, t_start, start.clone(), DVector::zeros(n))
        .map_err(fail(t_start))?;
    let mut path = Path {
        tip_x: Vec::with_capacity(samples),
        tip_y: Vec::with_capacity(samples),
        theta1: Vec::with_capacity(samples),
        theta2: Vec::with_capacity(samples),
        force_n: Vec::with_capacity(samples),
    };
    for i in 0..samples {
        if i > from {
            for j in 1..=substeps {
                // land exactly on the sample time
                let (t0, t1) = (times[i - 1], times[i]);
                let target = if j == substeps {
                    t1
                } else {
                    t0 + (t1 - t0) * j as f64 / substeps as f64
                };
                let dt = target - state.t;
                method.step(arm, &mut state, dt).map_err(fail(target))?;
            }
        }
        let tip = arm.model.tip(&state.q, &state.v);
        path.tip_x.push(tip.p[0]);
        path.tip_y.push(tip.p[1]);
        path.theta1.push(state.q.theta1());
        path.theta2.push(state.q.theta2());
        path.force_n
            .push(arm.model.contact(&state.q, &state.v).force_n);
    }
    Ok(path)
}

/// The forward check of `sol` (the solution of `p`) for each torque set of
/// `sets`, with the PD of natural frequency `pd_omega` (rad/s) if given.
/// The one-pass or exact torques that `sol` does not hold are solved for
/// here (the exact ones only where [`exact_applies`]). With the exact
/// torques the run covers their window, from −T_pre.
pub fn simulate(
    p: &Checked,
    sol: &Solution,
    sets: &[TorqueSet],
    pd_omega: Option<f64>,
) -> Result<Simulation, SimulateError> {
    let exact_in_sol = sol.summary.exact.is_some();
    let wants = |set: TorqueSet| sets.contains(&set);
    let exact = match wants(TorqueSet::Exact) && !exact_in_sol {
        true => {
            let q = with_inverse(p, Inverse::Exact).map_err(SimulateError::NoExact)?;
            Some(engine::solve(&q)?)
        }
        false => None,
    };
    let one_pass = match wants(TorqueSet::Flexible) && exact_in_sol {
        true => {
            let q = with_inverse(p, Inverse::OnePass).map_err(SimulateError::Refused)?;
            Some(engine::solve(&q)?)
        }
        false => None,
    };
    // the grid of the run: the exact torques' window if they are simulated
    let main = match (&exact, wants(TorqueSet::Exact)) {
        (Some(e), _) => e,
        _ => sol,
    };
    let source = |set: TorqueSet| match set {
        TorqueSet::Rigid => main,
        TorqueSet::Flexible => one_pass.as_ref().unwrap_or(sol),
        TorqueSet::Exact => exact.as_ref().unwrap_or(sol),
    };
    let model = ForwardModel::new(p)?;
    let (t1, t2) = (p.trajectory.joint1.start, p.trajectory.joint2.start);
    let (start, holding) = model.at_rest(t1, t2).ok_or(SimulateError::NoEquilibrium)?;
    let pd = pd_omega.map(|w| Pd::new(p, w));
    let still = DVector::zeros(model.dim());
    let motion = p.trajectory.samples.max(2);
    let sample_s = p.trajectory.duration / (motion - 1) as f64;
    let mut runs = Vec::new();
    for &set in sets {
        let from = source(set);
        let (tau1, tau2) = set.torques(from);
        let arm = DrivenArm {
            model: &model,
            tau2_direction: model.tau2_direction(),
            tau1,
            tau2,
            t0: from.series.t.first().copied().unwrap_or(0.0),
            sample_s,
            duration_s: p.trajectory.duration,
            joints: (&p.trajectory.joint1, &p.trajectory.joint2),
            pd,
            hub_offset: model.hub_angle(&start, &still).0 - (t2 - t1),
        };
        runs.push(converged_run(&arm, &start, main, set)?);
    }
    let s = &main.series;
    Ok(Simulation {
        t: s.t.clone(),
        tip_x: s.tip_x.clone(),
        tip_y: s.tip_y.clone(),
        pd,
        sines: p.flex.modes,
        holding: (holding.tau1, holding.tau2),
        runs,
    })
}

/// Integrate with the step halved until halving it again changes the tip
/// by less than the tolerance; the run of the finer step.
fn converged_run(
    arm: &DrivenArm,
    start: &DVector<f64>,
    sol: &Solution,
    set: TorqueSet,
) -> Result<Run, SimulateError> {
    let s = &sol.series;
    let samples = s.len();
    let figures = |v: &[f64]| ErrorFigures::of(v, &s.t, arm.duration_s);
    let in_motion = |i: usize| (0.0..=arm.duration_s).contains(&s.t[i]);
    let tip_error = |path: &Path| -> Vec<f64> {
        (0..samples)
            .map(|i| (path.tip_x[i] - s.tip_x[i]).hypot(path.tip_y[i] - s.tip_y[i]))
            .collect()
    };
    // the exact torques act from the window's start, the others from the
    // motion's (before it the arm is held at rest)
    let from = match set {
        TorqueSet::Exact => 0,
        _ => s.t.iter().position(|&t| t >= 0.0).unwrap_or(0),
    };
    let mut substeps = FIRST_SUBSTEPS;
    let mut coarse = integrate(arm, start, &s.t, from, substeps)?;
    loop {
        let fine = integrate(arm, start, &s.t, from, 2 * substeps)?;
        substeps *= 2;
        // over the motion [0, T], where the figures are taken
        let change = (0..samples)
            .filter(|&i| in_motion(i))
            .map(|i| (fine.tip_x[i] - coarse.tip_x[i]).hypot(fine.tip_y[i] - coarse.tip_y[i]))
            .fold(0.0, f64::max);
        let error = tip_error(&fine);
        let largest = figures(&error).max;
        let converged = change <= (HALVING_TOLERANCE * largest).max(HALVING_FLOOR_M);
        if converged || 2 * substeps > MAX_SUBSTEPS {
            let theta1_error: Vec<f64> =
                (0..samples).map(|i| fine.theta1[i] - s.theta1[i]).collect();
            let theta2_error: Vec<f64> =
                (0..samples).map(|i| fine.theta2[i] - s.theta2[i]).collect();
            return Ok(Run {
                set,
                tip: figures(&error),
                chord: figures(&theta2_error),
                theta1_max: figures(&theta1_error).max,
                tip_error: error,
                theta1_error,
                theta2_error,
                tip_x: fine.tip_x,
                tip_y: fine.tip_y,
                force_n: fine.force_n,
                substeps,
                step_s: arm.sample_s / substeps as f64,
                halving_change_m: change,
                converged,
            });
        }
        coarse = fine;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::basis::{Basis, Derivatives};
    use crate::engine::quadrature::gauss_legendre;
    use std::f64::consts::PI;

    fn preset(id: &str, set: &[&str]) -> Checked {
        let mut p = crate::presets::load_embedded(id).expect("an embedded preset");
        for a in set {
            p.apply_assignment(a).expect("a valid assignment");
        }
        p.check().expect("checked")
    }

    /// The arm of `p` driven by no torque at all.
    fn unforced<'a>(p: &'a Params, model: &'a ForwardModel, zeros: &'a [f64]) -> DrivenArm<'a> {
        DrivenArm {
            model,
            tau2_direction: model.tau2_direction(),
            tau1: zeros,
            tau2: zeros,
            t0: 0.0,
            sample_s: p.trajectory.duration,
            duration_s: p.trajectory.duration,
            joints: (&p.trajectory.joint1, &p.trajectory.joint2),
            pd: None,
            hub_offset: 0.0,
        }
    }

    /// The total energy of state `(q, v)`, J, written here from the
    /// positions of §1 and the energies of §6 and (13.1)–(13.2), by
    /// quadrature along both links: not from the equations of motion.
    fn energy(
        p: &Params,
        basis: &crate::engine::root_model::RootBasis,
        q: &[f64],
        v: &[f64],
    ) -> f64 {
        let a = &p.arm;
        let (g, l1, l2) = (a.gravity, a.l1, a.l2);
        let (c, c_t) = (q.elastic(), v.elastic());
        let e = |t: f64| [t.cos(), t.sin()];
        let n = |t: f64| [-t.sin(), t.cos()];
        let (e1, n1, e2, n2) = (e(q.theta1()), n(q.theta1()), e(q.theta2()), n(q.theta2()));
        let (w1, w2) = (v.theta1(), v.theta2());
        // link 1, a rigid rod turning about the base, and its hub
        let ib1 = a.rho1 * l1.powi(3) / 3.0;
        let mut kinetic = 0.5 * (ib1 + a.ih1_used()) * w1 * w1;
        let mut potential = a.rho1 * l1 * g * (l1 / 2.0) * e1[1];
        // link 2: r = l1 e1 + x e2 + W n2, r_t = l1 θ1' n1 + x θ2' n2 + W_t n2 − W θ2' e2
        let nodes: Vec<(f64, f64)> = (0..4)
            .flat_map(|k| gauss_legendre(12, k as f64 * l2 / 4.0, (k + 1) as f64 * l2 / 4.0))
            .collect();
        for (x, wq) in nodes {
            let Derivatives { w, w_xx, .. } = basis.deflection(c, x);
            let w_t = basis.deflection(c_t, x).w;
            let r_y = l1 * e1[1] + x * e2[1] + w * n2[1];
            let r_t: Vec<f64> = (0..2)
                .map(|i| l1 * w1 * n1[i] + (x * w2 + w_t) * n2[i] - w * w2 * e2[i])
                .collect();
            kinetic += wq * 0.5 * a.rho2 * (r_t[0] * r_t[0] + r_t[1] * r_t[1]);
            potential += wq * (a.rho2 * g * r_y + 0.5 * a.ei2 * w_xx * w_xx);
        }
        // the hub on the root slope, the tip body on the tip (W(l2) = 0)
        let slope_t = |x: f64| basis.deflection(c_t, x).w_x;
        kinetic += 0.5 * a.ih2_used() * (w2 + slope_t(0.0)).powi(2);
        let p_t: Vec<f64> = (0..2).map(|i| l1 * w1 * n1[i] + l2 * w2 * n2[i]).collect();
        kinetic += 0.5 * a.tip_mass * (p_t[0] * p_t[0] + p_t[1] * p_t[1]);
        kinetic += 0.5 * a.tip_inertia * (w2 + slope_t(l2)).powi(2);
        potential += a.tip_mass * g * (l1 * e1[1] + l2 * e2[1]);
        kinetic + potential
    }

    /// The largest drift of the energy over 1 s of the arm falling freely
    /// from rest (no torque, no damping, no contact), and the largest
    /// kinetic energy reached, with step `h`.
    fn energy_drift(h: f64) -> (f64, f64) {
        let p = preset(
            "free-motion",
            &["flex.damping_ratio=0", "surface.rx=-10", "flex.modes=3"],
        );
        let model = ForwardModel::new(&p).expect("the model");
        let zeros = [0.0; 2];
        let arm = unforced(&p, &model, &zeros);
        let (t1, t2) = (p.trajectory.joint1.start, p.trajectory.joint2.start);
        let (start, _) = model.at_rest(t1, t2).expect("an equilibrium");
        let method = GeneralisedAlpha::new(RHO_INF);
        let n = model.dim();
        let mut s = method
            .start(&arm, 0.0, start, DVector::zeros(n))
            .expect("a regular mass matrix");
        let e0 = energy(&p, &model.basis, s.q.as_slice(), s.v.as_slice());
        let still = vec![0.0; n];
        let (mut drift, mut moving) = (0.0f64, 0.0f64);
        for i in 1..=(1.0 / h).round() as usize {
            method.step(&arm, &mut s, h).expect("a step");
            if i % 20 != 0 {
                continue;
            }
            let e = energy(&p, &model.basis, s.q.as_slice(), s.v.as_slice());
            drift = drift.max((e - e0).abs());
            // the kinetic energy: the energy less that of the same pose at rest
            let rest = energy(&p, &model.basis, s.q.as_slice(), &still);
            moving = moving.max(e - rest);
        }
        (drift, moving)
    }

    #[test]
    fn energy_is_conserved_to_the_integrators_accuracy() {
        // the arm falls from rest and swings through large angles, the
        // beam vibrating: every term of (13.8)–(13.9) works
        let (coarse, moving) = energy_drift(2e-4);
        let (fine, _) = energy_drift(1e-4);
        assert!(moving > 1.0, "the arm must move: {moving} J");
        assert!(fine < 1e-5 * moving, "drift {fine} J of {moving} J");
        // second order: halving the step cuts the drift about 4×
        assert!(coarse / fine > 3.0, "{coarse} → {fine}");
    }

    #[test]
    fn the_free_arm_rings_at_the_whole_arm_frequency_of_the_continuum() {
        // no gravity, no torque, no damping, linearised at θ = 0 (a small
        // deflection): the lowest peak of θ2's spectrum is the whole arm's
        // first flexible frequency, 13.87 rad/s from the continuum with
        // link 1's and the hub's inertia in the boundary conditions (the
        // 6×6 determinant of tests/arm_modes.rs and the independent model)
        let p = preset(
            "free-motion",
            &[
                "flex.damping_ratio=0",
                "surface.rx=-10",
                "flex.modes=8",
                "arm.gravity=0",
                "trajectory.joint1.start=0",
                "trajectory.joint2.start=0",
            ],
        );
        let model = ForwardModel::new(&p).expect("the model");
        let zeros = [0.0; 2];
        let arm = unforced(&p, &model, &zeros);
        let n = model.dim();
        let mut q = DVector::zeros(n);
        // a small deflection in the root-moment shape
        q[2 + 8] = 1e-6;
        let method = GeneralisedAlpha::new(RHO_INF);
        let mut s = method
            .start(&arm, 0.0, q, DVector::zeros(n))
            .expect("a regular mass matrix");
        let (h, steps) = (2e-3, 15_000);
        let mut theta2 = Vec::with_capacity(steps);
        for _ in 0..steps {
            method.step(&arm, &mut s, h).expect("a step");
            theta2.push(s.q.theta2());
        }
        let mean = theta2.iter().sum::<f64>() / steps as f64;
        // |Σ w(t) (θ2 − mean) e^{−iωt}| with a Hann window
        let spectrum = |omega: f64| {
            let (mut re, mut im) = (0.0, 0.0);
            for (k, th) in theta2.iter().enumerate() {
                let t = (k + 1) as f64 * h;
                let w = 0.5 - 0.5 * (2.0 * PI * k as f64 / steps as f64).cos();
                re += w * (th - mean) * (omega * t).cos();
                im -= w * (th - mean) * (omega * t).sin();
            }
            re.hypot(im)
        };
        // the peak between 5 and 40 rad/s: scan, then golden section
        let coarse = (0..=350)
            .map(|i| 5.0 + 0.1 * i as f64)
            .max_by(|a, b| spectrum(*a).total_cmp(&spectrum(*b)))
            .expect("a scan");
        let (mut lo, mut hi) = (coarse - 0.1, coarse + 0.1);
        let golden = (5f64.sqrt() - 1.0) / 2.0;
        while hi - lo > 1e-5 {
            let (a, b) = (hi - golden * (hi - lo), lo + golden * (hi - lo));
            if spectrum(a) > spectrum(b) {
                hi = b;
            } else {
                lo = a;
            }
        }
        let omega = (lo + hi) / 2.0;
        assert!((omega / 13.87 - 1.0).abs() < 1e-3, "{omega} rad/s");
    }

    #[test]
    fn a_very_stiff_link_driven_by_the_rigid_torques_tracks_to_micrometres() {
        for id in ["gentle-contact", "free-motion"] {
            let p = preset(id, &["arm.ei2=1e6"]);
            let sol = engine::solved(&p);
            let sim = simulate(&p, &sol, &[TorqueSet::Rigid], None).expect("a run");
            let run = &sim.runs[0];
            assert!(run.converged, "{id}");
            // what remains is the torques' sampling (linear between 1 ms
            // samples): 2 µm on free-motion, 0.02 µm with 4× the samples
            assert!(run.tip.max < 5e-6, "{id}: {} m", run.tip.max);
            assert!(run.chord.max < 5e-6, "{id}: {} rad", run.chord.max);
        }
    }

    #[test]
    fn halving_the_step_again_changes_nothing_measurable() {
        // the accepted run against one with a quarter of its step
        let p = preset("gentle-contact", &[]);
        let sol = engine::solved(&p);
        let sim = simulate(&p, &sol, &[TorqueSet::Flexible], None).expect("a run");
        let run = &sim.runs[0];
        assert!(run.halving_change_m <= HALVING_TOLERANCE * run.tip.max);
        let model = ForwardModel::new(&p).expect("the model");
        let (t1, t2) = (p.trajectory.joint1.start, p.trajectory.joint2.start);
        let (start, _) = model.at_rest(t1, t2).expect("an equilibrium");
        let (tau1, tau2) = TorqueSet::Flexible.torques(&sol);
        let arm = DrivenArm {
            tau1,
            tau2,
            sample_s: p.trajectory.duration / (sol.series.len() - 1) as f64,
            ..unforced(&p, &model, &[])
        };
        let finer = integrate(&arm, &start, &sol.series.t, 0, 4 * run.substeps).expect("a run");
        let moved = (0..sol.series.len())
            .map(|i| (finer.tip_x[i] - run.tip_x[i]).hypot(finer.tip_y[i] - run.tip_y[i]))
            .fold(0.0, f64::max);
        assert!(moved < 1e-3 * run.tip.max, "{moved} m of {} m", run.tip.max);
        // and the figures a user reads do not move in their third digit
        let error: Vec<f64> = (0..sol.series.len())
            .map(|i| (finer.tip_x[i] - sim.tip_x[i]).hypot(finer.tip_y[i] - sim.tip_y[i]))
            .collect();
        let rms = ErrorFigures::of(&error, &sol.series.t, p.trajectory.duration).rms;
        assert!(
            (rms / run.tip.rms - 1.0).abs() < 1e-3,
            "{rms} {}",
            run.tip.rms
        );
    }

    #[test]
    fn held_by_its_holding_torques_the_arm_stays_at_rest() {
        // no motion commanded, the holding torques of (13.10) applied
        // throughout, in contact: the start is an equilibrium of (13.8)
        let p = preset(
            "fig4d",
            &["trajectory.joint1.travel=0", "trajectory.joint2.travel=0"],
        );
        let model = ForwardModel::new(&p).expect("the model");
        let (t1, t2) = (p.trajectory.joint1.start, p.trajectory.joint2.start);
        let (start, hold) = model.at_rest(t1, t2).expect("an equilibrium");
        assert!(
            model
                .contact(&start, &DVector::zeros(model.dim()))
                .in_contact
        );
        let (tau1, tau2) = ([hold.tau1; 2], [hold.tau2; 2]);
        let arm = DrivenArm {
            tau1: &tau1,
            tau2: &tau2,
            sample_s: 1e-3,
            ..unforced(&p, &model, &[])
        };
        let times: Vec<f64> = (0..1001).map(|i| i as f64 * 1e-3).collect();
        let path = integrate(&arm, &start, &times, 0, 2).expect("a run");
        let tip = model.tip(&start, &DVector::zeros(model.dim())).p;
        let moved = (0..1001)
            .map(|i| (path.tip_x[i] - tip[0]).hypot(path.tip_y[i] - tip[1]))
            .fold(0.0, f64::max);
        assert!(moved < 1e-9, "{moved} m");
    }
}
