//! The flexible passes, one per flexible model (the stage
//! [`super::solve`]'s flexible pass dispatches on [`super::series::FlexModel`]):
//! Asada's passes on the chord model (docs/model.md §7–§8), the root
//! model's one pass (§13) and the exact inverse (§14). Each sets the
//! flexible torques (8.3) and leaves the coefficients of W.

use super::beam::BeamModel;
use super::exact_inverse::{ExactPass, ZeroDynamics};
use super::flexible::{self, ArmSample, FlexTerms, Pass};
use super::oscillator::Oscillator;
use super::root_model::RootBasis;
use super::root_pass::RootPass;
use super::series::{Coefficients, Series};
use super::solve::AtRest;
use super::summary::{self, ExactWindow, FewerModes, ModeCheck};
use super::trig::ArmTrig;
use super::window::Window;
use super::SolveError;
use crate::params::Params;

/// What a flexible pass reports for the summary (docs/model.md §9).
#[derive(Debug, Clone, Default, PartialEq)]
pub(crate) struct FlexReport {
    /// Passes run over the samples (0 with the flexible link off).
    pub passes_run: usize,
    /// The convergence check in N (9.2).
    pub mode_check: Option<ModeCheck>,
    /// The exact inverse's window and iterations.
    pub exact: Option<ExactWindow>,
    /// Asada's pass-to-pass changes, N·m.
    pub iteration_changes: Vec<f64>,
    /// Whether Asada's passes diverged.
    pub passes_diverged: bool,
}

/// What drives a flexible pass: the parameters, the sample step `h` (s),
/// the angle functions of each sample, and the loads at rest.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Drive<'a> {
    /// The parameters.
    pub p: &'a Params,
    /// The sample step, s.
    pub h: f64,
    /// Sines and cosines of the joint angles, one per sample.
    pub angles: &'a [ArmTrig],
    /// When to stop part-way (looked at between the exact inverse's
    /// fixed-point iterations).
    pub stop: &'a super::Stop,
    /// The loads with the joints held at rest in the start pose.
    pub at_rest: AtRest,
}

/// The flexible link off: the flexible torques are the rigid ones, and
/// there are no coefficients.
pub(crate) fn rigid_only(s: &mut Series, co: &mut Coefficients) -> FlexReport {
    s.tau1_flex.copy_from_slice(&s.tau1_rigid);
    s.tau2_flex.copy_from_slice(&s.tau2_rigid);
    co.elastic.width = 0;
    co.elastic.values.clear();
    co.root_moment.clear();
    FlexReport::default()
}

/// The chord model (docs/model.md §7–§8): Asada's passes on `beam`, and the
/// same passes two modes fewer for the convergence check (9.2).
pub(crate) fn chord(
    d: Drive,
    beam: &BeamModel,
    s: &mut Series,
    co: &mut Coefficients,
) -> FlexReport {
    let p = d.p;
    let setup = ChordSetup::new(p, beam, d.h);
    let pass = setup.pass(p, beam, d.at_rest, d.h);
    let (oscillators, fewer_beam, fewer_modes) =
        (&setup.oscillators, &setup.fewer_beam, setup.fewer_modes);
    let passes = asada(&pass, p.flex.iterations, d.angles, s, co);
    // a later pass's root moment is the one before's τ2_flex, which
    // depends on N: the passes are run again on the fewer modes
    let fewer_correction = match passes.fewer_correction {
        Some(c) if passes.returned == 1 => c,
        _ => {
            let fewer = Pass {
                beam: fewer_beam,
                oscillators: &oscillators[..fewer_modes],
                fewer: None,
                ..pass
            };
            let mut other = s.clone();
            let mut other_coefficients = Coefficients::default();
            asada(
                &fewer,
                p.flex.iterations,
                d.angles,
                &mut other,
                &mut other_coefficients,
            );
            max_correction(&other)
        }
    };
    FlexReport {
        passes_run: passes.run,
        mode_check: Some(setup.mode_check(p, fewer_correction)),
        exact: None,
        iteration_changes: passes.changes,
        passes_diverged: passes.diverged,
    }
}

/// The chord model's constants for its passes: one exact step map per
/// mode, and the beam two modes fewer for the convergence check (9.2).
pub(crate) struct ChordSetup {
    /// One oscillator per mode of the beam.
    pub oscillators: Vec<Oscillator>,
    /// The same beam two modes fewer.
    pub fewer_beam: BeamModel,
    /// How many modes it has.
    pub fewer_modes: usize,
}

