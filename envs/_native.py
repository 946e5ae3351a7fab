"""Stepping worlds through ``mujoco.rollout``: the one code path of every environment.

An env step is a few *chunks*; each chunk is a fixed number of physics steps under a
control sequence the env computes beforehand (its actuator filter is a deterministic
function of the command, see :mod:`origami_mj.envs._actuation`). Between chunks the env
may do bookkeeping in Python (the ground robots switch their anchors every sample
period). A single env steps its one world through :class:`WorldStepper` exactly as the
vector env steps N worlds on a thread pool, so the two agree bit for bit: the state
(``mjSTATE_FULLPHYSICS``: time, qpos, qvel, act, the lattice plugin's per-``MjData``
state) goes in and comes out through ``mj_getState``/``mj_setState``, for all worlds of a
chunk in one C call each way (:mod:`origami_mj.mjcf.world_states`), and the solver's
warm start is zero at every chunk's start in both (the thread that runs a world changes
from call to call, so a carried warm start could not be reproduced).

A world diverged when its state is non-finite or its time did not advance by the
chunk's steps (MuJoCo's auto-reset after a numerical warning sends it back to t = 0);
the write-back checks every number of every world's final state and sensors for that,
in C, at every chunk.
"""

from __future__ import annotations

import time

import mujoco
import numpy as np
from mujoco import rollout

from origami_mj.envs._actuation import check_action
from origami_mj.mjcf.world_states import addresses, end_chunk, get_states

STATE = mujoco.mjtState.mjSTATE_FULLPHYSICS
CTRL = int(mujoco.mjtState.mjSTATE_CTRL)
CTRL_EQ = CTRL | int(mujoco.mjtState.mjSTATE_EQ_ACTIVE)


class WorldStepper:
    """Runs chunks of worlds on ``nthread`` threads (0: the calling thread)."""

    def __init__(self, model: mujoco.MjModel, nthread: int = 0):
        self.nthread = int(nthread)
        # one scratch MjData per thread; the lattice plugin keeps its scratch and state
        # per MjData, so threads never share it
        self._datas = [mujoco.MjData(model) for _ in range(max(1, self.nthread))]
        self._pool = rollout.Rollout(nthread=self.nthread) if self.nthread > 0 else None
        self._nstate = mujoco.mj_stateSize(model, STATE)
        self._nsensor = model.nsensordata
        self._nv = model.nv
        # rollout writes every step's state and sensors (93 MB at 64 worlds x 80 steps for
        # the quadruped) though only the last is used: kept between calls, so each chunk
        # does not map, fault in and zero fresh pages
        self._buffers = {}
        #: wall seconds spent inside ``mujoco.rollout`` (the raw physics), for benchmarks
        self.physics_seconds = 0.0
        #: a list to which each rollout call's (models, initial state, controls,
        #: control_spec) is appended (None: not recorded), for benchmarks to replay
        self.record = None

    def step(self, models, datas, controls: np.ndarray, control_spec: int = CTRL) -> np.ndarray:
        """Advance each (model, data) pair by ``controls[i]`` (nstep, ncontrol); the final
        state and last sensor readings are written back into ``datas[i]``. Returns a
        bool array: True where the world stayed finite and its clock advanced."""
        n = len(datas)
        nstep = controls.shape[1]
        if n == 1 and np.all(controls[0] == controls[0, :1]):
            return self._step_direct(models[0], datas[0], controls[0], control_spec)
        init, warm, state_buf, sens_buf = self._buffers_for(n, nstep)
        # every world's state in one C call each way (world_states.c)
        maddr, daddr = addresses(models), addresses(datas)  # kept per list of worlds
        get_states(maddr, daddr, init, STATE)
        kw = dict(control_spec=control_spec, nstep=nstep, initial_warmstart=warm,
                  skip_checks=True, state=state_buf, sensordata=sens_buf)
        controls = np.ascontiguousarray(controls, dtype=np.float64)
        if self.record is not None:
            self.record.append((list(models), init.copy(), controls.copy(), control_spec))
        tic = time.perf_counter()
        if self._pool is None:
            state, sens = rollout.rollout(list(models), self._datas, init, controls, **kw)
        else:
            state, sens = self._pool.rollout(list(models), self._datas, init, controls, **kw)
        self.physics_seconds += time.perf_counter() - tic
        # which worlds stayed finite with their clock advanced, and the final state,
        # sensors and controls of those written back, in one C pass (world_states.c)
        t0 = init[:, 0]
        advance = nstep * models[0].opt.timestep
        tol = 1e-6 * max(1.0, float(np.max(t0)) + advance)
        last_ctrl = controls[:, -1, :models[0].nu] if control_spec & CTRL else None
        ok = end_chunk(maddr, daddr, t0, advance, tol, state[:, -1], STATE, sens[:, -1],
                       last_ctrl)
        return ok

    def _buffers_for(self, n: int, nstep: int):
        """(initial state, zero warm start, state out, sensors out) arrays for n worlds of
        nstep steps: the first n rows of arrays kept per nstep and grown to the largest n
        asked for (a vector env steps fewer worlds when some await their reset)."""
        b = self._buffers.get(nstep)
        if b is None or len(b[0]) < n:
            b = self._buffers[nstep] = (np.empty((n, self._nstate)), np.zeros((n, self._nv)),
                                        np.empty((n, nstep, self._nstate)),
                                        np.empty((n, nstep, self._nsensor)))
        init, warm, state, sens = (x[:n] for x in b)
        warm[:] = 0.0  # rollout only reads it; zeroed anyway, it must be zero
        return init, warm, state, sens

    @staticmethod
    def _step_direct(m, d, control, control_spec) -> np.ndarray:
        """One world under a constant control, stepped in place: what ``rollout`` does
        (zero warm start, the control written before every step), without its copies."""
        t_expect = d.time + len(control) * m.opt.timestep
        d.qacc_warmstart[:] = 0.0
        d.ctrl[:] = control[0, :m.nu]
        if control_spec & int(mujoco.mjtState.mjSTATE_EQ_ACTIVE):
            d.eq_active[:] = control[0, m.nu:m.nu + m.neq]
        mujoco.mj_step(m, d, len(control))
        # a NaN or inf anywhere makes the sum non-finite
        total = d.qpos.sum() + d.qvel.sum() + d.sensordata.sum()
        ok = bool(np.isfinite(total)) and abs(d.time - t_expect) < 1e-6 * max(1.0, t_expect)
        return np.array([ok])

    def close(self):
        if self._pool is not None:
            self._pool.close()
            self._pool = None


