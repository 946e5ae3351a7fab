"""The arc-Miura quadruped (Section 5.6.2): everything of this robot in one place.

* :mod:`.pattern`: the crease pattern (four arc-Miura legs on a Miura body), geometry only;
* :mod:`.robot`: :class:`OrigamiQuadruped`, the reservoir-driven robot on the ground, its
  gaits (Eqs. 5.21-5.23) and designs;
* :mod:`.design_task`: the ``quadruped-speed`` design-optimisation task (its genes and
  their ranges).

The Gymnasium env is ``origami_mj.envs.quadruped`` (``origami_mj/OrigamiQuadruped-v0``).
"""

from .pattern import arc_miura_quadruped, quadruped_flat_nodes
from .robot import DESIGNS, GAITS, TEXT_LEG_ORDER, OrigamiQuadruped, gait_signals, lift_signals

__all__ = ["DESIGNS", "GAITS", "TEXT_LEG_ORDER", "OrigamiQuadruped", "arc_miura_quadruped",
           "gait_signals", "lift_signals", "quadruped_flat_nodes"]
