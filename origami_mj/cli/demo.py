"""``origami-mj demo``: the main job (``./run demo``), and its printed summary.

    origami-mj demo [--out out/demo] [--seconds 4] [--seed 0] [--no-video] [--json]

The steps are :func:`origami_mj.demo.run_demo`'s; this module parses the options and prints
the summary, as JSON or as one sentence per part.
"""

from __future__ import annotations

from .common import add_json, count, positive, report


def register(sub) -> None:
    """Add ``demo`` to ``sub``."""
    pd = sub.add_parser("demo", help="the main job: reservoir sheet, settle, drive, outputs")
    pd.add_argument("--out", default="out/demo")
    pd.add_argument("--seconds", type=positive, default=4.0)
    pd.add_argument("--seed", type=count(0), default=0)
    pd.add_argument("--no-video", action="store_true")
    add_json(pd)
    pd.set_defaults(func=cmd_demo)


def cmd_demo(args) -> int:
    """Run the demo; print its summary (JSON, or a sentence per part)."""
    from origami_mj.demo import run_demo

    summary = run_demo(out_dir=args.out, seconds=args.seconds, seed=args.seed,
                       video=not args.no_video)
    if args.json:
        return report(summary, True)
    else:
        p, s, sim = summary["pattern"], summary["settle"], summary["simulation"]
        print(f"9x9 Miura reservoir: {p['nodes']} nodes, {p['bars']} bars, "
              f"{p['fold_creases']} fold creases, {p['facet_hinges']} facet hinges")
        print(f"inputs: {summary['input_creases']} creases, sensors: "
              f"{summary['sensor_creases']} creases")
        print(f"settle under gravity: max sag {s['max_sag_m'] * 1e3:.3f} mm, "
              f"{s['newton_iterations']} Newton steps, residual {s['residual_N']:.1e} N, "
              f"{s['wall_seconds']:.2f} s")
        print(f"simulated {sim['seconds']} s ({sim['integrator']}, dt {sim['timestep_s'] * 1e3:g} ms)"
              f" in {sim['wall_seconds']:.2f} s: {sim['real_time_factor']:.1f}x real time")
        print(f"crease excursion: max {summary['max_crease_excursion_rad']:.4f} rad, "
              f"mean {summary['mean_crease_excursion_rad']:.4f} rad")
        kc = summary["kresling_crawler"]
        print(f"Kresling crawler (one actuator): {kc['snap_throughs']} snap-throughs in "
              f"{kc['cycles']:g} cycles, {kc['displacement_m'] * 1e3:.1f} mm forward "
              f"({', '.join(f'{g * 1e3:.1f}' for g in kc['gait_lengths_m'])} mm per cycle), "
              f"{kc['real_time_factor']:.1f}x real time")
        for k, v in summary["outputs"].items():
            if isinstance(v, str):
                print(f"wrote {k}: {v}")
        if "video" in kc:
            print(f"wrote crawler video: {kc['video']}")
        vp = summary["vanderpol_closed_loop"]
        mse = f"{vp['mse']:.2e}" if vp["mse"] is not None else f"diverged ({vp['diverged']})"
        print(f"Van der Pol in closed loop (seed {vp['seed']}): MSE of the first 10 s {mse} "
              f"(the dissertation's best: {vp['dissertation_best_mse']:.2e}), recovered from "
              f"rest: {vp['recovered']}, {vp['wall_seconds']:.1f} s; wrote {vp['phase_portrait']}")
        qt = summary["quadruped_trot"]
        lags = ", ".join(f"{v:+.2f}" for v in qt["phase_lags"])
        print(f"quadruped trot (reservoir closed loop, {qt['closed_seconds']:g} s after "
              f"{qt['train_seconds']:g} s of training): MSE {qt['mse']:.2e}, leg lags "
              f"{lags} rad (Eq. 5.22: pi, pi, 0), walked {qt['displacement'] * 1e3:+.1f} mm "
              f"({qt['speed_body_lengths_per_s']:.2f} body lengths/s, heading "
              f"{qt['heading_change_deg']:+.1f} deg) on friction, "
              f"{qt['real_time_factor']:.2f}x real time")
        if "video" in qt:
            print(f"wrote quadruped video: {qt['video']}")
    return 0
