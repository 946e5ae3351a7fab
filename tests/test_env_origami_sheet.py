"""origami_mj/OrigamiSheet-v0: any crease pattern's crease groups as actions, on small
imported sheets written here (a flat 3 x 3 Miura crease pattern with the closed form's
fold angles, and a single degree-4 vertex)."""

import math
import pickle

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from helpers import miura_fold_document, needs_gl
from stable_baselines3.common import env_checker as sb3_checker

import origami_mj.envs  # noqa: F401
from origami_mj.patterns import from_fold, miura_ori

ID = "origami_mj/OrigamiSheet-v0"
THETA = math.radians(60.0)


def miura_document(n=3, m=3, theta=THETA):
    """The flat n x m Miura crease pattern folding to ``theta``, a plain FOLD document."""
    return miura_fold_document(n, m, theta, drop=("groups", "node_sets"))


def vertex_document(fold_deg=90.0):
    """A single degree-4 vertex of four right angles on a 4 cm square (unitless, scale
    0.02 m per unit): the creases along x are valleys to ``fold_deg``, those along y
    flat; the sheet folds rigidly in half about the x axis. Also a custom 0/1 edge
    field ``edges_test:drive`` marking the +x crease."""
    coords = [[0, 0], [1, 0], [0, 1], [-1, 0], [0, -1], [1, 1], [-1, 1], [-1, -1], [1, -1]]
    creases = [[0, 1], [0, 2], [0, 3], [0, 4]]
    border = [[1, 5], [5, 2], [2, 6], [6, 3], [3, 7], [7, 4], [4, 8], [8, 1]]
    faces = [[0, 1, 5, 2], [0, 2, 6, 3], [0, 3, 7, 4], [0, 4, 8, 1]]
    return {"frame_classes": ["creasePattern"], "frame_unit": "unit",
            "vertices_coords": coords, "edges_vertices": creases + border,
            "edges_assignment": ["V", "F", "V", "F"] + ["B"] * 8,
            "edges_foldAngle": [fold_deg, 0, fold_deg, 0] + [0] * 8,
            "edges_test:drive": [1, 0, 0, 0] + [0] * 8, "faces_vertices": faces}


def run(env, action, steps):
    """Hold ``action`` for ``steps`` steps from a seeded reset: the infos."""
    env.reset(seed=0)
    out = []
    for _ in range(steps):
        *_, terminated, truncated, info = env.step(action)
        assert not terminated
        out.append(info)
    return out


def test_the_target_signal_folds_the_miura_to_its_target_and_zero_leaves_it_flat():
    env = gym.make(ID, pattern=miura_document()).unwrapped
    assert env.robot.group_names == ["mountain", "valley"]
    obs, info = env.reset(seed=0)
    np.testing.assert_allclose(obs, math.pi, atol=1e-9)  # a flat sheet: every crease at pi
    start = info["crease_error_rms"]
    assert start > 1.0  # 60 deg of fold to go
    folded = run(env, env.target_action(), 120)  # 6 s
    err = [i["crease_error_rms"] for i in folded]
    assert err[-1] < 0.03 * start  # folded to within a few hundredths of a radian
    assert err[-1] < err[40] < err[5] < start  # toward the target all along
    assert folded[-1]["crease_error_max"] < 0.1
    # the folded sheet is the closed-form Miura: its creases at the FOLD file's angles
    np.testing.assert_allclose(env._obs()[env._scored], env._goal, atol=0.1)
    idle = run(env, np.zeros(2), 40)
    assert all(abs(i["crease_error_rms"] - start) < 1e-9 for i in idle)  # no push, no fold


def test_half_the_target_percent_folds_half_way():
    full = gym.make(ID, pattern=miura_document()).unwrapped
    half = gym.make(ID, pattern=miura_document(), target_percent=50.0).unwrapped
    np.testing.assert_allclose(half._goal - math.pi, 0.5 * (full._goal - math.pi), atol=1e-12)
    run(half, half.target_action(), 120)
    # half of each dihedral fold is not a rigid-folded Miura state (its folds are not
    # linear in one another), so the sheet settles between them: each crease about half
    # folded
    share = (half._obs()[half._scored] - math.pi) / (full._goal - math.pi)
    assert np.all((share > 0.4) & (share < 0.6)), share


