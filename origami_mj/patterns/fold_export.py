"""Crease patterns as FOLD 1.2 documents: :func:`to_fold`.

The inverse of :func:`~origami_mj.patterns.fold_import.from_fold`: one edge per bar in the
pattern's bar order (an imported pattern's bars are the file's edges, then the
triangulating diagonals, so the file's vertex and edge order survive and the diagonals
follow as ``J``), triangles as faces, and the pattern's own groups and node sets as
custom ``edges_origami_mj:<group>`` flags and an ``origami_mj:node_sets`` object, so
``from_fold(to_fold(p))`` gives ``p`` back.
"""

from __future__ import annotations

import math

import numpy as np

from origami_mj.validation import check_finite_array

from .pattern import FACET, FOLD, CreasePattern

CREATOR = "origami_mj"


def _letters(pattern: CreasePattern) -> list[str]:
    """FOLD assignment of every bar: B (no hinge), J (facet), M, V, F or U."""
    letters = ["B"] * pattern.n_bars
    target = pattern.target_angles
    for h, b in enumerate(pattern.hinge_bar.tolist()):
        if pattern.hinge_kind[h] == FACET:
            letters[b] = "J"
        elif pattern.mv[h] != 0:
            letters[b] = "M" if pattern.mv[h] > 0 else "V"
        else:
            flat = target is not None and target[h] == math.pi
            letters[b] = "F" if flat else "U"
    return letters


def _fold_degrees(pattern: CreasePattern, phi: np.ndarray, letters) -> list:
    """edges_foldAngle of dihedral angles ``phi`` (one per hinge); null where an M or V
    crease's angle is 0 or of the wrong sign (a reader then uses its default)."""
    out: list = [0.0] * pattern.n_bars
    for h, b in enumerate(pattern.hinge_bar.tolist()):
        if not np.isfinite(phi[h]) or letters[b] in ("J", "F"):
            continue
        deg = math.degrees(math.pi - float(phi[h]))
        if letters[b] in ("M", "V") and deg * (1 if letters[b] == "V" else -1) <= 0:
            out[b] = None
        else:
            out[b] = deg
    return out


def _derived_groups(pattern: CreasePattern, letters) -> dict[str, set]:
    by_letter = {"mountain": "M", "valley": "V", "flat": "F", "unassigned": "U"}
    hb = pattern.hinge_bar.tolist()
    out = {name: {h for h, b in enumerate(hb) if letters[b] == a and
                  pattern.hinge_kind[h] == FOLD} for name, a in by_letter.items()}
    out["fold"] = set(pattern.fold_creases.tolist())
    out["facet"] = set(pattern.facet_hinges.tolist())
    return out


def _coords(x: np.ndarray) -> list:
    if np.all(x[:, 2] == 0):
        return x[:, :2].tolist()
    return x.tolist()


def to_fold(pattern: CreasePattern, positions=None, angles=None) -> dict:
    """A FOLD 1.2 document (a dict, for ``json.dump``) of ``pattern`` and a folded state.

    Args:
        pattern: any crease pattern (a generator's or an imported one).
        positions: (n, 3) node positions of a folded state, m; if given, the document
            gets a second frame (``file_frames[0]``, class ``foldedForm``, inheriting the
            crease pattern's edges and faces) with these 3D coordinates and their fold
            angles.
        angles: (nh,) dihedral angles phi of that state (rad, pi flat; default: computed
            from ``positions``), written as ``edges_foldAngle`` (degrees, pi - phi).

    The key frame is the crease pattern: ``pattern.nodes`` in metres (``frame_unit``
    "m"; 2D when every z is 0), one edge per bar in bar order, the triangles as
    ``faces_vertices``, ``edges_foldAngle`` the commanded angles (``target_angles``) or,
    for a pattern without them, its reference state's.
    """
    letters = _letters(pattern)
    ref = pattern.target_angles if pattern.target_angles is not None \
        else pattern.fold_angles()
    attrs = ["3D" if np.any(pattern.nodes[:, 2] != 0) else "2D", "manifold", "orientable"]
    if "J" in letters:
        attrs.append("joins")
    doc = {
        "file_spec": 1.2,
        "file_creator": CREATOR,
        "file_classes": ["singleModel"],
        "frame_title": pattern.name,
        "frame_classes": ["creasePattern"],
        "frame_attributes": attrs,
        "frame_unit": "m",
        "vertices_coords": _coords(pattern.nodes),
        "edges_vertices": pattern.bars.tolist(),
        "edges_assignment": letters,
        "edges_foldAngle": _fold_degrees(pattern, np.asarray(ref, dtype=float), letters),
        "faces_vertices": pattern.faces.tolist(),
    }
    derived = _derived_groups(pattern, letters)
    for name, idx in pattern.groups.items():
        members = {int(h) for h in np.asarray(idx).tolist()}
        if derived.get(name) == members:
            continue  # a reader derives it from the assignments
        flags = [0] * pattern.n_bars
        for h in members:
            flags[int(pattern.hinge_bar[h])] = 1
        doc[f"edges_{CREATOR}:{name}"] = flags
    boundary = set(pattern.boundary_nodes.tolist())
    sets = {k: np.asarray(v).tolist() for k, v in pattern.node_sets.items()
            if not (k == "boundary" and set(np.asarray(v).tolist()) == boundary)}
    if sets:
        doc[f"{CREATOR}:node_sets"] = sets
    if positions is not None:
        x = check_finite_array("positions", positions, (pattern.n_nodes, 3))
        phi = pattern.fold_angles(x) if angles is None else check_finite_array(
            "angles", angles, (pattern.n_hinges,))
        folded = _fold_degrees(pattern, phi, ["U" if a in "MVF" else a for a in letters])
        doc["file_frames"] = [{
            "frame_classes": ["foldedForm"],
            "frame_attributes": ["3D"],
            "frame_parent": 0,
            "frame_inherit": True,
            "vertices_coords": x.tolist(),
            "edges_foldAngle": folded,
        }]
    return doc
