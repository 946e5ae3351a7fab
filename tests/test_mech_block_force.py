"""Truss-frame block force of the fluidic-origami tube (Section 2.4, Eqs. 2.4-2.5, Appendix A)."""

import math

import numpy as np
import pytest

from origami_mj.mechanics.fluidic_block_force import (
    BlockForceModel,
    appendix_a_stiffness,
    compatibility_matrix,
    crease_jacobian,
    enclosed_volume,
    miura_tube,
    rigid_folding_block_force,
    stiffness_matrix,
    volume_gradient,
)
from origami_mj.mechanics.fluidic_free_stroke import crease_angles
from origami_mj.mechanics.lattice import dihedral_angles
from origami_mj.mechanics.miura_kinematics import tube_module

A, B, G, T = 0.031, 0.025, math.radians(60.0), math.radians(70.0)


@pytest.fixture(scope="module")
def tube():
    return miura_tube(3, A, B, G, T)


def _perturbed(p, seed=0, scale=1e-3):
    rng = np.random.default_rng(seed)
    return p.nodes + scale * rng.standard_normal(p.nodes.shape)


def test_tube_pattern_geometry(tube):
    n = 3
    assert tube.n_nodes == 4 * (2 * n + 1)
    assert len(tube.groups["middle_creases"]) == 4 * n
    assert len(tube.groups["joint_creases"]) == 4 * n
    assert len(tube.groups["straight_creases"]) == 4 * (2 * n - 1)
    assert len(tube.groups["facet"]) == 8 * n
    assert enclosed_volume(tube) == pytest.approx(tube_module(A, B, G, T, n)["volume"], rel=1e-12)
    diag = tube.bar_lengths()[tube.bar_kind == 1]
    np.testing.assert_allclose(diag, math.sqrt(A * A + B * B - 2 * A * B * math.cos(G)))
    # crease dihedral angles equal Section 2.3.1's phi_1, phi_2, phi_3 (inside or outside)
    phi = tube.fold_angles()
    ref = crease_angles(G, T)
    for group, want in zip(("middle_creases", "joint_creases", "straight_creases"), ref):
        got = phi[tube.groups[group]]
        np.testing.assert_allclose(np.minimum(got, 2 * np.pi - got), min(want, 2 * np.pi - want),
                                   atol=1e-9)
    np.testing.assert_allclose(phi[tube.groups["facet"]], np.pi, atol=1e-9)


def test_compatibility_jacobian_volume_gradient_vs_central_differences(tube):
    x = _perturbed(tube)
    c = compatibility_matrix(x, tube.bars)
    j = crease_jacobian(x, tube.hinges)
    d = volume_gradient(tube, x)
    h = 1e-7
    rng = np.random.default_rng(1)
    for _ in range(3):
        v = rng.standard_normal(x.shape)
        lp = np.linalg.norm(np.diff((x + h * v)[tube.bars], axis=1)[:, 0], axis=1)
        lm = np.linalg.norm(np.diff((x - h * v)[tube.bars], axis=1)[:, 0], axis=1)
        np.testing.assert_allclose(c @ v.ravel(), (lp - lm) / (2 * h), rtol=1e-6, atol=1e-9)
        ap = dihedral_angles(x + h * v, tube.hinges)
        am = dihedral_angles(x - h * v, tube.hinges)
        np.testing.assert_allclose(j @ v.ravel(), (ap - am) / (2 * h), rtol=1e-5, atol=1e-6)
    for k in range(x.size):
        e = np.zeros(x.size)
        e[k] = h
        fd = (enclosed_volume(tube, x + e.reshape(x.shape))
              - enclosed_volume(tube, x - e.reshape(x.shape))) / (2 * h)
        assert d[k] == pytest.approx(fd, rel=1e-6, abs=1e-12)


def test_stiffness_symmetric_psd_with_rigid_body_null_space(tube):
    st = appendix_a_stiffness(tube, A, B, G)
    k = stiffness_matrix(tube, st["bar"], st["hinge"])
    np.testing.assert_allclose(k, k.T, atol=0)
    ev = np.linalg.eigvalsh(k)
    assert ev[0] > -1e-9 * ev[-1]
    assert np.sum(ev < 1e-10 * ev[-1]) == 6 and ev[6] > 1e-6 * ev[-1]
    x = tube.nodes
    modes = [np.tile(e, (len(x), 1)) for e in np.eye(3)] + [np.cross(w, x) for w in np.eye(3)]
    for m in modes:
        assert np.linalg.norm(k @ m.ravel()) < 1e-9 * ev[-1] * np.linalg.norm(m)
    # K is the Hessian of the quadratic truss energy: K v = gradient of 1/2 v^T K v
    c = compatibility_matrix(x, tube.bars)
    assert np.allclose(k, c.T @ np.diag(st["bar"]) @ c
                       + crease_jacobian(x, tube.hinges).T @ np.diag(st["hinge"])
                       @ crease_jacobian(x, tube.hinges))


