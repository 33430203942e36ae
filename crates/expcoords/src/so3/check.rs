//! Is this a rotation? Diagnostics and the validated log.

use super::{Invalid, Mat3, Vec3, log, nearest_rotation};
use crate::linalg::{cross, dot, finite};
use crate::{Check, Real};

/// How far a matrix is from SO(3).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Diagnostics<T> {
    /// Orthogonality defect max|RᵀR − I| over all entries (0 for an exact rotation).
    pub defect: T,
    /// det(R) (+1 for a rotation, −1 for a reflection, 0 when singular).
    pub det: T,
}

/// The orthogonality defect max|RᵀR − I| and det(R) of `r`; both NaN if any entry is not finite.
///
/// ```
/// use expcoords::so3::{diagnostics, exp};
/// let d = diagnostics(&exp(&[0.3f64, -0.1, 2.0]));
/// assert!(d.defect < 4.0 * f64::EPSILON && (d.det - 1.0).abs() < 4.0 * f64::EPSILON);
/// let flip = diagnostics(&[[-1.0f64, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
/// assert_eq!((flip.defect, flip.det), (0.0, -1.0));
/// ```
pub fn diagnostics<T: Real>(r: &Mat3<T>) -> Diagnostics<T> {
    if !finite(r) {
        return Diagnostics {
            defect: T::NAN,
            det: T::NAN,
        };
    }
    let (defect, det) = defect_det(r);
    Diagnostics { defect, det }
}

/// max|RᵀR − I| and det R (columns c: the six distinct entries of the Gram matrix, and
/// c₀·(c₁ × c₂)), branch-free for the batch kernel. Finite input.
#[inline(always)]
pub(crate) fn defect_det<T: Real>(r: &Mat3<T>) -> (T, T) {
    let col = |j: usize| -> Vec3<T> { [r[0][j], r[1][j], r[2][j]] };
    let c = [col(0), col(1), col(2)];
    let mut defect = T::ZERO;
    for i in 0..3 {
        for j in i..3 {
            let g = dot(&c[i], &c[j]);
            let e = (if i == j { g - T::ONE } else { g }).abs();
            defect = if defect < e { e } else { defect };
        }
    }
    (defect, dot(&c[0], &cross(&c[1], &c[2])))
}

/// True when `r` is finite, det(r) > 0 and max|RᵀR − I| ≤ `tol`
/// ([`Real::ROTATION_TOL`]: 1e-5 f64, 1e-4 f32, is the library's default).
///
/// ```
/// use expcoords::so3::{exp, is_rotation};
/// assert!(is_rotation(&exp(&[1.0f32, 2.0, 3.0]), 1e-4));
/// assert!(!is_rotation(&[[2.0f64, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 2.0]], 1e-5));
/// ```
pub fn is_rotation<T: Real>(r: &Mat3<T>, tol: T) -> bool {
    let d = diagnostics(r);
    d.det > T::ZERO && d.defect <= tol
}

/// [`log`] after validation: an error when det(r) ≤ 0 or max|RᵀR − I| > `tol`.
///
/// A non-finite matrix is not an error: its log is NaN (the bad-input policy: NaN in, NaN out).
///
/// ```
/// use expcoords::so3::{log_checked, Invalid};
/// let reflection = [[-1.0f64, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
/// assert!(matches!(log_checked(&reflection, 1e-5), Err(Invalid::NotRotation { .. })));
/// let i = [[1.0f64, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
/// assert_eq!(log_checked(&i, 1e-5), Ok([0.0; 3]));
/// ```
pub fn log_checked<T: Real>(r: &Mat3<T>, tol: T) -> Result<Vec3<T>, Invalid<T>> {
    rotation_test(r, tol)?;
    Ok(log(r))
}

/// The test of every check of a rotation: an error when det(r) ≤ 0 or max|RᵀR − I| > `tol`
/// (NaN passes: non-finite input gives NaN results, not errors).
#[inline(always)]
pub(crate) fn rotation_test<T: Real>(r: &Mat3<T>, tol: T) -> Result<(), Invalid<T>> {
    let d = diagnostics(r);
    if d.det <= T::ZERO || d.defect > tol {
        return Err(Invalid::NotRotation {
            det: d.det,
            defect: d.defect,
            tol,
        });
    }
    Ok(())
}

/// The first of `r` that fails the test of [`log_checked`] at `tol` (det ≤ 0 or
/// max|RᵀR − I| > `tol`), with why; `None` when every one passes (non-finite matrices pass, as
/// in [`validated`]). The same decision as a loop of [`validated`] with [`Check::Raise`], on the
/// batch kernel.
///
/// ```
/// use expcoords::so3::{exp, first_invalid, Invalid};
/// let mut r = vec![exp(&[0.1f64, 0.2, 0.3]); 100];
/// assert_eq!(first_invalid(&r, 1e-5), None);
/// r[57][0][0] = 2.0;
/// assert!(matches!(first_invalid(&r, 1e-5), Some((57, Invalid::NotRotation { .. }))));
/// ```
pub fn first_invalid<T: Real>(r: &[Mat3<T>], tol: T) -> Option<(usize, Invalid<T>)> {
    super::kernels_check::test_slice(r, tol).err()
}

/// The matrix to use for `r` under `check`: `r` itself after the test of [`log_checked`]
/// ([`Check::Raise`]), its nearest rotation ([`Check::Project`], [`nearest_rotation`]), or `r`
/// unchecked. What every so3 function with a `check` option calls first.
///
/// ```
/// use expcoords::Check;
/// use expcoords::so3::{Invalid, validated};
/// let two = [[2.0f64, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 2.0]];
/// assert!(matches!(validated(&two, Check::default()), Err(Invalid::NotRotation { .. })));
/// assert_eq!(validated(&two, Check::Project).unwrap()[1], [0.0, 1.0, 0.0]);
/// assert_eq!(validated(&two, Check::Unchecked), Ok(two));
/// ```
#[inline]
pub fn validated<T: Real>(r: &Mat3<T>, check: Check<T>) -> Result<Mat3<T>, Invalid<T>> {
    match check {
        Check::Raise { tol } => rotation_test(r, tol).map(|()| *r),
        Check::Project => Ok(nearest_rotation(r)),
        Check::Unchecked => Ok(*r),
    }
}
