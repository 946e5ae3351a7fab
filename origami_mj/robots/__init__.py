"""Robots in MuJoCo built from origami and multistable mechanisms (Chapters 3-5).

| class | robot | section |
|---|---|---|
| ``KreslingCrawler`` | one-actuator Kresling peristaltic crawler in a pipe | 3.3-3.4 |
| ``CompliantCrawler`` (``design_crawler``) | one-actuator compliant bidirectional crawler | 4 |
| ``MiuraCrawler`` | reservoir-driven Miura crawler on the ground | 5.6.1 |
| ``OrigamiQuadruped`` | reservoir-driven arc-Miura quadruped on the ground | 5.6.2 |

``windows.windowed_report`` measures any of their closed loops window by window (does the
gait hold?).

Imported lazily by name (``from origami_mj.robots.quadruped import OrigamiQuadruped``) so
that importing the package compiles no model.
"""
