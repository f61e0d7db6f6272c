//! The certified w_max tracker (docs/model.md §10, (10.6)–(10.8)): the
//! summit of |W| is carried from sample to sample, and the full search
//! (10.3)–(10.5) runs only at a sample where the certificate cannot prove the
//! carried summit global.
//!
//! A full search at sample s leaves a [`Certificate`]: a run R of grid cells
//! around the summit (s its sign) made of a rising part (s·W_x ≥ μ), a
//! concave part C (s·W_xx ≤ −κ) and a falling part (s·W_x ≤ −μ), and a
//! bound U of |W| outside R (and of −s·W on R). At a later sample the
//! coefficients have moved by Δc_k, and W^(j) by at most
//! `Δj = Σ |Δc_k| max|β_k^(j)|` anywhere. While Δ1 < μ and Δ2 < κ, s·W
//! still rises, then is strictly concave, then falls on R, so its one
//! critical point in C (found by Newton from the carried summit) is the
//! largest s·W on R; and where that value exceeds U + Δ0, no other point of
//! the beam can reach it.
//!
//! [`Largest`] finds the largest |w_max| of a run without the per-sample
//! series (10.9): a sample whose bound `|w_max(r)| + Δ0` from the last
//! sample searched, r, stays at or below the best so far is skipped.

use super::{abs_dot, dot, DeflectionGrid, OnGrid, Summit, TOLERANCE};
use crate::engine::basis::{Basis, Derivatives};

/// Most Newton steps from the carried summit before the sample is searched
/// afresh (the summit moves little between samples: two or three suffice).
const MAX_NEWTON: usize = 8;

/// The share of a bound that rounding could take away, kept as a margin in
/// every comparison of the certificate.
const ROUNDING: f64 = 1e-12;

/// What a full search proves for the samples after it (docs/model.md (10.6)).
#[derive(Debug, Clone)]
struct Certificate {
    /// The basis coefficients c_k at the full search.
    c: Vec<f64>,
    /// The sign s of W at the summit.
    sign: f64,
    /// C = [lo, hi], m: the concave part of R, where s·W_xx ≤ −κ.
    lo: f64,
    /// See `lo`, m.
    hi: f64,
    /// κ > 0, 1/m (W per m²): how concave s·W is on C at least.
    kappa: f64,
    /// μ > 0 (W per m), or infinite for parts that are empty: how steeply
    /// s·W rises before C and falls after it at least, within R.
    mu: f64,
    /// U, m: an upper bound of |W| outside R and of −s·W on R.
    outside: f64,
}

/// The summit of |W| carried from sample to sample, with the certificate of
/// the last full search (docs/model.md (10.6)–(10.8)).
#[derive(Debug, Clone)]
pub(crate) struct Tracker<'g, B> {
    grid: &'g DeflectionGrid<B>,
    /// Scratch of the full search.
    on: OnGrid,
    /// The certificate of the last full search; `held` false: none.
    cert: Certificate,
    held: bool,
    /// The summit's abscissa at the sample before, m, and how far it moved
    /// from the one before that (0 after a full search), m.
    x: f64,
    moved: f64,
    /// How far it moved the sample before that, m (0 after a full search).
    moved_before: f64,
    /// Full searches run so far.
    pub(crate) searches: usize,
}

impl<'g, B: Basis + Clone> Tracker<'g, B> {
    /// A tracker on `grid` that holds no summit yet.
    pub(crate) fn new(grid: &'g DeflectionGrid<B>) -> Self {
        let k = grid.basis.ncols();
        Tracker {
            grid,
            on: grid.scratch(),
            cert: Certificate {
                c: vec![0.0; k],
                sign: 1.0,
                lo: 0.0,
                hi: 0.0,
                kappa: 0.0,
                mu: 0.0,
                outside: f64::INFINITY,
            },
            held: false,
            x: 0.0,
            moved: 0.0,
            moved_before: 0.0,
            searches: 0,
        }
    }

