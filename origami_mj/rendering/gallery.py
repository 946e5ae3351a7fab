"""The README's gallery: stills and short loops of the reservoir and the robots.

    origami-mj gallery --out docs/                 # every picture (a few minutes on 2 CPUs)
    origami-mj gallery --out docs/ --only quadruped_trot
    origami-mj gallery --out /tmp/g --small        # tiny frames and runs (the tests' mode)

Every picture is drawn from a drawing twin (see :mod:`origami_mj.rendering.video`) on a
checker floor of 10 mm squares. Runs are open loop or teacher-forced (no readout is
trained here: the pictures show the mechanics, not a trained controller); each caption
says which. :func:`make_gallery` returns one record per picture: ``file``, ``caption``,
``command``, ``bytes``, ``frames`` and ``model_fraction`` (the share of the first
frame's pixels that show the model, measured by segmentation rendering; None for the
Kresling crawler, drawn through a generic MuJoCo model with its pipe).
"""

from __future__ import annotations

import math
import os

import numpy as np

from .overlay import Overlay, PlotPanel
from .panels import robot_panel
from .style import RenderStyle
from .creases import FacetEnergy
from .video import FrameRenderer, strain_scale
from .writers import FrameWriter, write_png

GRID_M = 0.01
ITEMS = ("reservoir_roles", "reservoir_strain", "quadruped_trot", "miura_crawler",
         "kresling_crawler")


def _sizes(small: bool, still: bool):
    """(view width, view height, panel width) in pixels."""
    if small:
        return 64, 48, 48
    return (640, 480, 380) if still else (400, 300, 250)


def _draw(path, built, qposes, times, fps, panel, small, ctrl=None, still=False, **view):
    """Render ``qposes`` to ``path`` (one PNG if ``still``); returns (frames, fraction)."""
    w, h, _ = _sizes(small, still)
    style = RenderStyle(grid=GRID_M, shadows=not small, samples=0 if small else 4)
    overlay = Overlay(times=np.asarray(times), panel=panel)
    with FrameRenderer(built, w, h, style=style, **view) as fr:
        first = fr.render_qpos(qposes[0], None if ctrl is None else ctrl[0])
        fraction = fr._fraction()
        if still:
            write_png(path, overlay.apply(0, first))
            return 1, fraction
        with FrameWriter(path, fps) as out:
            out.append(overlay.apply(0, first))
            for k in range(1, len(qposes)):
                img = fr.render_qpos(qposes[k], None if ctrl is None else ctrl[k])
                out.append(overlay.apply(k, img))
        return len(qposes), fraction


def _reservoir(n_feedback: int, seconds: float):
    """The 9 x 9 Table 5.1 sheet driven open loop: input u = 2 sin(2 pi t); feedback
    channel g gets 2 sin(2 pi (0.7 + 0.3 g) t + g) in place of a readout's output."""
    from origami_mj.mjcf.builder import build
    from origami_mj.reservoir.reservoir import OrigamiReservoir
    from origami_mj.simulation.simulator import LatticeSimulation

    res = OrigamiReservoir(n_feedback=n_feedback, seed=0,
                           feedback_weights=[0.5] * n_feedback if n_feedback else None)
    built = build(res.pattern, res.scene)
    dt = built.scene.timestep
    t = np.arange(int(round(seconds / dt))) * dt
    u = [2.0 * np.sin(2 * math.pi * t)]
    u += [2.0 * np.sin(2 * math.pi * (0.7 + 0.3 * g) * t + g) for g in range(n_feedback)]
    u = np.column_stack(u)
    rec = LatticeSimulation(built).run(u, record_qpos=True)
    return res, built, t, u, rec


