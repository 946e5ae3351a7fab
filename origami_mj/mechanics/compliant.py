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

**What the printed table gives** (K2 = 0): one jump while stretching (l_t = 172 mm:
Segment I 98.9 -> 79.5 mm, Segment II 72.4 -> 92.6 mm) and one while compressing
(l_t = 110 mm: I 43.8 -> 51.0, II 66.8 -> 58.9), i.e. *one* actuation cycle of gait 62 mm
whose stretching jump shortens Segment I (the "backward" sense), not the four jumps and
two cycles of Figure 4.2. Segment I's first force peak (0.93 N) lies below Segment II's
(1.07 N), so Segment I, not II, yields first on stretching, contrary to Figure 4.2.

**Design search** (:func:`design_search`, :data:`CYCLE_DESIGNS`, 120 increments): halving
Segment II's K3 (K_b = 550) makes it yield first; then with K2 = 0 the module has the
backward Cycle-2 (h -> c -> d -> e -> g -> h: stretch jump d -> e at 176 mm, I 95.6 -> 82.4,
II 79.6 -> 93.6; compress jump g -> h at 151 mm, I 80.5 -> 93.5, II 71.3 -> 57.5; gait
25 mm), and with K2_II = 0.6 K2c (K2c = 2 E_barrier / mu2(L1)^2 of the bistable, i.e.
K2_II = 1.36e-3 N m/rad) the forward Cycle-1 (j -> b -> c -> h -> i -> j: b -> c at 152 mm,
I 61.5 -> 94.3, II 89.6 -> 57.5; i -> j at 112 mm, I 53.4 -> 42.5, II 59.2 -> 69.4; gait
40 mm): each with exactly the jump pattern Figure 4.2 describes. In the neighbourhood
searched (K3 scales 0.4-1.25 and K2 from 0 to 0.9 K2c for each mechanism, about 70
designs) no single parameter set had both cycles at once, consistent with the text's
remark that the viable design space is "very narrow".

The inner pair's symmetric split (a = l_I / 2) is often a saddle that a symmetric
minimiser never leaves; ``trace_path(escape_saddles=True)`` steps off it (an
imperfection), which is what makes one inner mechanism snap before the other.

Cycles are found by :func:`reversal_cycle` (reverse the actuator right after every jump
until the jumps repeat), which is how Cycle-1 and Cycle-2 are run; switching between
them is reversing the actuator between l_t(h) and l_t(c) (Section 4.4).

Units: lengths m, angles rad, stiffness N m/rad, energy J, force N.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy import optimize

from ..patterns.pattern import require
from .equilibrium_path import EquilibriumPath, Segment, trace_path

__all__ = ["SliderCrankBistable", "NestedTristable", "DrivingModule", "TABLE_4_1",
           "CYCLE_DESIGNS", "table_4_1_module", "module_paths",
           "BidirectionalCycles", "bidirectional_cycles", "design_search", "ReversalCycle",
           "reversal_cycle", "reversal_cycles"]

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


@dataclass
class ModulePaths:
    """Stretch and compress sweeps of a driving module; ``lengths`` columns (l_I, l_II)."""

    stretch: EquilibriumPath
    compress: EquilibriumPath
    stretch_lengths: np.ndarray
    compress_lengths: np.ndarray


def module_paths(module: DrivingModule, n_increments: int = 400, jump_move: float = 1e-3,
                 **kw) -> ModulePaths:
    """Appendix B sweeps of the driving module, from (0,0) up to (1,1) and back.

    The start states are the stable states of each segment (state (0): the shortest,
    state (1): the longest); the total length runs between their sums (Eq. B.10).
    An increment that moves an element by more than ``jump_move`` (m) is treated as a
    possible jump (redone by gradient flow; ``trace_path``'s ``jump_factor`` is set to
    jump_move / dl_t, so detection does not depend on the increment).
    """
    require(isinstance(module, DrivingModule), "module", module, "a DrivingModule")
    require(isinstance(n_increments, (int, np.integer)) and n_increments >= 2, "n_increments",
            n_increments, "an integer >= 2")
    segs, coup = module.elements()
    st_I = module.tristable.stable_states()
    st_II = module.bistable.stable_lengths()
    require(len(st_I) >= 2 and len(st_II) >= 2, "module", module,
            "segments with at least two stable states each")
    (LI0, a0), (LI1, a1) = st_I[0], st_I[-1]
    start0 = np.array([a0, LI0 - a0, st_II[0]])
    start1 = np.array([a1, LI1 - a1, st_II[-1]])
    grid = np.linspace(start0.sum(), start1.sum(), n_increments + 1)
    kw.setdefault("jump_factor", max(2.0, jump_move / (grid[1] - grid[0])))
    up = trace_path(segs, grid, start0, coupling=coup, direction="stretch", **kw)
    down = trace_path(segs, grid[::-1], start1, coupling=coup, direction="compress", **kw)
    f = lambda p: np.c_[p.lengths[:, 0] + p.lengths[:, 1], p.lengths[:, 2]]
    return ModulePaths(up, down, f(up), f(down))


