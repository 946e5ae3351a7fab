"""PPO learning curves, env x seed, one run after another (issue 15, item 4).

Each run is one ``examples/train_ppo_*.py`` process (native vector env, ``VecNormalize``,
speed-aware evaluations, checkpoints, final video), capped by its own
``--total-timesteps`` and ``--max-wall-seconds`` and, as a safety net, by ``timeout``.
A run's files go to ``--runs/<env>/seed<k>/``; when it ends its summary is appended to
``--results/results.jsonl`` with its wall time and the load average before and after.
A rerun skips (env, seed) pairs already in ``results.jsonl`` and resumes an interrupted
run from its newest checkpoint (``--resume``; a resumed run gets its wall budget again);
``--steps N`` resumes finished runs that stopped short of N steps (the last row of a pair
counts; its wall time is the sum over its invocations).
Then one PNG per env: the deterministic evaluations' return and mean forward speed
against env steps, per seed and their mean, with the designed gait in the same env and
the reservoir closed loop's speed where the robot has one; ``--json`` prints the table.

    nice -n 10 .venv/bin/python benchmarks/learning_curves.py --json          # all, ~1 h
    .venv/bin/python benchmarks/learning_curves.py --envs kresling --seeds 0 --plot-only
    .venv/bin/python benchmarks/learning_curves.py --smoke --runs /tmp/lc --results /tmp/lc
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)

from origami_mj.atomic import append_line, atomic_write_json, save_figure  # noqa: E402

# Reference speeds (m/s) measured outside the envs, with the command that prints them:
# the Miura crawler's reservoir closed loop, seed 0, 60 s (docs/lab-log.md, "Closed loop
# (`origami-mj robot crawler --json`)": +64 mm in 60 s), and the quadruped's reservoir trot
# of issue 9, seed 0, 20 s (`origami-mj robot quadruped --json`, README: 4.6 mm/s).
# The reduced quadruped's own closed loop through its estimated creases: 4.83 mm/s, 0.141
# body lengths/s (benchmarks/quadruped_reduced_checks.py closed_loop, lab log "A reduced
# quadruped calibrated to the lattice").
CLOSED_LOOP = {"miura": (1.07e-3, "reservoir closed loop (origami-mj robot crawler)"),
               "quadruped": (4.60e-3, "reservoir trot (origami-mj robot quadruped)"),
               "quadruped_reduced": (4.83e-3, "reduced model's closed-loop trot "
                                              "(quadruped_reduced_checks.py closed_loop)")}

# Per env: the example, its options, the step cap and the training wall cap (s).
KRESLING = ["--n-envs", "16", "--n-steps", "128", "--batch-size", "256", "--eval-freq", "10000",
            "--checkpoint-freq", "20000"]
RUNS = {
    "kresling": {"script": "train_ppo_kresling_crawler.py", "steps": 100_000, "wall": 540,
                 "args": [*KRESLING, "--episode-seconds", "8", "--eval-episodes", "2",
                          "--steady-seconds", "32"]},
    # the second configuration, after "kresling" left 2 of 3 seeds holding the crawler
    # extended (a one-off start-up move that 8 s episodes pay for): 16 s episodes make the
    # one-off move worth less against a gait, and an entropy bonus keeps exploring
    "kresling_ent": {"script": "train_ppo_kresling_crawler.py", "steps": 100_000, "wall": 480,
                     "args": [*KRESLING, "--episode-seconds", "16", "--eval-episodes", "1",
                              "--ent-coef", "0.01", "--steady-seconds", "40"]},
    "miura": {"script": "train_ppo_miura_crawler.py", "steps": 60_000, "wall": 200,
              "args": ["--n-envs", "16", "--n-steps", "64", "--batch-size", "256",
                       "--episode-seconds", "8", "--eval-freq", "4096",
                       "--eval-episodes", "1", "--checkpoint-freq", "8192",
                       "--steady-seconds", "24"]},
    "quadruped": {"script": "train_ppo_quadruped.py", "steps": 30_000, "wall": 360,
                  "args": ["--n-envs", "8", "--n-steps", "64", "--batch-size", "128",
                           "--episode-seconds", "8", "--eval-freq", "2048",
                           "--eval-episodes", "1", "--checkpoint-freq", "2048",
                           "--steady-seconds", "16"]},
}
# The Miura crawler on the env's default since issue 31 (one 10 ms physics step per sample
# period, the elliptic friction cone; "miura" ran at the 2 ms step): the same trainer
# and the same 200 s of training, in which the faster env gives more samples (the step
# cap no longer binds)
RUNS["miura_fast"] = dict(RUNS["miura"], steps=400_000)
# The quadruped made learnable (issue 15, item 4, second attempt): a gait-clock
# observation (the teacher's signals are linear in it), episodes that end when the body
# tilts past 0.5 rad (a fall's drop along x is not walking) and a narrower initial action
# noise (std e^-1 of the [-1, 1] range: the full-range noise of SB3's default flails the
# body at tens of mm/s and flips it within seconds); frame skip 5 (50 ms) kept: at 100 ms
# the teacher itself walks 2.95 mm/s against 5.47. "quadruped_bc" is the curriculum:
# behaviour cloning of the teacher on 8 s of teacher-driven rollouts per world, then PPO.
QUADRUPED_ENV = ["--env-kwargs", json.dumps({"phase_observation": True, "fall_tilt": 0.5,
                                            "fall_forfeits_progress": True})]
QUADRUPED = ["--n-envs", "8", "--n-steps", "64", "--batch-size", "128", "--episode-seconds",
             "8", "--eval-freq", "2048", "--eval-episodes", "1", "--checkpoint-freq", "2048",
             "--steady-seconds", "16", *QUADRUPED_ENV]
RUNS["quadruped_phase"] = {"script": "train_ppo_quadruped.py", "steps": 100_000, "wall": 1200,
                           "args": [*QUADRUPED, "--log-std-init", "-1"]}
RUNS["quadruped_bc"] = {"script": "train_ppo_quadruped.py", "steps": 100_000, "wall": 600,
                        "args": [*QUADRUPED, "--log-std-init", "-2", "--learning-rate", "1e-4",
                                 "--bc-seconds", "8"]}
# From scratch on the reduced quadruped (model="reduced": ~70x the lattice's env steps/s,
# no native vector env, so the trainer steps a DummyVecEnv): the learnable settings of
# quadruped_phase, with rollouts of 2048 samples per update (8 worlds x 256) now that
# samples are cheap; 1050 s of training keeps a run, evaluation and video within 20 min.
REDUCED_ENV = ["--env-kwargs", json.dumps({"model": "reduced", "phase_observation": True,
                                          "fall_tilt": 0.5, "fall_forfeits_progress": True})]
RUNS["quadruped_reduced"] = {
    "script": "train_ppo_quadruped.py", "steps": 3_000_000, "wall": 1050,
    "args": ["--n-envs", "8", "--n-steps", "256", "--batch-size", "128", "--episode-seconds",
             "8", "--eval-freq", "20480", "--eval-episodes", "1", "--checkpoint-freq",
             "40960", "--steady-seconds", "16", "--log-std-init", "-1", *REDUCED_ENV]}
# The same on the recalibrated reduced model (REDUCED_PARAMS of the widened calibration,
# benchmarks/quadruped_reduced_commands.py), 7 min of training per seed: the first
# calibration's seeds plateaued from ~300k steps (~7 min at their rates).
RUNS["quadruped_reduced_wide"] = {**RUNS["quadruped_reduced"], "wall": 420}
# The same with the action box at +-1 instead of +-2 (action_limit=1: the rest-angle
# offset at most W tanh(1) = 0.76 W, the teacher gaits' own peak, the signals peaking at
# |z| = 1): the first policies held 37-38 % of their commands at +-2, and beyond |z| = 1 the
# lattice falls (random actions of +-2, the trot's signals saturated to +-2 at 3.4 Hz) where
# the reduced model walks on; within it they mostly agree (the 3.4 Hz bang-bang at +-1:
# lattice +10.8, reduced +5.8 mm/s; random +-1, seed 0: +1.5, +1.2; seed 1: the lattice
# falls at 6.7 s; benchmarks/quadruped_reduced_commands.py compare --box1). The actuator's
# range changes, not the reward.
REDUCED_BOX1_ENV = ["--env-kwargs", json.dumps({"model": "reduced", "phase_observation": True,
                                               "fall_tilt": 0.5, "fall_forfeits_progress": True,
                                               "action_limit": 1.0})]
RUNS["quadruped_reduced_box1"] = {
    "script": "train_ppo_quadruped.py", "steps": 3_000_000, "wall": 420,
    "args": [*RUNS["quadruped_reduced"]["args"][:-2], *REDUCED_BOX1_ENV]}
# And with the rest angles' rate limit at the trot's own peak rate (max_fold_rate 9.42
# rad/s, env.gait_fold_rate, instead of twice it), a slower actuator: the policies of
# "quadruped_reduced_wide" and "_box1" chatter (~10 reversals per second per channel
# against the teacher's 3) and still walk the reduced model at 13-16 mm/s where the
# lattice stands or goes backward under their actions.
REDUCED_SLOW_ENV = ["--env-kwargs", json.dumps({"model": "reduced", "phase_observation": True,
                                               "fall_tilt": 0.5, "fall_forfeits_progress": True,
                                               "action_limit": 1.0,
                                               "max_fold_rate": 9.424731451642169})]
RUNS["quadruped_reduced_slow"] = {
    "script": "train_ppo_quadruped.py", "steps": 3_000_000, "wall": 420,
    "args": [*RUNS["quadruped_reduced"]["args"][:-2], *REDUCED_SLOW_ENV]}
# The same as quadruped_reduced_wide on the registered env as it is (model="reduced" only:
# no gait clock, only a flip ends an episode, a fall forfeits nothing): do the learnable
# settings make the reduced model learnable, or is it so by itself?
RUNS["quadruped_reduced_defaults"] = {
    **RUNS["quadruped_reduced_wide"],
    "args": [*RUNS["quadruped_reduced"]["args"][:-2], "--env-kwargs",
             json.dumps({"model": "reduced"})]}
# Pretrained on the fast model, fine-tuned on the reference: each quadruped_reduced_wide
# seed's final policy and observation statistics (--init-from; its run folder under
# --runs) trained on the lattice with the learnable settings, the update size and the
# cautious learning rate of quadruped_bc, for 600 s. PPO throughout, no cloning.
RUNS["quadruped_finetune"] = {
    "script": "train_ppo_quadruped.py", "steps": 100_000, "wall": 600,
    "args": [*QUADRUPED, "--learning-rate", "1e-4",
             "--init-from", "{runs}/quadruped_reduced_wide/seed{seed}"]}
SMOKE = ["--n-envs", "2", "--n-steps", "32", "--batch-size", "32", "--episode-seconds", "1",
         "--eval-freq", "64", "--eval-episodes", "1", "--checkpoint-freq", "64",
         "--video-size", "160x120"]


def load_average() -> list[float]:
    return [round(x, 2) for x in os.getloadavg()]


def finished(results_path: str) -> dict:
    """(env, seed) -> result row of the runs already in ``results.jsonl``."""
    done = {}
    if os.path.exists(results_path):
        with open(results_path) as f:
            for line in f:
                try:
                    row = json.loads(line)
                except json.JSONDecodeError:
                    continue  # a torn last line (append_line never writes one itself)
                if row.get("status") == "ok":
                    done[(row["env"], row["seed"])] = row
    return done


def run_one(env: str, seed: int, args, previous: dict | None = None) -> dict:
    """One training run as a subprocess; returns its result row (status 'ok' or why not).
    ``previous``: the row of the finished run this one extends (resumed to more steps)."""
    cfg = RUNS[env]
    out = os.path.join(args.runs, env, f"seed{seed}")
    steps = 128 if args.smoke else args.steps or cfg["steps"]
    wall = 60 if args.smoke else cfg["wall"]
    cmd = [sys.executable, os.path.join(ROOT, "examples", cfg["script"]), "--json", "--resume",
           "--out", out, "--seed", str(seed), "--total-timesteps", str(steps),
           "--max-wall-seconds", str(wall), "--video-size", args.video_size,
           *(SMOKE if args.smoke else
             [a.replace("{seed}", str(seed)).replace("{runs}", args.runs)
              for a in cfg["args"]])]
    if args.no_video:
        cmd.append("--no-video")
    # the cap for evaluation, video and start-up on top of the training wall time
    limit = int(wall * 1.5 + 300)
    row = {"env": env, "seed": seed, "out": out, "command": " ".join(cmd),
           "load_before": load_average()}
    t0 = time.perf_counter()
    p = subprocess.run(["timeout", str(limit), *cmd], capture_output=True, text=True, cwd=ROOT)
    row["wall_seconds"] = time.perf_counter() - t0
    before = previous.get("wall_seconds_total", previous["wall_seconds"]) if previous else 0.0
    # a refresh trains no further: the run's wall time stays its training runs'
    row["wall_seconds_total"] = before if args.refresh and previous else (
        row["wall_seconds"] + before)
    row["load_after"] = load_average()
    if p.returncode != 0:
        row.update(status=f"exit {p.returncode}", stderr=p.stderr[-2000:])
        return row
    s = json.loads(p.stdout)
    if args.refresh and previous and s["resumed_from_timesteps"] == s["total_timesteps"]:
        s["train_seconds"] = previous["summary"]["train_seconds"]  # no training this time
    row.update(status="ok", summary=s)
    return row


def keep_small_files(row: dict, results_dir: str) -> None:
    """Copy the run's summary, evaluations and (if under 2 MB) video into ``results_dir``."""
    dst = os.path.join(results_dir, row["env"], f"seed{row['seed']}")
    os.makedirs(dst, exist_ok=True)
    for name in ("summary.json", "evaluations.jsonl"):
        src = os.path.join(row["out"], name)
        if os.path.exists(src):
            shutil.copyfile(src, os.path.join(dst, name))
    video = row["summary"].get("video", {}).get("path")
    if video and os.path.exists(video) and os.path.getsize(video) < 2_000_000:
        shutil.copyfile(video, os.path.join(dst, os.path.basename(video)))


