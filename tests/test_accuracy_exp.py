"""Accuracy of so3.exp (and hat / vee / from_axis_angle) against the mpmath oracle, float64.

NUMERICS.md categories 1 (exact specials), 3 (tiny angles, threshold ulp walks), 6 (large), plus
moderate and near-pi angles. Every regime goes through one batched call; batch[i] == single(x_i)
bitwise is checked separately. float32 mirrors live in test_accuracy_f32.py.
"""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest

import oracle as O
from expcoords import so3

F64 = np.float64
EPS = O.EPS[np.dtype(F64)]
REGIMES = O.rotvec_regimes(F64)
NAMES = list(REGIMES)


@pytest.fixture(scope="module")
def measured() -> dict[str, dict[str, np.ndarray]]:
    """All regimes through ONE so3.exp call, then split and measured per regime."""
    allw = np.concatenate([REGIMES[k] for k in NAMES])
    out = so3.exp(allw)
    res = {}
    start = 0
    for k in NAMES:
        n = len(REGIMES[k])
        m = O.measure_exp(so3, REGIMES[k])
        # the one-call batch must agree bitwise with the per-regime batch
        assert np.array_equal(out[start : start + n].view(np.uint64), m["out"].view(np.uint64)), k
        res[k] = m
        start += n
    return res


# ---------------------------------------------------------------------------------------------
# oracle self-tests (the oracle must not share the library's formulas, and must be right)
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "w",
    [
        [1e-3, 0.0, 0.0],
        [0.3, -0.2, 0.5],
        [1.0, 2.0, -2.0],
        [math.pi, 0.0, 0.0],
        [2.0, 2.0, 1.0],
        [-4.0, 3.0, 0.5],
        [1e-20, 3e-21, -2e-20],
    ],
)
def test_oracle_exp_matches_power_series_and_expm(w: list[float]) -> None:
    with mpmath.mp.workdps(O.DPS):
        a = O.exp_mp(w)
        b = O.exp_series_mp(w, dps=70)
        c = mpmath.expm(mpmath.matrix(O._hat([mpmath.mpf(x) for x in w])), method="taylor")
        for i in range(3):
            for j in range(3):
                assert abs(a[i][j] - b[i][j]) < mpmath.mpf(10) ** -45
                assert abs(a[i][j] - c[i, j]) < mpmath.mpf(10) ** -40
        # the skew part must be right relatively (it is what a tiny-angle test measures)
        th = mpmath.sqrt(sum(mpmath.mpf(x) ** 2 for x in w))
        for i, j in [(0, 1), (0, 2), (1, 2)]:
            assert abs((a[i][j] - a[j][i]) - (b[i][j] - b[j][i])) <= th * mpmath.mpf(10) ** -45


@pytest.mark.parametrize("w", [[1e8, -3e7, 2.0], [1e154, 1e154, 1e154], [O.DBL_MAX, 0.0, 0.0]])
def test_oracle_exp_large_argument_is_reduced_exactly(w: list[float]) -> None:
    """Huge angles: the adaptive precision must give the same entries as a much higher one."""
    with mpmath.mp.workdps(O.DPS):
        a = O.exp_mp(w)
    with mpmath.mp.workdps(O.DPS):
        with mpmath.mp.workprec(O._exp_prec(w) + 400):
            v = [mpmath.mpf(x) for x in w]
            b = O._rodrigues_exact(v)
        for i in range(3):
            for j in range(3):
                assert abs(a[i][j] - b[i][j]) < mpmath.mpf(10) ** -45


def test_oracle_tiny_angle_is_not_identity() -> None:
    hi, _ = O.exp_dd(np.array([0.0, 0.0, 5e-324]))
    assert hi[1, 0] == 5e-324 and hi[0, 1] == -5e-324 and hi[0, 0] == 1.0


# ---------------------------------------------------------------------------------------------
# category 1: exact specials
# ---------------------------------------------------------------------------------------------


def test_exp_zero_is_identity_bitwise() -> None:
    r = so3.exp(np.zeros(3))
    assert r.dtype == F64 and r.shape == (3, 3)
    assert np.array_equal(r.view(np.uint64), np.eye(3).view(np.uint64)), r
    rb = so3.exp(np.zeros((5, 3)))
    assert np.array_equal(rb.view(np.uint64), np.broadcast_to(np.eye(3), (5, 3, 3)).view(np.uint64))


def test_exp_negative_zero_is_identity() -> None:
    for w in ([-0.0, -0.0, -0.0], [0.0, -0.0, 0.0], [-0.0, 0.0, -0.0]):
        r = so3.exp(np.array(w))
        assert np.array_equal(r, np.eye(3)), (w, r)


