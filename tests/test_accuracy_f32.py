"""float32 mirror of the accuracy suite (NUMERICS.md category 12): exp <= 8 eps32, log <= 3 eps32,
round trip <= 8 eps32, against the mpmath oracle evaluated on the exact float32 input.

Includes theta = 1e-30, 1e-38 (subnormal edge) and 1e-45 (smallest subnormal), ulp walks around
the likely float32 series thresholds (1e-2, sqrt(eps32), ...), near pi in float32 ulps, the tie
rule with the same signs as float64, and large angles up to FLT_MAX.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import oracle as O
from expcoords import so3

F32 = np.float32
EPS32 = O.EPS[np.dtype(F32)]
RV = O.rotvec_regimes(F32)
ROT = O.rotation_regimes(F32)
EXP_NAMES = list(RV)
LOG_NAMES = list(ROT)
LOG_TOL = 3.0
ROUNDTRIP_TOL = 8.0


def first_nonzero_positive(w: np.ndarray) -> np.ndarray:
    nz = w != 0
    idx = np.argmax(nz, axis=-1)
    first = np.take_along_axis(w, idx[..., None], axis=-1)[..., 0]
    return (first > 0) | ~nz.any(axis=-1)


@pytest.fixture(scope="module")
def exp_measured() -> dict[str, dict]:
    allw = np.concatenate([RV[k] for k in EXP_NAMES])
    out = so3.exp(allw)
    assert out.dtype == F32
    res, start = {}, 0
    for k in EXP_NAMES:
        n = len(RV[k])
        m = O.measure_exp(so3, RV[k])
        assert np.array_equal(out[start : start + n].view(np.uint32), m["out"].view(np.uint32)), k
        res[k] = m
        start += n
    return res


@pytest.fixture(scope="module")
def log_measured() -> dict[str, dict]:
    allr = np.concatenate([ROT[k] for k in LOG_NAMES])
    out = so3.log(allr)
    assert out.dtype == F32
    res, start = {}, 0
    for k in LOG_NAMES:
        n = len(ROT[k])
        m = O.measure_log(so3, ROT[k])
        assert np.array_equal(out[start : start + n].view(np.uint32), m["out"].view(np.uint32)), k
        res[k] = m
        start += n
    return res


# ---------------------------------------------------------------------------------------------
# exp
# ---------------------------------------------------------------------------------------------


def test_exp_f32_zero_and_pi_axes() -> None:
    r = so3.exp(np.zeros(3, F32))
    assert r.dtype == F32
    assert np.array_equal(r.view(np.uint32), np.eye(3, dtype=F32).view(np.uint32))
    w = np.vstack([np.eye(3), -np.eye(3)]).astype(F32) * F32(math.pi)
    m = O.measure_exp(so3, w)
    O.assert_le(m["entry"], 2.0, w, "f32 exp(+-pi e_i)")


@pytest.mark.parametrize("name", EXP_NAMES)
def test_exp_f32_entries_vs_oracle(exp_measured: dict, name: str) -> None:
    m = exp_measured[name]
    tol = np.minimum(m["tol"], 1.0) if name == "tiny" else m["tol"]
    O.assert_le(m["entry"], tol, RV[name], f"f32 exp {name} entry error")


@pytest.mark.parametrize("name", ["tiny", "thresholds", "moderate"])
def test_exp_f32_skew_part_relative(exp_measured: dict, name: str) -> None:
    O.assert_le(exp_measured[name]["skew"], 2.0, RV[name], f"f32 exp {name} skew part / theta")


@pytest.mark.parametrize("name", EXP_NAMES)
def test_exp_f32_finite_orthogonal(exp_measured: dict, name: str) -> None:
    m = exp_measured[name]
    assert m["finite"].all(), O.worst(~m["finite"], RV[name], 0.5, f"f32 exp {name} non-finite")
    O.assert_le(m["orth"], 8.0, RV[name], f"f32 exp {name} orthogonality defect")
    O.assert_le(np.abs(m["det"] - 1) / EPS32, 8.0, RV[name], f"f32 exp {name} |det - 1|")


@pytest.mark.parametrize("theta", [1e-30, 1e-38, 1e-45])
def test_exp_f32_subnormal_angles(theta: float) -> None:
    """Tiny float32 angles on many axes: the skew part of exp is exact relatively (above the
    subnormal floor of 2 units of 2^-149)."""
    w = _tiny_rotvecs(theta)
    m = O.measure_exp(so3, w)
    O.assert_le(m["skew"], 2.0, w, f"f32 exp skew at theta={theta}")
    O.assert_le(m["entry"], 1.0, w, f"f32 exp entries at theta={theta}")


@pytest.mark.parametrize("theta", [1e-30, 1e-38, 1e-45, 1e-43])
def test_log_f32_subnormal_angles(theta: float) -> None:
    """log of the exact float32 matrix recovers w (no underflow to 0)."""
    r = O.exp_float(_tiny_rotvecs(theta))
    lg = O.measure_log(so3, r)
    O.assert_le(lg["rel"], LOG_TOL, r, f"f32 log at theta={theta}")
    assert np.all(np.any(lg["out"] != 0, axis=1)), "log of a non-identity matrix returned 0"


def _tiny_rotvecs(theta: float) -> np.ndarray:
    w = O.rotvecs([theta], O.axes(n_random=10, seed=3), F32)
    return w[np.any(w != 0, axis=1)]


def test_log_f32_deep_subnormal() -> None:
    """R = I + hat(k 2^-149 u) for k = 1..40 on several axes (and every regime input with
    theta* < 2^-140, which the regime tests leave to this test)."""
    s = 2.0**-149
    mats = []
    for ax in ([1, 0, 0], [0, 1, 0], [0, 0, -1], [1, 1, 0], [1, 2, 3], [-3, 1, 2]):
        for k in range(1, 41):
            w = (np.asarray(ax, dtype=np.float64) * k * s).astype(F32)
            mats.append(np.eye(3, dtype=F32) + so3.hat(w))
    r = np.concatenate([np.asarray(mats), ROT["tiny"][_deep(ROT["tiny"])]])
    m = O.measure_log(so3, r)
    O.assert_le(m["rel"], LOG_TOL, r, "f32 deep-subnormal log")
    a = O.measure_axis_angle(so3, r)
    O.assert_le(a["angle_err"], LOG_TOL, r, "f32 deep-subnormal angle")


def _deep(r: np.ndarray) -> np.ndarray:
    """theta* < 2^-140: the range of the f32 subnormal-underflow bug (tested separately)."""
    return O.log_truth(r).theta_hi < 2.0**-140


def _subnormal(r: np.ndarray) -> np.ndarray:
    """0 < theta* < 2^-126 (float32 subnormal angles; axis-norm bug, tested separately)."""
    th = O.log_truth(r).theta_hi
    return (th > 0) & (th < 2.0**-126)


def test_axis_angle_f32_subnormal_axis_is_unit() -> None:
    r = ROT["tiny"][_subnormal(ROT["tiny"])]
    s = 2.0**-149
    mats = [
        np.eye(3, dtype=F32) + so3.hat(np.array([k * s, -k * s, 0.0], F32)) for k in range(9, 200)
    ]
    r = np.concatenate([r, np.asarray(mats)])
    a = O.measure_axis_angle(so3, r)
    O.assert_le(a["axis_unit_err"], 2.0, r, "f32 subnormal | |axis| - 1 |")


def test_exp_f32_batch_equals_single(exp_measured: dict) -> None:
    for name in EXP_NAMES:
        w = RV[name]
        r = exp_measured[name]["out"]
        for i in range(len(w)):
            s = so3.exp(w[i])
            assert s.dtype == F32
            assert np.array_equal(s.view(np.uint32), r[i].view(np.uint32)), (name, w[i].tolist())


def test_exp_f32_huge_finite_orthogonal() -> None:
    w = np.array(
        [
            [O.FLT_MAX] * 3,
            [O.FLT_MAX, -O.FLT_MAX, 1.0],
            [1.1e19] * 3,
            [2e19, 0, 0],
            [1e38, 1e38, 0],
        ],
        dtype=F32,
    )
    m = O.measure_exp(so3, w)
    assert m["finite"].all()
    O.assert_le(m["orth"], 8.0, w, "f32 huge exp orthogonality")


def test_from_axis_angle_f32() -> None:
    rng = np.random.default_rng(4)
    axis = np.vstack([O.axes(n_random=6)[:, :], rng.standard_normal((30, 3)) * 1e-30]).astype(F32)
    axis = axis[np.any(axis != 0, axis=1)]
    angle = rng.uniform(-3.5, 3.5, len(axis)).astype(F32)
    angle[:5] = [0.0, 1e-45, 1e-20, math.pi, -math.pi]
    r = so3.from_axis_angle(axis, angle)
    assert r.dtype == F32
    e = O.entry_err_eps(r, O.from_axis_angle_dd(axis, angle))
    O.assert_le(e, 8.0, np.concatenate([axis, angle[:, None]], axis=1), "f32 from_axis_angle")


# ---------------------------------------------------------------------------------------------
# log
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("name", LOG_NAMES)
def test_log_f32_vs_oracle(log_measured: dict, name: str) -> None:
    e = np.where(_deep(ROT[name]), np.nan, log_measured[name]["rel"])  # see test_log_f32_deep_...
    O.assert_le(e, LOG_TOL, ROT[name], f"f32 log {name} relative error")


@pytest.mark.parametrize("name", LOG_NAMES)
def test_log_f32_round_trip(log_measured: dict, name: str) -> None:
    m = log_measured[name]
    O.assert_le(m["roundtrip"], ROUNDTRIP_TOL, ROT[name], f"f32 exp(log(R)) {name} vs polar(R)")


@pytest.mark.parametrize("name", LOG_NAMES)
def test_log_f32_principal_ball(log_measured: dict, name: str) -> None:
    O.assert_le(log_measured[name]["ball"], 2.0, ROT[name], f"f32 |log R| - pi, {name}")


def test_log_f32_near_pi_strict_sign(log_measured: dict) -> None:
    m = log_measured["near_pi"]
    t = m["truth"]
    strict = O.vec_rel_err_eps(m["out"], t.w_hi, t.w_lo)
    O.assert_le(
        np.where(m["window"], np.nan, strict), LOG_TOL, ROT["near_pi"], "f32 near pi strict"
    )


def test_log_f32_of_library_exp() -> None:
    w = np.concatenate(
        [RV["near_pi"][::2], RV["large"], RV["moderate"][::4], RV["thresholds"][::5]]
    )
    r = so3.exp(w)
    m = O.measure_log(so3, r)
    O.assert_le(m["rel"], LOG_TOL, r, "f32 log(so3.exp(w))")
    O.assert_le(m["roundtrip"], ROUNDTRIP_TOL, r, "f32 exp(log(exp(w))) vs polar")


def test_log_f32_batch_equals_single(log_measured: dict) -> None:
    for name in LOG_NAMES:
        r = ROT[name]
        w = log_measured[name]["out"]
        for i in range(len(r)):
            assert np.array_equal(so3.log(r[i]).view(np.uint32), w[i].view(np.uint32)), name


def test_log_f32_ties_sign_rule_same_as_f64() -> None:
    r64 = O.half_turns(np.float64)
    r32 = O.half_turns(F32)
    w64 = so3.log(r64)
    w32 = so3.log(r32)
    assert w32.dtype == F32
    t = O.log_truth(r32)
    assert t.tie.all()
    assert first_nonzero_positive(w32).all(), r32[~first_nonzero_positive(w32)][:3].tolist()
    O.assert_le(O.vec_rel_err_eps(w32, t.w_hi, t.w_lo), LOG_TOL, r32, "f32 half-turn log")
    assert np.array_equal(np.sign(w32), np.sign(w64)), "f32 and f64 tie signs differ"
    z = O.signed_zero_half_turns(F32)
    wz = so3.log(z)
    assert first_nonzero_positive(wz).all()
    assert np.array_equal(np.sign(wz), np.sign(so3.log(z.astype(np.float64))))


def test_log_f32_near_identity_off_so3() -> None:
    mats, size = [], []
    for i in range(3):
        for d in (1e-6, -1e-6, 2.0**-23, 2.0**-24):
            m = np.eye(3, dtype=F32)
            m[i, i] += F32(d)
            mats.append(m)
            size.append(abs(float(m[i, i]) - 1))
    rng = np.random.default_rng(6)
    for e in (2.0**-23, 1e-6, 1e-5):
        for _ in range(15):
            m = (np.eye(3) + e * rng.standard_normal((3, 3))).astype(F32)
            mats.append(m)
            size.append(float(np.abs(m.astype(np.float64) - np.eye(3)).max()))
    r = np.asarray(mats)
    size_a = np.maximum(np.asarray(size), 1e-30)
    w = so3.log(r)
    assert np.isfinite(w).all()
    O.assert_le(O._norm3(w.astype(np.float64)) / size_a, 4.0, r, "f32 |log(I + E)| / max|E|")
    t = O.log_truth(r)
    err = O._norm3(O._diff_dd(w, t.w_hi, t.w_lo))
    O.assert_le(err / size_a, 8.0, r, "f32 |log(I+E) - log(polar)| / max|E|")


PERT_THETAS = [1e-8, 1.0, 3.0, math.pi - 1e-3, math.pi]
PERT_DELTAS = [1e-7, 1e-6, 1e-5, 1e-4, 1e-3]


def test_log_f32_perturbed_amplification() -> None:
    r, delta = O.perturbed(PERT_THETAS, PERT_DELTAS, F32, seed=17)
    w = so3.log(r, check="none")
    t = O.log_truth(r)
    gap = (math.pi - t.theta_hi) - t.theta_lo + O.PI_LO
    win = t.tie | (gap <= 16 * delta + 8 * EPS32 * math.pi)
    d1 = O._norm3(O._diff_dd(w, t.w_hi, t.w_lo))
    d2 = O._norm3(O._diff_dd(w, -t.w_hi, -t.w_lo))
    amp = np.where(win, np.minimum(d1, d2), d1) / delta
    O.assert_le(amp, 8.0, r, "f32 amplification")


def test_log_f32_perturbed_projected() -> None:
    r, _ = O.perturbed(PERT_THETAS, PERT_DELTAS, F32, seed=17)
    w = so3.log(r, check="project")
    assert w.dtype == F32
    t = O.log_truth(r)
    win = O.near_pi_window(t, F32)
    O.assert_le(O.vec_abs_err_eps(w, t.w_hi, t.w_lo, antipodal=win), 2.0, r, "f32 project")


@pytest.mark.parametrize("name", LOG_NAMES)
def test_axis_angle_f32(name: str) -> None:
    m = O.measure_axis_angle(so3, ROT[name])
    assert m["axis"].dtype == F32
    ang = np.where(_deep(ROT[name]), np.nan, m["angle_err"])  # see test_log_f32_deep_subnormal
    O.assert_le(ang, LOG_TOL, ROT[name], f"f32 axis_angle {name} angle")
    O.assert_le(m["axis_err"], 4.0, ROT[name], f"f32 axis_angle {name} axis")
    unit = np.where(_subnormal(ROT[name]), np.nan, m["axis_unit_err"])  # see ..._axis_is_unit
    O.assert_le(unit, 2.0, ROT[name], f"f32 axis_angle {name} | |axis| - 1 |")


def test_nearest_rotation_f32() -> None:
    p, _ = O.perturbed(PERT_THETAS, [1e-7, 1e-6, 1e-5], F32, n_axes=3, seed=23)
    m_in = np.concatenate([ROT["moderate"], ROT["near_pi"][::3], p])
    m = O.measure_nearest(so3, m_in)
    assert m["out"].dtype == F32
    O.assert_le(m["entry"], 4.0, m_in, "f32 nearest_rotation vs mp polar")
    O.assert_le(m["orth"], 8.0, m_in, "f32 nearest_rotation orthogonality")
