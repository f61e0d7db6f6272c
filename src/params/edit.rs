//! Changing [`Params`] through the field table: one field by key, from typed
//! text or a `key=value` assignment; checking every field; listing changes.

use super::{lookup, Field, HubModel, Inverse, Panel, ParamError, Params, Profile, Value, FIELDS};

impl Params {
    /// Set one field by key. The value is checked first; on error `self` is
    /// unchanged.
    pub fn set(&mut self, key: &str, v: Value) -> Result<(), ParamError> {
        let f = lookup(key)?;
        f.check(&v)?;
        (f.put)(self, v);
        Ok(())
    }

    /// Set one field from typed text (`--set key=value`, a TUI entry).
    pub fn set_text(&mut self, key: &str, text: &str) -> Result<(), ParamError> {
        let f = lookup(key)?;
        let v = f.parse(text)?;
        (f.put)(self, v);
        Ok(())
    }

    /// Apply a `key=value` assignment as given on the command line.
    pub fn apply_assignment(&mut self, assignment: &str) -> Result<(), ParamError> {
        let (key, value) = assignment
            .split_once('=')
            .ok_or_else(|| ParamError::NotAssignment(assignment.to_string()))?;
        self.set_text(key.trim(), value)
    }

    /// The fields (other than name and description) whose values differ from
    /// `other`, with their values here, in table order.
    pub fn changes_from(&self, other: &Params) -> Vec<(&'static Field, Value)> {
        FIELDS
            .iter()
            .filter(|f| f.panel != Panel::Meta)
            .filter_map(|f| {
                let v = f.get(self);
                (v != f.get(other)).then_some((f, v))
            })
            .collect()
    }

    /// Check the values that must agree with each other: the exact inverse
    /// (docs/model.md §14) needs the hub on the root slope, joint profiles
    /// whose acceleration does not jump (a cubic that moves needs an
    /// impulsive torque, whose peak grows without bound with N) and a
    /// contact force that does not jump (no surface damping).
    pub(crate) fn check_combination(&self) -> Result<(), ParamError> {
        if self.flex.inverse != Inverse::Exact {
            return Ok(());
        }
        if !self.flex.enabled || self.flex.hub != HubModel::Root {
            return Err(ParamError::Combination(
                "flex.inverse = exact needs flex.enabled = true and flex.hub = root (the exact inverse of docs/model.md §14 is built on the hub-on-root model)".to_string(),
            ));
        }
        let t = &self.trajectory;
        for (key, j) in [("joint1", &t.joint1), ("joint2", &t.joint2)] {
            if j.profile == Profile::Cubic && j.travel != 0.0 {
                return Err(ParamError::Combination(format!(
                    "flex.inverse = exact refuses trajectory.{key}.profile = cubic: its acceleration jumps at t = 0 and T, which needs an impulsive torque whose peak grows without bound with N; use quintic, septic or cycloidal"
                )));
            }
        }
        if self.surface.damping > 0.0 {
            return Err(ParamError::Combination(format!(
                "flex.inverse = exact refuses surface.damping = {}: the damper makes the contact force jump where the tip meets the surface, which needs an impulsive torque whose sampled peak grows without bound with the samples; use surface.damping = 0 or flex.inverse = one-pass",
                crate::format::real(self.surface.damping)
            )));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use crate::params::Params;

    #[test]
    fn out_of_range_names_key_value_and_range() {
        let mut p = Params::default();
        let e = p.set_text("surface.alpha_deg", "200").unwrap_err();
        assert_eq!(
            e.to_string(),
            "surface.alpha_deg = 200 is out of range: allowed 0 < alpha_deg < 180 deg"
        );
        assert_eq!(p, Params::default());
    }
}
