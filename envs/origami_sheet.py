"""``origami_mj/OrigamiSheet-v0``: any crease pattern (a FOLD file, a FOLD document or a
``CreasePattern``) driven by its named crease groups: fold it to its target state, or
crawl on the ground.

The robot is :class:`origami_mj.robots.sheet.SheetRobot`. The id's entry point
:func:`OrigamiSheetEnv` makes one of two envs by ``task``: :class:`OrigamiSheetFoldEnv`
(``'fold'``, a :class:`~origami_mj.envs._reservoir_robot_env.ReservoirRobotEnv`: the
sheet held in space, rewarded by its crease-angle error to the target) or
:class:`OrigamiSheetCrawlEnv` (``'crawl'``, a
:class:`~origami_mj.envs._ground_robot.GroundRobotEnv`: the locomotion task on the
ground). What the two share (the sheet robot from any pattern, its commanded creases)
is :class:`SheetParts`.
"""

from __future__ import annotations

import mujoco
import numpy as np
from gymnasium import spaces

from origami_mj.envs._base import chosen_env
from origami_mj.envs._ground_robot import GroundRobotEnv
from origami_mj.envs._reservoir_robot_env import ReservoirRobotEnv
from origami_mj.patterns.pattern_source import as_pattern
from origami_mj.patterns.square_twist import square_twist_fold
from origami_mj.robots.sheet import SheetRobot
from origami_mj.validation import require

__all__ = ["TASKS", "OrigamiSheetCrawlEnv", "OrigamiSheetEnv", "OrigamiSheetFoldEnv",
           "SheetParts"]

TASKS = ("fold", "crawl")

#: each task's own arguments (the others are both tasks')
TASK_ARGUMENTS = {"fold": ("fold_error_weight",),
                  "crawl": ("forward_reward_weight", "travel_axis", "gravity")}

_CAMERA = {"azimuth": 30.0, "elevation": -30.0}


