"""High-precision (mpmath, 50+ digits) oracle for expcoords accuracy tests.

The oracle deliberately does NOT share the library's formulas:

* exp: Rodrigues, R = I + (sin t / t) W + ((1 - cos t) / t^2) W^2, with mp.sin / mp.cos on the
  exact mp norm t of the exact input (the library uses a half-angle quaternion route). The working
  precision grows with the input's exponent so that 1 - cos t is accurate for tiny t and t mod 2 pi
  is accurate for huge t. Cross-checked in the oracle self-tests against a truncated power series of
  the matrix exponential and against mp.expm.
* log: the float matrix is first replaced by its exact polar factor (Newton X <- (X + X^-T) / 2 at
  60 digits, determinant-scaled while far from orthogonal); then t = acos((tr - 1) / 2) (asin of the
  skew norm for small t), the axis from the skew part away from pi, and near pi from the dominant
  column of (Q + Q^T) / 2 - cos(t) I with the sign from the skew part. At an exact half turn (skew
  part exactly zero in mp) the first non-zero component of w is made positive (the tie rule).
  The library uses Shepperd's quaternion + atan2; neither appears here.
* nearest rotation: the same Newton polar factor when det > 0; mp.svd_r with the determinant fix
  U diag(1, 1, -1) V otherwise.

Every oracle value is evaluated on the EXACT float input (mpf of each float64 / float32) and
returned as a double-double pair (hi, lo) of float64 arrays, so error measurement is vectorised in
numpy. Values are cached per input (bytes of the element and its dtype) for the whole process.

Error helpers measure in units of eps of the dtype: eps = 2^-52 (float64), 2^-23 (float32).

This module also holds the adversarial input generators shared by the tests and
benchmarks/accuracy_report.py.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Sequence
from typing import Any

import mpmath
import numpy as np

mp = mpmath.mp

DPS = 50  # digits of every returned value
_POLAR_DPS = 60  # digits of the polar iteration and of log
_BITS = int(DPS * 3.33) + 24

EPS: dict[Any, float] = {np.dtype(np.float64): 2.0**-52, np.dtype(np.float32): 2.0**-23}
# smallest normal of each dtype: relative errors use max(|true|, TINY) as denominator, so a result
# in the subnormal range is judged by its absolute error in units of the smallest normal.
TINY: dict[Any, float] = {
    np.dtype(np.float64): float(np.finfo(np.float64).tiny),
    np.dtype(np.float32): float(np.finfo(np.float32).tiny),
}
PI = math.pi
PI_LO = 1.2246467991473532e-16  # pi - fl(pi)


def eps_of(dtype: Any) -> float:
    return EPS[np.dtype(dtype)]


# ---------------------------------------------------------------------------------------------
# small mp helpers on 3x3 nested lists
# ---------------------------------------------------------------------------------------------

Mat = list[list[Any]]


def _mpf(x: Any) -> Any:
    return mp.mpf(float(x))  # exact: float32 -> float is exact, float -> mpf is exact


def _eye() -> Mat:
    return [[mp.mpf(1) if i == j else mp.mpf(0) for j in range(3)] for i in range(3)]


def _matmul(a: Mat, b: Mat) -> Mat:
    return [
        [a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j] for j in range(3)]
        for i in range(3)
    ]


def _transpose(a: Mat) -> Mat:
    return [[a[j][i] for j in range(3)] for i in range(3)]


def _det(a: Mat) -> Any:
    return (
        a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
        - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
        + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0])
    )


def _cofactor(a: Mat) -> Mat:
    """Cofactor matrix; inverse transpose = cofactor / det."""
    c: Mat = [[None] * 3 for _ in range(3)]
    for i in range(3):
        i1, i2 = (i + 1) % 3, (i + 2) % 3
        for j in range(3):
            j1, j2 = (j + 1) % 3, (j + 2) % 3
            c[i][j] = a[i1][j1] * a[i2][j2] - a[i1][j2] * a[i2][j1]
    return c


def _hat(w: Sequence[Any]) -> Mat:
    z = mp.mpf(0)
    return [[z, -w[2], w[1]], [w[2], z, -w[0]], [-w[1], w[0], z]]


def _max_abs(a: Iterable[Any]) -> Any:
    return max(abs(x) for x in a)


def _flat(a: Mat) -> list[Any]:
    return [a[i][j] for i in range(3) for j in range(3)]


# ---------------------------------------------------------------------------------------------
# exp
# ---------------------------------------------------------------------------------------------


def _exp_prec(w: Sequence[float]) -> int:
    mags = [mpmath.mag(x) for x in w if x != 0]
    if not mags:
        return _BITS
    e = max(mags)
    # huge: need t mod 2pi to _BITS bits -> add the exponent; tiny: 1 - cos t cancels 2|e| bits.
    return _BITS + max(0, e) + 2 * max(0, -e) + 16


def exp_mp(w: Sequence[float]) -> Mat:
    """Rodrigues on the exact input at adaptive precision; entries accurate to >= DPS digits
    (absolute), off-diagonal skew part accurate relatively."""
    with mp.workprec(_exp_prec(w)):
        v = [_mpf(x) for x in w]
        t2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2]
        if t2 == 0:
            return _eye()
        t = mp.sqrt(t2)
        a = mp.sin(t) / t
        b = (1 - mp.cos(t)) / t2
        W = _hat(v)
        W2 = _matmul(W, W)
        out = [
            [(1 if i == j else 0) + a * W[i][j] + b * W2[i][j] for j in range(3)] for i in range(3)
        ]
    return [[+x for x in row] for row in out]  # round to the current (caller's) precision


def exp_series_mp(w: Sequence[float], dps: int = 60) -> Mat:
    """Independent cross-check: truncated power series sum W^k / k! (for moderate |w|)."""
    with mp.workdps(dps):
        W = _hat([_mpf(x) for x in w])
        total = _eye()
        term = _eye()
        k = 0
        while True:
            k += 1
            term = [[x / k for x in row] for row in _matmul(term, W)]
            total = [[total[i][j] + term[i][j] for j in range(3)] for i in range(3)]
            if _max_abs(_flat(term)) < mp.mpf(10) ** (-dps - 5) and k > 3:
                break
        return total


# ---------------------------------------------------------------------------------------------
# polar factor / nearest rotation
# ---------------------------------------------------------------------------------------------


def polar_mp(m: Sequence[Sequence[float]]) -> Mat:
    """Exact polar factor of the float matrix (det > 0) by Newton's iteration at _POLAR_DPS digits;
    for det <= 0 the determinant-fixed SVD factor U diag(1, 1, det) V."""
    with mp.workdps(_POLAR_DPS):
        x = [[_mpf(m[i][j]) for j in range(3)] for i in range(3)]
        d = _det(x)
        if d <= 0:
            return _svd_rotation(x)
        tol = mp.mpf(10) ** (-_POLAR_DPS + 8)
        extra = 0
        for _ in range(200):
            cof = _cofactor(x)
            d = _det(x)
            # determinant scaling while far from orthogonal (speeds up far-from-orthogonal input)
            g = mp.cbrt(1 / abs(d)) if abs(d - 1) > mp.mpf("1e-3") else mp.mpf(1)
            new = [[(g * x[i][j] + cof[i][j] / (d * g)) / 2 for j in range(3)] for i in range(3)]
            change = _max_abs(new[i][j] - x[i][j] for i in range(3) for j in range(3))
            x = new
            if change < tol:
                extra += 1
                if extra >= 2:  # two more iterations past convergence (quadratic)
                    break
        else:  # pragma: no cover
            raise RuntimeError("polar iteration did not converge")
        return x


def _svd_rotation(x: Mat) -> Mat:
    a = mp.matrix(x)
    u, _s, v = mp.svd_r(a)
    du = mp.det(u)
    dv = mp.det(v)
    fix = mp.diag([1, 1, 1 if du * dv > 0 else -1])
    r = u * fix * v
    return [[r[i, j] for j in range(3)] for i in range(3)]


# ---------------------------------------------------------------------------------------------
# log of an (mp-exact) rotation
# ---------------------------------------------------------------------------------------------


def log_rotation_mp(q: Mat) -> tuple[list[Any], Any, bool]:
    """(w, theta, tie) for an mp rotation matrix q (orthogonal to ~60 digits)."""
    with mp.workdps(_POLAR_DPS):
        tr = q[0][0] + q[1][1] + q[2][2]
        c = (tr - 1) / 2
        c = min(max(c, mp.mpf(-1)), mp.mpf(1))
        sv = [(q[2][1] - q[1][2]) / 2, (q[0][2] - q[2][0]) / 2, (q[1][0] - q[0][1]) / 2]
        s = mp.sqrt(sv[0] ** 2 + sv[1] ** 2 + sv[2] ** 2)  # = sin(theta)
        tie = False
        if c >= mp.mpf("0.5"):
            if s == 0:
                return [mp.mpf(0)] * 3, mp.mpf(0), False
            theta = mp.asin(s)
            u = [x / s for x in sv]
        elif c > mp.mpf("-0.5"):
            theta = mp.acos(c)
            u = [x / s for x in sv]
        else:
            theta = mp.acos(c)
            m = [
                [(q[i][j] + q[j][i]) / 2 - (c if i == j else 0) for j in range(3)] for i in range(3)
            ]
            j = max(range(3), key=lambda k: m[k][k])
            scale = mp.sqrt(m[j][j] * (1 - c))
            u = [m[i][j] / scale for i in range(3)]
            if s < mp.mpf(10) ** -40:
                tie = True
                theta = +mp.pi
                for x in u:
                    if abs(x) > mp.mpf(10) ** -40:
                        if x < 0:
                            u = [-y for y in u]
                        break
            elif u[0] * sv[0] + u[1] * sv[1] + u[2] * sv[2] < 0:
                u = [-y for y in u]
        return [theta * x for x in u], theta, tie


# ---------------------------------------------------------------------------------------------
# double-double conversion and cached batch front ends
# ---------------------------------------------------------------------------------------------


def _dd(x: Any) -> tuple[float, float]:
    hi = float(x)
    if not math.isfinite(hi):
        return hi, 0.0
    return hi, float(x - mp.mpf(hi))


_CACHE: dict[tuple[Any, ...], Any] = {}


def _cached(kind: str, dtype: Any, key_arr: np.ndarray, fn: Callable[[], Any]) -> Any:
    key = (kind, np.dtype(dtype).str, key_arr.tobytes())
    v = _CACHE.get(key)
    if v is None:
        v = fn()
        _CACHE[key] = v
    return v


def _as_float(a: Any) -> np.ndarray:
    a = np.asarray(a)
    if a.dtype not in (np.float32, np.float64):
        raise TypeError(f"oracle takes float32/float64, got {a.dtype}")
    return a


def exp_dd(w: Any) -> tuple[np.ndarray, np.ndarray]:
    """Oracle exp of every (3,) row of w: (hi, lo) float64 arrays of shape (..., 3, 3)."""
    w = _as_float(w)
    flat = w.reshape(-1, 3)
    hi = np.empty((flat.shape[0], 3, 3))
    lo = np.empty_like(hi)

    def one(row: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        with mp.workdps(DPS):
            r = exp_mp([float(x) for x in row])
            pairs = [_dd(x) for x in _flat(r)]
        return (
            np.array([p[0] for p in pairs]).reshape(3, 3),
            np.array([p[1] for p in pairs]).reshape(3, 3),
        )

    for k, row in enumerate(flat):
        h, l_ = _cached("exp", w.dtype, row, lambda row=row: one(row))
        hi[k], lo[k] = h, l_
    return hi.reshape((*w.shape[:-1], 3, 3)), lo.reshape((*w.shape[:-1], 3, 3))


def exp_float(w: Any) -> np.ndarray:
    """Correctly rounded exp(w) in the dtype of w: an independent source of rotation matrices."""
    w = _as_float(w)
    hi, lo = exp_dd(w)
    if w.dtype == np.float32:
        return _round_dd_to_f32(hi, lo)
    return hi.copy()


def _round_dd_to_f32(hi: np.ndarray, lo: np.ndarray) -> np.ndarray:
    r = hi.astype(np.float32)
    # fix double rounding: hi -> f32 may be off by the lo part near a tie
    err = (hi - r.astype(np.float64)) + lo
    up = np.nextafter(r, np.float32(np.inf))
    dn = np.nextafter(r, np.float32(-np.inf))
    half_up = (up.astype(np.float64) - r.astype(np.float64)) / 2
    half_dn = (r.astype(np.float64) - dn.astype(np.float64)) / 2
    r = np.where(err > half_up, up, r)
    r = np.where(err < -half_dn, dn, r)
    return r


class LogTruth:
    """Oracle log of float matrices: w, theta, axis, polar factor (hi, lo pairs) and tie flags."""

    def __init__(self, n: int, shape: tuple[int, ...]) -> None:
        self.shape = shape
        self.w_hi = np.empty((n, 3))
        self.w_lo = np.empty((n, 3))
        self.theta_hi = np.empty(n)
        self.theta_lo = np.empty(n)
        self.tie = np.empty(n, dtype=bool)
        self.q_hi = np.empty((n, 3, 3))
        self.q_lo = np.empty((n, 3, 3))
        self.axis_hi = np.empty((n, 3))  # unit axis; (1, 0, 0) at theta == 0 (library rule)
        self.axis_lo = np.empty((n, 3))

    def reshape(self) -> LogTruth:
        s = self.shape
        self.w_hi = self.w_hi.reshape((*s, 3))
        self.w_lo = self.w_lo.reshape((*s, 3))
        self.theta_hi = self.theta_hi.reshape(s)
        self.theta_lo = self.theta_lo.reshape(s)
        self.tie = self.tie.reshape(s)
        self.q_hi = self.q_hi.reshape((*s, 3, 3))
        self.q_lo = self.q_lo.reshape((*s, 3, 3))
        self.axis_hi = self.axis_hi.reshape((*s, 3))
        self.axis_lo = self.axis_lo.reshape((*s, 3))
        return self


def _polar_cached(dtype: Any, m: np.ndarray) -> Mat:
    return _cached(
        "polar", dtype, m, lambda: polar_mp([[float(m[i, j]) for j in range(3)] for i in range(3)])
    )


def _log_one(dtype: Any, m: np.ndarray) -> tuple[Any, ...]:
    q = _polar_cached(dtype, m)
    w, theta, tie = log_rotation_mp(q)
    with mp.workdps(DPS):
        wp = [_dd(x) for x in w]
        tp = _dd(theta)
        qp = [_dd(x) for x in _flat(q)]
        ax = [mp.mpf(1), mp.mpf(0), mp.mpf(0)] if theta == 0 else [x / theta for x in w]
        ap = [_dd(x) for x in ax]
    return (
        np.array([p[0] for p in wp]),
        np.array([p[1] for p in wp]),
        tp[0],
        tp[1],
        tie,
        np.array([p[0] for p in qp]).reshape(3, 3),
        np.array([p[1] for p in qp]).reshape(3, 3),
        np.array([p[0] for p in ap]),
        np.array([p[1] for p in ap]),
    )


def log_truth(r: Any) -> LogTruth:
    """Oracle log of every (3, 3) matrix of r (log of its exact polar factor)."""
    r = _as_float(r)
    flat = r.reshape(-1, 3, 3)
    out = LogTruth(flat.shape[0], r.shape[:-2])
    for k, m in enumerate(flat):
        v = _cached("log", r.dtype, m, lambda m=m: _log_one(r.dtype, m))
        out.w_hi[k], out.w_lo[k], out.theta_hi[k], out.theta_lo[k] = v[0], v[1], v[2], v[3]
        out.tie[k], out.q_hi[k], out.q_lo[k] = v[4], v[5], v[6]
        out.axis_hi[k], out.axis_lo[k] = v[7], v[8]
    return out.reshape()


def polar_dd(r: Any) -> tuple[np.ndarray, np.ndarray]:
    """Oracle nearest rotation (det-fixed polar factor) of every (3, 3) matrix: (hi, lo)."""
    r = _as_float(r)
    flat = r.reshape(-1, 3, 3)
    hi = np.empty((flat.shape[0], 3, 3))
    lo = np.empty_like(hi)

    def one(m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        q = _polar_cached(r.dtype, m)
        with mp.workdps(DPS):
            pairs = [_dd(x) for x in _flat(q)]
        return (
            np.array([p[0] for p in pairs]).reshape(3, 3),
            np.array([p[1] for p in pairs]).reshape(3, 3),
        )

    for k, m in enumerate(flat):
        hi[k], lo[k] = _cached("polar_dd", r.dtype, m, lambda m=m: one(m))
    return hi.reshape(r.shape), lo.reshape(r.shape)


def from_axis_angle_dd(axis: Any, angle: Any) -> tuple[np.ndarray, np.ndarray]:
    """Oracle exp(angle * axis / |axis|) with the exact mp normalisation; broadcast like numpy."""
    axis = _as_float(axis)
    angle = _as_float(angle)
    ab, gb = np.broadcast_arrays(axis, angle[..., None])
    fa = ab.reshape(-1, 3)
    fg = gb[..., 0].reshape(-1)
    hi = np.empty((fa.shape[0], 3, 3))
    lo = np.empty_like(hi)
    for k in range(fa.shape[0]):
        a = [float(x) for x in fa[k]]
        g = float(fg[k])

        def one(a: list[float] = a, g: float = g) -> tuple[np.ndarray, np.ndarray]:
            prec = _exp_prec([g]) + 40
            with mp.workprec(prec):
                v = [mp.mpf(x) for x in a]
                n = mp.sqrt(v[0] ** 2 + v[1] ** 2 + v[2] ** 2)
                wv = [mp.mpf(g) * x / n for x in v]
                r = _rodrigues_exact(wv)
            with mp.workdps(DPS):
                pairs = [_dd(x) for x in _flat(r)]
            return (
                np.array([p[0] for p in pairs]).reshape(3, 3),
                np.array([p[1] for p in pairs]).reshape(3, 3),
            )

        key = np.concatenate([fa[k].astype(np.float64), [np.float64(g)]])
        hi[k], lo[k] = _cached("faa", ab.dtype, key, one)
    shape = (*ab.shape[:-1], 3, 3)
    return hi.reshape(shape), lo.reshape(shape)


def _rodrigues_exact(v: list[Any]) -> Mat:
    t2 = v[0] ** 2 + v[1] ** 2 + v[2] ** 2
    if t2 == 0:
        return _eye()
    t = mp.sqrt(t2)
    a = mp.sin(t) / t
    b = (1 - mp.cos(t)) / t2
    W = _hat(v)
    W2 = _matmul(W, W)
    return [[(1 if i == j else 0) + a * W[i][j] + b * W2[i][j] for j in range(3)] for i in range(3)]


def reduced_rotvec_dd(w: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """w reduced mod 2 pi along its axis into the principal ball (mp): (hi, lo, |theta_red|)."""
    w = _as_float(w)
    flat = w.reshape(-1, 3)
    hi = np.empty((flat.shape[0], 3))
    lo = np.empty_like(hi)
    th = np.empty(flat.shape[0])
    for k, row in enumerate(flat):
        with mp.workprec(_exp_prec([float(x) for x in row])):
            v = [_mpf(x) for x in row]
            t = mp.sqrt(v[0] ** 2 + v[1] ** 2 + v[2] ** 2)
            if t == 0:
                red = mp.mpf(0)
            else:
                twopi = 2 * mp.pi
                red = t - twopi * mp.floor(t / twopi + mp.mpf(0.5))  # in [-pi, pi)
            vals = [x / t * red if t != 0 else mp.mpf(0) for x in v]
            with mp.workdps(DPS):
                pairs = [_dd(x) for x in vals]
            th[k] = float(abs(red))
        hi[k] = [p[0] for p in pairs]
        lo[k] = [p[1] for p in pairs]
    return hi.reshape(w.shape), lo.reshape(w.shape), th.reshape(w.shape[:-1])


def cache_size() -> int:
    return len(_CACHE)


# ---------------------------------------------------------------------------------------------
# error helpers (vectorised, in units of eps of `dtype`)
# ---------------------------------------------------------------------------------------------


def _diff_dd(x: Any, hi: np.ndarray, lo: np.ndarray) -> np.ndarray:
    x = np.asarray(x).astype(np.float64)
    with np.errstate(invalid="ignore", over="ignore"):
        return (x - hi) - lo  # x - hi is exact when close (Sterbenz); lo adds one rounding


def entry_err_eps(r: Any, truth: tuple[np.ndarray, np.ndarray], dtype: Any = None) -> np.ndarray:
    """Max entrywise absolute error of (..., 3, 3) r vs (hi, lo), in eps of dtype (default r's)."""
    dtype = np.asarray(r).dtype if dtype is None else dtype
    d = np.abs(_diff_dd(r, *truth))
    e = d.reshape((*d.shape[:-2], 9)).max(axis=-1) / eps_of(dtype)
    return np.where(np.isfinite(np.asarray(r, dtype=np.float64)).all(axis=(-1, -2)), e, np.inf)


def skew_rel_err_eps(
    r: Any, truth: tuple[np.ndarray, np.ndarray], theta: Any, dtype: Any = None
) -> np.ndarray:
    """Error of the skew part (R - R^T)/2 of r relative to max(theta, TINY), in eps: catches a small
    angle exp that returns I (absolute entry errors cannot)."""
    dtype = np.asarray(r).dtype if dtype is None else dtype
    d = _diff_dd(r, *truth)
    sk = (d - np.swapaxes(d, -1, -2)) / 2
    m = np.abs(sk).reshape((*sk.shape[:-2], 9)).max(axis=-1)
    den = np.maximum(np.abs(np.asarray(theta, dtype=np.float64)), TINY[np.dtype(dtype)])
    return m / den / eps_of(dtype)


def _norm3(v: np.ndarray) -> np.ndarray:
    """Overflow/underflow-safe Euclidean norm over the last axis."""
    m = np.abs(v).max(axis=-1)
    safe = np.where((m > 0) & np.isfinite(m), m, 1.0)
    with np.errstate(invalid="ignore", over="ignore"):
        s = np.sqrt(((v / safe[..., None]) ** 2).sum(axis=-1)) * safe
    return np.where(np.isfinite(m), np.where(m > 0, s, 0.0), np.inf)


def vec_rel_err_eps(
    w: Any,
    truth_hi: np.ndarray,
    truth_lo: np.ndarray,
    dtype: Any = None,
    antipodal: Any = None,
) -> np.ndarray:
    """||w - w*|| / max(||w*||, TINY) in eps. Where `antipodal` (bool array) is true, the error is
    min over +-w* (used only where the sign is not determined by the data: theta* within a few eps
    of pi, or a genuine half-turn tie when the sign rule is tested separately)."""
    dtype = np.asarray(w).dtype if dtype is None else dtype
    wf = np.asarray(w, dtype=np.float64)
    den = np.maximum(_norm3(truth_hi), TINY[np.dtype(dtype)])
    e = _norm3(_diff_dd(wf, truth_hi, truth_lo)) / den
    if antipodal is not None:
        e2 = _norm3(_diff_dd(wf, -truth_hi, -truth_lo)) / den
        e = np.where(np.asarray(antipodal), np.minimum(e, e2), e)
    e = e / eps_of(dtype)
    return np.where(np.isfinite(wf).all(axis=-1), e, np.inf)


def vec_abs_err_eps(
    w: Any, truth_hi: np.ndarray, truth_lo: np.ndarray, dtype: Any = None, antipodal: Any = None
) -> np.ndarray:
    """||w - w*|| / max(||w*||, 1) in eps: relative for |w*| >= 1, absolute below."""
    rel = vec_rel_err_eps(w, truth_hi, truth_lo, dtype, antipodal)
    dtype = np.asarray(w).dtype if dtype is None else dtype
    den = np.maximum(_norm3(truth_hi), TINY[np.dtype(dtype)])
    return rel * den / np.maximum(den, 1.0)


def near_pi_window(truth: LogTruth, dtype: Any, k: float = 8.0) -> np.ndarray:
    """True where pi - theta* <= k eps (plus genuine ties): the float data cannot fix the sign."""
    gap = (PI - truth.theta_hi) + (PI_LO - truth.theta_lo)
    return truth.tie | (gap <= k * eps_of(dtype) * PI)


def _two_prod(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    split = 134217729.0
    p = a * b
    a1 = a * split
    ah = a1 - (a1 - a)
    al = a - ah
    b1 = b * split
    bh = b1 - (b1 - b)
    bl = b - bh
    e = ((ah * bh - p) + ah * bl + al * bh) + al * bl
    return p, e


def orth_defect_eps(r: Any, dtype: Any = None) -> np.ndarray:
    """max |R^T R - I| computed (essentially) exactly from the float entries, in eps of dtype."""
    dtype = np.asarray(r).dtype if dtype is None else dtype
    a = np.asarray(r, dtype=np.float64)
    with np.errstate(invalid="ignore", over="ignore"):
        acc_hi = np.zeros((*a.shape[:-2], 3, 3))
        acc_lo = np.zeros_like(acc_hi)
        for k in range(3):
            p, e = _two_prod(a[..., k, :, None], a[..., k, None, :])  # (R^T R)_ij += R_ki R_kj
            s = acc_hi + p
            bb = s - acc_hi
            err = (acc_hi - (s - bb)) + (p - bb)
            acc_hi = s
            acc_lo = acc_lo + err + e
        d = (acc_hi - np.eye(3)) + acc_lo
    out = np.abs(d).reshape((*d.shape[:-2], 9)).max(axis=-1) / eps_of(dtype)
    return np.where(np.isfinite(a).all(axis=(-1, -2)), out, np.inf)


def det_of(r: Any) -> np.ndarray:
    return np.linalg.det(np.asarray(r, dtype=np.float64))


# ---------------------------------------------------------------------------------------------
# adversarial inputs (shared by the tests and benchmarks/accuracy_report.py)
# ---------------------------------------------------------------------------------------------

DBL_MAX = float(np.finfo(np.float64).max)
FLT_MAX = float(np.finfo(np.float32).max)


def unit(v: Sequence[float]) -> np.ndarray:
    a = np.asarray(v, dtype=np.float64)
    return a / np.linalg.norm(a)


def axes(n_random: int = 6, seed: int = 1234) -> np.ndarray:
    """Coordinate axes (both signs), axes with zero components, (1e-300, 0, 1), and random axes."""
    fixed = [
        (1, 0, 0),
        (0, 1, 0),
        (0, 0, 1),
        (-1, 0, 0),
        (0, -1, 0),
        (0, 0, -1),
        unit((1, 1, 1)),
        unit((1, -1, 0)),
        unit((0, 1, 1)),
        (0.6, 0.0, 0.8),
        (0.0, -5 / 13, 12 / 13),
        (1e-300, 0.0, 1.0),
        unit((1, -2, 3)),
        unit((-3, 1e-8, 2)),
    ]
    rng = np.random.default_rng(seed)
    rnd = rng.standard_normal((n_random, 3))
    rnd /= np.linalg.norm(rnd, axis=1, keepdims=True)
    return np.vstack([np.asarray(fixed, dtype=np.float64), rnd])


def rotvecs(thetas: Iterable[float], ax: np.ndarray, dtype: Any = np.float64) -> np.ndarray:
    """All products theta * axis, rounded once to dtype."""
    th = np.asarray(list(thetas), dtype=np.float64)
    w = th[:, None, None] * ax[None, :, :]
    return w.reshape(-1, 3).astype(dtype)


def ulp_walk(w: np.ndarray, k: int) -> np.ndarray:
    """For each row, the rows stepped -k..k ulps (every component stepped together)."""
    w = np.asarray(w)
    out = []
    for row in w:
        down = [row]
        up = [row]
        for _ in range(k):
            down.append(np.nextafter(down[-1], np.zeros_like(row)))
            up.append(np.nextafter(up[-1], np.copysign(np.full_like(row, np.inf), row)))
        out.extend(down[:0:-1])
        out.extend(up)
    return np.asarray(out, dtype=w.dtype)


def tiny_thetas(dtype: Any) -> np.ndarray:
    if np.dtype(dtype) == np.float64:
        special = [
            5e-324,
            1e-320,
            1e-310,
            2.2250738585072014e-308,
            1e-300,
            1e-200,
            1.49e-154,
            1.4916681462400413e-154,
            1e-100,
            1e-20,
            1e-10,
            1.49e-8,
            1.5e-7,
            1e-6,
            1.2e-4,
            1e-3,
        ]
        ls = np.logspace(-323.3, -3, 33)
    else:
        special = [
            1e-45,
            1e-44,
            1e-40,
            1e-38,
            1.1754944e-38,
            1e-30,
            1.08e-19,
            1e-19,
            1e-10,
            3.45e-4,
        ]
        special += [1e-4, 1e-3]
        ls = np.logspace(-44.8, -3, 22)
    return np.unique(np.concatenate([special, ls]).astype(dtype)).astype(np.float64)


def threshold_centers(dtype: Any) -> list[float]:
    """Likely series switch points (f64 and f32 thresholds are checked in both dtypes) plus regime
    edges: 1e-4 and 1e-2 (likely), their halves/doubles (a threshold on theta/2), sqrt(eps), the
    theta^2 underflow edge, the smallest normal, and the Shepperd pivot switches."""
    c = [1e-4, 2e-4, 5e-5, 1e-2, 2e-2, 5e-3, 1e-3, 0.5, 1.0, 2.0]
    c += [PI / 2, 2 * PI / 3]  # Shepperd pivot switches for e_x and (1, 1, 1) / sqrt(3)
    if np.dtype(dtype) == np.float64:
        c += [1.4901161193847656e-08, 1.4916681462400413e-154, 2.2250738585072014e-308, 1e-8]
    else:
        c += [3.4526698e-4, 1.0842022e-19, 1.1754944e-38, 1e-6]
    return c


def near_pi_thetas(dtype: Any, side: int = -1) -> np.ndarray:
    """pi -+ delta for delta in {0, 1, 2, 4 ulp, 1e-15 ... 0.1} (side -1: below pi, +1: above)."""
    dt = np.dtype(dtype)
    p = dt.type(np.pi)
    vals = [p]
    x = p
    for _ in range(4):
        x = np.nextafter(x, dt.type(0) if side < 0 else dt.type(10))
        vals.append(x)
    deltas = [1e-15, 1e-14, 1e-13, 1e-12, 1e-11, 1e-10, 1e-9, 1e-8, 1e-7, 1e-6, 1e-5]
    deltas += [1e-4, 1e-3, 1e-2, 0.03, 0.1]
    if dt == np.float32:
        deltas = [d for d in deltas if d >= 1e-7]
    vals += [dt.type(np.pi + side * d) for d in deltas]
    return np.unique(np.asarray(vals, dtype=dt)).astype(np.float64)


def large_rotvecs(dtype: Any) -> np.ndarray:
    dt = np.dtype(dtype)
    ax = axes(n_random=3, seed=99)[[0, 1, 2, 3, 6, 9, 11, 14, 15, 16]]
    if dt == np.float64:
        th = [2 * PI - 1e-6, 2 * PI, 2 * PI + 1e-6, 3 * PI, 4 * PI, 5.0, 10.0, 20.0, 30.0, 100.0]
        th += [1e3, 1e4, 1e6, 1e8, 1e12, 1e154, 1e300, DBL_MAX]
        extra = [
            [7.741e153] * 3,
            [7.741e153, -7.741e153, 7.741e153],
            [1e154] * 3,
            [1e200, 1e200, -1e200],
            [DBL_MAX] * 3,
            [DBL_MAX, -DBL_MAX, DBL_MAX],
            [DBL_MAX, 1.0, 0.0],
            [DBL_MAX, 5e-324, 0.0],
            [1e308, 1e308, 0.0],
            [-DBL_MAX, 0.0, 0.0],
        ]
    else:
        th = [2 * PI - 1e-3, 2 * PI, 2 * PI + 1e-3, 3 * PI, 4 * PI, 5.0, 10.0, 20.0, 30.0, 100.0]
        th += [1e3, 1e4, 1e6, 1e8, 1e19, 1e30, FLT_MAX]
        extra = [
            [1.1e19] * 3,
            [1e19, -1e19, 1e19],
            [2e19] * 3,
            [FLT_MAX] * 3,
            [FLT_MAX, -FLT_MAX, FLT_MAX],
            [FLT_MAX, 1.0, 0.0],
            [FLT_MAX, 1e-45, 0.0],
            [-FLT_MAX, 0.0, 0.0],
        ]
    w = rotvecs(th, ax, np.float64)
    walk = ulp_walk(rotvecs([2 * PI], ax[[0, 4, 7]], dt), 4).astype(np.float64)
    w = np.vstack([w, walk, np.asarray(extra, dtype=np.float64)])
    with np.errstate(over="ignore"):
        w = w.astype(dt)
    return w[np.isfinite(w).all(axis=1)]


def rotvec_regimes(dtype: Any) -> dict[str, np.ndarray]:
    """Named batches of rotation vectors, every one an adversarial regime."""
    dt = np.dtype(dtype)
    rng = np.random.default_rng(2024)
    ax = axes()
    walk_ax = ax[[0, 6, 11, 14, 15]]
    out: dict[str, np.ndarray] = {}
    out["tiny"] = rotvecs(tiny_thetas(dt), ax, dt)
    walks = []
    for c in threshold_centers(dt):
        walks.append(ulp_walk(rotvecs([c], walk_ax, dt), 6))
    out["thresholds"] = np.vstack(walks)
    n = 240
    th = np.concatenate([rng.uniform(1e-3, PI - 0.1, n - 40), np.geomspace(1e-3, 1.0, 40)])
    rax = rng.standard_normal((n, 3))
    rax /= np.linalg.norm(rax, axis=1, keepdims=True)
    out["moderate"] = (th[:, None] * rax).astype(dt)
    near = np.vstack(
        [rotvecs(near_pi_thetas(dt, -1), ax, dt), rotvecs(near_pi_thetas(dt, +1), ax, dt)]
    )
    pi_walk = ulp_walk(rotvecs([np.pi], ax[[0, 1, 2, 6, 11, 14]], dt), 4)
    out["near_pi"] = np.vstack([near, pi_walk])
    out["large"] = large_rotvecs(dt)
    return out


def exp_oracle_meaningful(w: np.ndarray) -> np.ndarray:
    """Where theta * eps is small enough that the oracle's entries are a meaningful reference."""
    th = _norm3(np.asarray(w, dtype=np.float64))
    return th * eps_of(np.asarray(w).dtype) < 1e-2


def exp_tol(theta: np.ndarray, dtype: Any) -> np.ndarray:
    """Entrywise exp target in eps: f64 4 (theta <= 10) else 4 * theta (conditioning of sin/cos
    and of the rounded norm); f32 8 (theta <= 10) else 8 * theta."""
    base = 4.0 if np.dtype(dtype) == np.float64 else 8.0
    th = np.asarray(theta, dtype=np.float64)
    with np.errstate(over="ignore"):
        return np.where(th <= 10.0, base, base * th)


def rotation_regimes(dtype: Any) -> dict[str, np.ndarray]:
    """Named batches of (nearly exact) rotation matrices: correctly rounded oracle exp of the rotvec
    regimes (large folded to moderate), plus exact-entry specials."""
    dt = np.dtype(dtype)
    rv = rotvec_regimes(dt)
    out = {k: exp_float(v) for k, v in rv.items() if k != "large"}
    lg = rv["large"][exp_oracle_meaningful(rv["large"])]
    out["large_folded"] = exp_float(lg)
    out["pythagorean_near_pi"] = pythagorean_near_pi(dt)
    out["exact_specials"] = exact_special_rotations().astype(dt)
    return out


def pythagorean_near_pi(dtype: Any) -> np.ndarray:
    """Rational rotations c = -(m^2 - 1)/(m^2 + 1), s = 2m/(m^2 + 1) about each axis
    (theta ~ pi - 2/m), entries rounded once; m = 2^k up to 2^26."""
    mats = []
    for k in range(1, 27):
        m = mp.mpf(2) ** k
        with mp.workdps(40):
            c = float(-(m * m - 1) / (m * m + 1))
            s = float(2 * m / (m * m + 1))
        for sgn in (1.0, -1.0):
            base = np.array([[c, -sgn * s, 0.0], [sgn * s, c, 0.0], [0.0, 0.0, 1.0]])
            for perm in ([0, 1, 2], [1, 2, 0], [2, 0, 1]):
                p = np.eye(3)[perm]
                mats.append(p.T @ base @ p)
    return np.asarray(mats).astype(dtype)


def exact_special_rotations() -> np.ndarray:
    """Signed permutation matrices with det +1 (exact integer rotations: all 24)."""
    import itertools

    out = []
    for perm in itertools.permutations(range(3)):
        for signs in itertools.product((1.0, -1.0), repeat=3):
            m = np.zeros((3, 3))
            for i, j in enumerate(perm):
                m[i, j] = signs[i]
            if np.linalg.det(m) > 0:
                out.append(m)
    return np.asarray(out)


PYTHAGOREAN_U = [
    (1, 2, 2, 3),
    (2, 3, 6, 7),
    (1, 4, 8, 9),
    (4, 4, 7, 9),
    (2, 6, 9, 11),
    (6, 6, 7, 11),
    (3, 4, 12, 13),
    (2, 10, 11, 15),
    (3, 4, 0, 5),
    (0, 5, 12, 13),
    (8, 0, 15, 17),
]


def half_turns(dtype: Any) -> np.ndarray:
    """Half turns 2 u u^T - I for exact rational u (rounded once, exactly symmetric) over all sign
    patterns and the face/edge diagonal dyadic ones (exact); every one a genuine tie."""
    import itertools

    mats = []
    for a, b, c, d in PYTHAGOREAN_U:
        for perm in itertools.permutations((a, b, c)):
            for sg in itertools.product((1, -1), repeat=2):
                u = [mp.mpf(perm[0]) / d, sg[0] * mp.mpf(perm[1]) / d, sg[1] * mp.mpf(perm[2]) / d]
                with mp.workdps(40):
                    m = [
                        [float(2 * u[i] * u[j] - (1 if i == j else 0)) for j in range(3)]
                        for i in range(3)
                    ]
                mats.append(m)
    for v in [(1, 1, 0), (1, -1, 0), (0, 1, 1), (0, 1, -1), (1, 0, 1), (1, 0, -1)]:
        u = np.asarray(v, dtype=np.float64)
        mats.append(np.outer(u, u) - np.eye(3))  # 2 (u/sqrt2)(u/sqrt2)^T - I, exact
    for i in range(3):
        mats.append(2 * np.outer(np.eye(3)[i], np.eye(3)[i]) - np.eye(3))
    arr = np.unique(np.asarray(mats, dtype=np.float64), axis=0)
    return arr.astype(dtype)


def signed_zero_half_turns(dtype: Any) -> np.ndarray:
    """diag half turns and the (1, 1, 0) half turn with every sign pattern of their zero entries."""
    import itertools

    bases = [np.diag([1.0, -1.0, -1.0]), np.diag([-1.0, 1.0, -1.0]), np.diag([-1.0, -1.0, 1.0])]
    bases += [np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])]
    out = []
    for b in bases:
        zeros = np.argwhere(b == 0)
        for signs in itertools.product((1.0, -1.0), repeat=len(zeros)):
            m = b.copy()
            for (i, j), s in zip(zeros, signs, strict=True):
                m[i, j] = s * 0.0
            out.append(m)
    return np.asarray(out).astype(dtype)


