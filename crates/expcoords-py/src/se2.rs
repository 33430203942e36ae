//! `expcoords._core.se2`: the compiled entry points of `expcoords.se2` (array plumbing only).

use expcoords::se2;
use numpy::PyArrayDyn;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

use crate::arrays::{Float, flat, map_unary, mat};
use crate::se3::{Mode, dispatch_many, map_n, mode, unary};

unary!(
    /// The 3x3 matrices ``[[0, -theta, vx], [theta, 0, vy], [0, 0, 0]]`` of planar twists, exact.
    ///
    /// Parameters
    /// ----------
    /// xi : array_like, shape (..., 3)
    ///     Planar twists (vx, vy, theta), translation first as in MLS.
    ///
    /// Returns
    /// -------
    /// ndarray, shape (..., 3, 3)
    ///
    /// Examples
    /// --------
    /// >>> from expcoords import se2
    /// >>> se2.hat([1.0, 2.0, 3.0])
    /// array([[ 0., -3.,  1.],
    ///        [ 3.,  0.,  2.],
    ///        [ 0.,  0.,  0.]])
    hat, xi, [3] => [3, 3], 3 => 9, |x| flat(se2::hat(x))
);

unary!(
    /// The planar twists ``(X[0,2], X[1,2], (X[1,0] - X[0,1]) / 2)`` of 3x3 matrices; inverse of `hat`.
    ///
    /// Parameters
    /// ----------
    /// X : array_like, shape (..., 3, 3)
    ///
    /// Returns
    /// -------
    /// ndarray, shape (..., 3)
    ///     ``vee(hat(xi)) == xi`` bitwise.
    ///
    /// Examples
    /// --------
    /// >>> from expcoords import se2
    /// >>> se2.vee(se2.hat([1.0, 2.0, 3.0]))
    /// array([1., 2., 3.])
    vee, X, [3, 3] => [3], 9 => 3, |x| se2::vee(&mat(x))
);

unary!(
    /// Planar rigid motions ``[[R(theta), V(theta) v], [0, 0, 1]]`` of twists (vx, vy, theta).
    ///
    /// ``V = [[A, -B], [B, A]]``, A = sin(theta)/theta, B = (1 - cos theta)/theta computed as
    /// sin(theta/2) * sinc(theta/2): no cancellation at any angle, so no series is needed;
    /// theta = 0 gives p = v exactly. The bottom row is exactly (0, 0, 1).
    ///
    /// Parameters
    /// ----------
    /// xi : array_like, shape (..., 3)
    ///     Planar twists (vx, vy, theta).
    ///
    /// Returns
    /// -------
    /// ndarray, shape (..., 3, 3)
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np
    /// >>> from expcoords import se2
    /// >>> np.round(se2.exp([np.pi / 2, 0.0, np.pi / 2]), 12) + 0.0
    /// array([[ 0., -1.,  1.],
    ///        [ 1.,  0.,  1.],
    ///        [ 0.,  0.,  1.]])
    exp, xi, [3] => [3, 3], 3 => 9, |x| flat(se2::exp(x))
);

/// Principal exponential coordinates (vx, vy, theta) of planar rigid motions, theta in (-pi, pi].
///
/// ``theta = so2.log(R)``, ``v = V^-1 p`` with ``V^-1 = [[a, h], [-h, a]]``, h = theta/2,
/// a = h cot h = cos h / sinc h: exact at 0 and at pi, no series needed.
///
/// Parameters
/// ----------
/// g : array_like, shape (..., 3, 3)
///     Homogeneous matrices ``[[R, p], [0, 0, 1]]``.
/// check : {"raise", "project", "none"}, default "raise"
///     ``"raise"``: ``ValueError`` naming the first bad index if R is not a rotation
///     (det <= 0 or max|R^T R - I| > 1e-5 / 1e-4 for float32) or the bottom row is off
///     (0, 0, 1) by more than that. ``"project"`` and ``"none"``: no checks (the angle is that
///     of the nearest rotation anyway).
///
/// Returns
/// -------
/// ndarray, shape (..., 3)
///
/// Examples
/// --------
/// >>> import numpy as np
/// >>> from expcoords import se2
/// >>> xi = np.array([1.0, -2.0, 3.0])
/// >>> bool(np.allclose(se2.log(se2.exp(xi)), xi, rtol=1e-15, atol=0))
/// True
#[pyfunction]
#[pyo3(signature = (g, check="raise"))]
fn log<'py>(py: Python<'py>, g: &Bound<'py, PyAny>, check: &str) -> PyResult<Bound<'py, PyAny>> {
    fn go<'py, T: Float>(
        py: Python<'py>,
        a: &Bound<'py, PyArrayDyn<T>>,
        mode: Mode,
    ) -> PyResult<Bound<'py, PyAny>> {
        map_unary(
            py,
            a,
            "g",
            &[3, 3],
            &[3],
            None,
            |x: &[T; 9]| match mode {
                Mode::Raise => se2::log_checked(&mat(x), T::ROTATION_TOL),
                _ => Ok(se2::log(&mat(x))),
            },
            |at, e| PyValueError::new_err(format!("{at}: {e}")),
        )
        .map(Bound::into_any)
    }
    let mode = mode(check)?;
    dispatch!(g, "g", |a| go(py, &a, mode))
}

