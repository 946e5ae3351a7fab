"""Block force of a fluidic-origami tube by the equivalent truss-frame model (Section 2.4).

Pattern (:func:`miura_tube`): two Miura strips, each one unit cell (two facets, three
node rows) wide and ``2 n + 1`` node columns long, mirrored about the z = 0 plane and
joined along their outer zig-zag creases. Node positions come from
:func:`origami_mj.patterns.miura.miura_cell` (column c at x = c L, rows at y = 0, W, 2W,
zig-zag offset V on odd columns, the middle row at z = +H in one strip and -H in the
other), so the rhombic cross-section (diagonals 2W, 2H) and the length 2 n L are those of
:func:`origami_mj.mechanics.miura_kinematics.tube_module`. Node ``4 c + s`` is column c,
slot s = 0 (joint row y = 0), 1 (top middle row), 2 (joint row y = 2W), 3 (bottom middle
row). Each parallelogram facet is split along its *short* diagonal (length
sqrt(a^2 + b^2 - 2 a b cos gamma), Eq. A.7; the text's "triangulated along the short
diagonals"), and every triangle is wound counter-clockwise seen from outside the tube,
then :func:`origami_mj.patterns.pattern.build_topology` makes bars and hinges. The
straight creases at the two open ends are boundary edges, so they carry no hinge (zero
crease stiffness at the boundary, Appendix A.1's ideal end caps).

Truss-frame model (linear, about the stress-free rest state theta0):
  * compatibility matrix C (nb x 3N): bar stretches e = C dx (:func:`compatibility_matrix`);
  * crease-angle Jacobian J (nh x 3N): d phi = J dx, rows from
    :func:`origami_mj.mechanics.lattice.dihedral_gradients` (:func:`crease_jacobian`);
  * volume gradient D (3N,): dV = D dx, V the volume enclosed by the walls and two ideal
    flat end caps (each cap a fan of triangles about the mean of its four end nodes),
    by the divergence theorem (:func:`enclosed_volume`, :func:`volume_gradient`);
  * K = C^T Lambda_s C + J^T Lambda_b J (:func:`stiffness_matrix`).

Reading of Eqs. 2.4-2.5: with the x displacement of every end node set to zero (their
transverse motion free; three more constraints, y and z of node 0 and z of node 2, only
remove the rigid y/z translations and the x rotation and carry no load) the pressure
load P D^T is balanced by the truss, K_ff dx_f = P D_f (Eq. 2.5 on the free DOFs). The
supports' reactions are R = K dx - P D^T on the fixed DOFs; the block force F is the
axial force the module exerts on the fixture at the right end, F = -sum_right R_x =
sum over the right end nodes of (P D - K dx)_x: the cap pressure plus the truss forces
onto the end nodes. F > 0 means the blocked module pushes outward (the extension type
wants to extend); the left fixture is pushed by -F (global equilibrium, tested).

Non-uniform deformation (Figure 2.7), :func:`deformation_pattern`: the blocked ends hold
the tube's total length, so a uniform response would leave every unit cell at theta0;
any change of the cells' lengths (and so of their fold angles, by inverting L(theta) of
Eq. 2.1 cell by cell) is non-uniform deformation. The tube is mirror-symmetric about its
mid-length and the model is linear, so the computed pattern is symmetric: the two end
cells extend and the middle cell(s) contract; the one-end-contracts, other-end-extends
pattern drawn in Figure 2.7 needs an asymmetry this model does not have.
B = F / (P A0) (Eq. 2.4), A0 = 2 a^2 sin(theta0) sin(gamma) sqrt(1 - sin^2 theta0 sin^2 gamma).
The model is linear, so F is proportional to P and B does not depend on P; scaling every
stiffness by the same factor changes dx but not F, so only stiffness *ratios* matter.

Stiffness parameters (Appendix A), :func:`appendix_a_stiffness`:
  * crease torsion (A.1, Eqs. A.1-A.3): k_c = k' x crease length, k' per unit length in
    N/rad, by default computed from Eqs. A.1-A.3 at the design's rest fold angle
    (:func:`appendix_a_crease_stiffness`, about 3.9 N/rad at theta0 = 78 deg);
  * facet bending (A.2, Eq. A.4): k_f = SF E t_f^3 / (12 (1 - nu^2)) (l_d / t_f)^(1/3),
    N m/rad, on the hinge along each facet's diagonal;
  * facet stretching (A.3, Eqs. A.5-A.7): each facet adds E A_k / l_k to its two a bars,
    two b bars and its diagonal (A_a, A_b, A_d of Eq. A.6); a crease bar shared by two
    facets gets both contributions.
The dog-bone modulus E is not printed; :func:`appendix_a_modulus` reads it back from Table
A.1's k^f / a through Eq. A.4 (SF = 10, t_f = 4 mm, nu = 0.45): E = 33.7 MPa from the
gamma = 60 deg column and 33.8 MPa from the gamma = 20 deg one (the same E, which is how
the reading is checked). That E is the default (``APPENDIX_A_E``).

Units: SI (m, Pa, N, N/m, N m/rad).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..patterns.miura import miura_cell
from ..patterns.pattern import FACET, FOLD, CreasePattern, build_topology, require
from .appendix_a import (APPENDIX_A_E, TABLE_A_1, appendix_a_crease_stiffness,  # noqa: F401
                         appendix_a_modulus, appendix_a_moment_per_length, appendix_a_stiffness)
from .lattice import dihedral_gradients
from .miura_kinematics import tube_module, tube_module_derivatives

__all__ = [
    "BlockForceModel",
    "appendix_a_stiffness",
    "block_force",
    "APPENDIX_A_E",
    "TABLE_A_1",
    "appendix_a_crease_stiffness",
    "appendix_a_modulus",
    "appendix_a_moment_per_length",
    "block_force_map",
    "deformation_pattern",
    "compatibility_matrix",
    "crease_jacobian",
    "enclosed_volume",
    "miura_tube",
    "rigid_folding_block_force",
    "stiffness_matrix",
    "tube_cap_faces",
    "volume_gradient",
]


def _check_design(a, b, sector_angle, fold_angle, n_cells):
    require(isinstance(n_cells, (int, np.integer)) and not isinstance(n_cells, bool)
            and n_cells >= 1, "n_cells", n_cells, "an integer >= 1")
    require(math.isfinite(a) and a > 0, "a", a, "a positive length in m")
    require(math.isfinite(b) and b > 0, "b", b, "a positive length in m")
    require(math.isfinite(sector_angle) and 0 < sector_angle < math.pi / 2, "sector_angle",
            sector_angle, "in (0, pi/2) rad")
    require(math.isfinite(fold_angle) and 0 < fold_angle < math.pi / 2, "fold_angle",
            fold_angle, "in (0, pi/2) rad (a flat or fully folded tube has no volume)")


def miura_tube(n_cells: int = 3, a: float = 0.031, b: float = 0.025,
               sector_angle: float = math.radians(60.0),
               fold_angle: float = math.radians(78.0)) -> CreasePattern:
    """Two-strip Miura tube of ``n_cells`` unit cells as a :class:`CreasePattern`.

    Defaults: Table 2.1's parametric-study design. Node sets ``left_end``, ``right_end``
    (the four nodes of column 0 and of column 2n); hinge groups ``fold``, ``facet``,
    ``straight_creases`` (length a), ``middle_creases`` and ``joint_creases`` (length b;
    the joint creases join the two strips). ``faces`` are the wall triangles, wound
    counter-clockwise seen from outside.
    """
    _check_design(a, b, sector_angle, fold_angle, n_cells)
    cell = miura_cell(a, b, sector_angle, fold_angle)
    L, W, H, V = cell["L"], cell["W"], cell["H"], cell["V"]
    ncol = 2 * n_cells + 1
    nodes = np.zeros((4 * ncol, 3))
    for c in range(ncol):
        off = V if c % 2 else 0.0
        nodes[4 * c:4 * c + 4] = [(c * L, off, 0.0), (c * L, W + off, H),
                                  (c * L, 2 * W + off, 0.0), (c * L, W + off, -H)]
    axis_y = W + 0.5 * V
    faces, diagonals = [], []
    for c in range(ncol - 1):
        p, q = 4 * c, 4 * (c + 1)
        for s0, s1 in ((0, 1), (1, 2), (0, 3), (3, 2)):
            p00, p10, p11, p01 = p + s0, q + s0, q + s1, p + s1
            d1 = np.linalg.norm(nodes[p11] - nodes[p00])
            d2 = np.linalg.norm(nodes[p01] - nodes[p10])
            if d1 < d2:
                tris, diag = [(p00, p10, p11), (p00, p11, p01)], (p00, p11)
            else:
                tris, diag = [(p00, p10, p01), (p10, p11, p01)], (p10, p01)
            diagonals.append(diag)
            for t in tris:
                x = nodes[list(t)]
                nrm = np.cross(x[1] - x[0], x[2] - x[0])
                cen = x.mean(axis=0)
                out = np.array([0.0, cen[1] - axis_y, cen[2]])
                faces.append(t if nrm @ out > 0 else (t[0], t[2], t[1]))
    topo = build_topology(nodes, faces, diagonals)
    bars, hb, kind = topo["bars"], topo["hinge_bar"], topo["hinge_kind"]
    col, slot = bars // 4, bars % 4
    same_col = col[:, 0] == col[:, 1]
    joint = np.isin(slot[:, 0], (0, 2)) & np.isin(slot[:, 1], (0, 2))
    fold = kind == FOLD
    pattern = CreasePattern.from_topology(
        nodes, faces, topo,
        groups={
            "fold": np.flatnonzero(fold),
            "facet": np.flatnonzero(kind == FACET),
            "straight_creases": np.flatnonzero(fold & same_col[hb]),
            "middle_creases": np.flatnonzero(fold & ~same_col[hb] & ~joint[hb]),
            "joint_creases": np.flatnonzero(fold & ~same_col[hb] & joint[hb]),
        },
        node_sets={"left_end": np.arange(4), "right_end": np.arange(4 * (ncol - 1), 4 * ncol)},
        name=f"miura_tube_{n_cells}",
    )
    phi = pattern.fold_angles()
    pattern.mv = np.where(fold, np.sign(phi - math.pi), 0).astype(int)
    pattern.validate()
    return pattern


def tube_cap_faces(pattern: CreasePattern) -> np.ndarray:
    """Cap triangles (N = virtual node of the left cap's centre, N + 1 the right one's),
    wound so that their normals point out of the tube at the pattern's reference state."""
    n = pattern.n_nodes
    caps = []
    for centre, ends, sign in ((n, pattern.node_sets["left_end"], -1.0),
                               (n + 1, pattern.node_sets["right_end"], 1.0)):
        x = pattern.nodes
        c = x[ends].mean(axis=0)
        for i in range(len(ends)):
            t = (centre, int(ends[i]), int(ends[(i + 1) % len(ends)]))
            nrm = np.cross(x[t[1]] - c, x[t[2]] - c)
            caps.append(t if sign * nrm[0] > 0 else (t[0], t[2], t[1]))
    return np.array(caps, dtype=int)


