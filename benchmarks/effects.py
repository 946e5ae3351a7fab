"""What each scene effect costs on the 9x9 baseline: one effect added at a time.

    .venv/bin/python benchmarks/effects.py [--json]

Euler at 0.4 ms, 17 actuated creases, median of 5 interleaved rounds of 2000 steps
(mujoco.rollout). The scene compiles only the effects it names, so leaving one out saves
exactly its row. Writes benchmarks/results/effects.json.
"""

from __future__ import annotations

import argparse
import json
import os

import numpy as np

import origami_mj  # noqa: F401
from origami_mj.atomic import atomic_write_json
from origami_mj.mjcf.builder import compile_model, mjcf_xml
from origami_mj.reservoir.sheet import baseline_pattern, baseline_scene

from lattice_speed import step_cost  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--rounds", type=int, default=5)
    args = ap.parse_args()
    p = baseline_pattern()
    base = baseline_scene(p, np.random.default_rng(0), gravity=False, draw_facets=False,
                          sensors=None, damping_ratio=0.0, integrator="Euler", timestep=4e-4)
    ground = float(p.nodes[:, 2].min() - 1e-3)
    variants = {
        "bare (bars + hinges + 17 actuated creases)": base,
        "+ damping (zeta 0.2)": base.replace(damping_ratio=0.2),
        "+ gravity": base.replace(gravity=(0.0, 0.0, -9.81)),
        "+ 112 crease sensors": base.replace(sensors=p.groups["fold"]),
        "+ facet flex (drawing only)": base.replace(draw_facets=True),
        "+ ground contact (flex-plane)": base.replace(contact=True, ground_height=ground,
                                                      gravity=(0.0, 0.0, -9.81)),
    }
    models = {k: compile_model(mjcf_xml(p, s)) for k, s in variants.items()}
    times = {k: [] for k in models}
    for _ in range(args.rounds):
        for k, m in models.items():
            times[k].append(step_cost(m))
    med = {k: float(np.median(v)) * 1e6 for k, v in times.items()}
    bare = med[next(iter(med))]
    res = {k: {"us_per_step": v, "relative_to_bare": v / bare} for k, v in med.items()}
    os.makedirs(os.path.join(HERE, "results"), exist_ok=True)
    atomic_write_json(os.path.join(HERE, "results", "effects.json"), res, indent=2)
    if args.json:
        print(json.dumps(res, indent=2))
    else:
        for k, r in res.items():
            print(f"{k:45s} {r['us_per_step']:7.1f} us/step  x{r['relative_to_bare']:.2f}")


if __name__ == "__main__":
    main()
