//! A sweep's results as CSV, as an aligned text table, as JSON, and its
//! conclusion (the best case and the feasible region) in words.

use super::choose::{best_case, feasible_region, Objective, Stretch};
use super::columns::column_names;
use super::{Axis, Case, Sweep};
use crate::format::{short, sig3};
use std::fmt::Write as _;
use std::io::{self, Write};

/// The column names: the varied keys, then the summary columns.
pub fn header(sweep: &Sweep) -> Vec<String> {
    let axes = sweep.axes.iter().map(|a| a.key.to_string());
    axes.chain(column_names().into_iter().map(|(n, _)| n))
        .collect()
}

/// The summary fields of a case as numbers (None: empty), in column order.
fn figures(case: &Case) -> Vec<Option<f64>> {
    column_names()
        .iter()
        .map(|(name, _)| case.result.as_ref().ok().and_then(|s| s.value(name)))
        .collect()
}

/// Write the header and one row per case, every value at full precision;
/// empty fields for `first_separation_t` without a separation and for a case
/// that could not be computed; `flex_valid` as 1 or 0.
pub fn write_csv(w: &mut dyn Write, sweep: &Sweep, cases: &[Case]) -> io::Result<()> {
    writeln!(w, "{}", header(sweep).join(","))?;
    let mut line = String::new();
    for case in cases {
        line.clear();
        for v in &case.values {
            let _ = write!(line, "{},", crate::format::datum(*v));
        }
        let names = column_names();
        for ((name, _), v) in names.iter().zip(figures(case)) {
            match v {
                Some(v) if name == "flex_valid" => line.push(if v > 0.0 { '1' } else { '0' }),
                Some(v) => {
                    line.push_str(&crate::format::datum(v));
                }
                None => {}
            }
            line.push(',');
        }
        line.pop();
        line.push('\n');
        w.write_all(line.as_bytes())?;
    }
    Ok(())
}

/// The cases as an aligned table, three significant digits, `-` for an empty
/// field, `yes`/`no` for the verdict.
pub fn table(sweep: &Sweep, cases: &[Case]) -> String {
    let names = column_names();
    let mut rows: Vec<Vec<String>> = vec![header(sweep)];
    for case in cases {
        let mut row: Vec<String> = case.values.iter().map(|&v| short(v)).collect();
        for ((name, _), v) in names.iter().zip(figures(case)) {
            row.push(match v {
                None => "-".to_string(),
                Some(v) if name == "flex_valid" => (if v > 0.0 { "yes" } else { "no" }).to_string(),
                Some(v) => sig3(v),
            });
        }
        rows.push(row);
    }
    let widths: Vec<usize> = (0..rows[0].len())
        .map(|k| rows.iter().map(|r| r[k].chars().count()).max().unwrap_or(0))
        .collect();
    let mut out = String::new();
    for row in &rows {
        let cells: Vec<String> = row
            .iter()
            .zip(&widths)
            .map(|(c, w)| format!("{c:>w$}"))
            .collect();
        out.push_str(cells.join("  ").trim_end());
        out.push('\n');
    }
    out
}

/// `1.3 m`, `90 deg`: a grid value with its unit.
fn with_unit(axis: &Axis, v: f64) -> String {
    if axis.unit.is_empty() {
        short(v)
    } else {
        format!("{} {}", short(v), axis.unit)
    }
}

/// Stretches of one axis in words: `90–104 deg, 110 deg`, or `none`.
fn stretches_text(axis: &Axis, stretches: &[Stretch]) -> String {
    if stretches.is_empty() {
        return "none".to_string();
    }
    let parts: Vec<String> = stretches
        .iter()
        .map(|s| {
            if s.lo == s.hi {
                with_unit(axis, s.lo)
            } else {
                format!("{}–{}", short(s.lo), with_unit(axis, s.hi))
            }
        })
        .collect();
    parts.join(", ")
}

