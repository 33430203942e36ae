//! Bindings of `expcoords::so3`'s `interp.rs`: slerp and the mean rotation.

use expcoords::so3::{self, Mat3, MeanMethod};
use numpy::ndarray::IxDyn;
use numpy::{PyArrayDyn, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

use crate::arrays::{batch_shape, broadcast_shapes, detached, shape_str, where_str};
use crate::check::Mode;
use crate::dtype::{Float, Floats, promote};
use crate::elem::Elem;
use crate::map::{Arg, At, Results};
use crate::options::Method;

binding! {
    /// Geodesic interpolation ``R1 @ exp(t log(R1^T @ R2))``, broadcasting over R1, R2 and t.
    ///
    /// Constant angular speed (``distance(R1, slerp(R1, R2, t)) == |t| distance(R1, R2)``), exact
    /// endpoints (t = 0 gives `R1`, t = 1 gives `R2`, bitwise), extrapolates for t outside
    /// [0, 1]. Near-π pairs interpolate along the exact axis of the stable `log`; at an exact
    /// half turn, along `log`'s sign rule.
    ///
    /// Parameters
    /// ----------
    /// R1, R2 : array_like, shape (..., 3, 3)
    ///     Start and end rotations.
    /// t : array_like, shape (...)
    ///     Interpolation parameters; broadcast against the batch shapes of `R1` and `R2`.
    /// check : {"raise", "project", "none"}, default "raise"
    ///     As for `minus`.
    /// out : ndarray, shape (broadcast batch shape) + (3, 3), optional
    ///     Where to write the result (same dtype as the computation).
    ///
    /// Returns
    /// -------
    /// ndarray, shape (broadcast batch shape) + (3, 3)
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np
    /// >>> from expcoords import so3
    /// >>> R = so3.slerp(np.eye(3), so3.exp([0.0, 0.0, 1.0]), [0.0, 0.25, 1.0])
    /// >>> np.round(so3.log(R), 15) + 0.0
    /// array([[0.  , 0.  , 0.  ],
    ///        [0.  , 0.  , 0.25],
    ///        [0.  , 0.  , 1.  ]])
    fn slerp(R1: Mat3<T>, R2: Mat3<T>, t: T; check: &str = "raise" => Mode) -> Result<Mat3<T>>, out {
        let r1 = so3::validated(R1, check.get())?;
        so3::slerp(&r1, &so3::validated(R2, check.get()).at("R2")?, *t)
    } kernel |a, b, t, o| {
        crate::check::fused(check, [(a, "R1"), (b, "R2")], |c| so3::batch::slerp(a, b, t, o, c))
    }
}

/// `weights` broadcast to the batch shape `nb` (..., N) of `R`, in `R`'s dtype: finite,
/// non-negative and not all zero in any group of `n`, else a `ValueError` naming the index.
pub(crate) fn checked_weights<T: Float>(
    w: &Bound<'_, PyAny>,
    nb: &[usize],
    n: usize,
) -> PyResult<Vec<T>> {
    let wa = match promote([(w, "weights")])? {
        Floats::F64([x]) => x.cast_array::<T>(false)?,
        Floats::F32([x]) => x.cast_array::<T>(false)?,
    };
    let rw = wa.readonly();
    if broadcast_shapes(&[rw.shape(), nb], &[rw.shape(), nb], &["weights", "R"])? != nb {
        return Err(PyValueError::new_err(format!(
            "`weights` with shape {} does not broadcast to the batch shape {} of `R`",
            shape_str(rw.shape()),
            shape_str(nb)
        )));
    }
    let view = rw.as_array();
    let spread = view
        .broadcast(IxDyn(nb))
        .ok_or_else(|| PyValueError::new_err("internal broadcast failure"))?;
    let v: Vec<T> = spread.iter().copied().collect();
    if let Some(i) = v.iter().position(|x| !(x.is_finite() && *x >= T::ZERO)) {
        return Err(PyValueError::new_err(format!(
            "{}: weights must be finite and non-negative, got {}",
            where_str("weights", i, nb),
            v[i]
        )));
    }
    if let Some(g) = v.chunks(n).position(|c| c.iter().all(|x| *x == T::ZERO)) {
        return Err(PyValueError::new_err(format!(
            "{}: all weights are zero",
            where_str("weights", g * n, nb)
        )));
    }
    Ok(v)
}

/// Mean rotation over the axis of length N of ``R`` with shape (..., N, 3, 3).
///
/// ``"chordal"``: the rotation nearest (Frobenius) to the weighted arithmetic mean of the
/// matrices, the SVD polar factor of sum(w_i R_i) (the chordal L2 mean; equivalent to the
/// quaternion-eigenvector method of Markley et al. 2007). ``"geodesic"``: the Karcher mean
/// argmin sum(w_i distance(M, R_i)^2), by Gauss-Newton on the tangent space
/// ``M <- M exp(sum(w_i log(M^T R_i)) / sum(w_i))`` started from the chordal mean and iterated
/// to rounding level (until the update norm is <= eps, or stops decreasing below sqrt(eps), or
/// after 50 steps): within a few eps of the true Karcher mean. The geodesic mean is unique when
/// the samples lie within a ball of radius π/2.
///
/// Parameters
/// ----------
/// R : array_like, shape (..., N, 3, 3)
///     Rotations; N >= 1. A NaN/Inf rotation with non-zero weight gives a NaN mean for its
///     group.
/// weights : array_like, shape broadcastable to (..., N), optional
///     Non-negative finite weights, not all zero (default: all 1); else ``ValueError``.
/// method : {"geodesic", "chordal"}, default "geodesic"
/// check : {"raise", "project", "none"}, default "raise"
///     Validation of every rotation, as for `log`.
/// out : ndarray, shape (..., 3, 3), optional
///     Where to write the result (same dtype as the computation), as for `numpy.mean`.
///
/// Returns
/// -------
/// ndarray, shape (..., 3, 3)
///
/// Examples
/// --------
/// >>> import numpy as np
/// >>> from expcoords import so3
/// >>> R = so3.exp([[0.0, 0.0, 0.1], [0.0, 0.0, 0.3]])
/// >>> np.round(so3.log(so3.mean(R)), 14) + 0.0
/// array([0. , 0. , 0.2])
/// >>> np.round(so3.log(so3.mean(R, weights=[3.0, 1.0])), 14) + 0.0
/// array([0.  , 0.  , 0.15])
/// >>> np.round(so3.log(so3.mean(R, method="chordal")), 14) + 0.0
/// array([0. , 0. , 0.2])
#[pyfunction]
#[pyo3(signature = (R, weights=None, method="geodesic", check="raise", out=None))]
#[allow(non_snake_case)]
fn mean<'py>(
    py: Python<'py>,
    R: &Bound<'py, PyAny>,
    weights: Option<&Bound<'py, PyAny>>,
    method: &str,
    check: &str,
    out: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    fn go<'py, T: Float>(
        py: Python<'py>,
        a: &Bound<'py, PyArrayDyn<T>>,
        w: Option<&Bound<'py, PyAny>>,
        method: MeanMethod,
        check: Mode,
        out: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        group_mean(
            py,
            a,
            w,
            out,
            ("R", "rotations"),
            |m: &Mat3<T>| so3::validated(m, check.get()),
            |mats, w| so3::mean(mats, w, method).0,
        )
    }
    let (method, check) = (Method::parse(method)?, Mode::parse(check)?);
    match promote([(R, "R")])? {
        Floats::F64([a]) => go(py, &a, weights, method, check, out),
        Floats::F32([a]) => go(py, &a, weights, method, check, out),
    }
}

