"""Accuracy against time for the Kresling crawler scene (integrators x timesteps x fidelity).

    .venv/bin/python benchmarks/crawler_accuracy.py [--json] [--quick]

The crawler of `origami-mj robot kresling-crawler` (Table 3.1 module, 47.5 mm pipe,
swivel-mounted anchors, triangle wave 40-88 mm, 4 s per cycle), 2 cycles. Outcome errors
against RK4 at 25 us: gait length per cycle, the total lengths at which the snap-throughs
happen, the largest segment-length difference over the run; wall time per simulated
second and per CPU second (best of two runs, measured in this one process so the ratios
hold on a shared machine; CPU time is the one-core cost even while other jobs run). The reference's own convergence is RK4 at 50 us against it. The fidelity rows
run the facet-mounted anchors (pads on the twisting rings, 36-panel pipe) at the same
steps, against the same reference: what the cheaper swivel model changes.
Writes benchmarks/results/crawler_accuracy.json and crawler_pareto.png.
"""

from __future__ import annotations

import argparse
import json
import os

import numpy as np

import origami_mj  # noqa: F401
from origami_mj.atomic import atomic_write_json, save_figure
from origami_mj.robots.kresling_crawler.model import KreslingModuleSpec
from origami_mj.robots.kresling_crawler.robot import (KRESLING_CRAWLER_PRESETS, KreslingCrawler,
                                                gait_analysis)
from origami_mj.simulation import DivergenceError

HERE = os.path.dirname(os.path.abspath(__file__))
REF = ("RK4", 2.5e-5)


def run(integrator, dt, mount="swivel", cycles=2, repeats=2):
    c = KreslingCrawler(KreslingModuleSpec(timestep=dt, integrator=integrator, anchor_mount=mount))
    record_every = max(1, int(round(1e-3 / dt)))
    recs = [c.run(cycles=cycles, record_every=record_every) for _ in range(repeats)]
    rec = recs[0]
    wall = min(r.wall_seconds for r in recs)
    cpu = min(r.cpu_seconds for r in recs)
    g = gait_analysis(rec)
    big = [e for e in g["snap_throughs"] if max(abs(x) for x in e["segment_change"]) > 0.015]
    stretch = [e["total_length"] for e in big if e["segment_change"][0] > 0]
    compress = [e["total_length"] for e in big if e["segment_change"][0] < 0]
    return rec, {"gait": g["gait_lengths"], "stretch_jump": stretch, "compress_jump": compress,
                 "wall_per_sim_s": wall / (rec.time[-1] - rec.time[0]),
                 "cpu_per_sim_s": cpu / (rec.time[-1] - rec.time[0])}


def compare(rec, out, ref_rec, ref) -> dict:
    # both runs on the reference's sample times (their records start one step in)
    t = ref_rec.time[ref_rec.time <= rec.time[-1]]
    n = len(t)
    lengths = np.column_stack([np.interp(t, rec.time, rec.lengths[:, k]) for k in range(2)])
    ok = (len(out["stretch_jump"]) == len(ref["stretch_jump"])
          and len(out["compress_jump"]) == len(ref["compress_jump"]))
    jump_err = None
    if ok:
        jump_err = float(max(np.max(np.abs(np.subtract(out["stretch_jump"], ref["stretch_jump"]))),
                             np.max(np.abs(np.subtract(out["compress_jump"], ref["compress_jump"])))))
    return {
        "gait_m": out["gait"],
        "gait_error_m": float(np.max(np.abs(np.subtract(out["gait"], ref["gait"])))),
        "jump_location_error_m": jump_err,
        "max_segment_length_error_m": float(np.abs(lengths - ref_rec.lengths[:n]).max()),
        # away from the snaps: a snap a few ms early or late makes the plain maximum
        # the whole jump, whatever the accuracy elsewhere
        "segment_length_error_between_snaps_m": float(
            np.abs(lengths - ref_rec.lengths[:n])[_between_snaps(t, (ref_rec, rec))].max()),
        "wall_per_sim_s": out["wall_per_sim_s"],
        "real_time_factor": 1.0 / out["wall_per_sim_s"],
        "cpu_real_time_factor": 1.0 / out["cpu_per_sim_s"],
    }


def _between_snaps(t, recs, window=0.1):
    """Samples of ``t`` farther than ``window`` s from every snap-through of the runs."""
    keep = np.ones(len(t), dtype=bool)
    for r in recs:
        for e in gait_analysis(r)["snap_throughs"]:
            keep &= np.abs(t - e["time"]) > window
    return keep


