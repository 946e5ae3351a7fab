"""Best-so-far curves of a design optimisation against random search (PNG)."""

from __future__ import annotations

import numpy as np

from origami_mj.atomic import save_figure

__all__ = ["best_so_far", "plot_progress"]


def _metric(records) -> str:
    """'speed' for the robot tasks' records, else 'mse'."""
    return "speed" if records and "speed" in records[0] else "mse"


def best_so_far(records) -> np.ndarray:
    """Running minimum of the closed-loop MSE (running maximum of the speed, robot tasks)
    over ``records`` in order (NaN until the first design that did not fail; designs the
    robust objective rejected do not count)."""
    key = _metric(records)
    sign = -1.0 if key == "speed" else 1.0
    m = np.array([sign * r[key] if _counts(r, key) else np.nan for r in records], dtype=float)
    out = np.full(len(m), np.nan)
    best = np.nan
    for i, v in enumerate(m):
        if np.isfinite(v) and not v >= best:
            best = v
        out[i] = sign * best
    return out


def _counts(r, key="mse") -> bool:
    return not r["failed"] and r.get(key) is not None and not r.get("rejected")


def plot_progress(records, path, task: str, random_records=None, random_label=None,
                  reference=None, label: str = "CMA-ES (cma)") -> str:
    """Best-so-far MSE against evaluations for the optimiser (``records`` in log order)
    and, when given, random search (``random_records``); ``reference``: {label: MSE}
    horizontal lines (e.g. the best of the 72 random designs). Robot tasks: the speed
    (mm/s, best so far = highest) on a linear axis. Returns the PNG path."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    if not records:
        raise ValueError("records is empty: nothing to plot")
    fig, ax = plt.subplots(figsize=(6.0, 4.0))
    key = _metric(records)
    scale = 1e3 if key == "speed" else 1.0  # m/s -> mm/s
    y = best_so_far(records) * scale
    ax.plot(np.arange(1, len(y) + 1), y, "-", color="C0", lw=2, label=label)
    ok = [i for i, r in enumerate(records) if _counts(r, key)]
    ax.plot(np.array(ok) + 1, [records[i][key] * scale for i in ok], ".", color="C0", ms=3,
            alpha=0.4)
    if random_records:
        yr = best_so_far(random_records) * scale
        ax.plot(np.arange(1, len(yr) + 1), yr, "-", color="C1", lw=2,
                label=random_label or "random search")
    for i, (label, v) in enumerate((reference or {}).items()):
        ax.axhline(v, color=f"C{i + 2}", ls="--", lw=1, label=f"{label} ({v:.2g})")
    ax.set_xlabel("evaluations")
    if key == "speed":
        ax.set_ylabel("closed-loop speed along the travel direction, mm/s (best so far)")
    else:
        ax.set_yscale("log")
        ax.set_ylabel("closed-loop MSE (first 10 s, best so far)")
    ax.set_title(f"{task}: design optimisation", fontsize=10)
    ax.legend(fontsize=7)
    fig.tight_layout()
    try:
        return save_figure(fig, str(path), dpi=110)
    finally:
        plt.close(fig)
