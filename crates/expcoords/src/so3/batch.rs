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

use super::{Check, Error, Invalid, Mat3, Vec3};
use crate::Real;

fn same_len<A, B, T>(a: &[A], b: &[B]) -> Result<(), Error<T>> {
    if a.len() == b.len() {
        Ok(())
    } else {
        Err(Error::Length {
            input: a.len(),
            output: b.len(),
        })
    }
}

/// Applies an infallible element function.
fn map<A, B, T>(inp: &[A], out: &mut [B], f: impl Fn(&A) -> B) -> Result<(), Error<T>> {
    same_len(inp, out)?;
    for (o, i) in out.iter_mut().zip(inp) {
        *o = f(i);
    }
    Ok(())
}

/// Applies a fallible element function; stops at the first invalid element.
fn try_map<A, B, T>(
    inp: &[A],
    out: &mut [B],
    f: impl Fn(&A) -> Result<B, Invalid<T>>,
) -> Result<(), Error<T>> {
    same_len(inp, out)?;
    for (index, (o, i)) in out.iter_mut().zip(inp).enumerate() {
        *o = f(i).map_err(|reason| Error::Invalid { index, reason })?;
    }
    Ok(())
}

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
pub fn exp<T: Real>(w: &[Vec3<T>], out: &mut [Mat3<T>]) -> Result<(), Error<T>> {
    map(w, out, super::exp)
}

/// [`super::log`] of each matrix, validated or projected as `check` says.
pub fn log<T: Real>(r: &[Mat3<T>], out: &mut [Vec3<T>], check: Check<T>) -> Result<(), Error<T>> {
    match check {
        Check::Raise { tol } => try_map(r, out, |m| super::log_checked(m, tol)),
        Check::Project => map(r, out, |m| super::log(&super::nearest_rotation(m))),
        Check::Unchecked => map(r, out, super::log),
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

// --- toolkit: group operations, quaternions, interpolation, parametrisations ---

/// Applies an infallible two-argument element function over equal-length slices.
fn map2<A, B, C, T>(
    a: &[A],
    b: &[B],
    out: &mut [C],
    f: impl Fn(&A, &B) -> C,
) -> Result<(), Error<T>> {
    same_len(a, b)?;
    same_len(a, out)?;
    for ((o, x), y) in out.iter_mut().zip(a).zip(b) {
        *o = f(x, y);
    }
    Ok(())
}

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
    map2(a, b, out, super::compose)
}

/// [`super::inverse`] of each matrix.
pub fn inverse<T: Real>(r: &[Mat3<T>], out: &mut [Mat3<T>]) -> Result<(), Error<T>> {
    map(r, out, super::inverse)
}

/// [`super::act`] of each pair.
pub fn act<T: Real>(r: &[Mat3<T>], v: &[Vec3<T>], out: &mut [Vec3<T>]) -> Result<(), Error<T>> {
    map2(r, v, out, super::act)
}

/// [`super::plus`] of each pair.
pub fn plus<T: Real>(r: &[Mat3<T>], w: &[Vec3<T>], out: &mut [Mat3<T>]) -> Result<(), Error<T>> {
    map2(r, w, out, super::plus)
}

/// [`super::minus`] of each pair.
pub fn minus<T: Real>(a: &[Mat3<T>], b: &[Mat3<T>], out: &mut [Vec3<T>]) -> Result<(), Error<T>> {
    map2(a, b, out, super::minus)
}

/// [`super::distance`] of each pair.
pub fn distance<T: Real>(a: &[Mat3<T>], b: &[Mat3<T>], out: &mut [T]) -> Result<(), Error<T>> {
    map2(a, b, out, super::distance)
}

/// [`super::slerp`] of each pair at the matching `t`.
pub fn slerp<T: Real>(
    a: &[Mat3<T>],
    b: &[Mat3<T>],
    t: &[T],
    out: &mut [Mat3<T>],
) -> Result<(), Error<T>> {
    same_len(a, t)?;
    map2(a, b, out, |_, _| [[T::ZERO; 3]; 3])?;
    for (((o, x), y), &s) in out.iter_mut().zip(a).zip(b).zip(t) {
        *o = super::slerp(x, y, s);
    }
    Ok(())
}

/// [`super::to_quat`] of each matrix (`[w, x, y, z]`).
pub fn to_quat<T: Real>(
    r: &[Mat3<T>],
    out: &mut [super::Quat<T>],
    canonical: bool,
) -> Result<(), Error<T>> {
    map(r, out, |m| super::to_quat(m, canonical))
}

/// [`super::from_quat`] of each quaternion; stops at the first zero quaternion.
pub fn from_quat<T: Real>(q: &[super::Quat<T>], out: &mut [Mat3<T>]) -> Result<(), Error<T>> {
    try_map(q, out, super::from_quat)
}

/// [`super::to_euler`] of each matrix.
pub fn to_euler<T: Real>(
    r: &[Mat3<T>],
    seq: super::EulerSeq,
    out: &mut [Vec3<T>],
) -> Result<(), Error<T>> {
    map(r, out, |m| super::to_euler(m, seq))
}

/// [`super::from_euler`] of each angle triple.
pub fn from_euler<T: Real>(
    seq: super::EulerSeq,
    angles: &[Vec3<T>],
    out: &mut [Mat3<T>],
) -> Result<(), Error<T>> {
    map(angles, out, |a| super::from_euler(seq, a))
}

/// [`super::to_mrp`] of each matrix.
pub fn to_mrp<T: Real>(r: &[Mat3<T>], out: &mut [Vec3<T>]) -> Result<(), Error<T>> {
    map(r, out, super::to_mrp)
}

/// [`super::from_mrp`] of each vector.
pub fn from_mrp<T: Real>(p: &[Vec3<T>], out: &mut [Mat3<T>]) -> Result<(), Error<T>> {
    map(p, out, super::from_mrp)
}

/// [`super::to_gibbs`] of each matrix.
pub fn to_gibbs<T: Real>(r: &[Mat3<T>], out: &mut [Vec3<T>]) -> Result<(), Error<T>> {
    map(r, out, super::to_gibbs)
}

/// [`super::from_gibbs`] of each vector.
pub fn from_gibbs<T: Real>(g: &[Vec3<T>], out: &mut [Mat3<T>]) -> Result<(), Error<T>> {
    map(g, out, super::from_gibbs)
}
