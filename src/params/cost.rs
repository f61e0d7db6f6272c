//! What a solve will cost, estimated before any work from the sizes that
//! set it (docs/model.md, "The check", (C.1)): the samples, the flexible
//! basis and the passes over them. A run whose estimate is above
//! [`BUDGET_SECONDS`] or [`BUDGET_BYTES`] is refused by the check, in one
//! line that names the cost and the setting to change.
//!
//! The figures per sample are the release build's on one core, measured
//! with the release binary on the paper's arm (fig4d, gentle-contact) at
//! 3, 16 and 32 modes.

use super::{HubModel, Inverse, Method, ParamError, Params};

/// The most one solve may take, s (one core, release build).
pub const BUDGET_SECONDS: f64 = 10.0;

/// The most memory one solve may hold, bytes (1 GiB).
pub const BUDGET_BYTES: f64 = 1024.0 * 1024.0 * 1024.0;

/// The motion, tip, contact and rigid torques of one sample, s.
const RIGID_S: f64 = 40e-9;
/// One basis function of a one-pass flexible model at one sample, s
/// (pass, W on the w_max grid and the search).
const FLEX_S: f64 = 70e-9;
/// One round of the exact inverse's fixed point at one sample, s, and what
/// each basis function adds to it.
const EXACT_ROUND_S: f64 = 0.5e-6;
const EXACT_ROUND_BASIS_S: f64 = 0.5e-6;
/// The rounds the estimate counts on: the paper's cases settle in 9 (a
/// fixed point that does not settle stops at its own limit).
const EXACT_ROUNDS: f64 = 12.0;
/// The series, angle functions and root moment of one sample, bytes.
const SAMPLE_BYTES: f64 = 240.0;
/// One basis coefficient of one sample, bytes (the elastic coordinates).
const COEFFICIENT_BYTES: f64 = 8.0;
/// What the exact inverse keeps per sample beyond the one-pass models,
/// bytes (the arm samples), and per basis function (the zero dynamics'
/// complex state), bytes.
const EXACT_SAMPLE_BYTES: f64 = 200.0;
const EXACT_COEFFICIENT_BYTES: f64 = 90.0;

/// The estimated cost of solving some parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cost {
    /// Samples of the motion.
    pub samples: usize,
    /// Samples the exact inverse's window adds when it is given
    /// (`flex.preactuation_s`), both sides; an automatic window is cut by
    /// the engine to what the budget leaves ([`Cost::window_samples_left`]).
    pub window_samples: usize,
    /// Functions of the flexible basis (0 with the flexible link off).
    pub basis: usize,
    /// Passes over the samples (Asada's passes; 1 otherwise).
    pub passes: usize,
    /// Whether the flexible torques are the exact inverse's.
    pub exact: bool,
    /// Estimated time, s.
    pub seconds: f64,
    /// Estimated peak memory, bytes.
    pub bytes: f64,
}

impl Cost {
    /// Time per sample, s.
    fn seconds_per_sample(basis: usize, passes: usize, exact: bool) -> f64 {
        let b = basis as f64;
        if exact {
            RIGID_S + EXACT_ROUNDS * (EXACT_ROUND_S + EXACT_ROUND_BASIS_S * b)
        } else {
            RIGID_S + passes as f64 * b * FLEX_S
        }
    }

    /// Memory per sample, bytes.
    fn bytes_per_sample(basis: usize, exact: bool) -> f64 {
        let b = basis as f64;
        let extra = if exact {
            EXACT_SAMPLE_BYTES + EXACT_COEFFICIENT_BYTES * b
        } else {
            0.0
        };
        SAMPLE_BYTES + COEFFICIENT_BYTES * b + extra
    }

    /// How many samples the budget holds at this basis and pass count.
    fn samples_within_budget(&self) -> usize {
        let by_time =
            BUDGET_SECONDS / Self::seconds_per_sample(self.basis, self.passes, self.exact);
        let by_memory = BUDGET_BYTES / Self::bytes_per_sample(self.basis, self.exact);
        by_time.min(by_memory).floor() as usize
    }

