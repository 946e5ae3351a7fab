"""Generalized Kresling segments and stacks (Section 3.2.1, Eqs. 3.1-3.9, Table 3.1)."""

import math

import numpy as np
import pytest

from origami_mj.patterns import (FOLD, TABLE_3_1_SEGMENTS, kresling_folding,
                                 kresling_geometry, kresling_segment, kresling_stack)

SEG_I, SEG_II = TABLE_3_1_SEGMENTS


def eqs_3_1_to_3_5(n, p, lam, l0):
    """The dissertation's equations typed out independently of the module."""
    phi = math.pi / n
    gamma = math.pi / 2 - phi
    r = 0.5 * p / math.sin(phi)
    d_i = 2 * r * math.cos(gamma - lam * gamma)
    b_i = math.sqrt(p**2 + d_i**2 - 2 * p * d_i * math.cos(lam * gamma))
    d_g = math.sqrt(d_i**2 + l0**2)
    b_g = math.sqrt(b_i**2 + l0**2)
    theta_g = math.acos((p**2 + d_g**2 - b_g**2) / (2 * p * d_g))
    return dict(phi=phi, gamma=gamma, R=r, D_i=d_i, B_i=b_i, D_g=d_g, B_g=b_g, theta_g=theta_g)


def bar_groups(pattern, n):
    """Split bars into polygon edges, mountain (bottom i - top i) and valley bars."""
    b = pattern.bars
    ring = b // n
    vert = b % n
    poly = ring[:, 0] == ring[:, 1]
    mountain = ~poly & (vert[:, 0] == vert[:, 1])
    valley = ~poly & ~mountain
    return poly, mountain, valley


def test_table_3_1_is_the_dissertations_driving_module():
    assert SEG_I == {"n_sides": 8, "side_length": 0.030, "lambda_ratio": 0.8,
                     "contracted_length": 0.015}
    assert SEG_II == {"n_sides": 8, "side_length": 0.030, "lambda_ratio": 0.6,
                      "contracted_length": 0.005}


@pytest.mark.parametrize("params", [SEG_I, SEG_II,
                                    dict(n_sides=6, side_length=0.02, lambda_ratio=0.3,
                                         contracted_length=0.0),
                                    dict(n_sides=3, side_length=0.05, lambda_ratio=0.95,
                                         contracted_length=0.04)])
def test_geometry_matches_eqs_3_1_to_3_5(params):
    g = kresling_geometry(**params)
    ref = eqs_3_1_to_3_5(*params.values())
    assert g["radius"] == pytest.approx(ref["R"], rel=1e-12)
    assert g["valley_length_traditional"] == pytest.approx(ref["D_i"], rel=1e-12)
    assert g["mountain_length_traditional"] == pytest.approx(ref["B_i"], rel=1e-12)
    assert g["valley_length"] == pytest.approx(ref["D_g"], rel=1e-12)
    assert g["mountain_length"] == pytest.approx(ref["B_g"], rel=1e-12)
    assert g["theta_g"] == pytest.approx(ref["theta_g"], rel=1e-12)
    # independent geometric reading: in the flat traditional state the creases are chords
    # of the circumcircle subtending alpha_(0) (mountain) and alpha_(0) + 2 phi (valley)
    a0 = 2 * params["lambda_ratio"] * ref["gamma"]
    assert g["twist0"] == pytest.approx(a0)
    assert ref["B_i"] == pytest.approx(2 * ref["R"] * math.sin(a0 / 2), rel=1e-12)
    assert ref["D_i"] == pytest.approx(2 * ref["R"] * math.sin(a0 / 2 + ref["phi"]), rel=1e-12)
    assert g["height0"] == params["contracted_length"]


