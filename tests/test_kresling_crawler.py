"""The reduced Kresling module in MuJoCo and the one-actuator crawler in a pipe."""

import mujoco
import numpy as np
import pytest

from origami_mj.mechanics.equilibrium_path import Segment, actuation_cycle, as_segment, stretch_and_compress
from origami_mj.mechanics.kresling_energy import KreslingSegment
from origami_mj.mjcf.kresling_module import KreslingModuleSpec, build_kresling_module
from origami_mj.patterns.kresling import TABLE_3_1_SEGMENTS
from origami_mj.robots.kresling_crawler import KreslingCrawler, gait_analysis


def module(**kw):
    spec = KreslingModuleSpec(pipe_radius=None, gravity=None, **kw)
    model, _ = build_kresling_module(spec)
    return spec, model


@pytest.mark.parametrize("states", [(0, 1), (1, 0), (0, 0), (1, 1)])
def test_both_stable_states_hold_without_load(states):
    spec, m = module(states=states)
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


def quasi_static_cycle(floor=0.8):
    segs = []
    for p in TABLE_3_1_SEGMENTS:
        s = KreslingSegment(p["n_sides"], p["side_length"], p["lambda_ratio"], p["contracted_length"])
        a = as_segment(s)
        segs.append(Segment(a.energy, (max(a.bounds[0], floor * s.stable_lengths[0]), a.bounds[1]),
                            a.contracted, a.extended, a.gradient, a.curvature))
    st, co = stretch_and_compress(segs, n_increments=300)
    return actuation_cycle(st, co)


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
    assert order[:3] == ["head", "tail", "head"]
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
