"""Systematic search for ONE driving module with both of Figure 4.2's cycles.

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

MuJoCo (:mod:`origami_mj.robots.compliant_crawler.robot`, ``design="bidirectional"``): the same
robot crawls +28.2 mm/cycle through Cycle-1's range and -14.0 mm/cycle through Cycle-2's.

Units: lengths m, angles rad, stiffness N m/rad, energy J, force N.
"""

from __future__ import annotations

import math

import numpy as np


from ...patterns.pattern import require
from .mechanisms import TABLE_4_1, DrivingModule, NestedTristable, SliderCrankBistable

__all__ = ["PARTS", "critical_k2", "design_module", "GridModulePath", "FIGURE_4_2_PATTERN",
           "jump_pattern", "evaluate_design", "interleave_bound", "part_defaults",
           "BIDIRECTIONAL_DESIGN", "bidirectional_module"]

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


def part_defaults():
    """The design parameters' neutral values (each part as Table 4.1 gives it)."""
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
        p = part_defaults()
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
        """The module's total length at grid index ``n``, m."""
        return 2 * self.x0 + self.y0 + n * self.h

    def segments(self, i, j, n):
        """(l_I, l_II), m."""
        return (2 * self.x0 + (i + j) * self.h, self.y0 + (n - i - j) * self.h)

    def descend(self, i, j, n):
        """Relax grid state (i, j) at fixed total-length index ``n`` by steepest descent over
        the 8 neighbours; returns the (i, j) of the local energy minimum reached."""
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
