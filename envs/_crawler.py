"""What the one-actuator crawler environments share: stepping a ramped length command,
the forward-speed reward, divergence handling and rendering. A subclass supplies the
model (``self.model``, ``self.data``), ``self.initial_length`` (m) and the accessors
``_lengths()``, ``_tail_x()`` and ``_obs()``.
"""

from __future__ import annotations

import gymnasium as gym
import mujoco
import numpy as np
from gymnasium import spaces

from origami_mj.simulation import numerical_warnings


class OneActuatorCrawlerEnv(gym.Env):
    metadata = {"render_modes": ["rgb_array"], "render_fps": 25}
    obs_dim = 0
    track_body: str | None = None

    def _setup(self, frame_skip, episode_seconds, min_length, max_length,
               forward_reward_weight, ctrl_cost_weight, render_mode, width, height,
               camera_config=None):
        if int(frame_skip) != frame_skip or frame_skip < 1:
            raise ValueError(f"frame_skip={frame_skip!r} is invalid: must be an integer >= 1")
        if not 0 < min_length < max_length:
            raise ValueError(f"min_length={min_length!r} is invalid: must be in "
                             f"(0, max_length={max_length!r})")
        if not episode_seconds > 0:
            raise ValueError(f"episode_seconds={episode_seconds!r} is invalid: must be > 0")
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode={render_mode!r} is invalid: must be None or 'rgb_array'")
        self.frame_skip = int(frame_skip)
        self.dt = self.frame_skip * self.model.opt.timestep
        self.n_steps = int(round(episode_seconds / self.dt))
        self.forward_reward_weight = float(forward_reward_weight)
        self.ctrl_cost_weight = float(ctrl_cost_weight)
        self.action_space = spaces.Box(min_length, max_length, (1,), dtype=np.float64)
        self.observation_space = spaces.Box(-np.inf, np.inf, (self.obs_dim,), dtype=np.float64)
        self.render_mode = render_mode
        self.width, self.height = int(width), int(height)
        self.camera_config = dict(camera_config or {})
        self._renderer = None
        self._k = 0
        self._prev = self.initial_length

    def _head_x(self) -> float:
        return float(self._tail_x() + self._lengths().sum())

    def _positions(self) -> dict:
        return {"head_x": self._head_x(), "tail_x": float(self._tail_x())}

    def _perturb(self) -> None:
        """Reset noise hook (subclasses may randomise the start)."""

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        mujoco.mj_resetData(self.model, self.data)
        self._perturb()
        mujoco.mj_forward(self.model, self.data)
        self._k = 0
        self._prev = self.initial_length
        return self._obs(), self._positions()

    def _ramp_to(self, target: float, start: float) -> None:
        """The actuator moves linearly from the previous to the new command over the env
        step (a motor of finite speed): a staircase command would jerk the anchors."""
        n = self.frame_skip
        for i in range(n):
            self.data.ctrl[0] = start + (target - start) * (i + 0.5) / n
            mujoco.mj_step(self.model, self.data)

    def step(self, action):
        a = float(np.clip(np.asarray(action, dtype=np.float64).reshape(-1)[0],
                          self.action_space.low[0], self.action_space.high[0]))
        head0 = self._head_x()
        self._ramp_to(a - self.initial_length, self._prev - self.initial_length)
        info = {}
        terminated = bool(numerical_warnings(self.data)
                          or not np.all(np.isfinite(self.data.qpos)))
        if terminated:
            info["diverged"] = "non-finite state or MuJoCo numerical warning; reduce the timestep"
        forward = self.forward_reward_weight * (self._head_x() - head0) / self.dt
        ctrl = -self.ctrl_cost_weight * (a - self._prev) ** 2 / self.dt
        self._prev = a
        self._k += 1
        info.update({"reward_forward": forward, "reward_ctrl": ctrl, **self._positions()})
        truncated = self._k >= self.n_steps and not terminated
        obs = self._obs() if not terminated else np.zeros(self.obs_dim)
        return obs, forward + ctrl, terminated, truncated, info

    def render(self):
        if self.render_mode != "rgb_array":
            return None
        if self._renderer is None:
            # a scene may draw from a twin with the same qpos layout (drawing-only parts)
            self._render_model = getattr(self, "render_model", None) or self.model
            self._render_data = (self.data if self._render_model is self.model
                                 else mujoco.MjData(self._render_model))
            self._renderer = mujoco.Renderer(self._render_model, self.height, self.width)
            self._camera = mujoco.MjvCamera()
            mujoco.mjv_defaultFreeCamera(self._render_model, self._camera)
            for k, v in self.camera_config.items():
                setattr(self._camera, k, v)
        rm, rd = self._render_model, self._render_data
        if rd is not self.data:
            rd.qpos[:] = self.data.qpos
            mujoco.mj_kinematics(rm, rd)
        if self.track_body:
            self._camera.lookat[:] = rd.xpos[rm.body(self.track_body).id]
        self._renderer.update_scene(rd, camera=self._camera)
        return self._renderer.render().copy()

    def close(self):
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
