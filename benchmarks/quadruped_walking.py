"""Quadruped walking (Section 5.6.2 on friction): what each design lever contributes.

    .venv/bin/python benchmarks/quadruped_walking.py ablation --json     # ~10 min, one core
    .venv/bin/python benchmarks/quadruped_walking.py gaits --json        # closed loops, ~6 min
    .venv/bin/python benchmarks/quadruped_walking.py long --seconds 600  # 600 s trot, ~40 min

``ablation``: each row is the walking design with one lever changed (or the text's design),
teacher-forced with its gait signals from rest for ``--seconds`` (6 s): the speed along +x
over the last two thirds (the first third starts the gait from rest), in mm/s and body
lengths/s, the heading change (deg, counter-clockwise positive), the body's lowest clearance
(mm) and the centre of mass's lowest height over its start. Teacher forcing is what the
closed loop reproduces (the ``gaits`` table); it isolates the mechanism from the reservoir.

``gaits``: the reservoir closed loop of each gait with the walking defaults (the CLI's
``origami-mj robot quadruped --gait G``), plus a trot -> walk -> bound switching run and a
lateral push.

``long``: one closed-loop trot of ``--seconds`` with its phase-aligned MSE and leg lag errors
in every 60 s window.

Each finished row is appended to ``benchmarks/results/quadruped_walking_<mode>.jsonl`` as
it completes (a re-run skips rows already there: delete the file to re-measure).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
RESULTS = os.path.join(HERE, "results")

APPENDIX_INERTIA = {"node_mass": 0.01, "gravity": (0.0, 0.0, -9.81e-3), "timestep": 0.005}
"""The appendix material's own mass and gravity (the same weight; the ground's grip mu g is
1000x weaker), at the 5 ms step its slower dynamics allow."""

LEVERS = [
    ("walking design (default): trot", {}),
    ("walking design: walk", {"gait": "walk"}),
    ("walking design: bound", {"gait": "bound"}),
    ("text design on the same paper-light material (one group per leg, 1 Hz, W 0.5)",
     {"design": "text", "node_mass": 1e-5, "gravity": (0.0, 0.0, -9.81), "timestep": 1.25e-4}),
    ("swing group only (no lift group)", {"leg_creases": "hip"}),
    ("lift group only (swing signals zero)", {"_scale": [0.0] * 4 + [1.0] * 4}),
    ("lift phase 0 (lift in phase with swing)", {"lift_phase": 0.0}),
    ("lift phase pi/2", {"lift_phase": 0.5 * math.pi}),
    ("lift phase -pi/2", {"lift_phase": -0.5 * math.pi}),
    ("lift phase 5pi/4 (pi/4 + pi)", {"lift_phase": 1.25 * math.pi}),
    ("frequency 1 Hz", {"frequency": 1.0}),
    ("frequency 2 Hz", {"frequency": 2.0}),
    ("swing W 0.5 rad", {"feedback_weights": 0.5}),
    ("swing W 1.5 rad", {"feedback_weights": 1.5}),
    ("lift W 0.25 rad", {"lift_weight": 0.25}),
    ("lift W 1.0 rad", {"lift_weight": 1.0}),
    ("friction 0.2", {"friction": 0.2}),
    ("friction 0.6", {"friction": 0.6}),
    ("friction 0 (control)", {"friction": 0.0}),
    ("feet 1 mm spheres (0.5 mm default)", {"node_radius": 1e-3}),
    ("hinges 5x the appendix material (10x default)", {"stiffness_scale": 5.0}),
    ("appendix mass and gravity (10 g vertices, 9.81e-3 m/s^2: same weight, mu g 1000x lower), 5 ms",
     APPENDIX_INERTIA),
    ("text's ideal foot anchors on, friction 0.4", {"anchors": True}),
]


def _done(path) -> dict:
    rows = {}
    if os.path.exists(path):
        with open(path) as fh:
            for line in fh:
                line = line.strip()
                if line:
                    r = json.loads(line)
                    rows[r["label"]] = r
    return rows


def _append(path, row) -> None:
    # one complete line per finished row: an interrupted study keeps what it finished
    from origami_mj.atomic import append_line

    append_line(path, json.dumps(row))  # one write + fsync, with provenance under results/


def teacher_row(label, kw, seconds) -> dict:
    from origami_mj.robots.quadruped.robot import OrigamiQuadruped

    kw = dict(kw)
    scale = np.asarray(kw.pop("_scale", 1.0))
    gait = kw.pop("gait", "trot")
    t0 = time.perf_counter()
    robot = OrigamiQuadruped(gait=gait, **kw)
    robot.reset()
    n = int(round(seconds / robot.sample_period))
    z = robot.targets(np.arange(n) * robot.sample_period) * scale
    run, headings, body = robot._tracked_run(n, targets=z)
    wall = time.perf_counter() - t0
    k = n // 3
    v = (run.com[-1, 0] - run.com[k, 0]) / ((n - 1 - k) * robot.sample_period)
    return {
        "label": label, "gait": gait, "seconds": seconds, "kwargs": {k_: v_ for k_, v_ in kw.items()},
        "speed_mm_per_s": 1e3 * v,
        "speed_body_lengths_per_s": v / robot.body_length,
        "displacement_mm": 1e3 * (run.com[-1, 0] - run.com[0, 0]),
        "lateral_mm": 1e3 * (run.com[-1, 1] - run.com[0, 1]),
        "heading_change_deg": math.degrees(headings[-1] - headings[0]),
        "body_min_height_mm": 1e3 * float(body.min()),
        "com_min_over_start": float(run.com[:, 2].min() / run.com[0, 2]),
        "timestep": robot.scene.timestep,
        "real_time_factor": seconds / wall,
    }


def closed_row(label, gait, seconds, switch=None, push=0.0) -> dict:
    from origami_mj.robots.quadruped.robot import OrigamiQuadruped

    robot = OrigamiQuadruped(gait=gait)
    rep, _, _ = robot.experiment(closed_seconds=seconds, switch_to=switch, push=push)
    rep["label"] = label
    return rep


def markdown(mode, rows) -> str:
    """The docs/lab-log.md table of ``rows`` (as measured; nothing is run)."""
    if mode == "ablation":
        out = ["| lever (walking design, trot, unless stated) | mm/s | body lengths/s | heading "
               "change | body clearance (min) | CoM low / start | step | real time |",
               "|---|---|---|---|---|---|---|---|"]
        for r in rows:
            out.append(f"| {r['label']} | {r['speed_mm_per_s']:+.2f} | "
                       f"{r['speed_body_lengths_per_s']:+.3f} | {r['heading_change_deg']:+.1f} deg | "
                       f"{r['body_min_height_mm']:.2f} mm | {r['com_min_over_start']:.2f} | "
                       f"{1e3 * r['timestep']:g} ms | {r['real_time_factor']:.2f}x |")
        return "\n".join(out)
    out = ["| run | closed loop | mm/s | body lengths/s | heading change (max excursion) | "
           "phase-aligned MSE | leg lag errors (rad) | body clearance | real time |",
           "|---|---|---|---|---|---|---|---|---|"]
    from origami_mj.robots.quadruped.robot import expected_lags

    for r in rows:
        err = np.abs(np.angle(np.exp(1j * (np.asarray(r["phase_lags"])
                                           - np.asarray(r["phase_lags_expected"])))))
        out.append(f"| {r['label']} | {r['closed_seconds']:g} s | {1e3 * r['mean_speed']:+.2f} | "
                   f"{r['speed_body_lengths_per_s']:+.3f} | {r['heading_change_deg']:+.1f} deg "
                   f"({r['max_heading_change_deg']:.1f}) | {r['mse_phase_aligned']:.1e} | "
                   f"{', '.join(f'{e:.2f}' for e in err)} | {1e3 * r['body_min_height']:.2f} mm | "
                   f"{r['real_time_factor']:.2f}x |")
        for part in r.get("parts", [])[1:]:
            perr = np.abs(np.angle(np.exp(1j * (np.asarray(part["phase_lags"])
                                                - expected_lags(part["gait"])))))
            out.append(f"| ... then {part['gait']} (from {part['at']:.0f} s) | {part['seconds']:.0f} s | "
                       f"{1e3 * part['displacement'] / part['seconds']:+.2f} | "
                       f"{part['speed_body_lengths_per_s']:+.3f} | {part['heading_change_deg']:+.1f} deg | "
                       f"{part['mse_phase_aligned']:.1e} | {', '.join(f'{e:.2f}' for e in perr)} | | |")
        if "push" in r:
            p = r["push"]
            out.append(f"| ... after the push ({p['impulse']:g} N s at {p['at']:.1f} s, "
                       f"{1e3 * p['lateral_shift']:+.1f} mm sideways) | | | "
                       f"{p['speed_after_body_lengths_per_s']:+.3f} | | {p['mse_phase_aligned']:.1e} | | | |")
        if mode == "long":
            out.append("")
            out.append("| window | MSE | phase-aligned MSE | leg lag errors (rad) |")
            out.append("|---|---|---|---|")
            for w in r["mse_windows"]:
                out.append(f"| {w['start']:.0f}-{w['stop']:.0f} s | {w['mse']:.2e} | "
                           f"{w['mse_phase_aligned']:.2e} | "
                           f"{', '.join(f'{e:.3f}' for e in w['lag_errors'])} |")
    return "\n".join(out)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("mode", choices=["ablation", "gaits", "long"])
    ap.add_argument("--seconds", type=float, default=None,
                    help="ablation: teacher-forced s per row (6); gaits: closed-loop s (20); "
                         "long: closed-loop s (600)")
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--markdown", action="store_true",
                    help="print the docs/lab-log.md table of the rows measured so far (runs nothing)")
    args = ap.parse_args(argv)
    os.makedirs(RESULTS, exist_ok=True)
    path = os.path.join(RESULTS, f"quadruped_walking_{args.mode}.jsonl")
    done = _done(path)
    if args.markdown:
        print(markdown(args.mode, list(done.values())))
        return 0
    from tqdm import tqdm

    if args.mode == "ablation":
        seconds = 6.0 if args.seconds is None else args.seconds
        jobs = [(lab, (lambda lab=lab, kw=kw: teacher_row(lab, kw, seconds))) for lab, kw in LEVERS]
    elif args.mode == "gaits":
        seconds = 20.0 if args.seconds is None else args.seconds
        jobs = [(f"closed loop: {g}", (lambda g=g: closed_row(f"closed loop: {g}", g, seconds)))
                for g in ("trot", "walk", "bound")]
        jobs.append(("trot -> walk -> bound", lambda: closed_row(
            "trot -> walk -> bound", "trot", max(3 * seconds / 2, 30.0), ["walk", "bound"])))
        jobs.append(("trot, lateral push 2e-5 N s", lambda: closed_row(
            "trot, lateral push 2e-5 N s", "trot", seconds, push=2e-5)))
    else:
        seconds = 600.0 if args.seconds is None else args.seconds
        jobs = [(f"closed loop trot {seconds:g} s", lambda: closed_row(
            f"closed loop trot {seconds:g} s", "trot", seconds))]
    rows = []
    for label, job in tqdm(jobs, desc=f"quadruped {args.mode}", file=sys.stderr):
        if label not in done:
            done[label] = job()
            _append(path, done[label])
        rows.append(done[label])
    if args.json:
        print(json.dumps(rows, indent=2))
    else:
        for r in rows:
            if "speed_mm_per_s" in r:
                print(f"{r['label'][:70]:70s} {r['speed_mm_per_s']:7.2f} mm/s "
                      f"{r['speed_body_lengths_per_s']:6.3f} BL/s {r['heading_change_deg']:6.1f} deg "
                      f"body {r['body_min_height_mm']:5.2f} mm")
            else:
                print(f"{r['label'][:40]:40s} {r['speed_body_lengths_per_s']:6.3f} BL/s "
                      f"mse_pa {r['mse_phase_aligned']:.2e} heading {r['heading_change_deg']:6.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