def OrigamiSheetEnv(*args, task: str = "fold", **kwargs):
    """Fold any crease pattern to its target state, or crawl with it on the ground.

    ## Description
    Any crease pattern: a FOLD file (``pattern="sheet.fold"``), a FOLD document (a
    dict) or a :class:`~origami_mj.patterns.pattern.CreasePattern`, read by
    :func:`~origami_mj.patterns.from_fold`, built as a bar-and-hinge lattice
    (:class:`~origami_mj.robots.sheet.SheetRobot`, a
    :class:`~origami_mj.robots.reservoir_robot.ReservoirRobot` without anchors, the
    appendix material by default). Its named crease groups (``groups``; by default one
    per assignment group the pattern has among ``mountain``, ``valley``, ``flat``,
    ``unassigned``) are the actuators. The target state is the pattern's
    ``target_angles`` (a FOLD file's ``edges_foldAngle``; M -180 deg and V +180 deg where
    absent) at ``target_percent``: a crease's command is phi_c = pi + p/100 (phi_target
    - pi), as :func:`origami_mj.fold` and Origami Simulator's fold slider.

    * ``task='fold'``: the sheet in space without gravity or contact, held by the three
      nodes of its centre facet (which removes the rigid-body motions and constrains no
      fold); the reward is minus the mean squared error of the crease angles against
      their commands. ``target_action()`` is the signal that puts every rest angle on
      its command.
    * ``task='crawl'``: the sheet lies on the ground (point contact of every vertex,
      Coulomb friction, the material's gravity); the reward is the forward speed of its
      centre of mass along ``travel_axis``. ``teacher_action()`` is the robot's teacher
      signal (every group folding to the command and back at ``frequency``).

    The material is ReservoirRobot's (``material='appendix'``: Appendix C.1/C.2's numbers
    in SI, the ground robots' material, 2 ms steps), whose folding modes are slow: a flat
    9 x 9 Miura under its target action is within about 0.1 rad of its command after
    some 10 s. ``material='table', timestep=2e-4`` (Table 5.1 in SI, stiffer and
    faster) follows the command within 0.1 rad in 0.2 s, at about 7x the cost per step.

    ## Action Space
    ``Box(-action_limit, action_limit, (n_groups,), float64)``.

    | index | meaning | unit |
    |---|---|---|
    | g | signal z_g of group g: each of its creases i gets the rest angle phi0_i + W f_i tanh(z_g) | - (argument of tanh) |

    W (``fold_weight``, rad, < pi) is one weight for the sheet; f_i = d_i / D in [-1, 1]
    is crease i's share, d_i = phi_c,i - phi0_i its commanded fold and D the largest
    |d_i| over the actuated creases, so one signal z* = artanh(D / W) on every group
    puts each actuated crease's rest angle on its command (a crease with no commanded
    fold, as a flat F crease of a flat sheet, has f_i = 1). The default W is the largest
    that keeps every rest angle in [0.2, 2 pi - 0.2] rad (ReservoirRobot's in-range cap:
    the facets cannot be commanded through each other; 2.94 rad for a flat sheet).

    The action is held for ``frame_skip`` sample periods (10 ms each by default). The
    actuators are rate- and moment-limited as in the other envs
    (:class:`~origami_mj.envs._actuation.FoldRateLimit`, applied once per sample
    period): a rest angle moves at most ``max_fold_rate`` rad/s toward its command, and
    the crease moment is bounded because abs(W f_i tanh(z)) <= W < pi. The default
    rate is twice the peak rest-angle rate of the robot's teacher signal
    (``env.gait_fold_rate`` = pi ``frequency`` D where the command is reachable): an actuator that folds the sheet to
    its command and back at 0.5 Hz (the Miura crawler's gait frequency) with a 2x
    margin, so the full command is reached in about 1 / (2 pi ``frequency``) s. NaN, a
    non-numeric value or a wrong shape raise ``ValueError``; +-inf and values outside
    the box are clipped to it.

    ## Observation Space
    ``task='fold'``: ``Box(-inf, inf, (N_s,), float64)``; ``task='crawl'``: ``Box(-inf,
    inf, (N_s + 4,), float64)``. N_s is the number of fold creases (M, V, F, U; not the
    facet hinges).

    | index | meaning | unit |
    |---|---|---|
    | 0 .. N_s-1 | dihedral angle of each fold crease in hinge order (continuous through 0 / 2 pi; pi flat), at the step's last physics step | rad |
    | N_s .. N_s+2 (crawl) | velocity of the vertices' centre of mass (x, y, z) | m/s |
    | N_s+3 (crawl) | z of the body's mean facet normal, signed so that the start state is +1 (< 0: flipped) | - |

    ## Rewards
    ``task='fold'``: ``reward = reward_fold + reward_ctrl``, ``reward_fold =
    -fold_error_weight * mean_i (phi_i - phi_c,i)^2`` over the fold creases with a
    command (rad^2); ``info["crease_error_rms"]`` and ``info["crease_error_max"]`` (rad)
    hold the error's RMS and largest magnitude (absent on a diverged step).

    ``task='crawl'``: ``reward = reward_forward + reward_ctrl + reward_fall``,
    ``reward_forward = forward_reward_weight * v``, v the centre of mass's mean speed
    along ``travel_axis`` over the step (m/s); ``reward_fall`` is 0. ``info`` holds
    ``com`` (m), ``com_speed`` (m/s), ``unphysical_speed`` (a speed above
    ``max_fold_rate`` times the body's largest span) and ``anchored`` (0: no anchors).

    Both: ``reward_ctrl = -ctrl_cost_weight * |z|^2``, z the (clipped) action.

    ## Starting State
    ``reset`` returns the sheet to the pattern's own state (a FOLD file's crease
    pattern: flat), stress-free, at rest (t = 0) and the rate limiter to the rest
    angles. On the ground (crawl) the pattern is lifted so its lowest vertex's contact
    sphere touches the ground and gravity loads it from there. With
    ``reset_noise_scale`` > 0 every free vertex coordinate is displaced by an
    independent uniform draw U(-reset_noise_scale, reset_noise_scale) (m) from the env's
    ``np_random`` (seeded by ``reset(seed=...)``); on the ground the body is then raised
    until it touches. ``info``: ``crease_error_rms`` (fold, rad) or ``com`` (crawl, m).

    ## Episode End
    Truncated by ``TimeLimit`` after the registered ``max_episode_steps`` = 200 steps
    (``gymnasium.make(..., max_episode_steps=N)`` changes it; the env itself never
    truncates). Terminated when the simulation
    diverges (a non-finite state, a MuJoCo numerical warning, or the lattice plugin's
    per-step watch: a bar strained past ``max_strain``, a crease farther than the
    scene's ``max_excursion`` from its rest angle): ``info["terminated_by"] =
    "diverged"`` and ``info["diverged"]`` says why; the observation of that step is
    zeros. On the ground also when the body flips (``"flipped"``).

    ## Arguments
    | name | type | default | meaning (with units) |
    |---|---|---|---|
    | ``pattern`` | str, path, dict or CreasePattern | None | the crease pattern: a ``.fold`` path, a FOLD document, or a CreasePattern; None: a square twist, ``square_twist_fold()`` |
    | ``groups`` | list of str or None | None | names of the pattern's crease groups to actuate, one action each (disjoint, fold creases only); None: its mountain, valley, flat and unassigned groups that are not empty |
    | ``task`` | str | ``'fold'`` | ``'fold'`` (reach the target state, held in space) or ``'crawl'`` (move forward on the ground) |
    | ``target_percent`` | float | 100.0 | p of the command phi_c = pi + p/100 (phi_target - pi), % in [0, 100] |
    | ``frame`` | int or None | None | the FOLD frame to read (a FOLD source only; see ``from_fold``) |
    | ``scale`` | float or None | None | metres per FOLD file unit (a FOLD source only; default by ``frame_unit``) |
    | ``frame_skip`` | int | 5 | sample periods per env step (>= 1; 5 x 10 ms = 50 ms by default) |
    | ``action_limit`` | float | 2.0 | the action box's bound on each signal, dimensionless (> 0) |
    | ``fold_error_weight`` | float | 1.0 | weight of the mean squared crease error (fold), reward per rad^2 (finite) |
    | ``forward_reward_weight`` | float | 1000.0 | weight of the forward speed (crawl), reward per m/s (finite; 1 mm/s is worth 1 per step) |
    | ``travel_axis`` | int | 0 | the forward direction of ``task='crawl'``: 0 = +x, 1 = +y |
    | ``ctrl_cost_weight`` | float | 0.01 | weight of the control cost, reward per unit of z^2 (finite) |
    | ``reset_noise_scale`` | float | 0.0 | half-width of the uniform vertex displacement at reset, m (>= 0) |
    | ``max_strain`` | float | 0.5 | a bar whose strain abs(l/L0 - 1) exceeds this ends the episode as diverged (> 0, or ``math.inf``) |
    | ``fold_weight`` | float or None | None | W, rad, in (0, pi); None: the in-range cap above |
    | ``max_fold_rate`` | float or None | None | the actuators' rest-angle rate limit, rad/s (> 0); None: twice ``env.gait_fold_rate`` |
    | ``frequency`` | float | 0.5 | frequency of the teacher signal, Hz (> 0); sets the default ``max_fold_rate`` |
    | ``default_camera_config`` | dict or None | None | FrameRenderer keyword arguments over ``{'azimuth': 30.0, 'elevation': -30.0}`` |
    | ``render_mode`` | str or None | None | ``'rgb_array'`` (frames, headless) or ``'human'`` (MuJoCo's passive viewer) |
    | ``width`` | int | 480 | frame width, pixels, in [1, 8192] |
    | ``height`` | int | 360 | frame height, pixels, in [1, 8192] |
    | ``sensors`` | hinge indices or None | None | ReservoirRobot's: the hinges read as the observation's crease angles; None: every fold crease |
    | ``material`` | str | ``'appendix'`` | ReservoirRobot's: ``'appendix'`` (Appendix C.1/C.2's numbers in SI) or ``'table'`` (Table 5.1 in SI, Earth gravity) |
    | ``seed`` | int | 0 | ReservoirRobot's: seeds C.1's random fold-crease stiffness draw |
    | ``friction`` | float | 0.5 | ReservoirRobot's: Coulomb friction of the vertices on the ground (crawl), >= 0 |
    | ``node_radius`` | float | 5e-4 | ReservoirRobot's: radius of each vertex's contact sphere, m |
    | ``timestep`` | float | 0.002 | ReservoirRobot's: integrator step, s |
    | ``sample_period`` | float | 0.01 | ReservoirRobot's: s per sample period (the rate limiter's update; an env step is ``frame_skip`` of them), a whole multiple of the timestep |
    | ``weight_margin`` | float | 0.2 | SheetRobot's: margin of the default ``fold_weight``, rad |
    | ``preset`` | str or None | None | ReservoirRobot's: ``'fast'`` (5 ms), ``'balanced'`` (2 ms) or ``'reference'`` (0.5 ms): overrides ``timestep`` |
    | ``stiffness_scale`` | float | 1.0 | ReservoirRobot's: factor on every hinge stiffness of the appendix material (> 0) |
    | ``crease_scale`` | float or sequence | 1.0 | ReservoirRobot's: factor on the fold creases' stiffness, scalar or one per fold crease (> 0) |
    | ``integrator`` | str | ``'Euler'`` | ReservoirRobot's: ``'Euler'``, ``'implicitfast'`` or ``'implicit'`` |
    | ``crease_k_range`` | (lo, hi) or None | (0.005, 0.5) | ReservoirRobot's: the appendix material's fold-crease stiffness, drawn from U(lo, hi) (appendix units) with ``seed`` |
    | ``gravity`` | 3 floats or None | None | ReservoirRobot's (crawl only; the fold task has none): gravity vector, m/s^2; None: the material's |
    | ``**scene_kwargs`` |  |  | ReservoirRobot's: other :class:`~origami_mj.mjcf.scene.Scene` fields, e.g. ``node_mass`` (kg per vertex) |

    ## Version History
    * v0: initial version
    * v0, unreleased: ``episode_seconds`` is gone: the episode's length is the
      registered ``max_episode_steps`` (200), truncated by ``TimeLimit``.
    """
    return chosen_env(OrigamiSheetEnv, "task", task, args, kwargs, f"one of {TASKS}",
                      TASK_ARGUMENTS)


