"""The origami manipulator of Section 5.6: the reservoir moves an end-effector on a path.

The text applies physical reservoir computing "to design origami based manipulator to
generate desired end-effector trajectory" (Section 5.6's opening; Chapter 6.2) without a
design. This one is built from the text's own structures: the 5.3.2 pattern-generation
reservoir (a Miura-ori sheet, 30 % of its creases feedback creases in groups, the rest
sensors, no input creases) cut to the Miura strip of the crawler (Section 5.6.1: 3 x 9
vertices, a = 1.1 b as in the appendix), with the appendix material (C.1/C.2 in SI,
:mod:`origami_mj.units`) whose slow folding closes the loop, its vertices 1 g instead of
10 g (see :class:`OrigamiManipulator`'s ``node_mass``).

Structure: the strip hangs under gravity from its clamped top edge (every vertex of that
row fixed in x, y and z); the free bottom corner carries the MuJoCo site ``tip``, the
end-effector. Hanging keeps gravity a tension along the strip (as a cantilever the
appendix strip sags by a third of its length). The fold creases across the width (left,
center, right) are the three feedback groups (:data:`GROUPINGS` lists the alternatives
the benchmark compares): the tip moves in three dimensions, and three signals are what
it takes to keep it in the path's plane (two groups leave ~4 % out-of-plane error).

Teacher signals. A circle (or figure-eight) at the tip is not a set of sinusoids on the
groups: the tip's response is coupled, lagging and nonlinear. :meth:`OrigamiManipulator.
design` identifies the tip's complex response to each group at each harmonic of the path
frequency f (f, 2f, 3f), puts the path's plane where the tip moves most easily, and
iterates the harmonic coefficients of the group signals (a harmonic form of iterative
learning control, damped least squares) until the teacher-forced tip traces the target
path; the path is centred on the forced tip's mean. Those signals are the teacher
signals of Section 5.3.2's protocol: teacher forcing (100 s, the first 15 s washout), the
readout fitted by pseudo-inverse on the noisy crease angles (Eq. 5.15), then the closed
loop (Eq. 5.16): the readout of the strip's own crease angles generates the group
signals, and the tip follows the path.

The figure-eight's f and 2f motions are, in closed loop, two loosely coupled
oscillators: from total rest they ran at their own frequencies and never locked
(31 % off the path after 180 s). Teacher forcing with noise in the physics (the group
signals plus low-passed noise, :data:`SIGNAL_NOISE`; the readout fitted to the clean
signals) shows the readout states off the cycle and what brings them back: the loop
then recovers from rest (docs/lab-log.md). The switch between paths by an input: see
:meth:`OrigamiManipulator.switch_experiment`.

Units: SI (m, s, rad). Errors: the tip's RMS distance to the target path at the best
time shift within one period (phase-aligned; a constant phase is not an error), per
10 s window (:meth:`OrigamiManipulator.path_error`).
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from origami_mj.patterns.miura import miura_node_order, miura_ori
from origami_mj.patterns.pattern import CreasePattern
from origami_mj.validation import check_count, check_positive

# the training noise per path and slice_run (benchmarks/manipulator.py) live with the
# experiments; re-exported here, where users import the manipulator from
from origami_mj.robots.manipulator.experiments import (SIGNAL_NOISE, TRAIN_NOISE, ManipulatorExperiments,  # noqa: F401
                                      slice_run)
from origami_mj.robots.manipulator.harmonics import coefficient, detrend, path_plane, synthesise
from origami_mj.robots.reservoir_robot import FeedbackChannel, ReservoirRobot, RobotRun

__all__ = ["GROUPINGS", "SIGNAL_NOISE", "TRAIN_NOISE", "TRAJECTORIES", "OrigamiManipulator",
           "manipulator_pattern", "phase_aligned_path_error"]

TRAJECTORIES = ("circle", "figure8")
GROUPINGS = ("left-center-right", "left-right-tip", "thirds", "left-right", "base-tip")
"""How the fold creases split into the feedback groups (one readout output each):
'left-center-right' (default: across the width), 'left-right-tip' (the upper half's
left and right creases and the lower half), 'thirds' (along the length), and the
two-group 'left-right' / 'base-tip' (two groups cannot cancel the tip's motion out of
the path's plane: docs/lab-log.md compares them). ``feedback_fraction`` of each group's
creases are fed back, the rest are passive sensors."""


def manipulator_pattern(columns: int = 3, rows: int = 9, a: float = 0.011, b: float = 0.010,
                        sector_angle: float = math.radians(50.0),
                        fold_angle: float = math.radians(60.0)) -> CreasePattern:
    """A Miura strip of ``columns`` x ``rows`` vertices hanging along -z (m, rad).

    The sheet of :func:`~origami_mj.patterns.miura.miura_ori` rotated by +90 deg about x
    (its y axis, the strip's length, points down): ``bottom_edge`` (row 0) is the top,
    clamped edge, ``top_edge`` the free lower edge.
    """
    p = miura_ori(columns, rows, a=a, b=b, sector_angle=sector_angle, fold_angle=fold_angle)
    x = p.nodes
    # a proper rotation (det +1): the dihedral angles and their signs are unchanged
    hung = np.column_stack([x[:, 0], x[:, 2], -x[:, 1]])
    return replace(p, nodes=hung, name=f"manipulator_{columns}x{rows}")


def phase_aligned_path_error(tip, target, period_samples: int) -> tuple[float, int]:
    """RMS distance (m) of ``tip`` (T, 3) to ``target`` (T + period, 3) at the best shift.

    ``target`` continues the path one period beyond the run; the shift s in
    [0, period_samples) minimising the mean squared distance |tip_j - target_{j+s}|^2
    is returned with the RMS distance at it.
    """
    tip = np.asarray(tip, dtype=float)
    target = np.asarray(target, dtype=float)
    n = len(tip)
    if target.shape[0] < n + period_samples - 1:
        raise ValueError(f"target has {target.shape[0]} rows: needs >= {n + period_samples - 1}")
    errs = [np.mean(np.sum((tip - target[s:s + n]) ** 2, axis=1)) for s in range(period_samples)]
    s = int(np.argmin(errs))
    return float(math.sqrt(errs[s])), s


class OrigamiManipulator(ManipulatorExperiments, ReservoirRobot):
    """The hanging Miura-strip manipulator (see the module docstring).

    Args:
        columns, rows: vertices across and along the strip (3 x 9: the crawler's strip).
        grouping: one of :data:`GROUPINGS`.
        feedback_fraction: the share of each group's creases that are feedback creases
            (1.0 = every crease of the group); the others are passive sensor creases.
        feedback_selection: how that share is picked: 'spread' (evenly along the strip,
            the default) or 'random' (a seeded random subset, as 5.3.2's 30 %).
        frequency: the path's frequency, Hz (0.5-1 Hz is the useful range; 0.5 default).
        node_mass: kg per vertex (1 g; the appendix's 10 g makes the strip's folding so
            slow that its tip barely follows a 0.5 Hz gait; docs/lab-log.md). Mass sets only the time scale of this model (its damping
            2 zeta sqrt(EA m / l) scales with sqrt(m)): 1 g at 0.5 Hz is the appendix
            strip at 0.16 Hz. Stiffer hinges instead (``stiffness_scale``) overpower the
            appendix's soft bars (at 10x they overstretch; docs/lab-log.md).
        **robot_kwargs: see :class:`ReservoirRobot` (seed, timestep, sample_period, ...);
            ``contact`` is off (nothing to touch) and the top row is clamped.
    """

    def __init__(self, columns: int = 3, rows: int = 9, grouping: str = "left-center-right",
                 feedback_fraction: float = 0.3, feedback_selection: str = "spread",
                 frequency: float = 0.5,
                 node_mass: float = 1e-3, **robot_kwargs):
        columns = check_count("columns", columns, minimum=3)
        rows = check_count("rows", rows, minimum=3)
        if grouping not in GROUPINGS:
            raise ValueError(f"grouping={grouping!r} is invalid: must be one of {GROUPINGS}")
        if not (np.isfinite(feedback_fraction) and 0 < feedback_fraction <= 1):
            raise ValueError(f"feedback_fraction={feedback_fraction!r} is invalid: must be "
                             "in (0, 1]")
        if not (np.isfinite(frequency) and 0 < frequency <= 5):
            raise ValueError(f"frequency={frequency!r} is invalid: must be in (0, 5] Hz")
        for key in ("contact", "fixed_axes", "sites"):
            if key in robot_kwargs:
                raise ValueError(f"{key} is set by the manipulator (clamped top row, no "
                                 "ground, a tip site): leave it out")
        self.frequency = float(frequency)
        self.grouping = grouping
        self.feedback_fraction = float(feedback_fraction)
        p = manipulator_pattern(columns, rows)
        cr = np.array(miura_node_order(columns, rows))
        folds = p.groups["fold"]
        ends = cr[p.bars[p.hinge_bar[folds]]]  # (fold, 2 ends, column/row)
        mid = ends.mean(axis=1)
        col, row = mid[:, 0], mid[:, 1]
        c, r = (columns - 1) / 2, (rows - 1) / 2
        masks = {
            "left-right": (col < c, col > c),
            "base-tip": (row < r, row > r),
            "left-center-right": (col < c, col == c, col > c),
            "left-right-tip": ((col < c) & (row < r), (col > c) & (row < r), row >= r),
            "thirds": (row < rows / 3 - 0.5, (row >= rows / 3 - 0.5) & (row < 2 * rows / 3 - 0.5),
                       row >= 2 * rows / 3 - 0.5),
        }[grouping]
        groups = tuple(folds[mk] for mk in masks)
        if feedback_selection not in ("spread", "random"):
            raise ValueError(f"feedback_selection={feedback_selection!r} is invalid: must "
                             "be 'spread' or 'random'")
        if feedback_fraction < 1:
            rng = np.random.default_rng(robot_kwargs.get("seed", 0) + 7919)
            picked = []
            for g in groups:
                k = max(1, int(round(feedback_fraction * len(g))))
                if feedback_selection == "random":
                    picked.append(np.sort(rng.choice(g, k, replace=False)))
                else:  # evenly along the strip: sorted by row, then column
                    o = g[np.lexsort((mid[np.searchsorted(folds, g), 0],
                                      mid[np.searchsorted(folds, g), 1]))]
                    picked.append(np.sort(o[np.round(np.linspace(0, len(o) - 1, k)).astype(int)]))
            groups = tuple(picked)
        self.base_nodes = np.asarray(p.node_sets["bottom_edge"], dtype=int)
        self.tip_node = int(p.node_sets["top_edge"][-1])
        fixed = {ax: self.base_nodes for ax in ("x", "y", "z")}
        if min(len(g) for g in groups) == 0:
            raise ValueError(f"grouping={grouping!r} leaves a feedback group empty on a "
                             f"{columns} x {rows} strip: use more columns or rows")
        channels = [FeedbackChannel(f"group{i}", g) for i, g in enumerate(groups)]
        self._tip_log: list | None = None
        super().__init__(p, channels, contact=False, fixed_axes=fixed,
                         sites={"tip": self.tip_node},
                         node_mass=node_mass, **robot_kwargs)
        self._tip_site = self.model.site("tip").id
        self.teacher: dict | None = None
        self.context = np.zeros(self.n_channels)
        """A constant input added to the groups' signals, units of z (zero by default):
        the controls are z + context. A context input in the physics (measured as a
        switch input in ``benchmarks/manipulator.py``'s ``shared_readout``)."""

    def actuator_controls(self, z) -> np.ndarray:
        """The groups' controls: the signals ``z`` plus the constant :attr:`context`."""
        return np.asarray(z, dtype=float) + self.context

    @classmethod
    def actuator_controls_batch(cls, robots, z: np.ndarray) -> np.ndarray:
        if cls.actuator_controls is not OrigamiManipulator.actuator_controls:
            return super().actuator_controls_batch(robots, z)
        ctx = [np.asarray(r.context, dtype=float) for r in robots]
        # one concatenation (np.array of n small arrays checks each one: 3x the cost)
        ctx = (np.array(ctx) if ctx[0].ndim == 0 else
               np.concatenate(ctx).reshape(len(ctx), *ctx[0].shape))
        # a scalar context (one per robot) adds to every channel, as it does per robot
        return np.asarray(z, dtype=float) + (ctx[:, None] if ctx.ndim == 1 else ctx)

    # -- the tip -------------------------------------------------------------------------
    def tip_position(self) -> np.ndarray:
        """The ``tip`` site's position, m (from the current qpos)."""
        return self.sim.node_positions()[self.tip_node]

    def _set_sample_controls(self, z, phi, x=None) -> None:
        if self._tip_log is not None:  # the tip at the sample's start
            xt = self.sim.node_positions()[self.tip_node] if x is None else x[self.tip_node]
            self._tip_log.append(xt.copy())
        super()._set_sample_controls(z, phi, x)

    def run(self, n, *args, **kwargs) -> RobotRun:
        """:meth:`ReservoirRobot.run`, with the tip's positions (T, 3), m, at each sample's
        start in ``extra['tip']``."""
        self._tip_log = []
        try:
            rec = super().run(n, *args, **kwargs)
        finally:
            log, self._tip_log = self._tip_log, None
        rec.extra["tip"] = np.array(log).reshape(-1, 3)
        return rec

    def hold(self, z, seconds: float) -> np.ndarray:
        """Hold the group signals ``z`` for ``seconds``; the tip's final position, m."""
        n = max(1, int(round(seconds / self.sample_period)))
        self.run(n, targets=np.tile(np.asarray(z, dtype=float), (n, 1)))
        return self.tip_position().copy()

    # -- the target path and the teacher signals ------------------------------------------
    def _check_trajectory(self, trajectory: str) -> str:
        if trajectory not in TRAJECTORIES:
            raise ValueError(f"trajectory={trajectory!r} is invalid: must be one of "
                             f"{TRAJECTORIES}")
        return trajectory

    @staticmethod
    def _path_coefficients(trajectory: str, size: float) -> dict:
        """In-plane complex coefficients {harmonic: (2,)} of the unit-centred path of
        ``size`` (m): x_h(t) = Re(c_h e^{i h w t}); circle of diameter ``size``,
        figure-eight (1:2 Lissajous) of width ``size`` and height ``size / 2``."""
        r = size / 2.0
        if trajectory == "circle":  # (cos wt, sin wt)
            return {0: np.zeros(2, complex), 1: r * np.array([1.0, -1j]),
                    2: np.zeros(2, complex), 3: np.zeros(2, complex)}
        # (sin wt, sin 2wt / 2)
        return {0: np.zeros(2, complex), 1: r * np.array([-1j, 0.0]),
                2: (r / 2) * np.array([0.0, -1j]), 3: np.zeros(2, complex)}

    def target_path(self, t) -> np.ndarray:
        """(T, 3) target tip positions at times ``t`` (s) of the designed path, m."""
        d = self._need_design()
        w = 2.0 * math.pi * self.frequency
        t = np.asarray(t, dtype=float)
        q = np.zeros((len(t), 2))
        for h, c in d["path"].items():
            q += np.real(np.outer(np.exp(1j * h * w * t), c))
        return d["center"] + q @ d["plane"][:2]

    def teacher_signals(self, t) -> np.ndarray:
        """(T, 2) the designed group signals z (teacher signals) at times ``t`` (s)."""
        d = self._need_design()
        return synthesise(d["signals"], self.frequency, t)

    def _need_design(self) -> dict:
        if self.teacher is None:
            raise RuntimeError("no path designed: call design() first")
        return self.teacher

    def identify(self, amplitude: float = 0.3, settle: float = 20.0,
                 harmonics=(1, 2, 3)) -> dict:
        """The tip's linear response (m per unit of z) to each group, from rest.

        Returns {'center': tip at rest with z = 0 (m), 0: static (3, 2) response,
        h: (3, 2) complex response at h times the path frequency}. Each column is one
        group driven alone: held at +-``amplitude`` (static) or as ``amplitude``
        cos(h w t) for three periods after two of transient (detrended: the strip still
        creeps under gravity).
        """
        self.reset()
        zero = np.zeros(self.n_channels)
        center = self.hold(zero, settle)
        out = {"center": center}
        H0 = np.zeros((3, self.n_channels))
        for c in range(self.n_channels):
            e = np.eye(self.n_channels)[c] * amplitude
            H0[:, c] = (self.hold(e, 8.0) - self.hold(-e, 8.0)) / (2 * amplitude)
        out[0] = H0
        self.hold(zero, 8.0)
        period = 1.0 / self.frequency
        n_per = int(round(period / self.sample_period))
        w = 2.0 * math.pi * self.frequency
        for h in harmonics:
            Hh = np.zeros((3, self.n_channels), complex)
            for c in range(self.n_channels):
                t0 = float(self.data.time)
                n = 5 * n_per
                t = t0 + np.arange(n) * self.sample_period
                z = np.zeros((n, self.n_channels))
                z[:, c] = amplitude * np.cos(h * w * t)
                rec = self.run(n, targets=z)
                x = detrend(rec.extra["tip"][2 * n_per:])
                Hh[:, c] = coefficient(x, t[2 * n_per:], h * w) / amplitude
            out[h] = Hh
        return out

    def design(self, trajectory: str = "circle", size: float | None = None,
               iterations: int = 8, periods: int = 3, gain: float = 0.8,
               max_signal: float = 2.5, damping: float = 0.1) -> dict:
        """Find the teacher signals whose teacher-forced tip traces ``trajectory``.

        Args:
            trajectory: 'circle' or 'figure8'.
            size: the path's diameter (circle) or width (figure-eight), m; None: the
                default of :meth:`default_size`.
            iterations: harmonic learning-control updates, each after ``periods``
                periods of teacher forcing with the current signals.
            gain: the update's step (1 = the full linear correction).
            damping: the updates' Tikhonov damping, a fraction of the largest singular
                value of the response at f.
            max_signal: the largest |z| the signals may need (tanh(2.5) = 0.987 of the
                feedback weight): a larger path is outside the workspace.

        Returns the design (also kept as :attr:`teacher`): plane ((3, 3) rows e1, e2,
        normal), center (m), signals ({harmonic: (2,) complex}), the residual
        ``design_relative_error`` of the last iteration, and its history.
        """
        self._check_trajectory(trajectory)
        # checked before the identification's simulated minute, not after it
        size = check_positive("size", self.default_size(trajectory) if size is None else size,
                              unit="m")
        ident = self.identify()
        basis = path_plane(trajectory, ident)
        path = self._path_coefficients(trajectory, size)
        # 3-D targets (nothing out of the plane); least squares for two groups
        G = {h: ident[h] for h in path}
        # damped least squares (Tikhonov, the same absolute damping at every harmonic: a
        # direction the tip barely moves in at some harmonic is not chased with large
        # signals that saturate the groups; measured: plain inverses blew up on seeds 1-2)
        lam = damping * np.linalg.svd(G[1], compute_uv=False)[0]
        pinv = {h: np.linalg.solve(G[h].conj().T @ G[h] + lam ** 2 * np.eye(G[h].shape[1]),
                                   G[h].conj().T) for h in path}
        U = {h: pinv[h] @ (basis[:2].T @ path[h]) for h in path}
        U[0] = np.zeros(self.n_channels)  # no static signals (see the centre below)
        self.teacher = {"trajectory": trajectory, "size": float(size), "plane": basis,
                        "center": ident["center"], "path": path, "signals": U,
                        "identification": {k: v for k, v in ident.items() if k != "center"}}
        n_per = int(round(1.0 / (self.frequency * self.sample_period)))
        w = 2.0 * math.pi * self.frequency
        history = []
        for _ in range(iterations):
            peak = float(np.abs(self.teacher_signals(np.arange(n_per) * self.sample_period)).max())
            if peak > max_signal:
                raise ValueError(f"size={size!r} m is outside the workspace for a "
                                 f"{trajectory} at {self.frequency:g} Hz: its signals need "
                                 f"|z| = {peak:.3g} > max_signal={max_signal:g} (the groups "
                                 "saturate); try a smaller size")
            t0 = float(self.data.time)
            n = periods * n_per
            t = t0 + np.arange(n) * self.sample_period
            rec = self.run(n, targets=self.teacher_signals(t))
            tip, tt = rec.extra["tip"][-n_per:], t[-n_per:]
            # the path is centred where the forced tip's mean lies: pulling the mean back
            # to the rest position would take static signals in directions the tip
            # barely moves in statically (measured: the learning then diverged)
            self.teacher["center"] = tip.mean(axis=0)
            q = tip - self.teacher["center"]
            err = phase_aligned_path_error(tip, self.target_path(
                np.r_[tt, tt[-1] + np.arange(1, n_per + 1) * self.sample_period]), n_per)[0]
            history.append(err / size)
            for h in path:
                if h:
                    U[h] = U[h] + gain * pinv[h] @ (basis[:2].T @ path[h]
                                                    - coefficient(q, tt, h * w))
        self.teacher["design_history"] = history
        self.teacher["design_relative_error"] = history[-1] if history else None
        return self.teacher

    def path_error(self, run: RobotRun, skip: float = 0.0, window: float | None = 10.0) -> dict:
        """The tip's phase-aligned RMS distance to the target path over ``run`` after its
        first ``skip`` s.

        The run is cut into windows of ``window`` s (None: one window), each aligned at
        its own best time shift within one period: a closed loop whose period is off by
        a little is not charged the phase it accumulates over minutes (that drift is
        ``single_shift_rms_error``, the whole run at one shift). Returns
        ``tip_rms_error`` (m, RMS over all samples of the windows), ``relative_error``
        (over the path's size), ``single_shift_rms_error`` (m), ``out_of_plane_rms`` (m,
        along the plane's normal from the path's center).
        """
        d = self._need_design()
        dt = self.sample_period
        n_per = int(round(1.0 / (self.frequency * dt)))
        k = int(round(skip / dt))
        tip, t = run.extra["tip"][k:], run.time[k:]
        if len(tip) < n_per:
            raise ValueError(f"the run has {len(tip)} samples after skip={skip!r} s: needs "
                             f">= one period ({n_per})")

        def aligned(a, b):
            tt = t[a:b]
            ref = self.target_path(np.r_[tt, tt[-1] + np.arange(1, n_per + 1) * dt])
            return phase_aligned_path_error(tip[a:b], ref, n_per)[0]

        nw = len(tip) if window is None else max(n_per, int(round(window / dt)))
        edges = list(range(0, len(tip) - nw + 1, nw)) or [0]
        sq = [aligned(a, min(a + nw, len(tip))) ** 2 for a in edges]
        rms = float(math.sqrt(np.mean(sq)))
        normal = (tip - d["center"]) @ d["plane"][2]
        return {"tip_rms_error": rms, "relative_error": rms / d["size"],
                "single_shift_rms_error": aligned(0, len(tip)),
                "out_of_plane_rms": float(np.sqrt(np.mean(normal ** 2)))}

    def default_size(self, trajectory: str) -> float:
        """The default path size, m: 4 mm circle diameter, 5 mm figure-eight width
        (inside the 3 x 9 strip's workspace at 0.5 Hz, see docs/lab-log.md)."""
        return 0.004 if self._check_trajectory(trajectory) == "circle" else 0.005
