//! Bounds on the chord model's basis shapes and their x-derivatives over
//! the beam (docs/model.md (10.4)), which the search for w_max (§10) uses to
//! skip the grid cells that cannot hold the maximum.

use super::basis::Derivatives;
use super::beam::{BeamModel, Mode};
use std::f64::consts::PI;

impl BeamModel {
    /// For each basis shape β_k, an upper bound of `max |β_k^(j)|` over the
    /// beam for derivative orders j = 0..=4: the modes' exactly; for the
    /// orthogonalised boundary shapes the smaller of two bounds (docs/model.md
    /// (10.4)):
    /// - the triangle inequality on `ã = a − Σ a_n φ_n`, `b̃ = b − Σ b_n φ_n`;
    /// - for ã and j ≤ 3, the sine series it is the tail of: a meets the
    ///   pinned conditions (a = a'' = 0 at both ends), so `ã = Σ_(n>N) a_n φ_n`
    ///   with `a_n = 0` for even n and `|a_n| φ_n amplitude = 96 L/(nπ)⁵` for
    ///   odd n (7.4), and `|ã^(j)| <= Σ_(odd n>N) 96 L^(1−j) (nπ)^(j−5)`;
    /// - for b̃ and j ≤ 1 likewise: b = (L²/EI)(u/3 − u²/2 + u³/6) vanishes at
    ///   both ends, its sine coefficients are `(L²/EI) 2/(nπ)³` for every n, and
    ///   `|b̃^(j)| <= Σ_(n>N) (L^(2−j)/EI) 2 (nπ)^(j−3)`.
    pub(crate) fn derivative_bounds(&self) -> Vec<Derivatives> {
        let amp = self.mode_amplitude();
        // amp k^j, as (((amp k) k) k) k
        let mode_bound = |m: &Mode| {
            let mut b = amp;
            Derivatives::by_order(|j| {
                if j > 0 {
                    b *= m.k;
                }
                b
            })
        };
        let mut out: Vec<Derivatives> = self.modes.iter().map(mode_bound).collect();
        if self.residual.is_some() {
            let l = self.len;
            // |a^(j)| and |b^(j)| on [0, L], bounded by their maxima or the sums of the
            // |coefficients| of their polynomials in u = x/L (shape_a, shape_b)
            let a = Derivatives {
                w: l * 4.0,
                w_x: 11.0,
                w_xx: 24.0 / l,
                w_xxx: 36.0 / (l * l),
                w_xxxx: 24.0 / l.powi(3),
            };
            let e = 1.0 / self.ei;
            let b = Derivatives {
                w: e * l * l,
                w_x: e * l * 2.0,
                w_xx: e,
                w_xxx: e / l,
                w_xxxx: 0.0,
            };
            for (shape, share) in [
                (a, self.modes.iter().map(|m| m.a_n).collect::<Vec<_>>()),
                (b, self.modes.iter().map(|m| m.b_n).collect::<Vec<_>>()),
            ] {
                let mut bound = shape;
                for (m, s) in self.modes.iter().zip(share) {
                    bound = bound.zip_with(&mode_bound(m), |b, mb| b + s.abs() * mb);
                }
                out.push(bound);
            }
            let n = self.modes.len();
            if let Some(a_tilde) = out.get_mut(n) {
                let before = *a_tilde;
                *a_tilde = Derivatives::by_order(|j| {
                    let bound = before.order(j);
                    if j >= 4 {
                        return bound;
                    }
                    let p = 5 - j as i32;
                    let tail = 96.0 * l.powi(1 - j as i32) * PI.powi(-p) * odd_tail(n, p);
                    bound.min(tail)
                });
            }
            let ei = self.ei;
            if let Some(b_tilde) = out.get_mut(n + 1) {
                let before = *b_tilde;
                *b_tilde = Derivatives::by_order(|j| {
                    let bound = before.order(j);
                    if j >= 2 {
                        return bound;
                    }
                    let p = 3 - j as i32;
                    let tail = 2.0 * l.powi(2 - j as i32) / ei * PI.powi(-p) * every_tail(n, p);
                    bound.min(tail)
                });
            }
        }
        out
    }
}

/// An upper bound of `Σ n^−p` over the odd n above `n_modes` (p ≥ 2): the
/// first term plus half the integral of `n^−p` from it on (the terms fall,
/// two apart).
fn odd_tail(n_modes: usize, p: i32) -> f64 {
    let first = (n_modes + 1 + n_modes % 2) as f64;
    first.powi(-p) + first.powi(1 - p) / (2.0 * f64::from(p - 1))
}

/// An upper bound of `Σ n^−p` over every n above `n_modes` (p ≥ 2): the
/// first term plus the integral of `n^−p` from it on (the terms fall).
fn every_tail(n_modes: usize, p: i32) -> f64 {
    let first = (n_modes + 1) as f64;
    first.powi(-p) + first.powi(1 - p) / f64::from(p - 1)
}
