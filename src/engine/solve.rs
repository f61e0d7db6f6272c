//! The solve as stages, in the model's order (docs/model.md): the flexible
//! model chosen once from the parameters ([`choose_model`]), the motion (§3,
//! [`motion`]), the rigid pass (§4–§6, [`rigid_pass`]), the flexible pass
//! (§7–§8, §13, §14, [`flexible_pass`]) and the summary (§9,
//! [`summarise`]). Buffers are sized once per solve and reused through
//! [`Workspace`]; no stage allocates per sample.

use super::beam::BeamModel;
use super::contact::SurfaceModel;
use super::passes::{self, Drive, FlexReport};
use super::rigid::{self, RigidModel};
use super::root_model::RootBasis;
use super::series::{FlexModel, Series, Solution};
use super::summary::{self, Peak, Summary, Verdict};
use super::trajectory::{JointState, Motion};
use super::trig::{self, ArmTrig};
use super::window;
use super::{kinematics, SolveError, Stop};
use crate::params::{Checked, HubModel, Params, Profile};
use std::f64::consts::TAU;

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
    let report = stages(p, ws, sol, true, p.cost().window_samples_left())?;
    // w_mid and w_max are left out of the finiteness check: W is finite
    // wherever the coefficients are (|W| ≤ Σ |c_k| max|β_k|)
    match sol.largest_deflection() {
        Some(w) if sol.first_non_finite_but_w().is_none() => {
            Ok(summarise(p, report, &sol.series, w))
        }
        // a run that is not finite: the full solve names the first column
        _ => {
            solve_with(p, ws, sol)?;
            Ok(sol.summary.clone())
        }
    }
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

/// The motion (docs/model.md §3): the joint states at `t_i = (i − n_pre) h`
/// (T exactly at its sample; `n_pre` samples of rest before the motion and
/// as many after it) into `s`, resized to them, and the sines and cosines of
/// the joint angles of each sample into `angles`.
fn motion(p: &Params, n_pre: usize, s: &mut Series, angles: &mut Vec<ArmTrig>) {
    let motion = p.trajectory.samples.max(2);
    let duration = p.trajectory.duration;
    let h = window::sample_step(p);
    s.resize(motion + 2 * n_pre);
    angles.clear();
    for (i, t) in s.t.iter_mut().enumerate() {
        *t = if i == n_pre + motion - 1 {
            duration
        } else {
            (i as f64 - n_pre as f64) * h
        };
    }
    let (joint1, joint2) = (&p.trajectory.joint1, &p.trajectory.joint2);
    // the cycloid's sin 2πs and cos 2πs (s = t/T), the same for both joints,
    // turned along the samples (zero phase, cheaply, for the other
    // profiles); held at its ends outside the motion, where the joints rest,
    // so that the turning starts at t = 0 from sin 0 = 0 exactly, however
    // long the exact inverse's window before it
    let cycloidal = [joint1, joint2]
        .iter()
        .any(|j| j.profile == Profile::Cycloidal);
    let phase = s.t.iter().map(|&t| match cycloidal {
        true => TAU * t.clamp(0.0, duration) / duration,
        false => 0.0,
    });
    let (joint1, joint2) = (Motion::new(joint1, duration), Motion::new(joint2, duration));
    for (i, (&t, cycloid)) in s.t.iter().zip(trig::sin_cos_along(phase)).enumerate() {
        let (q1, q2) = (joint1.at_phase(t, cycloid), joint2.at_phase(t, cycloid));
        (s.theta1[i], s.dtheta1[i], s.ddtheta1[i]) = (q1.theta, q1.dtheta, q1.ddtheta);
        (s.theta2[i], s.dtheta2[i], s.ddtheta2[i]) = (q2.theta, q2.dtheta, q2.ddtheta);
    }
    // the sines and cosines of the joint angles, turned along the motion
    angles.extend(
        trig::sin_cos_along(s.theta1.iter().copied())
            .zip(trig::sin_cos_along(s.theta2.iter().copied()))
            .map(|(joint1, joint2)| ArmTrig::from_sin_cos(joint1, joint2)),
    );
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

/// The rigid pass (docs/model.md §4–§6): of each sample of the motion in
/// `s`, the tip (§4), its contact (§5), the rigid hub torques (§6) and the
/// wrist force (5.6), into `s`. Returns the loads with the joints held at
/// rest in the start pose.
fn rigid_pass(p: &Params, s: &mut Series, angles: &[ArmTrig]) -> AtRest {
    let arm = &p.arm;
    let surface = SurfaceModel::new(&p.surface);
    let rigid = RigidModel::new(arm);
    // the tip, its contact and the rigid hub torques (τ1, τ2) of a state
    let rigid_state = |q1: &JointState, q2: &JointState, a: &ArmTrig| {
        let tip =
            kinematics::tip_from_trig(arm.l1, arm.l2, q1, q2, (a.sin1, a.cos1), (a.sin2, a.cos2));
        let contact = surface.evaluate(tip.p, tip.v);
        let e = rigid.generalized(q1, q2, (a.sin_d, a.cos_d), a.cos1, a.cos2);
        let torques = rigid::hub_torques(e, &tip, contact.force);
        (tip, contact, torques)
    };
    for (i, angles) in angles.iter().enumerate() {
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
    match angles.first() {
        Some(a) => {
            let rest = |q: JointState| JointState {
                theta: q.theta,
                dtheta: 0.0,
                ddtheta: 0.0,
            };
            let (r1, r2) = (rest(s.joint1(0)), rest(s.joint2(0)));
            let (_, _, (_, tau2)) = rigid_state(&r1, &r2, a);
            // (7.1) with the joints at rest: f/ρ2 = −g cos θ2
            AtRest {
                load: -arm.gravity * a.cos2,
                tau2,
            }
        }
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
    let mut sm = Summary {
        passes_run: report.passes_run,
        mode_check: report.mode_check,
        exact: report.exact,
        iteration_changes: report.iteration_changes,
        passes_diverged: report.passes_diverged,
        ..Summary::default()
    };
    fill_summary(&mut sm, s, p.arm.l2, w);
    fill_verdict(&mut sm, p.flex.enabled);
    sm
}

/// The figures of docs/model.md §9 from the series, and the peak `w` of
/// |w_max| (m).
fn fill_summary(sm: &mut Summary, s: &Series, l2: f64, w: Peak) {
    sm.contact_intervals = summary::contact_intervals(&s.t, &s.gap);
    // one pass over the samples gathers every peak (the first of the
    // largest), the smallest gap and the largest flexible correction
    let series = [
        &s.force_n,
        &s.tau1_rigid,
        &s.tau2_rigid,
        &s.tau1_flex,
        &s.tau2_flex,
    ];
    let mut peaks = [Peak::default(); 5];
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
    let [force, tau1_rigid, tau2_rigid, tau1_flex, tau2_flex] = peaks;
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
