"""The anchors' switching rule in C (mjcf/native/anchor_rule.c) against the numpy rule it
replaced, written out here: the same grips and releases, the same excess folds to the
bit, the same ground sites, across many switches of the crawler (straight and turning,
its inner anchors' lead filter) and of the quadruped's feet (signed creases, switched on
the fold rate). And the env, whose whole step is one C call per world with the rule
between its sample periods: a vector env's worlds equal single envs to the bit."""

import math

import gymnasium as gym
import mujoco
import numpy as np
import pytest

import origami_mj.envs  # noqa: F401
from origami_mj.robots.miura_crawler.robot import MiuraCrawler
from origami_mj.robots.quadruped.robot import OrigamiQuadruped
from origami_mj.robots.reservoir_robot import update_anchors


class NumpyRule:
    """The anchor rule as numpy code (the implementation before the C one), with its own
    memory: the previous sample's excess fold (lead filter) and signal (rate anchors)."""

    def __init__(self, robot):
        self.r = robot
        self.prev_excess = None
        self.prev_signal = None

    def excess(self, phi):
        r = self.r
        val = phi[:, r._anchor_cols]
        if not r._anchor_signed:
            val = np.abs(val - math.pi)
        return np.add.reduceat(val * r._anchor_w, r._anchor_first, axis=1) - r._anchor_rest

    def signal(self, e):
        r = self.r
        prev, self.prev_excess = self.prev_excess, e.copy()
        u = getattr(r, "turn", 0.0)
        if u != 0.0 and getattr(r, "turn_anchor_lead", 0.0) != 0.0:
            rate = np.zeros_like(e) if prev is None else (e - prev) / r.sample_period
            a = r.turn_anchor_lead
            led = math.cos(a) * e + math.sin(a) * rate / (2.0 * math.pi * r.frequency)
            inner = r._anchor_left if u > 0 else ~r._anchor_left
            e = np.where(inner, led, e)
        if r.anchors.on_rate:
            prev, self.prev_signal = self.prev_signal, e.copy()
            e = np.zeros_like(e) if prev is None else (e - prev) / r.sample_period
        return e

    def switch(self, was, phi, x):
        """(now, new) anchor states and new grips of one sample."""
        r, a = self.r, self.r.anchors
        s = self.signal(self.excess(phi[None])[0])
        xa = x[a.nodes]
        gap = xa[:, 2] - r.scene.ground_height - r.scene.node_radius
        now = np.where(was, s > a.release_at, (s > a.grip_at) & (gap <= a.max_gap))
        return now, now & ~was, xa


def _agree_over(robot, n, signals):
    """Drive ``robot`` n samples under ``signals(t)``, switching its anchors in C and by
    the numpy rule from the same state; returns (grips, releases) seen."""
    ref = NumpyRule(robot)
    ns = len(robot.sensors)
    grips = releases = 0
    for j in range(n):
        u = robot.actuator_controls(signals(robot.data.time))
        robot.data.ctrl[:len(u)] = u
        mujoco.mj_step(robot.model, robot.data, robot.steps_per_sample)
        phi = robot.data.sensordata[:ns].copy()
        x = robot.sim.node_positions()
        was = robot.anchor_state
        site = robot.model.site_pos[robot._gsite].copy()
        want, new, xa = ref.switch(was, phi, x)
        site[new] = xa[new]
        now = update_anchors([robot])[0]
        assert np.array_equal(now, want), j
        assert np.array_equal(robot.anchor_state, want)
        assert np.array_equal(robot.model.site_pos[robot._gsite], site), j
        # the rule's memory holds this sample's excess fold, bit for bit the numpy sum
        na = len(now)
        mem = robot.anchor_memory.block
        assert np.array_equal(mem[5 + na:5 + 2 * na], ref.prev_excess), j
        if robot.anchors.on_rate:
            assert np.array_equal(mem[5 + 2 * na:], ref.prev_signal), j
        grips += int((now & ~was).sum())
        releases += int((was & ~now).sum())
    return grips, releases


