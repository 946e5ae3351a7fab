"""Stepping worlds in place on C threads: the one code path of every environment.

An env step is a few *chunks*; each chunk is a fixed number of physics steps under a
control sequence the env computes beforehand (its actuator filter is a deterministic
function of the command, see :mod:`origami_mj.envs._actuation`). Between chunks the env
may do bookkeeping in Python; what must happen between the sample periods inside a
chunk (the ground robots' anchor switching) the C stepping does itself
(:meth:`NativeStepping._sample_switches_batch`). A single env steps its one world
through :class:`WorldStepper` exactly as the vector env steps N worlds, so the two agree
bit for bit: each world's own ``MjData`` (its state, the lattice plugin's per-``MjData``
state and scratch) is stepped in place by
one C call for all worlds of a chunk (:func:`origami_mj.simulation.world_states.step_worlds`,
on MuJoCo's batch thread pool), with the controls written before every step as
``mujoco.rollout`` writes them, and the solver's warm start zero at every chunk's start
(as the earlier rollout-based stepping had it, so results did not change).

A world diverged when its state or sensors are non-finite after the chunk, MuJoCo
raised a bad-qpos/qvel/qacc warning during it (a value past ``mjMAXVAL``; the builder
disables the auto-reset that would follow), or its clock did not advance by the chunk's
steps (where the auto-reset is on it sends the world back to t = 0: the C loop checks
after every physics step and stops stepping that world there). MuJoCo's warning
counters stay in the world's own data, where the envs read them.
"""

from __future__ import annotations

import time

import mujoco
import numpy as np

from origami_mj.envs._actuation import check_action
from origami_mj.envs._world_rows import Rows
from origami_mj.simulation.world_states import (WorldPool, addresses, gather, get_states,
                                          output_table, step_worlds)

STATE = mujoco.mjtState.mjSTATE_FULLPHYSICS
CTRL = int(mujoco.mjtState.mjSTATE_CTRL)
INTEGRATION = int(mujoco.mjtState.mjSTATE_INTEGRATION)

#: ``info["diverged"]`` of a world whose chunk the C stepping found unhealthy
UNHEALTHY = ("non-finite state, MuJoCo numerical warning or auto-reset (the state blew up); "
             "reduce the timestep")


class WorldStepper:
    """Runs chunks of worlds on ``nthread`` threads (0 or 1: the calling thread)."""

    def __init__(self, model: mujoco.MjModel, nthread: int = 0):
        self.nthread = int(nthread)
        self._model = model
        # MuJoCo's batch pool, made for the largest number of worlds stepped so far
        self._pool: WorldPool | None = None
        self._worlds = None  # (envs, models, datas, memo) of worlds_of's last list
        #: wall seconds spent stepping in C (the raw physics), for benchmarks
        self.physics_seconds = 0.0
        #: a list to which each chunk's (models, initial states under mjSTATE_INTEGRATION,
        #: controls, control_spec, switches) is appended (None: not recorded), for
        #: benchmarks to replay; the switches (None: none) carry copies of the worlds'
        #: anchor memories, so that a replay leaves the env's own as they are
        self.record = None

    def step(self, models, datas, controls: np.ndarray, control_spec: int = CTRL,
             fields: tuple = (), switches=None, body=None):
        """Advance each (model, data) pair in place by ``controls[i]`` (nstep, ncontrol):
        ``datas[i]`` holds the final state, the last step's sensor readings and the last
        controls. Returns a bool array: True where the world stayed finite and its clock
        advanced (the others stopped where that failed); with ``fields`` ((name, start,
        stop) each, as :func:`~origami_mj.simulation.world_states.gather` takes them), also
        {field: (N, ...) array} of them as each world's chunk left them, copied in C by
        the thread that stepped it. ``switches``: the worlds' anchor switching between
        sample periods (:class:`~origami_mj.simulation.world_states.SampleSwitches`);
        ``body``: their robot's :class:`~origami_mj.simulation.body_state.BodyState`, whose
        rows before and after the chunk come with the fields as ``"body"`` (N, 2, 10)."""
        n = len(datas)
        maddr, daddr = addresses(models), addresses(datas)  # kept per list of worlds
        if self.record is not None:
            init = np.empty((n, mujoco.mj_stateSize(models[0], INTEGRATION)))
            get_states(maddr, daddr, init, INTEGRATION)
            self.record.append((list(models), init, np.ascontiguousarray(controls, np.float64),
                                control_spec, switches and switches.copy()))
        table = output_table(datas, fields) if fields else None
        tic = time.perf_counter()
        out = step_worlds(self._pool_for(n), maddr, daddr, controls, control_spec, table,
                          switches, body)
        self.physics_seconds += time.perf_counter() - tic
        return out

    def worlds_of(self, envs) -> tuple[list, list, dict]:
        """The (models, datas) lists of the envs' worlds (``env._world()``) and a dict
        for what the hooks derive from the list alone (:meth:`StepBatch.memo`),
        remembered for the last list of envs (compared by identity of its elements: a
        vector env steps the same envs at every step, and an env's model and data are its
        own for its lifetime)."""
        c = self._worlds
        if c is None or c[0] != envs:
            pairs = [e._world() for e in envs]
            c = self._worlds = (list(envs), [p[0] for p in pairs], [p[1] for p in pairs], {})
        return c[1], c[2], c[3]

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


