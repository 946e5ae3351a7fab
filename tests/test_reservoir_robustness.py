"""Robustness of the closed-loop limit cycles (5.3.2): recovery from rest, long runs, and
the 10 s sensor / actuator failure, on 7x7 sheets (appendix material, 2 ms steps).

``ORIGAMI_LONG=1`` runs the dissertation's 1000 s instead of the CI-sized 100 s.
"""

import os

import numpy as np
import pytest

from origami_mj.reservoir.robustness import (
    cycle_stats,
    failure_test,
    long_run,
    pattern_reservoir,
    reference_cycle,
    shifted_mse,
)
from origami_mj.reservoir.sheet import baseline_pattern
from origami_mj.reservoir.tasks import sample_times, van_der_pol

LONG_SECONDS = 1000.0 if os.environ.get("ORIGAMI_LONG") == "1" else 100.0


def _trained(sensors, seed):
    res, _tr = pattern_reservoir(baseline_pattern(7, 7), "vanderpol", sensors=sensors,
                                 seed=seed, train_seconds=60.0, washout=15.0, train=35.0)
    return res, res.sim.get_state()


@pytest.fixture(scope="module")
def all_sensors():
    """N_s = N: every fold crease of the 7x7 sheet is a sensor."""
    return _trained("all", 1)


@pytest.fixture(scope="module")
def feedback_sensors():
    """N_s = N_a = 0.3 N: only the feedback creases are sensors."""
    return _trained("feedback", 2)


def test_cycle_measures_on_known_signals():
    dt = 0.01
    t = sample_times(50.0, dt)
    y = np.column_stack([2 * np.sin(2 * np.pi * t / 5.0), np.sin(4 * np.pi * t / 5.0)])
    amp, period = cycle_stats(y, dt)
    np.testing.assert_allclose(amp, [4.0, 2.0], rtol=1e-3)
    assert period == pytest.approx(5.0, abs=0.02)       # the joint period of a 1:2 curve
    assert np.isnan(cycle_stats(np.ones((100, 2)), dt)[1])
    ref = y
    e, s = shifted_mse(y[137:1137], ref, 500)
    assert s == 137 and e == pytest.approx(0.0, abs=1e-24)
    _z, amp, period = reference_cycle("vanderpol", dt)
    assert period == pytest.approx(6.663, abs=0.02)
    np.testing.assert_allclose(amp, np.ptp(van_der_pol(sample_times(200.0))[-5000:], axis=0),
                               rtol=1e-3)


def test_without_a_failure_the_loop_is_the_reservoirs_closed_loop(all_sensors):
    res, end = all_sensors
    res.sim.set_state(end)
    ref = res.closed_loop(3.0)
    res.sim.set_state(end)
    f = failure_test(res, seconds_before=3.0, failure_seconds=0.0, seconds_after=0.0)
    np.testing.assert_allclose(f.outputs, ref.outputs, rtol=0, atol=1e-12)
    np.testing.assert_array_equal(f.outputs, f.shadow)
    res.sim.set_state(end)


@pytest.mark.parametrize("setup", ["all_sensors", "feedback_sensors"])
@pytest.mark.slow
def test_recovers_the_limit_cycle_from_total_rest_and_stays_on_it(setup, request):
    res, end = request.getfixturevalue(setup)
    run = long_run(res, LONG_SECONDS, "vanderpol", window=20.0, tol=0.2)
    res.sim.set_state(end)
    s = run.summary()
    assert s["finite"]
    # it starts from total rest: the first output is the readout on the rest angles
    np.testing.assert_allclose(run.outputs[0], res.readout.weights[0]
                               + res.rest_angles[res.sensors] @ res.readout.weights[1:],
                               rtol=0, atol=1e-9)
    assert s["stays_on_cycle"], s
    assert s["recovery_time_s"] is not None and s["recovery_time_s"] < 20.0
    # every window after recovery: amplitude within 20 % of the target's, period within 5 %
    rec = int(round(s["recovered_at_s"] / 20.0))
    ratio = run.amplitude[rec:] / run.target_amplitude
    assert np.all(np.abs(ratio - 1) < 0.2)
    assert np.all(np.abs(run.period[rec:] / run.target_period - 1) < 0.05)
    assert np.all(np.abs(s["amplitude_drift"]) < 0.1) and abs(s["period_drift"]) < 0.05


