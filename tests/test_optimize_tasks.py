"""origami-mj optimize: the robust objective, random search and the robot speed tasks.

Small settings only: the reservoir runs use the smoke protocol (5x5 sheet, 30 s of
training), the crawler's 10 s of training and 4 s of closed loop.
"""

import json
import math
import os
import sys

import numpy as np
import pytest

from origami_mj.cli import main
from origami_mj.optimize import load_evaluations, optimize
from origami_mj.optimize.encoding import base_vector, decode
from origami_mj.optimize.objective import ROBUST_PENALTY, evaluate

# short enough for CI, long enough for three windows of five quadratic periods (22 s)
ROBUST = {"rest_seconds": 70.0, "failure_after": 20.0}


def _smoke_design(draw):
    return decode(np.random.default_rng(draw).uniform(size=len(base_vector(5, 5))),
                  "quadratic", smoke=True)


@pytest.mark.slow
def test_robust_objective_penalises_a_design_that_does_not_recover_from_rest():
    d = _smoke_design(4)  # a 5x5 design that holds the cycle after training, not from rest
    plain = evaluate(d, 3)
    rob = evaluate(d, 3, robust=ROBUST)
    assert rob["mse"] == plain["mse"] and 0 < rob["mse"] < 0.1  # the same scored loop
    fr = rob["robust"]["from_rest"]
    # started from total rest, the sheet stays at rest: no oscillation to feed back
    assert not fr["recovered"] and max(fr["amplitude_ratio_last"]) < 1e-3
    assert rob["rejected"] and not plain.get("rejected")
    assert plain["fitness"] == pytest.approx(math.log10(plain["mse"]))
    assert rob["fitness"] == pytest.approx(math.log10(rob["mse"]) + ROBUST_PENALTY)
    good = evaluate(_smoke_design(8), 3, robust=ROBUST)  # one that does recover
    assert not good["rejected"] and good["robust"]["from_rest"]["recovered"]
    assert good["robust"]["failure"]["survived"]
    assert np.allclose(good["robust"]["from_rest"]["amplitude_ratio_last"], 1.0, atol=0.2)
    assert good["fitness"] == pytest.approx(math.log10(good["mse"]))


@pytest.mark.slow
def test_robust_run_resumes_and_refuses_another_objective(tmp_path):
    run = dict(task="quadratic", smoke=True, popsize=2, seed=3, progress=False)
    out = str(tmp_path / "robust")
    s = optimize(budget=2, out=out, robust=ROBUST, **run)
    assert s["objective"]["robust"]["rest_seconds"] == 70.0
    two = load_evaluations(out)
    optimize(budget=3, out=out, robust=ROBUST, **run)
    recs = load_evaluations(out)
    assert len(recs) == 3 and recs[:2] == two and len({r["key"] for r in recs}) == 3
    assert all("robust" in r for r in recs if not r["failed"])
    best = [r for r in recs if not r["failed"] and not r["rejected"]]
    s = optimize(budget=3, out=out, robust=ROBUST, **run)
    assert s["best_mse"] == (min(r["mse"] for r in best) if best else None)
    with pytest.raises(ValueError, match="holds a run with objective="):
        optimize(budget=4, out=out, **run)  # plain MSE on a robust run
    plain = str(tmp_path / "plain")
    optimize(budget=1, out=plain, **run)
    with pytest.raises(ValueError, match="holds a run with objective="):
        optimize(budget=2, out=plain, robust=ROBUST, **run)
    with pytest.raises(ValueError, match="rest_seconds"):
        optimize(budget=2, out=str(tmp_path / "bad"), robust={"rest_seconds": -1.0}, **run)
    with pytest.raises(ValueError, match="task='modulation' is invalid with robust"):
        optimize(budget=2, out=str(tmp_path / "bad"), robust={}, task="modulation",
                 **{k: v for k, v in run.items() if k != "task"})


@pytest.mark.slow
def test_random_search_draws_uniform_designs_and_resumes(tmp_path):
    run = dict(task="quadratic", smoke=True, popsize=2, seed=5, progress=False,
               search="random")
    out = str(tmp_path / "random")
    optimize(budget=3, out=out, **run)
    recs = load_evaluations(out)
    xs = np.array([r["x"] for r in recs])
    want = np.random.default_rng(5).uniform(size=(4, xs.shape[1]))[:3]
    assert np.array_equal(xs, want)  # the seeded Generator's draws, in order
    with open(f"{out}/config.json") as f:
        assert json.load(f)["optimizer"].startswith("random search")
    with pytest.raises(ValueError, match="holds a run with search='random'"):
        optimize(budget=4, out=out, **{**run, "search": "cma"})


