//! The physics of MODEL.md, as a pure function of [`Params`]: no I/O, no
//! globals, no allocation inside the per-sample loops (buffers are sized once
//! per solve and can be reused through [`Workspace`]).
//!
//! The pipeline follows MODEL.md's order: trajectories (§3), tip kinematics
//! (§4), contact (§5), rigid inverse dynamics (§6), the flexible link (§7),
//! flexible torques and Asada passes (§8), the summary (§9).

pub mod beam;
pub mod contact;
pub mod deflection;
pub mod flexible;
pub mod kinematics;
pub mod quadrature;
pub mod reduce;
pub mod rigid;
pub mod summary;
pub mod trajectory;
pub mod trig;

use crate::params::Params;
use beam::{BeamModel, Oscillator};
use contact::SurfaceModel;
use flexible::{Corrections, PassBuffers, PassInputs};
use rigid::RigidModel;
pub use summary::{Peak, Summary, VALIDITY_LIMIT};

/// Index of the `contact` column (written as 1 or 0) in [`COLUMNS`].
pub const CONTACT_COLUMN: usize = 10;

/// The CSV columns of MODEL.md §10, in order.
pub const COLUMNS: [&str; 20] = [
    "t",
    "theta1",
    "theta2",
    "dtheta1",
    "dtheta2",
    "ddtheta1",
    "ddtheta2",
    "tip_x",
    "tip_y",
    "gap",
    "contact",
    "force_n",
    "force_x",
    "force_y",
    "tau1_rigid",
    "tau2_rigid",
    "tau1_flex",
    "tau2_flex",
    "w_mid",
    "w_max",
];

/// The time series of a run, one entry per sample, SI units (MODEL.md §10).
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
    /// Where along the beam w_max is, m from the elbow.
    pub w_max_x: Vec<f64>,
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

    /// The value of CSV column `col` (an index into [`COLUMNS`]) at sample `i`.
    pub fn value(&self, col: usize, i: usize) -> f64 {
        let c: &[f64] = match col {
            0 => &self.t,
            1 => &self.theta1,
            2 => &self.theta2,
            3 => &self.dtheta1,
            4 => &self.dtheta2,
            5 => &self.ddtheta1,
            6 => &self.ddtheta2,
            7 => &self.tip_x,
            8 => &self.tip_y,
            9 => &self.gap,
            CONTACT_COLUMN => return if self.contact[i] { 1.0 } else { 0.0 },
            11 => &self.force_n,
            12 => &self.force_x,
            13 => &self.force_y,
            14 => &self.tau1_rigid,
            15 => &self.tau2_rigid,
            16 => &self.tau1_flex,
            17 => &self.tau2_flex,
            18 => &self.w_mid,
            _ => &self.w_max,
        };
        c[i]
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
            &mut self.w_max_x,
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
    /// Time series of MODEL.md §10 (and the wrist force).
    pub series: Series,
    /// Intervals, peaks, validity, Asada passes.
    pub summary: Summary,
    /// The beam model used (None when the flexible link is off).
    pub beam: Option<BeamModel>,
    /// Basis coefficients of W per sample (row of `beam.basis_len()` per sample).
    pub coeffs: Vec<f64>,
}

impl Solution {
    /// The first CSV column and time (s) where the run is not finite, if any:
    /// parameters in range can still be beyond what f64 arithmetic carries
    /// (EI = 1e-200 N·m², a duration of 1e-50 s), and such a run must be
    /// refused, not shown.
    pub fn first_non_finite(&self) -> Option<(&'static str, f64)> {
        let s = &self.series;
        for (col, name) in COLUMNS.iter().enumerate() {
            if let Some(i) = (0..s.len()).find(|&i| !s.value(col, i).is_finite()) {
                return Some((name, s.t.get(i).copied().unwrap_or(f64::NAN)));
            }
        }
        None
    }

    /// Deflection W(x) (m) of link 2 at sample `i` and `x` m from the elbow; 0
    /// when the flexible link is off.
    pub fn deflection_at(&self, i: usize, x: f64) -> f64 {
        match &self.beam {
            Some(b) => {
                let k = b.basis_len();
                self.coeffs
                    .get(i * k..(i + 1) * k)
                    .map_or(0.0, |c| b.deflection(c, x).0)
            }
            None => 0.0,
        }
    }
}

