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

from origami_mj.envs._base import FRAME_CAMERA, camera_config, chosen_env
from origami_mj.envs._ground_robot import GroundRobotEnv
from origami_mj.envs.quadruped_reduced import ReducedQuadrupedEnv
from origami_mj.robots.quadruped.robot import OrigamiQuadruped


class _ByDesign:
    """The default of a robot argument that ``design`` sets (``'walking'`` and ``'text'``
    differ, see the Arguments table): passed on to the robot only when given."""

    def __repr__(self) -> str:
        return "BY_DESIGN"


BY_DESIGN = _ByDesign()


class OrigamiQuadrupedEnv(GroundRobotEnv):
    """Walk forward (+x) by driving the four legs' feedback creases.

    ## Description
    The arc-Miura quadruped of Section 5.6.2 (Appendix C.3) on flat ground,
    :class:`origami_mj.robots.quadruped.robot.OrigamiQuadruped`: four mirror-symmetric 4
    x 7 arc-Miura legs (1 front-left, 2 front-right, 3 rear-left, 4 rear-right; front =
    +x, left = +y) on a Miura body with a bridge. By default its ``'walking'`` design:
    two feedback crease groups per leg (swing: the creases where the leg joins the body;
    lift: the tip's straight and the middle column's zig-zag creases), 10 mg vertices
    under Earth's gravity, 0.125 ms steps; ``design='text'`` gives Section 5.6.2's one
    group per leg on the appendix material (1 ms steps). Both stand on friction 0.4 with
    hinges 10x the appendix material's stiffness (``stiffness_scale``). The agent
    commands the groups' signals, the part the reservoir's readout plays in closed loop
    (Eq. 5.16). ``teacher_action()`` returns the teacher signals at the current time:
    the gait's leg signals of Eqs. 5.21-5.23 (``gait``, default ``'trot'``) and, for the
    walking design, the lift signals.

    ## Action Space
    ``Box(-action_limit, action_limit, (C,), float64)``: C = 8 for the walking design
    (default ``Box(-2, 2, (8,))``), 4 for ``design='text'``.

    | index | meaning | unit |
    |---|---|---|
    | 0 .. 3 | feedback signal z of leg 1-4's swing group (the only group with ``design='text'``): its creases' rest angles become phi0 + s W tanh(z), s = +-1 per crease, W in rad | - (argument of tanh) |
    | 4 .. 7 (walking design) | feedback signal z of leg 1-4's lift group | - |

    The action is held for ``frame_skip`` sample periods (10 ms each by default). The
    actuators are rate-limited (:class:`~origami_mj.envs._actuation.FoldRateLimit`,
    applied once per sample period): every actuated crease's rest angle moves at most
    ``max_fold_rate`` rad/s toward the commanded one (by default twice the teacher
    gait's peak rest-angle rate, ``env.gait_fold_rate``: the text has no prototype of
    this robot); the crease moment is bounded because abs(W tanh(z)) <= abs(W). NaN, a
    non-numeric value or a wrong shape raise ``ValueError``; +-inf and values outside
    the box are clipped to it (the control cost is charged on the clipped action).

    ## Observation Space
    ``Box(-inf, inf, (N_s + 3 + N_a + 1,), float64)``: N_s = 253 sensor creases and N_a
    = 0 anchors by default (shape (257,)); 16 foot anchors with ``anchors=True`` (273);
    with ``phase_observation=True`` two more entries.

    | index | meaning | unit |
    |---|---|---|
    | 0 .. N_s-1 | sensor (fold) crease angles at the step's last physics step minus their rest angles: the reservoir state | rad |
    | N_s .. N_s+2 | velocity of the vertices' centre of mass (x, y, z) | m/s |
    | next N_a | foot anchor states (1 gripping, 0 released) | - |
    | next | z of the body's mean facet normal, signed so that the rest state is +1 (< 0: flipped) | - |
    | last 2 (``phase_observation=True``) | sin, cos of 2 pi f t, f = ``robot.frequency`` (the gait frequency, 1.5 Hz walking, 1 Hz text), t the simulation time since reset | - |

    ``phase_observation=True`` appends a gait clock, what a central pattern generator
    gives a legged controller; the teacher's signals are linear in it (sin(wt + p) = cos
    p sin wt + sin p cos wt).

    ## Rewards
    ``reward = reward_forward + reward_ctrl + reward_fall``:

    * ``reward_forward = forward_reward_weight * v_x``, v_x the centre of mass's mean
      speed over the step along +x, m/s;
    * ``reward_ctrl = -ctrl_cost_weight * |z|^2``, z the step's (clipped) action;
    * ``reward_fall``: with ``fall_forfeits_progress`` (the default), on the step that
      ends the episode by a flip or a fall, minus the episode's forward reward so far
      (this step's included) where that is positive; otherwise 0. Without it a policy
      can score by diving forward.

    ``info`` holds the three terms and ``com`` (the centre of mass, m; absent on a
    diverged step), ``com_speed`` (its speed over the step, m/s), ``anchored`` (the
    number of feet gripping) and ``unphysical_speed``: True when ``com_speed`` exceeds
    ``max_fold_rate`` times the body's largest span, more than folding can move a body
    that does not slide. The lab log, docs/lab-log.md, has the reward terms of the
    teacher gait and of random actions.

    ## Starting State
    ``reset`` returns the robot to its stress-free reference state at rest (t = 0, zero
    controls, every anchor released; the pattern is lifted so its lowest vertex's
    contact sphere touches the ground, and gravity loads it from there) and the rate
    limiter to the rest angles. With ``reset_noise_scale`` > 0 every free vertex
    coordinate is displaced by an independent uniform draw U(-reset_noise_scale,
    reset_noise_scale) (m) from the env's ``np_random`` (seeded by ``reset(seed=...)``),
    and then, if the lowest vertex's contact sphere went below the ground, the body is
    raised until it touches it. The anchors are then switched from the reset state's
    crease angles. ``info`` holds ``com``, the centre of mass (3 floats, m).

    ## Episode End
    Truncated by ``TimeLimit`` after the registered ``max_episode_steps`` = 400 steps
    (``gymnasium.make(..., max_episode_steps=N)`` changes it; the env itself never
    truncates). Terminated when the body flips (its
    mean facet normal turns below the horizontal: ``info["terminated_by"] =
    "flipped"``), tilts more than ``fall_tilt`` from vertical (``"fell"``), or the
    simulation diverges: a non-finite state, a MuJoCo numerical warning or a clock that
    was reset, or the lattice plugin's per-step watch (a bar strained past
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
    | ``default_camera_config`` | dict or None | None | FrameRenderer keyword arguments (``azimuth``, ``elevation`` in degrees, ``zoom``, ``style``, ``color_by``, ``fill``, ``strain_scale``) over ``{'azimuth': 150.0, 'elevation': -20.0}`` |
    | ``render_mode`` | str or None | None | ``'rgb_array'`` (frames, headless) or ``'human'`` (MuJoCo's passive viewer, needs a display) |
    | ``width`` | int | 480 | frame width, pixels, in [1, 8192] |
    | ``height`` | int | 360 | frame height, pixels, in [1, 8192] |
    | ``max_fold_rate`` | float or None | None | the rest-angle actuators' rate limit, rad/s (> 0); None: twice ``env.gait_fold_rate`` |
    | ``phase_observation`` | bool | False | append the gait clock (sin, cos of 2 pi f t) to the observation |
    | ``fall_tilt`` | float | 0.5 | the episode ends when the body's mean facet normal tilts more than this from vertical, rad (in (0, pi/2]; pi/2: only a flip ends it) |
    | ``fall_forfeits_progress`` | bool | True | a fall or flip costs the episode's forward reward so far, if positive (``reward_fall``) |
    | ``model`` | str | ``'lattice'`` | ``'lattice'`` (this robot, the reference) or ``'reduced'``: the same task on :class:`~origami_mj.envs.quadruped_reduced.ReducedQuadrupedEnv`, a rigid body on four two-joint legs calibrated to the lattice's gaits (2 ms steps, ~70x the lattice's env steps/s; the crease angles it observes are a fitted estimate). Of the arguments below it takes the env's and ``gait``, ``friction``, ``timestep`` (default 2e-3) and ``integrator`` (default ``'implicitfast'``), and its own two rows |
    | ``observation`` | str | ``'creases'`` | ``model='reduced'`` only: ``'creases'`` (the lattice's layout, the crease angles estimated) or ``'state'`` (the reduced model's own 39-dim state) |
    | ``params`` | ReducedParams or None | None | ``model='reduced'`` only: the reduced model's calibrated parameters (None: the calibration's, ``REDUCED_PARAMS``) |

    Robot arguments (passed to
    :class:`~origami_mj.robots.quadruped.robot.OrigamiQuadruped` through
    ``**quadruped_kwargs``, and by it to
    :class:`~origami_mj.robots.reservoir_robot.ReservoirRobot`); "by ``design``": the
    default comes from :data:`~origami_mj.robots.quadruped.designs.DESIGNS`:

    | name | type | default | meaning (with units) |
    |---|---|---|---|
    | ``gait`` | str | ``'trot'`` | ``'walk'``, ``'trot'`` or ``'bound'``: the teacher signals of ``teacher_action()`` |
    | ``design`` | str | ``'walking'`` | ``'walking'`` or ``'text'``: the defaults of the arguments below given as None |
    | ``frequency`` | float or None | None | gait frequency, Hz (> 0); None by ``design``: 1.5 walking, 1.0 text |
    | ``leg_creases`` | str or None | None | ``'swing_lift'`` (two groups per leg), ``'hip'`` (the swing group alone) or ``'fold'`` (all folded creases of the leg, one group); None by ``design``: ``'swing_lift'`` walking, ``'hip'`` text |
    | ``feedback_weights`` | float, 4 floats, ``'cap'`` or None | None | W of the swing (or only) groups, rad (> 0, scalar or one per leg; ``'cap'``: the in-range cap, one-group designs only); None by ``design``: 1.0 walking, 0.5 text |
    | ``lift_weight`` | float or None | None | W of the lift groups, rad (> 0; ``'swing_lift'`` only); None: 0.5 |
    | ``lift_phase`` | float or None | None | a front leg's lift signal is its swing signal shifted by ``-lift_phase``, a rear leg's by ``+lift_phase``, rad (``'swing_lift'`` only); None: pi/4 |
    | ``friction`` | float | 0.4 | Coulomb coefficient of the vertices on the ground (>= 0) |
    | ``anchors`` | bool | False | True adds ideal foot anchors (connect equalities switched on the legs' fold rate) |
    | ``grip_at`` | float | 0.05 | foot anchors' grip threshold (rad/s with ``on_rate``, else rad) |
    | ``release_at`` | float | -0.05 | foot anchors' release threshold (same unit, <= ``grip_at``) |
    | ``stance_sign`` | float | -1.0 | +1 or -1: the sense of the stance half-cycle |
    | ``on_rate`` | bool | True | switch the foot anchors on the fold rate (else on the fold) |
    | ``stiffness_scale`` | float | 10.0 | hinge stiffness over the appendix material's (> 0) |
    | ``timestep`` | float or None | None | integrator step, s; None by ``design``: 1.25e-4 walking, 1e-3 text |
    | ``preset`` | str or None | None | ``'fast'``, ``'balanced'`` or ``'reference'``: the design's timestep preset (walking: 1.25e-4, 1e-4, 5e-5 s; text: 5e-3, 2e-3, 5e-4 s); overrides ``timestep`` |
    | ``pattern_kwargs`` | dict or None | None | arguments of :func:`~origami_mj.robots.quadruped.pattern.arc_miura_quadruped` |
    | ``sensors`` | hinge indices or None | None | ReservoirRobot's: the hinges read as the reservoir state (the observation's crease angles); None: every fold crease |
    | ``material`` | str | ``'appendix'`` | ReservoirRobot's: ``'appendix'`` (Appendix C.1/C.2's numbers in SI) or ``'table'`` (Table 5.1 in SI, Earth gravity) |
    | ``seed`` | int | 0 | ReservoirRobot's: seeds C.1's random fold-crease stiffness draw (and the readout noise) |
    | ``gravity`` | 3 floats or None | by ``design`` | ReservoirRobot's: gravity vector, m/s^2; ``'walking'``: Earth's (0, 0, -9.81), ``'text'``: None, the material's |
    | ``node_radius`` | float | 5e-4 | ReservoirRobot's: radius of each vertex's contact sphere, m |
    | ``contact`` | bool | True | ReservoirRobot's: False drops the ground and the anchors (the robot in free fall) |
    | ``sample_period`` | float | 0.01 | ReservoirRobot's: s per sample period (the fold-rate filter's and the anchors' update; an env step is ``frame_skip`` of them), a whole multiple of the timestep |
    | ``weight_margin`` | float | 0.2 | ReservoirRobot's: margin of the default feedback weights, rad |
    | ``crease_scale`` | float or sequence | 1.0 | ReservoirRobot's: factor on the fold creases' stiffness, scalar or one per fold crease (> 0) |
    | ``integrator`` | str | ``'Euler'`` | ReservoirRobot's: ``'Euler'``, ``'implicitfast'`` or ``'implicit'`` |
    | ``crease_k_range`` | (lo, hi) or None | by ``design`` | ReservoirRobot's: the appendix material's fold-crease stiffness, drawn from U(lo, hi) (appendix units) with ``seed``; ``'walking'``: None (Table 5.1's uniform k_b, a left/right mirror-symmetric robot), ``'text'``: (0.005, 0.5) |
    | ``**scene_kwargs`` |  |  | ReservoirRobot's: other :class:`~origami_mj.mjcf.scene.Scene` fields, e.g. ``node_mass`` (kg per vertex; ``'walking'``: 1e-5, ``'text'``: the appendix material's 0.01) |

    ## Version History
    * v0: initial version
    * v0, unreleased: ``episode_seconds`` is gone: the episode's length is the
      registered ``max_episode_steps`` (400), truncated by ``TimeLimit``.
    * v0, unreleased: every constructor argument is keyword-only (a positional argument
      is a ``ValueError``).
    * v0, unreleased: the common arguments are checked at construction (reward weights
      finite, ``width`` / ``height`` integers in [1,
      8192], ``max_strain`` > 0 or ``math.inf``), a bad value is a ``ValueError``.
    * v0, unreleased: the env pickles as its constructor's keyword arguments (the
      robot's included); the copy is a new env, not yet reset.
    """

    travel_axis = 0

    def __init__(self, *, frame_skip: int = 5, action_limit: float = 2.0,
                 forward_reward_weight: float = 1000.0, ctrl_cost_weight: float = 0.01,
                 reset_noise_scale: float = 0.0, max_strain: float = 0.5,
                 default_camera_config: dict | None = None, render_mode: str | None = None,
                 width: int = 480, height: int = 360, max_fold_rate: float | None = None,
                 phase_observation: bool = False, fall_tilt: float = 0.5,
                 fall_forfeits_progress: bool = True,
                 # the robot's (OrigamiQuadruped's, then ReservoirRobot's)
                 gait: str = "trot", design: str = "walking", frequency=None,
                 leg_creases=None, feedback_weights=None, lift_weight=None,
                 lift_phase=None, friction: float = 0.4, anchors: bool = False,
                 grip_at: float = 0.05, release_at: float = -0.05,
                 stance_sign: float = -1.0, on_rate: bool = True,
                 stiffness_scale: float = 10.0, timestep=None, preset: str | None = None,
                 pattern_kwargs: dict | None = None, sensors=None,
                 material: str = "appendix", seed: int = 0, gravity=BY_DESIGN,
                 node_radius: float = 5e-4, contact: bool = True,
                 sample_period: float = 0.01, weight_margin: float = 0.2, crease_scale=1.0,
                 integrator: str = "Euler", crease_k_range=BY_DESIGN, **scene_kwargs):
        # gravity and crease_k_range default by design: passed on only when given
        by_design = {k: v for k, v in (("gravity", gravity),
                                       ("crease_k_range", crease_k_range))
                     if v is not BY_DESIGN}
        self.robot = OrigamiQuadruped(
            gait=gait, design=design, frequency=frequency, leg_creases=leg_creases,
            feedback_weights=feedback_weights, lift_weight=lift_weight,
            lift_phase=lift_phase, friction=friction, anchors=anchors, grip_at=grip_at,
            release_at=release_at, stance_sign=stance_sign, on_rate=on_rate,
            stiffness_scale=stiffness_scale, timestep=timestep, preset=preset,
            pattern_kwargs=pattern_kwargs, sensors=sensors, material=material, seed=seed,
            node_radius=node_radius, contact=contact, sample_period=sample_period,
            weight_margin=weight_margin, crease_scale=crease_scale, integrator=integrator,
            **by_design, **scene_kwargs)
        self._setup(frame_skip=frame_skip, action_limit=action_limit,
                    forward_reward_weight=forward_reward_weight,
                    ctrl_cost_weight=ctrl_cost_weight, reset_noise_scale=reset_noise_scale,
                    max_strain=max_strain, render_mode=render_mode, width=width,
                    height=height,
                    camera_config=camera_config({"azimuth": 150.0, "elevation": -20.0},
                                                default_camera_config, FRAME_CAMERA),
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


def quadruped_env(*args, model: str = "lattice", **kwargs):
    return chosen_env(quadruped_env, "model", model, args, kwargs, "'lattice' (the arc-Miura "
                      "lattice, the reference) or 'reduced' (a rigid body on four two-joint "
                      "legs, calibrated to it)")


# the id's entry point: the docstring is the env's (its Arguments table has ``model``)
quadruped_env.__doc__ = OrigamiQuadrupedEnv.__doc__
#: the class :func:`quadruped_env` makes, by model (the docstring tests read their arguments)
quadruped_env.env_classes = {"lattice": OrigamiQuadrupedEnv, "reduced": ReducedQuadrupedEnv}
