//! Sines and cosines cheaper than a library call: [`sin_cos`] for any angle,
//! [`sin_cos_along`] for the samples of a smooth motion, [`small_sin_cos`]
//! and [`short_sin_cos`] for short steps.

use std::f64::consts::FRAC_2_PI;

/// π/2 in three parts (fdlibm's `pio2_1`, `pio2_2`, `pio2_2t`, by their
/// bits): the first
/// two have 33 significant bits, so their products with a quadrant count
/// below 2²⁰ are exact.
const PIO2_1: f64 = f64::from_bits(0x3FF9_21FB_5440_0000);
const PIO2_2: f64 = f64::from_bits(0x3DD0_B461_1A60_0000);
const PIO2_2T: f64 = f64::from_bits(0x3BA3_198A_2E03_7073);

/// Angles up to this size (rad) take the fast path; larger ones (and
/// non-finite ones) go to the library.
const FAST_LIMIT: f64 = 1.0e5;

/// `(sin x, cos x)` within about one unit in the last place of the library's
/// values, at a third of the cost: quadrant reduction by a three-part π/2,
/// then fdlibm's kernel polynomials on |r| <= π/4. Beyond ±1e5 rad, and for
/// non-finite `x`, it is the library's `sin_cos`.
pub fn sin_cos(x: f64) -> (f64, f64) {
    if in_fast_range(x) {
        reduced_sin_cos(x)
    } else {
        x.sin_cos()
    }
}

/// Samples between exact evaluations in [`sin_cos_along`].
const RESYNC: usize = 32;

/// [`sin_cos`] of a slowly varying sequence `x` (the samples of a smooth
/// motion) into `sin` and `cos`: exact at every 32nd sample and turned on
/// from there by the small difference between neighbours (a short series
/// and an angle addition, far cheaper than a full evaluation). The
/// differences of neighbouring doubles are exact, so only the turning's
/// rounding adds up: below 1e-14 over the 31 steps. A step over 0.05 rad is
/// evaluated in full instead.
pub fn sin_cos_along(x: &[f64], sin: &mut [f64], cos: &mut [f64]) {
    let n = x.len();
    let (sin, cos) = (&mut sin[..n], &mut cos[..n]);
    let blocks = x
        .chunks(RESYNC)
        .zip(sin.chunks_mut(RESYNC).zip(cos.chunks_mut(RESYNC)));
    for (xb, (sb, cb)) in blocks {
        let Some(&first) = xb.first() else { continue };
        let (mut s, mut c) = sin_cos(first);
        sb[0] = s;
        cb[0] = c;
        for i in 1..xb.len().min(sb.len()).min(cb.len()) {
            let d = xb[i] - xb[i - 1];
            (s, c) = if d.abs() <= 0.05 {
                let (sd, cd) = short_sin_cos(d);
                (s * cd + c * sd, c * cd - s * sd)
            } else {
                sin_cos(xb[i])
            };
            sb[i] = s;
            cb[i] = c;
        }
    }
}

/// `(sin d, cos d)` for |d| <= 0.05 (errors below 1e-17): the series to d⁷
/// and d⁸, grouped for a short dependency chain.
#[inline]
pub fn short_sin_cos(d: f64) -> (f64, f64) {
    let d2 = d * d;
    let d4 = d2 * d2;
    let s = d + (d2 * d) * ((d2 * (1.0 / 120.0) - 1.0 / 6.0) - d4 * (1.0 / 5040.0));
    let c = (1.0 - 0.5 * d2) + d4 * ((1.0 / 24.0 - d2 * (1.0 / 720.0)) + d4 * (1.0 / 40320.0));
    (s, c)
}

/// Finite and within ±[`FAST_LIMIT`] (false for NaN).
#[inline]
fn in_fast_range(x: f64) -> bool {
    x.abs() <= FAST_LIMIT
}

