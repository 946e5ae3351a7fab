"""The ``crawler-speed`` task: CMA-ES over the Miura crawler's design (Section 5.6.1).

The design is what the text lets vary in :class:`~origami_mj.robots.miura_crawler.
MiuraCrawler` (the unit box [0, 1]^D, linear or logarithmic per gene):

=====================  ======================  ==========================================
gene                   range                   base (the issue 9 crawler)
=====================  ======================  ==========================================
a / b                  1 - 3                   1.1 (a = 11 mm fixed: sets the size)
sector angle           30 - 75 deg             50 deg
fold angle             50 - 70 deg             60 deg
stiffness scale        0.25 - 4, log           1 (x C.1's random crease stiffness)
nodal mass             1 - 50 g, log           10 g (Table 5.4)
ridge stiffness        3 - 30, log             10 (x the fold stiffness)
anchor grip_at         0.005 - 0.08 rad        0.02
anchor release_at      -0.08 - -0.005 rad      -0.02
W scale, segment s     0.5 - 1.5 (4 genes)     1 (x the crawler's C.2-margin weight;
                                               both halves alike, capped below pi)
gait amplitude A       0.5 - 2                 1 (the env's action box |z| <= 2)
gait frequency f       0.2 - 1 Hz              0.5 Hz
=====================  ======================  ==========================================

The feedback creases themselves are the segments' (the body's four actuated segments and
the two halves are the crawler's design, not a placement to search), so placement enters
through the per-segment weights. The gait must stay within the env's actuator limit
(``MiuraCrawler-v0``'s ``max_fold_rate``, twice the base gait's peak rest-angle rate,
:func:`~origami_mj.envs._actuation.gait_fold_rate`): a design whose teacher gait would
fold faster gets its frequency lowered to the limit (``frequency_requested`` keeps the
gene's value).

One evaluation is the issue 9 protocol (:meth:`MiuraCrawler.experiment`: 100 s of
teacher forcing with 1e-2 rad state noise, 15 s washout, 60 s of closed loop); the score
is the closed loop's mean speed along +y (``speed``, m/s; the base design, seed 0:
1.07 mm/s). An evaluation fails (``failed``, fitness :data:`FAILED_FITNESS`) when the
simulation diverges or cannot be built, the body flips (its mean facet normal points
down at the end), a period's centre-of-mass speed is above the env's ``unphysical_speed``
flag (``max_fold_rate`` times the body's largest span), or the closed loop's commands
fold faster than ``max_fold_rate`` (the readout left the actuator's limit).
"""

from __future__ import annotations

import functools
import math
import time

import numpy as np

__all__ = ["FAILED_FITNESS", "GENES", "base_vector", "decode", "evaluate", "protocol"]

GENES = (("ab_ratio", 1.0, 3.0, False), ("sector_deg", 30.0, 75.0, False),
         ("fold_deg", 50.0, 70.0, False), ("stiffness_scale", 0.25, 4.0, True),
         ("node_mass", 1e-3, 50e-3, True), ("ridge_stiffness", 3.0, 30.0, True),
         ("grip_at", 0.005, 0.08, False), ("release_at", -0.08, -0.005, False),
         ("weight_scale0", 0.5, 1.5, False), ("weight_scale1", 0.5, 1.5, False),
         ("weight_scale2", 0.5, 1.5, False), ("weight_scale3", 0.5, 1.5, False),
         ("amplitude", 0.5, 2.0, False), ("frequency", 0.2, 1.0, False))
A = 0.011   # m, the crawler's long crease (miura_crawler's default)
BASE = {"ab_ratio": 1.1, "sector_deg": 50.0, "fold_deg": 60.0, "stiffness_scale": 1.0,
        "node_mass": 0.01, "ridge_stiffness": 10.0, "grip_at": 0.02, "release_at": -0.02,
        "weight_scale0": 1.0, "weight_scale1": 1.0, "weight_scale2": 1.0,
        "weight_scale3": 1.0, "amplitude": 1.0, "frequency": 0.5}
