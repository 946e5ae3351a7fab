"""The resumable CMA-ES design optimisation behind ``origami-mj optimize``.

CMA-ES (the ``cma`` package, Hansen's reference implementation) searches the unit box of
:mod:`.encoding`, minimising log10 of the closed-loop MSE (:mod:`.objective`). A run lives
in one folder:

* ``config.json``: task, seed, sheet, population size, objective (a rerun must match
  it: a run scored by the plain 10 s MSE cannot be resumed with ``robust``, nor back);
* ``evaluations.jsonl``: one line per finished evaluation, appended as it completes
  (one ``write`` + ``fsync``, :func:`~origami_mj.atomic.append_line`), keyed by
  generation and candidate;
* ``cma_state.pkl``: the pickled ``CMAEvolutionStrategy`` (its sampler draws from a numpy
  Generator held inside it, so the pickle is the whole optimiser state) with the current
  generation's asked candidates, written atomically after every ask and every tell.

Rerunning with a larger ``budget`` loads the pickle, evaluates only the candidates of the
pending generation that are not in the log, tells the generation once complete and goes
on; a killed run loses only the evaluations in flight. The candidates are told in
candidate order, so the backend and the number of workers do not change the result.
"""

from __future__ import annotations

import json
import os
import pickle
import time

import numpy as np

from origami_mj.atomic import append_line, atomic_path, atomic_write_json, prepare_output
from origami_mj.json_safe import json_text

from .backends import make_pool
from .tasks import PATTERN_TASKS, TASKS, RandomSearch, task_api

__all__ = ["SEARCHES", "TASKS", "best_record", "load_evaluations", "optimize"]

SEARCHES = ("cma", "random")  # CMA-ES, or the uniform random-search baseline
SIGMA0 = 0.2   # initial step in the unit box: a fifth of every range


class _Randn:
    """cma's ``randn(lam, N)`` drawing from a numpy Generator (pickled with its state)."""

    def __init__(self, seed: int):
        self.rng = np.random.default_rng(seed)

    def __call__(self, *shape):
        return self.rng.standard_normal(shape)


def load_evaluations(out: str) -> list[dict]:
    """The records of ``out/evaluations.jsonl`` in file order (a torn last line, left by a
    kill mid-write, is dropped from the file so appending goes on cleanly)."""
    from origami_mj.reservoir.studies import load_results

    return list(load_results(os.path.join(out, "evaluations.jsonl")).values())


def _check(task, budget, workers, seed, backend, robust=None, search="cma", processes=1):
    from .backends import BACKENDS, check_processes
    from .objective import ROBUST_DEFAULTS

    if backend not in BACKENDS:
        raise ValueError(f"backend={backend!r} is invalid: must be one of {BACKENDS}")
    if task not in TASKS:
        raise ValueError(f"task={task!r} is invalid: must be one of {TASKS}")
    if backend == "threads" and task not in PATTERN_TASKS + ("modulation",):
        raise ValueError(f"backend='threads' is invalid with task={task!r}: it batches the "
                         "reservoir tasks' teacher forcing (use 'process')")
    check_processes(backend, processes)
    if search not in SEARCHES:
        raise ValueError(f"search={search!r} is invalid: must be one of {SEARCHES}")
    for name, v, lo in (("budget", budget, 1), ("workers", workers, 1), ("seed", seed, 0)):
        if isinstance(v, bool) or int(v) != v or v < lo:
            raise ValueError(f"{name}={v!r} is invalid: must be an integer >= {lo}")
    if robust is not None:
        if task not in PATTERN_TASKS:
            raise ValueError(f"task={task!r} is invalid with robust: the robust objective "
                             f"is for the pattern tasks {PATTERN_TASKS}")
        for k, v in robust.items():
            if k not in ROBUST_DEFAULTS:
                raise ValueError(f"robust[{k!r}] is invalid: the keys are {tuple(ROBUST_DEFAULTS)}")
            lo = 0.0 if k == "failure_after" else 1e-9
            if not (np.isfinite(v) and v >= lo):
                raise ValueError(f"robust[{k!r}]={v!r} is invalid: must be finite and "
                                 f"{'>= 0' if lo == 0 else '> 0'}")


