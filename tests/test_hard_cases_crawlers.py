"""Hard cases for the one-actuator crawlers: a long compliant-crawler run (CI-sized).

Many cycles at the fast preset must stay finite, raise no MuJoCo warning, keep its energy
and speeds bounded, repeat the same gait every cycle (no drift) and agree with a run at
half the step on the outcome (gait per cycle).
"""

import mujoco
import numpy as np
import pytest

from origami_mj.robots.compliant_crawler.robot import (
    ACCURACY_PRESETS,
    compliant_analysis,
    design_crawler,
)

CYCLES = 12
PERIOD = 4.0  # s: shorter than the 8 s default to fit CI; the gait is the same (rate sweep)


def _energy(cr, res, every=25):
    """Kinetic and potential energy (J) of every ``every``-th recorded state."""
    m, d = cr.model, mujoco.MjData(cr.model)
    out = []
    for q, v in zip(res.record.qpos[::every], res.qvel[::every]):
        d.qpos[:], d.qvel[:] = q, v
        mujoco.mj_forward(m, d)
        out.append((d.energy[1], d.energy[0]))
    return np.array(out)


@pytest.fixture(scope="module", params=["forward", "backward"])
def long_runs(request):
    direction = request.param
    out = {}
    for preset in ("fast", "balanced"):
        cr = design_crawler(direction, cycle_period=PERIOD, design="bidirectional",
                            preset=preset)
        res = cr.run(CYCLES)
        out[preset] = (cr, res, compliant_analysis(res))
    return direction, out


@pytest.mark.slow
def test_long_run_finite_no_warnings_bounded(long_runs):
    _direction, runs = long_runs
    cr, res, _g = runs["fast"]
    assert cr.model.opt.timestep == ACCURACY_PRESETS["fast"]["timestep"]
    r = res.record
    assert np.all(np.isfinite(r.qpos)) and np.all(np.isfinite(res.qvel))
    assert all(w.number == 0 for w in cr.data.warning)
    assert np.all(np.diff(r.time) > 0)  # no silent reset
    e = _energy(cr, res)
    kin, pot = e[:, 0], e[:, 1]
    # measured (fast preset, 12 cycles of 4 s): kinetic energy peaks at 0.7 mJ in the
    # snap-throughs, the potential energy spans 11 mJ; a blow-up is orders more
    assert kin.max() < 1e-2
    assert np.ptp(pot) < 0.1
    # the last cycle reaches no more kinetic energy than the second (no pumping)
    n = len(kin)
    assert kin[-n // CYCLES:].max() < 2 * kin[n // CYCLES: 2 * n // CYCLES].max() + 1e-6
    # measured: link hinges up to 45 rad/s in the snaps, the chassis up to 43 mm/s
    assert np.abs(res.qvel).max() < 200.0
    assert np.abs(res.qvel[:, cr.model.joint("root_x").dofadr[0]]).max() < 0.2


def test_long_run_gait_does_not_drift(long_runs):
    direction, runs = long_runs
    g = runs["fast"][2]["gait_lengths"]
    assert len(g) == CYCLES
    sign = 1 if direction == "forward" else -1
    first = np.mean(g[1:3])  # cycle 1 starts from state (0, 0)
    assert sign * first > 0.01
    # measured: cycles 2-12 within 0.08 mm of each other (0.3 %)
    for x in g[3:]:
        assert x == pytest.approx(first, abs=0.01 * abs(first))


def test_long_run_agrees_with_a_finer_step(long_runs):
    _direction, runs = long_runs
    fast = np.array(runs["fast"][2]["gait_lengths"][1:])
    fine = np.array(runs["balanced"][2]["gait_lengths"][1:])
    assert runs["balanced"][0].model.opt.timestep < runs["fast"][0].model.opt.timestep
    # measured: mean gait 0.8 % (forward) / 2.3 % (backward) apart, displacement 0.8 / 3.6 %
    assert fast.mean() == pytest.approx(fine.mean(), rel=0.05)
    assert runs["fast"][2]["displacement"] == pytest.approx(runs["balanced"][2]["displacement"],
                                                            rel=0.07)