def test_table_3_1_numbers():
    g = kresling_geometry(**SEG_I)
    # R = 15 mm / sin(22.5 deg); D_i = 2 R cos(0.2 * 67.5 deg)
    assert g["radius"] == pytest.approx(0.015 / math.sin(math.pi / 8))
    assert g["valley_length_traditional"] == pytest.approx(
        2 * g["radius"] * math.cos(math.radians(13.5)))
    assert g["twist1"] == pytest.approx(2 * 0.2 * math.radians(67.5))
    # Fig. 3.2(b): the larger angle ratio gives the longer extended state
    assert g["height1"] > kresling_geometry(**SEG_II)["height1"] > SEG_II["contracted_length"]


@pytest.mark.parametrize("params", [SEG_I, SEG_II,
                                    dict(n_sides=5, side_length=0.04, lambda_ratio=0.7,
                                         contracted_length=0.0)])
def test_extended_state_is_the_first_root_of_eq_3_8(params):
    g = kresling_geometry(**params)
    gamma = g["gamma"]
    # Eq. 3.9 and Eq. 3.6 at alpha_(1)
    assert g["twist1"] == pytest.approx(2 * (1 - params["lambda_ratio"]) * gamma)
    r, phi, l0 = g["radius"], g["phi"], params["contracted_length"]
    l1 = math.sqrt(l0**2 + 2 * r**2 * (math.cos(g["twist1"] + 2 * phi)
                                        - math.cos(g["twist0"] + 2 * phi)))
    assert g["height1"] == pytest.approx(l1, rel=1e-12)
    fold = kresling_folding(np.array([g["twist0"], g["twist1"]]), **params)
    assert fold["height"] == pytest.approx([l0, l1], rel=1e-12, abs=1e-15)
    assert fold["mountain_length"] == pytest.approx([g["mountain_length"]] * 2, rel=1e-12)
    # Eq. 3.8: alpha_(1) is the smallest twist with b = B_g; between the states the
    # mountain trusses are compressed (the energy barrier)
    alphas = np.linspace(1e-6, g["twist0"], 20001)
    f = kresling_folding(alphas, **params)
    resid = f["mountain_length"] - g["mountain_length"]
    first = alphas[np.flatnonzero(np.diff(np.sign(resid)) != 0)[0]]
    assert first == pytest.approx(g["twist1"], abs=2 * (alphas[1] - alphas[0]))
    between = (alphas > g["twist1"] + 1e-3) & (alphas < g["twist0"] - 1e-3)
    assert np.all(resid[between] < 0)


def test_critical_length_eq_3_12_for_small_lambda():
    params = dict(n_sides=8, side_length=0.03, lambda_ratio=0.3, contracted_length=0.01)
    g = kresling_geometry(**params)
    assert g["twist1"] is None and g["height1"] is None and not g["bistable"]
    lg = 0.3 * g["gamma"]
    ref = math.sqrt(2 * g["radius"] ** 2 * (math.cos(2 * lg) + math.cos(2 * lg + 2 * g["phi"])))
    assert g["critical_length"] == pytest.approx(ref)
    assert kresling_geometry(**SEG_I)["critical_length"] is None


@pytest.mark.parametrize("state", [0, 1])
@pytest.mark.parametrize("chirality", [1, -1])
@pytest.mark.parametrize("params", [SEG_I, SEG_II,
                                    dict(n_sides=4, side_length=0.02, lambda_ratio=0.9,
                                         contracted_length=0.003)])
