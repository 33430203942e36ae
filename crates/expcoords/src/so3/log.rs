//! The logarithm SO(3) → so(3): principal exponential coordinates (MLS Prop. 2.5).

use super::norm::norm3;
use super::{Mat3, Vec3, quat_matrix};
use crate::Real;
use crate::poly;

/// The principal exponential coordinates of `r`: the w with |w| ∈ [0, π] and exp(hat(w)) = r
/// (MLS Prop. 2.5; Solà et al. eq. 136).
///
/// The board construction θ = arccos((tr R − 1)/2), ω = vee(R − Rᵀ)/(2 sin θ) is the proof; it
/// loses every digit near π and at tiny angles. This computes instead:
/// 1. Shepperd's quaternion q = (q_w, v) with the largest pivot (no cancellation anywhere),
///    scaled so that q_w ≥ 0;
/// 2. θ = 2·atan2(|v|, q_w) (no `acos`), w = (θ/|v|)·v;
/// 3. for r = |v|/q_w < [`Real::LOG_SERIES_MAX`] (1e-4 f64, 1e-2 f32) the ratio by its series,
///    θ/|v| = (2/q_w)(1 − r²/3), truncation < eps/10, which also covers the identity (0/0).
///
/// Accuracy: ≤ 2 eps relative on rotations from θ = 1e-300 to exactly π.
/// At an exact half turn (q_w = 0) the first non-zero component of w is positive.
/// `log(I) = 0` bitwise. Non-finite input gives NaN; the input is not validated (see
/// [`super::log_checked`]); a slightly non-orthogonal matrix (defect δ) gives a result within
/// ~4δ of the log of its nearest rotation.
///
/// ```
/// use expcoords::so3::{exp, log};
/// let half_turn = [[1.0f64, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]];
/// assert_eq!(log(&half_turn), [std::f64::consts::PI, 0.0, 0.0]);
/// let w = [1e-9f64, -2e-9, 3e-9];
/// assert_eq!(log(&exp(&w)), w);
/// ```
#[inline]
pub fn log<T: Real>(r: &Mat3<T>) -> Vec3<T> {
    let (w, qw, size) = fast(r);
    if in_fast_range(qw, size) { w } else { slow(r) }
}

/// The fast path applies: finite entries of moderate size (Σ|rᵢⱼ| ≤ [`BIG`](crate::real::Internal::BIG), false for
/// NaN/∞) and no half-turn tie (q_w > 0).
#[inline(always)]
pub(crate) fn in_fast_range<T: Real>(qw: T, size: T) -> bool {
    qw > T::ZERO && size <= T::BIG
}

/// Shepperd's quaternion with branch-free pivot selection, θ = 2·atan2(|v|, q_w) by the
/// polynomial atan, and the series of θ/|v| below [`Real::LOG_SERIES_MAX`]. Returns
/// (w, q_w, Σ|rᵢⱼ|); valid where [`in_fast_range`]. Branch-free, so the batch kernel's loop
/// over it vectorises.
#[inline(always)]
pub(crate) fn fast<T: Real>(r: &Mat3<T>) -> (Vec3<T>, T, T) {
    let size = r.iter().flatten().fold(T::ZERO, |s, &x| s + x.abs());
    let [qw, v0, v1, v2] = quat_matrix::shepperd_fast(r);
    let v = [v0, v1, v2];
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    let ratio = n / qw;
    let series = series_over_norm(ratio, qw);
    let atan = T::TWO * poly::atan2_pos(n, qw) / n;
    let f = if ratio < T::LOG_SERIES_MAX {
        series
    } else {
        atan
    };
    ([f * v[0], f * v[1], f * v[2]], qw, size)
}

/// Half turns (the sign rule), non-finite and huge entries: the scalar Shepperd route.
#[cold]
pub(crate) fn slow<T: Real>(r: &Mat3<T>) -> Vec3<T> {
    match scaled_unit_parts(r) {
        Some((v, n, qw)) => {
            let f = angle_over_norm(n, qw);
            [f * v[0], f * v[1], f * v[2]]
        }
        None => [T::NAN; 3],
    }
}

