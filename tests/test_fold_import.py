"""FOLD import: geometry, conventions, frames, units, faces, assignments, and every
validation error named by the field and index (small FOLD documents written here)."""

import copy
import json
import math
import warnings

import numpy as np
import pytest

from origami_mj.patterns import FACET, FOLD, from_fold
from origami_mj.patterns.triangulate import ear_clip, planar_faces, signed_area


def square(**extra):
    """A 1 m square folded along its diagonal 0-2 (a valley), two triangles."""
    doc = {"frame_unit": "m",
           "vertices_coords": [[0, 0], [1, 0], [1, 1], [0, 1]],
           "edges_vertices": [[0, 1], [1, 2], [2, 3], [3, 0], [0, 2]],
           "edges_assignment": ["B", "B", "B", "B", "V"],
           "faces_vertices": [[0, 1, 2], [0, 2, 3]]}
    doc.update(copy.deepcopy(extra))
    return doc


def test_square_becomes_one_valley_hinge_with_the_files_order():
    p = from_fold(square())
    assert p.nodes.shape == (4, 3) and np.all(p.nodes[:, 2] == 0)
    assert p.bars.tolist() == [[0, 1], [1, 2], [2, 3], [3, 0], [0, 2]]
    assert p.hinges.tolist() == [[3, 0, 2, 1]]  # axis 0->2, wing 3 on its left (from +z)
    assert p.hinge_kind.tolist() == [FOLD] and p.mv.tolist() == [-1]
    assert p.groups["valley"].tolist() == [0] and len(p.groups["mountain"]) == 0
    assert p.node_sets["boundary"].tolist() == [0, 1, 2, 3]
    # V without a fold angle: +180 deg, i.e. the dihedral angle phi = pi - pi = 0
    assert p.target_angles[0] == pytest.approx(0.0)


def test_hinge_convention_valley_closes_the_top_faces():
    p = from_fold(square())
    x = p.nodes.copy()
    x[[1, 3], 2] = 0.2  # both wings up: the top (+z) faces close, a valley
    assert p.fold_angles(x)[0] < math.pi
    x[[1, 3], 2] = -0.2
    assert p.fold_angles(x)[0] > math.pi


def test_builds_into_a_mujoco_model():
    from origami_mj.mjcf import build

    built = build(from_fold(square()))
    assert built.model.nbody == 5


def test_units_scale_and_unitless_default():
    assert from_fold(square(frame_unit="cm")).nodes[2, 0] == pytest.approx(0.01)
    assert from_fold(square(frame_unit="in")).nodes[2, 0] == pytest.approx(0.0254)
    assert from_fold(square(frame_unit="mm"), scale=2.0).nodes[2, 0] == pytest.approx(2.0)
    doc = square()
    del doc["frame_unit"]
    with pytest.warns(UserWarning, match="no frame_unit"):
        p = from_fold(doc)
    assert np.ptp(p.nodes[:, 0]) == pytest.approx(0.1)
    with pytest.raises(ValueError, match="frame_unit"):
        from_fold(square(frame_unit="furlong"))
    with pytest.raises(ValueError, match="scale"):
        from_fold(square(), scale=-1.0)


def test_frames_default_explicit_and_inherited():
    folded = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0.5, 0.5, 0.7]]
    doc = {"frame_classes": ["foldedForm"], "frame_unit": "m", "vertices_coords": folded,
           "edges_vertices": square()["edges_vertices"],
           "faces_vertices": square()["faces_vertices"],
           "file_frames": [{"frame_classes": ["creasePattern"], "frame_parent": 0,
                            "frame_inherit": True,
                            "vertices_coords": square()["vertices_coords"]}]}
    cp = from_fold(doc)  # the creasePattern frame, its edges inherited from frame 0
    assert np.all(cp.nodes[:, 2] == 0) and cp.n_bars == 5
    key = from_fold(doc, frame=0)
    assert key.nodes[3, 2] == pytest.approx(0.7)
    with pytest.raises(ValueError, match=r"frame=2 is invalid: must be an integer >= 0 and <= 1"):
        from_fold(doc, frame=2)
    doc["file_frames"][0]["frame_parent"] = 5
    with pytest.raises(ValueError, match=r"file_frames\[0\]\.frame_parent = 5"):
        from_fold(doc)


