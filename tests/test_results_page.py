"""RESULTS.md is what benchmarks/results_page.py makes of the committed result files."""

import importlib.util
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def _results_page():
    path = os.path.join(ROOT, "benchmarks", "results_page.py")
    spec = importlib.util.spec_from_file_location("results_page", path)
    mod = importlib.util.module_from_spec(spec)
    sys.modules["results_page"] = mod  # dataclasses look their module up there
    spec.loader.exec_module(mod)
    return mod


def test_results_page_is_regenerated_without_a_diff():
    mod = _results_page()
    with open(mod.PAGE) as f:
        committed = f.read()
    fresh = mod.render()
    assert fresh == committed, "RESULTS.md is stale: run benchmarks/results_page.py --write"


def test_every_row_states_command_commit_mujoco_and_machine():
    mod = _results_page()
    rows = [line for line in mod.render().splitlines()
            if line.startswith("| ") and not line.startswith("| what")]
    assert len(rows) == sum(len(t.rows) for t in mod.TOPICS) >= 9
    for line in rows:
        cells = [c.strip() for c in line.strip("|").split(" | ")]
        assert len(cells) == 7, line
        what, number, command, file, commit, mujoco, machine = cells
        assert number and command.startswith("`") and file.startswith("`")
        assert len(commit.rstrip(mod.DERIVED)) >= 7 and mujoco[0].isdigit()
        assert machine.split()[1].startswith("core"), line


def test_a_recorded_provenance_is_used_as_recorded():
    mod = _results_page()
    rec = {"x": 1, "provenance": {"commit": "abc1234", "mujoco": "9.9.9", "cores": 16}}
    assert mod.provenance("any.json", rec) == ("abc1234", "9.9.9", "16 cores")
    assert mod.provenance("any.jsonl", [rec]) == ("abc1234", "9.9.9", "16 cores")


def test_lab_log_anchors_follow_github_and_the_site():
    mod = _results_page()
    assert mod.slug("The other envs, N = 256, and the targets") == \
        "the-other-envs-n--256-and-the-targets"
    assert mod.slug("600 s of closed loop (Fig. 5.12's length)") == \
        "600-s-of-closed-loop-fig-512s-length"
