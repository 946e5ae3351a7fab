"""The lattice's crease angles estimated from the reduced quadruped's state: a fitted linear map.

The reduced model (:mod:`~origami_mj.robots.quadruped.reduced_model`) has no crease
lattice, so its env cannot observe the 253 crease angles the lattice env does. What it
observes in their place is a linear estimate: features of the reduced state (the channels'
rest-angle commands u, the legs' joint positions and velocities, the body's height, roll and
pitch) times a matrix fitted by ridge regression on the lattice's own teacher-forced gaits,
sample by sample against the reduced model driven by the same signals
(``benchmarks/quadruped_reduced.py creases``, which reports its error on held-out gaits).
It is an estimate, not a measurement: a policy trained on it sees what the reduced model's
joints say the lattice's creases would be on the gaits it was fitted on.
"""

from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np

__all__ = ["CREASE_MAP_PATH", "CreaseMap", "fit_crease_map", "reduced_features"]

CREASE_MAP_PATH = os.path.join(os.path.dirname(os.path.abspath(__file__)), "reduced_creases.npz")

FEATURES = (["bias"] + [f"u{c}" for c in range(8)]
            + [f"{j}{k}" for k in range(1, 5) for j in ("hip", "knee")]
            + ["body_z", "body_qx", "body_qy"]
            + [f"{j}{k}_rate" for k in range(1, 5) for j in ("hip", "knee")])
"""The features' names: a constant, the 8 channels' rest-angle offsets (rad), the legs'
joints (rad, m), the body's height (m) and the x, y of its quaternion (half the roll and
pitch, rad), the joints' rates (rad/s, m/s)."""

#: feature scales (so one ridge weight fits rad, mm and mm/s alike)
_SCALE = np.array([1.0] + [1.0] * 8 + [0.1, 1e-3] * 4 + [1e-3, 0.01, 0.01] + [1.0, 0.01] * 4)


def reduced_features(qpos, qvel, u) -> np.ndarray:
    """(T, 28) features of the reduced states (``qpos`` (T, 15), ``qvel`` (T, 14)) and the
    commands ``u`` (T, 8) in force, in :data:`FEATURES`' order, scaled to O(1)."""
    qpos = np.atleast_2d(qpos)
    qvel = np.atleast_2d(qvel)
    u = np.atleast_2d(u)
    T = len(qpos)
    f = np.concatenate([np.ones((T, 1)), u, qpos[:, 7:15], qpos[:, 2:3], qpos[:, 4:6],
                        qvel[:, 6:14]], axis=1)
    return f / _SCALE


def fit_crease_map(features, angles, ridge: float = 1e-3) -> np.ndarray:
    """(F, N) ridge least-squares coefficients from ``features`` (T, F) to the crease
    angle changes ``angles`` (T, N), rad; the constant is not penalised."""
    X = np.asarray(features, dtype=float)
    Y = np.asarray(angles, dtype=float)
    P = ridge * len(X) * np.eye(X.shape[1])
    P[0, 0] = 0.0
    return np.linalg.solve(X.T @ X + P, X.T @ Y)


@dataclass(frozen=True)
class CreaseMap:
    """Fitted coefficients (F, N) and what they were fitted on."""

    coef: np.ndarray
    info: dict

    @classmethod
    def load(cls, path: str = CREASE_MAP_PATH) -> "CreaseMap":
        """The fitted map saved at ``path`` (default: the one shipped with the package)."""
        if not os.path.exists(path):
            raise FileNotFoundError(f"no crease map at {path}: fit it with "
                                    "`benchmarks/quadruped_reduced.py creases`")
        with np.load(path, allow_pickle=False) as d:
            info = {k: d[k].tolist() for k in d.files if k != "coef"}
            return cls(np.array(d["coef"]), info)

    @property
    def n_creases(self) -> int:
        """How many crease angles the map estimates (the lattice env's 253)."""
        return self.coef.shape[1]

    def predict(self, features) -> np.ndarray:
        """(T, N) estimated crease-angle changes from their rest angles, rad."""
        return np.atleast_2d(features) @ self.coef
