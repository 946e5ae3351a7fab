"""What the one-actuator crawler environments share: the length servo (a speed- and
force-limited motor, :class:`~origami_mj.envs._actuation.LengthServo`), the forward-speed
reward, action checks and divergence handling (rendering: :class:`~origami_mj.envs._base.OrigamiEnv`). A subclass supplies the model
(``self.model``, ``self.data``), ``self.initial_length`` (m) and where its state is read:
``_length0`` (the segments' rest lengths, m), ``_length_q`` (the qpos addresses of their
slide joints; a segment's length is the sum), ``_tail_q`` (the qpos address of the
tail's x), ``_length_v`` (the dof addresses of the length rates) and ``_touch_groups``
(per touch entry of the observation, the sensordata addresses it sums). The step is
batched over worlds (a single env is a batch of one): every quantity is one numpy call
on the worlds' gathered ``qpos``, ``qvel`` and ``sensordata``.

One env step: the action (a total length, m) is checked against the box (NaN or a wrong
shape raise ``ValueError``; +-inf and other values outside are clipped to it); the
servo's setpoint moves toward it at no more than ``max_speed`` m/s, updated every physics
step; MuJoCo's ``forcerange`` caps the actuator's force at ``max_force`` N. The physics
is stepped in C (:mod:`origami_mj.envs._native`), the same path the vector
env uses. ``info["unphysical_speed"]`` is True when the head's mean speed over the last
``speed_window`` s (default 1 s) exceeds ``speed_flag_factor * max_speed``: with one end
anchored the head moves at most at the actuator's speed plus one snap-through jump (a few
mm in ~40 ms, real physics, which a window of 1 s averages out), so faster means the body
slid or flew (a simulation artefact or a gait no prototype could walk).
"""

from __future__ import annotations

from collections import deque

import mujoco
import numpy as np
from gymnasium import spaces

from origami_mj.envs._actuation import LengthServo, slew
from origami_mj.envs._base import OrigamiEnv
from origami_mj.envs._info_columns import InfoColumns
from origami_mj.simulation.world_states import gather
from origami_mj.envs._native import UNHEALTHY
from origami_mj.envs._world_rows import WorldRow
from origami_mj.validation import check_count, check_positive, check_real


