"""Frames of any MuJoCo model from an env's state: a free camera, optionally a drawing twin.

:class:`~origami_mj.rendering.video.FrameRenderer` draws the lattice models (it needs the
pattern for the crease colours and the fitted camera). The one-actuator crawlers are
plate-and-tendon or linkage models with no lattice: :class:`ModelFrameRenderer` draws
them from MuJoCo's own geoms, from a drawing twin with the same qpos layout when the
scene has one (every crease and the pipe wall, drawing-only parts), with the camera's
look-at on ``track_body`` when given.
"""

from __future__ import annotations

import mujoco
import numpy as np

from .framing import check_size

__all__ = ["ModelFrameRenderer"]


class ModelFrameRenderer:
    """RGB frames (height, width, 3) uint8 of ``model`` at given qpos.

    Args:
        model: the simulated model (its qpos layout is the frames').
        width, height: frame size, pixels.
        camera: attributes of ``mujoco.MjvCamera`` (azimuth, elevation in degrees,
            distance in m, lookat) over MuJoCo's default free camera.
        render_model: a drawing twin with the same qpos layout (None: ``model``).
        track_body: name of the body the camera looks at (None: fixed look-at).
    """

    def __init__(self, model: mujoco.MjModel, width: int, height: int,
                 camera: dict | None = None, render_model: mujoco.MjModel | None = None,
                 track_body: str | None = None):
        check_size(width, height)
        self.model = render_model if render_model is not None else model
        if self.model.nq != model.nq:
            raise ValueError(f"render_model has nq={self.model.nq}: must equal the model's "
                             f"nq={model.nq} (a drawing twin of the same joints)")
        self.data = mujoco.MjData(self.model)
        self.model.vis.global_.offwidth = max(self.model.vis.global_.offwidth, int(width))
        self.model.vis.global_.offheight = max(self.model.vis.global_.offheight, int(height))
        from .video import RenderError

        try:
            self.renderer = mujoco.Renderer(self.model, int(height), int(width))
        except Exception as exc:  # backend-specific errors
            raise RenderError(f"cannot create an OpenGL context: {exc}") from exc
        self.camera = mujoco.MjvCamera()
        mujoco.mjv_defaultFreeCamera(self.model, self.camera)
        for k, v in (camera or {}).items():
            setattr(self.camera, k, v)
        self._body = self.model.body(track_body).id if track_body else None

    def render_qpos(self, qpos: np.ndarray) -> np.ndarray:
        """The frame of the model at ``qpos`` (nq,)."""
        self.data.qpos[:] = qpos
        mujoco.mj_kinematics(self.model, self.data)
        if self._body is not None:
            self.camera.lookat[:] = self.data.xpos[self._body]
        self.renderer.update_scene(self.data, camera=self.camera)
        return self.renderer.render().copy()

    def close(self) -> None:
        """Free the OpenGL context."""
        self.renderer.close()
