"""Report of one ``origami-mj optimize`` run: best-so-far plot against random search, the
best design's robustness (1000 s from rest, sensor + feedback failure).

    .venv/bin/python examples/optimize_report.py --run benchmarks/results/optimize_quadratic \\
        --random benchmarks/results/study_feedback/results.jsonl --json
    .venv/bin/python examples/optimize_report.py --run benchmarks/results/optimize_vanderpol \\
        --random benchmarks/results/study_feedback_vanderpol/results.jsonl --json

Robot tasks (crawler-speed, quadruped-speed) and robust runs:

    .venv/bin/python examples/optimize_report.py --run benchmarks/results/optimize_crawler \
        --random-run benchmarks/results/optimize_crawler_random --json

``--random-run``: an ``optimize --search random`` folder of the same task (random search at
the same budget); ``--random``: a design-study results file (examples/reservoir_design_study.py) whose
records, in file order, are the random-search curve (the 72-design feedback studies:
random feedback crease distributions on the base sheet, the same protocol and score).
Writes ``RUN/best_so_far.png`` and ``RUN/report.json``: the optimiser's best after each
of 12, 72, 100, 200, 300 evaluations, the random search's best over its records, their
ratio, the best design and the study's best random design (``BEST_SEEDS``) scored under
``--noise-seeds`` other training-noise seeds (the optimiser saw one noise draw: is the gain
the design's?), and the robustness of the best design (``--check-seconds`` from rest; 0
skips).
"""

from __future__ import annotations

import argparse
import json
import os

import numpy as np

from origami_mj.atomic import atomic_write_json
from origami_mj.optimize import load_evaluations
from origami_mj.optimize.plots import best_so_far, plot_progress
from origami_mj.optimize.runner import best_record
from origami_mj.optimize.tasks import ROBOT_TASKS
from origami_mj.json_safe import json_safe
from origami_mj.reservoir.studies import load_results


def main(argv=None) -> dict:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--run", required=True, help="the optimize --out folder")
    p.add_argument("--random", default=None, help="a design-study results.jsonl")
    p.add_argument("--random-run", default=None,
                   help="an optimize --search random folder (the same task)")
    p.add_argument("--check-seconds", type=float, default=1000.0,
                   help="closed loop from rest for the best design, s (0: no checks)")
    p.add_argument("--noise-seeds", type=int, default=4,
                   help="also score the best design and the best random design (BEST_SEEDS) "
                        "under this many other training-noise seeds (0: skip); robot "
                        "tasks: the best and the base design under other seeds")
    p.add_argument("--json", action="store_true")
    a = p.parse_args(argv)
    recs = load_evaluations(a.run)
    if not recs:
        raise SystemExit(f"{a.run}: no evaluations")
    with open(os.path.join(a.run, "config.json")) as f:
        config = json.load(f)
    task = config["task"]
    if task in ROBOT_TASKS:
        return _robot_report(a, recs, config)
    rand = list(load_results(a.random).values()) if a.random else None
    curve = best_so_far(recs)
    report = {"task": task, "optimizer": config["optimizer"], "evaluations": len(recs),
              "failed": sum(bool(r["failed"]) for r in recs),
              "rejected": sum(bool(r.get("rejected")) for r in recs),
              "objective": config.get("objective", "closed_loop_mse"),
              "best_after": {str(n): float(curve[n - 1]) for n in (12, 72, 100, 200, 300)
                             if n <= len(curve)}}
    best = best_record(recs)
    if best is None:
        raise SystemExit(f"{a.run}: no design passed")
    report.update(best_mse=best["mse"], best_key=best["key"], best_design=best["design"])
    if rand:
        rb = best_so_far(rand)
        report["random"] = {"file": a.random, "designs": len(rand),
                            "failed": sum(bool(r["failed"]) for r in rand),
                            "best_mse": float(np.nanmin(rb)),
                            "median_mse": float(np.median([r["mse"] for r in rand
                                                           if not r["failed"]]))}
        n = len(rand)
        report["random"]["optimizer_best_at_same_budget"] = float(curve[min(n, len(curve)) - 1])
        report["random_best_over_optimizer_best"] = float(np.nanmin(rb) / best["mse"])
    report["figure"] = plot_progress(
        recs, os.path.join(a.run, "best_so_far.png"), task, random_records=rand,
        random_label=f"random search ({len(rand)} designs of the feedback study)"
        if rand else None)
    if a.noise_seeds > 0:
        from origami_mj.optimize.encoding import study_design
        from origami_mj.optimize.objective import evaluate
        from origami_mj.reservoir.studies import BEST_SEEDS

        seeds = [config["seed"] + 1 + i for i in range(a.noise_seeds)]
        rs = BEST_SEEDS[task]
        rdesign = study_design(task, rs, smoke=config["smoke"])
        opt = [evaluate(best["design"], s)["mse"] for s in seeds]
        ran = [evaluate(rdesign, s)["mse"] for s in seeds]
        report["noise_seeds"] = {
            "seeds": seeds, "optimized": opt, "best_random_design": ran,
            "best_random_reservoir_seed": rs,
            "median_optimized": _median(opt), "median_best_random": _median(ran)}
    if a.check_seconds > 0:
        from origami_mj.optimize.checks import robustness

        report["robustness"] = robustness(best["design"], seed=config["seed"],
                                          seconds=a.check_seconds)
    report = json_safe(report)
    atomic_write_json(os.path.join(a.run, "report.json"), report, indent=1)
    if a.json:
        print(json.dumps({k: v for k, v in report.items() if k != "best_design"}, indent=1))
    return report


