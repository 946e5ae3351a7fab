"""Any crease pattern a user hands over, as a :class:`~origami_mj.patterns.pattern.
CreasePattern`: a pattern itself, a FOLD document (dict) or a ``.fold`` path."""

from __future__ import annotations

import os

from .fold_import import from_fold
from .pattern import CreasePattern

__all__ = ["as_pattern"]


def as_pattern(source, *, name: str = "pattern", frame=None, scale=None) -> CreasePattern:
    """``source`` as a crease pattern: a :class:`CreasePattern` as it is, a FOLD
    document (a dict) or a path to a ``.fold`` file through
    :func:`~origami_mj.patterns.from_fold` (with ``frame`` and ``scale``: the frame to
    read and metres per file unit, see there).

    Raises ``ValueError`` naming the argument ``name`` for anything else, and
    :func:`from_fold`'s errors for a bad file.
    """
    if isinstance(source, CreasePattern):
        if frame is not None or scale is not None:
            raise ValueError(f"frame={frame!r}, scale={scale!r} are invalid with a "
                             f"CreasePattern {name}: they apply to FOLD files only (None)")
        return source
    if isinstance(source, (str, os.PathLike)) and not os.path.isfile(source):
        raise ValueError(f"{name}={os.fspath(source)!r} is invalid: no such file; must be a "
                         "CreasePattern, a FOLD document (dict) or a path to a .fold file")
    if isinstance(source, (dict, str, os.PathLike)):
        return from_fold(source, frame=frame, scale=scale)
    raise ValueError(f"{name}={type(source).__name__} is invalid: must be a CreasePattern, "
                     "a FOLD document (dict) or a path to a .fold file")
