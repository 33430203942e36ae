//! Group operations of SO(3): composition, inverse, action, right-⊕/⊖, geodesic distance, adjoint
//! (Solà et al. 2018, "A micro Lie theory", §2–3).

use super::log::{angle_fast, angle_of_parts, scaled_unit_parts, unit_parts};
use super::{Mat3, Vec3, exp, log};
use crate::Real;
use crate::linalg::{finite, matmul, matmul_tn};

/// The composition `a · b` (apply `b` first, then `a`): the group product of SO(3).
///
/// A plain 3×3 product, entries summed left to right; no re-orthogonalisation (the product of
/// two rotations with defect δ has defect ≤ 2δ + 3 eps). No validation. A non-finite entry in
/// either factor gives an all-NaN result.
///
/// ```
/// use expcoords::so3::{compose, exp};
/// let a = exp(&[0.0f64, 0.0, 0.3]);
/// let b = exp(&[0.0f64, 0.0, 0.4]);
/// let c = compose(&a, &b);
/// let e = exp(&[0.0, 0.0, 0.7]);
/// assert!((0..3).all(|i| (0..3).all(|j| (c[i][j] - e[i][j]).abs() < 4e-16)));
/// ```
#[inline]
pub fn compose<T: Real>(a: &Mat3<T>, b: &Mat3<T>) -> Mat3<T> {
    if !(finite(a) && finite(b)) {
        return [[T::NAN; 3]; 3];
    }
    matmul(a, b)
}

/// The inverse of a rotation, its transpose `rᵀ` (exact). Non-finite input gives all NaN.
///
/// ```
/// use expcoords::so3::{exp, inverse};
/// let w = [0.1f64, -0.2, 0.3];
/// assert_eq!(inverse(&exp(&w)), exp(&[-0.1, 0.2, -0.3]));
/// ```
#[inline]
pub fn inverse<T: Real>(r: &Mat3<T>) -> Mat3<T> {
    if !finite(r) {
        return [[T::NAN; 3]; 3];
    }
    [
        [r[0][0], r[1][0], r[2][0]],
        [r[0][1], r[1][1], r[2][1]],
        [r[0][2], r[1][2], r[2][2]],
    ]
}

/// The action of a rotation on a vector, `r · v` (rotate `v`). Non-finite input gives NaN.
///
/// ```
/// use expcoords::so3::{act, exp};
/// let r = exp(&[0.0f64, 0.0, std::f64::consts::FRAC_PI_2]);
/// let v = act(&r, &[1.0, 0.0, 0.0]);
/// assert!(v[0].abs() < 4e-16 && (v[1] - 1.0).abs() < 4e-16 && v[2] == 0.0);
/// ```
#[inline]
pub fn act<T: Real>(r: &Mat3<T>, v: &Vec3<T>) -> Vec3<T> {
    if !(finite(r) && v.iter().all(|x| x.is_finite())) {
        return [T::NAN; 3];
    }
    let row = |i: usize| (r[i][0] * v[0] + r[i][1] * v[1]) + r[i][2] * v[2];
    [row(0), row(1), row(2)]
}

/// The action of the inverse rotation, `rᵀ · v`, without forming the transpose (scipy's
/// `apply(v, inverse=True)`): each component is a column of `r` dotted with `v`. Non-finite
/// input gives NaN.
///
/// ```
/// use expcoords::so3::{act, act_inverse, exp, inverse};
/// let r = exp(&[0.3f64, -0.2, 1.1]);
/// let v = [1.0, 2.0, 3.0];
/// assert_eq!(act_inverse(&r, &v), act(&inverse(&r), &v));
/// ```
#[inline]
pub fn act_inverse<T: Real>(r: &Mat3<T>, v: &Vec3<T>) -> Vec3<T> {
    if !(finite(r) && v.iter().all(|x| x.is_finite())) {
        return [T::NAN; 3];
    }
    let col = |j: usize| (r[0][j] * v[0] + r[1][j] * v[1]) + r[2][j] * v[2];
    [col(0), col(1), col(2)]
}

/// The identity rotation I.
///
/// ```
/// use expcoords::so3::{exp, identity};
/// assert_eq!(identity::<f32>(), exp(&[0.0f32; 3]));
/// ```
#[inline]
pub fn identity<T: Real>() -> Mat3<T> {
    let (o, l) = (T::ZERO, T::ONE);
    [[l, o, o], [o, l, o], [o, o, l]]
}

