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
