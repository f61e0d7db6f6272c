//! w_mid and the true w_max of the deflected beam at one sample (MODEL.md §10).
//!
//! W is evaluated on a grid fine enough to separate its humps (four points
//! per half-wave of the shortest wave W can hold: see [`grid_points`]), then
//! the best local maxima of |W| are refined by Newton on W_x = 0 inside their
//! bracketing grid cells, with a derivative-free search where Newton does not
//! settle. MODEL.md §10 suggests a grid of at least 201 points; this coarser
//! grid plus Newton finds the same maximum (tests check it against a
//! brute-force search on 20 001 points) at a fraction of the cost. From sample
//! to sample the maximum is followed (see [`Tracker`]).

use super::beam::{BeamModel, MAX_BASIS};
use super::trig::{short_sin_cos, small_sin_cos};

/// A point on the beam, x (m), with the sine and cosine of πx/L.
#[derive(Debug, Clone, Copy)]
struct Point {
    x: f64,
    trig: (f64, f64),
}

/// What a Newton search found: the peak value (m), where it is, and whether
/// it settled inside the cells it searched.
#[derive(Debug, Clone, Copy)]
struct Found {
    w: f64,
    at: Point,
    settled: bool,
    /// Found from the hint in one evaluation with room to spare: the next
    /// sample can start from the same point, which spares it the wait for
    /// this one's result.
    stay: bool,
    /// Where the peak is, when not at `at` (which is then where the next
    /// sample starts).
    x: Option<f64>,
}

/// What one grid scan found.
struct Scan {
    best: (usize, f64),
    second: (usize, f64),
    rival: f64,
    /// The grid points around the best one within 0.5 % of it, when they
    /// span more than a tenth of the beam: a top that flat can hold two
    /// summits between grid points (see `Grid::search_between`).
    flat: Option<(usize, usize)>,
}

/// A top is flat when the grid points within this fraction of it span more
/// than [`FLAT_SPAN`] of the beam (a sine hump's span at 0.5 % is 0.064 L).
const FLAT: f64 = 0.005;
const FLAT_SPAN: f64 = 0.1;

/// What the last grid scan found, carried from sample to sample so that
/// most samples need no scan (see [`Grid::mid_and_max`]).
#[derive(Debug, Clone)]
pub struct Tracker {
    /// The last maximum: x (m) and sin, cos of πx/L.
    hint: Option<Point>,
    valid: bool,
    grid_best: f64,
    rival: f64,
    coeffs: [f64; MAX_BASIS],
}

impl Default for Tracker {
    fn default() -> Self {
        Tracker {
            hint: None,
            valid: false,
            grid_best: 0.0,
            rival: 0.0,
            coeffs: [0.0; MAX_BASIS],
        }
    }
}

/// Basis values (and their first three x-derivatives) on the search grid,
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
    /// Rows of b_k'''(x_j).
    table_xxx: Vec<f64>,
    /// Column per basis shape: b_k(x_j) for every grid point j.
    columns: Vec<f64>,
    mid: Vec<f64>,
    /// sin and cos of πx_j/L at each grid point.
    trig: Vec<(f64, f64)>,
    /// An upper bound of max |b_k(x)| for each basis shape.
    bound: Vec<f64>,
    k: usize,
    modes: usize,
    /// 1 / grid step, 1/m.
    inv_step: f64,
    /// Beam length L (m), 1/L and π/L (1/m).
    len: f64,
    inv_len: f64,
    k1: f64,
    /// Per mode, sqrt(2/(ρL))·(nπ/L)^p for p = 0..=4.
    kpow: Vec<[f64; 5]>,
    /// The polynomial part of W and its derivatives in u = x/L, per unit θ2
    /// and per unit M_b (zero without the boundary shapes): 4 coefficients
    /// of W (from u¹), 4 of W_x, 3 of W_xx, 2 of W_xxx (from u⁰, each with
    /// its power of 1/L), and W_xxxx.
    poly_ta: [f64; POLY],
    poly_mb: [f64; POLY],
}

/// Coefficients of the polynomial part of W and its derivatives: 4 for W,
/// 4 for W_x, 3 for W_xx, 2 for W_xxx, 1 for W_xxxx.
const POLY: usize = 14;

