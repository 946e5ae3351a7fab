"""Output modulation (5.3.3) and the hybrid modulation + input-sensing task (5.3.4).

Small sheets (5x5, appendix material, the only one whose closed loop works) and a fast
square-wave epsilon(t) (levels 1 and 3, switching every 20 s) so that a few minutes of
simulated time run in seconds.
"""

import numpy as np
import pytest

from origami_mj.reservoir.experiments import (
    amplitude_envelope,
    run_hybrid,
    run_modulation,
)
from origami_mj.reservoir.sheet import baseline_pattern
from origami_mj.reservoir.tasks import (
    quadratic_limit_cycle,
    sample_times,
    switching_epsilon,
)

EPS = lambda t: switching_epsilon(t, period=40.0, low=1.0, high=3.0)
KW = dict(seed=1, train_seconds=200.0, washout=15.0, closed_seconds=80.0, epsilon=EPS)


@pytest.fixture(scope="module")
def hybrid():
    return run_hybrid(baseline_pattern(5, 5), **KW)


def _level_amplitudes(out, dt, period=40.0):
    """Peak-to-peak of x1 in each half period (level of epsilon), after a settling third."""
    s = out["_series"]
    tc = s["closed_time"] - s["closed_time"][0]
    rows = []
    for k in range(int(round((tc[-1] + dt) / (period / 2)))):
        m = (tc >= k * period / 2 + period / 6) & (tc < (k + 1) * period / 2)
        rows.append((float(np.mean(s["epsilon"][m])), np.ptp(s["closed_output"][m], axis=0),
                     np.ptp(s["closed_reference"][m], axis=0)))
    return rows


def test_the_quadratic_cycle_shrinks_as_epsilon_grows():
    """Eq. 5.18 itself: the reference the modulated reservoir is judged against."""
    t = sample_times(40.0)
    amp = [np.ptp(quadratic_limit_cycle(t, epsilon=e)[-2000:, 0]) for e in (1.0, 2.0, 3.0)]
    assert amp[0] > amp[1] > amp[2] and amp[0] - amp[2] > 0.5


@pytest.mark.slow
def test_modulated_closed_loop_amplitude_follows_epsilon():
    out = run_modulation(baseline_pattern(5, 5), **KW)
    assert out["diverged"] is None and out["task"] == "modulation"
    rows = _level_amplitudes(out, out["sample_period_s"])
    assert len(rows) == 4
    hi = [amp for e, amp, _ in rows if e == 3.0]
    lo = [amp for e, amp, _ in rows if e == 1.0]
    assert hi and lo
    # every low-epsilon window has a clearly larger x1 amplitude than every high one
    assert min(a[0] for a in lo) > max(a[0] for a in hi) + 0.3
    for _e, amp, ref in rows:                      # and the amplitude is the target's
        np.testing.assert_allclose(amp, ref, rtol=0.12)
    c_eps = out["envelope_corr_epsilon"]
    c_ref = out["envelope_corr_reference"]
    assert c_eps[0] < -0.7                          # bigger epsilon, smaller cycle
    assert c_ref[0] > 0.8
    assert np.isfinite(out["mse"])   # phase drift dominates it on a 5x5 sheet (~0.25)


@pytest.mark.slow
def test_hybrid_senses_the_input_while_generating_the_modulated_cycle(hybrid):
    out = hybrid
    assert out["diverged"] is None and out["task"] == "hybrid"
    s = out["sensed_input"]
    # the extra readout (not fed back) tracks u = 0.5 eps far better than any constant
    assert s["mse_closed_loop"] < 0.02 * s["mse_constant_predictor"]
    assert s["mse_closed_loop"] < 0.01 * s["mse_zero_predictor"]
    assert s["corr_closed_loop"] > 0.98
    assert out["_series"]["sensed_input"].shape == out["_series"]["epsilon"].shape
    # the modulation outputs still follow epsilon
    assert out["envelope_corr_epsilon"][0] < -0.7
    assert out["envelope_corr_reference"][0] > 0.8
    assert len(out["train"]["mse_test"]) == 3


def test_amplitude_envelope_of_a_known_signal():
    dt = 0.01
    t = np.arange(0, 40, dt)
    a = np.where(t < 20, 2.0, 0.5)
    y = a * np.sin(2 * np.pi * t)
    env = amplitude_envelope(y, dt, window=2.0)
    np.testing.assert_allclose(env[200:1800], 4.0, atol=0.01)
    np.testing.assert_allclose(env[2200:3800], 1.0, atol=0.01)
    with pytest.raises(ValueError, match="window"):
        amplitude_envelope(y, dt, window=0.0)


def test_invalid_modulation_parameters_are_named():
    with pytest.raises(ValueError, match="epsilon"):
        run_modulation(baseline_pattern(3, 3), epsilon=2.0)
    with pytest.raises(ValueError, match="input_scale"):
        run_modulation(baseline_pattern(3, 3), epsilon=EPS, input_scale=0.0)
    with pytest.raises(ValueError, match="period"):
        switching_epsilon(np.arange(3.0), period=-1.0)
