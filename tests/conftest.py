"""Fixtures shared by the tests (helpers shared as functions are in ``helpers.py``)."""

import numpy as np
import pytest

import origami_mj  # noqa: F401  (registers the plugin)


@pytest.fixture
def rng():
    return np.random.default_rng(1234)


def pytest_collection_modifyitems(config, items):
    """Run the slow tier first: with the suite on two workers (``./run test``), the long
    files then start at once instead of being the tail that one worker runs alone."""
    items.sort(key=lambda item: item.get_closest_marker("slow") is None)
