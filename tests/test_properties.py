"""Hypothesis properties of expcoords.so3: the facts of the seed lecture (MLS §2.2).

hat/vee and so(3) as a vector space, the cross product, Lemma 2.3, Prop 2.4 (exp lands in SO(3)
for any finite w), Prop 2.5 (log inverts exp), the non-uniqueness of exponential coordinates,
Euler's theorem (axis_angle / from_axis_angle), plus the library's own contracts: log lands in
the closed ball |w| <= π, finite in -> finite out, batch == scalar bitwise.

Inputs come from tests/strategies.py, biased toward tiny angles (down to subnormal), near π,
exactly π, near 2π and huge angles. Every test is derandomized (deterministic in CI).
Tolerances are in units of eps = 2^-52 (eps32 = 2^-23) and, where rounding of the *input*
matters, include the conditioning of the problem, never more.
"""

from __future__ import annotations

import itertools
import math
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from expcoords import so3

try:  # tests/ may or may not be a package
    from . import strategies as S
except ImportError:
    import strategies as S

EPS = S.EPS
EPS32 = S.EPS32
PI = S.PI
TINY_ABS = 8 * S.SUBNORMAL_MIN  # absolute floor: a few subnormal ulps
SETTINGS = S.PROPERTY_SETTINGS

pytestmark = pytest.mark.filterwarnings("error")


def norm(v: np.ndarray) -> float:
    return S.vector_norm(np.asarray(v, dtype=np.float64))


def max_abs_diff(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.max(np.abs(np.asarray(a, np.float64) - np.asarray(b, np.float64))))


def bitwise_equal(a: object, b: object) -> bool:
    a, b = np.asarray(a), np.asarray(b)
    return a.dtype == b.dtype and a.shape == b.shape and a.tobytes() == b.tobytes()


def other_branch(w: np.ndarray) -> np.ndarray:
    """The log on the other side of the cut: -(2π − θ)·u, for θ near π."""
    theta = norm(w)
    return w * (1.0 - 2.0 * PI / theta)


# ============================================================================================
# so(3) as a vector space; hat and the cross product


@SETTINGS
@given(v=S.moderate_vectors(1e300), w=S.moderate_vectors(1e300), c=st.floats(-4.0, 4.0))
def test_hat_is_linear_exactly(v, w, c):
    """Seed: so(3) is a real vector space, hat(v + w) = hat(v) + hat(w) (and hat(cv) = c hat(v)).
    hat only moves and negates entries, so these hold exactly in floating point."""
    np.testing.assert_array_equal(so3.hat(v + w), so3.hat(v) + so3.hat(w))
    np.testing.assert_array_equal(so3.hat(c * v), c * so3.hat(v))
    H = so3.hat(v)
    np.testing.assert_array_equal(H.T, -H)  # skew-symmetric, exactly
    np.testing.assert_array_equal(np.diag(H), np.zeros(3))


@SETTINGS
@given(
    v=S.rotation_vectors32().filter(lambda x: np.max(np.abs(x)) < 1e37),
    w=S.rotation_vectors32().filter(lambda x: np.max(np.abs(x)) < 1e37),
)
def test_hat_is_linear_exactly_float32(v, w):
    out = so3.hat(v + w)
    assert out.dtype == np.float32
    np.testing.assert_array_equal(out, so3.hat(v) + so3.hat(w))


def _exact_cross(a: np.ndarray, b: np.ndarray) -> list[Fraction]:
    A = [Fraction(float(x)) for x in a]
    B = [Fraction(float(x)) for x in b]
    return [A[1] * B[2] - A[2] * B[1], A[2] * B[0] - A[0] * B[2], A[0] * B[1] - A[1] * B[0]]


