"""Environment step throughput and its overhead over the bare simulation.

    .venv/bin/python benchmarks/env_throughput.py [--json]

For each env: env steps per second with a fixed action (one process), and the same
simulated time stepped with plain ``mujoco.mj_step`` on the env's model, so the ratio is
the Python/Gymnasium overhead; then the summed rate of two ``SubprocVecEnv`` workers
(Stable-Baselines3, forkserver) on the machine's two cores (``--no-vec`` skips it). Writes benchmarks/results/env_throughput.json.
"""

from __future__ import annotations

import argparse
import json
import os
import time

import gymnasium as gym
import mujoco
import numpy as np

from origami_mj.atomic import atomic_write_json
import origami_mj  # noqa: F401

HERE = os.path.dirname(os.path.abspath(__file__))
ENVS = {
    "origami_mj/KreslingCrawler-v0": {},
    "origami_mj/CompliantCrawler-v0": {},
    "origami_mj/MiuraReservoir-v0": {},
    "origami_mj/MiuraCrawler-v0": {},
    "origami_mj/OrigamiQuadruped-v0": {},
}


def measure(env_id, kwargs, steps=200):
    env = gym.make("origami_mj.envs:" + env_id, **kwargs)
    u = env.unwrapped
    env.reset(seed=0)
    a = 0.5 * (env.action_space.low + env.action_space.high)
    if not np.all(np.isfinite(a)):
        a = np.zeros(env.action_space.shape)
    t0 = time.perf_counter()
    for _ in range(steps):
        env.step(a)
    wall_env = time.perf_counter() - t0
    if hasattr(u, "robot"):  # the ground robots: their ReservoirRobot's model
        model = u.robot.model
    else:
        model = u.model if hasattr(u, "model") else u.sim.model
    data = mujoco.MjData(model)
    substeps = getattr(u, "frame_skip", None)
    dt_env = u.dt if hasattr(u, "dt") else u.sample_period
    n = int(round(steps * dt_env / model.opt.timestep))
    t0 = time.perf_counter()
    mujoco.mj_step(model, data, n)
    wall_sim = time.perf_counter() - t0
    env.close()
    return {"env_steps_per_s": steps / wall_env, "simulated_s_per_env_step": dt_env,
            "real_time_factor": steps * dt_env / wall_env,
            "overhead_vs_mj_step": wall_env / wall_sim, "substeps": substeps or n // steps}


def measure_vec(env_id, kwargs, n_envs=2, steps=200):
    """Env steps per second summed over ``n_envs`` SubprocVecEnv workers (SB3)."""
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import SubprocVecEnv

    venv = make_vec_env("origami_mj.envs:" + env_id, n_envs=n_envs, seed=0,
                        vec_env_cls=SubprocVecEnv, env_kwargs=kwargs,
                        vec_env_kwargs={"start_method": "forkserver"})
    venv.reset()
    a = np.zeros((n_envs,) + venv.action_space.shape)
    lo, hi = venv.action_space.low, venv.action_space.high
    if np.all(np.isfinite(lo)) and np.all(np.isfinite(hi)):
        a[:] = 0.5 * (lo + hi)
    venv.step(a)  # warm the workers up
    t0 = time.perf_counter()
    for _ in range(steps):
        venv.step(a)
    wall = time.perf_counter() - t0
    venv.close()
    return n_envs * steps / wall


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--no-vec", action="store_true", help="skip the SubprocVecEnv runs")
    args = ap.parse_args()
    res = {k: measure(k, v) for k, v in ENVS.items()}
    if not args.no_vec:
        for k, v in ENVS.items():
            res[k]["subproc2_env_steps_per_s"] = measure_vec(k, v)
            res[k]["subproc2_speedup"] = res[k]["subproc2_env_steps_per_s"] / res[k]["env_steps_per_s"]
    os.makedirs(os.path.join(HERE, "results"), exist_ok=True)
    atomic_write_json(os.path.join(HERE, "results", "env_throughput.json"), res, indent=2)
    if args.json:
        print(json.dumps(res, indent=2))
    else:
        for k, r in res.items():
            vec = (f"  SubprocVecEnv(2): {r['subproc2_env_steps_per_s']:7.1f} steps/s "
                   f"(x{r['subproc2_speedup']:.2f})" if "subproc2_speedup" in r else "")
            print(f"{k:34s} {r['env_steps_per_s']:8.1f} steps/s  {r['real_time_factor']:6.1f}x real time  "
                  f"overhead x{r['overhead_vs_mj_step']:.2f} over mj_step{vec}")


if __name__ == "__main__":
    main()
