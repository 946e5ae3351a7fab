"""Physics checks of Miura rigid folding (Eq. 2.1) and the fluidic free stroke (Eqs. 2.2-2.3)."""

import math

import numpy as np
import pytest
from scipy import integrate

from origami_mj.mechanics.fluidic_free_stroke import (
    TABLE_2_1, FluidicModule, crease_angle_derivatives, crease_angles, crease_compliance,
    crease_torsional_stiffness)
from origami_mj.mechanics.miura_kinematics import (
    locking_fold_angle, sheet_dimensions, tube_module, tube_module_derivatives, unit_cell)
from origami_mj.patterns.miura import miura_cell

A, B, G = 0.031, 0.025, math.radians(60.0)
THETAS = np.radians([3.0, 20.0, 45.0, 63.0, 85.0])


def test_flat_and_folded_limits():
    c = unit_cell(A, B, G, 0.0)
    assert c["L"] == pytest.approx(B * math.sin(G))
    assert c["W"] == pytest.approx(A)
    assert c["H"] == pytest.approx(0.0, abs=1e-15)
    assert c["V"] == pytest.approx(B * math.cos(G))
    t = tube_module(A, B, G, 0.0, 3)
    assert t["length"] == pytest.approx(2 * 3 * B * math.sin(G))
    assert t["width"] == pytest.approx(0.0, abs=1e-15) and t["volume"] == pytest.approx(0.0, abs=1e-18)
    t = tube_module(A, B, G, math.pi / 2, 3)
    assert t["length"] == pytest.approx(0.0, abs=1e-15)
    assert t["width"] == pytest.approx(2 * A * math.sin(G))


def test_eq_2_1_closed_forms():
    n = 3
    t = tube_module(A, B, G, THETAS, n)
    s, g = np.sin(THETAS), math.sin(G)
    np.testing.assert_allclose(t["length"], 2 * n * B * np.cos(THETAS) * g / np.sqrt(1 - g * g * s * s))
    np.testing.assert_allclose(t["width"], 2 * A * s * g)
    np.testing.assert_allclose(t["volume_eq21"], n * A * A * B * g * g * np.sin(2 * THETAS))
    np.testing.assert_allclose(t["area"], 2 * A * A * s * g * np.sqrt(1 - s * s * g * g))  # Eq. 2.4
    np.testing.assert_allclose(t["volume"], t["area"] * t["length"])


def _tube_polyhedron_volume(a, b, g, theta, n):
    """Divergence-theorem volume of the closed tube built from miura_cell node positions."""
    c = miura_cell(a, b, g, theta)
    cols = 2 * n + 1

    def node(col, r, mirror):
        z = c["H"] if r == 1 else 0.0
        return np.array([col * c["L"], r * c["W"] + (c["V"] if col % 2 else 0.0),
                         -z if mirror else z])

    tris = []
    for mirror in (False, True):
        for col in range(cols - 1):
            for r in range(2):
                p00, p10 = node(col, r, mirror), node(col + 1, r, mirror)
                p01, p11 = node(col, r + 1, mirror), node(col + 1, r + 1, mirror)
                quad = [(p00, p10, p11), (p00, p11, p01)]
                tris += [q if not mirror else q[::-1] for q in quad]
    for col, sgn in ((0, -1), (cols - 1, 1)):  # planar rhombic end caps
        top, bot = node(col, 1, False), node(col, 1, True)
        left, right = node(col, 0, False), node(col, 2, False)
        cap = [(left, bot, right), (left, right, top)]
        tris += [q if sgn > 0 else q[::-1] for q in cap]
    vol = sum(np.dot(p, np.cross(q, r)) for p, q, r in tris) / 6.0
    return abs(vol)


@pytest.mark.parametrize("theta", [0.2, 0.7, 1.1])
@pytest.mark.parametrize("g", [math.radians(40), math.radians(70)])
def test_geometric_volume_is_the_enclosed_volume(theta, g):
    v = _tube_polyhedron_volume(A, B, g, theta, 3)
    t = tube_module(A, B, g, theta, 3)
    assert t["volume"] == pytest.approx(v, rel=1e-10)
    assert t["volume_eq21"] == pytest.approx(v / 2, rel=1e-10)  # the printed Eq. 2.1 is half