    /// w_max (10.2) of the sample of basis coefficients `c`, m: the carried
    /// summit where (10.7) proves it global, else the full search, which
    /// leaves a new certificate (10.6).
    pub(crate) fn w_max(&mut self, c: &[f64]) -> f64 {
        if let Some(s) = self.carried(c) {
            (self.moved_before, self.moved) = (self.moved, s.x - self.x);
            self.x = s.x;
            return s.w;
        }
        self.searches += 1;
        let s = self.grid.search(c, &mut self.on);
        self.held = self.certify(s);
        (self.x, self.moved, self.moved_before) = (s.x, 0.0, 0.0);
        s.w
    }

    /// (10.7) The summit near the carried one, if the certificate proves it
    /// the largest |W| of the sample `c`.
    fn carried(&self, c: &[f64]) -> Option<Summit> {
        if !self.held {
            return None;
        }
        let (g, cert) = (self.grid, &self.cert);
        let (mut d0, mut d1, mut d2) = (0.0, 0.0, 0.0);
        for (k, (now, then)) in c.iter().zip(&cert.c).enumerate() {
            let d = (now - then).abs();
            d0 += d * g.bound0[k];
            d1 += d * g.bound1[k];
            d2 += d * g.bound2[k];
        }
        if d2 >= cert.kappa * (1.0 - ROUNDING) || d1 >= cert.mu * (1.0 - ROUNDING) {
            return None; // s·W may no longer rise, turn and fall on R
        }
        let summit = self.newton(c)?;
        let proven =
            cert.sign * summit.w > 0.0 && summit.w.abs() * (1.0 - ROUNDING) > cert.outside + d0;
        proven.then_some(summit)
    }

    /// (10.7) Newton on W_x = 0 from the carried summit (moved on along the
    /// quadratic through its last three positions), kept inside C,
    /// where s·W is strictly concave: its one critical point there, accepted
    /// as in (10.5). None if a step would leave C or the steps run out.
    fn newton(&self, c: &[f64]) -> Option<Summit> {
        let (g, cert) = (self.grid, &self.cert);
        let bound4 = abs_dot(&g.bound4, c);
        // the summit's path continued by its last two steps (a quadratic in t)
        let ahead = 2.0 * self.moved - self.moved_before;
        let mut x = (self.x + ahead).clamp(cert.lo, cert.hi);
        for _ in 0..MAX_NEWTON {
            let Derivatives {
                w,
                w_x,
                w_xx,
                w_xxx,
                ..
            } = g.beam.deflection(c, x);
            let d = -w_x / w_xx;
            let next = x + d;
            if !(cert.lo..=cert.hi).contains(&next) {
                return None; // also for a step that is not a number
            }
            // W at the Newton point from its cubic Taylor model (10.5)
            let model = w + d * (w_x + d * (0.5 * w_xx + d * w_xxx * (1.0 / 6.0)));
            let d2 = d * d;
            if bound4 * d2 * d2 * (1.0 / 24.0) <= TOLERANCE * model.abs() {
                return Some(Summit { x: next, w: model });
            }
            x = next;
        }
        None
    }

