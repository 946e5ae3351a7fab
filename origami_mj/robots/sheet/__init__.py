"""Any crease pattern as a robot: its named crease groups as actuators.

* :mod:`.robot`: :class:`SheetRobot`, an imported or generated sheet whose crease groups
  fold it toward its target state, on the ground or held in space.

The Gymnasium env is ``origami_mj.envs.origami_sheet`` (``origami_mj/OrigamiSheet-v0``).
"""

from .robot import ASSIGNMENT_GROUPS, SheetRobot, assignment_groups

__all__ = ["ASSIGNMENT_GROUPS", "SheetRobot", "assignment_groups"]
