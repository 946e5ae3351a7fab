"""The origami manipulator (issue 17): a hanging Miura strip whose reservoir moves its tip."""

import math

import numpy as np
import pytest

from origami_mj.robots.manipulator.robot import (SIGNAL_NOISE, TRAIN_NOISE, OrigamiManipulator,
                                           slice_run, manipulator_pattern,
                                           phase_aligned_path_error)


@pytest.fixture(scope="module")
def designed():
    robot = OrigamiManipulator()
    robot.design("circle")
    return robot


def test_pattern_hangs_from_its_clamped_edge():
    p = manipulator_pattern()
    top = p.nodes[p.node_sets["bottom_edge"], 2]
    tip = p.node_sets["top_edge"][-1]
    # the clamped edge is the top, the tip corner hangs ~57 mm below it
    assert p.nodes[:, 2].max() == pytest.approx(top.max())
    assert p.nodes[tip, 2] == pytest.approx(p.nodes[:, 2].min(), abs=1e-2)
    assert top.min() - p.nodes[tip, 2] > 0.05
    # a proper rotation of the sheet: fold angles are the Miura sheet's
    from origami_mj.patterns.miura import miura_ori
    assert np.allclose(p.fold_angles(), miura_ori(3, 9, a=0.011, b=0.010).fold_angles())


def test_base_does_not_move_and_tip_site_follows_its_node():
    robot = OrigamiManipulator()
    x0 = robot.sim.node_positions()[robot.base_nodes].copy()
    t = np.arange(300) * robot.sample_period
    z = np.column_stack([np.sin(2 * math.pi * t), np.cos(2 * math.pi * t), -np.sin(math.pi * t)])
    rec = robot.run(300, targets=z)
    assert np.array_equal(robot.sim.node_positions()[robot.base_nodes], x0)
    # the tip moved (millimetres) while the base stayed
    assert np.ptp(rec.extra["tip"], axis=0).max() > 1e-3
    import mujoco
    mujoco.mj_forward(robot.model, robot.data)
    assert np.allclose(robot.data.site_xpos[robot.model.site("tip").id], robot.tip_position())


@pytest.mark.slow
def test_workspace_contains_the_target_path(designed):
    """Teacher forcing with the designed signals puts the tip on the 4 mm circle."""
    d = designed.teacher
    assert d["design_relative_error"] < 0.02
    # the plane's basis is orthonormal and the signals stay inside the groups' range
    assert np.allclose(d["plane"] @ d["plane"].T, np.eye(3), atol=1e-12)
    t = np.arange(200) * designed.sample_period
    assert np.abs(designed.teacher_signals(t)).max() < 2.5


@pytest.mark.slow
def test_short_closed_loop_tracks_the_circle():
    robot = OrigamiManipulator()
    rep, tr, cl, rc = robot.experiment("circle", train_seconds=40.0, washout=10.0,
                                       closed_seconds=10.0, from_rest=False)
    assert rep["train_relative_error"] < 0.02
    # loose: the short run's closed loop stays near the path (the full run: docs/lab-log.md)
    assert rep["relative_error"] < 0.1
    # the tip really circles: it sweeps about the path's size in the plane
    q = (cl.extra["tip"] - robot.teacher["center"]) @ robot.teacher["plane"][:2].T
    assert np.ptp(q, axis=0) == pytest.approx([0.004, 0.004], rel=0.2)
    assert rep["path_size"] == pytest.approx(0.004)


def test_phase_aligned_path_error_finds_the_shift():
    t = np.arange(300) * 0.01
    ref = np.column_stack([np.cos(2 * math.pi * t), np.sin(2 * math.pi * t), 0 * t])
    tip = ref[17:17 + 200] + [0.0, 0.0, 0.01]
    rms, s = phase_aligned_path_error(tip, ref, 100)
    assert s == 17 and rms == pytest.approx(0.01)


def test_bad_names_and_sizes_are_clear_errors(designed):
    with pytest.raises(ValueError, match="trajectory='square'"):
        designed.experiment("square")
    with pytest.raises(ValueError, match="grouping"):
        OrigamiManipulator(grouping="diagonal")
    with pytest.raises(ValueError, match="outside the workspace"):
        designed.design("circle", size=0.05)
    with pytest.raises(ValueError, match="size=-0.001"):
        designed.design("figure8", size=-0.001)


def test_env_reward_is_the_tip_distance():
    import gymnasium as gym
    from gymnasium.utils.env_checker import check_env

    import origami_mj.envs  # noqa: F401

    env = gym.make("origami_mj/OrigamiManipulator-v0", max_episode_steps=20)
    check_env(env.unwrapped, skip_render_check=True)
    obs, _ = env.reset(seed=0)
    for _ in range(20):  # 1 s with the signals at zero: the tip settles towards rest
        obs, reward, term, trunc, info = env.step(np.zeros(3))
    assert not term
    assert reward == pytest.approx(-1000.0 * info["distance"])
    assert info["distance"] == pytest.approx(np.linalg.norm(obs[-3:]))
    # the default target is 2 mm from the tip's rest: the resting tip is about that far
    assert info["distance"] == pytest.approx(0.002, abs=5e-4)
    with pytest.raises(ValueError, match="task='grab'"):
        gym.make("origami_mj/OrigamiManipulator-v0", task="grab")


