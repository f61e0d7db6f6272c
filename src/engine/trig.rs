//! Sines and cosines near an angle whose sine and cosine are known: a speed
//! device (the README's speed section gives what it saves). The library's
//! `sin_cos` costs about 20 ns where its result is waited for; turning a known
//! pair by a small angle is a few multiply-adds.

/// Largest |d| (rad) that [`turn`] takes: its series then leave out less
/// than 1e-20.
pub(crate) const MAX_TURN: f64 = 0.4;

/// 1/((2k+2)(2k+3)) and 1/((2k+1)(2k+2)), k = 0..8: the ratios of
/// successive terms of the sine and cosine series.
const SIN_FACTORS: [f64; 8] = factors(2.0);
const COS_FACTORS: [f64; 8] = factors(1.0);

const fn factors(first: f64) -> [f64; 8] {
    let mut f = [0.0; 8];
    let mut k = 0;
    while k < 8 {
        let m = first + 2.0 * k as f64;
        f[k] = 1.0 / (m * (m + 1.0));
        k += 1;
    }
    f
}

/// `(sin(a + d), cos(a + d))` from `(sin a, cos a)` and `|d| ≤ MAX_TURN`, by
/// the angle-addition formulas with sin d and cos d from their Taylor series
/// (the first terms left out, d¹⁹/19! and d¹⁸/18!, are below 1e-20 there).
pub(crate) fn turn((sin_a, cos_a): (f64, f64), d: f64) -> (f64, f64) {
    let x = d * d;
    // nested Horner forms of Σ (−1)^k d^(2k+1)/(2k+1)! and Σ (−1)^k d^(2k)/(2k)!:
    // sin d = d (1 − x/(2·3) (1 − x/(4·5) (…))), cos d = 1 − x/(1·2) (1 − x/(3·4) (…))
    let (mut sin_d, mut cos_d) = (1.0, 1.0);
    for k in (0..8).rev() {
        sin_d = 1.0 - x * SIN_FACTORS[k] * sin_d;
        cos_d = 1.0 - x * COS_FACTORS[k] * cos_d;
    }
    let sin_d = d * sin_d;
    (sin_a * cos_d + cos_a * sin_d, cos_a * cos_d - sin_a * sin_d)
}

/// sin and cos of every angle of `theta`, a series that moves smoothly from
/// sample to sample: the library's value at an anchor sample, and every
/// following one turned from that anchor (each turn independent of the one
/// before, so they overlap) while it stays within [`MAX_TURN`] and
/// [`ANCHOR_EVERY`] samples of it.
pub(crate) fn sin_cos_along(theta: &[f64], out: &mut Vec<(f64, f64)>) {
    out.clear();
    // the anchor's angle, its sine and cosine, and its sample
    let mut anchor: Option<(f64, (f64, f64), usize)> = None;
    for (i, &t) in theta.iter().enumerate() {
        match anchor {
            Some((a, trig, at)) if i - at < ANCHOR_EVERY && (t - a).abs() <= MAX_TURN => {
                out.push(turn(trig, t - a));
            }
            _ => {
                let trig = t.sin_cos();
                anchor = Some((t, trig, i));
                out.push(trig);
            }
        }
    }
}

/// Samples between exact values in [`sin_cos_along`].
pub(crate) const ANCHOR_EVERY: usize = 32;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_turn_is_the_library_value_to_rounding() {
        for i in 0..2000 {
            let a = -7.0 + i as f64 * 0.0071;
            for &d in &[0.0, 1e-9, -3e-4, 0.05, -0.2, 0.399, -MAX_TURN] {
                let (s, c) = turn(a.sin_cos(), d);
                let (es, ec) = (a + d).sin_cos();
                // a + d itself rounds by up to 4.4e-16 here
                assert!(
                    (s - es).abs() < 1e-15 && (c - ec).abs() < 1e-15,
                    "a {a} d {d}"
                );
            }
        }
    }

    #[test]
    fn along_a_series_every_value_is_within_rounding() {
        // smooth, fast, and with a jump: the anchors follow
        let theta: Vec<f64> = (0..5000)
            .map(|i| {
                let t = i as f64 * 1e-3;
                3.0 * (2.0 * t).sin() + 0.2 * t * t + if i > 3000 { 1.0 } else { 0.0 }
            })
            .collect();
        let mut out = Vec::new();
        sin_cos_along(&theta, &mut out);
        assert_eq!(out.len(), theta.len());
        for (t, (s, c)) in theta.iter().zip(&out) {
            let (es, ec) = t.sin_cos();
            assert!((s - es).abs() < 2e-15 && (c - ec).abs() < 2e-15, "{t}");
        }
    }
}
