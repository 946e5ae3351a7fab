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
  the Hessian factorised at the last converged state), then Newton steps with a
  backtracking line search on the energy. From the flat state the first
  tangent is out of plane, in the direction the creases' commands push the sheet, so
  the flat state's singularity needs no perturbation. A step whose corrector fails is
  halved.

Gravity and contact are not modelled (nor is self-intersection): the result is the
energy minimum of the free sheet. SI units throughout.
"""

from __future__ import annotations

import math
import time

import numpy as np
import scipy.sparse as sp

from .bar_hinge_newton import (EXACT_AFTER, FoldingModel, SparseAssembly,  # noqa: F401
                               factor, held_nodes, newton, tangent)
from .lattice import dihedral_angles

#: axial rigidity of the bars when folding, N: 10 x the Scene's (Table 5.1) so the
#: facets are nearly inextensible, as a fold slider assumes; with the Scene's EA the
#: creases of a locked pattern (the square twist) squash its facets by ~10 %, here <1 %
FOLD_BAR_EA = 1e3
#: the largest change of any crease's rest angle in one continuation step, rad
MAX_ANGLE_STEP = 0.5
#: a corrector that fails at steps below SNAP_STEP x the first step is a snap-through:
#: the minimisation continues for up to SNAP_ITER Newton iterations
SNAP_STEP = 0.2
SNAP_ITER = 300
#: path-parameter step of the predictor's curvature (central differences)
PREDICTOR_EPS = 1e-3
#: fold angles (rad) past which the continuation runs linear in phi, not tan(rho/2)
TAN_PATH_LIMIT = math.radians(175.0)
#: force tolerance of the intermediate continuation steps, x the bars' EA
PATH_TOL = 1e-4


def folding_model(pattern, bar_ea=FOLD_BAR_EA, crease_k=0.2525, facet_k=10.0, driven_k=1.0,
                  bar_law="current", exact_hinges=False):
    """The solver's model of ``pattern`` and which hinges are driven.

    Stiffnesses per unit length (N/rad) default to the Scene's (Table 5.1): driven
    creases (those with a target) ``driven_k``, other fold creases ``crease_k``, facets
    ``facet_k``; K = k_b L0 (the conservative hinge law). Bars: ``bar_ea`` (N,
    default FOLD_BAR_EA) under ``bar_law``.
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
        **material: ``bar_ea``, ``crease_k``, ``facet_k``, ``driven_k``, ``bar_law``,
            ``exact_hinges`` of :func:`folding_model` (without ``exact_hinges`` each
            Newton solve switches to the full hinge Hessian after EXACT_AFTER steps).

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
    held = held_nodes(pattern.nodes, pattern.faces)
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
    factorised at each converged state, Newton's corrector, the step halved where the
    corrector fails.

    Returns (x, converged, steps, iterations)."""
    x, s, ds, steps, iters = x0, 0.0, 1.0 / n_steps, 0, 0
    ref = dihedral_angles(x0, model.hinges, rest_at(0.0))
    lu = _factor_at(model, asm, x, rest_at(0.0), ref)
    while s < 1.0:
        s_new = min(1.0, s + ds)
        rest = rest_at(s_new)
        guess = predictor(model, lu, free, x, s, s_new - s, rest_at, rate_at, ref)
        if not model.energy(guess, rest, ref) < model.energy(x, rest, ref):
            guess = x  # past a limit point the prediction is no better than staying
        r = newton(model, asm, free, guess, rest, tols[s_new == 1.0], max_step=max_step)
        iters += r.iterations
        if not r.converged and ds < SNAP_STEP / n_steps:  # the sheet snaps: minimise on
            r = newton(model, asm, free, r.x, rest, tols[s_new == 1.0], max_iter=SNAP_ITER,
                       exact_after=0)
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
        return asm.factor(asm.matrix(bh, hh))
    except RuntimeError:
        _, bh, hh = model.gradient_and_blocks(x, rest, ref, gauss_newton=True)
        mat = asm.matrix(bh, hh)
        shift = 1e-8 * float(np.max(np.abs(mat.diagonal())))
        return asm.factor(mat + shift * sp.identity(asm.n, format="csc"))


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
