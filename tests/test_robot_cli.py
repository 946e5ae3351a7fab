"""``origami-mj robot crawler|quadruped --json``: the numbers the issue asks for."""

import json

import numpy as np

from origami_mj.cli import main


def _run(capsys, *argv):
    assert main(["robot", *argv, "--json"]) == 0
    return json.loads(capsys.readouterr().out)


def test_crawler_json(capsys):
    out = _run(capsys, "crawler", "--train-seconds", "30", "--seconds", "5")
    for key in ("mse", "displacement", "mean_speed", "phase_lags", "wall_seconds"):
        assert key in out
    assert len(out["phase_lags"]) == 3 and out["displacement"] > 0
    assert np.isclose(out["mean_speed"], out["displacement"] / 5.0)


def test_quadruped_json_with_switch_and_push(capsys):
    out = _run(capsys, "quadruped", "--gait", "walk", "--train-seconds", "30", "--seconds", "22",
               "--switch-to", "trot", "--push", "0.005")
    assert out["gait"] == "walk" and len(out["phase_lags"]) == 3
    assert out["switched_to"]["gait"] == "trot" and "mse_phase_aligned" in out["switched_to"]
    assert out["push"]["impulse"] == 0.005 and abs(out["push"]["lateral_shift"]) > 0
    assert out["wall_seconds"] > 0


def test_bad_gait_is_a_clean_error(capsys):
    import pytest

    with pytest.raises(SystemExit):
        main(["robot", "quadruped", "--gait", "gallop"])


def test_crawl_kresling_json(capsys):
    assert main(["crawl", "kresling", "--cycles", "1", "--period", "4", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert len(out["gait_lengths"]) == 1 and out["gait_lengths"][0] > 0.02
    assert out["jumps"] and all({"time", "total_length"} <= set(j) for j in out["jumps"])
    assert out["anchor_switches"] and "time" in out["anchor_switches"][0]
    assert out["wall_seconds"] > 0 and out["mean_speed"] > 0
