"""Physics checks of the generalized Kresling segment (Eqs. 3.1-3.12)."""

import math

import numpy as np
import pytest

from origami_mj.mechanics.kresling_energy import TABLE_3_1, KreslingSegment, bistability_map
from origami_mj.patterns import kresling_segment

SEG = KreslingSegment(8, 0.030, 0.8, 0.015)


def _vertices(seg, alpha, length):
    """3-D vertices of the bottom (z = 0) and top (z = l, rotated by alpha) polygons."""
    k = np.arange(seg.n_sides)
    ang = 2 * seg.phi * k
    bot = np.stack([seg.radius * np.cos(ang), seg.radius * np.sin(ang), 0 * ang], 1)
    top = np.stack([seg.radius * np.cos(ang + alpha), seg.radius * np.sin(ang + alpha),
                    0 * ang + length], 1)
    return bot, top


def test_crease_lengths_are_chords():
    for lam in (0.55, 0.8, 1.0):
        s = KreslingSegment(6, 0.04, lam, 0.0)
        assert s.radius == pytest.approx(0.04 / (2 * math.sin(math.pi / 6)))
        # valley spans 2 phi + alpha0, mountain alpha0 of the circumcircle (flat state)
        assert s.valley_traditional == pytest.approx(2 * s.radius * math.sin(s.phi + lam * s.gamma))
        assert s.mountain_traditional == pytest.approx(2 * s.radius * math.sin(lam * s.gamma))
        assert s.facet_angle == pytest.approx(lam * s.gamma)  # theta_g = lambda gamma at L0 = 0


@pytest.mark.parametrize("seg", [SEG, TABLE_3_1["II"], KreslingSegment(5, 0.02, 0.3, 0.02)])
def test_kinematics_match_3d_truss(seg):
    lo, hi = seg.alpha_range
    for alpha in np.linspace(lo + 1e-6, hi - 1e-6, 9):
        l = float(seg.length(alpha))
        bot, top = _vertices(seg, alpha, l)
        valley = np.linalg.norm(top[1] - bot[0])  # bottom k -> top k+1
        mountain = np.linalg.norm(top[1] - bot[1])  # bottom k+1 -> top k+1
        assert valley == pytest.approx(seg.valley_length, rel=1e-10)  # Eq. 3.6: D_g constant
        assert mountain == pytest.approx(float(seg.mountain(alpha)), rel=1e-10)  # Eq. 3.7
        assert float(seg.alpha_of_length(l)) == pytest.approx(alpha, abs=1e-7)


def test_stable_states():
    for seg in (SEG, TABLE_3_1["II"], KreslingSegment(4, 0.05, 0.95, 0.001)):
        assert float(seg.length(seg.alpha0)) == pytest.approx(seg.contracted_length)
        assert float(seg.mountain(seg.alpha0)) == pytest.approx(seg.mountain_length)
        assert float(seg.mountain(seg.alpha1)) == pytest.approx(seg.mountain_length)
        assert seg.alpha1_numeric() == pytest.approx(seg.alpha1, abs=1e-9)  # Eq. 3.8 = 3.9
        for l in seg.stable_lengths:
            assert float(seg.energy(l)) == pytest.approx(0.0, abs=1e-20)
            assert abs(float(seg.energy_gradient(l))) < 1e-12
            h = 1e-5 * seg.side_length
            e2 = float(seg.energy(l + h) - 2 * seg.energy(l) + seg.energy(l - h))
            assert e2 > 0  # a true minimum
            assert float(seg.energy_curvature(l)) > 0


def test_energy_derivatives_finite_difference():
    for seg in (SEG, TABLE_3_1["II"], KreslingSegment(5, 0.02, 0.3, 0.02)):
        lo, hi = seg.length_range
        l = np.linspace(lo, hi, 23)[1:-1]
        h = 1e-7 * (hi - lo)
        fd1 = (seg.energy(l + h) - seg.energy(l - h)) / (2 * h)
        np.testing.assert_allclose(seg.energy_gradient(l), fd1, rtol=1e-5, atol=1e-9)
        fd2 = (seg.energy_gradient(l + h) - seg.energy_gradient(l - h)) / (2 * h)
        np.testing.assert_allclose(seg.energy_curvature(l), fd2, rtol=1e-5, atol=1e-6)


def test_barrier_is_a_maximum_between_the_wells():
    lb, eb = SEG.energy_barrier()
    l0, l1 = SEG.stable_lengths
    assert l0 < lb < l1 and eb > 0
    grid = np.linspace(l0, l1, 301)[1:-1]
    assert np.all(SEG.energy(grid) > 0) and np.all(SEG.energy(grid) <= eb * (1 + 1e-12))
    h = 1e-4 * SEG.side_length
    assert float(SEG.energy(lb + h) - 2 * SEG.energy(lb) + SEG.energy(lb - h)) < 0
    # facets are compressed between the states (Section 3.2.1)
    assert np.all(SEG.strain(grid) < 0)


@pytest.mark.parametrize("n", [4, 6, 8, 12])
def test_bistability_classification(n):
    for c in (0.0, 0.1, 0.5, 1.0):
        assert KreslingSegment(n, 0.03, 0.5, c * 0.03).classification == "monostable"
        for lam in (0.51, 0.6, 0.8, 1.0):
            assert KreslingSegment(n, 0.03, lam, c * 0.03).classification == "bistable"
    for lam in (0.2, 0.35, 0.45):
        crit = KreslingSegment(n, 0.03, lam, 0.0).critical_contracted_length
        assert crit > 0
        assert not KreslingSegment(n, 0.03, lam, 0.98 * crit).is_bistable  # region B
        assert KreslingSegment(n, 0.03, lam, 1.02 * crit).is_bistable  # region C


