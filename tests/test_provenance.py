"""Result files under benchmarks/results record where they were measured."""

import json
import os
import subprocess

import mujoco

from origami_mj import provenance
from origami_mj.atomic import append_line, atomic_write_json

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def test_provenance_names_commit_mujoco_date_cores_and_load():
    p = provenance.provenance()
    head = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"],
                          capture_output=True, text=True).stdout.strip()
    assert p["commit"] == (head or None)
    assert p["mujoco"] == mujoco.__version__
    assert p["cores"] >= 1 and p["cpu_count"] >= p["cores"]
    assert p["date"].endswith("+00:00")
    assert len(p["load_average"]) == 3 and all(v >= 0 for v in p["load_average"])
    json.dumps(p)  # JSON-ready


def test_writers_add_it_inside_the_results_folder_only(tmp_path, monkeypatch):
    results = tmp_path / "results"
    monkeypatch.setattr(provenance, "RESULTS_DIR", str(results))
    atomic_write_json(str(results / "a.json"), {"x": 1})
    append_line(str(results / "sub" / "b.jsonl"), json.dumps({"y": 2}))
    append_line(str(results / "sub" / "b.jsonl"), json.dumps({"y": 3}))
    atomic_write_json(str(tmp_path / "c.json"), {"x": 1})
    a = json.loads((results / "a.json").read_text())
    b = [json.loads(s) for s in (results / "sub" / "b.jsonl").read_text().splitlines()]
    assert a["x"] == 1 and a["provenance"]["mujoco"] == mujoco.__version__
    assert [r["y"] for r in b] == [2, 3] and all("provenance" in r for r in b)
    assert json.loads((tmp_path / "c.json").read_text()) == {"x": 1}
    # a record that already names its provenance keeps it; a list is written as it is
    atomic_write_json(str(results / "d.json"), {"provenance": "given"})
    atomic_write_json(str(results / "e.json"), [1, 2])
    assert json.loads((results / "d.json").read_text()) == {"provenance": "given"}
    assert json.loads((results / "e.json").read_text()) == [1, 2]


def test_a_result_rewritten_unchanged_keeps_its_provenance(tmp_path, monkeypatch):
    """A summary rebuilt from the same records is not dated as a new measurement."""
    results = tmp_path / "results"
    monkeypatch.setattr(provenance, "RESULTS_DIR", str(results))
    path = results / "summary.json"
    path.parent.mkdir()
    path.write_text(json.dumps({"mse": [1e-7, (2, 3)]}))  # an old file, no provenance
    atomic_write_json(str(path), {"mse": [1e-7, (2, 3)]})
    assert json.loads(path.read_text()) == {"mse": [1e-7, [2, 3]]}
    atomic_write_json(str(path), {"mse": [2e-7, (2, 3)]})  # new numbers: new provenance
    first = json.loads(path.read_text())
    assert first["mse"][0] == 2e-7 and "provenance" in first
    atomic_write_json(str(path), {"mse": [2e-7, (2, 3)]})
    assert json.loads(path.read_text()) == first
