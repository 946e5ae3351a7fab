"""The echo-state-network baseline (origami_mj.reservoir.esn)."""

import numpy as np
import pytest

from origami_mj.reservoir.esn import (
    EchoStateNetwork,
    compare_with_origami,
    esn_emulation,
    esn_pattern,
)
from origami_mj.reservoir.readout import nmse
from origami_mj.reservoir.sheet import baseline_pattern
from origami_mj.reservoir.tasks import emulation_targets, sample_times


def test_esn_emulates_the_second_order_system_with_low_error():
    out = esn_emulation(60, seconds=40.0, seed=0)
    r = out["results"]["2nd_order"]
    assert r["nmse_test"] < 0.01      # a bias-only readout has NMSE ~ 1
    assert r["mse_test"] < 1e-4
    s = out["_series"]
    Z, test = s["targets"], s["test"]
    np.testing.assert_allclose(nmse(Z[test], s["outputs"][test])[0], r["nmse_test"])


def test_esn_is_deterministic_for_a_seed_and_differs_between_seeds():
    a, b, c = (EchoStateNetwork(30, seed=s, leak_rate=0.5) for s in (4, 4, 5))
    np.testing.assert_array_equal(a.W, b.W)
    assert not np.array_equal(a.W, c.W)
    assert max(abs(np.linalg.eigvals(a.W))) == pytest.approx(0.9)
    t = sample_times(10.0)
    u, Z = emulation_targets(t)
    ra, rb, rc = (e.train(Z, inputs=u, washout=2.0, train=6.0) for e in (a, b, c))
    np.testing.assert_array_equal(ra.readout.weights, rb.readout.weights)
    np.testing.assert_array_equal(ra.outputs, rb.outputs)
    assert not np.allclose(ra.outputs, rc.outputs)
    r1, r2 = esn_pattern("quadratic", 20, seed=3, closed_seconds=5.0), \
        esn_pattern("quadratic", 20, seed=3, closed_seconds=5.0)
    assert r1["mse"] == r2["mse"]


def test_esn_closed_loop_generates_the_quadratic_limit_cycle():
    out = esn_pattern("quadratic", 40, seed=0, closed_seconds=30.0)
    assert out["diverged"] is None
    assert out["mse"] < 1e-4
    y = out["_series"]["closed_output"][-1000:]
    ref = out["_series"]["closed_reference"][-1000:]
    np.testing.assert_allclose(np.ptp(y, axis=0), np.ptp(ref, axis=0), rtol=0.05)


def test_closed_loop_continues_teacher_forcing_with_its_own_outputs():
    esn = EchoStateNetwork(15, n_inputs=0, n_feedback=2, seed=1, leak_rate=0.1)
    from origami_mj.reservoir.tasks import quadratic_limit_cycle
    z = quadratic_limit_cycle(sample_times(20.0))
    esn.train(z, washout=2.0, train=15.0)
    cl = esn.closed_loop(3.0, from_rest=True)
    X = esn.teacher_forced(cl.outputs)
    np.testing.assert_allclose(X, cl.states, atol=1e-12)


def test_compare_with_origami_uses_the_same_number_of_states():
    out = compare_with_origami("emulation", baseline_pattern(5, 5), seed=0, seconds=20.0,
                               origami_kwargs={"input_gain": 10.0})
    assert out["n_states"] == out["origami"]["sensors"] == out["esn"]["n_reservoir"] == 24
    for m in ("origami", "esn"):
        assert set(out["mse"][m]) == {"2nd_order", "10th_order", "volterra"}
        assert all(np.isfinite(v) and v >= 0 for v in out["mse"][m].values())


@pytest.mark.parametrize("kwargs, name", [
    ({"n_reservoir": 0}, "n_reservoir"), ({"n_reservoir": 5, "leak_rate": 0.0}, "leak_rate"),
    ({"n_reservoir": 5, "spectral_radius": -1.0}, "spectral_radius"),
    ({"n_reservoir": 5, "density": 1.5}, "density"),
    ({"n_reservoir": 5, "input_scaling": float("nan")}, "input_scaling")])
def test_invalid_esn_parameters_are_named(kwargs, name):
    with pytest.raises(ValueError, match=name):
        EchoStateNetwork(**kwargs)


def test_untrained_esn_refuses_the_closed_loop_and_unknown_tasks():
    with pytest.raises(RuntimeError, match="train"):
        EchoStateNetwork(5, n_feedback=2).closed_loop(1.0)
    with pytest.raises(ValueError, match="task"):
        compare_with_origami("juggling")
