"""What the robot speed tasks (:mod:`.crawler`, :mod:`.quadruped`) share: the actuator's
fold-rate limit on the teacher gait, the checks that fail an evaluation, the record.

The limit is the env's (``MiuraCrawler-v0`` / ``OrigamiQuadruped-v0``'s
``max_fold_rate``: twice the base design's peak rest-angle rate,
:func:`~origami_mj.envs._actuation.gait_fold_rate`). An evaluation fails when the
simulation diverges or cannot be built, the body flips (its mean facet normal points down
at the end), a period's centre-of-mass speed is above the env's ``unphysical_speed`` flag
(``max_fold_rate`` times the body's largest span), or the closed loop's commands fold
faster than ``max_fold_rate`` (the readout left the actuator's limit).
"""

from __future__ import annotations

import time

import numpy as np

from origami_mj.robots.posture import mean_normal_z

__all__ = ["FAILED_FITNESS", "clamp_frequency", "closed_loop_checks", "evaluate_robot",
           "gait_rate"]

#: minimised value of a failed evaluation: -(speed in mm/s) of a robot going backwards
#: at 10 mm/s, below any design that moves (speeds here are a few mm/s either way)
FAILED_FITNESS = 10.0


def gait_rate(robot) -> float:
    """Peak rest-angle rate (rad/s) of ``robot``'s teacher gait on its actuators."""
    from origami_mj.envs._actuation import gait_fold_rate

    def controls(t):
        return np.array([robot.actuator_controls(row) for row in robot.targets(t)])

    return gait_fold_rate(controls, robot.feedback_weights, 1.0 / robot.frequency)


def clamp_frequency(robot, limit: float) -> float:
    """Lower ``robot.frequency`` so that its teacher gait folds at most ``limit`` rad/s
    (the gait's rate scales with the frequency); returns the gait's peak rate."""
    rate = gait_rate(robot)
    if rate > limit:
        robot.frequency = robot.frequency * limit / rate
        rate = gait_rate(robot)
    return rate


def closed_loop_checks(robot, report: dict, cl, limit: float) -> dict:
    """The record of a closed loop ``cl`` (``report`` from the robot's ``experiment``):
    ``speed`` (m/s, the report's ``mean_speed``), the checked quantities, and ``failed``
    / ``error`` (the reasons) by the module docstring's rules."""
    w = np.asarray(robot.feedback_weights, dtype=float)
    n = max(1, int(round(1.0 / (robot.frequency * robot.sample_period))))
    k = len(cl.com) // n
    pos = cl.com[:k * n].reshape(k, n, 3).mean(axis=1)
    com_speed = (np.linalg.norm(np.diff(pos, axis=0), axis=1) * robot.frequency
                 if k > 1 else np.zeros(1))
    span = float(np.ptp(robot.pattern.nodes, axis=0).max())
    u = np.tanh(np.array([robot.actuator_controls(z) for z in cl.outputs])) * w
    cmd_rate = float(np.abs(np.diff(u, axis=0)).max() / robot.sample_period)
    up = mean_normal_z(robot.sim.node_positions(), robot.pattern.faces)
    out = {"speed": report["mean_speed"], "displacement": report["displacement"],
           "frequency": robot.frequency, "feedback_weights": w.tolist(),
           "max_fold_rate": limit, "closed_loop_fold_rate": cmd_rate,
           "max_com_speed": float(com_speed.max()), "unphysical_speed_flag": limit * span,
           "normal_z_end": up, "mse_phase_aligned": report["mse_phase_aligned"],
           "train_mse": report["train_mse"],
           "heading_change_deg": report["heading_change_deg"]}
    why = []
    if not np.isfinite(report["mean_speed"]):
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


def evaluate_robot(run, design: dict, seed: int) -> dict:
    """``run(design, seed)`` -> record, on one BLAS thread, never raising: an exception
    (a design that cannot be built, a divergence) is a failed evaluation. Adds
    ``fitness`` (-speed in mm/s, or :data:`FAILED_FITNESS`) and ``wall_seconds``."""
    from threadpoolctl import threadpool_limits

    import origami_mj  # noqa: F401  (registers the plugin in a worker process)

    t0 = time.perf_counter()
    rec = {"speed": None, "failed": True, "error": None, "mse": None}
    try:
        with threadpool_limits(limits=1):
            rec.update(run(design, seed))
    except Exception as exc:
        rec["error"] = f"{type(exc).__name__}: {exc}"
        rec["failed"] = True
    rec["fitness"] = FAILED_FITNESS if rec["failed"] else -1e3 * rec["speed"]
    rec["wall_seconds"] = time.perf_counter() - t0
    return rec
