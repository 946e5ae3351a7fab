"""Single-env steps per second of every env under random actions, to compare checkouts.

Run it alternately in two checkouts (each with its own ``.venv``), several times, and
compare the medians: a change of the stepping code must not make any env slower per
world (issue 15, item 3). Prints one JSON object, env id -> steps/s.

    .venv/bin/python benchmarks/single_env_steps.py
"""

from __future__ import annotations

import json
import time

import gymnasium as gym
import numpy as np

import origami_mj.envs  # noqa: F401

IDS = ["KreslingCrawler-v0", "CompliantCrawler-v0", "MiuraReservoir-v0", "MiuraCrawler-v0",
       "OrigamiManipulator-v0", "OrigamiQuadruped-v0"]


def steps_per_second(env_id: str, n: int) -> float:
    e = gym.make(f"origami_mj/{env_id}").unwrapped
    e.reset(seed=0)
    rng = np.random.default_rng(0)
    acts = rng.uniform(e.action_space.low, e.action_space.high, (n + 5, *e.action_space.shape))
    for a in acts[:5]:  # warm: caches, the stepper
        e.step(a)
    t = time.perf_counter()
    for a in acts[5:]:
        e.step(a)
    rate = n / (time.perf_counter() - t)
    e.close()
    return rate


def main() -> int:
    print(json.dumps({k: steps_per_second(k, 40 if "Quadruped" in k else 200) for k in IDS}))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
