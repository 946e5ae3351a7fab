"""``origami_mj/MiuraCrawler-v0``: the reservoir Miura crawler of Section 5.6.1, on the ground.

The robot is :class:`origami_mj.robots.miura_crawler.robot.MiuraCrawler`: two 3 x 9 Miura strips
joined by a stiff ridge, four feedback groups driven by two signals (front and back in
antiphase), anchors on the bottom creases that grip while folded. The agent plays the
part of the readout: its action is what the closed loop would feed back.
"""

from __future__ import annotations

import math

import numpy as np
from gymnasium import spaces

from origami_mj.envs._base import FRAME_CAMERA, camera_config
from origami_mj.envs._ground_robot import GroundRobotEnv
from origami_mj.robots.miura_crawler.robot import MiuraCrawler
from origami_mj.validation import check_real


#: the env's default physics step, s: one per 10 ms sample period of the robot
ENV_TIMESTEP = 0.01
#: the env's default friction cone: the Coulomb cone itself (MuJoCo's Newton solver takes
#: one iteration per step where the pyramid took about six; the crawl and the turns hold,
#: docs/lab-log.md)
ENV_FRICTION_CONE = "elliptic"


class MiuraCrawlerEnv(GroundRobotEnv):
    """Crawl forward (+y) by folding the feedback crease groups.

    ## Description
    The reservoir-driven Miura crawler of Section 5.6.1 on flat ground,
    :class:`origami_mj.robots.miura_crawler.robot.MiuraCrawler`: two 3 x 9 Miura strips
    joined by a stiff ridge, four segments along the travel direction +y, each segment's
    fold creases on either half one actuator (8 actuators), driven by two signals:
    signal 0 folds segment 0 (rear) with +W and segment 2 with -W, signal 1 segment 1
    with +W and segment 3 with -W, so that the harmonic teacher signals make a fold wave
    as the earthworm's. Vertices on the bottom creases of the interior rows are anchors:
    one grips (a MuJoCo connect equality) when its crease is folded more than
    ``grip_at`` beyond rest while the vertex touches the ground, and lets go below
    ``release_at``; every other contact is Coulomb friction. The agent plays the part of
    the readout (Eq. 5.16): its action is what the closed loop would feed back.
    ``teacher_action()`` returns the teacher signals at the current time (two sines pi/2
    apart, ``robot.targets``).

    With ``target_heading`` (rad, counter-clockwise seen from above, 0 = the crawler's
    initial direction +y) the task is to crawl in that direction: the action gets a
    third entry, the turn input of :attr:`MiuraCrawler.turn`, and the observation two
    more.

    ## Action Space
    ``Box(-action_limit, action_limit, (2,), float64)`` (default ``Box(-2, 2, (2,))``);
    with ``target_heading``, ``Box([-a, -a, -1], [a, a, 1], (3,), float64)``, a =
    ``action_limit``.

    | index | meaning | unit |
    |---|---|---|
    | 0 | feedback signal z_0: segment 0's creases get rest angles phi0 + W tanh(z_0), segment 2's phi0 - W tanh(z_0) (W in rad) | - (argument of tanh) |
    | 1 | feedback signal z_1: the same for segments 1 (+W) and 3 (-W) | - |
    | 2 (``target_heading`` only) | turn input u in [-1, 1] (positive turns left; not in the control cost) | - |

    The action is held for ``frame_skip`` sample periods (10 ms each by default). The
    actuators are rate-limited (:class:`~origami_mj.envs._actuation.FoldRateLimit`,
    applied once per sample period): every actuated crease's rest angle moves at most
    ``max_fold_rate`` rad/s toward the commanded one (by default twice the teacher
    gait's peak rest-angle rate, ``env.gait_fold_rate``: the text has no prototype of
    this robot); the crease moment is bounded because abs(W tanh(z)) <= abs(W). NaN, a
    non-numeric value or a wrong shape raise ``ValueError``; +-inf and values outside
    the box are clipped to it (the control cost is charged on the clipped action).

    ## Observation Space
    ``Box(-inf, inf, (N_s + 3 + N_a + 1,), float64)``: N_s = 82 sensor creases and N_a =
    18 anchors by default (shape (104,)); with ``target_heading`` two more entries
    (106).

    | index | meaning | unit |
    |---|---|---|
    | 0 .. N_s-1 | sensor (fold) crease angles at the step's last physics step minus their rest angles: the reservoir state | rad |
    | N_s .. N_s+2 | velocity of the vertices' centre of mass (x, y, z) | m/s |
    | next N_a | anchor states (1 gripping, 0 released) | - |
    | next | z of the body's mean facet normal, signed so that the rest state is +1 (< 0: flipped) | - |
    | last 2 (``target_heading`` only) | sin, cos of the target heading minus the body's heading | - |

    ## Rewards
    ``reward = reward_forward + reward_ctrl + reward_fall``:

    * ``reward_forward = forward_reward_weight * v``, v the centre of mass's mean speed
      over the step along +y (along the target heading when one is given), m/s;
    * ``reward_ctrl = -ctrl_cost_weight * |z|^2``, z the step's (clipped) feedback
      signals (without the turn input);
    * ``reward_fall`` is 0 in this env (a fall forfeits nothing).

    ``info`` holds the three terms and ``com`` (the centre of mass, m; absent on a
    diverged step), ``com_speed`` (its speed over the step, m/s), ``anchored`` (the
    number of anchors gripping) and ``unphysical_speed``: True when ``com_speed``
    exceeds ``max_fold_rate`` times the body's largest span, more than folding can move
    a body that does not slide.

    ## Starting State
    ``reset`` returns the robot to its stress-free reference state at rest (t = 0, zero
    controls, every anchor released; the pattern is lifted so its lowest vertex's
    contact sphere touches the ground, and gravity loads it from there) and the rate
    limiter to the rest angles. With ``reset_noise_scale`` > 0 every free vertex
    coordinate is displaced by an independent uniform draw U(-reset_noise_scale,
    reset_noise_scale) (m) from the env's ``np_random`` (seeded by ``reset(seed=...)``),
    and then, if the lowest vertex's contact sphere went below the ground, the body is
    raised until it touches it. The anchors are then switched from the reset state's
    crease angles. ``info`` holds ``com``, the centre of mass (3 floats, m). The turn
    input is reset to 0.

    ## Episode End
    Truncated by ``TimeLimit`` after the registered ``max_episode_steps`` = 400 steps
    (``gymnasium.make(..., max_episode_steps=N)`` changes it; the env itself never
    truncates). Terminated when the body flips (its
    mean facet normal turns below the horizontal: ``info["terminated_by"] = "flipped"``)
    or the simulation diverges: a non-finite state, a MuJoCo numerical warning or a
    clock that was reset, or the lattice plugin's per-step watch (a bar strained past
    ``max_strain``, a crease farther than the scene's ``max_excursion`` from its rest
    angle): ``info["terminated_by"] = "diverged"`` and ``info["diverged"]`` says why
    (both keys are present only on a step that ends the episode); the observation of
    that step is zeros.

    ## Arguments
    | name | type | default | meaning (with units) |
    |---|---|---|---|
    | ``frame_skip`` | int | 5 | sample periods per env step (>= 1; 5 x 10 ms = 50 ms by default) |
    | ``action_limit`` | float | 2.0 | the action box's bound on each feedback signal, dimensionless (> 0) |
    | ``forward_reward_weight`` | float | 1000.0 | weight of the forward speed, reward per m/s (finite; 1000 makes 1 mm/s worth 1 per step) |
    | ``ctrl_cost_weight`` | float | 0.01 | weight of the control cost, reward per unit of z^2 (finite) |
    | ``reset_noise_scale`` | float | 0.0 | half-width of the uniform vertex displacement at reset, m (>= 0) |
    | ``max_strain`` | float | 0.5 | a bar whose strain abs(l/L0 - 1) exceeds this ends the episode as diverged (> 0, or ``math.inf``: no bound) |
    | ``default_camera_config`` | dict or None | None | FrameRenderer keyword arguments (``azimuth``, ``elevation`` in degrees, ``zoom``, ``style``, ``color_by``, ``fill``, ``strain_scale``) over ``{'azimuth': 30.0, 'elevation': -30.0}`` |
    | ``render_mode`` | str or None | None | ``'rgb_array'`` (frames, headless) or ``'human'`` (MuJoCo's passive viewer, needs a display) |
    | ``width`` | int | 480 | frame width, pixels, in [1, 8192] |
    | ``height`` | int | 360 | frame height, pixels, in [1, 8192] |
    | ``max_fold_rate`` | float or None | None | the rest-angle actuators' rate limit, rad/s (> 0); None: twice ``env.gait_fold_rate`` |
    | ``target_heading`` | float or None | None | direction to crawl in, rad counter-clockwise from +y (finite); None: +y, no turn input |

    Robot arguments (passed to
    :class:`~origami_mj.robots.miura_crawler.robot.MiuraCrawler` through
    ``**crawler_kwargs``, and by it to
    :class:`~origami_mj.robots.reservoir_robot.ReservoirRobot`):

    | name | type | default | meaning (with units) |
    |---|---|---|---|
    | ``frequency`` | float | 0.5 | frequency of the harmonic teacher signals, Hz (> 0) |
    | ``ridge_stiffness`` | float | 10.0 | factor on the fold stiffness of the ridge's creases (> 0) |
    | ``anchors`` | bool | True | False leaves every vertex to friction alone (then N_a = 0) |
    | ``grip_at`` | float | 0.02 | an anchor grips when its crease is folded this far beyond rest, rad |
    | ``release_at`` | float | -0.02 | an anchor releases below this, rad (<= ``grip_at``) |
    | ``friction`` | float | 0.05 | ground friction coefficient of the vertices (>= 0) |
    | ``rows`` | int | 9 | vertex rows along the body ((rows - 1) / 2 segments, an even number) |
    | ``strip_columns`` | int | 3 | vertex columns of each strip |
    | ``pattern_kwargs`` | dict or None | None | other arguments of :func:`~origami_mj.robots.miura_crawler.pattern.miura_crawler` |
    | ``turn_anchor_lead`` | float | pi/4 | phase lead of the inner half's anchor switching while a turn input acts, rad of the gait's cycle (in [-pi, pi]) |
    | ``amplitude`` | float | 1.0 | amplitude of the teacher signals z (> 0) |
    | ``sensors`` | hinge indices or None | None | ReservoirRobot's: the hinges read as the reservoir state (the observation's crease angles); None: every fold crease |
    | ``material`` | str | ``'appendix'`` | ReservoirRobot's: ``'appendix'`` (Appendix C.1/C.2's numbers in SI) or ``'table'`` (Table 5.1 in SI, Earth gravity) |
    | ``seed`` | int | 0 | ReservoirRobot's: seeds C.1's random fold-crease stiffness draw (and the readout noise) |
    | ``feedback_weights`` | float, sequence or None | None | ReservoirRobot's: W per feedback channel, rad; None: the in-range cap of :func:`~origami_mj.reservoir.feedback_weight` (the largest W that keeps every rest angle in [weight_margin, 2 pi - weight_margin]) |
    | ``gravity`` | 3 floats or None | None | ReservoirRobot's: gravity vector, m/s^2; None: the material's |
    | ``node_radius`` | float | 5e-4 | ReservoirRobot's: radius of each vertex's contact sphere, m |
    | ``contact`` | bool | True | ReservoirRobot's: False drops the ground and the anchors (the robot in free fall) |
    | ``timestep`` | float | 0.01 | integrator step, s: this env's default is one step per sample period (ReservoirRobot's own default is 0.002, the reference model of the robot; ``timestep=0.002`` or ``preset='balanced'`` gives it) |
    | ``sample_period`` | float | 0.01 | ReservoirRobot's: s per sample period (the fold-rate filter's and the anchors' update; an env step is ``frame_skip`` of them), a whole multiple of the timestep |
    | ``weight_margin`` | float | 0.2 | ReservoirRobot's: margin of the default feedback weights, rad |
    | ``preset`` | str or None | None | ReservoirRobot's: ``'fast'`` (5 ms), ``'balanced'`` (2 ms) or ``'reference'`` (0.5 ms): overrides ``timestep`` |
    | ``stiffness_scale`` | float | 1.0 | ReservoirRobot's: factor on every hinge stiffness of the appendix material (> 0) |
    | ``integrator`` | str | ``'Euler'`` | ReservoirRobot's: ``'Euler'``, ``'implicitfast'`` or ``'implicit'`` |
    | ``crease_k_range`` | (lo, hi) or None | (0.005, 0.5) | ReservoirRobot's: the appendix material's fold-crease stiffness, drawn from U(lo, hi) (appendix units) with ``seed``; None: Table 5.1's uniform k_b |
    | ``friction_cone`` | str | ``'elliptic'`` | the Scene's: MuJoCo's friction cone, ``'elliptic'`` (this env's default: the Coulomb cone itself, the solver's fewest iterations) or ``'pyramidal'`` (the robot's and MuJoCo's default) |
    | ``**scene_kwargs`` |  |  | ReservoirRobot's: other :class:`~origami_mj.mjcf.scene.Scene` fields, e.g. ``node_mass`` (kg per vertex; the appendix material's 0.01) |

    MiuraCrawler sets ReservoirRobot's ``anchors``, ``friction`` and ``crease_scale``
    itself (``crease_scale`` is not an argument here).

    ## Version History
    * v0: initial version
    * v0, unreleased: ``episode_seconds`` is gone: the episode's length is the
      registered ``max_episode_steps`` (400), truncated by ``TimeLimit``.
    * v0, unreleased: every constructor argument is keyword-only (a positional argument
      is a ``ValueError``).
    * v0, unreleased: the common arguments are checked at construction (reward weights
      finite, ``width`` / ``height`` integers in [1,
      8192], ``max_strain`` > 0 or ``math.inf``, ``target_heading`` a finite number in
      rad), a bad value is a ``ValueError``.
    * v0, unreleased: the env pickles as its constructor's keyword arguments (the
      robot's included); the copy is a new env, not yet reset.
    * v0, unreleased: the default ``timestep`` is 0.01 s, one physics step per sample
      period (it was the robot's 0.002 s): the crawl and the turns hold (docs/lab-log.md),
      ~3x the env steps per second; ``timestep=0.002`` gives the previous env.
    * v0, unreleased: the default ``friction_cone`` is ``'elliptic'`` (MuJoCo's exact
      Coulomb cone; the robot's default is MuJoCo's pyramid): the crawl and the turns hold
      (docs/lab-log.md), ~1.2x the env steps per second; ``friction_cone='pyramidal'``
      gives the previous env.
    """

    travel_axis = 1

    def __init__(self, *, frame_skip: int = 5, action_limit: float = 2.0,
                 forward_reward_weight: float = 1000.0, ctrl_cost_weight: float = 0.01,
                 reset_noise_scale: float = 0.0, max_strain: float = 0.5,
                 default_camera_config: dict | None = None, render_mode: str | None = None,
                 width: int = 480, height: int = 360, max_fold_rate: float | None = None,
                 target_heading: float | None = None,
                 # the robot's (MiuraCrawler's, then ReservoirRobot's)
                 frequency: float = 0.5, ridge_stiffness: float = 10.0,
                 anchors: bool = True, grip_at: float = 0.02, release_at: float = -0.02,
                 friction: float = 0.05, rows: int = 9, strip_columns: int = 3,
                 pattern_kwargs: dict | None = None, turn_anchor_lead: float = math.pi / 4,
                 amplitude: float = 1.0, sensors=None, material: str = "appendix",
                 seed: int = 0, feedback_weights=None, gravity=None,
                 node_radius: float = 5e-4, contact: bool = True,
                 timestep: float = ENV_TIMESTEP, sample_period: float = 0.01, weight_margin: float = 0.2,
                 preset: str | None = None, stiffness_scale: float = 1.0,
                 integrator: str = "Euler", crease_k_range=(0.005, 0.5),
                 friction_cone: str = ENV_FRICTION_CONE, **scene_kwargs):
        self.robot = MiuraCrawler(
            frequency=frequency, ridge_stiffness=ridge_stiffness, anchors=anchors,
            grip_at=grip_at, release_at=release_at, friction=friction, rows=rows,
            strip_columns=strip_columns, pattern_kwargs=pattern_kwargs,
            turn_anchor_lead=turn_anchor_lead, amplitude=amplitude, sensors=sensors,
            material=material, seed=seed, feedback_weights=feedback_weights,
            gravity=gravity, node_radius=node_radius, contact=contact, timestep=timestep,
            sample_period=sample_period, weight_margin=weight_margin, preset=preset,
            stiffness_scale=stiffness_scale, integrator=integrator,
            crease_k_range=crease_k_range, friction_cone=friction_cone, **scene_kwargs)
        self._setup(frame_skip=frame_skip, action_limit=action_limit,
                    forward_reward_weight=forward_reward_weight,
                    ctrl_cost_weight=ctrl_cost_weight, reset_noise_scale=reset_noise_scale,
                    max_strain=max_strain, render_mode=render_mode, width=width,
                    height=height,
                    camera_config=camera_config({"azimuth": 30.0, "elevation": -30.0},
                                                default_camera_config, FRAME_CAMERA),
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
