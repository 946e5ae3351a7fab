"""Design optimisation of the origami reservoir (Chapter 6's "optimum
actuator-sensor network distribution"): CMA-ES over crease placement, geometry, material
and feedback weights, resumable, on local processes or Ray.

* :mod:`.encoding`: the design vector in the unit box and its decoding (the text's ranges);
* :mod:`.objective`: one evaluation (the text's protocol, C.2's closed-loop MSE);
* :mod:`.backends`: process / Ray pools; :mod:`.runner`: the resumable CMA-ES loop;
* :mod:`.plots`: best-so-far against random search.
"""

from .runner import TASKS, load_evaluations, optimize

__all__ = ["TASKS", "load_evaluations", "optimize"]
