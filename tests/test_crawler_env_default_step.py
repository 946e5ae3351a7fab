"""MiuraCrawler-v0 at its default step (one physics step per 10 ms sample period) and
friction cone (elliptic): the teacher's gait still crawls as at the robot's reference (a
2 ms step under MuJoCo's pyramidal cone), which stays one argument away, and the turn
input still turns the body on command, either way; the reservoir's closed loop turns
>= 30 deg per minute at that step and cone (slow)."""

import math

import gymnasium as gym
import numpy as np
import pytest

import origami_mj.envs  # noqa: F401
from envs.miura_crawler import ENV_FRICTION_CONE, ENV_TIMESTEP
from origami_mj.robots.miura_crawler import MiuraCrawler

STEPS = 400  # 20 s of 50 ms env steps (the last one truncates the episode)


def _teacher_crawl(turn=None, **kw):
    """(travel along +y m, heading change deg) of the env under the teacher's signals
    for 20 s from rest, with the turn input ``turn`` (None: no target heading)."""
    if turn is not None:
        kw["target_heading"] = 0.0
    env = gym.make("origami_mj/MiuraCrawler-v0", **kw).unwrapped
    env.reset(seed=0)
    y0, h0 = env.robot.com()[1], env.heading()
    for _ in range(STEPS):
        a = env.teacher_action()
        _, _, terminated, truncated, _ = env.step(a if turn is None else np.r_[a, turn])
        assert not terminated
    out = env.robot.com()[1] - y0, math.degrees(env.heading() - h0)
    env.close()
    return out, env.robot.model.opt.timestep


def test_the_default_step_is_one_per_sample_and_the_reference_one_argument_away():
    (travel, yaw), dt = _teacher_crawl()
    assert dt == 0.01
    # the reference: the robot's 2 ms step under MuJoCo's pyramidal cone
    (ref_travel, ref_yaw), ref_dt = _teacher_crawl(timestep=0.002, friction_cone="pyramidal")
    assert ref_dt == 0.002
    assert _teacher_crawl(preset="balanced")[1] == 0.002
    assert ref_travel > 0.015  # ~1 mm/s along +y
    assert travel == pytest.approx(ref_travel, rel=0.03)
    assert abs(yaw - ref_yaw) < 1.0 and abs(yaw) < 2.0


def test_the_turn_input_turns_the_default_env_either_way():
    (left_travel, left), _ = _teacher_crawl(turn=1.0)
    (_, right), _ = _teacher_crawl(turn=-1.0)
    (_, straight), _ = _teacher_crawl(turn=0.0)
    # 30 deg per minute is 10 deg in 20 s
    assert left > 10.0 and right < -10.0, (left, right)
    assert abs(straight) < 0.2 * min(left, -right), (straight, left, right)


@pytest.mark.slow
@pytest.mark.parametrize("turn", [0.0, 1.0, -1.0])
def test_the_closed_loop_crawls_and_turns_at_the_env_step(turn):
    """100 s of teacher forcing, 60 s of closed loop at the env's step and friction cone
    (seed 0)."""
    report, _, _ = MiuraCrawler(timestep=ENV_TIMESTEP, friction_cone=ENV_FRICTION_CONE
                                ).experiment(closed_seconds=60.0, turn=turn)
    rate = report["heading_rate_deg_per_min"]
    if turn == 0.0:
        assert report["mean_speed"] > 1.0e-3 and abs(rate) < 5.0, report
        assert report["mse_phase_aligned"] < 1e-2
    else:
        assert math.copysign(1.0, rate) == turn and abs(rate) >= 30.0, rate
