"""Chapter 4: systematic search for ONE bidirectional compliant driving module.

    python examples/compliant_design_search.py [--out out/mechanics/design_search.jsonl]
        [--coarse 2000] [--refine 1000] [--seed 0] [--wide | --targeted] [--json] [--smoke]

Runs :func:`origami_mj.mechanics.compliant.bidirectional_search` (grid quasi-static
model :class:`GridModulePath`, ~30-60 ms per design): a seeded coarse random search over
K3 scales, K2 (fractions of each mechanism's K2c), link scales l2, l3 and theta02 offsets
near Table 4.1 (``--wide``: wider geometry; ``--targeted``: the geometry region where
:func:`interleave_bound` > 0), then refinement around the best near-misses. Each
design's result is appended to the JSON-lines file (a rerun with the same arguments
resumes). Prints the jump-pattern counts, the number of bidirectional designs (a forward
and a backward reversal cycle), of Figure 4.2 designs (four jumps in Figure 4.2's order)
and the best design; ``--json`` prints that summary as JSON. ``--smoke``: 20 designs, no
refinement, into a temporary file.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))

from origami_mj.mechanics.compliant import bidirectional_search

WIDE = {"k3_scale": (0.1, 10.0), "k2_frac": (0.0, 0.9), "l2_scale": (0.5, 1.5),
        "l3_scale": (0.7, 1.3), "dtheta02": (-0.4, 0.4)}
TARGETED = {"tristable_inner": {"l2_scale": (0.4, 0.8), "k3_scale": (0.05, 5.0)},
            "bistable": {"l2_scale": (1.1, 1.6), "dtheta02": (-0.5, 0.0),
                         "k3_scale": (0.05, 5.0)},
            "tristable_outer": {"l2_scale": (0.5, 1.2)}}


def _brief(r):
    if r is None:
        return None
    keys = ("id", "params", "pattern", "figure_4_2", "bidirectional", "interleave_margin",
            "interleave_bound", "stretch_jumps", "compress_jumps", "cycles", "score")
    return {k: r.get(k) for k in keys}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="out/mechanics/design_search.jsonl")
    ap.add_argument("--coarse", type=int, default=2000)
    ap.add_argument("--refine", type=int, default=1000)
    ap.add_argument("--seeds", type=int, default=10, help="near-misses refined per round")
    ap.add_argument("--seed", type=int, default=0)
    g = ap.add_mutually_exclusive_group()
    g.add_argument("--wide", action="store_true")
    g.add_argument("--targeted", action="store_true")
    ap.add_argument("--workers", type=int, default=1, choices=(1, 2))
    ap.add_argument("--json", action="store_true", help="print the summary as JSON")
    ap.add_argument("--smoke", action="store_true", help="20 designs, no refinement")
    a = ap.parse_args(argv)
    path = a.out
    if a.smoke:
        a.coarse, a.refine = 20, 0
        path = os.path.join(tempfile.mkdtemp(), "smoke.jsonl")
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    import origami_mj.mechanics.compliant as C
    saved = dict(C.SEARCH_RANGES)
    if a.wide:
        C.SEARCH_RANGES.update(WIDE)
    t = time.process_time()
    try:
        res = bidirectional_search(n_coarse=a.coarse, n_refine=a.refine, n_seeds=a.seeds,
                                   seed=a.seed, path=path, progress=not a.json,
                                   workers=a.workers,
                                   part_ranges=TARGETED if a.targeted else None)
    finally:
        C.SEARCH_RANGES.clear()
        C.SEARCH_RANGES.update(saved)
    margins = [r["interleave_margin"] for r in res["results"]
               if r.get("valid") and r["bidirectional"] and r["interleave_margin"] is not None]
    summary = {"path": path, "designs": len(res["results"]), "valid": res["n_valid"],
               "cpu_seconds": time.process_time() - t, "patterns": res["patterns"],
               "bidirectional": len(res["bidirectional"]), "figure_4_2": len(res["found"]),
               "max_interleave_margin_bidirectional": max(margins) if margins else None,
               "best": _brief(res["best"])}
    if a.json:
        print(json.dumps(summary, indent=1))
    else:
        print(f"{summary['designs']} designs ({summary['valid']} valid) -> {path}")
        for p, n in list(res["patterns"].items())[:12]:
            print(f"  {n:5d}  {p}")
        print(f"bidirectional (forward + backward cycle): {summary['bidirectional']}; "
              f"Figure 4.2 (four jumps in order) and bidirectional: {summary['figure_4_2']}")
        b = res["best"]
        if b:
            print(f"best {b['id']}: {b['pattern']} cycles "
                  + ", ".join(f"{c[0]} {c[1] * 1e3:.1f} mm" for c in b["cycles"])
                  + f"; interleave margin {b.get('interleave_margin')}")
    return summary


if __name__ == "__main__":
    main()