class SheetParts:
    """What both tasks' envs share: the :class:`~origami_mj.robots.sheet.SheetRobot`
    built from any pattern, and its commanded creases (a mixin before the env base)."""

    task = "fold"

    def _build_sheet(self, *, pattern, groups, target_percent, frame, scale, fold_weight,
                     frequency, robot_kwargs) -> None:
        source = square_twist_fold() if pattern is None else pattern
        self.sheet = as_pattern(source, name="pattern", frame=frame, scale=scale)
        self.robot = SheetRobot(self.sheet, groups=groups, target_percent=target_percent,
                                fold_weight=fold_weight, frequency=frequency,
                                ground=self.task == "crawl", **robot_kwargs)

    def _commanded_creases(self) -> None:
        """After the base's set-up: which sensed creases have a command, and theirs."""
        r = self.robot
        # the observation's crease angles are absolute (the target is), not from rest
        self._rest = np.zeros(len(r.sensors))
        command = r.command[r.sensors]
        #: positions in the sensors of the creases with a command, and their commands
        self._scored = np.flatnonzero(np.isfinite(command))
        self._goal = command[self._scored]

    def target_action(self) -> np.ndarray:
        """The signals that put every actuated crease's rest angle on its command
        (:meth:`~origami_mj.robots.sheet.SheetRobot.fold_action`), clipped to the box."""
        a = self.robot.fold_action()
        return np.clip(a, self.action_space.low, self.action_space.high)

    def teacher_action(self) -> np.ndarray:
        """The robot's teacher signals at the current time (every group folding to the
        command and back at ``frequency``)."""
        return self.robot.targets([self.robot.data.time])[0]

    def crease_error(self) -> np.ndarray:
        """(creases with a command,) phi - phi_c of the current state, rad."""
        phi = self.robot.data.sensordata[:len(self.robot.sensors)]
        return phi[self._scored] - self._goal