def _state(out, config, x0):
    """(es, generation, pending) from ``out`` or a fresh optimiser for ``config``."""
    import cma

    path = os.path.join(out, "cma_state.pkl")
    if os.path.exists(path):
        with open(path, "rb") as f:
            s = pickle.load(f)
        return s["es"], s["generation"], s["pending"]
    if config.get("search", "cma") == "random":
        return RandomSearch(len(x0), config["popsize"], config["seed"]), 0, None
    opts = {"bounds": [0.0, 1.0], "seed": config["seed"] + 1, "verbose": -9,
            "randn": _Randn(config["seed"]), "popsize": config["popsize"]}
    return cma.CMAEvolutionStrategy(x0, SIGMA0, opts), 0, None


def _save(out, es, generation, pending):
    with atomic_path(os.path.join(out, "cma_state.pkl")) as tmp:
        with open(tmp, "wb") as f:
            pickle.dump({"es": es, "generation": generation, "pending": pending}, f)


PLAIN = "closed_loop_mse"


def objective_name(robust: dict | None):
    """The config's ``objective``: 'closed_loop_mse', or {'robust': the checks' settings}."""
    from .objective import ROBUST_DEFAULTS

    if robust is None:
        return PLAIN
    return {"robust": {k: float(v) for k, v in {**ROBUST_DEFAULTS, **robust}.items()}}


def _config(out, task, seed, smoke, popsize, robust, api, search):
    import cma

    dim = api.dim
    want = {"task": task, "seed": int(seed), "smoke": bool(smoke), "rows": api.rows,
            "cols": api.cols, "genes": dim,
            "popsize": int(popsize or 4 + int(3 * np.log(dim))),
            "sigma0": SIGMA0, "search": search,
            "optimizer": f"CMA-ES (cma {cma.__version__})" if search == "cma"
            else "random search (uniform in the unit box)",
            "objective": objective_name(robust), "metric": api.metric}
    path = os.path.join(out, "config.json")
    if os.path.exists(path):
        with open(path) as f:
            have = json.load(f)
        have.setdefault("objective", PLAIN)  # runs from before the robust objective
        have.setdefault("search", "cma")
        have.setdefault("metric", "mse")
        for k in ("task", "seed", "smoke", "rows", "cols", "genes", "popsize", "objective",
                  "search"):
            if have.get(k) != want[k]:
                raise ValueError(f"out={out!r} holds a run with {k}={have.get(k)!r}, not "
                                 f"{want[k]!r}: resume with the same settings or use a new "
                                 "folder")
        return have
    atomic_write_json(path, want)
    return want


