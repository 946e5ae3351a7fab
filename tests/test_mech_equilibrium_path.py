"""Equilibrium paths of serial segments (Appendix B) and the Figure 3.3(b) actuation cycle."""

import numpy as np
import pytest

from origami_mj.mechanics.equilibrium_path import (
    Segment, actuation_cycle, stretch_and_compress, trace_path)
from origami_mj.mechanics.kresling_energy import TABLE_3_1, KreslingSegment

N_INC = 400


@pytest.fixture(scope="module")
def module_paths():
    return stretch_and_compress([TABLE_3_1["I"], TABLE_3_1["II"]], N_INC)


def test_sweep_limits_are_the_stable_states(module_paths):
    up, down = module_paths
    I, II = TABLE_3_1["I"], TABLE_3_1["II"]
    assert up.total_length[0] == pytest.approx(I.contracted_length + II.contracted_length)  # Eq. B.10
    assert up.total_length[-1] == pytest.approx(I.extended_length + II.extended_length)
    np.testing.assert_allclose(up.lengths[0], [I.contracted_length, II.contracted_length])
    np.testing.assert_allclose(up.lengths[-1], [I.extended_length, II.extended_length], atol=1e-7)
    np.testing.assert_allclose(down.lengths[-1], [I.contracted_length, II.contracted_length], atol=1e-7)
    for p in module_paths:
        np.testing.assert_allclose(p.lengths.sum(axis=1), p.total_length, rtol=1e-12)


def test_force_balance_and_stability_at_every_increment(module_paths):
    for p in module_paths:
        assert p.converged.all()
        free = ~p.at_bound
        scale = np.abs(p.force).max()
        assert np.all(p.force_imbalance[free] < 1e-6 * scale)  # equal axial force in series
        assert np.all(p.min_stiffness[free] > 0)  # local minima, not saddles
    # on a bound (Segment II pressed flat, l = 0) the bound only pushes outwards
    down = module_paths[1]
    on = down.at_bound
    assert on.any()
    assert np.allclose(down.lengths[on, 1], 0.0, atol=1e-9)


def test_figure_3_3b_jumps(module_paths):
    up, down = module_paths
    assert len(up.jumps) == 1 and len(down.jumps) == 1
    js, jc = up.jumps[0], down.jumps[0]
    c, d = up.lengths[js - 1], up.lengths[js]
    f, g = down.lengths[jc - 1], down.lengths[jc]
    # c -> d (stretching): Segment I jumps to ~ fully extended, Segment II contracts
    assert d[0] - c[0] > 0.015 and c[1] - d[1] > 0.015
    assert d[0] == pytest.approx(TABLE_3_1["I"].extended_length, abs=1e-3)
    # f -> g (compressing): Segment I jumps to ~ fully contracted, Segment II extends
    assert f[0] - g[0] > 0.015 and g[1] - f[1] > 0.015
    assert g[0] == pytest.approx(TABLE_3_1["I"].contracted_length, abs=1e-3)
    # a snap releases energy at (almost) fixed total length
    assert up.energy[js] < up.energy[js - 1]
    assert down.energy[jc] < down.energy[jc - 1]
    # before the stretching jump Segment II is past its extended state (Phase I)
    assert c[1] > 0.9 * TABLE_3_1["II"].extended_length


def test_actuation_cycle_and_gait_length(module_paths):
    cyc = actuation_cycle(*module_paths)
    assert cyc.valid and cyc.reason == "ok"
    dlt = np.diff(module_paths[0].total_length)[0]
    assert cyc.closure_error < 1e-6  # d lies on the compress path, g on the stretch path
    lt_c = cyc.points["c"]["total_length"]
    lt_f = cyc.points["f"]["total_length"]
    assert cyc.gait_length == pytest.approx(lt_c - lt_f, abs=dlt)
    # value of this model (Table 3.1): 38.0 mm (the 22 mm of Table 3.3 is the prototype's)
    assert cyc.gait_length == pytest.approx(0.0380, abs=0.0005)
    assert cyc.normalized_gait_length == pytest.approx(cyc.gait_length / 0.020)
    assert cyc.cutoff_lengths[0] == pytest.approx(cyc.points["c"]["lengths"][0])


