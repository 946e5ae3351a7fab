"""Window-by-window report of a ground robot's closed loop (does the gait hold?).

A closed loop that holds its limit cycle has the same shape error and the same phase
pattern in its last minute as in its first. :func:`windowed_report` cuts a run into
consecutive windows and measures, in each, the outputs' phase-aligned MSE against the
reference signals (the best time shift within one period, per window: a constant phase
offset is not an error, a frequency error shows as growth within the window), the plain
MSE, and optionally the phase lags of some signals (crease groups, commands) against the
expected lags. Any robot with a :class:`~origami_mj.robots.reservoir_robot.RobotRun` can
use it (the Miura crawler and the quadruped).

Units: s, rad.
"""

from __future__ import annotations

import math

import numpy as np

from origami_mj.patterns.pattern import require

__all__ = ["window_slices", "windowed_report"]


def window_slices(n_samples: int, dt: float, window_seconds: float) -> list:
    """Consecutive sample slices of ``min(window_seconds, n_samples dt)`` s each.

    A trailing part shorter than a window is left out (its statistics would not be
    comparable); a run shorter than one window is one window.
    """
    require(isinstance(n_samples, (int, np.integer)) and n_samples >= 2, "n_samples",
            n_samples, "an integer >= 2")
    require(math.isfinite(dt) and dt > 0, "dt", dt, "> 0 s and finite")
    require(math.isfinite(window_seconds) and window_seconds > 0, "window_seconds",
            window_seconds, "> 0 s and finite")
    n = min(int(n_samples), max(2, int(round(window_seconds / dt))))
    return [slice(k * n, (k + 1) * n) for k in range(int(n_samples) // n)]


def windowed_report(run, targets, window_seconds: float = 60.0, frequency: float = 1.0,
                    signals=None, expected_lags=None) -> list:
    """Per-window closed-loop numbers of ``run``.

    Args:
        run: a :class:`~origami_mj.robots.reservoir_robot.RobotRun` (``time`` and
            ``outputs`` are used), sampled every ``run.time[1] - run.time[0]`` s.
        targets: function t (s, (T,)) -> (T, k) reference signals continued in time.
        window_seconds: s per window (the run's length if it is shorter).
        frequency: Hz of the reference signals (the phase alignment searches one period,
            the lags are measured at this frequency).
        signals: optional (T, g) signals whose phase lags against column 0 are measured
            per window (e.g. crease-group folds), with ``expected_lags`` ((g - 1,), rad).

    Returns:
        One dict per window: ``start``, ``stop`` (s from the run's start), ``mse`` (no
        alignment), ``mse_phase_aligned``, ``amplitude`` (half the peak-to-peak of each
        output); with ``signals``: ``phase_lags`` (rad) and, with ``expected_lags``,
        ``lag_errors`` (rad, wrapped to (-pi, pi]) and ``max_lag_error``.
    """
    from .reservoir_robot import phase_aligned_mse, phase_lags

    t = np.asarray(run.time, dtype=float)
    y = np.asarray(run.outputs, dtype=float)
    require(len(t) >= 2 and y.shape[0] == len(t), "run", (len(t), y.shape),
            "a run with >= 2 samples and one output row per sample")
    require(math.isfinite(frequency) and frequency > 0, "frequency", frequency,
            "> 0 Hz and finite")
    dt = float(t[1] - t[0])
    sig = None if signals is None else np.asarray(signals, dtype=float)
    if sig is not None:
        require(sig.ndim == 2 and sig.shape[0] == len(t), "signals", sig.shape,
                f"({len(t)}, g)")
    exp = None if expected_lags is None else np.asarray(expected_lags, dtype=float)
    if exp is not None:
        require(sig is not None and exp.shape == (sig.shape[1] - 1,), "expected_lags",
                None if exp is None else exp.shape, "one lag per signal column after the "
                "first (signals required)")
    out = []
    for sl in window_slices(len(t), dt, window_seconds):
        ref = np.asarray(targets(t[sl]), dtype=float)[:, :y.shape[1]]
        row = {
            "start": float(t[sl][0] - t[0]),
            "stop": float(t[sl][-1] - t[0] + dt),
            "mse": float(np.mean((y[sl] - ref) ** 2)),
            "mse_phase_aligned": phase_aligned_mse(y[sl], t[sl], targets, frequency, dt),
            "amplitude": (np.ptp(y[sl], axis=0) / 2).tolist(),
        }
        if sig is not None:
            lags = phase_lags(sig[sl], dt, frequency)[1:]
            row["phase_lags"] = lags.tolist()
            if exp is not None:
                err = np.angle(np.exp(1j * (lags - exp)))
                row["lag_errors"] = err.tolist()
                row["max_lag_error"] = float(np.abs(err).max()) if err.size else 0.0
        out.append(row)
    return out