#: minimised value of a failed evaluation: -(speed in mm/s) of a crawler going backwards
#: at 10 mm/s, below any design that moves (speeds here are a few mm/s either way)
FAILED_FITNESS = 10.0
MAX_W = 3.0  # rad: the weights stay below pi (Scene's limit on |W|)


def protocol(smoke: bool = False) -> dict:
    """Training and closed-loop seconds of one evaluation (``smoke``: 10 s of training,
    2 s washout, 4 s of closed loop, for tests)."""
    if smoke:
        return {"train_seconds": 10.0, "washout": 2.0, "closed_seconds": 4.0}
    return {"train_seconds": 100.0, "washout": 15.0, "closed_seconds": 60.0}


def _unit(name, value):
    _, lo, hi, log = next(g for g in GENES if g[0] == name)
    if log:
        return (math.log(value) - math.log(lo)) / (math.log(hi) - math.log(lo))
    return (value - lo) / (hi - lo)


def base_vector() -> np.ndarray:
    """The issue 9 crawler in the unit box."""
    return np.array([_unit(g[0], BASE[g[0]]) for g in GENES])


def decode(x, smoke: bool = False) -> dict:
    """The JSON design (SI units) of the unit-box vector ``x`` (clipped to [0, 1])."""
    x = np.asarray(x, dtype=float)
    if x.shape != (len(GENES),):
        raise ValueError(f"x has shape {x.shape}: must be ({len(GENES)},)")
    if not np.all(np.isfinite(x)):
        raise ValueError("x is invalid: must be finite")
    v = {}
    for (name, lo, hi, log), u in zip(GENES, np.clip(x, 0.0, 1.0)):
        v[name] = float(math.exp(math.log(lo) + u * (math.log(hi) - math.log(lo))) if log
                        else lo + u * (hi - lo))
    return {"task": "crawler-speed", **protocol(smoke), "a": A, "b": A / v["ab_ratio"],
            "sector_deg": v["sector_deg"], "fold_deg": v["fold_deg"],
            "stiffness_scale": v["stiffness_scale"], "node_mass": v["node_mass"],
            "ridge_stiffness": v["ridge_stiffness"], "grip_at": v["grip_at"],
            "release_at": v["release_at"],
            "weight_scale": [v[f"weight_scale{s}"] for s in range(4)],
            "amplitude": v["amplitude"], "frequency_requested": v["frequency"]}


def _crawler(design: dict, seed: int, frequency: float, weights=None):
    from origami_mj.robots.miura_crawler import MiuraCrawler

    return MiuraCrawler(frequency=frequency, amplitude=design["amplitude"],
                        ridge_stiffness=design["ridge_stiffness"], grip_at=design["grip_at"],
                        release_at=design["release_at"], seed=seed,
                        pattern_kwargs={"a": design["a"], "b": design["b"],
                                        "sector_angle": math.radians(design["sector_deg"]),
                                        "fold_angle": math.radians(design["fold_deg"])},
                        stiffness_scale=design["stiffness_scale"],
                        node_mass=design["node_mass"], feedback_weights=weights)


def _gait_rate(robot) -> float:
    """Peak rest-angle rate (rad/s) of ``robot``'s teacher gait on its actuators."""
    from origami_mj.envs._actuation import gait_fold_rate

    def controls(t):
        return np.array([robot.actuator_controls(row) for row in robot.targets(t)])

    return gait_fold_rate(controls, robot.feedback_weights, 1.0 / robot.frequency)


@functools.lru_cache(maxsize=1)
def max_fold_rate() -> float:
    """The env's actuator limit, rad/s: twice the base crawler's peak gait rate (its
    weights follow from the rest angles alone, so no seed enters)."""
    return 2.0 * _gait_rate(_crawler(decode(base_vector()), 0, BASE["frequency"]))


def _normal_z(robot) -> float:
    x = robot.sim.node_positions()
    f = robot.pattern.faces
    n = np.cross(x[f[:, 1]] - x[f[:, 0]], x[f[:, 2]] - x[f[:, 0]]).sum(axis=0)
    return float(n[2] / (np.linalg.norm(n) + 1e-300))


