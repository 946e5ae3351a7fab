"""The ground robots' anchors and actuator controls over a batch of robots (a vector env's
worlds) in one call (C for the anchors, numpy for the controls): each robot of the batch gets exactly what it gets
alone (the single env is the batch of one), and the batched excess fold is Section 5.6's
mean excess fold of each anchor's creases."""

import math

import mujoco
import numpy as np
import pytest

from origami_mj.robots.miura_crawler.robot import MiuraCrawler
from origami_mj.robots.quadruped.robot import OrigamiQuadruped
from origami_mj.robots.reservoir_robot import update_anchors


def _driven(robots, seed):
    """Robots of one design moved apart: each held under its own signals for a while."""
    rng = np.random.default_rng(seed)
    for r in robots:
        r.reset()
        r.advance(rng.uniform(-1.5, 1.5, r.n_channels), n=int(rng.integers(5, 40)))
    return robots


def _anchor_snapshot(r):
    return (r.anchor_state, r.data.eq_active.copy(), r.model.site_pos[r._gsite].copy(),
            r.anchor_memory.block.copy())


def _save(r):
    return r.data.eq_active.copy(), r.model.site_pos.copy(), r.anchor_memory.block.copy()


def _restore(r, saved):
    eq, sp, mem = saved
    r.data.eq_active[:] = eq
    r.model.site_pos[:] = sp
    r.anchor_memory.block[:] = mem


@pytest.fixture(scope="module")
def crawlers():
    return [MiuraCrawler(seed=0) for _ in range(4)]


def test_excess_fold_is_the_mean_over_each_anchors_creases(crawlers):
    r = crawlers[0]
    phi = np.random.default_rng(1).uniform(2.0, 4.0, (5, len(r.sensors)))
    got = r.anchor_excess_folds(phi)
    sidx = {int(h): i for i, h in enumerate(r.sensors)}
    ref_rest = np.abs(r.rest_angles[r.sensors] - math.pi)
    for a, cs in enumerate(r.anchors.creases):
        cols = [sidx[int(c)] for c in np.ravel(cs)]
        want = (np.abs(phi[:, cols] - math.pi).mean(axis=1) - ref_rest[cols].mean())
        assert np.allclose(got[:, a], want, rtol=0, atol=1e-14)
    # a row alone gives the same bits as in the batch
    for i in range(len(phi)):
        assert np.array_equal(r.anchor_excess_fold(phi[i]), got[i])


def test_update_anchors_of_a_batch_equals_each_robot_alone(crawlers):
    robots = _driven(crawlers, seed=2)
    robots[1].turn = 0.6  # a turning robot (its inner anchors lead) among straight ones
    ns = len(robots[0].sensors)
    for _ in range(30):  # enough samples for grips and releases on the way
        for r in robots:
            mujoco.mj_step(r.model, r.data, r.steps_per_sample)
        phi = np.stack([r.data.sensordata[:ns].copy() for r in robots])
        before = [_save(r) for r in robots]
        now = update_anchors(robots, phi)
        batch = [_anchor_snapshot(r) for r in robots]
        for r, saved in zip(robots, before):  # undo, then one at a time
            _restore(r, saved)
        for i, r in enumerate(robots):
            alone = update_anchors([r], phi[i:i + 1])
            assert np.array_equal(alone[0], now[i])
            for got, want in zip(_anchor_snapshot(r), batch[i]):
                assert np.array_equal(got, want)
    switched = np.array([r.anchor_state for r in robots])
    assert switched.any() and not switched.all()
    robots[1].turn = 0.0


def test_crawler_controls_of_a_batch_equal_each_robot_alone(crawlers):
    robots = crawlers
    for r, u in zip(robots, (0.0, 0.7, -0.3, 1.0)):
        r.turn = u
    z = np.random.default_rng(3).uniform(-2, 2, (4, robots[0].n_channels))
    got = MiuraCrawler.actuator_controls_batch(robots, z)
    for i, r in enumerate(robots):
        assert np.array_equal(got[i], r.actuator_controls(z[i]))
    for r in robots:
        r.turn = 0.0
    straight = MiuraCrawler.actuator_controls_batch(robots, z)
    assert np.array_equal(straight[0], robots[0].actuator_controls(z[0]))


def test_rate_anchors_of_a_batch_equal_each_robot_alone():
    """The quadruped's feet grip on the fold rate: a robot just reset (no previous
    sample, rate 0) mixed with running ones."""
    robots = _driven([OrigamiQuadruped(gait="walk", preset="fast", anchors=True)
                       for _ in range(3)], 4)
    assert robots[0].anchors.on_rate
    ns = len(robots[0].sensors)
    gripped = False
    for k in range(12):
        if k == 5:
            robots[2].reset()  # its previous sample is gone
        for r in robots:
            mujoco.mj_step(r.model, r.data, r.steps_per_sample)
        phi = np.stack([r.data.sensordata[:ns].copy() for r in robots])
        saved = [_save(r) for r in robots]
        now = update_anchors(robots, phi)
        batch = [_anchor_snapshot(r) for r in robots]
        for r, sv in zip(robots, saved):
            _restore(r, sv)
        for i, r in enumerate(robots):
            assert np.array_equal(update_anchors([r], phi[i:i + 1])[0], now[i])
            for got, want in zip(_anchor_snapshot(r), batch[i]):
                assert np.array_equal(got, want)
        gripped |= bool(now.any())
    assert gripped  # the feet switch on the way
