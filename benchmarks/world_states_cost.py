"""What the vector envs' per-world state copies cost (issue 15, item 3), in one run.

For the 9 x 9 reservoir's 64 worlds (``MiuraReservoir-v0``'s vector env): the C calls of
:mod:`origami_mj.mjcf.world_states` (``get_states``; ``end_chunk``, the health check of
every number of every world's final state and sensors plus the write-back) against the
per-world Python loops they replaced (``mj_getState``; ``np.isfinite`` + ``mj_setState`` +
the sensor copy), and one chunk's physics (5 steps, one thread) for scale; and how long
building the 64-world vector env takes (``settle`` remembers the sheet: one Newton solve).

    .venv/bin/python benchmarks/world_states_cost.py --json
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
from origami_mj.mjcf.world_states import addresses, end_chunk, get_states

STATE = mujoco.mjtState.mjSTATE_FULLPHYSICS


def _per_call(f, n):
    f()
    t = time.perf_counter()
    for _ in range(n):
        f()
    return (time.perf_counter() - t) / n


def measure(num_envs: int = 64, repeats: int = 2000) -> dict:
    t = time.perf_counter()
    v = gym.make_vec("origami_mj/MiuraReservoir-v0", num_envs=num_envs,
                     vectorization_mode="vector_entry_point").unwrapped
    build = time.perf_counter() - t
    v.reset(seed=0)
    ms, ds = [e.sim.model for e in v.envs], [e.sim.data for e in v.envs]
    ns, nsens = mujoco.mj_stateSize(ms[0], STATE), ms[0].nsensordata
    ma, da = addresses(ms), addresses(ds)
    init = np.empty((num_envs, ns))
    get_states(ma, da, init, STATE)
    sens = np.stack([d.sensordata for d in ds])

    def py_get():
        for m, d, row in zip(ms, ds, init):
            mujoco.mj_getState(m, d, row, STATE)

    def py_end():
        ok = np.all(np.isfinite(init), axis=1) & np.all(np.isfinite(sens), axis=1)
        for i in np.flatnonzero(ok).tolist():
            mujoco.mj_setState(ms[i], ds[i], init[i], STATE)
            np.copyto(ds[i].sensordata, sens[i])

    data1 = [mujoco.MjData(ms[0])]
    ctrl = np.zeros((num_envs, 5, ms[0].nu))
    bufs = dict(initial_warmstart=np.zeros((num_envs, ms[0].nv)), skip_checks=True,
                state=np.empty((num_envs, 5, ns)), sensordata=np.empty((num_envs, 5, nsens)))
    per_world = 1e6 / num_envs
    out = {"num_envs": num_envs, "nstate": ns, "nsensordata": nsens,
           "build_vector_env_s": build,
           "get_states_us_per_world": _per_call(lambda: get_states(ma, da, init, STATE),
                                                repeats) * per_world,
           "end_chunk_us_per_world": _per_call(
               lambda: end_chunk(ma, da, init[:, 0] - 0.01, 0.01, 1e-6, init, STATE, sens),
               repeats) * per_world,
           "python_get_loop_us_per_world": _per_call(py_get, repeats // 4) * per_world,
           "python_end_loop_us_per_world": _per_call(py_end, repeats // 4) * per_world,
           "physics_us_per_world_chunk": _per_call(
               lambda: rollout.rollout(ms, data1, init, ctrl, nstep=5, **bufs), 20) * per_world}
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
              f"{r['build_vector_env_s']:.1f} s; per world and chunk: get_states "
              f"{r['get_states_us_per_world']:.2f} us (Python loop "
              f"{r['python_get_loop_us_per_world']:.2f}), end_chunk with the health check "
              f"{r['end_chunk_us_per_world']:.2f} us (Python "
              f"{r['python_end_loop_us_per_world']:.2f}); the chunk's physics "
              f"{r['physics_us_per_world_chunk']:.0f} us")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
