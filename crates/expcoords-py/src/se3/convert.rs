//! Bindings of `expcoords::se3`'s `convert.rs`: rotation + translation, the 7-vector pose of
//! ROS/TUM, and unit dual quaternions (scipy's `RigidTransform` spelling).

use expcoords::se3::{self, DualQuat, Mat4, Pose7};
use expcoords::so3::{Mat3, Vec3};
use pyo3::prelude::*;

use crate::check::Mode;
use crate::options::Order;

binding! {
    /// Rigid motions ``[[R, p], [0, 1]]`` of rotations and translations, broadcasting.
    ///
    /// scipy's ``RigidTransform.from_components``. Exact assembly; the bottom row is exactly
    /// (0, 0, 0, 1). `R` is not validated (use `so3.is_rotation`); NaN/Inf in either input
    /// gives NaN in the top three rows.
    ///
    /// Parameters
    /// ----------
    /// R : array_like, shape (..., 3, 3)
    /// p : array_like, shape (..., 3)
    ///     Translations; batch shapes broadcast with `R`.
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
    /// >>> se3.from_rotation_translation(np.eye(3), [1.0, 2.0, 3.0])
    /// array([[1., 0., 0., 1.],
    ///        [0., 1., 0., 2.],
    ///        [0., 0., 1., 3.],
    ///        [0., 0., 0., 1.]])
    fn from_rotation_translation(R: Mat3<T>, p: Vec3<T>) -> Mat4<T>, out {
        se3::from_rotation_translation(R, p)
    }
}

binding! {
    /// The rotation blocks and translations of rigid motions, exactly.
    ///
    /// scipy's ``RigidTransform.as_components``.
    ///
    /// Parameters
    /// ----------
    /// g : array_like, shape (..., 4, 4)
    /// check : {"raise", "project", "none"}, default "raise"
    ///     As for `log` (the rotation block and the bottom row under ``"raise"``); ``"project"``
    ///     returns the nearest rotation of the block (scipy's ``from_matrix`` orthogonalises).
    /// out : tuple of ndarray, optional
    ///     Where to write the results: one array of its dtype and shape, or None (a new
    ///     array), per result, as numpy's ufuncs take ``out=(a, b)``; the tuple is returned.
    ///
    /// Returns
    /// -------
    /// R : ndarray, shape (..., 3, 3)
    /// p : ndarray, shape (..., 3)
    ///
    /// Examples
    /// --------
    /// >>> from expcoords import se3
    /// >>> R, p = se3.to_rotation_translation(se3.exp([1.0, 2.0, 3.0, 0.0, 0.0, 0.0]))
    /// >>> p
    /// array([1., 2., 3.])
    fn to_rotation_translation(
        g: Mat4<T>;
        check: &str = "raise" => Mode
    ) -> Result<(Mat3<T>, Vec3<T>)>, out {
        se3::to_rotation_translation(&se3::validated(g, check.get())?)
    }
}

binding! {
    /// 7-vector poses ``(x, y, z, qx, qy, qz, qw)`` of rigid motions (ROS, TUM trajectories).
    ///
    /// The translation, then the canonical quaternion of the rotation block (Shepperd, qw >= 0;
    /// at qw = 0 the first non-zero of (qx, qy, qz) positive), <= 2 eps per component near and
    /// at θ = π too.
    ///
    /// Parameters
    /// ----------
    /// g : array_like, shape (..., 4, 4)
    /// order : {"xyzw", "wxyz"}, default "xyzw"
    ///     The quaternion's order: scalar last (ROS, TUM) or first.
    /// check : {"raise", "project", "none"}, default "raise"
    ///     As for `log`.
    /// out : ndarray, shape (..., 7), optional
    ///     Where to write the result (same dtype as the computation).
    ///
    /// Returns
    /// -------
    /// ndarray, shape (..., 7)
    ///
    /// Examples
    /// --------
    /// >>> from expcoords import se3
    /// >>> se3.to_pose7(se3.exp([1.0, 2.0, 3.0, 0.0, 0.0, 0.0]))
    /// array([1., 2., 3., 0., 0., 0., 1.])
    fn to_pose7(
        g: Mat4<T>;
        order: &str = "xyzw" => Order,
        check: &str = "raise" => Mode
    ) -> Result<Pose7<T>>, out {
        se3::to_pose7(&se3::validated(g, check.get())?, order.scalar_first())
    }
}

