"""One evaluation of the design optimiser: build the decoded design, train it, score it.

:func:`evaluate` takes a design from :func:`.encoding.decode` and runs the text's protocol
through :func:`~origami_mj.reservoir.experiments.run_pattern` (quadratic, Van der Pol,
Lissajous: 100 s of teacher forcing with the 1e-3 rad training noise, washout 15 s, fit
51 s, closed loop) or ``run_modulation`` (C.2: 500 s, washout 30 s, fit to 2/3); the score
is C.2's closed-loop MSE over the first 10 s (Eq. 5.17 per output, 2-norm combined), the
number the 72-design random studies report. It never raises for a bad design: a design
that diverges or cannot be settled is a failed evaluation with ``fitness`` =
:data:`FAILED_FITNESS`.

The robust objective (``robust``, pattern tasks; ``origami-mj optimize --robust``) also
runs, on the same trained readout, the failure test (10 s of every sensor and feedback
signal at zero, continuing from the end of the scored closed loop, then
``failure_after`` s; skipped when 0) and the closed loop from total rest for
``rest_seconds`` (:func:`~origami_mj.reservoir.robustness.long_run`: every window of five
target periods from the recovery on within 20 % of the target's amplitudes and period,
and the last two windows on it). The 10 s MSE alone rewards designs whose cycle has a
small basin (docs/lab-log.md). Rule: a design that fails either check keeps its MSE in the
log but is ``rejected`` and its fitness is log10(MSE) + :data:`ROBUST_PENALTY` (3
decades: a rejected 1e-6 ranks with a robust 1e-3, below the random designs' median
~5e-5, yet rejected designs still rank among themselves), capped at FAILED_FITNESS.
"""

from __future__ import annotations

import math
import time

import numpy as np

__all__ = ["FAILED_FITNESS", "ROBUST_DEFAULTS", "ROBUST_PENALTY", "evaluate",
           "evaluate_steps", "fitness", "reservoir_args", "train_design", "train_design_steps"]

#: the minimised value of a failed design: log10 of an MSE of 100, above any closed loop
#: that stays near the cycle (targets of amplitude ~2-4), so CMA-ES ranks it last
FAILED_FITNESS = 2.0
#: decades added to log10(MSE) of a design that fails the robust objective's checks
ROBUST_PENALTY = 3.0
#: the robust objective's checks: closed loop from rest (s), failure test's after phase
#: (s, 0: no failure test), tolerance on amplitude and period (relative)
ROBUST_DEFAULTS = {"rest_seconds": 70.0, "failure_after": 30.0, "tol": 0.2}


def fitness(mse, rejected: bool = False) -> float:
    """log10(MSE): CMA-ES ranks candidates, and the MSEs span decades (1e-8 - 1);
    + :data:`ROBUST_PENALTY` when ``rejected`` by the robust checks."""
    if mse is None or not np.isfinite(mse) or mse <= 0:
        return FAILED_FITNESS
    return min(math.log10(mse) + (ROBUST_PENALTY if rejected else 0.0), FAILED_FITNESS)


def evaluate(design: dict, seed: int = 0, robust: dict | None = None) -> dict:
    """Score one design; returns {'mse', 'fitness', 'failed', 'diverged', 'error',
    'train_nmse', 'wall_seconds', ...}. ``seed`` seeds the readout's training noise.
    ``robust`` (keys of :data:`ROBUST_DEFAULTS`): also run the robustness checks (module
    docstring); the record gets ``robust`` (their summaries) and ``rejected``.

    BLAS runs on one thread here: the readout's least squares then gives the same bits
    in the driver, a forked worker and a Ray worker (Ray sets OMP_NUM_THREADS=1; a
    2-thread pseudo-inverse differed in the 10th digit), and parallel evaluations do
    not oversubscribe the cores.
    """
    from threadpoolctl import threadpool_limits

    from origami_mj.simulation.rollouts import run_steps

    with threadpool_limits(limits=1):
        return run_steps(evaluate_steps(design, seed, robust))


def reservoir_args(design: dict):
    """(pattern, keyword arguments of run_pattern / OrigamiReservoir) of a decoded design:
    the Miura sheet, its creases, material and feedback scale (appendix material, 2 ms)."""
    from origami_mj.patterns import miura_ori

    pattern = miura_ori(design["rows"], design["cols"], a=design["a"], b=design["b"],
                        sector_angle=math.radians(design["sector_deg"]),
                        fold_angle=math.radians(design["fold_deg"]))
    kw = dict(timestep=0.002, crease_k=design["crease_kb"] * 1e-3,
              node_mass=design["node_mass"], feedback_creases=design["feedback_creases"],
              feedback_scale=design["feedback_scale"])
    return pattern, kw


