from typing import Any, Literal, TypeAlias, overload

import numpy as np
import numpy.typing as npt

from expcoords._trajectory_se3 import _PoseSpline as PoseSpline
from expcoords._trajectory_se3 import _se3_fit_bspline as fit_bspline
from expcoords._trajectory_se3 import _Se3BSpline as BSpline
from expcoords._trajectory_se3 import _Se3FitReport as FitReport
from expcoords._trajectory_se3 import _Se3Slerp as Slerp

_F32: TypeAlias = npt.NDArray[np.float32]
_Floats: TypeAlias = npt.NDArray[np.floating]
_Scalar: TypeAlias = np.floating | npt.NDArray[np.floating]
_Check: TypeAlias = Literal["raise", "project", "none"]

__all__ = [
    "BSpline",
    "FitReport",
    "PoseSpline",
    "Slerp",
    "act",
    "adjoint",
    "approx_equal",
    "compose",
    "coupling",
    "diagnostics",
    "distance",
    "exp",
    "fit_bspline",
    "from_dual_quat",
    "from_omega_first",
    "from_pose7",
    "from_rotation_translation",
    "from_scipy",
    "from_screw",
    "hat",
    "identity",
    "interpolate",
    "inverse",
    "is_transform",
    "left_jacobian",
    "left_jacobian_inv",
    "log",
    "mean",
    "minus",
    "plus",
    "random",
    "right_jacobian",
    "right_jacobian_inv",
    "to_dual_quat",
    "to_omega_first",
    "to_pose7",
    "to_rotation_translation",
    "to_scipy",
    "to_screw",
    "vee",
]

@overload
def hat(xi: _F32, out: _F32 | None = None) -> _F32:
    """The 4x4 matrix of twists, ``[[hat(omega), v], [0, 0]]`` (MLS §2.3), exact.

    Twists are ``xi = (v, omega)``: translation part first, the order of Murray, Li &
    Sastry (scipy, GTSAM and Modern Robotics put omega first: see `to_omega_first`).

    Parameters
    ----------
    xi : array_like, shape (..., 6)
        Twists (v, omega). float32 stays float32; ints and bools become float64.
    out : ndarray, shape (..., 4, 4), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (..., 4, 4)

    Examples
    --------
    >>> from expcoords import se3
    >>> se3.hat([1.0, 2.0, 3.0, 0.0, 0.0, 1.0])
    array([[ 0., -1.,  0.,  1.],
           [ 1.,  0., -0.,  2.],
           [-0.,  0.,  0.,  3.],
           [ 0.,  0.,  0.,  0.]])
    """

@overload
def hat(xi: npt.ArrayLike, out: _Floats | None = None) -> _Floats: ...
@overload
def vee(X: _F32, out: _F32 | None = None) -> _F32:
    """The twist of 4x4 matrices, the inverse of `hat`.

    ``v`` is the last column, ``omega`` the vector of the skew part of the 3x3 block, so
    ``vee(hat(xi)) == xi`` bitwise; the bottom row is ignored. No check.

    Parameters
    ----------
    X : array_like, shape (..., 4, 4)
    out : ndarray, shape (..., 6), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (..., 6)
        Twists (v, omega).

    Examples
    --------
    >>> from expcoords import se3
    >>> se3.vee(se3.hat([1.0, 2.0, 3.0, 4.0, 5.0, 6.0]))
    array([1., 2., 3., 4., 5., 6.])
    """

@overload
def vee(X: npt.ArrayLike, out: _Floats | None = None) -> _Floats: ...
@overload
def exp(xi: _F32, out: _F32 | None = None) -> _F32:
    """Rigid motions ``exp(hat(xi))`` of twists (MLS eq. 2.36), as 4x4 homogeneous matrices.

    ``exp(xi) = [[R, p], [0, 1]]`` with ``R = so3.exp(omega)`` and ``p = J_l(omega) v``, the SO(3)
    left Jacobian applied to v; this equals MLS's ``(I - R)(omega x v) + omega omega^T v theta``
    for a unit axis and needs no branch for a pure translation (omega = 0 gives p = v
    exactly). The bottom row is exactly (0, 0, 0, 1). NaN or Inf in an element gives NaN in its
    top three rows.

    Accuracy (vs a 50-digit oracle): R as `so3.exp` (<= 4 eps for |omega| <= 10); p within
    2 eps of ``sum_j max(1, |J_ij|) |v_j|`` (float32: 4 eps32).

    Parameters
    ----------
    xi : array_like, shape (..., 6)
        Twists (v, omega), translation part first.
    out : ndarray, shape (..., 4, 4), optional

    Returns
    -------
    ndarray, shape (..., 4, 4)

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import se3
    >>> g = se3.exp([0.0, 0.0, 1.0, 0.0, 0.0, np.pi / 2])  # a screw along z, pitch 2/pi
    >>> np.round(g, 12) + 0.0
    array([[ 0., -1.,  0.,  0.],
           [ 1.,  0.,  0.,  0.],
           [ 0.,  0.,  1.,  1.],
           [ 0.,  0.,  0.,  1.]])
    """

