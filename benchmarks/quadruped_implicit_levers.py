"""Implicit levers for the walking quadruped: its elasticity as MuJoCo tendons or flexes.

    .venv/bin/python benchmarks/quadruped_implicit_levers.py tendons --seconds 3   # ~8 min
    .venv/bin/python benchmarks/quadruped_implicit_levers.py flex                  # ~1 min
    .venv/bin/python benchmarks/quadruped_implicit_levers.py fill                  # ~10 s
    .venv/bin/python benchmarks/quadruped_implicit_levers.py MODE --markdown       # the table

MuJoCo treats the lattice plugin's forces explicitly; its ``discrete`` integrator puts
tendon and flex stiffness into an implicit metric. ``tendons``: the hinges as re-linearised
fixed tendons (:mod:`origami_mj.robots.quadruped.tendon_model`), optionally the bars and the
appendix's dashpots too, teacher-forced trot from rest for ``--seconds`` against the plugin
lattice through the same loop: displacement, heading change, wall us per step, MuJoCo's
warning count. ``flex``: the facet hinges as calibrated two-triangle bending flexes
(``elastic2d="bend"``), a 1 s trot per integrator and step. ``fill``: the sparse
factorisation an implicit lattice step of 1 ms would need (nonzeros, flops). Records:
``benchmarks/results/quadruped_fast_levers_{tendons,flex,fill}.jsonl`` (tendons: rows
appended as they finish and skipped on a re-run; flex, fill: re-measured each run). The explicit-lever
study is ``benchmarks/quadruped_fast_levers.py``.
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
from quadruped_fast_levers import RESULTS, done_rows


TENDON_ROWS = {
    "plugin_ref": ("the plugin lattice (reference), Euler", dict(kind="plugin", timestep=1.25e-4)),
    "facets_euler": ("facet hinges as re-linearised tendons (per 10 ms), Euler",
                     dict(kind="lin", hinges="facets", integrator="Euler", timestep=1.25e-4)),
    "facets_discrete_0.5": ("facet hinges as tendons, discrete",
                            dict(kind="lin", hinges="facets", integrator="discrete", timestep=5e-4)),
    "facets_discrete_1": ("facet hinges as tendons, discrete",
                          dict(kind="lin", hinges="facets", integrator="discrete", timestep=1e-3)),
    "native_euler": ("all elasticity native (hinge tendons renewed every step, bars spatial "
                     "tendons, dashpots fixed tendons), Euler",
                     dict(kind="lin", hinges="all", native_bars=True, every=-1,
                          integrator="Euler", timestep=1.25e-4)),
    "native_discrete_1": ("all elasticity native, discrete (tolerance 1e-6)",
                          dict(kind="lin", hinges="all", native_bars=True, every=-1,
                               integrator="discrete", timestep=1e-3, tolerance=1e-6)),
    "native_discrete_2.5": ("all elasticity native, discrete (tolerance 1e-6)",
                            dict(kind="lin", hinges="all", native_bars=True, every=-1,
                                 integrator="discrete", timestep=2.5e-3, tolerance=1e-6)),
    "native_discrete_5": ("all elasticity native, discrete (tolerance 1e-6)",
                          dict(kind="lin", hinges="all", native_bars=True, every=-1,
                               integrator="discrete", timestep=5e-3, tolerance=1e-6)),
}


def tendon_row(key, seconds: float) -> dict:
    """A teacher-forced trot of a :mod:`origami_mj.robots.quadruped.tendon_model` variant
    (or the plugin reference through the same loop): displacement over the run,
    heading change, wall us per physics step; MuJoCo's solver warnings are counted."""
    from origami_mj.robots.quadruped import OrigamiQuadruped
    from origami_mj.robots.quadruped.tendon_model import LinearizedHinges, teacher_trot

    label, kw = TENDON_ROWS[key]
    kw = dict(kw)
    robot = OrigamiQuadruped()
    if kw["kind"] == "plugin":
        robot.reset()
        n = int(round(seconds / robot.sample_period))
        t0 = time.perf_counter()
        run, headings, body = robot._tracked_run(
            n, targets=robot.targets(np.arange(n) * robot.sample_period))
        wall = time.perf_counter() - t0
        out = {"displacement": run.com[-1, 0] - run.com[0, 0],
               "heading_change": headings[-1] - headings[0], "body_min_height": body.min()}
        h, warn = robot.scene.timestep, 0
    else:
        sim = LinearizedHinges(robot, hinges=kw["hinges"], integrator=kw["integrator"],
                               timestep=kw["timestep"], relinearize_every=kw.get("every", 1),
                               native_bars=kw.get("native_bars", False))
        if "tolerance" in kw:
            sim.model.opt.tolerance = kw["tolerance"]
        h = sim.model.opt.timestep
        t0 = time.perf_counter()
        try:
            out = teacher_trot(sim, seconds)
        except FloatingPointError as exc:
            return {"key": key, "label": label, "timestep": h, "diverged": str(exc)[:200],
                    "ntendon": int(sim.model.ntendon)}
        wall = time.perf_counter() - t0
        warn = int(sum(w.number for w in sim.data.warning))
    steps = seconds / h
    return {"key": key, "label": label, "timestep": h, "seconds": seconds,
            "displacement_mm": 1e3 * float(out["displacement"]),
            "heading_change_deg": math.degrees(out["heading_change"]),
            "body_min_height_mm": 1e3 * float(out["body_min_height"]),
            "us_per_step": 1e6 * wall / steps,
            "physics_env_steps_per_s": 1.0 / (wall / steps * round(0.05 / h)),
            "mujoco_warnings": warn}


