"""Pattern generation in closed loop (5.3.2): quadratic limit cycle, Van der Pol, Lissajous.

    .venv/bin/python examples/reservoir_pattern_generation.py --designs 5
    .venv/bin/python examples/reservoir_pattern_generation.py --smoke
    .venv/bin/python examples/reservoir_pattern_generation.py --tasks vanderpol --json

For each task and each of ``--designs`` seeded feedback-crease designs on the 9x9 sheet:
teacher forcing for ``--seconds`` (washout 15 s, fit on 51 s), closed loop for
``--seconds`` continued from training (MSE over its first 10 s, C.2's definition), and
a closed loop from total rest (``recovered``). Prints the best and the median design and
writes one phase-portrait PNG per task (best design) to ``--out``.
"""

from __future__ import annotations

import argparse
import json
import os
import sys

import numpy as np

import origami_mj  # noqa: F401
from origami_mj.atomic import atomic_write_json
from origami_mj.reservoir.experiments import public, run_modulation, run_pattern
from origami_mj.reservoir.figures import plot_pattern_run
from origami_mj.reservoir.sheet import baseline_pattern
from origami_mj.reservoir.tasks import PATTERN_TASKS


DISSERTATION_MSE = {"quadratic": 3.28e-7, "vanderpol": 2.03e-5, "lissajous": 5.5e-4}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tasks", nargs="+", default=list(PATTERN_TASKS), choices=PATTERN_TASKS)
    ap.add_argument("--designs", type=int, default=3, help="seeds 0 .. designs-1")
    ap.add_argument("--seconds", type=float, default=100.0)
    ap.add_argument("--material", default="appendix", choices=("appendix", "table"))
    ap.add_argument("--out", default="out/reservoir")
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--smoke", action="store_true", help="5x5 sheet, one design, 40 s")
    ap.add_argument("--modulation", action="store_true",
                    help="also run the output-modulation task of 5.3.3 (500 s training)")
    args = ap.parse_args(argv)
    n = 5 if args.smoke else 9
    seconds = 40.0 if args.smoke else args.seconds
    designs = 1 if args.smoke else args.designs
    pattern = baseline_pattern(n, n)
    os.makedirs(args.out, exist_ok=True)
    summary = {"sheet": f"{n}x{n}", "material": args.material, "tasks": {}}
    for task in args.tasks:
        runs = []
        for seed in range(designs):
            r = run_pattern(task, pattern, seed=seed, train_seconds=seconds,
                            washout=min(15.0, 0.15 * seconds), train=min(51.0, 0.6 * seconds),
                            closed_seconds=seconds, material=args.material)
            runs.append(r)
            if not args.json:
                status = f"{r['mse']:.3g}" if r["mse"] is not None else "diverged"
                print(f"{task:10s} seed {seed}: closed-loop MSE(10 s) {status}, recovered "
                      f"{r['recovered']}, wall {r['wall_seconds']:.1f} s", flush=True)
        ok = [r for r in runs if r["mse"] is not None]
        best = min(ok, key=lambda r: r["mse"]) if ok else None
        mses = [r["mse"] if r["mse"] is not None else np.inf for r in runs]
        entry = {"designs": [public(r) for r in runs],
                 "best_seed": best["seed"] if best else None,
                 "best_mse": best["mse"] if best else None,
                 "median_mse": float(np.median(mses)),
                 "diverged": sum(r["mse"] is None for r in runs),
                 "recovered": sum(bool(r["recovered"]) for r in runs),
                 "dissertation_best_mse": DISSERTATION_MSE[task]}
        summary["tasks"][task] = entry
        if best:
            plot_pattern_run(best, os.path.join(args.out, f"{task}.png"))
        if not args.json:
            print(f"{task:10s} best MSE {entry['best_mse']} (seed {entry['best_seed']}), median "
                  f"{entry['median_mse']:.3g}, recovered {entry['recovered']}/{designs}; "
                  f"dissertation best of 72: {DISSERTATION_MSE[task]:.3g}", flush=True)
    if args.modulation:
        mods = [run_modulation(pattern, seed=seed, train_seconds=5 * seconds,
                               closed_seconds=seconds) for seed in range(designs)]
        ok = [r["mse"] for r in mods if r["mse"] is not None]
        summary["tasks"]["modulation"] = {"designs": [public(r) for r in mods],
                                          "best_mse": min(ok) if ok else None,
                                          "median_mse": float(np.median([
                                              r["mse"] if r["mse"] is not None else np.inf
                                              for r in mods])),
                                          "dissertation_best_mse": 3.8e-4}
        if not args.json:
            for r in mods:
                status = f"{r['mse']:.3g}" if r["mse"] is not None else "diverged"
                print(f"modulation seed {r['seed']}: closed-loop MSE(10 s) {status}, "
                      f"wall {r['wall_seconds']:.1f} s; dissertation best: 3.8e-4", flush=True)
    atomic_write_json(os.path.join(args.out, "pattern_summary.json"), summary, indent=2)
    if args.json:
        json.dump(summary, sys.stdout, indent=2)
        print()
    return summary


if __name__ == "__main__":
    main()
