"""N worlds in one C call: stepped in place on threads, and their fields copied out.

:func:`step_worlds` steps each world's own ``MjData`` by one chunk of the envs' native
stepping (:mod:`origami_mj.envs._native`) on a :class:`WorldPool` (MuJoCo's batch
thread pool, ``mjbatch.h``, used for its threads) and checks every world's health, in
``native/step_worlds.c``: no state is copied in or out (``mujoco.rollout`` copied every
world's state into its input array and every step's state out, and the env wrote the
final state back: about 5 us per world per chunk, a third of the reservoir env's Python
time at N = 64, gone). After each world's chunk it can copy fields the env reads next out
of it (an :class:`OutputTable`), on the thread that stepped it, while that core still
caches them. :func:`gather` reads one field (``qpos``, ``sensordata``, ...) of
N worlds into one array, for the envs' batched hooks, and :func:`scatter` writes one
(the anchors' ``eq_active``): ``np.stack([d.qpos for d in datas])`` costs about 1 us
per world in Python, a C copy a few ns; :func:`get_states`
reads their states the same way (for the benchmarks' recording of chunks). The worlds
are given by their ``mjModel*`` / ``mjData*`` addresses (:func:`addresses`, looked up
once per list). The functions live in the lattice plugin's shared library, loaded once
by :func:`load_plugin`.
"""

from __future__ import annotations

import ctypes
import weakref

import numpy as np

from origami_mj.mjcf.plugin import load_plugin
from origami_mj.simulation import body_state

_lib = None
_P = ctypes.c_void_p
_I = ctypes.c_int


def _library():
    global _lib
    if _lib is None:
        lib = ctypes.CDLL(load_plugin())  # the handle MuJoCo loaded: no second copy
        _L = ctypes.c_int64
        lib.origami_get_states.argtypes = [_I, _P, _P, _P, _I, _I]
        lib.origami_get_states.restype = _I
        lib.origami_gather.argtypes = [_I, _P, _L, _P]
        lib.origami_gather.restype = None
        lib.origami_scatter.argtypes = [_I, _P, _L, _P]
        lib.origami_scatter.restype = None
        lib.origami_pool_make.argtypes = [_P, _I, _I, ctypes.c_char_p, _I]
        lib.origami_pool_make.restype = _P
        lib.origami_pool_delete.argtypes = [_P]
        lib.origami_pool_delete.restype = None
        lib.origami_step_worlds.argtypes = [_P, _I, _P, _P, _P, _L, _L, _I, _I, _I, _P, _I,
                                            _P, _P, _P, _P, _P, _I, _I, _P, _P]
        lib.origami_step_worlds.restype = _I
        _lib = lib
    return _lib


class _Worlds:
    """One list of bindings objects (the N worlds' ``MjModel`` or ``MjData``) with their
    addresses and, for ``MjData``, the addresses of their fields, looked up once. The
    list's references keep each object, and so each address, alive."""

    def __init__(self, objs):
        self.objs = list(objs)
        self.address = np.fromiter((o._address for o in self.objs), dtype=np.uintp,
                                   count=len(self.objs))
        self.address_at = self.address.ctypes.data  # looked up once (~1.5 us each)
        self.fields: dict[tuple, tuple[np.ndarray, int, np.dtype, tuple, int]] = {}
        self.tables: dict[tuple, OutputTable] = {}

    def field(self, name: str, start: int = 0, stop: int | None = None):
        """(addresses, their array's address, dtype, shape, bytes) of field ``name``,
        or of its rows ``start:stop`` (the first axis)."""
        key = (name, start, stop)
        p = self.fields.get(key)
        if p is None and (start, stop) != (0, None):
            ptrs, _, dtype, shape, nbytes = self.field(name)
            rows = range(shape[0])[start:stop] if shape else range(0)
            if not shape or rows.step != 1 or len(rows) == 0:
                raise ValueError(f"gather: rows {start}:{stop} of field {name!r} (shape "
                                 f"{shape}) must be a non-empty range")
            row_bytes = nbytes // shape[0]
            ptrs = ptrs + np.uintp(rows.start * row_bytes)
            p = self.fields[key] = (ptrs, ptrs.ctypes.data, dtype, (len(rows), *shape[1:]),
                                    len(rows) * row_bytes)
        if p is None:
            if name == "warning":
                # mjData.warning: mjNWARNING structs {int lastinfo; int number}, contiguous
                n = len(self.objs[0].warning.number)
                arrays = [d.warning.lastinfo for d in self.objs]
                dtype, shape, nbytes = np.dtype(np.int32), (n, 2), 8 * n
            else:
                arrays = [getattr(d, name) for d in self.objs]
                a0 = arrays[0]
                if any(a.shape != a0.shape or not a.flags.c_contiguous for a in arrays):
                    raise ValueError(f"gather: field {name!r} differs in shape between worlds")
                dtype, shape, nbytes = a0.dtype, a0.shape, a0.nbytes
            ptrs = np.fromiter((a.ctypes.data for a in arrays), dtype=np.uintp,
                               count=len(arrays))
            p = self.fields[key] = (ptrs, ptrs.ctypes.data, dtype, shape, nbytes)
        return p

    def outputs(self, fields: tuple) -> "OutputTable":
        """The :class:`OutputTable` of ``fields`` ((name, start, stop) each) of these
        worlds, made once per tuple of fields."""
        t = self.tables.get(fields)
        if t is None:
            t = self.tables[fields] = OutputTable(fields, [self.field(*f) for f in fields])
        return t


