"""The arc-Miura quadruped robot of Section 5.6.2 / Appendix C.3: geometry only.

Assembly of Appendix C.3, as read here (x = front/back, y = left/right):

* one *side* of the robot is [arc-Miura leg] + [Miura body block] + [arc-Miura leg]
  along x, the legs sharing their crest column with the body's end columns; the legs
  are folded into arcs that curve down (``arc_miura_pattern_fold``; ``ii = 2`` is the
  rear leg, whose last column is at the crest);
* a Miura bridge of ``bridge_rows`` rows (C.3: yN3 = 3, "minimum 3") joins the two
  sides along y; with C.3's ``miura_original`` (z alternating with the column, zig-zag
  offset ``v = b cos(eta_Z/2)`` on even rows) the two body blocks and the bridge are
  one continuous Miura strip of ``2 rows + bridge_rows`` rows, which is mirror
  symmetric about its middle row when ``bridge_rows`` is odd (the right side is the
  left side mirrored in y, C.3's ``flip``);
* both Miura and arc-Miura are folded to the same dihedral ``fold_angle`` (C.3's th_A)
  at the straight creases, so eta_Z, the row spacing b1 sin(eta_MZ/2) and the zig-zag
  offset of the shared columns agree; each leg is placed by the rigid motion that puts
  its crest column onto the body column (exact to round-off; the tests check that the
  whole assembly is an isometry of the flat assembly).

Reading of "4 x 7" and "11 x 3": the legs are ``leg_columns = 5`` node columns (4 of
their own plus the crest column shared with the body, C.3's ``(xN2-1)*yN2`` leg nodes)
by ``rows = 7`` rows, i.e. 4 x 7; the bridge is ``bridge_rows = 3`` rows across the
body's node columns (C.3's ``xN3 = xN1``). With C.3's own ``yN1 = 4`` rows
(``rows=4``) the body strip is 4 + 3 + 4 = 11 rows by 3 columns, which is one way to
read "11 x 3 Miura-ori bridge".

Departure from C.3 (exact front/back mirror symmetry). A Miura strip whose zig-zag
columns all point the same way (+v on even rows) has no mirror plane x = const, and
C.3's 3-column body (leg + 3 columns + leg) is only a glide/rotation image of itself.
To make the robot exactly mirror symmetric front/back, the rear half (rear legs and
``(body_columns + 1) / 2`` body node columns) is built as in C.3 and the front half is
its mirror image in the plane x = 0; the two halves are joined by one strip of
isosceles trapezoid facets straddling x = 0 (row edges along x, mean length ``a``).
Those facets keep the sheet developable only if each half is pitched about y by
psi with cos(psi) = cos(gamma) / cos(eta_Z / 2) (then the straddle facets' base angle
is gamma, as in the flat pattern); the halves are pitched up towards the mid-plane
(the body is a ridge and the legs hang down, their tips curling slightly back under the body at the defaults). Hence
``body_columns`` counts the body's *facet* columns between the two legs' crest columns
(must be odd: (body_columns - 1) / 2 Miura strips per half plus the straddle strip);
C.3's xN1 = 3 nodes (2 facet columns) has no exactly symmetric counterpart, and the
default 3 gives 4 body node columns.

Node order: leg1, leg2, leg3, leg4 (the legs' own nodes, crest column excluded, in
(column, row) order from the tip), then the body strip (column-major, rows
bottom-up, bridge rows included). Legs: leg1 front-left, leg2 front-right,
leg3 rear-left, leg4 rear-right (front = +x, left = +y). The gaits' signals map onto them
by :data:`origami_mj.robots.quadruped.robot.TEXT_LEG_ORDER` (the trot pairs the diagonal legs 1 &
4, the bound the front legs 1 & 2).
"""

from __future__ import annotations

import math

import numpy as np

from origami_mj.validation import check_angle, check_length, check_pattern_size

