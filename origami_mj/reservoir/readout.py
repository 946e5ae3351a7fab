"""Linear readout of a physical reservoir (Eqs. 5.15-5.17), pure numpy.

Training (Section 5.2.2): the state matrix Phi (one row per sample, one column per sensor
crease) gets white noise of amplitude ``noise`` (uniform in [-noise, noise], as the
appendix's ``noise1 = -gamma + 2 gamma rand``; 1e-3 rad by default) from a seeded
``numpy.random.Generator``; the first ``washout`` rows are discarded; a column of ones is
prepended, Phi_bar = [1 Phi]; the readout weights are W_out = Phi_bar^+ Z (Eq. 5.15, the
Moore-Penrose pseudo-inverse) or, with ``ridge`` = lambda > 0, the ridge solution
W = argmin |Phi_bar W - Z|^2 + lambda |W_{1:}|^2 (the bias is not penalised). The output
is z* = Phi_bar W_out (Eq. 5.16).

Errors: :func:`mse` is Eq. 5.17 per output; with several outputs :func:`combined_mse`
takes the 2-norm over the individual MSEs, as Appendix C.2 does
(``MSE = sqrt(MSE1^2 + MSE2^2)``); :func:`nmse` divides each MSE by the target's variance.
"""

from __future__ import annotations

import numpy as np

__all__ = ["LinearReadout", "combined_mse", "mse", "multiplex", "nmse", "test_scores",
           "washout_split", "with_bias"]


def _as_2d(a, name: str) -> np.ndarray:
    a = np.asarray(a, dtype=float)
    if a.ndim == 1:
        a = a[:, None]
    if a.ndim != 2:
        raise ValueError(f"{name} has shape {a.shape}: must be (T,) or (T, k)")
    return a


def with_bias(states) -> np.ndarray:
    """Phi_bar = [1 Phi]: a column of ones before the states."""
    states = _as_2d(states, "states")
    return np.hstack([np.ones((len(states), 1)), states])


def multiplex(states, tau: int) -> np.ndarray:
    """Virtual nodes of Section 5.4.1: [Phi(j), Phi(j-1), ..., Phi(j-tau)] per row.

    ``tau = 0`` returns the states unchanged; rows before the first full window repeat
    the first state (discard them with the washout). Shape (T, N_s (tau + 1)).
    """
    states = _as_2d(states, "states")
    if int(tau) != tau or tau < 0:
        raise ValueError(f"tau={tau!r} is invalid: must be an integer >= 0")
    tau = int(tau)
    cols = [states]
    for d in range(1, tau + 1):
        shifted = np.empty_like(states)
        shifted[d:] = states[:-d] if d < len(states) else states[:0]
        shifted[:d] = states[0]
        cols.append(shifted)
    return np.hstack(cols)


def mse(target, output) -> np.ndarray:
    """Eq. 5.17 per output column: mean over samples of (z - z*)^2. Shape (k,)."""
    target, output = _as_2d(target, "target"), _as_2d(output, "output")
    if target.shape != output.shape:
        raise ValueError(f"target {target.shape} and output {output.shape} differ in shape")
    return np.mean((target - output) ** 2, axis=0)


def nmse(target, output) -> np.ndarray:
    """MSE per output divided by the target's variance (1 = no better than its mean)."""
    target = _as_2d(target, "target")
    var = np.var(target, axis=0)
    if np.any(var == 0):
        raise ValueError("target has a constant column: its NMSE is undefined")
    return mse(target, output) / var


def combined_mse(target, output) -> float:
    """One number for several outputs: the 2-norm over the individual MSEs (C.2)."""
    return float(np.linalg.norm(mse(target, output)))


def washout_split(n_samples: int, sample_period: float, washout: float,
                  train: float | None) -> tuple[slice, slice]:
    """(fit, test) row slices of a teacher-forced run: ``washout`` s discarded, the next
    ``train`` s fitted (None: all the rest, nothing held out), the remainder tested."""
    n_wash = int(round(washout / sample_period))
    n_train = n_samples - n_wash if train is None else int(round(train / sample_period))
    if n_wash < 0 or n_train <= 0 or n_wash + n_train > n_samples:
        raise ValueError(f"washout={washout!r} s and train={train!r} s do not fit in "
                         f"{n_samples * sample_period:g} s of samples")
    return slice(n_wash, n_wash + n_train), slice(n_wash + n_train, n_samples)