def _jumps(path, lengths, min_size):
    """Jumps of a module sweep as dicts, keeping those where a segment moves > min_size."""
    out = []
    for j in path.jumps:
        b, a = lengths[j - 1], lengths[j]
        if np.max(np.abs(a - b)) > min_size:
            out.append({"index": int(j), "total_length": float(path.total_length[j]),
                        "before": tuple(float(v) for v in b), "after": tuple(float(v) for v in a)})
    return out


@dataclass
class BidirectionalCycles:
    """Figure 4.2(b): the four jumps and the two actuation cycles.

    ``points`` a..j are dicts {'total_length', 'lengths': (l_I, l_II)} (m) as labelled in
    Section 4.3: stretch a -> j -> b -> c -> d -> e -> f (jumps b -> c, d -> e), compress
    f -> e -> g -> h -> i -> j -> a (jumps g -> h, i -> j). Cycle-1 (forward)
    j -> b -> c -> h -> i -> j, Cycle-2 (backward) h -> c -> d -> e -> g -> h. Gait lengths
    (m): forward = l_t(b -> c) - l_t(i -> j), backward = l_t(d -> e) - l_t(g -> h). The
    direction switches by reversing the actuator between l_t(h) and l_t(c): stretching on
    from h continues into Cycle-2, compressing on from c into Cycle-1.
    """

    valid: bool
    reason: str
    stretch_jumps: list
    compress_jumps: list
    points: dict = field(default_factory=dict)
    forward_gait: float = float("nan")
    backward_gait: float = float("nan")
    switch_interval: tuple = (float("nan"), float("nan"))


def bidirectional_cycles(paths: ModulePaths, min_jump: float = 3e-3) -> BidirectionalCycles:
    """Identify Figure 4.2's four jumps and two cycles in the module sweeps.

    Valid when each sweep has exactly two jumps (segment moves > ``min_jump`` m) with the
    pattern of Section 4.3: stretching, b -> c extends Segment I and contracts Segment II,
    then d -> e contracts Segment I and extends Segment II; compressing, g -> h extends
    Segment I and contracts Segment II, then i -> j contracts Segment I and extends
    Segment II; and the jumps interleave as l_t(j) < l_t(h) < l_t(c) < l_t(e).
    """
    up = _jumps(paths.stretch, paths.stretch_lengths, min_jump)
    dn = _jumps(paths.compress, paths.compress_lengths, min_jump)
    res = BidirectionalCycles(False, "", up, dn)
    pa = lambda p, L, k: {"total_length": float(p.total_length[k]),
                          "lengths": tuple(float(v) for v in L[k])}
    res.points["a"] = pa(paths.stretch, paths.stretch_lengths, 0)
    res.points["f"] = pa(paths.stretch, paths.stretch_lengths, -1)
    if len(up) != 2 or len(dn) != 2:
        res.reason = f"{len(up)} jumps while stretching and {len(dn)} while compressing (need 2 + 2)"
        return res
    (b_c, d_e), (g_h, i_j) = up, dn
    sign = lambda jmp: (np.sign(jmp["after"][0] - jmp["before"][0]),
                        np.sign(jmp["after"][1] - jmp["before"][1]))
    why = []
    for name, jmp, want in (("b->c", b_c, (1, -1)), ("d->e", d_e, (-1, 1)),
                            ("g->h", g_h, (1, -1)), ("i->j", i_j, (-1, 1))):
        if sign(jmp) != want:
            why.append(f"jump {name} moves the segments the wrong way")
    res.points.update({
        "b": {"total_length": b_c["total_length"], "lengths": b_c["before"]},
        "c": {"total_length": b_c["total_length"], "lengths": b_c["after"]},
        "d": {"total_length": d_e["total_length"], "lengths": d_e["before"]},
        "e": {"total_length": d_e["total_length"], "lengths": d_e["after"]},
        "g": {"total_length": g_h["total_length"], "lengths": g_h["before"]},
        "h": {"total_length": g_h["total_length"], "lengths": g_h["after"]},
        "i": {"total_length": i_j["total_length"], "lengths": i_j["before"]},
        "j": {"total_length": i_j["total_length"], "lengths": i_j["after"]},
    })
    lt = {k: v["total_length"] for k, v in res.points.items()}
    if not lt["j"] < lt["h"] < lt["c"] < lt["e"]:
        why.append("jumps do not interleave as l_t(j) < l_t(h) < l_t(c) < l_t(e)")
    res.forward_gait = lt["c"] - lt["j"]
    res.backward_gait = lt["e"] - lt["h"]
    res.switch_interval = (lt["h"], lt["c"])
    res.valid = not why
    res.reason = "ok" if res.valid else "; ".join(why)
    return res


