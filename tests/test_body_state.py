"""The ground robots' body state in C (origami_mj/simulation/body_state.py,
native/body_state.c): centre of mass, its velocity and the mean facet normal equal the
numpy expressions they replace (the masses' weighted sums, posture.mean_normal_z), with
held coordinates and after a rigid rotation; the C stepping's rows before and after a
chunk are the state's before and after it; and the locomotion envs' reward is the
centre of mass's advance."""

import math

import gymnasium as gym
import mujoco
import numpy as np
import pytest

import origami_mj.envs  # noqa: F401
from origami_mj.mjcf import build
from origami_mj.robots.posture import mean_normal_z
from origami_mj.simulation import LatticeSimulation
from origami_mj.simulation.body_state import BodyState
from origami_mj.simulation.world_states import addresses, gather, step_worlds

from helpers import driven_scene, sheet


def _reference(sim, masses, faces):
    x = sim.node_positions()
    v = sim.node_velocities()
    return masses @ x / masses.sum(), masses @ v / masses.sum(), mean_normal_z(x, faces)


def _check(built, sim, tol=1e-13):
    b = BodyState(built)
    row = b.of(sim.data.qpos[None], sim.data.qvel[None])[0]
    com, vel, up = _reference(sim, built.params.masses, built.pattern.faces)
    scale = np.abs(sim.node_positions()).max()
    assert np.allclose(row[b.COM], com, rtol=0, atol=tol * scale)
    assert np.allclose(row[b.VELOCITY], vel, rtol=0, atol=tol * max(1e-3, np.abs(vel).max()))
    assert row[b.UP] == pytest.approx(up, abs=1e-12)
    # the normal sum is twice the facets' area vector: its norm bounds twice their area
    x = sim.node_positions()
    f = built.pattern.faces
    area2 = np.linalg.norm(np.cross(x[f[:, 1]] - x[f[:, 0]], x[f[:, 2]] - x[f[:, 0]]), axis=1)
    assert np.linalg.norm(row[b.NORMAL]) <= area2.sum() * (1 + 1e-12)
    return row


def test_equals_numpy_with_held_coordinates_and_unequal_masses(rng):
    p = sheet(4, 5)
    scene = driven_scene(p, node_mass=rng.uniform(1e-3, 1e-2, p.n_nodes))
    built = build(p, scene)
    sim = LatticeSimulation(built)
    assert (built.node_qpos_address() < 0).any()  # the appendix's fixed axes
    sim.data.qpos[:] = rng.normal(0, 1e-3, sim.model.nq)
    sim.data.qvel[:] = rng.normal(0, 1e-2, sim.model.nv)
    _check(built, sim)


def test_a_rigid_rotation_turns_the_normal_and_flips_it_upside_down():
    env = gym.make("origami_mj/MiuraCrawler-v0").unwrapped
    env.reset(seed=0)
    r = env.robot
    b = env.step_body_state()
    x0 = r.sim.node_positions()
    adr = r.built.node_qpos_address()
    up0 = b.of(r.data.qpos[None])[0, b.UP]
    assert up0 == pytest.approx(mean_normal_z(x0, r.pattern.faces), abs=1e-12)
    for angle in (0.3, math.pi / 2, math.pi):
        c, s = math.cos(angle), math.sin(angle)
        rot = np.array([[1, 0, 0], [0, c, -s], [0, s, c]])  # about x, through the centre
        centre = x0.mean(axis=0)
        x = (x0 - centre) @ rot.T + centre + np.array([0.3, -0.2, 0.05])
        q = r.data.qpos.copy()
        q[adr[adr >= 0]] = (x - r.pattern.nodes)[adr >= 0]
        row = b.of(q[None])[0]
        assert row[b.UP] == pytest.approx(mean_normal_z(x, r.pattern.faces), abs=1e-12)
        # the crawler's mean normal is near +z: rotated about x its z goes as the cosine
        assert row[b.UP] == pytest.approx(up0 * c, abs=0.05)
    assert b.of(q[None])[0, b.UP] < -0.9  # upside down


def test_the_c_stepping_writes_the_state_before_and_after_each_chunk():
    envs = [gym.make("origami_mj/MiuraCrawler-v0").unwrapped for _ in range(3)]
    for i, e in enumerate(envs):
        e.reset(seed=i)
        for _ in range(3):
            e.step(e.action_space.sample())
    models = [e.robot.model for e in envs]
    datas = [e.robot.data for e in envs]
    b = envs[0].step_body_state()
    before = b.of(gather(datas, "qpos"), gather(datas, "qvel"))
    ctrl = np.repeat(gather(datas, "ctrl")[:, None], 4, axis=1)
    ok, out = step_worlds(None, addresses(models), addresses(datas), ctrl,
                          int(mujoco.mjtState.mjSTATE_CTRL), None, None, b)
    assert ok.all()
    after = b.of(gather(datas, "qpos"), gather(datas, "qvel"))
    assert np.array_equal(out["body"][:, 0], before)
    assert np.array_equal(out["body"][:, 1], after)
    assert not np.array_equal(before, after)


def test_the_forward_reward_is_the_centre_of_mass_advance_over_the_step():
    env = gym.make("origami_mj/MiuraCrawler-v0").unwrapped
    env.reset(seed=0)
    r = env.robot
    for _ in range(5):
        a = env.teacher_action()
        c0 = r.com()
        _, _, _, _, info = env.step(a)
        c1 = r.com()
        assert np.allclose(info["com"], c1, rtol=0, atol=1e-15)
        ax = env.travel_axis
        assert info["reward_forward"] == pytest.approx(
            env.forward_reward_weight * (c1[ax] - c0[ax]) / env.dt, rel=1e-9, abs=1e-12)
        assert info["com_speed"] == pytest.approx(np.linalg.norm(c1 - c0) / env.dt, rel=1e-9)


def test_bad_rows_are_refused():
    env = gym.make("origami_mj/MiuraCrawler-v0").unwrapped
    b = env.step_body_state()
    with pytest.raises(ValueError, match="qpos of shape"):
        b.of(np.zeros((2, b.nq + 1)))
    with pytest.raises(ValueError, match="2 qpos rows but 1 qvel rows"):
        b.of(np.zeros((2, b.nq)), np.zeros((1, b.nv)))
