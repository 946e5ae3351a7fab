"""Miura crawler (Section 5.6.1): does the closed loop hold for 600 s, and what turns it?

    .venv/bin/python benchmarks/crawler_turning.py --json              # ~6 min on one core
    .venv/bin/python benchmarks/crawler_turning.py --part levers       # ~2 min

``windows``: the default closed loop (seed 0, 100 s training, 15 s washout) for
``--closed-seconds`` (600), trained with the appendix's state noise 1e-3 and with 1e-2 (the
default): per 60 s window the phase-aligned MSE, the zero-crossing frequency of output 0
and the amplitude.

``levers``: teacher forcing (the gait signals from rest, ``--seconds`` 60) with a turn
input, heading change (deg per minute, the body axis's yaw, counter-clockwise positive)
and travel (mm per minute, centre of mass). The library's input (``MiuraCrawler.turn``:
the inner half's signals blended with their reverse) at several magnitudes and with other
ridge stiffness and ground friction, and, for comparison, inputs we tried and dropped,
defined here as small subclasses: a per-half gain (outer x (1 + u), inner x (1 - u)), the
inner half switched off (gain 1 - u on it only) and a phase shift between the halves
(u pi/4 each way); these rows keep the inner anchors on the outer half's timing
(``turn_anchor_lead=0``). Then the anchor lever (the library's default, lead pi/4): the
inner half's anchors switch early (``MiuraCrawler.anchor_switch_signal``), at several
inputs and leads, lag and inverted timing included.
Results: ``benchmarks/results/crawler_turning.json`` (written atomically).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import time

import numpy as np

from origami_mj.atomic import atomic_write_json
from origami_mj.robots.miura_crawler.robot import MiuraCrawler
from origami_mj.robots.reservoir_robot import phase_aligned_mse
from origami_mj.robots.windows import window_slices

HERE = os.path.dirname(os.path.abspath(__file__))


class _Gain(MiuraCrawler):
    """Per-half gain: outer half x (1 + u), inner x (1 - u) (u > 0: left is inner)."""

    def actuator_controls(self, z):
        z = np.asarray(z, dtype=float)
        halves = (z * (1.0 - self._turn), z * (1.0 + self._turn))
        return np.column_stack([self._ctrl_sign * h[self._ctrl_channel] for h in halves]).ravel()


class _InnerOff(MiuraCrawler):
    """The inner half's signals scaled by 1 - |u| (u = 1: inner half not actuated)."""

    def actuator_controls(self, z):
        z = np.asarray(z, dtype=float)
        u = self._turn
        halves = (z * (1.0 - max(u, 0.0)), z * (1.0 - max(-u, 0.0)))
        return np.column_stack([self._ctrl_sign * h[self._ctrl_channel] for h in halves]).ravel()


class _Phase(MiuraCrawler):
    """The left half's wave advanced by u pi/4 rad, the right half's delayed by u pi/4."""

    def actuator_controls(self, z):
        z = np.asarray(z, dtype=float)

        def shift(th):  # z1 leads z0 by pi/2: a rotation of the pair shifts the phase
            return np.array([math.cos(th) * z[0] + math.sin(th) * z[1],
                             math.cos(th) * z[1] - math.sin(th) * z[0]])
        halves = (shift(self._turn * math.pi / 4), shift(-self._turn * math.pi / 4))
        return np.column_stack([self._ctrl_sign * h[self._ctrl_channel] for h in halves]).ravel()


LEVERS = [
    ("straight", MiuraCrawler, 0.0, {"turn_anchor_lead": 0.0}),
    ("mix", MiuraCrawler, 0.5, {"turn_anchor_lead": 0.0}),
    ("mix", MiuraCrawler, -0.5, {"turn_anchor_lead": 0.0}),
    ("mix", MiuraCrawler, 0.35, {"turn_anchor_lead": 0.0}),
    ("mix", MiuraCrawler, 0.65, {"turn_anchor_lead": 0.0}),
    ("mix", MiuraCrawler, 1.0, {"turn_anchor_lead": 0.0}),
    ("mix, ridge stiffness 1 (not 10)", MiuraCrawler, 0.5, {"turn_anchor_lead": 0.0, "ridge_stiffness": 1.0}),
    ("mix, friction 0.3", MiuraCrawler, 0.5, {"turn_anchor_lead": 0.0, "friction": 0.3}),
    ("mix, frequency 1 Hz", MiuraCrawler, 0.5, {"turn_anchor_lead": 0.0, "frequency": 1.0}),
    ("gain", _Gain, 0.3, {"turn_anchor_lead": 0.0}),
    ("gain", _Gain, 0.6, {"turn_anchor_lead": 0.0}),
    ("inner off", _InnerOff, 1.0, {"turn_anchor_lead": 0.0}),
    ("phase", _Phase, 1.0, {"turn_anchor_lead": 0.0}),
    # the library's default since the anchor lever: the inner anchors switch early
    ("mix + inner anchors lead pi/4", MiuraCrawler, 1.0, {}),
    ("mix + inner anchors lead pi/4", MiuraCrawler, -1.0, {}),
    ("mix + inner anchors lead pi/4", MiuraCrawler, 0.6, {}),
    ("mix + inner anchors lead pi/4", MiuraCrawler, 0.4, {}),
    ("mix + inner anchors lead pi/6", MiuraCrawler, 1.0, {"turn_anchor_lead": math.pi / 6}),
    ("mix + inner anchors lead pi/3", MiuraCrawler, 1.0, {"turn_anchor_lead": math.pi / 3}),
    ("mix + inner anchors lag pi/4", MiuraCrawler, 1.0, {"turn_anchor_lead": -math.pi / 4}),
    ("mix + inner anchors inverted (pi)", MiuraCrawler, 1.0, {"turn_anchor_lead": math.pi}),
]


