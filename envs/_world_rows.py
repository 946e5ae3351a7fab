"""Per-world state of the envs held as rows of arrays that a vector env's worlds share.

A vector env's hooks read and write a small state of every world at every step: the
actuator filter's set-points, the step count, the last action. Held as a plain attribute
of each env, reading it for 64 worlds is a Python loop over 64 objects that the physics
has pushed out of the cache, plus a stack (about 1 us per world), and writing it back is
another loop: a tenth of the reservoir env's Python per step. A :class:`WorldRow`
attribute is instead one row of an (N, ...) array. The vector env makes its N envs share
one array per such attribute (:func:`share_rows`), and a hook reads or writes every
world's row in one numpy call (:class:`Rows`, from ``StepBatch.rows``). A single env owns
a one-row array, so it runs the same code.

Assigning the attribute writes into the row; it never rebinds it, so the shared array
always holds every env's state, whatever code (a reset, a hook) set it. Reading the
attribute gives a copy, or a Python number for a scalar, as a plain attribute did.
"""

from __future__ import annotations

import numpy as np


class WorldRow:
    """An env attribute held as a row of a (possibly shared) array of ``dtype``; its
    shape is fixed by the first assignment (a 0-d row for a scalar)."""

    def __init__(self, dtype=np.float64):
        self.dtype = np.dtype(dtype)

    def __set_name__(self, owner, name: str):
        self.name = name
        self.key = "_row" + name if name.startswith("_") else "_row_" + name

    def row(self, env) -> np.ndarray:
        """The env's row itself (a view: writes go into the state)."""
        try:
            return env.__dict__[self.key]
        except KeyError:
            raise AttributeError(f"{type(env).__name__}.{self.name} was never set") from None

    def __get__(self, env, owner=None):
        if env is None:
            return self
        r = self.row(env)
        return r.item() if r.ndim == 0 else r.copy()

    def __set__(self, env, value) -> None:
        v = np.asarray(value, dtype=self.dtype)
        r = env.__dict__.get(self.key)
        if r is None:
            r = env.__dict__[self.key] = np.zeros((1, *v.shape), self.dtype)[0, ...]
        elif r.shape != v.shape:
            raise ValueError(f"{type(env).__name__}.{self.name}: a value of shape {v.shape} "
                             f"cannot replace a row of shape {r.shape}")
        r[...] = v


def world_rows(cls) -> list[WorldRow]:
    """The :class:`WorldRow` attributes of env class ``cls`` (its bases' included)."""
    seen, out = set(), []
    for klass in cls.__mro__:
        for name, attr in vars(klass).items():
            if isinstance(attr, WorldRow) and name not in seen:
                seen.add(name)
                out.append(attr)
    return out


def share_rows(envs) -> None:
    """Make the envs (instances of one class, each row already set) hold every
    :class:`WorldRow` attribute as row i of one (N, ...) array, their values kept."""
    for attr in world_rows(type(envs[0])):
        table = np.stack([attr.row(e) for e in envs])
        for i, e in enumerate(envs):
            e.__dict__[attr.key] = table[i, ...]  # a view, 0-d for a scalar


class Rows:
    """One :class:`WorldRow` attribute of a list of envs as one array: ``table`` holds
    the rows, env k's at ``table[index[k]]`` (``index`` None: the envs are exactly the
    table's rows, in order)."""

    def __init__(self, table: np.ndarray, index: np.ndarray | None):
        self.table, self.index = table, index

    @classmethod
    def of(cls, envs, name: str) -> "Rows":
        """The attribute ``name`` of ``envs``: one table when they share it (a vector
        env's worlds), else a table gathered from their rows (whose writes go back
        through :meth:`set`)."""
        attr = getattr(type(envs[0]), name)
        rows = [attr.row(e) for e in envs]
        base = rows[0].base
        if base is not None and all(r.base is base for r in rows) and base.ndim == rows[0].ndim + 1:
            stride = base.strides[0]
            at = np.array([r.ctypes.data for r in rows]) - base.ctypes.data
            index = at // stride
            if len(index) == len(base) and (index == np.arange(len(base))).all():
                return cls(base, None)
            return cls(base, index)
        return _Scattered(rows)

    def get(self, run: np.ndarray | None = None) -> np.ndarray:
        """(n, ...) a copy of the rows of the envs ``run`` (indices into the list; None:
        all)."""
        if self.index is None:
            return self.table.copy() if run is None else self.table[run]
        return self.table[self.index if run is None else self.index[run]]

    def set(self, values, run: np.ndarray | None = None) -> None:
        """Write ``values`` (n, ...) into the rows of the envs ``run`` (None: all)."""
        if self.index is None:
            if run is None:
                self.table[...] = values
            else:
                self.table[run] = values
        else:
            self.table[self.index if run is None else self.index[run]] = values


class _Scattered(Rows):
    """Rows of envs that do not share one table (envs made apart): read and written one
    env at a time."""

    def __init__(self, rows: list):
        super().__init__(None, None)
        self.rows = rows

    def get(self, run=None) -> np.ndarray:
        sel = self.rows if run is None else [self.rows[i] for i in run]
        return np.stack(sel)

    def set(self, values, run=None) -> None:
        sel = self.rows if run is None else [self.rows[i] for i in run]
        for r, v in zip(sel, values):
            r[...] = v