def env_table(env: str, rows: list[dict]) -> dict:
    s0 = rows[0]["summary"]
    gait = s0.get("designed_gait") or {}
    per_seed = []
    for r in rows:
        s = r["summary"]
        h = s["eval_history"]
        per_seed.append({
            "seed": r["seed"], "timesteps": s["total_timesteps"],
            "wall_seconds": round(r.get("wall_seconds_total", r["wall_seconds"]), 1),
            "train_seconds": round(s["train_seconds"], 1),
            "load_before": r["load_before"], "load_after": r["load_after"],
            "final_return": s["final_eval_mean_reward"],
            "final_speed": s["final_eval_mean_speed"],
            "best_eval_speed": max(h["mean_speed"]) if h["mean_speed"] else None,
            "final_unphysical_steps": s["final_eval_unphysical_steps"],
            "eval_unphysical_steps": int(sum(h["unphysical_steps"])),
            "random_return": s["random_policy_mean_reward"],
            # the curriculum's cloned policy before PPO (deterministic, one evaluation)
            "bc_speed": ((s.get("behaviour_cloning") or {}).get("eval") or {}).get(
                "mean_speed"),
            # an --init-from run's starting policy on this env, before any update
            "init_speed": (s.get("initialised_from_eval") or {}).get("mean_speed"),
            "steady_speed": ((s.get("steady") or {}).get("policy") or {}).get("steady_speed"),
            "video": s.get("video", {}).get("path")})
    finals = [p["final_speed"] for p in per_seed]
    out = {"env": s0["env"], "seeds": per_seed,
           "final_speed_mean": float(np.mean(finals)),
           "final_speed_min": float(np.min(finals)),
           "designed_gait_return": gait.get("return"),
           "designed_gait_speed": gait.get("mean_speed"),
           "episode_seconds": s0["episode_seconds"], "ent_coef": s0.get("ent_coef", 0.0),
           "designed_gait_steady_speed": ((s0.get("steady") or {}).get("designed") or {}
                                          ).get("steady_speed")}
    base = env.split("_")[0]  # "quadruped_bc" is a configuration of "quadruped"
    if env in CLOSED_LOOP or base in CLOSED_LOOP:
        out["closed_loop_speed"], out["closed_loop_source"] = CLOSED_LOOP.get(
            env, CLOSED_LOOP.get(base))
    goal = out.get("closed_loop_speed", out["designed_gait_speed"])
    out["goal_speed"] = goal
    out["seeds_at_goal"] = int(sum(f >= goal for f in finals)) if goal is not None else None
    return out


