"""SE(3): exp, log, group operations, adjoint, screws, interpolation, numpy semantics.

Oracle: `oracle_se3` (mp.expm of the 4×4 hat at 80 digits; log by Newton on mp.expm).
Metrics, in units of the dtype's eps:
* exp: R entrywise absolute (entries <= 1); p_i as |Δp_i| / Σ_j max(1, |J*_ij|)·|v_j| (the
  so3 apply-form metric; J* the oracle's SO(3) left Jacobian) — scale-free in |v|.
* log: normwise relative, ‖Δω‖∞/‖ω*‖∞ and ‖Δv‖∞/‖v*‖∞.
"""

from __future__ import annotations

import math
import threading

import numpy as np
import pytest

import oracle_se3 as O
from expcoords import se3, so3

F64, F32 = np.float64, np.float32
EPS = {F64: float(np.finfo(F64).eps), F32: float(np.finfo(F32).eps)}
WORST: dict[str, float] = {}


def _record(key: str, e: float) -> None:
    WORST[key] = max(WORST.get(key, 0.0), e)


def _unit(rng: np.random.Generator) -> np.ndarray:
    d = rng.normal(size=3)
    return d / np.linalg.norm(d)


def _regimes() -> dict[str, list[np.ndarray]]:
    rng = np.random.default_rng(6)
    out: dict[str, list[np.ndarray]] = {}
    out["pure_translation"] = [
        np.r_[rng.normal(size=3) * s, 0, 0, 0] for s in (1e-300, 1, 1e3, 1e30)
    ]
    out["tiny_rotation_large_translation"] = [
        np.r_[rng.normal(size=3) * 1e3, t * _unit(rng)] for t in (5e-324, 1e-300, 1e-12, 1e-8, 1e-4)
    ] + [np.r_[1e6, -2e6, 3e5, 1e-9, 0, 0]]
    out["moderate"] = [
        np.r_[rng.normal(size=3) * 2, t * _unit(rng)] for t in (0.1, 0.7, 1.5, 2.5, 3.0)
    ]
    near = [math.pi - d for d in (1e-12, 1e-8, 1e-4, 1e-2)]
    out["near_pi"] = [np.r_[rng.normal(size=3), t * _unit(rng)] for t in near] + [
        np.r_[1.0, 2.0, 3.0, 0, 0, math.pi - 1e-9]
    ]
    return out


CASES = [(k, x) for k, v in _regimes().items() for x in v]


@pytest.mark.parametrize(
    ("regime", "xi"), CASES, ids=[f"{k}-{i}" for i, (k, _) in enumerate(CASES)]
)
def test_exp_vs_oracle(regime: str, xi: np.ndarray) -> None:
    g = se3.exp(xi)
    ge = O.exp(xi)
    jl = O.jacobians(xi)["Jl"][:3, :3]
    assert np.all(g[3] == [0, 0, 0, 1])
    er = float(np.max(np.abs(g[:3, :3] - ge[:3, :3]))) / EPS[F64]
    scale = np.maximum(1, np.abs(jl)) @ np.abs(xi[:3])
    scale = np.where(scale == 0, np.finfo(float).tiny, scale)
    ep = float(np.max(np.abs(g[:3, 3] - ge[:3, 3]) / scale)) / EPS[F64]
    _record(f"exp f64 {regime}", max(er, ep))
    assert er <= 4 and ep <= 3, (er, ep)


@pytest.mark.parametrize(
    ("regime", "xi"), CASES, ids=[f"{k}-{i}" for i, (k, _) in enumerate(CASES)]
)
def test_log_vs_oracle(regime: str, xi: np.ndarray) -> None:
    g = se3.exp(xi)
    got = se3.log(g)
    want = O.log(g, got)
    ew = (
        float(np.max(np.abs(got[3:] - want[3:])) / max(np.max(np.abs(want[3:])), 1e-320)) / EPS[F64]
    )
    ev = float(np.max(np.abs(got[:3] - want[:3])) / np.max(np.abs(want[:3]))) / EPS[F64]
    if not np.any(want[3:]):
        ew = 0.0
    _record(f"log f64 {regime}", max(ew, ev))
    assert ew <= 3 and ev <= 4, (ew, ev)


