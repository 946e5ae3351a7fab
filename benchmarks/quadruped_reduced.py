"""The reduced quadruped (rigid body, four two-joint legs) against the arc-Miura lattice.

    .venv/bin/python benchmarks/quadruped_reduced.py reference [--seconds 20]   # the lattice, ~2 min
    .venv/bin/python benchmarks/quadruped_reduced.py calibrate [--evals 300] [--seed 0]
    .venv/bin/python benchmarks/quadruped_reduced.py creases       # fit the crease-angle map
    .venv/bin/python benchmarks/quadruped_reduced.py table         # accuracy against time
    .venv/bin/python benchmarks/quadruped_reduced.py MODE --markdown  # a table from the records

``reference``: the lattice (``OrigamiQuadruped``, walking design, friction 0.4, its 0.125 ms
step) teacher-forced from rest for each gait; its samples (centre of mass, heading, the 253
crease angles, the feet) go to ``results/quadruped_reduced/reference_<gait>.npz`` (not kept
in git: ~2 MB each) and its outcome to ``results/quadruped_reduced_reference.jsonl``.
Speed: along +x over the last two thirds; heading change over the whole run.

``calibrate``: CMA-ES (the ``cma`` package, seeded) over the reduced model's stiffnesses,
damping and set-point gains; the loss is the sum over the three gaits of
((v - v_ref) / (0.1 v_ref))^2 + ((h - h_ref) / 3 deg)^2, so that 1 per gait is the issue's
bound. Each evaluation is appended to ``results/quadruped_reduced_calibrate.jsonl`` as it
finishes; a re-run replays the same seeded search and takes the recorded losses instead of
simulating again (resumable).

``creases``: a ridge-regularised linear map from the reduced model's state to the lattice's
crease angles, fitted on the teacher-forced trot and walk and tested on the bound (and on
the last third of each), written to ``origami_mj/robots/quadruped/reduced_creases.npz``.

``table``: the reference and each reduced variant (the uncalibrated start, the calibrated
model at several steps and integrators): speed, heading, the crease map's error and the
wall time per 50 ms of simulation, in one run.
"""

from __future__ import annotations

import argparse
import functools
import hashlib
import json
import math
import os
import time

import numpy as np

from origami_mj.atomic import append_line

HERE = os.path.dirname(os.path.abspath(__file__))
RESULTS = os.path.join(HERE, "results")
CACHE = os.path.join(RESULTS, "quadruped_reduced")
GAIT_NAMES = ("trot", "walk", "bound")


def _records(name: str) -> list[dict]:
    path = os.path.join(RESULTS, f"quadruped_reduced_{name}.jsonl")
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return [json.loads(line) for line in f if line.strip()]


def _append(name: str, row: dict) -> None:
    append_line(os.path.join(RESULTS, f"quadruped_reduced_{name}.jsonl"), json.dumps(row))


# -- the lattice's teacher-forced gaits ---------------------------------------------------
def reference(seconds: float = 20.0, gaits=GAIT_NAMES) -> list[dict]:
    """Teacher-force the lattice for each gait; keep its samples and outcome."""
    from origami_mj.robots.quadruped import OrigamiQuadruped
    from origami_mj.robots.quadruped.reduced_robot import gait_outcome

    os.makedirs(CACHE, exist_ok=True)
    rows = []
    for gait in gaits:
        r = OrigamiQuadruped(gait=gait if gait in GAIT_NAMES else "trot")
        n = int(round(seconds / r.sample_period))
        z = (r.targets(np.arange(n) * r.sample_period) if gait in GAIT_NAMES
             else random_commands(r, n, seed=0))
        feet = [np.asarray(r.pattern.node_sets[f"feet_leg{k}"]) for k in range(1, 5)]
        body = np.asarray(r.pattern.node_sets["body"])
        track = {"feet": [], "body": []}

        def record(t, robot):  # before each sample: the previous sample's end
            x = robot.sim.node_positions()
            track["feet"].append(np.stack([x[f].mean(0) for f in feet]))
            track["body"].append(x[body].mean(0))

        t0 = time.perf_counter()
        run, headings, body_h = r._tracked_run(n, targets=z, force=record)
        wall = time.perf_counter() - t0
        np.savez_compressed(os.path.join(CACHE, f"reference_{gait}.npz"), time=run.time,
                            com=run.com, heading=headings, body_height=body_h,
                            states=run.states.astype(np.float32), targets=z,
                            rest=r.rest_angles[r.sensors], feet=np.array(track["feet"]),
                            body=np.array(track["body"]))
        out = gait_outcome(run.com, headings, r.sample_period)
        row = {"gait": gait, "seconds": seconds, "timestep": r.scene.timestep,
               "speed_mm_per_s": 1e3 * out["speed"],
               "heading_change_deg": out["heading_change_deg"],
               "heading_end_deg": out["heading_end_deg"], "wall_s": wall,
               "wall_ms_per_50ms": 1e3 * wall / (seconds / 0.05)}
        _append("reference", row)
        rows.append(row)
        print(json.dumps(row), flush=True)
    return rows


