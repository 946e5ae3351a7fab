"""An origami physical reservoir: input, feedback and sensor creases on a Miura sheet.

Set-up (Sections 5.2.2-5.3, Appendix C.1-C.2): input creases and feedback crease groups
(one group per fed-back output) are drawn at random from the fold creases with a seed, or
given; sensor creases default to all fold creases. The sheet is settled statically under
gravity, the settled shape becomes the stress-free rest state, and every run after that
has gravity off (Appendix C.1). Actuated creases have rest angle phi0 + W tanh(u)
(Eqs. 5.12-5.13): u = ``input_gain * u(t)`` on the input creases, u = z on a feedback group.

Timing: states (sensor crease angles) are sampled every ``sample_period`` s (10 ms by
default, a whole number of integrator steps). A feedback signal is held constant over a
sample period in both phases: in teacher forcing the group gets the target z(t_j) during
[t_j, t_j + T_s), in closed loop the readout's output z*(t_j) = W_out^T [1 phi(t_j)]
(Eq. 5.16) over the same interval, so the readout learns exactly the map it is used for.

Teacher forcing runs through ``mujoco.rollout`` (``LatticeSimulation.run``) in chunks; the
closed loop is one Python iteration per sample period (``mj_step1`` / ``mj_step2`` split
for the Euler family so the sensors are read at the sample instant, with ``mj_passive``
redone after the new ctrl is set, because the plugin's rest angles phi0 + W tanh(ctrl)
are passive forces that ``mj_step1`` evaluated with the old ctrl; otherwise a block of
steps and ``mj_forward``). The closed loop is therefore exactly the open loop driven by
its own outputs (tested to 1e-12 rad).
"""

from __future__ import annotations

import math

import numpy as np

from origami_mj.mjcf.builder import build, lattice_parameters
from origami_mj.mjcf.presets import apply_preset, input_sampling
from origami_mj.mjcf.scene import ActuatedCreases, Scene
from origami_mj.simulation.closed_loop import SampleLoop
from origami_mj.simulation.settle import rest_pattern, settle
from origami_mj.simulation.simulator import (
    DivergenceError,
    LatticeSimulation,
    controls_from_function,
)
from origami_mj.validation import (check_count, check_indices, check_memory, check_positive,
                                   check_real)

from origami_mj.simulation.rollouts import run_steps

from .feedback import feedback_weight
from .readout import LinearReadout, mse, multiplex, test_scores, washout_split
from .results import ClosedLoopResult, TrainResult
from .sheet import material_scene_kwargs, reservoir_pattern, sheet_fixed_axes

__all__ = ["ClosedLoopResult", "OrigamiReservoir", "TrainResult", "feedback_weight",
           "run_steps"]

TWO_PI = 2.0 * math.pi


