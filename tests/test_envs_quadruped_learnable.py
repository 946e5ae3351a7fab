"""OrigamiQuadruped-v0's options for learning: the gait clock and the fall termination;
and the ground robots' flip check reading the body's normal, not the last observation."""

import gymnasium as gym
import numpy as np
import pytest

import origami_mj.envs  # noqa: F401

QUAD = "origami_mj/OrigamiQuadruped-v0"


def test_phase_observation_is_the_gait_clock_the_teacher_is_linear_in():
    env = gym.make(QUAD, max_episode_steps=20, phase_observation=True)
    plain = gym.make(QUAD, max_episode_steps=20)
    u = env.unwrapped
    assert env.observation_space.shape[0] == plain.observation_space.shape[0] + 2
    obs, _ = env.reset(seed=0)
    p_obs, _ = plain.reset(seed=0)
    clock, teacher = [obs[-2:]], [u.teacher_action()]
    for _ in range(12):
        a = u.teacher_action()
        obs, *_ = env.step(a)
        p_obs, *_ = plain.step(a)
        w = 2 * np.pi * u.robot.frequency * u.robot.data.time
        assert obs[-2:] == pytest.approx([np.sin(w), np.cos(w)], abs=1e-12)
        # the clock only appends: the physics and the other entries are unchanged
        assert np.array_equal(obs[:-2], p_obs)
        clock.append(obs[-2:])
        teacher.append(u.teacher_action())
    # the teacher's eight signals are a linear map of the clock (what a CPG gives)
    X, Y = np.array(clock), np.array(teacher)
    coef, *_ = np.linalg.lstsq(X, Y, rcond=None)
    assert np.max(np.abs(X @ coef - Y)) < 1e-9
    assert np.ptp(Y, axis=0).min() > 0.5  # and the signals do swing over those steps
    env.close()
    plain.close()


@pytest.mark.slow
def test_fall_tilt_ends_a_falling_episode_before_it_flips():
    """Random full-range actions (seeded) topple the body: with fall_tilt = 0.5 rad the
    episode ends 'fell' at the first step whose tilt exceeds 0.5 rad, while fall_tilt = pi/2
    runs on until the normal points below the horizontal ('flipped')."""
    def run(**kw):
        env = gym.make(QUAD, max_episode_steps=80, **kw)
        rng = np.random.default_rng(0)
        env.reset(seed=0)
        tilts, info, done = [], {}, False
        while not done:
            obs, r, term, trunc, info = env.step(rng.uniform(-2.0, 2.0, 8))
            done = term or trunc
            if not term or info.get("terminated_by") != "diverged":
                tilts.append(np.arccos(np.clip(env.unwrapped._upright, -1, 1)))
        env.close()
        return np.array(tilts), info

    tilt, info = run(fall_tilt=0.5)
    assert info["terminated_by"] == "fell"
    assert tilt[-1] > 0.5 and np.all(tilt[:-1] <= 0.5)
    # the registered env ends a fall the same way by default, and a fall forfeits
    default_tilt, default_info = run()
    assert default_info["terminated_by"] == "fell" and np.array_equal(default_tilt, tilt)
    assert default_info["reward_fall"] <= 0.0
    flip_tilt, flip_info = run(fall_tilt=0.5 * np.pi)
    assert flip_info["terminated_by"] == "flipped" and flip_tilt[-1] > 0.5 * np.pi
    # the same physics up to the fall: the flip-only episode goes on past it
    assert len(flip_tilt) > len(tilt)
    assert np.array_equal(flip_tilt[:len(tilt)], tilt)


def test_fall_tilt_range():
    for bad in (0.0, -0.1, 2.0, float("nan")):
        with pytest.raises(ValueError, match="fall_tilt"):
            gym.make(QUAD, fall_tilt=bad)


def test_heading_error_behind_is_not_a_flip():
    """A target heading behind the crawler makes the last observation cos(err) = -1;
    the body is upright, so the episode goes on."""
    env = gym.make("origami_mj/MiuraCrawler-v0", max_episode_steps=20, target_heading=np.pi)
    env.reset(seed=0)
    obs, r, term, trunc, info = env.step(np.r_[env.unwrapped.teacher_action(), 0.0])
    assert obs[-1] < -0.99 and env.unwrapped._upright > 0.9
    assert not term and "terminated_by" not in info
    env.close()


def test_a_fall_forfeits_the_episode_progress():
    """The teacher trot tilts up to 0.03 rad: with fall_tilt = 0.02 it 'falls' within its
    first half second, after walking forward. With the forfeit the episode's return is its
    control cost alone (the forward progress given back); without, progress + cost."""
    def run(forfeit):
        env = gym.make(QUAD, max_episode_steps=40, fall_tilt=0.02,
                       fall_forfeits_progress=forfeit)
        u = env.unwrapped
        env.reset(seed=0)
        R, F, C, done = 0.0, 0.0, 0.0, False
        while not done:
            _, r, term, trunc, info = env.step(u.teacher_action())
            R, F, C = R + r, F + info["reward_forward"], C + info["reward_ctrl"]
            done = term or trunc
        env.close()
        return R, F, C, info

    R, F, C, info = run(True)
    assert info["terminated_by"] == "fell" and F > 10.0  # it had walked forward
    assert info["reward_fall"] == pytest.approx(-F, rel=1e-12)
    assert R == pytest.approx(C, abs=1e-9)
    R0, F0, C0, info0 = run(False)
    assert info0["reward_fall"] == 0.0 and R0 == pytest.approx(F0 + C0, rel=1e-12)
    assert F0 == F  # the same physics