/// Grid points used for `modes` modes: four per half-wave of the shortest
/// wave W can hold, at least 17. With assumed modes that is mode N. With the
/// shifting method W also holds the boundary shapes, quartic and cubic,
/// which the modes partly cancel: what is left can wiggle like modes up to
/// about N + 3 (seen in random tests: humps 2.5 grid points wide at N = 3
/// on a grid of 4N + 1, where the scan then missed the highest), so the
/// grid is that of N + 4 modes.
pub fn grid_points(modes: usize, shifting: bool) -> usize {
    let waves = if shifting { modes + 4 } else { modes };
    (4 * waves + 1).clamp(17, MAX_GRID)
}

/// Grid points for the most modes (32, shifting): steps from a grid point
/// stay within one cell, |πδ/L| <= π/16 < 0.4, the range of `small_sin_cos`.
const MAX_GRID: usize = 4 * 36 + 1;

/// Grid points for up to 8 modes.
const SMALL_GRID: usize = 4 * 12 + 1;

impl Grid {
    /// Tabulate the basis of `beam` on the grid.
    pub fn prepare(&mut self, beam: &BeamModel) {
        let m = grid_points(beam.modes, beam.basis_len() > beam.modes);
        let k = beam.basis_len();
        self.k = k;
        self.modes = beam.modes;
        self.inv_step = (m - 1) as f64 / beam.len;
        let (l, il) = (beam.len, 1.0 / beam.len);
        (self.len, self.inv_len, self.k1) = (l, il, std::f64::consts::PI / l);
        self.kpow.clear();
        for n in 1..=beam.modes {
            let k = n as f64 * self.k1;
            let a0 = beam.mode_amplitude();
            self.kpow
                .push([a0, a0 * k, a0 * k * k, a0 * k * k * k, a0 * k * k * k * k]);
        }
        // W's polynomial part Σ P_j u^j and its derivatives, for a unit
        // coefficient of a(x) = L(u − 2u³ + u⁴) and of
        // b(x) = −B(x)/ei2 = (L²/ei2)(u/3 − u²/2 + u³/6)
        let derivatives = |p: [f64; 4]| {
            let (il2, il3) = (il * il, il * il * il);
            [
                p[0],
                p[1],
                p[2],
                p[3],
                p[0] * il,
                2.0 * p[1] * il,
                3.0 * p[2] * il,
                4.0 * p[3] * il,
                2.0 * p[1] * il2,
                6.0 * p[2] * il2,
                12.0 * p[3] * il2,
                6.0 * p[2] * il3,
                24.0 * p[3] * il3,
                24.0 * p[3] * il3 * il,
            ]
        };
        let e = l * l / beam.ei;
        let shifting = k >= beam.modes + 2;
        (self.poly_ta, self.poly_mb) = if shifting {
            (
                derivatives([l, 0.0, -2.0 * l, l]),
                derivatives([e / 3.0, -0.5 * e, e / 6.0, 0.0]),
            )
        } else {
            ([0.0; POLY], [0.0; POLY])
        };
        for v in [
            &mut self.xs,
            &mut self.table,
            &mut self.table_x,
            &mut self.table_xx,
            &mut self.table_xxx,
            &mut self.mid,
            &mut self.columns,
            &mut self.bound,
        ] {
            v.clear();
        }
        self.trig.clear();
        // the basis and its derivatives at x: the modes from sin(nθ),
        // cos(nθ) by the Chebyshev recurrence, the boundary shapes as the
        // polynomials that `eval` uses
        let basis_at = |x: f64, rows: &mut [&mut Vec<f64>; 4]| {
            let (s1, c1) = (std::f64::consts::PI * x * il).sin_cos();
            let (mut sp, mut cp, mut sn, mut cn) = (0.0, 1.0, s1, c1);
            for kp in &self.kpow {
                for (row, v) in
                    rows.iter_mut()
                        .zip([kp[0] * sn, kp[1] * cn, -kp[2] * sn, -kp[3] * cn])
                {
                    row.push(v);
                }
                (sp, sn) = (sn, 2.0 * c1 * sn - sp);
                (cp, cn) = (cn, 2.0 * c1 * cn - cp);
            }
            if shifting {
                for p in [&self.poly_ta, &self.poly_mb] {
                    let d = poly_values(p, x * il);
                    for (row, v) in rows.iter_mut().zip(d) {
                        row.push(v);
                    }
                }
            }
            (s1, c1)
        };
        let mut rows = [
            std::mem::take(&mut self.table),
            std::mem::take(&mut self.table_x),
            std::mem::take(&mut self.table_xx),
            std::mem::take(&mut self.table_xxx),
        ];
        for j in 0..m {
            let x = l * j as f64 / (m - 1) as f64;
            self.xs.push(x);
            let [a, b, c, d] = &mut rows;
            let trig = basis_at(x, &mut [a, b, c, d]);
            self.trig.push(trig);
        }
        let mut mid = [Vec::new(), Vec::new(), Vec::new(), Vec::new()];
        {
            let [a, b, c, d] = &mut mid;
            basis_at(l / 2.0, &mut [a, b, c, d]);
        }
        let [mid_w, ..] = mid;
        self.mid = mid_w;
        [self.table, self.table_x, self.table_xx, self.table_xxx] = rows;
        // max |b_k|, exactly: sqrt(2/(ρL)) for the modes; a(u) = L(u − 2u³ + u⁴)
        // peaks at u = 1/2 with 5L/16; b(u) = (L²/ei2)·u(u − 1)(u − 2)/6 at
        // u = 1 − 1/√3 with L²/(9√3 ei2); a hair of margin for rounding
        self.bound.resize(beam.modes, beam.mode_amplitude());
        if k > beam.modes {
            let margin = 1.0 + 1e-12;
            self.bound.push(margin * 5.0 * l / 16.0);
            self.bound
                .push(margin * l * l / (9.0 * 3f64.sqrt() * beam.ei));
        }
        for b in 0..k {
            for j in 0..m {
                self.columns.push(self.table[j * k + b]);
            }
        }
    }

