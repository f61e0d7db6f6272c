//! The summary path in one pass over the samples, for the models whose
//! flexible pass is one pass in time order: the flexible link off, and the
//! chord model with one Asada pass (docs/model.md §7–§8, `flex.iterations
//! = 1`). Each sample is taken through the motion (§3), the rigid pass
//! (§4–§6), the flexible pass (§7–§8), the bound and search of w_max (§10,
//! (10.9)) and the summary's running figures (§9), and nothing of it is
//! kept but a ring of the few samples ahead that the root moment's rates
//! (7.11) need. The per-sample physics is that of the full solve
//! ([`MotionSampler`], [`RigidStage`], [`Pass::step`], [`Largest`],
//! [`Gathered`]); only where it goes differs. Several passes of Asada's
//! iteration, the root model and the exact inverse keep the columns
//! (the full stages, [`super::solve`]).

use super::beam::BeamModel;
use super::deflection::{DeflectionGrid, Largest};
use super::flexible::{ArmSample, Pass};
use super::moment_rates::rates;
use super::passes::{ChordSetup, FlexReport};
use super::sample::{MotionSample, MotionSampler, RigidSample, RigidStage};
use super::series::{FlexModel, SampleCoefficients, Shifting};
use super::solve::{summary_of_gathered, Gathered};
use super::summary::{Peak, Summary};
use super::window;
use super::{SolveError, Stop};
use crate::params::{Params, MAX_BASIS};

/// Samples the rates (7.11) look ahead of (and back from) the sample
/// they are taken at: the one-sided stencils at a run's ends reach three.
const REACH: usize = 3;

/// Samples held: the sample, `REACH` before it and `REACH` after it.
const RING: usize = 8;

/// Samples between two looks at the stop request.
const STOP_EVERY: usize = 1 << 14;

/// One sample of the motion and its rigid pass, held in the ring.
#[derive(Debug, Clone, Copy, Default)]
struct Held {
    motion: MotionSample,
    rigid: RigidSample,
}

/// The summary (docs/model.md §9) of `p` with the flexible model `model`
/// in one pass over the samples, as [`super::summarise_only`] gives it;
/// None for a model this pass does not take (see the module doc) or a run
/// that is not finite (the full solve names its first column). `stop` is
/// looked at every few thousand samples.
pub(crate) fn summary(
    p: &Params,
    model: &FlexModel,
    stop: &Stop,
) -> Result<Option<Summary>, SolveError> {
    match model {
        FlexModel::Off => run(p, None, stop),
        FlexModel::Chord(beam) if takes(p, model) => run(p, Some(beam), stop),
        _ => Ok(None),
    }
}

/// Whether [`summary`] takes `model` of `p`: off, or the chord model with
/// one pass.
pub(crate) fn takes(p: &Params, model: &FlexModel) -> bool {
    match model {
        FlexModel::Off => true,
        FlexModel::Chord(_) => p.flex.iterations <= 1,
        _ => false,
    }
}

/// The fused pass, on the chord model's `beam` (None: the flexible link
/// off).
fn run(p: &Params, beam: Option<&BeamModel>, stop: &Stop) -> Result<Option<Summary>, SolveError> {
    let h = window::sample_step(p);
    let mut motion = MotionSampler::new(p, 0);
    let n = motion.len();
    let rigid = RigidStage::new(p);
    let take = |motion: &mut MotionSampler, i: usize| {
        let m = motion.next_sample(i);
        Held {
            motion: m,
            rigid: rigid.sample(&m),
        }
    };
    let mut ring = [Held::default(); RING];
    ring[0] = take(&mut motion, 0);
    let at_rest = rigid.at_rest(&ring[0].motion);
    let theta2_start = ring[0].motion.q2.theta;
    let setup = beam.map(|beam| (beam, ChordSetup::new(p, beam, h)));
    let pass = setup
        .as_ref()
        .map(|(beam, setup)| setup.pass(p, beam, at_rest, h));
    let mut carried = pass.as_ref().map(Pass::start);
    let grid = beam.map(DeflectionGrid::new);
    let mut largest = grid.as_ref().map(Largest::new);
    let width = beam.map_or(0, super::basis::Basis::basis_len);
    let (mut c, mut elastic) = ([0.0; MAX_BASIS], [0.0; MAX_BASIS]);
    let mut gathered = Gathered::default();
    // Σ v·0 over every value a column would hold: NaN once one is not finite
    let mut finite = 0.0;
    let mut ahead = 1;
    for i in 0..n {
        if i % STOP_EVERY == 0 {
            stop.check()?;
        }
        while ahead < n && ahead <= i + REACH {
            ring[ahead % RING] = take(&mut motion, ahead);
            ahead += 1;
        }
        let Held {
            motion: m,
            rigid: r,
        } = ring[i % RING];
        let (tau1, tau2) = r.tau;
        let (tau1_flex, tau2_flex) = match (&pass, &mut carried, &mut largest) {
            (Some(pass), Some(carried), Some(largest)) => {
                let arm = ArmSample {
                    q1: m.q1,
                    q2: m.q2,
                    trig: m.trig,
                };
                // one pass: the rigid τ2 is the root moment
                let terms = pass.step(carried, i, &arm, tau2, || ring_rates(&ring, i, n, h));
                let modes = pass.beam.modes.len();
                for (e, v) in elastic.iter_mut().zip(carried.elastic()) {
                    *e = v;
                }
                let c = &mut c[..width];
                c.fill(0.0);
                // the shifting method's coefficients (θ̃2, M_b) after the modes'
                let shifting = pass.beam.residual.map(|_| Shifting {
                    theta2_change: m.q2.theta - theta2_start,
                    root_moment: tau2,
                });
                SampleCoefficients::Chord {
                    elastic: &elastic[..modes],
                    shifting,
                }
                .write_into(c);
                if !c.iter().all(|v| v.is_finite()) {
                    return Ok(None);
                }
                largest.offer(i, c);
                // (8.3) τ2_flex = τ2_rigid + e2, τ1_flex = τ1_rigid + e1 + e2
                (tau1 + (terms.e1 + terms.e2), tau2 + terms.e2)
            }
            _ => (tau1, tau2),
        };
        finite += column_values(&m, &r, tau1_flex, tau2_flex)
            .iter()
            .map(|v| v * 0.0)
            .sum::<f64>();
        gathered.push(
            m.t,
            r.contact.gap,
            [r.contact.force_n, tau1, tau2, tau1_flex, tau2_flex],
        );
    }
    stop.check()?;
    if finite != 0.0 {
        return Ok(None);
    }
    let (report, w) = match (&setup, &pass, &carried, &largest) {
        (Some((_, setup)), Some(pass), Some(carried), Some(largest)) => {
            let correction = pass.fewer_correction(carried).unwrap_or_default();
            let report = FlexReport {
                passes_run: 1,
                mode_check: Some(setup.mode_check(p, correction)),
                ..FlexReport::default()
            };
            let w = match largest.best() {
                Some((i, w)) if w != 0.0 => Peak {
                    value: w.abs(),
                    t: motion.time(i),
                },
                _ => Peak::default(),
            };
            (report, w)
        }
        _ => (FlexReport::default(), Peak::default()),
    };
    Ok(Some(summary_of_gathered(p, report, gathered, w)))
}

