//! Bindings of `expcoords::se3`'s `validate.rs`: is it a rigid motion, and how far from one.

use expcoords::Real;
use expcoords::se3::{self, Mat4};
use pyo3::prelude::*;

binding! {
    /// Whether each 4x4 matrix is a rigid motion (rotation block and bottom row within tol).
    ///
    /// Finite, rotation block with det > 0 and max|R^T R - I| <= tol, bottom row within tol of
    /// (0, 0, 0, 1): the test of ``check="raise"`` of every se3 function (scipy's
    /// ``RigidTransform.from_matrix`` rejects a bad last row too).
    ///
    /// Parameters
    /// ----------
    /// g : array_like, shape (..., 4, 4)
    /// tol : float, optional
    ///     Default 1e-5 (float64) or 1e-4 (float32), the tolerance of ``log(check="raise")``.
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
    /// >>> from expcoords import se3
    /// >>> bad = np.eye(4)
    /// >>> bad[3, 0] = 0.5
    /// >>> se3.is_transform(np.stack([np.eye(4), bad]))
    /// array([ True, False])
    fn is_transform(g: Mat4<T>; tol: Option<f64> = None) -> bool, out {
        se3::is_transform(g, tol.map_or(T::ROTATION_TOL, T::from_f64))
    }
}

binding! {
    /// How far each 4x4 matrix is from SE(3): (bottom-row deviation, rotation-block defect, det).
    ///
    /// Parameters
    /// ----------
    /// g : array_like, shape (..., 4, 4)
    /// out : tuple of ndarray, optional
    ///     Where to write the results: one array of its dtype and shape, or None (a new
    ///     array), per result, as numpy's ufuncs take ``out=(a, b)``; the tuple is returned.
    ///
    /// Returns
    /// -------
    /// bottom : ndarray, shape (...)
    ///     max|bottom row - (0, 0, 0, 1)|; 0 for a rigid motion.
    /// defect : ndarray, shape (...)
    ///     Orthogonality defect max|R^T R - I| of the rotation block.
    /// det : ndarray, shape (...)
    ///     det R of the rotation block. All three NaN for non-finite input.
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np
    /// >>> from expcoords import se3
    /// >>> g = np.eye(4)
    /// >>> g[3, 3] = 2.0
    /// >>> [float(x) for x in se3.diagnostics(g)]
    /// [1.0, 0.0, 1.0]
    fn diagnostics(g: Mat4<T>) -> (T, T, T), out {
        let d = se3::diagnostics(g);
        (d.bottom, d.defect, d.det)
    }
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    add_functions!(m, is_transform, diagnostics);
    Ok(())
}
