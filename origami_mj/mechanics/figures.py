"""The quasi-static figures of Chapters 2-4 as PNG files (matplotlib, Agg backend).

One function per figure, each ``fig_*(path, quick=False) -> dict`` writing ``path`` and
returning the numbers it plotted (SI units); :func:`write_all` writes them all into a
folder. ``quick=True`` uses coarse grids (the whole set in a few seconds).

    miura_kinematics.png      Eq. 2.1: L, W, V of a tube vs fold angle (Fig. 2.2(b))
    free_stroke.png           Eqs. 2.2-2.3: free stroke vs pressure, Table 2.1 designs
                              (Fig. 2.4), and max free stroke over (gamma, theta0) (Fig. 2.5)
    block_force_map.png       Eqs. 2.4-2.5: B over sector angle and rest fold angle (Fig. 2.6(b))
    block_force_deformation.png  Fig. 2.7: deformed blocked tubes, gamma = 70 deg
    kresling_energy.png       Eq. 3.11: E(l) landscapes (Fig. 3.2)
    kresling_bistability.png  Eq. 3.12: bistable region and barrier over (lambda, L0/P)
                              (Fig. 3.2(d, e))
    actuation_cycle.png       Fig. 3.3(b): Table 3.1 module, stretch/compress paths
    compliant_path.png        Fig. 4.2: Table 4.1 compliant module energies and paths
"""

from __future__ import annotations

import math
import os

import numpy as np

import matplotlib

from origami_mj.atomic import save_figure

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

__all__ = ["fig_miura_kinematics", "fig_free_stroke", "fig_block_force_map",
           "fig_block_force_deformation", "fig_kresling_energy", "fig_kresling_bistability",
           "fig_actuation_cycle", "fig_compliant_path", "write_all", "FIGURES"]

_DPI = 110


def _save(fig, path) -> str:
    """Write and close ``fig`` (atomically); returns the path written."""
    try:
        return save_figure(fig, path, dpi=_DPI)
    finally:
        plt.close(fig)


def fig_miura_kinematics(path, quick=False) -> dict:
    """Eq. 2.1: normalized L, W, V of the Table 2.1 parametric tube vs theta (gamma = 60 deg)."""
    from .miura_kinematics import tube_module

    a, b, g = 0.031, 0.025, math.radians(60.0)
    th = np.linspace(0.0, math.pi / 2, 31 if quick else 181)  # 45 deg on both grids
    m = tube_module(a, b, g, th, 3)
    fig, ax = plt.subplots(figsize=(5, 3.6))
    for key, lab in (("length", "L / L_max"), ("width", "W / W_max"), ("volume", "V / V_max")):
        ax.plot(np.degrees(th), m[key] / np.max(m[key]), label=lab)
    ax.axvline(45.0, color="0.5", ls=":", lw=1)
    ax.set_xlabel("fold angle theta (deg)")
    ax.set_ylabel("normalized dimension")
    ax.set_title("Eq. 2.1, gamma = 60 deg (locking at 45 deg)")
    ax.legend()
    fig.tight_layout()
    _save(fig, path)
    i = int(np.argmax(m["volume"]))
    return {"fold_angle_of_max_volume": float(th[i]), "max_volume": float(m["volume"][i])}


def fig_free_stroke(path, quick=False) -> dict:
    """Fig. 2.4/2.5: free stroke vs P for Table 2.1, and the locking stroke over (gamma, theta0)."""
    from .fluidic_free_stroke import TABLE_2_1, FluidicModule

    p = np.linspace(0.0, 100e3, 11 if quick else 41)
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8))
    out = {"pressure": p.tolist()}
    for name, mod in TABLE_2_1.items():
        s = mod.free_stroke_curve(p)["free_stroke"]
        axes[0].plot(p / 1e3, 100 * s, label=f"{name} ({mod.design_type}, "
                     f"{'L' if mod.design_type == 'extension' else 'W'})")
        out[name] = s.tolist()
    axes[0].set_xlabel("pressure (kPa)")
    axes[0].set_ylabel("free stroke S (%)")
    axes[0].set_title("Table 2.1 designs, rigid folding (Eq. 2.3)")
    axes[0].legend(fontsize=7)
    gam = np.radians(np.linspace(20, 80, 7 if quick else 25))
    th = np.radians(np.linspace(50, 88, 6 if quick else 39))
    smax = np.array([[FluidicModule(0.031, 0.025, float(gi), float(ti)).max_free_stroke()
                      for ti in th] for gi in gam])
    pc = axes[1].pcolormesh(np.degrees(th), np.degrees(gam), 100 * smax, shading="auto")
    fig.colorbar(pc, ax=axes[1], label="locking free stroke S_max (%)")
    axes[1].set_xlabel("rest fold angle theta0 (deg)")
    axes[1].set_ylabel("sector angle gamma (deg)")
    axes[1].set_title("extension type, a = 31 mm, b = 25 mm")
    fig.tight_layout()
    _save(fig, path)
    out["max_free_stroke"] = smax.tolist()
    return out


