"""Checks of the calibrated reduced quadruped against the arc-Miura lattice.

    .venv/bin/python benchmarks/quadruped_reduced_checks.py table [--markdown]  # ~30 s
    .venv/bin/python benchmarks/quadruped_reduced_checks.py env_steps           # ~1 min
    .venv/bin/python benchmarks/quadruped_reduced_checks.py closed_loop [--markdown]
    .venv/bin/python benchmarks/quadruped_reduced_checks.py switch              # ~1 min

``table``: the lattice (its recorded 20 s gaits, ``quadruped_reduced.py reference``, and
2 s of its trot timed in this run) and each reduced variant of :data:`TABLE_ROWS` (the
search's uncalibrated start, the calibrated model at several steps and integrators, and
frictionless): speed, heading, the feet's stroke and the wall time per 50 ms of
teacher-forced simulation.

``env_steps``: env steps/s of ``OrigamiQuadruped-v0`` on the lattice and on
``model="reduced"`` (both observations) under ``benchmarks/env_steps.py``'s seeded random
actions, alternating, beside its fixed reference model.

``closed_loop``: the reservoir loop of the lattice robot's experiment on the reduced model:
a ridge readout from the *estimated* crease angles (the env's observation) to the next
sample's signals, trained by teacher forcing on the gait growing from 5 % to full
amplitude over the first third of 20 s (as the lattice robot's ``growing_targets``), then
run closed for 20 s from there. The estimated creases are a linear function of the reduced
state and the commands, so this readout is a linear feedback law on 28 features, not
computation by a compliant body: it says the gaits survive closing the loop on this model.

``switch``: that closed loop switching gaits, trot -> walk -> bound, 20 s each, the readout
blended into the next over 1 s: each part's speed and which gait's teacher its outputs
match best (:func:`nearest_gait`).
Records: ``results/quadruped_reduced_{table,env_steps,closed_loop,switch}.jsonl``.
"""

from __future__ import annotations

import argparse
import functools
import json
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from quadruped_reduced import (CACHE, GAIT_NAMES, SEARCH, _append, _records,  # noqa: E402
                               params_of, reference_outcomes, simulate)


# -- accuracy against time ----------------------------------------------------------------
TABLE_ROWS = {
    "start": ("the search's start (uncalibrated), 2 ms implicitfast", {}, "start"),
    "calibrated": ("calibrated, 2 ms implicitfast (the default)", {}, None),
    "calibrated_1ms": ("calibrated, 1 ms implicitfast", {"timestep": 1e-3}, None),
    "calibrated_2.5ms": ("calibrated, 2.5 ms implicitfast", {"timestep": 2.5e-3}, None),
    "calibrated_5ms": ("calibrated, 5 ms implicitfast", {"timestep": 5e-3}, None),
    "calibrated_euler": ("calibrated, 2 ms Euler", {"integrator": "Euler"}, None),
    "calibrated_implicit": ("calibrated, 2 ms implicit", {"integrator": "implicit"}, None),
    "friction0": ("calibrated, friction 0 (control: no walking)", {"friction": 0.0}, None),
}


