"""The reservoir-driven Miura crawler (Section 5.6.1) on the ground: short runs."""

import math

import numpy as np
import pytest

from origami_mj.robots.miura_crawler.pattern import anchor_creases, miura_crawler
from origami_mj.robots.miura_crawler.robot import MiuraCrawler
from origami_mj.robots.reservoir_robot import phase_lags


@pytest.fixture(scope="module")
def trained():
    """A crawler trained for 40 s (15 s washout) and run 10 s in closed loop."""
    robot = MiuraCrawler(seed=0)
    report, tr, cl = robot.experiment(train_seconds=40.0, closed_seconds=10.0)
    return robot, report, tr, cl


def _grip_intervals(anchored):
    """(anchor, start, stop) sample intervals during which an anchor grips."""
    out = []
    for a in range(anchored.shape[1]):
        col = np.r_[False, anchored[:, a], False].astype(int)
        d = np.diff(col)
        for s, e in zip(np.flatnonzero(d == 1), np.flatnonzero(d == -1)):
            out.append((a, s, e))
    return out


def test_pattern_layout():
    p = miura_crawler()
    assert p.summary()["nodes"] == 63  # two 3 x 9 strips and the 9-vertex ridge
    assert len(p.node_sets["left_strip"]) == len(p.node_sets["right_strip"]) == 27
    phi = p.fold_angles()
    for s in range(4):  # each segment's top creases fold alike
        seg = phi[p.groups[f"segment{s}"]]
        assert len(seg) == 4 and np.ptp(seg) < 1e-12
    nodes, creases = anchor_creases(p)
    assert len(nodes) == 18  # strip vertices of the three interior bottom rows
    assert np.allclose(p.nodes[nodes, 2], p.nodes[:, 2].min())  # they are on the ground


@pytest.mark.slow
def test_anchored_vertices_do_not_slide(trained):
    robot, report, tr, cl = trained
    intervals = _grip_intervals(tr.anchored)
    assert len(intervals) > 50  # the anchors switch, over and over
    slide = max(np.linalg.norm(tr.anchor_pos[s:e, a] - tr.anchor_pos[s, a], axis=1).max()
                for a, s, e in intervals)
    # the body moves ~1 mm/s; a gripping vertex stays within microns of where it gripped
    assert slide < 1e-5, slide
    # and free vertices do move: the anchors are not simply always on
    assert 0.1 < tr.anchored.mean() < 0.9


def test_vertices_never_pass_through_the_ground(trained):
    robot, report, tr, cl = trained
    r = robot.scene.node_radius
    assert min(tr.min_height.min(), cl.min_height.min()) > 0.9 * r


def test_closed_loop_generates_the_wave_and_crawls_forward(trained):
    robot, report, tr, cl = trained
    # the text's closed-loop MSE 3.9e-4: the limit cycle's shape (phase aligned) is
    # within it, and the phase has not drifted far (the plain MSE)
    assert report["mse_phase_aligned"] < 3.9e-4
    assert report["mse"] < 1e-3
    assert report["displacement"] > 5e-3  # > 5 mm forward in 10 s of closed loop
    # the commands to the four groups keep the pi/2 ladder: the peristaltic wave
    assert np.allclose(np.angle(np.exp(1j * (np.array(report["command_phase_lags"]) -
                                             report["phase_lags_expected"]))), 0, atol=0.05)
    # the creases follow in the same order (coupling shifts them, by < 0.5 rad)
    err = np.angle(np.exp(1j * (np.array(report["phase_lags"]) - report["phase_lags_expected"])))
    assert np.all(np.abs(err) < 0.5), err


def test_without_anchors_or_friction_the_centre_of_mass_stays():
    """No horizontal external force, no net motion: the gait needs the anchors' grip."""
    free = MiuraCrawler(anchors=False, friction=0.0, seed=0)
    rec = free.run(1500, targets=free.targets(np.arange(1500) * free.sample_period))
    gripping = MiuraCrawler(anchors=True, seed=0)
    rec2 = gripping.run(1500, targets=gripping.targets(np.arange(1500) * gripping.sample_period))
    dy_free = rec.com[-1, 1] - rec.com[0, 1]
    dy_grip = rec2.com[-1, 1] - rec2.com[0, 1]
    assert dy_grip > 0.01  # > 10 mm in 15 s with anchors
    assert abs(dy_free) < 0.02 * dy_grip, (dy_free, dy_grip)


def test_phase_lags_measure_a_known_delay():
    dt, f = 0.01, 0.5
    t = np.arange(2000) * dt
    x = np.column_stack([np.sin(2 * math.pi * f * t), np.sin(2 * math.pi * f * t - 0.7),
                         np.sin(2 * math.pi * f * t + 2.0)])
    assert np.allclose(phase_lags(x, dt, f), [0.0, 0.7, -2.0], atol=1e-6)


@pytest.mark.parametrize("kwargs, name", [
    ({"frequency": 0.0}, "frequency"), ({"ridge_stiffness": -1.0}, "ridge_stiffness"),
    ({"rows": 8}, "rows"), ({"rows": 7}, "rows"), ({"material": "steel"}, "material"),
    ({"grip_at": -0.1, "release_at": 0.0}, "release_at"),
    ({"amplitude": 0.0}, "amplitude"), ({"amplitude": float("nan")}, "amplitude"),
])
def test_bad_input(kwargs, name):
    with pytest.raises(ValueError, match=name):
        MiuraCrawler(**kwargs)


