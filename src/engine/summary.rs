//! What a run amounts to (docs/model.md §9): contact intervals refined by
//! interpolation, minimum gap, peaks with their times, validity.

use serde::Serialize;

/// Threshold of `max|W|/l2` above which the flexible model is outside its
/// validity (small deflections).
pub const VALIDITY_LIMIT: f64 = 0.05;

/// How much the last two modes may move the flexible correction, as a
/// fraction of it, for the correction to count as converged in N
/// (docs/model.md §9, (9.2)).
pub const CONVERGENCE_SHARE: f64 = 0.1;

/// How much the last two modes may move the flexible correction, as a
/// fraction of the largest rigid torque, however large a share of the
/// correction that is: a change this small is lost in the torques
/// themselves (docs/model.md §9, (9.2)).
pub const CONVERGENCE_FLOOR: f64 = 0.01;

/// Which beam the convergence check compares with.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum FewerModes {
    /// The chord model with `flex.modes` two lower: the same result as a run
    /// with that setting.
    #[default]
    Sines,
    /// The hub-on-root model's pass on its lowest coupled modes, its two
    /// highest left out.
    Coupled,
}

/// The flexible correction with fewer modes next to the run's own
/// (docs/model.md §9, (9.2)).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct ModeCheck {
    /// What the modes counted are.
    pub kind: FewerModes,
    /// The run's modes: `flex.modes` (chord model) or coupled modes (root).
    pub modes: usize,
    /// The fewer modes compared.
    pub fewer: usize,
    /// The largest flexible correction with `fewer` modes, N·m.
    pub correction: f64,
}

/// The verdict on the flexible model (docs/model.md §9): the first rule
/// that the run fails, or valid.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    /// The flexible link is off: the rigid model only.
    RigidOnly,
    /// Every rule holds.
    #[default]
    Valid,
    /// The deflection is not small (9.1).
    OutsideValidity,
    /// The correction is not finite.
    NotFinite,
    /// The correction moves with the number of modes (9.2).
    NotConverged,
    /// The correction exceeds the rigid torque it corrects (9.3).
    ExceedsRigid,
}

impl Verdict {
    /// The verdict of a run of the flexible model: `w_over_l2` is max|W|/l2,
    /// `correction` the largest flexible correction (N·m), `rigid` the
    /// largest rigid hub torque (N·m), `check` the correction with fewer
    /// modes, if computed. Rules (9.1)–(9.3), in that order.
    pub fn judge(w_over_l2: f64, correction: f64, rigid: f64, check: Option<&ModeCheck>) -> Self {
        // a deflection that is not a number is not small either
        let small = w_over_l2 <= VALIDITY_LIMIT;
        if !small {
            Verdict::OutsideValidity
        } else if !correction.is_finite() || check.is_some_and(|c| !c.correction.is_finite()) {
            Verdict::NotFinite
        } else if check.is_some_and(|c| !converged(correction, c.correction, rigid)) {
            Verdict::NotConverged
        } else if correction > rigid {
            Verdict::ExceedsRigid
        } else {
            Verdict::Valid
        }
    }
}

/// (9.2): the correction `now` (N·m) and the one with fewer modes `fewer`
/// differ by at most [`CONVERGENCE_SHARE`] of `now`, or by at most
/// [`CONVERGENCE_FLOOR`] of the largest rigid torque `rigid` (N·m).
pub fn converged(now: f64, fewer: f64, rigid: f64) -> bool {
    let change = (now - fewer).abs();
    change <= convergence_tolerance(now, rigid)
}

/// The largest change (N·m) of the correction `now` that (9.2) allows, with
/// `rigid` the largest rigid torque (N·m).
pub fn convergence_tolerance(now: f64, rigid: f64) -> f64 {
    (CONVERGENCE_SHARE * now.abs()).max(CONVERGENCE_FLOOR * rigid.abs())
}

/// A peak of a series: its largest absolute value and when it occurs.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct Peak {
    /// Largest |value| over the run (unit of the series).
    pub value: f64,
    /// Time of that value, s.
    pub t: f64,
}