/// The sweep's answer in words: the best case (or that none keeps contact),
/// the feasible region, and the cases that could not be computed.
pub fn conclusion(sweep: &Sweep, cases: &[Case], objective: &Objective) -> String {
    let mut out = String::new();
    let failed: Vec<&Case> = cases.iter().filter(|c| c.result.is_err()).collect();
    match best_case(cases, objective) {
        Some(best) => {
            let case = &cases[best.index];
            let at: Vec<String> = sweep
                .axes
                .iter()
                .zip(&case.values)
                .map(|(a, &v)| a.describe(v))
                .collect();
            let _ = writeln!(
                out,
                "best case ({} {} among the {} of {} cases that keep contact throughout): {}: {} = {} {}",
                objective.sense().superlative().unwrap_or("lowest"),
                objective.column,
                best.qualifying,
                cases.len(),
                at.join(", "),
                objective.column,
                sig3(best.value),
                objective.unit
            );
        }
        None if objective.sense() == super::Sense::None => {
            let _ = writeln!(
                out,
                "best case: none by {}, which is the same (never, 0 s) in every case that keeps contact; choose by another --objective",
                objective.column
            );
        }
        None => {
            let _ = writeln!(
                out,
                "best case: none; no case of the {} keeps contact throughout",
                cases.len()
            );
        }
    }
    let region = feasible_region(sweep, cases);
    let last = sweep.axes.last();
    let step = |a: &Axis| match a.values[..] {
        [x, y, ..] => format!(" (grid step {})", short((y - x).abs())),
        _ => String::new(),
    };
    if let Some(axis) = last {
        let _ = writeln!(
            out,
            "feasible region (contact kept throughout), {}{}:",
            axis.key,
            step(axis)
        );
        for (at, stretches) in &region.rows {
            let lead = match (at, sweep.axes.first()) {
                (Some(v), Some(first)) if sweep.axes.len() == 2 => {
                    format!("{}: ", first.describe(*v))
                }
                _ => String::new(),
            };
            let _ = writeln!(out, "  {lead}{}", stretches_text(axis, stretches));
        }
    }
    if let Some(first) = failed.first() {
        let _ = writeln!(
            out,
            "{} case(s) could not be computed, the first: {}",
            failed.len(),
            first
                .result
                .as_ref()
                .err()
                .map_or(String::new(), |e| e.to_string())
        );
    }
    out
}

/// The sweep as one JSON object: axes, objective, cases, best case, region.
pub fn json(sweep: &Sweep, cases: &[Case], objective: &Objective) -> serde_json::Value {
    let names = column_names();
    let rows: Vec<serde_json::Value> = cases
        .iter()
        .map(|case| {
            let mut m = serde_json::Map::new();
            for (a, v) in sweep.axes.iter().zip(&case.values) {
                m.insert(a.key.to_string(), (*v).into());
            }
            match &case.result {
                Ok(s) => {
                    for (name, _) in &names {
                        let v = match name.as_str() {
                            "flex_valid" => s.flex_valid.into(),
                            _ => s.value(name).into(),
                        };
                        m.insert(name.clone(), v);
                    }
                }
                Err(e) => {
                    m.insert("error".to_string(), e.to_string().into());
                }
            }
            serde_json::Value::Object(m)
        })
        .collect();
    let best = best_case(cases, objective).map(|b| {
        serde_json::json!({
            "index": b.index,
            "values": cases[b.index].values,
            "objective": b.value,
            "qualifying": b.qualifying,
        })
    });
    let region: Vec<serde_json::Value> = feasible_region(sweep, cases)
        .rows
        .iter()
        .map(|(at, stretches)| {
            serde_json::json!({
                "at": at,
                "stretches": stretches.iter().map(|s| [s.lo, s.hi]).collect::<Vec<_>>(),
            })
        })
        .collect();
    serde_json::json!({
        "axes": sweep.axes.iter().map(|a| serde_json::json!({
            "key": a.key, "unit": a.unit, "values": a.values,
        })).collect::<Vec<_>>(),
        "objective": objective.column,
        "sense": objective.sense().words(),
        "cases": rows,
        "best": best,
        "feasible_region": region,
    })
}
