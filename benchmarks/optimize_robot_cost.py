"""CPU cost of one robot-speed evaluation of ``origami-mj optimize`` (issue 16).

Scores the base design of ``crawler-speed`` and / or ``quadruped-speed`` (the issue 9
robots: the Miura crawler at 0.5 Hz, the walking trot at 1.5 Hz) with the optimiser's
evaluation and prints its speed, whether it failed, and the process CPU and wall seconds.

    .venv/bin/python benchmarks/optimize_robot_cost.py --tasks crawler-speed quadruped-speed
"""

from __future__ import annotations

import argparse
import json
import time


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--tasks", nargs="+", default=["crawler-speed", "quadruped-speed"],
                   choices=["crawler-speed", "quadruped-speed"])
    p.add_argument("--seed", type=int, default=0)
    a = p.parse_args(argv)
    from origami_mj.robots.miura_crawler import design_task as crawler
    from origami_mj.robots.quadruped import design_task as quadruped

    out = {}
    for task in a.tasks:
        mod = crawler if task == "crawler-speed" else quadruped
        c0, w0 = time.process_time(), time.perf_counter()
        r = mod.evaluate(mod.decode(mod.base_vector()), a.seed)
        out[task] = {"speed": r["speed"], "failed": r["failed"], "error": r["error"],
                     "cpu_s": time.process_time() - c0, "wall_s": time.perf_counter() - w0}
        print(json.dumps({task: out[task]}), flush=True)
    return out


if __name__ == "__main__":
    main()