@pytest.mark.parametrize(("regime", "xi"), CASES[::2], ids=[f"{k}" for k, _ in CASES[::2]])
def test_float32_exp_log(regime: str, xi: np.ndarray) -> None:
    x32 = xi.astype(F32)
    if not np.all(np.isfinite(x32)):
        pytest.skip("not representable in float32")
    x = x32.astype(F64)
    g = se3.exp(x32)
    assert g.dtype == F32
    ge = O.exp(x)
    jl = O.jacobians(x)["Jl"][:3, :3]
    scale = np.maximum(1, np.abs(jl)) @ np.abs(x[:3])
    scale = np.where(scale == 0, np.finfo(float).tiny, scale)
    er = float(np.max(np.abs(g[:3, :3] - ge[:3, :3]))) / EPS[F32]
    ep = float(np.max(np.abs(g[:3, 3] - ge[:3, 3]) / scale)) / EPS[F32]
    _record(f"exp f32 {regime}", max(er, ep))
    assert er <= 8 and ep <= 8, (er, ep)
    got = se3.log(g)
    assert got.dtype == F32
    want = O.log(g.astype(F64), got.astype(F64))
    ev = 0.0
    if np.any(want[:3]):
        ev = float(np.max(np.abs(got[:3] - want[:3])) / np.max(np.abs(want[:3]))) / EPS[F32]
    ew = 0.0
    if np.any(want[3:]):
        ew = float(np.max(np.abs(got[3:] - want[3:])) / np.max(np.abs(want[3:]))) / EPS[F32]
    _record(f"log f32 {regime}", max(ev, ew))
    assert ev <= 8 and ew <= 4, (ev, ew)


def test_exact_specials() -> None:
    assert np.all(se3.exp(np.zeros(6)) == np.eye(4))
    assert np.all(se3.log(np.eye(4)) == 0)
    v = np.array([1.5, -2.0, 1e300])
    g = se3.exp(np.r_[v, 0, 0, 0])
    assert np.all(g[:3, 3] == v) and np.all(g[:3, :3] == np.eye(3))
    assert np.all(se3.log(g) == np.r_[v, 0, 0, 0])
    # A half turn about z with a translation: the sign rule of so3.log, v exact to rounding.
    g = np.diag([-1.0, -1.0, 1.0, 1.0])
    g[:3, 3] = [0.0, 0.0, 2.0]
    xi = se3.log(g)
    assert np.allclose(xi, [0, 0, 2, 0, 0, math.pi], rtol=0, atol=4e-16)
    assert np.allclose(se3.exp(xi), g, atol=4e-16)


def test_mls_revolute_and_prismatic_joints() -> None:
    """MLS §2.3: revolute ξ = (−ω × q, ω): exp(ξθ) = [[R, (I − R) q], [0, 1]]; prismatic
    ξ = (v, 0): exp(ξθ) = [[I, v θ], [0, 1]]; a screw of pitch h adds h θ ω."""
    rng = np.random.default_rng(1)
    for _ in range(5):
        w, q, th = _unit(rng), rng.normal(size=3), rng.uniform(-3, 3)
        xi = np.r_[-np.cross(w, q), w] * th
        g = se3.exp(xi)
        r = so3.exp(w * th)
        assert np.allclose(g[:3, :3], r, atol=4e-16)
        assert np.allclose(g[:3, 3], (np.eye(3) - r) @ q, atol=8e-16)
        h = 0.3
        g2 = se3.exp(np.r_[-np.cross(w, q) + h * w, w] * th)
        assert np.allclose(g2[:3, 3], (np.eye(3) - r) @ q + h * th * w, atol=1e-15)
        v = rng.normal(size=3)
        gp = se3.exp(np.r_[v * th, 0, 0, 0])
        assert np.all(gp[:3, :3] == np.eye(3)) and np.allclose(gp[:3, 3], v * th, rtol=1e-16)
    # The worked SCARA-like example: rotate about z through (0, l, 0), l = 2, by π/2.
    xi = np.r_[-np.cross([0, 0, 1.0], [0, 2.0, 0]), 0, 0, 1] * (math.pi / 2)
    g = se3.exp(xi)
    assert np.allclose(se3.act(g, [0.0, 2.0, 0.0]), [0.0, 2.0, 0.0], atol=1e-15)
    assert np.allclose(se3.act(g, [0.0, 0.0, 0.0]), [2.0, 2.0, 0.0], atol=1e-15)


def test_group_operations_and_adjoint_identity() -> None:
    rng = np.random.default_rng(2)
    xs = np.concatenate([rng.normal(size=(20, 3)) * 3, rng.normal(size=(20, 3))], axis=1)
    g = se3.exp(xs)
    h = se3.exp(xs[::-1] * 0.7)
    assert np.allclose(se3.compose(g, h), g @ h, atol=1e-14)
    assert np.all(se3.compose(g, h)[..., 3, :] == [0, 0, 0, 1])
    assert np.allclose(se3.compose(g, se3.inverse(g)), np.eye(4), atol=1e-14)
    pts = rng.normal(size=(20, 3))
    assert np.allclose(se3.act(g, pts), np.einsum("nij,nj->ni", g[:, :3, :3], pts) + g[:, :3, 3])
    ad = se3.adjoint(g)
    # exp(Ad_g ξ) = g exp(ξ) g⁻¹ and g hat(ξ) g⁻¹ = hat(Ad_g ξ)
    eta = rng.normal(size=(20, 6))
    lhs = se3.exp(np.einsum("nij,nj->ni", ad, eta))
    rhs = g @ se3.exp(eta) @ se3.inverse(g)
    assert np.allclose(lhs, rhs, atol=1e-12)
    assert np.allclose(
        se3.hat(np.einsum("nij,nj->ni", ad, eta)), g @ se3.hat(eta) @ se3.inverse(g), atol=1e-13
    )
    # Ad of a composition is the product of adjoints.
    assert np.allclose(se3.adjoint(g @ h), ad @ se3.adjoint(h), atol=1e-12)


