"""What OrigamiQuadruped-v0's episode return is made of, for random, zero and teacher
actions (issue 15, item 4: random actions scored -971 per 8 s episode).

Per policy and episode: the sums of ``info["reward_forward"]`` (1000 s/m x the centre of
mass's speed along +x: mm/s per step) and ``info["reward_ctrl"]``, the steps, how the
episode ended, and the mean |reward_forward| per step (how fast the body moves along x
either way). Random actions are uniform in the box, one generator per episode seed. Run
for the default env and for the training configuration of ``learning_curves.py``
(``fall_tilt=0.5``, gait clock).

    .venv/bin/python benchmarks/quadruped_reward_terms.py --json    # ~3 min on one core
"""

from __future__ import annotations

import argparse
import json

import gymnasium as gym
import numpy as np

import origami_mj.envs  # noqa: F401
from origami_mj.cli.common import count

CONFIGS = {"default": {}, "training": {"fall_tilt": 0.5, "phase_observation": True}}


def episode(env, policy: str, seed: int) -> dict:
    u = env.unwrapped
    rng = np.random.default_rng(seed)
    env.reset(seed=seed)
    fwd, ctrl, info, done = [], 0.0, {}, False
    while not done:
        if policy == "random":
            a = rng.uniform(u.action_space.low, u.action_space.high)
        elif policy == "zero":
            a = np.zeros(u.action_space.shape)
        else:
            a = u.teacher_action()
        _, _, term, trunc, info = env.step(a)
        fwd.append(info["reward_forward"])
        ctrl += info["reward_ctrl"]
        done = term or trunc
    return {"policy": policy, "seed": seed, "steps": len(fwd),
            "return_forward": float(np.sum(fwd)), "return_ctrl": float(ctrl),
            "mean_abs_forward_per_step": float(np.mean(np.abs(fwd))),
            "ended": info.get("terminated_by", "truncated")}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seconds", type=float, default=8.0, help="episode length (s)")
    ap.add_argument("--random-episodes", type=count(1), default=5)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)
    out = {}
    for name, kw in CONFIGS.items():
        env = gym.make("origami_mj/OrigamiQuadruped-v0",
                       max_episode_steps=max(1, int(round(args.seconds / 0.05))),  # 50 ms steps
                       **kw)
        rows = [episode(env, "random", s) for s in range(args.random_episodes)]
        rows += [episode(env, "zero", 0), episode(env, "teacher", 0)]
        env.close()
        out[name] = {"env_kwargs": kw, "episodes": rows}
    if args.json:
        print(json.dumps(out, indent=1))
    else:
        for name, r in out.items():
            for e in r["episodes"]:
                print(f"{name:8s} {e['policy']:7s} seed {e['seed']}: {e['steps']:3d} steps, "
                      f"forward {e['return_forward']:+8.1f}, ctrl {e['return_ctrl']:+6.1f}, "
                      f"|forward| {e['mean_abs_forward_per_step']:5.1f} per step, "
                      f"{e['ended']}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
