"""Chapter 4 / Figure 4.2: the design search and ONE design with both actuation cycles."""

import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest

from origami_mj.mechanics.compliant import (
    BIDIRECTIONAL_DESIGN,
    CYCLE_DESIGNS,
    FIGURE_4_2_PATTERN,
    GridModulePath,
    bidirectional_cycles,
    bidirectional_module,
    bidirectional_search,
    design_module,
    evaluate_design,
    interleave_bound,
    module_paths,
    reversal_cycle,
    run_candidates,
    sample_designs,
    table_4_1_module,
)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


# ---- the fast grid model against the continuous one -----------------------------------

@pytest.mark.parametrize("name, direction, s_jump, c_jump", [
    ("cycle_1_forward", "forward", 0.15180, 0.11172),    # QS_CYCLES (module_paths, 160)
    ("cycle_2_backward", "backward", 0.17630, 0.15084),
])
def test_grid_model_reproduces_the_continuous_cycles(name, direction, s_jump, c_jump):
    r = GridModulePath(table_4_1_module(**CYCLE_DESIGNS[name])).evaluate()
    cyc = [c for c in r["cycles"] if c["direction"] == direction]
    assert len(cyc) == 1
    assert cyc[0]["stretch_jump"]["total_length"] == pytest.approx(s_jump, abs=1e-3)
    assert cyc[0]["compress_jump"]["total_length"] == pytest.approx(c_jump, abs=1e-3)


def test_grid_model_printed_table():
    r = evaluate_design({})  # Table 4.1 as printed (K2 = 0)
    assert r["valid"] and r["pattern"] == "S[-+] C[+-]"
    assert r["stretch_jumps"][0][0] == pytest.approx(0.172, abs=1e-3)
    assert r["compress_jumps"][0][0] == pytest.approx(0.110, abs=1e-3)
    assert [c[0] for c in r["cycles"]] == ["backward"]
    assert r["cycles"][0][1] == pytest.approx(0.062, abs=1e-3)


def test_interleave_bound_is_negative_for_the_printed_geometry():
    # Figure 4.2's l_t(h) < l_t(c) is out of reach of Table 4.1's geometry for any K2, K3
    assert interleave_bound(table_4_1_module()) == pytest.approx(-9.1e-3, abs=0.3e-3)
    assert interleave_bound(table_4_1_module((0, 0, 1e-3), (1, 0.5, 0.3))) < 0


def test_bad_designs():
    with pytest.raises(ValueError):
        design_module({"bistable": {"l3_scale": 0.1}})  # does not close
    r = evaluate_design({"bistable": {"l3_scale": 0.1}})
    assert r["valid"] is False and r["score"] < 0


# ---- the search: a small reproducible subset pins its finding ----------------------------

def test_search_subset_and_resume(tmp_path):
    path = tmp_path / "s.jsonl"
    res = bidirectional_search(n_coarse=40, n_refine=0, seed=0, path=str(path))
    assert res["n_valid"] == 40
    assert res["patterns"]["S[-+] C[+-]"] == 22       # the printed table's one-cycle kind
    assert res["patterns"][FIGURE_4_2_PATTERN] == 1
    bi = res["bidirectional"]
    assert [r["id"] for r in bi] == ["c7"] and res["found"] == []
    # four jumps with Figure 4.2's signs and both cycles, but l_t(c) < l_t(h)
    assert bi[0]["pattern"] == FIGURE_4_2_PATTERN
    assert bi[0]["interleave_margin"] == pytest.approx(-0.013, abs=1e-3)
    assert sorted(c[0] for c in bi[0]["cycles"]) == ["backward", "forward"]
    lines = path.read_text().splitlines()
    assert len(lines) == 40 and json.loads(lines[7])["id"] == "c7"
    # resume: nothing re-evaluated, same results
    again = run_candidates([(f"c{k}", None) for k in range(40)], str(path))
    assert len(path.read_text().splitlines()) == 40
    assert [r["pattern"] for r in again] == [r["pattern"] for r in res["results"]]


def test_bidirectional_design_is_coarse_candidate_187_of_seed_0():
    p = sample_designs(np.random.default_rng(0), 188)[-1]
    for part, kv in BIDIRECTIONAL_DESIGN.items():
        for k, v in kv.items():
            assert p[part][k] == pytest.approx(v, abs=6e-5)


# ---- the ONE bidirectional design ------------------------------------------------------

def test_bidirectional_design_grid_model():
    r = evaluate_design(BIDIRECTIONAL_DESIGN)
    assert r["pattern"] == FIGURE_4_2_PATTERN and r["bidirectional"]
    # l_t(c) < l_t(h) by 7.8 mm: Figure 4.2's order h < c is not met (see the docstring)
    assert r["figure_4_2"] is False
    assert r["interleave_margin"] == pytest.approx(-0.0078, abs=1e-3)
    cyc = {c[0]: c for c in r["cycles"]}
    assert cyc["forward"][1] == pytest.approx(0.0335, abs=1.5e-3)
    assert cyc["backward"][1] == pytest.approx(0.0202, abs=1.5e-3)


@pytest.fixture(scope="module")
def design_paths():
    mod = bidirectional_module()
    return mod, module_paths(mod, 100)


