//! Bindings of `expcoords::so3`'s `branch.rs`: the branch structure of the log (log_branch,
//! log_near, unwrap, equivalent).

use expcoords::Real;
use expcoords::so3::{self, Mat3, Vec3};
use numpy::ndarray::{ArrayViewD, IxDyn};
use numpy::{PyArrayDyn, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

use crate::arrays::{batch_shape, detached, shape_str};
use crate::check::Mode;
use crate::dtype::{Float, Floats, ints, promote};
use crate::elem::Elem;
use crate::map::{Arg, Batch, Results};

/// The k-th exponential coordinates of rotation matrices, ``(θ + 2πk)·u``.
///
/// θ ∈ [0, π] and u are the angle and axis of `log` (MLS Prop. 2.5: θ' = θ ± 2πk).
///
/// Every logarithm of R is one of these: k = 0 is `log` (bitwise), k = -1 is the
/// (2π - θ) solution along -u, and the vector of branch k has length |θ + 2πk|.
///
/// * θ = 0 (R = I, the axis is arbitrary): ``2πk·(1, 0, 0)``, the documented axis of
///   `axis_angle`. (Every 2πk·v with |v| = 1 is a log of I; see `log_near` to choose v.)
/// * θ = π exactly: u follows `log`'s sign rule and negative k are computed as
///   ``-(π + 2π(-1 - k))·u``, so ``log_branch(R, -1) == -log(R)`` bitwise.
///
/// θ + 2πk is computed without loss although 2π is not representable: a two-term split
/// 2π = hi + lo, the product k·hi formed exactly (Dekker), θ added by TwoSum. Accuracy:
/// <= 1.5 eps relative to |w| against a 50-digit oracle, in every regime (tiny, near π, exactly
/// π, the identity), float32 and float64, for |k| up to 2^53 (float32: 2^24; k is converted
/// to the dtype first).
///
/// Parameters
/// ----------
/// R : array_like, shape (..., 3, 3)
/// k : int or array_like of int, shape (...)
///     Branch indices, broadcast against the batch shape of `R`. Integer and bool arrays
///     are accepted, and float arrays whose values are all integers; a non-integer value is
///     a ``ValueError``.
/// check : {"raise", "project", "none"}, default "raise"
///     As for `log`.
/// out : ndarray, shape (broadcast batch shape) + (3,), optional
///     Where to write the result (same dtype as the computation).
///
/// Returns
/// -------
/// ndarray, shape (broadcast batch shape) + (3,)
///     The dtype of `R` (float32 stays float32). NaN for a non-finite R.
///
/// Examples
/// --------
/// >>> import numpy as np
/// >>> from expcoords import so3
/// >>> R = so3.exp([0.0, 0.0, 0.5])
/// >>> so3.log_branch(R, [0, 1, -1]).round(12) + 0.0
/// array([[ 0.        ,  0.        ,  0.5       ],
///        [ 0.        ,  0.        ,  6.78318531],
///        [ 0.        ,  0.        , -5.78318531]])
/// >>> so3.log_branch(np.eye(3), 2)
/// array([12.56637061,  0.        ,  0.        ])
#[pyfunction]
#[pyo3(signature = (R, k, check="raise", out=None))]
#[allow(non_snake_case)]
fn log_branch<'py>(
    py: Python<'py>,
    R: &Bound<'py, PyAny>,
    k: &Bound<'py, PyAny>,
    check: &str,
    out: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    // An integer argument beside a float one: written out with the pieces of `binding!`.
    fn go<'py, T: Float>(
        py: Python<'py>,
        r: &Bound<'py, PyArrayDyn<T>>,
        k: &Bound<'py, PyArrayDyn<i64>>,
        check: Mode,
        out: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (r, k) = (Arg::new(r, "R"), Arg::new(k, "k"));
        let batch = Batch::of([(r.shape(), "R", &[3, 3]), (k.shape(), "k", &[])])?;
        let (rs, ks) = (r.elems::<Mat3<T>>(), k.elems::<i64>());
        batch.map(py, out, |[i, j]| {
            Ok::<Vec3<T>, so3::Invalid<T>>(so3::log_branch(
                &so3::validated(&rs[i], check.get())?,
                ks[j],
            ))
        })
    }
    let check = Mode::parse(check)?;
    let k = ints(k, "k")?;
    match promote([(R, "R")])? {
        Floats::F64([r]) => go(py, &r, &k, check, out),
        Floats::F32([r]) => go(py, &r, &k, check, out),
    }
}

