"""The reservoir-driven arc-Miura quadruped of Section 5.6.2, on the ground in MuJoCo.

Four mirror-symmetric arc-Miura legs on a Miura body with a bridge
(:func:`~origami_mj.patterns.quadruped.arc_miura_quadruped`). Each leg has its own
feedback group (one channel, one readout output); the reservoir is trained by teacher
forcing on the gait signals of Eqs. 5.21-5.23 at f = 1 Hz (the text: 120 s of training),
then runs in closed loop. Legs: 1 front-left, 2 front-right, 3 rear-left, 4 rear-right
(front = +x, the travel direction).

    walk   x = sin(wt), sin(wt + 3pi/2), sin(wt + pi), sin(wt + pi/2)     (5.21)
    trot   x = sin(wt), sin(wt + pi),    sin(wt + pi), sin(wt)            (5.22)
    bound  x = sin(wt), sin(wt + pi),    sin(wt),      sin(wt + pi)       (5.23)

Ground: every vertex has point contact with friction; the feet (the lowest vertices of
each leg) are anchors that grip while their leg's feedback creases are folded beyond
rest (stance) and let go as they unfold (swing), the crawler's ideal anchors moved to
the feet. Gait switching swaps the readout weights mid-run; a push is a horizontal force
pulse on every vertex.
"""

from __future__ import annotations

import math
import time

import numpy as np

from origami_mj.reservoir.readout import mse

from .reservoir_robot import (
    AnchorSet,
    FeedbackChannel,
    ReservoirRobot,
    RobotRun,
    phase_aligned_mse,
    phase_lags,
)

__all__ = ["GAITS", "OrigamiQuadruped", "gait_signals"]

GAITS = {
    "walk": (0.0, 1.5 * math.pi, math.pi, 0.5 * math.pi),
    "trot": (0.0, math.pi, math.pi, 0.0),
    "bound": (0.0, math.pi, 0.0, math.pi),
}
"""Phase offsets of legs 1-4 in Eqs. 5.21-5.23 (rad): x_k = sin(2 pi f t + offset_k)."""


def gait_signals(gait: str, t, frequency: float = 1.0) -> np.ndarray:
    """(T, 4) leg signals of ``gait`` at times ``t`` (s)."""
    if gait not in GAITS:
        raise ValueError(f"gait={gait!r} is invalid: must be one of {tuple(GAITS)}")
    t = np.asarray(t, dtype=float)
    w = 2.0 * math.pi * frequency
    return np.column_stack([np.sin(w * t + p) for p in GAITS[gait]])


def expected_lags(gait: str) -> np.ndarray:
    """Lags of legs 2-4 behind leg 1 in ``gait`` (rad in (-pi, pi], positive = trails)."""
    return np.angle(np.exp(-1j * np.array(GAITS[gait][1:])))


