"""The arc-Miura leg of Appendix C.3: flat layout, isometric arc fold, topology."""

import math

import numpy as np
import pytest

from origami_mj.patterns import (FACET, FOLD, arc_miura, arc_miura_cell,
                                 arc_miura_flat_nodes, arc_miura_fold)

L1, B1 = 0.008, 0.010                      # appendix: l1 = 8 mm, b1 = b = 10 mm
G1, G2 = math.radians(70), math.radians(50)
TH_A = 0.8 * math.pi                       # appendix th_A(3)

# derived lengths of the appendix's Arc_Miura, typed out independently
B2 = B1 * math.sin(G1) / math.sin(G2)
V1, V2 = B1 * math.cos(G1), B2 * math.cos(G2)
W = B1 * math.sin(G1)
L2 = L1 + V2 - V1
A1 = L1 + L2
F_L = math.sqrt(L2**2 + B1**2 + 2 * L2 * B1 * math.cos(G1))

SIZES = [(5, 4), (4, 7), (5, 7), (7, 4), (2, 2), (3, 3)]


def all_pairs_dist(x):
    return np.linalg.norm(x[:, None, :] - x[None, :, :], axis=2)


def grid(pattern, n_y):
    """(column, row) of both ends of every bar."""
    return pattern.bars // n_y, pattern.bars % n_y


def test_cell_matches_appendix_formulas():
    cell = arc_miura_cell()
    assert cell["b2"] == pytest.approx(B2) and cell["l2"] == pytest.approx(L2)
    assert cell["w"] == pytest.approx(W) and cell["a1"] == pytest.approx(A1)
    assert cell["f_l"] == pytest.approx(F_L)
    assert cell["f_min"] == pytest.approx(
        math.sqrt(L2**2 + B2**2 - 2 * L2 * B2 * math.cos(G2)))
    # the appendix's numbers in mm: b2 = 12.27, l2 = 12.46
    assert cell["b2"] * 1e3 == pytest.approx(12.2668, abs=1e-4)
    assert cell["l2"] * 1e3 == pytest.approx(12.4648, abs=1e-4)


def test_flat_node_coordinates_follow_arc_miura():
    x = arc_miura_flat_nodes(5, 4)
    # 0-based index (i-1)*yN + (j-1) of the appendix's node (i, j)
    def node(i, j):
        return x[(i - 1) * 4 + (j - 1)]
    assert node(1, 1) == pytest.approx([0, 0, 0])
    assert node(2, 1) == pytest.approx([L1, 0, 0])
    assert node(3, 1) == pytest.approx([A1, 0, 0])
    assert node(1, 2) == pytest.approx([V1, W, 0])
    assert node(2, 2) == pytest.approx([V1 + L2, W, 0])
    assert node(3, 2) == pytest.approx([V1 + A1, W, 0])
    assert node(4, 4) == pytest.approx([V1 + 2 * A1 - L1, 3 * W, 0])
    assert node(5, 3) == pytest.approx([2 * A1, 2 * W, 0])
    flat = arc_miura(fold_dihedral=math.pi)
    assert flat.nodes == pytest.approx(x, abs=1e-15)


