"""origami-mj optimize: CMA-ES over reservoir designs, resumable, process and Ray backends.

Every run here is the smoke protocol (5x5 sheet, 30 s of training, 10 s closed loop) with
a population of 2, so a generation boundary falls inside a 3-evaluation run.
"""

import json
import math
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from origami_mj.cli import main
from origami_mj.optimize import load_evaluations, optimize
from origami_mj.optimize.encoding import base_vector, decode

RUN = dict(task="quadratic", smoke=True, popsize=2, seed=3, progress=False)


def _by_key(records):
    return {r["key"]: r for r in records}


@pytest.fixture(scope="module")
def straight(tmp_path_factory):
    """3 evaluations in one go (the reference the resumed and the Ray runs must equal)."""
    out = str(tmp_path_factory.mktemp("straight"))
    summary = optimize(budget=3, out=out, **RUN)
    return out, summary, load_evaluations(out)


def _same(a, b):
    assert set(_by_key(a)) == set(_by_key(b))
    for k, r in _by_key(a).items():
        s = _by_key(b)[k]
        assert r["x"] == s["x"] and r["design"] == s["design"]
        assert r["mse"] == s["mse"] and r["failed"] == s["failed"]


def test_decode_is_a_balanced_placement_in_range():
    x = np.random.default_rng(0).uniform(size=len(base_vector(5, 5)))
    d = decode(x, "quadratic", smoke=True)
    g0, g1 = d["feedback_creases"]
    assert len(g0) == len(g1) >= 1 and not set(g0) & set(g1)
    assert 1.0 <= d["a"] / d["b"] <= 3.0 and 30 <= d["sector_deg"] <= 75
    assert 0.005 <= d["crease_kb"] <= 0.5 and 1e-3 <= d["node_mass"] <= 50e-3
    # the base vector decodes to the text's base design
    b = decode(base_vector(9, 9), "quadratic")
    assert b["a"] / b["b"] == pytest.approx(1.6) and b["fold_deg"] == pytest.approx(60)
    assert b["crease_kb"] == pytest.approx(0.2525) and b["node_mass"] == pytest.approx(0.01)
    assert b["sensors"] == "all" and len(b["feedback_creases"][0]) > 1
    m = decode(x, "modulation", smoke=True)
    assert m["input_creases"] and not set(m["input_creases"]) & set(sum(m["feedback_creases"], []))
    with pytest.raises(ValueError, match="x has shape"):
        decode(x[:-1], "quadratic", smoke=True)


def test_three_evaluations_score_the_closed_loop(straight):
    out, summary, recs = straight
    assert summary["evaluations"] == 3 and len(recs) == 3
    assert len({r["key"] for r in recs}) == 3
    assert len({json.dumps(r["x"]) for r in recs}) == 3  # CMA-ES sampled 3 designs
    assert [r["generation"] for r in sorted(recs, key=lambda r: r["key"])] == [0, 0, 1]
    for r in recs:
        if r["failed"]:
            assert r["fitness"] == 2.0
        else:  # the score is the closed-loop MSE; no design reproduces the cycle exactly
            assert 0 < r["mse"] < 100 and r["fitness"] == pytest.approx(math.log10(r["mse"]))
    assert summary["best_mse"] == min(r["mse"] for r in recs if not r["failed"])


def test_two_then_resume_to_three_equals_the_straight_run(straight, tmp_path):
    out = str(tmp_path / "run")
    first = optimize(budget=2, out=out, **RUN)
    assert first["evaluations"] == 2
    two = load_evaluations(out)
    again = optimize(budget=2, out=out, **RUN)  # nothing to do: nothing re-evaluated
    assert again["evaluations"] == 2 and load_evaluations(out) == two
    optimize(budget=3, out=out, **RUN)
    recs = load_evaluations(out)
    assert len(recs) == 3 and len({r["key"] for r in recs}) == 3
    assert recs[:2] == two  # the finished ones are kept, not repeated
    _same(recs, straight[2])  # the restored CMA-ES asked the same third design


@pytest.mark.slow
def test_ray_backend_equals_process_backend(straight, tmp_path):
    pytest.importorskip("ray", reason="the cluster extra; ./run test installs it")
    out = str(tmp_path / "ray")
    s = optimize(budget=3, out=out, workers=2, backend="ray", **RUN)
    assert s["evaluations"] == 3
    _same(load_evaluations(out), straight[2])
    out2 = str(tmp_path / "proc")
    optimize(budget=3, out=out2, workers=2, backend="process", **RUN)
    _same(load_evaluations(out2), straight[2])


