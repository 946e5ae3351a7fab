"""The reservoir-driven Miura crawler of Section 5.6.1, on the ground in MuJoCo.

Two 3 x 9 Miura strips joined by a stiff ridge (:func:`~origami_mj.robots.miura_crawler.pattern.
miura_crawler`), four segments along the travel direction +y. Two fed-back signals,
harmonic with a pi/2 phase difference, drive four feedback groups: signal A folds
segment 0 (rear) with +W and segment 2 with -W, signal B segment 1 with +W and segment 3
with -W (the text's "equal but opposite" front and back weights), so the segments fold in
the phase order 0, pi/2, pi, 3 pi/2 from front to rear (B leads A): a fold wave that runs
backwards along the body, as the earthworm's (Figure 5.11(a)). Vertices on the bottom
creases of the interior rows are anchors: they grip while their crease is folded beyond
rest and let go as it unfolds; every other contact is Coulomb friction ``friction``.

The reservoir is trained by teacher forcing (the text: 100 s, the first 15 s washout;
training noise 1e-2 rad, see :meth:`MiuraCrawler.experiment`), then runs in closed loop:
the peristaltic wave, and the crawling, come from the readout of its own crease angles.

Turning (the text's reason for the bridge, and Chapter 6's "turning gait"): each segment
of each half is its own actuator, so the two halves can be driven differently. The turn
input :attr:`MiuraCrawler.turn` blends the inner half's signals with their reverse; the
inner half's wave weakens into a standing wave while the outer half keeps crawling, and
the body yaws towards the inner half. While turning, the inner half's anchors also switch
``turn_anchor_lead`` of a period early (a robot's setae on one side set and lifted early,
:meth:`MiuraCrawler.anchor_lead`): with both, ~35 deg per minute, twice the
blend's best alone (docs/lab-log.md).
Heading: :meth:`MiuraCrawler.body_yaw`.
"""

from __future__ import annotations

import math
import time

import numpy as np

from origami_mj.robots.miura_crawler.pattern import anchor_creases, miura_crawler
from origami_mj.reservoir.readout import mse
from origami_mj.validation import check_positive

from origami_mj.robots.reservoir_robot import (
    AnchorSet,
    FeedbackChannel,
    ReservoirRobot,
    RobotRun,
    phase_aligned_mse,
    phase_lags,
)
from origami_mj.robots.windows import windowed_report

__all__ = ["TURN_INPUTS", "MiuraCrawler"]

TURN_INPUTS = {"left": 1.0, "right": -1.0, "none": 0.0}
"""The CLI's ``--turn`` choices as :attr:`MiuraCrawler.turn` inputs. 1: the inner half's
wave runs the other way, and its anchors grip and let go ``turn_anchor_lead`` (pi/4) of a
period early (:meth:`MiuraCrawler.anchor_lead`): ~36 deg per 60 s either way in
closed loop (seeds 0-2, docs/lab-log.md), where the blend alone (u = 0.6) gave ~18."""


