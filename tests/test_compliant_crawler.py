"""Chapter 4 in MuJoCo: the compliant linkages, their energy, jumps, and the crawler."""

import mujoco
import numpy as np
import pytest

from origami_mj.mechanics.compliant import (
    bidirectional_cycles,
    module_paths,
    table_4_1_module,
)
from origami_mj.robots.compliant_crawler.model import (
    CompliantModuleSpec,
    build_compliant_module,
    crank_qpos,
)
from origami_mj.robots.compliant_crawler.robot import (
    QS_CYCLES,
    CompliantCrawler,
    design_crawler,
    gait_analysis,
    sweep,
)

K2_TEST = (0.0, 0.001, 0.002)  # a design with K2 on every hinge type (tilted wells)


def _set_closed(m, d, spec, lengths):
    """qpos for element lengths (inner1, segI, segII) with every loop closed exactly."""
    L0 = spec.initial_lengths
    mech = spec.mechanisms
    a, lI, lII = lengths
    d.qpos[:] = 0
    d.qpos[m.joint("inner1_length").qposadr[0]] = a - L0["inner1"]
    d.qpos[m.joint("segI_length").qposadr[0]] = lI - L0["segI"]
    d.qpos[m.joint("segII_length").qposadr[0]] = lII - L0["segII"]
    for name, L, Li in (("outer", lI, L0["segI"]), ("inner1", a, L0["inner1"]),
                        ("inner2", lI - a, L0["inner2"]), ("segII", lII, L0["segII"])):
        q2, q3 = crank_qpos(mech[name], L, Li)
        d.qpos[m.joint(f"{name}_N1").qposadr[0]] = q2
        d.qpos[m.joint(f"{name}_N3").qposadr[0]] = q3
    mujoco.mj_forward(m, d)


def test_energy_equals_quasi_static_model_along_closure():
    mod = table_4_1_module(K2_TEST)
    spec = CompliantModuleSpec(module=mod, actuated=False)
    m, _ = build_compliant_module(spec)
    d = mujoco.MjData(m)
    inner, outer, bi = mod.tristable.inner, mod.tristable.outer, mod.bistable
    rng = np.random.default_rng(0)
    for _ in range(12):
        a = rng.uniform(*inner.length_range)
        b = rng.uniform(*inner.length_range)
        lI = a + b
        lo, hi = outer.length_range
        if not lo < lI < hi:
            continue
        lII = rng.uniform(*bi.length_range)
        _set_closed(m, d, spec, (a, lI, lII))
        eq = d.efc_type == mujoco.mjtConstraint.mjCNSTR_EQUALITY
        assert np.abs(d.efc_pos[eq]).max() < 1e-12  # the connect equalities are closed
        want = (outer.energy(float(lI)) + inner.energy(float(a)) + inner.energy(float(b))
                + bi.energy(float(lII)))
        assert d.energy[0] == pytest.approx(want, rel=1e-9, abs=1e-12)
    # one mechanism alone: E_MuJoCo(L) - E_MuJoCo(L0) = SliderCrankBistable.energy (Eq. 4.9)
    L0 = spec.initial_lengths
    base = outer.energy(L0["segI"]) + inner.energy(L0["inner1"]) + inner.energy(L0["inner2"])
    for L in np.linspace(*bi.length_range, 9)[1:-1]:
        _set_closed(m, d, spec, (L0["inner1"], L0["segI"], L))
        assert d.energy[0] - base == pytest.approx(bi.energy(float(L)), rel=1e-9, abs=1e-12)


@pytest.mark.parametrize("states", [(0, 0), (1, 1), (2, 0)])
def test_stable_states_hold_unloaded(states):
    mod = table_4_1_module(K2_TEST)
    spec = CompliantModuleSpec(module=mod, states=states, actuated=False)
    m, _ = build_compliant_module(spec)
    d = mujoco.MjData(m)
    L0 = spec.initial_lengths
    # perturb by 2 mm (the loops are pulled closed by the equalities) and let it settle
    d.qpos[m.joint("segI_length").qposadr[0]] += 0.002
    d.qpos[m.joint("segII_length").qposadr[0]] -= 0.002
    for _ in range(3000):
        mujoco.mj_step(m, d)
    lI = L0["segI"] + d.qpos[m.joint("segI_length").qposadr[0]]
    lII = L0["segII"] + d.qpos[m.joint("segII_length").qposadr[0]]
    assert lI == pytest.approx(L0["segI"], abs=1e-4)
    assert lII == pytest.approx(L0["segII"], abs=1e-4)
    assert np.abs(d.qvel).max() < 1e-3


@pytest.fixture(scope="module")
def printed():
    mod = table_4_1_module()  # Table 4.1 as printed (K2 = 0): one jump each way
    cyc = bidirectional_cycles(module_paths(mod, 100), min_jump=5e-3)
    s = sweep(CompliantModuleSpec(module=mod, joint_damping=0.3), duration=16.0, min_jump=5e-3)
    return mod, cyc, s


