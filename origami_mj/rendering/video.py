"""Headless rendering of origami models to frames and mp4.

OpenGL backend: MuJoCo picks it from ``MUJOCO_GL`` when ``mujoco`` is first imported;
``import origami_mj`` sets ``MUJOCO_GL=egl`` when the variable is unset and no display is
present (Mesa's software EGL works without a GPU). For OSMesa set ``MUJOCO_GL=osmesa``
before starting Python; the ``origami-mj render`` command falls back to it by itself
(it re-runs in a fresh process when an EGL context cannot be created).

Frames come from a *drawing twin*: the model's MJCF recompiled with the physics-free
facet flex, a checker floor, a sky and lights (:mod:`~origami_mj.rendering.style`), with
crease lines coloured by role or facets by strain energy
(:mod:`~origami_mj.rendering.creases`). It has the same qpos layout as the simulated
model, which is never changed, so rendering costs the simulation nothing. The camera is
fitted to the model on the first frame and follows it (:mod:`~origami_mj.rendering.
framing`).
"""

from __future__ import annotations

import os
from contextlib import contextmanager

import mujoco
import numpy as np

from .creases import PAPER_RGBA, CreaseLines, FacetEnergy, bar_roles, check_color_by, colormap_rgb
from .framing import auto_azimuth, check_size, fit_view
from .style import RenderStyle, style_xml
from .writers import FrameWriter, write_png
from origami_mj.atomic import atomic_path, prepare_output
from origami_mj.validation import MAX_FRAME, check_count, check_finite_array, check_positive


class RenderError(RuntimeError):
    """No OpenGL context could be created (see the module docstring for backends)."""


def check_frame_size(width, height) -> tuple[int, int]:
    """Frame size in pixels, each in [1, MAX_FRAME], or ValueError/TypeError."""
    return (check_count("width", width, minimum=1, maximum=MAX_FRAME),
            check_count("height", height, minimum=1, maximum=MAX_FRAME))


@contextmanager
def mp4_writer(path: str, fps: float, macro_block_size: int = 8):
    """An imageio H.264 writer whose file appears at ``path`` only once it is complete.

    imageio leaves its writer open when the ``with`` body raises (ffmpeg then finishes
    the file at garbage collection, after any cleanup); this closes it first, then
    :func:`origami_mj.atomic.atomic_path` removes the partial file.
    """
    import imageio.v2 as imageio

    check_positive("fps", fps, unit="frames/s")
    with atomic_path(path) as tmp:
        writer = imageio.get_writer(tmp, fps=fps, codec="libx264", quality=7,
                                    macro_block_size=macro_block_size, ffmpeg_log_level="error")
        try:
            yield writer
        finally:
            writer.close()


def launch_viewer(model: mujoco.MjModel, data: mujoco.MjData):
    """``mujoco.viewer.launch_passive``, or RenderError when there is no display (GLFW
    would otherwise end the interpreter rather than raise)."""
    if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        raise RenderError("render_mode='human' needs a display (DISPLAY and WAYLAND_DISPLAY "
                          "are unset); use render_mode='rgb_array' headless")
    import mujoco.viewer

    return mujoco.viewer.launch_passive(model, data)


def _twin_xml(built, style: RenderStyle, color_by: str) -> str:
    """MJCF of the drawing twin: ``built`` with its facet flex, coloured for ``color_by``
    and with ``style``'s floor, sky and lights. Same bodies and joints as ``built``."""
    import xml.etree.ElementTree as ET

    from origami_mj.mjcf.builder import mjcf_xml

    root = ET.fromstring(mjcf_xml(built.pattern, built.scene, built.params, draw_facets=True))
    flex = root.find("deformable/flex")
    nodes = built.pattern.nodes
    ext = float(np.ptp(nodes, axis=0).max())
    if color_by != "none":
        # a thin sheet, so that crease lines on both of its sides show (drawing only)
        flex.set("radius", f"{min(float(flex.get('radius', 0.005)), 0.0015 * ext):.6g}")
    if color_by == "role":
        flex.set("rgba", " ".join(f"{c:g}" for c in PAPER_RGBA))
    elif color_by == "strain":
        # one texture coordinate per facet; the texture is a colormap along u
        nf = len(built.pattern.faces)
        flex.set("material", "_strain")
        flex.set("texcoord", " ".join(f"{(i + 0.5) / nf:.6g} 0.5" for i in range(nf)))
        flex.set("elemtexcoord", " ".join(f"{i} {i} {i}" for i in range(nf)))
        flex.attrib.pop("rgba", None)
        asset = root.find("asset")
        if asset is None:
            asset = ET.SubElement(root, "asset")
        ET.SubElement(asset, "texture", {"name": "_cmap", "type": "2d", "builtin": "flat",
                                         "width": str(_TEXELS * nf), "height": "2",
                                         "rgb1": "1 1 1"})
        ET.SubElement(asset, "material", {"name": "_strain", "texture": "_cmap"})
    floor_z = None
    if not built.scene.contact:  # a visual floor a little below the sheet
        floor_z = float(nodes[:, 2].min() - 0.25 * ext)
    return style_xml(ET.tostring(root, encoding="unicode"), style, nodes.mean(axis=0), ext,
                     floor_z)


