"""Files appear complete or not at all (origami_mj.atomic), videos and records included."""

import json
import os

import numpy as np
import pytest

from origami_mj.atomic import (append_line, atomic_path, atomic_write_json, atomic_write_text,
                               prepare_output, save_figure)


def _names(folder):
    return sorted(os.listdir(folder))


@pytest.mark.parametrize("exc", [RuntimeError("boom"), KeyboardInterrupt()])
def test_an_error_part_way_leaves_the_old_file_and_no_temporary(tmp_path, exc):
    path = tmp_path / "out.json"
    atomic_write_json(str(path), {"v": 1})
    with pytest.raises(type(exc)):
        with atomic_path(str(path)) as tmp:
            assert tmp.endswith(".json") and os.path.dirname(tmp) == str(tmp_path)
            with open(tmp, "w") as f:
                f.write('{"v": 2, "half')
            raise exc
    assert json.loads(path.read_text()) == {"v": 1}
    assert _names(tmp_path) == ["out.json"]


def test_nothing_written_is_an_error_and_leaves_no_file(tmp_path):
    with pytest.raises(OSError, match="nothing was written"):
        with atomic_path(str(tmp_path / "x.txt")):
            pass
    assert _names(tmp_path) == []


def test_output_paths_that_cannot_take_a_file_fail_before_any_work(tmp_path):
    (tmp_path / "file").write_text("x")
    with pytest.raises(NotADirectoryError, match="file stands where"):
        prepare_output(str(tmp_path / "file" / "out.mp4"))
    with pytest.raises(IsADirectoryError):
        prepare_output(str(tmp_path))
    assert prepare_output(str(tmp_path / "a" / "b" / "c.txt")).endswith("c.txt")
    assert os.path.isdir(tmp_path / "a" / "b")
    atomic_write_text(str(tmp_path / "a" / "b" / "c.txt"), "hello")
    assert (tmp_path / "a" / "b" / "c.txt").read_text() == "hello"


def test_save_figure_returns_the_path_it_wrote(tmp_path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig = plt.figure()
    written = save_figure(fig, str(tmp_path / "plot"))
    plt.close(fig)
    assert written == str(tmp_path / "plot.png") and os.path.getsize(written) > 0
    assert _names(tmp_path) == ["plot.png"]


def test_append_line_ends_a_torn_record_and_writes_whole_lines(tmp_path):
    path = tmp_path / "log.jsonl"
    path.write_text('{"a": 1}\n{"b": ')  # a record torn by an older writer
    append_line(str(path), json.dumps({"c": 3}))
    append_line(str(path), json.dumps({"d": 4}))
    lines = path.read_text().splitlines()
    assert lines == ['{"a": 1}', '{"b": ', '{"c": 3}', '{"d": 4}']


def test_a_failed_recording_leaves_no_partial_mp4(tmp_path):
    """The probe's case: `record` that fails mid-run used to leave a 1-frame mp4."""
    from origami_mj.rendering.record import record

    calls = []

    def policy(obs):
        calls.append(1)
        if len(calls) == 3:
            raise RuntimeError("policy failed")
        return np.zeros(1)

    out = tmp_path / "rec.mp4"
    with pytest.raises(RuntimeError, match="policy failed"):
        record("KreslingCrawler-v0", policy, str(out), steps=10, width=64, height=48)
    assert _names(tmp_path) == []


def test_json_is_written_strict_with_null_for_non_finite_numbers(tmp_path):
    """``atomic_write_json`` writes JSON any reader takes: NaN and +-inf (Python floats,
    numpy scalars or inside arrays) as null, never the non-standard NaN / Infinity."""
    import json

    import numpy as np

    from origami_mj.atomic import atomic_write_json

    path = str(tmp_path / "r.json")
    atomic_write_json(path, {"mse": float("nan"), "speed": np.float64(np.inf),
                             "series": np.array([1.0, np.nan, -np.inf]), "ok": 2.5})

    def refuse(name):
        raise ValueError(f"non-standard JSON constant {name}")

    with open(path) as f:
        data = json.load(f, parse_constant=refuse)
    assert data == {"mse": None, "speed": None, "series": [1.0, None, None], "ok": 2.5}
