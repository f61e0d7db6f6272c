//! The flexible link's modal model (MODEL.md §7): pinned–pinned modes, the
//! closed-form modal integrals, the exact oscillator recursion and the
//! deflection W(x) from modal coordinates.
//!
//! The deflection is always written `W(x) = Σ_k c_k b_k(x)` over a basis of
//! `N` mass-normalised modes, plus, for the shifting method, two boundary
//! shapes: `a(x) = L·A(x) − x` with coefficient θ2 and `b(x) = −B(x)/ei2` with
//! coefficient M_b. Every integral the torques need is then a closed-form
//! constant of the basis, so each sample costs O(N).

use crate::params::{Arm, Method};
use std::f64::consts::PI;

/// Most basis shapes: 32 modes plus the two boundary shapes.
pub const MAX_BASIS: usize = 34;

/// The beam's modes and the constants of its basis.
#[derive(Debug, Clone)]
pub struct BeamModel {
    /// Length L = l2, m.
    pub len: f64,
    /// Mass per length, kg/m.
    pub rho: f64,
    /// Bending stiffness, N·m².
    pub ei: f64,
    /// Number of modes N.
    pub modes: usize,
    /// Method (decides whether the two boundary shapes are in the basis).
    pub method: Method,
    /// ω_n, rad/s.
    pub omega: Vec<f64>,
    /// P_n = ∫ρφ_n.
    pub p: Vec<f64>,
    /// X_n = ∫ρφ_n x.
    pub x: Vec<f64>,
    /// H_n = ∫ρφ_n B.
    pub h: Vec<f64>,
    /// G_n = ∫ρφ_n A.
    pub g: Vec<f64>,
    /// Gs_n = ∫φ_n A''''.
    pub gs: Vec<f64>,
    /// φ_n'(0).
    pub dphi0: Vec<f64>,
    /// Mass moment of each basis shape, ∫ρ b_k dx (modes then a, b).
    pub mass: Vec<f64>,
    /// First moment of each basis shape, ∫ρ x b_k dx.
    pub moment: Vec<f64>,
    /// ∫ρ φ_n a (= L G_n − X_n) and ∫ρ φ_n b (= −H_n/ei): coupling of modes to
    /// the boundary shapes in the Gram matrix.
    pub couple_a: Vec<f64>,
    /// See `couple_a`.
    pub couple_b: Vec<f64>,
    /// ∫ρa², ∫ρab, ∫ρb².
    pub gram_ab: [f64; 3],
    /// π/L, 1/m.
    k1: f64,
    /// 1/L, 1/m.
    inv_len: f64,
    /// 1/ei2.
    inv_ei: f64,
    /// Mode normalisation sqrt(2/(ρL)).
    norm: f64,
}

impl BeamModel {
    /// Modes and constants of link 2 with `modes` modes.
    pub fn new(arm: &Arm, modes: usize, method: Method) -> Self {
        let (len, rho, ei) = (arm.l2, arm.rho2, arm.ei2);
        let mut m = BeamModel {
            len,
            rho,
            ei,
            modes,
            method,
            omega: Vec::with_capacity(modes),
            p: Vec::with_capacity(modes),
            x: Vec::with_capacity(modes),
            h: Vec::with_capacity(modes),
            g: Vec::with_capacity(modes),
            gs: Vec::with_capacity(modes),
            dphi0: Vec::with_capacity(modes),
            mass: Vec::new(),
            moment: Vec::new(),
            couple_a: Vec::with_capacity(modes),
            couple_b: Vec::with_capacity(modes),
            gram_ab: [0.0; 3],
            k1: PI / len,
            inv_len: 1.0 / len,
            inv_ei: 1.0 / ei,
            norm: (2.0 / (rho * len)).sqrt(),
        };
        let root = (2.0 * rho).sqrt();
        let (l15, l25, l35) = (len.powf(1.5), len.powf(2.5), len.powf(3.5));
        let (root_rl, sqrt_er) = ((2.0 * rho * len).sqrt(), (ei / rho).sqrt());
        for n in 1..=modes {
            let k = n as f64 * PI;
            let sign = if n % 2 == 0 { 1.0 } else { -1.0 }; // (-1)^n
            m.omega.push((k / len).powi(2) * sqrt_er);
            m.p.push(root_rl * (1.0 - sign) / k);
            m.x.push(-sign * root * l15 / k);
            m.h.push(-root * l25 / k.powi(3));
            m.g.push(root_rl * (24.0 - sign * (k.powi(4) + 24.0)) / k.powi(5));
            m.gs.push(24.0 * 2f64.sqrt() * (1.0 - sign) / (k * rho.sqrt() * l35));
            m.dphi0.push(m.norm * k / len);
        }
        for n in 0..modes {
            m.couple_a.push(len * m.g[n] - m.x[n]);
            m.couple_b.push(-m.h[n] / ei);
        }
        m.mass = m.p.clone();
        m.moment = m.x.clone();
        if method == Method::Shifting {
            // With x = L u, a = L(u − 2u³ + u⁴) and b = (L²/ei2)(u/3 − u²/2 + u³/6)
            // the integrals are those of polynomials in u over [0, 1]
            // (checked against a Gauss rule in the tests below).
            let (l2, e) = (len * len, 1.0 / ei);
            m.mass.push(rho * l2 / 5.0);
            m.mass.push(rho * l2 * len * e / 24.0);
            m.moment.push(rho * l2 * len / 10.0);
            m.moment.push(rho * l2 * l2 * e * 7.0 / 360.0);
            m.gram_ab = [
                rho * l2 * len * 31.0 / 630.0,
                rho * l2 * l2 * e * 17.0 / 1680.0,
                rho * l2 * l2 * len * e * e * 2.0 / 945.0,
            ];
        }
        m
    }