def test_tube_derivatives_finite_difference():
    h = 1e-6
    d = tube_module_derivatives(A, B, G, THETAS, 3)
    tp, tm = tube_module(A, B, G, THETAS + h, 3), tube_module(A, B, G, THETAS - h, 3)
    for k in ("length", "width", "volume"):
        np.testing.assert_allclose(d[k], (tp[k] - tm[k]) / (2 * h), rtol=1e-6, atol=1e-12)


@pytest.mark.parametrize("g_deg", [30.0, 60.0, 80.0])
def test_locking_angle_is_45_deg_and_a_maximum(g_deg):
    r = locking_fold_angle(A, B, math.radians(g_deg), 4)
    assert r["numeric"] == pytest.approx(r["closed_form"], abs=1e-6)
    v = lambda t: tube_module(A, B, math.radians(g_deg), t, 4)["volume"]
    h = 1e-3
    assert v(r["numeric"] + h) - 2 * v(r["numeric"]) + v(r["numeric"] - h) < 0


def test_sheet_scales_with_cells():
    s1 = sheet_dimensions(A, B, G, 0.6, 1, 1)
    s = sheet_dimensions(A, B, G, 0.6, 5, 7)
    assert s["length"] == pytest.approx(5 * s1["length"])
    assert s["width"] == pytest.approx(7 * s1["width"])
    assert s["height"] == pytest.approx(s1["height"])
    assert s["width_extent"] - s["width"] == pytest.approx(unit_cell(A, B, G, 0.6)["V"])


def test_invalid_parameters_name_themselves():
    with pytest.raises(ValueError, match="sector_angle"):
        tube_module(A, B, 2.0, 0.3)
    with pytest.raises(ValueError, match="fold_angle"):
        unit_cell(A, B, G, -0.1)
    with pytest.raises(ValueError, match="n="):
        tube_module(A, B, G, 0.3, 0)
    with pytest.raises(ValueError, match="a="):
        unit_cell(-1.0, B, G, 0.3)
    with pytest.raises(ValueError, match="rest_fold_angle"):
        FluidicModule(A, B, G, math.pi / 4)
    with pytest.raises(ValueError, match="pressure"):
        TABLE_2_1["extension"].fold_angle(-1.0)


# ---- crease angles against the 3-D geometry ------------------------------------------

def _dihedral(p, q, u, v):
    e = (q - p) / np.linalg.norm(q - p)
    x, y = u - p, v - p
    x, y = x - x.dot(e) * e, y - y.dot(e) * e
    return math.acos(np.clip(x.dot(y) / np.linalg.norm(x) / np.linalg.norm(y), -1, 1))


@pytest.mark.parametrize("theta", [0.15, 0.6, 1.2])
@pytest.mark.parametrize("g", [math.radians(45), math.radians(65)])
def test_crease_angles_match_geometry(theta, g):
    c = miura_cell(A, B, g, theta)
    P = lambda col, r, s=1: np.array([col * c["L"], r * c["W"] + (c["V"] if col % 2 else 0),
                                      s * (c["H"] if r % 2 else 0)])
    phi1, phi2, phi3 = crease_angles(g, theta)
    assert _dihedral(P(0, 1), P(1, 1), P(0, 0), P(0, 2)) == pytest.approx(phi1, abs=1e-9)
    assert _dihedral(P(0, 0), P(1, 0), P(0, 1), P(0, 1, -1)) == pytest.approx(phi2, abs=1e-9)
    assert _dihedral(P(1, 0), P(1, 1), P(0, 0), P(2, 0)) == pytest.approx(phi3, abs=1e-9)
    # the OCR'd exponent +1/2 would not match (except at the limits)
    literal = 2 * math.asin(math.cos(theta) * math.sqrt(1 - math.sin(theta) ** 2 * math.sin(g) ** 2))
    assert abs(literal - phi3) > 1e-3


