//! The solve as stages, in the model's order (docs/model.md): the flexible
//! model chosen once from the parameters ([`choose_model`]), the motion (§3,
//! [`motion`]), the rigid pass (§4–§6, [`rigid_pass`]), the flexible pass
//! (§7–§8, §13, §14, [`flexible_pass`]) and the summary (§9,
//! [`summarise`]). Buffers are sized once per solve and reused through
//! [`Workspace`]; no stage allocates per sample.

use super::beam::BeamModel;
use super::fused;
use super::passes::{self, Drive, FlexReport};
use super::root_model::RootBasis;
use super::sample::{MotionSample, MotionSampler, RigidStage};
use super::series::{FlexModel, Series, Solution};
use super::summary::{self, Peak, Summary, Verdict};
use super::trig::ArmTrig;
use super::window;
use super::{SolveError, Stop};
use crate::params::{Checked, HubModel, Params};

/// Reusable buffers of the solver: pass one to [`solve_with`] or
/// [`summarise_only`] to recompute without reallocating.
#[derive(Debug, Default, Clone)]
pub struct Workspace {
    /// The angle functions of each sample, for the flexible pass.
    angles: Vec<ArmTrig>,
    /// The solution [`summarise_only`] works in (its w_mid and w_max are
    /// not filled).
    scratch: Solution,
    /// When to stop part-way ([`Stop`]): never, unless set.
    pub stop: Stop,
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

/// The summary (docs/model.md §9) of checked parameters, equal to
/// `solve(p)?.summary` (the largest |w_max| to 1e-12 relative), without the
/// series nobody reads: w_mid is not computed, and w_max only at the
/// samples whose bound (10.9) exceeds the largest |w_max| found so far. For
/// `run --json`, the sweep's cases, the heat map and the compare views.
/// Peaks in the units of their series (N, N·m, m), times in s. The series
/// the passes read (the motion, the rigid torques, the coefficients of W)
/// are kept in `ws` for the next call; `ws.stop` is looked at between the
/// stages as in [`solve_with`]. A run that is not finite fails as the full
/// solve does, with the same column and time.
pub fn summarise_only(p: &Checked, ws: &mut Workspace) -> Result<Summary, SolveError> {
    let mut sol = std::mem::take(&mut ws.scratch);
    let done = summary_of(p, ws, &mut sol);
    ws.scratch = sol;
    done
}

/// [`summarise_only`] in the solution `sol`.
fn summary_of(p: &Checked, ws: &mut Workspace, sol: &mut Solution) -> Result<Summary, SolveError> {
    let h = window::sample_step(p);
    let model = choose_model(p, h, true, p.cost().window_samples_left())?;
    ws.stop.check()?;
    // the one-pass models in one pass over the samples, keeping no series
    let model = match fused::summary(p, &model, &ws.stop)? {
        Some(sm) => return Ok(sm),
        None if fused::takes(p, &model) => return full_summary(p, ws, sol),
        None => model,
    };
    let report = stages_with(p, ws, sol, h, model)?;
    // w_mid and w_max are left out of the finiteness check: W is finite
    // wherever the coefficients are (|W| ≤ Σ |c_k| max|β_k|)
    match sol.largest_deflection() {
        Some(w) if sol.first_non_finite_but_w().is_none() => {
            Ok(summarise(p, report, &sol.series, w))
        }
        // a run that is not finite: the full solve names the first column
        _ => full_summary(p, ws, sol),
    }
}

/// The summary of the full solve of `p` (which names the first column that
/// is not finite).
fn full_summary(
    p: &Checked,
    ws: &mut Workspace,
    sol: &mut Solution,
) -> Result<Summary, SolveError> {
    solve_with(p, ws, sol)?;
    Ok(sol.summary.clone())
}

/// As [`solve_with`] (without the finiteness check); with the hub on the
/// root slope, `statics` false leaves the two static shapes out of the
/// basis (the sines alone, for checks). The exact inverse's window adds at
/// most `window_cap` samples on either side (what the cost budget leaves).
pub(crate) fn solve_inner(
    p: &Params,
    ws: &mut Workspace,
    sol: &mut Solution,
    statics: bool,
    window_cap: usize,
) -> Result<(), SolveError> {
    let report = stages(p, ws, sol, statics, window_cap)?;
    sol.fill_deflections();
    let w = summary::peak_of(&sol.series.t, &sol.series.w_max);
    sol.summary = summarise(p, report, &sol.series, w);
    Ok(())
}

/// The stages before the summary, into `sol`: the model, the motion, the
/// rigid pass and the flexible pass (w_mid and w_max not filled).
fn stages(
    p: &Params,
    ws: &mut Workspace,
    sol: &mut Solution,
    statics: bool,
    window_cap: usize,
) -> Result<FlexReport, SolveError> {
    let h = window::sample_step(p);
    let model = choose_model(p, h, statics, window_cap)?;
    stages_with(p, ws, sol, h, model)
}

/// [`stages`] with the flexible model chosen, sample step `h` (s).
fn stages_with(
    p: &Params,
    ws: &mut Workspace,
    sol: &mut Solution,
    h: f64,
    model: FlexModel,
) -> Result<FlexReport, SolveError> {
    let n_pre = match &model {
        FlexModel::Exact(plan) => plan.window.n_pre,
        _ => 0,
    };
    ws.stop.check()?;
    motion(p, n_pre, &mut sol.series, &mut ws.angles);
    ws.stop.check()?;
    let at_rest = rigid_pass(p, &mut sol.series, &ws.angles);
    ws.stop.check()?;
    flexible_pass(p, h, model, &ws.angles, &ws.stop, at_rest, sol)
}

/// The flexible model of `p` (docs/model.md §7, §13, §14), chosen once:
/// off, the chord model (§7–§8), the root model (§13), or the exact inverse
/// (§14) with its zero dynamics and window ([`window::plan`]). `h` is the
/// sample step, s.
fn choose_model(
    p: &Params,
    h: f64,
    statics: bool,
    window_cap: usize,
) -> Result<FlexModel, SolveError> {
    let arm = &p.arm;
    if let Some(plan) = window::plan(p, h, statics, window_cap)? {
        return Ok(FlexModel::Exact(Box::new(plan)));
    }
    let model = if !p.flex.enabled {
        FlexModel::Off
    } else if p.flex.hub == HubModel::Root {
        FlexModel::Root(RootBasis::with_statics(
            arm,
            p.flex.modes,
            arm.ih2_used(),
            statics,
        )?)
    } else {
        FlexModel::Chord(BeamModel::new(arm, p.flex.modes, p.flex.method))
    };
    Ok(model)
}

/// The motion (docs/model.md §3, [`MotionSampler`]): the joint states at
/// `t_i = (i − n_pre) h` (T exactly at its sample; `n_pre` samples of rest
/// before the motion and as many after it) into `s`, resized to them, and
/// the sines and cosines of the joint angles of each sample into `angles`.
fn motion(p: &Params, n_pre: usize, s: &mut Series, angles: &mut Vec<ArmTrig>) {
    let mut motion = MotionSampler::new(p, n_pre);
    s.resize(motion.len());
    angles.clear();
    for i in 0..s.len() {
        let m = motion.next_sample(i);
        s.t[i] = m.t;
        (s.theta1[i], s.dtheta1[i], s.ddtheta1[i]) = (m.q1.theta, m.q1.dtheta, m.q1.ddtheta);
        (s.theta2[i], s.dtheta2[i], s.ddtheta2[i]) = (m.q2.theta, m.q2.dtheta, m.q2.ddtheta);
        angles.push(m.trig);
    }
}

/// The joints held at rest in the start pose (for `flex.initial =
/// gravity`): gravity and contact alone.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct AtRest {
    /// The beam's load per unit mass, f/ρ2 = −g cos θ2 ((7.1) at rest), m/s².
    pub load: f64,
    /// The holding torque of joint 2, N·m.
    pub tau2: f64,
}

