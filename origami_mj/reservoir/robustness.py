"""Robustness of closed-loop limit cycles (Section 5.3.2, "Stability and robustness").

* :func:`long_run`: the trained reservoir started from total rest in closed loop and run
  for ``seconds`` (the dissertation: > 1000 s); per-window amplitude, period and
  phase-aligned MSE against the target's limit cycle, whether and when it got onto the
  cycle and whether it stayed there (amplitude / period drift).
* :func:`failure_test`: the sensor / actuator failure test of Fig. 5.4(e): normal closed
  loop for ``seconds_before``, then for ``failure_seconds`` (10 s) every feedback signal
  is zero (the feedback creases get z = 0, i.e. their rest angles go back to phi0) and the
  readout's sensor inputs read zero, then normal closed loop again for ``seconds_after``.
  MSE before / during / after against the target (plain, and after the best time shift
  within one target period, since the phase after recovery is not the target's), and
  the amplitude / period of the recovered cycle against the target's.
* :func:`pattern_reservoir`: the two set-ups the dissertation tests, ``sensors='all'``
  (N_s = N, every fold crease a sensor) and ``sensors='feedback'`` (N_s = N_a = 0.3 N,
  the feedback creases only), trained on a pattern task.

The closed loop is :meth:`OrigamiReservoir.run_closed_loop`, the same engine as
:meth:`OrigamiReservoir.closed_loop`, given a per-sample failure mask: on a failed sample
the readout's input (the sensor vector, and the delayed copies of it when the readout
multiplexes) is zeroed on the failed sensors, and the feedback ctrl is 0.

During a failure the readout's output is w0 + (zeroed sensors) W (the bias alone when every
sensor fails); the output the readout *would* give on the true crease angles is kept as
``shadow`` (the trajectory "far away from the target" of Fig. 5.4(e)).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field

import numpy as np


from .readout import combined_mse
from .tasks import pattern_target, sample_times

__all__ = ["FailureResult", "LongRunResult", "cycle_stats", "failure_test", "long_run",
           "pattern_reservoir", "reference_cycle", "shifted_mse"]


# -- the closed loop with a failure mask ------------------------------------------------------
def _closed_loop(res, n: int, fail=None, failed_sensors=None, from_rest: bool = False,
                 keep_states: bool = True, max_output: float = 1e3, check_every: int = 100):
    """``n`` closed-loop samples; ``fail`` (n,) bool marks failed samples.

    Returns (times, outputs, shadow, fed, states): outputs z*(t_j) the readout produced
    (on the zeroed sensors when failed), shadow the readout on the true angles, fed the
    feedback values applied over [t_j, t_j + T_s), states the true angles (or None).
    """
    if from_rest:
        res.sim.reset()
    return res.run_closed_loop(n, fail=fail, failed_sensors=failed_sensors,
                               max_output=max_output, check_every=check_every,
                               keep_states=keep_states)


# -- limit-cycle measures ---------------------------------------------------------------------
def cycle_stats(y, dt: float, hysteresis: float = 0.1):
    """(amplitude (k,), period s) of a periodic signal ``y`` (T, k) sampled every ``dt``.

    Amplitude: peak-to-peak per output. Period: the mean interval between upward
    crossings of each output's mid-range (with a ``hysteresis`` band of that fraction of
    its amplitude), the largest over the outputs (the joint period, e.g. Lissajous 1:2);
    NaN when an output crosses fewer than twice.
    """
    y = np.asarray(y, dtype=float)
    if y.ndim == 1:
        y = y[:, None]
    amp = np.ptp(y, axis=0) if len(y) else np.full(y.shape[1], np.nan)
    periods = []
    for i in range(y.shape[1]):
        x = y[:, i]
        if not len(x) or amp[i] <= 0 or not np.isfinite(amp[i]):
            return amp, float("nan")
        mid, h = 0.5 * (x.max() + x.min()), 0.5 * hysteresis * amp[i]
        ups, armed = [], False
        for j, v in enumerate(x):
            if v < mid - h:
                armed = True
            elif armed and v >= mid:
                ups.append(j)
                armed = False
        if len(ups) < 2:
            return amp, float("nan")
        periods.append(np.mean(np.diff(ups)) * dt)
    return amp, float(max(periods))


def reference_cycle(task: str, sample_period: float = 0.01, seconds: float = 100.0,
                    warmup: float = 100.0):
    """The target on its limit cycle: (samples (T, 2), amplitude (2,), period s).

    ``task`` as :func:`pattern_target`, integrated for ``warmup + seconds`` and the first
    ``warmup`` s dropped (the ODEs start off the cycle).
    """
    z, amp, period = _cycle(str(task), float(sample_period), float(seconds), float(warmup))
    return z.copy(), amp.copy(), period


@functools.lru_cache(maxsize=16)
def _cycle(task, sample_period, seconds, warmup):
    t = sample_times(warmup + seconds, sample_period)
    z = pattern_target(task, t)[int(round(warmup / sample_period)):]
    amp, period = cycle_stats(z, sample_period)
    return z, amp, period


def shifted_mse(output, reference, max_shift: int):
    """min over s in [0, max_shift] of the combined MSE of ``output`` vs ``reference[s:s+T]``.

    Returns (mse, s). ``reference`` must have at least T + max_shift rows.
    """
    y = np.asarray(output, dtype=float)
    ref = np.asarray(reference, dtype=float)
    T = len(y)
    if len(ref) < T + max_shift:
        raise ValueError(f"reference has {len(ref)} rows: needs {T + max_shift}")
    best, arg = np.inf, 0
    for s in range(max_shift + 1):
        e = combined_mse(ref[s:s + T], y)
        if e < best:
            best, arg = e, s
    return float(best), int(arg)


def _cycle_reference(task, dt, rows):
    """The target cycle with enough rows for ``rows`` samples and shifts up to a period."""
    _, _, period = reference_cycle(task, dt)
    P = int(math.ceil(period / dt))
    seconds = 100.0 * max(1, math.ceil((rows + P + 10) * dt / 100.0))
    z, amp, period = reference_cycle(task, dt, seconds=seconds)
    return z, amp, period, P


# -- long run from rest ---------------------------------------------------------------------
@dataclass
class LongRunResult:
    """A closed loop from total rest, measured window by window."""

    time: np.ndarray               # (T,) s from the start of the run
    outputs: np.ndarray            # (T, k)
    window_start: np.ndarray       # (W,) s
    amplitude: np.ndarray          # (W, k) peak-to-peak per window
    period: np.ndarray             # (W,) s
    mse_shifted: np.ndarray        # (W,) best-shift MSE vs the target cycle
    target_amplitude: np.ndarray   # (k,)
    target_period: float
    tol: float
    recovered_at: float | None     # s: start of the first window from which all are on it
    stays_on_cycle: bool
    info: dict = field(default_factory=dict)

    def summary(self) -> dict:
        """JSON-able numbers; ``*_min`` / ``*_max`` / ``*_range`` skip the first window
        (the transient from rest)."""
        ratio = self.amplitude / self.target_amplitude
        on = ~np.isnan(self.period)
        return {
            "seconds": float(self.time[-1] - self.time[0] + (self.time[1] - self.time[0])),
            "window_s": float(self.window_start[1] - self.window_start[0])
            if len(self.window_start) > 1 else None,
            "target_amplitude": self.target_amplitude.tolist(),
            "target_period_s": self.target_period, "tol": self.tol,
            "recovered_at_s": self.recovered_at, "stays_on_cycle": self.stays_on_cycle,
            "amplitude_ratio_first": ratio[0].tolist(), "amplitude_ratio_last": ratio[-1].tolist(),
            "amplitude_ratio_min": np.nanmin(ratio[1:], axis=0).tolist() if len(ratio) > 1 else None,
            "amplitude_ratio_max": np.nanmax(ratio[1:], axis=0).tolist() if len(ratio) > 1 else None,
            "period_ratio_last": float(self.period[-1] / self.target_period),
            "period_ratio_range": [float(np.nanmin(self.period[on][1:]) / self.target_period),
                                   float(np.nanmax(self.period[on][1:]) / self.target_period)]
            if on.sum() > 1 else None,
            "mse_shifted_last": float(self.mse_shifted[-1]),
            "mse_shifted_max_after_recovery": self.info.get("mse_shifted_max_after_recovery"),
            "recovery_time_s": self.info.get("recovery_time_s"),
            "drift_from_s": self.info.get("drift_from_s"),
            "amplitude_drift": self.info.get("amplitude_drift"),
            "period_drift": self.info.get("period_drift"),
            "finite": bool(np.all(np.isfinite(self.outputs))),
        }


def on_cycle(amp, period, target_amp, target_period, tol):
    """Whether each window is on the target cycle: its amplitudes and period within the
    relative tolerance ``tol`` of the target's (a finite period required)."""
    return (np.isfinite(period) & np.all(np.abs(amp / target_amp - 1) <= tol, axis=-1)
            & (np.abs(period / target_period - 1) <= tol))