def teacher_heading(cls, turn, seconds, **kw) -> dict:
    robot = cls(seed=0, **kw)
    robot.turn = turn
    n = int(round(seconds / robot.sample_period))
    t0 = time.perf_counter()
    rec = robot.run(n, targets=robot.targets(np.arange(n) * robot.sample_period),
                    record_every=10)
    wall = time.perf_counter() - t0
    per = max(1, int(round(1.0 / (robot.frequency * robot.sample_period * 10))))
    yaw = robot.body_yaw(rec.qpos)
    d = rec.com[-1] - rec.com[0]
    return {"heading_deg_per_min": math.degrees(yaw[-per:].mean() - yaw[:per].mean())
            * 60.0 / seconds,
            "travel_mm_per_min": 1e3 * float(np.hypot(d[0], d[1])) * 60.0 / seconds,
            "anchored_fraction": float(rec.anchored.mean()), "wall_seconds": wall}


def levers(seconds: float) -> list:
    out = []
    for name, cls, turn, kw in LEVERS:
        row = {"input": name, "turn": turn, **kw, **teacher_heading(cls, turn, seconds, **kw)}
        print(f"{name:32s} u={turn:+.2f}: {row['heading_deg_per_min']:+6.1f} deg/min, "
              f"{row['travel_mm_per_min']:5.1f} mm/min", flush=True)
        out.append(row)
    return out


def windows(closed_seconds: float) -> dict:
    out = {}
    for noise in (1e-3, 1e-2):
        robot = MiuraCrawler(seed=0)
        rep, _, cl = robot.experiment(closed_seconds=closed_seconds, noise=noise)
        dt = robot.sample_period
        rows = []
        for sl in window_slices(len(cl.time), dt, 60.0):
            z = cl.outputs[sl, 0]
            up = np.flatnonzero((z[:-1] < 0) & (z[1:] >= 0))
            rows.append({
                "mse_phase_aligned": phase_aligned_mse(cl.outputs[sl], cl.time[sl],
                                                       robot.targets, robot.frequency, dt),
                "frequency": (len(up) - 1) / ((up[-1] - up[0]) * dt),
                "amplitude": float(np.ptp(z) / 2),
                "displacement_mm": 1e3 * float(cl.com[sl][-1, 1] - cl.com[sl][0, 1]),
            })
        out[f"{noise:g}"] = {"windows": rows, "heading_change_deg": rep["heading_change_deg"],
                             "real_time_factor": rep["real_time_factor"]}
        pm = [r["mse_phase_aligned"] for r in rows]
        print(f"noise {noise:g}: phase-aligned MSE per minute {pm[0]:.1e} .. max "
              f"{max(pm):.1e} (max/first {max(pm) / pm[0]:.1f})", flush=True)
    return out


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--part", choices=["all", "windows", "levers"], default="all")
    p.add_argument("--seconds", type=float, default=60.0, help="teacher forcing per lever, s")
    p.add_argument("--closed-seconds", type=float, default=600.0)
    p.add_argument("--out", default=os.path.join(HERE, "results", "crawler_turning.json"))
    p.add_argument("--json", action="store_true")
    args = p.parse_args(argv)
    res = {"seconds": args.seconds, "closed_seconds": args.closed_seconds}
    if args.part in ("all", "levers"):
        res["levers"] = levers(args.seconds)
    if args.part in ("all", "windows"):
        res["windows"] = windows(args.closed_seconds)
    atomic_write_json(args.out, res, indent=2)  # with provenance under benchmarks/results
    if args.json:
        print(json.dumps(res, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