@SETTINGS
@given(a=S.moderate_vectors(1e150), b=S.moderate_vectors(1e150))
def test_hat_is_the_cross_product(a, b):
    """Seed: hat(a) b = a × b, against the exact rational cross product of the float inputs.
    The only error allowed is the rounding of the 2-term dot product, per component."""
    got = so3.hat(a) @ b
    exact = _exact_cross(a, b)
    pairs = [(1, 2), (2, 0), (0, 1)]
    for i, (j, k) in enumerate(pairs):
        scale = abs(float(a[j]) * float(b[k])) + abs(float(a[k]) * float(b[j]))
        err = abs(Fraction(float(got[i])) - exact[i])
        assert err <= 2 * EPS * scale + TINY_ABS, (i, a, b, float(got[i]), float(exact[i]))
    np.testing.assert_allclose(
        got, np.cross(a, b), rtol=0, atol=4 * EPS * (norm(a) * norm(b)) + TINY_ABS
    )


@SETTINGS
@given(a=S.moderate_vectors(1e90))
def test_lemma_2_3(a):
    """Lemma 2.3: hat(a)² = a aᵀ − |a|² I and hat(a)³ = −|a|² hat(a), relative to |a|², |a|³
    (the right-hand sides computed exactly in rationals from the float a)."""
    H = so3.hat(a)
    A = [Fraction(float(x)) for x in a]
    n2 = sum(x * x for x in A)
    H2 = H @ H
    H3 = H2 @ H
    rhs2 = [[A[i] * A[j] - (n2 if i == j else 0) for j in range(3)] for i in range(3)]
    err2 = max(abs(Fraction(float(H2[i, j])) - rhs2[i][j]) for i in range(3) for j in range(3))
    assert float(err2) <= 8 * EPS * float(n2) + TINY_ABS, (a, H2)
    Hx = S.exact_matrix(H)
    rhs3 = [[-n2 * Hx[i][j] for j in range(3)] for i in range(3)]
    err3 = max(abs(Fraction(float(H3[i, j])) - rhs3[i][j]) for i in range(3) for j in range(3))
    assert float(err3) <= 16 * EPS * float(n2) * norm(a) + TINY_ABS, (a, H3)


@SETTINGS
@given(w=S.rotation_vectors())
def test_vee_inverts_hat_exactly(w):
    """vee(hat(w)) == w bitwise for every finite w (spec: exact for exact skew input), including
    |w| near DBL_MAX where (S21 − S12)/2 computed naively overflows."""
    S_ = so3.hat(w)
    back = so3.vee(S_)
    assert np.all(np.isfinite(back)), (w, back)
    np.testing.assert_array_equal(back, w)


# ============================================================================================
# Prop 2.4: exp(w) is in SO(3), for any finite w


@SETTINGS
@given(w=S.rotation_vectors())
def test_prop_2_4_exp_is_a_rotation(w):
    R = so3.exp(w)
    assert R.shape == (3, 3) and R.dtype == np.float64
    assert np.all(np.isfinite(R)), (w, R)
    defect, det_err = S.exact_orthogonality(R)
    assert defect <= 8 * EPS, (w, defect / EPS)
    assert det_err <= 8 * EPS, (w, det_err / EPS)
    assert so3.is_rotation(R)


@SETTINGS
@given(w=S.rotation_vectors32())
def test_prop_2_4_exp_is_a_rotation_float32(w):
    R = so3.exp(w)
    assert R.dtype == np.float32
    assert np.all(np.isfinite(R)), (w, R)
    defect, det_err = S.exact_orthogonality(R)
    assert defect <= 8 * EPS32, (w, defect / EPS32)
    assert det_err <= 8 * EPS32, (w, det_err / EPS32)


@SETTINGS
@given(w=S.rotation_vectors())
def test_exp_minus_w_is_the_transpose_bitwise(w):
    """Seed, proof of Prop 2.4: exp(−w) = exp(w)⁻¹ = exp(w)ᵀ — bitwise for a symmetric algorithm."""
    assert bitwise_equal(so3.exp(-w), so3.exp(w).T), w


@SETTINGS
@given(w=S.rotation_vectors32())
def test_exp_minus_w_is_the_transpose_bitwise_float32(w):
    assert bitwise_equal(so3.exp(-w), so3.exp(w).T), w


# ============================================================================================
# Prop 2.5: log inverts exp


