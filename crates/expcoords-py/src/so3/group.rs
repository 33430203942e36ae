//! Bindings of `expcoords::so3`'s `group.rs`: composition, inverse, action (and the inverse
//! action), identity, magnitude, right-⊕/⊖, geodesic distance, approximate equality, adjoint.

use expcoords::Real;
use expcoords::so3::{self, Mat3, Vec3};
use pyo3::prelude::*;

use crate::arrays::identities;
use crate::check::Mode;
use crate::map::At;
use crate::options::{Atol, Dtype, Shape};

binding! {
    /// Composition of rotations, ``R1 @ R2`` (apply `R2` first), broadcasting.
    ///
    /// A plain 3x3 product; no validation and no re-orthogonalisation (the product of two
    /// rotations with defect δ has defect <= 2δ + 3 eps). NaN or Inf in an element gives an
    /// all-NaN result for that element.
    ///
    /// Parameters
    /// ----------
    /// R1, R2 : array_like, shape (..., 3, 3)
    ///     Rotation matrices; the batch shapes broadcast against each other (numpy rules).
    /// out : ndarray, shape (broadcast batch shape) + (3, 3), optional
    ///     Where to write the result (same dtype as the computation).
    ///
    /// Returns
    /// -------
    /// ndarray, shape (broadcast batch shape) + (3, 3)
    ///     float32 only when both inputs are float32.
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np
    /// >>> from expcoords import so3
    /// >>> R = so3.compose(so3.exp([0.0, 0.0, 0.3]), so3.exp([0.0, 0.0, 0.4]))
    /// >>> bool(np.allclose(R, so3.exp([0.0, 0.0, 0.7]), atol=1e-15))
    /// True
    fn compose(R1: Mat3<T>, R2: Mat3<T>) -> Mat3<T>, out {
        so3::compose(R1, R2)
    } kernel |a, b, o| so3::batch::compose(a, b, o)
}

binding! {
    /// Inverse of rotations, the transpose ``R^T`` (exact).
    ///
    /// Parameters
    /// ----------
    /// R : array_like, shape (..., 3, 3)
    ///     Rotation matrices (not validated). NaN or Inf gives an all-NaN element.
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
    /// >>> R = so3.exp([0.1, -0.2, 0.3])
    /// >>> bool(np.all(so3.inverse(R) == R.T))
    /// True
    fn inverse(R: Mat3<T>) -> Mat3<T>, out {
        so3::inverse(R)
    } kernel |r, o| so3::batch::inverse(r, o)
}

binding! {
    /// Rotate vectors, ``R @ v`` (or ``R^T @ v`` with ``inverse=True``), broadcasting.
    ///
    /// ``inverse=True`` applies the inverse rotation without forming it (the transposed
    /// product, exact like `inverse`), scipy's ``Rotation.apply(v, inverse=True)``.
    ///
    /// Parameters
    /// ----------
    /// R : array_like, shape (..., 3, 3)
    ///     Rotation matrices (not validated).
    /// v : array_like, shape (..., 3)
    ///     Vectors; the batch shapes of `R` and `v` broadcast against each other.
    /// inverse : bool, default False
    ///     Apply ``R^T`` instead of ``R``.
    /// out : ndarray, shape (broadcast batch shape) + (3,), optional
    ///     Where to write the result (same dtype as the computation).
    ///
    /// Returns
    /// -------
    /// ndarray, shape (broadcast batch shape) + (3,)
    ///     NaN or Inf in an element of either input gives NaN for that element.
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np
    /// >>> from expcoords import so3
    /// >>> R = so3.exp([0.0, 0.0, np.pi / 2])
    /// >>> np.round(so3.act(R, [[1.0, 0.0, 0.0], [0.0, 0.0, 2.0]]), 12) + 0.0
    /// array([[0., 1., 0.],
    ///        [0., 0., 2.]])
    /// >>> np.round(so3.act(R, [1.0, 0.0, 0.0], inverse=True), 12) + 0.0
    /// array([ 0., -1.,  0.])
    fn act(R: Mat3<T>, v: Vec3<T>; inverse: bool = false) -> Vec3<T>, out {
        if inverse { so3::act_inverse(R, v) } else { so3::act(R, v) }
    } kernel |r, v, o| (!inverse).then(|| so3::batch::act(r, v, o))
}

/// Identity rotations, ``numpy.eye(3)`` of batch shape `shape` (scipy's ``Rotation.identity``).
///
/// Parameters
/// ----------
/// shape : int or tuple of int, default ()
///     Batch shape of the result.
/// dtype : float32 or float64, default float64
///
/// Returns
/// -------
/// ndarray, shape shape + (3, 3)
///
/// Examples
/// --------
/// >>> from expcoords import so3
/// >>> so3.identity()
/// array([[1., 0., 0.],
///        [0., 1., 0.],
///        [0., 0., 1.]])
/// >>> so3.identity((2, 5), dtype="float32").shape
/// (2, 5, 3, 3)
#[pyfunction]
#[pyo3(signature = (shape=None, dtype=None))]
fn identity<'py>(
    py: Python<'py>,
    shape: Option<&Bound<'py, PyAny>>,
    dtype: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    let batch = shape.map(Shape::parse).transpose()?.unwrap_or_default();
    let single = dtype.map(Dtype::parse).transpose()?.unwrap_or(false);
    identities(py, &batch, 3, single)
}