def _augmented(pattern, x):
    x = np.asarray(x, dtype=float)
    le, re = pattern.node_sets["left_end"], pattern.node_sets["right_end"]
    return np.vstack([x, x[le].mean(axis=0), x[re].mean(axis=0)])


def enclosed_volume(pattern: CreasePattern, x=None) -> float:
    """Volume (m^3) enclosed by the tube walls and two flat fan end caps at positions x."""
    xa = _augmented(pattern, pattern.nodes if x is None else x)
    tri = np.vstack([pattern.faces, tube_cap_faces(pattern)])
    p0, p1, p2 = xa[tri[:, 0]], xa[tri[:, 1]], xa[tri[:, 2]]
    return float(np.sum(p0 * np.cross(p1, p2)) / 6.0)


def volume_gradient(pattern: CreasePattern, x=None) -> np.ndarray:
    """D = dV/dx, shape (3N,) (node-major: x0, y0, z0, x1, ...), m^2."""
    x = pattern.nodes if x is None else np.asarray(x, dtype=float)
    xa = _augmented(pattern, x)
    tri = np.vstack([pattern.faces, tube_cap_faces(pattern)])
    p0, p1, p2 = xa[tri[:, 0]], xa[tri[:, 1]], xa[tri[:, 2]]
    g = np.zeros_like(xa)
    np.add.at(g, tri[:, 0], np.cross(p1, p2) / 6.0)
    np.add.at(g, tri[:, 1], np.cross(p2, p0) / 6.0)
    np.add.at(g, tri[:, 2], np.cross(p0, p1) / 6.0)
    n = len(x)
    d = g[:n].copy()
    for centre, ends in ((n, pattern.node_sets["left_end"]), (n + 1, pattern.node_sets["right_end"])):
        d[ends] += g[centre] / len(ends)
    return d.ravel()


