"""Can an open-loop policy out-crawl the designed gait? (issue 15, item 1)

For each locomotion env, runs open-loop action sequences for one episode and reports the
mean forward speed (head displacement / time for the one-actuator crawlers, centre of mass
along the travel axis for the ground robots) against the designed gait:

* bang-bang: the action alternates between the box's bounds every p env steps,
  p = 1, 2, 4, ..., 128;
* uniform random actions in the box (3 seeds);
* sinusoids about the box centre over frequency (Hz) and amplitude (fraction of the
  half-range);
* the designed gait fed through the same env (the Kresling / compliant triangle wave of
  ``origami-mj crawl``, the ground robots' teacher signals).

``reference`` is the designed gait's ``mean_speed`` of ``origami-mj crawl <kind> --cycles 3
--json`` (the robot without the env's actuator limits) for the crawlers. With ``--no-limits``
the crawlers' servo limits are lifted (1e3 m/s, 1e6 N): the issue's starting point.
``flagged`` is the fraction of env steps with ``info["unphysical_speed"]``. For the
crawlers the designed triangle wave is also run with its period shortened until it moves
at the servo's top speed (the same stroke, 2 x stroke / max_speed per cycle): a design
whose cycle is slower than its actuator allows can be out-walked by the same gait run
faster, which is physics, not an exploit.

    .venv/bin/python benchmarks/open_loop_policies.py --json out.json
    .venv/bin/python benchmarks/open_loop_policies.py --envs KreslingCrawler-v0 --no-limits
"""

from __future__ import annotations

import argparse
import math
import time

import gymnasium as gym
import numpy as np

import origami_mj.envs  # noqa: F401  (registers the envs)
from origami_mj.atomic import atomic_write_json

CRAWLERS = ("KreslingCrawler-v0", "CompliantCrawler-v0")


def _designed(env_id, u):
    """(function of the env step index -> action, reference mean_speed or None, the same
    triangle wave with its period shortened until it runs at the servo's top speed)."""
    def follow(c):
        return lambda k: [float(c.commanded_length((k + 1) * u.dt))]

    if env_id in CRAWLERS:
        if env_id == "KreslingCrawler-v0":
            from origami_mj.robots.kresling_crawler.robot import KreslingCrawler, gait_analysis

            c = KreslingCrawler(cycle_period=4.0)
            ref = gait_analysis(c.run(cycles=3))["mean_speed"]

            def at(period):
                return KreslingCrawler(cycle_period=period)
        else:
            from origami_mj.robots.compliant_crawler.robot import compliant_analysis, design_crawler

            c = u.crawler
            ref = compliant_analysis(c.run(cycles=3))["mean_speed"]

            def at(period):
                return design_crawler(u.design, cycle_period=period)
        fastest = 2 * (c.max_length - c.min_length) / min(u.servo.max_speed, 0.024)
        return follow(c), ref, follow(at(fastest)), fastest
    return (lambda k: u.teacher_action()), None, None, None


def gait_demand(env_id):
    """Peak |actuator force| (N) and peak command rate (m/s) of the designed gait run as
    ``origami-mj crawl`` runs it (the robot's own model, no servo limits), stepped with
    ``mj_step`` so the force is read every physics step."""
    import mujoco

    if env_id == "KreslingCrawler-v0":
        from origami_mj.robots.kresling_crawler.robot import KreslingCrawler

        cs = [KreslingCrawler(cycle_period=4.0)]
    else:
        from origami_mj.robots.compliant_crawler.robot import design_crawler

        cs = [design_crawler(d) for d in ("forward", "backward")]
    out = []
    for c in cs:
        m, d = c.model, c.data
        mujoco.mj_resetData(m, d)
        mujoco.mj_forward(m, d)
        dt = m.opt.timestep
        n = int(round((0.25 + 3) * c.cycle_period / dt))
        ctrl = c.commanded_length((np.arange(n) + 0.5) * dt) - c.initial_length
        force = 0.0
        for k in range(n):
            d.ctrl[0] = ctrl[k]
            mujoco.mj_step(m, d)
            force = max(force, abs(float(d.actuator_force[0])))
        out.append({"peak_force": force, "peak_rate": float(np.abs(np.diff(ctrl)).max() / dt)})
    return out


def _episode(env, policy, seconds):
    u = env.unwrapped
    _, info = env.reset(seed=0)
    x0 = _position(u, info)
    n = int(round(seconds / u.dt))
    flagged = 0
    for k in range(n):
        _, _, term, trunc, info = env.step(policy(k))
        flagged += bool(info.get("unphysical_speed", False))
        if term:
            return {"speed": float("nan"), "flagged": flagged / (k + 1), "terminated": True}
    return {"speed": (_position(u, info) - x0) / (n * u.dt), "flagged": flagged / n,
            "terminated": False}


def _position(u, info):
    if "head_x" in info:
        return float(info["head_x"])
    return float(u.robot.com()[u.travel_axis])


