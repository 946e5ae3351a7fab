"""Accuracy against time for the compliant bidirectional crawler (integrators x timesteps).

    .venv/bin/python benchmarks/compliant_accuracy.py [--json] [--fresh]

Scenario: the ONE bidirectional design (``design_crawler(direction,
design="bidirectional")``), 8 s per cycle, 2 cycles after the initial quarter-period
ramp (18 s simulated), forward and backward. Each (integrator, timestep) is compared with
RK4 at 25 us (the reference; its own convergence is shown by RK4 at 100 and 50 us
against it): the gait length of each cycle, the total lengths of the stretching and
compressing jumps (``cycle_jumps``; the backward cycle has none in MuJoCo, so only the
forward one counts), the slip per cycle at the anchor switches, and the largest
difference of any pad position (B-1, B-2, Segment II) over the run; wall time per
simulated second (rollout only). Results are written after each run
(benchmarks/results/compliant_accuracy.json; a rerun resumes, --fresh starts over) and a
Pareto plot to benchmarks/results/compliant_accuracy.png.
"""

from __future__ import annotations

import argparse
import json
import os

import numpy as np
from tqdm import tqdm

import origami_mj  # noqa: F401
from origami_mj.atomic import atomic_write_json, save_figure
from origami_mj.robots.compliant_crawler.robot import (
    ACCURACY_PRESETS,
    compliant_analysis,
    design_crawler,
)

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "results", "compliant_accuracy.json")
PNG = os.path.join(HERE, "results", "compliant_accuracy.png")
PERIOD, CYCLES = 8.0, 2
REF = ("RK4", 2.5e-5)
CONVERGENCE = (("RK4", 1e-4), ("RK4", 5e-5))
GRID = (("Euler", (1e-3, 5e-4, 2e-4, 1e-4)),
        ("implicitfast", (2e-3, 1e-3, 5e-4, 2e-4, 1e-4)),
        ("RK4", (1e-3, 5e-4, 2e-4, 1e-4)))
DIRECTIONS = ("forward", "backward")


def run(direction, integrator, dt):
    """One run: (time (s), pad x (T, 3), m) and the outcome dict (m, s)."""
    c = design_crawler(direction, cycle_period=PERIOD, design="bidirectional",
                       integrator=integrator, timestep=dt)
    # a 2 ms record for every step size (2 ms steps record each step)
    res = c.run(cycles=CYCLES, record_every=max(1, int(round(2e-3 / dt))))
    g = compliant_analysis(res)
    r = res.record
    jumps = {k: [None if j is None else j["total_length"] for j in v]
             for k, v in cycle_jumps_all(res).items()}
    out = {"gait": g["gait_lengths"], "jumps": jumps, "slip_per_cycle": g["slip_per_cycle"],
           "wall_per_sim_s": r.wall_seconds / (r.time[-1] - r.time[0])}
    return (r.time, res.anchor_x), out


def cycle_jumps_all(res):
    from origami_mj.robots.compliant_crawler.robot import cycle_jumps

    return cycle_jumps(res, skip_first=False)


def compare(run_xy, out, ref_xy, ref):
    t, x = run_xy
    tr, xr = ref_xy
    xi = np.column_stack([np.interp(t, tr, xr[:, k]) for k in range(xr.shape[1])])
    jerr = []
    ok = True
    for k in ("stretch", "compress"):
        for a, b in zip(out["jumps"][k], ref["jumps"][k]):
            if (a is None) != (b is None):
                ok = False
            elif a is not None:
                jerr.append(abs(a - b))
    return {
        "gait_error_m": float(np.max(np.abs(np.array(out["gait"]) - ref["gait"]))),
        "jump_location_error_m": (float(max(jerr)) if jerr else None) if ok else "jumps differ",
        "slip_error_m": abs(out["slip_per_cycle"] - ref["slip_per_cycle"]),
        "max_position_error_m": float(np.abs(x - xi).max()),
        "wall_per_sim_s": out["wall_per_sim_s"],
        "real_time_factor": 1.0 / out["wall_per_sim_s"],
    }


