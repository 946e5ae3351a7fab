"""The systematic search for one driving module with both of Figure 4.2's actuation cycles.

Designs are drawn in :data:`SEARCH_RANGES` (:func:`sample_designs`), scored by
:func:`~origami_mj.mechanics.compliant.bidirectional.evaluate_design` on the fast grid
model (:func:`run_candidates`, each result appended to a JSON-lines file as it completes,
so a run resumes), and the best refined around (:func:`refine_candidates`);
:func:`bidirectional_search` runs the whole search that found
:data:`~origami_mj.mechanics.compliant.bidirectional.BIDIRECTIONAL_DESIGN`.
Units: lengths m, angles rad, stiffness N m/rad.
"""

from __future__ import annotations

import contextlib
import math

import numpy as np

from origami_mj.atomic import append_line

from ...patterns.pattern import require
from .bidirectional import PARTS, evaluate_design, part_defaults

__all__ = ["SEARCH_RANGES", "sample_designs", "run_candidates", "refine_candidates",
           "bidirectional_search"]

SEARCH_RANGES = {
    "k3_scale": (0.2, 5.0),
    "k2_frac": (0.0, 0.9),
    "l2_scale": (0.85, 1.15),
    "l3_scale": (0.85, 1.15),
    "dtheta02": (-0.15, 0.15),
}


def sample_designs(rng: np.random.Generator, n: int, ranges: dict | None = None,
                   around: dict | None = None, spread: float = 0.25,
                   geometry: bool = True, part_ranges: dict | None = None) -> list:
    """``n`` random designs: uniform in ``ranges`` (K3 log-uniform, K2 zero with p = 0.3),
    or, with ``around``, Gaussian perturbations of that design (sigma = ``spread`` x the
    range width, K3 by a log-normal factor), clipped to the ranges. ``geometry=False``
    keeps Table 4.1's links and angles. ``part_ranges`` {part: {key: (lo, hi)}} overrides
    the ranges of one part."""
    R0 = dict(SEARCH_RANGES, **(ranges or {}))
    out = []
    for _ in range(n):
        d = {}
        for part in PARTS:
            p = {}
            R = dict(R0, **(part_ranges or {}).get(part, {}))
            base = (around or {}).get(part, part_defaults()) if around else None
            for key, (lo, hi) in R.items():
                if not geometry and key in ("l2_scale", "l3_scale", "dtheta02"):
                    continue
                if key == "k3_scale":
                    if part == "tristable_outer":
                        continue
                    if base is None:
                        v = math.exp(rng.uniform(math.log(lo), math.log(hi)))
                    else:
                        v = base.get(key, 1.0) * math.exp(rng.normal(0, spread))
                elif base is None:
                    v = 0.0 if key == "k2_frac" and rng.random() < 0.3 else rng.uniform(lo, hi)
                else:
                    v = base.get(key, part_defaults()[key]) + rng.normal(0, spread * (hi - lo))
                p[key] = float(min(max(v, lo), hi))
            d[part] = p
        out.append(d)
    return out


def _eval_entry(args):
    cid, params, h = args
    r = evaluate_design(params, h)
    return dict({"id": cid, "params": params}, **r)


def run_candidates(candidates, path=None, h: float = 1e-4, progress: bool = False,
                   workers: int = 1, desc: str = "bidirectional search") -> list:
    """Evaluate ``candidates`` [(id, params), ...], appending each result as a JSON line
    to ``path`` and skipping ids already there (resume). Returns all results for the ids.
    ``workers`` <= 2 processes (1: serial)."""
    import json
    import os
    require(1 <= workers <= 2, "workers", workers, "1 or 2")
    done = {}
    if path is not None and os.path.exists(path):
        with open(path) as f:
            for line in f:
                line = line.strip()
                if line:
                    try:
                        r = json.loads(line)
                    except json.JSONDecodeError:
                        continue  # a line cut by an interrupted run
                    done[r["id"]] = r
    todo = [(cid, p, h) for cid, p in candidates if cid not in done]
    with contextlib.ExitStack() as stack:
        if workers == 1:
            it = map(_eval_entry, todo)
        else:
            import multiprocessing as mp
            pool = stack.enter_context(mp.get_context("spawn").Pool(workers))
            it = pool.imap(_eval_entry, todo, chunksize=8)
        if progress:
            from tqdm import tqdm
            it = tqdm(it, total=len(todo), desc=desc)
        for r in it:
            done[r["id"]] = r
            if path is not None:
                append_line(path, json.dumps(r))  # whole records only
    return [done[cid] for cid, _ in candidates]


