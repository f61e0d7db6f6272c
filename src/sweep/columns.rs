//! The summary columns of a sweep: one row per case, each figure named from
//! the output table (`peak_` + an output's key) or from the summary.

use crate::engine::summary::separations;
use crate::engine::{Solution, Summary, OUTPUTS};

/// What one case of a sweep came to (docs/model.md §9).
#[derive(Debug, Clone, PartialEq)]
pub struct CaseSummary {
    /// Peak |value| of each output series that keeps one, in the output
    /// table's order: `force_n` (N), `tau1_rigid`, `tau2_rigid`,
    /// `tau1_flex`, `tau2_flex` (N·m).
    pub peaks: Vec<f64>,
    /// Start of the first stretch off the surface, s (None: contact throughout).
    pub first_separation_t: Option<f64>,
    /// Total time off the surface, s.
    pub separated_time: f64,
    /// Smallest gap over the run, m (negative: off the surface).
    pub min_gap: f64,
    /// max |W| / l2 over the run.
    pub max_w_over_l2: f64,
    /// The flexible model's validity verdict: true when every rule of
    /// docs/model.md §9 holds.
    pub flex_valid: bool,
    /// Which rule, if any, the flexible model fails (docs/model.md §9).
    pub verdict: crate::engine::Verdict,
}

impl CaseSummary {
    /// The figures of a solved case of `duration_s` seconds.
    pub fn of(sol: &Solution, duration_s: f64) -> Self {
        Self::of_summary(&sol.summary, duration_s)
    }

    /// The figures of a case of `duration_s` seconds from its summary
    /// ([`crate::engine::summarise_only`]).
    pub fn of_summary(s: &Summary, duration_s: f64) -> Self {
        let off = separations(&s.contact_intervals, duration_s);
        CaseSummary {
            peaks: OUTPUTS
                .iter()
                .filter_map(|o| o.peak.map(|peak| peak(s).value))
                .collect(),
            first_separation_t: off.first().map(|&(start, _)| start),
            // from 0.0, not the -0.0 an empty f64 sum gives
            separated_time: off.iter().fold(0.0, |sum, (a, b)| sum + (b - a)),
            min_gap: s.min_gap,
            max_w_over_l2: s.max_w_over_l2,
            flex_valid: s.flex_valid,
            verdict: s.verdict,
        }
    }

    /// True when the tip stays on the surface throughout.
    pub fn keeps_contact(&self) -> bool {
        self.first_separation_t.is_none()
    }

    /// The value of column `name` ([`column_names`]) as a number (1 or 0
    /// for the verdict; None for `first_separation_t` without a separation).
    pub fn value(&self, name: &str) -> Option<f64> {
        match name {
            "first_separation_t" => self.first_separation_t,
            "separated_time" => Some(self.separated_time),
            "min_gap" => Some(self.min_gap),
            "max_w_over_l2" => Some(self.max_w_over_l2),
            "flex_valid" => Some(f64::from(u8::from(self.flex_valid))),
            _ => peak_keys()
                .position(|key| name.strip_prefix("peak_") == Some(key))
                .and_then(|i| self.peaks.get(i).copied()),
        }
    }
}

/// The keys of the output series whose peaks a case reports, in table order.
fn peak_keys() -> impl Iterator<Item = &'static str> {
    OUTPUTS.iter().filter(|o| o.peak.is_some()).map(|o| o.key)
}

/// The summary columns, in order, with their units: the peaks (`peak_` + the
/// output's key), then `first_separation_t`, `separated_time`, `min_gap`,
/// `max_w_over_l2` and `flex_valid`.
pub fn column_names() -> Vec<(String, &'static str)> {
    let peaks = OUTPUTS
        .iter()
        .filter(|o| o.peak.is_some())
        .map(|o| (format!("peak_{}", o.key), o.unit));
    let rest = [
        ("first_separation_t", "s"),
        ("separated_time", "s"),
        ("min_gap", "m"),
        ("max_w_over_l2", "1"),
        ("flex_valid", "1"),
    ]
    .into_iter()
    .map(|(name, unit)| (name.to_string(), unit));
    peaks.chain(rest).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_columns_are_the_issues_list_in_order() {
        let names: Vec<String> = column_names().into_iter().map(|(n, _)| n).collect();
        assert_eq!(
            names,
            [
                "peak_force_n",
                "peak_tau1_rigid",
                "peak_tau2_rigid",
                "peak_tau1_flex",
                "peak_tau2_flex",
                "first_separation_t",
                "separated_time",
                "min_gap",
                "max_w_over_l2",
                "flex_valid"
            ]
        );
    }
}