from origami_mj.patterns.arc_miura import check_arc_miura_params, arc_miura, arc_miura_flat_nodes
from origami_mj.patterns.pattern import FACET, FOLD, CreasePattern, build_topology, require


def _int_param(val, name, lo, odd=False):
    ok = isinstance(val, (int, np.integer)) and not isinstance(val, bool) and val >= lo
    if odd:
        ok = ok and val % 2 == 1
    require(ok, name, val, f"an {'odd ' if odd else ''}integer >= {lo}")


def _kabsch(src, dst):
    """Rotation r and translation t with r @ src + t ~ dst (rows are points)."""
    cs, cd = src.mean(0), dst.mean(0)
    u, _, vt = np.linalg.svd((src - cs).T @ (dst - cd))
    d = np.sign(np.linalg.det(vt.T @ u.T))
    r = vt.T @ np.diag([1.0, 1.0, d]) @ u.T
    return r, cd - r @ cs


def _half(leg, leg_flat, n_x, rows, h, nrows, body_xyz, straddle, folded, psi):
    """Rear half (x < 0 before mirroring): dict (column, row) -> position.

    Columns 0 .. n_x - 2 are the legs' own columns (0 = tip), n_x - 1 .. n_x - 2 + h
    the body columns (the first is the legs' crest column).
    """
    pos = {}
    for k in range(h):
        for g in range(nrows):
            pos[(n_x - 1 + k, g)] = body_xyz(k, g)
    src_leg = leg if folded else leg_flat
    crest = src_leg[(n_x - 1) * rows:]
    target = np.array([pos[(n_x - 1, g)] for g in range(rows)])
    r, t = _kabsch(crest, target)
    placed = src_leg @ r.T + t
    resid = np.abs(placed[(n_x - 1) * rows:] - target).max()
    if resid > 1e-9 * max(1.0, np.abs(target).max()):  # pragma: no cover - geometry bug
        raise RuntimeError(f"leg does not fit the body column (residual {resid:.3g} m)")
    y_mid = (nrows - 1) * target[1, 1] if rows > 1 else 0.0  # 2 * y of the mid row
    for c in range(n_x - 1):
        for r_ in range(rows):
            p = placed[c * rows + r_]
            pos[(c, r_)] = p
            pos[(c, nrows - 1 - r_)] = np.array([p[0], y_mid - p[1], p[2]])
    # pitch about y, then put the straddle mid-plane at x = 0
    cp, sp = math.cos(psi), math.sin(psi)
    for key, p in pos.items():
        pos[key] = np.array([p[0] * cp + p[2] * sp, p[1], -p[0] * sp + p[2] * cp])
    x_last = pos[(n_x - 2 + h, 0)][0]
    shift = x_last + straddle / 2
    for key in pos:
        pos[key] = pos[key] - np.array([shift, y_mid / 2, 0.0])
    return pos


