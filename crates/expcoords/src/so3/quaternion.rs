//! Unit quaternions ↔ rotation matrices and rotation vectors (Solà et al. 2018, §4; Shepperd 1978).
//!
//! Quaternions here are `[w, x, y, z]` (scalar first, Hamilton convention, active rotation
//! `R(q)·v = q ⊗ v ⊗ q*`). The Python layer also offers the scalar-last `xyzw` order.

use super::log::{angle_over_norm, series_over_norm};
use super::norm::norm3;
use super::{Invalid, Mat3, Vec3, exp, quat_matrix};
use crate::linalg::finite;
use crate::simd::all_finite;
use crate::{Real, poly};

/// A quaternion `[w, x, y, z]` (scalar first).
pub type Quat<T> = [T; 4];

/// |q| by a scaled sum of squares (no overflow or underflow of |q|²).
#[inline(always)]
pub(crate) fn norm4<T: Real>(q: &Quat<T>) -> T {
    let m = q[0].abs().max(q[1].abs()).max(q[2].abs()).max(q[3].abs());
    let (s, back) = if m > T::BIG {
        (T::SCALE_DOWN, T::SCALE_UP)
    } else if m < T::SMALL {
        // TINY_UP (2^100 for f32), not SCALE_UP (2^70): f32 subnormals must reach normal squares.
        (T::TINY_UP, T::TINY_DOWN)
    } else {
        (T::ONE, T::ONE)
    };
    let (a, b, c, d) = (q[0] * s, q[1] * s, q[2] * s, q[3] * s);
    (((a * a + b * b) + c * c) + d * d).sqrt() * back
}

/// q/|q| to full precision for any finite non-zero q (the division happens on the exactly
/// rescaled quaternion).
#[inline(always)]
pub(crate) fn unit4<T: Real>(q: &Quat<T>) -> Quat<T> {
    let m = q[0].abs().max(q[1].abs()).max(q[2].abs()).max(q[3].abs());
    let s = if m > T::BIG {
        T::SCALE_DOWN
    } else if m < T::SMALL {
        // TINY_UP as in norm3: with SCALE_UP (2^70) f32 subnormals squared to 0 and gave NaN
        // (found by fuzzing: from_quat([0, 7e-45, 8e-45, 8e-45])).
        T::TINY_UP
    } else {
        T::ONE
    };
    let (a, b, c, d) = (q[0] * s, q[1] * s, q[2] * s, q[3] * s);
    let n = (((a * a + b * b) + c * c) + d * d).sqrt();
    [a / n, b / n, c / n, d / n]
}

/// Hamilton product `p ⊗ q` (Solà et al. eq. 12), scalar first.
#[inline(always)]
pub(crate) fn qmul<T: Real>(p: &Quat<T>, q: &Quat<T>) -> Quat<T> {
    [
        ((p[0] * q[0] - p[1] * q[1]) - p[2] * q[2]) - p[3] * q[3],
        ((p[0] * q[1] + p[1] * q[0]) + p[2] * q[3]) - p[3] * q[2],
        ((p[0] * q[2] - p[1] * q[3]) + p[2] * q[0]) + p[3] * q[1],
        ((p[0] * q[3] + p[1] * q[2]) - p[2] * q[1]) + p[3] * q[0],
    ]
}

