"""The quadruped's gaits: the text's leg signals (Eqs. 5.21-5.23) in our leg order.

Legs are numbered 1 front-left, 2 front-right, 3 rear-left, 4 rear-right. Each gait is a
phase offset per leg (rad); :func:`gait_signals` gives the swing signals sin(2 pi f t +
offset) and :func:`lift_signals` the walking design's lift signals, a quarter period
ahead on the front legs and behind on the rear ones (``lift_phase``).
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["GAITS", "TEXT_LEG_ORDER", "expected_lags", "gait_signals", "lift_signals"]


TEXT_LEG_ORDER = (1, 3, 2, 4)
"""Which of our legs (1 FL, 2 FR, 3 RL, 4 RR) carries the text's x_1 .. x_4. The text does
not number its legs. Reading x_1..x_4 as front-left, rear-left, front-right, rear-right is
the one order in which Eq. 5.22 is a trot (diagonal pairs in phase) *and* Eq. 5.23 a bound
(front pair, then rear pair); Eq. 5.21 is then the lateral-sequence walk (FL, RL, FR, RR a
quarter cycle apart). Read as FL, FR, RL, RR (before 2026-12-17 here) Eq. 5.23 is a pace:
left pair against right pair, which yaws the walking robot ~40 deg in 20 s."""

_TEXT_OFFSETS = {
    "walk": (0.0, 1.5 * math.pi, math.pi, 0.5 * math.pi),   # Eq. 5.21
    "trot": (0.0, math.pi, math.pi, 0.0),                   # Eq. 5.22
    "bound": (0.0, math.pi, 0.0, math.pi),                  # Eq. 5.23
}
GAITS = {g: tuple(off[TEXT_LEG_ORDER.index(k)] for k in (1, 2, 3, 4))
         for g, off in _TEXT_OFFSETS.items()}
"""Phase offsets of our legs 1-4 (FL, FR, RL, RR) in Eqs. 5.21-5.23 (rad):
x_k = sin(2 pi f t + offset_k), the text's x_j mapped by :data:`TEXT_LEG_ORDER`."""


def gait_signals(gait: str, t, frequency: float = 1.0) -> np.ndarray:
    """(T, 4) leg signals of ``gait`` at times ``t`` (s)."""
    if gait not in GAITS:
        raise ValueError(f"gait={gait!r} is invalid: must be one of {tuple(GAITS)}")
    t = np.asarray(t, dtype=float)
    w = 2.0 * math.pi * frequency
    return np.column_stack([np.sin(w * t + p) for p in GAITS[gait]])


def lift_signals(gait: str, t, frequency: float = 1.0,
                 lift_phase: float = -0.5 * math.pi) -> np.ndarray:
    """(T, 4) lift-group signals of legs 1-4: each leg's swing signal shifted by
    ``-lift_phase`` (front legs 1, 2) or ``+lift_phase`` (rear legs 3, 4), rad. The shift
    flips front to back because the rear legs are the front legs mirrored in x: the same
    swing signal moves their feet the other way along x."""
    if gait not in GAITS:
        raise ValueError(f"gait={gait!r} is invalid: must be one of {tuple(GAITS)}")
    t = np.asarray(t, dtype=float)
    w = 2.0 * math.pi * frequency
    return np.column_stack([np.sin(w * t + p + (-1.0 if k < 2 else 1.0) * lift_phase)
                            for k, p in enumerate(GAITS[gait])])


def expected_lags(gait: str) -> np.ndarray:
    """Lags of legs 2-4 behind leg 1 in ``gait`` (rad in (-pi, pi], positive = trails)."""
    return np.angle(np.exp(-1j * np.array(GAITS[gait][1:])))
