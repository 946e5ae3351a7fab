"""record() of the envs with each built-in policy, SB3's env checker, the training smokes."""

import json
import os
import subprocess
import sys

import numpy as np
import pytest
from helpers import needs_gl

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RESERVOIR = "origami_mj/MiuraReservoir-v0"
CRAWLER = "origami_mj/KreslingCrawler-v0"
SMALL = {RESERVOIR: dict(rows=5, cols=5, max_episode_steps=5),
         CRAWLER: dict(max_episode_steps=10)}




def _read_frames(path):
    import imageio.v2 as imageio

    with imageio.get_reader(path) as reader:
        return [f for f in reader]


@needs_gl
@pytest.mark.parametrize("env_id", [RESERVOIR, CRAWLER])
@pytest.mark.parametrize("policy", ["random", "zero", "mid", "teacher"])
def test_record_writes_frames_of_the_requested_size(tmp_path, env_id, policy):
    from origami_mj.rendering.record import record

    path = str(tmp_path / "v.mp4")
    if policy == "teacher" and env_id == CRAWLER:
        with pytest.raises(ValueError, match="target"):
            record(env_id, policy, path, steps=3, width=96, height=64, **SMALL[env_id])
        return
    out = record(env_id, policy, path, steps=12, width=96, height=64, **SMALL[env_id])
    frames = _read_frames(path)
    assert out["path"] == path and out["steps"] == 12
    assert len(frames) == out["frames"] >= 2
    assert all(f.shape == (64, 96, 3) for f in frames)
    assert out["frame_shape"] == [64, 96, 3]
    assert np.isfinite(out["total_reward"])
    assert out["episodes"] >= 2  # the short episode ended and was reset within 12 steps
    if policy == "teacher":
        assert out["total_reward"] == pytest.approx(0.0, abs=1e-20)


@needs_gl
def test_record_is_seeded_and_takes_env_objects_and_callables(tmp_path):
    import gymnasium as gym

    from origami_mj.rendering.record import record

    a = record(CRAWLER, "random", str(tmp_path / "a.mp4"), steps=5, seed=3,
               width=64, height=48, **SMALL[CRAWLER])
    b = record(CRAWLER, "random", str(tmp_path / "b.mp4"), steps=5, seed=3,
               width=64, height=48, **SMALL[CRAWLER])
    assert a["total_reward"] == b["total_reward"]
    env = gym.make("origami_mj.envs:" + CRAWLER, render_mode="rgb_array", width=64,
                   height=48, max_episode_steps=25)
    dt = env.unwrapped.dt
    out = record(env, lambda obs: np.array([0.05]), str(tmp_path / "c.mp4"), seconds=2.5 * dt)
    assert out["steps"] == 3 and out["episodes"] == 1 and out["policy"] == "<lambda>"
    env.close()
    with pytest.raises(ValueError, match="render_mode"):
        record(gym.make("origami_mj.envs:" + CRAWLER), "mid", str(tmp_path / "d.mp4"), steps=1)
    with pytest.raises(ValueError, match="policy"):
        record(CRAWLER, "juggle", str(tmp_path / "e.mp4"), steps=1)


@needs_gl
def test_record_cli_writes_the_video_and_json(tmp_path):
    out = tmp_path / "x.mp4"
    p = subprocess.run([sys.executable, "-m", "origami_mj.cli", "record", CRAWLER,
                        "--policy", "random", "--steps", "6", "--out", str(out), "--seed", "2",
                        "--width", "64", "--height", "48", "-k", "max_episode_steps=25",
                        "--json"], capture_output=True, text=True, timeout=120, cwd=ROOT)
    assert p.returncode == 0, p.stderr
    summary = json.loads(p.stdout)
    assert summary["steps"] == 6 and summary["frames"] >= 2
    assert summary["frame_shape"] == [48, 64, 3]
    assert os.path.getsize(out) > 0


@pytest.mark.parametrize("env_id", [RESERVOIR, CRAWLER])
def test_sb3_check_env_passes(env_id):
    pytest.importorskip("stable_baselines3")
    import gymnasium as gym
    from stable_baselines3.common.env_checker import check_env

    env = gym.make("origami_mj.envs:" + env_id, **SMALL[env_id])
    check_env(env.unwrapped, warn=False)
    env.close()


def _smoke(script, tmp_path, timeout=300):
    p = subprocess.run([sys.executable, os.path.join(ROOT, "examples", script), "--smoke",
                        "--json", "--out", str(tmp_path / "out")],
                       capture_output=True, text=True, timeout=timeout, cwd=ROOT)
    assert p.returncode == 0, p.stdout[-2000:] + p.stderr[-4000:]
    return json.loads(p.stdout)


def test_train_reservoir_env_smoke(tmp_path):
    s = _smoke("train_reservoir_env.py", tmp_path)
    assert s["n_closed_loop"] > 0 and np.isfinite(s["closed_loop_mse_combined"])
    assert max(s["mse_train"]) < 0.05  # teacher-forced fit is good even on the 5x5 sheet


