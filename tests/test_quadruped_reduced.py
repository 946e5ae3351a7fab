"""The reduced quadruped (a rigid body on four two-joint legs, MuJoCo-native): it walks on
friction and only on friction, it travels as the lattice does on the teacher-forced gaits,
and its env is the lattice env's task with the same spaces."""

import math
import pickle

import gymnasium as gym
import numpy as np
import pytest

import origami_mj.envs  # noqa: F401  (registers the ids)
from origami_mj.robots.quadruped.reduced_model import (REDUCED_PARAMS, ReducedParams,
                                                       reduced_quadruped_xml)
from origami_mj.robots.quadruped.reduced_robot import ReducedQuadruped, gait_outcome


def _teacher(gait="trot", seconds=5.0, **kw):
    r = ReducedQuadruped(gait, **kw)
    n = int(round(seconds / r.sample_period))
    run = r.run(n, r.targets(np.arange(n) * r.sample_period))
    return r, run


def test_the_model_has_no_plugin_and_only_native_elements():
    xml = reduced_quadruped_xml()
    assert "plugin" not in xml and "tendon" not in xml
    r = ReducedQuadruped()
    assert r.model.nplugin == 0
    assert r.model.nv == 6 + 8  # the free body and two joints per leg


def test_it_advances_in_the_trot():
    r, run = _teacher("trot", 5.0)
    out = gait_outcome(run.com, run.heading, r.sample_period)
    assert out["speed"] > 2e-3  # m/s along +x (the lattice: 4.8 mm/s)
    assert abs(out["heading_change_deg"]) < 10.0
    assert run.com[:, 2].min() > 0.02  # standing: the body never sinks


def test_frictionless_it_does_not_advance():
    # condim 1 on a flat floor: only vertical contact forces, so nothing moves the centre
    # of mass horizontally; the gait that walks at friction 0.4 goes nowhere
    # (measured: 2 um in 5 s, the constraint solver's residue, against 25 mm walked)
    r, run = _teacher("trot", 5.0, friction=0.0)
    _, walked = _teacher("trot", 5.0)
    walked_x = walked.com[-1, 0] - walked.com[0, 0]
    assert walked_x > 5e-3
    assert abs(run.com[-1, 0] - run.com[0, 0]) < 1e-3 * walked_x
    assert abs(run.com[-1, 1] - run.com[0, 1]) < 1e-3 * walked_x


def test_the_bound_goes_straight_by_mirror_symmetry():
    # left/right mirror symmetry of the model: lift_phase and the gait are symmetric, so
    # the bound (left and right legs in phase) goes straight, without turning
    r, run = _teacher("bound", 5.0)
    assert abs(run.com[-1, 1] - run.com[0, 1]) < 1e-6
    assert abs(math.degrees(run.heading[-1] - run.heading[0])) < 1e-3


def test_timestep_refinement_keeps_the_trot():
    r, a = _teacher("trot", 5.0, timestep=2e-3)
    _, b = _teacher("trot", 5.0, timestep=1e-3)
    da, db = a.com[-1, 0] - a.com[0, 0], b.com[-1, 0] - b.com[0, 0]
    assert da == pytest.approx(db, rel=0.1)


def test_bad_parameters_are_value_errors():
    with pytest.raises(ValueError, match="hip_kp"):
        reduced_quadruped_xml(ReducedParams(hip_kp=-1.0))
    with pytest.raises(ValueError, match="friction"):
        reduced_quadruped_xml(REDUCED_PARAMS, friction=-0.1)
    with pytest.raises(ValueError, match="timestep"):
        ReducedQuadruped(timestep=3e-3)  # does not divide the 10 ms sample
    with pytest.raises(ValueError, match="model"):
        gym.make("origami_mj/OrigamiQuadruped-v0", model="rigid")


def test_the_env_has_the_lattice_envs_spaces_and_walks_under_the_teacher():
    env = gym.make("origami_mj/OrigamiQuadruped-v0", model="reduced")
    u = env.unwrapped
    assert env.action_space.shape == (8,)
    assert env.observation_space.shape == (257,)  # 253 estimated creases, velocity, up
    obs, info = env.reset(seed=0)
    x0 = info["com"][0]
    for _ in range(100):  # 5 s
        obs, reward, term, trunc, info = env.step(u.teacher_action())
        assert not term and np.all(np.isfinite(obs))
    assert info["com"][0] - x0 > 5e-3
    copy = pickle.loads(pickle.dumps(u))
    assert copy.observation == "creases" and copy.observation_space == u.observation_space
    env.close()


@pytest.fixture(scope="module")
def lattice_trot():
    """The lattice's teacher-forced trot, 3 s from rest (~5 s of wall time)."""
    from origami_mj.robots.quadruped import OrigamiQuadruped

    lat = OrigamiQuadruped(gait="trot")
    n = int(round(3.0 / lat.sample_period))
    run, headings, _ = lat._tracked_run(n, targets=lat.targets(np.arange(n) * lat.sample_period))
    return lat, run, headings


def test_a_short_trot_travels_as_the_lattices_does(lattice_trot):
    # the bound on a 3 s trot (measured: +5.3 % and 1.2 deg; 20 s: +5.3 %, 1.5 deg)
    lat, run, headings = lattice_trot
    ref = gait_outcome(run.com, headings, lat.sample_period)
    r, red = _teacher("trot", 3.0)
    out = gait_outcome(red.com, red.heading, r.sample_period)
    assert ref["speed"] > 3e-3
    assert out["speed"] == pytest.approx(ref["speed"], rel=0.1)
    assert out["heading_change_deg"] == pytest.approx(ref["heading_change_deg"], abs=3.0)