/// The rotation angle θ = |log(r)| ∈ [0, π] (scipy's `magnitude`).
///
/// θ = 2·atan2(|v|, q_w) of Shepperd's quaternion (q_w, v) of `r` (no `acos` of the trace), and
/// below the series switch of [`log`] (|v|/q_w < [`Real::LOG_SERIES_MAX`]) its series
/// (θ/|v|)·|v|, truncation < eps/10, exact to half an ulp for subnormal angles: the same
/// formula as [`distance`] (`angle_fast` in its range — the polynomial atan, ≤ 2 ulp — and
/// `angle_of_parts` with libm's atan2 elsewhere, so `magnitude(r) == distance(I, r)` bitwise).
/// Accuracy: ≤ 2 eps relative from the smallest subnormal angle to exactly π (against the
/// 50-digit oracle: worst 1.75 above the series switch with the polynomial, 1.44 with libm;
/// 1.68 below it). Non-finite input
/// gives NaN. No validation; entries above `BIG` are scaled first (finite in, finite out).
///
/// ```
/// use expcoords::so3::{exp, magnitude};
/// assert_eq!(magnitude(&exp(&[5e-324f64, 0.0, 0.0])), 5e-324);
/// let half = [[1.0f64, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]];
/// assert_eq!(magnitude(&half), std::f64::consts::PI);
/// ```
#[inline]
pub fn magnitude<T: Real>(r: &Mat3<T>) -> T {
    let (t, fast) = angle_fast(r);
    if fast {
        return t;
    }
    match scaled_unit_parts(r) {
        Some((v, n, qw)) => angle_of_parts(&v, n, qw),
        None => T::NAN,
    }
}

/// Right-plus, `r ⊕ w = r · exp(w)` (Solà et al. eq. 25): move from `r` along the tangent
/// vector `w` expressed in the local (body) frame. Any `w` (see [`exp`]).
///
/// ```
/// use expcoords::so3::{exp, plus};
/// let i = exp(&[0.0f64; 3]);
/// assert_eq!(plus(&i, &[0.1, 0.2, 0.3]), exp(&[0.1, 0.2, 0.3]));
/// ```
#[inline]
pub fn plus<T: Real>(r: &Mat3<T>, w: &Vec3<T>) -> Mat3<T> {
    compose(r, &exp(w))
}

/// Right-minus, `a ⊖ b = log(bᵀ · a)` (Solà et al. eq. 26): the local tangent vector that
/// takes `b` to `a`, so `plus(b, minus(a, b)) == a`. |result| ∈ [0, π]; at an exact half turn
/// the sign rule of [`log`]. No validation; the stable [`log`] of the product.
///
/// ```
/// use expcoords::so3::{exp, minus};
/// let a = exp(&[0.0f64, 0.0, 0.5]);
/// let b = exp(&[0.0f64, 0.0, 0.2]);
/// let d = minus(&a, &b);
/// assert!(d[0] == 0.0 && d[1] == 0.0 && (d[2] - 0.3).abs() < 1e-15);
/// ```
#[inline]
pub fn minus<T: Real>(a: &Mat3<T>, b: &Mat3<T>) -> Vec3<T> {
    log(&matmul_tn(b, a))
}

/// The geodesic distance |log(aᵀ · b)| ∈ [0, π]: the angle of the relative rotation.
///
/// θ = 2·atan2(|v|, q_w) of Shepperd's quaternion of aᵀb (no `acos` of a trace); below
/// [`crate::Real::LOG_SERIES_MAX`] in |v|/q_w the same θ as (θ/|v|)·|v| by [`log`]'s series,
/// so subnormal angles are not rounded to 0 (2·atan2 would give 0 for 5e-324): the angle of
/// [`log`] to a few eps relative, from the smallest subnormal to exactly π (where
/// atan2(|v|, 0) = π/2 exactly). Non-finite input gives NaN. `distance(a, b) == distance(b, a)`
/// up to rounding.
///
/// The atan is the polynomial `poly::atan2_pos` (≤ 2 ulp) wherever `log::angle_fast` applies
/// (finite moderate entries, q_w > 0, max|vᵢ| ≥ `SMALL`): what the vectorised batch kernel runs,
/// so `batch::distance` is this function bitwise; libm's atan2 on the rest (half turns, tiny
/// and subnormal angles, huge and non-finite entries). Measured against the 50-digit oracle
/// on 3.7k angles above the series switch (400 within 1e-7 … 0.1 of π): worst 1.75 eps f64
/// (libm: 1.44), 1.48 eps32; below the switch (the series, unchanged) 1.68.
///
/// ```
/// use expcoords::so3::{distance, exp};
/// let a = exp(&[0.0f64, 0.0, 0.0]);
/// let b = [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]];
/// assert_eq!(distance(&a, &b), std::f64::consts::PI);
/// let t = distance(&a, &exp(&[1e-200f64, 0.0, 0.0]));
/// assert_eq!(t, 1e-200);
/// assert_eq!(distance(&a, &exp(&[5e-324f64, 0.0, 0.0])), 5e-324);
/// ```
#[inline]
pub fn distance<T: Real>(a: &Mat3<T>, b: &Mat3<T>) -> T {
    relative_angle(&matmul_tn(a, b))
}

