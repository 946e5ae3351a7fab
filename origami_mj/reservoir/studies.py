"""Design studies of Section 5.5: which physical design makes a good origami reservoir.

A *design* is a plain dict (JSON-serialisable) naming the sheet (rows, cols, Miura a, b,
sector and fold angles), the crease choice (reservoir seed, feedback fraction, sensors),
the material draws and the task; :func:`evaluate_design` builds it, trains it and returns
one result dict (C.2's closed-loop MSE of the first 10 s, Eq. 5.17 per output combined by
the 2-norm, for the limit cycles and the output modulation; the test MSE of the emulation
task), with its wall time. Tasks (:data:`TASKS`): 'quadratic', 'vanderpol', 'lissajous'
(5.3.2, Eqs. 5.18-5.20: 100 s teacher forcing, 15 s washout, 51 s fit), 'modulation'
(5.3.3: the quadratic cycle modulated by C.2's epsilon(t) through 15 % input creases; C.2's
500 s of teacher forcing, 30 s washout, fit up to 2/3 of the run, closed loop with the
input running) and 'emulation' (5.3.1). Optional design fields (absent from a design at
their defaults, so older results files keep their keys): ``ridge`` (the readout's lambda,
0 = Eq. 5.15's pseudo-inverse), ``noise`` (the training-state noise amplitude, the text's
1e-3 rad), ``preset`` (the integrator: 'fast' = Euler, 'balanced' = RK4; ``timestep``
overrides its step), ``sample_period`` (s between states / feedback updates) and
``feedback_in_range`` (cap the feedback weights so no rest angle leaves its range: not C.2's
rule, see :func:`~.reservoir.feedback_weight`; results before 2026-12-13 were made with it)
and ``rest_seconds`` (> 0: also the closed loop from total rest for that long, and the
record's ``recovered``, see :func:`~.experiments.run_pattern` / ``run_modulation``).
:func:`make_designs` gives the studies of the dissertation:

* ``feedback`` (Fig. 5.8, "FB"): random feedback crease distributions, one per seed
  (72 in the text), uniform Table 5.4 base material.
* ``mass`` ("M"): the base design (``base_seed``'s creases) with every nodal mass drawn
  from U[1, 50] g (Table 5.4), one draw per design.
* ``stiffness`` ("K_f"): fold-crease stiffness k_b drawn per crease from U[0.005, 0.5]
  (Table 5.4, appendix units; x 1e-3 in SI, :mod:`origami_mj.units`).
* ``perturbation`` ("V"): vertex perturbation of Table 5.4 (Liu et al.): every node
  coordinate gets a zero-mean Gaussian perturbation correlated between nodes,
  cov(d_i, d_j) = chi^2 exp(-|N_i - N_j| / l), |N_i - N_j| the nodes' distance in the
  folded reference state; Table 5.4: chi = 0.4 a, l = 4 a. (Reading: the table prints
  sigma = chi exp(-|N_i - N_j| / l); chi is taken as the standard deviation, so that
  sigma is the correlation-weighted covariance; ``chi_fraction`` scales it.)
* ``geometry`` (Fig. 5.9): a grid of crease-length ratio a/b and sector angle gamma at
  fold angles 50, 60 and 70 deg (a fixed).
* ``fraction`` (Fig. 5.10): feedback fractions 0.2, 0.3, 0.4, 0.5 with random crease
  distributions, all folds as sensors (N_s = N) and the feedback creases only
  (N_s = N_a), the same distributions in both.

The base material is the appendix's in SI (the closed loop works with it only, see
:class:`~.reservoir.OrigamiReservoir`) with Table 5.4's base values: 10 g nodes (C.1's
0.01 kg; Table 5.4 prints 7 g, the SI reading of Table 5.1) and uniform k_b = 0.2525.

:func:`run_study` evaluates designs in parallel (``concurrent.futures`` processes on the
local cores, or Ray when installed and asked for), appends each finished design as one
JSON line to the results file at once, and on a restart skips the designs already in the
file (matched by a hash of the whole design dict), so an interrupted study resumes.
:func:`~origami_mj.reservoir.study_plots.plot_study` draws the figures (PNG) from a results file.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import replace

import numpy as np

from origami_mj.atomic import append_line
from origami_mj.json_safe import json_text
from origami_mj.run_folder import finite_number, read_records

__all__ = ["BEST_SEEDS", "STUDIES", "TASKS", "design_key", "evaluate_design", "load_results",
           "make_designs", "perturb_vertices", "run_study", "study_records", "summarize"]

STUDIES = ("feedback", "mass", "stiffness", "perturbation", "geometry", "fraction")
TASKS = ("quadratic", "vanderpol", "lissajous", "modulation", "emulation")
# per-task defaults of the training fields (C.2's modulation run: 500 s, washout 30 s, fit
# up to 2/3 of the run, i.e. train=None)
TASK_DEFAULTS = {"modulation": {"train_seconds": 500.0, "washout": 30.0, "train": None}}
# optional design fields and their defaults: stored in a design only when they differ
OPTIONAL = {"ridge": 0.0, "noise": 1e-3, "preset": "fast", "sample_period": 0.01,
            "feedback_in_range": False, "rest_seconds": 0.0}
LABELS = {"feedback": "FB", "mass": "M", "stiffness": "K_f", "perturbation": "V"}
BASE_MASS = 0.01                 # kg per node (C.1)
MASS_RANGE = (1e-3, 50e-3)       # kg (Table 5.4)
BASE_KB = 0.2525                 # appendix units (Table 5.4), x 1e-3 in SI
KB_RANGE = (0.005, 0.5)          # appendix units (Table 5.4)
FRACTIONS = (0.2, 0.3, 0.4, 0.5)
FOLD_ANGLES = (50.0, 60.0, 70.0)
# reservoir seed of the best of the 72-design feedback studies per task, with C.2's feedback
# weight (benchmarks/results/study_feedback*, docs/lab-log.md)
BEST_SEEDS = {"quadratic": 54, "vanderpol": 14, "lissajous": 41, "modulation": 45}


# -- designs --------------------------------------------------------------------------------
def _base(task, rows, cols, **kw) -> dict:
    d = {"task": task, "rows": int(rows), "cols": int(cols), "a": 0.016, "b": 0.010,
         "sector_deg": 50.0, "fold_deg": 60.0, "reservoir_seed": 0, "design_seed": None,
         "feedback_fraction": 0.30, "sensors": "all", "mass": "base", "stiffness": "base",
         "perturbation": None, "train_seconds": 100.0, "washout": 15.0, "train": 51.0,
         "closed_seconds": 20.0, "timestep": 0.002}
    d.update(TASK_DEFAULTS.get(task, {}))
    unknown = set(kw) - set(d) - set(OPTIONAL)
    if unknown:
        raise ValueError(f"design fields {sorted(unknown)} are invalid: must be among "
                         f"{sorted(set(d) | set(OPTIONAL))}")
    d.update(kw)
    for name, default in OPTIONAL.items():
        if name in d and d[name] == default:
            del d[name]  # a default is not stored: the design (and its key) is unchanged
    return d


def make_designs(study: str, n_designs: int = 72, task: str = "quadratic", rows: int = 9,
                 cols: int = 9, base_seed: int = 0, chi_fraction: float = 0.4,
                 length_fraction: float = 4.0, **fields) -> list[dict]:
    """The designs of one Section 5.5 study (see the module docstring).

    Args:
        study: one of :data:`STUDIES`.
        n_designs: designs to make (72 in the text). ``geometry``: a k x k grid of
            (a/b, gamma) per fold angle with k = max(2, round(sqrt(n / 3))), i.e. about
            ``n_designs`` in all (the text: 100 per fold angle, k = 10). ``fraction``:
            ceil(n / 8) distributions per fraction and sensor choice (the text: 24).
        task: one of :data:`TASKS` ('modulation' defaults to C.2's 500 s of training).
        base_seed: the reservoir seed (feedback creases) of the base design used by the
            mass, stiffness and perturbation studies (the best of the ``feedback`` study).
        chi_fraction, length_fraction: the perturbation's chi / a and l / a.
        **fields: overrides of any design field (train_seconds, closed_seconds, ...).
    """
    if study not in STUDIES:
        raise ValueError(f"study={study!r} is invalid: must be one of {STUDIES}")
    if task not in TASKS:
        raise ValueError(f"task={task!r} is invalid: must be one of {TASKS}")
    if int(n_designs) != n_designs or n_designs < 1:
        raise ValueError(f"n_designs={n_designs!r} is invalid: must be an integer >= 1")
    n = int(n_designs)
    designs = []

    def add(**kw):
        d = _base(task, rows, cols, **{**fields, **kw})
        d["study"] = study
        d["id"] = f"{study}-{len(designs):03d}"
        designs.append(d)

    if study == "feedback":
        for i in range(n):
            add(reservoir_seed=i)
    elif study in ("mass", "stiffness"):
        for i in range(n):
            add(reservoir_seed=base_seed, design_seed=i + 1, **{study: "random"})
    elif study == "perturbation":
        for i in range(n):
            add(reservoir_seed=base_seed, design_seed=i + 1,
                perturbation={"chi_fraction": float(chi_fraction),
                              "length_fraction": float(length_fraction)})
    elif study == "geometry":
        k = max(2, int(round(math.sqrt(n / 3))))
        for fold in FOLD_ANGLES:
            for ratio in np.linspace(1.0, 3.0, k):
                for gamma in np.linspace(30.0, 75.0, k):
                    a = fields.get("a", 0.016)
                    add(reservoir_seed=base_seed, a=a, b=float(a / ratio),
                        sector_deg=float(gamma), fold_deg=fold)
    elif study == "fraction":
        per = max(1, math.ceil(n / (2 * len(FRACTIONS))))
        for frac in FRACTIONS:
            for sensors in ("all", "actuated"):
                for i in range(per):
                    add(reservoir_seed=i, feedback_fraction=frac, sensors=sensors)
    return designs


def design_key(design: dict) -> str:
    """A stable hash of the whole design dict: a result is reused only for the same design."""
    blob = json.dumps(design, sort_keys=True, default=float)
    return hashlib.sha1(blob.encode()).hexdigest()[:16]


# -- evaluation -----------------------------------------------------------------------------
def perturb_vertices(pattern, rng: np.random.Generator, chi: float, length: float):
    """``pattern`` with every node coordinate moved by a correlated Gaussian field.

    cov(d_i^x, d_j^x) = chi^2 exp(-|N_i - N_j| / length) for each of x, y, z
    independently (chi, length in m; distances in the reference state).
    """
    if not np.isfinite(chi) or chi < 0:
        raise ValueError(f"chi={chi!r} is invalid: must be >= 0 and finite (m)")
    if not np.isfinite(length) or length <= 0:
        raise ValueError(f"length={length!r} is invalid: must be > 0 and finite (m)")
    x = np.asarray(pattern.nodes, dtype=float)
    dist = np.linalg.norm(x[:, None] - x[None], axis=-1)
    cov = chi ** 2 * np.exp(-dist / length)
    L = np.linalg.cholesky(cov + 1e-12 * max(chi ** 2, 1e-30) * np.eye(len(x)))
    d = L @ rng.standard_normal((len(x), 3))
    out = replace(pattern, nodes=x + d, name=pattern.name + "_perturbed")
    out.validate()
    return out


def _build(design: dict):
    from origami_mj.patterns import miura_ori

    pattern = miura_ori(design["rows"], design["cols"], a=design["a"], b=design["b"],
                        sector_angle=math.radians(design["sector_deg"]),
                        fold_angle=math.radians(design["fold_deg"]))
    rng = np.random.default_rng(design["design_seed"])
    kw = {}
    if design["mass"] == "random":
        kw["node_mass"] = rng.uniform(*MASS_RANGE, pattern.n_nodes)
    elif design["mass"] != "base":
        raise ValueError(f"mass={design['mass']!r} is invalid: must be 'base' or 'random'")
    nfold = len(pattern.groups["fold"])
    if design["stiffness"] == "random":
        kw["crease_k"] = rng.uniform(*KB_RANGE, nfold) * 1e-3
    elif design["stiffness"] == "base":
        kw["crease_k"] = BASE_KB * 1e-3
    else:
        raise ValueError(f"stiffness={design['stiffness']!r} is invalid: must be 'base' or "
                         "'random'")
    if design["perturbation"]:
        p = design["perturbation"]
        pattern = perturb_vertices(pattern, rng, p["chi_fraction"] * design["a"],
                                   p["length_fraction"] * design["a"])
    return pattern, kw


def evaluate_design(design: dict) -> dict:
    """Build, train and score one design; never raises for a failed design.

    Returns {'key', 'id', 'study', 'design', 'mse', 'failed', 'diverged', 'error',
    'wall_seconds', ...}: ``mse`` is C.2's closed-loop MSE over the first 10 s of the
    closed loop (Eq. 5.17 per output, combined by the 2-norm; pattern and modulation
    tasks; ``mse_seconds`` says the window) or the combined test MSE (emulation);
    ``failed`` when the loop diverged or the design could not be built/settled (``error``
    then says why).
    """
    import origami_mj  # noqa: F401  (registers the plugin in a worker process)

    from .experiments import public, run_emulation, run_modulation, run_pattern

    t0 = time.perf_counter()
    rec = {"key": design_key(design), "id": design.get("id"), "study": design.get("study"),
           "design": design, "mse": None, "mse_per_output": None, "failed": True,
           "diverged": None, "error": None}
    try:
        pattern, kw = _build(design)
        opt = {**OPTIONAL, **{k: design[k] for k in OPTIONAL if k in design}}
        kw.update(preset=opt["preset"], sample_period=opt["sample_period"],
                  feedback_in_range=bool(opt["feedback_in_range"]))
        task = design["task"]
        if task == "emulation":
            out = run_emulation(pattern, seconds=design["train_seconds"],
                                seed=design["reservoir_seed"], taus=(0,),
                                feedback_fraction=design["feedback_fraction"],
                                ridge=opt["ridge"], **kw)
            rec["mse"] = out["results"]["tau=0"]["mse_test_combined"]
            rec["failed"] = not bool(np.isfinite(rec["mse"]))
        else:
            common = dict(seed=design["reservoir_seed"], train_seconds=design["train_seconds"],
                          washout=design["washout"], train=design["train"],
                          closed_seconds=design["closed_seconds"],
                          timestep=design["timestep"], ridge=opt["ridge"],
                          noise=opt["noise"], feedback_fraction=design["feedback_fraction"],
                          sensors=design["sensors"], **kw)
            if task == "modulation":
                out = run_modulation(pattern, rest_seconds=opt["rest_seconds"], **common)
                rec.update(input_creases=out["input_creases"],
                           envelope_corr_epsilon=out.get("envelope_corr_epsilon"))
            else:
                out = run_pattern(task, pattern, rest_seconds=opt["rest_seconds"], **common)
            rec.update(mse=out["mse"], mse_per_output=out["mse_per_output"],
                       mse_seconds=min(10.0, design["closed_seconds"]),
                       diverged=out["diverged"], failed=out["mse"] is None,
                       train_nmse=out["train"]["nmse_test"], recovered=out.get("recovered"),
                       feedback_creases=out["feedback_creases"])
        rec["sensors"] = public(out).get("sensors")
    except Exception as exc:  # a design that cannot be built or settled is a failed design
        rec["error"] = f"{type(exc).__name__}: {exc}"
    rec["wall_seconds"] = time.perf_counter() - t0
    return rec


# -- running --------------------------------------------------------------------------------
def load_results(path, repair: bool = False) -> dict:
    """{key: record} from a JSON-lines results file (missing file: empty), in file order.

    Every record is checked: its ``key``, ``design`` and ``failed`` fields, and the key
    must be its design's hash (:func:`design_key`), so a record cannot stand for another
    design. A bad line raises :class:`~origami_mj.run_folder.RunFolderError` naming it
    (``repair``: the bad lines are set aside in ``path.rejected``, the good ones kept). A
    torn last line (the study was killed while writing) is set aside, so appending goes
    on cleanly.
    """
    return {r["key"]: r for r in read_records(os.fspath(path), _result_problem,
                                              repair=repair)}


def _result_problem(r: dict):
    """What is wrong with one results record (None: nothing)."""
    for k, ok in (("key", lambda v: isinstance(v, str)), ("design", lambda v: isinstance(v, dict)),
                  ("failed", lambda v: isinstance(v, bool))):
        if k not in r:
            return f"lacks its {k!r} field"
        if not ok(r[k]):
            return f"has {k}={r[k]!r}, not a valid value"
    if r.get("mse") is not None and not finite_number(r["mse"]):
        return f"has mse={r['mse']!r}, not a finite number or null"
    if design_key(r["design"]) != r["key"]:
        return (f"has key={r['key']!r}, but its design hashes to {design_key(r['design'])!r} "
                "(edited, or not a design-study record)")
    return None


def _ray_results(designs, workers):
    import ray

    if not ray.is_initialized():
        ray.init(num_cpus=workers, include_dashboard=False, ignore_reinit_error=True,
                 log_to_driver=False)
    remote = ray.remote(evaluate_design)
    pending = [remote.remote(d) for d in designs]
    while pending:
        ready, pending = ray.wait(pending, num_returns=1)
        yield ray.get(ready[0])


def _results(designs, workers, backend):
    if backend == "serial" or (backend == "process" and workers == 1):
        for d in designs:
            yield evaluate_design(d)
    elif backend == "process":
        with ProcessPoolExecutor(max_workers=workers) as pool:
            futures = [pool.submit(evaluate_design, d) for d in designs]
            for fut in as_completed(futures):
                yield fut.result()
    elif backend == "ray":
        yield from _ray_results(designs, workers)
    else:
        raise ValueError(f"backend={backend!r} is invalid: must be 'process', 'ray' or 'serial'")


def run_study(designs, results_path, workers: int | None = None, backend: str = "process",
              progress: bool = True, repair: bool = False) -> list[dict]:
    """Evaluate every design not yet in ``results_path``; return all records in design order.

    Each finished design is appended to the JSON-lines file immediately (flushed and
    synced), so a killed study loses at most the designs in flight; a rerun with the same
    designs computes only the missing ones. ``workers``: processes (default: the local
    cores); ``backend``: 'process' (``concurrent.futures``), 'ray' (needs ``ray``) or
    'serial'. ``repair``: set the file's bad lines aside instead of stopping
    (:func:`load_results`).
    """
    from tqdm.auto import tqdm

    designs = list(designs)
    keys = [design_key(d) for d in designs]
    if len(set(keys)) != len(keys):
        raise ValueError("designs has duplicates: every design must differ")
    workers = (os.cpu_count() or 1) if workers is None else int(workers)
    if workers < 1:
        raise ValueError(f"workers={workers!r} is invalid: must be >= 1")
    if backend == "ray":
        import ray  # noqa: F401  (fail early, before any work, when Ray is missing)
    os.makedirs(os.path.dirname(os.path.abspath(results_path)), exist_ok=True)
    done = load_results(results_path, repair=repair)
    todo = [d for d, k in zip(designs, keys) if k not in done]
    with tqdm(total=len(designs), initial=len(designs) - len(todo), desc="designs",
              disable=not progress) as bar:
        for rec in _results(todo, workers, backend):
            append_line(results_path, json_text(rec))  # never half a record, never a NaN
            done[rec["key"]] = rec
            bar.update(1)
            bar.set_postfix_str(f"{rec['id']}: {rec['wall_seconds']:.1f} s")
    return [done[k] for k in keys]




def study_records(results) -> list[dict]:
    """The records of a results file (as :func:`load_results` reads it) or a list of them."""
    if isinstance(results, (str, os.PathLike)):
        return list(load_results(results).values())
    return list(results)


def summarize(results) -> dict:
    """Per study: designs, failures, MSE mean / std / min / median / max, the best design,
    wall time (median over the designs that did not fail; ``failed`` counts the others)."""
    recs = study_records(results)
    out = {}
    for study in sorted({r["study"] for r in recs}):
        rs = [r for r in recs if r["study"] == study]
        ok = [r for r in rs if not r["failed"] and r["mse"] is not None]
        m = np.array([r["mse"] for r in ok], dtype=float)
        w = np.array([r["wall_seconds"] for r in rs], dtype=float)
        best = min(ok, key=lambda r: r["mse"]) if ok else None
        out[study] = {
            "designs": len(rs), "failed": len(rs) - len(ok),
            "mse_mean": float(m.mean()) if len(m) else None,
            "mse_std": float(m.std()) if len(m) else None,
            "mse_min": float(m.min()) if len(m) else None,
            "mse_median": float(np.median(m)) if len(m) else None,
            "mse_max": float(m.max()) if len(m) else None,
            "best_id": best["id"] if best else None,
            "best_reservoir_seed": best["design"]["reservoir_seed"] if best else None,
            "wall_seconds_mean": float(w.mean()), "wall_seconds_total": float(w.sum())}
        tested = [r for r in rs if r.get("recovered") is not None]
        if tested:  # designs run from total rest (rest_seconds > 0)
            out[study]["recovered"] = sum(bool(r["recovered"]) for r in tested)
            out[study]["recovery_tested"] = len(tested)
    return out


# -- figures --------------------------------------------------------------------------------
