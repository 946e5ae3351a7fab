"""OrigamiReservoir on imported FOLD patterns: a Miura sheet read back from its FOLD file
is the same reservoir, and an imported crease pattern, folded and adopted as the rest
state, trains on a Chapter 5 pattern task."""

import math
import warnings

import numpy as np
import pytest

from helpers import miura_fold_document

import origami_mj
from origami_mj.patterns import from_fold, to_fold
from origami_mj.reservoir import OrigamiReservoir
from origami_mj.reservoir.sheet import baseline_pattern
from origami_mj.reservoir.tasks import sample_times, van_der_pol
from origami_mj.simulation import rest_pattern

KW = dict(n_feedback=2, seed=1, input_fraction=0, material="appendix", timestep=0.002)


def flat_miura_document(n=5, m=5, theta=math.radians(60.0)):
    """The flat 5 x 5 Miura crease pattern with the closed form's fold angles at
    ``theta``, as a plain FOLD document (no node sets: no Appendix C.1 edges)."""
    return miura_fold_document(n, m, theta, drop=("node_sets",))


@pytest.fixture(scope="module")
def target():
    return van_der_pol(sample_times(20.0))


def test_a_miura_read_back_from_its_fold_file_is_the_same_reservoir(target):
    native = OrigamiReservoir(baseline_pattern(5, 5), **KW)
    imported = OrigamiReservoir(to_fold(baseline_pattern(5, 5)), **KW)  # a FOLD document
    # its edge node sets came back: Appendix C.1's boundary conditions, as the native's
    for axis in "xyz":
        np.testing.assert_array_equal(imported.scene.fixed_axes[axis],
                                      native.scene.fixed_axes[axis])
    a = native.train(target, washout=5.0, train=10.0)
    b = imported.train(target, washout=5.0, train=10.0)
    np.testing.assert_array_equal(a.states, b.states)
    assert np.all(np.isfinite(b.mse_test))


def test_an_imported_crease_pattern_folded_first_trains_on_van_der_pol(target):
    pattern = from_fold(flat_miura_document())
    with pytest.warns(UserWarning, match="flat"):
        OrigamiReservoir(pattern, **KW)  # a flat sheet: a warning saying what to do
    rep = origami_mj.fold(pattern, 100)
    assert rep["converged"]
    folded = rest_pattern(pattern, rep["positions"])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        res = OrigamiReservoir(folded, **KW)
    # no Miura edges in the file: the centre facet is held, every other node free
    held = res.scene.fixed_axes["z"]
    assert len(held) == 3 and set(held.tolist()) <= set(folded.faces[
        np.argmin(np.linalg.norm(folded.nodes[folded.faces].mean(axis=1)
                                 - folded.nodes.mean(axis=0), axis=1))].tolist())
    out = res.train(target, washout=5.0, train=10.0)
    assert np.all(np.isfinite(out.mse_test)) and np.all(out.mse_test < 0.05)
    # the sheet moved: the readout fits states that are not constant
    assert np.ptp(out.states[500:], axis=0).max() > 1e-3