@SETTINGS
@given(w=S.canonical_rotation_vectors())
def test_prop_2_5_log_inverts_exp_in_the_canonical_range(w):
    """log(exp(w)) == w to a few eps relative for |w| <= π. Within 1e-12 of π, rounding R may
    carry it across the cut; then the other log −(2π − θ)u is equally right."""
    theta = norm(w)
    got = so3.log(so3.exp(w))
    err = norm(got - w)
    if PI - theta < 1e-12:
        err = min(err, norm(got - other_branch(w)))
    assert err <= 4 * EPS * theta + TINY_ABS, (w, got, err / max(theta, 1e-300) / EPS)


@SETTINGS
@given(w=S.rotation_vectors())
def test_prop_2_5_exp_of_log_is_the_identity_on_so3(w):
    """exp(log(R)) == R within 8 eps for any R = exp(w), w anywhere (incl. huge)."""
    R = so3.exp(w)
    back = so3.exp(so3.log(R))
    assert max_abs_diff(back, R) <= 8 * EPS, (w, max_abs_diff(back, R) / EPS)


@SETTINGS
@given(w=S.rotation_vectors32())
def test_prop_2_5_exp_of_log_float32(w):
    R = so3.exp(w)
    lw = so3.log(R)
    assert lw.dtype == np.float32
    back = so3.exp(lw)
    assert max_abs_diff(back, R) <= 8 * EPS32, (w, max_abs_diff(back, R) / EPS32)


@SETTINGS
@given(w=S.canonical_rotation_vectors32())
def test_prop_2_5_log_inverts_exp_float32(w):
    w64 = w.astype(np.float64)
    theta = norm(w64)
    got = so3.log(so3.exp(w)).astype(np.float64)
    err = norm(got - w64)
    if PI - theta < 1e-5:  # float32 rounding of R can cross the cut
        err = min(err, norm(got - other_branch(w64)))
    assert err <= 8 * EPS32 * theta + 1e-44, (w, got, err / max(theta, 1e-45) / EPS32)


@SETTINGS
@given(w=S.rotation_vectors())
def test_log_lands_in_the_closed_ball(w):
    """Principal coordinates: |log R| <= π (1 + 2 eps) for every rotation."""
    lw = so3.log(so3.exp(w))
    assert np.all(np.isfinite(lw))
    assert norm(lw) <= PI * (1 + 2 * EPS), (w, lw, norm(lw))


@SETTINGS
@given(m=S.finite_matrices(1e300))
def test_log_of_projected_matrix_lands_in_the_closed_ball(m):
    lw = so3.log(m, check="project")
    assert np.all(np.isfinite(lw)), (m, lw)
    assert norm(lw) <= PI * (1 + 2 * EPS), (m, lw)


# ============================================================================================
# non-uniqueness (seed: θ' = θ ± 2πk, and ω' = −ω, θ' = 2π − θ give the same rotation)

PERIODIC_ANGLES = st.one_of(
    S.angles(("zero", "tiny", "generic", "near_pi", "pi", "near_2pi")), st.floats(-1e4, 1e4)
)


@SETTINGS
@given(u=S.unit_axes(), theta=PERIODIC_ANGLES, k=st.integers(-3, 3))
def test_exp_is_2pi_periodic(u, theta, k):
    shifted = theta + 2 * PI * k
    tol = 8 * EPS + 4 * (abs(theta) + 2 * PI * abs(k)) * EPS  # rounding of θ + 2πk and of θu
    d = max_abs_diff(so3.exp(shifted * u), so3.exp(theta * u))
    assert d <= tol, (u, theta, k, d / EPS)


@SETTINGS
@given(u=S.unit_axes(), theta=PERIODIC_ANGLES)
def test_exp_reversed_axis_complementary_angle(u, theta):
    tol = 8 * EPS + 4 * (abs(theta) + 2 * PI) * EPS
    d = max_abs_diff(so3.exp(-(2 * PI - theta) * u), so3.exp(theta * u))
    assert d <= tol, (u, theta, d / EPS)


