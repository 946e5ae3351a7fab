"""The one base of every origami_mj environment: its checked common arguments, its native
stepping, one rendering path and one way to close and to pickle.

A concrete env derives from one of the family bases built on :class:`OrigamiEnv`
(:class:`~origami_mj.envs._crawler.OneActuatorCrawlerEnv`,
:class:`~origami_mj.envs._reservoir_robot_env.ReservoirRobotEnv` and its
:class:`~origami_mj.envs._ground_robot.GroundRobotEnv`,
:class:`~origami_mj.envs.miura_reservoir.MiuraReservoirEnv`), which give the batched
step hooks of :class:`~origami_mj.envs._native.NativeStepping` (a single env is a batch
of one world). What every env shares is here:

* :meth:`OrigamiEnv._init_common` checks the arguments every env takes (render mode and
  size, reward weights) through :mod:`origami_mj.validation`, so a bad value is a
  ``ValueError`` naming the argument, its value and the valid range;
* episode length: an env never truncates by itself. Its episode ends by truncation where
  Gymnasium puts it: ``gymnasium.make`` wraps the env in ``TimeLimit`` with the id's
  registered ``max_episode_steps`` (or the one ``make`` is given), and the native vector
  env counts the same steps per world (``make_vec`` passes it the same number);
* :meth:`OrigamiEnv.render` and :meth:`OrigamiEnv.close`: ``rgb_array`` frames from the
  family's frame renderer (:meth:`OrigamiEnv._frame_renderer`) and ``human`` through
  MuJoCo's passive viewer, for every env;
* pickling: an env pickles as its constructor's keyword arguments and unpickles as a new
  env made from them, not yet reset (Gymnasium's ``EzPickle`` semantics), so envs cross
  process boundaries (``AsyncVectorEnv``, SB3's ``SubprocVecEnv``, Ray).
"""

from __future__ import annotations

import functools

import gymnasium as gym

from origami_mj.envs._native import NativeStepping
from origami_mj.validation import (MAX_FRAME, check_count, check_finite_array, check_positive,
                                   check_real, require)

__all__ = ["FRAME_CAMERA", "MODEL_CAMERA", "OrigamiEnv", "camera_config", "check_max_strain",
           "check_reset_noise", "chosen_env"]

#: the camera settings of the lattice envs' FrameRenderer, and of a plain model's free camera
FRAME_CAMERA = ("azimuth", "elevation", "zoom", "fill")
MODEL_CAMERA = ("azimuth", "elevation", "distance", "lookat")


def check_max_strain(value) -> float:
    """``max_strain``: a bar's |l/L0 - 1| past which the episode ends as diverged; > 0, or
    ``math.inf`` to disable the bound."""
    return check_positive("max_strain", value, allow_inf=True)


def camera_config(defaults: dict, user, allowed: tuple) -> dict:
    """The env's camera settings: ``defaults`` updated by the user's
    ``default_camera_config`` (a dict of ``allowed`` keys, each a finite number, or for
    ``lookat`` three, in degrees and metres), checked at construction."""
    if user is None:
        user = {}
    if not isinstance(user, dict):
        raise TypeError(f"default_camera_config={user!r} is invalid: must be a dict of "
                        f"{allowed} (or None)")
    for key, value in user.items():
        require(key in allowed, "default_camera_config", user,
                f"a dict whose keys are among {allowed} (not {key!r})")
        if key == "lookat":
            check_finite_array("default_camera_config['lookat']", value, shape=(3,))
        else:
            check_real(f"default_camera_config[{key!r}]", value)
    return {**defaults, **user}


def check_reset_noise(value, span: float) -> float:
    """``reset_noise_scale`` (m): >= 0 and at most a tenth of the body's span ``span`` (m),
    past which a reset would not be the body any more."""
    return check_real("reset_noise_scale", value, 0.0, 0.1 * span,
                      unit=f"m (at most a tenth of the body's {span:.3g} m span)")


def _check_keyword_only(args: tuple) -> None:
    require(not args, "positional arguments", args,
            "keyword arguments only (every env argument is keyword-only)")


