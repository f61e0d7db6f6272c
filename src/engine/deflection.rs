//! w_mid and the true w_max of the deflected beam at every sample
//! (docs/model.md §10, (10.1)–(10.6)).
//!
//! At each sample, W is tabulated on a grid (10.3) as the basis at the grid
//! points times the sample's coefficients. Then the sample is searched by
//! branch and bound over the cells of the grid:
//! - a cell is dropped when the curvature bound (10.4) shows that nothing in
//!   it can beat the best value found;
//! - a cell where |W| is provably concave (10.5) holds at most one summit,
//!   found by a bracketed Newton iteration and accepted by the bound (10.6);
//! - any other cell is halved.
//!
//! Nothing is carried from sample to sample.

use super::beam::BeamModel;
use nalgebra::{DMatrix, DVector};

/// The peak is accepted when the most by which W can still exceed the best
/// value found is below this fraction of it (10.6).
const TOLERANCE: f64 = 1e-11;

/// Most evaluations of W in one sample's search: a safeguard that ends the
/// search of a pathological sample. The most any sample of the 2 000 random
/// runs of tests/w_max_dense.rs needs is 135; most need two or three.
const MAX_EVALUATIONS: usize = 4096;

/// W and its first two x-derivatives at one point of the beam.
#[derive(Debug, Clone, Copy)]
struct Point {
    /// Distance from the elbow, m.
    x: f64,
    /// W, m.
    w: f64,
    /// W_x.
    w_x: f64,
    /// W_xx, 1/m.
    w_xx: f64,
}

/// A cell of the search, between two points.
#[derive(Debug, Clone, Copy)]
struct Cell {
    lo: Point,
    hi: Point,
}

impl Cell {
    fn width(&self) -> f64 {
        self.hi.x - self.lo.x
    }

    /// The larger |W| at the cell's ends.
    fn top(&self) -> f64 {
        self.lo.w.abs().max(self.hi.w.abs())
    }
}

/// Bounds of |W_xx| and |W_xxxx| along the whole beam at one sample, from
/// its basis coefficients: `Σ_k |c_k| max_x |β_k''|` and likewise (10.4).
#[derive(Debug, Clone, Copy)]
struct Bounds {
    w_xx: f64,
    w_xxxx: f64,
}

/// The basis tabulated on the search grid, prepared once per solve.
#[derive(Debug, Clone)]
pub(crate) struct DeflectionGrid {
    beam: BeamModel,
    /// Grid points x_j, m.
    x: Vec<f64>,
    /// The basis at the grid points, `B_kj = β_k(x_j)`: a column per grid
    /// point, a row per basis shape, so that W on the grid is `Bᵀ c`.
    basis: DMatrix<f64>,
    /// β_k'(x_j) and β_k''(x_j), likewise.
    basis_x: DMatrix<f64>,
    basis_xx: DMatrix<f64>,
    /// β_k(L/2).
    mid: DVector<f64>,
    /// Upper bounds of max |β_k''| and max |β_k''''| over the beam.
    bound2: Vec<f64>,
    bound4: Vec<f64>,
}

/// One sample's search: its coefficients, W on the grid, and the cells
/// still to search (scratch reused from sample to sample; nothing in it
/// carries over).
struct Search {
    c: DVector<f64>,
    w: DVector<f64>,
    cells: Vec<Cell>,
}

/// Grid points for `beam` (docs/model.md (10.3)): four per half-wave of the
/// highest mode, at least 9. The search is exact on any grid; a grid this
/// fine leaves few cells to halve.
pub(crate) fn grid_points(beam: &BeamModel) -> usize {
    (4 * beam.modes.len() + 1).max(9)
}

