"""Reading and checking FOLD 1.2 documents (JSON): frames, units and the raw arrays.

This layer knows the file format only: which frame is read (``frame_classes``,
``file_frames``, ``frame_parent``/``frame_inherit``), what a unit is in metres, and whether
each array is well formed. Every defect is a ``ValueError`` that names the field, the
index and what is valid, e.g. ``edges_vertices[3] = [2, 2] is invalid: an edge must join
two different vertices``. Building the crease pattern from the arrays is
:mod:`origami_mj.patterns.fold_import`.
"""

from __future__ import annotations

import json
import math
import os
import warnings
from dataclasses import dataclass, field

import numpy as np

from origami_mj.validation import check_count, check_memory, check_pattern_size, check_positive

#: metres per unit of each standard ``frame_unit``
UNITS = {"m": 1.0, "cm": 1e-2, "mm": 1e-3, "um": 1e-6, "nm": 1e-9, "in": 0.0254,
         "pt": 0.0254 / 72.0}
#: a unitless file without ``scale`` is sized so that its longest side is this, m
DEFAULT_SHEET_SIZE = 0.1
#: assignments of FOLD 1.2: boundary, mountain, valley, flat, unassigned, cut, join
ASSIGNMENTS = ("B", "M", "V", "F", "U", "C", "J")
#: edges_* fields with a meaning in the specification (others are custom properties)
STANDARD_EDGE_FIELDS = {"edges_vertices", "edges_faces", "edges_assignment", "edges_foldAngle",
                        "edges_foldAngles", "edges_length", "edges_lengths", "edges_edges"}
#: memory of parsing JSON text into Python objects, bytes per byte of text (measured
#: ~10x for number arrays; doubled for margin)
JSON_BYTES_PER_BYTE = 20


@dataclass
class FoldArrays:
    """The arrays of one frame, checked, in file units (coordinates) and degrees."""

    coords: np.ndarray                 # (n, 3) file units; a missing z is 0
    planar: bool                       # every z is 0
    edges: np.ndarray                  # (ne, 2) vertex indices, in file order
    assignment: list[str]              # (ne,) upper-case letters
    fold_angle: np.ndarray             # (ne,) degrees, NaN where absent or null
    faces: list[list[int]] | None      # faces_vertices, or None
    edge_props: dict[str, list] = field(default_factory=dict)  # custom edges_* fields
    node_sets: dict[str, list] = field(default_factory=dict)   # origami_mj:node_sets
    title: str = ""


def _bad(name: str, value, valid: str) -> ValueError:
    text = json.dumps(value) if not isinstance(value, float) else repr(value)
    if len(text) > 60:
        text = text[:57] + "..."
    return ValueError(f"{name} = {text} is invalid: {valid}")


def load_document(source) -> tuple[dict, str]:
    """The FOLD document (a dict) from a path or a dict, and a label for messages."""
    if isinstance(source, dict):
        return source, "the FOLD document"
    if not isinstance(source, (str, os.PathLike)):
        raise TypeError(f"path_or_dict={source!r} is invalid: must be a path to a .fold file "
                        "or a dict")
    path = os.fspath(source)
    size = os.path.getsize(path)  # OSError (missing file) names the path
    check_memory(f"reading {path} ({size} bytes of JSON)", float(size) * JSON_BYTES_PER_BYTE)
    with open(path, encoding="utf-8") as fh:
        try:
            doc = json.load(fh)
        except json.JSONDecodeError as exc:
            raise ValueError(f"{path} is not JSON ({exc.msg} at line {exc.lineno}, column "
                             f"{exc.colno}): a FOLD file must be a JSON object") from None
        except UnicodeDecodeError as exc:
            raise ValueError(f"{path} is not JSON (not UTF-8 text: {exc.reason} at byte "
                             f"{exc.start}): a FOLD file must be a JSON object") from None
    if not isinstance(doc, dict):
        raise ValueError(f"{path} holds a JSON {type(doc).__name__}: a FOLD file must be a "
                         "JSON object {\"vertices_coords\": ..., \"edges_vertices\": ...}")
    return doc, path


def frames_of(doc: dict) -> list[dict]:
    """Frame 0 (the top level without file_* fields) followed by ``file_frames``."""
    key = {k: v for k, v in doc.items() if not k.startswith("file_")}
    extra = doc.get("file_frames", [])
    if not isinstance(extra, list) or not all(isinstance(f, dict) for f in extra):
        raise _bad("file_frames", extra, "must be a list of frame objects")
    return [key] + list(extra)


def select_frame(doc: dict, frame=None) -> tuple[dict, int]:
    """The properties of the frame to read (inheritance resolved) and its index.

    Default: the first frame whose ``frame_classes`` holds ``creasePattern``, else the key
    frame 0.
    """
    frames = frames_of(doc)
    if frame is None:
        frame = next((i for i, f in enumerate(frames)
                      if "creasePattern" in (f.get("frame_classes") or [])), 0)
    else:
        frame = check_count("frame", frame, 0, len(frames) - 1)
    return _resolve(frames, frame), frame