def test_segment_geometry(params, state, chirality):
    p = kresling_segment(**params, state=state, chirality=chirality)
    n = params["n_sides"]
    g = kresling_geometry(**params)
    # counts: 2N nodes, 4N bars, 2N faces, 2N fold hinges, no facet hinges
    assert p.n_nodes == 2 * n and p.n_bars == 4 * n and len(p.faces) == 2 * n
    assert p.n_hinges == 2 * n and np.all(p.hinge_kind == FOLD)
    assert len(p.groups["facet"]) == 0 and len(p.facet_hinges) == 0
    assert p.summary() == {"nodes": 2 * n, "bars": 4 * n, "fold_creases": 2 * n,
                           "facet_hinges": 0}
    # crease lengths are Eq. 3.3-3.4 at both stable states; polygon edges are P
    poly, mnt, val = bar_groups(p, n)
    lengths = p.bar_lengths()
    assert poly.sum() == 2 * n and mnt.sum() == n and val.sum() == n
    assert lengths[poly] == pytest.approx(params["side_length"], rel=1e-12)
    assert lengths[mnt] == pytest.approx(g["mountain_length"], rel=1e-12)
    assert lengths[val] == pytest.approx(g["valley_length"], rel=1e-12)
    # valley from bottom i to top i+1 (chirality +1) or top i-1 (chirality -1)
    vb = p.bars[val]
    lo, hi = np.where(vb[:, 0] < n, vb[:, 0], vb[:, 1]), np.where(vb[:, 0] < n, vb[:, 1], vb[:, 0])
    assert np.all((hi - n - lo) % n == (1 if chirality == 1 else n - 1))
    # the polygons are regular N-gons of circumradius R, in planes z = 0 and z = height
    height = g["height0"] if state == 0 else g["height1"]
    for k, z in ((0, 0.0), (1, height)):
        ring = p.nodes[p.node_sets[f"ring{k}"]]
        assert np.hypot(ring[:, 0], ring[:, 1]) == pytest.approx(g["radius"], rel=1e-12)
        assert ring[:, 2] == pytest.approx(z, abs=1e-15)
        ang = np.arctan2(ring[:, 1], ring[:, 0])
        steps = np.remainder(np.diff(np.r_[ang, ang[0]]), 2 * math.pi)
        assert steps == pytest.approx(2 * math.pi / n, rel=1e-12)
    # relative twist of the top polygon: alpha_(0) or alpha_(1), sign = chirality
    twist = g["twist0"] if state == 0 else g["twist1"]
    top0 = p.nodes[n]
    measured = math.atan2(top0[1], top0[0])
    assert measured == pytest.approx(chirality * twist, abs=1e-12)
    # faces are counter-clockwise seen from outside the tube
    f = p.faces
    normal = np.cross(p.nodes[f[:, 1]] - p.nodes[f[:, 0]], p.nodes[f[:, 2]] - p.nodes[f[:, 0]])
    radial = p.nodes[f].mean(axis=1) * [1, 1, 0]
    assert np.all(np.einsum("ij,ij->i", normal, radial) > 0)
    # mountain creases fold outward (phi > pi), valleys inward (phi < pi); mv agrees
    phi = p.fold_angles()
    m_idx, v_idx = p.groups["segment0_mountain"], p.groups["segment0_valley"]
    assert len(m_idx) == n and len(v_idx) == n
    assert np.all(mnt[p.hinge_bar[m_idx]]) and np.all(val[p.hinge_bar[v_idx]])
    assert np.all(phi[m_idx] > math.pi) and np.all(phi[v_idx] < math.pi)
    assert np.all(p.mv[m_idx] == 1) and np.all(p.mv[v_idx] == -1)
    # polygon edges of a single segment are boundary bars
    assert set(p.boundary_nodes.tolist()) == set(range(2 * n))
    assert set(p.hinge_bar.tolist()).isdisjoint(np.flatnonzero(poly).tolist())


def test_chirality_minus_one_is_the_mirror_image():
    a = kresling_segment(**SEG_I, chirality=1)
    b = kresling_segment(**SEG_I, chirality=-1)
    mirrored = a.nodes * [1, -1, 1]
    # same point set, up to the vertex relabelling i -> -i
    for k in range(2):
        ra = mirrored[a.node_sets[f"ring{k}"]]
        rb = b.nodes[b.node_sets[f"ring{k}"]]
        d = np.linalg.norm(ra[:, None, :] - rb[None, :, :], axis=2)
        assert np.all(d.min(axis=1) < 1e-12)
    assert np.sort(a.fold_angles()) == pytest.approx(np.sort(b.fold_angles()), rel=1e-12)


