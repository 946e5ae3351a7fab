"""``origami_mj/MiuraCrawler-v0``: the reservoir Miura crawler of Section 5.6.1, on the ground.

The robot is :class:`origami_mj.robots.miura_crawler.robot.MiuraCrawler`: two 3 x 9 Miura strips
joined by a stiff ridge, four feedback groups driven by two signals (front and back in
antiphase), anchors on the bottom creases that grip while folded. The agent plays the
part of the readout: its action is what the closed loop would feed back.
"""

from __future__ import annotations

import numpy as np
from gymnasium import spaces

from origami_mj.envs._ground_robot import GroundRobotEnv
from origami_mj.robots.miura_crawler.robot import MiuraCrawler
from origami_mj.validation import check_real


class MiuraCrawlerEnv(GroundRobotEnv):
    """Crawl forward (+y) by folding the feedback crease groups.

    ## Action space
    ``Box(-action_limit, action_limit, (2,), float64)``: the feedback signals z of the two
    channels (dimensionless; the creases' rest angles become phi0 +- W tanh(z), W in rad,
    + on the rear half, - on the front half). Held for ``frame_skip`` periods of 10 ms.
    Teacher forcing is ``action = crawler.targets(t)`` (two sines pi/2 apart).

    The rest angles move at most ``max_fold_rate`` rad/s (default: twice the teacher
    gait's peak rest-angle rate, ``env.gait_fold_rate``; the text has no prototype of this
    robot). NaN or a wrong shape raise ``ValueError``; +-inf and values outside the box
    are clipped to it. ``info["unphysical_speed"]`` flags a centre-of-mass speed
    (``info["com_speed"]``) above ``max_fold_rate`` times the body's largest span.

    With ``target_heading`` (rad, counter-clockwise seen from above, 0 = the crawler's
    initial direction +y) the action has a third entry, the turn input u in [-1, 1]
    (:attr:`MiuraCrawler.turn`: positive turns left), the observation two more entries,
    and the forward reward is the progress along the target direction.

    ## Observation space
    ``Box(-inf, inf, (N_s + 3 + N_a + 1,), float64)`` (82 + 3 + 18 + 1 = 104 by default):

    | index | meaning | unit |
    |---|---|---|
    | 0 .. N_s-1 | fold-crease angles (at the step's last physics step) minus their rest angles (the reservoir state) | rad |
    | N_s .. N_s+2 | centre-of-mass velocity | m/s |
    | next N_a | anchor states (1 gripping) | - |
    | next | z of the body's mean facet normal (1 upright, < 0 flipped) | - |
    | last 2 (``target_heading`` only) | sin, cos of the target heading minus the body's | - |

    ## Rewards
    ``reward = forward_reward_weight * v_y - ctrl_cost_weight * |a|^2``, with ``v_y`` the
    centre of mass's mean speed over the step along +y (along the target heading when
    one is given; the turn input is not in the control cost); in ``info`` as ``reward_forward``,
    ``reward_ctrl``, with ``com`` (m) and ``anchored`` (count).

    ## Episode end
    Truncated after ``episode_seconds``; terminated when the body flips
    (``info["terminated_by"] = "flipped"``) or diverges (``"diverged"``, with the reason
    in ``info["diverged"]``).

    ## Arguments
    frequency, ridge_stiffness, anchors, grip_at, release_at, friction, rows,
    strip_columns, pattern_kwargs, material, seed, timestep, sample_period: the robot's
    (see :class:`MiuraCrawler`). frame_skip (sample periods per step), episode_seconds,
    action_limit, forward_reward_weight (s/m: 1000 makes 1 mm/s worth 1 per step),
    ctrl_cost_weight, reset_noise_scale (m, uniform on every vertex coordinate),
    max_strain, default_camera_config (FrameRenderer kwargs: azimuth, elevation, zoom),
    render_mode ('rgb_array' headless, 'human' with a display), width, height.
    max_fold_rate (rad/s): the rest-angle actuators' rate limit (None: 2x the gait's).
    """

    travel_axis = 1

    def __init__(self, *, frame_skip: int = 5, episode_seconds: float = 20.0,
                 action_limit: float = 2.0, forward_reward_weight: float = 1000.0,
                 ctrl_cost_weight: float = 0.01, reset_noise_scale: float = 0.0,
                 max_strain: float = 0.5, default_camera_config: dict | None = None,
                 render_mode: str | None = None, width: int = 480, height: int = 360,
                 max_fold_rate: float | None = None, target_heading: float | None = None,
                 **crawler_kwargs):
        self.robot = MiuraCrawler(**crawler_kwargs)
        self._setup(frame_skip=frame_skip, episode_seconds=episode_seconds,
                    action_limit=action_limit, forward_reward_weight=forward_reward_weight,
                    ctrl_cost_weight=ctrl_cost_weight, reset_noise_scale=reset_noise_scale,
                    max_strain=max_strain, render_mode=render_mode, width=width,
                    height=height,
                    camera_config={"azimuth": 30.0, "elevation": -30.0,
                                   **(default_camera_config or {})},
                    max_fold_rate=max_fold_rate)
        self.target_heading = None
        if target_heading is not None:
            self.target_heading = check_real("target_heading", target_heading, unit="rad")
            box = self.action_space
            self.action_space = spaces.Box(np.r_[box.low, -1.0], np.r_[box.high, 1.0],
                                           dtype=np.float64)
            self.obs_dim += 2
            self.observation_space = spaces.Box(-np.inf, np.inf, (self.obs_dim,),
                                                dtype=np.float64)

    def heading(self) -> float:
        """The body's heading, rad counter-clockwise from its initial direction (+y)."""
        return float(self.robot.body_yaw(self.robot.data.qpos)[0] - 0.5 * np.pi)

    @classmethod
    def _inputs_batch(cls, envs, actions):
        """With a target heading the action's last entry is the turn input: applied to
        each world's robot and stripped from the feedback signals."""
        if envs[0].target_heading is None:  # the worlds of one env share its arguments
            return actions
        for e, turn in zip(envs, actions[:, -1].tolist()):
            e.robot.turn = float(turn)
        return actions[:, :-1]

    @classmethod
    def _progress_batch(cls, envs, c0, c1):
        e0 = envs[0]
        if e0.target_heading is None:
            return super()._progress_batch(envs, c0, c1)
        th = e0.target_heading + 0.5 * np.pi  # from +x
        return (c1[:, 0] - c0[:, 0]) * np.cos(th) + (c1[:, 1] - c0[:, 1]) * np.sin(th)

    @classmethod
    def _extra_obs_batch(cls, envs):
        """(sin, cos) of each world's heading error, with a target heading."""
        if envs[0].target_heading is None:
            return None
        err = np.array([e.target_heading - e.heading() for e in envs])
        return np.stack([np.sin(err), np.cos(err)], axis=1)

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        self.robot.turn = 0.0
        return super().reset(seed=seed, options=options)

    def teacher_action(self):
        """The target signals at the current time (teacher forcing)."""
        return self.robot.targets([self.robot.data.time])[0]
