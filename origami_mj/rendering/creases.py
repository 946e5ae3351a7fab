"""Colours of a lattice model's picture: creases by role, facets by strain energy.

Crease roles (one colour each, the README's legend):

| role | colour | what |
|---|---|---|
| ``input`` | red | creases of the actuation group named ``input`` (the driven input u) |
| ``feedback`` | blue | creases of any other actuation group (fed-back readout signals) |
| ``sensor`` | green | sensor-only creases: read by the readout, not driven |
| ``fold`` | dark grey | fold creases with no role |
| ``facet`` | light grey | facet diagonals (the "virtual" creases that bend a facet) |
| ``edge`` | dark grey | outline bars that are no hinge's axis |

A role takes the first match in that order. Lines are capsules added to the MuJoCo scene
after ``update_scene`` (``mjv_connector``): drawing only, nothing in the model.

Strain colouring (``color_by='strain'``): each facet's elastic energy (J), its bars' and
hinges' energies split equally between the facets that share them, with the actuated
rest angles phi0 + w tanh(u) of Eq. 5.12 when the controls are given.
"""

from __future__ import annotations

import mujoco
import numpy as np

from origami_mj.patterns.pattern import FACET, FOLD

COLOR_BY = ("role", "strain", "none")
ROLES = ("input", "feedback", "sensor", "fold", "facet", "edge")
ROLE_RGBA = {
    "input": (0.86, 0.16, 0.12, 1.0),
    "feedback": (0.13, 0.36, 0.86, 1.0),
    "sensor": (0.10, 0.60, 0.28, 1.0),
    "fold": (0.30, 0.30, 0.30, 1.0),
    "facet": (0.62, 0.60, 0.56, 1.0),
    "edge": (0.25, 0.25, 0.25, 1.0),
}
ROLE_WIDTH = {"input": 1.0, "feedback": 1.0, "sensor": 0.8, "fold": 0.8, "facet": 0.45,
              "edge": 0.8}
"""Line radius per role, relative to the renderer's crease radius."""
PAPER_RGBA = (0.92, 0.88, 0.78, 1.0)
"""Facet colour when creases carry the colours (role mode)."""


def check_color_by(color_by: str) -> str:
    """Return ``color_by`` if it is one of :data:`COLOR_BY`, else raise ``ValueError``."""
    if color_by not in COLOR_BY:
        raise ValueError(f"color_by={color_by!r} is invalid: must be one of {COLOR_BY}")
    return color_by


def bar_roles(pattern, scene) -> np.ndarray:
    """(nb,) role name of every bar of ``pattern`` under ``scene`` (module docstring)."""
    nb = pattern.n_bars
    hinge_role = np.full(pattern.n_hinges, "fold", dtype=object)
    hinge_role[pattern.hinge_kind == FACET] = "facet"
    if scene.sensors is not None:
        sensed = np.asarray(scene.sensors, dtype=int)
        hinge_role[sensed[pattern.hinge_kind[sensed] == FOLD]] = "sensor"
    for group in scene.actuation:  # inputs last: they win over feedback
        if group.name != "input":
            hinge_role[np.asarray(group.hinges, dtype=int)] = "feedback"
    for group in scene.actuation:
        if group.name == "input":
            hinge_role[np.asarray(group.hinges, dtype=int)] = "input"
    roles = np.full(nb, "edge", dtype=object)
    roles[np.asarray(pattern.hinge_bar, dtype=int)] = hinge_role
    return roles


def role_counts(roles) -> dict:
    """{role: number of bars} for the roles present."""
    return {r: int(np.sum(np.asarray(roles) == r)) for r in ROLES if np.any(np.asarray(roles) == r)}


class CreaseLines:
    """Draws the bars of a pattern as coloured capsules into an ``MjvScene``."""

    def __init__(self, pattern, roles, radius: float, rgba=None):
        self.bars = np.asarray(pattern.bars, dtype=int)
        self.roles = np.asarray(roles, dtype=object)
        self.rgba = np.array([ROLE_RGBA[r] if rgba is None else rgba for r in self.roles],
                             dtype=np.float32)
        self.width = np.array([radius * ROLE_WIDTH[r] for r in self.roles])
        # facets first so that coloured creases are drawn over them where they meet
        self.order = np.argsort([r != "facet" for r in self.roles], kind="stable")

    def add_to(self, scene: mujoco.MjvScene, x: np.ndarray) -> int:
        """Append one capsule per bar at node positions ``x`` (n, 3), m; returns the count."""
        cap = mujoco.mjtGeom.mjGEOM_CAPSULE
        zero3, eye = np.zeros(3), np.eye(3).ravel()
        added = 0
        for b in self.order:
            if scene.ngeom >= scene.maxgeom:
                break
            g = scene.geoms[scene.ngeom]
            mujoco.mjv_initGeom(g, cap, zero3, zero3, eye, self.rgba[b])
            i, j = self.bars[b]
            mujoco.mjv_connector(g, cap, self.width[b], x[i], x[j])
            g.emission = 0.25  # lines keep their colour on the shaded side
            g.segid = scene.ngeom  # segmentation rendering identifies geoms by it
            scene.ngeom += 1
            added += 1
        return added


class FacetEnergy:
    """Per-facet elastic energy (J) of a built lattice model at node positions."""

    def __init__(self, built):
        p = built.pattern
        self.lattice = built.lattice_model()
        self.params = built.params
        faces = np.asarray(p.faces, dtype=int)
        key = {tuple(sorted(map(int, b))): k for k, b in enumerate(p.bars)}
        nf, nb = len(faces), p.n_bars
        share = np.zeros((nf, nb))
        for f, (a, b, c) in enumerate(faces):
            for e in ((a, b), (b, c), (c, a)):
                k = key.get(tuple(sorted(e)))
                if k is not None:
                    share[f, k] = 1.0
        count = share.sum(axis=0)
        self.share = share / np.where(count > 0, count, 1.0)  # split among sharing facets
        self.hinge_bar = np.asarray(p.hinge_bar, dtype=int)
        self.nb = nb

    def rest_angles(self, ctrl=None) -> np.ndarray:
        """Each hinge's rest angle (rad): the model's, plus W tanh(u) (Eq. 5.12) on actuated
        hinges when the controls ``ctrl`` are given."""
        rest = self.params.hinge_rest.copy()
        if ctrl is None:
            return rest
        ch = self.params.hinge_channel
        on = ch >= 0
        rest[on] += self.params.hinge_weight[on] * np.tanh(np.asarray(ctrl)[ch[on]])
        return rest

    def __call__(self, x: np.ndarray, ctrl=None) -> np.ndarray:
        """(nf,) energy of each facet, J, at node positions ``x`` (n, 3) m."""
        e_bar, e_hinge = self.lattice.element_energies(x, self.rest_angles(ctrl))
        per_bar = e_bar + np.bincount(self.hinge_bar, weights=e_hinge, minlength=self.nb)
        return self.share @ per_bar


def colormap_rgb(n: int, name: str = "viridis") -> np.ndarray:
    """(n, 3) uint8 colours of a matplotlib colormap, low to high."""
    import matplotlib

    return (matplotlib.colormaps[name](np.linspace(0.0, 1.0, n))[:, :3] * 255).astype(np.uint8)