def run_env(env_id, seconds, no_limits, periods, freqs, amps, seeds):
    kw = {"max_episode_steps": -1}  # no TimeLimit: the runs below count their own steps
    if no_limits and env_id in CRAWLERS:
        # the flag stays where the default servo puts it (2 x 24 mm/s over 1 s)
        kw.update(max_speed=1e3, max_force=1e6, speed_flag_factor=2 * 0.024 / 1e3)
    env = gym.make(f"origami_mj/{env_id}", **kw)
    u = env.unwrapped
    lo, hi = u.action_space.low, u.action_space.high
    mid, half = (lo + hi) / 2, (hi - lo) / 2
    gait, ref, fast, period = _designed(env_id, u)
    rows = [{"policy": "designed gait", **_episode(env, gait, seconds)}]
    fast_row = None
    if fast is not None:
        fast_row = {"policy": f"designed gait at the servo's top speed (period {period:.3g} s)",
                    **_episode(env, fast, seconds)}
    for p in periods:
        rows.append({"policy": f"bang-bang every {p} steps",
                     **_episode(env, lambda k, p=p: hi if (k // p) % 2 else lo, seconds)})
    for s in seeds:
        rng = np.random.default_rng(s)
        acts = rng.uniform(lo, hi, (int(round(seconds / u.dt)) + 1, len(lo)))
        rows.append({"policy": f"uniform random (seed {s})",
                     **_episode(env, lambda k, acts=acts: acts[k], seconds)})
    for f in freqs:
        for a in amps:
            pol = (lambda k, f=f, a=a:
                   mid + a * half * math.sin(2 * math.pi * f * k * u.dt))
            rows.append({"policy": f"sinusoid {f:g} Hz, amplitude {a:g}",
                         **_episode(env, pol, seconds)})
    env.close()
    gait_speed = rows[0]["speed"]
    base = ref if ref is not None else gait_speed
    best = max((r for r in rows[1:] if np.isfinite(r["speed"])), key=lambda r: r["speed"])
    out = {"env": env_id, "limits": not no_limits, "seconds": seconds,
           "reference_mean_speed": ref, "designed_gait_in_env": gait_speed,
           "best_open_loop": best,
           # a ratio to a gait that does not move forward means nothing
           "best_over_reference": best["speed"] / base if base > 0 else None,
           "rows": rows}
    if fast_row is not None:
        out["designed_gait_at_top_speed"] = fast_row
        out["best_over_top_speed_gait"] = best["speed"] / fast_row["speed"]
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--envs", nargs="+", default=["KreslingCrawler-v0", "CompliantCrawler-v0",
                                                  "MiuraCrawler-v0", "OrigamiQuadruped-v0"])
    ap.add_argument("--seconds", type=float, default=None,
                    help="episode length, s (default 16.5 crawlers, 10 ground robots)")
    ap.add_argument("--no-limits", action="store_true")
    ap.add_argument("--json", help="write the results here (atomically)")
    args = ap.parse_args(argv)
    out = []
    for env_id in args.envs:
        crawler = env_id in CRAWLERS
        seconds = args.seconds or (16.5 if crawler else 10.0)
        t0 = time.perf_counter()
        res = run_env(env_id, seconds, args.no_limits,
                      periods=[1, 2, 4, 8, 16, 32, 64, 128] if crawler else [1, 2, 4, 8, 16, 32],
                      freqs=[0.1, 0.25, 0.5, 1, 2, 4, 8] if crawler else [0.25, 0.5, 1, 2, 4],
                      amps=[0.25, 0.5, 1.0] if crawler else [0.5, 1.0],
                      seeds=[0, 1, 2] if crawler else [0])
        if crawler:
            res["designed_gait_demand"] = gait_demand(env_id)
            print(f"{env_id}: the designed gait(s) draw "
                  + ", ".join(f"{g['peak_force']:.2f} N at {1e3 * g['peak_rate']:.1f} mm/s"
                              for g in res["designed_gait_demand"]), flush=True)
        res["wall_seconds"] = time.perf_counter() - t0
        b = res["best_open_loop"]
        ref = res["reference_mean_speed"]
        print(f"{env_id} (limits {'on' if res['limits'] else 'off'}): designed gait in env "
              f"{1e3 * res['designed_gait_in_env']:.2f} mm/s"
              + (f", crawl CLI reference {1e3 * ref:.2f} mm/s" if ref is not None else "")
              + f"; best open loop {1e3 * b['speed']:.2f} mm/s ({b['policy']}, flagged "
              f"{b['flagged']:.0%}) = "
              + (f"{res['best_over_reference']:.2f}x" if res["best_over_reference"] is not None
                 else "n/a (the designed gait does not move forward)")
              + (f"; designed gait at the servo's top speed "
                 f"{1e3 * res['designed_gait_at_top_speed']['speed']:.2f} mm/s, best open loop "
                 f"= {res['best_over_top_speed_gait']:.2f}x of it"
                 if "designed_gait_at_top_speed" in res else ""), flush=True)
        out.append(res)
    if args.json:
        atomic_write_json(args.json, out, indent=1)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
