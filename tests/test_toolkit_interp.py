"""slerp, random and mean: endpoints, constant speed, near-π pairs, uniformity, known centres."""

from __future__ import annotations

import mpmath as mp
import numpy as np
import pytest
from scipy import stats
from scipy.spatial.transform import Rotation, Slerp

from expcoords import so3
from test_toolkit_oracle import EPS, mp_exp, mp_log, mpmat

RNG = np.random.default_rng(23)


def test_slerp_endpoints_exact_and_broadcast() -> None:
    a, b = so3.random(10, rng=RNG), so3.random(10, rng=RNG)
    assert np.all(so3.slerp(a, b, 0.0) == a)
    assert np.all(so3.slerp(a, b, 1.0) == b)
    t = np.linspace(0, 1, 7)
    out = so3.slerp(a[:, None], b[:, None], t)
    assert out.shape == (10, 7, 3, 3)
    assert np.all(out[:, 0] == a) and np.all(out[:, -1] == b)
    with pytest.raises(ValueError, match="could not be broadcast together"):
        so3.slerp(a, b, np.ones(3))
    f32 = a.astype(np.float32)
    assert so3.slerp(f32, f32, 0.5).dtype == np.float32
    assert so3.slerp(f32, f32, np.float64(0.5)).dtype == np.float64
    assert so3.slerp(f32, f32, np.ones(10)).dtype == np.float64


def test_slerp_matches_scipy() -> None:
    a, b = so3.random(50, rng=RNG), so3.random(50, rng=RNG)
    t = RNG.uniform(size=50)
    ours = so3.slerp(a, b, t)
    for i in range(50):
        s = Slerp([0, 1], Rotation.from_matrix(np.stack([a[i], b[i]])))(t[i]).as_matrix()
        assert np.allclose(ours[i], s, atol=2e-15, rtol=0)


@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_slerp_constant_speed_near_pi(dtype: type) -> None:
    eps = EPS[np.dtype(dtype)]
    for delta in [1e-3, 1e-6, 1e-9, 0.0]:
        u = RNG.normal(size=3)
        u /= np.linalg.norm(u)
        a = so3.exp(RNG.normal(size=3)).astype(dtype)
        b = so3.plus(a, ((np.pi - delta) * u).astype(dtype))
        total = so3.distance(a, b)
        t = np.linspace(0, 1, 11).astype(dtype)
        m = so3.slerp(a, b, t)
        d = so3.distance(a, m)
        assert np.all(np.abs(d - t * total) <= 16 * eps), (delta, d - t * total)
        # the midpoint is equidistant from both ends
        mid = m[5]
        assert abs(float(so3.distance(mid, a)) - float(so3.distance(mid, b))) <= 16 * eps


def test_slerp_against_oracle() -> None:
    worst = 0.0
    for _ in range(10):
        a, b = so3.random(rng=RNG), so3.random(rng=RNG)
        t = float(RNG.uniform())
        A = mpmat(a)
        _, w = mp_log(A.T * mpmat(b))
        want = A * mp_exp(np.array([float(mp.mpf(t) * x) for x in w]))
        got = so3.slerp(a, b, t)
        worst = max(
            worst,
            max(abs(mp.mpf(float(got[i, j])) - want[i, j]) for i in range(3) for j in range(3)),
        )
    assert float(worst) / EPS[np.dtype(np.float64)] <= 8


def test_random_is_uniform_and_reproducible() -> None:
    R = so3.random(20000, rng=1)
    assert R.shape == (20000, 3, 3) and R.dtype == np.float64
    assert np.all(so3.is_rotation(R))
    _, angle = so3.axis_angle(R)
    # angle density (1 - cos θ)/π on [0, π]: CDF (θ - sin θ)/π
    ks = stats.kstest(angle, lambda x: (x - np.sin(x)) / np.pi)
    assert ks.pvalue > 1e-3, ks
    axis, _ = so3.axis_angle(R)
    for k in range(3):  # each axis component is uniform on [-1, 1]
        assert stats.kstest(axis[:, k], stats.uniform(-1, 2).cdf).pvalue > 1e-3
    assert np.all(so3.random((2, 3), rng=5) == so3.random((2, 3), rng=np.random.default_rng(5)))
    assert so3.random(rng=0).shape == (3, 3)
    assert so3.random(4, rng=0, dtype=np.float32).dtype == np.float32
    with pytest.raises(TypeError):
        so3.random(2, dtype=np.int64)


def noisy_cloud(centre: np.ndarray, n: int, sigma: float, dtype: type = np.float64) -> np.ndarray:
    w = RNG.normal(size=(n, 3)) * sigma
    w = np.concatenate([w, -w])  # symmetric noise: the mean is exactly the centre
    return so3.plus(centre, w).astype(dtype)


@pytest.mark.parametrize("method", ["geodesic", "chordal"])
def test_mean_recovers_centre(method: str) -> None:
    c = so3.random((4,), rng=RNG)
    R = np.stack([noisy_cloud(c[i], 50, 0.3) for i in range(4)])
    m = so3.mean(R, method=method)
    assert m.shape == (4, 3, 3)
    assert np.all(so3.distance(m, c) < 1e-13)
    # asymmetric noise: close to the centre within the sampling error
    w = RNG.normal(size=(500, 3)) * 0.05
    m = so3.mean(so3.plus(c[0], w), method=method)
    assert float(so3.distance(m, c[0])) < 0.02
    f32 = so3.mean(R.astype(np.float32), method=method)
    assert f32.dtype == np.float32
    assert np.all(so3.distance(f32, c.astype(np.float32)) < 1e-5)


def test_geodesic_mean_is_stationary_and_weighted() -> None:
    R = so3.plus(so3.random(rng=RNG), RNG.normal(size=(30, 3)) * 0.5)
    wts = RNG.uniform(0.1, 2, size=30)
    m = so3.mean(R, weights=wts)
    grad = np.sum(wts[:, None] * so3.minus(R, m), axis=0) / wts.sum()
    assert np.linalg.norm(grad) < 1e-12
    # zero weights drop samples; integer weights repeat them
    w2 = np.array([2, 0, 1] + [0] * 27, dtype=float)
    m2 = so3.mean(R, weights=w2)
    m3 = so3.mean(R[[0, 0, 2]])
    assert float(so3.distance(m2, m3)) < 1e-14


def test_mean_bad_input() -> None:
    R = so3.random(5, rng=RNG)
    with pytest.raises(ValueError, match="no rotations"):
        so3.mean(np.zeros((0, 3, 3)))
    with pytest.raises(ValueError, match="non-negative"):
        so3.mean(R, weights=[1, 1, -1, 1, 1])
    with pytest.raises(ValueError, match="all weights are zero"):
        so3.mean(R, weights=np.zeros(5))
    with pytest.raises(ValueError, match="broadcast"):
        so3.mean(R, weights=np.ones(4))
    with pytest.raises(ValueError, match="expected `R` with shape"):
        so3.mean(np.eye(3))
    with pytest.raises(ValueError, match="`method` must be"):
        so3.mean(R, method="median")
    bad = R.copy()
    bad[3] = -bad[3]
    with pytest.raises(ValueError, match=r"`R` at index \(3,\): not a rotation"):
        so3.mean(bad)
    stack = np.stack([R, R])
    stack[1, 2, 0, 0] = np.nan
    m = so3.mean(stack)
    assert np.all(np.isnan(m[1])) and np.all(np.isfinite(m[0]))
    assert so3.mean(np.zeros((0, 4, 3, 3))).shape == (0, 3, 3)
