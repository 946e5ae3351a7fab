"""Atomic frame writers: mp4 (H.264), GIF loops and PNG stills.

Each writes to a temporary file beside the target and renames it into place only when
every frame is in, so an interrupted render never leaves a truncated file under the
target's name. The format follows the extension: ``.mp4``, ``.gif`` or ``.png``.
"""

from __future__ import annotations

import os

import numpy as np

from origami_mj.atomic import atomic_path  # the library's one atomic writer

FORMATS = (".mp4", ".gif", ".png")


def _format(path: str) -> str:
    ext = os.path.splitext(path)[1].lower()
    if ext not in FORMATS:
        raise ValueError(f"path={path!r} is invalid: the extension must be one of {FORMATS}")
    return ext


class FrameWriter:
    """``with FrameWriter(path, fps) as w: w.append(frame)`` for mp4 and GIF files.

    GIFs loop forever; their frame time is rounded to 10 ms by the format.
    """

    def __init__(self, path: str, fps: float):
        self.path, self.fps, self.ext = path, float(fps), _format(path)
        if self.ext == ".png":
            raise ValueError(f"path={path!r}: a video needs .mp4 or .gif (write_png for stills)")
        self.frames = 0

    def __enter__(self):
        import imageio.v2 as imageio

        self._atomic = atomic_path(self.path)
        tmp = self._atomic.__enter__()
        if self.ext == ".mp4":
            self._writer = imageio.get_writer(tmp, format="FFMPEG", fps=self.fps,
                                              codec="libx264", quality=7, macro_block_size=8,
                                              ffmpeg_log_level="error")
        else:
            self._writer = imageio.get_writer(tmp, format="GIF", mode="I",
                                              duration=1000.0 / self.fps, loop=0)
        return self

    def append(self, frame: np.ndarray) -> None:
        """Append one RGB frame (height, width, 3; converted to uint8)."""
        self._writer.append_data(np.asarray(frame, dtype=np.uint8))
        self.frames += 1

    def __exit__(self, *exc):
        self._writer.close()
        return self._atomic.__exit__(*exc)


def write_png(path: str, frame: np.ndarray) -> str:
    """Write one (H, W, 3) uint8 frame as a PNG, atomically."""
    import imageio.v2 as imageio

    if _format(path) != ".png":
        raise ValueError(f"path={path!r} is invalid: a still must be a .png")
    with atomic_path(path) as tmp:
        imageio.imwrite(tmp, np.asarray(frame, dtype=np.uint8), format="PNG")
    return path
