//! The flexible link's modal model (docs/model.md §7): pinned–pinned modes,
//! their closed-form integrals, the shifting method's boundary shapes, and the
//! deflection W(x) rebuilt from the elastic coordinates.
//!
//! Both methods describe W on one basis with coefficient vector `c`:
//! - assumed modes: `W = Σ φ_n e_n`, basis φ_1…φ_N, `c = e`;
//! - shifting: `W = Σ φ_n e_n + ã(x) θ̃2 + b̃(x) M_b`, basis φ_1…φ_N, ã,
//!   b̃, `c = (e, θ̃2, M_b)` (7.10), where ã and b̃ are the boundary shapes a and b
//!   made ρ-orthogonal to the N modes (the quasi-static response of the modes
//!   above N). This is the spec's `W = Σ φ_n q_n + a θ̃2 + b M_b` with
//!   `q_n = e_n − c_n` rewritten: the oscillators run on e_n, so nothing of
//!   size EI cancels in time, and the Gram matrix is block-diagonal. (W(x)
//!   itself is still summed as Σ φ_n q_n + a θ̃2 + b M_b, whose terms cancel
//!   to the small ã θ̃2 for a stiff link: its rounding is about 1e-16 L θ̃2.)
//!
//! Every integral the torques need (§8) is then a closed-form constant of the
//! basis: its mass vector `∫ρβ`, moment vector `∫ρxβ` and Gram matrix
//! `∫ρββᵀ`, which is the identity on the modes and a 2×2 block on ã, b̃.

use super::basis::Derivatives;
use crate::params::{Arm, Method, MAX_MODES};
use nalgebra::{Matrix2, Vector2};
use std::f64::consts::PI;

/// One pinned–pinned mode `φ_n(x) = sqrt(2/(ρ2 L)) sin(nπx/L)` and its
/// constants (docs/model.md (7.2), (7.4)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mode {
    /// Mode number n, from 1.
    pub n: usize,
    /// Wave number nπ/L, 1/m.
    pub k: f64,
    /// Natural frequency ω_n = (nπ/L)² sqrt(ei2/ρ2), rad/s.
    pub omega: f64,
    /// `P_n = ∫ρ2 φ_n dx`, kg^½.
    pub p: f64,
    /// `X_n = ∫ρ2 φ_n x dx`, kg^½·m.
    pub x: f64,
    /// `φ_n'(0)`, 1/(kg^½·m).
    pub dphi0: f64,
    /// `a_n = ∫ρ2 φ_n a dx = L G_n − X_n`: the share of the boundary shape a
    /// in this mode.
    pub a_n: f64,
    /// `b_n = ∫ρ2 φ_n b dx = −H_n/ei2`: the share of the boundary shape b.
    pub b_n: f64,
}

/// The shifting method's two boundary shapes made ρ-orthogonal to the modes,
/// `ã = a − Σ a_n φ_n` and `b̃ = b − Σ b_n φ_n` (docs/model.md (7.10)), with
/// their integrals. Component 0 is ã (per rad of θ̃2), component 1 is b̃ (per
/// N·m of M_b).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Residual {
    /// `(∫ρ2 ã, ∫ρ2 b̃)`.
    pub mass: Vector2<f64>,
    /// `(∫ρ2 x ã, ∫ρ2 x b̃)`.
    pub moment: Vector2<f64>,
    /// Gram block `∫ρ2 [ã b̃]ᵀ[ã b̃] dx`.
    pub gram: Matrix2<f64>,
}

/// The beam's modes and basis (docs/model.md §7).
#[derive(Debug, Clone, PartialEq)]
pub struct BeamModel {
    /// Length L = l2, m.
    pub len: f64,
    /// Mass per length ρ2, kg/m.
    pub rho: f64,
    /// Bending stiffness ei2, N·m².
    pub ei: f64,
    /// The N modes.
    pub modes: Vec<Mode>,
    /// The boundary shapes of the shifting method (None for assumed modes).
    pub residual: Option<Residual>,
    /// Mode amplitude sqrt(2/(ρ2 L)), 1/kg^½.
    amplitude: f64,
    /// 1/L and 1/ei2, for the boundary shapes' polynomials.
    inv_len: f64,
    inv_ei: f64,
}