def perturbed(
    thetas: Sequence[float], deltas: Sequence[float], dtype: Any, n_axes: int = 6, seed: int = 7
) -> tuple[np.ndarray, np.ndarray]:
    """exp(w) + delta N(0, 1) for each theta x delta x axis: (matrices, delta per matrix)."""
    rng = np.random.default_rng(seed)
    ax = np.vstack([axes(n_random=0)[[0, 6]], axes(n_random=n_axes, seed=seed)[14:]])
    mats = []
    dl = []
    for t in thetas:
        base = exp_float(rotvecs([t], ax, dtype))
        for d in deltas:
            noise = rng.standard_normal(base.shape)
            m = (base.astype(np.float64) + d * noise).astype(dtype)
            mats.append(m)
            dl.append(np.full(m.shape[0], d))
    return np.concatenate(mats), np.concatenate(dl)


# ---------------------------------------------------------------------------------------------
# measurements: the library (passed in as a module) against the oracle; used by tests and report
# ---------------------------------------------------------------------------------------------


def measure_exp(so3: Any, w: np.ndarray) -> dict[str, np.ndarray]:
    """Errors of so3.exp on the batch w (one call). Entry errors are NaN where the oracle is not
    meaningful (theta * eps >= 1e-2)."""
    r = so3.exp(w)
    t = exp_dd(w)
    th = _norm3(np.asarray(w, dtype=np.float64))
    ok = exp_oracle_meaningful(w)
    entry = np.where(ok, entry_err_eps(r, t, w.dtype), np.nan)
    skew = np.where(ok & (th <= 0.03), skew_rel_err_eps(r, t, th, w.dtype), np.nan)
    return {
        "out": r,
        "theta": th,
        "entry": entry,
        "tol": exp_tol(th, w.dtype),
        "skew": skew,
        "orth": orth_defect_eps(r, w.dtype),
        "det": det_of(r),
        "finite": np.isfinite(r).all(axis=(-1, -2)),
    }


