"""Speed of expcoords.so3 against scipy.spatial.transform.Rotation, measured in one run.

Usage (``make bench`` runs the first)::

    .venv/bin/python benchmarks/bench.py
    .venv/bin/python benchmarks/bench.py --quick
    .venv/bin/python benchmarks/bench.py --markdown bench.md

Each figure is nanoseconds per rotation, best of k repeats (``timeit``), each repeat calling the
function enough times to run for a minimum time.  scipy is a development dependency: without it
only the expcoords column is filled.
"""

from __future__ import annotations

import argparse
import os
import platform
import sys
import timeit
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

import bench_targets
from expcoords import so3

try:
    import scipy
    from scipy.spatial.transform import Rotation
except ImportError:  # scipy is a dev dependency only
    scipy = None
    Rotation = None

DASH = "—"


@dataclass(frozen=True)
class Row:
    operation: str
    dtype: str
    n: int  # rotations per call
    ours: float  # ns per rotation
    theirs: float | None  # ns per rotation, None: no scipy counterpart or no scipy
    note: str = ""


def best_ns(fn: Callable[[], Any], n_items: int, repeat: int, min_time: float) -> float:
    """Best-of-``repeat`` time of ``fn()`` in ns per item; each repeat runs >= ``min_time`` s."""
    timer = timeit.Timer(fn)
    number = 1
    while True:
        elapsed = timer.timeit(number)
        if elapsed >= min_time:
            break
        number *= max(2, min(10, int(1.5 * min_time / max(elapsed, 1e-9))))
    times = [elapsed, *timer.repeat(repeat=max(repeat - 1, 1), number=number)]
    return min(times) / number / n_items * 1e9


def cpu_model() -> str:
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine() or "unknown"


def expcoords_version() -> str:
    try:
        from importlib.metadata import version

        return version("expcoords")
    except Exception:
        return "unknown"


def inputs(n: int, dtype: type[np.floating[Any]]) -> tuple[np.ndarray, np.ndarray]:
    """``n`` rotation vectors (θ spread over [0, ~2π]) and their rotation matrices."""
    rng = np.random.default_rng(20261213)
    w = rng.standard_normal((n, 3)).astype(dtype)
    r = np.asarray(so3.exp(w))
    return w, r


class Bench:
    """Timings of one configuration (minimum time per repeat, number of repeats)."""

    def __init__(self, repeat: int, min_time: float) -> None:
        self.repeat = repeat
        self.min_time = min_time
        self.have_scipy = Rotation is not None

    def t(self, fn: Callable[[], Any], n: int) -> float:
        return best_ns(fn, n, self.repeat, self.min_time)

    def single(self) -> list[Row]:
        w, r = inputs(1, np.float64)
        w1, r1 = w[0], r[0]
        sp_exp = sp_log = None
        if self.have_scipy:
            sp_exp = self.t(lambda: Rotation.from_rotvec(w1).as_matrix(), 1)
            sp_log = self.t(lambda: Rotation.from_matrix(r1).as_rotvec(), 1)
        return [
            Row("exp, one call", "f64", 1, self.t(lambda: so3.exp(w1), 1), sp_exp, "(3,) input"),
            Row(
                "log, one call",
                "f64",
                1,
                self.t(lambda: so3.log(r1), 1),
                sp_log,
                '(3,3) input, check="raise"',
            ),
        ]

    def batch(self, n: int) -> list[Row]:
        w, r = inputs(n, np.float64)
        out_r = np.empty_like(r)
        out_w = np.empty_like(w)
        sp_exp = sp_log = None
        if self.have_scipy:
            sp_exp = self.t(lambda: Rotation.from_rotvec(w).as_matrix(), n)
            sp_log = self.t(lambda: Rotation.from_matrix(r).as_rotvec(), n)
        pre = "preallocated output" + (" †" if self.have_scipy else "")
        return [
            Row("exp", "f64", n, self.t(lambda: so3.exp(w), n), sp_exp, "fresh output"),
            Row("exp, out=", "f64", n, self.t(lambda: so3.exp(w, out=out_r), n), sp_exp, pre),
            Row("log", "f64", n, self.t(lambda: so3.log(r), n), sp_log, "fresh output"),
            Row("log, out=", "f64", n, self.t(lambda: so3.log(r, out=out_w), n), sp_log, pre),
        ]

    def float32(self, n: int) -> list[Row]:
        w, r = inputs(n, np.float32)
        if np.asarray(so3.exp(w)).dtype != np.float32 or np.asarray(so3.log(r)).dtype != np.float32:
            raise SystemExit("expcoords did not keep float32 as float32")
        none = "no scipy counterpart (float64 only)"
        out_r, out_w = np.empty_like(r), np.empty_like(w)
        return [
            Row("exp", "f32", n, self.t(lambda: so3.exp(w), n), None, none),
            Row("exp, out=", "f32", n, self.t(lambda: so3.exp(w, out=out_r), n), None, none),
            Row("log", "f32", n, self.t(lambda: so3.log(r), n), None, none),
            Row("log, out=", "f32", n, self.t(lambda: so3.log(r, out=out_w), n), None, none),
        ]

    def others(self, n: int) -> list[Row]:
        """Jacobians and group operations, for comparison with exp (scipy objects prebuilt)."""
        w, r = inputs(n, np.float64)
        v = np.asarray(np.random.default_rng(1).standard_normal((n, 3)))
        sp_compose = sp_act = None
        if self.have_scipy:
            a, b = Rotation.from_matrix(r), Rotation.from_matrix(r[::-1])
            sp_compose = self.t(lambda: a * b, n)
            sp_act = self.t(lambda: a.apply(v), n)
        r2 = np.ascontiguousarray(r[::-1])
        return [
            Row("left_jacobian", "f64", n, self.t(lambda: so3.left_jacobian(w), n), None, "—"),
            Row(
                "left_jacobian_inv",
                "f64",
                n,
                self.t(lambda: so3.left_jacobian_inv(w), n),
                None,
                "—",
            ),
            Row(
                "right_jacobian_apply",
                "f64",
                n,
                self.t(lambda: so3.right_jacobian_apply(w, v), n),
                None,
                "J_r(w) v without the matrix",
            ),
            Row(
                "compose",
                "f64",
                n,
                self.t(lambda: so3.compose(r, r2), n),
                sp_compose,
                "scipy: Rotation * Rotation (prebuilt)",
            ),
            Row(
                "act",
                "f64",
                n,
                self.t(lambda: so3.act(r, v), n),
                sp_act,
                "scipy: Rotation.apply (prebuilt)",
            ),
        ]

    def agreement(self, n: int) -> str:
        if not self.have_scipy:
            return ""
        w, r = inputs(n, np.float64)
        de = np.max(np.abs(np.asarray(so3.exp(w)) - Rotation.from_rotvec(w).as_matrix()))
        dl = np.max(np.abs(np.asarray(so3.log(r)) - Rotation.from_matrix(r).as_rotvec()))
        return (
            f"Agreement with scipy on the N = {n:,} inputs: max |Δexp| = {float(de):.1e}, "
            f"max |Δlog| = {float(dl):.1e}."
        )


