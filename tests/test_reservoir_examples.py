"""The reservoir example scripts run end to end in --smoke mode and write their outputs."""

import importlib.util
import json
import os

import pytest

HERE = os.path.join(os.path.dirname(__file__), "..", "examples")


def load(name):
    spec = importlib.util.spec_from_file_location(name, os.path.join(HERE, f"{name}.py"))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_emulation_example_smoke(tmp_path, capsys):
    summary = load("reservoir_emulation").main(["--smoke", "--json", "--out", str(tmp_path)])
    printed = json.loads(capsys.readouterr().out)
    assert printed["emulation"]["results"].keys() == {"tau=0", "tau=20"}
    for res in summary["emulation"]["results"].values():
        for name in ("2nd_order", "10th_order", "volterra"):
            assert 0 < res[name]["nmse_test"] < 1.0
    v = printed["vanderpol"]
    assert (v["mse"] is None) == (v["diverged"] is not None)
    for f in ("emulation.png", "vanderpol.png", "summary.json"):
        assert os.path.getsize(tmp_path / f) > 1000


def test_pattern_generation_example_smoke(tmp_path):
    mod = load("reservoir_pattern_generation")
    summary = mod.main(["--smoke", "--tasks", "vanderpol", "lissajous", "--json",
                        "--out", str(tmp_path)])
    for task in ("vanderpol", "lissajous"):
        entry = summary["tasks"][task]
        assert len(entry["designs"]) == 1
        assert entry["dissertation_best_mse"] == mod.DISSERTATION_MSE[task]
        if entry["best_mse"] is not None:
            assert os.path.getsize(tmp_path / f"{task}.png") > 1000
    assert (tmp_path / "pattern_summary.json").exists()


def test_pattern_task_names_are_checked():
    from origami_mj.reservoir.tasks import pattern_target

    with pytest.raises(ValueError, match="name"):
        pattern_target("duffing", [0.0, 1.0])


def test_reservoir_cli_reports_closed_loop_mse_as_json():
    import json
    import subprocess
    import sys

    out = subprocess.run([sys.executable, "-m", "origami_mj.cli", "reservoir", "--task", "vanderpol",
                          "--rows", "5", "--cols", "5", "--train-seconds", "70",
                          "--closed-seconds", "10", "--json"],
                         capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    res = json.loads(out.stdout)
    assert res["task"] == "vanderpol" and "train" in res
    assert ("mse" in res and res["mse"] >= 0) or "diverged" in res


@pytest.mark.slow
def test_demo_van_der_pol_closed_loop_meets_the_dissertation(tmp_path):
    # the demo's design (the best of the 72-design study) at full size: the closed loop
    # beats the text's 2.03e-5 over the first 10 s and recovers the cycle from rest
    from origami_mj.demo import vanderpol_demo

    out = vanderpol_demo(str(tmp_path))
    assert out["diverged"] is None
    assert out["mse"] < out["dissertation_best_mse"] == 2.03e-5
    assert out["recovered"] is True
    assert os.path.getsize(out["phase_portrait"]) > 10000


@pytest.mark.parametrize("task", ["emulation", "modulation", "hybrid"])
@pytest.mark.slow
def test_reservoir_cli_runs_every_task(task):
    import subprocess
    import sys

    out = subprocess.run([sys.executable, "-m", "origami_mj.cli", "reservoir", "--task", task,
                          "--rows", "5", "--cols", "5", "--train-seconds", "60",
                          "--closed-seconds", "10", "--json"],
                         capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    res = json.loads(out.stdout)
    assert res["task"] == task and res["wall_seconds"] > 0 and "recovered" in res
    if task == "emulation":
        assert set(res["mse"]) == {"2nd_order", "10th_order", "volterra"}
        assert all(v > 0 for v in res["mse"].values()) and res["recovered"] is None
    else:
        assert (res["mse"] is None) == (res["diverged"] is not None)
        assert isinstance(res["recovered"], bool)
        assert len(res["rest_envelope_ratio"]) == 2
    if task == "hybrid":
        assert res["sensed_input"]["mse_closed_loop"] >= 0
