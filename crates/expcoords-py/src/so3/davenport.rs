//! Bindings of `expcoords::so3`'s `davenport.rs`: rotations of Davenport angles about three
//! (or fewer) axes and back, scipy's `Rotation.from_davenport` / `as_davenport`, and the
//! gimbal-lock warning that `to_euler` shares.

use core::sync::atomic::{AtomicBool, Ordering};

use expcoords::Real;
use expcoords::so3::{self, Davenport, Mat3, Vec3};
use numpy::PyArrayDyn;
use pyo3::exceptions::{PyUserWarning, PyValueError};
use pyo3::prelude::*;

use crate::arrays::{shape_str, where_str};
use crate::check::Mode;
use crate::dtype::{Float, Floats, promote};
use crate::map::{Arg, Batch};
use crate::options::AxesOrder;

/// numpy's `rad2deg` factor.
pub(super) fn degree<T: Real>() -> T {
    T::from_f64(180.0 / core::f64::consts::PI)
}

/// numpy's `deg2rad` factor.
pub(super) fn radian<T: Real>() -> T {
    T::from_f64(core::f64::consts::PI / 180.0)
}

/// scipy's `UserWarning` when some rotation of the call was exactly at the gimbal lock.
pub(super) fn warn_if_locked(py: Python<'_>, locked: &AtomicBool) -> PyResult<()> {
    if locked.load(Ordering::Relaxed) {
        PyErr::warn(
            py,
            &py.get_type::<PyUserWarning>(),
            c"Gimbal lock detected. Setting third angle to zero since it is not possible to \
              uniquely determine all angles.",
            1,
        )?;
    }
    Ok(())
}

/// The frames of every axis triple of `axes` (elements of `k` axes each, padded to three:
/// one axis n as (n, n⊥, n), two as (n₁, n₂, n₁), the padded angles being 0, which makes
/// their quaternions exactly 1), or a `ValueError` for the first bad triple.
fn frames<T: Float>(
    axes: &[T],
    k: usize,
    batch: &[usize],
    extrinsic: bool,
) -> PyResult<Vec<Davenport<T>>> {
    let triple = |n: &[T]| -> [Vec3<T>; 3] {
        let a = |j: usize| [n[3 * j], n[3 * j + 1], n[3 * j + 2]];
        match k {
            1 => {
                let n0 = a(0);
                // Any axis orthogonal to n0 (its angle is 0): n0 × e_i for the smallest |n0_i|.
                let mut i = 0;
                for j in 1..3 {
                    if n0[j].abs() < n0[i].abs() {
                        i = j;
                    }
                }
                let mut e = [T::ZERO; 3];
                e[i] = T::ONE;
                let p = [
                    n0[1] * e[2] - n0[2] * e[1],
                    n0[2] * e[0] - n0[0] * e[2],
                    n0[0] * e[1] - n0[1] * e[0],
                ];
                [n0, p, n0]
            }
            2 => [a(0), a(1), a(0)],
            _ => [a(0), a(1), a(2)],
        }
    };
    axes.chunks_exact(3 * k)
        .enumerate()
        .map(|(i, n)| {
            Davenport::new(&triple(n), extrinsic)
                .map_err(|e| PyValueError::new_err(format!("{}: {e}", where_str("axes", i, batch))))
        })
        .collect()
}

