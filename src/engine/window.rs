//! The exact inverse's window T_pre = T_post (docs/model.md §14): the one
//! rule, used by the solve and by whatever shows the value `auto` stands
//! for (the workbench's step from `auto`, its solve-time estimate).
//!
//! T_pre is `flex.preactuation_s`, or [`WINDOW_DECAYS`] over the slowest
//! unstable eigenvalue λ of the zero dynamics (14.3), at most
//! [`MAX_WINDOW_S`]; either is rounded up to whole samples and cut to the
//! samples the cost budget leaves on either side
//! ([`crate::params::Cost::window_samples_left`]).

use super::eigen::EigenError;
use super::exact_inverse::{ExactError, ZeroDynamics, WINDOW_DECAYS};
use super::root_model::RootBasis;
use super::summary::{WindowChoice, MAX_WINDOW_S};
use crate::params::{Checked, HubModel, Inverse, Params};

/// The window of an exact-inverse run.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Window {
    /// Samples before the motion (and as many after it).
    pub n_pre: usize,
    /// T_pre = T_post = `n_pre` h, s.
    pub preactuation_s: f64,
    /// The slowest unstable eigenvalue of the zero dynamics, 1/s (0: none,
    /// or the zero dynamics cannot be computed).
    pub slowest_unstable: f64,
    /// How the window was chosen.
    pub chosen: WindowChoice,
}

impl Window {
    /// The rule: with `given` (s) that, else ln(1/tolerance)/λ (λ =
    /// `slowest`, 1/s; 0 when there is none; [`WINDOW_DECAYS`]) at most
    /// [`MAX_WINDOW_S`]; rounded up to whole samples of step `h` (s) and at
    /// most `cap` samples.
    pub(crate) fn choose(given: Option<f64>, slowest: f64, h: f64, cap: usize) -> Window {
        let auto = if slowest > 0.0 {
            WINDOW_DECAYS / slowest
        } else {
            0.0
        };
        let (t_pre, mut chosen) = match given {
            Some(t) => (t, WindowChoice::Given),
            None if auto > MAX_WINDOW_S => (MAX_WINDOW_S, WindowChoice::Capped),
            None => (auto, WindowChoice::Auto),
        };
        let wanted = (t_pre / h).ceil().max(0.0);
        if wanted > cap as f64 {
            chosen = WindowChoice::Budget;
        }
        let n_pre = (wanted as usize).min(cap);
        Window {
            n_pre,
            preactuation_s: n_pre as f64 * h,
            slowest_unstable: slowest,
            chosen,
        }
    }
}

/// The exact inverse's basis, zero dynamics and window.
#[derive(Debug, Clone)]
pub(crate) struct ExactPlan {
    /// The root model's basis.
    pub basis: RootBasis,
    /// Why not, when Mz is singular, A's eigenvalues do not converge or its
    /// eigenvectors are not independent.
    pub zero: Result<ZeroDynamics, ExactError>,
    /// The window.
    pub window: Window,
}

/// True when `p` asks for the exact inverse (`flex.inverse = "exact"` with
/// the hub on the root slope).
pub(crate) fn is_exact(p: &Params) -> bool {
    p.flex.enabled && p.flex.hub == HubModel::Root && p.flex.inverse == Inverse::Exact
}

/// The basis, zero dynamics and window of the exact inverse for `p` with
/// sample step `h` (s), the window at most `cap` samples either side; None
/// when `p` does not ask for it. `statics` false leaves the root model's
/// two static shapes out of the basis.
pub(crate) fn plan(
    p: &Params,
    h: f64,
    statics: bool,
    cap: usize,
) -> Result<Option<ExactPlan>, EigenError> {
    if !is_exact(p) {
        return Ok(None);
    }
    let arm = &p.arm;
    let basis = RootBasis::with_statics(arm, p.flex.modes, arm.ih2_used(), statics)?;
    let zero = ZeroDynamics::new(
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
    let window = Window::choose(p.flex.preactuation_s, slowest, h, cap);
    Ok(Some(ExactPlan {
        basis,
        zero,
        window,
    }))
}

/// The sample step of a run of `p`, s (docs/model.md §3: `samples` over
/// [0, T], at least two).
pub(crate) fn sample_step(p: &Params) -> f64 {
    p.trajectory.duration / (p.trajectory.samples.max(2) - 1) as f64
}

/// The window a run of `p` uses, as the solve chooses it (within what the
/// cost budget leaves); None when `p` does not ask for the exact inverse or
/// its basis cannot be built. With `flex.preactuation_s = auto` its
/// `preactuation_s` is the value `auto` stands for.
pub fn exact_window(p: &Checked) -> Option<Window> {
    let cap = p.cost().window_samples_left();
    plan(p, sample_step(p), true, cap)
        .ok()
        .flatten()
        .map(|plan| plan.window)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rule_caps_the_automatic_window_at_ten_seconds_and_at_the_budget() {
        // ln(1e6)/λ = 13.8 s is cut to 10 s; ln(1e6)/λ = 0.345 s is kept,
        // rounded up to whole samples
        assert_eq!(
            WINDOW_DECAYS,
            (1.0 / super::super::exact_inverse::WINDOW_TOLERANCE).ln()
        );
        let capped = Window::choose(None, 1.0, 0.01, usize::MAX);
        assert_eq!((capped.n_pre, capped.chosen), (1000, WindowChoice::Capped));
        let auto = Window::choose(None, 40.0, 0.01, usize::MAX);
        assert_eq!((auto.n_pre, auto.chosen), (35, WindowChoice::Auto));
        // a given window too, is cut to what the budget leaves
        let budget = Window::choose(Some(2.0), 40.0, 0.01, 30);
        assert_eq!((budget.n_pre, budget.chosen), (30, WindowChoice::Budget));
        assert!((budget.preactuation_s - 0.3).abs() < 1e-12);
    }

    #[test]
    fn the_window_shown_for_auto_is_the_one_the_run_uses() {
        let mut p = crate::presets::load_embedded("quintic-profile").unwrap();
        p.flex.hub = HubModel::Root;
        p.flex.inverse = Inverse::Exact;
        let checked = p.check().unwrap();
        let shown = exact_window(&checked).unwrap();
        let run = super::super::solve(&checked)
            .unwrap()
            .summary
            .exact
            .unwrap();
        assert_eq!(shown.preactuation_s, run.preactuation_s);
        assert_eq!(shown.slowest_unstable, run.slowest_unstable);
        assert_eq!(shown.chosen, run.chosen);
        // not asked for: none
        p.flex.inverse = Inverse::OnePass;
        assert_eq!(exact_window(&p.check().unwrap()), None);
    }

    #[test]
    fn the_field_table_states_the_same_cap() {
        // params does not call the engine: its range and its words must
        // agree with MAX_WINDOW_S
        let f = crate::params::field("flex.preactuation_s").unwrap();
        let hi = match f.kind {
            crate::params::Kind::OptionalReal { hi, .. } => hi,
            _ => panic!("{:?}", f.kind),
        };
        assert_eq!(hi, crate::params::Bound::Closed(MAX_WINDOW_S));
        assert!(f.help.contains("at most 10 s"), "{}", f.help);
    }
}
