"""Ground robots (Section 5.6): speed with and without contact, and accuracy vs timestep.

    .venv/bin/python benchmarks/ground_robots.py --json        # ~2 min on one core
    .venv/bin/python benchmarks/ground_robots.py --seconds 5   # quicker

For the Miura crawler and the quadruped (trot) the same teacher-forced scenario is run
(``--seconds`` of the gait signals from rest, anchors switching every 10 ms):

* ``contact``: the default, ground contact of every vertex plus anchors;
* ``no_anchors``: contact, no anchors (what the anchors' equality rows cost);
* ``no_contact``: no ground at all (the lattice, gravity and sensors only);

each timed in the same process, reported as simulated seconds per wall second
(real-time factor) and as the ratio to ``no_contact``. Then the crawler's scenario at
timesteps 5, 2.5, 2 (default), 1 ms against a 0.5 ms reference: the max crease-angle error,
the centre-of-mass error and the scene's outcome (displacement along +y).
Results: ``benchmarks/results/ground_robots.json``.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time

import numpy as np

from origami_mj.atomic import atomic_write_json

HERE = os.path.dirname(os.path.abspath(__file__))


def _robot(name, **kw):
    if name == "crawler":
        from origami_mj.robots.miura_crawler.robot import MiuraCrawler

        return MiuraCrawler(**kw)
    from origami_mj.robots.quadruped.robot import OrigamiQuadruped

    # the text's design (appendix material, 1 ms): the walking design's cost is in
    # benchmarks/quadruped_walking.py
    return OrigamiQuadruped(gait="trot", design="text", friction=0.05, **kw)


def _teacher(robot, seconds):
    n = int(round(seconds / robot.sample_period))
    z = robot.targets(np.arange(n) * robot.sample_period)
    t0 = time.perf_counter()
    rec = robot.run(n, targets=z)
    return rec, time.perf_counter() - t0


def speed(seconds: float) -> dict:
    out = {}
    variants = {"contact": {}, "no_anchors": {"anchors": False}, "no_contact": {"contact": False}}
    for name in ("crawler", "quadruped"):
        row = {}
        for label, kw in variants.items():
            robot = _robot(name, **kw)
            _, wall = _teacher(robot, seconds)
            row[label] = {"wall_seconds": wall, "real_time_factor": seconds / wall,
                          "nv": int(robot.model.nv), "nodes": int(robot.pattern.n_nodes)}
        base = row["no_contact"]["wall_seconds"]
        for label in row:
            row[label]["cost_vs_no_contact"] = row[label]["wall_seconds"] / base
        out[name] = row
    return out


def accuracy(seconds: float) -> dict:
    ref_robot = _robot("crawler", timestep=0.0005)
    ref, _ = _teacher(ref_robot, seconds)
    rows = []
    from origami_mj.simulation.simulator import DivergenceError

    for dt in (0.005, 0.0025, 0.002, 0.001):
        robot = _robot("crawler", timestep=dt)
        try:
            rec, wall = _teacher(robot, seconds)
        except DivergenceError as exc:
            rows.append({"timestep": dt, "diverged": str(exc)[:200]})
            continue
        rows.append({
            "timestep": dt, "wall_seconds": wall, "real_time_factor": seconds / wall,
            "max_crease_error_rad": float(np.max(np.abs(rec.states - ref.states))),
            "max_com_error_m": float(np.max(np.abs(rec.com - ref.com))),
            "displacement_m": float(rec.com[-1, 1] - rec.com[0, 1]),
        })
    return {"reference_timestep": 0.0005,
            "reference_displacement_m": float(ref.com[-1, 1] - ref.com[0, 1]),
            "rows": rows}


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--seconds", type=float, default=20.0)
    p.add_argument("--accuracy-seconds", type=float, default=10.0)
    p.add_argument("--out", default=os.path.join(HERE, "results", "ground_robots.json"))
    p.add_argument("--json", action="store_true")
    args = p.parse_args(argv)
    res = {"seconds": args.seconds, "speed": speed(args.seconds),
           "accuracy_crawler": accuracy(args.accuracy_seconds)}
    os.makedirs(os.path.dirname(args.out), exist_ok=True)
    atomic_write_json(args.out, res, indent=2)
    if args.json:
        print(json.dumps(res, indent=2))
    else:
        for name, row in res["speed"].items():
            for label, r in row.items():
                print(f"{name:10s} {label:11s} {r['real_time_factor']:6.1f}x real time "
                      f"({r['cost_vs_no_contact']:.2f}x the no-contact cost)")
        for r in res["accuracy_crawler"]["rows"]:
            if "diverged" in r:
                print(f"crawler dt {r['timestep'] * 1e3:g} ms: diverged")
                continue
            print(f"crawler dt {r['timestep'] * 1e3:g} ms: {r['real_time_factor']:.1f}x, crease "
                  f"err {r['max_crease_error_rad']:.2e} rad, com err {r['max_com_error_m']:.2e} m")
    return 0


if __name__ == "__main__":
    sys.exit(main())
