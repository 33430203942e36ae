//! Rigid motions SE(3) and twists se(3) (MLS §2.3–2.4): exponential coordinates of rigid
//! motions, screws (Chasles' theorem) and the adjoint.
//!
//! Conventions (MLS): a rigid motion is the homogeneous matrix `g = [[R, p], [0, 1]]`, row-major
//! `[[T; 4]; 4]` with bottom row exactly (0, 0, 0, 1); a twist is `ξ = (v, ω)` — **translation
//! part first** (MLS §2.3). scipy, GTSAM and Modern Robotics use (ω, v): convert with
//! [`to_omega_first`] / [`from_omega_first`]. Column vectors, active motions: `act(g, x) = R x + p`.
//!
//! `exp(ξ) = [[exp(ω), J_l(ω)·v], [0, 1]]` (MLS eq. 2.36 rewritten with the SO(3) left Jacobian
//! J_l, which equals `((I − R) ŵ + ω ωᵀ)/θ²` for ω ≠ 0 and is exactly I at ω = 0, so pure
//! translations need no branch); `log(g) = (J_l⁻¹(ω)·p, ω)` with `ω = so3::log(R)`.
//! Both reuse the thresholded coefficient series of [`crate::so3`].
//!
//! Non-finite input gives NaN in the top three rows of that element's matrix (the bottom row
//! stays (0, 0, 0, 1)), or an all-NaN twist; nothing panics.

// Fixed-size block loops read clearer with indices.
#![allow(clippy::needless_range_loop)]

pub mod batch;
mod convert;
mod group_ops;
mod jacobian;
mod kernels;
mod kernels_jacobian;
mod overflow;
mod screw;
mod validate;

pub use crate::Check;
pub use convert::{
    DualQuat, Pose7, from_dual_quat, from_pose7, from_rotation_translation, to_dual_quat, to_pose7,
    to_rotation_translation,
};
pub use group_ops::{distance, identity, mean, minus, plus};
pub use jacobian::{
    coupling, left_jacobian, left_jacobian_inv, right_jacobian, right_jacobian_inv,
};
pub use screw::{Screw, from_screw, interpolate, to_screw};
pub use validate::{Diagnostics, diagnostics, is_transform};

use crate::Real;
use crate::linalg::finite;
use crate::so3::{self, Mat3, Vec3};
use core::fmt;

/// A twist ξ = (v, ω) ∈ se(3) ≅ ℝ⁶, translation part first (MLS order).
pub type Twist<T> = [T; 6];
/// A 4×4 homogeneous matrix, row-major.
pub type Mat4<T> = [[T; 4]; 4];
/// A 6×6 matrix (adjoints, Jacobians) in the (v, ω) order, row-major.
pub type Mat6<T> = [[T; 6]; 6];

/// Why a matrix was rejected as a rigid motion (SE(3) or SE(2)).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Invalid<T> {
    /// The rotation block is not a rotation (see [`so3::Invalid`]).
    Rotation(so3::Invalid<T>),
    /// The bottom row differs from (0, …, 0, 1) by more than the tolerance.
    BottomRow {
        /// max |bottom row − (0, …, 0, 1)|.
        defect: T,
        /// The tolerance exceeded.
        tol: T,
    },
}

impl<T: Real> fmt::Display for Invalid<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Invalid::Rotation(r) => write!(f, "not a rigid motion: rotation block is {r}"),
            Invalid::BottomRow { defect, tol } => write!(
                f,
                "not a rigid motion: bottom row must be (0, ..., 0, 1), max deviation {defect} \
                 (tolerance {tol})"
            ),
        }
    }
}

impl<T: Real> core::error::Error for Invalid<T> {}

#[inline(always)]
fn split<T: Real>(xi: &Twist<T>) -> (Vec3<T>, Vec3<T>) {
    ([xi[0], xi[1], xi[2]], [xi[3], xi[4], xi[5]])
}

