"""The fair ESN baseline: ReservoirPy, tuned by CMA-ES with the origami optimiser's budget.

    .venv/bin/python benchmarks/esn_baseline.py --json                  # ~20 CPU min, resumable
    .venv/bin/python benchmarks/esn_baseline.py --tasks modulation --workers 4 --json
    .venv/bin/python benchmarks/esn_baseline.py --smoke --json          # seconds, to /tmp

Per task (quadratic, Van der Pol, Lissajous, output modulation), with 112 units (the 9x9
sheet's sensor creases) and the origami's protocol (:func:`~origami_mj.reservoir.
esn_reservoirpy.rpy_pattern`: same targets, splits, 1e-3 training noise, teacher forcing
then closed loop, ``combined_mse`` over the first 10 s of a 20 s loop):

1. the untuned ESN (the numpy baseline's hand-picked settings: spectral radius 0.9, leak
   0.1, feedback scaling 0.5, bias 0.2, ridge 1e-8) on weight seeds ``--seeds``;
2. CMA-ES searches (:func:`~origami_mj.reservoir.esn_search.tune`) of ``--budget`` runs
   (300, the design optimiser's per-task budget), each setting appended to
   ``OUT/<task>/search.jsonl`` as it finishes: 300 settings each on one weight seed
   (``--esn-seed`` 100, not among ``--seeds``), and (``search_k5.jsonl``) 60 settings each
   scored by the median over 5 weight seeds (100-104), which prefers settings that hold on
   most networks;
3. each search's best setting ("tuned", "tuned_k5") on the weight seeds ``--seeds``.

Results go to ``OUT/<task>/seeds.jsonl`` as each finishes; a rerun skips what is there
(and resumes the search). The summary sets them beside the origami's 72 random designs
(``benchmarks/results/study_feedback*``, docs/lab-log.md "Reservoir feedback-crease designs"),
printed and written to ``OUT/summary.json``.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import sys

import numpy as np
from tqdm import tqdm

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, ".."))
TASKS = ("quadratic", "vanderpol", "lissajous", "modulation")
ORIGAMI = {"quadratic": "study_feedback", "vanderpol": "study_feedback_vanderpol",
           "lissajous": "study_feedback_lissajous", "modulation": "study_feedback_modulation"}
SMOKE = dict(train_seconds=30.0, washout=5.0, train=20.0, closed_seconds=5.0,
             mse_seconds=5.0, n_reservoir=20)


def _load(path) -> dict:
    out = {}
    if os.path.exists(path):
        with open(path) as f:
            for line in f:
                try:
                    r = json.loads(line)
                except json.JSONDecodeError:
                    continue
                out[r["key"]] = r
    return out


def _key(config, seed, params) -> str:
    return hashlib.sha1(json.dumps([config, seed, params], sort_keys=True).encode()).hexdigest()[:16]


def _stats(recs) -> dict:
    m = [r["mse"] for r in recs if r["mse"] is not None]
    return {"median": float(np.median(m)) if m else None, "best": min(m) if m else None,
            "worst": max(m) if m else None, "diverged": sum(r["mse"] is None for r in recs),
            "seeds": [r["seed"] for r in recs], "mse": [r["mse"] for r in recs]}


def _origami(task) -> dict | None:
    from origami_mj.reservoir.studies import summarize

    path = os.path.join(HERE, "results", ORIGAMI[task], "results.jsonl")
    if not os.path.exists(path):
        return None
    s = summarize(path)["feedback"]
    return {"best": s["mse_min"], "median": s["mse_median"], "designs": s["designs"],
            "best_id": s["best_id"]}


def _verdict(o, e) -> str | None:
    if o is None or e is None:
        return None
    return "origami" if o < e else "esn"


def _e(v) -> str:
    return "diverged" if v is None else f"{v:.1e}".replace("e-0", "e-")


def _bmw(st) -> str:
    return f"{_e(st['best'])} / {_e(st['median'])} / {_e(st['worst'])}"


def markdown(summary) -> str:
    """The lab log's tables (docs/lab-log.md): per task the origami's 72 designs and the ESN's seeds, then
    the settings each search found."""
    tuned = [k for k in ("tuned", "tuned_k5") if any(k in s for s in summary["tasks"].values())]
    head = {}
    for k in tuned:
        se = next(s[k.replace("tuned", "search")] for s in summary["tasks"].values() if k in s)
        n = len(se["weight_seeds"])
        head[k] = f"tuned on {n} seed{'s' if n > 1 else ''} ({se['settings']} settings)"
    rows = ["| task | origami: best / median of 72 | untuned ESN: best / median / worst | "
            + " | ".join(f"{head[k]}: best / median / worst" for k in tuned) + " |",
            "|---|---|---|" + "---|" * len(tuned)]
    for task, s in summary["tasks"].items():
        o = s["origami"]
        rows.append(f"| {task} | {_e(o['best']) + ' / ' + _e(o['median']) if o else 'n/a'} | "
                    f"{_bmw(s['untuned'])} | " + " | ".join(_bmw(s[k]) for k in tuned) + " |")
    rows += ["", "| task | search | its best (search seeds) | spectral radius | leak | "
             "input (bias) scaling | feedback scaling | ridge |", "|---|---|---|---|---|---|---|---|"]
    for task, s in summary["tasks"].items():
        for k in tuned:
            p, se = s[k]["params"], s[k.replace("tuned", "search")]
            inp = p.get("input_scaling", p.get("bias_scaling"))
            rows.append(f"| {task} | {head[k]} | {_e(se['best_mse'])} | "
                        f"{p['spectral_radius']:.2f} | {p['leak_rate']:.3f} | {inp:.3g} | "
                        f"{p['feedback_scaling']:.3g} | {p['ridge']:.1e} |")
    rows += ["", "| task | origami design | vs untuned ESN (median) | "
             + " | ".join(f"vs {head[k]} (median)" for k in tuned) + " |",
             "|---|---|---|" + "---|" * len(tuned)]
    for task, s in summary["tasks"].items():
        o = s["origami"]
        if o is None:
            continue
        for side in ("best", "median"):
            cells = [_versus(o[side], s[k]["median"]) for k in ["untuned"] + tuned]
            rows.append(f"| {task} | {side} of 72 ({_e(o[side])}) | " + " | ".join(cells) + " |")
    return "\n".join(rows)


def _versus(origami, esn) -> str:
    if esn is None:
        return "wins (the ESN diverged)"
    r = esn / origami
    x = r if r > 1 else 1 / r
    x = f"{x:.1f}" if x < 10 else f"{x:.0f}" if x < 1000 else f"{x:.0e}".replace("e+0", "e")
    return f"wins, {x}x lower" if r > 1 else f"loses, {x}x higher"


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--tasks", nargs="+", default=list(TASKS), choices=TASKS)
    p.add_argument("--budget", type=int, default=300, help="CMA-ES evaluations per task")
    p.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2, 3, 4],
                   help="weight seeds of the untuned and the tuned ESN")
    p.add_argument("--esn-seed", type=int, default=100, help="weight seed of the search")
    p.add_argument("--search-seed", type=int, default=0, help="CMA-ES seed")
    p.add_argument("--search-seeds", nargs="+", default=["1", "5"],
                   help="searches: K scores a setting on K weight seeds (the median), with "
                   "budget / K settings; K:RUNS gives that search its own run budget")
    p.add_argument("--workers", type=int, default=1,
                   help="processes per CMA-ES generation (results do not depend on it)")
    p.add_argument("--out", default=os.path.join(HERE, "results", "esn_baseline"))
    p.add_argument("--smoke", action="store_true",
                   help="20 units, 30 s series, budget 10, one seed, OUT under /tmp")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.add_argument("--markdown", action="store_true", help="print the lab log table (docs/lab-log.md)")
    a = p.parse_args(argv)
    protocol = {}
    if a.smoke:
        protocol = dict(SMOKE)
        a.budget, a.seeds = min(a.budget, 10), a.seeds[:1]
        a.out = os.path.join("/tmp", "esn_baseline_smoke")
    from origami_mj.atomic import append_line, atomic_write_json
    from origami_mj.reservoir.esn_reservoirpy import UNTUNED
    from origami_mj.reservoir.esn_search import evaluate, tune

    summary = {"budget": a.budget, "seeds": a.seeds, "esn_seed": a.esn_seed,
               "search_seed": a.search_seed, "protocol": protocol or "origami (100 s / 500 s)",
               "optimiser": "CMA-ES (cma), log10-scaled bounds of esn_search.SPACE",
               "n_reservoir": protocol.get("n_reservoir", 112), "tasks": {}}
    for task in a.tasks:
        d = os.path.join(a.out, task)
        search_path, seeds_path = os.path.join(d, "search.jsonl"), os.path.join(d, "seeds.jsonl")
        done = _load(seeds_path)

        def run_seeds(config, params):
            recs = []
            for seed in a.seeds:
                k = _key(config, seed, params)
                if k not in done:
                    r = evaluate(task, params, seed, **protocol)
                    done[k] = {"key": k, "task": task, "config": config, "seed": seed,
                               "params": params, "mse": r["mse"], "diverged": r["diverged"],
                               "wall_seconds": r["wall_seconds"]}
                    append_line(seeds_path, json.dumps(done[k]))
                recs.append(done[k])
            return recs

        untuned = run_seeds("untuned", {})
        un = _stats(untuned)
        o = _origami(task) if not a.smoke else None
        entry = {"untuned": {**un, "params": {k: v for k, v in UNTUNED.items()
                                              if task == "modulation" or k != "input_scaling"}},
                 "origami": o, "winner": {}}
        for spec in a.search_seeds:
            k, _, runs = spec.partition(":")
            k, runs = int(k), int(runs or a.budget)
            name = "" if k == 1 else f"_k{k}"  # tuned on one weight seed / on the median of k
            path = os.path.join(d, f"search{name}.jsonl")
            n_eval = runs // k  # the budget counts runs: k runs per setting
            with tqdm(total=n_eval, desc=f"CMA-ES {task}{name}", leave=False) as bar:
                bar.update(min(n_eval, sum(1 for _ in open(path))) if os.path.exists(path) else 0)
                res = tune(task, n_eval, path=path, search_seed=a.search_seed,
                           esn_seed=a.esn_seed, n_seeds=k, progress=lambda r: bar.update(1),
                           workers=a.workers, **protocol)
            best = res["best"]
            tu = _stats(run_seeds(f"tuned{name}", best["params"]))
            entry[f"tuned{name}"] = {**tu, "params": best["params"]}
            entry[f"search{name}"] = {
                "settings": res["evaluations"], "runs": res["evaluations"] * k,
                "weight_seeds": [a.esn_seed + j for j in range(k)], "best_mse": best["mse"],
                "best_index": best["index"],
                "diverged": sum(r["mse"] is None for r in res["records"])}
            if o is not None:  # origami best / median of 72 against the ESN's median of seeds
                for side in ("best", "median"):
                    entry["winner"][f"origami_{side}_vs_untuned_median"] = \
                        _verdict(o[side], un["median"])
                    entry["winner"][f"origami_{side}_vs_tuned{name}_median"] = \
                        _verdict(o[side], tu["median"])
        summary["tasks"][task] = entry
    path = os.path.join(a.out, "summary.json")
    merged = {"tasks": {}}
    if os.path.exists(path):  # runs of other tasks (other options) keep their entries
        with open(path) as f:
            merged = json.load(f)
    merged.update({k: v for k, v in summary.items() if k != "tasks"})
    merged["tasks"].update(summary["tasks"])
    atomic_write_json(path, merged)
    if a.json:
        json.dump(summary, sys.stdout, indent=1)
        print()
    elif a.markdown:
        print(markdown(summary))
    else:
        for task, s in summary["tasks"].items():
            print(task, json.dumps(s))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
