//! The arm's natural frequencies at its start pose (docs/model.md §13),
//! linearised, without gravity, for the configurations a student asks
//! about, under either hub model.
//!
//! Generalised coordinates `(θ1, θ2, c)`: the joint angles and the beam's
//! basis coefficients. Linearised about the start pose, with `D = θ2 − θ1`,
//! the kinetic energy is `½ q'ᵀ M q'` with
//!
//! ```text
//! M11 = ib1 + ih1 + (ρ2 l2 + tip_mass) l1²
//! M12 = l1 cos D (ρ2 l2²/2 + tip_mass l2)        M1c = l1 cos D ∫ρ2 β
//! M22 = ρ2 l2³/3 + tip_mass l2² + ih2 + tip_inertia
//! M2c = ∫ρ2 x β + ih2 β'(0) + tip_inertia β'(l2)   (root; chord: ∫ρ2 x β)
//! Mcc = ∫ρ2 β βᵀ + ih2 β'(0)β'(0)ᵀ + tip_inertia β'(l2)β'(l2)ᵀ   (root; chord: ∫ρ2 β βᵀ)
//! ```
//!
//! (the mass matrix of (13.8) with the beam straight, written once in
//! [`arm_mass_matrix`]) and the only stiffness is the beam's,
//! `Kcc = ∫ei2 β'' β''ᵀ`. The chord
//! model (the paper's) turns the hub and the tip inertia with the chord and
//! expands W in the pinned–pinned sines alone; the root model puts them on
//! the end slopes and adds the two static shapes (`RootBasis`).

use super::eigen::{self, EigenError};
use super::forward::{arm_mass_matrix, MassParts, ELASTIC};
use super::rigid::RigidModel;
use super::root_model::{generalised_modes, zero_dynamics_mass, RootBasis};
use crate::params::{HubModel, Params, MAX_MODES};
use nalgebra::{Complex, DMatrix, DVector};

/// Which joints are free, and what holds the beam.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Configuration {
    /// The beam alone, pinned at both ends to a held chord, hub and tip
    /// inertia left out: the pinned–pinned modes ω_n (7.2).
    PinnedPinned,
    /// The chord held (the tip pinned on it), the hub free to turn, no motor
    /// torque. (Not the zero dynamics of tip tracking, where the motor
    /// torque holds the chord: see [`zero_dynamics`].)
    TipHeld,
    /// The chord held and the hub locked to it.
    HubLocked,
    /// Link 1 held, joint 2 free (no motor torque).
    ElbowFixed,
    /// Both joints free: the whole arm.
    Free,
}

impl Configuration {
    /// Every configuration, in the order `flexarm modes` prints them.
    pub const ALL: [Configuration; 5] = [
        Configuration::PinnedPinned,
        Configuration::TipHeld,
        Configuration::HubLocked,
        Configuration::ElbowFixed,
        Configuration::Free,
    ];

    /// What it is, in words.
    pub fn describe(self) -> &'static str {
        match self {
            Configuration::PinnedPinned => "pinned-pinned chord modes",
            Configuration::TipHeld => "hub free, tip held on the chord",
            Configuration::HubLocked => "hub locked, tip held on the chord",
            Configuration::ElbowFixed => "hub free on a fixed elbow",
            Configuration::Free => "whole arm, both joints free",
        }
    }
}

/// How many sines [`frequencies`] is given for its first `count`
/// frequencies to have converged (`flexarm modes`, the workbench's panel):
/// five more than asked for, and at least the solve's own `modes`, at most
/// [`MAX_MODES`].
pub fn sines_for(count: usize, modes: usize) -> usize {
    (count + 5).max(modes).min(MAX_MODES)
}

