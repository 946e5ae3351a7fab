"""The quadruped's channel weights and the stance anchors of its feet."""

from __future__ import annotations

import numpy as np

from origami_mj.robots.anchors import AnchorSet

__all__ = ["channel_weights", "stance_anchors"]


def channel_weights(feedback_weights, two: bool, lift_weight):
    """The channels' weights W (rad): one per leg (scalar broadcast), then the lift
    groups' ``lift_weight`` with two groups; None for 'cap' (the rule's cap)."""
    if isinstance(feedback_weights, str):
        if feedback_weights != "cap":
            raise ValueError(f"feedback_weights={feedback_weights!r} is invalid: must be "
                             "rad (scalar or one per leg) or 'cap'")
        if two:
            raise ValueError("feedback_weights='cap' is for the one-group designs "
                             "('hip', 'fold')")
        weights = None
    else:
        w = np.asarray(feedback_weights, dtype=float)
        if w.ndim > 1 or w.size not in (1, 4) or not np.all(np.isfinite(w)) or np.any(w <= 0):
            raise ValueError(f"feedback_weights={feedback_weights!r} is invalid: must be "
                             "> 0 rad, scalar or one per leg")
        weights = np.broadcast_to(w, (4,)).tolist()
        if two:
            weights += [lift_weight] * 4
    return weights


def stance_anchors(p, fb, signs, stance_sign, on_rate, grip_at, release_at) -> AnchorSet:
    """Every foot an anchor that grips in its leg's stance half cycle."""
    nodes, creases = [], []
    asigns = []
    for k in range(1, 5):
        # front legs (1, 2) mirror the rear legs (3, 4): the same fold moves their
        # feet the opposite way, so a rate-based stance flips sign front to back
        leg_sign = float(stance_sign) * (1.0 if (k <= 2 or not on_rate) else -1.0)
        for v in p.node_sets[f"feet_leg{k}"]:
            nodes.append(int(v))
            creases.append(list(map(int, fb[k])))
            asigns.append((leg_sign * signs[k]).tolist())
    # a leg's feedback creases mix mountains and valleys: the stance is the half
    # cycle in which they turn (signed) the way a positive signal drives them
    return AnchorSet(np.array(nodes), creases, grip_at=grip_at, release_at=release_at,
                     signs=asigns, on_rate=on_rate)
