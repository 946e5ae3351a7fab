"""The native plugin's divergence record, read back in Python, and :class:`DivergenceError`.

The ``origami.lattice`` plugin checks every force evaluation (every step, every RK4
stage) for a bar strained past ``Scene.max_strain``, a crease farther than
``Scene.max_excursion`` from its rest angle, or non-finite node positions or velocities,
and latches the first such event in its plugin state: the status, the simulated time and
the worst bar and crease of that evaluation (see ``native/lattice_plugin.c``). Because
that record is part of the state, every path reads it the same way: ``step`` from
``data.plugin_state``, ``run`` and batch rollouts from the states ``mujoco.rollout``
returns (one per step and row), envs after each env step. Nothing can be sampled past.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

#: fields of the record, in plugin-state order after the 3 * n_hinges angle fields
FIELDS = ("status", "time", "bar", "strain", "hinge", "excursion", "max_strain",
          "max_excursion")
NFIELDS = len(FIELDS)
#: what a non-zero status means
REASONS = {1: "bar strain past max_strain", 2: "crease excursion past max_excursion",
           3: "non-finite state"}
_FULL = mujoco.mjtState.mjSTATE_FULLPHYSICS
_PLUGIN = mujoco.mjtState.mjSTATE_PLUGIN


class DivergenceError(RuntimeError):
    """The simulation produced non-finite or huge values.

    Attributes: ``time`` (s, where the run was last good or where it tripped), ``crease``
    (the worst hinge index, or None when unknown), ``bar`` (the worst bar, or None) and
    ``reason`` (a short phrase, or None).
    """

    def __init__(self, message: str, time: float, crease: int | None,
                 bar: int | None = None, reason: str | None = None):
        super().__init__(message)
        self.time = time
        self.crease = crease
        self.bar = bar
        self.reason = reason


@dataclass
class Trip:
    """One latched divergence event (SI units)."""

    reason: str
    time: float       # s, the force evaluation that tripped
    bar: int          # worst bar of that evaluation
    strain: float     # its l/L0 - 1
    crease: int       # worst hinge (largest excursion) of that evaluation
    excursion: float  # its phi - phi_rest, rad


def record_offset(model: mujoco.MjModel) -> int:
    """Index of the record in ``data.plugin_state``."""
    return int(model.plugin_stateadr[0]) + int(model.plugin_statenum[0]) - NFIELDS


def state_offset(model: mujoco.MjModel) -> int:
    """Index of the record in a full-physics state vector (``mjSTATE_FULLPHYSICS``)."""
    before = int(_FULL) & (int(_PLUGIN) - 1)  # the components stored before the plugin's
    return mujoco.mj_stateSize(model, before) + record_offset(model)


def record(model: mujoco.MjModel, data: mujoco.MjData) -> dict:
    """The record of ``data`` as a dict over :data:`FIELDS` (running maxima included)."""
    k = record_offset(model)
    return dict(zip(FIELDS, data.plugin_state[k:k + NFIELDS].tolist()))


def trip_of(values) -> Trip | None:
    """The :class:`Trip` of one record (a sequence over :data:`FIELDS`), None if healthy."""
    status = int(values[0])
    if status == 0:
        return None
    return Trip(REASONS.get(status, f"status {status}"), float(values[1]), int(values[2]),
                float(values[3]), int(values[4]), float(values[5]))


def first_trip(model: mujoco.MjModel, states: np.ndarray) -> tuple[int, Trip] | None:
    """(row, trip) of the first state in ``states`` (..., nstate) whose record has tripped.

    ``states`` are full-physics states as ``mujoco.rollout`` returns them; the record is
    latched, so the first tripped row is where it happened. For a batch (nbatch, nstep,
    nstate) the row is the flat index into the first two axes.
    """
    k = state_offset(model)
    status = np.asarray(states)[..., k].reshape(-1)
    hit = np.flatnonzero(status != 0)
    if not hit.size:
        return None
    row = int(hit[0])
    return row, trip_of(np.asarray(states).reshape(-1, states.shape[-1])[row, k:k + NFIELDS])


def brief(trip: Trip, body: str) -> str:
    """One line for an env's ``info["diverged"]``: the cause, the time, the worst crease
    and bar and the strain; ``body`` names what blew up ('sheet', 'lattice')."""
    return (f"{trip.reason} at t = {trip.time:.6g} s (worst crease {trip.crease}, worst bar "
            f"{trip.bar}, strain {trip.strain:+.3g}): the {body} blew up; reduce the timestep")


def describe(trip: Trip, pattern, model: mujoco.MjModel, integrator: str) -> str:
    """A sentence naming the time, the cause, the worst bar and the worst crease."""
    kind = "fold crease" if pattern.hinge_kind[trip.crease] == 0 else "facet hinge"
    bar = pattern.bars[trip.bar].tolist()
    return (f"simulation diverged at t = {trip.time:.6g} s ({trip.reason}): worst crease "
            f"hinge {trip.crease} ({kind}, nodes {pattern.hinges[trip.crease].tolist()}, "
            f"{trip.excursion:+.3g} rad from rest), worst bar {trip.bar} (nodes {bar}, strain "
            f"{trip.strain:+.3g}). Usually the timestep ({model.opt.timestep:g} s with "
            f"{integrator}) is past the stable step for this material: reduce it; if the "
            "deformation is physical, raise the scene's max_strain / max_excursion.")


def error(trip: Trip, pattern, model: mujoco.MjModel, integrator: str,
          note: str = "") -> DivergenceError:
    """The :class:`DivergenceError` of ``trip``."""
    return DivergenceError(describe(trip, pattern, model, integrator) + note, trip.time,
                           trip.crease, bar=trip.bar, reason=trip.reason)
