"""Shared hypothesis strategies for the expcoords test suite.

Uniform sampling almost never lands where rotation code breaks, so every generator here is a
mixture biased toward the regimes of NUMERICS.md: exactly zero, tiny angles down to the smallest
subnormal (and the θ² underflow edge 1.49e-154), generic angles, near π from both sides, exactly
the float π, near 2π, and huge angles up to DBL_MAX. Special values are walked a few ulps with
nextafter so switch points are hit from both sides.

Determinism: every property test is decorated with ``PROPERTY_SETTINGS`` (``derandomize=True``,
no example database), so CI runs are reproducible. ``EXPCOORDS_HYPOTHESIS_EXAMPLES`` overrides
the example count for a long local soak.
"""

from __future__ import annotations

import math
import os
from fractions import Fraction

import numpy as np
from hypothesis import HealthCheck, settings
from hypothesis import strategies as st

EPS = float(np.finfo(np.float64).eps)
EPS32 = float(np.finfo(np.float32).eps)
PI = math.pi
TWO_PI = 2.0 * math.pi
DBL_MAX = float(np.finfo(np.float64).max)
FLT_MAX = float(np.finfo(np.float32).max)
SUBNORMAL_MIN = 5e-324
# sqrt of the smallest normal double: below it θ² underflows.
THETA2_UNDERFLOW = 1.4916681462400413e-154

PROPERTY_SETTINGS = settings(
    derandomize=True,
    database=None,
    deadline=None,
    max_examples=int(os.environ.get("EXPCOORDS_HYPOTHESIS_EXAMPLES", "60")),
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much],
    print_blob=True,
)


# --------------------------------------------------------------------------------------------
# scalar helpers


def nudge(x: float, k: int) -> float:
    """Walk ``x`` by ``k`` ulps (toward +inf for k > 0)."""
    target = math.inf if k > 0 else -math.inf
    for _ in range(abs(k)):
        x = math.nextafter(x, target)
    return x


def _log_uniform(lo_exp: float, hi_exp: float) -> st.SearchStrategy[float]:
    return st.floats(lo_exp, hi_exp).map(lambda e: float(10.0**e))


def _walked(values: list[float], max_ulps: int = 3) -> st.SearchStrategy[float]:
    return st.builds(nudge, st.sampled_from(values), st.integers(-max_ulps, max_ulps))


# --------------------------------------------------------------------------------------------
# angle magnitudes, by regime (all >= 0; `angles` adds the sign)

TINY_SPECIALS = [
    SUBNORMAL_MIN,
    1e-320,
    1e-310,
    2.2250738585072014e-308,
    1e-300,
    THETA2_UNDERFLOW,
    1e-154,
    1e-100,
    1e-20,
    1e-8,
    math.sqrt(EPS),
    1e-4,
    1e-3,
]
HUGE_SPECIALS = [10.0, 100.0, 1e4, 1e8, 1e16, 1e154, 7.741e153, 1e300, DBL_MAX / 2, DBL_MAX]


def tiny_angles() -> st.SearchStrategy[float]:
    """θ from the smallest subnormal up to 1e-3, log-uniform plus walked specials."""
    return st.one_of(_log_uniform(-323.0, -3.0), _walked(TINY_SPECIALS))


def generic_angles() -> st.SearchStrategy[float]:
    return st.floats(0.0, PI, exclude_max=True)


def near_pi_angles() -> st.SearchStrategy[float]:
    """π − δ and π + δ for δ from 1e-16 to 0.1, plus the float π walked a few ulps."""
    below = _log_uniform(-16.0, -1.0).map(lambda d: PI - d)
    above = _log_uniform(-16.0, -1.0).map(lambda d: PI + d)
    return st.one_of(below, above, _walked([PI], max_ulps=4))


def exact_pi_angles() -> st.SearchStrategy[float]:
    return st.just(PI)


def near_two_pi_angles() -> st.SearchStrategy[float]:
    off = _log_uniform(-12.0, -1.0)
    return st.one_of(
        off.map(lambda d: TWO_PI - d),
        off.map(lambda d: TWO_PI + d),
        _walked([TWO_PI, 2 * TWO_PI, 3 * PI]),
    )


def huge_angles(max_value: float = DBL_MAX) -> st.SearchStrategy[float]:
    hi = min(math.log10(max_value), 308.0)
    specials = [v for v in HUGE_SPECIALS if v <= max_value]
    return st.one_of(_log_uniform(1.0, hi), _walked(specials)).filter(
        lambda v: math.isfinite(v) and v <= max_value
    )


REGIMES = ("zero", "tiny", "generic", "near_pi", "pi", "near_2pi", "huge")


