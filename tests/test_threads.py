"""Thread stress (NUMERICS category 14): many Python threads calling batch and single-call
functions of every module on shared read-only inputs, while other threads allocate, give
results bitwise equal to serial calls; nothing hangs."""

from __future__ import annotations

import threading
from collections.abc import Callable
from typing import Any

import numpy as np

from expcoords import se3, so2, so3

N_WORKERS = 10
N_ALLOCATORS = 3
ROUNDS = 3


def _inputs() -> dict[str, Any]:
    rng = np.random.default_rng(20261213)
    d: dict[str, Any] = {
        "w": rng.standard_normal((60_000, 3)) * 2.0,
        "w32": rng.standard_normal((50_000, 3)).astype(np.float32),
        "xi": rng.standard_normal((20_000, 6)),
        "one": np.array([0.3, -1.2, 2.0]),
        "theta": rng.uniform(-7.0, 7.0, 30_000),
    }
    d["R"] = so3.exp(d["w"])
    d["R32"] = so3.exp(d["w32"])
    d["g"] = se3.exp(d["xi"])
    for a in d.values():
        a.flags.writeable = False
    return d


def _jobs(d: dict[str, Any]) -> list[tuple[str, Callable[[], Any]]]:
    return [
        ("so3.exp", lambda: so3.exp(d["w"])),
        ("so3.log", lambda: so3.log(d["R"])),
        ("so3.log f32", lambda: so3.log(d["R32"])),
        ("so3.exp f32", lambda: so3.exp(d["w32"])),
        ("so3.compose", lambda: so3.compose(d["R"], d["R"][::-1])),
        ("so3.left_jacobian", lambda: so3.left_jacobian(d["w"][:20_000])),
        ("so3.unwrap", lambda: so3.unwrap(d["w"][:30_000].reshape(10, 3_000, 3))),
        ("so3.exp single", lambda: so3.exp(d["one"])),
        ("so3.log single", lambda: so3.log(so3.exp(d["one"]))),
        ("se3.exp", lambda: se3.exp(d["xi"])),
        ("se3.log", lambda: se3.log(d["g"])),
        ("so2.exp", lambda: so2.exp(d["theta"])),
    ]


def test_threads_bitwise_equal_to_serial_while_others_allocate() -> None:
    d = _inputs()
    jobs = _jobs(d)
    serial = {name: fn() for name, fn in jobs}
    results: dict[tuple[str, int, int], Any] = {}
    errors: list[BaseException] = []
    stop = threading.Event()

    def worker(k: int) -> None:
        try:
            for r in range(ROUNDS):
                for name, fn in jobs[k % len(jobs) :] + jobs[: k % len(jobs)]:
                    results[name, k, r] = fn()
        except BaseException as e:  # pragma: no cover - reported below
            errors.append(e)

    def allocator() -> None:
        junk: list[np.ndarray] = []
        while not stop.is_set():
            junk.append(np.ones((512, 3, 3)) * 3.0)
            if len(junk) > 64:
                junk.clear()

    allocs = [threading.Thread(target=allocator) for _ in range(N_ALLOCATORS)]
    workers = [threading.Thread(target=worker, args=(k,)) for k in range(N_WORKERS)]
    for t in allocs + workers:
        t.start()
    for t in workers:
        t.join(timeout=300)
    stop.set()
    for t in allocs:
        t.join(timeout=30)
    assert not any(t.is_alive() for t in workers + allocs), "a thread hung"
    assert not errors, errors
    assert len(results) == N_WORKERS * ROUNDS * len(jobs)
    for (name, k, r), res in results.items():
        exp = serial[name]
        assert res.dtype == exp.dtype and res.shape == exp.shape, name
        assert res.tobytes() == exp.tobytes(), f"{name}: thread {k}, round {r} differs"
    # The inputs were never written.
    assert np.array_equal(so3.exp(d["w"]), serial["so3.exp"])
