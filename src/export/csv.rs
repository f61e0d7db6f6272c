//! CSV export of a run: the CSV columns of the output table (docs/model.md
//! §10) in order, a header row, every value at full f64 precision (the
//! shortest text that reads back exactly), the contact flag as 1 or 0.

use crate::engine::{outputs, Solution};
use std::io::{self, Write};

/// Write the header and one row per sample.
pub fn write(w: &mut dyn Write, sol: &Solution) -> io::Result<()> {
    let columns: Vec<_> = outputs::csv_columns().collect();
    let header: Vec<&str> = columns.iter().map(|o| o.key).collect();
    writeln!(w, "{}", header.join(","))?;
    let mut line = String::with_capacity(columns.len() * 24);
    for i in 0..sol.series.len() {
        line.clear();
        for (k, o) in columns.iter().enumerate() {
            if k > 0 {
                line.push(',');
            }
            // every sample is within the series
            let v = (o.read)(&sol.series, i);
            if o.flag {
                line.push(if v > 0.0 { '1' } else { '0' });
            } else {
                line.push_str(&crate::format::datum(v));
            }
        }
        line.push('\n');
        w.write_all(line.as_bytes())?;
    }
    Ok(())
}
