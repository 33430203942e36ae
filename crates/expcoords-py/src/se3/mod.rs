//! `expcoords._core.se3`: the compiled entry points of `expcoords.se3`, one file per file of
//! the core's `se3` module (this one binds `se3/mod.rs`: hat, vee, exp, log, the twist orders,
//! composition, inverse, action, adjoint, approximate equality).

use expcoords::Real;
use expcoords::se3::{self, Mat4, Mat6, Twist};
use expcoords::so3::Vec3;
use pyo3::prelude::*;

use crate::check::Mode;
use crate::map::At;
use crate::options::{Atol, AtolTranslation};

mod convert;
mod group_ops;
mod jacobian;
mod screw;
mod validate;

binding! {
    /// The 4x4 matrix of twists, ``[[hat(omega), v], [0, 0]]`` (MLS §2.3), exact.
    ///
    /// Twists are ``xi = (v, omega)``: translation part first, the order of Murray, Li &
    /// Sastry (scipy, GTSAM and Modern Robotics put omega first: see `to_omega_first`).
    ///
    /// Parameters
    /// ----------
    /// xi : array_like, shape (..., 6)
    ///     Twists (v, omega). float32 stays float32; ints and bools become float64.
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
    /// >>> se3.hat([1.0, 2.0, 3.0, 0.0, 0.0, 1.0])
    /// array([[ 0., -1.,  0.,  1.],
    ///        [ 1.,  0., -0.,  2.],
    ///        [-0.,  0.,  0.,  3.],
    ///        [ 0.,  0.,  0.,  0.]])
    fn hat(xi: Twist<T>) -> Mat4<T>, out {
        se3::hat(xi)
    }
}

binding! {
    /// The twist of 4x4 matrices, the inverse of `hat`.
    ///
    /// ``v`` is the last column, ``omega`` the vector of the skew part of the 3x3 block, so
    /// ``vee(hat(xi)) == xi`` bitwise; the bottom row is ignored. No check.
    ///
    /// Parameters
    /// ----------
    /// X : array_like, shape (..., 4, 4)
    /// out : ndarray, shape (..., 6), optional
    ///     Where to write the result (same dtype as the computation).
    ///
    /// Returns
    /// -------
    /// ndarray, shape (..., 6)
    ///     Twists (v, omega).
    ///
    /// Examples
    /// --------
    /// >>> from expcoords import se3
    /// >>> se3.vee(se3.hat([1.0, 2.0, 3.0, 4.0, 5.0, 6.0]))
    /// array([1., 2., 3., 4., 5., 6.])
    fn vee(X: Mat4<T>) -> Twist<T>, out {
        se3::vee(X)
    }
}

binding! {
    /// Rigid motions ``exp(hat(xi))`` of twists (MLS eq. 2.36), as 4x4 homogeneous matrices.
    ///
    /// ``exp(xi) = [[R, p], [0, 1]]`` with ``R = so3.exp(omega)`` and ``p = J_l(omega) v``, the SO(3)
    /// left Jacobian applied to v; this equals MLS's ``(I - R)(omega x v) + omega omega^T v theta``
    /// for a unit axis and needs no branch for a pure translation (omega = 0 gives p = v
    /// exactly). The bottom row is exactly (0, 0, 0, 1). NaN or Inf in an element gives NaN in its
    /// top three rows.
    ///
    /// Accuracy (vs a 50-digit oracle): R as `so3.exp` (<= 4 eps for |omega| <= 10); p within
    /// 2 eps of ``sum_j max(1, |J_ij|) |v_j|`` (float32: 4 eps32).
    ///
    /// Parameters
    /// ----------
    /// xi : array_like, shape (..., 6)
    ///     Twists (v, omega), translation part first.
    /// out : ndarray, shape (..., 4, 4), optional
    ///
    /// Returns
    /// -------
    /// ndarray, shape (..., 4, 4)
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np
    /// >>> from expcoords import se3
    /// >>> g = se3.exp([0.0, 0.0, 1.0, 0.0, 0.0, np.pi / 2])  # a screw along z, pitch 2/pi
    /// >>> np.round(g, 12) + 0.0
    /// array([[ 0., -1.,  0.,  0.],
    ///        [ 1.,  0.,  0.,  0.],
    ///        [ 0.,  0.,  1.,  1.],
    ///        [ 0.,  0.,  0.,  1.]])
    fn exp(xi: Twist<T>) -> Mat4<T>, out {
        se3::exp(xi)
    } kernel |xi, o| se3::batch::exp(xi, o)
}

