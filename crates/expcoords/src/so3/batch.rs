//! Batch forms over slices: element `i` of the output is the single-element function of element
//! `i` of the input, bitwise. Serial; parallelise by splitting the slices (the Python bindings do).
//!
//! ```
//! use expcoords::so3::{self, batch};
//! let w = [[0.1f64, 0.2, 0.3], [0.0, 0.0, 0.0]];
//! let mut r = [[[0.0; 3]; 3]; 2];
//! batch::exp(&w, &mut r).unwrap();
//! assert_eq!(r[0], so3::exp(&w[0]));
//! let mut back = [[0.0; 3]; 2];
//! batch::log(&r, &mut back, so3::Check::Raise { tol: 1e-5 }).unwrap();
//! assert_eq!(back[1], [0.0; 3]);
//! ```

use super::jacobian::Which;
use super::kernels_quat::{self, ToVector};
use super::{
    Check, Error, Mat3, Vec3, kernels_distance, kernels_euler, kernels_group, kernels_jacobian,
};
use crate::Real;
use crate::batch::{map, same_len, try_map};

/// [`super::hat`] of each vector.
pub fn hat<T: Real>(w: &[Vec3<T>], out: &mut [Mat3<T>]) -> Result<(), Error<T>> {
    map(w, out, super::hat)
}

/// [`super::vee`] of each matrix, checked with [`super::vee_checked`] when `tol` is given.
pub fn vee<T: Real>(s: &[Mat3<T>], out: &mut [Vec3<T>], tol: Option<T>) -> Result<(), Error<T>> {
    match tol {
        Some(tol) => try_map(s, out, |m| super::vee_checked(m, tol)),
        None => map(s, out, super::vee),
    }
}

/// [`super::exp`] of each vector.
///
/// Vectorised (AVX2 or AVX-512F where the CPU has it, detected at run time); bitwise equal to
/// [`super::exp`] of each element.
pub fn exp<T: Real>(w: &[Vec3<T>], out: &mut [Mat3<T>]) -> Result<(), Error<T>> {
    same_len(w, out)?;
    super::kernels::exp_slice(w, out);
    Ok(())
}

/// [`super::log`] of each matrix, validated or projected as `check` says.
///
/// Vectorised like [`exp`]; bitwise equal to [`super::log_checked`] / [`super::log`] of each
/// element.
pub fn log<T: Real>(r: &[Mat3<T>], out: &mut [Vec3<T>], check: Check<T>) -> Result<(), Error<T>> {
    same_len(r, out)?;
    match fused(check) {
        Some(tol) => invalid(super::kernels::log_slice(r, out, tol)),
        None => projected1(r, out, super::log),
    }
}

/// [`super::nearest_rotation`] of each matrix.
pub fn nearest_rotation<T: Real>(r: &[Mat3<T>], out: &mut [Mat3<T>]) -> Result<(), Error<T>> {
    map(r, out, super::nearest_rotation)
}

/// [`super::axis_angle`] of each matrix.
pub fn axis_angle<T: Real>(r: &[Mat3<T>], out: &mut [(Vec3<T>, T)]) -> Result<(), Error<T>> {
    map(r, out, super::axis_angle)
}

/// [`super::diagnostics`] of each matrix.
pub fn diagnostics<T: Real>(
    r: &[Mat3<T>],
    out: &mut [super::Diagnostics<T>],
) -> Result<(), Error<T>> {
    map(r, out, super::diagnostics)
}

/// Checks that two inputs and an output have one length.
fn same_len3<A, B, C, T>(a: &[A], b: &[B], out: &[C]) -> Result<(), Error<T>> {
    same_len(a, b)?;
    same_len(a, out)
}

