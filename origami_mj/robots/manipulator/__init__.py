"""The origami manipulator (Section 5.6): a hanging Miura strip whose reservoir moves its tip.

* :mod:`.robot`: :class:`OrigamiManipulator`, its pattern, feedback groupings and paths;
* :mod:`.harmonics`: the harmonic tools of its teacher-signal design;
* :mod:`.experiments`: the closed-loop protocol on one path and the switch between two.

The Gymnasium env is ``origami_mj.envs.manipulator`` (``origami_mj/OrigamiManipulator-v0``).
"""

from .robot import GROUPINGS, TRAJECTORIES, OrigamiManipulator, manipulator_pattern

__all__ = ["GROUPINGS", "TRAJECTORIES", "OrigamiManipulator", "manipulator_pattern"]
