"""Square twists as FOLD crease patterns: a flat-foldable pattern that is not rigid-foldable.

One cell is the square [-1, 1]^2 (scaled to ``cell_size`` m) with a central square of
half-width ``h``: its four sides are valley creases, and from each corner two
perpendicular pleat creases run to the cell's edge, turned by the ``twist`` angle from
the extensions of the square's sides. Every corner then has sector angles 90,
90 - twist, 90, 90 + twist (Kawasaki's theorem holds) and three valleys and a mountain
(Maekawa's; the mountain bounds the small sector, as the big-little-big lemma asks), so
the cell folds flat, but the central square must
rotate as it does so, which no rigid motion of the facets allows: folding it bends the
facets. A tessellation of ``cells`` x ``cells`` cells mirrors neighbouring cells, so the
pleats meet at the cell borders (borders inside the sheet are ``J`` join edges).

The result is a FOLD document (a dict) for :func:`~origami_mj.patterns.fold_import.
from_fold`, without ``faces_vertices``: its faces come from the planar graph.
"""

from __future__ import annotations

import math

import numpy as np

from origami_mj.validation import check_angle, check_count, check_length, check_real


def _cell_lines(h: float, twist: float):
    """Corners of the central square and the 8 pleat segments of the cell [-1, 1]^2."""
    corners = [np.array([h, h]), np.array([-h, h]), np.array([-h, -h]), np.array([h, -h])]
    pleats = []
    for k, p in enumerate(corners):
        for base in (0.0, 90.0):  # the extensions of the two sides, turned by twist
            ang = math.radians(base + 90.0 * k) - twist
            d = np.array([math.cos(ang), math.sin(ang)])
            # distance to the cell's edge along d
            ts = [(s - p[i]) / d[i] for i in (0, 1) for s in (-1.0, 1.0) if abs(d[i]) > 1e-12]
            t = min(t for t in ts if t > 1e-12)
            pleats.append((k, p + t * d, "M" if base == 0.0 else "V"))
    return corners, pleats


def square_twist_fold(cells: int = 1, twist: float = math.radians(30.0), h: float = 0.35,
                      cell_size: float = 0.05) -> dict:
    """A FOLD document of a ``cells`` x ``cells`` square-twist tessellation.

    Args:
        cells: cells per side, >= 1.
        twist: pleat angle from the square's side extensions, rad, in (0, pi/4).
        h: half-width of the central square as a fraction of the half cell, in (0, 1).
        cell_size: side of one cell, m.

    Vertices are in metres (``frame_unit`` "m"); pleats ``M`` and ``V`` (fold angle
    from the file's defaults: +-180 deg), the sheet's edge ``B``, the borders between
    cells ``J``.
    """
    cells = check_count("cells", cells, 1)
    twist = check_angle("twist", twist, 0.0, math.pi / 4)
    h = check_real("h", h, 0.0, 1.0, lo_open=True, hi_open=True)
    cell_size = check_length("cell_size", cell_size)
    corners, pleats = _cell_lines(h, twist)
    key = lambda p: (round(float(p[0]), 9), round(float(p[1]), 9))
    index: dict = {}
    coords: list = []

    def vid(p):
        k = key(p)
        if k not in index:
            index[k] = len(coords)
            coords.append([float(p[0]), float(p[1])])
        return index[k]

    edges: dict = {}

    def add(a, b, letter):
        edges.setdefault(tuple(sorted((a, b))), letter)

    border_points: dict = {}
    for cx in range(cells):
        for cy in range(cells):
            sx, sy = (-1.0 if cx % 2 else 1.0), (-1.0 if cy % 2 else 1.0)  # mirror
            centre = np.array([2.0 * cx + 1.0, 2.0 * cy + 1.0])
            place = lambda p: centre + np.array([sx * p[0], sy * p[1]])
            ids = [vid(place(c)) for c in corners]
            for k in range(4):
                add(ids[k], ids[(k + 1) % 4], "V")
            for k, end, letter in pleats:
                e = vid(place(end))
                add(ids[k], e, letter)
                border_points.setdefault(e, place(end))
    for gx in range(cells + 1):  # the cells' corners
        for gy in range(cells + 1):
            q = np.array([2.0 * gx, 2.0 * gy])
            border_points.setdefault(vid(q), q)
    for g in range(cells + 1):  # split every cell border line at the points on it
        for axis in (0, 1):
            line = [(float(p[1 - axis]), v) for v, p in border_points.items()
                    if abs(p[axis] - 2.0 * g) < 1e-9]
            line.sort()
            letter = "B" if g in (0, cells) else "J"
            for (_, a), (_, b) in zip(line, line[1:]):
                add(a, b, letter)
    pairs = list(edges)
    return {
        "file_spec": 1.2,
        "file_creator": "origami_mj square_twist_fold",
        "frame_title": f"square twist {cells}x{cells}",
        "frame_classes": ["creasePattern"],
        "frame_unit": "m",
        "vertices_coords": (np.array(coords) * (cell_size / 2.0)).tolist(),
        "edges_vertices": [list(p) for p in pairs],
        "edges_assignment": [edges[p] for p in pairs],
    }
