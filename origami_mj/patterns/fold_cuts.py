"""Cut (``C``) edges of a FOLD frame: the sheet separated along them.

FOLD 1.2 asks mechanical models to treat a cut as one boundary (``B``) edge per face. At
every vertex on a cut, the faces around it fall into fans that meet only across cut
edges; the first fan keeps the vertex, every other fan gets a copy of it (appended after
the file's vertices). Each cut edge then becomes two ``B`` edges: the file's index for
the face on one side, an appended edge for the face on the other. A cut with the same
face on both sides (a slit drawn inside one face) cannot be separated this way and is
refused, naming the edge.
"""

from __future__ import annotations

import numpy as np


def _sides(face):
    return list(zip(face, face[1:] + face[:1]))


def separate_cuts(arr, faces: list[list[int]], nodes: np.ndarray):
    """Duplicate the vertices along the cut edges of ``arr`` (a FoldArrays).

    Returns (faces, nodes) with the copies, and updates ``arr`` in place: its edges
    remapped to the copies, one appended ``B`` edge per cut edge, every cut ``B``.
    """
    edges = arr.edges.tolist()
    cut = {frozenset(edges[e]): e for e, a in enumerate(arr.assignment) if a == "C"}
    faces_of: dict[frozenset, list[int]] = {}
    for f, face in enumerate(faces):
        for a, b in _sides(face):
            faces_of.setdefault(frozenset((a, b)), []).append(f)
    for key, e in cut.items():
        if len(set(faces_of.get(key, []))) != 2:
            raise ValueError(f"edges_assignment[{e}] = 'C' on edges_vertices[{e}] = "
                             f"{edges[e]} is invalid: a cut must separate two faces (a slit "
                             "inside one face cannot be cut)")
    copy_of: dict[tuple[int, int], int] = {}  # (vertex, face) -> the vertex that face uses
    new_nodes = [nodes]
    n = len(nodes)
    on_cut = sorted({v for key in cut for v in key})
    for v in on_cut:
        around = [f for f, face in enumerate(faces) if v in face]
        parent = {f: f for f in around}

        def root(f):
            while parent[f] != f:
                parent[f] = parent[parent[f]]
                f = parent[f]
            return f

        for f in around:
            for a, b in _sides(faces[f]):
                key = frozenset((a, b))
                if v in key and key not in cut:
                    for g in faces_of[key]:
                        parent[root(g)] = root(f)
        fans = sorted({root(f) for f in around})
        for k, fan in enumerate(fans):
            vid = v if k == 0 else n
            if k:
                new_nodes.append(nodes[v][None, :])
                n += 1
            for f in around:
                if root(f) == fan:
                    copy_of[(v, f)] = vid
    faces = [[copy_of.get((v, f), v) for v in face] for f, face in enumerate(faces)]
    extra = []
    for e, (a, b) in enumerate(edges):
        fs = faces_of.get(frozenset((a, b)), [])
        if not fs:
            continue
        first = fs[0]
        edges[e] = [copy_of.get((a, first), a), copy_of.get((b, first), b)]
        if frozenset((a, b)) in cut:
            other = fs[1]
            extra.append([copy_of.get((a, other), a), copy_of.get((b, other), b)])
            arr.assignment[e] = "B"
    arr.edges = np.array(edges + extra, dtype=int).reshape(-1, 2)
    arr.assignment = arr.assignment + ["B"] * len(extra)
    arr.fold_angle = np.concatenate([arr.fold_angle, np.full(len(extra), np.nan)])
    for k, values in arr.edge_props.items():
        arr.edge_props[k] = list(values) + [None] * len(extra)
    return faces, np.vstack(new_nodes)
