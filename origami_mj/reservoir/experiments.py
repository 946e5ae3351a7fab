"""The Section 5.3 experiments as functions returning plain results (for scripts and CLI).

* :func:`run_emulation` (5.3.1): drive the input creases with u(t) from rest, washout,
  fit three readouts in parallel (2nd-order, 10th-order, Volterra), test on the rest.
  Dissertation split: 100 s = 50 s washout + 45 s training + 5 s test.
* :func:`run_pattern` (5.3.2): two feedback groups, teacher forcing for ``train_seconds``
  (washout 15 s, fit on the next 51 s), then the closed loop continued from the end of
  training; the closed-loop MSE is C.2's: the ODE reference restarted from the first
  closed-loop output, MSE per output over the first 10 s, combined by the 2-norm. Also a
  closed-loop run from total rest (``recovered``: the last quarter's peak-to-peak
  amplitude within ``recover_tol`` of the target's, in both outputs).
* :func:`run_modulation` (5.3.3): the quadratic limit cycle modulated by epsilon(t)
  through 15 % input creases, in closed loop; the amplitude envelope follows epsilon.
* :func:`run_hybrid` (5.3.4, Fig. 5.6): the modulation task plus a readout-only output
  that senses (emulates) the input from the crease angles while the loop runs.
"""

from __future__ import annotations

import time

import numpy as np

from origami_mj.simulation.simulator import DivergenceError
from origami_mj.validation import check_real

from .readout import combined_mse, mse
from .reservoir import OrigamiReservoir, run_steps
from .sheet import baseline_pattern, emulation_input
from .tasks import emulation_targets, pattern_target, sample_times

EMULATION_NAMES = ("2nd_order", "10th_order", "volterra")


def run_emulation(pattern=None, seconds: float = 100.0, seed: int = 0,
                  washout: float | None = None, train: float | None = None,
                  taus=(0, 20), material: str = "table", input_gain: float = 10.0,
                  ridge: float = 0.0, mux_ridge: float = 1e-6, **reservoir_kwargs) -> dict:
    """Emulation task; returns a dict with per-target test MSE / NMSE for each tau.

    ``washout`` / ``train`` default to the dissertation's fractions (50 % / 45 %).
    ``input_gain`` scales u(t) (amplitude 0.2) before the tanh of Eq. 5.12. ``ridge``
    is the readout's lambda without multiplexing (0: Eq. 5.15's pseudo-inverse);
    ``mux_ridge`` the one for tau > 0, where the pseudo-inverse of a T x N_s (tau + 1)
    matrix costs minutes and ridge's normal equations seconds (the training noise
    already acts as a ridge of T noise^2 / 3, ~1.5e-3 here, so 1e-6 changes little).
    """
    t0 = time.perf_counter()
    pattern = baseline_pattern() if pattern is None else pattern
    res = OrigamiReservoir(pattern, seed=seed, material=material, input_gain=input_gain,
                           **reservoir_kwargs)
    # half the run is washout and 45 % fitting (the text's split): at least 40 samples
    check_real("seconds", seconds, 40 * res.sample_period, unit="s (40 samples at least)")
    t = sample_times(seconds, res.sample_period)
    u, Z = emulation_targets(t)
    washout = 0.5 * seconds if washout is None else washout
    train = 0.45 * seconds if train is None else train
    t1 = time.perf_counter()
    states = res.teacher_forced(inputs=emulation_input, n_samples=len(t))
    sim_s = time.perf_counter() - t1
    results, outputs = {}, {}
    for tau in taus:
        tr = res.train(Z, washout=washout, train=train, states=states, tau=tau,
                       ridge=ridge if tau == 0 else mux_ridge)
        results[f"tau={tau}"] = {
            name: {"mse_test": float(tr.mse_test[i]), "nmse_test": float(tr.nmse_test[i])}
            for i, name in enumerate(EMULATION_NAMES)}
        results[f"tau={tau}"]["mse_test_combined"] = tr.mse_test_combined
        results[f"tau={tau}"]["ridge"] = ridge if tau == 0 else mux_ridge
        outputs[tau] = tr.outputs
    return {"task": "emulation", "seed": seed, "material": material,
            "seconds": seconds, "washout_s": washout, "train_s": train,
            "sample_period_s": res.sample_period, "input_creases": len(res.input_creases),
            "sensors": len(res.sensors), "results": results,
            "simulation_wall_seconds": sim_s, "wall_seconds": time.perf_counter() - t0,
            "_series": {"time": t, "u": u, "targets": Z, "outputs": outputs,
                        "test": tr.test}}