def test_presets_set_the_timestep():
    from origami_mj.robots.reservoir_robot import ROBOT_PRESETS

    for name, dt in ROBOT_PRESETS.items():
        assert MiuraCrawler(preset=name).model.opt.timestep == dt
    with pytest.raises(ValueError, match="preset"):
        MiuraCrawler(preset="ludicrous")


def _teacher_forced_heading(turn, seconds=20.0, **kwargs):
    """Heading change (deg) and CoM travel (m) of a teacher-forced crawler with ``turn``."""
    robot = MiuraCrawler(seed=0, preset="fast", **kwargs)
    robot.turn = turn
    n = int(round(seconds / robot.sample_period))
    rec = robot.run(n, targets=robot.targets(np.arange(n) * robot.sample_period),
                    record_every=10)
    per = int(round(1.0 / (robot.frequency * robot.sample_period * 10)))
    yaw = robot.body_yaw(rec.qpos)
    return math.degrees(yaw[-per:].mean() - yaw[:per].mean()), rec.com[-1] - rec.com[0]


@pytest.mark.slow
def test_the_turn_input_turns_left_and_right():
    """The inner half's reversed wave and early anchors: the body yaws towards it
    (counter-clockwise for a left input) at >= 30 deg/min (measured ~33 in these 20 s),
    while the straight gait keeps its heading."""
    from origami_mj.robots.miura_crawler.robot import TURN_INPUTS

    left, _ = _teacher_forced_heading(TURN_INPUTS["left"])
    right, _ = _teacher_forced_heading(TURN_INPUTS["right"])
    straight, travel = _teacher_forced_heading(0.0)
    assert left > 10.0 and right < -10.0, (left, right)  # 30 deg/min = 10 deg in 20 s
    assert abs(straight) < 0.1 * min(left, -right), (straight, left, right)
    assert travel[1] > 0.01  # and it crawls: > 10 mm along +y in 20 s


def test_the_anchor_lead_is_what_lifts_the_turn_rate():
    """The same reversed inner wave with the inner anchors on the outer half's timing
    turns far less: the early anchors do most of the turning (~11 of ~34 deg, 20 s)."""
    with_lead, _ = _teacher_forced_heading(1.0)
    without, _ = _teacher_forced_heading(1.0, turn_anchor_lead=0.0)
    assert with_lead > 2.0 * abs(without), (with_lead, without)


def test_the_anchor_lead_advances_only_the_inner_anchors():
    """The switching signal of the inner (left, for a left turn) anchors is the fold
    advanced by the lead: cos(a) e + sin(a) de/dt / omega; the outer ones are untouched."""
    robot = MiuraCrawler(preset="fast")
    na = len(robot.anchors.nodes)
    e0, e1 = np.full(na, 0.01), np.full(na, 0.02)
    robot.turn = 1.0
    robot.anchor_switch_signal(e0)
    got = robot.anchor_switch_signal(e1)
    w = 2.0 * math.pi * robot.frequency
    a = robot.turn_anchor_lead
    led = math.cos(a) * 0.02 + math.sin(a) * (0.01 / robot.sample_period) / w
    left = robot._anchor_left
    assert left.sum() == na // 2
    assert np.allclose(got[left], led) and np.allclose(got[~left], 0.02)
    robot.turn = 0.0
    assert np.allclose(robot.anchor_switch_signal(e0), e0)
    with pytest.raises(ValueError, match="turn_anchor_lead"):
        MiuraCrawler(turn_anchor_lead=4.0)


def test_unanchored_frictionless_crawler_goes_nowhere_even_when_turning():
    _, travel = _teacher_forced_heading(0.5, seconds=10.0, anchors=False, friction=0.0)
    _, gripping = _teacher_forced_heading(0.5, seconds=10.0)
    assert np.hypot(*gripping[:2]) > 3e-3
    assert np.hypot(*travel[:2]) < 0.05 * np.hypot(*gripping[:2]), (travel, gripping)


def test_turn_and_friction_are_validated():
    robot = MiuraCrawler(preset="fast")
    for bad in (1.5, -2.0, float("nan")):
        with pytest.raises(ValueError, match="turn"):
            robot.turn = bad
    for bad in (-0.1, float("inf")):
        with pytest.raises(ValueError, match="friction"):
            MiuraCrawler(friction=bad)
    with pytest.raises(ValueError, match="closed_seconds"):
        robot.experiment(train_seconds=20.0, closed_seconds=float("nan"))


def test_straight_actuators_reproduce_the_shared_signal():
    """Without a turn input both halves get the same command: sign_s z_c(s) per segment."""
    robot = MiuraCrawler(preset="fast")
    u = robot.actuator_controls(np.array([0.3, -0.7]))
    assert np.allclose(u, [0.3, 0.3, -0.7, -0.7, -0.3, -0.3, 0.7, 0.7])
    robot.turn = 0.5  # the left (inner) half gets the mix of the signals and their reverse
    u = robot.actuator_controls(np.array([0.3, -0.7]))
    assert np.allclose(u[1::2], [0.3, -0.7, -0.3, 0.7]) and np.allclose(u[0::2], [-0.2] * 2 + [0.2] * 2)