    /// `[W, W_x, W_xx, W_xxx, W_xxxx]` at `u = x/L` for basis coefficients
    /// `c`, given sin and cos of πx/L: the modes by the Chebyshev recurrence
    /// for sin(nθ), cos(nθ), the boundary shapes as polynomials in u.
    #[inline(always)]
    fn eval(&self, c: &[f64], u: f64, (s1, c1): (f64, f64)) -> [f64; 5] {
        let two_c1 = 2.0 * c1;
        let (mut sp, mut cp) = (0.0, 1.0);
        let (mut sn, mut cn) = (s1, c1);
        let (mut w, mut wx, mut wxx, mut wxxx, mut w4) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for (kp, &a) in self.kpow.iter().zip(c) {
            let (cs, cc) = (a * sn, a * cn);
            w += kp[0] * cs;
            wx += kp[1] * cc;
            wxx -= kp[2] * cs;
            wxxx -= kp[3] * cc;
            w4 += kp[4] * cs;
            let (sn2, cn2) = (two_c1 * sn - sp, two_c1 * cn - cp);
            sp = sn;
            cp = cn;
            sn = sn2;
            cn = cn2;
        }
        if let (true, Some(&ta), Some(&mb)) = (
            self.k >= self.modes + 2,
            c.get(self.modes),
            c.get(self.modes + 1),
        ) {
            let mut p = [0.0; POLY];
            for ((p, a), b) in p.iter_mut().zip(&self.poly_ta).zip(&self.poly_mb) {
                *p = a * ta + b * mb;
            }
            let d = poly_values(&p, u);
            w += d[0];
            wx += d[1];
            wxx += d[2];
            wxxx += d[3];
            w4 += d[4];
        }
        [w, wx, wxx, wxxx, w4]
    }

