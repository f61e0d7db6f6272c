//! Human and JSON summaries of a run, shared by the CLI and the workbench,
//! and the paper's study written out ([`study`]).

pub mod study;

use crate::engine::{
    summary::convergence_tolerance, FewerModes, ModeCheck, Solution, Summary, Verdict, OUTPUTS,
    VALIDITY_LIMIT,
};
use crate::format::{fixed, shortest, sig3};
use crate::params::{method_word, Difference, Method, Params};

/// The validity verdict in one line (docs/model.md §9), e.g.
/// `flexible model outside validity: max|W|/l2 = 7.49 (limit 0.05)` or
/// `flexible model not converged in N: correction 8.77 N·m at N = 8, 7.07 at
/// N = 6 (tolerance 0.877 N·m)`.
pub fn validity_line(p: &Params, s: &Summary) -> String {
    if !p.flex.enabled {
        return "flexible link off: rigid model only".to_string();
    }
    match s.verdict {
        Verdict::RigidOnly | Verdict::Valid => format!(
            "flexible model valid: max|W|/l2 = {:.4} (limit {VALIDITY_LIMIT})",
            s.max_w_over_l2
        ),
        Verdict::OutsideValidity => format!(
            "flexible model outside validity: max|W|/l2 = {} (limit {VALIDITY_LIMIT})",
            sig3(s.max_w_over_l2)
        ),
        Verdict::NotFinite => "flexible model not valid: the correction is not finite".to_string(),
        Verdict::NotConverged => match &s.mode_check {
            Some(c) => format!(
                "flexible model not converged in N: {}",
                convergence_text(s, c)
            ),
            None => "flexible model not converged in N".to_string(),
        },
        Verdict::ExceedsRigid => format!(
            "flexible model not valid: the correction {} N·m exceeds the rigid torque {} N·m it corrects",
            sig3(s.max_flex_correction),
            sig3(rigid_peak(s))
        ),
    }
}

/// The largest rigid hub torque of either joint, N·m.
fn rigid_peak(s: &Summary) -> f64 {
    s.peak_tau1_rigid.value.max(s.peak_tau2_rigid.value)
}

/// The convergence figures of (9.2), e.g. `correction 8.77 N·m at N = 8,
/// 7.07 at N = 6 (tolerance 0.877 N·m)`.
pub fn convergence_text(s: &Summary, c: &ModeCheck) -> String {
    let (now, fewer) = (sig3(s.max_flex_correction), sig3(c.correction));
    let tolerance = sig3(convergence_tolerance(s.max_flex_correction, rigid_peak(s)));
    match c.kind {
        FewerModes::Sines => format!(
            "correction {now} N·m at N = {}, {fewer} at N = {} (tolerance {tolerance} N·m)",
            c.modes, c.fewer
        ),
        FewerModes::Coupled => format!(
            "correction {now} N·m on {} coupled modes, {fewer} on the lowest {} (tolerance {tolerance} N·m)",
            c.modes, c.fewer
        ),
    }
}

/// The caveat on the flexible correction where the elbow hub is heavy, if
/// it is: the model turns the hub with the chord, not with the beam's root
/// slope, and for a hub at least as heavy as the beam (about the elbow) the
/// term this leaves out exceeds the correction itself (docs/model.md §9,
/// "How far the model can be trusted").
pub fn hub_caveat(p: &Params) -> Option<String> {
    let (ih2, ib2) = (p.arm.ih2_used(), p.arm.ib2());
    let chord = p.flex.hub == crate::params::HubModel::Chord;
    (p.flex.enabled && chord && ib2 > 0.0 && ih2 >= ib2).then(|| {
        format!(
            "the elbow hub is {}× the beam's inertia: for so heavy a hub the flexible correction is below the model's own error (docs/model.md §9); set flex.hub = \"root\" to turn the hub with the beam's root slope (§13), whose mid-span deflection is within 2.4 % of a geometrically exact model's, against 27–29 % for this one",
            sig3(ih2 / ib2)
        )
    })
}

