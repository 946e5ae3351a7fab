"""Any crease pattern as a robot: named crease groups fold it toward its target state.

A :class:`SheetRobot` is a :class:`~origami_mj.robots.reservoir_robot.ReservoirRobot`
built on any :class:`~origami_mj.patterns.pattern.CreasePattern` (an imported FOLD file's
or a generator's), with one feedback channel per named crease group and no anchors.

Actuation (Eqs. 5.12-5.13 with a weight per crease): group g's signal z_g sets the rest
angle of each of its creases i to phi0_i + W f_i tanh(z_g). ``W`` (rad, < pi) is one
weight for the whole sheet; f_i = d_i / D in [-1, 1] is crease i's share of it, d_i =
phi_c,i - phi0_i its commanded fold (phi_c = pi + p/100 (phi_target - pi), ``p`` the
``target_percent`` of the pattern's ``target_angles``, as :func:`origami_mj.fold` and
Origami Simulator's fold slider) and D = max |d_i| over the actuated creases. So one
signal z* = artanh(D / W) on every group puts every actuated crease's rest angle on its
command at once (:meth:`SheetRobot.fold_action`), whatever the pattern's angles are; a
crease with no commanded fold (an uncommanded U crease, or a flat F crease of a flat
start) has f_i = 1. D must stay below W for the command to be reachable; past it the
fold action saturates at artanh(:data:`MAX_FOLD_COMMAND`).

Where: ``ground=True`` puts the sheet on the ground plane with gravity and friction
(ReservoirRobot's ground scene, its material); ``ground=False`` holds it in space with
gravity off, by the three nodes of its centre facet
(:func:`~origami_mj.reservoir.sheet.held_facet_axes`, no fold constrained).

Teacher signal (:meth:`SheetRobot.targets`): every group folds to the command and back
once per 1 / ``frequency`` s, tanh(z) = tanh(z*) (1 - cos 2 pi f t) / 2; the envs size
their actuators' rate limit on it. SI units, rad.
"""

from __future__ import annotations

import math

import numpy as np

from origami_mj.patterns.pattern import FOLD
from origami_mj.reservoir.feedback import feedback_weight
from origami_mj.validation import check_positive, check_real, require

from ..reservoir_robot import FeedbackChannel, ReservoirRobot

__all__ = ["ASSIGNMENT_GROUPS", "MAX_FOLD_COMMAND", "SheetRobot", "assignment_groups"]

#: the crease groups of a FOLD file's assignments, in this order (the default actuators)
ASSIGNMENT_GROUPS = ("mountain", "valley", "flat", "unassigned")
#: the largest tanh(z) of the fold action (the other envs' default action bound 2)
MAX_FOLD_COMMAND = math.tanh(2.0)
#: the ReservoirRobot arguments a SheetRobot sets itself
OWN_ARGUMENTS = ("channels", "anchors", "feedback_weights", "contact", "fixed_axes")


def assignment_groups(pattern) -> dict[str, np.ndarray]:
    """{name: hinge indices} of the pattern's non-empty assignment groups
    (:data:`ASSIGNMENT_GROUPS`): an imported pattern's own (``from_fold`` makes them),
    else from ``mv`` (mountain +1, valley -1, unassigned 0) over its fold creases."""
    folds = pattern.hinge_kind == FOLD
    if any(g in pattern.groups for g in ASSIGNMENT_GROUPS):
        found = {g: np.asarray(pattern.groups[g], dtype=int) for g in ASSIGNMENT_GROUPS
                 if g in pattern.groups}
    else:
        found = {"mountain": np.flatnonzero(folds & (pattern.mv > 0)),
                 "valley": np.flatnonzero(folds & (pattern.mv < 0)),
                 "unassigned": np.flatnonzero(folds & (pattern.mv == 0))}
    return {g: h for g, h in found.items() if len(h)}


def _check_groups(pattern, groups) -> dict[str, np.ndarray]:
    """The named groups (None: the assignment groups) as {name: hinges}, each non-empty,
    of fold creases only, and no crease in two groups."""
    if groups is None:
        out = assignment_groups(pattern)
        require(bool(out), "groups", groups, "crease group names: the pattern has no "
                "mountain, valley, flat or unassigned creases to actuate")
        return out
    valid = sorted(pattern.groups)
    require(not isinstance(groups, str) and len(groups) > 0, "groups", groups,
            f"a non-empty list of the pattern's crease group names {valid}")
    out, owner = {}, {}
    for name in groups:
        require(isinstance(name, str) and name in pattern.groups, "groups", groups,
                f"names of the pattern's crease groups {valid} (not {name!r})")
        require(name not in out, "groups", groups, f"distinct names ({name!r} twice)")
        h = np.asarray(pattern.groups[name], dtype=int)
        require(len(h) > 0, "groups", groups, f"non-empty groups ({name!r} is empty)")
        require(bool(np.all(pattern.hinge_kind[h] == FOLD)), "groups", groups,
                f"groups of fold creases ({name!r} holds facet hinges)")
        for i in h.tolist():
            require(i not in owner, "groups", groups,
                    f"disjoint groups (crease {i} is in {owner.get(i)!r} and {name!r})")
            owner[i] = name
        out[name] = h
    return out


