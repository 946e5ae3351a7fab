"""``origami_mj/OrigamiManipulator-v0``: the hanging Miura-strip manipulator (Section 5.6).

The robot is :class:`origami_mj.robots.manipulator.robot.OrigamiManipulator`: a 3 x 9 Miura
strip clamped at its top edge, hanging under gravity, three feedback crease groups, the
end-effector a site ``tip`` at its free lower corner. The agent plays the part of the
readout: its action is what the closed loop would feed back.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np
from gymnasium import spaces

from origami_mj.envs._info_columns import stack
from origami_mj.simulation.simulator import node_positions_of
from origami_mj.envs._reservoir_robot_env import ReservoirRobotEnv
from origami_mj.robots.manipulator.robot import TRAJECTORIES, OrigamiManipulator

TASKS = ("reach", "track")


class OrigamiManipulatorEnv(ReservoirRobotEnv):
    """Move the tip to a point (``task='reach'``) or along a path (``task='track'``).

    ## Action space
    ``Box(-action_limit, action_limit, (3,), float64)``: the feedback signals z of the
    three groups (dimensionless; each group's rest angles become phi0 + W tanh(z), W in
    rad), held for ``frame_skip`` periods of 10 ms; the rest angles move at most
    ``max_fold_rate`` rad/s (default: twice the peak rate of unit harmonic signals at the
    robot's frequency). NaN or a wrong shape raise ``ValueError``.

    ## Observation space
    ``Box(-inf, inf, (N_s + 6,), float64)``:

    | index | meaning | unit |
    |---|---|---|
    | 0 .. N_s-1 | fold-crease angles minus their rest angles | rad |
    | N_s .. N_s+2 | tip position minus the tip's gravity-settled rest position | m |
    | N_s+3 .. N_s+5 | target minus tip | m |

    ## Rewards
    ``reward = -distance_reward_weight * |tip - target| - ctrl_cost_weight * |a|^2``
    (``distance_reward_weight`` in 1/m: 1000 makes 1 mm worth -1 per step); the target
    is ``target`` (reach; default the rest tip moved ``reach_offset`` m along x) or the
    designed path's point at the step's end time (track; :meth:`OrigamiManipulator.
    target_path`, designed at construction, ~10 s). ``info``: ``distance`` (m), ``tip``.

    ## Episode end
    Truncated after ``episode_seconds``; terminated when the simulation diverges
    (``info["terminated_by"] = "diverged"``).

    ## Arguments
    task ('reach' or 'track'), trajectory and size (track: the path, see
    :meth:`OrigamiManipulator.design`), target ((3,) m, reach), reach_offset (m), the
    robot's keywords (seed, grouping, frequency, ...), frame_skip, episode_seconds,
    action_limit, distance_reward_weight, ctrl_cost_weight, reset_noise_scale (m, uniform
    on every free vertex coordinate), max_strain, max_fold_rate, render_mode, width, height.
    """

    def __init__(self, *, task: str = "reach", trajectory: str = "circle",
                 size: float | None = None, target=None, reach_offset: float = 0.002,
                 frame_skip: int = 5, episode_seconds: float = 10.0,
                 action_limit: float = 2.0, distance_reward_weight: float = 1000.0,
                 ctrl_cost_weight: float = 0.01, reset_noise_scale: float = 0.0,
                 max_strain: float = 0.5, default_camera_config: dict | None = None,
                 render_mode: str | None = None, width: int = 480, height: int = 360,
                 max_fold_rate: float | None = None, **robot_kwargs):
        if task not in TASKS:
            raise ValueError(f"task={task!r} is invalid: must be one of {TASKS}")
        if trajectory not in TRAJECTORIES:
            raise ValueError(f"trajectory={trajectory!r} is invalid: must be one of "
                             f"{TRAJECTORIES}")
        self.task = task
        self.robot = OrigamiManipulator(**robot_kwargs)
        r = self.robot
        if task == "track":
            r.design(trajectory, size)
            self.center = r.teacher["center"].copy()
        else:
            r.reset()
            self.center = r.hold(np.zeros(r.n_channels), 20.0)
        if target is None:
            if not (np.isfinite(reach_offset) and abs(reach_offset) <= 0.01):
                raise ValueError(f"reach_offset={reach_offset!r} is invalid: must be "
                                 "within +-0.01 m")
            target = self.center + [float(reach_offset), 0.0, 0.0]
        target = np.asarray(target, dtype=float)
        if target.shape != (3,) or not np.all(np.isfinite(target)):
            raise ValueError(f"target={target!r} is invalid: must be 3 finite values, m")
        self.target = target
        self._setup(frame_skip=frame_skip, episode_seconds=episode_seconds,
                    action_limit=action_limit, ctrl_cost_weight=ctrl_cost_weight,
                    distance_reward_weight=distance_reward_weight,
                    reset_noise_scale=reset_noise_scale, max_strain=max_strain,
                    render_mode=render_mode, width=width, height=height,
                    camera_config={"azimuth": 60.0, "elevation": -15.0,
                                   **(default_camera_config or {})},
                    max_fold_rate=max_fold_rate)
        self.obs_dim = len(r.sensors) + 6
        # the tip's qpos addresses: three in a row for a free node, read as one slice
        q = r.sim._qadr[r.tip_node]
        self._tip_qpos = int(q[0]) if np.all(q == q[0] + np.arange(3)) and q[0] >= 0 else None
        self.observation_space = spaces.Box(-np.inf, np.inf, (self.obs_dim,), dtype=np.float64)

    def _actuator_targets(self, t) -> np.ndarray:
        """Unit harmonic signals, 120 deg apart, at the robot's frequency: the scale of
        the default fold-rate limit (a path's teacher signals stay below it)."""
        w = 2.0 * math.pi * self.robot.frequency
        t = np.asarray(t, dtype=float)
        return np.column_stack([np.sin(w * t + 2 * math.pi * c / 3)
                                for c in range(self.robot.n_channels)])

    def current_target(self, t: float | None = None) -> np.ndarray:
        """The target at time ``t`` (s; default now), m."""
        if self.task == "reach":
            return self.target
        t = float(self.robot.data.time) if t is None else t
        return self.robot.target_path([t])[0]

    def _obs(self) -> np.ndarray:
        r = self.robot
        phi = r.data.sensordata[:len(r.sensors)]
        tip = r.tip_position()
        return np.concatenate([np.asarray(phi) - self._rest, tip - self.center,
                               self.current_target() - tip]).astype(np.float64)

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        self._reset_robot(seed)
        r = self.robot
        mujoco.mj_forward(r.model, r.data)
        return self._obs(), {"tip": r.tip_position().tolist()}

    def step_fields(self) -> tuple:
        a = self._tip_qpos
        return self._health_fields() + ((("qpos", a, a + 3),) if a is not None else ())

    @classmethod
    def _outcome_batch(cls, envs, alive, obs, ended_by, info, step):
        """Observations, the tip's distance to the target and its reward (the shared
        divergence and control-cost parts are :meth:`ReservoirRobotEnv._finish_batch`'s)."""
        n = len(envs)
        dist = np.full(n, np.nan)
        reward = np.zeros(n)
        tip = np.zeros((n, 3))
        if alive.size:
            live = envs if alive.size == n else [envs[i] for i in alive.tolist()]
            e0 = live[0]
            r0 = e0.robot
            # what _obs gives, for all the worlds at once
            datas = step.datas if len(live) == n else [e.robot.data for e in live]
            a = e0._tip_qpos
            if a is not None:  # the tip's rest position plus its qpos (what _obs reads)
                tip[alive] = r0.pattern.nodes[r0.tip_node] + step.field("qpos", a, a + 3)[alive]
            else:
                tip[alive] = node_positions_of([e.robot.sim for e in live], datas,
                                            [r0.tip_node])[:, 0]
            ns = len(r0.sensors)
            phi = step.field("sensordata", 0, ns)[alive]
            # reach: one target for every world (broadcast in the subtraction below)
            target = (e0.target if e0.task == "reach" else
                      stack([e.current_target() for e in live]))
            o = np.concatenate([phi - e0._rest, tip[alive] - e0.center, target - tip[alive]],
                               axis=1)
            obs[alive] = o
            gap = o[:, -3:]
            dist[alive] = np.sqrt(np.einsum("ij,ij->i", gap, gap))
            reward[alive] = -e0.distance_reward_weight * dist[alive]
        has_tip = np.zeros(n, dtype=bool)
        has_tip[alive] = True
        info.add("tip", tip, mask=has_tip, as_list=True)
        info.add("distance", dist)
        info.add("reward_distance", reward)
        return reward, None
