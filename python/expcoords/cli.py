"""Command-line interface: ``expcoords <command> [options]``.

The console script ``expcoords`` (declared in ``pyproject.toml``) calls :func:`main`.
Each subcommand is one :class:`Command`: a name, a one-line help text, a function that adds the
subcommand's options to its parser, and a function that runs it.  To add a subcommand, write those
two functions and append a :class:`Command` to :data:`COMMANDS`.
"""

from __future__ import annotations

import argparse
import io
import itertools
import json
import math
import re
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TextIO

__all__ = ["COMMANDS", "Command", "build_parser", "main"]


@dataclass(frozen=True)
class Command:
    """One ``expcoords`` subcommand."""

    name: str
    help: str
    description: str
    configure: Callable[[argparse.ArgumentParser], None]
    run: Callable[[argparse.Namespace, TextIO], int]


# --------------------------------------------------------------------------------------- tour


def _configure_tour(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--seed",
        type=int,
        default=0,
        metavar="N",
        help="seed of the random examples (default: %(default)s; the output is deterministic)",
    )

    parser.add_argument(
        "--figures",
        metavar="DIR",
        default=None,
        help="also write the tour's figures (rotation, accuracy, unwrap, jacobian) into DIR "
        "(needs matplotlib: pip install 'expcoords[plot]')",
    )
    parser.add_argument(
        "--format", choices=("png", "svg", "pdf"), default="png", help="figure format (png)"
    )


def _run_tour(args: argparse.Namespace, out: TextIO) -> int:
    from expcoords import tour  # imported here so that `--help` works without the extension

    if args.figures is not None:
        _need_matplotlib()
    tour.run(out, seed=args.seed)
    if args.figures is not None:
        out.flush()
        for path in tour.write_figures(args.figures, seed=args.seed, fmt=args.format):
            sys.stderr.write(f"wrote {path}\n")
    return 0


def _need_matplotlib() -> None:
    import importlib.util

    if importlib.util.find_spec("matplotlib") is None:
        raise _CliError("figures need matplotlib: pip install 'expcoords[plot]'")


# -------------------------------------------------------------------------------------- plot


def _configure_plot(parser: argparse.ArgumentParser) -> None:
    _numbers_parser(parser)
    parser.add_argument(
        "w", nargs="*", type=float, metavar="W", help="the rotation vector WX WY WZ (radians)"
    )
    parser.add_argument(
        "-o", "--output", required=True, metavar="FILE", help="FILE.png, FILE.svg or FILE.pdf"
    )
    parser.add_argument(
        "--accuracy",
        action="store_true",
        help="instead: the accuracy figure (error in eps of so3.log, the textbook arccos "
        "formula and scipy against a 50-digit mpmath reference, θ from 1e-12 to π)",
    )


def _run_plot(args: argparse.Namespace, out: TextIO) -> int:
    if args.accuracy == bool(args.w) or (args.w and len(args.w) != 3):
        raise _CliError("give the three numbers WX WY WZ, or --accuracy (not both)")
    if Path(args.output).suffix.lower() not in (".png", ".svg", ".pdf"):
        raise _CliError(f"the output must end in .png, .svg or .pdf, got {args.output!r}")
    _need_matplotlib()
    from expcoords import plot

    fig = plot.accuracy_figure() if args.accuracy else plot.rotation_figure(args.w)
    out.write(f"wrote {plot.save(fig, args.output)}\n")
    return 0


# -------------------------------------------------------------------------------- exp and log

#: Also treat ``-1e-3``, ``-.5``, ``-inf`` and ``-nan`` as numbers, not as options.
_NEGATIVE = re.compile(r"^-(?:\d|\.\d|inf|nan)", re.IGNORECASE)


def _numbers_parser(parser: argparse.ArgumentParser) -> None:
    parser._negative_number_matcher = _NEGATIVE


def _json_float(x: float) -> float | None:
    return x if math.isfinite(x) else None


def _fmt(x: float) -> str:
    return repr(float(x) + 0.0)  # shortest round-trip text; -0.0 prints as 0.0


