"""Figures of the reservoir experiments (matplotlib, PNG; the Agg backend, no display)."""

from __future__ import annotations

from origami_mj.atomic import save_figure

__all__ = ["plot_pattern_run"]


def plot_pattern_run(result: dict, path: str, seconds: float = 20.0) -> str:
    """Fig. 5.4-style panels of a :func:`~.experiments.run_pattern` result; returns ``path``.

    Left: the first ``seconds`` of the closed loop continued from training against the
    target (C.2's reference restarted from the first closed-loop output). Middle: the phase
    portrait (x1, x2) of target, closed loop and the second half of the run from total
    rest. Right: the closed loop from total rest (the recovery test of 5.3.2).
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    s = result["_series"]
    fig, axes = plt.subplots(1, 3, figsize=(13, 4))
    if "closed_time" in s:
        tc = s["closed_time"]
        n = min(len(tc), int(round(seconds / result["sample_period_s"])))
        out = s["closed_output"][:n]
        for i in range(out.shape[1]):
            axes[0].plot(tc[:n], out[:, i], color=f"C{i}", label=f"x{i + 1} closed loop")
        axes[0].plot(tc[:n], s["closed_reference"][:n], "k--", lw=1.0)
        axes[0].plot([], [], "k--", lw=1.0, label="target")
        axes[0].legend(fontsize=7, loc="upper right")
        axes[0].set_title(f"closed loop after training (MSE 10 s {result['mse']:.3g})")
        axes[1].plot(*s["closed_reference"].T, "k--", label="target")
        axes[1].plot(*s["closed_output"].T, lw=0.8, label="closed loop")
    else:
        axes[0].set_title("closed loop diverged")
    if "rest_time" in s:
        axes[2].plot(s["rest_time"], s["rest_output"])
        axes[2].set_title(f"closed loop from total rest (recovered: {result['recovered']})")
        half = len(s["rest_output"]) // 2
        axes[1].plot(*s["rest_output"][half:].T, lw=0.8, label="from rest, 2nd half")
    axes[1].set_xlabel("x1")
    axes[1].set_ylabel("x2")
    axes[1].set_title("phase portrait")
    axes[1].legend(fontsize=7)
    axes[0].set_xlabel("time (s)")
    axes[2].set_xlabel("time (s)")
    fig.suptitle(f"{result['task']}, {result['material']} material, seed {result['seed']}")
    fig.tight_layout()
    try:
        return save_figure(fig, path, dpi=110)
    finally:
        plt.close(fig)
