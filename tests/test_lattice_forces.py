"""The plugin's forces against the numpy reference, and both against energy gradients."""

import mujoco
import numpy as np
import pytest

from origami_mj.mechanics.lattice import dihedral_angles, dihedral_gradients
from origami_mj.mjcf import build
from origami_mj.simulation import LatticeSimulation

from helpers import driven_scene, sheet


def perturbed(pattern, rng, scale=3e-4):
    return pattern.nodes + rng.normal(0, scale, pattern.nodes.shape)


def test_dihedral_gradient_matches_central_differences(rng):
    p = sheet(5, 5)
    x = perturbed(p, rng)
    g = dihedral_gradients(x, p.hinges)
    h = 1e-7
    for hinge in rng.choice(p.n_hinges, 12, replace=False):
        nodes = p.hinges[hinge]
        for c in range(4):
            for ax in range(3):
                xp, xm = x.copy(), x.copy()
                xp[nodes[c], ax] += h
                xm[nodes[c], ax] -= h
                fd = (dihedral_angles(xp, p.hinges[[hinge]])[0]
                      - dihedral_angles(xm, p.hinges[[hinge]])[0]) / (2 * h)
                assert g[hinge, c, ax] == pytest.approx(fd, rel=1e-6, abs=1e-4)


@pytest.mark.parametrize("bar_law", ["current", "rest"])
def test_forces_are_minus_the_energy_gradient(rng, bar_law):
    p = sheet(5, 5)
    scene = driven_scene(p, bar_law=bar_law, damping_ratio=0.0, gravity=(0.0, 0.0, -9.81))
    lattice = build(p, scene).lattice_model()
    x = perturbed(p, rng)
    rest = lattice.hinge_rest + rng.normal(0, 0.05, p.n_hinges)
    f = lattice.forces(x, rest_angles=rest)
    h = 1e-8
    for node in rng.choice(p.n_nodes, 10, replace=False):
        for ax in range(3):
            xp, xm = x.copy(), x.copy()
            xp[node, ax] += h
            xm[node, ax] -= h
            fd = -(lattice.energy(xp, rest)["total"] - lattice.energy(xm, rest)["total"]) / (2 * h)
            assert f[node, ax] == pytest.approx(fd, rel=1e-5, abs=1e-7)


def _plugin_forces(built, x, v, ctrl):
    m = built.model
    d = mujoco.MjData(m)
    adr = built.node_qpos_address()
    free = adr >= 0
    d.qpos[adr[free]] = (x - built.pattern.nodes)[free]
    d.qvel[adr[free]] = v[free]
    d.ctrl[:] = ctrl
    mujoco.mj_forward(m, d)
    return d.qfrc_passive.copy(), adr, free, d


@pytest.mark.parametrize("bar_law,hinge_law,zeta,shape", [
    ("current", "rest", 0.2, (7, 5)), ("rest", "rest", 0.0, (7, 5)),
    ("current", "current", 0.5, (7, 5)),
    ("current", "rest", 0.2, (3, 4))])  # 13 hinges: the pairwise pass's odd last hinge
def test_plugin_equals_numpy_reference(rng, bar_law, hinge_law, zeta, shape):
    p = sheet(*shape)
    assert shape != (3, 4) or p.n_hinges % 2 == 1
    scene = driven_scene(p, bar_law=bar_law, hinge_law=hinge_law, damping_ratio=zeta,
                         weight=0.7)
    built = build(p, scene)
    x = perturbed(p, rng)
    v = rng.normal(0, 0.05, x.shape)
    ctrl = np.array([0.8])
    qfrc, adr, free, _ = _plugin_forces(built, x, v, ctrl)
    x[~free], v[~free] = p.nodes[~free], 0.0  # fixed coordinates stay put in the model
    params = built.params
    rest = params.hinge_rest.copy()
    act = params.hinge_channel >= 0
    rest[act] += params.hinge_weight[act] * np.tanh(ctrl[0])
    f = built.lattice_model().forces(x, v, rest_angles=rest)
    expected = np.zeros(built.model.nv)
    expected[adr[free]] = f[free]
    np.testing.assert_allclose(qfrc, expected, rtol=1e-10, atol=1e-12 * np.abs(f).max())


def test_plugin_forces_vanish_at_rest():
    p = sheet(9, 9)
    built = build(p, driven_scene(p))
    d = mujoco.MjData(built.model)
    mujoco.mj_forward(built.model, d)
    assert np.abs(d.qfrc_passive).max() < 1e-13


def test_sensor_data_are_crease_angles(rng):
    p = sheet(5, 5)
    sensors = p.groups["fold"][::2]
    built = build(p, driven_scene(p, sensors=sensors))
    sim = LatticeSimulation(built)
    sim.set_node_positions(perturbed(p, rng))
    np.testing.assert_allclose(sim.data.sensordata, sim.crease_angles()[sensors], atol=1e-14)
    assert built.model.nsensordata == len(sensors)


