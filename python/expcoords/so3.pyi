from typing import Any, Literal, TypeAlias, overload

import numpy as np
import numpy.typing as npt

from expcoords._trajectory_so3 import _RotationSpline as RotationSpline
from expcoords._trajectory_so3 import _so3_fit_bspline as fit_bspline
from expcoords._trajectory_so3 import _So3BSpline as BSpline
from expcoords._trajectory_so3 import _So3FitReport as FitReport
from expcoords._trajectory_so3 import _So3Slerp as Slerp

_F32: TypeAlias = npt.NDArray[np.float32]
_Floats: TypeAlias = npt.NDArray[np.floating]
_Scalar: TypeAlias = np.floating | npt.NDArray[np.floating]
# `reduce(..., return_indices=True, out=...)`: the reduced rotations and the two index arrays.
_ReduceOut: TypeAlias = tuple[
    _Floats | None, npt.NDArray[np.int64] | None, npt.NDArray[np.int64] | None
]
_Check: TypeAlias = Literal["raise", "project", "none"]

__all__ = [
    "BSpline",
    "FitReport",
    "RotationSpline",
    "Slerp",
    "act",
    "adjoint",
    "align_vectors",
    "approx_equal",
    "axis_angle",
    "compose",
    "create_group",
    "diagnostics",
    "distance",
    "equivalent",
    "exp",
    "exp_derivative",
    "fit_bspline",
    "from_axis_angle",
    "from_davenport",
    "from_euler",
    "from_gibbs",
    "from_mrp",
    "from_quat",
    "from_scipy",
    "hat",
    "identity",
    "inverse",
    "is_rotation",
    "left_jacobian",
    "left_jacobian_apply",
    "left_jacobian_inv",
    "left_jacobian_inv_apply",
    "log",
    "log_branch",
    "log_near",
    "magnitude",
    "mean",
    "minus",
    "nearest_rotation",
    "plus",
    "quat_from_rotvec",
    "random",
    "reduce",
    "right_jacobian",
    "right_jacobian_apply",
    "right_jacobian_inv",
    "right_jacobian_inv_apply",
    "rotvec_from_quat",
    "slerp",
    "to_davenport",
    "to_euler",
    "to_gibbs",
    "to_mrp",
    "to_quat",
    "to_scipy",
    "unwrap",
    "vee",
]

@overload
def hat(w: _F32, out: _F32 | None = None) -> _F32:
    """Skew-symmetric matrix of `w`: ``hat(w) @ b == cross(w, b)`` (MLS eq. 2.4).

    Parameters
    ----------
    w : array_like, shape (..., 3)
        Vectors. float32 stays float32; ints and bools become float64.
    out : ndarray, shape (..., 3, 3), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (..., 3, 3)
        ``[[0, -w3, w2], [w3, 0, -w1], [-w2, w1, 0]]``, exact.

    Examples
    --------
    >>> from expcoords import so3
    >>> so3.hat([1.0, 2.0, 3.0])
    array([[ 0., -3.,  2.],
           [ 3.,  0., -1.],
           [-2.,  1.,  0.]])
    """

@overload
def hat(w: npt.ArrayLike, out: _Floats | None = None) -> _Floats: ...
@overload
def vee(S: _F32, check: bool = True, out: _F32 | None = None) -> _F32:
    """Vector of a skew-symmetric matrix, the inverse of `hat`.

    ``w = ((S[2,1] - S[1,2])/2, (S[0,2] - S[2,0])/2, (S[1,0] - S[0,1])/2)``: the vector of the
    skew part (S - S^T)/2, so ``vee(hat(w)) == w`` bitwise.

    Parameters
    ----------
    S : array_like, shape (..., 3, 3)
    check : bool, default True
        Raise ``ValueError`` naming the first bad index when
        ``max|S + S^T|/2 > tol * max|S|``, tol = 1e-8 (float64) or 1e-4 (float32).
        NaN entries never raise; they give NaN.
    out : ndarray, shape (..., 3), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (..., 3)

    Examples
    --------
    >>> from expcoords import so3
    >>> so3.vee(so3.hat([1.0, 2.0, 3.0]))
    array([1., 2., 3.])
    """

@overload
def vee(S: npt.ArrayLike, check: bool = True, out: _Floats | None = None) -> _Floats: ...
@overload
def exp(w: _F32, out: _F32 | None = None) -> _F32:
    """Rotation matrix ``exp(hat(w))`` by Rodrigues' formula (MLS eq. 2.14, Prop. 2.4).

    ``R = I + A hat(w) + B hat(w)^2``, A = sin(θ)/θ, B = (1 - cos θ)/θ², θ = |w|, computed
    without cancellation: for θ < 1e-4 (float64) / 1e-2 (float32) the series A = 1 - θ²/6,
    B = 1/2 - θ²/24 (truncation below eps/200); above, the half-angle (quaternion) form with
    θ from a scaled norm. Any finite ``w`` (up to the largest float) gives a finite orthogonal
    matrix; NaN or Inf in an element gives NaN for that element.

    Accuracy: <= 4 eps entrywise for θ <= 10 (beyond, the rounding of θ itself, θ·eps/2, is
    the conditioning); float32 <= 8 eps32.

    Parameters
    ----------
    w : array_like, shape (..., 3)
        Exponential coordinates (rotation vectors), any magnitude.
    out : ndarray, shape (..., 3, 3), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (..., 3, 3)

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> R = so3.exp([0.0, 0.0, np.pi / 2])
    >>> np.round(R, 12) + 0.0
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    """

@overload
def exp(w: npt.ArrayLike, out: _Floats | None = None) -> _Floats: ...
@overload
def log(R: _F32, check: _Check = "raise", out: _F32 | None = None) -> _F32:
    """Principal exponential coordinates of rotation matrices (MLS Prop. 2.5).

    The w with |w| in [0, π] and ``exp(w) == R``.

    Not the board formula θ = arccos((tr R - 1)/2) (it loses every digit near π and at tiny
    angles): Shepperd's quaternion with the largest pivot, θ = 2 atan2(|v|, q_w), and for
    |v|/q_w < 1e-4 (float64) / 1e-2 (float32) the series of θ/|v| (truncation below eps/10).
    No acos anywhere. Accuracy: <= 2 eps relative from θ = 1e-300 to exactly π.

    At exactly θ = π both ±w are logarithms; the one whose first non-zero component is
    positive is returned (float32 and float64 alike). ``log(I)`` is exactly 0.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
    check : {"raise", "project", "none"}, default "raise"
        ``"raise"``: ``ValueError`` naming the first bad index when det(R) <= 0 or
        max|R^T R - I| > tol (1e-5 for float64, 1e-4 for float32); NaN/Inf elements never
        raise, their log is NaN. ``"project"``: the log of ``nearest_rotation(R)`` (exact
        polar-factor semantics). ``"none"``: no validation, the fastest; a slightly
        non-orthogonal R (defect δ) gives a result within about 4δ of the projected one.
    out : ndarray, shape (..., 3), optional

    Returns
    -------
    ndarray, shape (..., 3)

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> so3.log(np.diag([1.0, -1.0, -1.0]))
    array([3.14159265, 0.        , 0.        ])
    >>> w = np.array([1e-9, -2e-9, 3e-9])
    >>> bool(np.all(so3.log(so3.exp(w)) == w))
    True
    """

@overload
def log(R: npt.ArrayLike, check: _Check = "raise", out: _Floats | None = None) -> _Floats: ...
def axis_angle(
    R: npt.ArrayLike, check: _Check = "raise", out: tuple[_Floats, _Floats] | None = None
) -> tuple[_Floats, _Scalar]:
    """Euler's rotation theorem (MLS Thm. 2.6): the unit axis and the angle in [0, π] of each R.

    From Shepperd's quaternion (q_w, v): axis = v/|v|, angle = 2 atan2(|v|, q_w), so the axis
    is exact to rounding even for tiny angles. At angle 0 the axis is arbitrary (the
    singularity at I); (1, 0, 0) is returned. At π the axis follows `log`'s sign rule.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
    check : {"raise", "project", "none"}, default "raise"
        As for `log`.
    out : tuple of ndarray, optional
        Where to write the results: one array of its dtype and shape, or None (a new
        array), per result, as numpy's ufuncs take ``out=(a, b)``; the tuple is returned.

    Returns
    -------
    axis : ndarray, shape (..., 3)
    angle : ndarray, shape (...)
        A numpy scalar for a single matrix.

    Examples
    --------
    >>> from expcoords import so3
    >>> axis, angle = so3.axis_angle(so3.exp([0.0, 0.0, -0.5]))
    >>> axis, round(float(angle), 15)
    (array([ 0.,  0., -1.]), 0.5)
    >>> import numpy as np
    >>> axis, angle = np.empty((2, 3)), np.empty(2)
    >>> R = so3.exp([[0.0, 0.0, 0.5], [0.25, 0.0, 0.0]])
    >>> _ = so3.axis_angle(R, out=(axis, angle))
    >>> angle
    array([0.5 , 0.25])
    """