/// The lowest flexible frequencies (rad/s, ascending, rigid modes left out)
/// of `p`'s arm in `config`, under hub model `hub`, with `n` sines; an error
/// if the eigenvalue problem cannot be solved ([`EigenError`]).
pub fn frequencies(
    p: &Params,
    hub: HubModel,
    config: Configuration,
    n: usize,
) -> Result<Vec<f64>, EigenError> {
    let arm = &p.arm;
    let (ih2, tip_j) = (arm.ih2_used(), arm.tip_inertia);
    let root = hub == HubModel::Root;
    let basis = RootBasis::new(arm, n, if root { ih2 } else { 0.0 })?;
    // the chord model: the sines alone, nothing on the slopes
    let k = if root { n + 2 } else { n };
    let (mcc, kcc) = if root {
        (basis.mass.clone(), basis.stiffness.clone())
    } else {
        (
            DMatrix::identity(n, n),
            basis.stiffness.view((0, 0), (n, n)).into_owned(),
        )
    };
    let beam = |v: &DVector<f64>| v.rows(0, k).into_owned();
    let (mass_v, moment_v) = (beam(&basis.mass_vector), beam(&basis.moment_vector));
    let d0 = beam(&basis.slope_root);
    if config == Configuration::PinnedPinned {
        let (omega, _) = generalised_modes(
            &DMatrix::identity(n, n),
            &basis.stiffness.view((0, 0), (n, n)).into_owned(),
        )?;
        return Ok(omega.iter().copied().collect());
    }
    let angles = (p.trajectory.joint2.start - p.trajectory.joint1.start).sin_cos();
    let size = ELASTIC + k;
    let m2c = if root {
        basis.hub_coupling(ih2, tip_j)
    } else {
        moment_v
    };
    // (13.5): the mass matrix of (13.8) with the beam straight
    let rigid = RigidModel::new(arm);
    let parts = MassParts {
        rigid: &rigid,
        l1: arm.l1,
        mass_vector: mass_v.as_view(),
        coupling2: m2c.as_view(),
        mcc: mcc.as_view(),
    };
    let mut m = DMatrix::zeros(size, size);
    let straight = DVector::zeros(k);
    arm_mass_matrix(&parts, angles, straight.as_view(), &mut m);
    let mut kk = DMatrix::zeros(size, size);
    kk.view_mut((ELASTIC, ELASTIC), (k, k)).copy_from(&kcc);
    // the coordinates kept: the held ones dropped, a locked hub imposed
    // as W_x(0) = 0 on the coefficients
    let keep: Vec<usize> = match config {
        Configuration::Free => (0..size).collect(),
        Configuration::ElbowFixed => (1..size).collect(),
        _ => (2..size).collect(),
    };
    let held = DMatrix::from_fn(size, keep.len(), |r, c| f64::from(u8::from(r == keep[c])));
    let t = if config == Configuration::HubLocked && root {
        held * constraint_free(&d0)
    } else {
        held
    };
    let (mr, kr) = (t.transpose() * &m * &t, t.transpose() * &kk * &t);
    let (omega, _) = generalised_modes(&mr, &kr)?;
    let rigid = match config {
        Configuration::Free => 2,
        Configuration::ElbowFixed => 1,
        _ => 0,
    };
    Ok(omega.iter().skip(rigid).copied().collect())
}

/// An orthonormal basis (columns) of the coefficient vectors `c` with
/// `d · c = 0`.
fn constraint_free(d: &DVector<f64>) -> DMatrix<f64> {
    let k = d.len();
    let unit = d / d.norm();
    // the projector I − u uᵀ has rank k − 1; its leading k − 1 columns,
    // orthonormalised (QR), span the constraint's null space unless u is
    // almost the last axis, in which case the trailing ones do
    let projector = DMatrix::identity(k, k) - &unit * unit.transpose();
    let (skip, _) = unit.iamax_full();
    let cols: Vec<usize> = (0..k).filter(|&c| c != skip).collect();
    let pick = DMatrix::from_fn(k, k - 1, |r, c| projector[(r, cols[c])]);
    pick.qr().q()
}