/// The mean of each group of `n` elements (the axis before the element shape) of `a`, for
/// `so3.mean` and `se3.mean`: a reduction over the group axis, not a broadcast. Each element
/// is validated by `valid` (its error names the element's index in `name`), each group
/// averaged by `mean` with its slice of the weights; groups run on the thread pool, the GIL
/// released for large batches. `noun` names the elements in the error for an empty group; the
/// means go to new arrays or `out` (checked before anything runs).
pub(crate) fn group_mean<'py, T, E, Err>(
    py: Python<'py>,
    a: &Bound<'py, PyArrayDyn<T>>,
    weights: Option<&Bound<'py, PyAny>>,
    out: Option<&Bound<'py, PyAny>>,
    (name, noun): (&'static str, &str),
    valid: impl Fn(&E) -> Result<E, Err> + Sync,
    mean: impl Fn(&[E], Option<&[T]>) -> E + Sync,
) -> PyResult<Bound<'py, PyAny>>
where
    T: Float,
    E: Elem<Scalar = T> + Results,
    Err: std::fmt::Display + Send,
{
    let arg = Arg::new(a, name);
    let full = arg.shape().to_vec();
    let nb = batch_shape(&full, &E::shape(), name)?.to_vec();
    let Some((&n, batch)) = nb.split_last() else {
        return Err(PyValueError::new_err(format!(
            "expected `{name}` with shape (..., N, {}), got {}",
            E::shape()
                .iter()
                .map(|d| d.to_string())
                .collect::<Vec<_>>()
                .join(", "),
            shape_str(&full)
        )));
    };
    if n == 0 {
        return Err(PyValueError::new_err(format!(
            "`{name}` has no {noun} to average (shape {})",
            shape_str(&full)
        )));
    }
    let xs = arg.elems::<E>();
    let w = weights
        .map(|w| checked_weights::<T>(w, &nb, n))
        .transpose()?;
    let groups: Vec<usize> = (0..xs.len() / n).collect();
    E::collect(py, batch, out, |out| {
        let run = || {
            crate::parallel::map_elems(&groups, out, |&g| {
                let mut elems = Vec::with_capacity(n);
                for (k, x) in xs[g * n..(g + 1) * n].iter().enumerate() {
                    elems.push(valid(x).map_err(|e| (g * n + k, e))?);
                }
                let w = w.as_ref().map(|v| &v[g * n..(g + 1) * n]);
                Ok(mean(&elems, w))
            })
        };
        detached(py, groups.len(), run).map_err(|(_, (i, e))| {
            PyValueError::new_err(format!("{}: {e}", where_str(name, i, &nb)))
        })
    })
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    add_functions!(m, slerp, mean);
    Ok(())
}