def refine_candidates(results, rng: np.random.Generator, n_refine: int, n_seeds: int,
                      spread: float, prefix: str, geometry: bool = True,
                      part_ranges: dict | None = None) -> list:
    """[(id, params), ...]: ``n_refine`` perturbations (:func:`sample_designs` ``around``)
    of the ``n_seeds`` highest-scoring valid ``results``, ids '<prefix><k>'."""
    ok = sorted((r for r in results if r.get("valid")), key=lambda r: -r["score"])[:n_seeds]
    if not ok or n_refine <= 0:
        return []
    per = max(1, n_refine // len(ok))
    cands = []
    for s in ok:
        for p in sample_designs(rng, per, around=s["params"], spread=spread, geometry=geometry,
                                part_ranges=part_ranges):
            cands.append((f"{prefix}{len(cands)}", p))
    return cands


def bidirectional_search(n_coarse: int = 2000, n_refine: int = 1000, n_seeds: int = 10,
                         seed: int = 0, path=None, h: float = 1e-4, geometry: bool = True,
                         progress: bool = False, workers: int = 1, rounds: int = 2,
                         spread: float = 0.15, part_ranges: dict | None = None) -> dict:
    """Coarse random search + refinement around the best near-misses (seeded, resumable).

    Stage 0: ``n_coarse`` designs from :func:`sample_designs`. Each refinement round
    perturbs the ``n_seeds`` highest-scoring designs so far (``n_refine`` designs in all,
    ``spread`` shrinking by half per round). Ids ('c<k>', 'r<round>_<k>') and the
    candidates are fixed by ``seed``, so a run with the same arguments resumes from the
    JSON lines in ``path``. Returns {'results', 'found' (bidirectional and Figure 4.2),
    'bidirectional' (a forward and a backward cycle), 'patterns' (counts), 'best'}.
    """
    from collections import Counter
    rng = np.random.default_rng(seed)
    coarse = [(f"c{k}", p) for k, p in enumerate(sample_designs(
        rng, n_coarse, geometry=geometry, part_ranges=part_ranges))]
    results = run_candidates(coarse, path, h, progress, workers, "coarse")
    for rd in range(rounds):
        cands = refine_candidates(results, rng, n_refine // rounds, n_seeds, spread / 2 ** rd,
                                  f"r{rd}_", geometry, part_ranges)
        if not cands:
            break
        results = results + run_candidates(cands, path, h, progress, workers, f"refine {rd}")
    valid = [r for r in results if r.get("valid")]
    pats = Counter(r["pattern"] for r in valid)
    found = [r for r in valid if r["bidirectional"] and r["figure_4_2"]]
    bidir = [r for r in valid if r["bidirectional"]]
    best = max(valid, key=lambda r: r["score"]) if valid else None
    return {"results": results, "n_valid": len(valid), "found": found, "bidirectional": bidir,
            "patterns": dict(pats.most_common()), "best": best}


#: ONE design with both cycles (:func:`bidirectional_search`, seed 0, coarse candidate
#: 'c187', parameters rounded to 4 decimals), :func:`design_module` parameters. Differs
#: from Table 4.1 by: K3 of the inner mechanisms x 0.53 and of Segment II x 0.30 (so
#: Segment I yields first on stretching and Segment II's snap-through forces sit inside
#: Segment I's); K2 of Segment II 0.60 K2c (1.1e-3 N m/rad, tilting its wells: the
#: extended one shallower, which gives the compressing jump g -> h) and of the outer
#: 0.12 K2c; l2 x 1.08/1.09/0.86, l3 x 0.86/0.90/0.90 and theta02 shifted by
#: -0.088/-0.012/+0.037 rad (outer/inner/Segment II). Its four jumps have Figure 4.2's
#: segment directions but l_t(c) < l_t(h) (see the module docstring: Figure 4.2's
#: l_t(h) < l_t(c) is not reachable quasi-statically).