binding! {
    /// Principal exponential coordinates (twists) of rigid motions (MLS §2.3).
    ///
    /// ``omega = so3.log(R)`` with |omega| in [0, pi] (exact near 0 and at pi, no acos), then
    /// ``v = J_l^-1(omega) p`` with the thresholded series of the SO(3) Jacobians: exact for a
    /// tiny rotation with a large translation and at a half turn. At exactly pi the sign rule of
    /// `so3.log` picks omega. ``log(exp(xi)) == xi`` for |omega| < pi up to rounding.
    ///
    /// Parameters
    /// ----------
    /// g : array_like, shape (..., 4, 4)
    ///     Homogeneous matrices ``[[R, p], [0, 1]]``.
    /// check : {"raise", "project", "none"}, default "raise"
    ///     ``"raise"``: ``ValueError`` naming the first bad index when R is not a rotation
    ///     (det <= 0 or max|R^T R - I| > 1e-5 float64 / 1e-4 float32) or the bottom row is farther
    ///     than that from (0, 0, 0, 1); NaN/Inf never raise, they give NaN. ``"project"``: R is
    ///     replaced by ``so3.nearest_rotation(R)``, the bottom row ignored. ``"none"``: no checks.
    /// out : ndarray, shape (..., 6), optional
    ///
    /// Returns
    /// -------
    /// ndarray, shape (..., 6)
    ///     Twists (v, omega).
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np
    /// >>> from expcoords import se3
    /// >>> xi = np.array([1.0, -2.0, 0.5, 1e-9, 2e-9, -3e-9])
    /// >>> bool(np.allclose(se3.log(se3.exp(xi)), xi, rtol=1e-15, atol=0))
    /// True
    fn log(g: Mat4<T>; check: &str = "raise" => Mode) -> Result<Twist<T>>, out {
        se3::log(&se3::validated(g, check.get())?)
    } kernel |g, o| se3::batch::log(g, o, check.get())
}

binding! {
    /// Reorder twists from (v, omega) to (omega, v), the order of scipy, GTSAM and Modern Robotics.
    ///
    /// Parameters
    /// ----------
    /// xi : array_like, shape (..., 6)
    ///     Twists (v, omega) (this library's order, MLS).
    /// out : ndarray, shape (..., 6), optional
    ///     Where to write the result (same dtype as the computation).
    ///
    /// Returns
    /// -------
    /// ndarray, shape (..., 6)
    ///     The same twists as (omega, v). Exact.
    ///
    /// Examples
    /// --------
    /// >>> from expcoords import se3
    /// >>> se3.to_omega_first([1.0, 2.0, 3.0, 4.0, 5.0, 6.0])
    /// array([4., 5., 6., 1., 2., 3.])
    fn to_omega_first(xi: Twist<T>) -> Twist<T>, out {
        se3::to_omega_first(xi)
    }
}

