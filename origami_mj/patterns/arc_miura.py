"""The arc-Miura leg of the quadruped robot (Appendix C.3, Section 5.6.2).

A Miura-like sheet whose zig-zag crease columns alternate between two sector angles,
gamma1 (odd columns of the appendix, 1-based) and gamma2 (even columns). Folding it
turns the row creases, which a plain Miura folds into a straight zig-zag, into a zig-zag
wrapped around a circle: the folded sheet is an arc (a leg).

Flat geometry (``Arc_Miura``; lengths in m, angles in rad). Given the straight-crease
length ``l1``, the zig-zag crease length ``b1`` and the sector angles gamma1 > gamma2:

    b2 = b1 sin(gamma1) / sin(gamma2)     second zig-zag crease length
    w  = b1 sin(gamma1) = b2 sin(gamma2)  row spacing (along y)
    v1 = b1 cos(gamma1),  v2 = b2 cos(gamma2)
    l2 = l1 + v2 - v1                     second straight-crease length
    a1 = l1 + l2                          period along x

Node (column i, row j), 1-based as in the appendix, is at y = (j - 1) w, z = 0 and

    x = (i-1)/2 a1           (i odd,  j odd)      x = i/2 a1 - l2        (i even, j odd)
    x = v1 + (i-1)/2 a1      (i odd,  j even)     x = v1 + i/2 a1 - l1   (i even, j even)

so odd rows have straight creases l1, l2, l1, ... and even rows l2, l1, ...; the zig-zag
creases of odd columns have length b1 at angle gamma1 to the x axis, those of even
columns b2 at gamma2. Every facet is a trapezoid; it is split along its long diagonal
(the one joining its two acute corners, length
f_l = sqrt(l2^2 + b1^2 - 2 l2 b1 cos(pi - gamma1)), the appendix's facet-bending length
``f_l``): the diagonal runs (i, j) - (i+1, j+1) for odd j and (i, j+1) - (i+1, j) for
even j (1-based).

Folded geometry (``arc_miura_pattern_fold``), for the dihedral angle th_A at the straight
creases (pi flat; the appendix folds to 0.8 pi):

    cos(eta_Z(g)) = sin^2(g) cos(th_A) + cos^2(g)          zig-zag angle in plan
    cos(eta_A(g)) = 1 - 4 cos^2(g) / (1 + cos(eta_Z(g)))   zig-zag angle in elevation
    eta_VA = eta_A(gamma2),  eta_MA = eta_A(gamma1),  eta_MZ = eta_Z(gamma1)
    zeta  = eta_VA - eta_MA                       turn of the arc per period (2 columns)
    R1 = sqrt((l1^2 + l2^2 - 2 l1 l2 cos eta_VA) / (2 (1 - cos zeta)))   odd columns
    R2 = sqrt((l1^2 + l2^2 - 2 l1 l2 cos eta_MA) / (2 (1 - cos zeta)))   even columns
    zeta_a2 = acos((R1^2 + R2^2 - l2^2) / (2 R1 R2))        arc angle of an l2 crease
    zeta_b1 = acos((2 R1^2 - b1^2 cos^2(eta_MZ/2)) / (2 R1^2))   of a b1 crease in plan

and node (i, j) sits at x = r sin(th), y = (j - 1) b1 sin(eta_MZ/2), z = r cos(th)
(r = R1 for odd i, R2 for even i), then shifted so node 1 has z = 0, with

    th = (i-1) zeta/2                  (i odd,  j odd)
    th = (i-1) zeta/2 + zeta_b1        (i odd,  j even)
    th = (i-2) zeta/2 + zeta - zeta_a2 (i even, j odd)
    th = (i-2) zeta/2 + zeta_b1 + zeta_a2  (i even, j even).

The nodes therefore lie on two coaxial cylinders about an axis parallel to y through
(0, *, -R1) (after the shift): column pairs rotate by zeta about it, so the sheet curves
downward (-z) as x grows, with total turn (n_x - 1) zeta / 2 between the centre lines of
the end columns of the same parity. This fold is an isometry of the flat sheet: every
crease and diagonal keeps its flat length and every facet stays planar (the tests check
both to 1e-12).

Reading of the OCR-damaged MATLAB: ``11`` is ``l1`` and ``12`` is ``l2`` (e.g.
``l2 = l1 + b2 cos(gamma2) - b1 cos(gamma1)``, ``a1 = l1 + l2``, the argument lists of
``Arc_Miura`` and ``arc_miura_pattern_fold``); ``mod(i,2)==~0`` is ``mod(i,2)==1`` (``~0``
is 1 in MATLAB), i.e. "i odd"; ``f_1`` / ``f_l`` are one variable, the long diagonal;
``a<sup>2</sup>`` is ``a^2``. The first ``for i = xN, for j = yN`` loop of
``arc_miura_pattern_fold`` only evaluates th at the last node (``thmax``); call 2
(``ii = 2``) rotates the arc by -thmax so that the *last* column is at the crest, which
the assembly uses for the leg on the other side of the body (``anchor='last'`` here).
Node numbering follows the appendix: columns outer, rows inner, node (i, j) has 0-based
index (i-1) n_y + (j-1).

Defaults are the appendix's leg (mm converted to m): l1 = 8 mm, b1 = b = 10 mm,
gamma1 = gamma = 70 deg, gamma2 = 50 deg, xN2 = 5 columns, yN2 = yN1 = 4 rows, folded to
th_A = 0.8 pi (the ``th_A(3)`` used there). Section 5.6.2's robot uses four "4 x 7"
legs; with the appendix's assembly, which shares one column of each leg with the body
(``(xN2-1)*yN2`` leg nodes), that reads as n_x = 5 (4 own columns) and n_y = 7 rows (the
comment "for 7 y nodes in leg"); ``arc_miura(4, 7)`` or ``arc_miura(5, 7)`` both build.
The body Miura, the bridge and the assembly of the full robot are not generated here.
"""