/// The rotation block and the translation column of `g`.
#[inline(always)]
pub(crate) fn parts<T: Real>(g: &Mat4<T>) -> (Mat3<T>, Vec3<T>) {
    (
        [
            [g[0][0], g[0][1], g[0][2]],
            [g[1][0], g[1][1], g[1][2]],
            [g[2][0], g[2][1], g[2][2]],
        ],
        [g[0][3], g[1][3], g[2][3]],
    )
}

/// `[[r, p], [0, 1]]`.
#[inline(always)]
pub(crate) fn assemble<T: Real>(r: &Mat3<T>, p: &Vec3<T>) -> Mat4<T> {
    let (o, l) = (T::ZERO, T::ONE);
    [
        [r[0][0], r[0][1], r[0][2], p[0]],
        [r[1][0], r[1][1], r[1][2], p[1]],
        [r[2][0], r[2][1], r[2][2], p[2]],
        [o, o, o, l],
    ]
}

/// The motion of a non-finite input: NaN above, (0, 0, 0, 1) below.
#[inline(always)]
pub(crate) fn nan4<T: Real>() -> Mat4<T> {
    assemble(&[[T::NAN; 3]; 3], &[T::NAN; 3])
}

/// The 4×4 matrix of a twist: `hat(ξ) = [[hat(ω), v], [0, 0]]` (MLS §2.3). Exact.
///
/// ```
/// use expcoords::se3::hat;
/// let x = hat(&[1.0f64, 2.0, 3.0, 4.0, 5.0, 6.0]);
/// assert_eq!(x[0], [0.0, -6.0, 5.0, 1.0]);
/// assert_eq!(x[3], [0.0; 4]);
/// ```
#[inline]
pub fn hat<T: Real>(xi: &Twist<T>) -> Mat4<T> {
    let (v, w) = split(xi);
    let s = so3::hat(&w);
    let o = T::ZERO;
    [
        [s[0][0], s[0][1], s[0][2], v[0]],
        [s[1][0], s[1][1], s[1][2], v[1]],
        [s[2][0], s[2][1], s[2][2], v[2]],
        [o, o, o, o],
    ]
}

/// The twist of a 4×4 matrix, the inverse of [`hat`]: v = the last column, ω = the vector of the
/// skew part of the 3×3 block (so `vee(hat(ξ)) == ξ` bitwise). The bottom row is ignored.
///
/// ```
/// use expcoords::se3::{hat, vee};
/// let xi = [1.0f64, -2.0, 3.0, 1e-300, 0.5, -7.0];
/// assert_eq!(vee(&hat(&xi)), xi);
/// ```
#[inline]
pub fn vee<T: Real>(x: &Mat4<T>) -> Twist<T> {
    let (s, v) = parts(x);
    let w = so3::vee(&s);
    [v[0], v[1], v[2], w[0], w[1], w[2]]
}

/// The exponential of a twist: `exp(hat(ξ)) = [[exp(ω), J_l(ω)·v], [0, 1]]` (MLS eq. 2.36 and
/// §2.3; Solà et al. eq. 172).
///
/// R = [`so3::exp`]`(ω)` (≤ 4 eps entrywise for θ ≤ 10), p = [`so3::left_jacobian_apply`]`(ω, v)`
/// (no cancellation at any θ; at ω = 0 exactly p = v, the pure translation of MLS §2.3).
/// Any finite ξ gives a finite matrix with an orthogonal R and bottom row exactly (0, 0, 0, 1);
/// NaN or ±∞ anywhere gives NaN in the top three rows.
///
/// ```
/// use expcoords::se3::exp;
/// // A prismatic joint, ξ = (v, 0): a pure translation by v (MLS §2.3).
/// let g = exp(&[1.0f64, 2.0, 3.0, 0.0, 0.0, 0.0]);
/// assert_eq!(g, [[1.0, 0.0, 0.0, 1.0], [0.0, 1.0, 0.0, 2.0], [0.0, 0.0, 1.0, 3.0], [0.0, 0.0, 0.0, 1.0]]);
/// ```
#[inline]
pub fn exp<T: Real>(xi: &Twist<T>) -> Mat4<T> {
    if !finite(xi) {
        return nan4();
    }
    let (v, w) = split(xi);
    assemble(&so3::exp(&w), &so3::left_jacobian_apply(&w, &v))
}

