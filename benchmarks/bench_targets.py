"""The speed targets of issue #18, measured in one run beside so3.exp / so3.log (``make bench``).

Batch rows: ns per element at N = 1e6 (``--quick``: 1e5), fresh output, float64 and float32,
each as a ratio to so3.exp (or so3.log for se3.log) of the same dtype timed in the same run,
against the issue's target ratio. Rows that miss their target are profiled (`profile_rows`):
the same call into a preallocated ``out=``, and numpy's memory floor for the same bytes
(reading each input with ``max``, writing an output of the result's shape: ``np.full`` fresh,
``fill`` preallocated), which splits the time into the new array's page faults, memory traffic,
and the kernel's arithmetic above the floor.
Single-call rows: ns per call on a float64 / float32 array
of the core shape (a Python float for a scalar argument), against twice numpy's own call floor
(``np.sin`` on a (3,) array, timed in the same run), and so3.exp / so3.log against Pinocchio's
``pin.exp3`` / ``pin.log3`` when ``pin`` is installed (benchmarks/requirements-bench.txt).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from expcoords import se2, se3, so2, so3

try:
    import pinocchio
except ImportError:  # a benchmark dependency only
    pinocchio = None

Timer = Callable[[Callable[[], Any], int], float]  # (fn, items per call) -> ns per item


def _inputs(n: int, dtype: Any) -> dict[str, Any]:
    rng = np.random.default_rng(20261218)
    w = rng.standard_normal((n, 3))
    xi = rng.standard_normal((n, 6))
    xi2 = rng.standard_normal((n, 3))
    d = {
        "w": w,
        "v": rng.standard_normal((n, 3)),
        "R": so3.exp(w),
        "R2": so3.exp(rng.standard_normal((n, 3))),
        "t": rng.uniform(0.0, 1.0, n),
        "xi": xi,
        "g": se3.exp(xi),
        "g2": se3.exp(rng.standard_normal((n, 6))),
        "theta": xi2[:, 2].copy(),
        "r2": so2.exp(xi2[:, 2]),
        "x2": rng.standard_normal((n, 2)),
        "xi2": xi2,
        "h": se2.exp(xi2),
        "h2": se2.exp(rng.standard_normal((n, 3))),
    }
    d = {k: np.ascontiguousarray(a, dtype=dtype) for k, a in d.items()}
    d["q"] = np.asarray(so3.to_quat(d["R"]))
    return d


# (group, target ratio, base, [(label, function, argument names)]); base "exp" or "log".
GROUPS: list[tuple[str, float, str, list[tuple[str, Callable[..., Any], tuple[str, ...]]]]] = [
    ("se3 exp", 2.0, "exp", [("se3.exp", se3.exp, ("xi",))]),
    ("se3 log (checked)", 2.0, "log", [("se3.log", se3.log, ("g",))]),
    (
        "Jacobians, inverses, apply forms",
        2.0,
        "exp",
        [
            ("so3.left_jacobian", so3.left_jacobian, ("w",)),
            ("so3.right_jacobian", so3.right_jacobian, ("w",)),
            ("so3.left_jacobian_inv", so3.left_jacobian_inv, ("w",)),
            ("so3.right_jacobian_inv", so3.right_jacobian_inv, ("w",)),
            ("so3.left_jacobian_apply", so3.left_jacobian_apply, ("w", "v")),
            ("so3.right_jacobian_inv_apply", so3.right_jacobian_inv_apply, ("w", "v")),
            ("so3.exp_derivative", so3.exp_derivative, ("w",)),
            ("se3.left_jacobian", se3.left_jacobian, ("xi",)),
            ("se3.left_jacobian_inv", se3.left_jacobian_inv, ("xi",)),
        ],
    ),
    (
        "compose, act, inverse, adjoint",
        1.5,
        "exp",
        [
            ("so3.compose", so3.compose, ("R", "R2")),
            ("so3.act", so3.act, ("R", "v")),
            ("so3.inverse", so3.inverse, ("R",)),
            ("so3.adjoint", so3.adjoint, ("R",)),
            ("se3.compose", se3.compose, ("g", "g2")),
            ("se3.act", se3.act, ("g", "v")),
            ("se3.inverse", se3.inverse, ("g",)),
            ("se3.adjoint", se3.adjoint, ("g",)),
        ],
    ),
    (
        "slerp, plus, minus, distance, equivalent",
        3.0,
        "exp",
        [
            ("so3.slerp", so3.slerp, ("R", "R2", "t")),
            ("so3.plus", so3.plus, ("R", "w")),
            ("so3.minus", so3.minus, ("R", "R2")),
            ("so3.distance", so3.distance, ("R", "R2")),
            ("so3.equivalent", so3.equivalent, ("w", "v")),
        ],
    ),
    (
        "quaternion, MRP, Gibbs conversions",
        1.5,
        "exp",
        [
            ("so3.to_quat", so3.to_quat, ("R",)),
            ("so3.from_quat", so3.from_quat, ("q",)),
            ("so3.quat_from_rotvec", so3.quat_from_rotvec, ("w",)),
            ("so3.rotvec_from_quat", so3.rotvec_from_quat, ("q",)),
            ("so3.to_mrp", so3.to_mrp, ("R",)),
            ("so3.from_mrp", so3.from_mrp, ("w",)),
            ("so3.to_gibbs", so3.to_gibbs, ("R",)),
            ("so3.from_gibbs", so3.from_gibbs, ("w",)),
            ("so3.to_euler", lambda r: so3.to_euler(r, "ZYX"), ("R",)),
            ("so3.from_euler", lambda a: so3.from_euler("ZYX", a), ("w",)),
        ],
    ),
    (
        "so2/se2 exp, log, compose",
        1.0,
        "exp",
        [
            ("so2.exp", so2.exp, ("theta",)),
            ("so2.log", so2.log, ("r2",)),
            ("so2.compose", so2.compose, ("r2", "r2")),
            ("se2.exp", se2.exp, ("xi2",)),
            ("se2.log", se2.log, ("h",)),
            ("se2.compose", se2.compose, ("h", "h2")),
        ],
    ),
]


@dataclass(frozen=True)
class Target:
    group: str
    function: str
    dtype: str
    ns: float
    base_ns: float  # so3.exp or so3.log in the same dtype and run
    base: str
    target: float  # the target ratio
    n: int

    @property
    def ratio(self) -> float:
        return self.ns / self.base_ns


def batch_targets(t: Timer, n: int) -> list[Target]:
    rows = []
    for dt, name in ((np.float64, "f64"), (np.float32, "f32")):
        d = _inputs(n, dt)
        w, r = d["w"], d["R"]
        base = {"exp": t(lambda w=w: so3.exp(w), n), "log": t(lambda r=r: so3.log(r), n)}
        for group, target, b, fns in GROUPS:
            for label, fn, args in fns:
                x = [d[a] for a in args]
                ns = t(lambda fn=fn, x=x: fn(*x), n)
                rows.append(Target(group, label, name, ns, base[b], b, target, n))
    return rows


# What the arithmetic above the memory floor is, for the rows where it decides (from the
# kernels' own documentation; every lane is bitwise the single-element function, whose
# accuracy bound fixes the method).
ARITHMETIC = {
    "so3.slerp": "staged kernels: log of the relative product, then exp and a product",
    "so3.minus": "the relative product, then log's kernel",
    "so3.to_euler": "Shepperd's quaternion and three atan2 of the finer reduction",
    "so3.from_euler": "three compensated sin/cos pairs: the plain ones broke a 4-eps bound",
    "so3.rotvec_from_quat": "float32 in float64 arithmetic for test_quat_scale's 2-eps bound",
    "so2.log": "the atan2 in float64 for the 1-eps bound; float32 arithmetic reached 1.06 eps",
    "se2.log": "SO(2)'s atan2 in float64 for the 1-eps bound, then sin/cos of θ/2",
    "se3.log": "SO(3)'s log, then J_l⁻¹·p",
}


@dataclass(frozen=True)
class Profile:
    """Where a batch row's time goes (ns per element, same run as its `Target`)."""

    row: Target
    nbytes: int  # bytes read and written per element
    out_ns: float | None  # into a preallocated out= (None: the function has no out=)
    floor_fresh: float  # numpy reading the inputs and writing a fresh output of the same shape
    floor_out: float  # ... writing into a preallocated one
    base_floor: float  # floor_fresh of the base function (so3.exp / so3.log) in this dtype

    def verdict(self) -> str:
        r = self.row
        bytes_ratio = self.floor_fresh / self.base_floor
        if bytes_ratio > r.target:
            return (
                f"memory: moving these {self.nbytes} B costs numpy {bytes_ratio:.2f}× what "
                f"so3.{r.base}'s cost it"
            )
        if self.out_ns is not None and self.out_ns / r.base_ns <= r.target:
            return (
                f"the fresh array: {r.ns - self.out_ns:.1f} ns of page faults "
                f"(out= {self.out_ns / r.base_ns:.2f}× meets it)"
            )
        spent = self.out_ns if self.out_ns is not None else r.ns
        floor = self.floor_out if self.out_ns is not None else self.floor_fresh
        why = ARITHMETIC.get(r.function)
        return f"arithmetic: {spent - floor:.1f} ns above the memory floor" + (
            f" — {why}" if why else ""
        )


