"""Evaluations per wall second of one CMA-ES generation: processes against rollout threads.

Each configuration runs ``origami_mj.optimize.optimize`` from scratch (a fresh folder
under a temporary directory, the same task, seed and population, so the same designs)
in its own Python process, one after another, ``--repeats`` rounds in turn:

* ``process``: ``--backend process --workers 2`` (one design per worker process);
* ``threads``: ``--backend threads --workers 2``: one process, the generation's teacher
  forcing stepped together through ``mujoco.rollout`` on 2 threads;
* ``threads-2proc``: ``--backend threads --processes 2 --workers 1``: two processes,
  each batching half the generation on one thread;
* ``threads-2proc-2thr``: the same with 2 threads per process.

Reported per run: wall seconds of ``optimize`` (worker start-up included: one generation
is all a run of this size does), evaluations per wall second, its ratio to the first
configuration in the same round, and per CPU second (the processes' user + system
time, which the other users of a shared machine do not change as much); then the same generation's designs once more on a warm
pool (``warm_*``: worker processes started and imported first, the steady state of a
long run, whose pool lives for the whole run), peak RSS (the driver's and the largest worker's, MiB)
and the total over the processes that ran at once divided by the designs they held at
once (per design in flight), the load average before and after, and whether every
configuration gave the same MSEs (they must: bit-identical records).

    .venv/bin/python benchmarks/optimize_threads.py --task quadratic --popsize 12 --json
    .venv/bin/python benchmarks/optimize_threads.py --smoke --popsize 12 --json
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile

CONFIGS = {"process": dict(backend="process", workers=2, processes=1),
           "threads": dict(backend="threads", workers=2, processes=1),
           "threads-2proc": dict(backend="threads", workers=1, processes=2),
           "threads-2proc-2thr": dict(backend="threads", workers=2, processes=2)}

CHILD = r"""
import json, resource, sys, time
from origami_mj.optimize import load_evaluations, optimize
from origami_mj.optimize.backends import make_pool
from origami_mj.optimize.tasks import task_api
sys.path.insert(0, sys.argv[2])
from optimize_threads import warm_up
a = json.loads(sys.argv[1])


def cpu():
    s, c = (resource.getrusage(w) for w in (resource.RUSAGE_SELF, resource.RUSAGE_CHILDREN))
    return s.ru_utime + s.ru_stime + c.ru_utime + c.ru_stime


c0 = cpu()
t = time.perf_counter()
optimize(a["task"], a["budget"], a["out"], workers=a["workers"], backend=a["backend"],
         processes=a["processes"], seed=a["seed"], smoke=a["smoke"], popsize=a["popsize"],
         progress=False)
cold = time.perf_counter() - t
cold_cpu = cpu() - c0  # the worker processes were reaped at the pool's shutdown
recs = sorted(load_evaluations(a["out"]), key=lambda r: r["key"])
api = task_api(a["task"], a["smoke"], input_seed=a["seed"])
with make_pool(a["backend"], a["workers"], None, a["processes"]) as pool:
    warm_up(pool, 2 * max(a["workers"], a["processes"]))
    fn = api.evaluate_steps if getattr(pool, "batched", False) else api.evaluate
    t = time.perf_counter()
    again = dict(pool.imap_unordered(fn, [(r["design"], a["seed"]) for r in recs]))
    warm = time.perf_counter() - t
print(json.dumps({"wall_seconds": cold, "cpu_seconds": cold_cpu, "warm_wall_seconds": warm,
                  "rss_self_mib": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
                  "rss_child_mib": resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024,
                  "mse": [r["mse"] for r in recs], "failed": sum(r["failed"] for r in recs),
                  "warm_same_mse": [again[i]["mse"] for i in range(len(recs))]
                  == [r["mse"] for r in recs]}))
"""


def _import_and_wait(seconds):
    import time

    import origami_mj.optimize.objective  # noqa: F401
    import origami_mj.reservoir.experiments  # noqa: F401  (what a first evaluation imports)

    time.sleep(seconds)
    return os.getpid()


def warm_up(pool, n):
    """Start and import in every worker process of ``pool`` (``n`` tasks of 0.5 s spread
    over them), so the timed generation is a long run's steady state."""
    inner = getattr(pool, "pool", None)
    if inner is None:  # in-process: the cold run imported everything
        return
    list(inner.map(_import_and_wait, [0.5] * n))


def _run(task, smoke, popsize, seed, cfg, out):
    args = dict(task=task, smoke=smoke, popsize=popsize, budget=popsize, seed=seed, out=out,
                **cfg)
    here = os.path.dirname(os.path.abspath(__file__))
    p = subprocess.run([sys.executable, "-c", CHILD, json.dumps(args), here], check=True,
                       capture_output=True, text=True)
    r = json.loads(p.stdout.strip().splitlines()[-1])
    r["evaluations_per_second"] = popsize / r["wall_seconds"]
    r["warm_evaluations_per_second"] = popsize / r["warm_wall_seconds"]
    r["evaluations_per_cpu_second"] = popsize / r["cpu_seconds"]
    # processes at once: the driver (which holds the designs for 'threads', processes=1)
    # plus the workers; designs held at once: one per process worker, all for one process
    workers = cfg["workers"] if cfg["backend"] == "process" else (
        cfg["processes"] if cfg["processes"] > 1 else 0)
    total = r["rss_self_mib"] + workers * r["rss_child_mib"]
    in_flight = cfg["workers"] if cfg["backend"] == "process" else popsize
    r.update(rss_total_mib=total, designs_in_flight=in_flight,
             rss_per_design_in_flight_mib=total / in_flight)
    return r


