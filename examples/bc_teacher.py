"""Behaviour cloning of an env's teacher as PPO's starting policy (a curriculum).

:func:`clone_teacher` drives every world of the training ``VecNormalize`` env with
``env.teacher_action()`` (the designed gait's signals at the world's current time) for
``seconds`` of simulated time, which also warms the observation and reward statistics
on the gait's own states, then fits the PPO policy's action mean to the teacher's
(rescaled) actions and its value head to the normalised discounted returns, by least
squares on minibatches. The policy's ``log_std`` is left as the model was built
(``--log-std-init``): PPO then explores around the cloned gait.
"""

from __future__ import annotations

import time

import numpy as np


def _worlds(vec_env):
    """The single envs behind an SB3 wrapper stack over :class:`SB3VecEnv`."""
    return vec_env.unwrapped.venv.envs


def collect_teacher(train_env, seconds: float) -> dict:
    """Teacher-driven rollouts on every world of ``train_env`` (a training-mode
    ``VecNormalize``; its statistics update as it steps). Returns the raw observations
    (T, N, obs), the agent-space actions (T, N, act) in [-1, 1], the raw rewards and the
    episode ends (T, N), and the mean forward speed (m/s) over the rollouts."""
    worlds = _worlds(train_env)
    box = worlds[0].action_space
    steps = int(round(seconds / worlds[0].dt))
    train_env.reset()
    raw = train_env.get_original_obs()
    obs, acts, rews, dones, forward = [], [], [], [], []
    for _ in range(steps):
        a_box = np.array([w.teacher_action() for w in worlds])
        a = 2.0 * (a_box - box.low) / (box.high - box.low) - 1.0
        obs.append(raw)
        acts.append(a)
        _, _, done, infos = train_env.step(a)
        raw = train_env.get_original_obs()
        rews.append(train_env.get_original_reward())
        dones.append(done)
        forward.append([i.get("reward_forward", 0.0) for i in infos])
    weight = worlds[0].forward_reward_weight
    return {"obs": np.array(obs), "actions": np.array(acts), "rewards": np.array(rews),
            "dones": np.array(dones),
            "mean_speed": float(np.mean(forward) / weight)}


def discounted_returns(rewards: np.ndarray, dones: np.ndarray, gamma: float) -> np.ndarray:
    """(T, N) returns sum_k gamma^k r_{t+k} within each episode (0 after the last step:
    the value targets of the last steps before the data ends are short)."""
    out = np.zeros_like(rewards, dtype=float)
    g = np.zeros(rewards.shape[1])
    for t in range(len(rewards) - 1, -1, -1):
        g = rewards[t] + gamma * g * (1.0 - dones[t])
        out[t] = g
    return out


def clone_teacher(model, train_env, seconds: float, epochs: int = 200,
                  batch_size: int = 256, learning_rate: float = 1e-3, seed: int = 0) -> dict:
    """Fit ``model``'s policy mean and value to the teacher on ``train_env``; returns
    what was done (samples, seconds, final losses, the teacher's speed in these envs)."""
    import torch

    t0 = time.perf_counter()
    data = collect_teacher(train_env, seconds)
    t_collect = time.perf_counter() - t0
    T, N = data["rewards"].shape
    obs = train_env.normalize_obs(data["obs"].reshape(T * N, -1))
    act = data["actions"].reshape(T * N, -1)
    ret = discounted_returns(train_env.normalize_reward(data["rewards"]), data["dones"],
                             model.gamma).reshape(T * N)
    policy = model.policy
    policy.set_training_mode(True)
    params = [p for n, p in policy.named_parameters() if n != "log_std"]
    opt = torch.optim.Adam(params, lr=learning_rate)
    o = torch.as_tensor(obs, dtype=torch.float32)
    a = torch.as_tensor(act, dtype=torch.float32)
    g = torch.as_tensor(ret, dtype=torch.float32)
    rng = np.random.default_rng(seed)
    for _ in range(epochs):
        for idx in np.array_split(rng.permutation(len(o)), max(1, len(o) // batch_size)):
            dist = policy.get_distribution(o[idx])
            loss_pi = ((dist.distribution.mean - a[idx]) ** 2).mean()
            loss_v = ((policy.predict_values(o[idx]).flatten() - g[idx]) ** 2).mean()
            opt.zero_grad()
            (loss_pi + 0.5 * loss_v).backward()
            opt.step()
    policy.set_training_mode(False)
    with torch.no_grad():
        mean = policy.get_distribution(o).distribution.mean
        loss_pi = float(((mean - a) ** 2).mean())
        loss_v = float(((policy.predict_values(o).flatten() - g) ** 2).mean())
    return {"seconds_per_world": seconds, "samples": int(T * N),
            "teacher_mean_speed": data["mean_speed"], "action_mse": loss_pi,
            "value_mse": loss_v, "collect_seconds": t_collect,
            "wall_seconds": time.perf_counter() - t0}