def optimize(task: str, budget: int, out: str, workers: int = 1, backend: str = "process",
             seed: int = 0, smoke: bool = False, address: str | None = None,
             popsize: int | None = None, progress: bool = True,
             robust: dict | None = None, search: str = "cma", processes: int = 1) -> dict:
    """Run (or resume) CMA-ES on ``task`` until ``out`` holds ``budget`` evaluations.

    Args:
        task: one of :data:`TASKS`. budget: total evaluations in ``out`` (a rerun with a
            larger one resumes). out: the run's folder (created; must be writable).
        workers: evaluations in parallel ('threads': rollout threads per process).
            backend: 'process', 'threads' (a generation's designs in ``processes``
            processes, their teacher forcing stepped together on ``workers`` rollout
            threads, :mod:`.shared_teacher_forcing`; the reservoir tasks) or 'ray' (``address``: an
            existing Ray cluster, see :mod:`.backends`). seed: seeds CMA-ES's sampler and
            the training noise. smoke: a 5x5 sheet with 30 s of training (tests).
        popsize: CMA-ES's lambda (default 4 + 3 ln D, cma's).
        robust: None (the plain 10 s MSE) or the robust objective's settings ({} for
            :data:`~.objective.ROBUST_DEFAULTS`): pattern tasks only, see :mod:`.objective`.
        search: 'cma' (CMA-ES) or 'random' (uniform designs, ``popsize`` per round: the
            baseline at the same budget).
    Returns the summary ``origami-mj optimize --json`` prints.
    """
    from tqdm.auto import tqdm

    _check(task, budget, workers, seed, backend, robust, search, processes)
    if robust is not None:
        robust = objective_name(robust)["robust"]  # the defaults filled in, as logged
    t0 = time.perf_counter()
    prepare_output(os.path.join(out, "evaluations.jsonl"))  # unwritable: OSError, no work
    log = os.path.join(out, "evaluations.jsonl")
    api = task_api(task, smoke, input_seed=seed)
    config = _config(out, task, seed, smoke, popsize, robust, api, search)
    records = load_evaluations(out)
    done = {r["key"]: r for r in records}
    es, generation, pending = _state(out, config, api.x0)
    pool = make_pool(backend, workers, address, processes)
    evaluate = api.evaluate_steps if getattr(pool, "batched", False) else api.evaluate
    with pool, tqdm(total=budget, initial=min(len(done), budget), desc=f"optimize {task}",
                    disable=not progress) as bar:
        while len(done) < budget:
            if pending is None:
                pending = [np.asarray(x).tolist() for x in es.ask()]
                _save(out, es, generation, pending)
            keys = [f"g{generation:04d}c{i:03d}" for i in range(len(pending))]
            todo = [i for i, k in enumerate(keys) if k not in done][:budget - len(done)]
            designs = [api.decode(pending[i]) for i in todo]
            args = [(d, seed) if robust is None else (d, seed, robust) for d in designs]
            for j, res in pool.imap_unordered(evaluate, args):
                i = todo[j]
                rec = {"key": keys[i], "generation": generation, "candidate": i,
                       "x": pending[i], "design": designs[j], "seed": seed, **res}
                append_line(log, json_text(rec))  # never half a record
                done[rec["key"]] = rec
                records.append(rec)
                bar.update(1)
                best = best_record(records, api.metric)
                bar.set_postfix_str(f"best {api.metric} {best[api.metric]:.3g}" if best
                                    else "no success yet")
            if all(k in done for k in keys):
                es.tell([np.asarray(x) for x in pending], [done[k]["fitness"] for k in keys])
                generation, pending = generation + 1, None
                _save(out, es, generation, pending)
    return summary(out, records, time.perf_counter() - t0)


def best_record(records, metric: str = "mse"):
    """The lowest MSE (``metric`` 'mse') or highest speed ('speed') among the designs
    that did not fail (nor were rejected by the robust objective's checks)."""
    ok = [r for r in records if not r["failed"] and r.get(metric) is not None
          and not r.get("rejected")]
    if not ok:
        return None
    return (max if metric == "speed" else min)(ok, key=lambda r: r[metric])


def summary(out: str, records: list[dict], wall_seconds: float) -> dict:
    """What ``--json`` prints: ``task``, ``evaluations`` (in ``out``), ``best_mse`` (the
    reservoir tasks) or ``best_speed`` (m/s, the robot tasks), ``best_design``,
    ``wall_seconds`` (this invocation), and the best's key."""
    with open(os.path.join(out, "config.json")) as f:
        config = json.load(f)
    metric = config.get("metric", "mse")
    best = best_record(records, metric)
    return {"task": config["task"], "evaluations": len(records),
            "failed": sum(bool(r["failed"]) for r in records),
            "rejected": sum(bool(r.get("rejected")) for r in records),
            "objective": config.get("objective", PLAIN),
            f"best_{metric}": best[metric] if best else None,
            "best_key": best["key"] if best else None,
            "best_design": best["design"] if best else None,
            "optimizer": config["optimizer"], "out": out, "wall_seconds": wall_seconds}

