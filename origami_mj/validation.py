"""Argument checks shared by the public entry points.

Each raises the project's standard error: ``ValueError`` (or ``TypeError`` for a value
of the wrong kind) naming the parameter, the value given and the valid range, e.g.
``rows=0 is invalid: must be an integer >= 2``. They return the value converted
(``int``, ``float``, a numpy array), so a caller writes ``n = check_count("n", n)``.
"""

from __future__ import annotations

import math
import numbers

import numpy as np

#: the largest frame side rendered offscreen, pixels
MAX_FRAME = 8192
#: work arrays larger than this are refused before they are allocated (see check_memory)
MEMORY_LIMIT_BYTES = 2 * 1024 ** 3


def require(condition: bool, name: str, value, valid: str) -> None:
    """Raise the project's standard ValueError for a bad parameter."""
    if not condition:
        raise ValueError(f"{name}={value!r} is invalid: must be {valid}")


def _short(value) -> str:
    text = repr(value)
    return text if len(text) <= 80 else text[:77] + "..."


def check_number(name: str, value) -> float:
    """A real number (not a bool, a string or an array), as float; may be inf or NaN."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name}={_short(value)} is invalid: must be a real number, "
                        f"not {type(value).__name__}")
    return float(value)


def check_real(name: str, value, lo: float = -math.inf, hi: float = math.inf,
               lo_open: bool = False, hi_open: bool = False, allow_inf: bool = False,
               unit: str = "") -> float:
    """A finite real number in the interval [lo, hi] (open ends as asked), as float.

    ``allow_inf`` accepts +inf or -inf when the interval reaches it (a disabled bound).
    """
    v = check_number(name, value)
    ok = not math.isnan(v) and (allow_inf or math.isfinite(v))
    ok = ok and (v > lo if lo_open else v >= lo) and (v < hi if hi_open else v <= hi)
    if not ok:
        left = "(" if lo_open or lo == -math.inf else "["
        right = ")" if hi_open or hi == math.inf else "]"
        kind = "a number" if allow_inf else "a finite number"
        rng = f"{left}{lo:g}, {hi:g}{right}"
        raise ValueError(f"{name}={_short(value)} is invalid: must be {kind} in {rng}"
                         + (f" {unit}" if unit else ""))
    return v


def check_positive(name: str, value, allow_inf: bool = False, unit: str = "") -> float:
    """A number > 0 (finite unless ``allow_inf``)."""
    return check_real(name, value, 0.0, math.inf, lo_open=True, allow_inf=allow_inf,
                      unit=unit)


def check_count(name: str, value, minimum: int = 0, maximum: int | None = None) -> int:
    """An integer (Python or numpy; not a bool, not a float) in [minimum, maximum]."""
    valid = f"an integer >= {minimum}" + (f" and <= {maximum}" if maximum is not None else "")
    if isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{name}={value!r} is invalid: must be {valid}, not bool")
    if not isinstance(value, numbers.Integral):
        kind = ValueError if isinstance(value, numbers.Real) else TypeError
        raise kind(f"{name}={_short(value)} is invalid: must be {valid}")
    v = int(value)
    if v < minimum or (maximum is not None and v > maximum):
        raise ValueError(f"{name}={v!r} is invalid: must be {valid}")
    return v


def check_finite_array(name: str, value, shape: tuple | None = None) -> np.ndarray:
    """A float array with every entry finite (and of ``shape``, if given)."""
    if isinstance(value, (str, bytes)):
        raise TypeError(f"{name}={_short(value)} is invalid: must be an array of numbers")
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise TypeError(f"{name}={_short(value)} is invalid: must be an array of numbers "
                        f"({exc})") from None
    if shape is not None and arr.shape != tuple(shape):
        raise ValueError(f"{name} has shape {arr.shape}: must be {tuple(shape)}")
    if not np.all(np.isfinite(arr)):
        bad = np.argwhere(~np.isfinite(arr))[0].tolist() if arr.ndim else []
        raise ValueError(f"{name} is invalid: it has non-finite entries (first at index "
                         f"{bad}); every entry must be finite")
    return arr


def check_indices(name: str, value, n: int, what: str = "index",
                  unique: bool = False) -> np.ndarray:
    """A 1-D integer index array into range(n), as int array.

    A boolean array is refused rather than read as the indices 0 and 1 (pass
    ``np.flatnonzero(mask)``), and so are non-integral numbers.
    """
    arr = np.asarray(value)
    if arr.dtype == bool:
        raise TypeError(f"{name} is a boolean array: must be {what} indices in [0, {n - 1}] "
                        f"(for a mask use np.flatnonzero({name}))")
    if arr.ndim > 1:
        raise ValueError(f"{name} has shape {arr.shape}: must be a 1-D list of {what} indices")
    arr = arr.reshape(-1)
    if arr.size and not np.issubdtype(arr.dtype, np.integer):
        try:
            f = arr.astype(float)
        except (TypeError, ValueError):
            raise TypeError(f"{name}={_short(value)} is invalid: must be {what} indices "
                            f"(integers in [0, {n - 1}])") from None
        if not np.all(np.isfinite(f)) or np.any(f != np.round(f)):
            raise ValueError(f"{name}={_short(value)} is invalid: must be {what} indices "
                             f"(integers in [0, {n - 1}])")
        arr = f
    idx = arr.astype(int)
    if idx.size and (idx.min() < 0 or idx.max() >= n):
        bad = int(idx.min() if idx.min() < 0 else idx.max())
        raise ValueError(f"{name} has a {what} outside [0, {n - 1}] ({bad})")
    if unique and len(np.unique(idx)) != idx.size:
        raise ValueError(f"{name} lists a {what} twice")
    return idx


def check_memory(what: str, nbytes: float, limit: float = MEMORY_LIMIT_BYTES) -> None:
    """Refuse work whose arrays would need more than ``limit`` bytes, with the estimate."""
    if not nbytes <= limit:
        raise ValueError(f"{what} would need about {nbytes / 1024 ** 3:.2f} GiB of memory, "
                         f"more than the {limit / 1024 ** 3:.2f} GiB limit: make it smaller")


#: the largest length a pattern generator accepts, m: well past any origami, and far from
#: where squares of lengths (bar lengths, areas) overflow float64
MAX_LENGTH = 1e6
#: the smallest, m: a nanometre; squares of smaller lengths underflow toward zero
MIN_LENGTH = 1e-9
#: peak memory per node of building a crease pattern (nodes, bars, hinges, faces and the
#: edge dictionary of build_topology), bytes; measured ~2.7 kB at 150 x 150 nodes
PATTERN_BYTES_PER_NODE = 3000


def check_length(name: str, value, maximum: float = MAX_LENGTH) -> float:
    """A length in [MIN_LENGTH, maximum] m."""
    return check_real(name, value, MIN_LENGTH, maximum, unit="m")


def check_angle(name: str, value, lo: float, hi: float, lo_open: bool = True,
                hi_open: bool = True, note: str = "") -> float:
    """An angle in rad within the interval given (open ends by default)."""
    try:
        return check_real(name, value, lo, hi, lo_open=lo_open, hi_open=hi_open, unit="rad")
    except ValueError as exc:
        raise ValueError(f"{exc}{note}") from None


def check_pattern_size(what: str, n_nodes: int) -> None:
    """Refuse a pattern whose construction would exhaust memory, with the estimate."""
    check_memory(f"{what} ({n_nodes} nodes)", float(n_nodes) * PATTERN_BYTES_PER_NODE)
