"""What a reservoir's training and closed loop return (SI units, angles in rad)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .readout import LinearReadout

__all__ = ["ClosedLoopResult", "TrainResult"]


@dataclass
class TrainResult:
    """Teacher-forced training of a readout (SI units, angles in rad)."""

    time: np.ndarray            # (T,) s, sample times
    states: np.ndarray          # (T, N_s) sensor crease angles, noise-free
    targets: np.ndarray         # (T, k)
    outputs: np.ndarray         # (T, k) readout on the noise-free states
    train: slice                # rows used for the fit
    test: slice                 # rows held out
    mse_train: np.ndarray       # (k,)
    mse_test: np.ndarray        # (k,)
    nmse_test: np.ndarray       # (k,)
    mse_test_combined: float    # 2-norm over the outputs' test MSEs
    readout: LinearReadout = field(repr=False)

    def summary(self) -> dict:
        """The MSEs and sample counts as a JSON-ready dict."""
        return {"mse_train": self.mse_train.tolist(), "mse_test": self.mse_test.tolist(),
                "nmse_test": self.nmse_test.tolist(),
                "mse_test_combined": self.mse_test_combined,
                "n_train": int(self.train.stop - self.train.start),
                "n_test": int(self.test.stop - self.test.start)}


@dataclass
class ClosedLoopResult:
    """A closed-loop run: the readout's outputs fed back every sample period."""

    time: np.ndarray     # (T,) s, sample instants
    outputs: np.ndarray  # (T, k) z*(t_j)
    states: np.ndarray   # (T, N_s) crease angles at t_j
