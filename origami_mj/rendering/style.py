"""The look of a picture: floor, sky, lights and render quality, added to a drawing twin.

Every effect is MuJoCo's own MJCF (``texture builtin="checker"/"gradient"``, a skybox, a
headlight, ``visual/quality``), written into the MJCF text of a *drawing twin* only: the
simulation's model is never touched, and the twin keeps its qpos layout (a floor, a light
and assets add no joint). :func:`style_xml` does the edit; :class:`RenderStyle` says what.

The floor is a checkerboard of ``grid`` metre squares (default 10 mm) with a thin line on
every square's edge, so lengths can be read off a picture: a caption states the square.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass, replace

import numpy as np

QUALITIES = ("fast", "high")


@dataclass(frozen=True)
class RenderStyle:
    """What a frame shows besides the model (lengths in m).

    floor: a checker floor under the model (a visual plane, no collision) unless the
        model has a ground plane already, which then gets the checker material.
    grid: side of one floor square, m (> 0, finite).
    sky: a light vertical gradient behind the model instead of black.
    shadows: the key light casts shadows (costly in software GL; see docs/lab-log.md).
    samples: multisample anti-aliasing samples (0 = off; costly in software GL).
    """

    floor: bool = True
    grid: float = 0.01
    sky: bool = True
    shadows: bool = False
    samples: int = 0

    def __post_init__(self):
        if not (isinstance(self.grid, (int, float)) and math.isfinite(self.grid)
                and self.grid > 0):
            raise ValueError(f"grid={self.grid!r} is invalid: must be > 0 and finite (m)")
        if int(self.samples) != self.samples or not 0 <= self.samples <= 16:
            raise ValueError(f"samples={self.samples!r} is invalid: must be an integer "
                             "in [0, 16]")

    def replace(self, **changes) -> "RenderStyle":
        """A copy of this style with the given fields changed."""
        return replace(self, **changes)


PLAIN = RenderStyle(floor=False, sky=False)
"""The old look: the model alone on black (the cheapest frame)."""


def named_style(quality: str) -> RenderStyle:
    """``'fast'``: floor and sky, no shadows, no anti-aliasing (software GL: ~30 fps at
    640x480); ``'high'``: with shadows and 4x multisampling (the gallery's)."""
    if quality == "fast":
        return RenderStyle()
    if quality == "high":
        return RenderStyle(shadows=True, samples=4)
    raise ValueError(f"quality={quality!r} is invalid: must be one of {QUALITIES}")


def _child(parent: ET.Element, tag: str, first: bool = False) -> ET.Element:
    el = parent.find(tag)
    if el is None:
        el = ET.Element(tag)
        if first:
            parent.insert(0, el)
        else:
            parent.append(el)
    return el


def _fmt(values) -> str:
    return " ".join(f"{float(v):.6g}" for v in np.ravel(values))


def style_xml(xml: str, style: RenderStyle, center, extent: float,
              floor_z: float | None = None) -> str:
    """The MJCF text ``xml`` with ``style``'s floor, sky, lights and quality added.

    Args:
        xml: an MJCF document (a drawing twin's: it is not meant to be simulated).
        style: what to add.
        center: (3,) centre of the model, m (the key light aims at it).
        extent: the model's size, m (light distance, floor size, clipping planes).
        floor_z: height of a new floor plane, m (default: just under ``center`` minus
            ``extent``); ignored when the model has a plane geom named ``ground``.
    """
    root = ET.fromstring(xml)
    center = np.asarray(center, dtype=float)
    extent = float(extent)
    visual = _child(root, "visual")
    quality = _child(visual, "quality")
    quality.set("shadowsize", "4096" if style.shadows else "0")
    quality.set("offsamples", str(int(style.samples)))
    # crease lines are thin capsules: a coarse tessellation looks the same and is faster
    quality.set("numslices", "10")
    quality.set("numstacks", "4")
    # a soft headlight fills the shadows; the key light gives shape
    head = _child(visual, "headlight")
    head.set("ambient", "0.28 0.28 0.28")
    head.set("diffuse", "0.35 0.35 0.35")
    head.set("specular", "0.05 0.05 0.05")
    vmap = _child(visual, "map")
    vmap.set("znear", "0.001")  # fractions of the extent: a small model is not clipped
    vmap.set("shadowclip", "2")
    asset = _child(root, "asset")
    world = root.find("worldbody")
    if style.sky:
        ET.SubElement(asset, "texture", {
            "name": "_sky", "type": "skybox", "builtin": "gradient", "rgb1": "0.98 0.98 1",
            "rgb2": "0.72 0.79 0.88", "width": "64", "height": "64"})
    if style.floor:
        ET.SubElement(asset, "texture", {
            "name": "_grid", "type": "2d", "builtin": "checker", "mark": "edge",
            "rgb1": "0.93 0.93 0.91", "rgb2": "0.85 0.86 0.86", "markrgb": "0.55 0.57 0.6",
            "width": "256", "height": "256"})
        # one texture repeat holds 2 x 2 squares; texuniform repeats per metre
        rep = 1.0 / (2.0 * style.grid)
        ET.SubElement(asset, "material", {
            "name": "_floor", "texture": "_grid", "texrepeat": _fmt([rep, rep]),
            "texuniform": "true", "reflectance": "0"})
        ground = [g for g in world.iter("geom")
                  if g.get("type") == "plane" and g.get("name") == "ground"]
        if ground:
            for g in ground:
                g.set("material", "_floor")
                g.attrib.pop("rgba", None)
        else:
            z = center[2] - extent if floor_z is None else float(floor_z)
            size = max(10 * extent, 20 * style.grid)
            ET.SubElement(world, "geom", {
                "name": "_floor", "type": "plane", "size": _fmt([size, size, 1]),
                "pos": _fmt([center[0], center[1], z]), "material": "_floor",
                "contype": "0", "conaffinity": "0", "group": "0"})
    for light in world.findall("light"):
        world.remove(light)
    key = center + extent * np.array([1.5, -2.0, 6.0])
    ET.SubElement(world, "light", {
        "name": "_key", "pos": _fmt(key), "dir": _fmt(center - key), "directional": "true",
        "diffuse": "0.55 0.55 0.55", "specular": "0.1 0.1 0.1",
        "castshadow": "true" if style.shadows else "false"})
    return ET.tostring(root, encoding="unicode")


def styled_model(xml: str, style: RenderStyle, floor_z: float | None = None):
    """Compile ``xml`` with ``style`` added: a drawing twin of any MJCF model (same qpos
    layout). The key light and floor are placed from the model's own ``stat`` centre
    and extent; ``floor_z`` (m) overrides the floor height."""
    from origami_mj.mjcf.builder import compile_model

    plain = compile_model(xml)
    center, extent = np.array(plain.stat.center), float(plain.stat.extent)
    twin = compile_model(style_xml(xml, style, center, extent, floor_z))
    if twin.nq != plain.nq:
        raise RuntimeError("the styled twin's qpos layout differs from the model's")
    return twin


def crawler_twin(crawler, style: RenderStyle | None = None):
    """Styled drawing twin of a one-actuator crawler: the Kresling crawler with every
    crease and the pipe (floor just under the pipe), or the compliant crawler (its
    ground gets the checker floor). Same qpos layout as ``crawler.model``."""
    import dataclasses

    style = RenderStyle() if style is None else style
    spec = crawler.spec
    if hasattr(spec, "pipe_radius"):  # the Kresling module
        from origami_mj.robots.kresling_crawler.model import build_kresling_module

        _, xml = build_kresling_module(dataclasses.replace(spec, drawing=True))
        floor = None if spec.pipe_radius is None else -spec.pipe_radius - 0.004
        return styled_model(xml, style, floor_z=floor)
    return styled_model(crawler.xml, style)
