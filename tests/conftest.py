"""Fixtures shared by the tests (helpers shared as functions are in ``helpers.py``)."""

import numpy as np
import pytest

import origami_mj  # noqa: F401  (registers the plugin)


@pytest.fixture
def rng():
    return np.random.default_rng(1234)
