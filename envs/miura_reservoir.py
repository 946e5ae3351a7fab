"""``origami_mj/MiuraReservoir-v0``: the Table 5.1 origami reservoir as a Gymnasium env.

One env step is one reservoir sample period of the settled 9 x 9 Miura-ori
(:class:`origami_mj.reservoir.OrigamiReservoir`): the action drives its feedback crease
groups, the observation is its sensor crease angles; see :class:`MiuraReservoirEnv`.
The physics is stepped in C (:mod:`origami_mj.envs._native`), the vector env's code path.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np
from gymnasium import spaces

from origami_mj.envs._actuation import FoldRateLimit, to_ctrl
from origami_mj.envs._base import (FRAME_CAMERA, OrigamiEnv, camera_config, check_max_strain,
                                   check_reset_noise)
from origami_mj.envs._info_columns import InfoColumns, hold_rows
from origami_mj.envs._native import UNHEALTHY
from origami_mj.envs._world_rows import WorldRow
from origami_mj.reservoir import tasks as task_lib
from origami_mj.reservoir.reservoir import OrigamiReservoir
from origami_mj.reservoir.sheet import baseline_pattern
from origami_mj.simulation import divergence
from origami_mj.validation import check_count, check_positive, check_real, require

# name -> (number of fed-back outputs, target function of time (T,) -> (T, k), has input)
TASKS = {
    "van_der_pol": (2, lambda t: task_lib.van_der_pol(t), False),
    "quadratic_limit_cycle": (2, lambda t: task_lib.quadratic_limit_cycle(t), False),
    "lissajous": (2, lambda t: task_lib.lissajous(t), False),
}

DEFAULT_CAMERA_CONFIG = {"azimuth": 60.0, "elevation": -35.0, "zoom": 1.0}


class MiuraReservoirEnv(OrigamiEnv):
    """Drive the origami reservoir's feedback creases toward a target signal.

    ## Description
    The sheet is the Miura-ori reservoir of Chapter 5 (Table 5.1: 9 x 9 vertices, a = 16
    mm, b = 10 mm, sector angle 50 deg, fold angle 60 deg), built by
    :class:`origami_mj.reservoir.OrigamiReservoir`: settled under gravity, the settled
    shape adopted as its stress-free rest state, and run with gravity off (Appendix
    C.1). A seeded random ~30 % of its fold creases (Table 5.1; ``layout_seed``) form
    the feedback crease groups, one per output of the task's target signal (Section
    5.3.2, pattern generation; no input creases); every fold crease is a sensor. The
    agent plays the part of the readout (Eq. 5.16): each step it sends one signal z per
    group, whose creases get the rest angle phi0 + W_fb tanh(z) (Eqs. 5.12-5.13) for one
    sample period. Teacher forcing is ``action = info["target"]``; the closed loop is
    ``action = readout(observation)``.

    ## Action Space
    ``Box(-5, 5, (n_outputs,), float64)``, n_outputs = 2 for every task in ``TASKS``.

    | index | meaning | unit |
    |---|---|---|
    | 0 .. n_outputs-1 | feedback signal z_g of group g (its creases' rest angles become phi0 + W_fb tanh(z_g)) | - (argument of tanh) |

    W_fb (rad, one per group) is fixed at construction by Appendix C.2's rule
    (:func:`origami_mj.reservoir.feedback_weight`): the group's mean of the weights that
    take each crease to within ``feedback_margin`` of 0 or 2 pi at the target's extremes
    over the target's horizon (t in [0, target_seconds]), kept below pi.

    The action is held for one sample period (``sample_period``, 10 ms by default). The
    actuator is rate-limited (:class:`~origami_mj.envs._actuation.FoldRateLimit`,
    applied once per sample period): the rest angle of every feedback crease moves at
    most ``max_fold_rate`` rad/s toward the commanded one; by default twice the target
    signals' own peak rest-angle rate (``env.target_fold_rate``), so teacher forcing
    passes through it unchanged. NaN, a non-numeric value or a wrong shape raise
    ``ValueError``; +-inf and values outside the box are clipped to it, and the reward
    is measured on the clipped action.

    ## Observation Space
    ``Box(-inf, inf, (n_sensors,), float64)``; n_sensors is the number of fold creases
    (112 for the 9 x 9 sheet).

    | index | meaning | unit |
    |---|---|---|
    | 0 .. n_sensors-1 | dihedral angle of fold crease i, in hinge order (Eqs. 5.5-5.6; continuous through 0 / 2 pi, not relative to the rest angle) | rad |

    After a step the angles are what the plugin's sensor read at the step's last physics
    step (one integrator step of sensor latency, 2 ms by default); after ``reset``,
    those of the reset state.

    ## Rewards
    ``reward = -sum_g (a_g - z_g(t_k))^2``: minus the squared error between the
    (clipped) signal sent and the target at the step's start time t_k (dimensionless;
    this env has no reward weights). ``info["reward_tracking"]`` holds it,
    ``info["rewarded_target"]`` the target it was measured against and ``info["time"]``
    t_k (s). ``info["target"]`` (after ``reset`` and after every step) is the target of
    the *next* action.

    ## Starting State
    ``reset`` returns the sheet to its settled rest state (the stress-free state, zero
    velocity, t = 0, zero controls) and the rate limiter to the rest angles phi0. With
    ``reset_noise_scale`` > 0 every free node coordinate is then displaced by an
    independent normal draw N(0, reset_noise_scale^2) (m), from the env's ``np_random``
    (seeded by ``reset(seed=...)``). ``info`` holds ``target`` (the first action's
    target) and ``time`` (0.0).

    ## Episode End
    Truncated by ``TimeLimit`` after the registered ``max_episode_steps`` = 2000 steps
    (20 s at the default sample period; ``gymnasium.make(..., max_episode_steps=N)``
    changes it); the env itself never truncates, and past ``target_seconds`` its target
    signal goes on (computed further on demand). Terminated when the simulation diverges: a non-finite state, a MuJoCo
    numerical warning or a clock that was reset, or the lattice plugin's per-step watch
    (a bar strained past ``max_strain``, a crease farther than the scene's
    ``max_excursion`` from its rest angle); ``info["diverged"]`` then says why (the key
    is present only on such a step).

    ## Arguments
    | name | type | default | meaning (with units) |
    |---|---|---|---|
    | ``task`` | str | ``'van_der_pol'`` | target signal, one of ``TASKS``: ``'van_der_pol'``, ``'quadratic_limit_cycle'``, ``'lissajous'`` |
    | ``rows`` | int | 9 | vertices along y (the straight-crease direction) |
    | ``cols`` | int | 9 | vertices along x (the zig-zag direction) |
    | ``a`` | float | 0.016 | length of the straight creases, m |
    | ``b`` | float | 0.010 | length of the zig-zag creases, m |
    | ``sector_deg`` | float | 50.0 | sector angle gamma, degrees |
    | ``fold_deg`` | float | 60.0 | fold angle theta of the unsettled sheet, degrees |
    | ``layout_seed`` | int | 0 | seed of the random choice of feedback creases (a design, not an episode) |
    | ``material`` | str | ``'appendix'`` | ``'appendix'``: the dissertation code's numbers mapped to SI with the same dynamics (sub-hertz folding modes); ``'table'``: Table 5.1 read literally in SI (faster modes: the sheet follows its feedback quasi-statically) |
    | ``preset`` | str | ``'fast'`` | integrator preset: ``'fast'`` (Euler), ``'balanced'`` or ``'reference'`` (RK4) |
    | ``timestep`` | float or None | None | integrator step, s; None: 2 ms for ``'appendix'``, the preset's for ``'table'`` |
    | ``sample_period`` | float | 0.01 | s per env step, a whole multiple of the timestep |
    | ``frame_skip`` | int or None | None | integrator steps per env step; overrides ``sample_period`` when given |
    | ``target_seconds`` | float | 20.0 | horizon of the target signal over which W_fb and the default ``max_fold_rate`` are set, s (> 0) |
    | ``reset_noise_scale`` | float | 0.0 | std of the normal node displacement at reset, m (>= 0; 0: exact rest) |
    | ``feedback_margin`` | float | 0.2 | margin of the W_fb rule, rad |
    | ``default_camera_config`` | dict or None | None | camera over ``{'azimuth': 60.0, 'elevation': -35.0, 'zoom': 1.0}`` (degrees, degrees, -) |
    | ``render_mode`` | str or None | None | ``'rgb_array'`` (frames) or ``'human'`` (MuJoCo's passive viewer, needs a display) |
    | ``width`` | int | 480 | frame width, pixels, in [1, 8192] |
    | ``height`` | int | 360 | frame height, pixels, in [1, 8192] |
    | ``max_fold_rate`` | float or None | None | rest-angle rate limit, rad/s (> 0); None: twice the targets' peak rate |
    | ``max_strain`` | float | 0.5 | a bar whose strain abs(l/L0 - 1) exceeds this ends the episode as diverged (> 0, or ``math.inf``: no bound) |

    ## Version History
    * v0: initial version
    * v0, unreleased: every constructor argument is keyword-only (a positional argument
      is a ``ValueError``).
    * v0, unreleased: the common arguments are checked at construction
      (``width`` / ``height`` integers in [1, 8192],
      ``max_strain`` > 0 or ``math.inf``), a bad value is a ``ValueError``.
    * v0, unreleased: ``episode_seconds`` is gone: the episode's length is the
      registered ``max_episode_steps`` (2000), truncated by ``TimeLimit``; the target's
      horizon for W_fb is ``target_seconds``.
    * v0, unreleased: the env pickles as its constructor's keyword arguments; the copy
      is a new env, not yet reset.
    """

    metadata = {"render_modes": ["rgb_array", "human"], "render_fps": 30}
    # the rest-angle set-points (rad) and the step count, per world (rows a vector env's
    # worlds share, see envs/_world_rows.py)
    _u = WorldRow()
    _k = WorldRow(np.int64)

    def __init__(self, *, task: str = "van_der_pol", rows: int = 9, cols: int = 9,
                 a: float = 0.016, b: float = 0.010, sector_deg: float = 50.0,
                 fold_deg: float = 60.0, layout_seed: int = 0, material: str = "appendix",
                 preset: str = "fast", timestep: float | None = None,
                 sample_period: float = 0.01, frame_skip: int | None = None,
                 target_seconds: float = 20.0, reset_noise_scale: float = 0.0,
                 feedback_margin: float = 0.2, default_camera_config: dict | None = None,
                 render_mode: str | None = None, width: int = 480, height: int = 360,
                 max_fold_rate: float | None = None, max_strain: float = 0.5):
        require(task in TASKS, "task", task, f"one of {tuple(TASKS)}")
        self._init_common(render_mode=render_mode,
                          width=width, height=height,
                          camera_config=camera_config(DEFAULT_CAMERA_CONFIG, default_camera_config,
                                                      FRAME_CAMERA))
        self.max_strain = check_max_strain(max_strain)
        from origami_mj.patterns.miura import miura_ori

        # the sheet's arguments by the names this env takes (degrees here, rad in miura_ori)
        check_count("layout_seed", layout_seed, 0)
        check_count("rows", rows, 3)
        check_count("cols", cols, 3)
        check_positive("a", a, unit="m")
        check_positive("b", b, unit="m")
        self.target_seconds = check_positive("target_seconds", target_seconds, unit="s")
        check_real("sector_deg", sector_deg, 0.0, 90.0, lo_open=True, hi_open=True, unit="deg")
        check_real("fold_deg", fold_deg, 0.0, 90.0, hi_open=True, unit="deg")
        pattern = (baseline_pattern() if (rows, cols, a, b, sector_deg, fold_deg) ==
                   (9, 9, 0.016, 0.010, 50.0, 60.0) else
                   miura_ori(cols, rows, a=a, b=b, sector_angle=math.radians(sector_deg),
                             fold_angle=math.radians(fold_deg)))
        self.reset_noise_scale = check_reset_noise(
            reset_noise_scale, float(np.ptp(pattern.nodes, axis=0).max()))
        n_out, self._target_fn, _ = TASKS[task]
        self.task = task
        if timestep is None and material == "appendix":
            timestep = 2e-3  # stable to ~16 ms for this material (Euler)
        if frame_skip is not None:
            from origami_mj.mjcf.presets import PRESETS

            check_count("frame_skip", frame_skip, 1)
            sample_period = frame_skip * (timestep or PRESETS[preset]["timestep"])
        self.reservoir = OrigamiReservoir(pattern, n_feedback=n_out, seed=layout_seed,
                                          input_creases=[], preset=preset, timestep=timestep,
                                          material=material, sample_period=sample_period,
                                          feedback_margin=feedback_margin)
        self.sample_period = self.reservoir.sample_period
        self.dt = self.sample_period  # s per env step, as every env's dt
        self.frame_skip = self.reservoir.steps_per_sample
        self.targets = self._target_signal(max(1, int(round(target_seconds /
                                                            self.sample_period))) + 1)
        ranges = [(float(col.min()), float(col.max())) for col in self.targets.T]
        self.reservoir.set_feedback_weights(None, ranges)
        self.sim = self.reservoir.sim
        self.action_space = spaces.Box(-5.0, 5.0, (n_out,), dtype=np.float64)
        n_s = len(self.reservoir.sensors)
        self.observation_space = spaces.Box(-np.inf, np.inf, (n_s,), dtype=np.float64)
        self._sensor_idx = np.asarray(self.reservoir.sensors)
        self._fb = np.asarray(self.reservoir._fb_channels)
        self._w = np.asarray(self.reservoir.feedback_weights, dtype=float)
        u = np.tanh(self.targets) * self._w
        self.target_fold_rate = float(np.abs(np.diff(u, axis=0)).max() / self.sample_period)
        if max_fold_rate is None:
            max_fold_rate = 2.0 * self.target_fold_rate
        self.fold_limit = FoldRateLimit(check_positive("max_fold_rate", max_fold_rate,
                                                       unit="rad/s"))
        # the plugin checks this bound at every step (model-wide, see LatticeSimulation)
        self.sim.model.numeric("origami_max_strain").data[0] = self.max_strain
        # the plugin's divergence status in data.plugin_state (0: healthy)
        self._record = divergence.record_offset(self.sim.model)
        self._u = np.zeros(n_out)
        self._k = 0

    def _target_signal(self, n: int) -> np.ndarray:
        """(n, n_outputs): the task's target at the first n sample times from t = 0."""
        t = np.arange(n) * self.sample_period
        return np.asarray(self._target_fn(t), dtype=float).reshape(n, -1)

    def target_at(self, k) -> np.ndarray:
        """The target at sample(s) ``k`` (t = k sample_period), (..., n_outputs). Past
        the horizon computed so far the signal is recomputed from t = 0 over twice the
        horizon and only the new samples appended, so a target once given never changes
        (the tasks are deterministic; an integrated one differs from a longer
        integration at the join by the integrator's tolerance, ~1e-9)."""
        k = np.asarray(k)
        need = int(k.max()) + 1 if k.size else 0
        if need > len(self.targets):
            n = len(self.targets)
            while n < need:
                n *= 2
            self.targets = np.concatenate(
                [self.targets, self._target_signal(n)[len(self.targets):]])
        return self.targets[k]

    # -- gymnasium API ----------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        self.sim.reset()
        if self.reset_noise_scale > 0:
            x = self.sim.node_positions()
            x = x + self.np_random.normal(0.0, self.reset_noise_scale, x.shape)
            self.sim.set_node_positions(x)
        self._k = 0
        self._u = np.zeros(len(self._fb))
        mujoco.mj_forward(self.sim.model, self.sim.data)
        return self._obs(), {"target": self.targets[0].copy(), "time": 0.0}

    def _world(self):
        return self.sim.model, self.sim.data

    # -- the step, batched over worlds (a single env is a batch of one) -----------------
    def step_fields(self) -> tuple:
        return (("plugin_state", self._record, self._record + 1),
                ("sensordata", 0, len(self._sensor_idx)))

    @classmethod
    def _prepare_batch(cls, envs, step) -> None:
        pass  # the hooks read step.actions

    @classmethod
    def _chunk_control_batch(cls, envs, run, j: int, step) -> np.ndarray:
        e0 = envs[0]
        sel = None if len(run) == len(envs) else run
        a = step.actions if sel is None else step.actions[sel]
        rows = step.rows("_u")
        target = np.tanh(a)
        u = e0.fold_limit.slew_one(rows.get(sel), target, e0._w, e0.sample_period)
        rows.set(u, sel)
        ctrl = np.zeros((len(run), e0.sim.model.nu))
        # the command itself where the limit did not bind (exact), else the limited one
        ctrl[:, e0._fb] = np.where(u == target, a, to_ctrl(u))
        return hold_rows(ctrl, e0.frame_skip)  # the same row at every physics step

    @classmethod
    def _finish_batch(cls, envs, step):
        e0 = envs[0]
        n = len(envs)
        a = step.actions
        steps = step.rows("_k")
        k = steps.get()
        target = e0.target_at(k)
        # the plugin's watch, checked at every physics step against max_strain
        tripped = step.field("plugin_state", e0._record, e0._record + 1)[:, 0] != 0
        ok = step.ok
        terminated = ~ok | tripped
        err = a - target
        tracking = -np.einsum("ij,ij->i", err, err)
        k1 = k + 1
        steps.set(k1)
        info = InfoColumns(n)
        info.add("rewarded_target", target)
        info.add("time", k * e0.sample_period)
        if terminated.any():  # the key only where a world has it, as in a single env
            why = np.full(n, None, dtype=object)
            for i in np.flatnonzero(terminated).tolist():
                why[i] = (UNHEALTHY if not ok[i] else
                          divergence.brief(envs[i].sim.divergence(), "sheet"))
            info.add("diverged", why, mask=terminated)
        info.add("reward_tracking", tracking)
        info.add("target", e0.target_at(k1))
        ns = len(e0._sensor_idx)
        obs = step.field("sensordata", 0, ns)  # a new float64 array
        return obs, tracking, terminated, info

    def _obs(self) -> np.ndarray:
        # the plugin's sensor (continuous angles, computed in C at the POS stage) of the
        # last physics step; after reset, of the reset state (reset runs mj_forward)
        return self.sim.data.sensordata[:len(self._sensor_idx)].astype(np.float64)

    def _frame_renderer(self):
        from origami_mj.rendering.video import FrameRenderer

        c = self.camera_config
        return FrameRenderer(self.sim.built, self.width, self.height, azimuth=c["azimuth"],
                             elevation=c["elevation"], zoom=c["zoom"])