def test_a_single_vertex_folds_in_half_about_its_valley_line():
    env = gym.make(ID, pattern=vertex_document(90.0), scale=0.02).unwrapped
    assert env.robot.group_names == ["valley", "flat"]
    np.testing.assert_array_equal(env.target_action()[1], 0.0)  # flat creases stay flat
    infos = run(env, env.target_action(), 300)  # 15 s: the error decays exponentially
    err = [i["crease_error_max"] for i in infos]
    assert err[-1] < 0.005 and err[-1] < 0.1 * err[100] < 0.1 * err[10]
    phi = env._obs()
    v = env.robot.pattern.groups["valley"]
    f = env.robot.pattern.groups["flat"]
    s = env.robot.sensors.tolist()
    # both valley creases on one line at the same angle (the fold is a rigid half-turn
    # of one half about x), the flat creases unfolded
    valley = phi[[s.index(h) for h in v]]
    assert abs(valley[0] - valley[1]) < 1e-3
    assert abs(valley[0] - (math.pi - math.radians(90.0))) < 0.005
    np.testing.assert_allclose(phi[[s.index(h) for h in f]], math.pi, atol=0.005)


def test_a_named_custom_group_is_the_only_action():
    env = gym.make(ID, pattern=vertex_document(), scale=0.02, groups=["drive"]).unwrapped
    assert env.action_space.shape == (1,)
    run(env, np.ones(1), 20)
    phi = env._obs()
    s = env.robot.sensors.tolist()
    drive = env.robot.pattern.groups["drive"]
    others = [i for i, h in enumerate(s) if h not in set(drive.tolist())]
    # only the driven crease's rest angle moved: it folds, the sheet bends it alone
    assert abs(phi[s.index(int(drive[0]))] - math.pi) > 0.1
    assert max(abs(phi[i] - math.pi) for i in others) < abs(phi[s.index(int(drive[0]))] - math.pi)


@pytest.mark.parametrize("task", ["fold", "crawl"])
def test_checkers_pass(task):
    env = gym.make(ID, pattern=miura_document(), task=task, max_episode_steps=20)
    check_env(env.unwrapped, skip_render_check=True)
    sb3_checker.check_env(env.unwrapped, warn=False)
    env.close()


def test_crawl_runs_on_the_ground_with_finite_rewards():
    env = gym.make(ID, pattern=miura_document(), task="crawl", max_episode_steps=40)
    obs, info = env.reset(seed=0)
    n_s = len(env.unwrapped.robot.sensors)
    assert obs.shape == (n_s + 4,) and obs[-1] == pytest.approx(1.0)  # upright
    assert info["com"][2] > 0  # lying on the ground, not in it
    rng = np.random.default_rng(0)
    rewards = []
    for _ in range(40):
        obs, r, terminated, truncated, info = env.step(rng.uniform(-2, 2, 2))
        rewards.append(r)
        assert np.all(np.isfinite(obs)) and not terminated
        assert info["reward_forward"] == pytest.approx(
            1000.0 * info["com_speed"], abs=1000.0 * info["com_speed"] + 1e-12)
    assert truncated and np.all(np.isfinite(rewards))
    # gravity and the ground: the sheet stays on it (its centre of mass near the ground)
    assert 0 < info["com"][2] < 0.02


@pytest.mark.parametrize("task", ["fold", "crawl"])
def test_vector_env_equals_single_envs(task):
    kw = dict(pattern=miura_document(), task=task, max_episode_steps=6)
    venv = gym.make_vec(ID, num_envs=2, vectorization_mode="vector_entry_point", **kw)
    singles = [gym.make(ID, **kw).unwrapped for _ in range(2)]
    ov, _ = venv.reset(seed=3)
    np.testing.assert_allclose(ov, [e.reset(seed=3 + i)[0] for i, e in enumerate(singles)],
                               atol=1e-12, rtol=0)
    acts = np.random.default_rng(4).uniform(-2, 2, (5, 2, 2))
    for a in acts:
        ov, rv, *_ = venv.step(a)
        for i, e in enumerate(singles):
            o, r, *_ = e.step(a[i])
            np.testing.assert_allclose(ov[i], o, atol=1e-9, rtol=0)
            assert abs(rv[i] - r) <= 1e-9
    assert np.abs(ov[:, :9] - math.pi).max() > 1e-3  # the worlds did fold
    venv.close()


def test_pickled_env_is_the_same_env():
    env = gym.make(ID, pattern=miura_document(), target_percent=80.0).unwrapped
    copy = pickle.loads(pickle.dumps(env))
    assert copy is not env and copy.task == "fold"
    a = env.target_action()
    np.testing.assert_array_equal(copy.target_action(), a)
    infos = [run(e, a, 10)[-1]["crease_error_rms"] for e in (env, copy)]
    assert infos[0] == infos[1]


def test_a_fold_path_and_a_pattern_make_the_same_env(tmp_path):
    import json

    path = tmp_path / "miura.fold"
    path.write_text(json.dumps(miura_document()))
    by_path = gym.make(ID, pattern=str(path)).unwrapped
    by_pattern = gym.make(ID, pattern=from_fold(miura_document())).unwrapped
    a, b = (run(e, np.ones(2), 5)[-1]["crease_error_rms"] for e in (by_path, by_pattern))
    assert a == b