def from_axis_angle(
    axis: npt.ArrayLike, angle: npt.ArrayLike, out: _Floats | None = None
) -> _Floats:
    """Rotation by `angle` about `axis`: ``exp(hat(axis / |axis|) * angle)``.

    Rodrigues from the half angle, q = (cos(angle/2), sin(angle/2) axis/|axis|); any finite
    angle (negative turns the other way). A zero axis is a ``ValueError`` naming the index;
    NaN or Inf gives NaN.

    Parameters
    ----------
    axis : array_like, shape (..., 3)
        Axes, normalised here.
    angle : array_like, shape (...)
        Angles in radians; broadcast against the batch shape of `axis`.
    out : ndarray, shape (broadcast batch shape) + (3, 3), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (broadcast batch shape) + (3, 3)
        float32 if both inputs are float32 (or `angle` is a Python scalar and `axis` is
        float32), else float64.

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> R = so3.from_axis_angle([0.0, 0.0, 2.0], [0.0, np.pi])
    >>> R.shape
    (2, 3, 3)
    >>> np.round(R[1], 12) + 0.0
    array([[-1.,  0.,  0.],
           [ 0., -1.,  0.],
           [ 0.,  0.,  1.]])
    """

def is_rotation(
    R: npt.ArrayLike, tol: float | None = None, out: npt.NDArray[np.bool_] | None = None
) -> np.bool_ | npt.NDArray[np.bool_]:
    """Whether each matrix is a rotation: finite, det > 0 and max|R^T R - I| <= tol.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
    tol : float, optional
        Tolerance on the orthogonality defect; default 1e-5 (float64) or 1e-4 (float32), the
        tolerance of ``log(check="raise")``.
    out : ndarray of bool, shape (...), optional
        Where to write the result.

    Returns
    -------
    ndarray of bool, shape (...)
        A numpy bool for a single matrix.

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> so3.is_rotation(np.stack([np.eye(3), np.diag([-1.0, 1.0, 1.0]), 2 * np.eye(3)]))
    array([ True, False, False])
    """

def diagnostics(
    R: npt.ArrayLike, out: tuple[_Floats, _Floats] | None = None
) -> tuple[_Scalar, _Scalar]:
    """How far each matrix is from SO(3): (max|R^T R - I|, det R).

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
    out : tuple of ndarray, optional
        Where to write the results: one array of its dtype and shape, or None (a new
        array), per result, as numpy's ufuncs take ``out=(a, b)``; the tuple is returned.

    Returns
    -------
    defect : ndarray, shape (...)
        Orthogonality defect max|R^T R - I| over all entries; 0 for an exact rotation.
    det : ndarray, shape (...)
        Determinant: +1 for a rotation, -1 for a reflection. Both NaN for non-finite input.

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> defect, det = so3.diagnostics(2 * np.eye(3))
    >>> float(defect), float(det)
    (3.0, 8.0)
    """

def nearest_rotation(R: npt.ArrayLike, out: _Floats | None = None) -> _Floats:
    """The rotation nearest to each matrix in the Frobenius norm.

    The polar factor ``U diag(1, 1, det(U V^T)) V^T`` of the SVD ``R = U S V^T``. Near a
    rotation (det > 0, max|R^T R - I| <= 1/2) by Newton's polar iteration X <- (X + X^-T)/2
    (at most 12 steps; a rotation is a fixed point to an eps); otherwise by a one-sided Jacobi
    SVD (at most 16 sweeps). Both loops are bounded, so no input can hang; non-finite input
    gives NaN and never reaches either; rank-deficient input completes the missing directions
    deterministically (the zero matrix gives the identity).

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
    out : ndarray, shape (..., 3, 3), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (..., 3, 3)

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> so3.nearest_rotation(2 * np.eye(3))
    array([[1., 0., 0.],
           [0., 1., 0.],
           [0., 0., 1.]])
    """

# --- branch structure (log_branch, log_near, unwrap, equivalent) ---
@overload
def log_branch(R: _F32, k: npt.ArrayLike, check: _Check = "raise", out: _F32 | None = None) -> _F32:
    """The k-th exponential coordinates of rotation matrices, ``(θ + 2πk)·u``.

    θ ∈ [0, π] and u are the angle and axis of `log` (MLS Prop. 2.5: θ' = θ ± 2πk).

    Every logarithm of R is one of these: k = 0 is `log` (bitwise), k = -1 is the
    (2π - θ) solution along -u, and the vector of branch k has length |θ + 2πk|.

    * θ = 0 (R = I, the axis is arbitrary): ``2πk·(1, 0, 0)``, the documented axis of
      `axis_angle`. (Every 2πk·v with |v| = 1 is a log of I; see `log_near` to choose v.)
    * θ = π exactly: u follows `log`'s sign rule and negative k are computed as
      ``-(π + 2π(-1 - k))·u``, so ``log_branch(R, -1) == -log(R)`` bitwise.

    θ + 2πk is computed without loss although 2π is not representable: a two-term split
    2π = hi + lo, the product k·hi formed exactly (Dekker), θ added by TwoSum. Accuracy:
    <= 1.5 eps relative to |w| against a 50-digit oracle, in every regime (tiny, near π, exactly
    π, the identity), float32 and float64, for |k| up to 2^53 (float32: 2^24; k is converted
    to the dtype first).

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
    k : int or array_like of int, shape (...)
        Branch indices, broadcast against the batch shape of `R`. Integer and bool arrays
        are accepted, and float arrays whose values are all integers; a non-integer value is
        a ``ValueError``.
    check : {"raise", "project", "none"}, default "raise"
        As for `log`.
    out : ndarray, shape (broadcast batch shape) + (3,), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (broadcast batch shape) + (3,)
        The dtype of `R` (float32 stays float32). NaN for a non-finite R.

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> R = so3.exp([0.0, 0.0, 0.5])
    >>> so3.log_branch(R, [0, 1, -1]).round(12) + 0.0
    array([[ 0.        ,  0.        ,  0.5       ],
           [ 0.        ,  0.        ,  6.78318531],
           [ 0.        ,  0.        , -5.78318531]])
    >>> so3.log_branch(np.eye(3), 2)
    array([12.56637061,  0.        ,  0.        ])
    """

@overload
def log_branch(
    R: npt.ArrayLike, k: npt.ArrayLike, check: _Check = "raise", out: _Floats | None = None
) -> _Floats: ...
@overload
def log_near(R: _F32, reference: _F32, check: _Check = "raise", out: _F32 | None = None) -> _F32:
    """The exponential coordinates of R nearest (Euclidean) to a reference vector.

    Chosen among all branches ``(θ + 2πk)·u``, k any integer.

    ``|(θ + 2πk)u - ref|² = (θ + 2πk - u·ref)² + |ref|² - (u·ref)²``, so the best k puts
    θ + 2πk nearest to u·ref; negative k point along -u, so both signs of a half turn are
    considered. The candidates around ``round((u·ref - θ)/2π)`` are compared with the
    accurate angles of `log_branch`; a tie goes to the smaller |k| (at an exact half turn with
    u·ref = 0 that is `log(R)`). When the best k is 0 the result is `log(R)` bitwise.

    At R = I every ``2πm·v`` (|v| = 1) is a log: the nearest is ``2πm·ref/|ref|`` with m
    the integer nearest |ref|/2π (ties to the smaller m), and ``ref = 0`` gives ``log(R) = 0``.

    This is what a continuous trajectory of exponential coordinates needs: pass the
    previous value as `reference` (or use `unwrap` on a whole sequence).

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
    reference : array_like, shape (..., 3)
        Broadcast against the batch shape of `R`. NaN or Inf in a reference gives NaN.
    check : {"raise", "project", "none"}, default "raise"
        As for `log`.
    out : ndarray, shape (broadcast batch shape) + (3,), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (broadcast batch shape) + (3,)
        float32 when both inputs are float32, else float64.

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> R = so3.exp([0.0, 0.0, 3.0])
    >>> so3.log_near(R, [0.0, 0.0, 7.0]).round(12) + 0.0  # 3 + 2π, not 3
    array([0.        , 0.        , 9.28318531])
    >>> so3.log_near(np.diag([1.0, -1.0, -1.0]), [-3.0, 0.0, 0.0]) + 0.0  # the other sign
    array([-3.14159265,  0.        ,  0.        ])
    >>> so3.log_near(np.eye(3), [0.0, 5.0, 0.0])  # the sphere of radius 2π
    array([0.        , 6.28318531, 0.        ])
    """