def test_scores(target, output, test: slice) -> tuple[np.ndarray, np.ndarray, float]:
    """(MSE, NMSE per output, combined MSE) on the ``test`` rows; NaN when it is empty."""
    target, output = _as_2d(target, "target"), _as_2d(output, "output")
    if test.stop <= test.start:
        nan = np.full(target.shape[1], np.nan)
        return nan, nan.copy(), float("nan")
    t, o = target[test], output[test]
    return mse(t, o), nmse(t, o), combined_mse(t, o)


class LinearReadout:
    """Linear readout with bias, W_out = [1 Phi]^+ Z (Eq. 5.15) or ridge regression.

    Args:
        ridge: lambda >= 0. 0 uses the pseudo-inverse (``numpy.linalg.pinv``) of Eq. 5.15;
            > 0 solves the ridge normal equations on centred data (bias unpenalised).
        noise: amplitude of the uniform white noise added to the training states, rad
            (1e-3 in the dissertation; 0 switches it off).
        washout: leading samples discarded before fitting.
        rng: a ``numpy.random.Generator`` or a seed for the noise (default seed 0, so a
            fit is reproducible unless told otherwise).
    Attributes after :meth:`fit`: ``weights`` (1 + N_s, k), row 0 the bias W_out,0.
    """

    def __init__(self, ridge: float = 0.0, noise: float = 1e-3, washout: int = 0,
                 rng: np.random.Generator | int | None = 0):
        if not np.isfinite(ridge) or ridge < 0:
            raise ValueError(f"ridge={ridge!r} is invalid: must be >= 0 and finite")
        if not np.isfinite(noise) or noise < 0:
            raise ValueError(f"noise={noise!r} is invalid: must be >= 0 and finite")
        if int(washout) != washout or washout < 0:
            raise ValueError(f"washout={washout!r} is invalid: must be an integer >= 0")
        self.ridge = float(ridge)
        self.noise = float(noise)
        self.washout = int(washout)
        self.rng = rng if isinstance(rng, np.random.Generator) else np.random.default_rng(rng)
        self.weights: np.ndarray | None = None

    @property
    def bias(self) -> np.ndarray:
        """The fitted bias row of the readout, one per output."""
        self._require_fit()
        return self.weights[0]

    @property
    def n_outputs(self) -> int:
        """Number of outputs of the fitted readout."""
        self._require_fit()
        return self.weights.shape[1]

    def noisy(self, states) -> np.ndarray:
        """The states with this readout's training noise added (draws from ``rng``)."""
        states = _as_2d(states, "states")
        if self.noise == 0:
            return states.copy()
        return states + self.rng.uniform(-self.noise, self.noise, size=states.shape)

    def fit(self, states, targets) -> LinearReadout:
        """Fit W_out on rows ``washout:`` of (states + noise, targets)."""
        states = _as_2d(states, "states")
        targets = _as_2d(targets, "targets")
        if len(states) != len(targets):
            raise ValueError(f"states has {len(states)} rows and targets {len(targets)}: "
                             "they must match")
        if self.washout >= len(states):
            raise ValueError(f"washout={self.washout} leaves no samples of {len(states)}")
        if not (np.all(np.isfinite(states)) and np.all(np.isfinite(targets))):
            raise ValueError("states and targets must be finite")
        x = self.noisy(states)[self.washout:]
        z = targets[self.washout:]
        if self.ridge == 0:
            self.weights = np.linalg.pinv(with_bias(x)) @ z
        else:
            xm, zm = x.mean(axis=0), z.mean(axis=0)
            xc, zc = x - xm, z - zm
            gram = xc.T @ xc + self.ridge * np.eye(x.shape[1])
            w = np.linalg.solve(gram, xc.T @ zc)
            self.weights = np.vstack([zm - xm @ w, w])
        return self

    def predict(self, states) -> np.ndarray:
        """z* = [1 Phi] W_out (Eq. 5.16), shape (T, k)."""
        self._require_fit()
        states = _as_2d(states, "states")
        if states.shape[1] + 1 != self.weights.shape[0]:
            raise ValueError(f"states has {states.shape[1]} columns: the readout was fitted "
                             f"on {self.weights.shape[0] - 1}")
        return self.weights[0] + states @ self.weights[1:]

    def _require_fit(self):
        if self.weights is None:
            raise RuntimeError("the readout is not fitted yet: call fit() first")