def compatibility_matrix(x, bars) -> np.ndarray:
    """C (nb x 3N): stretch of each bar per node displacement, e = C dx."""
    x = np.asarray(x, dtype=float)
    bars = np.asarray(bars, dtype=int)
    u = x[bars[:, 1]] - x[bars[:, 0]]
    u /= np.linalg.norm(u, axis=1)[:, None]
    c = np.zeros((len(bars), x.size))
    rows = np.arange(len(bars))
    for k in range(3):
        c[rows, 3 * bars[:, 0] + k] = -u[:, k]
        c[rows, 3 * bars[:, 1] + k] = u[:, k]
    return c


def crease_jacobian(x, hinges) -> np.ndarray:
    """J (nh x 3N): change of each dihedral angle per node displacement, d phi = J dx."""
    x = np.asarray(x, dtype=float)
    h = np.asarray(hinges, dtype=int)
    g = dihedral_gradients(x, h)
    j = np.zeros((len(h), x.size))
    rows = np.arange(len(h))
    for slot in range(4):
        for k in range(3):
            np.add.at(j, (rows, 3 * h[:, slot] + k), g[:, slot, k])
    return j


def stiffness_matrix(pattern: CreasePattern, bar_stiffness, hinge_stiffness, x=None) -> np.ndarray:
    """K = C^T Lambda_s C + J^T Lambda_b J (3N x 3N) at positions x (default: reference)."""
    x = pattern.nodes if x is None else np.asarray(x, dtype=float)
    c = compatibility_matrix(x, pattern.bars)
    j = crease_jacobian(x, pattern.hinges)
    ks = np.asarray(bar_stiffness, dtype=float)
    kb = np.asarray(hinge_stiffness, dtype=float)
    require(ks.shape == (pattern.n_bars,) and bool(np.all(ks >= 0)), "bar_stiffness",
            ks.shape, f"{pattern.n_bars} values >= 0")
    require(kb.shape == (pattern.n_hinges,) and bool(np.all(kb >= 0)), "hinge_stiffness",
            kb.shape, f"{pattern.n_hinges} values >= 0")
    k = c.T @ (ks[:, None] * c) + j.T @ (kb[:, None] * j)
    return 0.5 * (k + k.T)


