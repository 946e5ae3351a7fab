"""The feedback weights of a reservoir's crease groups (Appendix C.2's rule) and the check
of a crease-stiffness range.

A feedback crease's rest angle is phi0 + W_fb tanh(z) (Eq. 5.12-5.13); W_fb is chosen
so that the group's creases stay clear of the flat state's 0 / 2 pi by a margin at the
target signal's extremes.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["check_stiffness_range", "feedback_weight"]

TWO_PI = 2.0 * math.pi


def feedback_weight(rest_angles, z_range=None, margin: float = 0.2,
                    keep_in_range: bool = False, margin_name: str = "margin") -> float:
    """One feedback weight W_fb (rad, > 0) for a group of creases with these rest angles.

    Appendix C.2's rule, given the target's range (zmin, zmax): a crease whose rest angle
    phi0 is above pi gets w = (2 pi - margin - phi0) / tanh(zmax) (it reaches 2 pi - margin
    at z = zmax), one below pi gets w = (margin - phi0) / tanh(zmin), and the group uses
    the mean. The mean keeps the *average* crease within [margin, 2 pi - margin] over the
    target's range; creases whose phi0 is nearer 0 or 2 pi than average go further (on the
    9x9 baseline sheet at 60 deg, to about -0.06 rad and 2 pi + 0.08 rad at the target's
    extremes). The lattice plugin measures unwrapped crease angles, so a rest angle just
    past 0 or 2 pi is a strong push to fold flat, not a discontinuity.

    ``keep_in_range=True`` caps the weight at min over the group of
    min(phi0, 2 pi - phi0) - margin, so every rest angle phi0 + W tanh(z) stays within
    [margin, 2 pi - margin] for every z. That is not C.2's rule, and it costs the closed
    loop: on the baseline sheet it cuts the weight from ~1.5 to 0.86 rad and raises the
    quadratic limit cycle's MSE about 5x (docs/lab-log.md). Without ``z_range`` the cap is
    returned either way. The weight is always below pi (Scene's limit on |W|).
    ``margin_name`` is the name a bad margin is reported under (the caller's argument).
    """
    phi0 = np.asarray(rest_angles, dtype=float).ravel()
    if phi0.size == 0:
        raise ValueError("rest_angles is empty: a feedback group needs creases")
    if not np.all((phi0 > 0) & (phi0 < TWO_PI)):
        raise ValueError("rest_angles is invalid: must lie in (0, 2 pi)")
    if not np.isfinite(margin) or margin < 0:
        raise ValueError(f"{margin_name}={margin!r} is invalid: must be >= 0 and finite")
    cap = float(np.min(np.minimum(phi0, TWO_PI - phi0)) - margin)
    cap = min(cap, math.pi - 1e-9)  # Scene's |W| < pi
    if cap <= 0:
        raise ValueError(f"{margin_name}={margin!r} is invalid: must be below "
                         f"{float(np.min(np.minimum(phi0, TWO_PI - phi0))):.4g} rad, the "
                         "group's least clearance from 0 or 2 pi (no positive weight keeps "
                         "it in range)")
    if z_range is None:
        return cap
    zmin, zmax = (float(v) for v in z_range)
    if not (np.isfinite(zmin) and np.isfinite(zmax)) or zmin >= zmax:
        raise ValueError(f"z_range={z_range!r} is invalid: must be finite (zmin, zmax), zmin < zmax")
    w = []
    for p in phi0:
        if p > math.pi and zmax > 0:
            w.append((TWO_PI - margin - p) / math.tanh(zmax))
        elif p < math.pi and zmin < 0:
            w.append((margin - p) / math.tanh(zmin))
    if not w:
        return cap
    return float(min(np.mean(w), cap if keep_in_range else math.pi - 1e-9))


def check_stiffness_range(k_range) -> tuple[float, float]:
    """``crease_k_range`` as (lo, hi) floats with 0 < lo <= hi (appendix units), or a
    ``ValueError`` naming it."""
    try:
        lo, hi = (float(v) for v in k_range)
    except (TypeError, ValueError):
        raise ValueError(f"crease_k_range={k_range!r} is invalid: must be (lo, hi) with "
                         "0 < lo <= hi, appendix units") from None
    if not (np.isfinite(lo) and np.isfinite(hi) and 0 < lo <= hi):
        raise ValueError(f"crease_k_range={k_range!r} is invalid: must be (lo, hi) with "
                         "0 < lo <= hi, appendix units")
    return lo, hi