/// Principal exponential coordinates of a rigid motion: ω = [`so3::log`]`(R)` with |ω| ∈ [0, π],
/// v = [`so3::left_jacobian_inv_apply`]`(ω, p)` (MLS §2.3; Solà et al. eq. 173).
///
/// Exact at θ = 0 (v = p bitwise when R = I) and near and at θ = π (θ ≤ π keeps J_l⁻¹ far from
/// its first pole at 2π; at exactly π the sign rule of [`so3::log`] picks ω). No validation:
/// see [`log_checked`]. The bottom row is ignored. Non-finite input gives NaN.
///
/// ```
/// use expcoords::se3::{exp, log};
/// let xi = [0.3f64, -1.0, 2.0, 1e-9, 2e-9, -3e-9];
/// let back = log(&exp(&xi));
/// assert!((0..6).all(|i| (back[i] - xi[i]).abs() <= 1e-15 * xi[i].abs().max(1e-9)));
/// ```
#[inline]
pub fn log<T: Real>(g: &Mat4<T>) -> Twist<T> {
    if !finite(g) {
        return [T::NAN; 6];
    }
    let (r, p) = parts(g);
    let w = so3::log(&r);
    let v = so3::left_jacobian_inv_apply(&w, &p);
    [v[0], v[1], v[2], w[0], w[1], w[2]]
}

/// Checks that `g` is a rigid motion within `tol`: the rotation block passes
/// [`so3::is_rotation`]-style checks (det > 0, max|RᵀR − I| ≤ tol) and the bottom row is within
/// `tol` of (0, 0, 0, 1). Non-finite matrices pass (their results are NaN).
pub fn check<T: Real>(g: &Mat4<T>, tol: T) -> Result<(), Invalid<T>> {
    if !finite(g) {
        return Ok(());
    }
    let (r, _) = parts(g);
    so3::check::rotation_test(&r, tol).map_err(Invalid::Rotation)?;
    let b = g[3];
    let defect = b[0]
        .abs()
        .max(b[1].abs())
        .max(b[2].abs())
        .max((b[3] - T::ONE).abs());
    if defect > tol {
        return Err(Invalid::BottomRow { defect, tol });
    }
    Ok(())
}

/// The motion to use for `g` under `mode`: `g` itself after [`check`] ([`Check::Raise`]), `g`
/// with its rotation block replaced by the nearest rotation ([`Check::Project`]; the bottom row
/// is kept, [`log`] ignores it), or `g` unchecked.
///
/// ```
/// use expcoords::se3::{Check, Invalid, validated};
/// let mut g = [[1.0f64, 0.0, 0.0, 1.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]];
/// g[0][0] = 1.1;
/// assert!(matches!(validated(&g, Check::default()), Err(Invalid::Rotation(_))));
/// assert_eq!(validated(&g, Check::Project).unwrap()[0], [1.0, 0.0, 0.0, 1.0]);
/// ```
#[inline]
pub fn validated<T: Real>(g: &Mat4<T>, mode: Check<T>) -> Result<Mat4<T>, Invalid<T>> {
    match mode {
        Check::Raise { tol } => check(g, tol).map(|()| *g),
        Check::Project => {
            let r = so3::nearest_rotation(&parts(g).0);
            let mut h = *g;
            for (row, ri) in h.iter_mut().zip(r) {
                row[..3].copy_from_slice(&ri);
            }
            Ok(h)
        }
        Check::Unchecked => Ok(*g),
    }
}