STRAIN_DECADES = 3.0
"""Strain colouring spans this many decades of energy below the top of the scale."""
_TEXELS = 4
"""Texels per facet in the strain texture: a facet's texture coordinate falls in the
middle of its own texels, so texture filtering never mixes two facets' colours."""


class FrameRenderer:
    """Renders node states of a built model; use as a context manager (frees GL).

    Frames come from a drawing twin (the same bodies and joints plus the facet flex,
    floor, sky and lights of ``style``): the simulation's model is never changed.

    Args:
        built: the :class:`~origami_mj.mjcf.builder.BuiltModel` whose states are drawn.
        width, height: pixels (integers in [1, 8192]).
        azimuth, elevation: camera direction, deg; azimuth None: of 30, 60 and 90 deg
            off the model's longest horizontal axis, the one whose first frame shows
            the most model.
        zoom: > 1 moves the camera closer than the fitted distance.
        style: a :class:`RenderStyle` (default: floor and sky, no shadows, no AA);
            :data:`~origami_mj.rendering.style.PLAIN` is the old black background.
        color_by: 'role' (creases coloured by role, see
            :mod:`~origami_mj.rendering.creases`), 'strain' (facets coloured by their
            elastic energy, viridis, log scale over
            :data:`STRAIN_DECADES` decades) or 'none' (one colour, flex edges).
        fill: fraction of the half-frame the model reaches on the first frame (the
            view is centred on the model's projection); the camera keeps that distance
            and follows the nodes' bounding box (a tracking camera).
        strain_scale: energy (J) at the top of the colour scale; None: each frame's
            largest facet energy.
    """

    def __init__(self, built, width: int = 640, height: int = 480,
                 azimuth: float | None = None, elevation: float = -35.0, zoom: float = 1.0,
                 style: RenderStyle | None = None, color_by: str = "role",
                 fill: float = 0.9, strain_scale: float | None = None):
        check_size(width, height)
        check_color_by(color_by)
        if not (np.isfinite(zoom) and zoom > 0):
            raise ValueError(f"zoom={zoom!r} is invalid: must be > 0 and finite")
        if not (np.isfinite(fill) and 0 < fill <= 1):
            raise ValueError(f"fill={fill!r} is invalid: must be in (0, 1]")
        if strain_scale is not None and not (np.isfinite(strain_scale) and strain_scale > 0):
            raise ValueError(f"strain_scale={strain_scale!r} is invalid: must be > 0 J")
        self.built = built
        self.style = RenderStyle() if style is None else style
        self.color_by = color_by
        self.width, self.height = int(width), int(height)
        from origami_mj.mjcf.builder import compile_model

        self.model = compile_model(_twin_xml(built, self.style, color_by))
        if self.model.nq != built.model.nq:
            raise RuntimeError("the drawing twin's qpos layout differs from the model's")
        self.model.vis.global_.offwidth = max(self.model.vis.global_.offwidth, width)
        self.model.vis.global_.offheight = max(self.model.vis.global_.offheight, height)
        self._cmap = None
        if color_by == "strain":
            tid = self.model.texture("_cmap").id
            adr, nc = self.model.tex_adr[tid], self.model.tex_nchannel[tid]
            self._cmap = (tid, adr, nc)
            self._energy = FacetEnergy(built)
            self.strain_scale = strain_scale
        self.data = mujoco.MjData(self.model)
        import gc

        gc.collect()  # finalise unclosed renderers (and their GL contexts) before ours
        try:
            self.renderer = mujoco.Renderer(self.model, height=height, width=width,
                                            max_geom=10000)
        except Exception as exc:  # backend-specific errors
            raise RenderError(
                f"cannot create an OpenGL context with MUJOCO_GL="
                f"{os.environ.get('MUJOCO_GL', '(unset)')!r}: {exc}. Install the EGL/OSMesa "
                "libraries (the README's set-up does) or set MUJOCO_GL=osmesa") from exc
        self.option = mujoco.MjvOption()
        self.option.flags[mujoco.mjtVisFlag.mjVIS_FLEXFACE] = True
        self.option.flags[mujoco.mjtVisFlag.mjVIS_FLEXEDGE] = color_by == "none"
        self.option.flags[mujoco.mjtVisFlag.mjVIS_FLEXVERT] = False
        ext = float(np.ptp(built.pattern.nodes, axis=0).max())
        self.lines = None
        if color_by != "none":
            roles = bar_roles(built.pattern, built.scene)
            radius = max(0.0035 * ext, 2.0 * float(self.model.flex_radius[0]))
            self.lines = CreaseLines(built.pattern, roles, radius,
                                     rgba=(0.2, 0.2, 0.22, 1.0) if color_by == "strain" else None)
        self.camera = mujoco.MjvCamera()
        self.camera.type = mujoco.mjtCamera.mjCAMERA_FREE
        self.camera.azimuth = np.nan if azimuth is None else float(azimuth)
        self.camera.elevation = elevation
        self.zoom = float(zoom)
        self.fill = float(fill)
        self.camera.distance = 1.9 * ext / zoom  # refitted on the first frame
        self._fitted = False

    def node_positions(self) -> np.ndarray:
        """(n, 3) node positions of the last drawn state, m."""
        n = self.built.pattern.n_nodes
        return self.data.xpos[1:1 + n]

    def _set_colors(self, x, ctrl) -> None:
        tid, adr, nc = self._cmap
        e = self._energy(x, ctrl)
        top = self.strain_scale or float(e.max())
        # log scale: facet energies in one frame span two to three decades
        ratio = np.clip(e / top, 10.0 ** -STRAIN_DECADES, 1.0) if top > 0 else None
        level = (np.zeros_like(e) if ratio is None
                 else 1.0 + np.log10(ratio) / STRAIN_DECADES)
        # facet i owns texels [4 i, 4 i + 4) of the texture (see _TEXELS)
        rgb = colormap_rgb(256)[np.round(level * 255).astype(int)]
        tex = np.full((2, _TEXELS * len(e), nc), 255, dtype=np.uint8)
        tex[..., :3] = np.repeat(rgb, _TEXELS, axis=0)[None]
        self.model.tex_data[adr:adr + tex.size] = tex.ravel()
        mujoco.mjr_uploadTexture(self.model, self.renderer._mjr_context, tid)

    def render_qpos(self, qpos: np.ndarray, ctrl=None) -> np.ndarray:
        """(height, width, 3) uint8 frame of the state ``qpos`` (``ctrl``: the controls,
        for the actuated rest angles in strain colouring)."""
        self.data.qpos[:] = qpos
        mujoco.mj_forward(self.model, self.data)  # a render before forward is black
        x = self.node_positions()
        lo, hi = x.min(axis=0), x.max(axis=0)
        if not self._fitted:
            self._fit(x)
        # tracking: the aim keeps its place relative to the nodes' bounding box
        self.camera.lookat[:] = (lo + hi) / 2 + self._offset
        if self._cmap is not None:
            self._set_colors(x, ctrl)
        self.renderer.update_scene(self.data, camera=self.camera, scene_option=self.option)
        if self.lines is not None:
            self.lines.add_to(self.renderer.scene, x)
        return self.renderer.render().copy()

    def _fit(self, x) -> None:
        """Aim and distance for the nodes ``x``; an automatic azimuth is the candidate
        (30, 60 or 90 deg off the longest horizontal axis) whose frame shows the most
        model (segmentation-measured)."""
        import gc

        # no garbage collection while the candidates are measured: a finalised Renderer
        # of an earlier frame frees its GL context, which can leave ours not current for
        # one render and mis-score a candidate (seen once per suite run: 0.31 of the frame
        # against 0.37)
        was = gc.isenabled()
        gc.disable()
        try:
            self._fit_candidates(x)
        finally:
            if was:
                gc.enable()

    def _fit_candidates(self, x) -> None:
        lo, hi = x.min(axis=0), x.max(axis=0)
        if self.camera.azimuth == self.camera.azimuth:  # given (not nan)
            candidates = [float(self.camera.azimuth)]
        else:
            base = auto_azimuth(x, offset=-90.0)  # along the longest axis
            candidates = [base + a for a in (30.0, 60.0, 90.0)]
        best = None
        for az in candidates:
            self.camera.azimuth = az
            lookat, d = fit_view(x, az, self.camera.elevation,
                                 float(self.model.vis.global_.fovy),
                                 self.width / self.height, self.fill)
            self._offset = lookat - (lo + hi) / 2
            self.camera.lookat[:] = lookat
            self.camera.distance = d / self.zoom
            if len(candidates) == 1:
                break
            score = self._fraction()
            if best is None or score > best[0]:
                best = (score, az, self._offset.copy(), self.camera.distance)
        if best is not None:
            _, self.camera.azimuth, self._offset, self.camera.distance = best
        self._fitted = True

    def _fraction(self) -> float:
        r = self.renderer
        r.enable_segmentation_rendering()
        try:
            r.update_scene(self.data, camera=self.camera, scene_option=self.option)
            if self.lines is not None:
                self.lines.add_to(r.scene, self.node_positions())
            seg = r.render()
        finally:
            r.disable_segmentation_rendering()
        objid, objtype = seg[..., 0], seg[..., 1]
        background = objid == -1
        floor = np.zeros_like(background)
        for name in ("_floor", "ground"):
            try:
                gid = self.model.geom(name).id
            except KeyError:
                continue
            floor |= (objtype == int(mujoco.mjtObj.mjOBJ_GEOM)) & (objid == gid)
        return float(np.mean(~(background | floor)))

    def model_fraction(self, qpos: np.ndarray) -> float:
        """Fraction of the frame's pixels that show the model at ``qpos`` (not the floor,
        not the sky), from MuJoCo's segmentation rendering."""
        self.render_qpos(qpos)
        return self._fraction()

    def close(self) -> None:
        """Release the MuJoCo renderer and its GL context."""
        self.renderer.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def write_video(path: str, built, qpos_frames: np.ndarray, fps: float = 30.0,
                width: int = 640, height: int = 480, progress: bool = False,
                ctrl_frames=None, overlay=None, **renderer) -> str:
    """Render ``qpos_frames`` (T, nq) of ``built`` to ``path`` (.mp4, or .gif: a loop).

    Args:
        fps: frames per second of the file (> 0).
        ctrl_frames: (T, nu) controls of each frame (strain colouring's rest angles).
        overlay: an :class:`~origami_mj.rendering.overlay.Overlay` (time stamp, plot).
        renderer: :class:`FrameRenderer` keywords (azimuth, elevation, zoom, style,
            color_by, fill, strain_scale); the camera follows the nodes.
    """
    check_size(width, height, fps)
    frames = check_finite_array("qpos_frames", qpos_frames)
    if frames.ndim != 2 or frames.shape[1] != built.model.nq or len(frames) == 0:
        raise ValueError(f"qpos_frames has shape {frames.shape}: must be (T, {built.model.nq})"
                         " with T >= 1")
    if renderer.get("color_by") == "strain" and renderer.get("strain_scale") is None:
        renderer["strain_scale"] = strain_scale(built, frames, ctrl_frames)
    iterator = enumerate(frames)
    if progress:
        from tqdm import tqdm

        iterator = tqdm(iterator, total=len(frames), desc="render", unit="frame")
    with FrameRenderer(built, width, height, **renderer) as fr, FrameWriter(path, fps) as w:
        for k, q in iterator:
            img = fr.render_qpos(q, None if ctrl_frames is None else ctrl_frames[k])
            w.append(img if overlay is None else overlay.apply(k, img))
    return path


