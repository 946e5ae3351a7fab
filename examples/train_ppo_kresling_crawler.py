"""PPO (Stable-Baselines3) on ``origami_mj/KreslingCrawler-v0``: learn to crawl with one length.

    .venv/bin/pip install -e ".[rl]"        # stable-baselines3 and a CPU torch
    .venv/bin/python examples/train_ppo_kresling_crawler.py                 # 200k steps
    .venv/bin/python examples/train_ppo_kresling_crawler.py --smoke --json  # seconds, for CI
    .venv/bin/python examples/train_ppo_kresling_crawler.py --n-envs 4 --total-timesteps 1e6

The agent commands the crawler's total length (the env's one action, filtered by the
speed- and force-limited servo); the reward is the head's forward speed minus a cost on
fast length changes. Training steps ``--n-envs`` worlds in the native vector env
(``gym.make_vec(..., vectorization_mode="vector_entry_point")``: one ``mujoco.rollout``
per step on C threads) through :class:`origami_mj.envs.SB3VecEnv` (:func:`vec_env`), the
reduced quadruped (``OrigamiQuadruped-v0`` with ``model="reduced"``) too. The action is
rescaled to [-1, 1] and the observation normalised with running statistics (``VecNormalize``,
saved next to the model). ``CheckpointCallback`` writes
``checkpoints/``; every ``--eval-freq`` steps the deterministic policy is evaluated for its
return and its mean forward speed, with the steps ``info["unphysical_speed"]`` flagged
(``evaluations.jsonl``, ``best_model.zip``; ``ppo_speed.py``). ``--max-wall-seconds`` stops
training early (the rest still runs); ``--resume`` continues from the newest checkpoint in
``--out`` (``--repair``: a damaged checkpoint or evaluation log is set aside, the newest
good checkpoint resumed); ``--out/manifest.json`` names the env and the settings a resume
must keep. At the end the final
policy is evaluated against the random policy and recorded to ``ppo_crawler.mp4`` through
:func:`origami_mj.rendering.record.record`, and the learning curve is plotted
(``learning_curve.png``). Everything goes to ``--out``. ``train_ppo_quadruped.py`` runs
the same on ``OrigamiQuadruped-v0``.
"""

from __future__ import annotations

import argparse
import json
import os
import pickle
import sys
import time

import numpy as np

from origami_mj.atomic import atomic_write_json, save_figure

ENV_ID = "origami_mj.envs:origami_mj/KreslingCrawler-v0"


