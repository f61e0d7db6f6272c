//! Files out of a run: CSV data (docs/model.md §10 columns). Every file is
//! written through [`crate::atomic::write_atomic`] (a temporary file renamed
//! into place), so a failed write never leaves a half-written or truncated
//! file.

pub mod csv;
