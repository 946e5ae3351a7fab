"""What the plugin's per-step divergence watch costs, as a ratio measured in one run.

    .venv/bin/python benchmarks/watch_cost.py [--json] [--rounds R] [--nstep N]

``lattice_plugin.c`` is compiled twice more with the same flags under two other plugin
names, once as it is and once with ``-DORIGAMI_NO_WATCH`` (the strain, excursion and
finiteness checks compiled out); both are loaded into this process, and the 9x9 baseline of ``benchmarks/lattice_speed.py`` (Table
5.1 sheet, 17 input creases driven at 5 Hz, 112 sensed creases, no gravity) is stepped by
``mujoco.rollout`` with each, in interleaved rounds (thread CPU time). The cost is the
ratio of the fastest rounds minus one: on a shared machine the slow rounds measure the
other processes (the median is reported too). Needs the C compiler that built the package.

Then what it catches: the README's 9x9 scene (17 inputs, 112 sensors) with Euler at
5e-4, 4.7e-4, 4.4e-4 and 4e-4 s (stable up to ~0.44 ms) driven by sin(2 pi 5 t) for 4000
steps, once with the bounds off (the largest strain and excursion of the run, from the
plugin's running maxima) and once with the defaults (where it raises, or not).

Writes benchmarks/results/watch_cost.json.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import sysconfig
import tempfile
import time

import mujoco
import numpy as np
from mujoco import rollout

import origami_mj  # noqa: F401  (registers the plugin with the watch)
from origami_mj.atomic import atomic_write_json
from origami_mj.mjcf.builder import compile_model, mjcf_xml
from origami_mj.mjcf.plugin import PLUGIN_NAME
from origami_mj.reservoir.sheet import baseline_pattern, baseline_scene

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.join(HERE, "..", "origami_mj", "mjcf", "native", "lattice_plugin.c")
TWINS = {"watch": "origami.lattice_bench_watch", "no_watch": "origami.lattice_bench_nowatch"}


def build_twin(folder: str, name: str, watch: bool) -> str:
    """Compile the plugin as ``name`` (the compile flags of setup.py), return the path."""
    mj = os.path.dirname(mujoco.__file__)
    out = os.path.join(folder, name + ".so")
    cc = sysconfig.get_config_var("CC") or "cc"
    cmd = cc.split() + [
        "-O3", "-std=c11", "-fno-math-errno", "-shared", "-fPIC",
        *([] if watch else ["-DORIGAMI_NO_WATCH"]), f'-DORIGAMI_LATTICE_NAME="{name}"',
        "-I", os.path.join(mj, "include"), SOURCE, "-o", out, "-L", mj,
        f"-l:libmujoco.so.{mujoco.__version__}", f"-Wl,-rpath,{mj}"]
    subprocess.run(cmd, check=True)
    return out


def step_cost(m: mujoco.MjModel, nstep: int) -> float:
    d = mujoco.MjData(m)
    state = np.empty(mujoco.mj_stateSize(m, mujoco.mjtState.mjSTATE_FULLPHYSICS))
    mujoco.mj_getState(m, d, state, mujoco.mjtState.mjSTATE_FULLPHYSICS)
    t = (np.arange(nstep) + 0.5) * m.opt.timestep
    u = np.sin(2 * np.pi * 5.0 * t)[None, :, None]
    # CPU time of this thread (rollout with one MjData steps on the calling thread): less
    # sensitive than wall time to other processes on a shared machine
    t0 = time.thread_time()
    rollout.rollout(m, d, state[None], u)
    return (time.thread_time() - t0) / nstep


def catches() -> dict:
    """The README scene past and below Euler's stable step: maxima, and where it raises."""
    import math

    from origami_mj.mjcf import ActuatedCreases, Scene, build
    from origami_mj.patterns import appendix_fixed_axes, miura_ori
    from origami_mj.simulation import DivergenceError, LatticeSimulation

    pattern = miura_ori(9, 9, a=0.016, b=0.010, sector_angle=np.radians(50),
                        fold_angle=np.radians(60))
    inputs = np.random.default_rng(0).choice(pattern.groups["fold"], 17, replace=False)
    out = {}
    for dt in (5e-4, 4.7e-4, 4.4e-4, 4e-4):
        scene = Scene(fixed_axes=appendix_fixed_axes(pattern),
                      actuation=[ActuatedCreases("input", inputs, weight=0.5)],
                      sensors=pattern.groups["fold"], integrator="Euler", timestep=dt)
        row = {}
        for bounds in ("off", "default"):
            kw = {"max_strain": math.inf, "max_excursion": math.inf} if bounds == "off" else {}
            sim = LatticeSimulation(build(pattern, scene.replace(**kw)))
            try:
                sim.run(controls=lambda t: np.sin(2 * np.pi * 5 * t)[:, None], nstep=4000)
                h = sim.health()
                row[bounds] = {"raised": False, "max_strain": h["max_strain"],
                               "max_excursion_rad": h["max_excursion"]}
            except DivergenceError as exc:
                row[bounds] = {"raised": True, "time": exc.time, "reason": exc.reason,
                               "crease": exc.crease, "bar": exc.bar, "message": str(exc)}
        out[f"{dt:g}"] = row
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--rounds", type=int, default=41)
    ap.add_argument("--nstep", type=int, default=1000)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)
    p = baseline_pattern()
    scenes = {}
    base = baseline_scene(p, np.random.default_rng(0), gravity=False, draw_facets=False)
    scenes["RK4 0.5 ms"] = base
    scenes["Euler 0.4 ms"] = base.replace(integrator="Euler", timestep=4e-4)
    results = {}
    with tempfile.TemporaryDirectory() as tmp:
        for key, name in TWINS.items():
            mujoco.mj_loadPluginLibrary(build_twin(tmp, name, watch=key == "watch"))
        for label, scene in scenes.items():
            xml = mjcf_xml(p, scene)
            models = {k: compile_model(xml.replace(f'"{PLUGIN_NAME}"', f'"{name}"'))
                      for k, name in TWINS.items()}
            times = {k: [] for k in models}
            for k, m in models.items():  # warm up
                step_cost(m, 200)
            for _ in range(args.rounds):
                for k, m in models.items():
                    times[k].append(step_cost(m, args.nstep))
            best = {k: float(np.min(v)) for k, v in times.items()}
            med = {k: float(np.median(v)) for k, v in times.items()}
            results[label] = {
                "us_per_step_watch": 1e6 * best["watch"],
                "us_per_step_no_watch": 1e6 * best["no_watch"],
                "watch_cost": best["watch"] / best["no_watch"] - 1.0,
                "watch_cost_of_medians": med["watch"] / med["no_watch"] - 1.0,
                "rounds": args.rounds, "nstep": args.nstep,
            }
    caught = catches()
    out = {"scenario": "9x9 baseline, 17 inputs at 5 Hz, 112 sensors, mujoco.rollout",
           "results": results, "catches": caught,
           "command": "python benchmarks/watch_cost.py " + " ".join(argv or sys.argv[1:])}
    os.makedirs(os.path.join(HERE, "results"), exist_ok=True)
    atomic_write_json(os.path.join(HERE, "results", "watch_cost.json"), out, indent=2)
    if args.json:
        print(json.dumps(out, indent=2))
    else:
        for label, r in results.items():
            print(f"{label}: {r['us_per_step_watch']:.2f} us/step with the watch, "
                  f"{r['us_per_step_no_watch']:.2f} without (fastest of {r['rounds']} rounds): "
                  f"cost {100 * r['watch_cost']:+.2f} % (of medians "
                  f"{100 * r['watch_cost_of_medians']:+.2f} %)")
        for dt, row in caught.items():
            off, on = row["off"], row["default"]
            said = (f"raises at t = {on['time']:.4g} s ({on['reason']}, crease {on['crease']}, "
                    f"bar {on['bar']})" if on["raised"] else "does not raise")
            print(f"Euler {dt} s: bounds off: largest strain {off['max_strain']:.3g}, "
                  f"excursion {off['max_excursion_rad']:.3g} rad; default bounds: {said}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