def profile_rows(t: Timer, rows: list[Target]) -> list[Profile]:
    """A `Profile` of every row that misses its target, so3.exp's first for scale."""
    labels = {label: (fn, args) for g in GROUPS for label, fn, args in g[3]}
    labels["so3.exp"] = (so3.exp, ("w",))
    # The sequence bound with out= passed through (not in GROUPS: a ** lambda costs single calls).
    labels["so3.to_euler"] = (lambda r, **k: so3.to_euler(r, "ZYX", **k), ("R",))
    labels["so3.from_euler"] = (lambda a, **k: so3.from_euler("ZYX", a, **k), ("w",))
    missed = [r for r in rows if r.ratio > r.target]
    if not missed:
        return []
    out = []
    for name, dt in (("f64", np.float64), ("f32", np.float32)):
        todo = [r for r in missed if r.dtype == name]
        if not todo:
            continue
        d = _inputs(todo[0].n, dt)
        exp_row = next(r for r in rows if r.dtype == name)
        base = Target(
            "scale", "so3.exp", name, exp_row.base_ns, exp_row.base_ns, "exp", 1.0, exp_row.n
        )
        measured = [(r, *_traffic(t, r, labels, d)) for r in [base, *todo]]
        floors = {"exp": measured[0][3]}
        if any(r.base == "log" for r in todo):
            log_row = Target("scale", "so3.log", name, 0.0, 0.0, "log", 1.0, exp_row.n)
            floors["log"] = _traffic(t, log_row, {"so3.log": (so3.log, ("R",))}, d)[2]
        for r, nbytes, out_ns, fresh, fill in measured:
            out.append(Profile(r, nbytes, out_ns, fresh, fill, floors[r.base]))
    return out


