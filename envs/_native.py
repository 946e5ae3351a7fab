"""Stepping worlds in place on C threads: the one code path of every environment.

An env step is a few *chunks*; each chunk is a fixed number of physics steps under a
control sequence the env computes beforehand (its actuator filter is a deterministic
function of the command, see :mod:`origami_mj.envs._actuation`). Between chunks the env
may do bookkeeping in Python (the ground robots switch their anchors every sample
period). A single env steps its one world through :class:`WorldStepper` exactly as the
vector env steps N worlds, so the two agree bit for bit: each world's own ``MjData``
(its state, the lattice plugin's per-``MjData`` state and scratch) is stepped in place by
one C call for all worlds of a chunk (:func:`origami_mj.mjcf.world_states.step_worlds`,
on MuJoCo's batch thread pool), with the controls written before every step as
``mujoco.rollout`` writes them, and the solver's warm start zero at every chunk's start
(as the earlier rollout-based stepping had it, so results did not change).

A world diverged when its state or sensors are non-finite after the chunk, or its clock
did not advance by the chunk's steps: MuJoCo's auto-reset after a numerical warning sends
it back to t = 0, which the C loop checks after every physics step (it stops stepping
that world there). MuJoCo's warning counters stay in the world's own data, where the
envs read them.
"""

from __future__ import annotations

import time

import mujoco
import numpy as np

from origami_mj.envs._actuation import check_action
from origami_mj.mjcf.world_states import WorldPool, addresses, get_states, step_worlds

STATE = mujoco.mjtState.mjSTATE_FULLPHYSICS
CTRL = int(mujoco.mjtState.mjSTATE_CTRL)
CTRL_EQ = CTRL | int(mujoco.mjtState.mjSTATE_EQ_ACTIVE)
INTEGRATION = int(mujoco.mjtState.mjSTATE_INTEGRATION)


class WorldStepper:
    """Runs chunks of worlds on ``nthread`` threads (0 or 1: the calling thread)."""

    def __init__(self, model: mujoco.MjModel, nthread: int = 0):
        self.nthread = int(nthread)
        self._model = model
        # MuJoCo's batch pool, made for the largest number of worlds stepped so far
        self._pool: WorldPool | None = None
        #: wall seconds spent stepping in C (the raw physics), for benchmarks
        self.physics_seconds = 0.0
        #: a list to which each chunk's (models, initial states under mjSTATE_INTEGRATION,
        #: controls, control_spec) is appended (None: not recorded), for benchmarks to
        #: replay
        self.record = None

    def step(self, models, datas, controls: np.ndarray, control_spec: int = CTRL) -> np.ndarray:
        """Advance each (model, data) pair in place by ``controls[i]`` (nstep, ncontrol):
        ``datas[i]`` holds the final state, the last step's sensor readings and the last
        controls. Returns a bool array: True where the world stayed finite and its clock
        advanced (the others stopped where that failed)."""
        n = len(datas)
        maddr, daddr = addresses(models), addresses(datas)  # kept per list of worlds
        if self.record is not None:
            init = np.empty((n, mujoco.mj_stateSize(models[0], INTEGRATION)))
            get_states(maddr, daddr, init, INTEGRATION)
            self.record.append((list(models), init, np.ascontiguousarray(controls, np.float64),
                                control_spec))
        tic = time.perf_counter()
        ok = step_worlds(self._pool_for(n), maddr, daddr, controls, control_spec)
        self.physics_seconds += time.perf_counter() - tic
        return ok

    def _pool_for(self, n: int) -> WorldPool | None:
        if self.nthread <= 1:
            return None
        if self._pool is None or self._pool.nworld < n:
            if self._pool is not None:
                self._pool.close()
            self._pool = WorldPool(self._model, n, self.nthread)
        return self._pool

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
