"""The linear readout of Eqs. 5.15-5.17 (pure numpy)."""

import numpy as np
import pytest

from origami_mj.reservoir.readout import (
    LinearReadout,
    combined_mse,
    mse,
    multiplex,
    nmse,
    with_bias,
)


def synthetic(rng, T=400, n=12, k=3):
    X = rng.normal(size=(T, n))
    W = rng.normal(size=(n, k))
    b = rng.normal(size=k)
    return X, W, b, X @ W + b


def test_recovers_known_linear_map_exactly_without_noise(rng):
    X, W, b, Z = synthetic(rng)
    ro = LinearReadout(noise=0.0).fit(X, Z)
    np.testing.assert_allclose(ro.weights[1:], W, atol=1e-10)
    np.testing.assert_allclose(ro.bias, b, atol=1e-10)
    np.testing.assert_allclose(ro.predict(X), Z, atol=1e-10)
    assert np.all(mse(Z, ro.predict(X)) < 1e-20)


def test_pseudo_inverse_equals_lstsq(rng):
    X, _, _, Z = synthetic(rng, T=200, n=30)
    Z = Z + rng.normal(scale=0.1, size=Z.shape)          # not an exact fit
    ro = LinearReadout(noise=0.0).fit(X, Z)
    ref = np.linalg.lstsq(with_bias(X), Z, rcond=None)[0]
    np.testing.assert_allclose(ro.weights, ref, rtol=1e-9, atol=1e-11)
    # rank-deficient states: both give the minimum-norm solution
    Xd = np.hstack([X, X[:, :5]])
    ro = LinearReadout(noise=0.0).fit(Xd, Z)
    ref = np.linalg.lstsq(with_bias(Xd), Z, rcond=None)[0]
    np.testing.assert_allclose(ro.weights, ref, rtol=1e-8, atol=1e-10)


def test_ridge_tends_to_least_squares_and_shrinks(rng):
    X, _, _, Z = synthetic(rng)
    Z = Z + rng.normal(scale=0.1, size=Z.shape)
    ls = LinearReadout(noise=0.0).fit(X, Z).weights
    tiny = LinearReadout(ridge=1e-10, noise=0.0).fit(X, Z).weights
    np.testing.assert_allclose(tiny, ls, atol=1e-8)
    big = LinearReadout(ridge=1e3, noise=0.0).fit(X, Z).weights
    assert np.linalg.norm(big[1:]) < 0.5 * np.linalg.norm(ls[1:])


def test_noise_is_uniform_of_the_given_amplitude_and_reproducible(rng):
    X, _, _, Z = synthetic(rng)
    a = LinearReadout(noise=1e-3, rng=7)
    noise = a.noisy(np.zeros((2000, 5)))
    assert np.abs(noise).max() <= 1e-3
    assert np.std(noise) == pytest.approx(1e-3 / np.sqrt(3), rel=0.05)
    w1 = LinearReadout(noise=1e-3, rng=np.random.default_rng(5)).fit(X, Z).weights
    w2 = LinearReadout(noise=1e-3, rng=np.random.default_rng(5)).fit(X, Z).weights
    w3 = LinearReadout(noise=1e-3, rng=np.random.default_rng(6)).fit(X, Z).weights
    np.testing.assert_array_equal(w1, w2)
    assert not np.array_equal(w1, w3)
    # small noise barely moves an exact fit
    np.testing.assert_allclose(w1, LinearReadout(noise=0).fit(X, Z).weights, atol=1e-3)


def test_washout_discards_leading_rows(rng):
    X, W, _b, Z = synthetic(rng)
    Zbad = Z.copy()
    Zbad[:50] += 100.0                                    # a transient the fit must ignore
    ro = LinearReadout(noise=0.0, washout=50).fit(X, Zbad)
    np.testing.assert_allclose(ro.weights[1:], W, atol=1e-10)
    with pytest.raises(ValueError, match="washout"):
        LinearReadout(washout=len(X)).fit(X, Z)


def test_errors_and_combination():
    z = np.column_stack([np.sin(np.linspace(0, 6, 100)), np.linspace(-1, 1, 100)])
    out = z + np.array([0.1, 0.2])
    np.testing.assert_allclose(mse(z, out), [0.01, 0.04])
    assert combined_mse(z, out) == pytest.approx(np.hypot(0.01, 0.04))
    np.testing.assert_allclose(nmse(z, out), [0.01, 0.04] / np.var(z, axis=0))
    np.testing.assert_allclose(nmse(z, np.zeros_like(z) + z.mean(0)), [1.0, 1.0])
    with pytest.raises(ValueError, match="constant"):
        nmse(np.ones(10), np.zeros(10))
    with pytest.raises(ValueError, match="shape"):
        mse(z, out[:, :1])


def test_multiplex_stacks_delayed_states():
    s = np.arange(12.0).reshape(6, 2)
    m = multiplex(s, 2)
    assert m.shape == (6, 6)
    np.testing.assert_array_equal(m[3], [6, 7, 4, 5, 2, 3])
    np.testing.assert_array_equal(multiplex(s, 0), s)
    with pytest.raises(ValueError, match="tau"):
        multiplex(s, -1)


@pytest.mark.parametrize("kwargs, name", [({"ridge": -1.0}, "ridge"), ({"noise": -1e-3}, "noise"),
                                          ({"washout": 2.5}, "washout")])
def test_invalid_parameters_are_named(kwargs, name):
    with pytest.raises(ValueError, match=name):
        LinearReadout(**kwargs)


def test_predict_before_fit_and_wrong_width(rng):
    with pytest.raises(RuntimeError, match="fit"):
        LinearReadout().predict(np.zeros((3, 2)))
    X, _, _, Z = synthetic(rng)
    ro = LinearReadout(noise=0).fit(X, Z)
    with pytest.raises(ValueError, match="columns"):
        ro.predict(X[:, :3])


def test_washout_split_and_test_scores():
    import pytest

    from origami_mj.reservoir.readout import test_scores, washout_split

    tr, te = washout_split(1000, 0.01, washout=1.5, train=5.0)
    assert (tr.start, tr.stop, te.start, te.stop) == (150, 650, 650, 1000)
    tr, te = washout_split(1000, 0.01, washout=1.5, train=None)
    assert tr == slice(150, 1000) and te.stop == te.start
    with pytest.raises(ValueError, match="do not fit"):
        washout_split(100, 0.01, washout=0.5, train=1.0)
    z = np.arange(20.0).reshape(10, 2)
    m, nm, comb = test_scores(z, z + 0.1, slice(5, 10))
    assert np.allclose(m, 0.01) and np.isclose(comb, np.linalg.norm(m))
    m, nm, comb = test_scores(z, z, slice(10, 10))
    assert np.all(np.isnan(m)) and np.isnan(comb)
