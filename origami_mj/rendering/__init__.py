"""Headless rendering (EGL, OSMesa fallback) of origami models to frames, mp4, GIF, PNG.

``video`` (FrameRenderer, write_video, render_still), ``style`` (floor, sky, lights of the
drawing twin), ``creases`` (colours by role and strain), ``framing`` (fitted, tracking
camera), ``overlay`` (time stamp, live plot), ``gallery`` (the README's pictures).
"""

from .style import PLAIN, RenderStyle
from .video import FrameRenderer, RenderError, render_still, write_model_video, write_video

__all__ = ["PLAIN", "FrameRenderer", "RenderError", "RenderStyle", "render_still",
           "write_model_video", "write_video"]