def test_cli_json_keys(capsys):
    import json

    from origami_mj.cli import main

    assert main(["robot", "manipulator", "--trajectory", "circle", "--train-seconds", "30",
                 "--seconds", "4", "--rest-seconds", "4", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    for key in ("tip_rms_error", "path_size", "relative_error", "recovered", "mse",
                "wall_seconds"):
        assert key in out
    assert out["path_size"] == 0.004 and isinstance(out["recovered"], bool)
    assert out["relative_error"] == pytest.approx(out["tip_rms_error"] / out["path_size"])
    # 4 s from rest is far too short to recover (the circle takes ~20-30 s)
    assert out["recovered"] is False
    with pytest.raises(SystemExit):
        main(["robot", "manipulator", "--trajectory", "square", "--json"])
    # the switch trains each path with its own noise: a single --signal-noise is refused
    assert main(["robot", "manipulator", "--switch-path", "figure8", "--signal-noise",
                 "0.01"]) == 2
    assert "--signal-noise=0.01" in capsys.readouterr().err


def test_signal_noise_drives_the_physics_and_the_readout_fits_the_clean_signals(designed):
    """Noise in the physics (issue 17's figure-eight fix): the groups are driven with
    low-passed noise on the teacher signals, the states feel it, the fit is to the clean."""
    start = designed.sim.get_state()
    clean = designed.train(designed.teacher_signals, seconds=20.0, washout=5.0, noise=0.0)
    designed.sim.set_state(start)
    noisy = designed.train(designed.teacher_signals, seconds=20.0, washout=5.0, noise=0.0,
                           signal_noise=0.05, signal_noise_seconds=0.5)
    z = noisy.extra["clean_targets"]
    assert np.allclose(z, clean.targets)
    e = noisy.targets - z
    assert np.sqrt(np.mean(e ** 2)) == pytest.approx(0.05, rel=0.3)
    # low-passed at 0.5 s: correlated over 10 ms, mostly gone after 2 s
    r = [np.mean(e[:-k] * e[k:]) / np.mean(e * e) for k in (1, 200)]
    assert r[0] > 0.95 and abs(r[1]) < 0.3
    # the strip felt the noise: its crease angles left the clean-forced ones
    assert np.abs(noisy.states - clean.states).max() > 1e-3
    # and the readout was fitted to the clean signals, not to what drove the strip
    nw = noisy.extra["washout_samples"]
    assert np.mean((noisy.readout[nw:] - z[nw:]) ** 2) < np.mean(
        (noisy.readout[nw:] - noisy.targets[nw:]) ** 2)
    with pytest.raises(ValueError, match="signal_noise=-0.1"):
        designed.train(designed.teacher_signals, seconds=2.0, washout=1.0, signal_noise=-0.1)


@pytest.mark.slow
def test_figure_eight_from_total_rest_needs_noise_in_the_physics():
    """Trained with noise in the physics the loop started from total rest locks into the
    figure-eight; trained without it (the same design) it stays on another orbit."""
    robot = OrigamiManipulator(seed=0)
    robot.design("figure8")
    start = robot.sim.get_state()
    err = {}
    for sn in (0.0, SIGNAL_NOISE["figure8"]):
        robot.sim.set_state(start)
        robot.train(robot.teacher_signals, signal_noise=sn, noise=TRAIN_NOISE["figure8"])
        robot.reset()
        rc = robot.closed_loop(90.0)
        err[sn] = robot.path_error(rc, skip=80.0)["relative_error"]
    assert err[SIGNAL_NOISE["figure8"]] < 0.05
    assert err[0.0] > 0.2


@pytest.mark.slow
def test_switch_by_the_readout_input_moves_the_tip_to_the_figure_eight():
    robot = OrigamiManipulator(seed=0)
    rep, cl = robot.switch_experiment("circle", "figure8", part_seconds=30.0,
                                      after_seconds=90.0, switch_settle_seconds=60.0)
    assert rep["switch_input"] == "readout" and rep["cue_seconds"] == 0.0
    assert rep["first_relative_error"] < 0.05
    # 60-90 s after the switch the tip is on the figure-eight (it settles in ~50 s)
    assert rep["second_relative_error"] < 0.05
    assert rep["second_windows"][0] > 2 * rep["second_windows"][-1]
    # the input changed the orbit: before the switch the tip was far from the figure-eight
    n = int(round(30.0 / robot.sample_period))
    robot.teacher = cl.extra["designs"]["figure8"]
    before = robot.path_error(slice_run(cl, n // 2, n))["relative_error"]
    assert before > 0.2