impl DeflectionGrid {
    /// Tabulate the basis of `beam`.
    pub(crate) fn new(beam: &BeamModel) -> Self {
        let g = grid_points(beam);
        let k = beam.basis_len();
        let step = beam.len / (g - 1) as f64;
        let x: Vec<f64> = (0..g).map(|j| j as f64 * step).collect();
        let units: Vec<Vec<f64>> = (0..k)
            .map(|row| (0..k).map(|c| f64::from(c == row)).collect())
            .collect();
        let at = |k: usize, x: f64| beam.deflection(&units[k], x);
        let bounds = beam.derivative_bounds();
        DeflectionGrid {
            beam: beam.clone(),
            basis: DMatrix::from_fn(k, g, |k, j| at(k, x[j])[0]),
            basis_x: DMatrix::from_fn(k, g, |k, j| at(k, x[j])[1]),
            basis_xx: DMatrix::from_fn(k, g, |k, j| at(k, x[j])[2]),
            mid: DVector::from_fn(k, |k, _| at(k, beam.len / 2.0)[0]),
            bound2: bounds.iter().map(|b| b[2]).collect(),
            bound4: bounds.iter().map(|b| b[4]).collect(),
            x,
        }
    }

    /// w_mid (10.1) and w_max (10.2) of every sample, m. `coefficients(i,
    /// c)` writes the basis coefficients of sample `i` into `c`.
    pub(crate) fn fill(
        &self,
        coefficients: impl Fn(usize, &mut [f64]),
        w_mid: &mut [f64],
        w_max: &mut [f64],
    ) {
        let (k, g) = self.basis.shape();
        let mut search = Search {
            c: DVector::zeros(k),
            w: DVector::zeros(g),
            cells: Vec::with_capacity(2 * g),
        };
        for (i, (mid, max)) in w_mid.iter_mut().zip(w_max.iter_mut()).enumerate() {
            coefficients(i, search.c.as_mut_slice());
            // (10.3) W on the grid, Bᵀ c: each grid point's column of B dotted with c
            let c = search.c.as_slice();
            for (w, column) in search.w.iter_mut().zip(self.basis.column_iter()) {
                *w = dot(column.as_slice(), c);
            }
            *mid = dot(self.mid.as_slice(), c);
            *max = self.peak(&mut search);
        }
    }

    /// The signed deflection of largest magnitude over 0 ≤ x ≤ L of the
    /// sample in `search`.
    fn peak(&self, search: &mut Search) -> f64 {
        let Search { c, w, cells } = search;
        let c = c.as_slice();
        let bounds = Bounds {
            w_xx: abs_dot(&self.bound2, c),
            w_xxxx: abs_dot(&self.bound4, c),
        };
        if !(bounds.w_xx.is_finite() && bounds.w_xxxx.is_finite()) {
            return f64::NAN;
        }
        // the best grid point (W(0) = W(L) = 0, so the maximum is inside)
        let mut best = w.iter().fold(
            0.0,
            |best: f64, &v| if v.abs() > best.abs() { v } else { best },
        );
        cells.clear();
        for j in 0..w.len() - 1 {
            let h = self.x[j + 1] - self.x[j];
            if w[j].abs().max(w[j + 1].abs()) + rise(h, bounds) > best.abs() {
                cells.push(Cell {
                    lo: self.grid_point(j, w[j], c),
                    hi: self.grid_point(j + 1, w[j + 1], c),
                });
            }
        }
        let mut evaluations = 0;
        while let Some(cell) = cells.pop() {
            let rise = rise(cell.width(), bounds);
            if cell.top() + rise <= best.abs() {
                continue; // (10.4) nothing in the cell can beat the best value
            }
            if rise <= TOLERANCE * best.abs() || evaluations >= MAX_EVALUATIONS {
                continue; // (10.6) nothing in the cell beats it by more than the tolerance
            }
            // the sign of the hump that could beat the best: that of the higher end
            let sign = if cell.lo.w.abs() >= cell.hi.w.abs() {
                cell.lo.w.signum()
            } else {
                cell.hi.w.signum()
            };
            if let Some(curvature) = concavity(&cell, sign, bounds) {
                // (10.5) one summit at most; it is inside only if |W| rises
                // from lo and falls towards hi (else the cell's highest point
                // is an end, already counted)
                if sign * cell.lo.w_x > 0.0 && sign * cell.hi.w_x < 0.0 {
                    let (peak, used) = self.summit(c, &cell, sign, curvature);
                    evaluations += used;
                    if peak.abs() > best.abs() {
                        best = peak;
                    }
                }
                continue;
            }
            let mid = self.point(c, 0.5 * (cell.lo.x + cell.hi.x));
            evaluations += 1;
            if mid.w.abs() > best.abs() {
                best = mid.w;
            }
            cells.push(Cell {
                lo: cell.lo,
                hi: mid,
            });
            cells.push(Cell {
                lo: mid,
                hi: cell.hi,
            });
        }
        best
    }

