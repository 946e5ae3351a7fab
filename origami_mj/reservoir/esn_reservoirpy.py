"""The field's reference echo-state network (ReservoirPy) under this project's protocol.

ReservoirPy (Trouvain et al. 2020, ``pip install origami_mj[esn]``) builds the network:
``reservoirpy.nodes.Reservoir`` (leaky tanh units, a sparse normal W scaled to the spectral
radius, Bernoulli +-1 input weights, its defaults rc_connectivity = input_connectivity =
0.1) and ``reservoirpy.nodes.Ridge`` (the readout, with bias). Output feedback is
ReservoirPy 0.4's: the fed-back outputs are extra input columns of the reservoir, so W_in
spans [u, z] and the feedback scaling is the input scaling of the z columns. The closed
loop is ``reservoirpy.ESN(feedback=True)`` run autoregressively.

What is not ReservoirPy's, and why (the protocol of :mod:`.esn` and
:func:`~.experiments.run_pattern`, so the numbers compare with the origami's):

* Training-state noise: ReservoirPy 0.4 has no state-noise option, so teacher forcing runs
  ``Reservoir.run`` on the teacher series [u(j), z(j)], the project's uniform noise of
  amplitude ``noise`` (1e-3, as the origami's crease angles get) is added to the states
  from a seeded ``numpy.random.Generator``, and ``Ridge.fit`` is called on the fit rows.
* Sample alignment: row j of the state matrix is x(j) with x(0) = 0 (depends on u, z up
  to j - 1, as the crease angles at t_j do and as :class:`~.esn.EchoStateNetwork`);
  ReservoirPy's ``Model.fit`` would feed z delayed by one step and u undelayed instead.
* The bias: ``bias_scaling`` draws the reservoir bias uniform in [-s, s] (ReservoirPy's
  default bias is 0). The pattern tasks have no external input, so their "input scaling"
  is this bias (a constant input of 1 with its own weights).

With the same W, W_in, W_fb, bias, leak and ridge and no noise it gives the numpy ESN's
states and predictions (tests/test_reservoir_esn_reservoirpy.py).
"""

from __future__ import annotations

import functools
import math
import time

import numpy as np

from origami_mj.simulation.simulator import DivergenceError
from origami_mj.validation import check_real

from .readout import combined_mse, mse, test_scores, washout_split
from .tasks import PATTERN_TASKS, modulation_epsilon, pattern_target, quadratic_limit_cycle
from .tasks import sample_times

__all__ = ["ESN_TASKS", "ReservoirPyESN", "UNTUNED", "rpy_pattern", "require_reservoirpy"]

ESN_TASKS = PATTERN_TASKS + ("modulation",)
# the numpy baseline's hand-picked settings (esn.PATTERN_ESN, EchoStateNetwork's ridge)
UNTUNED = dict(spectral_radius=0.9, leak_rate=0.1, feedback_scaling=0.5, bias_scaling=0.2,
               input_scaling=1.0, ridge=1e-8)


def require_reservoirpy():
    """Import ReservoirPy or raise ImportError naming the extra to install."""
    try:
        import reservoirpy
    except ImportError as exc:  # pragma: no cover - depends on the environment
        raise ImportError("ReservoirPy is not installed: pip install 'origami_mj[esn]'") from exc
    return reservoirpy


