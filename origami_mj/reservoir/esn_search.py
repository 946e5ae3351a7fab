"""Hyperparameter search for the ReservoirPy ESN baseline: CMA-ES on log-scaled settings.

The same budget as the origami designs get from the design optimiser (300 evaluations per
task). One evaluation is one :func:`~.esn_reservoirpy.rpy_pattern` run (one weight seed,
the origami's protocol) of one setting; the objective is log10 of its closed-loop MSE
(a diverged loop scores log10(1e3) = 3, worse than any cycle kept or lost); with
``n_seeds`` > 1 it is the median of that over as many weight seeds.

The searched settings (:data:`SPACE`), each on a log10 scale between the bounds below,
mapped to [0, 1] for CMA-ES (``cma`` package, bounds [0, 1], default population, started
at the hand-picked baseline with sigma0 = 0.3 of the box): spectral radius, leak rate,
input scaling (the pattern tasks have no input: their input scaling is the bias scaling,
see :mod:`.esn_reservoirpy`), feedback scaling and the ridge lambda.

:func:`tune` appends each evaluation to a JSON-lines file as it finishes; a rerun with the
same file replays the recorded evaluations through CMA-ES (same seed, so the same
candidates; each checked against the record) and evaluates only what is new, so a larger
budget resumes where the last run stopped.
"""

from __future__ import annotations

import json
import math
import os
import time
from concurrent.futures import ProcessPoolExecutor, as_completed

import numpy as np

from origami_mj.atomic import append_line

from .esn_reservoirpy import ESN_TASKS, UNTUNED, rpy_pattern

__all__ = ["SPACE", "decode", "encode", "evaluate", "load_evaluations", "tune"]

# name -> (low, high), searched as log10 between them
SPACE = {"spectral_radius": (0.05, 2.0), "leak_rate": (1e-3, 1.0),
         "input_scaling": (1e-3, 3.0), "feedback_scaling": (1e-2, 10.0),
         "ridge": (1e-12, 1e-1)}
DIVERGED_MSE = 1e3


def _keys(task):
    # the pattern tasks' reservoir input is only the bias: its scaling is the "input" one
    return {"input_scaling": "input_scaling" if task == "modulation" else "bias_scaling"}


def decode(x, task: str) -> dict:
    """ESN keyword arguments of a point x in [0, 1]^5 (clipped into the box)."""
    x = np.clip(np.asarray(x, dtype=float), 0.0, 1.0)
    if x.shape != (len(SPACE),):
        raise ValueError(f"x has shape {x.shape}: must be ({len(SPACE)},)")
    rename = _keys(task)
    out = {}
    for xi, (name, (lo, hi)) in zip(x, SPACE.items()):
        out[rename.get(name, name)] = float(10 ** (math.log10(lo) + xi * math.log10(hi / lo)))
    return out


def encode(params: dict, task: str) -> np.ndarray:
    """The point in [0, 1]^5 of ESN keyword arguments (inverse of :func:`decode`)."""
    rename = _keys(task)
    x = []
    for name, (lo, hi) in SPACE.items():
        v = float(params[rename.get(name, name)])
        x.append((math.log10(v) - math.log10(lo)) / math.log10(hi / lo))
    return np.clip(np.array(x), 0.0, 1.0)


def evaluate(task: str, params: dict, seed: int, **protocol) -> dict:
    """One run of the protocol; adds ``objective`` = log10(MSE, diverged as 1e3)."""
    kw = {**UNTUNED, **params}
    if task != "modulation":
        kw.pop("input_scaling", None)  # no external input
    r = rpy_pattern(task, seed=seed, **kw, **protocol)
    m = DIVERGED_MSE if r["mse"] is None else min(r["mse"], DIVERGED_MSE)
    r["objective"] = math.log10(max(m, 1e-300))
    return r


def load_evaluations(path) -> list[dict]:
    """The records of a search file, by index (a truncated last line is dropped)."""
    if not os.path.exists(path):
        return []
    recs = {}
    with open(path) as f:
        for line in f:
            try:
                r = json.loads(line)
            except json.JSONDecodeError:
                continue  # killed while writing: that evaluation runs again
            recs[r["index"]] = r
    out = []
    while len(out) in recs:  # the contiguous run from index 0
        out.append(recs[len(out)])
    return out