def _resolve(frames: list[dict], index: int) -> dict:
    chain, k = [], index
    while True:
        if k in chain:
            raise ValueError(f"file_frames: frame_parent of frame {chain[-1]} makes a cycle "
                             f"{chain + [k]}: frames must form a tree")
        chain.append(k)
        f = frames[k]
        if not f.get("frame_inherit") or k == 0:
            break
        parent = f.get("frame_parent")
        if (isinstance(parent, bool) or not isinstance(parent, int)
                or not 0 <= parent < len(frames)):
            raise _bad(f"file_frames[{k - 1}].frame_parent", parent,
                       f"must be a frame index in [0, {len(frames) - 1}]")
        k = parent
    props: dict = {}
    for k in reversed(chain):  # ancestors first, so the child's fields win
        props.update(frames[k])
    return props


def frame_scale(props: dict, scale=None) -> float:
    """Metres per file unit: ``scale`` if given, else the frame's ``frame_unit``.

    A unitless frame (no ``frame_unit`` or ``"unit"``) without ``scale`` returns 0: the
    caller fits the sheet to DEFAULT_SHEET_SIZE and warns.
    """
    if scale is not None:
        return check_positive("scale", scale, unit="m per file unit")
    unit = props.get("frame_unit", "unit")
    if unit in (None, "unit"):
        return 0.0
    if unit not in UNITS:
        raise _bad("frame_unit", unit, f"must be one of {', '.join(['unit', *UNITS])} "
                   "(or pass scale=, metres per unit)")
    return UNITS[unit]


def _index_pairs(name: str, value, n: int) -> np.ndarray:
    if not isinstance(value, list):
        raise _bad(name, value, "must be a list of [u, v] vertex index pairs")
    for i, e in enumerate(value):
        if (not isinstance(e, list) or len(e) != 2
                or not all(isinstance(x, int) and not isinstance(x, bool) for x in e)):
            raise _bad(f"{name}[{i}]", e, "must be a pair [u, v] of integer vertex indices")
        if not (0 <= e[0] < n and 0 <= e[1] < n):
            raise _bad(f"{name}[{i}]", e, f"vertex indices must be in [0, {n - 1}]")
        if e[0] == e[1]:
            raise _bad(f"{name}[{i}]", e, "an edge must join two different vertices "
                       "(a self-loop)")
    arr = np.array(value, dtype=int).reshape(-1, 2)
    seen: dict[tuple[int, int], int] = {}
    for i, (u, v) in enumerate(arr.tolist()):
        key = (min(u, v), max(u, v))
        if key in seen:
            raise _bad(f"{name}[{i}]", [u, v], f"it repeats {name}[{seen[key]}] (a "
                       "duplicate edge): each pair of vertices may be joined once")
        seen[key] = i
    return arr


def _coords(value) -> tuple[np.ndarray, bool]:
    if not isinstance(value, list):
        raise _bad("vertices_coords", value, "must be a list of [x, y] or [x, y, z] points")
    out = np.zeros((len(value), 3))
    for i, p in enumerate(value):
        if (not isinstance(p, list) or not 2 <= len(p) <= 3
                or not all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in p)):
            raise _bad(f"vertices_coords[{i}]", p, "must be [x, y] or [x, y, z] numbers")
        if not all(math.isfinite(x) for x in p):
            raise _bad(f"vertices_coords[{i}]", p, "every coordinate must be finite")
        out[i, :len(p)] = p
    return out, bool(np.all(out[:, 2] == 0))


def _per_edge(props: dict, name: str, ne: int):
    value = props[name]
    if not isinstance(value, list) or len(value) != ne:
        got = len(value) if isinstance(value, list) else type(value).__name__
        raise ValueError(f"{name} has {got} entries but edges_vertices has {ne}: every "
                         "edges_* array needs one entry per edge")
    return value


def _assignments(props: dict, ne: int) -> list[str]:
    if "edges_assignment" not in props:
        return ["U"] * ne
    out = []
    for i, a in enumerate(_per_edge(props, "edges_assignment", ne)):
        letter = a.upper() if isinstance(a, str) else a
        if letter not in ASSIGNMENTS:
            raise _bad(f"edges_assignment[{i}]", a, "must be one of "
                       + ", ".join(ASSIGNMENTS))
        out.append(letter)
    return out


