//! w_mid and the true w_max of the deflected beam at every sample
//! (docs/model.md §10, (10.1)–(10.5)).
//!
//! At each sample W is tabulated on a grid fine enough to hold every hump
//! of the basis (four points per half-wave of the shortest wave it holds),
//! as Σ_k c_k β_k. Then every grid-local maximum of |W| that could hold the
//! maximum is refined by a bracketed Newton iteration on W_x = 0 inside the
//! cell where the slope of |W| turns, starting at the summit of the cubic
//! that matches W and W_x at the cell's ends.
//!
//! From sample to sample the summit is carried ([`tracker`]): the grid
//! search runs only where the certificate of docs/model.md §10 (10.6)–(10.8)
//! cannot prove the carried summit global.

mod tracker;

use super::basis::{Basis, Derivatives};
use nalgebra::{DMatrix, DVector};
pub(crate) use tracker::{Largest, Tracker};

/// The peak value is accepted when what the cubic Taylor model of W around
/// the last iterate leaves out is below this fraction of it.
const TOLERANCE: f64 = 1e-13;

/// Most Newton or bisection steps in one cell (bisection alone halves a cell
/// of at most L/8 to rounding level in about 50).
const MAX_STEPS: usize = 60;

/// A summit of |W|: where it is and the signed W there.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct Summit {
    /// Its abscissa, m from the elbow.
    pub x: f64,
    /// W there, m (signed).
    pub w: f64,
}

/// One sample's data in the search: basis coefficients, W on the grid, W_x
/// around the hump being searched, and a bound on |W''''| along the beam.
struct Sample<'a> {
    c: &'a [f64],
    w: &'a [f64],
    w_x: &'a [f64],
    bound4: f64,
}

/// The basis tabulated on the search grid, prepared once per solve.
#[derive(Debug, Clone)]
pub(crate) struct DeflectionGrid<B> {
    beam: B,
    /// Grid points x_j, m.
    x: Vec<f64>,
    /// β_k(x_j): column k holds basis shape k on the grid.
    basis: DMatrix<f64>,
    /// β_k'(x_j): column j holds the basis' slopes at grid point x_j (W_x
    /// is wanted at a few points only).
    basis_x: DMatrix<f64>,
    /// β_k''(x_j): column k holds basis shape k's curvature on the grid (for
    /// the tracker's certificate, tabulated at full searches only).
    basis_xx: DMatrix<f64>,
    /// β_k(L/2).
    mid: DVector<f64>,
    /// Upper bounds of max |β_k^(j)| over the beam, j = 0..=4.
    bound0: Vec<f64>,
    bound1: Vec<f64>,
    bound2: Vec<f64>,
    bound3: Vec<f64>,
    bound4: Vec<f64>,
    /// Grid step, m.
    step: f64,
}

/// One sample on the grid (scratch, reused from sample to sample).
#[derive(Debug, Clone)]
pub(crate) struct OnGrid {
    /// Basis coefficients c_k.
    c: Vec<f64>,
    /// W(x_j), and W_x(x_j) where the search needs it (near the humps).
    w: Vec<f64>,
    w_x: Vec<f64>,
    /// W_xx(x_j), for the tracker's certificate.
    w_xx: Vec<f64>,
    /// Grid-local maxima of |W|.
    humps: Vec<usize>,
}

/// Grid points for `beam` (docs/model.md (10.3)): four per half-wave of the
/// shortest wave W can hold, at least 9. With assumed modes that is mode N.
/// The shifting method's orthogonalised boundary shapes wiggle like the
/// first modes above N, so its grid is that of mode N + 2 (random
/// comparisons with a dense search, and the regression cases in
/// tests/flexible.rs, find no miss with it; with the grid of mode N they do).
pub(crate) fn grid_points(beam: &impl Basis) -> usize {
    (4 * beam.waves() + 1).max(9)
}

impl<B: Basis + Clone> DeflectionGrid<B> {
    /// Tabulate the basis of `beam`.
    pub(crate) fn new(beam: &B) -> Self {
        let g = grid_points(beam);
        let k = beam.basis_len();
        let step = beam.length() / (g - 1) as f64;
        let x: Vec<f64> = (0..g).map(|j| j as f64 * step).collect();
        let units: Vec<Vec<f64>> = (0..k)
            .map(|col| (0..k).map(|c| f64::from(c == col)).collect())
            .collect();
        let at = |c: usize, x: f64| beam.deflection(&units[c], x);
        let bounds = beam.derivative_bounds();
        DeflectionGrid {
            beam: beam.clone(),
            basis: DMatrix::from_fn(g, k, |j, c| at(c, x[j]).w),
            basis_x: DMatrix::from_fn(k, g, |c, j| at(c, x[j]).w_x),
            basis_xx: DMatrix::from_fn(g, k, |j, c| at(c, x[j]).w_xx),
            mid: DVector::from_fn(k, |c, _| at(c, beam.length() / 2.0).w),
            bound0: bounds.iter().map(|b| b.w).collect(),
            bound1: bounds.iter().map(|b| b.w_x).collect(),
            bound3: bounds.iter().map(|b| b.w_xxx).collect(),
            bound2: bounds.iter().map(|b| b.w_xx).collect(),
            bound4: bounds.iter().map(|b| b.w_xxxx).collect(),
            x,
            step,
        }
    }

