"""What a trained MiuraCrawler-v0 PPO policy commands, against the teacher gait.

For a run folder of ``benchmarks/learning_curves.py`` (``ppo_miura_crawler.zip``,
``vecnormalize.pkl``) and for the teacher signals, one 8 s episode from rest (seed 0):
per channel, the command's range and that of tanh(z) (the rest angles are
phi0 +- W tanh(z)), the share of steps at the box's bound and the command's dominant
frequency, all after the first 2 s.

    .venv/bin/python benchmarks/ppo_miura_policy.py out/learning_curves/miura/seed0
"""

from __future__ import annotations

import argparse
import os
import sys

import gymnasium as gym
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ppo_kresling_policy import learned  # noqa: E402

ENV_ID = "origami_mj.envs:origami_mj/MiuraCrawler-v0"


def commands(make_act, seconds: float = 8.0, skip: float = 2.0) -> dict:
    env = gym.make(ENV_ID, max_episode_steps=-1)
    u = env.unwrapped
    act = make_act(u)
    obs, _ = env.reset(seed=0)
    a = []
    for k in range(max(1, int(round(seconds / u.dt)))):
        a.append(np.asarray(act(k, obs), float))
        obs, _, term, trunc, _ = env.step(a[-1])
        if term or trunc:
            break
    hi = env.action_space.high
    env.close()
    a = np.asarray(a)[int(round(skip / u.dt)):]
    spec = np.abs(np.fft.rfft(a - a.mean(0), axis=0))
    freq = np.fft.rfftfreq(len(a), u.dt)
    return {"min": a.min(0).round(2).tolist(), "max": a.max(0).round(2).tolist(),
            "tanh_max": np.tanh(np.abs(a)).max(0).round(2).tolist(),
            "at_bound": float(np.mean(np.abs(a) > 0.98 * hi)),
            "peak_hz": freq[spec.argmax(0)].round(2).tolist()}


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("runs", nargs="*")
    args = p.parse_args(argv)
    out = {"teacher": commands(lambda u: (lambda k, obs: u.teacher_action()))}
    for run in args.runs:
        out[run] = commands(learned(run, ENV_ID, "ppo_miura_crawler"))
    for name, r in out.items():
        print(f"{name}: z in {r['min']}..{r['max']}, |tanh z| up to {r['tanh_max']}, "
              f"at the bound {r['at_bound']:.0%} of steps, dominant {r['peak_hz']} Hz")
    return 0


if __name__ == "__main__":
    sys.exit(main())