def chosen_env(entry, key: str, value, args: tuple, kwargs: dict, valid: str,
               own_arguments: dict | None = None):
    """The env of an id whose entry point ``entry`` chooses among its ``env_classes`` by
    the argument ``key`` (OrigamiQuadruped-v0's ``model``, OrigamiSheet-v0's ``task``):
    ``entry.env_classes[value](**kwargs)``. ``valid`` says what ``key`` may be;
    ``own_arguments`` (choice -> argument names) are refused, by name, for another choice."""
    _check_keyword_only(args)
    require(value in entry.env_classes, key, value, valid)
    for other, names in (own_arguments or {}).items():
        for name in names:
            require(other == value or name not in kwargs, name, kwargs.get(name),
                    f"an argument of {key}={other!r} only (this env's {key} is {value!r})")
    return entry.env_classes[value](**kwargs)


class OrigamiEnv(NativeStepping, gym.Env):
    """What every origami_mj env shares (see the module docstring)."""

    metadata = {"render_modes": ["rgb_array", "human"], "render_fps": 20}

    def __init_subclass__(cls, **kwargs):
        """Record each env's constructor arguments (for pickling) as it is made."""
        super().__init_subclass__(**kwargs)
        if "__init__" not in cls.__dict__:
            return
        init = cls.__init__

        @functools.wraps(init)
        def recording_init(self, *args, **kw):
            if not hasattr(self, "_init_kwargs"):  # the outermost class's arguments
                _check_keyword_only(args)
                self._init_kwargs = dict(kw)
            init(self, *args, **kw)

        cls.__init__ = recording_init

    def __getstate__(self) -> dict:
        return {"init_kwargs": self._init_kwargs}

    def __setstate__(self, state: dict) -> None:
        type(self).__init__(self, **state["init_kwargs"])

    def _init_common(self, *, render_mode: str | None, width: int, height: int,
                     camera_config: dict | None = None, **weights: float) -> None:
        """Check and keep the arguments every env has; ``weights``: the env's reward
        weights by name (finite)."""
        modes = self.metadata["render_modes"]
        require(render_mode is None or render_mode in modes, "render_mode", render_mode,
                f"None or one of {modes}")
        self.width = check_count("width", width, 1, MAX_FRAME)
        self.height = check_count("height", height, 1, MAX_FRAME)
        for name, w in weights.items():
            setattr(self, name, check_real(name, w))
        self.render_mode = render_mode
        self.camera_config = dict(camera_config or {})
        self._renderer = None
        self._viewer = None

    def step(self, action):
        """One env step of this world (the same batched hooks as the vector env's);
        ``truncated`` is always False (the ``TimeLimit`` that ``gymnasium.make`` adds
        truncates)."""
        return self._native_step(action)

    # -- rendering: one path for every env ---------------------------------------------
    def _frame_renderer(self):
        """A renderer with ``render_qpos(qpos) -> (h, w, 3) uint8`` and ``close()`` for
        this env's ``rgb_array`` frames (made on the first :meth:`render`)."""
        raise NotImplementedError

    def render(self):
        """``rgb_array``: the current frame, (height, width, 3) uint8; ``human``: sync
        MuJoCo's passive viewer (needs a display); None without a render mode."""
        if self.render_mode is None:
            return None
        model, data = self._world()
        if self.render_mode == "human":
            from origami_mj.rendering.video import launch_viewer

            if self._viewer is None:
                self._viewer = launch_viewer(model, data)  # no display: RenderError
            self._viewer.sync()
            return None
        if self._renderer is None:
            self._renderer = self._frame_renderer()
        return self._renderer.render_qpos(data.qpos)

    def close(self):
        """Free the env's C threads, renderer and viewer (safe to call twice)."""
        stepper = getattr(self, "_own_stepper", None)
        if stepper is not None:
            stepper.close()
        for name in ("_renderer", "_viewer"):
            thing = getattr(self, name, None)
            if thing is not None:
                thing.close()
                setattr(self, name, None)

