"""The reduced Kresling module in MuJoCo and the one-actuator crawler in a pipe."""

import mujoco
import numpy as np
import pytest

from origami_mj.mechanics.kresling_energy import KreslingSegment
from origami_mj.robots.kresling_crawler.model import KreslingModuleSpec, build_kresling_module
from origami_mj.patterns.kresling import TABLE_3_1_SEGMENTS
from origami_mj.robots.kresling_crawler.robot import KreslingCrawler, gait_analysis, quasi_static_cycle


def module(**kw):
    spec = KreslingModuleSpec(pipe_radius=None, gravity=None, **kw)
    model, _ = build_kresling_module(spec)
    return spec, model


@pytest.mark.parametrize("states", [(0, 1), (1, 0), (0, 0), (1, 1)])
def test_both_stable_states_hold_without_load(states):
    spec, m = module(states=states, drawing=True)  # drawing: every crease compiled
    d = mujoco.MjData(m)
    d.qvel[:] = 0
    mujoco.mj_step(m, d, 5000)
    assert np.abs(d.qpos).max() < 1e-6
    # creases at their undeformed lengths: valley D_g, mountain B_g
    for k, g in enumerate(spec.geometry):
        assert d.ten_length[m.tendon(f"valley{k}_3").id] == pytest.approx(g["valley_length"], rel=1e-6)
        assert d.ten_length[m.tendon(f"mountain{k}_5").id] == pytest.approx(g["mountain_length"], rel=1e-6)


@pytest.mark.parametrize("k", [0, 1])
def test_mujoco_energy_landscape_is_eq_3_10(k):
    """Tendon spring energy along the valley-constrained path equals K/2 eps^2."""
    spec, m = module()
    m.opt.enableflags |= mujoco.mjtEnableBit.mjENBL_ENERGY
    d = mujoco.MjData(m)
    seg_params = TABLE_3_1_SEGMENTS[k]
    seg = KreslingSegment(seg_params["n_sides"], seg_params["side_length"],
                          seg_params["lambda_ratio"], seg_params["contracted_length"])
    K = spec.stiffness
    l_init, tw_init = spec.lengths()[k], spec.twists()[k]
    lo, hi = seg.stable_lengths
    for l in np.linspace(lo, hi, 9):
        alpha = float(seg.alpha_of_length(l))
        mujoco.mj_resetData(m, d)
        d.qpos[m.joint(f"seg{k}_length").qposadr[0]] = l - l_init
        d.qpos[m.joint(f"seg{k}_twist").qposadr[0]] = spec.chirality[k] * alpha - tw_init
        mujoco.mj_forward(m, d)
        # the valley crease keeps its length on this path (Eq. 3.6)
        assert d.ten_length[m.tendon(f"valley{k}_0").id] == pytest.approx(
            spec.geometry[k]["valley_length"], rel=1e-9)
        assert d.energy[0] == pytest.approx(K * seg.energy(l), rel=1e-8, abs=1e-12)


@pytest.fixture(scope="module")
def crawl():
    c = KreslingCrawler()
    rec = c.run(cycles=2)
    return c, rec, gait_analysis(rec)


@pytest.mark.slow
def test_snap_throughs_emerge_and_match_the_quasi_static_jumps(crawl):
    _, rec, g = crawl
    big = [e for e in g["snap_throughs"] if max(abs(x) for x in e["segment_change"]) > 0.015]
    assert len(big) == 4  # two per cycle
    cyc = quasi_static_cycle()
    stretch = [e for e in big if e["segment_change"][0] > 0]
    compress = [e for e in big if e["segment_change"][0] < 0]
    assert len(stretch) == 2 and len(compress) == 2
    for e in stretch:  # Phase II: I extends, II contracts, near l_t(c)
        assert e["segment_change"][1] < -0.015
        assert e["total_length"] == pytest.approx(cyc.points["c"]["total_length"], abs=0.006)
    for e in compress:  # Phase IV: I contracts, II extends, near l_t(f)
        assert e["segment_change"][1] > 0.015
        assert e["total_length"] == pytest.approx(cyc.points["f"]["total_length"], abs=0.006)


def test_anchoring_switches_and_the_robot_moves_forward(crawl):
    _, rec, g = crawl
    order = [s["to"] for s in g["anchor_switches"] if s["to"] != "none"]
    # an end may touch, lift and touch again around its switch: count the alternation
    alternation = [a for i, a in enumerate(order) if i == 0 or a != order[i - 1]]
    assert alternation[:3] == ["head", "tail", "head"]
    assert len(g["gait_lengths"]) == 2
    for gait in g["gait_lengths"]:
        assert 0.02 < gait < 0.05  # m per cycle (quasi-static prediction ~0.034)
    # anchoring holds: the tail's backward slip (at the anchor switches, as the text
    # reports for the prototype) is a small fraction of its progress
    assert g["tail_backslip"] < 0.15 * g["tail_progress"]