@pytest.mark.slow
def test_snap_throughs_near_quasi_static_jumps(printed):
    _mod, cyc, s = printed
    span = cyc.points["f"]["total_length"] - cyc.points["a"]["total_length"]
    sign = lambda j: tuple(np.sign(np.subtract(j["after"], j["before"])))
    for qs, mj in ((cyc.stretch_jumps, s["stretch_jumps"]), (cyc.compress_jumps, s["compress_jumps"])):
        assert len(qs) >= 1 and len(mj) == len(qs)
        for q, j in zip(qs, mj):
            # within 5% of the total-length span, the segments jumping the same ways
            assert abs(j["total_length"] - q["total_length"]) < 0.05 * span
            assert sign(j) == sign(q)


def test_bad_parameters_raise():
    mod = table_4_1_module()
    with pytest.raises(ValueError, match="states"):
        CompliantModuleSpec(module=mod, states=(3, 0))
    with pytest.raises(ValueError, match="module"):
        CompliantModuleSpec(module="table 4.1")
    with pytest.raises(ValueError, match="cutoffs"):
        CompliantModuleSpec(module=mod, cutoffs=(0.03, 0.03))
    with pytest.raises(ValueError, match="joint_damping"):
        CompliantModuleSpec(module=mod, joint_damping=0.0)
    with pytest.raises(ValueError, match="stop_margin"):
        CompliantModuleSpec(module=mod, stop_margin=0.5)
    spec = CompliantModuleSpec(module=mod, ground=True)
    with pytest.raises(ValueError, match="min_length"):
        CompliantCrawler(spec, 0.15, 0.12)
    with pytest.raises(ValueError, match="cycle_period"):
        CompliantCrawler(spec, 0.12, 0.15, cycle_period=-1.0)
    with pytest.raises(ValueError, match="spec.ground"):
        CompliantCrawler(CompliantModuleSpec(module=mod), 0.12, 0.15)


# ---- the crawler ------------------------------------------------------------------------
# Figure 4.2's two cycles come from the two nearest designs of the mechanics model
# (CYCLE_DESIGNS: no single parameter set found has both); QS_CYCLES holds their
# quasi-static jumps (reversal_cycles, 160 increments: ~1 min each, so not recomputed here).

@pytest.fixture(scope="module")
def runs():
    out = {}
    for direction in ("forward", "backward"):
        cr = design_crawler(direction, cycle_period=8.0)
        out[direction] = (cr, cr.run(3))
    return out


@pytest.mark.parametrize("direction, sign", [("forward", 1), ("backward", -1)])
def test_cycles_move_the_robot_forward_and_backward(runs, direction, sign):
    _cr, r = runs[direction]
    g = gait_analysis(r.record)
    assert len(g["gait_lengths"]) == 3
    ref = QS_CYCLES[direction]["gait"]
    for gait in g["gait_lengths"][1:]:  # the first cycle starts from state (0, 0)
        assert sign * gait > 0.5 * ref
        assert sign * gait < 1.5 * ref
    # the anchor switches at the jumps: both ends hold the ground during a cycle
    assert {s["to"] for s in g["anchor_switches"]} >= {"tail", "head"}


@pytest.mark.parametrize("direction", ["forward", "backward"])
def test_crawler_snap_throughs_near_quasi_static_jumps(runs, direction):
    cr, r = runs[direction]
    ref = QS_CYCLES[direction]
    span = 0.09  # total-length span l_t(f) - l_t(a) of the module, m
    rec = r.record
    T, ramp = cr.cycle_period, 0.25 * cr.cycle_period
    last = rec.time > ramp + T  # cycles 2 and 3
    speed = np.abs(np.gradient(rec.lengths[:, 1], rec.time))
    rate = (cr.max_length - cr.min_length) / (0.5 * T)
    snaps = last & (speed > 5 * rate)
    stretching = np.gradient(rec.commanded_length, rec.time) > 0
    for want, phase in ((ref["stretch_jump"], stretching), (ref["compress_jump"], ~stretching)):
        lt = rec.commanded_length[snaps & phase]
        assert len(lt) > 0
        assert np.min(np.abs(lt - want)) < 0.05 * span


def test_frictionless_crawler_does_not_advance():
    cr = design_crawler("forward", cycle_period=8.0, friction=0.0)
    g = gait_analysis(cr.run(2).record)
    # the first cycle starts from state (0, 0); the second returns to the same state. The
    # centre of mass drifts ~2 mm per cycle even so (soft-contact artefact), against a
    # gait of ~40 mm with friction.
    assert abs(g["gait_lengths"][1]) < 0.15 * QS_CYCLES["forward"]["gait"]


