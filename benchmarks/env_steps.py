"""Env steps per second of every registered env, beside a fixed reference MuJoCo model.

    .venv/bin/python benchmarks/env_steps.py [--envs MiuraCrawler-v0 ...] [--seconds S] [--json]
    .venv/bin/python benchmarks/env_steps.py --envs MiuraCrawler-v0 --env-kwargs '{"preset": "fast"}' --out /tmp/x.json

One process, one env at a time, uniform random actions from a fixed seed (the action
space's box; +-inf bounds are clipped to +-1). Each env is made with its registered
defaults, reset with seed 0, stepped a few times to warm its caches, then timed for about
``--seconds`` of wall time (default 10; at least 5 env steps).

The reference model is a fixed MJCF in this file: an ant-like body (a free torso, four
two-hinge legs, capsule contacts with a plane, Euler at 10 ms; the shape of Gymnasium's
Ant, written out here so that no other package's file can change it), stepped with
``mujoco.mj_step`` under seeded random controls, timed before and after the envs. Its
physics steps/s measure the machine and the moment; each env's ``ratio_to_reference``
(env steps/s over reference steps/s) is what compares across machines. The reference
is timed twice (before and after the envs) and the mean is used; the spread of the two
says how steady the machine was.

Writes ``benchmarks/results/env_steps.json`` (``--out``) atomically with the command,
commit, machine and load. ``--breakdown`` instead prints where an env step's wall time goes
(us per step: the C stepping and each batched hook of :mod:`origami_mj.envs._native`, timed
in place over ``--breakdown`` random-action steps) and writes nothing.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import time

import gymnasium as gym
import mujoco
import numpy as np

import origami_mj.envs  # noqa: F401  (registers the ids)
from origami_mj.atomic import atomic_write_json

HERE = os.path.dirname(os.path.abspath(__file__))
RESULT = os.path.join(HERE, "results", "env_steps.json")
SEED = 0

REFERENCE_MJCF = """
<mujoco model="reference-ant">
  <option timestep="0.01" integrator="Euler"/>
  <default>
    <joint limited="true" damping="1" armature="1"/>
    <geom condim="3" friction="1 0.5 0.5" density="5" margin="0.01"/>
    <motor ctrlrange="-1 1" ctrllimited="true" gear="150"/>
  </default>
  <worldbody>
    <geom name="floor" type="plane" size="40 40 40" conaffinity="1" condim="3"/>
    <body name="torso" pos="0 0 0.75">
      <freejoint/>
      <geom type="sphere" size="0.25"/>
      <body pos="0 0 0">
        <geom type="capsule" fromto="0 0 0 0.2 0.2 0" size="0.08"/>
        <body pos="0.2 0.2 0">
          <joint name="hip1" type="hinge" axis="0 0 1" range="-30 30"/>
          <geom type="capsule" fromto="0 0 0 0.2 0.2 0" size="0.08"/>
          <body pos="0.2 0.2 0">
            <joint name="ankle1" type="hinge" axis="-1 1 0" range="30 70"/>
            <geom type="capsule" fromto="0 0 0 0.4 0.4 0" size="0.08"/>
          </body>
        </body>
      </body>
      <body pos="0 0 0">
        <geom type="capsule" fromto="0 0 0 -0.2 0.2 0" size="0.08"/>
        <body pos="-0.2 0.2 0">
          <joint name="hip2" type="hinge" axis="0 0 1" range="-30 30"/>
          <geom type="capsule" fromto="0 0 0 -0.2 0.2 0" size="0.08"/>
          <body pos="-0.2 0.2 0">
            <joint name="ankle2" type="hinge" axis="1 1 0" range="-70 -30"/>
            <geom type="capsule" fromto="0 0 0 -0.4 0.4 0" size="0.08"/>
          </body>
        </body>
      </body>
      <body pos="0 0 0">
        <geom type="capsule" fromto="0 0 0 -0.2 -0.2 0" size="0.08"/>
        <body pos="-0.2 -0.2 0">
          <joint name="hip3" type="hinge" axis="0 0 1" range="-30 30"/>
          <geom type="capsule" fromto="0 0 0 -0.2 -0.2 0" size="0.08"/>
          <body pos="-0.2 -0.2 0">
            <joint name="ankle3" type="hinge" axis="-1 1 0" range="-70 -30"/>
            <geom type="capsule" fromto="0 0 0 -0.4 -0.4 0" size="0.08"/>
          </body>
        </body>
      </body>
      <body pos="0 0 0">
        <geom type="capsule" fromto="0 0 0 0.2 -0.2 0" size="0.08"/>
        <body pos="0.2 -0.2 0">
          <joint name="hip4" type="hinge" axis="0 0 1" range="-30 30"/>
          <geom type="capsule" fromto="0 0 0 0.2 -0.2 0" size="0.08"/>
          <body pos="0.2 -0.2 0">
            <joint name="ankle4" type="hinge" axis="1 1 0" range="30 70"/>
            <geom type="capsule" fromto="0 0 0 0.4 -0.4 0" size="0.08"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor joint="hip1"/><motor joint="ankle1"/><motor joint="hip2"/><motor joint="ankle2"/>
    <motor joint="hip3"/><motor joint="ankle3"/><motor joint="hip4"/><motor joint="ankle4"/>
  </actuator>