binding! {
    /// Rotation angles ``|log(R)|`` in [0, π] (scipy's ``Rotation.magnitude``).
    ///
    /// ``2 atan2(|v|, w)`` of the Shepperd quaternion (no arccos of the trace, which loses half
    /// the digits near 0 and π); below `log`'s series switch (|v|/w < 1e-4 float64, 1e-2
    /// float32) the series ``(2|v|/w)(1 - (|v|/w)^2/3)``, exact down to subnormal angles: the
    /// formula of `distance` (``magnitude(R) == distance(identity(), R)`` bitwise).
    /// Accuracy: <= 2 eps relative from the smallest angle to exactly π.
    ///
    /// Parameters
    /// ----------
    /// R : array_like, shape (..., 3, 3)
    /// check : {"raise", "project", "none"}, default "raise"
    ///     As for `log`.
    /// out : ndarray, shape (...), optional
    ///     Where to write the result (same dtype as the computation).
    ///
    /// Returns
    /// -------
    /// ndarray, shape (...)
    ///     A numpy scalar for a single rotation; NaN for NaN/Inf input.
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np
    /// >>> from expcoords import so3
    /// >>> float(so3.magnitude(so3.exp([1e-300, 0.0, 0.0])))
    /// 1e-300
    /// >>> float(so3.magnitude(np.diag([1.0, -1.0, -1.0]))) == np.pi
    /// True
    fn magnitude(R: Mat3<T>; check: &str = "raise" => Mode) -> Result<T>, out {
        so3::magnitude(&so3::validated(R, check.get())?)
    }
}

binding! {
    /// Right-plus ``R ⊕ w = R @ exp(w)`` (Solà et al. 2018, eq. 25), broadcasting.
    ///
    /// Moves from `R` along the tangent vector `w` given in the local (body) frame; the inverse
    /// of `minus`: ``plus(R2, minus(R1, R2)) ≈ R1``.
    ///
    /// Parameters
    /// ----------
    /// R : array_like, shape (..., 3, 3)
    ///     Rotation matrices (not validated).
    /// w : array_like, shape (..., 3)
    ///     Local tangent vectors, any magnitude; batch shapes broadcast.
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
    /// >>> R = so3.plus(np.eye(3), [0.1, 0.2, 0.3])
    /// >>> bool(np.all(R == so3.exp([0.1, 0.2, 0.3])))
    /// True
    fn plus(R: Mat3<T>, w: Vec3<T>) -> Mat3<T>, out {
        so3::plus(R, w)
    } kernel |r, w, o| so3::batch::plus(r, w, o)
}

binding! {
    /// Right-minus ``R1 ⊖ R2 = log(R2^T @ R1)`` (Solà et al. 2018, eq. 26), broadcasting.
    ///
    /// The local tangent vector taking `R2` to `R1`, with norm in [0, π], by the stable `log`
    /// (exact near π; at an exact half turn `log`'s sign rule).
    ///
    /// Parameters
    /// ----------
    /// R1, R2 : array_like, shape (..., 3, 3)
    ///     Rotation matrices; batch shapes broadcast.
    /// check : {"raise", "project", "none"}, default "raise"
    ///     Validation of both inputs, as for `log`: ``"raise"`` gives a ``ValueError`` naming the
    ///     argument and the first bad index (det <= 0 or max|R^T R - I| > 1e-5 / 1e-4 for
    ///     float32); ``"project"`` uses the nearest rotations; ``"none"`` skips the check.
    /// out : ndarray, shape (broadcast batch shape) + (3,), optional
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
    /// >>> d = so3.minus(so3.exp([0.0, 0.0, 0.5]), so3.exp([0.0, 0.0, 0.2]))
    /// >>> np.round(d, 15) + 0.0
    /// array([0. , 0. , 0.3])
    fn minus(R1: Mat3<T>, R2: Mat3<T>; check: &str = "raise" => Mode) -> Result<Vec3<T>>, out {
        let r1 = so3::validated(R1, check.get())?;
        so3::minus(&r1, &so3::validated(R2, check.get()).at("R2")?)
    } kernel |a, b, o| {
        crate::check::fused(check, [(a, "R1"), (b, "R2")], |c| so3::batch::minus(a, b, o, c))
    }
}

