"""The quadruped env on the reduced model: ``OrigamiQuadruped-v0`` with ``model="reduced"``.

:class:`ReducedQuadrupedEnv` is the walking task of :mod:`origami_mj.envs.quadruped` on
:class:`~origami_mj.robots.quadruped.reduced_robot.ReducedQuadruped` (a rigid body on four
two-joint legs, MuJoCo-native elements only, 2 ms implicitfast steps) instead of the
arc-Miura lattice. The same action (8 feedback signals z, their rest-angle offsets
W tanh(z) rate-limited per 10 ms sample, held for ``frame_skip`` samples), the same reward
(forward speed of the centre of mass times ``forward_reward_weight``, minus
``ctrl_cost_weight |a|^2``, a fall forfeiting the episode's progress) and the same ends
(flipped, fell past ``fall_tilt``, diverged) as the lattice env.

## Observation Space
``observation='creases'`` (default): the lattice env's layout without anchors, shape
(257,): 253 crease-angle changes *estimated* by the fitted linear map of
:mod:`~origami_mj.robots.quadruped.reduced_creases` (the reduced model has no creases),
the centre of mass's velocity (3, m/s) and the z of the body's up axis (1 upright, < 0
flipped). ``observation='state'``: the reduced state itself, shape (39,): the body's
height (m) and quaternion (4), the 8 joint positions (rad, m), the body's velocity (6) and
the 8 joint rates, the centre of mass's velocity (3), the 8 rest-angle offsets in force
(rad) and the up axis's z. ``phase_observation=True`` appends sin, cos of the gait clock.

## Starting State
The model standing at rest (zero commands, t = 0). With ``reset_noise_scale`` s > 0 (m, at
most 1 mm) each knee is displaced by U(-s, s) m and each hip by U(-10 s, 10 s) rad from the
env's ``np_random``, and the body is lifted by s so that no foot starts in the ground.

## Episode End
Terminated on a flip, a fall or a diverged simulation (``info["terminated_by"]``); never
truncated by the env itself: ``gymnasium.make`` adds the registered ``TimeLimit``.
"""

from __future__ import annotations

import gymnasium as gym
import mujoco
import numpy as np
from gymnasium import spaces
from gymnasium.utils import EzPickle

from origami_mj.envs._actuation import FoldRateLimit, check_action, gait_fold_rate
from origami_mj.envs._base import MODEL_CAMERA, camera_config
from origami_mj.robots.quadruped.reduced_creases import CreaseMap, reduced_features
from origami_mj.robots.quadruped.reduced_robot import ReducedQuadruped
from origami_mj.simulation import numerical_warnings
from origami_mj.validation import (MAX_FRAME, check_count, check_positive, check_real,
                                   require)

__all__ = ["ReducedQuadrupedEnv"]

#: the lattice robot's largest span (its width along y), m: the unphysical-speed flag's
LATTICE_SPAN = 0.143