/// θ/|v| = (2/q_w)·(1 − (|v|/q_w)²/3) below [`Real::LOG_SERIES_MAX`] in `ratio` = |v|/q_w (the
/// series of 2·atan(ratio)/|v|; truncation < eps/10 there): shared by every path that turns a
/// quaternion into an angle, so they agree bitwise.
#[inline(always)]
pub(crate) fn series_over_norm<T: Real>(ratio: T, qw: T) -> T {
    T::TWO / qw * (T::ONE - ratio * ratio / T::from_f64(3.0))
}

/// θ/|v| for the quaternion (q_w, v), |v| = n > 0, q_w ≥ 0.
#[inline(always)]
pub(crate) fn angle_over_norm<T: Real>(n: T, qw: T) -> T {
    if n == T::ZERO {
        return T::ZERO;
    }
    let ratio = n / qw; // +∞ at a half turn
    if ratio < T::LOG_SERIES_MAX {
        series_over_norm(ratio, qw)
    } else {
        T::TWO * n.atan2(qw) / n
    }
}

/// θ = 2·atan2(|v|, q_w) for the quaternion (q_w, v), |v| = n ≥ 0, q_w ≥ 0, to a few eps
/// relative, and to half an ulp where θ is subnormal: below the series switch
/// θ = (θ/|v|)·|v| (2·atan2 of a subnormal ratio would round it, to 0 for θ = 5e-324), above
/// it 2·atan2(|v|, q_w). For |v| < [`SMALL`](crate::real::Internal::SMALL) the product is
/// formed on |v·TINY_UP| (exact scaling) and scaled back last, so a subnormal θ is rounded
/// once, not after a subnormal |v|.
#[inline(always)]
pub(crate) fn angle_of_parts<T: Real>(v: &Vec3<T>, n: T, qw: T) -> T {
    if n >= qw * T::LOG_SERIES_MAX {
        T::TWO * n.atan2(qw)
    } else if n < T::SMALL {
        angle_over_norm(n, qw) * norm3(&v.map(|x| x * T::TINY_UP)) * T::TINY_DOWN
    } else {
        angle_over_norm(n, qw) * n
    }
}

/// The rotation angle of `r` ([`angle_of_parts`] of its Shepperd quaternion) branch-free, for
/// the distance kernels and the common range of `distance`, `approx_equal` and `magnitude`.
/// Returns (θ, applies).
///
/// Above the series switch θ = 2·atan2(|v|, q_w) by the polynomial [`poly::atan2_pos`]
/// (≤ 2 ulp; libm's atan2 is ≤ 1 ulp: measured against the 50-digit oracle the angle stays
/// within 1.7 eps relative, the series' worst, see the kernel's file); below it the series
/// (θ/|v|)·|v| of [`angle_of_parts`], the same operations. It applies where every entry is
/// finite and Σ|rᵢⱼ| ≤ [`BIG`](crate::real::Internal::BIG) (Shepperd's sums cannot
/// overflow), q_w > 0 (no half-turn tie) and [`SMALL`](crate::real::Internal::SMALL) ≤
/// max|vᵢ| ≤ `BIG`, where |v| needs no scaling (it is then `norm3`'s value bitwise, and
/// subnormal angles, which need the scaling, stay on the slow path).
#[inline(always)]
pub(crate) fn angle_fast<T: Real>(r: &Mat3<T>) -> (T, bool) {
    let size = r.iter().flatten().fold(T::ZERO, |s, &x| s + x.abs());
    let [qw, v0, v1, v2] = quat_matrix::shepperd_fast(r);
    let m = v0.abs().max(v1.abs()).max(v2.abs());
    let n = (v0 * v0 + v1 * v1 + v2 * v2).sqrt();
    let ratio = n / qw;
    let series = series_over_norm(ratio, qw) * n;
    let atan = T::TWO * poly::atan2_pos(n, qw);
    let theta = if n < qw * T::LOG_SERIES_MAX && ratio < T::LOG_SERIES_MAX {
        series
    } else {
        atan
    };
    let applies = (size <= T::BIG) & (qw > T::ZERO) & (m >= T::SMALL) & (m <= T::BIG);
    (theta, applies)
}

