"""The robustness checks an optimised design must pass (Section 5.3.2, Fig. 5.4).

:func:`robustness` retrains the design as the optimiser scored it and runs the two tests
of :mod:`origami_mj.reservoir.robustness`: the closed loop from total rest for
``seconds`` (1000 s in the text; ``recovered``: it reaches the target cycle and stays on
it, within 20 % amplitude and period, :func:`~origami_mj.reservoir.robustness.long_run`)
and the failure test (20 s of closed loop, 10 s with every feedback signal and every
sensor at zero, ``after`` s more; ``survived``: the recovered cycle's amplitudes and
period within 20 %, :func:`~origami_mj.reservoir.robustness.failure_test`).
Pattern tasks only (quadratic, Van der Pol, Lissajous).
"""

from __future__ import annotations

from origami_mj.simulation.simulator import DivergenceError

from .objective import reservoir_args

__all__ = ["robustness"]


def _trained(design: dict, seed: int):
    from origami_mj.reservoir.robustness import pattern_reservoir

    pattern, kw = reservoir_args(design)
    res, _ = pattern_reservoir(pattern, design["task"], seed=seed,
                               sensors="all" if design["sensors"] == "all" else "feedback",
                               train_seconds=design["train_seconds"],
                               washout=design["washout"], train=design["train"], **kw)
    return res


def robustness(design: dict, seed: int = 0, seconds: float = 1000.0,
               after: float = 60.0) -> dict:
    """{'from_rest': long_run summary + 'recovered', 'failure': failure_test summary +
    'survived'} of a decoded pattern-task ``design`` trained with ``seed`` (seconds: s)."""
    from origami_mj.reservoir.robustness import failure_test, long_run

    task = design["task"]
    if task not in ("quadratic", "vanderpol", "lissajous"):
        raise ValueError(f"task={task!r} is invalid: the robustness checks are for the "
                         "pattern tasks quadratic, vanderpol, lissajous")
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
