"""Miura-ori sheets of n x m nodes, laid out exactly like the dissertation's ``miura_geom``.

Geometry (Appendix C.1, Eq. 2.1): crease lengths ``a`` (the straight creases, along y)
and ``b`` (the zig-zag creases, along x), sector angle ``gamma`` and fold angle
``theta`` (0 flat, pi/2 fully folded) give the unit-cell projections

    H = a sin(gamma) sin(theta)
    L = b tan(gamma) cos(theta) / sqrt(1 + cos^2(theta) tan^2(gamma))
    W = a sqrt(1 - sin^2(theta) sin^2(gamma))
    V = b / sqrt(1 + cos^2(theta) tan^2(gamma))

and node (column c, row r) sits at ``(c L, r W + V [c odd], H [r odd])``. The node
*numbering* reproduces ``miura_geom`` (a 3 x 3 base block, then copies along x, then
copies along y) so node indices, and the appendix's boundary conditions ``LE(1:2:end)``
etc., carry over one to one for odd n and m; other sizes continue the same scheme.
Each quadrilateral facet is split along its long diagonal (length
sqrt(a^2 + b^2 + 2 a b cos(gamma)) in the flat state), as the appendix does.
"""

from __future__ import annotations

import math

import numpy as np

from origami_mj.validation import check_angle, check_count, check_length, check_pattern_size

from .pattern import FACET, FOLD, CreasePattern, build_topology


def miura_cell(a: float, b: float, sector_angle: float, fold_angle: float) -> dict:
    """Unit-cell projections H, L, W, V (m) of ``miura_geom`` for angles in rad."""
    g, t = sector_angle, fold_angle
    root = math.sqrt(1.0 + math.cos(t) ** 2 * math.tan(g) ** 2)
    return {
        "H": a * math.sin(g) * math.sin(t),
        "L": b * math.tan(g) * math.cos(t) / root,
        "W": a * math.sqrt(1.0 - math.sin(t) ** 2 * math.sin(g) ** 2),
        "V": b / root,
    }


def miura_node_order(n: int, m: int) -> list[tuple[int, int]]:
    """Grid coordinates (column c, row r) in ``miura_geom``'s node order."""
    xn = max(0, math.ceil((n - 3) / 2))
    yn = max(0, math.ceil((m - 3) / 2))
    order: list[tuple[int, int]] = [(c, r) for r in range(3) for c in range(3)]
    for dc, r in ((1, 0), (2, 0), (1, 1), (2, 1), (1, 2), (2, 2)):
        order += [(dc + 2 * k, r) for k in range(1, xn + 1)]
    for i in range(1, yn + 1):
        order += [(0, 1 + 2 * i), (0, 2 + 2 * i), (1, 1 + 2 * i), (1, 2 + 2 * i),
                  (2, 1 + 2 * i), (2, 2 + 2 * i)]
        for dc, dr in ((1, 1), (2, 1), (1, 2), (2, 2)):
            order += [(dc + 2 * k, dr + 2 * i) for k in range(1, xn + 1)]
    return [(c, r) for c, r in order if c < n and r < m]


def miura_ori(
    n: int = 9,
    m: int = 9,
    a: float = 0.016,
    b: float = 0.010,
    sector_angle: float = math.radians(50.0),
    fold_angle: float = math.radians(60.0),
) -> CreasePattern:
    """A Miura-ori sheet of ``n`` (along x) by ``m`` (along y) nodes.

    Args:
        n: nodes along x (the zig-zag direction), >= 3.
        m: nodes along y (the straight-crease direction), >= 3.
        a: length of the straight creases, m (Table 5.1: 16 mm).
        b: length of the zig-zag creases, m (Table 5.1: 10 mm).
        sector_angle: gamma, rad, in (0, pi/2) (Table 5.1: 50 deg).
        fold_angle: theta, rad, in [0, pi/2) (Table 5.1: 60 deg).

    Crease groups: ``fold``, ``facet``, ``a_creases`` (straight, length a),
    ``b_creases`` (zig-zag, length b). Node sets: ``left_edge``, ``right_edge``,
    ``bottom_edge``, ``top_edge``, each in node-index order like the appendix's
    LE, RE, BE, TE.
    """
    n = check_count("n", n, minimum=3)
    m = check_count("m", m, minimum=3)
    check_pattern_size(f"n={n}, m={m}: a Miura-ori sheet", n * m)
    a = check_length("a", a)
    b = check_length("b", b)
    sector_angle = check_angle("sector_angle", sector_angle, 0.0, math.pi / 2)
    fold_angle = check_angle("fold_angle", fold_angle, 0.0, math.pi / 2, lo_open=False,
                             note=" (pi/2 is fully folded, degenerate)")

    order = miura_node_order(n, m)
    index = {cr: i for i, cr in enumerate(order)}
    cell = miura_cell(a, b, sector_angle, fold_angle)
    nodes = np.array(
        [(c * cell["L"], r * cell["W"] + (cell["V"] if c % 2 else 0.0),
          cell["H"] if r % 2 else 0.0) for c, r in order]
    )
    faces, diagonals = [], []
    for c in range(n - 1):
        for r in range(m - 1):
            p00, p10 = index[(c, r)], index[(c + 1, r)]
            p01, p11 = index[(c, r + 1)], index[(c + 1, r + 1)]
            if c % 2 == 0:  # long diagonal p00-p11
                faces += [(p00, p10, p11), (p00, p11, p01)]
                diagonals.append((p00, p11))
            else:  # long diagonal p10-p01
                faces += [(p00, p10, p01), (p10, p11, p01)]
                diagonals.append((p10, p01))
    topo = build_topology(nodes, faces, diagonals)
    bars = topo["bars"]
    coords = np.array(order)
    # a crease bar joins two nodes of one column (straight, length a) or one row (b)
    same_col = coords[bars[:, 0], 0] == coords[bars[:, 1], 0]
    hb = topo["hinge_bar"]
    kind = topo["hinge_kind"]
    pattern = CreasePattern.from_topology(
        nodes, faces, topo,
        groups={
            "fold": np.flatnonzero(kind == FOLD),
            "facet": np.flatnonzero(kind == FACET),
            "a_creases": np.flatnonzero((kind == FOLD) & same_col[hb]),
            "b_creases": np.flatnonzero((kind == FOLD) & ~same_col[hb]),
        },
        node_sets={
            "left_edge": np.array([index[(0, r)] for r in range(m)]),
            "right_edge": np.array([index[(n - 1, r)] for r in range(m)]),
            "bottom_edge": np.array([index[(c, 0)] for c in range(n)]),
            "top_edge": np.array([index[(c, m - 1)] for c in range(n)]),
        },
        name=f"miura_{n}x{m}",
    )
    if fold_angle > 0:
        phi = pattern.fold_angles()
        pattern.mv = np.where(kind == FOLD, np.sign(phi - math.pi), 0).astype(int)
    pattern.validate()
    return pattern


def appendix_fixed_axes(pattern: CreasePattern) -> dict[str, np.ndarray]:
    """The boundary conditions of Appendix C.1 for a Miura sheet.

    Every other left-edge node fixed in x, the first left-edge node fixed in y,
    every other left- and right-edge node fixed in z (5 + 1 + 10 nodes for 9 x 9).
    """
    le, re = pattern.node_sets["left_edge"], pattern.node_sets["right_edge"]
    return {
        "x": np.array(le[::2]),
        "y": np.array(le[:1]),
        "z": np.concatenate([le[::2], re[::2]]),
    }
