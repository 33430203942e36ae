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

// --- Jacobians ---

/// Applies an infallible two-argument element function; `a`, `b` and `out` must have one length
/// (else [`Error::Length`] with `input` the length of `a` and `output` the first that differs).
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

/// [`super::left_jacobian`] of each vector.
pub fn left_jacobian<T: Real>(w: &[Vec3<T>], out: &mut [Mat3<T>]) -> Result<(), Error<T>> {
    map(w, out, super::left_jacobian)
}

/// [`super::right_jacobian`] of each vector.
pub fn right_jacobian<T: Real>(w: &[Vec3<T>], out: &mut [Mat3<T>]) -> Result<(), Error<T>> {
    map(w, out, super::right_jacobian)
}

/// [`super::left_jacobian_inv`] of each vector.
pub fn left_jacobian_inv<T: Real>(w: &[Vec3<T>], out: &mut [Mat3<T>]) -> Result<(), Error<T>> {
    map(w, out, super::left_jacobian_inv)
}

/// [`super::right_jacobian_inv`] of each vector.
pub fn right_jacobian_inv<T: Real>(w: &[Vec3<T>], out: &mut [Mat3<T>]) -> Result<(), Error<T>> {
    map(w, out, super::right_jacobian_inv)
}

/// [`super::exp_derivative`] of each vector: `out[k][i]` = ∂exp(w_k)/∂wᵢ.
pub fn exp_derivative<T: Real>(w: &[Vec3<T>], out: &mut [[Mat3<T>; 3]]) -> Result<(), Error<T>> {
    map(w, out, super::exp_derivative)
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
    map2(w, v, out, super::left_jacobian_apply)
}

/// [`super::right_jacobian_apply`] of each pair `(w[k], v[k])`.
pub fn right_jacobian_apply<T: Real>(
    w: &[Vec3<T>],
    v: &[Vec3<T>],
    out: &mut [Vec3<T>],
) -> Result<(), Error<T>> {
    map2(w, v, out, super::right_jacobian_apply)
}

/// [`super::left_jacobian_inv_apply`] of each pair `(w[k], v[k])`.
pub fn left_jacobian_inv_apply<T: Real>(
    w: &[Vec3<T>],
    v: &[Vec3<T>],
    out: &mut [Vec3<T>],
) -> Result<(), Error<T>> {
    map2(w, v, out, super::left_jacobian_inv_apply)
}

/// [`super::right_jacobian_inv_apply`] of each pair `(w[k], v[k])`.
pub fn right_jacobian_inv_apply<T: Real>(
    w: &[Vec3<T>],
    v: &[Vec3<T>],
    out: &mut [Vec3<T>],
) -> Result<(), Error<T>> {
    map2(w, v, out, super::right_jacobian_inv_apply)
}
