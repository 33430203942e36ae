//! Bindings of `expcoords::se3`'s `screw.rs`: screws of twists (Chasles' theorem) and the
//! geodesic interpolation of rigid motions.

use expcoords::se3::{self, Mat4, Twist};
use expcoords::so3::Vec3;
use pyo3::prelude::*;

use crate::check::RaiseOrNone;
use crate::map::At;

binding! {
    /// The screw of each twist (Chasles' theorem, MLS §2.3.2): axis point, direction, pitch, magnitude.
    ///
    /// For omega != 0: magnitude M = |omega|, direction u = omega/|omega|, pitch
    /// h = u.v/|omega|, point q = (u x v)/|omega| (the point of the axis nearest the origin).
    /// A pure translation (omega = 0) has h = inf, M = |v|, u = v/|v|, q = 0; the zero twist
    /// gives u = (1, 0, 0), M = 0, h = inf, q = 0. ``to_screw(se3.log(g))`` is the screw motion
    /// of g. NaN or Inf gives NaN.
    ///
    /// Parameters
    /// ----------
    /// xi : array_like, shape (..., 6)
    ///     Twists (v, omega).
    /// out : tuple of ndarray, optional
    ///     Where to write the results: one array of its dtype and shape, or None (a new
    ///     array), per result, as numpy's ufuncs take ``out=(a, b)``; the tuple is returned.
    ///
    /// Returns
    /// -------
    /// point : ndarray, shape (..., 3)
    /// axis : ndarray, shape (..., 3)
    /// pitch : ndarray, shape (...)
    /// magnitude : ndarray, shape (...)
    ///     numpy scalars for a single twist.
    ///
    /// Examples
    /// --------
    /// >>> from expcoords import se3
    /// >>> q, u, h, M = se3.to_screw([0.0, -1.0, 0.0, 0.0, 0.0, 1.0])  # revolute about z through (1,0,0)
    /// >>> q + 0.0, u, float(h), float(M)
    /// (array([1., 0., 0.]), array([0., 0., 1.]), 0.0, 1.0)
    fn to_screw(xi: Twist<T>) -> (Vec3<T>, Vec3<T>, T, T), out {
        let s = se3::to_screw(xi);
        (s.point, s.axis, s.pitch, s.magnitude)
    }
}

binding! {
    /// Twists of screws (MLS §2.3.2), the inverse of `to_screw`, broadcasting.
    ///
    /// ``xi = M (q x u + h u, u)`` for finite pitch h and ``xi = (M u, 0)`` for infinite pitch (a
    /// pure translation by M along u). `axis` is normalised here; a zero axis is a ``ValueError``
    /// naming the index.
    ///
    /// Parameters
    /// ----------
    /// point : array_like, shape (..., 3)
    ///     A point q on the axis.
    /// axis : array_like, shape (..., 3)
    ///     Axis directions (normalised here).
    /// pitch : array_like, shape (...)
    ///     Pitches h (translation per radian); ``inf`` for pure translations.
    /// magnitude : array_like, shape (...)
    ///     Rotation angles M (or translation lengths for infinite pitch).
    /// out : ndarray, shape (broadcast batch shape) + (6,), optional
    ///     Where to write the result (same dtype as the computation).
    ///
    /// Returns
    /// -------
    /// ndarray, shape (broadcast batch shape) + (6,)
    ///     Twists (v, omega).
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np
    /// >>> from expcoords import se3
    /// >>> se3.from_screw([1.0, 0.0, 0.0], [0.0, 0.0, 1.0], 0.0, np.pi / 2)
    /// array([ 0.        , -1.57079633,  0.        ,  0.        ,  0.        ,
    ///         1.57079633])
    /// >>> se3.from_screw([0.0, 0.0, 0.0], [0.0, 0.0, 1.0], np.inf, 2.0)
    /// array([0., 0., 2., 0., 0., 0.])
    fn from_screw(point: Vec3<T>, axis: Vec3<T>, pitch: T, magnitude: T) -> Result<Twist<T>>, out {
        se3::from_screw(point, axis, *pitch, *magnitude).at("axis")?
    }
}

binding! {
    /// Geodesic interpolation of rigid motions, ``g1 @ exp(t * log(inv(g1) @ g2))``, broadcasting.
    ///
    /// The constant-twist screw motion from `g1` (t = 0, exactly) to `g2` (t = 1); other t
    /// extrapolate. The relative motion's log is principal (rotation angle <= pi).
    ///
    /// Parameters
    /// ----------
    /// g1, g2 : array_like, shape (..., 4, 4)
    ///     Homogeneous matrices.
    /// t : array_like, shape (...)
    ///     Interpolation parameters; batch shapes of all three broadcast.
    /// check : {"raise", "none"}, default "raise"
    ///     ``"raise"``: ``ValueError`` naming the argument and index if `g1` or `g2` is not a
    ///     rigid motion (as for `log`).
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
    /// >>> g = se3.interpolate(np.eye(4), se3.exp([2.0, 0.0, 0.0, 0.0, 0.0, 1.0]), 0.5)
    /// >>> bool(np.allclose(g, se3.exp([1.0, 0.0, 0.0, 0.0, 0.0, 0.5]), atol=1e-15))
    /// True
    fn interpolate(
        g1: Mat4<T>,
        g2: Mat4<T>,
        t: T;
        check: &str = "raise" => RaiseOrNone
    ) -> Result<Mat4<T>>, out {
        if let Some(tol) = check.tol() {
            se3::check(g1, tol)?;
            se3::check(g2, tol).at("g2")?;
        }
        se3::interpolate(g1, g2, *t)
    }
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    add_functions!(m, to_screw, from_screw, interpolate);
    Ok(())
}
