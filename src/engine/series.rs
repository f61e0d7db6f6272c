//! What a solve returns: the time series of docs/model.md §10
//! ([`Series`]), the summary (§9), and the flexible model solved with its
//! coefficients per sample ([`FlexModel`], [`Coefficients`]), from which the
//! deflected beam is drawn at any sample.

use super::basis::Basis;
use super::beam::BeamModel;
use super::deflection::{DeflectionGrid, Largest};
use super::root_model::RootBasis;
use super::summary::{Peak, Summary};
use super::trajectory::JointState;
use super::window::ExactPlan;
use super::OUTPUTS;
use crate::params::MAX_BASIS;

/// The time series of a run, one entry per sample, SI units (docs/model.md
/// §10; [`OUTPUTS`] describes each).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Series {
    /// Time, s.
    pub t: Vec<f64>,
    /// Absolute angle of link 1, rad.
    pub theta1: Vec<f64>,
    /// Absolute angle of link 2's chord, rad.
    pub theta2: Vec<f64>,
    /// θ1', rad/s.
    pub dtheta1: Vec<f64>,
    /// θ2', rad/s.
    pub dtheta2: Vec<f64>,
    /// θ1'', rad/s².
    pub ddtheta1: Vec<f64>,
    /// θ2'', rad/s².
    pub ddtheta2: Vec<f64>,
    /// Tip x, m.
    pub tip_x: Vec<f64>,
    /// Tip y, m.
    pub tip_y: Vec<f64>,
    /// Gap in use, m (positive: in contact).
    pub gap: Vec<f64>,
    /// In contact (gap > 0).
    pub contact: Vec<bool>,
    /// Normal contact force, N.
    pub force_n: Vec<f64>,
    /// Contact force on the tip, x, N.
    pub force_x: Vec<f64>,
    /// Contact force on the tip, y, N.
    pub force_y: Vec<f64>,
    /// Rigid hub torque 1, N·m.
    pub tau1_rigid: Vec<f64>,
    /// Rigid hub torque 2, N·m.
    pub tau2_rigid: Vec<f64>,
    /// Flexible hub torque 1, N·m.
    pub tau1_flex: Vec<f64>,
    /// Flexible hub torque 2, N·m.
    pub tau2_flex: Vec<f64>,
    /// W(l2/2), m.
    pub w_mid: Vec<f64>,
    /// Signed deflection of largest magnitude along the beam, m.
    pub w_max: Vec<f64>,
    /// Wrist force `tip_mass (p̈ + g ŷ) − F`, x, N.
    pub wrist_x: Vec<f64>,
    /// Wrist force, y, N.
    pub wrist_y: Vec<f64>,
}

impl Series {
    /// Number of samples.
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// True when there are no samples.
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// Joint 1's state at sample `i`.
    pub(crate) fn joint1(&self, i: usize) -> JointState {
        JointState {
            theta: self.theta1[i],
            dtheta: self.dtheta1[i],
            ddtheta: self.ddtheta1[i],
        }
    }

    /// Joint 2's (the chord's) state at sample `i`.
    pub(crate) fn joint2(&self, i: usize) -> JointState {
        JointState {
            theta: self.theta2[i],
            dtheta: self.dtheta2[i],
            ddtheta: self.ddtheta2[i],
        }
    }

    /// Make every column `n` samples long (the solve overwrites them all).
    pub(crate) fn resize(&mut self, n: usize) {
        for v in [
            &mut self.t,
            &mut self.theta1,
            &mut self.theta2,
            &mut self.dtheta1,
            &mut self.dtheta2,
            &mut self.ddtheta1,
            &mut self.ddtheta2,
            &mut self.tip_x,
            &mut self.tip_y,
            &mut self.gap,
            &mut self.force_n,
            &mut self.force_x,
            &mut self.force_y,
            &mut self.tau1_rigid,
            &mut self.tau2_rigid,
            &mut self.tau1_flex,
            &mut self.tau2_flex,
            &mut self.w_mid,
            &mut self.w_max,
            &mut self.wrist_x,
            &mut self.wrist_y,
        ] {
            // every column is overwritten by the solve: only the length matters
            v.resize(n, 0.0);
        }
        self.contact.resize(n, false);
    }
}

/// The flexible model of a run, chosen once from the parameters
/// (`flex.enabled`, `flex.hub`, `flex.inverse`, `flex.method`).
#[derive(Debug, Clone, Default)]
pub(crate) enum FlexModel {
    /// The flexible link is off: the rigid model alone.
    #[default]
    Off,
    /// The hub turns with the chord (docs/model.md §7–§8): the beam's modes
    /// and, with the shifting method, its residual shapes.
    Chord(BeamModel),
    /// The hub turns with the root slope (docs/model.md §13), one pass
    /// driven by the rigid τ2.
    Root(RootBasis),
    /// The exact inverse (docs/model.md §14) on the root model's basis,
    /// with its zero dynamics and window.
    Exact(Box<ExactPlan>),
}