binding! {
    /// The exponential coordinates of R nearest (Euclidean) to a reference vector.
    ///
    /// Chosen among all branches ``(θ + 2πk)·u``, k any integer.
    ///
    /// ``|(θ + 2πk)u - ref|² = (θ + 2πk - u·ref)² + |ref|² - (u·ref)²``, so the best k puts
    /// θ + 2πk nearest to u·ref; negative k point along -u, so both signs of a half turn are
    /// considered. The candidates around ``round((u·ref - θ)/2π)`` are compared with the
    /// accurate angles of `log_branch`; a tie goes to the smaller |k| (at an exact half turn with
    /// u·ref = 0 that is `log(R)`). When the best k is 0 the result is `log(R)` bitwise.
    ///
    /// At R = I every ``2πm·v`` (|v| = 1) is a log: the nearest is ``2πm·ref/|ref|`` with m
    /// the integer nearest |ref|/2π (ties to the smaller m), and ``ref = 0`` gives ``log(R) = 0``.
    ///
    /// This is what a continuous trajectory of exponential coordinates needs: pass the
    /// previous value as `reference` (or use `unwrap` on a whole sequence).
    ///
    /// Parameters
    /// ----------
    /// R : array_like, shape (..., 3, 3)
    /// reference : array_like, shape (..., 3)
    ///     Broadcast against the batch shape of `R`. NaN or Inf in a reference gives NaN.
    /// check : {"raise", "project", "none"}, default "raise"
    ///     As for `log`.
    /// out : ndarray, shape (broadcast batch shape) + (3,), optional
    ///     Where to write the result (same dtype as the computation).
    ///
    /// Returns
    /// -------
    /// ndarray, shape (broadcast batch shape) + (3,)
    ///     float32 when both inputs are float32, else float64.
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np
    /// >>> from expcoords import so3
    /// >>> R = so3.exp([0.0, 0.0, 3.0])
    /// >>> so3.log_near(R, [0.0, 0.0, 7.0]).round(12) + 0.0  # 3 + 2π, not 3
    /// array([0.        , 0.        , 9.28318531])
    /// >>> so3.log_near(np.diag([1.0, -1.0, -1.0]), [-3.0, 0.0, 0.0]) + 0.0  # the other sign
    /// array([-3.14159265,  0.        ,  0.        ])
    /// >>> so3.log_near(np.eye(3), [0.0, 5.0, 0.0])  # the sphere of radius 2π
    /// array([0.        , 6.28318531, 0.        ])
    fn log_near(R: Mat3<T>, reference: Vec3<T>; check: &str = "raise" => Mode) -> Result<Vec3<T>>, out {
        so3::log_near(&so3::validated(R, check.get())?, reference)
    }
}

/// numpy's `AxisError` (a `ValueError` and an `IndexError`), or a `ValueError`.
fn axis_error(py: Python<'_>, axis: isize, ndim: usize) -> PyErr {
    let made = py
        .import("numpy")
        .and_then(|np| np.getattr("exceptions"))
        .and_then(|ex| ex.getattr("AxisError"))
        .and_then(|cls| cls.call1((axis, ndim)));
    match made {
        Ok(e) => PyErr::from_value(e),
        Err(_) => PyValueError::new_err(format!(
            "axis {axis} is out of bounds for array of dimension {ndim}"
        )),
    }
}