def rigid_folding_block_force(a, b, sector_angle, fold_angle, n_cells=3) -> float:
    """B of a rigid-facet tube: F = P (dV/dtheta) / (dL/dtheta), divided by P A0.

    The stiff-facet limit of the truss model (holding L holds the one-DOF mechanism)."""
    d = tube_module_derivatives(a, b, sector_angle, fold_angle, n_cells)
    area = tube_module(a, b, sector_angle, fold_angle, n_cells)["area"]
    return float(d["volume"] / d["length"] / area)


@dataclass(frozen=True)
class BlockForceModel:
    """A fluidic-origami tube for the truss-frame block force (defaults: Table 2.1 parametric).

    Args:
        a, b: crease lengths, m; sector_angle gamma and rest_fold_angle theta0, rad.
        n_cells: unit cells along the tube.
        E: facet modulus, Pa (default :data:`APPENDIX_A_E`, from Table A.1 via Eq. A.4);
            nu: Poisson's ratio (0.45).
        t_f: facet thickness, m (Table 2.1: 4 mm); sf: Eq. A.4's scaling factor SF.
        k_crease_per_length: crease torsional stiffness per length, N/rad; None (default):
            Eqs. A.1-A.3 at this design's sector and rest fold angle
            (:func:`appendix_a_crease_stiffness`).
        stiffness_scale: multiplies the facet stretching and bending stiffnesses (not the
            creases); a large value approaches the rigid-facet limit.
    """

    a: float = 0.031
    b: float = 0.025
    sector_angle: float = math.radians(60.0)
    rest_fold_angle: float = math.radians(78.0)
    n_cells: int = 3
    E: float = APPENDIX_A_E
    nu: float = 0.45
    t_f: float = 0.004
    sf: float = 10.0
    k_crease_per_length: float | None = None
    stiffness_scale: float = 1.0

    def __post_init__(self):
        _check_design(self.a, self.b, self.sector_angle, self.rest_fold_angle, self.n_cells)
        require(math.isfinite(self.stiffness_scale) and self.stiffness_scale > 0,
                "stiffness_scale", self.stiffness_scale, "a positive factor")

    def pattern(self) -> CreasePattern:
        """The Miura tube crease pattern of this module at its rest fold angle."""
        return miura_tube(self.n_cells, self.a, self.b, self.sector_angle, self.rest_fold_angle)

    def stiffness(self, pattern=None) -> dict:
        """Bar and hinge stiffnesses of ``pattern`` (default: :meth:`pattern`) from Appendix A's
        material, bars and facet hinges scaled by ``stiffness_scale``; a dict of arrays
        (bars N, hinges N m/rad)."""
        p = self.pattern() if pattern is None else pattern
        st = appendix_a_stiffness(p, self.a, self.b, self.sector_angle, self.E, self.nu,
                                  self.t_f, self.sf, self.k_crease_per_length)
        st["bar"] = st["bar"] * self.stiffness_scale
        st["hinge"] = np.where(p.hinge_kind == FACET, st["hinge"] * self.stiffness_scale,
                               st["hinge"])
        return st

    @property
    def area(self) -> float:
        """A0 of Eq. 2.4, m^2."""
        return float(tube_module(self.a, self.b, self.sector_angle, self.rest_fold_angle,
                                 self.n_cells)["area"])

    def solve(self, pressure: float = 34.5e3) -> dict:
        """Eq. 2.5 with the end nodes held longitudinally; see the module docstring.

        Returns dict: ``F`` (N, > 0 pushes the fixtures apart), ``B`` (Eq. 2.4), ``F_left``
        (x reaction of the left fixture on the module, = F by global equilibrium), ``dx`` (N, 3) displacements (m),
        ``cell_strain`` (length change of each unit cell / its rest length),
        ``nonuniformity`` (max |cell_strain|), ``bar_force`` (N), ``pattern``, ``K``, ``D``,
        ``constraint_reactions`` (reactions at the three transverse rigid-body constraints,
        ~0).
        """
        require(math.isfinite(pressure), "pressure", pressure, "a finite pressure in Pa")
        p = self.pattern()
        st = self.stiffness(p)
        k = stiffness_matrix(p, st["bar"], st["hinge"])
        d = volume_gradient(p)
        n = p.n_nodes
        ends = np.concatenate([p.node_sets["left_end"], p.node_sets["right_end"]])
        axial = 3 * ends
        extra = np.array([1, 2, 3 * 2 + 2])  # y0, z0, z2: rigid y/z shift and x rotation
        fixed = np.concatenate([axial, extra])
        free = np.setdiff1d(np.arange(3 * n), fixed)
        u = np.zeros(3 * n)
        u[free] = np.linalg.solve(k[np.ix_(free, free)], pressure * d[free])
        r = k @ u - pressure * d
        right = 3 * p.node_sets["right_end"]
        left = 3 * p.node_sets["left_end"]
        force = -float(np.sum(r[right]))
        dx = u.reshape(n, 3)
        col_u = dx[:, 0].reshape(-1, 4).mean(axis=1)
        cell_len = tube_module(self.a, self.b, self.sector_angle, self.rest_fold_angle, 1)["length"]
        cell_strain = (col_u[2::2] - col_u[:-1:2]) / cell_len
        bar_force = st["bar"] * (compatibility_matrix(p.nodes, p.bars) @ u)
        return {"F": force, "B": force / (pressure * self.area) if pressure else float("nan"),
                "F_left": float(np.sum(r[left])), "dx": dx, "cell_strain": cell_strain,
                "nonuniformity": float(np.max(np.abs(cell_strain))), "bar_force": bar_force,
                "constraint_reactions": r[extra], "pattern": p, "K": k, "D": d}


