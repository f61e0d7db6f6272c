//! The root moment's rates along the samples (docs/model.md (7.11)): the
//! runs of one contact state ([`ContactRuns`]) and the finite differences
//! of M_b within one run ([`rates`]), which the boundary shapes of the
//! shifting method take as coefficients (7.10).

use std::ops::Range;

/// The runs of one contact state along the samples (docs/model.md (7.11)):
/// a run is a maximal stretch of samples on which the contact force acts
/// (normal force > 0) or does not, and the finite differences of the root
/// moment never reach across two of them. Without surface damping the
/// force acts exactly while the tip is in contact (gap > 0); with it the
/// force also ends, with a kink, where `k d + c d'` reaches 0 before the gap
/// does, and it starts with a jump.
pub(crate) struct ContactRuns<'a> {
    /// The normal contact force of each sample, N (samples past its end
    /// count as without force).
    force_n: &'a [f64],
    /// Number of samples.
    len: usize,
    /// The run found last, `start..end`.
    run: Range<usize>,
}

impl<'a> ContactRuns<'a> {
    /// The runs of `len` samples with normal contact force `force_n` (N).
    pub(crate) fn new(force_n: &'a [f64], len: usize) -> Self {
        ContactRuns {
            force_n,
            len,
            run: 0..0,
        }
    }

    /// True where the contact force acts.
    fn flag(&self, i: usize) -> bool {
        self.force_n.get(i).is_some_and(|&f| f > 0.0)
    }

    /// The run that holds sample `i` (empty past the last sample). Walking
    /// the samples in order, each run is found once.
    #[inline]
    pub(crate) fn run_of(&mut self, i: usize) -> Range<usize> {
        if i >= self.len {
            return i..i;
        }
        if !self.run.contains(&i) {
            let state = self.flag(i);
            let mut start = i;
            while start > 0 && self.flag(start - 1) == state {
                start -= 1;
            }
            let mut end = i + 1;
            while end < self.len && self.flag(end) == state {
                end += 1;
            }
            self.run = start..end;
        }
        self.run.clone()
    }
}

/// `(M_b', M_b'')` (N·m/s, N·m/s²) at sample `i` of `m`, the root moment
/// (N·m) sampled with step `h` (s) over one run of one contact state
/// (docs/model.md (7.11)); the caller cuts `m` to the run
/// ([`ContactRuns`]), so that no stencil straddles a contact transition.
///
/// ```text
/// inside:          M' = (M[i+1] − M[i−1]) / 2h,     M'' = (M[i+1] − 2M[i] + M[i−1]) / h²
/// first sample:    M' = (−3M[0] + 4M[1] − M[2]) / 2h, M'' = (2M[0] − 5M[1] + 4M[2] − M[3]) / h²
/// last sample:     the same, mirrored
/// 3 samples:       M' as above, M'' = (M[0] − 2M[1] + M[2]) / h² on all three
/// 2 samples:       M' = (M[1] − M[0]) / h, M'' = 0
/// 1 sample:        M' = M'' = 0
/// ```
#[inline]
pub(crate) fn rates(m: &[f64], i: usize, h: f64) -> (f64, f64) {
    let n = m.len();
    if i >= n || n < 2 {
        return (0.0, 0.0);
    }
    if n == 2 {
        return ((m[1] - m[0]) / h, 0.0);
    }
    let hh = h * h;
    let k = n - 1;
    let rate = if i == 0 {
        (-3.0 * m[0] + 4.0 * m[1] - m[2]) / (2.0 * h)
    } else if i == k {
        (3.0 * m[k] - 4.0 * m[k - 1] + m[k - 2]) / (2.0 * h)
    } else {
        (m[i + 1] - m[i - 1]) / (2.0 * h)
    };
    let curvature = if n == 3 {
        (m[0] - 2.0 * m[1] + m[2]) / hh
    } else if i == 0 {
        (2.0 * m[0] - 5.0 * m[1] + 4.0 * m[2] - m[3]) / hh
    } else if i == k {
        (2.0 * m[k] - 5.0 * m[k - 1] + 4.0 * m[k - 2] - m[k - 3]) / hh
    } else {
        (m[i + 1] - 2.0 * m[i] + m[i - 1]) / hh
    };
    (rate, curvature)
}

#[cfg(test)]
mod tests {
    use super::{rates, ContactRuns};

    /// The rates of every sample of `m`, piecewise over the runs of `flags`,
    /// as the pass takes them.
    fn piecewise(m: &[f64], flags: &[bool], h: f64) -> Vec<(f64, f64)> {
        let force = forces(flags);
        let mut runs = ContactRuns::new(&force, m.len());
        (0..m.len())
            .map(|i| {
                let run = runs.run_of(i);
                rates(&m[run.clone()], i - run.start, h)
            })
            .collect()
    }

    /// A normal force of 1 N where `flags` is set, else 0.
    fn forces(flags: &[bool]) -> Vec<f64> {
        flags.iter().map(|&f| if f { 1.0 } else { 0.0 }).collect()
    }

    fn close(a: (f64, f64), b: (f64, f64), what: &str) {
        assert!((a.0 - b.0).abs() < 1e-9, "{what}: M' {} vs {}", a.0, b.0);
        assert!((a.1 - b.1).abs() < 1e-7, "{what}: M'' {} vs {}", a.1, b.1);
    }

