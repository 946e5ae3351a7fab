"""The Miura tube's stiffness parameters of Appendix A: facet modulus, crease moments,
the bar and hinge stiffnesses of the block-force model.

Table A.1 gives k^c / a and k^f / a for four designs; the dog-bone modulus E is not printed,
so :func:`appendix_a_modulus` reads it back from the table through Eq. A.4 (the two
sector angles give the same E: the reading is checked). :func:`appendix_a_stiffness`
assigns every bar and hinge of a :func:`~origami_mj.mechanics.fluidic_block_force.
miura_tube` pattern its stiffness (SI: N/m for bars, N m/rad for hinges).
"""

from __future__ import annotations

import math

import numpy as np

from ..patterns.pattern import FOLD, CreasePattern, require

__all__ = ["APPENDIX_A_E", "TABLE_A_1", "appendix_a_crease_stiffness", "appendix_a_modulus", "appendix_a_moment_per_length", "appendix_a_stiffness"]


def _facet_quads(pattern: CreasePattern):
    """(a-bar pair, b-bar pair, diagonal bar) index triples of every parallelogram facet."""
    index = {tuple(sorted(e)): i for i, e in enumerate(pattern.bars.tolist())}
    ncol = pattern.n_nodes // 4
    quads = []
    for c in range(ncol - 1):
        p, q = 4 * c, 4 * (c + 1)
        for s0, s1 in ((0, 1), (1, 2), (0, 3), (3, 2)):
            p00, p10, p11, p01 = p + s0, q + s0, q + s1, p + s1
            diag = index.get(tuple(sorted((p00, p11))), index.get(tuple(sorted((p10, p01)))))
            quads.append(([index[tuple(sorted((p00, p01)))], index[tuple(sorted((p10, p11)))]],
                          [index[tuple(sorted((p00, p10)))], index[tuple(sorted((p01, p11)))]],
                          diag))
    return quads


TABLE_A_1 = {
    (20.0, 77.9): {"kc_per_a": 3.9, "kf_per_a": 103.3},
    (20.0, 88.0): {"kc_per_a": 3.8, "kf_per_a": 103.3},
    (60.0, 1.0): {"kc_per_a": 4.5, "kf_per_a": 139.8},
    (60.0, 77.9): {"kc_per_a": 3.9, "kf_per_a": 139.8},
}
"""Table A.1 (a = 31 mm, b = 25 mm), keyed (gamma deg, theta0 deg): k^c / a and k^f / a.

Read as N/rad (k in N m/rad divided by the straight-crease length a in m); the k^s rows
(1.4e-3, 8.5e-3) are not used (their normalisation is not recoverable from the OCR)."""


def appendix_a_modulus(a: float = 0.031, b: float = 0.025,
                       sector_angle: float = math.radians(60.0), kf_per_a: float = 139.8,
                       t_f: float = 0.004, nu: float = 0.45, sf: float = 10.0) -> float:
    """Facet modulus E (Pa) from Table A.1's k^f / a by inverting Eq. A.4.

    k_f = SF E t_f^3 / (12 (1 - nu^2)) (l_d / t_f)^(1/3), l_d of Eq. A.7, k_f = kf_per_a x a.
    The dog-bone test data (Appendix A's Figure 4) are not in the text, so E is read back
    from the table; the gamma = 20 and 60 deg columns give the same E (33.8 / 33.7 MPa).
    """
    for name, v in (("a", a), ("b", b), ("kf_per_a", kf_per_a), ("t_f", t_f), ("sf", sf)):
        require(math.isfinite(v) and v > 0, name, v, "a positive value (SI units)")
    require(math.isfinite(nu) and 0 <= nu < 0.5, "nu", nu, "a Poisson's ratio in [0, 0.5)")
    l_d = math.sqrt(a * a + b * b - 2 * a * b * math.cos(sector_angle))
    return kf_per_a * a / (sf * t_f ** 3 / (12 * (1 - nu * nu)) * (l_d / t_f) ** (1.0 / 3.0))


APPENDIX_A_E = appendix_a_modulus()
"""E = 33.7 MPa (Pa): Table A.1's gamma = 60 deg k^f / a through Eq. A.4."""

