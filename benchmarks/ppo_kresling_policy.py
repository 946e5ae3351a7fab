"""What a trained KreslingCrawler-v0 PPO policy does: its length command and its speed.

For each run folder of ``benchmarks/learning_curves.py`` (``ppo_crawler.zip`` and
``vecnormalize.pkl``), and for the designed 4 s triangle gait, one ``--seconds`` episode
from rest (seed 0): the head's mean speed before and after ``--skip`` s (the start-up
transient: the first extension moves the head once, whatever the policy), the servo
setpoint's range after ``--skip`` and the share of steps with ``info["unphysical_speed"]``.

    .venv/bin/python benchmarks/ppo_kresling_policy.py out/learning_curves/kresling/seed0 --json
"""

from __future__ import annotations

import argparse
import json
import os
import sys

import gymnasium as gym
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                                "examples"))

ENV_ID = "origami_mj.envs:origami_mj/KreslingCrawler-v0"


def episode(make_act, seconds: float, skip: float) -> dict:
    """Run ``make_act(env)(k, obs)`` (length command, m) for ``seconds``; speeds in m/s."""
    env = gym.make(ENV_ID, max_episode_steps=-1)
    u = env.unwrapped
    act = make_act(u)
    obs, info = env.reset(seed=0)
    x, sp, flags = [info["head_x"]], [], 0
    for k in range(max(1, int(round(seconds / u.dt)))):
        obs, _, term, trunc, info = env.step(act(k, obs))
        x.append(info["head_x"])
        sp.append(info["setpoint_length"])
        flags += int(info["unphysical_speed"])
        if term or trunc:
            break
    env.close()
    m = int(round(skip / u.dt))
    sp = np.asarray(sp[m:])
    return {"speed_before_skip": (x[m] - x[0]) / skip,
            "speed_after_skip": (x[-1] - x[m]) / ((len(x) - 1 - m) * u.dt),
            "setpoint_min": float(sp.min()), "setpoint_max": float(sp.max()),
            "unphysical_share": flags / (len(x) - 1)}


def learned(run: str, env_id: str = ENV_ID, name: str = "ppo_crawler",
            env_kwargs: dict | None = None):
    """``make_act(env)``: the run's deterministic policy as ``act(k, obs)`` in the env's
    own action units, its observation normalised by the run's saved statistics
    (``env_kwargs``: the run's env arguments, which set the observation's layout)."""
    from stable_baselines3 import PPO
    from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

    # statistics only: a 1-world stack of the env with the run's observation layout
    norm = VecNormalize.load(os.path.join(run, "vecnormalize.pkl"),
                             DummyVecEnv([lambda: gym.make(env_id, **(env_kwargs or {}))]))
    model = PPO.load(os.path.join(run, f"{name}.zip"), device="cpu")

    def make_act(u):
        box = u.action_space

        def act(k, obs):  # the policy acts in [-1, 1], mapped onto the env's box
            a = np.clip(model.predict(norm.normalize_obs(obs), deterministic=True)[0], -1, 1)
            return box.low + (a + 1.0) * 0.5 * (box.high - box.low)
        return act
    return make_act


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("runs", nargs="*", help="run folders (ppo_crawler.zip, vecnormalize.pkl)")
    p.add_argument("--seconds", type=float, default=32.0)
    p.add_argument("--skip", type=float, default=8.0, help="start-up left out of the speed, s")
    p.add_argument("--json", action="store_true")
    args = p.parse_args(argv)
    if not 0 < args.skip < args.seconds:
        raise ValueError(f"--skip={args.skip!r} is invalid: must be in (0, --seconds)")
    from train_ppo_kresling_crawler import designed_action

    out = {"designed": episode(lambda u: designed_action(ENV_ID, u), args.seconds, args.skip)}
    for run in args.runs:
        out[run] = episode(learned(run), args.seconds, args.skip)
    if args.json:
        print(json.dumps(out, indent=2))
    else:
        for name, r in out.items():
            print(f"{name}: {1e3 * r['speed_before_skip']:.2f} mm/s in the first "
                  f"{args.skip:g} s, {1e3 * r['speed_after_skip']:.2f} mm/s after; setpoint "
                  f"{1e3 * r['setpoint_min']:.1f}-{1e3 * r['setpoint_max']:.1f} mm; "
                  f"flagged {r['unphysical_share']:.0%}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
