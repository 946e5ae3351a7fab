"""``origami-mj robot crawler|quadruped --json``: the numbers the issue asks for."""

import json

import numpy as np
import pytest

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


@pytest.mark.slow
def test_quadruped_json_with_switch_and_push(capsys):
    # the text's design (appendix material, 1 ms steps): cheap enough for a switch + push
    out = _run(capsys, "quadruped", "--design", "text", "--gait", "walk", "--train-seconds",
               "30", "--seconds", "22", "--switch-to", "trot", "--push", "0.005")
    assert out["gait"] == "walk" and len(out["phase_lags"]) == 3
    assert out["switched_to"]["gait"] == "trot" and "mse_phase_aligned" in out["switched_to"]
    assert out["push"]["impulse"] == 0.005 and abs(out["push"]["lateral_shift"]) > 0
    assert out["wall_seconds"] > 0


@pytest.mark.slow
def test_quadruped_walking_json_keys(capsys):
    out = _run(capsys, "quadruped", "--gait", "trot", "--train-seconds", "6", "--seconds", "5")
    assert out["design"] == "walking" and out["friction"] == 0.4
    assert out["closed_seconds"] == 5.0
    assert 0.03 < out["body_length"] < 0.04  # 34 mm along the travel axis
    assert np.isclose(out["speed_body_lengths_per_s"], out["mean_speed"] / out["body_length"])
    assert isinstance(out["heading_change_deg"], float)
    assert len(out["mse_windows"]) == 1 and out["mse_windows"][0]["stop"] == pytest.approx(5.0)
    assert out["body_min_height"] > 0 and not out["body_touched_ground"]


def test_bad_gait_is_a_clean_error(capsys):
    import pytest

    with pytest.raises(SystemExit):
        main(["robot", "quadruped", "--gait", "gallop"])
    with pytest.raises(SystemExit):
        main(["robot", "quadruped", "--switch-to", "walk", "gallop"])


def test_bad_seconds_and_friction_name_the_option(capsys):
    for argv, name in ((["--seconds", "-1"], "seconds"), (["--seconds", "nan"], "seconds"),
                       (["--train-seconds", "0"], "train-seconds"),
                       (["--friction", "-0.1"], "friction"), (["--friction", "inf"], "friction")):
        try:
            code = main(["robot", "quadruped", *argv])
        except SystemExit as exc:  # argparse's own check
            code = exc.code
        assert code == 2, argv
        assert name in capsys.readouterr().err, argv


def test_crawl_kresling_json(capsys):
    assert main(["crawl", "kresling", "--cycles", "1", "--period", "4", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert len(out["gait_lengths"]) == 1 and out["gait_lengths"][0] > 0.02
    assert out["jumps"] and all({"time", "total_length"} <= set(j) for j in out["jumps"])
    assert out["anchor_switches"] and "time" in out["anchor_switches"][0]
    assert out["wall_seconds"] > 0 and out["mean_speed"] > 0


def test_crawler_turn_json_keys(capsys):
    out = _run(capsys, "crawler", "--train-seconds", "20", "--seconds", "6", "--turn", "none")
    for key in ("heading_change_deg", "body_length", "speed_body_lengths_per_s",
                "mse_windows", "mse", "displacement", "phase_lags"):
        assert key in out
    # the resting body is 74 mm long along its travel (9 rows of the appendix's cell)
    assert 0.06 < out["body_length"] < 0.09
    assert np.isclose(out["speed_body_lengths_per_s"] * out["body_length"], out["path_speed"])
    # a 6 s run is one window of 6 s
    assert len(out["mse_windows"]) == 1 and np.isclose(out["mse_windows"][0]["stop"], 6.0)


@pytest.mark.parametrize("argv, name", [
    (["--turn", "up"], "--turn"), (["--seconds", "nan"], "--seconds"),
    (["--seconds", "0"], "--seconds"), (["--seconds", "-3"], "--seconds"),
    (["--train-seconds", "inf"], "--train-seconds"), (["--friction", "-0.1"], "--friction"),
    (["--friction", "nan"], "--friction"),
])
def test_crawler_bad_arguments_are_argparse_errors(capsys, argv, name):
    with pytest.raises(SystemExit) as exc:
        main(["robot", "crawler", *argv])
    assert exc.value.code == 2
    assert name in capsys.readouterr().err