def test_hat_vee_and_omega_first() -> None:
    xi = np.array([1.0, -2.0, 3.0, 1e-300, 0.5, -7.0])
    assert np.all(se3.vee(se3.hat(xi)) == xi)
    assert np.all(se3.from_omega_first(se3.to_omega_first(xi)) == xi)
    assert np.all(se3.to_omega_first(xi) == np.r_[xi[3:], xi[:3]])
    h = se3.hat(xi)
    assert np.all(h[3] == 0) and np.all(h[:3, 3] == xi[:3])


def test_screw_round_trips_and_chasles() -> None:
    rng = np.random.default_rng(3)
    for _ in range(30):
        xi = np.r_[rng.normal(size=3), rng.normal(size=3) * rng.choice([1e-6, 1.0, 3.0])]
        q, u, h, m = se3.to_screw(xi)
        assert abs(np.linalg.norm(u) - 1) < 4e-16
        assert np.allclose(se3.from_screw(q, u, h, m), xi, rtol=1e-9, atol=1e-14)
        # q lies on the axis: the motion moves q along u only (Chasles).
        g = se3.exp(xi)
        d = se3.act(g, q) - q
        assert np.allclose(d, h * m * u, atol=1e-9 * max(1, np.abs(q).max()))
    q, u, h, m = se3.to_screw([0.0, 0.0, 2.0, 0.0, 0.0, 0.0])
    assert h == np.inf and m == 2 and np.all(u == [0, 0, 1]) and np.all(q == 0)
    assert np.all(se3.from_screw(q, u, h, m) == [0, 0, 2, 0, 0, 0])
    q, u, h, m = se3.to_screw(np.zeros(6))
    assert h == np.inf and m == 0 and np.all(u == [1, 0, 0])
    with pytest.raises(ValueError, match="axis"):
        se3.from_screw([0, 0, 0], [0, 0, 0], 1.0, 1.0)
    # batch and broadcasting
    out = se3.from_screw(np.zeros((4, 3)), [0.0, 0.0, 1.0], [0.0, 1.0, 2.0, np.inf], 1.0)
    assert out.shape == (4, 6) and np.all(out[3] == [0, 0, 1, 0, 0, 0])


def test_interpolate() -> None:
    rng = np.random.default_rng(4)
    a = se3.exp(rng.normal(size=6))
    b = se3.exp(rng.normal(size=6))
    assert np.all(se3.interpolate(a, b, 0.0) == a)
    assert np.allclose(se3.interpolate(a, b, 1.0), b, atol=1e-14)
    ts = np.linspace(0, 1, 5)
    path = se3.interpolate(a, b, ts)
    assert path.shape == (5, 4, 4)
    # constant twist: successive relative motions are equal
    rel = se3.log(se3.compose(se3.inverse(path[:-1]), path[1:]))
    assert np.allclose(rel, rel[0], atol=1e-13)
    bad = np.eye(4)
    bad[3, 0] = 1
    with pytest.raises(ValueError, match="`g2`"):
        se3.interpolate(a, bad, 0.5)


def test_log_checks() -> None:
    g = np.eye(4)
    g[3, 0] = 0.5
    with pytest.raises(ValueError, match=r"`g`: not a rigid motion: bottom row"):
        se3.log(g)
    assert np.all(se3.log(g, check="none") == 0)
    r = np.stack([np.eye(4), np.diag([-1.0, 1, 1, 1])])
    with pytest.raises(ValueError, match=r"`g` at index \(1,\): not a rigid motion"):
        se3.log(r)
    noisy = se3.exp([0.1, 0.2, 0.3, 0.4, 0.5, 0.6]) + np.r_[[1e-3] * 12, [0] * 4].reshape(4, 4)
    p = se3.log(noisy, check="project")
    assert np.all(np.isfinite(p))
    with pytest.raises(ValueError, match="check"):
        se3.log(np.eye(4), check="maybe")