/// Rotation matrices of Davenport angles about 1 to 3 axes (scipy's ``Rotation.from_davenport``).
///
/// Davenport angles generalise the Euler angles to any axes whose middle one is orthogonal to
/// the others (within 1e-7 float64 / 1e-6 float32 after normalisation). Extrinsic (fixed axes):
/// ``R = exp(a3 n3) exp(a2 n2) exp(a1 n1)``; intrinsic (moving axes):
/// ``R = exp(a1 n1) exp(a2 n2) exp(a3 n3)``. The product of the elementary quaternions, then its
/// matrix (orthogonal to a few eps). With the coordinate axes this is `from_euler`.
///
/// Parameters
/// ----------
/// axes : array_like, shape (3,), (k, 3) or (..., k, 3), k = 1, 2 or 3
///     The axes (any non-zero length; normalised), in the order of the angles; a batch of
///     axis sets broadcasts against the angles.
/// order : {"extrinsic", "intrinsic"} (or "e", "i")
/// angles : array_like, shape (..., k)
///     Angles in the order of `axes`; a single axis of shape (3,) also takes scalar angles.
/// degrees : bool, default False
///     `angles` are in degrees.
/// out : ndarray, shape (..., 3, 3), optional
///     Where to write the result (same dtype as the computation).
///
/// Returns
/// -------
/// ndarray, shape (broadcast batch shape) + (3, 3)
///     NaN for NaN/Inf angles; ``ValueError`` naming `axes` for axes that are zero, not finite
///     or not orthogonal to the middle one.
///
/// Examples
/// --------
/// >>> import numpy as np
/// >>> from expcoords import so3
/// >>> axes = [[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]]
/// >>> R = so3.from_davenport(axes, "intrinsic", [0.3, 0.2, 0.1])
/// >>> bool(np.allclose(R, so3.from_euler("ZYX", [0.3, 0.2, 0.1]), atol=1e-15))
/// True
/// >>> np.round(so3.from_davenport([0.0, 0.0, 1.0], "e", 90.0, degrees=True), 12) + 0.0
/// array([[ 0., -1.,  0.],
///        [ 1.,  0.,  0.],
///        [ 0.,  0.,  1.]])
#[pyfunction]
#[pyo3(signature = (axes, order, angles, degrees=false, out=None))]
fn from_davenport<'py>(
    py: Python<'py>,
    axes: &Bound<'py, PyAny>,
    order: &str,
    angles: &Bound<'py, PyAny>,
    degrees: bool,
    out: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    fn go<'py, T: Float>(
        py: Python<'py>,
        ax: &Bound<'py, PyArrayDyn<T>>,
        an: &Bound<'py, PyArrayDyn<T>>,
        extrinsic: bool,
        degrees: bool,
        out: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (ax, an) = (Arg::new(ax, "axes"), Arg::new(an, "angles"));
        let shape = ax.shape();
        let (k, ax_shape) = match shape.len() {
            1 => (1, vec![1, shape[0]]),
            n if n >= 2 => (shape[n - 2], shape.to_vec()),
            _ => (0, shape.to_vec()),
        };
        if !(1..=3).contains(&k) {
            return Err(PyValueError::new_err(format!(
                "expected `axes` with shape (3,), (k, 3) or (..., k, 3) with k = 1, 2 or 3, got {}",
                shape_str(shape)
            )));
        }
        let an_shape = if shape.len() == 1 && an.shape().is_empty() {
            vec![1]
        } else {
            an.shape().to_vec()
        };
        let batch = Batch::of([(&ax_shape, "axes", &[k, 3]), (&an_shape, "angles", &[k])])?;
        let ab = &ax_shape[..ax_shape.len() - 2];
        let frames = frames(ax.flat(), k, ab, extrinsic)?;
        let angles = an.flat();
        let scale = if degrees { radian::<T>() } else { T::ONE };
        batch.map(py, out, |[i, j]| {
            let mut a = [T::ZERO; 3];
            for (x, y) in a.iter_mut().zip(&angles[j * k..(j + 1) * k]) {
                *x = *y * scale;
            }
            Ok::<Mat3<T>, core::convert::Infallible>(so3::from_davenport(&frames[i], &a))
        })
    }
    let extrinsic = AxesOrder::parse(order)?;
    match promote([(axes, "axes"), (angles, "angles")])? {
        Floats::F64([a, b]) => go(py, &a, &b, extrinsic, degrees, out),
        Floats::F32([a, b]) => go(py, &a, &b, extrinsic, degrees, out),
    }
}

