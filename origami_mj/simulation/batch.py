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
    Raises DivergenceError naming the rows that produced non-finite states.
    """
    controls = np.asarray(controls, dtype=float)
    nbatch = controls.shape[0]
    model_list = list(models) if isinstance(models, (list, tuple)) else [models] * nbatch
    if len(model_list) != nbatch:
        raise ValueError(f"models has {len(model_list)} entries: must match controls' "
                         f"batch size {nbatch}")
    if states is None:
        states = np.stack([initial_state(m) for m in model_list])
    nthread = nthread or min(nbatch, os.cpu_count() or 1)
    datas = [mujoco.MjData(model_list[0]) for _ in range(max(1, nthread))]
    state, sensordata = rollout.rollout(model_list, datas, states, controls)
    bad = ~np.all(np.isfinite(state.reshape(nbatch, -1)), axis=1)
    if bad.any():
        rows = np.flatnonzero(bad).tolist()
        raise DivergenceError(f"batch rows {rows} diverged: reduce the timestep", 0.0, None)
    return state, sensordata