def arc_miura_quadruped(
    leg_columns: int = 5,
    rows: int = 7,
    body_columns: int = 3,
    bridge_rows: int = 3,
    fold_angle: float = 0.8 * math.pi,
    l1: float = 0.008,
    b1: float = 0.010,
    sector_angle1: float = math.radians(70.0),
    sector_angle2: float = math.radians(50.0),
    a: float = 0.011,
    b: float = 0.010,
    gamma: float = math.radians(70.0),
) -> CreasePattern:
    """The folded four-legged arc-Miura robot (lengths in m, angles in rad).

    Args:
        leg_columns: node columns of each arc-Miura leg including the crest column
            shared with the body; odd integer >= 3 (C.3 xN2 = 5).
        rows: rows of each side (legs and body block), integer >= 2 (Section 5.6.2: 7;
            C.3 yN1 = yN2 = 4).
        body_columns: facet columns of the body between the legs' crest columns;
            odd integer >= 1 (see the module docstring; body has body_columns + 1
            node columns).
        bridge_rows: Miura rows of the bridge between the sides; odd integer >= 1
            (C.3 yN3 = 3).
        fold_angle: th_A, dihedral angle at the straight creases, rad in (0, pi)
            (C.3's th_A(3) = 0.8 pi).
        l1, b1, sector_angle1, sector_angle2: the arc-Miura leg, see
            :func:`origami_mj.patterns.arc_miura.arc_miura` (C.3: 8 mm, 10 mm, 70, 50 deg).
        a, b, gamma: the body/bridge Miura (C.3 ``miura_original``): straight crease a
            (C.3: 1.1 b = 11 mm), zig-zag crease b and sector angle gamma; b and gamma
            must equal b1 and sector_angle1 (the shared columns), as in C.3.

    Returns a CreasePattern whose nodes are the folded robot, translated so that the
    body's mirror planes are x = 0 and y = 0 and min z = 0 (the feet).
    """
    _check_quadruped(leg_columns, rows, body_columns, bridge_rows, fold_angle, l1, b1,
                     sector_angle1, sector_angle2, a, b, gamma)
    n_x, h = leg_columns, (body_columns + 1) // 2
    nrows = 2 * rows + bridge_rows
    n_cols = 2 * (n_x - 1 + h)  # all node columns, rear tip = 0
    keys, body_keys, nodes, flat = _quadruped_nodes(
        n_x, rows, h, nrows, n_cols, bridge_rows, fold_angle, l1, b1, sector_angle1,
        sector_angle2, a, b, gamma)
    index = {key: i for i, key in enumerate(keys)}
    faces, diagonals = _quadruped_facets(index, flat, n_cols, nrows)
    topo = build_topology(nodes, faces, diagonals)
    groups, node_sets = _quadruped_groups(topo, keys, body_keys, index, nodes, n_x, rows,
                                          nrows, n_cols, bridge_rows)
    pattern = CreasePattern.from_topology(
        nodes, faces, topo,
        groups=groups,
        node_sets=node_sets,
        name=f"arc_miura_quadruped_{n_x}x{rows}",
    )
    phi = pattern.fold_angles()
    pattern.mv = np.where(pattern.hinge_kind == FOLD, np.sign(np.round(phi - math.pi, 9)), 0).astype(int)
    pattern.validate()
    pattern.flat_nodes = flat  # the flat assembly, same node order (for isometry checks)
    return pattern


def _check_quadruped(leg_columns, rows, body_columns, bridge_rows, fold_angle, l1, b1,
                     sector_angle1, sector_angle2, a, b, gamma) -> None:
    """Every argument of :func:`arc_miura_quadruped` in its range, or a ValueError."""
    _int_param(leg_columns, "leg_columns", 3, odd=True)
    _int_param(rows, "rows", 2)
    _int_param(body_columns, "body_columns", 1, odd=True)
    _int_param(bridge_rows, "bridge_rows", 1, odd=True)
    check_pattern_size(f"leg_columns={leg_columns}, rows={rows}: a quadruped",
                       (2 * leg_columns + body_columns + 1) * (2 * rows + bridge_rows))
    check_arc_miura_params(l1, b1, sector_angle1, sector_angle2)
    check_angle("fold_angle", fold_angle, 0.0, math.pi,
                note=" (pi is flat, where the legs do not hang)")
    check_length("a", a)
    check_length("b", b)
    check_angle("gamma", gamma, 0.0, math.pi / 2)
    require(math.isfinite(b) and abs(b - b1) <= 1e-12 * b1, "b", b,
            f"equal to b1={b1!r} (the body shares the legs' crest columns)")
    require(abs(gamma - sector_angle1) <= 1e-12, "gamma", gamma,
            f"equal to sector_angle1={sector_angle1!r} (shared crest columns)")
    require(a > b * math.cos(gamma), "a", a,
            f"> b cos(gamma) = {b * math.cos(gamma)!r} m (straddle facets)")