from __future__ import annotations

import math

import numpy as np

from origami_mj.validation import check_angle, check_count, check_length, check_pattern_size

from .pattern import FACET, FOLD, CreasePattern, build_topology, require


def check_arc_miura_params(l1, b1, sector_angle1, sector_angle2):
    """Raise ``ValueError`` naming the first arc-Miura parameter out of its range (lengths
    l1, b1 in m; sector angles in rad)."""
    check_length("l1", l1)
    check_length("b1", b1)
    check_angle("sector_angle1", sector_angle1, 0.0, math.pi / 2)
    check_angle("sector_angle2", sector_angle2, 0.0, math.pi / 2)
    require(0 < sector_angle2 < sector_angle1, "sector_angle2", sector_angle2,
            f"in (0, sector_angle1={sector_angle1!r}) rad (equal angles give a plain "
            "Miura-ori; swap the angles to bend the other way)")


def arc_miura_cell(
    l1: float = 0.008,
    b1: float = 0.010,
    sector_angle1: float = math.radians(70.0),
    sector_angle2: float = math.radians(50.0),
) -> dict:
    """Flat-state crease lengths of ``Arc_Miura`` (m): b2, l2, w, v1, v2, a1, f_l, f_min.

    ``f_l`` is the long facet diagonal used for the triangulation, ``f_min`` the short
    one (joining the obtuse corners of an l2 facet), as in the appendix.
    """
    check_arc_miura_params(l1, b1, sector_angle1, sector_angle2)
    g1, g2 = sector_angle1, sector_angle2
    b2 = b1 * math.sin(g1) / math.sin(g2)
    v1, v2 = b1 * math.cos(g1), b2 * math.cos(g2)
    l2 = l1 + v2 - v1
    return {
        "b2": b2,
        "l2": l2,
        "w": b2 * math.sin(g2),
        "v1": v1,
        "v2": v2,
        "a1": l1 + l2,
        "f_l": math.sqrt(l2**2 + b1**2 - 2 * l2 * b1 * math.cos(math.pi - g1)),
        "f_min": math.sqrt(l2**2 + b2**2 - 2 * l2 * b2 * math.cos(g2)),
    }