def run(quick: bool, repeat: int) -> tuple[list[Row], list[str]]:
    bench = Bench(repeat, 0.02 if quick else 0.2)
    sizes = (1_000, 100_000) if quick else (1_000, 1_000_000)
    rows = bench.single()
    for n in sizes:
        rows += bench.batch(n)
    rows += bench.float32(sizes[-1])
    rows += bench.others(sizes[-1])
    checks = [c for c in (bench.agreement(sizes[-1]),) if c]
    return rows, checks


def fmt_ns(ns: float | None) -> str:
    if ns is None:
        return DASH
    return f"{ns:,.0f}" if ns >= 100 else f"{ns:.1f}"


def table(rows: list[Row]) -> list[str]:
    out = [
        "| operation | dtype | N | expcoords ns/rot | scipy ns/rot | scipy / expcoords | note |",
        "|---|---|---:|---:|---:|---:|---|",
    ]
    for r in rows:
        ratio = DASH if r.theirs is None else f"{r.theirs / r.ours:.1f}×"
        out.append(
            f"| {r.operation} | {r.dtype} | {r.n:,} | {fmt_ns(r.ours)} | {fmt_ns(r.theirs)} "
            f"| {ratio} | {r.note} |"
        )
    return out


def environment(quick: bool, repeat: int) -> list[str]:
    names = ("RAYON_NUM_THREADS", "OMP_NUM_THREADS")
    threads = {k: os.environ[k] for k in names if k in os.environ}
    return [
        f"- CPU: {cpu_model()} ({os.cpu_count()} logical CPUs)"
        + (f", {threads}" if threads else ""),
        f"- Python {platform.python_version()}, numpy {np.__version__}, "
        f"scipy {scipy.__version__ if scipy is not None else 'not installed'}, "
        f"expcoords {expcoords_version()}",
        f"- ns per rotation, best of {repeat} repeats (timeit)"
        + (" — quick run: smaller N, shorter repeats" if quick else ""),
        f"- for scale, this machine now: numpy `np.sin` of a (3,) array takes "
        f"{call_floor_ns():.0f} ns per call (single-call figures move with it)",
    ]


def call_floor_ns() -> float:
    """A numpy ufunc call on a tiny array: the machine's per-call speed right now."""
    x = np.array([0.1, 0.2, 0.3])
    return best_ns(lambda: np.sin(x), 1, 5, 0.05)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0] if __doc__ else None)
    parser.add_argument("--quick", action="store_true", help="fast run: N ≤ 1e5, short repeats")
    parser.add_argument("--repeat", type=int, default=None, metavar="K", help="best of K (5)")
    parser.add_argument(
        "--markdown", type=Path, default=None, metavar="FILE", help="also write the table to FILE"
    )
    args = parser.parse_args(argv)
    repeat = args.repeat if args.repeat is not None else (3 if args.quick else 5)
    if repeat < 1:
        parser.error("--repeat must be at least 1")

    rows, checks = run(args.quick, repeat)
    bench = Bench(repeat, 0.02 if args.quick else 0.2)
    floor = call_floor_ns()
    batch = bench_targets.batch_targets(bench.t, 100_000 if args.quick else 1_000_000)
    targets = bench_targets.table(
        batch,
        bench_targets.single_targets(bench.t, floor),
        bench_targets.pinocchio_rows(bench.t),
    ) + bench_targets.profile_table(bench_targets.profile_rows(bench.t, batch))
    text = [
        "# expcoords benchmark",
        "",
        *environment(args.quick, repeat),
        "",
        *table(rows),
        "",
        "## The targets of issue #18 (same run)",
        "",
        f"numpy's call floor (`np.sin` on a (3,) array) in this run: {floor:.0f} ns.",
        "",
        *targets,
        "",
    ]
    if Rotation is None:
        text.append("scipy is not installed: expcoords numbers only (pip install scipy).")
    else:
        text.append("† scipy has no out=: its column repeats scipy's fresh-output time.")
        text += checks
    print("\n".join(text))
    if args.markdown is not None:
        args.markdown.write_text("\n".join(text) + "\n", encoding="utf-8")
        print(f"\nwrote {args.markdown}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