def robust_checks(res, task: str, robust: dict) -> dict:
    """The robust objective's checks on the trained reservoir ``res`` (left at the end of
    the scored closed loop): {'failure': failure_test summary + 'survived' (absent when
    ``failure_after`` is 0), 'from_rest': long_run summary + 'recovered', 'passed'}."""
    from origami_mj.reservoir.robustness import failure_test, long_run
    from origami_mj.simulation.simulator import DivergenceError

    r = {**ROBUST_DEFAULTS, **robust}
    out, ok = {}, True
    if r["failure_after"] > 0:
        try:
            f = failure_test(res, 0.0, 10.0, r["failure_after"], sensors="all", task=task,
                             tol=r["tol"]).summary()
            out["failure"] = {**f, "survived": bool(f.get("recovered"))}
        except DivergenceError as exc:
            out["failure"] = {"diverged": str(exc), "survived": False}
        ok = out["failure"]["survived"]
    try:
        run = long_run(res, r["rest_seconds"], task, tol=r["tol"])
        out["from_rest"] = {**run.summary(), "recovered": bool(run.stays_on_cycle)}
    except DivergenceError as exc:
        out["from_rest"] = {"diverged": str(exc), "recovered": False}
    out["passed"] = bool(ok and out["from_rest"]["recovered"])
    return out


def train_design(design: dict, seed: int, keep_reservoir: bool = False) -> dict:
    """The text's protocol on a decoded ``design``, exactly as :func:`evaluate` scores it
    (training noise 1e-3 rad seeded by ``seed``, the scored closed loop): the output of
    :func:`~origami_mj.reservoir.experiments.run_pattern` or ``run_modulation``;
    ``keep_reservoir``: with the trained reservoir as ``out['_reservoir']``, left at the
    end of the scored closed loop (the robustness checks run on that readout). The
    caller sets BLAS's threads (one, for :func:`evaluate`'s bits)."""
    from origami_mj.simulation.rollouts import run_steps

    return run_steps(train_design_steps(design, seed, keep_reservoir))


def train_design_steps(design: dict, seed: int, keep_reservoir: bool = False):
    """:func:`train_design` as a generator of teacher-forcing requests."""
    import origami_mj  # noqa: F401  (registers the plugin in a worker process)
    from origami_mj.reservoir.experiments import run_modulation_steps, run_pattern_steps

    pattern, kw = reservoir_args(design)
    common = dict(seed=seed, train_seconds=design["train_seconds"],
                  washout=design["washout"], train=design["train"],
                  closed_seconds=design["closed_seconds"], noise=1e-3,
                  sensors=design["sensors"], keep_reservoir=keep_reservoir, **kw)
    if design["task"] == "modulation":
        return (yield from run_modulation_steps(
            pattern, input_creases=design["input_creases"], rest_seconds=0.0, **common))
    return (yield from run_pattern_steps(design["task"], pattern, rest_seconds=0.0,
                                         **common))


def evaluate_steps(design: dict, seed: int = 0, robust: dict | None = None):
    """:func:`evaluate` as a generator of teacher-forcing requests (see
    :func:`~origami_mj.reservoir.experiments.run_pattern_steps`), returning the record:
    :mod:`.shared_teacher_forcing` steps many designs' teacher forcing together. The caller sets BLAS's
    threads (:func:`evaluate` runs it on one)."""
    t0 = time.perf_counter()
    rec = {"mse": None, "mse_per_output": None, "failed": True, "diverged": None,
           "error": None}
    try:
        out = yield from train_design_steps(design, seed, keep_reservoir=robust is not None)
        if design["task"] == "modulation":
            rec["envelope_corr_epsilon"] = out.get("envelope_corr_epsilon")
        rec.update(mse=out["mse"], mse_per_output=out["mse_per_output"],
                   diverged=out["diverged"], failed=out["mse"] is None,
                   train_nmse=out["train"]["nmse_test"],
                   feedback_weights=out.get("feedback_weights"), sensors_used=out["sensors"])
        if robust is not None and rec["mse"] is not None:
            rec["rejected"] = True  # until the checks pass (an error in them rejects)
            rec["robust"] = robust_checks(out["_reservoir"], design["task"], robust)
            rec["rejected"] = not rec["robust"]["passed"]
    except Exception as exc:  # a design that cannot be built or settled is a failed design
        rec["error"] = f"{type(exc).__name__}: {exc}"
    rec["fitness"] = fitness(rec["mse"], rec.get("rejected", False))
    rec["wall_seconds"] = time.perf_counter() - t0
    return rec
