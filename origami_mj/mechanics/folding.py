"""Quasi-static folding of any crease pattern: the bar-and-hinge energy minimised along a path.

Origami Simulator folds a pattern by integrating explicit dynamics on the GPU until the
motion dies out at each slider position. Here the same bar-and-hinge energy
(:mod:`origami_mj.mechanics.lattice`, Eqs. 5.3-5.4) is minimised directly: a continuation
in the commanded fold, each step solved by Newton's method on the sparse Hessian.

* Rest angles: a driven crease (one with a target) goes from its start angle to its
  command phi_c = pi + percent/100 (phi_target - pi), ``percent`` of the target measured
  from flat, as Origami Simulator's fold slider. Along the way its fold angle
  rho = pi - phi moves with tan(rho/2) linear in the path parameter s (see
  :func:`rest_path`). Facets and undriven creases keep their reference angles, bars
  their reference lengths.
* Hessian, sparse: bars exact (axial stiffness and the tension's geometric term);
  hinges the Gauss-Newton term K grad(phi) grad(phi)^T, exact where the creases reach
  their commands (rigid folding) and positive semi-definite everywhere; the remaining
  K (phi - phi0) d2(phi) (central differences of Eqs. 5.7-5.9) on request
  (``exact_hinges``). The six rigid-body motions are removed by holding the nodes of
  the face nearest the sheet's centroid. Factorised by SuperLU (minimum degree).
* Path: a second-order predictor (tangent and curvature of the equilibrium path from
  the Hessian factorised at the last converged state), then Newton steps
  (preconditioned GMRES on that factor while it suffices, else a fresh factorisation)
  with a backtracking line search on the energy. From the flat state the first
  tangent is out of plane, in the direction the creases' commands push the sheet, so
  the flat state's singularity needs no perturbation. A step whose corrector fails is
  halved.

Gravity and contact are not modelled (nor is self-intersection): the result is the
energy minimum of the free sheet. SI units throughout.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from scipy.sparse.linalg import LinearOperator, gmres, splu

from .lattice import dihedral_angles, dihedral_gradients

FD_REL_STEP = 1e-6  # central-difference step of the hinge Hessian, x the mean bar length
GMRES_RTOL = 1e-3   # relative residual of an inexact Newton step with a lagged factor
GMRES_ITER = 8      # GMRES iterations before the Hessian is factorised afresh


@dataclass
class FoldingModel:
    """Stiffnesses and rest state of one pattern for the folding solver (SI units)."""

    bars: np.ndarray         # (nb, 2)
    bar_rest: np.ndarray     # (nb,) m
    bar_ea: np.ndarray       # (nb,) N
    bar_law: str             # 'current' (Eq. 5.3) or 'rest' (Hookean)
    hinges: np.ndarray       # (nh, 4)
    hinge_stiff: np.ndarray  # (nh,) K = k_b L0, N m/rad
    facet: np.ndarray        # (nh,) bool
    n_nodes: int
    exact_hinges: bool = False  # add K (phi - phi0) d2(phi) to the hinge Hessian

    # -- energy pieces -------------------------------------------------------------
    def bar_terms(self, x):
        d = x[self.bars[:, 1]] - x[self.bars[:, 0]]
        l = np.linalg.norm(d, axis=1)
        l0, ea = self.bar_rest, self.bar_ea
        if self.bar_law == "current":
            energy = ea * (l - l0 - l0 * np.log(l / l0))
            force, dforce = ea * (l - l0) / l, ea * l0 / l ** 2
        else:
            energy = 0.5 * ea / l0 * (l - l0) ** 2
            force, dforce = ea / l0 * (l - l0), ea / l0
        return energy, force, dforce, d, l

    def energies(self, x, rest, ref):
        """(bar energies (nb,), hinge energies (nh,), phi (nh,)), J and rad."""
        e_bar = self.bar_terms(x)[0]
        phi = dihedral_angles(x, self.hinges, ref)
        return e_bar, 0.5 * self.hinge_stiff * (phi - rest) ** 2, phi

    def energy(self, x, rest, ref) -> float:
        e_bar, e_hinge, _ = self.energies(x, rest, ref)
        return float(e_bar.sum() + e_hinge.sum())

    # -- gradient and Hessian blocks -----------------------------------------------
    def gradient_and_blocks(self, x, rest, ref, gauss_newton=False, blocks=True):
        """Energy gradient (n, 3) and the element Hessian blocks (bars (nb,6,6), hinges
        (nh,12,12)); ``gauss_newton`` drops the parts that can be indefinite, and
        ``blocks=False`` returns the gradient alone."""
        n = self.n_nodes
        _, force, dforce, d, l = self.bar_terms(x)
        u = d / l[:, None]
        fb = force[:, None] * u
        grad = np.zeros((n, 3))
        for c in range(3):
            grad[:, c] = (np.bincount(self.bars[:, 1], fb[:, c], n)
                          - np.bincount(self.bars[:, 0], fb[:, c], n))
        phi = dihedral_angles(x, self.hinges, ref)
        g = dihedral_gradients(x, self.hinges).reshape(-1, 12)
        moment = self.hinge_stiff * (phi - rest)
        gh = moment[:, None] * g
        hin = self.hinges
        for a in range(4):
            for c in range(3):
                grad[:, c] += np.bincount(hin[:, a], gh[:, 3 * a + c], n)
        if not blocks:
            return grad
        uu = u[:, :, None] * u[:, None, :]
        tension = force / l if not gauss_newton else np.zeros_like(l)
        blk = dforce[:, None, None] * uu + (tension[:, None, None]
                                            * (np.eye(3)[None] - uu))
        bar_h = np.block([[blk, -blk], [-blk, blk]])
        hinge_h = self.hinge_stiff[:, None, None] * g[:, :, None] * g[:, None, :]
        if self.exact_hinges and not gauss_newton:
            hinge_h += moment[:, None, None] * self._angle_hessian(x)
        return grad, bar_h, hinge_h

    def _angle_hessian(self, x):
        """d2 phi / dx2 of every hinge, (nh, 12, 12): central differences of the analytic
        gradient (Eqs. 5.7-5.9), all 24 perturbed copies of every hinge in one call."""
        nh = len(self.hinges)
        step = FD_REL_STEP * float(np.mean(self.bar_rest))
        local = x[self.hinges].reshape(nh, 12)
        shift = np.concatenate([np.eye(12), -np.eye(12)]) * step  # (24, 12)
        pert = (local[None, :, :] + shift[:, None, :]).reshape(-1, 3)  # (24 nh 4, 3)
        quads = np.arange(24 * nh * 4).reshape(-1, 4)
        g = dihedral_gradients(pert, quads).reshape(2, 12, nh, 12)
        hess = ((g[0] - g[1]) / (2 * step)).transpose(1, 2, 0)  # (nh, 12 grad, 12 coord)
        return 0.5 * (hess + hess.transpose(0, 2, 1))


class SparseAssembly:
    """Scatter of element blocks into the reduced (free-coordinate) Hessian, CSC."""

    def __init__(self, bars, hinges, free_index, n_free):
        dof_b = (3 * bars[:, :, None] + np.arange(3)).reshape(-1, 6)
        dof_h = (3 * hinges[:, :, None] + np.arange(3)).reshape(-1, 12)
        rows = np.concatenate([np.repeat(dof_b, 6, axis=1).ravel(),
                               np.repeat(dof_h, 12, axis=1).ravel()])
        cols = np.concatenate([np.tile(dof_b, 6).ravel(), np.tile(dof_h, 12).ravel()])
        r, c = free_index[rows], free_index[cols]
        self.keep = np.flatnonzero((r >= 0) & (c >= 0))
        lin = c[self.keep].astype(np.int64) * n_free + r[self.keep]  # column-major: CSC
        uniq, self.inverse = np.unique(lin, return_inverse=True)
        self.indices = (uniq % n_free).astype(np.int32)
        col_of = uniq // n_free
        self.indptr = np.searchsorted(col_of, np.arange(n_free + 1)).astype(np.int32)
        self.n = n_free

    def matrix(self, bar_blocks, hinge_blocks) -> sp.csc_matrix:
        data = np.concatenate([bar_blocks.ravel(), hinge_blocks.ravel()])[self.keep]
        vals = np.bincount(self.inverse, data, len(self.indices))
        return sp.csc_matrix((vals, self.indices, self.indptr), shape=(self.n, self.n))


def _held_nodes(nodes, faces) -> np.ndarray:
    """The nodes of the face nearest the centroid: held to remove rigid-body motion."""
    centres = nodes[faces].mean(axis=1)
    f = int(np.argmin(np.linalg.norm(centres - nodes.mean(axis=0), axis=1)))
    return np.asarray(faces[f], dtype=int)


@dataclass
class NewtonResult:
    x: np.ndarray
    residual: float   # max |energy gradient| on a free coordinate, N
    iterations: int
    converged: bool
    factor: object = None  # the last factorised Hessian (SuperLU), for the predictor


def newton(model: FoldingModel, asm: SparseAssembly, free: np.ndarray, x0, rest, tol,
           max_iter=30, max_step=None, lu=None) -> NewtonResult:
    """Minimise the energy over the free coordinates from ``x0`` (rest angles ``rest``).

    ``lu``: a factorised Hessian of a nearby state; while it keeps the preconditioned
    GMRES solve short, the Hessian is not factorised again.
    """
    x = np.array(x0, dtype=float)
    ref = dihedral_angles(x, model.hinges, rest)
    res = math.inf
    for it in range(max_iter + 1):
        grad, bh, hh = model.gradient_and_blocks(x, rest, ref)
        g = grad.ravel()[free]
        res = float(np.max(np.abs(g))) if len(g) else 0.0
        if res <= tol or it == max_iter:
            break
        dx, lu = _direction(asm, bh, hh, g, model, x, rest, ref, lu)
        if max_step is not None:
            big = float(np.max(np.abs(dx)))
            if big > max_step:
                dx *= max_step / big
        e0, slope = model.energy(x, rest, ref), float(g @ dx)
        alpha = 1.0
        while alpha > 1e-6:
            trial = x.copy()
            trial.ravel()[free] += alpha * dx
            e1 = model.energy(trial, rest, ref)
            if np.isfinite(e1) and e1 <= e0 + 1e-4 * alpha * slope:
                break
            alpha *= 0.5
        else:
            break  # no decrease along the step: give up (the caller halves the step)
        x = trial
        ref = dihedral_angles(x, model.hinges, ref)
    return NewtonResult(x, res, it, res <= tol, lu)


def _direction(asm, bh, hh, g, model, x, rest, ref, lu=None):
    """Newton direction and the factor used: GMRES preconditioned by ``lu`` while that
    converges in a few iterations, else a new factorisation; Gauss-Newton where the
    full Hessian gives no descent."""
    mat = asm.matrix(bh, hh)
    if lu is not None:
        pre = LinearOperator(mat.shape, lu.solve)
        dx, info = gmres(mat, -g, rtol=GMRES_RTOL, restart=GMRES_ITER, maxiter=1, M=pre)
        if info == 0 and np.all(np.isfinite(dx)) and g @ dx < 0:
            return dx, lu
    try:
        lu = factor(mat)
        dx = lu.solve(-g)
        if np.all(np.isfinite(dx)) and g @ dx < 0:
            return dx, lu
    except RuntimeError:  # a singular factor
        pass
    _, bh, hh = model.gradient_and_blocks(x, rest, ref, gauss_newton=True)
    mat = asm.matrix(bh, hh)
    shift = 1e-8 * float(np.max(np.abs(mat.diagonal())))
    lu = factor(mat + shift * sp.identity(asm.n, format="csc"))
    return lu.solve(-g), lu


def factor(mat: sp.csc_matrix):
    """Sparse LU of a symmetric matrix (minimum-degree ordering of A^T + A)."""
    return splu(mat, permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0,
                options={"SymmetricMode": True})


def tangent(model: FoldingModel, lu, free, x, rate, ref) -> np.ndarray:
    """dx/ds along the equilibrium path where the rest angles move at ``rate`` (rad per
    unit s): H dx/ds = sum_h K_h grad(phi_h) d(phi0_h)/ds."""
    g = dihedral_gradients(x, model.hinges).reshape(-1, 12)
    w = (model.hinge_stiff * rate)[:, None] * g
    rhs = np.zeros((model.n_nodes, 3))
    for a in range(4):
        for c in range(3):
            rhs[:, c] += np.bincount(model.hinges[:, a], w[:, 3 * a + c], model.n_nodes)
    out = np.zeros(3 * model.n_nodes)
    out[free] = lu.solve(rhs.ravel()[free])
    return out.reshape(-1, 3)


#: the largest change of any crease's rest angle in one continuation step, rad
MAX_ANGLE_STEP = 0.5
#: path-parameter step of the predictor's curvature (central differences)
PREDICTOR_EPS = 1e-3
#: fold angles (rad) past which the continuation runs linear in phi, not tan(rho/2)
TAN_PATH_LIMIT = math.radians(175.0)
#: force tolerance of the intermediate continuation steps, x the bars' EA
PATH_TOL = 1e-6


def folding_model(pattern, bar_ea=100.0, crease_k=0.2525, facet_k=10.0, driven_k=1.0,
                  bar_law="current", exact_hinges=False):
    """The solver's model of ``pattern`` and which hinges are driven.

    Stiffnesses per unit length (N/rad) and EA (N) default to the Scene's (Table 5.1):
    driven creases (those with a target) ``driven_k``, other fold creases ``crease_k``,
    facets ``facet_k``; K = k_b L0 (the conservative hinge law).
    """
    from origami_mj.patterns.pattern import FACET, FOLD
    from origami_mj.validation import check_positive, check_real

    for name, val in (("crease_k", crease_k), ("facet_k", facet_k), ("driven_k", driven_k)):
        check_real(name, val, 0.0, unit="N/rad")
    check_positive("bar_ea", bar_ea, unit="N")
    if bar_law not in ("current", "rest"):
        raise ValueError(f"bar_law={bar_law!r} is invalid: must be 'current' or 'rest'")
    target = pattern.target_angles if pattern.target_angles is not None \
        else pattern.fold_angles()
    driven = (pattern.hinge_kind == FOLD) & np.isfinite(target)
    k = np.where(pattern.hinge_kind == FACET, facet_k, crease_k).astype(float)
    k[driven] = driven_k
    rest_len = pattern.bar_lengths()
    model = FoldingModel(bars=pattern.bars, bar_rest=rest_len,
                         bar_ea=np.full(pattern.n_bars, float(bar_ea)), bar_law=bar_law,
                         hinges=pattern.hinges, hinge_stiff=k * rest_len[pattern.hinge_bar],
                         facet=pattern.hinge_kind == FACET, n_nodes=pattern.n_nodes,
                         exact_hinges=bool(exact_hinges))
    return model, driven, np.where(driven, target, math.pi)


def fold(pattern, percent: float = 100.0, *, start=None, tol: float = 1e-9,
         max_angle_step: float = MAX_ANGLE_STEP, progress: bool = False, **material) -> dict:
    """Fold ``pattern`` quasi-statically to ``percent`` of its target fold angles.

    Args:
        pattern: a CreasePattern; its ``target_angles`` (an imported FOLD file's) or,
            without them, its reference state's angles are the targets (100 %).
        percent: in [0, 100]; a driven crease's command is pi + percent/100 (target - pi).
        start: (n, 3) start positions, m (default: the pattern's nodes, flat for a FOLD
            crease pattern).
        tol: convergence threshold on the largest free force component, x EA (so the
            bars' strain is about tol at convergence).
        max_angle_step: the largest change of a rest angle per continuation step, rad.
        progress: a progress bar over the continuation.
        **material: ``bar_ea``, ``crease_k``, ``facet_k``, ``driven_k``, ``bar_law`` of
            :func:`folding_model`.

    Returns a report dict: counts ``vertices``, ``edges`` (bars), ``faces``, ``creases``,
    ``facet_hinges``; ``percent``; ``max_strain`` (largest |l/L0 - 1| of a bar);
    ``max_angle_error_rad`` (largest |phi - command| over the driven creases);
    ``facet_energy_share`` (facet bending energy / the commanded energy, the energy
    the driven creases would hold if the sheet stayed in its start state: 0 for a
    rigid-foldable pattern); ``energy_J`` (bars, creases, facets); ``converged``;
    ``steps`` and ``newton_iterations``; ``wall_seconds``; ``positions`` (n, 3) m and
    ``angles`` (nh,) rad of the folded state.
    """
    from origami_mj.validation import check_finite_array, check_positive, check_real

    t0 = time.perf_counter()
    percent = check_real("percent", percent, 0.0, 100.0, unit="%")
    tol = check_positive("tol", tol)
    max_angle_step = check_positive("max_angle_step", max_angle_step, unit="rad")
    pattern.validate()
    model, driven, target = folding_model(pattern, **material)
    x0 = pattern.nodes.copy() if start is None else check_finite_array(
        "start", start, (pattern.n_nodes, 3))
    rest_ref = pattern.fold_angles()
    phi_start = dihedral_angles(x0, pattern.hinges, rest_ref)
    command = np.where(driven, math.pi + percent / 100.0 * (target - math.pi), rest_ref)
    rest_at, rate_at = rest_path(phi_start, command, driven, rest_ref)
    held = _held_nodes(pattern.nodes, pattern.faces)
    free_mask = np.ones((pattern.n_nodes, 3), dtype=bool)
    free_mask[held] = False
    free = np.flatnonzero(free_mask.ravel())
    free_index = -np.ones(3 * pattern.n_nodes, dtype=int)
    free_index[free] = np.arange(len(free))
    asm = SparseAssembly(pattern.bars, pattern.hinges, free_index, len(free))
    ea = float(np.median(model.bar_ea))
    span = float(np.max(np.abs(command - phi_start))) if driven.any() else 0.0
    n_steps = max(1, math.ceil(span / max_angle_step))
    bar = _progress(progress, n_steps)
    x, ok, steps, iters = x0, True, 0, 0
    if span > 0:
        x, ok, steps, iters = _continuation(
            model, asm, free, x0, rest_at, rate_at,
            (max(tol, PATH_TOL) * ea, tol * ea), None,
            n_steps, bar)
    if bar is not None:
        bar.close()
    return _report(pattern, model, driven, x, command, phi_start, percent, ok, steps,
                   iters, t0)


def rest_path(phi_start, command, driven, rest_ref):
    """Rest angles along the continuation, s = 0 -> 1, and their rate d/ds.

    The fold angles rho = pi - phi of the driven creases move with tan(rho/2) linear
    in s: a degree-4 flat-foldable vertex folds rigidly with every tan(rho_i/2) in a
    fixed ratio, so for such patterns (Miura-ori) every intermediate state is
    compatible and the path has no strain at all. Where a crease starts or ends within
    TAN_PATH_LIMIT of folded flat (tan(rho/2) unbounded) the path is linear in phi.
    """
    rho_s, rho_c = math.pi - phi_start[driven], math.pi - command[driven]
    if np.all(np.abs(np.concatenate([rho_s, rho_c])) < TAN_PATH_LIMIT):
        ts, tc = np.tan(0.5 * rho_s), np.tan(0.5 * rho_c)

        def rest_at(s):
            out = rest_ref.copy()
            out[driven] = math.pi - 2.0 * np.arctan(ts + s * (tc - ts))
            return out

        def rate_at(s):
            out = np.zeros_like(rest_ref)
            t = ts + s * (tc - ts)
            out[driven] = -2.0 * (tc - ts) / (1.0 + t * t)
            return out
    else:
        def rest_at(s):
            return np.where(driven, phi_start + s * (command - phi_start), rest_ref)

        def rate_at(s):
            return np.where(driven, command - phi_start, 0.0)
    return rest_at, rate_at


def predictor(model, lu, free, x, s, ds, rest_at, rate_at, ref, eps=PREDICTOR_EPS):
    """Second-order predictor x + ds x' + ds^2/2 x'' of the equilibrium path at s + ds.

    x' is the tangent; x'' solves H x'' = -d2/de2 grad(x + e x', rest(s + e)) (the
    path's curvature: bars rotating along the tangent stretch at second order), the
    second derivative by central differences in e.
    """
    t = tangent(model, lu, free, x, rate_at(s), ref)

    def grad(e):
        g = model.gradient_and_blocks(x + e * t, rest_at(s + e), ref, blocks=False)
        return g.ravel()[free]

    curv = (grad(eps) + grad(-eps) - 2.0 * grad(0.0)) / (eps * eps)
    acc = np.zeros(3 * model.n_nodes)
    acc[free] = -lu.solve(curv)
    return x + ds * t + 0.5 * ds * ds * acc.reshape(-1, 3)


def _continuation(model, asm, free, x0, rest_at, rate_at, tols, max_step, n_steps, bar):
    """Follow the equilibrium from s = 0 to 1: a second-order predictor from the Hessian
    factorised at each converged state, Newton's corrector (preconditioned by that
    factor), the step halved where the corrector fails.

    Returns (x, converged, steps, iterations)."""
    x, s, ds, steps, iters = x0, 0.0, 1.0 / n_steps, 0, 0
    ref = dihedral_angles(x0, model.hinges, rest_at(0.0))
    lu = _factor_at(model, asm, x, rest_at(0.0), ref)
    while s < 1.0:
        s_new = min(1.0, s + ds)
        guess = predictor(model, lu, free, x, s, s_new - s, rest_at, rate_at, ref)
        r = newton(model, asm, free, guess, rest_at(s_new), tols[s_new == 1.0],
                   max_step=max_step, lu=lu)
        iters += r.iterations
        if not r.converged:
            ds *= 0.5
            if ds < 1e-4:
                return r.x, False, steps, iters
            continue
        x, s, steps = r.x, s_new, steps + 1
        ref = dihedral_angles(x, model.hinges, ref)
        if bar is not None:
            bar.update(min(ds * n_steps, bar.total - bar.n))
        if s < 1.0:
            lu = _factor_at(model, asm, x, rest_at(s), ref)
    return x, True, steps, iters


def _factor_at(model, asm, x, rest, ref):
    """The factorised Hessian at x (Gauss-Newton, slightly shifted, if singular)."""
    _, bh, hh = model.gradient_and_blocks(x, rest, ref)
    try:
        return factor(asm.matrix(bh, hh))
    except RuntimeError:
        _, bh, hh = model.gradient_and_blocks(x, rest, ref, gauss_newton=True)
        mat = asm.matrix(bh, hh)
        shift = 1e-8 * float(np.max(np.abs(mat.diagonal())))
        return factor(mat + shift * sp.identity(asm.n, format="csc"))


def _progress(enabled, total):
    if not enabled:
        return None
    from tqdm import tqdm

    return tqdm(total=total, desc="folding", unit="step")


def _report(pattern, model, driven, x, command, phi_start, percent, ok, steps, iters, t0):
    e_bar, e_hinge, phi = model.energies(x, command, command)
    strain = pattern.bar_lengths(x) / model.bar_rest - 1.0
    e_command = float(np.sum(0.5 * model.hinge_stiff[driven]
                             * (command[driven] - phi_start[driven]) ** 2))
    e_facet = float(e_hinge[model.facet].sum())
    err = np.abs(phi - command)[driven]
    return {
        "vertices": int(pattern.n_nodes),
        "edges": int(pattern.n_bars),
        "faces": int(len(pattern.faces)),
        "creases": int(len(pattern.fold_creases)),
        "facet_hinges": int(len(pattern.facet_hinges)),
        "percent": float(percent),
        "max_strain": float(np.max(np.abs(strain))) if len(strain) else 0.0,
        "max_angle_error_rad": float(err.max()) if len(err) else 0.0,
        "facet_energy_share": e_facet / e_command if e_command > 0 else 0.0,
        "energy_J": {"bars": float(e_bar.sum()), "creases": float(e_hinge[~model.facet].sum()),
                     "facets": e_facet},
        "converged": bool(ok),
        "steps": int(steps),
        "newton_iterations": int(iters),
        "wall_seconds": time.perf_counter() - t0,
        "positions": x,
        "angles": phi,
    }
