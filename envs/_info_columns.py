"""What the batched env hooks share: step infos held as columns, and state read from N
worlds at once.

A vector env's step used to build one info dict per world and merge them key by key
(Gymnasium's ``VectorEnv._add_info``), and every world computed its observation and
reward with its own small numpy calls. The batched hooks (:class:`~origami_mj.envs.
_native.NativeStepping`) compute them for all stepped worlds with one numpy call per
quantity; :class:`InfoColumns` holds the infos as one array per key, which the vector
env hands on in Gymnasium's batched form and a single env (N = 1, the same code) turns
back into its dict.
"""

from __future__ import annotations

import numpy as np



def stack(arrays) -> np.ndarray:
    """``np.stack(arrays)`` for arrays of one shape (at least 1-D): a concatenation and
    a reshape, a third of ``np.stack``'s cost for 64 small arrays (it checks and expands
    every element)."""
    a0 = arrays[0]
    if np.ndim(a0) == 0:
        return np.array(arrays)
    return np.concatenate(arrays).reshape(len(arrays), *np.shape(a0))


def hold_rows(rows: np.ndarray, nstep: int) -> np.ndarray:
    """(n, nstep, k) read-only view of the C-contiguous float64 ``rows`` (n, k): each
    world's control row held for ``nstep`` physics steps (stride 0, nothing copied; the
    ndarray constructor costs a sixth of ``np.broadcast_to``)."""
    rows = np.ascontiguousarray(rows, dtype=np.float64)
    n, k = rows.shape
    view = np.ndarray((n, nstep, k), np.float64, rows, 0, (rows.strides[0], 0, 8))
    view.flags.writeable = False
    return view


class InfoColumns:
    """Step infos of n worlds, one array per key (row i: world i).

    ``add(name, values, mask=None, as_list=False)``: ``values`` has n rows; ``mask``
    (bool, n) marks the worlds that have the key (None: all); ``as_list``: a single env
    reports the row as a list (else a row of a 2-D column is an array, a scalar a Python
    number or the object itself).
    """

    def __init__(self, n: int):
        self.n = int(n)
        self.cols: dict[str, tuple[np.ndarray, np.ndarray | None, bool]] = {}

    def add(self, name: str, values, mask=None, as_list: bool = False) -> None:
        v = values if isinstance(values, np.ndarray) else np.asarray(values)
        if len(v) != self.n:
            raise ValueError(f"info column {name!r} has {len(v)} rows: must have {self.n}")
        self.cols[name] = (v, None if mask is None else np.asarray(mask, dtype=bool), as_list)

    def world(self, i: int) -> dict:
        """World i's info as a single env reports it."""
        out = {}
        for k, (v, m, as_list) in self.cols.items():
            if m is not None and not m[i]:
                continue
            x = v[i]
            if as_list:
                out[k] = x.tolist()
            elif isinstance(x, np.ndarray):
                out[k] = x.copy()
            elif isinstance(x, np.generic):
                out[k] = x.item()
            else:
                out[k] = x
        return out

    def scatter(self, infos: dict, rows: np.ndarray | None, num_envs: int) -> dict:
        """Write the columns into Gymnasium's vector info form (``infos[k]``: an array
        over all ``num_envs`` worlds, ``infos["_" + k]``: which have it), these worlds
        being ``rows`` of the vector env (None: all of them, in order)."""
        every = rows is None or len(rows) == num_envs  # all stepped (rows: 0..n-1, sorted)
        if rows is None and any(m is not None for _, m, _ in self.cols.values()):
            rows = np.arange(num_envs)
        # the "_k" masks of the columns every world has: rows of one array
        full_masks = iter(np.ones((len(self.cols), num_envs), dtype=bool)) if every else None
        for k, (v, m, _) in self.cols.items():
            if every and m is None:
                # the column is the vector info as it stands (a fresh array per step)
                infos[k] = v
                infos["_" + k] = next(full_masks)
                continue
            if v.dtype == object:
                full = np.full(num_envs, None, dtype=object)
            else:
                full = np.zeros((num_envs, *v.shape[1:]), dtype=v.dtype)
            mask = np.zeros(num_envs, dtype=bool)
            if m is None:
                full[rows] = v
                mask[rows] = True
            else:
                full[rows[m]] = v[m]
                mask[rows[m]] = True
            infos[k] = full
            infos["_" + k] = mask
        return infos