impl ChordSetup {
    /// The constants of `beam`'s passes for `p`, sample step `h` (s).
    pub(crate) fn new(p: &Params, beam: &BeamModel, h: f64) -> Self {
        let fewer_modes = p.flex.modes.saturating_sub(2);
        ChordSetup {
            oscillators: beam
                .modes
                .iter()
                .map(|m| Oscillator::new(m.omega, p.flex.damping_ratio, h))
                .collect(),
            fewer_beam: BeamModel::new(&p.arm, fewer_modes, p.flex.method),
            fewer_modes,
        }
    }

    /// Asada's pass on `beam` with its companion two modes fewer, the
    /// joints at rest giving `at_rest`, sample step `h` (s).
    pub(crate) fn pass<'a>(
        &'a self,
        p: &Params,
        beam: &'a BeamModel,
        at_rest: AtRest,
        h: f64,
    ) -> Pass<'a> {
        let arm = &p.arm;
        Pass {
            beam,
            oscillators: &self.oscillators,
            zeta: p.flex.damping_ratio,
            initial: p.flex.initial,
            at_rest: at_rest.pair(),
            h_s: h,
            l1: arm.l1,
            gravity: arm.gravity,
            fewer: Some(flexible::Fewer {
                modes: self.fewer_modes,
                residual: self.fewer_beam.residual,
            }),
        }
    }

    /// The convergence check (9.2) of a correction with fewer modes, N·m.
    pub(crate) fn mode_check(&self, p: &Params, correction: f64) -> ModeCheck {
        ModeCheck {
            kind: FewerModes::Sines,
            modes: p.flex.modes,
            fewer: self.fewer_modes,
            correction,
        }
    }
}

/// The root model (docs/model.md §13): one pass on `basis` driven by the
/// rigid τ2.
pub(crate) fn root(
    d: Drive,
    basis: &RootBasis,
    s: &mut Series,
    co: &mut Coefficients,
) -> FlexReport {
    let oscillators: Vec<Oscillator> = basis
        .omega
        .iter()
        .map(|&w| Oscillator::new(w, d.p.flex.damping_ratio, d.h))
        .collect();
    let pass = RootPass::new(d.p, basis, &oscillators, d.at_rest.pair());
    let mut check = ModeCheck {
        kind: FewerModes::Coupled,
        modes: basis.omega.len(),
        fewer: pass.fewer_modes(),
        correction: 0.0,
    };
    co.elastic.width = super::basis::Basis::basis_len(basis);
    // the rigid τ2 drives the hub (docs/model.md §13)
    let elastic = &mut co.elastic.values;
    add_flex_terms(s, |s, emit| {
        check.correction = pass.run(arm_samples(s, d.angles), &s.tau2_rigid, elastic, emit)
    });
    co.root_moment.clear();
    co.root_moment.extend_from_slice(&s.tau2_rigid);
    FlexReport {
        passes_run: 1,
        mode_check: Some(check),
        ..FlexReport::default()
    }
}

/// The exact inverse (docs/model.md §14) over the window: the rigid τ2 and
/// the joints' motion drive the zero dynamics (14.1), solved by stable
/// inversion; the flexible torques are read off (8.1), (8.2), (13.7).
pub(crate) fn exact(
    d: Drive,
    basis: &RootBasis,
    zero: &ZeroDynamics,
    window: &Window,
    s: &mut Series,
    co: &mut Coefficients,
) -> Result<FlexReport, SolveError> {
    // the root model's joint terms (13.7); its oscillators are not used
    let root = RootPass::new(d.p, basis, &[], d.at_rest.pair());
    let samples: Vec<ArmSample> = arm_samples(s, d.angles).collect();
    co.elastic.width = super::basis::Basis::basis_len(basis);
    let elastic = &mut co.elastic.values;
    let mut done = Ok(0);
    add_flex_terms(s, |s, emit| {
        let pass = ExactPass {
            root: &root,
            zero,
            h_s: d.h,
            stop: d.stop,
        };
        done = pass.run(&samples, &s.tau2_rigid, elastic, &mut *emit);
    });
    let iterations = done?;
    co.root_moment.clear();
    co.root_moment.extend_from_slice(&s.tau2_flex);
    // when the torques leave their values at rest
    let departs = [&s.tau1_flex, &s.tau2_flex]
        .iter()
        .filter_map(|tau| {
            let rest = *tau.first()?;
            let largest = tau.iter().fold(0.0f64, |m, v| m.max((v - rest).abs()));
            let i = tau
                .iter()
                .position(|v| (v - rest).abs() > summary::DEPARTURE * largest)?;
            Some(s.t[i])
        })
        .fold(f64::INFINITY, f64::min);
    Ok(FlexReport {
        passes_run: 1,
        exact: Some(ExactWindow {
            preactuation_s: window.preactuation_s,
            slowest_unstable: window.slowest_unstable,
            chosen: window.chosen,
            departs_s: departs.is_finite().then_some(departs),
            iterations,
        }),
        ..FlexReport::default()
    })
}

