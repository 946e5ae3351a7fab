"""The vector envs' Python per step, fixed and per world (issue 15, item 3).

Each env's vector env steps on the calling thread (``nthread=0``); the calling thread's
CPU time per step is split into the part inside the C stepping (the physics) and the
rest (the Python: hooks, state copies, infos), for several N. What does not grow with N
is the fixed cost of the numpy calls; the slope is the cost per world. CPU time of one
thread is less disturbed by the machine's other tenants than wall time, but the numbers
still move by +-30 % between runs here: compare within one run.

    .venv/bin/python benchmarks/vector_python_cost.py --envs MiuraReservoir-v0 OrigamiManipulator-v0 --num-envs 8 64 --json
"""

from __future__ import annotations

import argparse
import json
import time

import gymnasium as gym
import numpy as np

import origami_mj.envs  # noqa: F401
import origami_mj.envs._native as native


class _TimedStep:
    """The C stepping (``world_states.step_worlds``) with the calling thread's CPU time
    inside it counted."""

    def __init__(self, f):
        self._f, self.seconds = f, 0.0

    def __call__(self, *args, **kwargs):
        c = time.thread_time()
        try:
            return self._f(*args, **kwargs)
        finally:
            self.seconds += time.thread_time() - c


def measure(env_id: str, num_envs: int, rounds: int = 7) -> dict:
    timed = _TimedStep(native.step_worlds)
    native.step_worlds, real = timed, native.step_worlds
    try:
        v = gym.make_vec(f"origami_mj/{env_id}", num_envs=num_envs, nthread=0,
                         vectorization_mode="vector_entry_point",
                         max_episode_steps=None)  # no truncation while timed
        v.reset(seed=0)
        sp = v.single_action_space
        acts = np.random.default_rng(0).uniform(sp.low, sp.high, (num_envs, *sp.shape))
        for _ in range(3):
            v.step(acts)
        steps = max(2, 320 // num_envs)
        python, physics = [], []
        for _ in range(rounds):
            p0, c0 = timed.seconds, time.thread_time()
            for _ in range(steps):
                v.step(acts)
            cpu, ph = (time.thread_time() - c0) / steps, (timed.seconds - p0) / steps
            python.append(cpu - ph)
            physics.append(ph)
        v.close()
    finally:
        native.step_worlds = real
    py, ph = float(np.median(python)), float(np.median(physics))
    return {"env": env_id, "num_envs": num_envs, "python_ms_per_step": 1e3 * py,
            "python_us_per_world": 1e6 * py / num_envs, "physics_ms_per_step": 1e3 * ph,
            "overhead_1thread": 1 + py / ph if ph > 0 else None}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--envs", nargs="+", default=["MiuraReservoir-v0", "OrigamiManipulator-v0"])
    ap.add_argument("--num-envs", nargs="+", type=int, default=[8, 64])
    ap.add_argument("--json", action="store_true", help="print the results as JSON")
    args = ap.parse_args(argv)
    out = []
    for env_id in args.envs:
        for n in args.num_envs:
            r = measure(env_id, n)
            out.append(r)
            if not args.json:
                print(f"{env_id} N={n}: Python {r['python_ms_per_step']:.2f} ms per step "
                      f"({r['python_us_per_world']:.1f} us per world), physics "
                      f"{r['physics_ms_per_step']:.2f} ms, one-thread overhead "
                      f"{r['overhead_1thread']:.3f}x", flush=True)
    if args.json:
        print(json.dumps(out, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