    /// Grid point `j`, where W is `w`, with its derivatives from the tables.
    fn grid_point(&self, j: usize, w: f64, c: &[f64]) -> Point {
        Point {
            x: self.x[j],
            w,
            w_x: dot(self.basis_x.column(j).as_slice(), c),
            w_xx: dot(self.basis_xx.column(j).as_slice(), c),
        }
    }

    /// W and its derivatives at `x`, from the basis itself.
    fn point(&self, c: &[f64], x: f64) -> Point {
        let [w, w_x, w_xx, _, _] = self.beam.deflection(c, x);
        Point { x, w, w_x, w_xx }
    }

    /// (10.6) The summit of `sign`·W in `cell`, where `sign`·W rises at the
    /// left end, falls at the right and has curvature at most −`curvature`
    /// throughout, with the number of evaluations used. Newton on W_x = 0,
    /// kept inside a bracket that shrinks towards the summit (bisection where
    /// Newton would leave it), from where the slope interpolated linearly
    /// across the cell is zero. Accepted at a point x once
    /// `W_x(x)² / (2 curvature)`, the most by which a function that concave
    /// can rise above W(x), is below the tolerance.
    fn summit(&self, c: &[f64], cell: &Cell, sign: f64, curvature: f64) -> (f64, usize) {
        let (mut lo, mut hi) = (cell.lo.x, cell.hi.x);
        let (a, b) = (cell.lo.w_x, cell.hi.w_x);
        let mut x = lo + (hi - lo) * a / (a - b);
        let mut best = 0.0;
        let mut used = 0;
        while used < MAX_EVALUATIONS {
            let p = self.point(c, x);
            used += 1;
            if sign * p.w > sign * best {
                best = p.w;
            }
            if p.w_x * p.w_x / (2.0 * curvature) <= TOLERANCE * p.w.abs() {
                break;
            }
            // |W| rises towards the summit: keep it inside [lo, hi]
            if sign * p.w_x > 0.0 {
                lo = x;
            } else {
                hi = x;
            }
            if hi - lo <= 4.0 * f64::EPSILON * self.beam.len {
                break;
            }
            let newton = x - p.w_x / p.w_xx;
            x = if newton > lo && newton < hi {
                newton
            } else {
                0.5 * (lo + hi)
            };
        }
        (best, used)
    }
}

/// (10.4) The most by which |W| can rise inside a cell of width `h` above the
/// larger |W| at its ends: `h²/8 · max|W_xx|`, the error bound of linear
/// interpolation.
fn rise(h: f64, bounds: Bounds) -> f64 {
    h * h / 8.0 * bounds.w_xx
}

/// (10.5) When `sign`·W is concave throughout `cell`, the least magnitude of
/// its curvature there. The curvature `sign`·W_xx at any point of the cell
/// is at most the larger of its values at the ends plus `h²/8 ·
/// max|W_xxxx|`, as in (10.4).
fn concavity(cell: &Cell, sign: f64, bounds: Bounds) -> Option<f64> {
    let h = cell.width();
    let highest = (sign * cell.lo.w_xx).max(sign * cell.hi.w_xx) + h * h / 8.0 * bounds.w_xxxx;
    (highest < 0.0).then_some(-highest)
}

/// `Σ a_k b_k`.
fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(a, b)| a * b).sum()
}