def long_run(reservoir, seconds: float = 1000.0, task: str = "vanderpol",
             window: float | None = None, tol: float = 0.2, from_rest: bool = True,
             keep_every: int = 1) -> LongRunResult:
    """Closed loop from total rest for ``seconds``; does it reach the cycle and stay there?

    Windows of ``window`` s (default: 5 target periods, at least 20 s) get the
    peak-to-peak amplitude per output, the period (:func:`cycle_stats`) and the MSE
    against the target's limit cycle after the best shift within one period. A window
    is on the cycle when every amplitude and the period are within ``tol`` (relative) of
    the target's. ``recovered_at``: start of the first window after which every window is
    on the cycle (None if the last one is not); ``stays_on_cycle``: that happened and the
    run has at least two windows after it. ``info['recovery_time_s']``: the same at
    one-period resolution on the amplitudes alone. Drifts (in ``info``): last window minus
    the first on-cycle window that starts after ``recovery_time_s`` (``drift_from_s``),
    relative to the target's amplitude / period; ``mse_shifted_max_after_recovery`` over
    the same windows. Raises
    :class:`DivergenceError` if the loop blows up. ``keep_every`` thins the stored outputs.
    """
    if not np.isfinite(seconds) or seconds <= 0:
        raise ValueError(f"seconds={seconds!r} is invalid: must be > 0 and finite")
    dt = reservoir.sample_period
    _, target_amp, target_period = reference_cycle(task, dt)
    if window is None:
        window = max(20.0, 5 * target_period)
    if not np.isfinite(window) or window <= 2 * target_period:
        raise ValueError(f"window={window!r} is invalid: must exceed two target periods "
                         f"({2 * target_period:.3g} s)")
    n = int(round(seconds / dt))
    nw = int(round(window / dt))
    if n < nw:
        raise ValueError(f"seconds={seconds!r} is invalid: shorter than one window ({window:g} s)")
    times, out, _s, _f, _st = _closed_loop(reservoir, n, from_rest=from_rest, keep_states=False)
    ref, _, _, P = _cycle_reference(task, dt, nw)
    starts = np.arange(0, n - nw + 1, nw)
    amps, pers, errs = [], [], []
    for s in starts:
        a, p = cycle_stats(out[s:s + nw], dt)
        amps.append(a)
        pers.append(p)
        errs.append(shifted_mse(out[s:s + nw], ref, P)[0])
    amps, pers, errs = np.array(amps), np.array(pers), np.array(errs)
    on = on_cycle(amps, pers, target_amp, target_period, tol)
    rec = None
    if on[-1]:
        i = len(on) - 1
        while i > 0 and on[i - 1]:
            i -= 1
        rec = i
    # time to recovery at one-period resolution: start of the first one-period window
    # after which every one-period window's amplitudes are within tol of the target's
    per_amp = np.array([np.ptp(out[s:s + P], axis=0) for s in range(0, n - P + 1, P)])
    per_on = np.all(np.abs(per_amp / target_amp - 1) <= tol, axis=1)
    info = {"recovery_time_s": None}
    if len(per_on) and per_on[-1]:
        i = len(per_on) - 1
        while i > 0 and per_on[i - 1]:
            i -= 1
        info["recovery_time_s"] = float(i * P * dt)
    if rec is not None:
        # drifts from the first window that starts after the transient (if any is left)
        base = rec
        if info["recovery_time_s"] is not None:
            later = np.flatnonzero((starts >= rec * nw) & (starts * dt >= info["recovery_time_s"]))
            if len(later):
                base = int(later[0])
        info["drift_from_s"] = float(starts[base] * dt)
        info["amplitude_drift"] = ((amps[-1] - amps[base]) / target_amp).tolist()
        info["period_drift"] = float((pers[-1] - pers[base]) / target_period)
        info["mse_shifted_max_after_recovery"] = float(errs[base:].max())
    t0 = times[0]
    return LongRunResult(time=(times - t0)[::keep_every], outputs=out[::keep_every],
                         window_start=starts * dt, amplitude=amps, period=pers,
                         mse_shifted=errs, target_amplitude=target_amp,
                         target_period=target_period, tol=tol,
                         recovered_at=None if rec is None else float(starts[rec] * dt),
                         stays_on_cycle=rec is not None and len(on) - rec >= 2, info=info)