def test_crawler_gait_is_kept_within_the_actuator_limit():
    from origami_mj.robots.miura_crawler import design_task as crawler

    base = crawler.decode(crawler.base_vector())
    robot, rate, limit = crawler.build(base)
    assert robot.frequency == 0.5 and rate == pytest.approx(limit / 2)  # the env's 2x
    x = crawler.base_vector()
    names = [g[0] for g in crawler.GENES]
    x[names.index("amplitude")] = x[names.index("frequency")] = 1.0  # A = 2 at 1 Hz
    fast = crawler.decode(x)
    robot, rate, limit = crawler.build(fast)
    assert fast["frequency_requested"] == pytest.approx(1.0)
    # the requested gait folds faster than the actuator can: its frequency is lowered
    assert robot.frequency < 1.0 and rate == pytest.approx(limit, rel=1e-6)
    assert robot.amplitude == pytest.approx(2.0)
    t = np.arange(0.0, 2.0 / robot.frequency, robot.sample_period)
    assert np.abs(robot.targets(t)).max() == pytest.approx(2.0, rel=1e-3)  # the teacher's A


def test_crawler_speed_task_scores_the_closed_loop_speed(tmp_path, capsys):
    out = str(tmp_path / "crawler")
    assert main(["optimize", "--task", "crawler-speed", "--smoke", "--budget", "2",
                 "--popsize", "2", "--no-progress", "--out", out, "--json"]) == 0
    s = json.loads(capsys.readouterr().out)
    recs = load_evaluations(out)
    assert s["task"] == "crawler-speed" and s["evaluations"] == 2 and "best_mse" not in s
    for r in recs:
        assert r["design"]["closed_seconds"] == 4.0
        if not r["failed"]:  # a crawl of a few mm/s, under the unphysical-speed flag
            assert abs(r["speed"]) < 0.05 and r["max_com_speed"] < r["unphysical_speed_flag"]
            assert r["fitness"] == pytest.approx(-1e3 * r["speed"])
            assert r["closed_loop_fold_rate"] <= r["max_fold_rate"]
    ok = [r for r in recs if not r["failed"]]
    assert s["best_speed"] == (max(r["speed"] for r in ok) if ok else None)
    with pytest.raises(ValueError, match="robust"):
        optimize(task="crawler-speed", budget=1, out=out, smoke=True, robust={})
    rand = str(tmp_path / "crawler_random")
    optimize(task="crawler-speed", budget=2, out=rand, smoke=True, popsize=2,
             search="random", progress=False)
    sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "examples"))
    from optimize_report import main as report_main

    rep = report_main(["--run", out, "--random-run", rand, "--noise-seeds", "1"])
    assert os.path.getsize(rep["figure"]) > 1000 and rep["best_speed"] == s["best_speed"]
    assert rep["random"]["same_budget"] == 2
    if s["best_speed"] is not None:  # the base design rescored under seed 1
        assert rep["other_seeds"]["seeds"] == [1]
        assert len(rep["other_seeds"]["base_design_speed"]) == 1


@pytest.mark.slow
def test_quadruped_speed_task_walks_the_base_trot(tmp_path):
    from origami_mj.robots.quadruped import design_task as quadruped

    base = quadruped.decode(quadruped.base_vector(), smoke=True)
    assert base["frequency_requested"] == pytest.approx(1.5)
    assert base["fold_angle"] == pytest.approx(0.8 * math.pi)
    robot, rate, limit = quadruped.build(base)
    assert rate == pytest.approx(limit / 2)  # the base gait: half the env's limit
    s = optimize(task="quadruped-speed", budget=1, out=str(tmp_path / "q"), smoke=True,
                 popsize=2, progress=False)
    (r,) = load_evaluations(str(tmp_path / "q"))
    assert s["evaluations"] == 1 and r["design"]["train_seconds"] == 1.0
    if not r["failed"]:  # 1.5 s of closed loop: the feet move the body a few mm at most
        assert abs(r["displacement"]) < 0.01 and s["best_speed"] == r["speed"]
        assert not r["body_touched_ground"]
