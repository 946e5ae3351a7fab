"""Chapter 4: compliant slider-crank bistable, nested tristable, Table 4.1 driving module."""

import math

import numpy as np
import pytest

from origami_mj.mechanics.compliant import (
    TABLE_4_1, NestedTristable, SliderCrankBistable, bidirectional_cycles,
    module_paths, table_4_1_module)
from origami_mj.mechanics.equilibrium_path import Segment, trace_path


def _mech(key, k2=0.0):
    r = TABLE_4_1[key]
    return SliderCrankBistable(r["links"], r["theta"][0], r["k3"], k2)


@pytest.mark.parametrize("key", ["tristable_outer", "tristable_inner", "bistable"])
def test_table_4_1_reading_closes_the_loop(key):
    m = _mech(key)
    # our reading: theta = [theta02, theta03]; theta03 from the closure matches the print
    assert m.theta03 == pytest.approx(TABLE_4_1[key]["theta"][1], abs=0.006)
    # both stable states satisfy Eqs. 4.4-4.5 with mu3 = 0 and theta2 = +-theta02
    l1, l2, l3, l4 = m.links
    for L, t2 in ((m.contracted_length, m.theta02), (m.extended_length, -m.theta02)):
        a2, a3 = m.angles(L)
        assert math.cos(a2) == pytest.approx(math.cos(t2), abs=1e-9)
        assert math.sin(a2) == pytest.approx(math.sin(t2), abs=1e-9)
        assert a3 == pytest.approx(m.theta03, abs=1e-9)
        assert l2 * math.sin(a2) + l3 * math.sin(a3) == pytest.approx(L, abs=1e-12)
        assert l2 * math.cos(a2) + l3 * math.cos(a3) == pytest.approx(l1 - l4, abs=1e-12)
    assert m.energy(m.contracted_length) == pytest.approx(0, abs=1e-15)
    assert m.energy(m.extended_length) == pytest.approx(0, abs=1e-15)  # K2 = 0


def test_eqs_4_1_to_4_3_invert_the_geometry():
    m = _mech("bistable")
    d = SliderCrankBistable.from_design(m.contracted_length, m.extended_length, m.links[0],
                                        m.links[3], m.theta02, m.k3)
    np.testing.assert_allclose(d.links, m.links, rtol=1e-12)
    assert d.theta03 == pytest.approx(
        math.asin((m.contracted_length + m.extended_length) / (2 * m.links[2])), abs=1e-12)
    # printed lengths: bistable 58.0 -> 92.7 mm; tristable outer 40.4 -> 95.9, inner 21.4 -> 56.1
    assert m.contracted_length == pytest.approx(0.0580, abs=2e-4)
    assert m.extended_length == pytest.approx(0.0927, abs=2e-4)


@pytest.mark.parametrize("k2", [0.0, 0.002])
def test_closure_along_the_stroke_and_gradient(k2):
    m = _mech("tristable_outer", k2)
    l1, l2, l3, l4 = m.links
    L = np.linspace(*m.length_range, 41)[1:-1]
    t2, t3 = m.angles(L)
    np.testing.assert_allclose(l2 * np.sin(t2) + l3 * np.sin(t3), L, atol=1e-12)
    np.testing.assert_allclose(l2 * np.cos(t2) + l3 * np.cos(t3), l1 - l4, atol=1e-12)
    assert np.all(np.diff(t2) < 0)  # theta2 runs monotonically from theta02 to -theta02
    h = 1e-8
    fd = (m.energy(L + h) - m.energy(L - h)) / (2 * h)
    np.testing.assert_allclose(m.energy_gradient(L), fd, rtol=1e-5, atol=1e-7)
    # scalar fast path == vector path
    assert m.energy(float(L[7])) == pytest.approx(m.energy(L)[7], rel=1e-12)
    assert m.energy_gradient(float(L[7])) == pytest.approx(m.energy_gradient(L)[7], rel=1e-10)


def test_bistable_states_and_k2_tilts_them():
    m0, m1 = _mech("bistable"), _mech("bistable", 0.002)
    st0 = m0.stable_lengths()
    assert len(st0) == 2
    np.testing.assert_allclose(st0, [m0.contracted_length, m0.extended_length], atol=1e-9)
    st1 = m1.stable_lengths()
    assert len(st1) == 2
    assert st1[0] == pytest.approx(m1.contracted_length, abs=1e-9)  # mu2 = 0 there
    assert st1[1] < m0.extended_length  # K2 pulls the extended state back ...
    assert m1.energy(st1[1]) > 0  # ... and lifts its energy (the energy difference)
    # dense grid check of the minimum
    L = np.linspace(st1[1] - 2e-3, st1[1] + 2e-3, 4001)
    assert L[np.argmin(m1.energy(L))] == pytest.approx(st1[1], abs=2e-6)


def test_nested_tristable_has_three_states():
    t = NestedTristable(_mech("tristable_outer"), _mech("tristable_inner"))
    st = t.stable_states()
    assert len(st) == 3
    L = [q[0] for q in st]
    # mm: ~42 (all contracted), ~80 (one inner extended), ~98 (outer and pair extended)
    np.testing.assert_allclose(np.array(L) * 1e3, [42.0, 79.7, 98.3], atol=0.3)
    # the middle state has an asymmetric inner split (one inner mechanism extended)
    Lm, am = st[1]
    assert am == pytest.approx(t.inner.contracted_length, abs=1.5e-3)
    # each is a minimum of E_I(L, a): gradient ~ 0 by finite differences
    for Li, ai in st:
        h = 1e-7
        gL = (t.split_energy(Li + h, ai) - t.split_energy(Li - h, ai)) / (2 * h)
        ga = (t.split_energy(Li, ai + h) - t.split_energy(Li, ai - h)) / (2 * h)
        assert abs(gL) < 1e-3 and abs(ga) < 1e-3  # N (forces here are ~0.1-1 N)