@SETTINGS
@given(w=S.rotation_vectors(), k=st.integers(-3, 3))
def test_log_branch_gives_every_log(w, k):
    """Seed, Prop 2.5: θ' = θ + 2πk. log_branch(R, k) has length |θ + 2πk|, is a log of R
    (exp maps it back, within its conditioning), is recognised by `equivalent`, and is its own
    nearest log; k = 0 is `log` bitwise."""
    R = so3.exp(w)
    lw = so3.log(R)
    theta = norm(lw)
    v = so3.log_branch(R, k)
    assert v.shape == (3,) and np.all(np.isfinite(v))
    if k == 0:
        assert bitwise_equal(v, lw)
    length = abs(theta + 2 * PI * k)
    assert abs(norm(v) - length) <= 4 * EPS * length + TINY_ABS, (w, k, v, length)
    tol = 8 * EPS + 4 * (theta + 2 * PI * abs(k)) * EPS
    assert max_abs_diff(so3.exp(v), R) <= tol, (w, k, max_abs_diff(so3.exp(v), R) / EPS)
    assert so3.equivalent(v, lw), (w, k, v, lw)
    near = so3.log_near(R, v)
    assert norm(near - v) <= 4 * EPS * norm(v) + TINY_ABS, (w, k, v, near)


@SETTINGS
@given(
    u=S.unit_axes(),
    step=st.floats(-3.0, 3.0),
    start=st.floats(-10.0, 10.0),
    n=st.integers(2, 12),
)
def test_unwrap_recovers_a_continuous_spin(u, step, start, n):
    """A spin w_t = (start + t·step)·u moving less than π per sample is recovered from its
    principal logs (shifted by the branch 2πj·u the first principal log sits on), up to the
    conditioning of the axis where a sample is near the identity."""
    angles = start + step * np.arange(n)
    w = angles[:, None] * u
    raw = so3.log(so3.exp(w))
    got = so3.unwrap(raw)
    assert got.shape == w.shape and np.all(np.isfinite(got))
    assert bitwise_equal(got[0], raw[0])  # the first vector is kept
    j0 = round((float(raw[0] @ u) - start) / (2 * PI))
    shifted = angles + 2 * PI * j0
    expected = shifted[:, None] * u
    theta = np.array([norm(r) for r in raw])
    err = np.linalg.norm(got - expected, axis=-1)
    tol = 16 * EPS * (1 + np.abs(angles)) * (1 + np.abs(shifted) / np.maximum(theta, 1e-300))
    assert np.all(err <= tol), (u, step, start, n, err / EPS, tol / EPS)


# ============================================================================================
# Euler's theorem: axis_angle and from_axis_angle


@SETTINGS
@given(w=S.rotation_vectors())
def test_euler_theorem_axis_angle_round_trip(w):
    R = so3.exp(w)
    axis, angle = so3.axis_angle(R)
    assert axis.shape == (3,) and axis.dtype == np.float64
    assert isinstance(angle, np.floating) and angle.dtype == np.float64
    assert 0.0 <= angle <= PI, (w, angle)
    if angle == 0.0:
        np.testing.assert_array_equal(axis, [1.0, 0.0, 0.0])  # documented axis at θ = 0
    else:
        assert abs(norm(axis) - 1.0) <= 4 * EPS, (w, axis)
    back = so3.from_axis_angle(axis, angle)
    assert max_abs_diff(back, R) <= 8 * EPS, (w, max_abs_diff(back, R) / EPS)
    lw = so3.log(R)
    assert norm(axis * angle - lw) <= 4 * EPS * norm(lw) + TINY_ABS, (w, axis, angle, lw)


@SETTINGS
@given(
    axis=S.raw_vectors().filter(lambda v: np.any(v != 0)),
    angle=st.floats(allow_nan=False, allow_infinity=False),
)
def test_from_axis_angle_any_finite_input_is_a_rotation(axis, angle):
    """The axis is normalised without overflow/underflow (|axis| up to DBL_MAX·√3 or subnormal);
    any finite angle gives a finite rotation equal to exp(angle · axis/|axis|)."""
    R = so3.from_axis_angle(axis, angle)
    assert np.all(np.isfinite(R)), (axis, angle, R)
    defect, det_err = S.exact_orthogonality(R)
    assert defect <= 8 * EPS and det_err <= 8 * EPS, (axis, angle, defect / EPS, det_err / EPS)
    m = np.max(np.abs(axis))
    u = (axis / m) / norm(axis / m)
    tol = 8 * EPS + 4 * abs(angle) * EPS
    assert max_abs_diff(R, so3.exp(angle * u)) <= tol, (axis, angle)


