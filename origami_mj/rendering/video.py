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
from contextlib import contextmanager

import mujoco
import numpy as np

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


def _render_model(built):
    from origami_mj.mjcf.builder import build

    if built.model.nflex:
        return built.model
    return build(built.pattern, built.scene, draw_facets=True).model


class FrameRenderer:
    """Renders node states of a built model; use as a context manager (frees GL)."""

    def __init__(self, built, width: int = 640, height: int = 480,
                 azimuth: float = 60.0, elevation: float = -35.0, zoom: float = 1.0):
        width, height = check_frame_size(width, height)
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
    frames = check_finite_array("qpos_frames", qpos_frames)
    if frames.ndim != 2 or frames.shape[1] != built.model.nq or len(frames) < 1:
        raise ValueError(f"qpos_frames has shape {frames.shape}: must be (T, {built.model.nq}), "
                         "T >= 1")
    check_positive("fps", fps, unit="frames/s")
    check_frame_size(width, height)
    iterator = frames
    if progress:
        from tqdm import tqdm

        iterator = tqdm(frames, desc="render", unit="frame")
    with FrameRenderer(built, width, height, **camera) as fr, mp4_writer(path, fps) as writer:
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
    frames = check_finite_array("qpos_frames", qpos_frames)
    if frames.ndim != 2 or frames.shape[1] != model.nq or len(frames) < 1:
        raise ValueError(f"qpos_frames has shape {frames.shape}: must be (T, {model.nq}), "
                         "T >= 1")
    check_positive("fps", fps, unit="frames/s")
    width, height = check_frame_size(width, height)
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
        with mp4_writer(path, fps) as writer:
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