/// [`log`] after [`check`]: an error for a matrix that is not a rigid motion within `tol`.
///
/// ```
/// use expcoords::se3::{Invalid, log_checked};
/// let mut g = [[1.0f64, 0.0, 0.0, 1.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]];
/// assert_eq!(log_checked(&g, 1e-5), Ok([1.0, 0.0, 0.0, 0.0, 0.0, 0.0]));
/// g[3][0] = 0.5;
/// assert!(matches!(log_checked(&g, 1e-5), Err(Invalid::BottomRow { .. })));
/// ```
pub fn log_checked<T: Real>(g: &Mat4<T>, tol: T) -> Result<Twist<T>, Invalid<T>> {
    check(g, tol)?;
    Ok(log(g))
}

/// (v, ω) → (ω, v): the twist order of scipy, GTSAM and Modern Robotics. Exact.
///
/// ```
/// use expcoords::se3::{from_omega_first, to_omega_first};
/// let xi = [1.0f64, 2.0, 3.0, 4.0, 5.0, 6.0];
/// assert_eq!(to_omega_first(&xi), [4.0, 5.0, 6.0, 1.0, 2.0, 3.0]);
/// assert_eq!(from_omega_first(&to_omega_first(&xi)), xi);
/// ```
#[inline]
pub fn to_omega_first<T: Real>(xi: &Twist<T>) -> Twist<T> {
    [xi[3], xi[4], xi[5], xi[0], xi[1], xi[2]]
}

/// (ω, v) → (v, ω), the inverse of [`to_omega_first`]. Exact.
///
/// ```
/// use expcoords::se3::from_omega_first;
/// assert_eq!(from_omega_first(&[4.0f64, 5.0, 6.0, 1.0, 2.0, 3.0]), [1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
/// ```
#[inline]
pub fn from_omega_first<T: Real>(xi: &Twist<T>) -> Twist<T> {
    [xi[3], xi[4], xi[5], xi[0], xi[1], xi[2]]
}

/// The composition `a · b` (apply `b` first): `[[R_a R_b, R_a p_b + p_a], [0, 1]]` (MLS §2.3).
///
/// Only the top three rows are multiplied; the bottom row of the result is exactly (0, 0, 0, 1).
/// No validation. A non-finite entry gives NaN in the top rows.
///
/// ```
/// use expcoords::se3::{compose, exp};
/// let a = exp(&[1.0f64, 0.0, 0.0, 0.0, 0.0, 0.0]);
/// assert_eq!(compose(&a, &a)[0][3], 2.0);
/// ```
#[inline]
pub fn compose<T: Real>(a: &Mat4<T>, b: &Mat4<T>) -> Mat4<T> {
    if !(finite(a) && finite(b)) {
        return nan4();
    }
    let (ra, pa) = parts(a);
    let (rb, pb) = parts(b);
    let r = so3::compose(&ra, &rb);
    let q = so3::act(&ra, &pb);
    assemble(&r, &[q[0] + pa[0], q[1] + pa[1], q[2] + pa[2]])
}

/// The inverse motion `[[Rᵀ, −Rᵀ p], [0, 1]]` (MLS §2.3). Non-finite input gives NaN.
///
/// ```
/// use expcoords::se3::{exp, inverse};
/// let g = exp(&[0.0f64, 0.0, 1.0, 0.0, 0.0, 0.0]);
/// assert_eq!(inverse(&g)[2][3], -1.0);
/// ```
#[inline]
pub fn inverse<T: Real>(g: &Mat4<T>) -> Mat4<T> {
    if !finite(g) {
        return nan4();
    }
    let (r, p) = parts(g);
    let rt = so3::inverse(&r);
    let q = so3::act(&rt, &p);
    assemble(&rt, &[-q[0], -q[1], -q[2]])
}

