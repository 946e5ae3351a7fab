"""``origami-mj robot NAME`` and ``origami-mj crawl KIND``: simulate a robot, report its gait.

    origami-mj robot kresling-crawler --cycles 3 --json     # Chapter 3, in a pipe
    origami-mj robot compliant-crawler --direction backward  # Chapter 4
    origami-mj robot crawler --seconds 60 --turn left        # Section 5.6.1, reservoir-driven
    origami-mj robot quadruped --gait trot --video out/trot.mp4  # Section 5.6.2
    origami-mj robot manipulator --trajectory figure8        # Section 5.6
    origami-mj crawl kresling --cycles 3 --period 4 --json   # the crawlers, events timed

Each robot has a sub-parser of its own, so an option that does not apply to a robot is an
error rather than ignored. Lengths in m, times in s, forces in N.
"""

from __future__ import annotations

import time

import numpy as np

from .common import add_json, count, nonnegative, positive, report, with_gl_fallback
from .view import add_view_args, view_kwargs

PRESETS = ["fast", "balanced", "reference"]
ONE_ACTUATOR = {"kresling": "kresling-crawler", "compliant": "compliant-crawler"}


def register(sub) -> None:
    """Add the ``robot`` command (one sub-parser per robot) and ``crawl``."""
    pb = sub.add_parser("robot", help="simulate a robot and report its gait",
                        description="Simulate one of the robots and report its gait. "
                                    "`origami-mj robot NAME --help` lists NAME's options.")
    robots = pb.add_subparsers(dest="name", required=True, metavar="NAME")
    for name, help_ in (("kresling-crawler", "one-actuator Kresling crawler in a pipe (Ch. 3)"),
                        ("compliant-crawler", "one-actuator compliant crawler (Ch. 4)")):
        p = robots.add_parser(name, help=help_, description=help_)
        _one_actuator_args(p, compliant=name == "compliant-crawler", period_flag="--cycle-period")
        p.set_defaults(func=cmd_robot, full_events=False)
    for name, help_ in (("crawler", "reservoir-driven Miura crawler on the ground (5.6.1)"),
                        ("quadruped", "reservoir-driven arc-Miura quadruped (5.6.2)")):
        p = robots.add_parser(name, help=help_, description=help_)
        _ground_robot_args(p, quadruped=name == "quadruped")
        p.set_defaults(func=cmd_robot)
    p = robots.add_parser("manipulator", help="reservoir-driven hanging manipulator (5.6)",
                          description="The reservoir-driven origami manipulator: the tip "
                                      "follows a path in closed loop.")
    _closed_loop_args(p, default_seconds="30", default_train="100")
    from .manipulator import add_manipulator_args

    add_manipulator_args(p)
    p.add_argument("--video", help="write an mp4 (or .gif) of the closed loop here")
    add_view_args(p, fps=False)
    add_json(p)
    p.set_defaults(func=cmd_robot)

    pk = sub.add_parser("crawl", help="a one-actuator multistable crawler: gait, jumps, anchors",
                        description="The one-actuator multistable crawlers (Chapters 3-4), "
                                    "with every anchor switch timed.")
    kinds = pk.add_subparsers(dest="kind", required=True, metavar="KIND")
    for kind in ONE_ACTUATOR:
        p = kinds.add_parser(kind, help=f"the {ONE_ACTUATOR[kind]}")
        _one_actuator_args(p, compliant=kind == "compliant", period_flag="--period")
        p.set_defaults(func=cmd_robot, name=ONE_ACTUATOR[kind], full_events=True)


def _one_actuator_args(p, compliant: bool, period_flag: str) -> None:
    p.add_argument("--cycles", type=positive, default=3.0, help="actuation cycles, > 0")
    default = "8" if compliant else "4"
    p.add_argument(period_flag, dest="cycle_period", type=positive, default=None,
                   help=f"s per actuation cycle, > 0 (default {default} s)")
    if compliant:
        p.add_argument("--direction", choices=["forward", "backward"], default="forward",
                       help="the Cycle-1 (forward) or Cycle-2 (backward) design")
        p.add_argument("--design", choices=["per-direction", "bidirectional"],
                       default="per-direction",
                       help="one design per direction (Cycle-1 / Cycle-2 references), or the "
                            "ONE bidirectional design, whose direction is set by the length "
                            "range swept")
    p.add_argument("--preset", choices=PRESETS, default=None,
                   help="accuracy preset (integrator + timestep); default the model's own "
                        "(= balanced)")
    p.add_argument("--video", help="write an mp4 (or .gif) of the run here")
    p.add_argument("--width", type=count(1), default=640, help="video frame width, pixels")
    p.add_argument("--height", type=count(1), default=480, help="video frame height, pixels")
    add_json(p)


