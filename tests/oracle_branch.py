"""A 50-digit mpmath oracle for the branch structure of exponential coordinates.

Shares no formula with the library: the float matrix is first replaced by its exact polar
factor (Newton's iteration Q <- (Q + Q^-T)/2 to 50 digits), the axis is the null vector of
Q - I from an mpmath SVD, and the angle is atan2(a . vee(Q - Q^T)/2, (tr Q - 1)/2) with the
sign of the axis fixed by sin θ >= 0. Every logarithm is then (θ + 2πk) a (both signs of a at
θ = π), and 2πm v for any unit v at the identity.
"""

from __future__ import annotations

import mpmath as mp
import numpy as np

mp.mp.dps = 50
TWO_PI = 2 * mp.pi


def polar(R: np.ndarray) -> mp.matrix:
    """The rotation nearest the float matrix R, to 50 digits (R is close to orthogonal)."""
    q = mp.matrix([[mp.mpf(float(x)) for x in row] for row in np.asarray(R, dtype=np.float64)])
    for _ in range(60):
        nxt = (q + (q**-1).T) / 2
        if mp.mnorm(nxt - q, 1) < mp.mpf(10) ** -55:
            return nxt
        q = nxt
    return q


def axis_angle(R: np.ndarray) -> tuple[list[mp.mpf], mp.mpf]:
    """(a, θ) of the rotation nearest R: θ in [0, π], |a| = 1, sin θ >= 0 fixes the sign of a.

    At θ = 0 the axis is meaningless and returned as (1, 0, 0).
    """
    if np.array_equal(np.asarray(R, dtype=np.float64), np.eye(3)):
        return [mp.mpf(1), mp.mpf(0), mp.mpf(0)], mp.mpf(0)
    q = polar(R)
    m = q - mp.eye(3)
    _, _, v = mp.svd_r(m)
    a = [v[2, 0], v[2, 1], v[2, 2]]
    na = mp.sqrt(sum(x * x for x in a))
    a = [x / na for x in a]
    vee = [(q[2, 1] - q[1, 2]) / 2, (q[0, 2] - q[2, 0]) / 2, (q[1, 0] - q[0, 1]) / 2]
    s = sum(x * y for x, y in zip(a, vee, strict=True))
    if s < 0:
        a, s = [-x for x in a], -s
    c = (q[0, 0] + q[1, 1] + q[2, 2] - 1) / 2
    return a, mp.atan2(s, c)


def branch(R: np.ndarray, k: int) -> list[list[mp.mpf]]:
    """The k-th logarithms (θ + 2πk) a; two of them (±a) at θ = π, at the identity 2πk e1."""
    a, t = axis_angle(R)
    out = [[(t + TWO_PI * k) * x for x in a]]
    if abs(t - mp.pi) < mp.mpf(10) ** -40:
        out.append([-(t + TWO_PI * k) * x for x in a])
    return out


def near(R: np.ndarray, ref: np.ndarray) -> tuple[list[mp.mpf], mp.mpf]:
    """The log of R nearest ref, and the gap to the second-best candidate (for tie checks)."""
    r = [mp.mpf(float(x)) for x in ref]
    a, t = axis_angle(R)
    nr = mp.sqrt(sum(x * x for x in r))
    if t == 0:
        if nr == 0:
            return [mp.mpf(0)] * 3, mp.mpf(1)
        m = int(mp.nint(nr / TWO_PI))
        cands = [[TWO_PI * j * x / nr for x in r] for j in range(max(m - 2, 0), m + 3)]
    else:
        s = sum(x * y for x, y in zip(a, r, strict=True))
        k0 = int(mp.nint((s - t) / TWO_PI))
        signs = (1, -1) if abs(t - mp.pi) < mp.mpf(10) ** -40 else (1,)
        cands = [
            [sg * (t + TWO_PI * k) * x for x in a] for k in range(k0 - 2, k0 + 3) for sg in signs
        ]
    d = sorted(
        (mp.sqrt(sum((x - y) ** 2 for x, y in zip(c, r, strict=True))), i)
        for i, c in enumerate(cands)
    )
    return cands[d[0][1]], d[1][0] - d[0][0]


def rel_err_eps(got: np.ndarray, want: list[mp.mpf], eps: float) -> float:
    """max_i |got_i - want_i| / (eps |want|), with |want| floored at the smallest normal."""
    g = [mp.mpf(float(x)) for x in got]
    n = mp.sqrt(sum(x * x for x in want))
    tiny = mp.mpf(float(np.finfo(np.float32 if eps > 1e-10 else np.float64).tiny))
    scale = max(n, tiny)
    return float(max(abs(x - y) for x, y in zip(g, want, strict=True)) / (scale * eps))


def rotation_angle(w1: np.ndarray, w2: np.ndarray) -> mp.mpf:
    """The geodesic angle between exp(w1) and exp(w2), from exact Rodrigues at 50 digits."""

    def expm(w: np.ndarray) -> mp.matrix:
        v = [mp.mpf(float(x)) for x in w]
        t = mp.sqrt(sum(x * x for x in v))
        if t == 0:
            return mp.eye(3)
        u = [x / t for x in v]
        k = mp.matrix([[0, -u[2], u[1]], [u[2], 0, -u[0]], [-u[1], u[0], 0]])
        return mp.eye(3) + mp.sin(t) * k + (1 - mp.cos(t)) * (k * k)

    m = expm(w1).T * expm(w2)
    s = mp.sqrt(
        ((m[2, 1] - m[1, 2]) ** 2 + (m[0, 2] - m[2, 0]) ** 2 + (m[1, 0] - m[0, 1]) ** 2) / 4
    )
    c = (m[0, 0] + m[1, 1] + m[2, 2] - 1) / 2
    return mp.atan2(s, c)
