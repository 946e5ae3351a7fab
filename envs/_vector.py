"""Native vector environments: N worlds of one env stepped on C threads.

``gym.make_vec("origami_mj/<id>", num_envs=N, vectorization_mode="vector_entry_point")``
returns a :class:`NativeVectorEnv`. It holds N single envs (their models, data, random
generators, actuator filters and reward bookkeeping) and steps their physics together:
each chunk of every world is one C call that steps each world's own ``MjData`` in place on
a persistent thread pool (MuJoCo's batch pool, :mod:`origami_mj.simulation.world_states`; the
lattice plugin keeps its state in ``d->plugin_state`` and its scratch in
``d->plugin_data``, both per ``MjData``). A single env steps its one world
through the same code (:mod:`origami_mj.envs._native`), so world i of the vector env with
seed s + i and the single env with seed s + i produce identical numbers. The per-world
bookkeeping (actuator filters, controls, rewards, observations, infos) runs through the
env class's batched hooks (``NativeStepping._step_worlds``): one numpy call per quantity
for all live worlds, of which a single env is the batch of one. The small state each
world carries from step to step (its actuator filter's set-points, its step count) is a
row of one array that the N envs share (:mod:`origami_mj.envs._world_rows`), read and
written for all worlds at once.

A vector env is not thread-safe: step (and reset) it from one Python thread at a time;
nothing locks its worlds.

Episode length: the worlds never truncate by themselves (as a single env, whose
truncation is the ``TimeLimit`` that ``gymnasium.make`` adds); the vector env counts each
world's steps since its reset and truncates it at ``max_episode_steps``, as ``TimeLimit``
does (``truncated`` is set at the limit whether or not the world also terminated there).
``make_vec`` passes the id's registered ``max_episode_steps``; None never truncates.

Autoreset: ``metadata["autoreset_mode"]`` is ``NEXT_STEP`` by default (Gymnasium 1.x's
default: the step after a terminal step resets that world and ignores its action) or
``SAME_STEP`` (the terminal step returns the reset observation; the terminal one is in
``info["final_obs"]``), which :class:`SB3VecEnv` uses.
"""

from __future__ import annotations

import os

import gymnasium as gym
import numpy as np
from gymnasium.error import ResetNeeded
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from origami_mj.envs._actuation import check_actions
from origami_mj.envs._native import WorldStepper
from origami_mj.envs._world_rows import share_rows
from origami_mj.validation import check_count


