"""Sparse Newton solver of a bar-and-hinge network's static equilibrium (SI units).

The energy of :mod:`origami_mj.mechanics.lattice` (Eqs. 5.3-5.4), its gradient and
sparse Hessian assembled element by element, and Newton's method with a backtracking
line search on the energy over the free coordinates. :mod:`origami_mj.mechanics.
folding` drives it along a folding path; :mod:`origami_mj.mechanics.settle` is the
dense finite-difference solver of small networks.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from scipy.sparse.linalg import splu

from .lattice import dihedral_angles, dihedral_gradients

FD_REL_STEP = 1e-6  # central-difference step of the hinge Hessian, x the mean bar length
MAX_TURN = 0.5      # rad: the most a hinge may turn in one Newton step
EXACT_AFTER = 6     # Newton iterations on the Gauss-Newton hinge Hessian before the full one


def _stretch_energy(d: np.ndarray) -> np.ndarray:
    """d - ln(1 + d), the Eq. 5.3 bar energy per EA L0 at strain d, without the
    cancellation of the direct form at small strain (a series below 1e-3)."""
    small = np.abs(d) < 1e-3
    ds = np.where(small, d, 0.0)
    series = ds * ds * (0.5 - ds * (1.0 / 3.0 - ds * (0.25 - ds / 5.0)))
    dl = np.where(small, 0.0, d)
    return np.where(small, series, dl - np.log1p(dl))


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
        """Per bar at node positions ``x`` (n, 3), m: (energy J, axial force N, its
        derivative with respect to the length N/m, the bar vector d m, its length m)."""
        d = x[self.bars[:, 1]] - x[self.bars[:, 0]]
        l = np.linalg.norm(d, axis=1)
        l0, ea = self.bar_rest, self.bar_ea
        if self.bar_law == "current":
            energy = ea * l0 * _stretch_energy(l / l0 - 1.0)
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
        """Total elastic energy (J) of bars and hinges at ``x`` for hinge rest angles
        ``rest`` (rad), angles unwrapped near ``ref``."""
        e_bar, e_hinge, _ = self.energies(x, rest, ref)
        return float(e_bar.sum() + e_hinge.sum())

    # -- gradient and Hessian blocks -----------------------------------------------
    def gradient_and_blocks(self, x, rest, ref, gauss_newton=False, blocks=True,
                            exact=False):
        """Energy gradient (n, 3) and the element Hessian blocks (bars (nb,6,6), hinges
        (nh,12,12)); ``gauss_newton`` drops the parts that can be indefinite, and
        ``blocks=False`` returns the gradient alone; ``exact`` (or the model's
        ``exact_hinges``) adds the hinges' K (phi - phi0) d2(phi)."""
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
        if (exact or self.exact_hinges) and not gauss_newton:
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
        self._order = None  # the fill-reducing ordering, found on the first factor

    def factor(self, mat: sp.csc_matrix) -> OrderedLU:
        """The LU of ``mat`` (this assembly's pattern): the minimum-degree ordering is
        found once, on the first matrix, and reused (the pattern does not change)."""
        if self._order is None:
            self._order = np.argsort(factor(mat).perm_c)
        return OrderedLU(mat, self._order)

    def matrix(self, bar_blocks, hinge_blocks) -> sp.csc_matrix:
        """The sparse (CSC) matrix over the free coordinates summed from the bars' and
        hinges' dense blocks (the pattern fixed at construction)."""
        data = np.concatenate([bar_blocks.ravel(), hinge_blocks.ravel()])[self.keep]
        vals = np.bincount(self.inverse, data, len(self.indices))
        return sp.csc_matrix((vals, self.indices, self.indptr), shape=(self.n, self.n))


def held_nodes(nodes, faces) -> np.ndarray:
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
           max_iter=30, max_step=None, exact_after=EXACT_AFTER) -> NewtonResult:
    """Minimise the energy over the free coordinates from ``x0`` (rest angles ``rest``).

    After ``exact_after``
    iterations the hinges' full Hessian is used (where the creases stay far from their
    commands, Gauss-Newton converges only linearly).
    """
    x = np.array(x0, dtype=float)
    ref = dihedral_angles(x, model.hinges, rest)
    res = math.inf
    for it in range(max_iter + 1):
        grad, bh, hh = model.gradient_and_blocks(x, rest, ref, exact=it >= exact_after)
        g = grad.ravel()[free]
        res = float(np.max(np.abs(g))) if len(g) else 0.0
        if res <= tol or it == max_iter:
            break
        dx, lu = _direction(asm, bh, hh, g, model, x, rest, ref)
        if max_step is not None:
            big = float(np.max(np.abs(dx)))
            if big > max_step:
                dx *= max_step / big
        e0, slope = model.energy(x, rest, ref), float(g @ dx)
        alpha = 1.0
        while alpha > 1e-6:
            trial = x.copy()
            trial.ravel()[free] += alpha * dx
            e_bar, e_hinge, phi = model.energies(trial, rest, ref)
            e1 = float(e_bar.sum() + e_hinge.sum())
            # a hinge turning > MAX_TURN in one step has passed through a flat triangle
            smooth = float(np.max(np.abs(phi - ref), initial=0.0)) < MAX_TURN
            if smooth and np.isfinite(e1) and e1 <= e0 + 1e-4 * alpha * slope:
                break
            alpha *= 0.5
        else:
            break  # no decrease along the step: give up (the caller halves the step)
        x = trial
        ref = dihedral_angles(x, model.hinges, ref)
    return NewtonResult(x, res, it, res <= tol, lu)


def _direction(asm, bh, hh, g, model, x, rest, ref):
    """Newton direction and the factor used; Gauss-Newton where the full Hessian gives
    no descent (or is singular)."""
    try:
        lu = asm.factor(asm.matrix(bh, hh))
        dx = lu.solve(-g)
        if np.all(np.isfinite(dx)) and g @ dx < 0:
            return dx, lu
    except RuntimeError:  # a singular factor
        pass
    _, bh, hh = model.gradient_and_blocks(x, rest, ref, gauss_newton=True)
    mat = asm.matrix(bh, hh)
    shift = 1e-8 * float(np.max(np.abs(mat.diagonal())))
    lu = asm.factor(mat + shift * sp.identity(asm.n, format="csc"))
    return lu.solve(-g), lu


def factor(mat: sp.csc_matrix):
    """Sparse LU of a symmetric matrix (minimum-degree ordering of A^T + A)."""
    return splu(mat, permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0,
                options={"SymmetricMode": True})


class OrderedLU:
    """The LU of P A P^T for a fixed symmetric permutation P (``order``: the rows of A
    that P takes first), solving A x = b."""

    def __init__(self, mat: sp.csc_matrix, order: np.ndarray):
        self.order = order
        self.lu = splu(mat[order][:, order].tocsc(), permc_spec="NATURAL",
                       diag_pivot_thresh=0.0, options={"SymmetricMode": True})

    def solve(self, b: np.ndarray) -> np.ndarray:
        """x with A x = b."""
        x = np.empty_like(b, dtype=float)
        x[self.order] = self.lu.solve(np.asarray(b, dtype=float)[self.order])
        return x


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
