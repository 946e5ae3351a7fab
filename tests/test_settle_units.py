"""Static settle against the long dynamic settle; the appendix-to-SI unit map."""

import numpy as np
import pytest

from origami_mj.mjcf import Scene, build
from origami_mj.patterns import appendix_fixed_axes, miura_ori
from origami_mj.reservoir.sheet import baseline_pattern
from origami_mj.simulation import LatticeSimulation, dynamic_settle, rest_pattern, settle
from origami_mj.units import MM, appendix_miura_geometry, appendix_scene_kwargs, appendix_to_si


def gravity_scene(p, **kw):
    return Scene(fixed_axes=appendix_fixed_axes(p), gravity=(0.0, 0.0, -9.81),
                 draw_facets=False, **kw)


def test_static_settle_equals_long_dynamic_settle():
    p = baseline_pattern()
    scene = gravity_scene(p)
    eq = settle(p, scene)
    assert eq.converged and eq.residual < 1e-10
    sag = np.abs(eq.nodes - p.nodes).max()
    assert sag > 1e-4  # it does sag under Table 5.1 in SI (about 1.6 mm)
    x_dyn = dynamic_settle(p, scene, duration=5.0)
    assert np.abs(x_dyn - eq.nodes).max() < 1e-9 * 1e3 * sag


def test_settled_shape_as_rest_state_is_stress_free():
    # Appendix C.1: settle under gravity, then take the settled shape as the new rest
    # state for the runs that follow, which have no gravity term (myode)
    p = miura_ori(5, 5)
    scene = gravity_scene(p)
    settled = rest_pattern(p, settle(p, scene).nodes)
    sim = LatticeSimulation(build(settled, scene.replace(gravity=None)))
    start = sim.node_positions()
    np.testing.assert_allclose(sim.crease_angles(), settled.fold_angles(), atol=1e-15)
    sim.step(2000)
    assert np.abs(sim.node_positions() - start).max() < 1e-12


def test_appendix_numbers_and_their_si_map_give_identical_dynamics():
    geo = appendix_miura_geometry()
    p_si = miura_ori(5, 5, **geo)
    # the appendix's raw numbers (mm lengths read as plain numbers)
    p_raw = miura_ori(5, 5, a=geo["a"] / MM, b=geo["b"] / MM,
                      sector_angle=geo["sector_angle"], fold_angle=geo["fold_angle"])
    raw = dict(node_mass=0.01, bar_ea=100.0, crease_k=0.2525, facet_k=10.0, actuated_k=1.0,
               damping_ratio=0.2, gravity=(0.0, 0.0, -9.81), hinge_law="current")
    si = appendix_scene_kwargs(crease_k=0.2525)
    sims = []
    for p, kw, dt in ((p_raw, raw, 5e-4), (p_si, si, 5e-4)):
        scene = Scene(fixed_axes=appendix_fixed_axes(p), draw_facets=False, timestep=dt, **kw)
        sim = LatticeSimulation(build(p, scene))
        sim.step(400)
        sims.append(sim)
    np.testing.assert_allclose(sims[1].crease_angles(), sims[0].crease_angles(), atol=1e-12)
    np.testing.assert_allclose(sims[1].node_positions(), MM * sims[0].node_positions(),
                               rtol=1e-9, atol=1e-15)


def test_appendix_gravity_is_a_thousandth_of_earths():
    assert appendix_to_si(length=10.0)["length"] == pytest.approx(0.010)
    assert appendix_to_si()["gravity"] == pytest.approx(-9.81e-3)
    # Octave: the lowest node fell 0.195 mm in 0.2 s (free fall at 9.81 mm/s^2: 0.196 mm)
    geo = appendix_miura_geometry()
    p = miura_ori(9, 9, **geo)
    scene = Scene(fixed_axes=appendix_fixed_axes(p), draw_facets=False, timestep=5e-4,
                  **appendix_scene_kwargs())
    sim = LatticeSimulation(build(p, scene))
    sim.step(400)
    drop = np.max(p.nodes[:, 2] - sim.node_positions()[:, 2])
    assert drop == pytest.approx(0.5 * 9.81e-3 * 0.2 ** 2, rel=0.03)
    assert drop == pytest.approx(0.195 * MM, rel=0.03)


def test_settle_remembers_its_result_by_content_and_returns_copies():
    """A vector env settles the same sheet once per world: the second call is the first
    one's result (same numbers, no Newton solve), each call gets its own node array, and
    a sheet differing in one number is solved anew."""
    import importlib

    settle_mod = importlib.import_module("origami_mj.simulation.settle")

    p = miura_ori(3, 3)
    scene = Scene(gravity=(0.0, 0.0, -9.81), fixed_axes=appendix_fixed_axes(p))
    calls = []
    real = settle_mod._settle
    settle_mod._SETTLED.clear()
    try:
        settle_mod._settle = lambda *a: calls.append(1) or real(*a)
        a = settle(p, scene)
        a.nodes[:] = 0.0  # a caller changing its copy
        b = settle(p, scene)
        assert len(calls) == 1
        assert np.array_equal(b.nodes, real(p, scene, 1e-10).nodes)
        settle(p, scene.replace(gravity=(0.0, 0.0, -9.0)))
        assert len(calls) == 2
    finally:
        settle_mod._settle = real