binding! {
    /// Reorder twists from (omega, v) to this library's (v, omega), the inverse of `to_omega_first`.
    ///
    /// Parameters
    /// ----------
    /// xi : array_like, shape (..., 6)
    ///     Twists (omega, v), e.g. from Modern Robotics or GTSAM.
    /// out : ndarray, shape (..., 6), optional
    ///     Where to write the result (same dtype as the computation).
    ///
    /// Returns
    /// -------
    /// ndarray, shape (..., 6)
    ///     The same twists as (v, omega). Exact.
    ///
    /// Examples
    /// --------
    /// >>> from expcoords import se3
    /// >>> se3.from_omega_first([4.0, 5.0, 6.0, 1.0, 2.0, 3.0])
    /// array([1., 2., 3., 4., 5., 6.])
    fn from_omega_first(xi: Twist<T>) -> Twist<T>, out {
        se3::from_omega_first(xi)
    }
}

binding! {
    /// Composition of rigid motions, ``g1 @ g2`` (apply `g2` first), broadcasting.
    ///
    /// Only the top three rows are multiplied; the bottom row of the result is exactly
    /// (0, 0, 0, 1). No validation. NaN or Inf gives NaN in the element's top rows.
    ///
    /// Parameters
    /// ----------
    /// g1, g2 : array_like, shape (..., 4, 4)
    ///     Homogeneous matrices; the batch shapes broadcast (numpy rules).
    /// out : ndarray, shape (broadcast batch shape) + (4, 4), optional
    ///     Where to write the result (same dtype as the computation).
    ///
    /// Returns
    /// -------
    /// ndarray, shape (broadcast batch shape) + (4, 4)
    ///     float32 only when both inputs are float32.
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np
    /// >>> from expcoords import se3
    /// >>> a = se3.exp([1.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    /// >>> se3.compose(a, a)[:3, 3]
    /// array([2., 0., 0.])
    fn compose(g1: Mat4<T>, g2: Mat4<T>) -> Mat4<T>, out {
        se3::compose(g1, g2)
    } kernel |a, b, o| se3::batch::compose(a, b, o)
}

binding! {
    /// Inverse rigid motions, ``[[R^T, -R^T p], [0, 1]]``.
    ///
    /// Parameters
    /// ----------
    /// g : array_like, shape (..., 4, 4)
    ///     Homogeneous matrices (not validated).
    /// out : ndarray, shape (..., 4, 4), optional
    ///     Where to write the result (same dtype as the computation).
    ///
    /// Returns
    /// -------
    /// ndarray, shape (..., 4, 4)
    ///     Bottom row exactly (0, 0, 0, 1).
    ///
    /// Examples
    /// --------
    /// >>> from expcoords import se3
    /// >>> se3.inverse(se3.exp([1.0, 2.0, 3.0, 0.0, 0.0, 0.0]))[:3, 3]
    /// array([-1., -2., -3.])
    fn inverse(g: Mat4<T>) -> Mat4<T>, out {
        se3::inverse(g)
    } kernel |g, o| se3::batch::inverse(g, o)
}

binding! {
    /// Apply rigid motions to points, ``R @ x + p``, broadcasting.
    ///
    /// Parameters
    /// ----------
    /// g : array_like, shape (..., 4, 4)
    ///     Homogeneous matrices (not validated).
    /// points : array_like, shape (..., 3)
    ///     Points; the batch shapes of `g` and `points` broadcast.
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
    /// >>> from expcoords import se3
    /// >>> g = se3.exp([1.0, 2.0, 3.0, 0.0, 0.0, 0.0])
    /// >>> se3.act(g, [[0.0, 0.0, 0.0], [1.0, 1.0, 1.0]])
    /// array([[1., 2., 3.],
    ///        [2., 3., 4.]])
    fn act(g: Mat4<T>, points: Vec3<T>) -> Vec3<T>, out {
        se3::act(g, points)
    } kernel |g, x, o| se3::batch::act(g, x, o)
}