class NativeVectorEnv(VectorEnv):
    """N copies of ``env_cls(**kwargs)`` stepped together on ``nthread`` C threads.

    Args:
        env_cls: an origami_mj env class (one with native stepping).
        num_envs: N worlds.
        nthread: threads of the stepping pool, the calling thread's included (default:
            the machine's cores, at most N; 0 or 1 steps on the calling thread).
        autoreset_mode: ``AutoresetMode.NEXT_STEP`` (default) or ``SAME_STEP``.
        max_episode_steps: steps after which a world is truncated (an integer >= 1), as
            ``TimeLimit`` truncates the single env; None (default): never.
        **kwargs: the env's constructor arguments (the same for every world).
    """

    def __init__(self, env_cls, num_envs: int, nthread: int | None = None,
                 autoreset_mode=AutoresetMode.NEXT_STEP, max_episode_steps: int | None = None,
                 **kwargs):
        if int(num_envs) != num_envs or num_envs < 1:
            raise ValueError(f"num_envs={num_envs!r} is invalid: must be an integer >= 1")
        mode = AutoresetMode(autoreset_mode)
        if mode not in (AutoresetMode.NEXT_STEP, AutoresetMode.SAME_STEP):
            raise ValueError(f"autoreset_mode={autoreset_mode!r} is invalid: must be "
                             "NEXT_STEP or SAME_STEP")
        if max_episode_steps is not None:
            check_count("max_episode_steps", max_episode_steps, 1)
        self.max_episode_steps = max_episode_steps
        self.num_envs = int(num_envs)
        self.envs = [env_cls(**kwargs) for _ in range(self.num_envs)]
        share_rows(self.envs)  # their per-world state: rows of one array each
        e0 = self.envs[0]
        self.single_action_space = e0.action_space
        self.single_observation_space = e0.observation_space
        self.action_space = batch_space(e0.action_space, self.num_envs)
        self.observation_space = batch_space(e0.observation_space, self.num_envs)
        self.metadata = {**e0.metadata, "autoreset_mode": mode}
        self.render_mode = None
        if nthread is None:
            nthread = min(self.num_envs, os.cpu_count() or 1)
        self.nthread = int(nthread)
        self._stepper = WorldStepper(e0._world()[0], nthread=self.nthread)
        self._needs_reset = np.zeros(self.num_envs, dtype=bool)
        self._elapsed = np.zeros(self.num_envs, dtype=np.int64)  # steps since each reset
        self._obs = np.zeros((self.num_envs, *e0.observation_space.shape))
        self._was_reset = False  # a step before the first reset is refused, as a single env's

    # -- gymnasium API ------------------------------------------------------------------
    def reset(self, *, seed=None, options=None):
        if seed is None:
            seeds = [None] * self.num_envs
        elif isinstance(seed, (int, np.integer)):
            seeds = [int(seed) + i for i in range(self.num_envs)]
        else:
            seeds = list(seed)
            if len(seeds) != self.num_envs:
                raise ValueError(f"seed has {len(seeds)} entries: must have num_envs="
                                 f"{self.num_envs}")
        infos = {}
        for i, (env, s) in enumerate(zip(self.envs, seeds)):
            self._obs[i], info = env.reset(seed=s, options=options)
            infos = self._add_info(infos, info, i)
        self._needs_reset[:] = False
        self._elapsed[:] = 0
        self._was_reset = True
        return self._obs.copy(), infos

    def step(self, actions):
        if not self._was_reset:
            raise ResetNeeded("Cannot call env.step() before calling env.reset()")
        a = check_actions(actions, self.single_action_space, self.num_envs)
        if not self._needs_reset.any():
            return self._step_all(a)
        # NEXT_STEP only (SAME_STEP resets a world in the step that ends it, so none ever
        # waits here): the worlds that ended last step reset and ignore their action, the
        # others step
        n = self.num_envs
        rewards = np.zeros(n)
        terminated = np.zeros(n, dtype=bool)
        truncated = np.zeros(n, dtype=bool)
        infos = {}
        live = np.flatnonzero(~self._needs_reset)
        if live.size:
            # every live world at once through the env class's batched hooks
            worlds = self.envs if live.size == n else [self.envs[i] for i in live.tolist()]
            obs, rewards[live], terminated[live], step_infos = \
                type(worlds[0])._step_worlds(worlds, a[live], self._stepper)
            self._obs[live] = obs
            step_infos.scatter(infos, live, n)
            self._elapsed[live] += 1
            truncated[live] = self._time_limit(live)
        for i in np.flatnonzero(self._needs_reset):
            self._obs[i], info = self.envs[i].reset()
            self._elapsed[i] = 0
            infos = self._add_info(infos, info, i)
        self._needs_reset = terminated | truncated
        return self._obs.copy(), rewards, terminated, truncated, infos

    def _step_all(self, a):
        """:meth:`step` where every world is live (every step under SAME_STEP, most under
        NEXT_STEP): the batched hooks' arrays are the step's own, nothing is scattered
        into them. SAME_STEP: the worlds that ended return their reset's observation,
        with the terminal observation and info."""
        n = self.num_envs
        obs, rewards, terminated, step_infos = \
            type(self.envs[0])._step_worlds(self.envs, a, self._stepper)
        # the hooks' fresh arrays, as the general path's dtypes (no copy where they are)
        rewards = np.asarray(rewards, dtype=np.float64)
        terminated = np.asarray(terminated, dtype=bool)
        self._elapsed += 1
        truncated = self._time_limit(None)
        infos = step_infos.scatter({}, None, n)
        self._obs = np.asarray(obs, dtype=np.float64)  # the step's own (e.g. the C copy)
        ended = terminated | truncated
        if self.metadata["autoreset_mode"] == AutoresetMode.SAME_STEP:
            if ended.any():
                self._obs = obs.copy()  # the terminal rows go to final_obs
                for i in np.flatnonzero(ended).tolist():
                    info = step_infos.world(i)
                    extra = {"final_obs": obs[i], "final_info": dict(info)}
                    self._obs[i], reset_info = self.envs[i].reset()
                    self._elapsed[i] = 0
                    extra.update({key: v for key, v in reset_info.items() if key not in info})
                    infos = self._add_info(infos, extra, i)
        else:
            self._needs_reset = ended
        return self._obs.copy(), rewards, terminated, truncated, infos

    def _time_limit(self, worlds) -> np.ndarray:
        """Which of the ``worlds`` (indices; None: all) reached ``max_episode_steps``."""
        elapsed = self._elapsed if worlds is None else self._elapsed[worlds]
        if self.max_episode_steps is None:
            return np.zeros(len(elapsed), dtype=bool)
        return elapsed >= self.max_episode_steps

    def call(self, name, *args, **kwargs):
        out = []
        for env in self.envs:
            f = getattr(env, name)
            out.append(f(*args, **kwargs) if callable(f) else f)
        return tuple(out)

    def get_attr(self, name):
        return self.call(name)

    def close_extras(self, **kwargs):
        self._stepper.close()
        for env in self.envs:
            env.close()


