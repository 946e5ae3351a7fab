import math

import numpy as np
import pytest

import origami_mj  # noqa: F401  (registers the plugin)
from origami_mj.mjcf import ActuatedCreases, Scene
from origami_mj.patterns import appendix_fixed_axes, miura_ori


def sheet(n=5, m=5, fold_deg=60.0, **kw):
    return miura_ori(n, m, a=0.016, b=0.010, sector_angle=math.radians(50),
                     fold_angle=math.radians(fold_deg), **kw)


def driven_scene(pattern, n_act=None, weight=0.5, seed=0, **kw):
    rng = np.random.default_rng(seed)
    folds = pattern.groups["fold"]
    n_act = n_act or max(1, len(folds) // 6)
    act = np.sort(rng.choice(folds, n_act, replace=False))
    base = dict(fixed_axes=appendix_fixed_axes(pattern),
                actuation=[ActuatedCreases("input", act, weight)], draw_facets=False)
    base.update(kw)
    return Scene(**base)


@pytest.fixture
def rng():
    return np.random.default_rng(1234)
