"""The reduced quadruped against the lattice under commands unlike the teacher gaits.

    .venv/bin/python benchmarks/quadruped_reduced_commands.py policy-actions RUN [RUN ...]
    .venv/bin/python benchmarks/quadruped_reduced.py reference --gaits random1 bangbang ...
    .venv/bin/python benchmarks/quadruped_reduced_commands.py compare [--params gait]  # a model on them all
    .venv/bin/python benchmarks/quadruped_reduced_commands.py calibrate [--evals 200]
    .venv/bin/python benchmarks/quadruped_reduced_commands.py corners [--params gait]  # DR's ranges

The first calibration (``quadruped_reduced.py calibrate``) matched three 1.5 Hz teacher
gaits; PPO on the reduced model then found bang-bang, partly saturated ~3.4 Hz commands
where the two models disagree in sign. The command sets here are env actions (one per
50 ms env step, held, through the env's fold-rate limit: ``quadruped_reduced.env_commands``):

* ``random1``, ``random2``: the env's uniform random actions, seeds 1 and 2 (``random``,
  seed 0, is the first calibration's);
* ``bangbang``, ``bangbang3.4``: the trot's signals saturated to the action bound (their
  sign times 2) on its 1.5 Hz clock and on a 3.4 Hz one (the learned policies' frequency);
* ``random0@1``, ``bangbang3.4@1`` (any ``<random or bangbang set>@A``): the same in an
  action box of +-A (``action_limit=A``) instead of +-2;
* ``teacher_x2``, ``teacher_x2.67``: the trot on a clock 2 and 2.67 times faster;
* ``policy0``, ``policy1``, ``policy2``: the actions the learned policies took on the
  reduced model in one 16 s episode from rest (``policy-actions``, kept in
  ``results/quadruped_reduced_policy_actions.npz``; their lattice outcomes open loop are
  the transfer records' replays).

``calibrate``: CMA-ES over the first calibration's coordinates (and ``--extra`` ones), the
loss the three gaits' (1 per gait at the issue's bound, 1000 more per unit past it, so
the bounds hold) plus, per command set, ((v - v_ref) / s)^2 with s = max(0.2 |v_ref|, 1 mm/s),
doubled where the sign of the speed disagrees, and ((h - h_ref) / 10 deg)^2. Rows go to
``results/quadruped_reduced_calibrate.jsonl`` tagged ``wide``; resumable as the first.
"""

from __future__ import annotations

import argparse
import functools
import json
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import quadruped_reduced as qr  # noqa: E402

POLICY_ACTIONS = os.path.join(qr.RESULTS, "quadruped_reduced_policy_actions.npz")
MAX_ACTION = 2.0  # the env's default action bound
COMMAND_SETS = ("random1", "random2", "bangbang", "bangbang3.4", "teacher_x2", "teacher_x2.67",
                "policy0", "policy1", "policy2")
#: the sets the widened calibration fits (the first's ``random`` included; not
#: ``bangbang``: the lattice diverges under it, a bar past its strain limit at 6.8 s)
FIT_SETS = ("random", "random1", "bangbang3.4", "teacher_x2", "teacher_x2.67",
            "policy0", "policy1", "policy2")


#: the sets in the +-1 action box (``compare`` only; not fitted)
BOX1_SETS = ("random0@1", "random1@1", "bangbang3.4@1")