    #[test]
    fn rates_are_exact_for_quadratics_inside_each_run_and_at_its_ends() {
        let h = 0.1;
        // two quadratics, one per run, joined with a kink: 0..5 out of
        // contact, 5..12 in contact
        let q = |t: f64, i: usize| {
            if i < 5 {
                (2.0 - 3.0 * t + 5.0 * t * t, -3.0 + 10.0 * t, 10.0)
            } else {
                (1.0 + 7.0 * t - 4.0 * t * t, 7.0 - 8.0 * t, -8.0)
            }
        };
        let flags: Vec<bool> = (0..12).map(|i| i >= 5).collect();
        let m: Vec<f64> = (0..12).map(|i| q(i as f64 * h, i).0).collect();
        for (i, r) in piecewise(&m, &flags, h).into_iter().enumerate() {
            let (_, d1, d2) = q(i as f64 * h, i);
            close(r, (d1, d2), &format!("sample {i}"));
        }
    }

    #[test]
    fn no_stencil_reads_across_a_contact_transition() {
        // a root moment with a kink at the transition: the rates on either
        // side are the one-sided ones of that side's smooth piece alone
        let h = 0.01;
        let flags: Vec<bool> = (0..20).map(|i| i < 9).collect();
        let left = |t: f64| (3.0 * t).sin();
        let right = |t: f64| (3.0f64 * 0.09).sin() + 40.0 * (t - 0.09) * (t - 0.09) - 5.0 * t;
        let m: Vec<f64> = (0..20)
            .map(|i| {
                let t = i as f64 * h;
                if i < 9 {
                    left(t)
                } else {
                    right(t)
                }
            })
            .collect();
        let got = piecewise(&m, &flags, h);
        // the smooth pieces alone, each one run
        let ones_left: Vec<f64> = (0..9).map(|i| left(i as f64 * h)).collect();
        let ones_right: Vec<f64> = (9..20).map(|i| right(i as f64 * h)).collect();
        close(got[8], rates(&ones_left, 8, h), "last of the first run");
        close(got[9], rates(&ones_right, 0, h), "first of the second run");
        close(
            got[10],
            rates(&ones_right, 1, h),
            "second of the second run",
        );
        // and they are the one-sided stencils of (7.11)
        let m2 = &m[9..];
        let one_sided = (
            (-3.0 * m2[0] + 4.0 * m2[1] - m2[2]) / (2.0 * h),
            (2.0 * m2[0] - 5.0 * m2[1] + 4.0 * m2[2] - m2[3]) / (h * h),
        );
        close(got[9], one_sided, "one-sided");
        // changing the other side changes nothing
        let mut other = m.clone();
        for v in &mut other[..9] {
            *v += 100.0;
        }
        let moved = piecewise(&other, &flags, h);
        for i in 9..20 {
            assert_eq!(moved[i], got[i], "sample {i}");
        }
    }

    #[test]
    fn short_runs_take_the_stencils_of_7_11() {
        let h = 0.5;
        // runs of 1, 2, 3 and 4 samples
        let flags = [
            true, false, false, true, true, true, false, false, false, false,
        ];
        let m = [7.0, 1.0, 4.0, 2.0, 3.0, 6.0, 1.0, 4.0, 9.0, 16.0];
        let got = piecewise(&m, &flags, h);
        // one sample: no rates
        assert_eq!(got[0], (0.0, 0.0));
        // two: the first difference, no curvature
        assert_eq!(got[1], ((4.0 - 1.0) / h, 0.0));
        assert_eq!(got[2], ((4.0 - 1.0) / h, 0.0));
        // three: one-sided and central first differences, one curvature
        let curvature = (2.0 - 2.0 * 3.0 + 6.0) / (h * h);
        close(
            got[3],
            ((-3.0 * 2.0 + 4.0 * 3.0 - 6.0) / (2.0 * h), curvature),
            "3 a",
        );
        close(got[4], ((6.0 - 2.0) / (2.0 * h), curvature), "3 b");
        close(
            got[5],
            ((3.0 * 6.0 - 4.0 * 3.0 + 2.0) / (2.0 * h), curvature),
            "3 c",
        );
        // four samples of (t + 1)², t = i h / h: M' = 2(i + 1)/h, M'' = 2/h²
        for (j, i) in (6..10).enumerate() {
            close(got[i], (2.0 * (j as f64 + 1.0) / h, 2.0 / (h * h)), "4");
        }
        // quadratics are exact on three samples too
        let q: Vec<f64> = (0..3).map(|i| (i as f64 * h).powi(2)).collect();
        for i in 0..3 {
            close(rates(&q, i, h), (2.0 * i as f64 * h, 2.0), "quadratic on 3");
        }
        // past the end, and on nothing
        assert_eq!(rates(&m[..3], 3, h), (0.0, 0.0));
        assert_eq!(rates(&[], 0, h), (0.0, 0.0));
    }

    #[test]
    fn the_runs_are_found_in_any_order() {
        let force = forces(&[false, false, true, true, true, false]);
        let mut runs = ContactRuns::new(&force, 6);
        assert_eq!(runs.run_of(3), 2..5);
        assert_eq!(runs.run_of(0), 0..2);
        assert_eq!(runs.run_of(5), 5..6);
        assert_eq!(runs.run_of(4), 2..5);
        assert_eq!(runs.run_of(6), 6..6);
        // forces shorter than the samples: none beyond them
        let mut short = ContactRuns::new(&force[..3], 5);
        assert_eq!(short.run_of(2), 2..3);
        assert_eq!(short.run_of(4), 3..5);
        // a force that falls to 0 (or below) ends its run
        let mut clamped = ContactRuns::new(&[2.0, 1.0, 0.0, -0.0, 3.0], 5);
        assert_eq!(clamped.run_of(0), 0..2);
        assert_eq!(clamped.run_of(3), 2..4);
        assert_eq!(clamped.run_of(4), 4..5);
    }
}