impl BeamModel {
    /// The beam of link 2 with `modes` modes, expanded by `method`.
    ///
    /// # Panics
    ///
    /// If `modes` exceeds [`MAX_MODES`] (`flex.modes`' range), for which the
    /// engine's buffers are sized.
    pub fn new(arm: &Arm, modes: usize, method: Method) -> Self {
        assert!(
            modes <= MAX_MODES,
            "{modes} modes: at most {MAX_MODES} (flex.modes)"
        );
        let (len, rho, ei) = (arm.l2, arm.rho2, arm.ei2);
        let modes: Vec<Mode> = (1..=modes).map(|n| mode(n, len, rho, ei)).collect();
        let residual = (method == Method::Shifting).then(|| {
            let full = boundary_shape_integrals(len, rho, ei);
            // ã = a − Σ a_n φ_n: subtract what the modes carry (φ_n orthonormal)
            let mut r = full;
            for m in &modes {
                let share = Vector2::new(m.a_n, m.b_n);
                r.mass -= share * m.p;
                r.moment -= share * m.x;
                r.gram -= share * share.transpose();
            }
            r
        });
        BeamModel {
            len,
            rho,
            ei,
            modes,
            residual,
            amplitude: (2.0 / (rho * len)).sqrt(),
            inv_len: 1.0 / len,
            inv_ei: 1.0 / ei,
        }
    }

    /// Number of basis shapes: N, or N + 2 with the boundary shapes.
    pub fn basis_len(&self) -> usize {
        self.modes.len() + if self.residual.is_some() { 2 } else { 0 }
    }

    /// Amplitude of every mode shape, `sqrt(2/(ρ2 L))` = max |φ_n|.
    pub fn mode_amplitude(&self) -> f64 {
        self.amplitude
    }

    /// The boundary shape `a(x) = L A(x) − x` (m per rad) and its first four
    /// x-derivatives (docs/model.md (7.8)).
    pub(crate) fn shape_a(&self, x: f64) -> Derivatives {
        let (l, il) = (self.len, self.inv_len);
        let u = x * il;
        let (u2, u3) = (u * u, u * u * u);
        Derivatives {
            w: l * (u - 2.0 * u3 + u3 * u),
            w_x: 1.0 - 6.0 * u2 + 4.0 * u3,
            w_xx: (-12.0 * u + 12.0 * u2) * il,
            w_xxx: (-12.0 + 24.0 * u) * il * il,
            w_xxxx: 24.0 * il * il * il,
        }
    }

    /// The boundary shape `b(x) = −B(x)/ei2` (m per N·m of root moment) and
    /// its first four x-derivatives, `B = −Lx/3 + x²/2 − x³/(6L)` (7.8).
    pub(crate) fn shape_b(&self, x: f64) -> Derivatives {
        let (l, il) = (self.len, self.inv_len);
        let e = -self.inv_ei;
        let u = x * il;
        // B = L²(−u/3 + u²/2 − u³/6)
        Derivatives {
            w: e * l * l * (-u / 3.0 + u * u / 2.0 - u * u * u / 6.0),
            w_x: e * l * (-1.0 / 3.0 + u - u * u / 2.0),
            w_xx: e * (1.0 - u),
            w_xxx: -e * il,
            w_xxxx: 0.0,
        }
    }

    /// W, W_x, W_xx, W_xxx, W_xxxx at `x` (m from the elbow) for basis
    /// coefficients `c` (docs/model.md (7.9), (7.10)).
    pub(crate) fn deflection(&self, c: &[f64], x: f64) -> Derivatives {
        let (s1, c1) = (PI * x * self.inv_len).sin_cos();
        let mut d = Derivatives::default();
        let nm = self.modes.len();
        // the modes' shares of the boundary shapes come off the mode
        // coefficients: Σ φ_n (e_n − a_n θ̃2 − b_n M_b) + a θ̃2 + b M_b
        let (ta, mb) = match self.residual {
            Some(_) => (c[nm], c[nm + 1]),
            None => (0.0, 0.0),
        };
        // sin(nπx/L) and cos(nπx/L) by the Chebyshev recurrence
        let (mut s_before, mut c_before) = (0.0, 1.0);
        let (mut s, mut co) = (s1, c1);
        for (m, &e) in self.modes.iter().zip(c) {
            let q = e - m.a_n * ta - m.b_n * mb;
            let (k, k2) = (m.k, m.k * m.k);
            let a = self.amplitude * q;
            d.w += a * s;
            d.w_x += a * k * co;
            d.w_xx -= a * k2 * s;
            d.w_xxx -= a * k2 * k * co;
            d.w_xxxx += a * k2 * k2 * s;
            (s_before, s) = (s, 2.0 * c1 * s - s_before);
            (c_before, co) = (co, 2.0 * c1 * co - c_before);
        }
        if self.residual.is_some() {
            let shapes = self
                .shape_a(x)
                .zip_with(&self.shape_b(x), |a, b| a * ta + b * mb);
            d = d.zip_with(&shapes, |d, s| d + s);
        }
        d
    }
}

