"""The CLI package: an option that does not apply is an error, reports are strict JSON."""

import json
import math

import numpy as np
import pytest

from origami_mj.cli import build_parser, main
from origami_mj.cli.common import report
from origami_mj.json_safe import json_safe, json_text


def _exit_code(argv) -> int:
    try:
        return main(argv)
    except SystemExit as exc:  # argparse's own refusal
        return exc.code


@pytest.mark.parametrize("argv,flag", [
    (["robot", "kresling-crawler", "--camera", "iso"], "--camera"),
    (["robot", "compliant-crawler", "--gait", "trot"], "--gait"),
    (["robot", "crawler", "--gait", "trot"], "--gait"),
    (["robot", "quadruped", "--turn", "left"], "--turn"),
    (["robot", "manipulator", "--no-contact"], "--no-contact"),
    (["crawl", "kresling", "--direction", "backward"], "--direction"),
    (["crawl", "kresling", "--design", "bidirectional"], "--design"),
])
def test_an_option_that_does_not_apply_is_an_error(argv, flag, capsys):
    assert _exit_code(argv) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and flag in err


@pytest.mark.parametrize("flag", ["--cue-seconds", "--after-seconds", "--switch-settle"])
def test_the_switch_options_need_a_switch(flag, capsys):
    assert _exit_code(["robot", "manipulator", flag, "12"]) == 2
    err = capsys.readouterr().err
    assert flag in err and "--switch-path" in err


@pytest.mark.parametrize("argv,flag", [
    (["robot", "manipulator", "--switch-path", "figure8", "--cue-seconds", "nan"], "--cue-seconds"),
    (["robot", "manipulator", "--switch-path", "figure8", "--cue-seconds", "-5"], "--cue-seconds"),
    (["robot", "manipulator", "--switch-path", "figure8", "--cue-seconds", "inf"], "--cue-seconds"),
    (["robot", "manipulator", "--switch-path", "figure8", "--switch-settle", "-1"], "--switch-settle"),
    (["robot", "manipulator", "--size", "0"], "--size"),
    (["robot", "quadruped", "--push", "-1"], "--push"),
    (["crawl", "kresling", "--period", "nan"], "--period"),
    (["crawl", "compliant", "--cycles", "0"], "--cycles"),
    (["optimize", "--task", "quadratic", "--budget", "1", "--out", "x", "--robust",
      "--rest-seconds", "inf"], "--rest-seconds"),
])
def test_numeric_options_are_checked_and_blame_themselves(argv, flag, capsys):
    assert _exit_code(argv) == 2
    assert flag in capsys.readouterr().err


def test_every_robot_has_its_own_help():
    parser = build_parser()
    for name in ("kresling-crawler", "compliant-crawler", "crawler", "quadruped", "manipulator"):
        with pytest.raises(SystemExit) as exc:
            parser.parse_args(["robot", name, "--help"])
        assert exc.value.code == 0


def test_reports_are_strict_json(capsys):
    out = {"mse": math.nan, "speed": np.float64(math.inf), "lags": np.array([1.0, -math.inf]),
           "ok": np.bool_(True), "n": np.int64(3)}
    report(out, True)
    text = capsys.readouterr().out
    assert json.loads(text) == {"mse": None, "speed": None, "lags": [1.0, None], "ok": True,
                                "n": 3}
    assert "NaN" not in text and "Infinity" not in text
    assert json_safe((1.0, math.nan)) == [1.0, None]
    assert json_text({"a": -math.inf}) == '{"a": null}'


@pytest.mark.parametrize("argv,name", [
    (["render", "miura", "--seconds", "1e300", "--out", "x.mp4"], "--seconds"),
    (["demo", "--seconds", "1e300", "--no-video"], "seconds"),
    (["record", "origami_mj/KreslingCrawler-v0", "--seconds", "1e300", "--out", "x.mp4"],
     "seconds"),
    (["reservoir", "--task", "quadratic", "--train-seconds", "1e-6", "--rows", "3",
      "--cols", "3"], "train_seconds"),
    (["crawl", "compliant", "--period", "1e-3"], "cycle_period"),
])
def test_runs_too_long_or_too_short_are_refused_before_they_start(argv, name, capsys, tmp_path,
                                                                  monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert _exit_code(argv) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and name in err


def test_the_fold_commands_short_forms(tmp_path, capsys):
    from origami_mj.cli import spelled_out

    assert spelled_out(["pattern", "a.fold", "--json"]) == ["pattern", "fold", "a.fold", "--json"]
    assert spelled_out(["export", "quadruped", "--format", "fold", "--out", "q.fold"]) == \
        ["export", "fold", "quadruped", "--out", "q.fold"]
    assert spelled_out(["export", "miura", "--format=mjcf"]) == ["export", "miura"]
    out = tmp_path / "m.fold"
    assert main(["export", "miura", "--format", "fold", "--out", str(out)]) == 0
    capsys.readouterr()
    assert main(["pattern", str(out), "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["vertices"] == 81 and summary["fold_creases"] == 112
    assert _exit_code(["export", "miura", "--format", "png"]) == 2
