"""Robustness of the closed-loop limit cycles (5.3.2): long runs from rest, sensor failure.

    .venv/bin/python examples/reservoir_robustness.py                 # 9x9, 1000 s
    .venv/bin/python examples/reservoir_robustness.py --seconds 200 --json
    .venv/bin/python examples/reservoir_robustness.py --smoke

For each ``--tasks`` pattern (quadratic limit cycle, Van der Pol, Lissajous), the best of the
72 seeded feedback-crease designs of ``docs/lab-log.md`` (``BEST_SEEDS``; ``--seed`` picks one
seed for every task instead), a two-group feedback reservoir (appendix material, 2 ms
steps, all fold creases as sensors) is trained (100 s of teacher forcing, washout 15 s,
fit on 51 s) and run in closed loop from total rest for ``--seconds`` (the dissertation:
> 1000 s): per-window amplitude / period / phase-aligned MSE, whether it reaches the cycle
and stays on it. Then the failure test of
Fig. 5.4(e) on Van der Pol, with all creases as sensors (N_s = N) and with the feedback
creases only (N_s = 0.3 N): 20 s of closed loop, 10 s with every feedback signal and
sensor at zero, ``--after`` s of closed loop. Writes ``robustness.png`` and
``robustness_summary.json`` to ``--out``.
"""

from __future__ import annotations

import argparse
import json
import os

import numpy as np

import origami_mj  # noqa: F401
from origami_mj.atomic import atomic_write_json, save_figure
from origami_mj.json_safe import json_safe
from origami_mj.reservoir.robustness import (
    failure_test,
    long_run,
    pattern_reservoir,
    reference_cycle,
)
from origami_mj.reservoir.sheet import baseline_pattern
from origami_mj.reservoir.studies import BEST_SEEDS
from origami_mj.reservoir.tasks import PATTERN_TASKS
from origami_mj.simulation.simulator import DivergenceError




