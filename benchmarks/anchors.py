"""Speed anchors for the 9x9 baseline: a plain numpy/scipy solver of the same equations.

    .venv/bin/python benchmarks/anchors.py [--json] [--seconds 0.2]

The same model (origami_mj.mechanics.lattice.LatticeModel: Eqs. 5.3-5.14, the numpy
reference the plugin is tested against) integrated by scipy's solve_ivp (RK45, adaptive,
the ode45 counterpart) at a tolerance chosen to match the fast preset's accuracy, against
origami_mj's MuJoCo plugin model (Euler 0.4 ms, the `fast` preset) and MuJoCo's floor (the
81 vertex bodies alone). Same scenario as benchmarks/lattice_speed.py, shorter (scipy is
slow). Error: max crease-angle difference at the end against RK4 at 1e-5 s.
Writes benchmarks/results/anchors.json.
"""

from __future__ import annotations

import argparse
import json
import os
import time

import numpy as np
from scipy.integrate import solve_ivp

import origami_mj  # noqa: F401
from origami_mj.atomic import atomic_write_json
from origami_mj.mechanics.lattice import dihedral_angles
from origami_mj.mjcf.builder import build, lattice_parameters
from origami_mj.simulation import LatticeSimulation

from lattice_speed import compile_variant, scenario, step_cost  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))


def u_of_t(t):
    return np.sin(2 * np.pi * 5.0 * t)


def scipy_run(p, scene, t_end, rtol):
    params = lattice_parameters(p, scene)
    lattice = params.lattice_model(p, scene)
    free = params.free.ravel()
    idx = np.flatnonzero(free)
    m = np.repeat(params.masses, 3)[idx]
    act = params.hinge_channel >= 0
    x0 = p.nodes.ravel().copy()
    nf = len(idx)
    calls = [0]

    def rhs(t, y):
        calls[0] += 1
        x = x0.copy()
        x[idx] = y[:nf]
        v = np.zeros_like(x0)
        v[idx] = y[nf:]
        rest = params.hinge_rest.copy()
        rest[act] += params.hinge_weight[act] * np.tanh(u_of_t(t))
        f = lattice.forces(x.reshape(-1, 3), v.reshape(-1, 3), rest_angles=rest).ravel()
        return np.concatenate([y[nf:], f[idx] / m])

    y0 = np.concatenate([x0[idx], np.zeros(nf)])
    t0 = time.perf_counter()
    sol = solve_ivp(rhs, (0.0, t_end), y0, method="RK45", rtol=rtol, atol=rtol * 1e-3)
    wall = time.perf_counter() - t0
    x = x0.copy()
    x[idx] = sol.y[:nf, -1]
    angles = dihedral_angles(x.reshape(-1, 3), p.hinges, params.hinge_rest)
    return angles, wall, calls[0]


def mujoco_run(p, scene, t_end, repeats=3):
    """Final crease angles and the best wall time of ``repeats`` runs (the first pays
    one-time costs: thread pool, first-touch allocations)."""
    built = build(p, scene)
    walls = []
    for _ in range(repeats):
        sim = LatticeSimulation(built)
        t0 = time.perf_counter()
        sim.run(u_of_t, nstep=int(round(t_end / scene.timestep)), record_angles=False)
        walls.append(time.perf_counter() - t0)
    return sim.crease_angles(), min(walls)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--seconds", type=float, default=0.2)
    args = ap.parse_args()
    p, scene = scenario()
    scene = scene.replace(sensors=None)
    T = args.seconds
    ref, _ = mujoco_run(p, scene.replace(integrator="RK4", timestep=1e-5), T, repeats=1)
    ours, ours_wall = mujoco_run(p, scene.replace(integrator="Euler", timestep=4e-4), T)
    rows = {"origami_mj (MuJoCo plugin, Euler 0.4 ms)": {
        "max_error_rad": float(np.abs(ours - ref).max()), "wall_per_sim_second": ours_wall / T}}
    for rtol in (1e-3, 1e-4):
        ang, wall, calls = scipy_run(p, scene, T, rtol)
        rows[f"numpy/scipy solve_ivp RK45 rtol={rtol:g}"] = {
            "max_error_rad": float(np.abs(ang - ref).max()), "wall_per_sim_second": wall / T,
            "rhs_calls": calls, "seconds_per_rhs": wall / calls}
    floor = compile_variant(p, scene.replace(integrator="Euler", timestep=4e-4), "floor")
    rows["MuJoCo floor (81 bodies, no forces, Euler 0.4 ms)"] = {
        "max_error_rad": None, "wall_per_sim_second": step_cost(floor) / 4e-4}
    base = rows["origami_mj (MuJoCo plugin, Euler 0.4 ms)"]["wall_per_sim_second"]
    for r in rows.values():
        r["relative_to_origami_mj"] = r["wall_per_sim_second"] / base
    os.makedirs(os.path.join(HERE, "results"), exist_ok=True)
    atomic_write_json(os.path.join(HERE, "results", "anchors.json"), {"simulated_seconds": T, "rows": rows}, indent=2)
    if args.json:
        print(json.dumps(rows, indent=2))
    else:
        for name, r in rows.items():
            err = "" if r["max_error_rad"] is None else f"err {r['max_error_rad']:.1e} rad, "
            print(f"{name:52s} {err}{r['wall_per_sim_second']:.3f} s per simulated s "
                  f"({r['relative_to_origami_mj']:.2f}x origami_mj's time)")


if __name__ == "__main__":
    main()
