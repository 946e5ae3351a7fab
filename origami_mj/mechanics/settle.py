"""Static equilibrium of a bar-and-hinge network: Newton's method on the nodal forces.

The dissertation settles the sheet under gravity by integrating the damped dynamics for
10 s and takes the final shape as the new rest state (Appendix C.1). The same state is
the root of the static force balance F(x) = 0 on the free coordinates, found here in a
handful of Newton steps. The Jacobian is formed by central differences of the analytic
forces (exact to ~1e-8 relative, which only affects the convergence rate, not the
answer: the residual is the analytic force). Works for the non-conservative
appendix hinge law as well, since it never needs an energy.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .lattice import LatticeModel


@dataclass
class Equilibrium:
    nodes: np.ndarray       # (n, 3) equilibrium positions, m
    residual: float         # max |force| on a free coordinate, N
    iterations: int
    converged: bool


def static_equilibrium(lattice: LatticeModel, x0: np.ndarray, free: np.ndarray,
                       rest_angles: np.ndarray | None = None, tol: float = 1e-10,
                       max_iter: int = 50, fd_step: float = 1e-7) -> Equilibrium:
    """Solve F(x) = 0 over the free coordinates from ``x0``.

    Args:
        lattice: the network (gravity included in its forces).
        x0: (n, 3) start positions, m.
        free: (n, 3) bool, True for coordinates that may move.
        rest_angles: hinge rest angles (default: the model's).
        tol: convergence threshold on the largest free force component, N.
        fd_step: finite-difference step for the Jacobian, m.
    """
    x = np.array(x0, dtype=float)
    free = np.asarray(free, dtype=bool)
    idx = np.flatnonzero(free.ravel())
    ref = rest_angles if rest_angles is not None else lattice.hinge_rest

    def residual(xx):
        return lattice.forces(xx, rest_angles=ref, reference=ref).ravel()[idx]

    r = residual(x)
    it = 0
    while np.max(np.abs(r)) > tol and it < max_iter:
        jac = np.empty((len(idx), len(idx)))
        flat = x.ravel()
        for col, k in enumerate(idx):
            orig = flat[k]
            flat[k] = orig + fd_step
            fp = residual(x)
            flat[k] = orig - fd_step
            fm = residual(x)
            flat[k] = orig
            jac[:, col] = (fp - fm) / (2 * fd_step)
        dx = np.linalg.solve(jac, -r)
        step, norm0 = 1.0, np.linalg.norm(r)
        while True:  # backtracking on the residual norm keeps Newton from overshooting
            trial = x.copy()
            trial.ravel()[idx] += step * dx
            rt = residual(trial)
            if np.linalg.norm(rt) < norm0 or step < 1e-4:
                break
            step *= 0.5
        x, r = trial, rt
        it += 1
    res = float(np.max(np.abs(r))) if len(r) else 0.0
    return Equilibrium(nodes=x, residual=res, iterations=it, converged=res <= tol)