    /// w_mid (10.1) and w_max (10.2) of every sample, m. `coefficients(i,
    /// c)` writes the basis coefficients of sample `i` into `c`. The summit
    /// is carried from sample to sample by the certified [`Tracker`].
    pub(crate) fn fill(
        &self,
        coefficients: impl Fn(usize, &mut [f64]),
        w_mid: &mut [f64],
        w_max: &mut [f64],
    ) {
        let mut tracker = Tracker::new(self);
        let mut c = vec![0.0; self.basis.ncols()];
        for (i, (mid, max)) in w_mid.iter_mut().zip(w_max.iter_mut()).enumerate() {
            coefficients(i, &mut c);
            *mid = self.w_mid(&c);
            *max = tracker.w_max(&c);
        }
    }

    /// (10.1) W(L/2) for the basis coefficients `c`, m.
    pub(crate) fn w_mid(&self, c: &[f64]) -> f64 {
        dot(self.mid.as_slice(), c)
    }

    /// Scratch for [`DeflectionGrid::search`], sized for this grid.
    pub(crate) fn scratch(&self) -> OnGrid {
        let (g, k) = self.basis.shape();
        OnGrid {
            c: vec![0.0; k],
            w: vec![0.0; g],
            w_x: vec![0.0; g],
            w_xx: vec![0.0; g],
            humps: Vec::with_capacity(g),
        }
    }

    /// The full search (10.3)–(10.5) at the sample of coefficients `c`: the
    /// summit of largest |W|, with W tabulated on the grid into `on`.
    pub(crate) fn search(&self, c: &[f64], on: &mut OnGrid) -> Summit {
        on.c.copy_from_slice(c);
        // (10.3) W(x_j) = Σ_k c_k β_k(x_j) on the grid
        on.w.fill(0.0);
        for (beta, &c) in self.basis.column_iter().zip(&on.c) {
            for (w, b) in on.w.iter_mut().zip(beta.as_slice()) {
                *w += c * b;
            }
        }
        self.peak(on)
    }

    /// The summit of largest |W| over 0 ≤ x ≤ L at the sample tabulated in
    /// `on`.
    fn peak(&self, on: &mut OnGrid) -> Summit {
        let (w, c) = (&on.w[..], &on.c[..]);
        let g = w.len();
        // the grid-local maxima of |W| (W(0) = W(L) = 0, so every maximum is
        // inside), highest first
        let humps = &mut on.humps;
        humps.clear();
        for j in 1..g - 1 {
            let here = w[j].abs();
            if here > 0.0 && here >= w[j - 1].abs() && here >= w[j + 1].abs() {
                humps.push(j);
            }
        }
        humps.sort_by(|&a, &b| w[b].abs().total_cmp(&w[a].abs()));
        let Some(&highest) = humps.first() else {
            return Summit::default(); // W = 0 on the whole grid
        };
        let mut best = Summit {
            x: self.x[highest],
            w: w[highest],
        };
        // (10.4) near a peak W_x = 0, so |W| exceeds its value at the nearer
        // end of its cell (at most h/2 away) by at most (h/2)²/2 · max|W_xx|
        let rise = self.step * self.step / 8.0 * abs_dot(&self.bound2, c);
        let bound4 = abs_dot(&self.bound4, c);
        for &j in humps.iter() {
            if w[j].abs() + rise <= best.w.abs() {
                break; // this hump and every lower one cannot hold the maximum
            }
            // The summit is in a cell where the slope of |W| turns from
            // rising to falling. A flat top can hide a second summit in the
            // cells before or after the grid maximum, with the grid values
            // rising steadily towards the lower summit: look at two cells on
            // either side.
            let cells = j.saturating_sub(2)..(j + 2).min(g - 1);
            for i in cells.start..=cells.end {
                on.w_x[i] = dot(self.basis_x.column(i).as_slice(), c);
            }
            let sample = Sample {
                c,
                w,
                w_x: &on.w_x,
                bound4,
            };
            let sign = w[j].signum();
            for i in cells {
                if w[i].abs().max(w[i + 1].abs()) + rise <= best.w.abs() {
                    continue; // (10.4) this cell cannot hold the maximum
                }
                if let Some(peak) = self.summit_in_cell(&sample, i, sign) {
                    if peak.w.abs() > best.w.abs() {
                        best = peak;
                    }
                }
            }
        }
        best
    }