# Table 2.1, parametric-study column: crease thickness t_c1 = 1 mm (d_i of Eq. A.3),
# groove width w_c1 = 4 mm (w_i), facet thickness t_f = 4 mm (t_i)
_GROOVE = {"d": 1e-3, "w": 4e-3, "t": 4e-3}


def _straight_rest_fold(sector_angle, rest_fold_angle):
    """pi - phi_3(theta0): how far the straight (a) crease is folded from flat, rad."""
    from .fluidic_free_stroke import crease_angles

    return float(math.pi - crease_angles(sector_angle, rest_fold_angle)[2])


def appendix_a_moment_per_length(E: float | None = None, d: float = _GROOVE["d"],
                                 w: float = _GROOVE["w"], t: float = _GROOVE["t"],
                                 span: float | None = None) -> float:
    """The applied moment per unit crease length m = M / l of Eqs. A.1-A.2, N m/m.

    The text does not print M ("chosen such that it creates crease deformations of the
    same order as seen in finite element simulations"); it is solved here from Table A.1's
    gamma = 20 deg, theta0 = 88 deg entry (k^c / a = 3.8 N/rad), the most folded one:
    m = phi0 / (1 / k' - c'), c' = l C of :func:`crease_compliance`. About 76 N m/m
    (M = 2.35 N m on a 31 mm crease). The other three Table A.1 entries are then
    predictions (3.87, 4.49, 3.95 against the printed 3.9, 4.5, 3.9; tested).
    """
    from .fluidic_free_stroke import crease_compliance

    E = APPENDIX_A_E if E is None else E
    span = w if span is None else span
    c = crease_compliance(E, 1.0, d, w, t, span)
    phi0 = _straight_rest_fold(math.radians(20.0), math.radians(88.0))
    k = TABLE_A_1[(20.0, 88.0)]["kc_per_a"]
    require(1.0 / k > c, "E", E, "a modulus for which the groove alone is stiffer than Table A.1's k^c")
    return phi0 / (1.0 / k - c)


def appendix_a_crease_stiffness(sector_angle: float, rest_fold_angle: float, *,
                                E: float | None = None, d: float = _GROOVE["d"],
                                w: float = _GROOVE["w"], t: float = _GROOVE["t"],
                                span: float | None = None,
                                moment_per_length: float | None = None,
                                linear: bool = False) -> float:
    """Crease torsional stiffness per unit crease length k' = k_c / l of Eqs. A.1-A.3, N/rad.

    Appendix A.1 as printed:
        k_c = M / phi(w)                                              (A.1)
        phi(w) = int_0^b M / (E I(x)) dx + phi0                       (A.2)
        I(x) = l (d + (t - d) x / w)^3 / 12 on [0, w], l t^3 / 12 on [w, b]   (A.3)
    so k_c = M / (M C + phi0) with C = int dx / (E I) (closed form in
    :func:`origami_mj.mechanics.fluidic_free_stroke.crease_compliance`); per unit length,
    with m = M / l and c' = l C, k' = 1 / (c' + phi0 / m).

    Reading of the OCR-damaged parts (stated, tested against Table A.1):
      * Eq. A.3's two cases are run together in the OCR; read as above (a V-groove whose
        thickness grows linearly from d at the crease line to t at x = w, then uniform).
      * d, w, t are Table 2.1's parametric-study t_c1 = 1 mm, w_c1 = 4 mm, t_f = 4 mm; the
        cantilever length b_i (``span``, not printed) is taken as w, the groove only.
      * phi0, "the resting crease dihedral angle", enters as the rest fold of the
        straight crease measured from flat, pi - phi_3(theta0) (0 for a flat sheet) -
        the only reading under which k falls as theta0 grows, as the table does.
      * E: :data:`APPENDIX_A_E` (Table A.1's k_f via Eq. A.4); M (per length): not
        printed, :func:`appendix_a_moment_per_length` (fitted to one table entry).
    ``linear=True`` drops phi0 (k' = 1 / c', 4.49 N/rad): the theta0 -> 0 limit, which
    is Table A.1's theta0 = 1 deg entry (4.5).
    """
    from .fluidic_free_stroke import crease_compliance

    require(math.isfinite(sector_angle) and 0 < sector_angle < math.pi / 2, "sector_angle",
            sector_angle, "in (0, pi/2) rad")
    require(math.isfinite(rest_fold_angle) and 0 <= rest_fold_angle <= math.pi / 2,
            "rest_fold_angle", rest_fold_angle, "in [0, pi/2] rad")
    E = APPENDIX_A_E if E is None else E
    span = w if span is None else span
    c = crease_compliance(E, 1.0, d, w, t, span)
    if linear:
        return 1.0 / c
    m = appendix_a_moment_per_length(E, d, w, t, span) if moment_per_length is None \
        else moment_per_length
    require(math.isfinite(m) and m > 0, "moment_per_length", m, "a positive moment per length, N")
    return 1.0 / (c + _straight_rest_fold(sector_angle, rest_fold_angle) / m)