@overload
def exp(xi: npt.ArrayLike, out: _Floats | None = None) -> _Floats: ...
@overload
def log(g: _F32, check: _Check = "raise", out: _F32 | None = None) -> _F32:
    """Principal exponential coordinates (twists) of rigid motions (MLS §2.3).

    ``omega = so3.log(R)`` with |omega| in [0, pi] (exact near 0 and at pi, no acos), then
    ``v = J_l^-1(omega) p`` with the thresholded series of the SO(3) Jacobians: exact for a
    tiny rotation with a large translation and at a half turn. At exactly pi the sign rule of
    `so3.log` picks omega. ``log(exp(xi)) == xi`` for |omega| < pi up to rounding.

    Parameters
    ----------
    g : array_like, shape (..., 4, 4)
        Homogeneous matrices ``[[R, p], [0, 1]]``.
    check : {"raise", "project", "none"}, default "raise"
        ``"raise"``: ``ValueError`` naming the first bad index when R is not a rotation
        (det <= 0 or max|R^T R - I| > 1e-5 float64 / 1e-4 float32) or the bottom row is farther
        than that from (0, 0, 0, 1); NaN/Inf never raise, they give NaN. ``"project"``: R is
        replaced by ``so3.nearest_rotation(R)``, the bottom row ignored. ``"none"``: no checks.
    out : ndarray, shape (..., 6), optional

    Returns
    -------
    ndarray, shape (..., 6)
        Twists (v, omega).

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import se3
    >>> xi = np.array([1.0, -2.0, 0.5, 1e-9, 2e-9, -3e-9])
    >>> bool(np.allclose(se3.log(se3.exp(xi)), xi, rtol=1e-15, atol=0))
    True
    """

@overload
def log(g: npt.ArrayLike, check: _Check = "raise", out: _Floats | None = None) -> _Floats: ...
def to_omega_first(xi: npt.ArrayLike, out: _Floats | None = None) -> _Floats:
    """Reorder twists from (v, omega) to (omega, v), the order of scipy, GTSAM and Modern Robotics.

    Parameters
    ----------
    xi : array_like, shape (..., 6)
        Twists (v, omega) (this library's order, MLS).
    out : ndarray, shape (..., 6), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (..., 6)
        The same twists as (omega, v). Exact.

    Examples
    --------
    >>> from expcoords import se3
    >>> se3.to_omega_first([1.0, 2.0, 3.0, 4.0, 5.0, 6.0])
    array([4., 5., 6., 1., 2., 3.])
    """

def from_omega_first(xi: npt.ArrayLike, out: _Floats | None = None) -> _Floats:
    """Reorder twists from (omega, v) to this library's (v, omega), the inverse of `to_omega_first`.

    Parameters
    ----------
    xi : array_like, shape (..., 6)
        Twists (omega, v), e.g. from Modern Robotics or GTSAM.
    out : ndarray, shape (..., 6), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (..., 6)
        The same twists as (v, omega). Exact.

    Examples
    --------
    >>> from expcoords import se3
    >>> se3.from_omega_first([4.0, 5.0, 6.0, 1.0, 2.0, 3.0])
    array([1., 2., 3., 4., 5., 6.])
    """

def compose(g1: npt.ArrayLike, g2: npt.ArrayLike, out: _Floats | None = None) -> _Floats:
    """Composition of rigid motions, ``g1 @ g2`` (apply `g2` first), broadcasting.

    Only the top three rows are multiplied; the bottom row of the result is exactly
    (0, 0, 0, 1). No validation. NaN or Inf gives NaN in the element's top rows.

    Parameters
    ----------
    g1, g2 : array_like, shape (..., 4, 4)
        Homogeneous matrices; the batch shapes broadcast (numpy rules).
    out : ndarray, shape (broadcast batch shape) + (4, 4), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (broadcast batch shape) + (4, 4)
        float32 only when both inputs are float32.

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import se3
    >>> a = se3.exp([1.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    >>> se3.compose(a, a)[:3, 3]
    array([2., 0., 0.])
    """

def inverse(g: npt.ArrayLike, out: _Floats | None = None) -> _Floats:
    """Inverse rigid motions, ``[[R^T, -R^T p], [0, 1]]``.

    Parameters
    ----------
    g : array_like, shape (..., 4, 4)
        Homogeneous matrices (not validated).
    out : ndarray, shape (..., 4, 4), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (..., 4, 4)
        Bottom row exactly (0, 0, 0, 1).

    Examples
    --------
    >>> from expcoords import se3
    >>> se3.inverse(se3.exp([1.0, 2.0, 3.0, 0.0, 0.0, 0.0]))[:3, 3]
    array([-1., -2., -3.])
    """

def act(g: npt.ArrayLike, points: npt.ArrayLike, out: _Floats | None = None) -> _Floats:
    """Apply rigid motions to points, ``R @ x + p``, broadcasting.

    Parameters
    ----------
    g : array_like, shape (..., 4, 4)
        Homogeneous matrices (not validated).
    points : array_like, shape (..., 3)
        Points; the batch shapes of `g` and `points` broadcast.
    out : ndarray, shape (broadcast batch shape) + (3,), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (broadcast batch shape) + (3,)

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import se3
    >>> g = se3.exp([1.0, 2.0, 3.0, 0.0, 0.0, 0.0])
    >>> se3.act(g, [[0.0, 0.0, 0.0], [1.0, 1.0, 1.0]])
    array([[1., 2., 3.],
           [2., 3., 4.]])
    """