# ============================================================================================
# the θ = π sign rule on exact half turns (exhaustive)

_HALF_TURN_AXES = [np.array(a, dtype=np.float64) for a in np.eye(3)] + [
    np.array(a, dtype=np.float64)
    for a in [(1, 1, 0), (1, -1, 0), (1, 0, 1), (1, 0, -1), (0, 1, 1), (0, 1, -1)]
]


@pytest.mark.parametrize("dtype", [np.float64, np.float32])
@pytest.mark.parametrize("a", _HALF_TURN_AXES, ids=lambda a: str(a.astype(int).tolist()))
def test_exact_half_turn_sign_rule(a, dtype):
    """R = 2 a aᵀ/|a|² − I is exactly representable; both ±π a/|a| are logs. The result must
    have its first non-zero component positive, exact zeros where a has zeros, the same signs in
    float32 and float64, and batch == scalar."""
    n2 = float(a @ a)
    R = (2.0 * np.outer(a, a) / n2 - np.eye(3)).astype(dtype)
    expected = PI * a / math.sqrt(n2)  # first non-zero component of a is +1
    eps = EPS if dtype == np.float64 else EPS32
    lw = so3.log(R)
    assert lw.dtype == dtype
    np.testing.assert_array_equal(np.sign(lw), np.sign(expected), err_msg=str(lw))
    assert norm(lw - expected) <= 2 * eps * PI, (R, lw)
    assert bitwise_equal(so3.log(R.copy()), lw)  # deterministic
    batch = np.stack([R, np.eye(3, dtype=dtype), R])
    lb = so3.log(batch)
    assert bitwise_equal(lb[0], so3.log(R)) and bitwise_equal(lb[2], so3.log(R))
    axis, angle = so3.axis_angle(R)
    # float64 π is below the true π, so the angle is at most float π; the float32 nearest π is
    # above it, so there only closeness is asked.
    upper = PI if dtype == np.float64 else PI * (1 + 2 * eps)
    assert PI * (1 - 2 * eps) <= angle <= upper, angle
    np.testing.assert_array_equal(np.sign(axis), np.sign(expected))
    assert max_abs_diff(so3.exp(so3.log(R)), R) <= 8 * eps


def _sign_ruled(v: np.ndarray) -> np.ndarray:
    nz = np.flatnonzero(v)
    return -v if nz.size and v[nz[0]] < 0 else v


@SETTINGS
@given(u=S.unit_axes())
def test_pi_tie_sign_rule_on_symmetric_half_turns(u):
    """R = 2uuᵀ − I, rounded, stays exactly symmetric: its skew part is exactly 0, so θ = π and
    ±πu are equally valid. The returned log must have its first non-zero component positive
    (whatever the magnitude of that component, e.g. u = (1e-300, 0, −1)), the same signs in
    float32, in a batch, and in axis_angle."""
    R = 2.0 * np.outer(u, u) - np.eye(3)
    assert np.array_equal(R, R.T)
    expected = PI * _sign_ruled(u)
    lw = so3.log(R)
    nz = np.flatnonzero(lw)
    assert nz.size and lw[nz[0]] > 0, (u, lw)
    assert norm(lw - expected) <= 8 * EPS * PI, (u, lw, expected)
    axis, angle = so3.axis_angle(R)
    assert PI * (1 - 2 * EPS) <= angle <= PI, (u, angle)
    assert bitwise_equal(np.sign(axis), np.sign(lw)), (u, axis, lw)
    assert bitwise_equal(so3.log(np.stack([np.eye(3), R]))[1], lw)
    R32 = R.astype(np.float32)
    u32 = u.astype(np.float32).astype(np.float64)
    if np.array_equal(np.flatnonzero(u32), np.flatnonzero(u)):  # no component flushed to 0
        l32 = so3.log(R32)
        nz32 = np.flatnonzero(l32)
        assert nz32.size and l32[nz32[0]] > 0, (u, l32)
        if np.min(np.abs(u[u != 0])) > 1e-3:  # well inside float32 precision
            np.testing.assert_array_equal(np.sign(l32), np.sign(lw).astype(np.float32))