class ReducedQuadrupedEnv(gym.Env, EzPickle):
    """Walk forward (+x) with the reduced quadruped (see the module docstring)."""

    metadata = {"render_modes": ["rgb_array", "human"], "render_fps": 20}

    def __init__(self, *, frame_skip: int = 5, action_limit: float = 2.0,
                 forward_reward_weight: float = 1000.0, ctrl_cost_weight: float = 0.01,
                 reset_noise_scale: float = 0.0, render_mode: str | None = None,
                 width: int = 480, height: int = 360, default_camera_config: dict | None = None,
                 max_fold_rate: float | None = None, phase_observation: bool = False,
                 fall_tilt: float = 0.5, fall_forfeits_progress: bool = True,
                 observation: str = "creases", gait: str = "trot", friction: float = 0.4,
                 timestep: float = 2e-3, integrator: str = "implicitfast", params=None):
        EzPickle.__init__(self, frame_skip=frame_skip, action_limit=action_limit,
                          forward_reward_weight=forward_reward_weight,
                          ctrl_cost_weight=ctrl_cost_weight, reset_noise_scale=reset_noise_scale,
                          render_mode=render_mode, width=width, height=height,
                          default_camera_config=default_camera_config,
                          max_fold_rate=max_fold_rate, phase_observation=phase_observation,
                          fall_tilt=fall_tilt, fall_forfeits_progress=fall_forfeits_progress,
                          observation=observation, gait=gait, friction=friction,
                          timestep=timestep, integrator=integrator, params=params)
        self.robot = r = ReducedQuadruped(gait, params=params, friction=friction,
                                          timestep=timestep, integrator=integrator)
        self.model, self.data = r.model, r.data
        self.frame_skip = check_count("frame_skip", frame_skip, 1)
        check_real("action_limit", action_limit, 0.0, 100.0, lo_open=True)
        self.forward_reward_weight = check_real("forward_reward_weight", forward_reward_weight)
        self.ctrl_cost_weight = check_real("ctrl_cost_weight", ctrl_cost_weight)
        self.reset_noise_scale = check_real("reset_noise_scale", reset_noise_scale, 0.0, 1e-3,
                                            unit="m")
        require(render_mode is None or render_mode in self.metadata["render_modes"],
                "render_mode", render_mode, f"None or one of {self.metadata['render_modes']}")
        self.render_mode = render_mode
        self.width = check_count("width", width, 1, MAX_FRAME)
        self.height = check_count("height", height, 1, MAX_FRAME)
        self.camera_config = camera_config({"azimuth": 150.0, "elevation": -20.0,
                                            "distance": 0.3}, default_camera_config,
                                           MODEL_CAMERA)
        require(observation in ("creases", "state"), "observation", observation,
                "'creases' (the lattice's crease angles, estimated) or 'state'")
        self.observation = observation
        self._creases = CreaseMap.load() if observation == "creases" else None
        self.phase_observation = bool(phase_observation)
        check_real("fall_tilt", fall_tilt, 0.0, 0.5 * np.pi, lo_open=True, unit="rad")
        self._fall_cos = float(np.cos(fall_tilt)) if fall_tilt < 0.5 * np.pi else 0.0
        self.fall_forfeits_progress = bool(fall_forfeits_progress)
        W = r.feedback_weights
        self.gait_fold_rate = gait_fold_rate(r.targets, W, 1.0 / r.frequency)
        if max_fold_rate is None:
            max_fold_rate = 2.0 * self.gait_fold_rate
        self.fold_limit = FoldRateLimit(check_positive("max_fold_rate", max_fold_rate,
                                                       unit="rad/s"))
        self._max_step = self.fold_limit.max_step(W, r.sample_period)
        self.dt = self.frame_skip * r.sample_period
        self.metadata = dict(self.metadata, render_fps=max(1, int(round(1.0 / self.dt))))
        self.speed_flag = float(self.fold_limit.max_rate * LATTICE_SPAN)
        self.action_space = spaces.Box(-float(action_limit), float(action_limit), (8,),
                                       dtype=np.float64)
        n = (self._creases.n_creases + 4) if self._creases is not None else 39
        self.obs_dim = n + (2 if self.phase_observation else 0)
        self.observation_space = spaces.Box(-np.inf, np.inf, (self.obs_dim,), dtype=np.float64)
        self._torso = r.model.body("torso").id
        self._u = np.zeros(8)  # the rate limiter's state: tanh-space set-points
        self._gained = 0.0
        self._renderer = self._viewer = None

    # -- the state's readouts ----------------------------------------------------------
    def _com_velocity(self) -> np.ndarray:
        mujoco.mj_subtreeVel(self.model, self.data)
        return self.data.subtree_linvel[self._torso].copy()

    def _obs(self) -> np.ndarray:
        d = self.data
        u = self.robot.feedback_weights * self._u
        v = self._com_velocity()
        up = self.robot.upright()
        if self._creases is not None:
            phi = self._creases.predict(reduced_features(d.qpos, d.qvel, u))[0]
            parts = [phi, v, [up]]
        else:
            parts = [d.qpos[2:], d.qvel, v, u, [up]]
        if self.phase_observation:
            w = 2.0 * np.pi * self.robot.frequency * d.time
            parts.append([np.sin(w), np.cos(w)])
        return np.concatenate(parts).astype(np.float64)

    def teacher_action(self) -> np.ndarray:
        """The gait signals at the current time (teacher forcing)."""
        return self.robot.targets([self.data.time])[0]

    # -- the episode ---------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        r = self.robot
        r.reset()
        if self.reset_noise_scale > 0:
            s = self.reset_noise_scale
            self.data.qpos[7:] += self.np_random.uniform(-s, s, 8) * np.tile([10.0, 1.0], 4)
            self.data.qpos[2] += s  # lift the body by the noise, so no foot starts in the ground
        mujoco.mj_forward(self.model, self.data)
        self._u = np.zeros(8)
        self._gained = 0.0
        return self._obs(), {"com": r.com().tolist()}

    def step(self, action):
        a = check_action(action, self.action_space)
        r, m, d = self.robot, self.model, self.data
        target = np.tanh(a)
        c0 = r.com()
        W = r.feedback_weights
        for _ in range(self.frame_skip):
            self._u = self._u + np.clip(target - self._u, -self._max_step, self._max_step)
            d.ctrl[:] = r.setpoints @ (W * self._u)
            mujoco.mj_step(m, d, nstep=r.steps_per_sample)
        ctrl = -self.ctrl_cost_weight * float(a @ a)
        info = {"reward_ctrl": ctrl}
        if (not np.all(np.isfinite(d.qpos)) or not np.all(np.isfinite(d.qvel))
                or numerical_warnings(d)):
            info.update(terminated_by="diverged", diverged="MuJoCo numerical warning or a "
                        "non-finite state (the state blew up); reduce the timestep",
                        reward_forward=0.0, reward_fall=0.0)
            return np.zeros(self.obs_dim), ctrl, True, False, info
        c1 = r.com()
        forward = self.forward_reward_weight * (c1[0] - c0[0]) / self.dt
        speed = float(np.linalg.norm(c1 - c0) / self.dt)
        self._gained += forward
        up = r.upright()
        ended = "flipped" if up < 0 else ("fell" if up < self._fall_cos else None)
        fall = (-max(0.0, self._gained) if ended is not None and self.fall_forfeits_progress
                else 0.0)
        if ended is not None:
            info["terminated_by"] = ended
        info.update(com=c1.tolist(), com_speed=speed, unphysical_speed=speed > self.speed_flag,
                    reward_forward=forward, reward_fall=fall, anchored=0)
        return self._obs(), forward + ctrl + fall, ended is not None, False, info

    # -- rendering -----------------------------------------------------------------------
    def render(self):
        if self.render_mode is None:
            return None
        if self.render_mode == "human":
            from origami_mj.rendering.video import launch_viewer

            if self._viewer is None:
                self._viewer = launch_viewer(self.model, self.data)
            self._viewer.sync()
            return None
        if self._renderer is None:
            from origami_mj.rendering.model_frames import ModelFrameRenderer

            self._renderer = ModelFrameRenderer(self.model, self.width, self.height,
                                                self.camera_config, track_body="torso")
        return self._renderer.render_qpos(self.data.qpos)

    def close(self):
        for name in ("_renderer", "_viewer"):
            thing = getattr(self, name, None)
            if thing is not None:
                thing.close()
                setattr(self, name, None)
