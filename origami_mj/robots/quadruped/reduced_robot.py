"""The reduced quadruped as a robot: its gaits' commands, teacher-forced runs and readouts.

:class:`ReducedQuadruped` drives :mod:`~origami_mj.robots.quadruped.reduced_model`'s
MuJoCo model with the walking design's channels (four swing, four lift; the gait signals of
Eqs. 5.21-5.23 and :func:`~origami_mj.robots.quadruped.gaits.lift_signals`), each command
z becoming the rest-angle offset u = W tanh(z) (rad) that the lattice's channel would get,
and u the actuators' set-points through :func:`~origami_mj.robots.quadruped.reduced_model.
setpoint_matrix`. Samples every 10 ms, as the lattice robot's.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from origami_mj.validation import check_count, check_finite_array

from .designs import DESIGNS
from .gaits import GAITS, gait_signals, lift_signals
from .reduced_model import REDUCED_PARAMS, ReducedParams, build, setpoint_matrix, yaw

__all__ = ["ReducedQuadruped", "ReducedRun"]


@dataclass
class ReducedRun:
    """Samples of a run, at each sample's end (SI, rad)."""

    time: np.ndarray     # (T,) s
    com: np.ndarray      # (T, 3) centre of mass, m
    heading: np.ndarray  # (T,) yaw of the body, rad, unwrapped
    qpos: np.ndarray     # (T, nq)
    qvel: np.ndarray     # (T, nv)
    command: np.ndarray  # (T, 8) u = W tanh(z), rad


class ReducedQuadruped:
    """The reduced quadruped with the walking design's gait channels.

    Args:
        gait: 'walk', 'trot' or 'bound' (the signals :meth:`targets` returns).
        params: :class:`~origami_mj.robots.quadruped.reduced_model.ReducedParams`
            (default: the calibrated :data:`REDUCED_PARAMS`).
        friction: Coulomb coefficient of the feet (and body) on the ground, >= 0.
        timestep: s, a whole fraction of the 10 ms sample period.
        integrator: 'implicitfast' (default), 'implicit' or 'Euler'.
    """

    travel_axis = 0
    sample_period = 0.01

    def __init__(self, gait: str = "trot", params: ReducedParams | None = None,
                 friction: float = 0.4, timestep: float = 2e-3,
                 integrator: str = "implicitfast"):
        if gait not in GAITS:
            raise ValueError(f"gait={gait!r} is invalid: must be one of {tuple(GAITS)}")
        walking = DESIGNS["walking"]
        self.gait = gait
        self.params = REDUCED_PARAMS if params is None else params
        self.frequency = float(walking["frequency"])
        self.lift_phase = float(walking["lift_phase"])
        self.feedback_weights = np.array([walking["feedback_weights"]] * 4
                                         + [walking["lift_weight"]] * 4, dtype=float)
        self.n_channels = 8
        self.friction = float(friction)
        self.model, self.data = build(self.params, friction=friction, timestep=timestep,
                                      integrator=integrator)
        sps = self.sample_period / timestep
        if abs(sps - round(sps)) > 1e-9:
            raise ValueError(f"timestep={timestep!r} is invalid: must divide the "
                             f"{self.sample_period} s sample period")
        self.steps_per_sample = int(round(sps))
        self.setpoints = setpoint_matrix(self.params)
        self._torso = self.model.body("torso").id
        self.body_length = 0.0342  # m, the lattice robot's extent along x (its body_length)
        self.reset()

    def reset(self) -> None:
        """Rest: standing, zero commands, t = 0."""
        mujoco.mj_resetData(self.model, self.data)
        mujoco.mj_forward(self.model, self.data)

    def targets(self, t, gait: str | None = None) -> np.ndarray:
        """(T, 8) teacher signals z at times ``t`` (s): the swing signals, then the lift's."""
        gait = gait or self.gait
        return np.hstack([gait_signals(gait, t, self.frequency),
                          lift_signals(gait, t, self.frequency, self.lift_phase)])

    def command(self, z) -> np.ndarray:
        """(8,) or (T, 8) rest-angle offsets u = W tanh(z), rad."""
        return self.feedback_weights * np.tanh(np.asarray(z, dtype=float))

    def apply(self, u) -> None:
        """Set the actuators' set-points from the channels' rest-angle offsets u (rad)."""
        self.data.ctrl[:] = self.setpoints @ u

    def com(self) -> np.ndarray:
        """Centre of mass of the whole robot, m."""
        return self.data.subtree_com[self._torso].copy()

    def heading(self) -> float:
        """Yaw of the body (rad, counter-clockwise from +x)."""
        return yaw(self.data.xquat[self._torso])

    def upright(self) -> float:
        """z of the body's up axis (1 upright, < 0 flipped)."""
        return float(self.data.xmat[self._torso][8])

    def run(self, n: int, targets) -> ReducedRun:
        """``n`` teacher-forced samples (``targets``: (n, 8) signals z) from the current
        state; the state is recorded at each sample's end."""
        n = check_count("n", n, minimum=1)
        z = check_finite_array("targets", targets, shape=(n, 8))
        m, d = self.model, self.data
        u = self.command(z)
        ctrl = u @ self.setpoints.T
        T = np.empty(n)
        com = np.empty((n, 3))
        head = np.empty(n)
        qpos = np.empty((n, m.nq))
        qvel = np.empty((n, m.nv))
        sps = self.steps_per_sample
        for j in range(n):
            d.ctrl[:] = ctrl[j]
            mujoco.mj_step(m, d, nstep=sps)
            T[j] = d.time
            com[j] = d.subtree_com[self._torso]
            head[j] = yaw(d.xquat[self._torso])
            qpos[j] = d.qpos
            qvel[j] = d.qvel
        if not (np.all(np.isfinite(qpos)) and np.all(np.isfinite(qvel))):
            raise FloatingPointError("the reduced quadruped's state is not finite: reduce "
                                     "the timestep or stiffen nothing further")
        return ReducedRun(T, com, np.unwrap(head), qpos, qvel, u)


def gait_outcome(com, heading, sample_period: float, frequency: float = 1.5) -> dict:
    """The measures the calibration matches to the lattice's, from a run's samples: the
    speed along +x over the last two thirds (m/s) and the heading change (deg): the mean
    heading over the last gait period minus the first sample's. The body yaws back and
    forth within a cycle (the lattice's trot by +-3.3 deg), so the last sample's heading
    (``heading_end_deg``) says as much about the phase at which the run stops as about
    where the robot is going."""
    n = len(com)
    k = n // 3
    v = (com[-1, 0] - com[k, 0]) / ((n - 1 - k) * sample_period)
    period = max(1, int(round(1.0 / (frequency * sample_period))))
    mean_end = float(np.mean(heading[-period:]))
    return {"speed": float(v), "heading_change_deg": math.degrees(mean_end - heading[0]),
            "heading_end_deg": math.degrees(heading[-1] - heading[0])}
