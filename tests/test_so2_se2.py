"""SO(2) and SE(2) against a 50-digit oracle (mp.expm of the 3×3 hat; polar-factor angle and
V(θ)⁻¹ p at 50 digits), MLS-style examples and numpy semantics.

Metrics in eps: so2 exp entrywise absolute; so2 log absolute in θ (|θ| ≤ π) ; se2 exp: R
absolute, p_i as |Δp_i| / Σ_j |v_j| (V's entries are ≤ 1); se2 log normwise relative on v and
absolute on θ.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import oracle_se3 as O
from expcoords import se2, so2

F64, F32 = np.float64, np.float32
EPS = {F64: float(np.finfo(F64).eps), F32: float(np.finfo(F32).eps)}
ANGLES = [
    0.0,
    5e-324,
    1e-300,
    1e-12,
    1e-6,
    0.3,
    1.0,
    2.5,
    math.pi - 1e-9,
    math.pi,
    -math.pi + 1e-12,
    3.0,
    -2.0,
]


@pytest.mark.parametrize("dt", [F64, F32], ids=["f64", "f32"])
def test_so2_vs_oracle(dt: type) -> None:
    for t in ANGLES:
        t = dt(t)
        r = so2.exp(t)
        assert r.dtype == dt
        want = np.array(
            [[math.cos(float(t)), -math.sin(float(t))], [math.sin(float(t)), math.cos(float(t))]]
        )
        assert np.max(np.abs(r - want)) <= 1.0 * EPS[dt]
        got = so2.log(r)
        ref = O.so2_log(r.astype(F64))
        assert (
            abs(float(got) - ref) <= 1.0 * EPS[dt] * max(abs(ref), 1e-300)
            or abs(float(got) - ref) <= EPS[dt] * 1e-300
        )
    assert so2.log(-np.eye(2)) == math.pi
    assert so2.log(np.array([[-1.0, 0.0], [-0.0, -1.0]])) == math.pi


@pytest.mark.parametrize("dt", [F64, F32], ids=["f64", "f32"])
def test_se2_vs_oracle(dt: type) -> None:
    rng = np.random.default_rng(21)
    worst_exp = worst_log = 0.0
    for t in ANGLES:
        for scale in (1.0, 1e3):
            xi = np.r_[rng.normal(size=2) * scale, t].astype(dt)
            x = xi.astype(F64)
            g = se2.exp(xi)
            assert g.dtype == dt and np.all(g[2] == [0, 0, 1])
            ge = O.se2_exp(x)
            er = np.max(np.abs(g[:2, :2] - ge[:2, :2])) / EPS[dt]
            ep = np.max(np.abs(g[:2, 2] - ge[:2, 2])) / np.sum(np.abs(x[:2])) / EPS[dt]
            worst_exp = max(worst_exp, er, ep)
            assert er <= 2 and ep <= 3, (t, er, ep)
            got = se2.log(g)
            want = O.se2_log(g.astype(F64))
            ev = np.max(np.abs(got[:2] - want[:2])) / np.max(np.abs(want[:2])) / EPS[dt]
            et = abs(got[2] - want[2]) / EPS[dt]
            worst_log = max(worst_log, ev, et)
            assert ev <= 4 and et <= 2, (t, ev, et)
    print(f"\n  se2 {dt.__name__}: exp {worst_exp:.2f} eps, log {worst_log:.2f} eps")


def test_planar_examples() -> None:
    # A planar revolute joint about the point q: ξ = (q_y, −q_x, 1)·θ fixes q.
    q = np.array([1.0, 2.0])
    for th in (0.3, -1.2, math.pi):
        g = se2.exp(np.r_[q[1], -q[0], 1.0] * th)
        assert np.allclose(se2.act(g, q), q, atol=1e-15)
    # Pure translation is exact; a quarter turn with v = (π/2, 0) reaches (1, 1).
    assert np.all(se2.exp([1.5, -2.0, 0.0]) == [[1, 0, 1.5], [0, 1, -2.0], [0, 0, 1]])
    g = se2.exp([math.pi / 2, 0.0, math.pi / 2])
    assert np.allclose(g[:2, 2], [1.0, 1.0], atol=1e-15)
    assert np.allclose(se2.log(g), [math.pi / 2, 0.0, math.pi / 2], atol=1e-15)
    # SE(2) embeds in SE(3): the z-rotation twist gives the same planar part.
    from expcoords import se3

    xi = np.array([0.7, -0.4, 2.1])
    g3 = se3.exp([xi[0], xi[1], 0.0, 0.0, 0.0, xi[2]])
    g2 = se2.exp(xi)
    assert np.allclose(g3[:2, :2], g2[:2, :2], atol=1e-16) and np.allclose(
        g3[:2, 3], g2[:2, 2], atol=4e-16
    )


def test_group_operations() -> None:
    rng = np.random.default_rng(22)
    a, b = se2.exp(rng.normal(size=(10, 3))), se2.exp(rng.normal(size=(10, 3)))
    assert np.allclose(se2.compose(a, b), a @ b, atol=1e-15)
    assert np.allclose(se2.compose(a, se2.inverse(a)), np.eye(3), atol=1e-15)
    p = rng.normal(size=(10, 2))
    assert np.allclose(se2.act(a, p), np.einsum("nij,nj->ni", a[:, :2, :2], p) + a[:, :2, 2])
    r, s = so2.exp(rng.normal(size=10)), so2.exp(rng.normal(size=10))
    assert np.allclose(so2.compose(r, s), r @ s)
    assert np.array_equal(so2.inverse(r), np.swapaxes(r, -1, -2))
    assert np.allclose(so2.act(r, p), np.einsum("nij,nj->ni", r, p))
    assert np.all(so2.vee(so2.hat(np.array([0.1, -2.0]))) == [0.1, -2.0])
    xi = np.array([1.0, -2.0, 1e-300])
    assert np.all(se2.vee(se2.hat(xi)) == xi)


def test_semantics() -> None:
    rng = np.random.default_rng(23)
    x = rng.normal(size=(7, 3))
    g = se2.exp(x)
    assert all(np.array_equal(g[i], se2.exp(x[i])) for i in range(7))
    assert np.array_equal(se2.exp(np.asfortranarray(x)), g)
    assert np.array_equal(se2.exp(x[::-1]), g[::-1])
    assert se2.exp(x.astype(F32)).dtype == F32 and se2.exp(np.zeros((2, 3), int)).dtype == F64
    assert se2.exp(np.zeros((0, 3))).shape == (0, 3, 3)
    xn = x.copy()
    xn[2, 0] = np.nan
    gn = se2.exp(xn)
    assert np.all(np.isnan(gn[2, :2])) and np.array_equal(np.delete(gn, 2, 0), np.delete(g, 2, 0))
    with pytest.raises(ValueError, match=r"expected `xi` with shape \(\.\.\., 3\)"):
        se2.exp(np.zeros(4))
    with pytest.raises(ValueError, match=r"expected `R` with shape \(\.\.\., 2, 2\)"):
        so2.log(np.zeros((3, 3)))
    bad = np.stack([np.eye(3), np.diag([1.0, -1.0, 1.0])])
    with pytest.raises(ValueError, match=r"`g` at index \(1,\): not a rigid motion"):
        se2.log(bad)
    off = np.eye(3)
    off[2, 1] = 0.1
    with pytest.raises(ValueError, match="bottom row"):
        se2.log(off)
    with pytest.raises(ValueError, match=r"`R` at index \(0,\)"):
        so2.log(np.stack([2 * np.eye(2)]))
    assert so2.log(2 * np.eye(2), check="none") == 0
    assert isinstance(so2.log(np.eye(2)), np.floating)
    assert so2.exp(np.float32(1.0)).dtype == F32
    with pytest.raises(ValueError, match="could not be broadcast"):
        so2.act(np.zeros((3, 2, 2)), np.zeros((2, 2)))
    with pytest.raises(TypeError):
        so2.exp(1j)