/// Unwraps lanes of `n` vectors each in place: whole lanes per parallel task for long batches,
/// the GIL released when it pays (the policy of [`crate::parallel`], counted in vectors).
fn unwrap_lanes<T: Float>(py: Python<'_>, v: &mut [Vec3<T>], n: usize) {
    detached(py, v.len(), || {
        crate::parallel::for_each_group(v, n, |lanes| {
            // `lanes` is a whole number of lanes, so this cannot fail.
            let _ = so3::batch::unwrap(lanes, n);
        })
    });
}

/// Unwraps sequences of rotation vectors, like ``numpy.unwrap`` for angles.
///
/// Each vector is replaced by its equivalent (the same rotation, ``(|w| + 2πk)·w/|w|``)
/// nearest the previous, already unwrapped one, so the sequence is continuous wherever the
/// rotations are.
///
/// The first vector of each sequence is kept. A vector that already is the nearest is kept
/// bitwise, so an already-continuous sequence comes back unchanged. A true continuous
/// trajectory that moves less than π per step is recovered (up to rounding and the
/// conditioning of the log near |w| = 2π, 4π, ...) from its principal logs. A zero vector
/// (the identity) becomes the point ``2πm·prev/|prev|`` nearest the previous one. NaN or Inf
/// in a vector gives NaN there; it is skipped as a reference (the next vector is unwrapped
/// against the last finite one). The loop over a sequence runs in Rust; sequences run in
/// parallel.
///
/// Parameters
/// ----------
/// w : array_like, shape (..., N, ...,  3)
///     Rotation vectors; the last axis holds the components.
/// axis : int, default -2
///     The sequence axis, any axis of `w` but the last; the default suits (..., N, 3).
/// out : ndarray, same shape as `w`, optional
///     Where to write the result (same dtype as the computation); may be `w` itself.
///
/// Returns
/// -------
/// ndarray, same shape and dtype as `w`
///
/// Raises
/// ------
/// numpy.exceptions.AxisError
///     (a ValueError) when `axis` is out of range.
/// ValueError
///     When the last axis is not of length 3, or `axis` names it.
///
/// Examples
/// --------
/// A spin about z through three turns, a quarter turn per sample. The principal logs wrap
/// into [-π, π]; the unwrapped ones follow the spin:
///
/// >>> import numpy as np
/// >>> from expcoords import so3
/// >>> w = np.outer(np.arange(13) * np.pi / 2, [0.0, 0.0, 1.0])
/// >>> raw = so3.log(so3.exp(w))
/// >>> (raw[:, 2] / np.pi).round(6) + 0.0
/// array([ 0. ,  0.5,  1. , -0.5,  0. ,  0.5,  1. , -0.5,  0. ,  0.5,  1. ,
///        -0.5,  0. ])
/// >>> (so3.unwrap(raw)[:, 2] / np.pi).round(6) + 0.0
/// array([0. , 0.5, 1. , 1.5, 2. , 2.5, 3. , 3.5, 4. , 4.5, 5. , 5.5, 6. ])
#[pyfunction]
#[pyo3(signature = (w, axis=-2, out=None))]
fn unwrap<'py>(
    py: Python<'py>,
    w: &Bound<'py, PyAny>,
    axis: isize,
    out: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    // A sequence axis, not a broadcast: written out.
    fn go<'py, T: Float>(
        py: Python<'py>,
        a: &Bound<'py, PyArrayDyn<T>>,
        axis: isize,
        out: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let shape = a.shape().to_vec();
        batch_shape(&shape, &[3], "w")?;
        let ndim = shape.len();
        let ax = if axis < 0 { axis + ndim as isize } else { axis };
        if ax < 0 || ax >= ndim as isize {
            return Err(axis_error(py, axis, ndim));
        }
        let ax = ax as usize;
        if ax == ndim - 1 {
            return Err(PyValueError::new_err(format!(
                "`axis` must name a sequence axis of `w`, not its last axis (the 3 \
                 components); got {axis} for shape {}",
                shape_str(&shape)
            )));
        }
        let n = shape[ax];
        // `w` stays borrowed while the result is written: an `out` overlapping it goes through
        // a temporary (`Results::collect`), so in place is exact.
        let arg = Arg::new(a, "w");
        Vec3::<T>::collect(py, &shape[..ndim - 1], out, |dst| {
            if ax == ndim - 2 {
                dst.copy_from_slice(arg.elems::<Vec3<T>>());
                unwrap_lanes(py, dst, n);
                return Ok(());
            }
            // Move the sequence axis next to the components, unwrap, move it back.
            let mut order: Vec<usize> = (0..ndim - 1).filter(|&d| d != ax).collect();
            order.push(ax);
            order.push(ndim - 1);
            let ro = a.readonly();
            let perm = ro.as_array().permuted_axes(IxDyn(&order));
            let pshape = perm.shape().to_vec();
            let mut buf: Vec<T> = perm.as_standard_layout().iter().copied().collect();
            drop(ro);
            unwrap_lanes(py, Vec3::<T>::cast_mut(&mut buf), n);
            let mut inverse = vec![0usize; ndim];
            for (i, &d) in order.iter().enumerate() {
                inverse[d] = i;
            }
            let back = ArrayViewD::from_shape(IxDyn(&pshape), &buf)
                .map_err(|e| PyValueError::new_err(e.to_string()))?
                .permuted_axes(IxDyn(&inverse));
            for (d, s) in dst.as_flattened_mut().iter_mut().zip(back.iter()) {
                *d = *s;
            }
            Ok(())
        })
    }
    match promote([(w, "w")])? {
        Floats::F64([a]) => go(py, &a, axis, out),
        Floats::F32([a]) => go(py, &a, axis, out),
    }
}

