"""Bar-and-hinge (lattice framework) mechanics in numpy: Eqs. 5.3-5.11 of the dissertation.

This is the library's independent reference implementation of the forces that the native
MuJoCo plugin computes in C; tests compare the two, and the static settle
(:mod:`origami_mj.mechanics.settle`) minimises the energy defined here.

Model (SI units, positions in m):
  * bar e = (p, q), rest length L0, axial rigidity EA (N). With the dissertation's law
    (Eq. 5.3, ``bar_law='current'``) the force magnitude is EA (l - L0) / l, i.e. the
    stiffness EA/l uses the *current* length; its energy is EA (l - L0 - L0 ln(l/L0)).
    With ``bar_law='rest'`` it is the Hookean EA/L0 (l - L0), energy EA/(2 L0) (l-L0)^2.
  * hinge h = (i, j, k, l) with per-length stiffness k_b (N m/(m rad) = N/rad) and axis
    rest length L0: K_b = k_b L0 (N m/rad), energy K_b/2 (phi - phi0)^2 (Eq. 5.4). The
    appendix code instead uses the current axis length (K_b = k_b l), which is not the
    gradient of any energy; ``hinge_law='current'`` reproduces it.
  * damping (Eqs. 5.10-5.11 as implemented in Appendix C.1): every bar adds a dashpot
    c/2 (v_q - v_p) on p (and the opposite on q), c = 2 zeta sqrt(K_s m), K_s = EA/l, m
    the mean mass of its two nodes. Summed over a node's bars this is -c n/2 (v_p - v_avg)
    with v_avg the neighbours' mean velocity: rigid translation is not damped. With
    ``damping_law='node'`` each end uses its own node's mass, as C.1's ``myode`` does
    (not reciprocal when the masses differ).
"""

from __future__ import annotations

import numpy as np

TWO_PI = 2.0 * np.pi


def _rows_dot(a, b):
    return np.sum(a * b, axis=-1)


def dihedral_angles(x: np.ndarray, hinges: np.ndarray, reference=None) -> np.ndarray:
    """Dihedral angle phi (rad) of each hinge; in (0, 2 pi), or unwrapped near ``reference``.

    ``x`` is (n, 3) or a stack (..., n, 3) of node positions (the result is then
    (..., nh)). ``reference`` (nh,) gives the previous continuous angle: the result is
    the representative of phi (mod 2 pi) closest to it (how the plugin tracks creases
    driven through 0 / 2 pi).
    """
    x = np.asarray(x, dtype=float)
    h = np.asarray(hinges, dtype=int)
    xi, xj, xk, xl = (x[..., h[:, c], :] for c in range(4))
    e = xk - xj
    n1 = np.cross(e, xi - xj)
    n2 = np.cross(xl - xj, e)
    en = np.linalg.norm(e, axis=-1)
    y = _rows_dot(np.cross(n1, n2), e) / en
    phi = np.pi + np.arctan2(y, _rows_dot(n1, n2))
    if reference is not None:
        ref = np.asarray(reference, dtype=float)
        phi = ref + np.remainder(phi - ref + np.pi, TWO_PI) - np.pi
    return phi


def dihedral_gradients(x: np.ndarray, hinges: np.ndarray) -> np.ndarray:
    """d phi / d x for the four nodes of every hinge: shape (nh, 4, 3), Eqs. 5.7-5.9."""
    x = np.asarray(x, dtype=float)
    h = np.asarray(hinges, dtype=int)
    xi, xj, xk, xl = (x[h[:, c]] for c in range(4))
    e = xk - xj
    a = xi - xj
    c = xl - xj
    n1 = np.cross(e, a)
    n2 = np.cross(c, e)
    ee = _rows_dot(e, e)
    en = np.sqrt(ee)
    gi = -(en / _rows_dot(n1, n1))[:, None] * n1
    gl = -(en / _rows_dot(n2, n2))[:, None] * n2
    si = (_rows_dot(a, e) / ee)[:, None]
    sl = (_rows_dot(c, e) / ee)[:, None]
    gj = -(1.0 - si) * gi - (1.0 - sl) * gl
    gk = -si * gi - sl * gl
    return np.stack([gi, gj, gk, gl], axis=1)


