"""Phase measures of a gait: the lag of each signal behind the first, and the MSE of a
closed loop against its target after aligning their phases (a limit cycle may settle at
any phase)."""

from __future__ import annotations

import math

import numpy as np

__all__ = ["phase_aligned_mse", "phase_lags"]


def phase_lags(signals: np.ndarray, dt: float, frequency: float) -> np.ndarray:
    """Phase of each column relative to column 0 at ``frequency`` Hz, rad in (-pi, pi].

    A lag is positive when the column trails column 0 (x_g(t) ~ x_0(t - lag / omega)):
    the phase of the column's Fourier coefficient at omega minus column 0's, negated.
    """
    x = np.asarray(signals, dtype=float)
    x = x - x.mean(axis=0)
    t = np.arange(len(x)) * dt
    c = np.exp(-2j * math.pi * frequency * t) @ x
    lag = -(np.angle(c) - np.angle(c[0]))
    return np.angle(np.exp(1j * lag))


def phase_aligned_mse(outputs, times, target_fn, frequency: float, dt: float) -> float:
    """Mean over outputs of the MSE against ``target_fn`` shifted by the best time lag
    within one period: the limit cycle's shape error without its phase drift."""
    from origami_mj.reservoir.robustness import shifted_mse

    period = int(round(1.0 / (frequency * dt)))
    t = np.asarray(times)
    ref = target_fn(np.r_[t, t[-1] + np.arange(1, period + 1) * dt])
    y = np.asarray(outputs)
    # shifted_mse returns C.2's combined (2-norm) MSE; its square over k outputs, / k,
    # is not the mean; recompute the mean MSE at the best shift instead
    _, s = shifted_mse(y, ref, period)
    return float(np.mean((y - ref[s:s + len(y)]) ** 2))
