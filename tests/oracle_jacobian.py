"""A 50-digit mpmath oracle for the SO(3) Jacobians and the derivative of exp.

Independent of the library's numerics: no series, no switch points, no scaling tricks. Every
value is the *closed form* evaluated on the exact float input (converted to mpf exactly) at a
working precision raised until the cancellation in the closed forms cannot reach the 50
requested digits (θ − sin θ at θ = 1e-300 needs ~950 digits; mpmath gives them).

    B = (1 − cos θ)/θ²,  C = (θ − sin θ)/θ³,  D = (1 − (θ/2)·cot(θ/2))/θ²,  A = sin θ/θ
    R = I + A W + B W²,  J_l = I + B W + C W²,  J_r = I − B W + C W²,
    J_l⁻¹ = I − W/2 + D W²,  J_r⁻¹ = I + W/2 + D W²,  ∂R/∂w_i = R·hat(J_r e_i)

`self_check(w)` cross-checks these formulas inside the oracle by means that share nothing with
them: mpmath's numerical differentiation (`mp.diff`) of the matrix exponential `mp.expm`,
Gallego & Yezzi's compact formula ∂R/∂w_i = (w_i W + hat(w × (I − R) e_i)) R / θ²
(J. Math. Imaging Vis. 51, 2015), J_r e_i = vee(Rᵀ ∂R/∂w_i), and `mp.inverse` of J_l.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import mpmath as mp
import numpy as np

DIGITS = 50

Mat = Any  # an mp.matrix


def _mpf(x: float) -> Any:
    return mp.mpf(float(x))  # exact: every float is a dyadic rational


def _working_dps(theta: float) -> int:
    """Digits so that the closed forms keep DIGITS after their cancellation at angle θ."""
    extra = 0
    if 0 < theta < 1:
        extra = math.ceil(-3 * math.log10(theta)) + 10
    return DIGITS + 20 + extra


def _hat(w: Sequence[Any]) -> Mat:
    x, y, z = w
    return mp.matrix([[0, -z, y], [z, 0, -x], [-y, x, 0]])


def _vee(s: Mat) -> list[Any]:
    return [(s[2, 1] - s[1, 2]) / 2, (s[0, 2] - s[2, 0]) / 2, (s[1, 0] - s[0, 1]) / 2]


def _coeffs(w: Sequence[Any]) -> tuple[Any, Any, Any, Any, Any]:
    """(θ, A, B, C, D) by their closed forms; the limits at θ = 0 exactly."""
    t = mp.sqrt(sum(c * c for c in w))
    if t == 0:
        return t, mp.mpf(1), mp.mpf(1) / 2, mp.mpf(1) / 6, mp.mpf(1) / 12
    s, c = mp.sin(t), mp.cos(t)
    a = s / t
    b = (1 - c) / t**2
    cc = (t - s) / t**3
    d = (1 - (t / 2) * mp.cot(t / 2)) / t**2
    return t, a, b, cc, d


class Truth:
    """All the 50-digit values for one exact input w (a float64 or float32 triple)."""

    def __init__(self, w: Sequence[float], stretch: float = 0.0) -> None:
        wf = [float(c) for c in w]
        theta = math.sqrt(sum((c * 2.0**-600) ** 2 for c in wf)) * 2.0**600 if wf else 0.0
        if not math.isfinite(theta) or theta == 0:
            theta = max(abs(c) for c in wf)
        self.dps = _working_dps(theta)
        with mp.workdps(self.dps):
            wm = [_mpf(c) * (1 + _mpf(stretch)) for c in wf]
            t, a, b, c, d = _coeffs(wm)
            eye = mp.eye(3)
            big_w = _hat(wm)
            w2 = big_w * big_w
            self.theta = t
            self.R = eye + a * big_w + b * w2
            self.Jl = eye + b * big_w + c * w2
            self.Jr = eye - b * big_w + c * w2
            self.Jl_inv = eye - big_w / 2 + d * w2
            self.Jr_inv = eye + big_w / 2 + d * w2
            self.dR = [
                self.R * _hat([self.Jr[0, i], self.Jr[1, i], self.Jr[2, i]]) for i in range(3)
            ]
            self.w = wm


def truth(w: Sequence[float]) -> Truth:
    return Truth(w)


FIELDS = ("R", "Jl", "Jr", "Jl_inv", "Jr_inv", "dR0", "dR1", "dR2")


def _field(tr: Truth, name: str) -> Mat:
    return tr.dR[int(name[2])] if name.startswith("dR") else getattr(tr, name)


def theta_conditioning(w: Sequence[float], eps: float) -> dict[str, float]:
    """Per quantity: max entrywise change (metric of `entry_error`, in eps) when θ alone is
    stretched by one relative eps (direction fixed) — the error any method that rounds
    θ = |w| once must allow for. 0 where the quantity does not depend on θ's rounding."""
    a, b = Truth(w), Truth(w, stretch=eps)
    out = {}
    with mp.workdps(30):
        for name in FIELDS:
            x, y = _field(a, name), _field(b, name)
            worst = mp.mpf(0)
            for i in range(3):
                for j in range(3):
                    worst = max(worst, abs(y[i, j] - x[i, j]) / max(mp.mpf(1), abs(x[i, j])))
            out[name] = float(worst) / eps
    return out


