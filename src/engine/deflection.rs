//! w_mid and the true w_max of the deflected beam at one sample
//! (docs/model.md §10, (10.1)–(10.5)).
//!
//! W is tabulated on a grid fine enough to hold every hump of the basis (four
//! points per half-wave of the shortest wave it holds), then each grid-local
//! maximum of |W| that could hold the maximum is refined by a bracketed
//! Newton iteration on W_x = 0 inside its two grid cells. Nothing is carried
//! from sample to sample.

use super::beam::BeamModel;
use nalgebra::{DMatrix, DVector};

/// The peak value is accepted when what the cubic Taylor model of W around
/// the last iterate leaves out is below this fraction of it.
const TOLERANCE: f64 = 1e-13;

/// Most Newton or bisection steps in one bracket (bisection alone halves a
/// cell of at most L/16 to rounding level in about 50).
const MAX_STEPS: usize = 60;

/// The deflection's largest magnitude along the beam.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct Peak {
    /// Signed W of largest |W|, m.
    pub w: f64,
    /// Where it is, m from the elbow.
    pub x: f64,
}

/// The basis tabulated on the search grid, prepared once per solve.
#[derive(Debug, Clone)]
pub(crate) struct DeflectionGrid {
    beam: BeamModel,
    /// Grid points, m.
    x: Vec<f64>,
    /// β_k(x_j): row per grid point, column per basis shape.
    basis: DMatrix<f64>,
    /// β_k'(x_j), likewise.
    basis_x: DMatrix<f64>,
    /// β_k(L/2).
    mid: DVector<f64>,
    /// Upper bounds of max |β_k''| and max |β_k''''| over the beam.
    bound2: DVector<f64>,
    bound4: DVector<f64>,
    /// W_x on the grid (scratch).
    w_x: DVector<f64>,
    /// Grid step, m.
    step: f64,
    /// W on the grid (scratch).
    w: DVector<f64>,

    /// Cells that hold a local maximum of |W| (scratch).
    cells: Vec<usize>,
}

/// Grid points for `beam`: four per half-wave of the shortest wave W can
/// hold, at least 17. With assumed modes that is mode N. The shifting
/// method's orthogonalised boundary shapes wiggle like the first modes above
/// N (random comparisons with a dense search found humps 2.5 points wide on
/// a grid of 4N + 1), so its grid is that of mode N + 4.
pub(crate) fn grid_points(beam: &BeamModel) -> usize {
    let n = beam.modes.len();
    let waves = if beam.residual.is_some() { n + 4 } else { n };
    (4 * waves + 1).max(17)
}

impl DeflectionGrid {
    /// Tabulate the basis of `beam`.
    pub(crate) fn new(beam: &BeamModel) -> Self {
        let g = grid_points(beam);
        let k = beam.basis_len();
        let step = beam.len / (g - 1) as f64;
        let x: Vec<f64> = (0..g).map(|j| j as f64 * step).collect();
        let unit = |col: usize| -> Vec<f64> { (0..k).map(|c| f64::from(c == col)).collect() };
        let units: Vec<Vec<f64>> = (0..k).map(unit).collect();
        let basis = DMatrix::from_fn(g, k, |j, c| beam.deflection(&units[c], x[j])[0]);
        let basis_x = DMatrix::from_fn(g, k, |j, c| beam.deflection(&units[c], x[j])[1]);
        let mid = DVector::from_fn(k, |c, _| beam.deflection(&units[c], beam.len / 2.0)[0]);
        let bounds = beam.derivative_bounds();
        DeflectionGrid {
            beam: beam.clone(),
            x,
            basis,
            basis_x,
            mid,
            bound2: DVector::from_fn(k, |c, _| bounds[c][2]),
            bound4: DVector::from_fn(k, |c, _| bounds[c][4]),
            step,
            w: DVector::zeros(g),
            w_x: DVector::zeros(g),
            cells: Vec::with_capacity(g),
        }
    }

    /// `W(L/2)` (m) for basis coefficients `c`.
    pub(crate) fn w_mid(&self, c: &DVector<f64>) -> f64 {
        self.mid.dot(c)
    }

    /// The signed deflection of largest magnitude over 0 ≤ x ≤ L for basis
    /// coefficients `c` (docs/model.md (10.2)).
    pub(crate) fn w_max(&mut self, c: &DVector<f64>) -> Peak {
        self.w.gemv(1.0, &self.basis, c, 0.0);
        self.w_x.gemv(1.0, &self.basis_x, c, 0.0);
        let (w, w_x) = (&self.w, &self.w_x);
        let g = w.len();
        // the best grid point: W(0) = W(L) = 0, so a maximum is inside
        let mut best = Peak::default();
        for j in 0..g {
            if w[j].abs() > best.w.abs() {
                best = Peak {
                    w: w[j],
                    x: self.x[j],
                };
            }
        }
        // A cell holds a local maximum of |W| where the slope of |W| turns
        // from rising to falling between its ends: this also finds a summit
        // that hides between grid values rising towards a higher one.
        let mut cells = std::mem::take(&mut self.cells);
        cells.clear();
        cells.extend((0..g - 1).filter(|&j| {
            let s = (w[j] + w[j + 1]).signum();
            s * w_x[j] > 0.0 && s * w_x[j + 1] < 0.0
        }));
        let top = |j: usize| w[j].abs().max(w[j + 1].abs());
        cells.sort_by(|&a, &b| top(b).total_cmp(&top(a)));
        // Near a peak W_x = 0, so |W| exceeds its value at the nearer end of
        // the cell (at most h/2 away) by at most (h/2)²/2 · max|W_xx|.
        let rise = self.step * self.step / 8.0 * abs_dot(&self.bound2, c);
        let bound4 = abs_dot(&self.bound4, c);
        for &j in &cells {
            if top(j) + rise <= best.w.abs() {
                break; // this cell and every lower one cannot hold the maximum
            }
            let peak = self.refine(c, j, bound4);
            if peak.w.abs() > best.w.abs() {
                best = peak;
            }
        }
        self.cells = cells;
        best
    }