# -- sensor / actuator failure --------------------------------------------------------------
@dataclass
class FailureResult:
    """Closed loop with a temporary failure of every feedback signal and sensor."""

    time: np.ndarray        # (T,) s from the start of the run
    outputs: np.ndarray     # (T, k) what the readout produced
    shadow: np.ndarray      # (T, k) the readout on the true crease angles
    fed: np.ndarray         # (T, n_feedback) the feedback actually applied
    reference: np.ndarray   # (T, k) the target restarted from the first output
    failed: np.ndarray      # (T,) bool
    phases: dict            # name -> slice: before, during, after
    metrics: dict

    def summary(self) -> dict:
        """The failure test's metrics as a JSON-ready dict."""
        return dict(self.metrics)


def failure_test(reservoir, seconds_before: float = 20.0, failure_seconds: float = 10.0,
                 seconds_after: float = 40.0, sensors: str = "all", task: str = "vanderpol",
                 from_rest: bool = False, settle: float | None = None,
                 tol: float = 0.2) -> FailureResult:
    """Closed loop, ``failure_seconds`` of sensor + feedback failure, closed loop again.

    Continues from the reservoir's current state (the end of training, as the closed
    loop does) unless ``from_rest``. During the failure every feedback group gets z = 0
    and the readout sees zeros on the failed sensors: ``sensors='all'`` every sensor
    crease of the readout, ``'feedback'`` only the sensors that are feedback creases (the
    others keep reading). For the dissertation's N_s = 0.3 N set-up (the sensors are the
    feedback creases, :func:`pattern_reservoir` with ``sensors='feedback'``) the two agree.

    Metrics (``summary()``), per phase before / during / after: ``mse`` against the target
    ODE restarted from the first closed-loop output and continued through the whole run
    (C.2's reference; the phase after recovery may be shifted), ``mse_shifted``: the best
    over time shifts within one target period (the reference being the target's limit
    cycle); and for the recovered cycle (the after phase minus its first ``settle`` s,
    default two target periods): amplitude and period, their ratios to the target's,
    ``recovered`` (every ratio within ``tol``), ``shift_s`` (the best shift, s) and
    ``mse_shifted_recovered``. ``shadow_*`` measure how far the true state went.
    """
    for name, v in (("seconds_before", seconds_before), ("failure_seconds", failure_seconds),
                    ("seconds_after", seconds_after)):
        if not np.isfinite(v) or v < 0:
            raise ValueError(f"{name}={v!r} is invalid: must be >= 0 and finite")
    if sensors not in ("all", "feedback"):
        raise ValueError(f"sensors={sensors!r} is invalid: must be 'all' or 'feedback'")
    dt = reservoir.sample_period
    nb = int(round(seconds_before / dt))
    nf = int(round(failure_seconds / dt))
    na = int(round(seconds_after / dt))
    n = nb + nf + na
    if n == 0:
        raise ValueError("the run is empty: give some seconds")
    fail = np.zeros(n, dtype=bool)
    fail[nb:nb + nf] = True
    failed_sensors = None
    if sensors == "feedback":
        fbc = np.concatenate(reservoir.feedback_creases) if reservoir.n_feedback else []
        failed_sensors = np.flatnonzero(np.isin(reservoir.sensors, fbc))
    times, out, shadow, fed, _ = _closed_loop(reservoir, n, fail, failed_sensors,
                                              from_rest=from_rest, keep_states=False)
    ref = pattern_target(task, times if task == "lissajous" else times - times[0],
                         x0=out[0])
    _, target_amp, target_period = reference_cycle(task, dt)
    phases = {"before": slice(0, nb), "during": slice(nb, nb + nf), "after": slice(nb + nf, n)}
    cyc, _, _, P = _cycle_reference(task, dt, max(nb, nf, na))
    metrics = {"task": task, "sensors": sensors, "seconds_before": nb * dt,
               "failure_seconds": nf * dt, "seconds_after": na * dt,
               "n_sensors": int(len(reservoir.sensors)),
               "n_failed_sensors": int(len(reservoir.sensors) if failed_sensors is None
                                       else len(failed_sensors)),
               "target_amplitude": target_amp.tolist(), "target_period_s": target_period,
               "finite": bool(np.all(np.isfinite(out)) and np.all(np.isfinite(shadow)))}
    for name, sl in phases.items():
        if sl.stop > sl.start:
            metrics[f"mse_{name}"] = combined_mse(ref[sl], out[sl])
            metrics[f"mse_shifted_{name}"] = shifted_mse(out[sl], cyc, P)[0]
            metrics[f"shadow_mse_shifted_{name}"] = shifted_mse(shadow[sl], cyc, P)[0]
        else:
            metrics[f"mse_{name}"] = metrics[f"mse_shifted_{name}"] = None
            metrics[f"shadow_mse_shifted_{name}"] = None
    settle = 2 * target_period if settle is None else float(settle)
    tail = out[nb + nf + int(round(settle / dt)):]
    metrics["settle_s"] = settle
    if len(tail) > 2 * P:
        amp, per = cycle_stats(tail, dt)
        e, s = shifted_mse(tail, cyc, P)
        ratio = amp / target_amp
        metrics.update({"recovered_amplitude": amp.tolist(), "recovered_period_s": per,
                        "amplitude_ratio": ratio.tolist(),
                        "period_ratio": per / target_period,
                        "mse_shifted_recovered": e, "shift_s": s * dt,
                        "recovered": bool(np.isfinite(per) and np.all(np.abs(ratio - 1) <= tol)
                                          and abs(per / target_period - 1) <= tol)})
    else:
        metrics.update({"recovered": None, "amplitude_ratio": None, "period_ratio": None})
    return FailureResult(time=times - times[0], outputs=out, shadow=shadow, fed=fed,
                         reference=ref, failed=fail, phases=phases, metrics=metrics)


