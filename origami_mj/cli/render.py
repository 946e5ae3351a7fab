"""``origami-mj render``, ``gallery`` and ``record``: pictures and videos, headless.

    origami-mj render miura --seconds 2 --out out/miura.mp4
    origami-mj render sheet.fold --percent 80 --seconds 6 --out out/sheet.mp4
    origami-mj render --xml assets/miura_9x9.xml --seconds 1 --out out/file.mp4
    origami-mj gallery --out docs [--only NAME] [--small]
    origami-mj record origami_mj/KreslingCrawler-v0 --policy random --out out/record.mp4

Each falls back to OSMesa when EGL cannot make a context (:func:`.common.with_gl_fallback`);
every file is written atomically.
"""

from __future__ import annotations

import os

import numpy as np

from origami_mj.atomic import prepare_output
from origami_mj.json_safe import json_text
from origami_mj.validation import check_memory

from .common import (MAX_FRAME, add_json, count, nonnegative, percent, positive, report,
                     with_gl_fallback)
from .patterns import add_miura_args, default_scene, miura_from_args
from .view import add_view_args, view_kwargs


def register(sub) -> None:
    """Add ``render``, ``gallery`` and ``record`` to ``sub``."""
    pr = sub.add_parser(
        "render", help="simulate and render to mp4 (headless)",
        description="Simulate a sheet and render it. 'miura': the Table 5.1 Miura sheet "
                    "(its Appendix C.1 supports, no gravity) with its input creases driven "
                    "by u = 2 sin(2 pi f t). FILE.fold: the imported crease pattern held by "
                    "its centre facet without gravity, every crease group (mountain, "
                    "valley, flat, unassigned) folding it toward --percent of the file's "
                    "fold angles and back at --freq (default: once over --seconds), "
                    "with the rest-angle weights of OrigamiSheet-v0 (Table 5.1's material "
                    "in SI, whose sheet follows its commands closely; no rate limit).")
    pr.add_argument("kind", nargs="?", default="miura", metavar="miura|FILE.fold",
                    help="'miura' (default) or a FOLD file")
    add_miura_args(pr)
    pr.add_argument("--frame", type=count(0), help="FILE.fold: the frame to read (default: "
                    "the creasePattern frame, else 0)")
    pr.add_argument("--scale", type=positive, help="FILE.fold: metres per file unit "
                    "(default: the file's frame_unit)")
    pr.add_argument("--percent", type=percent, default=100.0,
                    help="FILE.fold: percent of the file's fold angles folded to, in [0, 100]")
    pr.add_argument("--xml", help="render this MJCF file instead of a generated pattern")
    pr.add_argument("--seconds", type=positive, default=2.0, help="simulated s, > 0")
    pr.add_argument("--freq", type=nonnegative, default=None,
                    help="input frequency, Hz (miura: default 2; FILE.fold: default "
                         "1 / --seconds, one fold and back)")
    pr.add_argument("--fps", type=positive, default=30.0, help="frames per s, > 0")
    pr.add_argument("--seed", type=count(0), default=0)
    pr.add_argument("--out", default="out/render.mp4", help=".mp4, .gif (a loop) or .png "
                    "(a still of the last frame)")
    add_view_args(pr, fps=False)
    pr.set_defaults(func=cmd_render)

    pg = sub.add_parser("gallery", help="the README's pictures (PNG stills, GIF loops)")
    pg.add_argument("--out", default="docs")
    pg.add_argument("--only", action="append", metavar="NAME",
                    help="one picture (repeatable): reservoir_roles, reservoir_strain, "
                         "quadruped_trot, miura_crawler")
    pg.add_argument("--small", action="store_true", help="tiny frames and runs (tests)")
    add_json(pg)
    pg.set_defaults(func=cmd_gallery)


    pc = sub.add_parser("record", help="write an mp4 of an environment driven by a policy")
    pc.add_argument("env_id", help="e.g. origami_mj/KreslingCrawler-v0 (or KreslingCrawler-v0)")
    pc.add_argument("--policy", default="random", choices=["random", "zero", "mid", "teacher"])
    pc.add_argument("--steps", type=count(1), help="env steps (default: one episode)")
    pc.add_argument("--seconds", type=positive, help="simulated seconds instead of --steps")
    pc.add_argument("--fps", type=positive, help="frame rate aimed at (default: the env's)")
    pc.add_argument("--width", type=count(1, MAX_FRAME), help="frame width, pixels")
    pc.add_argument("--height", type=count(1, MAX_FRAME), help="frame height, pixels")
    pc.add_argument("--seed", type=count(0), default=0)
    pc.add_argument("--env-kwarg", "-k", action="append", metavar="KEY=VALUE",
                    help="constructor argument of the env, repeatable (e.g. -k rows=5)")
    pc.add_argument("--out", default="out/record.mp4")
    add_json(pc)
    pc.set_defaults(func=cmd_record)