def test_coupling_energy_equals_nested_sum():
    # trace_path with a coupling: linear springs where the coupling is a spring on l0 + l1
    k, r = np.array([1.0, 2.0, 4.0]), np.array([0.02, 0.02, 0.03])
    kc, rc = 3.0, 0.045

    class C:
        def energy(self, l):
            return 0.5 * kc * (l[0] + l[1] - rc) ** 2

        def gradient(self, l):
            g = kc * (l[0] + l[1] - rc)
            return np.array([g, g, 0.0])

        def hessian(self, l):
            H = np.zeros((3, 3))
            H[:2, :2] = kc
            return H

    segs = [Segment(energy=lambda l, ki=ki, ri=ri: 0.5 * ki * (l - ri) ** 2, bounds=(0, 0.2),
                    contracted=ri, extended=ri + 0.01,
                    gradient=lambda l, ki=ki, ri=ri: ki * (l - ri)) for ki, ri in zip(k, r)]
    # equilibrium at l_t: minimise the quadratic exactly
    def exact(lt):
        A = np.diag(k) + np.pad(np.full((2, 2), kc), ((0, 1), (0, 1)))
        b = k * r + np.array([kc * rc, kc * rc, 0.0])
        M = np.block([[A, np.ones((3, 1))], [np.ones((1, 3)), np.zeros((1, 1))]])
        return np.linalg.solve(M, np.append(b, lt))[:3]
    lt = np.linspace(0.07, 0.09, 11)
    p = trace_path(segs, lt, exact(lt[0]), coupling=C())
    np.testing.assert_allclose(p.lengths, np.array([exact(v) for v in lt]), atol=1e-8)
    assert np.all(p.force_imbalance < 1e-6)  # dE_t/dl_i equal with the coupling included
    assert np.all(p.min_stiffness > 0)


def test_invalid_inputs():
    r = TABLE_4_1["bistable"]
    with pytest.raises(ValueError, match="l3"):
        SliderCrankBistable((0.02, 0.02, -0.076, 0.02), 4.19, 1.1)
    with pytest.raises(ValueError, match="theta02"):
        SliderCrankBistable(r["links"], 1.0, 1.1)
    with pytest.raises(ValueError, match="k3"):
        SliderCrankBistable(r["links"], 4.19, 0.0)
    with pytest.raises(ValueError, match="k2"):
        SliderCrankBistable(r["links"], 4.19, 1.1, -1.0)
    with pytest.raises(ValueError, match="links"):
        SliderCrankBistable((0.02, 0.02, 0.005, 0.02), 4.19, 1.1)  # cannot close
    with pytest.raises(ValueError, match="L1"):
        SliderCrankBistable.from_design(0.05, 0.04, 0.02, 0.02, 4.19, 1.1)
    with pytest.raises(ValueError, match="k2"):
        table_4_1_module(k2=(0.0, -1.0, 0.0))
    from origami_mj.mechanics.compliant import design_search, reversal_cycle
    with pytest.raises(ValueError, match="candidates"):
        design_search([])
    mod = table_4_1_module()
    with pytest.raises(ValueError, match="first"):
        reversal_cycle(mod, [0.02, 0.02, 0.06], 0.1, "sideways")
    with pytest.raises(ValueError, match="state"):
        reversal_cycle(mod, [0.02, 0.02, 0.06], 0.2)


@pytest.fixture(scope="module")
def printed_paths():
    return module_paths(table_4_1_module(), 80)


@pytest.mark.slow
def test_printed_table_gives_two_jumps_only(printed_paths):
    p = printed_paths
    for path in (p.stretch, p.compress):
        assert path.converged.all()
        free = ~path.at_bound
        assert np.all(path.force_imbalance[free] < 1e-4 * np.abs(path.force).max())
        assert np.all(path.min_stiffness[free] > 0)
    cyc = bidirectional_cycles(p)
    assert not cyc.valid
    # one large jump each way: no bidirectional gait with K2 = 0
    assert len(cyc.stretch_jumps) == 1 and len(cyc.compress_jumps) == 1
    up = cyc.stretch_jumps[0]
    assert up["after"][0] < up["before"][0] and up["after"][1] > up["before"][1]


@pytest.mark.slow
def test_printed_table_has_one_unidirectional_cycle(printed_paths):
    from origami_mj.mechanics.compliant import reversal_cycle
    dn = printed_paths.compress
    L = printed_paths.compress_lengths
    j = [k for k in dn.jumps if np.abs(L[k] - L[k - 1]).max() > 3e-3][0]
    cyc = reversal_cycle(table_4_1_module(), dn.lengths[j], dn.total_length[j], "stretch", 80)
    assert cyc.closed
    # reversing at the jumps repeats the two jumps of the full sweeps (the only ones)
    bc = bidirectional_cycles(printed_paths)
    dlt = abs(printed_paths.stretch.total_length[1] - printed_paths.stretch.total_length[0])
    assert cyc.stretch_jump["total_length"] == pytest.approx(
        bc.stretch_jumps[0]["total_length"], abs=2.01 * dlt)
    assert cyc.compress_jump["total_length"] == pytest.approx(
        bc.compress_jumps[0]["total_length"], abs=2.01 * dlt)
    # the stretching jump shortens Segment I: a single cycle, in the "backward" sense
    assert cyc.direction == "backward"
    assert cyc.gait_length == pytest.approx(0.062, abs=0.002)  # 62 mm with this model