def angle_magnitudes(regimes: tuple[str, ...] = REGIMES) -> st.SearchStrategy[float]:
    table = {
        "zero": st.just(0.0),
        "tiny": tiny_angles(),
        "generic": generic_angles(),
        "near_pi": near_pi_angles(),
        "pi": exact_pi_angles(),
        "near_2pi": near_two_pi_angles(),
        "huge": huge_angles(),
    }
    return st.one_of(*(table[r] for r in regimes))


def angles(regimes: tuple[str, ...] = REGIMES) -> st.SearchStrategy[float]:
    """Signed angles, one regime picked uniformly, so every regime is sampled often."""
    return st.builds(lambda a, neg: -a if neg else a, angle_magnitudes(regimes), st.booleans())


# --------------------------------------------------------------------------------------------
# axes and rotation vectors (float64 numpy arrays of shape (3,))


def _normalise(v: np.ndarray) -> np.ndarray:
    v = np.asarray(v, dtype=np.float64)
    m = np.max(np.abs(v))
    u = v / m
    return u / math.hypot(*u)


_COORD_AXES = [np.array(r, dtype=np.float64) for r in np.vstack([np.eye(3), -np.eye(3)])]
_AWKWARD_AXES = [
    _normalise(np.array([1e-300, 0.0, 1.0])),
    _normalise(np.array([1.0, 1.0, 0.0])),
    _normalise(np.array([0.0, -1.0, 1.0])),
    _normalise(np.array([1.0, 1.0, 1.0])),
    _normalise(np.array([-1.0, 1e-8, 1e-16])),
]


def unit_axes() -> st.SearchStrategy[np.ndarray]:
    """Unit vectors: random directions, ± coordinate axes, axes with a zero component, and
    awkward ones such as (1e-300, 0, 1)."""
    comp = st.floats(-1.0, 1.0, allow_subnormal=False)
    random_dir = (
        st.tuples(comp, comp, comp)
        .filter(lambda t: math.hypot(*t) > 1e-3)
        .map(lambda t: _normalise(np.array(t)))
    )

    def with_zero(t: tuple[float, float], k: int) -> np.ndarray:
        v = np.insert(np.array(t, dtype=np.float64), k, 0.0)
        return _normalise(v)

    zero_comp = st.builds(
        with_zero,
        st.tuples(comp, comp).filter(lambda t: math.hypot(*t) > 1e-3),
        st.integers(0, 2),
    )
    return st.one_of(
        random_dir, st.sampled_from(_COORD_AXES), zero_comp, st.sampled_from(_AWKWARD_AXES)
    )


SPECIAL_VECTORS = [
    np.array(v, dtype=np.float64)
    for v in [
        (0.0, 0.0, 0.0),
        (-0.0, 0.0, -0.0),
        (SUBNORMAL_MIN, 0.0, 0.0),
        (SUBNORMAL_MIN, -SUBNORMAL_MIN, SUBNORMAL_MIN),
        (1e-300, 0.0, 1e-300),
        (THETA2_UNDERFLOW, THETA2_UNDERFLOW, 0.0),
        (PI, 0.0, 0.0),
        (0.0, -PI, 0.0),
        (0.0, 0.0, nudge(PI, 1)),
        (7.741e153, 7.741e153, 7.741e153),
        (1e154, 1e154, 1e154),
        (1e300, 0.0, 0.0),
        (1e300, -1e300, 1e300),
        (DBL_MAX, DBL_MAX, DBL_MAX),
        (-DBL_MAX, 0.0, DBL_MAX),
    ]
]


def raw_vectors(max_abs: float = DBL_MAX) -> st.SearchStrategy[np.ndarray]:
    """Arbitrary finite triples (hypothesis' float generator favours 0, subnormals, huge)."""
    f = st.floats(-max_abs, max_abs, allow_nan=False, allow_infinity=False, allow_subnormal=True)
    return st.tuples(f, f, f).map(lambda t: np.array(t, dtype=np.float64))


def axis_angle_vectors(regimes: tuple[str, ...] = REGIMES) -> st.SearchStrategy[np.ndarray]:
    return st.builds(lambda u, a: u * a, unit_axes(), angles(regimes))


def rotation_vectors(
    regimes: tuple[str, ...] = REGIMES, *, raw: bool = True, specials: bool = True
) -> st.SearchStrategy[np.ndarray]:
    """Any finite rotation vector, biased toward the hard regimes."""
    parts = [axis_angle_vectors(regimes)]
    if specials:
        parts.append(st.sampled_from(SPECIAL_VECTORS))
    if raw:
        parts.append(raw_vectors())
    return st.one_of(*parts)


def vector_norm(w: np.ndarray) -> float:
    """|w| without overflow or underflow."""
    return math.hypot(*(float(x) for x in w))


def canonical_rotation_vectors() -> st.SearchStrategy[np.ndarray]:
    """Rotation vectors with |w| <= π (the principal range of log), regimes up to exactly π."""
    return axis_angle_vectors(("zero", "tiny", "generic", "near_pi", "pi")).filter(
        lambda w: vector_norm(w) <= PI
    )


