"""The crease-pattern type shared by every generator: geometry and topology, no physics.

A :class:`CreasePattern` is the bar-and-hinge ("lattice framework") discretisation of
Section 5.2.1 of the dissertation: nodes (vertices), bars (crease lines and the
triangulating facet diagonals) and hinges. A hinge is four node indices
``(i, j, k, l)``: the bar ``j -> k`` is the hinge axis, ``i`` is the wing node of the
triangle on the left of ``j -> k`` and ``l`` the wing node on its right, both seen from
the sheet's top side. With that orientation the dihedral angle (Eqs. 5.5-5.6) is

    phi = pi + atan2((n1 x n2) . e_hat, n1 . n2),   n1 = e x (x_i - x_j),  n2 = (x_l - x_j) x e

so a flat hinge has phi = pi, a valley fold (top faces closing) phi in (0, pi) and a
mountain fold phi in (pi, 2 pi), the dissertation's convention. ``mv`` records the
intended mountain (+1) / valley (-1) assignment of fold creases (0 for facet hinges).

Units are SI: positions in metres.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from origami_mj.validation import require  # noqa: F401  (re-exported for the generators)

FOLD = 0
"""Hinge kind: a fold crease (a real crease line of the pattern)."""
FACET = 1
"""Hinge kind: a facet diagonal (a 'virtual' crease that models facet bending)."""


@dataclass
class CreasePattern:
    """Nodes, bars and hinges of an origami crease pattern (lengths in m).

    Attributes:
        nodes: (n, 3) node positions in the pattern's reference (folded) state, m.
        bars: (nb, 2) node index pairs; every crease line and facet diagonal.
        bar_kind: (nb,) FOLD for crease-line bars, FACET for facet diagonals.
        hinges: (nh, 4) node quadruples ``(i, j, k, l)``, see the module docstring.
        hinge_kind: (nh,) FOLD or FACET.
        hinge_bar: (nh,) index of the bar that is each hinge's axis.
        mv: (nh,) +1 mountain, -1 valley, 0 facet or undetermined.
        faces: (nf, 3) triangles, counter-clockwise seen from the top side.
        boundary_nodes: indices of nodes on the sheet's outer edge.
        groups: named subsets of hinge indices (crease groups), e.g. 'long_creases'.
        node_sets: named subsets of node indices, e.g. 'left_edge'.
        name: a short description used in model names.
        target_angles: (nh,) commanded dihedral angle phi of each hinge (rad, the
            convention of :meth:`fold_angles`: pi flat), NaN where a hinge has no
            command; None (the generators) means the reference state is the target.
            Imported FOLD files fill it from ``edges_foldAngle``.
    """

    nodes: np.ndarray
    bars: np.ndarray
    bar_kind: np.ndarray
    hinges: np.ndarray
    hinge_kind: np.ndarray
    hinge_bar: np.ndarray
    mv: np.ndarray
    faces: np.ndarray
    boundary_nodes: np.ndarray
    groups: dict[str, np.ndarray] = field(default_factory=dict)
    node_sets: dict[str, np.ndarray] = field(default_factory=dict)
    name: str = "pattern"
    target_angles: np.ndarray | None = None

    @classmethod
    def from_topology(cls, nodes, faces, topology: dict, *, groups: dict, node_sets: dict,
                      name: str, mv=None) -> "CreasePattern":
        """A pattern from its nodes (m), faces and :func:`build_topology`'s result, with
        its crease groups, node sets and name; ``mv`` defaults to no assignment."""
        hb = topology["hinge_bar"]
        return cls(nodes=nodes, bars=topology["bars"], bar_kind=topology["bar_kind"],
                   hinges=topology["hinges"], hinge_kind=topology["hinge_kind"],
                   hinge_bar=hb, mv=np.zeros(len(hb), dtype=int) if mv is None else mv,
                   faces=np.array(faces, dtype=int),
                   boundary_nodes=topology["boundary_nodes"], groups=groups,
                   node_sets=node_sets, name=name)

    @property
    def n_nodes(self) -> int:
        """Number of nodes (vertices)."""
        return len(self.nodes)

    @property
    def n_bars(self) -> int:
        """Number of bars (edges)."""
        return len(self.bars)

    @property
    def n_hinges(self) -> int:
        """Number of hinges (fold creases and facet diagonals)."""
        return len(self.hinges)

    @property
    def fold_creases(self) -> np.ndarray:
        """Indices of hinges that are fold creases."""
        return np.flatnonzero(self.hinge_kind == FOLD)

    @property
    def facet_hinges(self) -> np.ndarray:
        """Indices of hinges that are facet diagonals."""
        return np.flatnonzero(self.hinge_kind == FACET)

    def bar_lengths(self, nodes: np.ndarray | None = None) -> np.ndarray:
        """Bar lengths (m) at ``nodes`` (default: the reference state)."""
        x = self.nodes if nodes is None else np.asarray(nodes, dtype=float)
        return np.linalg.norm(x[self.bars[:, 1]] - x[self.bars[:, 0]], axis=1)

    def fold_angles(self, nodes: np.ndarray | None = None) -> np.ndarray:
        """Dihedral angle of every hinge (rad, in (0, 2 pi)), Eqs. 5.5-5.6."""
        from origami_mj.mechanics.lattice import dihedral_angles

        x = self.nodes if nodes is None else np.asarray(nodes, dtype=float)
        return dihedral_angles(x, self.hinges)

    def summary(self) -> dict:
        """Counts a researcher checks first: nodes, bars, fold creases, facet hinges."""
        return {
            "nodes": int(self.n_nodes),
            "bars": int(self.n_bars),
            "fold_creases": int(len(self.fold_creases)),
            "facet_hinges": int(len(self.facet_hinges)),
        }

    def validate(self) -> None:
        """Raise ValueError if indices are out of range or a hinge is degenerate."""
        n = self.n_nodes
        if self.nodes.ndim != 2 or self.nodes.shape[1] != 3:
            raise ValueError(f"nodes must have shape (n, 3), got {self.nodes.shape}")
        if not np.all(np.isfinite(self.nodes)):
            bad = int(np.argwhere(~np.isfinite(self.nodes))[0, 0])
            raise ValueError(f"nodes is invalid: node {bad} is {self.nodes[bad].tolist()}; "
                             "every coordinate must be finite (m)")
        for label, arr in (("bars", self.bars), ("hinges", self.hinges), ("faces", self.faces)):
            if arr.size and (arr.min() < 0 or arr.max() >= n):
                raise ValueError(f"{label} index out of range [0, {n - 1}]")
        if len(self.hinges) and np.any(
            [len(set(h)) != 4 for h in self.hinges.tolist()]
        ):
            raise ValueError("every hinge needs four distinct nodes")
        lengths = self.bar_lengths()
        if np.any(lengths <= 0):
            raise ValueError("bars of zero length in the pattern")
        if not np.all(np.isfinite(lengths)):
            raise ValueError(f"bars of non-finite length in the pattern (longest "
                             f"{np.max(lengths)!r} m): its lengths overflow float64")
        if self.target_angles is not None and np.shape(self.target_angles) != (self.n_hinges,):
            raise ValueError(f"target_angles has shape {np.shape(self.target_angles)}: must be "
                             f"({self.n_hinges},), one per hinge")
        for name, idx in self.groups.items():
            if len(idx) and (np.min(idx) < 0 or np.max(idx) >= self.n_hinges):
                raise ValueError(f"crease group {name!r} has hinge index out of range")


def build_topology(nodes: np.ndarray, faces: np.ndarray, diagonal_pairs=()) -> dict:
    """Bars and hinges from a triangulation.

    Args:
        nodes: (n, 3) positions.
        faces: (nf, 3) triangles, counter-clockwise seen from the top side.
        diagonal_pairs: node pairs (unordered) whose bar is a facet diagonal
            rather than a crease line.

    Returns a dict with ``bars`` (sorted like the appendix's ``find(N_N)``: by the
    larger index, then the smaller), ``bar_kind``, ``hinges``, ``hinge_kind``,
    ``hinge_bar`` and ``boundary_nodes``.
    """
    faces = np.asarray(faces, dtype=int)
    diag = {frozenset(p) for p in diagonal_pairs}
    # directed edge -> the third node of the face that contains it (left of j->k)
    left_of: dict[tuple[int, int], int] = {}
    for a, b, c in faces.tolist():
        for j, k, i in ((a, b, c), (b, c, a), (c, a, b)):
            if (j, k) in left_of:
                raise ValueError(f"edge ({j}, {k}) appears twice with the same orientation")
            left_of[(j, k)] = i
    undirected = {tuple(sorted(e)) for e in left_of}
    bars = np.array(sorted(undirected, key=lambda e: (e[1], e[0])), dtype=int).reshape(-1, 2)
    bar_kind = np.array(
        [1 if frozenset(e) in diag else 0 for e in bars.tolist()], dtype=int
    )
    hinges, hinge_kind, hinge_bar = [], [], []
    boundary: set[int] = set()
    for b_idx, (p, q) in enumerate(bars.tolist()):
        if (p, q) in left_of and (q, p) in left_of:
            # axis j->k = p->q: i left of p->q, l left of q->p (= right of p->q)
            hinges.append((left_of[(p, q)], p, q, left_of[(q, p)]))
            hinge_kind.append(bar_kind[b_idx])
            hinge_bar.append(b_idx)
        else:
            boundary.update((p, q))
    return {
        "bars": bars,
        "bar_kind": bar_kind,
        "hinges": np.array(hinges, dtype=int).reshape(-1, 4),
        "hinge_kind": np.array(hinge_kind, dtype=int),
        "hinge_bar": np.array(hinge_bar, dtype=int),
        "boundary_nodes": np.array(sorted(boundary), dtype=int),
    }


