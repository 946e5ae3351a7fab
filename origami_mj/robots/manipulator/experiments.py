"""The manipulator's experiments: the 5.3.2 protocol on one path, and the switch between
two paths by an input (:class:`ManipulatorExperiments`, a mixin of
:class:`~origami_mj.robots.manipulator.robot.OrigamiManipulator`), with the per-path training
noise they default to. Units: SI (m, s, rad).
"""

from __future__ import annotations

import math
import time
from dataclasses import replace

import numpy as np

from origami_mj.reservoir.readout import mse
from origami_mj.validation import check_positive, check_real

from origami_mj.robots.reservoir_robot import RobotRun

__all__ = ["SIGNAL_NOISE", "TRAIN_NOISE", "ManipulatorExperiments"]

TRAIN_NOISE = {"circle": 5e-3, "figure8": 1e-4}
"""The training states' white noise (rad) per path: the lever of the closed loop's
accuracy against its robustness (docs/lab-log.md; C.2's own is 1e-3)."""
SIGNAL_NOISE = {"circle": 0.0, "figure8": 0.003}
"""Noise in the physics during teacher forcing per path (RMS, units of the group signals
z, low-passed at 0.5 s: :meth:`ReservoirRobot.train`'s ``signal_noise``). The figure-eight
needs it: without it the closed loop's f and 2f motions are two loosely coupled
oscillators, and from rest they never lock into the figure-eight (docs/lab-log.md)."""


