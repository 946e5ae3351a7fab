"""Free stroke of a fluidic-origami actuator by virtual work (Eqs. 2.2-2.3, Appendix A.1).

Rigid facets, hinge-like creases and ideal end caps (Section 2.3.1): the tube of n unit
cells folds along the one-degree-of-freedom rigid-folding path theta, with total energy

    U_t = sum_i k_i (phi_i - phi_i0)^2 / 2 - P (V - V0)                       (2.2)

and the folded state at pressure P solves dU_t/dtheta = 0:

    -P dV/dtheta + sum_i k_i (phi_i - phi_i0) dphi_i/dtheta = 0                (2.3)

Crease dihedral angles (checked against the 3-D geometry of miura_cell in the tests):
    phi_1 = pi - 2 theta        middle zig-zag crease of each strip   (4 n creases, length b)
    phi_2 = 2 theta             zig-zag joint between the two strips  (4 n creases, length b)
    phi_3 = 2 asin(cos theta / sqrt(1 - sin^2 theta sin^2 gamma))
                                straight creases                      (4 (2n - 1), length a)
The OCR'd text prints phi_3 with the factor (1 - sin^2 theta sin^2 gamma)^(+1/2); the
geometry gives the exponent -1/2 (same limits pi at theta = 0 and 0 at theta = pi/2, but
only -1/2 matches the real dihedral angle). The straight creases at the two open ends
get zero stiffness, as Appendix A.1 models ideal end caps.

Crease stiffness k_i = k' x (crease length), k' per unit length in N m/rad per m (= N/rad).
Appendix A's Table A.1 lists k^c / a = 3.8-4.5 for TPU designs; it does not print the
units, and the defaults here read them as k' = 3.9 N/rad. Eqs. A.1-A.3 themselves, with
Table 2.1's groove data and the modulus read back from Table A.1's k^f, are evaluated by
:func:`origami_mj.mechanics.fluidic_block_force.appendix_a_crease_stiffness` (3.9 N/rad at
gamma = 60 deg, theta0 = 78 deg; 4.5 N/rad towards theta0 = 0). The free-stroke default
stays 3.9 N/rad: the appendix says the moment M of Eq. A.1 is larger in the free-stroke
analysis than in the block-force one and prints neither, so the block-force calibration
of M does not carry over.

Free stroke (Section 2.3): S = X / X0 - 1 with X = L for the extension type (theta0 > 45
deg) and X = W for the contraction type (theta0 < 45 deg). Pressure drives theta towards
the locking angle pi/4, never past it (dV/dtheta = 0 there).

``volume_model='geometric'`` uses the exact tube volume A L; ``'eq2.1'`` the printed
Eq. 2.1 volume (half of it), which is the same as halving P.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import optimize

from ..patterns.pattern import require
from .miura_kinematics import tube_module, tube_module_derivatives

__all__ = ["crease_angles", "crease_angle_derivatives", "FluidicModule", "TABLE_2_1",
           "crease_compliance", "crease_torsional_stiffness"]


def crease_angles(sector_angle: float, fold_angle):
    """(phi_1, phi_2, phi_3), rad, of Section 2.3.1 (phi_3 with the -1/2 exponent)."""
    t = np.asarray(fold_angle, dtype=float)
    q = 1.0 - np.sin(t) ** 2 * math.sin(sector_angle) ** 2
    s = np.clip(np.cos(t) / np.sqrt(q), -1.0, 1.0)
    return np.pi - 2 * t, 2 * t, 2 * np.arcsin(s)


def crease_angle_derivatives(sector_angle: float, fold_angle):
    """Analytic d phi_i / d theta, (i = 1, 2, 3)."""
    t = np.asarray(fold_angle, dtype=float)
    sg2 = math.sin(sector_angle) ** 2
    q = 1.0 - np.sin(t) ** 2 * sg2
    s = np.cos(t) / np.sqrt(q)
    ds = -np.sin(t) / np.sqrt(q) + np.cos(t) * 0.5 * q ** -1.5 * sg2 * np.sin(2 * t)
    with np.errstate(divide="ignore", invalid="ignore"):
        d3 = 2 * ds / np.sqrt(np.maximum(1 - s * s, 0.0))
    # at theta = 0 the limit is d phi_3 = -2 cos(gamma)... use the limit where 1 - s^2 = 0
    d3 = np.where(np.isfinite(d3), d3, -2.0 * math.cos(sector_angle))
    return -2.0 * np.ones_like(t), 2.0 * np.ones_like(t), d3


def crease_compliance(E: float, length: float, d: float, w: float, t: float, span: float) -> float:
    """Integral of dx / (E I(x)) over the non-uniform cantilever of Eqs. A.2-A.3, rad/(N m).

    I(x) = length (d + (t - d) x / w)^3 / 12 for 0 <= x <= w (the V-groove, thickness d
    at the crease line to t), I = length t^3 / 12 for w <= x <= span. Closed form:
    6 w (d + t) / (E length d^2 t^2) + 12 (span - w) / (E length t^3).
    """
    for name, v in (("E", E), ("length", length), ("d", d), ("t", t)):
        require(math.isfinite(v) and v > 0, name, v, "a positive value (SI units)")
    require(math.isfinite(w) and w >= 0, "w", w, "a length >= 0 in m")
    require(math.isfinite(span) and span >= w, "span", span, f"a length >= w = {w} m")
    return 6 * w * (d + t) / (E * length * d * d * t * t) + 12 * (span - w) / (E * length * t ** 3)


def crease_torsional_stiffness(E: float, length: float, d: float, w: float, t: float,
                               span: float, moment: float | None = None,
                               rest_angle: float = 0.0) -> float:
    """Crease torsional stiffness of Appendix A.1, N m/rad.

    ``moment=None``: the linear stiffness 1 / C of the cantilever (C from
    :func:`crease_compliance`). With ``moment`` M (N m): Eqs. A.1-A.2 as printed,
    k = M / (M C + phi0), which depends on M and the rest angle phi0 (rad) as the
    appendix says it does.
    """
    c = crease_compliance(E, length, d, w, t, span)
    if moment is None:
        return 1.0 / c
    require(math.isfinite(moment) and moment > 0, "moment", moment, "a positive moment in N m")
    require(math.isfinite(rest_angle) and rest_angle >= 0, "rest_angle", rest_angle, ">= 0 rad")
    return moment / (moment * c + rest_angle)


@dataclass(frozen=True)
class FluidicModule:
    """A fluidic-origami tube actuator (Table 2.1) under internal pressure.

    Args:
        a, b: crease lengths, m.
        sector_angle: gamma, rad, in (0, pi/2).
        rest_fold_angle: theta0, rad, in (0, pi/2), not pi/4 (no stroke at the lock).
        n_cells: unit cells along the tube, >= 1.
        k_per_length: crease torsional stiffness per unit crease length, N/rad; a float
            or a (middle, joint, straight) triple.
        volume_model: 'geometric' (exact A L) or 'eq2.1' (the printed, halved volume).
    """

    a: float
    b: float
    sector_angle: float
    rest_fold_angle: float
    n_cells: int = 3
    k_per_length: object = 3.9
    volume_model: str = "geometric"

    def __post_init__(self):
        tube_module(self.a, self.b, self.sector_angle, 0.0, self.n_cells)  # validates
        t0 = self.rest_fold_angle
        require(math.isfinite(t0) and 0 < t0 < math.pi / 2 and abs(t0 - math.pi / 4) > 1e-9,
                "rest_fold_angle", t0, "in (0, pi/2) rad and not pi/4")
        k = np.broadcast_to(np.asarray(self.k_per_length, dtype=float), (3,))
        require(bool(np.all(np.isfinite(k) & (k >= 0)) and np.any(k > 0)), "k_per_length",
                self.k_per_length, "a stiffness >= 0 N/rad (or 3 of them), not all zero")
        require(self.volume_model in ("geometric", "eq2.1"), "volume_model", self.volume_model,
                "'geometric' or 'eq2.1'")

    @property
    def design_type(self) -> str:
        """'extension' (theta0 > 45 deg) or 'contraction' (theta0 < 45 deg)."""
        return "extension" if self.rest_fold_angle > math.pi / 4 else "contraction"

    @property
    def crease_stiffness(self) -> np.ndarray:
        """Summed stiffness of each crease group (middle, joint, straight), N m/rad."""
        n = self.n_cells
        k = np.broadcast_to(np.asarray(self.k_per_length, dtype=float), (3,))
        return k * np.array([4 * n * self.b, 4 * n * self.b, 4 * (2 * n - 1) * self.a])

    def _vscale(self):
        return 1.0 if self.volume_model == "geometric" else 0.5

    def volume(self, fold_angle):
        """Enclosed volume at ``fold_angle`` (rad), m^3, under the module's ``volume_model``."""
        return self._vscale() * tube_module(self.a, self.b, self.sector_angle, fold_angle,
                                            self.n_cells)["volume"]

    def total_energy(self, fold_angle, pressure: float):
        """U_t of Eq. 2.2, J."""
        phi = np.stack(crease_angles(self.sector_angle, fold_angle))
        phi0 = np.stack(crease_angles(self.sector_angle, self.rest_fold_angle))
        k = self.crease_stiffness.reshape((3,) + (1,) * (phi.ndim - 1))
        pc = 0.5 * np.sum(k * (phi - phi0.reshape((3,) + (1,) * (phi.ndim - 1))) ** 2, axis=0)
        return pc - pressure * (self.volume(fold_angle) - self.volume(self.rest_fold_angle))

    def residual(self, fold_angle, pressure: float):
        """Left side of Eq. 2.3 (= dU_t/dtheta), N m."""
        t = np.asarray(fold_angle, dtype=float)
        phi = np.stack(crease_angles(self.sector_angle, t))
        phi0 = np.stack(crease_angles(self.sector_angle, self.rest_fold_angle))
        dphi = np.stack(crease_angle_derivatives(self.sector_angle, t))
        k = self.crease_stiffness.reshape((3,) + (1,) * t.ndim)
        dv = self._vscale() * tube_module_derivatives(self.a, self.b, self.sector_angle, t,
                                                      self.n_cells)["volume"]
        return -pressure * dv + np.sum(k * (phi - phi0.reshape((3,) + (1,) * t.ndim)) * dphi, axis=0)

    def fold_angle(self, pressure: float) -> float:
        """Equilibrium theta at pressure P (Pa): the first root of Eq. 2.3 from theta0 towards pi/4."""
        require(math.isfinite(pressure) and pressure >= 0, "pressure", pressure, ">= 0 Pa")
        t0, tl = self.rest_fold_angle, math.pi / 4
        if pressure == 0:
            return t0
        grid = np.linspace(t0, tl, 401)
        r = self.residual(grid, pressure)
        # r(theta0) = -P dV/dtheta has the sign of (theta0 - pi/4); find the first sign change
        s0 = np.sign(r[0])
        idx = np.flatnonzero(np.sign(r[1:]) != s0)
        if idx.size == 0:
            return tl
        i = int(idx[0])
        return float(optimize.brentq(lambda x: float(self.residual(x, pressure)), grid[i],
                                     grid[i + 1], xtol=1e-14))

    def _key(self, direction):
        if direction is None:
            return "length" if self.design_type == "extension" else "width"
        require(direction in ("length", "width"), "direction", direction,
                "None, 'length' or 'width'")
        return direction

    def free_stroke(self, pressure: float, direction: str | None = None) -> float:
        """S = X / X0 - 1, dimensionless; X = L for extension, W for contraction types
        unless ``direction`` ('length' or 'width') says otherwise."""
        key = self._key(direction)
        x0 = tube_module(self.a, self.b, self.sector_angle, self.rest_fold_angle, self.n_cells)[key]
        x = tube_module(self.a, self.b, self.sector_angle, self.fold_angle(pressure), self.n_cells)[key]
        return float(x / x0 - 1.0)

    def max_free_stroke(self, direction: str | None = None) -> float:
        """Stroke at the locking angle pi/4 (the limit P -> infinity)."""
        key = self._key(direction)
        x0 = tube_module(self.a, self.b, self.sector_angle, self.rest_fold_angle, self.n_cells)[key]
        x = tube_module(self.a, self.b, self.sector_angle, math.pi / 4, self.n_cells)[key]
        return float(x / x0 - 1.0)

    def free_stroke_curve(self, pressures) -> dict:
        """Fold angle (rad) and free stroke over an array of pressures (Pa)."""
        p = np.asarray(pressures, dtype=float)
        th = np.array([self.fold_angle(float(x)) for x in p.ravel()]).reshape(p.shape)
        s = np.array([self.free_stroke(float(x)) for x in p.ravel()]).reshape(p.shape)
        return {"pressure": p, "fold_angle": th, "free_stroke": s}


_D = math.radians
TABLE_2_1 = {
    "extension": FluidicModule(0.0625, 0.050, _D(60.0), _D(70.5), 3),
    "contraction": FluidicModule(0.0469, 0.0375, _D(60.0), _D(16.1), 3),
    "parametric": FluidicModule(0.031, 0.025, _D(60.0), _D(78.0), 3),
}
"""The Miura-ori backbones of Table 2.1 (k_per_length = 3.9 N/rad, see module docstring)."""