def test_clockwise_and_counter_clockwise_files_give_the_same_model():
    ccw = from_fold(square())
    cw = from_fold(square(faces_vertices=[[2, 1, 0], [3, 2, 0]]))
    assert cw.hinges.tolist() == ccw.hinges.tolist()
    assert [sorted(f) for f in cw.faces.tolist()] == [sorted(f) for f in ccw.faces.tolist()]
    for f in cw.faces:
        assert signed_area(cw.nodes[f, :2]) > 0
    x = ccw.nodes.copy()
    x[3, 2] = 0.3
    assert cw.fold_angles(x) == pytest.approx(ccw.fold_angles(x))


def test_faces_from_the_planar_graph_match_the_files_faces():
    doc = square()
    del doc["faces_vertices"]
    p, q = from_fold(doc), from_fold(square())
    assert p.hinges.tolist() == q.hinges.tolist() and len(p.faces) == 2


def test_ear_clipping_of_a_non_convex_polygon():
    # an L-shaped hexagon (reflex corner at index 3), counter-clockwise
    xy = np.array([[0, 0], [2, 0], [2, 1], [1, 1], [1, 2], [0, 2]], dtype=float)
    tris = ear_clip(xy)
    assert len(tris) == 4
    assert sum(signed_area(xy[list(t)]) for t in tris) == pytest.approx(signed_area(xy))
    assert all(signed_area(xy[list(t)]) > 0 for t in tris)  # none outside the L
    assert planar_faces(xy, np.array([[i, (i + 1) % 6] for i in range(6)])) == [
        [0, 1, 2, 3, 4, 5]]


def test_polygon_faces_are_triangulated_with_facet_diagonals_after_the_edges():
    doc = {"frame_unit": "m",
           "vertices_coords": [[0, 0], [2, 0], [2, 1], [1, 1], [1, 2], [0, 2], [3, 0], [3, 1]],
           "edges_vertices": [[0, 1], [1, 2], [2, 3], [3, 4], [4, 5], [5, 0], [1, 6],
                              [6, 7], [7, 2]],
           "edges_assignment": ["B", "M", "B", "B", "B", "B", "B", "B", "B"],
           "faces_vertices": [[0, 1, 2, 3, 4, 5], [1, 6, 7, 2]]}
    p = from_fold(doc)
    assert p.bars[:9].tolist() == doc["edges_vertices"]
    assert p.n_bars == 9 + 3 + 1  # L: 3 diagonals, square: 1
    assert np.all(p.bar_kind[9:] == FACET) and np.all(p.bar_kind[:9] == FOLD)
    assert len(p.facet_hinges) == 4 and p.mv[p.fold_creases].tolist() == [1]
    area = sum(0.5 * np.cross(p.nodes[b] - p.nodes[a], p.nodes[c] - p.nodes[a])[2]
               for a, b, c in p.faces)
    assert area == pytest.approx(3.0 + 1.0)


def test_fold_angles_become_targets_and_defaults():
    p = from_fold(square(edges_foldAngle=[0, 0, 0, 0, 90]))
    assert p.target_angles[0] == pytest.approx(math.pi / 2)
    p = from_fold(square(), default_fold_angle=math.pi / 3)
    assert p.target_angles[0] == pytest.approx(math.pi - math.pi / 3)
    m = from_fold(square(edges_assignment=["B"] * 4 + ["M"]))
    assert m.mv.tolist() == [1] and m.target_angles[0] == pytest.approx(2 * math.pi)
    with pytest.raises(ValueError, match="default_fold_angle"):
        from_fold(square(), default_fold_angle=4.0)


def test_a_fold_angle_contradicting_the_assignment():
    doc = square(edges_foldAngle=[0, 0, 0, 0, -60])
    with pytest.raises(ValueError, match=r"edges_foldAngle\[4\] = -60 contradicts "
                                         r"edges_assignment\[4\] = 'V'"):
        from_fold(doc)
    with pytest.warns(UserWarning, match=r"edges_foldAngle\[4\]"):
        p = from_fold(doc, strict=False)
    assert p.target_angles[0] == pytest.approx(math.pi - math.radians(60))  # valley kept