impl AtRest {
    /// As the passes take it: (f/ρ2, τ2).
    pub(crate) fn pair(self) -> (f64, f64) {
        (self.load, self.tau2)
    }
}

/// The rigid pass (docs/model.md §4–§6, [`RigidStage`]): of each sample of
/// the motion in `s`, the tip (§4), its contact (§5), the rigid hub torques
/// (§6) and the wrist force (5.6), into `s`. Returns the loads with the
/// joints held at rest in the start pose.
fn rigid_pass(p: &Params, s: &mut Series, angles: &[ArmTrig]) -> AtRest {
    let rigid = RigidStage::new(p);
    let sample = |s: &Series, i: usize, trig: ArmTrig| MotionSample {
        t: s.t[i],
        q1: s.joint1(i),
        q2: s.joint2(i),
        trig,
    };
    for (i, &trig) in angles.iter().enumerate() {
        let r = rigid.sample(&sample(s, i, trig));
        (s.tip_x[i], s.tip_y[i]) = (r.tip.p[0], r.tip.p[1]);
        s.gap[i] = r.contact.gap;
        s.contact[i] = r.contact.in_contact;
        s.force_n[i] = r.contact.force_n;
        (s.force_x[i], s.force_y[i]) = (r.contact.force[0], r.contact.force[1]);
        (s.tau1_rigid[i], s.tau2_rigid[i]) = r.tau;
        (s.wrist_x[i], s.wrist_y[i]) = (r.wrist[0], r.wrist[1]);
    }
    match angles.first() {
        Some(&trig) => rigid.at_rest(&sample(s, 0, trig)),
        None => AtRest::default(),
    }
}

