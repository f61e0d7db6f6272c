//! The eigenvalue solvers of the engine, each bounded: a matrix that is not
//! finite is refused before it is decomposed (an eigen solver can iterate on
//! it for ever), and the QR iterations stop after [`MAX_SWEEPS_PER_ROW`]
//! per row of the matrix with a typed failure.

use nalgebra::{Complex, DMatrix, Schur, SymmetricEigen};

/// QR (Francis) iterations allowed per row of the matrix: LAPACK allows 30;
/// a matrix of the engine (at most 68 rows) that needs more is not one the
/// solve can trust.
pub(crate) const MAX_SWEEPS_PER_ROW: usize = 100;

/// Why an eigenvalue problem of the engine could not be solved.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum EigenError {
    /// The matrix has an entry that is not finite: the parameters are
    /// beyond what f64 carries.
    #[error("the {what} matrix is not finite")]
    NotFinite {
        /// Which matrix, in words.
        what: &'static str,
    },
    /// The QR iterations did not converge within their limit.
    #[error("the eigenvalues of the {what} matrix did not converge in {iterations} iterations")]
    NoConvergence {
        /// Which matrix, in words.
        what: &'static str,
        /// The limit that was reached.
        iterations: usize,
    },
    /// A matrix that must be inverted is singular.
    #[error("the {what} matrix is singular")]
    Singular {
        /// Which matrix, in words.
        what: &'static str,
    },
    /// The mass matrix of a generalised problem is not positive definite.
    #[error("the {what} mass matrix is not positive definite")]
    NotPositiveDefinite {
        /// Which problem, in words.
        what: &'static str,
    },
}

/// The iteration limit for an `n`-row matrix.
fn limit(n: usize) -> usize {
    MAX_SWEEPS_PER_ROW * n.max(1)
}

/// `Err(NotFinite)` unless every entry of `m` is finite.
pub(crate) fn finite(m: &DMatrix<f64>, what: &'static str) -> Result<(), EigenError> {
    if m.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(EigenError::NotFinite { what })
    }
}

/// The eigenvalues of the real square matrix `m` (the `what` matrix, for
/// the error), by a bounded Schur decomposition.
pub(crate) fn complex_eigenvalues(
    m: &DMatrix<f64>,
    what: &'static str,
) -> Result<Vec<Complex<f64>>, EigenError> {
    finite(m, what)?;
    let iterations = limit(m.nrows());
    let schur = Schur::try_new(m.clone(), f64::EPSILON, iterations)
        .ok_or(EigenError::NoConvergence { what, iterations })?;
    Ok(schur.complex_eigenvalues().iter().copied().collect())
}

/// The eigen-decomposition of the real symmetric matrix `m`, bounded.
pub(crate) fn symmetric(
    m: DMatrix<f64>,
    what: &'static str,
) -> Result<SymmetricEigen<f64, nalgebra::Dyn>, EigenError> {
    finite(&m, what)?;
    let iterations = limit(m.nrows());
    SymmetricEigen::try_new(m, f64::EPSILON, iterations)
        .ok_or(EigenError::NoConvergence { what, iterations })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_matrix_that_is_not_finite_is_refused_before_it_is_decomposed() {
        let mut m = DMatrix::<f64>::identity(4, 4);
        m[(1, 2)] = f64::INFINITY;
        assert_eq!(
            complex_eigenvalues(&m, "test"),
            Err(EigenError::NotFinite { what: "test" })
        );
        m[(1, 2)] = f64::NAN;
        assert!(matches!(
            symmetric(m, "test"),
            Err(EigenError::NotFinite { .. })
        ));
    }

    #[test]
    fn the_bounded_solvers_find_known_eigenvalues() {
        // a rotation by 90° and a scaling: ±i and 2, 3
        let m = DMatrix::from_row_slice(2, 2, &[0.0, -1.0, 1.0, 0.0]);
        let mut l = complex_eigenvalues(&m, "test").expect("converges");
        l.sort_by(|a, b| a.im.total_cmp(&b.im));
        assert!((l[0] - Complex::new(0.0, -1.0)).norm() < 1e-15);
        let s = symmetric(DMatrix::from_diagonal_element(3, 3, 2.0), "test").expect("converges");
        assert!(s.eigenvalues.iter().all(|x| (x - 2.0).abs() < 1e-15));
    }
}