/// [`super::log_branch`] of each matrix with its own branch index.
///
/// ```
/// use expcoords::so3::{self, batch};
/// let r = [so3::exp(&[0.0f64, 0.0, 0.5]); 2];
/// let mut out = [[0.0; 3]; 2];
/// batch::log_branch(&r, &[0, -1], &mut out).unwrap();
/// assert_eq!(out[1], so3::log_branch(&r[1], -1));
/// ```
pub fn log_branch<T: Real>(r: &[Mat3<T>], k: &[i64], out: &mut [Vec3<T>]) -> Result<(), Error<T>> {
    same_len3(r, k, out)?;
    for ((o, m), &k) in out.iter_mut().zip(r).zip(k) {
        *o = super::log_branch(m, k);
    }
    Ok(())
}

/// [`super::log_near`] of each matrix with its own reference.
pub fn log_near<T: Real>(
    r: &[Mat3<T>],
    reference: &[Vec3<T>],
    out: &mut [Vec3<T>],
) -> Result<(), Error<T>> {
    same_len3(r, reference, out)?;
    for ((o, m), w) in out.iter_mut().zip(r).zip(reference) {
        *o = super::log_near(m, w);
    }
    Ok(())
}

/// [`super::unwrap`] of consecutive lanes of `lane` vectors each (`w.len()` a multiple of
/// `lane`; a `lane` of 0 needs an empty `w`), in place.
///
/// ```
/// use expcoords::so3::batch;
/// let mut w = [[0.0f64, 0.0, 3.0], [0.0, 0.0, -3.0], [1.0, 0.0, 0.0], [-1.0, 0.0, 0.0]];
/// batch::unwrap(&mut w, 2).unwrap();
/// assert!((w[1][2] - (2.0 * std::f64::consts::PI - 3.0)).abs() < 1e-15);
/// assert_eq!(w[3], [-1.0, 0.0, 0.0]);
/// ```
pub fn unwrap<T: Real>(w: &mut [Vec3<T>], lane: usize) -> Result<(), Error<T>> {
    if lane == 0 || !w.len().is_multiple_of(lane) {
        if w.is_empty() {
            return Ok(());
        }
        return Err(Error::Length {
            input: w.len(),
            output: lane,
        });
    }
    for seq in w.chunks_mut(lane) {
        super::unwrap(seq);
    }
    Ok(())
}

/// [`super::equivalent`] of each pair.
///
/// Vectorised like [`exp`]; bitwise equal to [`super::equivalent`] of each pair.
pub fn equivalent<T: Real>(
    w1: &[Vec3<T>],
    w2: &[Vec3<T>],
    out: &mut [bool],
    tol: Option<T>,
) -> Result<(), Error<T>> {
    same_len3(w1, w2, out)?;
    kernels_distance::equivalent_slice(w1, w2, out, tol);
    Ok(())
}

/// [`super::left_jacobian`] of each vector.
pub fn left_jacobian<T: Real>(w: &[Vec3<T>], out: &mut [Mat3<T>]) -> Result<(), Error<T>> {
    same_len(w, out)?;
    kernels_jacobian::matrix_slice(w, out, Which::Left);
    Ok(())
}

/// [`super::right_jacobian`] of each vector.
pub fn right_jacobian<T: Real>(w: &[Vec3<T>], out: &mut [Mat3<T>]) -> Result<(), Error<T>> {
    same_len(w, out)?;
    kernels_jacobian::matrix_slice(w, out, Which::Right);
    Ok(())
}

/// [`super::left_jacobian_inv`] of each vector.
pub fn left_jacobian_inv<T: Real>(w: &[Vec3<T>], out: &mut [Mat3<T>]) -> Result<(), Error<T>> {
    same_len(w, out)?;
    kernels_jacobian::matrix_slice(w, out, Which::LeftInv);
    Ok(())
}

/// [`super::right_jacobian_inv`] of each vector.
pub fn right_jacobian_inv<T: Real>(w: &[Vec3<T>], out: &mut [Mat3<T>]) -> Result<(), Error<T>> {
    same_len(w, out)?;
    kernels_jacobian::matrix_slice(w, out, Which::RightInv);
    Ok(())
}