def test_crawler_rejects_bad_parameters():
    with pytest.raises(ValueError, match="min_length"):
        KreslingCrawler(min_length=0.09, max_length=0.05)
    with pytest.raises(ValueError, match="pipe_radius"):
        KreslingCrawler(spec=KreslingModuleSpec(pipe_radius=0.03))


def test_robot_cli_reports_the_gait_as_json():
    import json
    import subprocess
    import sys

    out = subprocess.run([sys.executable, "-m", "origami_mj.cli", "robot", "kresling-crawler",
                          "--cycles", "1", "--json"], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    res = json.loads(out.stdout)
    assert res["displacement"] > 0.01 and res["snap_throughs"] >= 2
    assert res["real_time_factor"] > 0 and "wall_seconds" in res


def test_full_lattice_fidelity_agrees_on_stable_states_and_barrier():
    """The bar-and-hinge lattice of the capped crease pattern against Eqs. 3.6-3.11."""
    import os
    import sys
    sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "benchmarks"))
    from kresling_fidelity import K, lattice_energy_path

    seg = KreslingSegment(8, 0.03, 0.8, 0.015)
    lo, _ = seg.stable_lengths
    l_peak, barrier = seg.energy_barrier()  # length (m) and normalised height of the barrier
    path = lattice_energy_path(np.linspace(lo, l_peak, 8))  # continuation up to the peak
    assert all(ok for _, ok in path)
    assert path[0][0] < 1e-12  # the contracted stable state is stress-free
    assert path[-1][0] == pytest.approx(K * barrier, rel=0.01)


def test_drawing_model_has_the_same_dynamics():
    """One mountain spring of N k_m (and one valley equality) carries a segment exactly:
    the drawing model with all N creases of each kind runs the same trajectory."""
    import dataclasses
    from mujoco import rollout

    c = KreslingCrawler()
    drawn = c.drawing_model()
    assert drawn.nq == c.model.nq and drawn.ntendon > c.model.ntendon
    assert drawn.ngeom > c.model.ngeom  # the pipe wall, drawn
    ctrl = (c.commanded_length((np.arange(3000) + 0.5) * c.model.opt.timestep) - c.initial_length)
    out = []
    for m in (c.model, drawn):
        d = mujoco.MjData(m)
        s0 = np.empty(mujoco.mj_stateSize(m, mujoco.mjtState.mjSTATE_FULLPHYSICS))
        mujoco.mj_getState(m, d, s0, mujoco.mjtState.mjSTATE_FULLPHYSICS)
        out.append(rollout.rollout(m, d, s0[None], ctrl[None, :, None])[0][0])
    assert np.abs(out[0] - out[1]).max() < 1e-9
    assert dataclasses.replace(c.spec, drawing=True) != c.spec


def test_tangent_plane_contact_is_the_cylinder_wall():
    """A swivel-mounted pad meets the wall plane at its angle exactly at the pipe radius."""
    spec = KreslingModuleSpec(gravity=None)
    m, _ = build_kresling_module(spec)
    d = mujoco.MjData(m)
    # contract Segment I to 5 mm below its cut-off: its pads must press 0.05 * 5 mm in
    seg = m.joint("seg0_length").qposadr[0]
    d.qpos[seg] = spec.cutoff_lengths[0] - 0.005 - spec.lengths()[0]
    for j in range(spec.n_pads):
        d.qpos[m.joint(f"pad0_{j}").qposadr[0]] = -spec.anchor_slope * d.qpos[seg]
    mujoco.mj_forward(m, d)
    for j in range(spec.n_pads):
        pad = d.geom_xpos[m.geom(f"pad0_{j}").id]
        r_out = np.hypot(pad[1], pad[2]) + spec.pad_radius
        hits = [d.contact[i].dist for i in range(d.ncon)
                if m.geom(f"pad0_{j}").id in (d.contact[i].geom1, d.contact[i].geom2)]
        assert len(hits) == 1
        assert hits[0] == pytest.approx(spec.pipe_radius - r_out, abs=1e-12)
        assert hits[0] == pytest.approx(-spec.anchor_slope * 0.005, rel=1e-9)


def test_frictionless_pads_do_not_advance():
    c = KreslingCrawler(KreslingModuleSpec(friction=0.0), preset="fast")
    g = gait_analysis(c.run(cycles=2))
    # head travel per cycle (same phase of the command), against ~0.038 m with friction;
    # the first cycle still carries the start-up transient of the snap states
    assert abs(g["gait_lengths"][0]) < 0.005
    assert abs(g["gait_lengths"][1]) < 1e-5
    assert len(g["snap_throughs"]) >= 2  # the module still snaps