/// The summary of a run.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Summary {
    /// Contact intervals `[start, end]`, s, refined by linear interpolation of the gap.
    pub contact_intervals: Vec<(f64, f64)>,
    /// Smallest gap over the run, m.
    pub min_gap: f64,
    /// Time of the smallest gap, s.
    pub min_gap_t: f64,
    /// Peak contact force, N.
    pub peak_force: Peak,
    /// Peak |tau1_rigid|, N·m.
    pub peak_tau1_rigid: Peak,
    /// Peak |tau2_rigid|, N·m.
    pub peak_tau2_rigid: Peak,
    /// Peak |tau1_flex|, N·m.
    pub peak_tau1_flex: Peak,
    /// Peak |tau2_flex|, N·m.
    pub peak_tau2_flex: Peak,
    /// Largest |tau_flex − tau_rigid| of either joint, N·m (the flexible correction).
    pub max_flex_correction: f64,
    /// max over the run of |W| / l2.
    pub max_w_over_l2: f64,
    /// Time of that maximum, s.
    pub max_w_t: f64,
    /// The flexible correction with fewer modes (None with the flexible link
    /// off, or the exact inverse).
    pub mode_check: Option<ModeCheck>,
    /// The verdict on the flexible model (docs/model.md §9).
    pub verdict: Verdict,
    /// True when the verdict is [`Verdict::Valid`] or [`Verdict::RigidOnly`].
    pub flex_valid: bool,
    /// c_k = max_t |tau2_flex(pass k) − tau2_flex(pass k−1)|, N·m, k = 2…
    pub iteration_changes: Vec<f64>,
    /// True when the Asada passes grew instead of settling (first pass returned).
    pub passes_diverged: bool,
    /// How many passes were run.
    pub passes_run: usize,
    /// With the exact inverse (docs/model.md §14): the window before and
    /// after the motion, its torques, and when they leave their values at
    /// rest.
    pub exact: Option<ExactWindow>,
}

/// What the exact inverse's window came to (docs/model.md §14).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ExactWindow {
    /// T_pre = T_post, s: the series run over [−T_pre, T + T_post].
    pub preactuation_s: f64,
    /// The slowest unstable eigenvalue of the zero dynamics, 1/s.
    pub slowest_unstable: f64,
    /// How the window was chosen.
    pub chosen: WindowChoice,
    /// The first time a flexible torque departs from its value at −T_pre by
    /// more than [`DEPARTURE`] of its largest departure, s (None: they never
    /// do).
    pub departs_s: Option<f64>,
    /// Fixed-point iterations of the bracket.
    pub iterations: usize,
}

/// How the exact inverse's window was chosen.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum WindowChoice {
    /// ln(10⁶)/λ, λ the slowest unstable eigenvalue.
    #[default]
    Auto,
    /// `flex.preactuation_s`.
    Given,
    /// ln(10⁶)/λ was longer than [`MAX_WINDOW_S`], and the window was cut to
    /// it: the torque before it is left out.
    Capped,
    /// The window was longer than the samples the cost budget leaves
    /// (`params::cost`), and was cut to them: the torque before it is left
    /// out.
    Budget,
}

/// The longest window the exact inverse chooses by itself, s (the range of
/// `flex.preactuation_s`).
pub const MAX_WINDOW_S: f64 = 10.0;

/// The fraction of a torque's largest change from its value at rest that
/// counts as having left it.
pub const DEPARTURE: f64 = 1e-3;

/// The peak of |y| over the samples at times `t` (s): the first of the
/// largest; value 0 at t = 0 for a series that is all zeros.
pub(crate) fn peak_of(t: &[f64], y: &[f64]) -> Peak {
    let mut peak = Peak::default();
    for (&t, v) in t.iter().zip(y) {
        if v.abs() > peak.value {
            peak = Peak { value: v.abs(), t };
        }
    }
    peak
}

impl Summary {
    /// The last recorded pass-to-pass change, N·m (None for one pass).
    pub fn last_iteration_change(&self) -> Option<f64> {
        self.iteration_changes.last().copied()
    }
}

/// Contact intervals from the sampled gap (contact while gap > 0). The ends
/// are where the linear interpolant of the gap crosses zero between the
/// bracketing samples; a run of contact that starts at the first sample
/// starts at the first time, one reaching the last sample ends at the last.
pub fn contact_intervals(t: &[f64], gap: &[f64]) -> Vec<(f64, f64)> {
    let mut intervals = Intervals::default();
    for (&t, &g) in t.iter().zip(gap) {
        intervals.push(t, g);
    }
    intervals.finish()
}