@pytest.mark.parametrize("sign", [1.0, -1.0])
@pytest.mark.parametrize("i", [0, 1, 2])
def test_exp_pi_coordinate_axes(i: int, sign: float) -> None:
    w = np.zeros(3)
    w[i] = sign * math.pi
    r = so3.exp(w)
    hi, lo = O.exp_dd(w)
    e = O.entry_err_eps(r, (hi, lo))
    assert e <= 2.0, (w.tolist(), float(e), r)
    # exact structure: the axis column/row is exactly e_i, zeros exactly zero
    assert r[i, i] == 1.0
    assert np.all(r[hi == 0] == 0), r
    assert np.all(np.sign(r[hi != 0]) == np.sign(hi[hi != 0])), r


def test_exp_exact_quarter_and_half_turns_coordinate_axes() -> None:
    """exp(t e_i) for t in {pi/2, pi, 3pi/2, 2pi, ...} (rounded): entries vs oracle <= 2 eps, zero
    pattern exact."""
    ts = np.array([k * math.pi / 2 for k in range(-8, 9) if k != 0])
    w = O.rotvecs(ts, np.eye(3))
    w = np.vstack([w, -w])
    m = O.measure_exp(so3, w)
    O.assert_le(m["entry"], 2.0, w, "exp(k pi/2 e_i)")
    for k in range(len(w)):
        i = int(np.argmax(np.abs(w[k])))
        assert np.all(m["out"][k][i, :][np.arange(3) != i] == 0), (w[k].tolist(), m["out"][k])
        assert m["out"][k][i, i] == 1.0


# ---------------------------------------------------------------------------------------------
# regimes: tiny (3), threshold walks (3), moderate, near pi (4), large (6)
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("name", NAMES)
def test_exp_entries_vs_oracle(measured: dict, name: str) -> None:
    w = REGIMES[name]
    m = measured[name]
    tol = np.minimum(m["tol"], 1.0) if name == "tiny" else m["tol"]
    O.assert_le(m["entry"], tol, w, f"exp {name} entry error")


@pytest.mark.parametrize("name", ["tiny", "thresholds", "moderate"])
def test_exp_skew_part_relative(measured: dict, name: str) -> None:
    """For theta <= 0.03 the skew part of R must be right RELATIVE to theta (an exp that returns I
    below some threshold, or flushes w/2 to zero, passes any absolute test)."""
    O.assert_le(measured[name]["skew"], 2.0, REGIMES[name], f"exp {name} skew part / theta")


@pytest.mark.parametrize("name", NAMES)
def test_exp_finite_orthogonal(measured: dict, name: str) -> None:
    w = REGIMES[name]
    m = measured[name]
    assert m["finite"].all(), O.worst(~m["finite"], w, 0.5, f"exp {name} non-finite")
    O.assert_le(m["orth"], 8.0, w, f"exp {name} orthogonality defect")
    O.assert_le(np.abs(m["det"] - 1.0) / EPS, 8.0, w, f"exp {name} |det - 1|")


def test_exp_threshold_walks_are_monotone_continuous(measured: dict) -> None:
    """Across each ulp walk the entries must move by at most a few eps per step (a branch switch
    with a wrong series shows up as a jump)."""
    r = measured["thresholds"]["out"]
    w = REGIMES["thresholds"]
    steps = np.abs(np.diff(r, axis=0)).max(axis=(-1, -2)) / EPS
    same_walk = np.all(np.abs(np.diff(w, axis=0)) <= np.abs(w[1:]) * 8 * EPS + 1e-320, axis=1)
    assert np.all(steps[same_walk] <= 4.0), O.worst(
        np.where(same_walk, steps, 0), w[1:], 4.0, "jump"
    )


def test_exp_large_mod_2pi_round_trip() -> None:
    """log(exp(w)) == w reduced mod 2 pi within 4 max(1, theta) eps (where theta eps < 1e-2 and the
    reduced angle is not within 1e-6 of pi, where the sign is arbitrary)."""
    w = REGIMES["large"]
    w = w[O.exp_oracle_meaningful(w)]
    hi, lo, th_red = O.reduced_rotvec_dd(w)
    keep = np.abs(th_red - math.pi) > 1e-6
    w, hi, lo = w[keep], hi[keep], lo[keep]
    got = so3.log(so3.exp(w))
    theta = O._norm3(w)
    err = O._norm3(O._diff_dd(got, hi, lo)) / EPS
    O.assert_le(err / (4 * np.maximum(1.0, theta)), 1.0, w, "log(exp(w)) - (w mod 2pi)")


def test_exp_huge_inputs_finite_orthogonal() -> None:
    """Category 6 extremes, where the oracle is meaningless: finite, orthogonal, det 1."""
    w = np.array(
        [
            [7.741e153] * 3,
            [1e154] * 3,
            [1e300, 0, 0],
            [O.DBL_MAX, 0, 0],
            [O.DBL_MAX] * 3,
            [-O.DBL_MAX, O.DBL_MAX, O.DBL_MAX],
            [O.DBL_MAX, 5e-324, 0.0],
            [1e308, 1e308, 0.0],
        ]
    )
    m = O.measure_exp(so3, w)
    assert m["finite"].all(), O.worst(~m["finite"], w, 0.5, "huge exp non-finite")
    O.assert_le(m["orth"], 8.0, w, "huge exp orthogonality")
    O.assert_le(np.abs(m["det"] - 1) / EPS, 8.0, w, "huge exp det")


