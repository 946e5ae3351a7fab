"""The vector envs are as strict as a single env: no step before reset, the expected
action batch named, stepping on past truncation as a single env does, a clean exit."""

import os
import subprocess
import sys

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.error import ResetNeeded
from gymnasium.vector import AutoresetMode

import origami_mj.envs  # noqa: F401  (registers the envs)

RESERVOIR = "origami_mj/MiuraReservoir-v0"
CRAWLER = "origami_mj/KreslingCrawler-v0"


def _vec(env_id, n=2, **kw):
    return gym.make_vec(env_id, num_envs=n, vectorization_mode="vector_entry_point",
                        nthread=0, **kw)


def test_a_step_before_reset_is_refused_as_by_a_single_env():
    single = gym.make(CRAWLER)
    with pytest.raises(ResetNeeded) as want:
        single.step(single.action_space.sample())
    single.close()
    v = _vec(CRAWLER)
    with pytest.raises(ResetNeeded, match=str(want.value).replace("(", r"\(").replace(")", r"\)")):
        v.step(v.action_space.sample())
    v.reset(seed=0)
    v.step(v.action_space.sample())  # after a reset it steps
    v.close()


def test_sb3_vec_env_refuses_a_step_before_reset_and_names_the_batch_shape():
    pytest.importorskip("stable_baselines3")
    from origami_mj.envs import SB3VecEnv

    venv = SB3VecEnv(CRAWLER, 2, seed=0, nthread=0, rescale_action=True)
    with pytest.raises(ResetNeeded, match="before calling env.reset"):
        venv.step(np.zeros((2, 1)))
    venv.reset()
    for bad in (np.zeros((3, 1)), np.zeros((2, 2)), np.zeros(5)):
        with pytest.raises(ValueError, match=r"must have shape \(2, 1\) \(2 worlds\)"):
            venv.step(bad)
    with pytest.raises(ValueError, match=r"actions=.* is invalid: must be numbers of shape"):
        venv.step("fast")
    venv.step(np.zeros(2))  # SB3's (n,) for a one-element box is the same numbers
    venv.close()


def test_the_reservoir_steps_on_past_truncation_in_a_single_and_a_vector_env():
    env = gym.make(RESERVOIR, max_episode_steps=5)
    env.reset(seed=0)
    a = np.full(env.action_space.shape, 0.1)
    for k in range(5):
        _, _, term, trunc, info = env.step(a)
        assert trunc == (k == 4) and not term
    u = env.unwrapped
    for k in range(5, 8):  # on past the limit, as TimeLimit allows: still truncated
        _, r, term, trunc, info = env.step(a)
        assert trunc and not term and np.isfinite(r)
        # the target goes on with time (the env has no horizon of its own)
        np.testing.assert_array_equal(info["rewarded_target"], u.target_at(k))
        assert info["time"] == pytest.approx(k * u.sample_period)
    env.close()
    for mode in (AutoresetMode.NEXT_STEP, AutoresetMode.SAME_STEP):
        v = _vec(RESERVOIR, max_episode_steps=5, autoreset_mode=mode)
        v.reset(seed=0)
        ends = 0
        for _ in range(20):
            _, r, term, trunc, _ = v.step(np.full((2, *a.shape), 0.1))
            ends += int(trunc.all())
            assert np.all(np.isfinite(r)) and not term.any()
        assert ends >= 3
        v.close()


def test_the_reservoir_target_goes_on_past_its_horizon():
    """Past ``target_seconds`` the target is the same signal computed further: equal to
    the task's target over the longer span to the integrator's tolerance, and what was
    given before is never changed."""
    from origami_mj.reservoir import tasks

    env = gym.make(RESERVOIR, rows=5, cols=5, target_seconds=0.5).unwrapped
    first = env.targets.copy()
    assert len(first) == 51
    far = env.target_at(np.arange(400))
    np.testing.assert_array_equal(far[:51], first)
    t = np.arange(400) * env.sample_period
    np.testing.assert_allclose(far, tasks.van_der_pol(t), atol=1e-7, rtol=0)
    env.close()


def test_a_script_that_makes_a_vector_env_and_exits_prints_nothing():
    code = ("import gymnasium as gym, origami_mj.envs\n"
            f"v = gym.make_vec({RESERVOIR!r}, num_envs=2, "
            "vectorization_mode='vector_entry_point', nthread=2)\n"
            "v.reset(seed=0)\nv.step(v.action_space.sample())\n")
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                       timeout=120, cwd=os.path.dirname(os.path.dirname(__file__)))
    assert p.returncode == 0 and p.stderr == "", p.stderr
