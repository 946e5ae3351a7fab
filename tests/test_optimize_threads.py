"""--backend threads: a generation's designs in one process, their teacher forcing stepped
together through one ``mujoco.rollout`` over their models (origami_mj.optimize.shared_teacher_forcing).

The records must be the process backend's to the last bit (same chunks from the same
states); only ``wall_seconds`` differs. Smoke protocol (5x5 sheet, 30 s of training).
"""

import numpy as np
import pytest

from origami_mj.cli import main
from origami_mj.optimize import load_evaluations, optimize
from origami_mj.optimize.shared_teacher_forcing import evaluate_batch
from origami_mj.optimize.tasks import task_api

RUN = dict(task="quadratic", smoke=True, popsize=3, seed=4, progress=False)


def _strip(rec):
    return {k: v for k, v in rec.items() if k != "wall_seconds"}


def _designs():
    """Three smoke designs: one diverges in the teacher forcing (a DivergenceError thrown
    into its generator), one in the closed loop, one trains; sensor sets differ (two
    size signatures in one batch)."""
    api = task_api("quadratic", smoke=True)
    out = []
    for s, stiff in ((9, True), (0, True), (2, False)):
        d = api.decode(np.random.default_rng(s).uniform(size=api.dim))
        out.append(dict(d, node_mass=1e-3, crease_kb=0.5) if stiff else d)
    return api, out


@pytest.mark.slow
def test_batched_evaluation_equals_one_at_a_time_to_the_bit():
    api, designs = _designs()
    alone = [api.evaluate(d, 7) for d in designs]
    assert alone[0]["error"].startswith("DivergenceError") and alone[0]["failed"]
    assert alone[1]["diverged"] and alone[1]["mse"] is None
    assert alone[2]["mse"] > 0 and not alone[2]["failed"]
    assert len({d["sensors"] for d in designs}) == 2
    for nthread in (1, 2):
        got = dict(evaluate_batch(api.evaluate_steps, [(d, 7) for d in designs], nthread))
        assert sorted(got) == [0, 1, 2]
        for i, rec in enumerate(alone):
            assert _strip(got[i]) == _strip(rec), (nthread, i)


@pytest.fixture(scope="module")
def process_run(tmp_path_factory):
    out = str(tmp_path_factory.mktemp("process"))
    optimize(budget=4, out=out, workers=2, backend="process", **RUN)
    return {r["key"]: _strip(r) for r in load_evaluations(out)}


@pytest.mark.parametrize("processes", [1, 2])
@pytest.mark.slow
def test_threads_backend_equals_process_backend(process_run, tmp_path, processes):
    out = str(tmp_path / "threads")
    s = optimize(budget=4, out=out, workers=2, backend="threads", processes=processes, **RUN)
    assert s["evaluations"] == 4
    recs = load_evaluations(out)
    assert {r["key"]: _strip(r) for r in recs} == process_run  # generation 1 was told the same


@pytest.mark.slow
def test_threads_backend_resumes(process_run, tmp_path):
    out = str(tmp_path / "resume")
    assert optimize(budget=2, out=out, workers=2, backend="threads", **RUN)["evaluations"] == 2
    two = load_evaluations(out)
    optimize(budget=3, out=out, workers=2, backend="threads", **RUN)
    recs = load_evaluations(out)
    assert len(recs) == 3 and len({r["key"] for r in recs}) == 3 and recs[:2] == two
    assert all(_strip(r) == process_run[r["key"]] for r in recs)


def test_bad_threads_options_are_clear_errors(tmp_path):
    with pytest.raises(ValueError, match="processes=0 is invalid"):
        optimize(budget=1, out=str(tmp_path / "a"), backend="threads", processes=0, **RUN)
    with pytest.raises(ValueError, match="processes=2 is invalid with backend='process'"):
        optimize(budget=1, out=str(tmp_path / "b"), backend="process", processes=2, **RUN)
    with pytest.raises(ValueError, match="backend='threads' is invalid with "
                                         "task='crawler-speed'"):
        optimize(task="crawler-speed", budget=1, out=str(tmp_path / "c"), backend="threads")
    with pytest.raises(ValueError, match="workers=0 is invalid"):
        optimize(budget=1, out=str(tmp_path / "d"), backend="threads", workers=0, **RUN)
    with pytest.raises(ValueError, match="nthread=0 is invalid"):
        list(evaluate_batch(None, [], 0))
    for name in "abcd":
        assert not (tmp_path / name).exists()  # checked before anything is written
    with pytest.raises(SystemExit):
        main(["optimize", "--task", "quadratic", "--budget", "1", "--backend", "threads",
              "--processes", "0", "--out", str(tmp_path / "e")])