/// What Asada's passes came to.
struct Passes {
    changes: Vec<f64>,
    diverged: bool,
    run: usize,
    /// Which pass is returned: the last one run, or the first.
    returned: usize,
    /// The correction with fewer modes (N·m) of the pass returned under
    /// the same root moment, with [`Pass::fewer`].
    fewer_correction: Option<f64>,
}

/// Asada's passes (docs/model.md §8): pass k takes τ2_flex of pass k − 1 as
/// its root moment (the rigid τ2 first). Leaves in `s` and `co` the pass
/// that is returned: the last one if the changes shrink throughout, else
/// the first.
fn asada(
    pass: &Pass,
    iterations: usize,
    angles: &[ArmTrig],
    s: &mut Series,
    co: &mut Coefficients,
) -> Passes {
    co.elastic.width = pass.beam.modes.len();
    co.root_moment.clear();
    co.root_moment.extend_from_slice(&s.tau2_rigid);
    let mut changes = Vec::new();
    let mut diverged = false;
    let mut run = 0;
    let mut fewer_correction = None;
    for k in 1..=iterations.max(1) {
        fewer_correction = chord_pass(pass, angles, s, co);
        run = k;
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        if !(finite(&s.tau1_flex) && finite(&s.tau2_flex) && finite(&co.elastic.values)) {
            // a pass beyond the first blew up: the passes diverge (a first
            // pass that is not finite is refused as a whole by the caller)
            diverged = k > 1;
            break;
        }
        if k > 1 {
            // the root moment of this pass is τ2_flex of the one before
            let c = s
                .tau2_flex
                .iter()
                .zip(&co.root_moment)
                .map(|(now, before)| (now - before).abs())
                .fold(0.0, f64::max);
            let grew = changes.last().is_some_and(|&last| c > last);
            changes.push(c);
            if grew {
                diverged = true;
                break;
            }
        }
        if k == iterations {
            break;
        }
        co.root_moment.copy_from_slice(&s.tau2_flex);
    }
    let mut returned = run;
    if diverged && run > 1 {
        co.root_moment.copy_from_slice(&s.tau2_rigid);
        fewer_correction = chord_pass(pass, angles, s, co);
        returned = 1;
    }
    Passes {
        changes,
        diverged,
        run,
        returned,
        fewer_correction,
    }
}

/// One pass of the chord model with `co.root_moment` as M_b: fills the
/// elastic coordinates and the flexible torques. Returns the correction
/// with fewer modes (N·m), with [`Pass::fewer`].
fn chord_pass(
    pass: &Pass,
    angles: &[ArmTrig],
    s: &mut Series,
    co: &mut Coefficients,
) -> Option<f64> {
    let mut fewer = None;
    let (root_moment, elastic) = (&co.root_moment, &mut co.elastic.values);
    add_flex_terms(s, |s, emit| {
        fewer = pass.run(
            arm_samples(s, angles),
            root_moment,
            &s.force_n,
            elastic,
            emit,
        )
    });
    fewer
}

/// The largest flexible correction `max|τ_flex − τ_rigid|` of either joint
/// over the series, N·m.
fn max_correction(s: &Series) -> f64 {
    let joint = |flex: &[f64], rigid: &[f64]| {
        flex.iter()
            .zip(rigid)
            .fold(0.0f64, |m, (f, r)| m.max((f - r).abs()))
    };
    joint(&s.tau1_flex, &s.tau1_rigid).max(joint(&s.tau2_flex, &s.tau2_rigid))
}

/// The joint states and angle functions of each sample, for a flexible pass.
fn arm_samples<'a>(s: &'a Series, angles: &'a [ArmTrig]) -> impl Iterator<Item = ArmSample> + 'a {
    angles.iter().enumerate().map(|(i, a)| ArmSample {
        q1: s.joint1(i),
        q2: s.joint2(i),
        trig: *a,
    })
}

/// Run a flexible pass, `run(series, emit)`, which hands each sample's
/// terms to `emit`, and set the flexible torques from them:
/// `τ2_flex = τ2_rigid + e2`, `τ1_flex = τ1_rigid + e1 + e2` (docs/model.md
/// (8.3)).
fn add_flex_terms(s: &mut Series, run: impl FnOnce(&Series, &mut dyn FnMut(usize, FlexTerms))) {
    let mut tau1 = std::mem::take(&mut s.tau1_flex);
    let mut tau2 = std::mem::take(&mut s.tau2_flex);
    tau1.copy_from_slice(&s.tau1_rigid);
    tau2.copy_from_slice(&s.tau2_rigid);
    run(s, &mut |i, terms| {
        tau1[i] += terms.e1 + terms.e2;
        tau2[i] += terms.e2;
    });
    s.tau1_flex = tau1;
    s.tau2_flex = tau2;
}