    /// (10.6) The certificate of the full search that found `summit`, with
    /// W of that sample on the grid in `self.on`; false if no cell around
    /// the summit is provably concave (the next sample is searched afresh).
    fn certify(&mut self, summit: Summit) -> bool {
        let (g, on) = (self.grid, &mut self.on);
        if summit.w == 0.0 || !summit.w.is_finite() {
            return false;
        }
        let sign = summit.w.signum();
        let n = g.x.len();
        // W_x(x_j) and W_xx(x_j) = Σ_k c_k β_k''(x_j) on the grid
        for (j, w_x) in on.w_x.iter_mut().enumerate() {
            *w_x = dot(g.basis_x.column(j).as_slice(), &on.c);
        }
        on.w_xx.fill(0.0);
        for (beta, &ck) in g.basis_xx.column_iter().zip(&on.c) {
            for (w, b) in on.w_xx.iter_mut().zip(beta.as_slice()) {
                *w += ck * b;
            }
        }
        // a function leaves the chord between a cell's ends by at most h²/8
        // times the largest |second derivative| on the cell
        let h2 = g.step * g.step / 8.0;
        let rise0 = h2 * abs_dot(&g.bound2, &on.c);
        let rise1 = h2 * abs_dot(&g.bound3, &on.c);
        let rise2 = h2 * abs_dot(&g.bound4, &on.c);
        let (w, w_x, w_xx) = (&on.w, &on.w_x, &on.w_xx);
        // over cell j: the largest s·W_xx, the least s·W_x, the largest s·W_x
        let curvature = |j: usize| (sign * w_xx[j]).max(sign * w_xx[j + 1]) + rise2;
        let rising = |j: usize| (sign * w_x[j]).min(sign * w_x[j + 1]) - rise1;
        let falling = |j: usize| (sign * w_x[j]).max(sign * w_x[j + 1]) + rise1;
        let cell = ((summit.x / g.step) as usize).min(n - 2);
        let top = -curvature(cell);
        if top.is_nan() || top <= 0.0 {
            return false;
        }
        // C: the run of cells around the summit with s·W_xx ≤ −θ·top, then
        // the rising cells before it and the falling ones after it. Of a few
        // θ, the one that lets the coefficients move furthest (κ, μ and the
        // margin M − U against Σ|c_k| max|β_k^(j)|) is kept.
        let scale = |b: &[f64]| abs_dot(b, &on.c);
        let (scale0, scale1, scale2) = (scale(&g.bound0), scale(&g.bound1), scale(&g.bound2));
        let margin = summit.w.abs();
        let mut chosen: Option<(f64, usize, usize, f64, f64, f64)> = None;
        for theta in [0.0, 0.25, 0.5] {
            let concave = |j: usize| curvature(j) <= -theta * top && curvature(j) < 0.0;
            let (mut a, mut b) = (cell, cell);
            while a > 0 && concave(a - 1) {
                a -= 1;
            }
            while b + 2 < n && concave(b + 1) {
                b += 1;
            }
            let kappa = -(a..=b).map(curvature).fold(f64::NEG_INFINITY, f64::max);
            let (mut ra, mut rb, mut mu) = (a, b, f64::INFINITY);
            while ra > 0 && rising(ra - 1) > 0.0 {
                ra -= 1;
                mu = mu.min(rising(ra));
            }
            while rb + 2 < n && falling(rb + 1) < 0.0 {
                rb += 1;
                mu = mu.min(-falling(rb));
            }
            let outside = (0..n - 1)
                .map(|j| {
                    let (p, q) = (w[j], w[j + 1]);
                    let top = if (ra..=rb).contains(&j) {
                        (-sign * p).max(-sign * q)
                    } else {
                        p.abs().max(q.abs())
                    };
                    top + rise0
                })
                .fold(0.0, f64::max);
            let reach = (kappa / scale2)
                .min(mu / scale1)
                .min((margin - outside) / scale0);
            if chosen.is_none_or(|(r, ..)| reach > r) {
                chosen = Some((reach, a, b, kappa, mu, outside));
            }
        }
        let Some((_, a, b, kappa, mu, outside)) = chosen else {
            return false;
        };
        let cert = &mut self.cert;
        cert.c.copy_from_slice(&on.c);
        (cert.sign, cert.lo, cert.hi) = (sign, g.x[a], g.x[b + 1]);
        (cert.kappa, cert.mu, cert.outside) = (kappa, mu, outside);
        true
    }
}

/// The largest |w_max| over a run's samples, from per-sample bounds
/// (docs/model.md (10.9)): only a sample whose bound exceeds the best so far
/// is searched (by the [`Tracker`]).
#[derive(Debug, Clone)]
pub(crate) struct Largest<'g, B> {
    tracker: Tracker<'g, B>,
    /// The coefficients of the last sample searched, r.
    reference: Vec<f64>,
    /// |w_max(r)|, m; infinite before the first search.
    reach: f64,
    /// The best sample so far and its w_max (m, signed).
    best: Option<(usize, f64)>,
    /// Samples searched (by the tracker, carried or afresh).
    pub(crate) searched: usize,
}

