//! The one gate between parameters and the engine: [`Params::check`] makes a
//! [`Checked`], and nothing else can. It checks, in order, every field's
//! range, the values that must agree with each other
//! (`Params::check_combination`) and what the solve will cost
//! ([`super::cost`]); the engine's entry points take a [`Checked`], so a
//! run that any command or the workbench refuses can be refused by all of
//! them, with the same line.

use super::cost::{self, Cost};
use super::{ParamError, Params, FIELDS};

/// Parameters that passed [`Params::check`]: every field in range, the
/// combination allowed, the cost within the budget. Read them through
/// [`std::ops::Deref`] (`checked.arm.l2`) or [`Checked::params`]; change
/// them only by taking them out ([`Checked::into_params`]) and checking
/// again.
#[derive(Debug, Clone, PartialEq)]
pub struct Checked {
    params: Params,
    cost: Cost,
}

impl Checked {
    /// The parameters.
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// The parameters, to be edited and checked again.
    pub fn into_params(self) -> Params {
        self.params
    }

    /// What the check estimated the solve to cost.
    pub fn cost(&self) -> &Cost {
        &self.cost
    }
}

impl std::ops::Deref for Checked {
    type Target = Params;

    fn deref(&self) -> &Params {
        &self.params
    }
}

impl PartialEq<Params> for Checked {
    fn eq(&self, other: &Params) -> bool {
        &self.params == other
    }
}

impl PartialEq<Checked> for Params {
    fn eq(&self, other: &Checked) -> bool {
        self == &other.params
    }
}

impl Params {
    /// The one check (range, combination, cost): the only way to a
    /// [`Checked`]. The error is the one line every command and the
    /// workbench show.
    pub fn check(&self) -> Result<Checked, ParamError> {
        FIELDS.iter().try_for_each(|f| f.check(&f.get(self)))?;
        self.check_combination()?;
        let cost = cost::estimate(self);
        cost.within_budget()?;
        Ok(Checked {
            params: self.clone(),
            cost,
        })
    }
}

#[cfg(test)]
mod tests {
    use crate::params::{ParamError, Params};

    #[test]
    fn a_value_out_of_range_set_in_code_is_refused_by_the_check() {
        let mut p = Params::default();
        p.arm.l2 = -1.0;
        assert!(matches!(p.check(), Err(ParamError::OutOfRange { .. })));
    }

    #[test]
    fn the_checked_parameters_are_the_ones_given() {
        let p = Params::default();
        let c = p.check().unwrap();
        assert_eq!(c.params(), &p);
        assert_eq!(c.arm.l2, p.arm.l2);
        assert_eq!(c.into_params(), p);
    }
}
