"""Design-study tasks and levers: the 10 s closed-loop MSE window, the modulation task,
the optional readout / integrator fields (and that they leave older designs' keys alone)."""

import numpy as np
import pytest

from origami_mj.reservoir import studies
from origami_mj.reservoir.studies import design_key, evaluate_design, make_designs

# 5x5 sheets, seconds of simulated time: ~1 s per design
TINY = {"rows": 5, "cols": 5, "train_seconds": 20.0, "washout": 3.0, "train": 14.0}


def test_the_mse_is_over_the_first_10_s_of_closed_loop_only():
    (short,) = make_designs("feedback", 1, task="vanderpol", closed_seconds=10.0, **TINY)
    (long_,) = make_designs("feedback", 1, task="vanderpol", closed_seconds=16.0, **TINY)
    a, b = evaluate_design(short), evaluate_design(long_)
    assert not a["failed"] and not b["failed"]
    assert a["mse_seconds"] == b["mse_seconds"] == 10.0
    # the same deterministic loop: 6 more seconds of it do not enter Eq. 5.17's window
    # (the adaptive ODE reference over a longer span differs in the last digits only)
    assert a["mse"] == pytest.approx(b["mse"], rel=1e-9)
    assert a["mse_per_output"] == pytest.approx(b["mse_per_output"], rel=1e-9)


def test_modulation_is_a_study_task_with_c2s_training_and_input_creases():
    (d,) = make_designs("feedback", 1, task="modulation")
    assert (d["train_seconds"], d["washout"], d["train"]) == (500.0, 30.0, None)  # C.2
    (q,) = make_designs("feedback", 1, task="quadratic", closed_seconds=10.0, **TINY)
    (m,) = make_designs("feedback", 1, task="modulation", closed_seconds=10.0, **TINY)
    rq, rm = evaluate_design(q), evaluate_design(m)
    assert rm["error"] is None and not rm["failed"], rm
    nfold = len(studies._build(m)[0].groups["fold"])
    assert rm["input_creases"] == int(np.ceil(0.15 * nfold)) > 0 and "input_creases" not in rq
    assert rm["mse_seconds"] == 10.0 and np.isfinite(rm["mse"]) and rm["mse"] > 0
    # the input creases and epsilon(t) make it another task than the plain limit cycle
    assert rm["mse"] != rq["mse"]
    assert studies.summarize([rm])["feedback"]["mse_median"] == rm["mse"]
    with pytest.raises(ValueError, match="task"):
        make_designs("feedback", 1, task="juggling")


def test_optional_fields_change_the_result_and_only_then_the_key():
    base = make_designs("feedback", 2, **TINY)
    same = make_designs("feedback", 2, ridge=0.0, noise=1e-3, preset="fast",
                        sample_period=0.01, **TINY)
    assert [design_key(d) for d in base] == [design_key(d) for d in same]
    assert "ridge" not in same[0] and "preset" not in same[0]
    (ridge,) = make_designs("feedback", 1, ridge=1e-1, **TINY)
    (quiet,) = make_designs("feedback", 1, noise=0.0, **TINY)
    (rk4,) = make_designs("feedback", 1, preset="balanced", timestep=0.005, **TINY)
    assert ridge["ridge"] == 1e-1 and quiet["noise"] == 0.0 and rk4["preset"] == "balanced"
    r0, r1, r2, r3 = (evaluate_design(d) for d in (base[0], ridge, quiet, rk4))
    assert all(r["error"] is None for r in (r0, r1, r2, r3))
    assert len({design_key(d) for d in (base[0], ridge, quiet, rk4)}) == 4
    # each lever reaches the readout / the integrator: the training fit moves
    nm = [tuple(r["train_nmse"]) for r in (r0, r1, r2, r3)]
    assert len(set(nm)) == 4
    # a heavy ridge fits the training data worse than the pseudo-inverse
    assert sum(r1["train_nmse"]) > sum(r0["train_nmse"])
