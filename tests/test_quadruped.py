"""The reservoir-driven arc-Miura quadruped (Section 5.6.2) on the ground: short runs.

The 'text' design (one feedback group per leg, the appendix material) is checked for the
phase patterns of Eqs. 5.21-5.23; the 'walking' design (two groups per leg in quadrature,
paper-light under Earth's gravity) for travel on friction."""

import mujoco
import numpy as np
import pytest

from origami_mj.robots.quadruped.robot import (
    DESIGNS,
    GAITS,
    OrigamiQuadruped,
    expected_lags,
    gait_signals,
    lift_signals,
)


# every test here runs a long closed loop or training: the slow tier
pytestmark = pytest.mark.slow


def _wrapped(a, b):
    return np.abs(np.angle(np.exp(1j * (np.asarray(a) - np.asarray(b)))))


@pytest.fixture(scope="module")
def trot():
    # the text's design on the slippery floor its earlier numbers were measured on
    robot = OrigamiQuadruped(gait="trot", design="text", friction=0.05, seed=0)
    report, tr, cl = robot.experiment(train_seconds=120.0, closed_seconds=10.0)
    return robot, report, tr, cl


def test_gait_signals_are_eqs_5_21_to_5_23():
    t = np.array([0.0, 0.25])
    walk = gait_signals("walk", t)
    # our legs FL, FR, RL, RR carry the text's x_1, x_3, x_2, x_4 (TEXT_LEG_ORDER):
    # x_1 = sin(0), x_3 = sin(pi), x_2 = sin(3pi/2), x_4 = sin(pi/2)
    assert np.allclose(walk[0], [0, 0, -1, 1])
    assert np.allclose(gait_signals("trot", t)[1], [1, -1, -1, 1])   # diagonal pairs
    assert np.allclose(gait_signals("bound", t)[1], [1, 1, -1, -1])  # front pair, rear pair
    # the lateral-sequence walk: FL, RL, FR, RR a quarter cycle apart
    assert np.allclose(_wrapped(expected_lags("walk"), [np.pi, np.pi / 2, 1.5 * np.pi]), 0)


def test_trained_trot_keeps_the_phase_order(trot):
    robot, report, tr, cl = trot
    exp = report["phase_lags_expected"]
    # the closed loop's leg signals and the legs' creases both keep Eq. 5.22's pattern
    assert np.all(_wrapped(report["command_phase_lags"], exp) < 0.05)
    assert np.all(_wrapped(report["phase_lags"], exp) < 0.2), report["phase_lags"]
    assert report["mse"] < 0.05
    # every leg really moves, as far in closed loop as under teacher forcing
    amp_cl = np.ptp(robot.leg_folds(cl.states), axis=0)
    amp_tf = np.ptp(robot.leg_folds(tr.states[-len(cl.states):]), axis=0)
    assert np.all(amp_cl > 0.05) and np.all(np.abs(amp_cl / amp_tf - 1) < 0.1), (amp_cl, amp_tf)


def test_body_moves_and_nodes_stay_above_ground(trot):
    robot, report, tr, cl = trot
    # the body creeps forward (slowly: ~0.1 mm/s) and rocks with the gait
    assert report["displacement"] > 3e-4, report["displacement"]
    assert np.ptp(cl.com[:, 2]) > 5e-6
    # soft contact: the 0.5 mm vertex spheres sink < 0.1 mm under the stepping feet
    assert min(tr.min_height.min(), cl.min_height.min()) > 0.8 * robot.scene.node_radius
    # it stands: the legs carry the body through the gait (an over-driven leg buckles
    # and the robot sinks onto the ground, see ``leg_creases``)
    assert cl.com[:, 2].min() > 0.85 * tr.com[0, 2], (cl.com[:, 2].min(), tr.com[0, 2])
    assert report["anchored_fraction"] == 0.0  # the default robot stands on friction alone


