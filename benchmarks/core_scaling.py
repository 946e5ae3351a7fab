"""How much a second core adds on this machine: the ceiling for any thread speedup.

Issue 15 asks the vector env for >= 1.8x one thread on 2 cores; it measured 1.48x with
Python at 1 % of the time. This script asks whether the machine itself gives 1.8x, with
no Python, no GIL and no shared state in the way: the same work once in one process,
then in two independent processes at the same time (wall time; the ratio is the
throughput gain). Two workloads:

- ``hash``: SHA-256 over a 1 MB buffer that sits in L2 (pure integer ALU, no memory
  traffic); what the cores give when nothing else is shared;
- ``rollout``: the env's raw ``mujoco.rollout`` on one thread (its physics, its memory
  traffic), and the same rollout on 2 threads in one process (what the vector env uses).

A two-process gain well under 2x on ``hash`` means the two vCPUs share a physical core
(or the host throttles them): no threading can beat it.

    .venv/bin/python benchmarks/core_scaling.py --json      # ~1 min on an idle machine
    .venv/bin/python benchmarks/core_scaling.py --env MiuraReservoir-v0 --num-worlds 32 \
        --nstep 5 --rounds 400 --hash-rounds 10 --distinct-models --json   # a vector env's case
"""

from __future__ import annotations

import argparse
import hashlib
import json
import multiprocessing as mp
import os
import time

import numpy as np

from origami_mj.cli.common import count


def _hash_work(rounds: int) -> None:
    buf = os.urandom(1 << 20)
    for _ in range(rounds):
        hashlib.sha256(buf).digest()


def _rollout_setup(env_id: str, n: int, nstep: int):
    # imported in the worker only: the hash workers stay free of MuJoCo
    from rollout_batch_cost import reset_world  # benchmarks/ is the script's directory

    m, d, x0 = reset_world(env_id)
    return m, np.tile(x0, (n, 1)), np.tile(d.ctrl, (n, nstep, 1))


def _rollout_work(env_id: str, n: int, nstep: int, nthread: int, rounds: int,
                  distinct: bool = False) -> None:
    import copy

    import mujoco
    from mujoco import rollout

    m, init, ctrl = _rollout_setup(env_id, n, nstep)
    data = [mujoco.MjData(m) for _ in range(nthread)]
    # distinct: one model per world, as a vector env has (each world's own env): each
    # world switches the thread's MjData to another model
    models = [copy.copy(m) for _ in range(n)] if distinct else [m] * n
    with rollout.Rollout(nthread=nthread) as r:
        for _ in range(rounds):
            r.rollout(models, data, init, ctrl, nstep=nstep, skip_checks=True)


def _timed(target, args, processes: int) -> float:
    """Wall seconds for ``processes`` copies of target(*args) started together."""
    ctx = mp.get_context("spawn")
    ps = [ctx.Process(target=target, args=args) for _ in range(processes)]
    t = time.perf_counter()
    for p in ps:
        p.start()
    for p in ps:
        p.join()
        if p.exitcode != 0:
            raise RuntimeError(f"worker exited with code {p.exitcode}")
    return time.perf_counter() - t


def measure(env_id: str, hash_rounds: int, n: int, nstep: int, rounds: int,
            distinct: bool = False) -> dict:
    # spawn start-up (imports) is inside each time; it is paid by both variants, so the
    # work is sized to take many seconds
    h1 = _timed(_hash_work, (hash_rounds,), 1)
    h2 = _timed(_hash_work, (hash_rounds,), 2)
    r1 = _timed(_rollout_work, (env_id, n, nstep, 1, rounds, distinct), 1)
    r2 = _timed(_rollout_work, (env_id, n, nstep, 1, rounds, distinct), 2)
    t2 = _timed(_rollout_work, (env_id, 2 * n, nstep, 2, rounds, distinct), 1)
    return {
        "env": env_id, "cpus": os.cpu_count(), "load_average": os.getloadavg(),
        "num_worlds_per_thread": n, "nstep": nstep, "distinct_models": distinct,
        "hash_seconds_1proc": h1, "hash_seconds_2proc": h2,
        "hash_two_process_gain": 2 * h1 / h2,
        "rollout_seconds_1proc": r1, "rollout_seconds_2proc": r2,
        "rollout_two_process_gain": 2 * r1 / r2,
        "rollout_seconds_2threads_2x_work": t2,
        "rollout_two_thread_gain": 2 * r1 / t2,
    }


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--env", default="OrigamiQuadruped-v0", help="env id without the namespace")
    ap.add_argument("--hash-rounds", type=count(1), default=6000, help="1 MB SHA-256 rounds")
    ap.add_argument("--num-worlds", type=count(1), default=8, help="worlds per thread")
    ap.add_argument("--nstep", type=count(1), default=400, help="physics steps per rollout")
    ap.add_argument("--rounds", type=count(1), default=20, help="rollouts per worker")
    ap.add_argument("--distinct-models", action="store_true",
                    help="one model per world (a vector env's case), not one shared")
    ap.add_argument("--json", action="store_true", help="print the numbers as JSON")
    args = ap.parse_args(argv)
    res = measure(args.env, args.hash_rounds, args.num_worlds, args.nstep, args.rounds,
                  args.distinct_models)
    if args.json:
        print(json.dumps(res, indent=1))
    else:
        print(f"load {res['load_average'][0]:.2f}: two processes give "
              f"{res['hash_two_process_gain']:.2f}x (SHA-256), "
              f"{res['rollout_two_process_gain']:.2f}x ({args.env} rollout); "
              f"two rollout threads {res['rollout_two_thread_gain']:.2f}x")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
