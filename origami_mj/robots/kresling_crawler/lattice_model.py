"""The full-lattice fidelity of a Kresling segment: the crease pattern in the bar-and-hinge
model, with triangulated rigid end caps, set up to match the reduced truss model.

The reduced model (:mod:`origami_mj.robots.kresling_crawler.model`) keeps valley creases
inextensible and stores the energy K/2 eps^2 in the mountain creases. Here every crease is
an elastic bar of the lattice plugin: mountain bars with EA_m = K / (N B_g) (Hookean), so
that N of them store K/2 (b/B_g - 1)^2 exactly, and valley bars, polygon edges and cap
spokes ``stiff_ratio`` times stiffer (near-inextensible). Each end polygon gets a hub node
and spokes, triangulated cap facets whose spoke hinges are stiff (flat caps) and whose rim
hinges are free, as are the mountain and valley fold hinges (the truss model has no
folding stiffness). Axis along z, bottom ring at z = 0.
"""

from __future__ import annotations

import numpy as np

from origami_mj.patterns.kresling import kresling_segment
from origami_mj.patterns.pattern import FACET, FOLD, CreasePattern, build_topology

from origami_mj.mjcf.scene import Scene


def kresling_lattice_pattern(n_sides=8, side_length=0.030, lambda_ratio=0.8,
                             contracted_length=0.015, state=0) -> CreasePattern:
    """A capped Kresling segment: the pattern's 2N nodes plus a hub per end polygon."""
    base = kresling_segment(n_sides, side_length, lambda_ratio, contracted_length, state=state)
    n = n_sides
    ring0, ring1 = base.node_sets["ring0"], base.node_sets["ring1"]
    hub0 = np.array([0.0, 0.0, base.nodes[ring0, 2].mean()])
    hub1 = np.array([0.0, 0.0, base.nodes[ring1, 2].mean()])
    nodes = np.vstack([base.nodes, hub0, hub1])
    h0, h1 = len(base.nodes), len(base.nodes) + 1
    faces = [tuple(f) for f in base.faces.tolist()]
    for i in range(n):
        a0, b0 = ring0[i], ring0[(i + 1) % n]
        a1, b1 = ring1[i], ring1[(i + 1) % n]
        faces.append((h0, b0, a0))  # outward normal -z
        faces.append((h1, a1, b1))  # outward normal +z
    spokes = [(h0, int(v)) for v in ring0] + [(h1, int(v)) for v in ring1]
    topo = build_topology(nodes, np.array(faces), diagonal_pairs=spokes)
    mountain = {frozenset(base.bars[base.hinge_bar[h]].tolist()) for h in base.groups["mountain"]}
    valley = {frozenset(base.bars[base.hinge_bar[h]].tolist()) for h in base.groups["valley"]}
    bars = topo["bars"]
    kind = topo["hinge_kind"]
    hb = topo["hinge_bar"]
    is_m = np.array([frozenset(bars[b].tolist()) in mountain for b in hb])
    is_v = np.array([frozenset(bars[b].tolist()) in valley for b in hb])
    mv = np.where(is_m, 1, np.where(is_v, -1, 0))
    bar_m = np.array([frozenset(b.tolist()) in mountain for b in bars])
    pattern = CreasePattern.from_topology(
        nodes, faces, topo, mv=mv,
        groups={"fold": np.flatnonzero(kind == FOLD), "facet": np.flatnonzero(kind == FACET),
                "mountain": np.flatnonzero(is_m), "valley": np.flatnonzero(is_v)},
        node_sets={"ring0": ring0, "ring1": ring1, "hub0": np.array([h0]),
                   "hub1": np.array([h1]), "mountain_bars": np.flatnonzero(bar_m)},
        name=f"kresling_lattice_{n}",
    )
    pattern.validate()
    return pattern


def kresling_lattice_scene(pattern: CreasePattern, stiffness: float = 10.0,
                           stiff_ratio: float = 1e3, ring_mass: float = 0.02,
                           **scene_kwargs) -> Scene:
    """Material that makes the lattice match the reduced model of energy scale K (J)."""
    n = len(pattern.node_sets["ring0"])
    mb = pattern.node_sets["mountain_bars"]
    lengths = pattern.bar_lengths()
    b_g = float(lengths[mb].mean())
    ea_m = stiffness / (n * b_g)
    ea = np.full(pattern.n_bars, ea_m * stiff_ratio)
    ea[mb] = ea_m
    fold = pattern.groups["fold"]
    mass = np.full(pattern.n_nodes, ring_mass / (n + 1))
    kwargs = dict(node_mass=mass, bar_ea=ea, bar_law="rest", crease_k=np.zeros(len(fold)),
                  facet_k=ea_m * stiff_ratio * b_g * 1e-2, damping_ratio=0.0,
                  fixed_axes={"x": np.r_[pattern.node_sets["ring0"], pattern.node_sets["hub0"]],
                              "y": np.r_[pattern.node_sets["ring0"], pattern.node_sets["hub0"]],
                              "z": np.r_[pattern.node_sets["ring0"], pattern.node_sets["hub0"]]},
                  draw_facets=False)
    kwargs.update(scene_kwargs)
    return Scene(**kwargs)