def _tube_rest_fold_angle(pattern, a, sector_angle):
    """theta0 of a :func:`miura_tube` pattern from its middle-row height H = a sin(g) sin(t)."""
    return math.asin(min(1.0, abs(float(pattern.nodes[1, 2])) / (a * math.sin(sector_angle))))


def appendix_a_stiffness(pattern: CreasePattern, a: float, b: float, sector_angle: float,
                         E: float = APPENDIX_A_E, nu: float = 0.45, t_f: float = 0.004,
                         sf: float = 10.0, k_crease_per_length: float | None = None) -> dict:
    """Lambda_s (per bar, N/m) and Lambda_b (per hinge, N m/rad) of Appendix A.

    ``k_crease_per_length`` None: :func:`appendix_a_crease_stiffness` (Eqs. A.1-A.3) at the
    pattern's rest fold angle (read from its geometry) with this E.
    Returns dict with ``bar`` (nb,), ``hinge`` (nh,) and the per-facet values ``k_a``,
    ``k_b``, ``k_d`` (N/m), ``k_f`` (N m/rad) and ``l_d`` (m).
    """
    for name, v in (("E", E), ("t_f", t_f), ("sf", sf), ("a", a), ("b", b)):
        require(math.isfinite(v) and v > 0, name, v, "a positive value (SI units)")
    require(math.isfinite(nu) and 0 <= nu < 0.5, "nu", nu, "a Poisson's ratio in [0, 0.5)")
    if k_crease_per_length is None:
        k_crease_per_length = appendix_a_crease_stiffness(
            sector_angle, _tube_rest_fold_angle(pattern, a, sector_angle), E=E)
    require(math.isfinite(k_crease_per_length) and k_crease_per_length >= 0,
            "k_crease_per_length", k_crease_per_length, ">= 0 N/rad")
    s = 1.0 - nu * nu
    area_b = t_f * (a * a - nu * b * b) / (2 * a * s)
    area_a = t_f * (b * b - nu * a * a) / (2 * b * s)
    area_d = nu * t_f * (a * a + b * b) ** 1.5 / (2 * a * b * s)
    require(area_a > 0 and area_b > 0, "a/b", a / b,
            f"in (sqrt(nu), 1/sqrt(nu)) = ({math.sqrt(nu):.3f}, {1 / math.sqrt(nu):.3f}) so "
            "that Eq. A.6's bar areas are positive")
    l_d = math.sqrt(a * a + b * b - 2 * a * b * math.cos(sector_angle))
    k_a, k_b = E * area_a / a, E * area_b / b
    k_d = E * area_d / l_d if nu > 0 else 0.0
    k_f = sf * E * t_f ** 3 / (12 * s) * (l_d / t_f) ** (1.0 / 3.0)
    bar = np.zeros(pattern.n_bars)
    for a_bars, b_bars, diag in _facet_quads(pattern):
        bar[a_bars] += k_a
        bar[b_bars] += k_b
        bar[diag] += k_d
    lengths = pattern.bar_lengths()[pattern.hinge_bar]
    hinge = np.where(pattern.hinge_kind == FOLD, k_crease_per_length * lengths, k_f)
    return {"bar": bar, "hinge": hinge, "k_a": k_a, "k_b": k_b, "k_d": k_d, "k_f": k_f,
            "l_d": l_d, "k_crease_per_length": float(k_crease_per_length)}
