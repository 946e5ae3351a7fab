"""The arc-Miura quadruped of Section 5.6.2 / Appendix C.3: geometry and topology."""

import math

import numpy as np
import pytest

from origami_mj.patterns.pattern import FOLD
from origami_mj.robots.quadruped.pattern import arc_miura_quadruped

CASES = [{}, {"rows": 4}, {"leg_columns": 3, "rows": 5, "body_columns": 1, "bridge_rows": 1},
         {"fold_angle": 0.6 * math.pi, "body_columns": 5}]


@pytest.fixture(scope="module")
def robot():
    return arc_miura_quadruped()


def test_counts(robot):
    assert robot.summary() == {"nodes": 180, "bars": 467, "fold_creases": 253,
                               "facet_hinges": 144}
    sizes = {k: len(v) for k, v in robot.node_sets.items()}
    assert all(sizes[f"leg{k}"] == 28 for k in range(1, 5))
    assert sizes["body"] == 56 and sizes["bridge"] == 12
    assert len(robot.groups["fold"]) + len(robot.groups["facet"]) == robot.n_hinges


@pytest.mark.parametrize("kw", CASES)
def test_isometric_to_flat_assembly_and_planar(kw):
    p = arc_miura_quadruped(**kw)
    flat = p.flat_nodes
    l0 = np.linalg.norm(flat[p.bars[:, 1]] - flat[p.bars[:, 0]], axis=1)
    assert np.all(l0 > 1e-4)
    assert np.allclose(p.bar_lengths(), l0, rtol=1e-9, atol=0)
    phi = p.fold_angles()
    assert np.allclose(phi[p.facet_hinges], math.pi, atol=1e-9)
    d = np.linalg.norm(p.nodes[:, None] - p.nodes[None], axis=2)
    assert d[np.triu_indices(len(d), 1)].min() > 1e-3
    assert all(len(set(h)) == 4 for h in p.hinges.tolist())
    assert p.nodes[:, 2].min() == pytest.approx(0.0, abs=1e-15)


def _same_set(a, b, tol=1e-9):
    d = np.linalg.norm(a[:, None] - b[None], axis=2)
    return np.all(d.min(1) < tol) and np.all(d.min(0) < tol)


@pytest.mark.parametrize("kw", CASES)
def test_mirror_symmetry(kw):
    x = arc_miura_quadruped(**kw).nodes
    assert _same_set(x, x * [-1, 1, 1])
    assert _same_set(x, x * [1, -1, 1])


def test_leg_layout_and_feet(robot):
    x, ns = robot.nodes, robot.node_sets
    centre = {k: x[ns[f"leg{k}"]].mean(0) for k in range(1, 5)}
    assert centre[1][0] > 0 and centre[1][1] > 0      # front-left
    assert centre[2][0] > 0 and centre[2][1] < 0      # front-right
    assert centre[3][0] < 0 and centre[3][1] > 0      # rear-left
    assert centre[4][0] < 0 and centre[4][1] < 0      # rear-right
    assert np.allclose(x[ns["feet"], 2], 0.0, atol=1e-9)
    others = np.setdiff1d(np.arange(robot.n_nodes), ns["feet"])
    assert x[others, 2].min() > 1e-3
    for k in range(1, 5):
        feet = ns[f"feet_leg{k}"]
        assert len(feet) == 4 and np.all(np.isin(feet, ns[f"leg{k}"]))
        # the feet lie in the leg's tip column (the leg's first 7 nodes)
        assert np.all(np.isin(feet, ns[f"leg{k}"][:7]))
    # legs hang: the body is above every leg node
    assert x[ns["body"], 2].min() > x[np.concatenate([ns[f"leg{k}"] for k in range(1, 5)]),
                                      2].mean()
    parts = [ns[f"leg{k}"] for k in range(1, 5)] + [ns["body"], ns["bridge"]]
    allidx = np.concatenate(parts)
    assert len(allidx) == robot.n_nodes and len(np.unique(allidx)) == robot.n_nodes


def test_feedback_groups_symmetric(robot):
    phi = robot.fold_angles()
    ref = None
    for k in range(1, 5):
        fb, al = robot.groups[f"leg{k}_feedback"], robot.groups[f"leg{k}_all"]
        assert 4 <= len(fb) <= 6 and np.all(np.isin(fb, al))
        assert np.all(robot.hinge_kind[fb] == FOLD) and np.all(robot.hinge_kind[al] == FOLD)
        angles = np.sort(phi[fb])
        ref = angles if ref is None else ref
        assert np.allclose(angles, ref, atol=1e-9)
        assert len(al) == len(robot.groups["leg1_all"])
        # feedback creases touch the leg
        ends = robot.bars[robot.hinge_bar[fb]]
        assert np.all(np.isin(ends, robot.node_sets[f"leg{k}"]).any(1))
    alls = [set(robot.groups[f"leg{k}_all"].tolist()) for k in range(1, 5)]
    assert all(not (alls[i] & alls[j]) for i in range(4) for j in range(i + 1, 4))


@pytest.mark.parametrize("kw, name", [
    ({"leg_columns": 4}, "leg_columns"), ({"leg_columns": 1}, "leg_columns"),
    ({"rows": 1}, "rows"), ({"rows": 2.0}, "rows"), ({"body_columns": 2}, "body_columns"),
    ({"bridge_rows": 2}, "bridge_rows"), ({"bridge_rows": 0}, "bridge_rows"),
    ({"fold_angle": math.pi}, "fold_angle"), ({"fold_angle": 0.0}, "fold_angle"),
    ({"l1": -1.0}, "l1"), ({"b1": 0.0}, "b1"), ({"a": 0.001}, "a"), ({"a": float("nan")}, "a"),
    ({"b": 0.02}, "b"), ({"gamma": 1.0}, "gamma"),
    ({"sector_angle2": math.radians(80)}, "sector_angle2"),
])
def test_bad_input(kw, name):
    with pytest.raises(ValueError, match=name):
        arc_miura_quadruped(**kw)
