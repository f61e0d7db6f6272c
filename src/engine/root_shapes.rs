//! The shapes of the root basis (docs/model.md §13): each a cubic
//! polynomial plus a combination of the pinned–pinned sines, as the static
//! shapes (13.3) are once made ρ-orthonormal to the sines; their values and
//! derivatives, bounds on them, and the quadrature nodes on which the inner
//! products of (13.4) are taken. The basis itself, its matrices and modes,
//! is [`RootBasis`](super::root_model::RootBasis).

use super::basis::Derivatives;
use super::quadrature::gauss_legendre;
use std::f64::consts::PI;

/// One basis shape: a cubic polynomial plus a combination of the sines,
/// `β(x) = Σ_j poly_j x^j + Σ_n sines_n φ_n(x)`.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Shape {
    /// Coefficients of 1, x, x², x³.
    pub(super) poly: [f64; 4],
    /// Coefficients of φ_1 … φ_N.
    pub(super) sines: Vec<f64>,
}

/// A shape at one quadrature node: what the inner products of (13.3)–(13.4)
/// need of it.
#[derive(Debug, Clone, Copy)]
pub(super) struct NodeValue {
    /// β at the node, per unit coefficient.
    pub(super) value: f64,
    /// β'' at the node, 1/m² per unit coefficient.
    pub(super) d2: f64,
}

impl Shape {
    /// β, β', β'', β⁽³⁾, β⁽⁴⁾ at `x` for sines of wave numbers
    /// `k_n = nπ/L` and amplitude `a`.
    pub(super) fn eval(&self, x: f64, a: f64, len: f64) -> Derivatives {
        series(&self.poly, &self.sines, x, a, len)
    }

    /// Upper bounds of `max |β⁽ʲ⁾|` over [0, len], j = 0..=4: the
    /// polynomial's from its coefficients, the sines' exactly (the triangle
    /// inequality between the parts).
    pub(super) fn bounds(&self, a: f64, len: f64) -> Derivatives {
        Derivatives::by_order(|j| {
            let mut bj = 0.0;
            // |d^j x^i| <= i!/(i−j)! len^(i−j) on [0, len]
            for (i, p) in self.poly.iter().enumerate().skip(j) {
                let falling: f64 = ((i - j + 1)..=i).map(|f| f as f64).product();
                bj += p.abs() * falling * len.powi((i - j) as i32);
            }
            for (n, c) in self.sines.iter().enumerate() {
                let k = (n + 1) as f64 * PI / len;
                bj += c.abs() * a * k.powi(j as i32);
            }
            bj
        })
    }

    /// `self − f · other`.
    pub(super) fn minus(&self, f: f64, other: &Shape) -> Shape {
        let mut out = self.clone();
        for j in 0..4 {
            out.poly[j] -= f * other.poly[j];
        }
        for (a, b) in out.sines.iter_mut().zip(&other.sines) {
            *a -= f * b;
        }
        out
    }

    /// `f · self`.
    pub(super) fn scaled(&self, f: f64) -> Shape {
        Shape {
            poly: self.poly.map(|p| f * p),
            sines: self.sines.iter().map(|s| f * s).collect(),
        }
    }
}

/// w, w', w'', w⁽³⁾, w⁽⁴⁾ at `x` of the cubic `poly` (coefficients of
/// x⁰..x³) plus the sine series `Σ sines_n a sin(nπx/len)`.
pub(super) fn series(poly: &[f64; 4], sines: &[f64], x: f64, a: f64, len: f64) -> Derivatives {
    let p = poly;
    let mut d = Derivatives {
        w: p[0] + x * (p[1] + x * (p[2] + x * p[3])),
        w_x: p[1] + x * (2.0 * p[2] + 3.0 * x * p[3]),
        w_xx: 2.0 * p[2] + 6.0 * x * p[3],
        w_xxx: 6.0 * p[3],
        w_xxxx: 0.0,
    };
    for (i, c) in sines.iter().enumerate() {
        if *c == 0.0 {
            continue;
        }
        let k = (i + 1) as f64 * PI / len;
        let (s, co) = (k * x).sin_cos();
        let (ak, k2) = (c * a, k * k);
        d.w += ak * s;
        d.w_x += ak * k * co;
        d.w_xx -= ak * k2 * s;
        d.w_xxx -= ak * k2 * k * co;
        d.w_xxxx += ak * k2 * k2 * s;
    }
    d
}

/// Quadrature nodes and weights on [0, len] fine enough for products of
/// sines up to mode `n` with cubics: 16-point Gauss on `4 (n + 2)` panels.
pub(super) fn nodes(len: f64, n: usize) -> Vec<(f64, f64)> {
    let panels = 4 * (n + 2);
    let h = len / panels as f64;
    (0..panels)
        .flat_map(|p| gauss_legendre(16, p as f64 * h, (p + 1) as f64 * h))
        .collect()
}