/// The unit quaternion `[w, x, y, z]` of a rotation matrix.
///
/// Shepperd's method (the largest of the four pivots, no cancellation), normalised with a
/// scaled norm. `canonical = true`: w ≥ 0, and at w = 0 (a half turn) the first non-zero of
/// (x, y, z) is positive — the same rule as [`super::log`]'s π tie, so `to_quat` and `log` agree
/// on every half turn. `canonical = false`: the sign that makes the largest-magnitude component
/// positive (Shepperd's pivot; scipy's `canonical=False` convention up to ties).
/// Accuracy ≤ 2 eps per component on rotations. Non-finite input gives NaN. No validation.
///
/// ```
/// use expcoords::so3::to_quat;
/// let half_turn = [[-1.0f64, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]];
/// assert_eq!(to_quat(&half_turn, true), [0.0, 0.0, 1.0, 0.0]);
/// let i = [[1.0f64, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
/// assert_eq!(to_quat(&i, true), [1.0, 0.0, 0.0, 0.0]);
/// ```
#[inline(always)]
pub fn to_quat<T: Real>(r: &Mat3<T>, canonical: bool) -> Quat<T> {
    if !finite(r) {
        return [T::NAN; 4];
    }
    let mut q = unit4(&quat_matrix::shepperd(r));
    if !canonical {
        let mut k = 0;
        for i in 1..4 {
            if q[i].abs() > q[k].abs() {
                k = i;
            }
        }
        if q[k] < T::ZERO {
            for c in q.iter_mut() {
                *c = -*c;
            }
        }
    }
    q
}

/// The rotation matrix of the quaternion `[w, x, y, z]`, normalised first (any non-zero
/// finite magnitude; q and −q give the same matrix).
///
/// R = I + 2w·hat(v) + 2·hat(v)² of the unit quaternion (Solà et al. eq. 115), orthogonal to a
/// few eps. The zero quaternion is [`Invalid::ZeroQuaternion`] (it has no direction); NaN or ±∞ in a
/// component gives an all-NaN matrix.
///
/// ```
/// use expcoords::so3::{from_quat, Invalid};
/// let r = from_quat(&[0.0f64, 0.0, 0.0, 2.0]).unwrap();
/// assert_eq!(r, [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]);
/// assert_eq!(from_quat(&[0.0f64; 4]), Err(Invalid::ZeroQuaternion));
/// ```
#[inline]
pub fn from_quat<T: Real>(q: &Quat<T>) -> Result<Mat3<T>, Invalid<T>> {
    if !q.iter().all(|x| x.is_finite()) {
        return Ok([[T::NAN; 3]; 3]);
    }
    if q.iter().all(|&x| x == T::ZERO) {
        return Err(Invalid::ZeroQuaternion);
    }
    let u = unit4(q);
    Ok(quat_matrix::matrix(u[0], u[1], u[2], u[3]))
}

/// The unit quaternion `[cos(θ/2), sin(θ/2)·w/θ]` of the rotation vector `w` (θ = |w|).
///
/// Not canonicalised: for θ > π the scalar part is negative (this is the double-cover lift of
/// the path t·w, continuous in w). Below [`Real::EXP_SERIES_MAX`] the series
/// sin(θ/2)/θ = 1/2 − θ²/48 (truncation θ⁴/3840 relative, < eps/100); above it, up to
/// θ = 2²⁰ (f32 2¹²), sin and cos of θ/2 are [`super::exp`]'s polynomials (within 2 ulp; its
/// batch form runs the same), beyond that libm's. Any finite w (θ from a scaled norm);
/// non-finite gives NaN.
///
/// ```
/// use expcoords::so3::quat_from_rotvec;
/// let q = quat_from_rotvec(&[std::f64::consts::PI, 0.0, 0.0]);
/// assert!(q[0].abs() < 1e-16 && q[1] == 1.0);
/// assert_eq!(quat_from_rotvec(&[0.0f64; 3]), [1.0, 0.0, 0.0, 0.0]);
/// ```
#[inline]
pub fn quat_from_rotvec<T: Real>(w: &Vec3<T>) -> Quat<T> {
    // The fast path: exp's polynomial sin/cos (the batch kernel runs the same).
    let (q, t) = exp::fast_quat(w[0], w[1], w[2]);
    if exp::in_fast_range(t) {
        q
    } else {
        quat_from_rotvec_slow(w)
    }
}

