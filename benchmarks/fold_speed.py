"""Folding speed and accuracy: origami_mj.fold on FOLD crease patterns, one core.

    .venv/bin/python benchmarks/fold_speed.py [--quick] [--json OUT.json]

Tables (each row one fold from the flat crease pattern):
  * Miura-ori FOLD files of n x n vertices (the closed form's fold angles at theta =
    60 deg as edges_foldAngle), 0 -> 100 %: wall and CPU seconds, Newton iterations,
    largest bar strain, and the node positions against the closed form (miura_geom,
    Eq. 2.1) after the best rigid motion, relative to the sheet size;
  * square-twist tessellations (flat-foldable, not rigid-foldable), 0 -> 50 %;
  * accuracy against the solver's tolerance on a 9 x 9 Miura sheet.
BLAS/OpenMP threads are limited to one before numpy loads ("one core").
"""

from __future__ import annotations

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import math  # noqa: E402
import platform  # noqa: E402
import subprocess  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

from origami_mj.atomic import atomic_write_json  # noqa: E402
from origami_mj.mechanics.folding import fold  # noqa: E402
from origami_mj.patterns import from_fold, miura_ori, square_twist_fold, to_fold  # noqa: E402

THETA = math.radians(60.0)


def miura_document(n: int) -> tuple[dict, np.ndarray]:
    """FOLD document of the flat n x n Miura sheet targeting the closed form at THETA."""
    flat = miura_ori(n, n, fold_angle=0.0)
    folded = miura_ori(n, n, fold_angle=THETA)
    flat.mv = folded.mv
    flat.target_angles = np.where(flat.hinge_kind == 0, folded.fold_angles(), np.nan)
    return to_fold(flat), folded.nodes


def aligned_error(x, y) -> float:
    x0, y0 = x - x.mean(axis=0), y - y.mean(axis=0)
    u, _, vt = np.linalg.svd(x0.T @ y0)
    rot = u @ np.diag([1.0, 1.0, np.sign(np.linalg.det(u @ vt))]) @ vt
    return float(np.max(np.linalg.norm(x0 @ rot - y0, axis=1)))


def timed_fold(pattern, percent, **kw):
    c0 = time.process_time()
    rep = fold(pattern, percent, **kw)
    rep["cpu_seconds"] = time.process_time() - c0
    return rep


def miura_row(n: int, tol: float = 1e-9) -> dict:
    doc, closed = miura_document(n)
    pattern = from_fold(doc)
    rep = timed_fold(pattern, 100.0, tol=tol)
    size = float(np.ptp(closed, axis=0).max())
    return {"pattern": f"miura {n}x{n}", "vertices": rep["vertices"], "edges": rep["edges"],
            "percent": 100.0, "tol": tol, "wall_s": rep["wall_seconds"],
            "cpu_s": rep["cpu_seconds"], "newton_iterations": rep["newton_iterations"],
            "steps": rep["steps"], "max_strain": rep["max_strain"],
            "position_error_rel": aligned_error(rep["positions"], closed) / size,
            "facet_energy_share": rep["facet_energy_share"], "converged": rep["converged"]}


def twist_row(cells: int, percent: float = 50.0) -> dict:
    pattern = from_fold(square_twist_fold(cells))
    rep = timed_fold(pattern, percent)
    return {"pattern": f"square twist {cells}x{cells}", "vertices": rep["vertices"],
            "edges": rep["edges"], "percent": percent, "wall_s": rep["wall_seconds"],
            "cpu_s": rep["cpu_seconds"], "newton_iterations": rep["newton_iterations"],
            "steps": rep["steps"], "max_strain": rep["max_strain"],
            "max_angle_error_rad": rep["max_angle_error_rad"],
            "facet_energy_share": rep["facet_energy_share"], "converged": rep["converged"]}


def _commit() -> str:
    try:
        return subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True,
                              text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def _print(rows, keys):
    print(" | ".join(keys))
    for r in rows:
        print(" | ".join(f"{r[k]:.3g}" if isinstance(r[k], float) else str(r[k]) for k in keys),
              flush=True)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="small sizes only (a smoke run)")
    ap.add_argument("--json", metavar="OUT", help="write the rows to this JSON file")
    args = ap.parse_args(argv)
    sizes = (5, 9) if args.quick else (9, 21, 31, 41)
    cells = (1, 2) if args.quick else (1, 3, 5)
    miura = [miura_row(n) for n in sizes]
    _print(miura, ["pattern", "vertices", "edges", "wall_s", "cpu_s", "newton_iterations",
                   "max_strain", "position_error_rel", "converged"])
    twist = [twist_row(c) for c in cells]
    _print(twist, ["pattern", "vertices", "edges", "percent", "wall_s", "cpu_s",
                   "newton_iterations", "max_strain", "facet_energy_share", "converged"])
    accuracy = [miura_row(9, tol) for tol in (1e-5, 1e-7, 1e-9, 1e-11)]
    _print(accuracy, ["pattern", "tol", "newton_iterations", "max_strain",
                      "position_error_rel"])
    if args.json:
        atomic_write_json(args.json, {"commit": _commit(), "machine": platform.node(),
                                      "processor": platform.processor(),
                                      "load_average": os.getloadavg(), "miura": miura,
                                      "square_twist": twist, "accuracy": accuracy})
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
