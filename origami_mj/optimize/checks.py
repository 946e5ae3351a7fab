"""The robustness checks an optimised design must pass (Section 5.3.2, Fig. 5.4).

:func:`robustness` trains the design exactly as the optimiser scored it
(:func:`.objective.train_design`: the text's 1e-3 rad training noise, the same seed, the
scored closed loop) and runs, on that readout, the two tests of
:mod:`origami_mj.reservoir.robustness` (pattern tasks: quadratic, Van der Pol,
Lissajous): the closed loop from total rest for ``seconds`` (1000 s in the text;
``recovered``: it reaches the target cycle and stays on it, within 20 % amplitude and
period, :func:`~origami_mj.reservoir.robustness.long_run`) and the failure test (20 s of
closed loop, 10 s with every feedback signal and every sensor at zero, ``after`` s more;
``survived``: the recovered cycle's amplitudes and period within 20 %,
:func:`~origami_mj.reservoir.robustness.failure_test`).

Output modulation (5.3.3) has no fixed cycle to compare with: its amplitude follows
epsilon(t), which switches level every 80-200 s. Its checks (:func:`modulation_robustness`)
compare the closed loop's amplitude envelope (running peak-to-peak over 5 s) with that of
Eq. 5.18 driven by the same epsilon(t), per window of ``window`` s: the envelope ratio's
median per output must be within ``tol`` of 1 in every window (after the first, for the
runs that start off the cycle). Three runs on one trained readout: the closed loop
continued for ``seconds`` (``keeps``), then the failure test (10 s of every sensor and
feedback signal at zero, ``after`` s more: ``survived``), then ``seconds`` from total rest
with epsilon(t) from t = 0 (``recovered``).
"""

from __future__ import annotations

import numpy as np

from origami_mj.simulation.simulator import DivergenceError

from .objective import train_design

__all__ = ["envelope_windows", "modulation_robustness", "robustness"]


def _trained(design: dict, seed: int):
    from threadpoolctl import threadpool_limits

    with threadpool_limits(limits=1):  # the readout's bits as evaluate() fitted them
        return train_design(design, seed, keep_reservoir=True)["_reservoir"]


def robustness(design: dict, seed: int = 0, seconds: float = 1000.0,
               after: float = 60.0) -> dict:
    """{'from_rest': long_run summary + 'recovered', 'failure': failure_test summary +
    'survived'} of a decoded pattern-task ``design`` trained with ``seed`` (seconds: s)."""
    from origami_mj.reservoir.robustness import failure_test, long_run

    task = design["task"]
    if task == "modulation":  # its own failure phase: the 5 s envelopes need 100 s windows
        return modulation_robustness(design, seed=seed, seconds=seconds)
    if task not in ("quadratic", "vanderpol", "lissajous"):
        raise ValueError(f"task={task!r} is invalid: the robustness checks are for the "
                         "reservoir tasks quadratic, vanderpol, lissajous, modulation")
    out = {}
    try:
        run = long_run(_trained(design, seed), seconds, task)
        out["from_rest"] = {**run.summary(), "recovered": bool(run.stays_on_cycle)}
    except DivergenceError as exc:
        out["from_rest"] = {"diverged": str(exc), "recovered": False}
    try:
        f = failure_test(_trained(design, seed), 20.0, 10.0, after, sensors="all", task=task)
        out["failure"] = {**f.summary(), "survived": bool(f.summary().get("recovered"))}
    except DivergenceError as exc:
        out["failure"] = {"diverged": str(exc), "survived": False}
    return out


