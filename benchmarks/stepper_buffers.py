"""Where the vector env's thread speedup goes: fresh rollout output buffers per chunk
against buffers kept between chunks (issue 15, item 3), ratios measured in one run.

``envs/_native.py:WorldStepper`` hands ``mujoco.rollout`` the N x nstep x nstate state and
N x nstep x nsensor sensor arrays it must fill (93 MB + 10 MB for 64 quadruped worlds x 80
steps; only the last step is read). Before this change it made them with ``np.empty`` at
every chunk: each call mapped fresh pages, which the rollout threads fault in and the
kernel zeroes while they step, and unmapped them after. Now they are kept per chunk length.
This script times, interleaved in rounds (best round counts, the machine is shared):

* ``rollout``: one chunk of the env's own rollout call (its model, state, controls, a zero
  warm start) on 1 and on ``--threads`` threads, with fresh output arrays per call
  (before) and with the same arrays every call (after);
* ``vector env``: ``--steps`` steps of ``OrigamiQuadruped-v0``'s native vector env with
  N worlds on 1 and ``--threads`` threads, its stepper made to forget its buffers before
  every chunk (the old behaviour) and as it is.

    .venv/bin/python benchmarks/stepper_buffers.py --json    # ~1-2 min on an idle machine
"""

from __future__ import annotations

import argparse
import json
import os
import time

import gymnasium as gym
import mujoco
import numpy as np
from mujoco import rollout

import origami_mj.envs  # noqa: F401
from origami_mj.envs._native import STATE, WorldStepper
from origami_mj.cli.common import count


class _FreshBuffers(WorldStepper):
    """The stepper as it was: new output arrays at every chunk."""

    def step(self, *args, **kwargs):
        self._buffers.clear()
        return super().step(*args, **kwargs)


def _wall(fn) -> float:
    t = time.perf_counter()
    fn()
    return time.perf_counter() - t


def measure(n: int, threads: int, rounds: int, steps: int, env_id: str) -> dict:
    env = gym.make(f"origami_mj/{env_id}").unwrapped
    env.reset(seed=0)
    m, d = env._world()
    nstep = env.robot.steps_per_sample
    ns = mujoco.mj_stateSize(m, STATE)
    x0 = np.empty(ns)
    mujoco.mj_getState(m, d, x0, STATE)
    init = np.tile(x0, (n, 1))
    env._prepare(np.zeros(env.action_space.shape))  # the first chunk of a zero action
    row = env._chunk_control(0)
    ctrl = np.ascontiguousarray(np.tile(row, (n, 1, 1)))
    warm = np.zeros((n, m.nv))
    kw = dict(control_spec=env.control_spec, nstep=nstep, initial_warmstart=warm,
              skip_checks=True)
    kept = {"state": np.empty((n, nstep, ns)), "sensordata": np.empty((n, nstep, m.nsensordata))}
    pools = {t: rollout.Rollout(nthread=t) for t in (1, threads)}
    datas = {t: [mujoco.MjData(m) for _ in range(t)] for t in (1, threads)}

    def chunk(t, fresh):
        out = ({"state": np.empty((n, nstep, ns)),
                "sensordata": np.empty((n, nstep, m.nsensordata))} if fresh else kept)
        pools[t].rollout([m] * n, datas[t], init, ctrl, **kw, **out)

    vecs = {}
    for t in (1, threads):
        for fresh in (True, False):
            v = gym.make_vec(f"origami_mj/{env_id}", num_envs=n,
                             vectorization_mode="vector_entry_point", nthread=t)
            u = v.unwrapped if hasattr(v, "unwrapped") else v
            if fresh:
                u._stepper.close()
                u._stepper = _FreshBuffers(u.envs[0]._world()[0], nthread=t)
            v.reset(seed=0)
            vecs[(t, fresh)] = v
    rng = np.random.default_rng(0)
    actions = rng.uniform(-1.0, 1.0, (steps, n, *env.action_space.shape))

    def vec_steps(t, fresh):
        v = vecs[(t, fresh)]
        for k in range(steps):
            v.step(actions[k])

    best = {}
    for _ in range(rounds):
        for t in (1, threads):
            for fresh in (True, False):
                for kind, fn in (("rollout", chunk), ("vector", vec_steps)):
                    w = _wall(lambda: fn(t, fresh))
                    key = (kind, t, fresh)
                    best[key] = min(best.get(key, np.inf), w)
    for p in pools.values():
        p.close()
    for v in vecs.values():
        v.close()
    env.close()
    out = {"env": env_id, "num_envs": n, "threads": threads, "nstep": nstep,
           "rounds": rounds, "vector_steps": steps, "load_average": os.getloadavg(),
           "output_megabytes": (kept["state"].nbytes + kept["sensordata"].nbytes) / 1e6,
           "best_seconds": {f"{k}_{t}thread_{'fresh' if f else 'kept'}": s
                            for (k, t, f), s in best.items()}}
    for kind in ("rollout", "vector"):
        for label, fresh in (("fresh", True), ("kept", False)):
            out[f"{kind}_thread_speedup_{label}"] = (best[(kind, 1, fresh)]
                                                     / best[(kind, threads, fresh)])
        out[f"{kind}_kept_over_fresh_{threads}threads"] = (best[(kind, threads, True)]
                                                           / best[(kind, threads, False)])
        out[f"{kind}_kept_over_fresh_1thread"] = (best[(kind, 1, True)]
                                                  / best[(kind, 1, False)])
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--env", default="OrigamiQuadruped-v0")
    ap.add_argument("--num-envs", type=count(1), default=64)
    ap.add_argument("--threads", type=count(2), default=2)
    ap.add_argument("--rounds", type=count(1), default=3)
    ap.add_argument("--steps", type=count(1), default=1, help="vector env steps per round")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)
    res = measure(args.num_envs, args.threads, args.rounds, args.steps, args.env)
    if args.json:
        print(json.dumps(res, indent=1))
    else:
        t = args.threads
        print(f"load {res['load_average'][0]:.2f}, N = {args.num_envs}: {t}-thread speedup "
              f"rollout {res['rollout_thread_speedup_fresh']:.2f}x fresh / "
              f"{res['rollout_thread_speedup_kept']:.2f}x kept buffers, vector env "
              f"{res['vector_thread_speedup_fresh']:.2f}x / "
              f"{res['vector_thread_speedup_kept']:.2f}x; kept over fresh at {t} threads: "
              f"rollout {res[f'rollout_kept_over_fresh_{t}threads']:.2f}x, vector env "
              f"{res[f'vector_kept_over_fresh_{t}threads']:.2f}x")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
