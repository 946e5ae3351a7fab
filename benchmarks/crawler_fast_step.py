"""The Miura crawler's speed levers, accuracy against time: the physics step, the closed
loop at each step, and MiuraCrawler-v0's env steps per second beside the reference model.

    .venv/bin/python benchmarks/crawler_fast_step.py closed [--seeds 0 1 2]   # ~2-6 min
    .venv/bin/python benchmarks/crawler_fast_step.py long                     # 600 s loops, ~4 min
    .venv/bin/python benchmarks/crawler_fast_step.py rate [--rounds 3]        # ~1 min
    .venv/bin/python benchmarks/crawler_fast_step.py MODE --markdown          # the tables

``closed``: ``MiuraCrawler(timestep=dt, friction_cone=c, seed=s).experiment(
closed_seconds=60, turn=u)`` (100 s of teacher forcing, 15 s washout, 60 s of closed loop)
for each lever (:data:`LEVERS`): dt 2 ms (the robot's default, the env's reference), 5 ms
(``preset='fast'``) and 10 ms (one step per sample period) under MuJoCo's pyramidal
friction cone, and 10 ms under the elliptic cone (the env's default), u in 0, +1, -1:
speed, heading change per minute, the segments' phase lags, the phase-aligned MSE, wall
seconds. ``long``: the same at 10 ms (both cones) and 2 ms for 600 s of closed loop
(u = 0), with its per-minute windows. ``rate``: the env's steps/s at each lever (one
process, seeded uniform random actions, ``env_steps.py``'s loop), timed in rounds that
alternate with ``env_steps.py``'s fixed reference model: the ratio to it is what compares
across machines and loads.

Records: ``benchmarks/results/crawler_fast_step_{closed,long,rate}.jsonl``, a row appended as
it finishes (``closed`` and ``long`` skip the rows already there; ``rate`` starts afresh).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time

import numpy as np

from origami_mj.atomic import append_line
from origami_mj.robots.miura_crawler import MiuraCrawler

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from env_steps import env_steps_per_second, reference_steps_per_second  # noqa: E402
from quadruped_fast_levers import done_rows  # noqa: E402  (the records by key)

RESULTS = os.path.join(HERE, "results")
#: (timestep s, friction cone) -> label
LEVERS = {(0.002, "pyramidal"): "2 ms (the robot's default; the env's reference)",
          (0.005, "pyramidal"): "5 ms (`fast`)",
          (0.01, "pyramidal"): "10 ms (one step per sample)",
          (0.01, "elliptic"): "10 ms, elliptic cone (the env's default)"}


def _key(dt: float, cone: str, *rest) -> str:
    # the pyramidal rows keep the keys they had before the cone was a lever
    return "_".join([f"{dt:g}", *rest] + ([] if cone == "pyramidal" else [cone]))


def closed_row(dt: float, turn: float, seed: int, closed_seconds: float = 60.0,
               cone: str = "pyramidal") -> dict:
    report, _, _ = MiuraCrawler(timestep=dt, friction_cone=cone, seed=seed).experiment(
        closed_seconds=closed_seconds, turn=turn)
    row = {"key": _key(dt, cone, f"{turn:+g}", str(seed), f"{closed_seconds:g}"),
           "timestep": dt, "friction_cone": cone, "turn": turn, "seed": seed,
           "closed_seconds": closed_seconds}
    for k in ("mean_speed", "path_speed", "heading_rate_deg_per_min", "phase_lags",
              "mse_phase_aligned", "mse", "train_mse", "wall_seconds", "real_time_factor"):
        row[k] = report[k]
    row["windows_phase_aligned_mse"] = [w["mse_phase_aligned"] for w in report["mse_windows"]]
    return row


def rate_rows(rounds: int, seconds: float) -> list[dict]:
    rows = []
    for k in range(rounds):
        for dt, cone in LEVERS:
            ref_a = reference_steps_per_second(1.0)
            r = env_steps_per_second("origami_mj/MiuraCrawler-v0", seconds,
                                     kwargs={"timestep": dt, "friction_cone": cone})
            ref_b = reference_steps_per_second(1.0)
            ref = 0.5 * (ref_a + ref_b)
            rows.append({"key": _key(dt, cone, str(k)), "timestep": dt,
                         "friction_cone": cone, "round": k,
                         "env_steps_per_s": r["env_steps_per_s"],
                         "reference_steps_per_s": ref,
                         "ratio_to_reference": r["env_steps_per_s"] / ref,
                         "load_average": list(os.getloadavg()),
                         "date": time.strftime("%Y-%m-%d %H:%M:%S %Z")})
            print(json.dumps(rows[-1]), flush=True)
    return rows


def markdown(mode: str, rows: dict) -> str:
    if mode == "rate":
        out = ["| step | env steps/s (rounds) | ratio to reference (rounds) | median ratio |",
               "|---|---|---|---|"]
        for (dt, cone), label in LEVERS.items():
            rs = [r for r in rows.values()
                  if r["timestep"] == dt and r.get("friction_cone", "pyramidal") == cone]
            if rs:
                ratios = [r["ratio_to_reference"] for r in rs]
                rates = ", ".join(f"{r['env_steps_per_s']:.0f}" for r in rs)
                out.append(f"| {label} | {rates} | {', '.join(f'{x:.2e}' for x in ratios)} | "
                           f"{np.median(ratios):.2e} |")
        return "\n".join(out)
    out = ["| step | cone | u | seed | speed (mm/s) | heading per 60 s | phase-aligned MSE | "
           "segment lags (rad) | wall (s) |", "|---|---|---|---|---|---|---|---|---|"]
    for r in sorted(rows.values(), key=lambda r: (r["turn"] != 0, -r["turn"], r["seed"],
                                                  r["timestep"], r.get("friction_cone", ""))):
        out.append(f"| {1e3 * r['timestep']:g} ms | {r.get('friction_cone', 'pyramidal')} | "
                   f"{r['turn']:+g} | {r['seed']} | "
                   f"{1e3 * r['mean_speed']:+.3f} | {r['heading_rate_deg_per_min']:+.1f} deg | "
                   f"{r['mse_phase_aligned']:.1e} | "
                   f"{', '.join(f'{x:+.2f}' for x in r['phase_lags'])} | "
                   f"{r['wall_seconds']:.0f} |")
        if mode == "long":
            w = r["windows_phase_aligned_mse"]
            out.append(f"| | | | | per-minute phase-aligned MSE: "
                       f"{', '.join(f'{x:.1e}' for x in w)}; plain MSE {r['mse']:.1e} | | | |")
    return "\n".join(out)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("mode", choices=("closed", "long", "rate"))
    ap.add_argument("--seeds", type=int, nargs="*", default=[0])
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--seconds", type=float, default=3.0, help="wall seconds per rate run")
    ap.add_argument("--markdown", action="store_true")
    args = ap.parse_args(argv)
    path = os.path.join(RESULTS, f"crawler_fast_step_{args.mode}.jsonl")
    if not args.markdown:
        if args.mode == "rate":
            if os.path.exists(path):
                os.remove(path)  # timings: a fresh measurement each run
            for row in rate_rows(args.rounds, args.seconds):
                append_line(path, json.dumps(row))
        else:
            done = done_rows(path)
            long = [(0.01, "elliptic"), (0.01, "pyramidal"), (0.002, "pyramidal")]
            todo = ([(dt, c, 0.0, s, 600.0) for s in args.seeds for dt, c in long]
                    if args.mode == "long" else
                    [(dt, c, u, s, 60.0) for s in args.seeds for u in (0.0, 1.0, -1.0)
                     for dt, c in LEVERS])
            for dt, c, u, s, secs in todo:
                if _key(dt, c, f"{u:+g}", str(s), f"{secs:g}") in done:
                    continue
                row = closed_row(dt, u, s, secs, c)
                append_line(path, json.dumps(row))
                print(json.dumps(row), flush=True)
    print(markdown(args.mode, done_rows(path)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