def _foot_stroke(run, params) -> dict:
    """RMS of the front and rear feet's x relative to the body's centre (mm) over the last
    two thirds (legs 1 and 3): the legs' stroke, beside the lattice's."""
    import mujoco

    from origami_mj.robots.quadruped.reduced_model import build

    m, d = build(params)
    n = len(run.qpos)
    shins = [m.body(f"shin{k}").id for k in (1, 3)]
    rel = []
    for j in range(n // 3, n):
        d.qpos[:] = run.qpos[j]
        mujoco.mj_kinematics(m, d)
        rel.append([d.xpos[b, 0] - d.xpos[1, 0] for b in shins])
    rel = np.array(rel)
    return {"front": 1e3 * float(rel[:, 0].std()), "rear": 1e3 * float(rel[:, 1].std())}


def _lattice_stroke(gait: str) -> dict:
    d = np.load(os.path.join(CACHE, f"reference_{gait}.npz"))
    rel = d["feet"][:, :, 0] - d["body"][:, None, 0]
    n = len(rel)
    return {"front": 1e3 * float(rel[n // 3:, 0].std()), "rear": 1e3 * float(rel[n // 3:, 2].std())}


def table(seconds: float = 20.0, lattice_seconds: float = 2.0) -> list[dict]:
    """Every row of :data:`TABLE_ROWS` on the three gaits, and the lattice's wall time
    for ``lattice_seconds`` of its trot in the same run."""
    from origami_mj.robots.quadruped import OrigamiQuadruped
    from origami_mj.robots.quadruped.reduced_model import REDUCED_PARAMS

    refs = reference_outcomes()
    r = OrigamiQuadruped()
    n = int(round(lattice_seconds / r.sample_period))
    t0 = time.perf_counter()
    r.run(n, targets=r.targets(np.arange(n) * r.sample_period))
    lat_ms = 1e3 * (time.perf_counter() - t0) / (lattice_seconds / 0.05)
    rows = [{"key": "lattice", "label": "lattice (reference), 0.125 ms Euler",
             "wall_ms_per_50ms": lat_ms,
             "gaits": {g: {"speed_mm_per_s": refs[g]["speed_mm_per_s"],
                           "heading_change_deg": refs[g]["heading_change_deg"],
                           "foot_stroke_mm": _lattice_stroke(g)} for g in GAIT_NAMES}}]
    _append("table", {**rows[0], "seconds": seconds})
    for key, (label, kw, which) in TABLE_ROWS.items():
        p = params_of(np.zeros(len(SEARCH))) if which == "start" else REDUCED_PARAMS
        row = {"key": key, "label": label, "gaits": {}}
        walls = []
        for g in GAIT_NAMES:
            sim = simulate(p, g, seconds, **kw)
            if sim["diverged"]:
                row["gaits"][g] = {"diverged": True}
                continue
            run = sim.pop("run")
            walls.append(sim["wall_s"])
            ref = refs[g]
            sim["speed_error"] = sim["speed_mm_per_s"] / ref["speed_mm_per_s"] - 1.0
            sim["heading_error_deg"] = sim["heading_change_deg"] - ref["heading_change_deg"]
            sim["within_bounds"] = bool(abs(sim["speed_error"]) <= 0.1
                                        and abs(sim["heading_error_deg"]) <= 3.0)
            sim["foot_stroke_mm"] = _foot_stroke(run, p)
            row["gaits"][g] = sim
        if walls:
            row["wall_ms_per_50ms"] = 1e3 * float(np.mean(walls)) / (seconds / 0.05)
            row["vs_lattice"] = lat_ms / row["wall_ms_per_50ms"]
        rows.append(row)
        _append("table", {**row, "seconds": seconds})
        print(json.dumps(row), flush=True)
    return rows


def table_markdown() -> str:
    """The latest ``table`` run's rows (and the reference's) as a markdown table."""
    refs = reference_outcomes()
    rows = {r["key"]: r for r in _records("table")}
    head = ("| model | wall ms per 50 ms (x faster than the lattice) | "
            + " | ".join(f"{g}: mm/s (vs ref), heading deg (vs ref)" for g in GAIT_NAMES)
            + " | all within 10 % and 3 deg |")
    lines = [head, "|" + "---|" * (3 + len(GAIT_NAMES))]
    lat = rows.get("calibrated", {})
    lat_ms = lat.get("wall_ms_per_50ms", float("nan")) * lat.get("vs_lattice", float("nan"))
    lines.append("| lattice (reference), 0.125 ms Euler | " + f"{lat_ms:.1f} (1x) | "
                 + " | ".join(f"{refs[g]['speed_mm_per_s']:+.2f}, {refs[g]['heading_change_deg']:+.1f}"
                              for g in GAIT_NAMES) + " | |")
    for key, (label, kw, _) in TABLE_ROWS.items():
        r = rows.get(key)
        if r is None:
            continue
        cells, ok = [], True
        for g in GAIT_NAMES:
            x = r["gaits"][g]
            if x.get("diverged"):
                cells.append("diverged")
                ok = False
                continue
            ok &= x["within_bounds"]
            cells.append(f"{x['speed_mm_per_s']:+.2f} ({100 * x['speed_error']:+.1f} %), "
                         f"{x['heading_change_deg']:+.1f} ({x['heading_error_deg']:+.1f})")
        lines.append(f"| {label} | {r.get('wall_ms_per_50ms', float('nan')):.2f} "
                     f"({r.get('vs_lattice', float('nan')):.0f}x) | " + " | ".join(cells)
                     + f" | {'yes' if ok else 'no'} |")
    return "\n".join(lines)


def env_rates(seconds: float = 5.0, rounds: int = 2) -> dict:
    """Env steps/s of ``OrigamiQuadruped-v0`` on the lattice and on the reduced model
    (both observations), alternating, beside env_steps.py's reference model."""
    from env_steps import env_steps_per_second, reference_steps_per_second

    variants = {"lattice": {}, "reduced": {"model": "reduced"},
                "reduced, state observation": {"model": "reduced", "observation": "state"}}
    out = {k: [] for k in variants}
    refs = [reference_steps_per_second(2.0)]
    for _ in range(rounds):
        for k, kw in variants.items():
            out[k].append(env_steps_per_second("origami_mj/OrigamiQuadruped-v0",
                                               seconds if k != "lattice" else 2 * seconds,
                                               kwargs=kw)["env_steps_per_s"])
        refs.append(reference_steps_per_second(2.0))
    ref = float(np.mean(refs))
    row = {"reference_steps_per_s": refs, "load_average": os.getloadavg()[0],
           "variants": {k: {"env_steps_per_s": v, "median": float(np.median(v)),
                            "ratio_to_reference": float(np.median(v)) / ref}
                        for k, v in out.items()}}
    row["speedup"] = row["variants"]["reduced"]["median"] / row["variants"]["lattice"]["median"]
    _append("env_steps", row)
    print(json.dumps(row, indent=1))
    return row


@functools.lru_cache(maxsize=1)
def _crease_map():
    """The reduced model's crease estimate (its file read once per process)."""
    from origami_mj.robots.quadruped.reduced_creases import CreaseMap

    return CreaseMap.load()


def _readout(gait: str, train_seconds: float, noise: float, ridge: float, seed: int):
    """(robot, W, the last feature row, train MSE): a readout trained on the gait's
    teacher-forced run of the reduced model from rest (the estimated creases + 1)."""
    from origami_mj.robots.quadruped.reduced_creases import reduced_features
    from origami_mj.robots.quadruped.reduced_robot import ReducedQuadruped

    cmap = _crease_map()
    r = ReducedQuadruped(gait)
    n = int(round(train_seconds / r.sample_period))
    t = np.arange(n) * r.sample_period
    z = r.targets(t) * np.clip(t / (train_seconds / 3.0), 0.05, 1.0)[:, None]
    run = r.run(n, z)
    X = np.hstack([cmap.predict(reduced_features(run.qpos, run.qvel, run.command)),
                   np.ones((n, 1))])
    w0 = int(round(1.0 / r.sample_period))  # washout
    # the state after sample j predicts the signal of sample j + 1
    Xtr, Ytr = X[w0:-1], z[w0 + 1:]
    rng = np.random.default_rng(seed)
    Xn = Xtr.copy()
    Xn[:, :-1] += noise * rng.standard_normal((len(Xtr), X.shape[1] - 1))
    W = np.linalg.solve(Xn.T @ Xn + ridge * np.eye(X.shape[1]), Xn.T @ Ytr)
    return r, W, X[-1], float(np.mean((Xtr @ W - Ytr) ** 2))


def _close(r, weights, x, nc: int):
    """The closed loop for ``nc`` samples from feature row ``x``; ``weights(j)`` is the
    readout at sample j. (com (nc, 3), heading (nc,), outputs (nc, 8))."""
    import mujoco

    from origami_mj.robots.quadruped.reduced_creases import reduced_features

    cmap = _crease_map()
    m, d = r.model, r.data
    com, head, out = np.empty((nc, 3)), np.empty(nc), np.empty((nc, 8))
    for j in range(nc):
        out[j] = x @ weights(j)
        u = r.command(out[j])
        d.ctrl[:] = r.setpoints @ u
        mujoco.mj_step(m, d, nstep=r.steps_per_sample)
        x = np.append(cmap.predict(reduced_features(d.qpos, d.qvel, u))[0], 1.0)
        com[j], head[j] = r.com(), r.heading()
    return com, head, out


def _dominant_hz(signal: np.ndarray, sample_period: float) -> float:
    spec = np.abs(np.fft.rfft(signal - signal.mean()))
    return float(np.fft.rfftfreq(len(signal), sample_period)[int(np.argmax(spec))])


def closed_loop(train_seconds: float = 20.0, closed_seconds: float = 20.0,
                noise: float = 1e-2, ridge: float = 1e-6, seed: int = 0) -> list[dict]:
    """Train a readout on each gait's teacher-forced run and close the loop."""
    from origami_mj.robots.quadruped.reduced_robot import gait_outcome

    rows = []
    for gait in GAIT_NAMES:
        r, W, x, train_mse = _readout(gait, train_seconds, noise, ridge, seed)
        nc = int(round(closed_seconds / r.sample_period))
        com, head, out = _close(r, lambda j: W, x, nc)
        o = gait_outcome(com, np.unwrap(head), r.sample_period)
        ref = r.targets(np.arange(nc) * r.sample_period)
        row = {"gait": gait, "train_seconds": train_seconds, "closed_seconds": closed_seconds,
               "noise": noise, "ridge": ridge, "seed": seed, "train_mse": train_mse,
               "speed_mm_per_s": 1e3 * o["speed"],
               "speed_body_lengths_per_s": o["speed"] / r.body_length,
               "heading_change_deg": o["heading_change_deg"],
               "output_rms": float(out[nc // 3:].std()), "teacher_rms": float(ref.std()),
               "output_frequency_hz": _dominant_hz(out[nc // 3:, 0], r.sample_period)}
        _append("closed_loop", row)
        rows.append(row)
        print(json.dumps(row), flush=True)
    return rows


def nearest_gait(r, out: np.ndarray) -> dict:
    """{gait: match} of closed-loop outputs (n, 8) against each gait's teacher signals: the
    largest normalised correlation over the time shifts of one gait period (the gaits
    differ in their legs' relative phases, not in frequency)."""
    n = len(out)
    period = int(round(1.0 / (r.frequency * r.sample_period)))
    a = out - out.mean(axis=0)
    match = {}
    for g in GAIT_NAMES:
        t = np.arange(n + period) * r.sample_period
        ref = r.targets(t, gait=g)
        best = -1.0
        for lag in range(period):
            b = ref[lag:lag + n] - ref[lag:lag + n].mean(axis=0)
            c = float(np.sum(a * b) / (np.linalg.norm(a) * np.linalg.norm(b) + 1e-300))
            best = max(best, c)
        match[g] = best
    return match


def switch(order=("trot", "walk", "bound"), train_seconds: float = 20.0,
           part_seconds: float = 20.0, blend_seconds: float = 1.0, noise: float = 1e-2,
           ridge: float = 1e-6, seed: int = 0) -> dict:
    """The closed loop switching gaits: one reduced robot, a readout trained for each gait
    (on its own teacher-forced run), the loop started on the first and the readout
    blended linearly into the next over ``blend_seconds`` at each part's start. Per part
    (its last two thirds): speed, heading, the output's frequency and its match with each
    gait's teacher (:func:`nearest_gait`)."""
    from origami_mj.robots.quadruped.reduced_robot import gait_outcome

    trained = {g: _readout(g, train_seconds, noise, ridge, seed) for g in order}
    r, _, x, _ = trained[order[0]]
    Ws = [trained[g][1] for g in order]
    per = int(round(part_seconds / r.sample_period))
    nb = max(1, int(round(blend_seconds / r.sample_period)))

    def weights(j):
        k, i = divmod(j, per)
        if k == 0 or i >= nb:
            return Ws[k]
        return Ws[k - 1] + (Ws[k] - Ws[k - 1]) * (i + 1) / nb

    com, head, out = _close(r, weights, x, per * len(order))
    parts = []
    for k, g in enumerate(order):
        sl = slice(k * per + per // 3, (k + 1) * per)
        o = gait_outcome(com[sl], np.unwrap(head[sl]), r.sample_period)
        match = nearest_gait(r, out[sl])
        parts.append({"gait": g, "speed_mm_per_s": 1e3 * o["speed"],
                      "speed_body_lengths_per_s": o["speed"] / r.body_length,
                      "heading_change_deg": o["heading_change_deg"],
                      "output_frequency_hz": _dominant_hz(out[sl, 0], r.sample_period),
                      "match": match, "nearest": max(match, key=match.get)})
    row = {"order": list(order), "train_seconds": train_seconds,
           "part_seconds": part_seconds, "blend_seconds": blend_seconds, "noise": noise,
           "ridge": ridge, "seed": seed, "parts": parts}
    _append("switch", row)
    print(json.dumps(row), flush=True)
    return row


def closed_loop_markdown() -> str:
    rows = {r["gait"]: r for r in _records("closed_loop")}
    lines = ["| gait | speed mm/s | body lengths/s | heading deg | output RMS (teacher) | "
             "output frequency Hz | train MSE |", "|---|---|---|---|---|---|---|"]
    for g in GAIT_NAMES:
        r = rows.get(g)
        if r:
            lines.append(f"| {g} | {r['speed_mm_per_s']:+.2f} | {r['speed_body_lengths_per_s']:.3f} | "
                         f"{r['heading_change_deg']:+.1f} | {r['output_rms']:.2f} ({r['teacher_rms']:.2f}) | "
                         f"{r['output_frequency_hz']:.2f} | {r['train_mse']:.1e} |")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("mode", choices=("table", "env_steps", "closed_loop", "switch"))
    ap.add_argument("--seconds", type=float, default=20.0)
    ap.add_argument("--markdown", action="store_true")
    a = ap.parse_args()
    if a.mode == "table":
        print(table_markdown()) if a.markdown else table(a.seconds)
    elif a.mode == "env_steps":
        env_rates()
    elif a.mode == "switch":
        switch()
    else:
        print(closed_loop_markdown()) if a.markdown else closed_loop()


if __name__ == "__main__":
    main()
