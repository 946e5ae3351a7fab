"""What each ``origami-mj optimize --task`` searches and scores, behind one interface.

:func:`task_api` gives the runner, per task: the dimension and start vector of the unit
box, the decoder (vector -> JSON design), the evaluation function (design, seed) ->
record, and the score it reports (``mse``, minimised, for the reservoir tasks;
``speed``, maximised, for the robot tasks). :class:`RandomSearch` is the baseline
sampler with CMA-ES's ask / tell interface, so both share the runner's log and resume.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

__all__ = ["PATTERN_TASKS", "ROBOT_TASKS", "TASKS", "RandomSearch", "TaskAPI", "task_api"]

PATTERN_TASKS = ("quadratic", "vanderpol", "lissajous")
ROBOT_TASKS = ("crawler-speed", "quadruped-speed")
TASKS = PATTERN_TASKS + ("modulation",) + ROBOT_TASKS


@dataclass(frozen=True)
class TaskAPI:
    dim: int
    x0: np.ndarray
    decode: Callable          # x -> design (JSON)
    evaluate: Callable        # (design, seed[, robust]) -> record (picklable, module level)
    metric: str               # 'mse' (minimised) or 'speed' (maximised)
    rows: int | None = None   # the reservoir sheet (pattern / modulation tasks)
    cols: int | None = None
    #: ``evaluate`` as a generator of teacher-forcing requests (the 'threads' backend,
    #: :mod:`.shared_teacher_forcing`); None where the task has none (the robot tasks)
    evaluate_steps: Callable | None = None

    @property
    def maximise(self) -> bool:
        """True when the task's metric is maximised (speed), False when minimised (MSE)."""
        return self.metric == "speed"


def task_api(task: str, smoke: bool = False, input_seed: int = 0) -> TaskAPI:
    """The :class:`TaskAPI` of ``task`` (one of :data:`TASKS`)."""
    if task == "crawler-speed":
        from origami_mj.robots.miura_crawler import design_task as crawler

        return TaskAPI(len(crawler.GENES), crawler.base_vector(),
                       lambda x: crawler.decode(x, smoke), crawler.evaluate, "speed")
    if task == "quadruped-speed":
        from origami_mj.robots.quadruped import design_task as quadruped

        return TaskAPI(len(quadruped.GENES), quadruped.base_vector(),
                       lambda x: quadruped.decode(x, smoke), quadruped.evaluate, "speed")
    if task not in TASKS:
        raise ValueError(f"task={task!r} is invalid: must be one of {TASKS}")
    from .encoding import base_vector, decode, n_genes, protocol
    from .objective import evaluate, evaluate_steps

    p = protocol(task, smoke)
    return TaskAPI(n_genes(p["rows"], p["cols"]), base_vector(p["rows"], p["cols"]),
                   lambda x: decode(x, task, smoke, input_seed=input_seed), evaluate,
                   "mse", p["rows"], p["cols"], evaluate_steps)


class RandomSearch:
    """Uniform random designs in the unit box, ``popsize`` per ask (``tell`` learns
    nothing): the baseline the optimiser is compared with at the same budget. Its numpy
    Generator is pickled with it, so a resumed run draws the same designs."""

    def __init__(self, dim: int, popsize: int, seed: int):
        self.dim, self.popsize = int(dim), int(popsize)
        self.rng = np.random.default_rng(seed)

    def ask(self):
        """``popsize`` designs drawn uniformly from the unit cube (the encoding's box)."""
        return list(self.rng.uniform(size=(self.popsize, self.dim)))

    def tell(self, solutions, fitnesses) -> None:
        """Ignore the scores: random search does not adapt (CMA-ES's interface)."""
        return None
