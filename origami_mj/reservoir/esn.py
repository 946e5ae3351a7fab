"""An echo-state-network (ESN) baseline for the origami reservoir, in plain numpy.

A leaky-integrator ESN (Jaeger 2001; Lukosevicius 2012) with as many readout states as
the origami reservoir has sensor creases, sampled on the same clock (10 ms) and trained
the same way (teacher forcing, :class:`~.readout.LinearReadout` with training noise and
an optional ridge), so the two can be compared on the same tasks:

    x(j+1) = (1 - a) x(j) + a tanh(W x(j) + W_in u(j) + W_fb z(j) + b),   x(0) = 0,
    z*(j)  = W_out^T [1 x(j)].

``a`` is the leak rate, W a random sparse matrix scaled to ``spectral_radius``, W_in /
W_fb / b uniform in [-s, s] with the input / feedback / bias scalings. Row j of the state
matrix is x(j), which (like the crease angles at t_j) depends on u and z up to j - 1
only. In closed loop z(j) is the readout's own output z*(j) (the first ``n_feedback``
columns; later columns are readout-only). All random draws come from one
``numpy.random.Generator`` seeded by ``seed``.

* :func:`esn_emulation` / :func:`esn_pattern`: the emulation task of Table 5.2 and the
  pattern-generation tasks (Eqs. 5.18-5.20) with the splits of
  :func:`~.experiments.run_emulation` / :func:`~.experiments.run_pattern`.
* :func:`compare_with_origami`: runs the origami experiment, then the ESN with the same
  number of readout states on the same targets, and reports both MSEs.

This ESN has hand-picked settings and is not the field's reference: the comparison that
README and the lab log (docs/lab-log.md) report is :mod:`.esn_reservoirpy` (ReservoirPy, extra ``esn``) tuned
by :mod:`.esn_search` (CMA-ES). ReservoirPy expresses everything used here; this numpy
version stays as the dependency-free fallback of the core install, for the emulation rows
of ``benchmarks/esn_numpy_baseline.py`` and as the independent check of the ReservoirPy
wrapper in the tests (same weights, same predictions).
"""

from __future__ import annotations

import math
import time

import numpy as np

from origami_mj.simulation.simulator import DivergenceError
from origami_mj.validation import check_real

from .readout import LinearReadout, combined_mse, mse, test_scores, washout_split
from .reservoir import ClosedLoopResult, TrainResult
from .tasks import PATTERN_TASKS, emulation_targets, pattern_target, sample_times

__all__ = ["EchoStateNetwork", "compare_with_origami", "esn_emulation", "esn_pattern"]

EMULATION_NAMES = ("2nd_order", "10th_order", "volterra")


