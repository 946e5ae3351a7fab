"""Speed-aware evaluation, wall-clock cap and checkpoint resume for the ``train_ppo_*`` examples.

The envs' returns mix forward progress with a control cost, so a return alone does not say
whether the policy is faster than the designed gait. Every env here puts the step's forward
term in ``info["reward_forward"]`` (``forward_reward_weight`` times the forward speed, m/s)
and flags speeds no prototype could reach in ``info["unphysical_speed"]``; the evaluation
below turns them into a mean forward speed per episode (m/s) and a flag count.
"""

from __future__ import annotations

import glob
import json
import os
import re
import time

import numpy as np
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.evaluation import evaluate_policy
from stable_baselines3.common.vec_env import sync_envs_normalization

from origami_mj.atomic import atomic_write_text
from origami_mj.run_folder import (OUT_HINT, RunFolderError, finite_number, load_pickle,
                                   read_records, set_aside)


def episode_limit(env) -> int | None:
    """The single env's episode length in steps: the ``max_episode_steps`` of the
    ``TimeLimit`` that ``gym.make`` added (None: no limit)."""
    spec = env.spec
    return None if spec is None else spec.max_episode_steps


def horizon_steps(vec_env) -> int | None:
    """The episode length in steps of the worlds behind an SB3 VecEnv stack: the native
    vector env's ``max_episode_steps`` (:class:`SB3VecEnv`) or the first world's
    ``TimeLimit`` (``DummyVecEnv``); None if they have none."""
    base = vec_env.unwrapped
    native = getattr(base, "venv", None)
    if native is not None and hasattr(native, "max_episode_steps"):
        return native.max_episode_steps
    worlds = getattr(base, "envs", None)
    return episode_limit(worlds[0]) if worlds else None


def evaluate_speed(model, env, episodes: int, forward_reward_weight: float) -> dict:
    """Deterministic episodes of ``model`` on the 1-env VecEnv ``env``.

    Returns the mean and per-episode return, the per-episode mean forward speed (m/s:
    ``reward_forward / forward_reward_weight`` summed over the episode's steps and divided
    by the episode's full length (:func:`horizon_steps`), the displacement over the
    episode's duration: an episode that ends early, a fall, counts the rest at rest, so a
    dive is not a fast gait), how many steps had ``info["unphysical_speed"]`` set and how
    many episodes ended before their horizon (``ended_early``).
    """
    horizon = horizon_steps(env) or 0
    acc = {"forward": 0.0, "steps": 0, "flags": 0, "speeds": [], "early": 0}

    def on_step(locals_, _globals):
        info = locals_["info"]
        acc["forward"] += float(info.get("reward_forward", 0.0))
        acc["steps"] += 1
        acc["flags"] += int(bool(info.get("unphysical_speed", False)))
        if locals_["done"]:
            acc["early"] += int(acc["steps"] < horizon)
            acc["speeds"].append(acc["forward"] / forward_reward_weight
                                 / max(acc["steps"], horizon))
            acc["forward"], acc["steps"] = 0.0, 0

    returns, _ = evaluate_policy(model, env, n_eval_episodes=episodes, deterministic=True,
                                 return_episode_rewards=True, callback=on_step)
    return {"mean_reward": float(np.mean(returns)),
            "episode_returns": [float(r) for r in returns],
            "mean_speed": float(np.mean(acc["speeds"])),
            "episode_speeds": [float(s) for s in acc["speeds"]],
            "unphysical_steps": int(acc["flags"]), "ended_early": int(acc["early"])}


def _history_problem(row: dict):
    if not isinstance(row.get("timesteps"), int) or isinstance(row.get("timesteps"), bool):
        return "lacks an integer 'timesteps' field"
    if not finite_number(row.get("mean_reward")):
        return "lacks a finite 'mean_reward' field"
    return None


def read_history(path: str, max_timesteps: int | None = None, repair: bool = False) -> list[dict]:
    """The evaluations already in ``path`` (jsonl), those after ``max_timesteps`` dropped
    (they came after the checkpoint a resumed run starts from). A bad line is a
    :class:`~origami_mj.run_folder.RunFolderError` (``repair``: set aside)."""
    rows = read_records(path, _history_problem, key="timesteps", repair=repair)
    return [r for r in rows if max_timesteps is None or r["timesteps"] <= max_timesteps]


class SpeedEvalCallback(BaseCallback):
    """Every ``eval_freq`` calls (one call = n_envs env steps): copy the training
    normalisation to ``eval_env``, run :func:`evaluate_speed`, append the result to
    ``history`` and rewrite ``log_path`` (jsonl, atomically), and save the best model
    (by mean return) to ``best_model.zip`` beside it."""

    def __init__(self, eval_env, eval_freq: int, episodes: int, forward_reward_weight: float,
                 log_path: str, history: list[dict] | None = None, t0: float | None = None):
        super().__init__(verbose=0)
        self.eval_env, self.eval_freq, self.episodes = eval_env, eval_freq, episodes
        self.weight = forward_reward_weight
        self.log_path = log_path
        self.history = list(history or [])
        self.best = max((h["mean_reward"] for h in self.history), default=-np.inf)
        self.t0 = time.perf_counter() if t0 is None else t0

    def _on_step(self) -> bool:
        if self.n_calls % self.eval_freq:
            return True
        sync_envs_normalization(self.training_env, self.eval_env)
        row = {"timesteps": int(self.num_timesteps),
               "wall_seconds": time.perf_counter() - self.t0,
               **evaluate_speed(self.model, self.eval_env, self.episodes, self.weight)}
        self.history.append(row)
        atomic_write_text(self.log_path, "".join(json.dumps(h) + "\n" for h in self.history))
        if row["mean_reward"] > self.best:
            self.best = row["mean_reward"]
            self.model.save(os.path.join(os.path.dirname(self.log_path), "best_model"))
        return True