class LatticeModel:
    """Energy, forces and damping of a bar-and-hinge network (numpy, SI units).

    Args:
        bars: (nb, 2) node pairs.
        bar_rest: (nb,) rest lengths L0, m.
        bar_ea: (nb,) axial rigidity EA, N.
        hinges: (nh, 4) node quadruples.
        hinge_k: (nh,) stiffness per unit length k_b, N/rad.
        hinge_rest: (nh,) rest angles phi0, rad.
        hinge_l0: (nh,) rest length of each hinge axis, m.
        masses: (n,) nodal masses, kg.
        damping_ratio: zeta of Eq. 5.11.
        gravity: (3,) gravitational acceleration, m/s^2.
        bar_law: 'current' (Eq. 5.3, EA/l) or 'rest' (EA/L0).
        hinge_law: 'rest' (K_b = k_b L0, conservative) or 'current' (K_b = k_b l, appendix).
    """

    def __init__(self, bars, bar_rest, bar_ea, hinges, hinge_k, hinge_rest, hinge_l0,
                 masses, damping_ratio=0.0, gravity=(0.0, 0.0, 0.0),
                 bar_law="current", hinge_law="rest", damping_law="mean"):
        self.bars = np.asarray(bars, dtype=int)
        self.bar_rest = np.asarray(bar_rest, dtype=float)
        self.bar_ea = np.broadcast_to(np.asarray(bar_ea, dtype=float), self.bar_rest.shape)
        self.hinges = np.asarray(hinges, dtype=int).reshape(-1, 4)
        self.hinge_k = np.broadcast_to(np.asarray(hinge_k, float), (len(self.hinges),))
        self.hinge_rest = np.asarray(hinge_rest, dtype=float)
        self.hinge_l0 = np.asarray(hinge_l0, dtype=float)
        self.masses = np.asarray(masses, dtype=float)
        self.damping_ratio = float(damping_ratio)
        if damping_law not in ("mean", "node"):
            raise ValueError(f"damping_law={damping_law!r} is invalid: must be 'mean' or 'node'")
        self.damping_law = damping_law
        self.gravity = np.asarray(gravity, dtype=float)
        if bar_law not in ("current", "rest"):
            raise ValueError(f"bar_law={bar_law!r} is invalid: must be 'current' or 'rest'")
        if hinge_law not in ("current", "rest"):
            raise ValueError(f"hinge_law={hinge_law!r} is invalid: must be 'current' or 'rest'")
        self.bar_law = bar_law
        self.hinge_law = hinge_law

    # -- pieces ---------------------------------------------------------------------
    def bar_lengths(self, x):
        """Bar lengths (m) and bar vectors (m, node 1 minus node 0) at node positions
        ``x`` (n, 3), m."""
        d = x[self.bars[:, 1]] - x[self.bars[:, 0]]
        return np.linalg.norm(d, axis=1), d

    def hinge_stiffness(self, x):
        """K_b = k_b L0 (or k_b l with hinge_law='current'), N m/rad."""
        if self.hinge_law == "rest":
            return self.hinge_k * self.hinge_l0
        axis = x[self.hinges[:, 2]] - x[self.hinges[:, 1]]
        return self.hinge_k * np.linalg.norm(axis, axis=1)

    def element_energies(self, x, rest_angles=None, reference=None):
        """(nb,) bar and (nh,) hinge strain energies, J (what :meth:`energy` sums)."""
        x = np.asarray(x, dtype=float)
        l, _ = self.bar_lengths(x)
        l0, ea = self.bar_rest, self.bar_ea
        if self.bar_law == "current":
            e_bar = ea * (l - l0 - l0 * np.log(l / l0))
        else:
            e_bar = 0.5 * ea / l0 * (l - l0) ** 2
        rest = self.hinge_rest if rest_angles is None else rest_angles
        phi = dihedral_angles(x, self.hinges, reference if reference is not None else rest)
        e_hinge = 0.5 * self.hinge_stiffness(x) * (phi - rest) ** 2
        return e_bar, e_hinge

    def energy(self, x, rest_angles=None, reference=None) -> dict:
        """Potential energies (J): bars, hinges, gravity and their total."""
        x = np.asarray(x, dtype=float)
        e_bar, e_hinge = self.element_energies(x, rest_angles, reference)
        e_grav = -float(np.sum(self.masses * (x @ self.gravity)))
        out = {"bars": float(e_bar.sum()), "hinges": float(e_hinge.sum()), "gravity": e_grav}
        out["total"] = out["bars"] + out["hinges"] + out["gravity"]
        return out

    def forces(self, x, v=None, rest_angles=None, reference=None) -> np.ndarray:
        """Nodal forces (N), shape (n, 3): bars + hinges + damping + gravity."""
        x = np.asarray(x, dtype=float)
        f = np.zeros_like(x)
        l, d = self.bar_lengths(x)
        stiff = self.bar_ea / (l if self.bar_law == "current" else self.bar_rest)
        fb = (stiff * (l - self.bar_rest) / l)[:, None] * d  # pulls p toward q when stretched
        np.add.at(f, self.bars[:, 0], fb)
        np.add.at(f, self.bars[:, 1], -fb)
        rest = self.hinge_rest if rest_angles is None else rest_angles
        phi = dihedral_angles(x, self.hinges, reference if reference is not None else rest)
        g = dihedral_gradients(x, self.hinges)
        moment = -(self.hinge_stiffness(x) * (phi - rest))
        for c in range(4):
            np.add.at(f, self.hinges[:, c], moment[:, None] * g[:, c])
        if v is not None and self.damping_ratio > 0:
            f += self.damping_forces(x, v)
        f += self.masses[:, None] * self.gravity[None, :]
        return f

    def damping_forces(self, x, v) -> np.ndarray:
        """Eq. 5.10-5.11 in the neighbour-sum form of Appendix C.1, N."""
        l, _ = self.bar_lengths(x)
        p, q = self.bars[:, 0], self.bars[:, 1]
        ks = self.bar_ea / (l if self.bar_law == "current" else self.bar_rest)
        dv = v[q] - v[p]
        out = np.zeros_like(x)
        if self.damping_law == "node":  # C.1's myode: each end its own node's mass
            np.add.at(out, p, (self.damping_ratio * np.sqrt(ks * self.masses[p]))[:, None] * dv)
            np.add.at(out, q, -(self.damping_ratio * np.sqrt(ks * self.masses[q]))[:, None] * dv)
            return out
        c = 2.0 * self.damping_ratio * np.sqrt(ks * 0.5 * (self.masses[p] + self.masses[q]))
        fd = (0.5 * c)[:, None] * dv
        np.add.at(out, p, fd)
        np.add.at(out, q, -fd)
        return out