def adjoint(g: npt.ArrayLike, out: _Floats | None = None) -> _Floats:
    """The adjoint matrices ``Ad_g = [[R, hat(p) R], [0, R]]`` (MLS §2.4) in the (v, omega) order.

    ``g @ hat(xi) @ inv(g) == hat(Ad_g @ xi)``, hence ``exp(Ad_g xi) = g exp(xi) g^-1``.

    Parameters
    ----------
    g : array_like, shape (..., 4, 4)
        Homogeneous matrices (not validated). NaN or Inf gives an all-NaN element.
    out : ndarray, shape (..., 6, 6), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (..., 6, 6)

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import se3
    >>> Ad = se3.adjoint(se3.exp([1.0, 0.0, 0.0, 0.0, 0.0, 0.0]))
    >>> Ad[:3, 3:]
    array([[ 0.,  0.,  0.],
           [ 0.,  0., -1.],
           [ 0.,  1.,  0.]])
    """

def left_jacobian(xi: npt.ArrayLike, out: _Floats | None = None) -> _Floats:
    """The left Jacobian of SE(3), ``[[J_l(omega), Q(v, omega)], [0, J_l(omega)]]`` (v, omega order).

    ``exp(xi + d) ~ exp(J_l(xi) d) exp(xi)`` to first order. The diagonal blocks are
    `so3.left_jacobian`; the coupling block Q (Barfoot eq. 7.86, Solà et al. eq. 180) has
    coefficients evaluated by Taylor series below |omega| = 1 (c1) and 2.5 (c2, c3) and closed
    forms above, so it is accurate at every angle (Sophus' Q is 1.3e-4 off at 1e-6).

    Parameters
    ----------
    xi : array_like, shape (..., 6)
        Twists (v, omega).
    out : ndarray, shape (..., 6, 6), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (..., 6, 6)

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import se3
    >>> J = se3.left_jacobian([1.0, 2.0, 3.0, 0.0, 0.0, 0.0])
    >>> J[:3, 3:]  # Q(v, 0) = hat(v) / 2
    array([[ 0. , -1.5,  1. ],
           [ 1.5,  0. , -0.5],
           [-1. ,  0.5,  0. ]])
    """

def right_jacobian(xi: npt.ArrayLike, out: _Floats | None = None) -> _Floats:
    """The right Jacobian of SE(3), ``J_r(xi) = J_l(-xi)``.

    ``exp(xi + d) ~ exp(xi) exp(J_r(xi) d)`` to first order.

    Parameters
    ----------
    xi : array_like, shape (..., 6)
        Twists (v, omega).
    out : ndarray, shape (..., 6, 6), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (..., 6, 6)

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import se3
    >>> xi = np.array([0.1, 0.2, 0.3, -0.4, 0.5, 0.6])
    >>> bool(np.all(se3.right_jacobian(xi) == se3.left_jacobian(-xi)))
    True
    """

def left_jacobian_inv(xi: npt.ArrayLike, out: _Floats | None = None) -> _Floats:
    """The inverse left Jacobian of SE(3), ``[[Jl^-1, -Jl^-1 Q Jl^-1], [0, Jl^-1]]``.

    ``log(exp(d) g) ~ log(g) + J_l^-1(log g) d``. Genuine poles at |omega| = 2 pi k (k >= 1):
    huge but finite entries there, as for `so3.left_jacobian_inv`.

    Parameters
    ----------
    xi : array_like, shape (..., 6)
        Twists (v, omega).
    out : ndarray, shape (..., 6, 6), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (..., 6, 6)

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import se3
    >>> xi = np.array([0.3, -1.0, 0.2, 0.5, 0.1, -0.7])
    >>> bool(np.allclose(se3.left_jacobian_inv(xi) @ se3.left_jacobian(xi), np.eye(6)))
    True
    """

def right_jacobian_inv(xi: npt.ArrayLike, out: _Floats | None = None) -> _Floats:
    """The inverse right Jacobian of SE(3), ``J_r^-1(xi) = J_l^-1(-xi)``.

    ``log(g exp(d)) ~ log(g) + J_r^-1(log g) d``.

    Parameters
    ----------
    xi : array_like, shape (..., 6)
        Twists (v, omega).
    out : ndarray, shape (..., 6, 6), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (..., 6, 6)

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import se3
    >>> xi = np.array([0.3, -1.0, 0.2, 0.5, 0.1, -0.7])
    >>> bool(np.allclose(se3.right_jacobian_inv(xi) @ se3.right_jacobian(xi), np.eye(6)))
    True
    """

