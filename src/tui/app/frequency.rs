//! The lowest flexible natural frequency of the whole arm (both joints free,
//! linearised at the start pose, docs/model.md §13) for the hub model in use,
//! which the Flexible panel shows. It is worked out with each solve, not with
//! each draw: the basis's integrals and the eigen-decomposition take about
//! half a millisecond for the paper's arm, and some 20 ms with
//! `flex.modes = 32`. It is worked out again only when what it depends on
//! has changed.

use crate::engine::arm_modes::{frequencies, sines_for, Configuration};
use crate::params::{Arm, HubModel, Params};

/// What the frequency depends on.
#[derive(Debug, Clone, PartialEq)]
struct Inputs {
    arm: Arm,
    /// The joints' start angles, rad.
    starts: [f64; 2],
    hub: HubModel,
    sines: usize,
}

impl Inputs {
    fn of(p: &Params) -> Inputs {
        Inputs {
            arm: p.arm.clone(),
            starts: [p.trajectory.joint1.start, p.trajectory.joint2.start],
            hub: p.flex.hub,
            sines: sines_for(1, p.flex.modes),
        }
    }
}

/// The last frequency worked out and what it was worked out from.
#[derive(Debug, Clone, Default)]
pub struct ArmFrequency {
    last: Option<(Inputs, Option<f64>)>,
}

impl ArmFrequency {
    /// ω1 of `p`'s whole arm, rad/s (None if the arm has no flexible mode),
    /// from the last one when nothing it depends on has changed.
    pub fn of(&mut self, p: &Params) -> Option<f64> {
        let inputs = Inputs::of(p);
        if let Some((at, omega)) = &self.last {
            if *at == inputs {
                return *omega;
            }
        }
        // a panel's label: frequencies that cannot be computed show as
        // none (the solve of the same parameters says why)
        let omega = frequencies(p, inputs.hub, Configuration::Free, inputs.sines)
            .ok()
            .and_then(|w| w.first().copied())
            .filter(|w| w.is_finite());
        self.last = Some((inputs, omega));
        omega
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_paper_arm_under_either_hub_model_and_a_change_of_model_is_seen() {
        // docs/model.md §13: both joints free, 61.2 (chord) and 13.9 (root) rad/s
        let mut cache = ArmFrequency::default();
        let mut p = Params::default();
        let chord = cache.of(&p).unwrap();
        assert!((chord - 61.2).abs() < 0.05, "{chord}");
        p.flex.hub = HubModel::Root;
        let root = cache.of(&p).unwrap();
        assert!((root - 13.87).abs() < 0.01, "{root}");
        // an edit it does not depend on keeps it; one it does changes it
        p.surface.alpha_deg = 120.0;
        assert_eq!(cache.of(&p), Some(root));
        p.arm.ei2 *= 4.0;
        let stiffer = cache.of(&p).unwrap();
        assert!(stiffer > 1.5 * root, "{stiffer} vs {root}");
    }
}
