//! Reductions over a series written with four independent accumulators, so
//! that no chain of dependent operations runs the length of the series and
//! the compiler can vectorise them.

/// Accumulators per reduction.
const LANES: usize = 4;

/// The largest |y| and the index of its first occurrence ((0, None) when
/// no |y| exceeds 0; NaN is passed over).
pub fn max_abs_at(y: &[f64]) -> (f64, Option<usize>) {
    let mut m = [0.0f64; LANES];
    let mut at = [usize::MAX; LANES];
    let chunks = y.chunks_exact(LANES);
    let rest = chunks.remainder();
    for (c, chunk) in chunks.enumerate() {
        for k in 0..LANES {
            let a = chunk[k].abs();
            // strictly greater: each lane keeps its first occurrence
            if a > m[k] {
                m[k] = a;
                at[k] = c * LANES + k;
            }
        }
    }
    let base = y.len() - rest.len();
    for (i, v) in rest.iter().enumerate() {
        let a = v.abs();
        if a > m[0] {
            m[0] = a;
            at[0] = base + i;
        }
    }
    // the largest value; among equal ones the earliest index
    let mut best = (0.0, usize::MAX);
    for k in 0..LANES {
        if m[k] > best.0 || (m[k] == best.0 && at[k] < best.1) {
            best = (m[k], at[k]);
        }
    }
    (best.0, (best.1 != usize::MAX).then_some(best.1))
}

/// The smallest element (+∞ for an empty series; NaN is passed over).
pub fn min(y: &[f64]) -> f64 {
    fold4(y, f64::INFINITY, |m, v| if v < m { v } else { m })
}

/// The largest |a − b| over pairs (0 for empty series).
pub fn max_abs_diff(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let mut m = [0.0f64; LANES];
    let (ca, cb) = (a.chunks_exact(LANES), b.chunks_exact(LANES));
    let (ra, rb) = (ca.remainder(), cb.remainder());
    for (x, y) in ca.zip(cb) {
        for k in 0..LANES {
            let d = (x[k] - y[k]).abs();
            m[k] = if d > m[k] { d } else { m[k] };
        }
    }
    for (x, y) in ra.iter().zip(rb) {
        let d = (x - y).abs();
        m[0] = if d > m[0] { d } else { m[0] };
    }
    combine(m, |p, q| if q > p { q } else { p })
}

/// True when no element is infinite or NaN: x·0 is 0 for finite x and NaN
/// otherwise, so the sum of x·0 is 0 exactly when all are finite.
pub fn all_finite(y: &[f64]) -> bool {
    fold4(y, 0.0, |acc, v| acc + v * 0.0) == 0.0
}

fn fold4(y: &[f64], init: f64, f: impl Fn(f64, f64) -> f64 + Copy) -> f64 {
    let mut m = [init; LANES];
    let chunks = y.chunks_exact(LANES);
    let rest = chunks.remainder();
    for c in chunks {
        for k in 0..LANES {
            m[k] = f(m[k], c[k]);
        }
    }
    for &v in rest {
        m[0] = f(m[0], v);
    }
    combine(m, f)
}

fn combine(m: [f64; LANES], f: impl Fn(f64, f64) -> f64) -> f64 {
    f(f(m[0], m[1]), f(m[2], m[3]))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reductions_match_the_plain_loops() {
        for n in 0..23 {
            let y: Vec<f64> = (0..n).map(|i| ((i * 37 % 11) as f64 - 5.0) * 0.7).collect();
            let z: Vec<f64> = (0..n).map(|i| (i as f64).sin()).collect();
            let plain_max = y.iter().fold(0.0, |m: f64, v| m.max(v.abs()));
            let plain_min = y.iter().fold(f64::INFINITY, |m: f64, &v| m.min(v));
            let plain_diff = y
                .iter()
                .zip(&z)
                .fold(0.0, |m: f64, (a, b)| m.max((a - b).abs()));
            let first = y
                .iter()
                .position(|v| v.abs() == plain_max && plain_max > 0.0);
            assert_eq!(max_abs_at(&y), (plain_max, first), "n = {n}");
            assert_eq!(min(&y), plain_min, "n = {n}");
            assert_eq!(max_abs_diff(&y, &z), plain_diff, "n = {n}");
            assert!(all_finite(&y));
        }
        let mut y = vec![1.0; 9];
        y[6] = f64::NAN;
        assert!(!all_finite(&y));
        assert_eq!(max_abs_at(&y), (1.0, Some(0)));
        y[6] = f64::NEG_INFINITY;
        assert!(!all_finite(&y));
        assert_eq!(max_abs_at(&y), (f64::INFINITY, Some(6)));
        assert_eq!(min(&y), f64::NEG_INFINITY);
    }
}