def measure_log(so3: Any, r: np.ndarray, check: str = "raise") -> dict[str, Any]:
    """Errors of so3.log on the batch r (one call) vs log(polar(r)), plus the exp(log(r)) round trip
    vs polar(r) and the principal-ball excess (|w| - pi) / (pi eps)."""
    w = so3.log(r, check=check)
    truth = log_truth(r)
    win = near_pi_window(truth, r.dtype)
    rel = vec_rel_err_eps(w, truth.w_hi, truth.w_lo, r.dtype, antipodal=win)
    rt = entry_err_eps(so3.exp(w), (truth.q_hi, truth.q_lo), r.dtype)
    ball = (_norm3(np.asarray(w, dtype=np.float64)) - PI) / (PI * eps_of(r.dtype))
    return {"out": w, "truth": truth, "window": win, "rel": rel, "roundtrip": rt, "ball": ball}


def measure_axis_angle(so3: Any, r: np.ndarray) -> dict[str, Any]:
    """Angle relative error and axis error ||a - a*|| (both in eps) of so3.axis_angle."""
    axis, angle = so3.axis_angle(r)
    truth = log_truth(r)
    win = near_pi_window(truth, r.dtype)
    ang = np.asarray(angle, dtype=np.float64)
    den = np.maximum(np.abs(truth.theta_hi), TINY[np.dtype(r.dtype)])
    ang_err = np.abs((ang - truth.theta_hi) - truth.theta_lo) / den / eps_of(r.dtype)
    ax_err = vec_rel_err_eps(axis, truth.axis_hi, truth.axis_lo, r.dtype, antipodal=win)
    # below theta* = tiny / eps the rotation vector itself has fewer than p significant bits, so the
    # axis is only checked for being a unit vector there
    ax_min = TINY[np.dtype(r.dtype)] / eps_of(r.dtype)
    measurable = (truth.theta_hi >= ax_min) | (truth.theta_hi == 0)
    unit_err = np.abs(_norm3(np.asarray(axis, dtype=np.float64)) - 1) / eps_of(r.dtype)
    return {
        "axis": axis,
        "angle": angle,
        "truth": truth,
        "angle_err": ang_err,
        "axis_err": np.where(measurable, ax_err, np.nan),
        "axis_unit_err": unit_err,
    }


