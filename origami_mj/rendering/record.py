"""Record an mp4 of any origami_mj (or other Gymnasium) environment driven by a policy.

    from origami_mj.rendering.record import record
    record("origami_mj/KreslingCrawler-v0", "random", "out/crawler.mp4", seconds=8)
    record(env, lambda obs: model.predict(obs, deterministic=True)[0], "out/ppo.mp4")

    origami-mj record origami_mj/KreslingCrawler-v0 --policy random --steps 200 --out out/x.mp4

The env renders with ``render_mode="rgb_array"`` (headless EGL, see
:mod:`origami_mj.rendering.video`). Built-in policies:

| name | action |
|---|---|
| ``'random'`` | ``env.action_space.sample()``, the space seeded with ``seed`` |
| ``'zero'``, ``'mid'`` | the middle of the action box, ``(low + high) / 2`` |
| ``'teacher'`` | ``info["target"]`` (teacher forcing, e.g. ``MiuraReservoir-v0``) |

Any callable ``obs -> action`` works too, and so does an object with a Stable-Baselines3
style ``predict(obs, deterministic=True)`` method.

One env step is one simulated ``dt`` (``env.unwrapped.dt`` or ``sample_period``); frames
are taken every ``stride`` steps so that the video plays in real time at about ``fps``
(default: the env's ``metadata["render_fps"]``). When an episode ends before ``steps`` are
done, the env is reset and recording goes on; with neither ``steps`` nor ``seconds`` one
episode is recorded.
"""

from __future__ import annotations

import math
import os
import time
from collections.abc import Callable
from typing import Any

import numpy as np

from origami_mj.atomic import prepare_output

from .video import RenderError, mp4_writer

POLICIES = ("random", "zero", "mid", "teacher")


#: the most env steps one recording takes (at 25 frames/s and one frame a step, 11 hours)
MAX_RECORD_STEPS = 1_000_000


def _env_dt(env) -> float | None:
    u = env.unwrapped
    for name in ("dt", "sample_period"):
        v = getattr(u, name, None)
        if isinstance(v, (int, float)) and v > 0:
            return float(v)
    return None


def resolve_env_id(env_id: str) -> str:
    """``'KreslingCrawler-v0'`` or ``'origami_mj/KreslingCrawler-v0'`` -> a registered id."""
    import gymnasium as gym

    import origami_mj.envs  # noqa: F401  (registers the environments)

    if ":" in env_id or env_id in gym.registry:
        return env_id
    if f"origami_mj/{env_id}" in gym.registry:
        return f"origami_mj/{env_id}"
    known = sorted(k for k in gym.registry if k.startswith("origami_mj/"))
    raise ValueError(f"env {env_id!r} is not registered: origami_mj's are {known}")


def _make_policy(policy, env, seed: int) -> tuple[Callable[[Any, dict], Any], str]:
    space = env.action_space
    if isinstance(policy, str):
        name = policy.lower()
        if name == "random":
            space.seed(seed)
            return (lambda obs, info: space.sample()), name
        if name in ("zero", "mid"):
            if not hasattr(space, "low"):
                raise ValueError(f"policy={policy!r} needs a Box action space, got {space}")
            mid = ((np.asarray(space.low, dtype=np.float64) +
                    np.asarray(space.high, dtype=np.float64)) / 2).astype(space.dtype)
            return (lambda obs, info: mid.copy()), name
        if name == "teacher":
            def teacher(obs, info):
                if "target" not in info:
                    raise ValueError("policy='teacher' needs info['target'], which this env "
                                     f"({env.unwrapped.__class__.__name__}) does not give")
                return np.asarray(info["target"], dtype=space.dtype)
            return teacher, name
        raise ValueError(f"policy={policy!r} is invalid: must be a callable or one of {POLICIES}")
    if hasattr(policy, "predict") and not callable(policy):
        return (lambda obs, info: policy.predict(obs, deterministic=True)[0]), \
            type(policy).__name__
    if callable(policy):
        return (lambda obs, info: policy(obs)), getattr(policy, "__name__", "callable")
    raise ValueError(f"policy={policy!r} is invalid: must be a callable or one of {POLICIES}")