def test_robot_cli_runs_the_compliant_crawler_backward():
    import json
    import subprocess
    import sys

    out = subprocess.run([sys.executable, "-m", "origami_mj.cli", "robot", "compliant-crawler",
                          "--direction", "backward", "--cycles", "2", "--json"],
                         capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    res = json.loads(out.stdout)
    assert res["gait_lengths"][-1] < -0.01  # the Cycle-2 design crawls backward


# ---- accuracy presets, slip at the anchor switches, jumps per cycle ----------------------

def test_accuracy_presets():
    from origami_mj.robots.compliant_crawler.robot import ACCURACY_PRESETS

    default = design_crawler("forward", design="bidirectional")
    balanced = design_crawler("forward", design="bidirectional", preset="balanced")
    # the default model is the balanced preset, MJCF unchanged (implicitfast, 0.5 ms)
    assert balanced.xml == default.xml
    assert 'timestep="0.0005" integrator="implicitfast"' in default.xml
    for name, cfg in ACCURACY_PRESETS.items():
        cr = design_crawler("backward", design="bidirectional", preset=name)
        assert cr.model.opt.timestep == cfg["timestep"]
        want = getattr(mujoco.mjtIntegrator, f"mjINT_{cfg['integrator'].upper()}")
        assert cr.model.opt.integrator == want and cr.preset == name
    with pytest.raises(ValueError, match="preset"):
        design_crawler("forward", design="bidirectional", preset="accurate")
    with pytest.raises(ValueError, match="preset"):
        CompliantCrawler(CompliantModuleSpec(ground=True), 0.12, 0.15, preset="slow")
    with pytest.raises(ValueError, match="integrator"):
        CompliantModuleSpec(integrator="semi-implicit")
    with pytest.raises(ValueError, match="direction"):
        CompliantCrawler(CompliantModuleSpec(ground=True), 0.12, 0.15, direction="up")


def test_compliant_analysis_slips_and_jumps():
    from origami_mj.robots.compliant_crawler.robot import QS_BIDIRECTIONAL, compliant_analysis

    cr = design_crawler("forward", cycle_period=8.0, design="bidirectional", preset="fast")
    res = cr.run(2)
    g = compliant_analysis(res)
    assert g["direction"] == "forward" and res.qvel.shape == (len(res.record.time), cr.model.nv)
    # the holding pad changes B1 -> II at the stretching jump and II -> B2/B1 at the
    # compressing one; every switch reports a non-negative slip
    anchors = {s["anchor"] for s in g["switch_slips"]}
    assert {"B1", "II"} <= anchors
    assert all(s["slip"] >= 0 and s["window"][0] <= s["time"] <= s["window"][1]
               for s in g["switch_slips"])
    # a few mm per cycle (measured 6.3 mm at this preset), well under the 28 mm gait
    assert 0 < g["slip_per_cycle"] < 0.5 * g["gait_lengths"][1]
    ref = QS_BIDIRECTIONAL["forward"]
    (s,), (c,) = g["jumps"]["stretch"], g["jumps"]["compress"]  # cycle 2
    assert s["total_length"] == pytest.approx(ref["stretch_jump"], abs=2e-3)
    assert c["total_length"] == pytest.approx(ref["compress_jump"], abs=2e-3)
    assert s["segment_change"][0] > 0.02 and c["segment_change"][0] < -0.01


def test_diverged_run_raises():
    # Euler at 1 ms blows up on this model (bad QACC; MuJoCo resets the data and rewinds
    # the time, which the rollout alone does not report)
    cr = design_crawler("forward", design="bidirectional", integrator="Euler", timestep=1e-3)
    with pytest.raises(RuntimeError, match="diverged"):
        cr.run(0.5)


def test_crawl_cli_reports_switch_slips():
    import json
    import subprocess
    import sys

    out = subprocess.run([sys.executable, "-m", "origami_mj.cli", "crawl", "compliant",
                          "--design", "bidirectional", "--direction", "forward", "--cycles", "1",
                          "--period", "4", "--preset", "fast", "--json"],
                         capture_output=True, text=True, timeout=300, check=False)
    assert out.returncode == 0, out.stderr
    res = json.loads(out.stdout)
    assert res["preset"] == "fast" and len(res["switch_slips"]) >= 2
    assert {"time", "anchor", "slip"} <= set(res["switch_slips"][0])
    assert res["slip_per_cycle"] >= 0


def test_noslip_option():
    m, xml = build_compliant_module(CompliantModuleSpec(ground=True))  # the default: 20
    assert m.opt.noslip_iterations == 20 and 'noslip_iterations="20"' in xml
    assert "noslip" not in build_compliant_module(CompliantModuleSpec(ground=True,
                                                                      noslip_iterations=0))[1]
    with pytest.raises(ValueError, match="noslip_iterations"):
        CompliantModuleSpec(noslip_iterations=-1)
    with pytest.raises(ValueError, match="noslip_iterations"):
        CompliantModuleSpec(noslip_iterations=2.5)
