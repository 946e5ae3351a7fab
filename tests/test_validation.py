"""Bad input gives a ValueError that names the parameter."""

import numpy as np
import pytest

from origami_mj.mjcf import ActuatedCreases, Scene, build
from origami_mj.simulation import LatticeSimulation, controls_from_function

from helpers import driven_scene, sheet


@pytest.mark.parametrize("kwargs,name", [
    (dict(node_mass=0.0), "node_mass"), (dict(node_mass=-1.0), "node_mass"),
    (dict(bar_ea=float("nan")), "bar_ea"), (dict(crease_k=-0.1), "crease_k"),
    (dict(facet_k=-1.0), "facet_k"), (dict(actuated_k=-1.0), "actuated_k"),
    (dict(damping_ratio=-0.2), "damping_ratio"), (dict(timestep=0.0), "timestep"),
    (dict(integrator="leapfrog"), "integrator"), (dict(bar_law="linear"), "bar_law"),
    (dict(hinge_law="x"), "hinge_law"), (dict(gravity=(0, 0)), "gravity"),
    (dict(node_mass=np.ones(3)), "node_mass"), (dict(crease_k=np.ones(3)), "crease_k"),
    (dict(fixed_axes={"w": [0]}), "fixed_axes"), (dict(fixed_axes={"x": [99]}), "fixed_axes"),
    (dict(sensors=[1000]), "sensors"), (dict(friction=-0.1), "friction"), (dict(node_radius=0.0), "node_radius"), (dict(contact_geometry="mesh"), "contact_geometry"), (dict(anchors=[1, 1]), "anchors"),
    (dict(friction_cone="round"), "friction_cone"),
])
def test_invalid_scene_parameters_name_themselves(kwargs, name):
    p = sheet(3, 3)
    with pytest.raises(ValueError, match=name):
        build(p, Scene(**kwargs))


def test_invalid_actuation_groups():
    p = sheet(5, 5)
    folds = p.groups["fold"]
    with pytest.raises(ValueError, match="weight"):
        build(p, Scene(actuation=[ActuatedCreases("a", folds[:2], 4.0)]))
    with pytest.raises(ValueError, match="shares creases"):
        build(p, Scene(actuation=[ActuatedCreases("a", folds[:2]), ActuatedCreases("b", folds[1:3])]))
    with pytest.raises(ValueError, match="used twice"):
        build(p, Scene(actuation=[ActuatedCreases("a", folds[:1]), ActuatedCreases("a", folds[2:3])]))
    with pytest.raises(ValueError, match="hinge outside"):
        build(p, Scene(actuation=[ActuatedCreases("a", [10_000])]))


def test_ctrl_shape_is_checked():
    p = sheet(3, 3)
    sim = LatticeSimulation(build(p, driven_scene(p)))
    with pytest.raises(ValueError, match="ctrl"):
        sim.set_ctrl([1.0, 2.0])


def test_function_controls_are_sampled_at_step_midpoints():
    u = controls_from_function(lambda t: t, 4, 0.1, t0=1.0)
    np.testing.assert_allclose(u[:, 0], [1.05, 1.15, 1.25, 1.35])


def test_presets_and_sampling():
    from origami_mj.mjcf import apply_preset
    s = apply_preset(Scene(), "fast")
    assert (s.integrator, s.timestep) == ("Euler", 4e-4)
    with pytest.raises(ValueError, match="preset"):
        apply_preset(Scene(), "ludicrous")
    with pytest.raises(ValueError, match="sampling"):
        controls_from_function(lambda t: t, 3, 0.1, sampling="end")
    np.testing.assert_allclose(controls_from_function(lambda t: t, 2, 0.1, sampling="start")[:, 0],
                               [0.0, 0.1])
