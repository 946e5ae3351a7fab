"""The origami reservoir on small sheets: emulation, teacher forcing, closed loop."""

import math

import numpy as np
import pytest

from origami_mj.reservoir import OrigamiReservoir, feedback_weight
from origami_mj.reservoir.readout import LinearReadout, nmse
from origami_mj.reservoir.sheet import baseline_pattern, emulation_input
from origami_mj.reservoir.tasks import emulation_targets, sample_times, van_der_pol
from origami_mj.simulation.simulator import DivergenceError


@pytest.fixture(scope="module")
def emulation():
    """A 5x5 sheet (Table 5.1 material) driven by the emulation input for 30 s."""
    res = OrigamiReservoir(baseline_pattern(5, 5), seed=0, input_gain=10.0)
    t = sample_times(30.0)
    _u, Z = emulation_targets(t)
    states = res.teacher_forced(inputs=emulation_input, n_samples=len(t))
    return res, t, Z, states


@pytest.fixture(scope="module")
def vdp():
    """A 5x5 sheet (appendix material) trained on Van der Pol for 60 s."""
    res = OrigamiReservoir(baseline_pattern(5, 5), n_feedback=2, seed=1, input_fraction=0,
                           material="appendix", timestep=0.002)
    z = van_der_pol(sample_times(60.0))
    train = res.train(z, washout=15.0, train=35.0)
    return res, z, train


def test_emulation_beats_a_bias_only_readout_on_held_out_data(emulation):
    res, _t, Z, states = emulation
    out = res.train(Z, washout=10.0, train=15.0, states=states)
    test = out.test
    assert test.stop - test.start == 500
    # a bias-only readout predicts the training mean: NMSE about 1 on the test set
    bias_only = np.broadcast_to(Z[out.train].mean(axis=0), Z[test].shape)
    base = nmse(Z[test], bias_only)
    assert np.all(base > 0.9)
    assert out.nmse_test[0] < 0.3 * base[0]       # 2nd-order system
    # multiplexing (5.4.1) with delayed states helps the long-memory targets
    mux = res.train(Z, washout=10.0, train=15.0, states=states, tau=20, ridge=1e-6)
    assert np.all(mux.nmse_test < 0.5 * base)
    assert mux.nmse_test[1] < out.nmse_test[1] and mux.nmse_test[2] < out.nmse_test[2]


def test_states_are_crease_angles_at_the_sample_instants(emulation):
    res, t, _, states = emulation
    assert states.shape == (len(t), len(res.sensors))
    np.testing.assert_allclose(states[0], res.rest_angles[res.sensors], atol=1e-9)
    assert np.ptp(states[:, np.searchsorted(res.sensors, res.input_creases)], axis=0).min() > 1e-2


def test_teacher_forcing_is_identical_for_identical_seeds():
    z = van_der_pol(sample_times(3.0))
    runs = [OrigamiReservoir(baseline_pattern(5, 5), n_feedback=2, seed=s, input_fraction=0.1)
            for s in (3, 3, 4)]
    sin = lambda tt: np.sin(2 * np.pi * tt)
    a, b, c = (r.teacher_forced(z, inputs=sin) for r in runs)
    np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(runs[0].feedback_creases[1], runs[1].feedback_creases[1])
    assert not np.array_equal(runs[0].input_creases, runs[2].input_creases) or not np.array_equal(a, c)
    # reruns of one reservoir also agree (reset to rest each time), and so do readouts
    np.testing.assert_array_equal(runs[0].teacher_forced(z, inputs=sin), a)
    w1 = runs[0].train(z, washout=0.5, train=2.0, states=a).readout.weights
    w2 = runs[1].train(z, washout=0.5, train=2.0, states=b).readout.weights
    np.testing.assert_array_equal(w1, w2)


def test_crease_selection_is_disjoint_and_sized_as_table_5_1():
    res = OrigamiReservoir(baseline_pattern(5, 5), n_feedback=2, seed=0)
    folds = set(baseline_pattern(5, 5).groups["fold"].tolist())
    groups = [set(res.input_creases.tolist())] + [set(g.tolist()) for g in res.feedback_creases]
    assert all(g <= folds for g in groups)
    assert sum(map(len, groups)) == len(set().union(*groups))
    assert len(groups[0]) == math.ceil(0.15 * len(folds))
    assert len(groups[1]) == len(groups[2]) == math.ceil(0.30 * len(folds)) // 2
    np.testing.assert_array_equal(res.sensors, sorted(folds))
    act = OrigamiReservoir(baseline_pattern(5, 5), n_feedback=2, seed=0, sensors="actuated")
    assert set(act.sensors.tolist()) == set().union(*groups)


