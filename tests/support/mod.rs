//! Independent numerical tools for the physics tests (`flex_limits`,
//! `flex_lagrangian`, `w_max_dense`): nothing here calls into the engine
//! except through `presets` and `Params`, so the expected values the tests
//! build from them do not share code with what they check.
#![allow(dead_code)]

use flexarm::params::Params;
use flexarm::presets;
use std::f64::consts::PI;

/// An embedded preset with `key=value` overrides applied and validated.
pub fn preset(id: &str, overrides: &[&str]) -> Params {
    let mut p = presets::load_embedded(id).unwrap_or_else(|e| panic!("preset {id}: {e}"));
    for a in overrides {
        p.apply_assignment(a)
            .unwrap_or_else(|e| panic!("{id}: override {a}: {e}"));
    }
    p.check()
        .unwrap_or_else(|e| panic!("{id} {overrides:?}: {e}"));
    p
}

/// The solution of `p`, through the one check; a refusal or a failure
/// fails the test with its message.
pub fn solve(p: &Params) -> flexarm::engine::Solution {
    let checked = p.check().unwrap_or_else(|e| panic!("refused: {e}"));
    flexarm::engine::solve(&checked).unwrap_or_else(|e| panic!("failed: {e}"))
}

/// Gauss–Legendre rule of `n` points on [a, b]: (nodes, weights).
///
/// Nodes are the roots of the Legendre polynomial P_n, found by Newton's
/// method from the Chebyshev-like guess cos(π(k − 1/4)/(n + 1/2)); the
/// weights are 2 / ((1 − x²) P_n'(x)²). Exact for polynomials of degree
/// 2n − 1, which the tests rely on for the polynomial shapes of the
/// shifting method (degree ≤ 4 times sines, integrated to rounding with
/// n ≥ 24 on the beam's length).
pub fn gauss_legendre(n: usize, a: f64, b: f64) -> (Vec<f64>, Vec<f64>) {
    assert!(n >= 1);
    let mut xs = vec![0.0; n];
    let mut ws = vec![0.0; n];
    let (mid, half) = ((a + b) / 2.0, (b - a) / 2.0);
    for k in 0..n.div_ceil(2) {
        let mut x = (PI * (k as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 0.0;
        for _ in 0..100 {
            // P_n(x) and P_n'(x) by the three-term recurrence
            let (mut p0, mut p1) = (1.0, x);
            for j in 2..=n {
                let pj = ((2 * j - 1) as f64 * x * p1 - (j - 1) as f64 * p0) / j as f64;
                p0 = p1;
                p1 = pj;
            }
            // now p1 = P_n, p0 = P_{n-1}
            dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
            let dx = p1 / dp;
            x -= dx;
            if dx.abs() < 1e-16 {
                break;
            }
        }
        let w = 2.0 / ((1.0 - x * x) * dp * dp);
        xs[k] = mid - half * x;
        ws[k] = half * w;
        xs[n - 1 - k] = mid + half * x;
        ws[n - 1 - k] = half * w;
    }
    (xs, ws)
}

/// Composite Gauss–Legendre rule: `panels` equal panels of `n` points each.
pub fn composite_gl(panels: usize, n: usize, a: f64, b: f64) -> (Vec<f64>, Vec<f64>) {
    let (mut xs, mut ws) = (Vec::new(), Vec::new());
    let h = (b - a) / panels as f64;
    for k in 0..panels {
        let (x, w) = gauss_legendre(n, a + k as f64 * h, a + (k + 1) as f64 * h);
        xs.extend(x);
        ws.extend(w);
    }
    (xs, ws)
}

/// The boundary-shape part of the shifting method's W that is left over
/// beyond N modes: a(x) = L A(x) − x with the paper's
/// A(x) = (2x − 2x³/L² + x⁴/L³)/L (docs/model.md §7), minus its projection
/// on the first N mass-normalised pinned–pinned sines
/// phi_n = sqrt(2/(rho2 L)) sin(nπx/L). With rho2 uniform the projection
/// sum_n phi_n ∫ rho2 phi_n a dx = sum_n (2/L) sin(nπx/L) ∫ sin(nπx/L) a dx
/// does not depend on rho2. Returns a closure x -> a_res(x), the
/// coefficients being computed by Gauss–Legendre quadrature (exact here up
/// to rounding: 64 points on [0, L] for a quartic times sin(nπx/L), n ≤ 32).
pub fn a_residual(l: f64, modes: usize) -> impl Fn(f64) -> f64 {
    let a = move |x: f64| x - 2.0 * x.powi(3) / (l * l) + x.powi(4) / l.powi(3);
    let (xs, ws) = composite_gl(8, 16, 0.0, l);
    let coef: Vec<f64> = (1..=modes)
        .map(|n| {
            let k = n as f64 * PI / l;
            (2.0 / l)
                * xs.iter()
                    .zip(&ws)
                    .map(|(&x, &w)| w * (k * x).sin() * a(x))
                    .sum::<f64>()
        })
        .collect();
    move |x: f64| {
        let proj: f64 = coef
            .iter()
            .enumerate()
            .map(|(i, c)| c * ((i + 1) as f64 * PI * x / l).sin())
            .sum();
        a(x) - proj
    }
}

/// Largest |f| on [0, L] by a 4001-point scan refined by golden section on
/// the two cells around the best point (the residual shapes are smooth
/// polynomials-minus-sines with a few humps, far wider than a cell).
pub fn max_abs_on(f: impl Fn(f64) -> f64, l: f64) -> f64 {
    let n: usize = 4000;
    let (mut best, mut bi) = (0.0, 0usize);
    for i in 0..=n {
        let v = f(l * i as f64 / n as f64).abs();
        if v > best {
            best = v;
            bi = i;
        }
    }
    let lo = l * bi.saturating_sub(1) as f64 / n as f64;
    let hi = l * (bi + 1).min(n) as f64 / n as f64;
    let (_, v) = golden_max(|x| f(x).abs(), lo, hi, 1e-15 * l);
    v.max(best)
}

/// Golden-section search for the maximum of a unimodal `f` on [a, b]:
/// returns (x, f(x)) of the best point evaluated.
pub fn golden_max(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64, tol: f64) -> (f64, f64) {
    let r = (5f64.sqrt() - 1.0) / 2.0;
    let mut c = b - r * (b - a);
    let mut d = a + r * (b - a);
    let (mut fc, mut fd) = (f(c), f(d));
    let (mut bx, mut bf) = if fc >= fd { (c, fc) } else { (d, fd) };
    for _ in 0..200 {
        if (b - a).abs() <= tol {
            break;
        }
        if fc >= fd {
            b = d;
            d = c;
            fd = fc;
            c = b - r * (b - a);
            fc = f(c);
            if fc > bf {
                (bx, bf) = (c, fc);
            }
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + r * (b - a);
            fd = f(d);
            if fd > bf {
                (bx, bf) = (d, fd);
            }
        }
    }
    (bx, bf)
}

/// SplitMix64 (Steele, Lea & Flood 2014): a small, well-mixed, fixed-seed
/// generator, so the random runs are the same on every machine.
pub struct SplitMix64(pub u64);

impl SplitMix64 {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
    /// Uniform integer in lo..=hi.
    pub fn int(&mut self, lo: usize, hi: usize) -> usize {
        lo + (self.next_u64() % (hi - lo + 1) as u64) as usize
    }
    /// Log-uniform in [lo, hi).
    pub fn log_range(&mut self, lo: f64, hi: f64) -> f64 {
        (lo.ln() + (hi.ln() - lo.ln()) * self.unit()).exp()
    }
    /// One element of a slice.
    pub fn pick<'a, T>(&mut self, xs: &'a [T]) -> &'a T {
        &xs[self.int(0, xs.len() - 1)]
    }
}