    /// The summit of `sign`·W in cell `i` of the current sample, if the slope
    /// turns there: between the cell's ends, or, on a top so flat that a
    /// summit and a dip share the cell, inside it, where the cubic matching W
    /// and W_x at the ends turns the other way at mid-cell than at its ends
    /// (the exact slope at mid-cell then brackets the summit in one half).
    fn summit_in_cell(&self, s: &Sample, i: usize, sign: f64) -> Option<Summit> {
        let at = |j: usize| End {
            x: self.x[j],
            w: s.w[j],
            w_x: s.w_x[j],
        };
        let (lo, hi) = (at(i), at(i + 1));
        let (a, b) = (sign * lo.w_x, sign * hi.w_x);
        if a > 0.0 && b < 0.0 {
            return Some(self.refine(s, lo, hi, sign));
        }
        // the cubic's slope at mid-cell: 3/2 of the secant's less 1/4 of each end's
        let secant = sign * (hi.w - lo.w) / self.step;
        let middle = 1.5 * secant - 0.25 * (a + b);
        if (a >= 0.0 && b >= 0.0 && middle < 0.0) || (a <= 0.0 && b <= 0.0 && middle > 0.0) {
            let x = 0.5 * (lo.x + hi.x);
            let Derivatives { w, w_x, .. } = self.beam.deflection(s.c, x);
            let mid = End { x, w, w_x };
            if a > 0.0 && sign * w_x < 0.0 {
                return Some(self.refine(s, lo, mid, sign));
            }
            if b < 0.0 && sign * w_x > 0.0 {
                return Some(self.refine(s, mid, hi, sign));
            }
        }
        None
    }

    /// (10.5) The peak of `sign`·W between `lo` and `hi`, whose slopes have
    /// opposite signs, by Newton on W_x = 0 kept inside a bracket that shrinks
    /// towards the peak (bisection where Newton would leave it or the
    /// curvature has the wrong sign). Starts at the summit of the cubic that
    /// matches W and W_x at both ends.
    fn refine(&self, s: &Sample, lo: End, hi: End, sign: f64) -> Summit {
        let (c, bound4) = (s.c, s.bound4);
        let mut x = lo.x + (hi.x - lo.x) * cubic_summit(lo, hi);
        let (mut lo, mut hi) = (lo.x, hi.x);
        let mut best = Summit::default();
        for _ in 0..MAX_STEPS {
            let Derivatives {
                w,
                w_x,
                w_xx,
                w_xxx,
                ..
            } = self.beam.deflection(c, x);
            if sign * w > sign * best.w {
                best = Summit { x, w };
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
                let model = w + d * (w_x + d * (0.5 * w_xx + d * w_xxx * (1.0 / 6.0)));
                let d2 = d * d;
                if bound4 * d2 * d2 * (1.0 / 24.0) <= TOLERANCE * model.abs() {
                    if sign * model > sign * best.w {
                        best = Summit {
                            x: newton,
                            w: model,
                        };
                    }
                    return best;
                }
                x = newton;
            } else {
                x = 0.5 * (lo + hi);
            }
            if hi - lo <= 4.0 * f64::EPSILON * self.beam.length() {
                break;
            }
        }
        best
    }
}

/// The end of a cell: x (m), W and W_x there.
#[derive(Debug, Clone, Copy)]
struct End {
    x: f64,
    w: f64,
    w_x: f64,
}

/// Where the slope of the cubic matching W and W_x at `lo` and `hi` (slopes
/// of opposite signs) is zero, as a fraction u of the way from `lo`. In u the
/// cubic's slope is `A u² + B u + C` with `C = m0`, `B = 6Δ − 4m0 − 2m1`,
/// `A = 3(m0 + m1) − 6Δ`, where Δ = W(hi) − W(lo) and m = (hi − lo) W_x;
/// C and A + B + C = m1 differ in sign, so exactly one root lies in (0, 1).
fn cubic_summit(lo: End, hi: End) -> f64 {
    let h = hi.x - lo.x;
    let (m0, m1, delta) = (h * lo.w_x, h * hi.w_x, hi.w - lo.w);
    let (a, b, c) = (
        3.0 * (m0 + m1) - 6.0 * delta,
        6.0 * delta - 4.0 * m0 - 2.0 * m1,
        m0,
    );
    // the roots q/a and c/q, with q free of cancellation
    let q = -0.5 * (b + b.signum() * (b * b - 4.0 * a * c).max(0.0).sqrt());
    let inside = |u: f64| (0.0..=1.0).contains(&u);
    [c / q, q / a]
        .into_iter()
        .find(|&u| inside(u))
        .unwrap_or(m0 / (m0 - m1))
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
    use crate::engine::beam::BeamModel;
    use crate::params::{Method, Params};

    /// The largest |W| on a dense grid refined by golden-section search.
    fn dense(beam: &BeamModel, c: &[f64]) -> f64 {
        let w = |x: f64| beam.deflection(c, x).w;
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
    fn w_max_of(grid: &DeflectionGrid<BeamModel>, cs: &[Vec<f64>]) -> Vec<f64> {
        let mut on = grid.scratch();
        cs.iter().map(|c| grid.search(c, &mut on).w).collect()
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
        let slope = |u: f64| beam.deflection(&c, u * beam.len).w_x;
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