def vector_entry_point(entry: str):
    """The ``vector_entry_point`` for ``gymnasium.register`` of the env class at ``entry``
    ('module:Class', imported on first use): (num_envs, **kwargs) -> NativeVectorEnv."""
    def make(num_envs: int = 1, **kwargs):
        import importlib

        mod, name = entry.split(":")
        return NativeVectorEnv(getattr(importlib.import_module(mod), name), num_envs, **kwargs)
    return make


class SB3VecEnv:
    """A Stable-Baselines3 ``VecEnv`` over a :class:`NativeVectorEnv` (made with
    SAME_STEP autoreset, SB3's convention: ``infos[i]["terminal_observation"]`` holds the
    terminal observation and ``"TimeLimit.truncated"`` marks a truncation).

    ``env_id``: 'origami_mj/<id>' (a 'module:' prefix is dropped); ``rescale_action``:
    the agent acts in [-1, 1]^n, mapped affinely onto the env's box (as Gymnasium's
    ``RescaleAction`` does for a single env); ``nthread``: the stepping pool's threads.
    """

    def __new__(cls, env_id: str, num_envs: int, seed: int | None = None,
                rescale_action: bool = False, **kwargs):
        from gymnasium import spaces
        from stable_baselines3.common.vec_env.base_vec_env import VecEnv

        env_id = env_id.split(":")[-1]

        class _Adapter(VecEnv):
            def __init__(self):
                self.venv = gym.make_vec(env_id, num_envs=num_envs,
                                         vectorization_mode="vector_entry_point",
                                         autoreset_mode=AutoresetMode.SAME_STEP, **kwargs)
                box = self.venv.single_action_space
                self._lo, self._hi = box.low, box.high
                act = (spaces.Box(-1.0, 1.0, box.shape, dtype=np.float32) if rescale_action
                       else box)
                super().__init__(num_envs, self.venv.single_observation_space, act)
                self._seed = seed
                self._actions = None

            def reset(self):
                obs, _ = self.venv.reset(seed=self._seed)
                self._seed = None
                return obs

            def step_async(self, actions):
                if not self.venv._was_reset:
                    raise ResetNeeded("Cannot call env.step() before calling env.reset()")
                shape = (self.num_envs, *self.action_space.shape)
                try:  # SB3 may pass (n,) for a one-element box: the same numbers
                    a = np.asarray(actions, dtype=np.float64)
                    a = a.reshape(shape) if a.size == np.prod(shape) else a
                except (TypeError, ValueError):
                    a = actions  # check_actions names what it should be
                a = check_actions(a, self.action_space, self.num_envs)
                if rescale_action:
                    a = self._lo + (np.clip(a, -1.0, 1.0) + 1.0) * 0.5 * (self._hi - self._lo)
                self._actions = a

            def step_wait(self):
                obs, r, term, trunc, info = self.venv.step(self._actions)
                infos = []
                for i in range(self.num_envs):
                    d = {k: v[i] for k, v in info.items()
                         if not k.startswith("_") and k not in ("final_obs", "final_info")
                         and info.get("_" + k, np.ones(self.num_envs, bool))[i]}
                    if term[i] or trunc[i]:
                        d["terminal_observation"] = np.asarray(info["final_obs"][i])
                        d["TimeLimit.truncated"] = bool(trunc[i] and not term[i])
                    infos.append(d)
                return obs, r.astype(np.float32), term | trunc, infos

            def close(self):
                self.venv.close()

            def seed(self, seed=None):
                self._seed = seed
                return [None if seed is None else seed + i for i in range(self.num_envs)]

            def get_attr(self, attr_name, indices=None):
                vals = self.venv.get_attr(attr_name)
                return [vals[i] for i in self._get_indices(indices)]

            def set_attr(self, attr_name, value, indices=None):
                for i in self._get_indices(indices):
                    setattr(self.venv.envs[i], attr_name, value)

            def env_method(self, method_name, *args, indices=None, **kw):
                return [getattr(self.venv.envs[i], method_name)(*args, **kw)
                        for i in self._get_indices(indices)]

            def env_is_wrapped(self, wrapper_class, indices=None):
                return [False for _ in self._get_indices(indices)]

            def get_images(self):
                return [None] * self.num_envs

        return _Adapter()