def cmd_render(args) -> int:
    """Simulate the sheet (or an MJCF file) and write its video or still."""
    return with_gl_fallback(_render, args)


def _render(args) -> int:
    import mujoco

    from origami_mj.mjcf.builder import BuiltModel, build
    from origami_mj.rendering.video import write_video
    from origami_mj.simulation.simulator import LatticeSimulation

    view = view_kwargs(args)  # validates --width, --height, --fps, --camera first
    prepare_output(args.out)  # fail before simulating, not after
    if args.xml:
        from origami_mj.rendering.video import write_model_video

        if not os.path.isfile(args.xml):
            raise FileNotFoundError(2, "no such MJCF file", args.xml)
        model = mujoco.MjModel.from_xml_path(args.xml)
        data = mujoco.MjData(model)
        frames = []
        steps_per_frame = max(1, int(round(1.0 / (args.fps * model.opt.timestep))))
        n_frames = int(args.seconds * args.fps)
        if n_frames < 1:
            raise ValueError(f"--seconds {args.seconds:g} at --fps {args.fps:g} is invalid: "
                             "it makes no frame")
        for _ in range(n_frames):
            mujoco.mj_step(model, data, steps_per_frame)
            frames.append(data.qpos.copy())
        write_model_video(args.out, _xml_twin(args.xml, view["style"], model),
                          np.array(frames), fps=args.fps, width=args.width,
                          height=args.height, azimuth=view.get("azimuth", 60.0),
                          elevation=view.get("elevation", -35.0))
        print(args.out)
        return 0
    if args.kind != "miura":
        return _render_fold(args, view)
    pattern = miura_from_args(args)
    scene = default_scene(pattern, args.seed)
    built: BuiltModel = build(pattern, scene)
    sim = LatticeSimulation(built)
    dt = scene.timestep
    check_memory(f"--seconds {args.seconds:g}: a run of {args.seconds / dt:.3g} steps",
                 8.0 * (args.seconds / dt) * (2 * built.model.nq + built.model.nsensordata))
    nstep = int(round(args.seconds / dt))
    if nstep < 1 or args.seconds * args.fps < 1:
        raise ValueError(f"--seconds {args.seconds:g} is invalid: must give at least one "
                         f"frame at --fps {args.fps:g} and one {dt:g} s step")
    t = np.arange(nstep) * dt
    u = 2.0 * np.sin(2 * np.pi * (2.0 if args.freq is None else args.freq) * t)
    rec = sim.run(u[:, None], record_qpos=True)
    stride = max(1, int(round(1.0 / (args.fps * dt))))
    idx = np.arange(0, len(t), stride)
    overlay = _render_overlay(args, built, t, u, rec, idx)
    if args.out.lower().endswith(".png"):  # a still of the last frame
        from origami_mj.rendering.video import render_still

        k = idx[-1]
        if overlay is not None:
            overlay.times = t[k:k + 1]
        render_still(args.out, built, rec.qpos[k], args.width, args.height,
                     ctrl=u[k:k + 1], overlay=overlay, **view)
    else:
        write_video(args.out, built, rec.qpos[idx], fps=1.0 / (stride * dt),
                    width=args.width, height=args.height, ctrl_frames=u[idx, None],
                    overlay=overlay, **view)
    print(args.out)
    return 0