@pytest.mark.parametrize("n_x, n_y", SIZES)
def test_flat_crease_lengths_and_angles(n_x, n_y):
    p = arc_miura(n_x, n_y, fold_dihedral=math.pi)
    (c0, c1), (r0, r1) = (g.T for g in grid(p, n_y))
    lengths = p.bar_lengths()
    d = p.nodes[p.bars[:, 1]] - p.nodes[p.bars[:, 0]]
    diag = p.bar_kind == FACET
    straight = (r0 == r1) & ~diag
    zigzag = (c0 == c1) & ~diag
    assert diag.sum() + straight.sum() + zigzag.sum() == p.n_bars
    # straight creases: l1 where (column + row) is even (0-based, left column), else l2
    cl = np.minimum(c0, c1)
    expect = np.where((cl + r0) % 2 == 0, L1, L2)
    assert lengths[straight] == pytest.approx(expect[straight], rel=1e-12)
    assert np.all(np.abs(d[straight, 1]) < 1e-15)
    # zig-zag creases: b1 at gamma1 to the x axis in even columns, b2 at gamma2 in odd
    even = c0 % 2 == 0
    assert lengths[zigzag & even] == pytest.approx(B1, rel=1e-12)
    assert lengths[zigzag & ~even] == pytest.approx(B2, rel=1e-12)
    angle = np.arctan2(np.abs(d[:, 1]), np.abs(d[:, 0]))
    assert angle[zigzag & even] == pytest.approx(G1, rel=1e-12)
    assert angle[zigzag & ~even] == pytest.approx(G2, rel=1e-12)
    # every facet is split along its long diagonal f_l (between its acute corners)
    assert lengths[diag] == pytest.approx(F_L, rel=1e-12)
    assert np.all(lengths[diag] > np.sqrt((L1 - V1) ** 2 + W**2))
    # flat: every hinge is flat and no M/V is assigned
    assert p.fold_angles() == pytest.approx(math.pi, abs=1e-12)
    assert np.all(p.mv == 0)


@pytest.mark.parametrize("n_x, n_y", SIZES)
def test_counts_groups_and_node_sets(n_x, n_y):
    p = arc_miura(n_x, n_y)
    assert p.n_nodes == n_x * n_y
    n_l, n_b, n_d = (n_x - 1) * n_y, n_x * (n_y - 1), (n_x - 1) * (n_y - 1)
    assert p.n_bars == n_l + n_b + n_d
    assert len(p.faces) == 2 * n_d
    n_fold = (n_x - 1) * (n_y - 2) + (n_x - 2) * (n_y - 1)
    assert len(p.fold_creases) == n_fold and len(p.facet_hinges) == n_d
    assert len(p.groups["fold"]) == n_fold and len(p.groups["facet"]) == n_d
    assert len(p.groups["l_creases"]) == (n_x - 1) * (n_y - 2)
    assert len(p.groups["b_creases"]) == (n_x - 2) * (n_y - 1)
    assert len(p.groups["b1_creases"]) + len(p.groups["b2_creases"]) == len(p.groups["b_creases"])
    assert np.all(p.hinge_kind[p.groups["facet"]] == FACET)
    assert np.all(p.hinge_kind[p.groups["l_creases"]] == FOLD)
    ns = p.node_sets
    assert ns["left_edge"].tolist() == list(range(n_y))
    assert ns["right_edge"].tolist() == list(range((n_x - 1) * n_y, n_x * n_y))
    assert ns["bottom_edge"].tolist() == [c * n_y for c in range(n_x)]
    assert ns["top_edge"].tolist() == [c * n_y + n_y - 1 for c in range(n_x)]
    edge = set(np.concatenate(list(ns.values())).tolist())
    assert set(p.boundary_nodes.tolist()) == edge
    assert p.name == f"arc_miura_{n_x}x{n_y}"


@pytest.mark.parametrize("n_x, n_y", SIZES)
@pytest.mark.parametrize("th_a", [0.99 * math.pi, 0.9 * math.pi, TH_A, 0.6 * math.pi,
                                  0.4 * math.pi])