/// [`super::exp_derivative`] of each vector: `out[k][i]` = ∂exp(w_k)/∂wᵢ.
pub fn exp_derivative<T: Real>(w: &[Vec3<T>], out: &mut [[Mat3<T>; 3]]) -> Result<(), Error<T>> {
    same_len(w, out)?;
    kernels_jacobian::exp_derivative_slice(w, out);
    Ok(())
}

/// [`super::left_jacobian_apply`] of each pair `(w[k], v[k])`.
///
/// ```
/// use expcoords::so3::{self, batch};
/// let (w, v) = ([[0.1f64, 0.2, 0.3]; 2], [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]);
/// let mut out = [[0.0; 3]; 2];
/// batch::left_jacobian_apply(&w, &v, &mut out).unwrap();
/// assert_eq!(out[1], so3::left_jacobian_apply(&w[1], &v[1]));
/// ```
pub fn left_jacobian_apply<T: Real>(
    w: &[Vec3<T>],
    v: &[Vec3<T>],
    out: &mut [Vec3<T>],
) -> Result<(), Error<T>> {
    same_len3(w, v, out)?;
    kernels_jacobian::apply_slice(w, v, out, Which::Left);
    Ok(())
}

/// [`super::right_jacobian_apply`] of each pair `(w[k], v[k])`.
pub fn right_jacobian_apply<T: Real>(
    w: &[Vec3<T>],
    v: &[Vec3<T>],
    out: &mut [Vec3<T>],
) -> Result<(), Error<T>> {
    same_len3(w, v, out)?;
    kernels_jacobian::apply_slice(w, v, out, Which::Right);
    Ok(())
}

/// [`super::left_jacobian_inv_apply`] of each pair `(w[k], v[k])`.
pub fn left_jacobian_inv_apply<T: Real>(
    w: &[Vec3<T>],
    v: &[Vec3<T>],
    out: &mut [Vec3<T>],
) -> Result<(), Error<T>> {
    same_len3(w, v, out)?;
    kernels_jacobian::apply_slice(w, v, out, Which::LeftInv);
    Ok(())
}

/// [`super::right_jacobian_inv_apply`] of each pair `(w[k], v[k])`.
pub fn right_jacobian_inv_apply<T: Real>(
    w: &[Vec3<T>],
    v: &[Vec3<T>],
    out: &mut [Vec3<T>],
) -> Result<(), Error<T>> {
    same_len3(w, v, out)?;
    kernels_jacobian::apply_slice(w, v, out, Which::RightInv);
    Ok(())
}

// --- toolkit: group operations, quaternions, interpolation, parametrisations ---

/// [`super::compose`] of each pair.
///
/// ```
/// use expcoords::so3::{self, batch};
/// let a = [so3::exp(&[0.1f64, 0.2, 0.3])];
/// let mut out = [[[0.0; 3]; 3]];
/// batch::compose(&a, &a, &mut out).unwrap();
/// assert_eq!(out[0], so3::compose(&a[0], &a[0]));
/// ```
pub fn compose<T: Real>(a: &[Mat3<T>], b: &[Mat3<T>], out: &mut [Mat3<T>]) -> Result<(), Error<T>> {
    same_len3(a, b, out)?;
    kernels_group::compose_slice(a, b, out);
    Ok(())
}

/// [`super::inverse`] of each matrix.
pub fn inverse<T: Real>(r: &[Mat3<T>], out: &mut [Mat3<T>]) -> Result<(), Error<T>> {
    same_len(r, out)?;
    kernels_group::inverse_slice(r, out);
    Ok(())
}

/// [`super::adjoint`] of each matrix.
pub fn adjoint<T: Real>(r: &[Mat3<T>], out: &mut [Mat3<T>]) -> Result<(), Error<T>> {
    same_len(r, out)?;
    kernels_group::adjoint_slice(r, out);
    Ok(())
}

/// [`super::act`] of each pair.
pub fn act<T: Real>(r: &[Mat3<T>], v: &[Vec3<T>], out: &mut [Vec3<T>]) -> Result<(), Error<T>> {
    same_len3(r, v, out)?;
    kernels_group::act_slice(r, v, out);
    Ok(())
}

