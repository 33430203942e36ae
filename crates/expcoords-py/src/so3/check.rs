//! Bindings of `expcoords::so3`'s `check.rs`: is it a rotation, and how far from one.

use expcoords::Real;
use expcoords::so3::{self, Mat3};
use pyo3::prelude::*;

binding! {
    /// Whether each matrix is a rotation: finite, det > 0 and max|R^T R - I| <= tol.
    ///
    /// Parameters
    /// ----------
    /// R : array_like, shape (..., 3, 3)
    /// tol : float, optional
    ///     Tolerance on the orthogonality defect; default 1e-5 (float64) or 1e-4 (float32), the
    ///     tolerance of ``log(check="raise")``.
    /// out : ndarray of bool, shape (...), optional
    ///     Where to write the result.
    ///
    /// Returns
    /// -------
    /// ndarray of bool, shape (...)
    ///     A numpy bool for a single matrix.
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np
    /// >>> from expcoords import so3
    /// >>> so3.is_rotation(np.stack([np.eye(3), np.diag([-1.0, 1.0, 1.0]), 2 * np.eye(3)]))
    /// array([ True, False, False])
    fn is_rotation(R: Mat3<T>; tol: Option<f64> = None) -> bool, out {
        so3::is_rotation(R, tol.map_or(T::ROTATION_TOL, T::from_f64))
    }
}

binding! {
    /// How far each matrix is from SO(3): (max|R^T R - I|, det R).
    ///
    /// Parameters
    /// ----------
    /// R : array_like, shape (..., 3, 3)
    /// out : tuple of ndarray, optional
    ///     Where to write the results: one array of its dtype and shape, or None (a new
    ///     array), per result, as numpy's ufuncs take ``out=(a, b)``; the tuple is returned.
    ///
    /// Returns
    /// -------
    /// defect : ndarray, shape (...)
    ///     Orthogonality defect max|R^T R - I| over all entries; 0 for an exact rotation.
    /// det : ndarray, shape (...)
    ///     Determinant: +1 for a rotation, -1 for a reflection. Both NaN for non-finite input.
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np
    /// >>> from expcoords import so3
    /// >>> defect, det = so3.diagnostics(2 * np.eye(3))
    /// >>> float(defect), float(det)
    /// (3.0, 8.0)
    fn diagnostics(R: Mat3<T>) -> (T, T), out {
        let d = so3::diagnostics(R);
        (d.defect, d.det)
    }
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    add_functions!(m, is_rotation, diagnostics);
    Ok(())
}
