"""The baseline origami reservoir of Table 5.1: a 9 x 9 Miura-ori sheet.

Material and geometry are Table 5.1 in SI (a = 16 mm, b = 10 mm, gamma = 50 deg,
theta = 60 deg, 7 g nodes, EA = 100 N, k_b = 0.2525 N/rad, facets 10 N/rad, actuated
creases 1 N/rad, zeta = 0.2) with the boundary conditions of Appendix C.1. Input creases
are a seeded random 15 % of the fold creases (Table 5.1: 0.15 N), sensors are all fold
creases unless given.
"""

from __future__ import annotations

import math
import os
import warnings

import numpy as np

from origami_mj.mjcf.scene import EARTH_GRAVITY, ActuatedCreases, Scene
from origami_mj.patterns.miura import appendix_fixed_axes, miura_ori
from origami_mj.patterns.pattern import CreasePattern
from origami_mj.patterns.pattern_source import as_pattern
from origami_mj.units import appendix_scene_kwargs

from .feedback import check_stiffness_range


def held_facet_axes(pattern) -> dict[str, np.ndarray]:
    """Fixed axes that hold the three nodes of the facet nearest the sheet's centroid in
    x, y and z: the six rigid-body motions removed, nothing else constrained (a triangle
    is rigid, so any fold of the sheet stays free), as the quasi-static folding holds a
    sheet (:func:`~origami_mj.mechanics.bar_hinge_newton.held_nodes`)."""
    from origami_mj.mechanics.bar_hinge_newton import held_nodes

    nodes = np.asarray(held_nodes(pattern.nodes, pattern.faces), dtype=int)
    return {"x": nodes, "y": nodes, "z": nodes}


def sheet_fixed_axes(pattern) -> dict[str, np.ndarray]:
    """The reservoir's boundary conditions for any sheet: Appendix C.1's
    (:func:`~origami_mj.patterns.miura.appendix_fixed_axes`) where the pattern names a
    ``left_edge`` and a ``right_edge`` node set (a Miura sheet, generated or read back
    from its FOLD file), else :func:`held_facet_axes` (an imported pattern)."""
    sets = pattern.node_sets
    if len(sets.get("left_edge", ())) and len(sets.get("right_edge", ())):
        return appendix_fixed_axes(pattern)
    return held_facet_axes(pattern)


def baseline_pattern(n: int = 9, m: int = 9):
    """The Table 5.1 Miura sheet (SI units)."""
    return miura_ori(n, m, a=0.016, b=0.010, sector_angle=math.radians(50.0),
                     fold_angle=math.radians(60.0))


def baseline_scene(pattern, rng: np.random.Generator, input_fraction: float = 0.15,
                   input_weight: float = 0.5, gravity: bool = True, **scene_kwargs) -> Scene:
    """Table 5.1's scene on ``pattern``: input creases drawn with ``rng``, all folds sensed.

    Args:
        pattern: a Miura sheet (see :func:`baseline_pattern`).
        rng: the seeded generator that picks the input creases.
        input_fraction: fraction of fold creases driven by the input, in (0, 1].
        input_weight: W_in of Eq. 5.12, rad.
        gravity: Earth gravity on (the appendix settles under gravity first).
    """
    if not 0 < input_fraction <= 1:
        raise ValueError(f"input_fraction={input_fraction!r} is invalid: must be in (0, 1]")
    folds = pattern.groups["fold"]
    n_in = math.ceil(input_fraction * len(folds))
    inputs = np.sort(rng.choice(folds, n_in, replace=False))
    kwargs = dict(
        fixed_axes=appendix_fixed_axes(pattern),
        actuation=[ActuatedCreases("input", inputs, input_weight)],
        sensors=folds,
        gravity=EARTH_GRAVITY if gravity else None,
    )
    kwargs.update(scene_kwargs)
    return Scene(**kwargs)


def emulation_input(t: np.ndarray, f1: float = 2.11, f2: float = 3.73, f3: float = 4.33,
                    amplitude: float = 0.2) -> np.ndarray:
    """u(t) = A sin(2 pi f1 t) sin(2 pi f2 t) sin(2 pi f3 t), the emulation input of 5.3.1.

    Frequencies in Hz; the defaults are C.1's f1, f2, f3 (Table 5.2 is OCR-damaged).
    """
    t = np.asarray(t, dtype=float)
    return amplitude * np.sin(2 * np.pi * f1 * t) * np.sin(2 * np.pi * f2 * t) * np.sin(
        2 * np.pi * f3 * t)


def reservoir_pattern(pattern) -> CreasePattern:
    """The sheet an :class:`~origami_mj.reservoir.reservoir.OrigamiReservoir` is made of:
    ``pattern`` (a :class:`CreasePattern`, a FOLD document or a ``.fold`` path), or the
    Table 5.1 sheet for None. Warns for a flat sheet, which is no working reservoir."""
    is_path = isinstance(pattern, (str, os.PathLike))
    if pattern is not None and not (isinstance(pattern, (CreasePattern, dict)) or
                                    (is_path and os.path.isfile(pattern))):
        raise TypeError(f"pattern={type(pattern).__name__} is invalid: must be a "
                        "CreasePattern, a FOLD document or the path of a .fold file "
                        "(or None for the Table 5.1 sheet)")
    p = baseline_pattern() if pattern is None else as_pattern(pattern)
    folds = np.asarray(p.groups.get("fold", p.fold_creases))
    if folds.size and np.all(np.abs(p.fold_angles()[folds] - math.pi) < 1e-6):
        # at the flat state every crease can fold either way: the feedback creases fold
        # flat through each other instead of moving the sheet about a folded state
        warnings.warn("pattern is flat (every fold crease at pi): a flat sheet is not a "
                      "working reservoir; fold it first, e.g. origami_mj.simulation."
                      "rest_pattern(p, origami_mj.fold(p, 50)['positions'])", stacklevel=3)
    return p


def material_scene_kwargs(material: str, crease_k_range, rng, n_folds: int) -> tuple:
    """(Scene keywords, the checked crease_k_range) of a reservoir's material: Table 5.1
    read in SI, or C.1/C.2's numbers in SI with the same dynamics (the 'appendix' one
    alone draws per-crease stiffness from ``crease_k_range``)."""
    k_range = None if crease_k_range is None else check_stiffness_range(crease_k_range)
    if material == "table":
        kwargs = {"gravity": EARTH_GRAVITY}
    elif material == "appendix":
        # C.1/C.2's numbers in SI with the same dynamics (origami_mj.units)
        kwargs = appendix_scene_kwargs(None if k_range is None else
                                       rng.uniform(*k_range, n_folds))
    else:
        raise ValueError(f"material={material!r} is invalid: must be 'table' or 'appendix'")
    if k_range is not None and material != "appendix":
        raise ValueError(f"crease_k_range={crease_k_range!r} is invalid with "
                         f"material={material!r}: only the 'appendix' material draws it")
    return kwargs, k_range
