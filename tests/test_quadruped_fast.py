"""The quadruped's lattice with hinges as re-linearised MuJoCo tendons (a speed lever's
prototype, origami_mj.robots.quadruped.tendon_model): it is the same mechanics as the plugin
lattice, and it walks on friction only."""

import math

import mujoco
import numpy as np
import pytest

from origami_mj.mechanics.lattice import dihedral_angles
from origami_mj.robots.quadruped import OrigamiQuadruped
from origami_mj.robots.quadruped.tendon_model import LinearizedHinges, teacher_trot


def test_tendon_hinge_is_the_dihedral_angle_at_renewal():
    # after a renewal each tendon's length minus its spring length is phi(x) - phi0(u):
    # the spring's energy is the hinge's K/2 (phi - phi0)^2 at that state
    r = OrigamiQuadruped()
    sim = LinearizedHinges(r, hinges="all", integrator="Euler")
    rng = np.random.default_rng(0)
    sim.data.qpos[:] = rng.normal(0.0, 2e-4, sim.model.nq)
    sim.data.ctrl[:] = rng.uniform(-1.0, 1.0, sim.model.nu)
    sim.relinearize()
    mujoco.mj_forward(sim.model, sim.data)
    nt = len(sim.quads)
    stretch = sim.data.ten_length[:nt] - sim.model.tendon_lengthspring[:nt, 0]
    phi = dihedral_angles(sim.positions(), sim.quads, reference=sim.rest)
    u = np.where(sim.channel >= 0, sim.data.ctrl[np.maximum(sim.channel, 0)], 0.0)
    phi0 = sim.rest + sim.weight * np.tanh(u)
    np.testing.assert_allclose(stretch, phi - phi0, atol=1e-12)
    assert np.abs(phi - phi0).max() > 0.1  # the actuated creases are away from rest


@pytest.fixture(scope="module")
def reference_trot():
    r = OrigamiQuadruped()
    r.reset()
    n = 100  # 1 s
    run, headings, _ = r._tracked_run(n, targets=r.targets(np.arange(n) * r.sample_period))
    return run.com[-1, 0] - run.com[0, 0], headings[-1] - headings[0]


def test_facet_tendons_reproduce_the_plugin_trot(reference_trot):
    # measured: 1 s teacher-forced trot, displacement within 2 % and heading within
    # 0.1 deg of the plugin lattice (3 s: -1.9 %, 0.06 deg); bound 5 % and 0.5 deg
    ref_disp, ref_heading = reference_trot
    assert ref_disp > 3e-3  # the reference walks (4.9 mm in the first second)
    sim = LinearizedHinges(OrigamiQuadruped(), hinges="facets", integrator="Euler")
    out = teacher_trot(sim, 1.0)
    assert out["displacement"] == pytest.approx(ref_disp, rel=0.05)
    assert abs(math.degrees(out["heading_change"] - ref_heading)) < 0.5
    assert out["body_min_height"] > 1e-3  # the body stays up


def test_facet_tendon_trot_needs_friction():
    # the frictionless control: the same gait on friction 0 does not move the centre of mass
    sim = LinearizedHinges(OrigamiQuadruped(friction=0.0), hinges="facets", integrator="Euler")
    out = teacher_trot(sim, 1.0)
    assert abs(out["displacement"]) < 1e-5
