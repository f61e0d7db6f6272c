//! A forward check's results as text, JSON and CSV.

use super::{ErrorFigures, Simulation};
use crate::format::sig3;
use std::fmt::Write as _;
use std::io::{self, Write};

/// What the forward model is, in one line.
pub const FORWARD_MODEL: &str = "the hub on the root slope, both joints free (docs/model.md §13)";

/// `x` metres in mm with three significant digits (µm below 0.1 mm).
fn length(x: f64) -> String {
    if x.abs() < 1e-4 {
        format!("{} µm", sig3(x * 1e6))
    } else {
        format!("{} mm", sig3(x * 1e3))
    }
}

/// The case as the forward check names it: its origin (`fig4d`), or for a
/// case edited from its preset `fig4d*, edited: surface.alpha_deg = 100 deg`
/// (every difference, [`crate::params::Params::differences`]).
pub fn case_text(origin: &str, edits: &[crate::params::Difference]) -> String {
    if edits.is_empty() {
        origin.to_string()
    } else {
        format!(
            "{}, edited: {}",
            crate::params::case_label(origin, true),
            crate::params::differences_text(edits)
        )
    }
}

/// The summary in words and an aligned table; `case` is [`case_text`].
pub fn text(case: &str, sim: &Simulation) -> String {
    let origin = case;
    let mut out = String::new();
    let drive = match sim.pd {
        Some(pd) => format!(
            "with a PD on the motor angles of {} rad/s (kp {}, {} N·m/rad; kd {}, {} N·m·s/rad)",
            sig3(pd.omega),
            sig3(pd.kp[0]),
            sig3(pd.kp[1]),
            sig3(pd.kd[0]),
            sig3(pd.kd[1])
        ),
        None => "open loop".to_string(),
    };
    let _ = writeln!(
        out,
        "Forward check ({origin}): the computed torques drive {FORWARD_MODEL}, {} sines and two static shapes, {drive}",
        sim.sines
    );
    let _ = writeln!(
        out,
        "start: at rest in the start pose, the beam in equilibrium under gravity and contact (holding torques {} and {} N·m)",
        sig3(sim.holding.0),
        sig3(sim.holding.1)
    );
    let _ = writeln!(out);
    let _ = writeln!(
        out,
        "{:<9} {:>9} {:>9} {:>9} {:>9} {:>9}   {:>9} {:>9} {:>9}",
        "torques", "tip: rms", "max", "at T/4", "at T/2", "at T", "chord: rms", "max", "at T"
    );
    for run in &sim.runs {
        let t = &run.tip;
        let angle = |x: f64| format!("{} rad", sig3(x));
        let _ = writeln!(
            out,
            "{:<9} {:>9} {:>9} {:>9} {:>9} {:>9}   {:>10} {:>9} {:>9}",
            run.set.word(),
            length(t.rms),
            length(t.max),
            length(t.quarter),
            length(t.half),
            length(t.end),
            angle(run.chord.rms),
            angle(run.chord.max),
            angle(run.chord.end),
        );
    }
    let _ = writeln!(out);
    for run in &sim.runs {
        let _ = writeln!(
            out,
            "{}: step {} ms ({} per sample); halving it moves the tip by {}{}",
            run.set.word(),
            sig3(run.step_s * 1e3),
            run.substeps,
            length(run.halving_change_m),
            if run.converged {
                ""
            } else {
                " (more than the tolerance: the step limit was reached)"
            }
        );
    }
    out
}

fn figures_json(f: &ErrorFigures) -> serde_json::Value {
    serde_json::json!({
        "rms": f.rms,
        "max": f.max,
        "t_quarter": f.quarter,
        "t_half": f.half,
        "t_end": f.end,
    })
}

/// One JSON object: the model, the start, and per torque set the tip error
/// (m) and the chord-angle error (rad) figures. `case` is the origin, with
/// `*` when edited, and `edits` the differences from the preset, as the
/// object `edited` when there are any.
pub fn json(
    case: &str,
    edits: &[crate::params::Difference],
    sim: &Simulation,
) -> serde_json::Value {
    let origin = crate::params::case_label(case, !edits.is_empty());
    let runs: Vec<serde_json::Value> = sim
        .runs
        .iter()
        .map(|r| {
            serde_json::json!({
                "torques": r.set.word(),
                "tip_error_m": figures_json(&r.tip),
                "chord_error_rad": figures_json(&r.chord),
                "theta1_error_max_rad": r.theta1_max,
                "step_s": r.step_s,
                "substeps": r.substeps,
                "halving_change_m": r.halving_change_m,
                "step_converged": r.converged,
            })
        })
        .collect();
    let mut out = serde_json::json!({
        "case": origin,
        "forward_model": FORWARD_MODEL,
        "sines": sim.sines,
        "pd_omega": sim.pd.map(|p| p.omega),
        "holding_torques_nm": [sim.holding.0, sim.holding.1],
        "runs": runs,
    });
    if let (false, Some(map)) = (edits.is_empty(), out.as_object_mut()) {
        map.insert("edited".to_string(), crate::params::differences_json(edits));
    }
    out
}

/// The series at the samples: the commanded tip, then per torque set the
/// simulated tip, its distance from the commanded one, the angle errors and
/// the simulated contact force. Full precision.
pub fn write_csv(w: &mut dyn Write, sim: &Simulation) -> io::Result<()> {
    let mut header = vec!["t_s".to_string(), "tip_x_m".into(), "tip_y_m".into()];
    for r in &sim.runs {
        let s = r.set.word();
        for column in [
            "tip_x_m",
            "tip_y_m",
            "tip_error_m",
            "theta1_error_rad",
            "theta2_error_rad",
            "force_n_N",
        ] {
            header.push(format!("{column}_{s}"));
        }
    }
    writeln!(w, "{}", header.join(","))?;
    let mut line = String::new();
    for i in 0..sim.t.len() {
        line.clear();
        let _ = write!(line, "{:?},{:?},{:?}", sim.t[i], sim.tip_x[i], sim.tip_y[i]);
        for r in &sim.runs {
            for v in [
                r.tip_x[i],
                r.tip_y[i],
                r.tip_error[i],
                r.theta1_error[i],
                r.theta2_error[i],
                r.force_n[i],
            ] {
                let _ = write!(line, ",{}", crate::format::datum(v));
            }
        }
        line.push('\n');
        w.write_all(line.as_bytes())?;
    }
    Ok(())
}
