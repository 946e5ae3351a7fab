"""The origami against the untuned numpy ESN with as many states (the tuned ReservoirPy
ESN baseline is benchmarks/esn_baseline.py).

    .venv/bin/python benchmarks/esn_numpy_baseline.py --json            # ~6 min on one core
    .venv/bin/python benchmarks/esn_numpy_baseline.py --seeds 0 --tasks vanderpol

For each task (Table 5.2 emulation, and the three limit cycles of 5.3.2) and each seed,
:func:`origami_mj.reservoir.esn.compare_with_origami` runs the 9x9 origami reservoir
(appendix material, Table 5.1's base; emulation: Table 5.1 in SI, as ``run_emulation``)
and a numpy ESN with the same number of readout states on the same data, the same
split and the same readout (pseudo-inverse, training noise 1e-3). Emulation: test MSE per
target; limit cycles: C.2's closed-loop MSE over the first 10 s. One seed picks the
origami's feedback creases and the ESN's random weights. Each result is appended to
``benchmarks/results/esn_baseline.jsonl`` as it finishes; a rerun skips what is there.
"""

from __future__ import annotations

import argparse
import json
import os
import sys

import numpy as np
from tqdm import tqdm

import origami_mj  # noqa: F401  (registers the plugin)
from origami_mj.atomic import append_line
from origami_mj.reservoir.esn import compare_with_origami

HERE = os.path.dirname(os.path.abspath(__file__))
TASKS = ("emulation", "quadratic", "vanderpol", "lissajous")


def _median(values):
    v = [x for x in values if x is not None]
    return float(np.median(v)) if v else None


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--tasks", nargs="+", default=list(TASKS), choices=TASKS)
    p.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2, 3, 4])
    p.add_argument("--out", default=os.path.join(HERE, "results", "esn_baseline.jsonl"))
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    a = p.parse_args(argv)
    os.makedirs(os.path.dirname(a.out), exist_ok=True)
    done = {}
    if os.path.exists(a.out):
        with open(a.out) as f:
            for line in f:
                if line.strip():
                    r = json.loads(line)
                    done[(r["task"], r["seed"])] = r
    todo = [(t, s) for t in a.tasks for s in a.seeds if (t, s) not in done]
    for task, seed in tqdm(todo, desc="origami vs ESN", disable=not todo):
        c = compare_with_origami(task, seed=seed)
        rec = {"task": task, "seed": seed, "n_states": c["n_states"], "mse": c["mse"],
               "origami_wall_seconds": c["origami"]["wall_seconds"],
               "esn_wall_seconds": c["esn"].get("wall_seconds")}
        append_line(a.out, json.dumps(rec))
        done[(task, seed)] = rec
    summary = {}
    for task in a.tasks:
        recs = [done[(task, s)] for s in a.seeds]
        if task == "emulation":
            names = recs[0]["mse"]["origami"].keys()
            summary[task] = {n: {side: _median([r["mse"][side][n] for r in recs])
                                 for side in ("origami", "esn")} for n in names}
        else:
            summary[task] = {side: _median([r["mse"][side] for r in recs])
                             for side in ("origami", "esn")}
            summary[task]["origami_wins"] = sum(
                r["mse"]["origami"] is not None and (r["mse"]["esn"] is None
                                                     or r["mse"]["origami"] < r["mse"]["esn"])
                for r in recs)
        summary[task]["seeds"] = list(a.seeds)
        summary[task]["n_states"] = recs[0]["n_states"]
    if a.json:
        json.dump(summary, sys.stdout, indent=2)
        print()
    else:
        for task, s in summary.items():
            print(task, s)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
