"""What the reservoir-driven ground robots' environments share (Miura crawler, quadruped).

A subclass builds ``self.robot`` (a :class:`~origami_mj.robots.reservoir_robot.
ReservoirRobot`) and sets ``self.travel_axis`` (0 = x, 1 = y). One env step holds the
action (the feedback signals z, one per channel) for ``frame_skip`` sample periods of the
robot (10 ms each; anchors switch every period).

Actuation: each channel's rest angles are phi0 + W tanh(z) (Eq. 5.12); the rest angle of
every crease moves at most ``max_fold_rate`` rad/s
(:class:`~origami_mj.envs._actuation.FoldRateLimit`, applied once per sample period, the
controller's update rate), and the crease moment is bounded because |W tanh(z)| <= |W|.
The text has no prototype of these robots; the default rate is twice the peak rest-angle
rate of the robot's own teacher gait (``gait_fold_rate``), an actuator sized for the gait
with a 2x margin. The physics is stepped in C (:mod:`origami_mj.envs._native`), one
chunk per sample period with the anchors' ``eq_active`` in the control vector (one chunk
per env step for a robot without anchors); the anchors and the observation read the
crease sensors of the period's last physics step (one timestep of sensor latency), so
the single env and the vector env run the same code.
``info["unphysical_speed"]`` flags a centre-of-mass speed above ``max_fold_rate`` times
the body's largest span: more than folding can move a body that does not slide. Reward: forward speed of the centre of
mass minus ``ctrl_cost_weight * |a|^2``. Termination: the body flips (its mean facet
normal turns below the horizontal) or the simulation diverges (a MuJoCo numerical
warning, a non-finite state, or the plugin's per-step watch: a bar strained past
``max_strain``, a crease past the scene's ``max_excursion``); ``info["terminated_by"]``
says which and ``info["diverged"]`` names the time and the worst crease and bar.
"""

from __future__ import annotations

import gymnasium as gym
import mujoco
import numpy as np
from gymnasium import spaces

from origami_mj.envs._actuation import FoldRateLimit, gait_fold_rate, to_ctrl
from origami_mj.envs._batch import (InfoColumns, gather, hold_rows, node_positions,
                                    node_velocities, stack)
from origami_mj.envs._native import CTRL_EQ, UNHEALTHY, NativeStepping
from origami_mj.envs._world_rows import WorldRow
from origami_mj.robots.reservoir_robot import update_anchors
from origami_mj.simulation import divergence, numerical_warnings