def test_crease_angle_derivatives_finite_difference():
    h = 1e-6
    for g in (0.5, 1.2):
        d = crease_angle_derivatives(g, THETAS)
        for i in range(3):
            fd = (crease_angles(g, THETAS + h)[i] - crease_angles(g, THETAS - h)[i]) / (2 * h)
            np.testing.assert_allclose(d[i], fd, rtol=1e-6, atol=1e-8)
    assert crease_angle_derivatives(G, np.array([0.0]))[2][0] == pytest.approx(-2 * math.cos(G))


# ---- free stroke ----------------------------------------------------------------------

@pytest.mark.parametrize("name", ["extension", "contraction"])
def test_virtual_work_residual_is_energy_gradient_and_solution_is_minimum(name):
    m = TABLE_2_1[name]
    p = 34.5e3
    h = 1e-6
    th = np.radians([20.0, 40.0, 60.0, 75.0])
    fd = (m.total_energy(th + h, p) - m.total_energy(th - h, p)) / (2 * h)
    np.testing.assert_allclose(m.residual(th, p), fd, rtol=1e-6, atol=1e-9)
    t = m.fold_angle(p)
    assert abs(m.residual(t, p)) < 1e-9
    h = 1e-4
    assert m.total_energy(t + h, p) - 2 * m.total_energy(t, p) + m.total_energy(t - h, p) > 0
    lo, hi = sorted((m.rest_fold_angle, math.pi / 4))
    assert lo < t < hi  # pressure folds towards, never past, the locking angle


@pytest.mark.parametrize("name", ["extension", "contraction", "parametric"])
def test_free_stroke_monotone_and_bounded(name):
    m = TABLE_2_1[name]
    p = np.array([0.0, 5e3, 20e3, 34.5e3, 1e5, 1e6])
    s = m.free_stroke_curve(p)["free_stroke"]
    assert s[0] == 0.0
    assert np.all(np.diff(s) > 0)  # L grows for extension, W grows for contraction
    assert s[-1] < m.max_free_stroke()
    assert m.free_stroke(1e10) == pytest.approx(m.max_free_stroke(), rel=1e-3)


def test_contraction_type_length_stroke_below_10_percent():
    # Section 2.3.2: contraction types give < 10 % stroke along L (gamma = 60 deg here)
    m = TABLE_2_1["contraction"]
    assert -0.10 < m.free_stroke(34.5e3, direction="length") < 0
    assert -0.10 < m.max_free_stroke(direction="length") < 0


def test_stiffer_creases_reduce_stroke_and_eq21_volume_halves_pressure():
    base = TABLE_2_1["extension"]
    stiff = FluidicModule(base.a, base.b, base.sector_angle, base.rest_fold_angle, 3, 10.0)
    assert stiff.free_stroke(34.5e3) < base.free_stroke(34.5e3)
    half = FluidicModule(base.a, base.b, base.sector_angle, base.rest_fold_angle, 3,
                         volume_model="eq2.1")
    assert half.fold_angle(34.5e3) == pytest.approx(base.fold_angle(17.25e3), abs=1e-10)


def test_crease_compliance_closed_form():
    E, l, d, w, t, span = 20e6, 0.05, 1.0e-3, 4e-3, 2.5e-3, 6e-3
    num, _ = integrate.quad(lambda x: 12 / (E * l * ((d + (t - d) * x / w) if x < w else t) ** 3),
                            0, span, points=[w])
    assert crease_compliance(E, l, d, w, t, span) == pytest.approx(num, rel=1e-9)
    # uniform beam limit and the literal Eq. A.1-A.2 form
    assert crease_compliance(E, l, t, w, t, span) == pytest.approx(12 * span / (E * l * t ** 3))
    k = crease_torsional_stiffness(E, l, d, w, t, span)
    k_lit = crease_torsional_stiffness(E, l, d, w, t, span, moment=0.01, rest_angle=1.0)
    assert k_lit < k
    assert crease_torsional_stiffness(E, l, d, w, t, span, moment=0.01) == pytest.approx(k)
