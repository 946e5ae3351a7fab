"""Settling a sheet under gravity and adopting the settled shape as its rest state.

:func:`settle` is the fast route (static equilibrium, Newton); :func:`dynamic_settle`
is the dissertation's route (integrate the damped dynamics for a while). Both return the
equilibrium node positions; :func:`rest_pattern` turns them into a pattern whose
reference geometry (bar rest lengths, hinge rest angles, initial positions) is that
settled shape, as Appendix C.1 does before training.
"""

from __future__ import annotations

import hashlib
import pickle
from collections import OrderedDict
from dataclasses import replace

import numpy as np

from origami_mj.mechanics.settle import Equilibrium, static_equilibrium
from origami_mj.mjcf.builder import build, lattice_parameters
from origami_mj.mjcf.scene import Scene
from origami_mj.patterns.pattern import CreasePattern

from origami_mj.validation import (check_count, check_finite_array, check_memory,
                                   check_positive, check_real)

from .simulator import LatticeSimulation


# settle's results by the content of their arguments: a vector env builds N identical
# reservoirs, and the Newton solve is 96 % of building one (1.5 s for the 9 x 9 sheet)
_SETTLED: OrderedDict[bytes, Equilibrium] = OrderedDict()
_SETTLED_MAX = 16


def settle(pattern: CreasePattern, scene: Scene, tol: float = 1e-10) -> Equilibrium:
    """Static equilibrium of ``pattern`` under ``scene`` (gravity, fixed axes), zero input.

    ``tol``: residual force tolerance, N, in (0, 1). Results are remembered by the
    arguments' content (the last 16), so settling the same sheet again costs nothing;
    each call returns its own copy of the node positions.
    """
    check_real("tol", tol, 0.0, 1.0, lo_open=True, hi_open=True, unit="N")
    key = hashlib.sha256(pickle.dumps((pattern, scene, float(tol)), protocol=5)).digest()
    eq = _SETTLED.get(key)
    if eq is None:
        eq = _SETTLED[key] = _settle(pattern, scene, tol)
        while len(_SETTLED) > _SETTLED_MAX:
            _SETTLED.popitem(last=False)
    else:
        _SETTLED.move_to_end(key)
    return replace(eq, nodes=eq.nodes.copy())


def _settle(pattern: CreasePattern, scene: Scene, tol: float) -> Equilibrium:
    params = lattice_parameters(pattern, scene)
    nfree = int(params.free.sum())
    # Newton on a dense finite-difference Jacobian (and its factorisation)
    check_memory(f"settle's Jacobian ({nfree} free coordinates)", 16.0 * nfree * nfree)
    lattice = params.lattice_model(pattern, scene)
    try:
        return static_equilibrium(lattice, pattern.nodes, params.free, tol=tol)
    except np.linalg.LinAlgError:  # a singular stiffness: a motion nothing resists
        raise ValueError(
            f"scene.fixed_axes={scene.fixed_axes!r} is invalid for settle: the sheet has a "
            "rigid-body mode (it can translate or rotate freely, so its stiffness matrix "
            "is singular and no static equilibrium exists under the load); fix some node "
            "axes, e.g. Scene(fixed_axes={'x': [i], 'y': [i, j], 'z': [i, j, k]}) for "
            "three nodes i, j, k not on one line") from None


def dynamic_settle(pattern: CreasePattern, scene: Scene, duration: float = 10.0) -> np.ndarray:
    """Node positions after integrating the damped dynamics for ``duration`` s at rest input.

    ``duration`` must be > 0 and at most 1e7 steps of the scene's timestep.
    """
    check_positive("duration", duration, unit="s")
    nstep = int(round(duration / scene.timestep))
    check_count("duration / timestep", nstep, minimum=1, maximum=10 ** 7)
    sim = LatticeSimulation(build(pattern, scene.replace(sensors=None, draw_facets=False)))
    sim.step(nstep)
    return sim.node_positions()


def rest_pattern(pattern: CreasePattern, nodes: np.ndarray) -> CreasePattern:
    """A copy of ``pattern`` whose reference (rest) geometry is ``nodes`` ((n, 3) m, finite)."""
    nodes = check_finite_array("nodes", nodes, shape=pattern.nodes.shape)
    settled = replace(pattern, nodes=nodes.copy(), name=pattern.name + "_settled")
    settled.validate()
    return settled
