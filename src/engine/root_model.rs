//! The hub on the root slope (docs/model.md §13, `flex.hub = "root"`): the
//! basis of the N pinned–pinned sines plus the two static shapes, its mass
//! and stiffness matrices with the hub and tip inertias on the end slopes,
//! and the coupled system's own modes (a symmetric-definite generalised
//! eigenproblem).
//!
//! With the chord prescribed, the hub free and the tip held on the chord,
//! the beam obeys `M c'' + K c = Q(t)` (13.4) for `W = Σ β_k(x) c_k(t)`, with
//!
//! ```text
//! M = ∫ ρ2 β βᵀ dx + ih2 β'(0) β'(0)ᵀ + tip_inertia β'(l2) β'(l2)ᵀ
//! K = ∫ ei2 β'' β''ᵀ dx
//! ```
//!
//! The sines alone cannot carry a root or tip moment (`φ_n'' = 0` at both
//! ends), so their frequencies converge only like 1/N; the two static shapes
//! (13.3) `B(x) = −l2 x/3 + x²/2 − x³/(6 l2)` (unit root moment) and
//! `C(x) = x³/(6 l2) − l2 x/6` (unit tip moment), made ρ-orthonormal to the
//! sines and to each other, carry them.

use super::basis::Derivatives;
use super::eigen::{self, EigenError};
use super::root_shapes::{nodes, series, NodeValue, Shape};
use crate::params::{Arm, MAX_MODES};
use nalgebra::{DMatrix, DVector};
use std::f64::consts::PI;

/// The basis of §13 on link 2, with its matrices and the coupled modes.
#[derive(Debug, Clone, PartialEq)]
pub struct RootBasis {
    /// Length l2, m.
    pub len: f64,
    /// Number of sines N (the basis holds N + 2 shapes).
    pub sines: usize,
    /// Mass matrix M (13.4), kg (per unit coefficient²).
    pub mass: DMatrix<f64>,
    /// Stiffness matrix K (13.4), N·m per unit coefficient².
    pub stiffness: DMatrix<f64>,
    /// Natural frequencies of `K v = ω² M v`, rad/s, ascending.
    pub omega: DVector<f64>,
    /// The modes, column k for `omega[k]`, M-normalised (`VᵀMV = I`).
    pub modes: DMatrix<f64>,
    /// `∫ρ2 β dx`, kg per unit coefficient.
    pub mass_vector: DVector<f64>,
    /// `∫ρ2 x β dx`, kg·m per unit coefficient.
    pub moment_vector: DVector<f64>,
    /// `β'(0)` and `β'(l2)`, per unit coefficient.
    pub slope_root: DVector<f64>,
    /// See `slope_root`.
    pub slope_tip: DVector<f64>,
    shapes: Vec<Shape>,
    amplitude: f64,
}

impl RootBasis {
    /// The coupling of the chord's acceleration into the beam,
    /// `M2c = ∫ρ2 x β + ih2 β'(0) + tip_inertia β'(l2)` (13.5) (kg·m per unit
    /// coefficient), for hub and tip inertias in kg·m².
    pub(crate) fn hub_coupling(&self, ih2: f64, tip_inertia: f64) -> DVector<f64> {
        &self.moment_vector + &self.slope_root * ih2 + &self.slope_tip * tip_inertia
    }
}

/// The mass matrix of the zero dynamics, `Mz = Mcc − β'(0) M2cᵀ` (14.2)
/// (kg per unit coefficient): what is left of the beam's mass `mcc` once
/// joint 2's motor holds the chord, with `slope_root` the root slopes
/// `β'(0)` (1/m) and `m2c` the coupling [`RootBasis::hub_coupling`], all on
/// the same shapes.
pub(crate) fn zero_dynamics_mass(
    mcc: &DMatrix<f64>,
    slope_root: &DVector<f64>,
    m2c: &DVector<f64>,
) -> DMatrix<f64> {
    mcc - slope_root * m2c.transpose()
}

impl RootBasis {
    /// The damping matrix `C = M V diag(2 ζ ω_k) Vᵀ M` that puts the modal
    /// damping ratio `zeta` on each coupled mode (`VᵀCV = diag(2ζω)` where
    /// `VᵀMV = I`).
    pub(crate) fn damping(&self, zeta: f64) -> DMatrix<f64> {
        let mv = &self.mass * &self.modes;
        let rates = self.omega.map(|w| 2.0 * zeta * w);
        &mv * DMatrix::from_diagonal(&rates) * mv.transpose()
    }

    /// The basis of `arm`'s link 2 with `n` sines, the hub inertia `ih2`
    /// (kg·m²) on the root slope and the tip inertia on the tip slope; an
    /// error if its modes cannot be computed ([`generalised_modes`]).
    ///
    /// # Panics
    ///
    /// If `n` exceeds [`MAX_MODES`] (`flex.modes`' range), for which the
    /// engine's buffers are sized.
    pub fn new(arm: &Arm, n: usize, ih2: f64) -> Result<Self, EigenError> {
        Self::with_statics(arm, n, ih2, true)
    }