def test_block_force_linear_in_pressure_sign_and_equilibrium():
    m = BlockForceModel(sector_angle=math.radians(70.0), rest_fold_angle=math.radians(65.0))
    r1, r2 = m.solve(10e3), m.solve(34.5e3)
    assert r1["F"] > 0  # the extension type pushes its fixtures apart
    assert r2["F"] == pytest.approx(3.45 * r1["F"], rel=1e-10)
    assert r2["B"] == pytest.approx(r1["B"], rel=1e-10)
    assert r2["F_left"] == pytest.approx(r2["F"], rel=1e-9)
    assert np.max(np.abs(r2["constraint_reactions"])) < 1e-9 * r2["F"]
    np.testing.assert_allclose(r2["dx"][m.pattern().node_sets["left_end"], 0], 0.0)
    assert r2["B"] == pytest.approx(r2["F"] / (34.5e3 * m.area))


def test_stiff_facet_limit_is_rigid_folding_virtual_work():
    for g, t in ((60.0, 65.0), (80.0, 60.0)):
        m = BlockForceModel(sector_angle=math.radians(g), rest_fold_angle=math.radians(t),
                            stiffness_scale=1e5)
        want = rigid_folding_block_force(m.a, m.b, m.sector_angle, m.rest_fold_angle)
        assert m.solve()["B"] == pytest.approx(want, rel=2e-3)
        soft = BlockForceModel(sector_angle=m.sector_angle, rest_fold_angle=m.rest_fold_angle)
        assert soft.solve()["B"] < want  # facet compliance lowers the block force


def test_text_trends_sector_and_fold_angle():
    thetas = np.radians([50.0, 57.0, 64.0, 71.0, 78.0, 85.0])
    b80 = [BlockForceModel(sector_angle=math.radians(80.0), rest_fold_angle=t).solve()["B"]
           for t in thetas]
    b40 = [BlockForceModel(sector_angle=math.radians(40.0), rest_fold_angle=t).solve()["B"]
           for t in thetas]
    assert all(x > y for x, y in zip(b80, b40))  # gamma = 80 deg beats gamma = 40 deg
    assert 57.0 <= math.degrees(thetas[int(np.argmax(b80))]) <= 71.0  # peak in 60-70 deg


def test_appendix_a_table_trends(tube):
    s20 = appendix_a_stiffness(miura_tube(3, A, B, math.radians(20.0), T), A, B, math.radians(20.0))
    s60 = appendix_a_stiffness(tube, A, B, G)
    assert s60["k_f"] / s20["k_f"] == pytest.approx(139.8 / 103.3, rel=1e-2)  # Table A.1
    assert s60["k_d"] < s20["k_d"] and s60["k_a"] == s20["k_a"] and s60["k_b"] == s20["k_b"]
    s = appendix_a_stiffness(miura_tube(3, A, B, G, math.radians(85.0)), A, B, G)
    assert s["k_f"] == s60["k_f"]
    # crease bars shared by two facets get two facets' stretching stiffness
    joint_bar = tube.hinge_bar[tube.groups["joint_creases"][0]]
    assert s60["bar"][joint_bar] == pytest.approx(2 * s60["k_b"])


@pytest.mark.parametrize("kwargs, name", [
    ({"rest_fold_angle": 0.0}, "fold_angle"),
    ({"sector_angle": math.radians(95.0)}, "sector_angle"),
    ({"n_cells": 0}, "n_cells"),
    ({"a": -0.01}, "a"),
    ({"stiffness_scale": 0.0}, "stiffness_scale"),
])
def test_bad_input_raises(kwargs, name):
    with pytest.raises(ValueError, match=name):
        BlockForceModel(**kwargs)


def test_bad_stiffness_input(tube):
    with pytest.raises(ValueError, match="nu"):
        appendix_a_stiffness(tube, A, B, G, nu=0.6)
    with pytest.raises(ValueError, match="a/b"):
        appendix_a_stiffness(tube, 0.05, 0.01, G)
    with pytest.raises(ValueError, match="bar_stiffness"):
        stiffness_matrix(tube, np.ones(3), np.ones(tube.n_hinges))


# ---- Appendix A crease stiffness (Eqs. A.1-A.4, Table A.1) -------------------------------

from origami_mj.mechanics.fluidic_block_force import (  # noqa: E402
    APPENDIX_A_E, TABLE_A_1, appendix_a_crease_stiffness, appendix_a_modulus,
    appendix_a_moment_per_length, deformation_pattern)
from origami_mj.mechanics.fluidic_free_stroke import crease_torsional_stiffness  # noqa: E402


def test_appendix_a_modulus_from_table_a1_is_one_material():
    # Eq. A.4 by hand for gamma = 60 deg: l_d = sqrt(a^2 + b^2 - a b) (cos 60 = 1/2)
    l_d = math.sqrt(A * A + B * B - A * B)
    e_hand = 139.8 * A / (10 * 0.004 ** 3 / (12 * (1 - 0.45 ** 2)) * (l_d / 0.004) ** (1 / 3))
    assert APPENDIX_A_E == pytest.approx(e_hand, rel=1e-12)
    assert 33e6 < APPENDIX_A_E < 34.5e6
    # the gamma = 20 deg column (k^f / a = 103.3) must give the same material
    e20 = appendix_a_modulus(sector_angle=math.radians(20.0), kf_per_a=103.3)
    assert e20 == pytest.approx(APPENDIX_A_E, rel=1e-2)
    # and the truss model's k_f with that E is Table A.1's k^f / a x a
    st = appendix_a_stiffness(miura_tube(3, A, B, G, T), A, B, G)
    assert st["k_f"] / A == pytest.approx(139.8, rel=1e-9)