binding! {
    /// Rigid motions of 7-vector poses ``(x, y, z, qx, qy, qz, qw)``, the inverse of `to_pose7`.
    ///
    /// The quaternion is normalised first (any non-zero norm, ±q alike, as `so3.from_quat`); a
    /// zero quaternion raises ``ValueError`` naming the index; NaN/Inf gives NaN in the top
    /// three rows.
    ///
    /// Parameters
    /// ----------
    /// pose : array_like, shape (..., 7)
    /// order : {"xyzw", "wxyz"}, default "xyzw"
    /// out : ndarray, shape (..., 4, 4), optional
    ///     Where to write the result (same dtype as the computation).
    ///
    /// Returns
    /// -------
    /// ndarray, shape (..., 4, 4)
    ///
    /// Examples
    /// --------
    /// >>> from expcoords import se3
    /// >>> se3.from_pose7([1.0, 2.0, 3.0, 0.0, 0.0, 2.0, 0.0])  # half turn about z
    /// array([[-1.,  0.,  0.,  1.],
    ///        [ 0., -1.,  0.,  2.],
    ///        [ 0.,  0.,  1.,  3.],
    ///        [ 0.,  0.,  0.,  1.]])
    fn from_pose7(pose: Pose7<T>; order: &str = "xyzw" => Order) -> Result<Mat4<T>>, out {
        se3::from_pose7(pose, order.scalar_first())?
    }
}

binding! {
    /// Unit dual quaternions of rigid motions (scipy's ``RigidTransform.as_dual_quat``).
    ///
    /// Real part q = the canonical quaternion of R (Shepperd, w >= 0), dual part
    /// ``d = (0, p/2) ⊗ q`` (Clifford), each (x, y, z, w) unless `scalar_first`. No
    /// cancellation anywhere: <= 2 eps per component against a 50-digit oracle, at and near
    /// θ = π too. scipy returns either sign of q; here w >= 0.
    ///
    /// Parameters
    /// ----------
    /// g : array_like, shape (..., 4, 4)
    /// scalar_first : bool, default False
    /// check : {"raise", "project", "none"}, default "raise"
    ///     As for `log`.
    /// out : ndarray, shape (..., 8), optional
    ///     Where to write the result (same dtype as the computation).
    ///
    /// Returns
    /// -------
    /// ndarray, shape (..., 8)
    ///     (real, dual).
    ///
    /// Examples
    /// --------
    /// >>> from expcoords import se3
    /// >>> se3.to_dual_quat(se3.exp([2.0, 0.0, 0.0, 0.0, 0.0, 0.0]))
    /// array([0., 0., 0., 1., 1., 0., 0., 0.])
    fn to_dual_quat(
        g: Mat4<T>;
        scalar_first: bool = false,
        check: &str = "raise" => Mode
    ) -> Result<DualQuat<T>>, out {
        se3::to_dual_quat(&se3::validated(g, check.get())?, scalar_first)
    }
}

binding! {
    /// Rigid motions of dual quaternions (scipy's ``RigidTransform.from_dual_quat``).
    ///
    /// Made a unit dual quaternion first, as scipy does: ``q <- q/|q|``, ``d <- d/|q|``, then
    /// ``d <- d - (q·d) q`` (so d ⊥ q); then ``R = R(q)`` (Solà et al. 2018, eq. 115) and
    /// ``p = 2 vec(d ⊗ q*)``. A zero real part raises ``ValueError`` — deliberately unlike scipy,
    /// which silently returns a pure translation there. NaN/Inf gives NaN in the top three rows.
    ///
    /// Parameters
    /// ----------
    /// dq : array_like, shape (..., 8)
    ///     (real, dual), each (x, y, z, w) unless `scalar_first`.
    /// scalar_first : bool, default False
    /// out : ndarray, shape (..., 4, 4), optional
    ///     Where to write the result (same dtype as the computation).
    ///
    /// Returns
    /// -------
    /// ndarray, shape (..., 4, 4)
    ///
    /// Examples
    /// --------
    /// >>> from expcoords import se3
    /// >>> se3.from_dual_quat([0.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0])
    /// array([[1., 0., 0., 2.],
    ///        [0., 1., 0., 0.],
    ///        [0., 0., 1., 0.],
    ///        [0., 0., 0., 1.]])
    fn from_dual_quat(dq: DualQuat<T>; scalar_first: bool = false) -> Result<Mat4<T>>, out {
        se3::from_dual_quat(dq, scalar_first)?
    }
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    add_functions!(
        m,
        from_rotation_translation,
        to_rotation_translation,
        to_pose7,
        from_pose7,
        to_dual_quat,
        from_dual_quat
    );
    Ok(())
}
