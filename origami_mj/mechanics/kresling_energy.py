"""Generalized Kresling origami segment: bistable strain energy (Eqs. 3.10-3.12).

A Kresling segment is a twisted prism between two rigid regular N-gons (side P,
circumradius R = P / (2 sin phi), phi = pi / N, gamma = pi/2 - phi). The equivalent
truss model (Section 3.2.1) keeps the valley creases at their length D_g and lets the
mountain creases stretch; the top polygon rotates by alpha relative to the bottom.

The geometry (crease lengths D_i, B_i, D_g, B_g and theta_g of Eqs. 3.1-3.5, the
kinematics l(alpha), b(alpha) of Eqs. 3.6-3.7, the stable twists of Eqs. 3.8-3.9 and
the critical length L0* of Eq. 3.12) is computed once, by
:mod:`origami_mj.patterns.kresling` (``kresling_geometry``, ``kresling_height_squared``,
``kresling_mountain_squared``, ``kresling_twist_roots``); this module adds

    strain, energy       eps = b / B_g - 1,  U = K eps^2 / 2,  E = U / K = eps^2 / 2      (3.10-3.11)

with its derivatives, the stability classification and the energy barrier.

Closed forms used here (derived from 3.6-3.7, checked in the tests):
    b^2 - B_g^2 = -4 R^2 sin(phi) [sin(alpha + phi) - sin(alpha0 + phi)],
so b = B_g exactly at alpha0 and alpha1 = pi - 2 phi - alpha0 (= Eq. 3.9), and
    l(alpha1)^2 = L0^2 - L0*^2 (L0*^2 taken with its sign),
so state (1) exists (the segment is bistable) iff lambda > 1/2 (any L0 >= 0) or
lambda < 1/2 and L0 > L0*; at lambda = 1/2 the two states coincide (monostable).

The rotation alpha spans alpha + 2 phi in [0, pi] (valley crease from vertical to
flat), so l ranges over [l_min, D_g] with l_min = sqrt(max(0, L0^2 - 2R^2 (1 + cos(alpha0 + 2 phi)))).
E(l) is single valued on that range; its slope is +inf at l = D_g (and -inf at l_min > 0).

Units: lengths in m, angles in rad; E is dimensionless, dE/dl in 1/m (multiply by the
sheet stiffness K, in J, for energy in J and axial force in N).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import optimize

from ..patterns.kresling import (check_kresling_design, kresling_geometry, kresling_height_squared,
                                 kresling_mountain_squared, kresling_twist_roots)
from ..patterns.pattern import require

__all__ = ["KreslingSegment", "bistability_map", "TABLE_3_1"]


@dataclass(frozen=True)
class KreslingSegment:
    """One generalized Kresling segment (Section 3.2.1).

    Args:
        n_sides: N, sides of the end polygons, integer >= 3.
        side_length: P, polygon side, m (> 0).
        angle_ratio: lambda in (0, 1]; alpha0 = 2 lambda gamma.
        contracted_length: L0 = L_(0), length at the fully-contracted state (0), m (>= 0).
    """

    n_sides: int
    side_length: float
    angle_ratio: float
    contracted_length: float

    def __post_init__(self):
        check_kresling_design(self.n_sides, self.side_length, self.angle_ratio, self.contracted_length,
                      lambda_name="angle_ratio", allow_lambda_one=True)
        # the pattern layer's geometry (Eqs. 3.1-3.9, 3.12), computed once
        object.__setattr__(self, "_geometry", kresling_geometry(
            self.n_sides, self.side_length, self.angle_ratio, self.contracted_length,
            allow_lambda_one=True))

    # ---- design (Eqs. 3.1-3.5, from origami_mj.patterns.kresling) --------------------
    @property
    def phi(self) -> float:
        """pi / N, rad."""
        return self._geometry["phi"]

    @property
    def gamma(self) -> float:
        """Angle between a polygon diagonal and side, pi/2 - phi, rad."""
        return self._geometry["gamma"]

    @property
    def radius(self) -> float:
        """Circumscribed radius R = P / (2 sin phi), m."""
        return self._geometry["radius"]

    @property
    def valley_traditional(self) -> float:
        """D_i, Eq. 3.1, m."""
        return self._geometry["valley_length_traditional"]

    @property
    def mountain_traditional(self) -> float:
        """B_i, Eq. 3.2, m."""
        return self._geometry["mountain_length_traditional"]

    @property
    def valley_length(self) -> float:
        """D_g, Eq. 3.3, m (constant during folding)."""
        return self._geometry["valley_length"]

    @property
    def mountain_length(self) -> float:
        """B_g, Eq. 3.4, m (unstrained mountain crease)."""
        return self._geometry["mountain_length"]

    @property
    def facet_angle(self) -> float:
        """theta_g, Eq. 3.5: angle between polygon side and valley crease, rad."""
        return self._geometry["theta_g"]

    # ---- kinematics (Eqs. 3.6-3.9, from origami_mj.patterns.kresling) ----------------
    @property
    def alpha0(self) -> float:
        """Rotation at state (0), 2 lambda gamma, rad."""
        return self._geometry["twist0"]

    @property
    def alpha1(self) -> float:
        """Rotation at state (1), Eq. 3.9: 2 (1 - lambda) gamma, rad (the other root of b = B_g)."""
        return kresling_twist_roots(self._geometry)[1]

    @property
    def alpha_range(self) -> tuple[float, float]:
        """(alpha at l = D_g, alpha at l = l_min), rad: the folding range of the truss model."""
        r2 = 2.0 * self.radius ** 2
        lo = -2.0 * self.phi
        c = math.cos(self.alpha0 + 2 * self.phi) - self.contracted_length ** 2 / r2
        hi = math.acos(max(-1.0, c)) - 2.0 * self.phi
        return lo, hi

    def length_squared(self, alpha):
        """l(alpha)^2 of Eq. 3.6, m^2 (negative where that rotation is unreachable)."""
        return kresling_height_squared(alpha, self._geometry)

    def length(self, alpha):
        """l(alpha), Eq. 3.6, m. Raises ValueError where l^2 < 0."""
        l2 = self.length_squared(alpha)
        require(bool(np.all(l2 >= -1e-18)), "alpha", alpha,
                f"a rotation with l^2 >= 0, i.e. alpha in [{self.alpha_range[0]:.6g}, "
                f"{self.alpha_range[1]:.6g}] rad")
        return np.sqrt(np.maximum(l2, 0.0))

    def mountain(self, alpha):
        """b(alpha), Eq. 3.7, m."""
        return np.sqrt(kresling_mountain_squared(alpha, self.length(alpha) ** 2, self._geometry))

    @property
    def length_range(self) -> tuple[float, float]:
        """(l_min, l_max = D_g), m: the lengths the truss model can reach."""
        r2 = 2.0 * self.radius ** 2
        lmin2 = self.contracted_length ** 2 - r2 * (1 + math.cos(self.alpha0 + 2 * self.phi))
        return math.sqrt(max(lmin2, 0.0)), self.valley_length

    def alpha_of_length(self, length):
        """Inverse of Eq. 3.6 on alpha + 2 phi in [0, pi], rad."""
        l = np.asarray(length, dtype=float)
        lo, hi = self.length_range
        require(bool(np.all((l >= lo * (1 - 1e-12) - 1e-15) & (l <= hi * (1 + 1e-12)))),
                "length", length, f"in [{lo:.6g}, {hi:.6g}] m")
        c = math.cos(self.alpha0 + 2 * self.phi) + (l ** 2 - self.contracted_length ** 2) / (
            2 * self.radius ** 2)
        return np.arccos(np.clip(c, -1.0, 1.0)) - 2 * self.phi

    def alpha1_numeric(self) -> float | None:
        """State (1) by Eq. 3.8: the root of b(alpha) = B_g other than alpha0 (brentq), rad.

        Returns None when there is no second root with l^2 > 0 (monostable design).
        """
        lo, hi = self.alpha_range
        bg2 = self.mountain_length ** 2
        f = lambda a: float(kresling_mountain_squared(a, self.length_squared(a), self._geometry)) - bg2
        a0 = self.alpha0
        grid = np.linspace(lo, hi, 2001)
        vals = np.array([f(a) for a in grid])
        roots = []
        for i in range(len(grid) - 1):
            if vals[i] == 0.0:
                roots.append(grid[i])
            elif vals[i] * vals[i + 1] < 0:
                roots.append(optimize.brentq(f, grid[i], grid[i + 1], xtol=1e-14))
        tol = 1e-6
        others = [r for r in roots if abs(r - a0) > tol and float(self.length_squared(r)) > 0]
        if not others:
            return None
        return min(others, key=lambda r: abs(r - self.alpha1))

    # ---- stability (Eqs. 3.8-3.12) ---------------------------------------------------
    @property
    def critical_contracted_length(self) -> float:
        """L0* of Eq. 3.12, m; 0 when its radicand is <= 0 (lambda >= 1/2: no threshold)."""
        crit = self._geometry["critical_length"]
        return 0.0 if crit is None else crit

    @property
    def extended_length_squared(self) -> float:
        """l(alpha1)^2 = L0^2 - 2R^2 (cos 2 lambda gamma + cos(2 lambda gamma + 2 phi)), m^2."""
        return float(self.length_squared(self.alpha1))

    @property
    def is_bistable(self) -> bool:
        """True iff state (1) exists, is distinct from state (0) and has l > 0."""
        if abs(self.alpha1 - self.alpha0) < 1e-9:
            return False
        return self.extended_length_squared > 1e-18

    @property
    def classification(self) -> str:
        """'bistable' or 'monostable'."""
        return "bistable" if self.is_bistable else "monostable"

    @property
    def stable_lengths(self) -> tuple[float, ...]:
        """(l_(0), l_(1)) for a bistable segment, (l_(0),) otherwise, m."""
        if not self.is_bistable:
            return (self.contracted_length,)
        return (self.contracted_length, math.sqrt(self.extended_length_squared))

    @property
    def extended_length(self) -> float:
        """l_(1), m (raises ValueError for a monostable design)."""
        require(self.is_bistable, "angle_ratio", self.angle_ratio,
                "a bistable design (lambda > 0.5, or lambda < 0.5 with L0 > L0*) to have state (1)")
        return math.sqrt(self.extended_length_squared)

    # ---- energy (Eqs. 3.10-3.11) -----------------------------------------------------
    def mountain_of_length(self, length):
        """b as a function of l, m."""
        l = np.asarray(length, dtype=float)
        return np.sqrt(kresling_mountain_squared(self.alpha_of_length(l), l ** 2, self._geometry))

    def strain(self, length):
        """eps = b / B_g - 1 (Eq. 3.10), dimensionless."""
        return self.mountain_of_length(length) / self.mountain_length - 1.0

    def energy(self, length):
        """Normalized strain energy E = eps^2 / 2 (Eq. 3.11) at segment length l (m)."""
        return 0.5 * self.strain(length) ** 2

    def _derivs(self, length):
        l = np.asarray(length, dtype=float)
        a = self.alpha_of_length(l)
        r2 = self.radius ** 2
        b = np.sqrt(kresling_mountain_squared(a, l ** 2, self._geometry))
        s2 = np.sin(a + 2 * self.phi)
        with np.errstate(divide="ignore", invalid="ignore"):
            u = 1.0 - np.sin(a) / s2
            db = l * u / b
            du = math.sin(2 * self.phi) * l / (r2 * s2 ** 3)
            d2b = (u + l * du - db ** 2) / b
        return b, db, d2b

    def energy_gradient(self, length):
        """dE/dl, 1/m (normalized axial force; times K gives N). Analytic."""
        b, db, _ = self._derivs(length)
        bg = self.mountain_length
        return (b / bg - 1.0) * db / bg

    def energy_curvature(self, length):
        """d^2E/dl^2, 1/m^2 (normalized axial stiffness). Analytic."""
        b, db, d2b = self._derivs(length)
        bg = self.mountain_length
        return (db / bg) ** 2 + (b / bg - 1.0) * d2b / bg

    def energy_barrier(self) -> tuple[float, float]:
        """(l at the barrier top, E there) between the two stable states; (nan, 0) if monostable.

        Found numerically (bounded scalar maximisation of E between l_(0) and l_(1)).
        """
        if not self.is_bistable:
            return float("nan"), 0.0
        l0, l1 = sorted(self.stable_lengths)
        grid = np.linspace(l0, l1, 401)
        e = self.energy(grid)
        i = int(np.argmax(e))
        lo, hi = grid[max(i - 1, 0)], grid[min(i + 1, len(grid) - 1)]
        res = optimize.minimize_scalar(lambda x: -float(self.energy(x)), bounds=(lo, hi),
                                       method="bounded", options={"xatol": 1e-12 * (l1 - l0 + 1e-30) + 1e-15})
        return float(res.x), float(-res.fun)

    def describe(self) -> dict:
        """The design, its states and barrier as plain floats (SI units)."""
        lb, eb = self.energy_barrier()
        return {
            "n_sides": int(self.n_sides), "side_length": self.side_length,
            "angle_ratio": self.angle_ratio, "contracted_length": self.contracted_length,
            "radius": self.radius, "valley_length": self.valley_length,
            "mountain_length": self.mountain_length, "facet_angle": self.facet_angle,
            "alpha0": self.alpha0, "alpha1": self.alpha1,
            "classification": self.classification,
            "stable_lengths": list(self.stable_lengths),
            "barrier_length": lb, "barrier_energy": eb,
            "critical_contracted_length": self.critical_contracted_length,
        }


TABLE_3_1 = {
    "I": KreslingSegment(8, 0.030, 0.8, 0.015),
    "II": KreslingSegment(8, 0.030, 0.6, 0.005),
}
"""The two segments of the driving module of Table 3.1 (N = 8, P = 30 mm)."""


def bistability_map(n_sides: int, angle_ratios, contracted_ratios, side_length: float = 0.030):
    """Figure 3.2(d): classification and barrier over (lambda, L0 / P).

    Returns a dict with ``angle_ratio`` (nl,), ``contracted_ratio`` (nc,), ``bistable``
    (nc, nl) bool, ``barrier`` (nc, nl) normalized barrier height (0 where monostable),
    and ``critical_ratio`` (nl,) = L0* / P of Eq. 3.12 (0 for lambda >= 0.5).
    """
    lam = np.atleast_1d(np.asarray(angle_ratios, dtype=float))
    cr = np.atleast_1d(np.asarray(contracted_ratios, dtype=float))
    bist = np.zeros((cr.size, lam.size), dtype=bool)
    barrier = np.zeros((cr.size, lam.size))
    crit = np.zeros(lam.size)
    for j, lj in enumerate(lam):
        for i, ci in enumerate(cr):
            seg = KreslingSegment(n_sides, side_length, float(lj), float(ci) * side_length)
            bist[i, j] = seg.is_bistable
            barrier[i, j] = seg.energy_barrier()[1]
            if i == 0:
                crit[j] = seg.critical_contracted_length / side_length
    return {"angle_ratio": lam, "contracted_ratio": cr, "bistable": bist,
            "barrier": barrier, "critical_ratio": crit}
