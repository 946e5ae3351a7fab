"""Levers for a faster walking quadruped: stable step, cost per step and the gait they keep.

    .venv/bin/python benchmarks/quadruped_fast_levers.py modes            # explicit step limits, ~1 min
    .venv/bin/python benchmarks/quadruped_fast_levers.py trot [--seconds 10] [--rows a,b]
    .venv/bin/python benchmarks/quadruped_fast_levers.py profile          # MuJoCo stage timers, ~10 s
    .venv/bin/python benchmarks/quadruped_fast_levers.py cost             # us per step, per-step levers, ~1 min

The implicit levers (elasticity as MuJoCo tendons or flexes) are in
``benchmarks/quadruped_implicit_levers.py``.
    .venv/bin/python benchmarks/quadruped_fast_levers.py MODE --markdown  # the table from the records

``modes``: the largest eigenvalue omega_max of M^-1 K (K: the central finite-difference
stiffness of every passive force at the standing rest state, velocities zero) of the
walking design, and with one element family softened or removed; 2 / omega_max is
semi-implicit Euler's undamped stability limit of the explicit forces. It says which
element sets the step and what making it implicit (or removing it) would buy.

``trot``: each row builds the walking-design quadruped with one lever, teacher-forces the
trot from rest for ``--seconds`` (10 s) and reports the speed along +x over the last two
thirds (as ``quadruped_walking.py ablation``), the heading change, the body's lowest
clearance, wall microseconds per physics step, and the quasi-static ratios, sampled
every 10 ms:

* ``inertia_over_friction``: RMS over samples of |sum_i m_i a_i| (horizontal; the net
  force that accelerates the centre of mass, which only the ground's friction supplies)
  over the RMS of the summed tangential contact force magnitudes sum_c |f_t,c| (the
  friction the feet exchange with the ground);
* ``inertia_over_elastic``: RMS over vertices and samples of |m_i a_i| over the RMS of
  the elastic and damping forces |qfrc_passive_i| (the lattice's own forces).

Small ratios mean the gait is quasi-static: mass does not enter it. Mass scaling by k
multiplies every vertex mass by k and divides gravity by k (the same weight, so the same
standing shape and normal forces); the explicit step limit grows with sqrt(k), the
friction-limited acceleration mu g / k shrinks by k. Each finished row is appended to
``benchmarks/results/quadruped_fast_levers_<mode>.jsonl`` (a re-run skips rows there).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import time

import mujoco
import numpy as np

from origami_mj.atomic import append_line

HERE = os.path.dirname(os.path.abspath(__file__))
RESULTS = os.path.join(HERE, "results")
G = 9.81


def mass_scaled(k: float, timestep: float, **kw) -> dict:
    """Robot kwargs of the walking design with vertex masses x k and gravity / k."""
    return {"node_mass": 1e-5 * k, "gravity": (0.0, 0.0, -G / k), "timestep": timestep, **kw}


TROT_ROWS = {
    "reference": ("walking design, 0.125 ms (the reference)", {}),
    "reference_0.05ms": ("walking design, 0.05 ms (converged)", {"timestep": 5e-5}),
    "mass2": ("mass x2, 0.2 ms", mass_scaled(2, 2e-4)),
    "mass4": ("mass x4, 0.25 ms", mass_scaled(4, 2.5e-4)),
    "reference_walk": ("walk: walking design, 0.125 ms (the reference)", {"gait": "walk"}),
    "mass2_walk": ("walk: mass x2, 0.2 ms", mass_scaled(2, 2e-4, gait="walk")),
    "reference_bound": ("bound: walking design, 0.125 ms (the reference)", {"gait": "bound"}),
    "mass2_bound": ("bound: mass x2, 0.2 ms", mass_scaled(2, 2e-4, gait="bound")),
    "mass16": ("mass x16, 0.5 ms", mass_scaled(16, 5e-4)),
    "mass64": ("mass x64, 1 ms", mass_scaled(64, 1e-3)),
    "mass4_fine": ("mass x4, 0.125 ms (its own converged step)", mass_scaled(4, 1.25e-4)),
    "mass16_fine": ("mass x16, 0.25 ms", mass_scaled(16, 2.5e-4)),
    "facets0.1": ("facet hinges 0.1x (a physics change), 0.5 ms", {"facet_k": 0.01, "timestep": 5e-4}),
    "bars10": ("bars 10x stiffer (EA 1 N), 0.125 ms: towards rigid panels", {"bar_ea": 1.0}),
    "bars100": ("bars 100x stiffer (EA 10 N), 0.05 ms: towards rigid panels",
                {"bar_ea": 10.0, "timestep": 5e-5}),
    "rows5": ("coarser: 5 rows per side (132 vertices, 169 sensors), 0.125 ms",
              {"pattern_kwargs": {"rows": 5}}),
    "rows3": ("coarser: 3 rows per side (84 vertices, 85 sensors), 0.125 ms",
              {"pattern_kwargs": {"rows": 3}}),
    "lowcontact": ("contact only for vertices that come within 5 mm of the ground, 0.125 ms",
                   {"_low_contact": 5e-3}),
}

MODE_ROWS = {
    "walking design": {},
    "fold creases only explicit (bars 1e-4x, facets 1e-8x)": {"bar_ea": 1e-5, "facet_k": 1e-9},
    "bars only (every hinge 1e-6x)": {"crease_k": 1e-9, "facet_k": 1e-9, "actuated_k": 1e-9},
    "no facet hinges (bars + fold creases)": {"facet_k": 1e-9},
    "facet hinges 0.1x": {"facet_k": 0.01},
    "bars 0.01x": {"bar_ea": 1e-3},
    "coarser: 5 rows per side (132 vertices)": {"pattern_kwargs": {"rows": 5}},
    "coarser: 3 rows per side (84 vertices)": {"pattern_kwargs": {"rows": 3}},
    "bars 0.01x, facet hinges 0.1x": {"bar_ea": 1e-3, "facet_k": 0.01},
}


def stiffness(robot, h: float = 1e-7) -> np.ndarray:
    """Central finite-difference stiffness -d qfrc_passive / d qpos at the robot's state
    (velocities zero), symmetrised (nv x nv, N/m)."""
    m, d = robot.model, robot.data
    mujoco.mj_forward(m, d)
    d2 = mujoco.MjData(m)
    d2.ctrl[:] = d.ctrl

    def f(q):
        d2.qpos[:] = q
        d2.qvel[:] = 0.0
        mujoco.mj_forward(m, d2)
        return d2.qfrc_passive.copy()

    K = np.empty((m.nv, m.nv))
    for i in range(m.nv):
        q = d.qpos.copy()
        q[i] += h
        fa = f(q)
        q[i] -= 2 * h
        K[:, i] = -(fa - f(q)) / (2 * h)
    return 0.5 * (K + K.T)


def modes_row(label, kw) -> dict:
    """omega_max of M^-1 K and, per vertex, the Gershgorin bound of its step,
    2 sqrt(m_i / max over its rows of sum_j |K_ij|) (s): how evenly the stiffness is spread."""
    import scipy.linalg

    from origami_mj.robots.quadruped import OrigamiQuadruped

    robot = OrigamiQuadruped(damping_ratio=0.0, **kw)
    robot.reset()
    m = robot.model
    M = m.body_mass[m.jnt_bodyid]
    K = stiffness(robot)
    w = float(math.sqrt(scipy.linalg.eigh(K, np.diag(M), eigvals_only=True).max()))
    row = np.abs(K).sum(axis=1).reshape(-1, 3).max(axis=1)
    dt_vertex = 2.0 * np.sqrt(M.reshape(-1, 3)[:, 0] / row)
    return {"label": label, "kwargs": kw, "omega_max": w, "explicit_limit_ms": 2e3 / w,
            "vertex_limit_ms_percentiles_0_5_50_95": (1e3 * np.percentile(
                dt_vertex, [0, 5, 50, 95])).tolist()}


def low_contact(robot, height: float, seconds: float = 3.0) -> int:
    """Switch off ground contact of the vertices that stay above ``height`` (m) in a
    teacher-forced trot of ``seconds`` from rest; returns how many still collide."""
    robot.reset()
    n = int(round(seconds / robot.sample_period))
    lowest = np.full(robot.pattern.n_nodes, np.inf)

    def track(t, r):
        lowest[:] = np.minimum(lowest, r.sim.node_positions()[:, 2])

    robot.run(n, targets=robot.targets(np.arange(n) * robot.sample_period), force=track)
    m = robot.model
    keep = lowest - robot.scene.ground_height - robot.scene.node_radius < height
    for a in np.flatnonzero(~keep):
        g = m.body(a + 1).geomadr[0]
        m.geom_contype[g] = 0
        m.geom_conaffinity[g] = 0
    robot.reset()
    return int(keep.sum())


class QuasiStatic:
    """A ``force`` callback of ``ReservoirRobot.run`` that samples the inertial, contact
    and passive forces at each sample's start (the previous physics step's values)."""

    def __init__(self):
        self.net, self.friction, self.inertial, self.passive = [], [], [], []
        self._f = np.zeros(6)

    def __call__(self, t, robot):
        m, d = robot.model, robot.data
        if d.time == 0.0:
            return
        mass = m.body_mass[m.jnt_bodyid]
        ma = (mass * d.qacc).reshape(-1, 3)
        self.net.append(np.linalg.norm(ma[:, :2].sum(axis=0)))
        ft = 0.0
        for i in range(d.ncon):
            mujoco.mj_contactForce(m, d, i, self._f)
            ft += math.hypot(self._f[1], self._f[2])
        self.friction.append(ft)
        self.inertial.append(np.linalg.norm(ma, axis=1))
        self.passive.append(np.linalg.norm(d.qfrc_passive.reshape(-1, 3), axis=1))

    def ratios(self) -> dict:
        rms = lambda x: float(np.sqrt(np.mean(np.square(x))))  # noqa: E731
        return {"inertia_over_friction": rms(self.net) / max(rms(self.friction), 1e-300),
                "inertia_over_elastic": rms(self.inertial) / max(rms(self.passive), 1e-300),
                "friction_rms_N": rms(self.friction), "net_inertial_rms_N": rms(self.net)}


def trot_row(key, seconds: float, gait: str = "trot") -> dict:
    from origami_mj.robots.quadruped import OrigamiQuadruped

    label, kw = TROT_ROWS[key]
    kw = dict(kw)
    low = kw.pop("_low_contact", None)
    gait = kw.pop("gait", gait)
    robot = OrigamiQuadruped(gait=gait, **kw)
    colliding = low_contact(robot, low) if low is not None else robot.pattern.n_nodes
    robot.reset()
    n = int(round(seconds / robot.sample_period))
    z = robot.targets(np.arange(n) * robot.sample_period)
    qs = QuasiStatic()
    t0 = time.perf_counter()
    run, headings, body = robot._tracked_run(n, targets=z, force=qs)
    wall = time.perf_counter() - t0
    k = n // 3
    v = (run.com[-1, 0] - run.com[k, 0]) / ((n - 1 - k) * robot.sample_period)
    steps = n * robot.steps_per_sample
    return {
        "key": key, "label": label, "gait": gait, "seconds": seconds,
        "kwargs": {a: (list(b) if isinstance(b, tuple) else b) for a, b in kw.items()},
        "low_contact_m": low, "colliding_vertices": colliding,
        "timestep": robot.scene.timestep,
        "speed_mm_per_s": 1e3 * v, "speed_body_lengths_per_s": v / robot.body_length,
        "displacement_mm": 1e3 * (run.com[-1, 0] - run.com[0, 0]),
        "lateral_mm": 1e3 * (run.com[-1, 1] - run.com[0, 1]),
        "heading_change_deg": math.degrees(headings[-1] - headings[0]),
        "body_min_height_mm": 1e3 * float(body.min()),
        "us_per_step": 1e6 * wall / steps,
        # the physics alone of one 50 ms env step, as an upper bound of env steps/s
        "physics_env_steps_per_s": 1.0 / (wall / steps * round(0.05 / robot.scene.timestep)),
        "real_time_factor": seconds / wall, **qs.ratios(),
    }


COST_VARIANTS = {
    "default (Newton, pyramidal, 180 colliding vertices)": {},
    "contact only for the 28 vertices within 5 mm of the ground": {"_low_contact": 5e-3},
    "solver CG": {"solver": mujoco.mjtSolver.mjSOL_CG},
    "solver PGS": {"solver": mujoco.mjtSolver.mjSOL_PGS},
    "elliptic cones": {"cone": mujoco.mjtCone.mjCONE_ELLIPTIC},
    "no contact at all (floor of the lattice: bodies + plugin)": {"_no_contact": True},
}


def cost_rows(seconds: float = 0.5, rounds: int = 3) -> list[dict]:
    """Wall us per physics step of the reference trot under per-step cost levers, the
    variants interleaved over ``rounds`` (medians), each from the same state."""
    from origami_mj.robots.quadruped import OrigamiQuadruped

    robot = OrigamiQuadruped()
    m, d = robot.model, robot.data
    n = int(round(seconds / robot.sample_period))
    z = robot.targets(np.arange(n) * robot.sample_period)
    base = {"solver": int(m.opt.solver), "cone": int(m.opt.cone)}
    types = (m.geom_contype.copy(), m.geom_conaffinity.copy())
    low_contact(robot, 5e-3)
    low = (m.geom_contype.copy(), m.geom_conaffinity.copy())
    times = {k: [] for k in COST_VARIANTS}
    for _ in range(rounds):
        for key, kw in COST_VARIANTS.items():
            m.geom_contype[:], m.geom_conaffinity[:] = types
            m.opt.solver, m.opt.cone = base["solver"], base["cone"]
            if "_low_contact" in kw:
                m.geom_contype[:], m.geom_conaffinity[:] = low
            if kw.get("_no_contact"):
                m.geom_contype[:] = 0
                m.geom_conaffinity[:] = 0
            for name in ("solver", "cone"):
                if name in kw:
                    setattr(m.opt, name, int(kw[name]))
            robot.reset()
            t0 = time.perf_counter()
            robot.run(n, targets=z)
            times[key].append(1e6 * (time.perf_counter() - t0) / (n * robot.steps_per_sample))
    ref = float(np.median(times[next(iter(COST_VARIANTS))]))
    return [{"key": k, "label": k, "us_per_step": float(np.median(v)), "all_us": v,
             "relative": float(np.median(v)) / ref} for k, v in times.items()]


def profile_rows(seconds: float = 1.0) -> list[dict]:
    """MuJoCo's stage timers over a teacher-forced trot of ``seconds`` after 1 s from rest
    (us per call, calls): where a physics step of the reference spends its time."""
    from origami_mj.robots.quadruped import OrigamiQuadruped

    robot = OrigamiQuadruped()
    robot.reset()
    n = int(round(seconds / robot.sample_period))
    z = robot.targets(np.arange(2 * n) * robot.sample_period)
    robot.run(n, targets=z[:n])
    d = robot.data
    for t in d.timer:
        t.duration, t.number = 0.0, 0
    robot.run(n, targets=z[n:])
    rows = []
    for name in dir(mujoco.mjtTimer):
        if not name.startswith("mjTIMER_") or name == "mjTIMER_NTIMER":
            continue
        t = d.timer[int(getattr(mujoco.mjtTimer, name))]
        if t.number:
            rows.append({"key": name, "label": name[8:].lower(), "us": 1e6 * t.duration / t.number,
                         "calls": int(t.number), "ncon": int(d.ncon), "nefc": int(d.nefc)})
    return rows


def done_rows(path) -> dict:
    rows = {}
    if os.path.exists(path):
        with open(path) as fh:
            for line in fh:
                if line.strip():
                    r = json.loads(line)
                    rows[r["key"] if "key" in r else r["label"]] = r
    return rows


def markdown(mode, rows) -> str:
    if mode == "profile":
        out = ["| MuJoCo stage (reference trot, 0.125 ms) | us per call | calls |", "|---|---|---|"]
        out += [f"| {r['label']} | {r['us']:.1f} | {r['calls']} |" for r in rows.values()]
        return "\n".join(out)
    if mode == "cost":
        out = ["| per-step lever (reference trot, 0.125 ms) | us per physics step | vs default |",
               "|---|---|---|"]
        out += [f"| {r['label']} | {r['us_per_step']:.0f} | {r['relative']:.2f}x |"
                for r in rows.values()]
        return "\n".join(out)
    if mode == "modes":
        out = ["| explicit forces (walking design, standing) | omega_max (rad/s) | 2/omega_max |",
               "|---|---|---|"]
        out += [f"| {r['label']} | {r['omega_max']:.0f} | {r['explicit_limit_ms']:.3f} ms |"
                for r in rows.values()]
        return "\n".join(out)
    ref = rows.get("reference")
    # timings of these rows were taken one by one on a shared machine: the table gives
    # the step's gain (fewer steps per env step) and leaves us/step to the 'cost' mode
    out = ["| lever | step (x the reference's) | mm/s | vs ref | heading change | "
           "body clearance | inertia / friction | inertia / elastic |",
           "|---|---|---|---|---|---|---|---|"]
    for r in rows.values():
        # each gait against its own reference row
        g = r.get("gait", "trot")
        gref = ref if g == "trot" else rows.get(f"reference_{g}")
        rel = (f"{r['speed_mm_per_s'] / gref['speed_mm_per_s'] - 1:+.1%}" if gref else "")
        out.append(f"| {r['label']} | {1e3 * r['timestep']:g} ms ({r['timestep'] / 1.25e-4:g}x) | "
                   f"{r['speed_mm_per_s']:+.2f} | {rel} | {r['heading_change_deg']:+.1f} deg | "
                   f"{r['body_min_height_mm']:.2f} mm | "
                   f"{r['inertia_over_friction']:.3f} | {r['inertia_over_elastic']:.3f} |")
    return "\n".join(out)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("mode", choices=("modes", "trot", "cost", "profile"))
    ap.add_argument("--seconds", type=float, default=10.0)
    ap.add_argument("--rows", default=None, help="comma-separated row keys (trot mode)")
    ap.add_argument("--markdown", action="store_true")
    args = ap.parse_args(argv)
    path = os.path.join(RESULTS, f"quadruped_fast_levers_{args.mode}.jsonl")
    done = done_rows(path)
    if not args.markdown:
        if args.mode in ("cost", "profile"):
            if os.path.exists(path):
                os.remove(path)  # timings: a fresh measurement each run
            make = {"cost": cost_rows, "profile": profile_rows}[args.mode]
            for row in make():
                append_line(path, json.dumps(row))
        elif args.mode == "modes":
            todo = [(lab, kw) for lab, kw in MODE_ROWS.items() if lab not in done]
            for lab, kw in todo:
                row = modes_row(lab, kw)
                append_line(path, json.dumps(row))
                print(json.dumps(row), flush=True)
        else:
            keys = args.rows.split(",") if args.rows else list(TROT_ROWS)
            for key in keys:
                if key in done:
                    continue
                try:
                    row = trot_row(key, args.seconds)
                except Exception as exc:  # a lever past its stable step: record why
                    row = {"key": key, "label": TROT_ROWS[key][0], "error": repr(exc)[:300]}
                    print(json.dumps(row), flush=True)
                    continue
                append_line(path, json.dumps(row))
                print(json.dumps(row), flush=True)
        done = done_rows(path)
    print(markdown(args.mode, {k: r for k, r in done.items() if "error" not in r}))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