/// [`super::plus`] of each pair.
pub fn plus<T: Real>(r: &[Mat3<T>], w: &[Vec3<T>], out: &mut [Mat3<T>]) -> Result<(), Error<T>> {
    same_len3(r, w, out)?;
    kernels_group::plus_slice(r, w, out);
    Ok(())
}

/// How a kernel with the rotation test fused in runs under `check`: `Some(tol)` for
/// [`Check::Raise`], `Some(None)` unchecked; `None` for [`Check::Project`], which the callers
/// run element by element on the nearest rotations.
fn fused<T: Real>(check: Check<T>) -> Option<Option<T>> {
    match check {
        Check::Raise { tol } => Some(Some(tol)),
        Check::Unchecked => Some(None),
        Check::Project => None,
    }
}

/// A kernel's first failure as the batch error.
fn invalid<V, T>(r: Result<V, (usize, super::Invalid<T>)>) -> Result<V, Error<T>> {
    r.map_err(|(index, reason)| Error::Invalid { index, reason })
}

/// `f` of each pair of nearest rotations ([`Check::Project`] of two inputs).
fn projected2<T: Real, V>(
    a: &[Mat3<T>],
    b: &[Mat3<T>],
    out: &mut [V],
    f: impl Fn(&Mat3<T>, &Mat3<T>) -> V,
) -> Result<(), Error<T>> {
    for ((o, x), y) in out.iter_mut().zip(a).zip(b) {
        *o = f(&super::nearest_rotation(x), &super::nearest_rotation(y));
    }
    Ok(())
}

/// `f` of each nearest rotation ([`Check::Project`] of one input).
fn projected1<T: Real, V>(
    r: &[Mat3<T>],
    out: &mut [V],
    f: impl Fn(&Mat3<T>) -> V,
) -> Result<(), Error<T>> {
    map(r, out, |m| f(&super::nearest_rotation(m)))
}

/// [`super::minus`] of each pair, both validated as `check` says (`a[i]` first: the error is
/// the first element at which either is not a rotation).
///
/// Vectorised like [`exp`] (the test fused into the kernel); bitwise equal to
/// [`super::minus`] of each pair.
///
/// ```
/// use expcoords::so3::{self, batch, Check, Error};
/// let a = [so3::exp(&[0.0f64, 0.0, 0.5]); 3];
/// let mut b = [so3::exp(&[0.0, 0.0, 0.2]); 3];
/// let mut out = [[0.0; 3]; 3];
/// batch::minus(&a, &b, &mut out, Check::default()).unwrap();
/// assert_eq!(out[2], so3::minus(&a[2], &b[2]));
/// b[1][0][0] = 2.0;
/// let e = batch::minus(&a, &b, &mut out, Check::default());
/// assert!(matches!(e, Err(Error::Invalid { index: 1, .. })));
/// ```
pub fn minus<T: Real>(
    a: &[Mat3<T>],
    b: &[Mat3<T>],
    out: &mut [Vec3<T>],
    check: Check<T>,
) -> Result<(), Error<T>> {
    same_len3(a, b, out)?;
    match fused(check) {
        Some(tol) => invalid(kernels_group::minus_slice(a, b, out, tol)),
        None => projected2(a, b, out, super::minus),
    }
}

/// [`super::distance`] of each pair, both validated as `check` says (as [`minus`]).
///
/// Vectorised like [`exp`]; bitwise equal to [`super::distance`] of each pair.
pub fn distance<T: Real>(
    a: &[Mat3<T>],
    b: &[Mat3<T>],
    out: &mut [T],
    check: Check<T>,
) -> Result<(), Error<T>> {
    same_len3(a, b, out)?;
    match fused(check) {
        Some(tol) => invalid(kernels_distance::distance_slice(a, b, out, tol)),
        None => projected2(a, b, out, super::distance),
    }
}