/// [`contact_intervals`] sample by sample: what is carried from one sample
/// to the next.
#[derive(Debug, Clone, Default)]
pub(crate) struct Intervals {
    /// The intervals closed so far, s.
    out: Vec<(f64, f64)>,
    /// The start of the interval open now, s.
    start: Option<f64>,
    /// The sample before: (t in s, gap in m).
    before: Option<(f64, f64)>,
}

impl Intervals {
    /// Take the next sample, at time `t` (s) with gap `gap` (m).
    #[inline(always)]
    pub(crate) fn push(&mut self, t: f64, gap: f64) {
        // zero of the gap between the sample before and this one (signs
        // differ or one is 0)
        let crossing = |(t0, g0): (f64, f64)| {
            let frac = if gap != g0 { g0 / (g0 - gap) } else { 0.0 };
            t0 + frac.clamp(0.0, 1.0) * (t - t0)
        };
        let inside = gap > 0.0;
        match (inside, self.start, self.before) {
            (true, None, None) => self.start = Some(t),
            (true, None, Some(b)) => self.start = Some(crossing(b)),
            (false, Some(s), Some(b)) => {
                let e = crossing(b);
                if e > s {
                    self.out.push((s, e));
                }
                self.start = None;
            }
            _ => {}
        }
        self.before = Some((t, gap));
    }

    /// The intervals of the samples taken, s.
    pub(crate) fn finish(mut self) -> Vec<(f64, f64)> {
        if let (Some(s), Some((e, _))) = (self.start, self.before) {
            if e > s {
                self.out.push((s, e));
            }
        }
        self.out
    }
}

/// The stretches of `[0, duration]` (s) outside every contact interval, of
/// non-zero length: where the tip is off the surface. `contact` are
/// [`Summary::contact_intervals`], s, in time order. A run whose series
/// do not start at 0 (the exact inverse's) takes [`separations_over`].
pub fn separations(contact: &[(f64, f64)], duration: f64) -> Vec<(f64, f64)> {
    separations_over(contact, [0.0, duration])
}

/// The stretches of the time span `[start, end]` (s) outside every contact
/// interval, of non-zero length: [`separations`] over a run's own span,
/// such as the exact inverse's `[−T_pre, T + T_post]` ([`time_span`]).
pub fn separations_over(contact: &[(f64, f64)], span: [f64; 2]) -> Vec<(f64, f64)> {
    let [start, end] = span;
    let mut out = Vec::new();
    let mut t = start;
    for (a, b) in contact {
        if *a > t {
            out.push((t, a.min(end)));
        }
        t = t.max(*b);
    }
    if end > t {
        out.push((t, end));
    }
    out.retain(|(a, b)| b > a);
    out
}

/// The first and last of the sample times `t` (s, ascending): `[0, T]` for
/// a one-pass run, `[−T_pre, T + T_post]` with the exact inverse
/// (docs/model.md §14). None for fewer than two samples or a span that is
/// not a positive, finite length.
pub fn time_span(t: &[f64]) -> Option<[f64; 2]> {
    let (&first, &last) = (t.first()?, t.last()?);
    (last > first && (last - first).is_finite()).then_some([first, last])
}

