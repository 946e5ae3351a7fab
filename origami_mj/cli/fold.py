"""The ``origami-mj`` commands of FOLD files: fold one, describe one, export a generator's.

    origami-mj fold FILE.fold --percent 50 [--frame K] [--scale S] [--out OUT.fold]
                              [--video OUT.mp4] [--json]
    origami-mj pattern fold FILE.fold [--frame K] [--scale S] [--json]
    origami-mj export fold miura|kresling|arc-miura|quadruped|crawler|square-twist --out F.fold

``--out`` and ``--video`` are written atomically; bad input is one line on stderr and a
non-zero exit (through :func:`origami_mj.cli.main`'s handler); ``fold`` exits 1 when the
solver did not converge (its report says ``"converged": false``). Lengths in metres.
"""

from __future__ import annotations

import argparse
import sys
import warnings

from origami_mj.atomic import atomic_write_json, prepare_output

from .common import add_json, count, percent, positive
from .common import report as print_report

#: the generators ``export fold`` writes, with their default parameters
GENERATORS = ("miura", "kresling", "arc-miura", "quadruped", "crawler", "square-twist")


def _frame_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("file", help="a FOLD 1.2 file (.fold, JSON)")
    p.add_argument("--frame", type=count(0), help="frame index (default: the creasePattern "
                   "frame, else 0)")
    p.add_argument("--scale", type=positive, help="metres per file unit (default: the "
                   "file's frame_unit)")
    p.add_argument("--lenient", action="store_true", help="warn, not fail, where a fold "
                   "angle's sign contradicts its assignment")
    add_json(p)


def register(sub) -> None:
    """Add the ``fold`` command to ``sub`` (the main parser's sub-commands)."""
    pf = sub.add_parser("fold", help="fold a FOLD crease pattern to a percent of its fold "
                        "angles (quasi-static bar-and-hinge mechanics)",
                        description="Fold a FOLD crease pattern from flat toward a percent "
                                    "of its fold angles; report strain, angle error and the "
                                    "facets' share of the energy.")
    _frame_args(pf)
    pf.add_argument("--percent", type=percent, default=100.0,
                    help="percent of the target fold angles, in [0, 100]")
    pf.add_argument("--out", help="write the folded state as FOLD (the input's order)")
    pf.add_argument("--video", help="an .mp4/.gif of the fold (or a .png still of the "
                    "folded state), facets coloured by strain")
    pf.add_argument("--frames", type=count(2, 600), default=30, help="video frames")
    pf.set_defaults(func=cmd_fold)


def add_file_commands(pattern_kinds, export_kinds) -> None:
    """Add ``pattern fold FILE`` and ``export fold PATTERN`` to the ``pattern`` and
    ``export`` commands' sub-parsers."""
    pp = pattern_kinds.add_parser("fold", help="counts, groups and bounding box (m) of a "
                                  "FOLD file")
    _frame_args(pp)
    pp.set_defaults(func=cmd_pattern_fold)
    pe = export_kinds.add_parser("fold", help="write a generator's pattern as FOLD 1.2")
    pe.add_argument("pattern", choices=GENERATORS)
    pe.add_argument("--out", required=True, help="the .fold file to write")
    pe.set_defaults(func=cmd_export_fold)


def _load(args):
    """The pattern of ``args.file``; warnings become one line each on stderr."""
    from origami_mj.patterns import from_fold

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        pattern = from_fold(args.file, frame=args.frame, scale=args.scale,
                            strict=not args.lenient)
    for w in caught:
        print(f"origami-mj: warning: {' '.join(str(w.message).split())}", file=sys.stderr)
    return pattern


def describe(pattern) -> dict:
    """Counts, groups (hinge counts), node sets and bounding box (m) of a pattern."""
    lo, hi = pattern.nodes.min(axis=0), pattern.nodes.max(axis=0)
    return {
        "name": pattern.name,
        "vertices": int(pattern.n_nodes),
        "bars": int(pattern.n_bars),
        "faces": int(len(pattern.faces)),
        "fold_creases": int(len(pattern.fold_creases)),
        "facet_hinges": int(len(pattern.facet_hinges)),
        "groups": {k: int(len(v)) for k, v in pattern.groups.items()},
        "node_sets": {k: int(len(v)) for k, v in pattern.node_sets.items()},
        "bounding_box_m": {"min": lo.tolist(), "max": hi.tolist(), "size": (hi - lo).tolist()},
    }


def cmd_pattern_fold(args) -> int:
    """Print a FOLD file's counts, groups and bounding box."""
    return print_report(describe(_load(args)), args.json, indent=None)


def cmd_fold(args) -> int:
    """Fold the file's pattern to ``--percent``; print the report (exit 1 if unconverged)."""
    from origami_mj.mechanics.folding import fold
    from origami_mj.patterns import to_fold

    if args.video and not args.video.lower().endswith((".mp4", ".gif", ".png")):
        raise ValueError(f"--video {args.video!r} is invalid: must end in .mp4, .gif or .png")
    for path in (args.out, args.video):
        if path:
            prepare_output(path)  # a bad output path fails before any work
    pattern = _load(args)
    report = fold(pattern, args.percent)
    if args.out:
        atomic_write_json(args.out, to_fold(pattern, positions=report["positions"],
                                            angles=report["angles"]), indent=None)
    if args.video:
        from origami_mj.rendering.fold_video import write_fold_video

        write_fold_video(args.video, pattern, args.percent, args.frames)
    summary = {k: v for k, v in report.items() if k not in ("positions", "angles")}
    summary.update(file=args.file, out=args.out, video=args.video)
    print_report(summary, args.json, indent=None)
    return 0 if report["converged"] else 1


def cmd_export_fold(args) -> int:
    """Write a generator's default pattern as FOLD 1.2."""
    from origami_mj import patterns
    from origami_mj.patterns import to_fold
    from origami_mj.robots.miura_crawler import miura_crawler
    from origami_mj.robots.quadruped import arc_miura_quadruped

    make = {"miura": patterns.miura_ori, "kresling": patterns.kresling_stack,
            "arc-miura": patterns.arc_miura, "quadruped": arc_miura_quadruped,
            "crawler": miura_crawler,
            "square-twist": lambda: patterns.from_fold(patterns.square_twist_fold(3)),
            }[args.pattern]
    prepare_output(args.out)
    atomic_write_json(args.out, to_fold(make()), indent=None)
    print(args.out)
    return 0