FUNCS_UNARY = [
    (se3.exp, (6,)),
    (se3.log, (4, 4)),
    (se3.hat, (6,)),
    (se3.vee, (4, 4)),
    (se3.inverse, (4, 4)),
    (se3.adjoint, (4, 4)),
    (se3.to_omega_first, (6,)),
    (se3.left_jacobian, (6,)),
    (se3.left_jacobian_inv, (6,)),
]


def _sample(tail: tuple[int, ...], n: int, rng: np.random.Generator) -> np.ndarray:
    if tail == (6,):
        return rng.normal(size=(n, 6))
    return se3.exp(rng.normal(size=(n, 6)))


@pytest.mark.parametrize(("f", "tail"), FUNCS_UNARY, ids=lambda x: getattr(x, "__name__", ""))
def test_numpy_semantics(f, tail) -> None:  # type: ignore[no-untyped-def]
    rng = np.random.default_rng(5)
    x = _sample(tail, 12, rng)
    y = f(x)
    # batch == scalar bitwise
    assert all(np.array_equal(y[i], f(x[i])) for i in range(12))
    # shapes: leading dims and empty batches
    assert f(x.reshape((3, 4, *tail))).shape == (3, 4, *y.shape[1:])
    assert f(np.zeros((0, *tail))).shape == (0, *y.shape[1:])
    # layouts: F-order, strided, negative stride bitwise equal
    xf = np.asfortranarray(x.reshape((3, 4, *tail)))
    assert np.array_equal(f(xf), f(np.ascontiguousarray(xf)))
    big = np.repeat(x, 2, axis=0)[::2]
    assert np.array_equal(f(big), y)
    assert np.array_equal(f(x[::-1]), y[::-1])
    # float32 stays float32, ints become float64
    assert f(x.astype(F32)).dtype == F32
    ints = np.zeros((2, 6), dtype=int) if tail == (6,) else np.stack([np.eye(4, dtype=int)] * 2)
    assert f(ints).dtype == F64
    # NaN isolated
    xn = x.copy()
    xn[3].flat[1] = np.nan
    yn = f(xn)
    assert np.isnan(yn[3]).any() and np.array_equal(np.delete(yn, 3, 0), np.delete(y, 3, 0))
    # wrong trailing shape names the argument
    with pytest.raises(ValueError, match=r"expected `\w+` with shape \(\.\.\., "):
        f(np.zeros((2, 5)))
    with pytest.raises(TypeError):
        f(np.zeros(tail, dtype=complex))


def test_binary_broadcasting_and_errors() -> None:
    rng = np.random.default_rng(7)
    g = se3.exp(rng.normal(size=(4, 1, 6)))
    h = se3.exp(rng.normal(size=(1, 5, 6)))
    c = se3.compose(g, h)
    assert c.shape == (4, 5, 4, 4)
    assert np.array_equal(c[2, 3], se3.compose(g[2, 0], h[0, 3]))
    assert se3.act(g, rng.normal(size=(5, 3))).shape == (4, 5, 3)
    assert se3.compose(g.astype(F32), h.astype(F32)).dtype == F32
    assert se3.compose(g.astype(F32), h).dtype == F64
    with pytest.raises(ValueError, match="could not be broadcast"):
        se3.compose(np.zeros((3, 4, 4)), np.zeros((2, 4, 4)))
    with pytest.raises(ValueError, match="`points`"):
        se3.act(np.eye(4), np.zeros(4))


def test_out_and_threads() -> None:
    rng = np.random.default_rng(8)
    x = rng.normal(size=(5000, 6))
    out = np.empty((5000, 4, 4))
    r = se3.exp(x, out=out)
    assert r is out and np.array_equal(out, se3.exp(x))
    serial = se3.log(out)
    results: list[np.ndarray] = []

    def work() -> None:
        results.append(se3.log(out))

    ts = [threading.Thread(target=work) for _ in range(4)]
    for t in ts:
        t.start()
    for t in ts:
        t.join()
    assert all(np.array_equal(r, serial) for r in results)


def test_huge_and_non_finite() -> None:
    g = se3.exp([1e300, 1e300, 1e300, 1e300, -1e300, 1e300])
    assert np.all(np.isfinite(g[:3, :3])) and np.all(g[3] == [0, 0, 0, 1])
    g = se3.exp([np.inf, 0, 0, 0, 0, 0])
    assert np.all(np.isnan(g[:3])) and np.all(g[3] == [0, 0, 0, 1])
    assert np.all(np.isnan(se3.log(g, check="none")))


def test_worst_errors_summary(capsys: pytest.CaptureFixture[str]) -> None:
    with capsys.disabled():
        for k in sorted(WORST):
            print(f"\n  {k}: {WORST[k]:.2f} eps", end="")
        print()
