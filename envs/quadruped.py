"""``origami_mj/OrigamiQuadruped-v0``: the arc-Miura quadruped of Section 5.6.2 on the ground.

The robot is :class:`origami_mj.robots.quadruped.robot.OrigamiQuadruped`: four mirror-symmetric
4 x 7 arc-Miura legs on a Miura body with a bridge. By default its walking design: two
feedback crease groups per leg (swing, lift), 10 mg vertices under Earth's gravity on
friction 0.4, 0.125 ms steps; ``design="text"`` gives Section 5.6.2's one group per leg on
the appendix material. The agent commands the groups' signals, the part the reservoir's
readout plays in closed loop.
"""

from __future__ import annotations

import numpy as np
from gymnasium import spaces

from origami_mj.envs._ground_robot import GroundRobotEnv
from origami_mj.robots.quadruped.robot import OrigamiQuadruped


class OrigamiQuadrupedEnv(GroundRobotEnv):
    """Walk forward (+x) by driving the four legs' feedback creases.

    ## Action space
    ``Box(-action_limit, action_limit, (C,), float64)``: the signals z of the feedback
    groups, C = 8 for the walking design (swing groups of legs 1-4, then their lift
    groups), 4 for ``design="text"`` (legs 1 front-left, 2 front-right, 3 rear-left, 4
    rear-right); each group's creases get rest angles phi0 + s W tanh(z) (W in rad). Held
    for ``frame_skip`` periods of 10 ms. ``teacher_action()`` returns the gait signals of
    Eqs. 5.21-5.23 (and the lift signals) at the current time.

    The rest angles move at most ``max_fold_rate`` rad/s (default: twice the teacher
    gait's peak rest-angle rate, ``env.gait_fold_rate``; the text has no prototype of this
    robot). NaN or a wrong shape raise ``ValueError``; +-inf and values outside the box
    are clipped to it. ``info["unphysical_speed"]`` flags a centre-of-mass speed
    (``info["com_speed"]``) above ``max_fold_rate`` times the body's largest span.

    ## Observation space
    ``Box(-inf, inf, (N_s + 3 + N_a + 1,), float64)`` (253 + 3 + 0 + 1 = 257 by default: no
    anchors; 16 with ``anchors=True``):

    | index | meaning | unit |
    |---|---|---|
    | 0 .. N_s-1 | fold-crease angles (at the step's last physics step) minus their rest angles | rad |
    | N_s .. N_s+2 | centre-of-mass velocity | m/s |
    | next N_a | foot anchor states (1 gripping) | - |
    | next | z of the body's mean facet normal (1 upright, < 0 flipped) | - |
    | last 2 (``phase_observation=True``) | sin, cos of 2 pi f t (f: the gait frequency, 1.5 Hz) | - |

    ``phase_observation=True`` appends a gait clock: sin and cos of 2 pi f t at the robot's
    gait frequency ``robot.frequency`` (t: the simulation time since reset). It is what a
    central pattern generator gives a legged controller, and what the reservoir's own
    oscillation gives the closed-loop readout here; the teacher's signals (Eqs. 5.21-5.23)
    are linear in it (sin(wt + p) = cos p sin wt + sin p cos wt).

    ## Rewards
    ``reward = forward_reward_weight * v_x - ctrl_cost_weight * |a|^2`` (``v_x``: the centre
    of mass's mean speed over the step along +x; 1000 s/m makes it mm/s per step), plus
    the fall term below; terms in ``info`` as ``reward_forward``, ``reward_ctrl``,
    ``reward_fall``, with ``com`` (m) and ``anchored`` (feet gripping). Per 8 s episode
    (``benchmarks/quadruped_reward_terms.py``): the teacher trot +876 forward, -6 ctrl;
    zero action 0; uniform random actions -1223 .. +41 forward (they drift the body
    backward and flip it in 3 of 5 episodes), -3 .. -17 ctrl.

    ## Episode end
    Truncated after ``episode_seconds``; terminated when the body flips
    (``info["terminated_by"] = "flipped"``), tilts past ``fall_tilt`` (``"fell"``) or the
    simulation diverges (``"diverged"``).

    ## Arguments
    gait (for ``teacher_action``), design, frequency, leg_creases, feedback_weights,
    lift_weight, lift_phase, anchors, grip_at, release_at, friction, stance_sign, on_rate,
    pattern_kwargs, material, seed, timestep, preset, sample_period: the robot's (see
    :class:`OrigamiQuadruped`). frame_skip (sample periods
    per step), episode_seconds, action_limit, forward_reward_weight (s/m),
    ctrl_cost_weight, reset_noise_scale (m), max_strain, default_camera_config
    (FrameRenderer kwargs), render_mode ('rgb_array' headless, 'human'), width, height.
    max_fold_rate (rad/s): the rest-angle actuators' rate limit (None: 2x the gait's).
    phase_observation: append the gait clock (above; default False).
    fall_tilt (rad, in (0, pi/2]): end the episode when the body's mean facet normal tilts
    more than this from vertical (default 0.5; pi/2: only a flip ends it). The teacher
    trot tilts at most 0.03 rad over 8 s. A fall's centre-of-mass travel along x counts as
    progress (-270 of a random episode's -968 with flips only; a forward fall pays).
    fall_forfeits_progress: a fall or flip costs the episode's forward reward so far, if
    positive (``info["reward_fall"]``; default True). Without the forfeit a policy can
    score by diving forward; with it a fall never scores above standing still, so both
    are on by default (a reward a dive can game teaches nothing; the lab log has the PPO
    runs). The learnable configuration (``benchmarks/learning_curves.py``): these
    defaults plus ``phase_observation=True``. frame_skip: keep 5 (50 ms, 13 decisions
    per 1.5 Hz cycle); a longer hold slows the teacher's own gait.
    """

    travel_axis = 0

    def __init__(self, *, frame_skip: int = 5, episode_seconds: float = 20.0,
                 action_limit: float = 2.0, forward_reward_weight: float = 1000.0,
                 ctrl_cost_weight: float = 0.01, reset_noise_scale: float = 0.0,
                 max_strain: float = 0.5, default_camera_config: dict | None = None,
                 render_mode: str | None = None, width: int = 480, height: int = 360,
                 max_fold_rate: float | None = None, phase_observation: bool = False,
                 fall_tilt: float = 0.5, fall_forfeits_progress: bool = True,
                 **quadruped_kwargs):
        self.robot = OrigamiQuadruped(**quadruped_kwargs)
        self._setup(frame_skip=frame_skip, episode_seconds=episode_seconds,
                    action_limit=action_limit, forward_reward_weight=forward_reward_weight,
                    ctrl_cost_weight=ctrl_cost_weight, reset_noise_scale=reset_noise_scale,
                    max_strain=max_strain, render_mode=render_mode, width=width,
                    height=height,
                    camera_config={"azimuth": 150.0, "elevation": -20.0,
                                   **(default_camera_config or {})},
                    max_fold_rate=max_fold_rate, fall_tilt=fall_tilt,
                    fall_forfeits_progress=fall_forfeits_progress)
        self.phase_observation = bool(phase_observation)
        if self.phase_observation:
            self.obs_dim += 2
            self.observation_space = spaces.Box(-np.inf, np.inf, (self.obs_dim,),
                                                dtype=np.float64)

    @classmethod
    def _extra_obs_batch(cls, envs):
        """The gait clock (sin, cos of the gait's phase) of each world, if observed."""
        if not envs[0].phase_observation:  # the worlds of one env share its arguments
            return None
        w = np.array([2.0 * np.pi * e.robot.frequency * e.robot.data.time for e in envs])
        return np.stack([np.sin(w), np.cos(w)], axis=1)

    def teacher_action(self):
        """The gait signals at the current time (teacher forcing)."""
        return self.robot.targets([self.robot.data.time])[0]
