"""Group operations: compose, inverse, act, plus, minus, distance, adjoint (vs numpy / mpmath)."""

from __future__ import annotations

import mpmath as mp
import numpy as np
import pytest

from expcoords import so3
from test_toolkit_oracle import EPS, err_eps, mp_exp, mp_log, mpmat

RNG = np.random.default_rng(5)


def rotations(n: int, dtype: type = np.float64) -> np.ndarray:
    return so3.random(n, rng=RNG, dtype=dtype)


def test_compose_inverse_act_adjoint_match_numpy() -> None:
    a, b = rotations(50), rotations(50)
    assert np.allclose(so3.compose(a, b), a @ b, atol=4e-16, rtol=0)
    assert np.all(so3.inverse(a) == np.swapaxes(a, -1, -2))
    v = RNG.standard_normal((50, 3))
    assert np.allclose(so3.act(a, v), np.einsum("nij,nj->ni", a, v), atol=1e-15, rtol=0)
    assert np.all(so3.adjoint(a) == a)
    w = RNG.standard_normal((50, 3))
    assert np.allclose(so3.plus(a, w), a @ so3.exp(w), atol=4e-16, rtol=0)


def test_broadcasting_shapes_and_errors() -> None:
    a = rotations(4).reshape(4, 1, 3, 3)
    b = rotations(5)
    assert so3.compose(a, b).shape == (4, 5, 3, 3)
    assert so3.act(a, np.ones((5, 3))).shape == (4, 5, 3)
    assert so3.distance(a, b).shape == (4, 5)
    assert so3.minus(b[0], b).shape == (5, 3)
    assert so3.compose(np.eye(3), np.zeros((0, 3, 3))).shape == (0, 3, 3)
    with pytest.raises(ValueError, match="could not be broadcast together with shapes"):
        so3.compose(rotations(2), rotations(3))
    with pytest.raises(ValueError, match=r"expected `v` with shape \(\.\.\., 3\), got \(4,\)"):
        so3.act(np.eye(3), np.ones(4))
    with pytest.raises(ValueError, match="expected `R2` with shape"):
        so3.compose(np.eye(3), np.eye(4))
    with pytest.raises(TypeError):
        so3.compose(np.eye(3), np.eye(3) + 0j)


def test_float32_stays_float32_and_promotes_with_float64() -> None:
    a = rotations(3, np.float32)
    assert so3.compose(a, a).dtype == np.float32
    assert so3.act(a, np.ones(3, np.float32)).dtype == np.float32
    assert so3.distance(a, a).dtype == np.float32
    assert so3.minus(a, a).dtype == np.float32
    assert so3.inverse(a).dtype == np.float32
    assert so3.compose(a, a.astype(np.float64)).dtype == np.float64
    assert so3.compose(np.eye(3, dtype=int), np.eye(3, dtype=int)).dtype == np.float64


def test_nan_stays_in_its_element() -> None:
    a = rotations(3)
    a[1, 0, 0] = np.nan
    for out in (so3.compose(a, a), so3.inverse(a), so3.plus(a, np.zeros(3))):
        assert np.all(np.isnan(out[1])) and np.all(np.isfinite(out[[0, 2]]))
    d = so3.distance(a, a)
    assert np.isnan(d[1]) and np.all(np.isfinite(d[[0, 2]]))
    m = so3.minus(a, a)
    assert np.all(np.isnan(m[1])) and np.all(np.isfinite(m[[0, 2]]))


def test_check_names_argument_and_index() -> None:
    good = rotations(3)
    bad = good.copy()
    bad[2] = np.diag([-1.0, 1.0, 1.0])
    with pytest.raises(ValueError, match=r"`R2` at index \(2,\): not a rotation"):
        so3.minus(good, bad)
    with pytest.raises(ValueError, match=r"`R1` at index \(2,\)"):
        so3.distance(bad, good)
    so3.distance(bad, good, check="none")
    assert np.all(so3.distance(2 * good, good, check="project") < 1e-15)
    with pytest.raises(ValueError, match="`check` must be"):
        so3.minus(good, good, check="nope")


def near_pi_pairs(dtype: type) -> list[tuple[np.ndarray, np.ndarray]]:
    pairs = []
    for delta in [0.0, 1e-15, 1e-12, 1e-8, 1e-4, 1e-2]:
        for axis in ([1.0, 0.0, 0.0], [0.0, 0.6, 0.8], [1e-300, 0.0, 1.0], RNG.normal(size=3)):
            u = np.asarray(axis) / np.linalg.norm(axis)
            a = so3.exp(RNG.normal(size=3)).astype(dtype)
            b = so3.plus(a, ((np.pi - delta) * u).astype(dtype))
            pairs.append((a, b))
    return pairs


def tiny_pairs(dtype: type) -> list[tuple[np.ndarray, np.ndarray]]:
    out = []
    for t in [1e-300, 1e-100, 1e-20, 1e-10, 1e-6, 1e-3, 0.5, 2.0]:
        if dtype == np.float32 and t < 1e-30:
            continue
        u = RNG.normal(size=3)
        w = (t * u / np.linalg.norm(u)).astype(dtype)
        out.append((np.eye(3, dtype=dtype), so3.exp(w)))
    return out


@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_distance_and_minus_against_oracle(dtype: type) -> None:
    worst_d_rel, worst_m = 0.0, 0.0
    for a, b in near_pi_pairs(dtype) + tiny_pairs(dtype):
        A, B = mpmat(a), mpmat(b)
        t, _ = mp_log(A.T * B)
        got = so3.distance(a, b)
        assert got.dtype == dtype
        rel = float(abs(mp.mpf(float(got)) - t) / t) / EPS[np.dtype(dtype)] if t else 0.0
        worst_d_rel = max(worst_d_rel, rel)
        # minus(b, a) = log(aᵀ b); error relative to θ.
        t2, w2 = mp_log(A.T * B)
        m = so3.minus(b, a)
        if t2 > mp.mpf("1e-3") and abs(t2 - mp.pi) < mp.mpf("1e-7"):
            continue  # the axis of a float-rounded near-half-turn is ill-conditioned
        if t2:
            worst_m = max(worst_m, err_eps(m, w2, np.dtype(dtype)) / float(max(t2, 1e-300)))
    assert worst_d_rel <= 4, worst_d_rel
    assert worst_m <= 8, worst_m


def test_distance_exact_half_turn_and_symmetry() -> None:
    assert so3.distance(np.eye(3), np.diag([1.0, -1.0, -1.0])) == np.pi
    assert so3.distance(
        np.eye(3, dtype=np.float32), np.diag([-1.0, -1.0, 1.0]).astype(np.float32)
    ) == np.float32(np.pi)
    assert so3.distance(np.eye(3), np.eye(3)) == 0.0
    a, b = rotations(100), rotations(100)
    assert np.allclose(so3.distance(a, b), so3.distance(b, a), atol=4e-16, rtol=0)


def test_plus_minus_round_trip() -> None:
    a, b = rotations(200), rotations(200)
    d = so3.minus(a, b)
    assert np.all(np.linalg.norm(d, axis=-1) <= np.pi)
    assert np.allclose(so3.plus(b, d), a, atol=1e-14, rtol=0)
    # exact rotation vector against the oracle exp
    w = np.array([0.3, -0.2, 0.1])
    R = so3.plus(np.eye(3), w)
    assert err_eps(R, list(mp_exp(w)), np.dtype(np.float64)) <= 4
