"""``origami-mj fold | pattern fold | export fold``: FOLD in, folded FOLD out, one-line errors."""

import json
import math

import numpy as np
import pytest

from origami_mj.cli import main
from origami_mj.patterns import from_fold, miura_ori


def square_file(tmp_path, angle=90.0, **extra):
    doc = {"frame_unit": "cm",
           "vertices_coords": [[0, 0], [1, 0], [1, 1], [0, 1]],
           "edges_vertices": [[0, 1], [1, 2], [2, 3], [3, 0], [0, 2]],
           "edges_assignment": ["B", "B", "B", "B", "V"],
           "edges_foldAngle": [0, 0, 0, 0, angle],
           "faces_vertices": [[0, 1, 2], [0, 2, 3]]}
    doc.update(extra)
    path = tmp_path / "square.fold"
    path.write_text(json.dumps(doc))
    return path


def test_fold_writes_the_folded_state_in_the_inputs_order(tmp_path, capsys):
    path, out = square_file(tmp_path), tmp_path / "out" / "folded.fold"
    assert main(["fold", str(path), "--percent", "50", "--out", str(out), "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["converged"] and report["percent"] == 50.0
    assert report["creases"] == 1 and report["max_angle_error_rad"] < 1e-8
    doc = json.loads(out.read_text())
    assert doc["edges_vertices"] == [[0, 1], [1, 2], [2, 3], [3, 0], [0, 2]]
    frame = doc["file_frames"][0]
    assert frame["frame_classes"] == ["foldedForm"]
    assert frame["edges_foldAngle"][4] == pytest.approx(45.0, abs=1e-6)
    folded = from_fold(doc, frame=1)
    assert np.ptp(folded.nodes[:, 2]) > 0.002  # a 45 degree fold of a 1 cm square


def test_pattern_fold_json_counts_groups_and_box(tmp_path, capsys):
    assert main(["pattern", "fold", str(square_file(tmp_path)), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["vertices"] == 4 and out["bars"] == 5 and out["fold_creases"] == 1
    assert out["groups"]["valley"] == 1
    assert out["bounding_box_m"]["size"] == pytest.approx([0.01, 0.01, 0.0])


def test_a_png_still_of_the_folded_state(tmp_path, capsys):
    from PIL import Image

    out = tmp_path / "still.png"
    assert main(["fold", str(square_file(tmp_path)), "--percent", "80", "--video", str(out),
                 "--frames", "2"]) == 0
    img = np.asarray(Image.open(out))
    assert img.shape[:2] == (480, 640) and img.std() > 5  # a picture, not a blank frame


def test_export_fold_of_a_generator_round_trips(tmp_path, capsys):
    out = tmp_path / "miura.fold"
    assert main(["export", "fold", "miura", "--out", str(out)]) == 0
    p, q = miura_ori(), from_fold(str(out))
    np.testing.assert_array_equal(q.hinges, p.hinges)
    np.testing.assert_array_equal(q.mv, p.mv)


@pytest.mark.parametrize("make, words", [
    (lambda d: d.write_text("{not json"), "is not JSON"),
    (lambda d: d.write_text(json.dumps({"vertices_coords": [[0, 0]]})),
     "edges_vertices is missing"),
])
def test_bad_files_are_one_line_errors_and_leave_no_output(tmp_path, capsys, make, words):
    path, out = tmp_path / "bad.fold", tmp_path / "out.fold"
    make(path)
    assert main(["fold", str(path), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("origami-mj: error: ") and words in err
    assert len(err.strip().splitlines()) == 1
    assert not out.exists()


def test_a_contradicting_angle_fails_unless_lenient(tmp_path, capsys):
    path = square_file(tmp_path, angle=-90.0)
    assert main(["fold", str(path)]) == 2
    assert "edges_foldAngle[4] = -90 contradicts" in capsys.readouterr().err
    assert main(["fold", str(path), "--lenient", "--percent", "10", "--json"]) == 0
    captured = capsys.readouterr()
    assert captured.err.startswith("origami-mj: warning: edges_foldAngle[4]")
    assert math.isfinite(json.loads(captured.out)["max_strain"])


def test_bad_percent_is_an_argument_error():
    with pytest.raises(SystemExit) as exc:
        main(["fold", "x.fold", "--percent", "150"])
    assert exc.value.code == 2
