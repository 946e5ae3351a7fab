"""The one env base: checked arguments, keyword-only constructors, pickling, one render path."""

import math
import pickle

import gymnasium as gym
import numpy as np
import pytest

import origami_mj.envs  # noqa: F401  (registers the envs)
from helpers import needs_gl

CRAWLER = "origami_mj/KreslingCrawler-v0"
RESERVOIR = "origami_mj/MiuraReservoir-v0"
FAST = {CRAWLER: dict(max_episode_steps=10), RESERVOIR: dict(rows=5, cols=5, max_episode_steps=10)}


def _run(env, actions, seed=0):
    obs, _ = env.reset(seed=seed)
    out = [obs]
    for a in actions:
        out.append(env.step(a)[0])
    return np.array(out)


@pytest.mark.parametrize("env_id", [CRAWLER, RESERVOIR])
def test_a_pickled_env_is_the_same_env_and_steps_the_same(env_id):
    env = gym.make(env_id, **FAST[env_id]).unwrapped
    copy = pickle.loads(pickle.dumps(env))
    assert type(copy) is type(env) and copy.action_space == env.action_space
    actions = [env.action_space.sample() for _ in range(3)]
    np.testing.assert_array_equal(_run(env, actions), _run(copy, actions))
    env.close()
    copy.close()


def test_constructor_arguments_are_keyword_only():
    from origami_mj.envs.kresling_crawler import KreslingCrawlerEnv

    with pytest.raises((TypeError, ValueError), match="positional|keyword"):
        KreslingCrawlerEnv(None, 80)


@pytest.mark.parametrize("env_id", [CRAWLER, RESERVOIR])
@pytest.mark.parametrize("name,value", [("max_episode_steps", 0), ("max_episode_steps", 2.5),
                                        ("width", 0), ("height", -5), ("render_mode", "film")])
def test_common_arguments_are_checked_with_their_name(env_id, name, value):
    with pytest.raises((ValueError, TypeError), match=name):
        gym.make(env_id, **{**FAST[env_id], name: value})


@pytest.mark.parametrize("name", ["forward_reward_weight", "ctrl_cost_weight"])
@pytest.mark.parametrize("value", [math.nan, math.inf])
def test_reward_weights_must_be_finite(name, value):
    with pytest.raises(ValueError, match=name):
        gym.make(CRAWLER, **{**FAST[CRAWLER], name: value})


@pytest.mark.parametrize("value", [math.nan, 0.0, -1.0])
def test_max_strain_refuses_what_cannot_be_a_bound(value):
    with pytest.raises(ValueError, match="max_strain"):
        gym.make(RESERVOIR, **{**FAST[RESERVOIR], "max_strain": value})


def test_max_strain_inf_disables_the_bound():
    env = gym.make(RESERVOIR, **{**FAST[RESERVOIR], "max_strain": math.inf})
    env.reset(seed=0)
    _, reward, terminated, _, info = env.step(env.action_space.sample())
    assert math.isfinite(reward) and not terminated and "diverged" not in info


def test_human_rendering_is_offered_by_every_env_and_says_why_it_fails_headless(monkeypatch):
    from origami_mj.rendering.video import RenderError

    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    for env_id in (CRAWLER, RESERVOIR):
        env = gym.make(env_id, render_mode="human", **FAST[env_id]).unwrapped
        assert "human" in env.metadata["render_modes"]
        env.reset(seed=0)
        with pytest.raises(RenderError, match="display"):
            env.render()
        env.close()


@needs_gl
@pytest.mark.parametrize("env_id", [CRAWLER, RESERVOIR])
def test_rgb_array_frames_have_the_asked_size_and_show_something(env_id):
    env = gym.make(env_id, render_mode="rgb_array", width=96, height=64, **FAST[env_id])
    env.reset(seed=0)
    frame = env.render()
    assert frame.shape == (64, 96, 3) and frame.dtype == np.uint8
    assert frame.std() > 1.0  # not a blank frame
    env.close()
    env.close()  # closing twice is harmless


@pytest.mark.parametrize("env_id", [CRAWLER, RESERVOIR])
@pytest.mark.parametrize("config", ["north", {"azimut": 30.0}, {"azimuth": math.nan},
                                    {"lookat": [0.0, 1.0]}])
def test_camera_settings_are_checked_at_construction(env_id, config):
    if env_id == RESERVOIR and isinstance(config, dict) and "lookat" in config:
        config = {"distance": 1.0}  # not a setting of the lattice envs' camera
    with pytest.raises((ValueError, TypeError), match="default_camera_config"):
        gym.make(env_id, **FAST[env_id], default_camera_config=config)


@pytest.mark.parametrize("value", [0, 2.5, -3])
def test_the_vector_env_checks_its_step_limit(value):
    with pytest.raises(ValueError, match="max_episode_steps"):
        gym.make_vec(CRAWLER, num_envs=2, vectorization_mode="vector_entry_point",
                     max_episode_steps=value)


@pytest.mark.parametrize("env_id", [CRAWLER, RESERVOIR])
def test_the_env_never_truncates_and_time_limit_does(env_id):
    """The episode's length is the registration's: the env class itself steps on, the
    TimeLimit that gym.make adds truncates at the registered max_episode_steps."""
    env = gym.make(env_id, **{k: v for k, v in FAST[env_id].items()
                              if k != "max_episode_steps"})
    assert env.spec.max_episode_steps == gym.spec(env_id).max_episode_steps
    raw = env.unwrapped
    raw.reset(seed=0)
    a = raw.action_space.sample()
    assert not any(raw.step(a)[3] for _ in range(12))
    limited = gym.make(env_id, **FAST[env_id])
    limited.reset(seed=0)
    ends = [limited.step(a)[3] for _ in range(10)]
    assert ends == [False] * 9 + [True]