def evaluate(design: dict, seed: int = 0) -> dict:
    """Score one crawler design (module docstring); returns {'speed' (m/s), 'fitness'
    (-speed in mm/s), 'failed', 'error', 'frequency', 'max_com_speed', ...}. ``seed``
    seeds C.1's random crease stiffness and the readout's training noise. Never raises
    for a bad design."""
    from threadpoolctl import threadpool_limits

    import origami_mj  # noqa: F401  (registers the plugin in a worker process)

    t0 = time.perf_counter()
    rec = {"speed": None, "failed": True, "error": None, "mse": None}
    try:
        with threadpool_limits(limits=1):
            rec.update(_run(design, seed))
    except Exception as exc:  # a design that cannot be built or diverges is a failed one
        rec["error"] = f"{type(exc).__name__}: {exc}"
    if rec["error"] is not None:
        rec["failed"] = True
    rec["fitness"] = FAILED_FITNESS if rec["failed"] else -1e3 * rec["speed"]
    rec["wall_seconds"] = time.perf_counter() - t0
    return rec


def build(design: dict, seed: int = 0):
    """(robot, weights (rad, per actuator), teacher gait's peak fold rate rad/s, limit
    rad/s) of ``design``: the weights scaled per segment and capped at :data:`MAX_W`, the
    frequency lowered to the actuator limit where the gait would exceed it."""
    limit = max_fold_rate()
    f = design["frequency_requested"]
    probe = _crawler(design, seed, f)
    w = np.repeat(design["weight_scale"], 2) * probe.feedback_weights  # (segment, half)
    w = np.minimum(w, MAX_W)
    robot = _crawler(design, seed, f, weights=w)
    rate = _gait_rate(robot)
    if rate > limit:  # the gait's fold rate scales with f: lower f to the limit
        robot.frequency = f * limit / rate
        rate = _gait_rate(robot)
    return robot, w, rate, limit


def _run(design, seed):
    robot, w, rate, limit = build(design, seed)
    rep, tr, cl = robot.experiment(train_seconds=design["train_seconds"],
                                   washout=design["washout"],
                                   closed_seconds=design["closed_seconds"], noise=1e-2)
    period = 1.0 / robot.frequency
    pos = robot.com_per_period(cl)
    com_speed = (np.linalg.norm(np.diff(pos, axis=0), axis=1) / period
                 if len(pos) > 1 else np.zeros(1))
    span = float(np.ptp(robot.pattern.nodes, axis=0).max())
    u = np.tanh(np.array([robot.actuator_controls(z) for z in cl.outputs])) * w
    cmd_rate = float(np.abs(np.diff(u, axis=0)).max() / robot.sample_period)
    up = _normal_z(robot)
    out = {"speed": rep["mean_speed"], "displacement": rep["displacement"],
           "frequency": robot.frequency, "feedback_weights": w.tolist(),
           "gait_fold_rate": rate, "max_fold_rate": limit,
           "closed_loop_fold_rate": cmd_rate, "max_com_speed": float(com_speed.max()),
           "unphysical_speed_flag": limit * span, "normal_z_end": up,
           "mse_phase_aligned": rep["mse_phase_aligned"], "train_mse": rep["train_mse"],
           "heading_change_deg": rep["heading_change_deg"]}
    why = []
    if not np.isfinite(rep["mean_speed"]):
        why.append("non-finite speed")
    if up < 0:
        why.append("the body flipped")
    if out["max_com_speed"] > out["unphysical_speed_flag"]:
        why.append(f"unphysical speed {out['max_com_speed']:.3g} m/s > flag "
                   f"{out['unphysical_speed_flag']:.3g}")
    if cmd_rate > limit:
        why.append(f"closed-loop fold rate {cmd_rate:.3g} rad/s > limit {limit:.3g}")
    out["failed"] = bool(why)
    out["error"] = "; ".join(why) or None
    return out
