//! Sines and cosines cheaper than a library call where the angle is small.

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
