"""``origami-mj optimize``: CMA-ES over the reservoir's or a robot's physical design.

    origami-mj optimize --task quadratic --budget 300 --workers 2 --out out/opt_quadratic --json
    origami-mj optimize --task vanderpol --budget 300 --backend ray --ray-address auto --out DIR
    origami-mj optimize --task quadratic --budget 300 --backend threads --workers 2 --out DIR
    origami-mj optimize --task vanderpol --robust --budget 300 --out DIR   # + from rest, failure
    origami-mj optimize --task crawler-speed --budget 80 --out DIR --json  # best_speed, m/s
    origami-mj optimize --task crawler-speed --search random --budget 80 --out DIR2  # baseline

Rerunning the same command with a larger ``--budget`` resumes the run in ``--out``
(:mod:`origami_mj.optimize.runner`). ``--plot`` also writes ``DIR/best_so_far.png``.
"""

from __future__ import annotations

import os

from origami_mj.json_safe import json_text

from .common import count, nonnegative, positive


def register(sub) -> None:
    """Add the ``optimize`` sub-command to ``sub`` (the main parser's subparsers)."""
    from origami_mj.optimize.backends import BACKENDS
    from origami_mj.optimize.runner import SEARCHES, TASKS

    p = sub.add_parser("optimize", help="CMA-ES over the reservoir or robot design "
                                        "(resumable)")
    p.add_argument("--task", required=True, choices=TASKS)
    p.add_argument("--budget", type=count(1), required=True,
                   help="total evaluations in --out (a larger one resumes the run)")
    p.add_argument("--workers", type=count(1), default=1, help="evaluations in parallel")
    p.add_argument("--backend", choices=BACKENDS, default="process",
                   help="process: local processes; threads: a generation's designs in one "
                        "process (or --processes), teacher forcing stepped together on "
                        "--workers rollout threads; ray: a local Ray instance or a cluster")
    p.add_argument("--processes", type=count(1), default=1,
                   help="--backend threads: processes sharing a generation (default 1)")
    p.add_argument("--ray-address", default=None,
                   help="join an existing Ray cluster ('auto' or HOST:PORT from `ray start "
                        "--head`; default: RAY_ADDRESS or a local instance)")
    p.add_argument("--seed", type=count(0), default=0,
                   help="seeds CMA-ES's sampler and the training noise")
    p.add_argument("--search", choices=SEARCHES, default="cma",
                   help="cma: CMA-ES; random: uniform random designs (the baseline)")
    p.add_argument("--popsize", type=count(2), default=None,
                   help="CMA-ES population (default 4 + 3 ln D)")
    p.add_argument("--smoke", action="store_true",
                   help="5x5 sheet, 30 s of training: seconds per evaluation (tests)")
    p.add_argument("--robust", action="store_true",
                   help="robust objective (pattern tasks): a design that fails the closed "
                        "loop from rest (and the failure test, if --failure-after > 0) gets "
                        "log10(MSE) + 3; a run cannot change objective on resume")
    p.add_argument("--rest-seconds", type=positive, default=None,
                   help="--robust: closed loop from rest, s (default 70)")
    p.add_argument("--failure-after", type=nonnegative, default=None,
                   help="--robust: the failure test's after phase, s (default 30; 0: no failure "
                        "test)")
    p.add_argument("--out", required=True, help="the run's folder")
    p.add_argument("--repair", action="store_true",
                   help="resume a damaged folder: keep this run's good records, set the "
                        "rest aside (*.rejected) and rebuild the optimiser state")
    p.add_argument("--plot", action="store_true", help="write DIR/best_so_far.png")
    p.add_argument("--no-progress", action="store_true")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_optimize)


def cmd_optimize(args) -> int:
    """``origami-mj optimize``: CMA-ES (or random) search of a design, resumable."""
    from origami_mj.optimize.runner import optimize

    robust = None
    if args.robust:
        robust = {k: v for k, v in (("rest_seconds", args.rest_seconds),
                                    ("failure_after", args.failure_after)) if v is not None}
    elif args.rest_seconds is not None or args.failure_after is not None:
        raise ValueError("--rest-seconds / --failure-after are invalid without --robust")
    try:
        out = optimize(args.task, args.budget, args.out, workers=args.workers,
                       backend=args.backend, seed=args.seed, smoke=args.smoke,
                       address=args.ray_address, popsize=args.popsize,
                       progress=not args.no_progress, robust=robust, search=args.search,
                       processes=args.processes, repair=args.repair)
    except ImportError as exc:  # Ray asked for but not installed
        raise RuntimeError(str(exc)) from None
    if args.plot:
        from origami_mj.optimize.plots import plot_progress
        from origami_mj.optimize.runner import load_evaluations

        out["figure"] = plot_progress(load_evaluations(args.out),
                                      os.path.join(args.out, "best_so_far.png"), args.task,
                                      label=out["optimizer"])
    if args.json:
        print(json_text(out, indent=1))
    else:
        print(f"{out['task']}: {out['evaluations']} evaluations ({out['failed']} failed, "
              f"{out['rejected']} rejected), "
              f"best {'speed' if 'best_speed' in out else 'MSE'} "
              f"{out.get('best_speed', out.get('best_mse'))} ({out['best_key']}), "
              f"{out['wall_seconds']:.1f} s; {args.out}")
    return 0
