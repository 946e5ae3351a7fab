"""Harmonic tools of the manipulator's teacher-signal design (:meth:`OrigamiManipulator.
design`): complex amplitudes of a response at a harmonic of the path frequency, the
synthesis of group signals from them, and the choice of the path's plane where the tip
moves most easily. Pure numpy, no simulation.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["coefficient", "detrend", "path_plane", "strongest", "synthesise"]


def strongest(H) -> np.ndarray:
    """The unit direction (3,) in which the complex response ``H`` (3, k) moves the tip
    farthest per unit signal."""
    return np.linalg.svd(np.column_stack([H.real, H.imag]))[0][:, 0]


def path_plane(trajectory: str, ident: dict) -> np.ndarray:
    """Rows e1, e2, normal of the path's plane, chosen where the tip moves most easily:
    a circle in the best-fitting plane of the response at f (its top two directions); a
    figure-eight with its 2f component (e2) along the response's strongest direction
    at 2f and its f component (e1) along the strongest at f orthogonal to that."""
    if trajectory == "circle":
        basis = np.linalg.svd(np.column_stack([ident[1].real, ident[1].imag]))[0].T
    else:
        e2 = strongest(ident[2])
        e1 = strongest(ident[1])
        e1 = e1 - (e1 @ e2) * e2
        e1 /= np.linalg.norm(e1)
        basis = np.array([e1, e2, np.cross(e1, e2)])
    # a sign convention (each row's largest component positive): deterministic planes
    basis = basis * np.sign(basis[np.arange(3), np.argmax(np.abs(basis), axis=1)])[:, None]
    if np.linalg.det(basis) < 0:
        basis[2] *= -1.0
    return basis


def synthesise(signals: dict, frequency: float, t) -> np.ndarray:
    """sum_h Re(U_h e^{i h w t}), (T, k)."""
    t = np.asarray(t, dtype=float)
    w = 2.0 * math.pi * frequency
    out = np.zeros((len(t), len(signals[0])))
    for h, u in signals.items():
        out += np.real(np.outer(np.exp(1j * h * w * t), u))
    return out


def coefficient(x, t, omega: float) -> np.ndarray:
    """Complex amplitude c of x(t) ~ Re(c e^{i omega t}) over whole periods, (d,)."""
    x = np.asarray(x, dtype=float)
    return 2.0 * (np.exp(-1j * omega * np.asarray(t)) @ x) / len(x)


def detrend(x) -> np.ndarray:
    """``x`` (T, d) less its least-squares line (the strip's slow gravity creep)."""
    x = np.asarray(x, dtype=float)
    s = np.arange(len(x), dtype=float)
    A = np.column_stack([np.ones_like(s), s])
    return x - A @ np.linalg.lstsq(A, x, rcond=None)[0]