class SheetRobot(ReservoirRobot):
    """A crease pattern whose named crease groups fold it (see the module docstring).

    Args:
        pattern: the crease pattern.
        groups: names of the pattern's crease groups, one actuator each (None: its
            assignment groups, :func:`assignment_groups`).
        target_percent: p of the command phi_c = pi + p/100 (phi_target - pi), in [0, 100].
        fold_weight: W, rad, in (0, pi); None: the largest that keeps every rest angle
            in [weight_margin, 2 pi - weight_margin] (ReservoirRobot's in-range cap).
        frequency: of the teacher signal, Hz (> 0).
        ground: on the ground (True) or held in space without gravity (False).
        weight_margin: rad, the margin of the default ``fold_weight`` (ReservoirRobot's).
        **robot_kwargs: ReservoirRobot's other arguments (material, seed, friction,
            timestep, ...; not those in ``OWN_ARGUMENTS``).
    """

    def __init__(self, pattern, groups=None, target_percent: float = 100.0,
                 fold_weight: float | None = None, frequency: float = 0.5,
                 ground: bool = True, weight_margin: float = 0.2, **robot_kwargs):
        own = sorted(set(robot_kwargs) & set(OWN_ARGUMENTS))
        require(not own, "robot arguments", own, f"none of {OWN_ARGUMENTS}: the sheet "
                "robot sets them itself")
        pattern.validate()
        named = _check_groups(pattern, groups)
        self.group_names = list(named)
        self.target_percent = check_real("target_percent", target_percent, 0.0, 100.0,
                                         unit="%")
        self.frequency = check_positive("frequency", frequency, unit="Hz")
        rest = pattern.fold_angles()
        target = pattern.target_angles if pattern.target_angles is not None else rest
        #: the commanded angle of every hinge (rad; NaN: none)
        self.command = np.where(np.isfinite(target),
                                math.pi + self.target_percent / 100.0 * (target - math.pi),
                                np.nan)
        hinges = np.concatenate(list(named.values()))
        d = self.command - rest
        has = np.isfinite(d) & (np.abs(d) > 1e-12)
        D = float(np.max(np.abs(d[hinges][has[hinges]]), initial=0.0))
        if fold_weight is None:
            fold_weight = feedback_weight(rest[hinges], None, weight_margin,
                                          margin_name="weight_margin")
        W = check_real("fold_weight", fold_weight, 0.0, math.pi, lo_open=True, hi_open=True,
                       unit="rad")
        #: D: the largest commanded fold of an actuated crease, rad
        self.max_command_fold = D
        #: tanh of the fold action (the command's share of W), at most MAX_FOLD_COMMAND
        self.fold_command = min(D / W, MAX_FOLD_COMMAND) if D > 0 else math.tanh(1.0)
        channels, self._has_target = [], []
        for name, h in named.items():
            f = np.where(has[h], d[h] / D if D > 0 else 1.0, 1.0)
            channels.append(FeedbackChannel(name, h, f))
            self._has_target.append(bool(has[h].any()))
        scene = {} if ground else {"gravity": (0.0, 0.0, 0.0), "contact": False}
        if not ground:
            from origami_mj.reservoir.sheet import held_facet_axes

            robot_kwargs["fixed_axes"] = held_facet_axes(pattern)
        self.ground = bool(ground)
        super().__init__(pattern, channels, anchors=None, feedback_weights=W,
                         weight_margin=weight_margin, **scene, **robot_kwargs)

    def fold_action(self) -> np.ndarray:
        """(channels,) the signals that put every actuated crease's rest angle on its
        command: artanh(D / W) for a group with a commanded fold, 0 for one without."""
        z = math.atanh(self.fold_command)
        return np.where(self._has_target, z, 0.0)

    def targets(self, t) -> np.ndarray:
        """(T, channels) the teacher signals at times ``t`` (s): every group folds to
        the command and back, tanh(z) = tanh(z*) (1 - cos 2 pi f t) / 2."""
        t = np.asarray(t, dtype=float).reshape(-1)
        u = self.fold_command * 0.5 * (1.0 - np.cos(2.0 * math.pi * self.frequency * t))
        return np.repeat(np.arctanh(u)[:, None], self.n_channels, axis=1)