def approx_equal(
    g1: npt.ArrayLike,
    g2: npt.ArrayLike,
    atol: float | None = None,
    atol_translation: float | None = None,
    degrees: bool = False,
    check: _Check = "raise",
    out: npt.NDArray[np.bool_] | None = None,
) -> np.bool_ | npt.NDArray[np.bool_]:
    """Whether rigid motions are equal within tolerances: rotation angle and translation distance.

    True where the rotation blocks are within the geodesic angle `atol`
    (``so3.distance(R1, R2) <= atol``, as `so3.approx_equal`) **and** the translations
    within the Euclidean distance `atol_translation` (``|p1 - p2| <= atol_translation``;
    its squares never overflow). Batched and broadcasting. NaN or Inf in an element gives
    False there.

    Parameters
    ----------
    g1, g2 : array_like, shape (..., 4, 4)
        Rigid motions; batch shapes broadcast.
    atol : float, optional
        Angle tolerance, >= 0: default 1e-8 rad (float64, scipy's default for rotations) or
        1e-4 rad (float32).
    atol_translation : float, optional
        Translation tolerance, >= 0, in the units of p: default the same numbers, absolute
        (suits translations up to about 1e7 in float64, 1e2 in float32; pass your own for
        larger scenes).
    degrees : bool, default False
        `atol` is in degrees.
    check : {"raise", "project", "none"}, default "raise"
        As for `log`: an element that is not a rigid motion raises ``ValueError``.
    out : ndarray of bool, shape (broadcast batch shape), optional
        Where to write the result.

    Returns
    -------
    ndarray of bool, shape (broadcast batch shape)
        A numpy bool for a single pair.

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import se3
    >>> g = se3.exp([1.0, 2.0, 3.0, 0.1, 0.2, 0.3])
    >>> h = g.copy()
    >>> h[0, 3] += 1e-6
    >>> se3.approx_equal(g, se3.exp(se3.log(g)))
    np.True_
    >>> se3.approx_equal(g, h), se3.approx_equal(g, h, atol_translation=1e-5)
    (np.False_, np.True_)
    """

def coupling(xi: npt.ArrayLike, out: _Floats | None = None) -> _Floats:
    """The coupling block Q(v, omega) of the SE(3) left Jacobian, its top-right 3×3 block.

    ``Q = hat(v)/2 + c1 (W V + V W + W V W) + c2 (W² V + V W² − 3 W V W)
    + c3 (W V W² + W² V W)``, V = hat(v), W = hat(omega), θ = |omega|, c1 = (θ − sin θ)/θ³,
    c2 = (θ²/2 + cos θ − 1)/θ⁴, c3 = (2θ − 3 sin θ + θ cos θ)/(2θ⁵) (Barfoot eq. 7.86;
    Solà et al. eq. 180). The coefficients cancel catastrophically as written (Sophus' Q is
    1.3e-4 off at θ = 1e-6): they are evaluated by Taylor series below θ = 1 (c1) and 2.5
    (c2, c3), switch points chosen from the measured errors of both sides, and above by the
    closed forms on the unit axis with scaled coefficients (nothing overflows for huge omega).
    Q is linear in v; ``Q(v, 0) = hat(v)/2`` exactly. Any finite twist gives no NaN; entries
    are at most about 3|v|. It is the block ``se3.left_jacobian(xi)[..., :3, 3:]``, bitwise.

    Parameters
    ----------
    xi : array_like, shape (..., 6)
        Twists (v, omega).
    out : ndarray, shape (..., 3, 3), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (..., 3, 3)

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import se3
    >>> se3.coupling([1.0, 2.0, 3.0, 0.0, 0.0, 0.0])  # hat(v) / 2
    array([[ 0. , -1.5,  1. ],
           [ 1.5,  0. , -0.5],
           [-1. ,  0.5,  0. ]])
    >>> xi = np.array([0.3, -0.2, 0.5, 0.4, 1.1, -0.7])
    >>> bool(np.all(se3.coupling(xi) == se3.left_jacobian(xi)[:3, 3:]))
    True
    """

def to_screw(
    xi: npt.ArrayLike, out: tuple[_Floats, _Floats, _Floats, _Floats] | None = None
) -> tuple[_Floats, _Floats, _Scalar, _Scalar]:
    """The screw of each twist (Chasles' theorem, MLS §2.3.2): axis point, direction, pitch, magnitude.

    For omega != 0: magnitude M = |omega|, direction u = omega/|omega|, pitch
    h = u.v/|omega|, point q = (u x v)/|omega| (the point of the axis nearest the origin).
    A pure translation (omega = 0) has h = inf, M = |v|, u = v/|v|, q = 0; the zero twist
    gives u = (1, 0, 0), M = 0, h = inf, q = 0. ``to_screw(se3.log(g))`` is the screw motion
    of g. NaN or Inf gives NaN.

    Parameters
    ----------
    xi : array_like, shape (..., 6)
        Twists (v, omega).
    out : tuple of ndarray, optional
        Where to write the results: one array of its dtype and shape, or None (a new
        array), per result, as numpy's ufuncs take ``out=(a, b)``; the tuple is returned.

    Returns
    -------
    point : ndarray, shape (..., 3)
    axis : ndarray, shape (..., 3)
    pitch : ndarray, shape (...)
    magnitude : ndarray, shape (...)
        numpy scalars for a single twist.

    Examples
    --------
    >>> from expcoords import se3
    >>> q, u, h, M = se3.to_screw([0.0, -1.0, 0.0, 0.0, 0.0, 1.0])  # revolute about z through (1,0,0)
    >>> q + 0.0, u, float(h), float(M)
    (array([1., 0., 0.]), array([0., 0., 1.]), 0.0, 1.0)
    """