/// The zero dynamics of chord tracking at the start pose (linearised, no
/// gravity, link 1 held): the motion the beam is left with when joint 2's
/// motor holds the chord exactly still (docs/model.md §13, "How the models
/// compare"). With `theta2'' = 0` the θ2 row of (13.5) gives the motor
/// torque, `tau2 = M2cᵀ c''`; put into the beam's rows it removes the hub:
///
/// ```text
/// Mz c'' + K c = 0,   Mz = Mcc − beta'(0) M2cᵀ
/// ```
///
/// (`Mz = I + tip_inertia beta'(l2) beta'(l2)ᵀ − beta'(0) (mx + tip_inertia
/// beta'(l2))ᵀ` for the root model; `I − phi'(0) mxᵀ` on the sines for the
/// chord model). Returns the eigenvalues `s` (1/s) of `Mz c'' + K c = 0`, one
/// of each `±` pair and one of each complex quadruple `±(a ± bi)` (`Re s >= 0`,
/// `Im s >= 0`), ascending in |s|. A real
/// `s` is an unstable pair: the output is non-minimum-phase. An error if
/// `Mz` is singular or the eigenvalues do not converge.
pub fn zero_dynamics(p: &Params, hub: HubModel, n: usize) -> Result<Vec<Complex<f64>>, EigenError> {
    let arm = &p.arm;
    let root = hub == HubModel::Root;
    let (ih2, tip_j) = if root {
        (arm.ih2_used(), arm.tip_inertia)
    } else {
        (0.0, 0.0)
    };
    let basis = RootBasis::new(arm, n, ih2)?;
    let k = if root { n + 2 } else { n };
    let part = |v: &DVector<f64>| v.rows(0, k).into_owned();
    let d0 = part(&basis.slope_root);
    let m2c = part(&basis.hub_coupling(ih2, tip_j));
    let mcc = if root {
        basis.mass.clone()
    } else {
        // the chord model: the sines, nothing on the slopes
        DMatrix::identity(n, n)
    };
    let kcc = basis.stiffness.view((0, 0), (k, k)).into_owned();
    let mz = zero_dynamics_mass(&mcc, &d0, &m2c);
    // s² are the eigenvalues of −Mz⁻¹ K
    eigen::finite(&mz, "zero dynamics' mass")?;
    let a = mz.lu().solve(&kcc).ok_or(EigenError::Singular {
        what: "zero dynamics' mass",
    })?;
    let mut s: Vec<Complex<f64>> = eigen::complex_eigenvalues(&(-a), "zero dynamics")?
        .iter()
        .map(|s2| {
            let r = s2.sqrt();
            // one of the pair: Re >= 0, and Im >= 0 on the imaginary axis
            let r = if r.re < 0.0 || (r.re == 0.0 && r.im < 0.0) {
                -r
            } else {
                r
            };
            if r.re.abs() < 1e-9 * r.norm() {
                Complex::new(0.0, r.im.abs())
            } else if r.im.abs() < 1e-9 * r.norm() {
                Complex::new(r.re, 0.0)
            } else {
                r
            }
        })
        .collect();
    // a complex s² comes with its conjugate, whose roots are the same
    // quadruple ±(a ± bi): keep the one with Im > 0
    s.retain(|r| !(r.re > 0.0 && r.im < 0.0));
    s.sort_by(|a, b| a.norm().total_cmp(&b.norm()));
    Ok(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_paper_arms_frequencies_match_the_spec() {
        // docs/model.md §13: hub free and tip pinned 5.315, 78.983, 205.841;
        // whole arm torque-free 13.87, 85.73, 208.34 rad/s (the root model)
        let p = Params::default();
        let tip = frequencies(&p, HubModel::Root, Configuration::TipHeld, 3).expect("converges");
        for (got, want) in tip.iter().zip([5.315, 78.983, 205.841]) {
            assert!(
                (got - want).abs() < 1e-3 * want,
                "tip held: {got} vs {want}"
            );
        }
        let free = frequencies(&p, HubModel::Root, Configuration::Free, 8).expect("converges");
        for (got, want) in free.iter().zip([13.87, 85.73, 208.34]) {
            assert!(
                (got - want).abs() < 1e-3 * want,
                "free arm: {got} vs {want}"
            );
        }
        // the chord model's lowest is near the pinned-pinned ω_1 = 55 rad/s
        let chord = frequencies(&p, HubModel::Chord, Configuration::Free, 8).expect("converges");
        assert!((40.0..70.0).contains(&chord[0]), "{chord:?}");
    }

    #[test]
    fn a_locked_hub_is_the_continuum_with_a_clamped_root() {
        // the continuum of the tip-held case with a hub so heavy that the
        // root cannot turn (w'(0) -> 0): clamped at the root, pinned at the
        // tip with the tip inertia on its slope
        let p = Params::default();
        let arm = &p.arm;
        let exact =
            crate::engine::root_model::tests::continuum_roots(arm, 1e9, arm.tip_inertia, 400.0);
        let got = frequencies(&p, HubModel::Root, Configuration::HubLocked, 8).expect("converges");
        assert!(exact.len() >= 3, "{exact:?}");
        for (g, w) in got.iter().zip(&exact) {
            assert!((g - w).abs() < 1e-3 * w, "{got:?} vs {exact:?}");
        }
        // the chord model's hub and tip inertia turn with the held chord:
        // every held configuration is the pinned-pinned beam
        let pinned =
            frequencies(&p, HubModel::Chord, Configuration::PinnedPinned, 8).expect("converges");
        for c in [Configuration::TipHeld, Configuration::HubLocked] {
            assert_eq!(
                frequencies(&p, HubModel::Chord, c, 8),
                Ok(pinned.clone()),
                "{c:?}"
            );
        }
    }

    #[test]
    fn the_zero_dynamics_are_the_zeros_of_the_elbow_transfer_function() {
        // the paper's arm at θ = 0: a real pair about ±70.8 s⁻¹ (docs/model.md
        // §13); found here independently as the real s > 0 where the
        // Rosenbrock matrix of joint 2 (link 1 held), input τ2 and output θ2,
        // is singular: det [[M s² + K, −b], [eᵀ, 0]] with q = (θ2, c),
        // b = (1, β'(0)), e = (1, 0)
        let mut p = Params::default();
        p.trajectory.joint1.start = 0.0;
        p.trajectory.joint2.start = 0.0;
        let n = 3;
        let s = zero_dynamics(&p, HubModel::Root, n).expect("converges");
        let real: Vec<f64> = s.iter().filter(|z| z.im == 0.0).map(|z| z.re).collect();
        assert!(!real.is_empty(), "{s:?}");
        let arm = &p.arm;
        let basis = RootBasis::new(arm, n, arm.ih2_used()).expect("the basis");
        let k = n + 2;
        let m2c = &basis.moment_vector
            + &basis.slope_root * arm.ih2_used()
            + &basis.slope_tip * arm.tip_inertia;
        let j22 = arm.rho2 * arm.l2.powi(3) / 3.0
            + arm.tip_mass * arm.l2 * arm.l2
            + arm.ih2_used()
            + arm.tip_inertia;
        let det = |s: f64| {
            let size = k + 2;
            let mut r = DMatrix::zeros(size, size);
            r[(0, 0)] = j22 * s * s;
            for i in 0..k {
                r[(0, 1 + i)] = m2c[i] * s * s;
                r[(1 + i, 0)] = m2c[i] * s * s;
                for j in 0..k {
                    r[(1 + i, 1 + j)] = basis.mass[(i, j)] * s * s + basis.stiffness[(i, j)];
                }
                r[(1 + i, k + 1)] = -basis.slope_root[i];
            }
            r[(0, k + 1)] = -1.0;
            r[(k + 1, 0)] = 1.0;
            r.determinant()
        };
        // the first sign change of det on (1, 200) s⁻¹, then bisection
        let (mut lo, mut hi) = (1.0, 1.0);
        while hi < 200.0 {
            lo = hi;
            hi += 0.5;
            if det(lo).signum() != det(hi).signum() {
                break;
            }
        }
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if det(lo).signum() == det(mid).signum() {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let zero = 0.5 * (lo + hi);
        assert!((zero - 70.8).abs() < 0.1, "the zero at {zero} s⁻¹");
        assert!((real[0] / zero - 1.0).abs() < 1e-9, "{real:?} vs {zero}");
    }
}
