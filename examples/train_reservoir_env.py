"""Reservoir training through the Gymnasium API only: teacher forcing, readout, closed loop.

    .venv/bin/python examples/train_reservoir_env.py                  # 9x9 sheet, 15+51+20 s
    .venv/bin/python examples/train_reservoir_env.py --smoke --json   # 5x5 sheet, seconds
    .venv/bin/python examples/train_reservoir_env.py --task lissajous --closed-loop 30

On ``origami_mj/MiuraReservoir-v0`` (Section 5.3.2 with the env's action = the feedback
signal z sent to the feedback creases):

1. teacher forcing: ``action = info["target"]`` for ``--washout`` + ``--train`` seconds,
   recording each observation (the sensor crease angles) with the target of the *next*
   action (``info["target"]`` after the step), which is what the readout must predict;
2. a :class:`origami_mj.reservoir.LinearReadout` (Eq. 5.15, training noise 1e-3 rad) is
   fitted on the samples after the washout;
3. closed loop in the same episode, from the state the teacher forcing left:
   ``action = readout(observation)`` for ``--closed-loop`` seconds, and the closed-loop
   MSE (Eq. 5.17, per output and the 2-norm over outputs as in Appendix C.2) against the
   target is printed.

Writes ``summary.json`` and ``closed_loop.png`` to ``--out``.

With the env's Table 5.1 material (read in SI) the sheet is nearly quasi-static at the
limit cycles' time scale, so the teacher-forced fit is close (train MSE ~1e-3) but the
closed loop settles to a fixed point (9x9, Van der Pol, seed 0: closed-loop NMSE ~2.3);
:func:`origami_mj.reservoir.experiments.run_pattern` closes the loop with the appendix's
softer material, which the env does not expose yet.
"""

from __future__ import annotations

import argparse
import ast
import json
import os
import sys
import time

import numpy as np

from origami_mj.atomic import atomic_write_json, save_figure

ENV_ID = "origami_mj.envs:origami_mj/MiuraReservoir-v0"


