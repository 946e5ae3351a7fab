"""Compliant multistable mechanisms of Chapter 4 (pseudo-rigid-body model, Eqs. 4.1-4.9).

**Bistable slider-crank** (Figure 4.1(a)). Base link l1, rigid link l2 pivoting at N1,
compliant link l3 - l4 with the compliant hinge N3; l1 and l4 stay parallel, so with
d = l1 - l4 the loop closes as (Eqs. 4.4-4.5)

    L = l2 sin(theta2) + l3 sin(theta3),     d = l2 cos(theta2) + l3 cos(theta3).

Both stable states have the compliant hinge undeformed (theta3 = theta03) and mirror
images of link l2 (theta2 = theta02 at the fully-contracted length L0, -theta02 at the
fully-extended length L1), which gives Eqs. 4.1-4.3:

    l2 = (L0 - L1) / (2 sin theta02),   l3 = sqrt((l1 - l4 - l2 cos theta02)^2 + ((L0 + L1)/2)^2),
    theta03 = arcsin((L0 + L1) / (2 l3)).

For a length L the closure is solved in closed form (not by fmincon as in the text):
with rho = sqrt(L^2 + d^2), phi = atan2(L, d),
theta2 = phi + arccos((rho^2 + l2^2 - l3^2) / (2 l2 rho)) (the branch through theta02),
theta3 = atan2(L - l2 sin theta2, d - l2 cos theta2). The energy (Eqs. 4.7-4.9) is

    mu2 = theta2 - theta02,  mu3 = -(theta3 - theta03),  E = K2 mu2^2 / 2 + K3 mu3^2 / 2,

with the exact derivative from implicit differentiation of the closure,
dtheta2/dL = sin theta3 / (l2 sin(theta3 - theta2)),
dtheta3/dL = -sin theta2 / (l3 sin(theta3 - theta2)).
The links reach full extension/folding at rho = l3 +- l2 (the ``length_range``), where
dtheta/dL is infinite: the mechanism's stops. Just inside them (``wall`` x the range) the
energy is continued C1 by a stiff quadratic wall so that it is finite on the whole range.

**Nested tristable** (Figure 4.2(a)): two identical serial bistable mechanisms nested
inside a larger one. *Reading*: "nested inside" = in parallel: the outer mechanism and the
serial inner pair span the same length, E_I(L) = E_out(L) + E_in(a) + E_in(L - a), with the
inner split a a hidden coordinate. (A serial reading would give four stable lengths, not
three.) For the equilibrium path the inner pair is kept as two serial elements and the
outer mechanism enters as a ``coupling`` energy of their sum (see
:func:`origami_mj.mechanics.equilibrium_path.trace_path`).

**Table 4.1** (OCR-damaged; our reading, see :data:`TABLE_4_1`): ``l = [l1 l2 l3 l4]`` in
mm and ``theta = [theta02 theta03]`` in rad. Check: l1 = l4 in all three rows and the
closure l2 cos(theta02) + l3 cos(theta03) = l1 - l4 = 0 holds to the printed precision
(32 cos 4.19 + 70 cos 1.34 = +0.02 mm, 20 cos 4.19 + 40 cos 1.32 = -0.03 mm,
20 cos 4.19 + 76 cos 1.44 = -0.05 mm); theta03 is therefore recomputed from the closure
(1.3407, 1.3187, 1.4391 rad against the printed 1.34, 1.32, 1.44). The stiffnesses K_t = 200,
K_tb = 100, K_b = 1100 are printed without units;
we read them as the compliant-hinge stiffness K3 in N mm/rad (stored as N m/rad). K2 is
not printed (0 here). Equilibrium paths depend only on the stiffness ratios.

Units: lengths m, angles rad, stiffness N m/rad, energy J, force N.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import optimize

from ...patterns.pattern import require
from ..equilibrium_path import Segment

__all__ = ["SliderCrankBistable", "NestedTristable", "DrivingModule", "TABLE_4_1",
           "CYCLE_DESIGNS", "table_4_1_module"]

_MM = 1e-3


@dataclass(frozen=True)
class SliderCrankBistable:
    """Compliant slider-crank bistable mechanism (Eqs. 4.1-4.9).

    Args:
        links: (l1, l2, l3, l4), m, all > 0.
        theta02: angle between l1 and l2 at the fully-contracted state, rad; sin < 0 so
            that L0 < L1 (Table 4.1 uses 4.19 rad).
        k3: compliant hinge stiffness K3, N m/rad (> 0).
        k2: stiffness K2 of hinge N2 (friction, damping, energy difference of the two
            stable states), N m/rad (>= 0).
        wall: relative distance from the stops where the stiff C1 wall starts.
    """

    links: tuple
    theta02: float
    k3: float
    k2: float = 0.0
    wall: float = 1e-3

    def __post_init__(self):
        require(len(self.links) == 4, "links", self.links, "(l1, l2, l3, l4), m")
        links = tuple(float(v) for v in self.links)
        for name, v in zip(("l1", "l2", "l3", "l4"), links):
            require(math.isfinite(v) and v > 0, name, v, "a positive length, m")
        object.__setattr__(self, "links", links)
        require(math.isfinite(self.theta02) and math.sin(self.theta02) < -1e-9, "theta02",
                self.theta02, "an angle (rad) with sin(theta02) < 0 (L0 < L1)")
        require(math.isfinite(self.k3) and self.k3 > 0, "k3", self.k3, "> 0 N m/rad")
        require(math.isfinite(self.k2) and self.k2 >= 0, "k2", self.k2, ">= 0 N m/rad")
        require(0 < self.wall < 0.05, "wall", self.wall, "in (0, 0.05)")
        l1, l2, l3, l4 = links
        c3 = (l1 - l4 - l2 * math.cos(self.theta02)) / l3
        require(abs(c3) < 1, "links", links,
                "closable: |l1 - l4 - l2 cos(theta02)| < l3 (Eq. 4.2)")
        require(self.contracted_length > 0, "links", links,
                "a positive contracted length L0 = l2 sin(theta02) + l3 sin(theta03)")
        # cached constants (the hot path of the equilibrium-path search)
        object.__setattr__(self, "_t03", self.theta03)
        object.__setattr__(self, "_br", self._branch())
        lo, hi = self.length_range
        w = self.wall * (hi - lo)
        object.__setattr__(self, "_ab", (lo + w, hi - w))
        object.__setattr__(self, "_kw", self._wall_k(lo + w, hi - w))

    @classmethod
    def from_design(cls, L0: float, L1: float, l1: float, l4: float, theta02: float,
                    k3: float, k2: float = 0.0) -> "SliderCrankBistable":
        """The design parameterisation of Section 4.2: (L0, L1, l1, l4, theta02), Eqs. 4.1-4.3."""
        for name, v in (("L0", L0), ("L1", L1), ("l1", l1), ("l4", l4)):
            require(math.isfinite(v) and v > 0, name, v, "a positive length, m")
        require(L1 > L0, "L1", L1, f"> L0 = {L0} m")
        require(math.sin(theta02) < -1e-9, "theta02", theta02, "an angle with sin < 0")
        l2 = (L0 - L1) / (2 * math.sin(theta02))                               # Eq. 4.1
        l3 = math.hypot(l1 - l4 - l2 * math.cos(theta02), 0.5 * (L0 + L1))     # Eq. 4.2
        return cls((l1, l2, l3, l4), theta02, k3, k2)

    # ---- geometry -------------------------------------------------------------------
    @property
    def offset(self) -> float:
        """d = l1 - l4, m."""
        return self.links[0] - self.links[3]

    @property
    def theta03(self) -> float:
        """Undeformed compliant-hinge angle from the closure, rad (Eq. 4.3 equivalent)."""
        l1, l2, l3, l4 = self.links
        return math.atan2(self.contracted_length - l2 * math.sin(self.theta02),
                          l1 - l4 - l2 * math.cos(self.theta02))

    @property
    def contracted_length(self) -> float:
        """L0 = L_(0), m."""
        l1, l2, l3, l4 = self.links
        c3 = (l1 - l4 - l2 * math.cos(self.theta02)) / l3
        return l2 * math.sin(self.theta02) + l3 * math.sqrt(1 - c3 * c3)

    @property
    def extended_length(self) -> float:
        """L1, the mirror state theta2 = -theta02 (a stable state when K2 = 0), m."""
        return self.contracted_length - 2 * self.links[1] * math.sin(self.theta02)

    @property
    def length_range(self) -> tuple[float, float]:
        """(L_min, L_max), m: the stops rho = |l3 - l2| and l3 + l2."""
        l1, l2, l3, l4 = self.links
        d = self.offset
        lo = math.sqrt(max(0.0, (l3 - l2) ** 2 - d * d))
        hi = math.sqrt((l2 + l3) ** 2 - d * d)
        return lo, hi

    def _inner(self):
        return self._ab

    def angles(self, length):
        """(theta2, theta3) solving Eqs. 4.4-4.5 at L (m), rad; L in ``length_range``."""
        L = np.asarray(length, dtype=float)
        l1, l2, l3, l4 = self.links
        d = self.offset
        rho = np.hypot(L, d)
        c = (rho ** 2 + l2 ** 2 - l3 ** 2) / (2 * l2 * rho)
        sgn, off = self._br
        t2 = np.arctan2(L, d) + sgn * np.arccos(np.clip(c, -1.0, 1.0)) + off
        t3 = np.arctan2(L - l2 * np.sin(t2), d - l2 * np.cos(t2))
        t3 = t3 + 2 * np.pi * np.round((self._t03 - t3) / (2 * np.pi))
        return t2, t3

    def _branch(self):
        """(sign, 2 pi k) of the closure branch through theta2 = theta02 at L0."""
        l1, l2, l3, l4 = self.links
        L, d = self.contracted_length, self.offset
        rho = math.hypot(L, d)
        ac = math.acos(max(-1.0, min(1.0, (rho ** 2 + l2 ** 2 - l3 ** 2) / (2 * l2 * rho))))
        best = None
        for sgn in (1.0, -1.0):
            t = math.atan2(L, d) + sgn * ac
            k = round((self.theta02 - t) / (2 * math.pi))
            err = abs(t + 2 * math.pi * k - self.theta02)
            if best is None or err < best[0] - 1e-12:
                best = (err, sgn, 2 * math.pi * k)
        return best[1], best[2]

    def _core_scalar(self, L):
        l1, l2, l3, l4 = self.links
        d = l1 - l4
        rho = math.hypot(L, d)
        c = (rho * rho + l2 * l2 - l3 * l3) / (2 * l2 * rho)
        sgn, off = self._br
        t2 = math.atan2(L, d) + sgn * math.acos(max(-1.0, min(1.0, c))) + off
        t3 = math.atan2(L - l2 * math.sin(t2), d - l2 * math.cos(t2))
        t3 += 2 * math.pi * round((self._t03 - t3) / (2 * math.pi))
        s = math.sin(t3 - t2)
        dt2 = math.sin(t3) / (l2 * s)
        dt3 = -math.sin(t2) / (l3 * s)
        mu2, mu3 = t2 - self.theta02, -(t3 - self._t03)
        return (0.5 * self.k2 * mu2 * mu2 + 0.5 * self.k3 * mu3 * mu3,
                self.k2 * mu2 * dt2 - self.k3 * mu3 * dt3)

    def _core(self, L):
        if np.ndim(L) == 0:
            return self._core_scalar(float(L))
        t2, t3 = self.angles(L)
        l1, l2, l3, l4 = self.links
        s = np.sin(t3 - t2)
        dt2 = np.sin(t3) / (l2 * s)
        dt3 = -np.sin(t2) / (l3 * s)
        mu2 = t2 - self.theta02
        mu3 = -(t3 - self._t03)
        e = 0.5 * self.k2 * mu2 ** 2 + 0.5 * self.k3 * mu3 ** 2
        g = self.k2 * mu2 * dt2 - self.k3 * mu3 * dt3
        return e, g

    def energy(self, length):
        """E(L), J (Eq. 4.9), continued by a stiff C1 wall next to the stops."""
        if isinstance(length, float):
            a, b = self._ab
            Lc = min(max(length, a), b)
            e, g = self._core_scalar(Lc)
            dL = length - Lc
            return e + g * dL + 0.5 * self._kw * dL * dL
        L = np.asarray(length, dtype=float)
        a, b = self._inner()
        Lc = np.clip(L, a, b)
        e, g = self._core(Lc)
        k = self._kw
        dL = L - Lc
        out = e + g * dL + 0.5 * k * dL ** 2
        return out if out.ndim else float(out)

    def energy_gradient(self, length):
        """dE/dL, N (the axial force the mechanism carries)."""
        if isinstance(length, float):
            a, b = self._ab
            Lc = min(max(length, a), b)
            return self._core_scalar(Lc)[1] + self._kw * (length - Lc)
        L = np.asarray(length, dtype=float)
        a, b = self._inner()
        Lc = np.clip(L, a, b)
        _, g = self._core(Lc)
        out = g + self._kw * (L - Lc)
        return out if out.ndim else float(out)

    def energy_curvature(self, length):
        """d2E/dL2, N/m (central differences of the exact gradient)."""
        L = np.asarray(length, dtype=float)
        lo, hi = self.length_range
        h = 1e-6 * (hi - lo)
        out = (self.energy_gradient(L + h) - self.energy_gradient(L - h)) / (2 * h)
        return out if np.ndim(out) else float(out)

    def _wall_k(self, a, b):
        _, g = self._core(np.array([a, b]))
        return 10.0 * float(np.max(np.abs(g))) / (self.wall * (b - a))

    def stable_lengths(self, n_grid: int = 4001) -> tuple[float, ...]:
        """Local minima of E on ``length_range`` (grid + Brent on dE/dL), m."""
        return _minima(self.energy, self.energy_gradient, *self._inner(), n_grid)

    def segment(self) -> Segment:
        """An equilibrium-path :class:`Segment` (bounds: the stops)."""
        st = self.stable_lengths()
        lo, hi = self.length_range
        return Segment(energy=self.energy, bounds=(lo, hi), contracted=st[0], extended=st[-1],
                       gradient=self.energy_gradient, curvature=self.energy_curvature)


def _minima(f, g, a, b, n_grid):
    L = np.linspace(a, b, n_grid)
    gv = np.asarray(g(L))
    out = []
    for i in range(len(L) - 1):
        if gv[i] < 0 <= gv[i + 1]:
            out.append(float(optimize.brentq(g, L[i], L[i + 1], xtol=1e-14)))
    return tuple(out)


@dataclass(frozen=True)
class NestedTristable:
    """Two identical serial bistable mechanisms nested in parallel inside a larger one.

    E_I(L, a) = E_out(L) + E_in(a) + E_in(L - a); :meth:`energy` minimises over the
    inner split a (the relaxed energy curve of Figure 4.2(a)).
    """

    outer: SliderCrankBistable
    inner: SliderCrankBistable

    def __post_init__(self):
        require(isinstance(self.outer, SliderCrankBistable), "outer", self.outer,
                "a SliderCrankBistable")
        require(isinstance(self.inner, SliderCrankBistable), "inner", self.inner,
                "a SliderCrankBistable")
        lo, hi = self.length_range
        require(lo < hi, "inner", self.inner, "a pair whose range overlaps the outer's")

    @property
    def length_range(self) -> tuple[float, float]:
        """(L_min, L_max), m: the lengths both the outer and the two inner mechanisms reach."""
        o, i = self.outer.length_range, self.inner.length_range
        return max(o[0], 2 * i[0]), min(o[1], 2 * i[1])

    def split_energy(self, length, a):
        """E_I(L, a), J."""
        return self.outer.energy(length) + self.inner.energy(a) + self.inner.energy(length - a)

    def relaxed_split(self, length, n_grid: int = 801):
        """Inner split a minimising E_I at fixed L (global over a), m."""
        lo, hi = self.inner.length_range
        a = np.linspace(max(lo, length - hi), min(hi, length - lo), n_grid)
        e = self.inner.energy(a) + self.inner.energy(length - a)
        k = int(np.argmin(e))
        lo_a, hi_a = a[max(k - 1, 0)], a[min(k + 1, n_grid - 1)]
        r = optimize.minimize_scalar(
            lambda x: self.inner.energy(x) + self.inner.energy(length - x),
            bounds=(lo_a, hi_a), method="bounded", options={"xatol": 1e-13})
        return float(r.x)

    def energy(self, length):
        """min_a E_I(L, a), J (vectorised over L)."""
        L = np.atleast_1d(np.asarray(length, dtype=float))
        out = np.array([self.split_energy(x, self.relaxed_split(x)) for x in L])
        return out if np.ndim(length) else float(out[0])

    def stable_states(self) -> list[tuple[float, float]]:
        """Local minima (L, a) of E_I over both coordinates, in increasing L, m."""
        lo, hi = self.length_range
        grid = np.linspace(lo, hi, 240)
        e = self.energy(grid)
        seeds = [grid[i] for i in range(1, len(grid) - 1) if e[i] <= e[i - 1] and e[i] <= e[i + 1]]
        out = []
        for L in seeds:
            a = self.relaxed_split(L)
            r = optimize.minimize(lambda q: self.split_energy(q[0], q[1]), [L, a],
                                  method="Nelder-Mead",
                                  options={"xatol": 1e-12, "fatol": 1e-16, "maxiter": 4000})
            Lr, ar = (float(v) for v in r.x)
            ar = min(ar, Lr - ar)  # the two inner mechanisms are interchangeable
            if not any(abs(Lr - q[0]) < 1e-6 for q in out):
                out.append((Lr, ar))
        return sorted(out)

    def stable_lengths(self) -> tuple[float, ...]:
        """The lengths L of :meth:`stable_states`, in increasing order, m."""
        return tuple(q[0] for q in self.stable_states())


class _OuterCoupling:
    """E_out(l_1 + l_2) as a coupling energy on the element vector (a, L - a, l_II)."""

    def __init__(self, outer: SliderCrankBistable, n: int = 3):
        self.outer, self.n = outer, n

    def energy(self, l):
        return float(self.outer.energy(l[0] + l[1]))

    def gradient(self, l):
        g = np.zeros(self.n)
        g[:2] = self.outer.energy_gradient(l[0] + l[1])
        return g

    def hessian(self, l):
        H = np.zeros((self.n, self.n))
        H[:2, :2] = self.outer.energy_curvature(l[0] + l[1])
        return H


@dataclass(frozen=True)
class DrivingModule:
    """Segment I (nested tristable) in series with Segment II (bistable), Section 4.2.1."""

    tristable: NestedTristable
    bistable: SliderCrankBistable

    def elements(self):
        """Serial elements (inner, inner, Segment II) and the outer-mechanism coupling."""
        i = self.tristable.inner
        lo, hi = i.length_range
        st = i.stable_lengths()
        inner = Segment(energy=i.energy, bounds=(lo, hi), contracted=st[0], extended=st[-1],
                        gradient=i.energy_gradient, curvature=i.energy_curvature)
        return [inner, inner, self.bistable.segment()], _OuterCoupling(self.tristable.outer)

    def energy(self, l_I, l_II):
        """Relaxed module energy E_I(l_I) + E_II(l_II), J."""
        return self.tristable.energy(l_I) + self.bistable.energy(l_II)


def _row(links_mm, theta, k_mm):
    return {"links": tuple(v * _MM for v in links_mm), "theta": tuple(theta), "k3": k_mm * _MM}


#: Table 4.1 as read (see module docstring): links (l1, l2, l3, l4) in m, theta
#: (theta02, theta03) in rad as printed, K3 in N m/rad (printed 200, 100, 1100, read as
#: N mm/rad). K2 is not printed (0 here).
TABLE_4_1 = {
    "tristable_outer": _row((20, 32, 70, 20), (4.19, 1.34), 200),
    "tristable_inner": _row((20, 20, 40, 20), (4.19, 1.32), 100),
    "bistable": _row((20, 20, 76, 20), (4.19, 1.44), 1100),
}

#: K2c of the Table 4.1 bistable (N m/rad): 2 x its energy barrier / mu2(L1)^2 at K3 = 1.1.
_K2C_BISTABLE = 0.004533474826257737

#: The nearest designs found (see the module docstring): keyword arguments of
#: :func:`table_4_1_module`. Only Segment II is changed: K3 halved, and K2 added.
CYCLE_DESIGNS = {
    "cycle_2_backward": {"k2": (0.0, 0.0, 0.0), "k3_scale": (1.0, 1.0, 0.5)},
    "cycle_1_forward": {"k2": (0.0, 0.0, 0.6 * _K2C_BISTABLE * 0.5), "k3_scale": (1.0, 1.0, 0.5)},
}


def table_4_1_module(k2=(0.0, 0.0, 0.0), k3_scale=(1.0, 1.0, 1.0)) -> DrivingModule:
    """The Table 4.1 driving module with K2 (outer, inner, bistable), N m/rad.

    ``k3_scale`` multiplies the printed K3 values (for design searches).
    """
    require(len(k2) == 3 and all(math.isfinite(v) and v >= 0 for v in k2), "k2", k2,
            "three values >= 0 N m/rad (outer, inner, bistable)")
    require(len(k3_scale) == 3 and all(math.isfinite(v) and v > 0 for v in k3_scale),
            "k3_scale", k3_scale, "three positive factors")
    mechs = []
    for key, k, s in zip(("tristable_outer", "tristable_inner", "bistable"), k2, k3_scale):
        r = TABLE_4_1[key]
        mechs.append(SliderCrankBistable(r["links"], r["theta"][0], r["k3"] * s, k))
    return DrivingModule(NestedTristable(mechs[0], mechs[1]), mechs[2])
