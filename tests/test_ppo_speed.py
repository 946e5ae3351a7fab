"""The PPO examples' speed evaluation and checkpoint resume (examples/ppo_speed.py)."""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "examples"))
ENV = "origami_mj/KreslingCrawler-v0"


# every test here runs a long closed loop or training: the slow tier
pytestmark = pytest.mark.slow


class _Sweep:
    """A policy object with SB3's predict(): the action sweeps [-1, 1] with the step."""

    def __init__(self):
        self.k = 0

    def predict(self, obs, state=None, episode_start=None, deterministic=True):
        self.k += 1
        return np.array([[np.sin(0.3 * self.k)]], dtype=np.float32), None


def test_evaluated_speed_is_the_head_displacement_over_the_episode():
    pytest.importorskip("stable_baselines3")
    import gymnasium as gym
    from gymnasium.wrappers import RescaleAction
    from ppo_speed import evaluate_speed
    from stable_baselines3.common.vec_env import VecMonitor

    from origami_mj.envs import SB3VecEnv

    kw = {"max_episode_steps": 25}
    venv = VecMonitor(SB3VecEnv(ENV, 1, seed=3, rescale_action=True, nthread=0, **kw))
    res = evaluate_speed(_Sweep(), venv, 1, forward_reward_weight=1.0)
    venv.close()

    env = RescaleAction(gym.make("origami_mj.envs:" + ENV, **kw), -1.0, 1.0)
    _, info = env.reset(seed=3)
    x0, k, policy = info["head_x"], 0, _Sweep()
    while True:
        _, _, term, trunc, info = env.step(policy.predict(None)[0][0])
        k += 1
        if term or trunc:
            break
    speed = (info["head_x"] - x0) / (k * env.unwrapped.dt)
    env.close()
    assert abs(speed) > 1e-4  # the sweep moves the head, so the check can fail
    assert res["mean_speed"] == pytest.approx(speed, rel=1e-6, abs=1e-9)
    assert res["unphysical_steps"] == 0 and len(res["episode_returns"]) == 1


def _train(out, steps, *extra):
    cmd = [sys.executable, os.path.join(ROOT, "examples", "train_ppo_kresling_crawler.py"),
           "--json", "--no-video", "--out", str(out), "--n-envs", "2", "--n-steps", "32",
           "--batch-size", "32", "--episode-seconds", "0.4", "--eval-freq", "64",
           "--eval-episodes", "1", "--checkpoint-freq", "64", "--total-timesteps", str(steps),
           *extra]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert p.returncode == 0, p.stdout[-2000:] + p.stderr[-4000:]
    return json.loads(p.stdout)


def test_resume_continues_from_the_newest_checkpoint(tmp_path):
    pytest.importorskip("stable_baselines3")
    first = _train(tmp_path, 128)
    second = _train(tmp_path, 256, "--resume")
    assert first["resumed_from_timesteps"] is None
    assert second["resumed_from_timesteps"] == 128
    assert second["total_timesteps"] == 256
    # the first run's evaluations are kept, the resumed run's follow them
    assert second["eval_history"]["timesteps"] == [64, 128, 192, 256]
    assert second["eval_history"]["mean_reward"][:2] == first["eval_history"]["mean_reward"]


def test_learning_curves_driver_records_a_run_once(tmp_path):
    pytest.importorskip("stable_baselines3")
    cmd = [sys.executable, os.path.join(ROOT, "benchmarks", "learning_curves.py"), "--smoke",
           "--envs", "kresling", "--seeds", "0", "--no-video", "--runs", str(tmp_path / "runs"),
           "--results", str(tmp_path / "res"), "--json"]
    for _ in range(2):  # the second call finds the run in results.jsonl and only reports
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=300, cwd=ROOT)
        assert p.returncode == 0, p.stdout[-2000:] + p.stderr[-4000:]
    rows = (tmp_path / "res" / "results.jsonl").read_text().splitlines()
    assert len(rows) == 1 and json.loads(rows[0])["status"] == "ok"
    t = json.loads(p.stdout)["kresling"]
    assert t["seeds"][0]["timesteps"] >= 128 and np.isfinite(t["final_speed_mean"])
    assert (tmp_path / "res" / "kresling.png").stat().st_size > 0


def test_resume_refuses_a_damaged_model_and_repair_falls_back_to_a_good_checkpoint(tmp_path):
    pytest.importorskip("stable_baselines3")
    _train(tmp_path, 128)
    for bad in (tmp_path / "ppo_crawler.zip",
                tmp_path / "checkpoints" / "ppo_crawler_128_steps.zip"):
        bad.write_bytes(bad.read_bytes()[:100])  # truncated
    cmd = [sys.executable, os.path.join(ROOT, "examples", "train_ppo_kresling_crawler.py"),
           "--out", str(tmp_path), "--resume", "--n-envs", "2", "--n-steps", "32",
           "--batch-size", "32", "--episode-seconds", "0.4", "--eval-freq", "64",
           "--eval-episodes", "1", "--checkpoint-freq", "64", "--total-timesteps", "192"]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert p.returncode == 2 and p.stderr.count("\n") == 1, p.stderr[-3000:]
    assert "ppo_crawler_128_steps.zip: is not a whole SB3 model" in p.stderr
    assert "--repair" in p.stderr and "64 steps" in p.stderr
    resumed = _train(tmp_path, 192, "--resume", "--repair")
    assert resumed["resumed_from_timesteps"] == 64 and resumed["total_timesteps"] == 192
    assert (tmp_path / "ppo_crawler.zip.rejected").exists()


def test_the_evaluation_horizon_is_the_time_limit_of_either_vector_env():
    # an episode that ends early counts the rest of the horizon at zero speed, so the
    # horizon must be found behind the native vector env and behind a DummyVecEnv
    pytest.importorskip("stable_baselines3")
    import gymnasium as gym
    from gymnasium.wrappers import RescaleAction
    from ppo_speed import evaluate_speed, horizon_steps
    from stable_baselines3.common.vec_env import DummyVecEnv, VecMonitor, VecNormalize

    from origami_mj.envs import SB3VecEnv

    native = VecNormalize(VecMonitor(SB3VecEnv(ENV, 1, nthread=0, max_episode_steps=7)))
    assert horizon_steps(native) == 7
    native.close()
    quad = "origami_mj.envs:origami_mj/OrigamiQuadruped-v0"
    # fall_tilt 1e-6 rad: the reduced quadruped "falls" on its first step
    dummy = VecMonitor(DummyVecEnv([lambda: RescaleAction(gym.make(
        quad, model="reduced", fall_tilt=1e-6, max_episode_steps=20), -1.0, 1.0)]))
    assert horizon_steps(VecNormalize(dummy)) == 20

    class Teacher:  # the gait's signals, on the [-1, 1] scale
        def predict(self, obs, state=None, episode_start=None, deterministic=True):
            u = dummy.venv.envs[0].unwrapped
            return np.array([u.teacher_action() / u.action_space.high]), None

    res = evaluate_speed(Teacher(), dummy, 1, forward_reward_weight=1000.0)
    dummy.close()
    assert res["ended_early"] == 1
    env = gym.make(quad, model="reduced", fall_tilt=1e-6)
    env.reset()
    _, _, term, _, info = env.step(env.unwrapped.teacher_action())
    assert term and info["terminated_by"] == "fell"
    assert res["mean_speed"] == pytest.approx(info["reward_forward"] / 1000.0 / 20, rel=1e-9)