/// Composition of planar rigid motions, ``g1 @ g2`` (apply `g2` first), broadcasting.
///
/// Parameters
/// ----------
/// g1, g2 : array_like, shape (..., 3, 3)
///
/// Returns
/// -------
/// ndarray, shape (broadcast batch shape) + (3, 3)
///     Bottom row exactly (0, 0, 1).
///
/// Examples
/// --------
/// >>> from expcoords import se2
/// >>> a = se2.exp([1.0, 0.0, 0.0])
/// >>> se2.compose(a, a)[:2, 2]
/// array([2., 0.])
#[pyfunction]
#[pyo3(signature = (g1, g2))]
fn compose<'py>(
    py: Python<'py>,
    g1: &Bound<'py, PyAny>,
    g2: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    dispatch_many!(&[(g1, "g1"), (g2, "g2")], |v| {
        map_n(
            py,
            &[(&v[0], "g1", &[3, 3]), (&v[1], "g2", &[3, 3])],
            &[3, 3],
            |x: &[_; 18]| {
                let (a, b): ([_; 9], [_; 9]) = (
                    core::array::from_fn(|i| x[i]),
                    core::array::from_fn(|i| x[9 + i]),
                );
                Ok(flat(se2::compose(&mat(&a), &mat(&b))))
            },
        )
        .map(Bound::into_any)
    })
}

unary!(
    /// Inverse planar rigid motions ``[[R^T, -R^T p], [0, 0, 1]]``.
    ///
    /// Parameters
    /// ----------
    /// g : array_like, shape (..., 3, 3)
    ///
    /// Returns
    /// -------
    /// ndarray, shape (..., 3, 3)
    ///
    /// Examples
    /// --------
    /// >>> from expcoords import se2
    /// >>> se2.inverse(se2.exp([1.0, 2.0, 0.0]))[:2, 2]
    /// array([-1., -2.])
    inverse, g, [3, 3] => [3, 3], 9 => 9, |x| flat(se2::inverse(&mat(x)))
);

/// Apply planar rigid motions to points, ``R @ x + p``, broadcasting.
///
/// Parameters
/// ----------
/// g : array_like, shape (..., 3, 3)
/// points : array_like, shape (..., 2)
///
/// Returns
/// -------
/// ndarray, shape (broadcast batch shape) + (2,)
///
/// Examples
/// --------
/// >>> from expcoords import se2
/// >>> se2.act(se2.exp([1.0, 2.0, 0.0]), [[0.0, 0.0], [1.0, 1.0]])
/// array([[1., 2.],
///        [2., 3.]])
#[pyfunction]
#[pyo3(signature = (g, points))]
fn act<'py>(
    py: Python<'py>,
    g: &Bound<'py, PyAny>,
    points: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    dispatch_many!(&[(g, "g"), (points, "points")], |v| {
        map_n(
            py,
            &[(&v[0], "g", &[3, 3]), (&v[1], "points", &[2])],
            &[2],
            |x: &[_; 11]| {
                let a: [_; 9] = core::array::from_fn(|i| x[i]);
                Ok(se2::act(&mat(&a), &[x[9], x[10]]))
            },
        )
        .map(Bound::into_any)
    })
}

pub fn register(parent: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = parent.py();
    let m = PyModule::new(py, "se2")?;
    m.add_function(wrap_pyfunction!(hat, &m)?)?;
    m.add_function(wrap_pyfunction!(vee, &m)?)?;
    m.add_function(wrap_pyfunction!(exp, &m)?)?;
    m.add_function(wrap_pyfunction!(log, &m)?)?;
    m.add_function(wrap_pyfunction!(compose, &m)?)?;
    m.add_function(wrap_pyfunction!(inverse, &m)?)?;
    m.add_function(wrap_pyfunction!(act, &m)?)?;
    parent.add_submodule(&m)?;
    Ok(())
}
