"""Speed and accuracy of the 9x9 lattice baseline (Table 5.1), measured as ratios in one run.

    .venv/bin/python benchmarks/lattice_speed.py [--json] [--quick]

Scenario (as in shared/notes/mujoco-findings.md): the Table 5.1 sheet with its 17 input
creases driven by u(t) = sin(2 pi 5 t) (Eq. 5.12, W_in = 0.5 rad), all 112 fold creases
sensed, no gravity, 2 s. Inputs are updated at every step (mujoco.rollout, loop in C),
sampled where the integrator wants it (RK4: each step's midpoint, which makes the
zero-order hold second-order accurate; Euler family: the step's start); the other choice
is measured as a lever.

1. Step cost (median of interleaved rounds) of: the full model; the same model with hinge
   forces switched off (hinges still sensed; bars, damping, sensors unchanged); MuJoCo's
   floor (the 81 vertex bodies and their slide joints, no plugin). Hinge overhead =
   full / hinges-off - 1.
2. Accuracy: max crease-angle error over the 2 s against RK4 at 1e-5 s, sampled every
   10 ms, for each integrator and step; wall time of the same 2 s; real-time factor.
3. The dissertation's MATLAB code in GNU Octave (shared/notes/seed-code-facts.md):
   0.17 s CPU per right-hand side, 143-216 s CPU per simulated second of open-loop
   training; our ratio against that figure.

Writes benchmarks/results/lattice_speed.json and lattice_pareto.png.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import time

import mujoco
import numpy as np
from mujoco import rollout

import origami_mj  # noqa: F401
from origami_mj.atomic import atomic_write_json, save_figure
from origami_mj.mjcf.builder import compile_model, mjcf_xml
from origami_mj.mjcf.presets import PRESETS, input_sampling
from origami_mj.reservoir.sheet import baseline_pattern, baseline_scene

HERE = os.path.dirname(os.path.abspath(__file__))
OCTAVE_RHS_S = 0.17
OCTAVE_S_PER_SIM_S = (143.0, 216.0)  # open-loop training, CPU s per simulated s
T_END = 2.0
SAMPLE = 0.010


def scenario():
    p = baseline_pattern()
    scene = baseline_scene(p, np.random.default_rng(0), gravity=False, draw_facets=False)
    return p, scene


def compile_variant(p, scene, variant):
    if variant == "floor":
        xml = mjcf_xml(p, scene.replace(sensors=None, actuation=[]))
        xml = re.sub(r"<extension>.*</extension>", "", xml, flags=re.S)
    else:
        xml = mjcf_xml(p, scene, hinge_forces=(variant == "full"))
    return compile_model(xml)


SAMPLING = {"midpoint": 0.5, "start": 0.0}


def inputs(dt, t_end, sampling="midpoint"):
    """u(t) held over each step, sampled at the step's midpoint (second order) or start."""
    t = (np.arange(int(round(t_end / dt))) + SAMPLING[sampling]) * dt
    return np.sin(2 * np.pi * 5.0 * t)[:, None]


def step_cost(m, nstep=2000):
    d = mujoco.MjData(m)
    state = np.empty(mujoco.mj_stateSize(m, mujoco.mjtState.mjSTATE_FULLPHYSICS))
    mujoco.mj_getState(m, d, state, mujoco.mjtState.mjSTATE_FULLPHYSICS)
    u = inputs(m.opt.timestep, nstep * m.opt.timestep)[None] if m.nu else None
    t0 = time.perf_counter()
    rollout.rollout(m, d, state[None], u, nstep=nstep)
    return (time.perf_counter() - t0) / nstep


def trajectory(m, t_end=T_END, sample=SAMPLE, sampling="midpoint"):
    """Crease angles every ``sample`` s (sensor data) and the wall time of the run."""
    d = mujoco.MjData(m)
    dt = m.opt.timestep
    per = int(round(sample / dt))
    assert abs(per * dt - sample) < 1e-12, (dt, sample)
    n = int(round(t_end / sample))
    u = inputs(dt, t_end, sampling)
    state = np.empty(mujoco.mj_stateSize(m, mujoco.mjtState.mjSTATE_FULLPHYSICS))
    mujoco.mj_getState(m, d, state, mujoco.mjtState.mjSTATE_FULLPHYSICS)
    out = np.empty((n, m.nsensordata))
    t0 = time.perf_counter()
    for k in range(n):
        st, sens = rollout.rollout(m, d, state[None], u[None, k * per:(k + 1) * per])
        state = st[0, -1]
        mujoco.mj_setState(m, d, state, mujoco.mjtState.mjSTATE_FULLPHYSICS)
        mujoco.mj_forward(m, d)
        out[k] = d.sensordata
    wall = time.perf_counter() - t0
    if not np.all(np.isfinite(out)):
        return out, wall, False
    return out, wall, True


