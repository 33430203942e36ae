//! Bindings of `expcoords::so3`'s `quaternion.rs`: unit quaternions of matrices and rotation
//! vectors, in the user's component order.

use expcoords::so3::{self, Mat3, Quat, Vec3};
use pyo3::prelude::*;

use crate::check::Mode;
use crate::options::Order;

binding! {
    /// Unit quaternions of rotation matrices (Shepperd's method, normalised).
    ///
    /// Largest-pivot Shepperd quaternion (no cancellation), normalised with a scaled norm:
    /// <= 2 eps per component. ``canonical=True``: w >= 0, and at w == 0 (a half turn) the first
    /// non-zero of (x, y, z) is positive — the same rule as `log`'s π tie. ``canonical=False``:
    /// the sign making the largest-magnitude component positive.
    ///
    /// Parameters
    /// ----------
    /// R : array_like, shape (..., 3, 3)
    /// order : {"xyzw", "wxyz"}, default "xyzw"
    ///     Component order of the result: scalar last (scipy, Eigen's coeffs) or scalar first
    ///     (jaxlie, pytorch3d).
    /// canonical : bool, default True
    /// check : {"raise", "project", "none"}, default "raise"
    ///     As for `log`.
    /// out : ndarray, shape (..., 4), optional
    ///     Where to write the result (same dtype as the computation).
    ///
    /// Returns
    /// -------
    /// ndarray, shape (..., 4)
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np
    /// >>> from expcoords import so3
    /// >>> so3.to_quat(np.diag([-1.0, 1.0, -1.0]))
    /// array([0., 1., 0., 0.])
    /// >>> so3.to_quat(np.eye(3), order="wxyz")
    /// array([1., 0., 0., 0.])
    fn to_quat(
        R: Mat3<T>;
        order: &str = "xyzw" => Order,
        canonical: bool = true,
        check: &str = "raise" => Mode
    ) -> Result<Quat<T>>, out {
        order.write(so3::to_quat(&so3::validated(R, check.get())?, canonical))
    } kernel |r, o| {
        crate::check::fused(check, [(r, "R")], |c| {
            order.write_all(o, |o| so3::batch::to_quat(r, o, canonical, c))
        })
    }
}

binding! {
    /// Rotation matrices of quaternions, normalised first (q and -q give the same matrix).
    ///
    /// ``R = I + 2w hat(v) + 2 hat(v)^2`` of q/|q| (Solà et al. 2018, eq. 115), |q| by a scaled
    /// norm so any finite non-zero magnitude works; orthogonal to a few eps.
    ///
    /// Parameters
    /// ----------
    /// q : array_like, shape (..., 4)
    ///     Quaternions, any non-zero norm. The zero quaternion raises ``ValueError`` naming the
    ///     index; NaN or Inf gives an all-NaN matrix.
    /// order : {"xyzw", "wxyz"}, default "xyzw"
    ///     Scalar last (scipy, Eigen's coeffs) or scalar first (jaxlie, pytorch3d).
    /// out : ndarray, shape (..., 3, 3), optional
    ///     Where to write the result (same dtype as the computation).
    ///
    /// Returns
    /// -------
    /// ndarray, shape (..., 3, 3)
    ///
    /// Examples
    /// --------
    /// >>> from expcoords import so3
    /// >>> so3.from_quat([0.0, 0.0, 2.0, 0.0])
    /// array([[-1.,  0.,  0.],
    ///        [ 0., -1.,  0.],
    ///        [ 0.,  0.,  1.]])
    fn from_quat(q: Quat<T>; order: &str = "xyzw" => Order) -> Result<Mat3<T>>, out {
        so3::from_quat(&order.read(q))?
    } kernel |q, o| order.read_all(q, |q| so3::batch::from_quat(q, o))
}

binding! {
    /// Unit quaternions ``(cos(θ/2), sin(θ/2) w/θ)`` of rotation vectors, θ = |w|.
    ///
    /// Not canonicalised: for θ > π the scalar part is negative (the continuous lift of t·w).
    /// Series below θ = 1e-4 (float64) / 1e-2 (float32); any finite w.
    ///
    /// Parameters
    /// ----------
    /// w : array_like, shape (..., 3)
    /// order : {"xyzw", "wxyz"}, default "xyzw"
    /// out : ndarray, shape (..., 4), optional
    ///     Where to write the result (same dtype as the computation).
    ///
    /// Returns
    /// -------
    /// ndarray, shape (..., 4)
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np
    /// >>> from expcoords import so3
    /// >>> np.round(so3.quat_from_rotvec([0.0, 0.0, np.pi / 2]), 12)
    /// array([0.        , 0.        , 0.70710678, 0.70710678])
    fn quat_from_rotvec(w: Vec3<T>; order: &str = "xyzw" => Order) -> Quat<T>, out {
        order.write(so3::quat_from_rotvec(w))
    } kernel |w, o| order.write_all(o, |o| so3::batch::quat_from_rotvec(w, o))
}

binding! {
    /// Principal rotation vectors (norm in [0, π]) of quaternions: ``log(from_quat(q))``.
    ///
    /// q is flipped to w >= 0 (at w == 0 `log`'s π-tie rule), then θ = 2 atan2(|v|, w) and
    /// w = θ v/|v| (scale-invariant: no normalisation needed).
    ///
    /// Parameters
    /// ----------
    /// q : array_like, shape (..., 4)
    ///     Quaternions, any non-zero norm; the zero quaternion raises ``ValueError``.
    /// order : {"xyzw", "wxyz"}, default "xyzw"
    /// out : ndarray, shape (..., 3), optional
    ///     Where to write the result (same dtype as the computation).
    ///
    /// Returns
    /// -------
    /// ndarray, shape (..., 3)
    ///
    /// Examples
    /// --------
    /// >>> from expcoords import so3
    /// >>> so3.rotvec_from_quat([0.0, -3.0, 0.0, 0.0])
    /// array([0.        , 3.14159265, 0.        ])
    fn rotvec_from_quat(q: Quat<T>; order: &str = "xyzw" => Order) -> Result<Vec3<T>>, out {
        so3::rotvec_from_quat(&order.read(q))?
    } kernel |q, o| order.read_all(q, |q| so3::batch::rotvec_from_quat(q, o))
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    add_functions!(m, to_quat, from_quat, quat_from_rotvec, rotvec_from_quat);
    Ok(())
}
