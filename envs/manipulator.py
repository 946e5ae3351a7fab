"""``origami_mj/OrigamiManipulator-v0``: the hanging Miura-strip manipulator (Section 5.6).

The robot is :class:`origami_mj.robots.manipulator.robot.OrigamiManipulator`: a 3 x 9 Miura
strip clamped at its top edge, hanging under gravity, three feedback crease groups, the
end-effector a site ``tip`` at its free lower corner. The agent plays the part of the
readout: its action is what the closed loop would feed back.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np
from gymnasium import spaces

from origami_mj.envs._info_columns import stack
from origami_mj.simulation.simulator import node_positions_of
from origami_mj.envs._base import FRAME_CAMERA, camera_config
from origami_mj.envs._reservoir_robot_env import ReservoirRobotEnv
from origami_mj.robots.manipulator.robot import TRAJECTORIES, OrigamiManipulator

TASKS = ("reach", "track")


class OrigamiManipulatorEnv(ReservoirRobotEnv):
    """Move the tip to a point (``task='reach'``) or along a path (``task='track'``).

    ## Description
    The hanging Miura-strip manipulator of Section 5.6 (its opening and Chapter 6.2 name
    a manipulator without a design),
    :class:`origami_mj.robots.manipulator.robot.OrigamiManipulator`: a Miura strip of 3
    x 9 vertices (the crawler's strip of Section 5.6.1) hanging under gravity from its
    clamped top edge (every vertex of that row fixed in x, y and z), the end-effector a
    MuJoCo site ``tip`` at its free lower corner, on the appendix material with 1 g
    vertices. Its fold creases across the width form three feedback groups (left,
    centre, right; 30 % of each group's creases are fed back, as Section 5.3.2's
    reservoir, the others are passive sensors). The agent plays the part of the readout
    (Eq. 5.16): its action is what the closed loop would feed back. With
    ``task='track'`` the constructor designs the path and its teacher signals
    (:meth:`OrigamiManipulator.design`, which runs simulations first);
    ``env.robot.teacher_signals(t)`` are those signals.

    ## Action Space
    ``Box(-action_limit, action_limit, (G,), float64)``: G = 3 feedback groups by
    default (``Box(-2, 2, (3,))``; 2 with the groupings ``'left-right'`` and
    ``'base-tip'``).

    | index | meaning | unit |
    |---|---|---|
    | 0 .. G-1 | feedback signal z_g of group g: its creases' rest angles become phi0 + W_g tanh(z_g + c_g), W_g in rad, c = ``robot.context`` (zero by default) | - (argument of tanh) |

    The action is held for ``frame_skip`` sample periods (10 ms each by default). The
    actuators are rate-limited (:class:`~origami_mj.envs._actuation.FoldRateLimit`,
    applied once per sample period): every actuated crease's rest angle moves at most
    ``max_fold_rate`` rad/s toward the commanded one (by default twice
    ``env.gait_fold_rate``, the peak rest-angle rate of unit harmonic signals 120 deg
    apart at the robot's frequency); the crease moment is bounded because abs(W tanh(z))
    <= abs(W). NaN, a non-numeric value or a wrong shape raise ``ValueError``; +-inf and
    values outside the box are clipped to it (the control cost is charged on the clipped
    action).

    ## Observation Space
    ``Box(-inf, inf, (N_s + 6,), float64)``: N_s = 22 sensor (fold) creases by default
    (shape (28,)).

    | index | meaning | unit |
    |---|---|---|
    | 0 .. N_s-1 | sensor crease angles at the step's last physics step minus their rest angles | rad |
    | N_s .. N_s+2 | tip position minus ``env.center``: for ``'reach'`` the tip's gravity-settled position (zero signals held 20 s), for ``'track'`` the designed path's centre | m |
    | N_s+3 .. N_s+5 | target minus tip | m |

    ## Rewards
    ``reward = reward_distance + reward_ctrl``:

    * ``reward_distance = -distance_reward_weight * |target - tip|`` (m); the target is
      ``env.target`` (``'reach'``) or the designed path's point at the step's end time
      (``'track'``: :meth:`OrigamiManipulator.target_path`);
    * ``reward_ctrl = -ctrl_cost_weight * |z|^2``, z the step's (clipped) action.

    ``info`` holds both terms, ``distance`` (m; NaN on a diverged step) and ``tip`` (m;
    absent on a diverged step).

    ## Starting State
    ``reset`` returns the strip to its stress-free reference state at rest (hanging
    straight, t = 0, zero controls; gravity then loads it from there, so the tip sinks
    toward its settled position) and the rate limiter to the rest angles. With
    ``reset_noise_scale`` > 0 every free vertex coordinate (the clamped row is fixed) is
    displaced by an independent uniform draw U(-reset_noise_scale, reset_noise_scale)
    (m) from the env's ``np_random`` (seeded by ``reset(seed=...)``). ``info`` holds
    ``tip``, the tip's position (3 floats, m).

    ## Episode End
    Truncated by ``TimeLimit`` after the registered ``max_episode_steps`` = 200 steps
    (``gymnasium.make(..., max_episode_steps=N)`` changes it; the env itself never
    truncates). Terminated when the simulation
    diverges: a non-finite state, a MuJoCo numerical warning or a clock that was reset,
    or the lattice plugin's per-step watch (a bar strained past ``max_strain``, a crease
    farther than the scene's ``max_excursion`` from its rest angle):
    ``info["terminated_by"] = "diverged"`` and ``info["diverged"]`` says why (both keys
    are present only on a step that ends the episode); the observation of that step is
    zeros.

    ## Arguments
    | name | type | default | meaning (with units) |
    |---|---|---|---|
    | ``task`` | str | ``'reach'`` | ``'reach'`` (hold the tip at a point) or ``'track'`` (follow a designed path) |
    | ``trajectory`` | str | ``'circle'`` | the path of ``'track'``: ``'circle'`` or ``'figure8'`` (checked for either task) |
    | ``size`` | float or None | None | the path's diameter (circle) or width (figure-eight), m (> 0; ``'track'`` only); None: 4 mm circle, 5 mm figure-eight |
    | ``target`` | 3 floats or None | None | the point of ``'reach'``, m (finite); None: the rest tip moved ``reach_offset`` along x |
    | ``reach_offset`` | float | 0.002 | x offset of the default reach target from the rest tip, m (abs <= 0.01; checked where ``target`` is None) |
    | ``frame_skip`` | int | 5 | sample periods per env step (>= 1; 5 x 10 ms = 50 ms by default) |
    | ``action_limit`` | float | 2.0 | the action box's bound on each feedback signal, dimensionless (> 0) |
    | ``distance_reward_weight`` | float | 1000.0 | weight of the tip's distance to the target, reward per m (finite; 1000 makes 1 mm worth -1 per step) |
    | ``ctrl_cost_weight`` | float | 0.01 | weight of the control cost, reward per unit of z^2 (finite) |
    | ``reset_noise_scale`` | float | 0.0 | half-width of the uniform vertex displacement at reset, m (>= 0) |
    | ``max_strain`` | float | 0.5 | a bar whose strain abs(l/L0 - 1) exceeds this ends the episode as diverged (> 0, or ``math.inf``: no bound) |
    | ``default_camera_config`` | dict or None | None | FrameRenderer keyword arguments (``azimuth``, ``elevation`` in degrees, ``zoom``, ``style``, ``color_by``, ``fill``, ``strain_scale``) over ``{'azimuth': 60.0, 'elevation': -15.0}`` |
    | ``render_mode`` | str or None | None | ``'rgb_array'`` (frames, headless) or ``'human'`` (MuJoCo's passive viewer, needs a display) |
    | ``width`` | int | 480 | frame width, pixels, in [1, 8192] |
    | ``height`` | int | 360 | frame height, pixels, in [1, 8192] |
    | ``max_fold_rate`` | float or None | None | the rest-angle actuators' rate limit, rad/s (> 0); None: twice ``env.gait_fold_rate``, the peak rate of unit harmonic signals |

    Robot arguments (passed to
    :class:`~origami_mj.robots.manipulator.robot.OrigamiManipulator` through
    ``**robot_kwargs``, and by it to
    :class:`~origami_mj.robots.reservoir_robot.ReservoirRobot`; ``contact``,
    ``fixed_axes`` and ``sites`` are set by the manipulator and refused):

    | name | type | default | meaning (with units) |
    |---|---|---|---|
    | ``columns`` | int | 3 | vertices across the strip (>= 3) |
    | ``rows`` | int | 9 | vertices along the strip (>= 3) |
    | ``grouping`` | str | ``'left-center-right'`` | how the fold creases split into feedback groups, one of ``GROUPINGS``: ``'left-center-right'``, ``'left-right-tip'``, ``'thirds'``, ``'left-right'``, ``'base-tip'`` |
    | ``feedback_fraction`` | float | 0.3 | share of each group's creases that are fed back, in (0, 1] |
    | ``feedback_selection`` | str | ``'spread'`` | how that share is picked: ``'spread'`` (evenly along the strip) or ``'random'`` (seeded) |
    | ``frequency`` | float | 0.5 | the path's frequency (and the default rate limit's), Hz, in (0, 5] |
    | ``node_mass`` | float | 1e-3 | kg per vertex |
    | ``sensors`` | hinge indices or None | None | ReservoirRobot's: the hinges read as the reservoir state (the observation's crease angles); None: every fold crease |
    | ``material`` | str | ``'appendix'`` | ReservoirRobot's: ``'appendix'`` (Appendix C.1/C.2's numbers in SI) or ``'table'`` (Table 5.1 in SI, Earth gravity) |
    | ``seed`` | int | 0 | ReservoirRobot's: seeds C.1's random fold-crease stiffness draw (and the readout noise) |
    | ``feedback_weights`` | float, sequence or None | None | ReservoirRobot's: W per feedback channel, rad; None: the in-range cap of :func:`~origami_mj.reservoir.feedback_weight` (the largest W that keeps every rest angle in [weight_margin, 2 pi - weight_margin]) |
    | ``gravity`` | 3 floats or None | None | ReservoirRobot's: gravity vector, m/s^2; None: the material's |
    | ``friction`` | float | 0.5 | ReservoirRobot's: ground friction coefficient (no effect here: the manipulator has no ground) |
    | ``node_radius`` | float | 5e-4 | ReservoirRobot's: radius of each vertex's contact sphere, m (no contact here) |
    | ``timestep`` | float | 0.002 | ReservoirRobot's: integrator step, s |
    | ``sample_period`` | float | 0.01 | ReservoirRobot's: s per sample period (the fold-rate filter's and the anchors' update; an env step is ``frame_skip`` of them), a whole multiple of the timestep |
    | ``weight_margin`` | float | 0.2 | ReservoirRobot's: margin of the default feedback weights, rad |
    | ``preset`` | str or None | None | ReservoirRobot's: ``'fast'`` (5 ms), ``'balanced'`` (2 ms) or ``'reference'`` (0.5 ms): overrides ``timestep`` |
    | ``stiffness_scale`` | float | 1.0 | ReservoirRobot's: factor on every hinge stiffness of the appendix material (> 0) |
    | ``crease_scale`` | float or sequence | 1.0 | ReservoirRobot's: factor on the fold creases' stiffness, scalar or one per fold crease (> 0) |
    | ``integrator`` | str | ``'Euler'`` | ReservoirRobot's: ``'Euler'``, ``'implicitfast'`` or ``'implicit'`` |
    | ``crease_k_range`` | (lo, hi) or None | (0.005, 0.5) | ReservoirRobot's: the appendix material's fold-crease stiffness, drawn from U(lo, hi) (appendix units) with ``seed``; None: Table 5.1's uniform k_b |
    | ``**scene_kwargs`` |  |  | ReservoirRobot's: other :class:`~origami_mj.mjcf.scene.Scene` fields |

    ## Version History
    * v0: initial version
    * v0, unreleased: ``episode_seconds`` is gone: the episode's length is the
      registered ``max_episode_steps`` (200), truncated by ``TimeLimit``.
    * v0, unreleased: every constructor argument is keyword-only (a positional argument
      is a ``ValueError``).
    * v0, unreleased: the common arguments are checked at construction (reward weights
      finite, ``width`` / ``height`` integers in [1,
      8192], ``max_strain`` > 0 or ``math.inf``), a bad value is a ``ValueError``.
    * v0, unreleased: the env pickles as its constructor's keyword arguments (the
      robot's included); the copy is a new env, not yet reset.
    """

    def __init__(self, *, task: str = "reach", trajectory: str = "circle",
                 size: float | None = None, target=None, reach_offset: float = 0.002,
                 frame_skip: int = 5, action_limit: float = 2.0,
                 distance_reward_weight: float = 1000.0, ctrl_cost_weight: float = 0.01,
                 reset_noise_scale: float = 0.0, max_strain: float = 0.5,
                 default_camera_config: dict | None = None, render_mode: str | None = None,
                 width: int = 480, height: int = 360, max_fold_rate: float | None = None,
                 # the robot's (OrigamiManipulator's, then ReservoirRobot's)
                 columns: int = 3, rows: int = 9, grouping: str = "left-center-right",
                 feedback_fraction: float = 0.3, feedback_selection: str = "spread",
                 frequency: float = 0.5, node_mass: float = 1e-3, sensors=None,
                 material: str = "appendix", seed: int = 0, feedback_weights=None,
                 gravity=None, friction: float = 0.5, node_radius: float = 5e-4,
                 timestep: float = 0.002, sample_period: float = 0.01,
                 weight_margin: float = 0.2, preset: str | None = None,
                 stiffness_scale: float = 1.0, crease_scale=1.0, integrator: str = "Euler",
                 crease_k_range=(0.005, 0.5), **scene_kwargs):
        if task not in TASKS:
            raise ValueError(f"task={task!r} is invalid: must be one of {TASKS}")
        if trajectory not in TRAJECTORIES:
            raise ValueError(f"trajectory={trajectory!r} is invalid: must be one of "
                             f"{TRAJECTORIES}")
        self.task = task
        self.robot = OrigamiManipulator(
            columns=columns, rows=rows, grouping=grouping,
            feedback_fraction=feedback_fraction, feedback_selection=feedback_selection,
            frequency=frequency, node_mass=node_mass, sensors=sensors, material=material,
            seed=seed, feedback_weights=feedback_weights, gravity=gravity,
            friction=friction, node_radius=node_radius, timestep=timestep,
            sample_period=sample_period, weight_margin=weight_margin, preset=preset,
            stiffness_scale=stiffness_scale, crease_scale=crease_scale,
            integrator=integrator, crease_k_range=crease_k_range, **scene_kwargs)
        r = self.robot
        if task == "track":
            r.design(trajectory, size)
            self.center = r.teacher["center"].copy()
        else:
            r.reset()
            self.center = r.hold(np.zeros(r.n_channels), 20.0)
        if target is None:
            if not (np.isfinite(reach_offset) and abs(reach_offset) <= 0.01):
                raise ValueError(f"reach_offset={reach_offset!r} is invalid: must be "
                                 "within +-0.01 m")
            target = self.center + [float(reach_offset), 0.0, 0.0]
        target = np.asarray(target, dtype=float)
        if target.shape != (3,) or not np.all(np.isfinite(target)):
            raise ValueError(f"target={target!r} is invalid: must be 3 finite values, m")
        self.target = target
        self._setup(frame_skip=frame_skip, action_limit=action_limit,
                    ctrl_cost_weight=ctrl_cost_weight, distance_reward_weight=distance_reward_weight,
                    reset_noise_scale=reset_noise_scale, max_strain=max_strain,
                    render_mode=render_mode, width=width, height=height,
                    camera_config=camera_config({"azimuth": 60.0, "elevation": -15.0},
                                                default_camera_config, FRAME_CAMERA),
                    max_fold_rate=max_fold_rate)
        self.obs_dim = len(r.sensors) + 6
        # the tip's qpos addresses: three in a row for a free node, read as one slice
        q = r.sim._qadr[r.tip_node]
        self._tip_qpos = int(q[0]) if np.all(q == q[0] + np.arange(3)) and q[0] >= 0 else None
        self.observation_space = spaces.Box(-np.inf, np.inf, (self.obs_dim,), dtype=np.float64)

    def _actuator_targets(self, t) -> np.ndarray:
        """Unit harmonic signals, 120 deg apart, at the robot's frequency: the scale of
        the default fold-rate limit (a path's teacher signals stay below it)."""
        w = 2.0 * math.pi * self.robot.frequency
        t = np.asarray(t, dtype=float)
        return np.column_stack([np.sin(w * t + 2 * math.pi * c / 3)
                                for c in range(self.robot.n_channels)])

    def current_target(self, t: float | None = None) -> np.ndarray:
        """The target at time ``t`` (s; default now), m."""
        if self.task == "reach":
            return self.target
        t = float(self.robot.data.time) if t is None else t
        return self.robot.target_path([t])[0]

    def _obs(self) -> np.ndarray:
        r = self.robot
        phi = r.data.sensordata[:len(r.sensors)]
        tip = r.tip_position()
        return np.concatenate([np.asarray(phi) - self._rest, tip - self.center,
                               self.current_target() - tip]).astype(np.float64)

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        self._reset_robot(seed)
        r = self.robot
        mujoco.mj_forward(r.model, r.data)
        return self._obs(), {"tip": r.tip_position().tolist()}

    def step_fields(self) -> tuple:
        a = self._tip_qpos
        return self._health_fields() + ((("qpos", a, a + 3),) if a is not None else ())

    @classmethod
    def _outcome_batch(cls, envs, alive, obs, ended_by, info, step):
        """Observations, the tip's distance to the target and its reward (the shared
        divergence and control-cost parts are :meth:`ReservoirRobotEnv._finish_batch`'s)."""
        n = len(envs)
        dist = np.full(n, np.nan)
        reward = np.zeros(n)
        tip = np.zeros((n, 3))
        if alive.size:
            live = envs if alive.size == n else [envs[i] for i in alive.tolist()]
            e0 = live[0]
            r0 = e0.robot
            # what _obs gives, for all the worlds at once
            datas = step.datas if len(live) == n else [e.robot.data for e in live]
            a = e0._tip_qpos
            if a is not None:  # the tip's rest position plus its qpos (what _obs reads)
                tip[alive] = r0.pattern.nodes[r0.tip_node] + step.field("qpos", a, a + 3)[alive]
            else:
                tip[alive] = node_positions_of([e.robot.sim for e in live], datas,
                                            [r0.tip_node])[:, 0]
            ns = len(r0.sensors)
            phi = step.field("sensordata", 0, ns)[alive]
            # reach: one target for every world (broadcast in the subtraction below)
            target = (e0.target if e0.task == "reach" else
                      stack([e.current_target() for e in live]))
            o = np.concatenate([phi - e0._rest, tip[alive] - e0.center, target - tip[alive]],
                               axis=1)
            obs[alive] = o
            gap = o[:, -3:]
            dist[alive] = np.sqrt(np.einsum("ij,ij->i", gap, gap))
            reward[alive] = -e0.distance_reward_weight * dist[alive]
        has_tip = np.zeros(n, dtype=bool)
        has_tip[alive] = True
        info.add("tip", tip, mask=has_tip, as_list=True)
        info.add("distance", dist)
        info.add("reward_distance", reward)
        return reward, None
