//! Gauss–Legendre quadrature: the integrals of the hub-on-root basis
//! (docs/model.md §13) and the unit tests' integrals.

/// Nodes and weights of the `n`-point Gauss–Legendre rule on `[a, b]`
/// (exact for polynomials of degree up to 2n − 1).
pub fn gauss_legendre(n: usize, a: f64, b: f64) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(n);
    let (mid, half) = ((a + b) / 2.0, (b - a) / 2.0);
    for i in 0..n {
        // Newton on P_n from the Chebyshev-like first guess.
        let mut x = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 1.0;
        for _ in 0..100 {
            let (p, d) = legendre(n, x);
            dp = d;
            let dx = p / d;
            x -= dx;
            // quadratic convergence: once the step is at rounding level
            // (|x| <= 1) the next would change nothing
            if dx.abs() <= 4.0 * f64::EPSILON {
                break;
            }
        }
        let (_, d) = legendre(n, x);
        if d.is_finite() {
            dp = d;
        }
        let w = 2.0 / ((1.0 - x * x) * dp * dp);
        out.push((mid + half * x, half * w));
    }
    out
}

/// `P_n(x)` and `P_n'(x)` by the three-term recurrence.
fn legendre(n: usize, x: f64) -> (f64, f64) {
    let (mut p0, mut p1) = (1.0, x);
    if n == 0 {
        return (1.0, 0.0);
    }
    for k in 2..=n {
        let kf = k as f64;
        let p2 = ((2.0 * kf - 1.0) * x * p1 - (kf - 1.0) * p0) / kf;
        p0 = p1;
        p1 = p2;
    }
    let nf = n as f64;
    (p1, nf * (x * p1 - p0) / (x * x - 1.0))
}

/// ∫ₐᵇ f(x) dx by an `n`-point Gauss rule.
#[cfg(test)]
pub fn integrate(n: usize, a: f64, b: f64, f: impl Fn(f64) -> f64) -> f64 {
    gauss_legendre(n, a, b).iter().map(|&(x, w)| w * f(x)).sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_for_polynomials_and_good_for_sines() {
        // ∫0^2 x^9 = 2^10/10
        let v = integrate(5, 0.0, 2.0, |x| x.powi(9));
        assert!((v - 102.4).abs() < 1e-11, "{v}");
        let s = integrate(40, 0.0, std::f64::consts::PI, f64::sin);
        assert!((s - 2.0).abs() < 1e-14);
    }
}