    /// As [`RootBasis::new`], with the two static shapes or (`statics`
    /// false, for checks) the sines alone.
    pub(crate) fn with_statics(
        arm: &Arm,
        n: usize,
        ih2: f64,
        statics: bool,
    ) -> Result<Self, EigenError> {
        assert!(
            n <= MAX_MODES,
            "{n} sines: at most {MAX_MODES} (flex.modes)"
        );
        let (len, rho, ei, tip) = (arm.l2, arm.rho2, arm.ei2, arm.tip_inertia);
        let amplitude = (2.0 / (rho * len)).sqrt();
        let q = nodes(len, n);
        let sine = |i: usize| {
            let mut sines = vec![0.0; n];
            sines[i] = 1.0;
            Shape {
                poly: [0.0; 4],
                sines,
            }
        };
        // every shape is tabulated once at the quadrature nodes: its value
        // and second derivative there (the sines' from one table of sin, so
        // that no trigonometry is repeated per inner product)
        let sine_table: Vec<Vec<NodeValue>> = (0..n)
            .map(|i| {
                let kw = (i + 1) as f64 * PI / len;
                q.iter()
                    .map(|&(x, _)| {
                        let s = amplitude * (kw * x).sin();
                        NodeValue {
                            value: s,
                            d2: -kw * kw * s,
                        }
                    })
                    .collect()
            })
            .collect();
        let tabulate = |sh: &Shape| -> Vec<NodeValue> {
            q.iter()
                .enumerate()
                .map(|(j, &(x, _))| {
                    let p = &sh.poly;
                    let mut v = NodeValue {
                        value: p[0] + x * (p[1] + x * (p[2] + x * p[3])),
                        d2: 2.0 * p[2] + 6.0 * x * p[3],
                    };
                    for (c, table) in sh.sines.iter().zip(&sine_table) {
                        v.value += c * table[j].value;
                        v.d2 += c * table[j].d2;
                    }
                    v
                })
                .collect()
        };
        // ∫ a b dx (`NodeValue::value`) or ∫ a'' b'' dx (`NodeValue::d2`)
        // from two tables
        let inner = |a: &[NodeValue], b: &[NodeValue], part: fn(&NodeValue) -> f64| -> f64 {
            q.iter()
                .zip(a.iter().zip(b))
                .map(|(&(_, w), (u, v))| w * part(u) * part(v))
                .sum()
        };
        let value: fn(&NodeValue) -> f64 = |v| v.value;
        let d2: fn(&NodeValue) -> f64 = |v| v.d2;
        let mut shapes: Vec<Shape> = (0..n).map(sine).collect();
        let mut tables: Vec<Vec<NodeValue>> = shapes.iter().map(&tabulate).collect();
        // (13.3) the static shapes B and C, made ρ-orthonormal to the sines
        // and to each other (Gram–Schmidt, twice for rounding)
        let with = statics;
        let statics = [
            [0.0, -len / 3.0, 0.5, -1.0 / (6.0 * len)],
            [0.0, -len / 6.0, 0.0, 1.0 / (6.0 * len)],
        ];
        for poly in statics.into_iter().take(if with { 2 } else { 0 }) {
            let mut s = Shape {
                poly,
                sines: vec![0.0; n],
            };
            for _ in 0..2 {
                for (b, tb) in shapes.iter().zip(&tables) {
                    let f = rho * inner(&tabulate(&s), tb, value);
                    s = s.minus(f, b);
                }
            }
            let ts = tabulate(&s);
            let norm = (rho * inner(&ts, &ts, value)).sqrt();
            let s = s.scaled(1.0 / norm);
            tables.push(tabulate(&s));
            shapes.push(s);
        }
        let k = shapes.len();
        let slope = |x: f64| DVector::from_fn(k, |i, _| shapes[i].eval(x, amplitude, len).w_x);
        let (d0, dl) = (slope(0.0), slope(len));
        let moment = |power: i32| {
            DVector::from_fn(k, |i, _| {
                q.iter()
                    .zip(&tables[i])
                    .map(|(&(x, w), v)| w * rho * x.powi(power) * v.value)
                    .sum::<f64>()
            })
        };
        let (mass_vector, moment_vector) = (moment(0), moment(1));
        let gram = DMatrix::from_fn(k, k, |i, j| rho * inner(&tables[i], &tables[j], value));
        let mass = gram + &d0 * d0.transpose() * ih2 + &dl * dl.transpose() * tip;
        let stiffness = DMatrix::from_fn(k, k, |i, j| ei * inner(&tables[i], &tables[j], d2));
        let (omega, modes) = generalised_modes(&mass, &stiffness)?;
        Ok(RootBasis {
            len,
            sines: n,
            mass,
            stiffness,
            omega,
            modes,
            mass_vector,
            moment_vector,
            slope_root: d0,
            slope_tip: dl,
            shapes,
            amplitude,
        })
    }
}