def test_feedback_weight_is_c2_mean_and_the_cap_keeps_rest_angles_in_range():
    # C.2's rule by hand: each crease's weight takes it to the margin at the target's
    # extreme, the group uses the mean
    angles = np.array([1.047, 1.464, 4.82, 5.236])
    c2 = np.mean([(0.2 - 1.047) / np.tanh(-2.7), (0.2 - 1.464) / np.tanh(-2.7),
                  (2 * np.pi - 0.2 - 4.82) / np.tanh(2.7), (2 * np.pi - 0.2 - 5.236) / np.tanh(2.7)])
    assert feedback_weight(angles, (-2.7, 2.7)) == pytest.approx(c2)
    # the mean sends the creases at 60 and 300 deg past the margin at the extremes ...
    rest = angles + c2 * np.tanh(np.where(angles < np.pi, -2.7, 2.7))
    assert rest[0] < 0.2 and rest[3] > 2 * np.pi - 0.2
    # ... and on average exactly to it (the mean of the signed distances is zero)
    dist = np.where(angles < np.pi, rest - 0.2, 2 * np.pi - 0.2 - rest)
    assert abs(dist.sum()) < 1e-9
    cap = feedback_weight(angles, margin=0.2)
    assert cap == pytest.approx(1.047 - 0.2) and c2 > cap
    assert feedback_weight(angles, (-2.7, 2.7), keep_in_range=True) == pytest.approx(cap)
    assert feedback_weight(angles, (-30, 30), margin=0.0, keep_in_range=True) <= 1.047
    assert feedback_weight(angles, (-1e-3, 1e-3)) < np.pi  # Scene's |W| < pi
    with pytest.raises(ValueError, match="margin"):
        feedback_weight(angles, margin=1.2)
    with pytest.raises(ValueError, match="z_range"):
        feedback_weight(angles, (1.0, -1.0))
    # a reservoir with the cap keeps every rest angle in range for any output
    res = OrigamiReservoir(baseline_pattern(5, 5), n_feedback=2, seed=0, input_fraction=0,
                           feedback_in_range=True)
    w = res.set_feedback_weights(z_range=[(-2.0, 2.0), (-2.7, 2.7)])
    assert np.all(w > 0)
    for z in [(-1e6, 1e6), (1e6, -1e6), (50.0, -50.0), (0.0, 0.0), (-3.0, 3.0)]:
        phi = res.actuated_rest_angles(z)
        assert np.all(phi > 0) and np.all(phi < 2 * np.pi), z
    # without it the weights are C.2's group means, larger than the capped ones
    free = OrigamiReservoir(baseline_pattern(5, 5), n_feedback=2, seed=0, input_fraction=0)
    w2 = free.set_feedback_weights(z_range=[(-2.0, 2.0), (-2.7, 2.7)])
    for g, r, wg in zip(free.feedback_creases, [(-2.0, 2.0), (-2.7, 2.7)], w2):
        assert wg == pytest.approx(feedback_weight(free.rest_angles[g], r))
    assert np.all(w2 > w)


def test_teacher_forcing_reproduces_the_target_on_training_data(vdp):
    _res, z, train = vdp
    assert np.all(train.mse_train < 1e-2 * np.var(z, axis=0))
    assert np.all(train.nmse_test < 1e-2)


def test_closed_loop_reproduces_the_van_der_pol_period(vdp):
    res, z, _train = vdp
    cl = res.closed_loop(30.0)
    x = cl.outputs[:, 0]
    up = np.flatnonzero((x[:-1] < 0) & (x[1:] >= 0))
    assert len(up) >= 3
    period = np.diff(up) * res.sample_period
    ref = van_der_pol(sample_times(60.0), x0=(2.0, 0.0))[:, 0]
    ref_up = np.flatnonzero((ref[:-1] < 0) & (ref[1:] >= 0))
    ref_period = np.mean(np.diff(ref_up)) * res.sample_period
    assert ref_period == pytest.approx(6.663, abs=0.02)
    np.testing.assert_allclose(period, ref_period, rtol=0.03)
    np.testing.assert_allclose(np.ptp(cl.outputs[-700:], axis=0), np.ptp(z[-700:], axis=0),
                               rtol=0.1)
    assert cl.states.shape == (3000, len(res.sensors))


def test_a_diverging_closed_loop_raises_instead_of_returning_numbers(vdp):
    res, _z, _train = vdp
    good = res.readout
    bad = LinearReadout()
    bad.weights = good.weights * 1e4
    res.readout = bad
    try:
        with pytest.raises(DivergenceError, match="diverged"):
            res.closed_loop(5.0)
    finally:
        res.readout = good