class EchoStateNetwork:
    """A seeded leaky ESN with optional output feedback.

    Args:
        n_reservoir: number of neurons = readout states (match the origami's sensors).
        n_inputs: input channels (0 or 1 for the tasks here).
        n_feedback: fed-back outputs (0 for emulation, 2 for the limit cycles).
        spectral_radius: of W (largest |eigenvalue|), > 0.
        leak_rate: a in (0, 1]; small a = slow dynamics (the limit cycles have periods of
            4-7 s = 400-700 samples of 10 ms).
        input_scaling, feedback_scaling, bias_scaling: half-widths of the uniform W_in,
            W_fb, b.
        density: fraction of non-zero entries of W, in (0, 1].
        seed: seeds every random draw (weights and the readout's training noise).
        ridge, noise: of the :class:`LinearReadout`.
        sample_period: s per update (the origami reservoir's 10 ms).
    """

    def __init__(self, n_reservoir: int, n_inputs: int = 1, n_feedback: int = 0,
                 spectral_radius: float = 0.9, leak_rate: float = 1.0,
                 input_scaling: float = 1.0, feedback_scaling: float = 0.5,
                 bias_scaling: float = 0.2, density: float = 0.2, seed: int = 0,
                 ridge: float = 1e-8, noise: float = 1e-4, sample_period: float = 0.01):
        if int(n_reservoir) != n_reservoir or n_reservoir < 1:
            raise ValueError(f"n_reservoir={n_reservoir!r} is invalid: must be an integer >= 1")
        for name, v in (("n_inputs", n_inputs), ("n_feedback", n_feedback)):
            if int(v) != v or v < 0:
                raise ValueError(f"{name}={v!r} is invalid: must be an integer >= 0")
        check_real("spectral_radius", spectral_radius, 0, math.inf, lo_open=True)
        check_real("leak_rate", leak_rate, 0, 1, lo_open=True)
        check_real("density", density, 0, 1, lo_open=True)
        check_real("sample_period", sample_period, 0, math.inf, lo_open=True)
        for name, v in (("input_scaling", input_scaling), ("feedback_scaling", feedback_scaling),
                        ("bias_scaling", bias_scaling)):
            check_real(name, v, 0, math.inf)
        n = int(n_reservoir)
        self.n_reservoir, self.n_inputs, self.n_feedback = n, int(n_inputs), int(n_feedback)
        self.leak_rate = float(leak_rate)
        self.spectral_radius = float(spectral_radius)
        self.seed = int(seed)
        self.ridge, self.noise = float(ridge), float(noise)
        self.sample_period = float(sample_period)
        rng = np.random.default_rng(self.seed)
        W = rng.standard_normal((n, n)) * (rng.random((n, n)) < density)
        rho = float(np.max(np.abs(np.linalg.eigvals(W)))) if n > 1 or W[0, 0] else 0.0
        if rho == 0.0:  # a (very) sparse draw with no cycle: fall back to a dense one
            W = rng.standard_normal((n, n))
            rho = float(np.max(np.abs(np.linalg.eigvals(W))))
        self.W = W * (self.spectral_radius / rho)
        self.W_in = rng.uniform(-input_scaling, input_scaling, (n, self.n_inputs))
        self.W_fb = rng.uniform(-feedback_scaling, feedback_scaling, (n, self.n_feedback))
        self.b = rng.uniform(-bias_scaling, bias_scaling, n)
        self._noise_rng = rng  # the readout noise continues the same stream
        self.readout: LinearReadout | None = None
        self.x_end: np.ndarray | None = None

    # -- dynamics ---------------------------------------------------------------------
    def _step(self, x, u, z):
        pre = self.W @ x + self.b
        if self.n_inputs:
            pre = pre + self.W_in @ u
        if self.n_feedback:
            pre = pre + self.W_fb @ z
        return (1 - self.leak_rate) * x + self.leak_rate * np.tanh(pre)

    def _input_samples(self, inputs, n, t0=0.0):
        if not self.n_inputs:
            return np.zeros((n, 0))
        if inputs is None:
            return np.zeros((n, self.n_inputs))
        if callable(inputs):
            u = np.asarray(inputs(t0 + np.arange(n) * self.sample_period), dtype=float)
        else:
            u = np.asarray(inputs, dtype=float)
        u = u.reshape(len(u), -1) if u.ndim else np.full((n, 1), float(u))
        if u.shape != (n, self.n_inputs):
            raise ValueError(f"inputs has shape {u.shape}: must be ({n}, {self.n_inputs})")
        if not np.all(np.isfinite(u)):
            raise ValueError("inputs must be finite")
        return u

    def teacher_forced(self, targets=None, inputs=None, n_samples: int | None = None):
        """States (T, N) from x(0) = 0, the feedback driven by the targets' first columns."""
        if targets is not None:
            targets = np.asarray(targets, dtype=float)
            targets = targets[:, None] if targets.ndim == 1 else targets
            if targets.shape[1] < self.n_feedback:
                raise ValueError(f"targets has {targets.shape[1]} columns: the ESN has "
                                 f"{self.n_feedback} fed-back outputs")
            n_samples = len(targets)
        elif self.n_feedback:
            raise ValueError("targets is required: the ESN has output feedback")
        if n_samples is None:
            if inputs is None or callable(inputs):
                raise ValueError("n_samples is required without targets or input samples")
            n_samples = len(np.asarray(inputs))
        u = self._input_samples(inputs, n_samples)
        X = np.empty((n_samples, self.n_reservoir))
        x = np.zeros(self.n_reservoir)
        for j in range(n_samples):
            X[j] = x
            z = targets[j, :self.n_feedback] if self.n_feedback else None
            x = self._step(x, u[j], z)
        self.x_end = x
        return X

    def train(self, targets, inputs=None, washout: float = 15.0, train: float | None = 51.0,
              states=None) -> TrainResult:
        """Teacher forcing + readout fit, with the origami reservoir's split (seconds)."""
        targets = np.asarray(targets, dtype=float)
        targets = targets[:, None] if targets.ndim == 1 else targets
        if states is None:
            states = self.teacher_forced(targets, inputs)
        T = len(targets)
        tr, te = washout_split(T, self.sample_period, washout, train)
        readout = LinearReadout(ridge=self.ridge, noise=self.noise, rng=self._noise_rng)
        readout.fit(states[tr], targets[tr])
        self.readout = readout
        out = readout.predict(states)
        mse_te, nmse_te, comb = test_scores(targets, out, te)
        return TrainResult(time=np.arange(T) * self.sample_period, states=states,
                           targets=targets, outputs=out, train=tr, test=te,
                           mse_train=mse(targets[tr], out[tr]), mse_test=mse_te,
                           nmse_test=nmse_te, mse_test_combined=comb, readout=readout)

    def closed_loop(self, seconds: float, inputs=None, from_rest: bool = False,
                    max_output: float = 1e3) -> ClosedLoopResult:
        """Feed z* back every sample, continuing from the end of training (or from x = 0).

        ``inputs`` (function of time) has its time counted from the start of this run.
        Raises :class:`DivergenceError` when an output leaves |z| <= ``max_output``.
        """
        if self.readout is None:
            raise RuntimeError("the ESN is not trained: call train() first")
        check_real("seconds", seconds, 0, math.inf, lo_open=True)
        n = int(round(seconds / self.sample_period))
        u = self._input_samples(inputs, n)
        W = self.readout.weights
        x = np.zeros(self.n_reservoir) if from_rest or self.x_end is None else self.x_end.copy()
        outs = np.empty((n, W.shape[1]))
        states = np.empty((n, self.n_reservoir))
        for j in range(n):
            states[j] = x
            z = W[0] + x @ W[1:]
            if not (np.all(np.isfinite(z)) and np.all(np.abs(z) <= max_output)):
                raise DivergenceError(f"ESN closed loop diverged at sample {j}: output "
                                      f"{z.tolist()} left |z| <= {max_output:g}",
                                      j * self.sample_period, None)
            outs[j] = z
            x = self._step(x, u[j], z[:self.n_feedback])
        self.x_end = x
        return ClosedLoopResult(time=np.arange(n) * self.sample_period, outputs=outs,
                                states=states)


