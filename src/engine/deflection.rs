//! w_mid and the true w_max of the deflected beam at one sample (MODEL.md §10).
//!
//! W is evaluated on a grid fine enough to separate the humps of the highest
//! mode (four points per half-wave, never fewer than 9), then the best local
//! maxima of |W| are refined by Newton on W_x = 0 inside their bracketing grid
//! cells. MODEL.md §10 suggests a grid of at least 201 points; this coarser
//! grid plus Newton finds the same maximum (tests check it against a
//! brute-force search on 20 001 points) at a tenth of the cost.

use super::beam::BeamModel;
use super::trig::small_sin_cos;

/// Basis values (and their first two x-derivatives) on the search grid,
/// prepared once per solve.
#[derive(Debug, Default, Clone)]
pub struct Grid {
    xs: Vec<f64>,
    /// Row per grid point: b_k(x_j) for every basis shape k.
    table: Vec<f64>,
    /// Rows of b_k'(x_j).
    table_x: Vec<f64>,
    /// Rows of b_k''(x_j).
    table_xx: Vec<f64>,
    /// Column per basis shape: b_k(x_j) for every grid point j.
    columns: Vec<f64>,
    mid: Vec<f64>,
    unit: Vec<f64>,
    /// sin and cos of πx_j/L at each grid point.
    trig: Vec<(f64, f64)>,
    k: usize,
}

/// Grid points used for `modes` modes: four per half-wave of the highest
/// mode, at least 9.
pub fn grid_points(modes: usize) -> usize {
    (4 * modes + 1).clamp(9, MAX_GRID)
}

/// Grid points for the most modes (32): steps from a grid point stay within
/// one cell, |πδ/L| <= π/8 < 0.4, the range of `small_sin_cos`.
const MAX_GRID: usize = 4 * 32 + 1;

impl Grid {
    /// Tabulate the basis of `beam` on the grid.
    pub fn prepare(&mut self, beam: &BeamModel) {
        let m = grid_points(beam.modes);
        let k = beam.basis_len();
        self.k = k;
        self.xs.clear();
        self.trig.clear();
        self.table.clear();
        self.table_x.clear();
        self.table_xx.clear();
        self.mid.clear();
        self.unit.clear();
        self.unit.resize(k, 0.0);
        for j in 0..m {
            let x = beam.len * j as f64 / (m - 1) as f64;
            self.xs.push(x);
            self.trig
                .push((std::f64::consts::PI * x / beam.len).sin_cos());
            for b in 0..k {
                let (w, wx, wxx) = self.basis(beam, b, x);
                self.table.push(w);
                self.table_x.push(wx);
                self.table_xx.push(wxx);
            }
        }
        for b in 0..k {
            let w = self.basis(beam, b, beam.len / 2.0).0;
            self.mid.push(w);
        }
        self.columns.clear();
        for b in 0..k {
            for j in 0..m {
                self.columns.push(self.table[j * k + b]);
            }
        }
    }

    fn basis(&mut self, beam: &BeamModel, b: usize, x: f64) -> (f64, f64, f64) {
        self.unit.iter_mut().for_each(|u| *u = 0.0);
        self.unit[b] = 1.0;
        beam.deflection(&self.unit, x)
    }