/// [`super::approx_equal`] of each pair (`atol` `None`: [`super::approx_equal_tol`]), both
/// validated as `check` says (as [`minus`]).
///
/// ```
/// use expcoords::so3::{self, batch};
/// let a = [so3::exp(&[0.1f64, 0.2, 0.3]); 2];
/// let b = [a[0], so3::exp(&[0.1, 0.2, 0.3 + 1e-6])];
/// let mut out = [false; 2];
/// batch::approx_equal(&a, &b, &mut out, None, so3::Check::default()).unwrap();
/// assert_eq!(out, [true, false]);
/// ```
pub fn approx_equal<T: Real>(
    a: &[Mat3<T>],
    b: &[Mat3<T>],
    out: &mut [bool],
    atol: Option<T>,
    check: Check<T>,
) -> Result<(), Error<T>> {
    same_len3(a, b, out)?;
    let atol = atol.unwrap_or_else(super::approx_equal_tol);
    match fused(check) {
        Some(tol) => invalid(kernels_distance::approx_equal_slice(a, b, out, atol, tol)),
        None => projected2(a, b, out, |x, y| super::approx_equal(x, y, Some(atol))),
    }
}

/// [`super::slerp`] of each pair at the matching `t`, both validated as `check` says (as
/// [`minus`]).
///
/// Vectorised like [`exp`]; bitwise equal to [`super::slerp`] of each triple.
pub fn slerp<T: Real>(
    a: &[Mat3<T>],
    b: &[Mat3<T>],
    t: &[T],
    out: &mut [Mat3<T>],
    check: Check<T>,
) -> Result<(), Error<T>> {
    same_len(a, t)?;
    same_len3(a, b, out)?;
    match fused(check) {
        Some(tol) => invalid(kernels_group::slerp_slice(a, b, t, out, tol)),
        None => {
            for (((o, x), y), &ti) in out.iter_mut().zip(a).zip(b).zip(t) {
                let (x, y) = (super::nearest_rotation(x), super::nearest_rotation(y));
                *o = super::slerp(&x, &y, ti);
            }
            Ok(())
        }
    }
}

/// [`super::to_quat`] of each matrix (`[w, x, y, z]`), validated as `check` says.
///
/// Vectorised like [`exp`] (the test fused into the kernel); bitwise equal to
/// [`super::to_quat`] of each matrix.
pub fn to_quat<T: Real>(
    r: &[Mat3<T>],
    out: &mut [super::Quat<T>],
    canonical: bool,
    check: Check<T>,
) -> Result<(), Error<T>> {
    same_len(r, out)?;
    match fused(check) {
        Some(tol) => invalid(kernels_quat::to_quat_slice(r, out, canonical, tol)),
        None => projected1(r, out, |m| super::to_quat(m, canonical)),
    }
}

/// [`super::from_quat`] of each quaternion; stops at the first zero quaternion.
pub fn from_quat<T: Real>(q: &[super::Quat<T>], out: &mut [Mat3<T>]) -> Result<(), Error<T>> {
    same_len(q, out)?;
    kernels_quat::from_quat_slice(q, out)
        .map_err(|(index, reason)| Error::Invalid { index, reason })
}

/// [`super::rotvec_from_quat`] of each quaternion; stops at the first zero quaternion.
pub fn rotvec_from_quat<T: Real>(
    q: &[super::Quat<T>],
    out: &mut [Vec3<T>],
) -> Result<(), Error<T>> {
    same_len(q, out)?;
    kernels_quat::rotvec_from_quat_slice(q, out)
        .map_err(|(index, reason)| Error::Invalid { index, reason })
}

/// [`super::quat_from_rotvec`] of each rotation vector.
pub fn quat_from_rotvec<T: Real>(
    w: &[Vec3<T>],
    out: &mut [super::Quat<T>],
) -> Result<(), Error<T>> {
    same_len(w, out)?;
    kernels_quat::quat_from_rotvec_slice(w, out);
    Ok(())
}

