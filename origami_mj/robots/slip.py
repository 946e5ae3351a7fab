"""Slip of a crawler's anchors at each anchor switch, from plain arrays (any crawler).

A one-actuator crawler advances only if the anchor that carries it does not move while
the other end is pushed or pulled. The risky moments are the anchor switches: the
snap-through that triggers a switch loads the old anchor hard just before it lets go, and
the new anchor's grip builds up only while its contact force rises. This module measures
how far the anchor that *should* be holding moves in the wrong direction around each
switch. It takes arrays, not a robot, so the Kresling and compliant crawlers (or
measured data) can share it:

* :func:`holding_anchor`: which anchor holds at each sample (largest contact force above
  a floor; -1: none), with short holds (chatter between two pads sharing the load)
  merged into their neighbours;
* :func:`switch_slips`: for each switch at time t_s, the displacement of the old holder
  over [t_s - pre, t_s) and of the new holder over [t_s, t_s + post] (each side clipped
  half-way to the neighbouring switch, so that no motion is counted twice), split into
  the wrong-direction part (``slip``, >= 0) and the net signed displacement.

Units: s, m, N.
"""

from __future__ import annotations

import math

import numpy as np

from origami_mj.patterns.pattern import require

__all__ = ["holding_anchor", "switch_slips", "total_slip"]


def holding_anchor(forces, floor: float = 1e-3, time=None, min_dwell: float = 0.0) -> np.ndarray:
    """Index of the anchor that holds at each sample, -1 where none does.

    Args:
        forces: (T, K) normal contact force of each of K anchors, N.
        floor: N; a largest force below it means no anchor holds (the robot rests on
            frictionless skids or is airborne).
        time: (T,) s, needed when ``min_dwell`` > 0.
        min_dwell: s; a hold shorter than this is given to the preceding holder (the first
            one to the following holder): two pads sharing the load swap the "largest
            force" back and forth every few ms after a jump, which is not a switch.

    Returns:
        (T,) int array.
    """
    f = np.asarray(forces, dtype=float)
    require(f.ndim == 2 and f.shape[0] >= 1 and f.shape[1] >= 1, "forces", f.shape,
            "a (T, K) array with T, K >= 1")
    require(np.all(np.isfinite(f)), "forces", "non-finite values", "finite forces, N")
    require(math.isfinite(floor) and floor >= 0, "floor", floor, ">= 0 N and finite")
    require(math.isfinite(min_dwell) and min_dwell >= 0, "min_dwell", min_dwell, ">= 0 s")
    holder = np.where(f.max(axis=1) > floor, np.argmax(f, axis=1), -1).astype(int)
    if min_dwell == 0 or len(holder) < 2:
        return holder
    require(time is not None, "time", None, "the (T,) sample times when min_dwell > 0")
    t = np.asarray(time, dtype=float)
    require(t.shape == (len(holder),) and np.all(np.diff(t) > 0), "time", t.shape,
            f"({len(holder)},) strictly increasing, s")
    # merge short runs until every run (except possibly a lone one) lasts min_dwell
    while True:
        starts = np.concatenate([[0], np.flatnonzero(np.diff(holder)) + 1])
        ends = np.concatenate([starts[1:], [len(holder)]])
        if len(starts) == 1:
            return holder
        t_end = np.append(t[starts[1:]], t[-1])
        dur = t_end - t[starts]
        short = np.flatnonzero(dur < min_dwell)
        if len(short) == 0:
            return holder
        k = int(short[np.argmin(dur[short])])  # shortest first: stable merging
        fill = holder[starts[k - 1]] if k > 0 else holder[starts[k + 1]]
        holder[starts[k]:ends[k]] = fill


def _wrong(dx, direction):
    """Wrong-direction part of per-sample displacements dx (m, >= 0)."""
    return float(np.sum(np.maximum(0.0, -direction * dx)))