def test_flat_unassigned_join_and_boundary_edges():
    f = from_fold(square(edges_assignment=["B"] * 4 + ["F"]))
    assert f.mv.tolist() == [0] and f.groups["flat"].tolist() == [0]
    assert f.target_angles[0] == pytest.approx(math.pi)
    u = from_fold(square(edges_assignment=["B"] * 4 + ["U"]))
    assert u.groups["unassigned"].tolist() == [0] and np.isnan(u.target_angles[0])
    j = from_fold(square(edges_assignment=["B"] * 4 + ["J"]))
    assert j.hinge_kind.tolist() == [FACET] and j.groups["facet"].tolist() == [0]
    b = from_fold(square(edges_assignment=["B"] * 5))
    assert b.n_hinges == 0 and b.n_bars == 5


def test_custom_edge_properties_become_groups():
    p = from_fold(square(**{"edges_tm:actuator": [None, None, None, None, "wing"],
                            "edges_origami_mj:drive": [0, 0, 0, 0, 1]}))
    assert p.groups["actuator=wing"].tolist() == [0]
    assert p.groups["drive"].tolist() == [0]


def test_a_cut_separates_the_sheet_duplicating_its_vertices():
    cut = from_fold(square(edges_assignment=["B"] * 4 + ["C"]))
    assert cut.n_nodes == 6 and cut.n_hinges == 0 and cut.n_bars == 6
    np.testing.assert_array_equal(cut.nodes[4:], cut.nodes[[0, 2]])  # the copies
    assert len({frozenset(f) for f in cut.faces.tolist()} & {frozenset((0, 1, 2))}) == 1
    # a slit from the border to the middle of a 2 x 2 grid: the border vertex splits,
    # the slit's inner end does not
    coords = [[x, y] for y in range(3) for x in range(3)]
    edges, letters = [], []
    for y in range(3):
        for x in range(2):
            edges.append([3 * y + x, 3 * y + x + 1])
            letters.append("B" if y != 1 else "M")
    for x in range(3):
        for y in range(2):
            edges.append([3 * y + x, 3 * y + x + 3])
            letters.append("B" if x != 1 else ("C" if y == 0 else "V"))
    doc = {"frame_unit": "m", "vertices_coords": coords, "edges_vertices": edges,
           "edges_assignment": letters}
    p = from_fold(doc)
    assert p.n_nodes == 10 and p.nodes[9].tolist() == [1.0, 0.0, 0.0]
    assert len(p.groups["mountain"]) == 2 and len(p.groups["valley"]) == 1
    assert p.bars[:len(edges)].tolist() != edges  # the far side's edges use the copy
    faces_with = lambda v: {i for i, f in enumerate(p.faces.tolist()) if v in f}
    assert faces_with(1) and faces_with(9) and not faces_with(1) & faces_with(9)


def test_a_cut_on_the_border_is_refused_naming_it():
    doc = square(edges_assignment=["C", "B", "B", "B", "V"])
    with pytest.raises(ValueError, match=r"edges_assignment\[0\] = 'C' on "
                                         r"edges_vertices\[0\] = \[0, 1\]"):
        from_fold(doc)


def test_reads_a_file(tmp_path):
    path = tmp_path / "square.fold"
    path.write_text(json.dumps(square(frame_title="my square")))
    p = from_fold(path)
    assert p.name == "my square" and p.n_hinges == 1


# -- every validation error: the field, the index and what is valid ---------------------

def test_not_json(tmp_path):
    path = tmp_path / "bad.fold"
    path.write_text("{\"vertices_coords\": [[0, 0],")
    with pytest.raises(ValueError, match=r"bad\.fold is not JSON .*line 1"):
        from_fold(path)
    path.write_text("[1, 2]")
    with pytest.raises(ValueError, match="must be a JSON object"):
        from_fold(path)


@pytest.mark.parametrize("field", ["vertices_coords", "edges_vertices"])
def test_missing_field(field):
    doc = square()
    del doc[field]
    with pytest.raises(ValueError, match=f"{field} is missing"):
        from_fold(doc)


def test_arrays_of_different_lengths():
    with pytest.raises(ValueError, match="edges_assignment has 4 entries but edges_vertices "
                                         "has 5"):
        from_fold(square(edges_assignment=["B"] * 4))
    with pytest.raises(ValueError, match="edges_foldAngle has 6 entries"):
        from_fold(square(edges_foldAngle=[0] * 6))


