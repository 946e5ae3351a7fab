"""What the vector envs' C stepping and its health check cost (issue 15, item 3), in one run.

For the 9 x 9 reservoir's 64 worlds (``MiuraReservoir-v0``'s vector env), per world and
chunk, on the calling thread:

* ``check_us_per_world``: :func:`~origami_mj.simulation.world_states.step_worlds` of a chunk of
  0 steps: the call and the health check alone (every number of the world's time, qpos,
  qvel, act, plugin state and sensors tested for finiteness, its warning counters and
  clock compared);
* ``chunk_us_per_world``: a chunk of the env's 5 steps, stepped in place;
* ``rollout_chunk_us_per_world``: the same chunk through ``mujoco.rollout`` (states
  copied in and every step's state and sensors out, as the envs stepped before), without
  the write-back it needed;
* ``build_vector_env_s``: how long building the 64-world vector env takes (``settle``
  remembers the sheet: one Newton solve).

    .venv/bin/python benchmarks/step_worlds_cost.py --json
"""

from __future__ import annotations

import argparse
import json
import time

import gymnasium as gym
import mujoco
import numpy as np
from mujoco import rollout

import origami_mj.envs  # noqa: F401
from origami_mj.simulation.world_states import addresses, get_states, step_worlds

STATE = mujoco.mjtState.mjSTATE_FULLPHYSICS
CTRL = int(mujoco.mjtState.mjSTATE_CTRL)


def _per_call(f, n, prepare=None):
    """Median seconds of one call of f over n calls (``prepare`` before each, untimed)."""
    out = []
    for _ in range(n):
        if prepare is not None:
            prepare()
        t = time.perf_counter()
        f()
        out.append(time.perf_counter() - t)
    return float(np.median(out))


def measure(num_envs: int = 64, repeats: int = 400) -> dict:
    t = time.perf_counter()
    v = gym.make_vec("origami_mj/MiuraReservoir-v0", num_envs=num_envs,
                     vectorization_mode="vector_entry_point").unwrapped
    build = time.perf_counter() - t
    v.reset(seed=0)
    ms, ds = [e.sim.model for e in v.envs], [e.sim.data for e in v.envs]
    ns, nsens = mujoco.mj_stateSize(ms[0], STATE), ms[0].nsensordata
    ma, da = addresses(ms), addresses(ds)
    nstep = v.envs[0].frame_skip
    init = np.empty((num_envs, ns))
    get_states(ma, da, init, STATE)

    def restore():  # every timed chunk starts from the same states
        for m, d, x in zip(ms, ds, init):
            mujoco.mj_setState(m, d, x, STATE)

    zero = np.zeros((num_envs, 0, ms[0].nu))
    ctrl = np.zeros((num_envs, nstep, ms[0].nu))
    data1 = [mujoco.MjData(ms[0])]
    bufs = dict(initial_warmstart=np.zeros((num_envs, ms[0].nv)), skip_checks=True,
                state=np.empty((num_envs, nstep, ns)),
                sensordata=np.empty((num_envs, nstep, nsens)))
    per_world = 1e6 / num_envs
    out = {"num_envs": num_envs, "nstate": ns, "nsensordata": nsens, "nstep": nstep,
           "build_vector_env_s": build,
           "check_us_per_world": _per_call(
               lambda: step_worlds(None, ma, da, zero, CTRL), repeats) * per_world,
           "chunk_us_per_world": _per_call(
               lambda: step_worlds(None, ma, da, ctrl, CTRL), repeats // 8, restore)
           * per_world,
           "rollout_chunk_us_per_world": _per_call(
               lambda: rollout.rollout(ms, data1, init, ctrl, nstep=nstep, **bufs),
               repeats // 8) * per_world}
    v.close()
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--num-envs", type=int, default=64)
    ap.add_argument("--json", action="store_true", help="print the numbers as JSON")
    args = ap.parse_args(argv)
    r = measure(args.num_envs)
    if args.json:
        print(json.dumps(r, indent=1))
    else:
        print(f"{args.num_envs} reservoir worlds: vector env built in "
              f"{r['build_vector_env_s']:.1f} s; per world and chunk of {r['nstep']} steps: "
              f"the call with the health check {r['check_us_per_world']:.2f} us, the chunk "
              f"in place {r['chunk_us_per_world']:.0f} us, through mujoco.rollout "
              f"{r['rollout_chunk_us_per_world']:.0f} us")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
