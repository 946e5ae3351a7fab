"""The reservoir-driven arc-Miura quadruped of Section 5.6.2, walking on the ground in MuJoCo.

Four mirror-symmetric arc-Miura legs on a Miura body with a bridge
(:func:`~origami_mj.robots.quadruped.pattern.arc_miura_quadruped`). The reservoir is trained by
teacher forcing on the gait signals of Eqs. 5.21-5.23 (the text: 120 s of training), then
runs in closed loop. Legs: 1 front-left, 2 front-right, 3 rear-left, 4 rear-right
(front = +x, the travel direction). The text's signals, x_1..x_4 on legs FL, RL, FR, RR
(:data:`TEXT_LEG_ORDER`):

    walk   x = sin(wt), sin(wt + 3pi/2), sin(wt + pi), sin(wt + pi/2)     (5.21)
    trot   x = sin(wt), sin(wt + pi),    sin(wt + pi), sin(wt)            (5.22)
    bound  x = sin(wt), sin(wt + pi),    sin(wt),      sin(wt + pi)       (5.23)

Two designs (``design=``):

* ``'walking'`` (default): each leg has two feedback groups in quadrature. The *swing*
  group is the text's: the 5 straight creases where the leg joins the body; folding them
  swings the foot along x. The *lift* group is the
  straight creases at the leg's tip plus the zig-zag creases of its middle column
  (``leg{k}_straight0`` + ``leg{k}_zigzag2``): folding them curls the arc and raises
  the foot. The lift signal is phase-shifted
  from the swing signal (``lift_phase``), so each foot is lighter while it swings
  forward than while it pushes back: the feet trace loops, and the robot walks on
  Coulomb friction alone. 1.5 Hz, W = 1.0 rad (swing), 0.5 rad (lift).
  Its vertices weigh 10 mg (1.8 g in all, a card robot of this size) under Earth's
  gravity. The weight m g, and so the standing height, equal the appendix material's
  (10 g under 9.81e-3 m/s^2), but the ground's grip does not: friction can accelerate a
  body by at most mu g, 3.9 m/s^2 here against 3.9 mm/s^2 with the appendix's numbers, where
  the feet's strokes make every floor ice (that robot slides, spins and collapses;
  docs/lab-log.md, the walking quadruped). Earth's gravity on the same height makes the dynamics
  sqrt(1000) ~ 32x faster, so the step is 0.125 ms (0.25 ms diverges; 0.2 ms runs but
  its gait is not converged: 0.125 and 0.05 ms agree to 0.1 mm over 3 s).
* ``'text'``: one group per leg (the swing group) at 1 Hz, W = 0.5 rad, on the appendix
  material, as in Section 5.6.2: its feet move back and forth along one path and the body
  rocks in place (+2 mm in 20 s).

Ground: every vertex has sphere-plane point contact with Coulomb friction (0.4 by
default: paper or card on wood, laminate or plastic; 0.3-0.6 covers such pairs). The
text's ideal foot anchors remain an option (``anchors=True``). Gait switching blends the
readout weights mid-run; a push is a horizontal force pulse on every vertex.
"""

from __future__ import annotations

import math
import time

import numpy as np

from origami_mj.reservoir.readout import mse
from origami_mj.validation import check_positive

from origami_mj.robots.reservoir_robot import (
    FeedbackChannel,
    ReservoirRobot,
    RobotRun,
    phase_aligned_mse,
    phase_lags,
)

from .channels import channel_weights, stance_anchors
from .designs import DESIGNS, PAPER_NODE_MASS
from .experiment_parts import parts_report, push_report
from .gaits import GAITS, TEXT_LEG_ORDER, expected_lags, gait_signals, lift_signals

__all__ = ["DESIGNS", "GAITS", "PAPER_NODE_MASS", "TEXT_LEG_ORDER", "OrigamiQuadruped",
           "expected_lags", "gait_signals", "lift_signals"]

