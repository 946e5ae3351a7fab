"""Anchors of the ground robots: vertices that grip the ground while their crease is folded.

An :class:`AnchorSet` names, per anchor vertex, the creases whose fold makes it grip; the
robot (:class:`~origami_mj.robots.reservoir_robot.ReservoirRobot`) welds a gripping vertex
to the ground by an equality constraint. The switching rule is C
(``mjcf/native/anchor_rule.c``), one implementation for both loops: the robots' Python
sample loop calls it through :func:`update_anchors` after each sample period (for one
robot or a batch), and the envs' C stepping calls it between the sample periods of an env
step (:class:`~origami_mj.simulation.world_states.SampleSwitches`). A robot's anchor state
is its ``data.eq_active``; what the rule remembers between samples (the previous excess
fold and switching signal, the lead filter's parameters) is its :class:`AnchorMemory`.
"""

from __future__ import annotations

import ctypes
import math
from dataclasses import dataclass

import numpy as np

from origami_mj.mjcf.plugin import load_plugin

__all__ = ["AnchorMemory", "AnchorRule", "AnchorSet", "switch_signals", "update_anchors"]


@dataclass
class AnchorSet:
    """Vertices that grip the ground while their crease is folded.

    ``nodes[i]`` grips when the mean excess fold of ``creases[i]`` (|phi - pi| minus
    its rest value, rad; positive = more folded) exceeds ``grip_at`` and the vertex is
    within ``max_gap`` m of touching the ground; it releases below ``release_at``.
    With ``signs`` (one +1/-1 list per node, like ``creases``) the excess is instead the
    signed mean of s (phi - phi0): for groups that mix mountain and valley creases.
    """

    nodes: np.ndarray
    creases: list
    grip_at: float = 0.01
    release_at: float = 0.0
    max_gap: float = 5e-4
    signs: list | None = None
    on_rate: bool = False
    """True: grip on the fold *rate* (rad/s: while the crease is folding, the other reading
    of the text's "attached when the associated origami crease folds") instead of the
    fold state; ``grip_at`` / ``release_at`` are then rates."""

    def validate(self, pattern) -> None:
        """Raise ``ValueError`` unless the anchors fit ``pattern``: one crease list per node, each
        within the pattern, ``release_at <= grip_at`` and ``max_gap >= 0`` m."""
        if len(self.nodes) != len(self.creases):
            raise ValueError(f"anchors: {len(self.nodes)} nodes but {len(self.creases)} "
                             "crease lists: one list per node")
        if not self.release_at <= self.grip_at:
            raise ValueError(f"release_at={self.release_at!r} is invalid: must be <= "
                             f"grip_at={self.grip_at!r} (hysteresis)")
        if not (np.isfinite(self.max_gap) and self.max_gap >= 0):
            raise ValueError(f"max_gap={self.max_gap!r} is invalid: must be >= 0 m")
        for c in self.creases:
            c = np.asarray(c, dtype=int)
            if c.size == 0 or c.min() < 0 or c.max() >= pattern.n_hinges:
                raise ValueError("anchors: every node needs creases within the pattern")


_lib = None
_P = ctypes.c_void_p
_I32P = ctypes.POINTER(ctypes.c_int32)
_F64P = ctypes.POINTER(ctypes.c_double)


def _library():
    global _lib
    if _lib is None:
        lib = ctypes.CDLL(load_plugin())  # the handle MuJoCo loaded: no second copy
        _I, _L = ctypes.c_int, ctypes.c_int64
        lib.origami_anchor_excess.argtypes = [_P, _I, _P, _L, _P]
        lib.origami_anchor_excess.restype = None
        lib.origami_anchor_signals.argtypes = [_P, _I, _P, _P]
        lib.origami_anchor_signals.restype = None
        lib.origami_switch_anchors.argtypes = [_I, _P, _P, _P, _P, _P, _L, _P, _L, _P]
        lib.origami_switch_anchors.restype = None
        _lib = lib
    return _lib