class GroundRobotEnv(NativeStepping, gym.Env):
    metadata = {"render_modes": ["rgb_array", "human"], "render_fps": 20}
    travel_axis = 0
    #: whether the reward uses the distance the centre of mass travels in a step
    rewards_travel = True
    # the actuators' rest-angle set-points (rad), the step count, the episode's forward
    # reward so far and the z of the body's mean facet normal (1 upright, < 0 flipped),
    # per world (rows a vector env's worlds share, see envs/_world_rows.py)
    _u = WorldRow()
    _k = WorldRow(np.int64)
    _gained = WorldRow()
    _upright = WorldRow()

    def _setup(self, frame_skip, episode_seconds, action_limit, forward_reward_weight,
               ctrl_cost_weight, reset_noise_scale, max_strain, render_mode, width, height,
               camera_config, max_fold_rate=None, fall_tilt=0.5 * np.pi,
               fall_forfeits_progress=False):
        if int(frame_skip) != frame_skip or frame_skip < 1:
            raise ValueError(f"frame_skip={frame_skip!r} is invalid: must be an integer >= 1")
        if not (np.isfinite(episode_seconds) and episode_seconds > 0):
            raise ValueError(f"episode_seconds={episode_seconds!r} is invalid: must be > 0")
        if not (np.isfinite(action_limit) and action_limit > 0):
            raise ValueError(f"action_limit={action_limit!r} is invalid: must be > 0")
        if not (np.isfinite(reset_noise_scale) and reset_noise_scale >= 0):
            raise ValueError(f"reset_noise_scale={reset_noise_scale!r} is invalid: must be >= 0 m")
        if not (np.isfinite(fall_tilt) and 0 < fall_tilt <= 0.5 * np.pi):
            raise ValueError(f"fall_tilt={fall_tilt!r} is invalid: must be in (0, pi/2] rad")
        # the episode ends when the body's mean facet normal tilts past this from vertical
        # (pi/2: flipped, the normal below the horizontal)
        self._fall_cos = float(np.cos(fall_tilt)) if fall_tilt < 0.5 * np.pi else 0.0
        self.fall_forfeits_progress = bool(fall_forfeits_progress)
        self._gained = 0.0  # the episode's forward reward so far
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode={render_mode!r} is invalid: must be None or one of "
                             f"{self.metadata['render_modes']}")
        r = self.robot
        # the limits act on the actuators (a robot may drive several per output, the
        # crawler one per segment and half): the teacher gait's actuator controls
        self.n_actuators = len(r.feedback_weights)
        self.gait_fold_rate = gait_fold_rate(self._actuator_targets, r.feedback_weights,
                                             1.0 / r.frequency)
        if max_fold_rate is None:
            max_fold_rate = 2.0 * self.gait_fold_rate
        self.fold_limit = FoldRateLimit(float(max_fold_rate))
        span = np.ptp(r.pattern.nodes, axis=0).max()
        self.speed_flag = float(self.fold_limit.max_rate * span)
        self.frame_skip = int(frame_skip)
        # one chunk per sample period where the anchors switch between periods; a robot
        # without anchors has nothing to do between them: one chunk holds the whole step,
        # one state round trip per world instead of frame_skip (the solver's warm start
        # then carries over between periods instead of starting at zero: no difference
        # without constraints, as in the manipulator)
        self.n_chunks = self.frame_skip if r.anchors is not None else 1
        self.control_spec = CTRL_EQ
        self.dt = self.frame_skip * r.sample_period
        self.metadata = dict(self.metadata, render_fps=max(1, int(round(1.0 / self.dt))))
        self.n_steps = int(round(episode_seconds / self.dt))
        self.forward_reward_weight = float(forward_reward_weight)
        self.ctrl_cost_weight = float(ctrl_cost_weight)
        self.reset_noise_scale = float(reset_noise_scale)
        self.max_strain = float(max_strain)
        # the plugin checks this bound at every step (model-wide, see LatticeSimulation)
        r.model.numeric("origami_max_strain").data[0] = self.max_strain
        # the plugin's divergence status in data.plugin_state (0: healthy)
        self._record = divergence.record_offset(r.model)
        n = r.n_channels
        self.action_space = spaces.Box(-float(action_limit), float(action_limit), (n,),
                                       dtype=np.float64)
        self.obs_dim = len(r.sensors) + 3 + len(r._anchor_state) + 1
        self.observation_space = spaces.Box(-np.inf, np.inf, (self.obs_dim,), dtype=np.float64)
        self.render_mode = render_mode
        self.width, self.height = int(width), int(height)
        self.camera_config = dict(camera_config or {})
        self._renderer = None
        self._viewer = None
        self._k = 0
        self._rest = r.rest_angles[r.sensors]
        faces = r.pattern.faces
        self._faces = faces
        self._up0 = np.sign(self._normal_z(r.sim.node_positions())) or 1.0
        self._upright = 1.0  # until the first observation measures it
        self._free = r.built.node_qpos_address() >= 0
        self._u = np.zeros(self.n_actuators)

    def _normal_z(self, x) -> float:
        return float(self._normal_z_batch(x[None])[0])

    def _normal_z_batch(self, x) -> np.ndarray:
        """(n,) z of the mean facet normal of n bodies' node positions x (n, nodes, 3)."""
        f = self._faces
        # coordinates first (3, n, nodes): every array below is contiguous, half the cost
        # of the same arithmetic on (n, facets, 3) slices
        xt = np.ascontiguousarray(np.moveaxis(x, -1, 0))
        p = xt[:, :, f[:, 0]]
        a, b = xt[:, :, f[:, 1]] - p, xt[:, :, f[:, 2]] - p
        # the cross products written out (np.cross's axis handling cost more than the
        # arithmetic on these short arrays), each component summed over the facets
        nx = (a[1] * b[2] - a[2] * b[1]).sum(axis=1)
        ny = (a[2] * b[0] - a[0] * b[2]).sum(axis=1)
        nz = (a[0] * b[1] - a[1] * b[0]).sum(axis=1)
        return nz / (np.sqrt(nx * nx + ny * ny + nz * nz) + 1e-300)

    def _world(self):
        return self.robot.model, self.robot.data

    def _obs(self) -> np.ndarray:
        obs, upright = type(self)._obs_batch([self], [self.robot.sim])
        self._upright = upright[0]
        return obs[0]

    @classmethod
    def _obs_batch(cls, envs, sims, datas=None, x=None, phi=None, qvel=None,
                   anchored=None) -> tuple[np.ndarray, np.ndarray]:
        """(n, obs_dim) observations of the worlds and (n,) the z of their mean facet
        normals (``sims``: their robots' simulations; ``datas``, ``x``, ``phi``, ``qvel``,
        ``anchored``: their data list, node positions, sensors, qvel rows and anchor
        states, if at hand)."""
        e0 = envs[0]
        r0 = e0.robot
        datas = [s.data for s in sims] if datas is None else datas
        if phi is None:
            phi = gather(datas, "sensordata", 0, len(r0.sensors))
        v = np.matmul(r0._masses, node_velocities(sims, datas, qvel)) / r0._masses.sum()
        # kept apart from the observation: a subclass's extra entries come after it
        x = node_positions(sims, datas) if x is None else x
        upright = e0._up0 * e0._normal_z_batch(x)
        if anchored is None:
            anchored = stack([e.robot._anchor_state for e in envs])
        parts = [phi - e0._rest, v, anchored.astype(float), upright[:, None]]
        extra = cls._extra_obs_batch(envs)
        if extra is not None:
            parts.append(extra)
        return np.concatenate(parts, axis=1).astype(np.float64), upright

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        r = self.robot
        r.reset()
        if self.reset_noise_scale > 0:
            d = r.data
            idx = r.built.node_qpos_address()[self._free]
            d.qpos[idx] += self.np_random.uniform(-self.reset_noise_scale,
                                                  self.reset_noise_scale, len(idx))
            # keep the lowest vertex on, not in, the ground
            z = r.sim.node_positions()[:, 2]
            lift = r.scene.node_radius - z.min()
            zadr = r.built.node_qpos_address()[:, 2]
            d.qpos[zadr[zadr >= 0]] += max(0.0, lift)
        mujoco.mj_forward(r.model, r.data)
        self._k = 0
        self._gained = 0.0
        self._u = np.zeros(self.n_actuators)
        r._update_anchors(r.data.sensordata[:len(r.sensors)].copy())
        return self._obs(), {"com": r.com().tolist()}

    def _actuator_targets(self, t) -> np.ndarray:
        """(T, actuators) controls of the robot's teacher signals at times ``t``."""
        z = np.asarray(self.robot.targets(t), dtype=float)
        return np.array([self.robot.actuator_controls(row) for row in z])

    def step(self, action):
        return self._native_step(action)

    def _inputs(self, a: np.ndarray) -> np.ndarray:
        """The feedback signals of a checked action (a subclass with external inputs,
        e.g. a steering command, applies those and strips them here)."""
        return a

    @classmethod
    def _inputs_batch(cls, envs, actions: np.ndarray) -> np.ndarray:
        """(n, channels) :meth:`_inputs` of the worlds' checked actions (n, ...)."""
        if cls._inputs is GroundRobotEnv._inputs:
            return actions
        return stack([e._inputs(x) for e, x in zip(envs, actions)])

    def _progress(self, c0: np.ndarray, c1: np.ndarray) -> float:
        """Distance made good over the step (m): along the travel axis by default."""
        return float(self._progress_batch([self], c0[None], c1[None])[0])

    @classmethod
    def _progress_batch(cls, envs, c0: np.ndarray, c1: np.ndarray) -> np.ndarray:
        """(n,) :meth:`_progress` of n worlds from their centres of mass (n, 3) before
        and after the step (a subclass that changes one changes both)."""
        ax = envs[0].travel_axis
        return c1[:, ax] - c0[:, ax]

    def _extra_obs(self) -> np.ndarray:
        return np.zeros(0)

    @classmethod
    def _extra_obs_batch(cls, envs) -> np.ndarray | None:
        """(n, k) the worlds' :meth:`_extra_obs` (None: none, k = 0)."""
        if cls._extra_obs is GroundRobotEnv._extra_obs:
            return None
        extra = [e._extra_obs() for e in envs]
        return stack(extra) if extra[0].size else None

    # -- the step, batched over worlds (a single env is a batch of one) -----------------
    def _health_fields(self) -> tuple:
        """What every ground robot's step end reads: the plugin's divergence record,
        the warning counters and the crease sensors."""
        return (("plugin_state", self._record, self._record + 1), ("warning", 0, None),
                ("sensordata", 0, len(self.robot.sensors)))

    def step_fields(self) -> tuple:
        return self._health_fields() + (("qpos", 0, None), ("qvel", 0, None))

    @classmethod
    def _prepare_batch(cls, envs, step) -> None:
        e0 = envs[0]
        r0 = e0.robot
        actions = step.actions
        a = cls._inputs_batch(envs, actions)
        # the whole step's rest-angle setpoints at once: the filter depends only on the
        # command, not on the state
        robots = step.memo("robots", lambda: [e.robot for e in envs])
        act = type(r0).actuator_controls_batch(robots, a)
        rows = step.rows("_u")
        u = e0.fold_limit.setpoints(rows.get(), act, r0.feedback_weights,
                                    r0.sample_period, e0.frame_skip)  # (frame_skip, n, k)
        # the command itself where the limit did not bind (exact), else the limited one
        z = np.where(u == np.tanh(act), act, to_ctrl(u))
        # the step's starting centre of mass, for the locomotion reward (a task whose
        # reward does not use it, the manipulator's, skips it)
        step.c0 = (cls._com_batch(envs, datas=step.datas) if cls.rewards_travel else
                   np.full((len(envs), 3), np.nan))
        step.a, step.z = a, z  # z: (frame_skip, n, k)
        rows.set(u[-1])  # the filter's state, per world

    @staticmethod
    def _com_batch(envs, x=None, datas=None) -> np.ndarray:
        """(n, 3) centres of mass of the worlds' vertices, m (``x``: their node positions,
        if at hand; ``datas``: the worlds' data list, if at hand)."""
        r0 = envs[0].robot
        if x is None:
            x = node_positions([e.robot.sim for e in envs], datas)
        return np.matmul(r0._masses, x) / r0._masses.sum()

    @classmethod
    def _chunk_control_batch(cls, envs, run, j: int, step) -> np.ndarray:
        e0 = envs[0]
        every = len(run) == len(envs)
        datas = step.datas if every else [step.datas[i] for i in run]
        rows = np.concatenate([gather(datas, "ctrl"), gather(datas, "eq_active")], axis=1)
        sps, na = e0.robot.steps_per_sample, e0.n_actuators
        z = step.z if every else step.z[:, run]  # (frame_skip, len(run), k)
        if e0.n_chunks == e0.frame_skip:  # chunk j is sample period j
            rows[:, :na] = z[j]
            return hold_rows(rows, sps)
        # the whole step: each period's controls held for its physics steps
        out = np.repeat(rows[:, None], e0.frame_skip * sps, axis=1)
        out[:, :, :na] = np.repeat(z.transpose(1, 0, 2), sps, axis=1)
        return out

    @classmethod
    def _after_chunk_batch(cls, envs, j: int, step) -> None:
        if envs[0].robot.anchors is not None:
            ok = step.ok
            step.anchored = None  # the worlds' anchor states, where all were switched
            if ok.all():
                robots = step.memo("robots", lambda: [e.robot for e in envs])
                sims = step.memo("sims", lambda: [r.sim for r in robots])
                ns = len(robots[0].sensors)
                x = node_positions(sims, step.datas, qpos=step.field("qpos"))
                step.anchored = update_anchors(robots, step.field("sensordata", 0, ns), x)
                return
            robots = [e.robot for e, o in zip(envs, ok.tolist()) if o]
            if robots:
                ns = len(robots[0].sensors)
                update_anchors(robots, gather([r.data for r in robots], "sensordata", 0, ns))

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
        for i in np.flatnonzero(~ok | tripped | warned).tolist():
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
        steps = step.rows("_k")
        k = steps.get() + 1
        steps.set(k)
        truncated = (k >= e0.n_steps) & ~terminated
        return obs, reward, terminated, truncated, info

    @classmethod
    def _outcome_batch(cls, envs, alive, obs, ended_by, info, step):
        """Observations (into ``obs[alive]``), a fall or flip (into ``ended_by``), infos,
        and the reward terms (forward, fall) of a locomotion step."""
        e0 = envs[0]
        n = len(envs)
        forward, speed, fall = np.zeros(n), np.zeros(n), np.zeros(n)
        com = np.zeros((n, 3))
        anchored = getattr(step, "anchored", None)
        if anchored is None:
            anchored = stack([e.robot._anchor_state for e in envs])
        if alive.size:
            every = alive.size == n
            sel = None if every else alive
            live = envs if every else [envs[i] for i in alive]
            datas = step.datas if every else [step.datas[i] for i in alive]
            sims = step.memo("sims", lambda: [e.robot.sim for e in envs])
            sims = sims if every else [sims[i] for i in alive]
            ns = len(e0.robot.sensors)
            q, qv, phi = (step.field(*f)[alive] for f in
                          (("qpos", 0, None), ("qvel", 0, None), ("sensordata", 0, ns)))
            x = node_positions(sims, datas, qpos=q)
            c1 = cls._com_batch(live, x)
            com[alive] = c1
            obs[alive], upright = cls._obs_batch(live, sims, datas, x, phi, qv, anchored[alive])
            step.rows("_upright").set(upright, sel)
            c0 = step.c0[alive]
            d = c1 - c0
            speed[alive] = np.sqrt(np.einsum("ij,ij->i", d, d)) / e0.dt
            forward[alive] = e0.forward_reward_weight * cls._progress_batch(live, c0, c1) / e0.dt
            is_alive = np.zeros(n, dtype=bool)
            is_alive[alive] = True
            up = np.zeros(n)
            up[alive] = upright
            flipped = is_alive & (up < 0)
            fell = is_alive & ~flipped & (up < e0._fall_cos)
            ended_by[flipped] = "flipped"
            ended_by[fell] = "fell"
        gains = step.rows("_gained")
        gained = gains.get() + forward
        gains.set(gained)
        if e0.fall_forfeits_progress and alive.size:
            # a fall gives back what the episode gained: diving forward never pays
            fall = np.where(flipped | fell, -np.maximum(0.0, gained), 0.0)
        has_com = np.zeros(n, dtype=bool)
        has_com[alive] = True
        info.add("com", com, mask=has_com, as_list=True)
        info.add("com_speed", speed)
        info.add("unphysical_speed", speed > e0.speed_flag)
        info.add("reward_forward", forward)
        info.add("reward_fall", fall)
        info.add("anchored", anchored.sum(axis=1))
        return forward, fall

    def render(self):
        if self.render_mode is None:
            return None
        r = self.robot
        if self.render_mode == "human":
            from origami_mj.rendering.video import launch_viewer

            if self._viewer is None:
                self._viewer = launch_viewer(r.model, r.data)  # no display: RenderError
            self._viewer.sync()
            return None
        from origami_mj.rendering.video import FrameRenderer

        if self._renderer is None:
            self._renderer = FrameRenderer(r.built, self.width, self.height,
                                           **self.camera_config)
        return self._renderer.render_qpos(r.data.qpos)  # camera tracks the body's centre

    def close(self):
        stepper = getattr(self, "_own_stepper", None)
        if stepper is not None:
            stepper.close()
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
        if self._viewer is not None:
            self._viewer.close()
            self._viewer = None