/// The angle of the relative rotation `p = aᵀb` of [`distance`]: `angle_fast` (the
/// polynomial atan, what the batch kernel runs) where it applies, else [`relative_angle_slow`].
#[inline(always)]
pub(crate) fn relative_angle<T: Real>(p: &Mat3<T>) -> T {
    let (t, fast) = angle_fast(p);
    if fast { t } else { relative_angle_slow(p) }
}

/// Tiny and subnormal angles (scaled |v|), half turns, huge and non-finite entries:
/// [`angle_of_parts`] of Shepperd's quaternion with libm's atan2 (NaN for non-finite input).
#[cold]
pub(crate) fn relative_angle_slow<T: Real>(p: &Mat3<T>) -> T {
    match unit_parts(p) {
        Some((v, n, qw)) => angle_of_parts(&v, n, qw),
        None => T::NAN,
    }
}

/// The default angle tolerance of [`approx_equal`] (radians): 1e-8 for `f64` (scipy's
/// `Rotation.approx_equal` default), 1e-4 for `f32`.
///
/// About √eps of each type: equal rotations computed along different paths (products of a few
/// factors, a quaternion round trip) come out a few eps apart (f32: the product aᵀb itself
/// rounds by eps32, ~1e-7 rad), so the defaults leave orders of margin, and still tell apart
/// rotations 1e-8 rad (f64) or 1e-4 rad = 0.006° (f32) apart.
pub fn approx_equal_tol<T: Real>() -> T {
    T::from_f64(if T::IS_F64 { 1e-8 } else { 1e-4 })
}

/// Whether two rotation matrices are the same rotation within an angle: the geodesic angle
/// [`distance`]`(a, b)` (θ = |b ⊖ a| = |log(aᵀb)|, Solà et al. eq. 26) is ≤ `atol` radians
/// (`None`: [`approx_equal_tol`]). False when either matrix has a NaN or ±∞ (as
/// `numpy.isclose`: NaN is never close to anything). No validation: a non-rotation is compared
/// through the quaternion of aᵀb, which is what [`distance`] measures.
///
/// ```
/// use expcoords::so3::{approx_equal, exp};
/// let a = exp(&[0.1f64, 0.2, 0.3]);
/// let b = exp(&[0.1f64, 0.2, 0.3 + 1e-10]);
/// assert!(approx_equal(&a, &b, None));
/// assert!(!approx_equal(&a, &b, Some(1e-11)));
/// assert!(!approx_equal(&a, &exp(&[0.1, 0.2, 0.3 + 1e-6]), None));
/// ```
#[inline]
pub fn approx_equal<T: Real>(a: &Mat3<T>, b: &Mat3<T>, atol: Option<T>) -> bool {
    distance(a, b) <= atol.unwrap_or_else(approx_equal_tol)
}

