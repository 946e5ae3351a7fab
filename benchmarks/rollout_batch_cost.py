"""Raw ``mujoco.rollout`` cost per world-step against the batch size, on one thread.

Does a large batch (and its N x nstep x nstate output buffers) slow the physics? Each
batch size is rolled out ``--rounds`` times from the env's reset state under its reset
control; the best round's process CPU time per world-step counts, beside a plain
``mj_step`` loop over the same steps.

    .venv/bin/python benchmarks/rollout_batch_cost.py --env OrigamiQuadruped-v0 --json
"""

from __future__ import annotations

import argparse
import json
import time

import gymnasium as gym
import mujoco
import numpy as np
from mujoco import rollout

import origami_mj.envs  # noqa: F401  (registers the envs)
from origami_mj.cli.common import count
from origami_mj.simulation.simulator import STATE


def reset_world(env_id: str):
    """The env's model, its data after ``reset(seed=0)`` and that data's full state."""
    env = gym.make(f"origami_mj/{env_id}").unwrapped
    env.reset(seed=0)
    m, d = env._world()
    x0 = np.empty(mujoco.mj_stateSize(m, STATE))
    mujoco.mj_getState(m, d, x0, STATE)
    return m, d, x0


def measure(env_id: str, sizes, nstep: int, rounds: int) -> dict:
    m, d, x0 = reset_world(env_id)
    ns = x0.size
    out = {"env": env_id, "nstate": ns, "nstep": nstep, "timestep": m.opt.timestep,
           "rollout_us_per_world_step": {}}
    data = [mujoco.MjData(m)]
    for n in sizes:
        ctrl = np.tile(d.ctrl, (n, nstep, 1))
        init = np.tile(x0, (n, 1))
        best = float("inf")
        for _ in range(rounds):
            st, sd = np.empty((n, nstep, ns)), np.empty((n, nstep, m.nsensordata))
            t = time.process_time()
            rollout.rollout([m] * n, data, init, ctrl, nstep=nstep, skip_checks=True,
                            state=st, sensordata=sd)
            best = min(best, (time.process_time() - t) / (n * nstep))
        out["rollout_us_per_world_step"][n] = 1e6 * best
    best = float("inf")
    for _ in range(rounds):
        dd = mujoco.MjData(m)
        mujoco.mj_setState(m, dd, x0, STATE)
        dd.ctrl[:] = d.ctrl
        t = time.process_time()
        for _ in range(nstep):
            mujoco.mj_step(m, dd)
        best = min(best, (time.process_time() - t) / nstep)
    out["mj_step_us_per_step"] = 1e6 * best
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--env", default="OrigamiQuadruped-v0", help="env id without the namespace")
    ap.add_argument("--sizes", type=count(1), nargs="+", default=[1, 16, 64], help="batch sizes")
    ap.add_argument("--nstep", type=count(1), default=80, help="physics steps per rollout")
    ap.add_argument("--rounds", type=count(1), default=3, help="rounds per size (best counts)")
    ap.add_argument("--json", action="store_true", help="print the numbers as JSON")
    args = ap.parse_args(argv)
    res = measure(args.env, args.sizes, args.nstep, args.rounds)
    if args.json:
        print(json.dumps(res, indent=1))
    else:
        per = ", ".join(f"N={n}: {v:.0f} us" for n, v in res["rollout_us_per_world_step"].items())
        print(f"{res['env']}: rollout per world-step {per}; mj_step loop "
              f"{res['mj_step_us_per_step']:.0f} us (nstate {res['nstate']})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
