"""FOLD files as crease patterns: :func:`from_fold`.

What each part of a FOLD frame becomes (see :func:`from_fold` for the details):

* vertices -> nodes (metres, by ``frame_unit`` or ``scale``), in the file's order;
* edges -> bars, in the file's order, followed by the diagonals that triangulate the
  faces (ear clipping, so non-convex faces work); an edge with two faces is a hinge
  whose axis runs ``edges_vertices[e][0] -> [1]``;
* ``M``/``V`` -> fold creases with ``mv`` +1/-1, ``F``/``U`` -> fold creases with
  ``mv`` 0, ``J`` and the added diagonals -> facet hinges, ``B`` -> bars only;
* ``edges_foldAngle`` (degrees, valley positive) -> ``target_angles`` (the dihedral
  angle phi = pi - fold angle, rad).
"""

from __future__ import annotations

import math
import os
import warnings

import numpy as np

from .fold_cuts import separate_cuts
from .fold_format import fitted_scale, frame_scale, load_document, read_arrays, select_frame
from .pattern import FACET, FOLD, CreasePattern
from .triangulate import ear_clip, planar_faces, polygon_plane, signed_area

#: the fold angle of an M (-) or V (+) crease whose file gives none, degrees (FOLD's
#: convention; as Origami Simulator, a crease folds flat at 100 %)
DEFAULT_FOLD_DEG = 180.0


def _face_area_tol(nodes: np.ndarray) -> float:
    side = float(np.ptp(nodes, axis=0).max())
    return 1e-12 * side * side


def _orient(faces: list[list[int]], nodes: np.ndarray, planar: bool) -> list[list[int]]:
    """Counter-clockwise faces seen from +z (2D, by signed area), or made consistent
    with face 0 of each connected piece (3D); zero-area faces are refused."""
    tol = _face_area_tol(nodes)
    out = []
    for i, f in enumerate(faces):
        if planar:
            area = signed_area(nodes[f, :2])
        else:
            area = polygon_plane(nodes[f])[1]
        if abs(area) <= tol or len(set(f)) < 3:
            raise ValueError(f"faces_vertices[{i}] = {f} is invalid: the face has zero "
                             "area; every face must enclose some area")
        out.append(list(reversed(f)) if area < 0 else list(f))
    return out if planar else _consistent(out)


def _consistent(faces: list[list[int]]) -> list[list[int]]:
    """Flip 3D faces so that neighbours run their shared edge in opposite directions."""
    side_of: dict[frozenset, list[int]] = {}
    for i, f in enumerate(faces):
        for a, b in zip(f, f[1:] + f[:1]):
            side_of.setdefault(frozenset((a, b)), []).append(i)
    flip = [None] * len(faces)
    for seed in range(len(faces)):
        if flip[seed] is not None:
            continue
        flip[seed] = False
        stack = [seed]
        while stack:
            i = stack.pop()
            f = faces[i][::-1] if flip[i] else faces[i]
            for a, b in zip(f, f[1:] + f[:1]):
                for j in side_of[frozenset((a, b))]:
                    if j == i:
                        continue
                    g = faces[j]
                    same = any((g[t], g[(t + 1) % len(g)]) == (a, b) for t in range(len(g)))
                    want = same  # g runs a->b like f: it must be flipped
                    if flip[j] is None:
                        flip[j] = want
                        stack.append(j)
                    elif flip[j] != want:
                        raise ValueError(f"faces_vertices[{j}] cannot be oriented "
                                         f"consistently with faces_vertices[{i}]: the "
                                         "sheet must be orientable")
    return [f[::-1] if fl else f for f, fl in zip(faces, flip)]


def _check_sides(faces, edges) -> None:
    index = {frozenset(e): i for i, e in enumerate(edges.tolist())}
    on: dict[int, list[int]] = {}
    for i, f in enumerate(faces):
        for a, b in zip(f, f[1:] + f[:1]):
            e = index.get(frozenset((a, b)))
            if e is None:
                raise ValueError(f"faces_vertices[{i}] = {f} is invalid: its side [{a}, {b}] "
                                 "is not in edges_vertices; every side of a face must be an "
                                 "edge")
            on.setdefault(e, []).append(i)
    for e, fs in on.items():
        if len(fs) > 2:
            raise ValueError(f"edges_vertices[{e}] = {edges[e].tolist()} is invalid: it is a "
                             f"side of faces {fs}; at most two faces may share an edge")


def _triangulate(faces, nodes, planar):
    """Triangles of every face and the diagonals added, in face order."""
    tris, diagonals = [], []
    for i, f in enumerate(faces):
        if len(f) == 3:
            tris.append(tuple(f))
            continue
        xy = nodes[f, :2] if planar else polygon_plane(nodes[f])[0]
        try:
            local = ear_clip(xy)
        except ValueError:
            raise ValueError(f"faces_vertices[{i}] = {f} is invalid: the polygon crosses "
                             "itself; a face must be a simple polygon") from None
        sides = {frozenset((a, b)) for a, b in zip(f, f[1:] + f[:1])}
        for t in local:
            tri = tuple(f[c] for c in t)
            tris.append(tri)
            for a, b in zip(tri, tri[1:] + tri[:1]):
                d = frozenset((a, b))
                if d not in sides and d not in diagonals:
                    diagonals.append(d)
    return tris, [tuple(sorted(d)) for d in diagonals]