def strain_scale(built, qpos_frames, ctrl_frames=None, q: float = 99.0) -> float:
    """A colour scale for a whole video: the ``q``-th percentile of the facet energies
    over the frames, J (1e-12 when they are all zero)."""
    energy = FacetEnergy(built)
    adr = built.node_qpos_address()
    ref = built.pattern.nodes
    es = []
    for k, qp in enumerate(np.asarray(qpos_frames, dtype=float)):
        x = ref + np.where(adr >= 0, qp[np.maximum(adr, 0)], 0.0)
        es.append(energy(x, None if ctrl_frames is None else ctrl_frames[k]))
    top = float(np.percentile(np.concatenate(es), q))
    return top if top > 0 else 1e-12


def render_still(path: str, built, qpos, width: int = 640, height: int = 480, ctrl=None,
                 overlay=None, frame_index: int = 0, **renderer) -> str:
    """One frame of the state ``qpos`` as a PNG at ``path`` (keywords as write_video's)."""
    check_size(width, height)
    with FrameRenderer(built, width, height, **renderer) as fr:
        img = fr.render_qpos(np.asarray(qpos, dtype=float), ctrl)
    if overlay is not None:
        img = overlay.apply(frame_index, img)
    return write_png(path, img)


def _visible_points(model, data) -> np.ndarray:
    """Centres +- bounding radius along x, y, z of the drawn, non-plane geoms, m."""
    keep = ((model.geom_type != int(mujoco.mjtGeom.mjGEOM_PLANE))
            & (model.geom_rgba[:, 3] > 0) & (model.geom_group < 3))
    if not np.any(keep):
        return data.xpos[1:]
    c, r = data.geom_xpos[keep], model.geom_rbound[keep][:, None]
    return np.concatenate([c + r * e for e in np.vstack([np.eye(3), -np.eye(3)])])