/// The fast path of [`sin_cos`] for |x| <= 1e5 rad, without a branch.
#[inline(always)]
pub(crate) fn reduced_sin_cos(x: f64) -> (f64, f64) {
    // nearest integer k to x·2/π: adding 1.5·2⁵² rounds to an integer, whose
    // low bits are then the low bits of the sum's mantissa
    const ROUND: f64 = 6_755_399_441_055_744.0;
    let t = x * FRAC_2_PI + ROUND;
    let quadrant = t.to_bits() & 3;
    let k = t - ROUND;
    // r = x − kπ/2 as a head and a tail: x − k·PIO2_1 and k·PIO2_2 are
    // exact (|k| <= 2¹⁷), the rounding of their difference is recovered exactly
    let r1 = x - k * PIO2_1;
    let w = k * PIO2_2;
    let head = r1 - w;
    let tail = ((r1 - head) - w) - k * PIO2_2T;
    let (s, c) = kernel_sin_cos(head, tail);
    // quadrant 0: (s, c), 1: (c, −s), 2: (−s, −c), 3: (−c, s), by bits
    let swap = (quadrant & 1).wrapping_neg();
    let (sb, cb) = (s.to_bits(), c.to_bits());
    let sin = (sb & !swap) | (cb & swap);
    let cos = (cb & !swap) | (sb & swap);
    let sign_sin = (quadrant & 2) << 62;
    let sign_cos = ((quadrant + 1) & 2) << 62;
    (
        f64::from_bits(sin ^ sign_sin),
        f64::from_bits(cos ^ sign_cos),
    )
}

/// fdlibm's `__kernel_sin` and `__kernel_cos` (coefficients by their bits)
/// for `r + tail` with
/// |r| <= π/4 and |tail| below half an ulp of r (errors below one ulp).
#[inline(always)]
fn kernel_sin_cos(r: f64, tail: f64) -> (f64, f64) {
    const S1: f64 = f64::from_bits(0xBFC5_5555_5555_5549);
    const S2: f64 = f64::from_bits(0x3F81_1111_1110_F8A6);
    const S3: f64 = f64::from_bits(0xBF2A_01A0_19C1_61D5);
    const S4: f64 = f64::from_bits(0x3EC7_1DE3_57B1_FE7D);
    const S5: f64 = f64::from_bits(0xBE5A_E5E6_8A2B_9CEB);
    const S6: f64 = f64::from_bits(0x3DE5_D93A_5ACF_D57C);
    const C1: f64 = f64::from_bits(0x3FA5_5555_5555_554C);
    const C2: f64 = f64::from_bits(0xBF56_C16C_16C1_5177);
    const C3: f64 = f64::from_bits(0x3EFA_01A0_19CB_1590);
    const C4: f64 = f64::from_bits(0xBE92_7E4F_809C_52AD);
    const C5: f64 = f64::from_bits(0x3E21_EE9E_BDB4_B1C4);
    const C6: f64 = f64::from_bits(0xBDA8_FAE9_BE88_38D4);
    let z = r * r;
    let v = z * r;
    let ps = S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)));
    let sin = r - ((z * (0.5 * tail - v * ps) - tail) - v * S1);
    let pc = z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))));
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    let cos = w + (((1.0 - w) - hz) + (z * pc - r * tail));
    (sin, cos)
}