    /// W alone at `u = x/L`, given sin and cos of πx/L (see [`Grid::eval`]).
    #[inline(always)]
    fn eval_w(&self, c: &[f64], u: f64, (s1, c1): (f64, f64)) -> f64 {
        let two_c1 = 2.0 * c1;
        let (mut sp, mut sn) = (0.0, s1);
        let mut w = 0.0;
        for (kp, &a) in self.kpow.iter().zip(c) {
            w += kp[0] * a * sn;
            (sp, sn) = (sn, two_c1 * sn - sp);
        }
        if let (true, Some(&ta), Some(&mb)) = (
            self.k >= self.modes + 2,
            c.get(self.modes),
            c.get(self.modes + 1),
        ) {
            let (a, b) = (&self.poly_ta, &self.poly_mb);
            let p = |i: usize| a[i] * ta + b[i] * mb;
            w += u * (p(0) + u * (p(1) + u * (p(2) + u * p(3))));
        }
        w
    }

    /// w_mid, w_max and where w_max is, for every sample of `coeffs` (a row
    /// of `basis_len` coefficients per sample), into the three slices. A
    /// [`Tracker`] follows the maximum from sample to sample.
    pub fn fill(&self, coeffs: &[f64], w_mid: &mut [f64], w_max: &mut [f64], w_max_x: &mut [f64]) {
        let k = self.k.max(1);
        let rows = coeffs
            .chunks_exact(k)
            .zip(w_mid.iter_mut().zip(w_max.iter_mut().zip(w_max_x)));
        let mut tr = Tracker::default();
        for (c, (mid, (w, x))) in rows {
            (*mid, *w, *x) = self.followed(c, &mut tr);
        }
    }

    /// `(W(L/2), w_max, x of w_max)` for basis coefficients `c`: w_max is the
    /// signed value of largest magnitude over 0 <= x <= L. The grid scan is
    /// skipped while the tracker proves it would choose the same hump again.
    pub fn mid_and_max(&self, c: &[f64], tr: &mut Tracker) -> (f64, f64, f64) {
        self.followed(c, tr)
    }

    #[inline(always)]
    fn followed(&self, c: &[f64], tr: &mut Tracker) -> (f64, f64, f64) {
        let mid = dot(&self.mid, c);
        if let Some(f) = self.follow(c, tr) {
            if !f.stay {
                tr.hint = Some(f.at);
            }
            return (mid, f.w, f.x.unwrap_or(f.at.x));
        }
        let sc = self.scan(c);
        // the same hump as before: follow on from the last maximum
        if let Some(h) = tr.hint {
            let j = sc.best.0;
            let near = j >= 1 && j + 1 < self.xs.len() && {
                let (lo, hi) = (self.xs[j - 1], self.xs[j + 1]);
                lo <= h.x && h.x <= hi
            };
            if near && sc.flat.is_none() && sc.best.1 > 0.0 && sc.second.1 <= 0.9 * sc.best.1 {
                if let Some(f) = self.lean(c, h, j) {
                    tr.valid = true;
                    tr.grid_best = sc.best.1;
                    tr.rival = sc.rival;
                    tr.coeffs[..c.len()].copy_from_slice(c);
                    tr.hint = Some(f.at);
                    return (mid, f.w, f.x.unwrap_or(f.at.x));
                }
            }
        }
        let (f, sc) = self.scanned(c, tr.hint, sc);
        match sc {
            // a flat top is searched afresh at every sample
            Some(sc) if sc.second.1 <= 0.9 * sc.best.1 && sc.flat.is_none() => {
                tr.valid = true;
                tr.grid_best = sc.best.1;
                tr.rival = sc.rival;
                tr.coeffs[..c.len()].copy_from_slice(c);
            }
            _ => tr.valid = false,
        }
        tr.hint = f.map(|f| f.at);
        f.map_or((mid, 0.0, 0.0), |f| (mid, f.w, f.x.unwrap_or(f.at.x)))
    }

    /// The maximum by a grid scan and the refinement of the best hump (and
    /// of the second best, when within 90 % of it), with what the scan found
    /// (None when W is zero on the whole grid).
    fn scanned(&self, c: &[f64], hint: Option<Point>, sc: Scan) -> (Option<Found>, Option<Scan>) {
        if sc.best.1 == 0.0 {
            return (None, None);
        }
        let mut f = self.settled_newton(c, sc.best.0, hint);
        if sc.second.1 > 0.9 * sc.best.1 {
            let f2 = self.settled_newton(c, sc.second.0, hint);
            if f2.w.abs() > f.w.abs() {
                f = f2;
            }
        }
        if let Some((fl, fh)) = sc.flat {
            let m = self.xs.len();
            let (a, b) = (self.xs[fl.saturating_sub(1)], self.xs[(fh + 1).min(m - 1)]);
            let r = self.search_between(c, a, b);
            if r.w.abs() > f.w.abs() {
                f = r;
            }
        }
        (Some(f), Some(sc))
    }