def write_model_video(path: str, model: mujoco.MjModel, qpos_frames: np.ndarray,
                      fps: float = 30.0, width: int = 640, height: int = 480,
                      lookat=None, distance: float | None = None, azimuth: float = 90.0,
                      elevation: float = -20.0, track_body: str | None = None,
                      overlay=None, fill: float = 0.9) -> str:
    """Render qpos frames of any model with a free camera to .mp4 or .gif (headless).

    ``track_body`` keeps that body at the centre of the view; otherwise the camera looks
    at ``lookat`` or, unset, follows the visible geoms (a tracking camera). An unset
    ``distance`` is fitted on the first frame so that every visible geom's bounding
    sphere lies within ``fill`` of the half-frame (:func:`fit_view`; planes excluded).
    For a floor and sky, compile the model from :func:`~origami_mj.rendering.style.
    style_xml` of its MJCF first.
    """
    check_size(width, height, fps)
    frames = check_finite_array("qpos_frames", qpos_frames)
    if frames.ndim != 2 or frames.shape[1] != model.nq or len(frames) < 1:
        raise ValueError(f"qpos_frames has shape {frames.shape}: must be (T, {model.nq}), "
                         "T >= 1")
    prepare_output(path)
    model.vis.global_.offwidth = max(model.vis.global_.offwidth, width)
    model.vis.global_.offheight = max(model.vis.global_.offheight, height)
    data = mujoco.MjData(model)
    try:
        renderer = mujoco.Renderer(model, height=height, width=width)
    except Exception as exc:  # backend-specific errors
        raise RenderError(f"cannot create an OpenGL context: {exc}") from exc
    cam = mujoco.MjvCamera()
    mujoco.mjv_defaultFreeCamera(model, cam)
    cam.azimuth, cam.elevation = azimuth, elevation
    if distance is not None:
        cam.distance = distance
    if lookat is not None:
        cam.lookat[:] = lookat
    body = model.body(track_body).id if track_body else None
    try:
        with FrameWriter(path, fps) as writer:
            for k, q in enumerate(frames):
                data.qpos[:] = q
                mujoco.mj_forward(model, data)
                follow = lookat is None and body is None
                if follow or (k == 0 and distance is None):
                    pts = _visible_points(model, data)
                    box = (pts.min(axis=0) + pts.max(axis=0)) / 2
                if k == 0 and (distance is None or follow):
                    look, d = fit_view(pts, azimuth, elevation,
                                       float(model.vis.global_.fovy), width / height, fill)
                    offset = look - box
                    if distance is None:
                        cam.distance = d
                if follow:  # tracking: the aim keeps its place relative to the geoms
                    cam.lookat[:] = box + offset
                if body is not None:
                    cam.lookat[:] = data.xpos[body]
                renderer.update_scene(data, camera=cam)
                img = renderer.render()
                writer.append(img if overlay is None else overlay.apply(k, img))
    finally:
        renderer.close()
    return path
