"""The ``origami-mj`` command line: pattern counts, MJCF export, rendering, the demo.

    origami-mj pattern miura --rows 9 --cols 9 --a 0.016 --b 0.010 --sector-deg 50 --fold-deg 60 --json
    origami-mj export miura --out assets/miura_9x9.xml
    origami-mj render miura --seconds 2 --out out/miura.mp4
    origami-mj render --xml assets/miura_9x9.xml --seconds 1 --out out/file.mp4
    origami-mj demo [--out out/demo] [--seconds 4] [--json]
    origami-mj crawl kresling --cycles 3 --period 4 --json   # one-actuator crawlers (Ch. 3-4)
    origami-mj robot crawler --seconds 60 --json          # reservoir-driven Miura crawler
    origami-mj robot quadruped --gait trot --seconds 20 --video out/trot.mp4
    origami-mj optimize --task quadratic --budget 300 --workers 2 --out DIR --json  # CMA-ES
    origami-mj viewer-plugin     # link the plugin into mujoco's folder for mujoco.viewer

Lengths are metres, angles degrees where the flag says ``-deg``.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import sys

import numpy as np

from origami_mj.atomic import atomic_write_text, prepare_output
from origami_mj.cli_types import (EXPECTED_ERRORS, MAX_FRAME, Parser, count, finite, nonnegative,
                                  one_line, positive)


def _miura_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--rows", type=count(3), default=9, help="nodes along y (m), >= 3")
    p.add_argument("--cols", type=count(3), default=9, help="nodes along x (n), >= 3")
    p.add_argument("--a", type=positive, default=0.016, help="straight crease length, m")
    p.add_argument("--b", type=positive, default=0.010, help="zig-zag crease length, m")
    p.add_argument("--sector-deg", type=finite, default=50.0,
                   help="sector angle gamma, deg, in (0, 90)")
    p.add_argument("--fold-deg", type=finite, default=60.0,
                   help="fold angle theta, deg, in [0, 90)")


def _miura(args):
    from origami_mj.patterns import miura_ori

    return miura_ori(args.cols, args.rows, a=args.a, b=args.b,
                     sector_angle=math.radians(args.sector_deg),
                     fold_angle=math.radians(args.fold_deg))


def _default_scene(pattern, seed: int):
    from origami_mj.reservoir.sheet import baseline_scene

    return baseline_scene(pattern, np.random.default_rng(seed), gravity=False,
                          draw_facets=True)


def cmd_pattern(args) -> int:
    pattern = _miura(args)
    summary = pattern.summary()
    if args.json:
        print(json.dumps(summary, allow_nan=False))
    else:
        for k, v in summary.items():
            print(f"{k:>13}: {v}")
    return 0


def cmd_export(args) -> int:
    from origami_mj.mjcf.builder import mjcf_xml

    pattern = _miura(args)
    prepare_output(args.out)
    xml = mjcf_xml(pattern, _default_scene(pattern, args.seed), draw_facets=True)
    atomic_write_text(args.out, xml)
    print(args.out)
    return 0


def cmd_export_all(args) -> int:
    from origami_mj.default_models import write_default_models

    for path in write_default_models(args.out):
        print(path)
    return 0


def _with_gl_fallback(run, args) -> int:
    """Run a rendering command; if EGL cannot make a context, re-run it under OSMesa.

    MuJoCo picks its GL backend at import, so the retry is a fresh process.
    """
    if os.environ.get("MUJOCO_GL") != "osmesa" and not os.environ.get("_ORIGAMI_NO_FALLBACK"):
        try:
            return run(args)
        except Exception as exc:  # noqa: BLE001 - any backend failure falls back
            from origami_mj.rendering.video import RenderError

            if not isinstance(exc, RenderError):
                raise
            print(f"EGL failed ({exc}); retrying with OSMesa", file=sys.stderr)
            env = dict(os.environ, MUJOCO_GL="osmesa", PYOPENGL_PLATFORM="osmesa",
                       _ORIGAMI_NO_FALLBACK="1")
            return subprocess.call([sys.executable, "-m", "origami_mj.cli", *sys.argv[1:]],
                                   env=env)
    return run(args)


def cmd_render(args) -> int:
    return _with_gl_fallback(_render, args)


def _render(args) -> int:
    import mujoco

    from origami_mj.mjcf.builder import BuiltModel, build
    from origami_mj.rendering.video import write_video
    from origami_mj.simulation.simulator import LatticeSimulation

    from origami_mj.rendering.options import view_kwargs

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
    pattern = _miura(args)
    scene = _default_scene(pattern, args.seed)
    built: BuiltModel = build(pattern, scene)
    sim = LatticeSimulation(built)
    dt = scene.timestep
    nstep = int(round(args.seconds / dt))
    if nstep < 1 or args.seconds * args.fps < 1:
        raise ValueError(f"--seconds {args.seconds:g} is invalid: must give at least one "
                         f"frame at --fps {args.fps:g} and one {dt:g} s step")
    t = np.arange(nstep) * dt
    u = 2.0 * np.sin(2 * np.pi * args.freq * t)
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
    return _with_gl_fallback(_gallery, args)


def _gallery(args) -> int:
    from origami_mj.rendering.gallery import make_gallery

    records = make_gallery(args.out, small=args.small, only=args.only)
    if args.json:
        print(json.dumps(records, indent=2, allow_nan=False))
    else:
        for r in records:
            fill = ("" if r["model_fraction"] is None else
                    f", model fills {100 * r['model_fraction']:.0f} % of the first frame")
            print(f"wrote {r['file']}: {r['frames']} frame(s), {r['bytes'] / 1e6:.2f} MB{fill}")
    return 0


def cmd_demo(args) -> int:
    from origami_mj.demo import run_demo

    summary = run_demo(out_dir=args.out, seconds=args.seconds, seed=args.seed,
                       video=not args.no_video)
    if args.json:
        print(json.dumps(summary, indent=2, allow_nan=False))
    else:
        p, s, sim = summary["pattern"], summary["settle"], summary["simulation"]
        print(f"9x9 Miura reservoir: {p['nodes']} nodes, {p['bars']} bars, "
              f"{p['fold_creases']} fold creases, {p['facet_hinges']} facet hinges")
        print(f"inputs: {summary['input_creases']} creases, sensors: "
              f"{summary['sensor_creases']} creases")
        print(f"settle under gravity: max sag {s['max_sag_m'] * 1e3:.3f} mm, "
              f"{s['newton_iterations']} Newton steps, residual {s['residual_N']:.1e} N, "
              f"{s['wall_seconds']:.2f} s")
        print(f"simulated {sim['seconds']} s ({sim['integrator']}, dt {sim['timestep_s'] * 1e3:g} ms)"
              f" in {sim['wall_seconds']:.2f} s: {sim['real_time_factor']:.1f}x real time")
        print(f"crease excursion: max {summary['max_crease_excursion_rad']:.4f} rad, "
              f"mean {summary['mean_crease_excursion_rad']:.4f} rad")
        kc = summary["kresling_crawler"]
        print(f"Kresling crawler (one actuator): {kc['snap_throughs']} snap-throughs in "
              f"{kc['cycles']:g} cycles, {kc['displacement_m'] * 1e3:.1f} mm forward "
              f"({', '.join(f'{g * 1e3:.1f}' for g in kc['gait_lengths_m'])} mm per cycle), "
              f"{kc['real_time_factor']:.1f}x real time")
        for k, v in summary["outputs"].items():
            if isinstance(v, str):
                print(f"wrote {k}: {v}")
        if "video" in kc:
            print(f"wrote crawler video: {kc['video']}")
        vp = summary["vanderpol_closed_loop"]
        mse = f"{vp['mse']:.2e}" if vp["mse"] is not None else f"diverged ({vp['diverged']})"
        print(f"Van der Pol in closed loop (seed {vp['seed']}): MSE of the first 10 s {mse} "
              f"(the dissertation's best: {vp['dissertation_best_mse']:.2e}), recovered from "
              f"rest: {vp['recovered']}, {vp['wall_seconds']:.1f} s; wrote {vp['phase_portrait']}")
        qt = summary["quadruped_trot"]
        lags = ", ".join(f"{v:+.2f}" for v in qt["phase_lags"])
        print(f"quadruped trot (reservoir closed loop, {qt['closed_seconds']:g} s after "
              f"{qt['train_seconds']:g} s of training): MSE {qt['mse']:.2e}, leg lags "
              f"{lags} rad (Eq. 5.22: pi, pi, 0), walked {qt['displacement'] * 1e3:+.1f} mm "
              f"({qt['speed_body_lengths_per_s']:.2f} body lengths/s, heading "
              f"{qt['heading_change_deg']:+.1f} deg) on friction, "
              f"{qt['real_time_factor']:.2f}x real time")
        if "video" in qt:
            print(f"wrote quadruped video: {qt['video']}")
    return 0


def _ground_robot(args) -> int:
    """The reservoir-driven robots of Section 5.6 (Miura crawler, quadruped)."""
    import time

    t0 = time.perf_counter()
    view = _robot_view(args)  # bad picture options fail before the long run
    common = dict(seed=args.seed, contact=not args.no_contact)
    if args.name == "manipulator":
        from origami_mj.cli_manipulator import run_manipulator

        return _report(run_manipulator(args, view), args.json)
    if args.name == "crawler":
        from origami_mj.robots.miura_crawler import TURN_INPUTS, MiuraCrawler

        if args.friction is not None:
            common["friction"] = args.friction
        if args.preset is not None:
            common["preset"] = args.preset
        robot = MiuraCrawler(anchors=not args.no_anchors, **common)
        train = 100.0 if args.train_seconds is None else args.train_seconds
        seconds = 60.0 if args.seconds is None else args.seconds
        record = max(1, int(round(1.0 / (30.0 * robot.sample_period)))) if args.video else 0
        out, tr, cl = robot.experiment(train_seconds=train, closed_seconds=seconds,
                                       record_every=record, turn=TURN_INPUTS[args.turn])
    else:
        from origami_mj.robots.quadruped import OrigamiQuadruped

        qkw = {} if args.friction is None else {"friction": args.friction}
        if args.preset is not None:
            qkw["preset"] = args.preset
        robot = OrigamiQuadruped(gait=args.gait, design=args.design, **qkw, **common)
        train = robot.train_seconds if args.train_seconds is None else args.train_seconds
        switch = args.switch_to or []
        # long enough for each part's lags to settle (and the push's third, if any)
        need = (1 + len(switch)) * (5.0 + 2.0 / robot.frequency + (2.0 if switch else 0.0)) \
            * (1.5 if args.push else 1.0)
        seconds = max(20.0, need) if args.seconds is None else args.seconds
        record = max(1, int(round(1.0 / (30.0 * robot.sample_period)))) if args.video else 0
        out, tr, cl = robot.experiment(train_seconds=train, closed_seconds=seconds,
                                       record_every=record, switch_to=switch or None,
                                       push=args.push)
    if args.video:
        from origami_mj.rendering.video import write_video

        frames = np.concatenate([tr.qpos, cl.qpos]) if args.video_all else cl.qpos
        times = np.concatenate([tr.qpos_time, cl.qpos_time]) if args.video_all else cl.qpos_time
        overlay = None
        if args.overlay != "none":
            from origami_mj.rendering.overlay import Overlay
            from origami_mj.rendering.panels import robot_panel

            panel = (robot_panel(robot, cl, max(1, args.width // 2), args.height)
                     if args.overlay == "plot" else None)
            overlay = Overlay(times=times, panel=panel)
        write_video(args.video, robot.built, frames, fps=1.0 / (record * robot.sample_period),
                    width=args.width, height=args.height, overlay=overlay, **view)
        out["video"] = args.video
    out["wall_seconds"] = time.perf_counter() - t0
    return _report(out, args.json)


def _robot_view(args) -> dict:
    """FrameRenderer keywords of ``robot ... --video`` (fitted, tracking camera)."""
    from origami_mj.rendering.options import view_kwargs

    view = view_kwargs(args)
    if args.camera == "auto":
        view["elevation"] = -35.0 if args.name == "crawler" else -25.0
    return view


def _report(out: dict, as_json: bool) -> int:
    """Print a command's numbers: JSON, or one aligned ``key: value`` line each."""
    if as_json:
        print(json.dumps(out, indent=2, allow_nan=False))
    else:
        width = max(len(k) for k in out)
        for k, v in out.items():
            print(f"{k:>{width}}: {v}")
    return 0


