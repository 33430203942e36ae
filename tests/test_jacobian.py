"""SO(3) Jacobians, their inverses and the derivative of exp, against a 50-digit mpmath oracle.

Metric ("entrywise"): for a matrix result M and the oracle's M*, in units of the dtype's eps,

    err = max_ij |M_ij − M*_ij| / max(1, |M*_ij|)

(absolute error for entries up to 1, relative for larger ones). For the apply forms y = J v:
max_i |y_i − (J* v)_i| / Σ_j max(1, |J*_ij|)·|v_j|.

Tolerance: base + 2·κ, where κ (from the oracle, `theta_conditioning`) is how much the exact
result moves, in the same metric, when θ = |w| alone is stretched by one relative eps. Any
method that rounds θ once (≤ 1.75 eps relative for a 3-term norm) pays that; κ is ~0 for
the quantities and regimes where θ's rounding does not matter, and large near the poles of the
inverses (θ = 2πk) and for large θ (exp itself is θ·eps-conditioned there). Where κ·eps > 1e-4
the result is not determined by the float input to better than 1e-4 relative (e.g. f32 at
θ = 1e8, or f64 exp at θ = 1e20): there only finiteness is checked (`ILL`). base = 2 eps for
the four Jacobians (f64), 4 eps32 (f32), 3 eps / 4 eps32 for the apply forms and for
exp_derivative (see `EXP_DERIVATIVE_BASE`).
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
import pytest

import oracle_jacobian as O
from expcoords import so3

F64, F32 = np.float64, np.float32
EPS = {F64: float(np.finfo(F64).eps), F32: float(np.finfo(F32).eps)}
BASE = {F64: 2.0, F32: 4.0}
APPLY_BASE = {F64: 3.0, F32: 4.0}
# exp_derivative = exp(w) @ hat(J_r e_i): near θ = π the matrix exp contributes up to ~2.3 eps
# beyond its θ-conditioning (measured), so the f64 base is 3 eps, not the 2 eps goal.
EXP_DERIVATIVE_BASE = {F64: 3.0, F32: 4.0}

MATRICES: dict[str, Callable[..., np.ndarray]] = {
    "Jl": so3.left_jacobian,
    "Jr": so3.right_jacobian,
    "Jl_inv": so3.left_jacobian_inv,
    "Jr_inv": so3.right_jacobian_inv,
}
APPLIES: dict[str, Callable[..., np.ndarray]] = {
    "Jl": so3.left_jacobian_apply,
    "Jr": so3.right_jacobian_apply,
    "Jl_inv": so3.left_jacobian_inv_apply,
    "Jr_inv": so3.right_jacobian_inv_apply,
}
DTYPES = [F64, F32]


def _directions(rng: np.random.Generator, n: int) -> np.ndarray:
    d = rng.normal(size=(n, 3))
    return d / np.linalg.norm(d, axis=1, keepdims=True)


def _vectors(thetas: list[float], dtype: type, seed: int, per: int = 2) -> np.ndarray:
    """For each θ: two coordinate axes (θ exact), a diagonal direction and `per` random ones."""
    rng = np.random.default_rng(seed)
    out = []
    diag = np.array([1.0, -1.0, 1.0]) / math.sqrt(3.0)
    for t in thetas:
        out.append(np.array([t, 0.0, 0.0]))
        out.append(np.array([0.0, 0.0, -t]))
        out.append(diag * t)
        out.extend(d * t for d in _directions(rng, per))
    return np.array(out, dtype=np.float64).astype(dtype)


def _walk(t0: float, dtype: type, k: int = 3) -> list[float]:
    """t0 rounded to dtype and its k neighbours on each side (±1 ulp steps)."""
    t = dtype(t0)
    lo, hi = [t], [t]
    for _ in range(k):
        lo.append(np.nextafter(lo[-1], dtype(0)))
        hi.append(np.nextafter(hi[-1], dtype(np.inf)))
    return [float(x) for x in sorted(set(lo + hi))]


def _regimes(dtype: type) -> dict[str, list[float]]:
    pi = math.pi
    if dtype is F64:
        tiny = [5e-324, 1e-310, 1e-300, 1.49e-154, 1e-100, 1e-30, 1e-16, 1e-8, 1e-5, 1e-3]
        switches = [*_walk(1e-4, F64), *_walk(1.0, F64), *_walk(2.0, F64)]
        huge = [1e20, 3.2733906078961419e150, 1e154, 1e200, 1e300, 1.7e308]
    else:
        tiny = [1e-45, 1e-40, 1e-38, 1e-30, 1e-20, 1e-10, 1e-6, 1e-3]
        switches = [*_walk(1e-2, F32), *_walk(1.0, F32), *_walk(2.0, F32)]
        huge = [1e10, 1.1529215e18, 1e20, 1e30, 3.4e38]
    return {
        "tiny": tiny,
        "moderate": [0.01, 0.1, 0.5, 0.77, 1.3, 1.7, 2.2, 2.9],
        "near_pi": [pi - d for d in (0.0, 1e-15, 1e-12, 1e-9, 1e-6, 1e-3, 0.1)]
        + [float(np.nextafter(dtype(pi), dtype(4))), 3.5],
        "pi_to_2pi": [3.3, 4.0, 4.7, 5.5, 6.0, 6.2],
        "near_2pi": [2 * pi + d for d in (-1e-3, -1e-6, -1e-9, 1e-9, 1e-6, 1e-3)],
        "large": [10.0, 12.5, 100.0, 4 * pi, 1e4, 1e8],
        "huge": huge,
        "switches": switches,
    }


def _cases(dtype: type) -> list[tuple[str, np.ndarray]]:
    cases = []
    for seed, (name, thetas) in enumerate(_regimes(dtype).items()):
        cases.extend((name, w) for w in _vectors(thetas, dtype, seed))
    return cases


CASES = {dt: _cases(dt) for dt in DTYPES}
WORST: dict[tuple[str, str, str], tuple[float, float]] = {}


ILL = 1e-4
ALLOW = 2.0


def _ok(e: float, base: float, kappa: float, eps: float, near_overflow: bool = False) -> bool:
    if kappa * eps > ILL:
        # Not determined by the input: finite, unless the true entries are within a factor 10
        # of overflow (then a computed value past the largest float is as good as any).
        return math.isfinite(e) or near_overflow
    return e <= base + ALLOW * kappa


def _record(kind: str, dt: type, regime: str, e: float, kappa: float) -> None:
    """Keeps the worst raw error where θ's rounding is negligible (κ ≤ 0.25) and the worst
    error beyond the allowance (e − 2κ) elsewhere."""
    key = (kind, dt.__name__, regime)
    raw, beyond = WORST.get(key, (0.0, 0.0))
    if kappa <= 0.25:
        raw = max(raw, e)
    else:
        beyond = max(beyond, e - ALLOW * kappa)
    WORST[key] = (raw, beyond)


@pytest.mark.parametrize("dt", DTYPES, ids=["f64", "f32"])
@pytest.mark.parametrize("name", list(MATRICES))
def test_jacobian_matrices_vs_oracle(dt: type, name: str) -> None:
    cases = CASES[dt]
    ws = np.array([w for _, w in cases])
    got = MATRICES[name](ws)
    assert got.dtype == dt and got.shape == (len(cases), 3, 3)
    failures = []
    for (regime, w), m in zip(cases, got, strict=True):
        tr = O.truth(w)
        kappa = O.theta_conditioning(w, EPS[dt])[name]
        big = float(np.finfo(dt).max)
        want = getattr(tr, name)
        e = O.entry_error(m, want, EPS[dt], big)
        near = max(abs(float(x)) for x in want) > big / 10
        if kappa * EPS[dt] <= ILL:
            _record(name, dt, regime, e, kappa)
        if not _ok(e, BASE[dt], kappa, EPS[dt], near):
            failures.append((regime, w.tolist(), e, kappa))
    assert not failures, failures[:10]


@pytest.mark.parametrize("dt", DTYPES, ids=["f64", "f32"])
def test_exp_derivative_vs_oracle(dt: type) -> None:
    cases = CASES[dt]
    ws = np.array([w for _, w in cases])
    got = so3.exp_derivative(ws)
    assert got.dtype == dt and got.shape == (len(cases), 3, 3, 3)
    failures = []
    for (regime, w), d in zip(cases, got, strict=True):
        tr = O.truth(w)
        kappa = O.theta_conditioning(w, EPS[dt])
        for i in range(3):
            e = O.entry_error(d[i], tr.dR[i], EPS[dt])
            k = kappa[f"dR{i}"]
            if k * EPS[dt] <= ILL:
                _record("dR", dt, regime, e, k)
            if not _ok(e, EXP_DERIVATIVE_BASE[dt], k, EPS[dt]):
                failures.append((regime, w.tolist(), i, e, k))
    assert not failures, failures[:10]


@pytest.mark.parametrize("dt", DTYPES, ids=["f64", "f32"])
@pytest.mark.parametrize("name", list(APPLIES))
def test_apply_forms_vs_oracle(dt: type, name: str) -> None:
    rng = np.random.default_rng(7)
    cases = CASES[dt]
    ws = np.array([w for _, w in cases])
    vs = rng.normal(size=ws.shape).astype(dt)
    vs[::5] = np.array([1.0, 0.0, 0.0])  # exactly along an axis, sometimes along w
    got = APPLIES[name](ws, vs)
    assert got.dtype == dt and got.shape == ws.shape
    failures = []
    for (regime, w), v, y in zip(cases, vs, got, strict=True):
        tr = O.truth(w)
        kappa = O.theta_conditioning(w, EPS[dt])[name]
        e = O.apply_error(y, getattr(tr, name), v, EPS[dt])
        if regime == "huge" and name.endswith("inv") and not math.isfinite(e):
            # (J⁻¹ v) ~ θ·|v| can genuinely overflow near the largest floats.
            continue
        if kappa * EPS[dt] <= ILL:
            _record(name + "_apply", dt, regime, e, kappa)
        if not _ok(e, APPLY_BASE[dt], kappa, EPS[dt]):
            failures.append((regime, w.tolist(), v.tolist(), e, kappa))
    assert not failures, failures[:10]


def test_theta_conditioning_is_small_where_theta_does_not_matter() -> None:
    # Sanity of the allowance: it must not hide errors in the easy regimes.
    for w in ([1e-8, 0, 0], [0.1, -0.2, 0.3], [0.0, 1.0, 0.0]):
        k = O.theta_conditioning(np.array(w), EPS[F64])
        assert max(k.values()) < 1.1, (w, k)


def test_worst_errors_summary(capsys: pytest.CaptureFixture[str]) -> None:
    """Print the worst error beyond the θ allowance per (quantity, dtype, regime)."""
    if not WORST:
        pytest.skip("run with the accuracy tests")
    with capsys.disabled():
        print("\nworst error in eps (entrywise metric): raw where κ <= 0.25 | e - 2κ elsewhere")
        for (kind, dt, regime), (raw, beyond) in sorted(WORST.items()):
            print(f"  {kind:14s} {dt:8s} {regime:10s} {raw:6.2f} | {beyond:6.2f}")


# --- oracle self-check (independent constructions) ------------------------------------


@pytest.mark.parametrize(
    "w",
    [
        [0.3, -0.2, 0.5],
        [0.0, 0.0, 1e-6],
        [2.0, 1.0, -2.0],
        [math.pi - 1e-3, 0.0, 0.0],
        [4.0, 3.0, 1.0],
    ],
)
def test_oracle_self_check(w: list[float]) -> None:
    O.self_check(w)


# --- exact specials, symmetries and identities ----------------------------------------


@pytest.mark.parametrize("dt", DTYPES, ids=["f64", "f32"])
def test_identity_at_zero_bitwise(dt: type) -> None:
    z = np.zeros(3, dtype=dt)
    for f in MATRICES.values():
        assert np.array_equal(f(z), np.eye(3, dtype=dt))
    assert np.array_equal(so3.exp_derivative(z), so3.hat(np.eye(3, dtype=dt)))


@pytest.mark.parametrize("dt", DTYPES, ids=["f64", "f32"])
def test_transpose_and_negation_bitwise(dt: type) -> None:
    ws = np.array([w for _, w in CASES[dt]])
    jl, jr = so3.left_jacobian(ws), so3.right_jacobian(ws)
    assert np.array_equal(jr, np.swapaxes(jl, -1, -2))
    assert np.array_equal(jr, so3.left_jacobian(-ws))
    kl, kr = so3.left_jacobian_inv(ws), so3.right_jacobian_inv(ws)
    assert np.array_equal(kr, np.swapaxes(kl, -1, -2), equal_nan=True)
    assert np.array_equal(kr, so3.left_jacobian_inv(-ws), equal_nan=True)


def test_identities_numerically() -> None:
    rng = np.random.default_rng(11)
    ws = _directions(rng, 200) * rng.uniform(0.0, 6.0, size=(200, 1))
    r = so3.exp(ws)
    jl, jr = so3.left_jacobian(ws), so3.right_jacobian(ws)
    assert np.max(np.abs(jl - r @ jr)) < 8 * EPS[F64]
    kl, kr = so3.left_jacobian_inv(ws), so3.right_jacobian_inv(ws)
    bound = 16 * EPS[F64] * np.maximum(1.0, np.abs(kl).max(axis=(1, 2)))
    assert np.all(np.abs(jl @ kl - np.eye(3)).max(axis=(1, 2)) < bound)
    assert np.all(np.abs(kr @ jr - np.eye(3)).max(axis=(1, 2)) < bound)
    d = so3.exp_derivative(ws)
    for i in range(3):
        want = r @ so3.hat(jr[:, :, i])
        assert np.max(np.abs(d[:, i] - want)) < 4 * EPS[F64]
    # The apply forms agree with the matrices.
    vs = rng.normal(size=ws.shape)
    for name, f in APPLIES.items():
        want = np.einsum("nij,nj->ni", MATRICES[name](ws), vs)
        assert np.allclose(f(ws, vs), want, rtol=0, atol=1e-13), name


def test_finite_difference_smoke() -> None:
    w = np.array([0.4, -0.7, 1.1])
    h = 1e-6
    d = so3.exp_derivative(w)
    for i in range(3):
        e = np.zeros(3)
        e[i] = h
        fd = (so3.exp(w + e) - so3.exp(w - e)) / (2 * h)
        assert np.allclose(fd, d[i], atol=1e-8)
    # Left/right definitions: exp(w + δ) ≈ exp(J_l δ) exp(w) ≈ exp(w) exp(J_r δ).
    delta = np.array([1e-7, -2e-7, 3e-7])
    a = so3.exp(w + delta)
    assert np.allclose(a, so3.exp(so3.left_jacobian(w) @ delta) @ so3.exp(w), atol=1e-13)
    assert np.allclose(a, so3.exp(w) @ so3.exp(so3.right_jacobian(w) @ delta), atol=1e-13)
    # d log on the right: log(R exp(δ)) ≈ log R + J_r⁻¹(log R) δ.
    lw = so3.log(so3.exp(w))
    got = so3.log(so3.exp(w) @ so3.exp(delta))
    assert np.allclose(got, lw + so3.right_jacobian_inv(lw) @ delta, atol=1e-13)
    got = so3.log(so3.exp(delta) @ so3.exp(w))
    assert np.allclose(got, lw + so3.left_jacobian_inv(lw) @ delta, atol=1e-13)


# --- poles and non-finite values --------------------------------------------------------


@pytest.mark.parametrize("dt", DTYPES, ids=["f64", "f32"])
def test_poles_of_the_inverses_are_huge_but_finite(dt: type) -> None:
    for k in (1, 2, 3):
        for t in _walk(2 * math.pi * k, dt, 2):
            w = np.array([0.0, t, 0.0], dtype=dt)
            for f in (so3.left_jacobian_inv, so3.right_jacobian_inv):
                m = f(w)
                assert np.all(np.isfinite(m))
                assert np.abs(m).max() > (1e14 if dt is F64 else 1e5) / k
            assert np.all(np.isfinite(so3.left_jacobian(w)))
            assert np.all(np.isfinite(so3.exp_derivative(w)))


@pytest.mark.parametrize("dt", DTYPES, ids=["f64", "f32"])
def test_nan_and_inf_propagate_to_their_element_only(dt: type) -> None:
    ws = np.array([[0.1, 0.2, 0.3], [np.nan, 0, 0], [0, np.inf, 0], [1, 2, 3]], dtype=dt)
    for f in [*MATRICES.values(), so3.exp_derivative]:
        out = f(ws)
        assert np.all(np.isnan(out[1])) and np.all(np.isnan(out[2]))
        assert np.all(np.isfinite(out[0])) and np.all(np.isfinite(out[3]))
        assert np.array_equal(out[0], f(ws[0])) and np.array_equal(out[3], f(ws[3]))
    vs = np.array([[1, 0, 0], [1, 0, 0], [0, 0, 1], [np.nan, 0, 0]], dtype=dt)
    for f in APPLIES.values():
        out = f(ws, vs)
        assert np.all(np.isnan(out[1:])) and np.all(np.isfinite(out[0]))


# --- numpy semantics --------------------------------------------------------------------

ALL_UNARY = [*MATRICES.values(), so3.exp_derivative]


@pytest.mark.parametrize("f", ALL_UNARY, ids=lambda f: f.__name__)
def test_dtypes_and_shapes_unary(f: Callable[..., np.ndarray]) -> None:
    tail = (3, 3, 3) if f is so3.exp_derivative else (3, 3)
    assert f([0.1, 0.2, 0.3]).dtype == F64
    assert f([1, 2, 3]).dtype == F64
    assert f(np.array([True, False, True])).dtype == F64
    assert f(np.ones(3, dtype=np.float16)).dtype == F32
    assert f(np.ones(3, dtype=F32)).dtype == F32
    assert f(np.ones(3)).shape == tail
    assert f(np.ones((0, 3))).shape == (0, *tail)
    assert f(np.ones((2, 4, 3))).shape == (2, 4, *tail)
    assert isinstance(f(np.ones(3)), np.ndarray)
    with pytest.raises(TypeError):
        f(np.ones(3, dtype=complex))
    with pytest.raises(ValueError, match=r"expected `w` with shape \(\.\.\., 3\), got \(4,\)"):
        f(np.ones(4))
    with pytest.raises(ValueError, match="`w`"):
        f(np.ones((3, 2)))


@pytest.mark.parametrize("f", ALL_UNARY, ids=lambda f: f.__name__)
def test_layouts_and_batch_equal_scalar_bitwise(f: Callable[..., np.ndarray]) -> None:
    rng = np.random.default_rng(5)
    base = rng.normal(size=(6, 3)) * 2.0
    ref = f(base)
    for i in range(len(base)):
        assert np.array_equal(ref[i], f(base[i]))
    assert np.array_equal(f(np.asfortranarray(base)), ref)
    assert np.array_equal(f(base[::-1])[::-1], ref)
    big = np.zeros((6, 6))
    big[:, ::2] = base
    assert np.array_equal(f(big[:, ::2]), ref)
    ro = base.copy()
    ro.flags.writeable = False
    assert np.array_equal(f(ro), ref)
    assert np.array_equal(f(base.astype(">f8")), ref)
    t = np.asfortranarray(rng.normal(size=(3, 5)))  # (5, 3) view of F-order data is C-like
    assert np.array_equal(f(t.T), f(np.ascontiguousarray(t.T)))


@pytest.mark.parametrize("f", list(APPLIES.values()), ids=lambda f: f.__name__)
def test_apply_broadcasting_dtypes_and_errors(f: Callable[..., np.ndarray]) -> None:
    rng = np.random.default_rng(9)
    w = rng.normal(size=(4, 1, 3))
    v = rng.normal(size=(1, 5, 3))
    out = f(w, v)
    assert out.shape == (4, 5, 3) and out.dtype == F64
    for a in range(4):
        for b in range(5):
            assert np.array_equal(out[a, b], f(w[a, 0], v[0, b]))
    assert f(np.ones((1, 1, 3)), np.ones((4, 1, 3))).shape == (4, 1, 3)
    assert f(np.ones(3), np.ones((2, 3))).shape == (2, 3)
    assert f(np.ones((2, 3)), np.ones(3)).shape == (2, 3)
    assert f(np.ones((0, 3)), np.ones(3)).shape == (0, 3)
    # dtypes: float32 only when both are float32.
    w32, v32 = w.astype(F32), v.astype(F32)
    assert f(w32, v32).dtype == F32
    assert f(w32, v).dtype == F64 and f(w, v32).dtype == F64
    assert f([1, 2, 3], [0, 1, 0]).dtype == F64
    # layouts
    w4, v4 = w[:, 0], v[0, :4, ::-1]
    assert np.array_equal(f(np.asfortranarray(w4), v4), f(w4.copy(), v4.copy()))
    with pytest.raises(ValueError, match="expected `w` with shape"):
        f(np.ones(4), np.ones(3))
    with pytest.raises(ValueError, match="expected `v` with shape"):
        f(np.ones(3), np.ones((2, 2)))
    with pytest.raises(ValueError, match="could not be broadcast"):
        f(np.ones((2, 3)), np.ones((3, 3)))
    with pytest.raises(TypeError):
        f(np.ones(3), np.ones(3, dtype=complex))
