//! Bindings of `expcoords::se3`'s `group_ops.rs`: identity, right-⊕/⊖ (Solà et al. eqs.
//! 25-26), the two distances and the mean of rigid motions.

use expcoords::se3::{self, Mat4, Twist};
use expcoords::so3::MeanMethod;
use numpy::PyArrayDyn;
use pyo3::prelude::*;

use crate::arrays::identities;
use crate::check::Mode;
use crate::dtype::{Float, Floats, promote};
use crate::map::At;
use crate::options::{Dtype, Method, Shape};
use crate::so3::interp::group_mean;

/// Identity motions, ``numpy.eye(4)`` of batch shape `shape` (``RigidTransform.identity``).
///
/// Parameters
/// ----------
/// shape : int or tuple of int, default ()
///     Batch shape of the result.
/// dtype : float32 or float64, default float64
///
/// Returns
/// -------
/// ndarray, shape shape + (4, 4)
///
/// Examples
/// --------
/// >>> from expcoords import se3
/// >>> se3.identity(3).shape
/// (3, 4, 4)
#[pyfunction]
#[pyo3(signature = (shape=None, dtype=None))]
fn identity<'py>(
    py: Python<'py>,
    shape: Option<&Bound<'py, PyAny>>,
    dtype: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    let batch = shape.map(Shape::parse).transpose()?.unwrap_or_default();
    let single = dtype.map(Dtype::parse).transpose()?.unwrap_or(false);
    identities(py, &batch, 4, single)
}

binding! {
    /// Right-plus ``g ⊕ xi = g @ exp(xi)`` (Solà et al. 2018, eq. 25), broadcasting.
    ///
    /// Moves from `g` along the twist `xi` = (v, omega) given in the local (body) frame; the
    /// inverse of `minus`: ``minus(plus(g, xi), g) == xi`` to a few eps for |omega| < π.
    ///
    /// Parameters
    /// ----------
    /// g : array_like, shape (..., 4, 4)
    /// xi : array_like, shape (..., 6)
    ///     Local twists (v, omega), any size; batch shapes broadcast.
    /// check : {"raise", "project", "none"}, default "raise"
    ///     Validation of `g`, as for `log`.
    /// out : ndarray, shape (broadcast batch shape) + (4, 4), optional
    ///     Where to write the result (same dtype as the computation).
    ///
    /// Returns
    /// -------
    /// ndarray, shape (broadcast batch shape) + (4, 4)
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np
    /// >>> from expcoords import se3
    /// >>> g = se3.plus(np.eye(4), [1.0, 0.0, 0.0, 0.0, 0.0, 0.5])
    /// >>> bool(np.allclose(g, se3.exp([1.0, 0.0, 0.0, 0.0, 0.0, 0.5]), rtol=0, atol=1e-15))
    /// True
    fn plus(g: Mat4<T>, xi: Twist<T>; check: &str = "raise" => Mode) -> Result<Mat4<T>>, out {
        se3::plus(&se3::validated(g, check.get())?, xi)
    }
}

binding! {
    /// Right-minus ``g1 ⊖ g2 = log(g2^-1 @ g1)`` (Solà et al. 2018, eq. 26), broadcasting.
    ///
    /// The local twist taking `g2` to `g1`; the relative motion is formed as
    /// ``(R2^T R1, R2^T (p1 - p2))`` (no inverse matrix), then `log` (exact near π).
    ///
    /// Parameters
    /// ----------
    /// g1, g2 : array_like, shape (..., 4, 4)
    ///     Batch shapes broadcast.
    /// check : {"raise", "project", "none"}, default "raise"
    ///     Validation of both inputs (rotation block and bottom row), as for `log`; the
    ///     ``ValueError`` names the argument and the first bad index.
    /// out : ndarray, shape (broadcast batch shape) + (6,), optional
    ///     Where to write the result (same dtype as the computation).
    ///
    /// Returns
    /// -------
    /// ndarray, shape (broadcast batch shape) + (6,)
    ///     Twists (v, omega), |omega| in [0, π].
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np
    /// >>> from expcoords import se3
    /// >>> g1 = se3.exp([1.0, 2.0, 3.0, 0.0, 0.0, 0.5])
    /// >>> np.round(se3.minus(g1, np.eye(4)), 15) + 0.0
    /// array([1. , 2. , 3. , 0. , 0. , 0.5])
    fn minus(g1: Mat4<T>, g2: Mat4<T>; check: &str = "raise" => Mode) -> Result<Twist<T>>, out {
        let a = se3::validated(g1, check.get())?;
        se3::minus(&a, &se3::validated(g2, check.get()).at("g2")?)
    }
}