class OrigamiSheetFoldEnv(SheetParts, ReservoirRobotEnv):
    """``OrigamiSheet-v0`` with ``task='fold'``: the sheet held in space by its centre
    facet, rewarded by minus the mean squared crease error to its commands (the
    arguments and spaces are :func:`OrigamiSheetEnv`'s, less the crawl's own)."""

    task = "fold"

    def __init__(self, *, pattern=None, groups=None, target_percent: float = 100.0,
                 frame=None, scale=None, frame_skip: int = 5, action_limit: float = 2.0,
                 fold_error_weight: float = 1.0, ctrl_cost_weight: float = 0.01,
                 reset_noise_scale: float = 0.0, max_strain: float = 0.5,
                 fold_weight: float | None = None, max_fold_rate: float | None = None,
                 frequency: float = 0.5, default_camera_config: dict | None = None,
                 render_mode: str | None = None, width: int = 480, height: int = 360,
                 # the robot's (ReservoirRobot's)
                 sensors=None, material: str = "appendix", seed: int = 0,
                 friction: float = 0.5, node_radius: float = 5e-4, timestep: float = 0.002,
                 sample_period: float = 0.01, weight_margin: float = 0.2,
                 preset: str | None = None, stiffness_scale: float = 1.0, crease_scale=1.0,
                 integrator: str = "Euler", crease_k_range=(0.005, 0.5),
                 **scene_kwargs):
        robot = dict(
            sensors=sensors, material=material, seed=seed, friction=friction,
            node_radius=node_radius, timestep=timestep, sample_period=sample_period,
            weight_margin=weight_margin, preset=preset, stiffness_scale=stiffness_scale,
            crease_scale=crease_scale, integrator=integrator,
            crease_k_range=crease_k_range, **scene_kwargs)
        self._build_sheet(pattern=pattern, groups=groups, target_percent=target_percent,
                          frame=frame, scale=scale, fold_weight=fold_weight,
                          frequency=frequency, robot_kwargs=robot)
        self._setup(frame_skip=frame_skip, action_limit=action_limit,
                    fold_error_weight=fold_error_weight, ctrl_cost_weight=ctrl_cost_weight,
                    reset_noise_scale=reset_noise_scale, max_strain=max_strain,
                    render_mode=render_mode, width=width, height=height,
                    camera_config={**_CAMERA, **(default_camera_config or {})},
                    max_fold_rate=max_fold_rate)
        self._commanded_creases()
        require(self._scored.size > 0, "pattern", self.sheet.name,
                "a pattern with commanded creases for task='fold' (target_angles or "
                "M/V/F assignments)")
        self.obs_dim = len(self.robot.sensors)
        self.observation_space = spaces.Box(-np.inf, np.inf, (self.obs_dim,),
                                            dtype=np.float64)

    def _obs(self) -> np.ndarray:
        return self.robot.data.sensordata[:len(self.robot.sensors)].astype(np.float64)

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        self._reset_robot(seed)
        r = self.robot
        mujoco.mj_forward(r.model, r.data)
        err = self.crease_error()
        return self._obs(), {"crease_error_rms": float(np.sqrt(np.mean(err * err)))}

    @classmethod
    def _outcome_batch(cls, envs, alive, obs, ended_by, info, step):
        e0 = envs[0]
        n = len(envs)
        fold, rms, worst = np.zeros(n), np.zeros(n), np.zeros(n)
        if alive.size:
            phi = step.field("sensordata", 0, len(e0.robot.sensors))[alive]
            obs[alive] = phi
            err = phi[:, e0._scored] - e0._goal
            mse = np.mean(err * err, axis=1)
            fold[alive] = -e0.fold_error_weight * mse
            rms[alive] = np.sqrt(mse)
            worst[alive] = np.abs(err).max(axis=1)
        has = np.zeros(n, dtype=bool)
        has[alive] = True
        info.add("crease_error_rms", rms, mask=has)
        info.add("crease_error_max", worst, mask=has)
        info.add("reward_fold", fold)
        return fold, None