def _traffic(
    t: Timer, r: Target, labels: dict[str, Any], d: dict[str, Any]
) -> tuple[int, float | None, float, float]:
    """(bytes per element, out= ns, fresh floor ns, preallocated floor ns) of a row."""
    fn, args = labels[r.function]
    x = [d[a] for a in args]
    res = np.asarray(fn(*x))
    try:
        fn(*x, out=res)
        out_ns: float | None = t(lambda: fn(*x, out=res), r.n)
    except TypeError:
        out_ns = None
    read = sum(t(lambda a=a: a.max(), r.n) for a in x)
    one = np.ones((), res.dtype)
    fresh = t(lambda: np.full(res.shape, one), r.n)
    fill = t(lambda: res.fill(one), r.n)
    nbytes = (sum(a.nbytes for a in x) + res.nbytes) // r.n
    return nbytes, out_ns, read + fresh, read + fill


def profile_table(profiles: list[Profile]) -> list[str]:
    if not profiles:
        return []
    out = [
        "",
        "Where the time goes in the rows that miss their target (ns per element; memory floor: "
        "numpy reading the inputs and writing an output of the same shape, fresh / into out=):",
        "",
        "| function | dtype | B/element | fresh | floor | out= | floor | where the time goes |",
        "|---|---|---:|---:|---:|---:|---:|---|",
    ]
    for p in profiles:
        r = p.row
        o = "—" if p.out_ns is None else _fmt(p.out_ns)
        verdict = "(the scale of the ratios)" if r.group == "scale" else p.verdict()
        out.append(
            f"| {r.function} | {r.dtype} | {p.nbytes} | {_fmt(r.ns)} | {_fmt(p.floor_fresh)} "
            f"| {o} | {_fmt(p.floor_out)} | {verdict} |"
        )
    return out