def switch_slips(time, anchor_x, holder, direction: float = 1.0, pre: float = 0.0,
                 post: float = math.inf, names=None, forces=None) -> list:
    """Slip of the holding anchors around each anchor switch.

    Args:
        time: (T,) s, increasing.
        anchor_x: (T, K) position of each anchor along the direction of travel, m.
        holder: (T,) index of the anchor that holds (-1: none), e.g. from
            :func:`holding_anchor`.
        direction: +1 or -1, the direction the crawler should travel; a holding anchor
            moving the other way is slipping.
        pre: s before the switch in which the old holder is watched (clipped half-way to
            the previous switch).
        post: s after the switch in which the new holder is watched (clipped half-way to
            the next switch; ``inf``: up to there).
        names: K anchor names (default "0", "1", ...).
        forces: optional (T, K) contact forces, N. Given, the motion charged at a sample
            is the force-weighted mean of the touching anchors' motion instead of the
            holder's alone: where two pads share the load (the holder flips between them
            on small force differences) the slip then does not depend on which is larger.

    Returns:
        One dict per switch: ``time`` (s), ``from``/``anchor`` (names of the old / new
        holder, "none" for -1), ``slip`` (m, >= 0: wrong-direction travel of the holders,
        summed sample by sample over both sides), ``slip_before``/``slip_after`` (m, the
        two sides), ``net`` (m, signed displacement of the holders over the window, along
        the axis) and ``window`` ([t0, t1], s). A side where no anchor holds contributes 0
        (nothing should be holding there).
    """
    t = np.asarray(time, dtype=float)
    x = np.asarray(anchor_x, dtype=float)
    h = np.asarray(holder)
    require(t.ndim == 1 and len(t) >= 2 and np.all(np.diff(t) > 0), "time", t.shape,
            "a (T,) strictly increasing array with T >= 2, s")
    if x.ndim == 1:
        x = x[:, None]
    require(x.ndim == 2 and x.shape[0] == len(t), "anchor_x", x.shape, f"({len(t)}, K), m")
    require(np.all(np.isfinite(x)), "anchor_x", "non-finite values", "finite positions, m")
    K = x.shape[1]
    require(h.shape == t.shape and np.issubdtype(h.dtype, np.integer)
            and np.all((h >= -1) & (h < K)), "holder", h.shape,
            f"({len(t)},) integers in [-1, {K - 1}]")
    require(direction in (1, -1, 1.0, -1.0), "direction", direction, "+1 or -1")
    require(math.isfinite(pre) and pre >= 0, "pre", pre, ">= 0 s and finite")
    require(post >= 0 and not math.isnan(post), "post", post, ">= 0 s (inf allowed)")
    names = [str(k) for k in range(K)] if names is None else [str(n) for n in names]
    require(len(names) == K, "names", names, f"{K} anchor names")

    def name(k):
        return "none" if k < 0 else names[k]

    # dx[i]: displacement from sample i to i + 1, charged to the holder at sample i
    dx = np.diff(x, axis=0)
    rows = np.arange(len(dx))
    hx = np.where(h[:-1] >= 0, dx[rows, np.maximum(h[:-1], 0)], 0.0)
    if forces is not None:
        f = np.asarray(forces, dtype=float)
        require(f.shape == x.shape and np.all(np.isfinite(f)) and np.all(f >= 0), "forces",
                f.shape, f"({len(t)}, {K}) finite non-negative forces, N")
        fs = f[:-1].sum(axis=1)
        w = np.divide(f[:-1], fs[:, None], out=np.zeros_like(f[:-1]), where=fs[:, None] > 0)
        hx = np.where(h[:-1] >= 0, (w * dx).sum(axis=1), 0.0)
    sw = np.flatnonzero(np.diff(h)) + 1
    out = []
    for n, i in enumerate(sw):
        ts = t[i]
        # neighbouring windows meet at most half-way between switches, so no sample is
        # charged to two switches (a brief intermediate holder would count twice)
        lo = 0 if n == 0 else int(np.searchsorted(t, 0.5 * (t[sw[n - 1]] + ts)))
        hi = len(t) - 1 if n + 1 == len(sw) else int(np.searchsorted(t, 0.5 * (ts + t[sw[n + 1]])))
        i0 = max(lo, int(np.searchsorted(t, ts - pre, side="left")))
        i1 = min(hi, int(np.searchsorted(t, ts + post, side="right")) - 1)
        before, after = hx[i0:i], hx[i:max(i1, i)]
        out.append({
            "time": float(ts), "from": name(int(h[i - 1])), "anchor": name(int(h[i])),
            "slip": _wrong(before, direction) + _wrong(after, direction),
            "slip_before": _wrong(before, direction), "slip_after": _wrong(after, direction),
            "net": float(before.sum() + after.sum()),
            "window": [float(t[i0]), float(t[max(i1, i)])],
        })
    return out


def total_slip(slips) -> float:
    """Sum of the ``slip`` of a :func:`switch_slips` list, m."""
    return float(sum(s["slip"] for s in slips))
