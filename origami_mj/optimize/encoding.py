"""Design vector <-> reservoir design: what the optimiser searches, in the text's ranges.

The optimiser (CMA-ES, :mod:`.runner`) sees a vector ``x`` in the unit box [0, 1]^D; this
module maps it to a JSON design (SI units) and back. Every coordinate is a linear (or,
for the scale parameters, logarithmic) map of one range:

====================  =======================  ===========================================
gene                  range                    source
====================  =======================  ===========================================
a / b                 1 - 3                    Fig. 5.9's crease-length ratios (a = 16 mm)
sector angle gamma    30 - 75 deg              Fig. 5.9
fold angle            50 - 70 deg              Fig. 5.9's three fold angles, as a range
k_b (all folds)       0.005 - 0.5, log         Table 5.4 (appendix units, x 1e-3 SI)
nodal mass            1 - 50 g, log            Table 5.4
feedback fraction     0.2 - 0.5                Fig. 5.10
W_fb scale / group    0.5 - 1.5                x C.2's rule weight (1 = C.2)
sensors               < 0.5: all folds         Fig. 5.10's N_s = N and N_s = N_a
                      >= 0.5: actuated only
crease scores         one per fold, 0 - 1      feedback crease placement (below)
====================  =======================  ===========================================

Crease placement is discrete (which folds drive feedback group 0 and group 1); it is
relaxed to one continuous *score* per fold crease: the n_fb / 2 folds with the highest
scores form group 0 and the n_fb / 2 with the lowest group 1 (n_fb = ceil(fraction N)
as :class:`~origami_mj.reservoir.OrigamiReservoir` counts it). A small Gaussian step of
CMA-ES then moves one crease across a rank boundary at a time, i.e. a local swap
move, and every vector decodes to a valid, balanced placement (no penalty, no repair).
Scores near the middle mean "not a feedback crease". For the modulation task the input
creases (15 %, C.2) are drawn once by ``input_seed`` and excluded from the ranking.
Uniform material (one k_b, one mass) rather than one per crease keeps the dimension at
N + 9: per-crease material would double it for ~300 evaluations.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["GENES", "base_vector", "decode", "n_genes", "protocol", "study_design"]

# name, lo, hi, log-scaled
GENES = (("ab_ratio", 1.0, 3.0, False), ("sector_deg", 30.0, 75.0, False),
         ("fold_deg", 50.0, 70.0, False), ("crease_kb", 0.005, 0.5, True),
         ("node_mass", 1e-3, 50e-3, True), ("feedback_fraction", 0.2, 0.5, False),
         ("feedback_scale0", 0.5, 1.5, False), ("feedback_scale1", 0.5, 1.5, False),
         ("sensors", 0.0, 1.0, False))
A = 0.016                  # m, the Table 5.1 long crease length (fixed: sets the size)
INPUT_FRACTION = 0.15      # C.2's input creases (modulation)
# the text's base design (Table 5.1 geometry, Table 5.4 base material, C.2's weight)
BASE = {"ab_ratio": 1.6, "sector_deg": 50.0, "fold_deg": 60.0, "crease_kb": 0.2525,
        "node_mass": 0.01, "feedback_fraction": 0.30, "feedback_scale0": 1.0,
        "feedback_scale1": 1.0, "sensors": 0.25}


def protocol(task: str, smoke: bool = False) -> dict:
    """Sheet size and training protocol of one evaluation (5.3.2 / C.2; ``smoke``: a 5x5
    sheet with 30 s of training, for tests)."""
    if smoke:
        return {"rows": 5, "cols": 5, "train_seconds": 30.0, "washout": 5.0, "train": 20.0,
                "closed_seconds": 10.0}
    if task == "modulation":
        return {"rows": 9, "cols": 9, "train_seconds": 500.0, "washout": 30.0, "train": None,
                "closed_seconds": 20.0}
    return {"rows": 9, "cols": 9, "train_seconds": 100.0, "washout": 15.0, "train": 51.0,
            "closed_seconds": 20.0}


def _folds(rows: int, cols: int) -> np.ndarray:
    from origami_mj.patterns import miura_ori

    return np.asarray(miura_ori(rows, cols).groups["fold"], dtype=int)


def n_genes(rows: int, cols: int) -> int:
    """D: the continuous genes plus one score per fold crease."""
    return len(GENES) + len(_folds(rows, cols))


def to_unit(genes, name: str, value: float) -> float:
    """The unit-box coordinate of ``value`` of gene ``name`` in ``genes`` ((name, lo, hi,
    log) rows)."""
    _, lo, hi, log = next(g for g in genes if g[0] == name)
    if log:
        return (math.log(value) - math.log(lo)) / (math.log(hi) - math.log(lo))
    return (value - lo) / (hi - lo)


def from_unit(genes, x) -> dict:
    """{name: value} of the unit-box coordinates ``x`` (clipped to [0, 1]) of ``genes``."""
    v = {}
    for (name, lo, hi, log), u in zip(genes, np.clip(np.asarray(x, dtype=float), 0.0, 1.0)):
        v[name] = float(math.exp(math.log(lo) + u * (math.log(hi) - math.log(lo))) if log
                        else lo + u * (hi - lo))
    return v


def check_vector(x, dim: int, what: str = "") -> np.ndarray:
    """``x`` as a float array of shape (dim,), finite (ValueError otherwise)."""
    x = np.asarray(x, dtype=float)
    if x.shape != (dim,):
        raise ValueError(f"x has shape {x.shape}: must be ({dim},){what}")
    if not np.all(np.isfinite(x)):
        raise ValueError("x is invalid: must be finite")
    return x


def base_vector(rows: int, cols: int) -> np.ndarray:
    """The text's base design with every crease score at 0.5 (no placement preferred)."""
    x = np.full(n_genes(rows, cols), 0.5)
    x[:len(GENES)] = [to_unit(GENES, g[0], BASE[g[0]]) for g in GENES]
    return x


