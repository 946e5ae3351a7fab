"""The compiled model contains only the effects a scene names."""

import mujoco
import numpy as np

from origami_mj.mjcf import ActuatedCreases, Scene, build
from origami_mj.simulation import LatticeSimulation

from helpers import sheet

D = mujoco.mjtDisableBit


def test_a_bare_scene_compiles_nothing_extra():
    p = sheet(5, 5)
    m = build(p, Scene(damping_ratio=0.0, draw_facets=False)).model
    assert m.ngeom == 0 and m.nflex == 0 and m.ntendon == 0 and m.neq == 0
    assert m.nu == 0 and m.nsensor == 0
    np.testing.assert_array_equal(m.opt.gravity, 0.0)
    for flag in (D.mjDSBL_CONTACT, D.mjDSBL_CONSTRAINT, D.mjDSBL_GRAVITY, D.mjDSBL_SENSOR,
                 D.mjDSBL_ACTUATION, D.mjDSBL_AUTORESET):
        assert m.opt.disableflags & flag, flag
    assert m.nv == 3 * p.n_nodes


def test_fixed_axes_are_missing_joints():
    p = sheet(5, 5)
    fixed = {"x": [0, 1], "z": [0, 2, 3]}
    m = build(p, Scene(fixed_axes=fixed, draw_facets=False)).model
    assert m.nv == 3 * p.n_nodes - 5 and m.neq == 0


def test_named_effects_are_compiled():
    p = sheet(5, 5)
    act = ActuatedCreases("in", p.groups["fold"][:3])
    m = build(p, Scene(gravity=(0, 0, -9.81), contact=True, actuation=[act],
                       sensors=p.groups["fold"])).model
    assert m.ngeom == 1 and m.nflex == 1 and m.nu == 1
    assert m.nsensordata == len(p.groups["fold"])
    assert not m.opt.disableflags & D.mjDSBL_CONTACT
    assert not m.opt.disableflags & D.mjDSBL_GRAVITY
    assert m.actuator_gainprm[0, 0] == 0.0  # a control channel, not a force


def test_ground_contact_holds_a_falling_sheet():
    p = sheet(5, 5)
    ground = p.nodes[:, 2].min() - 0.005
    scenes = {c: Scene(gravity=(0, 0, -9.81), contact=c, ground_height=ground, timestep=2.5e-4)
              for c in (True, False)}
    lowest = {}
    for c, scene in scenes.items():
        sim = LatticeSimulation(build(p, scene))
        sim.step(2000)  # 0.5 s: free fall alone would take it 1.2 m down
        lowest[c] = sim.node_positions()[:, 2].min()
    assert ground - 2e-3 < lowest[True] < ground + 1e-3
    assert lowest[False] < ground - 0.5


def test_ground_robot_scenes_compile_only_their_effects():
    """Point contact: a sphere per vertex and the plane, no flex; anchors are the only
    equalities, compiled inactive; no ground means no geoms, no equalities, contact off."""
    from origami_mj.robots.miura_crawler.robot import MiuraCrawler

    r = MiuraCrawler()
    m, d = r.model, r.data
    n = r.pattern.n_nodes
    assert m.nflex == 0 and m.ngeom == n + 1 and m.neq == len(r.anchors.nodes)
    assert not np.any(d.eq_active) and not np.any(m.eq_active0)
    assert not m.opt.disableflags & D.mjDSBL_EQUALITY
    assert not m.opt.disableflags & D.mjDSBL_CONTACT
    # vertices collide with the ground only, never with each other
    feet = [m.geom(f"foot{a}").id for a in range(n)]
    assert np.all(m.geom_conaffinity[feet] == 0)
    bare = MiuraCrawler(contact=False)
    mb = bare.model
    assert mb.ngeom == 0 and mb.neq == 0 and mb.opt.disableflags & D.mjDSBL_CONTACT
    assert mb.opt.disableflags & D.mjDSBL_EQUALITY
    free = MiuraCrawler(anchors=False)
    assert free.model.neq == 0 and free.model.opt.disableflags & D.mjDSBL_EQUALITY


def test_frictionless_ground_is_condim_1():
    from origami_mj.robots.miura_crawler.robot import MiuraCrawler

    m = MiuraCrawler(friction=0.0, anchors=False).model
    assert np.all(m.geom_condim[[m.geom(f"foot{a}").id for a in range(3)]] == 1)


def test_the_friction_cone_is_mujocos_pyramid_unless_elliptic_is_asked_for():
    from origami_mj.robots.miura_crawler.robot import MiuraCrawler

    assert MiuraCrawler().model.opt.cone == mujoco.mjtCone.mjCONE_PYRAMIDAL
    m = MiuraCrawler(friction_cone="elliptic").model
    assert m.opt.cone == mujoco.mjtCone.mjCONE_ELLIPTIC
