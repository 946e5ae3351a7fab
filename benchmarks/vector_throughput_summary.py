"""Tables the runs of ``benchmarks/vector_throughput.py`` (issue 15, item 3): per env and
N, each run's thread speedup with the raw stepping's in the same sets, the env's share of
the raw stepping (set by set, pooled over the runs given), and the speedups of the quiet
runs (those whose raw stepping reached 1.9x: the machine's two cores mostly free of other
tenants).

    .venv/bin/python benchmarks/vector_throughput_summary.py benchmarks/results/vector_step_end/*.json [--json]
"""

from __future__ import annotations

import argparse
import json
import re

import numpy as np


def pooled(results: list[dict]) -> dict:
    """The env's share of the raw stepping, set by set, pooled over the runs ``results``
    (one env and N)."""
    share = [np.asarray(r["seconds_per_set"]["vector_1"]) /
             np.asarray(r["seconds_per_set"]["vector_n"]) /
             (np.asarray(r["seconds_per_set"]["raw_1"]) /
              np.asarray(r["seconds_per_set"]["raw_n"]))
             for r in results if "seconds_per_set" in r]
    if not share:
        return {"sets": 0}
    share = np.concatenate(share)
    q = np.percentile(share, [25, 50, 75])
    return {"sets": int(share.size), "share_of_raw": {"median": float(q[1]),
                                                      "q25": float(q[0]), "q75": float(q[2])}}


def _natural(path: str) -> list:
    """``run_10`` after ``run_9``."""
    return [int(p) if p.isdigit() else p for p in re.split(r"(\d+)", path)]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("files", nargs="+", help="vector_throughput.py --json outputs")
    ap.add_argument("--quiet-raw", type=float, default=1.9,
                    help="a run is quiet where its raw stepping's median speedup reached "
                         "this")
    ap.add_argument("--json", action="store_true", help="print the summary as JSON")
    args = ap.parse_args(argv)
    runs: dict[tuple, list] = {}
    for path in sorted(args.files, key=_natural):
        with open(path) as f:
            for r in json.load(f)["results"]:
                runs.setdefault((r["env"], r["num_envs"]), []).append((path, r))
    out = []
    for (env, n), rs in sorted(runs.items()):
        each = [{"file": p, "thread_speedup": r["thread_speedup"]["median"],
                 "raw_thread_speedup": r["raw_thread_speedup"]["median"]} for p, r in rs]
        quiet = [e["thread_speedup"] for e in each if e["raw_thread_speedup"] >= args.quiet_raw]
        s = {"env": env, "num_envs": n, "runs": each, **pooled([r for _, r in rs]),
             "quiet_raw": args.quiet_raw, "quiet_runs_thread_speedup": quiet}
        out.append(s)
        if not args.json:
            cells = ", ".join(f"{e['thread_speedup']:.2f} ({e['raw_thread_speedup']:.2f})"
                              for e in each)
            line = f"{env} N={n}: {len(each)} runs, speedup (raw) {cells}"
            if s["sets"]:
                sh = s["share_of_raw"]
                line += (f"; share of raw over {s['sets']} sets {sh['median']:.3f} "
                         f"[{sh['q25']:.3f}, {sh['q75']:.3f}]")
            line += (f"; runs with raw >= {args.quiet_raw}: "
                     + (", ".join(f"{x:.2f}" for x in quiet) if quiet else "none"))
            print(line)
    if args.json:
        print(json.dumps(out, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
