"""Headless rendering of origami models to frames and mp4.

OpenGL backend: MuJoCo picks it from ``MUJOCO_GL`` when ``mujoco`` is first imported;
``import origami_mj`` sets ``MUJOCO_GL=egl`` when the variable is unset and no display is
present (Mesa's software EGL works without a GPU). For OSMesa set ``MUJOCO_GL=osmesa``
before starting Python; the ``origami-mj render`` command falls back to it by itself
(it re-runs in a fresh process when an EGL context cannot be created).

Facets are drawn by the model's physics-free flex as shaded surfaces with the crease
lines on top; a simulation model built without it (``draw_facets=False``, the fast
choice) is rendered through a twin model with the flex, which has the same qpos layout.
The camera frames the pattern and follows its centroid.
"""

from __future__ import annotations

import os

import mujoco
import numpy as np


class RenderError(RuntimeError):
    """No OpenGL context could be created (see the module docstring for backends)."""


def _render_model(built):
    from origami_mj.mjcf.builder import build

    if built.model.nflex:
        return built.model
    return build(built.pattern, built.scene, draw_facets=True).model


class FrameRenderer:
    """Renders node states of a built model; use as a context manager (frees GL)."""

    def __init__(self, built, width: int = 640, height: int = 480,
                 azimuth: float = 60.0, elevation: float = -35.0, zoom: float = 1.0):
        self.built = built
        self.model = _render_model(built)
        self.model.vis.global_.offwidth = max(self.model.vis.global_.offwidth, width)
        self.model.vis.global_.offheight = max(self.model.vis.global_.offheight, height)
        self.data = mujoco.MjData(self.model)
        try:
            self.renderer = mujoco.Renderer(self.model, height=height, width=width)
        except Exception as exc:  # backend-specific errors
            raise RenderError(
                f"cannot create an OpenGL context with MUJOCO_GL="
                f"{os.environ.get('MUJOCO_GL', '(unset)')!r}: {exc}. Install the EGL/OSMesa "
                "libraries (the README's set-up does) or set MUJOCO_GL=osmesa") from exc
        self.option = mujoco.MjvOption()
        self.option.flags[mujoco.mjtVisFlag.mjVIS_FLEXFACE] = True
        self.option.flags[mujoco.mjtVisFlag.mjVIS_FLEXEDGE] = True
        self.option.flags[mujoco.mjtVisFlag.mjVIS_FLEXVERT] = False
        self.camera = mujoco.MjvCamera()
        self.camera.type = mujoco.mjtCamera.mjCAMERA_FREE
        self.camera.azimuth = azimuth
        self.camera.elevation = elevation
        ext = float(np.ptp(built.pattern.nodes, axis=0).max())
        self.camera.distance = 1.9 * ext / zoom

    def render_qpos(self, qpos: np.ndarray) -> np.ndarray:
        """(height, width, 3) uint8 frame of the state ``qpos``."""
        self.data.qpos[:] = qpos
        mujoco.mj_forward(self.model, self.data)  # a render before forward is black
        nodes = self.built.pattern.nodes.copy()
        self.camera.lookat[:] = self.data.xpos[1:1 + len(nodes)].mean(axis=0)
        self.renderer.update_scene(self.data, camera=self.camera, scene_option=self.option)
        return self.renderer.render().copy()

    def close(self) -> None:
        self.renderer.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def write_video(path: str, built, qpos_frames: np.ndarray, fps: float = 30.0,
                width: int = 640, height: int = 480, progress: bool = False,
                **camera) -> str:
    """Render ``qpos_frames`` (T, nq) of ``built`` to an H.264 mp4 at ``path``.

    ``camera``: :class:`FrameRenderer`'s azimuth, elevation (deg) and zoom; the camera
    follows the nodes' centroid."""
    import imageio.v2 as imageio

    frames = np.asarray(qpos_frames, dtype=float)
    if frames.ndim != 2 or frames.shape[1] != built.model.nq:
        raise ValueError(f"qpos_frames has shape {frames.shape}: must be (T, {built.model.nq})")
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    iterator = frames
    if progress:
        from tqdm import tqdm

        iterator = tqdm(frames, desc="render", unit="frame")
    with FrameRenderer(built, width, height, **camera) as fr, imageio.get_writer(
            path, fps=fps, codec="libx264", quality=7, macro_block_size=8) as writer:
        for q in iterator:
            writer.append_data(fr.render_qpos(q))
    return path


def write_model_video(path: str, model: mujoco.MjModel, qpos_frames: np.ndarray,
                      fps: float = 30.0, width: int = 640, height: int = 480,
                      lookat=None, distance: float | None = None, azimuth: float = 90.0,
                      elevation: float = -20.0, track_body: str | None = None) -> str:
    """Render qpos frames of any model with a free camera to mp4 (headless).

    ``track_body`` keeps that body at the centre of the view; otherwise the camera looks
    at ``lookat`` (default: the model's centre) from ``distance`` (default: 1.5 extents).
    """
    import imageio.v2 as imageio

    frames = np.asarray(qpos_frames, dtype=float)
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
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
        with imageio.get_writer(path, fps=fps, codec="libx264", quality=7,
                                macro_block_size=8) as writer:
            for q in frames:
                data.qpos[:] = q
                mujoco.mj_forward(model, data)
                if body is not None:
                    cam.lookat[:] = data.xpos[body]
                renderer.update_scene(data, camera=cam)
                writer.append_data(renderer.render())
    finally:
        renderer.close()
    return path