def test_index_out_of_range():
    with pytest.raises(ValueError, match=r"edges_vertices\[4\] = \[0, 9\] is invalid: vertex "
                                         r"indices must be in \[0, 3\]"):
        from_fold(square(edges_vertices=[[0, 1], [1, 2], [2, 3], [3, 0], [0, 9]]))
    with pytest.raises(ValueError, match=r"faces_vertices\[1\] = \[0, 2, 7\].*\[0, 3\]"):
        from_fold(square(faces_vertices=[[0, 1, 2], [0, 2, 7]]))


def test_self_loop_and_duplicate_edge():
    with pytest.raises(ValueError, match=r"edges_vertices\[4\] = \[2, 2\].*self-loop"):
        from_fold(square(edges_vertices=[[0, 1], [1, 2], [2, 3], [3, 0], [2, 2]]))
    with pytest.raises(ValueError, match=r"edges_vertices\[4\] = \[1, 0\].*repeats "
                                         r"edges_vertices\[0\]"):
        from_fold(square(edges_vertices=[[0, 1], [1, 2], [2, 3], [3, 0], [1, 0]]))


def test_non_finite_coordinates():
    with pytest.raises(ValueError, match=r"vertices_coords\[2\].*must be finite"):
        from_fold(square(vertices_coords=[[0, 0], [1, 0], [float("nan"), 1], [0, 1]]))


def test_zero_area_face():
    doc = square(vertices_coords=[[0, 0], [1, 0], [2, 0], [0, 1]])
    with pytest.raises(ValueError, match=r"faces_vertices\[0\] = \[0, 1, 2\].*zero area"):
        from_fold(doc)


def test_edge_shared_by_more_than_two_faces():
    doc = square(vertices_coords=[[0, 0], [1, 0], [1, 1], [0, 1], [0.5, -1]],
                 edges_vertices=[[0, 1], [1, 2], [2, 3], [3, 0], [0, 2], [0, 4], [4, 2]],
                 edges_assignment=["B", "B", "B", "B", "V", "B", "B"],
                 faces_vertices=[[0, 1, 2], [0, 2, 3], [0, 4, 2]])
    with pytest.raises(ValueError, match=r"edges_vertices\[4\] = \[0, 2\].*faces \[0, 1, 2\]"):
        from_fold(doc)


def test_face_side_that_is_not_an_edge():
    doc = square(edges_vertices=[[0, 1], [1, 2], [2, 3], [3, 0], [1, 3]],
                 faces_vertices=[[0, 1, 2], [0, 2, 3]])
    with pytest.raises(ValueError, match=r"faces_vertices\[0\] = \[0, 1, 2\].*side \[2, 0\] "
                                         r"is not in edges_vertices"):
        from_fold(doc)


def test_edge_on_no_face():
    doc = square(vertices_coords=[[0, 0], [1, 0], [1, 1], [0, 1], [2, 2]],
                 edges_vertices=[[0, 1], [1, 2], [2, 3], [3, 0], [0, 2], [2, 4]],
                 edges_assignment=["B", "B", "B", "B", "V", "B"])
    with pytest.raises(ValueError, match=r"edges_vertices\[5\] = \[2, 4\].*no face"):
        from_fold(doc)


def test_unknown_assignment_letter():
    with pytest.raises(ValueError, match=r"edges_assignment\[4\] = \"X\" is invalid: must be "
                                         r"one of B, M, V, F, U, C, J"):
        from_fold(square(edges_assignment=["B"] * 4 + ["X"]))


def test_a_file_over_the_size_bound_gives_the_estimate():
    point = [0.0, 0.0]
    doc = {"vertices_coords": [point] * 1_000_000, "edges_vertices": [[0, 1]]}
    with pytest.raises(ValueError, match=r"would need about 2\.79 GiB of memory"):
        from_fold(doc)


def test_a_3d_file_without_faces_is_refused():
    doc = square(vertices_coords=[[0, 0, 0], [1, 0, 0], [1, 1, 0.5], [0, 1, 0]])
    del doc["faces_vertices"]
    with pytest.raises(ValueError, match="faces_vertices is missing and vertices_coords are 3D"):
        from_fold(doc)


def test_no_warnings_for_a_clean_file():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        from_fold(square())