def arc_miura_fold(
    fold_dihedral: float,
    l1: float = 0.008,
    b1: float = 0.010,
    sector_angle1: float = math.radians(70.0),
    sector_angle2: float = math.radians(50.0),
) -> dict:
    """Arc parameters of ``arc_miura_pattern_fold`` at th_A = ``fold_dihedral`` (rad).

    Returns the zig-zag angles ``eta_VA``, ``eta_MA``, ``eta_MZ`` (rad), the turn per
    two columns ``zeta`` (rad, > 0), the radii ``R1`` (odd columns) and ``R2`` (even
    columns) in m, and the arc angles ``zeta_a2``, ``zeta_b1`` (rad). Needs
    fold_dihedral in (0, pi): the flat sheet (pi) has infinite radii.
    """
    check_arc_miura_params(l1, b1, sector_angle1, sector_angle2)
    require(0 < fold_dihedral < math.pi, "fold_dihedral", fold_dihedral,
            "in (0, pi) rad for a folded arc (pi is flat)")
    cell = arc_miura_cell(l1, b1, sector_angle1, sector_angle2)
    l2 = cell["l2"]
    g1, g2, th = sector_angle1, sector_angle2, fold_dihedral

    def eta(g):
        cos_z = math.sin(g) ** 2 * math.cos(th) + math.cos(g) ** 2
        cos_a = 1 - 4 * math.cos(g) ** 2 / (1 + cos_z)
        return math.acos(min(1.0, max(-1.0, cos_z))), math.acos(min(1.0, max(-1.0, cos_a)))

    _, eta_va = eta(g2)
    eta_mz, eta_ma = eta(g1)
    zeta = eta_va - eta_ma
    r1 = math.sqrt((l1**2 + l2**2 - 2 * l1 * l2 * math.cos(eta_va)) / (2 * (1 - math.cos(zeta))))
    r2 = math.sqrt((l1**2 + l2**2 - 2 * l1 * l2 * math.cos(eta_ma)) / (2 * (1 - math.cos(zeta))))
    zeta_a2 = math.acos(min(1.0, (r1**2 + r2**2 - l2**2) / (2 * r1 * r2)))
    zeta_b1 = math.acos((2 * r1**2 - b1**2 * math.cos(eta_mz / 2) ** 2) / (2 * r1**2))
    return {
        "eta_VA": eta_va,
        "eta_MA": eta_ma,
        "eta_MZ": eta_mz,
        "zeta": zeta,
        "R1": r1,
        "R2": r2,
        "zeta_a2": zeta_a2,
        "zeta_b1": zeta_b1,
        "row_spacing": b1 * math.sin(eta_mz / 2),
    }


def _flat_nodes(n_x, n_y, l1, cell):
    a1, l2, v1, w = cell["a1"], cell["l2"], cell["v1"], cell["w"]
    out = []
    for i in range(1, n_x + 1):
        for j in range(1, n_y + 1):
            if i % 2 and j % 2:
                x = (i - 1) / 2 * a1
            elif not i % 2 and j % 2:
                x = i / 2 * a1 - l2
            elif not i % 2 and not j % 2:
                x = v1 + i / 2 * a1 - l1
            else:
                x = v1 + (i - 1) / 2 * a1
            out.append((x, (j - 1) * w, 0.0))
    return np.array(out)


def _folded_nodes(n_x, n_y, fold, anchor):
    zeta, za2, zb1 = fold["zeta"], fold["zeta_a2"], fold["zeta_b1"]

    def theta(i, j):
        if i % 2 and j % 2:
            return (i - 1) * zeta / 2
        if i % 2:
            return (i - 1) * zeta / 2 + zb1
        if j % 2:
            return (i - 2) * zeta / 2 + zeta - za2
        return (i - 2) * zeta / 2 + zb1 + za2

    shift = theta(n_x, n_y) if anchor == "last" else 0.0
    out = []
    for i in range(1, n_x + 1):
        r = fold["R1"] if i % 2 else fold["R2"]
        for j in range(1, n_y + 1):
            th = theta(i, j) - shift
            out.append((r * math.sin(th), (j - 1) * fold["row_spacing"], r * math.cos(th)))
    nodes = np.array(out)
    nodes[:, 2] -= nodes[0, 2]
    return nodes