def command_actions(name: str, robot, n: int, frame_skip: int = 5) -> np.ndarray:
    """(ceil(n / frame_skip), 8) env actions of the command set ``name``."""
    k = -(-n // frame_skip)
    t = np.arange(k) * frame_skip * robot.sample_period
    name, _, amp = name.partition("@")  # "<set>@A": the action box at +-A instead of +-2
    amp = float(amp or MAX_ACTION)
    if name.startswith("random"):
        return np.random.default_rng(int(name[6:])).uniform(-amp, amp, (k, 8))
    if name.startswith("bangbang"):
        hz = float(name[8:] or robot.frequency)
        return amp * np.sign(robot.targets(t * hz / robot.frequency))
    if name.startswith("teacher_x"):
        return robot.targets(t * float(name[9:]))
    if name.startswith("policy"):
        a = np.load(POLICY_ACTIONS)[name]
        if len(a) < k:
            raise ValueError(f"command set {name!r} has {len(a)} actions: fewer than the "
                             f"{k} of {n} samples")
        return a[:k]
    raise ValueError(f"command set {name!r} is invalid: must be 'random<seed>' or one of "
                     f"{COMMAND_SETS}")


def policy_actions(runs) -> None:
    """Record each run's deterministic actions on the reduced model (one 16 s episode from
    rest, as the transfer's replay) as ``policy<k>`` (k: the run's seed folder)."""
    from origami_mj.atomic import atomic_path
    from quadruped_policy_transfer import episode, run_policy

    out = dict(np.load(POLICY_ACTIONS)) if os.path.exists(POLICY_ACTIONS) else {}
    for run in runs:
        kwargs, make_act = run_policy(run)
        row, actions = episode("reduced", kwargs, make_act, 16.0, 8.0)
        name = "policy" + os.path.basename(os.path.normpath(run)).removeprefix("seed")
        out[name] = actions
        print(name, json.dumps({k: row[k] for k in ("steps", "steady_speed_mm_per_s")}))
    with atomic_path(POLICY_ACTIONS) as tmp:
        with open(tmp, "wb") as f:
            np.savez(f, **out)


def seconds_of(name: str) -> float:
    """A command set's reference length: the policies' 16 s episodes, else 20 s."""
    return 16.0 if name.startswith("policy") else 20.0


#: a robot whose centre of mass is below this has fallen (it stands at 24-26 mm; the
#: lattice lying on its back has it at 8-11 mm)
FALLEN_COM_Z = 0.020


def fall_time(com, sample_period: float = 0.01):
    """s from the start to the first sample with the centre of mass below
    :data:`FALLEN_COM_Z`, or None."""
    low = np.flatnonzero(np.asarray(com)[:, 2] < FALLEN_COM_Z)
    return None if len(low) == 0 else float((low[0] + 1) * sample_period)


@functools.lru_cache(maxsize=None)
def lattice_fall(name: str):
    """The lattice's fall time on a command set (its cached reference run), or None."""
    return fall_time(np.load(os.path.join(qr.CACHE, f"reference_{name}.npz"))["com"])


def upright_speed(com, until: float, sample_period: float = 0.01) -> float:
    """Mean speed along +x from the start to ``until`` s, mm/s (the walk before a fall)."""
    k = max(1, int(round(until / sample_period)) - 1)
    return 1e3 * float(com[k, 0] - com[0, 0]) / ((k + 1) * sample_period)


def set_loss(sim: dict, ref: dict) -> float:
    """The loss of one command set (see the module docstring); where the lattice fell, its
    speed before the fall against the reduced model's over the same time, and 4 if the
    reduced model stood."""
    if sim["diverged"] or sim["warnings"]:
        return 1e4
    v, vr = sim["speed_mm_per_s"], ref["speed_mm_per_s"]
    if "upright_speed_mm_per_s" in ref:
        v, vr = sim["upright_speed_mm_per_s"], ref["upright_speed_mm_per_s"]
        fell = 0.0 if sim["fall_s"] is not None else 4.0
    else:
        fell = 0.0
    ev = (v - vr) / max(0.2 * abs(vr), 1.0)
    if v * vr < 0 and abs(vr) > 1.0:
        ev *= 2.0
    eh = (sim["heading_change_deg"] - ref["heading_change_deg"]) / 10.0
    return ev * ev + eh * eh + fell


def references() -> dict:
    """The lattice's rows (``quadruped_reduced.reference_outcomes``), those of runs that
    fell with their speed before the fall and its time."""
    refs = qr.reference_outcomes()
    for name, r in refs.items():
        t = lattice_fall(name) if name not in qr.GAIT_NAMES else None
        if t is not None:
            com = np.load(os.path.join(qr.CACHE, f"reference_{name}.npz"))["com"]
            refs[name] = {**r, "fall_s": t, "upright_speed_mm_per_s": upright_speed(com, t)}
    return refs


#: the widened search's loss version (the tag of its rows): "wide" had GAIT_PENALTY 10,
#: and CMA-ES traded the gaits for the policies' sets (a model at ~3 mm/s on everything)
WIDE_VERSION = "wide2"
#: loss per unit of a gait's loss past the issue's bound: the bounds as a hard constraint
GAIT_PENALTY = 1000.0


def bounded_gait_loss(sim: dict, ref: dict) -> float:
    """The first calibration's gait loss, :data:`GAIT_PENALTY` more per unit past the
    issue's bound."""
    g = qr.gait_loss(sim, ref)
    return g + GAIT_PENALTY * max(0.0, g - 1.0)


def outcomes(params, sets=FIT_SETS) -> dict:
    """{name: the reduced model's outcome} on the three gaits and ``sets``."""
    out = {}
    for name in qr.GAIT_NAMES + tuple(sets):
        s = qr.simulate(params, name, seconds_of(name))
        run = s.pop("run", None)
        if run is not None:
            s["fall_s"] = fall_time(run.com)
            t = lattice_fall(name) if name not in qr.GAIT_NAMES else None
            if t is not None:
                s["upright_speed_mm_per_s"] = upright_speed(run.com, t)
        out[name] = s
    return out


def loss_of(out: dict, refs: dict) -> tuple[float, dict]:
    """(total loss, per set) of :func:`outcomes` against the lattice's rows."""
    per = {g: bounded_gait_loss(out[g], refs[g]) for g in qr.GAIT_NAMES}
    per.update({n: set_loss(out[n], refs[n]) for n in out if n not in qr.GAIT_NAMES})
    return float(sum(per.values())), per


def compare(params=None, sets=FIT_SETS, label: str = "REDUCED_PARAMS") -> dict:
    """A model (default: the package's) on every set beside the lattice's rows; the row
    goes to ``results/quadruped_reduced_commands.jsonl``."""
    from origami_mj.robots.quadruped.reduced_model import REDUCED_PARAMS

    refs = references()
    out = outcomes(params or REDUCED_PARAMS, [s for s in sets if s in refs])
    total, per = loss_of(out, refs)
    for n, s in out.items():
        r = refs[n]
        up = (f" | before the lattice's fall at {r['fall_s']:.2f} s: lattice "
              f"{r['upright_speed_mm_per_s']:+.2f}, reduced {s['upright_speed_mm_per_s']:+.2f}"
              f" mm/s, reduced fell: {s['fall_s'] is not None}") if "fall_s" in r else ""
        print(f"{n:14s} lattice {r['speed_mm_per_s']:+7.2f} mm/s {r['heading_change_deg']:+6.1f} deg"
              f" | reduced {s.get('speed_mm_per_s', float('nan')):+7.2f} mm/s "
              f"{s.get('heading_change_deg', float('nan')):+6.1f} deg | loss {per[n]:.2f}{up}")
    print(f"total loss {total:.2f}")
    row = {"model": label, "sets": list(out), "loss": total, "per_set": per, "outcomes": out,
           "lattice": {n: refs[n] for n in out}}
    qr._append("commands", row)
    return row


#: the first calibration's kept evaluation (``REDUCED_PARAMS``), the widened search's start
KEPT = "83ebf2c7b94ecb9f"
#: coordinates the widened search may add to the first's: (name, start, scale) as
#: ``quadruped_reduced.SEARCH``
EXTRA = {"foot_friction": ("log10.foot_friction", math.log10(1.0), 0.3)}


def wide_params(x, extra=()):
    """The parameters at the widened search's coordinates ``x`` (the first search's, then
    ``extra``'s)."""
    n = len(qr.SEARCH)
    p = qr.params_of(x[:n], inertias="gait")
    names, vals = [], []
    for (name, start, scale), xi in zip([EXTRA[e] for e in extra], x[n:]):
        val = start + scale * float(xi)
        if name.startswith("log10."):
            name, val = name[6:], 10.0 ** val
        names.append(name)
        vals.append(val)
    return p.with_vector(names, vals) if names else p


def calibrate_wide(evals: int = 200, seed: int = 0, sigma: float = 0.5, extra=()):
    """CMA-ES from the kept point over the first search's coordinates and ``extra``,
    against the gaits (bounded) and :data:`FIT_SETS` (see the module docstring)."""
    import cma

    refs = references()
    missing = [g for g in qr.GAIT_NAMES + FIT_SETS if g not in refs]
    if missing:
        raise SystemExit(f"no reference rows for {missing}: run `quadruped_reduced.py "
                         f"reference --gaits ...` first")
    kept = next(r for r in qr._records("calibrate") if r["key"] == KEPT)
    x0 = np.concatenate([kept["x"], np.zeros(len(extra))])
    tag = f"{WIDE_VERSION} cma seed {seed} sigma {sigma} extra {','.join(extra) or '-'} from {KEPT}"
    cache = {r["key"]: r for r in qr._records("calibrate") if r.get("tag") == tag}

    def evaluate(x):
        key = qr._key(x)
        if key not in cache:
            p = wide_params(x, extra)
            out = outcomes(p)
            loss, per = loss_of(out, refs)
            row = {"tag": tag, "key": key, "x": list(map(float, x)), "loss": loss,
                   "per_set": per, "params": qr._physical(p), "gaits": out}
            qr._append("calibrate", row)
            cache[key] = row
        return cache[key]["loss"]

    es = cma.CMAEvolutionStrategy(x0, sigma, {"seed": seed + 1, "maxfevals": evals,
                                              "verbose": -9})
    while not es.stop():
        xs = es.ask()
        es.tell(xs, [evaluate(x) for x in xs])
        best = min(cache.values(), key=lambda r: r["loss"])
        print(f"evals {es.countevals}: best loss {best['loss']:.2f} ({best['key']}) "
              + " ".join(f"{n} {best['gaits'][n].get('speed_mm_per_s', float('nan')):+.2f}"
                         for n in best["gaits"]), flush=True)
    best = min(cache.values(), key=lambda r: r["loss"])
    print(json.dumps({"best": best["params"], "key": best["key"], "loss": best["loss"]}))
    return best


#: the ranges a domain randomisation would draw from (factors on the model's values)
CORNERS = {"legs": (0.5, 2.0), "foot_friction": (0.5, 1.5), "body_mass": (0.7, 1.5)}


def corners(params, label: str, sets=("trot", "random", "policy0", "policy1", "policy2")):
    """``sets`` on every corner of :data:`CORNERS` (leg stiffness and damping scaled
    together, foot friction, body mass): speed and whether the reduced model fell."""
    import itertools
    from dataclasses import replace

    for kl, kf, km in itertools.product(*CORNERS.values()):
        p = replace(params, hip_kp=params.hip_kp * kl, hip_kv=params.hip_kv * kl,
                    knee_kp=params.knee_kp * kl, knee_kv=params.knee_kv * kl,
                    foot_friction=params.foot_friction * kf, body_mass=params.body_mass * km)
        out = {}
        for name in sets:
            sim = qr.simulate(p, name, seconds_of(name))
            run = sim.pop("run", None)
            out[name] = {"speed_mm_per_s": sim.get("speed_mm_per_s"),
                         "fell": run is not None and fall_time(run.com) is not None}
        row = {"model": label, "legs": kl, "foot_friction": kf, "body_mass": km, "sets": out}
        qr._append("corners", row)
        print(json.dumps(row), flush=True)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("mode", choices=("policy-actions", "compare", "calibrate", "corners"))
    ap.add_argument("runs", nargs="*")
    ap.add_argument("--evals", type=int, default=200)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--sigma", type=float, default=0.5)
    ap.add_argument("--key", default=None, help="compare: a recorded evaluation's key")
    ap.add_argument("--box1", action="store_true",
                    help="compare: the +-1 action box's sets too (BOX1_SETS)")
    ap.add_argument("--params", default="default", choices=("default", "gait"),
                    help="compare: REDUCED_PARAMS or the first calibration's GAIT_PARAMS")
    ap.add_argument("--extra", default="", help=f"calibrate: comma-separated of {sorted(EXTRA)}")
    a = ap.parse_args()
    if a.mode == "policy-actions":
        policy_actions(a.runs)
    elif a.mode == "compare":
        from origami_mj.robots.quadruped.reduced_model import GAIT_PARAMS

        params, label = (GAIT_PARAMS, "GAIT_PARAMS") if a.params == "gait" else (None, "REDUCED_PARAMS")
        if a.key:
            label = a.key
            row = next(r for r in qr._records("calibrate") if r["key"] == a.key)
            extra = row["tag"].split(" extra ")[1].split(" ")[0] if " extra " in row["tag"] else "-"
            params = wide_params(row["x"], () if extra == "-" else tuple(extra.split(",")))
        compare(params, FIT_SETS + (BOX1_SETS if a.box1 else ()), label=label)
    elif a.mode == "corners":
        from origami_mj.robots.quadruped.reduced_model import GAIT_PARAMS, REDUCED_PARAMS

        corners(GAIT_PARAMS if a.params == "gait" else REDUCED_PARAMS,
                "GAIT_PARAMS" if a.params == "gait" else "REDUCED_PARAMS")
    elif a.mode == "calibrate":
        calibrate_wide(a.evals, a.seed, a.sigma, tuple(e for e in a.extra.split(",") if e))


if __name__ == "__main__":
    main()
