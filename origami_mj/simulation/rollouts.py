"""Many designs or many input sequences at once, on threads, with the loop in C.

``mujoco.rollout`` steps a batch of (model, initial state, control sequence) triples on
a thread pool; every model must share the size signature (same pattern and scene
structure, any material values). The plugin keeps no state outside ``plugin_state``, so
results are bit-identical to one-at-a-time runs at any thread count.
"""

from __future__ import annotations

import os

import mujoco
import numpy as np
from mujoco import rollout

from origami_mj.validation import check_count, check_finite_array

from . import divergence
from .simulator import STATE, DivergenceError


def initial_state(model: mujoco.MjModel) -> np.ndarray:
    """The full physics state of a freshly reset model (with its plugin state)."""
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    state = np.empty(mujoco.mj_stateSize(model, STATE))
    mujoco.mj_getState(model, data, state, STATE)
    return state


def rollout_many(models, controls: np.ndarray, states: np.ndarray | None = None,
                 nthread: int | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Roll out a batch; returns (state, sensordata) of shape (nbatch, nstep, ...).

    Args:
        models: one MjModel (used for every row) or a list of nbatch models.
        controls: (nbatch, nstep, nu) inputs.
        states: (nbatch, nstate) initial states (default: each model's reset state).
        nthread: worker threads (default: the machine's cores, at most nbatch).
    Raises DivergenceError naming the rows that diverged (the plugin's per-step watch,
    latched in each row's states, or non-finite states) with the time, worst crease and
    worst bar of the first of them.
    """
    controls = check_finite_array("controls", controls)
    if controls.ndim != 3 or controls.shape[0] < 1 or controls.shape[1] < 1:
        raise ValueError(f"controls has shape {controls.shape}: must be (nbatch, nstep, nu)")
    nbatch = controls.shape[0]
    model_list = list(models) if isinstance(models, (list, tuple)) else [models] * nbatch
    if len(model_list) != nbatch:
        raise ValueError(f"models has {len(model_list)} entries: must match controls' "
                         f"batch size {nbatch}")
    for i, m in enumerate(model_list):
        if not isinstance(m, mujoco.MjModel):
            raise TypeError(f"models[{i}] is a {type(m).__name__}: must be a mujoco.MjModel")
        if m.nu != controls.shape[2]:
            raise ValueError(f"controls has {controls.shape[2]} inputs per step: models[{i}] "
                             f"has nu = {m.nu}")
    if states is None:
        states = np.stack([initial_state(m) for m in model_list])
    else:
        size = mujoco.mj_stateSize(model_list[0], STATE)
        states = check_finite_array("states", states, shape=(nbatch, size))
    nthread = (min(nbatch, os.cpu_count() or 1) if nthread is None
               else check_count("nthread", nthread, minimum=1))
    datas = [mujoco.MjData(model_list[0]) for _ in range(nthread)]
    state, sensordata = rollout.rollout(model_list, datas, states, controls)
    _raise_on_divergence(model_list, state)
    return state, sensordata


def _raise_on_divergence(models, state: np.ndarray) -> None:
    nbatch = state.shape[0]
    trips = {}
    for i in range(nbatch):
        hit = divergence.first_trip(models[i], state[i])
        if hit is not None:
            trips[i] = hit[1]
    bad = sorted(set(trips) | set(np.flatnonzero(
        ~np.all(np.isfinite(state.reshape(nbatch, -1)), axis=1)).tolist()))
    if not bad:
        return
    first = bad[0]
    if first in trips:
        t = trips[first]
        raise DivergenceError(
            f"batch rows {bad} diverged; row {first}: t = {t.time:.6g} s ({t.reason}), worst "
            f"crease hinge {t.crease} ({t.excursion:+.3g} rad from rest), worst bar {t.bar} "
            f"(strain {t.strain:+.3g}): reduce the timestep", t.time, t.crease, bar=t.bar,
            reason=t.reason)
    raise DivergenceError(f"batch rows {bad} diverged (non-finite state): reduce the timestep",
                          0.0, None, reason="non-finite state")


def run_steps(steps):
    """Drive a generator of ``(LatticeSimulation, controls)`` requests (such as
    :meth:`~origami_mj.reservoir.reservoir.OrigamiReservoir.teacher_forcing`) to its end, each request through
    ``sim.run(controls)`` (its exception thrown back in); returns the generator's value."""
    reply, error = None, None
    while True:
        try:
            sim, ctrl = steps.throw(error) if error is not None else steps.send(reply)
        except StopIteration as stop:
            return stop.value
        try:
            reply, error = sim.run(ctrl), None
        except Exception as exc:  # noqa: BLE001  (raised where sim.run was called)
            reply, error = None, exc