/// [`super::to_euler`] of each matrix (the frame of `seq` is built once), validated as
/// `check` says.
///
/// Vectorised like [`exp`]; bitwise equal to [`super::to_euler`] of each element.
pub fn to_euler<T: Real>(
    r: &[Mat3<T>],
    seq: super::EulerSeq,
    out: &mut [Vec3<T>],
    check: Check<T>,
) -> Result<(), Error<T>> {
    to_euler_locked(r, seq, out, check).map(drop)
}

/// [`super::to_euler_locked`] of each matrix, validated as `check` says: the angles, and
/// whether any element is exactly at the gimbal lock.
///
/// Vectorised like [`exp`]; bitwise equal to [`super::to_euler_locked`] of each element.
///
/// ```
/// use expcoords::so3::{self, batch, EulerSeq};
/// let seq = EulerSeq::parse("ZYZ").unwrap();
/// let r = [so3::from_euler(seq, &[0.3f64, 0.0, -0.7]), so3::exp(&[0.1, 0.2, 0.3])];
/// let mut out = [[0.0; 3]; 2];
/// assert!(batch::to_euler_locked(&r, seq, &mut out, so3::Check::default()).unwrap());
/// assert_eq!(out[1], so3::to_euler(&r[1], seq));
/// ```
pub fn to_euler_locked<T: Real>(
    r: &[Mat3<T>],
    seq: super::EulerSeq,
    out: &mut [Vec3<T>],
    check: Check<T>,
) -> Result<bool, Error<T>> {
    same_len(r, out)?;
    let frame = seq.frame();
    match fused(check) {
        Some(tol) => invalid(kernels_euler::to_davenport_slice(&frame, r, out, tol)),
        None => {
            let mut locked = false;
            for (o, m) in out.iter_mut().zip(r) {
                let (a, lock) = super::to_davenport_locked(&super::nearest_rotation(m), &frame);
                (*o, locked) = (a, locked | lock);
            }
            Ok(locked)
        }
    }
}

/// [`super::from_euler`] of each angle triple.
///
/// Vectorised like [`exp`]; bitwise equal to [`super::from_euler`] of each triple.
pub fn from_euler<T: Real>(
    seq: super::EulerSeq,
    angles: &[Vec3<T>],
    out: &mut [Mat3<T>],
) -> Result<(), Error<T>> {
    same_len(angles, out)?;
    kernels_euler::from_davenport_slice(&seq.frame(), angles, out);
    Ok(())
}

/// [`super::to_mrp`] of each matrix, validated as `check` says.
pub fn to_mrp<T: Real>(
    r: &[Mat3<T>],
    out: &mut [Vec3<T>],
    check: Check<T>,
) -> Result<(), Error<T>> {
    same_len(r, out)?;
    match fused(check) {
        Some(tol) => invalid(kernels_quat::to_vector_slice(r, out, ToVector::Mrp, tol)),
        None => projected1(r, out, super::to_mrp),
    }
}

/// [`super::from_mrp`] of each vector.
pub fn from_mrp<T: Real>(p: &[Vec3<T>], out: &mut [Mat3<T>]) -> Result<(), Error<T>> {
    same_len(p, out)?;
    kernels_quat::from_vector_slice(p, out, ToVector::Mrp);
    Ok(())
}

/// [`super::to_gibbs`] of each matrix, validated as `check` says.
pub fn to_gibbs<T: Real>(
    r: &[Mat3<T>],
    out: &mut [Vec3<T>],
    check: Check<T>,
) -> Result<(), Error<T>> {
    same_len(r, out)?;
    match fused(check) {
        Some(tol) => invalid(kernels_quat::to_vector_slice(r, out, ToVector::Gibbs, tol)),
        None => projected1(r, out, super::to_gibbs),
    }
}

/// [`super::from_gibbs`] of each vector.
pub fn from_gibbs<T: Real>(g: &[Vec3<T>], out: &mut [Mat3<T>]) -> Result<(), Error<T>> {
    same_len(g, out)?;
    kernels_quat::from_vector_slice(g, out, ToVector::Gibbs);
    Ok(())
}