@pytest.mark.slow
def test_increment_refinement_converges():
    up, down = stretch_and_compress([TABLE_3_1["I"], TABLE_3_1["II"]], 200)
    coarse = actuation_cycle(up, down).gait_length
    fine = actuation_cycle(*stretch_and_compress([TABLE_3_1["I"], TABLE_3_1["II"]], 800)).gait_length
    dlt = (up.total_length[-1] - up.total_length[0]) / 200
    assert abs(coarse - fine) < 2 * dlt


def test_linear_springs_share_force_by_compliance():
    # three Hookean springs: l_i - r_i = F / k_i, F = (l_t - sum r) / sum(1/k)
    k = np.array([1.0, 3.0, 7.0])
    r = np.array([0.02, 0.03, 0.05])
    segs = [Segment(energy=lambda l, ki=ki, ri=ri: 0.5 * ki * (l - ri) ** 2, bounds=(0.0, 0.2),
                    contracted=ri, extended=ri + 0.01) for ki, ri in zip(k, r)]
    lt = np.linspace(r.sum(), r.sum() + 0.03, 31)
    p = trace_path(segs, lt, r)
    F = (lt - r.sum()) / np.sum(1 / k)
    np.testing.assert_allclose(p.lengths, r + F[:, None] / k, atol=1e-7)
    np.testing.assert_allclose(p.force, F, atol=1e-6)
    assert not p.jumps


def test_three_double_wells():
    # E_i = c_i (l - 1)^2 (l - 2)^2 (lengths in m). The weakest (c = 1, negative stiffness
    # -1) crosses over *without* a jump: the other two in series (2.6 and 3.4 -> 1.47)
    # stabilise it. The next two snap, in order of their barrier (c = 1.3, then 1.7).
    c = [1.0, 1.3, 1.7]
    segs = [Segment(energy=lambda l, ci=ci: ci * (l - 1) ** 2 * (l - 2) ** 2,
                    gradient=lambda l, ci=ci: ci * 2 * (l - 1) * (l - 2) * (2 * l - 3),
                    bounds=(0.5, 2.5), contracted=1.0, extended=2.0) for ci in c]
    lt = np.linspace(3.0, 6.0, 601)
    p = trace_path(segs, lt, np.ones(3))
    assert len(p.jumps) == 2
    free = ~p.at_bound
    assert np.all(p.force_imbalance[free] < 1e-6 * np.abs(p.force).max())
    assert np.all(p.min_stiffness[free] > 0)
    np.testing.assert_allclose(p.lengths[-1], [2.0, 2.0, 2.0], atol=1e-5)
    jumped = [int(np.argmax(p.lengths[j] - p.lengths[j - 1])) for j in p.jumps]
    assert jumped == [1, 2]
    for j in p.jumps:
        assert p.energy[j] < p.energy[j - 1]
    before = p.lengths[: p.jumps[0]]
    assert np.abs(np.diff(before, axis=0)).max() < 20 * (lt[1] - lt[0])  # no snap ...
    assert before[0, 0] < 1.5 < 2.0 < before[:, 0].max()  # ... yet seg. 0 crossed over


def test_equal_segments_give_no_four_phase_cycle():
    s = KreslingSegment(8, 0.03, 0.7, 0.01)
    cyc = actuation_cycle(*stretch_and_compress([s, s], 200))
    # Section 3.4.3 case (iii): no proper four-phase cycle when lambda_I = lambda_II
    assert not cyc.valid


def test_invalid_inputs():
    with pytest.raises(ValueError, match="segments"):
        trace_path([TABLE_3_1["I"]], [0.01, 0.02], [0.015])
    with pytest.raises(ValueError, match="start"):
        trace_path([TABLE_3_1["I"], TABLE_3_1["II"]], [0.02, 0.03], [0.015, 0.01])
    with pytest.raises(ValueError, match="segment"):
        stretch_and_compress([KreslingSegment(8, 0.03, 0.5, 0.01), TABLE_3_1["I"]])