impl super::basis::Basis for RootBasis {
    fn length(&self) -> f64 {
        self.len
    }
    fn basis_len(&self) -> usize {
        self.shapes.len()
    }
    fn waves(&self) -> usize {
        // the static shapes' remainders wiggle like the first sines above N
        self.shapes.len()
    }
    fn deflection(&self, c: &[f64], x: f64) -> Derivatives {
        // W = Σ c_k β_k is itself a cubic plus a sine series: combine the
        // coefficients, then evaluate once (at most MAX_MODES sines, as the
        // basis was built: no allocation)
        let mut poly = [0.0; 4];
        let mut sines = [0.0; MAX_MODES];
        for (s, ck) in self.shapes.iter().zip(c) {
            for (p, q) in poly.iter_mut().zip(&s.poly) {
                *p += ck * q;
            }
            for (a, b) in sines.iter_mut().zip(&s.sines) {
                *a += ck * b;
            }
        }
        series(&poly, &sines[..self.sines], x, self.amplitude, self.len)
    }
    fn derivative_bounds(&self) -> Vec<Derivatives> {
        self.shapes
            .iter()
            .map(|s| s.bounds(self.amplitude, self.len))
            .collect()
    }
}

/// `K v = ω² M v` for symmetric K and symmetric positive-definite M: with
/// `M = L Lᵀ`, the symmetric `L⁻¹ K L⁻ᵀ = Q Λ Qᵀ`, and `V = L⁻ᵀ Q`
/// (`VᵀMV = I`, `VᵀKV = Λ`). Frequencies ascending. A matrix that is not
/// finite, an M that is not positive definite or an eigen solver that does
/// not converge is an error.
pub(crate) fn generalised_modes(
    m: &DMatrix<f64>,
    k: &DMatrix<f64>,
) -> Result<(DVector<f64>, DMatrix<f64>), EigenError> {
    let n = m.nrows();
    eigen::finite(m, "beam's mass")?;
    eigen::finite(k, "beam's stiffness")?;
    let not_definite = EigenError::NotPositiveDefinite { what: "beam's" };
    let chol = m.clone().cholesky().ok_or(not_definite.clone())?;
    // L is lower triangular with a positive diagonal: L⁻¹ exists
    let l_inv = chol.l().try_inverse().ok_or(not_definite)?;
    let s = &l_inv * k * l_inv.transpose();
    let s = (&s + s.transpose()) * 0.5;
    let eig = eigen::symmetric(s, "beam's modal")?;
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]));
    let omega = DVector::from_fn(n, |i, _| eig.eigenvalues[order[i]].max(0.0).sqrt());
    let q = DMatrix::from_fn(n, n, |r, c| eig.eigenvectors[(r, order[c])]);
    let v = l_inv.transpose() * q;
    Ok((omega, v))
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::params::Params;

    #[test]
    fn a_mass_matrix_that_is_not_positive_definite_is_an_error() {
        let k = DMatrix::<f64>::identity(3, 3);
        let m = DMatrix::from_diagonal(&DVector::from_column_slice(&[1.0, -1.0, 1.0]));
        assert_eq!(
            generalised_modes(&m, &k),
            Err(EigenError::NotPositiveDefinite { what: "beam's" })
        );
        let mut m = DMatrix::<f64>::identity(3, 3);
        m[(0, 0)] = f64::NAN;
        assert!(matches!(
            generalised_modes(&m, &k),
            Err(EigenError::NotFinite { .. })
        ));
    }

    #[test]
    fn the_basis_is_rho_orthonormal_and_the_modes_diagonalise_m_and_k() {
        let arm = Params::default().arm;
        let b = RootBasis::new(&arm, 5, arm.ih2_used()).expect("the basis");
        let (m, k, v) = (&b.mass, &b.stiffness, &b.modes);
        let vmv = v.transpose() * m * v;
        let vkv = v.transpose() * k * v;
        for i in 0..7 {
            for j in 0..7 {
                let want = if i == j { 1.0 } else { 0.0 };
                assert!(
                    (vmv[(i, j)] - want).abs() < 1e-9,
                    "VᵀMV[{i},{j}] = {}",
                    vmv[(i, j)]
                );
                let lam = if i == j { b.omega[i] * b.omega[i] } else { 0.0 };
                assert!(
                    (vkv[(i, j)] - lam).abs() < 1e-7 * (1.0 + lam),
                    "VᵀKV[{i},{j}]"
                );
            }
        }
        // without hub and tip inertia the Gram part alone: the identity
        let mut bare = arm.clone();
        bare.tip_inertia = 0.0;
        let b0 = RootBasis::new(&bare, 5, 0.0).expect("the basis");
        assert!((&b0.mass - DMatrix::identity(7, 7)).abs().max() < 1e-10);
    }

    #[test]
    fn without_hub_and_tip_inertia_the_sines_are_the_pinned_pinned_modes() {
        // ω_n = (nπ/L)² sqrt(EI/ρ) (docs/model.md (7.2)); the static shapes
        // then only add modes above (they resolve higher sines)
        let mut arm = Params::default().arm;
        arm.tip_inertia = 0.0;
        let b = RootBasis::new(&arm, 4, 0.0).expect("the basis");
        for n in 1..=4 {
            let exact = (n as f64 * PI / arm.l2).powi(2) * (arm.ei2 / arm.rho2).sqrt();
            let got = b.omega[n - 1];
            assert!(
                (got - exact).abs() < 1e-8 * exact,
                "mode {n}: {got} vs {exact}"
            );
        }
    }

    /// The roots below `top` (rad/s) of the continuum's frequency
    /// determinant for link 2 pinned at both ends to the chord, the hub
    /// inertia `ih2` on the root slope and `j` on the tip slope, tau2 = 0:
    /// `w = a sin βx + b cos βx + c sinh βx + d cosh βx`, `β⁴ = ρ ω²/EI`,
    /// with `w(0) = w(L) = 0`, `EI w''(0) = −ih2 ω² w'(0)` and
    /// `EI w''(L) = j ω² w'(L)` (docs/model.md §13's boundary conditions
    /// for a harmonic motion). Written here from the continuum, apart from
    /// the basis under test.
    pub(crate) fn continuum_roots(
        arm: &crate::params::Arm,
        ih2: f64,
        j: f64,
        top: f64,
    ) -> Vec<f64> {
        let (l, rho, ei) = (arm.l2, arm.rho2, arm.ei2);
        let det = |w: f64| {
            let b = (rho * w * w / ei).powf(0.25);
            let (s, c, sh, ch) = ((b * l).sin(), (b * l).cos(), (b * l).sinh(), (b * l).cosh());
            let m = nalgebra::Matrix4::new(
                0.0,
                1.0,
                0.0,
                1.0,
                ih2 * w * w * b,
                -ei * b * b,
                ih2 * w * w * b,
                ei * b * b,
                s,
                c,
                sh,
                ch,
                ei * b * b * -s - j * w * w * b * c,
                ei * b * b * -c + j * w * w * b * s,
                ei * b * b * sh - j * w * w * b * ch,
                ei * b * b * ch - j * w * w * b * sh,
            );
            m.determinant() / ch
        };
        let mut roots = Vec::new();
        let step = 0.01;
        let mut w = 0.05;
        while w < top {
            let (a, b) = (det(w), det(w + step));
            if a.signum() != b.signum() {
                let (mut lo, mut hi) = (w, w + step);
                for _ in 0..80 {
                    let mid = 0.5 * (lo + hi);
                    if det(mid).signum() == det(lo).signum() {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                roots.push(0.5 * (lo + hi));
            }
            w += step;
        }
        roots
    }

    #[test]
    fn hub_free_tip_pinned_frequencies_are_the_continuums() {
        // docs/model.md §13: 5.315, 78.983, 205.841 rad/s for the paper's arm
        let arm = Params::default().arm;
        let ih2 = arm.ih2_used();
        let exact = continuum_roots(&arm, ih2, arm.tip_inertia, 250.0);
        assert_eq!(exact.len(), 3, "{exact:?}");
        for (got, want) in exact.iter().zip([5.315, 78.983, 205.841]) {
            assert!(
                (got - want).abs() < 5e-4 * want,
                "continuum {got} vs the spec's {want}"
            );
        }
        // the basis with N = 3 sines and the two static shapes: 4 digits
        let b = RootBasis::new(&arm, 3, ih2).expect("the basis");
        for (k, want) in exact.iter().enumerate() {
            let got = b.omega[k];
            assert!(
                (got - want).abs() < 1e-4 * want,
                "mode {k}: {got} vs {want}"
            );
        }
        // the sines alone converge only like 1/N: well off at N = 3
        let mut sines_only = RootBasis::new(&arm, 3, ih2).expect("the basis");
        let n = sines_only.sines;
        let (m, k) = (
            sines_only.mass.view((0, 0), (n, n)).into_owned(),
            sines_only.stiffness.view((0, 0), (n, n)).into_owned(),
        );
        (sines_only.omega, sines_only.modes) = generalised_modes(&m, &k).expect("the modes");
        assert!(
            sines_only.omega[0] > 1.01 * exact[0],
            "{}",
            sines_only.omega[0]
        );
    }
}