@overload
def log_near(
    R: npt.ArrayLike, reference: npt.ArrayLike, check: _Check = "raise", out: _Floats | None = None
) -> _Floats: ...
@overload
def unwrap(w: _F32, axis: int = -2, out: _F32 | None = None) -> _F32:
    """Unwraps sequences of rotation vectors, like ``numpy.unwrap`` for angles.

    Each vector is replaced by its equivalent (the same rotation, ``(|w| + 2πk)·w/|w|``)
    nearest the previous, already unwrapped one, so the sequence is continuous wherever the
    rotations are.

    The first vector of each sequence is kept. A vector that already is the nearest is kept
    bitwise, so an already-continuous sequence comes back unchanged. A true continuous
    trajectory that moves less than π per step is recovered (up to rounding and the
    conditioning of the log near |w| = 2π, 4π, ...) from its principal logs. A zero vector
    (the identity) becomes the point ``2πm·prev/|prev|`` nearest the previous one. NaN or Inf
    in a vector gives NaN there; it is skipped as a reference (the next vector is unwrapped
    against the last finite one). The loop over a sequence runs in Rust; sequences run in
    parallel.

    Parameters
    ----------
    w : array_like, shape (..., N, ...,  3)
        Rotation vectors; the last axis holds the components.
    axis : int, default -2
        The sequence axis, any axis of `w` but the last; the default suits (..., N, 3).
    out : ndarray, same shape as `w`, optional
        Where to write the result (same dtype as the computation); may be `w` itself.

    Returns
    -------
    ndarray, same shape and dtype as `w`

    Raises
    ------
    numpy.exceptions.AxisError
        (a ValueError) when `axis` is out of range.
    ValueError
        When the last axis is not of length 3, or `axis` names it.

    Examples
    --------
    A spin about z through three turns, a quarter turn per sample. The principal logs wrap
    into [-π, π]; the unwrapped ones follow the spin:

    >>> import numpy as np
    >>> from expcoords import so3
    >>> w = np.outer(np.arange(13) * np.pi / 2, [0.0, 0.0, 1.0])
    >>> raw = so3.log(so3.exp(w))
    >>> (raw[:, 2] / np.pi).round(6) + 0.0
    array([ 0. ,  0.5,  1. , -0.5,  0. ,  0.5,  1. , -0.5,  0. ,  0.5,  1. ,
           -0.5,  0. ])
    >>> (so3.unwrap(raw)[:, 2] / np.pi).round(6) + 0.0
    array([0. , 0.5, 1. , 1.5, 2. , 2.5, 3. , 3.5, 4. , 4.5, 5. , 5.5, 6. ])
    """

@overload
def unwrap(w: npt.ArrayLike, axis: int = -2, out: _Floats | None = None) -> _Floats: ...
def equivalent(
    w1: npt.ArrayLike,
    w2: npt.ArrayLike,
    tol: float | None = None,
    out: npt.NDArray[np.bool_] | None = None,
) -> npt.NDArray[np.bool_]:
    """Whether two rotation vectors describe the same rotation.

    True when the geodesic angle between ``exp(w1)`` and ``exp(w2)`` is at most `tol`.

    The angle is that of ``exp(w1)^T exp(w2)``, computed stably from the half-angle
    quaternions q1, q2 as ``2·atan2(|vec(q1* q2)|, |scalar(q1* q2)|)`` (no acos, accurate to a
    few eps even for nearly equal rotations; the sign of q does not matter). So
    ``(θ + 2πk)·u``, ``-(2π - θ)·u``, ``0`` and ``2πk·v`` are all recognised.

    This takes rotation *vectors* (shape (..., 3)); to compare rotation *matrices* use
    `so3.approx_equal` (and `se3.approx_equal` for rigid motions): a stack of 3x3 matrices
    passed here is read as rows of vectors.

    Parameters
    ----------
    w1, w2 : array_like, shape (..., 3)
        Rotation vectors, broadcast against each other.
    tol : float, optional
        Tolerance on the angle in radians. Default ``256·eps·max(1, |w1|, |w2|)`` per pair
        (eps of the computing dtype: 5.7e-14 rad for float64, 3.1e-5 rad for float32 at
        |w| <= 1): exp rounds θ = |w| by about eps·|w|, and the product adds a few eps.
    out : ndarray of bool, shape (broadcast batch shape), optional
        Where to write the result.

    Returns
    -------
    ndarray of bool, shape (broadcast batch shape)
        A numpy bool for a single pair. False where either vector has a NaN or Inf.

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> so3.equivalent([0.5, 0.0, 0.0], [[0.5 - 2 * np.pi, 0.0, 0.0], [-0.5, 0.0, 0.0]])
    array([ True, False])
    >>> so3.equivalent([np.pi, 0.0, 0.0], [-np.pi, 0.0, 0.0])
    np.True_
    """

# --- Jacobians ---
@overload
def left_jacobian(w: _F32, out: _F32 | None = None) -> _F32:
    """Left Jacobian of SO(3): ``J_l(w) = I + B W + C W^2``, W = hat(w).

    The perturbation appears on the left: ``exp(w + d) ≈ exp(J_l(w) d) exp(w)`` for small d.
    B = (1 - cos θ)/θ² (computed as ½(sin(θ/2)/(θ/2))²), C = (θ - sin θ)/θ³ (Taylor series
    in θ² below θ = 1, closed form above); huge |w| uses an exactly scaled vector so W² cannot
    overflow. ``J_l = exp(w) @ J_r``, ``J_l(w) == J_r(w).T == J_r(-w)`` bitwise.

    Accuracy (|error| / max(1, |entry|) vs a 50-digit oracle): measured <= 2.1 eps (float64),
    <= 1.8 eps32 (float32) for every finite w, which always gives a finite matrix; NaN/Inf
    gives NaN for that element.

    Parameters
    ----------
    w : array_like, shape (..., 3)
    out : ndarray, shape (..., 3, 3), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (..., 3, 3)

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> w = np.array([0.1, -0.2, 0.3])
    >>> bool(np.allclose(so3.left_jacobian(w), so3.exp(w) @ so3.right_jacobian(w)))
    True
    >>> so3.left_jacobian(np.zeros(3, dtype=np.float32)).dtype
    dtype('float32')
    """

@overload
def left_jacobian(w: npt.ArrayLike, out: _Floats | None = None) -> _Floats: ...
@overload
def right_jacobian(w: _F32, out: _F32 | None = None) -> _F32:
    """Right Jacobian of SO(3): ``J_r(w) = J_l(-w) = J_l(w).T = I - B W + C W^2``.

    The perturbation appears on the right: ``exp(w + d) ≈ exp(w) exp(J_r(w) d)`` for small d;
    ``dR/dw_i = R @ hat(J_r(w)[:, i])`` (see `exp_derivative`). Coefficients and accuracy as
    for `left_jacobian` (measured <= 2.1 eps, float32 <= 1.8 eps32).

    Parameters
    ----------
    w : array_like, shape (..., 3)
    out : ndarray, shape (..., 3, 3), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (..., 3, 3)

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> w = np.array([0.3, -1.2, 2.0])
    >>> bool(np.array_equal(so3.right_jacobian(w), so3.left_jacobian(w).T))
    True
    """

@overload
def right_jacobian(w: npt.ArrayLike, out: _Floats | None = None) -> _Floats: ...
@overload
def left_jacobian_inv(w: _F32, out: _F32 | None = None) -> _F32:
    """Inverse of the left Jacobian: ``J_l(w)^-1 = I - W/2 + D W^2``.

    The derivative of log under a perturbation on the left:
    ``log(exp(d) R) ≈ log(R) + J_l^-1(log R) d``. D = (1 - (θ/2) cot(θ/2))/θ² by its
    Bernoulli series 1/12 + θ²/720 + θ⁴/30240 + ... below θ = 2, then
    1/θ² - 1/(2θ tan(θ/2)) (never (1 + cos θ)/sin θ).

    Poles at θ = 2πk, k >= 1, where exp is not locally invertible: 2πk is not a float, so the
    nearest inputs give huge finite entries (about 1e16 in float64, 1e7 in float32); an entry
    is inf (or NaN where inf meets a zero component) only if sin(θ/2) rounds to 0. Nothing
    raises. Accuracy (|error| / max(1, |entry|)): <= 1.2 eps (float32 <= 1 eps32) for θ <= π;
    beyond, the rounding of θ = |w| is amplified by the conditioning (θ/|θ - 2πk| near a
    pole, about θ for large θ) and dominates.

    Parameters
    ----------
    w : array_like, shape (..., 3)
    out : ndarray, shape (..., 3, 3), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (..., 3, 3)

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> w = np.array([0.5, -0.25, 1.5])
    >>> bool(np.allclose(so3.left_jacobian(w) @ so3.left_jacobian_inv(w), np.eye(3)))
    True
    """

@overload
def left_jacobian_inv(w: npt.ArrayLike, out: _Floats | None = None) -> _Floats: ...
@overload
def right_jacobian_inv(w: _F32, out: _F32 | None = None) -> _F32:
    """Inverse of the right Jacobian: ``J_r(w)^-1 = I + W/2 + D W^2 = J_l(w)^-1 .T``.

    The derivative of log on the right: ``log(R exp(d)) ≈ log(R) + J_r^-1(log R) d``, i.e.
    d log = J_r^-1(log R) for right perturbations. Coefficient, poles (θ = 2πk, k >= 1) and
    accuracy as for `left_jacobian_inv`.

    Parameters
    ----------
    w : array_like, shape (..., 3)
    out : ndarray, shape (..., 3, 3), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (..., 3, 3)

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> w = np.array([0.5, -0.25, 1.5])
    >>> bool(np.allclose(so3.right_jacobian_inv(w) @ so3.right_jacobian(w), np.eye(3)))
    True
    """