def from_screw(
    point: npt.ArrayLike,
    axis: npt.ArrayLike,
    pitch: npt.ArrayLike,
    magnitude: npt.ArrayLike,
    out: _Floats | None = None,
) -> _Floats:
    """Twists of screws (MLS §2.3.2), the inverse of `to_screw`, broadcasting.

    ``xi = M (q x u + h u, u)`` for finite pitch h and ``xi = (M u, 0)`` for infinite pitch (a
    pure translation by M along u). `axis` is normalised here; a zero axis is a ``ValueError``
    naming the index.

    Parameters
    ----------
    point : array_like, shape (..., 3)
        A point q on the axis.
    axis : array_like, shape (..., 3)
        Axis directions (normalised here).
    pitch : array_like, shape (...)
        Pitches h (translation per radian); ``inf`` for pure translations.
    magnitude : array_like, shape (...)
        Rotation angles M (or translation lengths for infinite pitch).
    out : ndarray, shape (broadcast batch shape) + (6,), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (broadcast batch shape) + (6,)
        Twists (v, omega).

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import se3
    >>> se3.from_screw([1.0, 0.0, 0.0], [0.0, 0.0, 1.0], 0.0, np.pi / 2)
    array([ 0.        , -1.57079633,  0.        ,  0.        ,  0.        ,
            1.57079633])
    >>> se3.from_screw([0.0, 0.0, 0.0], [0.0, 0.0, 1.0], np.inf, 2.0)
    array([0., 0., 2., 0., 0., 0.])
    """

def interpolate(
    g1: npt.ArrayLike,
    g2: npt.ArrayLike,
    t: npt.ArrayLike,
    check: Literal["raise", "none"] = "raise",
    out: _Floats | None = None,
) -> _Floats:
    """Geodesic interpolation of rigid motions, ``g1 @ exp(t * log(inv(g1) @ g2))``, broadcasting.

    The constant-twist screw motion from `g1` (t = 0, exactly) to `g2` (t = 1); other t
    extrapolate. The relative motion's log is principal (rotation angle <= pi).

    Parameters
    ----------
    g1, g2 : array_like, shape (..., 4, 4)
        Homogeneous matrices.
    t : array_like, shape (...)
        Interpolation parameters; batch shapes of all three broadcast.
    check : {"raise", "none"}, default "raise"
        ``"raise"``: ``ValueError`` naming the argument and index if `g1` or `g2` is not a
        rigid motion (as for `log`).
    out : ndarray, shape (broadcast batch shape) + (4, 4), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (broadcast batch shape) + (4, 4)

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import se3
    >>> g = se3.interpolate(np.eye(4), se3.exp([2.0, 0.0, 0.0, 0.0, 0.0, 1.0]), 0.5)
    >>> bool(np.allclose(g, se3.exp([1.0, 0.0, 0.0, 0.0, 0.0, 0.5]), atol=1e-15))
    True
    """

def from_rotation_translation(
    R: npt.ArrayLike, p: npt.ArrayLike, out: _Floats | None = None
) -> _Floats:
    """Rigid motions ``[[R, p], [0, 1]]`` of rotations and translations, broadcasting.

    scipy's ``RigidTransform.from_components``. Exact assembly; the bottom row is exactly
    (0, 0, 0, 1). `R` is not validated (use `so3.is_rotation`); NaN/Inf in either input
    gives NaN in the top three rows.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
    p : array_like, shape (..., 3)
        Translations; batch shapes broadcast with `R`.
    out : ndarray, shape (broadcast batch shape) + (4, 4), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (broadcast batch shape) + (4, 4)

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import se3
    >>> se3.from_rotation_translation(np.eye(3), [1.0, 2.0, 3.0])
    array([[1., 0., 0., 1.],
           [0., 1., 0., 2.],
           [0., 0., 1., 3.],
           [0., 0., 0., 1.]])
    """

def to_rotation_translation(
    g: npt.ArrayLike, check: _Check = "raise", out: tuple[_Floats, _Floats] | None = None
) -> tuple[_Floats, _Floats]:
    """The rotation blocks and translations of rigid motions, exactly.

    scipy's ``RigidTransform.as_components``.

    Parameters
    ----------
    g : array_like, shape (..., 4, 4)
    check : {"raise", "project", "none"}, default "raise"
        As for `log` (the rotation block and the bottom row under ``"raise"``); ``"project"``
        returns the nearest rotation of the block (scipy's ``from_matrix`` orthogonalises).
    out : tuple of ndarray, optional
        Where to write the results: one array of its dtype and shape, or None (a new
        array), per result, as numpy's ufuncs take ``out=(a, b)``; the tuple is returned.

    Returns
    -------
    R : ndarray, shape (..., 3, 3)
    p : ndarray, shape (..., 3)

    Examples
    --------
    >>> from expcoords import se3
    >>> R, p = se3.to_rotation_translation(se3.exp([1.0, 2.0, 3.0, 0.0, 0.0, 0.0]))
    >>> p
    array([1., 2., 3.])
    """

