//! W on a basis of shapes (docs/model.md (7.9), (7.10), (13.3)): a
//! deflection and its x-derivatives at one point ([`Derivatives`]), and the
//! [`Basis`] that W is expanded on, which the search for w_max of §10 reads.

use super::beam::BeamModel;

/// A deflection and its first four x-derivatives at one point (docs/model.md
/// (7.9)), or upper bounds of their magnitudes over the beam (10.4).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct Derivatives {
    /// W, m (per unit coefficient for a shape).
    pub w: f64,
    /// W_x, rad.
    pub w_x: f64,
    /// W_xx, 1/m.
    pub w_xx: f64,
    /// W_xxx, 1/m².
    pub w_xxx: f64,
    /// W_xxxx, 1/m³.
    pub w_xxxx: f64,
}

impl Derivatives {
    /// The derivatives of orders j = 0..=4 from `order(j)`: for the formulas
    /// whose terms depend on the order itself (the bounds of (10.4)).
    pub(crate) fn by_order(mut order: impl FnMut(usize) -> f64) -> Self {
        Derivatives {
            w: order(0),
            w_x: order(1),
            w_xx: order(2),
            w_xxx: order(3),
            w_xxxx: order(4),
        }
    }

    /// The derivative of order `j` (0 for W, up to 4 for W_xxxx), for the
    /// same formulas; NaN past the fourth, which is not held.
    pub(crate) fn order(&self, j: usize) -> f64 {
        debug_assert!(j <= 4, "derivative of order {j}: only 0..=4 are held");
        match j {
            0 => self.w,
            1 => self.w_x,
            2 => self.w_xx,
            3 => self.w_xxx,
            4 => self.w_xxxx,
            _ => f64::NAN,
        }
    }

    /// Each derivative combined with `other`'s of the same order by `f`.
    pub(crate) fn zip_with(&self, other: &Derivatives, f: impl Fn(f64, f64) -> f64) -> Self {
        Derivatives {
            w: f(self.w, other.w),
            w_x: f(self.w_x, other.w_x),
            w_xx: f(self.w_xx, other.w_xx),
            w_xxx: f(self.w_xxx, other.w_xxx),
            w_xxxx: f(self.w_xxxx, other.w_xxxx),
        }
    }
}

/// A basis of shapes β_k that W is expanded on, `W = Σ β_k c_k`: the chord
/// model's ([`BeamModel`], docs/model.md (7.10)) or the hub-on-root one
/// (docs/model.md (13.3)).
pub(crate) trait Basis {
    /// The beam's length, m.
    fn length(&self) -> f64;
    /// Number of shapes.
    fn basis_len(&self) -> usize;
    /// The half-waves of the shortest wave W can hold (10.3).
    fn waves(&self) -> usize;
    /// W and its x-derivatives at `x` (m) for coefficients `c`.
    fn deflection(&self, c: &[f64], x: f64) -> Derivatives;
    /// For each shape an upper bound of `max |β_k^(j)|` over the beam, j = 0..=4.
    fn derivative_bounds(&self) -> Vec<Derivatives>;
}

impl Basis for BeamModel {
    fn length(&self) -> f64 {
        self.len
    }
    fn basis_len(&self) -> usize {
        BeamModel::basis_len(self)
    }
    fn waves(&self) -> usize {
        // the shifting method's orthogonalised boundary shapes wiggle like
        // the first modes above N
        self.modes.len() + if self.residual.is_some() { 2 } else { 0 }
    }
    fn deflection(&self, c: &[f64], x: f64) -> Derivatives {
        BeamModel::deflection(self, c, x)
    }
    fn derivative_bounds(&self) -> Vec<Derivatives> {
        BeamModel::derivative_bounds(self)
    }
}