binding! {
    /// The rotation angle and the translation distance between rigid motions, broadcasting.
    ///
    /// ``angle = so3.distance(R1, R2)`` in [0, π] (2 atan2 of the relative quaternion: exact at
    /// tiny angles and at π) and ``|p1 - p2|`` (scaled norm). There is no canonical single
    /// metric on SE(3) (any weighting of the two mixes units), so both are returned.
    ///
    /// Parameters
    /// ----------
    /// g1, g2 : array_like, shape (..., 4, 4)
    /// check : {"raise", "project", "none"}, default "raise"
    ///     As for `minus`.
    /// out : tuple of ndarray, optional
    ///     Where to write the results: one array of its dtype and shape, or None (a new
    ///     array), per result, as numpy's ufuncs take ``out=(a, b)``; the tuple is returned.
    ///
    /// Returns
    /// -------
    /// angle : ndarray, shape (broadcast batch shape)
    /// translation : ndarray, shape (broadcast batch shape)
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np
    /// >>> from expcoords import se3
    /// >>> angle, dist = se3.distance(np.eye(4), se3.exp([3.0, 4.0, 0.0, 0.0, 0.0, 0.0]))
    /// >>> float(angle), float(dist)
    /// (0.0, 5.0)
    fn distance(g1: Mat4<T>, g2: Mat4<T>; check: &str = "raise" => Mode) -> Result<(T, T)>, out {
        let a = se3::validated(g1, check.get())?;
        se3::distance(&a, &se3::validated(g2, check.get()).at("g2")?)
    }
}

/// Mean rigid motion over the axis of length N of ``g`` with shape (..., N, 4, 4).
///
/// ``"geodesic"`` (default): the bi-invariant mean M with ``sum_i w_i log(M^-1 g_i) = 0``
/// (the exponential barycentre), by Gauss-Newton ``M <- M exp(sum_i w_i log(M^-1 g_i) / sum w)``
/// from the chordal start, with the stopping rules of `so3.mean` (update <= 1e-12 float64 /
/// 1e-6 float32, or 50 steps); unique when the rotations lie within a ball of radius π/2.
/// ``"chordal"``: scipy's ``RigidTransform.mean``: the chordal mean rotation (`so3.mean`'s) and
/// the weighted arithmetic mean translation.
///
/// Parameters
/// ----------
/// g : array_like, shape (..., N, 4, 4)
///     N >= 1.
/// weights : array_like, shape broadcastable to (..., N), optional
///     Non-negative finite weights, not all zero (default: all 1); else ``ValueError``.
/// method : {"geodesic", "chordal"}, default "geodesic"
/// check : {"raise", "project", "none"}, default "raise"
///     Validation of every motion, as for `log`.
/// out : ndarray, shape (..., 4, 4), optional
///     Where to write the result (same dtype as the computation), as for `numpy.mean`.
///
/// Returns
/// -------
/// ndarray, shape (..., 4, 4)
///
/// Examples
/// --------
/// >>> import numpy as np
/// >>> from expcoords import se3
/// >>> c = se3.exp([1.0, 2.0, 3.0, 0.3, -0.2, 1.0])
/// >>> xi = np.array([0.5, -0.2, 0.1, 0.2, 0.1, -0.3])
/// >>> m = se3.mean(se3.plus(c, np.stack([xi, -xi])))  # antithetic pair about c
/// >>> bool(np.allclose(m, c, rtol=0, atol=1e-14))
/// True
#[pyfunction]
#[pyo3(signature = (g, weights=None, method="geodesic", check="raise", out=None))]
fn mean<'py>(
    py: Python<'py>,
    g: &Bound<'py, PyAny>,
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
            ("g", "motions"),
            |m: &Mat4<T>| se3::validated(m, check.get()),
            |mats, w| se3::mean(mats, w, method).0,
        )
    }
    let (method, check) = (Method::parse(method)?, Mode::parse(check)?);
    match promote([(g, "g")])? {
        Floats::F64([a]) => go(py, &a, weights, method, check, out),
        Floats::F32([a]) => go(py, &a, weights, method, check, out),
    }
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    add_functions!(m, identity, plus, minus, distance, mean);
    Ok(())
}
