"""The ground robots' material: the Scene keywords of the appendix's numbers (mapped to SI,
uniform or drawn crease stiffness, scaled) or of Table 5.1 read literally."""

from __future__ import annotations

import numpy as np

from origami_mj.mjcf.scene import EARTH_GRAVITY, Scene
from origami_mj.reservoir.feedback import check_stiffness_range
from origami_mj.units import appendix_scene_kwargs

__all__ = ["robot_material_kwargs"]


def robot_material_kwargs(material: str, n_folds: int, rng, crease_k_range, stiffness_scale,
                          crease_scale, gravity, scene_kwargs: dict) -> dict:
    """The Scene keywords of a robot's material: the appendix's (mapped to SI; uniform or
    drawn crease stiffness, scaled) or Table 5.1's read literally, then the caller's."""
    if not (np.isfinite(stiffness_scale) and stiffness_scale > 0):
        raise ValueError(f"stiffness_scale={stiffness_scale!r} is invalid: must be > 0")
    if material == "appendix":
        if crease_k_range is None:
            kw = appendix_scene_kwargs()  # Table 5.1's uniform k_b, one per crease
            kw["crease_k"] = [kw["crease_k"]] * n_folds
        else:
            lo, hi = check_stiffness_range(crease_k_range)
            kw = appendix_scene_kwargs(rng.uniform(lo, hi, n_folds))
        if stiffness_scale != 1.0:
            # every hinge (fold, facet, actuated) stiffer by the same factor
            kw["crease_k"] = [c * stiffness_scale for c in kw["crease_k"]]
            kw["facet_k"] *= stiffness_scale
            kw["actuated_k"] *= stiffness_scale
    elif material == "table":
        kw = {"gravity": EARTH_GRAVITY}
    else:
        raise ValueError(f"material={material!r} is invalid: must be 'appendix' or 'table'")
    if gravity is not None:
        kw["gravity"] = tuple(float(g) for g in gravity)
    kw.update(scene_kwargs)
    try:
        scale = np.broadcast_to(np.asarray(crease_scale, dtype=float), (n_folds,))
    except (TypeError, ValueError):
        scale = np.full(n_folds, np.nan)  # not numbers, or the wrong count: refused below
    if not (np.all(np.isfinite(scale)) and np.all(scale > 0)):
        raise ValueError(f"crease_scale={crease_scale!r} is invalid: must be > 0, scalar "
                         f"or one per fold crease ({n_folds})")
    if np.any(scale != 1.0):
        ck = np.broadcast_to(np.asarray(kw.get("crease_k", Scene.crease_k), dtype=float),
                             (n_folds,))
        kw["crease_k"] = ck * scale
    return kw
