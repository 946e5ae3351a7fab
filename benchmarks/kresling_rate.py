"""How the Kresling crawler's gait depends on the actuation rate (issue 5).

    .venv/bin/python benchmarks/kresling_rate.py [--periods 32 16 8 4 2 1 0.5] [--json]

The text (Section 3.4.2) says the actuation cycle, and so the gait length, does not
depend on the rate of stretching and compressing. This sweeps the triangle wave's period
of the default crawler (``balanced`` preset, 3 cycles; cycles 2-3 are reported) and
records, per period and per cut-off margin (0: the anchors touch the pipe exactly at the
lengths of points c and d, as the text designs them; +1 mm: a little earlier), gait per cycle, the module's measured total length at the stretch
and the compress snap-through against the quasi-static prediction (Appendix B path with
Segment II's floor), the slip of the anchors at each switch, and the wall time. Each
period's result is appended to ``benchmarks/results/kresling_rate.jsonl`` as it finishes
and a rerun skips the periods already there; the plot is ``kresling_rate.png``.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import os
import time

import numpy as np
from tqdm import tqdm

import origami_mj  # noqa: F401
from origami_mj.atomic import append_line, save_figure
from origami_mj.robots.kresling_crawler.model import KreslingModuleSpec
from origami_mj.robots.kresling_crawler.robot import KreslingCrawler, gait_analysis, quasi_static_cycle

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "results")


def quasi_static() -> dict:
    """Jump locations and gait of the Appendix B path for the crawler's module, m."""
    cyc = quasi_static_cycle()
    return {"stretch_jump": cyc.points["c"]["total_length"],
            "compress_jump": cyc.points["f"]["total_length"], "gait": cyc.gait_length}


def one_period(period: float, margin: float = 0.0, cycles: int = 3) -> dict:
    spec = KreslingModuleSpec()
    spec = dataclasses.replace(spec, cutoff_lengths=tuple(x + margin for x in spec.cutoff_lengths))
    c = KreslingCrawler(spec, cycle_period=period, preset="balanced")
    rec = c.run(cycles=cycles)
    g = gait_analysis(rec)
    big = [e for e in g["snap_throughs"] if max(abs(x) for x in e["segment_change"]) > 0.015]
    late = [e for e in big if e["time"] > 0.25 * period + period]  # cycles 2..
    return {
        "period": period,
        "cutoff_margin": margin,
        "gait_lengths": g["gait_lengths"],
        "gait": float(np.mean(g["gait_lengths"][1:])),
        "stretch_jumps": [e["module_length"] for e in late if e["segment_change"][0] > 0],
        "compress_jumps": [e["module_length"] for e in late if e["segment_change"][0] < 0],
        "snap_events_per_cycle": len(g["snap_throughs"]) / cycles,
        "switch_slips": g.get("switch_slips"),
        "slip_per_cycle": g.get("slip_per_cycle"),
        "unanchored_fraction": g["unanchored_fraction"],
        "tail_backslip": g["tail_backslip"],
        "wall_seconds": rec.wall_seconds,
    }


def plot(rows, qs, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 3.8))
    for margin in sorted({r["cutoff_margin"] for r in rows}):
        rs = sorted((r for r in rows if r["cutoff_margin"] == margin), key=lambda r: r["period"])
        T = [r["period"] for r in rs]
        lab = f"cut-offs +{margin * 1e3:g} mm"
        a.semilogx(T, [r["gait"] * 1e3 for r in rs], "o-", label=f"gait, {lab}")
        a.semilogx(T, [r["unanchored_fraction"] * 100 for r in rs], "s:",
                   label=f"% of time unanchored, {lab}")
        for key, mk in (("stretch_jumps", "o-"), ("compress_jumps", "s-")):
            b.semilogx(T, [np.mean(r[key]) * 1e3 if r[key] else np.nan for r in rs], mk,
                       label=f"{key[:-6]} jump, {lab}")
    a.axhline(qs["gait"] * 1e3, color="k", ls="--", lw=1, label="quasi-static gait (Appendix B)")
    a.set_xlabel("actuation period (s)")
    a.set_ylabel("mm per cycle / %")
    a.legend(fontsize=7)
    a.set_title("gait length against rate")
    for key in ("stretch_jump", "compress_jump"):
        b.axhline(qs[key] * 1e3, color="k", ls="--", lw=1)
    b.set_xlabel("actuation period (s)")
    b.set_ylabel("module length at the jump (mm)")
    b.set_title("jump locations (dashed: quasi-static)")
    b.legend(fontsize=8)
    fig.tight_layout()
    save_figure(fig, path, dpi=120)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--periods", type=float, nargs="+", default=[32, 16, 8, 4, 2, 1, 0.5])
    ap.add_argument("--cutoff-margins", type=float, nargs="+", default=[0.0, 0.002],
                    help="m added to both anchors' cut-off lengths (0: the text's design)")
    ap.add_argument("--out", default=os.path.join(OUT, "kresling_rate.jsonl"))
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    os.makedirs(os.path.dirname(args.out), exist_ok=True)
    done = {}
    if os.path.exists(args.out):
        with open(args.out) as f:
            for line in f:
                try:
                    r = json.loads(line)
                except json.JSONDecodeError:  # a half-written last line
                    continue
                done[(r["period"], r["cutoff_margin"])] = r
    t0 = time.perf_counter()
    todo = [(p, m) for m in args.cutoff_margins for p in args.periods if (p, m) not in done]
    for T, margin in tqdm(todo, desc="runs"):
        r = one_period(T, margin)
        done[(T, margin)] = r
        append_line(args.out, json.dumps(r))
    qs = quasi_static()
    rows = [done[(p, m)] for m in args.cutoff_margins for p in args.periods]
    plot(rows, qs, os.path.splitext(args.out)[0] + ".png")
    res = {"quasi_static": qs, "rows": rows, "wall_seconds": time.perf_counter() - t0}
    if args.json:
        print(json.dumps(res, indent=2))
        return
    print(f"quasi-static: gait {qs['gait'] * 1e3:.1f} mm, jumps {qs['stretch_jump'] * 1e3:.1f} / "
          f"{qs['compress_jump'] * 1e3:.1f} mm")
    for r in rows:
        sj = np.mean(r["stretch_jumps"]) * 1e3 if r["stretch_jumps"] else float("nan")
        cj = np.mean(r["compress_jumps"]) * 1e3 if r["compress_jumps"] else float("nan")
        slip = r.get("slip_per_cycle")
        print(f"+{r['cutoff_margin'] * 1e3:g} mm  T = {r['period']:5.2f} s  gait {r['gait'] * 1e3:6.2f} mm  jumps {sj:6.2f} / {cj:6.2f} mm  "
              f"snap events/cycle {r['snap_events_per_cycle']:.1f}  "
              f"slip/cycle {'-' if slip is None else f'{slip * 1e3:.2f} mm'}  "
              f"unanchored {r['unanchored_fraction'] * 100:.0f} %")


if __name__ == "__main__":
    main()
