"""Command-line interface: ``expcoords <command> [options]``.

The console script ``expcoords`` (declared in ``pyproject.toml``) calls :func:`main`.
Each subcommand is one :class:`Command`: a name, a one-line help text, a function that adds the
subcommand's options to its parser, and a function that runs it.  To add a subcommand, write those
two functions and append a :class:`Command` to :data:`COMMANDS`.
"""

from __future__ import annotations

import argparse
import io
import sys
from collections.abc import Callable
from dataclasses import dataclass
from typing import TextIO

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


def _run_tour(args: argparse.Namespace, out: TextIO) -> int:
    from expcoords import tour  # imported here so that `--help` works without the extension

    tour.run(out, seed=args.seed)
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
            "the singular cases θ = 0 and θ = π), non-uniqueness, Euler's theorem, and where the "
            "textbook arccos formula loses digits. The output is plain text and deterministic."
        ),
        configure=_configure_tour,
        run=_run_tour,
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
    return status


if __name__ == "__main__":
    sys.exit(main())