@overload
def right_jacobian_inv(w: npt.ArrayLike, out: _Floats | None = None) -> _Floats: ...
@overload
def exp_derivative(w: _F32, out: _F32 | None = None) -> _F32:
    """Derivative of exp: ``D[..., i, :, :] = dR/dw_i = R @ hat(J_r(w)[:, i])``, R = exp(w).

    Accuracy (|error| / max(1, |entry|)): measured <= 4 eps (float64), <= 3.4 eps32
    (float32) for θ <= 2π, mostly the rounding of θ = |w| and the error of `exp`; beyond
    θ ≈ 10 the rounding of θ itself (θ·eps/2) is the conditioning, as for `exp`.

    Parameters
    ----------
    w : array_like, shape (..., 3)
    out : ndarray, shape (..., 3, 3, 3), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (..., 3, 3, 3)
        Index ``[..., i, :, :]`` is the partial derivative of ``exp(w)`` along ``w_i``.

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> D = so3.exp_derivative([0.0, 0.0, 0.0])
    >>> bool(np.array_equal(D, so3.hat(np.eye(3))))
    True
    """

@overload
def exp_derivative(w: npt.ArrayLike, out: _Floats | None = None) -> _Floats: ...
@overload
def left_jacobian_apply(w: _F32, v: _F32, out: _F32 | None = None) -> _F32:
    """``J_l(w) @ v`` without forming the matrix: ``v + B (w × v) + C (w × (w × v))``.

    `w` and `v` broadcast against each other like numpy (batch dimensions; the trailing 3
    stays); float32 only when both are float32. NaN/Inf in either gives NaN for that element.
    Accuracy: <= 3 eps per component relative to sum_j max(1, |J_ij|) |v_j| (float32 <= 4 eps32).

    Parameters
    ----------
    w : array_like, shape (..., 3)
    v : array_like, shape (..., 3)
    out : ndarray, shape (broadcast batch, 3), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (broadcast batch, 3)

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> w, v = np.array([0.1, 0.2, -0.3]), np.eye(3)
    >>> bool(np.allclose(so3.left_jacobian_apply(w, v), v @ so3.left_jacobian(w).T))
    True
    """

@overload
def left_jacobian_apply(
    w: npt.ArrayLike, v: npt.ArrayLike, out: _Floats | None = None
) -> _Floats: ...
@overload
def right_jacobian_apply(w: _F32, v: _F32, out: _F32 | None = None) -> _F32:
    """``J_r(w) @ v`` without forming the matrix: ``v - B (w × v) + C (w × (w × v))``.

    Broadcasting, dtypes and accuracy as for `left_jacobian_apply`.

    Parameters
    ----------
    w : array_like, shape (..., 3)
    v : array_like, shape (..., 3)
    out : ndarray, shape (broadcast batch, 3), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (broadcast batch, 3)

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> w, v = np.array([0.1, 0.2, -0.3]), np.array([1.0, 2.0, 3.0])
    >>> bool(np.allclose(so3.right_jacobian_apply(w, v), so3.right_jacobian(w) @ v))
    True
    """

@overload
def right_jacobian_apply(
    w: npt.ArrayLike, v: npt.ArrayLike, out: _Floats | None = None
) -> _Floats: ...
@overload
def left_jacobian_inv_apply(w: _F32, v: _F32, out: _F32 | None = None) -> _F32:
    """``J_l(w)^-1 @ v`` without forming the matrix: ``v - (w × v)/2 + D (w × (w × v))``.

    Poles as for `left_jacobian_inv`; broadcasting, dtypes and accuracy as for
    `left_jacobian_apply`.

    Parameters
    ----------
    w : array_like, shape (..., 3)
    v : array_like, shape (..., 3)
    out : ndarray, shape (broadcast batch, 3), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (broadcast batch, 3)

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> w, v = np.array([0.4, -0.2, 0.9]), np.array([1.0, -2.0, 0.5])
    >>> bool(np.allclose(so3.left_jacobian_apply(w, so3.left_jacobian_inv_apply(w, v)), v))
    True
    """

@overload
def left_jacobian_inv_apply(
    w: npt.ArrayLike, v: npt.ArrayLike, out: _Floats | None = None
) -> _Floats: ...
@overload
def right_jacobian_inv_apply(w: _F32, v: _F32, out: _F32 | None = None) -> _F32:
    """``J_r(w)^-1 @ v`` without forming the matrix: ``v + (w × v)/2 + D (w × (w × v))``.

    The right derivative of log applied to a tangent vector. Poles as for
    `right_jacobian_inv`; broadcasting, dtypes and accuracy as for `left_jacobian_apply`.

    Parameters
    ----------
    w : array_like, shape (..., 3)
    v : array_like, shape (..., 3)
    out : ndarray, shape (broadcast batch, 3), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (broadcast batch, 3)

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> w = np.array([0.4, -0.2, 0.9])
    >>> so3.right_jacobian_inv_apply(w, np.zeros((2, 1, 3))).shape
    (2, 1, 3)
    """

@overload
def right_jacobian_inv_apply(
    w: npt.ArrayLike, v: npt.ArrayLike, out: _Floats | None = None
) -> _Floats: ...

# --- toolkit ---

_Order: TypeAlias = Literal["xyzw", "wxyz"]

@overload
def compose(R1: _F32, R2: _F32, out: _F32 | None = None) -> _F32:
    """Composition of rotations, ``R1 @ R2`` (apply `R2` first), broadcasting.

    A plain 3x3 product; no validation and no re-orthogonalisation (the product of two
    rotations with defect δ has defect <= 2δ + 3 eps). NaN or Inf in an element gives an
    all-NaN result for that element.

    Parameters
    ----------
    R1, R2 : array_like, shape (..., 3, 3)
        Rotation matrices; the batch shapes broadcast against each other (numpy rules).
    out : ndarray, shape (broadcast batch shape) + (3, 3), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (broadcast batch shape) + (3, 3)
        float32 only when both inputs are float32.

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> R = so3.compose(so3.exp([0.0, 0.0, 0.3]), so3.exp([0.0, 0.0, 0.4]))
    >>> bool(np.allclose(R, so3.exp([0.0, 0.0, 0.7]), atol=1e-15))
    True
    """

@overload
def compose(R1: npt.ArrayLike, R2: npt.ArrayLike, out: _Floats | None = None) -> _Floats: ...
@overload
def inverse(R: _F32, out: _F32 | None = None) -> _F32:
    """Inverse of rotations, the transpose ``R^T`` (exact).

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        Rotation matrices (not validated). NaN or Inf gives an all-NaN element.
    out : ndarray, shape (..., 3, 3), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (..., 3, 3)

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> R = so3.exp([0.1, -0.2, 0.3])
    >>> bool(np.all(so3.inverse(R) == R.T))
    True
    """

@overload
def inverse(R: npt.ArrayLike, out: _Floats | None = None) -> _Floats: ...
def act(
    R: npt.ArrayLike, v: npt.ArrayLike, inverse: bool = False, out: _Floats | None = None
) -> _Floats:
    """Rotate vectors, ``R @ v`` (or ``R^T @ v`` with ``inverse=True``), broadcasting.

    ``inverse=True`` applies the inverse rotation without forming it (the transposed
    product, exact like `inverse`), scipy's ``Rotation.apply(v, inverse=True)``.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        Rotation matrices (not validated).
    v : array_like, shape (..., 3)
        Vectors; the batch shapes of `R` and `v` broadcast against each other.
    inverse : bool, default False
        Apply ``R^T`` instead of ``R``.
    out : ndarray, shape (broadcast batch shape) + (3,), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (broadcast batch shape) + (3,)
        NaN or Inf in an element of either input gives NaN for that element.

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> R = so3.exp([0.0, 0.0, np.pi / 2])
    >>> np.round(so3.act(R, [[1.0, 0.0, 0.0], [0.0, 0.0, 2.0]]), 12) + 0.0
    array([[0., 1., 0.],
           [0., 0., 2.]])
    >>> np.round(so3.act(R, [1.0, 0.0, 0.0], inverse=True), 12) + 0.0
    array([ 0., -1.,  0.])
    """

def plus(R: npt.ArrayLike, w: npt.ArrayLike, out: _Floats | None = None) -> _Floats:
    """Right-plus ``R ⊕ w = R @ exp(w)`` (Solà et al. 2018, eq. 25), broadcasting.

    Moves from `R` along the tangent vector `w` given in the local (body) frame; the inverse
    of `minus`: ``plus(R2, minus(R1, R2)) ≈ R1``.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        Rotation matrices (not validated).
    w : array_like, shape (..., 3)
        Local tangent vectors, any magnitude; batch shapes broadcast.
    out : ndarray, shape (broadcast batch shape) + (3, 3), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (broadcast batch shape) + (3, 3)

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> R = so3.plus(np.eye(3), [0.1, 0.2, 0.3])
    >>> bool(np.all(R == so3.exp([0.1, 0.2, 0.3])))
    True
    """