impl FlexModel {
    /// The basis W is written in, None with the flexible link off.
    pub(crate) fn basis(&self) -> Option<&dyn Basis> {
        match self {
            FlexModel::Off => None,
            FlexModel::Chord(beam) => Some(beam),
            FlexModel::Root(basis) => Some(basis),
            FlexModel::Exact(plan) => Some(&plan.basis),
        }
    }
}

/// Rows of equal width, one per sample, in one buffer.
#[derive(Debug, Clone, Default, PartialEq)]
pub(crate) struct Rows {
    /// Values per row.
    pub width: usize,
    /// The rows one after the other (`width` values each).
    pub values: Vec<f64>,
}

impl Rows {
    /// Row `i`, None past the last one.
    pub(crate) fn row(&self, i: usize) -> Option<&[f64]> {
        self.values.get(i * self.width..(i + 1) * self.width)
    }
}

/// The coefficients a flexible pass leaves, per sample: what W is made of
/// ([`SampleCoefficients`] reads them by model).
#[derive(Debug, Clone, Default, PartialEq)]
pub(crate) struct Coefficients {
    /// The chord model's elastic coordinates e_n (a row of N per sample),
    /// or the root model's coefficients (a row of the basis per sample).
    pub elastic: Rows,
    /// The root moment M_b of the pass returned, N·m per sample.
    pub root_moment: Vec<f64>,
}

/// The shifting method's two further coordinates of a sample
/// (docs/model.md (7.10)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Shifting {
    /// θ2 − θ2(0), rad.
    pub theta2_change: f64,
    /// The root moment M_b, N·m.
    pub root_moment: f64,
}

/// The coefficients of W at one sample, by model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum SampleCoefficients<'a> {
    /// The chord model (docs/model.md (7.10)): the elastic coordinates e_n,
    /// and with the shifting method [`Shifting`].
    Chord {
        /// e_n, one per mode.
        elastic: &'a [f64],
        /// With the shifting method, θ2 − θ2(0) and M_b.
        shifting: Option<Shifting>,
    },
    /// The root model (docs/model.md (13.4)): one coefficient per shape.
    Root(&'a [f64]),
}

impl SampleCoefficients<'_> {
    /// Write the coefficients into `c` in the order of the basis (the modes,
    /// then the shifting method's two shapes; or the root model's shapes).
    /// `c` has the basis' length.
    pub(crate) fn write_into(&self, c: &mut [f64]) {
        match *self {
            SampleCoefficients::Chord { elastic, shifting } => {
                let (modes, shapes) = c.split_at_mut(elastic.len());
                modes.copy_from_slice(elastic);
                if let (Some(s), [bending, moment, ..]) = (shifting, shapes) {
                    (*bending, *moment) = (s.theta2_change, s.root_moment);
                }
            }
            SampleCoefficients::Root(row) => c.copy_from_slice(row),
        }
    }
}

/// A run's results: the series, the summary, and what is needed to draw the
/// deflected beam at any sample.
#[derive(Debug, Clone, Default)]
pub struct Solution {
    /// Time series of docs/model.md §10 (and the wrist force).
    pub series: Series,
    /// Intervals, peaks, validity, Asada passes.
    pub summary: Summary,
    /// The flexible model solved.
    pub(crate) model: FlexModel,
    /// Its coefficients per sample.
    pub(crate) coefficients: Coefficients,
}

impl Solution {
    /// The first output column and time (s) where the run is not finite, if
    /// any: parameters in range can still be beyond what f64 arithmetic
    /// carries, and such a run is refused ([`super::SolveError::NotFinite`]),
    /// not shown.
    pub(crate) fn first_non_finite(&self) -> Option<(&'static str, f64)> {
        self.first_non_finite_of(|_| true)
    }

    /// As [`Solution::first_non_finite`], leaving out w_mid and w_max (for
    /// the summary alone, which does not fill them).
    pub(crate) fn first_non_finite_but_w(&self) -> Option<(&'static str, f64)> {
        self.first_non_finite_of(|key| key != "w_mid" && key != "w_max")
    }

    /// The first non-finite value of the output columns whose key passes
    /// `kept`, and its time, s.
    fn first_non_finite_of(&self, kept: impl Fn(&str) -> bool) -> Option<(&'static str, f64)> {
        let s = &self.series;
        OUTPUTS.iter().filter(|o| kept(o.key)).find_map(|o| {
            // a measurement's whole column at once (a flag is always finite):
            // v·0 is 0 for a finite v and NaN otherwise, so the sum is
            // finite exactly when the column is, and it vectorises
            let column = (o.values?)(s);
            if column.iter().fold(0.0, |sum, &v| sum + v * 0.0) == 0.0 {
                return None;
            }
            let i = column.iter().position(|v| !v.is_finite())?;
            Some((o.key, s.t.get(i).copied().unwrap_or_default()))
        })
    }

