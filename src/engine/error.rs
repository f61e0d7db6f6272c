//! Why a solve failed: one enum, whose `Display` is the one line every
//! command and the workbench show.

use super::eigen::EigenError;
use super::exact_inverse::ExactError;
use crate::params::{Params, Value, FIELDS};

/// Why the engine could not compute a run of checked parameters.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SolveError {
    /// A series came out not finite: values in range can still be beyond
    /// what f64 arithmetic carries.
    #[error("the solution is not finite ({column} at t = {} s): the parameters are beyond what the model can compute; {suspects}", seconds(*.t_s))]
    NotFinite {
        /// The output column (its CSV key).
        column: &'static str,
        /// The time of the first such sample, s.
        t_s: f64,
        /// The extreme values most likely to blame, in words.
        suspects: String,
    },
    /// The exact inverse of docs/model.md §14 could not be computed.
    #[error("the exact inverse (docs/model.md §14) cannot be computed: {0}")]
    ExactInverse(ExactError),
    /// The modes of the beam (or of the hub-on-root basis) could not be
    /// computed.
    #[error("the beam's modes cannot be computed: {0}")]
    Modes(#[from] EigenError),
    /// The solve was stopped part-way ([`super::Stop`]): a newer request
    /// replaced it.
    #[error("stopped: a newer request replaced it")]
    Stopped,
}

impl SolveError {
    /// The run of `p` is not finite in `column` at `t_s`.
    pub(crate) fn not_finite(p: &Params, column: &'static str, t_s: f64) -> Self {
        SolveError::NotFinite {
            column,
            t_s,
            suspects: suspects(p),
        }
    }
}

/// The extreme values of `p` (magnitudes above 1e12 or below 1e-12) most
/// likely to make a run not finite, in words.
fn suspects(p: &Params) -> String {
    let extreme: Vec<String> = FIELDS
        .iter()
        .filter_map(|f| match f.get(p) {
            Value::Real(x) if x != 0.0 && !(1e-12..=1e12).contains(&x.abs()) => {
                Some(format!("{} = {x:e}", f.key))
            }
            _ => None,
        })
        .collect();
    if extreme.is_empty() {
        "check the parameters".to_string()
    } else {
        format!("extreme values: {}", extreme.join(", "))
    }
}

/// A time as the message shows it: four decimals, or in e-notation below a
/// millisecond.
fn seconds(t: f64) -> String {
    if t == 0.0 || t.abs() >= 1e-3 {
        format!("{t:.4}")
    } else {
        format!("{t:e}")
    }
}
