"""out=: filled and returned, wrong shape or dtype is an error, unusual layouts and aliasing
are exact; bitwise symmetry; threads sharing read-only inputs."""

from __future__ import annotations

import inspect
import threading
from collections.abc import Callable, Iterator
from typing import Any

import numpy as np
import pytest

from expcoords import se3, so3
from semantics_case import Case, assert_same, rng_for
from semantics_pools import matrices, rotations, vectors
from semantics_table import CASES

pytestmark = pytest.mark.filterwarnings("error")


# ============================================================================================
# out=


def _has_out(case: Case) -> bool:
    try:
        return "out" in inspect.signature(case.fn).parameters
    except (TypeError, ValueError):
        return case.module is so3 and case.name in ("exp", "log")


OUT_CASES = [c for c in CASES if _has_out(c)]
out_cases = pytest.mark.parametrize("case", OUT_CASES, ids=lambda c: c.id)


def test_exp_and_log_take_out():
    assert {"exp", "log"} <= {c.name for c in OUT_CASES if c.module is so3}
    assert {"exp", "log"} <= {c.name for c in OUT_CASES if c.module is se3}


def _out_shape(case: Case, batch: tuple[int, ...]) -> tuple[int, ...]:
    return batch + case.outs[0][0]


def _outs(case: Case, batch: tuple[int, ...], make: Callable[..., np.ndarray]) -> Any:
    """`out=` for the case: one array, or a tuple of one per result (as numpy's ufuncs of
    several outputs, ``np.divmod(a, b, out=(q, r))``), each `make(shape)`."""
    arrays = tuple(make(batch + core) for core, _ in case.outs)
    return arrays[0] if len(arrays) == 1 else arrays


@pytest.mark.parametrize("batch", [(), (5,), (2, 3), (0,)], ids=str)
@pytest.mark.parametrize("dtype", [np.float64, np.float32], ids=["f64", "f32"])
@out_cases
def test_out_is_filled_and_returned(case, dtype, batch):
    x = case.inputs(rng_for("out", case.id, batch, dtype), batch, dtype)
    refs = case(*x)
    # A boolean result (is_rotation, approx_equal, ...) takes a bool out.
    kind = np.bool_ if np.asarray(refs[0]).dtype == np.bool_ else dtype
    out = _outs(case, batch, lambda s: np.full(s, -7.0, dtype=kind))
    res = case(*x, out=out)
    outs = out if isinstance(out, tuple) else (out,)
    assert len(res) == len(outs) == len(refs)
    for r, o, ref in zip(res, outs, refs, strict=True):
        assert r is o
        # A 0-d result is a numpy scalar without out= and the 0-d `out` with it (as ufuncs).
        assert_same(o, ref if isinstance(ref, np.ndarray) else np.asarray(ref))


@out_cases
def test_out_wrong_shape_or_dtype_is_an_error(case):
    x = case.inputs(rng_for("outbad", case.id), (4,))
    if len(case.outs) > 1:
        _several_outs_wrong(case, x)
        return
    shape = _out_shape(case, (4,))
    wrong_shapes = [shape[1:], (5, *shape[1:]), (4, 1, *shape[1:]), (*shape, 1), (4, 9)]
    for s in wrong_shapes:
        with pytest.raises((ValueError, TypeError)):
            case(*x, out=np.empty(s))
    for dt in (np.float32, np.int64, np.complex128, np.float16, object):
        with pytest.raises((ValueError, TypeError)):
            case(*x, out=np.empty(shape, dtype=dt))
    x32 = case.inputs(rng_for("outbad", case.id), (4,), np.float32)
    with pytest.raises((ValueError, TypeError)):
        case(*x32, out=np.empty(shape, dtype=np.float64))
    ro = np.zeros(shape)
    ro.flags.writeable = False
    with pytest.raises((ValueError, TypeError)):
        case(*x, out=ro)
    assert not ro.any(), "read-only out was written"
    with pytest.raises((ValueError, TypeError)):
        case(*x, out=np.zeros(shape).tolist())


def _several_outs_wrong(case: Case, x: tuple[np.ndarray, ...]) -> None:
    """A function of several results: `out` must be a tuple of one right array per result."""
    good = _outs(case, (4,), np.empty)
    for bad in (good[0], list(good), good[:-1], (*good, np.empty(4))):
        with pytest.raises((ValueError, TypeError)):
            case(*x, out=bad)
    for k, a in enumerate(good):
        for wrong in (np.empty((5, *a.shape[1:])), np.empty(a.shape, np.float32)):
            with pytest.raises((ValueError, TypeError)):
                case(*x, out=(*good[:k], wrong, *good[k + 1 :]))
        ro = np.zeros(a.shape)
        ro.flags.writeable = False
        keep = [np.full(b.shape, 5.0) for b in good]
        with pytest.raises(ValueError):
            case(*x, out=(*tuple(keep[:k]), ro, *tuple(keep[k + 1 :])))
        # Every out array is checked before any is written.
        assert all(np.all(b == 5.0) for j, b in enumerate(keep) if j != k), case.id
        assert not ro.any(), "read-only out was written"