def cmd_crawl(args) -> int:
    """``origami-mj crawl {kresling,compliant}``: the multistable one-actuator crawlers."""
    args.name = {"kresling": "kresling-crawler", "compliant": "compliant-crawler"}[args.kind]
    args.cycle_period = args.period
    args.full_events = True
    return cmd_robot(args)


def cmd_robot(args) -> int:
    import time

    if args.name in ("crawler", "quadruped", "manipulator"):
        return _with_gl_fallback(_ground_robot, args) if args.video else _ground_robot(args)
    from origami_mj.robots.kresling_crawler import KreslingCrawler, gait_analysis

    t0 = time.perf_counter()
    if args.cycle_period is None:
        args.cycle_period = 4.0 if args.name == "kresling-crawler" else 8.0
    if args.name == "kresling-crawler":
        crawler = KreslingCrawler(cycle_period=args.cycle_period,
                                  preset=getattr(args, "preset", None))
        rec = crawler.run(cycles=args.cycles)
        track = ("ring1", 0.35)
        g = gait_analysis(rec)
    else:
        from origami_mj.robots.compliant_crawler import compliant_analysis, design_crawler

        design = "bidirectional" if getattr(args, "design", "per-direction") == "bidirectional" else None
        crawler = design_crawler(args.direction, cycle_period=args.cycle_period, design=design,
                                 preset=getattr(args, "preset", None))
        res = crawler.run(cycles=args.cycles)
        rec = res.record
        track = (None, None)
        g = compliant_analysis(res)  # gait_analysis of the run plus the pads' own slips
    out = {
        "robot": args.name,
        "cycles": args.cycles,
        "displacement": g["displacement"],
        "mean_speed": g["mean_speed"],
        "gait_lengths": g["gait_lengths"],
        "snap_throughs": len(g["snap_throughs"]),
        "anchor_switches": ([{"time": s["time"], "to": s["to"]} for s in g["anchor_switches"]]
                            if getattr(args, "full_events", False)
                            else [s["to"] for s in g["anchor_switches"]]),
        "jumps": [{"time": e["time"], "total_length": e["total_length"]}
                  for e in g["snap_throughs"]],
        "tail_backslip": g["tail_backslip"],
        "real_time_factor": g["real_time_factor"],
        "wall_seconds": time.perf_counter() - t0,
    }
    # slip of the anchor that should hold, around each switch of the holding anchor
    out["preset"] = getattr(args, "preset", None)
    out["switch_slips"] = [{k: s[k] for k in ("time", "from", "anchor", "slip", "net")}
                           for s in g["switch_slips"]]
    out["slip_per_cycle"] = g["slip_per_cycle"]
    if args.name == "kresling-crawler":
        out["cpu_real_time_factor"] = g["cpu_real_time_factor"]
        out["unanchored_fraction"] = g["unanchored_fraction"]
        out["cycle_problem"] = g["cycle_problem"]
    if args.video:
        from origami_mj.rendering.video import write_model_video

        from origami_mj.rendering.style import crawler_twin

        m = crawler_twin(crawler)  # floor, sky and lights on a drawing twin
        dt = rec.time[1] - rec.time[0]
        stride = max(1, int(round(1.0 / (30.0 * dt))))
        qpos = rec.qpos[::stride]
        write_model_video(args.video, m, qpos, fps=1.0 / (stride * dt), track_body=track[0],
                          distance=track[1], azimuth=120.0, elevation=-25.0,
                          width=getattr(args, "width", 640), height=getattr(args, "height", 480))
        out["video"] = args.video
    return _report(out, args.json)