class ReservoirPyESN:
    """A seeded ReservoirPy ESN trained and run in closed loop as the origami reservoir.

    Args:
        n_reservoir: units = readout states (112, the 9x9 sheet's sensor creases).
        n_inputs: external inputs (0 for the limit cycles, 1 for the modulation's epsilon).
        n_feedback: fed-back outputs (2).
        spectral_radius: of W, > 0. leak_rate: in (0, 1].
        input_scaling, feedback_scaling, bias_scaling: >= 0, the scalings of W_in's input
            and feedback columns and of the bias.
        ridge: Ridge's lambda >= 0 (solver 'svd', so 0 is the pseudo-inverse).
        noise: uniform training-state noise amplitude (the text's 1e-3).
        rc_connectivity, input_connectivity: densities of W and W_in, in (0, 1].
        seed: seeds ReservoirPy's weights and the training noise.
        sample_period: s per update (10 ms, as the origami's).
        W, Win, bias: explicit weights (ReservoirPy then ignores the scalings), e.g. to
            compare with :class:`~.esn.EchoStateNetwork`.
    """

    def __init__(self, n_reservoir: int = 112, n_inputs: int = 0, n_feedback: int = 2,
                 spectral_radius: float = 0.9, leak_rate: float = 0.1,
                 input_scaling: float = 1.0, feedback_scaling: float = 0.5,
                 bias_scaling: float = 0.2, ridge: float = 1e-8, noise: float = 1e-3,
                 rc_connectivity: float = 0.1, input_connectivity: float = 0.1,
                 seed: int = 0, sample_period: float = 0.01, W=None, Win=None, bias=None):
        require_reservoirpy()
        from reservoirpy.mat_gen import bernoulli, normal, uniform
        from reservoirpy.nodes import Reservoir, Ridge

        if int(n_reservoir) != n_reservoir or n_reservoir < 1:
            raise ValueError(f"n_reservoir={n_reservoir!r} is invalid: must be an integer >= 1")
        for name, v in (("n_inputs", n_inputs), ("n_feedback", n_feedback)):
            if int(v) != v or v < 0:
                raise ValueError(f"{name}={v!r} is invalid: must be an integer >= 0")
        if n_inputs + n_feedback < 1:
            raise ValueError("n_inputs + n_feedback must be >= 1: the reservoir needs an input")
        check_real("spectral_radius", spectral_radius, 0, math.inf, lo_open=True)
        check_real("leak_rate", leak_rate, 0, 1, lo_open=True)
        check_real("sample_period", sample_period, 0, math.inf, lo_open=True)
        for name, v in (("rc_connectivity", rc_connectivity),
                        ("input_connectivity", input_connectivity)):
            check_real(name, v, 0, 1, lo_open=True)
        for name, v in (("input_scaling", input_scaling), ("feedback_scaling", feedback_scaling),
                        ("bias_scaling", bias_scaling), ("ridge", ridge), ("noise", noise)):
            check_real(name, v, 0, math.inf)
        self.n_reservoir, self.n_inputs, self.n_feedback = int(n_reservoir), int(n_inputs), \
            int(n_feedback)
        self.sample_period, self.noise, self.seed = float(sample_period), float(noise), int(seed)
        scaling = np.r_[np.full(self.n_inputs, float(input_scaling)),
                        np.full(self.n_feedback, float(feedback_scaling))]
        if bias is None:
            bias = functools.partial(uniform, low=-float(bias_scaling), high=float(bias_scaling))
        # the weights' seed and the noise's stream are separate children of one seed
        w_seed, noise_seed = np.random.SeedSequence(self.seed).spawn(2)
        self.reservoir = Reservoir(
            self.n_reservoir, lr=float(leak_rate), sr=float(spectral_radius),
            input_scaling=scaling, rc_connectivity=float(rc_connectivity),
            input_connectivity=float(input_connectivity),
            W=normal if W is None else np.asarray(W, dtype=float),  # ReservoirPy's defaults
            Win=bernoulli if Win is None else np.asarray(Win, dtype=float),
            bias=bias, input_dim=self.n_inputs + self.n_feedback,
            seed=np.random.default_rng(w_seed))
        self.readout = Ridge(ridge=float(ridge), solver="svd", name="readout")
        self._noise_rng = np.random.default_rng(noise_seed)
        self._last_target = None
        self.trained = False

    # -- the weights, as ReservoirPy drew them ------------------------------------------------
    def weights(self) -> dict:
        """{'W', 'W_in', 'W_fb', 'b'} as dense arrays (draws them on first use)."""
        self._initialize()
        W, Win = np.array(self.reservoir.W), np.array(self.reservoir.Win)
        b = np.broadcast_to(np.asarray(self.reservoir.bias, dtype=float).ravel(),
                            (self.n_reservoir,)).copy()
        return {"W": W, "W_in": Win[:, :self.n_inputs], "W_fb": Win[:, self.n_inputs:], "b": b}

    def _initialize(self):
        if not self.reservoir.initialized:
            self.reservoir.initialize(np.zeros(self.n_inputs + self.n_feedback))
            # the same values, dense: scipy.sparse's per-step overhead is ~10x a 112x112
            # numpy product, and the step runs 10^4 times per evaluation
            for name in ("W", "Win"):
                m = getattr(self.reservoir, name)
                if hasattr(m, "toarray"):
                    setattr(self.reservoir, name, m.toarray())

    def _inputs(self, inputs, n, t0=0.0):
        if not self.n_inputs:
            return np.zeros((n, 0))
        if inputs is None:
            raise ValueError("inputs is required: the ESN has external inputs")
        u = np.asarray(inputs(t0 + np.arange(n) * self.sample_period) if callable(inputs)
                       else inputs, dtype=float).reshape(n, -1)
        if u.shape != (n, self.n_inputs) or not np.all(np.isfinite(u)):
            raise ValueError(f"inputs has shape {u.shape} or non-finite values: must be finite, "
                             f"({n}, {self.n_inputs})")
        return u

    # -- training and closed loop ----------------------------------------------------------
    def teacher_forced(self, targets, inputs=None) -> np.ndarray:
        """States (T, N): row j is x(j), x(0) = 0, after [u, z] up to sample j - 1."""
        targets = np.asarray(targets, dtype=float).reshape(len(targets), -1)
        if targets.shape[1] < self.n_feedback:
            raise ValueError(f"targets has {targets.shape[1]} columns: the ESN has "
                             f"{self.n_feedback} fed-back outputs")
        u = self._inputs(inputs, len(targets))
        self._initialize()
        self.reservoir.reset()
        series = np.hstack([u, targets[:, :self.n_feedback]])
        S = self.reservoir.run(series)  # S[j] = x(j + 1); the reservoir keeps x(T)
        self._last_target = targets[-1, :self.n_feedback].copy()
        return np.vstack([np.zeros((1, self.n_reservoir)), S[:-1]])

    def train(self, targets, inputs=None, washout: float = 15.0,
              train: float | None = 51.0) -> dict:
        """Teacher forcing, the training noise, Ridge.fit on the split's fit rows (s).

        Returns {'states', 'outputs', 'train', 'test', 'mse_test', 'mse_test_combined'}.
        """
        targets = np.asarray(targets, dtype=float).reshape(len(targets), -1)
        states = self.teacher_forced(targets, inputs)
        tr, te = washout_split(len(targets), self.sample_period, washout, train)
        noisy = states[tr] + self._noise_rng.uniform(-self.noise, self.noise,
                                                     states[tr].shape) if self.noise else states[tr]
        self.readout.fit(noisy, targets[tr])
        self.trained = True
        out = self.readout.run(states)
        mse_te, _, comb = test_scores(targets, out, te)
        return {"states": states, "outputs": out, "train": tr, "test": te,
                "mse_test": mse_te, "mse_test_combined": comb}

    def closed_loop(self, seconds: float, inputs=None, max_output: float = 1e3) -> np.ndarray:
        """Outputs (n, k) of ``seconds`` of closed loop continued from the end of training.

        Output 0 is the readout of x(T); ReservoirPy's ESN with feedback then runs the rest
        (the fed-back output enters the reservoir one step later). ``inputs`` (a function of
        time) counts its time from the start of this run. Raises :class:`DivergenceError`
        when an output leaves |z| <= ``max_output``.
        """
        from reservoirpy import ESN

        if not self.trained:
            raise RuntimeError("the ESN is not trained: call train() first")
        check_real("seconds", seconds, 0, math.inf, lo_open=True)
        n = int(round(seconds / self.sample_period))
        u = self._inputs(inputs, n)
        z0 = self.readout.run(self.reservoir.state["out"][None])[0]
        model = ESN(reservoir=self.reservoir, readout=self.readout, feedback=True)
        model.initialize(u[:1])
        edge = next(iter(model.feedback_buffers))
        model.feedback_buffers[edge] = z0[None, :self.n_feedback].copy()
        rest = model.run(u[:-1]) if self.n_inputs else model.run(iters=n - 1)
        outs = np.vstack([z0[None], np.asarray(rest).reshape(n - 1, -1)])
        bad = ~np.all(np.isfinite(outs) & (np.abs(outs) <= max_output), axis=1)
        if bad.any():
            j = int(np.argmax(bad))
            raise DivergenceError(f"ReservoirPy ESN closed loop diverged at sample {j}: output "
                                  f"{outs[j].tolist()} left |z| <= {max_output:g}",
                                  j * self.sample_period, None)
        return outs


