"""The main job: build the Table 5.1 reservoir sheet, settle it, drive it, write results.

Steps: 9 x 9 Miura sheet -> static settle under gravity (Newton) -> the settled shape
becomes the stress-free rest state and gravity is off from then on (Appendix C.1) -> drive
the input creases with the emulation input u(t) for ``seconds`` (RK4, 0.5 ms, through
mujoco.rollout) -> mp4 of the motion, PNG of input and crease angles; then the
one-actuator Kresling crawler crawls three cycles in its pipe (mp4 and gait numbers); then
the 9 x 9 sheet generates the Van der Pol limit cycle in closed loop (5.3.2: 100 s of teacher
forcing, 100 s of closed loop, 100 s from total rest; phase-portrait PNG, MSE of the first
10 s); then the arc-Miura quadruped's reservoir is trained on the trot (Eq. 5.22) and trots
in closed loop on the ground (mp4, phase lags, displacement); ``summary.json`` and a
printed summary.
"""

from __future__ import annotations

import os
import time

import numpy as np

from origami_mj.validation import check_memory, check_positive

from origami_mj.atomic import atomic_write_json, save_figure

from origami_mj.mjcf.builder import build
from origami_mj.reservoir.sheet import baseline_pattern, baseline_scene, emulation_input
from origami_mj.simulation.settle import rest_pattern, settle
from origami_mj.simulation.simulator import LatticeSimulation


def run_demo(out_dir: str = "out/demo", seconds: float = 4.0, seed: int = 0,
             input_gain: float = 10.0, video: bool = True, fps: float = 30.0) -> dict:
    """Run the demo; returns the summary dict (also written to ``out_dir/summary.json``).

    ``input_gain`` scales u(t) before the tanh of Eq. 5.12 so the drive reaches the
    weight W_in (u of amplitude 0.2 alone would use a fifth of it).
    """
    check_positive("seconds", seconds, unit="s")
    # the recorded run keeps qpos and the sensors of every 0.5 ms step
    check_memory(f"seconds={seconds:g}: a demo run of {seconds / 5e-4:.3g} steps",
                 8.0 * (seconds / 5e-4) * 2 * 400)
    os.makedirs(out_dir, exist_ok=True)
    rng = np.random.default_rng(seed)
    pattern = baseline_pattern()
    scene = baseline_scene(pattern, rng, draw_facets=False)

    t0 = time.perf_counter()
    eq = settle(pattern, scene)
    settle_s = time.perf_counter() - t0
    sag = float(np.max(np.abs(eq.nodes - pattern.nodes)[:, 2]))
    settled = rest_pattern(pattern, eq.nodes)

    # as in Appendix C.1, the runs after the settle have no gravity term: the settled
    # shape is the new stress-free rest state
    scene = scene.replace(gravity=None)
    built = build(settled, scene)
    sim = LatticeSimulation(built)
    dt = scene.timestep
    nstep = int(round(seconds / dt))
    t = (np.arange(nstep) + 0.5) * dt  # midpoint sampling (see controls_from_function)
    u = input_gain * emulation_input(t)
    t0 = time.perf_counter()
    rec = sim.run(u[:, None], record_qpos=True)
    sim_s = time.perf_counter() - t0

    angles = rec.crease_angles
    rest = built.params.hinge_rest[scene.sensors]
    excursion = np.abs(angles - rest[None, :])
    summary = {
        "pattern": pattern.summary(),
        "input_creases": int(len(scene.actuation[0].hinges)),
        "sensor_creases": int(len(scene.sensors)),
        "settle": {"max_sag_m": sag, "newton_iterations": eq.iterations,
                   "residual_N": eq.residual, "wall_seconds": settle_s},
        "simulation": {"seconds": seconds, "timestep_s": dt, "integrator": scene.integrator,
                       "steps": nstep, "wall_seconds": sim_s, "real_time_factor": seconds / sim_s},
        "max_crease_excursion_rad": float(excursion.max()),
        "mean_crease_excursion_rad": float(excursion.mean()),
        "final_energy_J": sim.energy(),
        "outputs": {},
    }

    summary["outputs"]["plot"] = _plot_crease_angles(out_dir, t, u, rec.time, angles, rest)

    if video:
        from origami_mj.rendering.video import write_video

        stride = max(1, int(round(1.0 / (fps * dt))))
        video_path = os.path.join(out_dir, "miura_reservoir.mp4")
        t0 = time.perf_counter()
        write_video(video_path, built, rec.qpos[::stride], fps=1.0 / (stride * dt),
                    progress=True)
        summary["outputs"]["video"] = video_path
        summary["outputs"]["video_wall_seconds"] = time.perf_counter() - t0

    summary["kresling_crawler"] = _crawler_demo(out_dir, video)
    summary["vanderpol_closed_loop"] = vanderpol_demo(out_dir)
    summary["quadruped_trot"] = _trot_demo(out_dir, video)

    atomic_write_json(os.path.join(out_dir, "summary.json"), summary)
    summary["outputs"]["summary"] = os.path.join(out_dir, "summary.json")
    return summary