class OrigamiQuadruped(ReservoirRobot):
    """The Section 5.6.2 quadruped.

    Args:
        gait: 'walk', 'trot' or 'bound' (the signals :meth:`targets` returns).
        frequency: Hz (the text fixes 1 Hz).
        anchors: True adds foot anchors (connect equalities switched on the legs' fold
            rate). Off by default: pinning the feet while the body sways drags the legs
            down and the robot sinks (centre of mass to 30-60 % of its height at
            ``stiffness_scale`` 10; it holds at 30); on friction alone it stands.
        stiffness_scale: hinge stiffness over the appendix material's. 10 by default: at
            1 the arc-Miura legs cannot carry the body under the material's own gravity
            and it sinks to the ground within a minute even unactuated (measured).
        timestep: s (1 ms: the 10x stiffer hinges' modes are ~3x faster).
        grip_at, release_at: the feet anchors' fold thresholds (rad/s with ``on_rate``).
        friction: ground friction of the vertices.
        stance_sign: which sense of a leg's fold rate is the stance (the feet grip).
        feedback_weights: W (rad) per leg (0.5); None: the in-range cap of :func:`~origami_mj.reservoir.feedback_weight` (2.3 rad for the hip creases, which buckles the legs).
        on_rate: the feet grip on the legs' fold rate (True) or fold state.
        leg_creases: 'hip' (default): the 5 straight creases where each leg joins the
            body. 'fold': all 38 folded creases of the leg, signed to drive the
            arc-Miura's rigid folding mode; its feet stroke 4x further, but with W >= 0.25
            rad the legs buckle at full amplitude and the robot sinks onto the ground
            (centre of mass 25 -> 6 mm) and shuffles flat; W = 0.15 stands but barely moves.
        pattern_kwargs: :func:`arc_miura_quadruped` arguments.
        **robot_kwargs: see :class:`ReservoirRobot` (material, seed, timestep, ...).
    """

    travel_axis = 0  # +x

    def __init__(self, gait: str = "trot", frequency: float = 1.0, anchors: bool = False,
                 grip_at: float = 0.05, release_at: float = -0.05, friction: float = 0.05,
                 stance_sign: float = -1.0, feedback_weights=0.5, on_rate: bool = True,
                 leg_creases: str = "hip", stiffness_scale: float = 10.0,
                 timestep: float = 0.001,
                 pattern_kwargs: dict | None = None, **robot_kwargs):
        from origami_mj.patterns.quadruped import arc_miura_quadruped

        if gait not in GAITS:
            raise ValueError(f"gait={gait!r} is invalid: must be one of {tuple(GAITS)}")
        if not (np.isfinite(frequency) and frequency > 0):
            raise ValueError(f"frequency={frequency!r} is invalid: must be > 0 Hz")
        self.gait = gait
        self.frequency = float(frequency)
        p = arc_miura_quadruped(**(pattern_kwargs or {}))
        g = p.groups
        if leg_creases not in ("hip", "fold"):
            raise ValueError(f"leg_creases={leg_creases!r} is invalid: must be 'hip' or 'fold'")
        phi0 = p.fold_angles()
        fb, signs = {}, {}
        for k in range(1, 5):
            if leg_creases == "hip":
                fb[k] = np.asarray(g[f"leg{k}_feedback"], dtype=int)
                signs[k] = np.ones(len(fb[k]))
            else:
                # every folded crease of the leg, signed so that a positive signal folds
                # the whole arc-Miura further (mountains up, valleys down): its rigid mode
                allk = np.asarray(g[f"leg{k}_all"], dtype=int)
                fb[k] = allk[np.abs(phi0[allk] - np.pi) > 0.05]
                signs[k] = np.sign(phi0[fb[k]] - np.pi)
        self._fb = fb
        channels = [FeedbackChannel(f"leg{k}", fb[k], signs[k]) for k in range(1, 5)]
        if stance_sign not in (1.0, -1.0, 1, -1):
            raise ValueError(f"stance_sign={stance_sign!r} is invalid: must be +1 or -1")
        anchor_set = None
        if anchors:
            nodes, creases = [], []
            signs = []
            for k in range(1, 5):
                # front legs (1, 2) mirror the rear legs (3, 4): the same fold moves their
                # feet the opposite way, so a rate-based stance flips sign front to back
                leg_sign = float(stance_sign) * (1.0 if (k <= 2 or not on_rate) else -1.0)
                for v in p.node_sets[f"feet_leg{k}"]:
                    nodes.append(int(v))
                    creases.append(list(map(int, fb[k])))
                    signs.append((leg_sign * self._fb_signs(k, leg_creases, phi0)).tolist())
            # a leg's feedback creases mix mountains and valleys: the stance is the half
            # cycle in which they turn (signed) the way a positive signal drives them
            anchor_set = AnchorSet(np.array(nodes), creases, grip_at=grip_at,
                                   release_at=release_at, signs=signs, on_rate=on_rate)
        super().__init__(p, channels, anchors=anchor_set, friction=friction,
                         feedback_weights=feedback_weights, stiffness_scale=stiffness_scale,
                         timestep=timestep, **robot_kwargs)
        self._leg_sensors = [np.searchsorted(self.sensors, fb[k]) for k in range(1, 5)]
        self._leg_signs = [self._fb_signs(k, leg_creases, phi0) for k in range(1, 5)]

    def _fb_signs(self, k, leg_creases, phi0):
        if leg_creases == "hip":
            return np.ones(len(self._fb[k]))
        return np.sign(phi0[self._fb[k]] - np.pi)

    def targets(self, t, gait: str | None = None) -> np.ndarray:
        return gait_signals(gait or self.gait, t, self.frequency)

    def leg_folds(self, states) -> np.ndarray:
        """(T, 4) mean crease-angle change of each leg's feedback creases, rad."""
        states = np.asarray(states)
        return np.column_stack([((states[:, i] - self.rest_angles[self.sensors[i]]) * sg).mean(axis=1)
                                for i, sg in zip(self._leg_sensors, self._leg_signs)])

    def _lags(self, run: RobotRun, start: int = 0, stop: int | None = None) -> dict:
        sl = slice(start, stop)
        dt, f = self.sample_period, self.frequency
        return {"phase_lags": phase_lags(self.leg_folds(run.states[sl]), dt, f)[1:].tolist(),
                "command_phase_lags": phase_lags(run.outputs[sl], dt, f)[1:].tolist()}

    def push(self, impulse: float, at: float, duration: float = 0.1, axis: int = 1):
        """A force callback for :meth:`run`: ``impulse`` N s along ``axis`` spread over every
        vertex during [at, at + duration) s (times counted from the run's start)."""
        n = self.pattern.n_nodes
        bodies = np.arange(1, n + 1)
        per_node = impulse / duration / n
        state = {"t0": None}

        def force(t, robot):
            if state["t0"] is None:
                state["t0"] = t
            on = at <= t - state["t0"] < at + duration
            robot.data.xfrc_applied[bodies, axis] = per_node if on else 0.0
        return force

    def growing_targets(self, gait: str | None = None, ramp_seconds: float = 40.0):
        """Teacher signals whose amplitude grows linearly from 5 % to 100 % over
        ``ramp_seconds`` from the start of the run (times counted from its first sample).

        Trained on full-amplitude signals only, the closed loop's limit cycle is not
        self-exciting: started from rest or from another gait's states (a readout switch)
        it settles on a small cycle at ~5 % amplitude (measured). Teaching the growth
        makes the rest state unstable and the gait's cycle the attractor.
        """
        def f(t):
            t = np.asarray(t, dtype=float)
            env = np.clip((t - t[0]) / ramp_seconds, 0.05, 1.0) if ramp_seconds > 0 else 1.0
            return self.targets(t, gait) * np.atleast_1d(env)[:, None]
        return f

    def experiment(self, train_seconds: float = 120.0, washout: float = 1.0,
                   closed_seconds: float = 20.0, record_every: int = 0,
                   switch_to: str | None = None, push: float = 0.0,
                   settle_seconds: float = 3.0, switch_seconds: float = 2.0,
                   noise: float = 1e-3, ramp_seconds: float = 40.0) -> tuple[dict, RobotRun, RobotRun]:
        """Train on the gait, run the closed loop; returns (report, train run, closed run).

        Training starts from rest with :meth:`growing_targets` (``ramp_seconds``; 0 gives
        the text's constant-amplitude teacher signals) and a ``washout`` of 1 s, so the
        readout also learns the growth of the oscillation.

        ``switch_to``: also train a readout for that gait (teacher forcing, before the
        main gait's, so the run starts in the main gait) and swap it in halfway through
        the closed loop, blended over ``switch_seconds``. ``push``: a lateral impulse (N s) a
        third of the way through the main gait's part.
        Lags are measured after ``settle_seconds`` of each phase (rad, legs 2-4 behind
        leg 1, positive = trails; ``phase_lags`` on the legs' creases, ``command_*`` on
        the fed-back signals).
        """
        need = settle_seconds + 2.0 / self.frequency + (switch_seconds if switch_to else 0.0)
        if switch_to is not None and switch_to not in GAITS:
            raise ValueError(f"switch_to={switch_to!r} is invalid: must be one of {tuple(GAITS)}")
        parts = (2 if switch_to else 1) * (1.5 if push else 1)
        if closed_seconds < parts * need:
            raise ValueError(f"closed_seconds={closed_seconds!r} is invalid: must be >= "
                             f"{parts * need:g} s for the lags to be measured after each "
                             "settle (switch/push windows included)")
        t0 = time.perf_counter()
        readouts = {}
        if switch_to is not None and switch_to != self.gait:
            self.reset()
            self.train(self.growing_targets(switch_to, ramp_seconds), seconds=train_seconds,
                       washout=washout, noise=noise)
            readouts[switch_to] = self.readout.weights.copy()
        self.reset()
        tr = self.train(self.growing_targets(None, ramp_seconds), seconds=train_seconds,
                        washout=washout, record_every=record_every, noise=noise)
        n = int(round(closed_seconds / self.sample_period))
        switch = None
        if readouts:
            # blend the readouts over ``switch_seconds``: an abrupt swap from one limit
            # cycle's readout to another's can fall onto a small, wrong cycle
            Wa, Wb = self.readout.weights.copy(), readouts[switch_to]
            nr = max(1, int(round(switch_seconds / self.sample_period)))
            switch = {n // 2 + i: Wa + (Wb - Wa) * (i + 1) / nr for i in range(nr)}
        main_seconds = closed_seconds / 2 if switch else closed_seconds
        force = self.push(push, main_seconds / 3.0) if push else None
        cl = self.run(n, closed_loop=True, record_every=record_every, force=force,
                      switch=switch)
        self.data.xfrc_applied[:] = 0.0
        wall = time.perf_counter() - t0
        nw = tr.extra["washout_samples"]
        ns = int(round(settle_seconds / self.sample_period))
        end_main = n // 2 if switch else n
        ref = self.targets(cl.time)
        ax = self.travel_axis
        report = {
            "robot": "quadruped",
            "gait": self.gait,
            "frequency": self.frequency,
            "train_seconds": train_seconds,
            "closed_seconds": closed_seconds,
            "train_mse": float(np.mean(mse(tr.targets[nw:], tr.readout[nw:]))),
            "mse": float(np.mean(mse(ref[:end_main], cl.outputs[:end_main]))),
            "mse_phase_aligned": phase_aligned_mse(cl.outputs[:end_main], cl.time[:end_main],
                                                   self.targets, self.frequency,
                                                   self.sample_period),
            "displacement": float(cl.com[-1, ax] - cl.com[0, ax]),
            "lateral_displacement": float(cl.com[-1, 1 - ax] - cl.com[0, 1 - ax]),
            "train_displacement": float(tr.com[-1, ax] - tr.com[0, ax]),
            "mean_speed": float((cl.com[-1, ax] - cl.com[0, ax]) / closed_seconds),
            **self._lags(cl, min(ns, end_main - 1), end_main),
            "phase_lags_expected": expected_lags(self.gait).tolist(),
            "anchored_fraction": float(cl.anchored.mean()) if cl.anchored.size else 0.0,
            "min_height": float(min(tr.min_height.min(), cl.min_height.min())),
        }
        def aligned_mse(gait, start, stop):
            # a switch or a push shifts the oscillation's phase: compare shapes over the
            # best shift within one period, the same measure as the main report's
            return phase_aligned_mse(cl.outputs[start:stop], cl.time[start:stop],
                                     lambda t: self.targets(t, gait), self.frequency,
                                     self.sample_period)

        if switch:
            ns2 = ns + int(round(switch_seconds / self.sample_period))
            lag2 = self._lags(cl, n // 2 + ns2, n)
            report["switched_to"] = {
                "gait": switch_to, "at": float(cl.time[n // 2] - cl.time[0]),
                "mse_phase_aligned": aligned_mse(switch_to, n // 2 + ns2, n),
                "amplitude": np.ptp(cl.outputs[n // 2 + ns2:], axis=0).tolist(),
                **lag2, "phase_lags_expected": expected_lags(switch_to).tolist()}
        if push:
            k0 = int(round(main_seconds / 3.0 / self.sample_period))
            after = k0 + ns
            lat = cl.com[k0:after, 1 - ax] - cl.com[k0, 1 - ax]
            report["push"] = {"impulse": push, "at": main_seconds / 3.0,
                              "lateral_shift": float(lat[np.argmax(np.abs(lat))]),
                              "mse_phase_aligned": aligned_mse(self.gait, after, end_main),
                              **self._lags(cl, after, end_main)}
        report["wall_seconds"] = wall
        sim_s = train_seconds * (1 + len(readouts)) + closed_seconds
        report["real_time_factor"] = sim_s / wall
        return report, tr, cl
