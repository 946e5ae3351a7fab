"""How long must the robust objective's closed loop from rest be? (issue 16)

Retrains known designs of the optimisation runs exactly as the optimiser scored them
(:func:`origami_mj.optimize.objective.evaluate`'s protocol and noise seed), runs the
closed loop from total rest for ``--seconds`` (:func:`~origami_mj.reservoir.robustness.
long_run`, windows of five target periods, tolerance 20 %) and prints, for each horizon
that is a whole number of windows, whether the design counts as recovered
(``stays_on_cycle`` over the windows up to it), and the failure test (10 s of every
sensor and feedback signal at zero, continuing from the end of the scored closed loop,
then ``--after`` s), with the CPU seconds of each part.

    .venv/bin/python benchmarks/optimize_robust_horizon.py --json            # horizons
    .venv/bin/python benchmarks/optimize_robust_horizon.py --part check --json  # the rule

``--part check`` scores the same designs with :func:`~origami_mj.optimize.objective.
evaluate`, plain and with the robust objective's defaults (``ROBUST_DEFAULTS``), and
records ``rejected``, both fitnesses and the CPU seconds of each.

Default designs: the Van der Pol run's best (g0016c011, 1.74e-6, known to fail from rest
and the failure test at 1000 s), its evaluation 4 (g0000c003, 2.9e-6, known to pass), the
quadratic run's best (g0017c002, 9.4e-9, known to pass).
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np

from origami_mj.atomic import atomic_write_json
from origami_mj.optimize import load_evaluations

DESIGNS = (("benchmarks/results/optimize_vanderpol", "g0016c011"),
           ("benchmarks/results/optimize_vanderpol", "g0000c003"),
           ("benchmarks/results/optimize_quadratic", "g0017c002"))


def _trained(design, seed):
    from origami_mj.optimize.objective import reservoir_args
    from origami_mj.reservoir.experiments import run_pattern

    pattern, kw = reservoir_args(design)
    out = run_pattern(design["task"], pattern, rest_seconds=0.0, keep_reservoir=True,
                      seed=seed, train_seconds=design["train_seconds"],
                      washout=design["washout"], train=design["train"],
                      closed_seconds=design["closed_seconds"], noise=1e-3,
                      sensors=design["sensors"], **kw)
    return out


def measure(run, key, seconds, after):
    from origami_mj.reservoir.robustness import on_cycle, failure_test, long_run

    rec = next(r for r in load_evaluations(run) if r["key"] == key)
    d = rec["design"]
    c0 = time.process_time()
    out = _trained(d, rec["seed"])
    c1 = time.process_time()
    res = out["_reservoir"]
    f = failure_test(res, 0.0, 10.0, after, sensors="all", task=d["task"]).summary()
    c2 = time.process_time()
    lr = long_run(res, seconds, d["task"])
    c3 = time.process_time()
    on = on_cycle(lr.amplitude, lr.period, lr.target_amplitude, lr.target_period, lr.tol)
    win = float(lr.window_start[1] - lr.window_start[0])
    verdicts = {}
    for k in range(2, len(on) + 1):  # stays_on_cycle needs two windows on the cycle
        verdicts[f"{k * win:.0f}"] = bool(on[k - 1] and on[k - 2])
    return {"run": run, "key": key, "task": d["task"], "logged_mse": rec["mse"],
            "retrained_mse": out["mse"], "window_s": win,
            "amplitude_ratio": (lr.amplitude / lr.target_amplitude).round(3).tolist(),
            "period_ratio": (lr.period / lr.target_period).round(3).tolist(),
            "on_cycle": on.tolist(), "recovered_by_horizon_s": verdicts,
            "failure_survived": bool(f.get("recovered")),
            "failure_amplitude_ratio": f.get("amplitude_ratio"),
            "failure_period_ratio": f.get("period_ratio"),
            "cpu_s": {"train_and_scored_loop": c1 - c0, f"failure_test_{10 + after:.0f}s": c2 - c1,
                      f"from_rest_{seconds:.0f}s": c3 - c2}}


def check(run, key):
    from origami_mj.optimize.objective import evaluate

    rec = next(r for r in load_evaluations(run) if r["key"] == key)
    c0 = time.process_time()
    plain = evaluate(rec["design"], rec["seed"])
    c1 = time.process_time()
    rob = evaluate(rec["design"], rec["seed"], robust={})
    c2 = time.process_time()
    return {"run": run, "key": key, "mse": rob["mse"], "plain_mse": plain["mse"],
            "rejected": rob["rejected"], "recovered": rob["robust"]["from_rest"]["recovered"],
            "survived": rob["robust"]["failure"]["survived"], "fitness": rob["fitness"],
            "plain_fitness": plain["fitness"], "cpu_plain_s": c1 - c0, "cpu_robust_s": c2 - c1}


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--seconds", type=float, default=200.0, help="closed loop from rest, s")
    p.add_argument("--after", type=float, default=30.0, help="failure test's after phase, s")
    p.add_argument("--part", choices=("horizon", "check"), default="horizon")
    p.add_argument("--out", default=None,
                   help="default benchmarks/results/optimize_robust_{horizon,check}.json")
    p.add_argument("--json", action="store_true")
    a = p.parse_args(argv)
    from threadpoolctl import threadpool_limits

    from origami_mj.optimize.objective import ROBUST_DEFAULTS

    with threadpool_limits(limits=1):
        if a.part == "check":
            rep = {"robust": ROBUST_DEFAULTS, "designs": [check(r, k) for r, k in DESIGNS]}
        else:
            rows = [measure(run, key, a.seconds, a.after) for run, key in DESIGNS]
            rep = {"seconds": a.seconds, "after": a.after, "designs": rows}
    a.out = a.out or f"benchmarks/results/optimize_robust_{a.part}.json"
    atomic_write_json(a.out, json.loads(json.dumps(rep, default=float)), indent=1)
    if a.json:
        print(json.dumps(rep, indent=1, default=float))
    return rep


if __name__ == "__main__":
    main()