# -- set-ups ----------------------------------------------------------------------------------
def pattern_reservoir(pattern=None, task: str = "vanderpol", sensors: str = "all",
                      seed: int = 0, train_seconds: float = 100.0, washout: float = 15.0,
                      train: float = 51.0, material: str = "appendix",
                      timestep: float | None = 0.002, **reservoir_kwargs):
    """A two-group feedback reservoir trained on ``task`` (as :func:`run_pattern` builds it).

    ``sensors='all'``: every fold crease is a sensor (N_s = N); ``'feedback'``: only the
    feedback creases (N_s = N_a = 0.3 N). Returns (reservoir, TrainResult); the reservoir
    is left at the end of the teacher forcing.
    """
    from .reservoir import OrigamiReservoir
    from .sheet import baseline_pattern

    if sensors not in ("all", "feedback"):
        raise ValueError(f"sensors={sensors!r} is invalid: must be 'all' or 'feedback'")
    pattern = baseline_pattern() if pattern is None else pattern
    res = OrigamiReservoir(pattern, n_feedback=2, seed=seed, input_fraction=0.0,
                           sensors="all" if sensors == "all" else "actuated",
                           material=material, timestep=timestep, **reservoir_kwargs)
    z = pattern_target(task, sample_times(train_seconds, res.sample_period))
    tr = res.train(z, washout=washout, train=train)
    return res, tr