class StepBatch:
    """One env step of n worlds, handed to every batched hook.

    ``envs``: the step's envs; ``actions`` (n, ...): their checked actions; ``ok`` (n,)
    bool: which worlds are still healthy (updated in place after each chunk); ``models``,
    ``datas``: the worlds' ``MjModel`` and ``MjData`` lists, in the order of the envs. A hook may keep the step's
    batch arrays on it as attributes of its own (``prepare`` computes a quantity for all
    worlds, later hooks read it) instead of on each env: after the physics, every env's
    Python object is cold in the cache, and reading n of them back costs about 1 us each.
    """

    def __init__(self, envs: list, actions: np.ndarray, ok: np.ndarray, models: list,
                 datas: list, memo: dict | None = None):
        self.envs = envs
        self.actions, self.ok, self.models, self.datas = actions, ok, models, datas
        #: the env class's ``step_fields`` as the last chunk left them (copied in C)
        self.out: dict = {}
        self._memo = {} if memo is None else memo

    def memo(self, key, make):
        """``make()``, computed once per list of envs (the stepper keeps it with the
        list): for what depends only on which envs these are (their robots, a table of
        their :class:`~origami_mj.envs._world_rows.WorldRow` state), not on their state."""
        v = self._memo.get(key)
        if v is None:
            v = self._memo[key] = make()
        return v

    def rows(self, name: str) -> Rows:
        """The envs' :class:`~origami_mj.envs._world_rows.WorldRow` attribute ``name``
        as one :class:`~origami_mj.envs._world_rows.Rows` table (a vector env's worlds
        share it: read and written in one numpy call each)."""
        return self.memo(("rows", name), lambda: Rows.of(self.envs, name))

    def field(self, name: str, start: int = 0, stop: int | None = None) -> np.ndarray:
        """(n, ...) ``datas[i].<name>[start:stop]``: the copy the last chunk made where
        the env class lists it in ``step_fields`` (a field nothing writes between the
        chunk's end and this read), else gathered now. A fresh array, the caller's."""
        a = self.out.get((name, start, stop))
        return gather(self.datas, name, start, stop) if a is None else a