def to_pose7(
    g: npt.ArrayLike,
    order: Literal["xyzw", "wxyz"] = "xyzw",
    check: _Check = "raise",
    out: _Floats | None = None,
) -> _Floats:
    """7-vector poses ``(x, y, z, qx, qy, qz, qw)`` of rigid motions (ROS, TUM trajectories).

    The translation, then the canonical quaternion of the rotation block (Shepperd, qw >= 0;
    at qw = 0 the first non-zero of (qx, qy, qz) positive), <= 2 eps per component near and
    at θ = π too.

    Parameters
    ----------
    g : array_like, shape (..., 4, 4)
    order : {"xyzw", "wxyz"}, default "xyzw"
        The quaternion's order: scalar last (ROS, TUM) or first.
    check : {"raise", "project", "none"}, default "raise"
        As for `log`.
    out : ndarray, shape (..., 7), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (..., 7)

    Examples
    --------
    >>> from expcoords import se3
    >>> se3.to_pose7(se3.exp([1.0, 2.0, 3.0, 0.0, 0.0, 0.0]))
    array([1., 2., 3., 0., 0., 0., 1.])
    """

def from_pose7(
    pose: npt.ArrayLike, order: Literal["xyzw", "wxyz"] = "xyzw", out: _Floats | None = None
) -> _Floats:
    """Rigid motions of 7-vector poses ``(x, y, z, qx, qy, qz, qw)``, the inverse of `to_pose7`.

    The quaternion is normalised first (any non-zero norm, ±q alike, as `so3.from_quat`); a
    zero quaternion raises ``ValueError`` naming the index; NaN/Inf gives NaN in the top
    three rows.

    Parameters
    ----------
    pose : array_like, shape (..., 7)
    order : {"xyzw", "wxyz"}, default "xyzw"
    out : ndarray, shape (..., 4, 4), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (..., 4, 4)

    Examples
    --------
    >>> from expcoords import se3
    >>> se3.from_pose7([1.0, 2.0, 3.0, 0.0, 0.0, 2.0, 0.0])  # half turn about z
    array([[-1.,  0.,  0.,  1.],
           [ 0., -1.,  0.,  2.],
           [ 0.,  0.,  1.,  3.],
           [ 0.,  0.,  0.,  1.]])
    """

def to_dual_quat(
    g: npt.ArrayLike,
    scalar_first: bool = False,
    check: _Check = "raise",
    out: _Floats | None = None,
) -> _Floats:
    """Unit dual quaternions of rigid motions (scipy's ``RigidTransform.as_dual_quat``).

    Real part q = the canonical quaternion of R (Shepperd, w >= 0), dual part
    ``d = (0, p/2) ⊗ q`` (Clifford), each (x, y, z, w) unless `scalar_first`. No
    cancellation anywhere: <= 2 eps per component against a 50-digit oracle, at and near
    θ = π too. scipy returns either sign of q; here w >= 0.

    Parameters
    ----------
    g : array_like, shape (..., 4, 4)
    scalar_first : bool, default False
    check : {"raise", "project", "none"}, default "raise"
        As for `log`.
    out : ndarray, shape (..., 8), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (..., 8)
        (real, dual).

    Examples
    --------
    >>> from expcoords import se3
    >>> se3.to_dual_quat(se3.exp([2.0, 0.0, 0.0, 0.0, 0.0, 0.0]))
    array([0., 0., 0., 1., 1., 0., 0., 0.])
    """

def from_dual_quat(
    dq: npt.ArrayLike, scalar_first: bool = False, out: _Floats | None = None
) -> _Floats:
    """Rigid motions of dual quaternions (scipy's ``RigidTransform.from_dual_quat``).

    Made a unit dual quaternion first, as scipy does: ``q <- q/|q|``, ``d <- d/|q|``, then
    ``d <- d - (q·d) q`` (so d ⊥ q); then ``R = R(q)`` (Solà et al. 2018, eq. 115) and
    ``p = 2 vec(d ⊗ q*)``. A zero real part raises ``ValueError`` — deliberately unlike scipy,
    which silently returns a pure translation there. NaN/Inf gives NaN in the top three rows.

    Parameters
    ----------
    dq : array_like, shape (..., 8)
        (real, dual), each (x, y, z, w) unless `scalar_first`.
    scalar_first : bool, default False
    out : ndarray, shape (..., 4, 4), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (..., 4, 4)

    Examples
    --------
    >>> from expcoords import se3
    >>> se3.from_dual_quat([0.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0])
    array([[1., 0., 0., 2.],
           [0., 1., 0., 0.],
           [0., 0., 1., 0.],
           [0., 0., 0., 1.]])
    """

def identity(
    shape: int | tuple[int, ...] | None = None, dtype: npt.DTypeLike | None = None
) -> _Floats:
    """Identity motions, ``numpy.eye(4)`` of batch shape `shape` (``RigidTransform.identity``).

    Parameters
    ----------
    shape : int or tuple of int, default ()
        Batch shape of the result.
    dtype : float32 or float64, default float64

    Returns
    -------
    ndarray, shape shape + (4, 4)

    Examples
    --------
    >>> from expcoords import se3
    >>> se3.identity(3).shape
    (3, 4, 4)
    """

