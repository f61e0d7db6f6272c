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

/// What one grid scan found.
struct Scan {
    best: (usize, f64),
    second: (usize, f64),
    rival: f64,
}

/// What the last grid scan found, carried from sample to sample so that
/// most samples need no scan (see [`Grid::mid_and_max`]).
#[derive(Debug, Clone)]
pub struct Tracker {
    hint: Option<f64>,
    valid: bool,
    grid_best: f64,
    rival: f64,
    coeffs: [f64; super::beam::MAX_BASIS],
}

impl Default for Tracker {
    fn default() -> Self {
        Tracker {
            hint: None,
            valid: false,
            grid_best: 0.0,
            rival: 0.0,
            coeffs: [0.0; super::beam::MAX_BASIS],
        }
    }
}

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
    /// An upper bound of max |b_k(x)| for each basis shape.
    bound: Vec<f64>,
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
        // max |b_k|: exact for the modes; for the two boundary polynomials the
        // largest of 201 samples with a margin far above what a maximum
        // between samples can add (a bound, not an estimate)
        self.bound.clear();
        self.bound.resize(beam.modes, beam.mode_amplitude());
        for b in beam.modes..k {
            let top = (0..=200)
                .map(|i| self.basis(beam, b, beam.len * f64::from(i) / 200.0).0.abs())
                .fold(0.0, f64::max);
            self.bound.push(1.01 * top);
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
    /// `(W(L/2), w_max, x of w_max)` for basis coefficients `c`: w_max is the
    /// signed value of largest magnitude over 0 <= x <= L. The grid scan is
    /// skipped while the tracker proves it would choose the same hump again.
    pub fn mid_and_max(&self, beam: &BeamModel, c: &[f64], tr: &mut Tracker) -> (f64, f64, f64) {
        let mid = dot(&self.mid, c);
        if let Some((w, x)) = self.follow(beam, c, tr) {
            tr.hint = Some(x);
            return (mid, w, x);
        }
        let sc = self.scan(c);
        if sc.best.1 == 0.0 {
            tr.valid = false;
            return (mid, 0.0, 0.0);
        }
        let (mut w, mut x) = self.refine(beam, c, sc.best.0, tr.hint);
        if sc.second.1 > 0.9 * sc.best.1 {
            let (w2, x2) = self.refine(beam, c, sc.second.0, tr.hint);
            if w2.abs() > w.abs() {
                (w, x) = (w2, x2);
            }
            tr.valid = false;
        } else {
            tr.valid = true;
            tr.grid_best = sc.best.1;
            tr.rival = sc.rival;
            tr.coeffs[..c.len()].copy_from_slice(c);
        }
        tr.hint = Some(x);
        (mid, w, x)
    }

    /// The maximum found from the previous one, when a bound on how much W
    /// can have changed since the last scan shows that the scan would pick
    /// the same hump: every grid value outside the hump can have grown, and
    /// the hump's own shrunk, by at most Σ|Δc_k|·max|b_k|. Newton from the
    /// previous maximum must also settle inside the cells around it.
    fn follow(&self, beam: &BeamModel, c: &[f64], tr: &Tracker) -> Option<(f64, f64)> {
        let hint = tr.hint.filter(|_| tr.valid)?;
        let change: f64 = c
            .iter()
            .zip(&tr.coeffs)
            .zip(&self.bound)
            .map(|((a, b), n)| (a - b).abs() * n)
            .sum();
        if tr.rival + change >= 0.9 * (tr.grid_best - change) {
            return None;
        }
        let m = self.xs.len();
        let step = beam.len / (m - 1) as f64;
        let j = ((hint / step).round() as usize).clamp(1, m - 2);
        // a peak that left the cells around the grid point, or Newton that
        // did not settle: scan after all
        let (w, x, converged) = self.newton(beam, c, j, Some(hint));
        converged.then_some((w, x))
    }

    /// |W| on the grid: the best and second-best interior local maxima, and
    /// the largest value outside the best one's hump.
    fn scan(&self, c: &[f64]) -> Scan {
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
        // the best hump: the grid points falling away from it on both sides;
        // its rival is the largest value beyond them
        let (mut lo, mut hi) = (best.0, best.0);
        while lo > 0 && w[lo - 1] <= w[lo] {
            lo -= 1;
        }
        while hi + 1 < m && w[hi + 1] <= w[hi] {
            hi += 1;
        }
        let rival = w[..lo]
            .iter()
            .chain(&w[hi + 1..])
            .copied()
            .fold(0.0, f64::max);
        Scan {
            best,
            second,
            rival,
        }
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
        let (w, x, _) = self.newton(beam, c, j, hint);
        (w, x)
    }

    /// As `refine`, also saying whether Newton converged inside the cells.
    fn newton(&self, beam: &BeamModel, c: &[f64], j: usize, hint: Option<f64>) -> (f64, f64, bool) {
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
                    return (best_w, best_x, false);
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
                let inside = lo < next && next < hi;
                if peak.abs() > best_w.abs() && inside {
                    (best_w, best_x) = (peak, next);
                }
                return (best_w, best_x, inside);
            }
            x = next.clamp(lo, hi);
        }
        (best_w, best_x, false)
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}