def test_feet_impact_is_stable_and_converges_with_the_step():
    """The body thrown onto its feet at 5 cm/s (gaits move at mm/s): finite, no warnings,
    no tunnelling, kinetic energy dissipated, and the same motion at half the step."""
    def drop(dt):
        robot = OrigamiQuadruped(gait="trot", design="text", timestep=dt, sample_period=0.01,
                                 anchors=False)
        d, m = robot.data, robot.model
        adr = robot.built.node_qpos_address()
        zadr = adr[:, 2][adr[:, 2] >= 0]
        d.qpos[zadr] += 0.001  # 1 mm above the ground
        d.qvel[zadr] = -0.05
        mujoco.mj_forward(m, d)
        ke0 = 0.5 * robot._masses.sum() * 0.05 ** 2
        rec = robot.run(40, targets=np.zeros((40, 4)))  # 0.4 s: fall, impact, rebound
        assert not any(d.warning[w].number for w in range(len(d.warning)))
        v = robot.sim.node_velocities()
        ke = 0.5 * float(robot._masses @ (v ** 2).sum(axis=1))
        return rec, ke0, ke

    (coarse, ke0, ke), (fine, _, _) = drop(0.002), drop(0.001)
    assert np.all(np.isfinite(coarse.com))
    # soft contact: the 0.5 mm feet sink < 0.3 mm at impact, their centres never pass
    assert coarse.min_height.min() > 0.2 * 5e-4
    assert ke < 0.5 * ke0  # contact and lattice damping dissipate the impact
    assert np.max(np.abs(coarse.com - fine.com)) < 1e-4  # the impact is resolved


@pytest.mark.parametrize("kwargs, name", [
    ({"gait": "gallop"}, "gait"), ({"frequency": -1.0}, "frequency"),
    ({"frequency": float("nan")}, "frequency"), ({"stance_sign": 0.5}, "stance_sign"),
    ({"design": "fast"}, "design"), ({"friction": -0.1}, "friction"),
    ({"friction": float("inf")}, "friction"), ({"lift_weight": 0.0}, "lift_weight"),
    ({"lift_phase": float("nan")}, "lift_phase"),
    ({"design": "text", "lift_weight": 0.5}, "lift_weight"),
    ({"feedback_weights": "cap"}, "cap"), ({"feedback_weights": [1.0, 2.0]}, "feedback_weights"),
    ({"preset": "slow"}, "preset"), ({"leg_creases": "knee"}, "leg_creases"),
])
def test_bad_input(kwargs, name):
    with pytest.raises(ValueError, match=name):
        OrigamiQuadruped(**kwargs)


def test_every_gait_is_defined():
    assert set(GAITS) == {"walk", "trot", "bound"}


def test_gait_switch_by_readout_weights():
    """Trot, then the walk's readout swapped in mid-run: the legs take up the walk's
    phase pattern at full amplitude (the growing teacher signals make both limit cycles
    attract from the other's states)."""
    robot = OrigamiQuadruped(gait="trot", design="text", friction=0.05, seed=0)
    report, tr, cl = robot.experiment(train_seconds=120.0, closed_seconds=22.0,
                                      switch_to="walk")
    sw = report["switched_to"]
    # the fed-back signals take up Eq. 5.21's pattern exactly; the legs' creases trail
    # them by leg-dependent amounts (front and rear legs differ: measured 0.31 and 0.29
    # rad for the two legs a quarter cycle from leg 1)
    assert np.all(_wrapped(sw["command_phase_lags"], sw["phase_lags_expected"]) < 0.05), sw
    assert np.all(_wrapped(sw["phase_lags"], sw["phase_lags_expected"]) < 0.4), sw
    assert np.all(np.asarray(sw["amplitude"]) > 1.8)  # the walk's +-1 signals, not a small cycle
    assert sw["mse_phase_aligned"] < 0.01


def test_lift_signals_shift_the_swing_signals_front_and_back():
    t = np.linspace(0.0, 2.0, 201)
    swing = gait_signals("trot", t, 1.5)
    lift = lift_signals("trot", t, 1.5, 0.25 * np.pi)
    w = 2 * np.pi * 1.5
    # a front leg's lift trails its swing by lift_phase, a rear leg's leads it
    assert np.allclose(lift[:, 0], np.sin(w * t - 0.25 * np.pi))
    assert np.allclose(lift[:, 3], np.sin(w * t + 0.25 * np.pi))
    assert np.allclose(swing, gait_signals("trot", t, 1.5))
    robot = OrigamiQuadruped(gait="walk", preset="fast")
    assert robot.n_channels == 8 and robot.targets(t).shape == (len(t), 8)
    assert np.allclose(robot.targets(t)[:, 4:], lift_signals("walk", t, 1.5, robot.lift_phase))


def _teacher_forced(robot, seconds):
    robot.reset()
    n = int(round(seconds / robot.sample_period))
    run, headings, body = robot._tracked_run(n, targets=robot.targets(np.arange(n) * robot.sample_period))
    return run, headings, body