def test_crease_stiffness_hand_calculation_and_table_a1():
    E, d, w, t = APPENDIX_A_E, 1e-3, 4e-3, 4e-3
    # Eq. A.2-A.3 integral by hand (per unit crease length, cantilever = the groove):
    # int_0^w 12 dx / (E (d + (t - d) x / w)^3) = 6 w (d + t) / (E d^2 t^2)
    c = 6 * w * (d + t) / (E * d * d * t * t)
    assert appendix_a_crease_stiffness(G, T, linear=True) == pytest.approx(1 / c, rel=1e-12)
    assert 1 / c == pytest.approx(4.5, abs=0.05)  # Table A.1, theta0 = 1 deg (phi0 ~ 0)
    m = appendix_a_moment_per_length()
    for (g, t0), row in TABLE_A_1.items():
        gr, tr = math.radians(g), math.radians(t0)
        # phi0 = pi - phi_3(theta0), the straight crease's rest fold from flat
        q = math.cos(tr) / math.sqrt(1 - math.sin(tr) ** 2 * math.sin(gr) ** 2)
        phi0 = math.pi - 2 * math.asin(q)
        k_hand = 1.0 / (c + phi0 / m)  # Eqs. A.1-A.2: k = M / (M C + phi0), per length
        k = appendix_a_crease_stiffness(gr, tr)
        assert k == pytest.approx(k_hand, rel=1e-12)
        assert k == pytest.approx(row["kc_per_a"], abs=0.051)  # the printed table, 1 decimal
        # the free-stroke module's Eq. A.1-A.2 implementation agrees (crease of length 1 m)
        assert crease_torsional_stiffness(E, 1.0, d, w, t, w, moment=m, rest_angle=phi0) == \
            pytest.approx(k, rel=1e-12)
    # k falls as the tube is folded further (the appendix: k depends on theta0)
    ks = [appendix_a_crease_stiffness(G, math.radians(x)) for x in (10, 40, 70, 85)]
    assert all(k1 > k2 for k1, k2 in zip(ks, ks[1:]))


def test_block_force_default_crease_stiffness_is_appendix_a():
    m = BlockForceModel()  # Table 2.1 parametric design, theta0 = 78 deg
    st = m.stiffness()
    want = appendix_a_crease_stiffness(m.sector_angle, m.rest_fold_angle)
    assert st["k_crease_per_length"] == pytest.approx(want, rel=1e-9)
    assert want == pytest.approx(3.9, abs=0.06)  # Table A.1, gamma = 60 deg, theta0 = 77.9 deg
    p = m.pattern()
    straight = p.groups["straight_creases"][0]
    assert st["hinge"][straight] == pytest.approx(want * A, rel=1e-9)
    # an explicit value still overrides
    assert BlockForceModel(k_crease_per_length=3.9).stiffness()["k_crease_per_length"] == 3.9
    with pytest.raises(ValueError, match="moment_per_length"):
        appendix_a_crease_stiffness(G, T, moment_per_length=-1.0)
    with pytest.raises(ValueError, match="rest_fold_angle"):
        appendix_a_crease_stiffness(G, 2.0)


# ---- Figure 2.7: non-uniform deformation ----------------------------------------------

def test_fig_2_7_nonuniform_deformation_grows_with_rest_fold_angle():
    low = deformation_pattern(math.radians(55.0))
    high = deformation_pattern(math.radians(78.0))
    for r in (low, high):
        # blocked: the total length is held, so the cells' length changes sum to zero
        assert abs(np.sum(r["cell_length"]) - 3 * tube_module(
            A, B, math.radians(70.0), r["rest_fold_angle"], 1)["length"]) < 1e-12
        # some cells contract and others extend (and, by the tube's mirror symmetry, the
        # two end cells deform alike)
        assert r["contracting"].size and r["extending"].size
        assert r["cell_strain"][0] == pytest.approx(r["cell_strain"][-1], rel=1e-6)
        # rigid folding: a longer cell is less folded (L falls with theta)
        th0 = r["rest_fold_angle"]
        assert np.all(r["cell_fold_angle"][r["extending"]] < th0)
        assert np.all(r["cell_fold_angle"][r["contracting"]] > th0)
        np.testing.assert_allclose(r["nodes_deformed"][:4, 0], r["nodes_rest"][:4, 0])
    # "a higher resting folding angle shows a stronger nonuniform deformation"
    assert high["nonuniformity"] > 3.0 * low["nonuniformity"]
    sweep = [deformation_pattern(math.radians(t))["nonuniformity"] for t in (50, 60, 70, 78)]
    assert all(x < y for x, y in zip(sweep, sweep[1:]))
    with pytest.raises(ValueError, match="pressure"):
        deformation_pattern(math.radians(70.0), pressure=0.0)
