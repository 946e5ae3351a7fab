"""The reduced quadruped (rigid body, four two-joint legs) against the arc-Miura lattice.

    .venv/bin/python benchmarks/quadruped_reduced.py reference [--seconds 20]   # the lattice, ~2 min
    .venv/bin/python benchmarks/quadruped_reduced.py calibrate [--evals 300] [--seed 0]
    .venv/bin/python benchmarks/quadruped_reduced.py creases       # fit the crease-angle map

The checks of the calibrated model (accuracy against time, env rates, the closed loop) are
in ``benchmarks/quadruped_reduced_checks.py``.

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
             else commands(gait, r, n))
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
    a = np.random.default_rng(seed).uniform(-2.0, 2.0, (-(-n // frame_skip), 8))
    return env_commands(robot, a, n, frame_skip)


def env_commands(robot, actions, n: int, frame_skip: int = 5) -> np.ndarray:
    """(n, 8) signals z of the env's actions (one per ``frame_skip`` samples, held)
    through the env's fold-rate limit (twice the gait's peak rate, per 10 ms sample)."""
    from origami_mj.envs._actuation import FoldRateLimit, gait_fold_rate, to_ctrl

    W = np.asarray(robot.feedback_weights, dtype=float)
    limit = FoldRateLimit(2.0 * gait_fold_rate(robot.targets, W, 1.0 / robot.frequency))
    a = np.asarray(actions, dtype=float)
    u, out = np.zeros(len(W)), []
    for j in range(n):
        u = limit.step(u, a[j // frame_skip], W, robot.sample_period)
        out.append(u)
    return to_ctrl(np.array(out))


def commands(name: str, robot, n: int) -> np.ndarray:
    """(n, 8) signals z of a named command set that is not a teacher gait: 'random' (the
    env's random actions, seed 0) or one of ``quadruped_reduced_commands.COMMAND_SETS``."""
    if name == "random":
        return random_commands(robot, n, seed=0)
    from quadruped_reduced_commands import command_actions

    return env_commands(robot, command_actions(name, robot, n), n)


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


@functools.lru_cache(maxsize=2)
def _joint_inertias(base: str = "bare") -> tuple:
    """(hip inertia, knee mass) at rest, kg m^2 and kg, of the model without armature
    (``base='bare'``: the first search's) or with the first calibration's armature
    (``'gait'``: what the widened search of ``quadruped_reduced_commands.py`` ran with, the
    package default then, so its coordinates map through these)."""
    import mujoco

    from origami_mj.robots.quadruped.reduced_model import GAIT_PARAMS, ReducedParams, build

    m, d = build(ReducedParams() if base == "bare" else GAIT_PARAMS)
    M = np.zeros((m.nv, m.nv))
    mujoco.mj_fullM(m, d, M)
    return float(M[6, 6]), float(M[7, 7])


def params_of(x, inertias: str = "bare"):
    """The reduced model's parameters at search coordinates ``x`` (``inertias``: see
    :func:`_joint_inertias`)."""
    from origami_mj.robots.quadruped.reduced_model import ReducedParams

    v = {}
    for (name, start, scale), xi in zip(SEARCH, x):
        val = start + scale * float(xi)
        if name.startswith("log10."):
            name, val = name[6:], 10.0 ** val
        v[name] = val
    omega = min(v.pop("omega"), OMEGA_MAX)
    zeta = float(np.clip(v.pop("zeta"), *ZETA_RANGE))
    ih, mk = _joint_inertias(inertias)
    for joint, inertia in (("hip", ih), ("knee", mk)):
        kp = v[f"{joint}_kp"]
        total = max(inertia, kp / omega ** 2)
        v[f"{joint}_armature"] = total - inertia
        v[f"{joint}_kv"] = 2.0 * zeta * math.sqrt(kp * total)
    return ReducedParams().with_vector(list(v), list(v.values()))


def simulate(params, gait: str, seconds: float = 20.0, **kw) -> dict:
    """Teacher-forced run of the reduced model (``gait``: a gait or a :func:`commands`
    set): outcome, wall time, whether it stood."""
    from origami_mj.robots.quadruped.reduced_robot import ReducedQuadruped, gait_outcome

    r = ReducedQuadruped(gait if gait in GAIT_NAMES else "trot", params=params, **kw)
    n = int(round(seconds / r.sample_period))
    z = (r.targets(np.arange(n) * r.sample_period) if gait in GAIT_NAMES
         else commands(gait, r, n))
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


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("mode", choices=("reference", "reoutcome", "calibrate", "creases"))
    ap.add_argument("--seconds", type=float, default=20.0)
    ap.add_argument("--evals", type=int, default=300)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--sigma", type=float, default=1.0)
    ap.add_argument("--gaits", nargs="+", default=list(GAIT_NAMES) + ["random"],
                    help="reference: the gaits, and 'random' (the env's random actions)")
    ap.add_argument("--start", default="zero",
                    help="calibrate: 'zero', 'best' or an evaluation's key")
    ap.add_argument("--ridge", type=float, default=1e-3)
    a = ap.parse_args()
    if a.mode == "reference":
        reference(a.seconds, a.gaits)
    elif a.mode == "reoutcome":
        reoutcome()
    elif a.mode == "calibrate":
        calibrate(a.evals, a.seed, a.seconds, a.sigma, a.start)
    elif a.mode == "creases":
        creases(a.ridge)


if __name__ == "__main__":
    main()