def test_walking_trot_advances_on_friction_and_not_on_a_frictionless_floor():
    """Teacher-forced trot, 3 s: on friction 0.4 the body walks forward, upright and
    straight; on friction 0 no horizontal force reaches it and its centre of mass stays."""
    robot = OrigamiQuadruped(gait="trot", preset="fast")
    run, headings, body = _teacher_forced(robot, 3.0)
    dx = run.com[-1, 0] - run.com[0, 0]
    assert dx > 0.05 * robot.body_length * 3.0, dx  # > 0.05 body lengths/s from rest
    assert body.min() > 0.5e-3  # the body never nears the ground
    assert np.degrees(np.abs(headings - headings[0]).max()) < 10.0
    assert abs(run.com[-1, 1] - run.com[0, 1]) < 0.2 * dx
    free = OrigamiQuadruped(gait="trot", preset="fast", friction=0.0)
    run0, _, body0 = _teacher_forced(free, 3.0)
    # momentum: no friction, no horizontal external force (the lattice forces are internal)
    assert np.abs(run0.com[:, :2] - run0.com[0, :2]).max() < 1e-6
    # (and with nothing to hold the feet, they splay and the body sinks: friction is
    # what keeps this robot standing as well as what moves it)
    assert body0.min() < body.min()


def test_walking_lift_phase_sets_the_direction():
    """The lift group a quarter cycle after the swing (lift_phase +pi/2) lifts each foot
    while it swings forward; a quarter cycle before (-pi/2), while it pushes back: the
    robot walks the other way."""
    dx = []
    for phase in (0.5 * np.pi, -0.5 * np.pi):
        robot = OrigamiQuadruped(gait="trot", preset="fast", lift_phase=phase)
        run = _teacher_forced(robot, 3.0)[0]
        k = len(run.com) // 3  # after the first second from rest
        dx.append(run.com[-1, 0] - run.com[k, 0])
    assert dx[0] > 2e-3 and dx[1] < -2e-3, dx


@pytest.fixture(scope="module")
def walking_trot():
    robot = OrigamiQuadruped(gait="trot", seed=0, preset="fast")
    report, tr, cl = robot.experiment(closed_seconds=8.0, window_seconds=4.0)
    return robot, report, tr, cl


def test_walking_closed_loop_walks_in_the_trot(walking_trot):
    robot, report, tr, cl = walking_trot
    assert report["design"] == "walking" and report["train_seconds"] == DESIGNS["walking"]["train_seconds"]
    assert report["mse_phase_aligned"] < 0.01, report["mse_phase_aligned"]
    assert np.all(_wrapped(report["command_phase_lags"], report["phase_lags_expected"]) < 0.05)
    assert np.all(_wrapped(report["phase_lags"], report["phase_lags_expected"]) < 0.3)
    assert report["speed_body_lengths_per_s"] >= 0.1, report["speed_body_lengths_per_s"]
    assert abs(report["heading_change_deg"]) < 10.0
    assert not report["body_touched_ground"] and report["body_min_height"] > 0.5e-3
    assert report["anchored_fraction"] == 0.0
    assert report["body_length"] == pytest.approx(np.ptp(robot.pattern.nodes[:, 0]))


def test_windows_cover_the_closed_loop(walking_trot):
    robot, report, tr, cl = walking_trot
    w = report["mse_windows"]
    assert len(w) == 2 and w[0]["start"] == 0.0 and w[-1]["stop"] == pytest.approx(8.0)
    for win in w:
        assert win["mse_phase_aligned"] <= win["mse"] + 1e-12
        assert len(win["lag_errors"]) == 3
    # no window more than twice the first: the loop holds
    assert max(x["mse_phase_aligned"] for x in w) <= 2 * w[0]["mse_phase_aligned"] + 1e-4


def test_heading_is_the_yaw_of_the_travel_direction():
    robot = OrigamiQuadruped(design="text")
    x = robot.sim.node_positions()
    assert robot.heading(x) == pytest.approx(0.0, abs=1e-12)
    for yaw in (0.3, -1.0, 2.5):  # counter-clockwise (left) positive
        c, s = np.cos(yaw), np.sin(yaw)
        rot = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        assert robot.heading(x @ rot.T + [0.01, -0.02, 0.0]) == pytest.approx(yaw, abs=1e-12)
    assert robot.body_height(x) > 1e-3  # standing: the body well above its feet