/// The stretches of the time span `span` (s) outside the motion `[0,
/// duration]`: with the exact inverse, the pre-actuation `[−T_pre, 0]`, where
/// the torques already move while the joints rest, and the settling `[T, T +
/// T_post]`. Empty for a span that is the motion itself (a one-pass run).
pub fn beyond_motion(span: [f64; 2], duration: f64) -> Vec<(f64, f64)> {
    let [start, end] = span;
    let mut out = Vec::new();
    if start < 0.0 {
        out.push((start, end.min(0.0)));
    }
    if end > duration {
        out.push((start.max(duration), end));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_verdicts_rules_in_order() {
        let check = |fewer| ModeCheck {
            kind: FewerModes::Sines,
            modes: 8,
            fewer: 6,
            correction: fewer,
        };
        let judge = |w, c, r, f: Option<f64>| Verdict::judge(w, c, r, f.map(check).as_ref());
        assert_eq!(judge(0.04, 1.0, 5.0, Some(0.95)), Verdict::Valid);
        assert_eq!(judge(0.04, 1.0, 5.0, None), Verdict::Valid);
        assert_eq!(judge(0.06, 1.0, 5.0, Some(0.95)), Verdict::OutsideValidity);
        assert_eq!(judge(f64::NAN, 1.0, 5.0, None), Verdict::OutsideValidity);
        assert_eq!(judge(0.04, f64::INFINITY, 5.0, None), Verdict::NotFinite);
        // 13.4 N·m at N = 8 against 10.9 at N = 6: a fifth of the correction
        assert_eq!(judge(0.04, 13.4, 5.0, Some(10.9)), Verdict::NotConverged);
        // a change of 10 % of the correction is allowed, or of 1 % of the
        // rigid torque however large a share of a small correction
        assert_eq!(judge(0.04, 1.0, 5.0, Some(0.91)), Verdict::Valid);
        assert_eq!(judge(0.04, 1.0, 5.0, Some(0.85)), Verdict::NotConverged);
        assert_eq!(judge(0.04, 0.01, 5.0, Some(0.055)), Verdict::Valid);
        assert_eq!(judge(0.04, 0.01, 5.0, Some(0.065)), Verdict::NotConverged);
        // converged, but larger than the rigid torque it corrects
        assert_eq!(judge(0.04, 6.25, 5.19, Some(6.2)), Verdict::ExceedsRigid);
        assert_eq!(judge(0.04, 6.25, 5.19, None), Verdict::ExceedsRigid);
    }

    #[test]
    fn intervals_interpolate_crossings() {
        let t = [0.0, 1.0, 2.0, 3.0, 4.0];
        let g = [0.0, 1.0, 1.0, -1.0, -1.0];
        assert_eq!(contact_intervals(&t, &g), vec![(0.0, 2.5)]);
        let g = [1.0, -3.0, -1.0, 1.0, 2.0];
        assert_eq!(contact_intervals(&t, &g), vec![(0.0, 0.25), (2.5, 4.0)]);
        assert!(contact_intervals(&t, &[0.0; 5]).is_empty());
    }

    #[test]
    fn separations_fill_between_contacts() {
        assert_eq!(separations(&[(0.0, 2.0)], 2.0), vec![]);
        assert_eq!(
            separations(&[(0.0, 0.5), (1.5, 2.0)], 2.0),
            vec![(0.5, 1.5)]
        );
        assert_eq!(separations(&[], 2.0), vec![(0.0, 2.0)]);
        assert_eq!(
            separations(&[(0.2, 1.0)], 2.0),
            vec![(0.0, 0.2), (1.0, 2.0)]
        );
    }

    #[test]
    fn separations_over_a_span_that_starts_before_zero() {
        // the exact inverse's span [−0.3, 2.3]: the stretches before the
        // first contact and after the last start and end with the span
        let span = [-0.3, 2.3];
        assert_eq!(separations_over(&[], span), vec![(-0.3, 2.3)]);
        assert_eq!(
            separations_over(&[(0.2, 1.0)], span),
            vec![(-0.3, 0.2), (1.0, 2.3)]
        );
        assert_eq!(separations_over(&[(-0.3, 2.3)], span), vec![]);
        assert_eq!(
            separations_over(&[(-0.3, 0.5), (1.5, 2.3)], span),
            vec![(0.5, 1.5)]
        );
        // over [0, T] it is `separations`
        let contact = [(0.2, 1.0), (1.5, 1.8)];
        assert_eq!(
            separations_over(&contact, [0.0, 2.0]),
            separations(&contact, 2.0)
        );
    }

    #[test]
    fn the_span_and_what_lies_beyond_the_motion() {
        assert_eq!(time_span(&[0.0, 1.0, 2.0]), Some([0.0, 2.0]));
        assert_eq!(time_span(&[-0.25, 0.0, 2.25]), Some([-0.25, 2.25]));
        assert_eq!(time_span(&[1.0]), None);
        assert_eq!(time_span(&[]), None);
        // one pass: the span is the motion, nothing beyond it
        assert!(beyond_motion([0.0, 2.0], 2.0).is_empty());
        assert_eq!(
            beyond_motion([-0.25, 2.25], 2.0),
            vec![(-0.25, 0.0), (2.0, 2.25)]
        );
    }
}