</mujoco>
"""
"""The fixed reference: never edit it (the ratios of earlier records would stop meaning
the same); a new reference is a new name."""

REFERENCE_NAME = "reference-ant-v1"


def reference_steps_per_second(seconds: float, chunk: int = 1000) -> float:
    """Physics steps/s of :data:`REFERENCE_MJCF`: seeded random controls, new every 5 steps
    (the Ant's frame skip), reset to the start pose every ``chunk`` steps."""
    m = mujoco.MjModel.from_xml_string(REFERENCE_MJCF)
    d = mujoco.MjData(m)
    rng = np.random.default_rng(SEED)
    ctrl = rng.uniform(-1.0, 1.0, (chunk // 5, m.nu))
    mujoco.mj_step(m, d, 100)  # warm
    n, t0 = 0, time.perf_counter()
    while True:
        mujoco.mj_resetData(m, d)
        for u in ctrl:
            d.ctrl[:] = u
            mujoco.mj_step(m, d, 5)
        n += chunk
        wall = time.perf_counter() - t0
        if wall >= seconds:
            return n / wall


def env_ids() -> list[str]:
    return list(origami_mj.envs._ENVS) if hasattr(origami_mj.envs, "_ENVS") else sorted(
        k for k in gym.registry if k.startswith("origami_mj/"))


def random_actions(space):
    """``act()``: seeded uniform draws from the action box (+-inf bounds clipped to +-1)."""
    lo = np.where(np.isfinite(space.low), space.low, -1.0)
    hi = np.where(np.isfinite(space.high), space.high, 1.0)
    rng = np.random.default_rng(SEED)
    return lambda: rng.uniform(lo, hi).astype(space.dtype)


def env_steps_per_second(env_id: str, seconds: float, warm: int = 3, min_steps: int = 5,
                         kwargs: dict | None = None) -> dict:
    """Env steps/s of ``env_id`` (made with ``kwargs``) under seeded uniform random
    actions; the env resets when an episode ends (the reset's time is counted: a learner
    pays it too)."""
    env = gym.make(env_id, **(kwargs or {}))
    env.reset(seed=SEED)
    act = random_actions(env.action_space)
    for _ in range(warm):
        env.step(act())
    n, resets, t0 = 0, 0, time.perf_counter()
    while True:
        _, _, term, trunc, _ = env.step(act())
        n += 1
        if term or trunc:
            env.reset()
            resets += 1
        wall = time.perf_counter() - t0
        if wall >= seconds and n >= min_steps:
            break
    u = env.unwrapped
    # the control period: Gymnasium's ``dt``, or the reservoir env's sample period
    dt = float(getattr(u, "dt", getattr(u, "sample_period", np.nan)))
    env.close()
    return {"env_steps_per_s": n / wall, "steps": n, "wall_s": wall, "resets": resets,
            "control_period_s": dt, "real_time_factor": n * dt / wall}


#: the batched hooks of the native stepping (envs/_native.py), timed by :func:`breakdown`
HOOKS = ("_prepare_batch", "_chunk_control_batch", "_sample_switches_batch",
         "_after_chunk_batch", "_finish_batch", "_outcome_batch", "_diverged_batch",
         "_obs_batch")


def breakdown(env_id: str, steps: int, kwargs: dict | None = None) -> dict:
    """us per env step of ``env_id`` under seeded random actions: the whole step, its C
    stepping (``WorldStepper.physics_seconds``) and each batched hook its class has (a
    hook's time includes the hooks it calls: ``_finish_batch`` holds ``_outcome_batch``)."""
    env = gym.make(env_id, **(kwargs or {})).unwrapped
    cls, spent = type(env), {}

    def timed(name, fn):
        def hook(_cls, *a, **k):
            t = time.perf_counter()
            try:
                return fn(*a, **k)
            finally:
                spent[name] = spent.get(name, 0.0) + time.perf_counter() - t
        return classmethod(hook)

    saved = {h: cls.__dict__.get(h) for h in HOOKS if hasattr(cls, h)}
    for h in saved:
        setattr(cls, h, timed(h, getattr(cls, h)))
    try:
        env.reset(seed=SEED)
        act = random_actions(env.action_space)
        for _ in range(20):  # warm
            env.step(act())
        spent.clear()
        stepper = env._stepper()
        stepper.physics_seconds = 0.0
        t0 = time.perf_counter()
        for _ in range(steps):
            _, _, term, _, _ = env.step(act())
            if term:
                env.reset()
        wall = time.perf_counter() - t0
    finally:
        for h, v in saved.items():  # the class as it was
            if v is None:
                delattr(cls, h)
            else:
                setattr(cls, h, v)
    out = {"step_us": 1e6 * wall / steps, "c_stepping_us": 1e6 * stepper.physics_seconds / steps}
    out.update({h.strip("_") + "_us": 1e6 * v / steps for h, v in spent.items()})
    return out


def _commit() -> str:
    try:
        return subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=HERE, text=True,
                              capture_output=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--envs", nargs="*", default=None,
                    help="env ids, with or without the 'origami_mj/' prefix (default: all)")
    ap.add_argument("--seconds", type=float, default=10.0, help="wall seconds per env")
    ap.add_argument("--reference-seconds", type=float, default=3.0)
    ap.add_argument("--env-kwargs", default="{}",
                    help="JSON object of keyword arguments for every env made (a lever to compare)")
    ap.add_argument("--json", action="store_true", help="print the record as JSON")
    ap.add_argument("--breakdown", type=int, default=0, metavar="STEPS",
                    help="print where a step's time goes over STEPS steps (writes nothing)")
    ap.add_argument("--out", default=RESULT)
    args = ap.parse_args(argv)
    if not (np.isfinite(args.seconds) and args.seconds > 0):
        raise ValueError(f"--seconds={args.seconds!r} is invalid: must be > 0")
    env_kwargs = json.loads(args.env_kwargs)
    if not isinstance(env_kwargs, dict):
        raise ValueError(f"--env-kwargs={args.env_kwargs!r} is invalid: must be a JSON object")
    ids = env_ids() if not args.envs else [
        e if e.startswith("origami_mj/") else f"origami_mj/{e}" for e in args.envs]
    if args.breakdown:
        for e in ids:
            row = {k: round(v, 1) for k, v in breakdown(e, args.breakdown, env_kwargs).items()}
            print(json.dumps({"env": e, **row}))
        return 0
    ref_a = reference_steps_per_second(args.reference_seconds)
    envs = {}
    for e in ids:
        envs[e] = env_steps_per_second(e, args.seconds, kwargs=env_kwargs)
        if not args.json:
            print(f"{e}: {envs[e]['env_steps_per_s']:.1f} env steps/s", file=sys.stderr)
    ref_b = reference_steps_per_second(args.reference_seconds)
    ref = 0.5 * (ref_a + ref_b)
    for r in envs.values():
        r["ratio_to_reference"] = r["env_steps_per_s"] / ref
    record = {
        "command": " ".join([os.path.basename(sys.executable), *sys.argv]),
        "commit": _commit(), "machine": platform.processor() or platform.machine(),
        "cpu_count": os.cpu_count(), "load_average": list(os.getloadavg()),
        "mujoco": mujoco.__version__, "date": time.strftime("%Y-%m-%d %H:%M:%S %Z"),
        "seed": SEED, "seconds_per_env": args.seconds, "env_kwargs": env_kwargs,
        "reference": {"name": REFERENCE_NAME, "steps_per_s": ref,
                      "steps_per_s_before": ref_a, "steps_per_s_after": ref_b},
        "envs": envs,
    }
    for r in envs.values():  # strict JSON: null, not NaN, where an env has no period
        for k in ("control_period_s", "real_time_factor"):
            if not np.isfinite(r[k]):
                r[k] = None
    atomic_write_json(args.out, record, indent=1)
    if args.json:
        print(json.dumps(record, indent=1))
    else:
        print(f"reference {REFERENCE_NAME}: {ref:.0f} physics steps/s "
              f"(before {ref_a:.0f}, after {ref_b:.0f})")
        print("| env | env steps/s | ratio to reference | real-time factor |")
        print("|---|---|---|---|")
        for e, r in envs.items():
            rtf = "" if r["real_time_factor"] is None else f"{r['real_time_factor']:.2f}x"
            print(f"| {e} | {r['env_steps_per_s']:.1f} | {r['ratio_to_reference']:.2e} | {rtf} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