def _closed_loop_args(p, default_seconds: str, default_train: str) -> None:
    p.add_argument("--seconds", type=positive, default=None,
                   help=f"closed-loop seconds, > 0 (default {default_seconds})")
    p.add_argument("--train-seconds", type=positive, default=None,
                   help=f"teacher-forcing seconds, > 0 (default {default_train})")
    p.add_argument("--seed", type=count(0), default=0, help="seed of the feedback creases")


def _ground_robot_args(p, quadruped: bool) -> None:
    _closed_loop_args(p, "20" if quadruped else "60", "120" if quadruped else "100")
    p.add_argument("--no-contact", action="store_true",
                   help="no ground (measures what contact costs)")
    if quadruped:
        p.add_argument("--gait", choices=["walk", "trot", "bound"], default="trot",
                       help="the gait its reservoir is trained for (Eqs 5.21-5.23)")
        p.add_argument("--switch-to", choices=["walk", "trot", "bound"], nargs="+", default=None,
                       help="then switch the readout to these gaits in turn (the closed loop "
                            "split into equal parts), e.g. --gait trot --switch-to walk bound")
        p.add_argument("--design", choices=["walking", "text"], default="walking",
                       help="'walking' (two feedback groups per leg, paper-light, walks on "
                            "friction) or 'text' (Section 5.6.2's one group per leg)")
        p.add_argument("--push", type=nonnegative, default=0.0,
                       help="a lateral push of this many N s at a third of the closed loop")
        friction, preset = ("0.4, paper/card on wood or plastic",
                            "; walking design: fast 0.125 ms (converged), reference 0.05 ms")
    else:
        p.add_argument("--no-anchors", action="store_true", help="friction only")
        p.add_argument("--turn", choices=["left", "right", "none"], default="none",
                       help="the turn input during the closed loop (MiuraCrawler.turn)")
        friction, preset = "0.05", ""
    p.add_argument("--friction", type=nonnegative, default=None,
                   help=f"Coulomb friction of the ground, >= 0 (default {friction})")
    p.add_argument("--preset", choices=PRESETS, default=None,
                   help=f"accuracy preset (timestep){preset}")
    p.add_argument("--video", help="write an mp4 (or .gif) of the closed loop here")
    p.add_argument("--video-all", action="store_true", help="the video shows the training too")
    add_view_args(p, fps=False)
    add_json(p)


def cmd_robot(args) -> int:
    """Run the robot named by ``args.name``; print its report."""
    if args.name in ONE_ACTUATOR.values():
        run = _one_actuator
    else:
        run = _ground_robot
    return with_gl_fallback(run, args) if args.video else run(args)


def _ground_robot(args) -> int:
    """The reservoir-driven robots of Section 5.6 (Miura crawler, quadruped, manipulator)."""
    t0 = time.perf_counter()
    view = _robot_view(args)  # bad picture options fail before the long run
    if args.name == "manipulator":
        from .manipulator import run_manipulator

        return report(run_manipulator(args, view), args.json)
    common = dict(seed=args.seed, contact=not args.no_contact)
    if args.friction is not None:
        common["friction"] = args.friction
    if args.preset is not None:
        common["preset"] = args.preset
    if args.name == "crawler":
        from origami_mj.robots.miura_crawler import TURN_INPUTS, MiuraCrawler

        robot = MiuraCrawler(anchors=not args.no_anchors, **common)
        train = 100.0 if args.train_seconds is None else args.train_seconds
        seconds = 60.0 if args.seconds is None else args.seconds
        record = _record_every(args, robot)
        out, tr, cl = robot.experiment(train_seconds=train, closed_seconds=seconds,
                                       record_every=record, turn=TURN_INPUTS[args.turn])
    else:
        from origami_mj.robots.quadruped import OrigamiQuadruped

        robot = OrigamiQuadruped(gait=args.gait, design=args.design, **common)
        train = robot.train_seconds if args.train_seconds is None else args.train_seconds
        switch = args.switch_to or []
        # long enough for each part's lags to settle (and the push's third, if any)
        need = (1 + len(switch)) * (5.0 + 2.0 / robot.frequency + (2.0 if switch else 0.0)) \
            * (1.5 if args.push else 1.0)
        seconds = max(20.0, need) if args.seconds is None else args.seconds
        record = _record_every(args, robot)
        out, tr, cl = robot.experiment(train_seconds=train, closed_seconds=seconds,
                                       record_every=record, switch_to=switch or None,
                                       push=args.push)
    if args.video:
        _ground_robot_video(args, robot, tr, cl, record, view)
        out["video"] = args.video
    out["wall_seconds"] = time.perf_counter() - t0
    return report(out, args.json)