def _quadruped_nodes(n_x, rows, h, nrows, n_cols, bridge_rows, fold_angle, l1, b1,
                     sector_angle1, sector_angle2, a, b, gamma):
    """(node keys (column, row), the body's keys, folded nodes (m), flat nodes (m)): the
    rear half built from the arc-Miura legs and the body/bridge Miura, mirrored in x."""
    # C.3 miura_original at th_A (folded) and at pi (flat)
    def miura(th):
        et_z = math.acos(min(1.0, math.sin(gamma) ** 2 * math.cos(th) + math.cos(gamma) ** 2))
        et_a = math.acos(max(-1.0, 1 - 4 * math.cos(gamma) ** 2 / (1 + math.cos(et_z))))
        L, H = a * math.sin(et_a / 2), a * math.cos(et_a / 2)
        v, w = b * math.cos(et_z / 2), b * math.sin(et_z / 2)
        return (lambda k, g: np.array([k * L + (v if g % 2 else 0.0), g * w,
                                       H if k % 2 else 0.0])), et_z

    body_fold, et_z = miura(fold_angle)
    body_flat, _ = miura(math.pi)
    psi = math.acos(math.cos(gamma) / math.cos(et_z / 2))
    straddle = a + b * math.cos(gamma)  # row edge on even (0-based) rows
    leg = arc_miura(n_x, rows, l1, b1, sector_angle1, sector_angle2, fold_angle,
                    anchor="last").nodes
    leg_flat = arc_miura_flat_nodes(n_x, rows, l1, b1, sector_angle1, sector_angle2)
    args = (leg, leg_flat, n_x, rows, h, nrows)
    half_f = _half(*args, body_fold, straddle, True, -psi)
    half_0 = _half(*args, body_flat, straddle, False, 0.0)

    def mirror_key(c):
        return n_cols - 1 - c

    # node order: leg1 (front-left), leg2 (front-right), leg3 (rear-left),
    # leg4 (rear-right), then the body strip; the built half is the rear (x < 0)
    keys: list[tuple[int, int]] = []
    left_rows = range(nrows - rows, nrows)   # y > 0
    right_rows = range(rows)
    leg_keys = {
        1: [(mirror_key(c), g) for c in range(n_x - 1) for g in left_rows],
        2: [(mirror_key(c), g) for c in range(n_x - 1) for g in right_rows],
        3: [(c, g) for c in range(n_x - 1) for g in left_rows],
        4: [(c, g) for c in range(n_x - 1) for g in right_rows],
    }
    for k in (1, 2, 3, 4):
        keys += leg_keys[k]
    body_keys = [(c, g) for c in range(n_x - 1, n_cols - n_x + 1) for g in range(nrows)]
    keys += body_keys

    def place(half, key):
        c, g = key
        if c < n_cols // 2:
            return half[(c, g)]
        p = half[(mirror_key(c), g)]
        return np.array([-p[0], p[1], p[2]])

    nodes = np.array([place(half_f, k) for k in keys])
    flat = np.array([place(half_0, k) for k in keys])
    nodes[:, 2] -= nodes[:, 2].min()
    flat[:, 2] = 0.0
    return keys, body_keys, nodes, flat


def _quadruped_facets(index, flat, n_cols, nrows):
    """(triangles, facet diagonals): each quad of the grid split along its long diagonal
    in the flat assembly (the straddle trapezoids tie: alternate with the row)."""
    faces, diagonals = [], []
    for c in range(n_cols - 1):
        for g in range(nrows - 1):
            quad = [(c, g), (c + 1, g), (c, g + 1), (c + 1, g + 1)]
            if not all(q in index for q in quad):
                continue
            p00, p10, p01, p11 = (index[q] for q in quad)
            d1 = np.linalg.norm(flat[p11] - flat[p00])
            d2 = np.linalg.norm(flat[p01] - flat[p10])
            # long diagonal (the straddle trapezoids tie: alternate with the row)
            if d1 > d2 + 1e-12 or (abs(d1 - d2) <= 1e-12 and g % 2 == 0):
                faces += [(p00, p10, p11), (p00, p11, p01)]
                diagonals.append((p00, p11))
            else:
                faces += [(p00, p10, p01), (p10, p11, p01)]
                diagonals.append((p10, p01))
    return faces, diagonals


