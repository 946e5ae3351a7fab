"""What the reservoir-driven robots on the ground share (Miura crawler, quadruped).

:class:`GroundRobotEnv` is the locomotion task on :class:`~origami_mj.envs.
_reservoir_robot_env.ReservoirRobotEnv` (actuation, stepping, divergence and the control
cost are that base's). A subclass builds ``self.robot`` and sets ``self.travel_axis``
(0 = x, 1 = y).

Observation: the sensor creases' angles minus their rest angles, the centre of mass's
velocity, the anchors' states and the z of the body's mean facet normal (plus a
subclass's entries). Reward: forward speed of the centre of mass (along the travel
axis) times ``forward_reward_weight`` minus ``ctrl_cost_weight * |a|^2``; with
``fall_forfeits_progress`` a fall gives back the episode's forward reward so far.
``info["unphysical_speed"]`` flags a centre-of-mass speed above ``max_fold_rate`` times
the body's largest span: more than folding can move a body that does not slide.
Termination: the body flips (its mean facet normal turns below the horizontal), tilts
past ``fall_tilt``, or the simulation diverges; ``info["terminated_by"]`` says which.
"""

from __future__ import annotations

import mujoco
import numpy as np
from gymnasium import spaces

from origami_mj.envs._info_columns import stack
from origami_mj.envs._reservoir_robot_env import ReservoirRobotEnv
from origami_mj.envs._world_rows import WorldRow
from origami_mj.simulation.body_state import BodyState
from origami_mj.simulation.world_states import gather
from origami_mj.validation import check_real

__all__ = ["GroundRobotEnv", "check_fall_tilt", "falls", "forfeit"]


def check_fall_tilt(fall_tilt) -> float:
    """``fall_tilt`` (rad, in (0, pi/2]) checked, as the cosine the z of the body's up
    direction is compared with: the episode ends when the body tilts past it from vertical
    (pi/2: only a flip, the up direction below the horizontal, ends it)."""
    check_real("fall_tilt", fall_tilt, 0.0, 0.5 * np.pi, lo_open=True, unit="rad")
    return float(np.cos(fall_tilt)) if fall_tilt < 0.5 * np.pi else 0.0


def falls(up: np.ndarray, alive: np.ndarray, fall_cos: float) -> tuple:
    """(flipped, fell) of n worlds from the z of their bodies' up direction ``up`` (1
    upright), among the ``alive`` ones (bool): flipped below the horizontal, or (not
    flipped) tilted past ``fall_cos``."""
    flipped = alive & (up < 0)
    return flipped, alive & ~flipped & (up < fall_cos)


def forfeit(ended: np.ndarray, gained: np.ndarray) -> np.ndarray:
    """The fall reward of n worlds: where a world ``ended`` by a fall or flip it gives back
    what its episode gained, if positive (diving forward never pays); 0 elsewhere."""
    return np.where(ended, -np.maximum(0.0, gained), 0.0)