def minus(
    R1: npt.ArrayLike, R2: npt.ArrayLike, check: _Check = "raise", out: _Floats | None = None
) -> _Floats:
    """Right-minus ``R1 ⊖ R2 = log(R2^T @ R1)`` (Solà et al. 2018, eq. 26), broadcasting.

    The local tangent vector taking `R2` to `R1`, with norm in [0, π], by the stable `log`
    (exact near π; at an exact half turn `log`'s sign rule).

    Parameters
    ----------
    R1, R2 : array_like, shape (..., 3, 3)
        Rotation matrices; batch shapes broadcast.
    check : {"raise", "project", "none"}, default "raise"
        Validation of both inputs, as for `log`: ``"raise"`` gives a ``ValueError`` naming the
        argument and the first bad index (det <= 0 or max|R^T R - I| > 1e-5 / 1e-4 for
        float32); ``"project"`` uses the nearest rotations; ``"none"`` skips the check.
    out : ndarray, shape (broadcast batch shape) + (3,), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (broadcast batch shape) + (3,)

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> d = so3.minus(so3.exp([0.0, 0.0, 0.5]), so3.exp([0.0, 0.0, 0.2]))
    >>> np.round(d, 15) + 0.0
    array([0. , 0. , 0.3])
    """

def approx_equal(
    R1: npt.ArrayLike,
    R2: npt.ArrayLike,
    atol: float | None = None,
    degrees: bool = False,
    check: _Check = "raise",
    out: npt.NDArray[np.bool_] | None = None,
) -> np.bool_ | npt.NDArray[np.bool_]:
    """Whether rotation matrices are equal within an angle: ``distance(R1, R2) <= atol``.

    The geodesic angle ``|log(R1^T @ R2)|`` of `distance` (Solà et al. 2018, eq. 26), so the
    test is exact down to the smallest subnormal angle and at π, for matrices of any batch
    shape (broadcasting). This is the test for matrices; `equivalent` takes rotation vectors.
    NaN or Inf in an element gives False there (NaN is never close, as in `numpy.isclose`).

    Parameters
    ----------
    R1, R2 : array_like, shape (..., 3, 3)
        Rotation matrices; batch shapes broadcast.
    atol : float, optional
        Angle tolerance, >= 0. Default 1e-8 rad for float64 (scipy's
        ``Rotation.approx_equal``) and 1e-4 rad for float32: about √eps, far above the few
        eps by which one rotation computed along two paths differs.
    degrees : bool, default False
        `atol` is in degrees (as in scipy).
    check : {"raise", "project", "none"}, default "raise"
        As for `minus`: a matrix that is not a rotation raises ``ValueError``.
    out : ndarray of bool, shape (broadcast batch shape), optional
        Where to write the result.

    Returns
    -------
    ndarray of bool, shape (broadcast batch shape)
        A numpy bool for a single pair.

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> R = so3.exp([0.1, 0.2, 0.3])
    >>> so3.approx_equal(R, so3.from_quat(so3.to_quat(R)))
    np.True_
    >>> so3.approx_equal(R, so3.exp([[0.1, 0.2, 0.3 + 1e-6], [0.1, 0.2, 0.3]]))
    array([False,  True])
    >>> so3.approx_equal(R, so3.exp([0.1, 0.2, 0.3 + 1e-6]), atol=1e-4, degrees=True)
    np.True_
    """

def distance(
    R1: npt.ArrayLike, R2: npt.ArrayLike, check: _Check = "raise", out: _Floats | None = None
) -> _Scalar:
    """Geodesic distance ``|log(R1^T @ R2)|`` in [0, π], broadcasting.

    The angle of the relative rotation, ``2 atan2(|v|, w)`` of its Shepperd quaternion (by the
    series of `log` for small |v|/w, so subnormal angles are kept): a few eps relative from
    the smallest subnormal to exactly π (no arccos of a trace, which loses half the digits
    near 0 and near π).

    Parameters
    ----------
    R1, R2 : array_like, shape (..., 3, 3)
        Rotation matrices; batch shapes broadcast.
    check : {"raise", "project", "none"}, default "raise"
        As for `minus`.
    out : ndarray, shape (broadcast batch shape), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (broadcast batch shape)
        A numpy scalar for a single pair.

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> float(so3.distance(np.eye(3), np.diag([1.0, -1.0, -1.0]))) == np.pi
    True
    >>> float(so3.distance(np.eye(3), so3.exp([1e-12, 0.0, 0.0])))
    1e-12
    """

@overload
def adjoint(R: _F32, out: _F32 | None = None) -> _F32:
    """Adjoint matrix of SO(3), ``Ad_R = R`` (Solà et al. 2018, eq. 138).

    ``R @ exp(w) @ R^T == exp(adjoint(R) @ w)``: the adjoint maps local tangent vectors to
    global ones. For SO(3) it is the rotation itself (a copy; NaN/Inf gives all NaN).

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
    out : ndarray, shape (..., 3, 3), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (..., 3, 3)

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> R = so3.exp([0.3, 0.1, -0.2])
    >>> bool(np.all(so3.adjoint(R) == R))
    True
    """

@overload
def adjoint(R: npt.ArrayLike, out: _Floats | None = None) -> _Floats: ...
def to_quat(
    R: npt.ArrayLike,
    order: _Order = "xyzw",
    canonical: bool = True,
    check: _Check = "raise",
    out: _Floats | None = None,
) -> _Floats:
    """Unit quaternions of rotation matrices (Shepperd's method, normalised).

    Largest-pivot Shepperd quaternion (no cancellation), normalised with a scaled norm:
    <= 2 eps per component. ``canonical=True``: w >= 0, and at w == 0 (a half turn) the first
    non-zero of (x, y, z) is positive — the same rule as `log`'s π tie. ``canonical=False``:
    the sign making the largest-magnitude component positive.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
    order : {"xyzw", "wxyz"}, default "xyzw"
        Component order of the result: scalar last (scipy, Eigen's coeffs) or scalar first
        (jaxlie, pytorch3d).
    canonical : bool, default True
    check : {"raise", "project", "none"}, default "raise"
        As for `log`.
    out : ndarray, shape (..., 4), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (..., 4)

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> so3.to_quat(np.diag([-1.0, 1.0, -1.0]))
    array([0., 1., 0., 0.])
    >>> so3.to_quat(np.eye(3), order="wxyz")
    array([1., 0., 0., 0.])
    """

def from_quat(q: npt.ArrayLike, order: _Order = "xyzw", out: _Floats | None = None) -> _Floats:
    """Rotation matrices of quaternions, normalised first (q and -q give the same matrix).

    ``R = I + 2w hat(v) + 2 hat(v)^2`` of q/|q| (Solà et al. 2018, eq. 115), |q| by a scaled
    norm so any finite non-zero magnitude works; orthogonal to a few eps.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Quaternions, any non-zero norm. The zero quaternion raises ``ValueError`` naming the
        index; NaN or Inf gives an all-NaN matrix.
    order : {"xyzw", "wxyz"}, default "xyzw"
        Scalar last (scipy, Eigen's coeffs) or scalar first (jaxlie, pytorch3d).
    out : ndarray, shape (..., 3, 3), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (..., 3, 3)

    Examples
    --------
    >>> from expcoords import so3
    >>> so3.from_quat([0.0, 0.0, 2.0, 0.0])
    array([[-1.,  0.,  0.],
           [ 0., -1.,  0.],
           [ 0.,  0.,  1.]])
    """

def quat_from_rotvec(
    w: npt.ArrayLike, order: _Order = "xyzw", out: _Floats | None = None
) -> _Floats:
    """Unit quaternions ``(cos(θ/2), sin(θ/2) w/θ)`` of rotation vectors, θ = |w|.

    Not canonicalised: for θ > π the scalar part is negative (the continuous lift of t·w).
    Series below θ = 1e-4 (float64) / 1e-2 (float32); any finite w.

    Parameters
    ----------
    w : array_like, shape (..., 3)
    order : {"xyzw", "wxyz"}, default "xyzw"
    out : ndarray, shape (..., 4), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (..., 4)

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> np.round(so3.quat_from_rotvec([0.0, 0.0, np.pi / 2]), 12)
    array([0.        , 0.        , 0.70710678, 0.70710678])
    """

def rotvec_from_quat(
    q: npt.ArrayLike, order: _Order = "xyzw", out: _Floats | None = None
) -> _Floats:
    """Principal rotation vectors (norm in [0, π]) of quaternions: ``log(from_quat(q))``.

    q is flipped to w >= 0 (at w == 0 `log`'s π-tie rule), then θ = 2 atan2(|v|, w) and
    w = θ v/|v| (scale-invariant: no normalisation needed).

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Quaternions, any non-zero norm; the zero quaternion raises ``ValueError``.
    order : {"xyzw", "wxyz"}, default "xyzw"
    out : ndarray, shape (..., 3), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (..., 3)

    Examples
    --------
    >>> from expcoords import so3
    >>> so3.rotvec_from_quat([0.0, -3.0, 0.0, 0.0])
    array([0.        , 3.14159265, 0.        ])
    """

