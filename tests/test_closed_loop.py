"""The one sample-period loop (simulation.closed_loop.SampleLoop)."""

import mujoco
import numpy as np
import pytest

from helpers import driven_scene, sheet
from origami_mj.mjcf import build
from origami_mj.simulation import DivergenceError, LatticeSimulation
from origami_mj.simulation.closed_loop import SampleLoop


def _sim(integrator, timestep):
    p = sheet(4, 4)
    return LatticeSimulation(build(p, driven_scene(p, integrator=integrator, timestep=timestep)))


@pytest.mark.parametrize("integrator,timestep", [("Euler", 4e-4), ("RK4", 5e-4)])
def test_held_controls_match_mujocos_own_stepping(integrator, timestep):
    """A period's controls held over its k steps: the loop equals plain mj_step with the
    same ctrl rows, and the sensors it yields are those at each period's start."""
    k, n = 5, 12
    u = np.sin(np.arange(n) * 0.7)
    a, b = _sim(integrator, timestep), _sim(integrator, timestep)
    seen = []
    for j in SampleLoop(a, k).periods(n):
        seen.append(a.data.sensordata.copy())
        a.data.ctrl[:] = u[j]
    m, d = b.model, b.data
    mujoco.mj_forward(m, d)
    for j in range(n):
        assert np.allclose(seen[j], d.sensordata, rtol=0, atol=1e-12)
        d.ctrl[:] = u[j]
        mujoco.mj_step(m, d, k)
        mujoco.mj_forward(m, d)
    np.testing.assert_allclose(a.data.qpos, d.qpos, rtol=0, atol=1e-12)


def test_a_blow_up_raises_with_the_last_good_state_restored():
    sim = _sim("Euler", 4e-4)
    loop = SampleLoop(sim, 5, check_every=2)
    with pytest.raises(DivergenceError):
        for j in loop.periods(20):
            if j == 3:
                sim.data.qvel[:] = 1e9  # a blow-up the health check must catch
    assert np.all(np.isfinite(sim.data.qpos)) and sim.data.time == loop.good[0]


def test_final_options_are_checked():
    with pytest.raises(ValueError, match="final"):
        next(SampleLoop(_sim("Euler", 4e-4), 2).periods(3, final="later"))
