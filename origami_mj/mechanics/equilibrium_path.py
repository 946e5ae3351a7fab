"""Equilibrium paths of serially connected multistable segments (Appendix B, Section 3.3).

n segments in series share the prescribed total length l_t = sum l_i (Eq. B.8). At each
increment of l_t the path is a *local* minimum of E_t = sum E_i(l_i) over
L = (l_1 .. l_{n-1}), l_n = l_t - sum L, within the bounds l_i,min <= l_i <= l_i,max
(Eq. B.9), found by a local scipy minimiser seeded with the previous increment's
solution (Steps 1-5 of Appendix B). Stretching starts from every segment at its state (0)
(l_t,min = sum l_i(0)) and compressing from state (1) (l_t,max = sum l_i(1)) (Eq. B.10).

When the branch of minima that is being followed ends (a fold), the system snaps. A
quasi-static snap goes where overdamped (gradient-flow) motion takes it, which is not
always where a quasi-Newton step lands, so whenever an increment moves a segment by more
than ``jump_factor`` x |dl_t| the step is redone by a small-step projected steepest
descent from the previous state (steps <= |dl_t|) and then polished; that increment is
recorded as a jump (snap-through).

At a converged interior increment every segment carries the same axial force,
dE_i/dl_i = dE_t/dl_t (force balance), and the reduced Hessian
diag(E_i'') + E_n'' 1 1^T is positive definite (stability); both are recorded.

The actuation cycle of Section 3.3 / 3.4.2 (two-segment module, lambda_I >= lambda_II):
  c -> d : the jump while stretching (Phase II, anchor moves tail -> head),
  f -> g : the jump while compressing (Phase IV, anchor moves head -> tail),
  Phase I = g -> b -> c (stretch path), Phase III = d -> d* -> f (compress path),
  gait length = l_t(c -> d) - l_t(f -> g).

Energies are any callables E_i(l_i) (dimensionless or J, lengths in m); gradients are
used when given (``energy_gradient`` of an object, or a callable), else central
differences.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy import optimize

from ..patterns.pattern import require

__all__ = ["Segment", "as_segment", "EquilibriumPath", "trace_path", "stretch_and_compress",
           "ActuationCycle", "actuation_cycle"]


@dataclass
class Segment:
    """One serial segment: energy E(l), optional dE/dl and d2E/dl2, bounds and stable states.

    Args:
        energy: callable l (m) -> E.
        bounds: (l_min, l_max), m.
        contracted: l_(0), m, the start of the stretch sweep.
        extended: l_(1), m, the start of the compress sweep.
        gradient: callable l -> dE/dl, or None (central differences).
        curvature: callable l -> d2E/dl2, or None (central differences of the gradient).
    """

    energy: object
    bounds: tuple
    contracted: float
    extended: float
    gradient: object = None
    curvature: object = None

    def __post_init__(self):
        lo, hi = (float(v) for v in self.bounds)
        require(math.isfinite(lo) and math.isfinite(hi) and lo < hi, "bounds", self.bounds,
                "(l_min, l_max) with l_min < l_max, m")
        require(lo <= self.contracted <= hi, "contracted", self.contracted, f"in [{lo}, {hi}] m")
        require(lo <= self.extended <= hi, "extended", self.extended, f"in [{lo}, {hi}] m")
        self.bounds = (lo, hi)

    def grad(self, l: float) -> float:
        """dE/dl at ``l`` (m): the given gradient, else central differences of the energy."""
        if self.gradient is not None:
            return float(self.gradient(l))
        h = 1e-7 * (self.bounds[1] - self.bounds[0])
        lo, hi = self.bounds
        a, b = max(l - h, lo), min(l + h, hi)
        return (float(self.energy(b)) - float(self.energy(a))) / (b - a)

    def curv(self, l: float) -> float:
        """d2E/dl2 at ``l`` (m): the given curvature, else central differences of :meth:`grad`."""
        if self.curvature is not None:
            return float(self.curvature(l))
        h = 1e-5 * (self.bounds[1] - self.bounds[0])
        lo, hi = self.bounds
        a, b = max(l - h, lo), min(l + h, hi)
        return (self.grad(b) - self.grad(a)) / (b - a)


def as_segment(obj, margin: float = 1e-9) -> Segment:
    """A :class:`Segment` from a Segment or a bistable ``KreslingSegment``-like object.

    Objects need ``energy``, ``energy_gradient``, ``length_range`` and ``stable_lengths``
    (``energy_curvature`` is used if present); the bounds are ``length_range`` shrunk by
    ``margin`` (relative) to keep away from the infinite-slope ends.
    """
    if isinstance(obj, Segment):
        return obj
    lo, hi = obj.length_range
    w = hi - lo
    states = obj.stable_lengths
    require(len(states) == 2, "segment", obj, "a bistable segment (two stable lengths)")
    blo, bhi = lo + margin * w, hi - margin * w
    # a stable state on the end of the range (e.g. lambda = 1: l_min = L0) is kept inside
    clamp = lambda v: min(max(float(v), blo), bhi)
    return Segment(energy=lambda l, o=obj: float(o.energy(l)),
                   bounds=(blo, bhi),
                   contracted=clamp(states[0]), extended=clamp(states[1]),
                   gradient=lambda l, o=obj: float(o.energy_gradient(l)),
                   curvature=(lambda l, o=obj: float(o.energy_curvature(l)))
                   if hasattr(obj, "energy_curvature") else None)


@dataclass
class EquilibriumPath:
    """One sweep of the total length.

    Attributes (m increments, n segments):
        total_length: (m,) prescribed l_t, m.
        lengths: (m, n) segment lengths l_i, m.
        energy: (m,) E_t.
        force: (m,) common axial force dE_t/dl_t (mean of dE_i/dl_i).
        force_imbalance: (m,) max_i |dE_i/dl_i - force| (0 at exact balance).
        min_stiffness: (m,) smallest eigenvalue of the reduced Hessian (> 0: stable).
        converged: (m,) KKT check passed: |dE_t/dL| <= tol in the interior, and at an
            active bound only a gradient pushing outward (a contact reaction).
        at_bound: (m,) some segment sits on one of its bounds (force balance then holds
            only up to the bound's reaction, so ``force_imbalance`` is not ~0 there).
        jumps: increment indices j where the path jumped between j-1 and j.
        direction: 'stretch' or 'compress'.
    """

    total_length: np.ndarray
    lengths: np.ndarray
    energy: np.ndarray
    force: np.ndarray
    force_imbalance: np.ndarray
    min_stiffness: np.ndarray
    converged: np.ndarray
    at_bound: np.ndarray
    jumps: list = field(default_factory=list)
    direction: str = "stretch"


class _Problem:
    def __init__(self, segments, coupling=None):
        self.segs = segments
        self.n = len(segments)
        self.lo = np.array([s.bounds[0] for s in segments])
        self.hi = np.array([s.bounds[1] for s in segments])
        self.coupling = coupling

    def full(self, x, lt):
        return np.append(x, lt - np.sum(x))

    def feasible(self, x, lt, tol=0.0):
        l = self.full(x, lt)
        return bool(np.all(l >= self.lo - tol) and np.all(l <= self.hi + tol))

    def total_energy(self, l):
        e = sum(float(s.energy(li)) for s, li in zip(self.segs, l))
        if self.coupling is not None:
            e += float(self.coupling.energy(l))
        return e

    def energy(self, x, lt):
        return self.total_energy(self.full(x, lt))

    def seg_grads(self, l):
        """dE_t/dl_i of the total energy (segment energies plus any coupling)."""
        g = np.array([s.grad(li) for s, li in zip(self.segs, l)])
        if self.coupling is not None:
            g = g + np.asarray(self.coupling.gradient(l), dtype=float)
        return g

    def grad(self, x, lt):
        g = self.seg_grads(self.full(x, lt))
        return g[:-1] - g[-1]

    def hessian(self, l):
        """Reduced Hessian P^T H P of E_t in x = l_1..l_{n-1} (l_n = l_t - sum x)."""
        c = np.array([s.curv(li) for s, li in zip(self.segs, l)])
        if self.coupling is None:
            return np.diag(c[:-1]) + c[-1]
        H = np.diag(c) + np.asarray(self.coupling.hessian(l), dtype=float)
        P = np.vstack([np.eye(self.n - 1), -np.ones((1, self.n - 1))])
        return P.T @ H @ P

    def box(self, lt):
        """Bounds of x = l_1..l_{n-1}; for n = 2 the last segment's bounds are folded in."""
        lo, hi = self.lo[:-1].copy(), self.hi[:-1].copy()
        if self.n == 2:
            lo[0] = max(lo[0], lt - self.hi[1])
            hi[0] = min(hi[0], lt - self.lo[1])
        return list(zip(lo, hi))

    def clip(self, x, lt):
        b = np.array(self.box(lt))
        return np.clip(x, b[:, 0], b[:, 1])


def _local_min(prob: _Problem, x0, lt, gtol):
    """Local minimum of E_t from x0 (scipy): L-BFGS-B for two segments, SLSQP otherwise."""
    x0 = prob.clip(np.asarray(x0, dtype=float), lt)
    fun = lambda x: prob.energy(x, lt)
    jac = lambda x: prob.grad(x, lt)
    if prob.n == 2:
        res = optimize.minimize(fun, x0, jac=jac, method="L-BFGS-B", bounds=prob.box(lt),
                                options={"gtol": gtol, "ftol": 1e-15, "maxiter": 500})
    else:
        cons = [{"type": "ineq", "fun": lambda x: lt - np.sum(x) - prob.lo[-1],
                 "jac": lambda x: -np.ones_like(x)},
                {"type": "ineq", "fun": lambda x: prob.hi[-1] - (lt - np.sum(x)),
                 "jac": lambda x: np.ones_like(x)}]
        res = optimize.minimize(fun, x0, jac=jac, method="SLSQP", bounds=prob.box(lt),
                                constraints=cons, options={"ftol": 1e-16, "maxiter": 500})
    return np.asarray(res.x, dtype=float), bool(res.success)


def _descend(prob: _Problem, x0, lt, max_step, gtol, max_iter=200000):
    """Small-step projected steepest descent (discrete gradient flow) from x0.

    Stops at |grad| <= gtol or, once the flow has settled into a basin, when |grad| has
    fallen below 1e-3 of the largest value met on the way (the caller polishes the
    minimum; this keeps ill-conditioned basins, e.g. stiff end stops, from stalling).
    """
    x = prob.clip(np.asarray(x0, dtype=float), lt)
    e = prob.energy(x, lt)
    h = max_step
    gmax = 0.0
    for _ in range(max_iter):
        g = prob.grad(x, lt)
        gn = float(np.linalg.norm(g))
        gmax = max(gmax, gn)
        if gn <= gtol or gn <= 1e-3 * gmax:
            break
        step = min(h, max_step)
        while step > 1e-6 * max_step:
            xt = prob.clip(x - step * g / gn, lt)
            if prob.feasible(xt, lt, 1e-15) and prob.energy(xt, lt) < e:
                break
            step *= 0.5
        else:
            break
        x, e = xt, prob.energy(xt, lt)
        h = min(2 * step, max_step)
    return x


def _escape_saddle(prob: _Problem, x, lt, step, gtol):
    """A lower minimum next to a saddle x (None if x is stable or on a bound)."""
    l = prob.full(x, lt)
    span = prob.hi - prob.lo
    if np.any(l <= prob.lo + 1e-7 * span) or np.any(l >= prob.hi - 1e-7 * span):
        return None
    w, V = np.linalg.eigh(prob.hessian(l))
    if not w[0] < -1e-6 * max(float(np.abs(w).max()), 1e-300):
        return None
    e0 = prob.energy(x, lt)
    best = None
    for sgn in (1.0, -1.0):
        xt = prob.clip(x + sgn * step * V[:, 0], lt)
        et = prob.energy(xt, lt)
        if et < e0 and (best is None or et < best[0]):
            best = (et, xt)
    if best is None:
        return None
    xd = _descend(prob, best[1], lt, max_step=step, gtol=gtol * 1e3)
    xn, _ = _local_min(prob, xd, lt, gtol)
    return xn


def trace_path(segments, total_lengths, start, *, jump_factor: float = 20.0,
               gtol: float = 1e-10, kkt_tol: float = 1e-5,
               direction: str | None = None, coupling=None,
               escape_saddles: bool = True) -> EquilibriumPath:
    """Follow local minima of E_t along the sequence ``total_lengths`` (m).

    Args:
        segments: Segment objects (or objects accepted by :func:`as_segment`), n >= 2.
        total_lengths: (m,) prescribed l_t values in sweep order, m.
        start: (n,) segment lengths at total_lengths[0] (a local minimum there), m.
        jump_factor: an increment that moves a segment by more than this times |dl_t| is
            redone by small-step descent and recorded as a jump.
        gtol: gradient tolerance of the minimisers (units of E per m).
        kkt_tol: relative tolerance (to the largest |dE_i/dl_i| on the path) of the
            force-balance check reported in ``converged``.
        coupling: optional extra energy of the whole length vector l (n,), for elements
            that are not purely serial (e.g. a mechanism nested in parallel around
            several serial elements): an object with ``energy(l)``, ``gradient(l)`` (n,)
            and ``hessian(l)`` (n, n). E_t = sum E_i(l_i) + coupling.energy(l); the
            recorded ``force`` and ``force_imbalance`` then use dE_t/dl_i.
        escape_saddles: when an increment's minimiser ends on a saddle (a negative
            eigenvalue of the reduced Hessian, e.g. a symmetric state of identical
            elements, which symmetric iterations never leave), step along the unstable
            eigenvector (the side of lower energy), run gradient flow and re-polish;
            a large move is recorded as a jump (an imperfection-triggered snap).
    """
    segs = [as_segment(s) for s in segments]
    require(len(segs) >= 2, "segments", len(segs), "at least 2 segments")
    lt = np.asarray(total_lengths, dtype=float)
    require(lt.ndim == 1 and lt.size >= 2, "total_lengths", lt.shape, "a 1-D array of >= 2 values")
    start = np.asarray(start, dtype=float)
    require(start.shape == (len(segs),), "start", start, f"{len(segs)} segment lengths")
    require(abs(start.sum() - lt[0]) <= 1e-9 * max(abs(lt[0]), 1e-3), "start", start,
            f"lengths summing to total_lengths[0] = {lt[0]}")
    prob = _Problem(segs, coupling)
    m, n = lt.size, len(segs)
    L = np.zeros((m, n))
    jumps = []
    x = start[:-1].copy()
    for j in range(m):
        if j == 0:
            xn, ok = _local_min(prob, x, lt[0], gtol)
            if np.max(np.abs(xn - x)) > 1e-6 * (prob.hi - prob.lo).max():
                xn = x  # Step 1: the start is already a minimum; keep it exactly
            ok = True
        else:
            dlt = abs(lt[j] - lt[j - 1])
            xn, ok = _local_min(prob, x, lt[j], gtol)
            moved = np.max(np.abs(np.append(xn - x, (lt[j] - xn.sum()) - (lt[j - 1] - x.sum()))))
            if moved > jump_factor * dlt:
                xd = _descend(prob, x, lt[j], max_step=max(dlt, 1e-12), gtol=gtol * 1e3)
                xn, ok = _local_min(prob, xd, lt[j], gtol)
                moved = np.max(np.abs(np.append(xn - x, (lt[j] - xn.sum()) - (lt[j - 1] - x.sum()))))
                if moved > jump_factor * dlt:
                    jumps.append(j)
        if escape_saddles:
            xs = _escape_saddle(prob, xn, lt[j], max(abs(lt[j] - lt[j - 1]) if j else 0.0,
                                                     1e-4 * float((prob.hi - prob.lo).max())),
                                gtol)
            if xs is not None:
                xn = xs
                if j > 0:
                    dlt = abs(lt[j] - lt[j - 1])
                    moved = np.max(np.abs(np.append(xn - x, (lt[j] - xn.sum()) - (lt[j - 1] - x.sum()))))
                    if moved > jump_factor * dlt and (not jumps or jumps[-1] != j):
                        jumps.append(j)
        x = xn
        L[j] = prob.full(x, lt[j])
    energy = np.array([prob.total_energy(row) for row in L])
    grads = np.array([prob.seg_grads(row) for row in L])
    force = grads.mean(axis=1)
    imbalance = np.max(np.abs(grads - force[:, None]), axis=1)
    kmin = np.array([np.linalg.eigvalsh(prob.hessian(row)).min() for row in L])
    span = (prob.hi - prob.lo)
    tol_b = 1e-7 * span
    low = L <= prob.lo + tol_b
    high = L >= prob.hi - tol_b
    at_bound = np.any(low | high, axis=1)
    gscale = max(float(np.abs(grads).max()), 1e-30)
    conv = np.zeros(m, dtype=bool)
    for j in range(m):
        free = ~(low[j] | high[j])
        if free.sum() >= 2:
            gf = grads[j, free]
            ok = np.ptp(gf) <= kkt_tol * gscale
            F = gf.mean()
        elif free.sum() == 1:
            ok, F = True, grads[j, free][0]
        else:
            ok, F = True, 0.0
        # a segment on its lower bound may carry less tension (more compression) than F,
        # one on its upper bound more tension: the bound supplies the difference
        ok = ok and bool(np.all(grads[j, low[j]] >= F - kkt_tol * gscale))
        ok = ok and bool(np.all(grads[j, high[j]] <= F + kkt_tol * gscale))
        conv[j] = ok
    if direction is None:
        direction = "stretch" if lt[-1] >= lt[0] else "compress"
    return EquilibriumPath(lt, L, energy, force, imbalance, kmin, conv, at_bound, jumps, direction)


def stretch_and_compress(segments, n_increments: int = 800, **kw):
    """Appendix B: stretch from sum l_i(0) to sum l_i(1), then compress back.

    Returns (stretch_path, compress_path), each over the same m = n_increments + 1 grid
    (the compress path in decreasing l_t).
    """
    require(isinstance(n_increments, (int, np.integer)) and n_increments >= 2, "n_increments",
            n_increments, "an integer >= 2")
    segs = [as_segment(s) for s in segments]
    l0 = np.array([s.contracted for s in segs])
    l1 = np.array([s.extended for s in segs])
    grid = np.linspace(l0.sum(), l1.sum(), n_increments + 1)
    up = trace_path(segs, grid, l0, direction="stretch", **kw)
    down = trace_path(segs, grid[::-1], l1, direction="compress", **kw)
    return up, down


@dataclass
class ActuationCycle:
    """The four-phase actuation cycle of a two-segment module (Section 3.3 / 3.4.2).

    Points are dicts {'total_length': l_t, 'lengths': (l_I, l_II)} in m. ``valid`` is True
    when each sweep has exactly one jump (Section 3.4.3: otherwise no proper four-phase
    cycle); ``reason`` explains otherwise. ``gait_length`` = l_t(c) - l_t(f), m.
    ``cutoff_lengths`` are Segment I's length at c and Segment II's at d (Section 3.4.1).
    ``closure_error`` is the largest distance between the two sweeps where the cycle
    requires them to coincide (d on the compress path at l_t(c); g on the stretch path at
    l_t(f)), m.
    """

    valid: bool
    reason: str
    points: dict
    gait_length: float
    normalized_gait_length: float
    cutoff_lengths: tuple
    closure_error: float
    stretch_jumps: int
    compress_jumps: int


def actuation_cycle(stretch: EquilibriumPath, compress: EquilibriumPath,
                    closure_tol: float = 1e-3) -> ActuationCycle:
    """Build the cycle g -> b -> c -> d -> d* -> f -> g from the two sweeps.

    The cycle is valid when each sweep jumps exactly once, the stretching jump comes at
    a larger l_t than the compressing one, and the cycle closes: the state d reached by
    the stretching jump lies on the compress path and g on the stretch path, within
    ``closure_tol`` x (l_t,max - l_t,min).
    """
    ns, nc = len(stretch.jumps), len(compress.jumps)
    pts: dict = {"a": _pt(stretch, 0), "e": _pt(stretch, -1)}
    if ns != 1 or nc != 1:
        why = []
        if ns == 0:
            why.append("no jump while stretching")
        if nc == 0:
            why.append("no jump while compressing")
        if ns > 1:
            why.append(f"{ns} jumps while stretching")
        if nc > 1:
            why.append(f"{nc} jumps while compressing")
        return ActuationCycle(False, "; ".join(why), pts, float("nan"), float("nan"),
                              (float("nan"), float("nan")), float("nan"), ns, nc)
    js, jc = stretch.jumps[0], compress.jumps[0]
    pts["c"], pts["d"] = _pt(stretch, js - 1), _pt(stretch, js)
    pts["f"], pts["g"] = _pt(compress, jc - 1), _pt(compress, jc)
    # phases III and I run along the other sweep: check the cycle closes
    k_d = int(np.argmin(np.abs(compress.total_length - stretch.total_length[js])))
    k_g = int(np.argmin(np.abs(stretch.total_length - compress.total_length[jc])))
    closure = max(np.max(np.abs(compress.lengths[k_d] - stretch.lengths[js])),
                  np.max(np.abs(stretch.lengths[k_g] - compress.lengths[jc])))
    gait = 0.5 * (stretch.total_length[js - 1] + stretch.total_length[js]) - 0.5 * (
        compress.total_length[jc - 1] + compress.total_length[jc])
    lt_min = min(stretch.total_length.min(), compress.total_length.min())
    span = stretch.total_length.max() - stretch.total_length.min()
    why = []
    if not gait > 0:
        why.append("jumps in the wrong order (non-positive gait)")
    if not closure <= closure_tol * span:
        why.append(f"the sweeps do not close the cycle (closure error {closure:.3g} m)")
    ok = not why
    return ActuationCycle(ok, "ok" if ok else "; ".join(why),
                          pts, float(gait), float(gait / lt_min),
                          (float(pts["c"]["lengths"][0]), float(pts["d"]["lengths"][1])),
                          float(closure), ns, nc)


def _pt(path: EquilibriumPath, j: int) -> dict:
    return {"total_length": float(path.total_length[j]),
            "lengths": tuple(float(v) for v in path.lengths[j])}
