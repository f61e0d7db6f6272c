//! What the commands print on stdout.

use super::Failure;
use std::io::Write;

/// Print to stdout; a closed pipe (`| head`) is not an error.
pub(super) fn emit(text: &str) -> Result<(), Failure> {
    match std::io::stdout().lock().write_all(text.as_bytes()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(Failure {
            code: 1,
            message: format!("writing output: {e}"),
        }),
        _ => Ok(()),
    }
}
