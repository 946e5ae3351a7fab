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
from origami_mj.validation import check_real


class KreslingCrawlerEnv(OneActuatorCrawlerEnv):
    """Crawl forward in a pipe by commanding one total length.

    ## Action space
    ``Box(min_length, max_length, (1,), float64)``: the commanded total length of the
    driving module, m (a position actuator tracks it).

    The command goes to a length servo with a speed and a force limit
    (:class:`~origami_mj.envs._actuation.LengthServo`): the servo's setpoint moves toward
    it at no more than ``max_speed`` (default 24 mm/s) and the actuator's force is capped
    at ``max_force`` (default 5 N), as the text's stepper-driven spring winch (Section 3.4,
    Table 3.3) would. NaN or a wrong shape raise ``ValueError``; +-inf and values outside
    the box are clipped to it.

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

    ``info["unphysical_speed"]`` flags a step at which the head's mean speed over the
    last ``speed_window`` s (``info["window_speed"]``, m/s) exceeds
    ``speed_flag_factor * max_speed``: faster than the actuator can move an anchored body,
    so the body slid or flew. ``info["head_speed"]`` is the step's own head speed.

    ## Episode end
    Truncated after ``episode_seconds``; terminated if the simulation diverges
    (``info["diverged"]``).

    ## Arguments
    max_speed (m/s), max_force (N): the servo's limits (the defaults: the designed gait's
    2 x 48 mm / 4 s; about 2x its 2.4 N peak force, a 5 V geared stepper on a winch;
    :data:`~origami_mj.envs._actuation.PROTOTYPE_MEAN_SPEED` = 10.4 mm/s is Table 3.3's
    prototype pace). speed_flag_factor, speed_window (s): see ``info["unphysical_speed"]``.
    spec: a :class:`KreslingModuleSpec` (default: Table 3.1 module in a 47.5 mm pipe).
    frame_skip: simulator steps per env step (0.5 ms each by default: 40 ms per env step).
    episode_seconds, min_length, max_length (m), forward_reward_weight,
    ctrl_cost_weight, reset_noise_scale (m, on the tail position),
    default_camera_config, render_mode ('rgb_array' or 'human'), width, height.
    """

    obs_dim = 6
    track_body = "ring1"

    def __init__(self, *, spec: KreslingModuleSpec | None = None, frame_skip: int = 80,
                 episode_seconds: float = 20.0, min_length: float = 0.035,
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
        self.reset_noise_scale = check_real("reset_noise_scale", reset_noise_scale, 0.0,
                                            unit="m")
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
        self._setup(frame_skip=frame_skip, episode_seconds=episode_seconds,
                    min_length=min_length, max_length=max_length,
                    forward_reward_weight=forward_reward_weight,
                    ctrl_cost_weight=ctrl_cost_weight, render_mode=render_mode, width=width,
                    height=height,
                    camera_config={"azimuth": 120.0, "elevation": -25.0, "distance": 0.35,
                                   **(default_camera_config or {})},
                    max_speed=max_speed, max_force=max_force,
                    speed_flag_factor=speed_flag_factor, speed_window=speed_window)

    def _perturb(self) -> None:
        if self.reset_noise_scale > 0:
            self.data.qpos[self._tail] += self.np_random.normal(0.0, self.reset_noise_scale)
