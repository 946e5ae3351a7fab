"""Many designs in one process: their teacher forcing stepped together on rollout threads.

A pattern-task evaluation is mostly open loop: 100 s of teacher forcing whose controls
are known in advance, i.e. ``mujoco.rollout`` chunks (:meth:`~origami_mj.reservoir.
OrigamiReservoir.teacher_forcing`), between a settle and a fit + closed loop that are
Python. :func:`evaluate_batch` runs the generators of :func:`.objective.evaluate_steps`
for a list of designs: the pending chunks of all designs whose models share MuJoCo's size
signature (state size, nv, nu, nsensordata: the sensor set and the number of steps set it
here) go into ONE ``mujoco.rollout`` call over the list of their models, on up to
``nthread`` rollout threads (one MjData per thread; the lattice plugin re-reads a model's
parameters when a thread's MjData moves to another model, and keeps its state in
``plugin_state``, so a row is bit-identical to the same chunk run alone). The Python
phases (settle, fit, closed loop, the robust checks) and the calls of other signature
groups run meanwhile on ``nthread`` Python threads (MuJoCo and numpy release the GIL;
the Python parts contend for it).

Each design's record is the one :func:`.objective.evaluate` gives: the same chunks from
the same states through the same ``LatticeSimulation.prepare_run`` / ``finish_run``
checks, a DivergenceError thrown back into the design's generator where ``run`` would
have raised it. Only ``wall_seconds`` differs (it counts the time a design waited).
MuJoCo's instability warnings land on the thread's MjData; when a batch raised one, its
chunks are rerun one by one on each design's own MjData, so the warning is attributed to
the right design.
"""

from __future__ import annotations

from concurrent.futures import FIRST_COMPLETED, ThreadPoolExecutor, wait

import mujoco
import numpy as np

from origami_mj.simulation.simulator import BAD_WARNINGS, STATE

__all__ = ["evaluate_batch", "signature"]


def signature(model: mujoco.MjModel, nstep: int) -> tuple:
    """What ``mujoco.rollout`` needs equal across the models of one call (its own check:
    full-physics state size, control size, nv, nsensordata), the number of steps, and
    the sizes an MjData is allocated with (a thread's MjData serves every model)."""
    return (mujoco.mj_stateSize(model, STATE), model.nu, model.nv, model.nq, model.na,
            model.nsensordata, model.nbody, model.nplugin, model.npluginstate,
            model.nnumericdata, int(nstep))


def _advance(gen, reply, error):
    """Run one design's generator to its next request: ('request', (sim, controls)) or
    ('done', record)."""
    try:
        req = gen.throw(error) if error is not None else gen.send(reply)
    except StopIteration as stop:
        return "done", stop.value
    return "request", req


def _rollout_group(jobs, nthread: int):
    """One ``mujoco.rollout`` over ``jobs`` [(sim, controls, start, reference)] of one
    signature; returns [(Recording or None, exception or None)] in order."""
    from mujoco import rollout

    models = [j[0].model for j in jobs]
    starts = np.stack([j[2] for j in jobs])
    ctrls = np.stack([j[1] for j in jobs])
    datas = [mujoco.MjData(models[0]) for _ in range(max(1, min(nthread, len(jobs))))]
    state, sensordata = rollout.rollout(models, datas, starts, ctrls, persistent_pool=False)
    if any(d.warning[w].number for d in datas for w in BAD_WARNINGS):
        # whose warning it was is unknown: rerun each chunk on its design's own MjData
        return [_one(*job) for job in jobs]
    return [_finish(job, state[i], sensordata[i]) for i, job in enumerate(jobs)]


def _one(sim, ctrl, start, reference):
    """One chunk exactly as ``LatticeSimulation.run`` rolls it out (on ``sim.data``)."""
    from mujoco import rollout

    state, sensordata = rollout.rollout(sim.model, sim.data, start[None], ctrl[None],
                                        persistent_pool=False)
    return _finish((sim, ctrl, start, reference), state[0], sensordata[0])


def _finish(job, state, sensordata):
    sim, _, start, reference = job
    try:
        return sim.finish_run(start, reference, state, sensordata), None
    except Exception as exc:  # noqa: BLE001  (thrown into the design's generator)
        return None, exc


def evaluate_batch(steps, items, nthread: int = 2):
    """Evaluate designs together; yields ``(index, record)`` as each finishes.

    Args:
        steps: a generator function like :func:`.objective.evaluate_steps` (args ->
            generator of ``(LatticeSimulation, controls)`` requests returning the record).
        items: a list of argument tuples, one per design (``(design, seed[, robust])``).
        nthread: rollout threads per call, and Python threads for the designs' other
            phases (>= 1).
    BLAS runs on one thread meanwhile (as :func:`.objective.evaluate` does, so the
    readout's least squares gives the same bits).
    """
    from threadpoolctl import threadpool_limits

    if isinstance(nthread, bool) or int(nthread) != nthread or nthread < 1:
        raise ValueError(f"nthread={nthread!r} is invalid: must be an integer >= 1")
    nthread = int(nthread)
    gens = {i: steps(*args) for i, args in enumerate(items)}
    with threadpool_limits(limits=1), ThreadPoolExecutor(nthread) as python, \
            ThreadPoolExecutor(nthread) as rollouts:
        flight = {python.submit(_advance, g, None, None): ("advance", [i])
                  for i, g in gens.items()}
        queued = {}  # index -> (sim, controls, start, reference), waiting for a rollout
        busy = 0     # rollout calls in flight
        try:
            while flight or queued:
                # launch the queued chunks, one call per signature group, while the
                # rollout slots last (a call uses up to nthread threads itself)
                groups = {}
                for i, job in queued.items():
                    groups.setdefault(signature(job[0].model, len(job[1])), []).append(i)
                for ids in sorted(groups.values(), key=len, reverse=True):
                    if busy >= nthread:
                        break
                    jobs = [queued.pop(i) for i in ids]
                    flight[rollouts.submit(_rollout_group, jobs, nthread)] = ("rollout", ids)
                    busy += 1
                done, _ = wait(list(flight), return_when=FIRST_COMPLETED)
                for fut in done:
                    kind, ids = flight.pop(fut)
                    if kind == "rollout":
                        busy -= 1
                        for i, (rec, exc) in zip(ids, fut.result()):
                            flight[python.submit(_advance, gens[i], rec, exc)] = \
                                ("advance", [i])
                        continue
                    i = ids[0]
                    what, value = fut.result()
                    if what == "done":
                        del gens[i]
                        yield i, value
                        continue
                    sim, ctrl = value
                    try:
                        queued[i] = (sim, *sim.prepare_run(ctrl))
                    except Exception as exc:  # noqa: BLE001  (as run would raise it)
                        flight[python.submit(_advance, gens[i], None, exc)] = \
                            ("advance", [i])
        finally:
            for fut in flight:
                fut.cancel()
            for g in gens.values():
                if not g.gi_running:  # one a Python thread still runs finishes on its own
                    g.close()