    /// `(W(L/2), w_max, x of w_max)` for basis coefficients `c`: w_max is the
    /// signed value of largest magnitude over 0 <= x <= L.
    /// `hint` is where the maximum was at the previous sample: Newton starts
    /// there when it lies in the cells of the best grid point, which makes
    /// one evaluation enough almost always.
    pub fn mid_and_max(&self, beam: &BeamModel, c: &[f64], hint: Option<f64>) -> (f64, f64, f64) {
        let mid = dot(&self.mid, c);
        let m = self.xs.len();
        // |W| at every grid point, column by column (vectorises)
        let mut w = [0.0f64; MAX_GRID];
        let w = &mut w[..m];
        for (k, ck) in c.iter().enumerate().take(self.k) {
            let col = &self.columns[k * m..(k + 1) * m];
            for (wj, bj) in w.iter_mut().zip(col) {
                *wj += ck * bj;
            }
        }
        for wj in w.iter_mut() {
            *wj = wj.abs();
        }
        // best and second-best interior local maxima of |W|
        let (mut best, mut second) = ((0usize, 0.0f64), (0usize, 0.0f64));
        for j in 1..m - 1 {
            let (a, p, n) = (w[j], w[j - 1], w[j + 1]);
            if a >= p && a >= n && a > second.1 {
                if a > best.1 {
                    second = best;
                    best = (j, a);
                } else {
                    second = (j, a);
                }
            }
        }
        if best.1 == 0.0 {
            return (mid, 0.0, 0.0);
        }
        let (mut w, mut x) = self.refine(beam, c, best.0, hint);
        if second.1 > 0.9 * best.1 {
            let (w2, x2) = self.refine(beam, c, second.0, hint);
            if w2.abs() > w.abs() {
                (w, x) = (w2, x2);
            }
        }
        (mid, w, x)
    }

    fn row_dot(&self, table: &[f64], c: &[f64], j: usize) -> f64 {
        dot(&table[j * self.k..(j + 1) * self.k], c)
    }

    /// Newton on W_x = 0 inside the cells around grid point j, from the
    /// previous sample's maximum if it lies there, else from one step on the
    /// tabulated derivatives; exact evaluations follow until the step is below
    /// 1e-6 L (usually one). The peak value is the last evaluation's
    /// third-order Taylor value at the Newton point: its error is of order
    /// W_xxxx·step⁴, far below 1e-10 of the peak (tests check 2e-8 against a
    /// dense search).
    fn refine(&self, beam: &BeamModel, c: &[f64], j: usize, hint: Option<f64>) -> (f64, f64) {
        let (lo, hi) = (self.xs[j - 1], self.xs[j + 1]);
        let w0 = self.row_dot(&self.table, c, j);
        let (mut best_w, mut best_x) = (w0, self.xs[j]);
        let mut x = match hint.filter(|h| (lo..=hi).contains(h)) {
            Some(h) => h,
            None => {
                let wx0 = self.row_dot(&self.table_x, c, j);
                let wxx0 = self.row_dot(&self.table_xx, c, j);
                // |W| has a maximum where W W_xx < 0; elsewhere Newton climbs down
                if w0 * wxx0 >= 0.0 {
                    return (best_w, best_x);
                }
                (self.xs[j] - wx0 / wxx0).clamp(lo, hi)
            }
        };
        let k1 = std::f64::consts::PI / beam.len;
        let (sj, cj) = self.trig[j];
        for _ in 0..4 {
            // sin/cos of πx/L by angle addition from the grid point
            let (sd, cd) = small_sin_cos(k1 * (x - self.xs[j]));
            let trig = (sj * cd + cj * sd, cj * cd - sj * sd);
            let [w, wx, wxx, wxxx] = beam.deflection_with(c, x, trig);
            if w.abs() > best_w.abs() {
                (best_w, best_x) = (w, x);
            }
            if w * wxx >= 0.0 {
                break;
            }
            let step = wx / wxx;
            let next = x - step;
            // Taylor to third order at the Newton point; the fourth-order
            // term left out is smaller than the cubic one by about k·step
            let cubic = wxxx * step * step * step / 6.0;
            let peak = w - 0.5 * wx * step - cubic;
            if cubic.abs() < 1e-10 * w.abs() && step.abs() < 1e-3 * beam.len {
                if peak.abs() > best_w.abs() && (lo..=hi).contains(&next) {
                    (best_w, best_x) = (peak, next);
                }
                break;
            }
            x = next.clamp(lo, hi);
        }
        (best_w, best_x)
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}