class _Rule(ctypes.Structure):
    # anchor_rule.h's AnchorRule, field for field
    _fields_ = [("nanchor", ctypes.c_int32), ("is_signed", ctypes.c_int32),
                ("on_rate", ctypes.c_int32), ("nsensor", ctypes.c_int32),
                ("first", _I32P), ("col", _I32P), ("weight", _F64P), ("rest", _F64P),
                ("eq", _I32P), ("site", _I32P), ("qadr", _I32P), ("x0", _F64P),
                ("grip_at", ctypes.c_double), ("release_at", ctypes.c_double),
                ("max_gap", ctypes.c_double), ("ground_height", ctypes.c_double),
                ("node_radius", ctypes.c_double), ("sample_period", ctypes.c_double)]


class AnchorRule:
    """One robot's anchor switching rule, as the C code reads it.

    The excess fold of anchor i is ``sum_k weight_k v_k - rest_i`` over its entries k
    (``cols``, ``weights``, ``first``: anchor i's entries start at ``first[i]``), v the
    sensor angle (signed anchors) or |phi - pi|; ``eq`` / ``site``: the MuJoCo ids of each
    anchor's weld and ground site; ``qadr`` / ``x0`` (anchors, 3): its vertex's qpos
    addresses (-1 fixed) and reference position (m). The arrays are kept here, so the
    addresses the C code holds stay valid for the rule's lifetime."""

    def __init__(self, anchors: AnchorSet, nsensor: int, cols, weights, first, rest,
                 signed: bool, eq, site, qadr, x0, ground_height: float,
                 node_radius: float, sample_period: float):
        # what pickling rebuilds the rule from (the C struct holds addresses)
        self._args = (anchors, nsensor, cols, weights, first, rest, signed, eq, site, qadr,
                      x0, ground_height, node_radius, sample_period)
        na = len(anchors.nodes)
        i32 = lambda a: np.ascontiguousarray(a, dtype=np.int32)  # noqa: E731
        f64 = lambda a: np.ascontiguousarray(a, dtype=np.float64)  # noqa: E731
        self._arrays = arrays = {
            "first": i32(np.r_[first, len(cols)]), "col": i32(cols), "weight": f64(weights),
            "rest": f64(rest), "eq": i32(eq), "site": i32(site),
            "qadr": i32(np.reshape(qadr, (na, 3))), "x0": f64(np.reshape(x0, (na, 3)))}
        if not (len(arrays["first"]) == na + 1 and len(arrays["rest"]) == na
                and len(arrays["weight"]) == len(arrays["col"])
                and np.all(np.diff(arrays["first"]) >= 1)
                and np.all((arrays["col"] >= 0) & (arrays["col"] < nsensor))):
            raise ValueError("AnchorRule: one rest value and >= 1 entry per anchor, each "
                             f"entry a sensor column in [0, {nsensor})")
        ptrs = {k: a.ctypes.data_as(_F64P if a.dtype == np.float64 else _I32P)
                for k, a in arrays.items()}
        self.nanchor = na
        self.struct = _Rule(na, int(bool(signed)), int(bool(anchors.on_rate)), int(nsensor),
                            **ptrs, grip_at=float(anchors.grip_at),
                            release_at=float(anchors.release_at),
                            max_gap=float(anchors.max_gap), ground_height=float(ground_height),
                            node_radius=float(node_radius), sample_period=float(sample_period))
        self.address = ctypes.addressof(self.struct)

    def __reduce__(self):
        return AnchorRule, self._args

    def excess_folds(self, phi) -> np.ndarray:
        """(n, anchors) excess folds, rad, of n rows of sensor angles ``phi``."""
        phi = np.ascontiguousarray(np.atleast_2d(phi), dtype=np.float64)
        if phi.shape[1] != self.struct.nsensor:
            raise ValueError(f"phi has {phi.shape[1]} sensors: must be {self.struct.nsensor}")
        out = np.empty((len(phi), self.nanchor))
        _library().origami_anchor_excess(self.address, len(phi), phi.ctypes.data,
                                         phi.shape[1], out.ctypes.data)
        return out