/// The joint torques that the shifting method's floor W_f(x,t) = a_res(x)
/// theta2(t) adds (see [`a_residual`]), from the flexible terms of the
/// Lagrangian (docs/model.md §8) with W = a_res theta2, W_t = a_res theta2',
/// W_tt = a_res theta2'' (the floor turns rigidly with theta2):
///
/// ```text
/// dE1 = l1 ∫ rho2 [(W_tt − W theta2'²) cos D − (W theta2'' + 2 W_t theta2') sin D]
/// dE2 = ∫ rho2 [W² theta2'' + 2 W W_t theta2' + x W_tt
///               + l1 W (theta1'² cos D − theta1'' sin D) − g W s2]
/// ```
///
/// and, since the contact force does not depend on W, dtau2 = dE2,
/// dtau1 = dE1 + dE2. Returns (dtau1, dtau2) per sample.
pub fn floor_torques(
    p: &Params,
    s: &flexarm::engine::Series,
    modes: usize,
) -> (Vec<f64>, Vec<f64>) {
    let (l1, l2, rho2, g) = (p.arm.l1, p.arm.l2, p.arm.rho2, p.arm.gravity);
    let ares = a_residual(l2, modes);
    let (xs, ws) = composite_gl(8, 16, 0.0, l2);
    // moments of the residual shape: ∫ρa, ∫ρa², ∫ρxa
    let (mut m0, mut m2, mut mx) = (0.0, 0.0, 0.0);
    for (&x, &w) in xs.iter().zip(&ws) {
        let a = ares(x);
        m0 += w * rho2 * a;
        m2 += w * rho2 * a * a;
        mx += w * rho2 * x * a;
    }
    let n = s.t.len();
    let (mut d1, mut d2) = (vec![0.0; n], vec![0.0; n]);
    for i in 0..n {
        let (th1, th2) = (s.theta1[i], s.theta2[i]);
        let (v1, v2) = (s.dtheta1[i], s.dtheta2[i]);
        let (a1, a2) = (s.ddtheta1[i], s.ddtheta2[i]);
        let d = th2 - th1;
        let e1 = l1
            * ((m0 * a2 - m0 * th2 * v2 * v2) * d.cos()
                - (m0 * th2 * a2 + 2.0 * m0 * v2 * v2) * d.sin());
        let e2 = m2 * th2 * th2 * a2
            + 2.0 * m2 * th2 * v2 * v2
            + mx * a2
            + l1 * m0 * th2 * (v1 * v1 * d.cos() - a1 * d.sin())
            - g * m0 * th2 * th2.sin();
        d1[i] = e1 + e2;
        d2[i] = e2;
    }
    (d1, d2)
}