def _out_layouts(shape: tuple[int, ...]) -> Iterator[tuple[str, np.ndarray, np.ndarray]]:
    """(label, out, owner): out is a view into owner; owner elsewhere is a sentinel."""
    big = np.full((2 * shape[0], *shape[1:]), 99.0)
    yield "strided", big[::2], big
    f = np.asfortranarray(np.full(shape, 99.0))
    yield "F-order", f, f
    r = np.full(shape, 99.0)
    yield "negative", r[::-1], r
    be = np.full(shape, 99.0, dtype=">f8")
    yield "big-endian", be, be


@out_cases
def test_out_with_unusual_layout_is_correct_or_an_error(case):
    x = case.inputs(rng_for("outlay", case.id), (4,))
    refs = case(*x)
    good = _outs(case, (4,), np.empty)
    good = good if isinstance(good, tuple) else (good,)
    for k, (core, _) in enumerate(case.outs):  # each result in turn in the unusual layout
        for label, out, owner in _out_layouts((4, *core)):
            outs = (*good[:k], out, *good[k + 1 :])
            try:
                res = case(*x, out=outs if len(outs) > 1 else out)
            except (ValueError, TypeError):
                continue
            assert res[k] is out, label
            np.testing.assert_array_equal(out, refs[k], err_msg=f"{case.id} out {label}")
            if label == "strided":
                assert np.all(owner[1::2] == 99.0), "wrote outside the out view"


def _exp_aliases(w: np.ndarray) -> Iterator[tuple[str, np.ndarray, np.ndarray]]:
    n = w.shape[0]
    buf = np.zeros(n * 9)
    yield "w at the start of out", buf[: n * 3].reshape(n, 3), buf.reshape(n, 3, 3)
    buf = np.zeros(n * 9)
    yield "w at the end of out", buf[n * 6 :].reshape(n, 3), buf.reshape(n, 3, 3)
    out = np.zeros((n, 3, 3))
    yield "w is a column of out", out[:, :, 0], out
    out = np.zeros((n, 3, 3))
    yield "w is a row of out", out[:, 1, :], out


def _log_aliases(R: np.ndarray) -> Iterator[tuple[str, np.ndarray, np.ndarray]]:
    n = R.shape[0]
    for label, view in [
        ("out is row 0 of R", lambda a: a[:, 0, :]),
        ("out is column 2 of R", lambda a: a[:, :, 2]),
        ("out is the start of R's buffer", lambda a: a.reshape(-1)[: n * 3].reshape(n, 3)),
        ("out is the end of R's buffer", lambda a: a.reshape(-1)[n * 6 :].reshape(n, 3)),
    ]:
        buf = R.copy()
        yield label, buf, view(buf)


def test_out_aliasing_the_input_is_exact_or_an_error():
    """out sharing memory with the input: the result must be the function of the *original*
    input (exact in-place semantics), or a ValueError — never garbage."""
    rng = rng_for("alias")
    w = vectors(rng, (6,))[1:]  # skip the zero vector
    ref = so3.exp(w)
    for label, win, out in _exp_aliases(w):
        win[...] = w
        try:
            res = so3.exp(win, out=out)
        except ValueError:
            continue
        assert res is out, label
        assert_same(np.ascontiguousarray(out), ref, f"exp: {label}")
    R = rotations(rng, (6,))
    ref = so3.log(R)
    for label, rin, out in _log_aliases(R):
        try:
            res = so3.log(rin, out=out)
        except ValueError:
            continue
        assert res is out, label
        assert_same(np.ascontiguousarray(out), ref, f"log: {label}")


def test_out_does_not_mutate_input():
    w = vectors(rng_for("outmut"), (4,))
    keep = w.copy()
    so3.exp(w, out=np.empty((4, 3, 3)))
    assert_same(w, keep)


# ============================================================================================
# bitwise symmetry, threads


@pytest.mark.parametrize("dtype", [np.float64, np.float32], ids=["f64", "f32"])
def test_exp_of_minus_w_is_the_transpose_bitwise(dtype):
    w = vectors(rng_for("sym", dtype), (40,), dtype)
    assert_same(so3.exp(-w), np.ascontiguousarray(np.swapaxes(so3.exp(w), -1, -2)))