def fig_block_force_map(path, quick=False) -> dict:
    """Fig. 2.6(b): truss-frame B over (gamma, theta0), and the rigid-facet limit."""
    from .fluidic_block_force import block_force_map

    gam = np.radians([40.0, 60.0, 80.0] if quick else [40.0, 50.0, 60.0, 70.0, 80.0])
    th = np.radians(np.arange(50.0, 89.0, 8.0 if quick else 2.0))
    res = block_force_map(gam, th)
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8))
    for i, g in enumerate(gam):
        line, = axes[0].plot(np.degrees(th), res["B"][i], "o-", ms=3,
                             label=f"gamma = {math.degrees(g):.0f} deg")
        axes[0].plot(np.degrees(th), res["B_rigid"][i], "--", lw=0.8, color=line.get_color())
        axes[1].plot(np.degrees(th), res["nonuniformity"][i], "o-", ms=3, color=line.get_color())
    axes[0].set_yscale("log")
    axes[0].set_xlabel("rest fold angle theta0 (deg)")
    axes[0].set_ylabel("B = F / (P A0)")
    axes[0].set_title("truss frame (solid), rigid facets (dashed), 34.5 kPa", fontsize=9)
    axes[0].legend(fontsize=7)
    axes[1].set_xlabel("rest fold angle theta0 (deg)")
    axes[1].set_ylabel("max |unit-cell strain|, blocked")
    fig.tight_layout()
    _save(fig, path)
    return {"sector_angle": gam.tolist(), "rest_fold_angle": th.tolist(), "B": res["B"].tolist(),
            "B_rigid": res["B_rigid"].tolist()}


def fig_block_force_deformation(path, quick=False) -> dict:
    """Fig. 2.7: blocked tubes at gamma = 70 deg and three theta0, displacements magnified."""
    from .fluidic_block_force import deformation_pattern

    thetas = (55.0, 68.0, 80.0)
    fig = plt.figure(figsize=(12, 4.4))
    out = {}
    for k, t in enumerate(thetas):
        r = deformation_pattern(math.radians(t))
        x0, x1 = r["nodes_rest"], r["nodes_deformed"]
        dx = x1 - x0
        scale = 0.15 * 0.031 / max(float(np.max(np.abs(dx))), 1e-30)
        ax = fig.add_subplot(1, 4, k + 1, projection="3d")
        for x, style in ((x0, {"color": "0.7", "lw": 0.6}), (x0 + scale * dx, {"color": "C3", "lw": 1.0})):
            for i, j in r["pattern"].bars:
                ax.plot(*x[[i, j]].T * 1e3, **style)
        ax.set_title(f"theta0 = {t:.0f} deg (x{scale:.0f})", fontsize=8)
        ax.set_box_aspect(np.ptp(x0, axis=0) + 1e-3)
        ax.set_axis_off()
        out[f"{t:.0f}"] = {"cell_strain": r["cell_strain"].tolist(),
                           "cell_fold_angle": r["cell_fold_angle"].tolist(),
                           "nonuniformity": r["nonuniformity"], "B": r["B"]}
    ax = fig.add_subplot(1, 4, 4)
    sweep = np.arange(50.0, 89.0, 6.0 if quick else 2.0)
    nonu = [deformation_pattern(math.radians(t))["nonuniformity"] for t in sweep]
    ax.plot(sweep, nonu, "o-", ms=3)
    ax.set_xlabel("theta0 (deg)")
    ax.set_ylabel("cell strain spread (max - min)")
    ax.set_title("non-uniformity, gamma = 70 deg", fontsize=8)
    fig.suptitle("Figure 2.7: blocked tube at 34.5 kPa (grey rest, red deformed, magnified)")
    fig.tight_layout()
    _save(fig, path)
    out["sweep_rest_fold_angle_deg"] = sweep.tolist()
    out["sweep_nonuniformity"] = nonu
    return out


