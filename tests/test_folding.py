"""Folding (origami_mj.fold): the rigid-folding closed form, facet energy of a locked
pattern, an exact single-vertex fold, orientation independence, and the solver's
derivatives against finite differences."""

import math

import numpy as np
import pytest

import origami_mj
from origami_mj.mechanics.bar_hinge_newton import SparseAssembly
from origami_mj.mechanics.folding import fold, folding_model
from origami_mj.mechanics.lattice import LatticeModel
from origami_mj.mechanics.miura_kinematics import sheet_dimensions
from origami_mj.patterns import FACET, from_fold, miura_cell, miura_ori, square_twist_fold

A, B, GAMMA = 0.016, 0.010, math.radians(50)


def miura_document(n, m, theta):
    """A FOLD crease pattern of an n x m Miura sheet with the closed form's fold angles,
    and the closed-form folded node positions (miura_geom, Eq. 2.1)."""
    flat = miura_ori(n, m, a=A, b=B, sector_angle=GAMMA, fold_angle=0.0)
    folded = miura_ori(n, m, a=A, b=B, sector_angle=GAMMA, fold_angle=theta)
    phi = folded.fold_angles()
    letters, degrees = ["B"] * flat.n_bars, [0.0] * flat.n_bars
    for h, bar in enumerate(flat.hinge_bar):
        if flat.hinge_kind[h] == FACET:
            letters[bar] = "J"
        else:
            letters[bar] = "M" if folded.mv[h] > 0 else "V"
            degrees[bar] = math.degrees(math.pi - phi[h])
    doc = {"frame_classes": ["creasePattern"], "frame_unit": "m",
           "vertices_coords": flat.nodes[:, :2].tolist(),
           "edges_vertices": flat.bars.tolist(), "edges_assignment": letters,
           "edges_foldAngle": degrees, "faces_vertices": flat.faces.tolist()}
    return doc, folded.nodes


def aligned_error(x, y):
    """Largest node distance after the best rigid motion (Kabsch), m."""
    x0, y0 = x - x.mean(axis=0), y - y.mean(axis=0)
    u, _, vt = np.linalg.svd(x0.T @ y0)
    d = np.sign(np.linalg.det(u @ vt))
    rot = u @ np.diag([1.0, 1.0, d]) @ vt
    return float(np.max(np.linalg.norm(x0 @ rot - y0, axis=1)))


@pytest.mark.parametrize("theta_deg", [30.0, 60.0])
def test_miura_folds_to_the_closed_form(theta_deg):
    theta = math.radians(theta_deg)
    doc, closed_form = miura_document(7, 7, theta)
    pattern = from_fold(doc)
    assert np.all(pattern.nodes[:, 2] == 0)
    rep = fold(pattern, 100, tol=1e-10)
    assert rep["converged"]
    assert rep["max_strain"] < 1e-8  # rigid folding: no bar stretched
    assert rep["max_angle_error_rad"] < 1e-8
    assert rep["facet_energy_share"] < 1e-12
    size = float(np.ptp(closed_form, axis=0).max())
    assert aligned_error(rep["positions"], closed_form) < 1e-8 * size
    # and the closed form's overall height H (Eq. 2.1) is what the solver folded to
    cell = miura_cell(A, B, GAMMA, theta)
    heights = rep["positions"] @ _sheet_normal(rep["positions"])
    assert np.ptp(heights) == pytest.approx(cell["H"], rel=1e-7)
    dims = sheet_dimensions(A, B, GAMMA, theta, 3, 3)
    assert dims["height"] == pytest.approx(cell["H"])


def _sheet_normal(x):
    """Normal of the folded sheet's mean plane (its thinnest principal direction)."""
    _, _, vt = np.linalg.svd(x - x.mean(axis=0))
    return vt[2]


def test_the_square_twist_is_not_rigid_foldable_its_facets_bend():
    pattern = from_fold(square_twist_fold(1))
    rep = fold(pattern, 50)
    assert rep["converged"]
    assert rep["facet_energy_share"] > 0.01
    assert rep["energy_J"]["facets"] > 0
    assert rep["max_angle_error_rad"] > 0.1  # the creases cannot reach their commands
    doc, _ = miura_document(5, 5, math.radians(45))
    rigid = fold(from_fold(doc), 100)
    assert rigid["facet_energy_share"] < 1e-6 * rep["facet_energy_share"]


def plus_vertex(fold_deg):
    """A square sheet with one degree-4 vertex: a valley line along x (commanded
    ``fold_deg``) and a flat line along y (F), triangulated by J diagonals."""
    coords = [[-1, -1], [0, -1], [1, -1], [-1, 0], [0, 0], [1, 0], [-1, 1], [0, 1], [1, 1]]
    edges = [[3, 4], [4, 5], [1, 4], [4, 7],  # the crease lines through the vertex 4
             [0, 1], [1, 2], [2, 5], [5, 8], [8, 7], [7, 6], [6, 3], [3, 0],  # border
             [0, 4], [4, 8], [2, 4], [4, 6]]  # diagonals
    letters = ["V", "V", "F", "F"] + ["B"] * 8 + ["J"] * 4
    angles = [fold_deg, fold_deg] + [0] * 14
    faces = [[0, 1, 4], [0, 4, 3], [1, 2, 4], [2, 5, 4], [3, 4, 6], [4, 7, 6],
             [4, 5, 8], [4, 8, 7]]
    return {"frame_unit": "cm", "vertices_coords": coords, "edges_vertices": edges,
            "edges_assignment": letters, "edges_foldAngle": angles, "faces_vertices": faces}