def reservoir_roles(out: str, small: bool = False) -> dict:
    """Write the gallery's reservoir-roles picture into folder ``out`` (``small``: a tiny one);
    returns its file, frame count, model fraction and caption."""
    res, built, t, u, rec = _reservoir(2, 0.3 if small else 1.5)
    k = len(t) - 1
    p = built.params
    col = {int(h): i for i, h in enumerate(res.sensors)}
    inp, fb = int(res.input_creases[0]), int(res.feedback_creases[0][0])
    sensor_only = next(int(h) for h in res.sensors
                       if h not in set(res.input_creases.tolist())
                       and all(h not in set(g.tolist()) for g in res.feedback_creases))

    def target(h):  # the commanded rest angle's change, Eq. 5.12
        return np.degrees(p.hinge_weight[h] * np.tanh(u[:, p.hinge_channel[h]]))

    red, blue, green = "#d62728", "#1f5fd6", "#2ca02c"
    def angle(h):  # change from the rest angle
        return np.degrees(rec.crease_angles[:, col[h]] - p.hinge_rest[h])

    curves = [("input crease", angle(inp), {"color": red}),
              ("input target", target(inp), {"color": red, "ls": "--"}),
              ("feedback crease", angle(fb), {"color": blue}),
              ("feedback target", target(fb), {"color": blue, "ls": "--"}),
              ("sensor-only crease", angle(sensor_only), {"color": green})]
    w, h, pw = _sizes(small, True)
    panel = PlotPanel(t, curves, width=pw, height=h, ylabel="change from rest (deg)",
                      title="crease angles vs targets")
    path = os.path.join(out, "reservoir_roles.png")
    # the picture's instant is the run's last: the panel shows the whole history
    frames, frac = _draw(path, built, rec.qpos[k:k + 1], t[k:k + 1], 1, panel, small,
                         ctrl=u[k:k + 1], still=True)
    return {"file": path, "frames": frames, "model_fraction": frac,
            "caption": "The 9 x 9 Miura-ori reservoir (Table 5.1) with creases coloured by "
                       "role: input (red), feedback (blue), sensor-only (green), facet "
                       "diagonals (grey); 15 % input and 2 x 15 % feedback creases, seed 0, "
                       "driven open loop (u = 2 sin 2 pi t, feedback channels sinusoids) "
                       f"for {t[-1] + (t[1] - t[0]):.1f} s. Floor squares 10 mm."}


def reservoir_strain(out: str, small: bool = False) -> dict:
    """Write the gallery's strain-coloured reservoir animation into ``out`` (``small``: a
    tiny one); returns its file, frame count, model fraction and caption."""
    res, built, t, u, rec = _reservoir(0, 0.2 if small else 2.0)
    fps = 10.0 if small else 20.0
    stride = max(1, int(round(1.0 / (fps * (t[1] - t[0])))))
    idx = np.arange(0, len(t), stride)[: 3 if small else None]
    
    scale = strain_scale(built, rec.qpos[idx], u[idx])
    energy = FacetEnergy(built)
    adr, ref = built.node_qpos_address(), built.pattern.nodes
    total = [energy(ref + np.where(adr >= 0, q[np.maximum(adr, 0)], 0.0), c).sum() * 1e3
             for q, c in zip(rec.qpos[idx], u[idx])]
    w, h, pw = _sizes(small, False)
    panel = PlotPanel(t[idx], [("all facets", np.array(total))], width=pw, height=h,
                      ylabel="elastic energy (mJ)", title="the sheet's energy")
    path = os.path.join(out, "reservoir_strain.gif")
    frames, frac = _draw(path, built, rec.qpos[idx], t[idx], fps, panel, small, ctrl=u[idx],
                         color_by="strain", strain_scale=scale)
    return {"file": path, "frames": frames, "model_fraction": frac,
            "caption": "The reservoir sheet driven by u = 2 sin 2 pi t (input creases "
                       "only, seed 0), facets coloured by elastic energy (viridis, log "
                       f"scale over 3 decades, top = {scale:.2g} J, the run's 99th "
                       "percentile facet energy); real time. Right: the total elastic "
                       "energy. Floor squares 10 mm."}


def _robot_loop(robot, warm: float, seconds: float, fps: float, small: bool):
    n_warm = int(round(warm / robot.sample_period))
    n = int(round(seconds / robot.sample_period))
    every = max(1, int(round(1.0 / (fps * robot.sample_period))))
    t = np.arange(n_warm + n) * robot.sample_period
    run = robot.run(n_warm + n, targets=robot.targets(t), record_every=every)
    keep = run.qpos_time >= t[n_warm] - 1e-12
    qpos, qt = run.qpos[keep], run.qpos_time[keep]
    if small:
        qpos, qt = qpos[:3], qt[:3]
    return run, qpos, qt, 1.0 / (every * robot.sample_period)


def quadruped_trot(out: str, small: bool = False) -> dict:
    """Write the gallery's trotting-quadruped animation into ``out`` (``small``: a tiny one);
    returns its file, frame count, model fraction and caption."""
    from origami_mj.robots.quadruped.robot import OrigamiQuadruped

    robot = OrigamiQuadruped(gait="trot", seed=0)
    run, qpos, qt, fps = _robot_loop(robot, 0.2 if small else 4.0, 0.1 if small else 2.0,
                                     10.0 if small else 15.0, small)
    w, h, pw = _sizes(small, False)
    panel = robot_panel(robot, run, pw, h, qt[0], qt[-1])
    path = os.path.join(out, "quadruped_trot.gif")
    frames, frac = _draw(path, robot.built, qpos, qt, fps, panel, small, elevation=-25.0)
    return {"file": path, "frames": frames, "model_fraction": frac,
            "caption": "The walking arc-Miura quadruped (Section 5.6.2, swing and lift "
                       "groups per leg) teacher-forced in a trot (Eq. 5.22's signals, 1.5 Hz, "
                       "seed 0) on friction 0.4, after 4 s from rest; the camera tracks the "
                       "body. Right: two legs' swing-crease angles against their commanded "
                       "rest angles. Floor squares 10 mm."}


