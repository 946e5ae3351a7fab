"""The hybrid task of Section 5.3.4 (Fig. 5.6): output modulation plus input emulation.

    .venv/bin/python examples/reservoir_hybrid.py                     # 9x9, C.2's epsilon, 500 s
    .venv/bin/python examples/reservoir_hybrid.py --epsilon switching --train-seconds 200 --json
    .venv/bin/python examples/reservoir_hybrid.py --smoke

A 9x9 Miura reservoir (appendix material, 2 ms steps) with 15 % input creases driven by
u = 0.5 epsilon(t) and two feedback groups is trained (teacher forcing) to generate the
quadratic limit cycle of Eq. 5.18 modulated by epsilon(t) and, through one more
readout-only output, to reproduce the input u(t) it is driven with (the reservoir senses
its unknown input). Then the closed loop runs with the input still on. Reports the
modulation MSE (C.2's: first 10 s against the modulated ODE restarted from the first
output), the correlation of the closed-loop amplitude envelope with epsilon and with the
reference's, and the sensed input's MSE against constant / zero predictors. Writes
``hybrid.png`` and ``hybrid_summary.json`` to ``--out``. ``--epsilon``: 'c2' (C.2's slow
switching epsilon, levels change every 80 s or more) or 'switching' (a 40 s square wave
between 1 and 3, for short runs).
"""

from __future__ import annotations

import argparse
import json
import os

import numpy as np

import origami_mj  # noqa: F401
from origami_mj.atomic import atomic_write_json, save_figure
from origami_mj.reservoir.experiments import public, run_hybrid
from origami_mj.reservoir.sheet import baseline_pattern
from origami_mj.reservoir.tasks import modulation_epsilon, switching_epsilon


def plot(out, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    s = out["_series"]
    t = s["closed_time"]
    fig, ax = plt.subplots(3, 1, figsize=(11, 8), sharex=True)
    ax[0].plot(t, s["closed_reference"][:, 0], "k--", lw=0.8, label="x1 target (modulated ODE)")
    ax[0].plot(t, s["closed_output"][:, 0], lw=0.8, label="x1 closed loop")
    ax[0].legend(fontsize=7, loc="upper right")
    ax[0].set_title(f"hybrid task: modulation MSE (first 10 s) {out['mse']:.3g}")
    ax[1].plot(t, s["envelope_reference"][:, 0], "k--", lw=0.8, label="target envelope")
    ax[1].plot(t, s["envelope"][:, 0], lw=1, label="closed-loop envelope (x1 peak-to-peak)")
    ax2 = ax[1].twinx()
    ax2.plot(t, s["epsilon"], color="C3", lw=0.8)
    ax2.set_ylabel("epsilon(t)", color="C3")
    ax[1].legend(fontsize=7, loc="upper right")
    si = out["sensed_input"]
    ax[2].plot(t, s["input"], "k--", lw=0.8, label="input u(t) = 0.5 epsilon(t)")
    ax[2].plot(t, s["sensed_input"], lw=0.8, label="sensed (extra readout)")
    ax[2].set_title(f"sensed input MSE {si['mse_closed_loop']:.3g} (constant predictor "
                    f"{si['mse_constant_predictor']:.3g})", fontsize=9)
    ax[2].legend(fontsize=7, loc="upper right")
    ax[2].set_xlabel("time (s)")
    fig.tight_layout()
    save_figure(fig, path, dpi=110)
    plt.close(fig)


def main(argv=None) -> dict:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--rows", type=int, default=9)
    p.add_argument("--cols", type=int, default=9)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--epsilon", choices=("c2", "switching"), default="c2")
    p.add_argument("--train-seconds", type=float, default=500.0)
    p.add_argument("--washout", type=float, default=30.0)
    p.add_argument("--closed-seconds", type=float, default=200.0)
    p.add_argument("--out", default="out/hybrid")
    p.add_argument("--smoke", action="store_true",
                   help="5x5 sheet, switching epsilon, 120 s training: seconds")
    p.add_argument("--json", action="store_true")
    a = p.parse_args(argv)
    rows, cols, train_s, closed_s, washout, eps_name = (a.rows, a.cols, a.train_seconds,
                                                        a.closed_seconds, a.washout, a.epsilon)
    if a.smoke:
        rows = cols = 5
        train_s, closed_s, washout, eps_name = 120.0, 40.0, 15.0, "switching"
    eps = modulation_epsilon if eps_name == "c2" else (lambda t: switching_epsilon(t, 40.0))
    out = run_hybrid(baseline_pattern(rows, cols), seed=a.seed, train_seconds=train_s,
                     washout=washout, closed_seconds=closed_s, epsilon=eps)
    os.makedirs(a.out, exist_ok=True)
    summary = dict(public(out), rows=rows, cols=cols, epsilon=eps_name)
    if out["diverged"] is None:
        plot(out, os.path.join(a.out, "hybrid.png"))
        summary["figure"] = os.path.join(a.out, "hybrid.png")
    atomic_write_json(os.path.join(a.out, "hybrid_summary.json"), summary, indent=1)
    if a.json:
        print(json.dumps(summary, indent=1))
    elif out["diverged"]:
        print(f"closed loop diverged: {out['diverged']}")
    else:
        si = out["sensed_input"]
        print(f"modulation MSE {out['mse']:.3g}; envelope corr with epsilon "
              f"{np.round(out['envelope_corr_epsilon'], 3).tolist()}, with target "
              f"{np.round(out['envelope_corr_reference'], 3).tolist()}; sensed input MSE "
              f"{si['mse_closed_loop']:.3g} vs constant {si['mse_constant_predictor']:.3g}")
    return summary


if __name__ == "__main__":
    main()
