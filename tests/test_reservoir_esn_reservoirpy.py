"""The ReservoirPy ESN baseline under the origami's protocol, and its CMA-ES search."""

import numpy as np
import pytest

pytest.importorskip("reservoirpy")
pytest.importorskip("cma")

from origami_mj.reservoir.esn import EchoStateNetwork  # noqa: E402
from origami_mj.reservoir.esn_reservoirpy import ReservoirPyESN, rpy_pattern  # noqa: E402
from origami_mj.reservoir.esn_search import decode, encode, load_evaluations, tune  # noqa: E402
from origami_mj.reservoir.tasks import (  # noqa: E402
    modulation_epsilon,
    pattern_target,
    quadratic_limit_cycle,
    sample_times,
)

SHORT = dict(train_seconds=30.0, washout=5.0, train=20.0, closed_seconds=5.0,
             mse_seconds=5.0, n_reservoir=20)


def _pair(n_inputs, seed):
    """A ReservoirPy ESN and the numpy ESN given the very weights ReservoirPy drew."""
    r = ReservoirPyESN(30, n_inputs=n_inputs, n_feedback=2, seed=seed, noise=0.0, ridge=1e-3,
                       leak_rate=0.2)
    w = r.weights()
    e = EchoStateNetwork(30, n_inputs=n_inputs, n_feedback=2, seed=0, noise=0.0, ridge=1e-3,
                         leak_rate=0.2)
    e.W, e.W_in, e.W_fb, e.b = w["W"], w["W_in"], w["W_fb"], w["b"]
    return r, e


def test_same_weights_give_the_numpy_esns_states_predictions_and_closed_loop():
    z = pattern_target("vanderpol", sample_times(30.0))
    r, e = _pair(0, seed=1)
    assert np.count_nonzero(r.weights()["W"]) < 0.2 * 30 * 30  # ReservoirPy's sparse W
    tr, fit = e.train(z, washout=2.0, train=20.0), r.train(z, washout=2.0, train=20.0)
    np.testing.assert_allclose(fit["states"], tr.states, rtol=0, atol=1e-12)
    np.testing.assert_allclose(fit["outputs"], tr.outputs, rtol=0, atol=1e-9)
    np.testing.assert_allclose(r.closed_loop(5.0), e.closed_loop(5.0).outputs, rtol=0, atol=1e-9)


def test_same_weights_with_an_input_match_the_numpy_esn_in_the_closed_loop():
    t = sample_times(30.0)
    z = quadratic_limit_cycle(t, epsilon=modulation_epsilon)

    def u(tt):
        return 0.5 * modulation_epsilon(tt)

    r, e = _pair(1, seed=2)
    e.train(z, inputs=u, washout=2.0, train=20.0)
    r.train(z, inputs=u, washout=2.0, train=20.0)
    later = lambda tt: u(tt + 30.0)  # noqa: E731
    np.testing.assert_allclose(r.closed_loop(5.0, inputs=later),
                               e.closed_loop(5.0, inputs=later).outputs, rtol=0, atol=1e-9)


def test_the_untuned_reservoirpy_esn_generates_the_quadratic_cycle_in_closed_loop():
    out = rpy_pattern("quadratic", n_reservoir=60, seed=0, closed_seconds=10.0)
    assert out["diverged"] is None
    # the cycle's amplitude is ~1.5 (variance ~0.5): an MSE 1e4 below it is the cycle
    assert out["mse"] < 1e-4
    assert out["mse_test_teacher_forced"] < 1e-5


def test_rpy_pattern_is_deterministic_for_a_seed_and_differs_between_seeds():
    a, b = rpy_pattern("lissajous", seed=3, **SHORT), rpy_pattern("lissajous", seed=3, **SHORT)
    c = rpy_pattern("lissajous", seed=4, **SHORT)
    assert a["mse"] == b["mse"] and a["mse"] != c["mse"]


def test_a_tiny_search_is_deterministic_and_resumes_without_repeating(tmp_path):
    path = str(tmp_path / "search.jsonl")
    first = tune("vanderpol", 3, path=path, search_seed=1, **SHORT)
    assert first["evaluations"] == 3 and len(load_evaluations(path)) == 3
    resumed = tune("vanderpol", 5, path=path, search_seed=1, **SHORT)
    recs = load_evaluations(path)
    assert [r["index"] for r in recs] == [0, 1, 2, 3, 4]  # 2 new, none repeated
    fresh = tune("vanderpol", 5, search_seed=1, **SHORT)
    assert [r["objective"] for r in resumed["records"]] == \
        [r["objective"] for r in fresh["records"]]
    assert resumed["best"]["objective"] == min(r["objective"] for r in recs)
    other = tune("vanderpol", 2, search_seed=2, **SHORT)
    assert other["records"][0]["x"] != fresh["records"][0]["x"]
    with pytest.raises(ValueError, match="does not match"):
        tune("vanderpol", 4, path=path, search_seed=2, **SHORT)


def test_parallel_workers_give_the_same_search():
    one = tune("quadratic", 4, search_seed=3, **SHORT)
    two = tune("quadratic", 4, search_seed=3, workers=2, **SHORT)
    assert [r["objective"] for r in one["records"]] == [r["objective"] for r in two["records"]]


def test_a_several_seed_search_scores_the_median_over_the_weight_seeds():
    import math

    from origami_mj.reservoir.esn_search import decode, evaluate

    rec = tune("lissajous", 1, esn_seed=7, n_seeds=3, **SHORT)["records"][0]
    params = decode(rec["x"], "lissajous")
    objs = [evaluate("lissajous", params, 7 + j, **SHORT)["objective"] for j in range(3)]
    assert rec["objective"] == float(np.median(objs))
    assert [math.log10(m) for m in rec["mse_per_seed"]] == pytest.approx(objs)


def test_the_search_space_round_trips_and_starts_at_the_hand_picked_settings():
    from origami_mj.reservoir.esn_reservoirpy import UNTUNED

    for task, key in (("quadratic", "bias_scaling"), ("modulation", "input_scaling")):
        p = decode(encode(UNTUNED, task), task)
        assert p[key] == pytest.approx(UNTUNED[key])
        assert p["spectral_radius"] == pytest.approx(0.9) and p["ridge"] == pytest.approx(1e-8)


@pytest.mark.parametrize("kwargs, name", [({"leak_rate": 0.0}, "leak_rate"),
                                          ({"spectral_radius": -1.0}, "spectral_radius"),
                                          ({"ridge": -1.0}, "ridge"),
                                          ({"n_inputs": 0, "n_feedback": 0}, "n_feedback"),
                                          ({"rc_connectivity": 1.5}, "rc_connectivity")])
def test_invalid_settings_are_named(kwargs, name):
    with pytest.raises(ValueError, match=name):
        ReservoirPyESN(10, **{"n_inputs": 0, "n_feedback": 2, **kwargs})


def test_bad_task_budget_and_untrained_closed_loop_are_refused():
    with pytest.raises(ValueError, match="task"):
        rpy_pattern("narma", **SHORT)
    with pytest.raises(ValueError, match="budget"):
        tune("quadratic", 0)
    with pytest.raises(RuntimeError, match="not trained"):
        ReservoirPyESN(10).closed_loop(1.0)
