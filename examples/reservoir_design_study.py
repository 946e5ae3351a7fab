"""Section 5.5 design studies: how the origami's physical design sets its computing power.

    .venv/bin/python examples/reservoir_design_study.py --study feedback --designs 72
    .venv/bin/python examples/reservoir_design_study.py --study mass --base-seed 17 --workers 12
    .venv/bin/python examples/reservoir_design_study.py --study geometry --designs 300 --task vanderpol
    .venv/bin/python examples/reservoir_design_study.py --study fraction --designs 192
    .venv/bin/python examples/reservoir_design_study.py --task modulation --workers 1
    .venv/bin/python examples/reservoir_design_study.py --study feedback --smoke --json

Studies (``origami_mj.reservoir.studies``): ``feedback`` (random feedback crease
distributions, Fig. 5.8 "FB"), ``mass`` / ``stiffness`` / ``perturbation`` (Table 5.4's
random nodal masses, crease stiffness, correlated vertex perturbation on the base design
``--base-seed``, the best of the feedback study; "M", "K_f", "V"), ``geometry`` (a/b x
sector angle at fold angles 50/60/70 deg, Fig. 5.9) and ``fraction`` (feedback fractions
0.2-0.5 with N_s = N and N_s = N_a, Fig. 5.10). Each design is trained on ``--task``
(teacher forcing for ``--train-seconds``, default 100 s, 500 s for ``modulation`` as in
C.2; closed loop for ``--closed-seconds``; C.2's closed-loop MSE of the first 10 s, Eq.
5.17) on ``--workers`` local processes (or Ray with
``--backend ray``). Every finished design is appended to ``OUT/results.jsonl`` at once
with its wall time; rerunning the same command resumes (designs already in the file are
skipped); ``OUT/manifest.json`` names the study, task and settings, and a rerun with other
ones, or a damaged results file, stops with one line saying what to do (``--repair`` keeps
the good records and sets the rest aside). Writes ``OUT/study.png`` and ``OUT/summary.json``. Levers: ``--ridge``
(readout lambda; 0 = Eq. 5.15's pseudo-inverse), ``--noise`` (training-state noise, the
text's 1e-3 rad), ``--preset`` / ``--timestep`` (integrator: 'fast' = Euler, 'balanced' =
RK4, with the step in s; default Euler 2 ms), ``--feedback-in-range`` (the capped
feedback weight instead of C.2's mean). ``--smoke``: 3 designs of a
5x5 sheet, 30 s of training - a run of seconds.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time

import origami_mj  # noqa: F401
from origami_mj.atomic import atomic_write_json
from origami_mj.run_folder import RunFolderError, check_out, open_manifest
from origami_mj.reservoir.study_plots import plot_study
from origami_mj.reservoir.studies import (
    STUDIES,
    TASKS,
    make_designs,
    run_study,
    summarize,
)


def main(argv=None) -> dict:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--study", choices=STUDIES, default="feedback")
    p.add_argument("--designs", type=int, default=72, help="number of designs (72 in 5.5.1)")
    p.add_argument("--task", default="quadratic", choices=TASKS)
    p.add_argument("--workers", type=int, default=None, help="processes (default: all cores)")
    p.add_argument("--backend", choices=("process", "ray", "serial"), default="process")
    p.add_argument("--out", default=None, help="output folder (default out/study_<study>)")
    p.add_argument("--rows", type=int, default=9)
    p.add_argument("--cols", type=int, default=9)
    p.add_argument("--base-seed", type=int, default=0,
                   help="reservoir seed of the base design (mass/stiffness/perturbation/geometry)")
    p.add_argument("--train-seconds", type=float, default=None,
                   help="teacher forcing, s (default: 100; modulation: C.2's 500)")
    p.add_argument("--washout", type=float, default=None,
                   help="s discarded (default: 15; modulation: 30)")
    p.add_argument("--train", type=float, default=None,
                   help="s fitted after the washout (default: 51; modulation: up to 2/3)")
    p.add_argument("--closed-seconds", type=float, default=20.0)
    p.add_argument("--ridge", type=float, default=None, help="readout ridge lambda (default 0)")
    p.add_argument("--noise", type=float, default=None,
                   help="training-state noise amplitude, rad (default: the text's 1e-3)")
    p.add_argument("--preset", choices=("fast", "balanced", "reference"), default=None,
                   help="integrator: fast = Euler (default), balanced/reference = RK4")
    p.add_argument("--timestep", type=float, default=None,
                   help="integrator step, s (default 0.002)")
    p.add_argument("--feedback-in-range", action="store_true",
                   help="cap the feedback weights so every rest angle stays in range "
                        "(not C.2's rule; the default is C.2's mean weight)")
    p.add_argument("--rest-seconds", type=float, default=None,
                   help="also run each design's closed loop from total rest for this long, s, "
                        "and count the designs that recover the cycle (default: off)")
    p.add_argument("--chi-fraction", type=float, default=0.4,
                   help="vertex perturbation chi / a (Table 5.4: 0.4)")
    p.add_argument("--smoke", action="store_true", help="3 designs, 5x5 sheet, 30 s: seconds")
    p.add_argument("--repair", action="store_true",
                   help="resume a damaged folder: keep the good records, set the rest aside")
    p.add_argument("--no-progress", action="store_true")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    a = p.parse_args(argv)
    fields = {"closed_seconds": a.closed_seconds}
    for name in ("train_seconds", "washout", "train", "ridge", "noise", "preset", "timestep",
                 "rest_seconds"):
        if getattr(a, name) is not None:
            fields[name] = getattr(a, name)
    if a.feedback_in_range:
        fields["feedback_in_range"] = True
    rows, cols, n = a.rows, a.cols, a.designs
    if a.smoke:
        rows = cols = 5
        n = 3 if a.study != "geometry" else 12
        fields.update(train_seconds=30.0, washout=5.0, train=20.0, closed_seconds=10.0)
    out = check_out(a.out) if a.out is not None else \
        os.path.join("out", f"study_{a.study}" + ("_smoke" if a.smoke else ""))
    designs = make_designs(a.study, n, task=a.task, rows=rows, cols=cols,
                           base_seed=a.base_seed, chi_fraction=a.chi_fraction, **fields)
    if a.smoke and a.study == "geometry":
        designs = designs[::4]
    os.makedirs(out, exist_ok=True)
    t0 = time.perf_counter()
    results_path = os.path.join(out, "results.jsonl")
    # what makes the study what it is (more --designs extend it; workers do not matter)
    identity = {"study": a.study, "task": a.task, "rows": rows, "cols": cols,
                "base_seed": a.base_seed, "chi_fraction": a.chi_fraction, "smoke": a.smoke,
                "fields": fields}
    open_manifest(os.path.join(out, "manifest.json"), "design_study", identity, identity,
                  data_files=[results_path], repair=a.repair)
    records = run_study(designs, results_path, workers=a.workers, backend=a.backend,
                        progress=not a.no_progress, repair=a.repair)
    figure = plot_study(records, os.path.join(out, "study.png"))
    summary = {"study": a.study, "task": a.task, "designs": len(designs),
               "results": results_path, "figure": figure,
               "wall_seconds": time.perf_counter() - t0,
               "summary": summarize(records)[a.study],
               "per_design": [{"id": r["id"], "mse": r["mse"], "failed": r["failed"],
                               "wall_seconds": r["wall_seconds"]} for r in records]}
    atomic_write_json(os.path.join(out, "summary.json"), summary, indent=1, allow_nan=False)
    if a.json:
        print(json.dumps(summary, indent=1, allow_nan=False))
    else:
        s = summary["summary"]
        print(f"{a.study}: {s['designs']} designs, {s['failed']} failed, MSE mean "
              f"{s['mse_mean']}, median {s['mse_median']}, best {s['best_id']} "
              f"({s['mse_min']}); "
              f"{s['wall_seconds_mean']:.2f} s per design; figure {figure}"
              + (f"; recovered from rest: {s['recovered']} of {s['recovery_tested']}"
                 if "recovered" in s else ""))
    return summary


if __name__ == "__main__":
    try:
        main()
    except RunFolderError as exc:  # one line saying which file and what to do
        sys.exit(f"reservoir_design_study.py: error: {exc}")
