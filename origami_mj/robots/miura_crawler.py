"""The reservoir-driven Miura crawler of Section 5.6.1, on the ground in MuJoCo.

Two 3 x 9 Miura strips joined by a stiff ridge (:func:`~origami_mj.patterns.miura_crawler.
miura_crawler`), four segments along the travel direction +y. Two fed-back signals,
harmonic with a pi/2 phase difference, drive four feedback groups: signal A folds
segment 0 (rear) with +W and segment 2 with -W, signal B segment 1 with +W and segment 3
with -W (the text's "equal but opposite" front and back weights), so the segments fold in
the phase order 0, pi/2, pi, 3 pi/2 from front to rear (B leads A): a fold wave that runs
backwards along the body, as the earthworm's (Figure 5.11(a)). Vertices on the bottom
creases of the interior rows are anchors: they grip while their crease is folded beyond
rest and let go as it unfolds; every other contact is Coulomb friction ``friction``.

The reservoir is trained by teacher forcing (the text: 100 s, the first 15 s washout),
then runs in closed loop: the peristaltic wave, and the crawling, come from the readout
of its own crease angles.
"""

from __future__ import annotations

import math
import time

import numpy as np

from origami_mj.patterns.miura_crawler import anchor_creases, miura_crawler
from origami_mj.reservoir.readout import mse

from .reservoir_robot import (
    AnchorSet,
    FeedbackChannel,
    ReservoirRobot,
    RobotRun,
    phase_aligned_mse,
    phase_lags,
)

__all__ = ["MiuraCrawler"]


