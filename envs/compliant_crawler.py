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

    ## Description
    The bidirectional compliant crawler of Chapter 4 (Sections 4.2-4.4), the model of
    :class:`origami_mj.robots.compliant_crawler.robot.CompliantCrawler`
    (:func:`~origami_mj.robots.compliant_crawler.robot.design_crawler`): a nested
    tristable mechanism (Segment I) and a bistable slider-crank (Segment II) in series,
    pad anchors on B-1, B-2 and Segment II, contact with flat ground, and one position
    actuator on the total length. The agent commands only that total length; which
    mechanism snaps and where the robot anchors is the mechanics' business. ``design``
    picks the module and the actuation cycle (Section 4.3): ``'forward'`` (the Cycle-1
    design) or ``'backward'`` (the Cycle-2 design). Forward is +x.

    ## Action Space
    ``Box(min_length, max_length, (1,), float64)``; by default the chosen design's
    triangle-wave length range (``env.crawler.min_length``, ``env.crawler.max_length``)
    widened by 10 mm each way (for ``'forward'``: ``Box(0.09772, 0.1658, (1,))``).

    | index | meaning | unit |
    |---|---|---|
    | 0 | commanded total length of Segment I plus Segment II | m |

    The command goes to a length servo with a speed and a force limit
    (:class:`~origami_mj.envs._actuation.LengthServo`), as the text's stepper-driven
    spring winch (Section 3.4, Table 3.3) would: the servo's setpoint moves toward the
    commanded length at no more than ``max_speed`` m/s (default 24 mm/s), updated every
    physics step, and MuJoCo's ``forcerange`` caps the actuator's force at ``max_force``
    N (default 5 N). The action is held for ``frame_skip`` physics steps. NaN, a
    non-numeric value or a wrong shape raise ``ValueError``; +-inf and values outside
    the box are clipped to it (the control cost is charged on the clipped action).

    ## Observation Space
    ``Box(-inf, inf, (7,), float64)``:

    | index | meaning | unit |
    |---|---|---|
    | 0, 1 | length of Segment I (nested tristable), Segment II (bistable) | m |
    | 2, 3 | rate of change of those lengths | m/s |
    | 4, 5, 6 | normal force on the B-1, B-2 and Segment II anchor pads (touch sensors) | N |

    The observation of a step that diverged is zeros.

    ## Rewards
    ``reward = reward_forward + reward_ctrl`` with ``reward_forward =
    forward_reward_weight * (head_x' - head_x) / dt`` (the head's mean speed along +x
    over the step, m/s; the head's x is the tail's x plus the two segments' lengths) and
    ``reward_ctrl = -ctrl_cost_weight * (a - a_prev)^2 / dt`` (a cost on fast length
    commands; a_prev is the previous step's command, ``initial_length`` after
    ``reset``); dt = ``frame_skip`` x timestep (40 ms by default).
    ``forward_reward_weight`` is reward per m/s (set it < 0 to reward crawling
    backward), ``ctrl_cost_weight`` reward per m^2/s.

    ``info`` holds ``reward_forward``, ``reward_ctrl``, ``head_speed`` (m/s, the
    unweighted speed), ``head_x`` and ``tail_x`` (m), ``setpoint_length`` (the servo's
    setpoint, m), ``window_speed`` (the head's mean speed over the last ``speed_window``
    s, m/s) and ``unphysical_speed``: True when ``abs(window_speed)`` exceeds
    ``speed_flag_factor * max_speed``, faster than the actuator can move an anchored
    body (the body slid or flew).

    ## Starting State
    ``reset`` restores the model's initial state (``mujoco.mj_resetData``): the
    mechanisms at rest at the design's initial lengths (total ``env.initial_length``),
    the servo's setpoint at ``initial_length``. There is no reset noise: every reset
    gives the same state. ``info`` holds ``head_x`` and ``tail_x`` (m).

    ## Episode End
    Truncated by ``TimeLimit`` after the registered ``max_episode_steps`` = 600 steps
    (``gymnasium.make(..., max_episode_steps=N)`` changes it; the env itself never
    truncates). Terminated when the simulation diverges (a non-finite state, a MuJoCo
    numerical warning or a clock that was reset); ``info["diverged"]`` then says why
    (the key is present only on such a step).

    ## Arguments
    | name | type | default | meaning (with units) |
    |---|---|---|---|
    | ``design`` | str | ``'forward'`` | ``'forward'`` (the Cycle-1 design) or ``'backward'`` (the Cycle-2 design) |
    | ``frame_skip`` | int | 80 | physics steps per env step (>= 1; 80 x 0.5 ms = 40 ms by default) |
    | ``min_length`` | float or None | None | lower bound of the action box, m (0 < min_length < max_length); None: the design's minimum minus 10 mm |
    | ``max_length`` | float or None | None | upper bound of the action box, m (> 0); None: the design's maximum plus 10 mm |
    | ``forward_reward_weight`` | float | 1.0 | weight of the head's speed, reward per m/s (finite) |
    | ``ctrl_cost_weight`` | float | 0.1 | weight of the command-rate cost, reward per m^2/s (finite) |
    | ``render_mode`` | str or None | None | ``'rgb_array'`` (frames) or ``'human'`` (MuJoCo's passive viewer, needs a display) |
    | ``width`` | int | 480 | frame width, pixels, in [1, 8192] |
    | ``height`` | int | 360 | frame height, pixels, in [1, 8192] |
    | ``max_speed`` | float | 0.024 | the servo's speed limit, m/s (> 0; Chapter 3's winch motor, as the text reports no actuator for Chapter 4's prototype) |
    | ``max_force`` | float | 5.0 | the servo's force limit, N (> 0; the lab log, docs/lab-log.md, has the forces the gaits draw) |
    | ``speed_flag_factor`` | float | 2.0 | ``info["unphysical_speed"]`` flags a window speed above this times ``max_speed`` (> 0) |
    | ``speed_window`` | float | 1.0 | the averaging window of ``info["window_speed"]``, s (> 0) |

    ## Version History
    * v0: initial version
    * v0, unreleased: ``episode_seconds`` is gone: the episode's length is the
      registered ``max_episode_steps`` (600), truncated by ``TimeLimit``.
    * v0, unreleased: every constructor argument is keyword-only (a positional argument
      is a ``ValueError``).
    * v0, unreleased: ``render_mode='human'`` (MuJoCo's passive viewer) besides
      ``'rgb_array'``.
    * v0, unreleased: the common arguments are checked at construction (reward weights
      finite, ``width`` / ``height`` integers in [1,
      8192]), a bad value is a ``ValueError``.
    * v0, unreleased: the env pickles as its constructor's keyword arguments; the copy
      is a new env, not yet reset.
    """

    obs_dim = 7

    def __init__(self, *, design: str = "forward", frame_skip: int = 80,
                 min_length: float | None = None,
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
        self._setup(frame_skip=frame_skip, min_length=lo,
                    max_length=hi, forward_reward_weight=forward_reward_weight,
                    ctrl_cost_weight=ctrl_cost_weight, render_mode=render_mode, width=width,
                    height=height, camera_config=None, max_speed=max_speed,
                    max_force=max_force, speed_flag_factor=speed_flag_factor,
                    speed_window=speed_window)