def block_force(pressure: float = 34.5e3, **design) -> dict:
    """Convenience: ``BlockForceModel(**design).solve(pressure)`` without the matrices."""
    res = BlockForceModel(**design).solve(pressure)
    return {k: res[k] for k in ("F", "B", "nonuniformity")}


def block_force_map(sector_angles, rest_fold_angles, pressure: float = 34.5e3, **design) -> dict:
    """B and the non-uniformity over a grid (Figure 2.6(b)); arrays shaped (n_gamma, n_theta)."""
    g = np.asarray(sector_angles, dtype=float)
    t = np.asarray(rest_fold_angles, dtype=float)
    bmap = np.zeros((g.size, t.size))
    nonu = np.zeros_like(bmap)
    rigid = np.zeros_like(bmap)
    for i, gi in enumerate(g):
        for j, tj in enumerate(t):
            m = BlockForceModel(sector_angle=float(gi), rest_fold_angle=float(tj), **design)
            res = m.solve(pressure)
            bmap[i, j], nonu[i, j] = res["B"], res["nonuniformity"]
            rigid[i, j] = rigid_folding_block_force(m.a, m.b, m.sector_angle,
                                                    m.rest_fold_angle, m.n_cells)
    return {"sector_angle": g, "rest_fold_angle": t, "B": bmap, "nonuniformity": nonu,
            "B_rigid": rigid}


