"""Throughput of the native vector envs (issue 15, item 3), ratios measured in one run.

For each env, with N worlds on ``--threads`` threads:

* ``thread_speedup``: env steps per second of the vector env on ``--threads`` threads
  over the same vector env on one thread (the target: >= 1.8x on 2 cores);
* ``python_overhead``: the vector env's step time over the *raw stepping* of the same
  worlds: the C stepping calls of one step (the same models, initial states and
  controls, recorded) replayed on copies of the worlds with the same threads (the
  target: <= 1.2x at N = 64); ``python_overhead_1thread``: both on one thread;
  ``python_overhead_inenv``: the step time over the time spent inside its own C stepping
  calls (the definition of the earlier runs; the stepping runs slower inside the env than
  replayed, its caches disturbed by the Python between the calls);
* ``raw_thread_speedup``: the raw stepping on ``--threads`` threads over one thread, the
  machine's ceiling for ``thread_speedup`` (what threads give without any Python);
* ``speedup_of_raw``: ``thread_speedup`` over ``raw_thread_speedup``, set by set: what
  share of the machine's ceiling the env gets (the other tenants slow both alike);
* ``per_world_vs_single``: env steps per second per world of the vector env over a
  single env's (the single env steps one world through the same code).

The machine is shared, so the settings are timed in ``--rounds`` x ``--steps`` sets, each
timing every setting once (one vector step, one replay, four single-env steps) back to
back, and each ratio is taken within a set; the median over the sets is reported, with
the quartiles; every set's seconds per call are in the JSON (``seconds_per_set``).

    .venv/bin/python benchmarks/vector_throughput.py --num-envs 64 --threads 2 --json out.json
"""

from __future__ import annotations

import argparse
import os
import time

import gymnasium as gym
import mujoco
import numpy as np
import origami_mj.envs  # noqa: F401
from origami_mj.atomic import atomic_write_json
from origami_mj.envs._native import INTEGRATION, WorldStepper
from origami_mj.simulation.world_states import step_worlds

IDS = ["KreslingCrawler-v0", "CompliantCrawler-v0", "MiuraReservoir-v0", "MiuraCrawler-v0",
       "OrigamiManipulator-v0", "OrigamiQuadruped-v0"]


def _seconds_per_call(f, n):
    t = time.perf_counter()
    for _ in range(n):
        f()
    return (time.perf_counter() - t) / n


def record_step(venv, actions) -> list:
    """The chunks (models, initial states under mjSTATE_INTEGRATION, controls,
    control_spec, switches) of one vector step of ``venv`` under ``actions``."""
    st = venv._stepper
    st.record = []
    venv.step(actions)
    calls, st.record = st.record, None
    return calls


class RawReplay:
    """Recorded chunks (:func:`record_step`) replayed by the same C stepping on ``nthread``
    threads, on MjData of their own: :meth:`prepare` sets each chunk's worlds to its
    recorded initial states (once, before the timing), a call steps them all, each call
    from where the last one left them: the C stepping called back to back, as the env
    calls it (setting the states before every timed call would leave them in the cache
    and time a warmer stepping than any loop gets). The worlds' addresses are taken once,
    so a call is the C stepping and nothing else. (A robot's anchor rule writes the
    recorded copies of the anchor memories and the models' ground sites: timing only.)"""

    def __init__(self, calls, nthread: int):
        self.calls = calls
        self.stepper = WorldStepper(calls[0][0][0], nthread=nthread)
        self.worlds = [[mujoco.MjData(m) for m in c[0]] for c in calls]
        self.addr = [(np.array([m._address for m in c[0]], dtype=np.uintp),
                      np.array([d._address for d in ds], dtype=np.uintp))
                     for c, ds in zip(calls, self.worlds)]
        self.pool = self.stepper._pool_for(max(len(c[0]) for c in calls))

    def prepare(self):
        for (models, init, _, _, _), datas in zip(self.calls, self.worlds):
            for m, d, x in zip(models, datas, init):
                mujoco.mj_setState(m, d, x, INTEGRATION)

    def __call__(self):
        for (_, _, ctrl, spec, switches), (ma, da) in zip(self.calls, self.addr):
            step_worlds(self.pool, ma, da, ctrl, spec, switches=switches)

    def close(self):
        self.stepper.close()