def _lift_parameters(dflt: dict, leg_creases: str, lift_weight, lift_phase) -> tuple:
    """(lift_weight, lift_phase), rad, of a robot with the legs' two groups
    (``leg_creases='swing_lift'``; unset: the design's, a 'text' robot the walking
    design's), checked; (None, None) with one group, which takes neither."""
    if leg_creases != "swing_lift":
        if lift_weight is not None or lift_phase is not None:
            raise ValueError(f"lift_weight/lift_phase need leg_creases='swing_lift' "
                             f"(got leg_creases={leg_creases!r})")
        return None, None
    walking = DESIGNS["walking"]  # a 'text' robot given two groups gets its values
    if lift_weight is None:
        lift_weight = dflt["lift_weight"] or walking["lift_weight"]
    if lift_phase is None:
        lift_phase = walking["lift_phase"] if dflt["lift_phase"] is None else dflt["lift_phase"]
    for name, val in (("lift_weight", lift_weight), ("lift_phase", lift_phase)):
        if not (isinstance(val, (int, float, np.floating)) and np.isfinite(val)):
            raise ValueError(f"{name}={val!r} is invalid: must be a finite number (rad)")
    if lift_weight <= 0:
        raise ValueError(f"lift_weight={lift_weight!r} is invalid: must be > 0 rad")
    return float(lift_weight), float(lift_phase)