def test_a_single_vertex_fold_reaches_its_exact_angle():
    pattern = from_fold(plus_vertex(90.0))
    rep = fold(pattern, 100, tol=1e-11)
    assert rep["converged"]
    phi = rep["angles"]
    valley = pattern.groups["valley"]
    np.testing.assert_allclose(math.pi - phi[valley], math.pi / 2, atol=1e-9)
    np.testing.assert_allclose(phi[pattern.groups["flat"]], math.pi, atol=1e-9)
    assert rep["max_strain"] < 1e-9
    # the two halves stand at a right angle: the far edges are 1 cm apart in both axes
    x = rep["positions"]
    d = x[7] - x[1]  # from the middle of one far edge to the other's
    assert np.linalg.norm(d) == pytest.approx(0.01 * math.sqrt(2), rel=1e-9)
    # half way: 45 degrees commanded, 45 reached (percent scales the target from flat)
    half = fold(pattern, 50, tol=1e-11)
    np.testing.assert_allclose(math.pi - half["angles"][valley], math.pi / 4, atol=1e-9)


def test_clockwise_and_counter_clockwise_files_fold_alike():
    doc, _ = miura_document(5, 5, math.radians(50))
    cw = dict(doc, faces_vertices=[f[::-1] for f in doc["faces_vertices"]])
    a, b = fold(from_fold(doc), 100), fold(from_fold(cw), 100)
    np.testing.assert_allclose(a["positions"], b["positions"], atol=1e-12)
    np.testing.assert_allclose(a["angles"], b["angles"], atol=1e-12)


def test_zero_percent_stays_flat_and_origami_mj_fold_is_the_solver():
    pattern = from_fold(plus_vertex(90.0))
    rep = origami_mj.fold(pattern, 0)
    assert rep["converged"] and rep["steps"] == 0
    np.testing.assert_array_equal(rep["positions"], pattern.nodes)
    assert rep["facet_energy_share"] == 0.0 and rep["max_strain"] == 0.0


def test_bad_arguments():
    pattern = from_fold(plus_vertex(90.0))
    with pytest.raises(ValueError, match=r"percent=120 is invalid: must be a finite number "
                                         r"in \[0, 100\] %"):
        fold(pattern, 120)
    with pytest.raises(ValueError, match=r"start has shape \(2, 3\): must be \(9, 3\)"):
        fold(pattern, 50, start=np.zeros((2, 3)))
    with pytest.raises(ValueError, match="bar_ea"):
        fold(pattern, 50, bar_ea=-1.0)


def _model_state(seed=0):
    doc, folded = miura_document(5, 5, math.radians(40))
    pattern = from_fold(doc)
    model, driven, target = folding_model(pattern, exact_hinges=True)
    rng = np.random.default_rng(seed)
    x = folded + 2e-4 * rng.standard_normal(folded.shape)
    rest = np.where(driven, target, math.pi) + 0.05 * rng.standard_normal(len(target))
    return pattern, model, x, rest


def test_gradient_is_the_lattice_models_force_and_the_hessian_its_derivative():
    pattern, model, x, rest = _model_state()
    ref = pattern.fold_angles(x)
    grad, bar_h, hinge_h = model.gradient_and_blocks(x, rest, ref)
    k = model.hinge_stiff / model.bar_rest[pattern.hinge_bar]
    lattice = LatticeModel(pattern.bars, model.bar_rest, model.bar_ea, pattern.hinges, k,
                           rest, model.bar_rest[pattern.hinge_bar], np.ones(pattern.n_nodes))
    f = lattice.forces(x, rest_angles=rest, reference=ref)
    np.testing.assert_allclose(grad, -f, atol=1e-9 * np.abs(f).max())
    n = 3 * pattern.n_nodes
    hess = SparseAssembly(pattern.bars, pattern.hinges, np.arange(n), n).matrix(
        bar_h, hinge_h).toarray()
    step, fd = 1e-7, np.zeros((n, n))
    for c in range(n):
        xp, xm = x.copy(), x.copy()
        xp.ravel()[c] += step
        xm.ravel()[c] -= step
        fd[:, c] = (model.gradient_and_blocks(xp, rest, ref, blocks=False)
                    - model.gradient_and_blocks(xm, rest, ref, blocks=False)).ravel() / (2 * step)
    assert np.abs(hess - fd).max() < 1e-6 * np.abs(hess).max()
    np.testing.assert_allclose(hess, hess.T, atol=1e-9 * np.abs(hess).max())