binding! {
    /// The adjoint matrices ``Ad_g = [[R, hat(p) R], [0, R]]`` (MLS §2.4) in the (v, omega) order.
    ///
    /// ``g @ hat(xi) @ inv(g) == hat(Ad_g @ xi)``, hence ``exp(Ad_g xi) = g exp(xi) g^-1``.
    ///
    /// Parameters
    /// ----------
    /// g : array_like, shape (..., 4, 4)
    ///     Homogeneous matrices (not validated). NaN or Inf gives an all-NaN element.
    /// out : ndarray, shape (..., 6, 6), optional
    ///     Where to write the result (same dtype as the computation).
    ///
    /// Returns
    /// -------
    /// ndarray, shape (..., 6, 6)
    ///
    /// Examples
    /// --------
    /// >>> import numpy as np
    /// >>> from expcoords import se3
    /// >>> Ad = se3.adjoint(se3.exp([1.0, 0.0, 0.0, 0.0, 0.0, 0.0]))
    /// >>> Ad[:3, 3:]
    /// array([[ 0.,  0.,  0.],
    ///        [ 0.,  0., -1.],
    ///        [ 0.,  1.,  0.]])
    fn adjoint(g: Mat4<T>) -> Mat6<T>, out {
        se3::adjoint(g)
    } kernel |g, o| se3::batch::adjoint(g, o)
}

binding! {
    /// Whether rigid motions are equal within tolerances: rotation angle and translation distance.
    ///
    /// True where the rotation blocks are within the geodesic angle `atol`
    /// (``so3.distance(R1, R2) <= atol``, as `so3.approx_equal`) **and** the translations
    /// within the Euclidean distance `atol_translation` (``|p1 - p2| <= atol_translation``;
    /// its squares never overflow). Batched and broadcasting. NaN or Inf in an element gives
    /// False there.
    ///
    /// Parameters
    /// ----------
    /// g1, g2 : array_like, shape (..., 4, 4)
    ///     Rigid motions; batch shapes broadcast.
    /// atol : float, optional
    ///     Angle tolerance, >= 0: default 1e-8 rad (float64, scipy's default for rotations) or
    ///     1e-4 rad (float32).
    /// atol_translation : float, optional
    ///     Translation tolerance, >= 0, in the units of p: default the same numbers, absolute
    ///     (suits translations up to about 1e7 in float64, 1e2 in float32; pass your own for
    ///     larger scenes).
    /// degrees : bool, default False
    ///     `atol` is in degrees.
    /// check : {"raise", "project", "none"}, default "raise"
    ///     As for `log`: an element that is not a rigid motion raises ``ValueError``.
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
    /// >>> from expcoords import se3
    /// >>> g = se3.exp([1.0, 2.0, 3.0, 0.1, 0.2, 0.3])
    /// >>> h = g.copy()
    /// >>> h[0, 3] += 1e-6
    /// >>> se3.approx_equal(g, se3.exp(se3.log(g)))
    /// np.True_
    /// >>> se3.approx_equal(g, h), se3.approx_equal(g, h, atol_translation=1e-5)
    /// (np.False_, np.True_)
    fn approx_equal(
        g1: Mat4<T>,
        g2: Mat4<T>;
        atol: Option<f64> = None => Atol,
        atol_translation: Option<f64> = None => AtolTranslation,
        degrees: bool = false,
        check: &str = "raise" => Mode
    ) -> Result<bool>, out {
        let atol = atol.map(|a| T::from_f64(if degrees { a.to_radians() } else { a }));
        let g1 = se3::validated(g1, check.get())?;
        let g2 = se3::validated(g2, check.get()).at("g2")?;
        se3::approx_equal(&g1, &g2, atol, atol_translation.map(T::from_f64))
    }
}

pub fn register(parent: &Bound<'_, PyModule>) -> PyResult<()> {
    let m = PyModule::new(parent.py(), "se3")?;
    add_functions!(
        &m,
        hat,
        vee,
        exp,
        log,
        to_omega_first,
        from_omega_first,
        compose,
        inverse,
        act,
        adjoint,
        approx_equal,
    );
    jacobian::register(&m)?;
    screw::register(&m)?;
    convert::register(&m)?;
    group_ops::register(&m)?;
    validate::register(&m)?;
    parent.add_submodule(&m)
}
