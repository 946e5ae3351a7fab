"""Hard cases stay finite and correct; a step past stability fails loudly."""

import math

import numpy as np
import pytest

from origami_mj.mjcf import build
from origami_mj.simulation import DivergenceError, LatticeSimulation, numerical_warnings

from helpers import driven_scene, sheet


def drive(p, scene, T, freq=5.0, amp=2.0):
    sim = LatticeSimulation(build(p, scene))
    dt = scene.timestep
    t = np.arange(int(round(T / dt))) * dt
    rec = sim.run(amp * np.sin(2 * np.pi * freq * t)[:, None])
    return sim, rec


def agree_with_finer_step(p, scene, T, tol, **kw):
    sim, rec = drive(p, scene, T, **kw)
    fine, _ = drive(p, scene.replace(timestep=scene.timestep / 4), T, **kw)
    assert np.all(np.isfinite(rec.crease_angles))
    err = np.abs(sim.crease_angles() - fine.crease_angles()).max()
    assert err < tol, err
    return sim, rec


@pytest.mark.parametrize("fold_deg", [2.0, 88.0])
def test_nearly_flat_and_nearly_folded_sheets_under_actuation(fold_deg):
    p = sheet(7, 7, fold_deg=fold_deg)
    scene = driven_scene(p, weight=0.3, timestep=2.5e-4)
    sim, rec = agree_with_finer_step(p, scene, 0.4, tol=1e-3)
    e = sim.energy()
    assert np.isfinite(e["total"]) and e["total"] < 1.0
    assert numerical_warnings(sim.data) == []


def test_large_actuation_weight_stays_finite_and_converged():
    """Weight 1.5 rad on the input creases, driven at +-2: rest angles swing +-3 rad at
    5 Hz; still no MuJoCo warning, bounded energy, and the 4x finer step
    agrees to 5e-3 rad."""
    p = sheet(5, 5, fold_deg=60.0)
    scene = driven_scene(p, weight=1.5, timestep=2.5e-4)
    sim, rec = agree_with_finer_step(p, scene, 0.4, tol=5e-3)
    assert numerical_warnings(sim.data) == []
    assert np.isfinite(sim.energy()["total"]) and sim.energy()["total"] < 1.0


def test_creases_driven_through_zero_and_two_pi_stay_continuous():
    # at 88 deg the zig-zag creases sit 4 deg from the 0 / 2 pi cut; weight 0.3 rad
    # drives their rest angles across it
    p = sheet(5, 5, fold_deg=88.0)
    phi0 = p.fold_angles()
    near_cut = np.flatnonzero(np.minimum(phi0, 2 * math.pi - phi0) < math.radians(5))
    assert len(near_cut) > 0
    from origami_mj.mjcf import ActuatedCreases
    scene = driven_scene(p, timestep=1e-4).replace(
        actuation=[ActuatedCreases("cut", near_cut, 0.3 * np.sign(phi0[near_cut] - math.pi))])
    sim = LatticeSimulation(build(p, scene))
    sim.step(3000, ctrl=[3.0])  # tanh(3) ~ 1: the rest angles move 0.3 rad past the cut
    phi = sim.crease_angles()[near_cut]
    assert np.all((phi < 0) | (phi > 2 * math.pi)), "creases should have crossed the cut"
    # measured continuously, the strain is a fraction of a radian; a wrapped angle would
    # put these creases 2 pi from their rest angles and the hinge energy would explode
    assert np.abs(phi - sim.rest_angles()[near_cut]).max() < 0.3
    one_wrapped = 0.5 * scene.actuated_k * p.bar_lengths().min() * (2 * math.pi) ** 2
    assert sim.energy()["hinges"] < 0.1 * one_wrapped
    # a finer step agrees
    fine = LatticeSimulation(build(p, scene.replace(timestep=2.5e-5)))
    fine.step(12000, ctrl=[3.0])
    assert np.abs(fine.crease_angles() - sim.crease_angles()).max() < 1e-4


def test_stiff_bars_light_nodes_at_their_stable_step():
    p = sheet(5, 5)
    scene = driven_scene(p, bar_ea=1000.0, node_mass=0.001, timestep=5e-5)
    agree_with_finer_step(p, scene, 0.1, tol=1e-3)


@pytest.mark.parametrize("integrator,dt", [("RK4", 2e-3), ("Euler", 1.5e-3)])
def test_past_the_stable_step_fails_loudly(integrator, dt):
    p = sheet(5, 5)
    scene = driven_scene(p, bar_ea=1000.0, node_mass=0.001, timestep=dt, integrator=integrator)
    sim = LatticeSimulation(build(p, scene))
    with pytest.raises(DivergenceError, match="diverged") as info:
        sim.step(2000, ctrl=[1.0])
    assert "reduce it" in str(info.value)
    assert info.value.crease is not None
    assert np.all(np.isfinite(sim.data.qpos))  # restored to the last good state
    with pytest.raises(DivergenceError):
        sim.reset()
        sim.run(np.ones((2000, 1)))


def test_kresling_snap_through_at_fast_actuation_agrees_with_a_finer_step():
    from origami_mj.robots.kresling_crawler.model import KreslingModuleSpec
    from origami_mj.robots.kresling_crawler.robot import KreslingCrawler, gait_analysis

    runs = {}
    for dt in (2e-4, 5e-5):
        c = KreslingCrawler(KreslingModuleSpec(timestep=dt), cycle_period=0.8)
        rec = c.run(cycles=2, record_every=int(round(1e-3 / dt)))
        assert np.all(np.isfinite(rec.lengths))
        runs[dt] = rec
    a, b = runs[2e-4], runs[5e-5]
    n = min(len(a.time), len(b.time))
    assert np.abs(a.lengths[:n] - b.lengths[:n]).max() < 1e-3  # m, through the snaps
    # at 0.8 s per cycle the command is nearly as fast as a snap: detect at 2x its rate
    g = gait_analysis(a, jump_rate=2.0)
    assert len(g["snap_throughs"]) >= 3
    assert all(gait > 0.02 for gait in g["gait_lengths"])


def test_long_crawler_run_stays_periodic():
    from origami_mj.robots.kresling_crawler.robot import KreslingCrawler, gait_analysis

    g = gait_analysis(KreslingCrawler().run(cycles=6))
    gaits = np.array(g["gait_lengths"])
    assert len(gaits) == 6 and np.all(gaits > 0.02)
    assert np.ptp(gaits[1:]) < 0.002  # m: the limit cycle repeats


@pytest.mark.slow
def test_kresling_crawler_hundred_cycles_at_the_fast_preset_stays_on_its_limit_cycle():
    """A long run (100 cycles, 400 s) at the fast preset: no warning, no drift, and the
    gait agrees with the balanced (4x finer) step."""
    from origami_mj.robots.kresling_crawler.robot import KreslingCrawler, gait_analysis

    rec = KreslingCrawler(preset="fast").run(cycles=100)  # raises DivergenceError on trouble
    g = gait_analysis(rec)
    gaits = np.array(g["gait_lengths"])
    assert len(gaits) == 100 and np.all(np.isfinite(rec.qpos))
    assert np.ptp(gaits[2:]) < 1e-4  # m: cycle after cycle the same, no drift
    # speeds stay physical: nothing faster than the snap-throughs (~1 m/s)
    v = np.abs(np.diff(rec.lengths, axis=0)) / np.diff(rec.time)[:, None]
    assert v.max() < 2.0
    fine = gait_analysis(KreslingCrawler(preset="balanced").run(cycles=3))["gait_lengths"]
    assert gaits[-1] == pytest.approx(fine[-1], rel=0.03)