class MiuraCrawler(ReservoirRobot):
    """The Section 5.6.1 crawler.

    Args:
        frequency: Hz of the harmonic signals (the text gives none; 0.5 Hz suits the
            appendix material's slow folding).
        ridge_stiffness: factor on the fold stiffness of the ridge's creases.
        anchors: False leaves every vertex to friction alone (the control experiment).
        grip_at, release_at: the anchors' fold thresholds, rad beyond the rest fold.
        friction: ground friction of the vertices (low: the anchors do the gripping).
        rows, strip_columns, pattern kwargs: see :func:`miura_crawler`.
        **robot_kwargs: see :class:`ReservoirRobot` (material, seed, timestep, ...).
    """

    travel_axis = 1  # +y

    def __init__(self, frequency: float = 0.5, ridge_stiffness: float = 10.0,
                 anchors: bool = True, grip_at: float = 0.02, release_at: float = -0.02,
                 friction: float = 0.05, rows: int = 9, strip_columns: int = 3,
                 pattern_kwargs: dict | None = None, **robot_kwargs):
        if not (np.isfinite(frequency) and frequency > 0):
            raise ValueError(f"frequency={frequency!r} is invalid: must be > 0 Hz")
        if not (np.isfinite(ridge_stiffness) and ridge_stiffness > 0):
            raise ValueError(f"ridge_stiffness={ridge_stiffness!r} is invalid: must be > 0")
        self.frequency = float(frequency)
        p = miura_crawler(rows=rows, strip_columns=strip_columns, **(pattern_kwargs or {}))
        g = p.groups
        n_seg = (rows - 1) // 2
        if n_seg % 2:
            raise ValueError(f"rows={rows!r} is invalid: the front/back antiphase pairing "
                             "needs an even number of segments ((rows - 1) / 2), e.g. 9")
        half = n_seg // 2
        # signal c drives segment c (+W) and segment c + half (-W)
        self.segment_channel = [(s % half, 1.0 if s < half else -1.0) for s in range(n_seg)]
        channels = []
        for c in range(half):
            segs = [s for s in range(n_seg) if s % half == c]
            hinges = np.concatenate([g[f"segment{s}"] for s in segs])
            signs = np.concatenate([np.full(len(g[f"segment{s}"]), self.segment_channel[s][1])
                                    for s in segs])
            channels.append(FeedbackChannel(f"signal{c}", hinges, signs))
        anchor_set = None
        if anchors:
            nodes, creases = anchor_creases(p)
            anchor_set = AnchorSet(nodes, creases, grip_at=grip_at, release_at=release_at)
        self.n_segments = n_seg
        # the ridge: stiffer fold creases (scaled after the material's random draw)
        folds = np.flatnonzero(p.hinge_kind == 0)
        crease_scale = np.ones(len(folds))
        crease_scale[np.searchsorted(folds, g["ridge"])] = ridge_stiffness
        super().__init__(p, channels, anchors=anchor_set, friction=friction,
                         crease_scale=crease_scale, **robot_kwargs)
        self._segment_sensors = [np.searchsorted(self.sensors, g[f"segment{s}"])
                                 for s in range(n_seg)]

    def targets(self, t) -> np.ndarray:
        """The harmonic signals: signal c = sin(2 pi f t + c pi/2), shape (T, channels)."""
        t = np.asarray(t, dtype=float)
        w = 2.0 * math.pi * self.frequency
        return np.column_stack([np.sin(w * t + c * math.pi / 2) for c in range(self.n_channels)])

    def segment_folds(self, states) -> np.ndarray:
        """(T, segments) mean crease-angle change of each feedback group, rad."""
        states = np.asarray(states)
        out = np.empty((len(states), self.n_segments))
        for s, idx in enumerate(self._segment_sensors):
            out[:, s] = (states[:, idx] - self.rest_angles[self.sensors[idx]]).mean(axis=1)
        return out

    def segment_commands(self, outputs) -> np.ndarray:
        """(T, segments) the rest-angle offset each group is commanded, sign * tanh(z)."""
        outputs = np.asarray(outputs)
        return np.column_stack([sign * np.tanh(outputs[:, c])
                                for c, sign in self.segment_channel])

    def experiment(self, train_seconds: float = 100.0, washout: float = 15.0,
                   closed_seconds: float = 60.0, record_every: int = 0,
                   ridge: float = 0.0) -> tuple[dict, RobotRun, RobotRun]:
        """Train, then closed loop; returns (report, training run, closed-loop run).

        Report (SI): ``mse`` closed-loop output against the reference signals continued
        in time (no phase alignment) over the whole closed loop; ``mse_first_10s``; ``mse_phase_aligned`` (at the best time shift within a period);
        ``train_mse``; ``displacement`` (m, centre of mass along +y over the closed loop),
        ``mean_speed`` (m/s); ``phase_lags`` (rad, of segments 1.. against segment 0,
        measured on their feedback creases' angles; positive = trails segment 0) and
        ``command_phase_lags`` (the same for the closed loop's commands to the groups); ``wall_seconds`` and ``real_time_factor``.
        """
        t0 = time.perf_counter()
        tr = self.train(self.targets, seconds=train_seconds, washout=washout, ridge=ridge,
                        record_every=record_every)
        cl = self.closed_loop(closed_seconds, record_every=record_every)
        wall = time.perf_counter() - t0
        ref = self.targets(cl.time)
        nw = tr.extra["washout_samples"]
        n10 = min(len(cl.time), int(round(10.0 / self.sample_period)))
        folds = self.segment_folds(cl.states)
        ax = self.travel_axis
        report = {
            "robot": "miura-crawler",
            "frequency": self.frequency,
            "train_seconds": train_seconds,
            "closed_seconds": closed_seconds,
            "train_mse": float(np.mean(mse(tr.targets[nw:], tr.readout[nw:]))),
            "mse": float(np.mean(mse(ref, cl.outputs))),
            "mse_first_10s": float(np.mean(mse(ref[:n10], cl.outputs[:n10]))),
            "mse_phase_aligned": phase_aligned_mse(cl.outputs, cl.time, self.targets,
                                                   self.frequency, self.sample_period),
            "displacement": float(cl.com[-1, ax] - cl.com[0, ax]),
            "train_displacement": float(tr.com[-1, ax] - tr.com[0, ax]),
            "mean_speed": float((cl.com[-1, ax] - cl.com[0, ax]) / closed_seconds),
            "phase_lags": phase_lags(folds, self.sample_period, self.frequency)[1:].tolist(),
            "command_phase_lags": phase_lags(self.segment_commands(cl.outputs),
                                             self.sample_period, self.frequency)[1:].tolist(),
            "phase_lags_expected": [float(np.angle(np.exp(-1j * s * math.pi / 2)))
                                    for s in range(1, self.n_segments)],
            "anchored_fraction": float(cl.anchored.mean()) if cl.anchored.size else 0.0,
            "min_height": float(min(tr.min_height.min(), cl.min_height.min())),
            "wall_seconds": wall,
            "real_time_factor": (train_seconds + closed_seconds) / wall,
        }
        return report, tr, cl