def design_search(candidates, n_increments: int = 120, progress: bool = False) -> list:
    """Small design search around Table 4.1 for a bidirectional module.

    ``candidates``: list of dicts {'k2': (K2_outer, K2_inner, K2_bistable) N m/rad,
    'k3_scale': (3 factors on the printed K3)}. For each, returns a dict with the inputs,
    ``jumps`` (stretch, compress) counts, ``figure_4_2`` (the strict four-jump labelling
    of :func:`bidirectional_cycles` holds), ``cycles`` [(direction, gait m), ...] from
    :func:`reversal_cycles` and ``bidirectional`` (a forward and a backward cycle exist).
    """
    require(len(candidates) > 0, "candidates", candidates, "a non-empty list")
    it = candidates
    if progress:
        from tqdm import tqdm
        it = tqdm(candidates, desc="compliant design search")
    out = []
    for c in it:
        k2 = tuple(c.get("k2", (0.0, 0.0, 0.0)))
        sc = tuple(c.get("k3_scale", (1.0, 1.0, 1.0)))
        mod = table_4_1_module(k2, sc)
        P = module_paths(mod, n_increments)
        bc = bidirectional_cycles(P)
        cyc = reversal_cycles(mod, P, n_increments)
        dirs = {x.direction for x in cyc}
        out.append({"k2": k2, "k3_scale": sc,
                    "jumps": (len(bc.stretch_jumps), len(bc.compress_jumps)),
                    "figure_4_2": bc.valid, "reason": bc.reason,
                    "cycles": [(x.direction, x.gait_length) for x in cyc],
                    "bidirectional": dirs == {"forward", "backward"}})
    return out


@dataclass
class ReversalCycle:
    """A limit cycle of reversing the actuator right after each jump.

    Start at a state on the path, stretch until the first jump, compress until the first
    jump, and repeat; ``closed`` when the jumps repeat (same l_t within one increment and
    the same landing states within ``tol``). ``stretch_jump`` / ``compress_jump`` are
    dicts like :func:`bidirectional_cycles`' jumps (lengths (l_I, l_II), m). The gait
    length is l_t(stretch jump) - l_t(compress jump) (m); ``direction`` is "forward" when
    the stretching jump extends Segment I (as in Cycle-1 and Chapter 3), else "backward".
    """

    closed: bool
    stretch_jump: dict
    compress_jump: dict
    gait_length: float
    direction: str
    iterations: int


def _first_jump(segs, coup, x0, lt0, lt1, dlt, jump_move, min_size):
    n = max(2, int(math.ceil(abs(lt1 - lt0) / dlt)))
    grid = np.linspace(lt0, lt1, n + 1)
    p = trace_path(segs, grid, x0, coupling=coup,
                   jump_factor=max(2.0, jump_move / abs(grid[1] - grid[0])))
    L = np.c_[p.lengths[:, 0] + p.lengths[:, 1], p.lengths[:, 2]]
    for j in p.jumps:
        if np.max(np.abs(L[j] - L[j - 1])) > min_size:
            return {"index": int(j), "total_length": float(grid[j]),
                    "before": tuple(float(v) for v in L[j - 1]),
                    "after": tuple(float(v) for v in L[j]), "state": p.lengths[j].copy()}
    return None


