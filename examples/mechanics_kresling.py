"""Kresling bistability and the two-segment actuation cycle (Chapter 3), as PNG plots.

    python examples/mechanics_kresling.py [--out out/mechanics] [--json] [--increments 800]

Writes energy_landscape.png (Figure 3.2(b)), bistability_map.png (Figure 3.2(d)) and
equilibrium_path.png (Figure 3.3(b)) and prints a summary (or, with --json, the numbers).
Pure numpy/scipy/matplotlib; no MuJoCo.
"""

from __future__ import annotations

import argparse
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from origami_mj.atomic import save_figure
from origami_mj.mechanics.equilibrium_path import actuation_cycle, stretch_and_compress  # noqa: E402
from origami_mj.mechanics.kresling_energy import TABLE_3_1, KreslingSegment, bistability_map  # noqa: E402


def plot_landscape(path):
    fig, ax = plt.subplots(figsize=(5, 3.5))
    out = {}
    for lam in (0.6, 0.7, 0.8):
        s = KreslingSegment(8, 0.030, lam, 0.020)
        lo, hi = s.length_range
        l = np.linspace(lo, min(hi, 1.15 * s.extended_length), 400)
        ax.plot(l * 1e3, s.energy(l), label=f"lambda = {lam}")
        lb, eb = s.energy_barrier()
        out[str(lam)] = {"stable_lengths_mm": [v * 1e3 for v in s.stable_lengths],
                         "barrier_length_mm": lb * 1e3, "barrier_energy": eb}
    ax.set_xlabel("segment length l (mm)")
    ax.set_ylabel("normalized strain energy E")
    ax.set_title("N = 8, P = 30 mm, L(0) = 20 mm")
    ax.set_ylim(0, None)
    ax.legend()
    fig.tight_layout()
    save_figure(fig, path, dpi=130)
    plt.close(fig)
    return out


def plot_map(path):
    lam = np.linspace(0.02, 1.0, 50)
    cr = np.linspace(0.0, 2.0, 41)
    fig, axes = plt.subplots(1, 3, figsize=(11, 3.8), sharey=True, constrained_layout=True)
    out = {}
    for ax, n in zip(axes, (4, 6, 8)):
        m = bistability_map(n, lam, cr)
        bar = np.where(m["bistable"], m["barrier"], np.nan)
        pc = ax.pcolormesh(lam, cr, np.log10(bar), shading="auto", cmap="viridis")
        ax.plot(lam[lam < 0.5], m["critical_ratio"][lam < 0.5], "k--", lw=1.5,
                label="L0*/P (Eq. 3.12)")
        ax.axvline(0.5, color="r", lw=1)
        ax.set_title(f"N = {n}")
        ax.set_xlabel("angle ratio lambda")
        ax.set_ylim(cr[0], cr[-1])
        out[str(n)] = {"critical_ratio_at_lambda_0.3":
                       float(np.interp(0.3, lam, m["critical_ratio"]))}
    axes[0].set_ylabel("L(0) / P")
    axes[0].legend(loc="upper left", fontsize=7)
    fig.colorbar(pc, ax=axes, label="log10 barrier (white: monostable)")
    save_figure(fig, path, dpi=130)
    plt.close(fig)
    return out