def flex_facets_model(robot, integrator: str, timestep: float, young=None,
                      thickness: float = 1e-4):
    """The robot's lattice with its facet hinges as 2D flexes with bending only
    (``elastic2d="bend"``, one two-triangle flex per facet, no collision), the plugin
    keeping the bars and fold creases. ``young`` (Pa, one per facet; None: 1)."""
    import dataclasses

    from origami_mj.mjcf.builder import mjcf_xml

    b = robot.built
    p, par = b.pattern, b.params
    facets = np.asarray(p.hinges, dtype=int)[p.hinge_kind == 1]
    young = np.ones(len(facets)) if young is None else np.asarray(young, dtype=float)
    kept = dataclasses.replace(par, hinge_k=np.where(p.hinge_kind == 1, 0.0, par.hinge_k))
    scene = dataclasses.replace(b.scene, integrator=integrator, timestep=timestep)
    lines = ["  <deformable>"]
    for f, (i, j, k, l) in enumerate(facets):  # triangles (j, k, i) and (k, j, l)
        lines.append(f'    <flex name="facet{f}" dim="2" body="node{i} node{j} node{k} node{l}" '
                     'element="1 2 0 2 1 3" radius="1e-4"><edge stiffness="0" damping="0"/>'
                     '<contact contype="0" conaffinity="0"/>'
                     f'<elasticity young="{float(young[f])!r}" poisson="0" '
                     f'thickness="{thickness!r}" elastic2d="bend"/></flex>')
    lines.append("  </deformable>")
    xml = mjcf_xml(p, scene, kept).replace("</mujoco>", "\n".join(lines) + "\n</mujoco>")
    return mujoco.MjModel.from_xml_string(xml), facets, (par.hinge_k * par.hinge_l0)[p.hinge_kind == 1]


