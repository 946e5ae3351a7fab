"""Command-line options of the picture-making commands, validated in one place.

    add_view_args(parser)            # --width --height --fps --camera --color-by --quality --overlay
    kw = view_kwargs(args)           # FrameRenderer keywords; ValueError on a bad value
"""

from __future__ import annotations

import argparse
import math

from origami_mj.rendering.creases import COLOR_BY
from origami_mj.rendering.framing import check_size, parse_camera
from origami_mj.rendering.style import QUALITIES, named_style

OVERLAYS = ("none", "time", "plot")


def add_view_args(p: argparse.ArgumentParser, fps: bool = True) -> None:
    """Add the view options (``--width``, ``--height``, ``--fps`` unless ``fps=False``,
    ``--camera``, ``--color-by``, ``--quality``, ``--overlay``) to parser ``p``."""
    p.add_argument("--width", type=int, default=640, help="frame width, pixels")
    p.add_argument("--height", type=int, default=480, help="frame height, pixels")
    if fps:
        p.add_argument("--fps", type=float, default=30.0, help="frames per second (> 0)")
    p.add_argument("--camera", default="auto",
                   help="'auto' (fitted, tracking), a preset (iso, front, side, top) or "
                        "'AZIMUTH,ELEVATION' in degrees")
    p.add_argument("--color-by", choices=COLOR_BY, default="role",
                   help="role: creases coloured by role; strain: facets by elastic energy; "
                        "none: one colour")
    p.add_argument("--quality", choices=QUALITIES, default="fast",
                   help="fast: floor and sky; high: also shadows and 4x anti-aliasing")
    p.add_argument("--overlay", choices=OVERLAYS, default="none",
                   help="time: a time stamp; plot: also a live plot beside the view")


def view_kwargs(args) -> dict:
    """FrameRenderer keywords from parsed options (ValueError names a bad option)."""
    fps = getattr(args, "fps", None)
    if fps is not None and not (math.isfinite(fps) and fps > 0):
        raise ValueError(f"--fps={fps!r} is invalid: must be > 0 and finite")
    try:
        check_size(args.width, args.height)
    except ValueError as exc:
        raise ValueError(f"--{exc}") from None
    kw = {"style": named_style(args.quality), "color_by": args.color_by}
    if args.camera != "auto":
        try:
            kw["azimuth"], kw["elevation"] = parse_camera(args.camera)
        except ValueError as exc:
            raise ValueError(f"--{exc}") from None
    return kw