def moderate_vectors(max_abs: float = 1e100) -> st.SearchStrategy[np.ndarray]:
    """Vectors whose products and squares stay in range (for algebraic identities)."""
    return st.one_of(
        raw_vectors(max_abs),
        axis_angle_vectors(("zero", "tiny", "generic", "near_pi", "pi", "near_2pi")),
        st.builds(lambda u, a: u * a, unit_axes(), _log_uniform(-100.0, 100.0)),
    )


# float32 ------------------------------------------------------------------------------------

PI32_ABOVE = float(np.float32(PI))  # the float32 nearest π is *above* π
PI32_BELOW = float(np.nextafter(np.float32(PI), np.float32(0)))


def rotation_vectors32() -> st.SearchStrategy[np.ndarray]:
    """float32 rotation vectors: tiny down to 1e-45, near π in float32, huge up to FLT_MAX."""
    tiny = st.one_of(_log_uniform(-45.0, -2.0), st.sampled_from([1e-45, 1e-38, 1e-30, 1e-20, 1e-7]))
    near_pi = st.one_of(
        _log_uniform(-7.0, -1.0).map(lambda d: PI - d),
        st.sampled_from([PI32_ABOVE, PI32_BELOW, PI]),
    )
    mags = st.one_of(
        st.just(0.0),
        tiny,
        st.floats(0.0, 3.0),
        near_pi,
        near_two_pi_angles(),
        huge_angles(max_value=1e38),
    )
    signed = st.builds(lambda a, neg: -a if neg else a, mags, st.booleans())
    f = st.floats(-FLT_MAX, FLT_MAX, width=32, allow_nan=False, allow_infinity=False)
    raw32 = st.tuples(f, f, f).map(lambda t: np.array(t, dtype=np.float32))
    scaled = st.builds(lambda u, a: (u * a).astype(np.float32), unit_axes(), signed)
    return st.one_of(scaled, raw32)


def canonical_rotation_vectors32() -> st.SearchStrategy[np.ndarray]:
    """float32 rotation vectors with |w| <= π (as float64 of the float32 values)."""
    mags = st.one_of(
        st.just(0.0),
        _log_uniform(-45.0, -2.0),
        st.floats(0.0, 3.0),
        _log_uniform(-7.0, -1.0).map(lambda d: PI - d),
        st.sampled_from([PI32_BELOW, PI]),
    )
    signed = st.builds(lambda a, neg: -a if neg else a, mags, st.booleans())
    return st.builds(lambda u, a: (u * a).astype(np.float32), unit_axes(), signed).filter(
        lambda w: vector_norm(w.astype(np.float64)) <= PI
    )


# matrices -----------------------------------------------------------------------------------


def finite_matrices(max_abs: float = 1e300) -> st.SearchStrategy[np.ndarray]:
    """Arbitrary finite 3x3 matrices with entries in [-max_abs, max_abs]: raw hypothesis floats
    (zeros, subnormals, huge), well-scaled gaussian-like ones and low-rank ones."""
    f = st.floats(-max_abs, max_abs, allow_nan=False, allow_infinity=False, allow_subnormal=True)
    raw = st.lists(f, min_size=9, max_size=9).map(lambda v: np.array(v).reshape(3, 3))
    g = st.floats(-4.0, 4.0)
    scale = _log_uniform(-300.0, math.log10(max_abs))
    scaled = st.builds(
        lambda v, s: np.array(v).reshape(3, 3) * s, st.lists(g, min_size=9, max_size=9), scale
    )
    rank1 = st.builds(
        lambda a, b: np.outer(np.array(a), np.array(b)),
        st.tuples(g, g, g),
        st.tuples(g, g, g),
    )
    return st.one_of(raw, scaled, rank1)


def batches(elements: st.SearchStrategy[np.ndarray], max_size: int = 6) -> st.SearchStrategy:
    """A stacked batch (n, ...) of 1..max_size elements."""
    return st.lists(elements, min_size=1, max_size=max_size).map(np.stack)


# --------------------------------------------------------------------------------------------
# exact reference arithmetic (rational, on the exact float inputs)


def exact_matrix(m: np.ndarray) -> list[list[Fraction]]:
    return [[Fraction(float(m[i, j])) for j in range(3)] for i in range(3)]


def exact_orthogonality(m: np.ndarray) -> tuple[float, float]:
    """(max |MᵀM − I|, |det M − 1|) computed exactly in rationals, rounded once."""
    a = exact_matrix(m)
    defect = Fraction(0)
    for i in range(3):
        for j in range(3):
            s = sum((a[k][i] * a[k][j] for k in range(3)), Fraction(0)) - (1 if i == j else 0)
            defect = max(defect, abs(s))
    det = (
        a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
        - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
        + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0])
    )
    return float(defect), float(abs(det - 1))