    /// [`Grid::newton`] from the hint, and if that does not settle (the peak
    /// moved far since the last sample), again from the grid point.
    fn settled_newton(&self, c: &[f64], j: usize, hint: Option<Point>) -> Found {
        let f = self.newton(c, j, hint);
        if f.settled {
            return f;
        }
        let g = if hint.is_some() {
            self.newton(c, j, None)
        } else {
            f
        };
        if g.settled {
            return g;
        }
        // a top too flat (or too uneven) for Newton: search it directly
        let r = self.search(c, j);
        [f, g, r]
            .into_iter()
            .fold(r, |a, b| if b.w.abs() > a.w.abs() { b } else { a })
    }

    /// The maximum of |W| inside the cells around grid point j without
    /// derivatives: the best of 65 points, then golden-section search
    /// between its neighbours. For the rare tops where Newton does not
    /// settle (flat, or with a shoulder); it costs about 120 evaluations.
    fn search(&self, c: &[f64], j: usize) -> Found {
        self.search_between(c, self.xs[j - 1], self.xs[j + 1])
    }

    /// The maximum of |W| over [lo, hi] without derivatives: the best of
    /// 32 points per grid cell, then golden-section search between its
    /// neighbours. For tops where Newton does not settle, and for flat tops
    /// that may hold two summits.
    fn search_between(&self, c: &[f64], lo: f64, hi: f64) -> Found {
        let w_at = |x: f64| {
            let trig = super::trig::sin_cos(self.k1 * x);
            self.eval_w(c, x * self.inv_len, trig).abs()
        };
        let cells = ((hi - lo) * self.inv_step).ceil().max(1.0) as usize;
        let points = 32 * cells;
        let h = (hi - lo) / points as f64;
        let (mut best_x, mut best) = (lo, w_at(lo));
        for i in 1..=points {
            let x = lo + h * i as f64;
            let w = w_at(x);
            if w > best {
                (best_x, best) = (x, w);
            }
        }
        let (mut a, mut b) = ((best_x - h).max(lo), (best_x + h).min(hi));
        let g = 0.5 * (5f64.sqrt() - 1.0);
        let (mut x1, mut x2) = (b - g * (b - a), a + g * (b - a));
        let (mut f1, mut f2) = (w_at(x1), w_at(x2));
        for _ in 0..60 {
            if f1 > f2 {
                b = x2;
                (x2, f2) = (x1, f1);
                x1 = b - g * (b - a);
                f1 = w_at(x1);
            } else {
                a = x1;
                (x1, f1) = (x2, f2);
                x2 = a + g * (b - a);
                f2 = w_at(x2);
            }
        }
        let x = if f1 > f2 { x1 } else { x2 };
        let x = if best > f1.max(f2) { best_x } else { x };
        let trig = super::trig::sin_cos(self.k1 * x);
        Found {
            w: self.eval_w(c, x * self.inv_len, trig),
            at: Point { x, trig },
            settled: true,
            stay: false,
            x: None,
        }
    }

    /// The maximum found from the previous one, when a bound on how much W
    /// can have changed since the last scan shows that the scan would pick
    /// the same hump: every grid value outside the hump can have grown, and
    /// the hump's own shrunk, by at most Σ|Δc_k|·max|b_k|. Newton from the
    /// previous maximum must also settle inside the cells around it.
    #[inline(always)]
    fn follow(&self, c: &[f64], tr: &Tracker) -> Option<Found> {
        let hint = tr.hint.filter(|_| tr.valid)?;
        let k = c.len().min(self.bound.len()).min(MAX_BASIS);
        let (c_now, c_then, bound) = (&c[..k], &tr.coeffs[..k], &self.bound[..k]);
        let mut change = 0.0;
        for i in 0..k {
            change += (c_now[i] - c_then[i]).abs() * bound[i];
        }
        if tr.rival + change >= 0.9 * (tr.grid_best - change) {
            return None;
        }
        let m = self.xs.len();
        // the cells around the grid point nearest the hint (hint >= 0)
        let j = ((hint.x * self.inv_step + 0.5) as usize).clamp(1, m - 2);
        self.lean(c, hint, j)
    }

