"""``origami-mj robot manipulator``: the reservoir-driven origami manipulator (Section 5.6).

Prints the closed loop's tip error against the target path (``tip_rms_error`` m,
``path_size`` m, ``relative_error``), ``recovered`` (the closed loop from total rest
reaches the path), ``mse`` (the readout's signals) and ``wall_seconds``; ``--video``
renders the arm with a panel of the tip's trace over the target path.
"""

from __future__ import annotations

import time

import numpy as np

from .common import nonnegative, positive

__all__ = ["TracePanel", "add_manipulator_args", "run_manipulator"]


#: the options that only apply to a switch between paths (``--switch-path``)
SWITCH_ONLY = ("cue_seconds", "after_seconds", "switch_settle")


def add_manipulator_args(pb) -> None:
    """The manipulator's own options on its ``robot manipulator`` parser."""
    pb.add_argument("--trajectory", choices=["circle", "figure8"], default="circle",
                    help="the tip's path")
    pb.add_argument("--size", type=positive, default=None,
                    help="the path's diameter (circle) or width (figure8), m "
                         "(default 4 mm / 5 mm)")
    pb.add_argument("--rest-seconds", type=positive, default=180.0,
                    help="seconds of the closed loop from total rest (the "
                         "recovery check; the circle recovers in 20-30 s, docs/lab-log.md)")
    pb.add_argument("--switch-path", choices=["circle", "figure8"], default=None,
                    help="after --seconds on --trajectory, the input switches "
                         "the loop to this path: a context input u selects the readout "
                         "(one per path), no teacher signal after the switch")
    pb.add_argument("--cue-seconds", type=nonnegative, default=None,
                    help="with --switch-path: the input is instead a cue of this "
                         "many seconds of the new path's teacher signals (0: the context "
                         "input alone)")
    pb.add_argument("--after-seconds", type=positive, default=None,
                    help="with --switch-path: seconds of closed loop after the switch "
                         "(default: --seconds)")
    pb.add_argument("--switch-settle", type=nonnegative, default=None,
                    help="with --switch-path: seconds after the switch before the new "
                         "path's error is measured (default 10; the figure-eight needs "
                         "~60 s without a cue, docs/lab-log.md)")
    pb.add_argument("--signal-noise", type=nonnegative, default=None,
                    help="noise in the physics during teacher forcing (RMS, "
                         "units of the group signals; default per path: circle 0, "
                         "figure8 0.003, which makes it recover from rest)")
    pb.add_argument("--grouping", default="left-center-right",
                    help="feedback groups (OrigamiManipulator GROUPINGS)")
    pb.set_defaults(check=check_manipulator_args)


def check_manipulator_args(args) -> None:
    """Refuse the switch's options without ``--switch-path`` (they would be ignored)."""
    if args.switch_path is None:
        for name in SWITCH_ONLY:
            if getattr(args, name) is not None:
                flag = "--" + name.replace("_", "-")
                raise ValueError(f"{flag}={getattr(args, name)!r} is invalid without "
                                 "--switch-path: it applies to a switch between paths")


class TracePanel:
    """A panel (callable t -> (h, w, 3) uint8) of the tip's trace up to t over the
    target path, in the path's plane (mm)."""

    def __init__(self, robot, run, width: int, height: int):
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure

        d = robot.teacher
        plane = d["plane"][:2]
        self.t = np.asarray(run.time)
        self.q = (run.extra["tip"] - d["center"]) @ plane.T * 1e3
        tt = self.t[0] + np.linspace(0, 1.0 / robot.frequency, 200)
        ref = (robot.target_path(tt) - d["center"]) @ plane.T * 1e3
        fig = Figure(figsize=(width / 100, height / 100), dpi=100)
        self.canvas = FigureCanvasAgg(fig)
        ax = fig.add_subplot(111)
        ax.plot(ref[:, 0], ref[:, 1], "--", color="0.4", lw=1.2, label="target")
        (self.line,) = ax.plot([], [], color="#d62728", lw=1.2, label="tip")
        lim = 0.75 * d["size"] * 1e3
        ax.set_xlim(-lim, lim)
        ax.set_ylim(-lim, lim)
        ax.set_aspect("equal")
        ax.set_xlabel("e1 (mm)")
        ax.set_ylabel("e2 (mm)")
        ax.legend(loc="upper right", fontsize=7)
        fig.tight_layout()
        self.width, self.height = int(width), int(height)

    def __call__(self, t: float) -> np.ndarray:
        k = int(np.searchsorted(self.t, t, side="right"))
        lo = max(0, k - int(round(2.0 / max(self.t[1] - self.t[0], 1e-9))))
        self.line.set_data(self.q[lo:k, 0], self.q[lo:k, 1])
        self.canvas.draw()
        img = np.asarray(self.canvas.buffer_rgba())[..., :3]
        return img.copy()


def run_manipulator(args, view: dict) -> dict:
    """Run the experiment of ``args`` (and its video); the report dict."""
    from origami_mj.robots.manipulator.robot import OrigamiManipulator

    t0 = time.perf_counter()
    robot = OrigamiManipulator(grouping=args.grouping, seed=args.seed)
    train = 100.0 if args.train_seconds is None else args.train_seconds
    seconds = 30.0 if args.seconds is None else args.seconds
    record = max(1, int(round(1.0 / (30.0 * robot.sample_period)))) if args.video else 0
    if args.switch_path is not None:
        if args.signal_noise is not None:
            raise ValueError(f"--signal-noise={args.signal_noise!r} is for one path: the "
                             "switch trains each path with its default (SIGNAL_NOISE)")
        rep, cl = robot.switch_experiment(args.trajectory, args.switch_path,
                                          train_seconds=train, part_seconds=seconds,
                                          cue_seconds=args.cue_seconds or 0.0, record_every=record,
                                          after_seconds=args.after_seconds,
                                          switch_settle_seconds=args.switch_settle)
        if args.video:
            robot.teacher = cl.extra["designs"][args.trajectory]
            _video(args, robot, cl, record, view)
            rep["video"] = args.video
        rep["wall_seconds"] = time.perf_counter() - t0
        return rep
    rep, tr, cl, rc = robot.experiment(args.trajectory, size=args.size, train_seconds=train,
                                       closed_seconds=seconds, record_every=record,
                                       rest_seconds=args.rest_seconds,
                                       signal_noise=args.signal_noise)
    out = {k: rep[k] for k in ("robot", "trajectory", "tip_rms_error", "path_size",
                               "relative_error", "recovered", "rest_relative_error", "mse")}
    out.update({k: v for k, v in rep.items() if k not in out and k != "windows"})
    if args.video:
        _video(args, robot, cl, record, view)
        out["video"] = args.video
    out["wall_seconds"] = time.perf_counter() - t0
    return out


def _video(args, robot, cl, record: int, view: dict) -> None:
    """The arm beside the tip's trace over ``robot.teacher``'s path."""
    from origami_mj.rendering.overlay import Overlay
    from origami_mj.rendering.video import write_video

    panel = TracePanel(robot, cl, max(1, args.width // 2), args.height)
    if view.get("style") is not None:
        # the arm hangs from its clamp with nothing under it: a floor would read as ground
        view = {**view, "style": view["style"].replace(floor=False)}
    write_video(args.video, robot.built, cl.qpos, fps=1.0 / (record * robot.sample_period),
                width=args.width, height=args.height,
                overlay=Overlay(times=cl.qpos_time, panel=panel), **view)