class OrigamiQuadruped(ReservoirRobot):
    """The Section 5.6.2 quadruped.

    Args:
        gait: 'walk', 'trot' or 'bound' (the signals :meth:`targets` returns).
        design: 'walking' (default) or 'text', the defaults of :data:`DESIGNS` for the
            five arguments below that are left None.
        frequency: gait frequency, Hz (walking 1.5, text 1).
        leg_creases: the feedback creases of each leg. 'swing_lift': the swing group (the
            5 straight creases where the leg joins the body) and the lift group (tip
            straight creases + middle-column zig-zag creases), two channels per leg.
            'hip': the swing group alone (the text's one channel per leg). 'fold': all 38
            folded creases of the leg, signed to drive the arc-Miura's rigid folding mode;
            its feet stroke 4x further, but with W >= 0.25 rad the legs buckle at full
            amplitude and the robot sinks onto the ground (centre of mass 25 -> 6 mm).
        feedback_weights: W (rad) of the legs' swing (or only) groups, scalar or one per
            leg; 'cap': the in-range cap of :func:`~origami_mj.reservoir.feedback_weight`
            (2.3 rad for the hip creases, which buckles the legs).
        lift_weight: W (rad) of the lift groups ('swing_lift' only).
        lift_phase: rad; the lift signal of a front leg is its swing signal shifted by
            ``-lift_phase``, of a rear leg by ``+lift_phase`` (:func:`lift_signals`);
            -pi/2 (quadrature) walks forward, +pi/2 backward.
        friction: Coulomb coefficient of the vertices on the ground (0.4: paper or card on
            wood or plastic), >= 0.
        anchors: True adds the text's ideal foot anchors (connect equalities switched on
            the legs' fold rate). Off by default: the robot walks on friction.
        stiffness_scale: hinge stiffness over the appendix material's. 10 by default: at
            1 the arc-Miura legs cannot carry the body under the material's own gravity
            and it sinks to the ground even unactuated (docs/lab-log.md).
        timestep: s (1 ms: the 10x stiffer hinges' modes are ~3x faster).
        grip_at, release_at, stance_sign, on_rate: the foot anchors' switching (with
            ``anchors``): fold-rate thresholds (rad/s with ``on_rate``), the stance sense.
        pattern_kwargs: :func:`arc_miura_quadruped` arguments.
        **robot_kwargs: see :class:`ReservoirRobot` (material, seed, preset, ...).
    """

    travel_axis = 0  # +x

    def __init__(self, gait: str = "trot", design: str = "walking", frequency=None,
                 leg_creases=None, feedback_weights=None, lift_weight=None, lift_phase=None,
                 friction: float = 0.4, anchors: bool = False,
                 grip_at: float = 0.05, release_at: float = -0.05,
                 stance_sign: float = -1.0, on_rate: bool = True,
                 stiffness_scale: float = 10.0, timestep=None, preset: str | None = None,
                 pattern_kwargs: dict | None = None, **robot_kwargs):
        from origami_mj.robots.quadruped.pattern import arc_miura_quadruped

        if gait not in GAITS:
            raise ValueError(f"gait={gait!r} is invalid: must be one of {tuple(GAITS)}")
        if design not in DESIGNS:
            raise ValueError(f"design={design!r} is invalid: must be one of {tuple(DESIGNS)}")
        dflt = DESIGNS[design]
        frequency = dflt["frequency"] if frequency is None else frequency
        leg_creases = dflt["leg_creases"] if leg_creases is None else leg_creases
        feedback_weights = dflt["feedback_weights"] if feedback_weights is None else feedback_weights
        if not (isinstance(frequency, (int, float, np.floating)) and np.isfinite(frequency)
                and frequency > 0):
            raise ValueError(f"frequency={frequency!r} is invalid: must be > 0 Hz and finite")
        if leg_creases not in ("hip", "fold", "swing_lift"):
            raise ValueError(f"leg_creases={leg_creases!r} is invalid: must be 'swing_lift', "
                             "'hip' or 'fold'")
        if not (isinstance(friction, (int, float, np.floating)) and np.isfinite(friction)
                and friction >= 0):
            raise ValueError(f"friction={friction!r} is invalid: must be >= 0 and finite")
        if preset is not None:
            if preset not in dflt["presets"]:
                raise ValueError(f"preset={preset!r} is invalid: must be one of "
                                 f"{tuple(dflt['presets'])} or None")
            timestep = dflt["presets"][preset]
        timestep = dflt["timestep"] if timestep is None else timestep
        for key in ("node_mass", "gravity"):
            if dflt[key] is not None:
                robot_kwargs.setdefault(key, dflt[key])
        robot_kwargs.setdefault("crease_k_range", dflt["crease_k_range"])
        self.train_seconds = dflt["train_seconds"]
        """Teacher-forcing time (s) the design is trained for by default (the CLI's)."""
        self.train_noise = dflt["train_noise"]
        """The readout's training state noise (rad), the design's default."""
        self.gait = gait
        self.design = design
        self.frequency = float(frequency)
        self.leg_creases = leg_creases
        two = leg_creases == "swing_lift"
        self.lift_weight, self.lift_phase = _lift_parameters(dflt, leg_creases, lift_weight,
                                                             lift_phase)
        p = arc_miura_quadruped(**(pattern_kwargs or {}))
        fb, signs, channels = self._leg_channels(p, leg_creases, two)
        weights = channel_weights(feedback_weights, two, self.lift_weight)
        if stance_sign not in (1.0, -1.0, 1, -1):
            raise ValueError(f"stance_sign={stance_sign!r} is invalid: must be +1 or -1")
        anchor_set = (stance_anchors(p, fb, signs, stance_sign, on_rate, grip_at, release_at)
                      if anchors else None)
        super().__init__(p, channels, anchors=anchor_set, friction=friction,
                         feedback_weights=weights, stiffness_scale=stiffness_scale,
                         timestep=timestep, **robot_kwargs)
        self._leg_sensors = [np.searchsorted(self.sensors, fb[k]) for k in range(1, 5)]
        self._leg_signs = [signs[k] for k in range(1, 5)]
        self._body_geometry()

    def _body_geometry(self) -> None:
        """The body's vertices (all but the feet), its left and right blocks and its
        length along the travel axis."""
        x = self.pattern.nodes
        feet = self.pattern.node_sets["feet"]
        self.body_nodes = np.setdiff1d(np.arange(self.pattern.n_nodes), feet)
        body = self.pattern.node_sets["body"]
        # the body's left and right blocks, ~80 mm apart across the travel direction: a
        # long baseline, so the legs' shear of the body barely tilts the heading
        self._left = body[x[body, 1] > 0]
        self._right = body[x[body, 1] < 0]
        self.body_length = float(np.ptp(x[:, self.travel_axis]))
        """Extent of the robot along its travel axis, m (34 mm at the defaults)."""

    def _leg_channels(self, p, leg_creases: str, two: bool) -> tuple:
        """(feedback creases per leg, their signs, the feedback channels): each leg's swing
        group (and with two groups its lift group), signed to fold further for a
        positive signal."""
        g = p.groups
        phi0 = p.fold_angles()
        fb, signs = {}, {}
        for k in range(1, 5):
            if leg_creases == "hip":
                fb[k] = np.asarray(g[f"leg{k}_feedback"], dtype=int)
                signs[k] = np.ones(len(fb[k]))
            elif leg_creases == "swing_lift":
                # signed to fold further (mountains up, valleys down) for a positive signal
                fb[k] = np.asarray(g[f"leg{k}_feedback"], dtype=int)
                signs[k] = np.sign(phi0[fb[k]] - np.pi)
            else:
                # every folded crease of the leg, signed so that a positive signal folds
                # the whole arc-Miura further (mountains up, valleys down): its rigid mode
                allk = np.asarray(g[f"leg{k}_all"], dtype=int)
                fb[k] = allk[np.abs(phi0[allk] - np.pi) > 0.05]
                signs[k] = np.sign(phi0[fb[k]] - np.pi)
        self._fb, self._fb_sign = fb, signs
        channels = [FeedbackChannel(f"leg{k}", fb[k], signs[k]) for k in range(1, 5)]
        if two:
            self._lift = {k: np.concatenate([g[f"leg{k}_straight0"], g[f"leg{k}_zigzag2"]])
                          .astype(int) for k in range(1, 5)}
            channels += [FeedbackChannel(f"leg{k}_lift", self._lift[k],
                                         np.sign(phi0[self._lift[k]] - np.pi))
                         for k in range(1, 5)]
        return fb, signs, channels

    def targets(self, t, gait: str | None = None) -> np.ndarray:
        """(T, channels) teacher signals at times ``t`` (s): Eqs. 5.21-5.23 for the legs'
        swing groups, then (design 'swing_lift') :func:`lift_signals` for the lift groups."""
        gait = gait or self.gait
        x = gait_signals(gait, t, self.frequency)
        if self.lift_phase is None:
            return x
        return np.hstack([x, lift_signals(gait, t, self.frequency, self.lift_phase)])

    def heading(self, positions=None) -> float:
        """Yaw of the body's travel direction seen from above, rad (counter-clockwise =
        left positive, 0 = +x): the direction from the right body block's centroid to the
        left one's, turned by -90 deg."""
        x = self.sim.node_positions() if positions is None else np.asarray(positions)
        d = x[self._left].mean(axis=0) - x[self._right].mean(axis=0)
        return float(math.atan2(-d[0], d[1]))

    def body_height(self, positions=None) -> float:
        """Lowest non-foot vertex's sphere bottom above the ground, m (< 0: it touches)."""
        x = self.sim.node_positions() if positions is None else np.asarray(positions)
        return float(x[self.body_nodes, 2].min() - self.scene.ground_height
                     - self.scene.node_radius)

    def leg_folds(self, states) -> np.ndarray:
        """(T, 4) mean crease-angle change of each leg's feedback creases, rad."""
        states = np.asarray(states)
        return np.column_stack([((states[:, i] - self.rest_angles[self.sensors[i]]) * sg).mean(axis=1)
                                for i, sg in zip(self._leg_sensors, self._leg_signs)])

    def _lags(self, run: RobotRun, start: int = 0, stop: int | None = None) -> dict:
        sl = slice(start, stop)
        dt, f = self.sample_period, self.frequency
        return {"phase_lags": phase_lags(self.leg_folds(run.states[sl]), dt, f)[1:].tolist(),
                "command_phase_lags": phase_lags(run.outputs[sl, :4], dt, f)[1:].tolist()}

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
        it settles on a small cycle near rest (docs/lab-log.md). Teaching the growth
        makes the rest state unstable and the gait's cycle the attractor.
        """
        def f(t):
            t = np.asarray(t, dtype=float)
            env = np.clip((t - t[0]) / ramp_seconds, 0.05, 1.0) if ramp_seconds > 0 else 1.0
            return self.targets(t, gait) * np.atleast_1d(env)[:, None]
        return f

    def _after_sample(self, j: int) -> None:
        if self._track is not None:
            # after the sample's steps: the heading and the body's clearance it ended with
            xs = self.sim.node_positions()
            self._track.append((self.heading(xs), self.body_height(xs)))

    _track = None

    def _tracked_run(self, n, **kw):
        """:meth:`run` that also returns (n,) headings (rad, unwrapped) and body heights (m)
        at the end of each sample."""
        self._track = []
        try:
            run = self.run(n, **kw)
        finally:
            track, self._track = np.array(self._track).reshape(-1, 2), None
        return run, np.unwrap(track[:, 0]), track[:, 1]

    def windows(self, run: RobotRun, window_seconds: float = 60.0, start: int = 0,
                stop: int | None = None, gait: str | None = None) -> list[dict]:
        """Closed-loop accuracy of samples [start, stop) in consecutive windows of
        ``window_seconds`` (:func:`~origami_mj.robots.windows.windowed_report`): the MSE
        against the gait's signals, the phase-aligned MSE, and the legs' crease lags and
        their errors against the gait's (rad), each window with its start and stop (s)."""
        from types import SimpleNamespace

        from origami_mj.robots.windows import windowed_report

        stop = len(run.time) if stop is None else stop
        part = SimpleNamespace(time=run.time[start:stop], outputs=run.outputs[start:stop])
        return windowed_report(part, lambda t: self.targets(t, gait), window_seconds,
                               self.frequency, signals=self.leg_folds(run.states[start:stop]),
                               expected_lags=expected_lags(gait or self.gait))

    def experiment(self, train_seconds=None, washout: float = 1.0,
                   closed_seconds: float = 20.0, record_every: int = 0,
                   switch_to=None, push: float = 0.0,
                   settle_seconds: float = 3.0, switch_seconds: float = 2.0,
                   noise=None, ramp_seconds=None,
                   window_seconds: float = 60.0) -> tuple[dict, RobotRun, RobotRun]:
        """Train on the gait, run the closed loop; returns (report, train run, closed run).

        Training (``train_seconds``, default the design's: 20 s walking, 120 s text)
        starts from rest with :meth:`growing_targets` (``ramp_seconds``, default a third
        of the training up to 40 s; 0 gives the text's constant-amplitude teacher signals)
        and a ``washout`` of 1 s, so the readout also learns the growth of the oscillation;
        ``noise`` (rad) is the readout's training state noise (default the design's: 1e-2
        walking, the text's 1e-3).

        ``switch_to``: a gait or a list of gaits. A readout is trained for each (teacher
        forcing, before the main gait's, so the run starts in the main gait); the closed
        loop is split into equal parts, the main gait's first, and each next readout is
        blended in over ``switch_seconds`` at the start of its part. ``push``: a lateral
        impulse (N s, +y) a third of the way through the main gait's part.
        Lags are measured after ``settle_seconds`` of each part (rad, legs 2-4 behind
        leg 1, positive = trails; ``phase_lags`` on the legs' creases, ``command_*`` on
        the fed-back signals). ``mse_windows``: :meth:`windows` of
        min(``window_seconds``, the main part) over the main part.
        """
        train_seconds = self.train_seconds if train_seconds is None else train_seconds
        noise = self.train_noise if noise is None else noise
        ramp_seconds = min(40.0, train_seconds / 3.0) if ramp_seconds is None else ramp_seconds
        sequence = self._experiment_sequence(train_seconds, closed_seconds, switch_to, push,
                                             settle_seconds, switch_seconds)
        t0 = time.perf_counter()
        readouts, tr = self._train_readouts(sequence, train_seconds, washout, noise,
                                            ramp_seconds, record_every)
        n = int(round(closed_seconds / self.sample_period))
        n_parts = len(sequence)
        bounds = [round(i * n / n_parts) for i in range(n_parts + 1)]
        nr = max(1, int(round(switch_seconds / self.sample_period)))
        switch = {}
        for i in range(1, n_parts):
            # blend the readouts over ``switch_seconds``: an abrupt swap from one limit
            # cycle's readout to another's can fall onto a small, wrong cycle
            Wa, Wb = readouts[sequence[i - 1]], readouts[sequence[i]]
            switch.update({bounds[i] + j: Wa + (Wb - Wa) * (j + 1) / nr for j in range(nr)})
        main_seconds = bounds[1] * self.sample_period
        force = self.push(push, main_seconds / 3.0) if push else None
        h0 = self.heading()
        cl, headings, body_h = self._tracked_run(n, closed_loop=True, record_every=record_every,
                                                 force=force, switch=switch or None)
        headings = np.unwrap(np.r_[h0, headings])
        self.data.xfrc_applied[:] = 0.0
        wall = time.perf_counter() - t0
        ns = int(round(settle_seconds / self.sample_period))
        report = self._experiment_report(tr, cl, headings, body_h, bounds, ns, train_seconds,
                                         noise, closed_seconds, main_seconds, window_seconds)
        if n_parts > 1:
            report.update(parts_report(self, cl, headings, sequence, bounds, ns, nr))
        if push:
            report["push"] = push_report(self, cl, push, main_seconds, ns, bounds[1])
        report["wall_seconds"] = wall
        sim_s = train_seconds * len(readouts) + closed_seconds
        report["real_time_factor"] = sim_s / wall
        return report, tr, cl

    def _experiment_sequence(self, train_seconds, closed_seconds, switch_to, push,
                             settle_seconds, switch_seconds) -> list:
        """The gaits of the closed loop's parts (this robot's, then ``switch_to``'s),
        the experiment's arguments checked."""
        for name, val in (("train_seconds", train_seconds), ("closed_seconds", closed_seconds)):
            check_positive(name, val, unit="s")
        if not (np.isfinite(push) and push >= 0):
            raise ValueError(f"push={push!r} is invalid: must be >= 0 N s and finite")
        later = [] if switch_to is None else (
            [switch_to] if isinstance(switch_to, str) else list(switch_to))
        for gname in later:
            if gname not in GAITS:
                raise ValueError(f"switch_to={switch_to!r} is invalid: each gait must be one "
                                 f"of {tuple(GAITS)}")
        sequence = [self.gait] + later
        n_parts = len(sequence)
        need = settle_seconds + 2.0 / self.frequency + (switch_seconds if later else 0.0)
        need *= 1.5 if push else 1.0
        if closed_seconds < n_parts * need:
            raise ValueError(f"closed_seconds={closed_seconds!r} is invalid: must be >= "
                             f"{n_parts * need:g} s for the lags to be measured after each "
                             "settle (switch/push windows included)")
        return sequence

    def _train_readouts(self, sequence, train_seconds, washout, noise, ramp_seconds,
                        record_every) -> tuple:
        """({gait: readout weights}, the main gait's training run): the later gaits'
        readouts first, so the closed loop starts in the main gait."""
        readouts = {}
        for gname in dict.fromkeys(sequence[1:]):
            if gname != self.gait:
                self.reset()
                self.train(self.growing_targets(gname, ramp_seconds), seconds=train_seconds,
                           washout=washout, noise=noise)
                readouts[gname] = self.readout.weights.copy()
        self.reset()
        tr = self.train(self.growing_targets(None, ramp_seconds), seconds=train_seconds,
                        washout=washout, record_every=record_every, noise=noise)
        readouts[self.gait] = self.readout.weights.copy()
        return readouts, tr

    def _experiment_report(self, tr, cl, headings, body_h, bounds, ns, train_seconds, noise,
                           closed_seconds, main_seconds, window_seconds) -> dict:
        """The closed loop's main part: errors, travel, heading, lags, ground clearance."""
        nw = tr.extra["washout_samples"]
        end_main = bounds[1]
        ref = self.targets(cl.time)
        ax = self.travel_axis
        disp = float(cl.com[-1, ax] - cl.com[0, ax])
        speed = disp / closed_seconds
        return {
            "robot": "quadruped",
            "design": self.design,
            "gait": self.gait,
            "frequency": self.frequency,
            "friction": float(self.scene.friction),
            "train_seconds": train_seconds,
            "train_noise": noise,
            "closed_seconds": closed_seconds,
            "train_mse": float(np.mean(mse(tr.targets[nw:], tr.readout[nw:]))),
            "mse": float(np.mean(mse(ref[:end_main], cl.outputs[:end_main]))),
            "mse_phase_aligned": phase_aligned_mse(cl.outputs[:end_main], cl.time[:end_main],
                                                   self.targets, self.frequency,
                                                   self.sample_period),
            "displacement": disp,
            "lateral_displacement": float(cl.com[-1, 1 - ax] - cl.com[0, 1 - ax]),
            "train_displacement": float(tr.com[-1, ax] - tr.com[0, ax]),
            "mean_speed": speed,
            "body_length": self.body_length,
            "speed_body_lengths_per_s": speed / self.body_length,
            "heading_change_deg": float(np.degrees(headings[-1] - headings[0])),
            "max_heading_change_deg": float(np.degrees(np.max(np.abs(headings - headings[0])))),
            **self._lags(cl, min(ns, end_main - 1), end_main),
            "phase_lags_expected": expected_lags(self.gait).tolist(),
            "anchored_fraction": float(cl.anchored.mean()) if cl.anchored.size else 0.0,
            "min_height": float(min(tr.min_height.min(), cl.min_height.min())),
            "body_min_height": float(body_h.min()),
            "body_touched_ground": bool(body_h.min() <= 0.0),
            "mse_windows": self.windows(cl, min(window_seconds, main_seconds), 0, end_main),
        }