/// Reusable buffers of the solver: pass one to [`solve_with`] to recompute
/// without reallocating.
#[derive(Debug, Default, Clone)]
pub struct Workspace {
    phase: trajectory::Phase,
    sin1: Vec<f64>,
    cos1: Vec<f64>,
    cos2: Vec<f64>,
    sin_d: Vec<f64>,
    cos_d: Vec<f64>,
    sin2: Vec<f64>,
    load: Vec<f64>,
    mb: Vec<f64>,
    prev_tau2: Vec<f64>,
    pass: PassBuffers,
    corr: Corrections,
    grid: deflection::Grid,
}

/// Solve the inverse dynamics of `p` (assumed valid: see [`Params::validate`]).
pub fn solve(p: &Params) -> Solution {
    let mut ws = Workspace::default();
    let mut sol = Solution::default();
    solve_with(p, &mut ws, &mut sol);
    sol
}

/// As [`solve`], reusing the buffers of `ws` and `sol`.
pub fn solve_with(p: &Params, ws: &mut Workspace, sol: &mut Solution) {
    let n = p.trajectory.samples.max(2);
    let duration = p.trajectory.duration;
    let h = duration / (n - 1) as f64;
    let arm = &p.arm;
    let s = &mut sol.series;
    s.resize(n);
    for v in [
        &mut ws.sin1,
        &mut ws.cos1,
        &mut ws.sin2,
        &mut ws.cos2,
        &mut ws.sin_d,
        &mut ws.cos_d,
        &mut ws.load,
    ] {
        v.resize(n, 0.0);
    }
    let surface = SurfaceModel::new(&p.surface);
    let rigid = RigidModel::new(arm);
    let g = arm.gravity;

    // §3–§6, in three sweeps over the samples, each short enough for the
    // processor to overlap many samples: the joint states, the sines and
    // cosines of the joint angles, then everything that follows from them.
    // Every column is cut to n, so that indexing needs no bounds checks.
    let m1 = trajectory::Motion::new(&p.trajectory.joint1, duration);
    let m2 = trajectory::Motion::new(&p.trajectory.joint2, duration);
    let (t_c, th1_c, th2_c, d1_c, d2_c, dd1_c, dd2_c) = (
        &mut s.t[..n],
        &mut s.theta1[..n],
        &mut s.theta2[..n],
        &mut s.dtheta1[..n],
        &mut s.dtheta2[..n],
        &mut s.ddtheta1[..n],
        &mut s.ddtheta2[..n],
    );
    for (i, t) in t_c.iter_mut().enumerate() {
        // the last sample is exactly at T
        *t = if i == n - 1 { duration } else { i as f64 * h };
    }
    let cycloid = [&p.trajectory.joint1, &p.trajectory.joint2]
        .iter()
        .any(|j| j.profile == crate::params::Profile::Cycloidal);
    ws.phase.fill(t_c, duration, cycloid);
    m1.fill(t_c, &ws.phase, th1_c, d1_c, dd1_c);
    m2.fill(t_c, &ws.phase, th2_c, d2_c, dd2_c);
    let (th1_c, th2_c, d1_c, d2_c, dd1_c, dd2_c) = (
        &s.theta1[..n],
        &s.theta2[..n],
        &s.dtheta1[..n],
        &s.dtheta2[..n],
        &s.ddtheta1[..n],
        &s.ddtheta2[..n],
    );
    let (s1_c, c1_c, s2_c, c2_c) = (
        &mut ws.sin1[..n],
        &mut ws.cos1[..n],
        &mut ws.sin2[..n],
        &mut ws.cos2[..n],
    );
    trig::sin_cos_along(th1_c, s1_c, c1_c);
    trig::sin_cos_along(th2_c, s2_c, c2_c);
    let (tipx_c, tipy_c, gap_c, contact_c, fn_c, fx_c, fy_c) = (
        &mut s.tip_x[..n],
        &mut s.tip_y[..n],
        &mut s.gap[..n],
        &mut s.contact[..n],
        &mut s.force_n[..n],
        &mut s.force_x[..n],
        &mut s.force_y[..n],
    );
    let (tau1_c, tau2_c, wx_c, wy_c) = (
        &mut s.tau1_rigid[..n],
        &mut s.tau2_rigid[..n],
        &mut s.wrist_x[..n],
        &mut s.wrist_y[..n],
    );
    let (sind_c, cosd_c, load_c) = (&mut ws.sin_d[..n], &mut ws.cos_d[..n], &mut ws.load[..n]);
    for i in 0..n {
        let q1 = trajectory::JointState {
            theta: th1_c[i],
            dtheta: d1_c[i],
            ddtheta: dd1_c[i],
        };
        let q2 = trajectory::JointState {
            theta: th2_c[i],
            dtheta: d2_c[i],
            ddtheta: dd2_c[i],
        };
        let (s1, c1, s2, c2) = (s1_c[i], c1_c[i], s2_c[i], c2_c[i]);
        let (sd, cd) = (s2 * c1 - c2 * s1, c2 * c1 + s2 * s1);
        let tip = kinematics::tip_from_trig(arm.l1, arm.l2, &q1, &q2, (s1, c1), (s2, c2));
        let c = surface.evaluate(tip.p, tip.v);
        let e = rigid.generalized(&q1, &q2, (sd, cd), c1, c2);
        let (tau1, tau2) = rigid::hub_torques(e, &tip, c.force);
        tipx_c[i] = tip.p[0];
        tipy_c[i] = tip.p[1];
        gap_c[i] = c.gap;
        contact_c[i] = c.in_contact;
        fn_c[i] = c.force_n;
        fx_c[i] = c.force[0];
        fy_c[i] = c.force[1];
        tau1_c[i] = tau1;
        tau2_c[i] = tau2;
        wx_c[i] = arm.tip_mass * tip.a[0] - c.force[0];
        wy_c[i] = arm.tip_mass * (tip.a[1] + g) - c.force[1];
        sind_c[i] = sd;
        cosd_c[i] = cd;
        load_c[i] = -(g * c2 + arm.l1 * (q1.ddtheta * cd + q1.dtheta * q1.dtheta * sd));
    }

    let mut summary = Summary {
        passes_run: 0,
        ..Summary::default()
    };
    if p.flex.enabled {
        let beam = BeamModel::new(arm, p.flex.modes, p.flex.method);
        let osc: Vec<Oscillator> = beam
            .omega
            .iter()
            .map(|&w| Oscillator::new(w, p.flex.damping_ratio, h))
            .collect();
        let inputs = PassInputs {
            h,
            l1: arm.l1,
            gravity: g,
            zeta: p.flex.damping_ratio,
            initial: p.flex.initial,
            dtheta1: &s.dtheta1,
            ddtheta1: &s.ddtheta1,
            theta2: &s.theta2,
            dtheta2: &s.dtheta2,
            ddtheta2: &s.ddtheta2,
            sin_d: &ws.sin_d,
            cos_d: &ws.cos_d,
            sin2: &ws.sin2,
            load: &ws.load,
        };
        let passes = asada(
            &beam,
            &osc,
            &inputs,
            &s.tau2_rigid,
            p.flex.iterations,
            &mut ws.mb,
            &mut ws.prev_tau2,
            &mut ws.pass,
            &mut ws.corr,
            &mut sol.coeffs,
        );
        summary.iteration_changes = passes.changes;
        summary.passes_diverged = passes.diverged;
        summary.passes_run = passes.run;
        for (flex, (rigid, d)) in [
            (&mut s.tau1_flex, (&s.tau1_rigid, &ws.corr.d_tau1)),
            (&mut s.tau2_flex, (&s.tau2_rigid, &ws.corr.d_tau2)),
        ] {
            for (f, (r, d)) in flex.iter_mut().zip(rigid.iter().zip(d.iter())) {
                *f = r + d;
            }
        }
        ws.grid.prepare(&beam);
        ws.grid
            .fill(&sol.coeffs, &mut s.w_mid, &mut s.w_max, &mut s.w_max_x);
        sol.beam = Some(beam);
    } else {
        s.w_mid.fill(0.0);
        s.w_max.fill(0.0);
        s.w_max_x.fill(0.0);
        s.tau1_flex.copy_from_slice(&s.tau1_rigid);
        s.tau2_flex.copy_from_slice(&s.tau2_rigid);
        sol.beam = None;
        sol.coeffs.clear();
    }
    fill_summary(&mut summary, s, arm.l2);
    sol.summary = summary;
}

