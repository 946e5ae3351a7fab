"""A PPO policy learned on the reduced quadruped, run on the reduced model and on the lattice.

    .venv/bin/python benchmarks/quadruped_policy_transfer.py \\
        out/learning_curves/quadruped_reduced/seed{0,1,2}          # ~1 min per lattice run
    .venv/bin/python benchmarks/quadruped_policy_transfer.py --markdown   # the table, no runs

For each run folder of ``benchmarks/learning_curves.py`` (``ppo_quadruped.zip``,
``vecnormalize.pkl``, ``summary.json``) and for the teacher trot: one episode of
``--seconds`` from rest of ``OrigamiQuadruped-v0`` with the run's env arguments on
``model="reduced"`` (what it learned on) and on ``model="lattice"`` (the reference: the
same action and observation layout, the crease angles measured instead of estimated).
Per episode: the centre of mass's mean forward speed over the episode and after
``--skip`` s (``rollout_speed``: a fall counts the rest at zero), in mm/s and body
lengths/s, how the episode ended, the steps flagged ``unphysical_speed``, and what the
policy commands after ``--skip``: the share of steps at the box's bound, the dominant
frequency of each channel and how often the command reverses (reversals per second and
channel; a 1.5 Hz gait reverses 3 times a second, a chattering one up to 20 times).
``--teacher-scales``: the teacher trot on a faster clock too (the reduced model is
calibrated at the gaits' 1.5 Hz only; the rest-angle rate limit, twice the trot's peak
rate, cuts the amplitude of a clock more than twice as fast). The same deterministic
policy is applied to both models through the run's saved ``VecNormalize`` statistics;
``--replay`` also plays the actions it took on the reduced model, open loop, on the
lattice (the dynamics apart from the observation). Records:
``results/quadruped_reduced_transfer.jsonl`` (one row per policy and model, appended as it
finishes; a rerun skips rows it has).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time

import gymnasium as gym
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)
sys.path.insert(0, os.path.join(ROOT, "examples"))
sys.path.insert(0, os.path.join(ROOT, "benchmarks"))
from ppo_kresling_policy import learned  # noqa: E402
from ppo_speed import rollout_speed  # noqa: E402

from origami_mj.atomic import append_line  # noqa: E402

ENV_ID = "origami_mj.envs:origami_mj/OrigamiQuadruped-v0"
RECORDS = os.path.join(ROOT, "benchmarks", "results", "quadruped_reduced_transfer.jsonl")
BODY_LENGTH = 0.0342  # m, the lattice robot's extent along x (both models' body_length)
ENV_DT = 0.05  # s per env step of both models at the default frame skip
#: --models entries: the env arguments each adds (frictionless: the control that a gait
#: walks by friction, not by a contact or integration artefact)
MODELS = {"reduced": {"model": "reduced"}, "lattice": {"model": "lattice"},
          "reduced-frictionless": {"model": "reduced", "friction": 0.0},
          # the lattice that ends an episode only at a flip (up axis below horizontal):
          # what a policy that tilts the body past fall_tilt does afterwards
          "lattice-flip-only": {"model": "lattice", "fall_tilt": 0.5 * np.pi},
          "lattice-frictionless": {"model": "lattice", "friction": 0.0}}


def run_policy(run: str):
    """(env kwargs of the run, ``make_act(env)``): the run's deterministic policy as
    ``act(k, obs)`` in the env's own action units (``ppo_kresling_policy.learned``)."""
    with open(os.path.join(run, "summary.json")) as f:
        kwargs = json.load(f)["env_kwargs"]
    return kwargs, learned(run, ENV_ID, "ppo_quadruped", kwargs)