class GroundRobotEnv(ReservoirRobotEnv):
    """The locomotion task of a reservoir-driven robot on the ground (module docstring)."""

    travel_axis = 0
    # the episode's forward reward so far and the z of the body's mean facet normal (1
    # upright, < 0 flipped), per world (rows a vector env's worlds share)
    _gained = WorldRow()
    _upright = WorldRow()

    def _setup(self, *, forward_reward_weight, fall_tilt=0.5 * np.pi,
               fall_forfeits_progress=False, **common):
        """Check and keep the locomotion task's arguments; ``common``: the base's."""
        super()._setup(forward_reward_weight=forward_reward_weight, **common)
        # the episode ends when the body's mean facet normal tilts past this from vertical
        self._fall_cos = check_fall_tilt(fall_tilt)
        self.fall_forfeits_progress = bool(fall_forfeits_progress)
        self._gained = 0.0  # the episode's forward reward so far
        r = self.robot
        span = np.ptp(r.pattern.nodes, axis=0).max()
        self.speed_flag = float(self.fold_limit.max_rate * span)
        self.obs_dim = len(r.sensors) + 3 + len(r.anchor_state) + 1
        self.observation_space = spaces.Box(-np.inf, np.inf, (self.obs_dim,), dtype=np.float64)
        # centre of mass, its velocity and the mean facet normal, in C
        self._body = BodyState(r.built)
        self._up0 = np.sign(self._body.of(r.data.qpos[None])[0, BodyState.UP]) or 1.0
        self._upright = 1.0  # until the first observation measures it

    def _obs(self) -> np.ndarray:
        obs, upright = type(self)._obs_batch([self], [self.robot.data])
        self._upright = upright[0]
        return obs[0]

    @classmethod
    def _obs_batch(cls, envs, datas, body=None, phi=None,
                   anchored=None) -> tuple[np.ndarray, np.ndarray]:
        """(n, obs_dim) observations of the worlds and (n,) the z of their mean facet
        normals (``datas``: their MjData list; ``body``, ``phi``, ``anchored``: their
        :class:`~origami_mj.simulation.body_state.BodyState` rows, sensors and anchor
        states, if at hand)."""
        e0 = envs[0]
        r0 = e0.robot
        if phi is None:
            phi = gather(datas, "sensordata", 0, len(r0.sensors))
        if body is None:
            body = e0._body.of(gather(datas, "qpos"), gather(datas, "qvel"))
        upright = e0._up0 * body[:, BodyState.UP]
        if anchored is None:
            anchored = stack([e.robot.anchor_state for e in envs])
        # kept apart from the observation: a subclass's extra entries come after it
        parts = [phi - e0._rest, body[:, BodyState.VELOCITY], anchored, upright[:, None]]
        extra = cls._extra_obs_batch(envs)
        if extra is not None:
            parts.append(extra)
        return np.concatenate(parts, axis=1, dtype=np.float64), upright

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        self._reset_robot(seed)
        r = self.robot
        if self.reset_noise_scale > 0:
            # keep the lowest vertex on, not in, the ground
            z = r.sim.node_positions()[:, 2]
            lift = r.scene.node_radius - z.min()
            zadr = r.built.node_qpos_address()[:, 2]
            r.data.qpos[zadr[zadr >= 0]] += max(0.0, lift)
        mujoco.mj_forward(r.model, r.data)
        self._gained = 0.0
        r._update_anchors()
        return self._obs(), {"com": r.com().tolist()}

    @classmethod
    def _progress_batch(cls, envs, c0: np.ndarray, c1: np.ndarray) -> np.ndarray:
        """(n,) distance made good over the step (m) by n worlds, from their centres of
        mass (n, 3) before and after it: along the travel axis by default."""
        ax = envs[0].travel_axis
        return c1[:, ax] - c0[:, ax]

    @classmethod
    def _extra_obs_batch(cls, envs) -> np.ndarray | None:
        """(n, k) a subclass's observation entries after the shared ones (None: none)."""
        return None

    def step_body_state(self) -> BodyState:
        # the centre of mass before and after the step (the reward), its velocity and the
        # posture after it (observation, fall), computed by the C stepping
        return self._body

    @classmethod
    def _outcome_batch(cls, envs, alive, obs, ended_by, info, step):
        """Observations (into ``obs[alive]``), a fall or flip (into ``ended_by``), infos,
        and the reward terms (forward, fall) of a locomotion step."""
        e0 = envs[0]
        n = len(envs)
        forward, speed, fall = np.zeros(n), np.zeros(n), np.zeros(n)
        com = np.zeros((n, 3))
        anchored = getattr(step, "anchored", None)
        if anchored is None:
            anchored = stack([e.robot.anchor_state for e in envs])
        if alive.size:
            every = alive.size == n
            sel = None if every else alive
            live = envs if every else [envs[i] for i in alive]
            datas = step.datas if every else [step.datas[i] for i in alive]
            ns = len(e0.robot.sensors)
            body, c0 = step.out["body"][:, 1], step.body_before
            phi = step.field("sensordata", 0, ns)
            if not every:
                body, c0, phi = body[alive], c0[alive], phi[alive]
            c0, c1 = c0[:, BodyState.COM], body[:, BodyState.COM]
            com[alive] = c1
            obs[alive], upright = cls._obs_batch(live, datas, body, phi,
                                                 anchored if every else anchored[alive])
            step.rows("_upright").set(upright, sel)
            d = c1 - c0
            speed[alive] = np.sqrt(np.einsum("ij,ij->i", d, d)) / e0.dt
            forward[alive] = e0.forward_reward_weight * cls._progress_batch(live, c0, c1) / e0.dt
            is_alive = np.zeros(n, dtype=bool)
            is_alive[alive] = True
            up = np.zeros(n)
            up[alive] = upright
            flipped, fell = falls(up, is_alive, e0._fall_cos)
            ended_by[flipped] = "flipped"
            ended_by[fell] = "fell"
        gains = step.rows("_gained")
        gained = gains.get() + forward
        gains.set(gained)
        if e0.fall_forfeits_progress and alive.size:
            fall = forfeit(flipped | fell, gained)
        has_com = np.zeros(n, dtype=bool)
        has_com[alive] = True
        info.add("com", com, mask=has_com, as_list=True)
        info.add("com_speed", speed)
        info.add("unphysical_speed", speed > e0.speed_flag)
        info.add("reward_forward", forward)
        info.add("reward_fall", fall)
        info.add("anchored", anchored.sum(axis=1))
        return forward, fall