/// The adjoint matrix of SO(3), `Ad_r = r` (Solà et al. eq. 138): `r · exp(w) · rᵀ = exp(Ad_r · w)`.
/// Non-finite input gives all NaN.
///
/// ```
/// use expcoords::so3::{adjoint, exp};
/// let r = exp(&[0.3f64, 0.1, -0.2]);
/// assert_eq!(adjoint(&r), r);
/// ```
#[inline]
pub fn adjoint<T: Real>(r: &Mat3<T>) -> Mat3<T> {
    if !finite(r) {
        return [[T::NAN; 3]; 3];
    }
    *r
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plus_minus_round_trip() {
        let a = exp(&[0.3f64, -1.0, 2.5]);
        let b = exp(&[-0.7f64, 0.2, 0.4]);
        let d = minus(&a, &b);
        let back = plus(&b, &d);
        for i in 0..3 {
            for j in 0..3 {
                assert!((back[i][j] - a[i][j]).abs() < 8.0 * f64::EPSILON);
            }
        }
    }

    #[test]
    fn nan_propagates_to_the_whole_element() {
        let mut a = exp(&[0.3f64, -1.0, 2.5]);
        a[1][2] = f64::NAN;
        assert!(compose(&a, &a).iter().flatten().all(|x| x.is_nan()));
        assert!(inverse(&a).iter().flatten().all(|x| x.is_nan()));
        assert!(act(&a, &[1.0, 0.0, 0.0]).iter().all(|x| x.is_nan()));
        assert!(distance(&a, &a).is_nan());
        assert!(minus(&a, &a).iter().all(|x| x.is_nan()));
        assert!(act_inverse(&a, &[1.0, 0.0, 0.0]).iter().all(|x| x.is_nan()));
        assert!(magnitude(&a).is_nan());
    }

    #[test]
    fn magnitude_from_subnormal_to_pi() {
        for t in [5e-324f64, 1e-320, 1e-300, 1e-8, 1e-4, 0.5, 3.0] {
            // (0, 0.6, 0.8)·t is not representable for subnormal t: a coordinate axis there.
            let w = if t < 1e-300 {
                [t, 0.0, 0.0]
            } else {
                [0.0, t * 0.6, t * 0.8]
            };
            let got = magnitude(&exp(&w));
            assert!((got - t).abs() <= 2.0 * f64::EPSILON * t, "{t}: {got}");
        }
        for d in [0.0, 1e-15, 1e-10, 1e-5] {
            let t = std::f64::consts::PI - d;
            let got = magnitude(&exp(&[0.0, t * 0.6, t * 0.8]));
            assert!((got - t).abs() <= 4.0 * f64::EPSILON * t, "{d}: {got}");
        }
        assert_eq!(magnitude(&identity::<f32>()), 0.0);
        assert_eq!(magnitude(&exp(&[1e-45f32, 0.0, 0.0])), 1e-45);
    }

    /// Issue #13: 2·atan2 of a subnormal |v|/q_w rounded the angle to 0; now it is log's angle.
    #[test]
    fn distance_of_subnormal_angles() {
        let i = exp(&[0.0f64; 3]);
        for t in [5e-324f64, 1e-323, 3e-320, 1e-310, 2.2e-308, 1e-300] {
            assert_eq!(distance(&i, &exp(&[t, 0.0, 0.0])), t, "{t:e}");
            assert_eq!(distance(&exp(&[0.0, 0.0, -t]), &i), t, "{t:e}");
        }
        let i = exp(&[0.0f32; 3]);
        for t in [1e-45f32, 3e-44, 1e-40, 1.2e-38] {
            assert_eq!(distance(&i, &exp(&[0.0, t, 0.0])), t, "{t:e}");
        }
        // both sides of the series switch (|v|/q_w = 1e-4, θ ≈ 2e-4) agree with log's angle
        let mut t = 2.0 * f64::LOG_SERIES_MAX;
        for _ in 0..4 {
            t = t.next_down();
        }
        for _ in 0..8 {
            let r = exp(&[0.0, t * 0.6, t * 0.8]);
            let l = super::super::norm3(&log(&r));
            assert!(
                (distance(&i_f64(), &r) - l).abs() <= 2.0 * f64::EPSILON * t,
                "{t:e}"
            );
            t = t.next_up();
        }
    }

    fn i_f64() -> Mat3<f64> {
        exp(&[0.0; 3])
    }

    #[test]
    fn approx_equal_thresholds_and_nan() {
        let a = exp(&[0.3f64, -1.0, 2.5]);
        for (d, want) in [(0.0, true), (0.9e-8, true), (1.1e-8, false), (1.0, false)] {
            let b = compose(&a, &exp(&[0.0, d, 0.0]));
            assert_eq!(approx_equal(&a, &b, None), want, "{d}");
            assert_eq!(approx_equal(&b, &a, None), want, "{d}");
        }
        let a32 = exp(&[0.3f32, -1.0, 2.5]);
        for (d, want) in [(0.0f32, true), (0.9e-4, true), (1.1e-4, false)] {
            assert_eq!(
                approx_equal(&a32, &compose(&a32, &exp(&[d, 0.0, 0.0])), None),
                want
            );
        }
        let half = [[1.0f64, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]];
        assert!(approx_equal(&i_f64(), &half, Some(std::f64::consts::PI)));
        assert!(!approx_equal(&i_f64(), &half, Some(3.0)));
        let mut n = a;
        n[0][0] = f64::NAN;
        assert!(!approx_equal(&n, &a, None) && !approx_equal(&a, &n, Some(f64::INFINITY)));
        n[0][0] = f64::INFINITY;
        assert!(!approx_equal(&n, &n, None));
    }

    #[test]
    fn distance_near_pi() {
        let i = exp(&[0.0f64; 3]);
        for d in [0.0, 1e-15, 1e-10, 1e-5] {
            let t = std::f64::consts::PI - d;
            let got = distance(&i, &exp(&[0.0, t * 0.6, t * 0.8]));
            assert!((got - t).abs() <= 4.0 * f64::EPSILON * t, "{d}: {got}");
        }
    }
}
