"""Rate dependence of the compliant bidirectional crawler: where "gait independent of rate"
stops holding.

    .venv/bin/python benchmarks/compliant_rate.py [--json] [--fresh]

The ONE bidirectional design (``design_crawler(direction, design="bidirectional")``),
both directions, actuation period T from 16 s down to 0.125 s, ``CYCLES`` cycles after
the initial quarter-period ramp, at the default (balanced) preset; for T <= 2 s also at
the reference preset (Euler, 0.1 ms), so that a departure is physics, not the step; and
at every period with noslip off ("creep": the model's default has 20 noslip iterations;
without them MuJoCo's soft static friction lets a loaded pad creep, at a speed set by the
load, so slower cycles creep further). For
each: gait per cycle (cycles 2.., mean and spread), the actual total lengths at the
stretching and compressing jumps against the quasi-static ones (``QS_BIDIRECTIONAL``),
the segment lengths at the command's turning points, the slip per cycle at the anchor
switches (``compliant_analysis``), the largest
segment-length rate and the real-time factor. Each result is written as it completes
(benchmarks/results/compliant_rate.json; a rerun resumes, --fresh starts over), then a
plot benchmarks/results/compliant_rate.png.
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
    QS_BIDIRECTIONAL,
    compliant_analysis,
    design_crawler,
)

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "results", "compliant_rate.json")
PNG = os.path.join(HERE, "results", "compliant_rate.png")
PERIODS = (32.0, 16.0, 8.0, 4.0, 2.0, 1.0, 0.5, 0.25, 0.125)
CREEP = 0  # noslip iterations of the "creep" variant (the default model has 20)
CYCLES = 4
DIRECTIONS = ("forward", "backward")
CHECK_BELOW = 2.0  # s: periods at or below this are rerun at the reference preset


def measure(direction, period, variant="balanced"):
    """One run; ``variant``: "balanced" (default model), "reference" (preset) or
    "creep" (balanced without noslip: MuJoCo's soft static friction lets pads creep)."""
    preset = "reference" if variant == "reference" else None
    kw = {"noslip_iterations": CREEP} if variant == "creep" else {}
    c = design_crawler(direction, cycle_period=period, design="bidirectional", preset=preset,
                       **kw)
    # record at most every 2 ms and at least 200 samples per cycle
    dt = c.model.opt.timestep
    every = max(1, int(min(round(2e-3 / dt), period / 200 / dt)))
    res = c.run(cycles=CYCLES, record_every=every)
    g = compliant_analysis(res)
    r = res.record
    later = np.array(g["gait_lengths"][1:])
    qs = QS_BIDIRECTIONAL[direction]
    # segment lengths at the command's turning points (max, min) of cycles 2..: if the
    # jumps complete, these are the same at every period whatever the jump detection says
    T, ramp = period, 0.25 * period
    turn = {}
    for name, ph in (("max", 0.5), ("min", 1.0)):
        idx = [int(np.argmin(np.abs(r.time - (ramp + (k + ph) * T)))) for k in range(1, CYCLES)]
        turn[name] = np.mean(r.lengths[idx], axis=0).tolist()
    out = {"direction": direction, "period": period, "preset": variant,
           "turn_lengths": turn,
           "gait_lengths": g["gait_lengths"], "gait_mean": float(later.mean()),
           "gait_spread": float(later.max() - later.min()),
           "qs_gait": qs["gait"] * (1 if direction == "forward" else -1),
           "slip_per_cycle": g["slip_per_cycle"],
           "switches_per_cycle": len(g["switch_slips"]) / max(1, len(g["gait_lengths"])),
           "max_segment_rate": float(np.max(np.abs(np.diff(r.lengths, axis=0))
                                            / np.diff(r.time)[:, None])),
           "command_rate": float(2 * (c.max_length - c.min_length) / period),
           "real_time_factor": g["real_time_factor"]}
    for k, ref in (("stretch", qs["stretch_jump"]), ("compress", qs["compress_jump"])):
        js = g["jumps"][k]
        got = [j["total_length"] for j in js if j is not None]
        out[f"{k}_jumps_found"] = f"{len(got)}/{len(js)}"
        out[f"{k}_jump"] = float(np.mean(got)) if got else None
        out[f"{k}_jump_error"] = float(np.mean(got) - ref) if got else None
        out[f"{k}_qs"] = ref
    return out


def key(direction, period, variant):
    return f"{direction}/{period:g}/{variant}"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--fresh", action="store_true", help="ignore saved results")
    args = ap.parse_args()
    os.makedirs(os.path.dirname(OUT), exist_ok=True)
    res = {"design": "bidirectional", "cycles": CYCLES, "runs": {}}
    if os.path.exists(OUT) and not args.fresh:
        with open(OUT) as f:
            res["runs"] = json.load(f).get("runs", {})
    todo = [(d, T, "balanced") for d in DIRECTIONS for T in PERIODS]
    todo += [(d, T, "creep") for d in DIRECTIONS for T in PERIODS]
    todo += [(d, T, "reference") for d in DIRECTIONS for T in PERIODS if T <= CHECK_BELOW]
    for d, T, p in tqdm(todo, desc="compliant rate"):
        k = key(d, T, p)
        if k in res["runs"]:
            continue
        try:
            res["runs"][k] = measure(d, T, p)
        except RuntimeError as exc:
            res["runs"][k] = {"direction": d, "period": T, "preset": p,
                              "error": str(exc)[:100]}
        atomic_write_json(OUT, res, indent=2)
    plot(res)
    if args.json:
        print(json.dumps(res, indent=2))
    else:
        table(res)


def _mm(v):
    return "-" if v is None else f"{v * 1e3:+.2f}"


def _turn(r):
    a, b = r["turn_lengths"]["max"], r["turn_lengths"]["min"]
    return f"{a[0] * 1e3:.1f}, {a[1] * 1e3:.1f} / {b[0] * 1e3:.1f}, {b[1] * 1e3:.1f}"


def table(res):
    print("| direction | T (s) | variant | gait/cycle (mm) | spread | QS | stretch jump (mm, vs QS) "
          "| compress jump (mm, vs QS) | l_I, l_II at max / min command (mm) | slip/cycle (mm) "
          "| real time |")
    for r in sorted(res["runs"].values(), key=lambda r: (r["direction"], r["preset"], -r["period"])):
        if "error" in r:
            print(f"| {r['direction']} | {r['period']:g} | {r['preset']} | {r['error']} |")
            continue
        sj = "-" if r["stretch_jump"] is None else (
            f"{r['stretch_jump'] * 1e3:.1f} ({_mm(r['stretch_jump_error'])}) [{r['stretch_jumps_found']}]")
        cj = "-" if r["compress_jump"] is None else (
            f"{r['compress_jump'] * 1e3:.1f} ({_mm(r['compress_jump_error'])}) [{r['compress_jumps_found']}]")
        print(f"| {r['direction']} | {r['period']:g} | {r['preset']} | {r['gait_mean'] * 1e3:+.2f} | "
              f"{r['gait_spread'] * 1e3:.2f} | {r['qs_gait'] * 1e3:+.1f} | {sj} | {cj} | "
              f"{_turn(r)} | "
              f"{r['slip_per_cycle'] * 1e3:.2f} | {r['real_time_factor']:.1f}x |")


def plot(res):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2))
    for d, col in (("forward", "C0"), ("backward", "C3")):
        for preset, ls in (("balanced", "o-"), ("reference", "x--"), ("creep", "s-.")):
            rows = sorted((r for r in res["runs"].values() if r["direction"] == d
                           and r["preset"] == preset and "error" not in r),
                          key=lambda r: r["period"])
            if not rows:
                continue
            T = [r["period"] for r in rows]
            lab = f"{d} ({preset})"
            axes[0].semilogx(T, [r["gait_mean"] * 1e3 for r in rows], ls, color=col, label=lab)
            axes[2].semilogx(T, [r["slip_per_cycle"] * 1e3 for r in rows], ls, color=col, label=lab)
            for k, mk in (("stretch", "^"), ("compress", "v")):
                pts = [(r["period"], r[f"{k}_jump"] * 1e3) for r in rows if r[f"{k}_jump"] is not None]
                if pts and preset in ("balanced", "creep"):
                    axes[1].semilogx(*zip(*pts), mk + ("-" if preset == "balanced" else ":"),
                                     color=col, label=f"{d} {k} ({preset})")
        qs = QS_BIDIRECTIONAL[d]
        axes[0].axhline(qs["gait"] * 1e3 * (1 if d == "forward" else -1), color=col, lw=0.8, ls=":")
        for k in ("stretch_jump", "compress_jump"):
            axes[1].axhline(qs[k] * 1e3, color=col, lw=0.8, ls=":")
    axes[0].set_ylabel("displacement per cycle, mm (dotted: quasi-static)")
    axes[1].set_ylabel("actual total length at the jump, mm (dotted: QS)")
    axes[2].set_ylabel("slip per cycle at the anchor switches, mm")
    for ax in axes:
        ax.set_xlabel("actuation period T, s")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle("compliant bidirectional crawler: rate dependence")
    fig.tight_layout()
    save_figure(fig, PNG, dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main()