# -- the tasks ------------------------------------------------------------------------------
EMULATION_ESN = dict(spectral_radius=0.9, leak_rate=1.0, input_scaling=2.0, bias_scaling=0.2)
PATTERN_ESN = dict(spectral_radius=0.9, leak_rate=0.1, feedback_scaling=0.5,
                   bias_scaling=0.2, noise=1e-3)


def esn_emulation(n_reservoir: int, seconds: float = 100.0, seed: int = 0,
                  washout: float | None = None, train: float | None = None,
                  **esn_kwargs) -> dict:
    """The emulation task (Table 5.2) on an ESN; split as :func:`run_emulation`'s."""
    t0 = time.perf_counter()
    kw = {**EMULATION_ESN, **esn_kwargs}
    esn = EchoStateNetwork(n_reservoir, n_inputs=1, n_feedback=0, seed=seed, **kw)
    t = sample_times(seconds, esn.sample_period)
    u, Z = emulation_targets(t)
    washout = 0.5 * seconds if washout is None else washout
    train = 0.45 * seconds if train is None else train
    tr = esn.train(Z, inputs=u, washout=washout, train=train)
    res = {name: {"mse_test": float(tr.mse_test[i]), "nmse_test": float(tr.nmse_test[i])}
           for i, name in enumerate(EMULATION_NAMES)}
    return {"model": "esn", "task": "emulation", "n_reservoir": int(n_reservoir),
            "seed": seed, "seconds": seconds, "washout_s": washout, "train_s": train,
            "results": res, "mse_test_combined": tr.mse_test_combined,
            "esn": {k: v for k, v in kw.items()}, "wall_seconds": time.perf_counter() - t0,
            "_series": {"time": t, "targets": Z, "outputs": tr.outputs, "test": tr.test}}


