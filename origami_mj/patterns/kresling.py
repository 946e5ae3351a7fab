"""Generalized Kresling origami segments and serial stacks of them (Chapter 3, Section 3.2.1).

Design variables and the dissertation's symbols (all lengths in m, angles in rad):

    n_sides            N        sides of the two end polygons
    side_length        P        side length of the end polygons
    lambda_ratio       lambda   angle ratio: in the traditional (flat-folded) pattern the
                                angle between polygon side and valley crease is lambda*gamma
    contracted_length  L_(0)    segment length at the fully-contracted stable state (0)

with the derived quantities phi = pi/N, gamma = pi/2 - phi (angle between the diagonal
and the side of the end polygon) and R = 0.5 P / sin(phi) (circumscribed radius).
Crease lengths (Eqs. 3.1-3.5):

    D_i = 2 R cos(gamma - lambda gamma)                      valley, traditional   (3.1)
    B_i = sqrt(P^2 + D_i^2 - 2 P D_i cos(lambda gamma))      mountain, traditional (3.2)
    D_g = sqrt(D_i^2 + L_(0)^2)                              valley, generalized   (3.3)
    B_g = sqrt(B_i^2 + L_(0)^2)                              mountain, generalized (3.4)
    theta_g = acos((P^2 + D_g^2 - B_g^2) / (2 P D_g))        polygon side / valley (3.5)

and the folding kinematics of the truss model (the valley creases keep their length;
alpha is the relative rotation ("twist") of the top polygon against the bottom one):

    l(alpha) = sqrt(L_(0)^2 + 2 R^2 [cos(alpha + 2 phi) - cos(alpha_(0) + 2 phi)])  (3.6)
    b(alpha) = sqrt(2 R^2 (1 - cos alpha) + l^2)                                    (3.7)

with alpha_(0) = 2 lambda gamma at the contracted state (0) and
alpha_(1) = 2 (1 - lambda) gamma at the extended state (1) (Eq. 3.9, lambda > 0.5).
At both stable states every crease has its undeformed length: b = B_g, valley = D_g.

Reading of the equations (checked by the tests): bottom vertex ``i`` sits at angle
2 phi i, top vertex ``i`` at 2 phi i + alpha. The mountain crease joins bottom ``i`` to
top ``i`` (horizontal chord of the angle alpha, Eq. 3.7); the valley crease joins
bottom ``i`` to top ``i + 1`` (chord of alpha + 2 phi). With alpha_(0) = 2 lambda gamma
the valley chord is 2 R sin(lambda gamma + phi) = D_i (Eq. 3.1), and by the inscribed-
angle theorem the flat pattern's angle between polygon side and valley is alpha_(0)/2
= lambda gamma, which is the angle in Eq. 3.2. The second root of b(alpha) = B_g is
2 (1 - lambda) gamma (Eq. 3.9); the extended length is
l_(1)^2 = L_(0)^2 - 2 R^2 [cos(2 lambda gamma) + cos(2 lambda gamma + 2 phi)], i.e.
L_(0)^2 - L*_(0)^2 with Eq. 3.12's critical length, which is > L_(0)^2 iff lambda > 0.5.

Discretisation: every side quadrilateral (bottom i, bottom i+1, top i+1, top i) is split
by its valley crease into two triangles, so bars = polygon edges + mountain creases +
valley creases and there are no facet diagonals. Faces are counter-clockwise seen from
*outside* the tube (the "top side" of :func:`build_topology`), so an outward ridge has
phi > pi: the mountain creases and the polygon creases between stacked segments have
phi in (pi, 2 pi), the valley creases phi in (0, pi).

End polygons: the polygon edges are plain bars. The outer two rings are boundary bars
(one face each, no hinge); rings shared by two stacked segments carry a fold hinge
between the lower and upper side facets (group ``ring{k}_edges``). The polygons are *not*
triangulated into facets: a shared polygon facet would give its edges three faces (a
non-manifold surface that ``build_topology`` and the hinge definition cannot express),
and the dissertation's truss model (Section 3.2.1, [60]) represents the segment by its
crease trusses with rigid end polygons. Rigidity of an end polygon is therefore left to
the simulation layer, which can weld the nodes of ``node_sets['ring{k}']`` to a plate
body (or add braces); a bare ring of N bars is a mechanism in its own plane.

Chirality: ``+1`` rotates each top polygon counter-clockwise about +z (seen from +z)
relative to its bottom polygon; ``-1`` is the mirror image (valley from bottom ``i + 1``
to top ``i``). The dissertation does not state the chirality of the two segments of its
driving module; :func:`kresling_stack` alternates it by default so that the twists of
neighbouring segments counteract.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np

from origami_mj.validation import (MAX_LENGTH, MIN_LENGTH, check_length, check_pattern_size,
                                   check_real)

from .pattern import FACET, FOLD, CreasePattern, build_topology, require

TABLE_3_1_SEGMENTS: tuple[dict, dict] = (
    {"n_sides": 8, "side_length": 0.030, "lambda_ratio": 0.8, "contracted_length": 0.015},
    {"n_sides": 8, "side_length": 0.030, "lambda_ratio": 0.6, "contracted_length": 0.005},
)
"""The two segments (I, II) of the driving module, Table 3.1 converted to m."""

_DESIGN_KEYS = ("n_sides", "side_length", "lambda_ratio", "contracted_length")


def check_kresling_design(n_sides, side_length, lambda_ratio, contracted_length, prefix="", *,
                  lambda_name="lambda_ratio", allow_lambda_one=False):
    """Validate a design (shared with :class:`origami_mj.mechanics.KreslingSegment`).

    ``lambda_name`` is the name used for lambda in the error message; ``allow_lambda_one``
    widens its range from (0, 1) to (0, 1] (the truss model accepts lambda = 1).
    """
    require(isinstance(n_sides, (int, np.integer)) and not isinstance(n_sides, bool)
            and n_sides >= 3, prefix + "n_sides", n_sides, "an integer >= 3")
    check_pattern_size(f"{prefix}n_sides={n_sides}: a Kresling segment", 2 * int(n_sides))
    check_length(prefix + "side_length", side_length)
    if allow_lambda_one:
        lam_ok = isinstance(lambda_ratio, (int, float, np.number)) and 0 < lambda_ratio <= 1
        lam_valid = "in (0, 1]"
    else:
        lam_ok = isinstance(lambda_ratio, (int, float, np.number)) and 0 < lambda_ratio < 1
        lam_valid = "in (0, 1) (lambda = 1 makes the extended side panels planar rectangles)"
    require(lam_ok, prefix + lambda_name, lambda_ratio, lam_valid)
    l0 = check_real(prefix + "contracted_length", contracted_length, 0.0, MAX_LENGTH, unit="m")
    require(l0 == 0 or l0 >= MIN_LENGTH, prefix + "contracted_length", contracted_length,
            f"0 or at least {MIN_LENGTH:g} m")


def kresling_height_squared(twist, geometry: Mapping):
    """l(alpha)^2 of Eq. 3.6 (m^2, vectorised over ``twist`` in rad) for a
    :func:`kresling_geometry` dict; negative where the valley creases cannot reach."""
    a = np.asarray(twist, dtype=float)
    r, phi = geometry["radius"], geometry["phi"]
    return geometry["height0"] ** 2 + 2 * r**2 * (
        np.cos(a + 2 * phi) - math.cos(geometry["twist0"] + 2 * phi))


def kresling_mountain_squared(twist, height_squared, geometry: Mapping):
    """b(alpha)^2 of Eq. 3.7 (m^2, vectorised) from the twist (rad) and l^2 (m^2)."""
    a = np.asarray(twist, dtype=float)
    return 2 * geometry["radius"] ** 2 * (1 - np.cos(a)) + height_squared


def kresling_twist_roots(geometry: Mapping) -> tuple[float, float]:
    """The two roots of b(alpha) = B_g (Eq. 3.8), rad, for any lambda.

    ``(alpha_(0), alpha_other)`` with alpha_(0) = 2 lambda gamma and
    alpha_other = pi - 2 phi - alpha_(0) = 2 (1 - lambda) gamma (Eq. 3.9), since
    b^2 - B_g^2 = -4 R^2 sin(phi) [sin(alpha + phi) - sin(alpha_(0) + phi)]. alpha_other is
    the extended state (1) for lambda > 0.5; for lambda < 0.5 it is a stable state only
    where its l^2 (:func:`kresling_height_squared`) is > 0, i.e. L_(0) > L*_(0).
    """
    return geometry["twist0"], 2 * geometry["gamma"] - geometry["twist0"]


def kresling_geometry(
    n_sides: int = 8,
    side_length: float = 0.030,
    lambda_ratio: float = 0.8,
    contracted_length: float = 0.015,
    *,
    allow_lambda_one: bool = False,
) -> dict:
    """Crease lengths (Eqs. 3.1-3.5) and the two stable states (Eqs. 3.6-3.9).

    Args:
        n_sides: N, sides of the end polygons, integer >= 3 (Table 3.1: 8).
        side_length: P, polygon side length, m (Table 3.1: 30 mm).
        lambda_ratio: lambda, angle ratio in (0, 1) (Table 3.1: 0.8 and 0.6).
        contracted_length: L_(0), length at the contracted state (0), m, >= 0
            (0 is the traditional Kresling; Table 3.1: 15 mm and 5 mm).
        allow_lambda_one: also accept lambda = 1 (alpha_(1) = 0, planar rectangular side
            panels), which the truss model of the mechanics layer admits and the crease-
            pattern generators do not.

    Returns a dict (lengths in m, angles in rad):
        ``phi`` (pi/N), ``gamma`` (pi/2 - phi), ``radius`` (R), ``side_length`` (P),
        ``valley_length`` (D_g), ``mountain_length`` (B_g), ``valley_length_traditional``
        (D_i), ``mountain_length_traditional`` (B_i), ``theta_g`` (Eq. 3.5),
        ``twist0`` (alpha_(0)), ``height0`` (L_(0)), ``twist1`` / ``height1``
        (alpha_(1), l_(1) of the extended state; None unless lambda > 0.5, the bistable
        range of Region A, Section 3.2.3), ``critical_length`` (L*_(0) of Eq. 3.12 for
        lambda < 0.5, else None) and ``bistable`` (lambda > 0.5).
    """
    check_kresling_design(n_sides, side_length, lambda_ratio, contracted_length,
                  allow_lambda_one=allow_lambda_one)
    n, p, lam, l0 = int(n_sides), float(side_length), float(lambda_ratio), float(contracted_length)
    phi = math.pi / n
    gamma = math.pi / 2 - phi
    radius = 0.5 * p / math.sin(phi)
    d_i = 2 * radius * math.cos(gamma - lam * gamma)                            # (3.1)
    b_i = math.sqrt(max(p**2 + d_i**2 - 2 * p * d_i * math.cos(lam * gamma), 0.0))  # (3.2)
    d_g = math.hypot(d_i, l0)                                                    # (3.3)
    b_g = math.hypot(b_i, l0)                                                    # (3.4)
    cos_t = (p**2 + d_g**2 - b_g**2) / (2 * p * d_g)
    theta_g = math.acos(min(1.0, max(-1.0, cos_t)))                              # (3.5)
    twist0 = 2 * lam * gamma
    g = {
        "phi": phi,
        "gamma": gamma,
        "radius": radius,
        "side_length": p,
        "valley_length": d_g,
        "mountain_length": b_g,
        "valley_length_traditional": d_i,
        "mountain_length_traditional": b_i,
        "theta_g": theta_g,
        "twist0": twist0,
        "height0": l0,
        "twist1": None,
        "height1": None,
        "critical_length": None,
        "bistable": lam > 0.5,
    }
    if lam > 0.5:
        g["twist1"] = kresling_twist_roots(g)[1]                                # (3.9)
        g["height1"] = math.sqrt(float(kresling_height_squared(g["twist1"], g)))  # (3.6)
    elif lam < 0.5:
        s = 2 * radius**2 * (math.cos(twist0) + math.cos(twist0 + 2 * phi))
        g["critical_length"] = math.sqrt(max(s, 0.0))                           # (3.12)
    return g


def kresling_folding(
    twist,
    n_sides: int = 8,
    side_length: float = 0.030,
    lambda_ratio: float = 0.8,
    contracted_length: float = 0.015,
) -> dict:
    """Truss-model folding kinematics, Eqs. 3.6-3.7, at twist angle(s) ``twist`` (rad).

    Returns ``height`` l(alpha) (m; NaN where the radicand of Eq. 3.6 is negative, i.e.
    the valley creases cannot reach) and ``mountain_length`` b(alpha) (m); the valley
    creases keep ``valley_length`` D_g throughout.
    """
    g = kresling_geometry(n_sides, side_length, lambda_ratio, contracted_length)
    l2 = kresling_height_squared(twist, g)
    with np.errstate(invalid="ignore"):
        height = np.where(l2 >= 0, np.sqrt(np.maximum(l2, 0.0)), np.nan)
        b = np.sqrt(kresling_mountain_squared(twist, height**2, g))
    return {"height": height, "mountain_length": b, "valley_length": g["valley_length"]}


def _segment_state(params: Mapping, state: int, prefix: str) -> tuple[dict, float, float]:
    unknown = set(params) - set(_DESIGN_KEYS)
    require(not unknown, prefix.rstrip("."), dict(params),
            f"a mapping with keys {_DESIGN_KEYS} (unknown: {sorted(unknown)})")
    missing = [k for k in _DESIGN_KEYS if k not in params]
    require(not missing, prefix.rstrip("."), dict(params),
            f"a mapping with keys {_DESIGN_KEYS} (missing: {missing})")
    check_kresling_design(*(params[k] for k in _DESIGN_KEYS), prefix=prefix)
    require(state in (0, 1) and not isinstance(state, bool), prefix + "state", state,
            "0 (fully contracted) or 1 (fully extended)")
    g = kresling_geometry(*(params[k] for k in _DESIGN_KEYS))
    if state == 0:
        require(g["height0"] > 0, prefix + "contracted_length", params["contracted_length"],
                "> 0 m for state 0 (the traditional Kresling is flat there)")
        return g, g["twist0"], g["height0"]
    require(g["twist1"] is not None, prefix + "lambda_ratio", params["lambda_ratio"],
            "in (0.5, 1) for state 1 (Eq. 3.9; lambda <= 0.5 has no distinct extended "
            "state in Region A, Section 3.2.3)")
    return g, g["twist1"], g["height1"]


def kresling_stack(
    segments: Sequence[Mapping] = TABLE_3_1_SEGMENTS,
    states: int | Sequence[int] = 1,
    chirality: str | Sequence[int] = "alternating",
) -> CreasePattern:
    """Serially connected generalized Kresling segments as one crease pattern.

    Args:
        segments: one mapping per segment with the keys ``n_sides``, ``side_length``
            (m), ``lambda_ratio`` and ``contracted_length`` (m) of
            :func:`kresling_geometry`. Neighbouring segments share a polygon, so all
            must have the same ``n_sides`` and ``side_length`` (lambda and L_(0) may
            differ, as in Table 3.1, the default).
        states: stable state of every segment (0 contracted, 1 extended) or one per
            segment; state 1 needs lambda > 0.5.
        chirality: ``'alternating'`` (+1, -1, +1, ...), ``'same'`` (all +1) or one
            +1/-1 per segment (see the module docstring).

    Ring ``k`` (k = 0 .. S) is the polygon between segments k-1 and k; node ``k N + i``
    is its vertex ``i`` at angle 2 pi i / N + (sum of the twists below it), height =
    sum of the segment lengths below it, radius R. The bottom ring lies in z = 0,
    centred on the z axis.

    Crease groups (hinge indices): ``segment{k}_mountain``, ``segment{k}_valley``,
    ``ring{k}_edges`` (k = 1 .. S-1, the shared polygons), ``mountain``, ``valley``,
    ``fold`` (all hinges) and ``facet`` (empty). Node sets: ``ring0`` .. ``ring{S}``.
    ``mv`` is +1 on mountain creases, -1 on valley creases and +1 on shared polygon
    edges (which fold outward, phi > pi).
    """
    n_seg, states, chir = _stack_arguments(segments, states, chirality)
    n, nodes = _stack_nodes(segments, states, chir)
    faces, mountain_pairs, valley_pairs = _stack_faces(n, chir)
    topo = build_topology(nodes, faces)
    groups, mv = _stack_groups(topo, n, n_seg, mountain_pairs, valley_pairs)

    lam_text = "_".join(f"{float(s['lambda_ratio']):g}" for s in segments)
    pattern = CreasePattern.from_topology(
        nodes, faces, topo, mv=mv,
        groups=groups,
        node_sets={f"ring{k}": np.arange(k * n, (k + 1) * n) for k in range(n_seg + 1)},
        name=f"kresling_n{n}_x{n_seg}_lambda{lam_text}",
    )
    pattern.validate()
    return pattern


def _stack_arguments(segments, states, chirality) -> tuple:
    """(number of segments, a state per segment, a chirality +1/-1 per segment)."""
    require(isinstance(segments, Sequence) and len(segments) >= 1
            and all(isinstance(s, Mapping) for s in segments),
            "segments", segments, "a non-empty sequence of parameter mappings")
    n_seg = len(segments)
    if isinstance(states, (int, np.integer)) and not isinstance(states, bool):
        states = [int(states)] * n_seg
    require(isinstance(states, Sequence) and len(states) == n_seg, "states", states,
            f"0, 1 or a sequence of {n_seg} states")
    if isinstance(chirality, str):
        require(chirality in ("alternating", "same"), "chirality", chirality,
                "'alternating', 'same' or a sequence of +1/-1")
        chir = [1 if (chirality == "same" or k % 2 == 0) else -1 for k in range(n_seg)]
    else:
        chir = list(chirality)
        require(len(chir) == n_seg and all(c in (1, -1) for c in chir), "chirality",
                chirality, f"'alternating', 'same' or a sequence of {n_seg} values +1/-1")
    return n_seg, states, chir


def _stack_nodes(segments, states, chir) -> tuple:
    """(polygon sides N, node positions (m)): ring k's vertex i at angle 2 pi i / N plus
    the twists below it, at the height of the segments below it."""
    n_seg = len(segments)
    seg_geom = []
    for k, (params, st) in enumerate(zip(segments, states)):
        seg_geom.append(_segment_state(params, st, f"segments[{k}]."))
    n = int(segments[0]["n_sides"])
    p = float(segments[0]["side_length"])
    for k, params in enumerate(segments[1:], start=1):
        require(int(params["n_sides"]) == n, f"segments[{k}].n_sides", params["n_sides"],
                f"{n}, the n_sides of segments[0] (stacked segments share polygons)")
        require(math.isclose(float(params["side_length"]), p, rel_tol=1e-12),
                f"segments[{k}].side_length", params["side_length"],
                f"{p} m, the side_length of segments[0] (stacked segments share polygons)")
    radius = seg_geom[0][0]["radius"]
    step = 2 * math.pi / n

    twist_acc, height_acc = [0.0], [0.0]
    for (g, twist, height), c in zip(seg_geom, chir):
        twist_acc.append(twist_acc[-1] + c * twist)
        height_acc.append(height_acc[-1] + height)
    nodes = np.array([
        (radius * math.cos(step * i + twist_acc[k]), radius * math.sin(step * i + twist_acc[k]),
         height_acc[k])
        for k in range(n_seg + 1) for i in range(n)
    ])
    return n, nodes


def _stack_faces(n: int, chir) -> tuple:
    """(triangles, mountain and valley node pairs per segment): each segment's panels
    split along its valley crease, the way its chirality turns."""
    faces = []
    mountain_pairs: list[set] = []
    valley_pairs: list[set] = []
    for k, c in enumerate(chir):
        mnt, val = set(), set()
        for i in range(n):
            bi, bj = k * n + i, k * n + (i + 1) % n
            ti, tj = (k + 1) * n + i, (k + 1) * n + (i + 1) % n
            if c == 1:
                faces += [(bi, bj, tj), (bi, tj, ti)]
                val.add(frozenset((bi, tj)))
            else:
                faces += [(bi, bj, ti), (bj, tj, ti)]
                val.add(frozenset((bj, ti)))
            mnt.add(frozenset((bi, ti)))
        mountain_pairs.append(mnt)
        valley_pairs.append(val)
    return faces, mountain_pairs, valley_pairs


def _stack_groups(topo: dict, n: int, n_seg: int, mountain_pairs, valley_pairs) -> tuple:
    """(crease groups, mv): each segment's mountain and valley creases, the shared
    polygons' edges, all mountains, valleys and folds."""
    bars, hb, kind = topo["bars"], topo["hinge_bar"], topo["hinge_kind"]
    groups: dict[str, np.ndarray] = {}
    mv = np.zeros(len(hb), dtype=int)
    hinge_pairs = [frozenset(bars[b].tolist()) for b in hb]
    ring_of = [min(bars[b]) // n for b in hb]
    same_ring = [bars[b][0] // n == bars[b][1] // n for b in hb]
    all_m, all_v = [], []
    for k in range(n_seg):
        m_idx = [h for h, e in enumerate(hinge_pairs) if e in mountain_pairs[k]]
        v_idx = [h for h, e in enumerate(hinge_pairs) if e in valley_pairs[k]]
        groups[f"segment{k}_mountain"] = np.array(m_idx, dtype=int)
        groups[f"segment{k}_valley"] = np.array(v_idx, dtype=int)
        mv[m_idx] = 1
        mv[v_idx] = -1
        all_m += m_idx
        all_v += v_idx
    for k in range(1, n_seg):
        idx = [h for h in range(len(hb)) if same_ring[h] and ring_of[h] == k]
        groups[f"ring{k}_edges"] = np.array(idx, dtype=int)
        mv[idx] = 1
    groups["mountain"] = np.array(sorted(all_m), dtype=int)
    groups["valley"] = np.array(sorted(all_v), dtype=int)
    groups["fold"] = np.flatnonzero(kind == FOLD)
    groups["facet"] = np.flatnonzero(kind == FACET)
    return groups, mv


def kresling_segment(
    n_sides: int = 8,
    side_length: float = 0.030,
    lambda_ratio: float = 0.8,
    contracted_length: float = 0.015,
    state: int = 1,
    chirality: int = 1,
) -> CreasePattern:
    """One generalized Kresling segment in its stable state ``state`` (0 or 1).

    Args:
        n_sides: N, sides of the end polygons, integer >= 3 (Table 3.1: 8).
        side_length: P, polygon side length, m (Table 3.1: 30 mm).
        lambda_ratio: lambda in (0, 1); state 1 needs lambda > 0.5 (Table 3.1: 0.8).
        contracted_length: L_(0), m; > 0 for state 0 (Table 3.1: 15 mm).
        state: 0 = fully contracted (twist alpha_(0), length L_(0)); 1 = fully extended
            (twist alpha_(1), length l_(1)), the deployed state and the default.
        chirality: +1 (top polygon rotated counter-clockwise about +z) or -1.

    2 N nodes (``ring0`` bottom at z = 0, ``ring1`` top), 4 N bars (2 N polygon edges,
    N mountain, N valley creases), 2 N triangular faces and 2 N fold hinges (the
    polygon edges are boundary bars). Groups as :func:`kresling_stack` with one segment:
    ``segment0_mountain``, ``segment0_valley``, ``mountain``, ``valley``, ``fold``,
    ``facet``.
    """
    require(chirality in (1, -1) and not isinstance(chirality, bool), "chirality",
            chirality, "+1 or -1")
    require(state in (0, 1) and not isinstance(state, bool), "state", state,
            "0 (fully contracted) or 1 (fully extended)")
    check_kresling_design(n_sides, side_length, lambda_ratio, contracted_length)
    if state == 0:
        require(contracted_length > 0, "contracted_length", contracted_length,
                "> 0 m for state 0 (the traditional Kresling is flat there)")
    else:
        require(lambda_ratio > 0.5, "lambda_ratio", lambda_ratio,
                "in (0.5, 1) for state 1 (Eq. 3.9)")
    params = {"n_sides": n_sides, "side_length": side_length, "lambda_ratio": lambda_ratio,
              "contracted_length": contracted_length}
    pattern = kresling_stack([params], states=[state], chirality=[chirality])
    pattern.name = f"kresling_n{n_sides}_lambda{float(lambda_ratio):g}_state{state}"
    return pattern
