"""Emulation task (5.3.1) on the 9x9 Table 5.1 sheet, plus a Van der Pol closed loop (5.3.2).

    .venv/bin/python examples/reservoir_emulation.py            # 100 s + 100 s, ~1 min
    .venv/bin/python examples/reservoir_emulation.py --smoke    # 5x5 sheet, seconds
    .venv/bin/python examples/reservoir_emulation.py --json --seconds 60 --seed 3

Prints test MSE / NMSE for the three Table 5.2 filters (without and with multiplexing,
tau = 20), and the closed-loop MSE (first 10 s) of the Van der Pol oscillator; writes
``emulation.png`` and ``vanderpol.png`` (and ``summary.json``) to ``--out``.
"""

from __future__ import annotations

import argparse
import json
import os
import sys

import numpy as np

import origami_mj  # noqa: F401  (registers the MuJoCo plugin)
from origami_mj.atomic import atomic_write_json, save_figure
from origami_mj.reservoir.experiments import (
    EMULATION_NAMES,
    public,
    run_emulation,
    run_pattern,
)
from origami_mj.reservoir.figures import plot_pattern_run
from origami_mj.reservoir.sheet import baseline_pattern


def plot_emulation(result, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    s = result["_series"]
    test = s["test"]
    t = s["time"][test]
    taus = sorted(s["outputs"])
    fig, axes = plt.subplots(4, 1, figsize=(8, 8), sharex=True)
    axes[0].plot(t, s["u"][test], "k")
    axes[0].set_ylabel("u(t)")
    for i, name in enumerate(EMULATION_NAMES):
        ax = axes[i + 1]
        ax.plot(t, s["targets"][test, i], "k--", label="target")
        for tau in taus:
            nm = result["results"][f"tau={tau}"][name]["nmse_test"]
            ax.plot(t, s["outputs"][tau][test, i], label=f"reservoir, tau={tau} (NMSE {nm:.2g})")
        ax.set_ylabel(name)
        ax.legend(fontsize=7, loc="upper right")
    axes[-1].set_xlabel("time (s), test segment")
    axes[0].set_title(f"Emulation, {result['material']} material, seed {result['seed']}")
    fig.tight_layout()
    save_figure(fig, path, dpi=110)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=100.0,
                    help="simulated seconds of each run (emulation, training, closed loop)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", default="out/reservoir")
    ap.add_argument("--json", action="store_true", help="print the results as JSON")
    ap.add_argument("--smoke", action="store_true", help="5x5 sheet, 30 s: runs in seconds")
    ap.add_argument("--no-pattern", action="store_true", help="skip the Van der Pol closed loop")
    ap.add_argument("--actuated-sensors", action="store_true",
                    help="also run the emulation with the input creases as the only sensors "
                         "(5.3.1's N_s = N_a comparison)")
    args = ap.parse_args(argv)
    n = 5 if args.smoke else 9
    seconds = 30.0 if args.smoke else args.seconds
    pattern = baseline_pattern(n, n)
    os.makedirs(args.out, exist_ok=True)

    emu = run_emulation(pattern, seconds=seconds, seed=args.seed)
    plot_emulation(emu, os.path.join(args.out, "emulation.png"))
    summary = {"sheet": f"{n}x{n}", "emulation": public(emu)}
    if args.actuated_sensors:
        summary["emulation_actuated_sensors"] = public(
            run_emulation(pattern, seconds=seconds, seed=args.seed, sensors="actuated"))
    if not args.no_pattern:
        train_s = max(seconds, 30.0)
        vdp = run_pattern("vanderpol", pattern, seed=args.seed, train_seconds=train_s,
                          washout=min(15.0, 0.15 * train_s), train=min(51.0, 0.6 * train_s),
                          closed_seconds=seconds)
        plot_pattern_run(vdp, os.path.join(args.out, "vanderpol.png"))
        summary["vanderpol"] = public(vdp)
    atomic_write_json(os.path.join(args.out, "summary.json"), summary, indent=2)

    if args.json:
        json.dump(summary, sys.stdout, indent=2)
        print()
        return summary
    print(f"{n}x{n} sheet, seed {args.seed}, {seconds:g} s "
          f"(emulation wall {emu['wall_seconds']:.1f} s)")
    for key, res in emu["results"].items():
        cells = ", ".join(f"{name} MSE {res[name]['mse_test']:.3g} NMSE {res[name]['nmse_test']:.3g}"
                          for name in EMULATION_NAMES)
        print(f"  emulation {key}: {cells}")
    if "emulation_actuated_sensors" in summary:
        for key, res in summary["emulation_actuated_sensors"]["results"].items():
            cells = ", ".join(f"{name} NMSE {res[name]['nmse_test']:.3g}" for name in EMULATION_NAMES)
            print(f"  emulation, input creases as the only sensors, {key}: {cells}")
    if "vanderpol" in summary:
        v = summary["vanderpol"]
        status = f"MSE(10 s) {v['mse']:.3g}" if v["mse"] is not None else "DIVERGED"
        print(f"  Van der Pol closed loop ({v['material']} material): {status}, "
              f"recovered from rest: {v['recovered']}, training test MSE "
              f"{np.round(v['train']['mse_test'], 8).tolist()}, wall {v['wall_seconds']:.1f} s")
    print(f"  plots and summary.json in {args.out}")
    return summary


if __name__ == "__main__":
    main()
