"""What a rollout over N per-world models costs against one shared model (issue 15, item 3).

A vector env's N worlds each have their own ``MjModel`` (each world is its own env), so
every world a ``mujoco.rollout`` thread takes switches that thread's ``MjData`` to another
model. The lattice plugin used to re-parse its whole config (every bar and hinge, from
strings) at each switch; it now re-reads only the node bindings when the config block is
the same. This times one chunk of the env (its physics steps of one env step, or of one
sample period for the ground robots) for N worlds on one thread, best of ``--rounds``:

* ``shared``: ``[m] * N`` (no switch: the plugin's parameters stay bound);
* ``distinct``: N copies of the model (a switch at every world).

    .venv/bin/python benchmarks/rollout_model_switch.py --env MiuraReservoir-v0 --json
"""

from __future__ import annotations

import argparse
import copy
import json
import os
import time

import gymnasium as gym
import mujoco
import numpy as np
from mujoco import rollout

import origami_mj.envs  # noqa: F401
from origami_mj.cli.common import count
from origami_mj.envs._native import STATE


def measure(env_id: str, n: int, rounds: int) -> dict:
    env = gym.make(f"origami_mj/{env_id}").unwrapped
    env.reset(seed=0)
    m, d = env._world()
    env._prepare(np.zeros(env.action_space.shape))
    ctrl = np.ascontiguousarray(np.repeat(env._chunk_control(0)[None], n, axis=0))
    init = np.empty((n, mujoco.mj_stateSize(m, STATE)))
    for row in init:
        mujoco.mj_getState(m, d, row, STATE)
    data = [mujoco.MjData(m)]
    out = {"env": env_id, "num_worlds": n, "nstep": ctrl.shape[1],
           "loadavg": os.getloadavg()}
    cases = {"shared": [m] * n, "distinct": [copy.copy(m) for _ in range(n)]}
    best = {k: np.inf for k in cases}
    for _ in range(rounds):  # interleaved: the machine is shared
        for k, models in cases.items():
            t = time.perf_counter()
            rollout.rollout(models, data, init, ctrl, control_spec=env.control_spec,
                            nstep=ctrl.shape[1], skip_checks=True)
            best[k] = min(best[k], time.perf_counter() - t)
    for k in cases:
        out[f"{k}_ms_per_world_chunk"] = best[k] / n * 1e3
    out["distinct_over_shared"] = best["distinct"] / best["shared"]
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--env", default="MiuraReservoir-v0", help="env id without the namespace")
    ap.add_argument("--num-worlds", type=count(1), default=64)
    ap.add_argument("--rounds", type=count(1), default=5)
    ap.add_argument("--json", action="store_true", help="print the numbers as JSON")
    args = ap.parse_args(argv)
    res = measure(args.env, args.num_worlds, args.rounds)
    if args.json:
        print(json.dumps(res, indent=1))
    else:
        print(f"{args.env}: {res['shared_ms_per_world_chunk']:.3f} ms per world-chunk with one "
              f"model, {res['distinct_ms_per_world_chunk']:.3f} ms with one per world "
              f"({res['distinct_over_shared']:.2f}x; load {res['loadavg'][0]:.1f})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
