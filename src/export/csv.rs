//! CSV export of a run: MODEL.md §10's columns in order, a header row, every
//! value at full f64 precision (shortest text that reads back exactly).

use crate::engine::{Series, COLUMNS, CONTACT_COLUMN};
use std::io::{self, Write};

/// Write the header and one row per sample.
pub fn write(w: &mut dyn Write, s: &Series) -> io::Result<()> {
    writeln!(w, "{}", COLUMNS.join(","))?;
    let mut line = String::with_capacity(COLUMNS.len() * 24);
    for i in 0..s.len() {
        line.clear();
        for col in 0..COLUMNS.len() {
            if col > 0 {
                line.push(',');
            }
            let v = s.value(col, i);
            if col == CONTACT_COLUMN {
                line.push(if v > 0.0 { '1' } else { '0' });
            } else {
                use std::fmt::Write as _;
                let _ = write!(line, "{v:?}");
            }
        }
        line.push('\n');
        w.write_all(line.as_bytes())?;
    }
    Ok(())
}
