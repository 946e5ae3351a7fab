"""Two fidelities of a Kresling segment: the reduced plate-and-tendon model and the full
bar-and-hinge lattice of its crease pattern. Agreement and cost per simulated second.

    .venv/bin/python benchmarks/kresling_fidelity.py [--json]

Agreement: energy along the folding path (static equilibrium of the lattice with the top
hub held at height l, Newton; the reduced model's MuJoCo tendon energy on the valley-
constrained path) against the truss model's K E(l) (Eqs. 3.6-3.11), Segment I of
Table 3.1, K = 10 J. Cost: wall time per simulated second of each MuJoCo model after a
kick, each at its own stable step (the lattice's near-inextensible bars are ~1e3 times
stiffer than the mountain creases, which sets its step). Writes
benchmarks/results/kresling_fidelity.json.
"""

from __future__ import annotations

import argparse
import json
import os
import time

import mujoco
import numpy as np

import origami_mj  # noqa: F401
from origami_mj.atomic import atomic_write_json
from origami_mj.mechanics.kresling_energy import KreslingSegment
from origami_mj.mechanics.settle import static_equilibrium
from origami_mj.mjcf.builder import build, lattice_parameters
from origami_mj.robots.kresling_crawler.lattice_model import kresling_lattice_pattern, kresling_lattice_scene
from origami_mj.robots.kresling_crawler.model import KreslingModuleSpec, build_kresling_module

HERE = os.path.dirname(os.path.abspath(__file__))
K = 10.0


def lattice_energy_path(lengths, stiff_ratio=1e3):
    p = kresling_lattice_pattern(state=0)
    scene = kresling_lattice_scene(p, K, stiff_ratio=stiff_ratio)
    params = lattice_parameters(p, scene)
    lat = params.lattice_model(p, scene)
    hub = p.node_sets["hub1"][0]
    top = np.r_[p.node_sets["ring1"], [hub]]
    free = params.free.copy()
    free[hub] = False
    x = p.nodes.copy()
    out = []
    for l in lengths:
        x0 = x.copy()
        x0[top, 2] += l - x[hub, 2]
        eq = static_equilibrium(lat, x0, free, tol=1e-8, max_iter=100)
        x = eq.nodes
        out.append((float(lat.energy(x)["total"]), bool(eq.converged)))
    return out


def reduced_energy_path(lengths):
    spec = KreslingModuleSpec(pipe_radius=None, gravity=None, stiffness=K)
    m, _ = build_kresling_module(spec)
    m.opt.enableflags |= mujoco.mjtEnableBit.mjENBL_ENERGY
    d = mujoco.MjData(m)
    seg = KreslingSegment(8, 0.03, 0.8, 0.015)
    out = []
    for l in lengths:
        mujoco.mj_resetData(m, d)
        d.qpos[m.joint("seg0_length").qposadr[0]] = l - spec.lengths()[0]
        d.qpos[m.joint("seg0_twist").qposadr[0]] = (spec.chirality[0] * float(seg.alpha_of_length(l))
                                                   - spec.twists()[0])
        mujoco.mj_forward(m, d)
        out.append(float(d.energy[0]))
    return out


def cost_per_sim_second(model, seconds=0.5, kick=0.01, seed=0):
    d = mujoco.MjData(model)
    d.qvel[:] = np.random.default_rng(seed).normal(0, kick, model.nv)
    n = int(round(seconds / model.opt.timestep))
    t0 = time.perf_counter()
    mujoco.mj_step(model, d, n)
    wall = time.perf_counter() - t0
    assert np.all(np.isfinite(d.qpos))
    return wall / seconds


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    seg = KreslingSegment(8, 0.03, 0.8, 0.015)
    lo, hi = seg.stable_lengths
    lengths = np.linspace(lo, hi, 17)
    truss = [K * float(seg.energy(l)) for l in lengths]
    red = reduced_energy_path(lengths)
    lat = lattice_energy_path(lengths)
    barrier_truss = max(truss)
    res = {
        "barrier_J": {"truss_eq_3_10": barrier_truss, "reduced_mujoco": max(red),
                      "lattice": max(e for e, _ in lat)},
        "stable_lengths_m": [lo, hi],
        "energy_at_stable_states_J": {"reduced": [red[0], red[-1]], "lattice": [lat[0][0], lat[-1][0]]},
        "max_path_deviation_J": {
            "reduced": float(np.max(np.abs(np.array(red) - truss))),
            "lattice_converged_points": float(np.max([abs(e - t) for (e, ok), t in zip(lat, truss) if ok])),
        },
        "lattice_unconverged_points": int(sum(not ok for _, ok in lat)),
    }
    spec = KreslingModuleSpec(pipe_radius=None, gravity=None, stiffness=K, timestep=2e-4)
    reduced_model, _ = build_kresling_module(spec)
    p = kresling_lattice_pattern(state=0)
    lattice_model = build(p, kresling_lattice_scene(p, K, integrator="RK4", timestep=2e-5)).model
    res["cost_per_simulated_second_s"] = {
        "reduced (implicitfast 0.2 ms)": cost_per_sim_second(reduced_model),
        "lattice (RK4 0.02 ms)": cost_per_sim_second(lattice_model),
    }
    os.makedirs(os.path.join(HERE, "results"), exist_ok=True)
    atomic_write_json(os.path.join(HERE, "results", "kresling_fidelity.json"), res, indent=2)
    if args.json:
        print(json.dumps(res, indent=2))
    else:
        b = res["barrier_J"]
        print(f"barrier: truss {b['truss_eq_3_10'] * 1e3:.3f} mJ, reduced {b['reduced_mujoco'] * 1e3:.3f} mJ, "
              f"lattice {b['lattice'] * 1e3:.3f} mJ")
        d = res["max_path_deviation_J"]
        print(f"max deviation along the path: reduced {d['reduced']:.1e} J, "
              f"lattice {d['lattice_converged_points']:.1e} J")
        for k, v in res["cost_per_simulated_second_s"].items():
            print(f"cost per simulated second, {k}: {v:.3f} s")


if __name__ == "__main__":
    main()