def _fold_angles(props: dict, ne: int) -> np.ndarray:
    name = "edges_foldAngle" if "edges_foldAngle" in props else "edges_foldAngles"
    if name not in props:  # (edges_foldAngles is the FOLD 1.0 spelling)
        return np.full(ne, np.nan)
    out = np.full(ne, np.nan)
    for i, a in enumerate(_per_edge(props, name, ne)):
        if a is None:
            continue
        if (isinstance(a, bool) or not isinstance(a, (int, float)) or not math.isfinite(a)
                or not -180.0 <= a <= 180.0):
            raise _bad(f"{name}[{i}]", a, "must be a fold angle in [-180, 180] degrees "
                       "(positive valley, negative mountain) or null")
        out[i] = float(a)
    return out


def _faces(props: dict, n: int) -> list[list[int]] | None:
    value = props.get("faces_vertices")
    if value is None:
        return None
    if not isinstance(value, list):
        raise _bad("faces_vertices", value, "must be a list of vertex index lists")
    for i, f in enumerate(value):
        if (not isinstance(f, list) or len(f) < 3
                or not all(isinstance(x, int) and not isinstance(x, bool) for x in f)):
            raise _bad(f"faces_vertices[{i}]", f, "must list >= 3 integer vertex indices "
                       "counter-clockwise")
        bad = [x for x in f if not 0 <= x < n]
        if bad:
            raise _bad(f"faces_vertices[{i}]", f, f"vertex {bad[0]} is out of range: "
                       f"indices must be in [0, {n - 1}]")
    return value


def _check_lengths(props: dict, prefix: str, n: int, owner: str) -> None:
    one = {"vertices_": "vertex", "edges_": "edge", "faces_": "face"}[prefix]
    for k, v in props.items():
        if k.startswith(prefix) and isinstance(v, list) and len(v) != n:
            raise ValueError(f"{k} has {len(v)} entries but {owner} has {n}: every "
                             f"{prefix}* array needs one entry per {one}")


def _custom_edge_props(props: dict, ne: int) -> dict[str, list]:
    out = {}
    for k in props:
        if k.startswith("edges_") and k not in STANDARD_EDGE_FIELDS:
            values = _per_edge(props, k, ne)
            if all(v is None or isinstance(v, (int, str)) for v in values):
                out[k[len("edges_"):]] = values
    return out


def _node_sets(props: dict, n: int) -> dict[str, list]:
    sets = props.get("origami_mj:node_sets", {})
    if not isinstance(sets, dict):
        raise _bad("origami_mj:node_sets", sets, "must map names to vertex index lists")
    for name, idx in sets.items():
        if not isinstance(idx, list) or not all(
                isinstance(x, int) and not isinstance(x, bool) and 0 <= x < n for x in idx):
            raise _bad(f"origami_mj:node_sets[{name!r}]", idx,
                       f"must be a list of vertex indices in [0, {n - 1}]")
    return dict(sets)


def read_arrays(props: dict) -> FoldArrays:
    """Check one frame's fields and return them as arrays (file units, degrees)."""
    for name in ("vertices_coords", "edges_vertices"):
        if name not in props:
            raise ValueError(f"{name} is missing: a FOLD crease pattern needs "
                             "vertices_coords (points) and edges_vertices (vertex pairs)")
    raw = props["vertices_coords"]
    n = len(raw) if isinstance(raw, list) else 0
    ne = len(props["edges_vertices"]) if isinstance(props["edges_vertices"], list) else 0
    nf = len(props.get("faces_vertices") or [])
    check_pattern_size(f"vertices_coords: a FOLD pattern of {ne} edges and {nf} faces",
                       max(n, ne // 3, nf // 2))
    coords, planar = _coords(raw)
    if n < 3:
        raise _bad("vertices_coords", raw, "a sheet needs at least 3 vertices")
    edges = _index_pairs("edges_vertices", props["edges_vertices"], n)
    _check_lengths(props, "vertices_", n, "vertices_coords")
    _check_lengths(props, "edges_", ne, "edges_vertices")
    faces = _faces(props, n)
    if faces is not None:
        _check_lengths(props, "faces_", len(faces), "faces_vertices")
    title = props.get("frame_title") or props.get("file_title") or ""
    return FoldArrays(coords=coords, planar=planar, edges=edges,
                      assignment=_assignments(props, ne), fold_angle=_fold_angles(props, ne),
                      faces=faces, edge_props=_custom_edge_props(props, ne),
                      node_sets=_node_sets(props, n), title=str(title))


def fitted_scale(coords: np.ndarray) -> float:
    """Metres per unit that make a unitless sheet DEFAULT_SHEET_SIZE across (warns)."""
    side = float(np.ptp(coords, axis=0).max())
    s = DEFAULT_SHEET_SIZE / side
    warnings.warn(f"the FOLD frame has no frame_unit: scaled to {DEFAULT_SHEET_SIZE} m "
                  f"across ({s:g} m per unit); pass scale= (metres per unit) to choose",
                  stacklevel=3)
    return s
