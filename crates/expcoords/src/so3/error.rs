//! Errors of the checked and batch functions.

use core::fmt;

/// Why one element was rejected.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Invalid<T> {
    /// Not a rotation matrix: determinant ≤ 0, or orthogonality defect above the tolerance.
    NotRotation {
        /// det(R).
        det: T,
        /// max|RᵀR − I|.
        defect: T,
        /// The tolerance that was exceeded (when det > 0).
        tol: T,
    },
    /// Not skew-symmetric within the tolerance.
    NotSkew {
        /// max|S + Sᵀ|/2.
        defect: T,
        /// The absolute bound it exceeded: tol·max|S|.
        bound: T,
    },
    /// An axis of zero length (no direction to rotate about).
    ZeroAxis,
}

/// The error of a checked batch function.
///
/// ```
/// use expcoords::so3::{batch, Error, Invalid};
/// let w = [[1.0f64, 0.0, 0.0]; 2];
/// let mut out = [[[0.0; 3]; 3]; 1];
/// assert_eq!(batch::exp(&w, &mut out), Err(Error::Length { input: 2, output: 1 }));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Error<T> {
    /// Input and output slices differ in length.
    Length {
        /// Number of input elements.
        input: usize,
        /// Number of output elements.
        output: usize,
    },
    /// Element `index` is invalid.
    Invalid {
        /// The first bad element.
        index: usize,
        /// What is wrong with it.
        reason: Invalid<T>,
    },
}

impl<T: fmt::Display> fmt::Display for Invalid<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Invalid::NotRotation { det, defect, tol } => write!(
                f,
                "not a rotation matrix: det = {det} (must be > 0), max|R^T R - I| = {defect} (tolerance {tol})"
            ),
            Invalid::NotSkew { defect, bound } => write!(
                f,
                "not skew-symmetric: max|S + S^T|/2 = {defect} exceeds {bound}"
            ),
            Invalid::ZeroAxis => write!(f, "axis has zero length"),
        }
    }
}

impl<T: fmt::Display> fmt::Display for Error<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Length { input, output } => {
                write!(f, "input has {input} elements but output has {output}")
            }
            Error::Invalid { index, reason } => write!(f, "element {index}: {reason}"),
        }
    }
}

impl<T: fmt::Debug + fmt::Display> std::error::Error for Error<T> {}