    /// Newton from `hint` inside the cells around grid point `j`, as in
    /// [`Grid::newton`] but without its fallbacks: a search that does not
    /// settle at once (a step out of the cells, a point that is no maximum
    /// of |W|, no convergence in three evaluations) gives None.
    #[inline(always)]
    fn lean(&self, c: &[f64], hint: Point, j: usize) -> Option<Found> {
        let (lo, hi) = (self.xs[j - 1], self.xs[j + 1]);
        let mut at = hint;
        let mut best = Found {
            w: 0.0,
            at,
            settled: false,
            stay: false,
            x: None,
        };
        for round in 0..3 {
            let [w, wx, wxx, wxxx, wxxxx] = self.eval(c, at.x * self.inv_len, at.trig);
            if w.abs() > best.w.abs() {
                (best.w, best.at) = (w, at);
            }
            // not at a maximum of |W|, or a step out of the cells: scan
            if w * wxx >= 0.0 {
                return None;
            }
            let step = wx / wxx;
            let next = at.x - step;
            if !(lo < next && next < hi) {
                return None;
            }
            let s2 = step * step;
            let left_out = (wxxxx.abs() * (1.0 / 24.0) * wxx.abs() + wxxx * wxxx * 0.125) * s2 * s2;
            let turn = -self.k1 * step;
            if left_out < 1e-11 * (w * wxx).abs() && step.abs() < 1e-3 * self.len {
                let peak = w - 0.5 * wx * step - wxxx * s2 * step * (1.0 / 6.0)
                    + wxxxx * s2 * s2 * (1.0 / 24.0);
                if peak.abs() > best.w.abs() {
                    best.w = peak;
                    best.at = Point {
                        x: next,
                        trig: rotate(at.trig, tiny_sin_cos(turn)),
                    };
                }
                best.settled = true;
                // a thousand times inside the tolerance: the peak can move
                // five times as far before this point is too far from it
                best.stay = round == 0 && left_out < 1e-14 * (w * wxx).abs();
                return Some(best);
            }
            if turn.abs() > 0.05 {
                return None;
            }
            at = Point {
                x: next,
                trig: rotate(at.trig, short_sin_cos(turn)),
            };
            if round == 0 {
                // W alone at the Newton point x1; W_x and W_xx there by
                // Taylor from here: r ≈ W_xxx·s²/2 − W_xxxx·s³/6 puts the
                // maximum e = r/W_xx(x1) further on, worth r·e/2
                let w1 = self.eval_w(c, at.x * self.inv_len, at.trig);
                let s2 = step * step;
                let last_r = wxxxx * s2 * step * (1.0 / 6.0);
                let r = 0.5 * wxxx * s2 - last_r;
                let e = r / (wxx - wxxx * step + 0.5 * wxxxx * s2);
                let peak = w1 - 0.5 * r * e;
                let left_out = (last_r * e).abs() + (wxxx * e * e * e).abs() * (1.0 / 6.0);
                let x_peak = at.x - e;
                if left_out < 1e-11 * w1.abs() && lo < x_peak && x_peak < hi {
                    best.settled = true;
                    if peak.abs() > best.w.abs() {
                        // the next sample starts from x1, whose sine and
                        // cosine are at hand; the peak is reported where it is
                        best.w = peak;
                        best.at = at;
                        best.x = Some(x_peak);
                    }
                    return Some(best);
                }
            }
        }
        None
    }

