"""``origami_mj/CompliantCrawler-v0``: the Chapter 4 compliant crawler, one actuator.

The robot is :class:`origami_mj.robots.compliant_crawler.CompliantCrawler`'s model (a
bistable slider-crank and a nested tristable mechanism in series, pad anchors on B-1,
B-2 and Segment II, ground contact). The agent commands only the total length; which
mechanism snaps and where the robot anchors is the mechanics' business.
"""

from __future__ import annotations

import gymnasium as gym
import mujoco
import numpy as np
from gymnasium import spaces

from origami_mj.robots.compliant_crawler import ELEMENTS, design_crawler


class CompliantCrawlerEnv(gym.Env):
    """Crawl along the ground by commanding one total length.

    ## Action space
    The command is reached by a linear ramp over each env step. ``Box(min_length, max_length, (1,), float64)``: the commanded total length, m
    (default range: the chosen design's triangle-wave range widened by 10 mm each way).

    ## Observation space
    ``Box(-inf, inf, (7,), float64)``:

    | index | meaning | unit |
    |---|---|---|
    | 0, 1 | length of Segment I (nested tristable), Segment II (bistable) | m |
    | 2, 3 | their rates | m/s |
    | 4, 5, 6 | normal force on the B-1, B-2 and Segment II anchor pads | N |

    ## Rewards
    ``reward = forward_reward_weight * dx_head / dt - ctrl_cost_weight * (a - a_prev)^2 / dt``,
    terms in ``info`` (``reward_forward``, ``reward_ctrl``) with ``head_x``, ``tail_x``.
    Set ``forward_reward_weight < 0`` to reward crawling backward.

    ## Episode end
    Truncated after ``episode_seconds``; terminated if the simulation diverges
    (``info["diverged"]``).

    ## Arguments
    design: 'forward' (the Cycle-1 design) or 'backward' (the Cycle-2 design).
    frame_skip: simulator steps per env step (0.5 ms each: 40 ms by default).
    episode_seconds, min_length, max_length (m; None: from the design),
    forward_reward_weight, ctrl_cost_weight, render_mode ('rgb_array'), width, height.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 25}

    def __init__(self, design: str = "forward", frame_skip: int = 80,
                 episode_seconds: float = 24.0, min_length: float | None = None,
                 max_length: float | None = None, forward_reward_weight: float = 1.0,
                 ctrl_cost_weight: float = 0.1, render_mode: str | None = None,
                 width: int = 480, height: int = 360):
        if design not in ("forward", "backward"):
            raise ValueError(f"design={design!r} is invalid: must be 'forward' or 'backward'")
        if int(frame_skip) != frame_skip or frame_skip < 1:
            raise ValueError(f"frame_skip={frame_skip!r} is invalid: must be an integer >= 1")
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode={render_mode!r} is invalid: must be None or 'rgb_array'")
        self.crawler = design_crawler(design)
        self.model, self.data = self.crawler.model, self.crawler.data
        lo = self.crawler.min_length - 0.01 if min_length is None else float(min_length)
        hi = self.crawler.max_length + 0.01 if max_length is None else float(max_length)
        if not 0 < lo < hi:
            raise ValueError(f"min_length={lo!r} is invalid: must be in (0, max_length={hi!r})")
        self.frame_skip = int(frame_skip)
        self.dt = self.frame_skip * self.model.opt.timestep
        self.n_steps = int(round(episode_seconds / self.dt))
        self.forward_reward_weight = float(forward_reward_weight)
        self.ctrl_cost_weight = float(ctrl_cost_weight)
        self.action_space = spaces.Box(lo, hi, (1,), dtype=np.float64)
        self.observation_space = spaces.Box(-np.inf, np.inf, (7,), dtype=np.float64)
        m = self.model
        self._q = {n: m.joint(n).qposadr[0] for n in ("root_x", "segI_length", "segII_length")}
        self._v = [m.joint(n).dofadr[0] for n in ("segI_length", "segII_length")]
        self._touch = [m.sensor(f"pad_{k}").adr[0] for k in ELEMENTS]
        self._L0 = self.crawler._L0
        self.render_mode = render_mode
        self.width, self.height = int(width), int(height)
        self._renderer = None
        self._k = 0
        self._prev = self.crawler.initial_length

    def _lengths(self):
        q = self.data.qpos
        return np.array([self._L0["segI"] + q[self._q["segI_length"]],
                         self._L0["segII"] + q[self._q["segII_length"]]])

    def _head_x(self) -> float:
        return float(self.data.qpos[self._q["root_x"]] + self._lengths().sum())

    def _obs(self):
        d = self.data
        return np.concatenate([self._lengths(), [d.qvel[v] for v in self._v],
                               d.sensordata[self._touch]]).astype(np.float64)

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        mujoco.mj_resetData(self.model, self.data)
        mujoco.mj_forward(self.model, self.data)
        self._k = 0
        self._prev = self.crawler.initial_length
        return self._obs(), {"head_x": self._head_x(),
                             "tail_x": float(self.data.qpos[self._q["root_x"]])}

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
        self._ramp_to(a - self.crawler.initial_length, self._prev - self.crawler.initial_length)
        info = {}
        terminated = any(w.number for w in self.data.warning[:3]) or not np.all(
            np.isfinite(self.data.qpos))
        if terminated:
            info["diverged"] = "non-finite state or MuJoCo numerical warning; reduce the timestep"
        forward = self.forward_reward_weight * (self._head_x() - head0) / self.dt
        ctrl = -self.ctrl_cost_weight * (a - self._prev) ** 2 / self.dt
        self._prev = a
        self._k += 1
        info.update({"reward_forward": forward, "reward_ctrl": ctrl, "head_x": self._head_x(),
                     "tail_x": float(self.data.qpos[self._q["root_x"]])})
        truncated = self._k >= self.n_steps and not terminated
        obs = self._obs() if not terminated else np.zeros(7)
        return obs, forward + ctrl, bool(terminated), truncated, info

    def render(self):
        if self.render_mode != "rgb_array":
            return None
        if self._renderer is None:
            self._renderer = mujoco.Renderer(self.model, self.height, self.width)
            self._camera = mujoco.MjvCamera()
            mujoco.mjv_defaultFreeCamera(self.model, self._camera)
        self._renderer.update_scene(self.data, camera=self._camera)
        return self._renderer.render().copy()

    def close(self):
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