def _plot_crease_angles(out_dir: str, t, u, times, angles, rest) -> str:
    """``crease_angles.png``: the input u(t) and eight sensor creases' angles against
    their rest angles (deg); returns its path."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    axes[0].plot(t, u, color="k")
    axes[0].set_ylabel("input u(t)")
    axes[0].set_title("9x9 Miura reservoir (Table 5.1), input creases driven")
    show = np.linspace(0, angles.shape[1] - 1, 8).astype(int)
    axes[1].plot(times, np.degrees(angles[:, show] - rest[show]))
    axes[1].set_ylabel("crease angle - rest (deg)")
    axes[1].set_xlabel("time (s)")
    fig.tight_layout()
    plot_path = os.path.join(out_dir, "crease_angles.png")
    save_figure(fig, plot_path, dpi=110)
    plt.close(fig)
    return plot_path


def _crawler_demo(out_dir: str, video: bool, cycles: float = 3.0) -> dict:
    """The one-actuator Kresling crawler in its pipe: gait numbers and a video."""
    from origami_mj.robots.kresling_crawler.robot import KreslingCrawler, gait_analysis

    crawler = KreslingCrawler()
    rec = crawler.run(cycles=cycles)
    g = gait_analysis(rec)
    out = {"cycles": cycles, "displacement_m": g["displacement"],
           "gait_lengths_m": g["gait_lengths"], "mean_speed_m_s": g["mean_speed"],
           "snap_throughs": len(g["snap_throughs"]), "real_time_factor": g["real_time_factor"]}
    if video:
        from origami_mj.rendering.video import write_model_video

        dt = rec.time[1] - rec.time[0]
        stride = max(1, int(round(1.0 / (30.0 * dt))))
        path = os.path.join(out_dir, "kresling_crawler.mp4")
        write_model_video(path, crawler.drawing_model(), rec.qpos[::stride], fps=1.0 / (stride * dt),
                          track_body="ring1", distance=0.35, azimuth=120.0, elevation=-25.0)
        out["video"] = path
    return out


def vanderpol_demo(out_dir: str, seed: int | None = None) -> dict:
    """Pattern generation (5.3.2): the sheet's readout fed back generates Van der Pol.

    ``seed``: the reservoir design (default: the best of the 72-design study, BEST_SEEDS).
    """
    from origami_mj.reservoir.experiments import run_pattern
    from origami_mj.reservoir.figures import plot_pattern_run
    from origami_mj.reservoir.studies import BEST_SEEDS

    seed = BEST_SEEDS["vanderpol"] if seed is None else seed

    result = run_pattern("vanderpol", seed=seed, closed_seconds=100.0, rest_seconds=100.0)
    keys = ("task", "seed", "mse", "mse_per_output", "diverged", "recovered",
            "rest_amplitude_ratio", "feedback_creases", "feedback_weights", "sensors",
            "wall_seconds")
    out = {k: result.get(k) for k in keys}
    out["dissertation_best_mse"] = 2.03e-5
    out["train_nmse_test"] = result["train"]["nmse_test"]
    out["phase_portrait"] = plot_pattern_run(
        result, os.path.join(out_dir, "vanderpol_phase_portrait.png"))
    return out


def _trot_demo(out_dir: str, video: bool, train_seconds: float | None = None,
               closed_seconds: float = 8.0) -> dict:
    """The reservoir quadruped: teacher-forced trot, then the closed loop walks by itself
    on friction (the walking design's default training time)."""
    from origami_mj.robots.quadruped.robot import OrigamiQuadruped

    robot = OrigamiQuadruped(gait="trot")
    train_seconds = robot.train_seconds if train_seconds is None else train_seconds
    record = 3 if video else 0  # every 30 ms: a 33 fps video
    report, tr, cl = robot.experiment(train_seconds=train_seconds,
                                      closed_seconds=closed_seconds, record_every=record)
    keys = ("mse", "mse_phase_aligned", "displacement", "mean_speed", "body_length",
            "speed_body_lengths_per_s", "heading_change_deg", "phase_lags",
            "command_phase_lags", "phase_lags_expected", "anchored_fraction",
            "real_time_factor")
    out = {k: report[k] for k in keys}
    out.update(train_seconds=train_seconds, closed_seconds=closed_seconds)
    if video:
        from origami_mj.rendering.video import write_video

        path = os.path.join(out_dir, "quadruped_trot.mp4")
        write_video(path, robot.built, cl.qpos, fps=1.0 / (record * robot.sample_period),
                    width=480, height=360, elevation=-25.0)  # fitted, tracking camera
        out["video"] = path
    return out
