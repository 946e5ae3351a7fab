"""Native vector envs: N worlds on C threads equal N single envs (under gym.make's TimeLimit)."""

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.vector import AutoresetMode, VectorEnv

import origami_mj.envs  # noqa: F401
from origami_mj.envs import SB3VecEnv

# episodes a few steps long, so every run crosses at least one autoreset
SHORT = {
    "origami_mj/KreslingCrawler-v0": dict(max_episode_steps=10),
    "origami_mj/CompliantCrawler-v0": dict(max_episode_steps=10),
    "origami_mj/MiuraReservoir-v0": dict(rows=5, cols=5, max_episode_steps=10),
    "origami_mj/MiuraCrawler-v0": dict(max_episode_steps=4),
    "origami_mj/OrigamiQuadruped-v0": dict(max_episode_steps=4),
    "origami_mj/OrigamiManipulator-v0": dict(max_episode_steps=4),
    "origami_mj/OrigamiSheet-v0": dict(max_episode_steps=4),
}


def _singles_step(singles, need, actions):
    out = []
    for i, e in enumerate(singles):
        if need[i]:  # NEXT_STEP autoreset: this step resets and ignores the action
            o, info = e.reset()
            out.append((o, 0.0, False, False, info))
        else:
            o, r, te, tr, info = e.step(actions[i])
            out.append((o, r, te, tr, info))
        need[i] = out[-1][2] or out[-1][3]
    return out


@pytest.mark.parametrize("env_id", list(SHORT))
def test_vector_env_equals_single_envs_across_an_autoreset(env_id):
    n = 3
    kw = SHORT[env_id]
    venv = gym.make_vec(env_id, num_envs=n, vectorization_mode="vector_entry_point", **kw)
    assert isinstance(venv, VectorEnv) and venv.nthread >= 1
    assert venv.metadata["autoreset_mode"] == AutoresetMode.NEXT_STEP
    # the singles under the TimeLimit that gym.make adds: the vector env truncates alike
    singles = [gym.make(env_id, **kw) for _ in range(n)]
    sp = venv.single_action_space
    steps = kw["max_episode_steps"] + 3
    acts = np.random.default_rng(1).uniform(sp.low, sp.high, (steps, n, *sp.shape))
    ov, _ = venv.reset(seed=11)
    os_ = np.array([e.reset(seed=11 + i)[0] for i, e in enumerate(singles)])
    np.testing.assert_allclose(ov, os_, atol=1e-9, rtol=0)
    need, resets = [False] * n, 0
    moved = 0.0
    for t in range(steps):
        ov, rv, tv, trv, vinfo = venv.step(acts[t])
        for i, (o, r, te, tr, info) in enumerate(_singles_step(singles, need, acts[t])):
            np.testing.assert_allclose(ov[i], o, atol=1e-9, rtol=0)
            assert abs(rv[i] - r) <= 1e-9 and tv[i] == te and trv[i] == tr
            # every info entry of the single env, in Gymnasium's batched form
            for k, x in info.items():
                assert vinfo["_" + k][i], (k, i)
                if isinstance(x, str) or x is None:
                    assert vinfo[k][i] == x, k
                else:
                    np.testing.assert_allclose(np.asarray(vinfo[k][i], dtype=float),
                                               np.asarray(x, dtype=float), atol=1e-9,
                                               rtol=0, err_msg=k)
        resets += int(np.sum(tv | trv))
        moved = max(moved, float(np.abs(ov - os_).max()))
    assert resets >= n  # every world crossed an autoreset
    assert moved > 1e-6  # and the worlds did move
    venv.close()


def _trip_early(env):
    """Make this world's plugin watch trip at its first step (a bar strain bound no
    motion stays under): the world ends as diverged while the others go on."""
    m = env._world()[0]
    m.numeric("origami_max_strain").data[0] = 1e-12


@pytest.mark.parametrize("mode", [AutoresetMode.NEXT_STEP, AutoresetMode.SAME_STEP])
@pytest.mark.parametrize("env_id", ["origami_mj/MiuraReservoir-v0",
                                    "origami_mj/OrigamiManipulator-v0",
                                    "origami_mj/MiuraCrawler-v0",
                                    "origami_mj/OrigamiSheet-v0"])