def check_training_time(train_seconds, washout, sample_period) -> float:
    """``train_seconds`` (s): finite and long enough for the ``washout`` (s) and at least
    ten samples of ``sample_period`` (s) to fit the readout on, or a ValueError naming it."""
    check_real("washout", washout, 0.0, unit="s")
    return check_real("train_seconds", train_seconds, washout + 10 * sample_period,
                      unit="s (the washout and ten samples to fit)")


def run_pattern(*args, **kwargs) -> dict:
    """Pattern generation in closed loop: :func:`run_pattern_steps` driven to its end on
    this thread (arguments and result as there)."""
    return run_steps(run_pattern_steps(*args, **kwargs))


def run_pattern_steps(name: str = "vanderpol", pattern=None, seed: int = 0,
                train_seconds: float = 100.0, washout: float = 15.0, train: float = 51.0,
                closed_seconds: float = 100.0, rest_seconds: float | None = None,
                material: str = "appendix", timestep: float | None = 0.002,
                ridge: float = 0.0, recover_tol: float = 0.1, noise: float = 1e-3,
                keep_reservoir: bool = False, **reservoir_kwargs) -> dict:
    """Pattern generation in closed loop; ``mse`` is the closed-loop MSE of the first 10 s.

    A generator: the teacher forcing's chunks are yielded as ``(simulation, controls)``
    requests (:meth:`~.reservoir.OrigamiReservoir.teacher_forcing`), so a driver can
    roll many designs out together; returns the result dict.

    ``keep_reservoir``: the trained reservoir, left at the end of the runs, is returned as
    ``out['_reservoir']`` (for more closed-loop tests on the same readout).

    ``ridge`` / ``noise``: the readout's lambda and training-state noise amplitude (rad;
    the text's 1e-3), see :class:`~.readout.LinearReadout`.

    A diverging closed loop gives ``mse = None`` and ``diverged`` = the message.
    ``material='appendix'`` (default) is C.1/C.2's material (see :class:`OrigamiReservoir`);
    its slow folding dynamics are what closes the loop (Table 5.1 read in SI is ~30x
    stiffer and quasi-static at the limit cycles' time scale).
    """
    t0 = time.perf_counter()
    pattern = baseline_pattern() if pattern is None else pattern
    if material == "table" and timestep == 0.002:
        timestep = None  # the preset's step; 2 ms is only stable for the soft material
    res = OrigamiReservoir(pattern, n_feedback=2, seed=seed, input_fraction=0.0,
                           material=material, timestep=timestep, **reservoir_kwargs)
    dt = res.sample_period
    check_training_time(train_seconds, washout, dt)
    t = sample_times(train_seconds, dt)
    z = pattern_target(name, t)
    states = yield from res.teacher_forcing(z)
    tr = res.train(z, washout=washout, train=train, ridge=ridge, noise=noise, states=states)
    out = {"task": name, "seed": seed, "material": material, "sample_period_s": dt,
           "feedback_creases": [len(g) for g in res.feedback_creases],
           "feedback_weights": res.feedback_weights.tolist(), "sensors": len(res.sensors),
           "train": tr.summary(), "mse": None, "mse_per_output": None, "diverged": None,
           "recovered": None}
    series = {"train_time": t, "train_target": z, "train_output": tr.outputs}
    n10 = int(round(10.0 / dt))
    try:
        cl = res.closed_loop(closed_seconds)
        tc = cl.time
        ref = pattern_target(name, tc if name == "lissajous" else tc - tc[0], x0=cl.outputs[0])
        m = min(n10, len(tc))
        out["mse_per_output"] = mse(ref[:m], cl.outputs[:m]).tolist()
        out["mse"] = combined_mse(ref[:m], cl.outputs[:m])
        series.update(closed_time=tc, closed_output=cl.outputs, closed_reference=ref)
    except DivergenceError as exc:
        out["diverged"] = str(exc)
    rest_seconds = closed_seconds if rest_seconds is None else rest_seconds
    if rest_seconds:
        try:
            rc = res.closed_loop(rest_seconds, from_rest=True)
            q = max(1, len(rc.time) // 4)
            amp = np.ptp(rc.outputs[-q:], axis=0)
            target_amp = np.ptp(z[-q:], axis=0)
            out["recovered"] = bool(np.all(np.abs(amp / target_amp - 1) < recover_tol))
            out["rest_amplitude_ratio"] = (amp / target_amp).tolist()
            series.update(rest_time=rc.time, rest_output=rc.outputs)
        except DivergenceError as exc:
            out["recovered"] = False
            out["rest_diverged"] = str(exc)
    out["wall_seconds"] = time.perf_counter() - t0
    out["_series"] = series
    if keep_reservoir:
        out["_reservoir"] = res
    return out


def public(result: dict) -> dict:
    """``result`` without its (array) time series, for JSON."""
    return {k: v for k, v in result.items() if not k.startswith("_")}


def amplitude_envelope(y, dt: float, window: float = 5.0) -> np.ndarray:
    """Running peak-to-peak amplitude of ``y`` (T,) or (T, k) over a centred ``window`` s.

    ``window`` should cover about one period of the oscillation (the quadratic limit cycle's
    is ~4.4 s); near the ends the window is truncated. Same shape as ``y``.
    """
    y = np.asarray(y, dtype=float)
    if not np.isfinite(dt) or dt <= 0:
        raise ValueError(f"dt={dt!r} is invalid: must be > 0 and finite")
    if not np.isfinite(window) or window < dt:
        raise ValueError(f"window={window!r} is invalid: must be >= dt = {dt:g} s")
    one = y.ndim == 1
    y2 = y[:, None] if one else y
    half = max(1, int(round(0.5 * window / dt)))
    T = len(y2)
    out = np.empty_like(y2)
    for j in range(T):
        seg = y2[max(0, j - half):min(T, j + half + 1)]
        out[j] = seg.max(axis=0) - seg.min(axis=0)
    return out[:, 0] if one else out


def correlation(a, b) -> float | None:
    """Pearson correlation of two equally long series (None when either is constant)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if np.std(a) == 0 or np.std(b) == 0:
        return None
    return float(np.corrcoef(a, b)[0, 1])


#: C.2's input u = 0.5 epsilon(t) (``xin = 0.5 eps``): run_modulation's default ``input_scale``
MODULATION_INPUT_SCALE = 0.5


def run_modulation(*args, **kwargs) -> dict:
    """Output modulation (5.3.3): :func:`run_modulation_steps` driven to its end on this
    thread (arguments and result as there)."""
    return run_steps(run_modulation_steps(*args, **kwargs))


def run_modulation_steps(pattern=None, seed: int = 0, train_seconds: float = 500.0,
                   washout: float = 30.0, train: float | None = None,
                   closed_seconds: float = 100.0, material: str = "appendix",
                   timestep: float | None = 0.002, input_weight: float = 0.5,
                   ridge: float = 0.0, epsilon=None,
                   input_scale: float = MODULATION_INPUT_SCALE,
                   sense_input: bool = False, envelope_window: float = 5.0,
                   noise: float = 1e-3, rest_seconds: float = 0.0,
                   recover_tol: float = 0.1, keep_reservoir: bool = False,
                   **reservoir_kwargs) -> dict:
    """Output modulation (5.3.3): the quadratic limit cycle with C.2's epsilon(t).

    A generator of teacher-forcing requests like :func:`run_pattern_steps`.

    15 % input creases driven by u = ``input_scale`` epsilon(t) (C.2's ``xin = 0.5 eps``),
    two feedback groups; teacher forcing for ``train_seconds`` (C.2: 500 s, washout 30 s,
    fit up to 2/3 of the run), closed loop continued from the end of training with the
    input still running; ``mse`` over its first 10 s against the modulated ODE restarted
    from the first output. ``epsilon``: a function of time (s), default
    :func:`~.tasks.modulation_epsilon` (:func:`~.tasks.switching_epsilon` switches faster,
    for short runs).

    ``sense_input`` (the hybrid task of 5.3.4, :func:`run_hybrid`): one more readout-only
    output trained on the input u(t) itself, i.e. the reservoir senses the unknown input
    (open-loop emulation) while it generates the modulated cycle in closed loop.

    ``noise``: the readout's training-state noise amplitude (rad, the text's 1e-3).
    ``keep_reservoir``: the trained reservoir, left at the end of the runs, is returned as
    ``out['_reservoir']`` (for more closed-loop tests on the same readout).

    ``rest_seconds`` > 0 adds the recovery test of Fig. 5.5(d): the closed loop from total
    rest with epsilon(t) running from t = 0, against the training target (the same epsilon
    from the same start); ``recovered`` when, over the last quarter, the median ratio of
    the outputs' amplitude envelopes to the target's is within ``recover_tol`` of 1 for
    both outputs (``rest_envelope_ratio``). Off (0) by default; ``recovered`` is then None.

    Also reported: the amplitude envelopes (running peak-to-peak over ``envelope_window``
    s) of the closed-loop outputs, their correlation with the reference's envelopes and
    with epsilon(t) (the quadratic cycle shrinks as epsilon grows, so negative).
    """
    from .tasks import modulation_epsilon, quadratic_limit_cycle

    t0 = time.perf_counter()
    eps = modulation_epsilon if epsilon is None else epsilon
    if not callable(eps):
        raise ValueError(f"epsilon={epsilon!r} is invalid: must be a function of time (s)")
    if not np.isfinite(input_scale) or input_scale == 0:
        raise ValueError(f"input_scale={input_scale!r} is invalid: must be finite and non-zero")
    pattern = baseline_pattern() if pattern is None else pattern
    res = OrigamiReservoir(pattern, n_feedback=2, seed=seed, input_fraction=0.15,
                           input_weight=input_weight, material=material, timestep=timestep,
                           **reservoir_kwargs)
    dt = res.sample_period
    check_training_time(train_seconds, washout, dt)
    t = sample_times(train_seconds, dt)
    z = quadratic_limit_cycle(t, epsilon=eps)

    def u(tt):
        return input_scale * np.asarray(eps(tt), dtype=float)

    targets = np.column_stack([z, u(t)]) if sense_input else z
    train = (2.0 / 3.0) * train_seconds - washout if train is None else train
    states = yield from res.teacher_forcing(targets, u)
    tr = res.train(targets, inputs=u, washout=washout, train=train, ridge=ridge, noise=noise,
                   states=states)
    out = {"task": "hybrid" if sense_input else "modulation", "seed": seed,
           "material": material, "sample_period_s": dt, "sensors": len(res.sensors),
           "input_creases": len(res.input_creases),
           "feedback_creases": [len(g) for g in res.feedback_creases],
           "train": tr.summary(), "mse": None, "mse_per_output": None, "diverged": None,
           "recovered": None}
    try:
        _modulation_closed_loop(res, out, closed_seconds, eps, u, envelope_window,
                                (targets, tr) if sense_input else None)
    except DivergenceError as exc:
        out["diverged"] = str(exc)
    if rest_seconds and rest_seconds > 0:
        try:
            _modulation_recovery(res, out, rest_seconds, eps, u, envelope_window, recover_tol)
        except DivergenceError as exc:
            out["recovered"] = False
            out["rest_diverged"] = str(exc)
    if keep_reservoir:
        out["_reservoir"] = res
    out["wall_seconds"] = time.perf_counter() - t0
    return out


def _modulation_closed_loop(res, out: dict, closed_seconds: float, eps, u,
                            envelope_window: float, sensed) -> None:
    """The modulation task's closed loop, continued from the end of training with the
    input running: its errors, envelopes and series into ``out``. ``sensed``: (targets,
    training result) where a readout output senses the input (the hybrid task), else
    None."""
    from .tasks import quadratic_limit_cycle

    dt = res.sample_period
    t_end = float(res.sim.time)
    cl = res.closed_loop(closed_seconds, inputs=lambda tt: u(tt + t_end))
    eps_shift = lambda tt: eps(tt + t_end)
    zc = cl.outputs[:, :2]
    ref = quadratic_limit_cycle(cl.time - cl.time[0], x0=zc[0], epsilon=eps_shift)
    m = min(len(cl.time), int(round(10.0 / dt)))
    out["mse_per_output"] = mse(ref[:m], zc[:m]).tolist()
    out["mse"] = combined_mse(ref[:m], zc[:m])
    out["mse_whole_run"] = combined_mse(ref, zc)
    env = amplitude_envelope(zc, dt, envelope_window)
    env_ref = amplitude_envelope(ref, dt, envelope_window)
    e = np.asarray(eps(cl.time), dtype=float)
    out["envelope_corr_reference"] = [correlation(env[:, i], env_ref[:, i]) for i in range(2)]
    out["envelope_corr_epsilon"] = [correlation(env[:, i], e) for i in range(2)]
    series = {"closed_time": cl.time, "closed_output": zc, "closed_reference": ref,
              "epsilon": e, "envelope": env, "envelope_reference": env_ref}
    if sensed is not None:
        targets, tr = sensed
        uc = u(cl.time)
        sensed_u = cl.outputs[:, 2]
        u_train_mean = float(np.mean(targets[tr.train, 2]))
        out["sensed_input"] = {
            "mse_closed_loop": float(np.mean((sensed_u - uc) ** 2)),
            "mse_constant_predictor": float(np.mean((u_train_mean - uc) ** 2)),
            "mse_zero_predictor": float(np.mean(uc ** 2)),
            "mse_teacher_forcing_test": float(tr.mse_test[2]),
            "corr_closed_loop": correlation(sensed_u, uc)}
        series.update(sensed_input=sensed_u, input=uc)
    out["_series"] = series


def _modulation_recovery(res, out: dict, rest_seconds: float, eps, u,
                         envelope_window: float, recover_tol: float) -> None:
    """Fig. 5.5(d)'s recovery test: the closed loop from total rest against the training
    target; ``rest_envelope_ratio`` and ``recovered`` into ``out``."""
    from .tasks import quadratic_limit_cycle

    dt = res.sample_period
    rc = res.closed_loop(rest_seconds, from_rest=True, inputs=u)
    zr = rc.outputs[:, :2]
    zt = quadratic_limit_cycle(rc.time, epsilon=eps)  # the training target's start
    q = max(1, len(rc.time) // 4)
    ratio = np.median(amplitude_envelope(zr, dt, envelope_window)[-q:]
                      / amplitude_envelope(zt, dt, envelope_window)[-q:], axis=0)
    out["rest_envelope_ratio"] = ratio.tolist()
    out["recovered"] = bool(np.all(np.abs(ratio - 1) < recover_tol))
    if "_series" in out:
        out["_series"].update(rest_time=rc.time, rest_output=zr, rest_target=zt)


def run_hybrid(pattern=None, seed: int = 0, **kwargs) -> dict:
    """The hybrid task of 5.3.4 (Fig. 5.6): output modulation plus emulation of the input.

    :func:`run_modulation` with ``sense_input=True``: the two fed-back outputs generate the
    quadratic limit cycle modulated by epsilon(t) in closed loop, and a third, readout-only
    output (not fed back) reproduces the input u(t) = 0.5 epsilon(t) from the crease angles.
    ``result['sensed_input']`` compares its closed-loop MSE with a constant predictor (the
    training mean of u) and the zero predictor.
    """
    return run_modulation(pattern, seed=seed, sense_input=True, **kwargs)