impl<'g, B: Basis + Clone> Largest<'g, B> {
    /// Nothing offered yet, on `grid`.
    pub(crate) fn new(grid: &'g DeflectionGrid<B>) -> Self {
        Largest {
            reference: vec![0.0; grid.basis.ncols()],
            tracker: Tracker::new(grid),
            reach: f64::INFINITY,
            best: None,
            searched: 0,
        }
    }

    /// Offer sample `i` of basis coefficients `c`. (10.9): |W| anywhere is at
    /// most |w_max(r)| + Σ |c_k − c_k(r)| max|β_k|; a sample whose bound is
    /// not above the best so far cannot be the first of the largest.
    pub(crate) fn offer(&mut self, i: usize, c: &[f64]) {
        let best = self.best.map_or(-1.0, |(_, w)| w.abs());
        if self.reach.is_finite() {
            let moved = self.reference.iter().zip(c).zip(&self.tracker.grid.bound0);
            let d0: f64 = moved.map(|((r, c), b)| (c - r).abs() * b).sum();
            if (self.reach + d0) * (1.0 + ROUNDING) <= best {
                return;
            }
        }
        self.searched += 1;
        let w = self.tracker.w_max(c);
        self.reference.copy_from_slice(c);
        self.reach = w.abs();
        if w.abs() > best {
            self.best = Some((i, w));
        }
    }

    /// The first sample of the largest |w_max| and its w_max (m, signed);
    /// None before any sample.
    pub(crate) fn best(&self) -> Option<(usize, f64)> {
        self.best
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::basis::Basis;
    use crate::engine::solve::solved;
    use crate::engine::Solution;
    use crate::params::Params;
    use crate::presets;

    /// The basis coefficients of every sample of `sol`.
    fn coefficients(sol: &Solution, k: usize) -> Vec<Vec<f64>> {
        (0..sol.series.len())
            .map(|i| {
                let mut c = vec![0.0; k];
                if let Some(s) = sol.sample(i) {
                    s.write_into(&mut c);
                }
                c
            })
            .collect()
    }

    /// The tracker against the full search at every sample `cs`: the same
    /// summit to the search's own accuracy. Returns the full searches run.
    fn agree<B: Basis + Clone>(id: &str, grid: &DeflectionGrid<B>, cs: &[Vec<f64>]) -> usize {
        let mut on = grid.scratch();
        let mut tracker = Tracker::new(grid);
        for (i, c) in cs.iter().enumerate() {
            let full = grid.search(c, &mut on).w;
            let carried = tracker.w_max(c);
            assert!(
                (carried - full).abs() <= 1e-12 * full.abs(),
                "{id} sample {i}: tracker {carried:e}, full search {full:e}"
            );
        }
        tracker.searches
    }

    /// The tracker against the full search (10.3)–(10.5) at every sample of
    /// every paper case and shipped preset, on the chord model and the hub
    /// on the root slope: the same summit, and most samples carried.
    #[test]
    fn the_carried_summit_is_the_full_searchs_and_most_samples_are_carried() {
        use crate::engine::series::FlexModel;
        for id in presets::names() {
            for hub in ["chord", "root"] {
                let mut p: Params =
                    presets::load_embedded(id).unwrap_or_else(|e| panic!("{id}: {e}"));
                p.apply_assignment(&format!("flex.hub={hub}"))
                    .unwrap_or_else(|e| panic!("{id}: {e}"));
                let sol = solved(&p);
                let Some(basis) = sol.model.basis() else {
                    continue;
                };
                let (cs, n) = (coefficients(&sol, basis.basis_len()), sol.series.len());
                let searches = match &sol.model {
                    FlexModel::Chord(beam) => agree(id, &DeflectionGrid::new(beam), &cs),
                    FlexModel::Root(b) => agree(id, &DeflectionGrid::new(b), &cs),
                    FlexModel::Exact(plan) => agree(id, &DeflectionGrid::new(&plan.basis), &cs),
                    FlexModel::Off => continue,
                };
                eprintln!("{id} ({hub}): {searches} full searches in {n} samples");
                assert!(
                    searches * 4 <= n,
                    "{id} ({hub}): {searches} full searches in {n} samples"
                );
            }
        }
    }
}