/// `(M_b', M_b'')` at sample `i` of `n` (N·m/s, N·m/s²; docs/model.md
/// (7.11)) from the ring, whose samples `i − REACH ..= i + REACH` are held:
/// [`rates`] on the sample's run of one contact state cut to them. The cut
/// leaves every stencil as it is on the whole run: a sample inside the run
/// stays inside, a run's end within reach stays its end, and a run longer
/// than the cut is cut to at least four samples on the side the one-sided
/// stencils reach to (tested against the whole run in
/// `tests::the_ring_gives_the_rates_of_the_whole_run`).
fn ring_rates(ring: &[Held; RING], i: usize, n: usize, h: f64) -> (f64, f64) {
    ring_rates_of(
        |k| ring[k % RING].rigid.contact.force_n,
        |k| ring[k % RING].rigid.tau.1,
        i,
        n,
        h,
    )
}

/// [`ring_rates`] of the normal forces `force_n(k)` (N) and root moments
/// `moment(k)` (N·m) of the samples `k` within reach of `i`.
fn ring_rates_of(
    force_n: impl Fn(usize) -> f64,
    moment: impl Fn(usize) -> f64,
    i: usize,
    n: usize,
    h: f64,
) -> (f64, f64) {
    // as `ContactRuns`: a run is where the force acts (> 0), or does not
    let flag = |k: usize| force_n(k) > 0.0;
    let (lo, hi) = (i.saturating_sub(REACH), (i + REACH + 1).min(n));
    let state = flag(i);
    let mut start = i;
    while start > lo && flag(start - 1) == state {
        start -= 1;
    }
    let mut end = i + 1;
    while end < hi && flag(end) == state {
        end += 1;
    }
    let mut m = [0.0; 2 * REACH + 1];
    for (v, k) in m.iter_mut().zip(start..end) {
        *v = moment(k);
    }
    rates(&m[..end - start], i - start, h)
}

/// The values of the series' columns at one sample (docs/model.md §10)
/// but w_mid and w_max, for the finiteness check.
fn column_values(m: &MotionSample, r: &RigidSample, tau1_flex: f64, tau2_flex: f64) -> [f64; 19] {
    let (q1, q2) = (&m.q1, &m.q2);
    [
        m.t,
        q1.theta,
        q2.theta,
        q1.dtheta,
        q2.dtheta,
        q1.ddtheta,
        q2.ddtheta,
        r.tip.p[0],
        r.tip.p[1],
        r.contact.gap,
        r.contact.force_n,
        r.contact.force[0],
        r.contact.force[1],
        r.tau.0,
        r.tau.1,
        tau1_flex,
        tau2_flex,
        r.wrist[0],
        r.wrist[1],
    ]
}

#[cfg(test)]
mod tests {
    use super::super::moment_rates::{rates, ContactRuns};
    use super::ring_rates_of;

    #[test]
    fn the_ring_gives_the_rates_of_the_whole_run() {
        // every pattern of contact runs over 12 samples (runs of 1, 2, 3, 4
        // and longer, at either end and inside), a root moment that is no
        // polynomial: the ring's rates are the whole run's, bit for bit
        let (n, h) = (12, 0.01);
        let moment: Vec<f64> = (0..n)
            .map(|k| (0.7 * k as f64).sin() + 0.1 * k as f64)
            .collect();
        for pattern in 0u32..(1 << n) {
            let force: Vec<f64> = (0..n).map(|k| f64::from((pattern >> k) & 1)).collect();
            let mut runs = ContactRuns::new(&force, n);
            for i in 0..n {
                let run = runs.run_of(i);
                let whole = rates(&moment[run.clone()], i - run.start, h);
                let ring = ring_rates_of(|k| force[k], |k| moment[k], i, n, h);
                assert_eq!(ring, whole, "pattern {pattern:012b}, sample {i}");
            }
        }
    }
}
