"""Figure 3.5: gait-length maps of the two-segment Kresling module over (lambda_I, lambda_II, L0).

For every combination lambda_I >= lambda_II (Section 3.4.3) the Appendix B sweeps of
two Kresling segments (N sides, side P, the same L0 = L_(0)) are traced and the
actuation cycle built (:func:`origami_mj.mechanics.equilibrium_path.actuation_cycle`).
The normalized gait length is gait / l_t,min. Each result is classified as

    "ok"                      one jump each way, a closed four-phase cycle
    "fewer_than_two_jumps"    a sweep without a jump (case (i) of Figure 3.5(b))
    "more_than_two_jumps"     a sweep with several jumps (case (ii))
    "equal_angle_ratios"      lambda_I = lambda_II (case (iii): no usable cycle)
    "monostable"              a segment has no second stable state (no sweep possible)
    "no_cycle"                two jumps, but the cycle does not close / wrong order

:func:`gait_sweep` writes each result as one JSON line as soon as it is computed, keyed
by the parameters, and on a later call skips the keys already in the file, so an
interrupted sweep resumes where it stopped. A tqdm bar shows progress.

Units: lengths m (the records also carry them in m), angle ratios dimensionless.
"""

from __future__ import annotations

import json
import math
import os

import numpy as np

from origami_mj.atomic import append_line, save_figure

from ..patterns.pattern import require
from .equilibrium_path import actuation_cycle, stretch_and_compress
from .kresling_energy import KreslingSegment

__all__ = ["FAILURE_MODES", "sweep_key", "gait_point", "gait_sweep", "load_sweep",
           "gait_grid", "plot_gait_maps"]

FAILURE_MODES = ("ok", "fewer_than_two_jumps", "more_than_two_jumps", "equal_angle_ratios",
                 "monostable", "no_cycle")


def sweep_key(n_sides, side_length, lambda_I, lambda_II, L0, n_increments) -> str:
    """The JSON-lines key of one parameter point (rounded so floats compare)."""
    return json.dumps([int(n_sides), round(float(side_length), 12), round(float(lambda_I), 9),
                       round(float(lambda_II), 9), round(float(L0), 12), int(n_increments)])


def gait_point(lambda_I: float, lambda_II: float, L0: float, *, n_sides: int = 8,
               side_length: float = 0.030, n_increments: int = 300) -> dict:
    """One point of Figure 3.5: the cycle of segments (lambda_I, L0) and (lambda_II, L0)."""
    require(lambda_I >= lambda_II, "lambda_I", lambda_I, f">= lambda_II = {lambda_II}")
    rec = {"key": sweep_key(n_sides, side_length, lambda_I, lambda_II, L0, n_increments),
           "n_sides": int(n_sides), "side_length": float(side_length),
           "lambda_I": float(lambda_I), "lambda_II": float(lambda_II), "L0": float(L0),
           "n_increments": int(n_increments), "stretch_jumps": 0, "compress_jumps": 0,
           "gait_length": float("nan"), "normalized_gait_length": float("nan")}
    segs = [KreslingSegment(n_sides, side_length, lambda_I, L0),
            KreslingSegment(n_sides, side_length, lambda_II, L0)]
    if not all(s.is_bistable for s in segs):
        rec.update(mode="monostable", reason="a segment is not bistable")
        return rec
    cyc = actuation_cycle(*stretch_and_compress(segs, n_increments))
    rec.update(stretch_jumps=cyc.stretch_jumps, compress_jumps=cyc.compress_jumps,
               reason=cyc.reason)
    if math.isclose(lambda_I, lambda_II, rel_tol=0, abs_tol=1e-12):
        mode = "equal_angle_ratios"
    elif min(cyc.stretch_jumps, cyc.compress_jumps) == 0:
        mode = "fewer_than_two_jumps"
    elif max(cyc.stretch_jumps, cyc.compress_jumps) > 1:
        mode = "more_than_two_jumps"
    elif not cyc.valid:
        mode = "no_cycle"
    else:
        mode = "ok"
        rec.update(gait_length=cyc.gait_length,
                   normalized_gait_length=cyc.normalized_gait_length)
    rec["mode"] = mode
    return rec


def load_sweep(path: str) -> dict:
    """{key: record} of a JSON-lines sweep file (a truncated last line is ignored)."""
    out = {}
    if not os.path.exists(path):
        return out
    with open(path) as fh:
        for line in fh:
            line = line.strip()
            if not line:
                continue
            try:
                rec = json.loads(line)
            except json.JSONDecodeError:
                continue  # an interrupted write
            out[rec["key"]] = rec
    return out