def slerp(
    R1: npt.ArrayLike,
    R2: npt.ArrayLike,
    t: npt.ArrayLike,
    check: _Check = "raise",
    out: _Floats | None = None,
) -> _Floats:
    """Geodesic interpolation ``R1 @ exp(t log(R1^T @ R2))``, broadcasting over R1, R2 and t.

    Constant angular speed (``distance(R1, slerp(R1, R2, t)) == |t| distance(R1, R2)``), exact
    endpoints (t = 0 gives `R1`, t = 1 gives `R2`, bitwise), extrapolates for t outside
    [0, 1]. Near-π pairs interpolate along the exact axis of the stable `log`; at an exact
    half turn, along `log`'s sign rule.

    Parameters
    ----------
    R1, R2 : array_like, shape (..., 3, 3)
        Start and end rotations.
    t : array_like, shape (...)
        Interpolation parameters; broadcast against the batch shapes of `R1` and `R2`.
    check : {"raise", "project", "none"}, default "raise"
        As for `minus`.
    out : ndarray, shape (broadcast batch shape) + (3, 3), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (broadcast batch shape) + (3, 3)

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> R = so3.slerp(np.eye(3), so3.exp([0.0, 0.0, 1.0]), [0.0, 0.25, 1.0])
    >>> np.round(so3.log(R), 15) + 0.0
    array([[0.  , 0.  , 0.  ],
           [0.  , 0.  , 0.25],
           [0.  , 0.  , 1.  ]])
    """

def mean(
    R: npt.ArrayLike,
    weights: npt.ArrayLike | None = None,
    method: Literal["geodesic", "chordal"] = "geodesic",
    check: _Check = "raise",
    out: _Floats | None = None,
) -> _Floats:
    """Mean rotation over the axis of length N of ``R`` with shape (..., N, 3, 3).

    ``"chordal"``: the rotation nearest (Frobenius) to the weighted arithmetic mean of the
    matrices, the SVD polar factor of sum(w_i R_i) (the chordal L2 mean; equivalent to the
    quaternion-eigenvector method of Markley et al. 2007). ``"geodesic"``: the Karcher mean
    argmin sum(w_i distance(M, R_i)^2), by Gauss-Newton on the tangent space
    ``M <- M exp(sum(w_i log(M^T R_i)) / sum(w_i))`` started from the chordal mean and iterated
    to rounding level (until the update norm is <= eps, or stops decreasing below sqrt(eps), or
    after 50 steps): within a few eps of the true Karcher mean. The geodesic mean is unique when
    the samples lie within a ball of radius π/2.

    Parameters
    ----------
    R : array_like, shape (..., N, 3, 3)
        Rotations; N >= 1. A NaN/Inf rotation with non-zero weight gives a NaN mean for its
        group.
    weights : array_like, shape broadcastable to (..., N), optional
        Non-negative finite weights, not all zero (default: all 1); else ``ValueError``.
    method : {"geodesic", "chordal"}, default "geodesic"
    check : {"raise", "project", "none"}, default "raise"
        Validation of every rotation, as for `log`.
    out : ndarray, shape (..., 3, 3), optional
        Where to write the result (same dtype as the computation), as for `numpy.mean`.

    Returns
    -------
    ndarray, shape (..., 3, 3)

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> R = so3.exp([[0.0, 0.0, 0.1], [0.0, 0.0, 0.3]])
    >>> np.round(so3.log(so3.mean(R)), 14) + 0.0
    array([0. , 0. , 0.2])
    >>> np.round(so3.log(so3.mean(R, weights=[3.0, 1.0])), 14) + 0.0
    array([0.  , 0.  , 0.15])
    >>> np.round(so3.log(so3.mean(R, method="chordal")), 14) + 0.0
    array([0. , 0. , 0.2])
    """

def to_euler(
    R: npt.ArrayLike,
    seq: str,
    degrees: bool = False,
    check: _Check = "raise",
    out: _Floats | None = None,
) -> _Floats:
    """Euler angles of rotation matrices for any of the 12 sequences, intrinsic or extrinsic.

    `seq` is spelled as in scipy: upper case is intrinsic (``"ZYX"``: R = Rz(a) Ry(b) Rx(c),
    about the moving axes), lower case extrinsic (``"xyz"``: R = Rz(c) Ry(b) Rx(a), about the
    fixed axes). The Davenport angles of the coordinate axes (`to_davenport`): the direct
    quaternion method of Bernardes & Viollet (2022), scipy's algorithm. First and third angles
    in (-π, π] (a half turn reads +π, as in scipy), the second in [0, π] (proper Euler, e.g.
    ``"ZXZ"``) or [-π/2, π/2] (Tait-Bryan, e.g. ``"ZYX"``).

    Gimbal lock: only where the rotation is *exactly* at the lock (second angle exactly 0 or π,
    Tait-Bryan ±π/2) is the split of the other two a convention; there the third angle is 0,
    the first carries the rotation, and a ``UserWarning`` ("Gimbal lock detected") is issued as
    scipy does. Unlike scipy, which zeroes the third angle whenever the second is within 1e-7
    rad of the lock, all three angles are computed everywhere else, so
    ``from_euler(seq, to_euler(R, seq))`` reproduces R to a few eps at any distance from it.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
    seq : str
        Three axes from "xyz" or from "XYZ", consecutive axes different.
    degrees : bool, default False
        Return degrees instead of radians.
    check : {"raise", "project", "none"}, default "raise"
        As for `log`.
    out : ndarray, shape (..., 3), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (..., 3)
        The angles in the order of `seq`.

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> R = so3.from_euler("ZYX", [30.0, 20.0, 10.0], degrees=True)
    >>> np.round(so3.to_euler(R, "ZYX", degrees=True), 12)
    array([30., 20., 10.])
    >>> R = so3.from_euler("ZYX", [0.3, np.pi / 2 - 1e-9, 0.1])
    >>> bool(np.allclose(so3.to_euler(R, "ZYX"), [0.3, np.pi / 2 - 1e-9, 0.1], atol=1e-6))
    True
    """

def from_euler(
    seq: str, angles: npt.ArrayLike, degrees: bool = False, out: _Floats | None = None
) -> _Floats:
    """Rotation matrices of Euler angles for any of the 12 sequences, intrinsic or extrinsic.

    The product of the three elementary quaternions, then its matrix (orthogonal to a few
    eps); any finite angles. Sequences as in `to_euler` (scipy's spelling).

    Parameters
    ----------
    seq : str
        Three axes from "xyz" (extrinsic) or from "XYZ" (intrinsic), consecutive different.
    angles : array_like, shape (..., 3)
        Angles in the order of `seq`.
    degrees : bool, default False
        `angles` are in degrees.
    out : ndarray, shape (..., 3, 3), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (..., 3, 3)

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> R = so3.from_euler("xyz", [90.0, 0.0, 0.0], degrees=True)
    >>> np.round(R, 12) + 0.0
    array([[ 1.,  0.,  0.],
           [ 0.,  0., -1.],
           [ 0.,  1.,  0.]])
    """

def to_mrp(R: npt.ArrayLike, check: _Check = "raise", out: _Floats | None = None) -> _Floats:
    """Modified Rodrigues parameters ``tan(θ/4) axis`` of rotations, the shortest (norm <= 1).

    ``p = v / (|q| + w)`` of Shepperd's quaternion with w >= 0 (no cancellation). At θ = π,
    |p| = 1 and the sign follows `log`'s π-tie rule.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
    check : {"raise", "project", "none"}, default "raise"
        As for `log`.
    out : ndarray, shape (..., 3), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (..., 3)

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> so3.to_mrp(np.diag([1.0, -1.0, -1.0]))
    array([1., 0., 0.])
    """

def from_mrp(p: npt.ArrayLike, out: _Floats | None = None) -> _Floats:
    """Rotation matrices of modified Rodrigues parameters ``p = tan(θ/4) axis``.

    Any finite p: for |p| > 1 the shadow set -p/|p|^2 (the same rotation) is used first, then
    the quaternion (1 - |p|^2, 2p). NaN or Inf gives NaN.

    Parameters
    ----------
    p : array_like, shape (..., 3)
    out : ndarray, shape (..., 3, 3), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (..., 3, 3)

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> np.round(so3.log(so3.from_mrp([0.0, 0.0, np.tan(0.2)])), 15) + 0.0
    array([0. , 0. , 0.8])
    """

def to_gibbs(R: npt.ArrayLike, check: _Check = "raise", out: _Floats | None = None) -> _Floats:
    """Gibbs vectors (Cayley-Rodrigues parameters) ``tan(θ/2) axis`` of rotations.

    ``g = v / w`` of Shepperd's quaternion with w >= 0. Infinite at θ = π: each component is
    ±inf with the sign of the axis (`log`'s π-tie rule), or 0 where the axis component is 0.
    That keeps only the axis's signs: `from_gibbs` gives a half turn back only when the
    axis's non-zero components have equal magnitude (a coordinate axis, (1, 1, 0)/√2, ...);
    every θ < π round-trips. For half turns use MRP (`to_mrp`, |p| = 1 at π) or quaternions.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
    check : {"raise", "project", "none"}, default "raise"
        As for `log`.
    out : ndarray, shape (..., 3), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (..., 3)

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> so3.to_gibbs(np.diag([-1.0, 1.0, -1.0]))
    array([ 0., inf,  0.])
    """

