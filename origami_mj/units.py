"""Unit conventions: SI everywhere, and the map from the appendix code's numbers to SI.

The dissertation's MATLAB appendix (C.1, C.2) uses lengths in millimetres (b = 10,
a = 1.1 b) while keeping g = 9.81, nodal masses 0.01 and EA = 100. Read as SI those
numbers describe a different sheet. The map below keeps the appendix's *dynamics*
exactly: if x_app(t) solves the appendix's equations, then x = 1e-3 x_app(t) solves the SI
model with

    lengths  L = 1e-3 L_app           (mm -> m)
    mass     m = m_app                (kg, unchanged)
    EA       EA = 1e-3 EA_app         (N: forces scale with the lengths)
    k_b      k_b = 1e-3 k_b_app       (N/rad per unit length)
    gravity  g = 1e-3 * 9.81 m/s^2    (the appendix's 9.81 acts on millimetres)
    damping  c = 2 zeta sqrt(EA/l m)  unchanged (EA/l is scale-free)

Crease angles and times are identical; the appendix also uses the current-length hinge
stiffness (K_b = k_b l), reproduced by ``hinge_law='current'``. Table 5.1, by contrast,
is read literally in SI (the library default), which sags more under gravity (Earth's g).
"""

from __future__ import annotations

import math

MM = 1e-3
"""One millimetre in metres."""
GRAM = 1e-3
"""One gram in kilograms."""

APPENDIX_LENGTH_SCALE = 1e-3
"""x_SI = APPENDIX_LENGTH_SCALE * x_appendix for the same dynamics."""


def appendix_to_si(length=None, ea=None, kb=None, mass=None, gravity=9.81) -> dict:
    """Convert appendix-code values (mm lengths) to the SI model with the same dynamics."""
    s = APPENDIX_LENGTH_SCALE
    out = {"gravity": -gravity * s}
    if length is not None:
        out["length"] = length * s
    if ea is not None:
        out["ea"] = ea * s
    if kb is not None:
        out["kb"] = kb * s
    if mass is not None:
        out["mass"] = mass
    return out


def appendix_miura_geometry() -> dict:
    """C.1's Miura geometry in SI: b = 10 mm, a = 1.1 b, gamma = 50 deg, theta = 60 deg."""
    b = 10 * MM
    return {"a": 1.1 * b, "b": b, "sector_angle": math.radians(50.0),
            "fold_angle": math.radians(60.0)}


def appendix_scene_kwargs(crease_k=None) -> dict:
    """Scene keyword arguments reproducing C.1's material and numerics in SI.

    ``crease_k`` (appendix units) defaults to the mean of C.1's uniform [0.005, 0.5];
    pass C.1's per-crease random values to reproduce a specific run.
    """
    s = APPENDIX_LENGTH_SCALE
    ck = 0.5 * (0.005 + 0.5) if crease_k is None else crease_k
    return {
        "node_mass": 0.01,
        "bar_ea": 100.0 * s,
        "crease_k": ck * s if not hasattr(ck, "__len__") else [c * s for c in ck],
        "facet_k": 10.0 * s,
        "actuated_k": 1.0 * s,
        "damping_ratio": 0.2,
        "gravity": (0.0, 0.0, -9.81 * s),
        "hinge_law": "current",
        "bar_law": "current",
        "damping_law": "node",  # myode's per-node mass (the same forces at equal masses)
    }