def plus(
    g: npt.ArrayLike, xi: npt.ArrayLike, check: _Check = "raise", out: _Floats | None = None
) -> _Floats:
    """Right-plus ``g ⊕ xi = g @ exp(xi)`` (Solà et al. 2018, eq. 25), broadcasting.

    Moves from `g` along the twist `xi` = (v, omega) given in the local (body) frame; the
    inverse of `minus`: ``minus(plus(g, xi), g) == xi`` to a few eps for |omega| < π.

    Parameters
    ----------
    g : array_like, shape (..., 4, 4)
    xi : array_like, shape (..., 6)
        Local twists (v, omega), any size; batch shapes broadcast.
    check : {"raise", "project", "none"}, default "raise"
        Validation of `g`, as for `log`.
    out : ndarray, shape (broadcast batch shape) + (4, 4), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (broadcast batch shape) + (4, 4)

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import se3
    >>> g = se3.plus(np.eye(4), [1.0, 0.0, 0.0, 0.0, 0.0, 0.5])
    >>> bool(np.allclose(g, se3.exp([1.0, 0.0, 0.0, 0.0, 0.0, 0.5]), rtol=0, atol=1e-15))
    True
    """

def minus(
    g1: npt.ArrayLike, g2: npt.ArrayLike, check: _Check = "raise", out: _Floats | None = None
) -> _Floats:
    """Right-minus ``g1 ⊖ g2 = log(g2^-1 @ g1)`` (Solà et al. 2018, eq. 26), broadcasting.

    The local twist taking `g2` to `g1`; the relative motion is formed as
    ``(R2^T R1, R2^T (p1 - p2))`` (no inverse matrix), then `log` (exact near π).

    Parameters
    ----------
    g1, g2 : array_like, shape (..., 4, 4)
        Batch shapes broadcast.
    check : {"raise", "project", "none"}, default "raise"
        Validation of both inputs (rotation block and bottom row), as for `log`; the
        ``ValueError`` names the argument and the first bad index.
    out : ndarray, shape (broadcast batch shape) + (6,), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (broadcast batch shape) + (6,)
        Twists (v, omega), |omega| in [0, π].

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import se3
    >>> g1 = se3.exp([1.0, 2.0, 3.0, 0.0, 0.0, 0.5])
    >>> np.round(se3.minus(g1, np.eye(4)), 15) + 0.0
    array([1. , 2. , 3. , 0. , 0. , 0.5])
    """

def distance(
    g1: npt.ArrayLike,
    g2: npt.ArrayLike,
    check: _Check = "raise",
    out: tuple[_Floats, _Floats] | None = None,
) -> tuple[_Scalar, _Scalar]:
    """The rotation angle and the translation distance between rigid motions, broadcasting.

    ``angle = so3.distance(R1, R2)`` in [0, π] (2 atan2 of the relative quaternion: exact at
    tiny angles and at π) and ``|p1 - p2|`` (scaled norm). There is no canonical single
    metric on SE(3) (any weighting of the two mixes units), so both are returned.

    Parameters
    ----------
    g1, g2 : array_like, shape (..., 4, 4)
    check : {"raise", "project", "none"}, default "raise"
        As for `minus`.
    out : tuple of ndarray, optional
        Where to write the results: one array of its dtype and shape, or None (a new
        array), per result, as numpy's ufuncs take ``out=(a, b)``; the tuple is returned.

    Returns
    -------
    angle : ndarray, shape (broadcast batch shape)
    translation : ndarray, shape (broadcast batch shape)

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import se3
    >>> angle, dist = se3.distance(np.eye(4), se3.exp([3.0, 4.0, 0.0, 0.0, 0.0, 0.0]))
    >>> float(angle), float(dist)
    (0.0, 5.0)
    """

def mean(
    g: npt.ArrayLike,
    weights: npt.ArrayLike | None = None,
    method: Literal["geodesic", "chordal"] = "geodesic",
    check: _Check = "raise",
    out: _Floats | None = None,
) -> _Floats:
    """Mean rigid motion over the axis of length N of ``g`` with shape (..., N, 4, 4).

    ``"geodesic"`` (default): the bi-invariant mean M with ``sum_i w_i log(M^-1 g_i) = 0``
    (the exponential barycentre), by Gauss-Newton ``M <- M exp(sum_i w_i log(M^-1 g_i) / sum w)``
    from the chordal start, with the stopping rules of `so3.mean` (update <= 1e-12 float64 /
    1e-6 float32, or 50 steps); unique when the rotations lie within a ball of radius π/2.
    ``"chordal"``: scipy's ``RigidTransform.mean``: the chordal mean rotation (`so3.mean`'s) and
    the weighted arithmetic mean translation.

    Parameters
    ----------
    g : array_like, shape (..., N, 4, 4)
        N >= 1.
    weights : array_like, shape broadcastable to (..., N), optional
        Non-negative finite weights, not all zero (default: all 1); else ``ValueError``.
    method : {"geodesic", "chordal"}, default "geodesic"
    check : {"raise", "project", "none"}, default "raise"
        Validation of every motion, as for `log`.
    out : ndarray, shape (..., 4, 4), optional
        Where to write the result (same dtype as the computation), as for `numpy.mean`.

    Returns
    -------
    ndarray, shape (..., 4, 4)

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import se3
    >>> c = se3.exp([1.0, 2.0, 3.0, 0.3, -0.2, 1.0])
    >>> xi = np.array([0.5, -0.2, 0.1, 0.2, 0.1, -0.3])
    >>> m = se3.mean(se3.plus(c, np.stack([xi, -xi])))  # antithetic pair about c
    >>> bool(np.allclose(m, c, rtol=0, atol=1e-14))
    True
    """