def from_gibbs(g: npt.ArrayLike, out: _Floats | None = None) -> _Floats:
    """Rotation matrices of Gibbs vectors ``g = tan(θ/2) axis``: the matrix of the quaternion (1, g).

    Any finite g, so ``from_gibbs(to_gibbs(R))`` returns R for every θ < π. Infinite
    components are the θ = π limit: the half turn about the axis of the signs of the infinite
    components. That is R again only where R's axis has non-zero components of equal
    magnitude (tan(π/2)·axis has lost the axis: the half turn about (1, 2, 2)/3 comes back as
    the one about (1, 1, 1)/√3); use MRP (`from_mrp`) or quaternions for half turns. NaN gives
    NaN.

    Parameters
    ----------
    g : array_like, shape (..., 3)
    out : ndarray, shape (..., 3, 3), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (..., 3, 3)

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> so3.from_gibbs([0.0, 0.0, np.inf])
    array([[-1.,  0.,  0.],
           [ 0., -1.,  0.],
           [ 0.,  0.,  1.]])
    """

def random(
    shape: int | tuple[int, ...] = (),
    rng: int | np.random.Generator | None = None,
    dtype: npt.DTypeLike = ...,
) -> _Floats:
    """Rotations drawn uniformly (Haar measure) from SO(3).

    A 4-D standard normal vector is uniform in direction, so its normalised quaternion is
    uniform on S^3 and its rotation uniform on SO(3) (Shoemake 1992; Marsaglia 1972): the
    angle θ has density (1 - cos θ)/π on [0, π] and the axis is uniform on the sphere. The
    Gaussians come from numpy's Generator; the conversion is `from_quat` (Rust).

    Parameters
    ----------
    shape : int or tuple of int, default ()
        Batch shape of the result.
    rng : int, numpy.random.Generator or None, default None
        Seed or Generator (``numpy.random.default_rng(rng)``); the same seed gives the same
        rotations.
    dtype : float32 or float64, default float64
        The Gaussians are drawn in float64 and rounded to `dtype` before normalisation.

    Returns
    -------
    ndarray, shape shape + (3, 3)

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> R = so3.random((2, 5), rng=0)
    >>> R.shape
    (2, 5, 3, 3)
    >>> bool(np.all(so3.is_rotation(R)))
    True
    >>> bool(np.all(so3.random(3, rng=7) == so3.random(3, rng=7)))
    True
    """

def from_scipy(rot: Any) -> _Floats:
    """Rotation matrices of a ``scipy.spatial.transform.Rotation``.

    Through scipy's quaternion (``rot.as_quat()``, scalar last), converted by `from_quat`.
    scipy is not a dependency of expcoords; only an object of it is needed here.

    Parameters
    ----------
    rot : scipy.spatial.transform.Rotation
        A single rotation or a stack.

    Returns
    -------
    ndarray, shape rot's shape + (3, 3)
        float64.

    Examples
    --------
    >>> import numpy as np
    >>> from scipy.spatial.transform import Rotation
    >>> from expcoords import so3
    >>> R = so3.from_scipy(Rotation.from_rotvec([0.0, 0.0, 0.5]))
    >>> bool(np.allclose(R, so3.exp([0.0, 0.0, 0.5]), atol=1e-15))
    True
    """

def to_scipy(R: npt.ArrayLike, check: str = "raise") -> Any:
    """A ``scipy.spatial.transform.Rotation`` of rotation matrices (scipy imported here).

    Through `to_quat` (Shepperd, canonical), so half turns keep `log`'s sign rule. Requires
    scipy; expcoords itself does not depend on it.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
    check : {"raise", "project", "none"}, default "raise"
        As for `log`.

    Returns
    -------
    scipy.spatial.transform.Rotation
        A single rotation for shape (3, 3), else a stack of R's batch shape.

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> rot = so3.to_scipy(so3.exp([0.0, 0.0, 0.5]))
    >>> np.round(rot.as_rotvec(), 15) + 0.0
    array([0. , 0. , 0.5])
    """

def identity(
    shape: int | tuple[int, ...] | None = None, dtype: npt.DTypeLike | None = None
) -> _Floats:
    """Identity rotations, ``numpy.eye(3)`` of batch shape `shape` (scipy's ``Rotation.identity``).

    Parameters
    ----------
    shape : int or tuple of int, default ()
        Batch shape of the result.
    dtype : float32 or float64, default float64

    Returns
    -------
    ndarray, shape shape + (3, 3)

    Examples
    --------
    >>> from expcoords import so3
    >>> so3.identity()
    array([[1., 0., 0.],
           [0., 1., 0.],
           [0., 0., 1.]])
    >>> so3.identity((2, 5), dtype="float32").shape
    (2, 5, 3, 3)
    """

def magnitude(R: npt.ArrayLike, check: _Check = "raise", out: _Floats | None = None) -> _Scalar:
    """Rotation angles ``|log(R)|`` in [0, π] (scipy's ``Rotation.magnitude``).

    ``2 atan2(|v|, w)`` of the Shepperd quaternion (no arccos of the trace, which loses half
    the digits near 0 and π); below `log`'s series switch (|v|/w < 1e-4 float64, 1e-2
    float32) the series ``(2|v|/w)(1 - (|v|/w)^2/3)``, exact down to subnormal angles: the
    formula of `distance` (``magnitude(R) == distance(identity(), R)`` bitwise).
    Accuracy: <= 2 eps relative from the smallest angle to exactly π.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
    check : {"raise", "project", "none"}, default "raise"
        As for `log`.
    out : ndarray, shape (...), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (...)
        A numpy scalar for a single rotation; NaN for NaN/Inf input.

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> float(so3.magnitude(so3.exp([1e-300, 0.0, 0.0])))
    1e-300
    >>> float(so3.magnitude(np.diag([1.0, -1.0, -1.0]))) == np.pi
    True
    """

@overload
def align_vectors(
    a: npt.ArrayLike,
    b: npt.ArrayLike,
    weights: npt.ArrayLike | None = None,
    return_sensitivity: Literal[False] = False,
    out: tuple[_Floats | None, _Floats | None] | None = None,
) -> tuple[_Floats, _Scalar]:
    """The rotations that best align vector sets, Wahba's problem (scipy's ``Rotation.align_vectors``).

    R minimises ``sum_i w_i |a_i - R b_i|^2`` for each problem of the batch (vectors
    ``(..., N, 3)``, many problems in one call, in parallel). General case (Kabsch; Markley 1988):
    ``B = sum_i w_i a_i b_i^T = U S V^T`` and ``R = U diag(1, 1, det(U V^T)) V^T``, the nearest
    rotation to B: for well-conditioned B (det B >= 1e-3 (|B|_F/√3)^3) the scaled Newton polar
    iteration, otherwise a one-sided Jacobi SVD whose third singular vectors are cross products,
    so rank 2 (coplanar vectors) is as exact as rank 3. Inputs are scaled by powers of two (no
    overflow). Measured against a 50-digit oracle: exactly rotated data within 1.5 eps
    (coplanar 2.4 eps; scipy 1.17: ~23 eps), noisy data 1.4 eps.

    As scipy documents: a single pair, or one infinite weight (the *primary* pair), gives the
    shortest-arc rotation taking the primary b to a, then the rotation about a that best aligns
    the others. B of numerical rank <= 1 (sigma_1 + |sigma_2| <= 8 eps sum w_i |a_i||b_i|:
    collinear vectors, all weights 0) gives the shortest arc between the dominant singular
    vectors and a ``UserWarning`` ("Optimal rotation is not uniquely or poorly defined").

    Parameters
    ----------
    a, b : array_like, shape (..., N, 3) or (3,)
        The vectors in the two frames (R maps `b` onto `a`); batch shapes broadcast, N must
        agree. Their lengths weight them too.
    weights : array_like, shape (..., N), optional
        Non-negative weights (default 1), at most one +inf per problem; broadcast to the batch
        of the problems (they do not add batch axes).
    return_sensitivity : bool, default False
        Also return Markley's sensitivity matrix ``mean(w)/zeta (kappa I + B B^T)`` (scipy's
        definition; all +inf when the rotation is unconstrained about an axis); not defined
        for a single pair or an infinite weight (``ValueError``).
    out : tuple of ndarray, optional
        Where to write ``(R, rssd)`` (``(R, rssd, sensitivity)`` with `return_sensitivity`):
        an array of the result's dtype and shape or None (a new array) each, as numpy's ufuncs
        take ``out=``.

    Returns
    -------
    R : ndarray, shape (...) + (3, 3)
    rssd : ndarray, shape (...)
        ``sqrt(sum_i w_i |a_i - R b_i|^2)`` without the primary pair, from the residuals (exact
        data gives ~eps |a|, not ~sqrt(eps) |a|).
    sensitivity : ndarray, shape (...) + (3, 3)
        Only with ``return_sensitivity=True``.

    NaN/Inf in a problem's vectors or a NaN weight give NaN for that problem. ``ValueError``
    naming the argument and the problem: shapes, negative weights, two infinite weights, a
    zero primary vector.

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> R0 = so3.exp([0.3, -0.2, 1.0])
    >>> b = np.array([[1.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.5, 0.5, 0.5]])
    >>> R, rssd = so3.align_vectors(so3.act(R0, b), b)
    >>> bool(np.allclose(R, R0, rtol=0, atol=1e-15)), bool(rssd < 1e-15)
    (True, True)
    >>> R, rssd = so3.align_vectors([0.0, 1.0, 0.0], [1.0, 0.0, 0.0])  # one pair
    >>> np.round(R, 12) + 0.0
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    """