def test_one_world_diverges_while_the_others_go_on_in_both_autoreset_modes(env_id, mode):
    """World 1 diverges at its first step (and again after each reset); worlds 0 and 2
    run on across their own truncation: every world equals its single env, the
    diverged world's info names the plugin's trip, and SAME_STEP returns each ended
    world's reset observation with its terminal one in ``final_obs``."""
    n = 3
    kw = SHORT[env_id]
    venv = gym.make_vec(env_id, num_envs=n, vectorization_mode="vector_entry_point",
                        autoreset_mode=mode, **kw)
    singles = [gym.make(env_id, **kw) for _ in range(n)]
    _trip_early(venv.envs[1])
    _trip_early(singles[1].unwrapped)
    sp = venv.single_action_space
    steps = kw["max_episode_steps"] + 2
    acts = np.random.default_rng(2).uniform(sp.low, sp.high, (steps, n, *sp.shape))
    venv.reset(seed=5)
    for i, e in enumerate(singles):
        e.reset(seed=5 + i)
    need = [False] * n
    diverged = truncations = 0
    for t in range(steps):
        ov, rv, tv, trv, info = venv.step(acts[t])
        for i, e in enumerate(singles):
            if need[i]:  # NEXT_STEP: this step resets world i
                o, r, te, tr = e.reset()[0], 0.0, False, False
            else:
                o, r, te, tr, si = e.step(acts[t, i])
                if te or tr:
                    if mode == AutoresetMode.SAME_STEP:
                        np.testing.assert_allclose(info["final_obs"][i], o, atol=1e-9,
                                                   rtol=0)
                        assert info["final_info"]["_reward_ctrl" if "reward_ctrl" in si
                                                  else "_reward_tracking"][i]
                        o = e.reset()[0]
                if te:
                    assert info["_diverged"][i] and info["diverged"][i] == si["diverged"]
                    assert "strain past max_strain" in si["diverged"]
            np.testing.assert_allclose(ov[i], o, atol=1e-9, rtol=0)
            assert abs(rv[i] - r) <= 1e-9 and tv[i] == te and trv[i] == tr
            need[i] = (te or tr) and mode == AutoresetMode.NEXT_STEP
        diverged += int(tv[1])
        truncations += int(trv[0]) + int(trv[2])
        assert not tv[0] and not tv[2]
    assert diverged >= 2 and truncations >= 2
    venv.close()


def test_vector_actions_are_checked():
    venv = gym.make_vec("origami_mj/KreslingCrawler-v0", num_envs=2,
                        vectorization_mode="vector_entry_point", max_episode_steps=10)
    venv.reset(seed=0)
    with pytest.raises(ValueError, match=r"actions\[1\].*NaN"):
        venv.step(np.array([[0.05], [np.nan]]))
    with pytest.raises(ValueError, match="shape"):
        venv.step(np.zeros((3, 1)))
    venv.close()


def test_same_step_autoreset_reports_the_final_observation():
    venv = gym.make_vec("origami_mj/KreslingCrawler-v0", num_envs=2,
                        vectorization_mode="vector_entry_point", max_episode_steps=5,
                        autoreset_mode=AutoresetMode.SAME_STEP)
    obs0, _ = venv.reset(seed=0)
    for _ in range(5):
        obs, r, te, tr, info = venv.step(np.full((2, 1), 0.05))
    assert np.all(tr) and "final_obs" in info
    np.testing.assert_array_equal(obs, obs0)  # reset observation returned at once
    assert not np.array_equal(np.stack(info["final_obs"]), obs0)
    venv.close()


def test_sb3_adapter_runs_ppo_for_a_few_steps():
    pytest.importorskip("stable_baselines3")
    from stable_baselines3 import PPO

    venv = SB3VecEnv("origami_mj/KreslingCrawler-v0", num_envs=2, seed=0,
                     max_episode_steps=10)
    obs = venv.reset()
    assert obs.shape == (2, 6)
    model = PPO("MlpPolicy", venv, n_steps=8, batch_size=8, n_epochs=1, seed=0, verbose=0)
    model.learn(total_timesteps=32)
    venv.close()
