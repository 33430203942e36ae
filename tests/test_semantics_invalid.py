"""Invalid matrices: log's check modes, is_rotation, diagnostics, nearest_rotation, vee's
check."""

from __future__ import annotations

import math

import numpy as np
import pytest

from expcoords import so3
from semantics_case import assert_names_index, assert_same, rng_for
from semantics_pools import BAD_MATRICES, rodrigues, rotations, skews

EPS = float(np.finfo(np.float64).eps)
PI = math.pi

# ============================================================================================
# invalid matrices: log(check=...), is_rotation, diagnostics, nearest_rotation

bad_matrices = pytest.mark.parametrize("bad", list(BAD_MATRICES), ids=str)

pytestmark = pytest.mark.filterwarnings("error")


@pytest.mark.parametrize("dtype", [np.float64, np.float32], ids=["f64", "f32"])
@bad_matrices
def test_log_raise_names_the_first_bad_index(bad, dtype):
    good = rotations(rng_for("bad", bad), (3,), dtype)
    B = BAD_MATRICES[bad].astype(dtype)
    batch = np.stack([good[0], B, B, good[2]])
    for fn in (so3.log, lambda r: so3.axis_angle(r), lambda r: so3.log(r, check="raise")):
        with pytest.raises(ValueError) as info:
            fn(batch)
        assert_names_index(str(info.value), (1,))
    with pytest.raises(ValueError):
        so3.log(B)
    grid = np.broadcast_to(good[0], (2, 3, 3, 3)).copy()
    grid[1, 2] = B
    with pytest.raises(ValueError) as info:
        so3.log(grid)
    assert_names_index(str(info.value), (1, 2))


@bad_matrices
def test_log_check_none_validates_nothing(bad):
    good = rotations(rng_for("none", bad), (3,))
    batch = np.stack([good[0], BAD_MATRICES[bad], good[2]])
    out = so3.log(batch, check="none")
    assert type(out) is np.ndarray and out.shape == (3, 3) and out.dtype == np.float64
    assert_same(out[0], so3.log(good[0]))
    assert_same(out[2], so3.log(good[2]))
    ax, an = so3.axis_angle(batch, check="none")
    assert ax.shape == (3, 3) and an.shape == (3,)


@bad_matrices
def test_log_check_project_is_log_of_nearest_rotation(bad):
    good = rotations(rng_for("proj", bad), (3,))
    batch = np.stack([good[0], BAD_MATRICES[bad], good[2]])
    out = so3.log(batch, check="project")
    ref = so3.log(so3.nearest_rotation(batch))
    np.testing.assert_allclose(out, ref, rtol=0, atol=1e-12)
    assert np.all(np.isfinite(out)) and np.linalg.norm(out[1]) <= PI * (1 + 2 * EPS)
    np.testing.assert_allclose(out[[0, 2]], so3.log(good[[0, 2]]), rtol=0, atol=1e-14)
    ax, an = so3.axis_angle(batch, check="project")
    np.testing.assert_allclose(ax * an[:, None], out, rtol=0, atol=1e-12)


@pytest.mark.parametrize("check", ["bogus", "", "RAISE", None, True])
def test_unknown_check_mode_is_rejected(check):
    R = np.eye(3)
    with pytest.raises((ValueError, TypeError)):
        so3.log(R, check=check)
    with pytest.raises((ValueError, TypeError)):
        so3.axis_angle(R, check=check)


DIAGNOSTICS = {  # (defect max|RᵀR − I|, det)
    "reflection": (0.0, -1.0),
    "zeros": (1.0, 0.0),
    "2I": (3.0, 8.0),
    "rank1": (8.0 / 9.0, 0.0),
    "shear": (1.0, 1.0),
}


@bad_matrices
def test_is_rotation_and_diagnostics_on_invalid_matrices(bad):
    B = BAD_MATRICES[bad]
    good = rotations(rng_for("isrot", bad), (2,))
    batch = np.stack([good[0], B, good[1]])
    np.testing.assert_array_equal(so3.is_rotation(batch), [True, False, True])
    r = so3.is_rotation(B)
    assert isinstance(r, np.bool_) and not r
    if bad in ("reflection", "minus_rotation", "zeros"):  # det <= 0: no tolerance helps
        assert not so3.is_rotation(B, tol=10.0)
    d, det = so3.diagnostics(B)
    assert isinstance(d, np.float64) and isinstance(det, np.float64)
    if bad in DIAGNOSTICS:
        ed, edet = DIAGNOSTICS[bad]
        assert abs(d - ed) <= 8 * EPS and abs(det - edet) <= 8 * EPS, (d, det)
    else:  # minus a rotation: orthogonal, det -1
        assert d <= 8 * EPS and abs(det + 1) <= 8 * EPS
    ds, dets = so3.diagnostics(batch)
    assert ds.shape == (3,) and dets.shape == (3,)
    assert ds[0] <= 8 * EPS and abs(dets[0] - 1) <= 8 * EPS


def test_is_rotation_tolerance():
    R = rodrigues(np.array([0.3, -0.5, 0.9]))
    slightly = R + 1e-7 * np.array([[1.0, 0, 0], [0, 0, 0], [0, 0, 0]])
    assert so3.is_rotation(slightly)  # default tol 1e-5 (float64)
    assert not so3.is_rotation(slightly, tol=1e-9)
    assert so3.is_rotation(R + 1e-3 * np.eye(3), tol=1e-2)
    assert not so3.is_rotation(R + 1e-3 * np.eye(3))
    r32 = R.astype(np.float32) + np.float32(2e-5) * np.eye(3, dtype=np.float32)
    assert so3.is_rotation(r32)  # default tol 1e-4 for float32
    assert not so3.is_rotation(R + 5e-5 * np.eye(3))  # 1e-5 for float64


