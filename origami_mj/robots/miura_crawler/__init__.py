"""The reservoir-driven Miura crawler (Section 5.6.1): everything of this robot in one place.

* :mod:`.pattern`: two 3 x 9 Miura strips joined by a ridge, and its anchor creases;
* :mod:`.robot`: :class:`MiuraCrawler`, the robot on the ground, its anchors and turning;
* :mod:`.design_task`: the ``crawler-speed`` design-optimisation task.

The Gymnasium env is ``origami_mj.envs.miura_crawler`` (``origami_mj/MiuraCrawler-v0``).
"""

from .pattern import anchor_creases, miura_crawler
from .robot import TURN_INPUTS, MiuraCrawler

__all__ = ["TURN_INPUTS", "MiuraCrawler", "anchor_creases", "miura_crawler"]