/// `(sin a, cos a)` for |a| <= 0.4 by Taylor polynomials (error < 1e-16):
/// cheaper than a library call, used for short steps from a grid point.
pub fn small_sin_cos(a: f64) -> (f64, f64) {
    // Horner in a², coefficients 1/(2k+1)! and 1/(2k)! (multiplications only)
    const S: [f64; 7] = [
        1.0,
        -1.0 / 6.0,
        1.0 / 120.0,
        -1.0 / 5040.0,
        1.0 / 362_880.0,
        -1.0 / 39_916_800.0,
        1.0 / 6_227_020_800.0,
    ];
    const C: [f64; 7] = [
        1.0,
        -0.5,
        1.0 / 24.0,
        -1.0 / 720.0,
        1.0 / 40_320.0,
        -1.0 / 3_628_800.0,
        1.0 / 479_001_600.0,
    ];
    let a2 = a * a;
    let (mut s, mut c) = (S[6], C[6]);
    for k in (0..6).rev() {
        s = s * a2 + S[k];
        c = c * a2 + C[k];
    }
    (a * s, c)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Distance in units in the last place between two finite doubles.
    fn ulps(a: f64, b: f64) -> u64 {
        if a == b {
            return 0;
        }
        let key = |x: f64| {
            let bits = x.to_bits() as i64;
            if bits < 0 {
                i64::MIN - bits
            } else {
                bits
            }
        };
        key(a).abs_diff(key(b))
    }

    #[test]
    fn sin_cos_is_within_an_ulp_of_the_library() {
        let mut worst = 0;
        // a fine sweep over the range of joint angles, the quadrant borders,
        // and a coarse one out to the fast path's limit and past it
        let fine = (-200_000..=200_000).map(|k| f64::from(k) * 1e-4);
        let borders = (-400..=400).flat_map(|k| {
            let b = f64::from(k) * std::f64::consts::FRAC_PI_2;
            [b, b.next_up(), b.next_down(), b + 1e-9, b - 1e-9]
        });
        let coarse = (-2_000..=2_000).map(|k| f64::from(k) * 53.7);
        for x in fine.chain(borders).chain(coarse) {
            let (s, c) = sin_cos(x);
            let (es, ec) = x.sin_cos();
            // near a zero of sin or cos the value is tiny: compare absolutely
            let ds = if es.abs() < 1e-3 {
                ((s - es).abs() <= 2.3e-16) as u64 ^ 1
            } else {
                ulps(s, es)
            };
            let dc = if ec.abs() < 1e-3 {
                ((c - ec).abs() <= 2.3e-16) as u64 ^ 1
            } else {
                ulps(c, ec)
            };
            assert!(ds <= 1 && dc <= 1, "x = {x}: ({s}, {c}) vs ({es}, {ec})");
            worst = worst.max(ds).max(dc);
        }
        assert!(worst <= 1);
        for x in [0.0, -0.0, 1e-300, 2e5, -3e7, 1e300] {
            let (s, c) = sin_cos(x);
            let (es, ec) = x.sin_cos();
            assert!(ulps(s, es) <= 1 && ulps(c, ec) <= 1, "x = {x}");
        }
        let (s, c) = sin_cos(f64::NAN);
        assert!(s.is_nan() && c.is_nan());
        assert!(sin_cos(f64::INFINITY).0.is_nan());
    }

    #[test]
    fn turning_along_a_smooth_motion_stays_within_1e_14() {
        // a motion like the joints' (a cycloid of 1.2 rad over 2001 samples),
        // a fast one, and one with jumps over the series' range
        let smooth: Vec<f64> = (0..2001)
            .map(|i| {
                let s = f64::from(i) / 2000.0;
                0.3 + 1.2 * (s - (std::f64::consts::TAU * s).sin() / std::f64::consts::TAU)
            })
            .collect();
        let fast: Vec<f64> = (0..500).map(|i| -40.0 + 0.049 * f64::from(i)).collect();
        let jumps: Vec<f64> = (0..300).map(|i| f64::from(i * i) * 0.01).collect();
        for x in [smooth, fast, jumps] {
            let (mut s, mut c) = (vec![0.0; x.len()], vec![0.0; x.len()]);
            sin_cos_along(&x, &mut s, &mut c);
            for (i, &v) in x.iter().enumerate() {
                let (es, ec) = v.sin_cos();
                assert!(
                    (s[i] - es).abs() < 1e-14 && (c[i] - ec).abs() < 1e-14,
                    "x[{i}] = {v}: ({}, {}) vs ({es}, {ec})",
                    s[i],
                    c[i]
                );
                if i % RESYNC == 0 {
                    assert_eq!((s[i], c[i]), sin_cos(v));
                }
            }
        }
        for k in -100..=100 {
            let d = f64::from(k) * 0.0005;
            let (s, c) = short_sin_cos(d);
            // within two units in the last place of the library's values
            assert!(
                (s - d.sin()).abs() <= 2.3e-16 * d.abs() && (c - d.cos()).abs() <= 2.3e-16,
                "d = {d}"
            );
        }
    }

    #[test]
    fn small_angle_sin_cos_is_exact_to_rounding() {
        for k in -400..=400 {
            let a = k as f64 * 0.001;
            let (s, c) = small_sin_cos(a);
            assert!((s - a.sin()).abs() <= 2.5e-16 * a.abs());
            assert!((c - a.cos()).abs() < 2e-16);
        }
    }
}
