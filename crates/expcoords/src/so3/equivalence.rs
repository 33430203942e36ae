//! Equivalence of rotation vectors: the geodesic angle between exp(w1) and exp(w2) from their
//! half-angle quaternions, and the test that two vectors are exponential coordinates of one
//! rotation (MLS §2.2, after Prop. 2.5: the logs of R = exp(θu) are (θ + 2πk)·u).

use super::norm::norm3;
use super::{Vec3, exp};
use crate::Real;
use crate::poly;

/// The geodesic angle in [0, π] between exp(w1) and exp(w2): the angle of exp(w1)ᵀexp(w2),
/// 2·atan2(|vec(q₁*·q₂)|, |scalar(q₁*·q₂)|) from the half-angle quaternions (Solà et al.
/// eq. 109), with no `acos` (accurate to a few eps even for nearly equal rotations).
/// Non-finite input gives NaN.
///
/// Where both vectors are in exp's polynomial range (`angle_fast`) the quaternions are
/// [`super::quat_from_rotvec`]'s polynomial ones and the atan is the polynomial
/// `poly::atan2_pos` (≤ 2 ulp), what the batch kernel runs; elsewhere libm's atan2.
///
/// ```
/// use expcoords::so3::angle_between;
/// let pi = std::f64::consts::PI;
/// assert!(angle_between(&[pi, 0.0, 0.0], &[-pi, 0.0, 0.0]) < 1e-15);
/// assert!((angle_between(&[0.0f64, 0.0, 0.1], &[0.0, 0.0, -0.2]) - 0.3).abs() < 1e-15);
/// ```
pub fn angle_between<T: Real>(w1: &Vec3<T>, w2: &Vec3<T>) -> T {
    let (t, _, fast) = angle_fast(w1, w2);
    if fast { t } else { angle_between_slow(w1, w2) }
}

/// conj(a)·b = (a0 b0 + a·b, a0 b − b0 a − a × b) (Solà et al. eq. 12): (scalar, vector).
#[inline(always)]
fn conj_product<T: Real>(a: &[T; 4], b: &[T; 4]) -> (T, Vec3<T>) {
    let scalar = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
    let v = [
        a[0] * b[1] - b[0] * a[1] - (a[2] * b[3] - a[3] * b[2]),
        a[0] * b[2] - b[0] * a[2] - (a[3] * b[1] - a[1] * b[3]),
        a[0] * b[3] - b[0] * a[3] - (a[1] * b[2] - a[2] * b[1]),
    ];
    (scalar, v)
}

/// [`angle_between`] branch-free, for the batch kernel and the scalar function's common range:
/// returns (θ, max(1, |w1|, |w2|), applies).
///
/// It applies where both |wᵢ| are in exp's fast range (above its series switch, θ/2 ≤
/// `SINCOS_MAX`: the quaternions are `exp::fast_quat`'s, and |wᵢ| is `norm3`'s value bitwise,
/// as no component is below `SMALL` or above `BIG`), the scalar part of q₁*·q₂ is non-zero
/// (|scalar| = 0 is a relative half turn, atan2(n, 0)) and the largest component of its vector
/// is 0 or at least [`SMALL`](crate::real::Internal::SMALL) (its norm then needs no scaling).
/// Non-finite input fails the range test.
#[inline(always)]
pub(crate) fn angle_fast<T: Real>(w1: &Vec3<T>, w2: &Vec3<T>) -> (T, T, bool) {
    let (a, t1) = exp::fast_quat(w1[0], w1[1], w1[2]);
    let (b, t2) = exp::fast_quat(w2[0], w2[1], w2[2]);
    let (scalar, v) = conj_product(&a, &b);
    let m = v[0].abs().max(v[1].abs()).max(v[2].abs());
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    let x = scalar.abs();
    let theta = T::TWO * poly::atan2_pos(n, x);
    let applies = exp::in_fast_range(t1)
        & exp::in_fast_range(t2)
        & (x > T::ZERO)
        & ((m >= T::SMALL) | (m == T::ZERO));
    (theta, T::ONE.max(t1).max(t2), applies)
}

