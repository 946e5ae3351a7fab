"""What several test files share: small sheets and scenes, and whether OpenGL renders here.

Imported as a module (``from helpers import sheet``); pytest puts this folder on the path.
"""

from __future__ import annotations

import functools
import math

import numpy as np
import pytest

import origami_mj  # noqa: F401  (registers the plugin)
from origami_mj.mjcf import ActuatedCreases, Scene
from origami_mj.patterns import appendix_fixed_axes, miura_ori


def sheet(n=5, m=5, fold_deg=60.0, **kw):
    """A small Table 5.1-like Miura sheet (a = 16 mm, b = 10 mm, sector 50 deg)."""
    return miura_ori(n, m, a=0.016, b=0.010, sector_angle=math.radians(50),
                     fold_angle=math.radians(fold_deg), **kw)


def driven_scene(pattern, n_act=None, weight=0.5, seed=0, **kw):
    """A scene with the appendix's fixed axes and a random sixth of the folds driven."""
    rng = np.random.default_rng(seed)
    folds = pattern.groups["fold"]
    n_act = n_act or max(1, len(folds) // 6)
    act = np.sort(rng.choice(folds, n_act, replace=False))
    base = dict(fixed_axes=appendix_fixed_axes(pattern),
                actuation=[ActuatedCreases("input", act, weight)], draw_facets=False)
    base.update(kw)
    return Scene(**base)


@functools.lru_cache(maxsize=1)
def gl_available() -> bool:
    """Whether an OpenGL context can be made here (probed once per process)."""
    try:
        from origami_mj.mjcf.builder import build
        from origami_mj.rendering import FrameRenderer

        p = sheet(3, 3)
        with FrameRenderer(build(p, driven_scene(p)), 16, 12):
            return True
    except Exception:  # noqa: BLE001 - any backend failure means no rendering here
        return False


#: skip a test that renders where no OpenGL context can be made
needs_gl = pytest.mark.skipif("not __import__('helpers').gl_available()",
                              reason="no OpenGL (run ./run test for set-up)")


def miura_fold_document(n=3, m=3, theta=math.radians(60.0), drop=()):
    """The flat crease pattern of an n x m Table 5.1-like Miura sheet as a FOLD document
    (``to_fold`` of the flat sheet), its creases' M/V and fold angles (degrees) those of
    the sheet folded to ``theta`` (rad). ``drop``: 'groups' and/or 'node_sets', to make
    it a plain crease pattern without origami_mj's own fields."""
    from origami_mj.patterns import FACET, to_fold

    kw = dict(a=0.016, b=0.010, sector_angle=math.radians(50.0))
    flat, folded = miura_ori(n, m, fold_angle=0.0, **kw), miura_ori(n, m, fold_angle=theta, **kw)
    doc = to_fold(flat)
    phi = folded.fold_angles()
    for h, bar in enumerate(flat.hinge_bar.tolist()):
        if flat.hinge_kind[h] != FACET:
            doc["edges_assignment"][bar] = "M" if folded.mv[h] > 0 else "V"
            doc["edges_foldAngle"][bar] = math.degrees(math.pi - phi[h])
    if "groups" in drop:
        for k in [k for k in doc if k.startswith("edges_origami_mj:")]:
            doc.pop(k)
    if "node_sets" in drop:
        doc.pop("origami_mj:node_sets", None)
    return doc


def env_entry(env_id: str):
    """The registered entry point of ``env_id``: an env class, or a function that makes
    one of its ``env_classes`` (OrigamiSheet-v0's by ``task``)."""
    import importlib

    import gymnasium as gym

    entry = gym.spec(env_id).entry_point
    if isinstance(entry, str):
        module, name = entry.split(":")
        entry = getattr(importlib.import_module(module), name)
    return entry


def env_parameters(entry) -> dict:
    """name -> inspect.Parameter of the named arguments an env entry point takes: a
    class's ``__init__``'s, or a function's own and those of all its ``env_classes``."""
    import inspect

    named = (inspect.Parameter.KEYWORD_ONLY, inspect.Parameter.POSITIONAL_OR_KEYWORD)
    if inspect.isfunction(entry):
        out = {n: p for n, p in inspect.signature(entry).parameters.items() if p.kind in named}
        for cls in entry.env_classes.values():
            out.update({n: p for n, p in env_parameters(cls).items() if n not in out})
        return out
    return {n: p for n, p in inspect.signature(entry.__init__).parameters.items()
            if n != "self" and p.kind in named}
