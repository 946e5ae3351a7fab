"""The plugin's per-step divergence watch: every path raises, naming time, crease and bar.

Regression for issue 18: the README's 9x9 scene with Euler past its stable step
(5e-4 s and 4.7e-4 s, stable ~0.44 ms) used to run to the end with no error (crease
excursion 13 rad, bar strain 9.2) because the strain was only sampled.
"""

import math

import mujoco
import numpy as np
import pytest

from origami_mj.mjcf import ActuatedCreases, Scene, build
from origami_mj.patterns import appendix_fixed_axes, miura_ori
from origami_mj.simulation import DivergenceError, LatticeSimulation, rollout_many

from helpers import driven_scene, sheet


def readme_sim(dt, integrator="Euler", **kw):
    pattern = miura_ori(9, 9, a=0.016, b=0.010, sector_angle=np.radians(50),
                        fold_angle=np.radians(60))
    inputs = np.random.default_rng(0).choice(pattern.groups["fold"], 17, replace=False)
    scene = Scene(fixed_axes=appendix_fixed_axes(pattern),
                  actuation=[ActuatedCreases("input", inputs, weight=0.5)],
                  sensors=pattern.groups["fold"], integrator=integrator, timestep=dt, **kw)
    return LatticeSimulation(build(pattern, scene))


def u(t):
    return np.sin(2 * np.pi * 5 * t)[:, None]


@pytest.mark.parametrize("dt", [5e-4, 4.7e-4])
def test_readme_scene_past_the_stable_step_raises_from_run_and_step(dt):
    sim = readme_sim(dt)
    start = sim.get_state()
    with pytest.raises(DivergenceError, match="worst crease hinge") as info:
        sim.run(controls=u, nstep=4000)
    err = info.value
    assert err.crease is not None and err.bar is not None
    assert 0 < err.time < 4000 * dt
    assert "bar strain" in err.reason
    nq = sim.model.nq
    np.testing.assert_array_equal(sim.get_state()[:1 + 2 * nq], start[:1 + 2 * nq])  # restored
    assert sim.divergence() is None
    # step() sees the same event at the same simulated time, whatever check_every is
    sim2 = readme_sim(dt)
    sim2.check_every = 1000
    with pytest.raises(DivergenceError) as info2:
        for k in range(4000):
            sim2.step(1, ctrl=[math.sin(2 * math.pi * 5 * k * dt)])
    assert info2.value.time == pytest.approx(err.time, abs=1e-12)
    assert np.all(np.isfinite(sim2.data.qpos))


def test_stable_step_keeps_a_healthy_record_with_running_maxima():
    sim = readme_sim(4e-4)
    sim.run(controls=u, nstep=2000)
    h = sim.health()
    assert h["status"] == 0
    # the actuated sheet strains its bars by about 1 % and turns creases by a few tenths
    assert 1e-3 < h["max_strain"] < 0.05
    assert 0.05 < h["max_excursion"] < 1.0
    sim.reset()
    assert sim.health()["max_strain"] < 1e-12 and sim.health()["status"] == 0


def test_a_single_bad_step_is_caught_with_sparse_checks():
    """One bar stretched by 30 % for one step is seen, even with check_every = 500."""
    p = sheet(5, 5)
    sim = LatticeSimulation(build(p, driven_scene(p)), check_every=500)
    x = sim.node_positions()
    x[p.bars[7, 1]] += 0.3 * (x[p.bars[7, 1]] - x[p.bars[7, 0]])
    sim.set_node_positions(x)  # mj_forward evaluates it: the watch trips here
    assert sim.divergence() is not None and sim.divergence().bar in (
        set(np.flatnonzero((p.bars == p.bars[7, 1]).any(axis=1))))
    with pytest.raises(DivergenceError, match="bar strain"):
        sim.step(400)


def test_bounds_are_configurable_and_nan_bounds_are_refused():
    sim = readme_sim(5e-4, max_strain=math.inf, max_excursion=math.inf)
    sim.run(controls=u, nstep=400)  # no bound: the blow-up is only recorded
    assert sim.health()["max_strain"] > 1.0
    with pytest.raises(ValueError, match="max_strain"):
        readme_sim(4e-4, max_strain=float("nan"))
    p = sheet(3, 3)
    with pytest.raises(ValueError, match="max_excursion"):
        LatticeSimulation(build(p, driven_scene(p)), max_excursion=float("nan"))
    with pytest.raises(ValueError, match="max_strain"):
        LatticeSimulation(build(p, driven_scene(p)), max_strain=0)
    # a tight excursion bound trips on the crease that turns most
    tight = LatticeSimulation(build(p, driven_scene(p)), max_excursion=0.05)
    with pytest.raises(DivergenceError, match="crease excursion") as info:
        tight.step(2000, ctrl=[3.0])
    assert info.value.reason.startswith("crease excursion")
    assert p.hinge_kind[info.value.crease] == 0  # a driven fold crease, not a stiff facet


def test_batch_rows_name_time_and_crease():
    p = sheet(5, 5)
    good = build(p, driven_scene(p, timestep=2.5e-4, integrator="Euler")).model
    bad = build(p, driven_scene(p, timestep=2.5e-4, integrator="Euler",
                                bar_ea=1000.0, node_mass=0.001)).model
    ctrl = np.ones((3, 600, 1))
    rollout_many([good, good, good], ctrl)
    with pytest.raises(DivergenceError, match=r"batch rows \[1\]") as info:
        rollout_many([good, bad, good], ctrl)
    assert info.value.crease is not None and info.value.time > 0


def test_non_finite_input_is_refused_before_stepping():
    p = sheet(3, 3)
    sim = LatticeSimulation(build(p, driven_scene(p)))
    with pytest.raises(ValueError, match="ctrl"):
        sim.step(1, ctrl=[float("nan")])
    # NaN written straight into MuJoCo's data is caught by the watch on the next step
    sim.data.ctrl[0] = np.nan
    with pytest.raises(DivergenceError, match="non-finite"):
        sim.step(5)
    assert mujoco.mj_stateSize(sim.model, mujoco.mjtState.mjSTATE_PLUGIN) == 3 * p.n_hinges + 8


def test_brief_names_cause_time_worst_crease_bar_and_strain():
    from origami_mj.simulation.divergence import Trip, brief

    trip = Trip(reason="bar strain past max_strain", time=0.0125, crease=7, bar=3,
                strain=0.61, excursion=0.2)
    assert brief(trip, "sheet") == (
        "bar strain past max_strain at t = 0.0125 s (worst crease 7, worst bar 3, strain "
        "+0.61): the sheet blew up; reduce the timestep")
