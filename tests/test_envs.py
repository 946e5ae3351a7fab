"""Gymnasium environments: API checks, determinism, headless frames."""

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from helpers import needs_gl

ENV = "origami_mj.envs:origami_mj/MiuraReservoir-v0"
SMALL = dict(rows=5, cols=5, max_episode_steps=50)


@pytest.fixture(scope="module")
def env():
    e = gym.make(ENV, **SMALL)
    yield e
    e.close()


def test_check_env_passes(env):
    check_env(env.unwrapped, skip_render_check=True)


def test_identical_seeds_give_identical_rollouts(env):
    runs = []
    for _ in range(2):
        obs, info = env.reset(seed=3)
        traj = [obs]
        rng = np.random.default_rng(0)
        for _ in range(20):
            obs, r, term, trunc, info = env.step(rng.uniform(-1, 1, env.action_space.shape))
            traj.append(obs)
        runs.append(np.array(traj))
    np.testing.assert_array_equal(runs[0], runs[1])
    assert np.abs(runs[0][-1] - runs[0][0]).max() > 1e-4  # the creases moved


def test_teacher_forcing_has_zero_tracking_error(env):
    obs, info = env.reset(seed=0)
    total = 0.0
    for _ in range(10):
        obs, r, term, trunc, info = env.step(info["target"])
        total += r
    assert total == pytest.approx(0.0, abs=1e-20)


def test_episode_truncates_and_reward_terms_are_reported(env):
    env.reset(seed=1)
    steps = 0
    while True:
        _, r, term, trunc, info = env.step(np.zeros(env.action_space.shape))
        steps += 1
        assert r == info["reward_tracking"]
        if term or trunc:
            break
    assert trunc and steps == SMALL["max_episode_steps"]


def test_bad_arguments_name_themselves():
    with pytest.raises(ValueError, match="task"):
        gym.make(ENV, task="juggling", **SMALL)




@needs_gl
def test_render_gives_frames_of_the_requested_size():
    e = gym.make(ENV, render_mode="rgb_array", width=160, height=120, **SMALL)
    e.reset(seed=0)
    frame = e.render()
    assert frame.shape == (120, 160, 3) and frame.dtype == np.uint8
    e.close()


CRAWLER = "origami_mj.envs:origami_mj/KreslingCrawler-v0"


def test_crawler_env_check_and_a_triangle_wave_moves_it_forward():
    env = gym.make(CRAWLER, max_episode_steps=225)
    check_env(env.unwrapped, skip_render_check=True)
    obs, info = env.reset(seed=0)
    x0 = info["head_x"]
    total, k = 0.0, 0
    lo, hi, T = 0.040, 0.088, 4.0
    while True:
        t = k * env.unwrapped.dt
        ph = (t / T) % 1.0
        a = lo + (hi - lo) * (2 * ph if ph < 0.5 else 2 - 2 * ph)
        obs, r, term, trunc, info = env.step([a])
        total += r
        k += 1
        if term or trunc:
            break
    assert not term
    assert info["head_x"] - x0 > 0.03  # two cycles: several centimetres forward
    assert total > 0
    env.close()


def test_crawler_env_is_deterministic():
    env = gym.make(CRAWLER, max_episode_steps=25)
    outs = []
    for _ in range(2):
        env.reset(seed=5)
        outs.append([env.step([0.06])[0] for _ in range(10)])
    np.testing.assert_array_equal(np.array(outs[0]), np.array(outs[1]))
    env.close()


COMPLIANT = "origami_mj.envs:origami_mj/CompliantCrawler-v0"


@pytest.mark.parametrize("design,sign", [("forward", 1), ("backward", -1)])
def test_compliant_crawler_env_moves_in_its_designs_direction(design, sign):
    env = gym.make(COMPLIANT, design=design, max_episode_steps=650)
    check_env(env.unwrapped, skip_render_check=True)
    c = env.unwrapped.crawler
    obs, info = env.reset(seed=0)
    positions, k = [], 0
    while True:
        t = k * env.unwrapped.dt
        obs, r, term, trunc, info = env.step([float(c.commanded_length(t))])
        positions.append(info["head_x"])
        k += 1
        if term or trunc:
            break
    assert not term
    T, ramp = c.cycle_period, 0.25 * c.cycle_period
    i1, i2 = (int(round((ramp + n * T) / env.unwrapped.dt)) - 1 for n in (1, 3))
    assert sign * (positions[i2] - positions[i1]) > 0.04  # two steady cycles
    env.close()


@pytest.mark.parametrize("env_id,kwargs", [(ENV, SMALL), (CRAWLER, {}), (COMPLIANT, {})])
def test_stable_baselines3_env_checker_passes(env_id, kwargs):
    sb3_checker = pytest.importorskip("stable_baselines3.common.env_checker")
    env = gym.make(env_id, **kwargs)
    sb3_checker.check_env(env.unwrapped, warn=False)
    env.close()
