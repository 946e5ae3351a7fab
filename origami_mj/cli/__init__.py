"""The ``origami-mj`` command line: one module per command family.

    origami-mj pattern miura --rows 9 --cols 9 --a 0.016 --b 0.010 --sector-deg 50 --fold-deg 60 --json
    origami-mj export miura --out assets/miura_9x9.xml
    origami-mj fold FILE.fold --percent 50 --out folded.fold --json   # any FOLD crease pattern
    origami-mj pattern FILE.fold --json          # = pattern fold FILE.fold
    origami-mj export miura --format fold --out miura.fold   # = export fold miura
    origami-mj render miura --seconds 2 --out out/miura.mp4
    origami-mj gallery --out docs
    origami-mj demo [--out out/demo] [--seconds 4] [--json]
    origami-mj robot quadruped --gait trot --seconds 20 --video out/trot.mp4
    origami-mj crawl kresling --cycles 3 --period 4 --json   # one-actuator crawlers (Ch. 3-4)
    origami-mj record origami_mj/KreslingCrawler-v0 --policy random --out out/record.mp4
    origami-mj reservoir --task vanderpol --json
    origami-mj kresling --sides 8 --side-length 0.030 --angle-ratio 0.8 --l0 0.015 --json
    origami-mj optimize --task quadratic --budget 300 --workers 2 --out DIR --json  # CMA-ES
    origami-mj viewer-plugin     # link the plugin into mujoco's folder for mujoco.viewer

``origami-mj COMMAND --help`` describes each. Lengths are metres, times seconds, angles
degrees where the flag says ``-deg``. Every error is one line on stderr with a non-zero
exit (2 for bad input); ``--json`` output is strict JSON (null, never NaN).
"""

from __future__ import annotations

import argparse
import sys

from . import demo, fold, mechanics, optimize, patterns, render, reservoir, robots
from .common import EXPECTED_ERRORS, Parser, one_line

#: the command families, in the order ``--help`` lists them
COMMAND_MODULES = (patterns, fold, render, demo, robots, reservoir, mechanics, optimize)


def build_parser() -> Parser:
    """The ``origami-mj`` parser with every command family's sub-commands."""
    parser = Parser(prog="origami-mj", description=__doc__,
                    formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for module in COMMAND_MODULES:
        module.register(sub)
    return parser


def spelled_out(argv: list[str]) -> list[str]:
    """``argv`` with the short forms of the FOLD commands spelled out:
    ``pattern FILE.fold ...`` is ``pattern fold FILE.fold ...`` and ``export PATTERN
    --format fold ...`` is ``export fold PATTERN ...`` (``--format mjcf``: the MJCF
    export, as without it)."""
    argv = list(argv)
    if len(argv) > 1 and argv[0] == "pattern" and argv[1].lower().endswith(".fold"):
        return ["pattern", "fold", *argv[1:]]
    if argv and argv[0] == "export":
        for k, a in enumerate(argv):
            fmt = a.split("=", 1)[1] if a.startswith("--format=") else (
                argv[k + 1] if a == "--format" and k + 1 < len(argv) else None)
            if fmt is None:
                continue
            rest = argv[:k] + argv[k + (1 if "=" in a else 2):]
            if fmt == "fold" and len(rest) > 1:
                return ["export", "fold", *rest[1:]]
            if fmt == "mjcf":
                return rest
            return argv  # the parser names the bad value
    return argv


def main(argv=None) -> int:
    """Run ``origami-mj`` with ``argv`` (default: the process's); the exit status."""
    argv = spelled_out(sys.argv[1:] if argv is None else argv)
    args = build_parser().parse_args(argv)  # a bad argument: one line (Parser.error), exit 2
    try:
        check = getattr(args, "check", None)
        if check is not None:
            check(args)  # options that only make sense together
        return args.func(args)
    except KeyboardInterrupt:
        print("origami-mj: interrupted", file=sys.stderr)
        return 130
    except EXPECTED_ERRORS as exc:
        print(f"origami-mj: error: {one_line(exc)}", file=sys.stderr)
        return 1 if isinstance(exc, (OSError, RuntimeError, MemoryError)) else 2