    /// |W| on the grid: the best and second-best interior local maxima, and
    /// the largest value outside the best one's hump.
    fn scan(&self, c: &[f64]) -> Scan {
        // a scratch row no longer than needed (it is zeroed on every scan)
        if self.xs.len() <= SMALL_GRID {
            self.scan_with::<SMALL_GRID>(c)
        } else {
            self.scan_with::<MAX_GRID>(c)
        }
    }

    fn scan_with<const CAP: usize>(&self, c: &[f64]) -> Scan {
        let m = self.xs.len().min(CAP);
        // |W| at every grid point, column by column (vectorises)
        let mut w = [0.0f64; CAP];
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
        let level = (1.0 - FLAT) * best.1;
        let (mut fl, mut fh) = (best.0, best.0);
        while fl > lo && w[fl - 1] >= level {
            fl -= 1;
        }
        while fh < hi && w[fh + 1] >= level {
            fh += 1;
        }
        let flat = (self.xs[fh] - self.xs[fl] > FLAT_SPAN * self.len).then_some((fl, fh));
        Scan {
            best,
            second,
            rival,
            flat,
        }
    }

    fn row_dot(&self, table: &[f64], c: &[f64], j: usize) -> f64 {
        dot(&table[j * self.k..(j + 1) * self.k], c)
    }

    /// Newton on W_x = 0 inside the cells around grid point j, saying
    /// whether it settled there. It starts from `hint` (the previous
    /// sample's maximum) if that lies in those cells, else from one Halley
    /// step on the tabulated derivatives. Exact evaluations follow until the
    /// peak's fourth-order Taylor value at the Newton point is certain to
    /// 1e-11 of the peak (usually after one or two); tests check 2e-8
    /// against a dense search.
    #[inline(always)]
    fn newton(&self, c: &[f64], j: usize, hint: Option<Point>) -> Found {
        let (lo, hi) = (self.xs[j - 1], self.xs[j + 1]);
        let grid_point = Point {
            x: self.xs[j],
            trig: self.trig[j],
        };
        // where the search does not settle, the grid point's own value
        // stands if it is larger than all that the search saw
        let unsettled = |best: Found| {
            let w0 = self.row_dot(&self.table, c, j);
            if w0.abs() >= best.w.abs() {
                Found {
                    w: w0,
                    at: grid_point,
                    settled: false,
                    stay: false,
                    x: None,
                }
            } else {
                best
            }
        };
        let mut best = Found {
            w: 0.0,
            at: grid_point,
            settled: false,
            stay: false,
            x: None,
        };
        let (len, k1, inv_len) = (self.len, self.k1, self.inv_len);
        // sin/cos of πx/L by angle addition from the grid point
        let from_grid = |x: f64| Point {
            x,
            trig: rotate(grid_point.trig, small_sin_cos(k1 * (x - grid_point.x))),
        };
        let hint = hint.filter(|h| (lo..=hi).contains(&h.x));
        let mut at = match hint {
            Some(h) => h,
            None => {
                let w0 = self.row_dot(&self.table, c, j);
                let wx0 = self.row_dot(&self.table_x, c, j);
                let wxx0 = self.row_dot(&self.table_xx, c, j);
                // |W| has a maximum where W W_xx < 0; elsewhere Newton climbs down
                if w0 * wxx0 >= 0.0 {
                    return unsettled(best);
                }
                let wxxx0 = self.row_dot(&self.table_xxx, c, j);
                // Halley: the root of W_x's quadratic Taylor polynomial
                let newton = wx0 / wxx0;
                let damped = wxx0 - 0.5 * wxxx0 * newton;
                let step = if damped * wxx0 > 0.0 {
                    wx0 / damped
                } else {
                    newton
                };
                from_grid((grid_point.x - step).clamp(lo, hi))
            }
        };
        for _ in 0..8 {
            let [w, wx, wxx, wxxx, wxxxx] = self.eval(c, at.x * inv_len, at.trig);
            if w.abs() > best.w.abs() {
                (best.w, best.at) = (w, at);
            }
            if w * wxx >= 0.0 {
                return unsettled(best);
            }
            let step = wx / wxx;
            let next = at.x - step;
            // W at the Newton point by Taylor to fourth order. What is left
            // out: the fifth-order term, and the Newton point's distance from
            // the true maximum, (W_xxx / 2W_xx)·step², which costs
            // W_xxx²·step⁴ / (8|W_xx|) of the peak; both are bounded together
            // by the left_out test below (multiplied through by |W_xx|).
            let s2 = step * step;
            let peak = w - 0.5 * wx * step - wxxx * s2 * step * (1.0 / 6.0)
                + wxxxx * s2 * s2 * (1.0 / 24.0);
            let left_out = (wxxxx.abs() * (1.0 / 24.0) * wxx.abs() + wxxx * wxxx * 0.125) * s2 * s2;
            if left_out < 1e-11 * (w * wxx).abs() && step.abs() < 1e-3 * len {
                let inside = lo < next && next < hi;
                if peak.abs() > best.w.abs() && inside {
                    best.w = peak;
                    // |π·step/L| < π·1e-3: a short series turns the angle
                    best.at = Point {
                        x: next,
                        trig: rotate(at.trig, tiny_sin_cos(-k1 * step)),
                    };
                }
                if !inside {
                    return unsettled(best);
                }
                best.settled = true;
                return best;
            }
            let next = next.clamp(lo, hi);
            // a step short enough for the series turns from here, else
            // from the grid point
            let turn = -k1 * step;
            at = if turn.abs() <= 0.05 && next == at.x - step {
                Point {
                    x: next,
                    trig: rotate(at.trig, short_sin_cos(turn)),
                }
            } else {
                from_grid(next)
            };
        }
        unsettled(best)
    }
}

