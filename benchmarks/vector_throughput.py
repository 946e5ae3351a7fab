"""Throughput of the native vector envs (issue 15, item 3), ratios measured in one run.

For each env, with N worlds:

* ``thread_speedup``: env steps per second of the vector env on ``--threads`` threads
  over the same on one thread (the target: >= 1.8x on 2 cores);
* ``python_overhead``: wall time of vector env steps over the wall time spent inside
  their ``mujoco.rollout`` calls (the raw stepping of the same worlds, states, controls
  and threads; the target: <= 1.2x at N = 64);
* ``amdahl_speedup_bound``: the speedup ``--threads`` idle cores would give, from the
  one-thread run's Python share (serial) and rollout share (parallel): what
  ``thread_speedup`` measures when the machine is not shared;
* ``per_world_vs_single``: env steps per second per world of the vector env on
  ``--threads`` threads over a single env's (this branch's single env steps one world
  through the same code on the calling thread); ``per_world_cpu_vs_single``: the same
  from process CPU time, single env over the one-thread vector env (> 1: a world costs
  less in the vector env).

Each setting is timed in interleaved rounds and the best round counts (the machine is
shared).

    .venv/bin/python benchmarks/vector_throughput.py --num-envs 64 --threads 2 --json out.json
"""

from __future__ import annotations

import argparse
import json
import os
import time

import gymnasium as gym
import numpy as np

import origami_mj.envs  # noqa: F401

IDS = ["KreslingCrawler-v0", "CompliantCrawler-v0", "MiuraReservoir-v0", "MiuraCrawler-v0",
       "OrigamiManipulator-v0", "OrigamiQuadruped-v0"]


def _best_time(step, n_steps):
    """(wall, process CPU) seconds per step; CPU counts every thread of the process and
    not the time the process waits for a core."""
    t, c = time.perf_counter(), time.process_time()
    for _ in range(n_steps):
        step()
    return (time.perf_counter() - t) / n_steps, (time.process_time() - c) / n_steps


def measure(env_id, num_envs, threads, n_steps, rounds, kwargs):
    """Each setting is timed for ``n_steps`` steps in each of ``rounds`` interleaved
    rounds; the best round counts (the machine is shared: the best is the least
    disturbed)."""
    full = f"origami_mj/{env_id}"
    rng = np.random.default_rng(0)
    single = gym.make(full, **kwargs).unwrapped
    single.reset(seed=0)
    a1 = rng.uniform(single.action_space.low, single.action_space.high,
                     single.action_space.shape)
    # one vector env, stepped on a 1-thread and a ``threads``-thread pool in turn (the
    # same worlds: building N worlds twice took minutes for the reservoir's settled sheet)
    from origami_mj.envs._native import WorldStepper

    v = gym.make_vec(full, num_envs=num_envs, vectorization_mode="vector_entry_point",
                     nthread=threads, **kwargs)
    v.reset(seed=0)
    acts = rng.uniform(v.single_action_space.low, v.single_action_space.high,
                       (num_envs, *v.single_action_space.shape))
    steppers = {threads: v._stepper, 1: WorldStepper(v.envs[0]._world()[0], nthread=1)}

    def vec_step(nt):
        v._stepper = steppers[nt]
        v.step(acts)

    settings = {"single": (lambda: single.step(a1), 4 * n_steps),
                "vector_1": (lambda: vec_step(1), n_steps),
                "vector_n": (lambda: vec_step(threads), n_steps)}
    best = {k: np.inf for k in settings}
    cpu = {k: np.inf for k in settings}
    overhead = overhead_1 = np.inf
    stepper, stepper_1 = steppers[threads], steppers[1]
    for _ in range(rounds):
        for k, (f, n) in settings.items():
            f()  # warm
            phys0, phys1 = stepper.physics_seconds, stepper_1.physics_seconds
            t, c = _best_time(f, n)
            cpu[k] = min(cpu[k], c)
            if k == "vector_n":
                # the same steps' wall time over the time spent inside mujoco.rollout
                overhead = min(overhead, t * n / (stepper.physics_seconds - phys0))
            if k == "vector_1":
                overhead_1 = min(overhead_1, t * n / (stepper_1.physics_seconds - phys1))
            best[k] = min(best[k], t)
    steppers[1].close()
    v.close()
    single.close()
    return {"env": env_id, "num_envs": num_envs, "threads": threads,
            "loadavg_1min": os.getloadavg()[0],
            "single_steps_per_s": 1 / best["single"],
            "vector_steps_per_s_1thread": 1 / best["vector_1"],
            "vector_steps_per_s": 1 / best["vector_n"],
            "thread_speedup": best["vector_1"] / best["vector_n"],
            "python_overhead": overhead,
            "python_overhead_1thread": overhead_1,
            # Amdahl: the Python share runs on one core, the rollout share on `threads`
            "amdahl_speedup_bound": 1.0 / (1 - 1 / overhead_1 + 1 / (overhead_1 * threads)),
            "per_world_vs_single": best["single"] * num_envs / best["vector_n"],
            # CPU per world-step, single env over the one-thread vector env's: the
            # per-world cost without the machine's load in it
            "per_world_cpu_vs_single": cpu["single"] * num_envs / cpu["vector_1"]}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--envs", nargs="+", default=IDS)
    ap.add_argument("--num-envs", type=int, default=64)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--steps", type=int, default=2, help="vector steps per setting and round")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--json")
    args = ap.parse_args(argv)
    out = []
    for env_id in args.envs:
        r = measure(env_id, args.num_envs, args.threads, args.steps, args.rounds,
                    {"episode_seconds": 60.0})  # long enough: no truncation while timed
        print(f"{env_id} N={r['num_envs']}: single {r['single_steps_per_s']:.0f} steps/s; "
              f"vector {r['vector_steps_per_s']:.0f} vector-steps/s on {args.threads} threads "
              f"= {r['vector_steps_per_s'] * r['num_envs']:.0f} env steps/s; "
              f"thread speedup {r['thread_speedup']:.2f}x, python overhead "
              f"{r['python_overhead']:.2f}x (1 thread {r['python_overhead_1thread']:.2f}x: "
              f"Amdahl bound on {args.threads} idle cores {r['amdahl_speedup_bound']:.2f}x), "
              f"per world vs single {r['per_world_vs_single']:.2f}x (CPU per world-step: "
              f"single / vector {r['per_world_cpu_vs_single']:.2f}x) "
              f"(load average {r['loadavg_1min']:.1f} on {os.cpu_count()} cores)",
              flush=True)
        out.append(r)
    if args.json:
        tmp = args.json + ".tmp"
        with open(tmp, "w") as f:
            json.dump({"cpu_count": os.cpu_count(), "loadavg": os.getloadavg(),
                       "results": out}, f, indent=1)
        os.replace(tmp, args.json)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