/// The action on a point, `R x + p` (MLS §2.3). Non-finite input gives NaN.
///
/// ```
/// use expcoords::se3::{act, exp};
/// let g = exp(&[1.0f64, 2.0, 3.0, 0.0, 0.0, 0.0]);
/// assert_eq!(act(&g, &[1.0, 1.0, 1.0]), [2.0, 3.0, 4.0]);
/// ```
#[inline]
pub fn act<T: Real>(g: &Mat4<T>, x: &Vec3<T>) -> Vec3<T> {
    if !(finite(g) && finite(x)) {
        return [T::NAN; 3];
    }
    let (r, p) = parts(g);
    let q = so3::act(&r, x);
    [q[0] + p[0], q[1] + p[1], q[2] + p[2]]
}

/// The adjoint of a rigid motion in the (v, ω) order, `Ad_g = [[R, hat(p) R], [0, R]]`
/// (MLS §2.4), so that `g · exp(ξ) · g⁻¹ = exp(Ad_g ξ)`. Non-finite input gives all NaN.
///
/// ```
/// use expcoords::se3::{adjoint, exp};
/// let g = exp(&[1.0f64, 0.0, 0.0, 0.0, 0.0, 0.0]);
/// let ad = adjoint(&g);
/// assert_eq!(ad[1][5], -1.0); // hat(p) = hat(e₁): row 1, column 2 is −p₀
/// ```
#[inline]
pub fn adjoint<T: Real>(g: &Mat4<T>) -> Mat6<T> {
    if !finite(g) {
        return [[T::NAN; 6]; 6];
    }
    let (r, p) = parts(g);
    let q = so3::compose(&so3::hat(&p), &r);
    let o = T::ZERO;
    // Written out row by row (no zero-filled matrix to overwrite: measured 2x faster per
    // element in the batch bindings).
    [
        [r[0][0], r[0][1], r[0][2], q[0][0], q[0][1], q[0][2]],
        [r[1][0], r[1][1], r[1][2], q[1][0], q[1][1], q[1][2]],
        [r[2][0], r[2][1], r[2][2], q[2][0], q[2][1], q[2][2]],
        [o, o, o, r[0][0], r[0][1], r[0][2]],
        [o, o, o, r[1][0], r[1][1], r[1][2]],
        [o, o, o, r[2][0], r[2][1], r[2][2]],
    ]
}

