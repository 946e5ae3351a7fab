"""The window-by-window closed-loop report shared by the ground robots."""

import math
from types import SimpleNamespace

import numpy as np
import pytest

from origami_mj.robots.windows import window_slices, windowed_report


def _sines(f, phases):
    return lambda t: np.column_stack([np.sin(2 * math.pi * f * np.asarray(t) + p)
                                      for p in phases])


def test_a_frequency_error_grows_the_windows_and_an_offset_does_not():
    dt, f = 0.01, 0.5
    t = np.arange(int(300 / dt)) * dt
    target = _sines(f, [0.0, math.pi / 2])
    offset = SimpleNamespace(time=t, outputs=_sines(f, [0.4, 0.4 + math.pi / 2])(t))
    fast = SimpleNamespace(time=t, outputs=_sines(f * 1.002, [0.0, math.pi / 2])(t))
    w_off = windowed_report(offset, target, 60.0, f)
    w_fast = windowed_report(fast, target, 60.0, f)
    assert len(w_off) == len(w_fast) == 5
    # a constant phase offset is aligned away in every window
    assert max(w["mse_phase_aligned"] for w in w_off) < 1e-4
    assert min(w["mse"] for w in w_off) > 0.05
    # a 0.2 % fast loop drifts 0.75 rad within each minute: every window shows it, alike
    pm = [w["mse_phase_aligned"] for w in w_fast]
    assert min(pm) > 5e-3 and max(pm) < 2 * min(pm)
    assert np.allclose([w["amplitude"] for w in w_fast], 1.0, atol=1e-3)


def test_lag_errors_against_the_expected_ladder():
    dt, f = 0.01, 0.5
    t = np.arange(int(120 / dt)) * dt
    run = SimpleNamespace(time=t, outputs=_sines(f, [0.0])(t))
    sig = _sines(f, [0.0, -math.pi / 2 - 0.1, -math.pi])(t)
    w = windowed_report(run, _sines(f, [0.0]), 60.0, f, signals=sig,
                        expected_lags=[math.pi / 2, math.pi])
    assert len(w) == 2
    for row in w:
        assert np.allclose(row["lag_errors"], [0.1, 0.0], atol=1e-6)
        assert np.isclose(row["max_lag_error"], 0.1, atol=1e-6)


def test_window_slices_drop_the_short_tail_and_cover_short_runs():
    assert window_slices(650, 0.1, 20.0) == [slice(0, 200), slice(200, 400), slice(400, 600)]
    assert window_slices(50, 0.1, 60.0) == [slice(0, 50)]
    with pytest.raises(ValueError, match="window_seconds"):
        window_slices(100, 0.1, float("nan"))
    with pytest.raises(ValueError, match="dt"):
        window_slices(100, 0.0, 1.0)
