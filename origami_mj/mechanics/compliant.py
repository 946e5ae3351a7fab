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

**Systematic search** (:func:`bidirectional_search`; :func:`design_module` parameters per
mechanism: K3 scale (outer fixed at 1, only ratios matter), K2 = k2_frac x K2c, l2 and
l3 scales with l1 = l4 = 20 mm kept, theta02 offset; the fast grid model
:class:`GridModulePath`, h = 0.1 mm, ~30-60 ms a design against ~30-80 s for
:func:`module_paths` + :func:`reversal_cycles`; seeded, JSON lines, resumable). Runs
(CPU ~650 s in all, serial):

* seed 0: 2000 coarse designs with K3 scales 0.2-5 (log-uniform), k2_frac 0-0.9 (0 with
  p = 0.3), l2, l3 x 0.85-1.15, theta02 +- 0.15 rad, + 1000 refined around the top 10
  (193 s). Jump patterns ('S[..] C[..]': signs of (dl_I, dl_II) per jump, stretch then
  compress): S[-+] C[+-] (the printed table's one backward cycle) 1180, S[+-] C[-+] (one
  forward cycle) 522, S[+-,-+] C[+-,-+] (four jumps with Figure 4.2's directions) 412,
  no jump 229, S[+-,+-] C[-+,-+] 227, S[-+,+-] C[-+,+-] 136, others < 110 each. 559 designs
  have a forward *and* a backward reversal cycle, 412 of them with the four-jump pattern,
  135 with both gaits > 10 mm.
* 1200 more refined around the best 8 (seed 1); a wide run (seed 2: K3 0.1-10, l2 x
  0.5-1.5, l3 x 0.7-1.3, theta02 +- 0.4 rad; 3300 designs, 220 bidirectional); a run in
  the region where :func:`interleave_bound` > 0 (seed 3: inner l2 x 0.4-0.8, Segment II
  l2 x 1.1-1.6 and theta02 -0.5-0; 2300 designs, 279 bidirectional).

**Found**: :data:`BIDIRECTIONAL_DESIGN` (seed 0, coarse candidate c187), ONE module with
all four jumps and both cycles, confirmed with :func:`module_paths` /
:func:`reversal_cycles` at 60, 100 and 160 increments. With 160: stretching, b -> c at
130.6 mm (I 48.2 -> 77.5, II 81.8 -> 53.1) and d -> e at 158.6 mm (I 85.0 -> 75.3,
II 73.1 -> 83.3); compressing, g -> h at 138.1 mm (I 73.0 -> 85.4, II 65.6 -> 52.7) and
i -> j at 96.6 mm (I 43.1 -> 30.2, II 54.0 -> 66.4). Cycle-1 (forward) runs between
96.5 and 130.8 mm, gait 34.3 mm; Cycle-2 (backward) between 138.1 and 158.6 mm, gait
20.5 mm. The single actuator picks the direction by its length range.

**What differs from Figure 4.2**: here l_t(c) < l_t(h) (by 7.8 mm), where Figure 4.2 has
l_t(h) < l_t(c) (Cycle-1 as c -> h -> i, Cycle-2 as h -> c -> d). So the two ranges
barely overlap, and switching means sweeping past the other cycle's jump. No other
candidate did better: of all 1263 bidirectional four-jump designs, the grid model put
l_t(c) above l_t(h) in only 7, by at most 1.5 mm. The one checked in the continuous
model (1.5 mm, seed 2) was a grid artefact: its b -> c lands on the semi-contracted branch.
The others sit at 0.1 mm, one grid step. The reason:

1. c and h lie on one stable branch X (Segment I large, Segment II fully contracted).
   At b, the contracted inner pair loses stability in its antisymmetric mode (one
   inner extends, the other contracts; stiffness 2 E_in'', which the parallel outer
   mechanism does not stiffen). So the gradient flow from b goes to the semi-contracted
   state Y (one inner extended) wherever Y exists. The force drops after the first
   snap, so the second inner cannot snap in the same jump. c is on X only when Y no
   longer exists at l_t(b), i.e. below the l_t at which compressing leaves Y (g):
   l_t(c) = l_t(b) <= l_t(g) = l_t(h). The grid results show exactly that bound.
2. Along Figure 4.2's route (Segment II extended at g), geometry alone bounds
   l_t(c) - l_t(h) (:func:`interleave_bound`). l_I(b) <= 2 x* (x* the inner's
   contracted-side spinodal) and l_II(b) <= its stop. At g, one inner is at or above
   its lower stop, the other past its extended spinodal, and Segment II past its own
   extended spinodal. That gives -9.1 mm for Table 4.1's geometry, for any K2 and K3.

So Figure 4.2's order would need b -> c to overshoot an existing local minimum: dynamics
(inertia), not the quasi-static model of Appendix B.

MuJoCo (:mod:`origami_mj.robots.compliant_crawler`, ``design="bidirectional"``): the same
robot crawls +28.2 mm/cycle through Cycle-1's range and -14.0 mm/cycle through Cycle-2's.

The inner pair's symmetric split (a = l_I / 2) is often a saddle that a symmetric
minimiser never leaves; ``trace_path(escape_saddles=True)`` steps off it (an
imperfection), which is what makes one inner mechanism snap before the other.

Cycles are found by :func:`reversal_cycle` (reverse the actuator right after every jump
until the jumps repeat), which is how Cycle-1 and Cycle-2 are run; switching between
them is reversing the actuator between l_t(h) and l_t(c) (Section 4.4).

Units: lengths m, angles rad, stiffness N m/rad, energy J, force N.
"""

from __future__ import annotations

import contextlib
import math
from dataclasses import dataclass, field

import numpy as np
from scipy import optimize

from origami_mj.atomic import append_line

from ..patterns.pattern import require
from .equilibrium_path import EquilibriumPath, Segment, trace_path

__all__ = ["SliderCrankBistable", "NestedTristable", "DrivingModule", "TABLE_4_1",
           "CYCLE_DESIGNS", "table_4_1_module", "module_paths",
           "BidirectionalCycles", "bidirectional_cycles", "design_search", "ReversalCycle",
           "reversal_cycle", "reversal_cycles", "PARTS", "critical_k2", "design_module",
           "GridModulePath", "FIGURE_4_2_PATTERN", "jump_pattern", "evaluate_design",
           "SEARCH_RANGES", "sample_designs", "run_candidates", "refine_candidates",
           "interleave_bound", "BIDIRECTIONAL_DESIGN", "bidirectional_module",
           "bidirectional_search"]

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


def bidirectional_cycles(paths: ModulePaths, min_jump: float = 3e-3,
                         require_interleave: bool = True) -> BidirectionalCycles:
    """Identify Figure 4.2's four jumps and two cycles in the module sweeps.

    Valid when each sweep has exactly two jumps (segment moves > ``min_jump`` m) with the
    pattern of Section 4.3: stretching, b -> c extends Segment I and contracts Segment II,
    then d -> e contracts Segment I and extends Segment II; compressing, g -> h extends
    Segment I and contracts Segment II, then i -> j contracts Segment I and extends
    Segment II; and the jumps interleave as l_t(j) < l_t(h) < l_t(c) < l_t(e).
    ``require_interleave=False`` only asks l_t(j) < l_t(h), l_t(c) < l_t(e) (both cycles
    exist, the switching interval (h, c) may be empty: see :data:`BIDIRECTIONAL_DESIGN`).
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
    if require_interleave and not lt["j"] < lt["h"] < lt["c"] < lt["e"]:
        why.append("jumps do not interleave as l_t(j) < l_t(h) < l_t(c) < l_t(e)")
    if not require_interleave and not (lt["j"] < lt["h"] and lt["j"] < lt["c"] < lt["e"]
                                       and lt["h"] < lt["e"]):
        why.append("jumps do not order as l_t(j) < l_t(h), l_t(c) < l_t(e)")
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


# ---- systematic bidirectional design search ------------------------------------------

#: The three mechanisms of a driving module, in the order of the design parameters.
PARTS = ("tristable_outer", "tristable_inner", "bistable")


def critical_k2(mech: SliderCrankBistable, n_grid: int = 2001) -> float:
    """K2c = 2 E_barrier / mu2(L1)^2 of ``mech`` (its K3, K2 = 0), N m/rad.

    With K2 = K2c the extended state's energy rises to the K2 = 0 barrier, i.e. K2 of
    order K2c removes the extended state; designs give K2 as a fraction of K2c.
    """
    m0 = SliderCrankBistable(mech.links, mech.theta02, mech.k3, 0.0, mech.wall)
    L0, L1 = m0.contracted_length, m0.extended_length
    barrier = float(np.max(m0.energy(np.linspace(L0, L1, n_grid))))
    mu2 = float(m0.angles(L1)[0]) - m0.theta02
    return 2.0 * barrier / mu2 ** 2


def _part_defaults():
    return {"k3_scale": 1.0, "k2_frac": 0.0, "l2_scale": 1.0, "l3_scale": 1.0,
            "dtheta02": 0.0}


def design_module(params: dict) -> DrivingModule:
    """A driving module near Table 4.1 from design parameters.

    ``params`` maps each of :data:`PARTS` to a dict (missing keys: Table 4.1) with
    ``k3_scale`` (factor on the printed K3), ``k2_frac`` (K2 as a fraction of the part's
    own :func:`critical_k2` at its scaled K3 and new geometry), ``l2_scale`` and
    ``l3_scale`` (factors on l2, l3; l1 = l4 = 20 mm kept, so d = 0) and ``dtheta02``
    (rad, added to theta02 = 4.19; theta03 follows from the closure). Raises
    ``ValueError`` for a geometry that does not close or nest.
    """
    mechs = []
    for key in PARTS:
        p = _part_defaults()
        p.update(params.get(key, {}))
        r = TABLE_4_1[key]
        l1, l2, l3, l4 = r["links"]
        links = (l1, l2 * p["l2_scale"], l3 * p["l3_scale"], l4)
        m = SliderCrankBistable(links, r["theta"][0] + p["dtheta02"], r["k3"] * p["k3_scale"])
        if p["k2_frac"] > 0:
            m = SliderCrankBistable(links, m.theta02, m.k3, p["k2_frac"] * critical_k2(m))
        mechs.append(m)
    return DrivingModule(NestedTristable(mechs[0], mechs[1]), mechs[2])


_NB8 = ((1, 0), (-1, 0), (0, 1), (0, -1), (1, -1), (-1, 1), (1, 1), (-1, -1))


class GridModulePath:
    """Fast quasi-static tracer of a driving module on a uniform length grid.

    The inner lengths a = x0 + i h, b = x0 + j h and Segment II's c = y0 + k h share
    the step h, so the total length is indexed by n = i + j + k and each element's
    energy is a precomputed table (the outer mechanism at a + b). At every increment of
    n the state is relaxed by discrete steepest descent over the 8 neighbours (i +- 1,
    j +- 1) at fixed n (the discrete analogue of ``trace_path``'s gradient flow); a
    jump is an increment that moves l_I or l_II by more than ``min_jump``. About 1000x
    faster than :func:`module_paths` (tens of ms per design at h = 0.1 mm); the search
    uses it and the result is confirmed with :func:`module_paths` / :func:`reversal_cycles`
    (jump lengths agree within ~1 mm for the :data:`CYCLE_DESIGNS`).
    """

    def __init__(self, module: DrivingModule, h: float = 1e-4):
        require(isinstance(module, DrivingModule), "module", module, "a DrivingModule")
        require(0 < h < 5e-3, "h", h, "in (0, 5e-3) m")
        inner, outer, bis = module.tristable.inner, module.tristable.outer, module.bistable
        lo, hi = inner.length_range
        ni = math.floor((hi - lo) / h) + 1
        lo2, hi2 = bis.length_range
        nk = math.floor((hi2 - lo2) / h) + 1
        self.h, self.x0, self.y0, self.ni, self.nk = h, lo, lo2, ni, nk
        self._ein = inner.energy(lo + h * np.arange(ni)).tolist()
        self._eout = outer.energy(2 * lo + h * np.arange(2 * ni - 1)).tolist()
        self._e2 = bis.energy(lo2 + h * np.arange(nk)).tolist()
        self.inner_stable = inner.stable_lengths()
        self.bistable_stable = bis.stable_lengths()
        require(len(self.inner_stable) >= 2 and len(self.bistable_stable) >= 2, "module",
                module, "inner and Segment II mechanisms with two stable states each")
        self.n_range = (self.start(0)[2], self.start(-1)[2])

    def total_length(self, n):
        return 2 * self.x0 + self.y0 + n * self.h

    def segments(self, i, j, n):
        """(l_I, l_II), m."""
        return (2 * self.x0 + (i + j) * self.h, self.y0 + (n - i - j) * self.h)

    def descend(self, i, j, n):
        ein, eout, e2, ni, nk = self._ein, self._eout, self._e2, self.ni, self.nk
        k = n - i - j
        e = ein[i] + ein[j] + eout[i + j] + e2[k] if 0 <= k < nk else math.inf
        while True:
            best = None
            for di, dj in _NB8:
                a, b = i + di, j + dj
                c = n - a - b
                if 0 <= a < ni and 0 <= b < ni and 0 <= c < nk:
                    v = ein[a] + ein[b] + eout[a + b] + e2[c]
                    if v < e - 1e-15 and (best is None or v < best[0]):
                        best = (v, a, b)
            if best is None:
                return i, j
            e, i, j = best

    def start(self, which: int):
        """Grid state (i, j, n) of stable state (0) (which=0) or (1) (which=-1)."""
        clamp = lambda v, m: min(max(v, 0), m - 1)
        i = clamp(round((self.inner_stable[which] - self.x0) / self.h), self.ni)
        k = clamp(round((self.bistable_stable[which] - self.y0) / self.h), self.nk)
        n = 2 * i + k
        i, j = self.descend(i, i, n)
        return i, j, n

    def trace(self, state, n_end, min_jump=3e-3, stop_first=False):
        """Drive n from state's to ``n_end``; (jumps, final state). A jump is a dict with
        ``total_length``, ``before``/``after`` (l_I, l_II) and the landing ``state``."""
        i, j, n = state
        step = 1 if n_end > n else -1
        thr = min_jump / self.h
        jumps = []
        while n != n_end:
            n2 = n + step
            if not 0 <= n2 - i - j < self.nk:  # Segment II at a stop: give the step to I
                i = min(max(i + step, 0), self.ni - 1)
            i2, j2 = self.descend(i, j, n2)
            if max(abs(i2 + j2 - i - j), abs(n2 - i2 - j2 - (n - i - j))) > thr:
                jumps.append({"total_length": self.total_length(n2),
                              "before": self.segments(i, j, n), "after": self.segments(i2, j2, n2),
                              "state": (i2, j2, n2)})
                if stop_first:
                    return jumps, (i2, j2, n2)
            i, j, n = i2, j2, n2
        return jumps, (i, j, n)

    def sweeps(self, min_jump=3e-3):
        """Stretch from state (0) to (1) and compress back: (stretch jumps, compress jumps)."""
        up, _ = self.trace(self.start(0), self.n_range[1], min_jump)
        dn, _ = self.trace(self.start(-1), self.n_range[0], min_jump)
        return up, dn

    def reversal(self, state, first, min_jump=3e-3, max_iter=6):
        """Grid analogue of :func:`reversal_cycle`: a closed cycle dict or None."""
        d, hist = first, []
        for _ in range(2 * max_iter):
            js, _ = self.trace(state, self.n_range[1] if d == "stretch" else self.n_range[0],
                               min_jump, stop_first=True)
            if not js:
                return None
            jm = dict(js[0], direction=d)
            hist.append(jm)
            state = jm["state"]
            if len(hist) >= 4 and hist[-1]["state"] == hist[-3]["state"]:
                s = hist[-1] if hist[-1]["direction"] == "stretch" else hist[-2]
                c = hist[-2] if s is hist[-1] else hist[-1]
                gait = s["total_length"] - c["total_length"]
                if gait <= 0:
                    return None
                return {"direction": "forward" if s["after"][0] > s["before"][0] else "backward",
                        "gait": gait, "stretch_jump": s, "compress_jump": c}
            d = "compress" if d == "stretch" else "stretch"
        return None

    def evaluate(self, min_jump=3e-3) -> dict:
        """Sweeps, their jump pattern and every distinct reversal cycle seeded at a jump."""
        up, dn = self.sweeps(min_jump)
        cycles = []
        for js, first in ((up, "compress"), (dn, "stretch")):
            for jm in js:
                c = self.reversal(jm["state"], first, min_jump)
                if c and not any(
                        abs(c["stretch_jump"]["total_length"] - o["stretch_jump"]["total_length"]) < 2e-3
                        and abs(c["compress_jump"]["total_length"]
                                - o["compress_jump"]["total_length"]) < 2e-3 for o in cycles):
                    cycles.append(c)
        return {"stretch_jumps": up, "compress_jumps": dn, "cycles": cycles}


def _sign_pattern(jumps):
    s = lambda v: "+" if v > 0 else "-"
    return ",".join(s(j["after"][0] - j["before"][0]) + s(j["after"][1] - j["before"][1])
                    for j in jumps)


#: Figure 4.2's jump pattern in :func:`jump_pattern` notation: stretching b -> c
#: (I extends, II contracts) then d -> e (I contracts, II extends); compressing g -> h
#: (I extends, II contracts) then i -> j (I contracts, II extends).
FIGURE_4_2_PATTERN = "S[+-,-+] C[+-,-+]"


def jump_pattern(stretch_jumps, compress_jumps) -> str:
    """'S[..] C[..]': per jump the signs of (dl_I, dl_II), in sweep order."""
    return f"S[{_sign_pattern(stretch_jumps)}] C[{_sign_pattern(compress_jumps)}]"


def _json_jump(j):
    return [round(j["total_length"], 6), [round(v, 6) for v in j["before"]],
            [round(v, 6) for v in j["after"]]]


def evaluate_design(params: dict, h: float = 1e-4) -> dict:
    """Grid-model evaluation of one :func:`design_module` design (JSON-ready dict).

    Keys: ``valid`` (geometry/stability ok), ``pattern`` (:func:`jump_pattern`),
    ``jumps`` [n_stretch, n_compress], ``figure_4_2`` (the pattern is
    :data:`FIGURE_4_2_PATTERN` and the jumps interleave l_t(j) < l_t(h) < l_t(c) < l_t(e)),
    ``interleave_margin`` (the smallest of those three gaps, m, for that pattern, else None),
    ``interleave_bound`` (:func:`interleave_bound`, m),
    ``stretch_jumps`` / ``compress_jumps`` ([l_t, before, after], m), ``cycles``
    ([direction, gait, l_t stretch jump, l_t compress jump], m), ``bidirectional``
    (a forward and a backward cycle) and ``score`` (for ranking near-misses).
    """
    try:
        mod = design_module(params)
        bound = interleave_bound(mod)
        g = GridModulePath(mod, h)
        r = g.evaluate()
    except (ValueError, ZeroDivisionError, IndexError) as exc:
        return {"valid": False, "error": str(exc)[:200], "score": -1.0}
    up, dn, cyc = r["stretch_jumps"], r["compress_jumps"], r["cycles"]
    pat = jump_pattern(up, dn)
    # interleave margin min(l_t(h) - l_t(j), l_t(c) - l_t(h), l_t(e) - l_t(c)) (m)
    margin = None
    if pat == FIGURE_4_2_PATTERN:
        lc, le = up[0]["total_length"], up[1]["total_length"]
        lh, lj = dn[0]["total_length"], dn[1]["total_length"]
        margin = min(lh - lj, lc - lh, le - lc)
    fig = margin is not None and margin > 0
    dirs = sorted({c["direction"] for c in cyc})
    # near-miss score: matched Figure 4.2 jump types (in order) + cycle directions
    want_s, want_c = ["+-", "-+"], ["+-", "-+"]
    got_s, got_c = _sign_pattern(up).split(","), _sign_pattern(dn).split(",")
    match = sum(w in got_s for w in want_s) + sum(w in got_c for w in want_c)
    score = match + 2 * len(dirs) + 8 * (len(dirs) == 2)
    if margin is not None:  # Figure 4.2's signs: reward the interleave (4+ when it holds)
        score += 2.0 * (1.0 + math.tanh(margin / 5e-3))
        if fig and len(dirs) == 2:  # and the robustness: smallest margin or gait
            robust = min([margin] + [c["gait"] for c in cyc])
            score += 2.0 + 2.0 * math.tanh(robust / 5e-3)
    return {"valid": True, "pattern": pat, "jumps": [len(up), len(dn)], "figure_4_2": bool(fig),
            "interleave_margin": None if margin is None else round(margin, 6),
            "interleave_bound": round(bound, 6),
            "stretch_jumps": [_json_jump(j) for j in up],
            "compress_jumps": [_json_jump(j) for j in dn],
            "cycles": [[c["direction"], round(c["gait"], 6),
                        round(c["stretch_jump"]["total_length"], 6),
                        round(c["compress_jump"]["total_length"], 6)] for c in cyc],
            "bidirectional": len(dirs) == 2, "score": float(score)}


#: Coarse search ranges of :func:`bidirectional_search` (per part; outer K3 fixed at 1
#: since only stiffness ratios matter): (low, high); K3 scales log-uniform.
SEARCH_RANGES = {
    "k3_scale": (0.2, 5.0),
    "k2_frac": (0.0, 0.9),
    "l2_scale": (0.85, 1.15),
    "l3_scale": (0.85, 1.15),
    "dtheta02": (-0.15, 0.15),
}


def sample_designs(rng: np.random.Generator, n: int, ranges: dict | None = None,
                   around: dict | None = None, spread: float = 0.25,
                   geometry: bool = True, part_ranges: dict | None = None) -> list:
    """``n`` random designs: uniform in ``ranges`` (K3 log-uniform, K2 zero with p = 0.3),
    or, with ``around``, Gaussian perturbations of that design (sigma = ``spread`` x the
    range width, K3 by a log-normal factor), clipped to the ranges. ``geometry=False``
    keeps Table 4.1's links and angles. ``part_ranges`` {part: {key: (lo, hi)}} overrides
    the ranges of one part."""
    R0 = dict(SEARCH_RANGES, **(ranges or {}))
    out = []
    for _ in range(n):
        d = {}
        for part in PARTS:
            p = {}
            R = dict(R0, **(part_ranges or {}).get(part, {}))
            base = (around or {}).get(part, _part_defaults()) if around else None
            for key, (lo, hi) in R.items():
                if not geometry and key in ("l2_scale", "l3_scale", "dtheta02"):
                    continue
                if key == "k3_scale":
                    if part == "tristable_outer":
                        continue
                    if base is None:
                        v = math.exp(rng.uniform(math.log(lo), math.log(hi)))
                    else:
                        v = base.get(key, 1.0) * math.exp(rng.normal(0, spread))
                elif base is None:
                    v = 0.0 if key == "k2_frac" and rng.random() < 0.3 else rng.uniform(lo, hi)
                else:
                    v = base.get(key, _part_defaults()[key]) + rng.normal(0, spread * (hi - lo))
                p[key] = float(min(max(v, lo), hi))
            d[part] = p
        out.append(d)
    return out


def _eval_entry(args):
    cid, params, h = args
    r = evaluate_design(params, h)
    return dict({"id": cid, "params": params}, **r)


def run_candidates(candidates, path=None, h: float = 1e-4, progress: bool = False,
                   workers: int = 1, desc: str = "bidirectional search") -> list:
    """Evaluate ``candidates`` [(id, params), ...], appending each result as a JSON line
    to ``path`` and skipping ids already there (resume). Returns all results for the ids.
    ``workers`` <= 2 processes (1: serial)."""
    import json
    import os
    require(1 <= workers <= 2, "workers", workers, "1 or 2")
    done = {}
    if path is not None and os.path.exists(path):
        with open(path) as f:
            for line in f:
                line = line.strip()
                if line:
                    try:
                        r = json.loads(line)
                    except json.JSONDecodeError:
                        continue  # a line cut by an interrupted run
                    done[r["id"]] = r
    todo = [(cid, p, h) for cid, p in candidates if cid not in done]
    with contextlib.ExitStack() as stack:
        if workers == 1:
            it = map(_eval_entry, todo)
        else:
            import multiprocessing as mp
            pool = stack.enter_context(mp.get_context("spawn").Pool(workers))
            it = pool.imap(_eval_entry, todo, chunksize=8)
        if progress:
            from tqdm import tqdm
            it = tqdm(it, total=len(todo), desc=desc)
        for r in it:
            done[r["id"]] = r
            if path is not None:
                append_line(path, json.dumps(r))  # whole records only
    return [done[cid] for cid, _ in candidates]


def _spinodals(mech: SliderCrankBistable, n_grid: int = 8001):
    """(first, last) zero of d2E/dL2 between the stable states, m."""
    st = mech.stable_lengths()
    L = np.linspace(st[0], st[-1], n_grid)
    k = mech.energy_curvature(L)
    sp = L[1:][np.diff(np.sign(k)) != 0]
    require(len(sp) >= 1, "mech", mech, "a bistable with a spinodal")
    return float(sp[0]), float(sp[-1])


def interleave_bound(module: DrivingModule) -> float:
    """Upper bound (m) on l_t(c) - l_t(h) for Figure 4.2's route (independent of the
    stiffness level; K2 enters only through the spinodals).

    At b the symmetric inner pair of the contracted Segment I loses stability when its
    antisymmetric mode (a up, b down at fixed l_I, stiffness 2 E_in'', which the outer
    mechanism does not stiffen) softens: l_I(b) <= 2 x*, x* the inner's contracted-side
    spinodal; Segment II is at most at its stop l_II,max. At g Segment I is
    semi-contracted (one inner at >= its lower stop, the other past its extended-side
    spinodal y*) and Segment II still on its extended branch (>= its extended spinodal
    s_II). Since c and h lie on one stable branch, l_t(h) < l_t(c) needs
    l_t(g) < l_t(b), so the bound is (2 x* + l_II,max) - (l_in,min + y* + s_II).
    Table 4.1: -9.1 mm: the printed geometry cannot have Figure 4.2's interleave for any
    K2, K3.
    """
    lo_i = module.tristable.inner.length_range[0]
    xs, ys = _spinodals(module.tristable.inner)
    hi2 = module.bistable.length_range[1]
    s2 = _spinodals(module.bistable)[1]
    return (2 * xs + hi2) - (lo_i + ys + s2)


def refine_candidates(results, rng: np.random.Generator, n_refine: int, n_seeds: int,
                      spread: float, prefix: str, geometry: bool = True,
                      part_ranges: dict | None = None) -> list:
    """[(id, params), ...]: ``n_refine`` perturbations (:func:`sample_designs` ``around``)
    of the ``n_seeds`` highest-scoring valid ``results``, ids '<prefix><k>'."""
    ok = sorted((r for r in results if r.get("valid")), key=lambda r: -r["score"])[:n_seeds]
    if not ok or n_refine <= 0:
        return []
    per = max(1, n_refine // len(ok))
    cands = []
    for s in ok:
        for p in sample_designs(rng, per, around=s["params"], spread=spread, geometry=geometry,
                                part_ranges=part_ranges):
            cands.append((f"{prefix}{len(cands)}", p))
    return cands


def bidirectional_search(n_coarse: int = 2000, n_refine: int = 1000, n_seeds: int = 10,
                         seed: int = 0, path=None, h: float = 1e-4, geometry: bool = True,
                         progress: bool = False, workers: int = 1, rounds: int = 2,
                         spread: float = 0.15, part_ranges: dict | None = None) -> dict:
    """Coarse random search + refinement around the best near-misses (seeded, resumable).

    Stage 0: ``n_coarse`` designs from :func:`sample_designs`. Each refinement round
    perturbs the ``n_seeds`` highest-scoring designs so far (``n_refine`` designs in all,
    ``spread`` shrinking by half per round). Ids ('c<k>', 'r<round>_<k>') and the
    candidates are fixed by ``seed``, so a run with the same arguments resumes from the
    JSON lines in ``path``. Returns {'results', 'found' (bidirectional and Figure 4.2),
    'bidirectional' (a forward and a backward cycle), 'patterns' (counts), 'best'}.
    """
    from collections import Counter
    rng = np.random.default_rng(seed)
    coarse = [(f"c{k}", p) for k, p in enumerate(sample_designs(
        rng, n_coarse, geometry=geometry, part_ranges=part_ranges))]
    results = run_candidates(coarse, path, h, progress, workers, "coarse")
    for rd in range(rounds):
        cands = refine_candidates(results, rng, n_refine // rounds, n_seeds, spread / 2 ** rd,
                                  f"r{rd}_", geometry, part_ranges)
        if not cands:
            break
        results = results + run_candidates(cands, path, h, progress, workers, f"refine {rd}")
    valid = [r for r in results if r.get("valid")]
    pats = Counter(r["pattern"] for r in valid)
    found = [r for r in valid if r["bidirectional"] and r["figure_4_2"]]
    bidir = [r for r in valid if r["bidirectional"]]
    best = max(valid, key=lambda r: r["score"]) if valid else None
    return {"results": results, "n_valid": len(valid), "found": found, "bidirectional": bidir,
            "patterns": dict(pats.most_common()), "best": best}


#: ONE design with both cycles (:func:`bidirectional_search`, seed 0, coarse candidate
#: 'c187', parameters rounded to 4 decimals), :func:`design_module` parameters. Differs
#: from Table 4.1 by: K3 of the inner mechanisms x 0.53 and of Segment II x 0.30 (so
#: Segment I yields first on stretching and Segment II's snap-through forces sit inside
#: Segment I's); K2 of Segment II 0.60 K2c (1.1e-3 N m/rad, tilting its wells: the
#: extended one shallower, which gives the compressing jump g -> h) and of the outer
#: 0.12 K2c; l2 x 1.08/1.09/0.86, l3 x 0.86/0.90/0.90 and theta02 shifted by
#: -0.088/-0.012/+0.037 rad (outer/inner/Segment II). Its four jumps have Figure 4.2's
#: segment directions but l_t(c) < l_t(h) (see the module docstring: Figure 4.2's
#: l_t(h) < l_t(c) is not reachable quasi-statically).
BIDIRECTIONAL_DESIGN = {
    "tristable_outer": {"k2_frac": 0.1155, "l2_scale": 1.0835, "l3_scale": 0.8575,
                        "dtheta02": -0.0877},
    "tristable_inner": {"k3_scale": 0.5262, "k2_frac": 0.0, "l2_scale": 1.0885,
                        "l3_scale": 0.9021, "dtheta02": -0.0118},
    "bistable": {"k3_scale": 0.3033, "k2_frac": 0.6041, "l2_scale": 0.8647,
                 "l3_scale": 0.9039, "dtheta02": 0.0374},
}


def bidirectional_module() -> DrivingModule:
    """The driving module of :data:`BIDIRECTIONAL_DESIGN`."""
    return design_module(BIDIRECTIONAL_DESIGN)