@pytest.mark.parametrize("turn", [0.0, 1.0, -0.6])
def test_the_c_rule_switches_the_crawler_as_the_numpy_rule(turn):
    robot = MiuraCrawler(timestep=0.01)
    robot.turn = turn
    robot.reset()
    grips, releases = _agree_over(robot, 600, lambda t: robot.targets([t])[0])
    assert grips > 30 and releases > 30, (grips, releases)


def test_the_c_rule_switches_the_quadrupeds_feet_on_the_rate_as_the_numpy_rule():
    robot = OrigamiQuadruped(gait="walk", preset="fast", anchors=True)
    assert robot.anchors.on_rate and robot._anchor_signed
    robot.reset()
    grips, releases = _agree_over(robot, 100, lambda t: robot.targets([t])[0])
    assert grips > 5 and releases > 5, (grips, releases)


def test_a_turn_set_mid_run_leads_only_the_inner_anchors():
    """The lead filter's parameters follow the turn input: on for the inner half only."""
    robot = MiuraCrawler(timestep=0.01)
    mem = robot.anchor_memory.block
    na = len(robot.anchors.nodes)
    assert mem[1] == 0.0  # no turn: no lead
    robot.turn = 0.5
    assert mem[1] == 1.0 and np.array_equal(mem[5:5 + na] != 0, robot._anchor_left)
    assert mem[2] == math.cos(robot.turn_anchor_lead)
    robot.turn = -0.5
    assert np.array_equal(mem[5:5 + na] != 0, ~robot._anchor_left)
    robot.turn = 0.0
    assert mem[1] == 0.0


def test_the_vector_env_equals_single_envs_while_turning():
    """Anchors switched in C between the sample periods of one env step: a vector env's
    worlds (their own turn inputs, on threads) step to each single env's bits (qpos, the
    anchors); the observations agree to rounding (batched numpy sums)."""
    n, steps = 3, 25
    kw = dict(target_heading=0.5, timestep=0.01)
    venv = gym.make_vec("origami_mj/MiuraCrawler-v0", num_envs=n,
                        vectorization_mode="vector_entry_point", **kw)
    singles = [gym.make("origami_mj/MiuraCrawler-v0", **kw).unwrapped for _ in range(n)]
    sp = venv.single_action_space
    acts = np.random.default_rng(3).uniform(sp.low, sp.high, (steps, n, *sp.shape))
    ov, _ = venv.reset(seed=5)
    os_ = np.array([e.reset(seed=5 + i)[0] for i, e in enumerate(singles)])
    np.testing.assert_allclose(ov, os_, rtol=0, atol=1e-12)
    worlds = venv.unwrapped.envs
    anchored = []
    for t in range(steps):
        ov, rv, tv, trv, vinfo = venv.step(acts[t])
        for i, e in enumerate(singles):
            o, r, te, tr, info = e.step(acts[t, i])
            np.testing.assert_allclose(ov[i], o, rtol=0, atol=1e-12)
            assert abs(rv[i] - r) <= 1e-9 and not (te or tr or tv[i])
            assert np.array_equal(worlds[i].robot.data.qpos, e.robot.data.qpos)
            assert np.array_equal(worlds[i].robot.anchor_state, e.robot.anchor_state)
            assert vinfo["anchored"][i] == info["anchored"]
            anchored.append(info["anchored"])
    assert 0 < np.mean(anchored) < len(singles[0].robot.anchors.nodes)  # anchors switched
    venv.close()


def test_the_rule_and_its_memory_pickle():
    """The C struct holds addresses: a pickled rule is rebuilt from its arrays, a pickled
    memory is a copy at a new address (a robot pickles with them)."""
    import pickle

    robot = MiuraCrawler(timestep=0.01)
    robot.turn = 1.0
    robot.advance(robot.targets([0.0])[0], n=20)
    rule = pickle.loads(pickle.dumps(robot.anchor_rule))
    mem = pickle.loads(pickle.dumps(robot.anchor_memory))
    phi = np.random.default_rng(0).uniform(2.0, 4.0, (3, len(robot.sensors)))
    assert np.array_equal(rule.excess_folds(phi), robot.anchor_rule.excess_folds(phi))
    assert rule.address != robot.anchor_rule.address
    assert mem.address != robot.anchor_memory.address
    assert np.array_equal(mem.block, robot.anchor_memory.block) and mem.block[0] == 1.0