def cmd_record(args) -> int:
    return _with_gl_fallback(_record, args)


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
        print(json.dumps(out, indent=2, allow_nan=False))
    else:
        print(f"wrote {out['path']}: {out['frames']} frames of {out['frame_shape'][1]}x"
              f"{out['frame_shape'][0]} at {out['fps']:g} fps, {out['steps']} steps, "
              f"{out['episodes']} episode(s), total reward {out['total_reward']:.4g}")
    return 0


def cmd_reservoir(args) -> int:
    """Train and run one reservoir task; prints ``task``, ``mse``, ``recovered``, ``wall_seconds``.

    ``mse``: closed-loop MSE over the first 10 s (pattern, modulation and hybrid tasks,
    C.2's definition; None if the loop diverged, with ``diverged`` saying why) or the test
    MSE per target (emulation). ``recovered``: the closed loop from total rest reaches the
    cycle (pattern tasks; modulation/hybrid: the envelope follows the target's).
    """
    from origami_mj.reservoir.experiments import (
        EMULATION_NAMES, public, run_emulation, run_hybrid, run_modulation, run_pattern)
    from origami_mj.patterns.miura import miura_ori

    pattern = None if (args.rows, args.cols) == (9, 9) else miura_ori(
        args.cols, args.rows, a=0.016, b=0.010, sector_angle=math.radians(50.0),
        fold_angle=math.radians(60.0))
    material = {} if args.material is None else {"material": args.material}
    train = {} if args.train_seconds is None else {"train_seconds": args.train_seconds}
    if args.task == "emulation":
        seconds = train.get("train_seconds", 100.0)
        res = public(run_emulation(pattern, seconds=seconds, seed=args.seed, **material))
        res["mse"] = {name: res["results"]["tau=0"][name]["mse_test"] for name in EMULATION_NAMES}
        res["recovered"] = None
    elif args.task in ("modulation", "hybrid"):
        run = run_hybrid if args.task == "hybrid" else run_modulation
        res = public(run(pattern, seed=args.seed, closed_seconds=args.closed_seconds,
                         rest_seconds=args.closed_seconds, **train, **material))
    else:
        res = public(run_pattern(args.task, pattern=pattern, seed=args.seed,
                                 closed_seconds=args.closed_seconds, **train, **material))
    if args.json:
        print(json.dumps(res, indent=2, default=float, allow_nan=False))
    else:
        for k, v in res.items():
            print(f"{k:>22}: {v}")
    return 0


