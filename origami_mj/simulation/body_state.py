"""The ground robots' body state in C: centre of mass, its velocity and the posture (the z
of the unit mean facet normal, as :func:`origami_mj.robots.posture.mean_normal_z` gives it).

The locomotion envs read these at every step (reward, observation, fall rule). The C
stepping computes them before and after each world's chunk, on the thread that steps it
(:func:`~origami_mj.simulation.world_states.step_worlds` with ``body=``);
:meth:`BodyState.of` computes them for rows of qpos / qvel (``native/body_state.c``). In
numpy they were a dozen small array operations per step, each a few microseconds and
slower still with the caches cold after the physics.
"""

from __future__ import annotations

import ctypes

import numpy as np

from origami_mj.mjcf.plugin import load_plugin

__all__ = ["BodyState"]

#: numbers per world: centre of mass (3), its velocity (3), normal sum (3), normal z (1)
SIZE = 10
_fn = None


class _Shape(ctypes.Structure):
    # body_state.h's BodyShape
    _fields_ = [("nnode", ctypes.c_int), ("qadr", ctypes.c_void_p),
                ("vadr", ctypes.c_void_p), ("x0", ctypes.c_void_p),
                ("mass", ctypes.c_void_p), ("total", ctypes.c_double),
                ("nface", ctypes.c_int), ("faces", ctypes.c_void_p)]


def _function():
    global _fn
    if _fn is None:
        lib = ctypes.CDLL(load_plugin())  # the handle MuJoCo loaded: no second copy
        P, I, L = ctypes.c_void_p, ctypes.c_int, ctypes.c_int64
        f = lib.origami_body_state
        f.argtypes = [P, I, P, L, P, L, P]
        f.restype = None
        _fn = f
    return _fn


class BodyState:
    """The body state of worlds of one built robot (``built``: its
    :class:`~origami_mj.mjcf.builder.BuiltModel`; vertex masses, kg, from its parameters,
    facets from its pattern), as (n, 10) float64 rows: centre of mass (m, columns
    :attr:`COM`), its velocity (m/s, :attr:`VELOCITY`), the sum of the facet normals (m^2,
    twice the area vector, :attr:`NORMAL`) and the z of its unit vector (:attr:`UP`; 0 for
    a zero sum)."""

    COM, VELOCITY, NORMAL, UP = slice(0, 3), slice(3, 6), slice(6, 9), 9

    def __init__(self, built):
        m = built.model
        qadr = np.asarray(built.node_qpos_address(), dtype=np.int64)
        vadr = np.full_like(qadr, -1)
        free = qadr >= 0
        # a node coordinate's joint is a slide: its qvel address is the joint's dof
        dof = {int(m.jnt_qposadr[j]): int(m.jnt_dofadr[j]) for j in range(m.njnt)}
        vadr[free] = [dof[int(a)] for a in qadr[free]]
        self.nq, self.nv = int(m.nq), int(m.nv)
        # kept: the shape points into them
        self._arrays = (np.ascontiguousarray(qadr, dtype=np.int32),
                        np.ascontiguousarray(vadr, dtype=np.int32),
                        np.ascontiguousarray(built.pattern.nodes, dtype=np.float64),
                        np.ascontiguousarray(built.params.masses, dtype=np.float64),
                        np.ascontiguousarray(built.pattern.faces, dtype=np.int32))
        q, v, x0, mass, faces = self._arrays
        self.total_mass = float(mass.sum())
        self._shape = _Shape(len(x0), q.ctypes.data, v.ctypes.data, x0.ctypes.data,
                             mass.ctypes.data, self.total_mass, len(faces), faces.ctypes.data)
        #: the address of the C ``BodyShape`` (valid while this object lives)
        self.address = ctypes.addressof(self._shape)

    def of(self, qpos: np.ndarray, qvel: np.ndarray | None = None) -> np.ndarray:
        """(n, 10) rows of the (n, nq) ``qpos`` rows and (n, nv) ``qvel`` rows (None: the
        velocity columns are 0)."""
        q = _rows(qpos, self.nq, "qpos")
        v = None if qvel is None else _rows(qvel, self.nv, "qvel")
        if v is not None and len(v) != len(q):
            raise ValueError(f"BodyState.of: {len(q)} qpos rows but {len(v)} qvel rows")
        out = np.empty((len(q), SIZE))
        _function()(self.address, len(q), q.ctypes.data, q.strides[0] // 8,
                    None if v is None else v.ctypes.data, 0 if v is None else v.strides[0] // 8,
                    out.ctypes.data)
        return out


def _rows(a, width: int, name: str) -> np.ndarray:
    """``a`` as (n, width) float64 rows with contiguous elements (copied if not)."""
    a = np.asarray(a)
    if (a.ndim != 2 or a.shape[1] != width or a.dtype != np.float64 or a.strides[1] != 8
            or a.strides[0] % 8):
        a = np.ascontiguousarray(a, dtype=np.float64)
        if a.ndim != 2 or a.shape[1] != width:
            raise ValueError(f"BodyState.of: {name} of shape {a.shape} must be (n, {width})")
    return a