def pareto_plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    groups = {}
    for r in rows:
        if "error" not in r:
            groups.setdefault((r["integrator"], r["anchor_mount"]), []).append(r)
    for (integ, mount), rs in groups.items():
        rs = sorted(rs, key=lambda r: r["timestep"])
        ax.loglog([r["real_time_factor"] for r in rs],
                  [max(r["gait_error_m"], 1e-7) * 1e3 for r in rs],
                  "o-" if mount == "swivel" else "s--", label=f"{integ}, {mount} anchors")
        for r in rs:
            ax.annotate(f"{r['timestep'] * 1e3:g}", (r["real_time_factor"], max(r["gait_error_m"], 1e-7) * 1e3),
                        fontsize=7, xytext=(3, 3), textcoords="offset points")
    ax.axvline(100, color="0.6", lw=0.8, ls=":")
    ax.set_xlabel("real-time factor (simulated s per wall s)")
    ax.set_ylabel("gait-length error per cycle (mm)")
    ax.set_title("Kresling crawler: accuracy against speed (labels: step, ms)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    save_figure(fig, path, dpi=120)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--quick", action="store_true", help="fewer steps (a smoke run)")
    args = ap.parse_args()
    ref_rec, ref = run(*REF, repeats=1)
    cases = [("RK4", 5e-5, "swivel")]  # the reference's own convergence
    grid = {"implicitfast": (3e-3, 2.5e-3, 2e-3, 1e-3, 5e-4, 2e-4, 1e-4), "Euler": (1e-3, 5e-4, 2e-4),
            "RK4": (1e-3, 5e-4, 2e-4, 1e-4)}
    if args.quick:
        grid = {"implicitfast": (2e-3, 5e-4)}
        cases = []
    cases += [(i, dt, "swivel") for i, dts in grid.items() for dt in dts]
    cases += [("implicitfast", dt, "facet") for dt in ((2e-3, 5e-4) if args.quick else (2e-3, 1e-3, 5e-4))]
    rows = []
    for integ, dt, mount in cases:
        row = {"integrator": integ, "timestep": dt, "anchor_mount": mount}
        try:
            rec, out = run(integ, dt, mount)
        except DivergenceError as exc:
            rows.append({**row, "error": str(exc)[:100]})
            continue
        rows.append({**row, **compare(rec, out, ref_rec, ref)})
    presets = {name: next((r for r in rows if r["integrator"] == p["integrator"]
                           and r["timestep"] == p["timestep"] and r["anchor_mount"] == "swivel"), None)
               for name, p in KRESLING_CRAWLER_PRESETS.items()}
    res = {"reference": {"integrator": REF[0], "timestep": REF[1], **ref}, "rows": rows,
           "presets": {k: (None if v is None else {kk: v[kk] for kk in ("integrator", "timestep",
                       "gait_error_m", "jump_location_error_m", "real_time_factor",
                       "cpu_real_time_factor")})
                       for k, v in presets.items()}}
    out_dir = os.path.join(HERE, "results")
    os.makedirs(out_dir, exist_ok=True)
    name = "crawler_accuracy_quick.json" if args.quick else "crawler_accuracy.json"
    atomic_write_json(os.path.join(out_dir, name), res, indent=2)
    if not args.quick:
        pareto_plot(rows, os.path.join(out_dir, "crawler_pareto.png"))
    if args.json:
        print(json.dumps(res, indent=2))
        return
    print("reference gait (m):", [round(g, 5) for g in ref["gait"]])
    for r in rows:
        head = f"{r['integrator']:12s} {r['anchor_mount']:6s} dt={r['timestep'] * 1e3:.3f} ms"
        if "error" in r:
            print(head, r["error"])
            continue
        jl = r["jump_location_error_m"]
        print(f"{head}  gait err {r['gait_error_m'] * 1e3:.3f} mm  "
              f"jump err {'-' if jl is None else f'{jl * 1e3:.2f} mm'}  "
              f"segment err {r['segment_length_error_between_snaps_m'] * 1e3:.2f} mm "
              f"(max {r['max_segment_length_error_m'] * 1e3:.1f})  {r['real_time_factor']:.1f}x real time "
              f"({r['cpu_real_time_factor']:.1f}x per CPU second)")


if __name__ == "__main__":
    main()