def plot_curve(summary: dict, path: str) -> str:
    """The learning curve: evaluation return vs steps, the random policy as a line."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    h = summary["eval_history"]
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(h["timesteps"], h["mean_reward"], "o-", label="PPO (deterministic eval)")
    ax.axhline(summary["random_policy_mean_reward"], color="gray", ls="--",
               label="random policy")
    if summary.get("designed_gait"):
        ax.axhline(summary["designed_gait"]["return"], color="green", ls=":",
                   label="designed gait")
    ax.set_xlabel("environment steps")
    ax.set_ylabel("mean episode return")
    ax.set_title(summary["env"])
    ax.legend()
    fig.tight_layout()
    save_figure(fig, path, dpi=120)
    plt.close(fig)
    return path


def parse_args(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--smoke", action="store_true",
                   help="a few hundred steps, 2 envs, 1 s episodes: runs in seconds (CI)")
    p.add_argument("--out", default="out/train_ppo_kresling_crawler")
    p.add_argument("--n-envs", type=int, default=16, help="worlds of the native vector env")
    p.add_argument("--threads", type=int, default=None,
                   help="rollout threads (default: the machine's cores)")
    p.add_argument("--total-timesteps", type=float, default=200_000)
    p.add_argument("--n-steps", type=int, default=512, help="PPO rollout steps per env")
    p.add_argument("--batch-size", type=int, default=64)
    p.add_argument("--episode-seconds", type=float, default=8.0)
    p.add_argument("--eval-freq", type=int, default=10_000, help="total env steps between evals")
    p.add_argument("--eval-episodes", type=int, default=3)
    p.add_argument("--checkpoint-freq", type=int, default=50_000, help="total env steps")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--no-video", action="store_true")
    p.add_argument("--video-size", default="480x360", help="WIDTHxHEIGHT of the final video")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.add_argument("--max-wall-seconds", type=float, default=None,
                   help="stop training after this much wall time (s), then finish as usual")
    p.add_argument("--ent-coef", type=float, default=0.0,
                   help="PPO's entropy bonus (SB3's default 0)")
    p.add_argument("--steady-seconds", type=float, default=0.0,
                   help="also run the final policy and the designed gait for this long "
                        "and report their speed after the first --episode-seconds (0: no)")
    p.add_argument("--env-kwargs", type=json.loads, default={},
                   help='JSON of extra env arguments, e.g. \'{"phase_observation": true}\'')
    p.add_argument("--log-std-init", type=float, default=0.0,
                   help="initial log std of the policy's actions in [-1, 1] (SB3's 0)")
    p.add_argument("--learning-rate", type=float, default=3e-4)
    p.add_argument("--bc-seconds", type=float, default=0.0,
                   help="curriculum: first clone env.teacher_action() from this many "
                        "simulated seconds per world (bc_teacher.py), then PPO (0: none)")
    p.add_argument("--bc-epochs", type=int, default=200)
    p.add_argument("--init-from", default=None, metavar="RUN_DIR",
                   help="start from another run's final policy and observation statistics "
                        "(RUN_DIR/<name>.zip and vecnormalize.pkl, same observation and "
                        "action shapes: e.g. a policy learned on the reduced quadruped, "
                        "fine-tuned on the lattice); this run's own PPO settings")
    p.add_argument("--resume", action="store_true",
                   help="continue from the newest checkpoint in --out/checkpoints, if any")
    p.add_argument("--repair", action="store_true",
                   help="--resume a damaged folder: set a bad checkpoint or evaluation line "
                        "aside (*.rejected) and resume from the newest good checkpoint")
    args = p.parse_args(argv)
    if args.smoke:
        args.n_envs = 2
        args.total_timesteps = 128
        args.n_steps = 32
        args.batch_size = 32
        args.episode_seconds = 1.0
        args.eval_freq = 64
        args.eval_episodes = 1
        args.checkpoint_freq = 64
        args.video_size = "160x120"
    args.total_timesteps = int(args.total_timesteps)
    return args


def rescaled(env):
    from gymnasium.wrappers import RescaleAction

    return RescaleAction(env, min_action=-1.0, max_action=1.0)


def vec_env(env_id: str, num_envs: int, seed: int, nthread, env_kwargs: dict):
    """``num_envs`` worlds of the env as an SB3 VecEnv acting in [-1, 1], world i seeded
    ``seed + i`` at its first reset: the native vector env (:class:`SB3VecEnv`, the worlds
    stepped on ``nthread`` C threads, truncated at ``env_kwargs["max_episode_steps"]``)."""
    from origami_mj.envs import SB3VecEnv

    return SB3VecEnv(env_id, num_envs, seed=seed, rescale_action=True, nthread=nthread,
                     **env_kwargs)


def mean_random_return(venv, episodes: int, seed: int) -> float:
    """Mean episode return of uniform random actions on a 1-env VecEnv."""
    venv.action_space.seed(seed)
    venv.seed(seed)
    venv.reset()
    returns = []
    while len(returns) < episodes:
        _, _, done, info = venv.step(np.array([venv.action_space.sample()]))
        if done[0]:
            returns.append(float(info[0]["episode"]["r"]))  # the Monitor's episode return
    return float(np.mean(returns))


def designed_action(env_id: str, u):
    """``act(k, obs)``: the designed gait's action at env step k in the env ``u`` (the
    Kresling / compliant triangle wave of ``origami-mj crawl``, or the ground robots'
    teacher signals), or None for envs without one."""
    if "KreslingCrawler" in env_id:
        from origami_mj.robots.kresling_crawler.robot import KreslingCrawler

        c = KreslingCrawler(cycle_period=4.0)
        return lambda k, obs: [float(c.commanded_length((k + 1) * u.dt))]
    if "CompliantCrawler" in env_id:
        return lambda k, obs: [float(u.crawler.commanded_length((k + 1) * u.dt))]
    if hasattr(u, "teacher_action"):
        return lambda k, obs: u.teacher_action()
    return None


def designed_return(env_id: str, env_kwargs: dict, seed: int) -> dict:
    """Return and mean forward speed (m/s) of one episode of the designed gait in the same
    env (:func:`designed_action`); None for envs without one."""
    import gymnasium as gym

    from ppo_speed import rollout_speed

    env = gym.make(env_id, **env_kwargs)
    act = designed_action(env_id, env.unwrapped)
    out = None if act is None else rollout_speed(env, act, seed)
    env.close()
    return out


# the settings a resumed run must share with the run in its folder
IDENTITY = ("env", "seed", "n_envs", "episode_seconds", "env_kwargs", "n_steps",
            "batch_size", "learning_rate", "ent_coef", "log_std_init", "bc_seconds",
            "bc_epochs", "init_from", "smoke")


def initialise_from(model, train_env, run_dir: str, name: str) -> None:
    """Give ``model`` the final policy (weights, log std) of the run in ``run_dir`` (its
    manifest's model name, else ``name``) and ``train_env`` its observation and return
    statistics, which go on adapting here. The shapes must match (a ValueError says which
    differs)."""
    from stable_baselines3 import PPO
    from stable_baselines3.common.vec_env import VecNormalize

    manifest = os.path.join(run_dir, "manifest.json")
    if os.path.exists(manifest):  # the run's own model name (another script's runs too)
        with open(manifest) as f:
            name = json.load(f).get("name", name)
    zip_path = os.path.join(run_dir, f"{name}.zip")
    norm_path = os.path.join(run_dir, "vecnormalize.pkl")
    for path in (zip_path, norm_path):
        if not os.path.exists(path):
            raise ValueError(f"--init-from={run_dir!r} is invalid: {path} does not exist "
                             "(a finished run's folder holds it)")
    src = PPO.load(zip_path, device="cpu")
    for what, a, b in (("observation", src.observation_space, model.observation_space),
                       ("action", src.action_space, model.action_space)):
        if a.shape != b.shape:
            raise ValueError(f"--init-from={run_dir!r} is invalid: its {what} shape {a.shape} "
                             f"is not this env's {b.shape}")
    model.policy.load_state_dict(src.policy.state_dict())
    with open(norm_path, "rb") as f:
        stats = pickle.load(f)
    if not isinstance(stats, VecNormalize):
        raise ValueError(f"--init-from={run_dir!r} is invalid: {norm_path} is not a VecNormalize")
    train_env.obs_rms = stats.obs_rms
    train_env.ret_rms = stats.ret_rms


def open_run(args, env_id: str, name: str):
    """Check (or write) ``--out/manifest.json``: a resume into another run's folder, or
    one whose checkpoints have no manifest, stops (RunFolderError)."""
    from origami_mj.run_folder import open_manifest

    want = {"env": env_id.split(":")[-1], "name": name,
            **{k: getattr(args, k) for k in IDENTITY if k != "env"}}
    data = [os.path.join(args.out, "checkpoints"), os.path.join(args.out, f"{name}.zip")]
    return open_manifest(os.path.join(args.out, "manifest.json"), "ppo", want,
                         ("name",) + IDENTITY, data_files=data if args.resume else (),
                         repair=args.repair)


def main(argv=None, env_id: str = ENV_ID, name: str = "ppo_crawler",
         default_out: str = "out/train_ppo_kresling_crawler") -> int:
    """Train (see the module docstring); a run folder that cannot be resumed as asked is
    one line on stderr and exit status 2."""
    from origami_mj.run_folder import RunFolderError

    try:  # a bad argument or run folder: one line
        return _train(argv, env_id, name, default_out)
    except (RunFolderError, ValueError) as exc:
        print(f"{os.path.basename(sys.argv[0]) or 'train_ppo'}: error: {exc}", file=sys.stderr)
        return 2


def _train(argv, env_id, name, default_out) -> int:
    from origami_mj.run_folder import RunFolderError, check_out

    args = parse_args(argv)
    if args.out == "out/train_ppo_kresling_crawler":
        args.out = default_out
    check_out(args.out)
    if args.repair and not args.resume:
        raise ValueError("--repair is invalid without --resume")
    ENV_ID = env_id  # noqa: N806 (the env this run trains on)
    t0 = time.perf_counter()
    import torch
    from stable_baselines3 import PPO
    import gymnasium as gym
    from ppo_speed import (SpeedEvalCallback, WallClockLimit, checkpoint_problem,
                           evaluate_speed, latest_checkpoint, read_history, rollout_speed)

    from origami_mj.run_folder import OUT_HINT, set_aside
    from stable_baselines3.common.callbacks import CheckpointCallback
    from stable_baselines3.common.vec_env import (DummyVecEnv, VecMonitor, VecNormalize,
                                                  sync_envs_normalization)

    torch.set_num_threads(1)  # the envs want the cores; the MLP is tiny
    os.makedirs(args.out, exist_ok=True)
    open_run(args, ENV_ID, name)
    probe = gym.make(ENV_ID, **args.env_kwargs).unwrapped
    weight = probe.forward_reward_weight  # reward_forward / weight = forward speed, m/s
    dt = probe.dt  # s per env step: --episode-seconds in the steps TimeLimit counts
    probe.close()
    env_kwargs = {**args.env_kwargs,
                  "max_episode_steps": max(1, int(round(args.episode_seconds / dt)))}
    ckpt_dir = os.path.join(args.out, "checkpoints")
    resume = latest_checkpoint(ckpt_dir, name, args.repair) if args.resume else None
    final_zip = os.path.join(args.out, f"{name}.zip")
    final_norm = os.path.join(args.out, "vecnormalize.pkl")
    bad = (checkpoint_problem(final_zip, final_norm) if args.resume
           and os.path.exists(final_zip) and os.path.exists(final_norm) else None)
    if bad and args.repair:
        set_aside(final_zip)
        set_aside(final_norm)
    elif bad:
        raise RunFolderError(*bad, "rerun with --repair to set it aside and resume from "
                             f"the newest good checkpoint, or {OUT_HINT}")
    if args.resume and os.path.exists(final_zip) and os.path.exists(final_norm):
        # a finished run: its final model (saved before its VecNormalize) is the newest
        n = PPO.load(final_zip, device="cpu").num_timesteps
        if resume is None or n >= resume[0]:
            resume = (n, final_zip, final_norm)
    venv = VecMonitor(vec_env(ENV_ID, args.n_envs, args.seed, args.threads, env_kwargs))
    if resume:
        train_env = VecNormalize.load(resume[2], venv)
    else:
        train_env = VecNormalize(venv, norm_obs=True, norm_reward=True, clip_obs=10.0)
    eval_env = VecMonitor(vec_env(ENV_ID, 1, args.seed + 1000, 0, env_kwargs))
    eval_env = VecNormalize(eval_env, training=False, norm_obs=True, norm_reward=False,
                            clip_obs=10.0)
    def per_env(total):  # the callbacks count calls, one call = n_envs steps
        return max(1, total // args.n_envs)

    checkpoints = CheckpointCallback(save_freq=per_env(args.checkpoint_freq),
                                     save_path=ckpt_dir, name_prefix=name,
                                     save_vecnormalize=True)
    log_path = os.path.join(args.out, "evaluations.jsonl")
    if resume:
        try:
            model = PPO.load(resume[1], env=train_env, device="cpu")
        except (ValueError, KeyError) as exc:  # e.g. another env's spaces
            raise RunFolderError(resume[1], f"is not a model of this run ({exc})") from None
    else:
        model = PPO("MlpPolicy", train_env, n_steps=args.n_steps, batch_size=args.batch_size,
                    n_epochs=1 if args.smoke else 10, gamma=0.99,
                    learning_rate=args.learning_rate, ent_coef=args.ent_coef, seed=args.seed,
                    device="cpu", verbose=0, policy_kwargs={"log_std_init": args.log_std_init})
    init_eval = None
    if args.init_from and not resume:
        initialise_from(model, train_env, args.init_from, name)
        sync_envs_normalization(train_env, eval_env)
        # the starting policy on this env, before any update (the curve's step 0)
        init_eval = evaluate_speed(model, eval_env, args.eval_episodes, weight)
        atomic_write_json(os.path.join(args.out, "init_eval.json"), init_eval, indent=2)
    elif resume and os.path.exists(os.path.join(args.out, "init_eval.json")):
        with open(os.path.join(args.out, "init_eval.json")) as f:
            init_eval = json.load(f)
    bc = None
    if args.bc_seconds > 0 and not resume:
        from bc_teacher import clone_teacher

        bc = clone_teacher(model, train_env, args.bc_seconds, epochs=args.bc_epochs,
                           seed=args.seed)
        sync_envs_normalization(train_env, eval_env)
        bc["eval"] = evaluate_speed(model, eval_env, args.eval_episodes, weight)
        atomic_write_json(os.path.join(args.out, "bc.json"), bc, indent=2)
    elif resume and os.path.exists(os.path.join(args.out, "bc.json")):
        with open(os.path.join(args.out, "bc.json")) as f:
            bc = json.load(f)
    t_train = time.perf_counter()
    history = read_history(log_path, resume[0], args.repair) if resume else []
    evaluation = SpeedEvalCallback(eval_env, per_env(args.eval_freq), args.eval_episodes,
                                   weight, log_path, history, t0=t_train)
    callbacks = [checkpoints, evaluation]
    if args.max_wall_seconds is not None:
        callbacks.append(WallClockLimit(args.max_wall_seconds, t_train))
    remaining = args.total_timesteps - model.num_timesteps
    if remaining > 0:
        model.learn(total_timesteps=remaining, callback=callbacks,
                    reset_num_timesteps=not resume)
    train_seconds = time.perf_counter() - t_train
    model_path, norm_path = final_zip, final_norm
    model.save(model_path)
    train_env.save(norm_path)
    sync_envs_normalization(train_env, eval_env)
    train_env.close()

    final = evaluate_speed(model, eval_env, args.eval_episodes, weight)
    mean_r, std_r = final["mean_reward"], float(np.std(final["episode_returns"]))
    random_r = mean_random_return(eval_env.venv, args.eval_episodes, args.seed)
    steady = None
    if args.steady_seconds > args.episode_seconds:
        long_kwargs = dict(env_kwargs,
                           max_episode_steps=max(1, int(round(args.steady_seconds / dt))))
        env = gym.make(ENV_ID, **long_kwargs)
        box = env.action_space
        skip = int(round(args.episode_seconds / env.unwrapped.dt))

        def learned(k, obs):  # the deterministic policy, mapped from [-1, 1] onto the box
            a = model.predict(eval_env.normalize_obs(obs), deterministic=True)[0]
            return box.low + (np.clip(a, -1.0, 1.0) + 1.0) * 0.5 * (box.high - box.low)

        steady = {"seconds": args.steady_seconds,
                  "policy": rollout_speed(env, learned, args.seed + 1000, skip)}
        act = designed_action(ENV_ID, env.unwrapped)
        if act is not None:
            steady["designed"] = rollout_speed(env, act, args.seed + 1000, skip)
        env.close()
    eval_env.close()
    gait = designed_return(ENV_ID, env_kwargs, args.seed + 1000)

    summary = {
        "env": ENV_ID.split(":")[-1],
        "total_timesteps": int(model.num_timesteps),
        "n_envs": args.n_envs,
        "vector_env": "native (worlds stepped on C threads)",
        "episode_seconds": args.episode_seconds,
        "final_eval_mean_reward": float(mean_r),
        "final_eval_std_reward": float(std_r),
        "final_eval_mean_speed": final["mean_speed"],
        "final_eval_episode_speeds": final["episode_speeds"],
        "final_eval_unphysical_steps": final["unphysical_steps"],
        "stopped_by_wall_clock": bool(args.max_wall_seconds is not None
                                      and callbacks[-1].stopped),
        "resumed_from_timesteps": resume[0] if resume else None,
        "ent_coef": args.ent_coef,
        "env_kwargs": args.env_kwargs,
        "log_std_init": args.log_std_init,
        "learning_rate": args.learning_rate,
        "behaviour_cloning": bc,
        "initialised_from": args.init_from,
        "initialised_from_eval": init_eval,
        "steady": steady,
        "random_policy_mean_reward": random_r,
        "designed_gait": gait,
        "best_eval_mean_reward": float(evaluation.best) if evaluation.history else None,
        "eval_history": {k: [h[k] for h in evaluation.history] for k in
                         ("timesteps", "mean_reward", "mean_speed", "unphysical_steps",
                          "wall_seconds")},
        "train_seconds": train_seconds,
        "steps_per_second": model.num_timesteps / max(train_seconds, 1e-9),
        "model": model_path,
        "vecnormalize": norm_path,
        "checkpoints": sorted(os.listdir(ckpt_dir)) if os.path.isdir(ckpt_dir) else [],
    }

    if not args.no_video:
        from origami_mj.rendering.record import record

        w, h = (int(v) for v in args.video_size.lower().split("x"))
        norm = VecNormalize.load(norm_path, DummyVecEnv([lambda: rescaled(
            gym.make(ENV_ID, **env_kwargs))]))
        env = rescaled(gym.make(ENV_ID, render_mode="rgb_array", width=w, height=h,
                                **env_kwargs))
        def policy(obs):
            return model.predict(norm.normalize_obs(obs), deterministic=True)[0]

        rec = record(env, policy, os.path.join(args.out, f"{name}.mp4"), seed=args.seed)
        env.close()
        norm.close()
        summary["video"] = {k: rec[k] for k in ("path", "frames", "steps", "total_reward")}

    summary["curve"] = plot_curve(summary, os.path.join(args.out, "learning_curve.png"))
    summary["wall_seconds"] = time.perf_counter() - t0
    atomic_write_json(os.path.join(args.out, "summary.json"), summary, indent=2,
                      allow_nan=False)
    if args.json:
        print(json.dumps(summary, indent=2, allow_nan=False))
    else:
        best = summary["best_eval_mean_reward"]
        best_text = "none" if best is None else f"{best:.4g}"
        print(f"PPO on {summary['env']}: {summary['total_timesteps']} steps in "
              f"{train_seconds:.1f} s ({summary['steps_per_second']:.0f} steps/s, "
              f"{args.n_envs} envs)")
        print(f"final eval return {mean_r:.4g} +- {std_r:.2g} over {args.eval_episodes} "
              f"episodes (random policy: {random_r:.4g}; "
              f"best eval {best_text}"
              + (f"; designed gait {gait['return']:.4g}" if gait else "") + ")")
        print(f"wrote {args.out}/ (model, vecnormalize.pkl, checkpoints/, evaluations.jsonl"
              f"{f', {name}.mp4' if not args.no_video else ''}, learning_curve.png, "
              "summary.json)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