def is_transform(
    g: npt.ArrayLike, tol: float | None = None, out: npt.NDArray[np.bool_] | None = None
) -> np.bool_ | npt.NDArray[np.bool_]:
    """Whether each 4x4 matrix is a rigid motion (rotation block and bottom row within tol).

    Finite, rotation block with det > 0 and max|R^T R - I| <= tol, bottom row within tol of
    (0, 0, 0, 1): the test of ``check="raise"`` of every se3 function (scipy's
    ``RigidTransform.from_matrix`` rejects a bad last row too).

    Parameters
    ----------
    g : array_like, shape (..., 4, 4)
    tol : float, optional
        Default 1e-5 (float64) or 1e-4 (float32), the tolerance of ``log(check="raise")``.
    out : ndarray of bool, shape (...), optional
        Where to write the result.

    Returns
    -------
    ndarray of bool, shape (...)
        A numpy bool for a single matrix.

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import se3
    >>> bad = np.eye(4)
    >>> bad[3, 0] = 0.5
    >>> se3.is_transform(np.stack([np.eye(4), bad]))
    array([ True, False])
    """

def diagnostics(
    g: npt.ArrayLike, out: tuple[_Floats, _Floats, _Floats] | None = None
) -> tuple[_Scalar, _Scalar, _Scalar]:
    """How far each 4x4 matrix is from SE(3): (bottom-row deviation, rotation-block defect, det).

    Parameters
    ----------
    g : array_like, shape (..., 4, 4)
    out : tuple of ndarray, optional
        Where to write the results: one array of its dtype and shape, or None (a new
        array), per result, as numpy's ufuncs take ``out=(a, b)``; the tuple is returned.

    Returns
    -------
    bottom : ndarray, shape (...)
        max|bottom row - (0, 0, 0, 1)|; 0 for a rigid motion.
    defect : ndarray, shape (...)
        Orthogonality defect max|R^T R - I| of the rotation block.
    det : ndarray, shape (...)
        det R of the rotation block. All three NaN for non-finite input.

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import se3
    >>> g = np.eye(4)
    >>> g[3, 3] = 2.0
    >>> [float(x) for x in se3.diagnostics(g)]
    [1.0, 0.0, 1.0]
    """

def random(
    shape: int | tuple[int, ...] = (),
    rng: int | np.random.Generator | None = None,
    dtype: npt.DTypeLike = ...,
    translation_scale: float = 1.0,
) -> _Floats:
    """Random rigid motions: a Haar-uniform rotation and a Gaussian translation.

    The rotation is `so3.random`'s (a normalised 4-D standard normal quaternion, uniform on
    SO(3)); the translation has independent N(0, translation_scale²) components, drawn after
    the rotations from the same Generator, so a seed reproduces the motions.

    Parameters
    ----------
    shape : int or tuple of int, default ()
        Batch shape of the result.
    rng : int, numpy.random.Generator or None, default None
        Seed or Generator (``numpy.random.default_rng(rng)``).
    dtype : float32 or float64, default float64
    translation_scale : float, default 1.0
        Standard deviation of each translation component (finite, >= 0).

    Returns
    -------
    ndarray, shape shape + (4, 4)

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import se3
    >>> g = se3.random((2, 3), rng=0, translation_scale=5.0)
    >>> g.shape
    (2, 3, 4, 4)
    >>> bool(np.all(se3.is_transform(g)))
    True
    >>> bool(np.all(se3.random(4, rng=7) == se3.random(4, rng=7)))
    True
    """

def from_scipy(tf: Any) -> _Floats:
    """Rigid motions of a ``scipy.spatial.transform.RigidTransform``.

    Through scipy's components (translation and the quaternion of its rotation, scalar last),
    assembled by `from_rotation_translation`. scipy is not a dependency of expcoords.

    Parameters
    ----------
    tf : scipy.spatial.transform.RigidTransform
        A single transform or a stack.

    Returns
    -------
    ndarray, shape tf's shape + (4, 4)
        float64.

    Examples
    --------
    >>> import numpy as np
    >>> from scipy.spatial.transform import RigidTransform
    >>> from expcoords import se3
    >>> g = se3.from_scipy(RigidTransform.from_translation([1.0, 2.0, 3.0]))
    >>> g[:3, 3]
    array([1., 2., 3.])
    """

def to_scipy(g: npt.ArrayLike, check: _Check = "raise") -> Any:
    """A ``scipy.spatial.transform.RigidTransform`` of rigid motions (scipy imported here).

    Through `to_pose7` (the translation and the canonical quaternion), so the rotation keeps
    `log`'s sign rule at half turns. Requires scipy >= 1.16; expcoords does not depend on it.

    Parameters
    ----------
    g : array_like, shape (..., 4, 4)
    check : {"raise", "project", "none"}, default "raise"
        As for `log`.

    Returns
    -------
    scipy.spatial.transform.RigidTransform
        A single transform for shape (4, 4), else a stack of g's batch shape.

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import se3
    >>> tf = se3.to_scipy(se3.exp([1.0, 2.0, 3.0, 0.0, 0.0, 0.5]))
    >>> bool(np.allclose(tf.as_matrix(), se3.exp([1.0, 2.0, 3.0, 0.0, 0.0, 0.5]), atol=1e-15))
    True
    """
