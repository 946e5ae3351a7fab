"""Chapter 4: compliant multistable driving module (Table 4.1, Figure 4.2), as PNG plots.

    python examples/mechanics_compliant.py [--out out/mechanics] [--json] [--increments 200]

Writes compliant_energy.png (Figure 4.2(a): E_I(l_I) of the nested tristable and
E_II(l_II) of the bistable) and compliant_paths.png (Figure 4.2(b): the stretch and
compress equilibrium paths over the module energy landscape, jumps dashed) for the
printed Table 4.1 (K2 = 0: two jumps, one cycle) and for the two nearest designs of
CYCLE_DESIGNS (Cycle-1 forward, Cycle-2 backward); the closed cycles found by reversing
the actuator after each jump are listed with their gait lengths. Prints a summary (or,
with --json, the numbers, lengths in m).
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
from origami_mj.mechanics.compliant import (  # noqa: E402
    CYCLE_DESIGNS, bidirectional_cycles, module_paths, reversal_cycles, table_4_1_module)


def _summary(mod, cyc):
    return {"segment_I_stable_lengths": list(mod.tristable.stable_lengths()),
            "segment_II_stable_lengths": list(mod.bistable.stable_lengths()),
            "valid": cyc.valid, "reason": cyc.reason,
            "stretch_jumps": [dict(j, direction="stretch") for j in cyc.stretch_jumps],
            "compress_jumps": [dict(j, direction="compress") for j in cyc.compress_jumps],
            "points": cyc.points, "forward_gait_length": cyc.forward_gait,
            "backward_gait_length": cyc.backward_gait,
            "switch_interval_total_length": list(cyc.switch_interval)}


def plot_energy(path, designs):
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8))
    for name, mod in designs.items():
        lo, hi = mod.tristable.length_range
        L = np.linspace(lo + 1e-4, hi - 1e-4, 300)
        axes[0].plot(L * 1e3, mod.tristable.energy(L) * 1e3, label=name)
        lo, hi = mod.bistable.length_range
        L = np.linspace(lo + 1e-4, hi - 1e-4, 300)
        axes[1].plot(L * 1e3, mod.bistable.energy(L) * 1e3, label=name)
    axes[0].set_title("Segment I: nested tristable")
    axes[1].set_title("Segment II: bistable")
    for ax in axes:
        ax.set_xlabel("segment length (mm)")
        ax.set_ylabel("energy (mJ)")
        ax.set_ylim(0, None)
        ax.legend(fontsize=7)
    fig.tight_layout()
    save_figure(fig, path, dpi=130)
    plt.close(fig)


def plot_paths(path, results):
    fig, axes = plt.subplots(1, len(results), figsize=(5.2 * len(results), 4.6), squeeze=False)
    for ax, (name, (mod, P, cyc)) in zip(axes[0], results.items()):
        lI = np.linspace(*mod.tristable.length_range, 90)[1:-1]
        lII = np.linspace(*mod.bistable.length_range, 90)[1:-1]
        EI, EII = mod.tristable.energy(lI), mod.bistable.energy(lII)
        E = EI[None, :] + EII[:, None]
        ax.pcolormesh(lI * 1e3, lII * 1e3, np.log10(E * 1e3 + 1e-3), cmap="Greys_r",
                      shading="auto", alpha=0.6)
        for L, col, lab in ((P.stretch_lengths, "g", "stretch"), (P.compress_lengths, "r", "compress")):
            ax.plot(L[:, 0] * 1e3, L[:, 1] * 1e3, ".", ms=2, color=col, label=lab)
        for jl, col in ((cyc.stretch_jumps, "g"), (cyc.compress_jumps, "r")):
            for j in jl:
                b, a = np.array(j["before"]) * 1e3, np.array(j["after"]) * 1e3
                ax.annotate("", xy=a, xytext=b, arrowprops=dict(arrowstyle="->", ls="--", color=col))
        for k, v in cyc.points.items():
            ax.annotate(k, np.array(v["lengths"]) * 1e3, fontsize=8, color="b")
        ax.set_xlabel("Segment I length (mm)")
        ax.set_ylabel("Segment II length (mm)")
        ax.set_title(f"{name}: {cyc.reason[:40]}", fontsize=8)
        ax.legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    save_figure(fig, path, dpi=130)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=os.path.join("out", "mechanics"))
    ap.add_argument("--json", action="store_true", help="print the numbers as JSON")
    ap.add_argument("--increments", type=int, default=200)
    args = ap.parse_args(argv)
    if args.increments < 2:
        raise ValueError(f"increments={args.increments!r} is invalid: must be >= 2")
    os.makedirs(args.out, exist_ok=True)
    designs = {"Table 4.1 (K2 = 0)": table_4_1_module()}
    params = {"Table 4.1 (K2 = 0)": {"k2": [0.0, 0.0, 0.0], "k3_scale": [1.0, 1.0, 1.0]}}
    for name, kw in CYCLE_DESIGNS.items():
        designs[name] = table_4_1_module(**kw)
        params[name] = {k: list(v) for k, v in kw.items()}
    results, out = {}, {}
    for name, mod in designs.items():
        P = module_paths(mod, args.increments)
        cyc = bidirectional_cycles(P)
        results[name] = (mod, P, cyc)
        out[name] = _summary(mod, cyc)
        out[name]["parameters"] = params[name]
        out[name]["cycles"] = [
            {"direction": c.direction, "gait_length": c.gait_length,
             "stretch_jump": c.stretch_jump, "compress_jump": c.compress_jump}
            for c in reversal_cycles(mod, P, args.increments)]
    plot_energy(os.path.join(args.out, "compliant_energy.png"), designs)
    plot_paths(os.path.join(args.out, "compliant_paths.png"), results)
    if args.json:
        print(json.dumps(out, indent=1, default=float))
    else:
        for name, s in out.items():
            cyc = ", ".join(f"{c['direction']} gait {c['gait_length'] * 1e3:.1f} mm"
                            for c in s["cycles"]) or "none"
            print(f"{name}: {len(s['stretch_jumps'])} + {len(s['compress_jumps'])} jumps; "
                  f"cycles: {cyc}")
        print(f"plots in {args.out}")


if __name__ == "__main__":
    main()