    /// Number of basis shapes: N, or N + 2 for the shifting method.
    pub fn basis_len(&self) -> usize {
        match self.method {
            Method::Shifting => self.modes + 2,
            Method::AssumedModes => self.modes,
        }
    }

    /// The amplitude of every mode shape, `sqrt(2/(ρL))`: max |φ_n|.
    pub fn mode_amplitude(&self) -> f64 {
        self.norm
    }

    /// Mode shape φ_n(x), n from 1, mass-normalised: `sqrt(2/(ρL)) sin(nπx/L)`.
    pub fn phi(&self, n: usize, x: f64) -> f64 {
        (2.0 / (self.rho * self.len)).sqrt() * (n as f64 * PI * x / self.len).sin()
    }

    /// Boundary shape `a(x) = L·A(x) − x`, m/rad per rad of θ2.
    pub fn shape_a(&self, x: f64) -> f64 {
        let l = self.len;
        x - 2.0 * x.powi(3) / (l * l) + x.powi(4) / l.powi(3)
    }

    /// Boundary shape `b(x) = −B(x)/ei2`, m per N·m of root moment.
    pub fn shape_b(&self, x: f64) -> f64 {
        -self.paper_b(x) / self.ei
    }

    /// The paper's `B(x) = −Lx/3 + x²/2 − x³/(6L)`, m².
    pub fn paper_b(&self, x: f64) -> f64 {
        let l = self.len;
        -l * x / 3.0 + x * x / 2.0 - x.powi(3) / (6.0 * l)
    }

    /// `W(x)`, `W_x(x)` and `W_xx(x)` for basis coefficients `c`.
    pub fn deflection(&self, c: &[f64], x: f64) -> (f64, f64, f64) {
        let d = self.deflection_with(c, x, (PI * x / self.len).sin_cos());
        (d[0], d[1], d[2])
    }

    /// `[W, W_x, W_xx, W_xxx, W_xxxx]` at `x`, given `(sin, cos)` of `πx/L`.
    /// No division or library call: this runs once or twice per sample.
    pub fn deflection_with(&self, c: &[f64], x: f64, (s1, c1): (f64, f64)) -> [f64; 5] {
        let k1 = self.k1;
        let two_c1 = 2.0 * c1;
        // sin(nθ), cos(nθ) by the Chebyshev recurrence
        let (mut sp, mut cp) = (0.0, 1.0);
        let (mut sn, mut cn) = (s1, c1);
        let (mut w, mut wx, mut wxx, mut wxxx, mut w4) = (0.0, 0.0, 0.0, 0.0, 0.0);
        let mut k = k1;
        let modes = self.modes.min(c.len());
        for &ci in &c[..modes] {
            let ck = ci * k;
            let ckk = ck * k;
            let ck3 = ckk * k;
            w += ci * sn;
            wx += ck * cn;
            wxx -= ckk * sn;
            wxxx -= ck3 * cn;
            w4 += ck3 * k * sn;
            let (sn2, cn2) = (two_c1 * sn - sp, two_c1 * cn - cp);
            sp = sn;
            cp = cn;
            sn = sn2;
            cn = cn2;
            k += k1;
        }
        let nm = self.norm;
        let mut d = [w * nm, wx * nm, wxx * nm, wxxx * nm, w4 * nm];
        if self.method == Method::Shifting && c.len() >= self.modes + 2 {
            let (ta, mb) = (c[self.modes], c[self.modes + 1]);
            // u = x/L: a = L(u − 2u³ + u⁴), B = L²(−u/3 + u²/2 − u³/6)
            let (u, l, il) = (x * self.inv_len, self.len, self.inv_len);
            let (u2, u3) = (u * u, u * u * u);
            let e = self.inv_ei;
            const THIRD: f64 = 1.0 / 3.0;
            const SIXTH: f64 = 1.0 / 6.0;
            let a = [
                l * (u - 2.0 * u3 + u3 * u),
                1.0 - 6.0 * u2 + 4.0 * u3,
                (-12.0 * u + 12.0 * u2) * il,
                (-12.0 + 24.0 * u) * il * il,
                24.0 * il * il * il,
            ];
            let b = [
                -e * l * l * (-THIRD * u + 0.5 * u2 - SIXTH * u3),
                -e * l * (-THIRD + u - 0.5 * u2),
                -e * (1.0 - u),
                e * il,
                0.0,
            ];
            for j in 0..5 {
                d[j] += ta * a[j] + mb * b[j];
            }
        }
        d
    }
}