def test_fold_is_isometric_with_planar_facets(n_x, n_y, th_a):
    p = arc_miura(n_x, n_y, fold_dihedral=th_a)
    flat = arc_miura(n_x, n_y, fold_dihedral=math.pi)
    assert np.array_equal(p.bars, flat.bars)
    assert p.bar_lengths() == pytest.approx(flat.bar_lengths(), rel=1e-10)
    phi = p.fold_angles()
    assert phi[p.groups["facet"]] == pytest.approx(math.pi, abs=1e-9)
    # straight creases have the dihedral th_A (valley) or 2 pi - th_A (mountain)
    pl = phi[p.groups["l_creases"]]
    assert np.all(np.isclose(pl, th_a) | np.isclose(pl, 2 * math.pi - th_a))
    # zig-zag columns: b1 mountain, b2 valley (seen from the flat sheet's +z side)
    assert np.all(phi[p.groups["b1_creases"]] > math.pi)
    assert np.all(phi[p.groups["b2_creases"]] < math.pi)
    fold = p.groups["fold"]
    assert np.array_equal(p.mv[fold], np.sign(phi[fold] - math.pi).astype(int))
    assert np.all(p.mv[p.groups["facet"]] == 0)
    # Maekawa at interior vertices: M - V = +-2
    for c in range(1, n_x - 1):
        for r in range(1, n_y - 1):
            v = c * n_y + r
            at = [h for h in fold if v in p.bars[p.hinge_bar[h]]]
            assert len(at) == 4
            assert abs(int(p.mv[at].sum())) == 2


def test_folded_vertex_angles_follow_the_kinematics():
    n_x, n_y = 5, 5
    p = arc_miura(n_x, n_y)
    f = arc_miura_fold(TH_A)
    x = p.nodes

    def unit_angle(a, b):
        return math.acos(np.dot(a, b) / np.linalg.norm(a) / np.linalg.norm(b))

    cos_vz = math.sin(G2) ** 2 * math.cos(TH_A) + math.cos(G2) ** 2
    cos_mz = math.sin(G1) ** 2 * math.cos(TH_A) + math.cos(G1) ** 2
    assert f["eta_MZ"] == pytest.approx(math.acos(cos_mz))
    for c in range(1, n_x - 1):
        for r in range(1, n_y - 1):
            o = x[c * n_y + r]
            l_angle = unit_angle(x[(c - 1) * n_y + r] - o, x[(c + 1) * n_y + r] - o)
            b_angle = unit_angle(x[c * n_y + r - 1] - o, x[c * n_y + r + 1] - o)
            if c % 2 == 0:   # gamma1 column
                assert l_angle == pytest.approx(f["eta_MA"], rel=1e-10)
                assert b_angle == pytest.approx(math.acos(cos_mz), rel=1e-10)
            else:            # gamma2 column
                assert l_angle == pytest.approx(f["eta_VA"], rel=1e-10)
                assert b_angle == pytest.approx(math.acos(cos_vz), rel=1e-10)
    # rows stay in planes y = const, spaced b1 sin(eta_MZ / 2)
    rows = x[:, 1].reshape(n_x, n_y)
    assert rows == pytest.approx(np.tile(np.arange(n_y) * f["row_spacing"], (n_x, 1)))
    assert f["row_spacing"] == pytest.approx(B1 * math.sin(f["eta_MZ"] / 2))


@pytest.mark.parametrize("n_x, n_y", [(5, 4), (4, 7), (7, 4)])
@pytest.mark.parametrize("th_a", [0.9 * math.pi, TH_A, 0.6 * math.pi])
def test_folded_sheet_is_an_arc(n_x, n_y, th_a):
    p = arc_miura(n_x, n_y, fold_dihedral=th_a)
    f = arc_miura_fold(th_a)
    x = p.nodes
    assert x[0] == pytest.approx([0, 0, 0], abs=1e-15)
    # gamma1 columns on a cylinder of radius R1, gamma2 columns on R2, both about the
    # axis {x = 0, z = -R1} parallel to y
    rel = x[:, [0, 2]] - [0.0, -f["R1"]]
    radius = np.hypot(rel[:, 0], rel[:, 1]).reshape(n_x, n_y)
    assert radius[0::2] == pytest.approx(f["R1"], rel=1e-10)
    assert radius[1::2] == pytest.approx(f["R2"], rel=1e-10)
    # two columns further along, a node is turned by zeta about that axis (clockwise
    # in the x-z plane: the sheet bends down towards +x)
    th = np.arctan2(rel[:, 0], rel[:, 1]).reshape(n_x, n_y)
    assert f["zeta"] > 0
    assert th[2:] - th[:-2] == pytest.approx(f["zeta"], rel=1e-10)
    assert f["zeta"] == pytest.approx(f["eta_VA"] - f["eta_MA"])
    # chord between columns c and c+2 gives the radius independently
    chord = np.linalg.norm(x[2 * n_y] - x[0])
    assert chord / (2 * math.sin(f["zeta"] / 2)) == pytest.approx(f["R1"], rel=1e-10)
    # the sheet bends downward: the crest is node 0 and z falls column by column (the
    # total turn stays below pi here; longer strips curl back in x beyond pi/2)
    bottom = x[p.node_sets["bottom_edge"]]
    assert th[-1, 0] - th[0, 0] < math.pi
    assert np.all(np.diff(bottom[0::2, 2]) < 0) and np.all(np.diff(bottom[1::2, 2]) < 0)