def test_half_turn_sign_rule_is_the_same_in_both_dtypes():
    for a in _HALF_TURN_AXES:
        R = 2.0 * np.outer(a, a) / float(a @ a) - np.eye(3)
        s64 = np.sign(so3.log(R))
        s32 = np.sign(so3.log(R.astype(np.float32)))
        np.testing.assert_array_equal(s64, s32.astype(np.float64), err_msg=str(a))


# ============================================================================================
# nearest_rotation


@SETTINGS
@given(w=S.rotation_vectors())
def test_nearest_rotation_fixes_rotations(w):
    R = so3.exp(w)
    assert max_abs_diff(so3.nearest_rotation(R), R) <= 8 * EPS, w


@SETTINGS
@given(
    q=S.rotation_vectors(raw=False, specials=False),
    v=S.rotation_vectors(raw=False, specials=False),
    s=st.lists(st.floats(0.25, 4.0), min_size=3, max_size=3),
)
def test_nearest_rotation_is_the_polar_factor(q, v, s):
    """M = Q·P with P symmetric positive definite has polar factor Q."""
    Q = so3.exp(q)
    V = so3.exp(v)
    P = V @ np.diag(s) @ V.T
    got = so3.nearest_rotation(Q @ P)
    assert max_abs_diff(got, Q) <= 64 * EPS, (q, v, s, max_abs_diff(got, Q) / EPS)


@SETTINGS
@given(m=S.finite_matrices(1e300))
def test_nearest_rotation_of_any_finite_matrix_is_a_rotation(m):
    R = so3.nearest_rotation(m)
    assert np.all(np.isfinite(R)), (m, R)
    defect, det_err = S.exact_orthogonality(R)
    assert defect <= 16 * EPS and det_err <= 16 * EPS, (m, defect / EPS, det_err / EPS)


# ============================================================================================
# finite in -> finite out


@SETTINGS
@given(w=S.rotation_vectors(), m=S.finite_matrices(1e100))
def test_finite_in_finite_out(w, m):
    assert np.all(np.isfinite(so3.hat(w)))
    assert np.all(np.isfinite(so3.vee(m, check=False)))
    R = so3.exp(w)
    assert np.all(np.isfinite(R))
    for check in ("raise", "none", "project"):
        assert np.all(np.isfinite(so3.log(R, check=check))), (w, check)
        axis, angle = so3.axis_angle(R, check=check)
        assert np.all(np.isfinite(axis)) and np.isfinite(angle), (w, check)
    assert np.all(np.isfinite(so3.log(m, check="none"))), m
    assert np.all(np.isfinite(so3.nearest_rotation(m))), m
    defect, det = so3.diagnostics(m)
    assert np.isfinite(defect) and np.isfinite(det), m
    assert isinstance(so3.is_rotation(m), np.bool_)
    d_r, det_r = so3.diagnostics(R)
    assert d_r <= 16 * EPS and abs(det_r - 1) <= 16 * EPS, (w, d_r, det_r)


# ============================================================================================
# batch == scalar, bitwise


def _assert_batch_matches_scalar(fn, *batched):
    out = fn(*batched)
    outs = out if isinstance(out, tuple) else (out,)
    for i in range(batched[0].shape[0]):
        single = fn(*(b[i] for b in batched))
        singles = single if isinstance(single, tuple) else (single,)
        for o, s in zip(outs, singles, strict=True):
            assert bitwise_equal(o[i], s), (fn.__name__, i, [b[i] for b in batched], o[i], s)


@SETTINGS
@given(
    W=S.batches(S.rotation_vectors(), max_size=8),
    M=S.batches(S.finite_matrices(1e100), max_size=4),
    U=S.batches(S.unit_axes(), max_size=4),
    A=st.lists(S.angles(), min_size=4, max_size=4).map(np.array),
)
def test_batch_equals_scalar_bitwise(W, M, U, A):
    R = so3.exp(W)
    _assert_batch_matches_scalar(so3.hat, W)
    _assert_batch_matches_scalar(so3.exp, W)
    _assert_batch_matches_scalar(so3.vee, so3.hat(W))
    _assert_batch_matches_scalar(so3.log, R)
    _assert_batch_matches_scalar(so3.axis_angle, R)
    _assert_batch_matches_scalar(so3.is_rotation, R)
    _assert_batch_matches_scalar(so3.diagnostics, R)
    _assert_batch_matches_scalar(so3.nearest_rotation, M)
    _assert_batch_matches_scalar(so3.is_rotation, M)
    _assert_batch_matches_scalar(so3.diagnostics, M)
    _assert_batch_matches_scalar(lambda m: so3.log(m, check="project"), M)
    _assert_batch_matches_scalar(so3.from_axis_angle, U, A[: U.shape[0]])


