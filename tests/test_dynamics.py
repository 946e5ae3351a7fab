"""Dynamics of the plugin model: rest state, energy, convergence order, symmetry."""

import math

import mujoco
import numpy as np
import pytest

from origami_mj.mjcf import ActuatedCreases, Scene, build
from origami_mj.simulation import LatticeSimulation

from helpers import driven_scene, sheet


def test_folded_sheet_keeps_its_rest_shape():
    p = sheet(9, 9)
    scene = driven_scene(p, gravity=None, sensors=p.groups["fold"])
    sim = LatticeSimulation(build(p, scene))
    rest = sim.crease_angles()
    rec = sim.run(nstep=int(1.0 / scene.timestep))
    assert np.abs(rec.crease_angles - rest[p.groups["fold"]]).max() < 1e-9
    assert np.abs(sim.crease_angles() - rest).max() < 1e-9


def kicked(p, integrator, dt, zeta=0.0, ctrl=0.0, seed=3):
    scene = driven_scene(p, integrator=integrator, timestep=dt, damping_ratio=zeta)
    sim = LatticeSimulation(build(p, scene))
    v = np.random.default_rng(seed).normal(0, 0.02, sim.model.nv)
    sim.data.qvel[:] = v
    sim.set_ctrl([ctrl])
    mujoco.mj_forward(sim.model, sim.data)
    return sim


def test_undamped_energy_is_conserved_by_rk4():
    # RK4 damps modes with omega dt near 1 (the kick excites the ~4000 rad/s bar modes),
    # so conservation is checked well inside its accurate range: omega dt ~ 0.1
    p = sheet(5, 5)
    sim = kicked(p, "RK4", 2.5e-5)
    e0 = sim.energy()["total"]
    worst = 0.0
    for _ in range(20):
        sim.step(500)
        worst = max(worst, abs(sim.energy()["total"] - e0) / e0)
    assert worst < 1e-4


def test_undamped_energy_stays_bounded_with_euler():
    p = sheet(5, 5)
    sim = kicked(p, "Euler", 1e-4)
    e0 = sim.energy()["total"]
    energies = []
    for _ in range(40):
        sim.step(250)
        energies.append(sim.energy()["total"])
    assert max(abs(e - e0) for e in energies) / e0 < 0.05


def test_damping_only_dissipates():
    p = sheet(5, 5)
    sim = kicked(p, "RK4", 2.5e-4, zeta=0.2)
    e = [sim.energy()["total"]]
    for _ in range(40):
        sim.step(20)
        e.append(sim.energy()["total"])
    assert np.all(np.diff(e) <= 1e-12 * e[0])
    assert e[-1] < 0.5 * e[0]


def bent_sheet_angles(p, integrator, dt, T=0.05):
    """Crease angles after releasing a smoothly bent sheet (damped, no input)."""
    scene = driven_scene(p, integrator=integrator, timestep=dt, damping_ratio=0.2)
    sim = LatticeSimulation(build(p, scene))
    x = p.nodes.copy()
    x[:, 2] += 1e-3 * (x[:, 0] / x[:, 0].max()) ** 2
    sim.set_node_positions(x)
    sim.step(int(round(T / dt)))
    return sim.crease_angles()


@pytest.mark.parametrize("integrator,order,dts", [
    ("RK4", 4, (4e-4, 2e-4, 1e-4)), ("Euler", 1, (1e-4, 5e-5, 2.5e-5))])
def test_error_shrinks_at_the_integrators_order(integrator, order, dts):
    p = sheet(5, 5)
    ref = bent_sheet_angles(p, "RK4", 6.25e-6)
    errs = [np.abs(bent_sheet_angles(p, integrator, dt) - ref).max() for dt in dts]
    rates = [math.log2(errs[i] / errs[i + 1]) for i in range(len(errs) - 1)]
    assert all(abs(r - order) < 0.25 for r in rates), (errs, rates)


def _mirror_maps(p, n):
    order = {tuple(np.round(x, 12)) for x in p.nodes}
    xmax = p.nodes[:, 0].max()
    node_map = np.empty(p.n_nodes, dtype=int)
    for i, x in enumerate(p.nodes):
        target = np.array([xmax - x[0], x[1], x[2]])
        node_map[i] = int(np.argmin(np.linalg.norm(p.nodes - target, axis=1)))
        assert np.linalg.norm(p.nodes[node_map[i]] - target) < 1e-12
    bar_of = {frozenset(b): k for k, b in enumerate(p.bars.tolist())}
    hinge_of_bar = {int(b): h for h, b in enumerate(p.hinge_bar)}
    hinge_map = np.array([hinge_of_bar[bar_of[frozenset(node_map[p.bars[b]].tolist())]]
                          for b in p.hinge_bar])
    assert order  # sanity
    return node_map, hinge_map


def test_symmetric_sheet_under_symmetric_load_stays_symmetric():
    p = sheet(9, 5)
    node_map, hinge_map = _mirror_maps(p, 9)
    rng = np.random.default_rng(5)
    half = rng.choice(p.groups["fold"], 6, replace=False)
    act = np.unique(np.concatenate([half, hinge_map[half]]))
    scene = Scene(actuation=[ActuatedCreases("input", act, 0.5)], draw_facets=False,
                  gravity=(0.0, 0.0, -9.81), timestep=2.5e-4)
    sim = LatticeSimulation(build(p, scene))
    xmax = p.nodes[:, 0].max()
    for k in range(10):
        sim.step(100, ctrl=[2.0 * math.sin(2 * math.pi * 5 * sim.time)])
        x = sim.node_positions()
        mirrored = x[node_map] * [-1, 1, 1] + [xmax, 0, 0]
        assert np.abs(mirrored - x).max() < 1e-10
    phi = sim.crease_angles()
    assert np.abs(phi[hinge_map] - phi).max() < 1e-8
    assert np.abs(phi - build(p, scene).params.hinge_rest).max() > 0.05  # it did move
