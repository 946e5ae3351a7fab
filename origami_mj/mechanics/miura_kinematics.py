"""Rigid-folding kinematics of Miura-ori sheets and fluidic-origami tubes (Eq. 2.1).

Geometry is :func:`origami_mj.patterns.miura.miura_cell` (the dissertation's
``miura_geom``): straight creases ``a``, zig-zag creases ``b``, sector angle gamma and
fold angle theta (0 flat, pi/2 fully folded; theta is the inclination of a facet about
its zig-zag crease, i.e. half the dihedral angle between the two strips of a tube). Per
crease it gives the projections

    H = a sin(gamma) sin(theta)                   (height of an a-crease)
    L = b sin(gamma) cos(theta) / sqrt(1 - sin^2(theta) sin^2(gamma))   (x-length of a b-crease)
    W = a sqrt(1 - sin^2(theta) sin^2(gamma))     (y-length of an a-crease)
    V = b cos(gamma) / sqrt(1 - sin^2(theta) sin^2(gamma))   (zig-zag offset; NOT a volume)

A Miura unit cell is 2 x 2 facets: length 2L, width 2W, height H. A fluidic-origami tube
(Chapter 2) of n unit cells is two such two-facet-wide strips joined along their outer
zig-zag creases, mirror images of each other; its cross-section is a rhombus with
diagonals 2H (Eq. 2.1's W) and 2W, the same at every x, so with Eq. 2.1's

    L = 2 n b cos(theta) sin(gamma) / sqrt(1 - sin^2(gamma) sin^2(theta)) = 2 n L_crease
    W = 2 a sin(theta) sin(gamma)                                        = 2 H
    A = 2 a^2 sin(theta) sin(gamma) sqrt(1 - sin^2(theta) sin^2(gamma))   (Eq. 2.4's area)

the enclosed volume is exactly V = A L = 2 n a^2 b sin^2(gamma) sin(2 theta). Eq. 2.1 as
printed has V = n a^2 b sin^2(gamma) sin(2 theta), half of A L (the two differ by a
constant factor only, so both peak at the locking angle theta = pi/4 for every design);
``volume_eq21`` returns the printed expression, ``volume`` the geometric one (checked in
the tests against the divergence-theorem volume of the closed polyhedron).

Units: lengths in m, angles in rad, volume in m^3.
"""

from __future__ import annotations

import math

import numpy as np
from scipy import optimize

from ..patterns.miura import miura_cell
from ..patterns.pattern import require

__all__ = ["unit_cell", "sheet_dimensions", "tube_module", "tube_module_derivatives",
           "locking_fold_angle"]


def _check(a, b, sector_angle, fold_angle):
    require(math.isfinite(a) and a > 0, "a", a, "a positive length in m")
    require(math.isfinite(b) and b > 0, "b", b, "a positive length in m")
    require(math.isfinite(sector_angle) and 0 < sector_angle < math.pi / 2, "sector_angle",
            sector_angle, "in (0, pi/2) rad")
    t = np.asarray(fold_angle, dtype=float)
    require(bool(np.all(np.isfinite(t) & (t >= 0) & (t <= math.pi / 2))), "fold_angle",
            fold_angle, "in [0, pi/2] rad")
    return t


def _count(name, n):
    require(isinstance(n, (int, np.integer)) and not isinstance(n, bool) and n >= 1, name, n,
            "an integer >= 1")


def _cell_arrays(a, b, sector_angle, t):
    """miura_cell over an array of fold angles -> dict of arrays (same shape as t)."""
    flat = [miura_cell(a, b, sector_angle, float(x)) for x in np.ravel(t)]
    return {k: np.reshape([c[k] for c in flat], np.shape(t)) for k in ("H", "L", "W", "V")}


def unit_cell(a: float, b: float, sector_angle: float, fold_angle):
    """Projections of one Miura unit cell (2 x 2 facets) at ``fold_angle`` (rad, scalar or array).

    Returns dict: ``H``, ``L``, ``W``, ``V`` per crease (as :func:`miura_cell`; ``V`` is
    the zig-zag offset), and ``cell_length`` = 2L, ``cell_width`` = 2W, ``cell_height`` = H, m.
    """
    t = _check(a, b, sector_angle, fold_angle)
    c = _cell_arrays(a, b, sector_angle, t)
    c.update(cell_length=2 * c["L"], cell_width=2 * c["W"], cell_height=c["H"])
    return c


def sheet_dimensions(a: float, b: float, sector_angle: float, fold_angle, n: int, m: int):
    """Overall size of a sheet of n (along x, zig-zag direction) x m (along y) unit cells.

    Returns dict: ``length`` = 2 n L, ``width`` = 2 m W (periodic width), ``width_extent`` =
    2 m W + V (including the zig-zag offset), ``height`` = H, m.
    """
    _count("n", n)
    _count("m", m)
    c = unit_cell(a, b, sector_angle, fold_angle)
    return {"length": 2 * n * c["L"], "width": 2 * m * c["W"],
            "width_extent": 2 * m * c["W"] + c["V"], "height": c["H"]}


def tube_module(a: float, b: float, sector_angle: float, fold_angle, n: int = 3):
    """Eq. 2.1 for a fluidic-origami tube of ``n`` unit cells (built on :func:`miura_cell`).

    Returns dict: ``length`` L, ``width`` W (= 2H), ``area`` A (rhombic cross-section,
    Eq. 2.4), ``volume`` = A L (exact), ``volume_eq21`` (Eq. 2.1 as printed, = volume / 2),
    all in SI units.
    """
    _count("n", n)
    c = unit_cell(a, b, sector_angle, fold_angle)
    length = 2 * n * c["L"]
    area = 2 * c["H"] * c["W"]
    volume = area * length
    return {"length": length, "width": 2 * c["H"], "area": area, "volume": volume,
            "volume_eq21": 0.5 * volume}


def tube_module_derivatives(a: float, b: float, sector_angle: float, fold_angle, n: int = 3):
    """Analytic d/dtheta of the tube's length, width and (geometric) volume (m/rad, m^3/rad)."""
    t = _check(a, b, sector_angle, fold_angle)
    _count("n", n)
    g = sector_angle
    sg2 = math.sin(g) ** 2
    q = 1.0 - np.sin(t) ** 2 * sg2
    # L = 2 n b sin g cos t q^-1/2 ; dq/dt = -sg2 sin 2t
    dlen = 2 * n * b * math.sin(g) * (-np.sin(t) * q ** -0.5
                                      + np.cos(t) * 0.5 * q ** -1.5 * sg2 * np.sin(2 * t))
    dwid = 2 * a * math.sin(g) * np.cos(t)
    dvol = 4 * n * a * a * b * sg2 * np.cos(2 * t)
    return {"length": dlen, "width": dwid, "volume": dvol}


def locking_fold_angle(a: float, b: float, sector_angle: float, n: int = 3) -> dict:
    """Fold angle of maximum enclosed volume (the locking configuration of Section 2.2).

    Found numerically (bounded scalar maximisation of the exact volume built from
    :func:`miura_cell`) and compared with the closed form pi/4 that follows from
    V ~ sin(2 theta). Returns dict: ``numeric``, ``closed_form`` (rad), ``volume`` (m^3).
    """
    _check(a, b, sector_angle, 0.0)
    _count("n", n)
    f = lambda t: -float(tube_module(a, b, sector_angle, float(t), n)["volume"])
    res = optimize.minimize_scalar(f, bounds=(0.0, math.pi / 2), method="bounded",
                                   options={"xatol": 1e-12})
    return {"numeric": float(res.x), "closed_form": math.pi / 4, "volume": float(-res.fun)}