def miura_crawler(out: str, small: bool = False) -> dict:
    """Write the gallery's Miura-crawler animation into ``out`` (``small``: a tiny one);
    returns its file, frame count, model fraction and caption."""
    from origami_mj.robots.miura_crawler.robot import MiuraCrawler

    robot = MiuraCrawler(seed=0)
    run, qpos, qt, fps = _robot_loop(robot, 0.2 if small else 2.0, 0.1 if small else 6.0,
                                     10.0 if small else 5.0, small)
    w, h, pw = _sizes(small, False)
    panel = robot_panel(robot, run, pw, h, qt[0], qt[-1])
    path = os.path.join(out, "miura_crawler.gif")
    frames, frac = _draw(path, robot.built, qpos, qt, fps, panel, small)
    return {"file": path, "frames": frames, "model_fraction": frac,
            "caption": "The reservoir-driven Miura crawler (Section 5.6.1) teacher-forced "
                       "with its harmonic signals (0.5 Hz, seed 0), anchors on; creases by "
                       "role (feedback blue, sensor-only green). Right: travel of the "
                       "centre of mass. Floor squares 10 mm."}


def kresling_crawler(out: str, small: bool = False) -> dict:
    """Write the gallery's Kresling-crawler animation into ``out`` (``small``: a tiny one);
    returns its file, frame count, model fraction and caption."""
    from origami_mj.robots.kresling_crawler.robot import KreslingCrawler

    from .style import crawler_twin
    from .video import write_model_video

    crawler = KreslingCrawler()
    rec = crawler.run(cycles=0.05 if small else 1.0)
    style = RenderStyle(grid=GRID_M, shadows=not small, samples=0 if small else 4)
    model = crawler_twin(crawler, style)
    fps = 10.0 if small else 8.0
    dt = rec.time[1] - rec.time[0]
    stride = max(1, int(round(1.0 / (fps * dt))))
    start = 0 if small else int(np.searchsorted(rec.time, 0.25 * crawler.cycle_period))
    idx = np.arange(start, len(rec.time), stride)[: 3 if small else None]
    w, h, pw = _sizes(small, False)
    t = rec.time[idx]
    panel = PlotPanel(t, [("total length", rec.lengths[idx].sum(axis=1) * 1e3),
                          ("commanded", rec.commanded_length[idx] * 1e3, {"ls": "--"}),
                          ("tail ring travel", (rec.tail_x[idx] - rec.tail_x[0]) * 1e3,
                           {"ls": ":"})],
                      width=pw, height=h, ylabel="mm", title="one actuation cycle")
    path = os.path.join(out, "kresling_crawler.gif")
    write_model_video(path, model, rec.qpos[idx], fps=fps, width=w, height=h,
                      track_body="ring1", distance=0.2, azimuth=120.0, elevation=-20.0,
                      overlay=Overlay(times=t, panel=panel))
    return {"file": path, "frames": len(idx), "model_fraction": None,
            "caption": "The one-actuator Kresling crawler (Chapter 3, Table 3.1 module) in "
                       "its 47.5 mm pipe over one 4 s actuation cycle after the ramp: "
                       "mountain creases red, valley creases blue, anchor pads green; the "
                       "camera tracks the middle ring. Right: the module's total length "
                       "against the command, and the tail ring's travel. Floor squares "
                       "10 mm."}


MAKERS = {f.__name__: f for f in (reservoir_roles, reservoir_strain, quadruped_trot,
                                  miura_crawler, kresling_crawler)}


def make_gallery(out: str = "docs", small: bool = False, only=None) -> list[dict]:
    """Write the gallery's pictures into ``out``; one record per picture (module doc)."""
    names = list(MAKERS) if not only else list(only)
    for n in names:
        if n not in MAKERS:
            raise ValueError(f"only={n!r} is invalid: must be among {tuple(MAKERS)}")
    records = []
    for n in names:
        rec = MAKERS[n](out, small)
        rec["bytes"] = os.path.getsize(rec["file"])
        rec["command"] = f"origami-mj gallery --out {out} --only {n}" + (" --small" if small else "")
        records.append(rec)
    return records