def test_exp_batch_equals_single_bitwise(measured: dict) -> None:
    for name in NAMES:
        w = REGIMES[name]
        r = measured[name]["out"]
        for i in range(len(w)):
            s = so3.exp(w[i])
            assert np.array_equal(s.view(np.uint64), r[i].view(np.uint64)), (name, w[i].tolist())
        # and a 2-d batch shape gives the same bits
        n = len(w) // 2 * 2
        r2 = so3.exp(w[:n].reshape(n // 2, 2, 3))
        assert np.array_equal(r2.reshape(n, 3, 3).view(np.uint64), r[:n].view(np.uint64)), name


# ---------------------------------------------------------------------------------------------
# from_axis_angle, hat / vee
# ---------------------------------------------------------------------------------------------


def _axis_angle_inputs() -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(77)
    ax = O.axes(n_random=3, seed=5)[[0, 4, 6, 9, 11, 13, 14, 15, 16]]
    scales = np.array([1.0, 1e-300, 1e300, 2.0**-1070, 1e155])
    angles = np.concatenate(
        [
            [0.0, 5e-324, 1e-300, 1e-154, 1e-9, 1e-4, 1e-2, 0.5, 1.0, 3.0],
            O.near_pi_thetas(F64, -1)[[0, 1, 5, 10, 15]],
            [-1e-8, -1.0, -math.pi, 2 * math.pi, 10.0, -30.0],
        ]
    )
    axs, ags = [], []
    for s in scales:
        for a in angles:
            axs.append(ax * s)
            ags.append(np.full(len(ax), a))
    axs.append(rng.standard_normal((50, 3)))
    ags.append(rng.uniform(-4, 4, 50))
    return np.concatenate(axs), np.concatenate(ags)


def test_from_axis_angle_vs_oracle() -> None:
    axis, angle = _axis_angle_inputs()
    axis = axis.astype(F64)
    r = so3.from_axis_angle(axis, angle)
    t = O.from_axis_angle_dd(axis, angle)
    e = O.entry_err_eps(r, t)
    tol = 6.0 * np.maximum(1.0, np.abs(angle) / 3.0)
    both = np.concatenate([axis, angle[:, None]], axis=1)
    O.assert_le(e, tol, both, "from_axis_angle entry error")
    O.assert_le(O.orth_defect_eps(r), 8.0, both, "from_axis_angle orthogonality")
    # broadcasting: one axis, many angles; many axes, one angle -- same bits as the full call
    r1 = so3.from_axis_angle(axis[0], angle[:20])
    for k in range(20):
        assert np.array_equal(r1[k], so3.from_axis_angle(axis[0], angle[k]))
    r2 = so3.from_axis_angle(axis[:20], angle[3])
    assert np.array_equal(r2, so3.from_axis_angle(axis[:20], np.full(20, angle[3])))


def test_from_axis_angle_zero_axis_raises_naming_index() -> None:
    axis = np.array([[1.0, 0, 0], [0.0, 0.0, 0.0], [0, 1.0, 0]])
    with pytest.raises(ValueError, match="1"):
        so3.from_axis_angle(axis, np.ones(3))


def test_vee_hat_bitwise() -> None:
    rng = np.random.default_rng(3)
    w = np.concatenate(
        [
            rng.standard_normal((200, 3)) * 10.0 ** rng.integers(-300, 300, (200, 1)),
            REGIMES["tiny"],
            REGIMES["large"],
            [[5e-324, -5e-324, 1e-310], [O.DBL_MAX, -O.DBL_MAX, 1.0]],
            [[-0.0, 0.0, -0.0], [0.0, -0.0, 0.0], [np.nextafter(0, 1), 2.2250738585072014e-308, 1]],
        ]
    )
    h = so3.hat(w)
    zero = np.zeros(len(w))
    expect = np.stack(
        [
            np.stack([zero, -w[:, 2], w[:, 1]], -1),
            np.stack([w[:, 2], zero, -w[:, 0]], -1),
            np.stack([-w[:, 1], w[:, 0], zero], -1),
        ],
        -2,
    )
    assert np.array_equal(h, expect)
    v = so3.vee(h)
    bad = np.any(v.view(np.uint64) != w.view(np.uint64), axis=1)
    assert not bad.any(), ("vee(hat(w)) != w bitwise", w[bad][:5].tolist(), v[bad][:5].tolist())
    # single == batch
    for i in range(0, len(w), 7):
        assert np.array_equal(so3.vee(so3.hat(w[i])).view(np.uint64), v[i].view(np.uint64))