def test_arc_tightens_as_it_folds():
    angles = [0.95 * math.pi, 0.9 * math.pi, TH_A, 0.7 * math.pi]
    r1 = [arc_miura_fold(a)["R1"] for a in angles]
    assert np.all(np.diff(r1) < 0)
    # nearly flat: nearly straight (very large radius)
    assert arc_miura_fold(0.999 * math.pi)["R1"] > 100 * A1


def test_anchor_last_is_a_rigid_rotation_and_the_other_side_leg():
    a = arc_miura()
    b = arc_miura(anchor="last")
    assert all_pairs_dist(a.nodes) == pytest.approx(all_pairs_dist(b.nodes), abs=1e-12)
    assert b.nodes[:, 1] == pytest.approx(a.nodes[:, 1])
    assert b.nodes[-1, 0] == pytest.approx(0.0, abs=1e-15)
    assert b.nodes[0, 2] == pytest.approx(0.0, abs=1e-15)
    assert b.fold_angles() == pytest.approx(a.fold_angles(), abs=1e-12)
    # 5 x 4: the last-anchored leg is the first-anchored one turned by pi about z
    n_x, n_y = 5, 4
    perm = [(n_x - 1 - c) * n_y + (n_y - 1 - r) for c in range(n_x) for r in range(n_y)]
    ra = a.nodes * [-1, -1, 1]
    rb = b.nodes[perm]
    assert ra - ra.mean(axis=0) == pytest.approx(rb - rb.mean(axis=0), abs=1e-12)


def test_quadruped_4x7_leg_is_constructible():
    for n_x, n_y in ((4, 7), (5, 7)):
        p = arc_miura(n_x, n_y)
        p.validate()
        assert p.n_nodes == n_x * n_y
        assert p.bar_lengths() == pytest.approx(
            arc_miura(n_x, n_y, fold_dihedral=math.pi).bar_lengths(), rel=1e-10)


@pytest.mark.parametrize("kwargs, name", [
    (dict(n_x=1), "n_x"),
    (dict(n_x=5.0), "n_x"),
    (dict(n_y=1), "n_y"),
    (dict(l1=0.0), "l1"),
    (dict(l1=float("nan")), "l1"),
    (dict(b1=-0.01), "b1"),
    (dict(sector_angle1=math.pi / 2), "sector_angle1"),
    (dict(sector_angle1=0.0), "sector_angle1"),
    (dict(sector_angle2=math.radians(70)), "sector_angle2"),
    (dict(sector_angle2=math.radians(80)), "sector_angle2"),
    (dict(sector_angle2=0.0), "sector_angle2"),
    (dict(fold_dihedral=0.0), "fold_dihedral"),
    (dict(fold_dihedral=1.01 * math.pi), "fold_dihedral"),
    (dict(anchor="middle"), "anchor"),
])
def test_invalid_parameters_raise(kwargs, name):
    with pytest.raises(ValueError, match=rf"^{name}=.*must be"):
        arc_miura(**kwargs)


def test_fold_helper_rejects_the_flat_state():
    with pytest.raises(ValueError, match=r"^fold_dihedral="):
        arc_miura_fold(math.pi)