def _render_fold(args, view) -> int:
    """``render FILE.fold``: the imported sheet folding toward its target and back."""
    from origami_mj.patterns import from_fold
    from origami_mj.rendering.video import render_still, write_video
    from origami_mj.robots.sheet import SheetRobot

    if not args.kind.lower().endswith(".fold"):
        raise ValueError(f"kind={args.kind!r} is invalid: must be 'miura' or a .fold file")
    if not os.path.isfile(args.kind):
        raise FileNotFoundError(2, "no such FOLD file", args.kind)
    pattern = from_fold(args.kind, frame=args.frame, scale=args.scale)
    freq = 1.0 / args.seconds if args.freq is None else args.freq
    # Table 5.1's material (fast modes: the sheet follows its rest angles, where the
    # appendix material takes seconds to fold) at a 0.2 ms Euler step (0.4 ms, the
    # reservoir's, diverges on a flat 9 x 9 Miura folding)
    robot = SheetRobot(pattern, target_percent=args.percent, ground=False,
                       frequency=max(freq, 1e-9), material="table", timestep=2e-4,
                       crease_k_range=None)
    n = int(round(args.seconds / robot.sample_period))
    if n < 1 or args.seconds * args.fps < 1:
        raise ValueError(f"--seconds {args.seconds:g} is invalid: must give at least one "
                         f"frame at --fps {args.fps:g} and one {robot.sample_period:g} s "
                         "sample")
    t = np.arange(n) * robot.sample_period
    z = robot.targets(t) if freq > 0 else np.tile(robot.fold_action(), (n, 1))
    stride = max(1, int(round(1.0 / (args.fps * robot.sample_period))))
    run = robot.run(n, targets=z, record_every=stride)
    ctrl = z[::stride][:len(run.qpos)]
    if args.out.lower().endswith(".png"):  # a still of the last frame
        render_still(args.out, robot.built, run.qpos[-1], args.width, args.height,
                     ctrl=ctrl[-1], **view)
    else:
        write_video(args.out, robot.built, run.qpos, fps=1.0 / (stride * robot.sample_period),
                    width=args.width, height=args.height, ctrl_frames=ctrl, **view)
    print(args.out)
    return 0


def _xml_twin(path, style, model):
    """The file's model with the floor and sky, or the model itself when the text does
    not compile outside its folder (relative asset paths)."""
    from origami_mj.rendering.style import styled_model

    with open(path) as f:
        xml = f.read()
    try:
        twin = styled_model(xml, style)
    except ValueError:
        return model
    return twin if twin.nq == model.nq else model


def _render_overlay(args, built, t, u, rec, idx):
    """``--overlay``: a time stamp, and with 'plot' the input creases' angle changes."""
    if args.overlay == "none":
        return None
    from origami_mj.rendering.overlay import Overlay, PlotPanel

    panel = None
    if args.overlay == "plot":
        inputs = built.scene.actuation[0].hinges[:3]
        col = {int(h): i for i, h in enumerate(built.scene.sensors)}
        rest = built.params.hinge_rest
        curves = [(f"crease {int(h)}", np.degrees(rec.crease_angles[:, col[int(h)]] - rest[h]))
                  for h in inputs]
        curves.append(("10 x input u", 10 * u, {"ls": "--", "color": "0.4"}))
        panel = PlotPanel(t, curves, width=max(1, args.width // 2), height=args.height,
                          ylabel="input crease change (deg)")
    return Overlay(times=t[idx], panel=panel)


def cmd_gallery(args) -> int:
    """Write the README's pictures; print each file's frames and size."""
    return with_gl_fallback(_gallery, args)


def _gallery(args) -> int:
    from origami_mj.rendering.gallery import make_gallery

    records = make_gallery(args.out, small=args.small, only=args.only)
    if args.json:
        print(json_text(records, indent=2))
    else:
        for r in records:
            fill = ("" if r["model_fraction"] is None else
                    f", model fills {100 * r['model_fraction']:.0f} % of the first frame")
            print(f"wrote {r['file']}: {r['frames']} frame(s), {r['bytes'] / 1e6:.2f} MB{fill}")
    return 0


def cmd_record(args) -> int:
    """Write a video of an env driven by a policy; print what was written."""
    return with_gl_fallback(_record, args)


def _record(args) -> int:
    import ast

    from origami_mj.rendering.record import record

    kwargs = {}
    for item in args.env_kwarg or []:
        key, sep, value = item.partition("=")
        if not sep or not key:
            raise ValueError(f"--env-kwarg {item!r} is invalid: must be KEY=VALUE")
        try:
            kwargs[key] = ast.literal_eval(value)
        except (ValueError, SyntaxError):
            kwargs[key] = value
    if args.width:
        kwargs["width"] = args.width
    if args.height:
        kwargs["height"] = args.height
    out = record(args.env_id, args.policy, args.out, steps=args.steps, seconds=args.seconds,
                 fps=args.fps, seed=args.seed, **kwargs)
    if args.json:
        report(out, True)
    else:
        print(f"wrote {out['path']}: {out['frames']} frames of {out['frame_shape'][1]}x"
              f"{out['frame_shape'][0]} at {out['fps']:g} fps, {out['steps']} steps, "
              f"{out['episodes']} episode(s), total reward {out['total_reward']:.4g}")
    return 0