    /// The samples the exact inverse's window may add on either side and
    /// keep the solve within the budget (a window given by
    /// `flex.preactuation_s` was counted by the check, and fits).
    pub fn window_samples_left(&self) -> usize {
        self.samples_within_budget().saturating_sub(self.samples) / 2
    }

    /// Refuse a cost above the budget, naming it and what to change.
    pub fn within_budget(&self) -> Result<(), ParamError> {
        if self.seconds <= BUDGET_SECONDS && self.bytes <= BUDGET_BYTES {
            return Ok(());
        }
        let fit = self
            .samples_within_budget()
            .saturating_sub(self.window_samples);
        let what = if self.exact {
            "the exact inverse"
        } else if self.basis > 0 {
            "the flexible solve"
        } else {
            "the rigid solve"
        };
        let window = if self.window_samples > 0 {
            format!(" and {} in the window", self.window_samples)
        } else {
            String::new()
        };
        let remedy = if fit >= 5 {
            format!("lower trajectory.samples to at most {fit}")
        } else {
            "lower flex.preactuation_s".to_string()
        };
        let others = match (self.basis > 0, self.passes > 1) {
            (true, true) => ", flex.modes or flex.iterations",
            (true, false) => " or flex.modes",
            _ => "",
        };
        let passes = match self.passes {
            1 => "1 pass".to_string(),
            n => format!("{n} passes"),
        };
        Err(ParamError::TooCostly(format!(
            "{what} would take about {:.0} s and {:.0} MB ({} samples{window} × {} basis functions × {passes}), over the budget of {BUDGET_SECONDS:.0} s and {:.0} MB: {remedy}{others}",
            self.seconds,
            self.bytes / 1e6,
            self.samples,
            self.basis,
            BUDGET_BYTES / 1e6,
        )))
    }
}

/// The cost of solving `p` (in range and combination).
pub fn estimate(p: &Params) -> Cost {
    let f = &p.flex;
    let samples = p.trajectory.samples.max(2);
    let exact = f.enabled && f.hub == HubModel::Root && f.inverse == Inverse::Exact;
    let basis = if !f.enabled {
        0
    } else if f.hub == HubModel::Root || f.method == Method::Shifting {
        // the sines and the two boundary (or static) shapes
        f.modes + 2
    } else {
        f.modes
    };
    let passes = if f.enabled && f.hub == HubModel::Chord {
        f.iterations.max(1)
    } else {
        1
    };
    let h = p.trajectory.duration / (samples - 1) as f64;
    let window_samples = match (exact, f.preactuation_s) {
        (true, Some(t)) if h > 0.0 => 2.0 * (t / h).ceil(),
        _ => 0.0,
    };
    // a window too long for usize is far over any budget
    let total = samples as f64 + window_samples;
    Cost {
        samples,
        window_samples: window_samples.min(usize::MAX as f64 / 4.0) as usize,
        basis,
        passes,
        exact,
        seconds: total * Cost::seconds_per_sample(basis, passes, exact),
        bytes: total * Cost::bytes_per_sample(basis, exact),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_papers_cases_are_far_within_the_budget() {
        let c = estimate(&Params::default());
        assert!(c.seconds < 0.01 * BUDGET_SECONDS, "{c:?}");
        assert!(c.bytes < 0.01 * BUDGET_BYTES, "{c:?}");
    }

    #[test]
    fn a_refusal_names_the_cost_and_the_setting_to_change() {
        let mut p = Params::default();
        p.trajectory.samples = 1_000_000;
        p.flex.iterations = 50;
        let e = estimate(&p).within_budget().unwrap_err().to_string();
        assert!(e.contains("trajectory.samples"), "{e}");
        assert!(e.contains("flex.iterations"), "{e}");
        assert_eq!(e.lines().count(), 1);
    }
}