def key(direction, integ, dt):
    return f"{direction}/{integ}/{dt:.3g}"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--fresh", action="store_true", help="ignore saved results")
    args = ap.parse_args()
    os.makedirs(os.path.dirname(OUT), exist_ok=True)
    saved = {}
    if os.path.exists(OUT) and not args.fresh:
        with open(OUT) as f:
            saved = json.load(f).get("runs", {})
    res = {"scenario": {"design": "bidirectional", "cycle_period_s": PERIOD, "cycles": CYCLES,
                        "reference": {"integrator": REF[0], "timestep": REF[1]}},
           "runs": saved, "presets": ACCURACY_PRESETS}
    traces = {}

    def save():
        atomic_write_json(OUT, res, indent=2)

    todo = [(d, *REF) for d in DIRECTIONS]
    todo += [(d, i, dt) for d in DIRECTIONS for i, dt in CONVERGENCE]
    todo += [(d, i, dt) for d in DIRECTIONS for i, dts in GRID for dt in dts]
    # the reference traces are needed to compare, so the reference reruns unless every
    # comparison is saved already
    need_ref = any(key(*k) not in saved for k in todo)
    for k in tqdm(todo, desc="compliant accuracy"):
        d, integ, dt = k
        name = key(*k)
        is_ref = (integ, dt) == REF
        if name in saved and not (is_ref and need_ref):
            continue
        try:
            xy, out = run(d, integ, dt)
        except RuntimeError as exc:
            res["runs"][name] = {"direction": d, "integrator": integ, "timestep": dt,
                                 "error": str(exc)[:100]}
            save()
            continue
        if is_ref:
            traces[d] = (xy, out)
            res["runs"][name] = {"direction": d, "integrator": integ, "timestep": dt,
                                 "reference": True, **out}
        else:
            rxy, rout = traces[d]
            res["runs"][name] = {"direction": d, "integrator": integ, "timestep": dt,
                                 **compare(xy, out, rxy, rout)}
        save()
    save()  # the presets as they are now, also when every run was resumed
    plot(res)
    if args.json:
        print(json.dumps(res, indent=2))
    else:
        table(res)


def table(res):
    for d in DIRECTIONS:
        ref = res["runs"][key(d, *REF)]
        print(f"{d}: reference gait {[round(g * 1e3, 3) for g in ref['gait']]} mm, "
              f"slip/cycle {ref['slip_per_cycle'] * 1e3:.3f} mm")
        for r in res["runs"].values():
            if r["direction"] != d or r.get("reference"):
                continue
            if "error" in r:
                print(f"  {r['integrator']:12s} {r['timestep'] * 1e3:.3f} ms  {r['error']}")
                continue
            jl = r["jump_location_error_m"]
            jl = "-" if jl is None else (jl if isinstance(jl, str) else f"{jl * 1e3:.3f} mm")
            print(f"  {r['integrator']:12s} {r['timestep'] * 1e3:.3f} ms  gait {r['gait_error_m'] * 1e3:.3f} mm"
                  f"  jumps {jl}  slip {r['slip_error_m'] * 1e3:.3f} mm  pos {r['max_position_error_m'] * 1e3:.3f} mm"
                  f"  {r['real_time_factor']:.1f}x")


def plot(res):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    marks = {"Euler": "o", "implicitfast": "s", "RK4": "^"}
    for ax, d in zip(axes, DIRECTIONS):
        for integ, m in marks.items():
            rows = sorted((r for r in res["runs"].values() if r["direction"] == d
                           and r["integrator"] == integ and "max_position_error_m" in r),
                          key=lambda r: r["timestep"])
            if not rows:
                continue
            w = [r["wall_per_sim_s"] for r in rows]
            ax.loglog(w, [max(r["max_position_error_m"], 1e-9) for r in rows], m + "-",
                      label=f"{integ}: pad position")
            ax.loglog(w, [max(r["gait_error_m"], 1e-9) for r in rows], m + ":", alpha=0.6,
                      label=f"{integ}: gait")
            for r, x in zip(rows, w):
                ax.annotate(f"{r['timestep'] * 1e3:g}", (x, max(r["max_position_error_m"], 1e-9)),
                            fontsize=7, xytext=(3, 3), textcoords="offset points")
        for p, cfg in ACCURACY_PRESETS.items():
            r = res["runs"].get(key(d, cfg["integrator"], cfg["timestep"]))
            if r and "max_position_error_m" in r:
                ax.scatter([r["wall_per_sim_s"]], [r["max_position_error_m"]], s=160,
                           facecolors="none", edgecolors="k")
                ax.annotate(p, (r["wall_per_sim_s"], r["max_position_error_m"]), fontsize=8,
                            xytext=(-10, -14), textcoords="offset points")
        ax.set_xlabel("wall s per simulated s")
        ax.set_ylabel("error against RK4 25 us, m")
        ax.set_title(f"compliant crawler, {d} (labels: timestep, ms)")
        ax.grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    save_figure(fig, PNG, dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main()
