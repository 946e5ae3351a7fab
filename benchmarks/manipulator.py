"""The origami manipulator (issue 17): tracking error vs feedback creases, steadiness, speed.

    nice -n 10 .venv/bin/python benchmarks/manipulator.py study      # ~6 min, resumable
    nice -n 10 .venv/bin/python benchmarks/manipulator.py steady     # 600 s closed loop, ~1 min
    nice -n 10 .venv/bin/python benchmarks/manipulator.py accuracy   # timestep table, ~2 min

``study``: the circle experiment of ``origami-mj robot manipulator`` (design, 100 s of
teacher forcing with 15 s washout, 60 s of closed loop, 180 s of closed loop from total
rest) for each feedback grouping (number and placement of the groups) and share of
feedback creases (spread evenly or random), seeds 0-2 (C.1's random crease stiffness,
and the random subsets); one line per run in
benchmarks/results/manipulator/study.jsonl as it finishes (a rerun skips done lines).
``steady``: the default design's closed loop for 600 s, the relative error per 60 s
window (steady.json). ``accuracy``: teacher forcing with the designed circle signals for
20 s at each timestep, the tip's largest distance from the 0.25 ms run, the closed
loop's relative error and the wall time per simulated second (best of three), all in
this one process
(accuracy.json). Units: m, s.
"""

from __future__ import annotations

import argparse
import json
import os
import time

import numpy as np

from origami_mj.atomic import append_line, atomic_write_json
from origami_mj.robots.manipulator import OrigamiManipulator

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "results", "manipulator")

STUDY = [  # (grouping, feedback_fraction, feedback_selection)
    ("left-center-right", 0.5, "spread"), ("left-center-right", 1.0, "spread"),
    ("left-center-right", 0.3, "spread"), ("left-center-right", 0.5, "random"),
    ("left-right-tip", 0.5, "spread"), ("thirds", 0.5, "spread"),
    ("left-right", 0.5, "spread"), ("base-tip", 0.5, "spread"),
]
KEYS = ("relative_error", "tip_rms_error", "path_size", "rest_relative_error", "recovered",
        "recovery_seconds",
        "out_of_plane_rms", "design_relative_error", "train_relative_error", "mse",
        "feedback_creases", "wall_seconds", "real_time_factor")


def study(seeds=(0, 1, 2)) -> None:
    from tqdm import tqdm

    path = os.path.join(OUT, "study.jsonl")
    done = set()
    if os.path.exists(path):
        with open(path) as f:
            done = {(r["grouping"], r["feedback_fraction"], r["feedback_selection"],
                     r["seed"]) for r in map(json.loads, f)}
    todo = [(g, ff, sel, s) for g, ff, sel in STUDY for s in seeds
            if (g, ff, sel, s) not in done]
    for g, ff, sel, s in tqdm(todo, desc="manipulator study"):
        row = {"grouping": g, "feedback_fraction": ff, "feedback_selection": sel, "seed": s}
        try:
            rep = OrigamiManipulator(grouping=g, feedback_fraction=ff, feedback_selection=sel,
                                     seed=s).experiment("circle", closed_seconds=60.0,
                                                        rest_seconds=180.0)[0]
            row.update({k: rep[k] for k in KEYS})
        except ValueError as exc:  # a grouping whose workspace misses the circle
            row["error"] = str(exc)
        append_line(path, json.dumps(row))


def steady(seconds: float = 600.0) -> dict:
    r = OrigamiManipulator()
    rep = r.experiment("circle", closed_seconds=seconds, from_rest=False,
                       window_seconds=60.0)[0]
    out = {"command": "nice -n 10 .venv/bin/python benchmarks/manipulator.py steady",
           **{k: rep[k] for k in ("relative_error", "tip_rms_error", "path_size",
                                  "wall_seconds", "real_time_factor")},
           "windows": [{k: w[k] for k in ("start", "stop", "relative_error",
                                           "single_shift_rms_error")}
                       for w in rep["windows"]]}
    atomic_write_json(os.path.join(OUT, "steady.json"), out, indent=1)
    return out


def accuracy(steps=(0.005, 0.0025, 0.002, 0.001, 0.0005), ref_step=0.00025) -> dict:
    base = OrigamiManipulator()
    design = base.design("circle")
    n = 2000  # 20 s of 10 ms samples
    t = np.arange(n) * base.sample_period
    z = base.teacher_signals(t)

    def forced(dt):
        r = OrigamiManipulator(timestep=dt)
        r.teacher = design
        return r, r.run(n, targets=z)

    robots = {dt: forced(dt) for dt in (ref_step, *steps)}
    # wall time: best of three rounds, the configurations interleaved in each round (the
    # machine is shared: a load change then hits every configuration alike)
    cost = {dt: float("inf") for dt in robots}
    for _ in range(3):
        for dt, (r, _) in robots.items():
            r.reset()
            t0 = time.perf_counter()
            r.run(n, targets=z)
            cost[dt] = min(cost[dt], (time.perf_counter() - t0) / (n * r.sample_period))
    ref = robots[ref_step][1]
    ref_cost = cost[ref_step]
    rows = []
    for dt in steps:
        r, rec = robots[dt]
        dev = float(np.linalg.norm(rec.extra["tip"] - ref.extra["tip"], axis=1).max())
        r.reset()
        rep = r.experiment("circle", closed_seconds=30.0, from_rest=False)[0]
        rows.append({"timestep": dt, "tip_max_deviation": dev,
                     "tip_max_deviation_over_size": dev / design["size"],
                     "wall_per_sim_second": cost[dt], "cost_vs_reference": cost[dt] / ref_cost,
                     "closed_loop_relative_error": rep["relative_error"]})
    out = {"command": "nice -n 10 .venv/bin/python benchmarks/manipulator.py accuracy",
           "reference_timestep": ref_step, "reference_wall_per_sim_second": ref_cost,
           "rows": rows}
    atomic_write_json(os.path.join(OUT, "accuracy.json"), out, indent=1)
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("what", choices=["study", "steady", "accuracy"])
    a = ap.parse_args(argv)
    os.makedirs(OUT, exist_ok=True)
    if a.what == "study":
        study()
    else:
        print(json.dumps(steady() if a.what == "steady" else accuracy(), indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
