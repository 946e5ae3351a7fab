"""Reservoir scene: what the integrator and timestep cost in the scene's own outcome.

    .venv/bin/python benchmarks/reservoir_accuracy.py --json     # ~2 min on one core

The fixed scenario: the 9x9 sheet with the appendix material (seed 0), Van der Pol
pattern generation, 100 s of teacher forcing (15 s washout) then 20 s of closed loop,
under Euler and RK4 at several timesteps (the sample period stays 10 ms). Measured
against a 0.25 ms RK4 run of the same scenario: the teacher-forced sensor angles' max
error, the closed-loop MSE (the outcome a reservoir user reads), and the wall time.
Results: ``benchmarks/results/reservoir_accuracy.json``.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time

import numpy as np

from origami_mj.atomic import atomic_write_json
from origami_mj.reservoir import OrigamiReservoir, tasks
from origami_mj.reservoir.readout import combined_mse
from origami_mj.simulation.simulator import DivergenceError

HERE = os.path.dirname(os.path.abspath(__file__))
CASES = [("Euler", 0.005), ("Euler", 0.002), ("Euler", 0.001), ("Euler", 0.0005),
         ("RK4", 0.005), ("RK4", 0.002), ("RK4", 0.001)]
REFERENCE = ("RK4", 0.00025)


def scenario(integrator: str, dt: float, train: float, closed: float) -> dict:
    preset = "fast" if integrator == "Euler" else "balanced"
    res = OrigamiReservoir(n_feedback=2, seed=0, input_fraction=0.0, material="appendix",
                           preset=preset, timestep=dt)
    t = tasks.sample_times(train, res.sample_period)
    z = tasks.van_der_pol(t)
    t0 = time.perf_counter()
    states = res.teacher_forced(z)
    fit = res.train(z, states=states, train=None)
    out = {"integrator": integrator, "timestep": dt, "states": states,
           "train_mse": float(np.mean(fit.mse_train))}
    try:
        cl = res.closed_loop(closed)
        ref = tasks.pattern_target("vanderpol", cl.time - cl.time[0], x0=cl.outputs[0])
        out["closed_loop_mse"] = combined_mse(ref, cl.outputs)
    except DivergenceError as exc:
        out["closed_loop_mse"] = None
        out["diverged"] = str(exc)[:200]
    out["wall_seconds"] = time.perf_counter() - t0
    out["real_time_factor"] = (train + closed) / out["wall_seconds"]
    return out


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--train-seconds", type=float, default=100.0)
    p.add_argument("--closed-seconds", type=float, default=20.0)
    p.add_argument("--out", default=os.path.join(HERE, "results", "reservoir_accuracy.json"))
    p.add_argument("--json", action="store_true")
    args = p.parse_args(argv)
    ref = scenario(*REFERENCE, args.train_seconds, args.closed_seconds)
    rows = []
    for integ, dt in CASES:
        try:
            r = scenario(integ, dt, args.train_seconds, args.closed_seconds)
        except DivergenceError as exc:
            rows.append({"integrator": integ, "timestep": dt, "diverged": str(exc)[:200]})
            continue
        r["max_state_error_rad"] = float(np.max(np.abs(r.pop("states") - ref["states"])))
        rows.append(r)
    ref.pop("states")
    res = {"reference": ref, "rows": rows}
    os.makedirs(os.path.dirname(args.out), exist_ok=True)
    atomic_write_json(args.out, res, indent=2)
    if args.json:
        print(json.dumps(res, indent=2))
    else:
        print(f"reference {REFERENCE}: closed-loop MSE {ref['closed_loop_mse']}")
        for r in rows:
            if "max_state_error_rad" not in r:
                print(f"{r['integrator']:5s} {r['timestep'] * 1e3:5g} ms: diverged")
                continue
            print(f"{r['integrator']:5s} {r['timestep'] * 1e3:5g} ms: {r['real_time_factor']:6.1f}x, "
                  f"state err {r['max_state_error_rad']:.2e} rad, closed-loop MSE "
                  f"{r['closed_loop_mse']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
