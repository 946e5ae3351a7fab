"""The quadruped env on the reduced model: ``OrigamiQuadruped-v0`` with ``model="reduced"``.

:class:`ReducedQuadrupedEnv` is the walking task of :mod:`origami_mj.envs.quadruped` on
:class:`~origami_mj.robots.quadruped.reduced_robot.ReducedQuadruped` (a rigid body on four
two-joint legs, MuJoCo-native elements only, 2 ms implicitfast steps) instead of the
arc-Miura lattice. The same action (8 feedback signals z, their rest-angle offsets
W tanh(z) rate-limited per 10 ms sample, held for ``frame_skip`` samples), the same reward
(forward speed of the centre of mass times ``forward_reward_weight``, minus
``ctrl_cost_weight |a|^2``, a fall forfeiting the episode's progress) and the same ends
(flipped, fell past ``fall_tilt``, diverged) as the lattice env.

## Observation Space
``observation='creases'`` (default): the lattice env's layout without anchors, shape
(257,): 253 crease-angle changes *estimated* by the fitted linear map of
:mod:`~origami_mj.robots.quadruped.reduced_creases` (the reduced model has no creases),
the centre of mass's velocity (3, m/s) and the z of the body's up axis (1 upright, < 0
flipped). ``observation='state'``: the reduced state itself, shape (39,): the body's
height (m) and quaternion (4), the 8 joint positions (rad, m), the body's velocity (6) and
the 8 joint rates, the centre of mass's velocity (3), the 8 rest-angle offsets in force
(rad) and the up axis's z. ``phase_observation=True`` appends sin, cos of the gait clock.

## Starting State
The model standing at rest (zero commands, t = 0). With ``reset_noise_scale`` s > 0 (m, at
most 1 mm) each knee is displaced by U(-s, s) m and each hip by U(-10 s, 10 s) rad from the
env's ``np_random``, and the body is lifted by s so that no foot starts in the ground.

## Info
As the lattice env's, but ``unphysical_speed`` flags a centre-of-mass speed over a step
above the reduced model's own bound (``env.speed_flag``, m/s: :func:`~origami_mj.robots.
quadruped.reduced_model.foot_speed_limit`, its legs' set-point rates at ``max_fold_rate``
times the hip-to-foot length, plus the knee's; ~0.15 m/s at the defaults), the fastest
its servos can move a foot relative to the body.

## Episode End
Terminated on a flip, a fall or a diverged simulation (``info["terminated_by"]``); never
truncated by the env itself: ``gymnasium.make`` adds the registered ``TimeLimit``.
"""

from __future__ import annotations

import mujoco
import numpy as np
from gymnasium import spaces

from origami_mj.envs._actuation import FoldRateLimit, gait_fold_rate
from origami_mj.envs._base import MODEL_CAMERA, OrigamiEnv, camera_config
from origami_mj.envs._ground_robot import check_fall_tilt, falls, forfeit
from origami_mj.envs._info_columns import InfoColumns
from origami_mj.envs._native import CTRL
from origami_mj.envs._reservoir_robot_env import MAX_ACTION
from origami_mj.envs._world_rows import WorldRow
from origami_mj.robots.quadruped.reduced_creases import CreaseMap, reduced_features
from origami_mj.robots.quadruped.reduced_model import foot_speed_limit
from origami_mj.robots.quadruped.reduced_robot import ReducedQuadruped
from origami_mj.validation import check_count, check_positive, check_real, require

__all__ = ["ReducedQuadrupedEnv"]

#: ``info["diverged"]`` of a world whose step blew up
DIVERGED = ("MuJoCo numerical warning or a non-finite state (the state blew up); reduce the "
            "timestep")