@pytest.mark.parametrize("kwargs, named", [
    (dict(task="swim"), "task='swim'"),
    (dict(groups=["nope"]), "groups="),
    (dict(groups=["facet"]), "facet hinges"),
    (dict(groups=["mountain", "mountain"]), "twice"),
    (dict(groups="mountain"), "groups='mountain'"),
    (dict(target_percent=150.0), "target_percent=150"),
    (dict(fold_weight=4.0), "fold_weight=4"),
    (dict(task="crawl", travel_axis=2), "travel_axis=2"),
    (dict(travel_axis=1), "travel_axis=1 .*task='crawl' only"),
    (dict(task="crawl", fold_error_weight=2.0), "fold_error_weight=2.0 .*task='fold' only"),
    (dict(max_fold_rate=-1.0), "max_fold_rate=-1"),
    (dict(frequency=0.0), "frequency=0"),
    (dict(contact=False), "contact"),
    (dict(pattern=42), "pattern=int"),
    (dict(pattern={"edges_vertices": [[0, 1]]}), "vertices_coords"),
    (dict(scale=0.1, pattern=miura_ori(3, 3)), "scale=0.1"),
])
def test_bad_arguments_name_themselves(kwargs, named):
    kw = {"pattern": miura_document(), **kwargs}
    with pytest.raises(ValueError, match=named.replace("(", r"\(").replace("[", r"\[")):
        gym.make(ID, **kw)


@pytest.mark.parametrize("task", ["fold", "crawl"])
def test_each_task_is_its_own_env_class_and_pickles_as_it(task):
    import pickle

    from origami_mj.envs._ground_robot import GroundRobotEnv
    from origami_mj.envs.origami_sheet import OrigamiSheetEnv

    env = gym.make(ID, pattern=miura_document(), task=task).unwrapped
    assert type(env) is OrigamiSheetEnv.env_classes[task]
    assert isinstance(env, GroundRobotEnv) == (task == "crawl")
    copy = pickle.loads(pickle.dumps(env))
    assert type(copy) is type(env) and copy.task == task
    o1, _ = env.reset(seed=0)
    o2, _ = copy.reset(seed=0)
    np.testing.assert_array_equal(o1, o2)


def test_a_positional_argument_is_refused():
    from origami_mj.envs.origami_sheet import OrigamiSheetEnv

    with pytest.raises(ValueError, match="keyword"):
        OrigamiSheetEnv(miura_document())


@needs_gl
@pytest.mark.parametrize("task", ["fold", "crawl"])
def test_render_headless(task):
    env = gym.make(ID, pattern=miura_document(), task=task, render_mode="rgb_array",
                   width=96, height=64)
    env.reset(seed=0)
    env.step(env.unwrapped.target_action())
    frame = env.render()
    assert frame.shape == (64, 96, 3) and frame.dtype == np.uint8
    assert frame.std() > 1.0  # not a blank frame
    env.close()


def test_the_fold_action_puts_every_rest_angle_on_its_command():
    from origami_mj.robots.sheet import SheetRobot

    robot = SheetRobot(from_fold(miura_document()), ground=False, target_percent=70.0)
    z = robot.fold_action()
    for ch, zc in zip(robot.channels, z):
        f = ch.sign_array()
        assert np.all(np.abs(f) <= 1.0)
        rest = robot.rest_angles[ch.hinges] + robot.feedback_weights[0] * f * np.tanh(zc)
        np.testing.assert_allclose(rest, robot.command[ch.hinges], atol=1e-12)
    # the largest commanded fold takes the whole weight W
    assert max(np.abs(ch.sign_array()).max() for ch in robot.channels) == pytest.approx(1.0)


def test_a_generated_pattern_gets_its_groups_from_its_assignments():
    pattern = miura_ori(3, 3)  # no FOLD groups: mountain and valley from mv
    env = gym.make(ID, pattern=pattern).unwrapped
    assert env.robot.group_names == ["mountain", "valley"]
    mv = pattern.mv[env.robot.channels[0].hinges]
    assert np.all(mv > 0) and np.all(pattern.mv[env.robot.channels[1].hinges] < 0)
    # its reference state is its target: it starts there, and no push keeps it there
    info = run(env, np.zeros(2), 5)[-1]
    assert info["crease_error_rms"] < 1e-9


def test_same_seed_same_rollout_with_reset_noise():
    def rollout(seed):
        env = gym.make(ID, pattern=miura_document(), task="crawl", reset_noise_scale=1e-4)
        obs, _ = env.reset(seed=seed)
        env.action_space.seed(seed)
        out = [obs]
        for _ in range(5):
            obs, r, *_ = env.step(env.action_space.sample())
            out.append(np.r_[obs, r])
        return np.concatenate(out)

    assert np.array_equal(rollout(3), rollout(3))
    assert not np.array_equal(rollout(3), rollout(4))