def entry_error(
    got: np.ndarray, want: Mat, eps: float, big: float = 1.7976931348623157e308
) -> float:
    """max over entries of |got − want| / max(1, |want|), in units of `eps`.

    This is the project's "entrywise" metric: absolute error for entries of size ≤ 1,
    relative error for larger ones. NaN in `got` gives inf; ±inf is exact where the true entry
    overflows the dtype (|want| > `big`, same sign).
    """
    g = np.asarray(got, dtype=np.float64).reshape(-1)
    rows = [want[i, j] for i in range(want.rows) for j in range(want.cols)]
    worst = 0.0
    with mp.workdps(30):
        for x, y in zip(g, rows, strict=True):
            if math.isinf(x) and abs(y) > big and (x > 0) == (y > 0):
                continue
            if not math.isfinite(x):
                return math.inf
            e = abs(_mpf(x) - y) / max(mp.mpf(1), abs(y))
            worst = max(worst, float(e) / eps)
    return worst


def apply_error(got: np.ndarray, mat: Mat, v: Sequence[float], eps: float) -> float:
    """max_i |got_i − (J v)_i| / Σ_j max(1, |J_ij|)·|v_j|, in units of `eps` (0 for v = 0)."""
    worst = 0.0
    with mp.workdps(60):
        vm = [_mpf(c) for c in v]
        for i in range(3):
            want = sum(mat[i, j] * vm[j] for j in range(3))
            scale = sum(max(mp.mpf(1), abs(mat[i, j])) * abs(vm[j]) for j in range(3))
            x = float(got[i])
            if not math.isfinite(x):
                return math.inf
            if scale == 0:
                if x != 0:
                    return math.inf
                continue
            worst = max(worst, float(abs(_mpf(x) - want) / scale) / eps)
    return worst


def self_check(w: Sequence[float], digits: int = 25) -> None:
    """Raises AssertionError unless the closed forms agree with independent constructions."""
    tr = Truth(w)
    tol = mp.mpf(10) ** (-digits)
    with mp.workdps(tr.dps):
        wm = tr.w
        t = tr.theta
        big_w = _hat(wm)
        r_expm = mp.expm(big_w)
        assert mp.mnorm(r_expm - tr.R, 1) < tol, "R vs expm"
        eye = mp.eye(3)
        for i in range(3):
            e = [mp.mpf(0)] * 3
            e[i] = mp.mpf(1)

            def entry(x: Any, a: int, b: int, i: int = i) -> Any:
                ww = list(wm)
                ww[i] = ww[i] + x
                return mp.expm(_hat(ww))[a, b]

            num = mp.matrix(3, 3)
            for a in range(3):
                for b in range(3):
                    num[a, b] = mp.diff(lambda x, a=a, b=b: entry(x, a, b), 0)
            assert mp.mnorm(num - tr.dR[i], 1) < tol, f"dR/dw{i} vs mp.diff"
            if t != 0:
                ime = (eye - tr.R) * mp.matrix(e)
                cr = [
                    wm[1] * ime[2] - wm[2] * ime[1],
                    wm[2] * ime[0] - wm[0] * ime[2],
                    wm[0] * ime[1] - wm[1] * ime[0],
                ]
                gy = (wm[i] * big_w + _hat(cr)) * tr.R / t**2
                assert mp.mnorm(gy - tr.dR[i], 1) < tol, f"dR/dw{i} vs Gallego-Yezzi"
            col = _vee(tr.R.T * num)
            for k in range(3):
                assert abs(col[k] - tr.Jr[k, i]) < tol, "J_r column vs vee(R^T dR)"
        assert mp.mnorm(mp.inverse(tr.Jl) - tr.Jl_inv, 1) < tol * max(1, mp.mnorm(tr.Jl_inv, 1))
        assert mp.mnorm(mp.inverse(tr.Jr) - tr.Jr_inv, 1) < tol * max(1, mp.mnorm(tr.Jr_inv, 1))
        assert mp.mnorm(tr.R * tr.Jr - tr.Jl, 1) < tol
