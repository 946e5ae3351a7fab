"""N worlds' states copied in one C call each way (``native/world_states.c``).

The native stepping of the envs (:mod:`origami_mj.envs._native`) reads every world's
state into one (N, nstate) array before a ``mujoco.rollout`` chunk and, after it, checks
each world's health and writes the final states (with the last sensor readings and
controls) back. One Python call of
``mj_getState`` / ``mj_setState`` per world cost about 7 us per world per chunk; these
loop in C over the worlds' ``mjModel*`` / ``mjData*`` addresses instead. 
:func:`gather` reads one field (``qpos``, ``sensordata``, ...) of N worlds into one
array the same way, for the envs' batched hooks: ``np.stack([d.qpos for d in datas])``
costs about 1 us per world in Python, a C copy a few ns. The functions live in the
lattice plugin's shared library, loaded once by :func:`load_plugin`.
"""

from __future__ import annotations

import ctypes

import numpy as np

from origami_mj.mjcf.plugin import load_plugin

_lib = None
_P = ctypes.c_void_p
_I = ctypes.c_int


def _library():
    global _lib
    if _lib is None:
        lib = ctypes.CDLL(load_plugin())  # the handle MuJoCo loaded: no second copy
        _L, _D = ctypes.c_int64, ctypes.c_double
        lib.origami_get_states.argtypes = [_I, _P, _P, _P, _I, _I]
        lib.origami_end_chunk.argtypes = [_I, _P, _P, _P, _L, _D, _D, _P, _I, _L, _I, _P, _I,
                                          _L, _P, _I, _L, _P]
        lib.origami_get_states.restype = lib.origami_end_chunk.restype = _I
        lib.origami_gather.argtypes = [_I, _P, _L, _P]
        lib.origami_gather.restype = None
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
        self.fields: dict[str, tuple[np.ndarray, int, np.dtype, tuple, int]] = {}

    def field(self, name: str):
        """(addresses, their array's address, dtype, shape, bytes) of field ``name``."""
        p = self.fields.get(name)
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
            p = self.fields[name] = (ptrs, ptrs.ctypes.data, dtype, shape, nbytes)
        return p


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


def gather(datas, field: str) -> np.ndarray:
    """``np.stack([getattr(d, field) for d in datas])`` (a new array) in one C copy.
    ``field="warning"``: (N, mjNWARNING, 2) int32, each warning's (lastinfo, number).

    The field's addresses are looked up once per list of MjData (the last 4 lists are
    remembered, compared by identity of their elements)."""
    ptrs, at, dtype, shape, nbytes = _worlds(datas).field(field)
    out = np.empty((len(ptrs), *shape), dtype=dtype)
    if len(ptrs):
        _library().origami_gather(len(ptrs), at, nbytes, out.ctypes.data)
    return out


def _ptr(a) -> int | None:
    return None if a is None else a.ctypes.data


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


def _rows(name: str, a: np.ndarray, n: int) -> int:
    """The row stride (in numbers) of a float64 (n, k) array whose rows are contiguous
    (numpy gives a length-1 axis any stride, so those are not checked)."""
    if a.ndim != 2 or a.shape[0] != n or a.dtype != np.float64:
        raise ValueError(f"end_chunk: {name} {a.shape} {a.dtype} must be float64 ({n}, k)")
    if a.shape[1] > 1 and a.strides[1] != 8:
        raise ValueError(f"end_chunk: {name}'s rows must be contiguous (strides {a.strides})")
    if n == 1 or a.shape[1] == 0:
        return 0  # one row, or nothing to read: the stride is never used
    if a.strides[0] % 8:
        raise ValueError(f"end_chunk: {name}'s row stride {a.strides[0]} is not a whole "
                         "number of float64")
    return a.strides[0] // 8


def end_chunk(models: np.ndarray, datas: np.ndarray, t0: np.ndarray, advance: float,
              tol: float, states: np.ndarray, spec: int, sensordata: np.ndarray,
              ctrl: np.ndarray | None = None) -> np.ndarray:
    """The end of a rollout chunk of N worlds, in one C pass: which worlds stayed healthy,
    and those worlds' final state, sensor readings and controls written into their data.

    ``t0`` (N,): the worlds' start times; ``advance``: the chunk's duration, s; a world is
    healthy when its final ``states[w]`` (time first) and ``sensordata[w]`` are finite and
    its clock reached ``t0[w] + advance`` to within ``tol`` (MuJoCo's auto-reset after a
    numerical warning sends it back to 0). ``ctrl`` (optional): the controls to leave in
    each data. Every array is float64 (N, k) whose rows are contiguous (strided views,
    e.g. the last step of rollout's outputs, are read in place; ``t0`` may be a column).
    Returns the bool (N,) healthy mask; unhealthy worlds' data are left as they were."""
    n = len(models)
    if len(datas) != n:
        raise ValueError(f"end_chunk: {n} models and {len(datas)} datas must agree")
    s_stride = _rows("states", states, n)
    sens_stride = _rows("sensordata", sensordata, n)
    t0 = np.asarray(t0)
    if t0.shape != (n,) or t0.dtype != np.float64 or t0.strides[0] % 8:
        raise ValueError(f"end_chunk: t0 {t0.shape} must be float64 ({n},)")
    nctrl = ctrl_stride = 0
    if ctrl is not None:
        ctrl_stride, nctrl = _rows("ctrl", ctrl, n), ctrl.shape[1]
    ok = np.empty(n, dtype=np.uint8)
    rc = _library().origami_end_chunk(
        n, _ptr(models), _ptr(datas), _ptr(t0), t0.strides[0] // 8, float(advance),
        float(tol), _ptr(states), states.shape[1], s_stride, int(spec), _ptr(sensordata),
        sensordata.shape[1], sens_stride, _ptr(ctrl), nctrl, ctrl_stride, _ptr(ok))
    if rc < 0:
        raise ValueError(f"world {-1 - rc}'s sizes do not match the arrays")
    return ok.view(bool)
