"""``origami-mj reservoir``: train the origami reservoir on a task of Section 5.3.

    origami-mj reservoir --task vanderpol --seed 0 --json
    origami-mj reservoir --task emulation --rows 5 --cols 5 --train-seconds 20

Prints ``task``, ``mse``, ``recovered`` and ``wall_seconds`` (see :func:`cmd_reservoir`).
"""

from __future__ import annotations

import math

from origami_mj.validation import check_real

from .common import add_json, count, positive, report


def register(sub) -> None:
    """Add ``reservoir`` to ``sub``."""
    pq = sub.add_parser("reservoir", help="train the origami reservoir on a task (Section 5.3)")
    pq.add_argument("--task", default="vanderpol",
                    choices=["emulation", "quadratic", "vanderpol", "lissajous", "modulation",
                             "hybrid"])
    pq.add_argument("--rows", type=count(3), default=9)
    pq.add_argument("--cols", type=count(3), default=9)
    pq.add_argument("--seed", type=count(0), default=0)
    pq.add_argument("--train-seconds", type=positive, default=None,
                    help="teacher forcing, s (default: 100; modulation/hybrid: C.2's 500; "
                         "emulation: the whole run)")
    pq.add_argument("--closed-seconds", type=positive, default=100.0,
                    help="closed loop after training and from rest, s")
    pq.add_argument("--material", default=None, choices=["appendix", "table"],
                    help="default: the task's (appendix for closed loops, table for emulation)")
    add_json(pq)
    pq.set_defaults(func=cmd_reservoir)


def cmd_reservoir(args) -> int:
    """Train and run one reservoir task; prints ``task``, ``mse``, ``recovered``, ``wall_seconds``.

    ``mse``: closed-loop MSE over the first 10 s (pattern, modulation and hybrid tasks,
    C.2's definition; None if the loop diverged, with ``diverged`` saying why) or the test
    MSE per target (emulation). ``recovered``: the closed loop from total rest reaches the
    cycle (pattern tasks; modulation/hybrid: the envelope follows the target's).
    """
    from origami_mj.reservoir.experiments import (
        EMULATION_NAMES, public, run_emulation, run_hybrid, run_modulation, run_pattern)
    from origami_mj.patterns.miura import miura_ori

    pattern = None if (args.rows, args.cols) == (9, 9) else miura_ori(
        args.cols, args.rows, a=0.016, b=0.010, sector_angle=math.radians(50.0),
        fold_angle=math.radians(60.0))
    material = {} if args.material is None else {"material": args.material}
    train = {} if args.train_seconds is None else {"train_seconds": args.train_seconds}
    if args.task == "emulation":
        seconds = train.get("train_seconds", 100.0)
        # the emulation's whole run is its training: checked here under the option's name
        check_real("--train-seconds", seconds, 0.4, unit="s (40 samples of 10 ms at least)")
        res = public(run_emulation(pattern, seconds=seconds, seed=args.seed, **material))
        res["mse"] = {name: res["results"]["tau=0"][name]["mse_test"] for name in EMULATION_NAMES}
        res["recovered"] = None
    elif args.task in ("modulation", "hybrid"):
        run = run_hybrid if args.task == "hybrid" else run_modulation
        res = public(run(pattern, seed=args.seed, closed_seconds=args.closed_seconds,
                         rest_seconds=args.closed_seconds, **train, **material))
    else:
        res = public(run_pattern(args.task, pattern=pattern, seed=args.seed,
                                 closed_seconds=args.closed_seconds, **train, **material))
    return report(res, args.json)