def gait_sweep(lambda_I_values, lambda_II_values, L0_values, path: str, *, n_sides: int = 8,
               side_length: float = 0.030, n_increments: int = 300,
               progress: bool = True) -> list:
    """Figure 3.5(a) sweep; resumable JSON lines at ``path``; returns all records.

    Only lambda_I >= lambda_II is swept (the text's convention). Records already in the
    file (same key) are not recomputed.
    """
    lI = np.atleast_1d(np.asarray(lambda_I_values, dtype=float))
    lII = np.atleast_1d(np.asarray(lambda_II_values, dtype=float))
    L0s = np.atleast_1d(np.asarray(L0_values, dtype=float))
    for name, v in (("lambda_I_values", lI), ("lambda_II_values", lII)):
        require(v.size > 0 and np.all((v > 0) & (v <= 1)), name, v, "angle ratios in (0, 1]")
    require(L0s.size > 0 and np.all(L0s >= 0), "L0_values", L0s, "lengths >= 0 m")
    require(isinstance(path, (str, os.PathLike)) and str(path) != "", "path", path,
            "a file path")
    todo = [(a, b, c) for c in L0s for a in lI for b in lII if a >= b]
    done = load_sweep(path)
    d = os.path.dirname(os.path.abspath(path))
    os.makedirs(d, exist_ok=True)
    keys = [sweep_key(n_sides, side_length, a, b, c, n_increments) for a, b, c in todo]
    pending = [(p, k) for p, k in zip(todo, keys) if k not in done]
    it = pending
    if progress:
        from tqdm import tqdm
        it = tqdm(pending, desc="gait sweep", unit="pt", initial=len(todo) - len(pending),
                  total=len(todo))
    for (a, b, c), k in it:
        rec = gait_point(a, b, c, n_sides=n_sides, side_length=side_length,
                         n_increments=n_increments)
        append_line(path, json.dumps(rec))  # whole records only, even when interrupted
        done[k] = rec
    return [done[k] for k in keys]


def gait_grid(records, lambda_I_values, lambda_II_values, L0: float):
    """(normalized gait (nI, nII), mode codes (nI, nII)) for one L0; NaN / -1 where unswept."""
    lI = np.asarray(lambda_I_values, dtype=float)
    lII = np.asarray(lambda_II_values, dtype=float)
    g = np.full((lI.size, lII.size), np.nan)
    code = np.full((lI.size, lII.size), -1, dtype=int)
    for r in records:
        if not math.isclose(r["L0"], L0, rel_tol=1e-9, abs_tol=1e-12):
            continue
        i = int(np.argmin(np.abs(lI - r["lambda_I"])))
        j = int(np.argmin(np.abs(lII - r["lambda_II"])))
        if abs(lI[i] - r["lambda_I"]) > 1e-9 or abs(lII[j] - r["lambda_II"]) > 1e-9:
            continue
        g[i, j] = r["normalized_gait_length"]
        code[i, j] = FAILURE_MODES.index(r["mode"])
    return g, code


def plot_gait_maps(records, lambda_I_values, lambda_II_values, L0_values, path: str):
    """Figure 3.5(a) as a PNG: one panel per L0, colour = normalized gait, symbols = failures."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    L0s = list(np.atleast_1d(L0_values))
    fig, axes = plt.subplots(1, len(L0s), figsize=(3.6 * len(L0s) + 1, 3.6), squeeze=False,
                             constrained_layout=True)
    lI = np.asarray(lambda_I_values, dtype=float)
    lII = np.asarray(lambda_II_values, dtype=float)
    allg = [r["normalized_gait_length"] for r in records if r["mode"] == "ok"]
    vmax = max(allg) if allg else 1.0
    marks = {"fewer_than_two_jumps": ("x", "k"), "more_than_two_jumps": ("^", "m"),
             "equal_angle_ratios": ("s", "r"), "monostable": (".", "0.5"),
             "no_cycle": ("+", "b")}
    pc = None
    for ax, L0 in zip(axes[0], L0s):
        g, code = gait_grid(records, lI, lII, L0)
        pc = ax.pcolormesh(lII, lI, g, shading="nearest", vmin=0, vmax=vmax, cmap="viridis")
        for mode, (m, c) in marks.items():
            ii, jj = np.nonzero(code == FAILURE_MODES.index(mode))
            if ii.size:
                ax.scatter(lII[jj], lI[ii], marker=m, c=c, s=14, label=mode.replace("_", " "))
        ax.set_title(f"L(0) = {L0 * 1e3:.0f} mm")
        ax.set_xlabel("lambda_II")
    axes[0][0].set_ylabel("lambda_I")
    axes[0][0].legend(fontsize=6, loc="lower right")
    if pc is not None:
        fig.colorbar(pc, ax=axes[0].tolist(), label="normalized gait length")
    try:
        return save_figure(fig, path, dpi=130)
    finally:
        plt.close(fig)