@pytest.mark.parametrize("setup", ["all_sensors", "feedback_sensors"])
def test_recovers_after_a_10_s_sensor_and_actuator_failure(setup, request):
    res, end = request.getfixturevalue(setup)
    res.sim.set_state(end)
    f = failure_test(res, seconds_before=20.0, failure_seconds=10.0, seconds_after=40.0,
                     sensors="all", task="vanderpol")
    res.sim.set_state(end)
    m = f.summary()
    assert m["finite"] and np.all(np.isfinite(f.outputs)) and np.all(np.isfinite(f.shadow))
    during = f.phases["during"]
    assert during.stop - during.start == 1000 and f.failed.sum() == 1000
    # the feedback creases get z = 0 and the readout sees zero sensors: its bias
    np.testing.assert_array_equal(f.fed[during], 0.0)
    np.testing.assert_allclose(f.outputs[during], np.broadcast_to(
        res.readout.weights[0], f.outputs[during].shape), rtol=0, atol=1e-12)
    assert not np.any(f.fed[f.phases["after"]] == 0.0)
    # on the cycle before, far off during, back on it (up to a phase shift) after
    assert m["mse_shifted_before"] < 0.05
    assert m["mse_during"] > 100 * m["mse_shifted_before"]
    assert m["recovered"], m
    assert np.all(np.abs(np.array(m["amplitude_ratio"]) - 1) < 0.2)
    assert abs(m["period_ratio"] - 1) < 0.05
    assert m["mse_shifted_recovered"] < 0.05
    assert m["mse_shifted_recovered"] <= m["mse_after"]
    assert 0 <= m["shift_s"] <= m["target_period_s"] + 0.01


def test_failing_only_the_feedback_sensors_keeps_the_other_sensors_reading(all_sensors):
    res, end = all_sensors
    res.sim.set_state(end)
    f = failure_test(res, seconds_before=5.0, failure_seconds=10.0, seconds_after=35.0,
                     sensors="feedback")
    res.sim.set_state(end)
    m = f.summary()
    assert m["n_failed_sensors"] == sum(map(len, res.feedback_creases)) < m["n_sensors"]
    during = f.phases["during"]
    np.testing.assert_array_equal(f.fed[during], 0.0)
    assert np.ptp(f.outputs[during], axis=0).min() > 1e-3   # not just the bias
    assert m["finite"] and m["recovered"], m


@pytest.mark.parametrize("kwargs, name", [
    ({"sensors": "some"}, "sensors"), ({"failure_seconds": -1.0}, "failure_seconds"),
    ({"seconds_before": float("nan")}, "seconds_before")])
def test_invalid_failure_parameters_are_named(all_sensors, kwargs, name):
    with pytest.raises(ValueError, match=name):
        failure_test(all_sensors[0], **kwargs)


def test_invalid_long_run_parameters_are_named(all_sensors):
    res, _ = all_sensors
    with pytest.raises(ValueError, match="seconds"):
        long_run(res, -1.0)
    with pytest.raises(ValueError, match="window"):
        long_run(res, 50.0, window=5.0)
    with pytest.raises(ValueError, match="sensors"):
        pattern_reservoir(baseline_pattern(3, 3), sensors="none")


@pytest.mark.slow
def test_example_smoke(tmp_path):
    import importlib.util
    import json

    path = os.path.join(os.path.dirname(__file__), "..", "examples", "reservoir_robustness.py")
    spec = importlib.util.spec_from_file_location("reservoir_robustness", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    summary = mod.main(["--smoke", "--json", "--out", str(tmp_path)])
    assert summary["long_run"].keys() == {"vanderpol"}
    assert summary["failure"].keys() == {"all", "feedback"}
    assert summary["long_run"]["vanderpol"]["finite"]
    assert os.path.getsize(tmp_path / "robustness.png") > 1000
    text = (tmp_path / "robustness_summary.json").read_text()
    assert "NaN" not in text and json.loads(text) == summary
