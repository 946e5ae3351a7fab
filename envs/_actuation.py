"""What every environment's actuator shares: checking an action against its box, and
filtering the command through the physical limits of the actuator that executes it.

Two actuator kinds exist in the package:

* :class:`LengthServo` -- the one-actuator crawlers' total-length motor (Section 3.4's
  stepper-driven spring winch). Its setpoint moves toward the commanded length at no more
  than ``max_speed`` m/s, updated every physics step (a stepper steps at a bounded rate),
  and MuJoCo's ``forcerange`` clamps the force it can apply to ``max_force`` N.
* :class:`FoldRateLimit` -- the reservoir robots' rest-angle actuators (Eq. 5.12: the
  rest angle phi0 + W tanh(z)). The rest angle may change by at most ``max_rate`` rad/s;
  the moment is already bounded, because the rest-angle offset is bounded by W and the
  crease spring is linear.

Both filters are deterministic functions of (previous setpoint, command), so a batch of
worlds can precompute each world's control sequence for a chunk stepped in C
(:mod:`origami_mj.envs._native`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: Table 3.3 (the Kresling crawler prototype): 90 mm max and 55 mm min length, 6.7 s per
#: cycle: its stepper-winch ran the 35 mm stroke out and back at a mean 10.4 mm/s.
PROTOTYPE_MEAN_SPEED = 2 * (0.090 - 0.055) / 6.7
#: Table 3.3's measured crawling speed of the prototype, m/s.
PROTOTYPE_CRAWL_SPEED = 3.3e-3


def check_action(action, space, name: str = "action") -> np.ndarray:
    """The action as a float64 array of the box's shape, clipped to the box.

    NaN, a wrong shape or a non-numeric value raise ``ValueError`` naming the action, its
    value and the valid box; +-inf is clipped to the box's bound (a saturated command),
    as every finite value outside the box is.
    """
    try:
        a = np.asarray(action, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError(f"{name}={action!r} is invalid: must be numbers of shape "
                         f"{space.shape} in [{space.low.tolist()}, {space.high.tolist()}]") from None
    if a.shape != space.shape:
        # a bare scalar for a one-element box is unambiguous; anything else is a bug
        if a.size == 1 and space.shape == (1,):
            a = a.reshape(1)
        else:
            raise ValueError(f"{name} has shape {a.shape} (value {np.array2string(a, threshold=8)}): "
                             f"must have shape {space.shape}, in the box "
                             f"[{space.low.tolist()}, {space.high.tolist()}]")
    if np.isnan(a).any():
        raise ValueError(f"{name}={a.tolist()} is invalid: NaN; must be in the box "
                         f"[{space.low.tolist()}, {space.high.tolist()}]")
    return _clip(a, space)


def _clip(a: np.ndarray, space) -> np.ndarray:
    # np.clip's values, at a third of its cost for an array bound
    return np.minimum(np.maximum(a, space.low), space.high)


def check_actions(actions, space, n: int, name: str = "actions") -> np.ndarray:
    """A batch of ``n`` actions, each checked as :func:`check_action` does."""
    try:
        a = np.asarray(actions, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError(f"{name}={actions!r} is invalid: must be numbers of shape "
                         f"{(n, *space.shape)}") from None
    if a.shape != (n, *space.shape):
        raise ValueError(f"{name} has shape {a.shape}: must have shape {(n, *space.shape)} "
                         f"({n} worlds), each in [{space.low.tolist()}, {space.high.tolist()}]")
    if np.isnan(a).any():
        i = int(np.flatnonzero(np.isnan(a.reshape(n, -1)).any(axis=1))[0])
        raise ValueError(f"{name}[{i}]={a[i].tolist()} is invalid: NaN; must be in the box "
                         f"[{space.low.tolist()}, {space.high.tolist()}]")
    return _clip(a, space)


def slew(start, target, max_step: float, n: int) -> np.ndarray:
    """``n`` setpoints moving from ``start`` toward ``target`` by at most ``max_step``
    each (elementwise for arrays); shape (n, *shape)."""
    start = np.asarray(start, dtype=np.float64)
    return slew_within(start, target, slew_bound(max_step, n, np.ndim(start)))


def slew_bound(max_step, n: int, ndim: int = 1) -> np.ndarray:
    """(n, ...) how far a setpoint may have moved after each of ``n`` steps of at most
    ``max_step`` (a scalar or per element), shaped to broadcast against (n, *shape) of
    ``ndim``-dimensional setpoints (kept by a caller that slews every step)."""
    k = np.arange(1, n + 1).reshape((n,) + (1,) * ndim)
    return k * np.asarray(max_step, dtype=np.float64)


def slew_within(start, target, bound: np.ndarray) -> np.ndarray:
    """The setpoints from ``start`` toward ``target`` within :func:`slew_bound`'s
    ``bound``: (n, *shape)."""
    start = np.asarray(start, dtype=np.float64)
    gap = np.asarray(target, dtype=np.float64) - start
    # minimum/maximum: np.clip costs several times more on these few-element arrays
    return start + np.maximum(np.minimum(gap, bound), -bound)


@dataclass(frozen=True)
class LengthServo:
    """A length actuator with a speed and a force limit (SI).

    max_speed: m/s the setpoint may move (default 24 mm/s: what the designed Kresling gait
        needs, 2 x 48 mm per 4 s cycle; Table 3.3's prototype ran its 35 mm stroke at a
        mean 10.4 mm/s, :data:`PROTOTYPE_MEAN_SPEED`, pass that for the prototype's pace).
    max_force: N the motor can pull or push (default 5 N: about twice the 2.4 N peak the
        designed Kresling gait draws in this model, and the order of a 5 V geared hobby
        stepper's ~34 mN m on a winch drum of ~7 mm radius; the text gives no force).
    """

    max_speed: float = 0.024
    max_force: float = 5.0

    def __post_init__(self):
        for name in ("max_speed", "max_force"):
            v = getattr(self, name)
            if not (np.isfinite(v) and v > 0):
                raise ValueError(f"{name}={v!r} is invalid: must be finite and > 0")

    def apply_to(self, model, actuator: int = 0) -> None:
        """Clamp the MuJoCo actuator's force to +-max_force (``forcerange``)."""
        model.actuator_forcelimited[actuator] = 1
        model.actuator_forcerange[actuator] = (-self.max_force, self.max_force)

    def setpoints(self, start: float, target: float, n: int, dt: float) -> np.ndarray:
        """The setpoint at each of ``n`` physics steps of ``dt`` s."""
        return slew(start, target, self.max_speed * dt, n)


@dataclass(frozen=True)
class FoldRateLimit:
    """A rest-angle actuator whose rest angle moves at most ``max_rate`` rad/s.

    The command z sets the rest-angle offset W tanh(z); the filter slews u = tanh(z) by
    at most ``max_rate / |W|`` per second, so the offset of every crease in the group
    moves at most ``max_rate`` rad/s.
    """

    max_rate: float

    def __post_init__(self):
        if not (np.isfinite(self.max_rate) and self.max_rate > 0):
            raise ValueError(f"max_rate={self.max_rate!r} is invalid: must be finite and "
                             "> 0 rad/s")

    def step(self, u_prev: np.ndarray, z: np.ndarray, weights: np.ndarray,
             dt: float) -> np.ndarray:
        """The new tanh-space setpoint after ``dt`` s toward the command ``z``."""
        return self.setpoints(u_prev, z, weights, dt, 1)[0]

    def setpoints(self, u_prev, z, weights, dt: float, n: int) -> np.ndarray:
        """The tanh-space setpoints of ``n`` successive periods of ``dt`` s, (n, k)."""
        return slew(u_prev, np.tanh(z), self.max_step(weights, dt), n)

    def slew_one(self, u_prev: np.ndarray, target: np.ndarray, weights,
                 dt: float) -> np.ndarray:
        """``setpoints(u_prev, z, weights, dt, 1)[0]`` from ``target = tanh(z)``: the
        same numbers in fewer numpy calls (``u_prev``, ``target``: float64 arrays)."""
        k = self.max_step(weights, dt)
        return u_prev + np.maximum(np.minimum(target - u_prev, k), -k)

    def max_step(self, weights, dt: float) -> np.ndarray:
        """The largest change of u = tanh(z) in ``dt`` s, per weight."""
        return self.max_rate * dt / np.maximum(np.abs(weights), 1e-12)


def gait_fold_rate(target_fn, weights, period: float, n: int = 2000) -> float:
    """Peak rest-angle rate, rad/s, of the teacher signals z(t) = target_fn(t) over one
    ``period``: max over channels and time of |W d tanh(z)/dt|."""
    t = np.linspace(0.0, 2 * period, 2 * n + 1)
    z = np.asarray(target_fn(t), dtype=float).reshape(len(t), -1)
    u = np.tanh(z) * np.asarray(weights, dtype=float)[:z.shape[1]]
    return float(np.abs(np.diff(u, axis=0)).max() / (t[1] - t[0]))


def to_ctrl(u: np.ndarray) -> np.ndarray:
    """The command z whose tanh is ``u`` (the plugin applies W tanh(ctrl))."""
    return np.arctanh(np.minimum(np.maximum(u, -1 + 1e-15), 1 - 1e-15))