@overload
def align_vectors(
    a: npt.ArrayLike,
    b: npt.ArrayLike,
    weights: npt.ArrayLike | None,
    return_sensitivity: Literal[True],
    out: tuple[_Floats | None, _Floats | None, _Floats | None] | None = None,
) -> tuple[_Floats, _Scalar, _Floats]: ...
@overload
def align_vectors(
    a: npt.ArrayLike,
    b: npt.ArrayLike,
    weights: npt.ArrayLike | None = None,
    *,
    return_sensitivity: Literal[True],
    out: tuple[_Floats | None, _Floats | None, _Floats | None] | None = None,
) -> tuple[_Floats, _Scalar, _Floats]: ...
def from_davenport(
    axes: npt.ArrayLike,
    order: Literal["extrinsic", "intrinsic", "e", "i"],
    angles: npt.ArrayLike,
    degrees: bool = False,
    out: _Floats | None = None,
) -> _Floats:
    """Rotation matrices of Davenport angles about 1 to 3 axes (scipy's ``Rotation.from_davenport``).

    Davenport angles generalise the Euler angles to any axes whose middle one is orthogonal to
    the others (within 1e-7 float64 / 1e-6 float32 after normalisation). Extrinsic (fixed axes):
    ``R = exp(a3 n3) exp(a2 n2) exp(a1 n1)``; intrinsic (moving axes):
    ``R = exp(a1 n1) exp(a2 n2) exp(a3 n3)``. The product of the elementary quaternions, then its
    matrix (orthogonal to a few eps). With the coordinate axes this is `from_euler`.

    Parameters
    ----------
    axes : array_like, shape (3,), (k, 3) or (..., k, 3), k = 1, 2 or 3
        The axes (any non-zero length; normalised), in the order of the angles; a batch of
        axis sets broadcasts against the angles.
    order : {"extrinsic", "intrinsic"} (or "e", "i")
    angles : array_like, shape (..., k)
        Angles in the order of `axes`; a single axis of shape (3,) also takes scalar angles.
    degrees : bool, default False
        `angles` are in degrees.
    out : ndarray, shape (..., 3, 3), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (broadcast batch shape) + (3, 3)
        NaN for NaN/Inf angles; ``ValueError`` naming `axes` for axes that are zero, not finite
        or not orthogonal to the middle one.

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> axes = [[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]]
    >>> R = so3.from_davenport(axes, "intrinsic", [0.3, 0.2, 0.1])
    >>> bool(np.allclose(R, so3.from_euler("ZYX", [0.3, 0.2, 0.1]), atol=1e-15))
    True
    >>> np.round(so3.from_davenport([0.0, 0.0, 1.0], "e", 90.0, degrees=True), 12) + 0.0
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    """

def to_davenport(
    R: npt.ArrayLike,
    axes: npt.ArrayLike,
    order: Literal["extrinsic", "intrinsic", "e", "i"],
    degrees: bool = False,
    check: _Check = "raise",
    out: _Floats | None = None,
) -> _Floats:
    """Davenport angles of rotation matrices about three axes (scipy's ``Rotation.as_davenport``).

    The direct quaternion method of Bernardes & Viollet (2022) (scipy's algorithm) on the
    Shepperd quaternion, with scaled norms and atan2 only (no acos). The first and third
    angles are in (-π, π]; the middle one in [-λ, π - λ] for the angle λ between the first and
    third axes about the middle one (Euler axes: [0, π] proper, [-π/2, π/2] Tait-Bryan).

    Gimbal lock: only where the rotation is *exactly* at the lock is the split of the first and
    third angles a convention; there the third angle is 0, the first carries the rotation, and
    a ``UserWarning`` ("Gimbal lock detected") is issued as scipy does. Everywhere else all
    three angles are computed (scipy zeroes the third angle within 1e-7 rad of the lock), so
    ``from_davenport(axes, order, to_davenport(R, axes, order))`` reproduces R to a few eps at
    any distance from the lock.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
    axes : array_like, shape (..., 3, 3)
        Three axes (any non-zero length; the middle one orthogonal to the others), in the order
        of the angles; batch shapes broadcast with `R`.
    order : {"extrinsic", "intrinsic"} (or "e", "i")
    degrees : bool, default False
        Return degrees instead of radians.
    check : {"raise", "project", "none"}, default "raise"
        As for `log`.
    out : ndarray, shape (..., 3), optional
        Where to write the result (same dtype as the computation).

    Returns
    -------
    ndarray, shape (broadcast batch shape) + (3,)

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> s = np.sqrt(0.5)
    >>> axes = [[s, s, 0.0], [0.0, 0.0, 1.0], [s, -s, 0.0]]
    >>> R = so3.from_davenport(axes, "e", [0.1, -0.2, 0.3])
    >>> np.round(so3.to_davenport(R, axes, "e"), 12)
    array([ 0.1, -0.2,  0.3])
    """

def create_group(group: str, axis: Literal["X", "Y", "Z"] = "Z") -> _Floats:
    """The elements of a rotation point group in scipy's order (``Rotation.create_group``).

    Cn: the n rotations by 2πk/n about the main axis; Dn: Cn followed by the n half turns about
    the axes perpendicular to it; T (12), O (24), I (60): the rotations of the tetrahedron
    with vertices (±1, ±1, ±1) of even parity, of the cube [-1, 1]^3 and of the icosahedron
    with vertices the cyclic permutations of (0, ±1, ±φ). Same elements in the same order as
    scipy, so the indices of `reduce` agree. sin/cos of πk/n are reduced exactly to [0, π/4]
    first: half and quarter turns are exact, every entry within 1 ulp.

    Parameters
    ----------
    group : str
        ``"I"``, ``"O"``, ``"T"``, ``"Cn"`` or ``"Dn"`` with n >= 1.
    axis : {"X", "Y", "Z"}, default "Z"
        The main axis of Cn and Dn (ignored by T, O and I).

    Returns
    -------
    ndarray, shape (order, 3, 3)
        float64.

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> so3.create_group("O").shape
    (24, 3, 3)
    >>> so3.create_group("C2", axis="X")[1]
    array([[ 1.,  0.,  0.],
           [ 0., -1.,  0.],
           [ 0.,  0., -1.]])
    """

@overload
def reduce(
    R: npt.ArrayLike,
    left: npt.ArrayLike | None = None,
    right: npt.ArrayLike | None = None,
    return_indices: Literal[False] = False,
    check: _Check = "raise",
    out: _Floats | None = None,
) -> _Floats:
    """Reduction of rotations by symmetry groups (scipy's ``Rotation.reduce``).

    Of the rotations ``l_i @ R @ r_k`` (l_i in `left`, r_k in `right`; a missing group is the
    identity) the one of the smallest angle, i.e. the largest |scalar part| of the quaternion
    product ``q(l_i) ⊗ q(R) ⊗ q(r_k)``; the first maximum in the order i·len(right) + k wins, as
    in scipy, so the indices agree. The result is the product of the matrices themselves (group
    elements with entries 0, ±1 permute and negate the entries of R exactly).

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
    left, right : array_like, shape (N, 3, 3) or (3, 3), optional
        Symmetry groups (e.g. from `create_group`) applied on the left and on the right.
    return_indices : bool, default False
        Also return the indices of the chosen left and right elements.
    check : {"raise", "project", "none"}, default "raise"
        Validation of `R` and of the group elements, as for `log`.
    out : ndarray, or tuple of ndarray and None, optional
        Where to write the result (same dtype as the computation); with
        ``return_indices=True`` a tuple of three (an array or None each, as numpy's ufuncs take
        ``out=``), None for a group that is not given.

    Returns
    -------
    reduced : ndarray, shape (..., 3, 3)
    left_best, right_best : ndarray of int64, shape (...), or None
        Only with ``return_indices=True``; None for a group that is not given. NaN/Inf rotations
        give a NaN result and index 0.

    Examples
    --------
    >>> import numpy as np
    >>> from expcoords import so3
    >>> R = so3.exp([0.0, 0.0, 1.5])  # 86° about z: 4° from a quarter turn
    >>> reduced, i, k = so3.reduce(R, so3.create_group("O"), return_indices=True)
    >>> round(float(so3.magnitude(reduced)), 12), int(i), k
    (0.070796326795, 15, None)
    """

@overload
def reduce(
    R: npt.ArrayLike,
    left: npt.ArrayLike | None,
    right: npt.ArrayLike | None,
    return_indices: Literal[True],
    check: _Check = "raise",
    out: _ReduceOut | None = None,
) -> tuple[_Floats, npt.NDArray[np.int64] | None, npt.NDArray[np.int64] | None]: ...
@overload
def reduce(
    R: npt.ArrayLike,
    left: npt.ArrayLike | None = None,
    right: npt.ArrayLike | None = None,
    *,
    return_indices: Literal[True],
    check: _Check = "raise",
    out: _ReduceOut | None = None,
) -> tuple[_Floats, npt.NDArray[np.int64] | None, npt.NDArray[np.int64] | None]: ...