def _matrix_lines(r: Any, indent: str = "  ") -> list[str]:
    cells = [[_fmt(c) for c in row] for row in r]
    width = max(len(c) for row in cells for c in row)
    return [indent + "[ " + "  ".join(c.rjust(width) for c in row) + " ]" for row in cells]


def _vec(v: Any) -> str:
    return "(" + ", ".join(_fmt(c) for c in v) + ")"


def _rotation_report(w: Any, r: Any, out: TextIO, as_json: bool, first: str) -> None:
    import numpy as np

    from expcoords import so3

    axis, angle = so3.axis_angle(r, check="none") if np.isfinite(r).all() else (w * np.nan, np.nan)
    defect, det = so3.diagnostics(r)
    if as_json:
        doc = {
            "w": [_json_float(float(c)) for c in w],
            "R": [[_json_float(float(c)) for c in row] for row in r],
            "angle": _json_float(float(angle)),
            "axis": [_json_float(float(c)) for c in axis],
            "defect": _json_float(float(defect)),
            "det": _json_float(float(det)),
        }
        order = ("w", "R") if first == "w" else ("R", "w")
        doc = {k: doc[k] for k in (*order, "angle", "axis", "defect", "det")}
        out.write(json.dumps(doc, allow_nan=False) + "\n")
        return
    theta = float(angle)
    deg = math.degrees(theta)
    text = [
        f"w = {_vec(w)}",
        f"angle θ = |w| = {_fmt(theta)} rad ({deg:.6g}°), axis ω = {_vec(axis)}",
        "R = exp(hat(w)) =",
        *_matrix_lines(r),
        f"orthogonality defect max|RᵀR − I| = {float(defect):.2e}, det R = {_fmt(float(det))}",
    ]
    if first == "R":
        text = ["R =", *_matrix_lines(r), f"w = log(R) = {_vec(w)}", *text[1:2], text[-1]]
    out.write("\n".join(text) + "\n")


def _configure_exp(parser: argparse.ArgumentParser) -> None:
    _numbers_parser(parser)
    for name in ("WX", "WY", "WZ"):
        parser.add_argument(name.lower(), type=float, metavar=name, help=f"{name[1]} of w, rad")
    parser.add_argument("--json", action="store_true", help="print one JSON object")


def _run_exp(args: argparse.Namespace, out: TextIO) -> int:
    import numpy as np

    from expcoords import so3

    w = np.array([args.wx, args.wy, args.wz], dtype=np.float64)
    _rotation_report(w, np.asarray(so3.exp(w)), out, args.json, "w")
    return 0


def _read_numbers(text: str) -> list[float]:
    """Numbers in ``text``, separated by whitespace, commas, semicolons or brackets (JSON too)."""
    fields = re.sub(r"[\[\](),;]", " ", text).split()
    try:
        return [float(f) for f in fields]
    except ValueError as exc:
        raise _cli_error(f"not a number in the input: {exc}") from None


class _CliError(Exception):
    pass


def _cli_error(message: str) -> _CliError:
    return _CliError(message)


def _configure_log(parser: argparse.ArgumentParser) -> None:
    _numbers_parser(parser)
    parser.add_argument(
        "r",
        nargs="*",
        type=float,
        metavar="RIJ",
        help="the 9 entries R11 R12 R13 R21 ... R33, row by row (none: read them from stdin, "
        "separated by whitespace, commas or brackets, e.g. [[1, 0, 0], [0, 1, 0], [0, 0, 1]])",
    )
    parser.add_argument(
        "--check",
        choices=("raise", "project", "none"),
        default="raise",
        help="a matrix that is no rotation: fail (raise, default), take the log of its nearest "
        "rotation (project), or trust it (none)",
    )
    parser.add_argument("--json", action="store_true", help="print one JSON object")