def plot(runs, failures, path, dt):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = len(runs) + len(failures)
    fig, axes = plt.subplots(rows, 2, figsize=(13, 3.2 * rows), squeeze=False,
                             gridspec_kw={"width_ratios": [3, 1]})
    r = 0
    for task, run in runs.items():
        ax, ph = axes[r]
        r += 1
        if run is None:
            ax.set_title(f"{task}: diverged")
            continue
        n = min(len(run.time), int(round(60.0 / dt)))
        ax.plot(run.time[:n], run.outputs[:n], lw=0.9)
        ax.set_title(f"{task}: closed loop from total rest, first {n * dt:.0f} s of "
                     f"{run.time[-1] + dt:.0f} s (on cycle: {run.stays_on_cycle})")
        ax.set_xlabel("time (s)")
        z, _, _ = reference_cycle(task, dt, seconds=20.0)
        ph.plot(*z.T, "k--", lw=1, label="target")
        tail = run.outputs[-int(round(min(40.0, run.time[-1] / 2) / dt)):]
        ph.plot(*tail.T, lw=0.8, label="last 40 s")
        ph.legend(fontsize=7)
        ph.set_xlabel("x1")
        ph.set_ylabel("x2")
    for label, f in failures.items():
        ax, ph = axes[r]
        r += 1
        if f is None:
            ax.set_title(f"failure test, {label}: diverged")
            continue
        fail = f.time[f.failed]
        if len(fail):
            ax.axvspan(fail[0], fail[-1] + dt, color="0.85", label="failure")
        ax.plot(f.time, f.reference, "k--", lw=0.8)
        ax.plot(f.time, np.where(f.failed[:, None], np.nan, f.outputs), lw=0.9)
        for i in range(f.shadow.shape[1]):
            ax.plot(f.time, np.where(f.failed, f.shadow[:, i], np.nan), ":", lw=0.9,
                    label=f"x{i + 1}: readout on true angles" if i < 2 else None)
        m = f.metrics
        ax.set_ylim(np.nanmin(f.reference) * 2, np.nanmax(f.reference) * 2)
        ax.set_title(f"failure test, {label}: MSE after (shifted, recovered) "
                     f"{m.get('mse_shifted_recovered', float('nan')):.3g}, recovered "
                     f"{m['recovered']}")
        ax.set_xlabel("time (s)")
        ax.legend(fontsize=7, loc="upper right")
        a = f.phases["after"]
        ph.plot(*f.reference[f.phases["before"]].T, "k--", lw=1)
        ph.plot(*f.shadow[f.phases["during"]].T, ":", lw=0.8, label="during (true)")
        ph.plot(*f.outputs[a][len(f.outputs[a]) // 2:].T, lw=0.8, label="after")
        ph.legend(fontsize=7)
    fig.tight_layout()
    save_figure(fig, path, dpi=100)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=1000.0,
                    help="simulated seconds of each closed loop from rest")
    ap.add_argument("--tasks", nargs="+", default=list(PATTERN_TASKS), choices=PATTERN_TASKS)
    ap.add_argument("--seed", type=int, default=None,
                    help="reservoir seed for every task (default: BEST_SEEDS per task)")
    ap.add_argument("--after", type=float, default=60.0, help="s of closed loop after the failure")
    ap.add_argument("--out", default="out/reservoir")
    ap.add_argument("--json", action="store_true", help="print the summary as JSON")
    ap.add_argument("--smoke", action="store_true",
                    help="5x5 sheet, Van der Pol only, 40 s training, 40 s from rest")
    args = ap.parse_args(argv)
    n = 5 if args.smoke else 9
    seconds = 40.0 if args.smoke else args.seconds
    tasks = ["vanderpol"] if args.smoke else args.tasks
    train_s, wash, fit = (40.0, 10.0, 25.0) if args.smoke else (100.0, 15.0, 51.0)
    pattern = baseline_pattern(n, n)
    os.makedirs(args.out, exist_ok=True)
    seeds = {t: BEST_SEEDS[t] if args.seed is None else args.seed for t in PATTERN_TASKS}
    summary = {"sheet": f"{n}x{n}", "seeds": seeds, "seconds": seconds,
               "long_run": {}, "failure": {}}
    runs, failures, dt = {}, {}, 0.01
    for task in tasks:
        res, tr = pattern_reservoir(pattern, task, sensors="all", seed=seeds[task],
                                    train_seconds=train_s, washout=wash, train=fit)
        dt = res.sample_period
        try:
            run = long_run(res, seconds, task, window=20.0 if args.smoke else None)
            entry = run.summary()
        except DivergenceError as exc:
            run, entry = None, {"diverged": str(exc)}
        entry["train_mse_test"] = tr.mse_test_combined
        runs[task] = run
        summary["long_run"][task] = entry
        if not args.json:
            print(f"{task:10s} from rest, {seconds:g} s: on cycle {entry.get('stays_on_cycle')} "
                  f"(from {entry.get('recovered_at_s')} s, recovery "
                  f"{entry.get('recovery_time_s')} s), last-window amplitude ratio "
                  f"{entry.get('amplitude_ratio_last')}, period ratio "
                  f"{entry.get('period_ratio_last')}", flush=True)
    for sensors, label in (("all", "N_s = N"), ("feedback", "N_s = 0.3 N")):
        res, _tr = pattern_reservoir(pattern, "vanderpol", sensors=sensors,
                                     seed=seeds["vanderpol"],
                                     train_seconds=train_s, washout=wash, train=fit)
        try:
            f = failure_test(res, 20.0, 10.0, 30.0 if args.smoke else args.after,
                             sensors="all", task="vanderpol")
            entry = f.summary()
        except DivergenceError as exc:
            f, entry = None, {"diverged": str(exc)}
        failures[label] = f
        summary["failure"][sensors] = entry
        if not args.json:
            keys = ("mse_before", "mse_during", "mse_after", "mse_shifted_after",
                    "mse_shifted_recovered", "amplitude_ratio", "period_ratio", "shift_s",
                    "recovered")
            print(f"failure test, {label}: " + ", ".join(f"{k} {entry.get(k)}" for k in keys),
                  flush=True)
    summary = json_safe(summary)
    plot(runs, failures, os.path.join(args.out, "robustness.png"), dt)
    atomic_write_json(os.path.join(args.out, "robustness_summary.json"), summary, indent=1)
    if args.json:
        print(json.dumps(summary, indent=1))
    return summary


if __name__ == "__main__":
    main()
