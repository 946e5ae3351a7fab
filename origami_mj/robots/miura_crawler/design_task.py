"""The ``crawler-speed`` task: CMA-ES over the Miura crawler's design (Section 5.6.1).

The design is what the text lets vary in :class:`~origami_mj.robots.miura_crawler.robot.
MiuraCrawler` (the unit box [0, 1]^D, linear or logarithmic per gene):

=====================  ======================  ==========================================
gene                   range                   base (the default crawler)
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

One evaluation is the crawler's protocol (:meth:`MiuraCrawler.experiment`: 100 s of
teacher forcing with 1e-2 rad state noise, 15 s washout, 60 s of closed loop); the score
is the closed loop's mean speed along +y (``speed``, m/s; the base design, seed 0:
1.07 mm/s). The failure rules (divergence, a flip, an unphysical speed, a closed
loop folding faster than the actuator limit) are :mod:`origami_mj.robots.speed_task`'s.
"""

from __future__ import annotations

import functools
import math

import numpy as np

from origami_mj.optimize.encoding import check_vector, from_unit, to_unit
from origami_mj.robots.speed_task import (FAILED_FITNESS, clamp_frequency, closed_loop_checks, evaluate_robot,
                           gait_rate)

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
MAX_W = 3.0  # rad: the weights stay below pi (Scene's limit on |W|)


def protocol(smoke: bool = False) -> dict:
    """Training and closed-loop seconds of one evaluation (``smoke``: 10 s of training,
    2 s washout, 4 s of closed loop, for tests)."""
    if smoke:
        return {"train_seconds": 10.0, "washout": 2.0, "closed_seconds": 4.0}
    return {"train_seconds": 100.0, "washout": 15.0, "closed_seconds": 60.0}


def base_vector() -> np.ndarray:
    """The default crawler's design in the unit box."""
    return np.array([to_unit(GENES, g[0], BASE[g[0]]) for g in GENES])


def decode(x, smoke: bool = False) -> dict:
    """The JSON design (SI units) of the unit-box vector ``x`` (clipped to [0, 1])."""
    v = from_unit(GENES, check_vector(x, len(GENES)))
    return {"task": "crawler-speed", **protocol(smoke), "a": A, "b": A / v["ab_ratio"],
            "sector_deg": v["sector_deg"], "fold_deg": v["fold_deg"],
            "stiffness_scale": v["stiffness_scale"], "node_mass": v["node_mass"],
            "ridge_stiffness": v["ridge_stiffness"], "grip_at": v["grip_at"],
            "release_at": v["release_at"],
            "weight_scale": [v[f"weight_scale{s}"] for s in range(4)],
            "amplitude": v["amplitude"], "frequency_requested": v["frequency"]}


def _crawler(design: dict, seed: int, frequency: float, weights=None):
    from origami_mj.robots.miura_crawler.robot import MiuraCrawler

    return MiuraCrawler(frequency=frequency, amplitude=design["amplitude"],
                        ridge_stiffness=design["ridge_stiffness"], grip_at=design["grip_at"],
                        release_at=design["release_at"], seed=seed,
                        pattern_kwargs={"a": design["a"], "b": design["b"],
                                        "sector_angle": math.radians(design["sector_deg"]),
                                        "fold_angle": math.radians(design["fold_deg"])},
                        stiffness_scale=design["stiffness_scale"],
                        node_mass=design["node_mass"], feedback_weights=weights)


@functools.lru_cache(maxsize=1)
def max_fold_rate() -> float:
    """The env's actuator limit, rad/s: twice the base crawler's peak gait rate (its
    weights follow from the rest angles alone, so no seed enters)."""
    return 2.0 * gait_rate(_crawler(decode(base_vector()), 0, BASE["frequency"]))


def evaluate(design: dict, seed: int = 0) -> dict:
    """Score one crawler design (module docstring); returns {'speed' (m/s), 'fitness'
    (-speed in mm/s), 'failed', 'error', 'frequency', 'max_com_speed', ...}. ``seed``
    seeds C.1's random crease stiffness and the readout's training noise. Never raises
    for a bad design."""
    return evaluate_robot(_run, design, seed)


def build(design: dict, seed: int = 0):
    """(robot, teacher gait's peak fold rate rad/s, limit rad/s) of ``design``: the
    weights scaled per segment and capped at :data:`MAX_W`, the frequency lowered to the
    actuator limit where the gait would exceed it."""
    limit = max_fold_rate()
    f = design["frequency_requested"]
    probe = _crawler(design, seed, f)
    w = np.repeat(design["weight_scale"], 2) * probe.feedback_weights  # (segment, half)
    robot = _crawler(design, seed, f, weights=np.minimum(w, MAX_W))
    return robot, clamp_frequency(robot, limit), limit


def _run(design, seed):
    robot, rate, limit = build(design, seed)
    rep, tr, cl = robot.experiment(train_seconds=design["train_seconds"],
                                   washout=design["washout"],
                                   closed_seconds=design["closed_seconds"], noise=1e-2)
    return {**closed_loop_checks(robot, rep, cl, limit), "gait_fold_rate": rate}