class NativeStepping:
    """Mixin: ``step`` through chunks on a :class:`WorldStepper` of the env's own.

    The env provides ``_world()`` -> (model, data), ``n_chunks``, ``control_spec`` and
    the batched class-level hooks below over a list of worlds built from the same
    arguments, each given the step's :class:`StepBatch`. :meth:`_step_worlds` runs them:
    the vector env for its N worlds, a single env for itself (N = 1), so the two run the
    same code; ``_prepare`` and ``_chunk_control`` are the hooks on a batch of one.
    """

    n_chunks = 1
    control_spec = CTRL

    def step_fields(self) -> tuple:
        """The (name, start, stop) fields the hooks read after a chunk (through
        :meth:`StepBatch.field`), copied out by the C stepping; none by default. Only
        fields that no hook writes between chunks (not ``ctrl``)."""
        return ()

    def step_body_state(self):
        """The :class:`~origami_mj.simulation.body_state.BodyState` the C stepping
        computes before and after each chunk (``step.body_before``, and ``"body"`` among
        the fields: the state after), or None (default): none."""
        return None

    def _stepper(self) -> WorldStepper:
        s = getattr(self, "_own_stepper", None)
        if s is None:
            s = self._own_stepper = WorldStepper(self._world()[0], nthread=0)
        return s

    def _native_step(self, action):
        a = check_action(action, self.action_space)
        obs, reward, terminated, info = self._step_worlds([self], a[None], self._stepper())
        return obs[0], float(reward[0]), bool(terminated[0]), False, info.world(0)

    def _prepare(self, action) -> None:
        m, d = self._world()
        self._batch_of_one = StepBatch([self], check_action(action, self.action_space)[None],
                                       np.ones(1, dtype=bool), [m], [d])
        type(self)._prepare_batch([self], self._batch_of_one)

    def _chunk_control(self, j: int) -> np.ndarray:
        return type(self)._chunk_control_batch([self], np.zeros(1, dtype=np.intp), j,
                                               self._batch_of_one)[0]

    @classmethod
    def _step_worlds(cls, envs, actions: np.ndarray, stepper: WorldStepper):
        """One env step of the worlds ``envs`` (instances of this class) under their
        checked ``actions`` (n, ...): (obs (n, obs_dim), rewards (n,), terminated (n,),
        infos: :class:`~origami_mj.envs._info_columns.InfoColumns`). Truncation is not
        the worlds' business: the caller counts steps (``TimeLimit``, the vector env)."""
        models, datas, memo = stepper.worlds_of(envs)
        step = StepBatch(envs, actions, np.ones(len(envs), dtype=bool), models, datas, memo)
        cls._prepare_batch(envs, step)
        e0 = envs[0]
        ok = step.ok
        fields = e0.step_fields()
        body = e0.step_body_state()
        copied = bool(fields) or body is not None
        for j in range(e0.n_chunks):
            run = np.flatnonzero(ok)
            if run.size:
                ctrl = cls._chunk_control_batch(envs, run, j, step)
                if run.size == len(envs):
                    ms, ds = models, datas
                else:
                    ms, ds = [models[i] for i in run], [datas[i] for i in run]
                res = stepper.step(ms, ds, ctrl, e0.control_spec, fields,
                                   cls._sample_switches_batch(envs, run, step), body)
                if copied:
                    res, out = res
                    if j == 0 and body is not None:  # every world runs the first chunk
                        step.body_before = out["body"][:, 0]
                    if run.size == len(envs):  # chunk 0 always, and later ones mostly
                        step.out = out
                    else:  # the other worlds' rows stay as their last chunk left them
                        for k, a in out.items():
                            step.out[k][run] = a
                ok[run] = res
            cls._after_chunk_batch(envs, j, step)
        result = cls._finish_batch(envs, step)
        for e in step.memo("human", lambda: [e for e in envs if e.render_mode == "human"]):
            e.render()  # 'human' mode: the viewer shows every step
        return result

    @classmethod
    def _prepare_batch(cls, envs, step: StepBatch) -> None:
        """Take the worlds' checked ``step.actions`` (n, ...) for this step."""
        raise NotImplementedError

    @classmethod
    def _chunk_control_batch(cls, envs, run: np.ndarray, j: int,
                             step: StepBatch) -> np.ndarray:
        """(len(run), nstep, ncontrol): chunk j's controls of the worlds ``envs[run]``."""
        raise NotImplementedError

    @classmethod
    def _sample_switches_batch(cls, envs, run: np.ndarray, step: StepBatch):
        """What the C stepping does between the sample periods of a chunk of the worlds
        ``envs[run]`` (:class:`~origami_mj.simulation.world_states.SampleSwitches`, their
        anchors); default None: nothing."""
        return None

    @classmethod
    def _after_chunk_batch(cls, envs, j: int, step: StepBatch) -> None:
        """After chunk j (``step.ok``: which worlds are still healthy); default: nothing."""

    @classmethod
    def _finish_batch(cls, envs, step: StepBatch):
        """The step's (obs, rewards, terminated, infos as
        :class:`~origami_mj.envs._info_columns.InfoColumns`)."""
        raise NotImplementedError