def record(env_or_id, policy, path: str, steps: int | None = None,
           seconds: float | None = None, fps: float | None = None, seed: int = 0,
           **env_kwargs) -> dict:
    """Run ``policy`` in the env and write the rendered frames to an H.264 mp4 at ``path``.

    Args:
        env_or_id: a Gymnasium env made with ``render_mode="rgb_array"`` (left open), or an
            env id (``'origami_mj/KreslingCrawler-v0'``, short ``'KreslingCrawler-v0'``),
            made here with ``render_mode="rgb_array"`` and ``env_kwargs`` (e.g. ``width``,
            ``height``, ``max_episode_steps``) and closed afterwards.
        policy: a callable obs -> action, an object with ``predict(obs, deterministic=True)``
            (Stable-Baselines3), or 'random', 'zero', 'mid', 'teacher' (module docstring).
        steps: env steps to run; ``seconds``: simulated seconds instead (needs the env's
            ``dt``); neither: one episode.
        fps: frame rate aimed at (default: the env's ``render_fps``, else 30); frames are
            taken every ``stride`` steps and the file plays in real time.
        seed: seeds ``reset`` (first episode) and the random policy.

    Returns:
        dict with ``path``, ``frames`` (written), ``steps``, ``episodes`` (started),
        ``total_reward``, ``episode_returns`` (finished episodes), ``fps`` (of the file),
        ``stride``, ``frame_shape`` (height, width, 3), ``policy``, ``wall_seconds``.
    """
    t0 = time.perf_counter()
    prepare_output(path)  # before the env is made and run
    _check_lengths(steps, seconds, fps)
    own = isinstance(env_or_id, str)
    env = _record_env(env_or_id, env_kwargs)
    try:
        dt = _env_dt(env)
        if seconds is not None:
            steps = _steps_of(seconds, dt)
        target_fps = float(fps or env.metadata.get("render_fps") or 30.0)
        if dt is not None:
            stride = max(1, int(round(1.0 / (target_fps * dt))))
            file_fps = 1.0 / (stride * dt)
        else:
            stride, file_fps = 1, target_fps
        act, name = _make_policy(policy, env, seed)

        obs, info = env.reset(seed=seed)
        try:
            first = env.render()
        except Exception as exc:  # noqa: BLE001 - backend-specific GL errors
            raise RenderError(f"cannot render the env headless (MUJOCO_GL="
                              f"{os.environ.get('MUJOCO_GL', '(unset)')!r}): {exc}") from exc
        if first is None or np.ndim(first) != 3:
            raise ValueError("env.render() gave no rgb frame: make the env with "
                             "render_mode='rgb_array'")
        shape = tuple(int(s) for s in np.shape(first))
        # written to a temporary file and renamed when complete: a failed or interrupted
        # recording leaves no partial mp4
        with mp4_writer(path, file_fps, macro_block_size=2) as writer:
            writer.append_data(np.asarray(first, dtype=np.uint8))
            run = _write_episodes(env, act, obs, info, writer, stride, steps)
    finally:
        if own:
            env.close()
    return {"path": path, **run, "fps": file_fps, "stride": stride,
            "frame_shape": list(shape), "policy": name,
            "wall_seconds": time.perf_counter() - t0}


def _check_lengths(steps, seconds, fps) -> None:
    """``record``'s length and rate arguments, checked before any work."""
    if steps is not None and seconds is not None:
        raise ValueError("give steps or seconds, not both")
    if steps is not None and (int(steps) != steps or not 1 <= steps <= MAX_RECORD_STEPS):
        raise ValueError(f"steps={steps!r} is invalid: must be an integer in "
                         f"[1, {MAX_RECORD_STEPS:g}]")
    if seconds is not None and not (np.isfinite(seconds) and seconds > 0):
        raise ValueError(f"seconds={seconds!r} is invalid: must be > 0 and finite")
    if fps is not None and not (np.isfinite(fps) and fps > 0):
        raise ValueError(f"fps={fps!r} is invalid: must be > 0 and finite")


def _record_env(env_or_id, env_kwargs: dict):
    """The env to record: made from an id with ``rgb_array`` rendering, or the caller's
    (which must render ``rgb_array`` and takes no keyword arguments)."""
    import gymnasium as gym

    if isinstance(env_or_id, str):
        return gym.make(resolve_env_id(env_or_id), render_mode="rgb_array", **env_kwargs)
    if env_kwargs:
        raise ValueError(f"env keyword arguments {sorted(env_kwargs)} need an env id, "
                         "not an env object")
    if getattr(env_or_id, "render_mode", None) != "rgb_array":
        raise ValueError(f"the env's render_mode is {getattr(env_or_id, 'render_mode', None)!r}:"
                         " make it with render_mode='rgb_array' to record it")
    return env_or_id


def _steps_of(seconds: float, dt) -> int:
    """Env steps in ``seconds`` of simulated time (``dt``: s per env step)."""
    if dt is None:
        raise ValueError("seconds= needs an env with a dt or sample_period; give steps")
    if seconds / dt > MAX_RECORD_STEPS:
        raise ValueError(f"seconds={seconds!r} is invalid: {seconds / dt:.3g} env steps "
                         f"of {dt:g} s, more than the {MAX_RECORD_STEPS:g} a recording "
                         "may take (a video of days)")
    return max(1, int(math.ceil(seconds / dt - 1e-9)))


def _write_episodes(env, act, obs, info, writer, stride: int, steps) -> dict:
    """Step ``env`` under ``act`` from (obs, info), a frame every ``stride`` steps and at
    each episode's end to ``writer``; ``steps`` env steps (None: one episode). The run's
    counts and returns."""
    total, ep_return, returns, episodes, n, frames = 0.0, 0.0, [], 1, 0, 1
    while True:
        obs, r, terminated, truncated, info = env.step(act(obs, info))
        n += 1
        total += float(r)
        ep_return += float(r)
        done = terminated or truncated
        if n % stride == 0 or done:
            writer.append_data(np.asarray(env.render(), dtype=np.uint8))
            frames += 1
        if done:
            returns.append(ep_return)
            ep_return = 0.0
            if steps is None or n >= steps:
                break
            obs, info = env.reset()
            episodes += 1
        elif steps is not None and n >= steps:
            break
    return {"frames": frames, "steps": n, "episodes": episodes, "total_reward": total,
            "episode_returns": returns}
