"""Headless rendering (EGL, OSMesa fallback) of origami models to frames and mp4."""

from .video import FrameRenderer, RenderError, write_model_video, write_video

__all__ = ["FrameRenderer", "RenderError", "write_model_video", "write_video"]
