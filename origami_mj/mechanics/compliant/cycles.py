"""Equilibrium paths and actuation cycles of a Chapter 4 driving module (Section 4.4).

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

from ...patterns.pattern import require
from ..equilibrium_path import EquilibriumPath, trace_path
from .mechanisms import DrivingModule, table_4_1_module

__all__ = ["ModulePaths", "module_paths", "BidirectionalCycles", "bidirectional_cycles",
           "design_search", "ReversalCycle", "reversal_cycle", "reversal_cycles"]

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