/// The flexible pass by the model (docs/model.md §7–§8; §13; §14): the
/// flexible torques (8.3) into `sol.series`, the coefficients of W and
/// the model into `sol` (w_mid and w_max of §10 are not filled). `h` is the sample
/// step, s; `stop` is looked at between the exact inverse's iterations.
fn flexible_pass(
    p: &Params,
    h: f64,
    model: FlexModel,
    angles: &[ArmTrig],
    stop: &Stop,
    at_rest: AtRest,
    sol: &mut Solution,
) -> Result<FlexReport, SolveError> {
    let (s, co) = (&mut sol.series, &mut sol.coefficients);
    let d = Drive {
        p,
        h,
        angles,
        stop,
        at_rest,
    };
    let report = match &model {
        FlexModel::Off => passes::rigid_only(s, co),
        FlexModel::Chord(beam) => passes::chord(d, beam, s, co),
        FlexModel::Root(basis) => passes::root(d, basis, s, co),
        FlexModel::Exact(plan) => {
            let zero = (plan.zero.as_ref()).map_err(|e| SolveError::ExactInverse(e.clone()))?;
            passes::exact(d, &plan.basis, zero, &plan.window, s, co)?
        }
    };
    sol.model = model;
    Ok(report)
}

/// The summary (docs/model.md §9) of the series `s` and what the flexible
/// pass reported: intervals, peaks, the largest correction, the verdict;
/// `w` is the peak of |w_max| (m, at s).
fn summarise(p: &Params, report: FlexReport, s: &Series, w: Peak) -> Summary {
    let mut gathered = Gathered::default();
    for i in 0..s.len() {
        gathered.push(
            s.t[i],
            s.gap[i],
            [
                s.force_n[i],
                s.tau1_rigid[i],
                s.tau2_rigid[i],
                s.tau1_flex[i],
                s.tau2_flex[i],
            ],
        );
    }
    summary_of_gathered(p, report, gathered, w)
}

/// The summary (docs/model.md §9) from the figures gathered over the
/// samples and what the flexible pass reported; `w` is the peak of
/// |w_max| (m, at s).
pub(crate) fn summary_of_gathered(
    p: &Params,
    report: FlexReport,
    gathered: Gathered,
    w: Peak,
) -> Summary {
    let mut sm = Summary {
        passes_run: report.passes_run,
        mode_check: report.mode_check,
        exact: report.exact,
        iteration_changes: report.iteration_changes,
        passes_diverged: report.passes_diverged,
        ..Summary::default()
    };
    gathered.fill(&mut sm, p.arm.l2, w);
    fill_verdict(&mut sm, p.flex.enabled);
    sm
}

/// The figures of docs/model.md §9 gathered sample by sample: the contact
/// intervals, every peak (the first of the largest), the smallest gap and
/// the largest flexible correction.
#[derive(Debug, Clone)]
pub(crate) struct Gathered {
    intervals: summary::Intervals,
    /// Of |F_n|, |τ1_rigid|, |τ2_rigid|, |τ1_flex|, |τ2_flex|.
    peaks: [Peak; 5],
    /// The smallest gap (m) and its time (s).
    min_gap: (f64, f64),
    /// `max|τ_flex − τ_rigid|` of either joint, N·m.
    correction: f64,
}

impl Default for Gathered {
    fn default() -> Self {
        Gathered {
            intervals: summary::Intervals::default(),
            peaks: [Peak::default(); 5],
            min_gap: (f64::INFINITY, 0.0),
            correction: 0.0,
        }
    }
}

impl Gathered {
    /// Take the sample at time `t` (s) with gap `gap` (m) and `[F_n,
    /// τ1_rigid, τ2_rigid, τ1_flex, τ2_flex]` (N, N·m).
    #[inline(always)]
    pub(crate) fn push(&mut self, t: f64, gap: f64, values: [f64; 5]) {
        self.intervals.push(t, gap);
        for (peak, y) in self.peaks.iter_mut().zip(values) {
            let v = y.abs();
            if v > peak.value {
                *peak = Peak { value: v, t };
            }
        }
        if gap < self.min_gap.0 {
            self.min_gap = (gap, t);
        }
        let [_, tau1_rigid, tau2_rigid, tau1_flex, tau2_flex] = values;
        self.correction = self
            .correction
            .max((tau1_flex - tau1_rigid).abs())
            .max((tau2_flex - tau2_rigid).abs());
    }

    /// Into `sm`, with the peak `w` of |w_max| (m) on a link 2 of length
    /// `l2` (m).
    fn fill(self, sm: &mut Summary, l2: f64, w: Peak) {
        sm.contact_intervals = self.intervals.finish();
        let [force, tau1_rigid, tau2_rigid, tau1_flex, tau2_flex] = self.peaks;
        (sm.min_gap, sm.min_gap_t) = self.min_gap;
        sm.peak_force = force;
        (sm.peak_tau1_rigid, sm.peak_tau2_rigid) = (tau1_rigid, tau2_rigid);
        (sm.peak_tau1_flex, sm.peak_tau2_flex) = (tau1_flex, tau2_flex);
        sm.max_flex_correction = self.correction;
        sm.max_w_over_l2 = w.value / l2;
        sm.max_w_t = w.t;
    }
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