def command_stats(a: np.ndarray, dt: float, bound: np.ndarray) -> dict:
    """What a sequence of actions (steps x channels) commands: bound share, dominant
    frequency per channel (Hz), reversals per second per channel (median)."""
    spec = np.abs(np.fft.rfft(a - a.mean(0), axis=0))
    freq = np.fft.rfftfreq(len(a), dt)
    da = np.diff(a, axis=0)
    reversals = np.sum(np.diff(np.sign(da), axis=0) != 0, axis=0) / (len(a) * dt)
    return {"at_bound": float(np.mean(np.abs(a) > 0.98 * bound)),
            "peak_hz": freq[spec[1:].argmax(0) + 1].round(2).tolist(),
            "reversals_per_s": float(np.median(reversals)),
            "tanh_abs_mean": float(np.mean(np.abs(np.tanh(a))))}


def episode(model_name: str, kwargs: dict, make_act, seconds: float, skip: float):
    """One episode of ``make_act`` on ``model_name`` (see the module docstring): its row
    and the actions it took (steps x 8)."""
    env = gym.make(ENV_ID, **{**kwargs, **MODELS[model_name]},
                   max_episode_steps=max(1, int(round(seconds / ENV_DT))))
    u = env.unwrapped
    if abs(u.dt - ENV_DT) > 1e-12:
        raise ValueError(f"frame_skip={kwargs.get('frame_skip')!r} is invalid here: the "
                         f"episode length assumes {ENV_DT} s env steps")
    act, actions = make_act(u), []

    def recorded(k, obs):
        actions.append(np.asarray(act(k, obs), float))
        return actions[-1]

    t0 = time.perf_counter()
    out = rollout_speed(env, recorded, seed=0, skip_steps=int(round(skip / u.dt)))
    wall = time.perf_counter() - t0
    env.close()
    a = np.asarray(actions)[int(round(skip / u.dt)):]
    row = {"model": model_name, "seconds": seconds, "skip": skip, "wall_seconds": wall,
           "steps": out["steps"], "terminated_by": out.get("terminated_by"),
           "unphysical_steps": out["unphysical_steps"],
           "speed_mm_per_s": 1e3 * out["mean_speed"],
           "steady_speed_mm_per_s": 1e3 * out.get("steady_speed", float("nan")),
           "steady_body_lengths_per_s": out.get("steady_speed", float("nan")) / BODY_LENGTH}
    if len(a) > 2:
        row["commands"] = command_stats(a, u.dt, u.action_space.high)
    return row, np.asarray(actions)


def teacher(scale: float):
    """``make_act(env)``: the gait's teacher signals at ``scale`` times the env's time
    (1: ``env.teacher_action()``; 2: the same trot at twice its frequency)."""
    def make_act(u):
        return lambda k, obs: u.robot.targets([scale * u.robot.data.time])[0]
    return make_act


def lattice_video(run: str, kwargs: dict, make_act, seconds: float, size: str) -> dict:
    """The run's policy on the lattice, rendered: ``<run>/ppo_quadruped_lattice.mp4``."""
    from origami_mj.rendering.record import record

    w, h = (int(v) for v in size.lower().split("x"))
    env = gym.make(ENV_ID, **{**kwargs, "model": "lattice"}, render_mode="rgb_array",
                   width=w, height=h, max_episode_steps=max(1, int(round(seconds / ENV_DT))))
    act = make_act(env.unwrapped)
    rec = record(env, lambda obs: act(0, obs), os.path.join(run, "ppo_quadruped_lattice.mp4"),
                 seconds=seconds)
    env.close()
    return {k: rec[k] for k in ("path", "frames", "steps")}


def records(path: str = RECORDS) -> list[dict]:
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return [json.loads(line) for line in f if line.strip()]