binding! {
    /// Geodesic distance ``|log(R1^T @ R2)|`` in [0, π], broadcasting.
    ///
    /// The angle of the relative rotation, ``2 atan2(|v|, w)`` of its Shepperd quaternion (by the
    /// series of `log` for small |v|/w, so subnormal angles are kept): a few eps relative from
    /// the smallest subnormal to exactly π (no arccos of a trace, which loses half the digits
    /// near 0 and near π).
    ///
    /// Parameters
    /// ----------
    /// R1, R2 : array_like, shape (..., 3, 3)
    ///     Rotation matrices; batch shapes broadcast.
    /// check : {"raise", "project", "none"}, default "raise"
    ///     As for `minus`.
    /// out : ndarray, shape (broadcast batch shape), optional
    ///     Where to write the result (same dtype as the computation).
    ///
    /// Returns
    /// -------
    /// ndarray, shape (broadcast batch shape)
    ///     A numpy scalar for a single pair.
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np
    /// >>> from expcoords import so3
    /// >>> float(so3.distance(np.eye(3), np.diag([1.0, -1.0, -1.0]))) == np.pi
    /// True
    /// >>> float(so3.distance(np.eye(3), so3.exp([1e-12, 0.0, 0.0])))
    /// 1e-12
    fn distance(R1: Mat3<T>, R2: Mat3<T>; check: &str = "raise" => Mode) -> Result<T>, out {
        let r1 = so3::validated(R1, check.get())?;
        so3::distance(&r1, &so3::validated(R2, check.get()).at("R2")?)
    } kernel |a, b, o| {
        crate::check::fused(check, [(a, "R1"), (b, "R2")], |c| so3::batch::distance(a, b, o, c))
    }
}

binding! {
    /// Whether rotation matrices are equal within an angle: ``distance(R1, R2) <= atol``.
    ///
    /// The geodesic angle ``|log(R1^T @ R2)|`` of `distance` (Solà et al. 2018, eq. 26), so the
    /// test is exact down to the smallest subnormal angle and at π, for matrices of any batch
    /// shape (broadcasting). This is the test for matrices; `equivalent` takes rotation vectors.
    /// NaN or Inf in an element gives False there (NaN is never close, as in `numpy.isclose`).
    ///
    /// Parameters
    /// ----------
    /// R1, R2 : array_like, shape (..., 3, 3)
    ///     Rotation matrices; batch shapes broadcast.
    /// atol : float, optional
    ///     Angle tolerance, >= 0. Default 1e-8 rad for float64 (scipy's
    ///     ``Rotation.approx_equal``) and 1e-4 rad for float32: about √eps, far above the few
    ///     eps by which one rotation computed along two paths differs.
    /// degrees : bool, default False
    ///     `atol` is in degrees (as in scipy).
    /// check : {"raise", "project", "none"}, default "raise"
    ///     As for `minus`: a matrix that is not a rotation raises ``ValueError``.
    /// out : ndarray of bool, shape (broadcast batch shape), optional
    ///     Where to write the result.
    ///
    /// Returns
    /// -------
    /// ndarray of bool, shape (broadcast batch shape)
    ///     A numpy bool for a single pair.
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np
    /// >>> from expcoords import so3
    /// >>> R = so3.exp([0.1, 0.2, 0.3])
    /// >>> so3.approx_equal(R, so3.from_quat(so3.to_quat(R)))
    /// np.True_
    /// >>> so3.approx_equal(R, so3.exp([[0.1, 0.2, 0.3 + 1e-6], [0.1, 0.2, 0.3]]))
    /// array([False,  True])
    /// >>> so3.approx_equal(R, so3.exp([0.1, 0.2, 0.3 + 1e-6]), atol=1e-4, degrees=True)
    /// np.True_
    fn approx_equal(
        R1: Mat3<T>,
        R2: Mat3<T>;
        atol: Option<f64> = None => Atol,
        degrees: bool = false,
        check: &str = "raise" => Mode
    ) -> Result<bool>, out {
        let atol = atol.map(|a| T::from_f64(if degrees { a.to_radians() } else { a }));
        let r1 = so3::validated(R1, check.get())?;
        so3::approx_equal(&r1, &so3::validated(R2, check.get()).at("R2")?, atol)
    } kernel |a, b, o| {
        let atol = atol.map(|x| T::from_f64(if degrees { x.to_radians() } else { x }));
        crate::check::fused(check, [(a, "R1"), (b, "R2")], |c| {
            so3::batch::approx_equal(a, b, o, atol, c)
        })
    }
}

binding! {
    /// Adjoint matrix of SO(3), ``Ad_R = R`` (Solà et al. 2018, eq. 138).
    ///
    /// ``R @ exp(w) @ R^T == exp(adjoint(R) @ w)``: the adjoint maps local tangent vectors to
    /// global ones. For SO(3) it is the rotation itself (a copy; NaN/Inf gives all NaN).
    ///
    /// Parameters
    /// ----------
    /// R : array_like, shape (..., 3, 3)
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
    /// >>> R = so3.exp([0.3, 0.1, -0.2])
    /// >>> bool(np.all(so3.adjoint(R) == R))
    /// True
    fn adjoint(R: Mat3<T>) -> Mat3<T>, out {
        so3::adjoint(R)
    } kernel |r, o| so3::batch::adjoint(r, o)
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    add_functions!(
        m,
        compose,
        inverse,
        act,
        identity,
        magnitude,
        plus,
        minus,
        distance,
        approx_equal,
        adjoint
    );
    Ok(())
}