class OneActuatorCrawlerEnv(OrigamiEnv):
    """The base of the one-actuator crawler envs (see the module docstring)."""

    metadata = {"render_modes": ["rgb_array", "human"], "render_fps": 25}
    # the last commanded length (m) and the servo's setpoint (its length offset from
    # initial_length, m), per world (rows a vector env's worlds share, see
    # envs/_world_rows.py)
    _prev = WorldRow()
    _setpoint = WorldRow()
    obs_dim = 0
    track_body: str | None = None

    def _setup(self, *, frame_skip, min_length, max_length,
               forward_reward_weight, ctrl_cost_weight, render_mode, width, height,
               camera_config=None, max_speed=0.024, max_force=5.0,
               speed_flag_factor=2.0, speed_window=1.0):
        """Check and keep the crawler env's arguments (after the subclass built its model)."""
        self._init_common(render_mode=render_mode,
                          width=width, height=height, camera_config=camera_config,
                          forward_reward_weight=forward_reward_weight,
                          ctrl_cost_weight=ctrl_cost_weight)
        self.frame_skip = check_count("frame_skip", frame_skip, 1)
        check_positive("max_length", max_length, unit="m")
        check_real("min_length", min_length, 0.0, max_length, lo_open=True, hi_open=True,
                   unit="m (0 < min_length < max_length)")
        self.servo = LengthServo(check_positive("max_speed", max_speed, unit="m/s"),
                                 check_positive("max_force", max_force, unit="N"))
        self.servo.apply_to(self.model)
        self.speed_flag = check_positive("speed_flag_factor", speed_flag_factor) * self.servo.max_speed
        check_positive("speed_window", speed_window, unit="s")
        self.dt = self.frame_skip * self.model.opt.timestep
        self._window = int(max(1.0, round(speed_window / self.dt)))
        self._hist = deque(maxlen=self._window + 1)
        self.action_space = spaces.Box(min_length, max_length, (1,), dtype=np.float64)
        self.observation_space = spaces.Box(-np.inf, np.inf, (self.obs_dim,), dtype=np.float64)
        self._prev = self.initial_length
        self._setpoint = 0.0  # the servo's length offset from initial_length, m

    def _world(self):
        return self.model, self.data

    # -- the state, read for a batch of worlds ----------------------------------------
    @staticmethod
    def _head_tail_batch(envs, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(head x, tail x) of the worlds, m, from their qpos rows ``q`` (n, nq)."""
        e0 = envs[0]
        tail = q[:, e0._tail_q]
        return tail + (e0._length0 + q[:, e0._length_q]).sum(axis=1), tail

    @classmethod
    def _obs_batch(cls, envs, q=None, step=None) -> np.ndarray:
        """(n, obs_dim) observations: segment lengths (m), their rates (m/s), touch
        (``q``: the worlds' qpos rows, if at hand; ``step``: the step of all of them)."""
        e0 = envs[0]
        if step is None:
            datas = [e.data for e in envs]
            sens, qvel = gather(datas, "sensordata"), gather(datas, "qvel")
            q = gather(datas, "qpos") if q is None else q
        else:
            sens, qvel = step.field("sensordata"), step.field("qvel")
            q = step.field("qpos") if q is None else q
        touch = [sens[:, g].sum(axis=1) for g in e0._touch_groups]
        return np.concatenate([e0._length0 + q[:, e0._length_q], qvel[:, e0._length_v],
                               np.stack(touch, axis=1)], axis=1).astype(np.float64)

    def _lengths(self) -> np.ndarray:
        """The segments' lengths, m."""
        return self._length0 + self.data.qpos[self._length_q]

    def _tail_x(self) -> float:
        return float(self.data.qpos[self._tail_q])

    def _head_x(self) -> float:
        return float(self._head_tail_batch([self], self.data.qpos[None])[0][0])

    def _positions(self) -> dict:
        head, tail = self._head_tail_batch([self], self.data.qpos[None])
        return {"head_x": float(head[0]), "tail_x": float(tail[0])}

    def _obs(self) -> np.ndarray:
        return self._obs_batch([self])[0]

    def _perturb(self) -> None:
        """Reset noise hook (subclasses may randomise the start)."""

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        mujoco.mj_resetData(self.model, self.data)
        self._perturb()
        mujoco.mj_forward(self.model, self.data)
        self._prev = self.initial_length
        self._setpoint = 0.0
        self._hist.clear()
        self._hist.append(self._head_x())
        return self._obs(), self._positions()

    # -- the step, batched over worlds (a single env is a batch of one) -----------------
    def step_fields(self) -> tuple:
        return (("qpos", 0, None), ("qvel", 0, None), ("sensordata", 0, None))

    @classmethod
    def _prepare_batch(cls, envs, step) -> None:
        step.head0, _ = cls._head_tail_batch(envs, gather(step.datas, "qpos"))

    @classmethod
    def _chunk_control_batch(cls, envs, run, j: int, step) -> np.ndarray:
        e0 = envs[0]
        sel = None if len(run) == len(envs) else run
        rows = step.rows("_setpoint")
        # the servo's setpoint toward each command at max_speed, every physics step
        sp = slew(rows.get(sel), step.actions[run, 0] - e0.initial_length,
                  e0.servo.max_speed * e0.model.opt.timestep, e0.frame_skip)  # (steps, n)
        rows.set(sp[-1], sel)
        return np.ascontiguousarray(sp.T)[:, :, None]

    @classmethod
    def _finish_batch(cls, envs, step):
        e0 = envs[0]
        n = len(envs)
        q = step.field("qpos")
        head, tail = cls._head_tail_batch(envs, q)
        ok = step.ok
        a = step.actions[:, 0]
        forward = np.where(ok, (head - step.head0) / e0.dt, 0.0)
        window = np.empty(n)
        for i, e in enumerate(envs):
            if ok[i]:
                e._hist.append(float(head[i]))
            h = e._hist
            window[i] = (h[-1] - h[0]) / (e.dt * max(1, len(h) - 1))
        info = InfoColumns(n)
        why = np.full(n, None, dtype=object)
        why[~ok] = UNHEALTHY
        info.add("diverged", why, mask=~ok)
        info.add("head_speed", forward)
        info.add("window_speed", window)
        info.add("unphysical_speed", np.abs(window) > e0.speed_flag)
        forward = forward * e0.forward_reward_weight
        prevs = step.rows("_prev")
        ctrl = -e0.ctrl_cost_weight * (a - prevs.get()) ** 2 / e0.dt
        prevs.set(a)
        info.add("reward_forward", forward)
        info.add("reward_ctrl", ctrl)
        info.add("setpoint_length", step.rows("_setpoint").get() + e0.initial_length)
        info.add("head_x", head)
        info.add("tail_x", tail)
        terminated = ~ok
        obs = np.zeros((n, e0.obs_dim))
        if ok.any():
            if ok.all():
                obs[:] = cls._obs_batch(envs, q, step)
            else:
                obs[ok] = cls._obs_batch([e for e, o in zip(envs, ok) if o], q[ok])
        return obs, forward + ctrl, terminated, info

    def _frame_renderer(self):
        from origami_mj.rendering.model_frames import ModelFrameRenderer

        # a scene may draw from a twin with the same qpos layout (drawing-only parts)
        return ModelFrameRenderer(self.model, self.width, self.height, self.camera_config,
                                  render_model=getattr(self, "render_model", None),
                                  track_body=self.track_body)