class AnchorMemory:
    """What a robot's anchor rule remembers between sample periods (the previous sample's
    excess folds and switching signals, whether there was one since the reset) and the
    lead filter's parameters: a float64 block at a fixed address that the C rule reads
    and writes (layout in anchor_rule.h)."""

    _HEADER = 5  # has_prev, lead_on, cos a, sin a, omega

    def __init__(self, nanchor: int):
        self.nanchor = int(nanchor)
        self.block = np.zeros(self._HEADER + 3 * self.nanchor)
        self.address = self.block.ctypes.data

    def __reduce__(self):
        return _memory_of, (self.block.copy(),)

    def forget(self) -> None:
        """No previous sample (after a reset): the first rates are zero."""
        self.block[0] = 0.0

    def set_lead(self, lead) -> None:
        """The lead filter: None (off) or (mask (anchors,) bool, a rad, omega rad/s): the
        anchors in mask switch on cos(a) e + sin(a) (de/dt) / omega instead of e."""
        b, na = self.block, self.nanchor
        if lead is None:
            b[1:self._HEADER + na] = 0.0
            return
        mask, a, omega = lead
        if not (math.isfinite(a) and math.isfinite(omega) and omega > 0):
            raise ValueError(f"anchor lead a={a!r} rad, omega={omega!r} rad/s: must be "
                             "finite, omega > 0")
        b[1:self._HEADER] = 1.0, math.cos(a), math.sin(a), omega
        b[self._HEADER:self._HEADER + na] = np.broadcast_to(np.asarray(mask, dtype=bool), na)


def _memory_of(block: np.ndarray) -> AnchorMemory:
    """An :class:`AnchorMemory` holding ``block`` (unpickling: a new address)."""
    m = AnchorMemory((len(block) - AnchorMemory._HEADER) // 3)
    m.block[:] = block
    return m


def update_anchors(robots, phi=None, x=None) -> np.ndarray:
    """Switch the anchors of robots (with anchors; a list) after a sample period, in C:
    ``phi`` (n, sensors) their crease sensors (None: their ``sensordata``), ``x``
    (n, nodes, 3) their node positions (None: from their ``qpos``). A robot grips where
    its anchor's switching signal passes ``grip_at`` with the vertex on the ground and
    releases below ``release_at``; each robot gets what it gets alone. Returns the
    (n, anchors) bool anchor states (each robot's ``data.eq_active`` of its anchors)."""
    n = len(robots)
    na = robots[0].anchor_rule.nanchor
    now = np.zeros((n, na), dtype=np.uint8)
    rules = np.array([r.anchor_rule.address for r in robots], dtype=np.uintp)
    models = np.array([r.model._address for r in robots], dtype=np.uintp)
    datas = np.array([r.data._address for r in robots], dtype=np.uintp)
    mems = np.array([r.anchor_memory.address for r in robots], dtype=np.uintp)
    if phi is not None:
        phi = np.ascontiguousarray(phi, dtype=np.float64).reshape(n, -1)
        if phi.shape[1] != robots[0].anchor_rule.struct.nsensor:
            raise ValueError(f"phi has {phi.shape[1]} sensors: must be "
                             f"{robots[0].anchor_rule.struct.nsensor}")
    if x is not None:
        x = np.ascontiguousarray(np.asarray(x, dtype=np.float64)[:, robots[0].anchors.nodes])
    _library().origami_switch_anchors(
        n, rules.ctypes.data, models.ctypes.data, datas.ctypes.data, mems.ctypes.data,
        None if phi is None else phi.ctypes.data, 0 if phi is None else phi.shape[1],
        None if x is None else x.ctypes.data, 3 * na, now.ctypes.data)
    return now.view(bool)


def switch_signals(robots, excess: np.ndarray) -> np.ndarray:
    """(n, anchors) the robots' switching signals for their excess folds ``excess``,
    each robot's memory updated as a sample would (what the C rule compares with
    ``grip_at`` / ``release_at``)."""
    e = np.array(excess, dtype=np.float64, order="C").reshape(len(robots), -1)
    mems = np.array([r.anchor_memory.address for r in robots], dtype=np.uintp)
    _library().origami_anchor_signals(robots[0].anchor_rule.address, len(robots),
                                      mems.ctypes.data, e.ctypes.data)
    return e