/// Mode `n` of a pinned–pinned beam of length `len`, density `rho`,
/// stiffness `ei`, with the closed forms of docs/model.md (7.4).
fn mode(n: usize, len: f64, rho: f64, ei: f64) -> Mode {
    let npi = n as f64 * PI;
    let sign = if n.is_multiple_of(2) { 1.0 } else { -1.0 }; // (-1)^n
    let root = (2.0 * rho).sqrt();
    let root_rl = (2.0 * rho * len).sqrt();
    let x = -sign * root * len.powf(1.5) / npi;
    let h = -root * len.powf(2.5) / npi.powi(3);
    let g = root_rl * (24.0 - sign * (npi.powi(4) + 24.0)) / npi.powi(5);
    Mode {
        n,
        k: npi / len,
        omega: (npi / len).powi(2) * (ei / rho).sqrt(),
        p: root_rl * (1.0 - sign) / npi,
        x,
        dphi0: (2.0 / (rho * len)).sqrt() * npi / len,
        a_n: len * g - x,
        b_n: -h / ei,
    }
}

/// The integrals of the boundary shapes a and b themselves (before the modes'
/// shares come off): with x = L u, a = L(u − 2u³ + u⁴) and
/// b = (L²/ei2)(u/3 − u²/2 + u³/6), polynomials in u over [0, 1].
fn boundary_shape_integrals(len: f64, rho: f64, ei: f64) -> Residual {
    let (l2, e) = (len * len, 1.0 / ei);
    let ab = rho * l2 * l2 * e * 17.0 / 1680.0;
    Residual {
        mass: Vector2::new(rho * l2 / 5.0, rho * l2 * len * e / 24.0),
        moment: Vector2::new(rho * l2 * len / 10.0, rho * l2 * l2 * e * 7.0 / 360.0),
        gram: Matrix2::new(
            rho * l2 * len * 31.0 / 630.0,
            ab,
            ab,
            rho * l2 * l2 * len * e * e * 2.0 / 945.0,
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::quadrature::integrate;
    use crate::params::Params;

    fn phi(m: &Mode, beam: &BeamModel, x: f64) -> f64 {
        beam.mode_amplitude() * (m.k * x).sin()
    }

    #[test]
    fn closed_forms_match_quadrature() {
        let arm = Params::default().arm;
        let b = BeamModel::new(&arm, 6, Method::Shifting);
        let (l, rho, ei) = (b.len, b.rho, b.ei);
        let q = |f: &dyn Fn(f64) -> f64| integrate(80, 0.0, l, f);
        let paper_a = |x: f64| (2.0 * x - 2.0 * x.powi(3) / (l * l) + x.powi(4) / l.powi(3)) / l;
        let paper_b = |x: f64| -l * x / 3.0 + x * x / 2.0 - x.powi(3) / (6.0 * l);
        for m in &b.modes {
            let f = |x: f64| phi(m, &b, x);
            assert!((q(&|x| rho * f(x)) - m.p).abs() < 1e-12);
            assert!((q(&|x| rho * f(x) * x) - m.x).abs() < 1e-12);
            let g_n = q(&|x| rho * f(x) * paper_a(x));
            let h_n = q(&|x| rho * f(x) * paper_b(x));
            assert!((l * g_n - m.x - m.a_n).abs() < 1e-12, "a_n of mode {}", m.n);
            assert!((-h_n / ei - m.b_n).abs() < 1e-12, "b_n of mode {}", m.n);
            // φ_n'(0) from a central difference at the root
            let d = 1e-6;
            assert!(((f(d) - f(-d)) / (2.0 * d) - m.dphi0).abs() < 1e-6 * m.dphi0);
            // the identities of docs/model.md §7: ω²(L G_n − X_n) = ei L Gs_n,
            // ω² H_n/ei = −φ_n'(0), and X_n φ_n'(0) = 2(−1)^(n+1)
            let gs = q(&|x| f(x) * 24.0 / l.powi(4));
            let w2 = m.omega * m.omega;
            assert!((w2 * m.a_n - ei * l * gs).abs() < 1e-9);
            assert!((w2 * m.b_n - m.dphi0).abs() < 1e-9 * m.dphi0);
            let sign = if m.n % 2 == 1 { 2.0 } else { -2.0 };
            assert!((m.x * m.dphi0 - sign).abs() < 1e-12);
        }
    }

    #[test]
    fn residual_shapes_are_orthogonal_to_the_modes_and_their_integrals_hold() {
        let arm = Params::default().arm;
        for n in [1, 3, 8] {
            let b = BeamModel::new(&arm, n, Method::Shifting);
            let (l, rho) = (b.len, b.rho);
            let r = b.residual.expect("shifting has boundary shapes");
            let q = |f: &dyn Fn(f64) -> f64| integrate(60, 0.0, l, f);
            // ã and b̃ evaluated from their definitions, not from `deflection`
            let tilde = |x: f64, which: usize| {
                let (a, bb) = (b.shape_a(x).w, b.shape_b(x).w);
                let mut v = if which == 0 { a } else { bb };
                for m in &b.modes {
                    let share = if which == 0 { m.a_n } else { m.b_n };
                    v -= share * phi(m, &b, x);
                }
                v
            };
            for m in &b.modes {
                for w in 0..2 {
                    let dot = q(&|x| rho * phi(m, &b, x) * tilde(x, w));
                    assert!(dot.abs() < 1e-12, "mode {} against shape {w}: {dot}", m.n);
                }
            }
            let close = |got: f64, want: f64| {
                (got - want).abs() <= 1e-9 * want.abs().max(1e-12 * r.gram[(0, 0)].abs())
            };
            for w in 0..2 {
                assert!(close(r.mass[w], q(&|x| rho * tilde(x, w))));
                assert!(close(r.moment[w], q(&|x| rho * x * tilde(x, w))));
                for v in 0..2 {
                    let g = q(&|x| rho * tilde(x, w) * tilde(x, v));
                    assert!(
                        (r.gram[(w, v)] - g).abs() <= 1e-9 * g.abs() + 1e-15,
                        "gram {w}{v}"
                    );
                }
            }
        }
    }

    #[test]
    fn deflection_derivatives_match_differences_and_bounds_hold() {
        let arm = Params::default().arm;
        for method in [Method::Shifting, Method::AssumedModes] {
            let b = BeamModel::new(&arm, 4, method);
            let c: Vec<f64> = (0..b.basis_len())
                .map(|k| 0.01 * (k as f64 + 1.0).sin())
                .collect();
            let bounds = b.derivative_bounds();
            let h = 1e-4;
            for i in 1..50 {
                let x = b.len * i as f64 / 50.0;
                let (lo, mid, hi) = (
                    b.deflection(&c, x - h),
                    b.deflection(&c, x),
                    b.deflection(&c, x + h),
                );
                for j in 0..4 {
                    let fd = (hi.order(j) - lo.order(j)) / (2.0 * h);
                    let next = mid.order(j + 1);
                    let tol =
                        1e-5 * (next.abs() + bounds.iter().map(|b| b.order(j + 1)).sum::<f64>());
                    assert!((fd - next).abs() < tol, "{method:?} order {j} at {x}");
                }
                for j in 0..5 {
                    let bound: f64 = bounds
                        .iter()
                        .zip(&c)
                        .map(|(b, c)| b.order(j) * c.abs())
                        .sum();
                    assert!(
                        mid.order(j).abs() <= bound * (1.0 + 1e-12),
                        "bound of order {j}"
                    );
                }
            }
        }
    }

    #[test]
    fn the_bounds_of_the_first_boundary_shape_hold_and_are_close() {
        // ã = a − Σ a_n φ_n sampled densely against its bounds (the tail of
        // its sine series): never above, and within a small factor
        let mut arm = Params::default().arm;
        arm.ei2 = 752.7; // a soft link, where a loose bound made the search slow
        for n in [1, 3, 8] {
            let b = BeamModel::new(&arm, n, Method::Shifting);
            let mut unit = vec![0.0; b.basis_len()];
            unit[n] = 1.0;
            let bound = b.derivative_bounds()[n];
            for j in 0..4 {
                let bound = bound.order(j);
                let sampled = (0..=4000)
                    .map(|i| {
                        b.deflection(&unit, b.len * i as f64 / 4000.0)
                            .order(j)
                            .abs()
                    })
                    .fold(0.0, f64::max);
                assert!(sampled <= bound * (1.0 + 1e-9), "N={n} order {j}");
                assert!(
                    bound <= 4.0 * sampled,
                    "N={n} order {j}: {bound} vs {sampled}"
                );
            }
        }
    }

    #[test]
    fn boundary_shapes_meet_their_boundary_conditions() {
        let b = BeamModel::new(&Params::default().arm, 3, Method::Shifting);
        let (a0, al) = (b.shape_a(0.0), b.shape_a(b.len));
        // a = L A − x: a(0) = a(L) = 0, a''(0) = a''(L) = 0
        assert!(a0.w.abs() < 1e-15 && al.w.abs() < 1e-15);
        assert!(a0.w_xx.abs() < 1e-15 && al.w_xx.abs() < 1e-12);
        let (b0, bl) = (b.shape_b(0.0), b.shape_b(b.len));
        // b = −B/ei2: b(0) = b(L) = 0, ei2 b''(0) = −1, b''(L) = 0
        assert!(b0.w.abs() < 1e-15 && bl.w.abs() < 1e-15);
        assert!((b.ei * b0.w_xx + 1.0).abs() < 1e-12 && bl.w_xx.abs() < 1e-12);
    }
}