class OutputTable:
    """Fields of N worlds that :func:`step_worlds` copies out of each world right after
    its chunk, on the thread that stepped it (its data still in that core's cache: read
    later from Python, each world's field costs a cache miss or more, ~15 us per field at
    64 worlds). ``new()`` gives fresh arrays for one call, keyed by (name, start, stop)."""

    def __init__(self, fields: tuple, specs: list):
        self.fields = fields
        self.n = len(specs[0][0]) if specs else 0
        self.src = (np.concatenate([p[0] for p in specs]) if specs
                    else np.zeros(0, dtype=np.uintp))
        self.nbytes = np.array([p[4] for p in specs], dtype=np.int64)
        self.layout = [(p[2], p[3]) for p in specs]
        self.src_at, self.nbytes_at = self.src.ctypes.data, self.nbytes.ctypes.data
        # one buffer per call, each field's (n, ...) block at an 8-byte aligned offset
        sizes = [self.n * int(b) for b in self.nbytes]
        starts = np.cumsum([0] + [-(-b // 8) * 8 for b in sizes])
        self._offsets = [int(o) for o in starts[:-1]]
        self._offset_array = np.array(starts[:-1], dtype=np.uintp)
        self._size = int(starts[-1])

    def new(self):
        """({field: (n, ...) array}, their addresses), fresh for one call."""
        buf = np.empty(self._size, dtype=np.uint8)
        arrays = {f: np.ndarray((self.n, *shape), dtype, buf, off)
                  for f, (dtype, shape), off in zip(self.fields, self.layout, self._offsets)}
        return arrays, self._offset_array + np.uintp(buf.ctypes.data)


def output_table(datas, fields) -> OutputTable:
    """The :class:`OutputTable` of ``fields`` (a tuple of (name, start, stop), as
    :func:`gather` takes them) of the worlds ``datas`` (remembered with the list)."""
    return _worlds(datas).outputs(tuple(fields))


# the last few lists of worlds seen: a vector env steps and reads the same list (or lists
# of the same objects) at every step. The entries keep their objects alive, so there are
# few (a closed env's worlds go when four other lists have been seen)
_RECENT: list[_Worlds] = []
_RECENT_MAX = 4


def _worlds(objs) -> _Worlds:
    for w in _RECENT:
        if w.objs == objs:  # identity first: a C loop over the elements
            return w
    w = _Worlds(objs)
    _RECENT.insert(0, w)
    del _RECENT[_RECENT_MAX:]
    return w


def addresses(objs) -> np.ndarray:
    """The ``mjModel*`` / ``mjData*`` addresses of ``objs`` (a list of bindings' objects),
    uintp; remembered for the last 4 lists (compared by identity of their elements)."""
    return _worlds(objs).address


def gather(datas, field: str, start: int = 0, stop: int | None = None) -> np.ndarray:
    """``np.stack([getattr(d, field)[start:stop] for d in datas])`` (a new array) in one
    C copy that reads only those rows (``sensordata``'s first k sensors, one record of
    ``plugin_state``). ``field="warning"``: (N, mjNWARNING, 2) int32, each warning's
    (lastinfo, number).

    The field's addresses are looked up once per list of MjData and rows (the last 4
    lists are remembered, compared by identity of their elements)."""
    ptrs, at, dtype, shape, nbytes = _worlds(datas).field(field, start, stop)
    out = np.empty((len(ptrs), *shape), dtype=dtype)
    if len(ptrs):
        _library().origami_gather(len(ptrs), at, nbytes, out.ctypes.data)
    return out


def scatter(datas, field: str, values, start: int = 0, stop: int | None = None) -> None:
    """``getattr(d, field)[start:stop] = values[i]`` for each ``d = datas[i]``, in one C
    copy: :func:`gather`'s inverse. ``values`` (N, ...) must have the rows' shape; it is
    converted to the field's dtype (``warning`` cannot be written)."""
    if field == "warning":
        raise ValueError("scatter: field 'warning' is MuJoCo's to write")
    ptrs, at, dtype, shape, nbytes = _worlds(datas).field(field, start, stop)
    v = np.ascontiguousarray(values, dtype=dtype)
    if v.shape != (len(ptrs), *shape):
        raise ValueError(f"scatter: values of shape {v.shape} for field {field!r} of "
                         f"{len(ptrs)} worlds: must be {(len(ptrs), *shape)}")
    if len(ptrs):
        _library().origami_scatter(len(ptrs), at, nbytes, v.ctypes.data)


def _ptr(a) -> int | None:
    return None if a is None else a.ctypes.data


def _addresses_at(a: np.ndarray) -> int:
    """The address of an :func:`addresses` array (looked up when it was made)."""
    for w in _RECENT:
        if w.address is a:
            return w.address_at
    return a.ctypes.data


def get_states(models: np.ndarray, datas: np.ndarray, out: np.ndarray, spec: int) -> None:
    """``out[i]`` = world i's state under ``spec``: ``models``/``datas`` from
    :func:`addresses`, ``out`` a C-contiguous float64 (N, nstate) array."""
    n, nstate = out.shape
    if len(models) != n or len(datas) != n or not out.flags.c_contiguous:
        raise ValueError(f"get_states: {len(models)} models, {len(datas)} datas and out "
                         f"{out.shape} (contiguous: {out.flags.c_contiguous}) must agree")
    rc = _library().origami_get_states(n, _ptr(models), _ptr(datas), _ptr(out), nstate,
                                       int(spec))
    if rc:
        raise ValueError(f"world {-1 - rc}'s state size under spec {spec} is not {nstate}")


class WorldPool:
    """``nthread`` threads (the caller's included) on which :func:`step_worlds` steps up
    to ``nworld`` worlds of ``model``'s sizes: MuJoCo's batch thread pool (``mjbatch.h``),
    used for its threads only."""

    def __init__(self, model, nworld: int, nthread: int):
        err = ctypes.create_string_buffer(1000)
        self._model = model  # the batch copies it; kept for the sizes it was made for
        self.nworld, self.nthread = int(nworld), int(nthread)
        lib = _library()
        self._pool = lib.origami_pool_make(model._address, self.nworld, self.nthread,
                                           err, len(err))
        if not self._pool:
            raise RuntimeError(f"MuJoCo's batch pool: {err.value.decode()}")
        # freed when collected, by close(), or at interpreter exit before the modules are
        # torn down (a __del__ then finds the module's globals gone); the delete function
        # is bound now, so the finalizer needs nothing else
        self._free = weakref.finalize(self, lib.origami_pool_delete, self._pool)

    def close(self):
        """Free the native pool of world states (idempotent)."""
        self._free()  # once: later calls do nothing
        self._pool = None


class SampleSwitches:
    """What :func:`step_worlds` does between the sample periods of a chunk: it switches
    each world's anchors (the C rule of :mod:`origami_mj.robots.anchors`) every
    ``sample_steps`` physics steps. ``rules`` and ``memories``: per world the addresses of
    its ``AnchorRule`` and of its anchor memory, ``memory_size`` float64 each (uintp
    arrays; the caller keeps what they point to alive); ``zero_warm_each_sample``: zero
    the solver's warm start at every period's start (as a chunk per period did), not only
    at the chunk's."""

    def __init__(self, rules: np.ndarray, memories: np.ndarray, memory_size: int,
                 sample_steps: int, zero_warm_each_sample: bool = False):
        self.rules = np.ascontiguousarray(rules, dtype=np.uintp)
        self.memories = np.ascontiguousarray(memories, dtype=np.uintp)
        if self.rules.shape != self.memories.shape or int(sample_steps) < 1:
            raise ValueError(f"SampleSwitches: {self.rules.shape} rules, "
                             f"{self.memories.shape} memories and sample_steps="
                             f"{sample_steps!r} (>= 1) must agree")
        self.memory_size = int(memory_size)
        self.sample_steps = int(sample_steps)
        self.zero_warm_each_sample = bool(zero_warm_each_sample)
        self.rules_at, self.memories_at = self.rules.ctypes.data, self.memories.ctypes.data
        self._held = None

    def copy(self) -> "SampleSwitches":
        """The same rules with copies of the memories as they are now (held by the copy),
        e.g. for a benchmark that replays a chunk: a replay then writes those."""
        buf = ctypes.c_double * self.memory_size
        held = [np.array(np.ctypeslib.as_array(buf.from_address(int(a))))
                for a in self.memories]
        c = SampleSwitches(self.rules, [h.ctypes.data for h in held], self.memory_size,
                           self.sample_steps, self.zero_warm_each_sample)
        c._held = held
        return c


def step_worlds(pool: WorldPool | None, models: np.ndarray, datas: np.ndarray,
                controls: np.ndarray, spec: int, outputs: OutputTable | None = None,
                switches: SampleSwitches | None = None, body=None):
    """Step world w (``models[w]``/``datas[w]`` from :func:`addresses`) in place by
    ``controls[w]`` ((nstep, ncontrol) rows written under ``spec`` before each step, from
    a zero warm start; float64 with contiguous rows are read in place, broadcast views
    included, others copied first), on ``pool``'s threads (None: the calling thread).
    Returns the bool (N,) healthy mask: the world's time, qpos, qvel, act, plugin state
    and sensors are finite, MuJoCo raised no bad-qpos/qvel/qacc warning in the chunk, and
    its clock advanced by the chunk (where MuJoCo's auto-reset is on it sends the world
    back to 0; that world stops stepping there). With ``outputs`` (an
    :func:`output_table` of these worlds): (ok, {field: (N, ...) array}), the fields as
    each world's chunk left them. With ``switches`` (:class:`SampleSwitches` of these
    worlds) each world's anchors switch after every sample period of the chunk, and its
    health is checked there too (a diverged world stops stepping at that period). With
    ``body`` (a :class:`~origami_mj.simulation.body_state.BodyState` of these worlds'
    robot) the returned fields have ``"body"``: (N, 2, 10) each world's body state before
    its chunk and after it (its last step, where a diverged world stopped)."""
    n = len(models)
    if len(datas) != n or controls.ndim != 3 or controls.shape[0] != n:
        raise ValueError(f"step_worlds: {n} models, {len(datas)} datas and controls "
                         f"{controls.shape} must agree (controls (N, nstep, ncontrol))")
    if controls.dtype != np.float64 or (controls.shape[2] > 1 and controls.strides[2] != 8) \
            or controls.strides[0] % 8 or controls.strides[1] % 8:
        controls = np.ascontiguousarray(controls, dtype=np.float64)
    if pool is not None and n > pool.nworld:
        raise ValueError(f"step_worlds: {n} worlds exceed the pool's {pool.nworld}")
    ok = np.empty(n, dtype=np.uint8)
    arrays, dst, nout, src, nbytes = None, None, 0, None, None
    if outputs is not None:
        if outputs.n != n:
            raise ValueError(f"step_worlds: outputs are for {outputs.n} worlds, not {n}")
        arrays, dst = outputs.new()
        nout, src, nbytes = len(outputs.fields), outputs.src_at, outputs.nbytes_at
        dst = dst.ctypes.data
    rules = mems = None
    if switches is not None:
        if len(switches.rules) != n:
            raise ValueError(f"step_worlds: switches are for {len(switches.rules)} worlds, "
                             f"not {n}")
        rules, mems = switches.rules_at, switches.memories_at
    body_out = body_at = None
    if body is not None:
        body_out = np.empty((n, 2, body_state.SIZE))
        body_at = body_out.ctypes.data
        arrays = {} if arrays is None else arrays
        arrays["body"] = body_out
    if n == 0:
        return ok.view(bool) if arrays is None else (ok.view(bool), arrays)
    rc = _library().origami_step_worlds(
        pool._pool if pool is not None else None, n, _addresses_at(models),
        _addresses_at(datas), controls.ctypes.data, controls.strides[0] // 8,
        controls.strides[1] // 8, controls.shape[2], controls.shape[1], int(spec),
        ok.ctypes.data, nout, src, nbytes, dst, rules, mems,
        0 if switches is None else switches.sample_steps,
        int(switches is not None and switches.zero_warm_each_sample),
        None if body is None else body.address, body_at)
    if rc < -n:
        raise RuntimeError(f"MuJoCo raised an error in {-1 - n - rc} of {n} worlds' chunk")
    if rc < 0:
        raise ValueError(f"world {-1 - rc}'s control size under spec {spec} is not "
                         f"{controls.shape[2]}")
    return ok.view(bool) if arrays is None else (ok.view(bool), arrays)
