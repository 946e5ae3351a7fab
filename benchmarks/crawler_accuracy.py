"""Accuracy against time for the Kresling crawler scene (integrators x timesteps).

    .venv/bin/python benchmarks/crawler_accuracy.py [--json]

The crawler of `origami-mj robot kresling-crawler` (Table 3.1 module, pipe, anchors,
triangle wave 40-88 mm, 4 s per cycle), 2 cycles. Outcome errors against RK4 at 25 us:
gait length per cycle, the total lengths at which the two snap-throughs happen, and the
largest segment-length difference over the run; wall time per simulated second.
Writes benchmarks/results/crawler_accuracy.json.
"""

from __future__ import annotations

import argparse
import json
import os

import numpy as np

import origami_mj  # noqa: F401
from origami_mj.mjcf.kresling_module import KreslingModuleSpec
from origami_mj.robots.kresling_crawler import KreslingCrawler, gait_analysis

HERE = os.path.dirname(os.path.abspath(__file__))


def run(integrator, dt, cycles=2):
    c = KreslingCrawler(KreslingModuleSpec(timestep=dt))
    c.model.opt.integrator = {"Euler": 0, "RK4": 1, "implicit": 2, "implicitfast": 3}[integrator]
    rec = c.run(cycles=cycles, record_every=max(1, int(round(1e-3 / dt))))
    g = gait_analysis(rec)
    big = [e for e in g["snap_throughs"] if max(abs(x) for x in e["segment_change"]) > 0.015]
    stretch = [e["total_length"] for e in big if e["segment_change"][0] > 0]
    compress = [e["total_length"] for e in big if e["segment_change"][0] < 0]
    return rec, {"gait": g["gait_lengths"], "stretch_jump": stretch, "compress_jump": compress,
                 "wall_per_sim_s": rec.wall_seconds / (rec.time[-1] - rec.time[0])}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    ref_rec, ref = run("RK4", 2.5e-5)
    rows = []
    for integ, dts in (("implicitfast", (1e-3, 5e-4, 2e-4, 1e-4)), ("Euler", (5e-4, 2e-4, 1e-4)),
                       ("RK4", (5e-4, 2e-4, 1e-4))):
        for dt in dts:
            try:
                rec, out = run(integ, dt)
            except RuntimeError as exc:
                rows.append({"integrator": integ, "timestep": dt, "error": str(exc)[:80]})
                continue
            n = min(len(rec.time), len(ref_rec.time))
            ok = len(out["stretch_jump"]) == len(ref["stretch_jump"]) and len(
                out["compress_jump"]) == len(ref["compress_jump"])
            rows.append({
                "integrator": integ, "timestep": dt,
                "gait_error_m": float(np.max(np.abs(np.array(out["gait"]) - ref["gait"]))),
                "jump_location_error_m": float(max(
                    np.max(np.abs(np.array(out["stretch_jump"]) - ref["stretch_jump"])),
                    np.max(np.abs(np.array(out["compress_jump"]) - ref["compress_jump"])))) if ok else None,
                "max_segment_length_error_m": float(np.abs(rec.lengths[:n] - ref_rec.lengths[:n]).max()),
                "wall_per_sim_s": out["wall_per_sim_s"],
                "real_time_factor": 1.0 / out["wall_per_sim_s"],
            })
    res = {"reference": {"integrator": "RK4", "timestep": 2.5e-5, **ref}, "rows": rows}
    os.makedirs(os.path.join(HERE, "results"), exist_ok=True)
    with open(os.path.join(HERE, "results", "crawler_accuracy.json"), "w") as f:
        json.dump(res, f, indent=2)
    if args.json:
        print(json.dumps(res, indent=2))
    else:
        print("reference gait (m):", [round(g, 5) for g in ref["gait"]])
        for r in rows:
            if "error" in r:
                print(f"{r['integrator']:12s} dt={r['timestep'] * 1e3:.3f} ms  {r['error']}")
                continue
            jl = r["jump_location_error_m"]
            print(f"{r['integrator']:12s} dt={r['timestep'] * 1e3:.3f} ms  gait err {r['gait_error_m'] * 1e3:.3f} mm  "
                  f"jump err {'-' if jl is None else f'{jl * 1e3:.2f} mm'}  "
                  f"segment err {r['max_segment_length_error_m'] * 1e3:.2f} mm  {r['real_time_factor']:.1f}x real time")


if __name__ == "__main__":
    main()
