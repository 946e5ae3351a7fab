"""``origami_mj/CompliantCrawler-v0``: the Chapter 4 compliant crawler, one actuator.

The robot is :class:`origami_mj.robots.compliant_crawler.robot.CompliantCrawler`'s model (a
bistable slider-crank and a nested tristable mechanism in series, pad anchors on B-1,
B-2 and Segment II, ground contact). The agent commands only the total length; which
mechanism snaps and where the robot anchors is the mechanics' business.
"""

from __future__ import annotations

import numpy as np

from origami_mj.envs._crawler import OneActuatorCrawlerEnv
from origami_mj.robots.compliant_crawler.robot import ELEMENTS, design_crawler


class CompliantCrawlerEnv(OneActuatorCrawlerEnv):
    """Crawl along the ground by commanding one total length.

    ## Action space
    ``Box(min_length, max_length, (1,), float64)``: the commanded total length, m
    (default range: the chosen design's triangle-wave range widened by 10 mm each way).

    The command goes to a length servo with a speed and a force limit
    (:class:`~origami_mj.envs._actuation.LengthServo`): the servo's setpoint moves toward
    it at no more than ``max_speed`` (default 24 mm/s) and the actuator's force is capped
    at ``max_force`` (default 5 N), as the text's stepper-driven spring winch (Section 3.4,
    Table 3.3) would. NaN or a wrong shape raise ``ValueError``; +-inf and values outside
    the box are clipped to it.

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

    ``info["unphysical_speed"]`` flags a step at which the head's mean speed over the
    last ``speed_window`` s (``info["window_speed"]``, m/s) exceeds
    ``speed_flag_factor * max_speed``: faster than the actuator can move an anchored body,
    so the body slid or flew. ``info["head_speed"]`` is the step's own head speed.

    ## Episode end
    Truncated after ``episode_seconds``; terminated if the simulation diverges
    (``info["diverged"]``).

    ## Arguments
    max_speed (m/s), max_force (N): the servo's limits (the defaults: Chapter 3's winch motor,
    as the text reports no actuator for Chapter 4's prototype: 24 mm/s covers both designs'
    gaits (12 and 23 mm/s), 5 N is ~5x their 0.94 N peak;
    :data:`~origami_mj.envs._actuation.PROTOTYPE_MEAN_SPEED` = 10.4 mm/s is Table 3.3's
    prototype pace). speed_flag_factor, speed_window (s): see ``info["unphysical_speed"]``.
    design: 'forward' (the Cycle-1 design) or 'backward' (the Cycle-2 design).
    frame_skip: simulator steps per env step (0.5 ms each: 40 ms by default).
    episode_seconds, min_length, max_length (m; None: from the design),
    forward_reward_weight, ctrl_cost_weight, render_mode ('rgb_array' or 'human'), width, height.
    """

    obs_dim = 7

    def __init__(self, *, design: str = "forward", frame_skip: int = 80,
                 episode_seconds: float = 24.0, min_length: float | None = None,
                 max_length: float | None = None, forward_reward_weight: float = 1.0,
                 ctrl_cost_weight: float = 0.1, render_mode: str | None = None,
                 width: int = 480, height: int = 360, max_speed: float = 0.024,
                 max_force: float = 5.0, speed_flag_factor: float = 2.0,
                 speed_window: float = 1.0):
        if design not in ("forward", "backward"):
            raise ValueError(f"design={design!r} is invalid: must be 'forward' or 'backward'")
        self.design = design
        self.crawler = design_crawler(design)
        self.model, self.data = self.crawler.model, self.crawler.data
        self.initial_length = self.crawler.initial_length
        lo = self.crawler.min_length - 0.01 if min_length is None else min_length
        hi = self.crawler.max_length + 0.01 if max_length is None else max_length
        m = self.model
        self._q = {n: m.joint(n).qposadr[0] for n in ("root_x", "segI_length", "segII_length")}
        self._v = [m.joint(n).dofadr[0] for n in ("segI_length", "segII_length")]
        self._touch = [m.sensor(f"pad_{k}").adr[0] for k in ELEMENTS]
        self._L0 = self.crawler._L0
        # what the batched accessors read (OneActuatorCrawlerEnv): the element lengths are
        # their rest lengths plus their slide joints, each touch entry is one pad sensor
        self._length0 = np.array([self._L0["segI"], self._L0["segII"]], dtype=float)
        self._length_q = np.array([self._q["segI_length"], self._q["segII_length"]])
        self._tail_q = int(self._q["root_x"])
        self._length_v = np.array(self._v)
        self._touch_groups = [np.array([a]) for a in self._touch]
        self._setup(frame_skip=frame_skip, episode_seconds=episode_seconds, min_length=lo,
                    max_length=hi, forward_reward_weight=forward_reward_weight,
                    ctrl_cost_weight=ctrl_cost_weight, render_mode=render_mode, width=width,
                    height=height, camera_config=None, max_speed=max_speed,
                    max_force=max_force, speed_flag_factor=speed_flag_factor,
                    speed_window=speed_window)

