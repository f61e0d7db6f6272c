//! `flexarm modes`: the arm's natural frequencies and zero dynamics.

use super::stdout::emit;
use super::{bad, load_case, Failure};

/// `flexarm modes`: see [`super::Command::Modes`].
pub(super) fn modes(spec: &str, set: &[String], count: &str, compare: bool) -> Result<(), Failure> {
    use crate::engine::arm_modes::{frequencies, sines_for, zero_dynamics, Configuration};
    use crate::params::{HubModel, Words};
    let count = match count.trim().parse::<usize>() {
        Ok(n) if (1..=8).contains(&n) => n,
        _ => {
            return Err(bad(format!(
                "--count {}: allowed a whole number from 1 to 8",
                crate::params::shown(count)
            )))
        }
    };
    let case = load_case(spec, set)?;
    // the case: its origin, or `fig4d* (edited: …)`
    let origin = crate::params::case_with_edits(&case.origin.to_string(), &case.differences());
    let p = case.checked;
    let n = sines_for(count, p.flex.modes);
    let models: Vec<HubModel> = if compare {
        vec![HubModel::Chord, HubModel::Root]
    } else {
        vec![p.flex.hub]
    };
    let about = |hub: HubModel| {
        match hub {
        HubModel::Chord => "chord: the paper's model (hub and tip inertia turn with the chord, sines alone)",
        HubModel::Root => "root:  the hub on the beam's root slope, the tip inertia on the tip slope, sines and two static shapes (docs/model.md §13)",
    }
    };
    let mut text = format!(
        "{origin}: natural frequencies at the start pose (linearised, no gravity), {n} sines\n"
    );
    for hub in &models {
        text.push_str(about(*hub));
        text.push('\n');
    }
    let cells = |hub: HubModel, c: Configuration| {
        let w: Vec<f64> = frequencies(&p, hub, c, n)
            .map_err(|e| {
                bad(format!(
                    "{origin}: the arm's frequencies cannot be computed: {e}"
                ))
            })?
            .into_iter()
            .take(count)
            .collect();
        let rad: String = w
            .iter()
            .map(|v| format!("{:>9}", crate::format::sig3(*v)))
            .collect();
        let hz: String = w
            .iter()
            .map(|v| format!("{:>9}", crate::format::sig3(v / std::f64::consts::TAU)))
            .collect();
        Ok::<_, Failure>((rad, hz))
    };
    // one block of columns per model: rad/s, then Hz
    let width = 9 * count;
    text.push_str(&format!("\n{:<36}", "configuration"));
    for hub in &models {
        let name = hub.word();
        text.push_str(&format!(
            " {:<width$}  {:<width$}",
            format!("{name}: rad/s"),
            "Hz"
        ));
    }
    text = text.trim_end().to_string();
    text.push('\n');
    for c in Configuration::ALL {
        text.push_str(&format!("{:<36}", c.describe()));
        for hub in &models {
            let (rad, hz) = cells(*hub, c)?;
            text.push_str(&format!(" {rad:<width$}  {hz:<width$}"));
        }
        text = text.trim_end().to_string();
        text.push('\n');
    }
    // the zero dynamics: eigenvalues, not frequencies
    text.push_str(
        "\nzero dynamics of chord tracking (link 1 held, the motor torque holding the chord still), eigenvalues s in 1/s:\n",
    );
    for hub in &models {
        let s: Vec<String> = zero_dynamics(&p, *hub, n)
            .map_err(|e| {
                bad(format!(
                    "{origin}: the zero dynamics cannot be computed: {e}"
                ))
            })?
            .into_iter()
            .take(count)
            .map(|z| {
                if z.im == 0.0 {
                    format!("±{} (real: unstable)", crate::format::sig3(z.re))
                } else if z.re == 0.0 {
                    format!("±{}i", crate::format::sig3(z.im))
                } else {
                    format!(
                        "±({} ± {}i)",
                        crate::format::sig3(z.re),
                        crate::format::sig3(z.im)
                    )
                }
            })
            .collect();
        text.push_str(&format!(
            "  {:<6} {}\n",
            format!("{}:", hub.word()),
            s.join(", ")
        ));
    }
    emit(&text)
}