def arc_miura(
    n_x: int = 5,
    n_y: int = 4,
    l1: float = 0.008,
    b1: float = 0.010,
    sector_angle1: float = math.radians(70.0),
    sector_angle2: float = math.radians(50.0),
    fold_dihedral: float = 0.8 * math.pi,
    anchor: str = "first",
) -> CreasePattern:
    """An arc-Miura sheet of ``n_x`` columns (along x) by ``n_y`` rows (along y).

    Args:
        n_x: columns (zig-zag crease lines), integer >= 2 (appendix xN2 = 5; odd makes
            the column sequence palindromic, as the appendix needs to match both legs).
        n_y: rows (straight crease lines), integer >= 2 (appendix yN2 = 4).
        l1: straight-crease length next to the first column, m (appendix: 8 mm).
        b1: zig-zag crease length of the odd (gamma1) columns, m (appendix: b = 10 mm).
        sector_angle1: gamma1, rad, in (0, pi/2) (appendix: 70 deg).
        sector_angle2: gamma2, rad, in (0, gamma1) (appendix: 50 deg).
        fold_dihedral: th_A, the dihedral angle at the straight creases, rad, in
            (0, pi]; pi is the flat sheet, the appendix's folded state is 0.8 pi.
        anchor: ``'first'`` puts the first column at the crest of the arc (node 0 at the
            origin, the appendix's ``ii = 1``); ``'last'`` rotates the arc so the last
            column is level (``ii = 2``, node 0 still at z = 0).

    Node (column c, row r), 0-based, has index ``c n_y + r``; the reference state is
    the folded one (or the flat one for fold_dihedral = pi). Crease groups: ``fold``,
    ``facet``, ``l_creases`` (straight, along x; lengths l1 and l2), ``b_creases``
    (zig-zag; b1 in even 0-based columns, b2 in odd ones), ``b1_creases``,
    ``b2_creases``. Node sets: ``left_edge`` (c = 0), ``right_edge`` (c = n_x - 1),
    ``bottom_edge`` (r = 0), ``top_edge`` (r = n_y - 1), in node-index order. ``mv``
    is the sign of phi - pi of each fold crease in the folded state (0 when flat): with
    faces counter-clockwise seen from +z of the flat sheet (the convex outside of the
    arc) the b1 creases are mountains, the b2 creases valleys and the straight creases
    alternate, with phi = th_A or 2 pi - th_A.

    For odd n_x and even n_y (the appendix's 5 x 4) ``anchor='last'`` is the
    ``'first'`` leg turned by 180 deg about z (nodes relabelled (c, r) ->
    (n_x-1-c, n_y-1-r)), i.e. the congruent leg for the other side of the body.
    """
    n_x = check_count("n_x", n_x, minimum=2)
    n_y = check_count("n_y", n_y, minimum=2)
    check_pattern_size(f"n_x={n_x}, n_y={n_y}: an arc-Miura sheet", n_x * n_y)
    cell = arc_miura_cell(l1, b1, sector_angle1, sector_angle2)
    check_angle("fold_dihedral", fold_dihedral, 0.0, math.pi, hi_open=False,
                note=" (pi is flat)")
    require(anchor in ("first", "last"), "anchor", anchor, "'first' or 'last'")

    flat = _flat_nodes(n_x, n_y, l1, cell)
    folded = fold_dihedral < math.pi
    if folded:
        nodes = _folded_nodes(n_x, n_y, arc_miura_fold(fold_dihedral, l1, b1, sector_angle1,
                                                       sector_angle2), anchor)
    else:
        nodes = flat

    def index(c, r):
        return c * n_y + r

    faces, diagonals = [], []
    for c in range(n_x - 1):
        for r in range(n_y - 1):
            p00, p10 = index(c, r), index(c + 1, r)
            p01, p11 = index(c, r + 1), index(c + 1, r + 1)
            if r % 2 == 0:  # long diagonal p00-p11
                faces += [(p00, p10, p11), (p00, p11, p01)]
                diagonals.append((p00, p11))
            else:  # long diagonal p01-p10
                faces += [(p00, p10, p01), (p10, p11, p01)]
                diagonals.append((p10, p01))
    topo = build_topology(nodes, faces, diagonals)
    bars, hb, kind = topo["bars"], topo["hinge_bar"], topo["hinge_kind"]
    col = bars // n_y
    same_col = col[:, 0] == col[:, 1]
    is_b = (kind == FOLD) & same_col[hb]
    b1_col = (col[hb, 0] % 2) == 0
    pattern = CreasePattern.from_topology(
        nodes, faces, topo,
        groups={
            "fold": np.flatnonzero(kind == FOLD),
            "facet": np.flatnonzero(kind == FACET),
            "l_creases": np.flatnonzero((kind == FOLD) & ~same_col[hb]),
            "b_creases": np.flatnonzero(is_b),
            "b1_creases": np.flatnonzero(is_b & b1_col),
            "b2_creases": np.flatnonzero(is_b & ~b1_col),
        },
        node_sets={
            "left_edge": np.array([index(0, r) for r in range(n_y)]),
            "right_edge": np.array([index(n_x - 1, r) for r in range(n_y)]),
            "bottom_edge": np.array([index(c, 0) for c in range(n_x)]),
            "top_edge": np.array([index(c, n_y - 1) for c in range(n_x)]),
        },
        name=f"arc_miura_{n_x}x{n_y}",
    )
    if folded:
        phi = pattern.fold_angles()
        pattern.mv = np.where(kind == FOLD, np.sign(phi - math.pi), 0).astype(int)
    pattern.validate()
    return pattern


def arc_miura_flat_nodes(
    n_x: int = 5,
    n_y: int = 4,
    l1: float = 0.008,
    b1: float = 0.010,
    sector_angle1: float = math.radians(70.0),
    sector_angle2: float = math.radians(50.0),
) -> np.ndarray:
    """Flat-state node positions (m) of ``Arc_Miura`` in the same order as :func:`arc_miura`."""
    n_x = check_count("n_x", n_x, minimum=2)
    n_y = check_count("n_y", n_y, minimum=2)
    check_pattern_size(f"n_x={n_x}, n_y={n_y}: an arc-Miura sheet", n_x * n_y)
    return _flat_nodes(n_x, n_y, l1, arc_miura_cell(l1, b1, sector_angle1, sector_angle2))