/// [`unit_parts`] of `r`, first scaled by [`SCALE_DOWN`](crate::real::Internal::SCALE_DOWN) when an entry exceeds
/// [`BIG`](crate::real::Internal::BIG) (only non-rotations have such entries) so that no sum in Shepperd's method can
/// overflow: finite in, finite out. Rotations are not scaled.
#[inline]
pub(crate) fn scaled_unit_parts<T: Real>(r: &Mat3<T>) -> Option<(Vec3<T>, T, T)> {
    if r.iter().flatten().any(|x| x.abs() > T::BIG) {
        unit_parts(&r.map(|row| row.map(|x| x * T::SCALE_DOWN)))
    } else {
        unit_parts(r)
    }
}

/// Shepperd's quaternion of `r` split as (v, |v|, q_w); `None` for non-finite input.
#[inline(always)]
pub(crate) fn unit_parts<T: Real>(r: &Mat3<T>) -> Option<(Vec3<T>, T, T)> {
    if !r.iter().flatten().all(|x| x.is_finite()) {
        return None;
    }
    let q = quat_matrix::shepperd(r);
    let v = [q[1], q[2], q[3]];
    Some((v, norm3(&v), q[0]))
}

#[cfg(test)]
mod tests {
    use super::super::exp;
    use super::*;

    #[test]
    fn identity_and_half_turns_exact() {
        let i = [[1.0f64, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        assert_eq!(log(&i), [0.0; 3]);
        let pi = std::f64::consts::PI;
        assert_eq!(
            log(&[[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]),
            [0.0, pi, 0.0]
        );
        assert_eq!(
            log(&[[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]),
            [0.0, 0.0, pi]
        );
        // 2uuᵀ − I with u = (3/5, −4/5, 0): the sign rule makes the first component positive.
        let r = [
            [-7.0 / 25.0, -24.0 / 25.0, 0.0],
            [-24.0 / 25.0, 7.0 / 25.0, 0.0],
            [0.0, 0.0, -1.0],
        ];
        let w = log(&r);
        assert!(w[0] > 0.0 && w[1] < 0.0 && w[2] == 0.0);
        assert!(((w[0] * w[0] + w[1] * w[1]).sqrt() - pi).abs() < 2.0 * pi * f64::EPSILON);
    }

    #[test]
    fn nan_and_inf_give_nan() {
        let mut r = [[1.0f64, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        r[0][0] = f64::INFINITY;
        assert!(log(&r).iter().all(|x| x.is_nan()));
        r[0][0] = f64::NAN;
        assert!(log(&r).iter().all(|x| x.is_nan()));
    }

    #[test]
    fn subnormal_angles_round_trip() {
        for w in [
            [5e-324f64, 0.0, 0.0],
            [1e-310, -2e-310, 0.0],
            [0.0, 1e-200, 1e-200],
        ] {
            assert_eq!(log(&exp(&w)), w);
        }
    }

    #[test]
    fn series_switch_walked() {
        // Both sides of r = 1e-4 (θ ≈ 2e-4) invert exp to a few eps.
        let c = 2.0 * f64::LOG_SERIES_MAX;
        let mut t = c;
        for _ in 0..8 {
            t = t.next_down();
        }
        for _ in 0..16 {
            let w = [t * 0.48, -t * 0.6, t * 0.64];
            let back = log(&exp(&w));
            for i in 0..3 {
                assert!((back[i] - w[i]).abs() <= 4.0 * f64::EPSILON * t, "{t:e}");
            }
            t = t.next_up();
        }
    }
}