def parse_args(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--smoke", action="store_true", help="5x5 sheet, 1+3+1 s: seconds (CI)")
    p.add_argument("--task", default="van_der_pol",
                   choices=["van_der_pol", "quadratic_limit_cycle", "lissajous"])
    p.add_argument("--rows", type=int, default=9)
    p.add_argument("--cols", type=int, default=9)
    p.add_argument("--washout", type=float, default=15.0, help="s of teacher forcing discarded")
    p.add_argument("--train", type=float, default=51.0, help="s of teacher forcing fitted on")
    p.add_argument("--closed-loop", type=float, default=20.0, help="s of closed loop")
    p.add_argument("--ridge", type=float, default=0.0)
    p.add_argument("--noise", type=float, default=1e-3, help="readout training noise, rad")
    p.add_argument("--preset", default="fast", choices=["fast", "balanced"])
    p.add_argument("--seed", type=int, default=0, help="feedback crease layout and noise")
    p.add_argument("--out", default="out/train_reservoir_env")
    p.add_argument("--env-kwarg", "-k", action="append", default=[], metavar="KEY=VALUE",
                   help="another constructor argument of the env, repeatable")
    p.add_argument("--no-plot", action="store_true")
    p.add_argument("--json", action="store_true")
    args = p.parse_args(argv)
    if args.smoke:
        args.rows = args.cols = 5
        args.washout, args.train, args.closed_loop = 1.0, 3.0, 1.0
    return args


def run(args) -> tuple[dict, dict]:
    import gymnasium as gym

    from origami_mj.reservoir.readout import LinearReadout, combined_mse, mse, nmse

    t0 = time.perf_counter()
    total = args.washout + args.train + args.closed_loop
    extra = {}
    for item in args.env_kwarg:
        key, _, value = item.partition("=")
        try:
            extra[key] = ast.literal_eval(value)
        except (ValueError, SyntaxError):
            extra[key] = value
    env = gym.make(ENV_ID, task=args.task, rows=args.rows, cols=args.cols,
                   layout_seed=args.seed, preset=args.preset, target_seconds=total + 0.05,
                   max_episode_steps=-1, **extra)  # one run of `total` s: no TimeLimit
    dt = env.unwrapped.sample_period
    n_wash, n_train = int(round(args.washout / dt)), int(round(args.train / dt))
    n_closed = int(round(args.closed_loop / dt))
    t_build = time.perf_counter() - t0

    # 1. teacher forcing: action = info["target"]; pair each observation with the next target
    t1 = time.perf_counter()
    obs, info = env.reset(seed=args.seed)
    states, targets = [obs], [info["target"]]
    for _ in range(n_wash + n_train - 1):
        obs, _, terminated, truncated, info = env.step(info["target"])
        if terminated or truncated:
            raise RuntimeError(f"teacher forcing ended early: {info.get('diverged', 'truncated')}")
        states.append(obs)
        targets.append(info["target"])
    states, targets = np.array(states), np.array(targets)
    t_teacher = time.perf_counter() - t1

    # 2. the readout: W_out = [1 Phi]^+ Z on the samples after the washout
    readout = LinearReadout(ridge=args.ridge, noise=args.noise, washout=n_wash, rng=args.seed)
    readout.fit(states, targets)
    fitted = readout.predict(states[n_wash:])
    mse_train = mse(targets[n_wash:], fitted)

    # 3. closed loop from where the teacher forcing left the sheet: action = readout(obs)
    t2 = time.perf_counter()
    actions, rewarded, diverged = [], [], None
    for _ in range(n_closed):
        a = readout.predict(obs[None])[0]
        obs, _, terminated, truncated, info = env.step(a)
        actions.append(a)
        rewarded.append(info["rewarded_target"])
        if terminated or truncated:
            diverged = info.get("diverged", "truncated")
            break
    actions, rewarded = np.array(actions), np.array(rewarded)
    t_closed = time.perf_counter() - t2
    env.close()

    summary = {
        "env": ENV_ID.split(":")[-1], "task": args.task, "sheet": f"{args.rows}x{args.cols}",
        "sample_period": dt, "preset": args.preset, "seed": args.seed,
        "n_sensors": int(states.shape[1]), "n_outputs": int(targets.shape[1]),
        "n_washout": n_wash, "n_train": n_train, "n_closed_loop": int(len(actions)),
        "mse_train": mse_train.tolist(),
        "closed_loop_mse": mse(rewarded, actions).tolist(),
        "closed_loop_mse_combined": combined_mse(rewarded, actions),
        "closed_loop_nmse": nmse(rewarded, actions).tolist() if len(actions) > 1 else None,
        "closed_loop_diverged": diverged,
        "seconds": {"build": t_build, "teacher_forcing": t_teacher, "closed_loop": t_closed,
                    "total": time.perf_counter() - t0},
    }
    series = {"dt": dt, "n_wash": n_wash, "targets": targets, "fitted": fitted,
              "actions": actions, "rewarded": rewarded}
    return summary, series


def plot(series, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    dt, nw = series["dt"], series["n_wash"]
    nt = len(series["targets"])
    t_fit = np.arange(nw, nt) * dt
    t_cl = (np.arange(len(series["actions"])) + nt) * dt
    k = series["targets"].shape[1]
    fig, axes = plt.subplots(k, 1, figsize=(9, 2.4 * k), sharex=True, squeeze=False)
    for i, ax in enumerate(axes[:, 0]):
        ax.plot(t_fit, series["targets"][nw:, i], "k--", lw=1, label="target")
        ax.plot(t_fit, series["fitted"][:, i], "C0", lw=1, label="readout (teacher forced)")
        ax.plot(t_cl, series["rewarded"][:, i], "k--", lw=1)
        ax.plot(t_cl, series["actions"][:, i], "C3", lw=1, label="closed loop")
        ax.set_ylabel(f"z{i + 1}")
    axes[0, 0].legend(fontsize=7, loc="upper right")
    axes[-1, 0].set_xlabel("time (s)")
    fig.tight_layout()
    save_figure(fig, path, dpi=100)
    plt.close(fig)


def main(argv=None) -> int:
    args = parse_args(argv)
    summary, series = run(args)
    os.makedirs(args.out, exist_ok=True)
    if not args.no_plot:
        summary["plot"] = os.path.join(args.out, "closed_loop.png")
        plot(series, summary["plot"])
    atomic_write_json(os.path.join(args.out, "summary.json"), summary, indent=2)
    if args.json:
        print(json.dumps(summary, indent=2))
    else:
        s = summary["seconds"]
        print(f"{summary['env']} ({summary['sheet']} sheet, task {args.task}): teacher forcing "
              f"{summary['n_washout']}+{summary['n_train']} steps in {s['teacher_forcing']:.1f} s")
        print(f"readout fit on {summary['n_sensors']} sensor creases: train MSE "
              f"{', '.join(f'{v:.3g}' for v in summary['mse_train'])}")
        print(f"closed loop {summary['n_closed_loop']} steps: MSE "
              f"{', '.join(f'{v:.3g}' for v in summary['closed_loop_mse'])} (combined "
              f"{summary['closed_loop_mse_combined']:.3g})"
              + (f"; ended early: {summary['closed_loop_diverged']}"
                 if summary["closed_loop_diverged"] else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