def _quadruped_groups(topo, keys, body_keys, index, nodes, n_x, rows, nrows, n_cols,
                      bridge_rows):
    """(crease groups, node sets) of the robot: each leg's creases (all, feedback, by leg
    column), its nodes and feet, the body and the bridge."""
    bars, hb, kind = topo["bars"], topo["hinge_bar"], topo["hinge_kind"]
    left_rows = range(nrows - rows, nrows)   # y > 0
    right_rows = range(rows)

    def mirror_key(c):
        return n_cols - 1 - c

    n_leg = (n_x - 1) * rows
    leg_of = np.zeros(len(nodes), dtype=int)
    for k in range(4):
        leg_of[k * n_leg:(k + 1) * n_leg] = k + 1
    col = np.array([k[0] for k in keys])
    row = np.array([k[1] for k in keys])
    ends = bars[hb]
    groups = {"fold": np.flatnonzero(kind == FOLD), "facet": np.flatnonzero(kind == FACET)}
    node_sets = {}
    feet_all = []
    for k in (1, 2, 3, 4):
        mine = np.arange((k - 1) * n_leg, k * n_leg)
        node_sets[f"leg{k}"] = mine
        in_leg = (leg_of[ends[:, 0]] == k) | (leg_of[ends[:, 1]] == k)
        groups[f"leg{k}_all"] = np.flatnonzero((kind == FOLD) & in_leg)
        # straight creases between the crest column and the leg's first own column
        crest_c = n_x - 1 if k >= 3 else mirror_key(n_x - 1)
        next_c = n_x - 2 if k >= 3 else mirror_key(n_x - 2)
        cc = np.sort(col[ends], axis=1)
        rows_k = left_rows if k in (1, 3) else right_rows
        fb = (kind == FOLD) & (cc[:, 0] == min(crest_c, next_c)) \
            & (cc[:, 1] == max(crest_c, next_c)) & (row[ends[:, 0]] == row[ends[:, 1]]) \
            & np.isin(row[ends[:, 0]], list(rows_k))
        idx = np.flatnonzero(fb)
        groups[f"leg{k}_feedback"] = idx[np.argsort(np.abs(row[ends[idx, 0]]
                                                            - (nrows - 1) / 2))]
        # the leg's creases by leg column (0 = tip .. n_x - 1 = crest, front legs
        # mirrored): 'zigzag{c}' lie in column c, 'straight{c}' join columns c and c + 1
        lc = col if k >= 3 else n_cols - 1 - col
        lce = lc[ends]
        in_rows = np.isin(row[ends], list(rows_k)).all(axis=1)
        for c in range(n_x):
            zz = (kind == FOLD) & in_leg & (lce[:, 0] == c) & (lce[:, 1] == c)
            if zz.any():
                groups[f"leg{k}_zigzag{c}"] = np.flatnonzero(zz)
            if c < n_x - 1:
                st = (kind == FOLD) & in_rows & (lce.min(axis=1) == c) & (lce.max(axis=1) == c + 1) \
                    & (row[ends[:, 0]] == row[ends[:, 1]])
                groups[f"leg{k}_straight{c}"] = np.flatnonzero(st)
        feet = mine[nodes[mine, 2] <= 1e-9]
        node_sets[f"feet_leg{k}"] = feet
        feet_all.append(feet)
    node_sets["feet"] = np.concatenate(feet_all)
    body_idx = np.array([index[k] for k in body_keys])
    in_bridge = np.array([rows <= k[1] < rows + bridge_rows for k in body_keys])
    node_sets["body"] = body_idx[~in_bridge]
    node_sets["bridge"] = body_idx[in_bridge]
    return groups, node_sets


def quadruped_flat_nodes(**kwargs) -> np.ndarray:
    """Flat-assembly node positions (m), same order as :func:`arc_miura_quadruped`."""
    return arc_miura_quadruped(**kwargs).flat_nodes