def fig_kresling_energy(path, quick=False) -> dict:
    """Fig. 3.2: E(l) for N = 8, P = 30 mm, L0 = 15 mm and several lambda."""
    from .kresling_energy import KreslingSegment

    fig, ax = plt.subplots(figsize=(5, 3.6))
    out = {}
    for lam in (0.5, 0.6, 0.7, 0.8, 0.9):
        s = KreslingSegment(8, 0.030, lam, 0.015)
        lo, hi = s.length_range
        l = np.linspace(lo, hi, 80 if quick else 400)
        ax.plot(l * 1e3, s.energy(l), label=f"lambda = {lam} ({s.classification})")
        out[str(lam)] = {"stable_lengths": list(s.stable_lengths),
                         "energy_barrier": s.energy_barrier()[1]}
    ax.set_xlabel("segment length l (mm)")
    ax.set_ylabel("normalized strain energy E (Eq. 3.11)")
    ax.set_yscale("symlog", linthresh=1e-4)
    ax.set_title("N = 8, P = 30 mm, L(0) = 15 mm")
    ax.legend(fontsize=7)
    fig.tight_layout()
    _save(fig, path)
    return out


def fig_kresling_bistability(path, quick=False) -> dict:
    """Fig. 3.2(d, e): bistable region (Eq. 3.12) and log10 barrier over (lambda, L0 / P)."""
    from .kresling_energy import bistability_map

    lam = np.linspace(0.05, 1.0, 12 if quick else 50)
    cr = np.linspace(0.0, 2.0, 9 if quick else 41)
    ns = (8,) if quick else (4, 6, 8)
    fig, axes = plt.subplots(1, len(ns), figsize=(4 * len(ns) + 1, 3.8), squeeze=False,
                             constrained_layout=True)
    out = {}
    for ax, n in zip(axes[0], ns):
        m = bistability_map(n, lam, cr)
        bar = np.where(m["bistable"], np.maximum(m["barrier"], 1e-12), np.nan)
        pc = ax.pcolormesh(lam, cr, np.log10(bar), shading="auto", cmap="viridis")
        low = lam < 0.5
        ax.plot(lam[low], m["critical_ratio"][low], "k--", lw=1.5, label="L0*/P (Eq. 3.12)")
        ax.axvline(0.5, color="r", lw=1)
        ax.set_title(f"N = {n}")
        ax.set_xlabel("angle ratio lambda")
        ax.set_ylabel("L(0) / P")
        ax.set_ylim(cr[0], cr[-1])
        out[str(n)] = {"bistable_fraction": float(np.mean(m["bistable"]))}
    axes[0][0].legend(loc="upper left", fontsize=7)
    fig.colorbar(pc, ax=axes[0].tolist(), label="log10 barrier (white: monostable)")
    _save(fig, path)
    return out


def fig_actuation_cycle(path, quick=False, segments=None) -> dict:
    """Fig. 3.3(b): segment lengths along the stretch and compress sweeps, with the cycle's
    points b, c, d, d*, f, g; ``segments`` default: the Table 3.1 module."""
    from .equilibrium_path import actuation_cycle, stretch_and_compress
    from .kresling_energy import TABLE_3_1

    segments = [TABLE_3_1["I"], TABLE_3_1["II"]] if segments is None else list(segments)
    up, down = stretch_and_compress(segments, 120 if quick else 800)
    cyc = actuation_cycle(up, down)
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharex=True)
    for ax, k, name in ((axes[0], 0, "Segment I"), (axes[1], 1, "Segment II")):
        ax.plot(up.total_length * 1e3, up.lengths[:, k] * 1e3, "C1", lw=2, label="stretch")
        ax.plot(down.total_length * 1e3, down.lengths[:, k] * 1e3, "C0--", lw=2, label="compress")
        for key, p in cyc.points.items():
            ax.annotate(key, (p["total_length"] * 1e3, p["lengths"][k] * 1e3), color="r",
                        fontsize=11, weight="bold")
        ax.set_xlabel("total length l_t (mm)")
        ax.set_ylabel(f"{name} length (mm)")
    axes[0].legend(loc="lower right")
    fig.suptitle(f"Two-segment module: gait length {cyc.gait_length * 1e3:.1f} mm "
                 f"({'valid' if cyc.valid else cyc.reason})")
    fig.tight_layout()
    written = _save(fig, path)
    return {"path": written, "gait_length": cyc.gait_length, "valid": cyc.valid,
            "stretch_jumps": len(up.jumps), "compress_jumps": len(down.jumps)}


