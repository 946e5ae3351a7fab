"""``origami_mj/KreslingCrawler-v0``: the one-actuator multistable Kresling crawler in a pipe.

The robot is :class:`origami_mj.robots.kresling_crawler.KreslingCrawler`'s model: two
bistable generalized Kresling segments (Table 3.1), foldable anchors whose pads reach the
pipe wall below each segment's cut-off length, and one position actuator on the total
length. The agent commands only that total length; which segment moves and where the
robot anchors is the mechanics' business.
"""

from __future__ import annotations

import gymnasium as gym
import mujoco
import numpy as np
from gymnasium import spaces

from origami_mj.mjcf.kresling_module import KreslingModuleSpec, build_kresling_module


class KreslingCrawlerEnv(gym.Env):
    """Crawl forward in a pipe by commanding one total length.

    ## Action space
    The command is reached by a linear ramp over each env step. ``Box(min_length, max_length, (1,), float64)``: the commanded total length of the
    driving module, m (a position actuator tracks it).

    ## Observation space
    ``Box(-inf, inf, (6,), float64)``:

    | index | meaning | unit |
    |---|---|---|
    | 0, 1 | length of Segment I, Segment II | m |
    | 2, 3 | their rates | m/s |
    | 4, 5 | normal force on the tail / head anchor pads (touch sensors) | N |

    ## Rewards
    ``reward = forward_reward_weight * (head_x' - head_x) / dt - ctrl_cost_weight * (a - a_prev)^2 / dt``:
    the head's forward speed along the pipe minus a cost on fast length changes; both
    terms are in ``info`` (``reward_forward``, ``reward_ctrl``) with ``head_x``, ``tail_x``.

    ## Episode end
    Truncated after ``episode_seconds``; terminated if the simulation diverges
    (``info["diverged"]``).

    ## Arguments
    spec: a :class:`KreslingModuleSpec` (default: Table 3.1 module in a 47.5 mm pipe).
    frame_skip: simulator steps per env step (0.5 ms each by default: 40 ms per env step).
    episode_seconds, min_length, max_length (m), forward_reward_weight,
    ctrl_cost_weight, reset_noise_scale (m, on the tail position),
    default_camera_config, render_mode ('rgb_array'), width, height.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 25}

    def __init__(self, spec: KreslingModuleSpec | None = None, frame_skip: int = 80,
                 episode_seconds: float = 20.0, min_length: float = 0.035,
                 max_length: float = 0.095, forward_reward_weight: float = 1.0,
                 ctrl_cost_weight: float = 0.1, reset_noise_scale: float = 0.0,
                 default_camera_config: dict | None = None, render_mode: str | None = None,
                 width: int = 480, height: int = 360):
        if int(frame_skip) != frame_skip or frame_skip < 1:
            raise ValueError(f"frame_skip={frame_skip!r} is invalid: must be an integer >= 1")
        if not 0 < min_length < max_length:
            raise ValueError(f"min_length={min_length!r} is invalid: must be in (0, max_length)")
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode={render_mode!r} is invalid: must be None or 'rgb_array'")
        self.spec_module = spec or KreslingModuleSpec()
        self.model, _ = build_kresling_module(self.spec_module)
        self.data = mujoco.MjData(self.model)
        self.frame_skip = int(frame_skip)
        self.dt = self.frame_skip * self.model.opt.timestep
        self.n_steps = int(round(episode_seconds / self.dt))
        self.initial_length = float(sum(self.spec_module.lengths()))
        self.forward_reward_weight = float(forward_reward_weight)
        self.ctrl_cost_weight = float(ctrl_cost_weight)
        self.reset_noise_scale = float(reset_noise_scale)
        self.action_space = spaces.Box(min_length, max_length, (1,), dtype=np.float64)
        self.observation_space = spaces.Box(-np.inf, np.inf, (6,), dtype=np.float64)
        m = self.model
        self._seg_q = [m.joint(f"seg{k}_length").qposadr[0] for k in range(2)]
        self._seg_v = [m.joint(f"seg{k}_length").dofadr[0] for k in range(2)]
        self._tail = m.joint("ring0_x").qposadr[0]
        n = self.spec_module.n_pads
        self._touch = [slice(m.sensor(f"pad{r}_0").adr[0], m.sensor(f"pad{r}_0").adr[0] + n)
                       for r in (0, self.spec_module.n_segments)]
        self.render_mode = render_mode
        self.width, self.height = int(width), int(height)
        self.camera_config = {"azimuth": 120.0, "elevation": -25.0, "distance": 0.35,
                              **(default_camera_config or {})}
        self._renderer = None
        self._k = 0
        self._prev_action = self.initial_length

    def _lengths(self):
        return np.array([self.spec_module.lengths()[k] + self.data.qpos[self._seg_q[k]]
                         for k in range(2)])

    def _head_x(self) -> float:
        return float(self.data.qpos[self._tail] + self._lengths().sum())

    def _obs(self) -> np.ndarray:
        d = self.data
        return np.concatenate([self._lengths(), [d.qvel[v] for v in self._seg_v],
                               [d.sensordata[s].sum() for s in self._touch]]).astype(np.float64)

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        mujoco.mj_resetData(self.model, self.data)
        if self.reset_noise_scale > 0:
            self.data.qpos[self._tail] += self.np_random.normal(0.0, self.reset_noise_scale)
        mujoco.mj_forward(self.model, self.data)
        self._k = 0
        self._prev_action = self.initial_length
        return self._obs(), {"head_x": self._head_x(), "tail_x": float(self.data.qpos[self._tail])}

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
        self._ramp_to(a - self.initial_length, self._prev_action - self.initial_length)
        info = {}
        bad = [w for w in self.data.warning[:3] if w.number]
        terminated = bool(bad) or not np.all(np.isfinite(self.data.qpos))
        if terminated:
            info["diverged"] = "non-finite state or MuJoCo numerical warning; reduce the timestep"
        forward = self.forward_reward_weight * (self._head_x() - head0) / self.dt
        ctrl = -self.ctrl_cost_weight * (a - self._prev_action) ** 2 / self.dt
        self._prev_action = a
        self._k += 1
        info.update({"reward_forward": forward, "reward_ctrl": ctrl, "head_x": self._head_x(),
                     "tail_x": float(self.data.qpos[self._tail])})
        truncated = self._k >= self.n_steps and not terminated
        obs = self._obs() if not terminated else np.zeros(6)
        return obs, forward + ctrl, terminated, truncated, info

    def render(self):
        if self.render_mode != "rgb_array":
            return None
        if self._renderer is None:
            self._renderer = mujoco.Renderer(self.model, self.height, self.width)
            self._camera = mujoco.MjvCamera()
            mujoco.mjv_defaultFreeCamera(self.model, self._camera)
            for k, v in self.camera_config.items():
                setattr(self._camera, k, v)
        self._camera.lookat[:] = self.data.xpos[self.model.body("ring1").id]
        self._renderer.update_scene(self.data, camera=self._camera)
        return self._renderer.render().copy()

    def close(self):
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