@pytest.mark.slow
def test_bidirectional_design_four_jumps(design_paths):
    _mod, P = design_paths
    strict = bidirectional_cycles(P)
    assert not strict.valid and "interleave" in strict.reason
    cyc = bidirectional_cycles(P, require_interleave=False)
    assert cyc.valid, cyc.reason
    lt = {k: v["total_length"] for k, v in cyc.points.items()}
    assert lt["j"] == pytest.approx(0.0969, abs=1e-3)
    assert lt["c"] == pytest.approx(0.1306, abs=1e-3)
    assert lt["h"] == pytest.approx(0.1375, abs=1e-3)
    assert lt["e"] == pytest.approx(0.1591, abs=1e-3)
    pt = {k: v["lengths"] for k, v in cyc.points.items()}
    # b -> c: Segment I to a large length, Segment II to fully contracted (as at h)
    assert pt["c"][0] - pt["b"][0] > 0.025 and pt["c"][1] < pt["b"][1] - 0.025
    assert pt["c"][1] == pytest.approx(pt["h"][1], abs=1e-3)
    # d -> e: Segment I to a semi-contracted length, Segment II extends
    assert pt["e"][0] < pt["d"][0] - 0.005 and pt["e"][1] > pt["d"][1] + 0.005
    # i -> j: Segment I to fully contracted, Segment II extends
    assert pt["j"][0] == pytest.approx(pt["a"][0], abs=1e-3) and pt["j"][1] > pt["i"][1]
    assert cyc.forward_gait == pytest.approx(0.0337, abs=1e-3)
    assert cyc.backward_gait == pytest.approx(0.0216, abs=1.5e-3)


def _seed(P, sweep, extends_I):
    p = P.stretch if sweep == "stretch" else P.compress
    L = np.c_[p.lengths[:, 0] + p.lengths[:, 1], p.lengths[:, 2]]
    big = [j for j in p.jumps if np.abs(L[j] - L[j - 1]).max() > 3e-3]
    j = next(j for j in big if (L[j, 0] > L[j - 1, 0]) == extends_I)
    return p.lengths[j], p.total_length[j]


@pytest.mark.slow
def test_bidirectional_design_has_both_cycles(design_paths):
    mod, P = design_paths
    # Cycle-1 seeded at b -> c (compress first), Cycle-2 at d -> e (compress first)
    fw = reversal_cycle(mod, *_seed(P, "stretch", True), "compress", 100)
    bw = reversal_cycle(mod, *_seed(P, "stretch", False), "compress", 100)
    assert fw.closed and fw.direction == "forward"
    assert bw.closed and bw.direction == "backward"
    sign = {"forward": 1, "backward": -1}
    crawl = [sign[c.direction] * c.gait_length for c in (fw, bw)]
    assert crawl[0] == pytest.approx(0.0337, abs=1.5e-3)
    assert crawl[1] == pytest.approx(-0.0214, abs=1.5e-3)


# ---- MuJoCo: the SAME design crawls forward or backward by the actuator's range ---------

@pytest.mark.parametrize("direction, sign", [("forward", 1), ("backward", -1)])
def test_bidirectional_design_crawls_both_ways_in_mujoco(direction, sign):
    from origami_mj.robots.compliant_crawler.robot import (
        QS_BIDIRECTIONAL,
        design_crawler,
        gait_analysis,
    )
    from origami_mj.robots.compliant_crawler.robot import compliant_analysis

    cr = design_crawler(direction, cycle_period=8.0, design="bidirectional")
    res = cr.run(3)
    g = gait_analysis(res.record)
    ref = QS_BIDIRECTIONAL[direction]["gait"]
    assert len(g["gait_lengths"]) == 3
    # measured +36.2 / -35.8 mm per cycle (quasi-static 34.3 / 20.5 mm: the dynamic
    # Cycle-2 escape comes after the command has turned and carries further)
    for gait in g["gait_lengths"][1:]:  # the first cycle starts from state (0, 0)
        assert 0.5 * ref < sign * gait < 2.0 * ref
    assert {s["to"] for s in g["anchor_switches"]} >= {"tail", "head"}
    # the cycle is the design's: its compressing jump snaps where the quasi-static one is
    # (Cycle-1 i -> j, Cycle-2 g -> h), within 5 % of the stroke
    lo, hi = cr.min_length, cr.max_length
    jumps = compliant_analysis(res)["jumps"]["compress"]
    assert jumps and all(j is not None for j in jumps)
    for j in jumps:
        assert j["total_length"] == pytest.approx(QS_BIDIRECTIONAL[direction]["compress_jump"],
                                                  abs=0.05 * (hi - lo))


def test_example_smoke():
    out = subprocess.run([sys.executable, os.path.join(ROOT, "examples",
                                                       "compliant_design_search.py"),
                          "--smoke", "--json"], capture_output=True, text=True, timeout=300,
                         check=False)
    assert out.returncode == 0, out.stderr
    res = json.loads(out.stdout)
    assert res["designs"] == 20 and res["valid"] == 20
    assert math.isfinite(res["cpu_seconds"]) and res["best"]["pattern"]