def single_targets(t: Timer, floor_ns: float) -> list[Target]:
    first = [("so3.exp", so3.exp, ("w",)), ("so3.log", so3.log, ("R",))]
    fns = first + [f for g in GROUPS for f in g[3]]
    rows = []
    for dt, name in ((np.float64, "f64"), (np.float32, "f32")):
        d = _inputs(1, dt)
        # One element of each array; a scalar argument as a Python float (weak: it takes the
        # arrays' dtype), except an angle alone in float32, a 0-d float32 array.
        one = {k: a[0] if a.ndim > 1 else float(a[0]) for k, a in d.items()}
        if dt == np.float32:
            one["theta"] = d["theta"][:1].reshape(())
        for label, fn, args in fns:
            x = [one[a] for a in args]
            ns = t(lambda fn=fn, x=x: fn(*x), 1)
            rows.append(Target("single call", label, name, ns, floor_ns, "np.sin", 2.0, 1))
    return rows


def pinocchio_rows(t: Timer) -> list[tuple[str, float, float]]:
    """(operation, ours ns, Pinocchio ns) for single float64 calls; empty without ``pin``."""
    if pinocchio is None:
        return []
    w = np.array([0.3, -0.2, 1.1])
    r = np.asarray(so3.exp(w))
    return [
        ("so3.exp vs pin.exp3", t(lambda: so3.exp(w), 1), t(lambda: pinocchio.exp3(w), 1)),
        ("so3.log vs pin.log3", t(lambda: so3.log(r), 1), t(lambda: pinocchio.log3(r), 1)),
    ]


def _fmt(ns: float) -> str:
    return f"{ns:,.0f}" if ns >= 100 else f"{ns:.1f}"


def table(
    batch: list[Target], single: list[Target], pin: list[tuple[str, float, float]]
) -> list[str]:
    out = [
        "| group | function | dtype | ns/element | ratio | target | met |",
        "|---|---|---|---:|---:|---:|---|",
    ]
    for r in batch:
        out.append(
            f"| {r.group} | {r.function} | {r.dtype} | {_fmt(r.ns)} | {r.ratio:.2f}× so3.{r.base} "
            f"| ≤ {r.target:g}× | {'yes' if r.ratio <= r.target else '**no**'} |"
        )
    out += [
        "",
        "| single call | dtype | ns/call | ratio to np.sin | target | met |",
        "|---|---|---:|---:|---:|---|",
    ]
    for r in single:
        out.append(
            f"| {r.function} | {r.dtype} | {_fmt(r.ns)} | {r.ratio:.2f}× | ≤ {r.target:g}× "
            f"| {'yes' if r.ratio <= r.target else '**no**'} |"
        )
    if pin:
        out += [
            "",
            "| single call, float64 | expcoords ns | Pinocchio ns | faster |",
            "|---|---:|---:|---|",
        ]
        for label, ours, theirs in pin:
            met = "yes" if ours < theirs else "**no**"
            out.append(f"| {label} | {_fmt(ours)} | {_fmt(theirs)} | {met} |")
    else:
        out.append("\nPinocchio (`pin`) is not installed: no comparison with pin.exp3 / pin.log3.")
    return out