def test_log_accepts_slightly_non_orthogonal_within_tolerance():
    R = rotations(rng_for("slight"), (3,))
    noisy = R + 1e-7 * rng_for("n").normal(size=R.shape)
    out = so3.log(noisy)
    assert out.shape == (3, 3) and np.all(np.isfinite(out))
    with pytest.raises(ValueError):
        so3.log(R + 1e-3 * rng_for("n2").normal(size=R.shape))
    r32 = (R + 3e-6 * rng_for("n3").normal(size=R.shape)).astype(np.float32)
    assert so3.log(r32).dtype == np.float32


def test_nearest_rotation_of_invalid_matrices():
    from scipy.linalg import polar

    assert_same(so3.nearest_rotation(np.zeros((3, 3))), np.eye(3))  # documented
    assert_same(so3.nearest_rotation(np.zeros((3, 3), np.float32)), np.eye(3, dtype=np.float32))
    for name in ("2I", "shear"):
        B = BAD_MATRICES[name]
        np.testing.assert_allclose(so3.nearest_rotation(B), polar(B)[0], rtol=0, atol=8 * EPS)
    for name, B in BAD_MATRICES.items():
        R = so3.nearest_rotation(B)
        assert np.abs(R.T @ R - np.eye(3)).max() <= 8 * EPS, name
        assert abs(np.linalg.det(R) - 1) <= 8 * EPS, name
        assert so3.is_rotation(R), name


def test_vee_check():
    rng = rng_for("vee")
    S = skews(rng, (3,))
    sym = np.array([[0.0, 1, 0], [1, 0, 0], [0, 0, 0]])
    bad = S.copy()
    bad[1] += 1e-6 * np.abs(S[1]).max() * sym
    with pytest.raises(ValueError) as info:
        so3.vee(bad)
    assert_names_index(str(info.value), (1,))
    with pytest.raises(ValueError):
        so3.vee(np.eye(3))  # symmetric, not skew
    ok = S.copy()
    ok[1] += 1e-12 * np.abs(S[1]).max() * sym  # within 1e-8 relative
    so3.vee(ok)
    got = so3.vee(bad, check=False)  # the formula, unchecked
    expect = np.stack(
        [
            (bad[:, 2, 1] - bad[:, 1, 2]) / 2,
            (bad[:, 0, 2] - bad[:, 2, 0]) / 2,
            (bad[:, 1, 0] - bad[:, 0, 1]) / 2,
        ],
        -1,
    )
    assert_same(got, expect)
    assert_same(so3.vee(np.zeros((3, 3))), np.zeros(3))
    s32 = S.astype(np.float32)
    s32[1] += np.float32(1e-6) * np.abs(s32[1]).max() * sym.astype(np.float32)
    so3.vee(s32)  # float32 tolerance is 1e-4
    s32[2] += np.float32(1e-2) * np.abs(s32[2]).max() * sym.astype(np.float32)
    with pytest.raises(ValueError) as info:
        so3.vee(s32)
    assert_names_index(str(info.value), (2,))


@pytest.mark.parametrize("dtype", [np.float64, np.float32], ids=["f64", "f32"])
def test_checked_kernels_name_the_first_bad_element_in_element_order(dtype):
    # The batch kernels' check (fused into their lanes) against the broadcast path, which checks
    # element by element: argument R1 at index i before R2 at i, and any index before a later
    # one; N spans many blocks and the threads' chunks.
    n = 20_011
    good = rotations(rng_for("order", 0), (n,), dtype)
    other = rotations(rng_for("order", 1), (n,), dtype)
    fns = [
        so3.minus,
        so3.distance,
        so3.approx_equal,
        lambda a, b: so3.slerp(a, b, np.full(a.shape[:-2], 0.25, dtype)),
    ]
    for bad1, bad2 in [(17_001, 17_001), (17_002, 9_999), (64, 65), (None, 19_999), (5, None)]:
        a, b = good.copy(), other.copy()
        if bad1 is not None:
            a[bad1] *= -1.0
        if bad2 is not None:
            b[bad2] *= 2.0
        for fn in fns:
            with pytest.raises(ValueError) as kernel:
                fn(a, b)
            with pytest.raises(ValueError) as broadcast:
                fn(a, b[None])  # shapes differ: the broadcast path
            first = min(i for i in (bad1, bad2) if i is not None)
            name = "R1" if first == bad1 else "R2"
            assert str(kernel.value).startswith(f"`{name}` at index ({first},)")
            assert str(broadcast.value).startswith(f"`{name}` at index (0, {first})")
    single = [so3.to_quat, so3.to_mrp, so3.to_gibbs, lambda r: so3.to_euler(r, "ZYX")]
    for k in (0, 63, 64, n - 1):
        r = good.copy()
        r[k, 0] *= 3.0
        for fn in single:
            with pytest.raises(ValueError, match=rf"at index \({k},\)"):
                fn(r)
            assert np.array_equal(fn(good), fn(good[:, None])[:, 0])