class MiuraCrawler(ReservoirRobot):
    """The Section 5.6.1 crawler.

    Args:
        frequency: Hz of the harmonic signals (the text gives none; 0.5 Hz suits the
            appendix material's slow folding).
        amplitude: of the harmonic signals z (dimensionless, the rest-angle offset is
            W tanh(z); 1 by default, the text's unit sines).
        ridge_stiffness: factor on the fold stiffness of the ridge's creases.
        anchors: False leaves every vertex to friction alone (the control experiment).
        grip_at, release_at: the anchors' fold thresholds, rad beyond the rest fold.
        friction: ground friction of the vertices (low: the anchors do the gripping).
        turn_anchor_lead: phase lead (rad of the gait's cycle) of the inner half's anchor
            switching while a turn input acts (0: the inner anchors keep the outer
            half's timing; pi/4 default, see :meth:`anchor_lead`).
        rows, strip_columns, pattern kwargs: see :func:`miura_crawler`.
        **robot_kwargs: see :class:`ReservoirRobot` (material, seed, timestep, ...).
    """

    travel_axis = 1  # +y

    def __init__(self, frequency: float = 0.5, ridge_stiffness: float = 10.0,
                 anchors: bool = True, grip_at: float = 0.02, release_at: float = -0.02,
                 friction: float = 0.05, rows: int = 9, strip_columns: int = 3,
                 pattern_kwargs: dict | None = None, turn_anchor_lead: float = math.pi / 4,
                 amplitude: float = 1.0, **robot_kwargs):
        if not (np.isfinite(frequency) and frequency > 0):
            raise ValueError(f"frequency={frequency!r} is invalid: must be > 0 Hz")
        if not (np.isfinite(amplitude) and amplitude > 0):
            raise ValueError(f"amplitude={amplitude!r} is invalid: must be > 0 and finite")
        if not (np.isfinite(friction) and friction >= 0):
            raise ValueError(f"friction={friction!r} is invalid: must be >= 0 and finite")
        if not (np.isfinite(ridge_stiffness) and ridge_stiffness > 0):
            raise ValueError(f"ridge_stiffness={ridge_stiffness!r} is invalid: must be > 0")
        if not (np.isfinite(turn_anchor_lead) and abs(turn_anchor_lead) <= math.pi):
            raise ValueError(f"turn_anchor_lead={turn_anchor_lead!r} is invalid: must be in "
                             "[-pi, pi] rad")
        self.frequency = float(frequency)
        self.amplitude = float(amplitude)
        self.turn_anchor_lead = float(turn_anchor_lead)
        p = miura_crawler(rows=rows, strip_columns=strip_columns, **(pattern_kwargs or {}))
        g = p.groups
        n_seg = (rows - 1) // 2
        if n_seg % 2:
            raise ValueError(f"rows={rows!r} is invalid: the front/back antiphase pairing "
                             "needs an even number of segments ((rows - 1) / 2), e.g. 9")
        half = n_seg // 2
        # signal c drives segment c (+W) and segment c + half (-W)
        self.segment_channel = [(s % half, 1.0 if s < half else -1.0) for s in range(n_seg)]
        # one actuator per segment and half (left strip x < ridge, right x > ridge), all
        # with weight +W: segment s of either half gets the control sign_s z_c(s), the
        # same for both halves by default; a turn input makes the halves differ (the
        # bridge lets them move differentially)
        bar_cols = p.grid[p.bars[p.hinge_bar], 0]  # (hinge, 2) columns of the bar ends
        right = bar_cols.min(axis=1) > strip_columns
        channels = []
        for s in range(n_seg):
            h = g[f"segment{s}"]
            channels.append(FeedbackChannel(f"segment{s}_left", h[~right[h]]))
            channels.append(FeedbackChannel(f"segment{s}_right", h[right[h]]))
        self._n_outputs = half
        self._ctrl_channel = np.array([c for c, _ in self.segment_channel])
        self._ctrl_sign = np.array([sg for _, sg in self.segment_channel])
        self._turn = 0.0
        anchor_set = None
        if anchors:
            nodes, creases = anchor_creases(p)
            anchor_set = AnchorSet(nodes, creases, grip_at=grip_at, release_at=release_at)
            # each anchor vertex belongs to one strip (none lies on the ridge column)
            self._anchor_left = p.grid[nodes, 0] < strip_columns
        self.n_segments = n_seg
        # the ridge: stiffer fold creases (scaled after the material's random draw)
        folds = np.flatnonzero(p.hinge_kind == 0)
        crease_scale = np.ones(len(folds))
        crease_scale[np.searchsorted(folds, g["ridge"])] = ridge_stiffness
        super().__init__(p, channels, anchors=anchor_set, friction=friction,
                         crease_scale=crease_scale, **robot_kwargs)
        self._segment_sensors = [np.searchsorted(self.sensors, g[f"segment{s}"])
                                 for s in range(n_seg)]
        # the body's rear and front halves, for its heading
        self._front = p.grid[:, 1] > (rows - 1) / 2
        self._rear = p.grid[:, 1] < (rows - 1) / 2

    @property
    def n_channels(self) -> int:
        """Readout outputs (fed-back signals): one per antiphase segment pair, 2 by
        default; each drives two actuators, its left and right half's creases."""
        return self._n_outputs

    @property
    def turn(self) -> float:
        """The turn input u in [-1, 1] (dimensionless; positive turns left, i.e.
        counter-clockwise seen from above; 0 crawls straight), applied on top of the
        fed-back signals, see :meth:`actuator_controls`."""
        return self._turn

    @turn.setter
    def turn(self, u: float) -> None:
        u = float(u)
        if not (math.isfinite(u) and -1.0 <= u <= 1.0):
            raise ValueError(f"turn={u!r} is invalid: must be in [-1, 1]")
        self._turn = u
        self._set_anchor_lead()

    def actuator_controls(self, z) -> np.ndarray:
        """Controls of the actuators (segment0 left, segment0 right, segment1 left, ...)
        for the fed-back signals ``z``: segment s of each half gets sign_s z_c(s).

        The turn input u acts on the inner half only (the left one for u > 0): its
        signals become (1 - |u|) z + |u| z_rev, z_rev the signals in reverse order, whose
        wave runs the other way along the body. At |u| = 0.5 the inner half folds in a
        standing wave (no thrust) while the outer half keeps crawling; the bridge lets the
        halves move differentially, and the body turns towards the inner half. The
        readout still generates z from the crease angles: the gait stays the closed
        loop's own. A readout trained with one input (the turning gait's states) is
        needed for a closed loop with that input (:meth:`experiment` trains with it).
        """
        z = np.asarray(z, dtype=float)
        u = self._turn
        mixed = (1.0 - abs(u)) * z + abs(u) * z[::-1]
        halves = (mixed, z) if u > 0 else (z, mixed) if u < 0 else (z, z)
        seg = [self._ctrl_sign * zk[self._ctrl_channel] for zk in halves]
        return np.column_stack(seg).ravel()

    @classmethod
    def actuator_controls_batch(cls, robots, z: np.ndarray) -> np.ndarray:
        if cls.actuator_controls is not MiuraCrawler.actuator_controls:
            return super().actuator_controls_batch(robots, z)
        z = np.asarray(z, dtype=float)
        r0 = robots[0]
        u = np.array([r._turn for r in robots])
        left = right = z
        if u.any():  # the same arithmetic as actuator_controls, row by row
            au = np.abs(u)[:, None]
            mixed = (1.0 - au) * z + au * z[:, ::-1]
            left = np.where((u > 0)[:, None], mixed, z)
            right = np.where((u < 0)[:, None], mixed, z)
        out = np.empty((len(z), 2 * len(r0._ctrl_channel)))
        out[:, 0::2] = r0._ctrl_sign * left[:, r0._ctrl_channel]
        out[:, 1::2] = r0._ctrl_sign * right[:, r0._ctrl_channel]
        return out

    def anchor_lead(self):
        """The anchors' lead while a turn input acts: the inner half's anchors switch on
        cos(a) e + sin(a) (de/dt) / omega instead of their excess fold e, a =
        ``turn_anchor_lead``, omega the gait's angular frequency (de/dt by the finite
        difference over one sample period; the anchor rule,
        :meth:`~origami_mj.robots.reservoir_robot.ReservoirRobot.anchor_lead`). For the
        harmonic fold e ~ sin(omega t) that is sin(omega t + a): the inner anchors grip and
        release a / (2 pi) of a period (1/8, 0.25 s at 0.5 Hz) before the outer half's, on
        the same crease. Buildable as a switched anchor (a retractable claw or setae, an
        electroadhesive pad) whose switch reads the crease's angle through a lead filter.
        Teacher forced (docs/lab-log.md), leads of 30-60 deg turn fastest; -45 and +135
        deg stall the crawl. None without a turn input or lead.
        """
        u = self._turn
        if u == 0.0 or self.turn_anchor_lead == 0.0:
            return None
        inner = self._anchor_left if u > 0 else ~self._anchor_left
        return inner, self.turn_anchor_lead, 2.0 * math.pi * self.frequency

    def targets(self, t) -> np.ndarray:
        """The harmonic signals: signal c = A sin(2 pi f t + c pi/2), shape (T, channels),
        A = :attr:`amplitude`."""
        t = np.asarray(t, dtype=float)
        w = 2.0 * math.pi * self.frequency
        return np.column_stack([self.amplitude * np.sin(w * t + c * math.pi / 2)
                                for c in range(self.n_channels)])

    def segment_folds(self, states) -> np.ndarray:
        """(T, segments) mean crease-angle change of each feedback group, rad."""
        states = np.asarray(states)
        out = np.empty((len(states), self.n_segments))
        for s, idx in enumerate(self._segment_sensors):
            out[:, s] = (states[:, idx] - self.rest_angles[self.sensors[idx]]).mean(axis=1)
        return out

    def segment_commands(self, outputs) -> np.ndarray:
        """(T, segments) the rest-angle offset (in units of W) the fed-back signals command
        each group, sign * tanh(z), before the turn input (which changes the inner half's)."""
        outputs = np.asarray(outputs)
        return np.column_stack([sign * np.tanh(outputs[:, c])
                                for c, sign in self.segment_channel])

    def body_yaw(self, qpos) -> np.ndarray:
        """(T,) yaw of the body's axis, rear half's vertex centroid to the front half's,
        seen from above (rad, counter-clockwise from +x, unwrapped; pi/2 at rest: the
        body points along +y), for (T, nq) ``qpos`` frames."""
        q = np.atleast_2d(np.asarray(qpos, dtype=float))
        x = self.sim.pattern.nodes[None] + q[:, self.sim._qadr]
        axis = x[:, self._front, :2].mean(axis=1) - x[:, self._rear, :2].mean(axis=1)
        return np.unwrap(np.arctan2(axis[:, 1], axis[:, 0]))

    @property
    def body_length(self) -> float:
        """Extent of the resting body along its travel direction (+y), m."""
        y = self.pattern.nodes[:, self.travel_axis]
        return float(y.max() - y.min())

    def experiment(self, train_seconds: float = 100.0, washout: float = 15.0,
                   closed_seconds: float = 60.0, record_every: int = 0,
                   ridge: float = 0.0, noise: float = 1e-2, turn: float = 0.0,
                   window_seconds: float = 60.0) -> tuple[dict, RobotRun, RobotRun]:
        """Train (teacher forcing), then closed loop, both with the turn input ``turn``
        (see :attr:`turn`); returns (report, training run, closed-loop run).

        ``noise``: the training states' white noise, rad. The text's appendix adds 1e-3;
        with it this crawler's closed loop runs 0.1-0.3 % fast and its phase-aligned MSE
        per minute grows 6x over 600 s (the frequency error grows); 1e-2 makes the readout
        robust to the states the closed loop visits and the loop holds (docs/lab-log.md).

        Report (SI): ``mse`` closed-loop output against the reference signals continued
        in time (no phase alignment) over the whole closed loop; ``mse_first_10s``;
        ``mse_phase_aligned`` (at the best time shift within a period); ``mse_windows``
        (:func:`~origami_mj.robots.windows.windowed_report` per ``window_seconds``, or
        per closed loop if shorter: phase-aligned MSE, lags of the feedback groups'
        folds and ``command_lag_errors`` of the commands against the pi/2 ladder);
        ``train_mse``; ``displacement`` (m, centre of mass along +y over the closed
        loop), ``mean_speed`` (m/s, along +y); ``path_speed`` (m/s, the length of the
        centre of mass's path, averaged over each period, over the time it spans) and ``speed_body_lengths_per_s`` (the
        same over ``body_length``, m, along travel); ``heading_change_deg`` (deg, the
        body axis's yaw, mean over the last period minus the first, counter-clockwise
        positive) and ``heading_rate_deg_per_min``; ``phase_lags`` (rad, of segments 1..
        against segment 0, measured on their feedback creases' angles; positive = trails
        segment 0) and ``command_phase_lags`` (the same for the closed loop's commands
        to the groups); ``wall_seconds`` and ``real_time_factor``.
        Positions for the heading are kept every ``record_every`` samples (10 if 0).
        """
        for name, v in (("train_seconds", train_seconds), ("closed_seconds", closed_seconds),
                        ("window_seconds", window_seconds)):
            check_positive(name, v, unit="s")
        period = 1.0 / self.frequency
        if closed_seconds < 2 * period:
            raise ValueError(f"closed_seconds={closed_seconds!r} is invalid: must be >= "
                             f"{2 * period:g} s (two periods, for the heading and lags)")
        # the turn input acts in the training too: the readout learns the turning gait's
        # states (trained straight, a turning closed loop loses its cycle: measured)
        self.turn = turn
        t0 = time.perf_counter()
        tr = self.train(self.targets, seconds=train_seconds, washout=washout, ridge=ridge,
                        noise=noise, record_every=record_every)
        keep = record_every or 10
        cl = self.closed_loop(closed_seconds, record_every=keep)
        wall = time.perf_counter() - t0
        ref = self.targets(cl.time)
        nw = tr.extra["washout_samples"]
        n10 = min(len(cl.time), int(round(10.0 / self.sample_period)))
        folds = self.segment_folds(cl.states)
        ax = self.travel_axis
        expected = [float(np.angle(np.exp(-1j * s * math.pi / 2)))
                    for s in range(1, self.n_segments)]
        windows = windowed_report(cl, self.targets, window_seconds, self.frequency,
                                  signals=folds, expected_lags=expected)
        cmd = windowed_report(cl, self.targets, window_seconds, self.frequency,
                              signals=self.segment_commands(cl.outputs),
                              expected_lags=expected)
        for w, c in zip(windows, cmd):
            w["command_lag_errors"] = c["lag_errors"]
        # heading and path: one value per period (the peristaltic wobble averaged out)
        per = max(1, int(round(period / (keep * self.sample_period))))
        yaw = self.body_yaw(cl.qpos)
        dyaw = math.degrees(yaw[-per:].mean() - yaw[:per].mean())
        pos = self.com_per_period(cl)
        path_speed = (float(np.sum(np.linalg.norm(np.diff(pos[:, :2], axis=0), axis=1)))
                      / ((len(pos) - 1) * period))
        report = {
            "robot": "miura-crawler",
            "frequency": self.frequency,
            "turn": self.turn,
            "train_seconds": train_seconds,
            "closed_seconds": closed_seconds,
            "train_noise": noise,
            "train_mse": float(np.mean(mse(tr.targets[nw:], tr.readout[nw:]))),
            "mse": float(np.mean(mse(ref, cl.outputs))),
            "mse_first_10s": float(np.mean(mse(ref[:n10], cl.outputs[:n10]))),
            "mse_phase_aligned": phase_aligned_mse(cl.outputs, cl.time, self.targets,
                                                   self.frequency, self.sample_period),
            "mse_windows": windows,
            "displacement": float(cl.com[-1, ax] - cl.com[0, ax]),
            "train_displacement": float(tr.com[-1, ax] - tr.com[0, ax]),
            "mean_speed": float((cl.com[-1, ax] - cl.com[0, ax]) / closed_seconds),
            "body_length": self.body_length,
            "path_speed": path_speed,
            "speed_body_lengths_per_s": path_speed / self.body_length,
            "heading_change_deg": dyaw,
            "heading_rate_deg_per_min": dyaw * 60.0 / closed_seconds,
            "phase_lags": phase_lags(folds, self.sample_period, self.frequency)[1:].tolist(),
            "command_phase_lags": phase_lags(self.segment_commands(cl.outputs),
                                             self.sample_period, self.frequency)[1:].tolist(),
            "phase_lags_expected": expected,
            "anchored_fraction": float(cl.anchored.mean()) if cl.anchored.size else 0.0,
            "min_height": float(min(tr.min_height.min(), cl.min_height.min())),
            "wall_seconds": wall,
            "real_time_factor": (train_seconds + closed_seconds) / wall,
        }
        return report, tr, cl

    def com_per_period(self, run: RobotRun) -> np.ndarray:
        """(periods, 3) centre of mass averaged over each whole period of ``run``, m."""
        n = int(round(1.0 / (self.frequency * self.sample_period)))
        k = len(run.com) // n
        return run.com[:k * n].reshape(k, n, 3).mean(axis=1)