class WallClockLimit(BaseCallback):
    """Stop training (the script then evaluates, records and summarises as usual) once
    ``seconds`` of wall time have passed since ``t0``."""

    def __init__(self, seconds: float, t0: float):
        super().__init__(verbose=0)
        self.seconds, self.t0 = float(seconds), t0
        self.stopped = False

    def _on_step(self) -> bool:
        if time.perf_counter() - self.t0 > self.seconds:
            self.stopped = True
            return False
        return True


def checkpoint_problem(model_zip: str, norm_pkl: str):
    """What is wrong with a saved (model zip, VecNormalize pickle) pair: (file, problem),
    or None when both load."""
    import zipfile

    from stable_baselines3.common.vec_env import VecNormalize

    try:
        with zipfile.ZipFile(model_zip) as z:
            if z.testzip() is not None or "data" not in z.namelist():
                return model_zip, ("is not a whole SB3 model (truncated, or a zip of "
                                   "something else)")
    except (zipfile.BadZipFile, OSError, EOFError) as exc:
        return model_zip, f"is not a whole SB3 model (truncated or not a zip file: {exc})"
    try:
        load_pickle(norm_pkl, lambda o: None if isinstance(o, VecNormalize) else
                    f"holds a pickled {type(o).__name__}, not a VecNormalize", "")
    except RunFolderError as exc:
        return norm_pkl, exc.problem
    return None


def latest_checkpoint(folder: str, name: str, repair: bool = False):
    """(steps, model zip, VecNormalize pkl) of the newest complete checkpoint that
    ``CheckpointCallback(name_prefix=name, save_vecnormalize=True)`` wrote, or None.

    A newest checkpoint that does not load (truncated, garbage, another object) is a
    :class:`~origami_mj.run_folder.RunFolderError` naming the file; with ``repair`` its
    files are set aside (``*.rejected``) and the next newest is tried."""
    found = []
    for path in glob.glob(os.path.join(folder, f"{name}_*_steps.zip")):
        m = re.fullmatch(rf"{re.escape(name)}_(\d+)_steps\.zip", os.path.basename(path))
        norm = os.path.join(folder, f"{name}_vecnormalize_{m.group(1)}_steps.pkl") if m else ""
        if m and os.path.exists(norm):
            found.append((int(m.group(1)), path, norm))
    found.sort(reverse=True)
    for i, (steps, path, norm) in enumerate(found):
        bad = checkpoint_problem(path, norm)
        if bad is None:
            return steps, path, norm
        if not repair:
            older = next((c[0] for c in found[i + 1:] if checkpoint_problem(*c[1:]) is None),
                         None)
            hint = f"the newest good one, {older} steps" if older is not None else \
                "none is good: training starts over"
            raise RunFolderError(bad[0], bad[1], f"rerun with --repair to set it aside and "
                                 f"resume from {hint}, or {OUT_HINT}")
        set_aside(path)
        set_aside(norm)
    return None


def rollout_speed(env, act, seed: int, skip_steps: int = 0) -> dict:
    """One episode of ``act(k, obs) -> action`` (in the env's own action units) on the
    single env ``env``: its return, steps, mean forward speed (m/s) over the episode and,
    after the first ``skip_steps`` steps, ``steady_speed`` (the start-up transient left
    out: a policy that only extends once moves at first and then stands), and the steps
    ``info["unphysical_speed"]`` flagged. An episode that ends before the env's horizon
    (a fall) counts its remaining steps at zero speed (``terminated_by`` says why)."""
    u = env.unwrapped
    obs, _ = env.reset(seed=seed)
    total, fwd, flags, k = 0.0, [], 0, 0
    while True:
        obs, r, term, trunc, info = env.step(act(k, obs))
        total += float(r)
        fwd.append(float(info["reward_forward"]) / u.forward_reward_weight)
        flags += int(bool(info.get("unphysical_speed", False)))
        k += 1
        if term or trunc:
            break
    out = {"return": total, "steps": k, "unphysical_steps": flags}
    if term:
        out["terminated_by"] = info.get("terminated_by")
    fwd += [0.0] * max(0, (episode_limit(env) or k) - k)  # fallen: no further progress
    out["mean_speed"] = float(np.mean(fwd))
    if 0 < skip_steps < len(fwd):
        out["steady_speed"] = float(np.mean(fwd[skip_steps:]))
        out["steady_from_seconds"] = skip_steps * u.dt
    return out
