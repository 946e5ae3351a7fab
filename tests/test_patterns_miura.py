import math

import numpy as np
import pytest

from origami_mj.patterns import FACET, FOLD, appendix_fixed_axes, miura_cell, miura_ori
from origami_mj.patterns.miura import miura_node_order


def test_table_5_1_counts():
    p = miura_ori(9, 9)
    assert p.summary() == {"nodes": 81, "bars": 208, "fold_creases": 112, "facet_hinges": 64}
    # boundary bars carry no hinge: 4 * 8 of them
    assert p.n_bars - p.n_hinges == 32


@pytest.mark.parametrize("n,m", [(3, 3), (5, 7), (7, 7), (9, 9), (11, 3), (3, 9), (6, 8)])
def test_fold_crease_count_formula(n, m):
    p = miura_ori(n, m)
    assert len(p.fold_creases) == 2 * n * m - 3 * n - 3 * m + 4
    assert len(p.facet_hinges) == (n - 1) * (m - 1)
    assert p.n_nodes == n * m
    assert p.n_bars == (n - 1) * m + n * (m - 1) + (n - 1) * (m - 1)


def test_seven_by_seven_has_the_texts_60_creases():
    assert len(miura_ori(7, 7).fold_creases) == 60


def test_node_layout_matches_miura_geom():
    a, b, g, t = 0.016, 0.010, math.radians(50), math.radians(60)
    p = miura_ori(9, 9, a, b, g, t)
    c = miura_cell(a, b, g, t)
    L, V, W, H = c["L"], c["V"], c["W"], c["H"]
    # the 9-node base block A..I of miura_geom
    base = np.array([[0, 0, 0], [L, V, 0], [2 * L, 0, 0], [0, W, H], [L, W + V, H],
                     [2 * L, W, H], [0, 2 * W, 0], [L, 2 * W + V, 0], [2 * L, 2 * W, 0]])
    np.testing.assert_allclose(p.nodes[:9], base, atol=1e-15)
    # then B shifted by 2L k (k = 1..3), then C shifted, ...
    np.testing.assert_allclose(p.nodes[9:12], base[1] + np.outer([1, 2, 3], [2 * L, 0, 0]))
    np.testing.assert_allclose(p.nodes[12:15], base[2] + np.outer([1, 2, 3], [2 * L, 0, 0]))
    # first y-copy starts with D, G shifted by 2W
    np.testing.assert_allclose(p.nodes[27], base[3] + [0, 2 * W, 0])
    np.testing.assert_allclose(p.nodes[28], base[6] + [0, 2 * W, 0])
    assert len(set(miura_node_order(9, 9))) == 81


def test_crease_lengths_and_planar_facets():
    a, b, g = 0.016, 0.010, math.radians(50)
    p = miura_ori(9, 9, a, b, g, math.radians(60))
    lengths = p.bar_lengths()
    crease = lengths[p.bar_kind == FOLD]
    assert np.all(np.isclose(crease, a) | np.isclose(crease, b))
    diag = math.sqrt(a * a + b * b + 2 * a * b * math.cos(g))
    np.testing.assert_allclose(lengths[p.bar_kind == FACET], diag, rtol=1e-12)
    phi = p.fold_angles()
    np.testing.assert_allclose(phi[p.facet_hinges], math.pi, atol=1e-12)
    np.testing.assert_allclose(np.sort(lengths[p.hinge_bar[p.groups["a_creases"]]]), a)
    np.testing.assert_allclose(np.sort(lengths[p.hinge_bar[p.groups["b_creases"]]]), b)


def test_rigid_folding_angles_and_mountain_valley():
    theta = math.radians(60)
    p = miura_ori(9, 9, fold_angle=theta)
    phi = p.fold_angles()
    # the two facets at a zig-zag crease mirror each other about the horizontal plane
    # through it, each inclined by theta: the dihedral is pi -/+ 2 theta
    dev = np.abs(phi[p.groups["b_creases"]] - math.pi)
    np.testing.assert_allclose(dev, 2 * theta, atol=1e-12)
    folds = p.fold_creases
    assert np.all(p.mv[folds] == np.sign(phi[folds] - math.pi))
    assert np.all(p.mv[p.facet_hinges] == 0)
    # Maekawa: every interior vertex has |M - V| = 2
    for node in range(p.n_nodes):
        if node in set(p.boundary_nodes.tolist()):
            continue
        at = [h for h in folds if node in p.bars[p.hinge_bar[h]]]
        assert len(at) == 4
        assert abs(int(np.sum(p.mv[at]))) == 2


def test_flat_sheet_is_flat():
    p = miura_ori(5, 5, fold_angle=0.0)
    np.testing.assert_allclose(p.nodes[:, 2], 0.0)
    np.testing.assert_allclose(p.fold_angles(), math.pi, atol=1e-12)


def test_faces_point_up_in_the_flat_state():
    p = miura_ori(7, 5, fold_angle=0.0)
    x = p.nodes
    f = p.faces
    normal = np.cross(x[f[:, 1]] - x[f[:, 0]], x[f[:, 2]] - x[f[:, 0]])
    assert np.all(normal[:, 2] > 0)


def test_appendix_boundary_conditions():
    fixed = appendix_fixed_axes(miura_ori(9, 9))
    assert (len(fixed["x"]), len(fixed["y"]), len(fixed["z"])) == (5, 1, 10)
    assert fixed["y"].tolist() == [0]


@pytest.mark.parametrize("kwargs,name", [
    (dict(n=2), "n"), (dict(m=1), "m"), (dict(a=-1.0), "a"), (dict(b=0.0), "b"),
    (dict(sector_angle=0.0), "sector_angle"), (dict(sector_angle=2.0), "sector_angle"),
    (dict(fold_angle=-0.1), "fold_angle"), (dict(fold_angle=math.pi / 2), "fold_angle"),
])
def test_invalid_parameters_name_themselves(kwargs, name):
    with pytest.raises(ValueError, match=rf"^{name}="):
        miura_ori(**kwargs)
