//! Bindings of `expcoords::so3`'s `axis_angle.rs`: Euler's rotation theorem both ways.

use expcoords::so3::{self, Mat3, Vec3};
use pyo3::prelude::*;

use crate::check::Mode;

binding! {
    /// Euler's rotation theorem (MLS Thm. 2.6): the unit axis and the angle in [0, π] of each R.
    ///
    /// From Shepperd's quaternion (q_w, v): axis = v/|v|, angle = 2 atan2(|v|, q_w), so the axis
    /// is exact to rounding even for tiny angles. At angle 0 the axis is arbitrary (the
    /// singularity at I); (1, 0, 0) is returned. At π the axis follows `log`'s sign rule.
    ///
    /// Parameters
    /// ----------
    /// R : array_like, shape (..., 3, 3)
    /// check : {"raise", "project", "none"}, default "raise"
    ///     As for `log`.
    /// out : tuple of ndarray, optional
    ///     Where to write the results: one array of its dtype and shape, or None (a new
    ///     array), per result, as numpy's ufuncs take ``out=(a, b)``; the tuple is returned.
    ///
    /// Returns
    /// -------
    /// axis : ndarray, shape (..., 3)
    /// angle : ndarray, shape (...)
    ///     A numpy scalar for a single matrix.
    ///
    /// Examples
    /// --------
    /// >>> from expcoords import so3
    /// >>> axis, angle = so3.axis_angle(so3.exp([0.0, 0.0, -0.5]))
    /// >>> axis, round(float(angle), 15)
    /// (array([ 0.,  0., -1.]), 0.5)
    /// >>> import numpy as np
    /// >>> axis, angle = np.empty((2, 3)), np.empty(2)
    /// >>> R = so3.exp([[0.0, 0.0, 0.5], [0.25, 0.0, 0.0]])
    /// >>> _ = so3.axis_angle(R, out=(axis, angle))
    /// >>> angle
    /// array([0.5 , 0.25])
    fn axis_angle(R: Mat3<T>; check: &str = "raise" => Mode) -> Result<(Vec3<T>, T)>, out {
        so3::axis_angle(&so3::validated(R, check.get())?)
    }
}

binding! {
    /// Rotation by `angle` about `axis`: ``exp(hat(axis / |axis|) * angle)``.
    ///
    /// Rodrigues from the half angle, q = (cos(angle/2), sin(angle/2) axis/|axis|); any finite
    /// angle (negative turns the other way). A zero axis is a ``ValueError`` naming the index;
    /// NaN or Inf gives NaN.
    ///
    /// Parameters
    /// ----------
    /// axis : array_like, shape (..., 3)
    ///     Axes, normalised here.
    /// angle : array_like, shape (...)
    ///     Angles in radians; broadcast against the batch shape of `axis`.
    /// out : ndarray, shape (broadcast batch shape) + (3, 3), optional
    ///     Where to write the result (same dtype as the computation).
    ///
    /// Returns
    /// -------
    /// ndarray, shape (broadcast batch shape) + (3, 3)
    ///     float32 if both inputs are float32 (or `angle` is a Python scalar and `axis` is
    ///     float32), else float64.
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np
    /// >>> from expcoords import so3
    /// >>> R = so3.from_axis_angle([0.0, 0.0, 2.0], [0.0, np.pi])
    /// >>> R.shape
    /// (2, 3, 3)
    /// >>> np.round(R[1], 12) + 0.0
    /// array([[-1.,  0.,  0.],
    ///        [ 0., -1.,  0.],
    ///        [ 0.,  0.,  1.]])
    fn from_axis_angle(axis: Vec3<T>, angle: T) -> Result<Mat3<T>>, out {
        so3::from_axis_angle(axis, *angle)?
    }
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    add_functions!(m, axis_angle, from_axis_angle);
    Ok(())
}