class ManipulatorExperiments:
    """:meth:`experiment` and :meth:`switch_experiment` of :class:`OrigamiManipulator`
    (they use its design, training, closed loop and :meth:`path_error`)."""

    def experiment(self, trajectory: str = "circle", size: float | None = None,
                   train_seconds: float = 100.0, washout: float = 15.0,
                   closed_seconds: float = 60.0, noise: float | None = None, ridge: float = 0.0,
                   from_rest: bool = True, window_seconds: float = 60.0,
                   record_every: int = 0, tolerance: float = 0.05,
                   rest_seconds: float | None = None,
                   signal_noise: float | None = None,
                   signal_noise_seconds: float = 0.5) -> tuple:
        """Design, teacher forcing, closed loop, and a closed loop from total rest.

        Returns (report, training run, closed-loop run, closed loop from rest or None).
        Report (SI): ``tip_rms_error`` (m, phase-aligned, the closed loop after training),
        ``path_size`` (m), ``relative_error``; ``recovered``: the closed loop started from
        total rest (the undeformed strip at rest, the readout's output as its only input)
        reaches ``relative_error`` <= ``tolerance`` over its last ``min(10 s, half)``;
        ``rest_relative_error`` that value, ``recovery_seconds`` (s, the start of the
        first 10 s window from which all are within ``tolerance``); ``windows``: relative error per
        ``window_seconds`` of the closed loop; ``mse`` (the readout's outputs against
        the teacher signals continued in time, closed loop) and ``train_mse``;
        ``design_relative_error`` (teacher forcing's own residual); ``wall_seconds``.
        ``noise``: the training states' white noise, rad (None: :data:`TRAIN_NOISE`);
        ``signal_noise``: the teacher signals' noise in the physics (None:
        :data:`SIGNAL_NOISE`), low-passed with time constant ``signal_noise_seconds`` s.
        """
        self._check_trajectory(trajectory)
        for name, v in (("train_seconds", train_seconds), ("closed_seconds", closed_seconds)):
            check_positive(name, v, unit="s")
        period = 1.0 / self.frequency
        if closed_seconds < 2 * period:
            raise ValueError(f"closed_seconds={closed_seconds!r} is invalid: must be >= "
                             f"{2 * period:g} s (two periods)")
        if from_rest and rest_seconds is not None and not (
                isinstance(rest_seconds, (int, float)) and math.isfinite(rest_seconds)
                and rest_seconds >= 2 * period):
            raise ValueError(f"rest_seconds={rest_seconds!r} is invalid: must be >= "
                             f"{2 * period:g} s (two periods)")
        noise = TRAIN_NOISE[trajectory] if noise is None else noise
        signal_noise = SIGNAL_NOISE[trajectory] if signal_noise is None else signal_noise
        t0 = time.perf_counter()
        d = self.design(trajectory, size)
        tr = self.train(self.teacher_signals, seconds=train_seconds, washout=washout,
                        noise=noise, ridge=ridge, record_every=record_every,
                        signal_noise=signal_noise, signal_noise_seconds=signal_noise_seconds)
        cl = self.closed_loop(closed_seconds, record_every=record_every)
        nw = tr.extra["washout_samples"]
        err = self.path_error(cl)
        windows = self._error_windows(cl, closed_seconds, window_seconds)
        report = {
            "robot": "manipulator",
            "trajectory": trajectory,
            "grouping": self.grouping,
            "feedback_creases": [len(ch.hinges) for ch in self.channels],
            "frequency": self.frequency,
            "path_size": d["size"],
            "tip_rms_error": err["tip_rms_error"],
            "relative_error": err["relative_error"],
            "out_of_plane_rms": err["out_of_plane_rms"],
            "design_relative_error": d["design_relative_error"],
            "train_relative_error": self.path_error(slice_run(tr, nw, len(tr.time)))[
                "relative_error"],
            "mse": float(np.mean(mse(self.teacher_signals(cl.time), cl.outputs))),
            "train_mse": float(np.mean(mse(tr.extra["clean_targets"][nw:], tr.readout[nw:]))),
            "windows": windows,
            "train_seconds": train_seconds,
            "closed_seconds": closed_seconds,
            "train_noise": noise,
            "signal_noise": signal_noise,
            "signal_noise_seconds": signal_noise_seconds,
            "recovered": None,
            "rest_relative_error": None,
            "recovery_seconds": None,
        }
        rc = None
        if from_rest:
            rest_seconds = closed_seconds if rest_seconds is None else float(rest_seconds)
            rc = self._recovery(report, rest_seconds, tolerance, record_every)
        report["wall_seconds"] = time.perf_counter() - t0
        sim_s = train_seconds + closed_seconds + (len(rc.time) * self.sample_period
                                                  if from_rest else 0.0)
        report["real_time_factor"] = sim_s / report["wall_seconds"]
        return report, tr, cl, rc

    def _error_windows(self, cl, closed_seconds: float, window_seconds: float) -> list:
        """The closed loop's path error per ``window_seconds`` (whole windows)."""
        windows = []
        nwin = max(1, int(closed_seconds // window_seconds))
        span = closed_seconds / nwin
        for w in range(nwin):
            sub = slice_run(cl, int(round(w * span / self.sample_period)),
                            int(round((w + 1) * span / self.sample_period)))
            windows.append({"start": w * span, "stop": (w + 1) * span,
                            **self.path_error(sub)})
        return windows

    def _recovery(self, report: dict, rest_seconds: float, tolerance: float,
                  record_every: int):
        """The closed loop from total rest for ``rest_seconds``: whether (and when) it
        reaches the path within ``tolerance``, into ``report``; returns its run."""
        period = 1.0 / self.frequency
        self.reset()
        rc = self.closed_loop(rest_seconds, record_every=record_every)
        last = max(period, min(10.0, rest_seconds / 2))
        rest = self.path_error(rc, skip=rest_seconds - last)
        report["rest_relative_error"] = rest["relative_error"]
        report["recovered"] = bool(rest["relative_error"] <= tolerance)
        # when it got there: the start of the first 10 s window from which every
        # window is within the tolerance
        nw10 = int(round(10.0 / self.sample_period))
        errs = [self.path_error(slice_run(rc, a, a + nw10), window=None)["relative_error"]
                for a in range(0, len(rc.time) - nw10 + 1, nw10)]
        good = [all(e <= tolerance for e in errs[i:]) for i in range(len(errs))]
        report["recovery_seconds"] = (10.0 * good.index(True)
                                      if report["recovered"] and True in good else None)
        return rc

    def switch_experiment(self, first: str = "circle", second: str = "figure8",
                          train_seconds: float = 100.0, washout: float = 15.0,
                          part_seconds: float = 40.0, settle_seconds: float = 10.0,
                          blend_seconds: float = 2.0, cue_seconds: float = 0.0,
                          record_every: int = 0, after_seconds: float | None = None,
                          switch_settle_seconds: float | None = None) -> tuple:
        """A closed loop that switches from ``first`` to ``second`` by an input.

        A readout is trained for each path (its own design and teacher forcing, the
        noises of :data:`TRAIN_NOISE` and :data:`SIGNAL_NOISE`); the input u (0: first,
        1: second) selects the readout that closes the loop, z = W(u)^T [1 phi] with
        W(u) = (1 - u) W_first + u W_second, u ramped over ``blend_seconds`` (as the
        quadruped's gait switch): one readout with the context u among its inputs,
        [1, phi, u, u phi], trained on both paths is the same map. No teacher signal
        after the switch: the second cycle's basin reaches the first's states once the
        figure-eight's readout was trained with noise in the physics (docs/lab-log.md). The
        loop starts on ``first``'s cycle (``settle_seconds`` of its teacher forcing), runs
        ``part_seconds`` on it, then the input switches. Report:
        ``first_relative_error`` (the first part against its path) and
        ``second_relative_error`` (the second part, ``after_seconds`` long (None:
        ``part_seconds``), after ``switch_settle_seconds`` (None: ``settle_seconds``),
        against the second path), ``second_windows`` (its relative error per 10 s from
        the switch), with the paths' sizes; returns (report, closed-loop run).
        ``cue_seconds`` > 0: the input is instead a cue, the second path's teacher
        signals fed to the groups for that long (open loop) before the loop closes on
        the second readout (faster: the figure-eight takes ~50-100 s to settle without
        it, a 10 s cue puts it there at once, docs/lab-log.md).
        """
        self._check_trajectory(first)
        self._check_trajectory(second)
        if not (math.isfinite(part_seconds) and part_seconds >= settle_seconds
                + 2.0 / self.frequency):
            raise ValueError(f"part_seconds={part_seconds!r} is invalid: must be >= "
                             f"settle_seconds + two periods")
        after_seconds = part_seconds if after_seconds is None else after_seconds
        skip = settle_seconds if switch_settle_seconds is None else switch_settle_seconds
        check_real("cue_seconds", cue_seconds, 0.0, unit="s (0: no cue)")
        # the settle time's own range first: a bad one is its fault, not after_seconds'
        check_real("settle_seconds" if switch_settle_seconds is None
                   else "switch_settle_seconds", skip, 0.0, unit="s")
        if not (math.isfinite(after_seconds) and after_seconds >= skip + 2.0 / self.frequency):
            raise ValueError(f"after_seconds={after_seconds!r} is invalid: must be >= "
                             f"switch_settle_seconds={skip!r} + two periods")
        t0 = time.perf_counter()
        designs, readouts = {}, {}
        for traj in (first, second):
            designs[traj] = self.design(traj)
            self.train(self.teacher_signals, seconds=train_seconds, washout=washout,
                       noise=TRAIN_NOISE[traj], signal_noise=SIGNAL_NOISE[traj])
            readouts[traj] = self.readout
        self.teacher, self.readout = designs[first], readouts[first]
        ns = int(round(settle_seconds / self.sample_period))
        t = float(self.data.time) + np.arange(ns) * self.sample_period
        self.run(ns, targets=self.teacher_signals(t))
        n1 = int(round(part_seconds / self.sample_period))
        n2 = int(round(after_seconds / self.sample_period))
        nk = int(round(skip / self.sample_period))
        nb = max(1, int(round(blend_seconds / self.sample_period)))
        Wa, Wb = readouts[first].weights, readouts[second].weights
        if cue_seconds > 0:
            c1 = self.run(n1, closed_loop=True, record_every=record_every)
            self.teacher = designs[second]
            nc = int(round(cue_seconds / self.sample_period))
            t = float(self.data.time) + np.arange(nc) * self.sample_period
            self.run(nc, targets=self.teacher_signals(t))
            self.readout = readouts[second]
            c2 = self.run(n2, closed_loop=True, record_every=record_every)
            cl = _concat_runs(c1, c2)
        else:
            switch = {n1 + j: Wa + (Wb - Wa) * (j + 1) / nb for j in range(nb)}
            cl = self.run(n1 + n2, closed_loop=True, switch=switch, record_every=record_every)
        self.teacher = designs[first]
        e1 = self.path_error(slice_run(cl, 0, n1))
        self.teacher = designs[second]
        e2 = self.path_error(slice_run(cl, n1 + nk, n1 + n2))
        n10 = int(round(10.0 / self.sample_period))
        windows = [self.path_error(slice_run(cl, a, a + n10), window=None)["relative_error"]
                   for a in range(n1, n1 + n2 - n10 + 1, n10)]
        self.readout = readouts[second]
        report = {"robot": "manipulator", "first": first, "second": second,
                  "first_relative_error": e1["relative_error"],
                  "second_relative_error": e2["relative_error"],
                  "second_windows": windows,
                  "switch_input": "cue" if cue_seconds > 0 else "readout",
                  "first_path_size": designs[first]["size"],
                  "second_path_size": designs[second]["size"],
                  "part_seconds": part_seconds, "settle_seconds": settle_seconds,
                  "after_seconds": after_seconds, "switch_settle_seconds": skip,
                  "cue_seconds": cue_seconds,
                  "wall_seconds": time.perf_counter() - t0}
        cl.extra["designs"] = designs
        return report, cl


def slice_run(run: RobotRun, a: int, b: int) -> RobotRun:
    """The samples [a, b) of ``run`` (time and the tip; enough for :meth:`path_error`)."""
    sub = replace(run, time=run.time[a:b], outputs=run.outputs[a:b])
    sub.extra = {"tip": run.extra["tip"][a:b]}
    return sub


def _concat_runs(a: RobotRun, b: RobotRun) -> RobotRun:
    """Two consecutive closed-loop runs as one (time, outputs, tip, qpos)."""
    run = replace(a, time=np.r_[a.time, b.time], outputs=np.r_[a.outputs, b.outputs],
                  qpos=np.r_[a.qpos, b.qpos], qpos_time=np.r_[a.qpos_time, b.qpos_time])
    run.extra = {"tip": np.r_[a.extra["tip"], b.extra["tip"]]}
    return run