/// [`quat_from_rotvec`] outside exp's fast range: non-finite, tiny (series), huge (scaled).
#[cold]
pub(crate) fn quat_from_rotvec_slow<T: Real>(w: &Vec3<T>) -> Quat<T> {
    let [x, y, z] = *w;
    if !(x.is_finite() && y.is_finite() && z.is_finite()) {
        return [T::NAN; 4];
    }
    let m = x.abs().max(y.abs()).max(z.abs());
    let (s, up) = if m > T::BIG {
        (
            [x * T::SCALE_DOWN, y * T::SCALE_DOWN, z * T::SCALE_DOWN],
            T::SCALE_UP,
        )
    } else {
        (*w, T::ONE)
    };
    let t = (s[0] * s[0] + s[1] * s[1] + s[2] * s[2]).sqrt();
    if t * up < T::EXP_SERIES_MAX {
        let t2 = t * t;
        let k = T::HALF - t2 / T::from_f64(48.0);
        let c = T::ONE - t2 / T::from_f64(8.0);
        return [c, k * x, k * y, k * z];
    }
    let h = t * (up * T::HALF);
    let (sh, ch) = h.sin_cos();
    let k = sh / t;
    [ch, k * s[0], k * s[1], k * s[2]]
}

/// The principal rotation vector (|w| ∈ [0, π]) of the quaternion `[w, x, y, z]`, any non-zero
/// magnitude: equal to `log(from_quat(q))`.
///
/// q is flipped to q_w ≥ 0 (at q_w = 0 the π-tie rule of [`super::log`]), then θ = 2·atan2(|v|, q_w)
/// and w = (θ/|v|)·v as in [`super::log`] (scale-invariant, so no normalisation is needed). The
/// quaternion is first rescaled by an exact power of two when huge (|v| could overflow, giving
/// θ/|v| = 0: the identity for `[1.7e308; 4]`) or subnormal (θ/|v| could overflow), so every
/// finite non-zero magnitude gives the same rotation vector.
/// The zero quaternion is [`Invalid::ZeroQuaternion`]; non-finite gives NaN.
///
/// ```
/// use expcoords::so3::rotvec_from_quat;
/// let w = rotvec_from_quat(&[0.0f64, 0.0, -3.0, 0.0]).unwrap();
/// assert_eq!(w, [0.0, std::f64::consts::PI, 0.0]);
/// ```
#[inline]
pub fn rotvec_from_quat<T: Real>(q: &Quat<T>) -> Result<Vec3<T>, Invalid<T>> {
    let (w, fast) = rotvec_from_quat_fast(q);
    if fast {
        return Ok(w);
    }
    if !q.iter().all(|x| x.is_finite()) {
        return Ok([T::NAN; 3]);
    }
    if q.iter().all(|&x| x == T::ZERO) {
        return Err(Invalid::ZeroQuaternion);
    }
    let mut q = canonical_sign(q);
    let m = q.iter().fold(T::ZERO, |m, x| m.max(x.abs()));
    if m < T::SMALL {
        // Exact power-of-two rescaling (the result is scale-invariant): for a subnormal q,
        // θ/|v| would overflow to ∞ (found by fuzzing: [0, 5e-324, 5e-324, 5e-324] gave ∞).
        q = q.map(|x| x * T::TINY_UP);
    } else if m > T::BIG {
        // After ×1/4, |v| ≤ √3·MAX/4 is finite. Only components below 4× the smallest normal
        // lose bits, and their share of w, |wᵢ| ≤ 2π·|vᵢ|/max|q| < 2π·4·MIN_POSITIVE/BIG,
        // underflows to 0 anyway.
        q = q.map(|x| x * T::from_f64(0.25));
    }
    let v = [q[1], q[2], q[3]];
    let f = angle_over_norm(norm3(&v), q[0]);
    Ok([f * v[0], f * v[1], f * v[2]])
}

