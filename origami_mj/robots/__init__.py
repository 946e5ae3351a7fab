"""Robots in MuJoCo built from origami and multistable mechanisms (Chapters 3-5).

One sub-package per robot holds everything of that robot: its pattern or model, the
robot class, its constants and its design-task encoding.

| package | class | robot | section |
|---|---|---|---|
| :mod:`.kresling_crawler` | ``KreslingCrawler`` | one-actuator Kresling peristaltic crawler in a pipe | 3.3-3.4 |
| :mod:`.compliant_crawler` | ``CompliantCrawler`` (``design_crawler``) | one-actuator compliant bidirectional crawler | 4 |
| :mod:`.miura_crawler` | ``MiuraCrawler`` | reservoir-driven Miura crawler on the ground | 5.6.1 |
| :mod:`.quadruped` | ``OrigamiQuadruped`` | reservoir-driven arc-Miura quadruped on the ground | 5.6.2 |
| :mod:`.manipulator` | ``OrigamiManipulator`` | reservoir-driven hanging Miura-strip manipulator | 5.6 |
| :mod:`.sheet` | ``SheetRobot`` | any crease pattern (a FOLD file's), its crease groups folding it toward its target | - |

What they share sits beside them: :mod:`.reservoir_robot` (a crease pattern on the ground
driven by its own readout), :mod:`.slip` (anchor slip at each switch), :mod:`.windows`
(a closed loop measured window by window: does the gait hold?) and :mod:`.speed_task`
(what the robot speed design tasks share).

Nothing is imported here, so importing the package compiles no model:
``from origami_mj.robots.quadruped import OrigamiQuadruped``.
"""
