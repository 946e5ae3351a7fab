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

``config.json`` is the run's manifest (:mod:`origami_mj.run_folder`: kind, schema, library
version), every record carries the run's id, and a resume checks the three files against
each other: a damaged, foreign or missing file stops it with one line naming the file
(``repair=True`` keeps the good records, sets the rest aside and rebuilds the optimiser's
state by replaying the log's generations: the sampler is seeded, so on the machine and
version that wrote the log the replay asks the logged designs again and the state is the
lost one; elsewhere it is told the logged designs and goes on from an equivalent state). Rerunning with a larger ``budget`` loads the pickle, evaluates only the candidates of the
pending generation that are not in the log, tells the generation once complete and goes
on; a killed run loses only the evaluations in flight. The candidates are told in
candidate order, so the backend and the number of workers do not change the result.
"""

from __future__ import annotations

import json
import os
import pickle
import time
import warnings

import numpy as np

from origami_mj.atomic import append_line, atomic_path, prepare_output
from origami_mj.json_safe import json_text
from origami_mj.run_folder import (OUT_HINT, RunFolderError, check_out, finite_number,
                                   load_pickle, open_manifest, read_records, rejected_files,
                                   run_id, set_aside, write_records)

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


def load_evaluations(out: str, config: dict | None = None, repair: bool = False) -> list[dict]:
    """The records of ``out/evaluations.jsonl`` in file order, each checked (its fields,
    and with ``config`` the run it belongs to); a bad line is a
    :class:`~origami_mj.run_folder.RunFolderError` (``repair``: set aside). A torn last
    line, left by a writer killed mid-line, is set aside so appending goes on cleanly."""
    return read_records(os.path.join(out, LOG), lambda r: _record_problem(r, config),
                        repair=repair)


LOG, STATE, CONFIG = "evaluations.jsonl", "cma_state.pkl", "config.json"
KIND = "optimize"
# the settings that make a run what it is: a resume must match them all
IDENTITY = ("task", "seed", "smoke", "rows", "cols", "genes", "popsize", "objective",
            "search")
# manifests written before the run-folder schema lack these
LEGACY = {"objective": "closed_loop_mse", "search": "cma", "metric": "mse"}


def _run_of(config: dict) -> str:
    return run_id({k: config.get(k) for k in IDENTITY})


def _record_problem(r: dict, config: dict | None):
    """What is wrong with one evaluation record (None: nothing)."""
    for k, ok in (("key", lambda v: isinstance(v, str)),
                  ("generation", lambda v: isinstance(v, int) and not isinstance(v, bool)
                   and v >= 0),
                  ("candidate", lambda v: isinstance(v, int) and not isinstance(v, bool)
                   and v >= 0),
                  ("failed", lambda v: isinstance(v, bool)), ("fitness", finite_number),
                  ("x", lambda v: isinstance(v, list) and all(map(finite_number, v)))):
        if k not in r:
            return f"lacks its {k!r} field"
        if not ok(r[k]):
            return f"has {k}={r[k]!r}, not a valid value"
    if r["key"] != f"g{r['generation']:04d}c{r['candidate']:03d}":
        return f"has key={r['key']!r}, not its generation and candidate's"
    if config is None:
        return None
    if "run" in r and r["run"] != _run_of(config) or "run" not in r and config["schema"] > 0:
        return (f"is a record of another run (run={r.get('run')!r}, this folder's is "
                f"{_run_of(config)!r})")
    if len(r["x"]) != config["genes"] or r["candidate"] >= config["popsize"]:
        return (f"does not fit this run ({len(r['x'])} genes, candidate {r['candidate']}; "
                f"the run has {config['genes']} genes and {config['popsize']} per generation)")
    return None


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


def _fresh(config, x0):
    import cma

    if config.get("search", "cma") == "random":
        return RandomSearch(len(x0), config["popsize"], config["seed"])
    opts = {"bounds": [0.0, 1.0], "seed": config["seed"] + 1, "verbose": -9,
            "randn": _Randn(config["seed"]), "popsize": config["popsize"]}
    return cma.CMAEvolutionStrategy(x0, SIGMA0, opts)


def _state_problem(s, config):
    """What is wrong with an unpickled state (None: nothing)."""
    if not isinstance(s, dict) or not {"es", "generation", "pending"} <= set(s):
        return (f"holds a pickled {type(s).__name__}, not an optimiser state (a dict of es, "
                "generation and pending)")
    if not (callable(getattr(s["es"], "ask", None)) and callable(getattr(s["es"], "tell", None))):
        return f"holds es={type(s['es']).__name__}, not an optimiser"
    g, p = s["generation"], s["pending"]
    if not isinstance(g, int) or isinstance(g, bool) or g < 0:
        return f"holds generation={g!r}, not an integer >= 0"
    if p is not None and not (isinstance(p, list) and len(p) == config["popsize"] and all(
            isinstance(x, list) and len(x) == config["genes"] for x in p)):
        return (f"holds pending candidates that do not fit this run ({config['popsize']} "
                f"designs of {config['genes']} genes)")
    if "run" in s and s["run"] != _run_of(config) or "run" not in s and config["schema"] > 0:
        return f"is the state of another run (run={s.get('run')!r}, this folder's is " \
               f"{_run_of(config)!r})"
    return None


def _keys(generation, n):
    return [f"g{generation:04d}c{i:03d}" for i in range(n)]


def _log_problem(generation, pending, done, popsize):
    """What the log lacks or holds beyond a state at ``generation`` (None: it fits)."""
    told = {k for g in range(generation) for k in _keys(g, popsize)}
    missing = told - set(done)
    if missing:
        return (f"lacks {len(missing)} of the {len(told)} records the optimiser state was "
                f"told (first {min(missing)}): the log was cut or replaced")
    later = sorted(k for k, r in done.items() if r["generation"] > generation
                   or (r["generation"] == generation and pending is None))
    if later:
        return (f"holds {len(later)} records ({later[0]}, ...) newer than the optimiser state "
                f"(generation {generation}): the state is older than the log")
    return None


def _mismatch(keys, pending, done):
    """The keys whose record holds another design than the optimiser asked for."""
    return [k for k, x in zip(keys, pending) if k in done and done[k]["x"] != x]


def _state(out, config, x0, done, repair):
    """(es, generation, pending) from ``out/cma_state.pkl``, checked against the log;
    missing or (``repair``) damaged: rebuilt by replaying the log (:func:`_replay`)."""
    path, log = os.path.join(out, STATE), os.path.join(out, LOG)
    remedy = (f"rerun with --repair to rebuild it from the {len(done)} records of {LOG}, "
              f"or {OUT_HINT}")
    if os.path.exists(path):
        try:
            s = load_pickle(path, lambda s: _state_problem(s, config), remedy)
            es, generation, pending = s["es"], s["generation"], s["pending"]
            problem = _log_problem(generation, pending, done, config["popsize"])
            if problem is None and pending is not None:
                bad = _mismatch(_keys(generation, len(pending)), pending, done)
                problem = bad and f"holds {bad[0]} with another design than {STATE} asked"
            if problem:
                raise RunFolderError(log, problem, f"rerun with --repair to rebuild {STATE} "
                                     f"from the records kept, or {OUT_HINT}")
            return es, generation, pending
        except RunFolderError:
            if not repair:
                raise
            set_aside(path)
    elif done and not repair:
        raise RunFolderError(path, f"is missing, but {LOG} holds {len(done)} records",
                             f"rerun with --repair to rebuild it by replaying them, or "
                             f"{OUT_HINT}")
    return _replay(out, config, x0, done)


def _replay(out, config, x0, done):
    """A fresh optimiser told every complete generation of the log in order; the seeded
    sampler asks the logged designs again where the log was written by this code on
    this machine (the state is then the lost one exactly), and the logged designs are
    told in any case. Records after the first incomplete generation are set aside (they
    followed a generation the log no longer completes)."""
    es, generation, exact = _fresh(config, x0), 0, True
    while True:
        keys = _keys(generation, config["popsize"])
        asked = [np.asarray(x).tolist() for x in es.ask()]
        exact = exact and not _mismatch(keys, asked, done)
        pending = [done[k]["x"] if k in done else x for k, x in zip(keys, asked)]
        if not all(k in done for k in keys):
            break
        es.tell([np.asarray(x) for x in pending], [done[k]["fitness"] for k in keys])
        generation += 1
    _drop(out, done, [k for k, r in done.items() if r["generation"] > generation])
    if not exact:
        warnings.warn(f"{os.path.join(out, STATE)} rebuilt from {LOG}, whose designs the "
                      "seeded optimiser does not ask again (another machine or version "
                      "wrote them): it was told them, and goes on from an equivalent, not "
                      "the identical, state", stacklevel=3)
    _save(out, es, generation, pending, config)
    return es, generation, pending


def _drop(out, done, keys):
    """Set the records ``keys`` aside from ``done`` and the log (a repair)."""
    if not keys:
        return
    log = os.path.join(out, LOG)
    set_aside(log, [json.dumps(done.pop(k)).encode() for k in keys])
    write_records(log, [(json.dumps(r, allow_nan=False) + "\n").encode()
                        for r in done.values()])


def _save(out, es, generation, pending, config):
    with atomic_path(os.path.join(out, STATE)) as tmp:
        with open(tmp, "wb") as f:
            pickle.dump({"es": es, "generation": generation, "pending": pending,
                         "run": _run_of(config)}, f)


PLAIN = "closed_loop_mse"


def objective_name(robust: dict | None):
    """The config's ``objective``: 'closed_loop_mse', or {'robust': the checks' settings}."""
    from .objective import ROBUST_DEFAULTS

    if robust is None:
        return PLAIN
    return {"robust": {k: float(v) for k, v in {**ROBUST_DEFAULTS, **robust}.items()}}


def _config(out, task, seed, smoke, popsize, robust, api, search, repair=False):
    """The run's manifest ``config.json``, written or checked against these settings."""
    import cma

    dim = api.dim
    want = {"task": task, "seed": int(seed), "smoke": bool(smoke), "rows": api.rows,
            "cols": api.cols, "genes": dim,
            "popsize": int(popsize or 4 + int(3 * np.log(dim))),
            "sigma0": SIGMA0, "search": search,
            "optimizer": f"CMA-ES (cma {cma.__version__})" if search == "cma"
            else "random search (uniform in the unit box)",
            "objective": objective_name(robust), "metric": api.metric}
    return open_manifest(os.path.join(out, CONFIG), KIND, want, IDENTITY,
                         data_files=[os.path.join(out, f) for f in (LOG, STATE)],
                         repair=repair, legacy=LEGACY)