def _cell_fold_angle(model, length):
    """Fold angle (rad) at which one rigid unit cell of ``model`` has x-length ``length`` (m).

    Inverts Eq. 2.1's L(theta) (n = 1), which falls monotonically from 2 b sin(gamma) at
    theta = 0 to 0 at pi/2; lengths outside that range are clipped to its ends."""
    from scipy import optimize

    f = lambda t: float(tube_module(model.a, model.b, model.sector_angle, t, 1)["length"]) - length
    lo, hi = 0.0, math.pi / 2
    if f(lo) <= 0:
        return lo
    if f(hi) >= 0:
        return hi
    return float(optimize.brentq(f, lo, hi, xtol=1e-15))


def deformation_pattern(rest_fold_angle: float, sector_angle: float = math.radians(70.0),
                        pressure: float = 34.5e3, **design) -> dict:
    """Figure 2.7: deformed shape and unit-cell fold angles of the blocked tube.

    Section 2.4.2 of the text: "The truss-frame model predicts that the fluidic origami
    with higher resting folding angle theta0 deforms non-uniformly, that is, unit cells at
    one end of the fluidic origami module contract in the length L direction, while the
    cells at the opposite end elongate significantly (Figure 2.7). This is because at
    higher folding angles, the fluidic origami is close to be fully folded; its creases
    and facets are oriented in a way that can easily accommodate the non-uniform
    deformations." and the caption: "fluidic origami module with a higher resting folding
    angle theta0 shows a stronger nonuniform deformation, by which some unit cells
    contract in their length direction and other cells extend significantly".

    The block-force load case of :meth:`BlockForceModel.solve` (end nodes held along x,
    internal pressure P, Pa; defaults the Figure 2.7 modules: gamma = 70 deg and Table 2.1's
    parametric a, b, n = 3). With the ends blocked the total length cannot change, so a
    uniform deformation would leave every cell at theta0: the spread of the cells'
    length changes is the non-uniformity.

    Returns dict: ``nodes_rest``, ``nodes_deformed`` (N, 3) m (linear: rest + dx);
    ``cell_length`` (n,) m and ``cell_strain`` (n,) (length change / rest length of each
    unit cell, from the mean x of its bounding node columns); ``cell_fold_angle`` (n,) rad,
    the rigid-folding fold angle with that cell length (Eq. 2.1 inverted); ``nonuniformity``
    = max - min of ``cell_strain``; ``fold_angle_spread`` = max - min of
    ``cell_fold_angle``, rad; ``contracting`` / ``extending`` (cell indices); ``B``, ``F``.
    """
    model = BlockForceModel(sector_angle=sector_angle, rest_fold_angle=rest_fold_angle,
                            **design)
    require(math.isfinite(pressure) and pressure > 0, "pressure", pressure, "a positive pressure in Pa")
    r = model.solve(pressure)
    p = r["pattern"]
    x = p.nodes + r["dx"]
    col_x = x[:, 0].reshape(-1, 4).mean(axis=1)
    cell_len = col_x[2::2] - col_x[:-2:2]
    rest_len = float(tube_module(model.a, model.b, model.sector_angle, model.rest_fold_angle,
                                 1)["length"])
    strain = cell_len / rest_len - 1.0
    theta = np.array([_cell_fold_angle(model, float(v)) for v in cell_len])
    tol = 1e-3 * max(float(np.max(np.abs(strain))), 1e-300)
    return {"nodes_rest": p.nodes.copy(), "nodes_deformed": x, "cell_length": cell_len,
            "cell_strain": strain, "cell_fold_angle": theta,
            "nonuniformity": float(np.ptp(strain)), "fold_angle_spread": float(np.ptp(theta)),
            "contracting": np.flatnonzero(strain < -tol), "extending": np.flatnonzero(strain > tol),
            "B": r["B"], "F": r["F"], "pattern": p, "rest_fold_angle": float(rest_fold_angle),
            "sector_angle": float(sector_angle), "pressure": float(pressure)}
