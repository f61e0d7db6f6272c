//! Stopping a solve part-way because its answer is no longer wanted: the
//! workbench's worker threads work one request at a time, and a newer one
//! (the user edited again) makes the one running useless.
//!
//! A [`Stop`] is looked at between the stages of a solve and between the
//! fixed-point iterations of the exact inverse (docs/model.md §14), the
//! places where a long solve spends its time; a stopped solve returns
//! [`SolveError::Stopped`] and its buffers hold no solution.

use super::SolveError;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

/// When a solve is to stop: never, or once a newer request than its own
/// has been made.
#[derive(Debug, Clone, Default)]
pub struct Stop {
    /// The newest request's number, and this solve's.
    unless_newest: Option<(Arc<AtomicU64>, u64)>,
}

impl Stop {
    /// Never stop (the command line, the tests).
    pub fn never() -> Stop {
        Stop::default()
    }

    /// Stop once `newest` holds another number than `mine`.
    pub fn unless_newest(newest: Arc<AtomicU64>, mine: u64) -> Stop {
        Stop {
            unless_newest: Some((newest, mine)),
        }
    }

    /// True when the solve should stop.
    pub fn requested(&self) -> bool {
        self.unless_newest
            .as_ref()
            .is_some_and(|(newest, mine)| newest.load(Ordering::Relaxed) != *mine)
    }

    /// [`SolveError::Stopped`] when the solve should stop.
    pub(crate) fn check(&self) -> Result<(), SolveError> {
        match self.requested() {
            true => Err(SolveError::Stopped),
            false => Ok(()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_stop_is_requested_once_a_newer_number_is_stored() {
        let newest = Arc::new(AtomicU64::new(3));
        let stop = Stop::unless_newest(Arc::clone(&newest), 3);
        assert!(!stop.requested());
        assert!(stop.check().is_ok());
        newest.store(4, Ordering::Relaxed);
        assert!(stop.requested());
        assert_eq!(stop.check(), Err(SolveError::Stopped));
        assert!(!Stop::never().requested());
    }
}
