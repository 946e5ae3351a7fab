"""Strict JSON of the library's reports and records: no ``NaN``, no ``Infinity``.

Python's ``json`` writes a non-finite float as ``NaN`` or ``Infinity``, which is not JSON
(other readers refuse it). Every report and record goes through :func:`json_safe` first:
a non-finite number becomes ``None`` (``null``), numpy scalars and arrays become Python
numbers and lists, tuples become lists. The caller says why a value is ``null`` where it
matters (e.g. ``"mse": null`` beside ``"diverged": "..."``).
"""

from __future__ import annotations

import json
import math

import numpy as np

__all__ = ["json_safe", "json_text"]


def json_safe(x):
    """A copy of ``x`` that strict JSON can hold (NaN/inf -> None, numpy -> Python)."""
    if isinstance(x, dict):
        return {k: json_safe(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [json_safe(v) for v in x]
    if isinstance(x, np.ndarray):
        return json_safe(x.tolist())
    if isinstance(x, np.generic):
        x = x.item()
    if isinstance(x, float) and not math.isfinite(x):
        return None
    return x


def json_text(x, indent: int | None = None) -> str:
    """``x`` as strict JSON text (:func:`json_safe` first; never NaN or Infinity)."""
    return json.dumps(json_safe(x), indent=indent, allow_nan=False)
