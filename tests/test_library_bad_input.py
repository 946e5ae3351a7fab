"""Library calls with bad input blame the parameter the caller passed, with its range."""

import numpy as np
import pytest

from origami_mj.mjcf import Scene
from origami_mj.patterns import miura_ori


def test_too_many_feedback_groups_blame_n_feedback():
    from origami_mj.reservoir import OrigamiReservoir

    with pytest.raises(ValueError, match=r"n_feedback=100 is invalid: must be an integer "
                                         r">= 0 and <= \d+"):
        OrigamiReservoir(miura_ori(5, 5), n_feedback=100)
    with pytest.raises(ValueError, match="feedback_fraction=1.0 is invalid: with "
                                         "input_fraction=0.5 it needs"):
        OrigamiReservoir(miura_ori(5, 5), n_feedback=2, feedback_fraction=1.0,
                         input_fraction=0.5)


def test_settling_an_unconstrained_sheet_says_to_fix_axes():
    from origami_mj.simulation import settle

    sheet = miura_ori(3, 3)
    with pytest.raises(ValueError, match=r"fixed_axes=\{\} is invalid for settle: the sheet "
                                         r"has a rigid-body mode.*fix some node axes"):
        settle(sheet, Scene(gravity=(0.0, 0.0, -9.81)))
    # held at three nodes it settles
    eq = settle(sheet, Scene(gravity=(0.0, 0.0, -9.81),
                             fixed_axes={"x": [0], "y": [0, 2], "z": [0, 2, 6]}))
    assert eq.converged and np.all(np.isfinite(eq.nodes))


def test_a_kresling_cycle_too_short_to_resolve_names_cycle_period_and_its_range():
    from origami_mj.robots.kresling_crawler import KreslingCrawler

    with pytest.raises(ValueError, match=r"cycle_period=0.0001 is invalid: must be a finite "
                                         r"number in \[0.025, inf\) s: at least 50 timesteps"):
        KreslingCrawler(cycle_period=1e-4)
    assert KreslingCrawler(cycle_period=0.025).cycle_period == 0.025


def test_the_switch_experiment_blames_the_settle_time_and_the_cue_it_was_given():
    from origami_mj.robots.manipulator import OrigamiManipulator

    robot = OrigamiManipulator()
    for kw, says in ((dict(switch_settle_seconds=-1.0), "switch_settle_seconds=-1.0 is invalid"),
                     (dict(cue_seconds=float("nan")), "cue_seconds=nan is invalid"),
                     (dict(cue_seconds=-5.0), "cue_seconds=-5.0 is invalid"),
                     (dict(cue_seconds=float("inf")), "cue_seconds=inf is invalid")):
        with pytest.raises(ValueError, match=says):
            robot.switch_experiment("circle", "figure8", **kw)


def test_the_cli_prints_valid_json_or_one_line(capsys):
    import json

    from origami_mj.cli import main

    def run(argv):  # argparse refuses an option itself (exit 2), the command its values
        try:
            return main(argv)
        except SystemExit as exc:
            return exc.code

    assert run(["crawl", "kresling", "--period", "1e-4"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "0.0001" in err and "period" in err
    assert run(["robot", "manipulator", "--switch-path", "figure8", "--cue-seconds", "nan",
                "--json"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "cue" in err and "nan" in err and "is invalid" in err
    assert run(["pattern", "miura", "--rows", "3", "--cols", "3", "--json"]) == 0
    json.loads(capsys.readouterr().out, parse_constant=lambda c: pytest.fail(c))