def _evaluate_record(task, x, n, gen, esn_seed, n_seeds, search_seed, protocol) -> dict:
    t0 = time.perf_counter()
    params = decode(x, task)
    runs = [evaluate(task, params, esn_seed + j, **protocol) for j in range(n_seeds)]
    obj = float(np.median([r["objective"] for r in runs]))
    rec = {"index": n, "generation": gen, "task": task, "x": [float(v) for v in x],
           "params": params, "esn_seed": int(esn_seed), "search_seed": int(search_seed),
           "mse": runs[0]["mse"] if n_seeds == 1 else
           None if obj >= math.log10(DIVERGED_MSE) else float(10 ** obj),
           "diverged": sum(r["diverged"] is not None for r in runs) or None,
           "objective": obj, "wall_seconds": time.perf_counter() - t0}
    if n_seeds > 1:
        rec.update(n_seeds=n_seeds, mse_per_seed=[r["mse"] for r in runs])
    return rec


def tune(task: str, budget: int, path: str | None = None, search_seed: int = 0,
         esn_seed: int = 0, n_seeds: int = 1, sigma0: float = 0.3, progress=None,
         workers: int = 1, **protocol) -> dict:
    """CMA-ES over :data:`SPACE` for ``budget`` evaluations; returns the best record.

    Args:
        task: one of :data:`~.esn_reservoirpy.ESN_TASKS`.
        budget: total evaluations (those already in ``path`` count), >= 1.
        path: JSON-lines file of the evaluations (None: kept in memory only).
        search_seed: seeds CMA-ES. esn_seed: the ESN's weights and training noise in
            every evaluation (one network per setting, as one origami design per seed).
        n_seeds: > 1 scores a setting by the median of log10 MSE over the weight seeds
            esn_seed .. esn_seed + n_seeds - 1 (a setting that holds on most networks, not
            one that suits one draw); each evaluation then costs n_seeds runs.
        workers: processes evaluating one generation's candidates at once (the results
            do not depend on it).
        protocol: passed to :func:`~.esn_reservoirpy.rpy_pattern` (e.g. train_seconds for
            a short test).
        progress: called with each new record (e.g. a tqdm update).
    Returns {'best': record, 'evaluations': n, 'records': [...]}.
    """
    import cma

    if task not in ESN_TASKS:
        raise ValueError(f"task={task!r} is invalid: must be one of {ESN_TASKS}")
    if int(budget) != budget or budget < 1:
        raise ValueError(f"budget={budget!r} is invalid: must be an integer >= 1")
    if int(n_seeds) != n_seeds or n_seeds < 1:
        raise ValueError(f"n_seeds={n_seeds!r} is invalid: must be an integer >= 1")
    if int(workers) != workers or workers < 1:
        raise ValueError(f"workers={workers!r} is invalid: must be an integer >= 1")
    if not (np.isfinite(sigma0) and 0 < sigma0 <= 1):
        raise ValueError(f"sigma0={sigma0!r} is invalid: must be in (0, 1]")
    records = load_evaluations(path) if path else []
    x0 = encode(UNTUNED, task)
    # cma's seed 0 means "from the clock": shift it so every seed is reproducible
    es = cma.CMAEvolutionStrategy(x0, sigma0, {"bounds": [0.0, 1.0], "seed": int(search_seed) + 1,
                                               "verbose": -9})
    pool = ProcessPoolExecutor(int(workers)) if workers > 1 else None

    def finished(rec):
        if path:
            append_line(path, json.dumps(rec))  # as it completes, in any order
        if progress:
            progress(rec)
        return rec

    n, gen = 0, 0
    try:
        while n < budget:
            X = es.ask()
            take = list(range(n, min(budget, n + len(X))))
            for i in take:
                if i < len(records) and not np.allclose(records[i]["x"], X[i - n], rtol=0,
                                                        atol=1e-12):
                    raise ValueError(f"{path}: evaluation {i} does not match the search's "
                                     "candidate (another seed or space?): use a new file")
            todo = [i for i in take if i >= len(records)]
            args = [(task, X[i - n], i, gen, esn_seed, int(n_seeds), search_seed, protocol)
                    for i in todo]
            if pool is None:
                new = {a[2]: finished(_evaluate_record(*a)) for a in args}
            else:
                futs = [pool.submit(_evaluate_record, *a) for a in args]
                new = {}
                for f in as_completed(futs):
                    rec = finished(f.result())
                    new[rec["index"]] = rec
            records.extend(new[i] for i in todo)
            n = take[-1] + 1
            if len(take) == len(X):
                es.tell(X, [records[i]["objective"] for i in take])
            gen += 1
    finally:
        if pool is not None:
            pool.shutdown(cancel_futures=True)
    done = records[:budget]
    best = min(done, key=lambda r: r["objective"])
    return {"best": best, "evaluations": len(done), "records": done}
