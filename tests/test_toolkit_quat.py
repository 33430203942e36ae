"""Quaternions: to_quat / from_quat / quat_from_rotvec / rotvec_from_quat vs mpmath and scipy."""

from __future__ import annotations

import mpmath as mp
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from expcoords import so3
from test_toolkit_oracle import err_eps, mp_quat, mp_quat_matrix, mpmat

RNG = np.random.default_rng(11)


def hard_rotations(dtype: type) -> np.ndarray:
    ws = []
    for t in [0.0, 1e-300, 1e-20, 1e-8, 1e-3, 1.0, 3.0, np.pi - 1e-8, np.pi - 1e-12, np.pi]:
        if dtype == np.float32 and 0 < t < 1e-30:
            continue
        for u in ([1.0, 0.0, 0.0], [0.0, 0.6, 0.8], RNG.normal(size=3)):
            u = np.asarray(u) / np.linalg.norm(u)
            ws.append(t * u)
    return so3.exp(np.array(ws, dtype=dtype))


@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_to_quat_against_oracle(dtype: type) -> None:
    worst = 0.0
    for R in hard_rotations(dtype):
        q = so3.to_quat(R, order="wxyz")
        assert q.dtype == dtype
        want = mp_quat(mpmat(R))
        if abs(want[0]) < mp.mpf("1e-6"):
            # near a half turn both ±q are close; compare the canonical one with matching sign
            if float(np.dot(q, [float(x) for x in want])) < 0:
                want = [-x for x in want]
        worst = max(worst, err_eps(q, want, np.dtype(dtype)))
        assert q[0] >= 0
    assert worst <= 3, worst


def test_order_and_scipy_agree() -> None:
    R = so3.random(200, rng=RNG)
    q = so3.to_quat(R)
    sp = Rotation.from_matrix(R).as_quat(canonical=True)
    assert np.allclose(q, sp, atol=4e-16, rtol=0)
    assert np.all(so3.to_quat(R, order="wxyz") == np.roll(q, 1, axis=-1))
    assert np.allclose(so3.from_quat(sp), R, atol=8e-16, rtol=0)
    assert np.all(so3.from_quat(np.roll(q, 1, axis=-1), order="wxyz") == so3.from_quat(q))
    with pytest.raises(ValueError, match="`order` must be"):
        so3.to_quat(R, order="wxzy")


def test_pi_tie_is_exact_and_matches_log() -> None:
    # exactly representable half turns 2uuᵀ − I
    for u in (
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
        [0.6, -0.8, 0.0],
        [0.0, -0.6, 0.8],
    ):
        u = np.array(u)
        R = 2 * np.outer(u, u) - np.eye(3)
        for dtype in (np.float64, np.float32):
            q = so3.to_quat(R.astype(dtype), order="wxyz")
            assert q[0] == 0 and not np.signbit(q[0])
            first = q[1:][q[1:] != 0][0]
            assert first > 0
            w = so3.log(R.astype(dtype))
            assert np.all(np.sign(w) == np.sign(q[1:]))
            assert np.allclose(np.abs(q[1:]), np.abs(u), atol=2 * np.finfo(dtype).eps)
    # from_quat with w = ±0 gives the same matrix
    assert np.all(so3.from_quat([0.6, 0.8, 0.0, 0.0]) == so3.from_quat([0.6, 0.8, 0.0, -0.0]))


def test_non_canonical_largest_component_positive() -> None:
    R = so3.random(100, rng=RNG)
    q = so3.to_quat(R, canonical=False)
    k = np.argmax(np.abs(q), axis=-1)
    assert np.all(np.take_along_axis(q, k[:, None], axis=-1) > 0)
    assert np.allclose(np.abs(q), np.abs(so3.to_quat(R)), atol=0)


@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_from_quat_normalises_and_matches_oracle(dtype: type) -> None:
    worst = 0.0
    for scale in [1e-300, 1e-20, 1.0, 3.7, 1e20, 1e300]:
        if dtype == np.float32 and not 1e-30 < scale < 1e30:
            continue
        q = (RNG.normal(size=4) * scale).astype(dtype)
        R = so3.from_quat(q, order="wxyz")
        assert R.dtype == dtype
        want = mp_quat_matrix([mp.mpf(float(x)) for x in q])
        worst = max(worst, err_eps(R, list(want), np.dtype(dtype)))
    assert worst <= 4, worst


def test_from_quat_bad_input() -> None:
    with pytest.raises(ValueError, match=r"`q` at index \(1,\): the zero quaternion"):
        so3.from_quat([[1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0]])
    with pytest.raises(ValueError, match=r"`q`: the zero quaternion"):
        so3.rotvec_from_quat([0.0, 0.0, 0.0, 0.0])
    out = so3.from_quat([[np.nan, 0.0, 0.0, 1.0], [0.0, 0.0, 0.0, 1.0]])
    assert np.all(np.isnan(out[0])) and np.all(out[1] == np.eye(3))
    with pytest.raises(ValueError, match=r"expected `q` with shape \(\.\.\., 4\)"):
        so3.from_quat(np.ones(3))
    assert so3.from_quat(np.zeros((0, 4))).shape == (0, 3, 3)
    assert so3.to_quat(np.zeros((2, 0, 3, 3))).shape == (2, 0, 4)


def test_rotvec_quat_round_trips_and_agree_with_log() -> None:
    w = RNG.normal(size=(300, 3)) * 1.5
    q = so3.quat_from_rotvec(w)
    assert np.allclose(q, Rotation.from_rotvec(w).as_quat(), atol=4e-16, rtol=0)
    R = so3.exp(w)
    assert np.allclose(so3.rotvec_from_quat(q), so3.log(R), atol=4e-15, rtol=0)
    assert np.allclose(so3.from_quat(q), R, atol=8e-16, rtol=0)
    tiny = np.array([1e-300, -2e-300, 0.0])
    assert np.all(so3.rotvec_from_quat(so3.quat_from_rotvec(tiny)) == tiny)
    assert so3.quat_from_rotvec(np.float32([0.1, 0.2, 0.3])).dtype == np.float32
    assert np.all(so3.rotvec_from_quat([0.0, 0.0, -1.0, 0.0]) == [0.0, 0.0, np.pi])
