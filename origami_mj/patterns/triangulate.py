"""Planar-polygon geometry for imported crease patterns: orientation, triangulation, faces.

* :func:`signed_area` (shoelace formula): > 0 for a counter-clockwise polygon.
* :func:`polygon_plane` projects a 3D polygon onto its best-fit plane (Newell's normal),
  so a face of a folded (3D) file is triangulated in its own plane.
* :func:`ear_clip` triangulates any simple polygon, convex or not, by ear clipping
  (O(k^2) for k corners; faces of crease patterns are small). Every triangle keeps the
  polygon's winding, and the diagonals it adds are returned with it.
* :func:`planar_faces` finds the bounded faces of a planar straight-line graph (a crease
  pattern drawn in the plane without ``faces_vertices``): half-edges sorted by angle
  around each vertex, each face traced by turning to the next edge clockwise.

Coordinates are in any length unit (the callers pass metres or file units); only ratios
and signs matter.
"""

from __future__ import annotations

import numpy as np


def signed_area(xy: np.ndarray) -> float:
    """Signed area of the polygon with corners ``xy`` (k, 2): > 0 counter-clockwise."""
    x, y = xy[:, 0], xy[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))


def polygon_plane(xyz: np.ndarray) -> tuple[np.ndarray, float]:
    """2D coordinates of a 3D polygon in its own plane, and its vector area's norm.

    The in-plane axes (u, v) are chosen so that (u, v, n) is right-handed with ``n`` the
    Newell normal: the polygon keeps its winding, its 2D signed area is > 0 and equals
    the returned area (0 for a degenerate polygon).
    """
    nxt = np.roll(xyz, -1, axis=0)
    normal = 0.5 * np.sum(np.cross(xyz, nxt), axis=0)
    area = float(np.linalg.norm(normal))
    if area == 0.0:
        return xyz[:, :2].copy(), 0.0
    n = normal / area
    helper = np.eye(3)[int(np.argmin(np.abs(n)))]
    u = np.cross(helper, n)
    u /= np.linalg.norm(u)
    v = np.cross(n, u)
    rel = xyz - xyz.mean(axis=0)
    return np.column_stack([rel @ u, rel @ v]), area


def _cross2(o, a, b) -> float:
    return float((a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]))


def _inside(p, a, b, c, tol) -> bool:
    """p inside or on the counter-clockwise triangle abc (within tol)."""
    return _cross2(a, b, p) >= -tol and _cross2(b, c, p) >= -tol and _cross2(c, a, p) >= -tol


def ear_clip(xy: np.ndarray) -> list[tuple[int, int, int]]:
    """Triangles (corner indices into ``xy``) of a simple counter-clockwise polygon.

    Args:
        xy: (k, 2) corners in counter-clockwise order, k >= 3, the polygon simple
            (non-convex allowed).

    Returns k - 2 triangles, each counter-clockwise. Raises ValueError if no ear can be
    found (a self-intersecting or degenerate polygon).
    """
    xy = np.asarray(xy, dtype=float)
    k = len(xy)
    if k == 3:
        return [(0, 1, 2)]
    scale = float(np.ptp(xy, axis=0).max()) or 1.0
    tol = 1e-12 * scale * scale
    ring = list(range(k))
    out: list[tuple[int, int, int]] = []
    while len(ring) > 3:
        m = len(ring)
        for t in range(m):
            a, b, c = ring[t - 1], ring[t], ring[(t + 1) % m]
            if _cross2(xy[a], xy[b], xy[c]) <= tol:  # reflex or flat corner: not an ear
                continue
            if any(_inside(xy[p], xy[a], xy[b], xy[c], tol) for p in ring
                   if p not in (a, b, c) and not np.array_equal(xy[p], xy[a])
                   and not np.array_equal(xy[p], xy[c])):
                continue
            out.append((a, b, c))
            ring.pop(t)
            break
        else:
            raise ValueError("polygon has no ear: it is self-intersecting or degenerate")
    out.append((ring[0], ring[1], ring[2]))
    return out


def planar_faces(xy: np.ndarray, edges: np.ndarray) -> list[list[int]]:
    """Bounded faces of a planar straight-line graph, each a counter-clockwise vertex cycle.

    Args:
        xy: (n, 2) vertex positions.
        edges: (ne, 2) vertex pairs (no duplicates, no self-loops, no crossings).

    Every edge is traced twice (once per side); the cycles of negative or zero signed
    area are the outer boundaries of the graph's components and are dropped.
    """
    xy = np.asarray(xy, dtype=float)
    nbrs: dict[int, list[int]] = {}
    for u, v in np.asarray(edges, dtype=int).tolist():
        nbrs.setdefault(u, []).append(v)
        nbrs.setdefault(v, []).append(u)
    order: dict[int, list[int]] = {}
    pos: dict[tuple[int, int], int] = {}
    for u, vs in nbrs.items():
        d = xy[vs] - xy[u]
        srt = [vs[i] for i in np.argsort(np.arctan2(d[:, 1], d[:, 0]), kind="stable")]
        order[u] = srt
        for i, v in enumerate(srt):
            pos[(u, v)] = i
    seen: set[tuple[int, int]] = set()
    faces: list[list[int]] = []
    for start in pos:
        if start in seen:
            continue
        cycle, he = [], start
        while he not in seen:
            seen.add(he)
            u, v = he
            cycle.append(u)
            around = order[v]
            # the next half-edge of the face on the left of u->v leaves v clockwise from v->u
            w = around[(pos[(v, u)] - 1) % len(around)]
            he = (v, w)
        if len(cycle) >= 3 and signed_area(xy[cycle]) > 0:
            faces.append(cycle)
    return faces