@pytest.mark.parametrize("kwargs, name", [
    ({"n_feedback": -1}, "n_feedback"), ({"input_fraction": 1.5}, "input_fraction"),
    ({"sample_period": 0.0101}, "sample_period"), ({"material": "steel"}, "material"),
    ({"sensors": "some"}, "sensors"), ({"preset": "turbo"}, "preset")])
def test_invalid_parameters_are_named(kwargs, name):
    with pytest.raises(ValueError, match=name):
        OrigamiReservoir(baseline_pattern(3, 3), **kwargs)


def test_closed_loop_requires_training():
    res = OrigamiReservoir(baseline_pattern(3, 3), n_feedback=1, seed=0, input_fraction=0,
                           feedback_weights=0.5)
    with pytest.raises(RuntimeError, match="train"):
        res.closed_loop(1.0)
    with pytest.raises(ValueError, match="targets"):
        res.teacher_forced()


def test_closed_loop_recovers_the_limit_cycle_from_total_rest(vdp):
    res, z, _train = vdp
    end = res.sim.get_state()
    rc = res.closed_loop(40.0, from_rest=True)
    np.testing.assert_allclose(rc.states[0], res.rest_angles[res.sensors], atol=1e-9)
    np.testing.assert_allclose(np.ptp(rc.outputs[-1000:], axis=0), np.ptp(z[-1000:], axis=0),
                               rtol=0.1)
    res.sim.set_state(end)


def test_closed_loop_equals_teacher_forcing_with_its_own_outputs(vdp):
    """The closed loop is the open loop driven by z*: same states, to rounding."""
    res, _z, _train = vdp
    end = res.sim.get_state()
    cl = res.closed_loop(5.0, from_rest=True)
    states = res.teacher_forced(cl.outputs)
    np.testing.assert_allclose(states, cl.states, rtol=0, atol=1e-12)
    res.sim.set_state(end)


@pytest.mark.parametrize("preset", ["fast", "balanced"])
def test_closed_loop_consistency_for_both_integrator_paths(preset):
    res = OrigamiReservoir(baseline_pattern(5, 5), n_feedback=2, seed=2, input_fraction=0.1,
                           preset=preset)
    z = van_der_pol(sample_times(6.0))
    sin = lambda tt: np.sin(2 * np.pi * tt)
    res.train(z, inputs=sin, washout=1.0, train=5.0)
    cl = res.closed_loop(1.0, from_rest=True, inputs=lambda tt: np.zeros_like(tt))
    np.testing.assert_allclose(res.teacher_forced(cl.outputs, inputs=np.zeros(len(cl.time))),
                               cl.states, rtol=0, atol=1e-12)


def test_appendix_crease_stiffness_is_table_5_1_uniform_unless_a_range_is_drawn():
    from origami_mj.mjcf.builder import lattice_parameters

    pat = baseline_pattern(5, 5)
    kw = dict(n_feedback=2, seed=3, input_fraction=0, material="appendix")
    uniform = OrigamiReservoir(pat, **kw)
    p = lattice_parameters(uniform.pattern, uniform.scene)
    folds = np.asarray(uniform.pattern.groups["fold"])
    passive = np.setdiff1d(folds, np.concatenate(uniform.feedback_creases))
    # Table 5.1: k_b = 0.2525 (appendix units = 1e-3 N/rad in SI), actuated creases 1
    np.testing.assert_allclose(p.hinge_k[passive], 0.2525e-3)
    np.testing.assert_allclose(p.hinge_k[np.concatenate(uniform.feedback_creases)], 1e-3)
    drawn = OrigamiReservoir(pat, crease_k_range=(0.005, 0.5), **kw)
    k = lattice_parameters(drawn.pattern, drawn.scene).hinge_k[passive]
    assert np.all((k >= 0.005e-3) & (k <= 0.5e-3)) and np.std(k) > 0.05e-3
    again = OrigamiReservoir(pat, crease_k_range=(0.005, 0.5), **kw)
    np.testing.assert_array_equal(
        lattice_parameters(again.pattern, again.scene).hinge_k, lattice_parameters(
            drawn.pattern, drawn.scene).hinge_k)
    # the crease choice does not depend on the stiffness draw
    for a, b in zip(uniform.feedback_creases, drawn.feedback_creases):
        np.testing.assert_array_equal(a, b)
    with pytest.raises(ValueError, match="crease_k_range"):
        OrigamiReservoir(pat, crease_k_range=(0.5, 0.005), **kw)
    with pytest.raises(ValueError, match="crease_k_range"):
        OrigamiReservoir(pat, n_feedback=2, seed=3, input_fraction=0, material="table",
                         crease_k_range=(0.005, 0.5))
