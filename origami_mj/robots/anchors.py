"""Anchors of the ground robots: vertices that grip the ground while their crease is folded.

An :class:`AnchorSet` names, per anchor vertex, the creases whose fold makes it grip; the
robot (:class:`~origami_mj.robots.reservoir_robot.ReservoirRobot`) welds a gripping vertex
to the ground by an equality constraint. :func:`update_anchors` switches them after each
sample period, for one robot or all the worlds of a vector env in one numpy call.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from origami_mj.simulation.simulator import node_positions_of
from origami_mj.simulation.world_states import gather, scatter

__all__ = ["AnchorSet", "update_anchors"]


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


def update_anchors(robots, phi, x=None) -> np.ndarray:
    """Switch the anchors of robots of one design (with anchors) after a sample period:
    ``phi`` (n, sensors) their crease sensors, ``x`` (n, nodes, 3) their node positions
    (None: from their data). A robot grips where its anchor's excess fold passes
    ``grip_at`` with the vertex on the ground and releases below ``release_at``. One numpy
    call per quantity for all robots (a vector env's worlds) past each robot's own
    switching signal, and one C copy of their ``eq_active``, so a batch of one gives what
    a batch of many does. Returns the (n, anchors) bool anchor states (each robot's
    ``_anchor_state`` is its row)."""
    r0 = robots[0]
    a = r0.anchors
    n = len(robots)
    excess = type(r0).anchor_switch_signals(robots, r0.anchor_excess_folds(np.asarray(phi)))
    if a.on_rate:
        prev = [getattr(r, "_prev_excess", None) for r in robots]
        for r, e in zip(robots, excess):
            r._prev_excess = e  # a row of this call's array, which nothing writes later
        if all(p is not None for p in prev):
            rate = (excess - np.concatenate(prev).reshape(excess.shape)) / r0.sample_period
        else:
            rate = np.zeros_like(excess)
            for i, p in enumerate(prev):
                if p is not None:
                    rate[i] = (excess[i] - p) / r0.sample_period
        excess = rate
    x = (node_positions_of([r.sim for r in robots]) if x is None else x)[:, a.nodes]
    gap = x[:, :, 2] - r0.scene.ground_height - r0.scene.node_radius
    was = np.concatenate([r._anchor_state for r in robots]).reshape(n, len(a.nodes))
    now = np.where(was, excess > a.release_at, (excess > a.grip_at) & (gap <= a.max_gap))
    new = now & ~was
    datas = [r.data for r in robots]
    for i in np.flatnonzero(new.any(axis=1)).tolist():
        r = robots[i]
        # the world end goes where the vertex is: it grips without a jerk
        r.model.site_pos[r._gsite[new[i]]] = x[i][new[i]]
    eq = gather(datas, "eq_active")
    eq[:, r0._eq] = now
    scatter(datas, "eq_active", eq)
    for r, s in zip(robots, now):
        r._anchor_state = s
    return now