def measure(env_id, num_envs, threads, n_steps, rounds, kwargs):
    full = f"origami_mj/{env_id}"
    rng = np.random.default_rng(0)
    single = gym.make(full, **kwargs).unwrapped
    single.reset(seed=0)
    a1 = rng.uniform(single.action_space.low, single.action_space.high,
                     single.action_space.shape)
    # one vector env stepped in each thread set-up in turn: the same worlds throughout
    v = gym.make_vec(full, num_envs=num_envs, vectorization_mode="vector_entry_point",
                     nthread=threads, **kwargs).unwrapped
    v.reset(seed=0)
    acts = rng.uniform(v.single_action_space.low, v.single_action_space.high,
                       (num_envs, *v.single_action_space.shape))
    # the same step's calls for both: one and ``threads`` threads replay identical work
    calls = record_step(v, acts)
    raw = {1: RawReplay(calls, 1), threads: RawReplay(calls, threads)}
    steppers = {threads: v._stepper, 1: WorldStepper(v.envs[0]._world()[0], nthread=1)}

    def vec(nt):
        def f():
            v._stepper = steppers[nt]
            v.step(acts)
        return f

    settings = {"single": (lambda: single.step(a1), 4), "vector_1": (vec(1), 1),
                "vector_n": (vec(threads), 1), "raw_1": (raw[1], 1),
                "raw_n": (raw[threads], 1)}
    prep = {"raw_1": raw[1].prepare, "raw_n": raw[threads].prepare}
    for k, (f, n) in settings.items():
        prep.get(k, lambda: None)()
        f()  # warm: pools, caches
    t = {k: [] for k in settings}
    inenv = []
    order = list(settings)
    # each set times every setting once, back to back (a vector step takes milliseconds
    # to seconds), in an order reversed from one set to the next so that a drift of the
    # machine's speed does not favour one setting; the ratios are taken within a set
    for s in range(rounds * n_steps):
        for k in (order if s % 2 == 0 else order[::-1]):
            f, n = settings[k]
            p0 = steppers[threads].physics_seconds
            t[k].append(_seconds_per_call(f, n))
            if k == "vector_n":
                inenv.append(t[k][-1] * n / (steppers[threads].physics_seconds - p0))
    for r in raw.values():
        r.close()
    steppers[1].close()
    v.close()
    single.close()
    t = {k: np.array(x) for k, x in t.items()}

    def stat(x):
        q = np.percentile(x, [25, 50, 75])
        return {"median": float(q[1]), "q25": float(q[0]), "q75": float(q[2])}

    return {"env": env_id, "num_envs": num_envs, "threads": threads,
            "sets": rounds * n_steps,
            "loadavg_1min": os.getloadavg()[0],
            "single_steps_per_s": float(1 / np.median(t["single"])),
            "vector_steps_per_s_1thread": float(1 / np.median(t["vector_1"])),
            "vector_steps_per_s": float(1 / np.median(t["vector_n"])),
            "thread_speedup": stat(t["vector_1"] / t["vector_n"]),
            "raw_thread_speedup": stat(t["raw_1"] / t["raw_n"]),
            # the env's share of the machine's ceiling, set by set: the other tenants
            # slow both settings of a set alike, so this moves less than either
            "speedup_of_raw": stat((t["vector_1"] / t["vector_n"]) / (t["raw_1"] / t["raw_n"])),
            "python_overhead": stat(t["vector_n"] / t["raw_n"]),
            "python_overhead_inenv": stat(np.array(inenv)),
            "python_overhead_1thread": stat(t["vector_1"] / t["raw_1"]),
            "per_world_vs_single": stat(t["single"] * num_envs / t["vector_n"]),
            "seconds_per_set": {k: x.tolist() for k, x in t.items()}}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--envs", nargs="+", default=IDS)
    ap.add_argument("--num-envs", type=int, default=64)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--steps", type=int, default=4, help="timing sets per round")
    ap.add_argument("--rounds", type=int, default=9)
    ap.add_argument("--json")
    args = ap.parse_args(argv)
    out = []
    for env_id in args.envs:
        r = measure(env_id, args.num_envs, args.threads, args.steps, args.rounds,
                    {"max_episode_steps": None})  # no truncation while timed
        def m(k):
            return f"{r[k]['median']:.2f}x [{r[k]['q25']:.2f}, {r[k]['q75']:.2f}]"
        print(f"{env_id} N={r['num_envs']}, {args.threads} threads, median [quartiles] of "
              f"{r['sets']} sets: thread speedup {m('thread_speedup')} (raw stepping "
              f"{m('raw_thread_speedup')}; the env's share of it {m('speedup_of_raw')});"
              f" python overhead {m('python_overhead')} (over "
              f"the in-env stepping {m('python_overhead_inenv')}; 1 thread "
              f"{m('python_overhead_1thread')}); per world vs single "
              f"{m('per_world_vs_single')}; {r['vector_steps_per_s'] * r['num_envs']:.0f} "
              f"env steps/s (load average {r['loadavg_1min']:.1f} on {os.cpu_count()} cores)",
              flush=True)
        out.append(r)
    if args.json:
        atomic_write_json(args.json, {"cpu_count": os.cpu_count(), "loadavg": os.getloadavg(),
                                      "results": out}, indent=1)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