def fig_compliant_path(path, quick=False) -> dict:
    """Fig. 4.2: Table 4.1 compliant module, segment energies and the (l_I, l_II) paths."""
    from .compliant import bidirectional_cycles, module_paths, table_4_1_module

    mod = table_4_1_module()
    P = module_paths(mod, 30 if quick else 300)
    cyc = bidirectional_cycles(P)
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for seg, lab in ((mod.tristable, "Segment I (nested tristable)"),
                     (mod.bistable, "Segment II (bistable)")):
        lo, hi = seg.length_range
        L = np.linspace(lo + 1e-4, hi - 1e-4, 80 if quick else 300)
        axes[0].plot(L * 1e3, seg.energy(L) * 1e3, label=lab)
    axes[0].set_xlabel("segment length (mm)")
    axes[0].set_ylabel("energy (mJ)")
    axes[0].legend(fontsize=7)
    for L, col, lab in ((P.stretch_lengths, "g", "stretch"), (P.compress_lengths, "r", "compress")):
        axes[1].plot(L[:, 0] * 1e3, L[:, 1] * 1e3, ".-", ms=2, lw=0.5, color=col, label=lab)
    for jl, col in ((cyc.stretch_jumps, "g"), (cyc.compress_jumps, "r")):
        for j in jl:
            b, a = np.array(j["before"]) * 1e3, np.array(j["after"]) * 1e3
            axes[1].annotate("", xy=a, xytext=b, arrowprops=dict(arrowstyle="->", ls="--", color=col))
    for k, v in cyc.points.items():
        axes[1].annotate(k, np.array(v["lengths"]) * 1e3, fontsize=8, color="b")
    axes[1].set_xlabel("Segment I length (mm)")
    axes[1].set_ylabel("Segment II length (mm)")
    axes[1].legend(fontsize=7)
    fig.suptitle("Table 4.1 compliant driving module (Figure 4.2)")
    fig.tight_layout()
    _save(fig, path)
    return {"stretch_jumps": len(cyc.stretch_jumps), "compress_jumps": len(cyc.compress_jumps),
            "valid": cyc.valid, "reason": cyc.reason}


FIGURES = {
    "miura_kinematics.png": fig_miura_kinematics,
    "free_stroke.png": fig_free_stroke,
    "block_force_map.png": fig_block_force_map,
    "block_force_deformation.png": fig_block_force_deformation,
    "kresling_energy.png": fig_kresling_energy,
    "kresling_bistability.png": fig_kresling_bistability,
    "actuation_cycle.png": fig_actuation_cycle,
    "compliant_path.png": fig_compliant_path,
}
"""File name -> figure function, in the order :func:`write_all` writes them."""


def write_all(out_dir, quick: bool = False) -> dict:
    """Write every figure of :data:`FIGURES` into ``out_dir``; returns files and numbers."""
    if not isinstance(out_dir, (str, os.PathLike)) or not str(out_dir):
        raise ValueError(f"out_dir={out_dir!r} is invalid: must be a folder path")
    if os.path.exists(out_dir) and not os.path.isdir(out_dir):
        raise ValueError(f"out_dir={str(out_dir)!r} is invalid: exists and is not a folder")
    os.makedirs(out_dir, exist_ok=True)
    files, data = [], {}
    for name, fn in FIGURES.items():
        path = os.path.join(out_dir, name)
        data[name] = fn(path, quick=quick)
        files.append(path)
    return {"files": files, "quick": bool(quick), "data": data}