class OrigamiReservoir:
    """A settled origami sheet with input, feedback and sensor creases.

    Args:
        pattern: the crease pattern (default: the 9x9 Table 5.1 sheet): a
            :class:`~origami_mj.patterns.pattern.CreasePattern`, or a FOLD document (a
            dict) or ``.fold`` path read by :func:`~origami_mj.patterns.from_fold`; every
            fold crease (M, V, F, U) is a candidate input, feedback and sensor crease.
        n_feedback: number of fed-back outputs = feedback crease groups (0 for emulation).
        seed: seeds the random choice of creases (and the default readout noise).
        input_creases: hinge indices; default: a random ``input_fraction`` of the folds.
        feedback_creases: a list of ``n_feedback`` index arrays; default: a random
            ``feedback_fraction`` of the folds split into equal groups (disjoint from the
            inputs).
        sensors: hinge indices, or 'all' (every fold crease, default) or 'actuated'.
        input_fraction: Table 5.1: 0.15 (only used when ``input_creases`` is None).
        feedback_fraction: Table 5.1: 0.30.
        input_weight: W_in, rad. input_gain: the input crease control is gain * u(t).
        feedback_weights: None (C.2's rule fitted to the targets at the first teacher
            forcing, see :func:`feedback_weight`), a number, or one per group (rad).
        feedback_margin: the margin of :func:`feedback_weight`, rad.
        feedback_scale: multiplies C.2's rule weight per group (a number or one per group,
            > 0; the design optimiser's lever on W_fb, 1 = C.2); the product stays below
            pi (Scene's limit). Ignored where ``feedback_weights`` are given.
        feedback_in_range: cap the rule's weight so that no rest angle leaves
            [margin, 2 pi - margin] for any output (``keep_in_range`` of
            :func:`feedback_weight`; off by default, as C.2).
        preset: integrator preset ('fast' = Euler 0.4 ms, 'balanced' = RK4 0.5 ms).
        sample_period: s between recorded states / feedback updates (multiple of the step).
        timestep: overrides the preset's step, s (the appendix material is stable up to
            ~16 ms with Euler; 2 ms is a good choice for it).
        material: 'table' (Table 5.1 read in SI, the library default: 7 g nodes,
            EA = 100 N, Earth gravity) or 'appendix' (C.1/C.2's numbers with the same
            dynamics in SI, :func:`origami_mj.units.appendix_scene_kwargs`; fold creases
            k_b = 0.2525, Table 5.1's and Table 5.4's base value, unless
            ``crease_k_range``). The appendix sheet is 1000x
            softer for about the same mass, so its folding modes are ~30x slower (a
            fraction of a hertz, the limit cycles' time scale) - which is what makes the
            closed loop work; the SI reading is quasi-static at that scale.
        crease_k_range: None (uniform k_b, above) or (lo, hi) in appendix units: every
            fold crease's k_b drawn from U[lo, hi] with the seed, as C.1's code does with
            (0.005, 0.5) (Table 5.4's "K_f" variation). 'appendix' material only.
        fixed_axes: boundary conditions (default:
            :func:`~origami_mj.reservoir.sheet.sheet_fixed_axes`: Appendix C.1's for a
            Miura sheet with its edge node sets, else the centre facet held).
        **scene_kwargs: other :class:`~origami_mj.mjcf.scene.Scene` fields (material).
    """

    def __init__(self, pattern=None, n_feedback: int = 0, seed: int = 0,
                 input_creases=None, feedback_creases=None, sensors="all",
                 input_fraction: float = 0.15, feedback_fraction: float = 0.30,
                 input_weight: float = 0.5, input_gain: float = 1.0,
                 feedback_weights=None, feedback_margin: float = 0.2,
                 feedback_in_range: bool = False, feedback_scale=1.0,
                 preset: str = "fast", sample_period: float = 0.01,
                 timestep: float | None = None, material: str = "table",
                 crease_k_range=None, fixed_axes=None, **scene_kwargs):
        self.pattern0 = reservoir_pattern(pattern)
        self.seed = check_count("seed", seed)
        rng = np.random.default_rng(self.seed)
        folds = np.asarray(self.pattern0.groups.get("fold", self.pattern0.fold_creases))
        self.n_feedback = check_count("n_feedback", n_feedback)
        nh = self.pattern0.n_hinges
        for name, frac in (("input_fraction", input_fraction),
                           ("feedback_fraction", feedback_fraction)):
            check_real(name, frac, 0.0, 1.0)
        self.input_gain = check_real("input_gain", input_gain)
        self.input_creases, groups = self._choose_creases(
            rng, folds, input_creases, feedback_creases, input_fraction, feedback_fraction)
        self.feedback_creases = groups
        if isinstance(sensors, str):
            if sensors == "all":
                sensors = folds
            elif sensors == "actuated":
                sensors = np.concatenate([self.input_creases, *groups]).astype(int)
            else:
                raise ValueError(f"sensors={sensors!r} is invalid: must be 'all', 'actuated' "
                                 "or hinge indices")
        self.sensors = np.sort(check_indices("sensors", sensors, nh, "hinge"))
        if self.sensors.size == 0:
            raise ValueError("sensors is empty: the reservoir needs sensor creases")
        self.input_weight = check_real("input_weight", input_weight, -math.pi, math.pi,
                                       lo_open=True, hi_open=True, unit="rad")
        self.feedback_margin = check_real("feedback_margin", feedback_margin, 0.0, math.pi,
                                          hi_open=True, unit="rad")
        self.feedback_in_range = bool(feedback_in_range)
        scale = np.broadcast_to(np.asarray(feedback_scale, dtype=float), (self.n_feedback,))
        if not np.all(np.isfinite(scale) & (scale > 0)):
            raise ValueError(f"feedback_scale={feedback_scale!r} is invalid: must be finite "
                             f"and > 0, a number or one per group ({self.n_feedback})")
        self.feedback_scale = scale.copy()

        actuation = []
        if len(self.input_creases):
            actuation.append(ActuatedCreases("input", self.input_creases, self.input_weight))
        for g, hinges in enumerate(groups):
            actuation.append(ActuatedCreases(f"feedback{g}", hinges, 0.5))  # placeholder
        self._input_channel = 0 if len(self.input_creases) else None
        self._fb_channels = np.arange(len(groups)) + (1 if len(self.input_creases) else 0)
        fixed = sheet_fixed_axes(self.pattern0) if fixed_axes is None else fixed_axes
        kwargs, k_range = material_scene_kwargs(material, crease_k_range, rng, len(folds))
        self.crease_k_range = k_range
        self.material = material
        kwargs.update(scene_kwargs)
        scene = Scene(fixed_axes=fixed, actuation=actuation, sensors=self.sensors,
                      draw_facets=False, **kwargs)
        scene = apply_preset(scene, preset)
        if timestep is not None:
            scene = scene.replace(timestep=check_positive("timestep", timestep, unit="s"))
        scene.validate(self.pattern0)
        self.preset = preset
        dt = scene.timestep
        k = check_positive("sample_period", sample_period, unit="s") / dt
        if not np.isfinite(k) or k < 1 or abs(k - round(k)) > 1e-9:
            raise ValueError(f"sample_period={sample_period!r} is invalid: must be a whole "
                             f"multiple of the timestep {dt:g} s")
        self.steps_per_sample = int(round(k))
        self.sample_period = self.steps_per_sample * dt
        # Appendix C.1: settle under gravity, adopt the settled shape, gravity off after
        eq = settle(self.pattern0, scene)
        self.pattern = rest_pattern(self.pattern0, eq.nodes)
        self._scene = scene.replace(gravity=None)
        self.rest_angles = lattice_parameters(self.pattern, self._scene).hinge_rest
        self.feedback_weights = None
        self.sim: LatticeSimulation | None = None
        self.readout: LinearReadout | None = None
        if feedback_weights is not None or not groups:
            self.set_feedback_weights(feedback_weights)

    def _choose_creases(self, rng, folds, input_creases, feedback_creases, input_fraction,
                        feedback_fraction) -> tuple:
        """(input creases, feedback groups): the given ones checked, or a seeded random
        ``input_fraction`` of the folds and ``n_feedback`` groups from the rest."""
        nh = self.pattern0.n_hinges
        perm = rng.permutation(folds)
        if input_creases is None:
            n_in = math.ceil(input_fraction * len(folds))
            input_creases = perm[:n_in]
            pool = perm[n_in:]
        else:
            input_creases = check_indices("input_creases", input_creases, nh, "hinge")
            pool = np.array([f for f in perm if f not in set(input_creases.tolist())])
        chosen_inputs = np.sort(np.asarray(input_creases, dtype=int))
        if feedback_creases is None:
            groups = []
            if self.n_feedback:
                # a group needs one crease at least: too many groups is n_feedback's fault
                check_count("n_feedback", self.n_feedback, 0, len(pool))
                n_fb = math.ceil(feedback_fraction * len(folds))
                per = max(1, n_fb // self.n_feedback)
                if per * self.n_feedback > len(pool):
                    raise ValueError(f"feedback_fraction={feedback_fraction!r} is invalid: "
                                     f"with input_fraction={input_fraction!r} it needs "
                                     f"{per * self.n_feedback} fold creases, and "
                                     f"{len(pool)} are left after the inputs")
                groups = [np.sort(pool[g * per:(g + 1) * per]) for g in range(self.n_feedback)]
        else:
            groups = [np.sort(check_indices(f"feedback_creases[{i}]", g, nh, "hinge"))
                      for i, g in enumerate(feedback_creases)]
            if len(groups) != self.n_feedback:
                raise ValueError(f"feedback_creases has {len(groups)} groups: must be "
                                 f"n_feedback={self.n_feedback}")
        return chosen_inputs, groups

    # -- set-up ---------------------------------------------------------------------------
    @property
    def n_inputs(self) -> int:
        """Number of input channels: 1 with an input crease group, else 0."""
        return 1 if self._input_channel is not None else 0

    @property
    def n_channels(self) -> int:
        """Number of actuation channels: inputs plus feedback groups."""
        return self.n_inputs + self.n_feedback

    def set_feedback_weights(self, weights=None, z_range=None) -> np.ndarray:
        """Fix W_fb per group (None: :func:`feedback_weight` with ``z_range``) and build."""
        n = self.n_feedback
        if weights is None:
            ranges = [None] * n if z_range is None else list(z_range)
            if len(ranges) != n:
                raise ValueError(f"z_range has {len(ranges)} entries: one per group ({n})")
            w = [min(c * feedback_weight(self.rest_angles[g], r, self.feedback_margin,
                                         self.feedback_in_range,
                                         margin_name="feedback_margin"), math.pi - 1e-9)
                 for g, r, c in zip(self.feedback_creases, ranges, self.feedback_scale)]
        else:
            w = np.broadcast_to(np.asarray(weights, dtype=float), (n,)).tolist()
        self.feedback_weights = np.asarray(w, dtype=float)
        actuation = list(self._scene.actuation)
        for g in range(n):
            a = actuation[self._fb_channels[g]]
            actuation[self._fb_channels[g]] = ActuatedCreases(a.name, a.hinges, float(w[g]))
        self._scene = self._scene.replace(actuation=actuation)
        self._scene.validate(self.pattern)
        self.sim = LatticeSimulation(build(self.pattern, self._scene))
        return self.feedback_weights

    @property
    def scene(self) -> Scene:
        """The MuJoCo scene the reservoir's sheet is built with."""
        return self._scene

    def actuated_rest_angles(self, z) -> np.ndarray:
        """Rest angles phi0 + W_fb tanh(z_g) of every feedback crease for outputs ``z``."""
        if self.feedback_weights is None:
            raise RuntimeError("feedback weights are not set yet")
        z = np.broadcast_to(np.asarray(z, dtype=float), (self.n_feedback,))
        return np.concatenate([self.rest_angles[g] + w * np.tanh(zg) for g, w, zg in
                               zip(self.feedback_creases, self.feedback_weights, z)])

    def _controls(self, n_samples: int, t0: float, targets, inputs) -> np.ndarray:
        """(n_samples * steps_per_sample, nu) per-step controls."""
        k = self.steps_per_sample
        nstep = n_samples * k
        ctrl = np.zeros((nstep, self.n_channels))
        if self._input_channel is not None and inputs is not None:
            if callable(inputs):
                dt = self._scene.timestep
                u = controls_from_function(inputs, nstep, dt, t0,
                                           input_sampling(self._scene.integrator))[:, 0]
            else:
                u = np.repeat(np.asarray(inputs, dtype=float).ravel(), k)
            ctrl[:, self._input_channel] = self.input_gain * u
        if self.n_feedback:
            ctrl[:, self._fb_channels] = np.repeat(targets[:, :self.n_feedback], k, axis=0)
        return ctrl

    # -- training -------------------------------------------------------------------------
    def teacher_forced(self, targets=None, inputs=None, n_samples: int | None = None,
                       chunk: int = 200) -> np.ndarray:
        """Open-loop run from rest; returns the state matrix (T, N_s) at the sample instants.

        :meth:`teacher_forcing` run to its end, each chunk through ``self.sim.run``;
        arguments and result as there.
        """
        return run_steps(self.teacher_forcing(targets, inputs, n_samples, chunk))

    def teacher_forcing(self, targets=None, inputs=None, n_samples: int | None = None,
                        chunk: int = 200):
        """The teacher forcing as a generator: yields ``(self.sim, controls)`` per chunk
        (the (steps, nu) controls of one ``LatticeSimulation.run``), is sent that run's
        Recording (or has its exception thrown in), returns the state matrix. So a driver
        can step many reservoirs' chunks together (:mod:`origami_mj.optimize.shared_teacher_forcing`);
        :func:`run_steps` is the one-reservoir driver.

        Args:
            targets: (T, k) at the sample instants; the first ``n_feedback`` columns drive
                the feedback groups (held over each sample period). Extra columns are
                readout-only outputs and are ignored here.
            inputs: the input u: a function of time (s), sampled every step where the
                integrator wants it, or (T,) samples held over each period.
            n_samples: T when there are no targets.
            chunk: samples per ``mujoco.rollout`` call (bounds memory).
        Row j is the sensor crease angles at t_j = j * sample_period (row 0: the rest state).
        """
        if targets is not None:
            targets = np.asarray(targets, dtype=float)
            if targets.ndim == 1:
                targets = targets[:, None]
            if targets.shape[1] < self.n_feedback:
                raise ValueError(f"targets has {targets.shape[1]} columns: the reservoir has "
                                 f"{self.n_feedback} feedback groups")
            if not np.all(np.isfinite(targets)):
                raise ValueError("targets must be finite")
            n_samples = len(targets)
        elif self.n_feedback:
            raise ValueError("targets is required: the reservoir has feedback groups")
        if n_samples is None:
            if inputs is None or callable(inputs):
                raise ValueError("n_samples is required without targets or input samples")
            n_samples = len(np.ravel(inputs))
        n_samples = check_count("n_samples", n_samples, minimum=1)
        chunk = check_count("chunk", chunk, minimum=1)
        check_memory(f"a teacher-forced run of {n_samples} samples",
                     8.0 * n_samples * (len(self.sensors) + self.n_channels)
                     + 8.0 * chunk * self.steps_per_sample * (self.n_channels + 2 * len(self.sensors)))
        if inputs is not None and not callable(inputs) and len(np.ravel(inputs)) != n_samples:
            raise ValueError(f"inputs has {len(np.ravel(inputs))} samples: must be {n_samples}")
        if self.sim is None:
            ranges = [(targets[:, g].min(), targets[:, g].max()) for g in range(self.n_feedback)]
            ranges = [r if r[0] < r[1] else None for r in ranges]
            self.set_feedback_weights(None, ranges if all(r is not None for r in ranges)
                                      else None)
        sim = self.sim
        sim.reset()
        k = self.steps_per_sample
        out = np.empty((n_samples, len(self.sensors)))
        dt = self._scene.timestep
        for start in range(0, n_samples, chunk):
            stop = min(n_samples, start + chunk)
            tg = targets[start:stop] if targets is not None else None
            if inputs is None or callable(inputs):
                ins = inputs
            else:
                ins = np.ravel(inputs)[start:stop]
            ctrl = self._controls(stop - start, start * k * dt, tg, ins)
            rec = yield sim, ctrl
            out[start:stop] = rec.crease_angles[::k]
        return out

    def train(self, targets, inputs=None, washout: float = 15.0, train: float | None = 51.0,
              ridge: float = 0.0, noise: float = 1e-3, rng=None,
              states: np.ndarray | None = None, tau: int = 0) -> TrainResult:
        """Teacher-forced run, then fit the readout (Eq. 5.15) and test it on held-out data.

        Args:
            targets: (T, k) at the sample instants (every column is a readout output; the
                first ``n_feedback`` also drive the feedback groups).
            inputs: input u (see :meth:`teacher_forced`).
            washout, train: seconds discarded / used for the fit (None: all the rest but
                nothing is then held out); the remaining samples are the test set.
                Defaults are 5.3.2's 15 s and 51 s.
            ridge, noise: see :class:`LinearReadout`. rng: noise generator or seed
                (default: this reservoir's seed).
            states: a state matrix from :meth:`teacher_forced` to reuse.
            tau: multiplexing (5.4.1): the readout sees [phi(j), ..., phi(j - tau)],
                N_s (tau + 1) + 1 weights; the closed loop keeps the delayed states too.
        """
        targets = np.asarray(targets, dtype=float)
        if targets.ndim == 1:
            targets = targets[:, None]
        if states is None:
            states = self.teacher_forced(targets, inputs)
        T = len(targets)
        tr, te = washout_split(T, self.sample_period, washout, train)
        readout = LinearReadout(ridge=ridge, noise=noise, washout=0,
                                rng=self.seed if rng is None else rng)
        features = multiplex(states, tau)
        readout.fit(features[tr], targets[tr])
        self.readout = readout
        self.tau = int(tau)
        outputs = readout.predict(features)
        mse_tr = mse(targets[tr], outputs[tr])
        mse_te, nmse_te, comb = test_scores(targets, outputs, te)
        self._last_training_state = self.sim.get_state()
        return TrainResult(time=np.arange(T) * self.sample_period, states=states,
                           targets=targets, outputs=outputs, train=tr, test=te,
                           mse_train=mse_tr, mse_test=mse_te, nmse_test=nmse_te,
                           mse_test_combined=comb, readout=readout)

    # -- closed loop -------------------------------------------------------------------------
    def closed_loop(self, seconds: float, from_rest: bool = False, inputs=None,
                    max_output: float = 1e3, check_every: int = 100) -> ClosedLoopResult:
        """Feed the readout's output back every sample period (Eq. 5.16).

        Continues from the state at the end of the teacher forcing (as C.2 does) unless
        ``from_rest``, which restarts from the settled sheet at rest. ``inputs`` (a
        function of time, the modulation task) is held over each sample period, its time
        counted from the start of this run. Raises :class:`DivergenceError` when an output
        leaves |z| <= ``max_output``, goes non-finite, or the sheet blows up.
        """
        if self.readout is None:
            raise RuntimeError("the reservoir is not trained: call train() first")
        check_positive("seconds", seconds, unit="s")
        if from_rest:
            self.sim.reset()
        n = int(round(seconds / self.sample_period))
        times, outputs, _, _, states = self.run_closed_loop(
            n, inputs=inputs, max_output=max_output, check_every=check_every)
        return ClosedLoopResult(time=times, outputs=outputs, states=states)

    def run_closed_loop(self, n: int, inputs=None, fail=None, failed_sensors=None,
                        max_output: float = 1e3, check_every: int = 100,
                        keep_states: bool = True):
        """``n`` closed-loop samples from the current state; the engine of :meth:`closed_loop`.

        ``fail`` (n,) bool marks samples of a sensor/actuator outage (Section 5.3.2): the
        readout then sees zeros on ``failed_sensors`` (default: every sensor; with
        multiplexing, in the delayed copies too) and the feedback creases get z = 0.
        Returns (times, outputs, shadow, fed, states): the outputs z*(t_j) the readout
        produced, ``shadow`` the readout on the true angles, ``fed`` the feedback applied
        over [t_j, t_j + T_s), and the true sensor angles (None unless ``keep_states``).

        Stepping: :class:`~origami_mj.simulation.closed_loop.SampleLoop` (the readout sees
        the sensors at t_j; the period's steps hold the new ctrl).
        """
        if self.readout is None:
            raise RuntimeError("the reservoir is not trained: call train() first")
        n = check_count("n", n, minimum=1)
        check_every = check_count("check_every", check_every, minimum=1)
        check_positive("max_output", max_output)
        width = len(self.sensors) * (2 if keep_states else 1) + 3 * self.readout.weights.shape[1]
        check_memory(f"a closed loop of {n} samples", 8.0 * n * width)
        sim = self.sim
        d = sim.data
        k = self.steps_per_sample
        W = self.readout.weights
        w0, w1 = W[0], W[1:]
        nfb = self.n_feedback
        fb = self._fb_channels
        ic = self._input_channel
        ns = len(self.sensors)
        tau = getattr(self, "tau", 0)
        if w1.shape[0] != ns * (tau + 1):
            raise ValueError("the readout does not match the reservoir's sensors")
        fail = np.zeros(n, dtype=bool) if fail is None else np.asarray(fail, dtype=bool)
        if fail.shape != (n,):
            raise ValueError(f"fail has shape {fail.shape}: must be ({n},)")
        keep = np.ones(ns)
        if failed_sensors is None:
            keep[:] = 0.0
        else:
            keep[np.asarray(failed_sensors, dtype=int)] = 0.0
        t_start = float(d.time)
        times = t_start + np.arange(n) * self.sample_period
        u = None
        if ic is not None and inputs is not None:
            u = self.input_gain * np.asarray(inputs(times - t_start), dtype=float).ravel()
        outputs = np.empty((n, W.shape[1]))
        shadow = np.empty((n, W.shape[1]))
        fed = np.empty((n, nfb))
        states = np.empty((n, ns)) if keep_states else None
        buf = sbuf = None  # delayed states [phi(j), ..., phi(j-tau)]: as seen / true
        loop = SampleLoop(sim, k, check_every)
        for j in loop.periods(n):
            phi = d.sensordata[:ns].copy()
            seen = phi * keep if fail[j] else phi
            if tau:
                if buf is None:
                    buf, sbuf = np.tile(seen, tau + 1), np.tile(phi, tau + 1)
                else:
                    buf[ns:], sbuf[ns:] = buf[:-ns], sbuf[:-ns]
                    buf[:ns], sbuf[:ns] = seen, phi
                z, zs = w0 + buf @ w1, w0 + sbuf @ w1
            else:
                z, zs = w0 + seen @ w1, w0 + phi @ w1
            outputs[j], shadow[j] = z, zs
            if states is not None:
                states[j] = phi
            if not (np.all(np.isfinite(z)) and np.all(np.abs(z) <= max_output)):
                raise loop.stop(DivergenceError(
                    f"closed loop diverged at t = {times[j]:.6g} s: output {z.tolist()} "
                    f"left |z| <= {max_output:g}", float(times[j]), None))
            zf = np.zeros(nfb) if fail[j] else z[:nfb]
            fed[j] = zf
            if nfb:
                d.ctrl[fb] = zf
            if u is not None:
                d.ctrl[ic] = u[j]
        return times, outputs, shadow, fed, states