@SETTINGS
@given(W=S.batches(S.rotation_vectors32(), max_size=8))
def test_batch_equals_scalar_bitwise_float32(W):
    R = so3.exp(W)
    assert R.dtype == np.float32
    _assert_batch_matches_scalar(so3.exp, W)
    _assert_batch_matches_scalar(so3.log, R)
    _assert_batch_matches_scalar(so3.axis_angle, R)
    _assert_batch_matches_scalar(so3.nearest_rotation, R)
    _assert_batch_matches_scalar(so3.diagnostics, R)


@SETTINGS
@given(W=S.batches(S.rotation_vectors(), max_size=8), perm_seed=st.integers(0, 2**32 - 1))
def test_batch_order_does_not_matter(W, perm_seed):
    """A batch result does not depend on the other elements or their order (no SIMD lane or
    chunk effects)."""
    perm = np.random.default_rng(perm_seed).permutation(W.shape[0])
    big = np.concatenate([W[perm]] * 3)
    for fn in (so3.exp, so3.hat):
        assert bitwise_equal(fn(big)[: W.shape[0]], fn(W)[perm])
    R = so3.exp(W)
    assert bitwise_equal(so3.log(np.concatenate([R[perm]] * 3))[: W.shape[0]], so3.log(R)[perm])


# ============================================================================================
# exhaustive small cases that hypothesis would rarely produce


@pytest.mark.parametrize(
    "signs", list(itertools.product((1.0, -1.0), repeat=3)), ids=lambda s: str(s)
)
def test_exp_log_of_signed_coordinate_vectors_at_pi(signs):
    """exp(±π eᵢ) and combinations: log lands in the ball, round trip exact to 8 eps."""
    for k in range(3):
        w = np.zeros(3)
        w[k] = signs[k] * PI
        R = so3.exp(w)
        lw = so3.log(R)
        assert norm(lw) <= PI * (1 + 2 * EPS)
        assert min(norm(lw - w), norm(lw + w)) <= 2 * EPS * PI, (w, lw)
        assert max_abs_diff(so3.exp(lw), R) <= 8 * EPS
    w = np.array(signs) * PI / math.sqrt(3)
    assert max_abs_diff(so3.exp(so3.log(so3.exp(w))), so3.exp(w)) <= 8 * EPS


# ============================================================================================
# deterministic regressions for edges the soak (EXPCOORDS_HYPOTHESIS_EXAMPLES=1000) found

_F32_MIN_SUB = float(np.finfo(np.float32).smallest_subnormal)


@pytest.mark.parametrize(
    ("axis", "dtype"),
    [
        pytest.param((1e308, 1e308, 1e300), np.float64, id="1e308-norm-below-max"),
        pytest.param((5e-324, 0.0, 0.0), np.float64, id="min-subnormal"),
        pytest.param((5e-324, 5e-324, 5e-324), np.float64, id="min-subnormal-x3"),
        pytest.param((1e-40, 0.0, 1e-41), np.float32, id="f32-subnormal"),
        pytest.param((0.0, 1.3e308, 1.3e308), np.float64, id="norm-overflows"),
        pytest.param((S.DBL_MAX, S.DBL_MAX, S.DBL_MAX), np.float64, id="DBL_MAX-x3"),
        pytest.param((3e38, 3e38, 0.0), np.float32, id="f32-norm-overflows"),
        pytest.param((_F32_MIN_SUB, 0.0, 0.0), np.float32, id="f32-min-subnormal"),
    ],
)
def test_from_axis_angle_extreme_axis_lengths(axis, dtype):
    """Spec: the axis is normalised; only an exactly zero axis is an error. Any non-zero finite
    axis, however long or short, gives exp(angle · axis/|axis|)."""
    ax = np.array(axis, dtype=dtype)
    a64 = ax.astype(np.float64)
    u = a64 / np.max(np.abs(a64))
    u = u / norm(u)
    eps = EPS if dtype == np.float64 else EPS32
    for angle in (0.0, 0.5, -3.0):
        R = so3.from_axis_angle(ax, dtype(angle))
        assert R.dtype == dtype
        assert np.all(np.isfinite(R)), (axis, angle, R)
        assert max_abs_diff(R, so3.exp((angle * u).astype(dtype))) <= 8 * eps, (axis, angle)