def cmd_viewer_plugin(args) -> int:
    from origami_mj.mjcf.plugin import install_into_mujoco_plugin_dir

    print(install_into_mujoco_plugin_dir())
    return 0


def main(argv=None) -> int:
    parser = Parser(prog="origami-mj", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)

    pp = sub.add_parser("pattern", help="generate a crease pattern and print its counts")
    pp_sub = pp.add_subparsers(dest="kind", required=True)
    pm = pp_sub.add_parser("miura", help="Miura-ori sheet")
    _miura_args(pm)
    pm.add_argument("--json", action="store_true")
    pm.set_defaults(func=cmd_pattern)

    pe = sub.add_parser("export", help="write the MJCF of a pattern (opens in mujoco.viewer)")
    pe_sub = pe.add_subparsers(dest="kind", required=True)
    pem = pe_sub.add_parser("miura")
    _miura_args(pem)
    pem.add_argument("--seed", type=count(0), default=0)
    pem.add_argument("--out", default="assets/miura_9x9.xml")
    pem.set_defaults(func=cmd_export)
    pea = pe_sub.add_parser("all", help="every default model, into a folder")
    pea.add_argument("--out", default="assets")
    pea.set_defaults(func=cmd_export_all)

    pr = sub.add_parser("render", help="simulate and render to mp4 (headless)")
    pr.add_argument("kind", nargs="?", choices=["miura"], default="miura")
    _miura_args(pr)
    pr.add_argument("--xml", help="render this MJCF file instead of a generated pattern")
    pr.add_argument("--seconds", type=positive, default=2.0, help="simulated s, > 0")
    pr.add_argument("--freq", type=nonnegative, default=2.0, help="input frequency, Hz")
    pr.add_argument("--fps", type=positive, default=30.0, help="frames per s, > 0")
    pr.add_argument("--seed", type=count(0), default=0)
    pr.add_argument("--out", default="out/render.mp4", help=".mp4, .gif (a loop) or .png "
                    "(a still of the last frame)")
    from origami_mj.rendering.options import add_view_args

    add_view_args(pr, fps=False)
    pr.set_defaults(func=cmd_render)

    pg = sub.add_parser("gallery", help="the README's pictures (PNG stills, GIF loops)")
    pg.add_argument("--out", default="docs")
    pg.add_argument("--only", action="append", metavar="NAME",
                    help="one picture (repeatable): reservoir_roles, reservoir_strain, "
                         "quadruped_trot, miura_crawler")
    pg.add_argument("--small", action="store_true", help="tiny frames and runs (tests)")
    pg.add_argument("--json", action="store_true")
    pg.set_defaults(func=cmd_gallery)

    pd = sub.add_parser("demo", help="the main job: reservoir sheet, settle, drive, outputs")
    pd.add_argument("--out", default="out/demo")
    pd.add_argument("--seconds", type=positive, default=4.0)
    pd.add_argument("--seed", type=count(0), default=0)
    pd.add_argument("--no-video", action="store_true")
    pd.add_argument("--json", action="store_true")
    pd.set_defaults(func=cmd_demo)

    pb = sub.add_parser("robot", help="simulate a robot and report its gait")
    pb.add_argument("name", choices=["kresling-crawler", "compliant-crawler", "crawler",
                                     "quadruped", "manipulator"],
                    help="crawler: the reservoir-driven Miura crawler (5.6.1); quadruped: "
                         "the arc-Miura quadruped (5.6.2)")
    pb.add_argument("--gait", choices=["walk", "trot", "bound"], default="trot",
                    help="quadruped: the gait its reservoir is trained for (Eqs 5.21-5.23)")
    pb.add_argument("--seconds", type=positive, default=None,
                    help="crawler/quadruped: closed-loop seconds (default 60 / 20)")
    pb.add_argument("--train-seconds", type=positive, default=None,
                    help="crawler/quadruped: teacher-forcing seconds (default 100 / 120)")
    pb.add_argument("--seed", type=count(0), default=0)
    pb.add_argument("--no-contact", action="store_true",
                    help="crawler/quadruped: no ground (measures what contact costs)")
    pb.add_argument("--no-anchors", action="store_true", help="crawler: friction only")
    pb.add_argument("--turn", choices=["left", "right", "none"], default="none",
                    help="crawler: the turn input during the closed loop (MiuraCrawler.turn)")
    pb.add_argument("--switch-to", choices=["walk", "trot", "bound"], nargs="+", default=None,
                    help="quadruped: then switch the readout to these gaits in turn (the "
                         "closed loop split into equal parts), e.g. --gait trot --switch-to "
                         "walk bound")
    pb.add_argument("--design", choices=["walking", "text"], default="walking",
                    help="quadruped: 'walking' (two feedback groups per leg, paper-light, "
                         "walks on friction) or 'text' (Section 5.6.2's one group per leg)")
    pb.add_argument("--friction", type=nonnegative, default=None,
                    help="crawler/quadruped: Coulomb friction of the ground (crawler "
                         "default 0.05; quadruped 0.4, paper/card on wood or plastic)")
    pb.add_argument("--preset", choices=["fast", "balanced", "reference"], default=None,
                    help="crawler/quadruped: accuracy preset (timestep); quadruped walking "
                         "design: fast 0.125 ms (converged), reference 0.05 ms")
    pb.add_argument("--push", type=nonnegative, default=0.0,
                    help="quadruped: a lateral push of this many N s at a third of the closed loop")
    pb.add_argument("--video-all", action="store_true",
                    help="crawler/quadruped: the video shows the training too")
    pb.add_argument("--cycles", type=positive, default=3.0)
    pb.add_argument("--cycle-period", type=positive, default=None,
                    help="s per actuation cycle (default 4 s Kresling, 8 s compliant)")
    pb.add_argument("--direction", choices=["forward", "backward"], default="forward",
                    help="compliant crawler: the Cycle-1 (forward) or Cycle-2 (backward) design")
    pb.add_argument("--video", help="write an mp4 (or .gif) of the run here")
    from origami_mj.rendering.options import add_view_args

    from origami_mj.cli_manipulator import add_manipulator_args

    add_manipulator_args(pb)
    add_view_args(pb, fps=False)  # crawler/quadruped videos (width/height: all robots)
    pb.add_argument("--json", action="store_true")
    pb.set_defaults(func=cmd_robot)

    pk = sub.add_parser("crawl", help="a one-actuator multistable crawler: gait, jumps, anchors")
    pk.add_argument("kind", choices=["kresling", "compliant"])
    pk.add_argument("--cycles", type=positive, default=3.0)
    pk.add_argument("--period", type=positive, default=None,
                    help="s per actuation cycle (default 4 s Kresling, 8 s compliant)")
    pk.add_argument("--direction", choices=["forward", "backward"], default="forward",
                    help="compliant: the Cycle-1 (forward) or Cycle-2 (backward) design")
    pk.add_argument("--design", choices=["per-direction", "bidirectional"], default="per-direction",
                    help="compliant: one design per direction (Cycle-1 / Cycle-2 references), "
                         "or the ONE bidirectional design, whose direction is set by the "
                         "length range swept")
    pk.add_argument("--preset", choices=["fast", "balanced", "reference"], default=None,
                    help="accuracy preset (integrator + timestep; Kresling: "
                         "KRESLING_CRAWLER_PRESETS, compliant: ACCURACY_PRESETS); default "
                         "the model's own (= balanced)")
    pk.add_argument("--video", help="write an mp4 of the run here")
    pk.add_argument("--json", action="store_true")
    pk.set_defaults(func=cmd_crawl)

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
    pc.add_argument("--json", action="store_true")
    pc.set_defaults(func=cmd_record)

    pq = sub.add_parser("reservoir", help="train the origami reservoir on a task (Section 5.3)")
    pq.add_argument("--task", default="vanderpol",
                    choices=["emulation", "quadratic", "vanderpol", "lissajous", "modulation",
                             "hybrid"])
    pq.add_argument("--rows", type=count(3), default=9)
    pq.add_argument("--cols", type=count(3), default=9)
    pq.add_argument("--seed", type=count(0), default=0)
    pq.add_argument("--train-seconds", type=positive, default=None,
                    help="teacher forcing, s (default: 100; modulation/hybrid: C.2's 500; "
                         "emulation: the whole run)")
    pq.add_argument("--closed-seconds", type=positive, default=100.0,
                    help="closed loop after training and from rest, s")
    pq.add_argument("--material", default=None, choices=["appendix", "table"],
                    help="default: the task's (appendix for closed loops, table for emulation)")
    pq.add_argument("--json", action="store_true")
    pq.set_defaults(func=cmd_reservoir)

    pv = sub.add_parser("viewer-plugin", help="make `python -m mujoco.viewer` load the plugin")
    pv.set_defaults(func=cmd_viewer_plugin)

    # the quasi-static commands (kresling, cycle, figures) live beside the mechanics
    from origami_mj.cli_mechanics import register as register_mechanics

    register_mechanics(sub)
    from origami_mj.cli_optimize import register as register_optimize

    register_optimize(sub)

    args = parser.parse_args(argv)  # a bad argument: one line (Parser.error), exit 2
    try:
        return args.func(args)
    except KeyboardInterrupt:
        print("origami-mj: interrupted", file=sys.stderr)
        return 130
    except EXPECTED_ERRORS as exc:
        print(f"origami-mj: error: {one_line(exc)}", file=sys.stderr)
        return 1 if isinstance(exc, (OSError, RuntimeError, MemoryError)) else 2




if __name__ == "__main__":
    sys.exit(main())