def test_traditional_kresling_extended_state():
    params = dict(n_sides=8, side_length=0.03, lambda_ratio=0.75, contracted_length=0.0)
    p = kresling_segment(**params, state=1)
    g = kresling_geometry(**params)
    assert g["valley_length"] == g["valley_length_traditional"]
    _, mnt, val = bar_groups(p, 8)
    assert p.bar_lengths()[mnt] == pytest.approx(g["mountain_length_traditional"])
    assert p.bar_lengths()[val] == pytest.approx(g["valley_length_traditional"])


@pytest.mark.parametrize("chirality", ["alternating", "same", [1, 1, -1]])
def test_stack_counts_groups_and_shared_rings(chirality):
    extra = dict(SEG_II, lambda_ratio=0.7, contracted_length=0.01)
    segs = [SEG_I, SEG_II, extra]
    states = [1, 0, 1]
    p = kresling_stack(segs, states=states, chirality=chirality)
    n, s = 8, 3
    assert p.n_nodes == (s + 1) * n
    assert p.n_bars == n * (s + 1) + 2 * n * s
    assert len(p.faces) == 2 * n * s
    assert p.n_hinges == 2 * n * s + n * (s - 1)
    assert set(p.node_sets) == {f"ring{k}" for k in range(s + 1)}
    expected = {f"segment{k}_{t}" for k in range(s) for t in ("mountain", "valley")}
    expected |= {"ring1_edges", "ring2_edges", "mountain", "valley", "fold", "facet"}
    assert set(p.groups) == expected
    if isinstance(chirality, str):
        chir = {"alternating": [1, -1, 1], "same": [1, 1, 1]}[chirality]
    else:
        chir = chirality
    poly, mnt, val = bar_groups(p, n)
    lengths = p.bar_lengths()
    phi = p.fold_angles()
    z = 0.0
    twist = 0.0
    for k, (params, st) in enumerate(zip(segs, states)):
        g = kresling_geometry(**params)
        m_idx, v_idx = p.groups[f"segment{k}_mountain"], p.groups[f"segment{k}_valley"]
        assert len(m_idx) == n and len(v_idx) == n
        assert lengths[p.hinge_bar[m_idx]] == pytest.approx(g["mountain_length"], rel=1e-12)
        assert lengths[p.hinge_bar[v_idx]] == pytest.approx(g["valley_length"], rel=1e-12)
        assert np.all(phi[m_idx] > math.pi) and np.all(phi[v_idx] < math.pi)
        # segment k spans ring k to ring k+1
        ring_of = p.bars[p.hinge_bar[m_idx]] // n
        assert np.all(np.sort(ring_of, axis=1) == [k, k + 1])
        z += g["height0"] if st == 0 else g["height1"]
        twist += chir[k] * (g["twist0"] if st == 0 else g["twist1"])
        top = p.nodes[p.node_sets[f"ring{k + 1}"]]
        assert top[:, 2] == pytest.approx(z, abs=1e-15)
        assert math.atan2(top[0, 1], top[0, 0]) == pytest.approx(
            math.remainder(twist, 2 * math.pi), abs=1e-12)
    # shared polygons are fold hinges that fold outward; end polygons are boundary
    for k in (1, 2):
        idx = p.groups[f"ring{k}_edges"]
        assert len(idx) == n
        assert np.all(p.bars[p.hinge_bar[idx]] // n == k)
        assert np.all(phi[idx] > math.pi) and np.all(p.mv[idx] == 1)
    assert set(p.boundary_nodes.tolist()) == set(range(n)) | set(range(s * n, (s + 1) * n))
    assert lengths[poly] == pytest.approx(0.03, rel=1e-12)
    f = p.faces
    normal = np.cross(p.nodes[f[:, 1]] - p.nodes[f[:, 0]], p.nodes[f[:, 2]] - p.nodes[f[:, 0]])
    radial = p.nodes[f].mean(axis=1) * [1, 1, 0]
    assert np.all(np.einsum("ij,ij->i", normal, radial) > 0)


def test_default_stack_is_the_table_3_1_driving_module():
    p = kresling_stack()
    g1, g2 = kresling_geometry(**SEG_I), kresling_geometry(**SEG_II)
    top = p.nodes[p.node_sets["ring2"]]
    assert top[:, 2] == pytest.approx(g1["height1"] + g2["height1"])
    assert p.n_nodes == 24


@pytest.mark.parametrize("kwargs, name", [
    (dict(n_sides=2), "n_sides"),
    (dict(n_sides=8.0), "n_sides"),
    (dict(side_length=0.0), "side_length"),
    (dict(side_length=float("inf")), "side_length"),
    (dict(lambda_ratio=0.0), "lambda_ratio"),
    (dict(lambda_ratio=1.0), "lambda_ratio"),
    (dict(lambda_ratio=0.4), "lambda_ratio"),          # state 1 needs lambda > 0.5
    (dict(lambda_ratio=0.5), "lambda_ratio"),
    (dict(contracted_length=-0.001), "contracted_length"),
    (dict(contracted_length=0.0, state=0), "contracted_length"),
    (dict(state=2), "state"),
    (dict(chirality=0), "chirality"),
])
def test_segment_invalid_parameters_raise(kwargs, name):
    with pytest.raises(ValueError, match=rf"^{name}=.*must be"):
        kresling_segment(**kwargs)


def test_small_lambda_contracted_state_is_allowed():
    p = kresling_segment(lambda_ratio=0.3, contracted_length=0.01, state=0)
    g = kresling_geometry(n_sides=8, side_length=0.03, lambda_ratio=0.3,
                          contracted_length=0.01)
    _, mnt, val = bar_groups(p, 8)
    assert p.bar_lengths()[mnt] == pytest.approx(g["mountain_length"])
    assert p.bar_lengths()[val] == pytest.approx(g["valley_length"])


@pytest.mark.parametrize("kwargs, name", [
    (dict(n_sides=2), "n_sides"),
    (dict(lambda_ratio=1.2), "lambda_ratio"),
    (dict(contracted_length=-1.0), "contracted_length"),
    (dict(side_length=-0.03), "side_length"),
])
def test_geometry_invalid_parameters_raise(kwargs, name):
    with pytest.raises(ValueError, match=rf"^{name}="):
        kresling_geometry(**kwargs)


def test_stack_invalid_parameters_raise():
    with pytest.raises(ValueError, match=r"^segments\[1\]\.n_sides="):
        kresling_stack([SEG_I, dict(SEG_II, n_sides=6)])
    with pytest.raises(ValueError, match=r"^segments\[1\]\.side_length="):
        kresling_stack([SEG_I, dict(SEG_II, side_length=0.02)])
    with pytest.raises(ValueError, match=r"^segments\[0\]\.lambda_ratio="):
        kresling_stack([dict(SEG_I, lambda_ratio=0.45), SEG_II])
    with pytest.raises(ValueError, match=r"^segments\[1\]\.state="):
        kresling_stack([SEG_I, SEG_II], states=[1, 3])
    with pytest.raises(ValueError, match=r"^segments\[0\]="):
        kresling_stack([{"n_sides": 8}])
    with pytest.raises(ValueError, match=r"^segments="):
        kresling_stack([])
    with pytest.raises(ValueError, match=r"^states="):
        kresling_stack([SEG_I, SEG_II], states=[1])
    with pytest.raises(ValueError, match=r"^chirality="):
        kresling_stack([SEG_I, SEG_II], chirality="left")
    with pytest.raises(ValueError, match=r"^chirality="):
        kresling_stack([SEG_I, SEG_II], chirality=[1, 0])