def full_run_wall(m, t_end=T_END):
    d = mujoco.MjData(m)
    state = np.empty(mujoco.mj_stateSize(m, mujoco.mjtState.mjSTATE_FULLPHYSICS))
    mujoco.mj_getState(m, d, state, mujoco.mjtState.mjSTATE_FULLPHYSICS)
    u = inputs(m.opt.timestep, t_end)[None]
    t0 = time.perf_counter()
    rollout.rollout(m, d, state[None], u)
    return time.perf_counter() - t0


CANDIDATES = [  # (integrator, steps per second); each divides the 10 ms sample period
    ("RK4", 4000), ("RK4", 2500), ("RK4", 2000), ("RK4", 1600), ("RK4", 1400), ("RK4", 1300),
    ("RK4", 1200),
    ("RK4", 10000),
    ("Euler", 10000), ("Euler", 7000), ("Euler", 5000), ("Euler", 3000), ("Euler", 2500),
    ("implicitfast", 5000), ("implicitfast", 2500),
    ("discrete", 5000), ("discrete", 2500),
]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--quick", action="store_true", help="coarser reference (2e-5 s)")
    ap.add_argument("--rounds", type=int, default=5)
    args = ap.parse_args()
    p, scene = scenario()
    results = {"scenario": "9x9 Table 5.1, 17 input creases, u = sin(2 pi 5 t), 2 s"}

    cost = {}
    for integ in ("Euler", "RK4"):
        sc = scene.replace(integrator=integ, timestep=5e-4 if integ == "RK4" else 1 / 7000)
        models = {v: compile_variant(p, sc, v) for v in ("full", "hinges_off", "floor")}
        times = {v: [] for v in models}
        for _ in range(args.rounds):  # interleaved: the machine is shared and noisy
            for v, m in models.items():
                times[v].append(step_cost(m))
        med = {v: float(np.median(t)) * 1e6 for v, t in times.items()}
        med["hinge_overhead"] = med["full"] / med["hinges_off"] - 1.0
        med["hinge_us"] = med["full"] - med["hinges_off"]
        cost[integ] = med
    results["step_cost_us"] = cost

    ref_k = 50000 if args.quick else 100000
    ref_model = compile_variant(p, scene.replace(integrator="RK4", timestep=1.0 / ref_k), "full")
    ref, ref_wall, ok = trajectory(ref_model)
    assert ok
    half_model = compile_variant(p, scene.replace(integrator="RK4", timestep=2.0 / ref_k), "full")
    half, _, _ = trajectory(half_model)
    results["reference"] = {"integrator": "RK4", "timestep": 1.0 / ref_k,
                            "self_convergence_vs_2x_step_rad": float(np.abs(half - ref).max()),
                            "wall_seconds": ref_wall}
    rows = []
    for integ, k in CANDIDATES:
        sc = scene.replace(integrator=integ, timestep=1.0 / k)
        m = compile_variant(p, sc, "full")
        sampling = input_sampling(integ)
        traj, _, finite = trajectory(m, sampling=sampling)
        err = float(np.abs(traj - ref).max()) if finite else float("inf")
        wall = min(full_run_wall(m) for _ in range(2))
        # the same run without sensors (angles then come from the states, off the clock)
        m_ns = compile_variant(p, sc.replace(sensors=None), "full")
        wall_ns = min(full_run_wall(m_ns) for _ in range(2))
        rows.append({"integrator": integ, "timestep": 1.0 / k, "input_sampling": sampling,
                     "max_error_rad": err,
                     "wall_seconds_2s": wall, "real_time_factor": T_END / wall,
                     "real_time_factor_no_sensors": T_END / wall_ns,
                     "us_per_step": wall / (T_END * k) * 1e6})
    # the input-sampling lever: the same steps with u sampled at each step's start
    levers = []
    for integ, k in (("RK4", 2000), ("Euler", 2500)):
        m = compile_variant(p, scene.replace(integrator=integ, timestep=1.0 / k), "full")
        for sampling in ("start", "midpoint"):
            traj, _, finite = trajectory(m, sampling=sampling)
            levers.append({"integrator": integ, "timestep": 1.0 / k, "input_sampling": sampling,
                           "max_error_rad": float(np.abs(traj - ref).max()) if finite else None})
    results["input_sampling_lever"] = levers
    results["accuracy"] = rows
    good = [r for r in rows if r["max_error_rad"] <= 1e-3]
    best = max(good, key=lambda r: r["real_time_factor"]) if good else None
    results["best_at_1e-3_rad"] = best
    results["presets"] = {
        name: next((r for r in rows if r["integrator"] == cfg["integrator"]
                    and abs(r["timestep"] - cfg["timestep"]) < 1e-12), None)
        for name, cfg in PRESETS.items()}
    if best:
        s_per_sim_s = 1.0 / best["real_time_factor"]
        results["vs_octave"] = {
            "octave_cpu_s_per_sim_s": OCTAVE_S_PER_SIM_S,
            "ours_s_per_sim_s": s_per_sim_s,
            "speedup_range": [OCTAVE_S_PER_SIM_S[0] / s_per_sim_s,
                              OCTAVE_S_PER_SIM_S[1] / s_per_sim_s],
            "octave_rhs_s": OCTAVE_RHS_S,
            "ours_rhs_s": best["us_per_step"] * 1e-6 / (4 if best["integrator"] == "RK4" else 1),
        }

    os.makedirs(os.path.join(HERE, "results"), exist_ok=True)
    atomic_write_json(os.path.join(HERE, "results", "lattice_speed.json"), results, indent=2)
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(6, 4))
        for integ, mk in (("RK4", "o"), ("Euler", "s"), ("implicitfast", "^")):
            rr = [r for r in rows if r["integrator"] == integ and np.isfinite(r["max_error_rad"])]
            ax.loglog([r["real_time_factor"] for r in rr], [r["max_error_rad"] for r in rr],
                      mk + "-", label=integ)
        ax.axhline(1e-3, color="gray", ls="--", lw=0.8)
        ax.axvline(10, color="gray", ls=":", lw=0.8)
        ax.set_xlabel("real-time factor (one core)")
        ax.set_ylabel("max crease-angle error over 2 s (rad)")
        ax.set_title("9x9 baseline: accuracy vs speed")
        ax.legend()
        fig.tight_layout()
        save_figure(fig, os.path.join(HERE, "results", "lattice_pareto.png"), dpi=110)
    except ImportError:
        pass
    if args.json:
        print(json.dumps(results, indent=2))
    else:
        for integ, c in cost.items():
            print(f"{integ:6s} full {c['full']:.1f} us, hinges off {c['hinges_off']:.1f} us, "
                  f"floor {c['floor']:.1f} us: hinge overhead {100 * c['hinge_overhead']:.0f}%")
        print(f"reference RK4 dt={1.0 / ref_k:g}: self-convergence "
              f"{results['reference']['self_convergence_vs_2x_step_rad']:.2e} rad")
        for r in rows:
            print(f"{r['integrator']:12s} dt={r['timestep'] * 1e3:.4f} ms ({r['input_sampling']:8s}) "
                  f"err {r['max_error_rad']:.2e} rad"
                  f"  {r['real_time_factor']:.2f}x real time "
                  f"({r['real_time_factor_no_sensors']:.2f}x without sensors)")
        for lv in levers:
            print(f"input sampled at step {lv['input_sampling']:8s}: {lv['integrator']} "
                  f"dt={lv['timestep'] * 1e3:.2f} ms err {lv['max_error_rad']:.2e} rad")
        if best:
            print("best at <= 1e-3 rad:", best["integrator"], best["timestep"],
                  f"{best['real_time_factor']:.2f}x;", "vs Octave:",
                  [f"{x:.0f}x" for x in results["vs_octave"]["speedup_range"]])


if __name__ == "__main__":
    main()