def _record_every(args, robot) -> int:
    """Physics samples per video frame (30 frames/s), or 0 without a video."""
    return max(1, int(round(1.0 / (30.0 * robot.sample_period)))) if args.video else 0


def _ground_robot_video(args, robot, tr, cl, record: int, view: dict) -> None:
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


def _robot_view(args) -> dict:
    """FrameRenderer keywords of ``robot ... --video`` (fitted, tracking camera)."""
    view = view_kwargs(args)
    if args.camera == "auto":
        view["elevation"] = -35.0 if args.name == "crawler" else -25.0
    return view


def _one_actuator(args) -> int:
    """The one-actuator multistable crawlers of Chapters 3 and 4."""
    t0 = time.perf_counter()
    kresling = args.name == "kresling-crawler"
    period = args.cycle_period if args.cycle_period is not None else (4.0 if kresling else 8.0)
    if kresling:
        from origami_mj.robots.kresling_crawler import KreslingCrawler, gait_analysis

        crawler = KreslingCrawler(cycle_period=period, preset=args.preset)
        rec = crawler.run(cycles=args.cycles)
        track = ("ring1", 0.35)
        g = gait_analysis(rec)
    else:
        from origami_mj.robots.compliant_crawler.robot import compliant_analysis, design_crawler

        design = "bidirectional" if args.design == "bidirectional" else None
        crawler = design_crawler(args.direction, cycle_period=period, design=design,
                                 preset=args.preset)
        res = crawler.run(cycles=args.cycles)
        rec = res.record
        track = (None, None)
        g = compliant_analysis(res)  # gait_analysis of the run plus the pads' own slips
    out = _one_actuator_report(args, g)
    out["wall_seconds"] = time.perf_counter() - t0
    if args.video:
        _one_actuator_video(args, crawler, rec, track)
        out["video"] = args.video
    return report(out, args.json)


def _one_actuator_report(args, g: dict) -> dict:
    switches = g["anchor_switches"]
    out = {
        "robot": args.name,
        "cycles": args.cycles,
        "displacement": g["displacement"],
        "mean_speed": g["mean_speed"],
        "gait_lengths": g["gait_lengths"],
        "snap_throughs": len(g["snap_throughs"]),
        "anchor_switches": ([{"time": s["time"], "to": s["to"]} for s in switches]
                            if args.full_events else [s["to"] for s in switches]),
        "jumps": [{"time": e["time"], "total_length": e["total_length"]}
                  for e in g["snap_throughs"]],
        "tail_backslip": g["tail_backslip"],
        "real_time_factor": g["real_time_factor"],
        "wall_seconds": None,
        "preset": args.preset,
        # slip of the anchor that should hold, around each switch of the holding anchor
        "switch_slips": [{k: s[k] for k in ("time", "from", "anchor", "slip", "net")}
                         for s in g["switch_slips"]],
        "slip_per_cycle": g["slip_per_cycle"],
    }
    if args.name == "kresling-crawler":
        out["cpu_real_time_factor"] = g["cpu_real_time_factor"]
        out["unanchored_fraction"] = g["unanchored_fraction"]
        out["cycle_problem"] = g["cycle_problem"]
    return out


def _one_actuator_video(args, crawler, rec, track) -> None:
    from origami_mj.rendering.style import crawler_twin
    from origami_mj.rendering.video import write_model_video

    m = crawler_twin(crawler)  # floor, sky and lights on a drawing twin
    dt = rec.time[1] - rec.time[0]
    stride = max(1, int(round(1.0 / (30.0 * dt))))
    write_model_video(args.video, m, rec.qpos[::stride], fps=1.0 / (stride * dt),
                      track_body=track[0], distance=track[1], azimuth=120.0, elevation=-25.0,
                      width=args.width, height=args.height)