def test_swivel_and_facet_anchors_agree_on_the_cycle():
    """The two anchor mounts (fidelity levels) start their snaps at the same lengths and
    crawl alike. (With facet-mounted pads the anchored ring's twist meets friction, and the
    compressing snap runs in two stages instead of one.)"""
    res = {}
    for mount in ("swivel", "facet"):
        g = gait_analysis(KreslingCrawler(KreslingModuleSpec(anchor_mount=mount),
                                          preset="balanced").run(cycles=2))
        onsets = []
        for c in range(2):  # per cycle: onset of the stretching and compressing snaps
            t0 = 1.0 + 4.0 * c  # the ramp is a quarter of the 4 s period
            ev = [e for e in g["snap_throughs"] if t0 <= e["time"] < t0 + 4.0]
            onsets.append(next(e["module_length"] for e in ev if e["segment_change"][0] > 0.01))
            onsets.append(next(e["module_length"] for e in ev if e["module_length"] < 0.06))
        res[mount] = (onsets, g["gait_lengths"])
    # within 5 % of the 48 mm stroke (the tolerance issue 5 sets against quasi-statics)
    np.testing.assert_allclose(res["swivel"][0], res["facet"][0], atol=0.05 * 0.048)  # m
    np.testing.assert_allclose(res["swivel"][1], res["facet"][1], rtol=0.1)


def test_presets_and_divergence_are_reported():
    with pytest.raises(ValueError, match="preset"):
        KreslingCrawler(preset="quick")
    with pytest.raises(ValueError, match="anchor_mount"):
        KreslingModuleSpec(anchor_mount="glued")
    from origami_mj.simulation import DivergenceError

    # far past the stable step: the run must fail loudly, not auto-reset and go on
    with pytest.raises(DivergenceError, match="diverged"):
        KreslingCrawler(KreslingModuleSpec(timestep=2e-2)).run(cycles=1)


def test_gravity_cannot_act_on_the_centred_crawler():
    """The rings are held on the pipe axis by their joints (a frictionless centring) and
    the pads hang on their deployment springs with gravity compensated: the weight goes
    into the joints, so the motion with and without gravity is the same (to rounding)."""
    runs = []
    for g in ((0.0, 0.0, -9.81), None):
        rec = KreslingCrawler(KreslingModuleSpec(gravity=g), preset="fast").run(cycles=1)
        runs.append(np.column_stack([rec.lengths, rec.tail_x]))
    assert np.abs(runs[0] - runs[1]).max() < 1e-12


@pytest.mark.parametrize("k", [0, 1])
def test_a_segment_settles_into_the_nearer_well_from_a_perturbed_start(k):
    """Each segment alone (bottom ring held, no pipe) released from rest on its valley-
    constrained path, a third of the way from either stable state to the barrier's peak,
    returns to that stable length."""
    spec, m = module(stiffness=10.0)
    p = TABLE_3_1_SEGMENTS[k]
    seg = KreslingSegment(p["n_sides"], p["side_length"], p["lambda_ratio"], p["contracted_length"])
    lo, hi = seg.stable_lengths
    peak, _ = seg.energy_barrier()
    l_init, tw_init = spec.lengths()[k], spec.twists()[k]
    for start, well in ((lo + (peak - lo) / 3, lo), (hi - (hi - peak) / 3, hi)):
        d = mujoco.MjData(m)
        d.qpos[m.joint(f"seg{k}_length").qposadr[0]] = start - l_init
        d.qpos[m.joint(f"seg{k}_twist").qposadr[0]] = spec.chirality[k] * float(seg.alpha_of_length(start)) - tw_init
        mujoco.mj_step(m, d, int(round(2.0 / m.opt.timestep)))
        length = l_init + d.qpos[m.joint(f"seg{k}_length").qposadr[0]]
        assert length == pytest.approx(well, abs=2e-4), (start, well)


def test_a_range_short_of_the_jump_is_reported_not_hidden():
    g = gait_analysis(KreslingCrawler(max_length=0.070, preset="fast").run(cycles=3))
    assert g["cycle_problem"] and "stretching" in g["cycle_problem"]
    assert gait_analysis(KreslingCrawler(preset="fast").run(cycles=3))["cycle_problem"] is None
    seg = TABLE_3_1_SEGMENTS[0]
    with pytest.raises(ValueError, match="identical"):
        KreslingCrawler(KreslingModuleSpec(segments=(seg, seg), states=(0, 1)))