def reversal_cycle(module: DrivingModule, state, total_length: float, first: str = "stretch",
                   n_increments: int = 240, jump_move: float = 1e-3, min_jump: float = 3e-3,
                   max_iter: int = 4, tol: float = 1e-3) -> ReversalCycle:
    """Reverse the actuator after every jump, from element lengths ``state`` at ``total_length``.

    ``state`` is (a, l_I - a, l_II) (the inner split, m); ``first`` is the first sweep
    direction. The increment is (l_t,max - l_t,min) / n_increments of the module.
    """
    require(first in ("stretch", "compress"), "first", first, "'stretch' or 'compress'")
    segs, coup = module.elements()
    st_I, st_II = module.tristable.stable_states(), module.bistable.stable_lengths()
    lt_min = st_I[0][0] + st_II[0]
    lt_max = st_I[-1][0] + st_II[-1]
    dlt = (lt_max - lt_min) / n_increments
    x, lt = np.asarray(state, dtype=float), float(total_length)
    require(x.shape == (3,) and abs(x.sum() - lt) < 1e-9, "state", state,
            f"(a, l_I - a, l_II) summing to total_length = {lt}")
    order = ["stretch", "compress"] if first == "stretch" else ["compress", "stretch"]
    hist = []
    for it in range(2 * max_iter):
        d = order[it % 2]
        end = lt_max if d == "stretch" else lt_min
        jmp = _first_jump(segs, coup, x, lt, end, dlt, jump_move, min_jump)
        if jmp is None:
            return ReversalCycle(False, {}, {}, float("nan"), "", it)
        jmp["direction"] = d
        hist.append(jmp)
        x, lt = jmp["state"], jmp["total_length"]
        if len(hist) >= 4:
            a, b = hist[-1], hist[-3]
            if (abs(a["total_length"] - b["total_length"]) <= 1.01 * dlt
                    and np.max(np.abs(np.subtract(a["after"], b["after"]))) < tol):
                s = hist[-1] if hist[-1]["direction"] == "stretch" else hist[-2]
                c = hist[-2] if s is hist[-1] else hist[-1]
                clean = lambda j: {k: v for k, v in j.items() if k != "state"}
                gait = s["total_length"] - c["total_length"]
                direction = "forward" if s["after"][0] > s["before"][0] else "backward"
                return ReversalCycle(gait > 0, clean(s), clean(c), float(gait), direction, it + 1)
    return ReversalCycle(False, {}, {}, float("nan"), "", 2 * max_iter)


def reversal_cycles(module: DrivingModule, paths: ModulePaths | None = None,
                    n_increments: int = 240, **kw) -> list:
    """Every distinct closed :class:`ReversalCycle` seeded at a jump landing of the sweeps.

    A jump reached while stretching seeds a cycle that compresses first, one reached
    while compressing a cycle that stretches first. A module is *bidirectional* when it
    has a forward and a backward cycle (Figure 4.2's Cycle-1 and Cycle-2).
    """
    if paths is None:
        paths = module_paths(module, n_increments)
    seeds = []
    for p, first in ((paths.stretch, "compress"), (paths.compress, "stretch")):
        L = np.c_[p.lengths[:, 0] + p.lengths[:, 1], p.lengths[:, 2]]
        for j in p.jumps:
            if np.max(np.abs(L[j] - L[j - 1])) > kw.get("min_jump", 3e-3):
                seeds.append((p.lengths[j].copy(), float(p.total_length[j]), first))
    out = []
    for x, lt, first in seeds:
        cyc = reversal_cycle(module, x, lt, first, n_increments, **kw)
        if cyc.closed and not any(
                abs(cyc.stretch_jump["total_length"] - o.stretch_jump["total_length"]) < 2e-3
                and abs(cyc.compress_jump["total_length"] - o.compress_jump["total_length"]) < 2e-3
                for o in out):
            out.append(cyc)
    return out