def test_bad_input_is_a_clear_error(tmp_path, capsys):
    with pytest.raises(ValueError, match="task='walk' is invalid"):
        optimize(task="walk", budget=1, out=str(tmp_path))
    with pytest.raises(ValueError, match="budget=0 is invalid"):
        optimize(task="quadratic", budget=0, out=str(tmp_path))
    with pytest.raises(ValueError, match="backend='dask' is invalid"):
        optimize(task="quadratic", budget=1, out=str(tmp_path / "b"), backend="dask")
    assert not os.path.exists(tmp_path / "b")  # checked before anything is written
    with pytest.raises(ValueError, match="workers=0 is invalid"):
        optimize(task="quadratic", budget=1, out=str(tmp_path / "w"), workers=0)
    blocker = tmp_path / "file"
    blocker.write_text("x")
    with pytest.raises(NotADirectoryError):
        optimize(task="quadratic", budget=1, out=str(blocker / "run"), smoke=True)
    assert not os.path.exists(tmp_path / "evaluations.jsonl")  # no work was done
    for argv, msg in ((["--task", "walk", "--budget", "1"], "invalid choice: 'walk'"),
                      (["--task", "quadratic", "--budget", "0"], "'0' is invalid")):
        with pytest.raises(SystemExit) as e:
            main(["optimize", *argv, "--out", str(tmp_path)])
        assert e.value.code == 2 and msg in capsys.readouterr().err
    assert main(["optimize", "--task", "quadratic", "--budget", "1", "--smoke",
                 "--out", str(blocker / "run")]) == 1
    assert "a file stands where the output folder should be" in capsys.readouterr().err
    run = str(tmp_path / "other")
    optimize(budget=1, out=run, **RUN)
    with pytest.raises(ValueError, match="holds a run with seed=3"):
        optimize(budget=2, out=run, **{**RUN, "seed": 4})


def test_kill_mid_evaluation_loses_no_finished_evaluation(tmp_path):
    out = str(tmp_path / "killed")
    cmd = [sys.executable, "-m", "origami_mj.cli", "optimize", "--task", "quadratic",
           "--smoke", "--popsize", "2", "--seed", "3", "--budget", "50", "--no-progress",
           "--out", out]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    log = os.path.join(out, "evaluations.jsonl")
    deadline = time.monotonic() + 300
    try:
        while time.monotonic() < deadline and proc.poll() is None:
            if os.path.exists(log) and open(log).read().count("\n") >= 2:
                break
            time.sleep(0.05)
    finally:
        proc.send_signal(signal.SIGKILL)  # mid-evaluation: the third is in flight
        proc.wait()
    kept = load_evaluations(out)
    assert len(kept) >= 2
    lines = open(log).read().splitlines()
    assert len(lines) == len(kept) and all(json.loads(x)["key"] for x in lines)
    n = len(kept)
    optimize(budget=n + 1, out=out, **RUN)
    recs = load_evaluations(out)
    assert len(recs) == n + 1 and recs[:n] == kept
    assert len({r["key"] for r in recs}) == n + 1



def test_best_so_far_curve_and_report(straight):
    from origami_mj.optimize.plots import best_so_far

    out, summary, recs = straight
    curve = best_so_far(recs)
    ok = np.isfinite(curve)
    assert np.all(np.diff(curve[ok]) <= 0) and curve[-1] == summary["best_mse"]
    sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "examples"))
    from optimize_report import main as report_main

    rep = report_main(["--run", out, "--check-seconds", "40", "--noise-seeds", "1"])
    assert os.path.getsize(rep["figure"]) > 1000 and rep["best_mse"] == summary["best_mse"]
    fr = rep["robustness"]["from_rest"]
    assert fr["seconds"] == pytest.approx(40.0) and isinstance(fr["recovered"], bool)
    assert "survived" in rep["robustness"]["failure"]
    ns = rep["noise_seeds"]  # another noise draw gives another (positive) closed-loop MSE
    assert ns["seeds"] == [4] and ns["optimized"][0] != summary["best_mse"]
