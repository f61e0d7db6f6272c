//! The whole arm's natural frequencies with the hub on the root slope
//! (docs/model.md §13) against the continuum, written here from the free
//! body equations, apart from the mass-matrix model under test.
//!
//! Linearised at θ1 = θ2 = 0 without gravity, both joints free, in harmonic
//! motion at ω: the absolute transverse displacement of link 2,
//! `u(x) = l1 Θ1 + x Θ2 + W(x)`, obeys `ei2 u'''' = ρ2 ω² u`, so
//! `u = a sin βx + b cos βx + c sinh βx + d cosh βx` with `β⁴ = ρ2 ω²/ei2`.
//! Six unknowns (a, b, c, d, Θ1, Θ2) and six conditions: the beam pinned to
//! the chord at both ends (`u(0) = l1 Θ1`, `u(l2) = l1 Θ1 + l2 Θ2`); the
//! hub's and the tip's rotary inertia in the end moments
//! (`ei2 u''(0) = −ih2 ω² u'(0)`, `ei2 u''(l2) = tip_inertia ω² u'(l2)`);
//! no moment at the elbow (the inertial moments of link 2, its hub and the
//! tip about the elbow sum to zero) and none at the base (likewise about the
//! base, with link 1 and its hub).

use flexarm::engine::arm_modes::{frequencies, Configuration};
use flexarm::params::{HubModel, Params};
use nalgebra::DMatrix;

/// `[u, u', u'']` of the four functions sin, cos, sinh, cosh of βx at x.
fn shapes(b: f64, x: f64) -> [[f64; 3]; 4] {
    let (s, c, sh, ch) = ((b * x).sin(), (b * x).cos(), (b * x).sinh(), (b * x).cosh());
    [
        [s, b * c, -b * b * s],
        [c, -b * s, -b * b * c],
        [sh, b * ch, b * b * sh],
        [ch, b * sh, b * b * ch],
    ]
}

/// ∫₀ᴸ x^p f_j(βx) dx for the four functions, by Simpson's rule on 600
/// intervals.
fn moments(b: f64, l: f64, p: i32) -> [f64; 4] {
    let n = 600;
    let h = l / n as f64;
    let mut out = [0.0; 4];
    for i in 0..=n {
        let x = i as f64 * h;
        let w = if i == 0 || i == n {
            1.0
        } else if i % 2 == 1 {
            4.0
        } else {
            2.0
        };
        let f = shapes(b, x);
        for j in 0..4 {
            out[j] += w * h / 3.0 * x.powi(p) * f[j][0];
        }
    }
    out
}

/// The 6×6 determinant (scaled by cosh βL to stay of order one).
fn determinant(p: &Params, w: f64) -> f64 {
    let a = &p.arm;
    let (l1, l, rho, ei) = (a.l1, a.l2, a.rho2, a.ei2);
    let (ih2, j, m_tip) = (a.ih2_used(), a.tip_inertia, a.tip_mass);
    let i1 = a.rho1 * l1.powi(3) / 3.0 + a.ih1_used();
    let b = (rho * w * w / ei).powf(0.25);
    let (at0, atl) = (shapes(b, 0.0), shapes(b, l));
    let (m0, m1) = (moments(b, l, 0), moments(b, l, 1));
    let w2 = w * w;
    let mut m = DMatrix::zeros(6, 6);
    for k in 0..4 {
        // u(0) − l1 Θ1 = 0; u(L) − l1 Θ1 − L Θ2 = 0
        m[(0, k)] = at0[k][0];
        m[(1, k)] = atl[k][0];
        // ei u''(0) + ih2 ω² u'(0) = 0; ei u''(L) − J ω² u'(L) = 0
        m[(2, k)] = ei * at0[k][2] + ih2 * w2 * at0[k][1];
        m[(3, k)] = ei * atl[k][2] - j * w2 * atl[k][1];
        // about the elbow: ρ ∫ x u + ih2 u'(0) + m_tip L u(L) + J u'(L) = 0
        m[(4, k)] = rho * m1[k] + ih2 * at0[k][1] + m_tip * l * atl[k][0] + j * atl[k][1];
        // about the base: the same with lever arms l1 + x, plus link 1
        m[(5, k)] = rho * (m1[k] + l1 * m0[k])
            + ih2 * at0[k][1]
            + m_tip * (l1 + l) * atl[k][0]
            + j * atl[k][1];
    }
    m[(0, 4)] = -l1;
    m[(1, 4)] = -l1;
    m[(1, 5)] = -l;
    // link 1's own inertial moment about the base: I1 ω² Θ1 (the common
    // factor ω² of rows 4 and 5 divided out)
    m[(5, 4)] = i1;
    m.determinant() / (b * l).cosh().powi(2)
}

#[test]
fn the_whole_arms_frequencies_are_the_continuums() {
    let p = Params::default();
    // the roots of the determinant between 1 and 250 rad/s
    let mut roots = Vec::new();
    let (mut w, step) = (1.0, 0.1);
    while w < 250.0 {
        let (a, b) = (determinant(&p, w), determinant(&p, w + step));
        if a.signum() != b.signum() {
            let (mut lo, mut hi) = (w, w + step);
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                if determinant(&p, mid).signum() == determinant(&p, lo).signum() {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            roots.push(0.5 * (lo + hi));
        }
        w += step;
    }
    // docs/model.md §13 (from an independent, geometrically exact model)
    assert_eq!(roots.len(), 3, "{roots:?}");
    for (got, want) in roots.iter().zip([13.87, 85.73, 208.34]) {
        assert!(
            (got - want).abs() < 1e-3 * want,
            "continuum {got} vs {want}"
        );
    }
    // the mass-matrix model with 8 sines and the two static shapes
    let model = frequencies(&p, HubModel::Root, Configuration::Free, 8).expect("converges");
    for (got, want) in model.iter().zip(&roots) {
        assert!(
            (got - want).abs() < 2e-4 * want,
            "model {got} vs continuum {want}"
        );
    }
}