def test_the_estimated_creases_follow_the_lattices(lattice_trot):
    # the fitted map on the reduced trot against the lattice's crease angles, sample by
    # sample after the first second: its error well below the creases' own swing
    from origami_mj.robots.quadruped.reduced_creases import CreaseMap, reduced_features

    lat, run, _ = lattice_trot
    r, red = _teacher("trot", 3.0)
    est = CreaseMap.load().predict(reduced_features(red.qpos, red.qvel, red.command))
    true = run.states - lat.rest_angles[lat.sensors]
    err = np.sqrt(np.mean((est[100:] - true[100:]) ** 2))
    swing = np.sqrt(np.mean((true[100:] - true[100:].mean(axis=0)) ** 2))
    assert swing > 0.1  # rad: the creases fold by ~0.2 rad RMS in the trot
    assert err < 0.25 * swing


@pytest.mark.slow
@pytest.mark.parametrize("gait", ["trot", "walk", "bound"])
def test_it_travels_as_the_lattice_does(gait):
    # the bound: 20 s teacher-forced on friction 0.4, speed within 10 % of the
    # lattice's, heading within 3 deg (the lattice measured here, ~30 s per gait)
    from origami_mj.robots.quadruped import OrigamiQuadruped

    lat = OrigamiQuadruped(gait=gait)
    n = int(round(20.0 / lat.sample_period))
    z = lat.targets(np.arange(n) * lat.sample_period)
    run, headings, _ = lat._tracked_run(n, targets=z)
    ref = gait_outcome(run.com, headings, lat.sample_period)
    r, red = _teacher(gait, 20.0)
    out = gait_outcome(red.com, red.heading, r.sample_period)
    assert out["speed"] == pytest.approx(ref["speed"], rel=0.1)
    assert out["heading_change_deg"] == pytest.approx(ref["heading_change_deg"], abs=3.0)


def test_the_reduced_model_vector_env_equals_its_single_envs():
    """The reduced env steps through the same native hooks as every env: N worlds on C
    threads give each single env's numbers (under the TimeLimit gym.make adds)."""
    n, steps = 2, 7
    kw = dict(model="reduced", max_episode_steps=5)
    venv = gym.make_vec("origami_mj/OrigamiQuadruped-v0", num_envs=n,
                        vectorization_mode="vector_entry_point", **kw)
    singles = [gym.make("origami_mj/OrigamiQuadruped-v0", **kw) for _ in range(n)]
    acts = np.random.default_rng(0).uniform(-2, 2, (steps, n, 8))
    ov, _ = venv.reset(seed=3)
    os_ = np.array([e.reset(seed=3 + i)[0] for i, e in enumerate(singles)])
    np.testing.assert_array_equal(ov, os_)
    need, truncations = [False] * n, 0
    for t in range(steps):
        ov, rv, tv, trv, info = venv.step(acts[t])
        truncations += int(trv.sum())
        for i, e in enumerate(singles):
            if need[i]:
                o, r, te, tr = e.reset()[0], 0.0, False, False
            else:
                o, r, te, tr, _ = e.step(acts[t, i])
            np.testing.assert_array_equal(ov[i], o)
            assert rv[i] == r and tv[i] == te and trv[i] == tr
            need[i] = te or tr
    assert truncations == n  # every world crossed its truncation
    venv.close()


def test_the_speed_flag_is_its_servos_fastest_foot_and_flags_a_push_only():
    from origami_mj.robots.quadruped.reduced_model import HIP_HEIGHT, foot_speed_limit

    env = gym.make("origami_mj/OrigamiQuadruped-v0", model="reduced")
    u = env.unwrapped
    rate = u.fold_limit.max_rate
    # leg 1 by hand: hip set-point rate x hip-to-foot length + knee set-point rate
    (a, b), (c, d) = REDUCED_PARAMS.swing_gain[0], REDUCED_PARAMS.lift_gain[0]
    leg1 = rate * ((abs(a) + abs(b)) * (HIP_HEIGHT - REDUCED_PARAMS.foot_radius)
                   + abs(c) + abs(d))
    assert u.speed_flag >= leg1 - 1e-12
    assert u.speed_flag == pytest.approx(foot_speed_limit(REDUCED_PARAMS, rate))
    assert u.speed_flag < 0.1 * rate * 0.143  # far below the lattice-span bound it replaces
    # saturated bang-bang commands walk well below it, every step
    env.reset(seed=0)
    for k in range(40):
        a = 2.0 * np.sign(np.sin(2 * np.pi * 3.4 * 0.05 * k + np.arange(8)))
        _, _, term, _, info = env.step(a)
        assert not info["unphysical_speed"] and info["com_speed"] < 0.5 * u.speed_flag
    # a body thrown at 0.5 m/s is flagged on its step
    env.reset(seed=0)
    u.data.qvel[0] = 0.5
    _, _, _, _, info = env.step(np.zeros(8))
    assert info["unphysical_speed"]
    with pytest.raises(ValueError, match="max_fold_rate"):
        foot_speed_limit(REDUCED_PARAMS, 0.0)
