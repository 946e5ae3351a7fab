"""The earthworm-inspired Miura crawler of Section 5.6.1 (Figure 5.11(b)): geometry only.

Two 3 x 9 Miura-ori strips side by side, joined by a stiff zig-zag ridge. Our reading:
one Miura sheet of 7 columns (x, across the body) by 9 rows (y, the travel direction):
columns 0-2 are the left strip, columns 4-6 the right strip, and column 3 is the ridge:
its straight creases form a zig-zag line along y (the sheet's profile, alternating
between the ground and the top) that joins the two strips' inner edges. The ridge is
stiff through its creases' stiffness (set by the robot, ``groups['ridge']``), not through
its geometry, so the two halves stay kinematically compatible and can still move
differentially (the text's reason for the bridge: turning).

Along y the sheet is a zig-zag in elevation: even rows lie on the ground (bottom
creases), odd rows are up (top creases). Folding a band of rows shortens it along y and
raises it, the segment contraction of peristalsis. The body is split into four segments
of two facet rows each, segment s spanning rows 2s .. 2s+2 (rear to front, +y is front):

* ``groups['segment{s}']``: the zig-zag (b) creases of segment s's top row 2s+1 inside
  the strips: the feedback creases that fold segment s;
* ``groups['bottom_row{r}']``: the b creases of bottom row r (r = 2, 4, 6), whose fold
  grips the ground;
* ``node_sets['anchor_row{r}']``: the strip vertices on bottom row r (the anchors);
* ``node_sets['left_strip']``, ``['right_strip']``, ``['ridge']``.

Defaults are the appendix's Miura cell (C.1, in SI): a = 11 mm, b = 10 mm, sector angle
50 deg, fold angle 60 deg.
"""

from __future__ import annotations

import math

import numpy as np

from origami_mj.patterns.miura import miura_node_order, miura_ori
from origami_mj.patterns.pattern import FOLD, CreasePattern, require

STRIP_COLUMNS = 3
SEGMENTS = 4


def miura_crawler(rows: int = 9, strip_columns: int = STRIP_COLUMNS, a: float = 0.011,
                  b: float = 0.010, sector_angle: float = math.radians(50.0),
                  fold_angle: float = math.radians(60.0)) -> CreasePattern:
    """Two ``strip_columns`` x ``rows`` Miura strips joined by a one-column ridge.

    Args:
        rows: vertices along the travel direction (odd, >= 5; 9 in the text). The body
            has (rows - 1) / 2 segments of two facet rows; the text's four need 9.
        strip_columns: vertices across each strip (>= 2; 3 in the text).
        a, b, sector_angle, fold_angle: the Miura cell (m, rad), see
            :func:`~origami_mj.patterns.miura.miura_ori`.
    """
    require(isinstance(rows, (int, np.integer)) and rows >= 5 and rows % 2 == 1, "rows",
            rows, "an odd integer >= 5")
    require(isinstance(strip_columns, (int, np.integer)) and strip_columns >= 2,
            "strip_columns", strip_columns, "an integer >= 2")
    n = 2 * strip_columns + 1
    p = miura_ori(n, rows, a=a, b=b, sector_angle=sector_angle, fold_angle=fold_angle)
    order = miura_node_order(n, rows)
    cr = np.array(order)  # (node, 2): column, row
    ridge_col = strip_columns
    in_strip = cr[:, 0] != ridge_col
    bar_nodes = p.bars[p.hinge_bar]  # (nh, 2)
    c0, c1 = cr[bar_nodes[:, 0], 0], cr[bar_nodes[:, 1], 0]
    r0, r1 = cr[bar_nodes[:, 0], 1], cr[bar_nodes[:, 1], 1]
    fold = p.hinge_kind == FOLD
    b_crease = fold & (r0 == r1)
    a_crease = fold & (c0 == c1)
    strip_bar = in_strip[bar_nodes[:, 0]] & in_strip[bar_nodes[:, 1]]
    groups = dict(p.groups)
    n_seg = (rows - 1) // 2
    for s in range(n_seg):
        groups[f"segment{s}"] = np.flatnonzero(b_crease & strip_bar & (r0 == 2 * s + 1))
    node_sets = dict(p.node_sets)
    for r in range(2, rows - 1, 2):
        groups[f"bottom_row{r}"] = np.flatnonzero(b_crease & (r0 == r))
        node_sets[f"anchor_row{r}"] = np.flatnonzero(in_strip & (cr[:, 1] == r))
    groups["ridge"] = np.flatnonzero(a_crease & (c0 == ridge_col))
    node_sets["left_strip"] = np.flatnonzero(cr[:, 0] < ridge_col)
    node_sets["right_strip"] = np.flatnonzero(cr[:, 0] > ridge_col)
    node_sets["ridge"] = np.flatnonzero(cr[:, 0] == ridge_col)
    node_sets["front_row"] = np.flatnonzero(cr[:, 1] == rows - 1)
    node_sets["rear_row"] = np.flatnonzero(cr[:, 1] == 0)
    p.groups = groups
    p.node_sets = node_sets
    p.name = f"miura_crawler_{strip_columns}x{rows}"
    p.grid = cr  # (column, row) of every vertex
    return p


def anchor_creases(pattern: CreasePattern) -> tuple[np.ndarray, list]:
    """Anchor vertices and, for each, the bottom-row b creases that touch it."""
    nodes, creases = [], []
    bars = pattern.bars[pattern.hinge_bar]
    for key in sorted(k for k in pattern.node_sets if k.startswith("anchor_row")):
        row_creases = pattern.groups["bottom_row" + key[len("anchor_row"):]]
        for v in pattern.node_sets[key]:
            touching = [int(h) for h in row_creases if v in bars[h]]
            if touching:
                nodes.append(int(v))
                creases.append(touching)
    return np.array(nodes, dtype=int), creases