def random_commands(robot, n: int, seed: int = 0, frame_skip: int = 5) -> np.ndarray:
    """(n, 8) signals z of the env's random actions: uniform in [-2, 2] per 50 ms env step
    (seeded), through the env's fold-rate limit (twice the gait's peak rate, per 10 ms)."""
    from origami_mj.envs._actuation import FoldRateLimit, gait_fold_rate, to_ctrl

    W = np.asarray(robot.feedback_weights, dtype=float)
    limit = FoldRateLimit(2.0 * gait_fold_rate(robot.targets, W, 1.0 / robot.frequency))
    a = np.random.default_rng(seed).uniform(-2.0, 2.0, (-(-n // frame_skip), len(W)))
    u, out = np.zeros(len(W)), []
    for j in range(n):
        u = limit.step(u, a[j // frame_skip], W, robot.sample_period)
        out.append(u)
    return to_ctrl(np.array(out))


def reference_outcomes() -> dict:
    """{gait: the latest reference row that has the last period's mean heading}."""
    return {r["gait"]: r for r in _records("reference") if "heading_end_deg" in r}


def reoutcome() -> None:
    """Reference rows recomputed from the cached runs with the current measures."""
    from origami_mj.robots.quadruped.reduced_robot import gait_outcome

    for g in GAIT_NAMES + ("random",):
        d = np.load(os.path.join(CACHE, f"reference_{g}.npz"))
        out = gait_outcome(d["com"], d["heading"], 0.01)
        old = [r for r in _records("reference") if r["gait"] == g][-1]
        row = {**old, "speed_mm_per_s": 1e3 * out["speed"],
               "heading_change_deg": out["heading_change_deg"],
               "heading_end_deg": out["heading_end_deg"],
               "note": "recomputed from the cached run: heading = the last period's mean"}
        _append("reference", row)
        print(json.dumps(row))


# -- calibration ---------------------------------------------------------------------------
#: (name, start, scale): a parameter is start + scale * x (log10 of it where the name says
#: so), x the search's coordinate. The legs' joints are set by their stiffness kp, one
#: natural frequency omega (rad/s) and one damping ratio zeta: armature (added inertia, no
#: weight) brings each joint's sqrt(kp / I) down to omega, and kv = 2 zeta sqrt(kp I). The
#: first search (version 1, its rows untagged "v2") had free kv and no armature: its legs
#: rang at 190-330 rad/s with zeta ~0.07 and its outcomes were chaotic (a 1e-3 change of kp
#: moved the bound's speed 22 %, 1 ms against 2 ms the trot's 17 %), so it fitted noise.
SEARCH = (
    ("log10.hip_kp", math.log10(4e-3), 0.5),
    ("log10.knee_kp", math.log10(15.0), 0.5),
    ("log10.omega", math.log10(40.0), 0.3),
    ("zeta", 0.7, 0.3),
    ("swing_gain.0.0", -0.03, 0.1),
    ("swing_gain.0.1", -0.19, 0.1),
    ("swing_gain.1.0", 0.18, 0.1),
    ("swing_gain.1.1", 0.025, 0.1),
    ("lift_gain.0.0", 5.8e-4, 5e-4),
    ("lift_gain.0.1", 2.7e-4, 5e-4),
    ("lift_gain.1.0", -7.2e-4, 5e-4),
    ("lift_gain.1.1", -5.7e-4, 5e-4),
)
SEARCH_VERSION = "v3"  # v2: the same search against the last sample's heading
OMEGA_MAX = 100.0  # rad/s: omega h <= 0.2 at the 2 ms step
ZETA_RANGE = (0.2, 2.0)


@functools.lru_cache(maxsize=1)
def _joint_inertias() -> tuple:
    """(hip inertia, knee mass) of the model without armature at rest, kg m^2 and kg."""
    import mujoco

    from origami_mj.robots.quadruped.reduced_model import build

    m, d = build()
    M = np.zeros((m.nv, m.nv))
    mujoco.mj_fullM(m, d, M)
    return float(M[6, 6]), float(M[7, 7])


def params_of(x):
    """The reduced model's parameters at search coordinates ``x``."""
    from origami_mj.robots.quadruped.reduced_model import ReducedParams

    v = {}
    for (name, start, scale), xi in zip(SEARCH, x):
        val = start + scale * float(xi)
        if name.startswith("log10."):
            name, val = name[6:], 10.0 ** val
        v[name] = val
    omega = min(v.pop("omega"), OMEGA_MAX)
    zeta = float(np.clip(v.pop("zeta"), *ZETA_RANGE))
    ih, mk = _joint_inertias()
    for joint, inertia in (("hip", ih), ("knee", mk)):
        kp = v[f"{joint}_kp"]
        total = max(inertia, kp / omega ** 2)
        v[f"{joint}_armature"] = total - inertia
        v[f"{joint}_kv"] = 2.0 * zeta * math.sqrt(kp * total)
    return ReducedParams().with_vector(list(v), list(v.values()))


def simulate(params, gait: str, seconds: float = 20.0, **kw) -> dict:
    """Teacher-forced run of the reduced model: outcome, wall time, whether it stood."""
    from origami_mj.robots.quadruped.reduced_robot import ReducedQuadruped, gait_outcome

    r = ReducedQuadruped(gait, params=params, **kw)
    n = int(round(seconds / r.sample_period))
    z = r.targets(np.arange(n) * r.sample_period)
    t0 = time.perf_counter()
    try:
        run = r.run(n, z)
    except FloatingPointError:
        return {"gait": gait, "diverged": True}
    wall = time.perf_counter() - t0
    out = gait_outcome(run.com, run.heading, r.sample_period)
    return {"gait": gait, "speed_mm_per_s": 1e3 * out["speed"],
            "heading_change_deg": out["heading_change_deg"],
            "heading_end_deg": out["heading_end_deg"], "wall_s": wall,
            "min_com_z_mm": 1e3 * float(run.com[:, 2].min()),
            "warnings": int(sum(w.number for w in r.data.warning)), "diverged": False,
            "run": run}


def gait_loss(sim: dict, ref: dict) -> float:
    """The issue's bounds as a loss: 1 where speed is 10 % off or heading 3 deg off."""
    if sim["diverged"] or sim["warnings"] or sim["min_com_z_mm"] < 15.0:
        return 1e4
    ev = (sim["speed_mm_per_s"] - ref["speed_mm_per_s"]) / (0.1 * ref["speed_mm_per_s"])
    eh = (sim["heading_change_deg"] - ref["heading_change_deg"]) / 3.0
    return ev * ev + eh * eh


def _key(x) -> str:
    return hashlib.sha1(np.asarray(x, dtype=float).round(12).tobytes()).hexdigest()[:16]


def evaluate(x, refs, seconds: float, cache: dict, tag: str) -> float:
    key = _key(x)
    if key in cache:
        return cache[key]["loss"]
    p = params_of(x)
    per_gait = {}
    loss = 0.0
    for gait in GAIT_NAMES:
        s = simulate(p, gait, seconds)
        s.pop("run", None)
        per_gait[gait] = s
        loss += gait_loss(s, refs[gait]) if not s["diverged"] else 1e4
    row = {"tag": tag, "key": key, "x": list(map(float, x)), "loss": loss,
           "search": {n: v for n, v in zip([s[0] for s in SEARCH], _values(x))},
           "params": _physical(p),
           "gaits": per_gait}
    _append("calibrate", row)
    cache[key] = row
    return loss


def _physical(p) -> dict:
    """The parameters as JSON (the gain tables as lists)."""
    import dataclasses

    return {k: v for k, v in dataclasses.asdict(p).items() if k != "extras"}


def _values(x):
    return [(start + scale * float(xi)) for (name, start, scale), xi in zip(SEARCH, x)]


def calibrate(evals: int = 300, seed: int = 0, seconds: float = 20.0, sigma: float = 1.0,
              start: str = "zero"):
    """CMA-ES from the search's start (``start='zero'``), from the best evaluation of the
    searches from it (``'best'``) or from a recorded evaluation's ``key`` (a refinement,
    with a smaller ``sigma``)."""
    import cma

    refs = reference_outcomes()
    missing = [g for g in GAIT_NAMES if g not in refs]
    if missing:
        raise SystemExit(f"no reference rows for {missing}: run `reference` first")
    x0 = np.zeros(len(SEARCH))
    tag = f"{SEARCH_VERSION} cma seed {seed} sigma {sigma} {seconds:g}s"
    if start != "zero":
        # the first search's best, or a recorded evaluation named by its key
        done = [r for r in _records("calibrate")
                if r["loss"] < 1e4 and r["tag"].startswith(SEARCH_VERSION)]
        first = [r for r in done if " from " not in r["tag"]]
        best = (min(first, key=lambda r: r["loss"]) if start == "best"
                else next(r for r in done if r["key"] == start))
        x0 = np.array(best["x"])
        tag += f" from {best['key']}"
    cache = {r["key"]: r for r in _records("calibrate") if r.get("tag") == tag}
    es = cma.CMAEvolutionStrategy(x0, sigma,
                                  {"seed": seed + 1, "maxfevals": evals, "verbose": -9})
    while not es.stop():
        xs = es.ask()
        es.tell(xs, [evaluate(x, refs, seconds, cache, tag) for x in xs])
        best = min(cache.values(), key=lambda r: r["loss"])
        print(f"evals {es.countevals}: best loss {best['loss']:.3f} "
              + " | ".join(f"{g} {best['gaits'][g].get('speed_mm_per_s', float('nan')):+.2f} mm/s "
                           f"{best['gaits'][g].get('heading_change_deg', float('nan')):+.1f} deg"
                           for g in GAIT_NAMES), flush=True)
    best = min(cache.values(), key=lambda r: r["loss"])
    print(json.dumps({"best": best["params"], "key": best["key"], "loss": best["loss"]}))
    return best


# -- the crease-angle map -------------------------------------------------------------------
def _paired(gait: str, params=None):
    """(features, crease changes) of the reduced model and the lattice on ``gait``'s
    teacher-forced run ('random': the env's random actions): the same signals, sample by
    sample."""
    from origami_mj.robots.quadruped.reduced_creases import reduced_features
    from origami_mj.robots.quadruped.reduced_model import REDUCED_PARAMS
    from origami_mj.robots.quadruped.reduced_robot import ReducedQuadruped

    d = np.load(os.path.join(CACHE, f"reference_{gait}.npz"))
    r = ReducedQuadruped(gait if gait in GAIT_NAMES else "trot",
                         params=params or REDUCED_PARAMS)
    z = d["targets"]
    run = r.run(len(z), z)
    F = reduced_features(run.qpos, run.qvel, run.command)
    return F, d["states"].astype(float) - d["rest"][None, :]


def _rms(e) -> float:
    return float(np.sqrt(np.mean(np.square(e))))


CREASE_DATA = ("trot", "walk", "bound", "random")
CREASE_FITS = {"trot+walk": ("trot", "walk"), "gaits": GAIT_NAMES, "random": ("random",),
               "all": CREASE_DATA}


def creases(ridge: float = 1e-3, skip_seconds: float = 1.0, path=None) -> dict:
    """Fit the crease map on the first two thirds (after ``skip_seconds``) of each set of
    :data:`CREASE_FITS` and test it on the last third of every run; keep the map fitted
    on them all (``path``: the package's by default)."""
    from origami_mj.atomic import atomic_path
    from origami_mj.robots.quadruped.reduced_creases import (CREASE_MAP_PATH, FEATURES,
                                                             fit_crease_map)

    k0 = int(round(skip_seconds / 0.01))
    parts = {}
    for g in CREASE_DATA:
        F, Y = _paired(g)
        n = len(F)
        parts[g] = (F[k0:2 * n // 3], Y[k0:2 * n // 3], F[2 * n // 3:], Y[2 * n // 3:])
    rows = {}
    for name, sets in CREASE_FITS.items():
        Ftr = np.concatenate([parts[g][0] for g in sets])
        Ytr = np.concatenate([parts[g][1] for g in sets])
        C = fit_crease_map(Ftr, Ytr, ridge)
        Cu = fit_crease_map(Ftr[:, :9], Ytr, ridge)  # the commands alone
        for g in CREASE_DATA:
            Fte, Yte = parts[g][2], parts[g][3]
            e = Fte @ C - Yte
            rows[f"{name} -> {g}"] = {
                "fit": name, "test": g, "held_out_run": g not in sets,
                "rms_rad": _rms(e), "rms_commands_only_rad": _rms(Fte[:, :9] @ Cu - Yte),
                "rms_signal_rad": _rms(Yte - Yte.mean(axis=0)), "max_abs_rad": float(np.abs(e).max()),
                "r2": float(1 - np.sum(e ** 2) / np.sum((Yte - Yte.mean(0)) ** 2))}
            v = rows[f"{name} -> {g}"]
            print(f"{name} -> {g}: rms {v['rms_rad']:.4f} rad (commands only "
                  f"{v['rms_commands_only_rad']:.4f}, signal {v['rms_signal_rad']:.4f}), "
                  f"R^2 {v['r2']:.3f}, max {v['max_abs_rad']:.3f}", flush=True)
    with atomic_path(path or CREASE_MAP_PATH) as tmp:  # C: the last fit, on everything
        with open(tmp, "wb") as f:
            np.savez(f, coef=C, features=np.array(FEATURES), ridge=ridge,
                     fitted_on=np.array(CREASE_DATA), skip_seconds=skip_seconds)
    row = {"ridge": ridge, "skip_seconds": skip_seconds, "rows": rows}
    _append("creases", row)
    return row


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
    import sys

    sys.path.insert(0, HERE)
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


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("mode", choices=("reference", "reoutcome", "calibrate", "creases", "table",
                                     "env_steps"))
    ap.add_argument("--seconds", type=float, default=20.0)
    ap.add_argument("--evals", type=int, default=300)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--sigma", type=float, default=1.0)
    ap.add_argument("--gaits", nargs="+", default=list(GAIT_NAMES) + ["random"],
                    help="reference: the gaits, and 'random' (the env's random actions)")
    ap.add_argument("--start", default="zero",
                    help="calibrate: 'zero', 'best' or an evaluation's key")
    ap.add_argument("--ridge", type=float, default=1e-3)
    ap.add_argument("--markdown", action="store_true")
    a = ap.parse_args()
    if a.mode == "reference":
        reference(a.seconds, a.gaits)
    elif a.mode == "reoutcome":
        reoutcome()
    elif a.mode == "calibrate":
        calibrate(a.evals, a.seed, a.seconds, a.sigma, a.start)
    elif a.mode == "creases":
        creases(a.ridge)
    elif a.mode == "table":
        print(table_markdown()) if a.markdown else table(a.seconds)
    elif a.mode == "env_steps":
        env_rates()


if __name__ == "__main__":
    main()
