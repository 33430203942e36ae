//! hat: ℝ³ → so(3) and its inverse vee (MLS §2.2, the cross-product matrix).

use super::{Invalid, Mat3, Vec3};
use crate::Real;

/// The skew-symmetric matrix of `w`: `hat(w) · b = w × b` (MLS eq. 2.4).
///
/// ```text
///            ⎡  0   −w₃   w₂ ⎤
///   hat(w) = ⎢  w₃   0   −w₁ ⎥
///            ⎣ −w₂   w₁   0  ⎦
/// ```
/// Exact (no rounding); linear: `hat(v + w) = hat(v) + hat(w)`.
///
/// ```
/// use expcoords::so3::hat;
/// assert_eq!(hat(&[1.0f64, 2.0, 3.0]), [[0.0, -3.0, 2.0], [3.0, 0.0, -1.0], [-2.0, 1.0, 0.0]]);
/// ```
#[inline]
pub fn hat<T: Real>(w: &Vec3<T>) -> Mat3<T> {
    let [x, y, z] = *w;
    let o = T::ZERO;
    [[o, -z, y], [z, o, -x], [-y, x, o]]
}

/// Half the difference `(a − b)/2`, exact when `b = −a`, without overflow near `T::MAX`.
#[inline(always)]
fn half_diff<T: Real>(a: T, b: T) -> T {
    let d = a - b;
    if d.is_finite() || !(a.is_finite() && b.is_finite()) {
        d * T::HALF
    } else {
        a * T::HALF - b * T::HALF
    }
}

/// The vector of the skew-symmetric part of `s`: `vee(hat(w)) = w` bitwise.
///
/// w = ((s₂₁ − s₁₂)/2, (s₀₂ − s₂₀)/2, (s₁₀ − s₀₁)/2), the vector of (S − Sᵀ)/2: for a matrix that is
/// not skew-symmetric this is the nearest so(3) element's vector (Frobenius norm). No check; see
/// [`vee_checked`].
///
/// ```
/// use expcoords::so3::{hat, vee};
/// let w = [1e-300f64, -2.5, 7.0];
/// assert_eq!(vee(&hat(&w)), w);
/// ```
#[inline]
pub fn vee<T: Real>(s: &Mat3<T>) -> Vec3<T> {
    [
        half_diff(s[2][1], s[1][2]),
        half_diff(s[0][2], s[2][0]),
        half_diff(s[1][0], s[0][1]),
    ]
}

/// The skew-symmetry defect max|S + Sᵀ|/2 over all entries (the diagonal counts as |sᵢᵢ|), and
/// the scale max|S|. NaN if any entry is NaN.
///
/// ```
/// use expcoords::so3::{hat, skew_defect};
/// assert_eq!(skew_defect(&hat(&[1.0f64, 2.0, 3.0])), (0.0, 3.0));
/// ```
#[allow(clippy::needless_range_loop)]
pub fn skew_defect<T: Real>(s: &Mat3<T>) -> (T, T) {
    let mut defect = T::ZERO;
    let mut scale = T::ZERO;
    for i in 0..3 {
        for j in 0..3 {
            let d = (s[i][j] * T::HALF + s[j][i] * T::HALF).abs();
            let a = s[i][j].abs();
            if d.is_nan() || a.is_nan() {
                return (T::NAN, T::NAN);
            }
            defect = defect.max(d);
            scale = scale.max(a);
        }
    }
    (defect, scale)
}

/// [`vee`] after checking that `s` is skew-symmetric: max|S + Sᵀ|/2 ≤ `tol`·max|S|.
///
/// The relative test is scale-invariant; [`Real::SKEW_TOL`] (1e-8 for f64, 1e-4 for f32) is the
/// default the Python API uses. A NaN entry passes the check and gives NaN (no error for
/// non-finite data).
///
/// ```
/// use expcoords::so3::{vee_checked, Invalid};
/// assert_eq!(vee_checked(&[[0.0f64, -3.0, 2.0], [3.0, 0.0, -1.0], [-2.0, 1.0, 0.0]], 1e-8), Ok([1.0, 2.0, 3.0]));
/// assert!(matches!(vee_checked(&[[1.0f64, 0.0, 0.0], [0.0; 3], [0.0; 3]], 1e-8), Err(Invalid::NotSkew { .. })));
/// ```
pub fn vee_checked<T: Real>(s: &Mat3<T>, tol: T) -> Result<Vec3<T>, Invalid<T>> {
    let (defect, scale) = skew_defect(s);
    let bound = tol * scale;
    if defect > bound {
        return Err(Invalid::NotSkew { defect, bound });
    }
    if defect.is_nan() {
        return Ok([T::NAN; 3]);
    }
    Ok(vee(s))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn vee_inverts_hat_bitwise_at_the_extremes() {
        for w in [
            [f64::MAX, -f64::MAX, 5e-324],
            [-0.0, 0.0, 1.0],
            [1e-310, 3.0, -7.5e300],
        ] {
            assert_eq!(vee(&hat(&w)), w);
        }
        assert_eq!(vee(&hat(&[f32::MAX, 1e-45, -3.0])), [f32::MAX, 1e-45, -3.0]);
    }

    #[test]
    fn vee_of_non_skew_is_skew_part() {
        let s = [[1.0f64, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0]];
        assert_eq!(
            vee(&s),
            [(8.0 - 6.0) / 2.0, (3.0 - 7.0) / 2.0, (4.0 - 2.0) / 2.0]
        );
        assert!(vee_checked(&s, 1e-8).is_err());
        let nan = [[f64::NAN; 3]; 3];
        assert!(vee_checked(&nan, 1e-8).unwrap()[0].is_nan());
    }
}
