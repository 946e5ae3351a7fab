"""The Miura crawler at one physics step per 10 ms control sample (its speed lever): the
teacher-forced crawl and turn agree with the default 2 ms step."""

import math

import numpy as np
import pytest

from origami_mj.robots.miura_crawler import MiuraCrawler


def _teacher_run(timestep, turn, seconds=20.0):
    r = MiuraCrawler(timestep=timestep)
    r.turn = turn
    r.reset()
    n = int(round(seconds / r.sample_period))
    run = r.run(n, targets=r.targets(np.arange(n) * r.sample_period), record_every=100)
    yaw = r.body_yaw(run.qpos)
    return run.com[-1, 1] - run.com[0, 1], math.degrees(yaw[-1] - yaw[0])


@pytest.mark.parametrize("turn", [0.0, 1.0])
def test_ten_ms_step_keeps_the_crawl_and_the_turn(turn):
    # measured over 20 s: straight 21.69 vs 21.54 mm (+0.7 %), yaw +0.57 vs +0.52 deg;
    # turning (u = 1) -3.54 vs -3.46 mm and +11.9 vs +11.4 deg
    d_ref, yaw_ref = _teacher_run(2e-3, turn)
    d, yaw = _teacher_run(1e-2, turn)
    if turn == 0.0:
        assert d_ref > 0.015  # the reference crawls (+y), ~1 mm/s
        assert d == pytest.approx(d_ref, rel=0.02)
        assert abs(yaw) < 2.0
    else:
        assert yaw_ref > 8.0  # the turn input turns it left
        assert yaw == pytest.approx(yaw_ref, abs=1.5)
        assert d == pytest.approx(d_ref, abs=5e-4)