@needs_gl
@pytest.mark.slow
def test_train_ppo_kresling_crawler_smoke(tmp_path):
    pytest.importorskip("stable_baselines3")
    s = _smoke("train_ppo_kresling_crawler.py", tmp_path)
    assert s["total_timesteps"] >= 128 and np.isfinite(s["final_eval_mean_reward"])
    assert s["checkpoints"] and s["eval_history"]["timesteps"]
    assert os.path.exists(s["model"]) and s["video"]["frames"] > 1


@needs_gl
@pytest.mark.slow
def test_train_ppo_quadruped_smoke(tmp_path):
    pytest.importorskip("stable_baselines3")
    s = _smoke("train_ppo_quadruped.py", tmp_path)
    assert s["env"].endswith("OrigamiQuadruped-v0") and s["total_timesteps"] >= 128
    assert os.path.exists(s["curve"]) and s["video"]["frames"] > 1


@needs_gl
@pytest.mark.slow
def test_train_ppo_miura_crawler_smoke(tmp_path):
    pytest.importorskip("stable_baselines3")
    s = _smoke("train_ppo_miura_crawler.py", tmp_path)
    assert s["env"].endswith("MiuraCrawler-v0") and s["total_timesteps"] >= 128
    assert s["vector_env"].startswith("native") and np.isfinite(s["final_eval_mean_reward"])


@pytest.mark.slow
def test_train_ppo_quadruped_reduced_smoke_trains(tmp_path):
    # the reduced quadruped through the native vector env, as every env
    pytest.importorskip("stable_baselines3")
    kw = {"model": "reduced", "phase_observation": True}
    p = subprocess.run([sys.executable, os.path.join(ROOT, "examples", "train_ppo_quadruped.py"),
                        "--smoke", "--json", "--no-video", "--out", str(tmp_path / "out"),
                        "--env-kwargs", json.dumps(kw)],
                       capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert p.returncode == 0, p.stdout[-2000:] + p.stderr[-4000:]
    s = json.loads(p.stdout)
    assert s["vector_env"].startswith("native") and s["env_kwargs"] == kw
    assert s["total_timesteps"] >= 128 and s["eval_history"]["timesteps"]
    assert np.isfinite(s["final_eval_mean_reward"]) and s["final_eval_unphysical_steps"] == 0
    assert s["designed_gait"]["mean_speed"] > 2e-3  # the teacher walks the reduced model
    with open(tmp_path / "out" / "summary.json") as f:
        assert json.load(f)["total_timesteps"] == s["total_timesteps"]
    from stable_baselines3 import PPO

    model = PPO.load(str(tmp_path / "out" / "ppo_quadruped.zip"), device="cpu")
    assert model.observation_space.shape == (259,)  # the lattice env's layout + the clock


@pytest.mark.slow
def test_init_from_starts_from_another_runs_policy_and_statistics(tmp_path):
    """--init-from: a run starts from another run's final policy and observation
    statistics (here the reduced quadruped's, as when a policy learned on the fast model is
    fine-tuned on the lattice); a run whose shapes differ is refused in one line."""
    pytest.importorskip("stable_baselines3")
    import pickle

    from stable_baselines3 import PPO

    script = os.path.join(ROOT, "examples", "train_ppo_quadruped.py")
    kw = json.dumps({"model": "reduced", "phase_observation": True})
    small = ["--n-envs", "2", "--n-steps", "32", "--batch-size", "32", "--episode-seconds", "1",
             "--eval-freq", "64", "--eval-episodes", "1", "--checkpoint-freq", "64",
             "--no-video", "--json", "--env-kwargs", kw]
    src, dst = tmp_path / "src", tmp_path / "dst"
    for out, extra in ((src, ["--total-timesteps", "128"]),
                       (dst, ["--total-timesteps", "0", "--init-from", str(src), "--seed", "1"])):
        p = subprocess.run([sys.executable, script, *small, *extra, "--out", str(out)],
                           capture_output=True, text=True, timeout=300, cwd=ROOT)
        assert p.returncode == 0, p.stdout[-2000:] + p.stderr[-4000:]
    assert json.loads(p.stdout)["initialised_from"] == str(src)
    a = PPO.load(str(src / "ppo_quadruped.zip"), device="cpu").policy.state_dict()
    b = PPO.load(str(dst / "ppo_quadruped.zip"), device="cpu").policy.state_dict()
    assert a.keys() == b.keys() and all((a[k] == b[k]).all() for k in a)
    with open(src / "vecnormalize.pkl", "rb") as f, open(dst / "vecnormalize.pkl", "rb") as g:
        ra, rb = pickle.load(f).obs_rms, pickle.load(g).obs_rms
    assert np.array_equal(ra.mean, rb.mean) and np.array_equal(ra.var, rb.var)
    # the Miura crawler's observation is not the quadruped's: refused, naming the shapes
    p = subprocess.run([sys.executable, os.path.join(ROOT, "examples", "train_ppo_miura_crawler.py"),
                        "--smoke", "--no-video", "--init-from", str(src),
                        "--out", str(tmp_path / "bad")],
                       capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert p.returncode == 2 and "--init-from" in p.stderr and "shape" in p.stderr, p.stderr
