"""The ``quadruped-speed`` task: CMA-ES over the walking quadruped's design (Section 5.6.2).

The design is what :class:`~origami_mj.robots.quadruped.robot.OrigamiQuadruped`'s walking
design lets vary (the unit box [0, 1]^D, linear or logarithmic per gene):

====================  =====================  ============================================
gene                  range                  base (the walking trot)
====================  =====================  ============================================
fold angle            0.7 pi - 0.9 pi        0.8 pi (the arc-Miura's fold)
stiffness scale       3 - 30, log            10 (x Table 5.1's uniform k_b)
nodal mass            5 - 20 mg, log         10 mg (a card robot)
swing weight W        0.5 - 1.5 rad          1.0 (the hip creases' group)
lift weight           0.25 - 1.0 rad         0.5 (the tip and mid-leg creases' group)
lift phase            0 - pi/2 rad           pi/4 (the lift leads the swing)
gait frequency        0.75 - 2.5 Hz          1.5 Hz
====================  =====================  ============================================

The gait is the trot (Eq. 5.22); the feedback crease groups are the walking design's
(each leg's swing and lift groups), so placement enters through the two weights. As for
the crawler (:mod:`origami_mj.robots.speed_task`), the teacher gait is kept within the env's actuator
limit (``OrigamiQuadruped-v0``'s ``max_fold_rate``, twice the base gait's peak rate: a
design that would fold faster gets its frequency lowered) and the same checks fail an
evaluation. One evaluation is the walking protocol (20 s of teacher forcing with the
growing targets and 1e-2 rad state noise, 1 s washout, 20 s of closed loop, 0.125 ms
steps); the score is the closed loop's mean speed along +x (m/s; the base, seed 0:
4.6 mm/s). It is expensive: the gram-scale robot under Earth's gravity needs 0.125 ms
steps (docs/lab-log.md gives the measured cost per evaluation).
"""

from __future__ import annotations

import functools
import math

import numpy as np

from origami_mj.optimize.encoding import check_vector, from_unit, to_unit
from origami_mj.robots.speed_task import clamp_frequency, closed_loop_checks, evaluate_robot, gait_rate

__all__ = ["GENES", "base_vector", "decode", "evaluate", "protocol"]

GENES = (("fold_angle_pi", 0.7, 0.9, False), ("stiffness_scale", 3.0, 30.0, True),
         ("node_mass", 5e-6, 2e-5, True), ("swing_weight", 0.5, 1.5, False),
         ("lift_weight", 0.25, 1.0, False), ("lift_phase", 0.0, 0.5 * math.pi, False),
         ("frequency", 0.75, 2.5, False))
BASE = {"fold_angle_pi": 0.8, "stiffness_scale": 10.0, "node_mass": 1e-5,
        "swing_weight": 1.0, "lift_weight": 0.5, "lift_phase": 0.25 * math.pi,
        "frequency": 1.5}


def protocol(smoke: bool = False) -> dict:
    """Training and closed-loop seconds of one evaluation (``smoke``: 1 s of training,
    0.2 s washout, 1.5 s of closed loop, for tests)."""
    if smoke:
        return {"train_seconds": 1.0, "washout": 0.2, "closed_seconds": 1.5,
                "settle_seconds": 0.1}
    return {"train_seconds": 20.0, "washout": 1.0, "closed_seconds": 20.0,
            "settle_seconds": 3.0}


def base_vector() -> np.ndarray:
    """The default walking trot's design in the unit box."""
    return np.array([to_unit(GENES, g[0], BASE[g[0]]) for g in GENES])


def decode(x, smoke: bool = False) -> dict:
    """The JSON design (SI units) of the unit-box vector ``x`` (clipped to [0, 1])."""
    v = from_unit(GENES, check_vector(x, len(GENES)))
    return {"task": "quadruped-speed", "gait": "trot", **protocol(smoke),
            "fold_angle": v["fold_angle_pi"] * math.pi,
            "stiffness_scale": v["stiffness_scale"], "node_mass": v["node_mass"],
            "swing_weight": v["swing_weight"], "lift_weight": v["lift_weight"],
            "lift_phase": v["lift_phase"], "frequency_requested": v["frequency"]}


def _quadruped(design: dict, seed: int, frequency: float):
    from origami_mj.robots.quadruped.robot import OrigamiQuadruped

    return OrigamiQuadruped(gait=design["gait"], frequency=frequency,
                            feedback_weights=design["swing_weight"],
                            lift_weight=design["lift_weight"],
                            lift_phase=design["lift_phase"],
                            stiffness_scale=design["stiffness_scale"],
                            node_mass=design["node_mass"], seed=seed,
                            pattern_kwargs={"fold_angle": design["fold_angle"]})


@functools.lru_cache(maxsize=1)
def max_fold_rate() -> float:
    """The env's actuator limit, rad/s: twice the base trot's peak gait rate."""
    return 2.0 * gait_rate(_quadruped(decode(base_vector()), 0, BASE["frequency"]))


def build(design: dict, seed: int = 0):
    """(robot, teacher gait's peak fold rate rad/s, limit rad/s) of ``design``, its
    frequency lowered to the actuator limit where the gait would exceed it."""
    limit = max_fold_rate()
    robot = _quadruped(design, seed, design["frequency_requested"])
    return robot, clamp_frequency(robot, limit), limit


def evaluate(design: dict, seed: int = 0) -> dict:
    """Score one quadruped design (module docstring); returns {'speed' (m/s), 'fitness'
    (-speed in mm/s), 'failed', 'error', ...}. Never raises for a bad design."""
    return evaluate_robot(_run, design, seed)


def _run(design, seed):
    robot, rate, limit = build(design, seed)
    rep, tr, cl = robot.experiment(train_seconds=design["train_seconds"],
                                   washout=design["washout"],
                                   closed_seconds=design["closed_seconds"],
                                   settle_seconds=design["settle_seconds"])
    out = closed_loop_checks(robot, rep, cl, limit)
    out.update(gait_fold_rate=rate, body_touched_ground=rep["body_touched_ground"],
               lateral_displacement=rep["lateral_displacement"])
    if rep["body_touched_ground"]:  # the body collapsed onto the floor: not walking
        out["failed"] = True
        out["error"] = "; ".join(filter(None, [out["error"], "the body touched the ground"]))
    return out