/// `(sin(a + b), cos(a + b))` from `(sin a, cos a)` and `(sin b, cos b)`.
#[inline]
fn rotate((sa, ca): (f64, f64), (sb, cb): (f64, f64)) -> (f64, f64) {
    (sa * cb + ca * sb, ca * cb - sa * sb)
}

/// `(sin d, cos d)` for |d| <= 0.004 (errors below 1e-20): the series to
/// d⁵ and d⁶.
#[inline]
fn tiny_sin_cos(d: f64) -> (f64, f64) {
    // grouped for a short dependency chain
    let d2 = d * d;
    let d4 = d2 * d2;
    let s = d + (d2 * d) * (d2 * (1.0 / 120.0) - 1.0 / 6.0);
    let c = (1.0 - 0.5 * d2) + d4 * (1.0 / 24.0 - d2 * (1.0 / 720.0));
    (s, c)
}

/// `[P, P_x, P_xx, P_xxx, P_xxxx]` at u = x/L for polynomial coefficients
/// laid out as `Grid::poly_ta`.
#[inline(always)]
fn poly_values(p: &[f64; POLY], u: f64) -> [f64; 5] {
    [
        u * (p[0] + u * (p[1] + u * (p[2] + u * p[3]))),
        p[4] + u * (p[5] + u * (p[6] + u * p[7])),
        p[8] + u * (p[9] + u * p[10]),
        p[11] + u * p[12],
        p[13],
    ]
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::{Method, Params};

    #[test]
    fn the_boundary_shapes_bounds_are_their_maxima() {
        let arm = Params::default().arm;
        let beam = BeamModel::new(&arm, 3, Method::Shifting);
        let mut grid = Grid::default();
        grid.prepare(&beam);
        let dense = |f: &dyn Fn(f64) -> f64| {
            (0..=100_000)
                .map(|i| f(beam.len * f64::from(i) / 100_000.0).abs())
                .fold(0.0, f64::max)
        };
        for (bound, top) in [
            (grid.bound[3], dense(&|x| beam.shape_a(x))),
            (grid.bound[4], dense(&|x| beam.shape_b(x))),
        ] {
            assert!(
                bound >= top && bound <= top * (1.0 + 1e-9),
                "{bound} vs {top}"
            );
        }
        assert_eq!(grid.bound[0], beam.mode_amplitude());
    }

    #[test]
    fn short_series_turn_like_the_library() {
        for k in -100..=100 {
            let d = f64::from(k) * 4e-5;
            let (s, c) = tiny_sin_cos(d);
            assert!((s - d.sin()).abs() <= 2.3e-16 * d.abs() && (c - d.cos()).abs() <= 1.2e-16);
        }
    }
}
