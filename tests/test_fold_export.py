"""FOLD export: round trips of every generator, the input's order kept, the folded frame."""

import json
import math
import warnings

import numpy as np
import pytest

from origami_mj.patterns import (arc_miura, from_fold, kresling_segment, kresling_stack,
                                 miura_ori, to_fold)
from origami_mj.robots.miura_crawler import miura_crawler
from origami_mj.robots.quadruped import arc_miura_quadruped

GENERATORS = {
    "miura_ori": lambda: miura_ori(),
    "miura_ori_flat": lambda: miura_ori(7, 5, fold_angle=0.0),
    "kresling_segment": lambda: kresling_segment(),
    "kresling_stack": lambda: kresling_stack(),
    "arc_miura": lambda: arc_miura(),
    "arc_miura_quadruped": lambda: arc_miura_quadruped(),
    "miura_crawler": lambda: miura_crawler(),
}


def through_json(doc):
    return json.loads(json.dumps(doc, allow_nan=False))  # strict JSON: no NaN or Infinity


@pytest.mark.parametrize("name", sorted(GENERATORS))
def test_round_trip_of_every_generator(name):
    p = GENERATORS[name]()
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        q = from_fold(through_json(to_fold(p)))
    np.testing.assert_array_equal(q.nodes, p.nodes)
    for field in ("bars", "bar_kind", "hinges", "hinge_kind", "hinge_bar", "mv", "faces",
                  "boundary_nodes"):
        np.testing.assert_array_equal(getattr(q, field), getattr(p, field), err_msg=field)
    for group, idx in p.groups.items():
        np.testing.assert_array_equal(q.groups[group], np.sort(idx), err_msg=group)
    for key, idx in p.node_sets.items():
        np.testing.assert_array_equal(q.node_sets[key], idx, err_msg=key)
    assert q.name == p.name
    # the generators' reference state (their target) comes back as the target
    np.testing.assert_allclose(q.target_angles[q.mv != 0], p.fold_angles()[p.mv != 0],
                               atol=1e-12)


def test_an_imported_files_order_survives_and_diagonals_follow_as_joins():
    doc = {"frame_unit": "mm",
           "vertices_coords": [[0, 0], [20, 0], [20, 10], [0, 10], [10, 0], [10, 10]],
           "edges_vertices": [[0, 4], [4, 1], [1, 2], [2, 5], [5, 3], [3, 0], [4, 5]],
           "edges_assignment": ["B", "B", "B", "B", "B", "B", "M"],
           "edges_foldAngle": [0, 0, 0, 0, 0, 0, -90],
           "faces_vertices": [[0, 4, 5, 3], [4, 1, 2, 5]]}
    p = from_fold(doc)
    out = through_json(to_fold(p))
    n = len(doc["edges_vertices"])
    assert out["edges_vertices"][:n] == doc["edges_vertices"]
    assert out["edges_assignment"][:n] == doc["edges_assignment"]
    assert out["edges_assignment"][n:] == ["J", "J"]
    assert out["edges_foldAngle"][6] == pytest.approx(-90.0)
    assert out["frame_unit"] == "m" and out["file_spec"] == 1.2
    np.testing.assert_allclose(out["vertices_coords"], np.array(doc["vertices_coords"]) / 1000)
    q = from_fold(out)
    np.testing.assert_array_equal(q.hinges, p.hinges)
    np.testing.assert_allclose(q.target_angles, p.target_angles)


def test_the_folded_frame_holds_3d_positions_and_their_fold_angles():
    p = miura_ori(5, 5, fold_angle=0.0)
    folded = miura_ori(5, 5, fold_angle=math.radians(40))
    out = through_json(to_fold(p, positions=folded.nodes))
    frame = out["file_frames"][0]
    assert frame["frame_classes"] == ["foldedForm"] and frame["frame_inherit"] is True
    phi = folded.fold_angles()
    deg = np.array(frame["edges_foldAngle"])[p.hinge_bar]
    np.testing.assert_allclose(deg, np.degrees(math.pi - phi), atol=1e-9)
    q = from_fold(out, frame=1)  # the folded frame, edges and faces inherited
    np.testing.assert_allclose(q.nodes, folded.nodes)
    np.testing.assert_array_equal(q.hinges, p.hinges)
    # FOLD's sign convention: mountain folds negative, valley folds positive
    assert np.all(deg[folded.mv > 0] < 0) and np.all(deg[folded.mv < 0] > 0)


def test_bad_positions_are_refused():
    p = miura_ori(3, 3)
    with pytest.raises(ValueError, match=r"positions has shape \(3, 3\): must be \(9, 3\)"):
        to_fold(p, positions=np.zeros((3, 3)))
    with pytest.raises(ValueError, match="positions is invalid: it has non-finite"):
        to_fold(p, positions=np.full((9, 3), np.nan))