def _target(letter: str, angle: float, e: int, default: float, strict: bool) -> float:
    """Commanded fold angle of edge e, degrees (NaN for none)."""
    if letter in ("M", "V"):
        sign = -1.0 if letter == "M" else 1.0
        if math.isnan(angle) or angle == 0.0:
            return sign * default
        if angle * sign < 0:
            msg = (f"edges_foldAngle[{e}] = {angle:g} contradicts edges_assignment[{e}] = "
                   f"'{letter}': a {'mountain' if letter == 'M' else 'valley'} fold angle "
                   f"must be {'negative' if letter == 'M' else 'positive'} degrees")
            if strict:
                raise ValueError(msg + " (strict=False warns and keeps the assignment)")
            warnings.warn(msg + "; using the assignment's sign", stacklevel=4)
            return sign * abs(angle)
        return angle
    if letter == "F":
        if not math.isnan(angle) and angle != 0.0:
            msg = (f"edges_foldAngle[{e}] = {angle:g} contradicts edges_assignment[{e}] = "
                   "'F': a flat crease has fold angle 0")
            if strict:
                raise ValueError(msg + " (strict=False warns and keeps it flat)")
            warnings.warn(msg + "; keeping it flat", stacklevel=4)
        return 0.0
    if letter == "U":  # a commanded angle if the file gives one (not 0), else none
        return math.nan if angle == 0.0 else angle
    return math.nan


def _groups(letters, hinge_of_edge, hinge_kind, edge_props) -> dict[str, np.ndarray]:
    hinge_letter = {h: letters[e] for e, h in hinge_of_edge.items()}
    groups = {name: np.array(sorted(h for h, a in hinge_letter.items() if a == letter),
                             dtype=int)
              for name, letter in (("mountain", "M"), ("valley", "V"), ("flat", "F"),
                                   ("unassigned", "U"))}
    groups["fold"] = np.flatnonzero(hinge_kind == FOLD)
    groups["facet"] = np.flatnonzero(hinge_kind == FACET)
    for prop, values in edge_props.items():  # a file's own group wins over a derived one
        values = values + [None] * (len(letters) - len(values))  # none for added diagonals
        short = prop.rsplit(":", 1)[-1]
        present = {v for v in values if v is not None}
        if present <= {0, 1}:  # a membership flag (0/1 or false/true)
            groups[short] = np.array(sorted(h for e, h in hinge_of_edge.items()
                                            if values[e] == 1), dtype=int)
            continue
        for value in sorted(present, key=str):
            groups[f"{short}={value}"] = np.array(sorted(
                h for e, h in hinge_of_edge.items() if values[e] == value), dtype=int)
    return groups