def _robot_report(a, recs, config) -> dict:
    """Best speed against evaluations, and against random search (``--random-run``) at
    the same budget."""
    curve = best_so_far(recs)
    best = best_record(recs, "speed")
    report = {"task": config["task"], "optimizer": config["optimizer"],
              "evaluations": len(recs), "failed": sum(bool(r["failed"]) for r in recs),
              "best_speed": best["speed"] if best else None,
              "best_key": best["key"] if best else None,
              "best_design": best["design"] if best else None,
              "best_record": {k: v for k, v in (best or {}).items()
                              if k not in ("design", "x", "feedback_weights")},
              "best_after": {str(n): float(curve[n - 1]) for n in (8, 16, 40, 60, 80, 100)
                             if n <= len(curve)}}
    rand = load_evaluations(a.random_run) if a.random_run else None
    if rand:
        n = min(len(rand), len(recs))
        rb = best_record(rand[:n], "speed")
        report["random"] = {"run": a.random_run, "designs": len(rand),
                            "failed": sum(bool(r["failed"]) for r in rand),
                            "same_budget": n,
                            "best_speed_at_same_budget": rb["speed"] if rb else None,
                            "optimizer_best_at_same_budget": float(curve[n - 1]),
                            "median_speed": _median([r["speed"] for r in rand
                                                     if not r["failed"]] or [None])}
    if best and a.noise_seeds > 0:
        # another seed: C.1's random crease stiffness and the training noise differ
        from origami_mj.optimize.tasks import task_api

        api = task_api(config["task"], config["smoke"])
        seeds = [config["seed"] + 1 + i for i in range(a.noise_seeds)]
        base = api.decode(api.x0)
        opt = [api.evaluate(best["design"], s) for s in seeds]
        ran = [api.evaluate(base, s) for s in seeds]
        report["other_seeds"] = {
            "seeds": seeds, "optimized_speed": [r["speed"] for r in opt],
            "optimized_failed": [r["error"] for r in opt],
            "base_design_speed": [r["speed"] for r in ran],
            "base_design_failed": [r["error"] for r in ran]}
    report["figure"] = plot_progress(
        recs, os.path.join(a.run, "best_so_far.png"), config["task"], random_records=rand,
        random_label=f"random search ({len(rand)} uniform designs)" if rand else None,
        label=config["optimizer"])
    report = json_safe(report)
    atomic_write_json(os.path.join(a.run, "report.json"), report, indent=1)
    if a.json:
        print(json.dumps({k: v for k, v in report.items() if k != "best_design"}, indent=1))
    return report


def _median(v):
    ok = [x for x in v if x is not None]
    return float(np.median(ok)) if len(ok) == len(v) else None  # a failure: no median


if __name__ == "__main__":
    main()