class OrigamiSheetCrawlEnv(SheetParts, GroundRobotEnv):
    """``OrigamiSheet-v0`` with ``task='crawl'``: the sheet on the ground, rewarded by
    the forward speed of its centre of mass (the arguments and spaces are
    :func:`OrigamiSheetEnv`'s, less the fold's own)."""

    task = "crawl"

    def __init__(self, *, pattern=None, groups=None, target_percent: float = 100.0,
                 frame=None, scale=None, frame_skip: int = 5, action_limit: float = 2.0,
                 forward_reward_weight: float = 1000.0, travel_axis: int = 0,
                 ctrl_cost_weight: float = 0.01, reset_noise_scale: float = 0.0,
                 max_strain: float = 0.5, fold_weight: float | None = None,
                 max_fold_rate: float | None = None, frequency: float = 0.5,
                 default_camera_config: dict | None = None, render_mode: str | None = None,
                 width: int = 480, height: int = 360,
                 # the robot's (ReservoirRobot's)
                 sensors=None, material: str = "appendix", seed: int = 0,
                 friction: float = 0.5, node_radius: float = 5e-4, timestep: float = 0.002,
                 sample_period: float = 0.01, weight_margin: float = 0.2,
                 preset: str | None = None, stiffness_scale: float = 1.0, crease_scale=1.0,
                 integrator: str = "Euler", crease_k_range=(0.005, 0.5), gravity=None,
                 **scene_kwargs):
        require(travel_axis in (0, 1) and not isinstance(travel_axis, bool), "travel_axis",
                travel_axis, "0 (+x) or 1 (+y)")
        self.travel_axis = int(travel_axis)
        robot = dict(
            sensors=sensors, material=material, seed=seed, friction=friction,
            node_radius=node_radius, timestep=timestep, sample_period=sample_period,
            weight_margin=weight_margin, preset=preset, stiffness_scale=stiffness_scale,
            crease_scale=crease_scale, integrator=integrator,
            crease_k_range=crease_k_range, gravity=gravity, **scene_kwargs)
        self._build_sheet(pattern=pattern, groups=groups, target_percent=target_percent,
                          frame=frame, scale=scale, fold_weight=fold_weight,
                          frequency=frequency, robot_kwargs=robot)
        self._setup(frame_skip=frame_skip, action_limit=action_limit,
                    forward_reward_weight=forward_reward_weight,
                    ctrl_cost_weight=ctrl_cost_weight, reset_noise_scale=reset_noise_scale,
                    max_strain=max_strain, render_mode=render_mode, width=width,
                    height=height,
                    camera_config={**_CAMERA, **(default_camera_config or {})},
                    max_fold_rate=max_fold_rate)
        self._commanded_creases()


#: the class :func:`OrigamiSheetEnv` makes, by task (the docstring tests read their arguments)
OrigamiSheetEnv.env_classes = {"fold": OrigamiSheetFoldEnv, "crawl": OrigamiSheetCrawlEnv}