def breakdown(task, smoke, records, seed):
    """Each design of ``records`` evaluated alone on this thread, its teacher forcing's
    ``mujoco.rollout`` calls timed apart: the part rollout threads run without the GIL.
    The rest (settle, fit, closed loop) is Python and numpy on small arrays, which hold
    it most of the time, so one process needs at least sum(rest) seconds of wall time."""
    import time

    from threadpoolctl import threadpool_limits

    from origami_mj.optimize.tasks import task_api

    api = task_api(task, smoke, input_seed=seed)
    rows = []
    for r in records:
        gen = api.evaluate_steps(r["design"], seed)
        t0, in_rollout, reply, error = time.perf_counter(), 0.0, None, None
        with threadpool_limits(limits=1):
            while True:
                try:
                    sim, ctrl = gen.throw(error) if error is not None else gen.send(reply)
                except StopIteration as stop:
                    rec = stop.value
                    break
                t = time.perf_counter()
                try:
                    reply, error = sim.run(ctrl), None
                except Exception as exc:  # noqa: BLE001  (a diverging design)
                    reply, error = None, exc
                in_rollout += time.perf_counter() - t
        total = time.perf_counter() - t0
        rows.append({"key": r["key"], "seconds": total, "rollout_seconds": in_rollout,
                     "same_mse": rec["mse"] == r["mse"]})
    tot = sum(x["seconds"] for x in rows)
    rest = sum(x["seconds"] - x["rollout_seconds"] for x in rows)
    return {"designs": rows, "seconds": tot, "rollout_fraction": 1 - rest / tot,
            # 2 processes need tot / 2; one process at least max(tot / 2, rest)
            "bound_threads_over_processes_2_cores": (tot / 2) / max(tot / 2, rest)}


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--task", default="quadratic", choices=["quadratic", "vanderpol",
                                                          "lissajous"])
    p.add_argument("--smoke", action="store_true", help="the 5x5 smoke protocol")
    p.add_argument("--popsize", type=int, default=12)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--repeats", type=int, default=2)
    p.add_argument("--configs", nargs="+", default=list(CONFIGS), choices=list(CONFIGS))
    p.add_argument("--breakdown", type=int, default=0,
                   help="also time the rollout part of this many of the generation's "
                        "designs, one at a time (the bound on what threads can gain)")
    p.add_argument("--json", default=None, nargs="?", const="-",
                   help="print JSON (or write it to this file)")
    a = p.parse_args(argv)
    rounds = []
    with tempfile.TemporaryDirectory(prefix="optimize_threads_") as tmp:
        for rep in range(a.repeats):
            load0 = os.getloadavg()
            rnd = {}
            for name in a.configs:
                rnd[name] = _run(a.task, a.smoke, a.popsize, a.seed, CONFIGS[name],
                                 os.path.join(tmp, f"{name}_{rep}"))
                print(f"round {rep} {name}: {rnd[name]['wall_seconds']:.1f} s, "
                      f"{rnd[name]['evaluations_per_second']:.3f} evaluations/s; warm pool "
                      f"{rnd[name]['warm_evaluations_per_second']:.3f}/s, "
                      f"{rnd[name]['rss_total_mib']:.0f} MiB", file=sys.stderr, flush=True)
            base = rnd[a.configs[0]]
            for r in rnd.values():
                r["ratio_to_first"] = r["evaluations_per_second"] / base["evaluations_per_second"]
                r["warm_ratio_to_first"] = (r["warm_evaluations_per_second"]
                                            / base["warm_evaluations_per_second"])
            mses = [json.dumps(r["mse"]) for r in rnd.values()]
            rounds.append({"load_before": load0, "load_after": os.getloadavg(),
                           "same_mse_in_every_config": len(set(mses)) == 1, "runs": rnd})
        split = None
        if a.breakdown:
            from origami_mj.optimize import load_evaluations

            recs = sorted(load_evaluations(os.path.join(tmp, f"{a.configs[0]}_0")),
                          key=lambda r: r["key"])[:a.breakdown]
            load0 = os.getloadavg()
            split = breakdown(a.task, a.smoke, recs, a.seed)
            split.update(load_before=load0, load_after=os.getloadavg())
            print(f"breakdown: rollout {split['rollout_fraction']:.2f} of "
                  f"{split['seconds']:.1f} s", file=sys.stderr)
    out = {"task": a.task, "smoke": a.smoke, "popsize": a.popsize, "seed": a.seed,
           "cpus": os.cpu_count(), "configs": {k: CONFIGS[k] for k in a.configs},
           "rounds": rounds, "breakdown": split}
    if a.json == "-":
        print(json.dumps(out, indent=1))
    elif a.json:
        from origami_mj.atomic import atomic_write_json

        atomic_write_json(a.json, out)
    return out


if __name__ == "__main__":
    main()