def flex_rows(seconds: float = 1.0) -> list[dict]:
    """Facet hinges as bending flexes, each flex's Young's modulus calibrated so that a
    wing vertex moved along its dihedral gradient feels the hinge's K = k_b L0 (flex
    force linear in Young's modulus: the difference of moduli 2 and 1); then a
    teacher-forced trot of ``seconds`` per integrator and step against the plugin."""
    from origami_mj.mechanics.lattice import dihedral_gradients
    from origami_mj.robots.quadruped import OrigamiQuadruped

    robot = OrigamiQuadruped()
    x0 = robot.built.pattern.nodes
    m1, facets, K = flex_facets_model(robot, "Euler", 1.25e-4)
    m2, _, _ = flex_facets_model(robot, "Euler", 1.25e-4, young=2 * np.ones(len(facets)))
    g = dihedral_gradients(x0, facets)
    c = np.empty(len(facets))
    for f, quad in enumerate(facets):
        a, gl = quad[0], g[f, 0]
        n = gl / np.linalg.norm(gl)
        force = []
        for mm in (m1, m2):
            d = mujoco.MjData(mm)
            d.qpos[3 * a:3 * a + 3] = 1e-6 * n
            mujoco.mj_forward(mm, d)
            force.append(d.qfrc_passive[3 * a:3 * a + 3].copy())
        c[f] = -((force[1] - force[0]) @ n) / (np.linalg.norm(gl) ** 2 * 1e-6)
    young = K / c
    rows = []
    masses = robot._masses
    n = int(round(seconds / robot.sample_period))
    z = robot.targets(np.arange(n) * robot.sample_period)
    cases = [("plugin", "Euler", 1.25e-4), ("flex", "Euler", 1.25e-4),
             ("flex", "discrete", 1.25e-4), ("flex", "discrete", 5e-4), ("flex", "discrete", 1e-3)]
    for kind, integ, h in cases:
        m = robot.model if kind == "plugin" else flex_facets_model(robot, integ, h, young)[0]
        d = mujoco.MjData(m)
        x = x0 + d.qpos.reshape(-1, 3)
        c0, h0 = masses @ x / masses.sum(), robot.heading(x)
        steps = int(round(robot.sample_period / h))
        t0 = time.perf_counter()
        ok = True
        for j in range(n):
            d.ctrl[:z.shape[1]] = z[j]
            mujoco.mj_step(m, d, steps)
            if not np.all(np.isfinite(d.qpos)) or np.abs(d.qpos).max() > 1.0:
                ok = False
                break
        wall = time.perf_counter() - t0
        x = x0 + d.qpos.reshape(-1, 3)
        rows.append({"key": f"{kind}_{integ}_{h:g}", "label": f"{kind}, {integ}", "timestep": h,
                     "diverged": not ok,
                     "displacement_mm": 1e3 * float((masses @ x / masses.sum() - c0)[0]),
                     "heading_change_deg": math.degrees(robot.heading(x) - h0),
                     "us_per_step": 1e6 * wall / ((j + 1) * steps), "young_range": [
                         float(young.min()), float(young.max())]})
    return rows


def fill_rows(h: float = 1e-3) -> list[dict]:
    """The sparse factorisation an implicit lattice step would need: A = M + h C + h^2 K
    of the standing walking design (K, C: central finite differences of the passive forces
    in position and velocity), factorised by SuperLU in symmetric mode under three column
    orderings: nonzeros of L and the Cholesky flop count sum_j nnz(L_:j)^2."""
    import scipy.sparse
    import scipy.sparse.linalg

    from origami_mj.robots.quadruped import OrigamiQuadruped
    from quadruped_fast_levers import stiffness

    robot = OrigamiQuadruped()
    robot.reset()
    m, d = robot.model, robot.data
    mujoco.mj_forward(m, d)
    K = stiffness(robot)
    d2 = mujoco.MjData(m)
    d2.qpos[:] = d.qpos
    mujoco.mj_forward(m, d2)
    f0 = d2.qfrc_passive.copy()  # the elastic part, subtracted
    C = np.empty((m.nv, m.nv))
    for i in range(m.nv):  # the damping is linear in the velocities
        d2.qvel[:] = 0.0
        d2.qvel[i] = 1e-4
        mujoco.mj_forward(m, d2)
        C[:, i] = -(d2.qfrc_passive - f0) / 1e-4
    A = np.diag(m.body_mass[m.jnt_bodyid]) + h * C + h * h * K
    A[np.abs(A) < 1e-14 * np.abs(A).max()] = 0.0
    S = scipy.sparse.csc_matrix(A)
    rows = []
    for spec in ("NATURAL", "MMD_AT_PLUS_A", "COLAMD"):
        lu = scipy.sparse.linalg.splu(S, permc_spec=spec, diag_pivot_thresh=0.0,
                                      options={"SymmetricMode": True})
        cols = np.diff(lu.L.tocsc().indptr).astype(float)
        rows.append({"key": spec, "label": spec, "n": int(S.shape[0]), "nnz_A": int(S.nnz),
                     "nnz_L": int(lu.L.nnz), "cholesky_flops": float((cols ** 2).sum()),
                     "timestep": h})
    return rows