def _run_log(args: argparse.Namespace, out: TextIO) -> int:
    import numpy as np

    from expcoords import so3

    values = args.r if args.r else _read_numbers(sys.stdin.read())
    if len(values) != 9:
        raise _cli_error(f"expected the 9 entries of a 3×3 matrix, got {len(values)} numbers")
    r = np.array(values, dtype=np.float64).reshape(3, 3)
    if args.check == "raise" and np.isfinite(r).all() and not so3.is_rotation(r):
        defect, det = so3.diagnostics(r)
        raise _cli_error(
            f"not a rotation matrix: orthogonality defect max|RᵀR − I| = {float(defect):.3g}, "
            f"det R = {float(det):.6g}; use --check project for the log of its nearest rotation"
        )
    w = np.asarray(so3.log(r, check=args.check))
    if args.check == "project":
        r = np.asarray(so3.nearest_rotation(r))
    _rotation_report(w, r, out, args.json, "R")
    return 0


# ------------------------------------------------------------------------------------ check


def _configure_check(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("file", metavar="FILE", help="rows of 9 numbers (.npy, .csv, text, -)")
    parser.add_argument(
        "--tol",
        type=float,
        default=None,
        help="tolerance of the orthogonality defect (default: so3.is_rotation's, 1e-5 for "
        "float64, 1e-4 for float32)",
    )
    parser.add_argument(
        "--failures", action="store_true", help="list only the rows that are not rotations"
    )
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.add_argument("--quiet", "-q", action="store_true", help="no progress bar")


def _run_check(args: argparse.Namespace, out: TextIO) -> int:
    import numpy as np

    from expcoords import _cli_io as cio
    from expcoords import so3

    rep = cio.Rep("matrix", 9)
    progress = cio.Progress("check", enabled=not args.quiet)
    records: list[dict[str, Any]] = []
    n = bad = 0
    if not args.json:
        out.write(f"{'where':<24}{'defect':>12}{'det':>22}  is_rotation\n")
    try:
        for block in cio.read_blocks(args.file, rep):
            r = block.rows.reshape(-1, 3, 3)
            defect, det = (np.atleast_1d(np.asarray(x)) for x in so3.diagnostics(r))
            ok = np.atleast_1d(np.asarray(so3.is_rotation(r, tol=args.tol)))
            n += ok.size
            bad += int((~ok).sum())
            for i in np.flatnonzero(~ok) if args.failures else range(ok.size):
                where = int(block.where[i])
                if args.json:
                    records.append(
                        {
                            block.kind: where,
                            "defect": float(defect[i]),
                            "det": float(det[i]),
                            "is_rotation": bool(ok[i]),
                        }
                    )
                else:
                    label = f"{block.kind} {where}"
                    d, t = float(defect[i]), _fmt(float(det[i]))
                    out.write(f"{label:<24}{d:>12.2e}{t:>22}  {bool(ok[i])}\n")
            progress.update(ok.size, block.done, block.total)
    finally:
        progress.close()
    if args.json:
        doc = {"file": args.file, "rows": n, "rotations": n - bad, "records": records}
        out.write(json.dumps(doc) + "\n")
    else:
        out.write(f"{n} rows: {n - bad} rotations, {bad} not\n")
    return 0 if bad == 0 else 1


# ---------------------------------------------------------------------------------- convert


def _configure_convert(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("input", metavar="IN", help="input file (.npy, .csv, text; - for stdin)")
    parser.add_argument("output", metavar="OUT", help="output file (.npy, .csv, text; - stdout)")
    reps = "rotvec|matrix|quat-xyzw|quat-wxyz|euler:SEQ"
    parser.add_argument("--from", dest="src", required=True, metavar=reps, help="input rows")
    parser.add_argument("--to", dest="dst", required=True, metavar=reps, help="output rows")
    parser.add_argument(
        "--check",
        choices=("raise", "project", "none"),
        default="raise",
        help="matrix input that is no rotation: fail naming the line (raise, default), use its "
        "nearest rotation (project), or trust it (none)",
    )
    parser.add_argument("--degrees", action="store_true", help="Euler angles in degrees")
    parser.add_argument(
        "--chunk", type=int, default=65536, metavar="ROWS", help="rows per block (%(default)s)"
    )
    parser.add_argument("--quiet", "-q", action="store_true", help="no progress bar")


def _run_convert(args: argparse.Namespace, out: TextIO) -> int:
    import numpy as np

    from expcoords import _cli_io as cio

    try:
        src, dst = cio.parse_rep(args.src), cio.parse_rep(args.dst)
    except ValueError as exc:
        raise _cli_error(str(exc)) from None
    if args.chunk < 1:
        raise _cli_error("--chunk must be at least 1")
    blocks = cio.read_blocks(args.input, src, chunk=args.chunk)
    progress = cio.Progress("convert", enabled=not args.quiet)
    # float32 .npy in -> float32 .npy out; text is always float64
    first = next(blocks, None)
    dtype: Any = np.float64
    if first is not None and first.rows.dtype == np.float32 and args.output.endswith(".npy"):
        dtype = np.float32

    def pump(f: Any) -> None:
        writer = cio.open_writer(f, args.output, dst, dtype)
        for block in itertools.chain([] if first is None else [first], blocks):
            cio.validate(block, src, args.check)
            with np.errstate(all="ignore"):
                rows = cio.convert_block(block.rows, src, dst, args.check, args.degrees)
            writer.write(np.asarray(rows))
            progress.update(block.rows.shape[0], block.done, block.total)
        writer.close()

    try:
        if args.output == "-":
            pump(sys.stdout.buffer)
        else:
            with cio.atomic_output(args.output) as f:
                pump(f)
    finally:
        progress.close()
    return 0


COMMANDS: list[Command] = [
    Command(
        name="tour",
        help="a computed walk through exponential coordinates (Murray, Li & Sastry §2.2)",
        description=(
            "Walk through the lecture on exponential coordinates of rotations (Murray, Li & "
            "Sastry, A Mathematical Introduction to Robotic Manipulation, §2.2) with live numbers "
            "from expcoords.so3: hat/vee and so(3), Lemma 2.3, Rodrigues' formula against the "
            "power series, Prop. 2.4 (exp lands in SO(3)), Prop. 2.5 (the logarithm, including "
            "the singular cases θ = 0 and θ = π), non-uniqueness, Euler's theorem, where the "
            "textbook arccos formula loses digits, the branches of the logarithm (log_branch, "
            "log_near, unwrap of a spinning trajectory) and the Jacobians of exp. The output is "
            "plain text and deterministic; --figures DIR also draws the figures."
        ),
        configure=_configure_tour,
        run=_run_tour,
    ),
    Command(
        name="exp",
        help="the rotation matrix exp(hat(w)) of a rotation vector",
        description=(
            "Print R = exp(hat(w)) (Rodrigues' formula) of the rotation vector w = (WX, WY, WZ) "
            "in radians, with its angle, axis and orthogonality diagnostics. Numbers are printed "
            "as the shortest text that reads back to the same float64. Negative numbers such as "
            "-1e-3 are taken as numbers."
        ),
        configure=_configure_exp,
        run=_run_exp,
    ),
    Command(
        name="log",
        help="the exponential coordinates w = log(R) of a rotation matrix",
        description=(
            "Print the principal logarithm w = log(R), |w| <= π, of the 3×3 matrix R given as "
            "9 numbers row by row, on the command line or on stdin. At θ = π the sign rule "
            "applies (the first non-zero component is positive). Exit status 1 when R is not a "
            "rotation (with --check raise)."
        ),
        configure=_configure_log,
        run=_run_log,
    ),
    Command(
        name="check",
        help="are the rows of a file rotation matrices? (defect, det per row)",
        description=(
            "For each row of 9 numbers (R11 ... R33; an .npy may be (N, 3, 3)) print the "
            "orthogonality defect max|RᵀR − I|, det R and whether it is a rotation "
            "(so3.is_rotation), then a summary. Exit status 0 when every row is a rotation, "
            "1 when some row is not, 2 on malformed input."
        ),
        configure=_configure_check,
        run=_run_check,
    ),
    Command(
        name="convert",
        help="convert a file of rotations between rotvec, matrix, quaternions and Euler angles",
        description=(
            "Convert a file with one rotation per row between representations: rotvec (3 "
            "numbers, radians), matrix (9, row-major), quat-xyzw / quat-wxyz (4), euler:SEQ (3; "
            "SEQ like xyz extrinsic or ZYZ intrinsic, scipy's convention). Files are .npy, "
            ".csv or whitespace text (by extension; - is stdin/stdout); blank lines and # "
            "comments are skipped. Large files are streamed in blocks, with a progress bar "
            "when stderr is a terminal. A malformed row stops the conversion with its line "
            "number and nothing is written: the output appears only when every row converted."
        ),
        configure=_configure_convert,
        run=_run_convert,
    ),
    Command(
        name="plot",
        help="draw a rotation (axis, angle, frames; MLS Fig. 2.2) or the accuracy figure",
        description=(
            "Draw the rotation exp(hat(w)) of w = (WX, WY, WZ): its axis ω, the frame before "
            "(dashed) and after (solid), the arcs swept through the angle θ, and the same "
            "rotation as (−ω, 2π − θ). With --accuracy instead: the error in eps of so3.log, "
            "the textbook arccos formula and scipy (if installed) for θ from 1e-12 to π. "
            "Needs matplotlib (pip install 'expcoords[plot]')."
        ),
        configure=_configure_plot,
        run=_run_plot,
    ),
]


# --------------------------------------------------------------------------------------- parser


def _version() -> str:
    try:
        from importlib.metadata import PackageNotFoundError, version
    except ImportError:  # pragma: no cover - Python < 3.8
        return "unknown"
    try:
        return version("expcoords")
    except PackageNotFoundError:
        return "unknown"


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of the ``expcoords`` command, one subparser per :data:`COMMANDS`."""
    parser = argparse.ArgumentParser(
        prog="expcoords",
        description=(
            "expcoords: exponential coordinates of rotations (SO(3)) for numpy, with a Rust "
            "core. Run `expcoords COMMAND --help` for the options of a command."
        ),
        epilog="Library use: `from expcoords import so3`; so3.exp, so3.log, so3.axis_angle, ...",
    )
    parser.add_argument(
        "--version", action="version", version=f"%(prog)s {_version()}", help="print the version"
    )
    sub = parser.add_subparsers(title="commands", dest="command", metavar="COMMAND", required=True)
    for command in COMMANDS:
        p = sub.add_parser(command.name, help=command.help, description=command.description)
        command.configure(p)
        p.set_defaults(_run=command.run)
    return parser


def _exit_status(code: object) -> int:
    """The exit status that ``sys.exit(code)`` would give."""
    if code is None:
        return 0
    if isinstance(code, int):
        return code
    return 1


def _printable(stream: TextIO) -> TextIO:
    """The stream, made safe for the tour's Greek letters on terminals that cannot encode them."""
    encoding = (getattr(stream, "encoding", None) or "").lower().replace("-", "")
    if isinstance(stream, io.TextIOWrapper) and encoding not in ("utf8", "utf16", "utf32"):
        stream.reconfigure(errors="replace")
    return stream


def main(argv: list[str] | None = None) -> int:
    """Run ``expcoords`` with the arguments ``argv`` (default: ``sys.argv[1:]``).

    Returns the exit status: 0 on success, 2 for a usage error (argparse's message goes to stderr).
    """
    parser = build_parser()
    try:
        args = parser.parse_args(None if argv is None else list(argv))
    except SystemExit as exc:  # --help, --version and usage errors
        return _exit_status(exc.code)
    run: Callable[[argparse.Namespace, TextIO], int] = args._run
    out = _printable(sys.stdout)
    try:
        status = run(args, out)
        out.flush()
    except BrokenPipeError:  # `expcoords tour | head`
        # Python flushes stdout again at exit; point it at devnull so that flush cannot fail.
        import os

        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 1
    except (_CliError, ValueError, OSError) as exc:  # bad input: one line, no traceback
        out.flush()
        text = str(exc) if not isinstance(exc, OSError) else f"{exc.strerror}: {exc.filename}"
        sys.stderr.write(f"expcoords {args.command}: error: {text}\n")
        return 1 if isinstance(exc, OSError) else 2
    return status


if __name__ == "__main__":
    sys.exit(main())