/// [`angle_between`] outside [`angle_fast`]'s range: the scalar quaternions (series, scaling,
/// NaN for non-finite input), the scaled norm and libm's atan2.
#[cold]
fn angle_between_slow<T: Real>(w1: &Vec3<T>, w2: &Vec3<T>) -> T {
    // Non-finite input: all-NaN quaternions, so the result is NaN.
    let (a, b) = (super::quat_from_rotvec(w1), super::quat_from_rotvec(w2));
    let (scalar, v) = conj_product(&a, &b);
    T::TWO * norm3(&v).atan2(scalar.abs())
}

/// The default tolerance of [`equivalent`]: 256·eps·max(1, |w1|, |w2|).
///
/// Forming exp(w) rounds θ = |w| by ~eps·|w| and the quaternion product adds a few eps, so
/// equal rotations come out a few eps·max(1, |w|) apart; 256 leaves two orders of margin while
/// still separating rotations 6e-14 rad (f64) / 3e-5 rad (f32) apart at |w| ≤ 1.
pub fn equivalent_tol<T: Real>(w1: &Vec3<T>, w2: &Vec3<T>) -> T {
    tol_of(T::ONE.max(norm3(w1)).max(norm3(w2)))
}

/// 256·eps·m for m = max(1, |w1|, |w2|).
#[inline(always)]
pub(crate) fn tol_of<T: Real>(m: T) -> T {
    T::from_f64(256.0) * T::EPS * m
}

/// Whether `w1` and `w2` are exponential coordinates of the same rotation: the geodesic angle
/// [`angle_between`] ≤ `tol` (`None`: [`equivalent_tol`]). False when either is non-finite.
/// For rotation matrices use [`super::approx_equal`].
///
/// ```
/// use expcoords::so3::equivalent;
/// let pi = std::f64::consts::PI;
/// assert!(equivalent(&[0.5f64, 0.0, 0.0], &[0.5 - 2.0 * pi, 0.0, 0.0], None));
/// assert!(equivalent(&[0.0f64; 3], &[0.0, 2.0 * pi, 0.0], None));
/// assert!(!equivalent(&[0.5f64, 0.0, 0.0], &[-0.5, 0.0, 0.0], None));
/// ```
pub fn equivalent<T: Real>(w1: &Vec3<T>, w2: &Vec3<T>, tol: Option<T>) -> bool {
    let (t, m, fast) = angle_fast(w1, w2);
    if fast {
        return t <= tol.unwrap_or_else(|| tol_of(m));
    }
    let tol = tol.unwrap_or_else(|| equivalent_tol(w1, w2));
    angle_between_slow(w1, w2) <= tol
}

#[cfg(test)]
mod tests {
    use super::*;

    const PI: f64 = std::f64::consts::PI;

    #[test]
    fn equivalence() {
        assert!(equivalent(&[PI, 0.0, 0.0], &[-PI, 0.0, 0.0], None));
        assert!(equivalent(
            &[0.3f64, 0.4, 0.0],
            &[
                0.3 * (1.0 - 2.0 * PI / 0.5),
                0.4 * (1.0 - 2.0 * PI / 0.5),
                0.0
            ],
            None
        ));
        assert!(!equivalent(&[0.0f64; 3], &[1e-12, 0.0, 0.0], None));
        assert!(equivalent(&[0.0f64; 3], &[1e-12, 0.0, 0.0], Some(1e-11)));
        assert!(!equivalent(&[f64::NAN, 0.0, 0.0], &[0.0; 3], None));
        assert!(equivalent(&[1e300f64, 0.0, 0.0], &[1e300, 0.0, 0.0], None));
        assert!(equivalent(
            &[0.0f32, 0.0, 2.0 * std::f32::consts::PI],
            &[0.0; 3],
            None
        ));
    }

    /// The fast path's angle is the slow path's to a few ulp where both apply.
    #[test]
    fn fast_angle_agrees_with_libm() {
        let mut worst: f64 = 0.0;
        for i in 1..400 {
            let t = f64::from(i) * 0.01;
            let w1 = [0.3 * t, -0.5, 0.8 * t];
            let w2 = [0.2, t, -0.1 * t];
            let (f, _, ok) = angle_fast(&w1, &w2);
            assert!(ok);
            let s = angle_between_slow(&w1, &w2);
            worst = worst.max((f - s).abs() / (s * f64::EPSILON));
        }
        assert!(worst <= 4.0, "{worst}");
    }
}