def _modulation_input(tt):
    return 0.5 * np.asarray(modulation_epsilon(tt), dtype=float)  # C.2's xin = 0.5 eps


@functools.lru_cache(maxsize=8)
def _teacher(task: str, seconds: float, dt: float) -> np.ndarray:
    # the same target for every evaluation of a search: integrate it once (read-only)
    t = sample_times(seconds, dt)
    z = (quadratic_limit_cycle(t, epsilon=modulation_epsilon) if task == "modulation"
         else pattern_target(task, t))
    z.setflags(write=False)
    return z


def rpy_pattern(task: str, n_reservoir: int = 112, seed: int = 0, train_seconds=None,
                washout=None, train="default", closed_seconds: float = 20.0,
                mse_seconds: float = 10.0, **esn_kwargs) -> dict:
    """A pattern task on a ReservoirPy ESN under the origami's protocol; ``mse`` as C.2's.

    'quadratic', 'vanderpol', 'lissajous': 100 s teacher forcing, 15 s washout, 51 s fit;
    'modulation': C.2's 500 s, 30 s washout, fit up to 2/3 of the run, the input
    u = 0.5 epsilon(t) (:func:`~.tasks.modulation_epsilon`) still running in the closed loop.
    Closed loop continued from the end of training for ``closed_seconds`` (the design
    studies' 20 s); ``mse``: Eq. 5.17 over its first ``mse_seconds`` against the ODE
    restarted from the first closed-loop output (the Lissajous curve in absolute time),
    the 2-norm over the two outputs; None with ``diverged`` set when the loop diverged.
    """
    if task not in ESN_TASKS:
        raise ValueError(f"task={task!r} is invalid: must be one of {ESN_TASKS}")
    t0 = time.perf_counter()
    mod = task == "modulation"
    train_seconds = (500.0 if mod else 100.0) if train_seconds is None else train_seconds
    washout = (30.0 if mod else 15.0) if washout is None else washout
    if train == "default":
        train = None if mod else 51.0
    if train is None:
        train = (2.0 / 3.0) * train_seconds - washout  # C.2's modulation fit
    esn = ReservoirPyESN(n_reservoir, n_inputs=1 if mod else 0, n_feedback=2, seed=seed,
                         **esn_kwargs)
    dt = esn.sample_period
    t = sample_times(train_seconds, dt)
    u = _modulation_input if mod else None
    z = _teacher(task, float(train_seconds), dt)
    fit = esn.train(z, inputs=u, washout=washout, train=train)
    out = {"model": "reservoirpy", "task": task, "n_reservoir": int(n_reservoir),
           "seed": int(seed), "mse_test_teacher_forced": fit["mse_test_combined"],
           "mse": None, "mse_per_output": None, "diverged": None}
    t_end = t[-1] + dt  # the first closed-loop output is z*(t_end)
    try:
        cl = esn.closed_loop(closed_seconds,
                             inputs=(lambda tt: u(tt + t_end)) if mod else None)
        m = min(len(cl), int(round(mse_seconds / dt)))
        tc = t_end + np.arange(m) * dt
        if mod:
            ref = quadratic_limit_cycle(tc - tc[0], x0=cl[0],
                                        epsilon=lambda tt: modulation_epsilon(tt + t_end))
        else:
            ref = pattern_target(task, tc if task == "lissajous" else tc - tc[0], x0=cl[0])
        out["mse_per_output"] = mse(ref[:m], cl[:m]).tolist()
        out["mse"] = combined_mse(ref[:m], cl[:m])
    except DivergenceError as exc:
        out["diverged"] = str(exc)
    out["wall_seconds"] = time.perf_counter() - t0
    return out