/// The exact discrete map of a damped oscillator `x'' + 2ζω x' + ω² x = F(t)`
/// over one step `h` when F is linear between samples (Nigam & Jennings 1969):
/// unconditionally stable, exact for the interpolated forcing, for any ζ >= 0.
#[derive(Debug, Clone, Copy)]
pub struct Oscillator {
    /// Natural frequency ω, rad/s.
    pub omega: f64,
    /// Damping ratio ζ.
    pub zeta: f64,
    f11: f64,
    f12: f64,
    f21: f64,
    f22: f64,
    /// The step as one linear map of (x, v, f0, f1): the forcing columns.
    gx0: f64,
    gx1: f64,
    gv0: f64,
    gv1: f64,
}

impl Oscillator {
    /// The map for frequency `omega` (rad/s, > 0), damping ratio `zeta` and
    /// step `h` (s).
    pub fn new(omega: f64, zeta: f64, h: f64) -> Self {
        let sigma = zeta * omega;
        let beta2 = omega * omega * (1.0 - zeta * zeta);
        // e^{-σh}·C and e^{-σh}·S with C = cos βh, S = sin(βh)/β (their
        // hyperbolic forms when overdamped), written so nothing overflows.
        let (ec, es) = if (beta2 * h * h).abs() < 1e-10 {
            let e = (-sigma * h).exp();
            let z = beta2 * h * h;
            (e * (1.0 - z / 2.0), e * h * (1.0 - z / 6.0))
        } else if beta2 > 0.0 {
            let beta = beta2.sqrt();
            let e = (-sigma * h).exp();
            let (s, c) = (beta * h).sin_cos();
            (e * c, e * s / beta)
        } else {
            let r = (-beta2).sqrt();
            let lam1 = -omega / (zeta + (zeta * zeta - 1.0).sqrt()); // -σ + r, without cancellation
            let lam2 = -sigma - r;
            let (e1, e2) = ((lam1 * h).exp(), (lam2 * h).exp());
            ((e1 + e2) / 2.0, (e1 - e2) / (2.0 * r))
        };
        let (f11, f12, f21, f22) = (ec + sigma * es, es, -omega * omega * es, ec - sigma * es);
        let inv_w2 = 1.0 / (omega * omega);
        let ramp = 2.0 * zeta / omega.powi(3);
        // the particular solution for forcing f0 + (f1 − f0)·t/h is
        // xp(t) = xp0 + vp·t with xp0 = f0/ω² − ramp·(f1 − f0)/h and
        // vp = (f1 − f0)/(ω²h); the step maps (x − xp0, v − vp) by F and adds
        // xp(h), vp: written out, a linear map of (x, v, f0, f1)
        let (a0, a1) = (inv_w2 + ramp / h, -ramp / h); // xp0 per f0, f1
        let (b0, b1) = (-inv_w2 / h, inv_w2 / h); // vp per f0, f1
        Oscillator {
            omega,
            zeta,
            f11,
            f12,
            f21,
            f22,
            gx0: (1.0 - f11) * a0 + (h - f12) * b0,
            gx1: (1.0 - f11) * a1 + (h - f12) * b1,
            gv0: -f21 * a0 + (1.0 - f22) * b0,
            gv1: -f21 * a1 + (1.0 - f22) * b1,
        }
    }

    /// The step's coefficients `[f11, f12, f21, f22, gx0, gx1, gv0, gv1]`:
    /// `x' = f11 x + f12 v + gx0 f0 + gx1 f1`, `v' = f21 x + f22 v + gv0 f0 + gv1 f1`.
    pub fn map(&self) -> [f64; 8] {
        [
            self.f11, self.f12, self.f21, self.f22, self.gx0, self.gx1, self.gv0, self.gv1,
        ]
    }

    /// Advance `(x, v)` one step under forcing going linearly from `f0` to `f1`.
    #[inline]
    pub fn step(&self, x: f64, v: f64, f0: f64, f1: f64) -> (f64, f64) {
        (
            self.f11 * x + self.f12 * v + (self.gx0 * f0 + self.gx1 * f1),
            self.f21 * x + self.f22 * v + (self.gv0 * f0 + self.gv1 * f1),
        )
    }