def esn_pattern(name: str, n_reservoir: int, seed: int = 0, train_seconds: float = 100.0,
                washout: float = 15.0, train: float = 51.0, closed_seconds: float = 100.0,
                **esn_kwargs) -> dict:
    """A pattern-generation task on an ESN with output feedback; ``mse`` as C.2's.

    Teacher forcing for ``train_seconds`` (fit on ``train`` s after ``washout``), closed
    loop continued from the end of training; MSE over its first 10 s against the ODE
    restarted from the first closed-loop output, combined over the outputs (2-norm).
    """
    if name not in PATTERN_TASKS:
        raise ValueError(f"name={name!r} is invalid: must be one of {PATTERN_TASKS}")
    t0 = time.perf_counter()
    kw = {**PATTERN_ESN, **esn_kwargs}
    esn = EchoStateNetwork(n_reservoir, n_inputs=0, n_feedback=2, seed=seed, **kw)
    dt = esn.sample_period
    t = sample_times(train_seconds, dt)
    z = pattern_target(name, t)
    tr = esn.train(z, washout=washout, train=train)
    out = {"model": "esn", "task": name, "n_reservoir": int(n_reservoir), "seed": seed,
           "train": tr.summary(), "mse": None, "mse_per_output": None, "diverged": None,
           "esn": dict(kw)}
    try:
        cl = esn.closed_loop(closed_seconds)
        tc = t[-1] + dt + cl.time
        ref = pattern_target(name, tc if name == "lissajous" else cl.time, x0=cl.outputs[0])
        m = min(len(tc), int(round(10.0 / dt)))
        out["mse_per_output"] = mse(ref[:m], cl.outputs[:m]).tolist()
        out["mse"] = combined_mse(ref[:m], cl.outputs[:m])
        out["_series"] = {"closed_time": tc, "closed_output": cl.outputs,
                          "closed_reference": ref}
    except DivergenceError as exc:
        out["diverged"] = str(exc)
    out["wall_seconds"] = time.perf_counter() - t0
    return out


def compare_with_origami(task: str = "emulation", pattern=None, seed: int = 0,
                         origami_kwargs: dict | None = None,
                         esn_kwargs: dict | None = None, **common) -> dict:
    """The origami reservoir and an ESN with as many readout states, on the same task.

    ``task``: 'emulation' (Table 5.2; ``common`` e.g. ``seconds``, ``washout``, ``train``)
    or a pattern task (``common`` e.g. ``train_seconds``, ``closed_seconds``). Returns
    {'task', 'n_states', 'origami': {...}, 'esn': {...}, 'mse': {'origami', 'esn'}} with,
    for emulation, the per-target test MSEs (tau = 0, no multiplexing on either side)
    and, for the pattern tasks, C.2's closed-loop MSE (None when a loop diverged).
    """
    from .experiments import public, run_emulation, run_pattern

    origami_kwargs = dict(origami_kwargs or {})
    esn_kwargs = dict(esn_kwargs or {})
    if task == "emulation":
        ori = run_emulation(pattern, seed=seed, taus=(0,), **common, **origami_kwargs)
        n = ori["sensors"]
        esn = esn_emulation(n, seed=seed, seconds=ori["seconds"], washout=ori["washout_s"],
                            train=ori["train_s"], **esn_kwargs)
        m_o = {k: v["mse_test"] for k, v in ori["results"]["tau=0"].items()
               if k in EMULATION_NAMES}
        m_e = {k: v["mse_test"] for k, v in esn["results"].items()}
    elif task in PATTERN_TASKS:
        ori = run_pattern(task, pattern, seed=seed, rest_seconds=0, **common, **origami_kwargs)
        n = ori["sensors"]
        esn = esn_pattern(task, n, seed=seed, **common, **esn_kwargs)
        m_o, m_e = ori["mse"], esn["mse"]
    else:
        raise ValueError(f"task={task!r} is invalid: must be 'emulation' or one of "
                         f"{PATTERN_TASKS}")
    return {"task": task, "seed": seed, "n_states": int(n), "origami": public(ori),
            "esn": public(esn), "mse": {"origami": m_o, "esn": m_e}}
