"""What the reservoir-driven robots' environments share (Miura crawler, quadruped, manipulator).

A subclass builds ``self.robot`` (a :class:`~origami_mj.robots.reservoir_robot.
ReservoirRobot`) and calls :meth:`ReservoirRobotEnv._setup`. The action is the feedback
signals z, one per channel, held for ``frame_skip`` sample periods of the robot (10 ms
each; anchors switch every period).

Actuation: each channel's rest angles are phi0 + W tanh(z) (Eq. 5.12); the rest angle of
every crease moves at most ``max_fold_rate`` rad/s
(:class:`~origami_mj.envs._actuation.FoldRateLimit`, applied once per sample period, the
controller's update rate), and the crease moment is bounded because |W tanh(z)| <= |W|.
The text has no prototype of these robots; the default rate is twice the peak rest-angle
rate of the robot's own teacher gait (``gait_fold_rate``), an actuator sized for the gait
with a 2x margin. The physics is stepped in C (:mod:`origami_mj.envs._native`), one
chunk per env step; the anchors switch in C between its sample periods (the robots'
anchor rule, :mod:`origami_mj.robots.anchors`, with the solver's warm start zeroed at
each period's start). The anchors and the observation read the crease sensors of the
period's last physics step (one timestep of sensor latency), so the single env and the
vector env run the same code.

The step's end (:meth:`ReservoirRobotEnv._finish_batch`) finds the worlds that diverged
(a MuJoCo numerical warning, a non-finite state, or the plugin's per-step watch: a bar
strained past ``max_strain``, a crease past the scene's ``max_excursion``;
``info["diverged"]`` names the time and the worst crease and bar), charges the control
cost ``ctrl_cost_weight * |a|^2`` and hands the rest to the task's
:meth:`ReservoirRobotEnv._outcome_batch`: locomotion on the ground
(:class:`~origami_mj.envs._ground_robot.GroundRobotEnv`) or the manipulator's reach.
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from origami_mj.envs._actuation import (FoldRateLimit, gait_fold_rate, slew_bound, slew_within,
                                        to_ctrl)
from origami_mj.envs._base import OrigamiEnv, check_max_strain, check_reset_noise
from origami_mj.envs._info_columns import InfoColumns
from origami_mj.envs._native import CTRL, UNHEALTHY
from origami_mj.envs._world_rows import WorldRow
from origami_mj.simulation.world_states import SampleSwitches, gather
from origami_mj.simulation import divergence, numerical_warnings
from origami_mj.validation import check_count, check_positive, check_real


#: the largest action box (|z| <= 100): tanh(z) is 1 to double precision long before
MAX_ACTION = 100.0


def as_slice(index: np.ndarray):
    """``index`` (ascending integers) as the slice it spans when it is one run without gaps
    (a view, no copy, when used to index), else the array itself."""
    index = np.asarray(index)
    if index.size and np.array_equal(index, np.arange(index[0], index[0] + index.size)):
        return slice(int(index[0]), int(index[0]) + index.size)
    return index


class ReservoirRobotEnv(OrigamiEnv):
    """The base of the reservoir-driven robots' envs (see the module docstring)."""

    metadata = {"render_modes": ["rgb_array", "human"], "render_fps": 20}
    # the actuators' rest-angle set-points (rad), per world (rows a vector env's worlds
    # share, see envs/_world_rows.py)
    _u = WorldRow()
    #: the solver's warm start zeroed at every sample period's start (True), or only at
    #: the env step's (False)
    zero_warm_each_sample = True

    def _setup(self, *, frame_skip, action_limit, ctrl_cost_weight,
               reset_noise_scale, max_strain, render_mode, width, height, camera_config,
               max_fold_rate=None, **weights):
        """Check and keep the arguments every reservoir robot's env has (``weights``:
        the task's reward weights by name)."""
        self._init_common(render_mode=render_mode,
                          width=width, height=height, camera_config=camera_config,
                          ctrl_cost_weight=ctrl_cost_weight, **weights)
        self.frame_skip = check_count("frame_skip", frame_skip, 1)
        # z enters through tanh (Eq. 5.12): past ~20 it saturates, and a larger box only
        # makes the control cost |a|^2 overflow
        check_real("action_limit", action_limit, 0.0, MAX_ACTION, lo_open=True)
        self.reset_noise_scale = check_reset_noise(
            reset_noise_scale, float(np.ptp(self.robot.pattern.nodes, axis=0).max()))
        self.max_strain = check_max_strain(max_strain)
        r = self.robot
        # the limits act on the actuators (a robot may drive several per output, the
        # crawler one per segment and half): the teacher gait's actuator controls
        self.n_actuators = len(r.feedback_weights)
        self.gait_fold_rate = gait_fold_rate(self._actuator_targets, r.feedback_weights,
                                             1.0 / r.frequency)
        if max_fold_rate is None:
            max_fold_rate = 2.0 * self.gait_fold_rate
        self.fold_limit = FoldRateLimit(check_positive("max_fold_rate", max_fold_rate,
                                                       unit="rad/s"))
        # how far the setpoints may move by each of a step's sample periods
        self._slew_bound = slew_bound(self.fold_limit.max_step(r.feedback_weights,
                                                               r.sample_period),
                                      self.frame_skip, ndim=2)
        # one chunk holds the whole step: the anchors switch in C between its sample
        # periods (a robot without anchors carries the warm start over between them: no
        # difference without constraints, as in the manipulator)
        self.n_chunks = 1
        self.control_spec = CTRL
        self.dt = self.frame_skip * r.sample_period
        self.metadata = dict(self.metadata, render_fps=max(1, int(round(1.0 / self.dt))))
        # the plugin checks this bound at every step (model-wide, see LatticeSimulation)
        r.model.numeric("origami_max_strain").data[0] = self.max_strain
        # the plugin's divergence status in data.plugin_state (0: healthy)
        self._record = divergence.record_offset(r.model)
        self.action_space = spaces.Box(-float(action_limit), float(action_limit),
                                       (r.n_channels,), dtype=np.float64)
        self._rest = r.rest_angles[r.sensors]
        self._free = r.built.node_qpos_address() >= 0
        self._u = np.zeros(self.n_actuators)

    def _world(self):
        return self.robot.model, self.robot.data

    def _frame_renderer(self):
        from origami_mj.rendering.video import FrameRenderer

        # the camera tracks the body's centre
        return FrameRenderer(self.robot.built, self.width, self.height, **self.camera_config)

    def _reset_robot(self, seed) -> None:
        """Reset the robot, displace its free vertices by the reset noise, zero the
        actuators' set-points (the subclass finishes with ``mj_forward``)."""
        gym.Env.reset(self, seed=seed)
        r = self.robot
        r.reset()
        if self.reset_noise_scale > 0:
            idx = r.built.node_qpos_address()[self._free]
            r.data.qpos[idx] += self.np_random.uniform(-self.reset_noise_scale,
                                                       self.reset_noise_scale, len(idx))
        self._u = np.zeros(self.n_actuators)

    def _actuator_targets(self, t) -> np.ndarray:
        """(T, actuators) controls of the robot's teacher signals at times ``t``."""
        z = np.asarray(self.robot.targets(t), dtype=float)
        return np.array([self.robot.actuator_controls(row) for row in z])

    @classmethod
    def _inputs_batch(cls, envs, actions: np.ndarray) -> np.ndarray:
        """(n, channels) feedback signals of the worlds' checked actions (n, ...): the
        actions themselves (an env with external inputs, e.g. a steering command, applies
        those and strips them here)."""
        return actions

    # -- the step, batched over worlds (a single env is a batch of one) -----------------
    def _health_fields(self) -> tuple:
        """What every reservoir robot's step end reads: the plugin's divergence record,
        the warning counters and the crease sensors."""
        return (("plugin_state", self._record, self._record + 1), ("warning", 0, None),
                ("sensordata", 0, len(self.robot.sensors)))

    def step_fields(self) -> tuple:
        anchors = (("eq_active", 0, None),) if self.robot.anchors is not None else ()
        return self._health_fields() + anchors

    @classmethod
    def _prepare_batch(cls, envs, step) -> None:
        e0 = envs[0]
        r0 = e0.robot
        a = cls._inputs_batch(envs, step.actions)
        # the whole step's rest-angle setpoints at once: the filter depends only on the
        # command, not on the state
        robots = step.memo("robots", lambda: [e.robot for e in envs])
        act = type(r0).actuator_controls_batch(robots, a)
        rows = step.rows("_u")
        target = np.tanh(act)
        u = slew_within(rows.get(), target, e0._slew_bound)  # (frame_skip, n, k)
        # the command itself where the limit did not bind (exact), else the limited one
        z = np.where(u == target, act, to_ctrl(u))
        step.a, step.z = a, z  # z: (frame_skip, n, k)
        rows.set(u[-1])  # the filter's state, per world

    @classmethod
    def _chunk_control_batch(cls, envs, run, j: int, step) -> np.ndarray:
        e0 = envs[0]
        every = len(run) == len(envs)
        sps, na = e0.robot.steps_per_sample, e0.n_actuators
        z = step.z if every else step.z[:, run]  # (frame_skip, len(run), k)
        # the whole step: each period's controls held for its physics steps
        held = z.transpose(1, 0, 2)
        if sps > 1:
            held = np.repeat(held, sps, axis=1)
        if na == e0.robot.model.nu:  # every control is an actuator's (a strided view is read in place)
            return held
        datas = step.datas if every else [step.datas[i] for i in run]
        out = np.repeat(gather(datas, "ctrl")[:, None], e0.frame_skip * sps, axis=1)
        out[:, :, :na] = held
        return out

    @classmethod
    def _sample_switches_batch(cls, envs, run, step):
        r0 = envs[0].robot
        if r0.anchors is None:
            return None
        zero_warm = envs[0].zero_warm_each_sample

        def switches(rows=None):
            robots = step.memo("robots", lambda: [e.robot for e in envs])
            rules = np.array([r.anchor_rule.address for r in robots], dtype=np.uintp)
            mems = np.array([r.anchor_memory.address for r in robots], dtype=np.uintp)
            if rows is not None:
                rules, mems = rules[rows], mems[rows]
            return SampleSwitches(rules, mems, len(r0.anchor_memory.block),
                                  r0.steps_per_sample, zero_warm_each_sample=zero_warm)

        if len(run) != len(envs):
            return switches(run)
        return step.memo(("switches", zero_warm), switches)

    @classmethod
    def _after_chunk_batch(cls, envs, j: int, step) -> None:
        r0 = envs[0].robot
        if r0.anchors is not None:
            # the worlds' anchor states as the C rule left them (a diverged world's as its
            # last healthy sample period left them)
            eq = step.memo("anchor_eq", lambda: as_slice(r0._eq))
            step.anchored = step.field("eq_active")[:, eq] != 0

    @classmethod
    def _diverged_batch(cls, envs, step) -> np.ndarray:
        """Per world, why its simulation diverged this step (None: healthy)."""
        n = len(envs)
        datas = step.datas
        # a world whose chunks all ended ok has a finite state and sensors and raised no
        # bad-value warning in them (checked in C for every world, envs/_native.py);
        # here: the plugin's watch latched a trip, or a warning stands from before
        rec = envs[0]._record
        tripped = step.field("plugin_state", rec, rec + 1)[:, 0] != 0
        warned = step.field("warning")[:, :, 1].any(axis=1)  # any warning at all
        ok = step.ok
        why = np.full(n, None, dtype=object)
        bad = ~ok | tripped | warned
        if not bad.any():
            return why
        for i in np.flatnonzero(bad).tolist():
            e, d = envs[i], datas[i]
            if not ok[i]:
                why[i] = UNHEALTHY
            elif numerical_warnings(d):
                why[i] = "MuJoCo numerical warning (the state blew up); reduce the timestep"
            elif tripped[i]:
                why[i] = divergence.brief(e.robot.sim.divergence(), "lattice")
        return why

    @classmethod
    def _finish_batch(cls, envs, step):
        """The step's end for every world: divergence, the episode's end, the control cost
        and the infos as columns; :meth:`_outcome_batch` (what a subclass changes) gives
        the observations and the task's reward of the worlds that did not diverge."""
        e0 = envs[0]
        n = len(envs)
        why = cls._diverged_batch(envs, step)
        diverged = why != None  # noqa: E711 (elementwise on the object array)
        ended_by = np.full(n, None, dtype=object)
        ended_by[diverged] = "diverged"
        obs = np.zeros((n, e0.obs_dim))
        info = InfoColumns(n)
        # the task's reward terms before and after the control cost (the sum's order)
        first, last = cls._outcome_batch(envs, np.flatnonzero(~diverged), obs, ended_by, info,
                                         step)
        a = step.a
        ctrl = -e0.ctrl_cost_weight * np.einsum("ij,ij->i", a, a)
        reward = first + ctrl if last is None else first + ctrl + last
        terminated = ended_by != None  # noqa: E711
        info.add("terminated_by", ended_by, mask=terminated)
        info.add("diverged", why, mask=diverged)
        info.add("reward_ctrl", ctrl)
        return obs, reward, terminated, info

    @classmethod
    def _outcome_batch(cls, envs, alive, obs, ended_by, info, step):
        """The task's part of the step's end for the worlds ``alive`` (indices of those
        that did not diverge): observations into ``obs[alive]``, an episode end into
        ``ended_by``, infos, and the reward terms (first, last) summed as
        first + ctrl + last (last may be None)."""
        raise NotImplementedError