    /// Run from `(x0, v0)` under the sampled forcing `f`; fill `x` and `v`
    /// (same length as `f`).
    pub fn run(&self, x0: f64, v0: f64, f: &[f64], x: &mut [f64], v: &mut [f64]) {
        let (mut xi, mut vi) = (x0, v0);
        if let (Some(x_first), Some(v_first)) = (x.first_mut(), v.first_mut()) {
            *x_first = xi;
            *v_first = vi;
        }
        for i in 1..f.len().min(x.len()).min(v.len()) {
            (xi, vi) = self.step(xi, vi, f[i - 1], f[i]);
            x[i] = xi;
            v[i] = vi;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::quadrature::integrate;
    use crate::params::Params;

    #[test]
    fn closed_forms_match_quadrature() {
        let arm = Params::default().arm;
        let m = BeamModel::new(&arm, 6, Method::Shifting);
        let (l, rho) = (m.len, m.rho);
        let a = |x: f64| (2.0 * x - 2.0 * x.powi(3) / (l * l) + x.powi(4) / l.powi(3)) / l;
        for n in 1..=6 {
            let q = |f: &dyn Fn(f64) -> f64| integrate(80, 0.0, l, f);
            let i = n - 1;
            assert!((q(&|x| rho * m.phi(n, x)) - m.p[i]).abs() < 1e-12);
            assert!((q(&|x| rho * m.phi(n, x) * x) - m.x[i]).abs() < 1e-12);
            assert!((q(&|x| rho * m.phi(n, x) * m.paper_b(x)) - m.h[i]).abs() < 1e-12);
            assert!((q(&|x| rho * m.phi(n, x) * a(x)) - m.g[i]).abs() < 1e-12);
            let gs = q(&|x| m.phi(n, x) * 24.0 / l.powi(4));
            assert!((gs - m.gs[i]).abs() < 1e-9 * gs.abs().max(1.0));
            // the identities of MODEL.md §7
            let w2 = m.omega[i].powi(2);
            assert!((w2 * (l * m.g[i] - m.x[i]) - m.ei * l * m.gs[i]).abs() < 1e-9);
            assert!((w2 * m.h[i] / m.ei + m.dphi0[i]).abs() < 1e-9);
            assert!(
                (m.x[i] * m.dphi0[i] - 2.0 * if n % 2 == 1 { 1.0 } else { -1.0 }).abs() < 1e-12
            );
        }
    }

    #[test]
    fn boundary_shape_integrals_match_quadrature() {
        let arm = Params::default().arm;
        let m = BeamModel::new(&arm, 4, Method::Shifting);
        let (l, rho, n) = (m.len, m.rho, m.modes);
        let q = |f: &dyn Fn(f64) -> f64| integrate(12, 0.0, l, f);
        let (a, b) = (|x: f64| m.shape_a(x), |x: f64| m.shape_b(x));
        let close = |got: f64, want: f64| (got - want).abs() <= 1e-12 * want.abs();
        assert!(close(m.mass[n], q(&|x| rho * a(x))));
        assert!(close(m.mass[n + 1], q(&|x| rho * b(x))));
        assert!(close(m.moment[n], q(&|x| rho * x * a(x))));
        assert!(close(m.moment[n + 1], q(&|x| rho * x * b(x))));
        assert!(close(m.gram_ab[0], q(&|x| rho * a(x) * a(x))));
        assert!(close(m.gram_ab[1], q(&|x| rho * a(x) * b(x))));
        assert!(close(m.gram_ab[2], q(&|x| rho * b(x) * b(x))));
    }

    #[test]
    fn oscillator_constant_force_settles_and_free_decay_is_exact() {
        for &zeta in &[0.0, 0.02, 0.7, 1.0, 1.0 + 1e-9, 3.0] {
            let (w, h) = (10.0, 0.01);
            let o = Oscillator::new(w, zeta, h);
            // static start under constant force stays put
            let (x, v) = o.step(0.5 / (w * w), 0.0, 0.5, 0.5);
            assert!(
                (x - 0.5 / (w * w)).abs() < 1e-15 && v.abs() < 1e-14,
                "zeta {zeta}"
            );
        }
        // undamped free vibration: x = cos(wt)
        let o = Oscillator::new(3.0, 0.0, 0.1);
        let (mut x, mut v) = (1.0, 0.0);
        for _ in 0..100 {
            (x, v) = o.step(x, v, 0.0, 0.0);
        }
        assert!((x - 30f64.cos()).abs() < 1e-12 && (v + 3.0 * 30f64.sin()).abs() < 1e-11);
    }
}
