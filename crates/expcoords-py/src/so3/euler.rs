//! Bindings of `expcoords::so3`'s `euler.rs`: Euler angles for the 12 sequences, intrinsic or
//! extrinsic, in radians or degrees, with scipy's warning at the exact gimbal lock.

use core::sync::atomic::{AtomicBool, Ordering};

use expcoords::BatchError;
use expcoords::so3::{self, EulerSeq, Mat3, Vec3};
use numpy::PyArrayDyn;
use pyo3::prelude::*;

use super::davenport::{degree, radian, warn_if_locked};

use crate::check::Mode;
use crate::dtype::{Float, Floats, promote};
use crate::map::{Arg, Bad, Batch};
use crate::options::Seq;

/// Euler angles of rotation matrices for any of the 12 sequences, intrinsic or extrinsic.
///
/// `seq` is spelled as in scipy: upper case is intrinsic (``"ZYX"``: R = Rz(a) Ry(b) Rx(c),
/// about the moving axes), lower case extrinsic (``"xyz"``: R = Rz(c) Ry(b) Rx(a), about the
/// fixed axes). The Davenport angles of the coordinate axes (`to_davenport`): the direct
/// quaternion method of Bernardes & Viollet (2022), scipy's algorithm. First and third angles
/// in (-π, π] (a half turn reads +π, as in scipy), the second in [0, π] (proper Euler, e.g.
/// ``"ZXZ"``) or [-π/2, π/2] (Tait-Bryan, e.g. ``"ZYX"``).
///
/// Gimbal lock: only where the rotation is *exactly* at the lock (second angle exactly 0 or π,
/// Tait-Bryan ±π/2) is the split of the other two a convention; there the third angle is 0,
/// the first carries the rotation, and a ``UserWarning`` ("Gimbal lock detected") is issued as
/// scipy does. Unlike scipy, which zeroes the third angle whenever the second is within 1e-7
/// rad of the lock, all three angles are computed everywhere else, so
/// ``from_euler(seq, to_euler(R, seq))`` reproduces R to a few eps at any distance from it.
///
/// Parameters
/// ----------
/// R : array_like, shape (..., 3, 3)
/// seq : str
///     Three axes from "xyz" or from "XYZ", consecutive axes different.
/// degrees : bool, default False
///     Return degrees instead of radians.
/// check : {"raise", "project", "none"}, default "raise"
///     As for `log`.
/// out : ndarray, shape (..., 3), optional
///     Where to write the result (same dtype as the computation).
///
/// Returns
/// -------
/// ndarray, shape (..., 3)
///     The angles in the order of `seq`.
///
/// Examples
/// --------
/// >>> import numpy as np
/// >>> from expcoords import so3
/// >>> R = so3.from_euler("ZYX", [30.0, 20.0, 10.0], degrees=True)
/// >>> np.round(so3.to_euler(R, "ZYX", degrees=True), 12)
/// array([30., 20., 10.])
/// >>> R = so3.from_euler("ZYX", [0.3, np.pi / 2 - 1e-9, 0.1])
/// >>> bool(np.allclose(so3.to_euler(R, "ZYX"), [0.3, np.pi / 2 - 1e-9, 0.1], atol=1e-6))
/// True
#[pyfunction]
#[pyo3(signature = (R, seq, degrees=false, check="raise", out=None))]
#[allow(non_snake_case)]
fn to_euler<'py>(
    py: Python<'py>,
    R: &Bound<'py, PyAny>,
    seq: &str,
    degrees: bool,
    check: &str,
    out: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    // Issues a warning after the loop: written out.
    fn go<'py, T: Float>(
        py: Python<'py>,
        r: &Bound<'py, PyArrayDyn<T>>,
        seq: EulerSeq,
        degrees: bool,
        check: Mode,
        out: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let r = Arg::new(r, "R");
        let batch = Batch::of([(r.shape(), "R", &[3, 3])])?;
        let rs = r.elems::<Mat3<T>>();
        let scale = if degrees { degree::<T>() } else { T::ONE };
        let locked = AtomicBool::new(false);
        let each = |[i]: [usize; 1]| {
            let m = so3::validated(&rs[i], check.get())?;
            let (a, lock) = so3::to_euler_locked(&m, seq);
            if lock {
                locked.store(true, Ordering::Relaxed);
            }
            Ok::<Vec3<T>, Bad<T>>(a.map(|x| x * scale))
        };
        // 'raise' and 'none': the core's kernel over each chunk, the check fused in (bitwise
        // `so3::to_euler_locked`, scaled as `each` scales, failing where `each` fails first);
        // 'project': `each`.
        let run = |start: usize, o: &mut [Vec3<T>]| {
            let chunk = &rs[start..start + o.len()];
            if check.keeps_input() && o.len() >= KERNEL_MIN {
                let done = so3::batch::to_euler_locked(chunk, seq, o, check.get());
                if let Err(BatchError::Invalid { index, reason }) = done {
                    return Err((start + index, Bad::from(reason)));
                }
                if let Ok(lock) = done {
                    if lock {
                        locked.store(true, Ordering::Relaxed);
                    }
                    if degrees {
                        for a in o.iter_mut() {
                            *a = a.map(|x| x * scale);
                        }
                    }
                    return Ok(());
                }
            }
            for (k, slot) in o.iter_mut().enumerate() {
                *slot = each([start + k]).map_err(|e| (start + k, e))?;
            }
            Ok(())
        };
        let out = batch.run(py, out, each, run)?;
        warn_if_locked(py, &locked)?;
        Ok(out)
    }
    let (seq, check) = (Seq::parse(seq)?, Mode::parse(check)?);
    match promote([(R, "R")])? {
        Floats::F64([a]) => go(py, &a, seq, degrees, check, out),
        Floats::F32([a]) => go(py, &a, seq, degrees, check, out),
    }
}