struct Passes {
    changes: Vec<f64>,
    diverged: bool,
    run: usize,
}

/// Asada's passes (MODEL.md §8). Leaves in `corr` and `coeffs` the pass that
/// is returned: the last one if the changes shrink throughout, else the first.
#[allow(clippy::too_many_arguments)]
fn asada(
    beam: &BeamModel,
    osc: &[Oscillator],
    inputs: &PassInputs<'_>,
    tau2_rigid: &[f64],
    iterations: usize,
    mb: &mut Vec<f64>,
    prev_tau2: &mut Vec<f64>,
    buf: &mut PassBuffers,
    corr: &mut Corrections,
    coeffs: &mut Vec<f64>,
) -> Passes {
    mb.clear();
    mb.extend_from_slice(tau2_rigid);
    let mut changes = Vec::new();
    let mut diverged = false;
    let mut run = 0;
    for k in 1..=iterations.max(1) {
        flexible::pass(beam, osc, inputs, mb, buf, corr, coeffs);
        run = k;
        // tau2_flex of this pass, kept in prev_tau2 for the next comparison
        let finite = reduce::all_finite(&corr.d_tau2)
            && reduce::all_finite(&corr.d_tau1)
            && reduce::all_finite(coeffs);
        if !finite {
            diverged = true;
            break;
        }
        if k > 1 {
            let c = corr
                .d_tau2
                .iter()
                .zip(tau2_rigid)
                .zip(prev_tau2.iter())
                .map(|((d, r), prev)| (r + d - prev).abs())
                .fold(0.0, f64::max);
            let grew = changes.last().is_some_and(|&last| c > last);
            changes.push(c);
            if grew || !c.is_finite() {
                diverged = true;
                break;
            }
        }
        if k == iterations {
            break;
        }
        prev_tau2.clear();
        prev_tau2.extend(tau2_rigid.iter().zip(&corr.d_tau2).map(|(r, d)| r + d));
        mb.clear();
        mb.extend_from_slice(prev_tau2);
    }
    if diverged && run > 1 {
        mb.clear();
        mb.extend_from_slice(tau2_rigid);
        flexible::pass(beam, osc, inputs, mb, buf, corr, coeffs);
    }
    Passes {
        changes,
        diverged,
        run,
    }
}

