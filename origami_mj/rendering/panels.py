"""Live-plot panels of the ground robots (Section 5.6) for :class:`Overlay`.

    panel = robot_panel(robot, run, width=250, height=300)   # run: a RobotRun

The quadruped's panel shows two legs' first feedback crease against its commanded rest
angle phi0 + s W tanh(z) (Eq. 5.12, z the channel's signal); the Miura crawler's, the
travel of its centre of mass along its travel axis.
"""

from __future__ import annotations

import numpy as np

from .overlay import PlotPanel


def robot_panel(robot, run, width: int, height: int, t0: float | None = None,
                t1: float | None = None) -> PlotPanel:
    """The panel of ``robot`` over the samples of ``run`` with time in [t0, t1] s."""
    t = run.time
    sel = np.ones(len(t), dtype=bool)
    if t0 is not None:
        sel &= t >= t0 - 1e-12
    if t1 is not None:
        sel &= t <= t1 + 1e-12
    from origami_mj.robots.miura_crawler.robot import MiuraCrawler

    if isinstance(robot, MiuraCrawler):
        ax = robot.travel_axis
        y = (run.com[sel, ax] - run.com[0, ax]) * 1e3
        return PlotPanel(t[sel], [("centre of mass", y)], width=width, height=height,
                         ylabel=f"travel along +{'xyz'[ax]} (mm)", title="crawling")
    curves = []
    for leg, color in ((0, "#d62728"), (1, "#1f5fd6")):
        ch = robot.channels[leg]
        hinge = int(ch.hinges[0])
        col = int(np.flatnonzero(robot.sensors == hinge)[0])
        rest = robot.rest_angles[hinge] + ch.sign_array()[0] * robot.feedback_weights[leg] \
            * np.tanh(run.outputs[sel, leg])
        curves += [(f"leg {leg + 1} crease", np.degrees(run.states[sel, col]), {"color": color}),
                   ("its target", np.degrees(rest), {"color": color, "ls": "--"})]
    return PlotPanel(t[sel], curves, width=width, height=height, ylabel="angle (deg)",
                     title=f"{getattr(robot, 'gait', '')}: legs 1 and 2".strip(": "))