    /// The coefficients of W at sample `i` by the model solved; None past
    /// the last sample or with the flexible link off.
    pub(crate) fn sample(&self, i: usize) -> Option<SampleCoefficients<'_>> {
        let elastic = self.coefficients.elastic.row(i)?;
        match &self.model {
            FlexModel::Off => None,
            FlexModel::Chord(beam) => {
                let theta2 = &self.series.theta2;
                let shifting = match beam.residual {
                    Some(_) => Some(Shifting {
                        theta2_change: theta2.get(i)? - theta2.first()?,
                        root_moment: *self.coefficients.root_moment.get(i)?,
                    }),
                    None => None,
                };
                Some(SampleCoefficients::Chord { elastic, shifting })
            }
            FlexModel::Root(_) | FlexModel::Exact(_) => Some(SampleCoefficients::Root(elastic)),
        }
    }

    /// Write into `c` (of the basis' length) the basis coefficients of W at
    /// sample `i` ([`Solution::sample`]); zeros past the last sample or with
    /// the flexible link off.
    fn coefficients_into(&self, i: usize, c: &mut [f64]) {
        c.fill(0.0);
        if let Some(sample) = self.sample(i) {
            sample.write_into(c);
        }
    }

    /// Deflection W(x) (m) of link 2 at sample `i` and `x` m from the elbow; 0
    /// when the flexible link is off.
    pub fn deflection_at(&self, i: usize, x: f64) -> f64 {
        let Some(basis) = self.model.basis() else {
            return 0.0;
        };
        // at most MAX_MODES sines or modes and two further shapes: no
        // allocation (a longer basis is refused when it is built)
        let mut c = [0.0; MAX_BASIS];
        let c = &mut c[..basis.basis_len()];
        self.coefficients_into(i, c);
        basis.deflection(c, x).w
    }

    /// §10 w_mid and w_max of every sample from its basis coefficients, on
    /// the grid of the model's basis; zeros with the flexible link off.
    pub(crate) fn fill_deflections(&mut self) {
        let (mut w_mid, mut w_max) = (
            std::mem::take(&mut self.series.w_mid),
            std::mem::take(&mut self.series.w_max),
        );
        match &self.model {
            FlexModel::Off => {
                w_mid.fill(0.0);
                w_max.fill(0.0);
            }
            FlexModel::Chord(beam) => {
                self.fill_on(&DeflectionGrid::new(beam), &mut w_mid, &mut w_max)
            }
            FlexModel::Root(basis) => {
                self.fill_on(&DeflectionGrid::new(basis), &mut w_mid, &mut w_max)
            }
            FlexModel::Exact(plan) => {
                self.fill_on(&DeflectionGrid::new(&plan.basis), &mut w_mid, &mut w_max)
            }
        }
        (self.series.w_mid, self.series.w_max) = (w_mid, w_max);
    }

    /// The peak of |w_max| (10.2) over the samples (m, at s) from per-sample
    /// bounds (10.9), without filling the series; zero with the flexible
    /// link off; None if a coefficient is not finite.
    pub(crate) fn largest_deflection(&self) -> Option<Peak> {
        match &self.model {
            FlexModel::Off => Some(Peak::default()),
            FlexModel::Chord(beam) => self.largest_on(&DeflectionGrid::new(beam)),
            FlexModel::Root(basis) => self.largest_on(&DeflectionGrid::new(basis)),
            FlexModel::Exact(plan) => self.largest_on(&DeflectionGrid::new(&plan.basis)),
        }
    }

    /// [`Solution::largest_deflection`] on `grid`.
    fn largest_on<B: Basis + Clone>(&self, grid: &DeflectionGrid<B>) -> Option<Peak> {
        let mut largest = Largest::new(grid);
        let mut c = [0.0; MAX_BASIS];
        let c = &mut c[..self.model.basis().map_or(0, |b| b.basis_len())];
        for i in 0..self.series.len() {
            self.coefficients_into(i, c);
            if !c.iter().all(|v| v.is_finite()) {
                return None;
            }
            largest.offer(i, c);
        }
        Some(match largest.best() {
            Some((i, w)) if w != 0.0 => Peak {
                value: w.abs(),
                t: self.series.t[i],
            },
            _ => Peak::default(),
        })
    }

    /// w_mid and w_max of every sample on `grid`, m.
    fn fill_on<B: Basis + Clone>(
        &self,
        grid: &DeflectionGrid<B>,
        w_mid: &mut [f64],
        w_max: &mut [f64],
    ) {
        grid.fill(|i, c| self.coefficients_into(i, c), w_mid, w_max);
    }
}

#[cfg(test)]
mod tests {
    use super::Solution;

    #[test]
    fn the_first_sample_that_is_not_finite_is_named_by_column_and_time() {
        let mut sol = super::super::solve::solved(&crate::params::Params::default());
        assert_eq!(sol.first_non_finite(), None);
        let (i, t) = (700, sol.series.t[700]);
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let mut s: Solution = sol.clone();
            s.series.tau1_flex[i] = bad;
            assert_eq!(s.first_non_finite(), Some(("tau1_flex", t)), "{bad}");
        }
        // the first column of the output table that holds one wins
        sol.series.w_max[3] = f64::NAN;
        sol.series.tip_x[900] = f64::INFINITY;
        assert_eq!(
            sol.first_non_finite().map(|(k, _)| k),
            Some("tip_x"),
            "tip_x comes before w_max in the table"
        );
    }
}
