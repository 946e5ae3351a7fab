"""A video of a crease pattern folding (``origami-mj fold --video``), coloured by strain."""

from __future__ import annotations

import numpy as np

__all__ = ["write_fold_video"]


def write_fold_video(path: str, pattern, percent: float, frames: int) -> str:
    """A video of the fold from flat to ``percent`` (a ``.png`` path: a still of the
    folded state), facets coloured by their strain energy (bars and facet bending; the
    creases' own energy is left out, as in Origami Simulator's strain view)."""
    from origami_mj.mechanics.folding import FOLD_BAR_EA, fold
    from origami_mj.mjcf import Scene, build
    from origami_mj.rendering.video import render_still, write_video

    built = build(pattern, Scene(crease_k=0.0, actuated_k=0.0, bar_ea=FOLD_BAR_EA,
                                 damping_ratio=0.0))
    adr = built.node_qpos_address()
    x, qpos = pattern.nodes.copy(), []
    for p in np.linspace(0.0, percent, frames):
        x = fold(pattern, float(p), start=x)["positions"]
        q = np.zeros(built.model.nq)
        free = adr >= 0
        q[adr[free]] = (x - pattern.nodes)[free]
        qpos.append(q)
    if path.lower().endswith(".png"):
        return render_still(path, built, qpos[-1], color_by="strain")
    return write_video(path, built, np.array(qpos), fps=15.0, color_by="strain")