def markdown(path: str = RECORDS) -> str:
    lines = ["| policy | model | speed over the episode mm/s | after the skip: mm/s (body "
             "lengths/s) | ended | `unphysical_speed` steps | at the bound | dominant Hz "
             "(channels) | reversals /s |", "|---|---|---|---|---|---|---|---|---|"]
    for r in records(path):
        c = r.get("commands", {})
        lines.append(
            f"| {r['policy']} | {r['model']} | {r['speed_mm_per_s']:+.2f} | "
            f"{r['steady_speed_mm_per_s']:+.2f} ({r['steady_body_lengths_per_s']:.3f}) | "
            f"{r['terminated_by'] or 'horizon'} ({r['steps']} steps) | "
            f"{r['unphysical_steps']} | {c.get('at_bound', float('nan')):.0%} | "
            f"{', '.join(f'{x:g}' for x in c.get('peak_hz', []))} | "
            f"{c.get('reversals_per_s', float('nan')):.1f} |")
    return "\n".join(lines)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("runs", nargs="*", help="run folders (ppo_quadruped.zip, vecnormalize.pkl)")
    p.add_argument("--seconds", type=float, default=16.0)
    p.add_argument("--skip", type=float, default=8.0, help="start-up left out of the speed, s")
    p.add_argument("--models", default="reduced,reduced-frictionless,lattice",
                   help=f"comma-separated, of {sorted(MODELS)}")
    p.add_argument("--teacher-scales", default="1",
                   help="comma-separated: the teacher trot with its clock run this many times "
                        "faster (1: the calibrated 1.5 Hz trot; none: no teacher)")
    p.add_argument("--markdown", action="store_true", help="print the records' table only")
    p.add_argument("--replay", action="store_true",
                   help="also replay each run's reduced-model actions open loop on the lattice")
    p.add_argument("--video-seconds", type=float, default=0.0,
                   help="also render each run's policy on the lattice for this long (0: no)")
    p.add_argument("--video-size", default="320x240")
    p.add_argument("--records", default=RECORDS, help="the jsonl the rows are appended to")
    args = p.parse_args(argv)
    for m in args.models.split(","):
        if m not in MODELS:
            raise ValueError(f"--models entry {m!r} is invalid: must be one of {sorted(MODELS)}")
    if not 0 < args.skip < args.seconds:
        raise ValueError(f"--skip={args.skip!r} is invalid: must be in (0, --seconds)")
    if args.markdown:
        print(markdown(args.records))
        return 0
    done = {(r["policy"], r["model"], r["seconds"]) for r in records(args.records)}
    scales = [] if args.teacher_scales == "none" else [
        float(x) for x in args.teacher_scales.split(",")]
    policies = [("teacher" if x == 1 else f"teacher x{x:g}", x) for x in scales]
    policies += [(os.path.relpath(os.path.abspath(r), ROOT), r) for r in args.runs]
    for name, run in policies:
        if not isinstance(run, str):  # the trot's signals on a clock `run` times faster
            kwargs = {"phase_observation": True}
            make_act = teacher(run)
        else:
            kwargs, make_act = run_policy(run)
        for model_name in args.models.split(","):
            if (name, model_name, args.seconds) in done:
                continue
            row = {"policy": name, **episode(model_name, kwargs, make_act, args.seconds,
                                             args.skip)[0]}
            append_line(args.records, json.dumps(row))
            print(json.dumps(row), flush=True)
        replay = f"{name} (replayed open loop from reduced)"
        if isinstance(run, str) and args.replay and (replay, "lattice", args.seconds) not in done:
            # the reduced model's episode of actions, without the policy's feedback: do the
            # dynamics carry over, or only not the (estimated vs measured) observation?
            _, actions = episode("reduced", kwargs, make_act, args.seconds, args.skip)
            row = {"policy": replay, **episode("lattice", kwargs, lambda u: (
                lambda k, obs: actions[k]), args.seconds, args.skip)[0]}
            append_line(args.records, json.dumps(row))
            print(json.dumps(row), flush=True)
        if isinstance(run, str) and args.video_seconds > 0:
            print(json.dumps(lattice_video(run, kwargs, make_act, args.video_seconds,
                                           args.video_size)), flush=True)
    print(markdown(args.records))
    return 0


if __name__ == "__main__":
    sys.exit(main())