class ReducedQuadrupedEnv(OrigamiEnv):
    """Walk forward (+x) with the reduced quadruped (see the module docstring)."""

    metadata = {"render_modes": ["rgb_array", "human"], "render_fps": 20}
    n_chunks = 1  # no anchors: the whole env step is one chunk of physics steps
    control_spec = CTRL
    # the rate limiter's tanh-space set-points and the episode's forward reward so far,
    # per world (rows a vector env's worlds share, see envs/_world_rows.py)
    _u = WorldRow()
    _gained = WorldRow()

    def __init__(self, *, frame_skip: int = 5, action_limit: float = 2.0,
                 forward_reward_weight: float = 1000.0, ctrl_cost_weight: float = 0.01,
                 reset_noise_scale: float = 0.0, render_mode: str | None = None,
                 width: int = 480, height: int = 360, default_camera_config: dict | None = None,
                 max_fold_rate: float | None = None, phase_observation: bool = False,
                 fall_tilt: float = 0.5, fall_forfeits_progress: bool = True,
                 observation: str = "creases", gait: str = "trot", friction: float = 0.4,
                 timestep: float = 2e-3, integrator: str = "implicitfast", params=None):
        self.robot = r = ReducedQuadruped(gait, params=params, friction=friction,
                                          timestep=timestep, integrator=integrator)
        self.model, self.data = r.model, r.data
        self._init_common(render_mode=render_mode, width=width, height=height,
                          camera_config=camera_config({"azimuth": 150.0, "elevation": -20.0,
                                                       "distance": 0.3}, default_camera_config,
                                                      MODEL_CAMERA),
                          forward_reward_weight=forward_reward_weight,
                          ctrl_cost_weight=ctrl_cost_weight)
        self.frame_skip = check_count("frame_skip", frame_skip, 1)
        check_real("action_limit", action_limit, 0.0, MAX_ACTION, lo_open=True)
        self.reset_noise_scale = check_real("reset_noise_scale", reset_noise_scale, 0.0, 1e-3,
                                            unit="m")
        require(observation in ("creases", "state"), "observation", observation,
                "'creases' (the lattice's crease angles, estimated) or 'state'")
        self.observation = observation
        self._creases = CreaseMap.load() if observation == "creases" else None
        self.phase_observation = bool(phase_observation)
        self._fall_cos = check_fall_tilt(fall_tilt)
        self.fall_forfeits_progress = bool(fall_forfeits_progress)
        W = r.feedback_weights
        self.gait_fold_rate = gait_fold_rate(r.targets, W, 1.0 / r.frequency)
        if max_fold_rate is None:
            max_fold_rate = 2.0 * self.gait_fold_rate
        self.fold_limit = FoldRateLimit(check_positive("max_fold_rate", max_fold_rate,
                                                       unit="rad/s"))
        self._max_step = self.fold_limit.max_step(W, r.sample_period)
        self.dt = self.frame_skip * r.sample_period
        self.metadata = dict(self.metadata, render_fps=max(1, int(round(1.0 / self.dt))))
        # its own servos' bound: no foot moves faster than its set-points do
        self.speed_flag = foot_speed_limit(r.params, self.fold_limit.max_rate)
        self.action_space = spaces.Box(-float(action_limit), float(action_limit), (8,),
                                       dtype=np.float64)
        n = (self._creases.n_creases + 4) if self._creases is not None else 39
        self.obs_dim = n + (2 if self.phase_observation else 0)
        self.observation_space = spaces.Box(-np.inf, np.inf, (self.obs_dim,), dtype=np.float64)
        self._torso = r.model.body("torso").id
        self._u = np.zeros(8)
        self._gained = 0.0

    # -- the state's readouts ----------------------------------------------------------
    def _com_velocity(self) -> np.ndarray:
        mujoco.mj_subtreeVel(self.model, self.data)
        return self.data.subtree_linvel[self._torso].copy()

    def _obs(self) -> np.ndarray:
        d = self.data
        u = self.robot.feedback_weights * self._u
        v = self._com_velocity()
        up = self.robot.upright()
        if self._creases is not None:
            phi = self._creases.predict(reduced_features(d.qpos, d.qvel, u))[0]
            parts = [phi, v, [up]]
        else:
            parts = [d.qpos[2:], d.qvel, v, u, [up]]
        if self.phase_observation:
            w = 2.0 * np.pi * self.robot.frequency * d.time
            parts.append([np.sin(w), np.cos(w)])
        return np.concatenate(parts).astype(np.float64)

    def teacher_action(self) -> np.ndarray:
        """The gait signals at the current time (teacher forcing)."""
        return self.robot.targets([self.data.time])[0]

    # -- the episode ---------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        r = self.robot
        r.reset()
        if self.reset_noise_scale > 0:
            s = self.reset_noise_scale
            self.data.qpos[7:] += self.np_random.uniform(-s, s, 8) * np.tile([10.0, 1.0], 4)
            self.data.qpos[2] += s  # lift the body by the noise, so no foot starts in the ground
        mujoco.mj_forward(self.model, self.data)
        self._u = np.zeros(8)
        self._gained = 0.0
        return self._obs(), {"com": r.com().tolist()}

    # -- the step, batched over worlds (a single env is a batch of one) -----------------
    def _world(self):
        return self.model, self.data

    def _frame_renderer(self):
        from origami_mj.rendering.model_frames import ModelFrameRenderer

        return ModelFrameRenderer(self.model, self.width, self.height, self.camera_config,
                                  track_body="torso")

    @classmethod
    def _prepare_batch(cls, envs, step) -> None:
        step.c0 = np.array([e.robot.com() for e in envs])  # the step's starting centre of mass

    @classmethod
    def _chunk_control_batch(cls, envs, run, j: int, step) -> np.ndarray:
        e0 = envs[0]
        r0 = e0.robot
        sel = None if len(run) == len(envs) else run
        rows = step.rows("_u")
        u = rows.get(sel)
        target = np.tanh(step.actions[run])
        W = r0.feedback_weights
        ctrl = np.empty((len(run), e0.frame_skip * r0.steps_per_sample, r0.model.nu))
        for k in range(e0.frame_skip):  # the rate limit once per sample, held over it
            u = u + np.clip(target - u, -e0._max_step, e0._max_step)
            for i in range(len(run)):
                ctrl[i, k * r0.steps_per_sample:(k + 1) * r0.steps_per_sample] = \
                    r0.setpoints @ (W * u[i])
        rows.set(u, sel)
        return ctrl

    @classmethod
    def _finish_batch(cls, envs, step):
        e0 = envs[0]
        n = len(envs)
        a = step.actions
        ok = step.ok
        ctrl = -e0.ctrl_cost_weight * np.einsum("ij,ij->i", a, a)
        c1 = np.array([e.robot.com() for e in envs])
        forward = np.where(ok, e0.forward_reward_weight * (c1[:, 0] - step.c0[:, 0]) / e0.dt,
                           0.0)
        speed = np.linalg.norm(c1 - step.c0, axis=1) / e0.dt
        gained = step.rows("_gained")
        g = gained.get() + forward
        gained.set(g)
        up = np.array([e.robot.upright() for e in envs])
        flipped, fell = falls(up, ok, e0._fall_cos)
        ended = np.full(n, None, dtype=object)
        ended[flipped] = "flipped"
        ended[fell] = "fell"
        ended[~ok] = "diverged"
        fall = forfeit((flipped | fell) & e0.fall_forfeits_progress, g)
        info = InfoColumns(n)
        info.add("reward_ctrl", ctrl)
        terminated = ended != None  # noqa: E711
        info.add("terminated_by", ended, mask=terminated)
        why = np.full(n, None, dtype=object)
        why[~ok] = DIVERGED
        info.add("diverged", why, mask=~ok)
        info.add("reward_forward", forward)
        info.add("reward_fall", fall)
        info.add("com", c1, mask=ok, as_list=True)
        info.add("com_speed", speed, mask=ok)
        info.add("unphysical_speed", speed > e0.speed_flag, mask=ok)
        info.add("anchored", np.zeros(n, dtype=int), mask=ok)
        obs = np.zeros((n, e0.obs_dim))
        for i in np.flatnonzero(ok).tolist():
            obs[i] = envs[i]._obs()
        return obs, forward + ctrl + fall, terminated, info
