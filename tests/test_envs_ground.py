"""The ground-robot environments: MiuraCrawler-v0 (and OrigamiQuadruped-v0 when present)."""

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from stable_baselines3.common import env_checker as sb3_checker

import origami_mj.envs  # noqa: F401

IDS = ["origami_mj/MiuraCrawler-v0", "origami_mj/OrigamiQuadruped-v0"]


def _ids():
    return [i for i in IDS if i in gym.registry]


@pytest.mark.parametrize("env_id", _ids())
def test_checkers_pass(env_id):
    env = gym.make(env_id)
    check_env(env.unwrapped, skip_render_check=True)
    sb3_checker.check_env(env.unwrapped, warn=False)
    env.close()


@pytest.mark.parametrize("env_id", _ids())
def test_same_seed_same_rollout(env_id):
    def rollout():
        env = gym.make(env_id, reset_noise_scale=1e-4)
        obs, _ = env.reset(seed=3)
        env.action_space.seed(3)
        out = [obs]
        for _ in range(10):
            obs, r, *_ = env.step(env.action_space.sample())
            out.append(np.r_[obs, r])
        env.close()
        return np.concatenate(out)

    assert np.array_equal(rollout(), rollout())


@pytest.mark.parametrize("env_id", _ids())
def test_render_headless(env_id):
    env = gym.make(env_id, render_mode="rgb_array", width=96, height=64)
    env.reset(seed=0)
    env.step(env.action_space.sample())
    frame = env.render()
    assert frame.shape == (64, 96, 3) and frame.dtype == np.uint8
    assert frame.std() > 1.0  # not a blank frame
    env.close()


def test_crawler_teacher_signals_beat_random():
    """The reservoir's target gait, fed as actions, crawls; random signals do not."""
    env = gym.make("origami_mj/MiuraCrawler-v0", max_episode_steps=200)
    u = env.unwrapped
    env.reset(seed=0)
    teacher = sum(env.step(u.teacher_action())[1] for _ in range(100))
    env.reset(seed=0)
    env.action_space.seed(0)
    random = sum(env.step(env.action_space.sample())[1] for _ in range(100))
    assert teacher > 50.0 and teacher > 5 * abs(random), (teacher, random)
    env.close()


def test_divergence_ends_the_episode_with_a_reason():
    env = gym.make("origami_mj/MiuraCrawler-v0", timestep=0.05, sample_period=0.05,
                   max_episode_steps=400)
    env.reset(seed=0)
    for _ in range(400):
        obs, r, terminated, truncated, info = env.step(env.action_space.high)
        if terminated:
            break
    assert terminated and info["terminated_by"] == "diverged" and info["diverged"]
    assert np.all(np.isfinite(obs)) and np.isfinite(r)
    env.close()


def test_bad_kwargs():
    with pytest.raises(ValueError, match="frame_skip"):
        gym.make("origami_mj/MiuraCrawler-v0", frame_skip=0)
    with pytest.raises(ValueError, match="render_mode"):
        gym.make("origami_mj/MiuraCrawler-v0", render_mode="movie")


@pytest.mark.slow
def test_quadruped_teacher_gait_moves_the_body():
    env = gym.make("origami_mj/OrigamiQuadruped-v0", max_episode_steps=200)
    u = env.unwrapped
    env.reset(seed=0)
    x = []
    for _ in range(100):
        obs, r, term, trunc, info = env.step(u.teacher_action())
        x.append(info["com"])
        assert not term
    x = np.array(x)
    assert np.ptp(x[:, 2]) > 1e-4  # the body bobs: the legs lift and lower it
    assert info["anchored"] >= 0 and np.all(np.isfinite(obs))
    env.close()


def test_reservoir_env_observation_is_the_crease_angles():
    """After a step the observation is the plugin's crease-angle sensor at the step's last
    physics step: replaying the step's first frame_skip - 1 physics steps from the saved
    state gives exactly those angles."""
    import mujoco

    env = gym.make("origami_mj/MiuraReservoir-v0", rows=5, cols=5, max_episode_steps=100)
    u = env.unwrapped
    env.reset(seed=0)
    a = np.array([0.3, -0.2])
    for _ in range(50):  # long enough for the rest angles to reach the command
        env.step(a)
    assert np.allclose(np.tanh(a), u._u, atol=0, rtol=0)
    before = u.sim.get_state()
    ctrl = u.sim.data.ctrl.copy()
    obs, *_ = env.step(a)
    after = u.sim.crease_angles()[u._sensor_idx]
    u.sim.set_state(before)
    d = u.sim.data
    d.qacc_warmstart[:] = 0.0
    d.ctrl[:] = ctrl  # the rate limit does not bind for a constant command
    mujoco.mj_step(u.sim.model, d, u.frame_skip - 1)
    assert np.allclose(obs, u.sim.crease_angles()[u._sensor_idx], atol=1e-12, rtol=0)
    assert np.abs(obs - after).max() > 1e-9  # and it is not the final state's
    env.close()


def test_crawler_target_heading_observation_action_and_reward():
    """With a target heading the agent gets a turn input and the heading error; the
    forward reward is the progress along the target direction."""
    plain = gym.make("origami_mj/MiuraCrawler-v0", max_episode_steps=40)
    aimed = gym.make("origami_mj/MiuraCrawler-v0", max_episode_steps=40, target_heading=0.0)
    side = gym.make("origami_mj/MiuraCrawler-v0", max_episode_steps=40,
                    target_heading=0.5 * np.pi)
    assert aimed.action_space.shape == (3,) and side.action_space.shape == (3,)
    assert aimed.observation_space.shape[0] == plain.observation_space.shape[0] + 2
    for env in (plain, aimed, side):
        env.reset(seed=0)
    for _ in range(10):
        a = plain.unwrapped.teacher_action()
        _, r0, *_ , i0 = plain.step(a)
        obs, r1, *_, i1 = aimed.step(np.r_[a, 0.0])  # no turn: the same physics
        _, r2, *_, i2 = side.step(np.r_[a, 0.0])
        assert r1 == pytest.approx(r0, rel=1e-9, abs=1e-12)
        # heading 0 against a target a quarter turn left: sin(err) = 1
        assert obs[-2] == pytest.approx(np.sin(0.0 - aimed.unwrapped.heading()), abs=1e-12)
    # crawling along +y makes no progress towards -x (a quarter turn left)
    assert abs(i2["reward_forward"]) < 0.2 * abs(i0["reward_forward"]) + 1e-9
    with pytest.raises(ValueError, match="target_heading"):
        gym.make("origami_mj/MiuraCrawler-v0", target_heading=float("nan"))
    with pytest.raises(ValueError, match="turn"):
        aimed.unwrapped.robot.turn = 2.0
    for env in (plain, aimed, side):
        env.close()
