"""The origami manipulator (issue 17): tracking error vs feedback creases, steadiness, speed.

    nice -n 10 .venv/bin/python benchmarks/manipulator.py study      # ~6 min, resumable
    nice -n 10 .venv/bin/python benchmarks/manipulator.py steady     # 600 s closed loop, ~1 min
    nice -n 10 .venv/bin/python benchmarks/manipulator.py accuracy   # timestep table, ~2 min
    nice -n 10 .venv/bin/python benchmarks/manipulator.py figure8    # noise sweep, ~2 min
    nice -n 10 .venv/bin/python benchmarks/manipulator.py material   # why 1 g, ~1 min
    nice -n 10 .venv/bin/python benchmarks/manipulator.py figure8_rest    # ~20 min, resumable
    nice -n 10 .venv/bin/python benchmarks/manipulator.py steady_figure8  # 3 x 1200 s, ~10 min
    nice -n 10 .venv/bin/python benchmarks/manipulator.py switch          # ~8 min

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
from origami_mj.robots.manipulator.robot import OrigamiManipulator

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
           "windows": _windows(rep["windows"])}
    atomic_write_json(os.path.join(OUT, "steady.json"), out, indent=1)
    return out


def _windows(windows) -> list:
    return [{k: w[k] for k in ("start", "stop", "relative_error", "single_shift_rms_error")}
            for w in windows]


def steady_figure8(seconds: float = 600.0, seeds=(0, 1, 2)) -> dict:
    """The figure-eight (its default :data:`SIGNAL_NOISE`) for ``seconds`` of closed loop
    after training and ``seconds`` from total rest, the relative error per 60 s window of
    each (the rest run's from its start), seeds 0-2 (steady_figure8.json)."""
    from origami_mj.robots.manipulator.robot import slice_run

    rows = []
    for s in seeds:
        r = OrigamiManipulator(seed=s)
        rep, _, _, rc = r.experiment("figure8", closed_seconds=seconds, rest_seconds=seconds,
                                     window_seconds=60.0)
        n = int(round(60.0 / r.sample_period))
        rest = [{"start": a * r.sample_period, "stop": (a + n) * r.sample_period,
                 **r.path_error(slice_run(rc, a, a + n))}
                for a in range(0, len(rc.time) - n + 1, n)]
        rows.append({"seed": s, **{k: rep[k] for k in (
            "relative_error", "rest_relative_error", "recovered", "recovery_seconds",
            "signal_noise", "wall_seconds", "real_time_factor")},
            "windows": _windows(rep["windows"]), "rest_windows": _windows(rest)})
    out = {"command": "nice -n 10 .venv/bin/python benchmarks/manipulator.py steady_figure8",
           "rows": rows}
    atomic_write_json(os.path.join(OUT, "steady_figure8.json"), out, indent=1)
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


def figure8(noises=(1e-4, 3e-4, 1e-3)) -> dict:
    """The figure-eight's closed loop (80 s) and from rest (180 s) per training noise
    (state noise only: no noise in the physics, as before ``signal_noise``)."""
    from origami_mj.robots.manipulator.robot import slice_run

    rows = []
    for nz in noises:
        r = OrigamiManipulator()
        rep, tr, cl, rc = r.experiment("figure8", closed_seconds=80.0, rest_seconds=180.0,
                                       noise=nz, signal_noise=0.0)
        n4 = int(round(4.0 / r.sample_period))
        w4 = [r.path_error(slice_run(cl, a, a + n4), window=None)["relative_error"]
              for a in range(0, len(cl.time) - n4 + 1, n4)]
        rows.append({"noise": nz, "relative_error": rep["relative_error"],
                     "first_4s": w4[0], "last_4s": w4[-1], "worst_4s": max(w4),
                     "rest_relative_error": rep["rest_relative_error"],
                     "recovered": rep["recovered"]})
    out = {"command": "nice -n 10 .venv/bin/python benchmarks/manipulator.py figure8",
           "rows": rows}
    atomic_write_json(os.path.join(OUT, "figure8.json"), out, indent=1)
    return out


FIGURE8_REST = [(sn, 0.5, 0.0, 100.0) for sn in (0.0, 0.002, 0.003, 0.005, 0.01, 0.02, 0.03)]
FIGURE8_REST += [(0.01, 2.0, 0.0, 100.0), (0.003, 0.5, 0.0, 300.0), (0.005, 0.5, 0.0, 300.0)]
"""(signal_noise, its low-pass time constant s, ridge, teacher forcing s) per seed 0-2;
FIGURE8_RIDGE on seed 0: ridge regression instead of the pseudo-inverse, no noise in the
physics; FIGURE8_SEEDS: the default (0.003) on seeds 3-5."""
FIGURE8_RIDGE = [((0.0, 0.5, lam, 100.0), 0) for lam in (1e-6, 1e-4, 1e-3, 1e-2)]
FIGURE8_SEEDS = [((0.003, 0.5, 0.0, 100.0), s) for s in (3, 4, 5)]


def figure8_rest(seeds=(0, 1, 2)) -> None:
    """The figure-eight from total rest per noise in the physics during teacher forcing
    (``signal_noise``: the group signals plus low-passed noise, the readout fitted to the
    clean signals), seeds 0-2, and per ridge (seed 0): 60 s of closed loop after
    training, 180 s from rest; one line per run in figure8_rest.jsonl as it finishes (a
    rerun skips done lines)."""
    from tqdm import tqdm

    path = os.path.join(OUT, "figure8_rest.jsonl")
    done = set()
    if os.path.exists(path):
        with open(path) as f:
            done = {(r["signal_noise"], r["signal_noise_seconds"], r.get("ridge", 0.0),
                     r.get("train_seconds", 100.0), r["seed"]) for r in map(json.loads, f)}
    todo = [(*c, s) for c in FIGURE8_REST for s in seeds]
    todo = [c for c in todo + [(*c, s) for c, s in FIGURE8_RIDGE + FIGURE8_SEEDS]
            if c not in done]
    for sn, tau, lam, train, s in tqdm(todo, desc="figure-eight from rest"):
        rep = OrigamiManipulator(seed=s).experiment(
            "figure8", train_seconds=train, closed_seconds=60.0, rest_seconds=180.0,
            signal_noise=sn, signal_noise_seconds=tau, ridge=lam)[0]
        row = {"signal_noise": sn, "signal_noise_seconds": tau, "ridge": lam,
               "train_seconds": train, "seed": s, **{k: rep[k] for k in KEYS}}
        append_line(path, json.dumps(row))


def shared_readout(offset=(0.0, 0.0, 0.0), seed: int = 0, seconds: float = 60.0) -> dict:
    """One linear readout for both paths with the context u (0: circle, 1: figure-eight)
    as an input column, [1, phi, u]; ``offset`` (units of z): u * offset also added to
    the groups' signals in the physics (:attr:`OrigamiManipulator.context`, so each path is
    designed and trained at its own operating point). The closed loop from rest at each
    u, and circle -> figure-eight by switching u after ``seconds`` (relative error per
    10 s window after the switch)."""
    from origami_mj.reservoir.readout import LinearReadout
    from origami_mj.robots.manipulator.robot import SIGNAL_NOISE, TRAIN_NOISE, slice_run

    r = OrigamiManipulator(seed=seed)
    offset = np.asarray(offset, dtype=float)
    designs, S, Z = {}, [], []
    for traj, u in (("circle", 0.0), ("figure8", 1.0)):
        r.context = u * offset
        designs[traj] = r.design(traj)
        tr = r.train(r.teacher_signals, noise=0.0, signal_noise=SIGNAL_NOISE[traj])
        nw = tr.extra["washout_samples"]
        S.append(np.column_stack([tr.states[nw:], np.full(len(tr.time) - nw, u)]))
        Z.append(tr.extra["clean_targets"][nw:])
    full = LinearReadout(noise=TRAIN_NOISE["figure8"], rng=seed).fit(np.vstack(S),
                                                                     np.vstack(Z)).weights
    n10 = int(round(10.0 / r.sample_period))

    def loop(u, secs):
        r.context = u * offset
        r.readout = LinearReadout()
        r.readout.weights = np.vstack([full[0] + u * full[-1], full[1:-1]])
        return r.closed_loop(secs)

    def windows(run, traj):
        r.teacher = designs[traj]
        return [r.path_error(slice_run(run, a, a + n10), window=None)["relative_error"]
                for a in range(0, len(run.time) - n10 + 1, n10)]

    out = {"offset": offset.tolist(), "seed": seed}
    for traj, u in (("circle", 0.0), ("figure8", 1.0)):
        r.reset()
        out[f"rest_{traj}_windows"] = windows(loop(u, 3 * seconds), traj)
    r.reset()
    first = loop(0.0, seconds)
    out["first_windows"] = windows(first, "circle")
    out["second_windows"] = windows(loop(1.0, seconds), "figure8")
    return out


def switch(seeds=(0, 1, 2)) -> dict:
    """Circle -> figure-eight by an input, no teacher cue: the input selecting the
    readout (:meth:`OrigamiManipulator.switch_experiment`, 60 s on the circle, 180 s
    after the switch, the figure-eight's error from 60 s after it), seeds 0-2;
    and one shared readout with the context as an input (:func:`shared_readout`), with
    and without the context as an offset on the groups (switch.json)."""
    rows = []
    for s in seeds:
        rep = OrigamiManipulator(seed=s).switch_experiment(
            "circle", "figure8", part_seconds=60.0, after_seconds=180.0,
            switch_settle_seconds=60.0)[0]
        rows.append({"input": "readout", "seed": s, **{k: rep[k] for k in (
            "first_relative_error", "second_relative_error", "second_windows",
            "part_seconds", "after_seconds", "switch_settle_seconds", "wall_seconds")}})
    shared = [shared_readout(o) for o in ((0.0, 0.0, 0.0), (0.5, 0.5, 0.5))]
    out = {"command": "nice -n 10 .venv/bin/python benchmarks/manipulator.py switch",
           "readout_switch": rows, "shared_readout": shared}
    atomic_write_json(os.path.join(OUT, "switch.json"), out, indent=1)
    return out


def material() -> dict:
    """Why 1 g vertices: the tip's response (singular values, m per unit signal) held
    still and at the path frequency, and the bars' largest strain under full signals
    (unit sines, 10 s), for the appendix's 10 g, 1 g, and 10 g with 10x stiffer hinges."""
    import math

    rows = []
    for label, kw in (("10 g", {"node_mass": 0.01}), ("1 g (default)", {}),
                      ("10 g, hinges 10x", {"node_mass": 0.01, "stiffness_scale": 10.0})):
        r = OrigamiManipulator(**kw)
        ident = r.identify(harmonics=(1,))
        row = {"material": label,
               "static_sv": np.linalg.svd(ident[0], compute_uv=False).tolist(),
               "at_f_sv": np.linalg.svd(ident[1], compute_uv=False).tolist()}
        r.reset()
        n = 1000
        t = np.arange(n) * r.sample_period
        z = np.column_stack([np.sin(2 * math.pi * t + c) for c in range(r.n_channels)])
        try:
            r.run(n, targets=z)
            x = r.sim.node_positions()
            row["max_strain_after_10s"] = float(np.abs(r.sim.pattern.bar_lengths(x)
                                                       / r.sim.pattern.bar_lengths() - 1).max())
        except Exception as exc:  # noqa: BLE001 (a diverging material is the result)
            row["diverged"] = str(exc)[:160]
        rows.append(row)
    out = {"command": "nice -n 10 .venv/bin/python benchmarks/manipulator.py material",
           "rows": rows}
    atomic_write_json(os.path.join(OUT, "material.json"), out, indent=1)
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("what", choices=["study", "steady", "accuracy", "figure8", "material",
                                     "figure8_rest", "steady_figure8", "switch"])
    a = ap.parse_args(argv)
    os.makedirs(OUT, exist_ok=True)
    if a.what == "study":
        study()
    elif a.what == "figure8_rest":
        figure8_rest()
    else:
        run = {"steady": steady, "accuracy": accuracy, "figure8": figure8,
               "material": material, "steady_figure8": steady_figure8,
               "switch": switch}[a.what]
        print(json.dumps(run(), indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