def test_threads_share_read_only_inputs():
    """Category 14: threads on shared read-only inputs give results bitwise equal to serial."""
    rng = rng_for("threads")
    w = vectors(rng, (40_000,))
    w.flags.writeable = False
    R = so3.exp(w)
    R.flags.writeable = False
    M = matrices(rng, (5_000,))
    M.flags.writeable = False
    jobs: list[tuple[str, Callable[[], Any]]] = [
        ("exp", lambda: so3.exp(w)),
        ("log", lambda: so3.log(R)),
        ("axis_angle", lambda: so3.axis_angle(R)[0]),
        ("nearest_rotation", lambda: so3.nearest_rotation(M)),
        ("is_rotation", lambda: so3.is_rotation(M)),
    ]
    serial = {name: fn() for name, fn in jobs}
    results: dict[tuple[str, int], Any] = {}
    errors: list[BaseException] = []

    def worker(k: int) -> None:
        try:
            for name, fn in jobs:
                results[name, k] = fn()
        except BaseException as e:  # pragma: no cover - reported below
            errors.append(e)

    threads = [threading.Thread(target=worker, args=(k,)) for k in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=120)
    assert not any(t.is_alive() for t in threads), "thread hang"
    assert not errors, errors
    for (name, k), res in results.items():
        assert_same(res, serial[name], f"{name} in thread {k}")
    assert len(results) == 8 * len(jobs)


@pytest.mark.parametrize("dtype", [np.float64, np.float32], ids=["f64", "f32"])
def test_davenport_take_out(dtype):
    # Not in the semantics table (the axes argument): out= filled, returned and checked here.
    axes = np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]], dtype=dtype)
    angles = vectors(rng_for("davenport", dtype), (7,), dtype)
    ref = so3.from_davenport(axes, "intrinsic", angles)
    out = np.full((7, 3, 3), -7.0, dtype=dtype)
    assert so3.from_davenport(axes, "intrinsic", angles, out=out) is out
    assert_same(out, ref)
    back = so3.to_davenport(ref, axes, "intrinsic")
    out3 = np.full((7, 3), -7.0, dtype=dtype)
    assert so3.to_davenport(ref, axes, "intrinsic", out=out3) is out3
    assert_same(out3, back)
    with pytest.raises(ValueError):
        so3.to_davenport(ref, axes, "intrinsic", out=np.empty((7, 4), dtype=dtype))
    with pytest.raises(TypeError):
        so3.from_davenport(axes, "intrinsic", angles, out=np.empty((7, 3, 3), dtype=np.int64))


@pytest.mark.parametrize("dtype", [np.float64, np.float32], ids=["f64", "f32"])
def test_reduce_align_vectors_and_unwrap_take_out(dtype):
    # Not in the semantics table (group and vector-set arguments, optional extra results): out=
    # filled, returned and checked here; None in a tuple is a new array, as for numpy's ufuncs.
    rng = rng_for("outextra", dtype)
    R = rotations(rng, (5,), dtype)
    group = so3.create_group("O").astype(dtype)
    red, li, ki = so3.reduce(R, group, return_indices=True)
    assert ki is None
    o = np.full((5, 3, 3), -7.0, dtype=dtype)
    assert so3.reduce(R, group, out=o) is o
    assert_same(o, red)
    oi = np.full(5, -1, dtype=np.int64)
    got = so3.reduce(R, group, return_indices=True, out=(None, oi, None))
    assert got[1] is oi and got[2] is None
    assert_same(got[0], red)
    assert_same(oi, li)
    with pytest.raises(ValueError, match="`right` group"):
        so3.reduce(R, group, return_indices=True, out=(o, oi, np.empty(5, np.int64)))
    with pytest.raises((ValueError, TypeError)):
        so3.reduce(R, group, return_indices=True, out=o)
    a, b = (rng.standard_normal((5, 4, 3)).astype(dtype) for _ in range(2))
    R_ref, rssd_ref = so3.align_vectors(a, b)
    oR, orssd = np.full((5, 3, 3), -7.0, dtype=dtype), np.full(5, -7.0, dtype=dtype)
    got = so3.align_vectors(a, b, out=(oR, orssd))
    assert got[0] is oR and got[1] is orssd
    assert_same(oR, R_ref)
    assert_same(orssd, rssd_ref)
    sens = np.full((5, 3, 3), -7.0, dtype=dtype)
    got = so3.align_vectors(a, b, return_sensitivity=True, out=(None, None, sens))
    assert got[2] is sens
    assert_same(sens, so3.align_vectors(a, b, return_sensitivity=True)[2])
    for bad in (oR, (oR,), (oR, orssd, sens), (oR, np.empty(5, np.int64))):
        with pytest.raises((ValueError, TypeError)):
            so3.align_vectors(a, b, out=bad)
    # unwrap in place, along the default and another sequence axis.
    w = (3.0 * rng.standard_normal((3, 6, 3))).astype(dtype)
    for axis in (-2, 0):
        ref = so3.unwrap(w, axis=axis)
        inplace = w.copy()
        assert so3.unwrap(inplace, axis=axis, out=inplace) is inplace
        assert_same(inplace, ref)


def test_out_tuple_entry_none_is_a_new_array():
    R = rotations(rng_for("outnone"), (4,))
    axis, angle = so3.axis_angle(R)
    theta = np.full(4, -7.0)
    got = so3.axis_angle(R, out=(None, theta))
    assert got[1] is theta
    assert_same(got[0], axis)
    assert_same(theta, angle)
