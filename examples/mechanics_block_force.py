"""Truss-frame block force of the fluidic-origami tube (Section 2.4, Figures 2.6-2.7), as PNG plots.

    python examples/mechanics_block_force.py [--out out/mechanics] [--json] [--pressure 34500]

Writes block_force_map.png (normalized block force B = F / (P A0) over the rest fold angle
for several sector angles, truss model and rigid-facet limit; Figure 2.6(b) style),
block_force_nonuniformity.png (max |cell strain| of the blocked tube) and
block_force_deformed.png (deformed tubes at gamma = 70 deg and three rest fold angles,
displacements magnified; Figure 2.7 style). Pure numpy/matplotlib; no MuJoCo.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from origami_mj.atomic import save_figure
from origami_mj.mechanics.fluidic_block_force import BlockForceModel, block_force_map

GAMMAS = (40.0, 50.0, 60.0, 70.0, 80.0)
THETAS = np.arange(48.0, 89.0, 2.0)


def plot_map(res, path_b, path_u):
    fig, ax = plt.subplots(figsize=(5.5, 4))
    for i, g in enumerate(GAMMAS):
        line, = ax.plot(THETAS, res["B"][i], "o-", ms=3, label=f"gamma = {g:.0f} deg")
        ax.plot(THETAS, res["B_rigid"][i], "--", color=line.get_color(), lw=0.8)
    ax.set_xlabel("rest fold angle theta0 (deg)")
    ax.set_ylabel("normalized block force B = F / (P A0)")
    ax.set_title("truss frame (solid), rigid-facet limit (dashed)")
    ax.set_yscale("log")
    ax.legend(fontsize=8)
    fig.tight_layout()
    save_figure(fig, path_b, dpi=130)
    plt.close(fig)
    fig, ax = plt.subplots(figsize=(5.5, 4))
    for i, g in enumerate(GAMMAS):
        ax.plot(THETAS, res["nonuniformity"][i], "o-", ms=3, label=f"gamma = {g:.0f} deg")
    ax.set_xlabel("rest fold angle theta0 (deg)")
    ax.set_ylabel("max |unit-cell strain| (blocked)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    save_figure(fig, path_u, dpi=130)
    plt.close(fig)


def plot_deformed(path, pressure):
    fig = plt.figure(figsize=(12, 4))
    out = {}
    for k, t in enumerate((60.0, 72.0, 84.0)):
        m = BlockForceModel(sector_angle=math.radians(70.0), rest_fold_angle=math.radians(t))
        r = m.solve(pressure)
        p = r["pattern"]
        scale = 0.15 * m.a / max(np.max(np.abs(r["dx"])), 1e-30)
        ax = fig.add_subplot(1, 3, k + 1, projection="3d")
        for x, style in ((p.nodes, {"color": "0.7", "lw": 0.6}),
                         (p.nodes + scale * r["dx"], {"color": "C3", "lw": 1.0})):
            for i, j in p.bars:
                ax.plot(*x[[i, j]].T * 1e3, **style)
        ax.set_title(f"theta0 = {t:.0f} deg, x{scale:.0f}\ncell strain "
                     + ", ".join(f"{s:+.1e}" for s in r["cell_strain"]), fontsize=8)
        ax.set_box_aspect(np.ptp(p.nodes, axis=0) + 1e-3)
        ax.set_axis_off()
        out[f"{t:.0f}"] = {"B": r["B"], "F_N": r["F"], "cell_strain": r["cell_strain"].tolist()}
    fig.suptitle(f"gamma = 70 deg, P = {pressure / 1e3:.1f} kPa (grey: rest, red: blocked, magnified)")
    save_figure(fig, path, dpi=130)
    plt.close(fig)
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--out", default="out/mechanics", help="folder for the PNG files")
    ap.add_argument("--json", action="store_true", help="print the numbers as JSON")
    ap.add_argument("--pressure", type=float, default=34.5e3, help="internal pressure, Pa")
    args = ap.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    res = block_force_map(np.radians(GAMMAS), np.radians(THETAS), args.pressure)
    plot_map(res, os.path.join(args.out, "block_force_map.png"),
             os.path.join(args.out, "block_force_nonuniformity.png"))
    deformed = plot_deformed(os.path.join(args.out, "block_force_deformed.png"), args.pressure)
    summary = {
        "pressure_Pa": args.pressure,
        "rest_fold_angle_deg": THETAS.tolist(),
        "B": {f"{g:.0f}": res["B"][i].tolist() for i, g in enumerate(GAMMAS)},
        "B_rigid": {f"{g:.0f}": res["B_rigid"][i].tolist() for i, g in enumerate(GAMMAS)},
        "peak": {f"{g:.0f}": {"theta0_deg": float(THETAS[np.argmax(res["B"][i])]),
                              "B": float(np.max(res["B"][i]))} for i, g in enumerate(GAMMAS)},
        "deformed_gamma70": deformed,
        "files": ["block_force_map.png", "block_force_nonuniformity.png", "block_force_deformed.png"],
    }
    if args.json:
        print(json.dumps(summary, indent=1))
    else:
        for g, v in summary["peak"].items():
            print(f"gamma = {g} deg: peak B = {v['B']:.2f} at theta0 = {v['theta0_deg']:.0f} deg")
        print(f"wrote {', '.join(summary['files'])} to {args.out}")
    return summary


if __name__ == "__main__":
    main()