/// Davenport angles of rotation matrices about three axes (scipy's ``Rotation.as_davenport``).
///
/// The direct quaternion method of Bernardes & Viollet (2022) (scipy's algorithm) on the
/// Shepperd quaternion, with scaled norms and atan2 only (no acos). The first and third
/// angles are in (-π, π]; the middle one in [-λ, π - λ] for the angle λ between the first and
/// third axes about the middle one (Euler axes: [0, π] proper, [-π/2, π/2] Tait-Bryan).
///
/// Gimbal lock: only where the rotation is *exactly* at the lock is the split of the first and
/// third angles a convention; there the third angle is 0, the first carries the rotation, and
/// a ``UserWarning`` ("Gimbal lock detected") is issued as scipy does. Everywhere else all
/// three angles are computed (scipy zeroes the third angle within 1e-7 rad of the lock), so
/// ``from_davenport(axes, order, to_davenport(R, axes, order))`` reproduces R to a few eps at
/// any distance from the lock.
///
/// Parameters
/// ----------
/// R : array_like, shape (..., 3, 3)
/// axes : array_like, shape (..., 3, 3)
///     Three axes (any non-zero length; the middle one orthogonal to the others), in the order
///     of the angles; batch shapes broadcast with `R`.
/// order : {"extrinsic", "intrinsic"} (or "e", "i")
/// degrees : bool, default False
///     Return degrees instead of radians.
/// check : {"raise", "project", "none"}, default "raise"
///     As for `log`.
/// out : ndarray, shape (..., 3), optional
///     Where to write the result (same dtype as the computation).
///
/// Returns
/// -------
/// ndarray, shape (broadcast batch shape) + (3,)
///
/// Examples
/// --------
/// >>> import numpy as np
/// >>> from expcoords import so3
/// >>> s = np.sqrt(0.5)
/// >>> axes = [[s, s, 0.0], [0.0, 0.0, 1.0], [s, -s, 0.0]]
/// >>> R = so3.from_davenport(axes, "e", [0.1, -0.2, 0.3])
/// >>> np.round(so3.to_davenport(R, axes, "e"), 12)
/// array([ 0.1, -0.2,  0.3])
#[pyfunction]
#[pyo3(signature = (R, axes, order, degrees=false, check="raise", out=None))]
#[allow(non_snake_case)]
fn to_davenport<'py>(
    py: Python<'py>,
    R: &Bound<'py, PyAny>,
    axes: &Bound<'py, PyAny>,
    order: &str,
    degrees: bool,
    check: &str,
    out: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    fn go<'py, T: Float>(
        py: Python<'py>,
        r: &Bound<'py, PyArrayDyn<T>>,
        ax: &Bound<'py, PyArrayDyn<T>>,
        extrinsic: bool,
        degrees: bool,
        check: Mode,
        out: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (r, ax) = (Arg::new(r, "R"), Arg::new(ax, "axes"));
        let batch = Batch::of([(r.shape(), "R", &[3, 3]), (ax.shape(), "axes", &[3, 3])])?;
        let ab = &ax.shape()[..ax.shape().len() - 2];
        let frames = frames(ax.flat(), 3, ab, extrinsic)?;
        let rs = r.elems::<Mat3<T>>();
        let scale = if degrees { degree::<T>() } else { T::ONE };
        let locked = AtomicBool::new(false);
        let out = batch.map(py, out, |[i, j]| {
            let m = so3::validated(&rs[i], check.get())?;
            let (a, lock) = so3::to_davenport_locked(&m, &frames[j]);
            if lock {
                locked.store(true, Ordering::Relaxed);
            }
            Ok::<Vec3<T>, so3::Invalid<T>>(a.map(|x| x * scale))
        })?;
        warn_if_locked(py, &locked)?;
        Ok(out)
    }
    let (extrinsic, check) = (AxesOrder::parse(order)?, Mode::parse(check)?);
    match promote([(R, "R"), (axes, "axes")])? {
        Floats::F64([a, b]) => go(py, &a, &b, extrinsic, degrees, check, out),
        Floats::F32([a, b]) => go(py, &a, &b, extrinsic, degrees, check, out),
    }
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    add_functions!(m, from_davenport, to_davenport);
    Ok(())
}
