"""Argument types, the report printer and error reporting shared by the ``origami-mj`` commands.

Every command fails with ONE line on stderr and a non-zero exit: argparse errors (exit 2)
through :class:`Parser`, and the expected errors of a run (bad values, the file system,
a diverging simulation, a missing OpenGL backend) through :func:`one_line` in
:func:`origami_mj.cli.main` (exit 2 for bad input, 1 otherwise). Every report is printed
by :func:`report`.
"""

from __future__ import annotations

import argparse
import math
import os
import subprocess
import sys

from origami_mj.json_safe import json_text
from origami_mj.validation import MAX_FRAME  # noqa: F401  (the --width/--height bound)


class Parser(argparse.ArgumentParser):
    """argparse with a one-line error on stderr (exit 2), no usage block."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message} (see --help)\n")


def positive(text: str) -> float:
    """argparse type: a finite number > 0."""
    return _number(text, lambda v: v > 0, "a finite number > 0")


def nonnegative(text: str) -> float:
    """argparse type: a finite number >= 0."""
    return _number(text, lambda v: v >= 0, "a finite number >= 0")


def finite(text: str) -> float:
    """argparse type: a finite number."""
    return _number(text, lambda v: True, "a finite number")


def percent(text: str) -> float:
    """argparse type: a number in [0, 100]."""
    return _number(text, lambda v: 0.0 <= v <= 100.0, "a number in [0, 100]")


def _number(text, ok, valid):
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is invalid: must be {valid}") from None
    if not (math.isfinite(v) and ok(v)):
        raise argparse.ArgumentTypeError(f"{text!r} is invalid: must be {valid}")
    return v


def count(minimum: int, maximum: int | None = None):
    """argparse type: an integer in [minimum, maximum]."""
    valid = f"an integer >= {minimum}" + (f" and <= {maximum}" if maximum is not None else "")

    def parse(text: str) -> int:
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is invalid: must be {valid}") from None
        if v < minimum or (maximum is not None and v > maximum):
            raise argparse.ArgumentTypeError(f"{text!r} is invalid: must be {valid}")
        return v

    parse.__name__ = "integer"
    return parse


#: what a command can raise for a reason outside the program: bad input (ValueError,
#: TypeError), the file system (OSError), a diverging simulation or a missing OpenGL
#: backend (RuntimeError: DivergenceError, RenderError), too little memory
EXPECTED_ERRORS = (ValueError, TypeError, OSError, RuntimeError, MemoryError)


def one_line(exc: BaseException) -> str:
    """An exception as one line: file-system errors as 'reason: path'."""
    if isinstance(exc, OSError) and exc.strerror:
        where = " -> ".join(str(f) for f in (exc.filename, exc.filename2) if f is not None)
        text = f"{exc.strerror}: {where}" if where else exc.strerror
    else:
        text = str(exc) or type(exc).__name__
    return " ".join(text.split())



def add_json(p: argparse.ArgumentParser) -> None:
    """The ``--json`` flag every reporting command has."""
    p.add_argument("--json", action="store_true",
                   help="print the report as JSON (NaN and infinity as null)")


def report(out: dict, as_json: bool, indent: int = 2) -> int:
    """Print a command's numbers: strict JSON, or one aligned ``key: value`` line each.

    The one printer of every ``origami-mj`` command. JSON goes through
    :func:`origami_mj.json_safe.json_text`, so a non-finite number is printed as ``null``,
    never as the invalid ``NaN``.
    """
    if as_json:
        print(json_text(out, indent=indent))
    else:
        width = max((len(str(k)) for k in out), default=0)
        for k, v in out.items():
            print(f"{k:>{width}}: {v}")
    return 0


def with_gl_fallback(run, args) -> int:
    """Run a rendering command; if EGL cannot make a context, re-run it under OSMesa.

    MuJoCo picks its GL backend at import, so the retry is a fresh process.
    """
    if os.environ.get("MUJOCO_GL") != "osmesa" and not os.environ.get("_ORIGAMI_NO_FALLBACK"):
        try:
            return run(args)
        except Exception as exc:  # noqa: BLE001 - any backend failure falls back
            from origami_mj.rendering.video import RenderError

            if not isinstance(exc, RenderError):
                raise
            print(f"EGL failed ({exc}); retrying with OSMesa", file=sys.stderr)
            env = dict(os.environ, MUJOCO_GL="osmesa", PYOPENGL_PLATFORM="osmesa",
                       _ORIGAMI_NO_FALLBACK="1")
            return subprocess.call([sys.executable, "-m", "origami_mj.cli", *sys.argv[1:]],
                                   env=env)
    return run(args)
