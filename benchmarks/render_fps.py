"""Frames per second of the renderer at 640x480 with and without the picture effects.

    .venv/bin/python benchmarks/render_fps.py            # ~1 min; --json for the numbers

The 9 x 9 Table 5.1 sheet (seed 0), one state, headless (MUJOCO_GL, default EGL). Each
configuration gets a warm-up frame, then ``--frames`` frames; the configurations are
interleaved over ``--rounds`` rounds and the median per configuration is reported with
its ratio to the old look (black background, one flex colour). Rendering uses a drawing
twin: the simulation's own step cost is measured beside it to show it does not change.
"""

from __future__ import annotations

import argparse
import json
import time

import origami_mj  # noqa: F401  (GL backend before mujoco)
import numpy as np

from origami_mj.mjcf.builder import build
from origami_mj.rendering.overlay import Overlay, PlotPanel
from origami_mj.rendering.style import PLAIN, RenderStyle
from origami_mj.rendering.video import FrameRenderer
from origami_mj.reservoir.sheet import baseline_pattern, baseline_scene

CONFIGS = {
    "old look (black, one colour)": dict(style=PLAIN, color_by="none"),
    "floor + sky": dict(style=RenderStyle(), color_by="none"),
    "floor + sky + role colours (default)": dict(style=RenderStyle(), color_by="role"),
    "+ shadows": dict(style=RenderStyle(shadows=True), color_by="role"),
    "+ 4x anti-aliasing": dict(style=RenderStyle(samples=4), color_by="role"),
    "+ shadows + 4x AA (--quality high)": dict(style=RenderStyle(shadows=True, samples=4),
                                               color_by="role"),
    "strain colouring": dict(style=RenderStyle(), color_by="strain"),
    "default + time stamp + live plot": dict(style=RenderStyle(), color_by="role",
                                             overlay=True),
}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--frames", type=int, default=10)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    p = baseline_pattern()
    built = build(p, baseline_scene(p, np.random.default_rng(0), gravity=False))
    q = np.zeros(built.model.nq)
    t = np.linspace(0, 1, 50)
    renderers = {}
    for name, cfg in CONFIGS.items():
        cfg = dict(cfg)
        overlay = None
        if cfg.pop("overlay", False):
            panel = PlotPanel(t, [("a", np.sin(6 * t)), ("b", np.cos(6 * t))], 320, 480)
            overlay = Overlay(times=t, panel=panel)
        fr = FrameRenderer(built, 640, 480, azimuth=60.0, **cfg)
        fr.render_qpos(q)  # warm-up: context, textures, camera fit
        renderers[name] = (fr, overlay)
    twin = renderers["floor + sky + role colours (default)"][0].model
    twin_counts = {"geoms": int(twin.ngeom), "flexes": int(twin.nflex), "lights": int(twin.nlight)}
    times = {name: [] for name in CONFIGS}
    for _ in range(args.rounds):
        for name, (fr, overlay) in renderers.items():
            t0 = time.perf_counter()
            for k in range(args.frames):
                img = fr.render_qpos(q)
                if overlay is not None:
                    img = overlay.apply(k % len(t), img)
            times[name].append((time.perf_counter() - t0) / args.frames)
    for fr, _ in renderers.values():
        fr.close()
    # the simulation's step is the built model's, with or without pictures
    from origami_mj.simulation.simulator import LatticeSimulation

    sim = LatticeSimulation(built)
    t0 = time.perf_counter()
    sim.run(np.zeros((4000, built.model.nu)), record_angles=False)
    step_us = (time.perf_counter() - t0) / 4000 * 1e6
    base = float(np.median(times["old look (black, one colour)"]))
    rows = []
    for name, ts in times.items():
        med = float(np.median(ts))
        rows.append({"config": name, "fps": 1.0 / med, "ms_per_frame": med * 1e3,
                     "ratio_to_old": base / med})
    out = {"size": "640x480", "frames": args.frames, "rounds": args.rounds,
           "physics_step_us": step_us,
           "physics_model": {"geoms": int(built.model.ngeom), "flexes": int(built.model.nflex),
                             "lights": int(built.model.nlight)},
           "drawing_twin": twin_counts,
           "rows": rows}
    if args.json:
        print(json.dumps(out, indent=2))
    else:
        print("| configuration | frames/s | ms/frame | speed vs the old look |")
        print("|---|---|---|---|")
        for r in rows:
            print(f"| {r['config']} | {r['fps']:.1f} | {r['ms_per_frame']:.1f} | "
                  f"{r['ratio_to_old']:.2f}x |")
        print(f"\nthe simulation's model {out['physics_model']} is not changed by rendering; "
              f"the drawing twin has {twin_counts}; physics step {step_us:.1f} us")


if __name__ == "__main__":
    main()