def envelope_windows(times, outputs, epsilon, dt: float, window: float = 100.0,
                     envelope_window: float = 5.0) -> dict:
    """The modulated cycle's amplitude against Eq. 5.18's under the same ``epsilon``.

    ``times`` (T,) absolute s, ``outputs`` (T, 2) the closed loop's; the reference is the
    ODE restarted from ``outputs[0]`` with epsilon(t) at the same absolute times (its
    phase drifts, its amplitude does not). Returns, per window of ``window`` s, the median
    over the window of the envelope ratio per output (``ratio``, list of [r1, r2]), and
    the correlation of the two envelopes over the whole run (``envelope_corr``).
    """
    from origami_mj.reservoir.experiments import correlation, amplitude_envelope
    from origami_mj.reservoir.tasks import quadratic_limit_cycle

    times = np.asarray(times, dtype=float)
    z = np.asarray(outputs, dtype=float)[:, :2]
    t0 = float(times[0])
    ref = quadratic_limit_cycle(times - t0, x0=z[0], epsilon=lambda tt: epsilon(tt + t0))
    env = amplitude_envelope(z, dt, envelope_window)
    env_ref = amplitude_envelope(ref, dt, envelope_window)
    ratio = env / np.maximum(env_ref, 1e-12)
    n = max(1, int(round(window / dt)))
    wins = [np.median(ratio[i:i + n], axis=0).tolist() for i in range(0, len(z) - n // 2, n)]
    return {"window_s": n * dt, "ratio": wins,
            "envelope_corr": [correlation(env[:, i], env_ref[:, i]) for i in range(2)]}


def _on(ratios, tol: float) -> list:
    return [bool(np.all(np.abs(np.asarray(r) - 1.0) <= tol)) for r in ratios]


def _all_on(ratios, tol: float) -> bool:
    """Every window on the cycle, and at least one window (no window proves nothing)."""
    return len(ratios) > 0 and all(_on(ratios, tol))


def modulation_robustness(design: dict, seed: int = 0, seconds: float = 1000.0,
                          failure_seconds: float = 10.0, after: float = 100.0,
                          window: float = 100.0, tol: float = 0.2) -> dict:
    """{'keeps', 'failure', 'from_rest'} of a decoded modulation ``design`` trained with
    ``seed`` (module docstring; every duration in s). Each entry: the windows' envelope
    ratios (:func:`envelope_windows`), the worst window's deviation from 1 and its
    verdict (``kept`` / ``survived`` / ``recovered``); a divergence fails that check."""
    from origami_mj.reservoir.experiments import MODULATION_INPUT_SCALE
    from origami_mj.reservoir.tasks import modulation_epsilon

    if design.get("task") != "modulation":
        raise ValueError(f"task={design.get('task')!r} is invalid: must be 'modulation'")
    if not (np.isfinite(after) and after > 20.0):
        raise ValueError(f"after={after!r} is invalid: must be > 20 s (the settling)")
    eps = modulation_epsilon
    res = _trained(design, seed)
    dt = res.sample_period
    scale = MODULATION_INPUT_SCALE  # the input the readout was trained with (train_design)

    def loop(n, t_start, fail=None):
        times, outs, _, _, _ = res.run_closed_loop(
            n, inputs=lambda tt: scale * eps(tt + t_start), fail=fail, keep_states=False)
        return times, outs

    out = {"tol": tol}
    n_run = int(round(seconds / dt))
    try:
        times, z = loop(n_run, float(res.sim.time))
        w = envelope_windows(times, z, eps, dt, window)
        out["keeps"] = {**w, "seconds": n_run * dt, "kept": _all_on(w["ratio"], tol),
                        "worst_deviation": _worst(w["ratio"])}
    except DivergenceError as exc:
        out["keeps"] = {"diverged": str(exc), "kept": False}
    nf, na = int(round(failure_seconds / dt)), int(round(after / dt))
    fail = np.zeros(nf + na, dtype=bool)
    fail[:nf] = True
    try:
        times, z = loop(nf + na, float(res.sim.time), fail)
        settle = nf + int(round(20.0 / dt))  # the outage and 20 s to get back
        # the stretch after settling, as one window if shorter than ``window``
        w = envelope_windows(times[settle:], z[settle:], eps, dt,
                             min(window, (nf + na - settle) * dt))
        out["failure"] = {**w, "failure_seconds": nf * dt, "seconds_after": na * dt,
                          "survived": _all_on(w["ratio"], tol),
                          "worst_deviation": _worst(w["ratio"])}
    except DivergenceError as exc:
        out["failure"] = {"diverged": str(exc), "survived": False}
    try:
        res.sim.reset()
        times, z = loop(n_run, 0.0)  # epsilon(t) from t = 0, as the training target
        w = envelope_windows(times, z, eps, dt, window)
        ok = _on(w["ratio"], tol)
        first = next((i for i in range(len(ok)) if all(ok[i:])), None)
        out["from_rest"] = {**w, "seconds": n_run * dt,
                            "recovered": first is not None and first <= 1,
                            "on_from_window": first,
                            "worst_deviation_after_first": _worst(w["ratio"][1:])}
    except DivergenceError as exc:
        out["from_rest"] = {"diverged": str(exc), "recovered": False}
    return out


def _worst(ratios) -> float | None:
    r = np.asarray(ratios, dtype=float)
    return float(np.max(np.abs(r - 1.0))) if r.size else None