binding! {
    /// Whether two rotation vectors describe the same rotation.
    ///
    /// True when the geodesic angle between ``exp(w1)`` and ``exp(w2)`` is at most `tol`.
    ///
    /// The angle is that of ``exp(w1)^T exp(w2)``, computed stably from the half-angle
    /// quaternions q1, q2 as ``2·atan2(|vec(q1* q2)|, |scalar(q1* q2)|)`` (no acos, accurate to a
    /// few eps even for nearly equal rotations; the sign of q does not matter). So
    /// ``(θ + 2πk)·u``, ``-(2π - θ)·u``, ``0`` and ``2πk·v`` are all recognised.
    ///
    /// This takes rotation *vectors* (shape (..., 3)); to compare rotation *matrices* use
    /// `so3.approx_equal` (and `se3.approx_equal` for rigid motions): a stack of 3x3 matrices
    /// passed here is read as rows of vectors.
    ///
    /// Parameters
    /// ----------
    /// w1, w2 : array_like, shape (..., 3)
    ///     Rotation vectors, broadcast against each other.
    /// tol : float, optional
    ///     Tolerance on the angle in radians. Default ``256·eps·max(1, |w1|, |w2|)`` per pair
    ///     (eps of the computing dtype: 5.7e-14 rad for float64, 3.1e-5 rad for float32 at
    ///     |w| <= 1): exp rounds θ = |w| by about eps·|w|, and the product adds a few eps.
    /// out : ndarray of bool, shape (broadcast batch shape), optional
    ///     Where to write the result.
    ///
    /// Returns
    /// -------
    /// ndarray of bool, shape (broadcast batch shape)
    ///     A numpy bool for a single pair. False where either vector has a NaN or Inf.
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np
    /// >>> from expcoords import so3
    /// >>> so3.equivalent([0.5, 0.0, 0.0], [[0.5 - 2 * np.pi, 0.0, 0.0], [-0.5, 0.0, 0.0]])
    /// array([ True, False])
    /// >>> so3.equivalent([np.pi, 0.0, 0.0], [-np.pi, 0.0, 0.0])
    /// np.True_
    fn equivalent(w1: Vec3<T>, w2: Vec3<T>; tol: Option<f64> = None) -> bool, out {
        so3::equivalent(w1, w2, tol.map(T::from_f64))
    } kernel |a, b, o| so3::batch::equivalent(a, b, o, tol.map(T::from_f64))
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    add_functions!(m, log_branch, log_near, unwrap, equivalent);
    Ok(())
}
