"""50-digit mpmath oracles for the rotation toolkit tests (and their own sanity checks).

The oracles do not share the library's formulas: the log is the trace/skew-part construction
(atan2 of sin and cos, axis from the skew part away from π and from the largest column of
(M + M^T)/2 - cos θ I near π), evaluated at 50 digits on the exact float input.
"""

from __future__ import annotations

import mpmath as mp
import numpy as np

mp.mp.dps = 50
EPS = {np.dtype(np.float64): 2.0**-52, np.dtype(np.float32): 2.0**-23}


def mpmat(a: np.ndarray) -> mp.matrix:
    return mp.matrix([[mp.mpf(float(a[i, j])) for j in range(3)] for i in range(3)])


def mp_exp(w: np.ndarray) -> mp.matrix:
    """Rodrigues at 50 digits: I + sinθ/θ W + (1 - cosθ)/θ² W²."""
    x, y, z = (mp.mpf(float(c)) for c in w)
    t = mp.sqrt(x * x + y * y + z * z)
    W = mp.matrix([[0, -z, y], [z, 0, -x], [-y, x, 0]])
    if t == 0:
        return mp.eye(3)
    return mp.eye(3) + (mp.sin(t) / t) * W + ((1 - mp.cos(t)) / t**2) * (W * W)


def mp_log(M: mp.matrix) -> tuple[mp.mpf, list[mp.mpf]]:
    """(θ, w) of a (nearly) orthogonal mp matrix; the π tie: first non-zero component > 0."""
    s = [(M[2, 1] - M[1, 2]) / 2, (M[0, 2] - M[2, 0]) / 2, (M[1, 0] - M[0, 1]) / 2]
    sn = mp.sqrt(sum(c * c for c in s))
    c = (M[0, 0] + M[1, 1] + M[2, 2] - 1) / 2
    t = mp.atan2(sn, c)
    if t == 0:
        return t, [mp.mpf(0)] * 3
    if c > 0:
        return t, [t * x / sn for x in s]
    B = [[(M[i, j] + M[j, i]) / 2 - (c if i == j else 0) for j in range(3)] for i in range(3)]
    k = max(range(3), key=lambda i: B[i][i])
    u = [B[i][k] for i in range(3)]
    un = mp.sqrt(sum(x * x for x in u))
    u = [x / un for x in u]
    dot = sum(a * b for a, b in zip(u, s, strict=True))
    if dot < 0 or (dot == 0 and next(x for x in u if x != 0) < 0):
        u = [-x for x in u]
    return t, [t * x for x in u]


def mp_quat(M: mp.matrix) -> list[mp.mpf]:
    """Canonical (w, x, y, z) from the oracle log."""
    t, w = mp_log(M)
    if t == 0:
        return [mp.mpf(1), mp.mpf(0), mp.mpf(0), mp.mpf(0)]
    return [mp.cos(t / 2)] + [mp.sin(t / 2) * x / t for x in w]


def mp_quat_matrix(q: list[mp.mpf]) -> mp.matrix:
    """R(q/|q|), q = (w, x, y, z), the defining formula."""
    n = mp.sqrt(sum(c * c for c in q))
    w, x, y, z = (c / n for c in q)
    return mp.matrix(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def to_np(M: mp.matrix) -> np.ndarray:
    return np.array([[float(M[i, j]) for j in range(M.cols)] for i in range(M.rows)])


def err_eps(got: np.ndarray, want: np.ndarray | list[mp.mpf], dtype: np.dtype) -> float:
    """Worst absolute error in units of eps of `dtype`, measured at 50 digits."""
    g = np.asarray(got, dtype=np.float64).ravel()
    w = list(want) if not isinstance(want, np.ndarray) else [mp.mpf(float(x)) for x in want.ravel()]
    worst = max(abs(mp.mpf(float(a)) - b) for a, b in zip(g, w, strict=True))
    return float(worst) / EPS[np.dtype(dtype)]


def test_oracle_log_inverts_oracle_exp() -> None:
    for w in ([0.1, -0.2, 0.3], [0.0, 3.0, 0.1], [np.pi, 0.0, 0.0], [1e-9, 0.0, 0.0]):
        _, back = mp_log(mp_exp(np.array(w)))
        assert max(abs(a - mp.mpf(b)) for a, b in zip(back, w, strict=True)) < mp.mpf(10) ** -40


def test_oracle_quat_matrix_matches_exp() -> None:
    w = np.array([0.3, -1.1, 2.0])
    M = mp_exp(w)
    assert mp.mnorm(mp_quat_matrix(mp_quat(M)) - M, 1) < mp.mpf(10) ** -40