class NativeStepping:
    """Mixin: ``step`` through chunks on a :class:`WorldStepper` of the env's own.

    The env provides ``_world()`` -> (model, data), ``n_chunks``, ``control_spec`` and
    the batched class-level hooks below over a list of worlds built from the same
    arguments. :meth:`_step_worlds` runs them: the vector env for its N worlds, a single
    env for itself (N = 1), so the two run the same code; ``_prepare`` and
    ``_chunk_control`` are the hooks on a batch of one.
    """

    n_chunks = 1
    control_spec = CTRL

    def _stepper(self) -> WorldStepper:
        s = getattr(self, "_own_stepper", None)
        if s is None:
            s = self._own_stepper = WorldStepper(self._world()[0], nthread=0)
        return s

    def _native_step(self, action):
        a = check_action(action, self.action_space)
        obs, reward, terminated, truncated, info = self._step_worlds(
            [self], a[None], self._stepper())
        return (obs[0], float(reward[0]), bool(terminated[0]), bool(truncated[0]),
                info.world(0))

    def _prepare(self, action) -> None:
        type(self)._prepare_batch([self], check_action(action, self.action_space)[None])

    def _chunk_control(self, j: int) -> np.ndarray:
        return type(self)._chunk_control_batch([self], [0], j)[0]

    @classmethod
    def _step_worlds(cls, envs, actions: np.ndarray, stepper: WorldStepper):
        """One env step of the worlds ``envs`` (instances of this class) under their
        checked ``actions`` (n, ...): (obs (n, obs_dim), rewards (n,), terminated (n,),
        truncated (n,), infos: :class:`~origami_mj.envs._batch.InfoColumns`)."""
        cls._prepare_batch(envs, actions)
        e0 = envs[0]
        ok = np.ones(len(envs), dtype=bool)
        for j in range(e0.n_chunks):
            run = np.flatnonzero(ok)
            if run.size:
                ctrl = cls._chunk_control_batch(envs, run, j)
                worlds = [envs[i]._world() for i in run]
                ok[run] = stepper.step([w[0] for w in worlds], [w[1] for w in worlds], ctrl,
                                       e0.control_spec)
            cls._after_chunk_batch(envs, j, ok)
        return cls._finish_batch(envs)

    @classmethod
    def _prepare_batch(cls, envs, actions) -> None:
        """Take the worlds' checked ``actions`` (n, ...) for this step."""
        raise NotImplementedError

    @classmethod
    def _chunk_control_batch(cls, envs, run, j: int) -> np.ndarray:
        """(len(run), nstep, ncontrol): chunk j's controls of the worlds ``envs[run]``."""
        raise NotImplementedError

    @classmethod
    def _after_chunk_batch(cls, envs, j: int, ok: np.ndarray) -> None:
        """After chunk j: ``ok`` (n,) which worlds are still healthy (default: kept)."""
        for e, o in zip(envs, ok.tolist()):
            e._ok = o

    @classmethod
    def _finish_batch(cls, envs):
        """The step's (obs, rewards, terminated, truncated, infos as
        :class:`~origami_mj.envs._batch.InfoColumns`)."""
        raise NotImplementedError
