"""One evaluation of the design optimiser: build the decoded design, train it, score it.

:func:`evaluate` takes a design from :func:`.encoding.decode` and runs the text's protocol
through :func:`~origami_mj.reservoir.experiments.run_pattern` (quadratic, Van der Pol,
Lissajous: 100 s of teacher forcing with the 1e-3 rad training noise, washout 15 s, fit
51 s, closed loop) or ``run_modulation`` (C.2: 500 s, washout 30 s, fit to 2/3); the score
is C.2's closed-loop MSE over the first 10 s (Eq. 5.17 per output, 2-norm combined), the
number the 72-design random studies report. It never raises for a bad design: a design
that diverges or cannot be settled is a failed evaluation with ``fitness`` =
:data:`FAILED_FITNESS`.
"""

from __future__ import annotations

import math
import time

import numpy as np

__all__ = ["FAILED_FITNESS", "evaluate", "fitness", "reservoir_args"]

#: the minimised value of a failed design: log10 of an MSE of 100, above any closed loop
#: that stays near the cycle (targets of amplitude ~2-4), so CMA-ES ranks it last
FAILED_FITNESS = 2.0


def fitness(mse) -> float:
    """log10(MSE): CMA-ES ranks candidates, and the MSEs span decades (1e-8 - 1)."""
    if mse is None or not np.isfinite(mse) or mse <= 0:
        return FAILED_FITNESS
    return min(math.log10(mse), FAILED_FITNESS)


def evaluate(design: dict, seed: int = 0) -> dict:
    """Score one design; returns {'mse', 'fitness', 'failed', 'diverged', 'error',
    'train_nmse', 'wall_seconds', ...}. ``seed`` seeds the readout's training noise.

    BLAS runs on one thread here: the readout's least squares then gives the same bits
    in the driver, a forked worker and a Ray worker (Ray sets OMP_NUM_THREADS=1; a
    2-thread pseudo-inverse differed in the 10th digit), and parallel evaluations do
    not oversubscribe the cores.
    """
    from threadpoolctl import threadpool_limits

    with threadpool_limits(limits=1):
        return _evaluate(design, seed)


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


def _evaluate(design: dict, seed: int) -> dict:
    import origami_mj  # noqa: F401  (registers the plugin in a worker process)
    from origami_mj.reservoir.experiments import run_modulation, run_pattern

    t0 = time.perf_counter()
    rec = {"mse": None, "mse_per_output": None, "failed": True, "diverged": None,
           "error": None}
    try:
        pattern, kw = reservoir_args(design)
        common = dict(seed=seed, train_seconds=design["train_seconds"],
                      washout=design["washout"], train=design["train"],
                      closed_seconds=design["closed_seconds"], noise=1e-3,
                      sensors=design["sensors"], **kw)
        if design["task"] == "modulation":
            out = run_modulation(pattern, input_creases=design["input_creases"],
                                 rest_seconds=0.0, **common)
            rec["envelope_corr_epsilon"] = out.get("envelope_corr_epsilon")
        else:
            out = run_pattern(design["task"], pattern, rest_seconds=0.0, **common)
        rec.update(mse=out["mse"], mse_per_output=out["mse_per_output"],
                   diverged=out["diverged"], failed=out["mse"] is None,
                   train_nmse=out["train"]["nmse_test"],
                   feedback_weights=out.get("feedback_weights"), sensors_used=out["sensors"])
    except Exception as exc:  # a design that cannot be built or settled is a failed design
        rec["error"] = f"{type(exc).__name__}: {exc}"
    rec["fitness"] = fitness(rec["mse"])
    rec["wall_seconds"] = time.perf_counter() - t0
    return rec