    /// The peak of |W| inside cell `j` (from grid point j to j + 1), whose
    /// ends have slopes of |W| of opposite signs, by Newton on W_x = 0 kept
    /// inside a bracket that shrinks towards the peak (bisection where Newton
    /// would leave it or the curvature has the wrong sign). Starts where the
    /// slope interpolated linearly between the ends is zero. `bound4` bounds
    /// |W''''| along the beam.
    fn refine(&self, c: &DVector<f64>, j: usize, bound4: f64) -> Peak {
        let sign = (self.w[j] + self.w[j + 1]).signum();
        let (mut lo, mut hi) = (self.x[j], self.x[j + 1]);
        let (slope_lo, slope_hi) = (self.w_x[j], self.w_x[j + 1]);
        let mut x = lo + (hi - lo) * slope_lo / (slope_lo - slope_hi);
        let mut best = Peak::default();
        for _ in 0..MAX_STEPS {
            let [w, w_x, w_xx, w_xxx, _] = self.beam.deflection(c.as_slice(), x);
            if sign * w > sign * best.w {
                best = Peak { w, x };
            }
            // |W| rises towards the peak: keep the peak inside [lo, hi]
            if sign * w_x > 0.0 {
                lo = x;
            } else {
                hi = x;
            }
            let newton = x - w_x / w_xx;
            let concave = sign * w_xx < 0.0;
            if concave && newton >= lo && newton <= hi {
                let d = newton - x;
                // W at the Newton point from its cubic Taylor model, which
                // leaves out at most bound4 · d⁴/24
                let model = w + w_x * d + w_xx * d * d / 2.0 + w_xxx * d * d * d / 6.0;
                if bound4 * d.powi(4) / 24.0 <= TOLERANCE * model.abs() {
                    if sign * model > sign * best.w {
                        best = Peak {
                            w: model,
                            x: newton,
                        };
                    }
                    return best;
                }
                x = newton;
            } else {
                x = 0.5 * (lo + hi);
            }
            if hi - lo <= 4.0 * f64::EPSILON * self.beam.len {
                break;
            }
        }
        best
    }
}

/// `Σ b_k |c_k|`: a bound on a derivative of W from the basis' bounds `b`.
fn abs_dot(b: &DVector<f64>, c: &DVector<f64>) -> f64 {
    b.iter().zip(c.iter()).map(|(b, c)| b * c.abs()).sum()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::{Method, Params};

    /// The largest |W| on a dense grid refined by golden-section search.
    fn dense(beam: &BeamModel, c: &[f64]) -> f64 {
        let w = |x: f64| beam.deflection(c, x)[0];
        let n = 20_000;
        let h = beam.len / n as f64;
        let j = (0..=n)
            .max_by(|&a, &b| w(a as f64 * h).abs().total_cmp(&w(b as f64 * h).abs()))
            .unwrap_or(0);
        let (mut a, mut b) = (
            (j as f64 - 1.0).max(0.0) * h,
            (j as f64 + 1.0).min(n as f64) * h,
        );
        let r = (5f64.sqrt() - 1.0) / 2.0;
        for _ in 0..80 {
            let (x1, x2) = (b - r * (b - a), a + r * (b - a));
            if w(x1).abs() > w(x2).abs() {
                b = x2;
            } else {
                a = x1;
            }
        }
        w(0.5 * (a + b))
    }

    #[test]
    fn the_peak_of_single_modes_and_mixtures_is_found() {
        let arm = Params::default().arm;
        for method in [Method::AssumedModes, Method::Shifting] {
            for modes in [1, 3, 8] {
                let beam = BeamModel::new(&arm, modes, method);
                let mut grid = DeflectionGrid::new(&beam);
                for trial in 0..40 {
                    let c: Vec<f64> = (0..beam.basis_len())
                        .map(|k| ((trial * 7 + k * 13) as f64).sin() / (k as f64 + 1.0))
                        .collect();
                    let peak = grid.w_max(&DVector::from_column_slice(&c));
                    let want = dense(&beam, &c);
                    assert!(
                        (peak.w - want).abs() <= 1e-10 * want.abs(),
                        "{method:?} N={modes} trial {trial}: {} vs {want}",
                        peak.w
                    );
                    assert!((beam.deflection(&c, peak.x)[0] - peak.w).abs() <= 1e-12 * want.abs());
                }
            }
        }
    }

    #[test]
    fn one_mode_peaks_at_its_crest() {
        let arm = Params::default().arm;
        let beam = BeamModel::new(&arm, 2, Method::AssumedModes);
        let mut grid = DeflectionGrid::new(&beam);
        let peak = grid.w_max(&DVector::from_column_slice(&[0.0, -1.0]));
        // −φ_2 peaks at x = L/4 with value −sqrt(2/(ρL))
        assert!((peak.x - beam.len / 4.0).abs() < 1e-9);
        assert!((peak.w + beam.mode_amplitude()).abs() < 1e-14);
    }
}