/// [`rotvec_from_quat`]'s branch-free path (the batch kernel's), and whether it applies: a
/// finite q with q_w ≠ 0 whose largest component is at most [`BIG`](crate::real::Internal::BIG)
/// and whose largest vector component is at least [`SMALL`](crate::real::Internal::SMALL), so
/// that no rescaling is needed (identities, subnormal and huge quaternions, q_w = 0 and
/// non-finite input take the scalar route).
///
/// The sign of q_w is taken off (−0 components become +0, as [`canonical_sign`]); then log's
/// θ/|v|: below [`Real::LOG_SERIES_MAX`] in |v|/q_w its series, above it 2·atan2(|v|, q_w)/|v|
/// by the polynomial atan with the finer reduction ([`poly::atan2_pos_fine`], ≤ 1 eps
/// relative; f32 evaluates it in f64 and rounds once), so the rotation vector stays within the
/// 2 eps of the 60-digit reference that libm's atan2 gave (tests/test_quat_scale.py).
#[inline(always)]
pub(crate) fn rotvec_from_quat_fast<T: Real>(q: &Quat<T>) -> (Vec3<T>, bool) {
    let s = if q[0] < T::ZERO { -T::ONE } else { T::ONE };
    let pos = |x: T| {
        let y = x * s;
        if y == T::ZERO { T::ZERO } else { y }
    };
    let (qw, v) = (q[0].abs(), [pos(q[1]), pos(q[2]), pos(q[3])]);
    let mv = v[0].abs().max(v[1].abs()).max(v[2].abs());
    let good = all_finite(q) & (qw != T::ZERO) & (qw.max(mv) <= T::BIG) & (mv >= T::SMALL);
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    let ratio = n / qw;
    let series = series_over_norm(ratio, qw);
    let atan = if T::IS_F64 {
        poly::atan2_pos_fine(n, qw)
    } else {
        T::from_f64(poly::atan2_pos_fine(n.to_f64(), qw.to_f64()))
    };
    let f = if ratio < T::LOG_SERIES_MAX {
        series
    } else {
        T::TWO * atan / n
    };
    ([f * v[0], f * v[1], f * v[2]], good)
}