/// Contact intervals as text, e.g. `0.0000–0.5569 s, 1.5238–2.0000 s`.
pub fn intervals_text(s: &Summary) -> String {
    if s.contact_intervals.is_empty() {
        return "none (never in contact)".to_string();
    }
    s.contact_intervals
        .iter()
        .map(|(a, b)| format!("{a:.4}–{b:.4} s"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Asada passes in words.
pub fn passes_text(p: &Params, s: &Summary) -> String {
    if !p.flex.enabled {
        return "none (flexible link off)".to_string();
    }
    if p.flex.iterations <= 1 {
        return "1 (the paper's method)".to_string();
    }
    if p.flex.hub == crate::params::HubModel::Root {
        // docs/model.md §13: passes beyond the first diverge for this model
        return format!(
            "1 (the hub-on-root model runs one pass; {} asked)",
            p.flex.iterations
        );
    }
    let changes = s
        .iteration_changes
        .iter()
        .map(|c| sig3(*c))
        .collect::<Vec<_>>()
        .join(", ");
    if s.passes_diverged {
        format!(
            "diverged after {} of {} passes (changes {changes} N·m): first-pass result shown",
            s.passes_run, p.flex.iterations
        )
    } else {
        format!("{} passes, changes {changes} N·m", s.passes_run)
    }
}

/// The first line of the summary: `Fig. 4d (fig4d): Paper case: …` for a
/// preset as it is; for a case edited from it (`edits`, from
/// [`Params::differences`]) `Fig. 4d, edited (fig4d*): surface.alpha_deg =
/// 100 deg`, then the preset's own line under it (`  preset fig4d: Paper
/// case: …`), so the preset's description never passes for the case.
pub fn heading(p: &Params, origin: &str, edits: &[Difference]) -> String {
    if edits.is_empty() {
        return format!("{} ({origin}): {}\n", p.name, p.description);
    }
    let mut out = format!(
        "{}: {}\n",
        crate::params::case_name(&p.name, origin, true),
        crate::params::differences_text(edits)
    );
    if !p.description.is_empty() {
        out.push_str(&format!("  preset {origin}: {}\n", p.description));
    }
    out
}

/// The readable summary `flexarm run` prints; `edits` are the fields where
/// the case differs from its preset ([`Params::differences`], empty for the
/// preset as it is).
pub fn text(p: &Params, origin: &str, edits: &[Difference], sol: &Solution) -> String {
    let s = &sol.summary;
    let flex = if p.flex.enabled && p.flex.hub == crate::params::HubModel::Root {
        format!(
            "hub on the root slope (docs/model.md §13), {} sines + 2 static shapes, zeta {}",
            p.flex.modes,
            shortest(p.flex.damping_ratio)
        )
    } else if p.flex.enabled {
        format!(
            "{}, {} modes, zeta {}",
            method_word(p.flex.method),
            p.flex.modes,
            shortest(p.flex.damping_ratio)
        )
    } else {
        "off".to_string()
    };
    let peak = |name: &str, pk: &crate::engine::Peak, unit: &str| {
        format!(
            "  {name:<16}{:>10} {unit:<4} at {:.4} s\n",
            fixed(pk.value, 3),
            pk.t
        )
    };
    let mut out = String::new();
    out.push_str(&heading(p, origin, edits));
    out.push_str(&format!(
        "{} samples over {} s; flexible link: {flex}\n\n",
        p.trajectory.samples,
        shortest(p.trajectory.duration)
    ));
    out.push_str("Contact\n");
    out.push_str(&format!("  intervals       {}\n", intervals_text(s)));
    out.push_str(&format!(
        "  minimum gap     {:>10} m    at {:.4} s\n",
        fixed(s.min_gap, 4),
        s.min_gap_t
    ));
    out.push_str(&peak("peak force", &s.peak_force, "N"));
    out.push_str("Hub torques (peak |value|)\n");
    out.push_str(&peak("tau1 rigid", &s.peak_tau1_rigid, "N·m"));
    out.push_str(&peak("tau2 rigid", &s.peak_tau2_rigid, "N·m"));
    if p.flex.enabled {
        out.push_str(&peak("tau1 flexible", &s.peak_tau1_flex, "N·m"));
        out.push_str(&peak("tau2 flexible", &s.peak_tau2_flex, "N·m"));
        out.push_str(&format!(
            "  flexible correction max|tau_flex - tau_rigid| = {} N·m\n",
            sig3(s.max_flex_correction)
        ));
    }
    out.push_str("Flexible link\n");
    out.push_str(&format!("  {}\n", validity_line(p, s)));
    if let (true, Some(c)) = (p.flex.enabled, &s.mode_check) {
        if s.verdict != Verdict::NotConverged {
            out.push_str(&format!("  convergence in N: {}\n", convergence_text(s, c)));
        }
    }
    match &s.exact {
        Some(w) => out.push_str(&exact_text(w)),
        None => out.push_str(&format!("  Asada passes: {}\n", passes_text(p, s))),
    }
    if let Some(c) = caution(p) {
        out.push_str(&format!("  caution: {c}\n"));
    }
    if let Some(c) = hub_caveat(p) {
        out.push_str(&format!("  caveat: {c}\n"));
    }
    out
}

/// The exact inverse's lines of the summary (docs/model.md §14): its
/// window, and when the torques leave their values at rest.
pub fn exact_text(w: &crate::engine::ExactWindow) -> String {
    use crate::engine::WindowChoice;
    let t = sig3(w.preactuation_s);
    let lambda = sig3(w.slowest_unstable);
    let why = match w.chosen {
        WindowChoice::Auto if w.slowest_unstable > 0.0 => format!(
            " (ln(10⁶)/λ, λ = {lambda} 1/s the slowest unstable eigenvalue of the zero dynamics)"
        ),
        WindowChoice::Auto => String::new(),
        WindowChoice::Given => " (flex.preactuation_s)".to_string(),
        WindowChoice::Capped => format!(
            " (cut short: ln(10⁶)/λ = {} s for λ = {lambda} 1/s; the torque before the window, e^(-λ T_pre) = {} of the slowest mode, is left out: the damping ratio makes a slow mode unstable, set flex.damping_ratio = 0 or larger, or flex.preactuation_s)",
            sig3(crate::engine::exact_inverse::WINDOW_DECAYS / w.slowest_unstable),
            sig3((-w.slowest_unstable * w.preactuation_s).exp())
        ),
        WindowChoice::Budget => format!(
            " (cut short to what the cost budget leaves: ln(10⁶)/λ = {} s for λ = {lambda} 1/s; the torque before the window, e^(-λ T_pre) = {} of the slowest mode, is left out: fewer trajectory.samples leave room for the whole window)",
            sig3(crate::engine::exact_inverse::WINDOW_DECAYS / w.slowest_unstable.max(f64::MIN_POSITIVE)),
            sig3((-w.slowest_unstable * w.preactuation_s).exp())
        ),
    };
    let mut out = if w.preactuation_s > 0.0 {
        format!(
            "  exact inverse (docs/model.md §14): the torques act from -{t} s to T + {t} s{why}\n"
        )
    } else {
        format!("  exact inverse (docs/model.md §14): no window, the torques act over the motion alone{why}\n")
    };
    out.push_str(&match w.departs_s {
        Some(d) if d < 0.0 => format!(
            "  the torques leave their values at rest at t = {} s, before the motion starts at 0 ({} fixed-point iterations)\n",
            sig3(d),
            w.iterations
        ),
        Some(d) => format!(
            "  the torques leave their values at rest at t = {} s ({} fixed-point iterations)\n",
            sig3(d),
            w.iterations
        ),
        None => "  the torques do not leave their values at rest\n".to_string(),
    });
    out
}

/// A warning about settings where the chosen method is known to be
/// unreliable, if any.
pub fn caution(p: &Params) -> Option<String> {
    let shifting =
        p.flex.method == Method::Shifting && p.flex.hub == crate::params::HubModel::Chord;
    (p.flex.enabled && shifting && p.flex.damping_ratio > 3.0).then(|| {
        format!(
            "zeta = {} is above 3: the shifting method follows the modes above N only quasi-statically, which loses accuracy with damping this heavy (at N = 3 the two methods differ by up to half the correction); compare flex.method=assumed-modes",
            shortest(p.flex.damping_ratio)
        )
    })
}

/// The summary as one JSON object (keys as documented in the README); for
/// a case edited from its preset (`edits` not empty) `name` is the edited
/// name (`Fig. 4d, edited`) and `edited` the object `{key: value}` of every
/// difference.
pub fn json(p: &Params, edits: &[Difference], sol: &Solution) -> serde_json::Value {
    summary_json(p, edits, &sol.summary)
}

/// [`json`] of a summary alone ([`crate::engine::summarise_only`]).
pub fn summary_json(p: &Params, edits: &[Difference], s: &Summary) -> serde_json::Value {
    let mut out = serde_json::json!({
        "name": crate::params::edited_name(&p.name, !edits.is_empty()),
        "hub": crate::params::Words::word(p.flex.hub),
        "contact_intervals": s.contact_intervals.iter().map(|(a, b)| [*a, *b]).collect::<Vec<_>>(),
        "min_gap": s.min_gap,
        "min_gap_t": s.min_gap_t,
        "max_flex_correction": s.max_flex_correction,
        "max_w_over_l2": s.max_w_over_l2,
        "max_w_t": s.max_w_t,
        "flex_valid": s.flex_valid,
        "verdict": s.verdict,
        "mode_check": s.mode_check,
        "last_iteration_change": s.last_iteration_change(),
        "iteration_changes": s.iteration_changes,
        "passes_diverged": s.passes_diverged,
        "inverse": crate::params::Words::word(p.flex.inverse),
        "exact": s.exact.map(|w| serde_json::json!({
            "preactuation_s": w.preactuation_s,
            "slowest_unstable_per_s": w.slowest_unstable,
            "torques_depart_s": w.departs_s,
            "iterations": w.iterations,
        })),
    });
    if let (false, Some(map)) = (edits.is_empty(), out.as_object_mut()) {
        map.insert("edited".to_string(), crate::params::differences_json(edits));
    }
    // peak_<key> and peak_<key>_t of every output series with a peak
    for o in OUTPUTS {
        if let (Some(peak), Some(map)) = (o.peak, out.as_object_mut()) {
            let pk = peak(s);
            map.insert(format!("peak_{}", o.key), pk.value.into());
            map.insert(format!("peak_{}_t", o.key), pk.t.into());
        }
    }
    out
}

/// The verdict of docs/model.md §9 in a word or two, for a cell, a row or a title.
pub fn verdict_word(v: crate::engine::Verdict) -> &'static str {
    use crate::engine::Verdict;
    match v {
        Verdict::RigidOnly => "rigid only",
        Verdict::Valid => "valid",
        Verdict::OutsideValidity => "outside",
        Verdict::NotFinite => "not finite",
        Verdict::NotConverged => "not converged in N",
        Verdict::ExceedsRigid => "exceeds rigid",
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn heavy_damping_with_shifting_is_flagged() {
        let mut p = crate::params::Params::default();
        assert!(super::caution(&p).is_none());
        p.flex.damping_ratio = 10.0;
        assert!(super::caution(&p).is_some_and(|c| c.contains("assumed-modes")));
        p.flex.method = crate::params::Method::AssumedModes;
        assert!(super::caution(&p).is_none());
    }
}
