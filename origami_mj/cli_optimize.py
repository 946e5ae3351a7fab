"""``origami-mj optimize``: CMA-ES over the reservoir's physical design (issue 16).

    origami-mj optimize --task quadratic --budget 300 --workers 2 --out out/opt_quadratic --json
    origami-mj optimize --task vanderpol --budget 300 --backend ray --ray-address auto --out DIR

Rerunning the same command with a larger ``--budget`` resumes the run in ``--out``
(:mod:`origami_mj.optimize.runner`). ``--plot`` also writes ``DIR/best_so_far.png``.
"""

from __future__ import annotations

import json
import os

from origami_mj.cli_types import count


def register(sub) -> None:
    """Add the ``optimize`` sub-command to ``sub`` (the main parser's subparsers)."""
    from origami_mj.optimize.backends import BACKENDS
    from origami_mj.optimize.runner import TASKS

    p = sub.add_parser("optimize", help="CMA-ES over the reservoir design (resumable)")
    p.add_argument("--task", required=True, choices=TASKS)
    p.add_argument("--budget", type=count(1), required=True,
                   help="total evaluations in --out (a larger one resumes the run)")
    p.add_argument("--workers", type=count(1), default=1, help="evaluations in parallel")
    p.add_argument("--backend", choices=BACKENDS, default="process",
                   help="process: local processes; ray: a local Ray instance or a cluster")
    p.add_argument("--ray-address", default=None,
                   help="join an existing Ray cluster ('auto' or HOST:PORT from `ray start "
                        "--head`; default: RAY_ADDRESS or a local instance)")
    p.add_argument("--seed", type=count(0), default=0,
                   help="seeds CMA-ES's sampler and the training noise")
    p.add_argument("--popsize", type=count(2), default=None,
                   help="CMA-ES population (default 4 + 3 ln D)")
    p.add_argument("--smoke", action="store_true",
                   help="5x5 sheet, 30 s of training: seconds per evaluation (tests)")
    p.add_argument("--out", required=True, help="the run's folder")
    p.add_argument("--plot", action="store_true", help="write DIR/best_so_far.png")
    p.add_argument("--no-progress", action="store_true")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_optimize)


def cmd_optimize(args) -> int:
    from origami_mj.optimize.runner import optimize

    try:
        out = optimize(args.task, args.budget, args.out, workers=args.workers,
                       backend=args.backend, seed=args.seed, smoke=args.smoke,
                       address=args.ray_address, popsize=args.popsize,
                       progress=not args.no_progress)
    except ImportError as exc:  # Ray asked for but not installed
        raise RuntimeError(str(exc)) from None
    if args.plot:
        from origami_mj.optimize.plots import plot_progress
        from origami_mj.optimize.runner import load_evaluations

        out["figure"] = plot_progress(load_evaluations(args.out),
                                      os.path.join(args.out, "best_so_far.png"), args.task)
    if args.json:
        print(json.dumps(out, indent=1))
    else:
        print(f"{out['task']}: {out['evaluations']} evaluations ({out['failed']} failed), "
              f"best MSE {out['best_mse']} ({out['best_key']}), "
              f"{out['wall_seconds']:.1f} s; {args.out}")
    return 0
