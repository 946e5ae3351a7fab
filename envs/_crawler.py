"""What the one-actuator crawler environments share: the length servo (a speed- and
force-limited motor, :class:`~origami_mj.envs._actuation.LengthServo`), the forward-speed
reward, action checks, divergence handling and rendering. A subclass supplies the model
(``self.model``, ``self.data``), ``self.initial_length`` (m) and the accessors
``_lengths()``, ``_tail_x()`` and ``_obs()``.

One env step: the action (a total length, m) is checked against the box (NaN or a wrong
shape raise ``ValueError``; +-inf and other values outside are clipped to it); the
servo's setpoint moves toward it at no more than ``max_speed`` m/s, updated every physics
step; MuJoCo's ``forcerange`` caps the actuator's force at ``max_force`` N. The physics
runs through ``mujoco.rollout`` (:mod:`origami_mj.envs._native`), the same path the vector
env uses. ``info["unphysical_speed"]`` is True when the head's mean speed over the last
``speed_window`` s (default 1 s) exceeds ``speed_flag_factor * max_speed``: with one end
anchored the head moves at most at the actuator's speed plus one snap-through jump (a few
mm in ~40 ms, real physics, which a window of 1 s averages out), so faster means the body
slid or flew (a simulation artefact or a gait no prototype could walk).
"""

from __future__ import annotations

import gymnasium as gym
import mujoco
import numpy as np
from collections import deque

from gymnasium import spaces

from origami_mj.envs._actuation import LengthServo, check_action
from origami_mj.envs._native import NativeStepping


class OneActuatorCrawlerEnv(NativeStepping, gym.Env):
    metadata = {"render_modes": ["rgb_array"], "render_fps": 25}
    obs_dim = 0
    track_body: str | None = None

    def _setup(self, frame_skip, episode_seconds, min_length, max_length,
               forward_reward_weight, ctrl_cost_weight, render_mode, width, height,
               camera_config=None, max_speed=0.024, max_force=5.0,
               speed_flag_factor=2.0, speed_window=1.0):
        if int(frame_skip) != frame_skip or frame_skip < 1:
            raise ValueError(f"frame_skip={frame_skip!r} is invalid: must be an integer >= 1")
        if not 0 < min_length < max_length:
            raise ValueError(f"min_length={min_length!r} is invalid: must be in "
                             f"(0, max_length={max_length!r})")
        if not episode_seconds > 0:
            raise ValueError(f"episode_seconds={episode_seconds!r} is invalid: must be > 0")
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode={render_mode!r} is invalid: must be None or 'rgb_array'")
        if not (np.isfinite(speed_flag_factor) and speed_flag_factor > 0):
            raise ValueError(f"speed_flag_factor={speed_flag_factor!r} is invalid: must be > 0")
        self.servo = LengthServo(float(max_speed), float(max_force))
        self.servo.apply_to(self.model)
        self.speed_flag = float(speed_flag_factor) * self.servo.max_speed
        if not (np.isfinite(speed_window) and speed_window > 0):
            raise ValueError(f"speed_window={speed_window!r} is invalid: must be > 0 s")
        self.frame_skip = int(frame_skip)
        self.dt = self.frame_skip * self.model.opt.timestep
        self.n_steps = int(round(episode_seconds / self.dt))
        self._window = max(1, int(round(speed_window / self.dt)))
        self._hist = deque(maxlen=self._window + 1)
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
        self._setpoint = 0.0  # the servo's length offset from initial_length, m

    def _world(self):
        return self.model, self.data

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
        self._setpoint = 0.0
        self._hist.clear()
        self._hist.append(self._head_x())
        return self._obs(), self._positions()

    def step(self, action):
        return self._native_step(action)

    def _prepare(self, action) -> None:
        self._a = float(check_action(action, self.action_space)[0])
        self._head0 = self._head_x()

    def _chunk_control(self, j: int) -> np.ndarray:
        sp = self.servo.setpoints(self._setpoint, self._a - self.initial_length,
                                  self.frame_skip, self.model.opt.timestep)
        self._setpoint = float(sp[-1])
        return sp.reshape(-1, 1)

    def _after_chunk(self, j: int, ok: bool) -> None:
        self._ok = ok

    def _finish(self):
        a = self._a
        info = {}
        terminated = not self._ok
        if terminated:
            info["diverged"] = ("non-finite state or MuJoCo auto-reset after a numerical "
                                "warning; reduce the timestep")
            forward = 0.0
        else:
            forward = (self._head_x() - self._head0) / self.dt
            self._hist.append(self._head_x())
        window = (self._hist[-1] - self._hist[0]) / (self.dt * max(1, len(self._hist) - 1))
        info["head_speed"] = forward
        info["window_speed"] = float(window)
        info["unphysical_speed"] = bool(abs(window) > self.speed_flag)
        forward *= self.forward_reward_weight
        ctrl = -self.ctrl_cost_weight * (a - self._prev) ** 2 / self.dt
        self._prev = a
        self._k += 1
        info.update({"reward_forward": forward, "reward_ctrl": ctrl,
                     "setpoint_length": self._setpoint + self.initial_length,
                     **self._positions()})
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
        stepper = getattr(self, "_own_stepper", None)
        if stepper is not None:
            stepper.close()
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