@pytest.mark.parametrize(
    "w",
    [
        pytest.param((5e-324, 5e-324, 0.0), id="2x-min-subnormal"),
        pytest.param((1e-323, 0.0, 0.0), id="2-ulp-subnormal"),
        pytest.param((0.0, 1e-320, 0.0), id="1e-320"),
        pytest.param((0.0, 0.0, 3e-308), id="3e-308"),
        pytest.param((0.0, 0.0, 5e-324), id="min-subnormal-z"),
        pytest.param((0.0, 5e-324, 0.0), id="min-subnormal-y"),
    ],
)
def test_axis_angle_is_consistent_with_log_at_subnormal_angles(w):
    """Euler's theorem split of R = exp(w) for subnormal θ: axis·angle == log(R), and angle 0
    only with the documented axis (1, 0, 0)."""
    R = so3.exp(np.array(w))
    lw = so3.log(R)
    axis, angle = so3.axis_angle(R)
    if angle == 0.0:
        np.testing.assert_array_equal(axis, [1.0, 0.0, 0.0])
        np.testing.assert_array_equal(lw, np.zeros(3))
    else:
        assert abs(norm(axis) - 1.0) <= 4 * EPS, axis
    assert norm(axis * angle - lw) <= TINY_ABS, (w, axis, angle, lw)


@pytest.mark.parametrize(
    ("s", "dtype"),
    [
        pytest.param(5e-324, np.float64, id="f64"),
        pytest.param(_F32_MIN_SUB, np.float32, id="f32"),
    ],
)
def test_log_round_trip_at_the_smallest_subnormal(s, dtype):
    """NUMERICS category 3/12: θ down to the smallest subnormal (5e-324, float32 1e-45)."""
    for k in range(3):
        w = np.zeros(3, dtype=dtype)
        w[k] = s
        lw = so3.log(so3.exp(w))
        np.testing.assert_array_equal(lw, w, err_msg=f"k={k}")


@pytest.mark.parametrize(
    "w",
    [
        pytest.param((1e-300, 1e-300, 1e-300), id="1e-300"),
        pytest.param((3e-308, 0.0, 0.0), id="3e-308-axis"),
        pytest.param((5e-324, 0.0, 0.0), id="min-subnormal-axis"),
        pytest.param((5e-324, -5e-324, 5e-324), id="min-subnormal-diagonal"),
        pytest.param((1e-323, 1e-323, 0.0), id="2-ulp-subnormal"),
        pytest.param((1e-320, 1e-320, 1e-320), id="1e-320"),
    ],
)
def test_branch_functions_at_subnormal_angles(w):
    """R = exp(w) with subnormal θ: the branch k = 1 is (θ + 2π)·u with |u| = 1, so its length
    is 2π to within rounding — for log_branch, for log_near with a reference near it, and for
    unwrap after a vector near it."""
    w = np.array(w)
    R = so3.exp(w)
    lw = so3.log(R)
    u = lw / np.max(np.abs(lw))
    u = u / norm(u)
    expected = (2 * PI) * u  # θ is negligible next to 2π
    for label, got in [
        ("log_branch", so3.log_branch(R, 1)),
        ("log_near", so3.log_near(R, 7.0 * u)),
        ("unwrap", so3.unwrap(np.stack([7.0 * u, lw]))[1]),
    ]:
        assert norm(got - expected) <= 8 * EPS * 2 * PI, (label, w, got, norm(got))