fn fill_summary(sm: &mut Summary, s: &Series, l2: f64) {
    sm.contact_intervals = summary::contact_intervals(&s.t, &s.gap);
    // the smallest gap and the first time it occurs
    let min_gap = reduce::min(&s.gap);
    let at = s.gap.iter().position(|&g| g == min_gap);
    sm.min_gap = min_gap;
    sm.min_gap_t = at.and_then(|i| s.t.get(i)).copied().unwrap_or(0.0);
    sm.peak_force = summary::peak_abs(&s.t, &s.force_n);
    sm.peak_tau1_rigid = summary::peak_abs(&s.t, &s.tau1_rigid);
    sm.peak_tau2_rigid = summary::peak_abs(&s.t, &s.tau2_rigid);
    sm.peak_tau1_flex = summary::peak_abs(&s.t, &s.tau1_flex);
    sm.peak_tau2_flex = summary::peak_abs(&s.t, &s.tau2_flex);
    sm.max_flex_correction = reduce::max_abs_diff(&s.tau1_flex, &s.tau1_rigid)
        .max(reduce::max_abs_diff(&s.tau2_flex, &s.tau2_rigid));
    let w = summary::peak_abs(&s.t, &s.w_max);
    sm.max_w_over_l2 = w.value / l2;
    sm.max_w_t = w.t;
    sm.flex_valid = sm.max_w_over_l2 <= VALIDITY_LIMIT;
}