def test_copied_data_keep_their_own_plugin_data(rng):
    p = sheet(5, 5)
    built = build(p, driven_scene(p))
    m = built.model
    d = mujoco.MjData(m)
    d.qvel[:] = rng.normal(0, 0.01, m.nv)
    mujoco.mj_step(m, d, 10)
    d2 = d.__copy__()
    mujoco.mj_step(m, d, 20)
    mujoco.mj_step(m, d2, 20)
    np.testing.assert_array_equal(d.qpos, d2.qpos)
    del d2  # destroying the copy must not free the original's buffers
    mujoco.mj_step(m, d, 5)
    assert np.all(np.isfinite(d.qpos))


def test_plugin_hinge_forces_are_minus_the_hinge_energy_gradient(rng):
    """The plugin's hinge forces against central differences of Eq. 5.4's energy.

    The plugin's total minus the (numpy) bar forces leaves its hinge forces."""
    p = sheet(5, 5)
    scene = driven_scene(p, damping_ratio=0.0, weight=0.6)
    built = build(p, scene)
    x = perturbed(p, rng)
    ctrl = np.array([0.7])
    qfrc, adr, free, data = _plugin_forces(built, x, np.zeros_like(x), ctrl)
    x[~free] = p.nodes[~free]
    params = built.params
    lattice = built.lattice_model()
    rest = params.hinge_rest.copy()
    act = params.hinge_channel >= 0
    rest[act] += params.hinge_weight[act] * np.tanh(ctrl[0])
    # the bar part of the plugin's force, from the numpy bar law alone
    f_bars = lattice.forces(x, rest_angles=rest) - _hinge_only_forces(lattice, x, rest)
    bar_qfrc = np.zeros_like(qfrc)
    bar_qfrc[adr[free]] = f_bars[free]
    hinge_qfrc = qfrc - bar_qfrc

    def hinge_energy(xx):
        phi = dihedral_angles(xx, p.hinges, params.hinge_rest)
        return 0.5 * np.sum(params.hinge_k * params.hinge_l0 * (phi - rest) ** 2)

    h = 1e-8
    dofs = [(a, c) for a in range(p.n_nodes) for c in range(3) if adr[a, c] >= 0]
    for k in rng.choice(len(dofs), 25, replace=False):
        a, c = dofs[k]
        xp, xm = x.copy(), x.copy()
        xp[a, c] += h
        xm[a, c] -= h
        fd = -(hinge_energy(xp) - hinge_energy(xm)) / (2 * h)
        assert hinge_qfrc[adr[a, c]] == pytest.approx(fd, rel=1e-5, abs=1e-8)


def _hinge_only_forces(lattice, x, rest):
    g = dihedral_gradients(x, lattice.hinges)
    phi = dihedral_angles(x, lattice.hinges, rest)
    moment = -lattice.hinge_stiffness(x) * (phi - rest)
    f = np.zeros_like(x)
    for c in range(4):
        np.add.at(f, lattice.hinges[:, c], moment[:, None] * g[:, c])
    return f


@pytest.mark.parametrize("law", ["mean", "node"])
def test_damping_laws_with_unequal_masses(rng, law):
    """C.1's per-node-mass damping ('node') in the plugin equals the numpy reference and
    is not equal and opposite (net force on a rigidly still sheet with relative motion);
    the 'mean' law's damping forces sum to zero. Equal masses: both laws agree."""
    p = sheet(5, 5)
    masses = rng.uniform(0.001, 0.050, p.n_nodes)
    scene = driven_scene(p, fixed_axes={}, node_mass=masses, damping_law=law, bar_ea=100.0)
    built = build(p, scene)
    x, v = p.nodes.copy(), rng.normal(0, 0.05, p.nodes.shape)  # at rest shape: damping only
    qfrc, adr, free, _ = _plugin_forces(built, x, v, np.zeros(1))
    f = built.lattice_model().forces(x, v)
    np.testing.assert_allclose(qfrc[adr[free]], f[free], rtol=1e-10,
                               atol=1e-12 * np.abs(f).max())
    net = np.abs(f.sum(axis=0)).max()
    if law == "mean":
        assert net < 1e-12 * np.abs(f).max()
    else:
        assert net > 1e-3 * np.abs(f).max()
    same = build(p, scene.replace(node_mass=0.007))
    f_equal = same.lattice_model().forces(x, v)
    ref = build(p, scene.replace(node_mass=0.007, damping_law="mean")).lattice_model()
    np.testing.assert_array_equal(f_equal, ref.forces(x, v))
