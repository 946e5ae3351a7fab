"""The design studies' figures (Section 5.5, Figs. 5.8-5.10) from their results."""

from __future__ import annotations

import numpy as np

from origami_mj.atomic import save_figure

from .studies import FOLD_ANGLES, FRACTIONS, LABELS, study_records

__all__ = ["plot_study"]


def plot_study(results, path) -> str:
    """The Section 5.5 figures from a results file (or records) as one PNG at ``path``.

    FB / M / K_f / V (Fig. 5.8): mean MSE (bar), mean +- std (circles) and the extremes
    (horizontal bars), log scale, failures counted. Geometry (Fig. 5.9): log10 MSE over
    (a/b, gamma) per fold angle, failed designs white. Fraction (Fig. 5.10): mean MSE
    (+- std) against the feedback fraction for N_s = N and N_s = N_a.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    recs = study_records(results)
    if not recs:
        raise ValueError("results is empty: nothing to plot")
    studies = {r["study"] for r in recs}
    bars = [s for s in ("feedback", "mass", "stiffness", "perturbation") if s in studies]
    panels = ([("bars", None)] if bars else []) + \
        [("geometry", f) for f in FOLD_ANGLES
         if any(r["study"] == "geometry" and r["design"]["fold_deg"] == f for r in recs)] + \
        ([("fraction", None)] if "fraction" in studies else [])
    fig, axes = plt.subplots(1, len(panels), figsize=(4.8 * len(panels), 4.0), squeeze=False)
    task = recs[0]["design"]["task"]
    # one colour scale for every fold angle, so the geometry panels compare
    geo = [np.log10(r["mse"]) for r in recs if r["study"] == "geometry"
           and not r["failed"] and r["mse"]]
    for ax, (kind, arg) in zip(axes[0], panels):
        if kind == "bars":
            _design_bars(ax, recs, bars, task)
        elif kind == "geometry":
            _geometry_panel(fig, ax, recs, arg, task, geo)
        else:
            _fraction_panel(ax, recs, task)
    fig.tight_layout()
    try:
        return save_figure(fig, str(path), dpi=110)
    finally:
        plt.close(fig)


def _design_bars(ax, recs, bars, task) -> None:
    """Fig. 5.8: each study's MSE over its designs (mean bar, std, extremes, points)."""
    ticks = []
    for i, s in enumerate(bars):
        rs = [r for r in recs if r["study"] == s]
        m = np.array([r["mse"] for r in rs if not r["failed"]], dtype=float)
        nf = len(rs) - len(m)
        if len(m):
            mu, sd = m.mean(), m.std()
            ax.bar(i, mu, color="C0", alpha=0.6)
            ax.plot([i, i], [max(mu - sd, m.min()), mu + sd], "o", color="k", ms=4)
            ax.hlines([m.min(), m.max()], i - 0.3, i + 0.3, colors="k", lw=1)
            ax.plot(np.full(len(m), i) + np.linspace(-0.2, 0.2, len(m)), m, ".",
                    color="C1", ms=3)
        ticks.append(f"{LABELS[s]}\n{len(m)} ok, {nf} failed")
    ax.set_yscale("log")
    ax.set_xticks(range(len(bars)), ticks)
    ax.set_ylabel("closed-loop MSE" if task != "emulation" else "test MSE")
    ax.set_title(f"{task}: designs (Fig. 5.8)", fontsize=9)


def _geometry_panel(fig, ax, recs, fold_deg, task, geo) -> None:
    """Fig. 5.9: log10 MSE over (a/b, gamma) at one fold angle, on the shared scale of
    every fold angle's panel (``geo``: all geometry designs' log10 MSE)."""
    rs = [r for r in recs if r["study"] == "geometry" and r["design"]["fold_deg"] == fold_deg]
    ratios = sorted({round(r["design"]["a"] / r["design"]["b"], 9) for r in rs})
    gammas = sorted({r["design"]["sector_deg"] for r in rs})
    grid = np.full((len(ratios), len(gammas)), np.nan)
    for r in rs:
        if not r["failed"]:
            i = ratios.index(round(r["design"]["a"] / r["design"]["b"], 9))
            grid[i, gammas.index(r["design"]["sector_deg"])] = np.log10(r["mse"])
    im = ax.imshow(grid, origin="lower", aspect="auto", cmap="viridis_r",
                   extent=_extent(gammas, ratios),
                   vmin=min(geo, default=None), vmax=max(geo, default=None))
    fig.colorbar(im, ax=ax, label="log10 MSE")
    ax.set_xlabel("sector angle gamma (deg)")
    ax.set_ylabel("a / b")
    ax.set_title(f"{task}: fold angle {fold_deg:g} deg (Fig. 5.9; white: failed)", fontsize=9)


def _fraction_panel(ax, recs, task) -> None:
    """Fig. 5.10: mean MSE (+- std) against the feedback fraction, N_s = N and N_a."""
    for sensors, style in (("all", "o-"), ("actuated", "s--")):
        xs, mu, sd, nf = [], [], [], []
        for frac in FRACTIONS:
            rs = [r for r in recs if r["study"] == "fraction"
                  and r["design"]["sensors"] == sensors
                  and r["design"]["feedback_fraction"] == frac]
            if not rs:
                continue
            m = np.array([r["mse"] for r in rs if not r["failed"]], dtype=float)
            xs.append(frac)
            mu.append(m.mean() if len(m) else np.nan)
            sd.append(m.std() if len(m) else np.nan)
            nf.append(len(rs) - len(m))
        label = "N_s = N" if sensors == "all" else "N_s = N_a"
        ax.errorbar(xs, mu, yerr=sd, fmt=style, capsize=3,
                    label=f"{label} (failed: {sum(nf)})")
    ax.set_yscale("log")
    ax.set_xlabel("feedback creases N_a / N")
    ax.set_ylabel("closed-loop MSE")
    ax.legend(fontsize=7)
    ax.set_title(f"{task}: actuator / sensor fraction (Fig. 5.10)", fontsize=9)


def _extent(xs, ys):
    def edges(v):
        if len(v) == 1:
            return v[0] - 0.5, v[0] + 0.5
        h = 0.5 * (v[1] - v[0])
        return v[0] - h, v[-1] + h
    return (*edges(xs), *edges(ys))