def plot_env(env: str, rows: list[dict], table: dict, path: str) -> str:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax_r, ax_v) = plt.subplots(1, 2, figsize=(10, 4))
    curves = []
    for r in rows:
        s = r["summary"]
        h = s["eval_history"]
        t, ret, v = list(h["timesteps"]), list(h["mean_reward"]), list(h["mean_speed"])
        # the cloned policy before PPO, or an --init-from run's starting policy, at step 0
        bc = (s.get("behaviour_cloning") or {}).get("eval") or s.get("initialised_from_eval")
        if bc:
            t, ret, v = [0] + t, [bc["mean_reward"]] + ret, [bc["mean_speed"]] + v
        if not t or s["total_timesteps"] > t[-1]:  # the final evaluation after training
            t.append(s["total_timesteps"])
            ret.append(s["final_eval_mean_reward"])
            v.append(s["final_eval_mean_speed"])
        t, ret, v = np.asarray(t), np.asarray(ret), 1e3 * np.asarray(v)
        ax_r.plot(t, ret, ".-", lw=0.8, alpha=0.6, label=f"seed {r['seed']}")
        ax_v.plot(t, v, ".-", lw=0.8, alpha=0.6, label=f"seed {r['seed']}")
        curves.append((t, ret, v))
    if len(curves) > 1:  # the mean over seeds on the steps every seed evaluated at
        common = sorted(set.intersection(*(set(c[0].tolist()) for c in curves)))
        if common:
            mr = np.mean([[c[1][list(c[0]).index(t)] for t in common] for c in curves], 0)
            mv = np.mean([[c[2][list(c[0]).index(t)] for t in common] for c in curves], 0)
            ax_r.plot(common, mr, "k-", lw=2, label="mean of seeds")
            ax_v.plot(common, mv, "k-", lw=2, label="mean of seeds")
    if table["designed_gait_return"] is not None:
        ax_r.axhline(table["designed_gait_return"], color="green", ls=":",
                     label="designed gait (same env)")
    if table["designed_gait_speed"] is not None:
        ax_v.axhline(1e3 * table["designed_gait_speed"], color="green", ls=":",
                     label="designed gait (same env)")
    if "closed_loop_speed" in table:
        ax_v.axhline(1e3 * table["closed_loop_speed"], color="red", ls="--",
                     label=table["closed_loop_source"])
    ax_r.set_xlabel("environment steps")
    ax_r.set_ylabel("eval episode return")
    ax_v.set_xlabel("environment steps")
    ax_v.set_ylabel("eval mean forward speed (mm/s)")
    ax_r.legend(fontsize=7)
    ax_v.legend(fontsize=7)
    fig.suptitle(f"PPO on {table['env']} (deterministic evaluations)\nlast point of a seed: "
                 "its final evaluation; at step 0: the cloned or starting policy, if any",
                 fontsize=10)
    fig.tight_layout()
    save_figure(fig, path, dpi=110)
    plt.close(fig)
    return path


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--envs", default="kresling,kresling_ent,miura,quadruped,quadruped_phase,"
                                     "quadruped_bc",
                   help=f"comma-separated, of {sorted(RUNS)}")
    p.add_argument("--seeds", default=None,
                   help="comma-separated (default: 0,1,2; the quadruped 0 only)")
    p.add_argument("--runs", default=os.path.join(ROOT, "out", "learning_curves"))
    p.add_argument("--results", default=os.path.join(ROOT, "benchmarks", "results",
                                                     "learning_curves"))
    p.add_argument("--video-size", default="320x240")
    p.add_argument("--no-video", action="store_true")
    p.add_argument("--plot-only", action="store_true", help="no training: redraw and report")
    p.add_argument("--smoke", action="store_true", help="128 steps per run (a test)")
    p.add_argument("--refresh", action="store_true",
                   help="rerun finished runs' final evaluation, steady speed and video "
                        "from their final model (no training unless --steps asks for more)")
    p.add_argument("--steps", type=int, default=None,
                   help="env steps per run instead of the env's cap; finished runs with "
                        "fewer are resumed from their last checkpoint to this many")
    p.add_argument("--json", action="store_true")
    args = p.parse_args(argv)
    envs = [e.strip() for e in args.envs.split(",") if e.strip()]
    for e in envs:
        if e not in RUNS:
            raise ValueError(f"--envs entry {e!r} is invalid: must be one of {sorted(RUNS)}")
    results_path = os.path.join(args.results, "results.jsonl")
    report = {}
    for env in envs:
        seeds = ([int(s) for s in args.seeds.split(",")] if args.seeds
                 else [0] if env == "quadruped" else [0, 1, 2])
        for seed in seeds:
            prev = finished(results_path).get((env, seed))
            if args.plot_only or (prev and not args.refresh and not (
                    args.steps and prev["summary"]["total_timesteps"] < args.steps)):
                continue
            row = run_one(env, seed, args, prev)
            if row["status"] == "ok":
                keep_small_files(row, args.results)
            append_line(results_path, json.dumps(row))
            print(f"{env} seed {seed}: {row['status']} in {row['wall_seconds']:.0f} s "
                  f"(load {row['load_before']} -> {row['load_after']})", file=sys.stderr)
        done = finished(results_path)
        rows = [done[(env, s)] for s in seeds if (env, s) in done]
        if rows:
            report[env] = env_table(env, rows)
            report[env]["curve"] = plot_env(env, rows, report[env],
                                            os.path.join(args.results, f"{env}.png"))
    summary_path = os.path.join(args.results, "summary.json")
    kept = {}  # the other envs' tables stay: a run of some envs updates theirs only
    if os.path.exists(summary_path):
        with open(summary_path) as f:
            kept = {k: v for k, v in json.load(f).items() if k != "provenance"}
    atomic_write_json(summary_path, {**kept, **report})
    if args.json:
        print(json.dumps(report, indent=2))
    else:
        for env, t in report.items():
            goal = t["goal_speed"]
            steady = [x["steady_speed"] for x in t["seeds"] if x["steady_speed"] is not None]
            print(f"{env} ({t['env']}, {t['episode_seconds']:g} s episodes): final eval speed "
                  f"{1e3 * t['final_speed_mean']:.3g} mm/s mean of {len(t['seeds'])} seeds "
                  f"(min {1e3 * t['final_speed_min']:.3g}); goal {1e3 * goal:.3g} mm/s; "
                  f"{t['seeds_at_goal']} seeds at or above it; "
                  f"{min(x['timesteps'] for x in t['seeds'])}-"
                  f"{max(x['timesteps'] for x in t['seeds'])} env steps in "
                  f"{min(x['train_seconds'] for x in t['seeds']):.0f}-"
                  f"{max(x['train_seconds'] for x in t['seeds']):.0f} s of training, "
                  f"{min(x['wall_seconds'] for x in t['seeds']):.0f}-"
                  f"{max(x['wall_seconds'] for x in t['seeds']):.0f} s wall"
                  + (f"; after the training horizon {', '.join(f'{1e3 * v:.2f}' for v in steady)}"
                     f" mm/s (designed gait {1e3 * t['designed_gait_steady_speed']:.2f})"
                     if steady and t["designed_gait_steady_speed"] is not None else "")
                  + (f"; behaviour cloning alone (before PPO) "
                     f"{', '.join(f'{1e3 * x:.2f}' for x in bc)} mm/s"
                     if (bc := [x["bc_speed"] for x in t["seeds"]
                                if x["bc_speed"] is not None]) else "")
                  + (f"; the starting policy (before PPO) "
                     f"{', '.join(f'{1e3 * x:.2f}' for x in init)} mm/s"
                     if (init := [x.get("init_speed") for x in t["seeds"]
                                  if x.get("init_speed") is not None]) else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