def decode(x, task: str, smoke: bool = False, input_seed: int = 0) -> dict:
    """The JSON design (SI units) of the unit-box vector ``x`` (clipped to [0, 1])."""
    p = protocol(task, smoke)
    folds = _folds(p["rows"], p["cols"])
    x = np.clip(check_vector(x, len(GENES) + len(folds),
                             f" for a {p['rows']}x{p['cols']} sheet"), 0.0, 1.0)
    v = from_unit(GENES, x)
    scores = x[len(GENES):]
    inputs = []
    pool = np.arange(len(folds))
    if task == "modulation":
        n_in = math.ceil(INPUT_FRACTION * len(folds))
        pick = np.random.default_rng(input_seed).permutation(len(folds))[:n_in]
        inputs = sorted(folds[pick].tolist())
        pool = np.setdiff1d(pool, pick)
    per = max(1, math.ceil(v["feedback_fraction"] * len(folds)) // 2)
    order = pool[np.argsort(-scores[pool], kind="stable")]  # highest score first
    group0, group1 = order[:per], order[::-1][:per]
    design = {"task": task, **p, "a": A, "b": A / v["ab_ratio"],
              "sector_deg": v["sector_deg"], "fold_deg": v["fold_deg"],
              "crease_kb": v["crease_kb"], "node_mass": v["node_mass"],
              "feedback_fraction": v["feedback_fraction"],
              "feedback_scale": [v["feedback_scale0"], v["feedback_scale1"]],
              "sensors": "all" if v["sensors"] < 0.5 else "actuated",
              "feedback_creases": [sorted(folds[group0].tolist()),
                                   sorted(folds[group1].tolist())],
              "input_creases": inputs}
    return design


def study_design(task: str, reservoir_seed: int, smoke: bool = False) -> dict:
    """A design of the 72-design feedback studies (:mod:`origami_mj.reservoir.studies`:
    the base sheet and material, ``reservoir_seed``'s random feedback creases) in
    :func:`decode`'s format, so both can be scored under the same training-noise seeds.
    Modulation: the seed also drew the 15 % input creases (as ``run_modulation`` does)."""
    from origami_mj.patterns import miura_ori
    from origami_mj.reservoir import OrigamiReservoir

    d = decode(base_vector(*[protocol(task, smoke)[k] for k in ("rows", "cols")]), task,
               smoke)
    inputs = 0.15 if task == "modulation" else 0.0
    res = OrigamiReservoir(miura_ori(d["rows"], d["cols"]), n_feedback=2,
                           seed=reservoir_seed, input_fraction=inputs, material="appendix",
                           timestep=0.002)
    d["feedback_creases"] = [g.tolist() for g in res.feedback_creases]
    if task == "modulation":
        d["input_creases"] = np.asarray(res.input_creases).tolist()
    return d
