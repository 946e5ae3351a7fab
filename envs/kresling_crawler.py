"""``origami_mj/KreslingCrawler-v0``: the one-actuator multistable Kresling crawler in a pipe.

The robot is :class:`origami_mj.robots.kresling_crawler.robot.KreslingCrawler`'s model: two
bistable generalized Kresling segments (Table 3.1), foldable anchors whose pads reach the
pipe wall below each segment's cut-off length, and one position actuator on the total
length. The agent commands only that total length; which segment moves and where the
robot anchors is the mechanics' business.
"""

from __future__ import annotations

import dataclasses

import mujoco
import numpy as np

from origami_mj.envs._crawler import OneActuatorCrawlerEnv
from origami_mj.robots.kresling_crawler.model import KreslingModuleSpec, build_kresling_module
from origami_mj.envs._base import MODEL_CAMERA, camera_config, check_reset_noise


class KreslingCrawlerEnv(OneActuatorCrawlerEnv):
    """Crawl forward in a pipe by commanding one total length.

    ## Description
    The multistable Kresling crawler of Chapter 3 (Sections 3.2-3.4), the model of
    :class:`origami_mj.robots.kresling_crawler.robot.KreslingCrawler`
    (:func:`~origami_mj.robots.kresling_crawler.model.build_kresling_module`): two
    bistable generalized Kresling segments (Table 3.1) between three rings, with
    foldable anchors (Section 3.4.1) whose pads reach the wall of the pipe (47.5 mm
    inner radius by default) below each segment's cut-off length, and one position
    actuator on the robot's total length. The agent commands only that total length;
    which segment snaps and where the robot anchors is the mechanics' business. It
    crawls along +x.

    ## Action Space
    ``Box(min_length, max_length, (1,), float64)`` (default ``Box(0.035, 0.095,
    (1,))``).

    | index | meaning | unit |
    |---|---|---|
    | 0 | commanded total length of the two segments | m |

    The command goes to a length servo with a speed and a force limit
    (:class:`~origami_mj.envs._actuation.LengthServo`), as the text's stepper-driven
    spring winch (Section 3.4, Table 3.3) would: the servo's setpoint moves toward the
    commanded length at no more than ``max_speed`` m/s (default 24 mm/s), updated every
    physics step, and MuJoCo's ``forcerange`` caps the actuator's force at ``max_force``
    N (default 5 N). The action is held for ``frame_skip`` physics steps. NaN, a
    non-numeric value or a wrong shape raise ``ValueError``; +-inf and values outside
    the box are clipped to it (the control cost is charged on the clipped action).

    ## Observation Space
    ``Box(-inf, inf, (6,), float64)``:

    | index | meaning | unit |
    |---|---|---|
    | 0, 1 | length of Segment I, Segment II | m |
    | 2, 3 | rate of change of those lengths | m/s |
    | 4, 5 | normal force on the tail / head anchor's pads (sum of their touch sensors) | N |

    The observation of a step that diverged is zeros.

    ## Rewards
    ``reward = reward_forward + reward_ctrl`` with ``reward_forward =
    forward_reward_weight * (head_x' - head_x) / dt`` (the head's mean speed along +x
    over the step, m/s; the head's x is the tail ring's x plus the segments' lengths)
    and ``reward_ctrl = -ctrl_cost_weight * (a - a_prev)^2 / dt`` (a cost on fast length
    commands; a_prev is the previous step's command, ``initial_length`` after
    ``reset``); dt = ``frame_skip`` x timestep (40 ms by default).
    ``forward_reward_weight`` is reward per m/s, ``ctrl_cost_weight`` reward per m^2/s.

    ``info`` holds ``reward_forward``, ``reward_ctrl``, ``head_speed`` (m/s, the
    unweighted speed), ``head_x`` and ``tail_x`` (m), ``setpoint_length`` (the servo's
    setpoint, m), ``window_speed`` (the head's mean speed over the last ``speed_window``
    s, m/s) and ``unphysical_speed``: True when ``abs(window_speed)`` exceeds
    ``speed_flag_factor * max_speed``, faster than the actuator can move an anchored
    body (the body slid or flew).

    ## Starting State
    ``reset`` restores the model's initial state (``mujoco.mj_resetData``): each segment
    at rest in its stable state of ``spec.states`` (by default Segment I contracted,
    Segment II extended: ``initial_length`` = 51.7 mm), the servo's setpoint at
    ``initial_length``. With ``reset_noise_scale`` > 0 the tail ring's x is displaced by
    a normal draw N(0, reset_noise_scale^2) (m) from the env's ``np_random`` (seeded by
    ``reset(seed=...)``). ``info`` holds ``head_x`` and ``tail_x`` (m).

    ## Episode End
    Truncated by ``TimeLimit`` after the registered ``max_episode_steps`` = 500 steps
    (``gymnasium.make(..., max_episode_steps=N)`` changes it; the env itself never
    truncates). Terminated when the simulation diverges (a non-finite state, a MuJoCo
    numerical warning or a clock that was reset); ``info["diverged"]`` then says why
    (the key is present only on such a step).

    ## Arguments
    | name | type | default | meaning (with units) |
    |---|---|---|---|
    | ``spec`` | KreslingModuleSpec or None | None | the robot (:class:`~origami_mj.robots.kresling_crawler.model.KreslingModuleSpec`); None: its defaults, the Table 3.1 segments in a pipe of 47.5 mm inner radius, 0.5 ms implicitfast steps |
    | ``frame_skip`` | int | 80 | physics steps per env step (>= 1; 80 x 0.5 ms = 40 ms by default) |
    | ``min_length`` | float | 0.035 | lower bound of the action box, m (0 < min_length < max_length) |
    | ``max_length`` | float | 0.095 | upper bound of the action box, m (> 0) |
    | ``forward_reward_weight`` | float | 1.0 | weight of the head's speed, reward per m/s (finite) |
    | ``ctrl_cost_weight`` | float | 0.1 | weight of the command-rate cost, reward per m^2/s (finite) |
    | ``reset_noise_scale`` | float | 0.0 | std of the tail's x displacement at reset, m (>= 0) |
    | ``default_camera_config`` | dict or None | None | ``mujoco.MjvCamera`` attributes over ``{'azimuth': 120.0, 'elevation': -25.0, 'distance': 0.35}`` (degrees, degrees, m); the camera tracks the middle ring |
    | ``render_mode`` | str or None | None | ``'rgb_array'`` (frames) or ``'human'`` (MuJoCo's passive viewer, needs a display) |
    | ``width`` | int | 480 | frame width, pixels, in [1, 8192] |
    | ``height`` | int | 360 | frame height, pixels, in [1, 8192] |
    | ``max_speed`` | float | 0.024 | the servo's speed limit, m/s (> 0; 24 mm/s: the designed gait's 2 x 48 mm per 4 s cycle; :data:`~origami_mj.envs._actuation.PROTOTYPE_MEAN_SPEED`, 10.4 mm/s, is Table 3.3's prototype pace) |
    | ``max_force`` | float | 5.0 | the servo's force limit, N (> 0; the order of a 5 V geared stepper on a winch drum; the lab log, docs/lab-log.md, has the forces the gait draws) |
    | ``speed_flag_factor`` | float | 2.0 | ``info["unphysical_speed"]`` flags a window speed above this times ``max_speed`` (> 0) |
    | ``speed_window`` | float | 1.0 | the averaging window of ``info["window_speed"]``, s (> 0) |

    ## Version History
    * v0: initial version
    * v0, unreleased: ``episode_seconds`` is gone: the episode's length is the
      registered ``max_episode_steps`` (500), truncated by ``TimeLimit``.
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

    obs_dim = 6
    track_body = "ring1"

    def __init__(self, *, spec: KreslingModuleSpec | None = None, frame_skip: int = 80,
                 min_length: float = 0.035,
                 max_length: float = 0.095, forward_reward_weight: float = 1.0,
                 ctrl_cost_weight: float = 0.1, reset_noise_scale: float = 0.0,
                 default_camera_config: dict | None = None, render_mode: str | None = None,
                 width: int = 480, height: int = 360, max_speed: float = 0.024,
                 max_force: float = 5.0, speed_flag_factor: float = 2.0,
                 speed_window: float = 1.0):
        self.spec_module = spec or KreslingModuleSpec()
        self.model, _ = build_kresling_module(self.spec_module)
        if render_mode is not None:  # every crease and the pipe wall, for the pictures
            self.render_model, _ = build_kresling_module(
                dataclasses.replace(self.spec_module, drawing=True))
        self.data = mujoco.MjData(self.model)
        self.initial_length = float(sum(self.spec_module.lengths()))
        self.reset_noise_scale = check_reset_noise(reset_noise_scale, self.initial_length)
        m = self.model
        self._seg_q = [m.joint(f"seg{k}_length").qposadr[0] for k in range(2)]
        self._seg_v = [m.joint(f"seg{k}_length").dofadr[0] for k in range(2)]
        self._tail = m.joint("ring0_x").qposadr[0]
        n = self.spec_module.n_pads
        self._touch = [slice(m.sensor(f"pad{r}_0").adr[0], m.sensor(f"pad{r}_0").adr[0] + n)
                       for r in (0, self.spec_module.n_segments)]
        # what the batched accessors read (OneActuatorCrawlerEnv): segment k's length is
        # its module height plus its slide joint, the touch entries sum each ring's pads
        self._length0 = np.array(self.spec_module.lengths()[:2], dtype=float)
        self._length_q = np.array(self._seg_q)
        self._tail_q = int(self._tail)
        self._length_v = np.array(self._seg_v)
        self._touch_groups = [np.arange(s.start, s.stop) for s in self._touch]
        self._setup(frame_skip=frame_skip, min_length=min_length, max_length=max_length,
                    forward_reward_weight=forward_reward_weight,
                    ctrl_cost_weight=ctrl_cost_weight, render_mode=render_mode, width=width,
                    height=height,
                    camera_config=camera_config({"azimuth": 120.0, "elevation": -25.0, "distance": 0.35},
                                                default_camera_config, MODEL_CAMERA),
                    max_speed=max_speed, max_force=max_force,
                    speed_flag_factor=speed_flag_factor, speed_window=speed_window)

    def _perturb(self) -> None:
        if self.reset_noise_scale > 0:
            self.data.qpos[self._tail] += self.np_random.normal(0.0, self.reset_noise_scale)