def measure_nearest(so3: Any, m: np.ndarray) -> dict[str, np.ndarray]:
    q = so3.nearest_rotation(m)
    t = polar_dd(m)
    return {
        "out": q,
        "entry": entry_err_eps(q, t, m.dtype),
        "orth": orth_defect_eps(q, m.dtype),
        "det": det_of(q),
    }


def worst(err: np.ndarray, inputs: np.ndarray, tol: Any = None, label: str = "") -> str:
    """A failure message naming the worst input (largest err / tol) exactly (repr of its floats)."""
    e = np.asarray(err, dtype=np.float64)
    fe = np.where(np.isnan(e), -np.inf, e).reshape(-1)
    t = np.broadcast_to(np.asarray(1.0 if tol is None else tol, dtype=np.float64), e.shape)
    t = t.reshape(-1)
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        ratio = np.where(
            fe > t, np.where(np.isfinite(fe), fe / np.maximum(t, 1e-300), np.inf), fe / t
        )
    i = int(np.argmax(np.where(np.isnan(ratio), -np.inf, ratio)))
    arr = np.asarray(inputs)
    x = arr.reshape((e.size, *arr.shape[e.ndim :]))[i]
    nbad = "" if tol is None else f", {int(np.sum(fe > t))} of {e.size} over tolerance"
    return (
        f"{label}: {float(fe[i]):.4g} eps (tolerance {float(t[i]):.4g}) at index {i}{nbad}; "
        f"max {float(fe.max()):.4g}; input ({x.dtype}) = {x.tolist()!r}"
    )


def assert_le(err: np.ndarray, tol: Any, inputs: np.ndarray, label: str) -> None:
    e = np.asarray(err, dtype=np.float64)
    bad = ~(np.where(np.isnan(e), -np.inf, e) <= tol)
    assert not bad.any(), worst(e, inputs, tol, label)