def markdown(mode, rows) -> str:
    if mode == "fill":
        out = ["| ordering | n | nonzeros of A | nonzeros of L | Cholesky flops |", "|---|---|---|---|---|"]
        out += [f"| {r['label']} | {r['n']} | {r['nnz_A']} | {r['nnz_L']} | {r['cholesky_flops']:.2e} |"
                for r in rows.values()]
        return "\n".join(out)
    if mode == "tendons":
        ref = rows.get("plugin_ref")
        out = ["| variant | step | displacement | vs ref | heading change | us/step | "
               "physics env steps/s | MuJoCo warnings |", "|---|---|---|---|---|---|---|---|"]
        for r in rows.values():
            if "diverged" in r:
                out.append(f"| {r['label']} | {1e3 * r['timestep']:g} ms | diverged | | | | | |")
                continue
            rel = (f"{r['displacement_mm'] / ref['displacement_mm'] - 1:+.1%}" if ref else "")
            out.append(f"| {r['label']} | {1e3 * r['timestep']:g} ms | {r['displacement_mm']:+.2f} mm | "
                       f"{rel} | {r['heading_change_deg']:+.2f} deg | {r['us_per_step']:.0f} | "
                       f"{r['physics_env_steps_per_s']:.1f} | {r['mujoco_warnings']} |")
        return "\n".join(out)
    if mode == "flex":
        ref = rows.get("plugin_Euler_0.000125")
        out = ["| facet hinges as | step | 1 s displacement | vs plugin | heading change | us/step |",
               "|---|---|---|---|---|---|"]
        for r in rows.values():
            if r["diverged"]:
                out.append(f"| {r['label']} | {1e3 * r['timestep']:g} ms | diverged | | | |")
                continue
            rel = f"{r['displacement_mm'] / ref['displacement_mm'] - 1:+.1%}" if ref else ""
            out.append(f"| {r['label']} | {1e3 * r['timestep']:g} ms | {r['displacement_mm']:+.2f} mm | "
                       f"{rel} | {r['heading_change_deg']:+.2f} deg | {r['us_per_step']:.0f} |")
        return "\n".join(out)
    raise ValueError(f"mode={mode!r} is invalid")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("mode", choices=("tendons", "flex", "fill"))
    ap.add_argument("--seconds", type=float, default=3.0, help="tendons: trot seconds")
    ap.add_argument("--rows", default=None, help="comma-separated row keys (tendons mode)")
    ap.add_argument("--markdown", action="store_true")
    args = ap.parse_args(argv)
    path = os.path.join(RESULTS, f"quadruped_fast_levers_{args.mode}.jsonl")
    done = done_rows(path)
    if not args.markdown:
        if args.mode in ("flex", "fill"):
            if os.path.exists(path):
                os.remove(path)  # re-measured each run
            for row in (flex_rows() if args.mode == "flex" else fill_rows()):
                append_line(path, json.dumps(row))
        else:
            for key in (args.rows.split(",") if args.rows else list(TENDON_ROWS)):
                if key not in done:
                    row = tendon_row(key, args.seconds)
                    append_line(path, json.dumps(row))
                    print(json.dumps(row), flush=True)
        done = done_rows(path)
    print(markdown(args.mode, done))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
