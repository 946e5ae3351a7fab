"""Settling a sheet under gravity and adopting the settled shape as its rest state.

:func:`settle` is the fast route (static equilibrium, Newton); :func:`dynamic_settle`
is the dissertation's route (integrate the damped dynamics for a while). Both return the
equilibrium node positions; :func:`rest_pattern` turns them into a pattern whose
reference geometry (bar rest lengths, hinge rest angles, initial positions) is that
settled shape, as Appendix C.1 does before training.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from origami_mj.mechanics.settle import Equilibrium, static_equilibrium
from origami_mj.mjcf.builder import build, lattice_parameters
from origami_mj.mjcf.scene import Scene
from origami_mj.patterns.pattern import CreasePattern

from .simulator import LatticeSimulation


def settle(pattern: CreasePattern, scene: Scene, tol: float = 1e-10) -> Equilibrium:
    """Static equilibrium of ``pattern`` under ``scene`` (gravity, fixed axes), zero input."""
    params = lattice_parameters(pattern, scene)
    lattice = params.lattice_model(pattern, scene)
    return static_equilibrium(lattice, pattern.nodes, params.free, tol=tol)


def dynamic_settle(pattern: CreasePattern, scene: Scene, duration: float = 10.0) -> np.ndarray:
    """Node positions after integrating the damped dynamics for ``duration`` s at rest input."""
    sim = LatticeSimulation(build(pattern, scene.replace(sensors=None, draw_facets=False)))
    sim.step(int(round(duration / scene.timestep)))
    return sim.node_positions()


def rest_pattern(pattern: CreasePattern, nodes: np.ndarray) -> CreasePattern:
    """A copy of ``pattern`` whose reference (rest) geometry is ``nodes``."""
    settled = replace(pattern, nodes=np.array(nodes, dtype=float), name=pattern.name + "_settled")
    settled.validate()
    return settled