/// Rotation matrices of Euler angles for any of the 12 sequences, intrinsic or extrinsic.
///
/// The product of the three elementary quaternions, then its matrix (orthogonal to a few
/// eps); any finite angles. Sequences as in `to_euler` (scipy's spelling).
///
/// Parameters
/// ----------
/// seq : str
///     Three axes from "xyz" (extrinsic) or from "XYZ" (intrinsic), consecutive different.
/// angles : array_like, shape (..., 3)
///     Angles in the order of `seq`.
/// degrees : bool, default False
///     `angles` are in degrees.
/// out : ndarray, shape (..., 3, 3), optional
///     Where to write the result (same dtype as the computation).
///
/// Returns
/// -------
/// ndarray, shape (..., 3, 3)
///
/// Examples
/// --------
/// >>> import numpy as np
/// >>> from expcoords import so3
/// >>> R = so3.from_euler("xyz", [90.0, 0.0, 0.0], degrees=True)
/// >>> np.round(R, 12) + 0.0
/// array([[ 1.,  0.,  0.],
///        [ 0.,  0., -1.],
///        [ 0.,  1.,  0.]])
#[pyfunction]
#[pyo3(signature = (seq, angles, degrees=false, out=None))]
fn from_euler<'py>(
    py: Python<'py>,
    seq: &str,
    angles: &Bound<'py, PyAny>,
    degrees: bool,
    out: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    // The option comes before the array (scipy's order): written out.
    fn go<'py, T: Float>(
        py: Python<'py>,
        a: &Bound<'py, PyArrayDyn<T>>,
        seq: EulerSeq,
        degrees: bool,
        out: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let a = Arg::new(a, "angles");
        let batch = Batch::of([(a.shape(), "angles", &[3])])?;
        let angles = a.elems::<Vec3<T>>();
        let each = |[i]: [usize; 1]| {
            let e = if degrees {
                angles[i].map(|x| x * radian::<T>())
            } else {
                angles[i]
            };
            Ok::<Mat3<T>, core::convert::Infallible>(so3::from_euler(seq, &e))
        };
        // Radians: the core's vectorised kernel over each chunk (bitwise `so3::from_euler`).
        let run = |start: usize, o: &mut [Mat3<T>]| {
            let kernel = !degrees && o.len() >= KERNEL_MIN;
            if kernel && so3::batch::from_euler(seq, &angles[start..start + o.len()], o).is_ok() {
                return Ok(());
            }
            for (k, slot) in o.iter_mut().enumerate() {
                *slot = each([start + k]).map_err(|e| (start + k, e))?;
            }
            Ok(())
        };
        batch.run(py, out, each, run)
    }
    let seq = Seq::parse(seq)?;
    match promote([(angles, "angles")])? {
        Floats::F64([a]) => go(py, &a, seq, degrees, out),
        Floats::F32([a]) => go(py, &a, seq, degrees, out),
    }
}

/// Below this many elements the bindings loop over the single-element functions (bitwise the
/// kernels) instead: the kernels' set-up (the sequence's frame, the staged check) cost more
/// than they save on a single call.
const KERNEL_MIN: usize = 16;

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    add_functions!(m, to_euler, from_euler);
    Ok(())
}
