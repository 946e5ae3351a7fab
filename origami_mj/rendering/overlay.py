"""Overlays: a time stamp on the 3-D view and a small live plot beside it.

The plot is matplotlib (Agg, no display) drawn into an array once per frame and put to the
right of the view with ``numpy.concatenate``: the whole history of each curve is drawn
faintly, the part up to the frame's time boldly, with a cursor at that time. Only the
moving artists are redrawn per frame (matplotlib's blitting), so a panel costs a few ms.

    panel = PlotPanel(t, [("crease 12", phi), ("target", target)], height=480,
                      ylabel="angle (deg)")
    frame = compose(stamp(view, "t = 1.20 s"), panel(1.2))
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np

CURVE_COLORS = ("#d62728", "#1f5fd6", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b")


class PlotPanel:
    """A (height, width, 3) uint8 plot of curves against time with a live cursor.

    Args:
        times: (T,) s, shared by every curve.
        curves: list of (label, (T,) values) or (label, values, style) with ``style`` a
            dict of matplotlib line keywords (e.g. ``{"ls": "--"}``).
        width, height: pixels.
        ylabel, title: axis label and title.
    """

    def __init__(self, times, curves, width: int = 320, height: int = 480,
                 ylabel: str = "", title: str = "", dpi: int = 100):
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure

        self.times = np.asarray(times, dtype=float)
        if self.times.ndim != 1 or len(self.times) < 1:
            raise ValueError(f"times has shape {self.times.shape}: must be (T,) with T >= 1")
        self.width, self.height = int(width), int(height)
        fig = Figure(figsize=(self.width / dpi, self.height / dpi), dpi=dpi)
        fig.patch.set_facecolor("white")
        self.canvas = FigureCanvasAgg(fig)
        ax = fig.add_subplot(111)
        small = max(6.0, min(9.0, self.height / 45))
        self.live = []
        for k, curve in enumerate(curves):
            label, y = curve[0], np.asarray(curve[1], dtype=float)
            if y.shape != self.times.shape:
                raise ValueError(f"curve {label!r} has shape {y.shape}: must be "
                                 f"{self.times.shape} like times")
            style = {"color": CURVE_COLORS[k % len(CURVE_COLORS)], "lw": 1.4}
            if len(curve) > 2:
                style.update(curve[2])
            ax.plot(self.times, y, alpha=0.2, **style)
            (line,) = ax.plot([], [], label=label, animated=True, **style)
            self.live.append((line, y))
        self.cursor = ax.axvline(self.times[0], color="0.3", lw=0.8, animated=True)
        ax.set_xlim(self.times[0], self.times[-1] if self.times[-1] > self.times[0]
                    else self.times[0] + 1.0)
        ax.set_xlabel("time (s)", fontsize=small)
        ax.set_ylabel(ylabel, fontsize=small)
        if title:
            ax.set_title(title, fontsize=small + 1)
        ax.tick_params(labelsize=small - 1)
        ax.grid(alpha=0.3)
        # the legend is static: it shows the live artists' styles
        ax.legend(handles=[ln for ln, _ in self.live], fontsize=small - 1, loc="upper left",
                  framealpha=0.8)
        with warnings.catch_warnings():  # tiny test panels cannot fit every label
            warnings.simplefilter("ignore")
            fig.tight_layout(pad=0.4)
        self.ax, self.fig = ax, fig
        self.canvas.draw()
        self.background = self.canvas.copy_from_bbox(fig.bbox)

    def __call__(self, t: float) -> np.ndarray:
        """The panel at time ``t`` (s): curves drawn up to ``t``."""
        k = int(np.searchsorted(self.times, t, side="right"))
        self.canvas.restore_region(self.background)
        for line, y in self.live:
            line.set_data(self.times[:k], y[:k])
            self.ax.draw_artist(line)
        self.cursor.set_xdata([t, t])
        self.ax.draw_artist(self.cursor)
        return np.asarray(self.canvas.buffer_rgba())[..., :3].copy()


def stamp(frame: np.ndarray, text: str) -> np.ndarray:
    """``frame`` with ``text`` in its top-left corner on a light box (a copy)."""
    from PIL import Image, ImageDraw, ImageFont

    img = Image.fromarray(np.ascontiguousarray(frame))
    draw = ImageDraw.Draw(img, "RGBA")
    size = max(10, frame.shape[0] // 24)
    try:
        font = ImageFont.load_default(size=size)
    except TypeError:  # Pillow < 10.1 has one bitmap size
        font = ImageFont.load_default()
    pad = size // 3
    pos = (2 * pad, 2 * pad)
    x0, y0, x1, y1 = draw.textbbox(pos, text, font=font)
    draw.rectangle([x0 - pad, y0 - pad, x1 + pad, y1 + pad], fill=(255, 255, 255, 190))
    draw.text(pos, text, fill=(20, 20, 20, 255), font=font)
    return np.asarray(img)


def compose(view: np.ndarray, panel: np.ndarray) -> np.ndarray:
    """The view and the panel side by side (same height)."""
    if view.shape[0] != panel.shape[0]:
        raise ValueError(f"panel height {panel.shape[0]} differs from the view's "
                         f"{view.shape[0]}")
    return np.concatenate([view, panel], axis=1)


@dataclass
class Overlay:
    """What goes on or beside each frame: a time stamp and/or a :class:`PlotPanel`.

    ``times`` (s) are the frames' times; ``label`` prefixes the stamp.
    """

    times: np.ndarray
    panel: PlotPanel | None = None
    time_stamp: bool = True
    label: str = ""

    def apply(self, k: int, view: np.ndarray) -> np.ndarray:
        """Frame ``k``'s ``view`` with the time stamp and the plot panel drawn on, as configured."""
        t = float(self.times[k])
        if self.time_stamp:
            view = stamp(view, f"{self.label}t = {t:5.2f} s")
        if self.panel is not None:
            view = compose(view, self.panel(t))
        return view