def plot_path(path, up, down, cyc):
    I, II = TABLE_3_1["I"], TABLE_3_1["II"]
    lt = up.total_length
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharex=True)
    # background: total energy over (l_t, l_I) with l_II = l_t - l_I
    lI = np.linspace(*I.length_range, 300)[1:-1]
    LT, LI = np.meshgrid(lt, lI)
    LII = LT - LI
    ok = (LII > II.length_range[0]) & (LII < II.length_range[1])
    Et = np.full(LT.shape, np.nan)
    Et[ok] = I.energy(LI[ok]) + II.energy(LII[ok])
    for ax, k, name in ((axes[0], 0, "Segment I"), (axes[1], 1, "Segment II")):
        y = LI if k == 0 else LII
        ax.pcolormesh(LT * 1e3, y * 1e3, np.log10(Et + 1e-7), shading="auto", cmap="gray")
        ax.plot(lt * 1e3, up.lengths[:, k] * 1e3, "C1", lw=2, label="stretch")
        ax.plot(down.total_length * 1e3, down.lengths[:, k] * 1e3, "C0--", lw=2, label="compress")
        for key in ("a", "c", "d", "e", "f", "g"):
            p = cyc.points.get(key)
            if p:
                ax.annotate(key, (p["total_length"] * 1e3, p["lengths"][k] * 1e3), color="r",
                            fontsize=11, weight="bold")
        ax.set_xlabel("total length l_t (mm)")
        ax.set_ylabel(f"{name} length (mm)")
        ax.set_ylim(0, 80)
    axes[0].legend(loc="lower right")
    fig.suptitle(f"Table 3.1 module: gait length {cyc.gait_length * 1e3:.1f} mm")
    fig.tight_layout()
    save_figure(fig, path, dpi=130)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--out", default="out/mechanics", help="folder for the PNG files")
    ap.add_argument("--json", action="store_true", help="print the numbers as JSON")
    ap.add_argument("--increments", type=int, default=800, help="l_t increments per sweep")
    args = ap.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)

    landscape = plot_landscape(os.path.join(args.out, "energy_landscape.png"))
    bmap = plot_map(os.path.join(args.out, "bistability_map.png"))
    up, down = stretch_and_compress([TABLE_3_1["I"], TABLE_3_1["II"]], args.increments)
    cyc = actuation_cycle(up, down)
    plot_path(os.path.join(args.out, "equilibrium_path.png"), up, down, cyc)

    mm = lambda p: {"total_length_mm": p["total_length"] * 1e3,
                    "lengths_mm": [v * 1e3 for v in p["lengths"]]}
    result = {
        "segments": {k: s.describe() for k, s in TABLE_3_1.items()},
        "energy_landscape_L0_20mm": landscape,
        "bistability_map": bmap,
        "module": {
            "increments": args.increments,
            "increment_mm": float(np.diff(up.total_length)[0] * 1e3),
            "lt_min_mm": float(up.total_length[0] * 1e3),
            "lt_max_mm": float(up.total_length[-1] * 1e3),
            "points": {k: mm(v) for k, v in cyc.points.items()},
            "cycle_valid": cyc.valid, "reason": cyc.reason,
            "gait_length_mm": cyc.gait_length * 1e3,
            "normalized_gait_length": cyc.normalized_gait_length,
            "cutoff_lengths_mm": [v * 1e3 for v in cyc.cutoff_lengths],
            "closure_error_m": cyc.closure_error,
            "max_force_imbalance": float(max(up.force_imbalance[~up.at_bound].max(),
                                             down.force_imbalance[~down.at_bound].max())),
        },
        "out": os.path.abspath(args.out),
    }
    if args.json:
        print(json.dumps(result, indent=2, default=float))
        return result
    m = result["module"]
    print("Generalized Kresling segments (Table 3.1):")
    for k, s in TABLE_3_1.items():
        print(f"  {k}: lambda={s.angle_ratio}, L(0)={s.contracted_length * 1e3:.1f} mm, "
              f"L(1)={s.extended_length * 1e3:.2f} mm, barrier E={s.energy_barrier()[1]:.3e}")
    print(f"Module sweep l_t {m['lt_min_mm']:.2f} -> {m['lt_max_mm']:.2f} mm "
          f"in {m['increments']} increments of {m['increment_mm']:.3f} mm")
    for k in ("c", "d", "f", "g"):
        p = m["points"][k]
        print(f"  {k}: l_t={p['total_length_mm']:.2f} mm, l_I={p['lengths_mm'][0]:.2f}, "
              f"l_II={p['lengths_mm'][1]:.2f} mm")
    print(f"  cycle valid: {m['cycle_valid']} ({m['reason']}); gait length "
          f"{m['gait_length_mm']:.2f} mm (normalized {m['normalized_gait_length']:.3f})")
    print(f"Plots in {result['out']}")
    return result


if __name__ == "__main__":
    main()
