"""The robustness checks of optimised designs (issue 16): they run on the readout the
optimiser scored, and the modulation checks measure the modulated cycle's amplitude."""

import numpy as np
import pytest

from origami_mj.optimize.checks import envelope_windows, modulation_robustness
from origami_mj.optimize.objective import evaluate, train_design
from origami_mj.optimize.tasks import task_api
from origami_mj.reservoir.tasks import modulation_epsilon, quadratic_limit_cycle


def test_checks_train_the_readout_the_optimiser_scored():
    # the 1000 s checks once retrained without the training noise: another readout
    from threadpoolctl import threadpool_limits

    api = task_api("quadratic", smoke=True)
    d = api.decode(api.x0)
    rec = evaluate(d, 3)
    with threadpool_limits(limits=1):
        out = train_design(d, 3)
    assert out["mse"] == rec["mse"]
    with threadpool_limits(limits=1):
        other = train_design(d, 4)  # another noise draw: another readout
    assert other["mse"] != rec["mse"]


@pytest.mark.slow
def test_envelope_windows_measure_the_amplitude_against_the_modulated_ode():
    dt = 0.01
    t = 200.0 + np.arange(int(300.0 / dt)) * dt  # absolute times: epsilon switches inside
    x0 = (0.3, -0.4)
    ref = quadratic_limit_cycle(t - t[0], x0=x0, epsilon=lambda tt: modulation_epsilon(tt + t[0]))
    w = envelope_windows(t, ref, modulation_epsilon, dt, window=100.0)
    assert len(w["ratio"]) == 3
    assert np.allclose(w["ratio"], 1.0, atol=1e-9)
    half = envelope_windows(t, np.vstack([ref[:1], 0.5 * ref[1:]]), modulation_epsilon, dt)
    # the restarted reference starts at the same point, the signal is half its size
    assert np.allclose(half["ratio"][1:], 0.5, atol=0.02)
    # a cycle whose amplitude ignores epsilon is off in the windows where epsilon is high
    const = quadratic_limit_cycle(t - t[0], x0=x0, epsilon=2.0)
    wc = envelope_windows(t, const, modulation_epsilon, dt)
    assert np.max(np.abs(np.asarray(wc["ratio"]) - 1.0)) > 0.1


@pytest.mark.slow
def test_modulation_robustness_runs_its_three_checks_on_the_trained_readout():
    api = task_api("modulation", smoke=True)
    d = api.decode(api.x0)
    out = modulation_robustness(d, 0, seconds=60.0, after=40.0, window=30.0)
    assert set(out) == {"tol", "keeps", "failure", "from_rest"}
    keeps = out["keeps"]
    assert "diverged" not in keeps and len(keeps["ratio"]) == 2
    # the scored closed loop tracks the modulated cycle; continued, its first window does
    assert np.all(np.abs(np.asarray(keeps["ratio"][0]) - 1.0) < 0.2)
    for k, verdict in (("keeps", "kept"), ("failure", "survived"), ("from_rest", "recovered")):
        assert isinstance(out[k][verdict], bool)
    with pytest.raises(ValueError, match="task="):
        modulation_robustness(task_api("quadratic", smoke=True).decode(
            task_api("quadratic", smoke=True).x0))


def test_modulation_failure_check_needs_a_window_and_a_settling_time():
    api = task_api("modulation", smoke=True)
    d = api.decode(api.x0)
    # 10 s outage + 25 s after: 5 s after settling, one short window, not a vacuous pass
    out = modulation_robustness(d, 0, seconds=30.0, after=25.0, window=30.0)
    f = out["failure"]
    assert "diverged" in f or len(f["ratio"]) == 1
    with pytest.raises(ValueError, match="after="):
        modulation_robustness(d, 0, seconds=30.0, after=15.0)


def test_study_design_reproduces_a_random_modulation_design():
    from origami_mj.optimize.encoding import study_design

    d = study_design("modulation", 7, smoke=True)
    fb = set(d["feedback_creases"][0]) | set(d["feedback_creases"][1])
    assert d["input_creases"] and not fb & set(d["input_creases"])
    rec = evaluate(d, 7)
    assert rec["error"] is None and rec["mse"] is not None
