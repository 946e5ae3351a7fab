"""Accuracy against time for the reservoir quadruped (Section 5.6.2): integrator x timestep.

    .venv/bin/python benchmarks/quadruped_accuracy.py [--seconds 10] [--json]

Fixed scenario: `OrigamiQuadruped(design="text", friction=0.05)` (trot, hip creases, 10x hinges, feet on
friction, contact with every vertex) teacher-forced from rest by the trot signals for
``--seconds``. Each run is compared with the reference (semi-implicit Euler at 0.125 ms;
its own convergence is the 0.25 ms row): the largest sensor crease-angle error, the
largest centre-of-mass error, and the scene's own outcome, the legs' phase lags (Eqs.
5.21-5.23, from the leg creases) and the body's travel. Wall time per simulated second and
per CPU second, all in one process. The split-step robot loop admits the Euler family
only (Euler, implicitfast, implicit); RK4 cannot split a step around the control.
Writes benchmarks/results/quadruped_accuracy.json and quadruped_pareto.png.
"""

from __future__ import annotations

import argparse
import json
import os
import time

import numpy as np

import origami_mj  # noqa: F401
from origami_mj.atomic import atomic_write_json, save_figure
from origami_mj.robots.quadruped.robot import OrigamiQuadruped
from origami_mj.robots.reservoir_robot import phase_lags
from origami_mj.simulation import DivergenceError

HERE = os.path.dirname(os.path.abspath(__file__))
REF = ("Euler", 1.25e-4)


def run(integrator: str, dt: float, seconds: float):
    robot = OrigamiQuadruped(design="text", friction=0.05, timestep=dt, integrator=integrator)
    n = int(round(seconds / robot.sample_period))
    z = robot.targets(np.arange(n) * robot.sample_period)
    t0, c0 = time.perf_counter(), time.process_time()
    rec = robot.run(n, targets=z)
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    half = n // 2  # lags over the second half (past the start-up)
    lags = phase_lags(robot.leg_folds(rec.states[half:]), robot.sample_period,
                      robot.frequency)[1:]
    return rec, {"lags": lags, "wall": wall, "cpu": cpu,
                 "travel_m": float(np.hypot(*(rec.com[-1, :2] - rec.com[0, :2]))),
                 "min_height_ratio": float(rec.com[:, 2].min() / rec.com[0, 2])}


def pareto_plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for integ in sorted({r["integrator"] for r in rows if "error" not in r}):
        rs = sorted((r for r in rows if r["integrator"] == integ and "error" not in r),
                    key=lambda r: r["timestep"])
        ax.loglog([r["cpu_real_time_factor"] for r in rs], [r["max_crease_error_rad"] for r in rs],
                  "o-", label=integ)
        for r in rs:
            ax.annotate(f"{r['timestep'] * 1e3:g}", (r["cpu_real_time_factor"], r["max_crease_error_rad"]),
                        fontsize=7, xytext=(3, 3), textcoords="offset points")
    ax.set_xlabel("simulated s per CPU s")
    ax.set_ylabel("max sensor crease-angle error (rad)")
    ax.set_title("Quadruped, teacher-forced trot (labels: step, ms)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    save_figure(fig, path, dpi=120)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--seconds", type=float, default=10.0)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    ref_rec, ref = run(*REF, args.seconds)
    cases = [("Euler", 2.5e-4)] + [(i, dt) for i in ("Euler", "implicitfast")
                                    for dt in (5e-3, 2.5e-3, 2e-3, 1e-3, 5e-4)]
    rows = []
    for integ, dt in cases:
        row = {"integrator": integ, "timestep": dt}
        try:
            rec, out = run(integ, dt, args.seconds)
        except DivergenceError as exc:
            rows.append({**row, "error": str(exc)[:120]})
            continue
        n = min(len(rec.time), len(ref_rec.time))
        rows.append({
            **row,
            "max_crease_error_rad": float(np.abs(rec.states[:n] - ref_rec.states[:n]).max()),
            "max_com_error_m": float(np.abs(rec.com[:n] - ref_rec.com[:n]).max()),
            "lag_error_rad": float(np.abs(np.angle(np.exp(1j * (out["lags"] - ref["lags"])))).max()),
            "lags_rad": out["lags"].tolist(),
            "travel_m": out["travel_m"], "min_height_ratio": out["min_height_ratio"],
            "real_time_factor": args.seconds / out["wall"],
            "cpu_real_time_factor": args.seconds / out["cpu"],
        })
    res = {"seconds": args.seconds,
           "reference": {"integrator": REF[0], "timestep": REF[1], "lags_rad": ref["lags"].tolist(),
                         "travel_m": ref["travel_m"], "min_height_ratio": ref["min_height_ratio"],
                         "cpu_real_time_factor": args.seconds / ref["cpu"]},
           "rows": rows}
    out_dir = os.path.join(HERE, "results")
    os.makedirs(out_dir, exist_ok=True)
    atomic_write_json(os.path.join(out_dir, "quadruped_accuracy.json"), res, indent=2)
    pareto_plot(rows, os.path.join(out_dir, "quadruped_pareto.png"))
    if args.json:
        print(json.dumps(res, indent=2))
        return
    print(f"reference {REF}: lags {np.round(ref['lags'], 3)} rad, travel {ref['travel_m'] * 1e3:.2f} mm")
    for r in rows:
        head = f"{r['integrator']:12s} dt={r['timestep'] * 1e3:.3f} ms"
        if "error" in r:
            print(head, r["error"])
            continue
        print(f"{head}  crease err {r['max_crease_error_rad']:.2e} rad  com err {r['max_com_error_m'] * 1e3:.3f} mm  "
              f"lag err {r['lag_error_rad']:.3f} rad  travel {r['travel_m'] * 1e3:.2f} mm  "
              f"height {r['min_height_ratio']:.3f}  {r['real_time_factor']:.1f}x real time "
              f"({r['cpu_real_time_factor']:.1f}x per CPU s)")


if __name__ == "__main__":
    main()