def test_region_c_is_region_a_mirrored():
    # Section 3.2.3: a bistable (lambda < 0.5, L0) design equals (1 - lambda, l_(1)) one
    c = KreslingSegment(8, 0.03, 0.3, 0.06)
    assert c.is_bistable
    l0, l1 = c.stable_lengths
    assert l1 < l0  # the "L0" of region C is the extended state
    a = KreslingSegment(8, 0.03, 0.7, l1)
    assert a.valley_length == pytest.approx(c.valley_length)
    assert a.mountain_length == pytest.approx(c.mountain_length)
    assert sorted(a.stable_lengths) == pytest.approx(sorted(c.stable_lengths))
    assert a.energy_barrier()[1] == pytest.approx(c.energy_barrier()[1], rel=1e-6)


def test_bistability_trends():
    # Figure 3.2(b): barrier and l_(1) grow with lambda; 3.2(e): barrier falls with L0,
    # grows as N falls; P is irrelevant (E depends on L0 / P only)
    bars = [KreslingSegment(8, 0.03, lam, 0.02).energy_barrier()[1] for lam in (0.6, 0.7, 0.8, 0.9, 1.0)]
    assert np.all(np.diff(bars) > 0)
    ext = [KreslingSegment(8, 0.03, lam, 0.02).extended_length for lam in (0.6, 0.8, 1.0)]
    assert np.all(np.diff(ext) > 0)
    bl = [KreslingSegment(8, 0.03, 0.8, c).energy_barrier()[1] for c in (0.005, 0.01, 0.02, 0.04)]
    assert np.all(np.diff(bl) < 0)
    bn = [KreslingSegment(n, 0.03, 0.8, 0.01).energy_barrier()[1] for n in (5, 6, 8, 10)]
    assert np.all(np.diff(bn) < 0)
    s2 = KreslingSegment(8, 0.06, 0.8, 0.030)
    assert s2.energy_barrier()[1] == pytest.approx(SEG.energy_barrier()[1], rel=1e-9)


def test_bistability_map_shape_and_regions():
    m = bistability_map(8, [0.3, 0.5, 0.7], [0.1, 2.0])
    assert m["bistable"].shape == (2, 3)
    assert not m["bistable"][:, 1].any()  # lambda = 0.5
    assert m["bistable"][:, 2].all()  # lambda > 0.5
    assert m["critical_ratio"][0] > 0.1 and m["critical_ratio"][0] < 2.0
    assert list(m["bistable"][:, 0]) == [False, True]
    assert np.all(m["barrier"][~m["bistable"]] == 0)


def test_invalid_parameters():
    with pytest.raises(ValueError, match="angle_ratio"):
        KreslingSegment(8, 0.03, 1.2, 0.01)
    with pytest.raises(ValueError, match="n_sides"):
        KreslingSegment(2, 0.03, 0.8, 0.01)
    with pytest.raises(ValueError, match="contracted_length"):
        KreslingSegment(8, 0.03, 0.8, -0.01)
    with pytest.raises(ValueError, match="length"):
        SEG.energy(1.0)
    with pytest.raises(ValueError, match="angle_ratio"):
        KreslingSegment(8, 0.03, 0.5, 0.01).extended_length


@pytest.mark.parametrize("n, p, lam, l0", [(8, 0.030, 0.8, 0.015), (8, 0.030, 0.6, 0.005),
                                           (5, 0.02, 0.95, 0.001), (6, 0.04, 0.55, 0.02)])
def test_segment_agrees_with_crease_pattern(n, p, lam, l0):
    # one geometry across the layers: the CreasePattern generator and the truss model
    seg = KreslingSegment(n, p, lam, l0)
    assert seg.is_bistable
    heights = seg.stable_lengths
    assert len(heights) == 2
    for state, height in zip((0, 1), heights):
        cp = kresling_segment(n_sides=n, side_length=p, lambda_ratio=lam,
                              contracted_length=l0, state=state)
        lengths = cp.bar_lengths()
        mountain = lengths[cp.hinge_bar[cp.groups["mountain"]]]
        valley = lengths[cp.hinge_bar[cp.groups["valley"]]]
        assert len(mountain) == n and len(valley) == n
        assert mountain == pytest.approx(seg.mountain_length, rel=1e-12)
        assert valley == pytest.approx(seg.valley_length, rel=1e-12)
        bottom = cp.nodes[cp.node_sets["ring0"]]
        top = cp.nodes[cp.node_sets["ring1"]]
        assert np.hypot(top[:, 0], top[:, 1]) == pytest.approx(seg.radius, rel=1e-12)
        assert top[:, 2] - bottom[:, 2] == pytest.approx(height, rel=1e-12)
        twist = math.atan2(top[0, 1], top[0, 0]) - math.atan2(bottom[0, 1], bottom[0, 0])
        assert twist == pytest.approx(seg.alpha0 if state == 0 else seg.alpha1, abs=1e-12)
        # the pattern's creases are unstrained: zero energy at both stable heights
        assert float(seg.energy(height)) == pytest.approx(0.0, abs=1e-20)
    assert heights[0] == pytest.approx(l0, rel=1e-12)