/// `Σ b_k |c_k|`: a bound on a derivative of W from the basis' bounds `b`.
fn abs_dot(b: &[f64], c: &[f64]) -> f64 {
    b.iter().zip(c).map(|(b, c)| b * c.abs()).sum()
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

    /// w_max of each coefficient vector of `cs` by [`DeflectionGrid::fill`].
    fn w_max_of(grid: &DeflectionGrid, cs: &[Vec<f64>]) -> Vec<f64> {
        let (mut mid, mut max) = (vec![0.0; cs.len()], vec![0.0; cs.len()]);
        grid.fill(|i, c| c.copy_from_slice(&cs[i]), &mut mid, &mut max);
        max
    }

    #[test]
    fn the_peak_of_single_modes_and_mixtures_is_found() {
        let arm = Params::default().arm;
        for method in [Method::AssumedModes, Method::Shifting] {
            for modes in [1, 3, 8] {
                let beam = BeamModel::new(&arm, modes, method);
                let grid = DeflectionGrid::new(&beam);
                // more trials than one block of samples
                let cs: Vec<Vec<f64>> = (0..300)
                    .map(|trial| {
                        (0..beam.basis_len())
                            .map(|k| ((trial * 7 + k * 13) as f64).sin() / (k as f64 + 1.0))
                            .collect()
                    })
                    .collect();
                let got = w_max_of(&grid, &cs);
                for (trial, (c, got)) in cs.iter().zip(got).enumerate().step_by(7) {
                    let want = dense(&beam, c);
                    assert!(
                        (got - want).abs() <= 1e-10 * want.abs(),
                        "{method:?} N={modes} trial {trial}: {got} vs {want}"
                    );
                }
            }
        }
    }

    #[test]
    fn two_summits_on_a_flat_top_between_grid_points_are_told_apart() {
        // W ∝ sin u + (1/9 + 0.006) sin 3u + 1e-4 sin 2u, u = πx/L: sin u + sin
        // 3u/9 has a flat top (W'' = 0 at mid-span); a little more of mode 3
        // splits it into two summits 0.126 L apart with a dip between, all
        // inside the two grid cells around mid-span (h = L/12)
        let arm = Params::default().arm;
        let beam = BeamModel::new(&arm, 3, Method::AssumedModes);
        let grid = DeflectionGrid::new(&beam);
        let c = vec![1.0, 1e-4, 1.0 / 9.0 + 0.006];
        let slope = |u: f64| beam.deflection(&c, u * beam.len)[1];
        let turns: Vec<f64> = (1..1000)
            .map(|i| i as f64 / 1000.0)
            .filter(|&u| slope(u - 0.001).signum() != slope(u).signum())
            .collect();
        assert_eq!(turns.len(), 3, "two summits and a dip: {turns:?}");
        assert!(turns[0] > 5.0 / 12.0 && turns[2] < 7.0 / 12.0, "{turns:?}");
        let got = w_max_of(&grid, std::slice::from_ref(&c))[0];
        let want = dense(&beam, &c);
        assert!((got - want).abs() <= 1e-11 * want.abs(), "{got} vs {want}");
    }

    #[test]
    fn one_mode_peaks_at_its_crest_and_mid_span_is_read() {
        let arm = Params::default().arm;
        let beam = BeamModel::new(&arm, 2, Method::AssumedModes);
        let grid = DeflectionGrid::new(&beam);
        let (mut mid, mut max) = ([0.0], [0.0]);
        // −φ_2 peaks at x = L/4 with value −sqrt(2/(ρL))
        grid.fill(|_, c| c.copy_from_slice(&[0.0, -1.0]), &mut mid, &mut max);
        assert!((max[0] + beam.mode_amplitude()).abs() < 1e-14);
        // φ_2(L/2) = 0, φ_1(L/2) = sqrt(2/(ρL))
        grid.fill(|_, c| c.copy_from_slice(&[0.5, -1.0]), &mut mid, &mut max);
        assert!((mid[0] - 0.5 * beam.mode_amplitude()).abs() < 1e-14);
    }
}