/// Whether two rigid motions are the same within tolerances: the rotation blocks within the
/// geodesic angle `atol` ([`so3::approx_equal`], θ = |log(R₁ᵀR₂)|; `None`:
/// [`so3::approx_equal_tol`], 1e-8 rad f64, 1e-4 rad f32) **and** the translations within the
/// Euclidean distance `atol_translation`, |p₁ − p₂| ≤ `atol_translation` (`None`: the same
/// numbers, in the units of p). Both tolerances are absolute: for translations of size L the
/// default suits L up to about 1e7 (f64; rounding is eps·L) or 1e2 (f32); pass your own for
/// larger ones. The bottom rows are not compared. False when either matrix has a NaN or ±∞
/// (NaN is never close, as in `numpy.isclose`); |p₁ − p₂| is formed without overflow.
///
/// ```
/// use expcoords::se3::{approx_equal, exp};
/// let g = exp(&[1.0f64, 2.0, 3.0, 0.1, 0.2, 0.3]);
/// let mut h = g;
/// h[0][3] += 1e-9;
/// assert!(approx_equal(&g, &h, None, None));
/// assert!(!approx_equal(&g, &h, None, Some(1e-10)));
/// ```
#[inline]
pub fn approx_equal<T: Real>(
    a: &Mat4<T>,
    b: &Mat4<T>,
    atol: Option<T>,
    atol_translation: Option<T>,
) -> bool {
    let (ra, pa) = parts(a);
    let (rb, pb) = parts(b);
    let d = [pa[0] - pb[0], pa[1] - pb[1], pa[2] - pb[2]];
    let tol = atol_translation.unwrap_or_else(so3::approx_equal_tol);
    so3::approx_equal(&ra, &rb, atol) && so3::norm3(&d) <= tol
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn approx_equal_tolerances() {
        let g = exp(&[1.0f64, -2.0, 0.5, 0.3, -0.2, 0.9]);
        let turn = exp(&[0.0, 0.0, 0.0, 0.0, 2e-8, 0.0]);
        assert!(!approx_equal(&g, &compose(&g, &turn), None, None));
        assert!(approx_equal(&g, &compose(&g, &turn), Some(3e-8), Some(1.0)));
        for (dp, want) in [(0.9e-8, true), (1.1e-8, false)] {
            let mut h = g;
            h[1][3] += dp;
            assert_eq!(approx_equal(&g, &h, None, None), want, "{dp}");
        }
        // |p1 − p2| without overflow: (MAX, −MAX, 0) apart is far, not NaN or "equal"
        let mut a = g;
        let mut b = g;
        (a[0][3], a[1][3], b[0][3], b[1][3]) = (f64::MAX, -f64::MAX, -f64::MAX, f64::MAX);
        assert!(!approx_equal(&a, &b, None, Some(f64::MAX)));
        assert!(approx_equal(&a, &a, None, None));
        let mut n = g;
        n[2][3] = f64::NAN;
        assert!(!approx_equal(&n, &g, None, None) && !approx_equal(&g, &n, None, None));
        let g32 = exp(&[1.0f32, -2.0, 0.5, 0.3, -0.2, 0.9]);
        let mut h32 = g32;
        h32[0][3] += 5e-5;
        assert!(approx_equal(&g32, &h32, None, None));
        assert!(!approx_equal(&g32, &h32, None, Some(1e-5)));
    }

    #[test]
    fn revolute_joint_of_mls() {
        // ξ = (−ω × q, ω) with |ω| = 1: exp(ξθ) = [[R, (I − R) q], [0, 1]] (MLS eq. 2.36).
        let (w, q, th) = ([0.0f64, 0.0, 1.0], [1.0f64, 2.0, 0.5], 0.7f64);
        let v = [
            w[2] * q[1] - w[1] * q[2],
            w[0] * q[2] - w[2] * q[0],
            w[1] * q[0] - w[0] * q[1],
        ];
        let xi = [
            v[0] * th,
            v[1] * th,
            v[2] * th,
            w[0] * th,
            w[1] * th,
            w[2] * th,
        ];
        let g = exp(&xi);
        let (r, p) = parts(&g);
        for i in 0..3 {
            let want = q[i] - (r[i][0] * q[0] + r[i][1] * q[1] + r[i][2] * q[2]);
            assert!((p[i] - want).abs() < 4e-16, "{i}");
        }
        assert_eq!(g[3], [0.0, 0.0, 0.0, 1.0]);
    }

    #[test]
    fn log_of_exp_and_identities() {
        let xi = [0.3f64, -1.0, 2.0, 0.5, -0.4, 1.1];
        let back = log(&exp(&xi));
        for i in 0..6 {
            assert!((back[i] - xi[i]).abs() < 1e-15);
        }
        let g = exp(&xi);
        let e = compose(&g, &inverse(&g));
        for i in 0..4 {
            for j in 0..4 {
                let want = if i == j { 1.0 } else { 0.0 };
                assert!((e[i][j] - want).abs() < 1e-15);
            }
        }
        assert_eq!(
            log(&exp(&[1.0f64, 2.0, 3.0, 0.0, 0.0, 0.0])),
            [1.0, 2.0, 3.0, 0.0, 0.0, 0.0]
        );
    }

    #[test]
    fn nan_and_checks() {
        let g = exp(&[f64::NAN, 0.0, 0.0, 0.0, 0.0, 0.0]);
        assert!(g[..3].iter().flatten().all(|x| x.is_nan()));
        assert_eq!(g[3], [0.0, 0.0, 0.0, 1.0]);
        assert!(log(&g).iter().all(|x| x.is_nan()));
        let mut h = exp(&[0.0f64, 0.0, 0.0, 0.1, 0.0, 0.0]);
        h[0][0] = -h[0][0];
        assert!(matches!(log_checked(&h, 1e-5), Err(Invalid::Rotation(_))));
    }
}