/// ±q with w ≥ 0, and at w = 0 the first non-zero of (x, y, z) positive; −0 becomes +0.
#[inline(always)]
pub(crate) fn canonical_sign<T: Real>(q: &Quat<T>) -> Quat<T> {
    let lead = if q[0] != T::ZERO {
        q[0]
    } else if q[1] != T::ZERO {
        q[1]
    } else if q[2] != T::ZERO {
        q[2]
    } else {
        q[3]
    };
    let mut out = *q;
    if lead < T::ZERO {
        for c in out.iter_mut() {
            *c = -*c;
        }
    }
    for c in out.iter_mut() {
        if *c == T::ZERO {
            *c = T::ZERO;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    /// Fuzz regression: subnormal quaternions (any non-zero magnitude is documented) gave ∞.
    #[test]
    fn rotvec_from_subnormal_quaternions() {
        let t = 2.5e-323f64;
        let w = super::rotvec_from_quat(&[0.0, t, t, t]).unwrap();
        let pi = std::f64::consts::PI;
        let e = pi / 3f64.sqrt();
        assert!(
            w.iter().all(|&x| (x - e).abs() <= 4.0 * f64::EPSILON),
            "{w:?}"
        );
        let w = super::rotvec_from_quat(&[1e-45f32, 0.0, 0.0, 1e-45]).unwrap();
        assert!(
            (w[2] - std::f32::consts::FRAC_PI_2).abs() <= 2.0 * f32::EPSILON,
            "{w:?}"
        );
        let r = super::from_quat(&[0.0f32, 7e-45, 8e-45, 8e-45]).unwrap();
        assert!(r.iter().flatten().all(|x| x.is_finite()), "{r:?}");
        assert!(super::norm4(&[0.0f32, 1.4e-45, 0.0, 0.0]) == 1.4e-45);
    }

    use super::super::{exp, log};
    use super::*;

    #[test]
    fn round_trips() {
        for w in [[0.1f64, -0.2, 0.3], [3.0, 0.1, 0.0], [1e-9, 0.0, 2e-9]] {
            let r = exp(&w);
            let q = to_quat(&r, true);
            let back = from_quat(&q).unwrap();
            for i in 0..3 {
                for j in 0..3 {
                    assert!((back[i][j] - r[i][j]).abs() < 4.0 * f64::EPSILON);
                }
            }
            let v = rotvec_from_quat(&q).unwrap();
            let l = log(&r);
            for i in 0..3 {
                assert!((v[i] - l[i]).abs() <= 4.0 * f64::EPSILON * 3.2);
            }
            let q2 = quat_from_rotvec(&w);
            for i in 0..4 {
                assert!((q2[i] - q[i]).abs() < 4.0 * f64::EPSILON);
            }
        }
    }

    #[test]
    fn non_canonical_has_largest_positive() {
        let r = exp(&[0.0f64, 0.0, 3.0]);
        let q = to_quat(&r, false);
        assert!(q[3] > 0.9);
        let q = to_quat(&exp(&[0.0f64, 0.0, -3.0]), false);
        assert!(q[3] > 0.9 && q[0] < 0.0);
    }

    /// Issue #13: |v| overflowed for huge finite quaternions and θ/|v| = 0 gave the identity.
    #[test]
    fn rotvec_from_huge_quaternions() {
        let m = 1.7e308f64;
        let t = 2.0 * std::f64::consts::PI / (3.0 * 3f64.sqrt());
        for q in [[m; 4], [f64::MAX; 4], [-f64::MAX; 4]] {
            let w = rotvec_from_quat(&q).unwrap();
            assert!(
                w.iter().all(|&x| (x - t).abs() <= 2.0 * f64::EPSILON * t),
                "{w:?}"
            );
        }
        // [x, y, z, w] = [1.7e308, 1.7e308, 0, 1] in scalar-first order
        let w = rotvec_from_quat(&[1.0, m, m, 0.0]).unwrap();
        let e = log(&from_quat(&[1.0, m, m, 0.0]).unwrap());
        assert!(
            (0..3).all(|i| (w[i] - e[i]).abs() <= 4.0 * f64::EPSILON),
            "{w:?} {e:?}"
        );
        // within 1e-308 of the half turn about (1, 1, 0)/√2
        let h = std::f64::consts::PI / 2f64.sqrt();
        assert!((w[0] - h).abs() <= 2.0 * f64::EPSILON && w[0] == w[1] && w[2] == 0.0);
        // scale invariance across the whole exponent range, by exact powers of two
        let base = [0.3f64, -1.2, 0.5, 2.0];
        let want = rotvec_from_quat(&base).unwrap();
        for k in (-1070..=1022).step_by(7) {
            let s = 2f64.powi(k);
            let q = base.map(|x| x * s);
            if q.iter().any(|x| x.abs() < f64::MIN_POSITIVE) {
                continue; // subnormal components are rounded by the scaling itself
            }
            let w = rotvec_from_quat(&q).unwrap();
            assert!(
                (0..3).all(|i| (w[i] - want[i]).abs() <= 2.0 * f64::EPSILON),
                "{k}: {w:?}"
            );
        }
        let w = rotvec_from_quat(&[f32::MAX, f32::MAX, 0.0, 0.0]).unwrap();
        assert!(
            (w[0] - std::f32::consts::FRAC_PI_2).abs() <= f32::EPSILON,
            "{w:?}"
        );
    }

    #[test]
    fn huge_and_tiny_quaternions() {
        let big = from_quat(&[f64::MAX, f64::MAX, 0.0, 0.0]).unwrap();
        let small = from_quat(&[5e-324f64, 5e-324, 0.0, 0.0]).unwrap();
        assert_eq!(big, small);
        assert!((big[1][2] + 1.0).abs() < 4.0 * f64::EPSILON);
        assert!(from_quat(&[f64::NAN, 1.0, 0.0, 0.0]).unwrap()[0][0].is_nan());
    }
}