def from_fold(path_or_dict, *, frame=None, scale=None, default_fold_angle=None,
              strict: bool = True) -> CreasePattern:
    """A crease pattern from a FOLD 1.2 file (a path) or document (a dict).

    Args:
        path_or_dict: a ``.fold`` path or the parsed JSON object.
        frame: the frame index to read (0 is the top level, k the ``file_frames[k-1]``);
            default: the first frame whose ``frame_classes`` holds ``creasePattern``,
            else frame 0. ``frame_parent``/``frame_inherit`` are honoured.
        scale: metres per file unit; default: by ``frame_unit`` (m, cm, mm, um, nm, in,
            pt). A unitless frame without ``scale`` is sized 0.1 m across, with a warning.
        default_fold_angle: magnitude (rad, in (0, pi]) of the target fold of M and V
            creases whose ``edges_foldAngle`` is absent, null or 0; default pi (folded
            flat: M -180 deg, V +180 deg, as Origami Simulator).
        strict: a fold angle whose sign contradicts the assignment is a ValueError;
            with ``strict=False`` a warning, and the assignment's sign is used.

    Returns a :class:`CreasePattern` whose nodes are the file's vertices (metres, a
    missing z is 0), whose first bars are the file's edges in order, followed by the
    triangulating diagonals (facet hinges, ``bar_kind`` FACET). Faces are counter-
    clockwise seen from +z (2D files) or made consistent with the first face (3D). F
    and U creases are fold creases with ``mv`` 0: a simulation gives them the scene's
    crease stiffness and a flat rest angle, and only F and commanded U creases have a
    target. ``target_angles`` holds each hinge's commanded dihedral angle (rad, pi -
    fold angle; NaN for facets and uncommanded U creases).

    Groups (hinge indices): ``mountain``, ``valley``, ``flat``, ``unassigned``, ``fold``,
    ``facet``, and for each custom ``edges_<ns>:<name>`` field of integers or strings,
    ``<name>`` (a 0/1 field: the edges marked 1) or ``<name>=<value>`` per value; a
    file's own field of a taken name replaces the derived group. Node sets:
    ``boundary`` (the vertices on one-face edges) and the file's
    ``origami_mj:node_sets``.

    Raises ValueError naming the field and index for every defect of the file: not JSON,
    missing fields, arrays of different lengths, indices out of range, self-loops,
    duplicate edges, non-finite coordinates, zero-area faces, an edge of more than two
    faces or of none, a face side that is not an edge, an unknown assignment, a cut
    (``C``) edge inside a single face, or a file past the memory bound.

    Cut (``C``) edges separate the sheet (:mod:`~origami_mj.patterns.fold_cuts`): the
    vertices along a cut are duplicated, the copies appended after the file's vertices,
    and each cut becomes two ``B`` edges (the second appended after the file's edges).
    """
    doc, label = load_document(path_or_dict)
    props, _ = select_frame(doc, frame)
    arr = read_arrays(props)
    if default_fold_angle is None:
        default_deg = DEFAULT_FOLD_DEG
    else:
        from origami_mj.validation import check_angle

        default_deg = math.degrees(check_angle("default_fold_angle", default_fold_angle,
                                               0.0, math.pi, hi_open=False))
    s = frame_scale(props, scale) or fitted_scale(arr.coords)
    nodes = arr.coords * s
    if arr.faces is None:
        if not arr.planar:
            raise ValueError("faces_vertices is missing and vertices_coords are 3D: faces can "
                             "be found only for a flat (2D) crease pattern; add "
                             "faces_vertices")
        faces = planar_faces(nodes[:, :2], arr.edges)
    else:
        faces = arr.faces
    faces = _orient(faces, nodes, arr.planar)
    _check_sides(faces, arr.edges)
    if "C" in arr.assignment:
        faces, nodes = separate_cuts(arr, faces, nodes)
    tris, diagonals = _triangulate(faces, nodes, arr.planar)
    return _pattern(arr, nodes, tris, diagonals, default_deg, strict, label)


def _pattern(arr, nodes, tris, diagonals, default_deg, strict, label) -> CreasePattern:
    bars = np.vstack([arr.edges, np.array(diagonals, dtype=int).reshape(-1, 2)])
    letters = arr.assignment + ["J"] * len(diagonals)
    angles = np.concatenate([arr.fold_angle, np.full(len(diagonals), np.nan)])
    left_of: dict[tuple[int, int], int] = {}
    for a, b, c in tris:
        for j, k, i in ((a, b, c), (b, c, a), (c, a, b)):
            left_of[(j, k)] = i
    hinges, kind, hinge_bar, mv, target = [], [], [], [], []
    boundary: set[int] = set()
    hinge_of_edge: dict[int, int] = {}
    for e, (u, v) in enumerate(bars.tolist()):
        left, right = left_of.get((u, v)), left_of.get((v, u))
        if left is None and right is None:
            raise ValueError(f"edges_vertices[{e}] = {[u, v]} is invalid: the edge is a side "
                             "of no face; every edge must bound a face")
        if left is None or right is None:
            boundary.update((u, v))
            if letters[e] in ("M", "V"):
                warnings.warn(f"edges_assignment[{e}] = '{letters[e]}' lies on the sheet's "
                              "boundary (one face): it is a bar with no hinge", stacklevel=3)
            continue
        if letters[e] == "B":  # a B edge between two faces: a bar only, as assigned
            continue
        hinge_of_edge[e] = len(hinges)
        hinges.append((left, u, v, right))
        kind.append(FACET if letters[e] == "J" else FOLD)
        hinge_bar.append(e)
        mv.append({"M": 1, "V": -1}.get(letters[e], 0))
        deg = _target(letters[e], float(angles[e]), e, default_deg, strict)
        target.append(math.pi - math.radians(deg))
    hinge_kind = np.array(kind, dtype=int)
    bar_kind = np.array([FACET if a == "J" else FOLD for a in letters], dtype=int)
    name = arr.title or (os.path.splitext(os.path.basename(label))[0]
                         if label.endswith(".fold") else "fold")
    node_sets = {"boundary": np.array(sorted(boundary), dtype=int)}
    node_sets.update({k: np.array(v, dtype=int) for k, v in arr.node_sets.items()})
    pattern = CreasePattern(
        nodes=nodes, bars=bars, bar_kind=bar_kind,
        hinges=np.array(hinges, dtype=int).reshape(-1, 4), hinge_kind=hinge_kind,
        hinge_bar=np.array(hinge_bar, dtype=int), mv=np.array(mv, dtype=int),
        faces=np.array(tris, dtype=int).reshape(-1, 3),
        boundary_nodes=np.array(sorted(boundary), dtype=int),
        groups=_groups(letters, hinge_of_edge, hinge_kind, arr.edge_props),
        node_sets=node_sets, name=name, target_angles=np.array(target, dtype=float))
    pattern.validate()
    return pattern