def optimize(task: str, budget: int, out: str, workers: int = 1, backend: str = "process",
             seed: int = 0, smoke: bool = False, address: str | None = None,
             popsize: int | None = None, progress: bool = True,
             robust: dict | None = None, search: str = "cma", processes: int = 1,
             repair: bool = False) -> dict:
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
        repair: resume a damaged folder: keep the good records of this run, set the rest
            aside (``*.rejected``), rebuild the manifest and the optimiser state. Without
            it, a damaged, foreign or missing file raises
            :class:`~origami_mj.run_folder.RunFolderError` naming it.
    Returns the summary ``origami-mj optimize --json`` prints.
    """
    from tqdm.auto import tqdm

    out = check_out(out)
    _check(task, budget, workers, seed, backend, robust, search, processes)
    if robust is not None:
        robust = objective_name(robust)["robust"]  # the defaults filled in, as logged
    t0 = time.perf_counter()
    log = os.path.join(out, LOG)
    prepare_output(log)  # unwritable: OSError, no work
    api = task_api(task, smoke, input_seed=seed)
    config = _config(out, task, seed, smoke, popsize, robust, api, search, repair)
    run = _run_of(config)
    done = {r["key"]: r for r in load_evaluations(out, config, repair)}
    es, generation, pending = _state(out, config, api.x0, done, repair)
    records = list(done.values())
    pool = make_pool(backend, workers, address, processes)
    evaluate = api.evaluate_steps if getattr(pool, "batched", False) else api.evaluate
    with pool, tqdm(total=budget, initial=min(len(done), budget), desc=f"optimize {task}",
                    disable=not progress) as bar:
        while len(done) < budget:
            if pending is None:
                pending = [np.asarray(x).tolist() for x in es.ask()]
                _save(out, es, generation, pending, config)
            keys = _keys(generation, len(pending))
            todo = [i for i, k in enumerate(keys) if k not in done][:budget - len(done)]
            designs = [api.decode(pending[i]) for i in todo]
            args = [(d, seed) if robust is None else (d, seed, robust) for d in designs]
            for j, res in pool.imap_unordered(evaluate, args):
                i = todo[j]
                rec = {"key": keys[i], "generation": generation, "candidate": i,
                       "x": pending[i], "design": designs[j], "seed": seed, "run": run,
                       **res}
                append_line(log, json_text(rec))  # never half a record, never a NaN
                done[rec["key"]] = rec
                records.append(rec)
                bar.update(1)
                best = best_record(records, api.metric)
                bar.set_postfix_str(f"best {api.metric} {best[api.metric]:.3g}" if best
                                    else "no success yet")
            if all(k in done for k in keys):
                es.tell([np.asarray(x) for x in pending], [done[k]["fitness"] for k in keys])
                generation, pending = generation + 1, None
                _save(out, es, generation, pending, config)
    out_summary = summary(out, records, time.perf_counter() - t0)
    if rejected_files(out):
        out_summary["set_aside"] = rejected_files(out)  # what repairs kept out of the run
    return out_summary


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

