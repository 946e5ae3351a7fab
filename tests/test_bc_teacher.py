"""The behaviour-cloning curriculum of the PPO examples (examples/bc_teacher.py)."""

import os
import sys

import numpy as np
import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "examples"))


def test_discounted_returns_stop_at_episode_ends():
    from bc_teacher import discounted_returns

    r = np.array([[1.0], [1.0], [1.0], [1.0]])
    done = np.array([[False], [True], [False], [False]])
    g = discounted_returns(r, done, 0.5)
    assert g[:, 0] == pytest.approx([1.5, 1.0, 1.5, 1.0])


@pytest.mark.slow
def test_cloned_policy_commands_the_teacher_signals():
    """After cloning, the PPO policy's deterministic action, mapped onto the env's box,
    is the teacher's gait signal on the teacher's states (the clock makes it a function
    of the observation)."""
    pytest.importorskip("stable_baselines3")
    from stable_baselines3 import PPO
    from stable_baselines3.common.vec_env import VecNormalize

    from bc_teacher import clone_teacher, collect_teacher
    from origami_mj.envs import SB3VecEnv

    kw = {"phase_observation": True, "max_episode_steps": 20}
    env = VecNormalize(SB3VecEnv("origami_mj/OrigamiQuadruped-v0", 2, seed=0,
                                 rescale_action=True, nthread=0, **kw))
    model = PPO("MlpPolicy", env, n_steps=16, batch_size=16, seed=0, device="cpu")
    out = clone_teacher(model, env, seconds=1.0, epochs=300, batch_size=32)
    assert out["samples"] == 2 * 20
    assert out["teacher_mean_speed"] > 0  # the teacher walks forward in these worlds
    data = collect_teacher(env, 1.0)  # again from reset: the same states
    obs = env.normalize_obs(data["obs"].reshape(40, -1))
    act = model.predict(obs, deterministic=True)[0]
    # agent space [-1, 1] -> box [-2, 2]: the teacher's signals swing +-1
    assert np.max(np.abs(2.0 * act - 2.0 * data["actions"].reshape(40, -1))) < 0.1
    assert np.ptp(2.0 * data["actions"]) > 1.0
    env.close()
